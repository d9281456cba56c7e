//! Controller frames: world, robot base, flange (`tool0`), tool (`tframe`), user and object frames.
//!
//! The chain of transforms is
//! `world ← base ← flange ← TCP` for the robot and `world ← uframe ← oframe ← target` for a robtarget,
//! so a robtarget `T` reached with tool `tframe` in work object `(uframe, oframe)` needs the flange at
//! `base⁻¹ · uframe · oframe · T · tframe⁻¹` in the base frame.
//! Only robot-held tools and fixed work objects are modelled here; a stationary tool with a
//! robot-held work object swaps the roles and is the caller's to compose.

use super::Pose;

/// A work object: the user frame in world and the object frame in the user frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WorkObject {
    /// `uframe`: the user frame relative to world.
    pub uframe: Pose,
    /// `oframe`: the object frame relative to the user frame.
    pub oframe: Pose,
}

impl WorkObject {
    /// `wobj0`: both frames at the world origin.
    pub const WOBJ0: WorkObject = WorkObject {
        uframe: Pose::IDENTITY,
        oframe: Pose::IDENTITY,
    };

    /// The object frame relative to world (`uframe ∘ oframe`).
    pub fn object_in_world(&self) -> Pose {
        self.uframe.compose(&self.oframe)
    }
}

/// Where the robot sits and what it holds: the fixed part of every target conversion.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Frames {
    /// The robot base frame relative to world.
    pub base_in_world: Pose,
    /// The active tool's TCP frame relative to the flange (`tframe`; identity for `tool0`).
    pub tool: Pose,
    /// The active work object.
    pub wobj: WorkObject,
}

impl Frames {
    /// The flange pose in the base frame that puts the TCP at `target` (given in the object frame).
    pub fn flange_for_target(&self, target_in_object: &Pose) -> Pose {
        let tcp_in_world = self.wobj.object_in_world().compose(target_in_object);
        let flange_in_world = tcp_in_world.compose(&self.tool.inverse());
        self.base_in_world.inverse_compose(&flange_in_world)
    }

    /// The robtarget pose (TCP in the object frame) for a flange pose in the base frame.
    pub fn target_for_flange(&self, flange_in_base: &Pose) -> Pose {
        let tcp_in_world = self
            .base_in_world
            .compose(flange_in_base)
            .compose(&self.tool);
        self.wobj.object_in_world().inverse_compose(&tcp_in_world)
    }

    /// The TCP pose in world for a flange pose in the base frame.
    pub fn tcp_in_world(&self, flange_in_base: &Pose) -> Pose {
        self.base_in_world
            .compose(flange_in_base)
            .compose(&self.tool)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::rotation::euler_zyx_to_quat;
    use nalgebra::Vector3;

    #[test]
    fn flange_and_target_are_inverse() {
        let frames = Frames {
            base_in_world: Pose::new(
                Vector3::new(1.0, 2.0, 0.5),
                euler_zyx_to_quat(0.3, 0.0, 0.0),
            ),
            tool: Pose::new(
                Vector3::new(0.0, 0.0, 0.2),
                euler_zyx_to_quat(0.0, 0.5, 0.0),
            ),
            wobj: WorkObject {
                uframe: Pose::new(
                    Vector3::new(0.5, 0.0, 0.1),
                    euler_zyx_to_quat(1.0, 0.0, 0.0),
                ),
                oframe: Pose::new(
                    Vector3::new(0.0, 0.1, 0.0),
                    euler_zyx_to_quat(0.0, 0.0, 0.2),
                ),
            },
        };
        let target = Pose::new(
            Vector3::new(0.1, 0.2, 0.3),
            euler_zyx_to_quat(0.1, 3.0, 0.2),
        );
        let flange = frames.flange_for_target(&target);
        let back = frames.target_for_flange(&flange);
        assert!(back.distance_m(&target) < 1e-14);
        assert!(back.angle_to_rad(&target) < 1e-14);
        let tcp = frames.tcp_in_world(&flange);
        let expected = frames.wobj.object_in_world() * target;
        assert!(tcp.distance_m(&expected) < 1e-14);
    }
}
