//! Vector geometry, mirroring and the `dnum` arithmetic: `CrossProd`, `Distance`, `MirPos`, and
//! `SinDnum` ... `TruncDnum`, `GInputDnum`, `GOutputDnum`.
//!
//! Semantics from the ABB "Technical reference manual - RAPID Instructions, Functions and Data
//! types" (entries named at each routine). The `dnum` functions compute as their `num`
//! counterparts do, in f64 without the rounding to f32, and give the same errors.

use super::bi::{arg, m_num, opt_num, rec3, robtarget_pose, set_robtarget_pose, signal};
use super::interp::{Machine, R};
use super::ir::BArg;
use super::rapid_pose as rp;
use super::value::Value;
use crate::controller::signals::SignalKind;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Mt {
    CrossProd,
    Distance,
    MirPos,
    SinDnum,
    CosDnum,
    TanDnum,
    ASinDnum,
    ACosDnum,
    ATanDnum,
    ATan2Dnum,
    PowDnum,
    SqrtDnum,
    RoundDnum,
    TruncDnum,
    GInputDnum,
    GOutputDnum,
}

/// The signatures, in the form of `builtins::TABLE`.
pub const TABLE: &[(Mt, &str)] = &[
    (Mt::CrossProd, "pos CrossProd(pos Vector1, pos Vector2)"),
    (Mt::Distance, "num Distance(pos Point1, pos Point2)"),
    (
        Mt::MirPos,
        "robtarget MirPos(robtarget Point, wobjdata MirPlane, \\wobjdata WObj, \\switch MirY)",
    ),
    (Mt::SinDnum, "dnum SinDnum(dnum Angle)"),
    (Mt::CosDnum, "dnum CosDnum(dnum Angle)"),
    (Mt::TanDnum, "dnum TanDnum(dnum Angle)"),
    (Mt::ASinDnum, "dnum ASinDnum(dnum Value)"),
    (Mt::ACosDnum, "dnum ACosDnum(dnum Value)"),
    (Mt::ATanDnum, "dnum ATanDnum(dnum Value)"),
    (Mt::ATan2Dnum, "dnum ATan2Dnum(dnum Y, dnum X)"),
    (Mt::PowDnum, "dnum PowDnum(dnum Base, dnum Exponent)"),
    (Mt::SqrtDnum, "dnum SqrtDnum(dnum Value)"),
    (Mt::RoundDnum, "dnum RoundDnum(dnum Val, \\num Dec)"),
    (Mt::TruncDnum, "dnum TruncDnum(dnum Val, \\num Dec)"),
    (Mt::GInputDnum, "dnum GInputDnum(signalgi Signal)"),
    (Mt::GOutputDnum, "dnum GOutputDnum(signalgo Signal)"),
];

pub(crate) fn call(m: &mut Machine<'_, '_>, f: Mt, a: &[BArg]) -> R<Option<Value>> {
    let dnum = |x: f64| Some(Value::Dnum(x));
    Ok(match f {
        // CrossProd: the vector product Vector1 x Vector2.
        Mt::CrossProd => {
            let (u, v) = (rec3(m, a, 0)?, rec3(m, a, 1)?);
            Some(Value::num_record(&[
                u[1] * v[2] - u[2] * v[1],
                u[2] * v[0] - u[0] * v[2],
                u[0] * v[1] - u[1] * v[0],
            ]))
        }
        // Distance: the length of the straight line between two points (mm).
        Mt::Distance => {
            let (p, q) = (rec3(m, a, 0)?, rec3(m, a, 1)?);
            let d = (0..3).map(|i| (p[i] - q[i]).powi(2)).sum::<f64>().sqrt();
            Some(Value::Num(d as f32))
        }
        Mt::MirPos => Some(mir_pos(m, a)?),
        Mt::SinDnum => dnum(m_num(m, a, 0)?.to_radians().sin()),
        Mt::CosDnum => dnum(m_num(m, a, 0)?.to_radians().cos()),
        Mt::TanDnum => dnum(m_num(m, a, 0)?.to_radians().tan()),
        Mt::ASinDnum | Mt::ACosDnum => {
            let x = m_num(m, a, 0)?;
            if !(-1.0..=1.0).contains(&x) {
                return Err(m.rerr("ERR_ARGVALERR", format!("{f:?} of {x} is outside -1 to 1")));
            }
            dnum(
                if f == Mt::ASinDnum {
                    x.asin()
                } else {
                    x.acos()
                }
                .to_degrees(),
            )
        }
        Mt::ATanDnum => dnum(m_num(m, a, 0)?.atan().to_degrees()),
        Mt::ATan2Dnum => dnum(m_num(m, a, 0)?.atan2(m_num(m, a, 1)?).to_degrees()),
        Mt::PowDnum => {
            let (x, y) = (m_num(m, a, 0)?, m_num(m, a, 1)?);
            dnum(pow(m, x, y, "PowDnum")?)
        }
        Mt::SqrtDnum => {
            let x = m_num(m, a, 0)?;
            dnum(sqrt(m, x, "SqrtDnum")?)
        }
        Mt::RoundDnum | Mt::TruncDnum => {
            let x = m_num(m, a, 0)?;
            let dec = opt_num(m, a, 1)?;
            dnum(round_dec(m, x, dec, f == Mt::TruncDnum)?)
        }
        // GInputDnum/GOutputDnum: the group's value as a dnum, exact for groups of up to 32
        // signals (a num is exact only to 23 bits).
        Mt::GInputDnum | Mt::GOutputDnum => {
            let kind = if f == Mt::GInputDnum {
                SignalKind::Gi
            } else {
                SignalKind::Go
            };
            let s = signal(m, a, 0, &[kind])?;
            dnum(m.ctl.signals.get(s).map_or(0.0, |x| x.value))
        }
    })
}

