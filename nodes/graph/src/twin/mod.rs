//! The twin node as a state machine around `twinloop_twin::World`: it steps the rapier world to
//! keep up with wall time (times `rate_factor`) and publishes what the real cell would:
//! `/joint_states`, `/tf`, three RealSense-style aligned RGB-D cameras (as render jobs for a
//! [`Renderer`], so a slow frame never stalls the joint-state stream), plus the twin's own
//! topics (object joints, GAPart boxes, point indicator, task progress and success).
//!
//! Modes: `sim` (the JointTrajectory commands drive the arm and fingers through physics) and
//! `twin` (the arm mirrors the real robot's joint states; commands only feed the tracking error).

pub mod drive;
pub mod gripper;
pub mod msgs;

use crate::action::{GoalId, GoalStatus};
use crate::interfaces;
use crate::log::Log;
use crate::BASE_FRAME;
use gripper::{GripperGoal, GripperLimits, GripperOut, GripperResult, GripperServer};
use serde::{Deserialize, Serialize};
use twinloop_common::NodeConfig;
use twinloop_msgs::*;
use twinloop_twin::camera::{self, RenderCache, RenderPrimitive};
use twinloop_twin::objects::JointType;
use twinloop_twin::world::ARM_DOF;
use twinloop_twin::{CameraConfig, EpisodeSpec, Intrinsics, Mode, Split, Task, World, WorldConfig};

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TwinNodeConfig {
    /// `sim` (physics moves the arm from the commands) or `twin` (mirror the real robot).
    pub mode: Mode,
    /// Episode: read at start and by `~/reset`.
    pub split: Split,
    pub object_index: i64,
    pub seed: i64,
    pub task: Task,
    pub physics_hz: f64,
    /// Simulated seconds per wall second (1 = real time).
    pub rate_factor: f64,
    /// The node owns time: publishes `/clock` and stamps everything with the twin's sim time.
    pub publish_clock: bool,
    pub clock_hz: f64,
    pub joint_state_hz: f64,
    pub tf_hz: f64,
    pub object_state_hz: f64,
    pub gaparts_hz: f64,
    pub status_hz: f64,
    /// 0 turns the cameras off.
    pub camera_hz: f64,
    pub camera_width_px: i64,
    pub camera_height_px: i64,
    pub render_threads: i64,
    /// The joint_trajectory_controller the twin serves in sim mode (`/name`: its
    /// `~/joint_trajectory` topic, `~/follow_joint_trajectory` action, `~/controller_state`);
    /// in twin mode it only reads the commands on the topic (its tracking error).
    pub arm_controller: String,
    /// The franka_gripper node the twin serves in sim mode (`~/move`, `~/grasp`, `~/homing`,
    /// `~/gripper_action`, `~/stop`, `~/joint_states`); in twin mode it mirrors the real
    /// gripper's `~/joint_states`.
    pub gripper: String,
    pub controller_state_hz: f64,
    /// Twin mode: the real robot's sensor_msgs/JointState.
    pub real_joint_states_topic: String,
    /// Twin mode: the real state is flagged stale after this long without a sample.
    pub stale_after_s: f64,
    /// Start simulating and streaming at once; false: publish only the episode's latched
    /// messages and wait for the first `~/reset` (so a recorder can match every stream first).
    pub autostart: bool,
    /// Publish the robot's URDF on `/robot_description` (latched), as robot_state_publisher
    /// does, so RViz and Foxglove draw the arm; false where the real cell's
    /// robot_state_publisher already does.
    pub robot_description: bool,
    pub world: WorldConfig,
}

impl Default for TwinNodeConfig {
    fn default() -> Self {
        TwinNodeConfig {
            mode: Mode::Sim,
            split: Split::Train,
            object_index: 1,
            seed: 0,
            task: Task::OpenDrawer,
            physics_hz: 1000.0,
            rate_factor: 1.0,
            publish_clock: false,
            clock_hz: 100.0,
            joint_state_hz: 200.0,
            tf_hz: 50.0,
            object_state_hz: 50.0,
            gaparts_hz: 10.0,
            status_hz: 10.0,
            camera_hz: 30.0,
            camera_width_px: 640,
            camera_height_px: 480,
            render_threads: 2,
            arm_controller: interfaces::ARM_CONTROLLER.into(),
            gripper: interfaces::GRIPPER.into(),
            controller_state_hz: 50.0,
            real_joint_states_topic: interfaces::REAL_JOINT_STATES.name.into(),
            stale_after_s: 0.2,
            autostart: true,
            robot_description: true,
            // The grasp assist on, as the expert and the student are evaluated (doors slip
            // out of a friction-only grasp partway through the arc).
            world: WorldConfig {
                grasp_assist: true,
                ..WorldConfig::default()
            },
        }
    }
}

