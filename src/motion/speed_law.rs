//! The path parameter of a Cartesian move under a speed limit that varies along the path.
//!
//! Where a joint would exceed its limits only on part of a line or circle (a line passing near the
//! base axis, a stretch near a wrist singularity), only that stretch is slowed down. The path
//! parameter `u ∈ [0, 1]` is split into stretches with a constant speed limit each. A forward and a
//! backward pass over the stretch boundaries find the highest boundary speeds that the jerk-limited
//! acceleration can reach and leave within each stretch; every stretch is then one time-optimal
//! 1-DoF profile of `otg` from its entry speed to its exit speed, and the pieces join at matching
//! position, velocity and zero acceleration.

use otg::{DofLimits, DofState, Profile};

use super::MotionError;

/// A stretch of the path parameter with its speed, acceleration and jerk limits (per second).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Stretch {
    pub from_u: f64,
    pub to_u: f64,
    pub v_max: f64,
    pub a_max: f64,
    pub j_max: f64,
}

/// Groups per-interval speed limits (`levels[k]` on `[k·h, (k+1)·h]`, none above `v_top`) into
/// stretches: each limit is rounded down to the ladder `v_top · step^n` (`0 < step < 1`) and
/// neighbouring intervals on the same rung form one stretch, so a slow interval never lowers a
/// long fast stretch by more than one rung. Acceleration and jerk limits are left infinite.
pub(crate) fn stretches(levels: &[f64], v_top: f64, step: f64) -> Vec<Stretch> {
    let n = levels.len().max(1);
    let h = 1.0 / n as f64;
    let rung = |v: f64| {
        if v >= v_top {
            0
        } else {
            ((v / v_top).ln() / step.ln() - 1e-12).ceil().max(0.0) as i32
        }
    };
    let mut out: Vec<Stretch> = Vec::new();
    let mut last_rung = -1;
    for (k, &v) in levels.iter().enumerate() {
        let to_u = if k + 1 == n { 1.0 } else { (k + 1) as f64 * h };
        let r = rung(v);
        match out.last_mut() {
            Some(last) if r == last_rung => last.to_u = to_u,
            _ => {
                out.push(Stretch {
                    from_u: k as f64 * h,
                    to_u,
                    v_max: (v_top * step.powi(r)).min(v),
                    a_max: f64::INFINITY,
                    j_max: f64::INFINITY,
                });
                last_rung = r;
            }
        }
    }
    out
}

/// The distance a jerk-limited change of speed from `v1` to `v2` covers, from and to zero
/// acceleration: the profile is symmetric, so the mean speed is `(v1 + v2) / 2`.
fn change_distance(v1: f64, v2: f64, a: f64, j: f64) -> f64 {
    let dv = (v2 - v1).abs();
    let t = if dv * j >= a * a {
        dv / a + a / j
    } else {
        2.0 * (dv / j).sqrt()
    };
    0.5 * (v1 + v2) * t
}

