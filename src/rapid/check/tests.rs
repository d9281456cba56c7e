//! Unit tests of the checker API on parsed and hand-modified syntax trees.

use super::*;
use crate::rapid::ast::{Expr, ExprKind, FileId, Item, StmtKind};
use crate::rapid::parser::parse_unit;

fn parse(text: &str) -> SourceUnit {
    let (unit, diags) = parse_unit(FileId(0), text);
    assert!(diags.is_empty(), "{diags:?}");
    unit
}

const PROGRAM: &str = "MODULE Cell
  RECORD part
    string name;
    pos offset;
  ENDRECORD
  LOCAL VAR part current := [\"bolt\", [0, 0, 5]];
  PERS num count := 0;
  PROC main()
    SetDO doGrip, 1;
    WaitDI diReady, 1;
    count := count + Twice(2);
  ENDPROC
  FUNC num Twice(num x)
    RETURN x * 2;
  ENDFUNC
ENDMODULE
";

#[test]
fn checked_program_exposes_resolved_symbols() {
    let units = vec![parse(PROGRAM)];
    let (program, diags) = check_program(&units);
    assert!(diags.is_empty(), "{diags:?}");
    let task = program.task("t_rob1").expect("default task");
    let part = task.type_named(0, "PART").expect("record type");
    let fields: Vec<&str> = task
        .types
        .fields(part)
        .expect("record")
        .iter()
        .map(|f| f.name.as_str())
        .collect();
    assert_eq!(fields, ["name", "offset"]);
    let twice = task.routine(0, "twice").expect("function");
    assert_eq!(twice.kind, RoutineKind::Func);
    assert_eq!(twice.sig.returns, task.types.lookup("num"));
    match task.lookup(0, "CURRENT") {
        Some(Symbol::Data(id)) => {
            let d = task.data_sym(id).expect("data");
            assert!(d.local);
            assert_eq!(d.ty.id, part);
        }
        other => panic!("unexpected {other:?}"),
    }
    let signals: Vec<(&str, &str)> = task
        .io_signals
        .iter()
        .map(|s| (s.name.as_str(), task.types.name(s.ty)))
        .collect();
    assert_eq!(signals, [("doGrip", "signaldo"), ("diReady", "signaldi")]);
}

#[test]
fn an_assignment_to_a_value_is_reported_on_hand_built_trees() {
    let mut unit =
        parse("MODULE M\n  VAR num n;\n  PROC main()\n    n := 1;\n  ENDPROC\nENDMODULE\n");
    let Item::Routine(r) = &mut unit.modules[0].items[1] else {
        panic!("routine expected");
    };
    let StmtKind::Assign { target, .. } = &mut r.body[0].kind else {
        panic!("assignment expected");
    };
    *target = Expr {
        kind: ExprKind::Num(3.0),
        span: target.span,
    };
    let (_, diags) = check_program(&[unit]);
    let codes: Vec<&str> = diags.iter().map(|d| d.code).collect();
    assert_eq!(codes, ["E0403"]);
}

#[test]
fn checking_is_deterministic() {
    let units = vec![
        parse(PROGRAM),
        parse("MODULE B\n  PROC p()\n    Foo;\n    x := y;\n  ENDPROC\nENDMODULE\n"),
    ];
    let (_, a) = check_program(&units);
    let (_, b) = check_program(&units);
    assert_eq!(a, b);
    assert!(!a.is_empty());
}

#[test]
fn only_listed_packs_are_enabled() {
    let units = [parse(
        "MODULE M\n  VAR socketdev s;\n  PROC main()\n    SocketClose s;\n  ENDPROC\nENDMODULE\n",
    )];
    let tasks = [TaskInput {
        name: "T".into(),
        units: units.iter().collect(),
    }];
    let only = CheckOptions {
        packs: PackPolicy::Only(vec!["SOCKET".into()]),
        ..CheckOptions::default()
    };
    let (program, diags) = check_tasks(&tasks, &only);
    assert!(diags.is_empty(), "{diags:?}");
    assert_eq!(program.tasks[0].packs_used, ["socket"]);
    let none = CheckOptions {
        packs: PackPolicy::Only(Vec::new()),
        ..CheckOptions::default()
    };
    let (_, diags) = check_tasks(&tasks, &none);
    assert!(
        diags.iter().all(|d| d.code == "E0211") && diags.len() == 2,
        "{diags:?}"
    );
}

#[test]
fn every_emitted_code_is_in_the_table() {
    let src = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/src/rapid/check/checker.rs"
    ))
    .expect("checker source");
    for (i, _) in src.match_indices("\"E0").chain(src.match_indices("\"W0")) {
        let code = &src[i + 1..i + 6];
        assert!(
            codes::describe(code).is_some(),
            "{code} is emitted but not in codes::CODES"
        );
    }
}
