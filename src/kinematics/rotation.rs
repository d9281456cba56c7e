//! Rotations: elementary rotations, ZYX Euler angles, quaternions and slerp.
//!
//! Conventions (shared with RAPID's `OrientZYX` and `EulerZYX`):
//! - Angles are radians. Rotation matrices act on column vectors (`v_parent = R · v_child`).
//! - ZYX Euler angles `[z, y, x]` mean `R = Rz(z) · Ry(y) · Rx(x)`: rotate about the fixed frame's
//!   z axis last, or equivalently about the moving z, then the new y, then the newest x.
//! - Extraction returns `y ∈ [-π/2, π/2]` and `z, x ∈ (-π, π]`. At gimbal lock (`|cos y|` below
//!   [`GIMBAL_EPS`]) only `z - x` (for `y = +π/2`) or `z + x` (for `y = -π/2`) is defined; we then
//!   report `x = 0` and put the whole rotation about the vertical into `z`.
//! - Quaternions are `[q1, q2, q3, q4] = [w, x, y, z]` with `w` the scalar. `q` and `-q` are the same
//!   rotation; [`canonical`] picks the one with `w > 0`, or, when `w = 0`, the one whose first
//!   non-zero vector component is positive. Every quaternion this module returns is canonical.

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

use super::KinematicsError;

/// Below this value of `|cos y|` the ZYX extraction treats the rotation as gimbal-locked.
pub const GIMBAL_EPS: f64 = 1e-12;

