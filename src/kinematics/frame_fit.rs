//! Frames found from measured points and poses: a frame through three points, the displacement
//! that moves one set of points onto another (exact for three, least squares for more), and the
//! tool centre point of a tool that touched one fixed point from several flange poses.
//!
//! These are the kinematics behind RAPID's `DefFrame`, `DefDFrame`, `DefAccFrame`, `PDispOn`
//! and `MToolTCPCalib`/`MToolRotCalib`; they know nothing of RAPID. Units are the caller's
//! (the functions are scale-free) except where a tolerance is named with its unit.

use nalgebra::{Matrix3, Vector3};

use super::Pose;

/// Why no frame could be found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FrameFitError {
    /// Two of the points that must span the frame coincide (closer than the tolerance).
    #[error("points {first} and {second} are only {distance:.4} apart")]
    Coincident {
        first: usize,
        second: usize,
        distance: f64,
    },
    /// The third point lies on the line through the first two.
    #[error("point {point} lies {distance:.4} from the line through the other two")]
    Collinear { point: usize, distance: f64 },
    /// Too few points, or the two lists differ in length.
    #[error("{given} point pairs given, at least {needed} are needed")]
    TooFewPoints { given: usize, needed: usize },
    /// The points span no plane (all on one line), so the rotation is not determined.
    #[error("the points lie on one line, so they fix no rotation")]
    Degenerate,
    /// The flange poses do not determine the tool point (their orientations are too alike).
    #[error("the flange orientations are too alike to determine the tool point")]
    PosesTooAlike,
}

/// Where the origin of a frame through three points lies (`DefFrame \Origin`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrameOrigin {
    /// On the first point.
    First,
    /// On the second point.
    Second,
    /// On the line through the first two points, at the foot of the perpendicular from the third.
    Foot,
}

/// The frame through three points: x along `p1 → p2`, `p3` in the xy plane on the positive y
/// side, z completing a right-handed frame; the origin where `origin` says. `min_distance` is
/// the smallest spacing (in the points' unit) that still defines a frame.
pub fn frame_from_points(
    p: [Vector3<f64>; 3],
    origin: FrameOrigin,
    min_distance: f64,
) -> Result<Pose, FrameFitError> {
    for (i, j) in [(0, 1), (0, 2), (1, 2)] {
        let d = (p[j] - p[i]).norm();
        if d.is_nan() || d < min_distance {
            return Err(FrameFitError::Coincident {
                first: i + 1,
                second: j + 1,
                distance: d,
            });
        }
    }
    let x = (p[1] - p[0]).normalize();
    let v = p[2] - p[0];
    let along = v.dot(&x);
    let off_line = v - x * along;
    let distance = off_line.norm();
    if distance.is_nan() || distance < min_distance {
        return Err(FrameFitError::Collinear { point: 3, distance });
    }
    let y = off_line / distance;
    let z = x.cross(&y);
    let rotation = Matrix3::from_columns(&[x, y, z]);
    let at = match origin {
        FrameOrigin::First => p[0],
        FrameOrigin::Second => p[1],
        FrameOrigin::Foot => p[0] + x * along,
    };
    Ok(Pose::from_matrix_parts(&rotation, at))
}

/// The displacement `D` with `D · old_i = new_i` for two triples of the same three points
/// (`DefDFrame`): the frame through the new points composed with the inverse of the frame
/// through the old ones.
pub fn displacement_from_triples(
    old: [Vector3<f64>; 3],
    new: [Vector3<f64>; 3],
    min_distance: f64,
) -> Result<Pose, FrameFitError> {
    let from = frame_from_points(old, FrameOrigin::First, min_distance)?;
    let to = frame_from_points(new, FrameOrigin::First, min_distance)?;
    Ok(to.compose(&from.inverse()))
}

/// A least-squares rigid fit and how well it fits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidFit {
    /// `pose · one_i ≈ two_i`.
    pub pose: Pose,
    /// The largest distance between a transformed point and its partner.
    pub max_error: f64,
    /// The mean of those distances.
    pub mean_error: f64,
}

