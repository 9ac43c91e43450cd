//! The position controller's core, without DDS: joint states, target poses (already in the base
//! frame) and gripper targets go in with their stamps; `tick(now)` returns the arm's trajectory,
//! a hold, or nothing, each with a typed reason; `tick_on_target(now)` plans toward a target
//! that arrived between ticks at once. The node adapter subscribes, converts, calls these, and
//! publishes `trajectory_msgs/JointTrajectory` that a stock joint_trajectory_controller accepts.
//!
//! The plan is a chain of knots every period (see [`crate::safety`]): each command carries the
//! knots from the one the robot is executing, through those it may already be executing when
//! the command arrives (`commit_s`, unchanged from the previous command), the one newly
//! planned toward the target, and the stop from it to rest, so the last point has zero velocity
//! and the robot stops within its limits by itself if commands cease. Its header stamp is the
//! first knot's time: the robot's controller plays the same motion whenever within `commit_s`
//! the command arrives, so replacing one command by the next is seamless.

use crate::collision::{CollisionConfig, CollisionModel};
use crate::divergence::{nearest_command, DivergenceConfig, DivergenceMonitor, Halt};
use crate::geometry::MeshError;
use crate::ik::{IkConfig, IkError, IkSolver};
use crate::model::UrdfModel;
use crate::panda::{JointDynLimits, BASE_LINK, DOF, TCP_LINK};
use crate::safety::{SafetyConfig, SafetyError, SafetyLimits, SafetyState};
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;
use std::path::PathBuf;
use thiserror::Error;

