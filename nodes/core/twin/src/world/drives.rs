//! Arm and finger motors: sim-mode position commands and twin-mode mirroring.

use super::state::free_axis;
use super::{World, ARM_DOF, MAX_GRIPPER_WIDTH_M};
use crate::model::ModelJoint;
use crate::TwinError;
use rapier3d::dynamics::MultibodyLink;
use rapier3d::prelude::*;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// Physics moves the arm from the commands.
    Sim,
    /// The arm follows mirrored external joint positions (position-locked, not force-driven).
    Twin,
}

/// The multibody link that body `h` is, for its joint.
fn link_mut(joints: &mut MultibodyJointSet, h: RigidBodyHandle) -> Option<&mut MultibodyLink> {
    let (mb, id) = joints.get_mut(MultibodyJointHandle(h.0))?;
    mb.link_mut(id)
}

/// An implicit PD towards `pos` in acceleration units (independent of the link inertia).
fn position_motor(
    joint: &mut GenericJoint,
    axis: JointAxis,
    pos: f32,
    vel: f32,
    (k, d): (f32, f32),
    max_force: f32,
) {
    joint.set_motor(axis, pos, vel, k, d);
    joint.set_motor_max_force(axis, max_force);
    joint.set_motor_model(axis, MotorModel::AccelerationBased);
}

impl World {
    fn robot_joint(&self, body: usize) -> Option<&ModelJoint> {
        self.robot_model
            .bodies
            .get(body)
            .and_then(|b| b.joint.as_ref())
    }

    fn arm_gains(&self) -> (f32, f32) {
        let w = std::f64::consts::TAU * self.cfg.arm_bandwidth_hz;
        (
            (w * w) as f32,
            (2.0 * self.cfg.arm_damping_ratio * w) as f32,
        )
    }

    /// Push the sim-mode motor targets into the multibody.
    pub(super) fn configure_robot_motors(&mut self) {
        let Some(robot) = &self.robot else { return };
        let (k, d) = self.arm_gains();
        if self.mode == super::Mode::Twin {
            // Twin mode drives the joints per step in `drive_mirror`.
            return;
        }
        let half_w = if self.grasp.is_some() {
            self.grasp_width / 2.0
        } else {
            self.width_cmd / 2.0
        } as f32;
        for (bi, h) in robot.bodies.iter().enumerate() {
            let Some(link) = link_mut(&mut self.pw.multibody_joints, *h) else {
                continue;
            };
            let jd = &mut link.joint.data;
            let model_joint = robot.model.bodies.get(bi).and_then(|b| b.joint.as_ref());
            let effort = model_joint
                .map(|j| j.effort)
                .filter(|e| *e > 0.0)
                .unwrap_or(87.0) as f32;
            if let Some(ai) = self.arm_bodies.iter().position(|b| *b == bi) {
                let (q, qd) = (self.q_cmd[ai] as f32, self.qd_cmd[ai] as f32);
                position_motor(jd, JointAxis::AngX, q, qd, (k, d), effort);
            } else if self.finger_bodies.contains(&bi) {
                let force = self.cfg.finger_force_n as f32;
                position_motor(jd, JointAxis::LinX, half_w, 0.0, (k * 4.0, d * 2.0), force);
            }
        }
    }

    /// Arm position targets (rad) and feed-forward velocities (rad/s), clamped to the joint
    /// limits. Rejects wrong lengths and non-finite values.
    pub fn set_arm_command(&mut self, q: &[f64], qd: &[f64]) -> Result<(), TwinError> {
        if q.len() != ARM_DOF || !(qd.is_empty() || qd.len() == ARM_DOF) {
            return Err(TwinError::Command(format!(
                "need {ARM_DOF} positions and 0 or {ARM_DOF} velocities, got {} and {}",
                q.len(),
                qd.len()
            )));
        }
        if !q.iter().chain(qd).all(|x| x.is_finite()) {
            return Err(TwinError::Command("non-finite joint command".into()));
        }
        for (i, &qi) in q.iter().enumerate() {
            let (lo, hi, vmax) = self
                .robot_joint(self.arm_bodies[i])
                .map(|j| (j.lower, j.upper, j.velocity))
                .unwrap_or((-3.0, 3.0, 2.0));
            self.q_cmd[i] = qi.clamp(lo, hi);
            self.qd_cmd[i] = qd.get(i).copied().unwrap_or(0.0).clamp(-vmax, vmax);
        }
        self.configure_robot_motors();
        Ok(())
    }

