//! Robot models: a URDF chain plus the controller sidecar TOML (limits, TCP speed, analytic IK parameters).
//!
//! A model is loaded by name from the models embedded in the binary (the files in `robots/`), by a
//! URDF path, or by a sidecar TOML path whose `urdf` entry names the URDF relative to itself. The
//! model answers everything the controller asks of a robot: forward kinematics of the flange or a
//! TCP, the Jacobian, configuration data, singularities, and inverse kinematics with configuration
//! selection or nearest-to-seed choice. File reading happens only in [`load`]; everything else is pure.

mod model;
mod sidecar;
pub mod urdf;

pub use model::{AxisLimits, IkRequest, IkSolver, RobotModel, SingularityReport};
pub use sidecar::Sidecar;

use std::path::{Path, PathBuf};

use crate::kinematics::KinematicsError;

/// The models shipped in `robots/`: name, sidecar TOML, URDF.
const BUILTIN: [(&str, &str, &str); 6] = [
    (
        "irb120",
        include_str!("../../robots/irb120.toml"),
        include_str!("../../robots/irb120.urdf"),
    ),
    (
        "irb140",
        include_str!("../../robots/irb140.toml"),
        include_str!("../../robots/irb140.urdf"),
    ),
    (
        "irb2400",
        include_str!("../../robots/irb2400.toml"),
        include_str!("../../robots/irb2400.urdf"),
    ),
    (
        "irb910sc",
        include_str!("../../robots/irb910sc.toml"),
        include_str!("../../robots/irb910sc.urdf"),
    ),
    (
        "ur5",
        include_str!("../../robots/ur5.toml"),
        include_str!("../../robots/ur5.urdf"),
    ),
    (
        "panda",
        include_str!("../../robots/panda.toml"),
        include_str!("../../robots/panda.urdf"),
    ),
];

/// The name of the default robot.
pub const DEFAULT_ROBOT: &str = "irb120";

/// Why a robot model could not be loaded or used.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RobotError {
    /// The name is neither a built-in model nor an existing `.urdf`/`.toml` file.
    #[error("unknown robot `{name}` (built-in models: {known}; or give a .urdf or .toml path)")]
    UnknownRobot { name: String, known: String },
    /// A file could not be read.
    #[error("cannot read {path}: {message}")]
    Io { path: PathBuf, message: String },
    /// The sidecar TOML is malformed.
    #[error("sidecar {file}: {message}")]
    Sidecar { file: String, message: String },
    /// Xacro input.
    #[error(
        "xacro is not supported: expand the file with `xacro model.urdf.xacro > model.urdf` first"
    )]
    Xacro,
    /// The URDF is not well-formed XML or does not match the URDF schema.
    #[error("URDF syntax: {message}")]
    UrdfSyntax { message: String },
    /// A joint type that URDF does not define.
    #[error("URDF joint `{joint}` has unknown type `{joint_type}`")]
    UnknownJointType { joint: String, joint_type: String },
    /// A URDF joint type that a serial arm model cannot use.
    #[error(
        "URDF joint `{joint}` has type `{joint_type}`, which is not supported (revolute, continuous, prismatic, fixed only)"
    )]
    UnsupportedJointType { joint: String, joint_type: String },
    /// A joint names a link that does not exist.
    #[error("URDF joint `{joint}` refers to missing link `{link}`")]
    MissingLink { joint: String, link: String },
    /// Two links share a name.
    #[error("URDF link `{link}` is defined twice")]
    DuplicateLink { link: String },
    /// Two joints share a name.
    #[error("URDF joint `{joint}` is defined twice")]
    DuplicateJoint { joint: String },
    /// A link is the child of two joints.
    #[error("URDF link `{link}` is the child of two joints, `{}` and `{}`", joints[0], joints[1])]
    MultipleParents { link: String, joints: [String; 2] },
    /// The joints form a cycle.
    #[error("URDF has a kinematic cycle through `{link}`")]
    Cycle { link: String },
    /// More than one link has no parent.
    #[error("URDF has several root links: {}", roots.join(", "))]
    MultipleRoots { roots: Vec<String> },
    /// No links at all.
    #[error("URDF has no links")]
    NoLinks,
    /// A requested base or tip link does not exist.
    #[error("URDF has no link `{link}`")]
    UnknownLink { link: String },
    /// The tip is not below the base in the tree.
    #[error("URDF link `{tip}` is not below `{base}`")]
    TipNotBelowBase { base: String, tip: String },
    /// No tip link was given and none could be chosen.
    #[error("cannot choose a tip link: no `tool0` or `flange` and several leaves ({}); pass --tip", leaves.join(", "))]
    AmbiguousTip { leaves: Vec<String> },
    /// A joint axis is zero or not finite.
    #[error("URDF joint `{joint}` has a zero or non-finite axis")]
    BadAxis { joint: String },
    /// A joint's limits are missing or inconsistent.
    #[error("URDF joint `{joint}`: {what}")]
    BadLimit { joint: String, what: &'static str },
    /// A mimic joint follows a joint that is not an active joint of the chain.
    #[error(
        "URDF mimic joint `{joint}` follows `{leader}`, which is not an active joint of the chain"
    )]
    MimicOutsideChain { joint: String, leader: String },
    /// The sidecar's numbers do not fit the URDF chain.
    #[error("sidecar {file}: {message}")]
    Mismatch { file: String, message: String },
    /// A kinematics error while building or using the model.
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
}

