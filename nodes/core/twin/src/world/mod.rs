//! The rapier3d world: table, Panda multibody, one articulated GAPart object per episode.
//!
//! Frames: everything is expressed in the robot base frame `panda_link0` (z up).
//! The arm joints are position-driven motors (implicit PD in acceleration units, so the
//! tracking bandwidth does not depend on the link inertia, like the Panda's joint impedance
//! controller with its own dynamics compensation); arm links ignore gravity because the real
//! controller compensates it. Fingers are force-limited prismatic motors.
//!
//! - `scene`: the physics world of an episode (table, plinth, robot, object) and what the
//!   cameras see of it;
//! - `drives`: arm and finger motors, sim-mode commands and twin-mode mirroring;
//! - `grasp`: the grasp assist;
//! - `episode`: reset, placement, task status;
//! - `state`: joint states, link poses and GAPart boxes read back from the physics;
//! - `guard`: the blow-up guard and diagnostics.

mod config;
mod drives;
mod episode;
mod grasp;
mod guard;
mod scene;
mod state;

pub use config::WorldConfig;
pub use drives::Mode;
pub use episode::{EpisodeSpec, ResetInfo, Task, TaskStatus, SUCCESS_TOLERANCE};
pub use state::{JointState, PartBox};
/// The default robot URDF (`<workspace>/assets/panda/panda.urdf`).
pub use twinloop_robot::panda::urdf_path as default_robot_urdf;

use crate::model::Model;
use crate::objects::ObjectAnnotation;
use crate::TwinError;
use episode::Episode;
use nalgebra::Vector3;
use rapier3d::prelude::*;
use scene::Articulation;
use twinloop_robot::{panda, Chain, UrdfModel};

pub const ARM_DOF: usize = panda::DOF;
/// Franka Hand maximum opening (both fingers), metres.
pub const MAX_GRIPPER_WIDTH_M: f64 = 0.08;
/// PartManip ready pose.
pub const READY_POSE: [f64; ARM_DOF] = panda::READY;

#[derive(Clone, Debug, PartialEq, Default)]
pub struct StepReport {
    pub physics_steps: u32,
    /// Set when the physics blew up during this call; the episode was reset.
    pub blow_up: Option<String>,
}

pub struct World {
    cfg: WorldConfig,
    robot_model: Model,
    /// The arm from the URDF root to the TCP, for kinematics.
    arm_chain: Chain,
    pw: PhysicsWorld,
    robot: Option<Articulation>,
    episode: Option<Episode>,
    arm_bodies: [usize; ARM_DOF],
    finger_bodies: [usize; 2],
    hand_body: usize,
    mode: Mode,
    q_cmd: [f64; ARM_DOF],
    qd_cmd: [f64; ARM_DOF],
    width_cmd: f64,
    mirror_q: Option<[f64; 9]>,
    grasp: Option<ImpulseJointHandle>,
    /// Measured gripper width at the previous physics step (the assist waits for the fingers
    /// to stop closing).
    last_width: f64,
    /// Width the fingers closed to when the grasp joint was made (held while it holds).
    grasp_width: f64,
    /// After a release, finger-object contacts come back once the hand has moved this far
    /// from this position (the fingers clear of the part: a finger left inside it would kick it).
    contacts_back_after: Option<(Vector3<f64>, f64)>,
    time_s: f64,
    steps: u64,
    residual_s: f64,
    faults: u64,
    last_fault: Option<String>,
}