/// `Sqrt`, `SqrtDnum`: a negative value is ERR_ARGVALERR.
pub(super) fn sqrt(m: &Machine<'_, '_>, x: f64, name: &str) -> R<f64> {
    if x < 0.0 {
        return Err(m.rerr(
            "ERR_ARGVALERR",
            format!("{name} of the negative number {x}"),
        ));
    }
    Ok(x.sqrt())
}

/// `Pow`, `PowDnum`: a result that is not a real number is ERR_ARGVALERR.
pub(super) fn pow(m: &Machine<'_, '_>, x: f64, y: f64, name: &str) -> R<f64> {
    let r = x.powf(y);
    if !r.is_finite() {
        return Err(m.rerr(
            "ERR_ARGVALERR",
            format!("{name}({x}, {y}) has no real value"),
        ));
    }
    Ok(r)
}

/// `Round`, `Trunc` and their `dnum` forms: `\Dec` decimals, an integer 0 to 15 (none: 0).
pub(super) fn round_dec(m: &Machine<'_, '_>, x: f64, dec: Option<f64>, trunc: bool) -> R<f64> {
    let dec = dec.unwrap_or(0.0);
    if dec.fract() != 0.0 || !(0.0..=15.0).contains(&dec) {
        return Err(m.rerr(
            "ERR_ARGVALERR",
            format!("\\Dec must be an integer 0 to 15, got {dec}"),
        ));
    }
    let s = 10f64.powi(dec as i32);
    Ok(if trunc {
        (x * s).trunc() / s
    } else {
        (x * s).round() / s
    })
}

/// A work object's object frame in the world: `uframe * oframe` (fields 3 and 4 of wobjdata).
fn wobj_frame(m: &Machine<'_, '_>, w: &Value) -> R<rp::PoseNums> {
    let part = |i: usize| {
        let p = w.child(i)?;
        Some((
            p.child(0)?.num_fields::<3>()?,
            p.child(1)?.num_fields::<4>()?,
        ))
    };
    let (Some(u), Some(o)) = (part(3), part(4)) else {
        return Err(m.type_bug("wobjdata", w));
    };
    rp::pose_mult(u, o).ok_or_else(|| {
        m.rerr(
            "ERR_ARGVALERR",
            "the work object's frames have orientations that are not valid quaternions",
        )
    })
}

/// `MirPos(Point, MirPlane [\WObj] [\MirY])`: the position mirrored in the xy-plane of
/// MirPlane's object frame (itself in its user frame, in the world). Point is in the work object
/// `\WObj`, or in the world without it, and the result is in the same frame. The tool frame's x
/// and z axes are mirrored, or with `\MirY` its y and z axes; the third axis follows so that the
/// frame stays right-handed (ABB manual, MirPos, arguments MirPlane, WObj and MirY).
/// Decision: the configuration and the external axes of Point are kept as they are.
fn mir_pos(m: &mut Machine<'_, '_>, a: &[BArg]) -> R<Value> {
    let mut point = arg(m, a, 0)?.unwrap_or(Value::Unit);
    let pose = robtarget_pose(m, &point)?;
    let plane = arg(m, a, 1)?.unwrap_or(Value::Unit);
    let plane = wobj_frame(m, &plane)?;
    let wobj = match arg(m, a, 2)? {
        Some(w) => wobj_frame(m, &w)?,
        None => ([0.0; 3], [1.0, 0.0, 0.0, 0.0]),
    };
    let mir_y = a.get(3).is_some_and(|x| m.arg_given(x));
    let Some(mirrored) = rp::mirror(plane, wobj, pose, mir_y) else {
        return Err(m.rerr(
            "ERR_ARGVALERR",
            "MirPos: an orientation is not a valid quaternion",
        ));
    };
    set_robtarget_pose(&mut point, mirrored);
    Ok(point)
}
