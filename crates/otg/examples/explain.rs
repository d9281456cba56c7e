//! Prints the solution of one JSON problem per stdin line (reference-file format), DoF by DoF:
//! `cargo run -p otg --example explain < case.json`.

use std::io::BufRead;

use otg::{ControlInterface, Input, Otg, Synchronization, Trajectory};

fn vec_of(v: &serde_json::Value, key: &str, dofs: usize, default: f64) -> Vec<f64> {
    match v.get(key).and_then(|x| x.as_array()) {
        Some(a) => a
            .iter()
            .map(|x| x.as_f64().unwrap_or(f64::INFINITY))
            .collect(),
        None => vec![default; dofs],
    }
}

fn main() {
    for line in std::io::stdin().lock().lines() {
        let Ok(line) = line else { break };
        let Ok(v) = serde_json::from_str::<serde_json::Value>(&line) else {
            eprintln!("not JSON: {line}");
            continue;
        };
        let dofs = v["max_velocity"].as_array().map_or(0, Vec::len);
        let mut input = Input::new(dofs);
        input.current_position = vec_of(&v, "current_position", dofs, 0.0);
        input.current_velocity = vec_of(&v, "current_velocity", dofs, 0.0);
        input.current_acceleration = vec_of(&v, "current_acceleration", dofs, 0.0);
        input.target_position = vec_of(&v, "target_position", dofs, 0.0);
        input.target_velocity = vec_of(&v, "target_velocity", dofs, 0.0);
        input.target_acceleration = vec_of(&v, "target_acceleration", dofs, 0.0);
        input.max_velocity = vec_of(&v, "max_velocity", dofs, 0.0);
        input.max_acceleration = vec_of(&v, "max_acceleration", dofs, 0.0);
        input.max_jerk = vec_of(&v, "max_jerk", dofs, 0.0);
        if v.get("min_velocity").is_some() {
            input.min_velocity = Some(vec_of(&v, "min_velocity", dofs, 0.0));
            input.min_acceleration = Some(vec_of(&v, "min_acceleration", dofs, 0.0));
        }
        input.synchronization = match v["synchronization"].as_str() {
            Some("phase") => Synchronization::Phase,
            Some("none") => Synchronization::None,
            Some("time_if_necessary") => Synchronization::TimeIfNecessary,
            _ => Synchronization::Time,
        };
        input.minimum_duration = v
            .get("minimum_duration")
            .and_then(serde_json::Value::as_f64);
        if v["control_interface"].as_str() == Some("velocity") {
            input.control_interface = ControlInterface::Velocity;
        }
        println!("input: {input:?}");
        println!(
            "reference: duration {:?}, min {:?}",
            v.get("duration"),
            v.get("independent_min_durations")
        );
        let mut otg = Otg::new(dofs, 0.001);
        let mut traj = Trajectory::new();
        match otg.calculate(&input, &mut traj) {
            Ok(()) => {
                println!(
                    "duration {}, min {:?}",
                    traj.duration(),
                    traj.independent_min_durations()
                );
                for (i, p) in traj.profiles().iter().enumerate() {
                    println!(
                        "dof {i}: brake {:?} {:?} t {:?} j {:?} end {:?}",
                        p.brake_phase_durations(),
                        p.shape(),
                        p.phase_durations(),
                        p.phase_jerks(),
                        p.final_sample()
                    );
                }
            }
            Err(e) => println!("error: {e}"),
        }
    }
}
