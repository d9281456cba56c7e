//! `rapidvc otg`: one JSON problem per stdin line, one JSON result per stdout line.

use std::process::ExitCode;

#[derive(Debug, clap::Args)]
pub struct OtgArgs {}

pub fn run(_args: OtgArgs) -> ExitCode {
    super::not_yet("otg", 4)
}
