//! Success rates and mean times of the inverse kinematics, with the `k` crate as comparator.
//!
//! `cargo run --release --example ik_stats [-- --quick]`
//!
//! 1. Analytic IK, IRB 120: 100,000 random joint vectors within the limits, FK, then IK with the
//!    configuration of the original joints; counts how often exactly the original comes back.
//! 2. Numerical IK on UR5, IRB 120 (its URDF chain) and Panda: 10,000 random reachable poses,
//!    tolerance 1e-6 m / 1e-6 rad, started from the mid-range seed; the same poses and seed for
//!    `k::JacobianIkSolver`.
//!
//! The example reads the clock (timing is its purpose); the library never does.

use std::time::Instant;

use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;
use rapidvc::kinematics::Pose;
use rapidvc::robot::{self, IkRequest, RobotModel};

#[path = "../benches/support/kinematics.rs"]
mod support;

use support::{cpu_ns, random_q, to_k};

/// Wall and CPU time per item in µs for a closure run once over `count` items.
struct Timer {
    wall: Instant,
    cpu: u64,
}

impl Timer {
    fn start() -> Self {
        Timer {
            wall: Instant::now(),
            cpu: cpu_ns(),
        }
    }
    fn per_item_us(&self, count: usize) -> (f64, f64) {
        let wall = self.wall.elapsed().as_secs_f64() * 1e6 / count as f64;
        let cpu = (cpu_ns() - self.cpu) as f64 * 1e-3 / count as f64;
        (wall, cpu)
    }
}

fn analytic_recovery(count: usize) {
    let model = robot::default_robot();
    let mut rng = Pcg64Mcg::seed_from_u64(2024);
    let cases: Vec<(Vec<f64>, Pose)> = (0..count)
        .map(|_| {
            let q = random_q(&model, &mut rng);
            let pose = model.fk(&q).unwrap();
            (q, pose)
        })
        .collect();
    let start = Timer::start();
    let mut recovered = 0;
    let mut worst = 0.0f64;
    for (q, pose) in &cases {
        let conf = model.conf(q);
        if let Ok(sol) = model.ik(pose, &IkRequest { conf, seed: None }) {
            let err = sol
                .iter()
                .zip(q)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            worst = worst.max(err);
            if err < 1e-6 {
                recovered += 1;
            }
        }
    }
    let (wall, cpu) = start.per_item_us(count);
    let rapidvc::robot::IkSolver::Opw(params) = &model.solver else {
        unreachable!()
    };
    let t = Timer::start();
    let mut valid = 0;
    for (_, pose) in &cases {
        valid += params.inverse(pose).valid.iter().filter(|v| **v).count();
    }
    let (w, c) = t.per_item_us(count);
    println!(
        "raw OPW branches (8, unfiltered): {w:.3} µs wall, {c:.3} µs CPU per pose ({valid} branches)"
    );
    println!(
        "analytic IK irb120: configuration recovered {recovered}/{count} ({:.3} %), worst joint error {worst:.2e} rad, {wall:.3} µs wall, {cpu:.3} µs CPU per IK with conf selection",
        100.0 * recovered as f64 / count as f64,
    );
}

/// Loads the same URDF into `k`, with the serial chain ending at `end_joint`.
fn k_chain(urdf: &str, end_joint: &str) -> k::SerialChain<f64> {
    let chain = k::Chain::<f64>::from_urdf_file(urdf).expect("k loads the URDF");
    let end = chain.find(end_joint).expect("end joint exists");
    k::SerialChain::from_end(end)
}

fn numerical(name: &str, model: &RobotModel, urdf: &str, end_joint: &str, count: usize) {
    let mut rng = Pcg64Mcg::seed_from_u64(77);
    let originals: Vec<Vec<f64>> = (0..count).map(|_| random_q(model, &mut rng)).collect();
    let poses: Vec<Pose> = originals.iter().map(|q| model.fk(q).unwrap()).collect();
    let seed = model.mid_range();
    let mut solver = model.numerical;
    if let Ok(v) = std::env::var("IK_DAMPING") {
        solver.damping = v.parse().unwrap();
    }
    if let Ok(v) = std::env::var("IK_NULL") {
        solver.nullspace_gain = v.parse().unwrap();
    }
    if let Ok(v) = std::env::var("IK_MAX_ITER") {
        solver.max_iterations = v.parse().unwrap();
    }
    let start = Timer::start();
    let mut ok = 0;
    let mut iterations = 0;
    let mut restarts = 0;
    for (pose, original) in poses.iter().zip(&originals) {
        let result = solver.solve(&model.chain, pose, &seed);
        if let (Err(e), true) = (&result, std::env::var("IK_DEBUG").is_ok()) {
            let deg: Vec<String> = original
                .iter()
                .map(|v| format!("{:.1}", v.to_degrees()))
                .collect();
            println!("  failed {name}: {e} for q = [{}] deg", deg.join(", "));
        }
        if let Ok(sol) = result {
            let reached = model.fk(&sol.q).unwrap();
            if reached.distance_m(pose) <= 1e-6 && reached.angle_to_rad(pose) <= 1e-6 {
                ok += 1;
            }
            iterations += sol.iterations;
            restarts += sol.restarts;
        }
    }
    let (wall, cpu) = start.per_item_us(count);
    println!(
        "numerical IK {name:8} rapidvc: success {ok}/{count} ({:.2} %), mean {wall:.1} µs wall, {cpu:.1} µs CPU, mean iterations {:.1}, restarts {restarts}",
        100.0 * ok as f64 / count as f64,
        iterations as f64 / count as f64
    );
    if std::env::args().any(|a| a == "--no-k") {
        return;
    }
    let arm = k_chain(urdf, end_joint);
    let k_solver = k::JacobianIkSolver::new(1e-6, 1e-6, 0.5, 1000);
    let start = Timer::start();
    let mut ok = 0;
    for pose in &poses {
        arm.set_joint_positions_clamped(&seed);
        arm.update_transforms();
        use k::InverseKinematicsSolver;
        let result = k_solver.solve(&arm, &to_k(pose));
        if let (Err(e), true) = (&result, std::env::var("IK_DEBUG").is_ok()) {
            println!("  k failed {name}: {e}");
        }
        if result.is_ok() {
            let q = arm.joint_positions();
            let reached = model.fk(&q).unwrap();
            if reached.distance_m(pose) <= 1e-6 && reached.angle_to_rad(pose) <= 1e-6 {
                ok += 1;
            }
        }
    }
    let (wall, cpu) = start.per_item_us(count);
    println!(
        "numerical IK {name:8} k:       success {ok}/{count} ({:.2} %), mean {wall:.1} µs wall, {cpu:.1} µs CPU",
        100.0 * ok as f64 / count as f64,
    );
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let (n_analytic, n_numerical) = if quick {
        (10_000, 1_000)
    } else {
        (100_000, 10_000)
    };
    analytic_recovery(n_analytic);
    let root = env!("CARGO_MANIFEST_DIR");
    let urdf = |name: &str| format!("{root}/robots/{name}.urdf");
    let ur5 = robot::builtin("ur5").unwrap();
    numerical("ur5", &ur5, &urdf("ur5"), "joint_6-tool0", n_numerical);
    let irb120 = robot::load(&urdf("irb120"), None).unwrap();
    numerical(
        "irb120",
        &irb120,
        &urdf("irb120"),
        "joint_6-tool0",
        n_numerical,
    );
    let panda = robot::builtin("panda").unwrap();
    numerical(
        "panda",
        &panda,
        &urdf("panda"),
        "joint_7-flange",
        n_numerical,
    );
}
