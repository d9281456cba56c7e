//! Durations agree with the original ruckig library on every generated reference case.
//!
//! The cases are made by `tools/gen_reference.py` with the PyPI package `ruckig`.

// Negated comparisons such as `!(x <= tol)` are deliberate: they also catch NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use otg::{ControlInterface, DurationDiscretization, Input, Otg, Synchronization, Trajectory};
use serde::Deserialize;

#[derive(Debug, Deserialize)]
struct Case {
    category: String,
    synchronization: String,
    #[serde(default)]
    control_interface: Option<String>,
    current_position: Vec<f64>,
    current_velocity: Vec<f64>,
    current_acceleration: Vec<f64>,
    target_position: Vec<f64>,
    target_velocity: Vec<f64>,
    target_acceleration: Vec<f64>,
    max_velocity: Vec<f64>,
    max_acceleration: Vec<f64>,
    max_jerk: Vec<Option<f64>>,
    min_velocity: Option<Vec<f64>>,
    min_acceleration: Option<Vec<f64>>,
    minimum_duration: Option<f64>,
    delta_time: Option<f64>,
    duration: f64,
    independent_min_durations: Vec<f64>,
}

fn input_of(c: &Case) -> Input {
    let mut input = Input::new(c.max_velocity.len());
    input.current_position.clone_from(&c.current_position);
    input.current_velocity.clone_from(&c.current_velocity);
    input
        .current_acceleration
        .clone_from(&c.current_acceleration);
    input.target_position.clone_from(&c.target_position);
    input.target_velocity.clone_from(&c.target_velocity);
    input.target_acceleration.clone_from(&c.target_acceleration);
    input.max_velocity.clone_from(&c.max_velocity);
    input.max_acceleration.clone_from(&c.max_acceleration);
    input.max_jerk = c
        .max_jerk
        .iter()
        .map(|j| j.unwrap_or(f64::INFINITY))
        .collect();
    input.min_velocity.clone_from(&c.min_velocity);
    input.min_acceleration.clone_from(&c.min_acceleration);
    input.synchronization = match c.synchronization.as_str() {
        "time" => Synchronization::Time,
        "phase" => Synchronization::Phase,
        "none" => Synchronization::None,
        "time_if_necessary" => Synchronization::TimeIfNecessary,
        other => panic!("unknown synchronization {other}"),
    };
    input.minimum_duration = c.minimum_duration;
    if c.delta_time.is_some() {
        input.duration_discretization = DurationDiscretization::Discrete;
    }
    if c.control_interface.as_deref() == Some("velocity") {
        input.control_interface = ControlInterface::Velocity;
    }
    input
}

fn rel_err(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1.0)
}

/// Compares one case; returns a description of the disagreement, if any.
fn check(c: &Case) -> Option<String> {
    let input = input_of(c);
    let mut otg = Otg::new(input.dofs(), c.delta_time.unwrap_or(0.001));
    let mut traj = Trajectory::new();
    if let Err(e) = otg.calculate(&input, &mut traj) {
        return Some(format!("error: {e}"));
    }
    for (dof, (ours, theirs)) in traj
        .independent_min_durations()
        .iter()
        .zip(&c.independent_min_durations)
        .enumerate()
    {
        if !(rel_err(*ours, *theirs) <= 1e-8) {
            return Some(format!(
                "min duration of DoF {dof}: ours {ours}, ruckig {theirs}"
            ));
        }
    }
    if !(rel_err(traj.duration(), c.duration) <= 1e-8) {
        return Some(format!(
            "duration: ours {}, ruckig {}",
            traj.duration(),
            c.duration
        ));
    }
    None
}

#[test]
fn durations_match_ruckig() {
    let text = include_str!("data/ruckig_reference.jsonl");
    let mut total = 0;
    let mut failures = Vec::new();
    for (line_no, line) in text.lines().enumerate() {
        let case: Case =
            serde_json::from_str(line).unwrap_or_else(|e| panic!("line {}: {e}", line_no + 1));
        total += 1;
        if let Some(why) = check(&case) {
            failures.push(format!(
                "line {} ({}, {}, {} DoF): {why}",
                line_no + 1,
                case.category,
                case.synchronization,
                case.max_velocity.len()
            ));
        }
    }
    for f in failures
        .iter()
        .take(if std::env::var_os("OTG_ALL").is_some() {
            usize::MAX
        } else {
            40
        })
    {
        eprintln!("{f}");
    }
    assert!(total > 5000, "only {total} reference cases");
    assert!(
        failures.is_empty(),
        "{} of {total} reference cases disagree",
        failures.len()
    );
}
