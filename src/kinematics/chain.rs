//! A serial kinematic chain flattened into fixed-size data: the fast forward kinematics and Jacobian.
//!
//! Every model (classic DH, modified DH, URDF, OPW) becomes a [`Chain`]: a list of segments, each a
//! fixed transform followed by a motion about (or along) a unit axis driven by one active joint
//! (`value = multiplier · q[joint] + offset`, which also covers URDF mimic joints and DH offsets),
//! and a fixed tip transform. Fixed joints are folded into the neighbouring transforms when the
//! chain is built, so evaluating it allocates nothing.

use nalgebra::{Matrix3, Matrix6xX, Vector3, Vector6};

use super::{KinematicsError, Pose};

/// The largest number of moving segments (and active joints) a chain may have.
pub const MAX_DOF: usize = 12;

/// How a joint moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about the axis; values in radians.
    Revolute,
    /// Translation along the axis; values in metres.
    Prismatic,
}

/// An active joint of a chain with its limits (radians or metres, per second).
#[derive(Debug, Clone, PartialEq)]
pub struct JointSpec {
    /// The joint's name (URDF `joint@name`, or `j1`… for DH models).
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Lower position limit.
    pub min: f64,
    /// Upper position limit.
    pub max: f64,
    /// Maximum speed (rad/s or m/s); infinite when unknown.
    pub max_velocity: f64,
    /// True for URDF `continuous` joints (no position limits; `min`/`max` are ∓∞).
    pub continuous: bool,
}

impl JointSpec {
    /// A revolute joint with limits in radians and a speed limit in rad/s.
    pub fn revolute(
        name: impl Into<String>,
        min_rad: f64,
        max_rad: f64,
        max_velocity_rad_s: f64,
    ) -> Self {
        JointSpec {
            name: name.into(),
            kind: JointKind::Revolute,
            min: min_rad,
            max: max_rad,
            max_velocity: max_velocity_rad_s,
            continuous: false,
        }
    }

    /// A prismatic joint with limits in metres and a speed limit in m/s.
    pub fn prismatic(
        name: impl Into<String>,
        min_m: f64,
        max_m: f64,
        max_velocity_m_s: f64,
    ) -> Self {
        JointSpec {
            name: name.into(),
            kind: JointKind::Prismatic,
            min: min_m,
            max: max_m,
            max_velocity: max_velocity_m_s,
            continuous: false,
        }
    }

    /// Whether `value` lies within the limits (with a tolerance of 1e-9).
    pub fn within_limits(&self, value: f64) -> bool {
        value >= self.min - 1e-9 && value <= self.max + 1e-9
    }
}

/// A rigid transform as rotation matrix and translation: the working form inside FK.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Tf {
    pub r: Matrix3<f64>,
    pub p: Vector3<f64>,
}

impl Tf {
    pub const IDENTITY: Tf = Tf {
        r: Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        p: Vector3::new(0.0, 0.0, 0.0),
    };

    pub fn from_pose(pose: &Pose) -> Tf {
        Tf {
            r: pose.rotation_matrix(),
            p: pose.translation,
        }
    }

    pub fn to_pose(self) -> Pose {
        Pose::from_matrix_parts(&self.r, self.p)
    }

    #[inline]
    pub fn mul(&self, other: &Tf) -> Tf {
        Tf {
            r: self.r * other.r,
            p: self.r * other.p + self.p,
        }
    }
}

/// The axis of a segment, with fast paths for the coordinate axes.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Axis {
    X,
    Y,
    Z,
    General(Vector3<f64>),
}

impl Axis {
    fn new(axis: Vector3<f64>) -> Axis {
        if axis == Vector3::x() {
            Axis::X
        } else if axis == Vector3::y() {
            Axis::Y
        } else if axis == Vector3::z() {
            Axis::Z
        } else {
            Axis::General(axis)
        }
    }

