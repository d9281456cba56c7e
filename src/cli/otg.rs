//! `rapidvc otg`: one JSON problem per stdin line, one JSON result per stdout line.
//!
//! Input fields follow `otg::Input` (`current_*`, `target_*`, `max_*`, optional `min_velocity`,
//! `min_acceleration`, `synchronization`, `control_interface`, `minimum_duration`); missing state
//! fields default to zero, a `null` jerk limit means acceleration-limited profiles. Unknown fields are
//! an error. Output per line: `{"duration":s,"independent_min_durations":[...]}` or `{"error":"..."}`.

use std::io::{BufRead, Write};
use std::process::ExitCode;

use serde::Deserialize;

#[derive(Debug, clap::Args)]
pub struct OtgArgs {}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Problem {
    current_position: Option<Vec<f64>>,
    current_velocity: Option<Vec<f64>>,
    current_acceleration: Option<Vec<f64>>,
    target_position: Option<Vec<f64>>,
    target_velocity: Option<Vec<f64>>,
    target_acceleration: Option<Vec<f64>>,
    max_velocity: Vec<f64>,
    max_acceleration: Vec<f64>,
    max_jerk: Vec<Option<f64>>,
    min_velocity: Option<Vec<f64>>,
    min_acceleration: Option<Vec<f64>>,
    #[serde(default)]
    synchronization: otg::Synchronization,
    #[serde(default)]
    control_interface: otg::ControlInterface,
    minimum_duration: Option<f64>,
}

impl Problem {
    fn into_input(self) -> otg::Input {
        let dofs = self.max_velocity.len();
        let or_zero = |v: Option<Vec<f64>>| v.unwrap_or_else(|| vec![0.0; dofs]);
        let mut input = otg::Input::new(dofs);
        input.current_position = or_zero(self.current_position);
        input.current_velocity = or_zero(self.current_velocity);
        input.current_acceleration = or_zero(self.current_acceleration);
        input.target_position = or_zero(self.target_position);
        input.target_velocity = or_zero(self.target_velocity);
        input.target_acceleration = or_zero(self.target_acceleration);
        input.max_velocity = self.max_velocity;
        input.max_acceleration = self.max_acceleration;
        input.max_jerk = self
            .max_jerk
            .into_iter()
            .map(|j| j.unwrap_or(f64::INFINITY))
            .collect();
        input.min_velocity = self.min_velocity;
        input.min_acceleration = self.min_acceleration;
        input.synchronization = self.synchronization;
        input.control_interface = self.control_interface;
        input.minimum_duration = self.minimum_duration;
        input
    }
}

/// Solves one JSON line; the result is the JSON line to print.
pub fn solve_line(line: &str) -> serde_json::Value {
    let problem: Problem = match serde_json::from_str(line) {
        Ok(p) => p,
        Err(e) => return serde_json::json!({ "error": format!("invalid problem: {e}") }),
    };
    let input = problem.into_input();
    let mut calculator = otg::Otg::new(input.dofs(), 0.0);
    let mut trajectory = otg::Trajectory::new();
    match calculator.calculate(&input, &mut trajectory) {
        Ok(()) => serde_json::json!({
            "duration": trajectory.duration(),
            "independent_min_durations": trajectory.independent_min_durations(),
        }),
        Err(e) => serde_json::json!({ "error": e.to_string() }),
    }
}

pub fn run(_args: OtgArgs) -> ExitCode {
    let stdin = std::io::stdin();
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    for line in stdin.lock().lines() {
        let line = match line {
            Ok(l) => l,
            Err(e) => {
                eprintln!("error: reading stdin: {e}");
                return ExitCode::from(super::EXIT_USAGE);
            }
        };
        if line.trim().is_empty() {
            continue;
        }
        let result = solve_line(&line);
        if writeln!(out, "{result}").is_err() {
            // A closed stdout (e.g. `| head`) ends the run quietly.
            return ExitCode::SUCCESS;
        }
    }
    ExitCode::SUCCESS
}