impl World {
    /// A world for the robot described by `robot_urdf` (our `assets/panda/panda.urdf`).
    pub fn new(cfg: WorldConfig, robot_urdf: &str) -> Result<World, TwinError> {
        cfg.validate()?;
        let urdf = UrdfModel::from_str(robot_urdf, &[])?;
        let robot_model = Model::from_urdf(&urdf.robot)?;
        let p = &cfg.joint_prefix;
        let body_of = |joint: &str| {
            robot_model
                .joint_body(joint)
                .ok_or_else(|| TwinError::Urdf(format!("robot URDF has no movable joint {joint}")))
        };
        let mut arm_bodies = [0; ARM_DOF];
        for (i, b) in arm_bodies.iter_mut().enumerate() {
            *b = body_of(&format!("{p}joint{}", i + 1))?;
        }
        let finger_bodies = [
            body_of(&format!("{p}finger_joint1"))?,
            body_of(&format!("{p}finger_joint2"))?,
        ];
        let hand_body = robot_model
            .link(&format!("{p}hand"))
            .map(|l| l.body)
            .ok_or_else(|| TwinError::Urdf(format!("robot URDF has no link {p}hand")))?;
        let tcp = format!("{p}hand_tcp");
        if robot_model.link(&tcp).is_none() {
            return Err(TwinError::Urdf(format!("robot URDF has no link {tcp}")));
        }
        let arm_chain = urdf.chain(&robot_model.bodies[0].name, &tcp)?;
        Ok(World {
            cfg,
            robot_model,
            arm_chain,
            pw: PhysicsWorld::new(),
            robot: None,
            episode: None,
            arm_bodies,
            finger_bodies,
            hand_body,
            mode: Mode::Sim,
            q_cmd: READY_POSE,
            qd_cmd: [0.0; ARM_DOF],
            width_cmd: MAX_GRIPPER_WIDTH_M,
            mirror_q: None,
            grasp: None,
            last_width: MAX_GRIPPER_WIDTH_M,
            grasp_width: 0.0,
            contacts_back_after: None,
            time_s: 0.0,
            steps: 0,
            residual_s: 0.0,
            faults: 0,
            last_fault: None,
        })
    }

    /// Load the default robot URDF (`<workspace>/assets/panda/panda.urdf`).
    pub fn with_default_robot(cfg: WorldConfig) -> Result<World, TwinError> {
        let path = default_robot_urdf();
        let text = std::fs::read_to_string(&path)
            .map_err(|e| TwinError::Io(format!("{}: {e}", path.display())))?;
        World::new(cfg, &text)
    }

    pub fn config(&self) -> &WorldConfig {
        &self.cfg
    }
    pub fn robot_model(&self) -> &Model {
        &self.robot_model
    }
    /// The arm's serial chain from the robot's root link to the TCP (`<prefix>hand_tcp`).
    pub fn arm_chain(&self) -> &Chain {
        &self.arm_chain
    }
    pub fn time_s(&self) -> f64 {
        self.time_s
    }
    pub fn physics_steps(&self) -> u64 {
        self.steps
    }
    pub fn mode(&self) -> Mode {
        self.mode
    }
    /// Number of blow-ups detected since creation and the last message.
    pub fn faults(&self) -> (u64, Option<&str>) {
        (self.faults, self.last_fault.as_deref())
    }
    pub fn annotation(&self) -> Option<&ObjectAnnotation> {
        self.episode.as_ref().map(|e| &e.annotation)
    }

    /// Advance by `dt_s` of simulated time in fixed physics steps (the remainder carries over).
    pub fn step(&mut self, dt_s: f64) -> StepReport {
        let mut report = StepReport::default();
        if !(dt_s.is_finite() && dt_s >= 0.0) || self.episode.is_none() {
            return report;
        }
        let h = 1.0 / self.cfg.physics_hz;
        self.residual_s += dt_s;
        // Small epsilon so that dt = k / hz runs exactly k steps.
        let n = ((self.residual_s + 1e-9) / h).floor().min(1e6) as u32;
        self.residual_s = (self.residual_s - n as f64 * h).max(0.0);
        for _ in 0..n {
            if let Err(e) = self.physics_step() {
                self.faults += 1;
                self.last_fault = Some(e.to_string());
                report.blow_up = Some(e.to_string());
                if let Some(spec) = self.episode.as_ref().map(|e| e.spec.clone()) {
                    // Reset cannot fail here: the same spec loaded fine before.
                    let _ = self.reset(spec);
                }
                break;
            }
            report.physics_steps += 1;
        }
        report
    }

    fn physics_step(&mut self) -> Result<(), TwinError> {
        let h = 1.0 / self.cfg.physics_hz;
        if self.mode == Mode::Twin {
            self.drive_mirror(h);
        }
        if self.cfg.grasp_assist {
            self.update_grasp();
        }
        // A rapier panic on a degenerate state is reported as a blow-up, never propagated.
        let pw = &mut self.pw;
        if std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| pw.step())).is_err() {
            return Err(TwinError::BlowUp(format!(
                "physics engine panicked at step {}",
                self.steps
            )));
        }
        self.steps += 1;
        self.time_s = self.steps as f64 * h;
        self.check_health()
    }
}
