//! Path settings through `rapidvc run`: `PathAccLim` (the TCP's acceleration and deceleration
//! along the path, checked on the trace against the programmed limits) and its wrong uses.
//!
//! The cases are in `tests/fixtures/motion_path/` (see `common::motion_run`); every case runs twice
//! and must give bit-identical events and traces.

mod common;
use common::motion_run::Run;

fn check(name: &str) -> Run {
    common::motion_run::check("motion_path", name)
}

/// The TCP's tangential acceleration (m/s²) on the trace rows between `from_s` and `to_s`: the
/// change of the speed column per cycle. The speed is the TCP's speed along its line, so this is
/// the acceleration along the path, averaged over a cycle.
fn path_accelerations(run: &Run, from_s: f64, to_s: f64) -> Vec<f64> {
    let rows: Vec<&Vec<f64>> = run
        .rows
        .iter()
        .filter(|r| r[0] >= from_s - 1e-9 && r[0] <= to_s + 1e-9)
        .collect();
    rows.windows(2)
        .map(|w| (Run::speed(w[1]) - Run::speed(w[0])) * 1e-3 / (w[1][0] - w[0][0]))
        .collect()
}

#[test]
fn path_acc_lim() {
    let run = check("path_acc_lim");
    let starts = run.times("move_start", "instruction", "MoveL");
    let ends = run.times("fine_point_reached", "instruction", "MoveL");
    assert_eq!((starts.len(), ends.len()), (3, 3), "{starts:?} {ends:?}");
    let extremes = |i: usize| {
        let a = path_accelerations(&run, starts[i], ends[i]);
        let up = a.iter().copied().fold(f64::MIN, f64::max);
        let down = a.iter().copied().fold(f64::MAX, f64::min);
        (up, down)
    };
    // Without limits the robot speeds up and slows down far faster than the limits below.
    let (up, down) = extremes(0);
    assert!(up > 2.0 && down < -2.0, "free line: {up} / {down} m/s²");
    // With PathAccLim: at most 1 m/s² up and 0.5 m/s² down, and the limits are what the move
    // uses (it gets within 5 % of each).
    let (up, down) = extremes(1);
    assert!(up <= 1.0 + 1e-6 && up > 0.95, "speeding up at {up} m/s²");
    assert!(
        (-0.5 - 1e-6..-0.475).contains(&down),
        "slowing down at {down} m/s²"
    );
    // PathAccLim FALSE, FALSE: the line back is as free as the first.
    let (up, down) = extremes(2);
    assert!(
        up > 2.0 && down < -2.0,
        "after the reset: {up} / {down} m/s²"
    );
}

#[test]
fn path_acc_lim_bad() {
    check("path_acc_lim_bad");
}
