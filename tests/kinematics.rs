//! Forward kinematics checks: golden poses, DH and OPW models against the URDF models, Jacobians.

use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;
use rapidvc::kinematics::dh::{DhConvention, DhRow, chain_from_dh};
use rapidvc::kinematics::rotation::rot_z;
use rapidvc::kinematics::{Chain, JointSpec, Pose};
use rapidvc::robot::{self, IkSolver, RobotModel};

/// Deterministic random joint vectors within a model's limits.
fn samples(model: &RobotModel, count: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    (0..count)
        .map(|_| {
            model
                .axes
                .iter()
                .map(|a| rng.random_range(a.min.max(-7.0)..=a.max.min(7.0)))
                .collect()
        })
        .collect()
}

/// One DH table row in the units of the data sheet: mm and degrees.
fn row(a_mm: f64, d_mm: f64, alpha_deg: f64, offset_deg: f64) -> DhRow {
    DhRow {
        a_m: a_mm * 1e-3,
        d_m: d_mm * 1e-3,
        alpha_rad: alpha_deg.to_radians(),
        offset: offset_deg.to_radians(),
        joint: JointSpec::revolute("j", -10.0, 10.0, 1.0),
    }
}

/// Checks that `other` gives the same flange pose as the URDF model (1e-9 m, 1e-9 rad) on random joints.
fn check_same_fk(model: &RobotModel, other: &Chain, what: &str) {
    for q in samples(model, 500, 7) {
        let a = model.fk(&q).unwrap();
        let b = other.fk(&q).unwrap();
        assert!(
            a.distance_m(&b) < 1e-9,
            "{what} {}: position differs by {} m at {q:?}",
            model.name,
            a.distance_m(&b)
        );
        assert!(
            a.angle_to_rad(&b) < 1e-9,
            "{what} {}: orientation differs by {} rad at {q:?}",
            model.name,
            a.angle_to_rad(&b)
        );
    }
}

#[test]
// The golden orientation is the published six-digit robtarget, not an approximation of 1/√2 we chose.
#[allow(clippy::approx_constant)]
fn irb120_home_is_the_published_robtarget() {
    let model = robot::default_robot();
    let pose = model.fk(&[0.0; 6]).unwrap();
    let p = pose.position_mm();
    for (got, want) in p.iter().zip([374.0, 0.0, 630.0]) {
        assert!((got - want).abs() < 1e-9, "position {p:?}");
    }
    let q = pose.quat_wxyz();
    for (got, want) in q.iter().zip([0.707107, 0.0, 0.707107, 0.0]) {
        assert!((got - want).abs() < 1e-6, "orientation {q:?}");
    }
}

#[test]
fn classic_dh_tables_match_the_urdf_models() {
    // The DH frame 6 differs from tool0 by a half turn about the flange axis.
    let tip = Pose::from_matrix_parts(&rot_z(std::f64::consts::PI), nalgebra::Vector3::zeros());
    let irb120 = [
        row(0.0, 290.0, -90.0, 0.0),
        row(270.0, 0.0, 0.0, -90.0),
        row(70.0, 0.0, -90.0, 0.0),
        row(0.0, 302.0, 90.0, 0.0),
        row(0.0, 0.0, -90.0, 0.0),
        row(0.0, 72.0, 0.0, 0.0),
    ];
    let irb140 = [
        row(70.0, 352.0, -90.0, 0.0),
        row(360.0, 0.0, 0.0, -90.0),
        row(0.0, 0.0, -90.0, 0.0),
        row(0.0, 380.0, 90.0, 0.0),
        row(0.0, 0.0, -90.0, 0.0),
        row(0.0, 65.0, 0.0, 0.0),
    ];
    for (name, rows) in [("irb120", &irb120), ("irb140", &irb140)] {
        let chain = chain_from_dh(DhConvention::Classic, rows, &tip).unwrap();
        check_same_fk(&robot::builtin(name).unwrap(), &chain, "classic DH");
    }
    let ur5 = [
        row(0.0, 89.159, 90.0, 0.0),
        row(-425.0, 0.0, 0.0, 0.0),
        row(-392.25, 0.0, 0.0, 0.0),
        row(0.0, 109.15, 90.0, 0.0),
        row(0.0, 94.65, -90.0, 0.0),
        row(0.0, 82.3, 0.0, 0.0),
    ];
    let chain = chain_from_dh(DhConvention::Classic, &ur5, &Pose::IDENTITY).unwrap();
    check_same_fk(&robot::builtin("ur5").unwrap(), &chain, "classic DH");
}