    /// Gripper opening (distance between the fingers), metres, clamped to 0..0.08.
    pub fn set_gripper(&mut self, width_m: f64) -> Result<(), TwinError> {
        if !width_m.is_finite() {
            return Err(TwinError::Command("non-finite gripper width".into()));
        }
        self.width_cmd = width_m.clamp(0.0, MAX_GRIPPER_WIDTH_M);
        self.configure_robot_motors();
        Ok(())
    }

    pub fn set_mode(&mut self, mode: Mode) {
        self.mode = mode;
        if mode == Mode::Sim {
            self.mirror_q = None;
            // Hold where the mirrored arm is so switching back does not jump.
            let q = self.arm_q();
            self.q_cmd = q;
            self.qd_cmd = [0.0; ARM_DOF];
        }
        self.configure_robot_motors();
    }

    /// Twin mode: the arm follows these joint positions (7 arm joints, optionally the two
    /// finger joints) kinematically; the object stays dynamic. Switches to [`Mode::Twin`].
    pub fn mirror_joints(&mut self, q: &[f64]) -> Result<(), TwinError> {
        if !(q.len() == ARM_DOF || q.len() == ARM_DOF + 2) || !q.iter().all(|x| x.is_finite()) {
            return Err(TwinError::Command(format!(
                "mirror needs 7 or 9 finite joint positions, got {}",
                q.len()
            )));
        }
        let mut m = [0.0; 9];
        let cur = self.finger_q();
        m[7] = cur[0];
        m[8] = cur[1];
        m[..q.len()].copy_from_slice(q);
        self.mirror_q = Some(m);
        if self.mode != Mode::Twin {
            self.set_mode(Mode::Twin);
        }
        Ok(())
    }

    /// Twin mode: the fingers follow these positions (a real gripper's own joint states);
    /// before the first arm state there is nothing to mirror yet.
    pub fn mirror_fingers(&mut self, f: [f64; 2]) -> Result<(), TwinError> {
        if !f.iter().all(|x| x.is_finite()) {
            return Err(TwinError::Command("non-finite finger position".into()));
        }
        if let Some(m) = self.mirror_q.as_mut() {
            m[7] = f[0];
            m[8] = f[1];
        }
        Ok(())
    }

    /// Commanded minus mirrored arm joints (twin mode), rad.
    pub fn tracking_error(&self) -> Option<[f64; ARM_DOF]> {
        let m = self.mirror_q?;
        Some(std::array::from_fn(|i| self.q_cmd[i] - m[i]))
    }

    /// Twin mode: rapier's kinematic multibody joints cannot be toggled at run time, so the
    /// mirrored joints are driven by very stiff motors with a large force limit instead: the
    /// arm lands on the mirrored position every step (rate-limited to 1.5x the joint's
    /// velocity limit so a stale jump does not teleport it) and is not pushed back by the
    /// object, while contacts still push the object.
    pub(super) fn drive_mirror(&mut self, h: f64) {
        let (Some(m), Some(robot)) = (self.mirror_q, &self.robot) else {
            return;
        };
        let w = std::f64::consts::TAU * (self.cfg.physics_hz / 20.0);
        let gains = ((w * w) as f32, (2.0 * w) as f32);
        for (slot, b) in self
            .arm_bodies
            .iter()
            .chain(&self.finger_bodies)
            .enumerate()
        {
            let j = self.robot_joint(*b);
            let vmax = j.map(|j| j.velocity).filter(|v| *v > 0.0).unwrap_or(2.0) * 1.5;
            let (lo, hi) = j.map(|j| (j.lower, j.upper)).unwrap_or((-3.0, 3.0));
            let target = m[slot].clamp(lo, hi);
            let Some(hnd) = robot.bodies.get(*b) else {
                continue;
            };
            let Some(link) = link_mut(&mut self.pw.multibody_joints, *hnd) else {
                continue;
            };
            let (axis, q) = free_axis(link);
            let q = q as f64;
            let step = (target - q).clamp(-vmax * h, vmax * h);
            let jd = &mut link.joint.data;
            position_motor(jd, axis, (q + step) as f32, (step / h) as f32, gains, 1.0e4);
        }
    }
}
