//! URDF text → [`Chain`]: the links and joints between a base link and a tip link.
//!
//! Supported joint types: revolute, continuous, prismatic, fixed, and mimic joints of those.
//! Visuals, collisions, inertials, materials, transmissions and `package://` meshes are not
//! kinematics and are ignored. Xacro files must be expanded first.

use std::collections::{HashMap, HashSet};

use nalgebra::Vector3;

use super::RobotError;
use crate::kinematics::Pose;
use crate::kinematics::chain::{Chain, ChainBuilder, JointKind, JointSpec};
use crate::kinematics::rotation::euler_zyx_to_matrix;

const KNOWN_JOINT_TYPES: [&str; 7] = [
    "revolute",
    "continuous",
    "prismatic",
    "fixed",
    "floating",
    "planar",
    "spherical",
];

/// The kinematic tree of a URDF, checked: one root, every link with at most one parent joint, no cycles.
#[derive(Debug, Clone)]
pub struct UrdfTree {
    /// The robot's `name` attribute.
    pub name: String,
    robot: urdf_rs::Robot,
    parent_joint: HashMap<String, usize>,
    root: String,
}

/// Returns the value of attribute `attr` inside one tag's text.
fn attribute<'a>(tag: &'a str, attr: &str) -> Option<&'a str> {
    let mut rest = tag;
    while let Some(pos) = rest.find(attr) {
        let before_ok = pos == 0 || rest[..pos].ends_with(|c: char| c.is_whitespace());
        let after = rest[pos + attr.len()..].trim_start();
        if before_ok && let Some(after_eq) = after.strip_prefix('=') {
            let after_eq = after_eq.trim_start();
            let quote = after_eq.chars().next()?;
            if quote == '"' || quote == '\'' {
                let body = &after_eq[1..];
                return body.find(quote).map(|end| &body[..end]);
            }
        }
        rest = &rest[pos + attr.len()..];
    }
    None
}

/// Checks what `urdf-rs` would silently drop or report without naming the element.
fn prescan(text: &str) -> Result<(), RobotError> {
    if text.contains("xmlns:xacro") || text.contains("<xacro:") || text.contains("${") {
        return Err(RobotError::Xacro);
    }
    let mut rest = text;
    while let Some(start) = rest.find("<joint") {
        let tail = &rest[start + "<joint".len()..];
        let end = tail.find('>').unwrap_or(tail.len());
        let tag = &tail[..end];
        if tag.starts_with(|c: char| c.is_whitespace())
            && let Some(kind) = attribute(tag, "type")
            && !KNOWN_JOINT_TYPES.contains(&kind)
        {
            return Err(RobotError::UnknownJointType {
                joint: attribute(tag, "name").unwrap_or("<unnamed>").to_string(),
                joint_type: kind.to_string(),
            });
        }
        rest = &tail[end..];
    }
    Ok(())
}

