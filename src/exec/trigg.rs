//! Trigger points and what they do: `TriggIO` and `TriggEquip` set an output, `TriggInt` raises an
//! interrupt and `TriggCheckIO` checks a signal, each defined in a `triggdata` variable that
//! `TriggL`, `TriggJ` and `TriggC` (up to eight at once, `Trigg_1`, `\T2` … `\T8`) hand to the
//! motion port with their move. `MoveLSync`, `MoveJSync` and `MoveCSync` run a procedure at the
//! end of their move. The output is set, and the interrupt or procedure raised, at the virtual
//! time the TCP reaches the point (`motion::world_zones` plans it ahead, `motion/planner/trigger.rs`
//! places it on the path); interrupts and procedures run in the program task through the same
//! path as the TRAPs during moves (`motion_wait.rs`, `Machine::wait_to`).
//!
//! `triggdata` is private system data on the controller; here it is a record the program cannot
//! see into ([`TRIGGDATA_DECL`]). Semantics from ABB, "Technical reference manual - RAPID
//! Instructions, Functions and Data types", TriggIO, TriggEquip, TriggInt, TriggCheckIO and
//! MoveLSync: `Distance` in mm from the end point (from the start with `\Start`), or with `\Time`
//! (TriggIO, TriggInt, TriggCheckIO) a time in s before the end point; `\DODelay` sets the output
//! that much later; `EquipLag` (TriggEquip) sets it that much earlier than the TCP reaches the
//! point (a negative lag later), so the equipment acts there. `TriggInt` raises its interrupt when
//! the TCP passes the point; the TRAP then runs in the program task as soon as it may (between
//! instructions or inside a wait). `TriggCheckIO` compares the signal with the value at the point
//! and raises the interrupt only when the comparison fails; with `\StopMove` the robot first stops
//! on its path as fast as it can (as `StopMove \Quick`). `MoveLSync`'s procedure is ordered at the
//! middle of the corner path of a fly-by end point, at the stop point otherwise, and runs at TRAP
//! level.
//!
//! Decisions where the manuals are silent:
//! - `TriggInt` and `TriggCheckIO` need a connected interrupt (`CONNECT` first, as the manual's
//!   examples do): otherwise ERR_UNKINO at the definition;
//! - an interrupt deleted (`IDelete`) or asleep (`ISleep`) when its point is passed is not
//!   raised; `IDisable` holds it (and a `MoveLSync` procedure) until `IEnable`;
//! - `MoveLSync`'s procedure is looked up when the move instruction runs: an unknown name is
//!   ERR_REFUNKPRC, a function, TRAP or procedure with required parameters ERR_CALLPROC, both at
//!   the move, where an ERROR handler can take them;
//! - `TriggCheckIO` reads the signal at the virtual time the program sees the point passed: in a
//!   wait that is the point's own time; when the controller ran ahead to the robot's rest
//!   (`CRobT`, the end of the program) it is that later time.
//!
//! Not modelled, each an error naming it: `\ProcID` (IPM process ids) and `TriggEquip \Inhib`.

use super::bi;
use super::interp::{Machine, R};
use super::ir::{BArg, RoutineKindIr};
use super::value::Value;
use crate::controller::signals::SignalKind;
use crate::controller::{MotionArg, SignalCheck, TriggerAction, TriggerEvent};

/// The trigger-point instructions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Tg {
    Io,
    Equip,
    Int,
    CheckIo,
}

/// The interpreter's `triggdata`: `kind` (0 undefined, 1 an output, 2 an interrupt, 3 a check),
/// `mode` (0 distance from the end, 1 from the start, 2 time before the end), `distance` (mm or
/// s), the `signal` index, the `value` to set or compare with, `offset` (s, added to the time the
/// TCP reaches the point), the check's `relation` (`opnum`), the `interrupt` number and `stop`
/// (`TriggCheckIO \StopMove`, 1).
pub const TRIGGDATA_DECL: &str = "RECORD triggdata\n    num kind; num mode; num distance; num signal; dnum value; num offset; num relation; num interrupt; num stop;\nENDRECORD";

/// A decoded `triggdata`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TriggData {
    pub mode: u8,
    pub distance: f64,
    pub action: TriggerAction,
    pub offset_s: f64,
}

