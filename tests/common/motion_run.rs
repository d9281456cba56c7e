//! One `rapidvc run` of a motion fixture with its events and trace, run twice for bit-identical
//! output: `tests/fixtures/<folder>/<case>.mod` (or a controller backup in the folder `<case>/`)
//! with the expected TP output in `<case>.out`,
//! optionally `<case>.err` (lines the error report must contain; the run must then fail),
//! `<case>.events` (events that must appear, see [`super::event_matches`]) and `<case>.io.toml`
//! (the signal table and stimuli, `--io`).

use std::path::{Path, PathBuf};
use std::process::Command;

pub struct Run {
    pub events: Vec<serde_json::Value>,
    /// Trace rows: `t_s`, the joints in degrees, x, y, z in mm, the quaternion, the TCP speed.
    pub rows: Vec<Vec<f64>>,
    pub dof: usize,
}

impl Run {
    pub fn tcp(&self, row: &[f64]) -> [f64; 3] {
        [row[1 + self.dof], row[2 + self.dof], row[3 + self.dof]]
    }

    pub fn speed(row: &[f64]) -> f64 {
        row[row.len() - 1]
    }

    /// The times (s) of the events named `event` whose `key` field is `value`.
    pub fn times(&self, event: &str, key: &str, value: &str) -> Vec<f64> {
        self.events
            .iter()
            .filter(|e| e.get("event").and_then(|v| v.as_str()) == Some(event))
            .filter(|e| e.get(key).and_then(|v| v.as_str()) == Some(value))
            .filter_map(|e| e.get("t_s")?.as_f64())
            .collect()
    }

    /// The time (s) of the first event named `event`.
    pub fn first(&self, event: &str) -> f64 {
        self.events
            .iter()
            .find(|e| e.get("event").and_then(|v| v.as_str()) == Some(event))
            .and_then(|e| e.get("t_s")?.as_f64())
            .unwrap_or_else(|| panic!("no {event} event"))
    }

    /// The times (s) and values of the signal's changes in the events file.
    pub fn signal_changes(&self, name: &str) -> Vec<(f64, f64)> {
        self.events
            .iter()
            .filter(|e| e.get("event").and_then(|v| v.as_str()) == Some("signal_change"))
            .filter(|e| e.get("signal").and_then(|v| v.as_str()) == Some(name))
            .filter_map(|e| Some((e.get("t_s")?.as_f64()?, e.get("value")?.as_f64()?)))
            .collect()
    }

    /// The index of the trace row at `t_s` exactly (to the printed precision).
    pub fn row_index(&self, t_s: f64) -> usize {
        self.rows
            .iter()
            .position(|r| (r[0] - t_s).abs() < 1e-9)
            .unwrap_or_else(|| panic!("no trace row at {t_s} s"))
    }

    /// The time of the first trace row from `from_s` on whose TCP satisfies `past`.
    pub fn first_row(&self, from_s: f64, past: impl Fn([f64; 3]) -> bool) -> f64 {
        self.rows
            .iter()
            .find(|r| r[0] >= from_s - 1e-9 && past(self.tcp(r)))
            .map(|r| r[0])
            .expect("the TCP gets there")
    }

    /// The time of the trace row from `from_s` to `to_s` whose TCP is nearest to `point_mm`.
    pub fn nearest_row(&self, from_s: f64, to_s: f64, point_mm: [f64; 3]) -> f64 {
        let dist = |r: &Vec<f64>| {
            let p = self.tcp(r);
            (0..3).map(|i| (p[i] - point_mm[i]).powi(2)).sum::<f64>()
        };
        self.rows
            .iter()
            .filter(|r| r[0] >= from_s && r[0] <= to_s)
            .min_by(|a, b| dist(a).total_cmp(&dist(b)))
            .map(|r| r[0])
            .expect("samples in the interval")
    }