/// An early tick ([`ControllerCore::tick_on_target`]) comes at least this fraction of a period
/// after the last command, so a burst of targets does not become a burst of commands.
pub const MIN_EARLY_TICK: f64 = 0.1;

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case", tag = "kind")]
pub enum IkMode {
    /// Full IK to the target every tick, then the safety filter.
    Full,
    /// One damped-least-squares step per tick (PartManip's controller).
    DlsStep { lambda: f64 },
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ControllerConfig {
    /// Path of the robot URDF (default: the repository's Panda).
    pub urdf_path: PathBuf,
    /// Acceleration and jerk limits (default: `limits.toml` beside the repository's URDF).
    pub limits_path: PathBuf,
    /// `panda_` or `fr3_`: joint names are `{prefix}joint1..7`, `{prefix}finger_joint1/2`.
    pub joint_prefix: String,
    pub rate_hz: f64,
    /// A target older than this is stale: hold the current position, once.
    pub command_timeout_s: f64,
    /// Joint states older than this: command nothing.
    pub joint_state_timeout_s: f64,
    /// How far ahead a command keeps the previous command's plan: what the robot may already be
    /// executing when a command arrives (its latency plus the clock offset between the robot PC
    /// and this node). A command later than this makes the robot's motion jump between plans.
    pub commit_s: f64,
    /// Every trajectory ends at least this long after it is sent (its last point held at
    /// rest), so a stock joint_trajectory_controller never finds it ending in the past.
    pub end_margin_s: f64,
    pub position_margin_rad: f64,
    pub max_step_rad: f64,
    pub ik_mode: IkMode,
    pub ik: IkConfig,
    /// Reject IK solutions that collide (self or `collision.boxes`).
    pub reject_colliding: bool,
    pub collision: CollisionConfig,
    /// When the measured position is farther than this from every command of the last
    /// `joint_state_timeout_s` (the arm did not follow: stopped, blocked, or a controller switch;
    /// a state that is merely late is near one of them), stop within the limits, then hold where
    /// the arm is and restart from there.
    pub max_tracking_error_rad: f64,
    /// Twin deployment: halt (latched, until re-enabled) when the robot's state is stale or
    /// frozen or the robot stops following. With it on, `max_tracking_error_rad` halts too
    /// instead of restarting from the measured position.
    pub divergence: DivergenceConfig,
    /// Widest gripper opening (both fingers together).
    pub max_gripper_width_m: f64,
    pub start_enabled: bool,
}

impl Default for ControllerConfig {
    fn default() -> Self {
        Self {
            urdf_path: crate::panda::urdf_path(),
            limits_path: crate::panda::limits_path(),
            joint_prefix: "panda_".into(),
            rate_hz: 100.0,
            command_timeout_s: 0.2,
            joint_state_timeout_s: 0.25,
            commit_s: 0.01,
            end_margin_s: 0.5,
            position_margin_rad: 0.02,
            max_step_rad: 0.05,
            ik_mode: IkMode::Full,
            ik: IkConfig::default(),
            reject_colliding: true,
            collision: CollisionConfig::default(),
            max_tracking_error_rad: 0.3,
            divergence: DivergenceConfig::default(),
            max_gripper_width_m: 0.08,
            start_enabled: true,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Error)]
pub enum ControllerError {
    #[error("controller config: {0}")]
    Config(String),
}

/// Why an input was refused (the previous value stays in use).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum InputError {
    #[error("{what} contains NaN or infinity")]
    NonFinite { what: &'static str },
    #[error("target frame `{frame}` is not `{base}`: transform it first (unknown frame)")]
    UnknownFrame { frame: String, base: String },
    #[error("target orientation quaternion has norm {norm}, not 1")]
    BadQuaternion { norm: f64 },
    #[error("joint_states lacks joints {0:?}")]
    MissingJoints(Vec<String>),
    #[error("joint_states has {names} names but {positions} positions")]
    Mismatched { names: usize, positions: usize },
    #[error("gripper width {0} m is outside 0 ..= max_gripper_width_m")]
    GripperRange(f64),
}

/// Why a tick held or commanded nothing.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Reason {
    #[error("commanding is disabled")]
    Disabled,
    #[error("no joint_states received yet")]
    NoJointState,
    #[error("joint_states are stale ({age_s:.3} s old)")]
    StaleJointState { age_s: f64 },
    #[error("joint_states lack joints {0:?}")]
    MissingJoints(Vec<String>),
    #[error("no target received yet")]
    NoTarget,
    #[error("target is {age_s:.3} s old (command_timeout_s): holding position")]
    TargetTimeout { age_s: f64 },
    #[error("target stale, already holding")]
    AlreadyHeld,
    #[error("joint {joint} is {error_rad:.3} rad from every recent command: stopping, then holding where it is")]
    TrackingError { joint: usize, error_rad: f64 },
    #[error("IK failed, keeping the last safe command: {0}")]
    Ik(IkError),
    #[error("safety filter refused, keeping the last safe command: {0}")]
    Safety(SafetyError),
    #[error("halted: {0}; re-enable (~/enable true) to resume")]
    Halted(Halt),
}

/// One `trajectory_msgs/JointTrajectoryPoint` for the arm.
#[derive(Debug, Clone, PartialEq)]
pub struct TrajectoryPoint {
    pub positions: [f64; DOF],
    pub velocities: [f64; DOF],
    pub accelerations: [f64; DOF],
    pub time_from_start_s: f64,
}

/// An arm command: knots from `start_s` (the controller's clock; the message's header stamp),
/// the first at the start, the last at rest.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmTrajectory {
    pub start_s: f64,
    pub points: Vec<TrajectoryPoint>,
}

impl ArmTrajectory {
    /// The point whose knot starts the segment the robot plays at `t_s` (the last one at or
    /// before it): what the arm should be near.
    pub fn reference_at(&self, t_s: f64) -> Option<&TrajectoryPoint> {
        self.points
            .iter()
            .rev()
            .find(|p| self.start_s + p.time_from_start_s <= t_s)
            .or(self.points.first())
    }

