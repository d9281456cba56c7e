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
use crate::rapid::source::SourceMap;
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
    /// The entry routine of a task when the configuration names another one than `main`
    /// (`CAB_TASKS -Entry`): `(task, routine)`; W0202 then looks for that routine.
    pub entries: Vec<(String, String)>,
    /// The built-in table to check against; `None` is the embedded one (BASE and the embedded
    /// packages). `rapidvc check --pack-file` puts a table with the user's packages here.
    pub builtins: Option<std::sync::Arc<BuiltinTable>>,
}

impl Default for CheckOptions {
    fn default() -> Self {
        Self {
            packs: PackPolicy::Auto,
            require_main: true,
            entries: Vec::new(),
            builtins: None,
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

/// Groups loaded files into tasks and checks them.
///
/// Files of a controller backup (`RAPID/TASKn/{PROGMOD,SYSMOD}`) form the task of their folder.
/// Other files are grouped by directory into one task (`T_ROB1`), except when several of a
/// directory's files declare `PROC main`: then every file that is not a system module is a program
/// of its own, joined by the directory's system modules (`SYSMODULE`, loaded in every task), so
/// that a folder of example programs, or a driver whose servers run in separate tasks, checks as
/// it runs.
pub fn check_loaded(
    map: &SourceMap,
    units: &[LoadedUnit],
    opts: &CheckOptions,
) -> (CheckedProgram, Vec<Diagnostic>) {
    let mut tasks: Vec<TaskInput<'_>> = Vec::new();
    let mut loose: Vec<(std::path::PathBuf, Vec<&LoadedUnit>)> = Vec::new();
    for u in units {
        match &u.task {
            Some(name) => match tasks.iter_mut().find(|t| t.name.eq_ignore_ascii_case(name)) {
                Some(t) => t.units.push(&u.unit),
                None => tasks.push(TaskInput {
                    name: name.clone(),
                    units: vec![&u.unit],
                }),
            },
            None => {
                let dir = map
                    .get(u.file)
                    .and_then(|f| f.path.parent().map(|p| p.to_path_buf()))
                    .unwrap_or_default();
                match loose.iter_mut().find(|(d, _)| *d == dir) {
                    Some((_, v)) => v.push(u),
                    None => loose.push((dir, vec![u])),
                }
            }
        }
    }
    let has_main = |u: &LoadedUnit| {
        u.unit.modules.iter().flat_map(|m| &m.items).any(|i| {
            matches!(i, Item::Routine(r) if r.name.eq_name("main") && r.kind == crate::rapid::ast::RoutineKind::Proc)
        })
    };
    for (_, group) in loose {
        if group.iter().filter(|u| has_main(u)).count() <= 1 {
            tasks.push(TaskInput {
                name: DEFAULT_TASK.to_string(),
                units: group.iter().map(|u| &u.unit).collect(),
            });
            continue;
        }
        let is_sys = |u: &LoadedUnit| {
            !u.unit.modules.is_empty() && u.unit.modules.iter().all(|m| m.is_system())
        };
        let shared: Vec<&SourceUnit> = group
            .iter()
            .filter(|u| is_sys(u) && !has_main(u))
            .map(|u| &u.unit)
            .collect();
        for m in group.iter().copied().filter(|u| !is_sys(u) || has_main(u)) {
            let name = map
                .get(m.file)
                .and_then(|f| f.path.file_stem())
                .and_then(|s| s.to_str())
                .unwrap_or(DEFAULT_TASK)
                .to_string();
            let mut units = vec![&m.unit];
            units.extend(shared.iter().copied());
            tasks.push(TaskInput { name, units });
        }
    }
    check_tasks(&tasks, opts)
}

/// Checks a program of several tasks against the embedded built-in table.
pub fn check_tasks(
    tasks: &[TaskInput<'_>],
    opts: &CheckOptions,
) -> (CheckedProgram, Vec<Diagnostic>) {
    match &opts.builtins {
        Some(table) => check_tasks_with(table, tasks, opts),
        None => check_tasks_with(builtins::table(), tasks, opts),
    }
}

/// Checks units that form one task like [`check_program`], on the calling thread only (for
/// comparisons: large tasks are otherwise checked on two threads, with the same result).
pub fn check_program_on_one_thread(units: &[SourceUnit]) -> (CheckedProgram, Vec<Diagnostic>) {
    let tasks = [TaskInput {
        name: DEFAULT_TASK.to_string(),
        units: units.iter().collect(),
    }];
    check_tasks_on(builtins::table(), &tasks, &CheckOptions::default(), false)
}

/// Checks a program against a given built-in table (for user-supplied packages).
pub fn check_tasks_with(
    bt: &BuiltinTable,
    tasks: &[TaskInput<'_>],
    opts: &CheckOptions,
) -> (CheckedProgram, Vec<Diagnostic>) {
    check_tasks_on(bt, tasks, opts, true)
}

/// The checker driver; the bodies of a large task are checked on two threads if `parallel`.
fn check_tasks_on(
    bt: &BuiltinTable,
    tasks: &[TaskInput<'_>],
    opts: &CheckOptions,
    parallel: bool,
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
        c.collect(t, parallel);
        c.check_bodies(t, parallel);
        program.tasks.push(c.finish(t.name.clone()));
    }
    // PERS data of the same name is one object shared by the tasks: its type must agree.
    let mut shared: NameMap<(String, crate::rapid::ast::Span, String)> = NameMap::default();
    for task in &program.tasks {
        for d in &task.data {
            if d.storage != Storage::Pers || d.task_local || d.local || d.ty.is_error() {
                continue;
            }
            let ty = task.types.display(types::Ty {
                id: task.types.canonical(d.ty.id),
                dims: d.ty.dims,
            });
            match shared.get(&d.name) {
                Some((first_ty, first_span, first_task)) if *first_ty != ty => {
                    diags.push(
                        Diagnostic::error(
                            "E0315",
                            d.decl,
                            format!(
                                "PERS `{}` is `{ty}` in task `{}` but `{first_ty}` in task `{first_task}`",
                                d.name, task.name
                            ),
                        )
                        .with_label(*first_span, "declared here")
                        .with_help("persistents with the same name are one object in all tasks; use the same type, or `TASK PERS` for task-local data"),
                    );
                }
                Some(_) => {}
                None => shared.insert(&d.name, (ty, d.decl, task.name.clone())),
            }
        }
    }
    // A system module shared by several tasks reports its problems once.
    let mut seen = std::collections::HashSet::new();
    diags.retain(|d| {
        seen.insert((
            d.code,
            d.span.file,
            d.span.start,
            d.span.end,
            d.message.clone(),
        ))
    });
    (program, diags)
}

pub use checker::signature_help;

#[cfg(test)]
mod tests;