    /// The number at the end of the TP line that starts with `prefix`.
    pub fn tp_number(&self, prefix: &str) -> f64 {
        self.events
            .iter()
            .filter(|e| e.get("event").and_then(|v| v.as_str()) == Some("tp_write"))
            .filter_map(|e| e.get("message")?.as_str()?.strip_prefix(prefix))
            .find_map(|rest| rest.trim().parse().ok())
            .unwrap_or_else(|| panic!("no TP line `{prefix}` with a number"))
    }

    /// The last trace row at or before `t_s` (the robot's sample when something happens between
    /// two cycles, a TRAP at a timer's time, say).
    pub fn row_at(&self, t_s: f64) -> &[f64] {
        self.rows
            .iter()
            .rev()
            .find(|r| r[0] <= t_s + 1e-9)
            .unwrap_or_else(|| panic!("no trace row at or before {t_s} s"))
    }
}

fn temp(name: &str, ext: &str, n: u32) -> PathBuf {
    std::env::temp_dir().join(format!(
        "rapidvc-motion-run-{name}-{}-{n}.{ext}",
        std::process::id()
    ))
}

/// One run: stdout, stderr, success, events text, trace text.
fn run_once(dir: &Path, name: &str, n: u32) -> (Vec<u8>, String, bool, String, String) {
    let (events_path, trace_path) = (temp(name, "jsonl", n), temp(name, "csv", n));
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_rapidvc"));
    // Run in the fixture folder, so the locations in messages carry the file name only; a folder
    // is a controller backup (SYS.cfg, event routines).
    cmd.current_dir(dir)
        .arg("run")
        .arg(if dir.join(name).is_dir() {
            name.to_string()
        } else {
            format!("{name}.mod")
        });
    // Signals and stimuli of the case, when it has them.
    let io = format!("{name}.io.toml");
    if dir.join(&io).is_file() {
        cmd.arg("--io").arg(io);
    }
    let out = cmd
        .arg("--events")
        .arg(&events_path)
        .arg("--trace")
        .arg(&trace_path)
        .output()
        .expect("rapidvc runs");
    let log = std::fs::read_to_string(&events_path).expect("events written");
    let trace = std::fs::read_to_string(&trace_path).expect("trace written");
    let _ = std::fs::remove_file(&events_path);
    let _ = std::fs::remove_file(&trace_path);
    (
        out.stdout,
        String::from_utf8_lossy(&out.stderr).into_owned(),
        out.status.success(),
        log,
        trace,
    )
}

pub fn check(folder: &str, name: &str) -> Run {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(folder);
    let (stdout, stderr, ok, log, trace) = run_once(&dir, name, 1);
    let again = run_once(&dir, name, 2);
    assert!(
        again.0 == stdout && again.3 == log && again.4 == trace,
        "{name}: two runs differ"
    );
    match std::fs::read_to_string(dir.join(format!("{name}.err"))) {
        Ok(wanted) => {
            assert!(!ok, "{name}: the run should fail");
            for line in wanted.lines().filter(|l| !l.trim().is_empty()) {
                assert!(stderr.contains(line), "{name}: `{line}` not in\n{stderr}");
            }
        }
        Err(_) => assert!(ok, "{name}: {stderr}"),
    }
    super::assert_tp_output(&dir, name, &stdout);
    let events: Vec<serde_json::Value> = log
        .lines()
        .map(|l| serde_json::from_str(l).expect("events are JSON lines"))
        .collect();
    if let Ok(wanted) = std::fs::read_to_string(dir.join(format!("{name}.events"))) {
        for line in wanted.lines().filter(|l| !l.trim().is_empty()) {
            assert!(
                events.iter().any(|e| super::event_matches(e, line)),
                "{name}: no event `{line}` in\n{log}"
            );
        }
    }
    let mut lines = trace.lines();
    let header = lines.next().expect("trace header");
    let dof = header.split(',').filter(|c| c.starts_with('j')).count();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().expect("number")).collect())
        .collect();
    Run { events, rows, dof }
}
