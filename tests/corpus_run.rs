//! Runtime coverage of the real-world corpus (`tests/corpus/`): how much of that code runs.
//!
//! Every corpus folder is loaded as one task, as `rapidvc run <folder>` does, with a generated I/O
//! table: the default signals plus every undeclared name the folder passes where a built-in or one
//! of its own routines takes a signal, declared as that kind of signal. A folder with `main` runs
//! `main`; otherwise each of its PROCs without parameters runs as the entry routine on its own.
//! Each run has the default robot, a pendant that answers `1` to the first reads, an instruction
//! budget and a virtual-time limit on motion. How each run ends is written to
//! `tests/corpus_run_expected.txt` with a tally; a panic anywhere is a test failure.
//!
//! Regenerate the expected file with `UPDATE_GOLDEN=1 cargo test --test corpus_run` when a change
//! of the interpreter is meant to change how corpus programs end, and say why in the commit.

use std::collections::{BTreeMap, BTreeSet};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use rapidvc::cli::check::{CheckReport, check_paths};
use rapidvc::controller::{
    Controller, IoConfig, MotionFailure, MotionPort, MotionRequest, SignalKind, SignalTable,
    VirtualClock, signals::SignalConfig,
};
use rapidvc::exec::{self, End, ExecError, RunOptions, Value};
use rapidvc::pendant::{Answer, Pendant, PendantError, ReadRequest};
use rapidvc::rapid::ast::{self, ArgKind, ExprKind, Item, RoutineKind, StmtKind};
use rapidvc::rapid::check::builtins::{self, ParamType, Signature};

mod common;

const EXPECTED: &str = "tests/corpus_run_expected.txt";
/// Executed statements per run: enough for the set-up part of a program, small enough for CI.
const BUDGET: u64 = 200_000;
/// Virtual time after which motion instructions stop a run.
const TIME_LIMIT_NS: u64 = 120_000_000_000;
/// TP reads answered before the pendant says it has no answer left.
const TP_ANSWERS: usize = 20;
/// Errors that say the program does not fit the default robot (written for another one).
const MOTION_ERRNOS: &[&str] = &["ERR_ROBLIMIT", "ERR_OUTSIDE_REACH", "ERR_WRIST_SING"];

// ------------------------------------------------------------------ the generated I/O table

/// The signal kind a parameter of this type name takes.
fn signal_kind(type_name: &str) -> Option<SignalKind> {
    Some(match type_name.to_ascii_lowercase().as_str() {
        "signaldi" => SignalKind::Di,
        "signaldo" => SignalKind::Do,
        "signalai" => SignalKind::Ai,
        "signalao" => SignalKind::Ao,
        "signalgi" => SignalKind::Gi,
        "signalgo" => SignalKind::Go,
        _ => return None,
    })
}

/// A parameter list reduced to what signal inference needs: per group the alternatives' names
/// and signal kinds, and whether the group is optional.
type Params = Vec<(bool, Vec<(String, Option<SignalKind>)>)>;

fn builtin_params(sig: &Signature) -> Params {
    let types = builtins::types();
    sig.params
        .iter()
        .map(|g| {
            let alts = g
                .alternatives
                .iter()
                .map(|p| {
                    let kind = match &p.ty {
                        ParamType::One(id) => signal_kind(&types.get(*id).name),
                        _ => None,
                    };
                    (p.name.to_ascii_lowercase(), kind)
                })
                .collect();
            (g.optional(), alts)
        })
        .collect()
}

fn routine_params(r: &ast::Routine) -> Params {
    r.params
        .iter()
        .map(|g| {
            let optional = g.alternatives.first().is_some_and(|p| p.optional);
            let alts = g
                .alternatives
                .iter()
                .map(|p| (p.name.key(), signal_kind(&p.type_name.name)))
                .collect();
            (optional, alts)
        })
        .collect()
}

/// Walks a folder's code and collects the undeclared names passed as signals.
struct SignalFinder<'a> {
    declared: &'a BTreeSet<String>,
    routines: &'a BTreeMap<String, Params>,
    found: BTreeMap<String, (String, SignalKind)>,
}

