//! `rapidvc ik --robot R --pose x,y,z,q1,q2,q3,q4 [--conf ...] [--seed ...] [--all] [--format json]`.

use std::process::ExitCode;

#[derive(Debug, clap::Args)]
pub struct IkArgs {
    /// Robot model: a name from robots/, a URDF path or a sidecar TOML path.
    #[arg(long, default_value = "irb120")]
    pub robot: String,
    /// Target pose of tool0: x,y,z in mm and the quaternion q1..q4 (q1 scalar).
    #[arg(
        long,
        value_delimiter = ',',
        allow_negative_numbers = true,
        required = true
    )]
    pub pose: Vec<f64>,
    /// ABB configuration data cf1,cf4,cf6,cfx the solution must match.
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    pub conf: Option<Vec<i32>>,
    /// Seed joint values in degrees; the nearest solution is returned first.
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    pub seed: Option<Vec<f64>>,
    /// Return every solution instead of the best one.
    #[arg(long)]
    pub all: bool,
    /// Output format.
    #[arg(long, value_enum, default_value_t = super::check::Format::Text)]
    pub format: super::check::Format,
}

pub fn run(_args: IkArgs) -> ExitCode {
    super::not_yet("ik", 3)
}
