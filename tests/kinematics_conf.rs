//! ABB configuration data: the cfx bits checked against the geometry of the URDF forward kinematics.
//!
//! Findings (documented in `src/kinematics/conf.rs`): "wrist centre behind axis 1" computed from the
//! FK agrees with `a1 + c2·sin q2 + c3·cos(q2+q3) − a2·sin(q2+q3) < 0`; the circulated formula with
//! `+a2·sin(q2+q3)` disagrees whenever a2 ≠ 0 near the boundary; and `q3 + 90° < 0` does not separate
//! the two elbow branches of arms with a2 ≠ 0, while the OPW branch test does.

use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;
use rapidvc::kinematics::conf::{behind_axis1, behind_lower_arm, confdata, quadrant};
use rapidvc::kinematics::opw::OpwParams;
use rapidvc::robot::{self, IkSolver, RobotModel};

fn opw(model: &RobotModel) -> OpwParams {
    match &model.solver {
        IkSolver::Opw(p) => *p,
        _ => panic!("{} has no OPW parameters", model.name),
    }
}

fn random_q(model: &RobotModel, rng: &mut Pcg64Mcg) -> [f64; 6] {
    std::array::from_fn(|i| rng.random_range(model.axes[i].min..=model.axes[i].max))
}

/// The wrist centre's signed distance in front of axis 1, from the URDF forward kinematics.
fn forward_distance_from_fk(model: &RobotModel, p: &OpwParams, q: &[f64; 6]) -> f64 {
    let flange = model.fk(q).unwrap();
    let wc = p.wrist_centre(&flange);
    wc.x * q[0].cos() + wc.y * q[0].sin()
}

#[test]
fn behind_axis1_agrees_with_forward_kinematics() {
    for name in ["irb120", "irb140", "irb2400"] {
        let model = robot::builtin(name).unwrap();
        let p = opw(&model);
        let mut rng = Pcg64Mcg::seed_from_u64(11);
        let mut circulated_formula_wrong = 0;
        for _ in 0..20_000 {
            let q = random_q(&model, &mut rng);
            let d = forward_distance_from_fk(&model, &p, &q);
            if d.abs() < 1e-9 {
                continue;
            }
            assert_eq!(behind_axis1(&p, &q), d < 0.0, "{name} at {q:?}");
            let (j2, j3) = (q[1], q[2]);
            let circulated =
                -p.c2 * j2.sin() - p.c3 * (j2 + j3).cos() - p.a2 * (j2 + j3).sin() - p.a1 > 0.0;
            if circulated != (d < 0.0) {
                circulated_formula_wrong += 1;
            }
        }
        if p.a2 == 0.0 {
            assert_eq!(circulated_formula_wrong, 0, "{name}");
        } else {
            assert!(
                circulated_formula_wrong > 0,
                "{name}: expected the +a2 formula to fail somewhere"
            );
        }
    }
}

#[test]
fn elbow_bit_separates_the_two_elbow_branches() {
    let model = robot::default_robot();
    let p = opw(&model);
    let mut rng = Pcg64Mcg::seed_from_u64(5);
    let mut simple_rule_ambiguous = 0;
    for _ in 0..5_000 {
        let q = random_q(&model, &mut rng);
        let sol = p.inverse(&model.fk(&q).unwrap());
        // Branches 0 and 2 share shoulder and wrist flip and differ only in the elbow.
        if !(sol.valid[0] && sol.valid[2]) {
            continue;
        }
        assert_ne!(
            behind_lower_arm(&p, &sol.q[0]),
            behind_lower_arm(&p, &sol.q[2])
        );
        let simple = |q: &[f64; 6]| q[2] + std::f64::consts::FRAC_PI_2 < 0.0;
        if simple(&sol.q[0]) == simple(&sol.q[2]) {
            simple_rule_ambiguous += 1;
        }
    }
    assert!(
        simple_rule_ambiguous > 0,
        "q3 + 90° < 0 was expected to be ambiguous for the IRB 120"
    );
}

#[test]
fn quadrants_and_known_configurations() {
    assert_eq!(quadrant(0.0), 0);
    assert_eq!(quadrant(89.9f64.to_radians()), 0);
    assert_eq!(quadrant(90f64.to_radians()), 1);
    assert_eq!(quadrant(-0.1f64.to_radians()), -1);
    assert_eq!(quadrant(-180f64.to_radians()), -2);
    assert_eq!(quadrant(400f64.to_radians()), 4);
    let model = robot::default_robot();
    let p = opw(&model);
    let d = f64::to_radians;
    assert_eq!(confdata(&p, &[0.0; 6]), [0, 0, 0, 0]);
    assert_eq!(
        confdata(&p, &[d(100.0), 0.0, 0.0, d(-100.0), d(-30.0), d(200.0)]),
        [1, -2, 2, 1]
    );
    // Leaning far back with the arm folded puts the wrist centre behind axis 1.
    assert_eq!(
        confdata(&p, &[0.0, d(-100.0), d(30.0), 0.0, d(30.0), 0.0])[3] & 4,
        4
    );
}

#[test]
fn configuration_recovery_on_random_poses() {
    // The full 100,000-pose run is `cargo run --release --example ik_stats`; this is the quick version.
    for name in ["irb120", "irb140", "irb2400"] {
        let model = robot::builtin(name).unwrap();
        let p = opw(&model);
        let mut rng = Pcg64Mcg::seed_from_u64(99);
        for _ in 0..2_000 {
            let q = random_q(&model, &mut rng);
            let conf = confdata(&p, &q);
            let req = rapidvc::robot::IkRequest {
                conf: Some(conf),
                seed: None,
            };
            let got = model.ik(&model.fk(&q).unwrap(), &req).unwrap();
            let err = got
                .iter()
                .zip(&q)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(
                err < 1e-6,
                "{name}: conf {conf:?} gave {:?} for {q:?}",
                got.to_vec()
            );
        }
    }
}
