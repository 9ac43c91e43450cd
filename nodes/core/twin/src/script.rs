//! Scripted expert for tests and benchmarks: a grasp-and-move joint trajectory planned from
//! the GAPart annotation, with the robot crate's IK on the arm's chain.

use crate::objects::{PartFrame, PartKind};
use crate::world::{World, ARM_DOF, MAX_GRIPPER_WIDTH_M};
use crate::TwinError;
use nalgebra::{Isometry3, Matrix3, Translation3, Unit, UnitQuaternion, Vector3};
use twinloop_robot::{pose_error, Chain, IkConfig, IkSolver};

/// Damping of the least-squares steps where no exact solution exists (PartManip's IK step).
const DLS_LAMBDA: f64 = 0.05;
const DLS_STEPS: usize = 200;
/// Seed of the IK's random restarts (fixed: plans are deterministic).
const IK_RNG_SEED: u64 = 7;

/// Forward/inverse kinematics of the arm to the TCP.
pub struct Kinematics {
    solver: IkSolver<ARM_DOF>,
}

impl Kinematics {
    pub fn new(chain: &Chain) -> Result<Kinematics, TwinError> {
        let arm = chain.to_arm::<ARM_DOF>()?;
        let solver = IkSolver::new(arm, IkConfig::default()).map_err(TwinError::Config)?;
        Ok(Kinematics { solver })
    }

    pub fn fk(&self, q: &[f64; ARM_DOF]) -> Isometry3<f64> {
        self.solver.arm().fk(q)
    }

    /// IK from `seed`: the exact solution from the seed, or where it does not converge
    /// there, the exact solution closest to the seed among those from random restarts; where
    /// there is none, damped least-squares steps from the seed towards the target. Returns
    /// the solution and its position / rotation error.
    pub fn ik(&self, target: &Isometry3<f64>, seed: &[f64; ARM_DOF]) -> ([f64; ARM_DOF], f64, f64) {
        let q = match self.solver.solve(target, seed, IK_RNG_SEED) {
            Ok(s) if s.restarts == 0 => s.q,
            Ok(s) => self.closest_restart(target, seed).unwrap_or(s.q),
            Err(_) => self.damped_steps(target, seed),
        };
        let e = pose_error(&self.fk(&q), target);
        (q, e.fixed_rows::<3>(0).norm(), e.fixed_rows::<3>(3).norm())
    }

    /// The converged solution closest to `seed` over all of the solver's random restarts
    /// (each is rejected so that the search goes on through all of them).
    fn closest_restart(
        &self,
        target: &Isometry3<f64>,
        seed: &[f64; ARM_DOF],
    ) -> Option<[f64; ARM_DOF]> {
        let found = std::cell::RefCell::new(vec![]);
        let _ = self.solver.solve_checked(target, seed, IK_RNG_SEED, &|q| {
            found.borrow_mut().push(*q);
            false
        });
        let dist =
            |q: &[f64; ARM_DOF]| -> f64 { q.iter().zip(seed).map(|(a, b)| (a - b).powi(2)).sum() };
        found
            .into_inner()
            .into_iter()
            .min_by(|a, b| dist(a).total_cmp(&dist(b)))
    }

    fn damped_steps(&self, target: &Isometry3<f64>, seed: &[f64; ARM_DOF]) -> [f64; ARM_DOF] {
        let mut q = *seed;
        for _ in 0..DLS_STEPS {
            match self.solver.dls_step(target, &q, DLS_LAMBDA) {
                Ok(next) => q = next,
                Err(_) => break,
            }
        }
        q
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
    let kin = Kinematics::new(world.arm_chain())?;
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
        let (q, ep, er) = kin.ik(target, &seed);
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
