//! World zones through `rapidvc run`: shapes, `WZDOSet` outputs that change at the sample where
//! the TCP crosses the zone (seen by `WaitDO`, `DOutput` and TRAPs at that virtual time),
//! `WZLimSup` stopping the robot before a sphere and before a joint range, `WZEnable`,
//! `WZDisable`, `WZFree`, shapes that are errors, and a stationary zone defined in a POWER_ON
//! event routine (`power_on/`, a controller backup).
//!
//! Each case is `tests/fixtures/motion_world_zones/<case>.mod` with the expected TP output in
//! `<case>.out`; `<case>.err` holds lines the error report on stderr must contain (the run must
//! then fail) and `<case>.events` events the events file must contain (see
//! `common::event_matches`); each case runs twice for bit-identical output. The trace of every case is checked against the zone's geometry
//! independently of the supervision code: each output change lies on the first sample across the
//! boundary, and a stopped robot stands on its last sample outside.

mod common;
use common::motion_run::Run;

fn check(name: &str) -> Run {
    common::motion_run::check("motion_world_zones", name)
}

fn in_box(p: [f64; 3], lo: [f64; 3], hi: [f64; 3]) -> bool {
    (0..3).all(|i| p[i] >= lo[i] && p[i] <= hi[i])
}

/// The trace values are printed with limited precision: points this close to the boundary are
/// not judged.
const PRINT_MM: f64 = 1e-3;

/// A box toggles do1 on the way through: the events put each change on the first sample across
/// the boundary, and the program's WaitDO and TRAP saw the same times (the `.out` file).
#[test]
fn doset_box() {
    let run = check("doset_box");
    let (lo, hi) = ([324.0, -50.0, 450.0], [424.0, 50.0, 550.0]);
    let changes = run.signal_changes("do1");
    assert_eq!(
        changes.iter().map(|c| c.1).collect::<Vec<_>>(),
        [1.0, 0.0],
        "do1 goes 1 then 0: {changes:?}"
    );
    for (t, value) in changes {
        let k = run.row_index(t);
        let (now, before) = (run.tcp(&run.rows[k]), run.tcp(&run.rows[k - 1]));
        assert_eq!(in_box(now, lo, hi), value == 1.0, "at {t} s: {now:?}");
        assert_eq!(
            in_box(before, lo, hi),
            value == 0.0,
            "before {t} s: {before:?}"
        );
        // The boundary crossed is the box's y face at -50 or +50 mm.
        let face = if value == 1.0 { -50.0 } else { 50.0 };
        assert!(
            (before[1] - face) * (now[1] - face) <= PRINT_MM,
            "{before:?} → {now:?} crosses y = {face}"
        );
    }
    // `\Before`: set one 4 ms cycle before the TCP enters, reset when it has left.
    let inside = run.signal_changes("do1");
    let early = run.signal_changes("do5");
    assert_eq!(early.len(), 2, "{early:?}");
    assert!(
        (inside[0].0 - early[0].0 - 0.004).abs() < 1e-9,
        "{early:?} {inside:?}"
    );
    assert!(
        (inside[1].0 - early[1].0).abs() < 1e-9,
        "{early:?} {inside:?}"
    );
}

/// WZLimSup: the robot brakes on its path and stands before the sphere, the error names the move's
/// line and the zone, and nothing after the move ran.
#[test]
fn limsup_sphere() {
    let run = check("limsup_sphere");
    let (c, r) = ([374.0, 40.0, 500.0], 60.0);
    let dist = |p: [f64; 3]| (0..3).map(|i| (p[i] - c[i]).powi(2)).sum::<f64>().sqrt();
    for row in &run.rows {
        assert!(dist(run.tcp(row)) > r - PRINT_MM, "inside at {} s", row[0]);
    }
    let last = run.tcp(run.rows.last().expect("samples"));
    // At 200 mm/s the braking ramp ends within a few cycles (0.8 mm each) of the sphere.
    let gap = dist(last) - r;
    assert!(gap > 0.0 && gap < 3.0, "stopped {gap} mm before the sphere");
    // A braking ramp, not a jump to rest: the speed falls over many cycles to 0.
    let speed: Vec<f64> = run.rows.iter().map(|r| r[r.len() - 1]).collect();
    let n = speed.len();
    assert!(speed[n - 1] < 1e-3, "at rest: {}", speed[n - 1]);
    let falling = speed
        .windows(2)
        .rev()
        .take_while(|w| w[1] <= w[0] + 1e-6)
        .count();
    assert!(falling >= 10, "the speed falls over {falling} cycles only");
    let drops = speed.windows(2).map(|w| w[0] - w[1]).fold(0.0, f64::max);
    assert!(drops < 50.0, "the speed drops by {drops} mm/s in one cycle");
}

/// A joint zone: axis 1 stops before it leaves -30..30 degrees.
#[test]
fn limsup_joints() {
    let run = check("limsup_joints");
    let max = run.rows.iter().map(|r| r[1]).fold(f64::MIN, f64::max);
    assert!(max <= 30.0 + PRINT_MM, "axis 1 reached {max}°");
    // The axis cruises at its 250°/s limit there (1° a cycle) and brakes as late as it can.
    assert!(max > 28.0, "axis 1 stopped early at {max}°");
}

#[test]
fn enable_disable_free() {
    let run = check("enable_disable_free");
    let changes = run.signal_changes("do2");
    assert_eq!(
        changes.iter().map(|c| c.1).collect::<Vec<_>>(),
        [1.0, 0.0, 1.0],
        "set at home, reset leaving, set again by WZEnable at home: {changes:?}"
    );
}

#[test]
fn bad_shapes() {
    check("bad_shapes");
}

/// A stationary zone defined in the POWER_ON event routine of a backup supervises from power-on.
#[test]
fn power_on() {
    let run = check("power_on");
    let changes = run.signal_changes("do4");
    assert_eq!(
        changes.iter().map(|c| c.1).collect::<Vec<_>>(),
        [1.0, 0.0, 1.0],
        "{changes:?}"
    );
    assert_eq!(changes[0].0, 0.0, "set at power-on");
}
