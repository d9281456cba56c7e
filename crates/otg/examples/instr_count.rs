//! Runs many calculations of one library on the bench's corpus, for instruction counting:
//! `valgrind --tool=callgrind target/release/examples/instr_count otg|rsruckig DOFS N`.
//! The corpus (random arbitrary states, time synchronisation) is built identically for both
//! libraries; the per-calculation count is (total of the run - total of a run with N = 0) / N.

#[path = "../tests/common/mod.rs"]
mod common;

use std::hint::black_box;

use common::{Kind, Rng, random_input};
use otg::{DurationDiscretization, Input, Otg, Synchronization, Trajectory};
use rsruckig::prelude::{InputParameter, Ruckig, ThrowErrorHandler, Trajectory as RsTrajectory};

const CORPUS: usize = 200;

fn corpus<const N: usize>(seed: u64) -> Vec<(Input, InputParameter<N>)> {
    let mut rng = Rng::new(seed);
    let mut out = Vec::with_capacity(CORPUS);
    let mut rs = Ruckig::<N, ThrowErrorHandler>::new(None, 0.001);
    let mut ours = Otg::new(N, 0.001);
    let mut traj = Trajectory::new();
    let mut rs_traj = RsTrajectory::<N>::new(None);
    while out.len() < CORPUS {
        let mut input = random_input(&mut rng, Kind::Arbitrary);
        if input.dofs() < N {
            continue;
        }
        for v in [
            &mut input.current_position,
            &mut input.current_velocity,
            &mut input.current_acceleration,
            &mut input.target_position,
            &mut input.target_velocity,
            &mut input.target_acceleration,
            &mut input.max_velocity,
            &mut input.max_acceleration,
            &mut input.max_jerk,
        ] {
            v.truncate(N);
        }
        input.min_velocity = None;
        input.min_acceleration = None;
        input.minimum_duration = None;
        input.duration_discretization = DurationDiscretization::Continuous;
        input.synchronization = Synchronization::Time;
        let mut rs_input = InputParameter::<N>::new(None);
        for d in 0..N {
            rs_input.current_position[d] = input.current_position[d];
            rs_input.current_velocity[d] = input.current_velocity[d];
            rs_input.current_acceleration[d] = input.current_acceleration[d];
            rs_input.target_position[d] = input.target_position[d];
            rs_input.target_velocity[d] = input.target_velocity[d];
            rs_input.target_acceleration[d] = input.target_acceleration[d];
            rs_input.max_velocity[d] = input.max_velocity[d];
            rs_input.max_acceleration[d] = input.max_acceleration[d];
            rs_input.max_jerk[d] = input.max_jerk[d];
        }
        if ours.calculate(&input, &mut traj).is_err()
            || rs.calculate(&rs_input, &mut rs_traj).is_err()
        {
            continue;
        }
        out.push((input, rs_input));
    }
    out
}

fn run<const N: usize>(library: &str, n: usize) {
    let cases = corpus::<N>(1000 + N as u64);
    if library == "otg" {
        let mut otg = Otg::new(N, 0.001);
        let mut traj = Trajectory::new();
        for i in 0..n {
            let r = otg.calculate(black_box(&cases[i % CORPUS].0), &mut traj);
            black_box((r.is_ok(), traj.duration()));
        }
    } else {
        let mut rs = Ruckig::<N, ThrowErrorHandler>::new(None, 0.001);
        let mut traj = RsTrajectory::<N>::new(None);
        for i in 0..n {
            let r = rs.calculate(black_box(&cases[i % CORPUS].1), &mut traj);
            black_box((r.is_ok(), traj.get_duration()));
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: instr_count otg|rsruckig DOFS(1|3|6|7) N";
    let (Some(library), Some(dofs), Some(n)) = (args.first(), args.get(1), args.get(2)) else {
        eprintln!("{usage}");
        std::process::exit(2);
    };
    if library != "otg" && library != "rsruckig" {
        eprintln!("{usage}");
        std::process::exit(2);
    }
    let Ok(n) = n.parse::<usize>() else {
        eprintln!("{usage}");
        std::process::exit(2);
    };
    match dofs.as_str() {
        "1" => run::<1>(library, n),
        "3" => run::<3>(library, n),
        "6" => run::<6>(library, n),
        "7" => run::<7>(library, n),
        _ => {
            eprintln!("{usage}");
            std::process::exit(2);
        }
    }
}
