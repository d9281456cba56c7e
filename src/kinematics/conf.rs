//! ABB configuration data `[cf1, cf4, cf6, cfx]` for 6-axis arms.
//!
//! `cf1`, `cf4`, `cf6` are the quadrants `floor(q / 90°)` of axes 1, 4 and 6; they also say which
//! ±360° copy of an axis is meant. `cfx` (0–7) names the branch: bit 2 = wrist centre behind axis 1,
//! bit 1 = wrist centre behind the lower arm, bit 0 = axis 5 negative.
//!
//! Geometry of the bits for OPW arms (verified against URDF forward kinematics in
//! `tests/kinematics_conf.rs`): with OPW angles `θ2 = q2`, `θ3 = q3 − offset3`, the wrist centre's
//! distance in front of axis 1 is `a1 + c2·sin θ2 + c3·sin(θ2+θ3) + a2·cos(θ2+θ3)`; for the ABB
//! offset −90° this is `a1 + c2·sin q2 + c3·cos(q2+q3) − a2·sin(q2+q3)`. The formula circulated in
//! our notes has `+a2·sin(q2+q3)` there and is therefore only right when `a2 = 0`. "Behind the
//! lower arm" is the elbow branch of the OPW solution, `θ3 + atan2(a2, c3) < 0`; the simpler test
//! `q3 + 90° < 0` agrees with it only when `a2 = 0` (for the IRB 120 the boundary is q3 = −76.9°).

use std::f64::consts::FRAC_PI_2;

use super::opw::{OpwParams, wrap_pi};

/// The quadrant number of an angle: `floor(angle / 90°)`.
#[inline]
pub fn quadrant(angle_rad: f64) -> i32 {
    let v = (angle_rad / FRAC_PI_2).floor();
    // Joint values are bounded far inside i32; the clamp only guards absurd inputs.
    v.clamp(-1e6, 1e6) as i32
}

/// Whether the wrist centre lies behind axis 1 (`cfx` bit 2).
pub fn behind_axis1(p: &OpwParams, q: &[f64; 6]) -> bool {
    let t2 = p.sign_corrections[1] * (q[1] - p.offsets[1]);
    let t3 = p.sign_corrections[2] * (q[2] - p.offsets[2]);
    let forward = p.a1 + p.c2 * t2.sin() + p.c3 * (t2 + t3).sin() + p.a2 * (t2 + t3).cos();
    forward < 0.0
}

/// Whether the wrist centre lies behind the lower arm (`cfx` bit 1).
pub fn behind_lower_arm(p: &OpwParams, q: &[f64; 6]) -> bool {
    let t3 = p.sign_corrections[2] * (q[2] - p.offsets[2]);
    wrap_pi(t3 + p.a2.atan2(p.c3)) < 0.0
}

/// `cfx` of a joint vector.
pub fn cfx(p: &OpwParams, q: &[f64; 6]) -> i32 {
    let wrist = p.sign_corrections[4] * (q[4] - p.offsets[4]) < 0.0;
    (i32::from(behind_axis1(p, q)) << 2)
        | (i32::from(behind_lower_arm(p, q)) << 1)
        | i32::from(wrist)
}

/// `[cf1, cf4, cf6, cfx]` of a joint vector of an OPW arm.
pub fn confdata(p: &OpwParams, q: &[f64; 6]) -> [i32; 4] {
    [quadrant(q[0]), quadrant(q[3]), quadrant(q[5]), cfx(p, q)]
}

/// `[cf1, cf4, cf6, cfx]` for a 6-axis arm without OPW parameters: quadrants, and `cfx` from the
/// signs of axes 3 (bit 1) and 5 (bit 0), the branches of UR-type arms; bit 2 is not defined there.
pub fn confdata_generic(q: &[f64; 6]) -> [i32; 4] {
    let cfx = (i32::from(q[2] < 0.0) << 1) | i32::from(q[4] < 0.0);
    [quadrant(q[0]), quadrant(q[3]), quadrant(q[5]), cfx]
}