/// The `triggdata` of a trigger value, `None` when the variable was never defined.
pub fn decode(v: &Value) -> Option<TriggData> {
    let f = v.fields()?;
    let n = |i: usize| f.get(i).and_then(Value::as_f64);
    let action = match n(0)? as u8 {
        1 => TriggerAction::Set {
            signal: n(3)? as u32,
            value: n(4)?,
        },
        2 => TriggerAction::Interrupt(n(7)? as i32),
        3 => TriggerAction::Check(SignalCheck {
            signal: n(3)? as u32,
            relation: n(6)? as u8,
            value: n(4)?,
            stop: n(8)? != 0.0,
            interrupt: n(7)? as i32,
        }),
        _ => return None,
    };
    Some(TriggData {
        mode: n(1)? as u8,
        distance: n(2)?,
        action,
        offset_s: n(5)?,
    })
}

fn encode(t: &TriggData) -> Value {
    let (kind, signal, value, relation, interrupt, stop) = match t.action {
        TriggerAction::Set { signal, value } => (1, signal, value, 0, 0, false),
        TriggerAction::Interrupt(n) => (2, 0, 0.0, 0, n, false),
        TriggerAction::Check(c) => (3, c.signal, c.value, c.relation, c.interrupt, c.stop),
        // A procedure is ordered by the move instruction itself (`MoveLSync`), never stored.
        TriggerAction::Routine(_) => (0, 0, 0.0, 0, 0, false),
    };
    let num = |x: f64| Value::Num(x as f32);
    Value::Record(Box::new([
        num(f64::from(kind)),
        num(f64::from(t.mode)),
        num(t.distance),
        num(f64::from(signal)),
        Value::Dnum(value),
        num(t.offset_s),
        num(f64::from(relation)),
        num(f64::from(interrupt)),
        num(f64::from(u8::from(stop))),
    ]))
}

/// The argument positions of an instruction's signature in `builtins.rs`.
struct Layout {
    start: usize,
    /// `\Time`, where the instruction has it.
    time: Option<usize>,
}

pub(crate) fn call(m: &mut Machine<'_, '_>, which: Tg, a: &[BArg]) -> R<Option<Value>> {
    let (name, layout) = match which {
        Tg::Io => (
            "TriggIO",
            Layout {
                start: 2,
                time: Some(3),
            },
        ),
        Tg::Equip => (
            "TriggEquip",
            Layout {
                start: 2,
                time: None,
            },
        ),
        Tg::Int => (
            "TriggInt",
            Layout {
                start: 2,
                time: Some(3),
            },
        ),
        Tg::CheckIo => (
            "TriggCheckIO",
            Layout {
                start: 2,
                time: Some(3),
            },
        ),
    };
    let given = |m: &Machine<'_, '_>, i: usize| a.get(i).is_some_and(|x| m.arg_given(x));
    let place = bi::place(m, a, 0)?;
    let distance = bi::m_num(m, a, 1)?;
    let start = given(m, layout.start);
    let time = layout.time.is_some_and(|i| given(m, i));
    if !distance.is_finite() || (time && distance < 0.0) {
        return Err(m.rerr(
            "ERR_ARGVALERR",
            format!(
                "{name}: the distance {distance} must be a finite number (a time not negative)"
            ),
        ));
    }
    let (action, offset_s) = match which {
        Tg::Io | Tg::Equip => output(m, which, name, a)?,
        Tg::Int => (TriggerAction::Interrupt(interrupt(m, a, 4)?), 0.0),
        Tg::CheckIo => (check(m, a)?, 0.0),
    };
    if action.is_event() {
        m.ints.arm_motion();
    }
    let data = TriggData {
        mode: if time { 2 } else { u8::from(start) },
        distance,
        action,
        offset_s,
    };
    m.store(&place, encode(&data));
    Ok(None)
}

/// `TriggIO`/`TriggEquip`: the output, its value and the time offset.
fn output(m: &mut Machine<'_, '_>, which: Tg, name: &str, a: &[BArg]) -> R<(TriggerAction, f64)> {
    let given = |m: &Machine<'_, '_>, i: usize| a.get(i).is_some_and(|x| m.arg_given(x));
    if given(m, 7) {
        return Err(m.rerr(
            "ERR_ARGVALERR",
            format!(
                "{name} \\ProcID: IPM process ids are not modelled; give \\DOp, \\GOp or \\AOp"
            ),
        ));
    }
    if which == Tg::Equip && given(m, 9) {
        return Err(m.rerr("ERR_ARGVALERR", "TriggEquip \\Inhib is not modelled yet"));
    }
    let outputs = [
        (4, SignalKind::Do),
        (5, SignalKind::Go),
        (6, SignalKind::Ao),
    ];
    let Some(&(i, kind)) = outputs.iter().find(|(i, _)| given(m, *i)) else {
        return Err(m.rerr(
            "ERR_ARGVALERR",
            format!("{name}: no output signal (\\DOp, \\GOp or \\AOp)"),
        ));
    };
    let signal = bi::signal(m, a, i, &[kind])?;
    let value = bi::m_num(m, a, 8)?;
    if kind == SignalKind::Do && value != 0.0 && value != 1.0 {
        return Err(m.rerr(
            "ERR_ARGVALERR",
            format!("{name}: a digital output is set to 0 or 1, not {value}"),
        ));
    }
    let extra = bi::m_num(m, a, if which == Tg::Io { 9 } else { 3 })?;
    if !extra.is_finite() {
        return Err(m.rerr(
            "ERR_ARGVALERR",
            format!("{name}: the delay {extra} must be a finite number"),
        ));
    }
    if which == Tg::Io && extra < 0.0 {
        return Err(m.rerr(
            "ERR_ARGVALERR",
            format!("TriggIO \\DODelay:={extra}: the delay must not be negative"),
        ));
    }
    let offset_s = if which == Tg::Io { extra } else { -extra };
    Ok((TriggerAction::Set { signal, value }, offset_s))
}

