//! World-zone supervision on the trajectory samples (`WZLimSup`, `WZDOSet`).
//!
//! Every sample the planner emits is tested against the active zones of the controller's table
//! ([`WorldZones`]): the active tool's TCP in the world frame for Cartesian zones, the joint values
//! for joint zones. As the interpreter runs ahead of the robot, the outputs of `WZDOSet` zones are
//! also planned ahead: after every motion instruction the samples still to come are previewed and
//! each change of a zone's state becomes a signal change scheduled at its sample's virtual time, so
//! `WaitDO`, `DOutput` and interrupts see it when the robot gets there. When the path changes
//! (a corner is added, `StopMove`, `ClearPath`) the planned changes are withdrawn and planned
//! again; the emitted samples decide in the end. A `WZLimSup` zone ahead stops the robot on the
//! last sample outside it ([`Planner::stop_before`]).
//!
//! With no zone defined nothing here runs: the planner's samples go straight to the recorder.

use crate::controller::TriggerAction;
use crate::controller::signals::{Change, SignalTable};
use crate::controller::world_zones::{Volume, WorldZones, Zone, ZoneAction};
use crate::kinematics::Pose;

use super::Planner;
use super::types::{MotionEvent, MotionEventKind, MotionSample, MotionSink};

/// The supervision state of a `WZDOSet` zone.
#[derive(Debug, Clone, Copy, PartialEq)]
struct ZoneState {
    zone: u32,
    inside: bool,
    /// The first tick supervised: the zone was defined or enabled at its time.
    from_tick: u64,
}

/// A change of a `WZDOSet` zone's state, planned or seen.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Transition {
    zone: u32,
    change: Change,
}

/// A change for the signal table.
#[derive(Debug, Clone, Copy, PartialEq)]
enum SignalOp {
    Schedule(Change),
    Cancel(Change),
}

/// The world zones of one robot and the state of their supervision.
#[derive(Debug, Default)]
pub struct Supervisor {
    pub zones: WorldZones,
    /// Per `WZDOSet` zone, whether the robot was in it at the last emitted sample.
    state: Vec<ZoneState>,
    /// Output changes planned from the preview and not yet seen on an emitted sample.
    planned: Vec<Transition>,
    /// Changes for the signal table since it last took them.
    outbox: Vec<SignalOp>,
    /// The outputs of trigger points not reached yet (`TriggIO`, `TriggEquip`, `MoveLDO` …).
    triggers: Vec<TriggerOutput>,
    /// Trigger outputs planned from the planner's trigger points and not yet reached.
    planned_triggers: Vec<(u32, Change)>,
    /// Trigger points with an action in the program task (`TriggInt` …) whose sample was
    /// emitted and which were not handed to the program yet: time (ns) and output.
    fired: Vec<(u64, TriggerOutput)>,
    /// The cycle in ns (ticks → time).
    cycle_ns: u64,
}

/// What trigger point `n` does, `offset_ns` after the TCP reaches it (negative: before,
/// `TriggEquip`'s lag).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TriggerOutput {
    pub n: u32,
    pub action: TriggerAction,
    pub offset_ns: i64,
}

impl TriggerOutput {
    /// When the action happens if the TCP reaches the point at `t_ns`.
    fn time_ns(&self, t_ns: u64) -> u64 {
        let t = i128::from(t_ns) + i128::from(self.offset_ns);
        t.clamp(0, i128::from(u64::MAX)) as u64
    }
}

/// The first sample in a `WZLimSup` zone, found by [`Supervisor::replan`].
#[derive(Debug, Clone, PartialEq)]
pub struct Violation {
    pub tick: u64,
    pub zone: u32,
    pub description: String,
    pub tcp_mm: [f64; 3],
    /// The joints there (radians or metres).
    pub q: Vec<f64>,
    pub joint_zone: bool,
}

impl Supervisor {
    pub fn new(cycle_ns: u64) -> Supervisor {
        Supervisor {
            cycle_ns: cycle_ns.max(1),
            ..Supervisor::default()
        }
    }

    /// Whether nothing is supervised.
    #[inline]
    pub fn is_idle(&self) -> bool {
        self.zones.is_empty() && self.triggers.is_empty()
    }

    /// A trigger point's output, set when the planner reports trigger `n` reached. Trigger outputs
    /// go through the same plan-ahead as the outputs of zones: scheduled at their time when the
    /// path is planned, withdrawn and planned again when it changes, final when their sample is
    /// emitted.
    pub fn add_trigger(&mut self, output: TriggerOutput) {
        self.triggers.push(output);
    }

    /// The time (ns) the output of trigger `n` changes when the TCP reaches it at `t_ns`.
    fn trigger_change(&self, n: u32, t_ns: u64) -> Option<Change> {
        let o = self.triggers.iter().find(|o| o.n == n)?;
        let TriggerAction::Set { signal, value } = o.action else {
            return None;
        };
        Some(Change {
            t_ns: o.time_ns(t_ns),
            signal,
            value,
        })
    }

