//! Front-end throughput: parse alone and parse + check of a generated 10 MB module of realistic
//! RAPID (declarations with aggregate initialisers, routines with motion instructions and inline
//! targets, logic, comments). Reported as bytes per second.

use std::fmt::Write as _;
use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use rapidvc::rapid::ast::FileId;
use rapidvc::rapid::check::{CheckOptions, check_loaded};
use rapidvc::rapid::parser::{LoadedUnit, parse_unit};
use rapidvc::rapid::source::SourceMap;

const TARGET_BYTES: usize = 10 * 1024 * 1024;

/// A deterministic module of at least `TARGET_BYTES`: blocks of data followed by a routine using them.
fn generate() -> String {
    let mut s = String::with_capacity(TARGET_BYTES + 64 * 1024);
    s.push_str("MODULE Generated\n  ! Generated for the parser benchmark.\n");
    s.push_str("  PERS tooldata tGun := [TRUE, [[12.5, 0, 245.3], [0.92388, 0, 0.382683, 0]], [2.1, [0, 0, 120], [1, 0, 0, 0], 0, 0, 0]];\n");
    s.push_str("  TASK PERS wobjdata wFixture := [FALSE, TRUE, \"\", [[800, -250, 300], [1, 0, 0, 0]], [[0, 0, 0], [1, 0, 0, 0]]];\n");
    s.push_str("  VAR num nCount := 0;\n  VAR num reg{10, 3};\n");
    let mut i = 0u32;
    while s.len() < TARGET_BYTES {
        let x = f64::from(i % 500) * 1.25 + 300.0;
        let y = f64::from(i % 97) * -2.5;
        let z = 150.0 + f64::from(i % 13) * 10.0;
        let _ = writeln!(s, "  ! Targets of cell {i}");
        for k in 0..4 {
            let _ = writeln!(
                s,
                "  CONST robtarget p{i}_{k} := [[{x:.2}, {:.2}, {z:.1}], [0.707107, 0, 0.707107, 0], [0, -1, 0, 1], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];",
                y + f64::from(k) * 15.0
            );
        }
        let _ = writeln!(
            s,
            "  CONST jointtarget j{i} := [[0, -20, 30, 0, 45, {}], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];",
            i % 90
        );
        let _ = writeln!(s, "  LOCAL VAR num nOffs{i} := {};", i % 17);
        let _ = writeln!(s, "\n  PROC Cell{i}(num depth, \\switch slow)");
        let _ = writeln!(s, "    VAR speeddata spd := v500;");
        let _ = writeln!(
            s,
            "    IF Present(slow) THEN\n      spd := v100;\n    ENDIF"
        );
        let _ = writeln!(s, "    MoveAbsJ j{i}, v1000, fine, tGun;");
        let _ = writeln!(
            s,
            "    MoveJ Offs(p{i}_0, 0, 0, 100), spd, z50, tGun \\WObj:=wFixture;"
        );
        for k in 0..4 {
            let _ = writeln!(
                s,
                "    MoveL p{i}_{k}, spd \\V:=350, z10, tGun \\WObj:=wFixture; ! seam point {k}"
            );
        }
        let _ = writeln!(
            s,
            "    MoveL [[{x:.1}, {y:.1}, {:.1}], [0.707107, 0, 0.707107, 0], [0, -1, 0, 1], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]], v200, fine, tGun \\WObj:=wFixture;",
            z + 50.0
        );
        let _ = writeln!(
            s,
            "    FOR r FROM 1 TO 3 DO\n      reg{{r, 1}} := reg{{r, 1}} + depth * nOffs{i} / 2;\n    ENDFOR"
        );
        let _ = writeln!(
            s,
            "    WHILE nCount < 3 AND depth > 0 DO\n      nCount := nCount + 1;\n    ENDWHILE"
        );
        let _ = writeln!(
            s,
            "    TEST nCount MOD 3\n    CASE 0:\n      TPWrite \"Cell {i} done\" \\Num:=nCount;\n    DEFAULT:\n      MoveL RelTool(p{i}_3, 0, 0, -depth), v100, fine, tGun \\WObj:=wFixture;\n    ENDTEST"
        );
        let _ = writeln!(s, "  ENDPROC\n");
        i += 1;
    }
    s.push_str("  PROC main()\n    Cell0 10;\n  ENDPROC\nENDMODULE\n");
    s
}

fn bench(c: &mut Criterion) {
    let text = generate();
    let mut map = SourceMap::new();
    let file = map.add("generated.mod", text.clone());
    assert_eq!(file, FileId(0));
    let (unit, diags) = parse_unit(FileId(0), &text);
    assert!(
        diags.is_empty(),
        "generated module has syntax diagnostics: {:?}",
        &diags[..diags.len().min(3)]
    );
    let loaded = [LoadedUnit {
        file: FileId(0),
        task: None,
        unit,
    }];
    let (_, check_diags) = check_loaded(&map, &loaded, &CheckOptions::default());
    assert!(
        check_diags.iter().all(|d| !d.is_error()),
        "generated module has checker errors: {:?}",
        &check_diags[..check_diags.len().min(3)]
    );

    let mut g = c.benchmark_group("front_end_10MB");
    g.throughput(Throughput::Bytes(text.len() as u64));
    g.sample_size(10);
    g.bench_function("parse", |b| {
        b.iter(|| black_box(parse_unit(FileId(0), black_box(&text))))
    });
    g.bench_function("parse_and_check", |b| {
        b.iter(|| {
            let (unit, _) = parse_unit(FileId(0), black_box(&text));
            let loaded = [LoadedUnit {
                file: FileId(0),
                task: None,
                unit,
            }];
            black_box(check_loaded(&map, &loaded, &CheckOptions::default()))
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