impl TwinNodeConfig {
    pub fn world_config(&self) -> WorldConfig {
        WorldConfig {
            physics_hz: self.physics_hz,
            ..self.world.clone()
        }
    }

    pub fn episode(&self) -> EpisodeSpec {
        EpisodeSpec {
            split: self.split,
            object_index: self.object_index.max(0) as usize,
            seed: self.seed.max(0) as u64,
            task: self.task,
        }
    }

    pub fn intrinsics(&self) -> Intrinsics {
        Intrinsics::realsense(self.camera_width_px as u32, self.camera_height_px as u32)
    }
}

impl NodeConfig for TwinNodeConfig {
    fn validate(&self) -> Result<(), String> {
        self.world_config().validate().map_err(|e| e.to_string())?;
        if self.object_index < 0 || self.seed < 0 {
            return Err("object_index and seed must be >= 0".into());
        }
        if !(self.rate_factor.is_finite() && self.rate_factor > 0.0 && self.rate_factor <= 100.0) {
            return Err(format!(
                "rate_factor must be in (0, 100], got {}",
                self.rate_factor
            ));
        }
        for (what, hz) in [
            ("clock_hz", self.clock_hz),
            ("joint_state_hz", self.joint_state_hz),
            ("tf_hz", self.tf_hz),
            ("object_state_hz", self.object_state_hz),
            ("gaparts_hz", self.gaparts_hz),
            ("status_hz", self.status_hz),
        ] {
            if !(hz.is_finite() && hz > 0.0 && hz <= 1000.0) {
                return Err(format!("{what} must be in (0, 1000] Hz, got {hz}"));
            }
        }
        if !(self.camera_hz.is_finite() && (0.0..=120.0).contains(&self.camera_hz)) {
            return Err(format!(
                "camera_hz must be in [0, 120], got {}",
                self.camera_hz
            ));
        }
        if !(1..=1920).contains(&self.camera_width_px)
            || !(1..=1080).contains(&self.camera_height_px)
        {
            return Err("camera_width_px x camera_height_px must be within 1920 x 1080".into());
        }
        if !(1..=64).contains(&self.render_threads) {
            return Err("render_threads must be in 1..=64".into());
        }
        if !(self.stale_after_s.is_finite() && self.stale_after_s > 0.0) {
            return Err("stale_after_s must be > 0".into());
        }
        Ok(())
    }
}

/// Fires at a fixed rate on the sim clock; skips missed slots instead of bursting.
struct Every {
    period_s: f64,
    next_s: f64,
}

impl Every {
    fn new(hz: f64) -> Every {
        Every {
            period_s: 1.0 / hz,
            next_s: 0.0,
        }
    }
    fn due(&mut self, now_s: f64) -> bool {
        if now_s + 1e-9 < self.next_s {
            return false;
        }
        self.next_s += self.period_s;
        if self.next_s <= now_s {
            self.next_s = now_s + self.period_s;
        }
        true
    }
}

/// One render request: the scene at `stamp_ns`, for these cameras.
pub struct RenderJob {
    pub stamp_ns: i64,
    pub scene: Vec<RenderPrimitive>,
    pub rig: Vec<CameraConfig>,
}

/// One camera's rendered frame as its four topics carry it.
pub struct CameraMessages {
    /// The camera's index in the rig.
    pub camera: usize,
    pub info: CameraInfo,
    pub color: Image,
    pub depth: Image,
}

/// Renders jobs with a per-camera cache: fixed cameras re-cast only the tiles the arm or a
/// part moved in (bit-identical to a full render).
pub struct Renderer {
    threads: usize,
    seq: u64,
    caches: Vec<RenderCache>,
}

impl Renderer {
    pub fn new(threads: usize) -> Renderer {
        Renderer {
            threads: threads.max(1),
            seq: 0,
            caches: vec![],
        }
    }

