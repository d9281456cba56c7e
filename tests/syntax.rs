//! Syntax and loading diagnostics: every `tests/fixtures/syntax/<code>_<name>.*` fixture must
//! produce its code, and the rendered diagnostics are snapshotted as users see them.
//! Files under `tests/fixtures/syntax/ok/` must parse without any diagnostic.

use std::path::{Path, PathBuf};

use rapidvc::cli::check::check_paths;
use rapidvc::rapid::diag::{render_json, render_text};

const FIXTURES: &str = "tests/fixtures/syntax";

/// Loads and parses one path as `rapidvc check --syntax-only` does and renders the result.
fn check(path: &Path) -> (String, Vec<&'static str>) {
    let report = check_paths(&[path.to_path_buf()], true);
    let mut out: String = report
        .diagnostics
        .iter()
        .map(|d| render_text(d, &report.map) + "\n")
        .collect();
    out.push_str(&report.summary());
    out.push('\n');
    let codes = report.diagnostics.iter().map(|d| d.code).collect();
    (out, codes)
}

fn fixtures() -> Vec<PathBuf> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(FIXTURES)
        .expect("fixture folder")
        .map(|e| e.expect("fixture entry").path())
        .filter(|p| p.file_name().is_some_and(|n| n != "ok"))
        .collect();
    // A path that does not exist exercises E0001.
    paths.push(Path::new(FIXTURES).join("E0001_missing_file.mod"));
    paths.sort();
    paths
}

#[test]
fn every_diagnostic_fixture_reports_its_code() {
    let fixtures = fixtures();
    assert!(fixtures.len() >= 15, "fixtures missing: {fixtures:?}");
    for path in fixtures {
        let name = path
            .file_stem()
            .and_then(|s| s.to_str())
            .expect("utf-8 name")
            .to_owned();
        let code = name.split('_').next().expect("code prefix");
        let (out, codes) = check(&path);
        assert!(
            codes.contains(&code),
            "{name}: expected {code}, got {codes:?}\n{out}"
        );
        insta::assert_snapshot!(name, out);
    }
}

#[test]
fn every_code_in_the_tables_has_a_fixture() {
    let names: Vec<String> = fixtures()
        .iter()
        .filter_map(|p| p.file_name()?.to_str().map(str::to_owned))
        .collect();
    let tables = rapidvc::rapid::source::LOAD_CODES
        .iter()
        .chain(rapidvc::rapid::parser::SYNTAX_CODES);
    for (code, _) in tables {
        // E0003 (files over 4 GiB) cannot be a fixture; it is covered by a unit test of `decode`'s limit check.
        if *code == "E0003" {
            continue;
        }
        assert!(
            names.iter().any(|n| n.starts_with(code)),
            "no fixture for {code}"
        );
    }
}

#[test]
fn ok_fixtures_parse_clean() {
    let mut n = 0;
    for entry in std::fs::read_dir(Path::new(FIXTURES).join("ok")).expect("ok folder") {
        let path = entry.expect("entry").path();
        let (out, codes) = check(&path);
        assert!(codes.is_empty(), "{}:\n{out}", path.display());
        n += 1;
    }
    assert!(n >= 1);
}

#[test]
fn json_output_has_the_documented_fields() {
    let report = check_paths(
        &[Path::new(FIXTURES).join("E0101_missing_semicolon.mod")],
        true,
    );
    let json: serde_json::Value =
        serde_json::from_str(&render_json(&report.diagnostics, &report.map)).expect("valid JSON");
    insta::assert_json_snapshot!("json_E0101_missing_semicolon", json);
}

/// Every real-world file under `tests/corpus/` parses without a syntax error (see its README for
/// where each file comes from).
#[test]
fn corpus_parses_without_errors() {
    let report = check_paths(&[PathBuf::from("tests/corpus")], true);
    let files = report.map.files().iter().filter(|f| f.readable).count();
    let errors: Vec<String> = report
        .diagnostics
        .iter()
        .filter(|d| d.is_error())
        .map(|d| render_text(d, &report.map))
        .collect();
    eprintln!("corpus: {}", report.summary());
    assert!(files >= 10, "corpus has only {files} files");
    assert!(errors.is_empty(), "{}", errors.join("\n"));
}

/// Files of a controller backup know their task (`RAPID/TASKn/{PROGMOD,SYSMOD}`).
#[test]
fn backup_files_are_grouped_by_task() {
    let report = check_paths(&[PathBuf::from("tests/corpus/SDEBEUL-Kraker1")], true);
    let mut tasks: Vec<(String, String)> = report
        .units
        .iter()
        .map(|u| {
            let f = report.map.file(u.file);
            let name = f
                .path
                .file_name()
                .and_then(|n| n.to_str())
                .unwrap_or("")
                .to_owned();
            (u.task.clone().unwrap_or_default(), name)
        })
        .collect();
    tasks.sort();
    assert!(
        tasks.contains(&("TASK1".to_owned(), "user.sys".to_owned())),
        "{tasks:?}"
    );
    assert!(
        tasks.contains(&("TASK3".to_owned(), "m_Main.mod".to_owned())),
        "{tasks:?}"
    );
    assert!(tasks.iter().all(|(t, _)| !t.is_empty()), "{tasks:?}");
}
