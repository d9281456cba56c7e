//! Calculation time against `rsruckig` on identical random inputs with 1, 3, 6 and 7 DoFs.
//!
//! Both calculators see the same corpus of arbitrary (non-zero velocity and acceleration) start
//! and target states with time synchronisation; each iteration calculates one input of the corpus.
//! `cargo bench -p otg --bench otg -- --warm-up-time 1 --measurement-time 3`

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use rsruckig::prelude::{InputParameter, Ruckig, ThrowErrorHandler, Trajectory as RsTrajectory};

#[path = "../tests/common/mod.rs"]
mod common;

use common::{Kind, Rng, random_input};
use otg::{DurationDiscretization, Input, Otg, Synchronization, Trajectory};

const CORPUS: usize = 200;

/// Random inputs with exactly `dofs` DoFs that both calculators accept.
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

fn bench_dofs<const N: usize>(c: &mut Criterion) {
    let cases = corpus::<N>(1000 + N as u64);
    let mut group = c.benchmark_group(format!("calculate_{N}dof"));
    {
        let mut otg = Otg::new(N, 0.001);
        let mut traj = Trajectory::new();
        let mut i = 0;
        group.bench_function("otg", |b| {
            b.iter(|| {
                let input = &cases[i % cases.len()].0;
                i += 1;
                let r = otg.calculate(black_box(input), &mut traj);
                black_box(r.is_ok());
                black_box(traj.duration())
            })
        });
    }
    {
        let mut rs = Ruckig::<N, ThrowErrorHandler>::new(None, 0.001);
        let mut traj = RsTrajectory::<N>::new(None);
        let mut i = 0;
        group.bench_function("rsruckig", |b| {
            b.iter(|| {
                let input = &cases[i % cases.len()].1;
                i += 1;
                let r = rs.calculate(black_box(input), &mut traj);
                black_box(r.is_ok());
                black_box(traj.get_duration())
            })
        });
    }
    group.finish();
}

fn benches(c: &mut Criterion) {
    bench_dofs::<1>(c);
    bench_dofs::<3>(c);
    bench_dofs::<6>(c);
    bench_dofs::<7>(c);
}

criterion_group!(otg_vs_rsruckig, benches);
criterion_main!(otg_vs_rsruckig);