    /// Every camera of the job; a camera that fails to render is a log line instead.
    pub fn render(&mut self, job: RenderJob) -> (Vec<CameraMessages>, Vec<Log>) {
        self.seq += 1;
        self.caches.resize_with(job.rig.len(), RenderCache::default);
        let (mut frames, mut logs) = (vec![], vec![]);
        for (i, (cam, cache)) in job.rig.iter().zip(&mut self.caches).enumerate() {
            match camera::render_cached(cam, &job.scene, self.threads, self.seq, cache) {
                Ok(f) => {
                    let header = Header::new(job.stamp_ns, msgs::optical_frame(&cam.name));
                    let info = msgs::camera_info(header.clone(), &cam.intrinsics);
                    let (color, depth) = msgs::images(header, f);
                    frames.push(CameraMessages {
                        camera: i,
                        info,
                        color,
                        depth,
                    });
                }
                Err(e) => logs.push(Log::warn("render", format!("camera {}: {e}", cam.name))),
            }
        }
        (frames, logs)
    }
}

/// What arrives for the twin.
#[derive(Clone, Debug)]
pub enum TwinIn {
    ArmCommand(JointTrajectory),
    /// A FollowJointTrajectory goal; answered with [`TwinOut::ArmGoalAccepted`].
    ArmGoal {
        id: GoalId,
        goal: Box<FollowJointTrajectoryGoal>,
    },
    ArmCancel(GoalId),
    /// A goal of one of the gripper's actions (ended with [`TwinOut::GripperGoalDone`]).
    GripperGoal {
        id: GoalId,
        goal: GripperGoal,
    },
    GripperCancel(GoalId),
    /// `~/stop`.
    GripperStop,
    /// Twin mode: the real robot's joint state (arm, and fingers if it has them).
    RealJointState(JointState),
    /// Twin mode: the real gripper's `~/joint_states`.
    RealGripperState(JointState),
    /// `~/reset`: start the episode `cfg` names (the node's current parameters) in its mode.
    Reset(Box<TwinNodeConfig>),
}

/// What the twin sends.
pub enum TwinOut {
    Clock(Clock),
    JointStates(JointState),
    Tf(TFMessage),
    TfStatic(TFMessage),
    ObjectJointStates(JointState),
    GaParts(MarkerArray),
    PointIndicator(PointStamped),
    Task(TaskInfo),
    /// The robot's URDF, once at start (when `robot_description` is on).
    RobotDescription(StringMsg),
    TaskSuccess(Bool),
    TaskProgress(Float64),
    /// The arm's controller's answer to a goal.
    ArmGoalAccepted {
        id: GoalId,
        accepted: bool,
    },
    ArmGoalDone {
        id: GoalId,
        status: GoalStatus,
        result: FollowJointTrajectoryResult,
    },
    GripperGoalDone {
        id: GoalId,
        status: GoalStatus,
        result: GripperResult,
    },
    GripperStopReply(String),
    ControllerState(Box<JointTrajectoryControllerState>),
    GripperJointStates(JointState),
    TrackingError(JointState),
    RealStateStale(Bool),
    /// The cameras' next frame, for the [`Renderer`].
    Render(RenderJob),
    /// The answer to a `~/reset`: the episode, or why it failed.
    ResetReply(Result<String, String>),
    Log(Log),
}

fn task_name(t: Task) -> &'static str {
    match t {
        Task::OpenDrawer => "open_drawer",
        Task::CloseDrawer => "close_drawer",
        Task::OpenDoor => "open_door",
        Task::CloseDoor => "close_door",
    }
}

/// The object's joints in `panda_link0`. Every generated joint's parent is the object's base
/// link, which stays where the episode placed it, so these hold for the whole episode.
fn joint_axes(world: &World) -> Vec<msgs::JointAxis> {
    let (Some(ann), Some(pose)) = (world.annotation(), world.object_pose()) else {
        return vec![];
    };
    ann.parts
        .iter()
        .filter_map(|p| p.joint.as_ref())
        .map(|j| {
            let axis = pose.rotation * nalgebra::Vector3::from(j.axis);
            let origin = pose * nalgebra::Point3::from(j.origin_m);
            let axis = axis.try_normalize(1e-12).unwrap_or(axis);
            msgs::JointAxis {
                name: j.name.clone(),
                revolute: j.joint_type == JointType::Revolute,
                origin_m: [origin.x, origin.y, origin.z],
                axis: [axis.x, axis.y, axis.z],
            }
        })
        .collect()
}

