//! The error type of the kinematics layer.

/// Why a kinematics computation could not produce a result.
///
/// Lengths are in metres and angles in radians, as everywhere inside this layer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum KinematicsError {
    /// The number of joint values does not match the chain.
    #[error("expected {expected} joint values, got {got}")]
    JointCount { expected: usize, got: usize },
    /// A joint value is NaN or infinite.
    #[error("axis {} has a non-finite value {value}", joint + 1)]
    NonFiniteJoint { joint: usize, value: f64 },
    /// A pose or quaternion contains NaN or infinite numbers.
    #[error("the {what} contains a non-finite number")]
    NonFinite { what: &'static str },
    /// A quaternion has (nearly) zero length and cannot be normalised.
    #[error("quaternion [{0}, {1}, {2}, {3}] has zero length", q[0], q[1], q[2], q[3])]
    ZeroQuaternion { q: [f64; 4] },
    /// The target is out of the arm's reach; `distance_m` says how far outside it lies.
    #[error("target out of reach: {reason} (about {distance_m:.6} m outside the workspace)")]
    Unreachable {
        reason: &'static str,
        distance_m: f64,
    },
    /// Every solution violates a joint limit; this names the first violated limit of the best candidate.
    /// `joint` is the 0-based index; messages count axes from 1.
    #[error("axis {} would be at {value:.6}, outside its limits [{min:.6}, {max:.6}] (rad or m)", joint + 1)]
    JointLimit {
        joint: usize,
        value: f64,
        min: f64,
        max: f64,
    },
    /// Solutions exist, but none with the requested configuration.
    #[error("no solution with configuration [{0}, {1}, {2}, {3}] ({available} other solutions exist)", conf[0], conf[1], conf[2], conf[3])]
    NoSolutionForConf { conf: [i32; 4], available: usize },
    /// The numerical solver did not converge within its iteration and restart budget.
    #[error(
        "inverse kinematics did not converge: best residual {position_error_m:.3e} m, {orientation_error_rad:.3e} rad"
    )]
    NotConverged {
        position_error_m: f64,
        orientation_error_rad: f64,
    },
    /// The chain has more joints than the fixed-size kinematics supports.
    #[error("chain has {dof} joints; at most {max} are supported")]
    TooManyJoints { dof: usize, max: usize },
    /// The solver does not apply to this chain.
    #[error("{solver} does not apply: {reason}")]
    NotApplicable {
        solver: &'static str,
        reason: String,
    },
}
