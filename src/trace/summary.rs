//! The cycle-time summary: total time, time per motion instruction, path length, motion model.

use serde::Serialize;

use crate::kinematics::JointKind;
use crate::motion::MotionSettings;
use crate::robot::RobotModel;

/// Time of one motion instruction on the robot's timeline.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InstructionTime {
    pub id: u32,
    pub instruction: String,
    /// `file:line` of the instruction.
    pub location: String,
    pub start_s: f64,
    /// When the robot left the move (corner done or stop point reached).
    pub end_s: f64,
    /// From this move's start to the next move's start (to its end for the last): the move's
    /// share of the cycle time, so the shares add up to the motion time.
    pub time_s: f64,
    pub corner_path_failure: bool,
}

/// Limits of one axis as the summary reports them (degrees or mm).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AxisInfo {
    pub name: String,
    pub unit: &'static str,
    pub min: f64,
    pub max: f64,
    pub velocity_per_s: f64,
    pub acceleration_per_s2: f64,
    pub jerk_per_s3: f64,
}

/// The motion model used.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelInfo {
    pub robot: String,
    pub description: String,
    pub cycle_ms: f64,
    pub ptp: &'static str,
    pub max_tcp_speed_mm_s: f64,
    pub law: &'static str,
    pub axes: Vec<AxisInfo>,
}

impl ModelInfo {
    pub fn new(robot: &RobotModel, settings: &MotionSettings) -> ModelInfo {
        let axes = robot
            .axes
            .iter()
            .zip(robot.chain.joints())
            .map(|(a, spec)| {
                let (unit, k) = match a.kind {
                    JointKind::Revolute => ("deg", 180.0 / std::f64::consts::PI),
                    JointKind::Prismatic => ("mm", 1e3),
                };
                AxisInfo {
                    name: spec.name.clone(),
                    unit,
                    min: a.min * k,
                    max: a.max * k,
                    velocity_per_s: a.velocity * k,
                    acceleration_per_s2: a.acceleration * k,
                    jerk_per_s3: a.jerk * k,
                }
            })
            .collect();
        ModelInfo {
            robot: robot.name.clone(),
            description: robot.description.clone(),
            cycle_ms: settings.cycle_ns as f64 * 1e-6,
            ptp: settings.ptp_sync.name(),
            max_tcp_speed_mm_s: robot.max_tcp_speed_m_s * 1e3,
            law: "joint moves: jerk-limited PTP (otg); MoveL/MoveC: exact path, jerk-limited path parameter limited by v_tcp, v_ori and the joint limits; zones: overlapping moves inside the zone sphere",
            axes,
        }
    }
}

/// The summary JSON.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// From time zero to the last sample.
    pub total_time_s: f64,
    /// Sum of the time the robot spends in motion instructions.
    pub motion_time_s: f64,
    pub path_length_mm: f64,
    pub samples: u64,
    pub corner_path_failures: u32,
    pub instructions: Vec<InstructionTime>,
    pub model: ModelInfo,
}
