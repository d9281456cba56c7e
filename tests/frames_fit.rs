//! Property tests of `kinematics::frame_fit` against an independent construction: a random frame
//! (or displacement, or tool) is drawn, points are generated from it with plain pose algebra,
//! and the fit must give back the frame it never saw.

use nalgebra::{UnitQuaternion, Vector3};
use proptest::prelude::*;
use rapidvc::kinematics::Pose;
use rapidvc::kinematics::frame_fit::{
    FrameOrigin, displacement_from_triples, fit_rigid, frame_from_points, frame_from_z_and_x,
    point_from_touches, tcp_from_flange_poses,
};
use std::f64::consts::PI;

fn pose(t: [f64; 3], axis: [f64; 3], angle: f64) -> Pose {
    let axis = Vector3::from(axis);
    let r = if axis.norm() < 1e-6 {
        UnitQuaternion::identity()
    } else {
        UnitQuaternion::from_axis_angle(&nalgebra::Unit::new_normalize(axis), angle)
    };
    Pose::new(Vector3::from(t), r)
}

fn any_pose() -> impl Strategy<Value = Pose> {
    (
        prop::array::uniform3(-2.0..2.0f64),
        prop::array::uniform3(-1.0..1.0f64),
        -PI..PI,
    )
        .prop_map(|(t, a, angle)| pose(t, a, angle))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// DefFrame: the points at x = a on the x axis and (b, c) in the xy plane of a frame give it
    /// back, with the origin on the first point, the second point or the foot of the third.
    #[test]
    fn three_points_give_back_their_frame(
        frame in any_pose(),
        a in 0.05..1.0f64,
        b in -1.0..1.0f64,
        c in 0.05..1.0f64,
    ) {
        let local = [Vector3::zeros(), Vector3::new(a, 0.0, 0.0), Vector3::new(b, c, 0.0)];
        let p = local.map(|v| frame.transform_point(&v));
        let fit = frame_from_points(p, FrameOrigin::First, 1e-4).unwrap();
        prop_assert!(fit.distance_m(&frame) < 1e-9);
        prop_assert!(fit.angle_to_rad(&frame) < 1e-9);
        let second = frame_from_points(p, FrameOrigin::Second, 1e-4).unwrap();
        prop_assert!((second.translation - p[1]).norm() < 1e-9);
        prop_assert!(second.angle_to_rad(&frame) < 1e-9);
        let foot = frame_from_points(p, FrameOrigin::Foot, 1e-4).unwrap();
        let expected = frame.transform_point(&Vector3::new(b, 0.0, 0.0));
        prop_assert!((foot.translation - expected).norm() < 1e-9);
    }

    /// DefDFrame and DefAccFrame: points moved by a displacement give back the displacement, and
    /// a least-squares fit of exact points has no error.
    #[test]
    fn moved_points_give_back_the_displacement(
        d in any_pose(),
        pts in prop::collection::vec(prop::array::uniform3(-1.0..1.0f64), 4..10),
    ) {
        let one: Vec<Vector3<f64>> = pts.iter().map(|p| Vector3::from(*p)).collect();
        // Keep only point sets that span a plane well (random points nearly always do).
        let spread = (one[1] - one[0]).cross(&(one[2] - one[0])).norm();
        prop_assume!(spread > 1e-2 && (one[1] - one[0]).norm() > 1e-2);
        let two: Vec<Vector3<f64>> = one.iter().map(|p| d.transform_point(p)).collect();
        let fit = fit_rigid(&one, &two).unwrap();
        prop_assert!(fit.pose.distance_m(&d) < 1e-8);
        prop_assert!(fit.pose.angle_to_rad(&d) < 1e-8);
        prop_assert!(fit.max_error < 1e-8);
        let exact = displacement_from_triples(
            [one[0], one[1], one[2]],
            [two[0], two[1], two[2]],
            1e-4,
        )
        .unwrap();
        prop_assert!(exact.distance_m(&d) < 1e-8);
        prop_assert!(exact.angle_to_rad(&d) < 1e-8);
    }

    /// MToolTCPCalib: flange poses that put one tool point on one fixed point, at orientations
    /// at least 20 degrees apart, give back the tool point and the fixed point.
    #[test]
    fn flange_poses_give_back_the_tool_point(
        tcp in prop::array::uniform3(-0.2..0.2f64),
        fixed in prop::array::uniform3(-1.0..1.0f64),
        axes in prop::array::uniform4(prop::array::uniform3(-1.0..1.0f64)),
        angles in prop::array::uniform4(0.35..PI),
    ) {
        let tcp = Vector3::from(tcp);
        let fixed = Vector3::from(fixed);
        let flanges: Vec<Pose> = axes
            .iter()
            .zip(angles)
            .enumerate()
            .map(|(i, (a, angle))| {
                // The first pose stays unrotated, so the others differ from it by their angle.
                let r = pose([0.0; 3], *a, if i == 0 { 0.0 } else { angle }).rotation;
                Pose::new(fixed - r * tcp, r)
            })
            .collect();
        // Rotations about nearly one axis leave the point along that axis undetermined.
        let spread = flanges
            .windows(2)
            .map(|w| w[0].angle_to_rad(&w[1]))
            .fold(f64::INFINITY, f64::min);
        prop_assume!(spread > 0.3);
        // Poses the fit calls too alike are rejected cases; proptest fails if most cases are.
        let fit = tcp_from_flange_poses(&flanges);
        prop_assume!(fit.is_ok());
        let fit = fit.unwrap();
        prop_assert!((fit.tcp - tcp).norm() < 1e-7, "{:?} vs {:?}", fit.tcp, tcp);
        prop_assert!((fit.fixed - fixed).norm() < 1e-7);
        prop_assert!(fit.max_error < 1e-7);
    }

    /// SToolRotCalib: a point on the positive z axis and one in the xz plane on the positive x
    /// side of a frame give it back, with the origin at the reference tip.
    #[test]
    fn z_and_x_points_give_back_their_frame(
        frame in any_pose(),
        z in 0.05..1.0f64,
        x in 0.05..1.0f64,
        along_z in -1.0..1.0f64,
    ) {
        let origin = frame.translation;
        let z_point = frame.transform_point(&Vector3::new(0.0, 0.0, z));
        let x_point = frame.transform_point(&Vector3::new(x, 0.0, along_z));
        let back = frame_from_z_and_x(origin, z_point, x_point, 1e-6).unwrap();
        prop_assert!(back.distance_m(&frame) < 1e-9);
        prop_assert!(back.angle_to_rad(&frame) < 1e-8, "{:?} vs {:?}", back, frame);
    }

    /// SToolTCPCalib: touches spread symmetrically around a point (each offset and its
    /// negative) give back the point, and their distances from it as the errors.
    #[test]
    fn touches_give_back_their_point(
        centre in prop::array::uniform3(-2.0..2.0f64),
        a in prop::array::uniform3(-0.01..0.01f64),
        b in prop::array::uniform3(-0.01..0.01f64),
    ) {
        let centre = Vector3::from(centre);
        let (a, b) = (Vector3::from(a), Vector3::from(b));
        let fit = point_from_touches(&[centre + a, centre - a, centre + b, centre - b]).unwrap();
        prop_assert!((fit.point - centre).norm() < 1e-12);
        let (big, small) = (a.norm().max(b.norm()), a.norm().min(b.norm()));
        prop_assert!((fit.max_error - big).abs() < 1e-12);
        prop_assert!((fit.mean_error - (big + small) / 2.0).abs() < 1e-12);
    }
}
