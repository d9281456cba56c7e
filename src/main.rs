//! The `rapidvc` binary: argument parsing and error rendering only; all work happens in the library.

use std::process::ExitCode;

fn main() -> ExitCode {
    rapidvc::cli::main()
}