    /// Whether some trigger point still to come acts in the program task.
    #[inline]
    pub fn has_events(&self) -> bool {
        !self.fired.is_empty() || self.triggers.iter().any(|o| o.action.is_event())
    }

    /// The trigger points acting in the program task that the TCP passed by `now_ns`, in time
    /// order, into `out`; each is handed over once. A planned time at or before now is final:
    /// the path up to the present no longer changes.
    pub fn due_events(
        &mut self,
        planner: &Planner,
        now_ns: u64,
        out: &mut Vec<(u64, TriggerOutput)>,
    ) {
        let first = out.len();
        let mut i = 0;
        while i < self.fired.len() {
            if self.fired[i].0 <= now_ns {
                out.push(self.fired.remove(i));
            } else {
                i += 1;
            }
        }
        let cycle = self.cycle_ns;
        let triggers = &self.triggers;
        planner.planned_triggers(|tick, n| {
            if let Some(o) = triggers.iter().find(|o| o.n == n && o.action.is_event()) {
                let t = o.time_ns(tick.saturating_mul(cycle));
                if t <= now_ns {
                    out.push((t, *o));
                }
            }
        });
        for (_, o) in &out[first..] {
            self.triggers.retain(|x| x.n != o.n);
        }
        out[first..].sort_by_key(|(t, o)| (*t, o.n));
    }

    /// The time (ns) of the next trigger point acting in the program task, as planned now.
    pub fn next_event_ns(&self, planner: &Planner) -> Option<u64> {
        let mut next = self.fired.iter().map(|(t, _)| *t).min();
        let cycle = self.cycle_ns;
        planner.planned_triggers(|tick, n| {
            if let Some(o) = self
                .triggers
                .iter()
                .find(|o| o.n == n && o.action.is_event())
            {
                let t = o.time_ns(tick.saturating_mul(cycle));
                next = Some(next.map_or(t, |x| x.min(t)));
            }
        });
        next
    }

    /// Plans the outputs of the trigger points still to come.
    fn replan_triggers(&mut self, planner: &Planner) {
        for (_, c) in self.planned_triggers.drain(..) {
            self.outbox.push(SignalOp::Cancel(c));
        }
        if self.triggers.is_empty() {
            return;
        }
        let mut planned = Vec::new();
        planner.planned_triggers(|tick, n| {
            if let Some(c) = self.trigger_change(n, tick.saturating_mul(self.cycle_ns)) {
                planned.push((n, c));
            }
        });
        for (_, c) in &planned {
            self.outbox.push(SignalOp::Schedule(*c));
        }
        self.planned_triggers = planned;
    }

    /// An emitted trigger event: its output is final.
    fn on_trigger(&mut self, n: u32, t_ns: u64) {
        if let Some(&o) = self
            .triggers
            .iter()
            .find(|o| o.n == n && o.action.is_event())
        {
            self.fired.push((o.time_ns(t_ns), o));
            self.triggers.retain(|o| o.n != n);
            return;
        }
        match self.planned_triggers.iter().position(|(m, _)| *m == n) {
            Some(j) => {
                self.planned_triggers.remove(j);
            }
            None => {
                if let Some(c) = self.trigger_change(n, t_ns) {
                    self.outbox.push(SignalOp::Schedule(c));
                }
            }
        }
        self.triggers.retain(|o| o.n != n);
    }

    fn state_of(&mut self, zone: u32) -> Option<&mut ZoneState> {
        self.state.iter_mut().find(|s| s.zone == zone)
    }

    /// The signal value a `WZDOSet` zone gives in state `inside`.
    fn output(zone: &Zone, inside: bool) -> Option<(u32, f64)> {
        match zone.action {
            ZoneAction::SetDo { signal, value, .. } => {
                Some((signal, if inside { value } else { 1.0 - value }))
            }
            ZoneAction::Limit => None,
        }
    }

    /// A zone's state starts now (`now_ns`) with the robot at `tcp_m`, `q`: its output is set at
    /// once. Used when a zone is defined or enabled again.
    pub fn start_zone(&mut self, number: u32, tcp_m: &[f64; 3], q: &[f64], now_ns: u64) {
        let Some(zone) = self.zones.zones().iter().find(|z| z.number == number) else {
            return;
        };
        let inside = zone.holds(tcp_m, q);
        let Some((signal, value)) = Self::output(zone, inside) else {
            return;
        };
        self.outbox.push(SignalOp::Schedule(Change {
            t_ns: now_ns,
            signal,
            value,
        }));
        self.state.retain(|s| s.zone != number);
        self.state.push(ZoneState {
            zone: number,
            inside,
            from_tick: now_ns.div_ceil(self.cycle_ns),
        });
    }

    /// Forgets a zone's planned changes (WZDisable, WZFree): its output keeps its value.
    pub fn stop_zone(&mut self, number: u32) {
        let mut i = 0;
        while i < self.planned.len() {
            if self.planned[i].zone == number {
                let t = self.planned.remove(i);
                self.outbox.push(SignalOp::Cancel(t.change));
            } else {
                i += 1;
            }
        }
        self.state.retain(|s| s.zone != number);
    }

