//! Scripted expert for tests and benchmarks: damped-least-squares IK on the twin's own model
//! and a grasp-and-pull joint trajectory planned from the GAPart annotation.

use crate::model::Model;
use crate::objects::{PartFrame, PartKind};
use crate::world::{World, ARM_DOF, MAX_GRIPPER_WIDTH_M};
use crate::TwinError;
use nalgebra::{Isometry3, Matrix3, SMatrix, SVector, Translation3, Unit, UnitQuaternion, Vector3};

const ROT_WEIGHT: f64 = 0.5;

/// Mid-range posture for the IK null space (elbow up, wrist mid-range).
const POSTURE: [f64; ARM_DOF] = [0.0, 0.0, 0.0, -1.9, 0.0, 2.0, std::f64::consts::FRAC_PI_4];

/// Forward/inverse kinematics of the arm to the TCP on the twin's model.
pub struct Kinematics {
    model: Model,
    arm_bodies: [usize; ARM_DOF],
    tcp_body: usize,
    tcp_offset: Isometry3<f64>,
    limits: [(f64, f64); ARM_DOF],
}

impl Kinematics {
    pub fn new(model: &Model, joint_prefix: &str) -> Result<Kinematics, TwinError> {
        let mut arm_bodies = [0; ARM_DOF];
        let mut limits = [(0.0, 0.0); ARM_DOF];
        for i in 0..ARM_DOF {
            let name = format!("{joint_prefix}joint{}", i + 1);
            arm_bodies[i] = model
                .joint_body(&name)
                .ok_or_else(|| TwinError::Urdf(format!("no joint {name}")))?;
            limits[i] = model.bodies[arm_bodies[i]]
                .joint
                .as_ref()
                .map(|j| (j.lower, j.upper))
                .unwrap_or((-3.0, 3.0));
        }
        let tcp = model
            .link(&format!("{joint_prefix}hand_tcp"))
            .ok_or_else(|| TwinError::Urdf("no TCP link".into()))?;
        Ok(Kinematics {
            model: model.clone(),
            arm_bodies,
            tcp_body: tcp.body,
            tcp_offset: tcp.offset,
            limits,
        })
    }

    pub fn fk(&self, q: &[f64; ARM_DOF]) -> Isometry3<f64> {
        let mut full = vec![0.0; self.model.bodies.len()];
        for (k, b) in self.arm_bodies.iter().enumerate() {
            full[*b] = q[k];
        }
        self.model.body_poses(&Isometry3::identity(), &full)[self.tcp_body] * self.tcp_offset
    }

    /// IK from `seed`, retrying from fixed pseudo-random seeds when it gets stuck; returns the
    /// converged solution closest to `seed`.
    pub fn ik_global(
        &self,
        target: &Isometry3<f64>,
        seed: &[f64; ARM_DOF],
    ) -> ([f64; ARM_DOF], f64, f64) {
        let first = self.ik(target, seed);
        if first.1 < 1e-3 && first.2 < 1e-2 {
            return first;
        }
        let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(7);
        let mut best = first;
        let mut best_dist = f64::INFINITY;
        for _ in 0..24 {
            let s: [f64; ARM_DOF] = std::array::from_fn(|i| {
                let (lo, hi) = self.limits[i];
                let mid = (lo + hi) / 2.0;
                mid + (rand::Rng::random::<f64>(&mut rng) - 0.5) * (hi - lo) * 0.8
            });
            let r = self.ik(target, &s);
            let dist: f64 = r.0.iter().zip(seed).map(|(a, b)| (a - b).powi(2)).sum();
            let ok = r.1 < 1e-3 && r.2 < 1e-2;
            let best_ok = best.1 < 1e-3 && best.2 < 1e-2;
            if (ok && (!best_ok || dist < best_dist)) || (!best_ok && r.1 + r.2 < best.1 + best.2) {
                best = r;
                if ok {
                    best_dist = dist;
                }
            }
        }
        best
    }

