//! Denavit–Hartenberg parameters, classic and modified (Craig), turned into a [`Chain`].
//!
//! Classic (standard) DH: `T_i = Rz(θ_i) · Tz(d_i) · Tx(a_i) · Rx(α_i)`.
//! Modified DH: `T_i = Rx(α_{i-1}) · Tx(a_{i-1}) · Rz(θ_i) · Tz(d_i)`, where row `i` holds
//! `a_{i-1}, α_{i-1}` together with `d_i, θ_i`. For a revolute joint `θ_i = q_i + offset_i`; for a
//! prismatic one `d_i = q_i + offset_i + d` with `θ_i = 0`.

use nalgebra::Vector3;

use super::chain::{Chain, ChainBuilder, JointKind, JointSpec};
use super::rotation::rot_x;
use super::{KinematicsError, Pose};

/// One DH row; lengths in metres, angles in radians.
#[derive(Debug, Clone, PartialEq)]
pub struct DhRow {
    /// Link length `a`.
    pub a_m: f64,
    /// Link offset `d` (the fixed part for prismatic joints).
    pub d_m: f64,
    /// Link twist `α`.
    pub alpha_rad: f64,
    /// Joint value offset (`θ` offset for revolute joints, `d` offset for prismatic ones).
    pub offset: f64,
    /// The joint's kind and limits.
    pub joint: JointSpec,
}

/// Which DH convention a table uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DhConvention {
    /// Standard DH (Denavit–Hartenberg 1955, as in most textbooks).
    Classic,
    /// Modified DH (Craig).
    Modified,
}

fn tz(d: f64) -> Pose {
    Pose::from_translation(Vector3::new(0.0, 0.0, d))
}

fn tx_rx(a: f64, alpha: f64) -> Pose {
    Pose::from_matrix_parts(&rot_x(alpha), Vector3::new(a, 0.0, 0.0))
}

/// Builds the chain of a DH table; `tip` is a fixed transform after the last row (e.g. a flange offset).
pub fn chain_from_dh(
    convention: DhConvention,
    rows: &[DhRow],
    tip: &Pose,
) -> Result<Chain, KinematicsError> {
    let mut b = ChainBuilder::new("base");
    for row in rows {
        let kind = row.joint.kind;
        match convention {
            DhConvention::Classic => {
                // Rz(θ)·Tz(d) commute, so the motion comes first and Tz(d)·Tx(a)·Rx(α) follows as a fixed part.
                let fixed_d = if kind == JointKind::Prismatic {
                    0.0
                } else {
                    row.d_m
                };
                let (origin, offset) = match kind {
                    JointKind::Revolute => (Pose::IDENTITY, row.offset),
                    JointKind::Prismatic => (Pose::IDENTITY, row.offset + row.d_m),
                };
                b = b.joint(&origin, Vector3::z(), row.joint.clone(), offset)?;
                b = b.fixed(&tz(fixed_d)).fixed(&tx_rx(row.a_m, row.alpha_rad));
            }
            DhConvention::Modified => {
                let origin = tx_rx(row.a_m, row.alpha_rad);
                let offset = match kind {
                    JointKind::Revolute => row.offset,
                    JointKind::Prismatic => row.offset + row.d_m,
                };
                b = b.joint(&origin, Vector3::z(), row.joint.clone(), offset)?;
                if kind == JointKind::Revolute {
                    b = b.fixed(&tz(row.d_m));
                }
            }
        }
    }
    Ok(b.build(tip, "tip"))
}
