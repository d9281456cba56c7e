//! The calculation input: current and target states, limits and options.

/// How the DoFs are coordinated in time. These are the seed notes' PTP variants.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[non_exhaustive]
pub enum Synchronization {
    /// Synchronous PTP: every DoF arrives at the same time, set by the slowest one.
    #[default]
    Time,
    /// Like `Time`, but DoFs that come to rest at the target (zero target velocity and
    /// acceleration) move as fast as they can instead.
    TimeIfNecessary,
    /// Fully synchronous: all DoFs share the phase timing (a straight line in joint space) when the
    /// problem allows it, otherwise `Time`.
    Phase,
    /// Asynchronous PTP: each DoF as fast as it can. The minimum duration then only extends the
    /// trajectory as a whole and durations are not discretised.
    None,
}

/// Whether the target position or only the target velocity is controlled.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[non_exhaustive]
pub enum ControlInterface {
    /// Reach target position, velocity and acceleration.
    #[default]
    Position,
    /// Reach target velocity and acceleration; the position is free.
    Velocity,
}

/// Whether the duration may be any real number or must be a multiple of the control cycle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[non_exhaustive]
pub enum DurationDiscretization {
    /// Any duration.
    #[default]
    Continuous,
    /// A whole number of control cycles.
    Discrete,
}

/// One multi-DoF problem. Every vector has one entry per DoF.
///
/// `min_velocity` and `min_acceleration` default to the negated maxima. A `max_jerk` of
/// `f64::INFINITY` selects acceleration-limited (trapezoidal) profiles for that DoF.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default))]
pub struct Input {
    /// Position at the start.
    pub current_position: Vec<f64>,
    /// Velocity at the start.
    pub current_velocity: Vec<f64>,
    /// Acceleration at the start (ignored with an infinite jerk limit).
    pub current_acceleration: Vec<f64>,
    /// Position to reach (ignored by the velocity interface).
    pub target_position: Vec<f64>,
    /// Velocity to arrive with.
    pub target_velocity: Vec<f64>,
    /// Acceleration to arrive with (must be zero with an infinite jerk limit).
    pub target_acceleration: Vec<f64>,
    /// Upper velocity limit, positive.
    pub max_velocity: Vec<f64>,
    /// Upper acceleration limit, positive.
    pub max_acceleration: Vec<f64>,
    /// Jerk limit, positive; `f64::INFINITY` for acceleration-limited profiles.
    pub max_jerk: Vec<f64>,
    /// Lower velocity limit, negative; `None` for the negated maximum.
    pub min_velocity: Option<Vec<f64>>,
    /// Lower acceleration limit, negative; `None` for the negated maximum.
    pub min_acceleration: Option<Vec<f64>>,
    /// How the DoFs are coordinated in time.
    pub synchronization: Synchronization,
    /// Position or velocity control.
    pub control_interface: ControlInterface,
    /// Continuous durations or whole control cycles.
    pub duration_discretization: DurationDiscretization,
    /// Lower bound on the trajectory duration in seconds.
    pub minimum_duration: Option<f64>,
}

impl Default for Input {
    fn default() -> Input {
        Input::new(0)
    }
}

impl Input {
    /// An input with `dofs` entries per vector: all states zero, all limits one.
    pub fn new(dofs: usize) -> Input {
        Input {
            current_position: vec![0.0; dofs],
            current_velocity: vec![0.0; dofs],
            current_acceleration: vec![0.0; dofs],
            target_position: vec![0.0; dofs],
            target_velocity: vec![0.0; dofs],
            target_acceleration: vec![0.0; dofs],
            max_velocity: vec![1.0; dofs],
            max_acceleration: vec![1.0; dofs],
            max_jerk: vec![1.0; dofs],
            min_velocity: None,
            min_acceleration: None,
            synchronization: Synchronization::Time,
            control_interface: ControlInterface::Position,
            duration_discretization: DurationDiscretization::Continuous,
            minimum_duration: None,
        }
    }

    /// Number of DoFs (the length of `max_velocity`).
    pub fn dofs(&self) -> usize {
        self.max_velocity.len()
    }
}
