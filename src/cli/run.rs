//! `rapidvc run FILE_OR_DIR... [--tp-input FILE] [--io FILE] [--max-instructions N] [--robot R]
//! [--pendant script|tui] [--pace free|real] [--cycle-ms 4] [--ptp synchronous] [--trace FILE.csv] [--events FILE.jsonl] [--plot FILE.svg] [--summary FILE.json] [--save-pers DIR] [--tasks FILE]`.
//!
//! TP output goes to stdout, one line per `TPWrite`; diagnostics, runtime errors and the summary
//! line (virtual time, instructions executed) go to stderr. Exit status: 0 normal end (also after
//! `EXIT` or `Stop`), 1 load or check errors, 2 usage or IO problems, 3 a runtime error.

use std::io::{IsTerminal as _, Read as _, Write};
use std::path::PathBuf;
use std::process::ExitCode;

use crate::controller::{Controller, IoConfig, SignalTable};
use crate::exec::{self, End, ExecError, RunOptions};
use crate::pendant::ScriptedPendant;
use crate::rapid::ast::Span;
use crate::rapid::diag;
use crate::rapid::source::SourceMap;

/// Exit status of a runtime error.
pub const EXIT_RUNTIME: u8 = 3;

#[derive(Debug, clap::Args)]
pub struct RunArgs {
    /// RAPID files or folders; all modules load into one task and `main` is called.
    #[arg(required = true)]
    pub paths: Vec<PathBuf>,
    /// Answers for TP reads, one per line (stdin is used when it is not a terminal).
    #[arg(long)]
    pub tp_input: Option<PathBuf>,
    /// Signal table and input stimuli.
    #[arg(long)]
    pub io: Option<PathBuf>,
    /// Robot model: a name from robots/, a URDF path or a sidecar TOML path.
    #[arg(long)]
    pub robot: Option<String>,
    /// Interpolation cycle in milliseconds.
    #[arg(long, default_value_t = 4.0)]
    pub cycle_ms: f64,
    /// Joint trajectory CSV output.
    #[arg(long)]
    pub trace: Option<PathBuf>,
    /// Events JSON-lines output.
    #[arg(long)]
    pub events: Option<PathBuf>,
    /// SVG plot output.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Cycle-time summary JSON output.
    #[arg(long)]
    pub summary: Option<PathBuf>,
    /// After the run (however it ended), write a copy of every module that declares PERS data
    /// into DIR with the final PERS values, in the layout under the given paths; the program's
    /// own folder as DIR updates it in place. Each file is replaced atomically.
    #[arg(long, value_name = "DIR")]
    pub save_pers: Option<PathBuf>,
    /// Seed the controller's HOME: volume with the files under DIR (read by `Open`, `ReadStr`...).
    #[arg(long, value_name = "DIR")]
    pub home: Option<PathBuf>,
    /// After the run (however it ended), write every folder and file of HOME: under DIR, each
    /// file replaced atomically; files the program removed stay on disk.
    #[arg(long, value_name = "DIR")]
    pub save_home: Option<PathBuf>,
    /// PTP variant of joint moves: synchronous (default), asynchronous or phase (fully synchronous).
    #[arg(long, default_value = "synchronous")]
    pub ptp: String,
    /// Stop with an error after this many executed instructions.
    #[arg(long)]
    pub max_instructions: Option<u64>,
    /// The tasks of a plain program folder: a TOML file with one `[[task]]` table per task
    /// (`name`, `type`, `entry`, `motion`, `modules` = files or folders, `power_on`, `start`,
    /// `stop`). `tasks.toml` in the one folder given is used without this option.
    #[arg(long, value_name = "FILE")]
    pub tasks: Option<PathBuf>,
    /// Mobile-robot task modules (TOML, see `src/mobile`) that run beside the RAPID tasks.
    #[arg(long)]
    pub mobile: Option<PathBuf>,
    /// Who answers TP reads: `script` (--tp-input or stdin) or `tui`, the terminal teach pendant
    /// (its TP output is printed on stdout when it closes).
    #[arg(long, value_enum, default_value = "script")]
    pub pendant: super::pendant::PendantKind,
    /// With `--pendant tui`: `free` runs as fast as it can, `real` shows virtual time at wall
    /// speed. Results are the same either way.
    #[arg(long, value_enum, default_value = "free")]
    pub pace: super::pendant::PaceArg,
}

