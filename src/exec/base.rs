//! The BASE module: predefined record types, aliases and data, written in RAPID and loaded before
//! the program's modules, as the controller's own system modules are.
//!
//! Values follow `shared/rapid-reference.md` (speeddata, zonedata, tool0, wobj0, load0).
//! `vmax` uses 10000 mm/s as v_tcp until a robot model supplies its own maximum speed.
//! `byte`, `errnum`, `intnum`, `tpnum` and the world-zone types are aliases of `num` here.

use super::error::ERRNOS;

const BASE_TYPES: &str = r#"
RECORD pos
    num x; num y; num z;
ENDRECORD
RECORD orient
    num q1; num q2; num q3; num q4;
ENDRECORD
RECORD pose
    pos trans; orient rot;
ENDRECORD
RECORD confdata
    num cf1; num cf4; num cf6; num cfx;
ENDRECORD
RECORD robjoint
    num rax_1; num rax_2; num rax_3; num rax_4; num rax_5; num rax_6;
ENDRECORD
RECORD extjoint
    num eax_a; num eax_b; num eax_c; num eax_d; num eax_e; num eax_f;
ENDRECORD
RECORD robtarget
    pos trans; orient rot; confdata robconf; extjoint extax;
ENDRECORD
RECORD jointtarget
    robjoint robax; extjoint extax;
ENDRECORD
RECORD speeddata
    num v_tcp; num v_ori; num v_leax; num v_reax;
ENDRECORD
RECORD zonedata
    bool finep; num pzone_tcp; num pzone_ori; num pzone_eax; num zone_ori; num zone_leax; num zone_reax;
ENDRECORD
RECORD loaddata
    num mass; pos cog; orient aom; num ix; num iy; num iz;
ENDRECORD
RECORD tooldata
    bool robhold; pose tframe; loaddata tload;
ENDRECORD
RECORD wobjdata
    bool robhold; bool ufprog; string ufmec; pose uframe; pose oframe;
ENDRECORD
ALIAS num errnum;
ALIAS num intnum;
ALIAS num byte;
ALIAS num tpnum;
ALIAS num shapedata;
ALIAS num wzstationary;
ALIAS num wztemporary;
"#;

const BASE_DATA: &str = r#"
CONST num pi := 3.14159265358979;
CONST string stEmpty := "";
PERS tooldata tool0 := [TRUE, [[0,0,0],[1,0,0,0]], [0.001, [0,0,0.001], [1,0,0,0], 0, 0, 0]];
PERS wobjdata wobj0 := [FALSE, TRUE, "", [[0,0,0],[1,0,0,0]], [[0,0,0],[1,0,0,0]]];
PERS loaddata load0 := [0.001, [0,0,0.001], [1,0,0,0], 0, 0, 0];
CONST zonedata fine := [TRUE, 0, 0, 0, 0, 0, 0];
CONST zonedata z0 := [FALSE, 0.3, 0.3, 0.3, 0.03, 0.3, 0.03];
CONST zonedata z1 := [FALSE, 1, 1, 1, 0.1, 1, 0.1];
CONST zonedata z5 := [FALSE, 5, 8, 8, 0.8, 8, 0.8];
CONST zonedata z10 := [FALSE, 10, 15, 15, 1.5, 15, 1.5];
CONST zonedata z15 := [FALSE, 15, 23, 23, 2.3, 23, 2.3];
CONST zonedata z20 := [FALSE, 20, 30, 30, 3.0, 30, 3.0];
CONST zonedata z30 := [FALSE, 30, 45, 45, 4.5, 45, 4.5];
CONST zonedata z40 := [FALSE, 40, 60, 60, 6.0, 60, 6.0];
CONST zonedata z50 := [FALSE, 50, 75, 75, 7.5, 75, 7.5];
CONST zonedata z60 := [FALSE, 60, 90, 90, 9.0, 90, 9.0];
CONST zonedata z80 := [FALSE, 80, 120, 120, 12, 120, 12];
CONST zonedata z100 := [FALSE, 100, 150, 150, 15, 150, 15];
CONST zonedata z150 := [FALSE, 150, 225, 225, 23, 225, 23];
CONST zonedata z200 := [FALSE, 200, 300, 300, 30, 300, 30];
CONST speeddata vmax := [10000, 500, 5000, 1000];
"#;

const SPEEDS: &[u32] = &[
    5, 10, 20, 30, 40, 50, 60, 80, 100, 150, 200, 300, 400, 500, 600, 800, 1000, 1500, 2000, 2500,
    3000, 4000, 5000, 6000, 7000,
];

/// The predefined TP function-key answers and wait results, as `num` constants.
const BASE_NUMS: &[(&str, i32)] = &[("FK1", 1), ("FK2", 2), ("FK3", 3), ("FK4", 4), ("FK5", 5)];

/// The full text of the BASE module.
pub fn base_module_source() -> String {
    let mut s = String::from("MODULE BASE(SYSMODULE)\n");
    s.push_str(BASE_TYPES);
    s.push_str(BASE_DATA);
    for v in SPEEDS {
        s.push_str(&format!(
            "CONST speeddata v{v} := [{v}, 500, 5000, 1000];\n"
        ));
    }
    for (name, no, _) in ERRNOS {
        s.push_str(&format!("CONST errnum {name} := {no};\n"));
    }
    for (name, v) in BASE_NUMS {
        s.push_str(&format!("CONST tpnum {name} := {v};\n"));
    }
    // ERRNO is written by the interpreter before an ERROR handler runs.
    s.push_str("VAR errnum ERRNO := 0;\n");
    s.push_str("ENDMODULE\n");
    s
}
