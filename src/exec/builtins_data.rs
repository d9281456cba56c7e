//! Data by name and semaphores: `GetDataVal`, `SetDataVal`, `CallByVar`, `IsPers`, `IsVar`,
//! `TestAndSet` and `WaitTestAndSet`.
//!
//! Semantics from the ABB "Technical reference manual - RAPID Instructions, Functions and Data
//! types" (entries named at each routine). Decisions where the manual is silent or not at hand:
//! - `GetDataVal`/`SetDataVal` reach module data (and the BASE data) by name, any letter case;
//!   routine data is not reachable by name. An unknown name and writing a constant are
//!   ERR_SYM_ACCESS; a value of another type is ERR_ARGVALERR. `\Block`, `\TaskRef` and
//!   `\TaskName` stop the task as unsupported.
//! - `WaitTestAndSet` waits as `WaitUntil TestAndSet(Object)` does, polling every 0.1 s of
//!   virtual time, so another task or a TRAP can release the object.

use super::bi::{m_num, m_str, place};
use super::interp::{Machine, R};
use super::ir::{BArg, LArg};
use super::value::Value;
use crate::controller::clock::s_to_ns;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum D {
    GetDataVal,
    SetDataVal,
    CallByVar,
    IsPers,
    IsVar,
    TestAndSet,
    WaitTestAndSet,
}

/// The signatures, in the form of `builtins::TABLE`.
pub const TABLE: &[(D, &str)] = &[
    (
        D::GetDataVal,
        "PROC GetDataVal(string Object, \\INOUT anytype Block | \\num TaskRef | \\string TaskName, INOUT anytype Value)",
    ),
    (
        D::SetDataVal,
        "PROC SetDataVal(string Object, \\INOUT anytype Block | \\num TaskRef | \\string TaskName, anytype Value)",
    ),
    (D::CallByVar, "PROC CallByVar(string Name, num Number)"),
    (D::IsPers, "bool IsPers(INOUT anytype DatObj)"),
    (D::IsVar, "bool IsVar(INOUT anytype DatObj)"),
    (D::TestAndSet, "bool TestAndSet(INOUT bool Object)"),
    (D::WaitTestAndSet, "PROC WaitTestAndSet(INOUT bool Object)"),
];

/// Polls of a `WaitTestAndSet` that nothing can release before it reports a deadlock (one hour
/// of virtual time at 0.1 s).
const MAX_IDLE_POLLS: u32 = 36_000;

pub(crate) fn call(m: &mut Machine<'_, '_>, d: D, a: &[BArg]) -> R<Option<Value>> {
    match d {
        D::GetDataVal | D::SetDataVal => {
            if (1..=3).any(|i| a.get(i).is_some_and(|x| m.arg_given(x))) {
                let message = format!(
                    "{d:?} with \\Block, \\TaskRef or \\TaskName is not supported by rapidvc"
                );
                return Err(m.stop_with(message));
            }
            let name = m_str(m, a, 0)?;
            let prog = m.prog;
            let Some(slot) = prog
                .globals
                .iter()
                .position(|g| g.name.eq_ignore_ascii_case(&name))
            else {
                return Err(m.rerr(
                    "ERR_SYM_ACCESS",
                    format!("{d:?}: no data object `{name}` in the task's modules"),
                ));
            };
            let stored = m.mem[slot].clone();
            if d == D::GetDataVal {
                let p = place(m, a, 4)?;
                if !same_shape(m.get(&p), &stored) {
                    return Err(m.rerr(
                        "ERR_ARGVALERR",
                        format!("GetDataVal: `{name}` has another type than the variable"),
                    ));
                }
                m.store(&p, stored);
            } else {
                if prog.globals[slot].constant {
                    return Err(m.rerr(
                        "ERR_SYM_ACCESS",
                        format!("SetDataVal: `{name}` is a constant"),
                    ));
                }
                let v = super::bi::arg(m, a, 4)?.unwrap_or(Value::Unit);
                if !same_shape(&v, &stored) {
                    return Err(m.rerr(
                        "ERR_ARGVALERR",
                        format!("SetDataVal: the value has another type than `{name}`"),
                    ));
                }
                m.mem[slot] = v;
            }
            Ok(None)
        }
        // CallByVar: calls the procedure named `Name` followed by `Number` (`proc` and 3 call
        // `proc3`), without arguments; ERR_REFUNKPRC and ERR_CALLPROC as a late-bound call.
        D::CallByVar => {
            let name = m_str(m, a, 0)?;
            let n = m_num(m, a, 1)?;
            if n.fract() != 0.0 || n < 0.0 {
                return Err(m.rerr(
                    "ERR_ARGVALERR",
                    format!("CallByVar number {n} is not a whole number of 0 or more"),
                ));
            }
            let full = format!("{name}{n}");
            let no_args: &[LArg] = &[];
            m.late_call_named(&full, no_args)?;
            Ok(None)
        }
        // IsPers / IsVar: whether the actual argument behind an INOUT parameter is a
        // persistent or a variable.
        D::IsPers | D::IsVar => {
            let p = place(m, a, 0)?;
            let prog = m.prog;
            let global = (p.slot as usize) < prog.globals.len();
            let pers = global && prog.pers_decls.iter().any(|(_, s)| *s == p.slot);
            let constant = global && prog.globals[p.slot as usize].constant;
            let v = if d == D::IsPers {
                pers
            } else {
                !pers && !constant
            };
            Ok(Some(Value::Bool(v)))
        }
        // TestAndSet: if the object is FALSE it becomes TRUE and the result is TRUE (the
        // semaphore is taken); if it is TRUE already the result is FALSE.
        D::TestAndSet => Ok(Some(Value::Bool(test_and_set(m, a)?))),
        D::WaitTestAndSet => {
            let mut idle = 0u32;
            while !test_and_set(m, a)? {
                let quiet = m.ctl.signals.next_change_ns().is_none()
                    && m.next_interrupt_ns().is_none()
                    && !m.ctl.has_tasks();
                if quiet {
                    idle += 1;
                    if idle > MAX_IDLE_POLLS {
                        return Err(m.deadlock(
                            "WaitTestAndSet: the object stays TRUE and no task or TRAP can reset it; it would wait forever",
                        ));
                    }
                }
                let next = m.ctl.clock.now_ns() + s_to_ns(0.1);
                m.wait_to(next)?;
            }
            Ok(None)
        }
    }
}

fn test_and_set(m: &mut Machine<'_, '_>, a: &[BArg]) -> R<bool> {
    let p = place(m, a, 0)?;
    let taken = m.get(&p).as_bool() == Some(true);
    if !taken {
        m.store(&p, Value::Bool(true));
    }
    Ok(!taken)
}

/// Whether two values are of one type as far as their shape shows: the same kind of atom, or
/// records and arrays of the same size whose parts have one shape.
fn same_shape(a: &Value, b: &Value) -> bool {
    match (a, b) {
        (Value::Record(x), Value::Record(y)) => {
            x.len() == y.len() && x.iter().zip(y.iter()).all(|(p, q)| same_shape(p, q))
        }
        (Value::Array(x), Value::Array(y)) => {
            x.ndims == y.ndims
                && x.dims == y.dims
                && x.elems
                    .iter()
                    .zip(y.elems.iter())
                    .all(|(p, q)| same_shape(p, q))
        }
        _ => std::mem::discriminant(a) == std::mem::discriminant(b),
    }
}
