//! The motion part of `rapidvc run`: robot, cycle, PTP variant, and the trace/events/plot/summary
//! outputs around the interpreter run.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use crate::controller::Controller;
use crate::motion::{MotionSettings, Planner, PtpSync, RapidMotion};
use crate::rapid::source::SourceMap;
use crate::robot::{self, RobotModel};
use crate::trace::{AtomicFile, CsvTrace, ModelInfo, Recorder, plot};

/// What the CLI keeps to write the outputs after the run.
pub struct MotionRun {
    pub recorder: Arc<Mutex<Recorder>>,
    pub robot: RobotModel,
    pub settings: MotionSettings,
    pub events: Option<PathBuf>,
    pub plot: Option<PathBuf>,
    pub summary: Option<PathBuf>,
    pub title: String,
}

/// The motion options of `rapidvc run`.
pub struct MotionOptions<'a> {
    pub robot: Option<&'a str>,
    pub cycle_ms: f64,
    pub ptp: &'a str,
    pub trace: Option<&'a Path>,
    pub events: Option<&'a Path>,
    pub plot: Option<&'a Path>,
    pub summary: Option<&'a Path>,
    pub title: String,
}

/// Loads the robot, opens the trace and plugs the motion port into `controller`.
pub fn setup(
    options: &MotionOptions<'_>,
    map: &SourceMap,
    controller: &mut Controller,
) -> Result<MotionRun, String> {
    let robot = match options.robot {
        Some(spec) => robot::load(spec, None).map_err(|e| e.to_string())?,
        None => robot::default_robot(),
    };
    let settings = settings(options)?;
    let csv = match options.trace {
        Some(path) => {
            let file = AtomicFile::create(path)
                .map_err(|e| format!("cannot create {}: {e}", path.display()))?;
            let kinds = robot.axes.iter().map(|a| a.kind).collect();
            Some(
                CsvTrace::new(file, kinds)
                    .map_err(|e| format!("cannot write {}: {e}", path.display()))?,
            )
        }
        None => None,
    };
    let mut rec = Recorder::new(csv, options.plot.is_some());
    if std::io::stderr().is_terminal() {
        rec.set_progress(progress_line());
    }
    let recorder = Arc::new(Mutex::new(rec));
    let planner = Planner::new(robot.clone(), settings, &robot.home).map_err(|e| e.to_string())?;
    let map = map.clone();
    let locate = Box::new(move |span| super::run::location(span, &map));
    controller.motion = Box::new(RapidMotion::new(planner, Arc::clone(&recorder), locate));
    controller.robot_type = Some(robot.name.clone());
    if options.events.is_some() {
        controller.events = Some(Vec::new());
    }
    Ok(MotionRun {
        recorder,
        robot,
        settings,
        events: options.events.map(Path::to_path_buf),
        plot: options.plot.map(Path::to_path_buf),
        summary: options.summary.map(Path::to_path_buf),
        title: options.title.clone(),
    })
}

/// The cycle and PTP options checked, as motion settings.
pub fn settings(options: &MotionOptions<'_>) -> Result<MotionSettings, String> {
    if !(options.cycle_ms.is_finite() && options.cycle_ms >= 0.1 && options.cycle_ms <= 100.0) {
        return Err(format!(
            "--cycle-ms {} must lie between 0.1 and 100",
            options.cycle_ms
        ));
    }
    let ptp = PtpSync::parse(options.ptp).ok_or_else(|| {
        format!(
            "--ptp `{}`: expected synchronous, asynchronous or phase",
            options.ptp
        )
    })?;
    let settings = MotionSettings {
        cycle_ns: (options.cycle_ms * 1e6).round() as u64,
        ptp_sync: ptp,
        ..MotionSettings::default()
    };
    Ok(settings)
}

/// The progress display on a terminal: the simulated time, rewritten in place at most four times a
/// wall-clock second once a run has taken more than a second.
fn progress_line() -> crate::trace::recorder::Progress {
    let started = Instant::now();
    let mut shown = started;
    Box::new(move |t_s: f64| {
        let now = Instant::now();
        if now.duration_since(started).as_secs_f64() < 1.0
            || now.duration_since(shown).as_secs_f64() < 0.25
        {
            return;
        }
        shown = now;
        let mut err = std::io::stderr().lock();
        let _ = write!(err, "\r\x1b[Ksimulated {t_s:.1} s");
        let _ = err.flush();
    })
}

/// Finishes the motion (also after a runtime error) and writes the outputs.
/// Returns the one-line cycle-time report for stderr.
pub fn finish(run: &MotionRun, controller: &mut Controller) -> Result<String, String> {
    // After a runtime error the interpreter did not finish the motion; the robot stops on its path.
    let _ = controller.motion.finish(&mut controller.clock);
    // World-zone outputs on the last samples (`WZDOSet`) are applied, so the events show them.
    controller.sync_zone_signals();
    let mut rec = match run.recorder.lock() {
        Ok(g) => g,
        Err(poisoned) => poisoned.into_inner(),
    };
    if let Some(events) = controller.events.take() {
        rec.controller_events(&events);
    }
    rec.commit_trace()
        .map_err(|e| format!("cannot write the trace: {e}"))?;
    let summary = rec.summary(ModelInfo::new(&run.robot, &run.settings));
    if let Some(path) = &run.events {
        AtomicFile::write_all(path, rec.events_jsonl().as_bytes())
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    if let Some(path) = &run.summary {
        let json = serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?;
        AtomicFile::write_all(path, json.as_bytes())
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    if let (Some(path), Some(data)) = (&run.plot, &rec.plot) {
        let svg = plot::render_svg(data, &run.title)?;
        AtomicFile::write_all(path, svg.as_bytes())
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    if std::io::stderr().is_terminal() {
        // Clears the progress line before the summary line.
        eprint!("\r\x1b[K");
    }
    Ok(format!(
        "cycle time {:.3} s, {} motion instructions, path {:.1} mm, {} corner path failures, robot {}",
        summary.total_time_s,
        summary.instructions.len(),
        summary.path_length_mm,
        summary.corner_path_failures,
        run.robot.name
    ))
}