    /// Iterated damped least squares (lambda 0.05, as PartManip's IK step) on the 6-D pose
    /// error; returns the solution and its position / rotation error.
    pub fn ik(&self, target: &Isometry3<f64>, seed: &[f64; ARM_DOF]) -> ([f64; ARM_DOF], f64, f64) {
        let mut q = *seed;
        let err = |q: &[f64; ARM_DOF]| -> SVector<f64, 6> {
            let p = self.fk(q);
            let dp = target.translation.vector - p.translation.vector;
            // Orientation weighs less than position: handles tolerate some hand rotation.
            let dr = (target.rotation * p.rotation.inverse()).scaled_axis() * ROT_WEIGHT;
            SVector::<f64, 6>::new(dp.x, dp.y, dp.z, dr.x, dr.y, dr.z)
        };
        for it in 0..400 {
            let e = err(&q);
            if it >= 200 && e.fixed_rows::<3>(0).norm() < 1e-5 && e.fixed_rows::<3>(3).norm() < 1e-4
            {
                break;
            }
            let mut jac = SMatrix::<f64, 6, ARM_DOF>::zeros();
            let h = 1e-6;
            for i in 0..ARM_DOF {
                let mut qp = q;
                qp[i] += h;
                // err(q) - err(q + h) = J h for the pose moving towards the target.
                jac.set_column(i, &((e - err(&qp)) / h));
            }
            let lambda2 = 0.05 * 0.05;
            let jjt = jac * jac.transpose() + SMatrix::<f64, 6, 6>::identity() * lambda2;
            let Some(inv) = jjt.try_inverse() else { break };
            let pinv = jac.transpose() * inv;
            // Null-space pull towards a mid-range posture keeps the elbow and wrist away
            // from their limits and off odd branches.
            // Faded out for the last iterations, where damping would let it bias the pose.
            let gain = if it < 200 { 0.05 } else { 0.0 };
            let bias = SVector::<f64, ARM_DOF>::from_fn(|i, _| gain * (POSTURE[i] - q[i]));
            let dq = pinv * e + (SMatrix::<f64, ARM_DOF, ARM_DOF>::identity() - pinv * jac) * bias;
            for i in 0..ARM_DOF {
                q[i] = (q[i] + dq[i].clamp(-0.2, 0.2)).clamp(self.limits[i].0, self.limits[i].1);
            }
        }
        let e = err(&q);
        (
            q,
            e.fixed_rows::<3>(0).norm(),
            e.fixed_rows::<3>(3).norm() / ROT_WEIGHT,
        )
    }
}

/// TCP pose grasping a handle: approach along -box x (into the front), fingers closing along
/// box z; of the two finger orientations the one closer to `current` is chosen.
pub fn grasp_pose(handle: &PartFrame, current: &UnitQuaternion<f64>) -> Isometry3<f64> {
    let r = handle.pose.rotation.to_rotation_matrix();
    let (hx, hz) = (
        r.matrix().column(0).into_owned(),
        r.matrix().column(2).into_owned(),
    );
    let z = -hx;
    let best = [1.0, -1.0]
        .into_iter()
        .map(|s| {
            let y = hz * s;
            let x = y.cross(&z);
            UnitQuaternion::from_rotation_matrix(&nalgebra::Rotation3::from_matrix_unchecked(
                Matrix3::from_columns(&[x, y, z]),
            ))
        })
        .min_by(|a, b| a.angle_to(current).total_cmp(&b.angle_to(current)))
        .unwrap_or_else(UnitQuaternion::identity);
    Isometry3::from_parts(Translation3::from(handle.pose.translation.vector), best)
}

#[derive(Clone, Debug, PartialEq)]
pub struct Waypoint {
    pub t_s: f64,
    pub q: [f64; ARM_DOF],
    pub gripper_m: f64,
}

