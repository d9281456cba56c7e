//! Brake pre-trajectories: bring a state that violates the limits back inside them as fast as possible
//! before the main profile starts.

use crate::profile::{Limits, State, integrate};

/// Up to two brake phases; `acc` is used only by acceleration-limited profiles.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Brake {
    pub t: [f64; 2],
    pub j: [f64; 2],
    pub acc: [f64; 2],
}

impl Brake {
    pub(crate) fn duration(&self) -> f64 {
        self.t[0] + self.t[1]
    }

    /// State after the brake phases.
    pub(crate) fn apply(&self, s: State, acc_steps: bool) -> State {
        let mut s = s;
        for i in 0..2 {
            let a = if acc_steps { self.acc[i] } else { s.a };
            let (p, v, a) = integrate(self.t[i], s.p, s.v, a, self.j[i]);
            s = State {
                p,
                v,
                a: if acc_steps { 0.0 } else { a },
            };
        }
        s
    }
}

/// Brake for jerk-limited position control.
///
/// The upper side is handled directly and the lower side by mirroring the state and limits. A brake
/// is needed when the acceleration is beyond its limit, or when the velocity is (or will inevitably
/// become) too high. It ramps the acceleration down at full jerk, holding the lower acceleration
/// limit if it is reached, and stops as soon as the velocity is back at its limit or as soon as
/// continuing would make the velocity undershoot the opposite limit.
pub(crate) fn position_third_order(s: State, l: &Limits) -> Brake {
    let upper = Side {
        v_hi: l.v_max,
        v_lo: l.v_min,
        a_hi: l.a_max,
        a_lo: l.a_min,
        j: l.j_max,
    };
    let lower = Side {
        v_hi: -l.v_min,
        v_lo: -l.v_max,
        a_hi: -l.a_min,
        a_lo: -l.a_max,
        j: l.j_max,
    };
    let j = l.j_max;
    let (v0, a0) = (s.v, s.a);
    let needs_upper = a0 > l.a_max
        || (a0 >= l.a_min
            && ((v0 > l.v_max && v0 - a0 * a0 / (2.0 * j) > l.v_min)
                || (a0 > 0.0 && v0 + a0 * a0 / (2.0 * j) > l.v_max)));
    let needs_lower = a0 < l.a_min
        || (a0 <= l.a_max
            && ((v0 < l.v_min && v0 + a0 * a0 / (2.0 * j) < l.v_max)
                || (a0 < 0.0 && v0 - a0 * a0 / (2.0 * j) < l.v_min)));
    if needs_upper {
        return upper.brake(v0, a0);
    }
    if needs_lower {
        let b = lower.brake(-v0, -a0);
        return Brake {
            t: b.t,
            j: [-b.j[0], -b.j[1]],
            acc: [0.0; 2],
        };
    }
    Brake::default()
}

/// Limits seen from the violated side, mirrored so that it is always the upper one.
struct Side {
    v_hi: f64,
    v_lo: f64,
    a_hi: f64,
    a_lo: f64,
    j: f64,
}

/// Time until `v0 + a0 t - j t^2 / 2` falls to `v_target` (after the peak), or infinity.
fn time_to_velocity(v0: f64, a0: f64, j: f64, v_target: f64) -> f64 {
    let disc = a0 * a0 + 2.0 * j * (v0 - v_target);
    if disc < 0.0 {
        f64::INFINITY
    } else {
        (a0 + disc.sqrt()) / j
    }
}

/// Time until the velocity projected to zero acceleration, `v - a^2 / (2 j)`, falls to `v_target`.
fn time_to_projected_velocity(v0: f64, a0: f64, j: f64, v_target: f64) -> f64 {
    let disc = a0 * a0 / 2.0 + j * (v0 - v_target);
    if disc < 0.0 {
        f64::INFINITY
    } else {
        (a0 + disc.sqrt()) / j
    }
}

impl Side {
    fn brake(&self, v0: f64, a0: f64) -> Brake {
        let j = self.j;
        if a0 > self.a_hi {
            let t_to_limit = (a0 - self.a_hi) / j;
            let (_, v_at_limit, _) = integrate(t_to_limit, 0.0, v0, a0, -j);
            let (_, v_at_zero, _) = integrate(a0 / j, 0.0, v0, a0, -j);
            if v_at_zero > self.v_hi {
                return self.velocity_brake(v0, a0);
            }
            let mut hold = 0.0;
            if v_at_limit < self.v_lo {
                // Still too slow: keep accelerating at the limit, but not so long that the
                // velocity would overshoot the upper limit when the acceleration is ramped out.
                let to_low = (self.v_lo - v_at_limit) / self.a_hi;
                let to_high = (self.v_hi - v_at_limit) / self.a_hi - self.a_hi / (2.0 * j);
                hold = to_low.min(to_high).max(0.0);
            }
            return Brake {
                t: [t_to_limit, hold],
                j: [-j, 0.0],
                acc: [0.0; 2],
            };
        }
        self.velocity_brake(v0, a0)
    }

    fn velocity_brake(&self, v0: f64, a0: f64) -> Brake {
        let j = self.j;
        let t_to_a_lo = (a0 - self.a_lo) / j;
        let t_stop = time_to_velocity(v0, a0, j, self.v_hi)
            .min(time_to_projected_velocity(v0, a0, j, self.v_lo));
        if t_to_a_lo < t_stop {
            let (_, v1, _) = integrate(t_to_a_lo, 0.0, v0, a0, -j);
            let to_high = (v1 - self.v_hi) / -self.a_lo;
            let to_low = (v1 - self.v_lo - self.a_lo * self.a_lo / (2.0 * j)) / -self.a_lo;
            return Brake {
                t: [t_to_a_lo.max(0.0), to_high.min(to_low).max(0.0)],
                j: [-j, 0.0],
                acc: [0.0; 2],
            };
        }
        Brake {
            t: [t_stop.max(0.0), 0.0],
            j: [-j, 0.0],
            acc: [0.0; 2],
        }
    }
}

/// Brake for acceleration-limited position control: decelerate at the limit until the velocity fits.
pub(crate) fn position_second_order(s: State, l: &Limits) -> Brake {
    if s.v > l.v_max {
        return Brake {
            t: [(s.v - l.v_max) / -l.a_min, 0.0],
            j: [0.0; 2],
            acc: [l.a_min, 0.0],
        };
    }
    if s.v < l.v_min {
        return Brake {
            t: [(l.v_min - s.v) / l.a_max, 0.0],
            j: [0.0; 2],
            acc: [l.a_max, 0.0],
        };
    }
    Brake::default()
}

/// Brake for jerk-limited velocity control: only the acceleration can be outside its limits.
pub(crate) fn velocity_third_order(s: State, l: &Limits) -> Brake {
    if s.a > l.a_max {
        return Brake {
            t: [(s.a - l.a_max) / l.j_max, 0.0],
            j: [-l.j_max, 0.0],
            acc: [0.0; 2],
        };
    }
    if s.a < l.a_min {
        return Brake {
            t: [(l.a_min - s.a) / l.j_max, 0.0],
            j: [l.j_max, 0.0],
            acc: [0.0; 2],
        };
    }
    Brake::default()
}