/// What `/twin/task` says about the current episode (None before the first episode), which
/// started at `stamp_ns`.
fn task_info(world: &World, cfg: &TwinNodeConfig, episode: u64, stamp_ns: i64) -> Option<TaskInfo> {
    let ann = world.annotation()?;
    let status = world.task_status()?;
    let part = ann.part(&status.part)?;
    let joint = part.joint.as_ref()?;
    Some(TaskInfo {
        stamp: Time::from_nanos(stamp_ns),
        episode,
        object_id: ann.id.clone(),
        split: cfg.split.name().into(),
        object_index: cfg.object_index.max(0) as u64,
        seed: cfg.seed.max(0) as u64,
        task: task_name(status.task).into(),
        target_part: part.name.clone(),
        handle: ann
            .handle_of(part)
            .map(|h| h.name.clone())
            .unwrap_or_default(),
        joint: joint.name.clone(),
        joint_type: match joint.joint_type {
            JointType::Prismatic => "prismatic",
            JointType::Revolute => "revolute",
        }
        .into(),
        lower: joint.lower,
        upper: joint.upper,
        target_motion: status.target,
        object_urdf: format!("assets/objects/{}/{}", ann.split.name(), ann.urdf),
        object_pose: Pose::from_isometry(&world.object_pose()?),
        start_position: world.start_position()?,
    })
}

/// The longest sim step one pass takes: beyond it the twin drops time rather than freezing the
/// streams to catch up.
const MAX_STEP_S: f64 = 0.05;

/// Rates of the periodic outputs, on the sim clock.
struct Schedule {
    joint_states: Every,
    controller_state: Every,
    tf: Every,
    object: Every,
    gaparts: Every,
    status: Every,
    clock: Every,
    camera: Every,
}

pub struct TwinNode {
    cfg: TwinNodeConfig,
    world: World,
    /// The arm's joint_trajectory_controller.
    drive: drive::ArmDrive,
    arm_names: Vec<String>,
    finger_names: [String; 2],
    every: Schedule,
    /// Seconds simulated since start, monotonic across resets.
    sim_s: f64,
    /// Wall time the pacing counts from, and the sim seconds paced since (both move when the
    /// twin drops time).
    wall0_ns: i64,
    paced_s: f64,
    /// Twin mode: when the real state last came (wall clock).
    last_real_ns: Option<i64>,
    rig: Vec<CameraConfig>,
    episode: u64,
    joints: Vec<msgs::JointAxis>,
    /// Simulating and streaming (from the start, or since the first reset without autostart).
    running: bool,
    gripper: GripperServer,
    arm_goal: Option<ArmGoal>,
    /// The robot's URDF text, as the world was built from it.
    urdf: String,
}

/// The FollowJointTrajectory goal the arm's controller executes.
struct ArmGoal {
    id: GoalId,
    /// When its trajectory ends, on the robot's clock.
    end_ns: i64,
    /// Per-joint limits (index, position tolerance); 0 or absent: unchecked, as in the JTC.
    path: Vec<(usize, f64)>,
    goal: Vec<(usize, f64)>,
    /// How long after the end the goal tolerance may take (0: no limit).
    goal_time_ns: i64,
}

impl ArmGoal {
    fn new(id: GoalId, g: &FollowJointTrajectoryGoal, names: &[String], now_ns: i64) -> ArmGoal {
        let t = &g.trajectory;
        let start = if t.header.stamp.as_nanos() == 0 {
            now_ns
        } else {
            t.header.stamp.as_nanos()
        };
        let end_ns = start + t.points.last().map_or(0, |p| p.time_from_start.as_nanos());
        let tol = |list: &[JointTolerance]| -> Vec<(usize, f64)> {
            list.iter()
                .filter(|j| j.position > 0.0)
                .filter_map(|j| {
                    names
                        .iter()
                        .position(|n| *n == j.name)
                        .map(|i| (i, j.position))
                })
                .collect()
        };
        ArmGoal {
            id,
            end_ns,
            path: tol(&g.path_tolerance),
            goal: tol(&g.goal_tolerance),
            goal_time_ns: g.goal_time_tolerance.as_nanos().max(0),
        }
    }
}

