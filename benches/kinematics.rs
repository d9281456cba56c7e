//! Kinematics benchmarks, each side by side with a comparator crate on the same inputs.
//!
//! `cargo bench --bench kinematics -- --warm-up-time 1 --measurement-time 3`
//!
//! - analytic IK of the IRB 120 (all eight branches) against `rs-opw-kinematics`;
//! - numerical IK on UR5, IRB 120 (URDF chain) and Panda from the mid-range seed against `k`;
//! - forward kinematics per call for 6 and 7 axes against `k`.
//!
//! Times are thread CPU time (`clock_gettime(CLOCK_THREAD_CPUTIME_ID)`), not wall time: the benchmark machine is shared,
//! and CPU time is what a comparison between two solvers on the same machine should count.
//! Success rates for the numerical solvers come from `examples/ik_stats.rs`.

use std::hint::black_box;

use criterion::measurement::{Measurement, ValueFormatter};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;
use rapidvc::kinematics::Pose;
use rapidvc::robot::{self, IkSolver, RobotModel};
use rs_opw_kinematics::kinematic_traits::Kinematics;

#[path = "support/kinematics.rs"]
mod support;

use support::{cpu_ns, random_q, to_k};

/// Thread CPU time in nanoseconds.
struct CpuTime;

struct NsFormatter;

impl ValueFormatter for NsFormatter {
    fn scale_values(&self, typical: f64, values: &mut [f64]) -> &'static str {
        let (factor, unit) = if typical < 1e3 {
            (1.0, "ns")
        } else if typical < 1e6 {
            (1e-3, "µs")
        } else if typical < 1e9 {
            (1e-6, "ms")
        } else {
            (1e-9, "s")
        };
        for v in values.iter_mut() {
            *v *= factor;
        }
        unit
    }

    fn scale_throughputs(
        &self,
        _typical: f64,
        throughput: &Throughput,
        values: &mut [f64],
    ) -> &'static str {
        let n = match throughput {
            Throughput::Elements(n) => *n as f64,
            _ => 1.0,
        };
        for v in values.iter_mut() {
            *v = n * 1e9 / *v;
        }
        "elem/s"
    }

    fn scale_for_machines(&self, _values: &mut [f64]) -> &'static str {
        "ns"
    }
}

impl Measurement for CpuTime {
    type Intermediate = u64;
    type Value = u64;
    fn start(&self) -> u64 {
        cpu_ns()
    }
    fn end(&self, start: u64) -> u64 {
        cpu_ns().saturating_sub(start)
    }
    fn add(&self, a: &u64, b: &u64) -> u64 {
        a + b
    }
    fn zero(&self) -> u64 {
        0
    }
    fn to_f64(&self, v: &u64) -> f64 {
        *v as f64
    }
    fn formatter(&self) -> &dyn ValueFormatter {
        &NsFormatter
    }
}

fn poses(model: &RobotModel, count: usize, seed: u64) -> (Vec<Vec<f64>>, Vec<Pose>) {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let qs: Vec<Vec<f64>> = (0..count).map(|_| random_q(model, &mut rng)).collect();
    let ps = qs.iter().map(|q| model.fk(q).unwrap()).collect();
    (qs, ps)
}

fn to_opw(p: &Pose) -> rs_opw_kinematics::pose::Pose {
    use rs_opw_kinematics::glam::{DQuat, DVec3};
    let t = p.translation;
    let q = p.rotation.quaternion();
    rs_opw_kinematics::pose::Pose::from_parts(
        DVec3::new(t.x, t.y, t.z),
        DQuat::from_xyzw(q.i, q.j, q.k, q.w),
    )
}

fn k_chain(name: &str, end_joint: &str) -> k::SerialChain<f64> {
    let path = format!("{}/robots/{name}.urdf", env!("CARGO_MANIFEST_DIR"));
    let chain = k::Chain::<f64>::from_urdf_file(path).expect("k loads the URDF");
    k::SerialChain::from_end(chain.find(end_joint).expect("end joint exists"))
}