/// The rotation by `angle_rad` about the x axis.
pub fn rot_x(angle_rad: f64) -> Matrix3<f64> {
    let (s, c) = angle_rad.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

/// The rotation by `angle_rad` about the y axis.
pub fn rot_y(angle_rad: f64) -> Matrix3<f64> {
    let (s, c) = angle_rad.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// The rotation by `angle_rad` about the z axis.
pub fn rot_z(angle_rad: f64) -> Matrix3<f64> {
    let (s, c) = angle_rad.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// `Rz(z) · Ry(y) · Rx(x)` as a matrix.
pub fn euler_zyx_to_matrix(z_rad: f64, y_rad: f64, x_rad: f64) -> Matrix3<f64> {
    let (sz, cz) = z_rad.sin_cos();
    let (sy, cy) = y_rad.sin_cos();
    let (sx, cx) = x_rad.sin_cos();
    Matrix3::new(
        cz * cy,
        cz * sy * sx - sz * cx,
        cz * sy * cx + sz * sx,
        sz * cy,
        sz * sy * sx + cz * cx,
        sz * sy * cx - cz * sx,
        -sy,
        cy * sx,
        cy * cx,
    )
}

/// The ZYX Euler angles `[z, y, x]` of a rotation matrix (see the module docs for ranges and gimbal lock).
pub fn matrix_to_euler_zyx(r: &Matrix3<f64>) -> [f64; 3] {
    let cy = (r[(0, 0)] * r[(0, 0)] + r[(1, 0)] * r[(1, 0)]).sqrt();
    // The clamp keeps a slightly non-orthogonal matrix from producing |sin y| > 1.
    let sy = (-r[(2, 0)]).clamp(-1.0, 1.0);
    let y = sy.atan2(cy);
    let x = if cy > GIMBAL_EPS {
        r[(2, 1)].atan2(r[(2, 2)])
    } else {
        0.0
    };
    // z from the remaining pure z rotation `R · (Ry(y)·Rx(x))ᵀ`: it absorbs the error of x near
    // gimbal lock, so the three angles always rebuild R to rounding.
    let m = r * (rot_y(y) * rot_x(x)).transpose();
    let z = m[(1, 0)].atan2(m[(0, 0)]);
    [z, y, x]
}

/// The unit quaternion of `Rz(z) · Ry(y) · Rx(x)`, canonical.
pub fn euler_zyx_to_quat(z_rad: f64, y_rad: f64, x_rad: f64) -> UnitQuaternion<f64> {
    let (sz, cz) = (0.5 * z_rad).sin_cos();
    let (sy, cy) = (0.5 * y_rad).sin_cos();
    let (sx, cx) = (0.5 * x_rad).sin_cos();
    let q = Quaternion::new(
        cz * cy * cx + sz * sy * sx,
        cz * cy * sx - sz * sy * cx,
        cz * sy * cx + sz * cy * sx,
        sz * cy * cx - cz * sy * sx,
    );
    canonical(UnitQuaternion::new_normalize(q))
}

/// The ZYX Euler angles `[z, y, x]` of a unit quaternion.
pub fn quat_to_euler_zyx(q: &UnitQuaternion<f64>) -> [f64; 3] {
    matrix_to_euler_zyx(q.to_rotation_matrix().matrix())
}

/// The canonical unit quaternion of a rotation matrix (the matrix is re-orthogonalised first).
pub fn matrix_to_quat(r: &Matrix3<f64>) -> UnitQuaternion<f64> {
    // Shepperd's method picks the largest diagonal term and is accurate for every rotation.
    let t = r.trace();
    let (w, x, y, z);
    if t > r[(0, 0)] && t > r[(1, 1)] && t > r[(2, 2)] {
        let s = 2.0 * (1.0 + t).sqrt();
        w = 0.25 * s;
        x = (r[(2, 1)] - r[(1, 2)]) / s;
        y = (r[(0, 2)] - r[(2, 0)]) / s;
        z = (r[(1, 0)] - r[(0, 1)]) / s;
    } else if r[(0, 0)] > r[(1, 1)] && r[(0, 0)] > r[(2, 2)] {
        let s = 2.0 * (1.0 + r[(0, 0)] - r[(1, 1)] - r[(2, 2)]).sqrt();
        w = (r[(2, 1)] - r[(1, 2)]) / s;
        x = 0.25 * s;
        y = (r[(0, 1)] + r[(1, 0)]) / s;
        z = (r[(0, 2)] + r[(2, 0)]) / s;
    } else if r[(1, 1)] > r[(2, 2)] {
        let s = 2.0 * (1.0 + r[(1, 1)] - r[(0, 0)] - r[(2, 2)]).sqrt();
        w = (r[(0, 2)] - r[(2, 0)]) / s;
        x = (r[(0, 1)] + r[(1, 0)]) / s;
        y = 0.25 * s;
        z = (r[(1, 2)] + r[(2, 1)]) / s;
    } else {
        let s = 2.0 * (1.0 + r[(2, 2)] - r[(0, 0)] - r[(1, 1)]).sqrt();
        w = (r[(1, 0)] - r[(0, 1)]) / s;
        x = (r[(0, 2)] + r[(2, 0)]) / s;
        y = (r[(1, 2)] + r[(2, 1)]) / s;
        z = 0.25 * s;
    }
    canonical(UnitQuaternion::new_normalize(Quaternion::new(w, x, y, z)))
}

/// The rotation matrix of a unit quaternion.
pub fn quat_to_matrix(q: &UnitQuaternion<f64>) -> Matrix3<f64> {
    *q.to_rotation_matrix().matrix()
}

/// The representative of `±q` described in the module docs (`w > 0`, ties broken by x, y, z).
pub fn canonical(q: UnitQuaternion<f64>) -> UnitQuaternion<f64> {
    let c = q.quaternion().coords; // Stored as [x, y, z, w].
    let key = [c[3], c[0], c[1], c[2]];
    let flip = key.iter().find(|v| **v != 0.0).is_some_and(|v| *v < 0.0);
    if flip {
        UnitQuaternion::new_unchecked(-q.into_inner())
    } else {
        q
    }
}

/// A unit quaternion from `[q1, q2, q3, q4]` (scalar first), normalised and canonical.
///
/// Fails for non-finite components or a length below 1e-9.
pub fn quat_from_wxyz(q: [f64; 4]) -> Result<UnitQuaternion<f64>, KinematicsError> {
    if q.iter().any(|v| !v.is_finite()) {
        return Err(KinematicsError::NonFinite { what: "quaternion" });
    }
    let quat = Quaternion::new(q[0], q[1], q[2], q[3]);
    if quat.norm() < 1e-9 {
        return Err(KinematicsError::ZeroQuaternion { q });
    }
    Ok(canonical(UnitQuaternion::new_normalize(quat)))
}

/// `[q1, q2, q3, q4]` (scalar first) of a unit quaternion, canonical.
pub fn quat_to_wxyz(q: &UnitQuaternion<f64>) -> [f64; 4] {
    let c = canonical(*q).into_inner().coords;
    [c[3], c[0], c[1], c[2]]
}

/// Spherical linear interpolation along the shorter arc: `t = 0` gives `a`, `t = 1` gives `b` (as a rotation).
///
/// `t` outside `[0, 1]` extrapolates along the same great circle. The result is canonical.
pub fn slerp_shortest(
    a: &UnitQuaternion<f64>,
    b: &UnitQuaternion<f64>,
    t: f64,
) -> UnitQuaternion<f64> {
    let qa = a.into_inner();
    let mut qb = b.into_inner();
    let mut dot = qa.coords.dot(&qb.coords);
    if dot < 0.0 {
        qb = -qb;
        dot = -dot;
    }
    let dot = dot.min(1.0);
    let theta = dot.acos();
    let q = if theta < 1e-9 {
        // Nearly identical rotations: linear interpolation is exact to rounding here.
        qa * (1.0 - t) + qb * t
    } else {
        let s = theta.sin();
        qa * (((1.0 - t) * theta).sin() / s) + qb * ((t * theta).sin() / s)
    };
    canonical(UnitQuaternion::new_normalize(q))
}

/// The angle in `[0, π]` of the rotation that takes `a` to `b`.
pub fn angle_between(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>) -> f64 {
    // atan2 of the relative rotation stays accurate for tiny angles, where acos of a dot product does not.
    let d = (a.inverse() * b).into_inner();
    2.0 * d.imag().norm().atan2(d.w.abs())
}

/// The rotation vector (axis times angle, angle in `[0, π]`) of `R`: the logarithm map.
pub fn rotation_vector(r: &Matrix3<f64>) -> Vector3<f64> {
    // Going through the quaternion keeps small angles accurate; acos of the trace loses half the digits.
    quat_rotation_vector(&matrix_to_quat(r))
}

/// The rotation vector (axis times angle, angle in `[0, π]`) of a unit quaternion.
pub fn quat_rotation_vector(q: &UnitQuaternion<f64>) -> Vector3<f64> {
    let c = q.quaternion().coords; // [x, y, z, w]
    let (v, w) = if c[3] < 0.0 {
        (-c.xyz(), -c[3])
    } else {
        (c.xyz(), c[3])
    };
    let s = v.norm();
    if s < 1e-300 {
        return Vector3::zeros();
    }
    v * (2.0 * s.atan2(w) / s)
}

/// The rotation by `|v|` about the axis `v` (exponential map).
pub fn from_rotation_vector(v: &Vector3<f64>) -> UnitQuaternion<f64> {
    canonical(UnitQuaternion::from_scaled_axis(*v))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn elementary_rotations_match_euler_product() {
        let (z, y, x) = (0.3, -0.7, 1.9);
        let product = rot_z(z) * rot_y(y) * rot_x(x);
        assert!((product - euler_zyx_to_matrix(z, y, x)).norm() < 1e-15);
        let q = euler_zyx_to_quat(z, y, x);
        assert!((quat_to_matrix(&q) - product).norm() < 1e-15);
    }

    #[test]
    fn gimbal_lock_keeps_the_rotation() {
        for y in [FRAC_PI_2, -FRAC_PI_2] {
            let r = euler_zyx_to_matrix(0.4, y, -0.25);
            let [z2, y2, x2] = matrix_to_euler_zyx(&r);
            assert_eq!(x2, 0.0);
            assert!((y2 - y).abs() < 1e-12);
            assert!((euler_zyx_to_matrix(z2, y2, x2) - r).norm() < 1e-12);
        }
    }

    #[test]
    fn canonical_sign() {
        let q = UnitQuaternion::new_unchecked(Quaternion::new(0.0, -1.0, 0.0, 0.0));
        assert_eq!(quat_to_wxyz(&q), [0.0, 1.0, 0.0, 0.0]);
        let q = quat_from_wxyz([-0.5, 0.5, -0.5, 0.5]).unwrap();
        assert_eq!(quat_to_wxyz(&q), [0.5, -0.5, 0.5, -0.5]);
        assert!(matches!(
            quat_from_wxyz([0.0; 4]),
            Err(KinematicsError::ZeroQuaternion { .. })
        ));
    }

    #[test]
    fn slerp_takes_the_short_way() {
        let a = euler_zyx_to_quat(0.0, 0.0, 0.0);
        let b = UnitQuaternion::new_unchecked(-euler_zyx_to_quat(0.2, 0.0, 0.0).into_inner());
        let mid = slerp_shortest(&a, &b, 0.5);
        assert!((quat_to_euler_zyx(&mid)[0] - 0.1).abs() < 1e-12);
    }
}
