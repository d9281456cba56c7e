//! Rigid poses: a translation in metres and a unit quaternion.

use std::ops::Mul;

use nalgebra::{Isometry3, Matrix3, Matrix4, Point3, Translation3, UnitQuaternion, Vector3};

use super::KinematicsError;
use super::rotation::{canonical, matrix_to_quat, quat_from_wxyz, quat_to_wxyz};

/// A rigid transform `child → parent`: `p_parent = rotation · p_child + translation`.
///
/// `a * b` (or [`Pose::compose`]) is "`b` expressed in `a`", as RAPID's `PoseMult(a, b)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Translation in metres.
    pub translation: Vector3<f64>,
    /// Orientation; kept canonical by the constructors of this module.
    pub rotation: UnitQuaternion<f64>,
}

impl Default for Pose {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Pose {
    /// The identity pose.
    pub const IDENTITY: Pose = Pose {
        translation: Vector3::new(0.0, 0.0, 0.0),
        rotation: UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(1.0, 0.0, 0.0, 0.0)),
    };

    /// A pose from a translation in metres and a rotation.
    pub fn new(translation_m: Vector3<f64>, rotation: UnitQuaternion<f64>) -> Self {
        Pose {
            translation: translation_m,
            rotation: canonical(rotation),
        }
    }

    /// A pure translation in metres.
    pub fn from_translation(translation_m: Vector3<f64>) -> Self {
        Pose {
            translation: translation_m,
            rotation: UnitQuaternion::identity(),
        }
    }

    /// A pure rotation.
    pub fn from_rotation(rotation: UnitQuaternion<f64>) -> Self {
        Self::new(Vector3::zeros(), rotation)
    }

    /// A pose from a rotation matrix and a translation in metres.
    pub fn from_matrix_parts(rotation: &Matrix3<f64>, translation_m: Vector3<f64>) -> Self {
        Pose {
            translation: translation_m,
            rotation: matrix_to_quat(rotation),
        }
    }

    /// A pose from the controller's units: position in mm and `[q1, q2, q3, q4]` (normalised here).
    pub fn from_mm_wxyz(position_mm: [f64; 3], q: [f64; 4]) -> Result<Self, KinematicsError> {
        if position_mm.iter().any(|v| !v.is_finite()) {
            return Err(KinematicsError::NonFinite { what: "position" });
        }
        Ok(Pose {
            translation: Vector3::from(position_mm) * 1e-3,
            rotation: quat_from_wxyz(q)?,
        })
    }

    /// The position in mm.
    pub fn position_mm(&self) -> [f64; 3] {
        let t = self.translation * 1e3;
        [t.x, t.y, t.z]
    }

    /// The canonical quaternion `[q1, q2, q3, q4]` (scalar first).
    pub fn quat_wxyz(&self) -> [f64; 4] {
        quat_to_wxyz(&self.rotation)
    }

    /// `self · other`.
    pub fn compose(&self, other: &Pose) -> Pose {
        Pose {
            translation: self.translation + self.rotation * other.translation,
            rotation: canonical(self.rotation * other.rotation),
        }
    }

    /// The inverse transform (`parent → child`).
    pub fn inverse(&self) -> Pose {
        let r_inv = self.rotation.inverse();
        Pose {
            translation: -(r_inv * self.translation),
            rotation: canonical(r_inv),
        }
    }

    /// `self⁻¹ · other`: `other` expressed in this frame.
    pub fn inverse_compose(&self, other: &Pose) -> Pose {
        let r_inv = self.rotation.inverse();
        Pose {
            translation: r_inv * (other.translation - self.translation),
            rotation: canonical(r_inv * other.rotation),
        }
    }

    /// Maps a point (metres) from the child frame to the parent frame (RAPID's `PoseVect`).
    pub fn transform_point(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.rotation * p + self.translation
    }

    /// Rotates a free vector from the child frame to the parent frame.
    pub fn transform_vector(&self, v: &Vector3<f64>) -> Vector3<f64> {
        self.rotation * v
    }

    /// The rotation matrix.
    pub fn rotation_matrix(&self) -> Matrix3<f64> {
        *self.rotation.to_rotation_matrix().matrix()
    }

    /// The 4×4 homogeneous matrix.
    pub fn to_homogeneous(&self) -> Matrix4<f64> {
        self.to_isometry().to_homogeneous()
    }

    /// The same transform as an nalgebra isometry.
    pub fn to_isometry(&self) -> Isometry3<f64> {
        Isometry3::from_parts(Translation3::from(self.translation), self.rotation)
    }

    /// A pose from an nalgebra isometry.
    pub fn from_isometry(iso: &Isometry3<f64>) -> Self {
        Self::new(iso.translation.vector, iso.rotation)
    }

    /// Distance between the origins in metres.
    pub fn distance_m(&self, other: &Pose) -> f64 {
        (self.translation - other.translation).norm()
    }

    /// Angle in radians of the rotation between the two orientations.
    pub fn angle_to_rad(&self, other: &Pose) -> f64 {
        super::rotation::angle_between(&self.rotation, &other.rotation)
    }

    /// Maps a point given as an nalgebra point.
    pub fn transform_point3(&self, p: &Point3<f64>) -> Point3<f64> {
        Point3::from(self.transform_point(&p.coords))
    }
}

impl Mul for Pose {
    type Output = Pose;
    fn mul(self, rhs: Pose) -> Pose {
        self.compose(&rhs)
    }
}

impl Mul for &Pose {
    type Output = Pose;
    fn mul(self, rhs: &Pose) -> Pose {
        self.compose(rhs)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::rotation::euler_zyx_to_quat;

    #[test]
    fn compose_and_inverse() {
        let a = Pose::new(
            Vector3::new(0.1, -0.2, 0.3),
            euler_zyx_to_quat(0.5, 0.2, -1.0),
        );
        let b = Pose::new(
            Vector3::new(-0.4, 0.0, 0.7),
            euler_zyx_to_quat(-2.0, 0.9, 0.3),
        );
        let ab = a * b;
        let p = Vector3::new(0.3, 0.2, 0.1);
        let direct = a.transform_point(&b.transform_point(&p));
        assert!((ab.transform_point(&p) - direct).norm() < 1e-15);
        let id = ab.inverse() * ab;
        assert!(id.translation.norm() < 1e-15);
        assert!(id.angle_to_rad(&Pose::IDENTITY) < 1e-7);
        let rel = a.inverse_compose(&ab);
        assert!(rel.distance_m(&b) < 1e-15 && rel.angle_to_rad(&b) < 1e-7);
    }

    #[test]
    fn controller_units() {
        let p = Pose::from_mm_wxyz([374.0, 0.0, 630.0], [2.0, 0.0, 2.0, 0.0]).unwrap();
        assert!((p.translation - Vector3::new(0.374, 0.0, 0.63)).norm() < 1e-15);
        let q = p.quat_wxyz();
        assert!((q[0] - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-15);
        assert!(Pose::from_mm_wxyz([f64::NAN, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0]).is_err());
    }
}
