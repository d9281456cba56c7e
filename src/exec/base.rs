//! The BASE module: predefined record types, aliases and data, loaded before the program's
//! modules, as the controller's own system modules are.
//!
//! One source of truth: the module is generated from the BASE package of the checker's built-in
//! table (`rapid/builtins/base.toml`), so the checker and the interpreter know the same names
//! with the same values (`ERR_*` numbers included). Types the interpreter does not model (opaque
//! system types such as `mecunit` or `iodev`), and data and records built on them, are left out;
//! [`unmodelled_types`] says which, and using them is a load error naming them.

use super::types::{Ty, TyA, TypeRegistry};
use super::value::Value;
use crate::rapid::check::builtins::{BuiltinTable, ConstValue, PredefStorage};
use crate::rapid::check::types::TypeKind;

/// Types the interpreter models natively, before any record or alias of the BASE package.
const NATIVE: &[&str] = &[
    "num", "dnum", "bool", "string", "clock", "rawbytes", "iodev", "dir", "switch", "signaldi",
    "signaldo", "signalai", "signalao", "signalgi", "signalgo",
];

/// The BASE package's types the interpreter can represent, in table order.
struct Selection {
    /// RAPID declarations of records and aliases.
    types: Vec<String>,
    /// Type names left out.
    unmodelled: Vec<String>,
}

fn select(table: &BuiltinTable) -> Selection {
    let tt = &table.types;
    let mut known: std::collections::HashSet<String> =
        NATIVE.iter().map(|n| n.to_string()).collect();
    // A `loadsession` is a handle the interpreter keeps as it keeps an `iodev` (`modules.rs`).
    known.insert("loadsession".to_string());
    let mut types = Vec::new();
    let mut unmodelled = Vec::new();
    for (_, def) in tt.iter() {
        if def.pack.is_some()
            || def.decl.is_some()
            || known.contains(&def.name.to_ascii_lowercase())
        {
            continue;
        }
        let name_of = |id| tt.name(id).to_ascii_lowercase();
        let decl = match &def.kind {
            TypeKind::Record(fields) if fields.iter().all(|f| known.contains(&name_of(f.ty))) => {
                let fields: Vec<String> = fields
                    .iter()
                    .map(|f| format!("{} {};", tt.name(f.ty), f.name))
                    .collect();
                Some(format!(
                    "RECORD {}\n    {}\nENDRECORD",
                    def.name,
                    fields.join(" ")
                ))
            }
            TypeKind::Alias(t) if known.contains(&name_of(*t)) => {
                Some(format!("ALIAS {} {};", tt.name(*t), def.name))
            }
            // World-zone shapes are private system data; the interpreter keeps them as a record
            // the program cannot see into (`world_zones.rs`).
            _ if def.name.eq_ignore_ascii_case("shapedata") => {
                Some(super::world_zones::SHAPEDATA_DECL.to_string())
            }
            // The event of an IError TRAP: the number of the event-log message
            // (`builtins_errors.rs`), which the program cannot see either.
            _ if def.name.eq_ignore_ascii_case("trapdata") => {
                Some(super::builtins_errors::TRAPDATA_DECL.to_string())
            }
            _ if def.name.eq_ignore_ascii_case("triggdata") => {
                Some(super::trigg::TRIGGDATA_DECL.to_string())
            }
            _ if def.name.eq_ignore_ascii_case("datapos") => {
                Some(super::builtins_data::DATAPOS_DECL.to_string())
            }
            // A mechanical unit is known by its name (`builtins_tasks.rs`).
            _ if def.name.eq_ignore_ascii_case("mecunit") => {
                Some(super::builtins_tasks::MECUNIT_DECL.to_string())
            }
            _ => None,
        };
        match decl {
            Some(d) => {
                types.push(d);
                known.insert(def.name.to_ascii_lowercase());
            }
            None => unmodelled.push(def.name.clone()),
        }
    }
    Selection { types, unmodelled }
}

/// The text of the BASE module: the records and aliases of the BASE package. Its data are not
/// parsed from text but given to the lowering as values ([`predefined_data`]), which keeps the
/// start-up of every run short.
pub fn base_module_source() -> String {
    let sel = select(crate::rapid::check::builtins::table());
    let mut s = String::from("MODULE BASE(SYSMODULE)\n");
    for t in &sel.types {
        s.push_str(t);
        s.push('\n');
    }
    s.push_str("ENDMODULE\n");
    s
}

/// The names of BASE types the interpreter leaves out because it does not model them (opaque
/// system types, and records built on them); data of these types are left out too.
pub fn unmodelled_types() -> Vec<String> {
    select(crate::rapid::check::builtins::table()).unmodelled
}

/// One predefined datum as the interpreter stores it.
pub struct Predef {
    pub name: &'static str,
    pub ty: TyA,
    pub constant: bool,
    pub value: Value,
}

/// The BASE package's data whose types `types` (which holds the BASE module's records and
/// aliases) knows, with their values; data without a value start at their type's default.
/// `Err` names a datum whose value does not fit its type (the tests rule this out).
pub fn predefined_data(types: &TypeRegistry) -> Result<Vec<Predef>, String> {
    let table = crate::rapid::check::builtins::table();
    let mut out = Vec::new();
    for d in table.predefined_data().iter().filter(|d| d.pack == "base") {
        let Some(ty) = types.lookup(table.types.name(d.ty)) else {
            continue;
        };
        let value = match &d.value {
            Some(v) => value_of(types, ty, v).ok_or_else(|| {
                format!(
                    "the BASE datum `{}` has a value that does not fit its type",
                    d.name
                )
            })?,
            None if table.types.name(d.ty).eq_ignore_ascii_case("mecunit") => {
                // The predefined units carry their names; ROB_ID is the task's own robot, which
                // in rapidvc's task plans (one robot) is always ROB_1.
                let unit = if d.name.eq_ignore_ascii_case("ROB_ID") {
                    "ROB_1"
                } else {
                    d.name.as_str()
                };
                Value::Record(Box::new([Value::str(unit)]))
            }
            None => types.default_value(ty),
        };
        out.push(Predef {
            name: &d.name,
            ty: TyA::scalar(ty),
            constant: d.storage == PredefStorage::Const,
            value,
        });
    }
    Ok(out)
}

/// A table value as a value of type `ty`.
fn value_of(types: &TypeRegistry, ty: Ty, v: &ConstValue) -> Option<Value> {
    Some(match (ty, v) {
        (Ty::Num, ConstValue::Num(x)) => Value::Num(*x as f32),
        (Ty::Dnum, ConstValue::Num(x)) => Value::Dnum(*x),
        (Ty::Bool, ConstValue::Bool(b)) => Value::Bool(*b),
        (Ty::Str, ConstValue::Str(s)) => Value::str(s),
        (Ty::Record(id), ConstValue::Aggregate(items)) => {
            let fields = &types.record(id).fields;
            if fields.len() != items.len() {
                return None;
            }
            Value::Record(
                fields
                    .iter()
                    .zip(items)
                    .map(|((_, _, t), v)| value_of(types, *t, v))
                    .collect::<Option<_>>()?,
            )
        }
        _ => return None,
    })
}
