//! Data by name and semaphores: `GetDataVal`, `SetDataVal`, `CallByVar`, `IsPers`, `IsVar`,
//! `TestAndSet` and `WaitTestAndSet`.
//!
//! Semantics from the ABB "Technical reference manual - RAPID Instructions, Functions and Data
//! types" (entries named at each routine). Decisions where the manual is silent or not at hand:
//! - `GetDataVal`/`SetDataVal` reach module data (and the BASE data) by name, any letter case;
//!   routine data is not reachable by name. An unknown name and writing a constant are
//!   ERR_SYM_ACCESS; a value of another type is ERR_ARGVALERR. `\TaskRef` and `\TaskName` stop
//!   the task as unsupported; `\Block` reaches the datum `GetNextSym` found last.
//! - `SetDataSearch` and `SetAllDataVal` search the module data (and the BASE data and the I/O
//!   signals) in declaration order; routine data is not searched, and `\InRout` stops the task as
//!   unsupported. The `\Object` pattern is a regular expression matched without regard to
//!   letter case, as RAPID names are; a bad pattern is ERR_ARGVALERR. The type is compared with
//!   the data's type after aliases are resolved (an `ALIAS num level` datum is found as `num`),
//!   and `\TypeMod` is not checked. `\Hidden` changes nothing: no data are hidden.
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
    SetDataSearch,
    GetNextSym,
    SetAllDataVal,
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
    (
        D::SetDataSearch,
        "PROC SetDataSearch(string Type, \\string TypeMod, \\string Object, \\switch PersSym | \\switch VarSym | \\switch ConstSym, \\switch InTask | \\string InMod, \\string InRout, \\switch GlobalSym | \\switch LocalSym, INOUT datapos DataPos)",
    ),
    (
        D::GetNextSym,
        "bool GetNextSym(INOUT string Object, INOUT datapos Block, \\switch Recursive)",
    ),
    (
        D::SetAllDataVal,
        "PROC SetAllDataVal(string Type, \\string TypeMod, \\string Object, \\switch Hidden, anytype Value)",
    ),
];

/// `datapos` as the interpreter declares it: the search (`Machine::searches`, counted from 1; 0
/// is no search) and how many of its data `GetNextSym` has given.
pub const DATAPOS_DECL: &str = "RECORD datapos\n    num search;\n    num pos;\nENDRECORD";

/// Polls of a `WaitTestAndSet` that nothing can release before it reports a deadlock (one hour
/// of virtual time at 0.1 s).
const MAX_IDLE_POLLS: u32 = 36_000;