impl SignalFinder<'_> {
    fn params(&self, name: &str) -> Option<Params> {
        let key = name.to_ascii_lowercase();
        if let Some(p) = self.routines.get(&key) {
            return Some(p.clone());
        }
        builtins::instruction(name)
            .or_else(|| builtins::function(name))
            .map(builtin_params)
    }

    fn call(&mut self, name: &str, args: &[ast::Arg]) {
        if let Some(params) = self.params(name) {
            let mut required = params.iter().filter(|(opt, _)| !opt);
            for a in args {
                let (param, value) = match &a.kind {
                    ArgKind::Required { name: None, value } => {
                        (required.next().and_then(|(_, alts)| alts.first()), value)
                    }
                    ArgKind::Required {
                        name: Some(n),
                        value,
                    } => {
                        required.next();
                        (find_param(&params, &n.key()), value)
                    }
                    ArgKind::Optional {
                        name: n,
                        value: Some(value),
                    } => (find_param(&params, &n.key()), value),
                    _ => continue,
                };
                if let (Some((_, Some(kind))), ExprKind::Name(id)) = (param, &value.kind) {
                    let key = id.key();
                    if !self.declared.contains(&key) {
                        self.found
                            .entry(key)
                            .or_insert_with(|| (id.name.as_str().to_owned(), *kind));
                    }
                }
            }
        }
        for a in args {
            match &a.kind {
                ArgKind::Required { value, .. }
                | ArgKind::Optional {
                    value: Some(value), ..
                } => self.expr(value),
                _ => {}
            }
        }
    }

    fn expr(&mut self, e: &ast::Expr) {
        match &e.kind {
            ExprKind::Call { name, args } => self.call(&name.name, args),
            ExprKind::Field { base, .. } => self.expr(base),
            ExprKind::Index { base, indices } => {
                self.expr(base);
                indices.iter().for_each(|i| self.expr(i));
            }
            ExprKind::Aggregate(items) => items.iter().for_each(|i| self.expr(i)),
            ExprKind::Unary { operand, .. } => self.expr(operand),
            ExprKind::Binary { lhs, rhs, .. } => {
                self.expr(lhs);
                self.expr(rhs);
            }
            _ => {}
        }
    }

    fn stmts(&mut self, body: &[ast::Stmt]) {
        for s in body {
            match &s.kind {
                StmtKind::Assign { target, value } => {
                    self.expr(target);
                    self.expr(value);
                }
                StmtKind::Call { callee, args } => match callee {
                    ast::Callee::Name(n) => self.call(&n.name, args),
                    ast::Callee::Late(e) => {
                        self.expr(e);
                        self.call("", args);
                    }
                },
                StmtKind::If {
                    branches,
                    otherwise,
                } => {
                    for b in branches {
                        self.expr(&b.cond);
                        self.stmts(&b.body);
                    }
                    self.stmts(otherwise.as_deref().unwrap_or_default());
                }
                StmtKind::CompactIf { cond, stmt } => {
                    self.expr(cond);
                    self.stmts(std::slice::from_ref(stmt));
                }
                StmtKind::For {
                    from,
                    to,
                    step,
                    body,
                    ..
                } => {
                    self.expr(from);
                    self.expr(to);
                    step.iter().for_each(|e| self.expr(e));
                    self.stmts(body);
                }
                StmtKind::While { cond, body } => {
                    self.expr(cond);
                    self.stmts(body);
                }
                StmtKind::Test {
                    subject,
                    cases,
                    default,
                } => {
                    self.expr(subject);
                    for c in cases {
                        c.values.iter().for_each(|e| self.expr(e));
                        self.stmts(&c.body);
                    }
                    self.stmts(default.as_deref().unwrap_or_default());
                }
                StmtKind::Return(Some(e)) | StmtKind::Raise(Some(e)) => self.expr(e),
                StmtKind::Connect { interrupt, .. } => self.expr(interrupt),
                _ => {}
            }
        }
    }
}

fn find_param<'p>(params: &'p Params, key: &str) -> Option<&'p (String, Option<SignalKind>)> {
    params
        .iter()
        .flat_map(|(_, alts)| alts)
        .find(|(n, _)| n == key)
}

fn routines(report: &CheckReport) -> impl Iterator<Item = &ast::Routine> {
    report
        .units
        .iter()
        .flat_map(|u| &u.unit.modules)
        .flat_map(|m| &m.items)
        .filter_map(|i| match i {
            Item::Routine(r) => Some(r),
            _ => None,
        })
}

