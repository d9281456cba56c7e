//! The crate's error type. Every variant names the offending field, DoF and value.

// The variant fields are described by the variants' messages.
#![allow(missing_docs)]

/// Why a trajectory could not be calculated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum OtgError {
    /// An input vector does not have one entry per DoF.
    #[error("`{field}` has {got} entries, expected {expected} (one per DoF)")]
    DofMismatch {
        field: &'static str,
        expected: usize,
        got: usize,
    },
    /// A value is NaN or infinite where a finite number is required.
    #[error("`{field}[{dof}]` is {value}, expected a finite number")]
    NonFinite {
        field: &'static str,
        dof: usize,
        value: f64,
    },
    /// A limit has the wrong sign or is zero.
    #[error("`{field}[{dof}]` is {value}: {requirement}")]
    InvalidLimit {
        field: &'static str,
        dof: usize,
        value: f64,
        requirement: &'static str,
    },
    /// A target value lies outside the kinematic limits.
    #[error("`{field}[{dof}]` is {value}, outside the limit {limit}")]
    TargetOutsideLimits {
        field: &'static str,
        dof: usize,
        value: f64,
        limit: f64,
    },
    /// A scalar option is out of range.
    #[error("`{field}` is {value}: {requirement}")]
    InvalidOption {
        field: &'static str,
        value: f64,
        requirement: &'static str,
    },
    /// No time-optimal profile reaches the target of this DoF within the limits.
    #[error("no profile reaches the target of DoF {dof} within its limits")]
    NoProfile { dof: usize },
    /// No profile of the synchronised duration was found for this DoF.
    #[error("no profile of duration {duration_s} s found for DoF {dof} during synchronisation")]
    SynchronizationFailed { dof: usize, duration_s: f64 },
}