    pub fn last(&self) -> Option<&TrajectoryPoint> {
        self.points.last()
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum ArmTick {
    Command(ArmTrajectory),
    Hold(ArmTrajectory, Reason),
    Nothing(Reason),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Tick {
    pub arm: ArmTick,
    /// A new gripper target to send (once).
    pub gripper: Option<GripperTarget>,
}

/// Gripper opening: total width and the matching position of each finger joint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GripperTarget {
    pub width_m: f64,
    pub finger_m: f64,
}

#[derive(Debug, Clone)]
struct Target {
    stamp_s: f64,
    pose: Isometry3<f64>,
    /// Counts the targets received: which one a remembered IK failure was for.
    seq: u64,
}

pub struct ControllerCore {
    cfg: ControllerConfig,
    solver: IkSolver<DOF>,
    safety: SafetyLimits,
    collision: Option<CollisionModel>,
    arm_joints: [String; DOF],
    dt: f64,
    enabled: bool,
    joints: Result<(f64, [f64; DOF]), Vec<String>>,
    have_joints: bool,
    target: Option<Target>,
    held_stale: bool,
    /// The plan the robot plays: the last command's knots (time, state), oldest first.
    plan: Vec<(f64, SafetyState)>,
    /// When the last command was sent.
    last_sent_s: Option<f64>,
    /// The target (`seq`) the last tick saw: a newer one may take an early tick.
    ticked_seq: u64,
    /// Commands of the last `joint_state_timeout_s`, for the tracking check.
    recent: VecDeque<(f64, [f64; DOF])>,
    gripper_pending: Option<GripperTarget>,
    ik_calls: u64,
    targets_received: u64,
    /// The target (by `seq`) whose full IK search failed, and why. The search is not run again
    /// for it: a failing search is all its restarts (65 x 64 iterations, milliseconds), which
    /// every 10 ms tick would spend on one unreachable target; the next target is solved.
    ik_failed: Option<(u64, IkError)>,
    monitor: DivergenceMonitor,
}

fn cfg_err(m: impl std::fmt::Display) -> ControllerError {
    ControllerError::Config(m.to_string())
}

impl ControllerCore {
    pub fn new(cfg: ControllerConfig) -> Result<Self, ControllerError> {
        let pos = |v: f64, n: &str| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(cfg_err(format!("{n} must be finite and > 0, got {v}")))
            }
        };
        pos(cfg.rate_hz, "rate_hz")?;
        pos(cfg.command_timeout_s, "command_timeout_s")?;
        pos(cfg.joint_state_timeout_s, "joint_state_timeout_s")?;
        pos(cfg.end_margin_s, "end_margin_s")?;
        if !(cfg.commit_s.is_finite() && cfg.commit_s >= 0.0) {
            return Err(cfg_err(format!(
                "commit_s must be finite and >= 0, got {}",
                cfg.commit_s
            )));
        }
        pos(cfg.max_gripper_width_m, "max_gripper_width_m")?;
        pos(cfg.max_tracking_error_rad, "max_tracking_error_rad")?;
        cfg.divergence.validate().map_err(cfg_err)?;
        if let IkMode::DlsStep { lambda } = cfg.ik_mode {
            pos(lambda, "ik_mode.lambda")?;
        }
        if cfg.joint_prefix.is_empty() || cfg.joint_prefix.contains(char::is_whitespace) {
            return Err(cfg_err(
                "joint_prefix must be a non-empty name such as `panda_`",
            ));
        }
        let model = UrdfModel::from_file(&cfg.urdf_path, &[]).map_err(cfg_err)?;
        let chain = model.chain(BASE_LINK, TCP_LINK).map_err(cfg_err)?;
        let dynl = JointDynLimits::from_file(&cfg.limits_path).map_err(cfg_err)?;
        if dynl.joint_names != chain.joint_names() {
            return Err(cfg_err(format!(
                "{} lists joints {:?}, the URDF chain has {:?}",
                cfg.limits_path.display(),
                dynl.joint_names,
                chain.joint_names()
            )));
        }
        let safety = SafetyLimits::new(SafetyConfig {
            lower_rad: chain.joints.iter().map(|j| j.limits.lower).collect(),
            upper_rad: chain.joints.iter().map(|j| j.limits.upper).collect(),
            position_margin_rad: cfg.position_margin_rad,
            max_vel_rad_s: chain.joints.iter().map(|j| j.limits.velocity).collect(),
            max_acc_rad_s2: dynl.max_acc_rad_s2.clone(),
            max_jerk_rad_s3: dynl.max_jerk_rad_s3.clone(),
            max_step_rad: cfg.max_step_rad,
        })
        .map_err(cfg_err)?;
        let mut ik_cfg = cfg.ik.clone();
        // IK answers must pass the filter's position limits.
        ik_cfg.limit_margin_rad = ik_cfg.limit_margin_rad.max(cfg.position_margin_rad);
        let solver =
            IkSolver::new(chain.to_arm::<DOF>().map_err(cfg_err)?, ik_cfg).map_err(cfg_err)?;
        let collision = if cfg.reject_colliding {
            Some(
                CollisionModel::new(&model, &chain, &cfg.collision, &crate::panda::READY)
                    .map_err(cfg_err)?,
            )
        } else {
            None
        };
        let p = &cfg.joint_prefix;
        let arm_joints = std::array::from_fn(|i| format!("{p}joint{}", i + 1));
        Ok(Self {
            dt: 1.0 / cfg.rate_hz,
            enabled: cfg.start_enabled,
            solver,
            safety,
            collision,
            arm_joints,
            joints: Err(Vec::new()),
            have_joints: false,
            target: None,
            held_stale: false,
            plan: vec![],
            last_sent_s: None,
            ticked_seq: 0,
            recent: VecDeque::new(),
            gripper_pending: None,
            ik_calls: 0,
            targets_received: 0,
            ik_failed: None,
            monitor: DivergenceMonitor::new(cfg.divergence.clone(), cfg.max_tracking_error_rad),
            cfg,
        })
    }

