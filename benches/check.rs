//! Checker throughput on a generated 10 MB module of realistic RAPID: declarations, records,
//! routines with motion instructions and inline targets, logic, I/O and comments.
//! Reports MB/s for parsing alone, checking alone and parse + check (target ≥ 30 MB/s).

use std::fmt::Write as _;
use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use rapidvc::rapid::ast::FileId;
use rapidvc::rapid::check::check_program;
use rapidvc::rapid::parser::parse_unit;

/// A deterministic module of about `target_bytes` bytes that checks clean.
fn generate(target_bytes: usize) -> String {
    let mut s = String::with_capacity(target_bytes + 4096);
    s.push_str("MODULE BenchMain\n");
    s.push_str("  ! Generated for the checker benchmark.\n");
    s.push_str(
        "  RECORD partdata\n    string name;\n    num weight;\n    pos offset;\n  ENDRECORD\n",
    );
    s.push_str(
        "  PERS tooldata tGrip := [TRUE,[[0,0,120],[1,0,0,0]],[1.2,[0,0,50],[1,0,0,0],0,0,0]];\n",
    );
    s.push_str("  PERS wobjdata wTable := [FALSE,TRUE,\"\",[[600,0,200],[1,0,0,0]],[[0,0,0],[1,0,0,0]]];\n");
    s.push_str("  VAR partdata part := [\"bolt\", 0.2, [0, 0, 15]];\n");
    s.push_str("  VAR num counter := 0;\n  VAR clock clk;\n");
    let mut i = 0usize;
    while s.len() < target_bytes {
        let x = (i * 37) % 500;
        let y = (i * 53) % 400;
        let _ = write!(
            s,
            "  CONST robtarget p{i} := [[{x},{y},300],[0,0,1,0],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];\n\
             \x20 ! Routine {i}: approach, work and retract.\n\
             \x20 PROC r{i}(num speed, \\switch slow)\n\
             \x20   VAR num k := 0;\n\
             \x20   VAR robtarget t;\n\
             \x20   t := Offs(p{i}, 10, -20, 50);\n\
             \x20   MoveJ t, v1000, z50, tGrip \\WObj:=wTable;\n\
             \x20   MoveL [[{x},{y},250],[0,0,1,0],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]], v200, z10, tGrip \\WObj:=wTable;\n\
             \x20   MoveL p{i}, v100, fine, tGrip \\WObj:=wTable;\n\
             \x20   FOR j FROM 1 TO 3 DO\n\
             \x20     k := k + j * speed / 2;\n\
             \x20   ENDFOR\n\
             \x20   IF Present(slow) AND k > 10 THEN\n\
             \x20     TPWrite \"slow \" + NumToStr(k, 1) \\Num:=counter;\n\
             \x20   ELSEIF counter MOD 2 = 0 THEN\n\
             \x20     SetDO doGrip, 1;\n\
             \x20   ELSE\n\
             \x20     Reset doGrip;\n\
             \x20   ENDIF\n\
             \x20   part.offset.z := part.offset.z + 1;\n\
             \x20   WaitTime 0.1;\n\
             \x20   Incr counter;\n\
             \x20   MoveL RelTool(p{i}, 0, 0, -50 \\Rz:=90), v500, z20, tGrip \\WObj:=wTable;\n\
             \x20 ENDPROC\n"
        );
        i += 1;
    }
    s.push_str(
        "  PROC main()\n    ClkStart clk;\n    r0 100;\n    r1 50 \\slow;\n  ENDPROC\nENDMODULE\n",
    );
    s
}

fn bench(c: &mut Criterion) {
    let text = generate(10 * 1024 * 1024);
    let (unit, parse_diags) = parse_unit(FileId(0), &text);
    assert!(
        parse_diags.is_empty(),
        "generated module must parse: {parse_diags:?}"
    );
    let units = vec![unit];
    let (_, check_diags) = check_program(&units);
    assert!(
        check_diags.is_empty(),
        "generated module must check clean: {check_diags:?}"
    );

    let mut g = c.benchmark_group("check_10MB");
    g.throughput(Throughput::Bytes(text.len() as u64));
    g.sample_size(10);
    g.bench_function("parse", |b| {
        b.iter(|| black_box(parse_unit(FileId(0), black_box(&text))))
    });
    g.bench_function("check", |b| {
        b.iter(|| black_box(check_program(black_box(&units))))
    });
    g.bench_function("parse_and_check", |b| {
        b.iter(|| {
            let (unit, _) = parse_unit(FileId(0), black_box(&text));
            black_box(check_program(std::slice::from_ref(&unit)))
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