impl UrdfTree {
    /// Parses and checks URDF text.
    pub fn parse(text: &str) -> Result<Self, RobotError> {
        prescan(text)?;
        let robot = urdf_rs::read_from_string(text).map_err(|e| RobotError::UrdfSyntax {
            message: e.to_string(),
        })?;
        let mut links = HashSet::new();
        for link in &robot.links {
            if !links.insert(link.name.clone()) {
                return Err(RobotError::DuplicateLink {
                    link: link.name.clone(),
                });
            }
        }
        let mut joint_names = HashSet::new();
        let mut parent_joint: HashMap<String, usize> = HashMap::new();
        for (index, joint) in robot.joints.iter().enumerate() {
            if !joint_names.insert(joint.name.clone()) {
                return Err(RobotError::DuplicateJoint {
                    joint: joint.name.clone(),
                });
            }
            for link in [&joint.parent.link, &joint.child.link] {
                if !links.contains(link) {
                    return Err(RobotError::MissingLink {
                        joint: joint.name.clone(),
                        link: link.clone(),
                    });
                }
            }
            if let Some(previous) = parent_joint.insert(joint.child.link.clone(), index) {
                return Err(RobotError::MultipleParents {
                    link: joint.child.link.clone(),
                    joints: [robot.joints[previous].name.clone(), joint.name.clone()],
                });
            }
        }
        // With at most one parent per link, a cycle is a walk up the tree that revisits a link.
        for link in &robot.links {
            let mut seen = HashSet::new();
            let mut current = link.name.as_str();
            while let Some(&j) = parent_joint.get(current) {
                if !seen.insert(current) {
                    return Err(RobotError::Cycle {
                        link: current.to_string(),
                    });
                }
                current = robot.joints[j].parent.link.as_str();
            }
        }
        let roots: Vec<String> = robot
            .links
            .iter()
            .filter(|l| !parent_joint.contains_key(&l.name))
            .map(|l| l.name.clone())
            .collect();
        let root = match roots.as_slice() {
            [root] => root.clone(),
            [] => return Err(RobotError::NoLinks),
            _ => return Err(RobotError::MultipleRoots { roots }),
        };
        Ok(UrdfTree {
            name: robot.name.clone(),
            robot,
            parent_joint,
            root,
        })
    }

    /// The root link.
    pub fn root(&self) -> &str {
        &self.root
    }

    /// Whether a link of this name exists.
    pub fn has_link(&self, link: &str) -> bool {
        self.robot.links.iter().any(|l| l.name == link)
    }

    /// The leaf links (no child joint), in file order.
    pub fn leaves(&self) -> Vec<String> {
        let parents: HashSet<&str> = self
            .robot
            .joints
            .iter()
            .map(|j| j.parent.link.as_str())
            .collect();
        self.robot
            .links
            .iter()
            .filter(|l| !parents.contains(l.name.as_str()))
            .map(|l| l.name.clone())
            .collect()
    }

