//! The checked program: per task the symbol tables with resolved types, for the interpreter.

use super::builtins::{ParamGroup, Signature};
use super::names::NameMap;
use super::types::{Ty, TypeId, TypeTable};
use crate::rapid::ast::{FileId, Span, Storage};

/// Index of module-level data in [`CheckedTask::data`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct DataId(pub u32);

/// Index of a routine in [`CheckedTask::routines`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct RoutineId(pub u32);

/// What a module-level name refers to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Symbol {
    Data(DataId),
    Routine(RoutineId),
}

/// Module-level data declared by the program.
#[derive(Debug, Clone, PartialEq)]
pub struct DataSym {
    pub name: String,
    pub ty: Ty,
    pub storage: Storage,
    /// Index into [`CheckedTask::modules`].
    pub module: usize,
    /// `LOCAL` data is visible in its module only.
    pub local: bool,
    /// `TASK PERS`: not shared with other tasks.
    pub task_local: bool,
    pub has_init: bool,
    pub decl: Span,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RoutineKind {
    Proc,
    Func,
    Trap,
}

/// A routine declared by the program, with its parameters as a [`Signature`].
#[derive(Debug, Clone, PartialEq)]
pub struct RoutineSym {
    pub name: String,
    pub kind: RoutineKind,
    /// Shared so that checking a call does not copy the parameter list.
    pub sig: std::sync::Arc<Signature>,
    pub module: usize,
    pub local: bool,
    pub decl: Span,
    /// Position of the routine in its module: `(unit index, module index, item index)`.
    pub item: (usize, usize, usize),
}

impl RoutineSym {
    pub fn params(&self) -> &[ParamGroup] {
        &self.sig.params
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct ModuleInfo {
    pub name: String,
    pub file: FileId,
    /// Position in the input: `(unit index, module index within the unit)`.
    pub unit: usize,
    pub index: usize,
    pub system: bool,
}

/// An I/O signal the program uses without declaring it (it comes from the controller's I/O configuration).
#[derive(Debug, Clone, PartialEq)]
pub struct IoSignal {
    pub name: String,
    pub ty: TypeId,
    pub first_use: Span,
}

/// One checked task.
#[derive(Debug, Clone)]
pub struct CheckedTask {
    pub name: String,
    /// Built-in types followed by the task's RECORD and ALIAS types.
    pub types: TypeTable,
    pub modules: Vec<ModuleInfo>,
    pub data: Vec<DataSym>,
    pub routines: Vec<RoutineSym>,
    pub io_signals: Vec<IoSignal>,
    /// Names of the option packages the task uses.
    pub packs_used: Vec<String>,
    pub(crate) globals: NameMap<Symbol>,
    pub(crate) locals: Vec<NameMap<Symbol>>,
    pub(crate) local_types: Vec<NameMap<TypeId>>,
}

impl CheckedTask {
    /// Resolves a module-level name as seen from inside `module` (LOCAL first, then global).
    pub fn lookup(&self, module: usize, name: &str) -> Option<Symbol> {
        self.locals
            .get(module)
            .and_then(|m| m.get(name))
            .or_else(|| self.globals.get(name))
            .copied()
    }

    pub fn data_sym(&self, id: DataId) -> Option<&DataSym> {
        self.data.get(id.0 as usize)
    }

    pub fn routine_sym(&self, id: RoutineId) -> Option<&RoutineSym> {
        self.routines.get(id.0 as usize)
    }

    /// A routine visible from `module` by name.
    pub fn routine(&self, module: usize, name: &str) -> Option<&RoutineSym> {
        match self.lookup(module, name)? {
            Symbol::Routine(id) => self.routine_sym(id),
            Symbol::Data(_) => None,
        }
    }

    /// A type visible from `module` by name (LOCAL types first).
    pub fn type_named(&self, module: usize, name: &str) -> Option<TypeId> {
        self.local_types
            .get(module)
            .and_then(|m| m.get(name).copied())
            .or_else(|| self.types.lookup(name))
    }

    /// Number of routines, for summaries.
    pub fn routine_count(&self) -> usize {
        self.routines.len()
    }
}

/// The result of checking: every task with its resolved symbols.
#[derive(Debug, Clone, Default)]
pub struct CheckedProgram {
    pub tasks: Vec<CheckedTask>,
}

impl CheckedProgram {
    pub fn task(&self, name: &str) -> Option<&CheckedTask> {
        self.tasks
            .iter()
            .find(|t| t.name.eq_ignore_ascii_case(name))
    }
}