    /// Arm joint names in command order (`{prefix}joint1..7`).
    pub fn joint_names(&self) -> &[String; DOF] {
        &self.arm_joints
    }

    /// Finger joint names (`{prefix}finger_joint1/2`).
    pub fn finger_joint_names(&self) -> [String; 2] {
        let p = &self.cfg.joint_prefix;
        [format!("{p}finger_joint1"), format!("{p}finger_joint2")]
    }

    pub fn config(&self) -> &ControllerConfig {
        &self.cfg
    }

    /// Collision meshes left out under `collision.allow_missing_meshes`, for the node to warn
    /// about.
    pub fn skipped_meshes(&self) -> &[MeshError] {
        self.collision
            .as_ref()
            .map_or(&[], |c| c.skipped_meshes.as_slice())
    }

    pub fn enabled(&self) -> bool {
        self.enabled
    }

    /// Full IK searches run so far (a target whose search failed is not searched again).
    pub fn ik_searches(&self) -> u64 {
        self.ik_calls
    }

    /// The divergence monitor's halt, while it holds (until `set_enabled(true)`).
    pub fn halted(&self) -> Option<&Halt> {
        self.monitor.halted()
    }

    /// The robot's controller can now hear the commands (a subscription matched the command
    /// topic, a trajectory goal was accepted), or no longer can. On a new link the plan
    /// restarts from the measured position (what was sent before never arrived), and the
    /// divergence monitor judges following from then on.
    pub fn set_arm_linked(&mut self, linked: bool, now_s: f64) {
        if linked && !self.monitor.linked() {
            self.restart();
        }
        self.monitor.set_linked(linked, now_s);
    }

    /// The robot's side refused or aborted a command: halt as the divergence monitor does,
    /// until re-enabled.
    pub fn cell_fault(&mut self, reason: String) {
        self.monitor.fault(reason);
    }

    /// The enable/disable service. Re-enabling (also after a divergence halt) starts again from
    /// the measured position and waits for a target sent after it (as a ros2_control controller
    /// drops commands from before its activation): one from before may be for a world that
    /// changed meanwhile (the arm moved by hand, the twin reset to a new episode).
    pub fn set_enabled(&mut self, on: bool) {
        if on && (!self.enabled || self.monitor.halted().is_some()) {
            self.restart();
            self.target = None;
            self.held_stale = false;
            self.monitor.resume();
        }
        self.enabled = on;
    }

    /// A `sensor_msgs/JointState`: names and positions (other joints, such as the fingers, are
    /// ignored). Missing arm joints make the controller command nothing until a full one comes.
    pub fn on_joint_state(
        &mut self,
        stamp_s: f64,
        names: &[String],
        positions: &[f64],
    ) -> Result<(), InputError> {
        self.on_joint_state_sample(stamp_s, None, names, positions)
    }