/// The rigid transform that best maps the points `one` onto `two` in the least-squares sense
/// (`DefAccFrame`): the Kabsch/Horn solution from the SVD of the cross-covariance, with the sign
/// of the smallest singular direction chosen so that the result is a rotation, not a reflection.
pub fn fit_rigid(one: &[Vector3<f64>], two: &[Vector3<f64>]) -> Result<RigidFit, FrameFitError> {
    if one.len() != two.len() || one.len() < 3 {
        return Err(FrameFitError::TooFewPoints {
            given: one.len().min(two.len()),
            needed: 3,
        });
    }
    let n = one.len() as f64;
    let c1 = one.iter().sum::<Vector3<f64>>() / n;
    let c2 = two.iter().sum::<Vector3<f64>>() / n;
    let mut h = Matrix3::zeros();
    for (a, b) in one.iter().zip(two) {
        h += (a - c1) * (b - c2).transpose();
    }
    let svd = h.svd(true, true);
    let (Some(u), Some(v_t)) = (svd.u, svd.v_t) else {
        return Err(FrameFitError::Degenerate);
    };
    // Two vanishing singular values: the points lie on a line (or on one point).
    let mut sv: Vec<f64> = svd.singular_values.iter().copied().collect();
    sv.sort_by(|a, b| b.total_cmp(a));
    let scale = sv[0].max(f64::MIN_POSITIVE);
    let ratio = sv[1] / scale;
    if ratio.is_nan() || ratio <= 1e-12 {
        return Err(FrameFitError::Degenerate);
    }
    let v = v_t.transpose();
    let d = (v * u.transpose()).determinant().signum();
    let correction = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, d));
    let r = v * correction * u.transpose();
    let t = c2 - r * c1;
    let pose = Pose::from_matrix_parts(&r, t);
    let errors: Vec<f64> = one
        .iter()
        .zip(two)
        .map(|(a, b)| (pose.transform_point(a) - b).norm())
        .collect();
    Ok(RigidFit {
        pose,
        max_error: errors.iter().copied().fold(0.0, f64::max),
        mean_error: errors.iter().sum::<f64>() / n,
    })
}

/// A tool point found from flange poses that all touched one fixed point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TcpFit {
    /// The tool point in the flange frame.
    pub tcp: Vector3<f64>,
    /// The fixed point in the frame of the flange poses.
    pub fixed: Vector3<f64>,
    /// The largest distance between a pose's tool point and the fixed point.
    pub max_error: f64,
    /// The mean of those distances.
    pub mean_error: f64,
}

/// The tool point `t` (in the flange frame) and fixed point `w` that best satisfy
/// `flange_i · t = w` for every flange pose (`MToolTCPCalib`): linear least squares over the
/// stacked equations `R_i t − w = −p_i`, solved by SVD. Poses whose orientations are too alike
/// to separate `t` from `w` are an error.
pub fn tcp_from_flange_poses(flanges: &[Pose]) -> Result<TcpFit, FrameFitError> {
    if flanges.len() < 3 {
        return Err(FrameFitError::TooFewPoints {
            given: flanges.len(),
            needed: 3,
        });
    }
    let rows = 3 * flanges.len();
    let mut a = nalgebra::DMatrix::<f64>::zeros(rows, 6);
    let mut b = nalgebra::DVector::<f64>::zeros(rows);
    for (i, f) in flanges.iter().enumerate() {
        let r = f.rotation_matrix();
        for row in 0..3 {
            for col in 0..3 {
                a[(3 * i + row, col)] = r[(row, col)];
            }
            a[(3 * i + row, 3 + row)] = -1.0;
            b[3 * i + row] = -f.translation[row];
        }
    }
    let svd = a.svd(true, true);
    let sv = &svd.singular_values;
    let largest = sv.iter().copied().fold(0.0, f64::max);
    let smallest = sv.iter().copied().fold(f64::INFINITY, f64::min);
    // Rotations that differ by less than about 0.5° leave the system nearly singular.
    if smallest.is_nan() || smallest <= 1e-2 * largest {
        return Err(FrameFitError::PosesTooAlike);
    }
    let x = svd
        .solve(&b, 1e-12 * largest)
        .map_err(|_| FrameFitError::PosesTooAlike)?;
    let tcp = Vector3::new(x[0], x[1], x[2]);
    let fixed = Vector3::new(x[3], x[4], x[5]);
    let errors: Vec<f64> = flanges
        .iter()
        .map(|f| (f.transform_point(&tcp) - fixed).norm())
        .collect();
    Ok(TcpFit {
        tcp,
        fixed,
        max_error: errors.iter().copied().fold(0.0, f64::max),
        mean_error: errors.iter().sum::<f64>() / flanges.len() as f64,
    })
}

/// A fixed point found from several measurements of it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointFit {
    /// The least-squares point: the mean of the measurements.
    pub point: Vector3<f64>,
    /// The largest distance of a measurement from the point.
    pub max_error: f64,
    /// The mean of those distances.
    pub mean_error: f64,
}

/// The point that several measured positions of one fixed point agree on best
/// (`SToolTCPCalib`: the TCP of a known pointing tool touched the stationary TCP from several
/// orientations), with the spread of the measurements around it.
pub fn point_from_touches(points: &[Vector3<f64>]) -> Result<PointFit, FrameFitError> {
    if points.is_empty() {
        return Err(FrameFitError::TooFewPoints {
            given: 0,
            needed: 1,
        });
    }
    let n = points.len() as f64;
    let point = points.iter().sum::<Vector3<f64>>() / n;
    let errors: Vec<f64> = points.iter().map(|p| (p - point).norm()).collect();
    Ok(PointFit {
        point,
        max_error: errors.iter().copied().fold(0.0, f64::max),
        mean_error: errors.iter().sum::<f64>() / n,
    })
}