impl TwinNode {
    /// The world with its first episode; `wall_ns` (a monotonic clock) starts the pacing.
    /// The first call to [`TwinNode::poll`] publishes the episode's latched messages.
    pub fn new(cfg: TwinNodeConfig, wall_ns: i64) -> Result<(TwinNode, String), String> {
        let urdf_path = twinloop_twin::world::default_robot_urdf();
        let urdf = std::fs::read_to_string(&urdf_path)
            .map_err(|e| format!("{}: {e}", urdf_path.display()))?;
        let mut world = World::new(cfg.world_config(), &urdf).map_err(|e| e.to_string())?;
        let info = world
            .reset(cfg.episode())
            .map_err(|e| format!("first episode: {e}"))?;
        world.set_mode(cfg.mode);
        let prefix = &cfg.world.joint_prefix;
        let arm_names: Vec<String> = (1..=ARM_DOF).map(|i| format!("{prefix}joint{i}")).collect();
        let hello = format!(
            "twin ({:?} mode) episode {} {} #{} seed {} {:?}: target {}; physics {} Hz x{}, cameras {} Hz {}x{}{}",
            cfg.mode,
            info.object_id,
            cfg.split.name(),
            cfg.object_index,
            cfg.seed,
            cfg.task,
            info.target_part,
            cfg.physics_hz,
            cfg.rate_factor,
            cfg.camera_hz,
            cfg.camera_width_px,
            cfg.camera_height_px,
            if cfg.publish_clock { ", publishing /clock" } else { "" },
        ) + if cfg.autostart { "" } else { "; waiting for ~/reset to start" };
        let node = TwinNode {
            drive: drive::ArmDrive::new(&arm_names, &world),
            arm_names,
            finger_names: [
                format!("{prefix}finger_joint1"),
                format!("{prefix}finger_joint2"),
            ],
            every: Schedule {
                joint_states: Every::new(cfg.joint_state_hz),
                controller_state: Every::new(cfg.controller_state_hz),
                tf: Every::new(cfg.tf_hz),
                object: Every::new(cfg.object_state_hz),
                gaparts: Every::new(cfg.gaparts_hz),
                status: Every::new(cfg.status_hz),
                clock: Every::new(cfg.clock_hz),
                camera: Every::new(cfg.camera_hz.max(1e-3)),
            },
            world,
            sim_s: 0.0,
            wall0_ns: wall_ns,
            paced_s: 0.0,
            last_real_ns: None,
            rig: vec![],
            episode: 0,
            joints: vec![],
            running: cfg.autostart,
            gripper: GripperServer::new(GripperLimits::default()),
            arm_goal: None,
            urdf,
            cfg,
        };
        Ok((node, hello))
    }

    pub fn world(&self) -> &World {
        &self.world
    }

    /// The camera rig's names (fixed: one set of camera topics for the node's life).
    pub fn camera_names(&self) -> Vec<String> {
        camera::default_rig([0.0; 3], self.cfg.intrinsics())
            .into_iter()
            .map(|c| c.name)
            .collect()
    }

    /// How often the node should be polled: its fastest stream.
    pub fn poll_period_s(&self) -> f64 {
        1.0 / self.cfg.joint_state_hz.max(self.cfg.clock_hz)
    }

    fn stamp(&self, ros_ns: i64) -> i64 {
        if self.cfg.publish_clock {
            (self.sim_s * 1e9) as i64
        } else {
            ros_ns
        }
    }

    /// A new episode's latched messages: camera poses, point indicator, task.
    fn latch_episode(&mut self, cfg: &TwinNodeConfig, stamp_ns: i64, out: &mut Vec<TwinOut>) {
        self.episode += 1;
        self.joints = joint_axes(&self.world);
        if let Some(info) = task_info(&self.world, cfg, self.episode, stamp_ns) {
            out.push(TwinOut::Task(info));
        }
        let target = self.world.point_indicator().unwrap_or([0.6, 0.0, 0.3]);
        self.rig = camera::default_rig(target, cfg.intrinsics());
        out.push(TwinOut::TfStatic(msgs::camera_tf_static(
            &self.rig, stamp_ns,
        )));
        out.push(TwinOut::PointIndicator(PointStamped {
            header: Header::new(stamp_ns, BASE_FRAME),
            point: Point {
                x: target[0],
                y: target[1],
                z: target[2],
            },
        }));
    }

