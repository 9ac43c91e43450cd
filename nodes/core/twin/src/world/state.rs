//! What the physics says: joint states, link and TCP poses, GAPart boxes.

use super::scene::{from_pose, Articulation};
use super::{World, ARM_DOF, READY_POSE};
use crate::objects::{PartFrame, PartKind};
use nalgebra::{Isometry3, Vector3};
use rapier3d::dynamics::MultibodyLink;
use rapier3d::prelude::*;

#[derive(Clone, Debug, PartialEq)]
pub struct JointState {
    pub names: Vec<String>,
    pub position: Vec<f64>,
    pub velocity: Vec<f64>,
}

/// One GAPart box in its current pose.
#[derive(Clone, Debug, PartialEq)]
pub struct PartBox {
    pub name: String,
    pub kind: PartKind,
    /// 8 corners in `panda_link0` (corner order in [`crate::objects`]).
    pub corners_base_m: [[f64; 3]; 8],
    pub frame: PartFrame,
}

/// The free axis of a one-dof multibody joint (rapier's local x) and its coordinate there.
pub(super) fn free_axis(link: &MultibodyLink) -> (JointAxis, f32) {
    let c = link.joint.coords();
    if link.joint.data.locked_axes.contains(JointAxesMask::LIN_X) {
        (JointAxis::AngX, c[3])
    } else {
        (JointAxis::LinX, c[0])
    }
}

impl World {
    /// Position and velocity of the joint that moves body `h`; zeros for a body without one.
    pub(super) fn joint_coord(&self, h: RigidBodyHandle) -> (f64, f64) {
        let Some((mb, id)) = self.pw.multibody_joints.get(MultibodyJointHandle(h.0)) else {
            return (0.0, 0.0);
        };
        let Some(link) = mb.link(id) else {
            return (0.0, 0.0);
        };
        let q = free_axis(link).1;
        let v = mb.joint_velocity(link).get(0).copied().unwrap_or(0.0);
        (q as f64, v as f64)
    }

    /// The arm's joint positions now.
    pub fn arm_q(&self) -> [f64; ARM_DOF] {
        let Some(r) = &self.robot else {
            return READY_POSE;
        };
        std::array::from_fn(|i| self.joint_coord(r.bodies[self.arm_bodies[i]]).0)
    }

    pub(super) fn finger_q(&self) -> [f64; 2] {
        let Some(r) = &self.robot else {
            return [0.04; 2];
        };
        std::array::from_fn(|i| self.joint_coord(r.bodies[self.finger_bodies[i]]).0)
    }

    /// Measured distance between the fingers, metres.
    pub fn gripper_width(&self) -> f64 {
        let f = self.finger_q();
        f[0] + f[1]
    }

    /// Robot joints, franka_ros2 names: 7 arm joints then the two finger joints.
    pub fn robot_joint_state(&self) -> JointState {
        let p = &self.cfg.joint_prefix;
        let mut names: Vec<String> = (1..=ARM_DOF).map(|i| format!("{p}joint{i}")).collect();
        names.push(format!("{p}finger_joint1"));
        names.push(format!("{p}finger_joint2"));
        let mut position = vec![];
        let mut velocity = vec![];
        if let Some(r) = &self.robot {
            for b in self.arm_bodies.iter().chain(&self.finger_bodies) {
                let (q, v) = self.joint_coord(r.bodies[*b]);
                position.push(q);
                velocity.push(v);
            }
        }
        JointState {
            names,
            position,
            velocity,
        }
    }

    /// The object's drawer/door joints.
    pub fn object_joint_state(&self) -> JointState {
        let mut s = JointState {
            names: vec![],
            position: vec![],
            velocity: vec![],
        };
        if let Some(ep) = &self.episode {
            for (i, b) in ep.object.model.bodies.iter().enumerate() {
                if let Some(j) = &b.joint {
                    let (q, v) = self.joint_coord(ep.object.bodies[i]);
                    s.names.push(j.name.clone());
                    s.position.push(q);
                    s.velocity.push(v);
                }
            }
        }
        s
    }

    pub(super) fn body_pose(&self, a: &Articulation, body: usize) -> Option<Isometry3<f64>> {
        a.bodies
            .get(body)
            .and_then(|h| self.pw.bodies.get(*h))
            .map(|b| from_pose(b.position()))
    }

    pub(super) fn hand_position(&self) -> Option<Vector3<f64>> {
        let r = self.robot.as_ref()?;
        Some(self.body_pose(r, self.hand_body)?.translation.vector)
    }

    /// Every URDF link pose in `panda_link0`, robot links by name, object links prefixed
    /// `object_` (for /tf).
    pub fn link_poses(&self) -> Vec<(String, Isometry3<f64>)> {
        let mut out = vec![];
        if let Some(r) = &self.robot {
            for l in &r.model.links {
                if let Some(p) = self.body_pose(r, l.body) {
                    out.push((l.name.clone(), p * l.offset));
                }
            }
        }
        if let Some(ep) = &self.episode {
            for l in &ep.object.model.links {
                if let Some(p) = self.body_pose(&ep.object, l.body) {
                    out.push((format!("object_{}", l.name), p * l.offset));
                }
            }
        }
        out
    }

    /// TCP pose (`panda_hand_tcp`) in `panda_link0`.
    pub fn tcp_pose(&self) -> Option<Isometry3<f64>> {
        let r = self.robot.as_ref()?;
        let l = r
            .model
            .link(&format!("{}hand_tcp", self.cfg.joint_prefix))?;
        Some(self.body_pose(r, l.body)? * l.offset)
    }

    /// GAPart boxes of the object in their current pose.
    pub fn gapart_boxes(&self) -> Vec<PartBox> {
        let Some(ep) = &self.episode else {
            return vec![];
        };
        let mut out = vec![];
        for p in &ep.annotation.parts {
            let Some(l) = ep.object.model.link(&p.link) else {
                continue;
            };
            let Some(bp) = self.body_pose(&ep.object, l.body) else {
                continue;
            };
            let Ok(f) = PartFrame::from_corners(&p.bbox_link_m) else {
                continue;
            };
            let frame = f.transformed(&(bp * l.offset));
            out.push(PartBox {
                name: p.name.clone(),
                kind: p.kind,
                corners_base_m: frame.corners(),
                frame,
            });
        }
        out
    }
}