/// The default signals plus the folder's undeclared signal names, each of the kind it is used as.
fn io_config(report: &CheckReport) -> IoConfig {
    let declared = common::declared_names(report);
    let user: BTreeMap<String, Params> = routines(report)
        .map(|r| (r.name.key(), routine_params(r)))
        .collect();
    let mut finder = SignalFinder {
        declared: &declared,
        routines: &user,
        found: BTreeMap::new(),
    };
    for r in routines(report) {
        // Routine data and parameters shadow module names; a parameter is never a signal to add.
        let mut local: BTreeSet<String> = declared.clone();
        local.extend(r.data.iter().map(|d| d.name.key()));
        local.extend(
            r.params
                .iter()
                .flat_map(|g| &g.alternatives)
                .map(|p| p.name.key()),
        );
        let mut inner = SignalFinder {
            declared: &local,
            routines: &user,
            found: std::mem::take(&mut finder.found),
        };
        inner.stmts(&r.body);
        if let Some(h) = &r.error {
            inner.stmts(&h.body);
        }
        finder.found = inner.found;
    }
    let defaults = rapidvc::controller::signals::default_signals();
    let signals = finder
        .found
        .into_values()
        .filter(|(name, _)| !defaults.iter().any(|d| d.name.eq_ignore_ascii_case(name)))
        .map(|(name, kind)| SignalConfig {
            name,
            kind,
            initial: 0.0,
            bits: None,
        })
        .collect();
    IoConfig {
        defaults: true,
        signals,
        ..IoConfig::default()
    }
}

/// The signals of the checker's W0204 warnings: undeclared names it takes for I/O signals.
fn taken_for_signals(diags: &[rapidvc::rapid::diag::Diagnostic]) -> Vec<SignalConfig> {
    let mut out: Vec<SignalConfig> = Vec::new();
    for d in diags.iter().filter(|d| d.code == "W0204") {
        let name = d.message.split('`').nth(1);
        let kind = d
            .message
            .split('(')
            .nth(1)
            .and_then(|rest| rest.split(')').next())
            .and_then(signal_kind);
        if let (Some(name), Some(kind)) = (name, kind)
            && !out.iter().any(|s| s.name.eq_ignore_ascii_case(name))
        {
            out.push(SignalConfig {
                name: name.to_string(),
                kind,
                initial: 0.0,
                bits: None,
            });
        }
    }
    out
}

// ------------------------------------------------------------------ pendant and motion limit

/// Answers `1` (a number, or the first function key) to the first reads, then has no answer left.
struct DefaultAnswers {
    reads: usize,
}

impl Pendant for DefaultAnswers {
    fn write_line(&mut self, _line: &str) -> Result<(), PendantError> {
        Ok(())
    }

    fn erase(&mut self) -> Result<(), PendantError> {
        Ok(())
    }

    fn read(&mut self, request: &ReadRequest<'_>) -> Result<Answer, PendantError> {
        self.reads += 1;
        if self.reads > TP_ANSWERS {
            return Err(PendantError::NoMoreAnswers {
                read_number: self.reads,
                what: request.describe(),
            });
        }
        Ok(Answer::Text("1".into()))
    }
}

/// The robot's motion port, refusing further motion once virtual time passes the limit.
struct TimeLimited {
    inner: Box<dyn MotionPort>,
    hit: Arc<AtomicBool>,
}

impl TimeLimited {
    fn over(&self, clock: &VirtualClock, request: &MotionRequest<'_>) -> Result<(), MotionFailure> {
        if clock.now_ns() > TIME_LIMIT_NS {
            self.hit.store(true, Ordering::Relaxed);
            return Err(MotionFailure::Unavailable {
                instruction: request.instruction,
            });
        }
        Ok(())
    }
}

impl MotionPort for TimeLimited {
    fn instruction(
        &mut self,
        request: &MotionRequest<'_>,
        clock: &mut VirtualClock,
    ) -> Result<(), MotionFailure> {
        self.over(clock, request)?;
        self.inner.instruction(request, clock)
    }

    fn function(
        &mut self,
        request: &MotionRequest<'_>,
        clock: &mut VirtualClock,
    ) -> Result<Value, MotionFailure> {
        self.over(clock, request)?;
        self.inner.function(request, clock)
    }

    fn finish(&mut self, clock: &mut VirtualClock) -> Result<(), MotionFailure> {
        self.inner.finish(clock)
    }

    fn wait_in_pos(&mut self, clock: &mut VirtualClock) {
        self.inner.wait_in_pos(clock)
    }
}

// ------------------------------------------------------------------ runs and their outcomes

/// How one run ended, as one line of the expected file and one tally key.
struct Outcome {
    /// `end`, `error`, `motion`, `budget`, `time limit`, `wait forever`, `TP answers`, ...
    class: &'static str,
    detail: String,
}

