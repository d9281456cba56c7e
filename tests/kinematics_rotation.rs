//! Round trips between rotation matrices, ZYX Euler angles and quaternions, including near gimbal lock.

use proptest::prelude::*;
use rapidvc::kinematics::rotation::*;
use std::f64::consts::{FRAC_PI_2, PI};

/// Checks that two unit quaternions are the same rotation and that `b` is canonical.
fn check_same_rotation(
    a: &nalgebra::UnitQuaternion<f64>,
    b: &nalgebra::UnitQuaternion<f64>,
    tol: f64,
) {
    assert!(
        angle_between(a, b) < tol,
        "rotations differ by {} rad",
        angle_between(a, b)
    );
    let w = quat_to_wxyz(b);
    assert!(
        w[0] > 0.0 || (w[0] == 0.0 && w[1..].iter().find(|v| **v != 0.0).is_some_and(|v| *v > 0.0)),
        "not canonical: {w:?}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn euler_quaternion_matrix_round_trip(z in -PI..PI, y in -FRAC_PI_2..FRAC_PI_2, x in -PI..PI) {
        let q = euler_zyx_to_quat(z, y, x);
        let m = euler_zyx_to_matrix(z, y, x);
        check_same_rotation(&q, &matrix_to_quat(&m), 1e-14);
        let [z2, y2, x2] = quat_to_euler_zyx(&q);
        check_same_rotation(&q, &euler_zyx_to_quat(z2, y2, x2), 1e-12);
        // Away from gimbal lock the angles themselves come back.
        if y.abs() < FRAC_PI_2 - 1e-3 {
            prop_assert!((z2 - z).abs() < 1e-9 && (y2 - y).abs() < 1e-9 && (x2 - x).abs() < 1e-9, "{:?} vs {:?}", [z2, y2, x2], [z, y, x]);
        }
        let back = quat_from_wxyz(quat_to_wxyz(&q)).unwrap();
        check_same_rotation(&q, &back, 1e-15);
    }

    #[test]
    fn near_gimbal_lock_keeps_the_rotation(z in -PI..PI, x in -PI..PI, sign in prop::bool::ANY, tiny_exp in -16.0f64..-2.0) {
        let y = if sign { FRAC_PI_2 } else { -FRAC_PI_2 } - 10f64.powf(tiny_exp) * if sign { 1.0 } else { -1.0 };
        let m = euler_zyx_to_matrix(z, y, x);
        let [z2, y2, x2] = matrix_to_euler_zyx(&m);
        prop_assert!(z2.is_finite() && y2.is_finite() && x2.is_finite());
        prop_assert!((euler_zyx_to_matrix(z2, y2, x2) - m).norm() < 1e-9);
    }

    #[test]
    fn slerp_ends_and_midpoint(z in -PI..PI, y in -1.5f64..1.5, x in -PI..PI, flip in prop::bool::ANY) {
        let a = euler_zyx_to_quat(0.1, -0.2, 0.3);
        let mut b = euler_zyx_to_quat(z, y, x);
        if flip {
            b = nalgebra::UnitQuaternion::new_unchecked(-b.into_inner());
        }
        check_same_rotation(&a, &slerp_shortest(&a, &b, 0.0), 1e-12);
        check_same_rotation(&b, &slerp_shortest(&a, &b, 1.0), 1e-12);
        let mid = slerp_shortest(&a, &b, 0.5);
        let total = angle_between(&a, &b);
        prop_assert!(total <= PI + 1e-12);
        prop_assert!((angle_between(&a, &mid) - 0.5 * total).abs() < 1e-9);
    }

    #[test]
    fn rotation_vector_round_trip(x in -1.0f64..1.0, y in -1.0f64..1.0, z in -1.0f64..1.0, scale_exp in -12.0f64..0.49) {
        let v = nalgebra::Vector3::new(x, y, z);
        prop_assume!(v.norm() > 1e-3);
        let v = v.normalize() * 10f64.powf(scale_exp);
        let q = from_rotation_vector(&v);
        let back = rotation_vector(&quat_to_matrix(&q));
        prop_assert!((back - v).norm() < 1e-12 * (1.0 + v.norm()), "{back:?} vs {v:?}");
    }
}
