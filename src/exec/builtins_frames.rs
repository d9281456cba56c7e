//! Frames defined from measured positions: `DefFrame`, `DefDFrame`, `DefAccFrame`, the tool
//! calibrations `MToolTCPCalib` and `MToolRotCalib` (robot-held tools) and `SToolTCPCalib` and
//! `SToolRotCalib` (stationary tools).
//!
//! Semantics from the ABB "Technical reference manual - RAPID Instructions, Functions and Data
//! types" (entries named at each routine); the geometry is `kinematics::frame_fit`. The frame
//! functions only need the positions they are given; the calibrations take joint positions, so
//! they ask the motion port, which knows the robot, for the flange poses.

use nalgebra::Vector3;

use super::bi::{arg, m_num, motion_call, place};
use super::interp::{Machine, R};
use super::ir::BArg;
use super::value::Value;
use crate::controller::MotionArg;
use crate::kinematics::Pose;
use crate::kinematics::frame_fit::{self, FrameFitError, FrameOrigin};
use crate::kinematics::rotation::quat_to_wxyz;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum F {
    DefFrame,
    DefDFrame,
    DefAccFrame,
    MToolTCPCalib,
    MToolRotCalib,
    SToolTCPCalib,
    SToolRotCalib,
}

/// The signatures, in the form of `builtins::TABLE`.
pub const TABLE: &[(F, &str)] = &[
    (
        F::DefFrame,
        "pose DefFrame(robtarget NewP1, robtarget NewP2, robtarget NewP3, \\num Origin)",
    ),
    (
        F::DefDFrame,
        "pose DefDFrame(robtarget OldP1, robtarget OldP2, robtarget OldP3, robtarget NewP1, robtarget NewP2, robtarget NewP3)",
    ),
    (
        F::DefAccFrame,
        "pose DefAccFrame(anytype TargetListOne, anytype TargetListTwo, num TargetsInList, INOUT num MaxErr, INOUT num MeanErr)",
    ),
    (
        F::MToolTCPCalib,
        "PROC MToolTCPCalib(jointtarget Pos1, jointtarget Pos2, jointtarget Pos3, jointtarget Pos4, INOUT tooldata Tool, INOUT num MaxErr, INOUT num MeanErr)",
    ),
    (
        F::MToolRotCalib,
        "PROC MToolRotCalib(jointtarget RefTip, jointtarget ZPos, \\jointtarget XPos, INOUT tooldata Tool)",
    ),
    (
        F::SToolTCPCalib,
        "PROC SToolTCPCalib(robtarget Pos1, robtarget Pos2, robtarget Pos3, robtarget Pos4, INOUT tooldata Tool, INOUT num MaxErr, INOUT num MeanErr)",
    ),
    (
        F::SToolRotCalib,
        "PROC SToolRotCalib(robtarget RefTip, robtarget ZPos, robtarget XPos, INOUT tooldata Tool)",
    ),
];

/// Decision: positions that define a frame must lie at least this far apart (and the third this
/// far from the line through the first two); the manuals only say such positions give ERR_FRAME.
const MIN_SPACING_MM: f64 = 0.1;

