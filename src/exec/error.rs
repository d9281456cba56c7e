//! Run-time errors: RAPID errors (with an `ERRNO` that `ERROR` handlers can catch) and the fatal
//! conditions that stop the task outright.
//!
//! Error numbers: programs compare `ERRNO` with the `ERR_*` constants by name, so the numbers
//! are our own stable numbering (from 41001, in `rapid/builtins/base.toml`), not the controller's.
//! `BookErrNo` books numbers from [`FIRST_BOOKED_ERRNO`] upwards; both stay out of the way of the
//! 1–90 range programs `RAISE` literally.

use std::fmt;

use crate::controller::MotionFailure;
use crate::pendant::PendantError;
use crate::rapid::ast::Span;

/// The errors the interpreter raises, by name, with what it raises them for. Their numbers come
/// from the BASE package of the built-in table (`rapid/builtins/base.toml`), the one numbering the
/// checker and the interpreter share.
pub const RAISED: &[(&str, &str)] = &[
    (
        "ERR_ALRDYCNT",
        "the interrupt variable is already connected",
    ),
    (
        "ERR_ARGNOTPER",
        "the argument is not a persistent reference",
    ),
    ("ERR_ARGVALERR", "argument value error"),
    (
        "ERR_CALLPROC",
        "procedure call error at run time (late binding)",
    ),
    ("ERR_DIVZERO", "division by zero"),
    (
        "ERR_EXCRTYMAX",
        "the maximum number of RETRY attempts was exceeded",
    ),
    ("ERR_INT_MAXVAL", "the integer value is too large"),
    ("ERR_INT_NOTVAL", "the value is not an integer"),
    (
        "ERR_NOTPRES",
        "a parameter is used whose argument was not given",
    ),
    (
        "ERR_NO_ALIASIO_DEF",
        "the signal variable is not connected to a signal",
    ),
    ("ERR_NUM_LIMIT", "the value is outside the range of num"),
    (
        "ERR_OUTOFBND",
        "the array index is outside the array's bounds",
    ),
    ("ERR_OVERFLOW", "clock overflow"),
    (
        "ERR_REFUNKPRC",
        "reference to an unknown procedure (late binding)",
    ),
    ("ERR_STRTOOLNG", "the string is longer than 80 characters"),
    (
        "ERR_TP_MAXTIME",
        "no answer from the teach pendant within \\MaxTime",
    ),
    (
        "ERR_WAIT_MAXTIME",
        "the wait condition was not met within \\MaxTime",
    ),
    (
        "ERR_AO_LIM",
        "the analog output value is outside its limits",
    ),
    ("ERR_GO_LIM", "the group output value is outside its limits"),
    (
        "ERR_ROBLIMIT",
        "the position is outside the robot's reach or joint limits",
    ),
    ("ERR_UNKPROC", "reference to an unknown task or procedure"),
    ("ERR_TP_DIBREAK", "a TP read was broken by a digital input"),
    ("ERR_TP_DOBREAK", "a TP read was broken by a digital output"),
    (
        "ERR_SIGSUPSEARCH",
        "the signal already has the value searched for",
    ),
    (
        "ERR_WHLSEARCH",
        "no signal detection during the search movement",
    ),
    ("ERR_STRTONUM", "the string is not a number"),
    ("ERR_FNCNORET", "the function ended without RETURN"),
    ("ERR_PATH_STOP", "the motion is stopped by StopMove"),
];

/// The first number handed out by `BookErrNo`.
pub const FIRST_BOOKED_ERRNO: i32 = 4801;

/// The number of an `ERR_*` constant of the BASE table (0 for a name it does not have, which the
/// tests rule out for every name in [`RAISED`]).
pub fn errno_of(name: &str) -> i32 {
    match crate::rapid::check::builtins::data(name) {
        Some(d) if d.pack == "base" && d.name.starts_with("ERR_") => match d.value {
            Some(crate::rapid::check::builtins::ConstValue::Num(x)) => x as i32,
            _ => 0,
        },
        _ => 0,
    }
}

