//! Helpers shared by the integration tests.

// Each test file compiles this module on its own and uses only some of the helpers.
#![allow(dead_code)]

pub mod motion_run;

use std::path::{Path, PathBuf};

/// Every file below a folder that `keep` accepts, sorted by path within each folder.
pub fn files_below(dir: &Path, keep: &dyn Fn(&Path) -> bool, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    paths.sort();
    for p in paths {
        if p.is_dir() {
            files_below(&p, keep, out);
        } else if keep(&p) {
            out.push(p);
        }
    }
}

/// Every RAPID file below a folder, sorted.
#[allow(dead_code)] // Not every test file that includes this module uses it.
pub fn rapid_files(dir: &Path, out: &mut Vec<PathBuf>) {
    files_below(
        dir,
        &|p| {
            p.extension().and_then(|e| e.to_str()).is_some_and(|e| {
                ["mod", "sys", "modx", "sysx", "prg"]
                    .iter()
                    .any(|r| e.eq_ignore_ascii_case(r))
            })
        },
        out,
    );
}

/// `file:line:col` with the file name only, so expected outputs do not depend on the checkout path.
pub fn location(
    map: &rapidvc::rapid::source::SourceMap,
    span: rapidvc::rapid::ast::Span,
) -> String {
    match map.get(span.file) {
        Some(f) => {
            let (lc, _) = map.line_col(span);
            let name = f
                .path
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            format!("{name}:{}:{}", lc.line, lc.col)
        }
        None if rapidvc::exec::modules::is_loaded_file(span.file) => {
            "<a module loaded at run time>".into()
        }
        None => "<BASE>".into(),
    }
}

/// Whether an event matches a line of a `.events` file: the event name, then optional
/// `key=value` fields (numbers compared to 1e-9, the rest of the line is the last field's text).
pub fn event_matches(event: &serde_json::Value, line: &str) -> bool {
    let mut parts = line.trim().splitn(2, ' ');
    let Some(name) = parts.next() else {
        return false;
    };
    if event.get("event").and_then(serde_json::Value::as_str) != Some(name) {
        return false;
    }
    let rest = parts.next().unwrap_or("");
    // Fields are `key=value`; a value runs to the next ` key=` or the end of the line.
    let mut fields = Vec::new();
    for token in rest.split(' ') {
        match token.split_once('=') {
            Some((k, v)) => fields.push((k.to_string(), v.to_string())),
            None => {
                if let Some(last) = fields.last_mut() {
                    last.1.push(' ');
                    last.1.push_str(token);
                }
            }
        }
    }
    fields.iter().all(|(k, v)| match event.get(k) {
        Some(serde_json::Value::Number(n)) => v
            .parse::<f64>()
            .is_ok_and(|x| (n.as_f64().unwrap_or(f64::NAN) - x).abs() < 1e-9),
        Some(serde_json::Value::String(s)) => s == v,
        _ => false,
    })
}

/// The TP output of a run (its stdout) equals the fixture's `<name>.out` in `dir`.
pub fn assert_tp_output(dir: &Path, name: &str, stdout: &[u8]) {
    let expected =
        std::fs::read_to_string(dir.join(format!("{name}.out"))).expect("expected output");
    assert_eq!(
        String::from_utf8_lossy(stdout),
        expected,
        "{name}: TP output differs"
    );
}

/// The case-folded names of everything the checked units declare at module level.
pub fn declared_names(
    report: &rapidvc::cli::check::CheckReport,
) -> std::collections::BTreeSet<String> {
    use rapidvc::rapid::ast::Item;
    report
        .units
        .iter()
        .flat_map(|u| &u.unit.modules)
        .flat_map(|m| &m.items)
        .map(|i| match i {
            Item::Data(d) => d.name.key(),
            Item::Record(r) => r.name.key(),
            Item::Alias(a) => a.name.key(),
            Item::Routine(r) => r.name.key(),
        })
        .collect()
}

/// The corpus of real controller programs, one folder per source repository.
pub const CORPUS: &str = "tests/corpus";

/// The corpus folders, sorted by name.
pub fn corpus_folders() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(CORPUS)
        .expect("corpus folder")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.is_dir())
        .collect();
    v.sort();
    v
}