/// The frame with its origin in `origin`, its z axis towards `z_point` and `x_point` in its xz
/// plane on the positive x side (`SToolRotCalib`): the frame through the three points with x and
/// y renamed z and x, a cyclic change that keeps it right-handed.
pub fn frame_from_z_and_x(
    origin: Vector3<f64>,
    z_point: Vector3<f64>,
    x_point: Vector3<f64>,
    min_distance: f64,
) -> Result<Pose, FrameFitError> {
    let f = frame_from_points([origin, z_point, x_point], FrameOrigin::First, min_distance)?;
    let r = f.rotation_matrix();
    let column = |i: usize| -> Vector3<f64> { r.column(i).into_owned() };
    let rotation = Matrix3::from_columns(&[column(1), column(2), column(0)]);
    Ok(Pose::from_matrix_parts(&rotation, origin))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::rotation::euler_zyx_to_quat;

    fn pose(t: [f64; 3], zyx: [f64; 3]) -> Pose {
        Pose::new(Vector3::from(t), euler_zyx_to_quat(zyx[0], zyx[1], zyx[2]))
    }

    #[test]
    fn three_points_of_a_known_frame_give_it_back() {
        let frame = pose([0.4, -0.2, 0.3], [0.7, -0.3, 1.1]);
        let local = [
            Vector3::new(0.0, 0.0, 0.0),
            Vector3::new(0.25, 0.0, 0.0),
            Vector3::new(0.1, 0.15, 0.0),
        ];
        let p = local.map(|v| frame.transform_point(&v));
        let back = frame_from_points(p, FrameOrigin::First, 1e-6).unwrap();
        assert!(back.distance_m(&frame) < 1e-12);
        assert!(back.angle_to_rad(&frame) < 1e-12);
        let foot = frame_from_points(p, FrameOrigin::Foot, 1e-6).unwrap();
        let expected = frame.transform_point(&Vector3::new(0.1, 0.0, 0.0));
        assert!((foot.translation - expected).norm() < 1e-12);
    }

    #[test]
    fn collinear_and_coincident_points_are_errors() {
        let a = Vector3::new(0.0, 0.0, 0.0);
        let b = Vector3::new(1.0, 0.0, 0.0);
        let c = Vector3::new(2.0, 0.0, 0.0);
        assert!(matches!(
            frame_from_points([a, b, c], FrameOrigin::First, 1e-6),
            Err(FrameFitError::Collinear { point: 3, .. })
        ));
        assert!(matches!(
            frame_from_points([a, a, c], FrameOrigin::First, 1e-6),
            Err(FrameFitError::Coincident {
                first: 1,
                second: 2,
                ..
            })
        ));
    }

    #[test]
    fn rigid_fit_recovers_an_exact_displacement() {
        let d = pose([0.1, 0.2, -0.05], [0.3, 0.2, -0.4]);
        let one: Vec<Vector3<f64>> = [
            [0.0, 0.0, 0.0],
            [0.3, 0.0, 0.1],
            [0.0, 0.2, 0.0],
            [0.1, 0.1, 0.3],
        ]
        .iter()
        .map(|v| Vector3::from(*v))
        .collect();
        let two: Vec<Vector3<f64>> = one.iter().map(|v| d.transform_point(v)).collect();
        let fit = fit_rigid(&one, &two).unwrap();
        assert!(fit.pose.distance_m(&d) < 1e-12);
        assert!(fit.pose.angle_to_rad(&d) < 1e-12);
        assert!(fit.max_error < 1e-12);
        let three =
            displacement_from_triples([one[0], one[1], one[2]], [two[0], two[1], two[2]], 1e-6)
                .unwrap();
        assert!(three.distance_m(&d) < 1e-12);
    }

    #[test]
    fn tcp_fit_recovers_a_known_tool() {
        let tcp = Vector3::new(0.01, -0.02, 0.15);
        let fixed = Vector3::new(0.5, 0.1, 0.2);
        let flanges: Vec<Pose> = [
            [0.0, 0.0, 3.0],
            [0.5, 0.3, 2.8],
            [-0.4, 0.2, 2.9],
            [1.0, -0.3, 3.1],
        ]
        .iter()
        .map(|zyx| {
            let r = euler_zyx_to_quat(zyx[0], zyx[1], zyx[2]);
            Pose::new(fixed - r * tcp, r)
        })
        .collect();
        let fit = tcp_from_flange_poses(&flanges).unwrap();
        assert!((fit.tcp - tcp).norm() < 1e-12);
        assert!((fit.fixed - fixed).norm() < 1e-12);
        let same = vec![flanges[0]; 4];
        assert_eq!(
            tcp_from_flange_poses(&same),
            Err(FrameFitError::PosesTooAlike)
        );
    }
}