    /// The chain from `base` (default: the root) to `tip`.
    pub fn chain(&self, base: Option<&str>, tip: &str) -> Result<Chain, RobotError> {
        let base = base.unwrap_or(&self.root);
        for link in [base, tip] {
            if !self.has_link(link) {
                return Err(RobotError::UnknownLink {
                    link: link.to_string(),
                });
            }
        }
        let mut path = Vec::new();
        let mut current = tip;
        while current != base {
            match self.parent_joint.get(current) {
                Some(&j) => {
                    path.push(j);
                    current = self.robot.joints[j].parent.link.as_str();
                }
                None => {
                    return Err(RobotError::TipNotBelowBase {
                        base: base.to_string(),
                        tip: tip.to_string(),
                    });
                }
            }
        }
        path.reverse();
        // Active joints are the moving, non-mimic joints on the path, in order.
        let mut active: HashMap<&str, usize> = HashMap::new();
        for &j in &path {
            let joint = &self.robot.joints[j];
            if joint.mimic.is_none() && joint.joint_type != urdf_rs::JointType::Fixed {
                let next = active.len();
                active.insert(joint.name.as_str(), next);
            }
        }
        let mut builder = ChainBuilder::new(base);
        for &j in &path {
            let joint = &self.robot.joints[j];
            let origin = urdf_pose(&joint.origin);
            let axis = Vector3::from(joint.axis.xyz.0);
            let kind = match joint.joint_type {
                urdf_rs::JointType::Fixed => {
                    builder = builder.fixed(&origin);
                    continue;
                }
                urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => {
                    JointKind::Revolute
                }
                urdf_rs::JointType::Prismatic => JointKind::Prismatic,
                ref other => {
                    return Err(RobotError::UnsupportedJointType {
                        joint: joint.name.clone(),
                        joint_type: format!("{other:?}").to_lowercase(),
                    });
                }
            };
            if !(axis.iter().all(|v| v.is_finite()) && axis.norm() > 1e-12) {
                return Err(RobotError::BadAxis {
                    joint: joint.name.clone(),
                });
            }
            let bad = |what: &'static str| RobotError::BadLimit {
                joint: joint.name.clone(),
                what,
            };
            if let Some(mimic) = &joint.mimic {
                let (leader, multiplier, offset) = self.resolve_mimic(
                    &mimic.joint,
                    mimic.multiplier.unwrap_or(1.0),
                    mimic.offset.unwrap_or(0.0),
                    &joint.name,
                )?;
                let index = *active
                    .get(leader)
                    .ok_or_else(|| RobotError::MimicOutsideChain {
                        joint: joint.name.clone(),
                        leader: leader.to_string(),
                    })?;
                builder = builder
                    .driven(&origin, axis, kind, index, multiplier, offset)
                    .map_err(RobotError::Kinematics)?;
                continue;
            }
            let limit = &joint.limit;
            let continuous = joint.joint_type == urdf_rs::JointType::Continuous;
            let (min, max) = if continuous {
                (f64::NEG_INFINITY, f64::INFINITY)
            } else {
                if limit.lower.is_nan() || limit.upper.is_nan() || limit.lower > limit.upper {
                    return Err(bad("lower limit above upper limit"));
                }
                if limit.lower == 0.0 && limit.upper == 0.0 {
                    return Err(bad(
                        "missing <limit lower upper> (a revolute or prismatic joint needs its range)",
                    ));
                }
                (limit.lower, limit.upper)
            };
            let max_velocity = if limit.velocity > 0.0 {
                limit.velocity
            } else {
                f64::INFINITY
            };
            let spec = JointSpec {
                name: joint.name.clone(),
                kind,
                min,
                max,
                max_velocity,
                continuous,
            };
            builder = builder
                .joint(&origin, axis, spec, 0.0)
                .map_err(RobotError::Kinematics)?;
        }
        Ok(builder.build(&Pose::IDENTITY, tip))
    }

    /// Follows mimic joints of mimic joints to the driving joint, composing the linear maps.
    fn resolve_mimic<'a>(
        &'a self,
        leader: &'a str,
        multiplier: f64,
        offset: f64,
        joint: &str,
    ) -> Result<(&'a str, f64, f64), RobotError> {
        let (mut leader, mut multiplier, mut offset) = (leader, multiplier, offset);
        for _ in 0..self.robot.joints.len() {
            let Some(lead) = self.robot.joints.iter().find(|j| j.name == leader) else {
                return Err(RobotError::MimicOutsideChain {
                    joint: joint.to_string(),
                    leader: leader.to_string(),
                });
            };
            match &lead.mimic {
                None => return Ok((leader, multiplier, offset)),
                Some(m) => {
                    let (m2, o2) = (m.multiplier.unwrap_or(1.0), m.offset.unwrap_or(0.0));
                    offset += multiplier * o2;
                    multiplier *= m2;
                    leader = m.joint.as_str();
                }
            }
        }
        Err(RobotError::Cycle {
            link: joint.to_string(),
        })
    }
}

/// A URDF `origin`: translation plus roll-pitch-yaw about fixed x, y, z, i.e. `Rz(yaw)·Ry(pitch)·Rx(roll)`.
fn urdf_pose(pose: &urdf_rs::Pose) -> Pose {
    let [roll, pitch, yaw] = pose.rpy.0;
    Pose::from_matrix_parts(
        &euler_zyx_to_matrix(yaw, pitch, roll),
        Vector3::from(pose.xyz.0),
    )
}

#[cfg(test)]
mod tests {
    use super::attribute;

    #[test]
    fn attributes_are_found_by_whole_name() {
        let tag = r#" name="j1" mytype="x" type='revolute'"#;
        assert_eq!(attribute(tag, "type"), Some("revolute"));
        assert_eq!(attribute(tag, "name"), Some("j1"));
        assert_eq!(attribute(tag, "axis"), None);
    }
}
