//! `twinloop twin`: the ROS adapter around `twinloop_twin::World`. Steps the rapier world in
//! real time (or at `rate_factor` times wall time) and publishes what the real cell would:
//! `/joint_states`, `/tf`, three RealSense-style aligned RGB-D cameras, plus the twin's own
//! topics (object joints, GAPart boxes, point indicator, task progress and success).
//!
//! Modes: `sim` (the JointTrajectory commands drive the arm and fingers through physics) and
//! `twin` (the arm mirrors the real robot's joint states; commands only feed the tracking error).
//! Rendering runs on its own thread so a slow frame never stalls the joint-state stream.

pub(crate) mod msgs;

use anyhow::{Context as _, Result};
use clap::Args;
use serde::{Deserialize, Serialize};
use std::sync::mpsc;
use std::time::{Duration, Instant};
use twinloop_msgs::*;
use twinloop_runtime::{qos, LogLevel, NodeConfig, Publisher, RosArgs, RosNode};
use twinloop_twin::camera::{self, RenderPrimitive};
use twinloop_twin::objects::JointType;
use twinloop_twin::world::ARM_DOF;
use twinloop_twin::{CameraConfig, EpisodeSpec, Intrinsics, Mode, Split, Task, World, WorldConfig};

pub const BASE_FRAME: &str = "panda_link0";

