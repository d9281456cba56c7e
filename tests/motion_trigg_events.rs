//! Trigger points that act in the program task, through `rapidvc run`: `TriggInt` (`\Start`, from
//! the end, `\Time`, an interrupt asleep or deleted), `TriggCheckIO` (a failed check, one that
//! holds, `\StopMove`) and `MoveLSync`/`MoveJSync`/`MoveCSync` (a stop point, a corner, an
//! unknown procedure).
//!
//! The cases are in `tests/fixtures/motion_trigg_events/` (see `common::motion_run`); every case
//! runs twice and must give bit-identical events and traces. The TRAPs and procedures write to
//! the pendant, and the times of those lines are checked against the trace: on the lines of the
//! fixtures the TCP's path length is its progress in y, so each must run on the first sample at
//! or past its point.

mod common;
use common::motion_run::Run;

fn check(name: &str) -> Run {
    common::motion_run::check("motion_trigg_events", name)
}

/// One 4 ms interpolation cycle.
const CYCLE_S: f64 = 0.004;

/// The times of the pendant lines `text`.
fn written(run: &Run, text: &str) -> Vec<f64> {
    run.times("tp_write", "message", text)
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

#[test]
fn trigg_int() {
    let run = check("trigg_int");
    let lines = run.times("move_start", "instruction", "TriggL");
    assert_eq!(lines.len(), 4, "four lines: {lines:?}");
    let start = written(&run, "start trigger");
    assert_eq!(start.len(), 2, "the start trigger on both lines: {start:?}");
    // 50 mm after the start of the line from y = -100, and of the line back from y = 100.
    let t1 = run.first_row(lines[0], |p| p[1] >= -50.0);
    assert!(
        close(start[0], t1),
        "first at {} s, TCP there at {t1} s",
        start[0]
    );
    let t2 = run.first_row(lines[1], |p| p[1] <= 50.0);
    assert!(
        close(start[1], t2),
        "second at {} s, TCP there at {t2} s",
        start[1]
    );
    // 30 mm before the end at y = 100.
    let end = written(&run, "end trigger");
    let t3 = run.first_row(lines[0], |p| p[1] >= 70.0);
    assert!(
        end.len() == 1 && close(end[0], t3),
        "{end:?}, TCP there at {t3} s"
    );
    // 0.2 s before the robot stands on p1 (on the cycle at or before), while the program waits
    // in WaitTime.
    let fine = run.times("fine_point_reached", "instruction", "TriggL")[1];
    let time = written(&run, "time trigger");
    assert_eq!(time.len(), 1, "{time:?}");
    let lead = fine - time[0];
    assert!(
        (0.2 - 1e-9..=0.2 + CYCLE_S + 1e-9).contains(&lead),
        "{lead} s before the stop point"
    );
    assert!(written(&run, "asleep, must not run").is_empty());
}

#[test]
fn move_sync() {
    let run = check("move_sync");
    // At a stop point: when the robot stands on p2.
    let fine = run.times("fine_point_reached", "instruction", "MoveLSync")[0];
    let at_p2 = written(&run, "at p2");
    assert!(
        at_p2.len() == 1 && close(at_p2[0], fine),
        "{at_p2:?}, p2 at {fine} s"
    );
    // In the corner at p3: the middle of the corner path, which is symmetric about the bisector
    // of the corner, so the sample there is the one nearest to p3, and the robot is moving.
    let t = written(&run, "at p3")[0];
    let (from, to) = (
        run.times("move_start", "instruction", "MoveLSync")[1],
        run.times("fine_point_reached", "instruction", "MoveL")[0],
    );
    let nearest = run.nearest_row(from, to, [450.0, 100.0, 400.0]);
    assert!(
        (t - nearest).abs() <= 2.0 * CYCLE_S + 1e-9,
        "at p3 at {t} s, nearest to p3 at {nearest} s"
    );
    assert!(Run::speed(run.row_at(t)) > 1.0, "the robot passes p3");
    for (text, instruction) in [("at p1", "MoveJSync"), ("at p2 by the circle", "MoveCSync")] {
        let fine = run.times("fine_point_reached", "instruction", instruction)[0];
        let at = written(&run, text);
        assert!(
            at.len() == 1 && close(at[0], fine),
            "{text}: {at:?}, stop point at {fine} s"
        );
    }
}

#[test]
fn move_sync_unknown() {
    check("move_sync_unknown");
}

#[test]
fn check_io() {
    let run = check("check_io");
    let lines = run.times("move_start", "instruction", "TriggL");
    // The failed check 50 mm after the start of the first line.
    let fail = written(&run, "di1 was not 1");
    let t1 = run.first_row(lines[0], |p| p[1] >= -50.0);
    assert!(
        fail.len() == 1 && close(fail[0], t1),
        "{fail:?}, TCP there at {t1} s"
    );
    let failed = run.times("trigger_check_failed", "event", "trigger_check_failed");
    assert_eq!(failed.len(), 2, "two failed checks: {failed:?}");
    assert!(written(&run, "do1 was 1, must not run").is_empty());
    // \StopMove: 100 mm after the start of the line back (y = 0) the robot brakes on the path,
    // stands still while the TRAP waits 0.5 s, and goes on to p1 after StartMove.
    let t2 = run.first_row(lines[1], |p| p[1] <= 0.0);
    let stopped = written(&run, "stopped, moving TRUE");
    assert!(
        stopped.len() == 1 && close(stopped[0], t2),
        "{stopped:?}, TCP there at {t2} s"
    );
    let restarted = written(&run, "restarted")[0];
    assert!(close(restarted - t2, 0.5), "StartMove at {restarted} s");
    let resting: Vec<&Vec<f64>> = run
        .rows
        .iter()
        .filter(|r| r[0] > t2 && r[0] <= restarted && Run::speed(r) < 1e-6)
        .collect();
    assert!(!resting.is_empty(), "the robot stands before StartMove");
    let y = run.tcp(resting[0])[1];
    assert!(
        y < 0.0 && y > -20.0,
        "it stopped {y} mm past the check on its path"
    );
    let last = run.tcp(run.rows.last().expect("rows"));
    assert!(
        (last[1] + 100.0).abs() < 1e-3,
        "the robot reaches p1: {last:?}"
    );
}