fn classify(report: &CheckReport, e: &ExecError) -> Outcome {
    let at = match e.location() {
        Some(span) => format!(" at {}", common::location(&report.map, span)),
        None => String::new(),
    };
    match e {
        ExecError::Unhandled { errno, message, .. } => {
            let name = builtins::predefined_data()
                .iter()
                .find(|d| {
                    d.name.starts_with("ERR_")
                        && d.value == Some(builtins::ConstValue::Num(*errno as f64))
                })
                .map(|d| d.name.clone())
                .unwrap_or_else(|| errno.to_string());
            let class = if MOTION_ERRNOS.contains(&name.as_str()) {
                "motion"
            } else {
                "error"
            };
            Outcome {
                class,
                detail: format!("{name}{at}: {message}"),
            }
        }
        ExecError::Budget { .. } => Outcome {
            class: "budget",
            detail: format!("{BUDGET} instructions{at}"),
        },
        ExecError::StackOverflow { .. } => Outcome {
            class: "stack overflow",
            detail: at.trim_start().to_string(),
        },
        ExecError::Motion { failure, .. } => Outcome {
            class: "motion",
            detail: format!("{failure}{at}"),
        },
        ExecError::Pendant { .. } => Outcome {
            class: "TP answers",
            detail: format!("{TP_ANSWERS} answers used{at}"),
        },
        ExecError::Deadlock { message, .. } => Outcome {
            class: "wait forever",
            detail: format!("{message}{at}"),
        },
        other => Outcome {
            class: "error",
            detail: other.to_string(),
        },
    }
}

/// The lines of one folder: how it failed to load, or how each entry routine's run ended.
fn run_folder(folder: &Path, tally: &mut Tally) -> Vec<String> {
    let name = folder
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let report = check_paths(&[folder.to_path_buf()], true);
    let mut config = io_config(&report);
    let sources: Vec<_> = report.units.iter().map(|u| &u.unit).collect();
    let mut checked = exec::check(
        &sources,
        &SignalTable::from_config(&config).expect("signals"),
    );
    // Undeclared names the checker takes for signals by their names (W0204) join the table too.
    let by_name = taken_for_signals(&checked);
    if !by_name.is_empty() {
        config.signals.extend(by_name);
        checked = exec::check(
            &sources,
            &SignalTable::from_config(&config).expect("signals"),
        );
    }
    let generated = config.signals.len();
    let signals = SignalTable::from_config(&config).expect("generated signal table is valid");
    let mut diags: Vec<_> = report
        .diagnostics
        .iter()
        .filter(|d| d.is_error())
        .cloned()
        .collect();
    if diags.is_empty() {
        diags = checked.into_iter().filter(|d| d.is_error()).collect();
    }
    let head = format!("{name} ({generated} generated signals)");
    let modules: Vec<_> = report.units.iter().flat_map(|u| &u.unit.modules).collect();
    let (program, load_diags) = exec::load(&modules, &signals);
    // Features the interpreter lacks count also where the folder is incomplete (check errors).
    for d in load_diags.iter().filter(|d| d.is_error()) {
        if diags.is_empty() || d.code == "E1006" {
            tally.unsupported(d.code, &d.message);
        }
    }
    if !diags.is_empty() {
        let mut codes: BTreeMap<&str, usize> = BTreeMap::new();
        for d in &diags {
            *codes.entry(d.code).or_default() += 1;
        }
        let codes: Vec<String> = codes.iter().map(|(c, n)| format!("{n} {c}")).collect();
        tally.add("not run: check errors", 1);
        return vec![format!(
            "{head}: not run, check errors ({})",
            codes.join(", ")
        )];
    }
    let mut lines = Vec::new();
    let unsupported: Vec<_> = load_diags.iter().filter(|d| d.is_error()).collect();
    let Some(program) = program else {
        tally.add("not run: unsupported features", 1);
        lines.push(format!(
            "{head}: not run, {} load errors",
            unsupported.len()
        ));
        for d in &unsupported {
            lines.push(format!(
                "    {} {} at {}",
                d.code,
                d.message,
                common::location(&report.map, d.span)
            ));
        }
        return lines;
    };
    let entries: Vec<String> = if program.find_routine("main").is_some() {
        vec!["main".into()]
    } else {
        routines(&report)
            .filter(|r| r.kind == RoutineKind::Proc && r.params.is_empty() && !r.partial)
            .map(|r| r.name.name.as_str().to_owned())
            .collect()
    };
    if entries.is_empty() {
        tally.add("not run: data only", 1);
        lines.push(format!(
            "{head}: not run, data only (no PROC without parameters)"
        ));
        return lines;
    }
    lines.push(format!("{head}:"));
    for entry in entries {
        let mut controller = Controller::new(signals.clone());
        let hit = Arc::new(AtomicBool::new(false));
        if program.uses_motion {
            let options = rapidvc::cli::run_motion::MotionOptions {
                robot: None,
                cycle_ms: 4.0,
                ptp: "synchronous",
                trace: None,
                events: None,
                plot: None,
                summary: None,
                title: name.clone(),
            };
            rapidvc::cli::run_motion::setup(&options, &report.map, &mut controller)
                .expect("default robot set-up");
            let inner = std::mem::replace(
                &mut controller.motion,
                Box::new(rapidvc::controller::NoMotion),
            );
            controller.motion = Box::new(TimeLimited {
                inner,
                hit: Arc::clone(&hit),
            });
        }
        let mut pendant = DefaultAnswers { reads: 0 };
        let options = RunOptions {
            max_instructions: BUDGET,
            ..RunOptions::default()
        };
        let run = exec::run(&program, &mut controller, &mut pendant, &entry, options);
        let finished = controller.motion.finish(&mut controller.clock);
        let outcome = match (&run.result, finished) {
            _ if hit.load(Ordering::Relaxed) => Outcome {
                class: "time limit",
                detail: format!("motion past {} s", TIME_LIMIT_NS / 1_000_000_000),
            },
            (Ok(end), Ok(())) => Outcome {
                class: "end",
                detail: match end {
                    End::Normal => "normal".into(),
                    End::Exit => "EXIT".into(),
                    End::Stop => "Stop".into(),
                },
            },
            (Ok(_), Err(f)) => Outcome {
                class: "motion",
                detail: format!("{f} (finishing the queued motion)"),
            },
            (Err(e), _) => classify(&report, e),
        };
        tally.add(outcome.class, 1);
        lines.push(format!(
            "    {entry}: {} ({})",
            outcome.class, outcome.detail
        ));
    }
    lines
}

