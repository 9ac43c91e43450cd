//! The arm's drive in the twin: commands go through a stock joint_trajectory_controller (its
//! checks and its spline, [`twinloop_robot::jtc`]), and every physics step follows the state it
//! plays at that step's time, as the real arm's 1 kHz loop follows its controller.

use twinloop_msgs::JointTrajectory;
use twinloop_robot::jtc::{JointPoint, Jtc, JtcConfig, Rejected, TrajPoint, Trajectory};
use twinloop_robot::ArmTrajectory;
use twinloop_twin::world::{StepReport, ARM_DOF};
use twinloop_twin::World;

/// A JointTrajectory as the controller model takes it.
pub fn trajectory(m: &JointTrajectory) -> Trajectory {
    Trajectory {
        stamp_ns: m.header.stamp.as_nanos(),
        joint_names: m.joint_names.clone(),
        points: m
            .points
            .iter()
            .map(|p| TrajPoint {
                positions: p.positions.clone(),
                velocities: p.velocities.clone(),
                accelerations: p.accelerations.clone(),
                effort: p.effort.clone(),
                time_from_start_ns: p.time_from_start.as_nanos(),
            })
            .collect(),
    }
}

/// The controller core's trajectory as the arm's joint_trajectory_controller gets it.
pub fn arm_trajectory(names: &[String], t: &ArmTrajectory) -> Trajectory {
    let ns = |s: f64| (s * 1e9).round() as i64;
    Trajectory {
        stamp_ns: ns(t.start_s),
        joint_names: names.to_vec(),
        points: t
            .points
            .iter()
            .map(|p| TrajPoint {
                positions: p.positions.to_vec(),
                velocities: p.velocities.to_vec(),
                accelerations: p.accelerations.to_vec(),
                effort: vec![],
                time_from_start_ns: ns(p.time_from_start_s),
            })
            .collect(),
    }
}

fn measured(world: &World) -> JointPoint {
    let s = world.robot_joint_state();
    JointPoint {
        positions: s.position.iter().take(ARM_DOF).copied().collect(),
        velocities: s.velocity.iter().take(ARM_DOF).copied().collect(),
        accelerations: vec![],
    }
}

pub struct ArmDrive {
    jtc: Jtc,
    /// Time not yet stepped (less than a physics step).
    residual_s: f64,
}

impl ArmDrive {
    /// A controller for `joints` (the arm's, in order), holding where the arm is.
    pub fn new(joints: &[String], world: &World) -> ArmDrive {
        ArmDrive {
            jtc: Jtc::new(JtcConfig::stock(joints), &measured(world)),
            residual_s: 0.0,
        }
    }

    /// A command (topic or action goal) at `now_ns` on the robot's clock.
    pub fn command(&mut self, t: &Trajectory, now_ns: i64) -> Result<(), Rejected> {
        self.jtc.command(t, now_ns)
    }

    /// A new episode moved the arm: hold where it is now.
    pub fn reset(&mut self, world: &World) {
        self.jtc.hold(&measured(world));
    }

    /// Whether the last command has played out.
    pub fn done(&self, now_ns: i64) -> bool {
        self.jtc.done(now_ns)
    }

    /// The controller's desired state at `now_ns`.
    pub fn desired(&mut self, world: &World, now_ns: i64) -> JointPoint {
        self.jtc.sample(now_ns, &measured(world))
    }

    /// Steps `world` by `dt_s` one physics step at a time, from `t0_ns` on the robot's clock,
    /// each step following the controller's desired state at its start.
    pub fn step(&mut self, world: &mut World, t0_ns: i64, dt_s: f64) -> StepReport {
        let h = 1.0 / world.config().physics_hz;
        let total = self.residual_s + dt_s.max(0.0);
        // Small epsilon so that dt = k / hz runs exactly k steps.
        let n = ((total + 1e-9) / h).floor().min(1e6) as u32;
        self.residual_s = (total - n as f64 * h).max(0.0);
        let mut report = StepReport::default();
        for k in 0..n {
            let t = t0_ns + (k as f64 * h * 1e9).round() as i64;
            let d = self.desired(world, t);
            // A desired state is finite and within the limits the controller was given.
            let _ = world.set_arm_command(&d.positions, &d.velocities);
            let r = world.step(h);
            report.physics_steps += r.physics_steps;
            if r.blow_up.is_some() {
                report.blow_up = r.blow_up;
                self.reset(world);
            }
        }
        report
    }
}
