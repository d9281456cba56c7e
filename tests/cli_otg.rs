//! `rapidvc otg` end to end: JSON lines in, JSON lines out.

use std::io::Write;
use std::process::{Command, Stdio};

fn run(stdin: &str) -> Vec<serde_json::Value> {
    let mut child = Command::new(env!("CARGO_BIN_EXE_rapidvc"))
        .arg("otg")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("rapidvc runs");
    child
        .stdin
        .take()
        .expect("stdin")
        .write_all(stdin.as_bytes())
        .expect("write stdin");
    let out = child.wait_with_output().expect("rapidvc finishes");
    assert!(out.status.success(), "exit status {:?}", out.status);
    String::from_utf8(out.stdout)
        .expect("utf-8")
        .lines()
        .map(|l| serde_json::from_str(l).expect("every output line is JSON"))
        .collect()
}

#[test]
fn answers_each_line_with_duration_or_error() {
    let input = concat!(
        r#"{"current_position":[0,0],"target_position":[1,-0.5],"max_velocity":[1,1],"max_acceleration":[2,2],"max_jerk":[10,10],"synchronization":"time"}"#,
        "\n",
        r#"{"target_position":[1],"max_velocity":[1],"max_acceleration":[2],"max_jerk":[null],"synchronization":"none"}"#,
        "\n",
        r#"{"target_position":[1],"max_velocity":[-1],"max_acceleration":[2],"max_jerk":[10]}"#,
        "\n",
        "not json\n",
        r#"{"target_position":[1],"max_velocity":[1],"max_acceleration":[2],"max_jerk":[10],"colour":"red"}"#,
        "\n",
    );
    let out = run(input);
    assert_eq!(out.len(), 5);
    // Values cross-checked with the ruckig Python package: 1.7 s, the second DoF alone 1.2198 s.
    let d = out[0]["duration"].as_f64().expect("duration");
    assert!((d - 1.7).abs() < 1e-9, "duration {d}");
    let mins = out[0]["independent_min_durations"]
        .as_array()
        .expect("mins");
    assert!((mins[1].as_f64().expect("number") - 1.219803902718557).abs() < 1e-9);
    // Trapezoid: accelerate 0.5 s, cruise 0.5 s, decelerate 0.5 s.
    let d = out[1]["duration"].as_f64().expect("duration");
    assert!((d - 1.5).abs() < 1e-12, "duration {d}");
    assert!(
        out[2]["error"]
            .as_str()
            .expect("error")
            .contains("max_velocity")
    );
    assert!(
        out[3]["error"]
            .as_str()
            .expect("error")
            .contains("invalid problem")
    );
    assert!(out[4]["error"].as_str().expect("error").contains("colour"));
}