    /// One message, at `wall_ns` (monotonic) and `ros_ns` (the node's clock).
    pub fn on(&mut self, input: TwinIn, wall_ns: i64, ros_ns: i64, out: &mut Vec<TwinOut>) {
        let warn = |out: &mut Vec<TwinOut>, key: &str, text: String| {
            out.push(TwinOut::Log(Log::warn(key, text)));
        };
        match input {
            TwinIn::ArmCommand(m) => {
                let now = self.stamp(ros_ns);
                match self.drive.command(&drive::trajectory(&m), now) {
                    // A new trajectory on the topic replaces an executing goal's.
                    Ok(()) => self.preempt_arm_goal(out),
                    Err(e) => {
                        // As the joint_trajectory_controller: an error, and the command dropped.
                        let text = format!("Rejected the trajectory on the arm's controller: {e}");
                        out.push(TwinOut::Log(Log::error("arm", text)));
                    }
                }
            }
            TwinIn::ArmGoal { id, goal } => {
                let now = self.stamp(ros_ns);
                match self
                    .drive
                    .command(&drive::trajectory(&goal.trajectory), now)
                {
                    Ok(()) => {
                        self.preempt_arm_goal(out);
                        self.arm_goal = Some(ArmGoal::new(id, &goal, &self.arm_names, now));
                        out.push(TwinOut::ArmGoalAccepted { id, accepted: true });
                    }
                    Err(e) => {
                        let text =
                            format!("Rejected the trajectory goal on the arm's controller: {e}");
                        out.push(TwinOut::Log(Log::error("arm", text)));
                        out.push(TwinOut::ArmGoalAccepted {
                            id,
                            accepted: false,
                        });
                    }
                }
            }
            TwinIn::ArmCancel(id) => {
                if self.arm_goal.as_ref().is_some_and(|g| g.id == id) {
                    self.arm_goal = None;
                    // Canceled: the controller holds where the arm is.
                    self.drive.reset(&self.world);
                    out.push(arm_done(id, GoalStatus::Canceled, 0, "Goal canceled"));
                }
            }
            TwinIn::GripperGoal { id, goal } => {
                let mut g = vec![];
                let width = self.world.gripper_width();
                self.gripper.goal(id, goal, self.sim_s, width, &mut g);
                self.gripper_outputs(g, out);
            }
            TwinIn::GripperCancel(id) => {
                if self.gripper.active_id() == Some(id) {
                    let mut g = vec![];
                    self.gripper
                        .stop(self.world.gripper_width(), GoalStatus::Canceled, &mut g);
                    self.gripper_outputs(g, out);
                }
            }
            TwinIn::GripperStop => {
                let mut g = vec![];
                self.gripper
                    .stop(self.world.gripper_width(), GoalStatus::Aborted, &mut g);
                self.gripper_outputs(g, out);
                out.push(TwinOut::GripperStopReply("gripper stopped".into()));
            }
            TwinIn::RealGripperState(m) => {
                if self.world.mode() != Mode::Twin {
                    return;
                }
                match msgs::pick(
                    &self.finger_names,
                    &m.name,
                    &m.position,
                    "gripper joint_states",
                ) {
                    Ok(f) => {
                        if let Err(e) = self.world.mirror_fingers([f[0], f[1]]) {
                            warn(out, "real", format!("real gripper state rejected: {e}"));
                        }
                    }
                    Err(e) => warn(out, "real", format!("real gripper state rejected: {e}")),
                }
            }
            TwinIn::RealJointState(m) => {
                if self.world.mode() != Mode::Twin {
                    return;
                }
                let mirrored = msgs::mirror_positions(&m, &self.arm_names, &self.finger_names)
                    .and_then(|q| self.world.mirror_joints(&q).map_err(|e| e.to_string()));
                match mirrored {
                    Ok(()) => self.last_real_ns = Some(wall_ns),
                    Err(e) => warn(out, "real", format!("real joint state rejected: {e}")),
                }
            }
            TwinIn::Reset(cfg) => {
                let reply = match self.world.reset(cfg.episode()) {
                    Ok(info) => {
                        self.world.set_mode(cfg.mode);
                        self.drive.reset(&self.world);
                        // The new episode moved the arm and opened the hand under any goal.
                        if let Some(g) = self.arm_goal.take() {
                            out.push(arm_done(
                                g.id,
                                GoalStatus::Aborted,
                                INVALID_GOAL,
                                "episode reset",
                            ));
                        }
                        let mut g = vec![];
                        self.gripper.reset(self.world.gripper_width(), &mut g);
                        self.gripper_outputs(g, out);
                        self.last_real_ns = None;
                        if !self.running {
                            // The first episode starts now: pace from here.
                            self.running = true;
                            (self.wall0_ns, self.paced_s) = (wall_ns, 0.0);
                        }
                        let stamp = self.stamp(ros_ns);
                        self.latch_episode(&cfg, stamp, out);
                        let msg = format!(
                            "episode {} ({} #{}, seed {}, {:?}, {:?} mode): target {}",
                            info.object_id,
                            cfg.split.name(),
                            cfg.object_index,
                            cfg.seed,
                            cfg.task,
                            cfg.mode,
                            info.target_part
                        );
                        out.push(TwinOut::Log(Log::info(msg.clone())));
                        Ok(msg)
                    }
                    Err(e) => Err(format!("reset failed: {e}")),
                };
                out.push(TwinOut::ResetReply(reply));
            }
        }
    }

