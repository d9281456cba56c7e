//! Calculation time against `rsruckig` on identical random inputs with 1, 3, 6 and 7 DoFs.
//!
//! Both calculators see the same corpus of arbitrary (non-zero velocity and acceleration) start
//! and target states with time synchronisation; each iteration calculates one input of the corpus.
//! `cargo bench -p otg --bench otg -- --warm-up-time 1 --measurement-time 3`

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use rsruckig::prelude::{Ruckig, ThrowErrorHandler, Trajectory as RsTrajectory};

#[path = "../tests/common/mod.rs"]
mod common;
mod corpus;

use corpus::corpus;
use otg::{Otg, Trajectory};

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