/// The connected interrupt number of argument `i`.
fn interrupt(m: &mut Machine<'_, '_>, a: &[BArg], i: usize) -> R<i32> {
    let x = bi::m_num(m, a, i)?;
    m.ints
        .connected(x)
        .map_err(|e| m.rerr(e.errno_name(), e.message()))
}

/// `TriggCheckIO TriggData, Distance [\Start]|[\Time], Signal, Relation, CheckValue|CheckDvalue
/// [\StopMove], Interrupt`.
fn check(m: &mut Machine<'_, '_>, a: &[BArg]) -> R<TriggerAction> {
    use SignalKind::*;
    let signal = bi::signal(m, a, 4, &[Di, Do, Ai, Ao, Gi, Go])?;
    let relation = bi::m_num(m, a, 5)?;
    if !(1.0..=6.0).contains(&relation) || relation.fract() != 0.0 {
        return Err(m.rerr(
            "ERR_ARGVALERR",
            format!("TriggCheckIO: the relation {relation} is not an opnum (LT, LTEQ, EQ, NOTEQ, GTEQ, GT)"),
        ));
    }
    // `CheckValue` or `CheckDvalue`: the one required argument in this place, num or dnum.
    let value = bi::m_num(m, a, 6)?;
    let stop = a.get(7).is_some_and(|x| m.arg_given(x));
    Ok(TriggerAction::Check(SignalCheck {
        signal,
        relation: relation as u8,
        value,
        stop,
        interrupt: interrupt(m, a, 8)?,
    }))
}

/// `MoveLSync`/`MoveJSync`/`MoveCSync`: the procedure `ProcName` becomes the routine id the motion
/// port orders at the end of the move (the argument `ProcName` then holds the id).
pub(super) fn move_sync(m: &mut Machine<'_, '_>, name: &str, args: &mut [MotionArg]) -> R<()> {
    let Some(arg) = args
        .iter_mut()
        .find(|x| x.name.is_none() && matches!(x.value, Value::Str(_)))
    else {
        return Err(m.rerr("ERR_ARGVALERR", format!("{name}: ProcName is missing")));
    };
    let proc_name = arg.value.as_str().unwrap_or_default().to_string();
    let prog = m.prog;
    let Some(rid) = prog.find_routine(&proc_name) else {
        return Err(m.rerr(
            "ERR_REFUNKPRC",
            format!("{name}: unknown procedure `{proc_name}`"),
        ));
    };
    let r = &prog.routines[rid as usize];
    if !matches!(r.kind, RoutineKindIr::Proc) || r.params.iter().any(|p| !p.optional) {
        return Err(m.rerr(
            "ERR_CALLPROC",
            format!("{name}: `{proc_name}` is not a procedure without parameters"),
        ));
    }
    *arg = MotionArg {
        name: Some("ProcName".to_string()),
        value: Value::Num(rid as f32),
    };
    m.ints.arm_motion();
    Ok(())
}

/// The trigger points the TCP passed by now: their interrupts and procedures are queued to run at
/// TRAP level.
pub(super) fn motion_events(m: &mut Machine<'_, '_>) {
    let now = m.ctl.clock.now_ns();
    let mut out = Vec::new();
    let ctl = &mut *m.ctl;
    ctl.motion.trigger_events(now, &ctl.signals, &mut out);
    for (_, event) in out {
        match event {
            TriggerEvent::Interrupt(n) => m.ints.raise(n),
            TriggerEvent::Routine(r) => m.ints.queue_routine(r),
        }
    }
}
