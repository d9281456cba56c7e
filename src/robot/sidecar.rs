//! The controller sidecar TOML next to a URDF: what a URDF does not say about a controlled robot.

use serde::Deserialize;

use super::RobotError;
use crate::kinematics::opw::OpwParams;
use crate::kinematics::planar::ScaraParams;

/// Per-axis dynamic limits in controller units: deg/s, deg/s², deg/s³ (mm/… for prismatic axes).
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxesTable {
    /// Maximum speeds; when absent the URDF's `limit@velocity` is used.
    #[serde(default)]
    pub velocity: Option<Vec<f64>>,
    /// Maximum accelerations.
    pub acceleration: Vec<f64>,
    /// Maximum jerks.
    pub jerk: Vec<f64>,
}

/// The sidecar file (see `robots/README.md` for the fields and where the numbers come from).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sidecar {
    /// Short model name, e.g. `irb120`.
    pub name: String,
    /// Human-readable description.
    #[serde(default)]
    pub description: String,
    /// The URDF file, relative to the sidecar.
    pub urdf: String,
    /// Base link (default: the URDF's root).
    #[serde(default)]
    pub base_link: Option<String>,
    /// Tip link, the flange (`tool0`).
    #[serde(default)]
    pub tip_link: Option<String>,
    /// Maximum TCP speed in mm/s.
    pub max_tcp_speed_mm_s: f64,
    /// Home position in degrees (mm for prismatic axes).
    pub home: Vec<f64>,
    /// Dynamic limits per axis.
    pub axes: AxesTable,
    /// Analytic IK parameters for ortho-parallel spherical-wrist arms.
    #[serde(default)]
    pub opw: Option<OpwParams>,
    /// Analytic IK parameters for SCARA arms.
    #[serde(default)]
    pub scara: Option<ScaraParams>,
    /// Where the numbers come from.
    #[serde(default)]
    pub sources: Option<toml::Table>,
}

impl Sidecar {
    /// Parses sidecar text; `file` names it in errors.
    pub fn parse(file: &str, text: &str) -> Result<Sidecar, RobotError> {
        toml::from_str(text).map_err(|e| RobotError::Sidecar {
            file: file.to_string(),
            message: e.to_string(),
        })
    }
}