    /// The time (ns) a `WZDOSet` zone's output changes when the robot is in the zone on tick `k`
    /// and was not on `k − 1` (`entering`) or the other way round: `\Before` sets it one cycle
    /// early.
    fn change_ns(&self, zone: &Zone, k: u64, entering: bool) -> u64 {
        let before = matches!(zone.action, ZoneAction::SetDo { before: true, .. });
        let tick = if before && entering {
            k.saturating_sub(1)
        } else {
            k
        };
        tick.saturating_mul(self.cycle_ns)
    }

    /// An emitted (final) sample on tick `k`: zone changes on it become changes of the signal
    /// table, unless they were planned already.
    fn on_sample(&mut self, k: u64, tcp: &Pose, q: &[f64]) {
        let p = [tcp.translation.x, tcp.translation.y, tcp.translation.z];
        for i in 0..self.zones.zones().len() {
            let zone = &self.zones.zones()[i];
            if !zone.enabled {
                continue;
            }
            let number = zone.number;
            let inside = zone.holds(&p, q);
            let Some((signal, value)) = Self::output(zone, inside) else {
                continue;
            };
            let t_ns = self.change_ns(zone, k, inside);
            let Some(st) = self.state_of(number) else {
                continue;
            };
            if k < st.from_tick || st.inside == inside {
                continue;
            }
            st.inside = inside;
            let t = Transition {
                zone: number,
                change: Change {
                    t_ns,
                    signal,
                    value,
                },
            };
            match self.planned.iter().position(|x| *x == t) {
                Some(j) => {
                    self.planned.remove(j);
                }
                None => self.outbox.push(SignalOp::Schedule(t.change)),
            }
        }
    }

    /// Plans the outputs of the samples still to come and looks for the first sample in a
    /// `WZLimSup` zone. Called after every change of the planned path.
    pub fn replan(&mut self, planner: &Planner) -> Option<Violation> {
        self.replan_triggers(planner);
        for t in self.planned.drain(..) {
            self.outbox.push(SignalOp::Cancel(t.change));
        }
        if self.zones.is_empty() {
            return None;
        }
        let mut state = self.state.clone();
        let mut planned = Vec::new();
        let mut violation = None;
        let zones = self.zones.zones();
        planner.preview(|k, q, tcp| {
            let p = [tcp.translation.x, tcp.translation.y, tcp.translation.z];
            for zone in zones.iter().filter(|z| z.enabled) {
                let inside = zone.holds(&p, q);
                if zone.action == ZoneAction::Limit {
                    if inside {
                        violation = Some(Violation {
                            tick: k,
                            zone: zone.number,
                            description: zone.describe(),
                            tcp_mm: p.map(|v| v * 1e3),
                            q: q.to_vec(),
                            joint_zone: matches!(zone.volume, Volume::Joints { .. }),
                        });
                        return false;
                    }
                    continue;
                }
                let Some(slot) = state.iter_mut().find(|s| s.zone == zone.number) else {
                    continue;
                };
                if k < slot.from_tick || slot.inside == inside {
                    continue;
                }
                slot.inside = inside;
                if let Some((signal, value)) = Self::output(zone, inside) {
                    planned.push(Transition {
                        zone: zone.number,
                        change: Change {
                            t_ns: self.change_ns(zone, k, inside),
                            signal,
                            value,
                        },
                    });
                }
            }
            true
        });
        if violation.is_none() {
            for t in &planned {
                self.outbox.push(SignalOp::Schedule(t.change));
            }
            self.planned = planned;
        }
        violation
    }

    /// Hands the changes since the last call to the signal table; returns whether there were any.
    pub fn flush(&mut self, signals: &mut SignalTable) -> bool {
        if self.outbox.is_empty() {
            return false;
        }
        for op in self.outbox.drain(..) {
            match op {
                SignalOp::Schedule(c) => signals.schedule(c),
                SignalOp::Cancel(c) => {
                    signals.cancel(&c);
                }
            }
        }
        true
    }
}

/// The recorder behind the supervision of the emitted samples.
pub struct ZoneSink<'a, S: MotionSink + ?Sized> {
    pub inner: &'a mut S,
    pub sup: &'a mut Supervisor,
}

impl<S: MotionSink + ?Sized> MotionSink for ZoneSink<'_, S> {
    #[inline]
    fn sample(&mut self, sample: &MotionSample) {
        if !self.sup.is_idle() {
            let k = (sample.t_s * 1e9 / self.sup.cycle_ns as f64).round() as u64;
            self.sup.on_sample(k, &sample.tcp, &sample.q);
        }
        self.inner.sample(sample);
    }

    #[inline]
    fn event(&mut self, event: &MotionEvent) {
        if let MotionEventKind::Trigger { n } = event.kind {
            let t_ns = (event.t_s * 1e9).round() as u64;
            self.sup.on_trigger(n, t_ns);
        }
        self.inner.event(event);
    }
}

/// The event of a `WZLimSup` stop.
pub fn stop_event(zone: u32) -> MotionEventKind {
    MotionEventKind::WorldZoneStop { zone }
}
