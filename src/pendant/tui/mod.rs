//! The terminal teach pendant (`rapidvc run --pendant tui`): the FlexPendant's production window
//! in a terminal, built with ratatui.
//!
//! The task runs on the interpreter's thread as in every run; the screen runs on the caller's
//! thread. They talk through channels only ([`link`]): the task sends TP output, reads and its
//! program pointer, the screen sends answers and start/stop/step. The screen itself is a pure
//! state machine ([`state::update`]) drawn by [`view::draw`], so tests drive it with events and a
//! ratatui `TestBackend`. Nothing here changes what the program computes: the pendant output and
//! the trajectory are those of `rapidvc run` with the same answers.

pub mod driver;
pub mod link;
pub mod state;
pub mod view;

pub use driver::{CrosstermKeys, KeySource, ScriptedKeys, TerminalGuard, drive};
pub use link::{Pace, TuiObserver, TuiPendant, link};
pub use state::{Event, UiState, update};

use crate::rapid::ast::{self, Span};
use crate::rapid::source::SourceMap;

/// An operator key, independent of the terminal library.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Key {
    Char(char),
    /// A function key, F1 = `F(1)`.
    F(u8),
    Left,
    Right,
    Up,
    Down,
    Enter,
    Backspace,
    Esc,
    PageUp,
    PageDown,
}

/// What the screen tells the task.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Control {
    /// Run until Stop.
    Start,
    /// Stop before the next statement.
    Stop,
    /// Execute one statement, then stop.
    Step,
    /// The operator left: end the task.
    Quit,
}

/// The robot as the screen shows it: the last interpolated sample.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotView {
    /// Virtual time of the sample in seconds.
    pub t_s: f64,
    /// Joint values in degrees (rotational) or millimetres (linear).
    pub joints: Vec<f64>,
    /// TCP position in world, millimetres.
    pub tcp_mm: [f64; 3],
}

/// The task's state before a statement: where it is, the virtual clock, signals and robot.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    pub at: Span,
    pub virtual_time_ns: u64,
    /// Every configured signal with its value, in the signal table's order.
    pub signals: Vec<(String, f64)>,
    pub robot: Option<RobotView>,
}

/// Where a span is in the program: file, module, routine and line, for the program pointer.
#[derive(Debug, Clone, PartialEq)]
pub struct Location<'a> {
    pub path: &'a str,
    pub module: &'a str,
    pub routine: &'a str,
    /// 1-based line of the statement's start.
    pub line: usize,
    /// The file's lines.
    pub lines: &'a [String],
}

/// The program's text and routine extents, owned so the screen's thread needs no borrow of the
/// loaded program.
#[derive(Debug, Clone, Default)]
pub struct SourceIndex {
    files: Vec<(ast::FileId, String, Vec<String>, Vec<u32>)>,
    routines: Vec<(Span, String, String)>,
    /// Every word of the program text, lower case: the signals panel shows the signals the
    /// program names.
    words: std::collections::BTreeSet<String>,
}

impl SourceIndex {
    pub fn new(map: &SourceMap, modules: &[&ast::Module]) -> SourceIndex {
        let files = map
            .files()
            .iter()
            .map(|f| {
                let mut starts = vec![0u32];
                starts.extend(
                    f.text
                        .match_indices('\n')
                        .map(|(i, _)| u32::try_from(i + 1).unwrap_or(u32::MAX)),
                );
                let lines = f.text.lines().map(|l| l.replace('\t', "    ")).collect();
                (f.id, f.path.display().to_string(), lines, starts)
            })
            .collect();
        let mut routines = Vec::new();
        for m in modules {
            for item in &m.items {
                if let ast::Item::Routine(r) = item {
                    routines.push((
                        r.span,
                        m.name.name.as_str().to_owned(),
                        r.name.name.as_str().to_owned(),
                    ));
                }
            }
        }
        let words = map
            .files()
            .iter()
            .flat_map(|f| {
                f.text
                    .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
                    .filter(|w| !w.is_empty())
                    .map(str::to_ascii_lowercase)
            })
            .collect();
        SourceIndex {
            files,
            routines,
            words,
        }
    }

    /// Whether the program's text names `word` (case-insensitive).
    pub fn mentions(&self, word: &str) -> bool {
        self.words.contains(&word.to_ascii_lowercase())
    }

    /// The file, module, routine and line of `span`; `None` for spans outside the program's
    /// files (the BASE module).
    pub fn locate(&self, span: Span) -> Option<Location<'_>> {
        let (_, path, lines, starts) = self.files.iter().find(|f| f.0 == span.file)?;
        let line = starts.partition_point(|&s| s <= span.start).max(1);
        let (module, routine) = self
            .routines
            .iter()
            .find(|(r, _, _)| r.file == span.file && r.start <= span.start && span.end <= r.end)
            .map(|(_, m, r)| (m.as_str(), r.as_str()))
            .unwrap_or(("", ""));
        Some(Location {
            path,
            module,
            routine,
            line,
            lines,
        })
    }
}
