//! Time-optimal, jerk-limited trajectory generation for many degrees of freedom.
//!
//! The crate is being built in issue 4; this root only reserves the crate name.