    /// A new command replaced the executing goal's trajectory: the goal ends canceled, as the
    /// joint_trajectory_controller ends a preempted goal.
    fn preempt_arm_goal(&mut self, out: &mut Vec<TwinOut>) {
        if let Some(g) = self.arm_goal.take() {
            out.push(arm_done(
                g.id,
                GoalStatus::Canceled,
                0,
                "Current goal cancelled due to new incoming action.",
            ));
        }
    }

    fn gripper_outputs(&mut self, g: Vec<GripperOut>, out: &mut Vec<TwinOut>) {
        for o in g {
            match o {
                GripperOut::Width(w) => {
                    let _ = self.world.set_gripper(w);
                }
                GripperOut::Done { id, status, result } => {
                    out.push(TwinOut::GripperGoalDone { id, status, result })
                }
                GripperOut::Refused(why) => out.push(TwinOut::Log(Log::error("gripper", why))),
            }
        }
    }

    /// The executing goal after a step at `now_ns`: a path tolerance broken aborts it; at its
    /// end it succeeds once within its goal tolerance (aborted if that takes longer than its
    /// goal time tolerance).
    fn check_arm_goal(&mut self, now_ns: i64, out: &mut Vec<TwinOut>) {
        let Some(g) = &self.arm_goal else {
            return;
        };
        let desired = self.drive.desired(&self.world, now_ns).positions;
        let measured = self.world.arm_q();
        let off = |list: &[(usize, f64)]| {
            list.iter()
                .find(|(i, tol)| {
                    desired
                        .get(*i)
                        .is_some_and(|d| (d - measured[*i]).abs() > *tol)
                })
                .map(|(i, _)| *i)
        };
        let (id, done) = (g.id, now_ns >= g.end_ns);
        if let Some(j) = off(&g.path).filter(|_| !done) {
            let text = format!(
                "Aborted due to path tolerance violation on {}",
                self.arm_names[j]
            );
            self.arm_goal = None;
            self.drive.reset(&self.world);
            out.push(arm_done(
                id,
                GoalStatus::Aborted,
                PATH_TOLERANCE_VIOLATED,
                &text,
            ));
            return;
        }
        if !done {
            return;
        }
        match off(&g.goal) {
            None => {
                self.arm_goal = None;
                out.push(arm_done(
                    id,
                    GoalStatus::Succeeded,
                    0,
                    "Goal successfully reached!",
                ));
            }
            Some(j) if g.goal_time_ns > 0 && now_ns > g.end_ns + g.goal_time_ns => {
                let text = format!(
                    "Aborted due to goal tolerance violation on {}",
                    self.arm_names[j]
                );
                self.arm_goal = None;
                out.push(arm_done(
                    id,
                    GoalStatus::Aborted,
                    GOAL_TOLERANCE_VIOLATED,
                    &text,
                ));
            }
            Some(_) => {}
        }
    }

    /// Steps the world to keep up with wall time and emits what is due.
    pub fn poll(&mut self, wall_ns: i64, ros_ns: i64, out: &mut Vec<TwinOut>) {
        if self.episode == 0 {
            if self.cfg.robot_description {
                out.push(TwinOut::RobotDescription(StringMsg {
                    data: self.urdf.clone(),
                }));
            }
            let (cfg, stamp) = (self.cfg.clone(), self.stamp(ros_ns));
            self.latch_episode(&cfg, stamp, out);
        }
        if !self.running {
            return;
        }
        let rate = self.cfg.rate_factor;
        let target_s = (wall_ns - self.wall0_ns) as f64 * 1e-9 * rate;
        let mut dt = target_s - self.paced_s;
        if dt > MAX_STEP_S {
            let text = format!(
                "physics fell {:.3} s behind real time x{rate}; dropping it",
                dt - MAX_STEP_S
            );
            out.push(TwinOut::Log(Log::warn("behind", text)));
            dt = MAX_STEP_S;
            self.wall0_ns = wall_ns - ((self.paced_s + dt) / rate * 1e9) as i64;
        }
        if dt > 0.0 {
            let t0 = self.stamp(ros_ns) - (dt * 1e9) as i64;
            let report = self.drive.step(&mut self.world, t0, dt);
            self.paced_s += dt;
            self.sim_s += report.physics_steps as f64 / self.cfg.physics_hz;
            if let Some(why) = report.blow_up {
                let text = format!(
                    "physics blew up ({why}); episode reset ({} faults so far)",
                    self.world.faults().0
                );
                out.push(TwinOut::Log(Log::error("blow_up", text)));
            }
        }
        if self.world.mode() == Mode::Sim {
            let mut g = vec![];
            let width = self.world.gripper_width();
            self.gripper.step(self.sim_s, width, &mut g);
            self.gripper_outputs(g, out);
            self.check_arm_goal(self.stamp(ros_ns), out);
        }
        self.publish_due(wall_ns, self.stamp(ros_ns), out);
    }