    /// [`Self::on_joint_state`] with the message's own header stamp as well (`None` when the
    /// publisher leaves it zero): the divergence monitor treats a sample whose stamp did not
    /// advance as old (a frozen driver republishing its last state).
    pub fn on_joint_state_sample(
        &mut self,
        stamp_s: f64,
        header_stamp_s: Option<f64>,
        names: &[String],
        positions: &[f64],
    ) -> Result<(), InputError> {
        if names.len() != positions.len() {
            return Err(InputError::Mismatched {
                names: names.len(),
                positions: positions.len(),
            });
        }
        if !stamp_s.is_finite() {
            return Err(InputError::NonFinite {
                what: "joint_states stamp",
            });
        }
        let mut q = [0.0; DOF];
        let mut missing = Vec::new();
        for (i, want) in self.arm_joints.iter().enumerate() {
            match names.iter().position(|n| n == want) {
                Some(k) if positions[k].is_finite() => q[i] = positions[k],
                Some(_) => {
                    return Err(InputError::NonFinite {
                        what: "joint_states position",
                    })
                }
                None => missing.push(want.clone()),
            }
        }
        self.have_joints = true;
        if missing.is_empty() {
            self.monitor
                .on_sample(stamp_s, header_stamp_s.filter(|h| h.is_finite()));
            self.joints = Ok((stamp_s, q));
            Ok(())
        } else {
            self.joints = Err(missing.clone());
            Err(InputError::MissingJoints(missing))
        }
    }

    /// A target TCP pose (`geometry_msgs/PoseStamped`) already expressed in `frame`; only the
    /// base frame is accepted (the adapter transforms others with TF first).
    pub fn on_target(
        &mut self,
        stamp_s: f64,
        frame: &str,
        position: [f64; 3],
        quat_xyzw: [f64; 4],
    ) -> Result<(), InputError> {
        if !(stamp_s.is_finite()
            && position.iter().all(|v| v.is_finite())
            && quat_xyzw.iter().all(|v| v.is_finite()))
        {
            return Err(InputError::NonFinite {
                what: "target pose",
            });
        }
        if frame != BASE_LINK {
            return Err(InputError::UnknownFrame {
                frame: frame.to_string(),
                base: BASE_LINK.to_string(),
            });
        }
        let [x, y, z, w] = quat_xyzw;
        let norm = (x * x + y * y + z * z + w * w).sqrt();
        if (norm - 1.0).abs() > 1e-3 {
            return Err(InputError::BadQuaternion { norm });
        }
        let rot = UnitQuaternion::from_quaternion(Quaternion::new(w, x, y, z));
        self.targets_received += 1;
        self.target = Some(Target {
            stamp_s,
            pose: Isometry3::from_parts(Translation3::from(position), rot),
            seq: self.targets_received,
        });
        self.held_stale = false;
        Ok(())
    }

    /// Gripper opening (both fingers together, m); sent once on the next tick.
    pub fn on_gripper(&mut self, width_m: f64) -> Result<(), InputError> {
        if !width_m.is_finite() {
            return Err(InputError::NonFinite {
                what: "gripper width",
            });
        }
        if !(0.0..=self.cfg.max_gripper_width_m).contains(&width_m) {
            return Err(InputError::GripperRange(width_m));
        }
        self.gripper_pending = Some(GripperTarget {
            width_m,
            finger_m: width_m / 2.0,
        });
        Ok(())
    }

    /// Forget the plan: the next command starts from the measured position.
    fn restart(&mut self) {
        self.plan.clear();
        self.recent.clear();
    }

    /// The plan's knots the robot may already be playing when a command sent at `now_s`
    /// arrives: from the one at or before `now_s` through the end of the segment it plays at
    /// `now_s + commit_s` (the first knot at or after it). Empty without a plan.
    fn committed(&self, now_s: f64) -> Vec<(f64, SafetyState)> {
        let first = self
            .plan
            .iter()
            .rposition(|(t, _)| *t <= now_s)
            .unwrap_or(0);
        let rest = &self.plan[first.min(self.plan.len())..];
        let horizon = now_s + self.cfg.commit_s - 1e-9;
        // At rest from here on (the plan only holds): a new chain starts now, where it holds,
        // and holds through the commit horizon (a command arriving then finds it still there).
        if let Some((_, s)) = rest.first().filter(|(_, s)| s.is_at_rest()) {
            if rest.iter().all(|(_, r)| r == s) {
                return self.rest_chain(now_s, s);
            }
        }
        let end = rest
            .iter()
            .position(|(t, _)| *t >= horizon)
            .map_or(rest.len(), |k| k + 1);
        rest[..end].to_vec()
    }