    fn vector(&self) -> Vector3<f64> {
        match self {
            Axis::X => Vector3::x(),
            Axis::Y => Vector3::y(),
            Axis::Z => Vector3::z(),
            Axis::General(v) => *v,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
struct Segment {
    pre: Tf,
    axis: Axis,
    kind: JointKind,
    joint: usize,
    multiplier: f64,
    offset: f64,
}

/// A serial chain from a base link to a tip link; see the module docs.
#[derive(Debug, Clone, PartialEq)]
pub struct Chain {
    segments: Vec<Segment>,
    tip: Tf,
    joints: Vec<JointSpec>,
    base_link: String,
    tip_link: String,
}

/// Builds a [`Chain`] joint by joint, from the base towards the tip.
#[derive(Debug, Clone)]
pub struct ChainBuilder {
    pending: Tf,
    chain: Chain,
}

impl ChainBuilder {
    /// Starts a chain at `base_link`.
    pub fn new(base_link: impl Into<String>) -> Self {
        ChainBuilder {
            pending: Tf::IDENTITY,
            chain: Chain {
                segments: Vec::new(),
                tip: Tf::IDENTITY,
                joints: Vec::new(),
                base_link: base_link.into(),
                tip_link: String::new(),
            },
        }
    }

    /// Appends a fixed transform.
    pub fn fixed(mut self, origin: &Pose) -> Self {
        self.pending = self.pending.mul(&Tf::from_pose(origin));
        self
    }

    /// Appends an active joint at `origin` moving about/along `axis` (normalised here) with `value = q + offset`.
    pub fn joint(
        self,
        origin: &Pose,
        axis: Vector3<f64>,
        spec: JointSpec,
        offset: f64,
    ) -> Result<Self, KinematicsError> {
        let index = self.chain.joints.len();
        let kind = spec.kind;
        let mut builder = self;
        builder.chain.joints.push(spec);
        builder.driven(origin, axis, kind, index, 1.0, offset)
    }

    /// Appends a segment driven by the existing joint `joint`: `value = multiplier · q[joint] + offset` (URDF mimic).
    pub fn driven(
        mut self,
        origin: &Pose,
        axis: Vector3<f64>,
        kind: JointKind,
        joint: usize,
        multiplier: f64,
        offset: f64,
    ) -> Result<Self, KinematicsError> {
        if self.chain.segments.len() >= MAX_DOF {
            return Err(KinematicsError::TooManyJoints {
                dof: self.chain.segments.len() + 1,
                max: MAX_DOF,
            });
        }
        let norm = axis.norm();
        if !(norm.is_finite() && norm > 1e-12) {
            return Err(KinematicsError::NonFinite { what: "joint axis" });
        }
        let pre = self.pending.mul(&Tf::from_pose(origin));
        self.pending = Tf::IDENTITY;
        self.chain.segments.push(Segment {
            pre,
            axis: Axis::new(axis / norm),
            kind,
            joint,
            multiplier,
            offset,
        });
        Ok(self)
    }

    /// Finishes the chain at `tip_link` with a final fixed transform.
    pub fn build(mut self, tip: &Pose, tip_link: impl Into<String>) -> Chain {
        self.chain.tip = self.pending.mul(&Tf::from_pose(tip));
        self.chain.tip_link = tip_link.into();
        self.chain
    }
}

#[inline]
fn apply_motion(t: &mut Tf, axis: &Axis, kind: JointKind, value: f64) {
    match kind {
        JointKind::Prismatic => {
            t.p += t.r * (axis.vector() * value);
        }
        JointKind::Revolute => {
            let (s, c) = value.sin_cos();
            // Right-multiplying by an elementary rotation only mixes two columns.
            let (i, j) = match axis {
                Axis::X => (1, 2),
                Axis::Y => (2, 0),
                Axis::Z => (0, 1),
                Axis::General(v) => {
                    let k = v.cross_matrix();
                    let rot = Matrix3::identity() + k * s + k * k * (1.0 - c);
                    t.r *= rot;
                    return;
                }
            };
            let ci = t.r.column(i).into_owned();
            let cj = t.r.column(j).into_owned();
            t.r.set_column(i, &(ci * c + cj * s));
            t.r.set_column(j, &(cj * c - ci * s));
        }
    }
}

impl Chain {
    /// The number of active joints (the length of `q`).
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// The active joints in order.
    pub fn joints(&self) -> &[JointSpec] {
        &self.joints
    }

    /// The base link's name.
    pub fn base_link(&self) -> &str {
        &self.base_link
    }

    /// The tip link's name.
    pub fn tip_link(&self) -> &str {
        &self.tip_link
    }

    /// Checks the length and finiteness of `q`.
    pub fn check_joints(&self, q: &[f64]) -> Result<(), KinematicsError> {
        if q.len() != self.joints.len() {
            return Err(KinematicsError::JointCount {
                expected: self.joints.len(),
                got: q.len(),
            });
        }
        if let Some((joint, value)) = q.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(KinematicsError::NonFiniteJoint {
                joint,
                value: *value,
            });
        }
        Ok(())
    }

    /// The first joint outside its limits, as a [`KinematicsError::JointLimit`].
    pub fn check_limits(&self, q: &[f64]) -> Result<(), KinematicsError> {
        self.check_joints(q)?;
        for (joint, (spec, value)) in self.joints.iter().zip(q).enumerate() {
            if !spec.within_limits(*value) {
                return Err(KinematicsError::JointLimit {
                    joint,
                    value: *value,
                    min: spec.min,
                    max: spec.max,
                });
            }
        }
        Ok(())
    }

    /// The tip pose in the base frame.
    pub fn fk(&self, q: &[f64]) -> Result<Pose, KinematicsError> {
        self.check_joints(q)?;
        Ok(self.fk_tf(q).to_pose())
    }

    /// The joint that turns the whole chain about the base z axis through the origin, if the
    /// first segment is such a joint (most arms); the numerical solver aims it at the target first.
    pub(crate) fn base_yaw_joint(&self) -> Option<usize> {
        let seg = self.segments.first()?;
        let upright = (seg.pre.r * seg.axis.vector() - Vector3::z()).norm() < 1e-12;
        let on_axis = seg.pre.p.x.abs() < 1e-12 && seg.pre.p.y.abs() < 1e-12;
        (seg.kind == JointKind::Revolute && seg.multiplier == 1.0 && upright && on_axis)
            .then_some(seg.joint)
    }

    /// FK without checks; `q` must have `dof()` entries.
    #[inline]
    pub(crate) fn fk_tf(&self, q: &[f64]) -> Tf {
        let mut t = Tf::IDENTITY;
        for seg in &self.segments {
            t = t.mul(&seg.pre);
            let value = seg.multiplier * q[seg.joint] + seg.offset;
            apply_motion(&mut t, &seg.axis, seg.kind, value);
        }
        t.mul(&self.tip)
    }

    /// The tip transform and the geometric Jacobian columns (`[v; ω]` in the base frame, at the tip).
    pub(crate) fn jacobian_tf(&self, q: &[f64], cols: &mut [Vector6<f64>; MAX_DOF]) -> Tf {
        let mut axes = [Vector3::zeros(); MAX_DOF];
        let mut origins = [Vector3::zeros(); MAX_DOF];
        let mut t = Tf::IDENTITY;
        for (i, seg) in self.segments.iter().enumerate() {
            t = t.mul(&seg.pre);
            axes[i] = t.r * seg.axis.vector();
            origins[i] = t.p;
            let value = seg.multiplier * q[seg.joint] + seg.offset;
            apply_motion(&mut t, &seg.axis, seg.kind, value);
        }
        let tip = t.mul(&self.tip);
        for c in cols.iter_mut().take(self.joints.len()) {
            *c = Vector6::zeros();
        }
        for (i, seg) in self.segments.iter().enumerate() {
            let z = axes[i];
            let col = match seg.kind {
                JointKind::Revolute => {
                    let v = z.cross(&(tip.p - origins[i]));
                    Vector6::new(v.x, v.y, v.z, z.x, z.y, z.z)
                }
                JointKind::Prismatic => Vector6::new(z.x, z.y, z.z, 0.0, 0.0, 0.0),
            };
            cols[seg.joint] += col * seg.multiplier;
        }
        tip
    }

    /// The geometric Jacobian (6 × dof; rows vx, vy, vz, ωx, ωy, ωz in the base frame, at the tip).
    pub fn jacobian(&self, q: &[f64]) -> Result<Matrix6xX<f64>, KinematicsError> {
        self.check_joints(q)?;
        let mut cols = [Vector6::zeros(); MAX_DOF];
        self.jacobian_tf(q, &mut cols);
        Ok(Matrix6xX::from_columns(&cols[..self.joints.len()]))
    }

    /// A copy of this chain with `tool` appended after the tip (for FK and IK of a TCP).
    pub fn with_tool(&self, tool: &Pose) -> Chain {
        let mut chain = self.clone();
        chain.tip = chain.tip.mul(&Tf::from_pose(tool));
        chain
    }

    /// Positions (base frame) of every segment's axis origin and of the tip, for geometry checks.
    pub fn joint_origins(&self, q: &[f64]) -> Result<Vec<Vector3<f64>>, KinematicsError> {
        self.check_joints(q)?;
        let mut out = Vec::with_capacity(self.segments.len() + 1);
        let mut t = Tf::IDENTITY;
        for seg in &self.segments {
            t = t.mul(&seg.pre);
            out.push(t.p);
            apply_motion(
                &mut t,
                &seg.axis,
                seg.kind,
                seg.multiplier * q[seg.joint] + seg.offset,
            );
        }
        out.push(t.mul(&self.tip).p);
        Ok(out)
    }
}
