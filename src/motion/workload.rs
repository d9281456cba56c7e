//! Deterministic synthetic move programs for benchmarks and property tests.
//!
//! A seeded generator draws targets in a box of the robot's workspace (tool pointing down) and
//! mixes MoveL, MoveJ and MoveC with stop points and zones z1 … z50. The same seed always gives the
//! same program.

use nalgebra::{UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;

use super::{CartTarget, MoveCommand, MoveKind, SpeedData, ZoneData};
use crate::kinematics::{Pose, WorkObject};

/// A box of TCP positions in metres (world frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Workspace {
    pub min_m: [f64; 3],
    pub max_m: [f64; 3],
}

impl Workspace {
    /// In front of the IRB 120.
    pub const IRB120: Workspace = Workspace {
        min_m: [0.32, -0.12, 0.25],
        max_m: [0.44, 0.12, 0.40],
    };
    /// In front of the UR5 (its base looks along −x in our model).
    pub const UR5: Workspace = Workspace {
        min_m: [-0.45, -0.15, 0.30],
        max_m: [-0.30, 0.15, 0.45],
    };
}

/// `count` moves with targets in `ws`, drawn from `seed`.
pub fn random_moves(ws: &Workspace, seed: u64, count: usize) -> Vec<MoveCommand> {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let down = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), std::f64::consts::PI);
    let point = |rng: &mut Pcg64Mcg| {
        let p = Vector3::new(
            rng.random_range(ws.min_m[0]..ws.max_m[0]),
            rng.random_range(ws.min_m[1]..ws.max_m[1]),
            rng.random_range(ws.min_m[2]..ws.max_m[2]),
        );
        Pose::new(p, down)
    };
    let zones = [
        ZoneData::FINE,
        ZoneData::z(1.0),
        ZoneData::z(5.0),
        ZoneData::z(10.0),
        ZoneData::z(20.0),
        ZoneData::z(50.0),
    ];
    let speeds = [100.0, 200.0, 500.0, 1000.0];
    let mut out = Vec::with_capacity(count);
    let mut last = Pose::IDENTITY;
    for id in 0..count {
        let to = point(&mut rng);
        let target = CartTarget {
            pose: to,
            conf: [0; 4],
        };
        // The first move is a joint move, so every circle starts from a point of the box.
        let pick = if id == 0 { 1 } else { rng.random_range(0..3) };
        let kind = match pick {
            0 => MoveKind::Linear(target),
            1 => MoveKind::Joint(target),
            _ => {
                // A circle point off the chord, so the three points span a circle.
                let mid = (last.translation + to.translation) * 0.5;
                let chord = to.translation - last.translation;
                let side = chord
                    .cross(&Vector3::z())
                    .try_normalize(1e-9)
                    .unwrap_or(Vector3::x());
                let via = Pose::new(mid + side * (0.25 * chord.norm()).max(0.01), down);
                MoveKind::Circular { via, to: target }
            }
        };
        let zone = if id + 1 == count {
            ZoneData::FINE
        } else {
            zones[rng.random_range(0..zones.len())]
        };
        out.push(MoveCommand {
            kind,
            speed: SpeedData::from_rapid(speeds[rng.random_range(0..speeds.len())], 500.0),
            time_s: None,
            zone,
            tool: Pose::IDENTITY,
            wobj: WorkObject::WOBJ0,
            id: id as u32,
        });
        last = to;
    }
    out
}