#[test]
fn modified_dh_table_matches_the_panda_urdf() {
    let panda = [
        row(0.0, 333.0, 0.0, 0.0),
        row(0.0, 0.0, -90.0, 0.0),
        row(0.0, 316.0, 90.0, 0.0),
        row(82.5, 0.0, 90.0, 0.0),
        row(-82.5, 384.0, -90.0, 0.0),
        row(0.0, 0.0, 90.0, 0.0),
        row(88.0, 0.0, 90.0, 0.0),
    ];
    let flange = Pose::from_translation(nalgebra::Vector3::new(0.0, 0.0, 0.107));
    let chain = chain_from_dh(DhConvention::Modified, &panda, &flange).unwrap();
    check_same_fk(&robot::builtin("panda").unwrap(), &chain, "modified DH");
}

#[test]
fn opw_parameters_match_the_urdf_models() {
    for name in ["irb120", "irb140", "irb2400"] {
        let model = robot::builtin(name).unwrap();
        let IkSolver::Opw(p) = &model.solver else {
            panic!("{name} has no OPW parameters");
        };
        let specs: [JointSpec; 6] = std::array::from_fn(|i| model.chain.joints()[i].clone());
        check_same_fk(&model, &p.chain(&specs).unwrap(), "OPW");
    }
}

#[test]
fn jacobian_matches_finite_differences() {
    for name in robot::builtin_names() {
        let model = robot::builtin(name).unwrap();
        for q in samples(&model, 20, 3) {
            let j = model.jacobian(&q).unwrap();
            let base = model.fk(&q).unwrap();
            for k in 0..q.len() {
                let h = 1e-7;
                let mut qh = q.clone();
                qh[k] += h;
                let moved = model.fk(&qh).unwrap();
                let v = (moved.translation - base.translation) / h;
                let w = rapidvc::kinematics::rotation::rotation_vector(
                    &(moved.rotation_matrix() * base.rotation_matrix().transpose()),
                ) / h;
                for r in 0..3 {
                    assert!((j[(r, k)] - v[r]).abs() < 1e-5, "{name} J[{r},{k}]");
                    assert!(
                        (j[(r + 3, k)] - w[r]).abs() < 1e-5,
                        "{name} J[{},{k}] {} vs {} {w:?} {q:?}",
                        r + 3,
                        j[(r + 3, k)],
                        w[r]
                    );
                }
            }
        }
    }
}

#[test]
fn singularities_are_detected() {
    let model = robot::default_robot();
    // Axis 5 at zero aligns axes 4 and 6.
    let report = model.singularity(&[0.3, 0.2, 0.1, 0.5, 0.0, 0.2]).unwrap();
    assert!(report.singular && report.kinds.unwrap().wrist, "{report:?}");
    assert!(report.sigma_min < 1e-9);
    let report = model.singularity(&[0.3, 0.2, 0.1, 0.5, 0.7, 0.2]).unwrap();
    assert!(!report.singular, "{report:?}");
    // Wrist centre on axis 1: q2 = 0 and the upper arm pointing straight up needs q3 = -90° + atan(70/302).
    let q3 = -std::f64::consts::FRAC_PI_2 + (0.07f64).atan2(0.302);
    let report = model.singularity(&[0.0, 0.0, q3, 0.0, 0.5, 0.0]).unwrap();
    assert!(report.kinds.unwrap().shoulder, "{report:?}");
    assert!(
        rapidvc::kinematics::singularity::manipulability(
            &model.jacobian(&[0.3, 0.2, 0.1, 0.5, 0.0, 0.2]).unwrap()
        ) < 1e-9
    );
}

#[test]
fn bad_joint_input_is_an_error_not_a_panic() {
    let model = robot::default_robot();
    assert!(model.fk(&[0.0; 5]).is_err());
    assert!(model.fk(&[0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0]).is_err());
    assert!(model.jacobian(&[0.0; 7]).is_err());
    assert!(model.singularity(&[]).is_err());
}