pub(crate) fn call(m: &mut Machine<'_, '_>, d: D, a: &[BArg]) -> R<Option<Value>> {
    match d {
        D::GetDataVal | D::SetDataVal => {
            if (2..=3).any(|i| a.get(i).is_some_and(|x| m.arg_given(x))) {
                let message =
                    format!("{d:?} with \\TaskRef or \\TaskName is not supported by rapidvc");
                return Err(m.stop_with(message));
            }
            let name = m_str(m, a, 0)?;
            let prog = m.prog;
            let found = if a.get(1).is_some_and(|x| m.arg_given(x)) {
                // \Block: the datum GetNextSym found last, if it has this name.
                let (search, pos) = datapos(m, a, 1)?;
                m.searches
                    .get(search.wrapping_sub(1))
                    .and_then(|s| s.get(pos.wrapping_sub(1)))
                    .map(|&slot| slot as usize)
                    .filter(|&slot| prog.globals[slot].name.eq_ignore_ascii_case(&name))
            } else {
                prog.globals
                    .iter()
                    .position(|g| g.name.eq_ignore_ascii_case(&name))
            };
            let Some(slot) = found else {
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
        // SetDataSearch: starts a search of the data by type and name; DataPos keeps it for
        // GetNextSym. A datapos that holds a search already gets its search replaced.
        D::SetDataSearch => {
            let found = select_data(m, a, d)?;
            let (old, _) = datapos(m, a, 11)?;
            let id = if (1..=m.searches.len()).contains(&old) {
                m.searches[old - 1] = found;
                old
            } else {
                m.searches.push(found);
                m.searches.len()
            };
            let p = place(m, a, 11)?;
            m.store(
                &p,
                Value::Record(Box::new([Value::Num(id as f32), Value::Num(0.0)])),
            );
            Ok(None)
        }
        // GetNextSym: the name of the next datum of the search in Object, and TRUE; FALSE when
        // no datum is left. `\Recursive` (searching the modules a routine reaches) changes
        // nothing here, since every module's data is searched.
        D::GetNextSym => {
            let (search, pos) = datapos(m, a, 1)?;
            let Some(list) = m.searches.get(search.wrapping_sub(1)) else {
                return Err(m.rerr(
                    "ERR_ARGVALERR",
                    "GetNextSym needs a datapos that SetDataSearch has set",
                ));
            };
            let Some(&slot) = list.get(pos) else {
                return Ok(Some(Value::Bool(false)));
            };
            let name = Value::str(&m.prog.globals[slot as usize].name);
            let p = place(m, a, 0)?;
            m.store(&p, name);
            let p = place(m, a, 1)?;
            m.store(
                &p,
                Value::Record(Box::new([
                    Value::Num(search as f32),
                    Value::Num((pos + 1) as f32),
                ])),
            );
            Ok(Some(Value::Bool(true)))
        }
        // SetAllDataVal: the value goes to every variable and persistent of the type whose
        // name matches; constants are left as they are. A value of another type is
        // ERR_ARGVALERR.
        D::SetAllDataVal => {
            let v = super::bi::arg(m, a, 4)?.unwrap_or(Value::Unit);
            for slot in select_data(m, a, d)? {
                let prog = m.prog;
                if prog.globals[slot as usize].constant {
                    continue;
                }
                if !same_shape(&v, &m.mem[slot as usize]) {
                    return Err(m.rerr(
                        "ERR_ARGVALERR",
                        format!(
                            "SetAllDataVal: the value has another type than `{}`",
                            prog.globals[slot as usize].name
                        ),
                    ));
                }
                m.mem[slot as usize] = v.clone();
            }
            Ok(None)
        }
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

/// The search and position of a `datapos` argument.
fn datapos(m: &mut Machine<'_, '_>, a: &[BArg], i: usize) -> R<(usize, usize)> {
    let p = place(m, a, i)?;
    let v = m.get(&p);
    let num = |k: usize| v.child(k).and_then(Value::as_f64).unwrap_or(0.0) as usize;
    Ok((num(0), num(1)))
}

/// The module data that `SetDataSearch` (`with_storage`) or `SetAllDataVal` select, as slots
/// in declaration order. Arguments: 0 Type, 1 TypeMod, 2 Object; for SetDataSearch 3-5 the
/// storage switches, 6 InTask, 7 InMod, 8 InRout, 9 GlobalSym, 10 LocalSym.
fn select_data(m: &mut Machine<'_, '_>, a: &[BArg], d: D) -> R<Vec<u32>> {
    let given = |m: &Machine<'_, '_>, i: usize| a.get(i).is_some_and(|x| m.arg_given(x));
    let ty = m_str(m, a, 0)?;
    let pattern = if given(m, 2) {
        let text = m_str(m, a, 2)?;
        match regex::RegexBuilder::new(&text)
            .case_insensitive(true)
            .build()
        {
            Ok(r) => Some(r),
            Err(e) => {
                return Err(m.rerr(
                    "ERR_ARGVALERR",
                    format!("{d:?}: \\Object \"{text}\" is not a regular expression: {e}"),
                ));
            }
        }
    } else {
        None
    };
    let search = d == D::SetDataSearch;
    if search && given(m, 8) {
        return Err(m.stop_with(
            "SetDataSearch \\InRout is not supported by rapidvc: routine data is not searched"
                .to_string(),
        ));
    }
    let (pers, var, cons) = (
        search && given(m, 3),
        search && given(m, 4),
        search && given(m, 5),
    );
    let in_mod = if search && given(m, 7) {
        Some(m_str(m, a, 7)?)
    } else {
        None
    };
    let (global, local) = (search && given(m, 9), search && given(m, 10));
    let prog = m.prog;
    let is_pers = |slot: u32| prog.pers_decls.iter().any(|&(_, s)| s == slot);
    let mut out = Vec::new();
    for (slot, g) in prog.globals.iter().enumerate() {
        let slot = slot as u32;
        let scalar = super::types::TyA::scalar(g.ty.ty);
        let name_ok = prog
            .types
            .name(scalar)
            .to_string()
            .eq_ignore_ascii_case(&ty)
            && pattern.as_ref().is_none_or(|r| r.is_match(&g.name));
        let storage_ok = if pers {
            is_pers(slot)
        } else if var {
            !g.constant && !is_pers(slot)
        } else if cons {
            g.constant
        } else {
            true
        };
        let module_ok = in_mod
            .as_deref()
            .is_none_or(|mname| g.module.eq_ignore_ascii_case(mname));
        let scope_ok = (!global || !g.local) && (!local || g.local);
        if name_ok && storage_ok && module_ok && scope_ok {
            out.push(slot);
        }
    }
    Ok(out)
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