/// Writes to stdout; a closed pipe (`| head`) silently discards the rest.
pub(super) struct Stdout(pub(super) std::io::BufWriter<std::io::Stdout>);

impl Write for Stdout {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match self.0.write(buf) {
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(buf.len()),
            r => r,
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        match self.0.flush() {
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
            r => r,
        }
    }
}

pub(super) fn usage(msg: impl std::fmt::Display) -> ExitCode {
    eprintln!("error: {msg}");
    ExitCode::from(super::EXIT_USAGE)
}

/// The I/O file of a program folder: `io.toml` beside the modules, used when `--io` is not given.
fn program_io_file(args: &RunArgs) -> Option<PathBuf> {
    match args.paths.as_slice() {
        [dir] if dir.is_dir() => Some(dir.join("io.toml")).filter(|p| p.is_file()),
        _ => None,
    }
}

pub fn run(mut args: RunArgs) -> ExitCode {
    if args.io.is_none() {
        args.io = program_io_file(&args);
    }
    let signals = match &args.io {
        None => SignalTable::from_config(&IoConfig::default_with_signals()),
        Some(path) => match std::fs::read_to_string(path) {
            Ok(text) => IoConfig::from_toml_str(&text).and_then(|c| SignalTable::from_config(&c)),
            Err(e) => return usage(format!("cannot read {}: {e}", path.display())),
        },
    };
    let signals = match signals {
        Ok(s) => s,
        Err(e) => {
            return usage(format!(
                "{}: {e}",
                args.io.as_deref().unwrap_or("defaults".as_ref()).display()
            ));
        }
    };
    if let Err(e) = check_outputs(&args) {
        return usage(e);
    }
    let tui = args.pendant == super::pendant::PendantKind::Tui;
    if tui && args.tp_input.is_some() {
        return usage(
            "--tp-input answers TP reads for --pendant script; with --pendant tui the operator answers",
        );
    }
    if !tui && args.pace != super::pendant::PaceArg::Free {
        return usage("--pace real paces the terminal pendant; add --pendant tui");
    }
    if tui && !(std::io::stdin().is_terminal() && std::io::stdout().is_terminal()) {
        return usage("--pendant tui needs a terminal on stdin and stdout");
    }
    let script = match &args.tp_input {
        _ if tui => String::new(),
        Some(path) => match std::fs::read_to_string(path) {
            Ok(t) => t,
            Err(e) => return usage(format!("cannot read {}: {e}", path.display())),
        },
        None if !std::io::stdin().is_terminal() => {
            let mut t = String::new();
            if let Err(e) = std::io::stdin().read_to_string(&mut t) {
                return usage(format!("cannot read the TP answers from stdin: {e}"));
            }
            t
        }
        None => String::new(),
    };

    // Syntax first; the checker then runs with the configured signals as known data.
    let mut report = super::check::check_paths(&args.paths, true);
    let task_file = super::run_tasks::task_file(args.tasks.as_deref(), &args.paths);
    let plan = match (&task_file, report.io_problem) {
        (Some(file), false) => super::run_tasks::plan_from_task_file(&report, file).map(Some),
        _ => super::run_tasks::plan(&report),
    };
    let plan = match plan {
        Ok(p) => p,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(1);
        }
    };
    let natives = match &args.mobile {
        Some(path) => match super::run_tasks::load_mobile(path) {
            Ok(n) => n,
            Err(e) => return usage(e),
        },
        None => Vec::new(),
    };
    let plan = match plan {
        None if !natives.is_empty() => Some(super::run_tasks::single_plan(&report)),
        p => p,
    };
    // A backup of one task runs as the ordinary single-task run with its configured entry and
    // event routines.
    let (plan, single) = match plan {
        Some(p) if p.tasks.len() == 1 && natives.is_empty() => (None, Some(p)),
        p => (p, None),
    };
    if let Some(plan) = plan {
        if tui {
            return usage(
                "--pendant tui runs single-task programs; this run has several tasks (a backup with several TASKn, or --mobile)",
            );
        }
        return super::run_tasks::run(&args, report, signals, &script, &plan, &natives);
    }
    let task = single.as_ref().and_then(|p| p.tasks.first());
    let entry = task.map_or("main", |t| t.entry.as_str());
    let events = task.map(|t| t.events()).unwrap_or_default();
    for w in single.iter().flat_map(|p| &p.warnings) {
        eprintln!("warning: {w}");
    }
    // The task's units: all of them, or those the task file gives the one task.
    let unit_ids: Vec<usize> =
        task.map_or_else(|| (0..report.units.len()).collect(), |t| t.units.clone());
    let units: Vec<&crate::rapid::ast::SourceUnit> =
        unit_ids.iter().map(|&i| &report.units[i].unit).collect();
    if !report.io_problem && report.errors() == 0 {
        let input = crate::rapid::check::TaskInput {
            name: crate::rapid::check::DEFAULT_TASK.to_string(),
            units: units.clone(),
        };
        let entries = [(input.name.clone(), entry.to_string())];
        let checked = exec::check_tasks(&[input], &signals, &entries);
        report.diagnostics.extend(checked);
        diag::sort(&mut report.diagnostics);
    }
    for d in &report.diagnostics {
        eprintln!("{}", diag::render_text(d, &report.map));
    }
    if report.io_problem {
        return ExitCode::from(super::EXIT_USAGE);
    }
    if report.errors() > 0 {
        eprintln!("{}", report.summary());
        return ExitCode::from(1);
    }
    let modules: Vec<_> = units.iter().flat_map(|u| &u.modules).collect();
    let (program, diags) = exec::load(&modules, &signals);
    for d in &diags {
        eprintln!("{}", diag::render_text(d, &report.map));
    }
    let Some(program) = program else {
        eprintln!(
            "{} load errors",
            diags.iter().filter(|d| d.is_error()).count()
        );
        return ExitCode::from(1);
    };

    let mut controller = Controller::new(signals);
    if let Some(dir) = &args.home
        && let Err(e) = super::home::seed(dir, &mut controller.files)
    {
        return usage(e);
    }
    let motion_options = motion_options(&args);
    // The robot model is loaded only for a program that moves or when motion options or outputs
    // ask for it: it is the largest part of the start-up of a program that does not move.
    let needs_motion = program.uses_motion
        || args.robot.is_some()
        || args.trace.is_some()
        || args.events.is_some()
        || args.plot.is_some()
        || args.summary.is_some();
    let motion = if needs_motion {
        match super::run_motion::setup(&motion_options, &report.map, &mut controller) {
            Ok(m) => Some(m),
            Err(e) => return usage(e),
        }
    } else {
        if let Err(e) = super::run_motion::settings(&motion_options) {
            return usage(e);
        }
        None
    };
    let options = run_options(&args);
    let run = if tui {
        let tui_run = super::pendant::TuiRun {
            program: &program,
            controller: &mut controller,
            map: &report.map,
            modules: &modules,
            robot: motion.as_ref().map(|m| {
                (
                    std::sync::Arc::clone(&m.recorder),
                    m.robot.axes.iter().map(|a| a.kind).collect(),
                )
            }),
            pace: args.pace.into(),
            entry,
            events,
            options,
        };
        match super::pendant::run(tui_run) {
            Ok(outcome) => {
                if !matches!(
                    outcome.screen.run,
                    crate::pendant::tui::state::RunState::Ended(_)
                ) {
                    eprintln!("the operator left the terminal pendant, which stopped the task");
                }
                let mut out = Stdout(std::io::BufWriter::new(std::io::stdout()));
                for line in &outcome.transcript {
                    let _ = writeln!(out, "{line}");
                }
                let _ = out.flush();
                outcome.report
            }
            Err(e) => return usage(e),
        }
    } else {
        let source = args
            .tp_input
            .as_ref()
            .map_or("stdin".into(), |p| p.display().to_string());
        let mut pendant =
            ScriptedPendant::new(Stdout(std::io::BufWriter::new(std::io::stdout())), &script)
                .with_source(&source);
        exec::run_with_events(
            &program,
            &mut controller,
            &mut pendant,
            None,
            entry,
            events,
            options,
        )
    };
    // PERS values are kept whatever the run ended with, and before any other output can fail.
    let pers_saved = args.save_pers.as_deref().map(|dir| {
        let task = super::save_pers::TaskPers {
            units: units.clone(),
            program: &program,
            globals: &run.globals,
        };
        super::save_pers::save_tasks(dir, &args.paths, &report.map, &[task])
    });
    let pers_failed = report_pers_save(pers_saved) | save_home(&args, &controller);
    let motion_line = match &motion {
        Some(motion) => match super::run_motion::finish(motion, &mut controller) {
            Ok(line) => line,
            Err(e) => return usage(e),
        },
        None => "no motion instructions".to_string(),
    };
    let summary = format!(
        "virtual time {:.3} s, {} instructions executed; {motion_line}",
        run.virtual_time_ns as f64 / 1e9,
        run.instructions
    );
    match run.result {
        Ok(end) => {
            let how = match end {
                End::Normal => "program ended",
                End::Exit => "program ended by EXIT",
                End::Stop => "program stopped by Stop",
            };
            eprintln!("{how}; {summary}");
            if pers_failed {
                ExitCode::from(super::EXIT_USAGE)
            } else {
                ExitCode::SUCCESS
            }
        }
        Err(e) => {
            eprintln!("{}", render_error(&e, &report.map));
            eprintln!("task stopped; {summary}");
            ExitCode::from(EXIT_RUNTIME)
        }
    }
}

