//! Trigger points through `rapidvc run`: `TriggL` with `TriggIO` (`\Start`, from the end, `\Time`,
//! `\DODelay`, a group output) and `TriggEquip` (`EquipLag`), and `MoveLDO`/`MoveJDO`/`MoveCDO` at
//! stop points and in a corner.
//!
//! The cases are in `tests/fixtures/motion_triggers/` (see `common::motion_run`); every case runs
//! twice and must give bit-identical events and traces. The output times are then checked against
//! the trace: on the line of the fixtures the TCP's path length is its progress in y, so each
//! output must change on the first sample at or past its point, shifted by its delay or lead.

mod common;
use common::motion_run::Run;

fn check(name: &str) -> Run {
    common::motion_run::check("motion_triggers", name)
}

/// One 4 ms interpolation cycle.
const CYCLE_S: f64 = 0.004;

/// The single change of `signal` in the events, at its time.
fn change(run: &Run, signal: &str) -> f64 {
    let t = run.times("signal_change", "signal", signal);
    assert_eq!(t.len(), 1, "{signal} changes once: {t:?}");
    t[0]
}

#[test]
fn trigg_line() {
    let run = check("trigg_line");
    let start = run.first("move_start");
    let line_start = run
        .times("move_start", "instruction", "TriggL")
        .first()
        .copied()
        .unwrap_or(start);
    // 50 mm after the start of the line from y = -100.
    let t1 = run.first_row(line_start, |p| p[1] >= -50.0);
    assert!((change(&run, "do1") - t1).abs() < 1e-9, "do1 at {t1} s");
    // 30 mm before its end at y = 100.
    let t2 = run.first_row(line_start, |p| p[1] >= 70.0);
    assert!((change(&run, "do2") - t2).abs() < 1e-9, "do2 at {t2} s");
    // 0.2 s before the robot stands on p2 (on the cycle at or before).
    let fine = run.times("fine_point_reached", "instruction", "TriggL")[0];
    let t3 = change(&run, "do3");
    assert!(
        fine - t3 >= 0.2 - 1e-9 && fine - t3 < 0.2 + CYCLE_S,
        "do3 at {t3} s, p2 at {fine} s"
    );
    // TriggEquip leads by 0.1 s: set 0.1 s before the TCP is 100 mm along (0.1 as a 32-bit
    // `num` is 0.1 + 1.5e-9, hence the tolerance here and below).
    let t4 = run.first_row(line_start, |p| p[1] >= 0.0);
    assert!(
        (change(&run, "do4") - (t4 - 0.1)).abs() < 1e-6,
        "do4 0.1 s before {t4} s"
    );
    // The second line from p2: go1 is 7 from 0.05 s after the TCP is 20 mm along.
    let second = run.times("move_start", "instruction", "TriggL")[1];
    let t5 = run.first_row(second, |p| p[1] <= 80.0);
    assert!(
        (change(&run, "go1") - (t5 + 0.05)).abs() < 1e-6,
        "go1 0.05 s after {t5} s"
    );
}

#[test]
fn move_do() {
    let run = check("move_do");
    // At a stop point: when the robot stands on p2.
    let fine = run.times("fine_point_reached", "instruction", "MoveLDO")[0];
    assert!((change(&run, "do1") - fine).abs() < 1e-9, "do1 at {fine} s");
    // In a corner: in the middle of the corner path, which passes p3 at a distance and is
    // symmetric about the bisector of the corner: the sample there is the one nearest to p3.
    let t2 = change(&run, "do2");
    // The corner between the fly-by MoveLDO to p3 and the MoveL back to p2.
    let (from, to) = (
        run.times("move_start", "instruction", "MoveLDO")[1],
        run.times("fine_point_reached", "instruction", "MoveL")[0],
    );
    let nearest = run.nearest_row(from, to, [450.0, 100.0, 400.0]);
    assert!(
        (t2 - nearest).abs() <= 2.0 * CYCLE_S + 1e-9,
        "do2 at {t2} s, nearest to p3 at {nearest} s"
    );
    let row = run.row_at(t2);
    assert!(
        Run::speed(row) > 1.0,
        "the robot passes the corner at speed"
    );
    for (signal, instruction) in [("do3", "MoveJDO"), ("do4", "MoveCDO")] {
        let fine = run.times("fine_point_reached", "instruction", instruction)[0];
        assert!(
            (change(&run, signal) - fine).abs() < 1e-9,
            "{signal} at {fine} s"
        );
    }
}
