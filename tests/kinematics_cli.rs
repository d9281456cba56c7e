//! `rapidvc fk` and `rapidvc ik` as users call them: JSON shapes and exit codes.

use std::process::Command;

/// Runs the binary; returns exit code, stdout and stderr.
fn check(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_rapidvc"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn json(text: &str) -> serde_json::Value {
    serde_json::from_str(text).unwrap_or_else(|e| panic!("not JSON ({e}): {text}"))
}

#[test]
// The expected output is the printed nine-digit value, which clippy mistakes for a rounded 1/√2.
#[allow(clippy::approx_constant)]
fn fk_json_irb120_home() {
    let (code, out, _) = check(&[
        "fk",
        "--robot",
        "irb120",
        "--joints",
        "0,0,0,0,0,0",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0);
    let v = json(&out);
    assert_eq!(v["position_mm"], serde_json::json!([374.0, 0.0, 630.0]));
    assert_eq!(
        v["quaternion"],
        serde_json::json!([0.707106781, 0.0, 0.707106781, 0.0])
    );
    assert_eq!(v["conf"], serde_json::json!([0, 0, 0, 0]));
    // Axis 5 at zero aligns axes 4 and 6: the home position is a wrist singularity.
    assert_eq!(v["singular"], serde_json::json!(true));
}

#[test]
fn fk_radians_and_tip_and_no_conf_for_7_axes() {
    let (code, out, _) = check(&[
        "fk",
        "--joints",
        "0,0,0,0,1.5707963267948966,0",
        "--rad",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0);
    let v = json(&out);
    assert_eq!(v["position_mm"], serde_json::json!([302.0, 0.0, 558.0]));
    let (code, out, _) = check(&[
        "fk", "--joints", "0,0,0,0", "--tip", "link_4", "--format", "json",
    ]);
    assert_eq!(code, 0, "{out}");
    assert_eq!(
        json(&out)["position_mm"],
        serde_json::json!([0.0, 0.0, 630.0])
    );
    let (code, out, _) = check(&[
        "fk",
        "--robot",
        "panda",
        "--joints",
        "0,-45,0,-135,0,90,45",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0);
    assert!(json(&out).get("conf").is_none());
}

#[test]
fn ik_json_round_trip_with_conf_and_all() {
    let (code, out, _) = check(&["fk", "--joints", "10,20,-30,40,50,60", "--format", "json"]);
    assert_eq!(code, 0);
    let v = json(&out);
    let p: Vec<String> = v["position_mm"]
        .as_array()
        .unwrap()
        .iter()
        .chain(v["quaternion"].as_array().unwrap())
        .map(|x| x.to_string())
        .collect();
    let pose = p.join(",");
    let conf: Vec<String> = v["conf"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.to_string())
        .collect();
    let (code, out, err) = check(&[
        "ik",
        "--pose",
        &pose,
        "--conf",
        &conf.join(","),
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let sol = json(&out);
    let joints: Vec<f64> = sol["solutions"][0]["joints_deg"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    for (got, want) in joints.iter().zip([10.0, 20.0, -30.0, 40.0, 50.0, 60.0]) {
        assert!((got - want).abs() < 1e-4, "{joints:?}");
    }
    assert_eq!(sol["solutions"][0]["conf"], v["conf"]);
    let (code, out, _) = check(&["ik", "--pose", &pose, "--all", "--format", "json"]);
    assert_eq!(code, 0);
    assert!(json(&out)["solutions"].as_array().unwrap().len() > 1);
}

#[test]
fn exit_codes() {
    // Unreachable: exit 1 with a message.
    let (code, _, err) = check(&["ik", "--pose", "3000,0,0,1,0,0,0"]);
    assert_eq!(code, 1);
    assert!(err.contains("out of reach"), "{err}");
    // Usage errors: exit 2.
    for args in [
        &["fk", "--joints", "0,0,0"][..],
        &["fk", "--robot", "no_such_robot", "--joints", "0"],
        &["ik", "--pose", "1,2,3"],
        &["ik", "--pose", "300,0,500,0,0,0,0"],
        &["ik", "--pose", "300,0,500,1,0,0,0", "--conf", "0,0"],
        &["ik", "--pose", "300,0,500,1,0,0,0", "--seed", "0,0"],
        &[
            "fk",
            "--robot",
            concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/tests/fixtures/urdf/cycle.urdf"
            ),
            "--joints",
            "0",
        ],
    ] {
        let (code, _, err) = check(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.starts_with("error: "), "{args:?}: {err}");
    }
}