/// `--save-home DIR`: writes HOME: back; returns whether that failed (said on stderr).
pub(super) fn save_home(args: &RunArgs, controller: &Controller) -> bool {
    let Some(dir) = &args.save_home else {
        return false;
    };
    match super::home::save(dir, &controller.files) {
        Ok(written) => {
            eprintln!("HOME: saved to {} ({} files)", dir.display(), written.len());
            false
        }
        Err(e) => {
            eprintln!("{e}");
            true
        }
    }
}

/// Finds unwritable output paths before the run, so a long run is not lost to a typo: a temporary
/// file is created beside each output (and removed again); `--save-pers` must not name a file.
/// The outputs themselves are written atomically after the run.
fn check_outputs(args: &RunArgs) -> Result<(), String> {
    let files = [&args.trace, &args.events, &args.plot, &args.summary];
    for path in files.into_iter().flatten() {
        crate::trace::AtomicFile::create(path)
            .map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    }
    for (option, dir) in [
        ("--save-pers", &args.save_pers),
        ("--save-home", &args.save_home),
    ] {
        if let Some(dir) = dir
            && dir.exists()
            && !dir.is_dir()
        {
            return Err(format!(
                "{option} {}: the path is a file; it must be a folder (created if missing)",
                dir.display()
            ));
        }
    }
    if let Some(dir) = &args.home
        && !dir.is_dir()
    {
        return Err(format!("--home {}: no such folder", dir.display()));
    }
    Ok(())
}

