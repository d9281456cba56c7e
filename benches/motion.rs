//! Motion benchmark: a 200-move MoveL/MoveJ/MoveC program with zones, planned and sampled every
//! 4 ms with the trace CSV written (to memory), on the IRB 120 (analytic IK) and the UR5
//! (numerical IK).
//!
//! `cargo bench --bench motion -- --warm-up-time 1 --measurement-time 3`
//!
//! The figure of merit is simulated seconds per wall second (target ≥ 2000 on the IRB 120); the
//! bench prints the simulated duration of each program so the ratio is the simulated duration
//! divided by criterion's time per iteration.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use rapidvc::motion::workload::{Workspace, random_moves};
use rapidvc::motion::{
    MotionEvent, MotionSample, MotionSettings, MotionSink, MoveCommand, Planner,
};
use rapidvc::robot::{self, RobotModel};
use rapidvc::trace::CsvTrace;

/// Writes the trace CSV into a reused buffer.
struct CsvSink(CsvTrace<Vec<u8>>, f64);

impl MotionSink for CsvSink {
    fn sample(&mut self, sample: &MotionSample) {
        let _ = self.0.write(sample);
        self.1 = sample.t_s;
    }
    fn event(&mut self, _event: &MotionEvent) {}
}

/// Plans and samples the program; returns the simulated duration in seconds.
fn run(robot: &RobotModel, start: &[f64], moves: &[MoveCommand]) -> f64 {
    let mut planner =
        Planner::new(robot.clone(), MotionSettings::default(), start).expect("planner");
    planner.modes.conf_j = false;
    planner.modes.conf_l = false;
    let kinds = robot.axes.iter().map(|a| a.kind).collect();
    let mut sink = CsvSink(
        CsvTrace::new(Vec::with_capacity(1 << 24), kinds).expect("header"),
        0.0,
    );
    let mut now = 0;
    for cmd in moves {
        let o = planner
            .push(cmd, false, now, &mut sink)
            .expect("the bench program plans");
        now = o.continue_at_ns;
    }
    planner.finish(now, &mut sink);
    sink.1
}

fn bench(c: &mut Criterion) {
    let cases = [
        (
            "irb120",
            Workspace::IRB120,
            vec![0.0, 0.0, 0.0, 0.0, 90f64.to_radians(), 0.0],
        ),
        ("ur5", Workspace::UR5, Vec::new()),
    ];
    for (name, ws, start) in cases {
        let robot = robot::builtin(name).expect("robot");
        let start = if start.is_empty() {
            robot.home.to_vec()
        } else {
            start
        };
        let moves = random_moves(&ws, 7, 200);
        let simulated = run(&robot, &start, &moves);
        eprintln!("{name}: 200 moves, {simulated:.3} s simulated at 4 ms");
        c.bench_function(&format!("motion_200_moves_{name}"), |b| {
            b.iter(|| black_box(run(&robot, &start, black_box(&moves))))
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
