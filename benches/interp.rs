//! In-process interpreter speed: the three programs of `benches/vs_python/` (numeric loop,
//! recursive calls, record and array component access) with smaller sizes, loaded once and run
//! per iteration. `benches/vs_python/run.sh` compares whole processes with CPython.

use criterion::{Criterion, criterion_group, criterion_main};
use rapidvc::controller::{Controller, IoConfig, SignalTable};
use rapidvc::exec::{self, Program, RunOptions};
use rapidvc::pendant::RecordingPendant;
use rapidvc::rapid::ast::FileId;
use rapidvc::rapid::parser::parse_unit;

/// Loads a bench program with its size constant `N` replaced.
fn load(file: &str, n: u32) -> Program {
    let path = format!("{}/benches/vs_python/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("bench program exists");
    let start = text
        .find("CONST num N := ")
        .expect("program has a size constant");
    let end = start + text[start..].find(';').expect("constant ends");
    let text = format!("{}CONST num N := {n}{}", &text[..start], &text[end..]);
    let (unit, diags) = parse_unit(FileId(0), &text);
    assert!(diags.iter().all(|d| !d.is_error()), "{diags:?}");
    let signals = SignalTable::from_config(&IoConfig::default_with_signals()).expect("defaults");
    let modules: Vec<_> = unit.modules.iter().collect();
    let (program, diags) = exec::load(&modules, &signals);
    program.unwrap_or_else(|| panic!("{diags:?}"))
}

fn run(program: &Program) -> u64 {
    let mut controller = Controller::default();
    let mut pendant = RecordingPendant::default();
    let report = exec::run_here(
        program,
        &mut controller,
        &mut pendant,
        "main",
        RunOptions::default(),
    );
    assert!(report.result.is_ok(), "{:?}", report.result);
    report.instructions
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("interp");
    g.sample_size(10);
    for (name, file, n) in [
        ("numeric_loop_100k", "numeric_loop.mod", 100_000),
        ("recursion_fib20", "recursion.mod", 20),
        ("records_200x100", "records.mod", 200),
    ] {
        let program = load(file, n);
        g.bench_function(name, |b| b.iter(|| run(&program)));
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