    /// Knots at rest at `s` from `now_s` through the commit horizon: a command arriving within
    /// it finds the robot still holding there, so the motion it starts is played whole.
    fn rest_chain(&self, now_s: f64, s: &SafetyState) -> Vec<(f64, SafetyState)> {
        let horizon = now_s + self.cfg.commit_s - 1e-9;
        let mut chain = vec![(now_s, s.clone())];
        while chain.last().is_some_and(|(t, _)| *t < horizon) {
            let t = chain.last().map_or(now_s, |(t, _)| *t) + self.dt;
            chain.push((t, s.clone()));
        }
        chain
    }

    /// The command for `knots` (committed, then new, then the stop to rest), extended at rest
    /// to end `end_margin_s` after `now_s`; it becomes the plan.
    fn trajectory(&mut self, now_s: f64, mut knots: Vec<(f64, SafetyState)>) -> ArmTrajectory {
        if let Some((t_end, last)) = knots.last().cloned() {
            let end = now_s + self.cfg.end_margin_s;
            if t_end < end {
                let steps = ((end - t_end) / self.dt).ceil().max(1.0);
                knots.push((t_end + steps * self.dt, SafetyState::at_rest(&last.q)));
            }
        }
        let start_s = knots.first().map_or(now_s, |(t, _)| *t);
        let arr = |v: &[f64]| std::array::from_fn(|i| v[i]);
        let points = knots
            .iter()
            .map(|(t, s)| TrajectoryPoint {
                positions: arr(&s.q),
                velocities: arr(&s.qd),
                accelerations: arr(&s.qdd),
                time_from_start_s: t - start_s,
            })
            .collect();
        self.plan = knots;
        ArmTrajectory { start_s, points }
    }

    /// The committed knots (or the measured position at rest, without a plan) and, after
    /// them, `next` (the new knot from the last committed state) and the stop from it.
    fn planned(
        &mut self,
        now_s: f64,
        measured: &[f64; DOF],
        next: impl FnOnce(&Self, &SafetyState) -> Result<SafetyState, SafetyError>,
    ) -> Result<ArmTrajectory, SafetyError> {
        let mut knots = self.committed(now_s);
        if knots.is_empty() {
            let mut q = *measured;
            self.safety.clamp_position(&mut q);
            knots = self.rest_chain(now_s, &SafetyState::at_rest(&q));
        }
        let (t_last, last) = knots.last().cloned().expect("a knot");
        let n = next(self, &last)?;
        let stop = self.safety.stop(&n, self.dt)?;
        knots.push((t_last + self.dt, n));
        let t_next = t_last + self.dt;
        knots.extend(
            stop.into_iter()
                .enumerate()
                .map(|(k, s)| (t_next + (k + 1) as f64 * self.dt, s)),
        );
        Ok(self.trajectory(now_s, knots))
    }

    /// The plan from here on is the stop (the committed knots, then braking to rest).
    fn stop_plan(&mut self, now_s: f64, measured: &[f64; DOF]) -> Option<ArmTrajectory> {
        let dt = self.dt;
        self.planned(now_s, measured, |me, last| {
            Ok(match me.safety.stop(last, dt)?.into_iter().next() {
                Some(s) => s,
                None => last.clone(),
            })
        })
        .ok()
    }

    /// A hold: the stop from the committed knots, for `reason`; nothing before the first
    /// command (there is nothing to stop).
    fn hold(&mut self, now_s: f64, measured: &[f64; DOF], reason: Reason) -> Option<ArmTick> {
        if self.plan.is_empty() {
            return Some(ArmTick::Nothing(reason));
        }
        self.hold_at(now_s, measured, reason)
    }

