//! Robot models: every built-in model loads, paths load, and bad URDFs and sidecars give errors naming the element.

use rapidvc::kinematics::JointKind;
use rapidvc::robot::{self, IkSolver, RobotModel};

const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures");

/// Loads `tests/fixtures/<file>` and returns the error message a user would see.
fn check_error(file: &str, tip: Option<&str>) -> String {
    match robot::load(&format!("{FIXTURES}/{file}"), tip) {
        Ok(m) => panic!("{file} loaded as `{}`, expected an error", m.name),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_urdfs_name_the_element() {
    let cases = [
        ("urdf/missing_link.urdf", None),
        ("urdf/cycle.urdf", None),
        ("urdf/unknown_joint_type.urdf", None),
        ("urdf/floating_joint.urdf", None),
        ("urdf/multiple_roots.urdf", None),
        ("urdf/two_parents.urdf", None),
        ("urdf/duplicate_link.urdf", None),
        ("urdf/missing_limit.urdf", None),
        ("urdf/zero_axis.urdf", None),
        ("urdf/xacro.urdf", None),
        ("urdf/not_xml.urdf", None),
        ("urdf/mimic_gripper.urdf", Some("no_such_link")),
        ("robots/wrong_axis_count.toml", None),
        ("robots/home_outside_limits.toml", None),
    ];
    let rendered: Vec<String> = cases
        .iter()
        .map(|(file, tip)| {
            let message = check_error(file, *tip);
            // Paths differ between machines; the snapshot keeps the part after the fixture directory.
            format!("{file}: {}", message.replace(FIXTURES, "<fixtures>"))
        })
        .collect();
    insta::assert_snapshot!(rendered.join("\n"));
}

#[test]
fn every_builtin_model_loads_with_consistent_limits() {
    for name in robot::builtin_names() {
        let model = robot::builtin(name).unwrap();
        assert_eq!(model.axes.len(), model.dof(), "{name}");
        assert_eq!(model.home.len(), model.dof(), "{name}");
        model.chain.check_limits(&model.home).unwrap();
        for (i, a) in model.axes.iter().enumerate() {
            assert!(
                a.min < a.max && a.velocity > 0.0 && a.acceleration > 0.0 && a.jerk > 0.0,
                "{name} axis {i}: {a:?}"
            );
        }
        assert!(model.max_tcp_speed_m_s > 0.0);
    }
    let expected: [(&str, usize, &str); 6] = [
        ("irb120", 6, "opw"),
        ("irb140", 6, "opw"),
        ("irb2400", 6, "opw"),
        ("irb910sc", 4, "scara"),
        ("ur5", 6, "numerical"),
        ("panda", 7, "numerical"),
    ];
    for (name, dof, solver) in expected {
        let model = robot::builtin(name).unwrap();
        assert_eq!(model.dof(), dof, "{name}");
        let kind = match model.solver {
            IkSolver::Opw(_) => "opw",
            IkSolver::Scara(_) => "scara",
            IkSolver::Numerical => "numerical",
        };
        assert_eq!(kind, solver, "{name}");
    }
}

#[test]
fn irb120_limits_are_the_published_ones() {
    let model = robot::default_robot();
    let deg = |a: f64| a.to_degrees();
    let ranges: Vec<(f64, f64)> = model
        .axes
        .iter()
        .map(|a| (deg(a.min).round(), deg(a.max).round()))
        .collect();
    assert_eq!(
        ranges,
        [
            (-165.0, 165.0),
            (-110.0, 110.0),
            (-110.0, 70.0),
            (-160.0, 160.0),
            (-120.0, 120.0),
            (-400.0, 400.0)
        ]
    );
    let speeds: Vec<f64> = model.axes.iter().map(|a| deg(a.velocity).round()).collect();
    assert_eq!(speeds, [250.0, 250.0, 250.0, 320.0, 320.0, 420.0]);
    assert!((model.max_tcp_speed_m_s - 6.2).abs() < 1e-12);
}

#[test]
fn models_load_by_sidecar_and_urdf_path() {
    let root = env!("CARGO_MANIFEST_DIR");
    let by_name = robot::load("IRB120", None).unwrap();
    let by_sidecar = robot::load(&format!("{root}/robots/irb120.toml"), None).unwrap();
    let by_urdf = robot::load(&format!("{root}/robots/irb120.urdf"), None).unwrap();
    let q = [0.1, -0.2, 0.3, -0.4, 0.5, -0.6];
    let a = by_name.fk(&q).unwrap();
    for other in [&by_sidecar, &by_urdf] {
        assert!(other.fk(&q).unwrap().distance_m(&a) < 1e-15);
    }
    assert!(matches!(by_sidecar.solver, IkSolver::Opw(_)));
    // A bare URDF has no sidecar, so it gets the numerical solver.
    assert!(matches!(by_urdf.solver, IkSolver::Numerical));
    // A different tip link shortens the chain.
    let wrist = robot::load("irb120", Some("link_4")).unwrap();
    assert_eq!(wrist.dof(), 4);
    assert!(robot::load("irb120", Some("nowhere")).is_err());
    assert!(robot::load("/no/such/file.urdf", None).is_err());
}

#[test]
fn mimic_continuous_prismatic_and_fixed_joints() {
    let model: RobotModel =
        robot::load(&format!("{FIXTURES}/urdf/mimic_gripper.urdf"), None).unwrap();
    assert_eq!(model.dof(), 2, "the mimic joint is not an input");
    assert_eq!(model.chain.joints()[0].name, "shoulder");
    assert!(model.chain.joints()[0].continuous);
    assert_eq!(model.chain.joints()[1].kind, JointKind::Prismatic);
    let (q1, slide) = (0.8f64, 0.04);
    let q2 = 0.5 * q1 + 0.1;
    let reach = 0.2 + slide + 0.05;
    let x = 0.3 * q1.cos() + reach * (q1 + q2).cos();
    let y = 0.3 * q1.sin() + reach * (q1 + q2).sin();
    let pose = model.fk(&[q1, slide]).unwrap();
    assert!((pose.translation - nalgebra::Vector3::new(x, y, 0.1)).norm() < 1e-12);
    let yaw = rapidvc::kinematics::rotation::quat_to_euler_zyx(&pose.rotation)[0];
    assert!((yaw - (q1 + q2 + std::f64::consts::FRAC_PI_2)).abs() < 1e-12);
    // The Jacobian column of the shoulder includes the mimic joint's motion.
    let j = model.jacobian(&[q1, slide]).unwrap();
    assert!((j[(5, 0)] - 1.5).abs() < 1e-12);
}