/// The names of the built-in models.
pub fn builtin_names() -> Vec<&'static str> {
    BUILTIN.iter().map(|(name, _, _)| *name).collect()
}

/// A built-in model by name (case-insensitive).
pub fn builtin(name: &str) -> Result<RobotModel, RobotError> {
    let lower = name.to_ascii_lowercase();
    let Some((name, toml_text, urdf_text)) = BUILTIN.iter().find(|(n, _, _)| *n == lower) else {
        return Err(RobotError::UnknownRobot {
            name: name.to_string(),
            known: builtin_names().join(", "),
        });
    };
    RobotModel::from_sidecar_str(&format!("{name}.toml"), toml_text, urdf_text)
}

/// The default robot (IRB 120), embedded in the binary.
pub fn default_robot() -> RobotModel {
    // The embedded files are checked by the test suite, so failure here is a build defect.
    builtin(DEFAULT_ROBOT).expect("the embedded IRB 120 model is valid")
}

fn read(path: &Path) -> Result<String, RobotError> {
    std::fs::read_to_string(path).map_err(|e| RobotError::Io {
        path: path.to_path_buf(),
        message: e.to_string(),
    })
}

/// Loads a model from a built-in name, a `.urdf` path or a sidecar `.toml` path (the IO edge).
///
/// `tip` overrides the tip link (default: the sidecar's `tip_link`, else `tool0`, `flange` or the only leaf).
pub fn load(spec: &str, tip: Option<&str>) -> Result<RobotModel, RobotError> {
    let path = Path::new(spec);
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let model = match ext.as_deref() {
        Some("toml") => {
            let toml_text = read(path)?;
            let sidecar = Sidecar::parse(spec, &toml_text)?;
            let urdf_path = path.parent().unwrap_or(Path::new(".")).join(&sidecar.urdf);
            let urdf_text = read(&urdf_path)?;
            RobotModel::from_sidecar(spec, sidecar, &urdf_text, tip)?
        }
        Some("urdf") | Some("xml") | Some("xacro") => {
            let urdf_text = read(path)?;
            RobotModel::from_urdf_str(&urdf_text, None, tip)?
        }
        _ => {
            let lower = spec.to_ascii_lowercase();
            match BUILTIN.iter().find(|(n, _, _)| *n == lower) {
                Some((name, toml_text, urdf_text)) => {
                    let sidecar = Sidecar::parse(&format!("{name}.toml"), toml_text)?;
                    RobotModel::from_sidecar(&format!("{name}.toml"), sidecar, urdf_text, tip)?
                }
                None => {
                    return Err(RobotError::UnknownRobot {
                        name: spec.to_string(),
                        known: builtin_names().join(", "),
                    });
                }
            }
        }
    };
    Ok(model)
}