pub(crate) fn call(m: &mut Machine<'_, '_>, f: F, a: &[BArg]) -> R<Option<Value>> {
    Ok(match f {
        // DefFrame: x from NewP1 towards NewP2, NewP3 in the xy plane on the positive y side.
        // `\Origin` 1 (or omitted, or any other value) puts the origin in NewP1, 2 in NewP2, 3 on
        // the line through NewP1 and NewP2 where NewP3 lies on the y axis.
        F::DefFrame => {
            let p = [point(m, a, 0)?, point(m, a, 1)?, point(m, a, 2)?];
            let origin = match arg(m, a, 3)?.and_then(|v| v.as_f64()) {
                Some(2.0) => FrameOrigin::Second,
                Some(3.0) => FrameOrigin::Foot,
                _ => FrameOrigin::First,
            };
            let pose = frame_fit::frame_from_points(p, origin, MIN_SPACING_MM)
                .map_err(|e| frame_error(m, "DefFrame", &e))?;
            Some(mm_pose(&pose))
        }
        // DefDFrame: the displacement frame that moves the three old positions onto the new
        // ones, for `PDispSet`.
        F::DefDFrame => {
            let old = [point(m, a, 0)?, point(m, a, 1)?, point(m, a, 2)?];
            let new = [point(m, a, 3)?, point(m, a, 4)?, point(m, a, 5)?];
            let pose = frame_fit::displacement_from_triples(old, new, MIN_SPACING_MM)
                .map_err(|e| frame_error(m, "DefDFrame", &e))?;
            Some(mm_pose(&pose))
        }
        // DefAccFrame: the best-fit frame from the first TargetsInList positions of list one to
        // those of list two, with the largest and mean distance (mm) of a fitted position.
        F::DefAccFrame => {
            let n = m_num(m, a, 2)?;
            let one = arg(m, a, 0)?.unwrap_or(Value::Unit);
            let two = arg(m, a, 1)?.unwrap_or(Value::Unit);
            let one = target_list(m, &one, n, "TargetListOne")?;
            let two = target_list(m, &two, n, "TargetListTwo")?;
            let fit =
                frame_fit::fit_rigid(&one, &two).map_err(|e| frame_error(m, "DefAccFrame", &e))?;
            store_num(m, a, 3, fit.max_error)?;
            store_num(m, a, 4, fit.mean_error)?;
            Some(mm_pose(&fit.pose))
        }
        // MToolTCPCalib: the TCP of a robot-held tool from four joint positions where it touched
        // one fixed point; only `tframe.trans` changes, with the largest and mean distance (mm)
        // of the four tool points from the fitted point.
        F::MToolTCPCalib => {
            let args = joint_args(m, a, &[0, 1, 2, 3], None)?;
            let r = motion_call(m, "MToolTCPCalib", &args, true, false)?;
            let fields = r.as_ref().and_then(Value::fields).unwrap_or(&[]);
            let (Some(tcp), Some(max), Some(mean)) = (
                fields.first().cloned(),
                fields.get(1).and_then(Value::as_f64),
                fields.get(2).and_then(Value::as_f64),
            ) else {
                return Err(m.rerr("ERR_ARGVALERR", "MToolTCPCalib: no result"));
            };
            set_tframe(m, a, 4, 0, tcp)?;
            store_num(m, a, 5, max)?;
            store_num(m, a, 6, mean)?;
            None
        }
        // MToolRotCalib: the tool's orientation from a joint position at a reference tip and
        // one with the tip on the tool's positive z axis (and optionally one on its positive x
        // axis), with the TCP `tframe.trans` already calibrated; only `tframe.rot` changes.
        F::MToolRotCalib => {
            let args = joint_args(m, a, &[0, 1], Some((2, 3)))?;
            let r = motion_call(m, "MToolRotCalib", &args, true, false)?;
            let Some(rot) = r else {
                return Err(m.rerr("ERR_ARGVALERR", "MToolRotCalib: no result"));
            };
            set_tframe(m, a, 3, 1, rot)?;
            None
        }
        // SToolTCPCalib: the TCP of a stationary tool (its `tframe.trans`, in the world frame)
        // from four robtargets of a calibrated pointing tool whose TCP touched it from four
        // orientations; the largest and mean distance (mm) of the four from the result.
        // Decision: the robtargets are positions in the world frame (`wobj0`), as the manual's
        // example records them, and the TCP is their mean (the least-squares point).
        F::SToolTCPCalib => {
            let p = [
                point(m, a, 0)?,
                point(m, a, 1)?,
                point(m, a, 2)?,
                point(m, a, 3)?,
            ];
            let fit = frame_fit::point_from_touches(&p)
                .map_err(|e| calib_error(m, "SToolTCPCalib", &e))?;
            let tcp = Pose::new(fit.point, nalgebra::UnitQuaternion::identity());
            let [trans, _] = pose_parts(&tcp);
            set_tframe(m, a, 4, 0, trans)?;
            store_num(m, a, 5, fit.max_error)?;
            store_num(m, a, 6, fit.mean_error)?;
            None
        }
        // SToolRotCalib: TCP and orientation of a stationary tool: the TCP at RefTip, the tool's
        // z axis towards ZPos and its x axis towards XPos (the pointing tool's TCP at the
        // three points, in the world frame as for SToolTCPCalib); both parts of `tframe` change.
        F::SToolRotCalib => {
            let p = [point(m, a, 0)?, point(m, a, 1)?, point(m, a, 2)?];
            let frame = frame_fit::frame_from_z_and_x(p[0], p[1], p[2], MIN_SPACING_MM)
                .map_err(|e| calib_error(m, "SToolRotCalib", &e))?;
            let [trans, rot] = pose_parts(&frame);
            set_tframe(m, a, 3, 0, trans)?;
            set_tframe(m, a, 3, 1, rot)?;
            None
        }
    })
}

