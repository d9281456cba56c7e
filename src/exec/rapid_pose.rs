//! The one place where RAPID's pose data (mm, degrees, `[q1,q2,q3,q4]`) meets the kinematics
//! layer (m, radians, unit quaternions). Results come back in canonical quaternion sign
//! (q1 ≥ 0); the controller may print the other sign of the same rotation.

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

use crate::kinematics::pose::Pose;
use crate::kinematics::rotation;

const MM_PER_M: f64 = 1000.0;

/// A `pose` record value's numbers: `[x, y, z]` mm and `[q1..q4]`.
pub type PoseNums = ([f64; 3], [f64; 4]);

pub fn to_pose(p: PoseNums) -> Option<Pose> {
    Pose::from_mm_wxyz(p.0, p.1).ok()
}

pub fn from_pose(p: &Pose) -> PoseNums {
    (p.position_mm(), p.quat_wxyz())
}

pub fn pose_mult(a: PoseNums, b: PoseNums) -> Option<PoseNums> {
    Some(from_pose(&to_pose(a)?.compose(&to_pose(b)?)))
}

pub fn pose_inv(a: PoseNums) -> Option<PoseNums> {
    Some(from_pose(&to_pose(a)?.inverse()))
}

/// `PoseVect`: a point given in the pose's frame, expressed in the parent frame (mm).
pub fn pose_vect(a: PoseNums, p_mm: [f64; 3]) -> Option<[f64; 3]> {
    let pose = to_pose(a)?;
    let v = pose.transform_point(&(Vector3::from(p_mm) / MM_PER_M)) * MM_PER_M;
    Some([v.x, v.y, v.z])
}

/// `OrientZYX(z, y, x)` with angles in degrees.
pub fn orient_zyx(z_deg: f64, y_deg: f64, x_deg: f64) -> [f64; 4] {
    let q = rotation::euler_zyx_to_quat(z_deg.to_radians(), y_deg.to_radians(), x_deg.to_radians());
    rotation::quat_to_wxyz(&q)
}

/// The ZYX Euler angles `[z, y, x]` in degrees of an orientation.
pub fn euler_zyx(q: [f64; 4]) -> Option<[f64; 3]> {
    let q = rotation::quat_from_wxyz(q).ok()?;
    let [z, y, x] = rotation::quat_to_euler_zyx(&q);
    Some([z.to_degrees(), y.to_degrees(), x.to_degrees()])
}

/// `RelTool`: displacement `d_mm` and rotations about the tool's x, then new y, then new z.
pub fn rel_tool(
    trans_mm: [f64; 3],
    q: [f64; 4],
    d_mm: [f64; 3],
    rx_ry_rz_deg: [f64; 3],
) -> Option<PoseNums> {
    let base = Pose::from_mm_wxyz(trans_mm, q).ok()?;
    let [rx, ry, rz] = rx_ry_rz_deg.map(f64::to_radians);
    let rot = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), rx)
        * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), ry)
        * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), rz);
    let delta = Pose::new(Vector3::from(d_mm) / MM_PER_M, rot);
    Some(from_pose(&base.compose(&delta)))
}

/// The Hamilton product of two quaternions `[q1..q4]` (scalar first), as `orient * orient`.
pub fn quat_mul(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    [
        a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
        a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
        a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
    ]
}

/// `NOrient`: the quaternion scaled to unit length, sign kept.
pub fn normalise(q: [f64; 4]) -> Option<[f64; 4]> {
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    (n > 1e-9 && n.is_finite()).then(|| q.map(|x| x / n))
}

/// `MirPos`: the pose `point` (in the frame `wobj`, both in the world) mirrored in the xy-plane
/// of the frame `plane`, back in `wobj`. The mirror turns a right-handed tool frame left-handed,
/// so one axis is turned back: y (the x and z axes are mirrored), or x with `mir_y` (the y and
/// z axes are mirrored).
pub fn mirror(plane: PoseNums, wobj: PoseNums, point: PoseNums, mir_y: bool) -> Option<PoseNums> {
    let plane = to_pose(plane)?;
    let wobj = to_pose(wobj)?;
    let world = wobj.compose(&to_pose(point)?);
    let rf = plane.rotation_matrix();
    let reflect = rf * Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0)) * rf.transpose();
    let origin = plane.transform_point(&Vector3::zeros());
    let p = world.transform_point(&Vector3::zeros());
    let p = origin + reflect * (p - origin);
    let keep = if mir_y {
        Vector3::new(-1.0, 1.0, 1.0)
    } else {
        Vector3::new(1.0, -1.0, 1.0)
    };
    let r = reflect * world.rotation_matrix() * Matrix3::from_diagonal(&keep);
    let mirrored = Pose::from_matrix_parts(&r, p);
    Some(from_pose(&wobj.inverse().compose(&mirrored)))
}
