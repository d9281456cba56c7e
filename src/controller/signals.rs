//! The signal table: digital, analog and group signals with scripted input stimuli.
//!
//! The table is configured per program by an I/O file (TOML, see [`IoConfig`]); without one the
//! default set [`default_signals`] is available. Stimuli are value changes at fixed virtual times
//! (inputs changed by "the outside world"); delayed outputs (`PulseDO`, `SetDO \SDelay`) are
//! scheduled the same way. Changes are applied in time order when the controller's clock moves.

use serde::Deserialize;

use super::ControllerError;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SignalKind {
    Di,
    Do,
    Ai,
    Ao,
    Gi,
    Go,
}

impl SignalKind {
    pub fn as_str(self) -> &'static str {
        match self {
            SignalKind::Di => "di",
            SignalKind::Do => "do",
            SignalKind::Ai => "ai",
            SignalKind::Ao => "ao",
            SignalKind::Gi => "gi",
            SignalKind::Go => "go",
        }
    }

    /// The RAPID data type of a signal of this kind.
    pub fn rapid_type(self) -> &'static str {
        match self {
            SignalKind::Di => "signaldi",
            SignalKind::Do => "signaldo",
            SignalKind::Ai => "signalai",
            SignalKind::Ao => "signalao",
            SignalKind::Gi => "signalgi",
            SignalKind::Go => "signalgo",
        }
    }

    pub fn is_input(self) -> bool {
        matches!(self, SignalKind::Di | SignalKind::Ai | SignalKind::Gi)
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Signal {
    pub name: String,
    pub kind: SignalKind,
    pub value: f64,
    /// Width of a group signal in bits (1 for digital signals).
    pub bits: u32,
    /// The I/O unit the signal is on (an index into [`SignalTable::units`]), if the I/O file
    /// puts it on one.
    pub unit: Option<u32>,
}

/// An I/O unit (device) of the I/O file: its signals can be switched off with `IODisable`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct IoUnit {
    pub name: String,
    /// Whether the unit is enabled (logical state); a disabled unit's signals cannot be used.
    pub enabled: bool,
}

/// A scheduled value change.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Change {
    pub t_ns: u64,
    pub signal: u32,
    pub value: f64,
}

/// The I/O file: `defaults` (keep the default signals, true unless set), `[[signal]]` tables with
/// `name`, `type` (di, do, ai, ao, gi, go), optional `initial` and `bits` (groups, default 8),
/// `[[stimulus]]` tables with `t_s`, `signal` and `value`, and `[[unit]]` tables with the `name`
/// of an I/O unit, its `signals` and whether it starts `enabled` (default true).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IoConfig {
    #[serde(default = "yes")]
    pub defaults: bool,
    #[serde(default, rename = "signal")]
    pub signals: Vec<SignalConfig>,
    #[serde(default, rename = "stimulus")]
    pub stimuli: Vec<StimulusConfig>,
    #[serde(default, rename = "unit")]
    pub units: Vec<UnitConfig>,
}

/// An I/O unit of the I/O file and the signals on it.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UnitConfig {
    pub name: String,
    #[serde(default)]
    pub signals: Vec<String>,
    #[serde(default = "yes")]
    pub enabled: bool,
}