/// The name of a predefined error number, if it has one.
pub fn errno_name(errno: i32) -> Option<&'static str> {
    static NAMES: std::sync::OnceLock<std::collections::HashMap<i32, &'static str>> =
        std::sync::OnceLock::new();
    NAMES
        .get_or_init(|| {
            crate::rapid::check::builtins::predefined_data()
                .iter()
                .filter(|d| d.pack == "base" && d.name.starts_with("ERR_"))
                .filter_map(|d| match d.value {
                    Some(crate::rapid::check::builtins::ConstValue::Num(x)) => {
                        Some((x as i32, d.name.as_str()))
                    }
                    _ => None,
                })
                .collect()
        })
        .get(&errno)
        .copied()
}

/// One entry of the call stack at the point of an error: the routine and the statement in it.
#[derive(Debug, Clone, PartialEq)]
pub struct StackEntry {
    pub routine: String,
    pub span: Span,
}

/// Why a task stopped without reaching its normal end.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ExecError {
    /// A RAPID error no `ERROR` handler dealt with.
    #[error("unhandled RAPID error {}: {message}", errno_label(*errno))]
    Unhandled {
        errno: i32,
        message: String,
        location: Span,
        stack: Vec<StackEntry>,
    },
    #[error("instruction budget of {limit} executed instructions exhausted (runaway loop?)")]
    Budget {
        limit: u64,
        location: Span,
        stack: Vec<StackEntry>,
    },
    #[error("recursion depth limit of {limit} nested routine calls exceeded")]
    StackOverflow {
        limit: usize,
        location: Span,
        stack: Vec<StackEntry>,
    },
    #[error("{failure}")]
    Motion {
        failure: MotionFailure,
        location: Span,
        stack: Vec<StackEntry>,
    },
    #[error("teach pendant: {source}")]
    Pendant {
        source: PendantError,
        location: Span,
        stack: Vec<StackEntry>,
    },
    /// A wait that nothing can ever end: no stimulus, scheduled change, interrupt or other task
    /// is left to end it.
    #[error("deadlock: {message}")]
    Deadlock {
        message: String,
        location: Span,
        stack: Vec<StackEntry>,
    },
    /// The task cannot go on: a bad pendant answer, an unsupported form of a built-in, or an
    /// internal error of the interpreter.
    #[error("{message}")]
    Halted {
        message: String,
        location: Span,
        stack: Vec<StackEntry>,
    },
    /// The routine to start does not exist.
    #[error("no procedure `{name}` to start")]
    NoEntry { name: String },
    /// A native (mobile-robot) task failed.
    #[error("native task {task}: {message}")]
    Native { task: String, message: String },
}

impl ExecError {
    /// The statement where the task stopped.
    pub fn location(&self) -> Option<Span> {
        match self {
            ExecError::Unhandled { location, .. }
            | ExecError::Budget { location, .. }
            | ExecError::StackOverflow { location, .. }
            | ExecError::Motion { location, .. }
            | ExecError::Pendant { location, .. }
            | ExecError::Deadlock { location, .. }
            | ExecError::Halted { location, .. } => Some(*location),
            ExecError::NoEntry { .. } | ExecError::Native { .. } => None,
        }
    }

    /// The call stack, innermost routine first.
    pub fn stack(&self) -> &[StackEntry] {
        match self {
            ExecError::Unhandled { stack, .. }
            | ExecError::Budget { stack, .. }
            | ExecError::StackOverflow { stack, .. }
            | ExecError::Motion { stack, .. }
            | ExecError::Pendant { stack, .. }
            | ExecError::Deadlock { stack, .. }
            | ExecError::Halted { stack, .. } => stack,
            ExecError::NoEntry { .. } | ExecError::Native { .. } => &[],
        }
    }
}

fn errno_label(errno: i32) -> ErrnoLabel {
    ErrnoLabel(errno)
}

struct ErrnoLabel(i32);

impl fmt::Display for ErrnoLabel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match errno_name(self.0) {
            Some(n) => write!(f, "{n} ({})", self.0),
            None => write!(f, "{}", self.0),
        }
    }
}