#[derive(Args)]
pub struct TwinArgs {}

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
    pub arm_command_topic: String,
    pub gripper_command_topic: String,
    /// Twin mode: the real robot's sensor_msgs/JointState.
    pub real_joint_states_topic: String,
    /// Twin mode: the real state is flagged stale after this long without a sample.
    pub stale_after_s: f64,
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
            arm_command_topic: "/panda_arm_controller/joint_trajectory".into(),
            gripper_command_topic: "/panda_gripper/joint_trajectory".into(),
            real_joint_states_topic: "/robot/joint_states".into(),
            stale_after_s: 0.2,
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
    fn world_config(&self) -> WorldConfig {
        WorldConfig {
            physics_hz: self.physics_hz,
            ..self.world.clone()
        }
    }

    fn episode(&self) -> EpisodeSpec {
        EpisodeSpec {
            split: self.split,
            object_index: self.object_index.max(0) as usize,
            seed: self.seed.max(0) as u64,
            task: self.task,
        }
    }

    fn intrinsics(&self) -> Intrinsics {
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
struct RenderJob {
    stamp_ns: i64,
    scene: Vec<RenderPrimitive>,
    rig: Vec<CameraConfig>,
}

struct CameraPubs {
    color: Publisher<Image>,
    color_info: Publisher<CameraInfo>,
    depth: Publisher<Image>,
    depth_info: Publisher<CameraInfo>,
}

/// The render thread: renders each job's cameras and publishes them; exits when the sender
/// goes away.
fn spawn_renderer(
    jobs: mpsc::Receiver<RenderJob>,
    pubs: Vec<CameraPubs>,
    threads: usize,
    log: twinloop_runtime::Logger,
) -> std::io::Result<std::thread::JoinHandle<()>> {
    std::thread::Builder::new()
        .name("twin-render".into())
        .spawn(move || {
            let mut seq = 0u64;
            // One per camera: fixed cameras re-cast only the tiles the arm or a part moved in.
            let mut caches = vec![camera::RenderCache::default(); pubs.len()];
            while let Ok(job) = jobs.recv() {
                seq += 1;
                for ((cam, p), cache) in job.rig.iter().zip(&pubs).zip(&mut caches) {
                    let frame = match camera::render_cached(cam, &job.scene, threads, seq, cache) {
                        Ok(f) => f,
                        Err(e) => {
                            log.throttled(
                                "render",
                                Duration::from_secs(2),
                                LogLevel::Warn,
                                &format!("camera {}: {e}", cam.name),
                            );
                            continue;
                        }
                    };
                    let header = Header::new(job.stamp_ns, msgs::optical_frame(&cam.name));
                    let info = msgs::camera_info(header.clone(), &cam.intrinsics);
                    let (color, depth) = msgs::images(header, frame);
                    let _ = p.color_info.publish(info.clone());
                    let _ = p.color.publish(color);
                    let _ = p.depth_info.publish(info);
                    let _ = p.depth.publish(depth);
                }
            }
        })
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

/// What `/twin/task` says about the current episode (None before the first episode).
fn task_info(world: &World, cfg: &TwinNodeConfig, episode: u64) -> Option<msgs::TaskInfo> {
    let ann = world.annotation()?;
    let status = world.task_status()?;
    let part = ann.part(&status.part)?;
    let joint = part.joint.as_ref()?;
    Some(msgs::TaskInfo {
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
    })
}

/// Everything published per episode: camera poses on `/tf_static`, the point indicator, the
/// task description; the joint axes go out with every GAPart marker array.
struct Latched {
    rig: Vec<CameraConfig>,
    tf_static: Publisher<TFMessage>,
    indicator: Publisher<PointStamped>,
    task: Publisher<StringMsg>,
    episode: u64,
    joints: Vec<msgs::JointAxis>,
}

impl Latched {
    fn publish(&mut self, world: &World, cfg: &TwinNodeConfig, stamp_ns: i64) {
        self.episode += 1;
        self.joints = joint_axes(world);
        if let Some(info) = task_info(world, cfg, self.episode) {
            if let Ok(data) = serde_json::to_string(&info) {
                let _ = self.task.publish(StringMsg { data });
            }
        }
        let target = world.point_indicator().unwrap_or([0.6, 0.0, 0.3]);
        self.rig = camera::default_rig(target, cfg.intrinsics());
        let _ = self
            .tf_static
            .publish(msgs::camera_tf_static(&self.rig, stamp_ns));
        let _ = self.indicator.publish(PointStamped {
            header: Header::new(stamp_ns, BASE_FRAME),
            point: Point {
                x: target[0],
                y: target[1],
                z: target[2],
            },
        });
    }
}

pub fn run(_args: TwinArgs, ros_args: RosArgs) -> Result<()> {
    let mut node: RosNode<TwinNodeConfig> =
        RosNode::new("twin", ros_args, TwinNodeConfig::default())?;
    let cfg = node.params.get();
    let mut world = World::with_default_robot(cfg.world_config()).context("twin world")?;
    let info = world.reset(cfg.episode()).context("first episode")?;
    world.set_mode(cfg.mode);
    let prefix = cfg.world.joint_prefix.clone();
    let arm_names: Vec<String> = (1..=ARM_DOF).map(|i| format!("{prefix}joint{i}")).collect();
    let finger_names = [
        format!("{prefix}finger_joint1"),
        format!("{prefix}finger_joint2"),
    ];

    let arm_sub = node.subscription::<JointTrajectory>(&cfg.arm_command_topic, qos::reliable())?;
    let grip_sub =
        node.subscription::<JointTrajectory>(&cfg.gripper_command_topic, qos::reliable())?;
    let real_sub =
        node.subscription::<JointState>(&cfg.real_joint_states_topic, qos::state_subscription())?;
    let js_pub = node.publisher::<JointState>("/joint_states", qos::command())?;
    let tf_pub = node.publisher::<TFMessage>("/tf", qos::command())?;
    let obj_pub = node.publisher::<JointState>("/twin/object_joint_states", qos::command())?;
    let gaparts_pub = node.publisher::<MarkerArray>("/twin/gaparts", qos::command())?;
    let success_pub = node.publisher::<Bool>("/twin/task_success", qos::command())?;
    let progress_pub = node.publisher::<Float64>("/twin/task_progress", qos::command())?;
    let tracking_pub = node.publisher::<JointState>("/twin/tracking_error", qos::command())?;
    let stale_pub = node.publisher::<Bool>("/twin/real_state_stale", qos::command())?;
    let clock_pub = if cfg.publish_clock {
        Some(node.publisher::<Clock>("/clock", qos::clock())?)
    } else {
        None
    };
    let mut latched = Latched {
        rig: vec![],
        tf_static: node.publisher::<TFMessage>("/tf_static", qos::latched())?,
        indicator: node.publisher::<PointStamped>("/twin/point_indicator", qos::latched())?,
        task: node.publisher::<StringMsg>("/twin/task", qos::latched())?,
        episode: 0,
        joints: vec![],
    };
    let reset_srv = node.server::<Trigger>("~/reset")?;

    let rig_names = camera::default_rig([0.0; 3], cfg.intrinsics());
    let (job_tx, job_rx) = mpsc::sync_channel::<RenderJob>(1);
    let mut renderer = None;
    if cfg.camera_hz > 0.0 {
        let mut pubs = vec![];
        for cam in &rig_names {
            let t = |s: &str| format!("/camera_{}/{s}", cam.name);
            pubs.push(CameraPubs {
                color: node.publisher(&t("color/image_raw"), qos::reliable_stream())?,
                color_info: node.publisher(&t("color/camera_info"), qos::reliable_stream())?,
                depth: node.publisher(
                    &t("aligned_depth_to_color/image_raw"),
                    qos::reliable_stream(),
                )?,
                depth_info: node.publisher(
                    &t("aligned_depth_to_color/camera_info"),
                    qos::reliable_stream(),
                )?,
            });
        }
        renderer = Some(spawn_renderer(
            job_rx,
            pubs,
            cfg.render_threads as usize,
            node.log.clone(),
        )?);
    }

    // The sim clock: seconds simulated since start, monotonic across resets.
    let mut sim_s = 0.0f64;
    let stamp = |node: &RosNode<TwinNodeConfig>, sim_s: f64| {
        if cfg.publish_clock {
            (sim_s * 1e9) as i64
        } else {
            node.now_ns()
        }
    };
    latched.publish(&world, &cfg, stamp(&node, sim_s));
    node.log.info(&format!(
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
    ));

    let mut js_every = Every::new(cfg.joint_state_hz);
    let mut tf_every = Every::new(cfg.tf_hz);
    let mut obj_every = Every::new(cfg.object_state_hz);
    let mut gap_every = Every::new(cfg.gaparts_hz);
    let mut status_every = Every::new(cfg.status_hz);
    let mut clock_every = Every::new(cfg.clock_hz);
    let mut cam_every = Every::new(cfg.camera_hz.max(1e-3));
    let loop_period = Duration::from_secs_f64(1.0 / cfg.joint_state_hz.max(cfg.clock_hz));
    // Longest sim step taken per loop pass: beyond it the twin drops time rather than
    // freezing the streams to catch up.
    let max_step_s = 0.05;
    let mut wall0 = Instant::now();
    let mut paced_s = 0.0f64;
    let mut last_real: Option<Instant> = None;
    let mut next = Instant::now();
    let warn = |node: &RosNode<TwinNodeConfig>, key: &str, msg: String| {
        node.log
            .throttled(key, Duration::from_secs(2), LogLevel::Warn, &msg)
    };

    while node.ok() {
        while let Ok(Some((m, _))) = arm_sub.take() {
            match msgs::arm_command(&m, &arm_names) {
                Ok((q, qd)) => {
                    if let Err(e) = world.set_arm_command(&q, &qd) {
                        warn(&node, "arm", format!("arm command rejected: {e}"));
                    }
                }
                Err(e) => warn(&node, "arm", format!("arm command rejected: {e}")),
            }
        }
        while let Ok(Some((m, _))) = grip_sub.take() {
            match msgs::gripper_width(&m, &finger_names) {
                Ok(w) => {
                    let _ = world.set_gripper(w);
                }
                Err(e) => warn(&node, "gripper", format!("gripper command rejected: {e}")),
            }
        }
        while let Ok(Some((m, _))) = real_sub.take() {
            if world.mode() != Mode::Twin {
                continue;
            }
            match msgs::mirror_positions(&m, &arm_names, &finger_names) {
                Ok(q) => match world.mirror_joints(&q) {
                    Ok(()) => last_real = Some(Instant::now()),
                    Err(e) => warn(&node, "real", format!("real joint state rejected: {e}")),
                },
                Err(e) => warn(&node, "real", format!("real joint state rejected: {e}")),
            }
        }
        while let Ok(Some((id, _))) = reset_srv.receive_request() {
            let cfg_now = node.params.get();
            let resp = match world.reset(cfg_now.episode()) {
                Ok(info) => {
                    world.set_mode(cfg_now.mode);
                    last_real = None;
                    latched.publish(&world, &cfg_now, stamp(&node, sim_s));
                    let msg = format!(
                        "episode {} ({} #{}, seed {}, {:?}, {:?} mode): target {}",
                        info.object_id,
                        cfg_now.split.name(),
                        cfg_now.object_index,
                        cfg_now.seed,
                        cfg_now.task,
                        cfg_now.mode,
                        info.target_part
                    );
                    node.log.info(&msg);
                    TriggerResponse {
                        success: true,
                        message: msg,
                    }
                }
                Err(e) => TriggerResponse {
                    success: false,
                    message: format!("reset failed: {e}"),
                },
            };
            let _ = reset_srv.send_response(id, resp);
        }

        // Keep up with wall time (times the rate factor).
        let target_s = wall0.elapsed().as_secs_f64() * cfg.rate_factor;
        let mut dt = target_s - paced_s;
        if dt > max_step_s {
            warn(
                &node,
                "behind",
                format!(
                    "physics fell {:.3} s behind real time x{}; dropping it",
                    dt - max_step_s,
                    cfg.rate_factor
                ),
            );
            dt = max_step_s;
            wall0 = Instant::now() - Duration::from_secs_f64((paced_s + dt) / cfg.rate_factor);
        }
        if dt > 0.0 {
            let report = world.step(dt);
            paced_s += dt;
            sim_s += report.physics_steps as f64 / cfg.physics_hz;
            if let Some(why) = report.blow_up {
                node.log.error(&format!(
                    "physics blew up ({why}); episode reset ({} faults so far)",
                    world.faults().0
                ));
            }
        }

        let now_ns = stamp(&node, sim_s);
        if let Some(p) = &clock_pub {
            if clock_every.due(sim_s) {
                let _ = p.publish(Clock {
                    clock: Time::from_nanos(now_ns),
                });
            }
        }
        if js_every.due(sim_s) {
            let _ = js_pub.publish(msgs::joint_state(now_ns, &world.robot_joint_state()));
        }
        if tf_every.due(sim_s) {
            let _ = tf_pub.publish(msgs::link_tf(now_ns, &world.link_poses()));
        }
        // Boxes go out with an object joint state of the same stamp, so a reader can carry
        // them forward to a newer joint position (the boxes move rigidly with their joint).
        let gaparts_due = gap_every.due(sim_s);
        if obj_every.due(sim_s) || gaparts_due {
            let _ = obj_pub.publish(msgs::joint_state(now_ns, &world.object_joint_state()));
        }
        if gaparts_due {
            let mut ma = msgs::gapart_markers(now_ns, &world.gapart_boxes());
            ma.markers
                .extend(msgs::joint_markers(now_ns, &latched.joints));
            let _ = gaparts_pub.publish(ma);
        }
        if status_every.due(sim_s) {
            if let Some(s) = world.task_status() {
                let _ = success_pub.publish(Bool { data: s.success });
                let _ = progress_pub.publish(Float64 { data: s.progress });
            }
            if world.mode() == Mode::Twin {
                let stale = last_real.is_none_or(|t| t.elapsed().as_secs_f64() > cfg.stale_after_s);
                let _ = stale_pub.publish(Bool { data: stale });
                if let Some(err) = world.tracking_error() {
                    let _ = tracking_pub.publish(JointState {
                        header: Header::new(now_ns, ""),
                        name: arm_names.clone(),
                        position: err.to_vec(),
                        ..Default::default()
                    });
                }
            }
        }
        if renderer.is_some() && cam_every.due(sim_s) {
            // A busy renderer skips this frame: the camera rate drops, nothing queues up.
            let _ = job_tx.try_send(RenderJob {
                stamp_ns: now_ns,
                scene: world.render_scene(),
                rig: latched.rig.clone(),
            });
        }

        next += loop_period;
        if !node.sleep_until(next) {
            break;
        }
        if Instant::now() > next + loop_period * 10 {
            next = Instant::now();
        }
    }
    drop(job_tx);
    if let Some(r) = renderer {
        let _ = r.join();
    }
    node.log.info("twin stopped");
    Ok(())
}
