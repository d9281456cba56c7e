//! Velocity-interface profiles: reach a target velocity and acceleration, position free.

use crate::candidates::Candidates;
use crate::poly::{Poly, Roots};
use crate::position3::Problem;
use crate::profile::{EPS_A, EPS_LIMIT, EPS_PV, Limits, Profile, Shape, check_jerk_profile};

fn free_velocity(lim: &Limits) -> Limits {
    Limits {
        v_max: f64::INFINITY,
        v_min: f64::NEG_INFINITY,
        ..*lim
    }
}

/// Step 1 for the jerk-limited velocity interface: up to three phases per direction.
pub(crate) fn step1(pb: &Problem, out: &mut Candidates) {
    let (s, f) = (pb.start, pb.target);
    let lim = free_velocity(&pb.lim);
    let dv = f.v - s.v;
    if !lim.j_max.is_finite() {
        step1_second_order(pb, out);
        return;
    }
    for (j, a_lim) in [(lim.j_max, lim.a_max), (-lim.j_max, lim.a_min)] {
        let sq = j * dv + (s.a * s.a + f.a * f.a) / 2.0;
        if sq < 0.0 {
            continue;
        }
        let mut a1 = j.signum() * sq.sqrt();
        let mut h = 0.0;
        if a1.abs() > a_lim.abs() {
            a1 = a_lim;
            h = (dv - (2.0 * a_lim * a_lim - s.a * s.a - f.a * f.a) / (2.0 * j)) / a_lim;
        }
        let t = [(a1 - s.a) / j, h, (a1 - f.a) / j, 0.0, 0.0, 0.0, 0.0];
        let jerks = [j, 0.0, -j, 0.0, 0.0, 0.0, 0.0];
        if let Some(pr) = check_jerk_profile(s, f, &lim, t, jerks, Shape::Velocity, false) {
            out.push(pr);
        }
    }
}

/// Step 2: a three-phase profile of exactly `duration`; the middle hold's acceleration is free.
pub(crate) fn step2(pb: &Problem, duration: f64) -> Option<Profile> {
    let (s, f) = (pb.start, pb.target);
    let lim = free_velocity(&pb.lim);
    let dv = f.v - s.v;
    if !lim.j_max.is_finite() {
        return step2_second_order(pb, duration);
    }
    let mut roots = Roots::new();
    let x = Poly::linear(0.0, 1.0);
    for j1 in [lim.j_max, -lim.j_max] {
        for j2 in [-j1, j1] {
            // Ramp to a1 with j1, hold a1, ramp to af with j2; the hold takes the remaining time.
            let t0 = (x + (-s.a)) * (1.0 / j1);
            let t2 = (x * -1.0 + f.a) * (1.0 / j2);
            let hold = Poly::constant(duration) - t0 - t2;
            let q = (x * x + (-s.a * s.a)) * (1.0 / (2.0 * j1))
                + x * hold
                + (x * x * -1.0 + f.a * f.a) * (1.0 / (2.0 * j2))
                + (-dv);
            roots.clear();
            q.roots_in(
                lim.a_min * 1.0000001 - 1e-9,
                lim.a_max * 1.0000001 + 1e-9,
                &mut roots,
            );
            for &a1 in roots.as_slice() {
                let t = [t0.eval(a1), hold.eval(a1), t2.eval(a1), 0.0, 0.0, 0.0, 0.0];
                let jerks = [j1, 0.0, j2, 0.0, 0.0, 0.0, 0.0];
                if let Some(pr) = check_jerk_profile(s, f, &lim, t, jerks, Shape::Velocity, false) {
                    return Some(pr);
                }
            }
        }
    }
    None
}

fn step1_second_order(pb: &Problem, out: &mut Candidates) {
    let dv = pb.target.v - pb.start.v;
    let a = if dv >= 0.0 {
        pb.lim.a_max
    } else {
        pb.lim.a_min
    };
    let t = if dv == 0.0 { 0.0 } else { dv / a };
    if let Some(pr) = constant_acceleration(pb, t, a) {
        out.push(pr);
    }
}

fn step2_second_order(pb: &Problem, duration: f64) -> Option<Profile> {
    let dv = pb.target.v - pb.start.v;
    if duration <= 0.0 {
        return if dv == 0.0 {
            constant_acceleration(pb, 0.0, 0.0)
        } else {
            None
        };
    }
    let a = dv / duration;
    if a > pb.lim.a_max + EPS_LIMIT || a < pb.lim.a_min - EPS_LIMIT {
        return None;
    }
    constant_acceleration(pb, duration, a)
}

fn constant_acceleration(pb: &Problem, t: f64, a: f64) -> Option<Profile> {
    let mut pr = Profile::default();
    let mut tt = [0.0; 7];
    let mut aa = [0.0; 7];
    tt[0] = t;
    aa[0] = a;
    pr.set_acc_phases(pb.start, tt, aa, 0.0);
    pr.shape = Shape::Velocity;
    let ok = (pr.v[7] - pb.target.v).abs() <= EPS_PV && pb.target.a.abs() <= EPS_A;
    ok.then_some(pr)
}