/// Joint trajectory that grasps the task's handle and moves the part by `motion` (m or rad)
/// in the task direction, from the world's current state (call right after reset).
pub fn plan_grasp_and_move(world: &World, motion: f64) -> Result<Vec<Waypoint>, TwinError> {
    let ann = world
        .annotation()
        .ok_or_else(|| TwinError::Config("no episode".into()))?;
    let status = world
        .task_status()
        .ok_or_else(|| TwinError::Config("no episode".into()))?;
    let part = ann
        .part(&status.part)
        .ok_or_else(|| TwinError::Config("target part missing".into()))?;
    let handle = ann
        .handle_of(part)
        .ok_or_else(|| TwinError::Config("handle missing".into()))?;
    let boxes = world.gapart_boxes();
    let hbox = boxes
        .iter()
        .find(|b| b.name == handle.name)
        .ok_or_else(|| TwinError::Config("handle box missing".into()))?;
    let kin = Kinematics::new(world.robot_model(), &world.config().joint_prefix)?;
    let q_now: [f64; ARM_DOF] = {
        let s = world.robot_joint_state();
        std::array::from_fn(|i| s.position.get(i).copied().unwrap_or(0.0))
    };
    let tcp_now = kin.fk(&q_now);
    let grasp = grasp_pose(&hbox.frame, &tcp_now.rotation);
    let out_dir = hbox.frame.pose.rotation * Vector3::x();
    let pre = Isometry3::from_parts(
        Translation3::from(grasp.translation.vector + out_dir * 0.06),
        grasp.rotation,
    );

    let object_pose = world
        .object_pose()
        .ok_or_else(|| TwinError::Config("no episode".into()))?;
    let joint = part
        .joint
        .as_ref()
        .ok_or_else(|| TwinError::Config("part has no joint".into()))?;
    let axis = Unit::new_normalize(object_pose.rotation * Vector3::from(joint.axis));
    let origin = object_pose * nalgebra::Point3::from(joint.origin_m);
    let sign = if status.task.opens() { 1.0 } else { -1.0 };
    let moved = |s: f64| -> Isometry3<f64> {
        match part.kind {
            PartKind::Door => {
                let rot = UnitQuaternion::from_axis_angle(&axis, sign * motion * s);
                let p = origin + rot * (grasp.translation.vector - origin.coords);
                // The handle may pivot between the fingers: turning the hand by half the
                // door angle keeps the wrist in reach along the arc.
                let hand = UnitQuaternion::from_axis_angle(&axis, sign * motion * s * 0.5);
                Isometry3::from_parts(Translation3::from(p.coords), hand * grasp.rotation)
            }
            _ => Isometry3::from_parts(
                Translation3::from(
                    grasp.translation.vector + axis.into_inner() * sign * motion * s,
                ),
                grasp.rotation,
            ),
        }
    };

    let mut wps = vec![Waypoint {
        t_s: 0.0,
        q: q_now,
        gripper_m: MAX_GRIPPER_WIDTH_M,
    }];
    let mut seed = q_now;
    let mut push = |t: f64,
                    target: &Isometry3<f64>,
                    gripper: f64,
                    wps: &mut Vec<Waypoint>|
     -> Result<(), TwinError> {
        let (q, ep, er) = kin.ik_global(target, &seed);
        if ep > 0.012 || er > 0.25 {
            return Err(TwinError::Geometry(format!(
                "IK failed at t = {t:.2} s: {ep:.4} m, {er:.4} rad"
            )));
        }
        seed = q;
        wps.push(Waypoint {
            t_s: t,
            q,
            gripper_m: gripper,
        });
        Ok(())
    };
    let open = MAX_GRIPPER_WIDTH_M;
    push(2.0, &pre, open, &mut wps)?;
    for i in 1..=10 {
        let s = i as f64 / 10.0;
        let p = Isometry3::from_parts(
            Translation3::from(pre.translation.vector.lerp(&grasp.translation.vector, s)),
            grasp.rotation,
        );
        push(2.0 + s * 1.5, &p, open, &mut wps)?;
    }
    // Close while holding the grasp pose, then move the part.
    push(4.5, &grasp, 0.0, &mut wps)?;
    let n = 40;
    for i in 1..=n {
        let s = i as f64 / n as f64;
        // Past half way, stop where the arm runs out of reach instead of failing the plan.
        if let Err(e) = push(4.5 + s * 4.0, &moved(s), 0.0, &mut wps) {
            if 2 * i > n {
                break;
            }
            return Err(e);
        }
    }
    let last = wps.last().map(|w| w.q).unwrap_or(q_now);
    wps.push(Waypoint {
        t_s: 9.0,
        q: last,
        gripper_m: 0.0,
    });
    Ok(wps)
}

/// Joint targets at time `t` (linear interpolation between waypoints) and the gripper command
/// of the segment being executed.
pub fn sample(wps: &[Waypoint], t: f64) -> Option<([f64; ARM_DOF], f64)> {
    let first = wps.first()?;
    if t <= first.t_s {
        return Some((first.q, first.gripper_m));
    }
    for w in wps.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        if t <= b.t_s {
            let s = ((t - a.t_s) / (b.t_s - a.t_s).max(1e-9)).clamp(0.0, 1.0);
            return Some((
                std::array::from_fn(|i| a.q[i] + (b.q[i] - a.q[i]) * s),
                b.gripper_m,
            ));
        }
    }
    wps.last().map(|w| (w.q, w.gripper_m))
}

/// Run a plan in sim mode with commands at `cmd_hz`; returns the final task status.
pub fn execute(
    world: &mut World,
    wps: &[Waypoint],
    cmd_hz: f64,
) -> Result<crate::world::TaskStatus, TwinError> {
    let end = wps.last().map(|w| w.t_s).unwrap_or(0.0) + 0.5;
    let dt = 1.0 / cmd_hz;
    let mut t = 0.0;
    while t < end {
        if let Some((q, g)) = sample(wps, t) {
            world.set_arm_command(&q, &[])?;
            world.set_gripper(g)?;
        }
        let r = world.step(dt);
        if let Some(b) = r.blow_up {
            return Err(TwinError::BlowUp(b));
        }
        t += dt;
    }
    world
        .task_status()
        .ok_or_else(|| TwinError::Config("no episode".into()))
}
