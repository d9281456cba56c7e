//! The calculated multi-DoF trajectory.

use crate::profile::{PositionExtrema, Profile, Sample};

/// A trajectory: one [`Profile`] per DoF, all starting at time zero.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Trajectory {
    pub(crate) profiles: Vec<Profile>,
    pub(crate) duration: f64,
    pub(crate) independent_min_durations: Vec<f64>,
}

impl Trajectory {
    /// An empty trajectory; [`crate::Otg::calculate`] fills it and reuses its buffers.
    pub fn new() -> Trajectory {
        Trajectory::default()
    }

    /// Duration in seconds: when the last DoF reaches its target.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// Number of DoFs.
    pub fn dofs(&self) -> usize {
        self.profiles.len()
    }

    /// Each DoF's own time-optimal duration, ignoring synchronisation.
    pub fn independent_min_durations(&self) -> &[f64] {
        &self.independent_min_durations
    }

    /// The per-DoF profiles.
    pub fn profiles(&self) -> &[Profile] {
        &self.profiles
    }

    /// Writes the state of every DoF at time `t_s` into `out` (one entry per DoF, no allocation).
    /// Entries beyond the number of DoFs are left untouched.
    pub fn at_time_into(&self, t_s: f64, out: &mut [Sample]) {
        for (pr, o) in self.profiles.iter().zip(out.iter_mut()) {
            *o = pr.at_time(t_s);
        }
    }

    /// The state of every DoF at time `t_s`.
    pub fn at_time(&self, t_s: f64) -> Vec<Sample> {
        self.profiles.iter().map(|p| p.at_time(t_s)).collect()
    }

    /// Position extrema of every DoF over the whole trajectory.
    pub fn position_extrema(&self) -> Vec<PositionExtrema> {
        self.profiles
            .iter()
            .map(Profile::position_extrema)
            .collect()
    }
}
