//! Runs the randomised property checks on many cases:
//! `cargo run --release -p otg --example random_check -- 1000000 [seed]`.
//! The cases are spread evenly over the problem kinds; failures are printed with their input.

#[path = "../tests/common/mod.rs"]
mod common;

use common::{KINDS, Rng, check, random_input};
use otg::{Otg, Trajectory};

fn main() {
    let mut args = std::env::args().skip(1);
    let cases: usize = match args.next().map(|a| a.parse()) {
        None => 100_000,
        Some(Ok(n)) => n,
        Some(Err(e)) => {
            eprintln!("error: the case count must be a whole number: {e}");
            std::process::exit(2);
        }
    };
    let seed: u64 = match args.next().map(|a| a.parse()) {
        None => 42,
        Some(Ok(n)) => n,
        Some(Err(e)) => {
            eprintln!("error: the seed must be a whole number: {e}");
            std::process::exit(2);
        }
    };
    let mut rng = Rng::new(seed);
    let mut traj = Trajectory::new();
    let mut failed = [0usize; KINDS.len()];
    let mut run = [0usize; KINDS.len()];
    for case in 0..cases {
        let k = case % KINDS.len();
        let kind = KINDS[k];
        let input = random_input(&mut rng, kind);
        let mut otg = Otg::new(input.dofs(), 0.001);
        run[k] += 1;
        if let Err(why) = check(&input, kind, &mut otg, &mut traj) {
            failed[k] += 1;
            if failed[k] <= 3 {
                println!("{kind:?} case {case}: {why}\n  {input:?}");
            }
        }
    }
    let total_failed: usize = failed.iter().sum();
    for (k, kind) in KINDS.iter().enumerate() {
        println!("{kind:?}: {} cases, {} failed", run[k], failed[k]);
    }
    println!("total: {cases} cases, {total_failed} failed");
    if total_failed > 0 {
        std::process::exit(1);
    }
}
