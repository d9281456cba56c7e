//! Acceleration-limited position profiles (infinite jerk limit): accelerate, cruise, decelerate.

use crate::candidates::{Candidates, First, Sink};
use crate::poly::{Poly, Roots};
use crate::position3::Problem;
use crate::profile::{EPS_LIMIT, EPS_PV, Profile, Shape};

/// Checks a three-phase constant-acceleration candidate and adds it to `out`.
fn accept(pb: &Problem, t: [f64; 3], acc: [f64; 3], out: &mut impl Sink) -> bool {
    let total = t[0] + t[1] + t[2];
    if !total.is_finite() {
        return false;
    }
    let tol = 1e-12 * total.max(1.0);
    let mut tt = [0.0; 7];
    let mut aa = [0.0; 7];
    for i in 0..3 {
        if !(t[i] >= -tol) {
            return false;
        }
        tt[i] = t[i].max(0.0);
        aa[i] = if tt[i] > 0.0 { acc[i] } else { 0.0 };
        if aa[i] > pb.lim.a_max + EPS_LIMIT || aa[i] < pb.lim.a_min - EPS_LIMIT {
            return false;
        }
    }
    let mut pr = Profile::default();
    pr.set_acc_phases(pb.start, tt, aa, 0.0);
    pr.shape = Shape::Trapezoid;
    if !((pr.p[7] - pb.target.p).abs() <= EPS_PV && (pr.v[7] - pb.target.v).abs() <= EPS_PV) {
        return false;
    }
    for v in &pr.v[1..4] {
        if *v > pb.lim.v_max + EPS_LIMIT || *v < pb.lim.v_min - EPS_LIMIT {
            return false;
        }
    }
    out.offer(pr)
}

/// Step 1: time-optimal candidates for both directions.
pub(crate) fn step1(pb: &Problem, out: &mut Candidates) {
    let (s, f, l) = (pb.start, pb.target, pb.lim);
    let dp = f.p - s.p;
    for (a_up, a_down, v_top) in [(l.a_max, l.a_min, l.v_max), (l.a_min, l.a_max, l.v_min)] {
        // Cruise at the velocity limit.
        let t0 = (v_top - s.v) / a_up;
        let t2 = (f.v - v_top) / a_down;
        let ramps = (v_top * v_top - s.v * s.v) / (2.0 * a_up)
            + (f.v * f.v - v_top * v_top) / (2.0 * a_down);
        accept(pb, [t0, (dp - ramps) / v_top, t2], [a_up, 0.0, a_down], out);
        // Peak velocity below the limit.
        let k = 1.0 / (2.0 * a_up) - 1.0 / (2.0 * a_down);
        let sq = (dp + s.v * s.v / (2.0 * a_up) - f.v * f.v / (2.0 * a_down)) / k;
        if sq >= 0.0 {
            let vp = v_top.signum() * sq.sqrt();
            accept(
                pb,
                [(vp - s.v) / a_up, 0.0, (f.v - vp) / a_down],
                [a_up, 0.0, a_down],
                out,
            );
        }
    }
}

/// Step 2: a profile of exactly `duration`.
pub(crate) fn step2(pb: &Problem, duration: f64) -> Option<Profile> {
    let (s, f, l) = (pb.start, pb.target, pb.lim);
    let dp = f.p - s.p;
    let t = duration;
    let mut out = First::new(duration);
    let vp = Poly::linear(0.0, 1.0);
    let mut roots = Roots::new();
    for a1 in [l.a_max, l.a_min] {
        for a2 in [l.a_max, l.a_min] {
            // Both ramps at the limit, cruise at vp fills the rest.
            let t0 = (vp + (-s.v)) * (1.0 / a1);
            let t2 = (vp * -1.0 + f.v) * (1.0 / a2);
            let t1 = Poly::constant(t) - t0 - t2;
            let pos = (vp + s.v) * t0 * 0.5 + vp * t1 + (vp + f.v) * t2 * 0.5 + (-dp);
            roots.clear();
            pos.roots_in(l.v_min * 1.0000001, l.v_max * 1.0000001, &mut roots);
            for &x in roots.as_slice() {
                if accept(
                    pb,
                    [t0.eval(x), t1.eval(x), t2.eval(x)],
                    [a1, 0.0, a2],
                    &mut out,
                ) {
                    return out.found;
                }
            }
        }
        // One ramp at the limit, the other with reduced acceleration and no cruise.
        for first_reduced in [true, false] {
            let (pos, t_lim) = if first_reduced {
                let t2 = (vp * -1.0 + f.v) * (1.0 / a1);
                let t0 = Poly::constant(t) - t2;
                ((vp + s.v) * t0 * 0.5 + (vp + f.v) * t2 * 0.5 + (-dp), t2)
            } else {
                let t0 = (vp + (-s.v)) * (1.0 / a1);
                let t2 = Poly::constant(t) - t0;
                ((vp + s.v) * t0 * 0.5 + (vp + f.v) * t2 * 0.5 + (-dp), t0)
            };
            roots.clear();
            pos.roots_in(l.v_min * 1.0000001, l.v_max * 1.0000001, &mut roots);
            for &x in roots.as_slice() {
                let tl = t_lim.eval(x);
                let tr = t - tl;
                if !(tr > 0.0) {
                    continue;
                }
                let ok = if first_reduced {
                    accept(pb, [tr, 0.0, tl], [(x - s.v) / tr, 0.0, a1], &mut out)
                } else {
                    accept(pb, [tl, 0.0, tr], [a1, 0.0, (f.v - x) / tr], &mut out)
                };
                if ok {
                    return out.found;
                }
            }
        }
    }
    None
}
