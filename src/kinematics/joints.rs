//! A fixed-capacity joint vector, so IK results need no heap allocation.

use std::ops::{Deref, DerefMut};

use super::chain::{JointKind, JointSpec, MAX_DOF};

/// Up to [`MAX_DOF`] joint values (radians or metres); dereferences to a slice.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointVector {
    values: [f64; MAX_DOF],
    len: usize,
}

impl JointVector {
    /// Copies `values`; `None` when there are more than [`MAX_DOF`].
    pub fn from_slice(values: &[f64]) -> Option<Self> {
        if values.len() > MAX_DOF {
            return None;
        }
        let mut v = [0.0; MAX_DOF];
        v[..values.len()].copy_from_slice(values);
        Some(JointVector {
            values: v,
            len: values.len(),
        })
    }

    /// `len` zeros (`len` is capped at [`MAX_DOF`]).
    pub fn zeros(len: usize) -> Self {
        JointVector {
            values: [0.0; MAX_DOF],
            len: len.min(MAX_DOF),
        }
    }

    /// The values as a `Vec`.
    pub fn to_vec(&self) -> Vec<f64> {
        self.values[..self.len].to_vec()
    }
}

impl Deref for JointVector {
    type Target = [f64];
    fn deref(&self) -> &[f64] {
        &self.values[..self.len]
    }
}

impl DerefMut for JointVector {
    fn deref_mut(&mut self) -> &mut [f64] {
        &mut self.values[..self.len]
    }
}

/// Squared joint-space distance, the measure of "nearest to the seed".
pub fn distance_sq(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}

/// Calls `f` with every copy of `q` shifted by multiples of 2π on revolute joints that stays within the limits.
///
/// Returns the first limit violation `(joint, value)` when no copy fits.
pub fn for_each_within_limits(
    q: &[f64],
    joints: &[JointSpec],
    mut f: impl FnMut(&[f64]),
) -> Result<(), (usize, f64)> {
    const TAU: f64 = std::f64::consts::TAU;
    let n = q.len().min(joints.len()).min(MAX_DOF);
    let mut options = [[0.0f64; 4]; MAX_DOF];
    let mut counts = [0usize; MAX_DOF];
    for i in 0..n {
        let spec = &joints[i];
        if spec.kind == JointKind::Prismatic || spec.continuous {
            // Continuous joints keep the solver's value; any copy is equally valid.
            if spec.within_limits(q[i]) {
                options[i][0] = q[i];
                counts[i] = 1;
            }
        } else {
            for k in -2..=2 {
                let v = q[i] + TAU * f64::from(k);
                if spec.within_limits(v) && counts[i] < 4 {
                    options[i][counts[i]] = v.clamp(spec.min, spec.max);
                    counts[i] += 1;
                }
            }
        }
        if counts[i] == 0 {
            return Err((i, q[i]));
        }
    }
    let mut index = [0usize; MAX_DOF];
    let mut current = [0.0; MAX_DOF];
    loop {
        for i in 0..n {
            current[i] = options[i][index[i]];
        }
        f(&current[..n]);
        // Odometer step over the per-joint options.
        let mut i = 0;
        loop {
            if i == n {
                return Ok(());
            }
            index[i] += 1;
            if index[i] < counts[i] {
                break;
            }
            index[i] = 0;
            i += 1;
        }
    }
}