/// Keeps `C_PROGDISP` equal to the motion port's active program displacement after `PDispOn`,
/// `PDispSet` and `PDispOff`. Decision: `C_PROGDISP` is read-only to the program (the checker
/// refuses an assignment); the displacement changes through those instructions only.
pub(crate) fn progdisp_changed(m: &mut Machine<'_, '_>) -> R<()> {
    let prog = m.prog;
    let Some(slot) = prog
        .globals
        .iter()
        .position(|g| g.name.eq_ignore_ascii_case("C_PROGDISP"))
    else {
        return Ok(());
    };
    if let Some(v) = motion_call(m, "C_PROGDISP", &[], true, false)? {
        m.mem[slot] = v;
    }
    Ok(())
}

/// Decision: positions that cannot calibrate a tool are ERR_ARGVALERR, as for the robot-held
/// tools (the manuals name no error for them).
fn calib_error(m: &Machine<'_, '_>, name: &str, e: &FrameFitError) -> super::interp::Unwinding {
    m.rerr("ERR_ARGVALERR", format!("{name}: {e}"))
}

/// The position (mm) of the robtarget argument `i`.
fn point(m: &mut Machine<'_, '_>, a: &[BArg], i: usize) -> R<Vector3<f64>> {
    let v = arg(m, a, i)?.unwrap_or(Value::Unit);
    match v.child(0).and_then(|t| t.num_fields::<3>()) {
        Some(p) => Ok(Vector3::from(p)),
        None => Err(m.type_bug("robtarget", &v)),
    }
}

/// The positions of the first `n` robtargets of an array argument.
fn target_list(m: &Machine<'_, '_>, v: &Value, n: f64, what: &str) -> R<Vec<Vector3<f64>>> {
    let Value::Array(list) = v else {
        return Err(m.type_bug("robtarget array", v));
    };
    if n.fract() != 0.0 || n < 3.0 || n > list.elems.len() as f64 {
        return Err(m.rerr(
            "ERR_ARGVALERR",
            format!(
                "DefAccFrame TargetsInList must be an integer from 3 to the {} elements of {what}, got {n}",
                list.elems.len()
            ),
        ));
    }
    list.elems[..n as usize]
        .iter()
        .map(|t| {
            t.child(0)
                .and_then(|p| p.num_fields::<3>())
                .map(Vector3::from)
                .ok_or_else(|| m.type_bug("robtarget", t))
        })
        .collect()
}

/// The `pos` and `orient` of a pose whose translation is in mm.
fn pose_parts(p: &Pose) -> [Value; 2] {
    let t = p.translation;
    [
        Value::num_record(&[t.x, t.y, t.z]),
        Value::num_record(&quat_to_wxyz(&p.rotation)),
    ]
}

/// A pose whose translation is in mm, as a `pose` value.
fn mm_pose(p: &Pose) -> Value {
    Value::Record(Box::new(pose_parts(p)))
}

fn frame_error(m: &Machine<'_, '_>, name: &str, e: &FrameFitError) -> super::interp::Unwinding {
    m.rerr(
        "ERR_FRAME",
        format!("{name}: the positions define no frame: {e}"),
    )
}

/// Writes a num through the INOUT argument `i`.
fn store_num(m: &mut Machine<'_, '_>, a: &[BArg], i: usize, x: f64) -> R<()> {
    let p = place(m, a, i)?;
    m.store(&p, Value::Num(x as f32));
    Ok(())
}

/// The jointtarget arguments at `required` (and the optional one at `(index, after)`) for the
/// motion port, with the tool argument last.
fn joint_args(
    m: &mut Machine<'_, '_>,
    a: &[BArg],
    required: &[usize],
    optional: Option<(usize, usize)>,
) -> R<Vec<MotionArg>> {
    let mut out = Vec::new();
    for &i in required {
        out.push(MotionArg {
            name: None,
            value: arg(m, a, i)?.unwrap_or(Value::Unit),
        });
    }
    let tool_index = match optional {
        Some((i, tool)) => {
            if let Some(v) = arg(m, a, i)? {
                out.push(MotionArg {
                    name: Some("XPos".into()),
                    value: v,
                });
            }
            tool
        }
        None => required.len(),
    };
    out.push(MotionArg {
        name: Some("Tool".into()),
        value: arg(m, a, tool_index)?.unwrap_or(Value::Unit),
    });
    Ok(out)
}

/// Replaces `tframe.trans` (`part` 0) or `tframe.rot` (`part` 1) of the tooldata argument `i`.
fn set_tframe(m: &mut Machine<'_, '_>, a: &[BArg], i: usize, part: usize, v: Value) -> R<()> {
    let mut tool = arg(m, a, i)?.unwrap_or(Value::Unit);
    let Some(slot) = tool.child_mut(1).and_then(|f| f.child_mut(part)) else {
        return Err(m.type_bug("tooldata", &tool));
    };
    *slot = v;
    let p = place(m, a, i)?;
    m.store(&p, tool);
    Ok(())
}
