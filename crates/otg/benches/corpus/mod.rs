//! The corpus shared by `benches/otg.rs` and `examples/instr_count.rs`, so that the criterion
//! figures and the instruction counts are taken on the same inputs: random arbitrary (non-zero
//! velocity and acceleration) states with time synchronisation that both libraries accept.

use rsruckig::prelude::{InputParameter, Ruckig, ThrowErrorHandler, Trajectory as RsTrajectory};

use super::common::{Kind, Rng, random_input};
use otg::{DurationDiscretization, Input, Otg, Synchronization, Trajectory};

pub const CORPUS: usize = 200;

/// Random inputs with exactly `dofs` DoFs that both calculators accept.
pub fn corpus<const N: usize>(seed: u64) -> Vec<(Input, InputParameter<N>)> {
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