    fn publish_due(&mut self, wall_ns: i64, now_ns: i64, out: &mut Vec<TwinOut>) {
        if self.world.mode() == Mode::Sim && self.every.controller_state.due(self.sim_s) {
            let desired = self.drive.desired(&self.world, now_ns);
            out.push(TwinOut::ControllerState(Box::new(msgs::controller_state(
                now_ns,
                &self.arm_names,
                &desired,
                &self.world.robot_joint_state(),
            ))));
        }
        let (sim_s, world) = (self.sim_s, &self.world);
        if self.cfg.publish_clock && self.every.clock.due(sim_s) {
            out.push(TwinOut::Clock(Clock {
                clock: Time::from_nanos(now_ns),
            }));
        }
        if self.every.joint_states.due(sim_s) {
            out.push(TwinOut::JointStates(msgs::joint_state(
                now_ns,
                &world.robot_joint_state(),
            )));
            if world.mode() == Mode::Sim {
                out.push(TwinOut::GripperJointStates(msgs::gripper_joint_state(
                    now_ns,
                    &self.finger_names,
                    world.gripper_width(),
                )));
            }
        }
        if self.every.tf.due(sim_s) {
            out.push(TwinOut::Tf(msgs::link_tf(now_ns, &world.link_poses())));
        }
        // Boxes go out with an object joint state of the same stamp, so a reader can carry
        // them forward to a newer joint position (the boxes move rigidly with their joint).
        let gaparts_due = self.every.gaparts.due(sim_s);
        if self.every.object.due(sim_s) || gaparts_due {
            out.push(TwinOut::ObjectJointStates(msgs::joint_state(
                now_ns,
                &world.object_joint_state(),
            )));
        }
        if gaparts_due {
            let mut ma = msgs::gapart_markers(now_ns, &world.gapart_boxes());
            ma.markers.extend(msgs::joint_markers(now_ns, &self.joints));
            out.push(TwinOut::GaParts(ma));
        }
        if self.every.status.due(sim_s) {
            if let Some(s) = world.task_status() {
                out.push(TwinOut::TaskSuccess(Bool { data: s.success }));
                out.push(TwinOut::TaskProgress(Float64 { data: s.progress }));
            }
            if world.mode() == Mode::Twin {
                let stale_ns = (self.cfg.stale_after_s * 1e9) as i64;
                let stale = self.last_real_ns.is_none_or(|t| wall_ns - t > stale_ns);
                out.push(TwinOut::RealStateStale(Bool { data: stale }));
                if let Some(err) = world.tracking_error() {
                    out.push(TwinOut::TrackingError(JointState {
                        header: Header::new(now_ns, ""),
                        name: self.arm_names.clone(),
                        position: err.to_vec(),
                        ..Default::default()
                    }));
                }
            }
        }
        if self.cfg.camera_hz > 0.0 && self.every.camera.due(sim_s) {
            out.push(TwinOut::Render(RenderJob {
                stamp_ns: now_ns,
                scene: world.render_scene(),
                rig: self.rig.clone(),
            }));
        }
    }
}

fn arm_done(id: GoalId, status: GoalStatus, error_code: i32, text: &str) -> TwinOut {
    TwinOut::ArmGoalDone {
        id,
        status,
        result: FollowJointTrajectoryResult {
            error_code,
            error_string: text.into(),
        },
    }
}

use twinloop_msgs::follow_error::{GOAL_TOLERANCE_VIOLATED, INVALID_GOAL, PATH_TOLERANCE_VIOLATED};
