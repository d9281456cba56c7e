//! `rapidvc run FILE_OR_DIR... [--robot R] [--tp-input FILE] [--io FILE] [--trace FILE.csv] ...`.

use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Debug, clap::Args)]
pub struct RunArgs {
    /// RAPID files or folders; all modules load into one task and `main` is called.
    #[arg(required = true)]
    pub paths: Vec<PathBuf>,
    /// Answers for TP reads, one per line (stdin is used when it is not a terminal).
    #[arg(long)]
    pub tp_input: Option<PathBuf>,
    /// Signal table and input stimuli.
    #[arg(long)]
    pub io: Option<PathBuf>,
    /// Robot model: a name from robots/, a URDF path or a sidecar TOML path.
    #[arg(long)]
    pub robot: Option<String>,
    /// Interpolation cycle in milliseconds.
    #[arg(long, default_value_t = 4.0)]
    pub cycle_ms: f64,
    /// Joint trajectory CSV output.
    #[arg(long)]
    pub trace: Option<PathBuf>,
    /// Events JSON-lines output.
    #[arg(long)]
    pub events: Option<PathBuf>,
    /// SVG plot output.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Cycle-time summary JSON output.
    #[arg(long)]
    pub summary: Option<PathBuf>,
    /// Stop with an error after this many executed instructions.
    #[arg(long)]
    pub max_instructions: Option<u64>,
}

pub fn run(_args: RunArgs) -> ExitCode {
    super::not_yet("run", 5)
}
