//! Runs many calculations of one library on the bench's corpus, for instruction counting:
//! `valgrind --tool=callgrind target/release/examples/instr_count otg|rsruckig DOFS N`.
//! The corpus (random arbitrary states, time synchronisation) is built identically for both
//! libraries; the per-calculation count is (total of the run - total of a run with N = 0) / N.

#[path = "../tests/common/mod.rs"]
mod common;
#[path = "../benches/corpus/mod.rs"]
mod corpus;

use std::hint::black_box;

use corpus::{CORPUS, corpus};
use otg::{Otg, Trajectory};
use rsruckig::prelude::{Ruckig, ThrowErrorHandler, Trajectory as RsTrajectory};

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
