//! `rapidvc check PATH... [--format json] [--syntax-only]`.

use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Debug, clap::Args)]
pub struct CheckArgs {
    /// RAPID files (.mod .sys .modx .sysx .prg) or folders such as controller backups.
    #[arg(required = true)]
    pub paths: Vec<PathBuf>,
    /// Output format for diagnostics.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Stop after parsing; for single modules that reference names defined elsewhere.
    #[arg(long)]
    pub syntax_only: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    Text,
    Json,
}

pub fn run(_args: CheckArgs) -> ExitCode {
    super::not_yet("check", 2)
}