fn yes() -> bool {
    true
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SignalConfig {
    pub name: String,
    #[serde(rename = "type")]
    pub kind: SignalKind,
    #[serde(default)]
    pub initial: f64,
    pub bits: Option<u32>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StimulusConfig {
    pub t_s: f64,
    pub signal: String,
    pub value: f64,
}

impl IoConfig {
    /// The configuration without a file: the default signals only.
    pub fn default_with_signals() -> IoConfig {
        IoConfig {
            defaults: true,
            ..IoConfig::default()
        }
    }

    pub fn from_toml_str(text: &str) -> Result<IoConfig, ControllerError> {
        toml::from_str(text).map_err(|e| ControllerError::IoConfig {
            message: e.to_string(),
        })
    }
}

/// The default signals: `di1`…`di16`, `do1`…`do16`, `ai1`…`ai4`, `ao1`…`ao4`, and 8-bit groups
/// `gi1`…`gi4`, `go1`…`go4`, all initially 0.
pub fn default_signals() -> Vec<SignalConfig> {
    let mut out = Vec::new();
    for (kind, prefix, count, bits) in [
        (SignalKind::Di, "di", 16, 1),
        (SignalKind::Do, "do", 16, 1),
        (SignalKind::Ai, "ai", 4, 1),
        (SignalKind::Ao, "ao", 4, 1),
        (SignalKind::Gi, "gi", 4, 8),
        (SignalKind::Go, "go", 4, 8),
    ] {
        for i in 1..=count {
            out.push(SignalConfig {
                name: format!("{prefix}{i}"),
                kind,
                initial: 0.0,
                bits: Some(bits),
            });
        }
    }
    out
}

/// The signals as an option package for the checker (`rapid::check`): the program may use them
/// by name, and the checker says once that they come from the I/O configuration.
pub fn checker_pack(table: &SignalTable) -> String {
    let mut s = String::from(
        "[pack]\nname = \"io\"\ntitle = \"I/O configuration of this run\"\nenable = \"these signals in the controller's I/O configuration (EIO.cfg)\"\n",
    );
    for sig in table.signals() {
        // Signal names come from the TOML file; quote them as TOML strings.
        let name = toml::Value::String(sig.name.clone());
        s.push_str(&format!(
            "[[data]]\nname = {name}\ntype = \"{}\"\nstorage = \"var\"\n",
            sig.kind.rapid_type()
        ));
    }
    s
}

#[derive(Debug, Clone, Default)]
pub struct SignalTable {
    signals: Vec<Signal>,
    units: Vec<IoUnit>,
    /// Pending changes, sorted by time (stable: equal times keep their order).
    pending: Vec<Change>,
    next: usize,
}

impl SignalTable {
    pub fn from_config(config: &IoConfig) -> Result<SignalTable, ControllerError> {
        let mut table = SignalTable::default();
        let defaults = if config.defaults {
            default_signals()
        } else {
            Vec::new()
        };
        for sc in defaults.iter().chain(&config.signals) {
            let bits = sc.bits.unwrap_or(match sc.kind {
                SignalKind::Gi | SignalKind::Go => 8,
                _ => 1,
            });
            if !(1..=32).contains(&bits) {
                return Err(ControllerError::IoConfig {
                    message: format!("signal `{}`: bits must be 1 to 32, got {bits}", sc.name),
                });
            }
            let signal = Signal {
                name: sc.name.clone(),
                kind: sc.kind,
                value: sc.initial,
                bits,
                unit: None,
            };
            match table.find(&sc.name) {
                // A signal in the file replaces a default signal of the same name.
                Some(i) => table.signals[i as usize] = signal,
                None => table.signals.push(signal),
            }
        }
        for uc in &config.units {
            if table.unit(&uc.name).is_some() {
                return Err(ControllerError::IoConfig {
                    message: format!("unit `{}` is defined twice", uc.name),
                });
            }
            let index = table.units.len() as u32;
            table.units.push(IoUnit {
                name: uc.name.clone(),
                enabled: uc.enabled,
            });
            for name in &uc.signals {
                let Some(s) = table.find(name) else {
                    return Err(ControllerError::IoConfig {
                        message: format!("unit `{}`: unknown signal `{name}`", uc.name),
                    });
                };
                let sig = &mut table.signals[s as usize];
                if let Some(other) = sig.unit {
                    return Err(ControllerError::IoConfig {
                        message: format!(
                            "signal `{name}` is on unit `{}` and on unit `{}`",
                            table.units[other as usize].name, uc.name
                        ),
                    });
                }
                sig.unit = Some(index);
            }
        }
        let mut changes = Vec::new();
        for st in &config.stimuli {
            let Some(sig) = table.find(&st.signal) else {
                return Err(ControllerError::IoConfig {
                    message: format!(
                        "stimulus at t_s = {}: unknown signal `{}`",
                        st.t_s, st.signal
                    ),
                });
            };
            if !st.t_s.is_finite() || st.t_s < 0.0 {
                return Err(ControllerError::IoConfig {
                    message: format!(
                        "stimulus for `{}`: t_s must be ≥ 0, got {}",
                        st.signal, st.t_s
                    ),
                });
            }
            changes.push(Change {
                t_ns: super::clock::s_to_ns(st.t_s),
                signal: sig,
                value: st.value,
            });
        }
        changes.sort_by_key(|c| c.t_ns);
        table.pending = changes;
        Ok(table)
    }

    pub fn signals(&self) -> &[Signal] {
        &self.signals
    }

    /// Index of a signal by name (case-insensitive, as RAPID names are).
    pub fn find(&self, name: &str) -> Option<u32> {
        self.signals
            .iter()
            .position(|s| s.name.eq_ignore_ascii_case(name))
            .map(|i| i as u32)
    }

    pub fn get(&self, index: u32) -> Option<&Signal> {
        self.signals.get(index as usize)
    }

    /// The I/O units of the I/O file, in its order.
    pub fn units(&self) -> &[IoUnit] {
        &self.units
    }

    /// Index of an I/O unit by name (case-insensitive).
    pub fn unit(&self, name: &str) -> Option<u32> {
        self.units
            .iter()
            .position(|u| u.name.eq_ignore_ascii_case(name))
            .map(|i| i as u32)
    }

    /// Enables or disables an I/O unit (`IOEnable`, `IODisable`).
    pub fn set_unit_enabled(&mut self, unit: u32, enabled: bool) {
        if let Some(u) = self.units.get_mut(unit as usize) {
            u.enabled = enabled;
        }
    }

    /// The disabled unit a signal is on, if it is on one: the signal cannot be used then.
    pub fn disabled_unit(&self, index: u32) -> Option<&IoUnit> {
        let unit = self.get(index)?.unit?;
        self.units.get(unit as usize).filter(|u| !u.enabled)
    }

    /// The name of a signal, as configured; empty for an index outside the table.
    pub fn name(&self, index: u32) -> &str {
        self.get(index).map_or("", |s| s.name.as_str())
    }

    pub fn set(&mut self, index: u32, value: f64) {
        if let Some(s) = self.signals.get_mut(index as usize) {
            s.value = value;
        }
    }

    /// Schedules a change; changes at equal times apply in the order they were scheduled.
    pub fn schedule(&mut self, change: Change) {
        let pos = self.next + self.pending[self.next..].partition_point(|c| c.t_ns <= change.t_ns);
        self.pending.insert(pos, change);
    }

    /// Withdraws a scheduled change that has not been applied yet (the motion system replans the
    /// outputs of world zones when the path changes). Returns whether it was still pending.
    pub fn cancel(&mut self, change: &Change) -> bool {
        match self.pending[self.next..].iter().position(|c| c == change) {
            Some(i) => {
                self.pending.remove(self.next + i);
                true
            }
            None => false,
        }
    }

    /// The changes scheduled and not applied yet, in time order.
    pub fn pending(&self) -> &[Change] {
        &self.pending[self.next..]
    }

    /// Time of the next pending change, if any.
    pub fn next_change_ns(&self) -> Option<u64> {
        self.pending.get(self.next).map(|c| c.t_ns)
    }

    /// The first pending change at or after `from_ns` that makes `pred` true for the signal.
    pub fn next_change_where(&self, signal: u32, pred: impl Fn(f64) -> bool) -> Option<u64> {
        self.pending[self.next..]
            .iter()
            .find(|c| c.signal == signal && pred(c.value))
            .map(|c| c.t_ns)
    }

    /// Every change applied so far, in time order (interrupts look for edges in it).
    pub fn applied(&self) -> &[Change] {
        &self.pending[..self.next]
    }

    /// Applies every pending change with a time ≤ `t_ns`, returning them in order.
    pub fn apply_until(&mut self, t_ns: u64) -> &[Change] {
        let start = self.next;
        while let Some(c) = self.pending.get(self.next) {
            if c.t_ns > t_ns {
                break;
            }
            let c = *c;
            self.set(c.signal, c.value);
            self.next += 1;
        }
        &self.pending[start..self.next]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_signals_and_stimuli_apply_in_time_order() {
        let cfg = IoConfig::from_toml_str(
            r#"
            [[signal]]
            name = "diPart"
            type = "di"
            [[stimulus]]
            t_s = 2.0
            signal = "diPart"
            value = 0
            [[stimulus]]
            t_s = 1.0
            signal = "dipart"
            value = 1
            "#,
        )
        .unwrap();
        let mut t = SignalTable::from_config(&cfg).unwrap();
        let di = t.find("DIPART").unwrap();
        assert!(t.find("do16").is_some(), "defaults stay available");
        assert_eq!(t.next_change_where(di, |v| v == 1.0), Some(1_000_000_000));
        t.apply_until(1_500_000_000);
        assert_eq!(t.get(di).unwrap().value, 1.0);
        t.apply_until(2_000_000_000);
        assert_eq!(t.get(di).unwrap().value, 0.0);
        assert_eq!(t.next_change_ns(), None);
    }

    #[test]
    fn bad_files_name_the_problem() {
        let err = IoConfig::from_toml_str("[[signal]]\nname = \"x\"\ntype = \"dx\"\n").unwrap_err();
        assert!(err.to_string().contains("dx"), "{err}");
        let cfg = IoConfig::from_toml_str("[[stimulus]]\nt_s = 1\nsignal = \"nope\"\nvalue = 1\n")
            .unwrap();
        let err = SignalTable::from_config(&cfg).unwrap_err();
        assert!(err.to_string().contains("nope"), "{err}");
    }
}
