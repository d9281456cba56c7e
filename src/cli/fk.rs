//! `rapidvc fk --robot R --joints j1,j2,... [--rad] [--tip LINK] [--format json]`.

use std::process::ExitCode;

#[derive(Debug, clap::Args)]
pub struct FkArgs {
    /// Robot model: a name from robots/, a URDF path or a sidecar TOML path.
    #[arg(long, default_value = "irb120")]
    pub robot: String,
    /// Joint values, comma separated: degrees (mm for prismatic joints) unless --rad.
    #[arg(
        long,
        value_delimiter = ',',
        allow_negative_numbers = true,
        required = true
    )]
    pub joints: Vec<f64>,
    /// Joint values are radians (m for prismatic joints).
    #[arg(long)]
    pub rad: bool,
    /// Tip link of the chain (default: the model's tool0/flange).
    #[arg(long)]
    pub tip: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = super::check::Format::Text)]
    pub format: super::check::Format,
}

pub fn run(_args: FkArgs) -> ExitCode {
    super::not_yet("fk", 3)
}