    /// A hold from the committed knots, or at rest where the arm is without a plan.
    fn hold_at(&mut self, now_s: f64, measured: &[f64; DOF], reason: Reason) -> Option<ArmTick> {
        match self.stop_plan(now_s, measured) {
            Some(t) => Some(ArmTick::Hold(t, reason)),
            None => Some(ArmTick::Nothing(reason)),
        }
    }

    /// The joint and its error when `measured` is farther than `max_tracking_error_rad` from
    /// every recent command (each compared on its farthest joint), or from the last command when
    /// none is recent (it held for a while).
    fn tracking_error(&self, now_s: f64, measured: &[f64; DOF]) -> Option<(usize, f64)> {
        let since = now_s - self.cfg.joint_state_timeout_s;
        let mut recent = self
            .recent
            .iter()
            .filter(|(t, _)| *t >= since)
            .map(|(_, q)| q.as_slice())
            .peekable();
        let nearest = if recent.peek().is_some() {
            nearest_command(measured, recent)
        } else {
            nearest_command(
                measured,
                self.recent.back().iter().map(|(_, q)| q.as_slice()),
            )
        };
        nearest.filter(|(_, e)| *e > self.cfg.max_tracking_error_rad)
    }

    /// The plan still moves after `now_s` (not yet at rest where it ends).
    fn moving(&self, now_s: f64) -> bool {
        self.plan
            .iter()
            .any(|(t, s)| *t >= now_s - self.dt && !s.is_at_rest())
    }

    /// One control period at time `now_s` (same clock as the stamps).
    pub fn tick(&mut self, now_s: f64) -> Tick {
        // A regular tick always decides (`arm_tick` gives `None` only to early ticks).
        let arm = self
            .arm_tick(now_s, false)
            .unwrap_or(ArmTick::Nothing(Reason::NoTarget));
        self.commanded(now_s, &arm);
        let gripper = if self.enabled {
            self.gripper_pending.take()
        } else {
            None
        };
        Tick { arm, gripper }
    }

    /// A tick taken early, at `now_s`, because a target arrived after the last tick: it plans
    /// toward it at once instead of at the next period (the knots the robot may already play
    /// stay as they were). `None` when there is no new target, it is too soon after the last
    /// command, or the tick would not command it (holding or idle for any reason): the regular
    /// tick then runs as it would have, and decides.
    pub fn tick_on_target(&mut self, now_s: f64) -> Option<Tick> {
        let seq = self.target.as_ref()?.seq;
        if seq == self.ticked_seq {
            return None;
        }
        if let Some(t) = self.last_sent_s {
            let since = now_s - t;
            if since.is_nan() || since < MIN_EARLY_TICK * self.dt {
                return None;
            }
        }
        let arm = self.arm_tick(now_s, true)?;
        self.commanded(now_s, &arm);
        Some(Tick { arm, gripper: None })
    }

    /// Bookkeeping after a tick: the command history and the target it saw.
    fn commanded(&mut self, now_s: f64, arm: &ArmTick) {
        if let Some(t) = &self.target {
            self.ticked_seq = t.seq;
        }
        if let ArmTick::Command(traj) | ArmTick::Hold(traj, _) = arm {
            self.last_sent_s = Some(now_s);
            if let Some(p) = traj.reference_at(now_s) {
                self.monitor.on_command(now_s, &p.positions);
                let keep_after = now_s - self.cfg.joint_state_timeout_s;
                while self.recent.front().is_some_and(|(t, _)| *t < keep_after) {
                    self.recent.pop_front();
                }
                self.recent.push_back((now_s, p.positions));
            }
        }
    }

