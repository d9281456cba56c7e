//! The RAPID checker: name resolution, types, aggregates and built-in signatures.
//!
//! What it does: per task it collects the modules' types, data and routines (global, `LOCAL`,
//! routine scope; case-insensitive), then checks every declaration, initialiser, statement,
//! expression and call against the type model ([`types`]) and the built-in table ([`builtins`],
//! read from data files so option packages can be added). All problems are reported at once as
//! [`Diagnostic`]s with the codes listed in [`codes::CODES`].
//!
//! What it does not do: evaluate anything (array sizes are only checked to be constant), know the
//! controller's I/O configuration (an undeclared name passed where a signal is expected is taken as
//! a configured signal and listed in [`CheckedTask::io_signals`]), or check across tasks beyond
//! the sharing of PERS names.
//!
//! Semantic decisions (from the RAPID manuals where they are explicit):
//! - An IN parameter is a routine variable: it may be assigned and passed on as VAR or INOUT.
//! - `num` and `dnum` mix in arithmetic (the result is `dnum` unless both are `num`) and convert
//!   into each other on assignment; reference parameters (VAR, INOUT, PERS) need the exact type.
//! - An alias is interchangeable with its base type.
//! - Option packages: with [`PackPolicy::Auto`] (the default) a package's routines, types and data
//!   are accepted and one warning `W0203` per package names the controller option the program
//!   needs; with [`PackPolicy::Only`] a package that is not listed gives error `E0211`.

pub mod builtins;
mod checker;
pub mod codes;
pub mod names;
pub mod program;
pub mod types;

pub use program::{
    CheckedProgram, CheckedTask, DataId, DataSym, IoSignal, ModuleInfo, RoutineId, RoutineKind,
    RoutineSym, Symbol,
};

use crate::rapid::ast::{Item, SourceUnit, Storage};
use crate::rapid::diag::Diagnostic;
use crate::rapid::parser::LoadedUnit;
use builtins::BuiltinTable;
use names::NameMap;

/// Which option packages the program may use.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum PackPolicy {
    /// Every package is available; each one used gives a warning naming it.
    #[default]
    Auto,
    /// Only the named packages (BASE is always available).
    Only(Vec<String>),
}

/// Options of a check run.
#[derive(Debug, Clone)]
pub struct CheckOptions {
    pub packs: PackPolicy,
    /// Warn (W0202) when a task with program modules has no `main` procedure.
    pub require_main: bool,
}

impl Default for CheckOptions {
    fn default() -> Self {
        Self {
            packs: PackPolicy::Auto,
            require_main: true,
        }
    }
}

/// The source units of one task.
#[derive(Debug, Clone)]
pub struct TaskInput<'a> {
    pub name: String,
    pub units: Vec<&'a SourceUnit>,
}

/// The task name used when files do not come from a controller backup.
pub const DEFAULT_TASK: &str = "T_ROB1";

/// Checks units that form one task (`T_ROB1`) with the default options.
pub fn check_program(units: &[SourceUnit]) -> (CheckedProgram, Vec<Diagnostic>) {
    check_tasks(
        &[TaskInput {
            name: DEFAULT_TASK.to_string(),
            units: units.iter().collect(),
        }],
        &CheckOptions::default(),
    )
}

/// Checks loaded files grouped by their task (files outside a backup's `TASKn` folders form `T_ROB1`).
pub fn check_loaded(
    units: &[LoadedUnit],
    opts: &CheckOptions,
) -> (CheckedProgram, Vec<Diagnostic>) {
    let mut tasks: Vec<TaskInput<'_>> = Vec::new();
    for u in units {
        let name = u.task.as_deref().unwrap_or(DEFAULT_TASK);
        match tasks.iter_mut().find(|t| t.name.eq_ignore_ascii_case(name)) {
            Some(t) => t.units.push(&u.unit),
            None => tasks.push(TaskInput {
                name: name.to_string(),
                units: vec![&u.unit],
            }),
        }
    }
    check_tasks(&tasks, opts)
}

/// Checks a program of several tasks against the embedded built-in table.
pub fn check_tasks(
    tasks: &[TaskInput<'_>],
    opts: &CheckOptions,
) -> (CheckedProgram, Vec<Diagnostic>) {
    check_tasks_with(builtins::table(), tasks, opts)
}

/// Checks a program against a given built-in table (for user-supplied packages).
pub fn check_tasks_with(
    bt: &BuiltinTable,
    tasks: &[TaskInput<'_>],
    opts: &CheckOptions,
) -> (CheckedProgram, Vec<Diagnostic>) {
    // PERS names with an initial value anywhere in the program: a PERS without value refers to one.
    let mut pers_with_init: NameMap<()> = NameMap::default();
    for t in tasks {
        for u in &t.units {
            for m in &u.modules {
                for item in &m.items {
                    if let Item::Data(d) = item
                        && d.storage == Storage::Pers
                        && d.init.is_some()
                    {
                        pers_with_init.insert(&d.name.name, ());
                    }
                }
            }
        }
    }
    let mut diags = Vec::new();
    let mut program = CheckedProgram::default();
    for t in tasks {
        let mut c = checker::TaskChecker::new(bt, opts, &mut diags, &pers_with_init);
        c.collect(t);
        c.check_bodies(t);
        program.tasks.push(c.finish(t.name.to_string()));
    }
    (program, diags)
}

pub use checker::signature_help;
