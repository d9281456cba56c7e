//! Manipulability and singularity detection.

use nalgebra::{Matrix6xX, Vector3};

use super::opw::{OpwParams, wrap_pi};

/// Default threshold on the smallest singular value of the Jacobian (units of m/rad and 1).
pub const SIGMA_MIN_THRESHOLD: f64 = 1e-3;

/// Yoshikawa's manipulability `sqrt(det(J·Jᵀ))` (0 at a singularity; for fewer than six joints
/// `sqrt(det(Jᵀ·J))`).
pub fn manipulability(j: &Matrix6xX<f64>) -> f64 {
    let det = if j.ncols() >= 6 {
        (j * j.transpose()).determinant()
    } else {
        (j.transpose() * j).determinant()
    };
    det.max(0.0).sqrt()
}

/// The singular values of the Jacobian, largest first.
pub fn singular_values(j: &Matrix6xX<f64>) -> Vec<f64> {
    let mut s: Vec<f64> = j
        .clone()
        .svd(false, false)
        .singular_values
        .iter()
        .copied()
        .collect();
    s.sort_by(|a, b| b.total_cmp(a));
    s
}

/// The smallest singular value over the task directions the chain can span (min(6, dof) of them).
pub fn sigma_min(j: &Matrix6xX<f64>) -> f64 {
    let s = singular_values(j);
    s.get(s.len().min(6).saturating_sub(1))
        .copied()
        .unwrap_or(0.0)
}

/// Which classic singularities of a 6R spherical-wrist arm are near.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SingularityKind {
    /// Axes 4 and 6 aligned (axis 5 near 0°).
    pub wrist: bool,
    /// Wrist centre on axis 1.
    pub shoulder: bool,
    /// Arm stretched or folded (wrist centre on the line through axes 2 and 3).
    pub elbow: bool,
}

impl SingularityKind {
    /// Whether any of the three is set.
    pub fn any(&self) -> bool {
        self.wrist || self.shoulder || self.elbow
    }
}

/// The classic singularities of an OPW arm at `q`, with an angle tolerance (rad) and a distance tolerance (m).
pub fn opw_singularities(
    p: &OpwParams,
    q: &[f64; 6],
    angle_tol_rad: f64,
    distance_tol_m: f64,
) -> SingularityKind {
    let theta: [f64; 6] = std::array::from_fn(|i| p.sign_corrections[i] * (q[i] - p.offsets[i]));
    let wrist = theta[4].sin().abs() < angle_tol_rad;
    // Wrist centre distance from axis 1 in the arm plane, plus the lateral offset b.
    let t23 = theta[1] + theta[2];
    let forward = p.a1 + p.c2 * theta[1].sin() + p.c3 * t23.sin() + p.a2 * t23.cos();
    let shoulder = Vector3::new(forward, p.b, 0.0).norm() < distance_tol_m;
    let e = wrap_pi(theta[2] + p.a2.atan2(p.c3));
    let elbow = e.sin().abs() < angle_tol_rad;
    SingularityKind {
        wrist,
        shoulder,
        elbow,
    }
}