#[derive(Default)]
struct Tally {
    outcomes: BTreeMap<String, usize>,
    unsupported: BTreeMap<String, usize>,
}

impl Tally {
    fn add(&mut self, class: &str, n: usize) {
        *self.outcomes.entry(class.to_string()).or_default() += n;
    }

    /// Counts a load error by its code and the names it quotes (`E1006 SocketClose`).
    fn unsupported(&mut self, code: &str, message: &str) {
        let names: Vec<&str> = message.split('`').skip(1).step_by(2).collect();
        let key = if names.is_empty() {
            format!("{code} {message}")
        } else {
            format!("{code} {}", names.join(" "))
        };
        *self.unsupported.entry(key).or_default() += 1;
    }
}

fn render() -> String {
    let mut tally = Tally::default();
    let mut out = String::from(
        "# How the corpus programs end when they run (tests/corpus_run.rs); regenerate with\n\
         # UPDATE_GOLDEN=1 cargo test --test corpus_run.\n",
    );
    for folder in common::corpus_folders() {
        let result = catch_unwind(AssertUnwindSafe(|| run_folder(&folder, &mut tally)));
        match result {
            Ok(lines) => lines.iter().for_each(|l| {
                out.push_str(l);
                out.push('\n');
            }),
            Err(_) => panic!("the interpreter panicked on {}", folder.display()),
        }
    }
    out.push_str("\n== outcomes\n");
    for (class, n) in &tally.outcomes {
        out.push_str(&format!("{n:5} {class}\n"));
    }
    let mut by_count: Vec<_> = tally.unsupported.iter().collect();
    by_count.sort_by(|a, b| b.1.cmp(a.1).then(a.0.cmp(b.0)));
    out.push_str(
        "\n== load errors by code and name (E1006: unsupported feature; counted in every folder)\n",
    );
    for (name, n) in by_count {
        out.push_str(&format!("{n:5} {name}\n"));
    }
    out
}

#[test]
fn corpus_runs_as_expected() {
    let actual = render();
    print!("{actual}");
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::write(EXPECTED, &actual).expect("write the expected file");
        return;
    }
    let expected = std::fs::read_to_string(EXPECTED).unwrap_or_default();
    if actual != expected {
        // The lines that went and came, in order: enough to see which runs changed.
        let gone = expected
            .lines()
            .filter(|l| !actual.lines().any(|a| a == *l))
            .map(|l| format!("- {l}"));
        let came = actual
            .lines()
            .filter(|l| !expected.lines().any(|e| e == *l))
            .map(|l| format!("+ {l}"));
        let diff: Vec<String> = gone.chain(came).take(20).collect();
        panic!(
            "corpus run outcomes changed (UPDATE_GOLDEN=1 cargo test --test corpus_run regenerates {EXPECTED} when intended):\n{}",
            diff.join("\n")
        );
    }
}
