//! The controller's `HOME:` volume through `rapidvc run --home DIR --save-home DIR`: files seeded
//! from a folder are read by the program, files it writes appear under the save folder only
//! when `--save-home` asks for them, and a bad `--home` is a usage error before the run.
//!
//! Cases are `tests/fixtures/files/<case>.mod` with the expected TP output in `<case>.out`; the
//! seed folder is `tests/fixtures/files/home/`. A module seeded there is loaded at run time.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

mod common;

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/files")
}

fn run(name: &str, extra: &[&std::ffi::OsStr]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rapidvc"))
        .arg("run")
        .arg(fixtures().join(format!("{name}.mod")))
        .args(extra)
        .output()
        .expect("rapidvc runs")
}

/// A scratch folder for one test, removed first if a previous run left it.
fn scratch(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rapidvc-files-{test}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn home_is_seeded_and_saved_only_when_asked() {
    let home = fixtures().join("home");
    let out = run("home_roundtrip", &["--home".as_ref(), home.as_os_str()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    common::assert_tp_output(&fixtures(), "home_roundtrip", &out.stdout);
    // Without --save-home the seed folder is untouched.
    assert!(!home.join("results").exists());

    let save = scratch("save");
    let out = run(
        "home_roundtrip",
        &[
            "--home".as_ref(),
            home.as_os_str(),
            "--save-home".as_ref(),
            save.as_os_str(),
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let written = std::fs::read_to_string(save.join("results/run.txt")).expect("run.txt saved");
    assert_eq!(written, "setting was speed=250\ncycles 3\n");
    let seeded = std::fs::read_to_string(save.join("config/settings.txt")).expect("seed saved");
    assert_eq!(seeded, "speed=250\n");
    let leftovers: Vec<_> = std::fs::read_dir(save.join("results"))
        .expect("results folder")
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
    let _ = std::fs::remove_dir_all(&save);
}

#[test]
fn a_missing_home_folder_is_a_usage_error() {
    let missing = scratch("missing");
    let out = run("home_roundtrip", &["--home".as_ref(), missing.as_os_str()]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("--home") && stderr.contains("no such folder"),
        "{stderr}"
    );
    assert!(out.stdout.is_empty());
}

#[test]
fn without_home_the_program_sees_an_empty_volume() {
    let out = run("home_roundtrip", &[]);
    assert_eq!(
        out.status.code(),
        Some(3),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("ERR_FILEOPEN"), "{stderr}");
}

#[test]
fn a_module_seeded_in_home_is_loaded_moves_the_robot_and_fails_where_it_should() {
    let home = fixtures().join("home");
    let out = run("load_station", &["--home".as_ref(), home.as_os_str()]);
    common::assert_tp_output(&fixtures(), "load_station", &out.stdout);
    assert!(!out.status.success(), "the division by zero ends the run");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("ERR_DIVZERO"), "{stderr}");
    assert!(
        stderr.contains("in station_fail at <a module loaded at run time>"),
        "{stderr}"
    );
    assert!(stderr.contains("load_station.mod:10:9"), "{stderr}");
}