/// Prints how the PERS write-back went; returns whether it failed.
pub(super) fn report_pers_save(saved: Option<Result<String, String>>) -> bool {
    match saved {
        Some(Ok(line)) => {
            eprintln!("{line}");
            false
        }
        Some(Err(e)) => {
            eprintln!("error: {e}");
            true
        }
        None => false,
    }
}

/// The interpreter limits of the command line.
pub(super) fn run_options(args: &RunArgs) -> RunOptions {
    RunOptions {
        max_instructions: args.max_instructions.unwrap_or(u64::MAX),
        ..RunOptions::default()
    }
}

/// The motion options of the command line.
pub(super) fn motion_options(args: &RunArgs) -> super::run_motion::MotionOptions<'_> {
    super::run_motion::MotionOptions {
        robot: args.robot.as_deref(),
        cycle_ms: args.cycle_ms,
        ptp: &args.ptp,
        trace: args.trace.as_deref(),
        events: args.events.as_deref(),
        plot: args.plot.as_deref(),
        summary: args.summary.as_deref(),
        title: args
            .paths
            .iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>()
            .join(" "),
    }
}

/// `file:line:col` of a span; the BASE module has no file.
pub fn location(span: Span, map: &SourceMap) -> String {
    match map.get(span.file) {
        Some(f) => {
            let (start, _) = map.line_col(span);
            format!("{}:{}:{}", f.path.display(), start.line, start.col)
        }
        None if crate::exec::modules::is_loaded_file(span.file) => {
            "<a module loaded at run time>".to_string()
        }
        None => "<BASE>".to_string(),
    }
}

/// A runtime error as the user sees it: the message, where, and the call stack.
pub fn render_error(e: &ExecError, map: &SourceMap) -> String {
    use std::fmt::Write as _;
    let mut s = format!("error: {e}");
    if let Some(span) = e.location() {
        let _ = write!(s, "\n  --> {}", location(span, map));
    }
    for entry in e.stack() {
        let _ = write!(
            s,
            "\n  in {} at {}",
            entry.routine,
            location(entry.span, map)
        );
    }
    s
}
