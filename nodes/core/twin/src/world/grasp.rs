//! The grasp assist: friction alone lets a door's handle slip out of the fingers along the
//! arc, so while both fingers squeeze the same handle the hand is joined to the part.

use super::scene::{from_pose, is_handle, to_pose, vec3, GROUP_OBJECT, GROUP_ROBOT, GROUP_TABLE};
use super::World;
use crate::model::JointKind;
use nalgebra::Point3;
use rapier3d::prelude::*;

impl World {
    /// Whether the grasp assist currently holds a part.
    pub fn grasp_active(&self) -> bool {
        self.grasp.is_some()
    }

    /// The object body whose handle both fingers touch, if they touch the same one.
    fn both_fingers_touch(&self) -> Option<usize> {
        let (robot, ep) = (self.robot.as_ref()?, self.episode.as_ref()?);
        let mut touched: [Option<usize>; 2] = [None, None];
        for (fi, fb) in self.finger_bodies.iter().enumerate() {
            for (fc, _, _) in robot.colliders.iter().filter(|c| c.1 == *fb) {
                for (oc, ob, ci) in &ep.object.colliders {
                    let model = &ep.object.model;
                    let on_handle = model
                        .bodies
                        .get(*ob)
                        .and_then(|bd| bd.colliders.get(*ci))
                        .is_some_and(|c| is_handle(model.link_name(c)));
                    if !on_handle {
                        continue;
                    }
                    if self
                        .pw
                        .narrow_phase
                        .contact_pair(*fc, *oc)
                        .is_some_and(|p| p.has_any_active_contact())
                    {
                        touched[fi] = Some(*ob);
                    }
                }
            }
        }
        match touched {
            [Some(a), Some(b)] if a == b => Some(a),
            _ => None,
        }
    }

    /// Grasp assist: a fixed joint hand <-> part while both fingers touch the same handle and
    /// the command squeezes (commanded width below the measured one), made once the fingers
    /// have stopped closing; released as soon as the command opens.
    pub(super) fn update_grasp(&mut self) {
        let width = self.gripper_width();
        let squeezing = self.width_cmd + 0.002 < width;
        // The fingers have come to rest on the handle (closing slower than 1 cm/s): locking
        // while they still move would fight the finger motors through the joint.
        let settled = (width - self.last_width).abs() * self.cfg.physics_hz < 0.01;
        self.last_width = width;
        if let Some((p, d)) = self.contacts_back_after {
            let moved = self.hand_position().is_none_or(|h| (h - p).norm() >= d);
            if moved || squeezing {
                self.contacts_back_after = None;
                self.set_finger_object_contacts(true);
            }
        }
        if let Some(g) = self.grasp {
            if !squeezing {
                self.pw.remove_impulse_joint(g);
                self.grasp = None;
                // Contacts come back once the fingers have opened clear of the handle, so
                // the opening does not kick the part.
                if let Some(p) = self.hand_position() {
                    self.contacts_back_after = Some((p, 0.03));
                } else {
                    self.set_finger_object_contacts(true);
                }
                self.configure_robot_motors();
            }
            return;
        }
        if !(squeezing && settled) {
            return;
        }
        let Some(part_body) = self.both_fingers_touch() else {
            return;
        };
        let (Some(robot), Some(ep)) = (&self.robot, &self.episode) else {
            return;
        };
        let hb = robot.bodies[self.hand_body];
        let pb = ep.object.bodies[part_body];
        let (Some(hand), Some(part)) = (self.pw.bodies.get(hb), self.pw.bodies.get(pb)) else {
            return;
        };
        let (hand_pose, part_pose) = (from_pose(hand.position()), from_pose(part.position()));
        let revolute = ep
            .object
            .model
            .bodies
            .get(part_body)
            .and_then(|b| b.joint.as_ref())
            .is_some_and(|j| j.kind == JointKind::Revolute);
        // No contacts between the hand and the part it holds: a palm touching the door
        // panel would fight the joint (the fingers' contacts are off while it holds).
        let joint = match (revolute, self.tcp_pose()) {
            // A door: a ball joint at the TCP (the handle pivots between the fingers). A
            // fixed joint there couples the light wrist to the door's swing and runs away.
            (true, Some(tcp)) => {
                let at = tcp.translation.vector;
                let a1 = hand_pose.inverse() * Point3::from(at);
                let a2 = part_pose.inverse() * Point3::from(at);
                GenericJointBuilder::new(JointAxesMask::LOCKED_SPHERICAL_AXES)
                    .local_anchor1(vec3(&a1.coords))
                    .local_anchor2(vec3(&a2.coords))
                    .contacts_enabled(false)
                    .build()
            }
            _ => GenericJointBuilder::new(JointAxesMask::LOCKED_FIXED_AXES)
                .local_frame1(to_pose(&(hand_pose.inverse() * part_pose)))
                .local_frame2(Pose::IDENTITY)
                .contacts_enabled(false)
                .build(),
        };
        self.grasp = Some(self.pw.insert_impulse_joint(hb, pb, joint));
        // While the joint holds the part, the fingers' contacts with it would only fight the
        // joint (a stiff loop through the light fingers that can run away on door arcs).
        self.set_finger_object_contacts(false);
        // The fingers stay where they closed on the handle (no squeeze into it).
        self.grasp_width = width;
        self.configure_robot_motors();
    }

    fn set_finger_object_contacts(&mut self, on: bool) {
        let Some(robot) = &self.robot else { return };
        let filter = if on {
            GROUP_OBJECT | GROUP_TABLE
        } else {
            GROUP_TABLE
        };
        let groups = InteractionGroups::new(GROUP_ROBOT, filter, InteractionTestMode::And);
        for (h, b, _) in &robot.colliders {
            if self.finger_bodies.contains(b) {
                if let Some(c) = self.pw.colliders.get_mut(*h) {
                    c.set_collision_groups(groups);
                }
            }
        }
    }
}