fn analytic(c: &mut Criterion<CpuTime>) {
    let model = robot::default_robot();
    let IkSolver::Opw(params) = model.solver.clone() else {
        panic!("the IRB 120 model has OPW parameters");
    };
    let (_, targets) = poses(&model, 1024, 1);
    let opw_targets: Vec<_> = targets.iter().map(to_opw).collect();
    let theirs = rs_opw_kinematics::kinematics_impl::OPWKinematics::new(
        rs_opw_kinematics::parameters::opw_kinematics::Parameters::irb120_3_58(),
    );
    // Same geometry and joint convention: their solutions must reproduce our poses.
    for (pose, target) in targets.iter().zip(&opw_targets).take(64) {
        let sols = theirs.inverse(target);
        assert!(!sols.is_empty());
        for s in sols {
            assert!(
                model.fk(&s).unwrap().distance_m(pose) < 1e-6,
                "comparator uses another convention"
            );
        }
    }
    let mut group = c.benchmark_group("analytic_ik_irb120");
    let mut i = 0;
    group.bench_function("rapidvc_opw_8_branches", |b| {
        b.iter(|| {
            i = (i + 1) % targets.len();
            black_box(params.inverse(black_box(&targets[i])))
        })
    });
    let mut i = 0;
    group.bench_function("rapidvc_all_within_limits", |b| {
        b.iter(|| {
            i = (i + 1) % targets.len();
            let mut n = 0usize;
            let _ = model.for_each_solution(black_box(&targets[i]), |q| n += q.len());
            black_box(n)
        })
    });
    let mut i = 0;
    group.bench_function("rs_opw_kinematics_inverse", |b| {
        b.iter(|| {
            i = (i + 1) % opw_targets.len();
            black_box(theirs.inverse(black_box(&opw_targets[i])))
        })
    });
    group.finish();
}

fn numerical(c: &mut Criterion<CpuTime>) {
    let root = env!("CARGO_MANIFEST_DIR");
    let cases = [
        ("ur5", robot::builtin("ur5").unwrap(), "joint_6-tool0"),
        (
            "irb120",
            robot::load(&format!("{root}/robots/irb120.urdf"), None).unwrap(),
            "joint_6-tool0",
        ),
        ("panda", robot::builtin("panda").unwrap(), "joint_7-flange"),
    ];
    let mut group = c.benchmark_group("numerical_ik");
    group.sample_size(20);
    for (name, model, end_joint) in &cases {
        let (_, targets) = poses(model, 256, 2);
        let seed = model.mid_range();
        let solver = model.numerical;
        let mut i = 0;
        group.bench_function(format!("rapidvc_{name}"), |b| {
            b.iter(|| {
                i = (i + 1) % targets.len();
                black_box(
                    solver
                        .solve(&model.chain, black_box(&targets[i]), &seed)
                        .is_ok(),
                )
            })
        });
        let arm = k_chain(name, end_joint);
        let k_solver = k::JacobianIkSolver::new(1e-6, 1e-6, 0.5, 1000);
        let k_targets: Vec<_> = targets.iter().map(to_k).collect();
        let mut i = 0;
        group.bench_function(format!("k_{name}"), |b| {
            b.iter(|| {
                use k::InverseKinematicsSolver;
                i = (i + 1) % k_targets.len();
                arm.set_joint_positions_clamped(&seed);
                arm.update_transforms();
                black_box(k_solver.solve(&arm, black_box(&k_targets[i])).is_ok())
            })
        });
    }
    group.finish();
}

fn forward(c: &mut Criterion<CpuTime>) {
    let mut group = c.benchmark_group("fk");
    for (name, end_joint) in [("irb120", "joint_6-tool0"), ("panda", "joint_7-flange")] {
        let model = robot::builtin(name).unwrap();
        let (qs, _) = poses(&model, 1024, 3);
        let mut i = 0;
        group.bench_function(format!("rapidvc_{name}_{}_axes", model.dof()), |b| {
            b.iter(|| {
                i = (i + 1) % qs.len();
                black_box(model.chain.fk(black_box(&qs[i])).unwrap())
            })
        });
        let arm = k_chain(name, end_joint);
        let mut i = 0;
        group.bench_function(format!("k_{name}_{}_axes", model.dof()), |b| {
            b.iter(|| {
                i = (i + 1) % qs.len();
                arm.set_joint_positions_clamped(black_box(&qs[i]));
                black_box(arm.end_transform())
            })
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().with_measurement(CpuTime);
    targets = analytic, numerical, forward
}
criterion_main!(benches);