/// The highest speed up to `v_max` reachable from `v0` within `length`.
fn reachable(v0: f64, length: f64, v_max: f64, a: f64, j: f64) -> f64 {
    // A little room keeps the profiles away from the edge where they would have to overshoot.
    let budget = 0.999 * length;
    if change_distance(v0, v_max, a, j) <= budget {
        return v_max;
    }
    let (mut lo, mut hi) = (v0.min(v_max), v_max);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if change_distance(v0, mid, a, j) <= budget {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

#[derive(Debug, Clone)]
struct Piece {
    t0_s: f64,
    from_u: f64,
    to_u: f64,
    profile: Profile,
}

/// A path-parameter profile made of jerk-limited pieces.
#[derive(Debug, Clone)]
pub(crate) struct PathProfile {
    pieces: Vec<Piece>,
    duration_s: f64,
}

impl PathProfile {
    /// A single time-optimal profile from rest at `u = 0` to rest at `u = 1`, or one of `time_s`.
    /// The limits go to `otg` as they are: it solves every problem in units of its own size, so
    /// very short paths (limits many orders of magnitude above the unit distance) stay well
    /// conditioned.
    pub fn single(v: f64, a: f64, j: f64, time_s: Option<f64>) -> Result<PathProfile, MotionError> {
        PathProfile::single_asymmetric(v, a, a, j, time_s)
    }

    /// As [`PathProfile::single`], with the speed rising at most at `a_up` and falling at most
    /// at `a_down` (`PathAccLim`).
    pub fn single_asymmetric(
        v: f64,
        a_up: f64,
        a_down: f64,
        j: f64,
        time_s: Option<f64>,
    ) -> Result<PathProfile, MotionError> {
        let limits = DofLimits {
            min_acceleration: -a_down,
            ..DofLimits::symmetric(v, a_up, j)
        };
        let profile = match time_s {
            Some(t) => otg::with_duration(DofState::at(0.0), DofState::at(1.0), limits, t)?,
            None => otg::time_optimal(DofState::at(0.0), DofState::at(1.0), limits)?,
        };
        let duration_s = profile.duration();
        Ok(PathProfile {
            pieces: vec![Piece {
                t0_s: 0.0,
                from_u: 0.0,
                to_u: 1.0,
                profile,
            }],
            duration_s,
        })
    }

    /// The time-optimal profile through `stretches` (from rest to rest), each with its own limits.
    pub fn through(stretches: &[Stretch]) -> Result<PathProfile, MotionError> {
        let m = stretches.len();
        // Boundary speeds: at most the lower of the two neighbouring limits, rest at both ends.
        let mut vb = vec![0.0f64; m + 1];
        for i in 1..m {
            vb[i] = stretches[i - 1].v_max.min(stretches[i].v_max);
        }
        for (i, s) in stretches.iter().enumerate() {
            let top = reachable(vb[i], s.to_u - s.from_u, s.v_max, s.a_max, s.j_max);
            vb[i + 1] = vb[i + 1].min(top);
        }
        for (i, s) in stretches.iter().enumerate().rev() {
            let top = reachable(vb[i + 1], s.to_u - s.from_u, s.v_max, s.a_max, s.j_max);
            vb[i] = vb[i].min(top);
        }
        let mut pieces = Vec::with_capacity(m);
        let mut t0_s = 0.0;
        for (i, s) in stretches.iter().enumerate() {
            let limits = DofLimits::symmetric(s.v_max, s.a_max, s.j_max);
            let profile = otg::time_optimal(
                DofState::moving(0.0, vb[i]),
                DofState::moving(s.to_u - s.from_u, vb[i + 1]),
                limits,
            )?;
            let duration = profile.duration();
            pieces.push(Piece {
                t0_s,
                from_u: s.from_u,
                to_u: s.to_u,
                profile,
            });
            t0_s += duration;
        }
        Ok(PathProfile {
            pieces,
            duration_s: t0_s,
        })
    }

    pub fn duration_s(&self) -> f64 {
        self.duration_s
    }

    /// The path parameter at time `t_s` (clamped to `[0, 1]`).
    pub fn u_at(&self, t_s: f64) -> f64 {
        let i = self
            .pieces
            .partition_point(|p| p.t0_s <= t_s)
            .saturating_sub(1);
        let Some(p) = self.pieces.get(i) else {
            return 0.0;
        };
        let local = p.profile.at_time(t_s - p.t0_s).position;
        (p.from_u + local).clamp(p.from_u, p.to_u).clamp(0.0, 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stretches_group_similar_limits() {
        let s = stretches(&[2.0, 2.0, 1.0, 0.98, 2.0], 2.0, 0.9);
        assert_eq!(s.len(), 3);
        // 1.0 and 0.98 both round down to the rung 2 · 0.9⁷ = 0.9566.
        assert!((s[1].v_max - 2.0 * 0.9f64.powi(7)).abs() < 1e-12);
        assert!((s[1].from_u - 0.4).abs() < 1e-12 && (s[1].to_u - 0.8).abs() < 1e-12);
        assert_eq!((s[0].v_max, s[2].v_max, s[2].to_u), (2.0, 2.0, 1.0));
    }

    #[test]
    fn slow_stretch_is_crossed_at_its_limit_and_the_rest_at_full_speed() {
        let part = |from_u, to_u, v_max| Stretch {
            from_u,
            to_u,
            v_max,
            a_max: 20.0,
            j_max: 400.0,
        };
        let parts = [
            part(0.0, 0.4, 1.0),
            part(0.4, 0.6, 0.25),
            part(0.6, 1.0, 1.0),
        ];
        let p = PathProfile::through(&parts).expect("plans");
        let dt = 1e-3;
        let n = (p.duration_s() / dt).ceil() as usize;
        let mut peak: f64 = 0.0;
        let mut prev = 0.0;
        for k in 1..=n {
            let u = p.u_at(k as f64 * dt);
            let v = (u - prev) / dt;
            assert!(
                u + 1e-12 >= prev,
                "the parameter runs backwards at step {k}"
            );
            if (0.4..=0.6).contains(&prev) && (0.4..=0.6).contains(&u) {
                assert!(v <= 0.25 + 1e-6, "{v} in the slow stretch");
            }
            peak = peak.max(v);
            prev = u;
        }
        assert!((p.u_at(p.duration_s()) - 1.0).abs() < 1e-12);
        assert!(peak > 0.99, "the fast stretches reach full speed ({peak})");
    }
}