    /// The arm's part of a tick. `early`: an early tick, which gives `None` instead of anything
    /// but a command toward the new target or a hold because IK cannot reach it, before
    /// changing any state the regular tick would
    /// (it changes only what that tick's checks at `now_s` would: a divergence halt, the IK
    /// memo).
    fn arm_tick(&mut self, now_s: f64, early: bool) -> Option<ArmTick> {
        let idle = |reason: Reason| (!early).then_some(ArmTick::Nothing(reason));
        if !self.enabled {
            return idle(Reason::Disabled);
        }
        let (stamp, measured) = match &self.joints {
            Ok(j) => *j,
            Err(_) if !self.have_joints => return idle(Reason::NoJointState),
            Err(missing) => return idle(Reason::MissingJoints(missing.clone())),
        };
        if let Some(h) = self.monitor.halted() {
            return idle(Reason::Halted(h.clone()));
        }
        if let Some(h) = self.monitor.check_fresh(now_s) {
            return idle(Reason::Halted(h.clone()));
        }
        let age_s = now_s - stamp;
        if age_s.is_nan() || age_s > self.cfg.joint_state_timeout_s {
            if early {
                return None;
            }
            // Commanding from an old state could jump; the plan restarts from a fresh one. The
            // robot's controller plays the last command's stop meanwhile.
            self.restart();
            self.monitor.forget_commands();
            return Some(ArmTick::Nothing(Reason::StaleJointState { age_s }));
        }
        if let Some(h) = self
            .monitor
            .check_following(now_s, &measured, &self.arm_joints)
        {
            return idle(Reason::Halted(h.clone()));
        }
        let Some(target) = self.target.clone() else {
            return idle(Reason::NoTarget);
        };
        let t_age = now_s - target.stamp_s;
        if t_age.is_nan() || t_age > self.cfg.command_timeout_s {
            if early {
                return None;
            }
            if self.held_stale {
                return Some(ArmTick::Nothing(Reason::AlreadyHeld));
            }
            let reason = Reason::TargetTimeout { age_s: t_age };
            if !self.moving(now_s) {
                self.held_stale = true; // at rest: hold once
            }
            return self.hold(now_s, &measured, reason);
        }
        // With the divergence monitor on, it judges following (and halts) instead.
        let far = (!self.cfg.divergence.enabled)
            .then(|| self.tracking_error(now_s, &measured))
            .flatten();
        if let Some((joint, error_rad)) = far {
            if early {
                return None;
            }
            let reason = Reason::TrackingError { joint, error_rad };
            if self.moving(now_s) {
                // Stop first: a jump to the measured position would break the limits, and it
                // could be a late sample of an arm that does follow.
                return self.hold(now_s, &measured, reason);
            }
            self.restart();
            return self.hold_at(now_s, &measured, reason);
        }
        let from: [f64; DOF] = match self.committed(now_s).last() {
            Some((_, s)) => std::array::from_fn(|i| s.q[i]),
            None => {
                let mut q = measured;
                self.safety.clamp_position(&mut q);
                q
            }
        };
        let goal = match self.cfg.ik_mode {
            IkMode::Full => match &self.ik_failed {
                Some((seq, e)) if *seq == target.seq => Err(e.clone()),
                _ => {
                    self.ik_calls += 1;
                    let accept =
                        |q: &[f64; DOF]| self.collision.as_ref().is_none_or(|c| c.is_free(q));
                    let goal = self
                        .solver
                        .solve_checked(&target.pose, &from, self.ik_calls, &accept)
                        .map(|s| s.q);
                    if let Err(e) = &goal {
                        self.ik_failed = Some((target.seq, e.clone()));
                    }
                    goal
                }
            },
            IkMode::DlsStep { lambda } => self
                .solver
                .dls_step(&target.pose, &measured, lambda)
                .and_then(|q| match &self.collision {
                    Some(c) if !c.is_free(&q) => Err(IkError::Collision),
                    _ => Ok(q),
                }),
        };
        let goal = match goal {
            Ok(q) => q,
            // An early tick holds too: the new target cannot be reached, and stopping is the
            // command for it.
            Err(e) => return self.hold(now_s, &measured, Reason::Ik(e)),
        };
        let dt = self.dt;
        let planned = self.planned(now_s, &measured, |me, last| {
            me.safety.filter(last, &goal, dt).map(|c| c.state())
        });
        match planned {
            Ok(t) => Some(ArmTick::Command(t)),
            Err(_) if early => None,
            Err(e) => self.hold(now_s, &measured, Reason::Safety(e)),
        }
    }
}
