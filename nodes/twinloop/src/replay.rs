//! `twinloop replay IN.mcap [-o OUT.mcap]`: a recorded bag's sensor streams through the fusion,
//! policy and controller cores in one thread, without DDS, in bag order, on bag time.
//!
//! The live nodes' outputs depend on thread timing (fusion's approximate sync and its polling,
//! the controller's wall-clock tick, when each message happens to arrive). Here every input is
//! handled in the bag's order (log time), the cores' `now` is the message's log time, and the
//! controller ticks at `rate_hz` on that same bag time (a tick at T sees every message logged at
//! or before T). So the produced messages depend only on the bag's bytes: the same bag gives the
//! same commands, bit for bit, every time.
//!
//! Produced, under the live topic names: `/fusion/points`, `/policy/target_pose`,
//! `/policy/gripper_target`, `/panda_arm_controller/joint_trajectory`,
//! `/panda_gripper/joint_trajectory`. The bag's own messages on those topics are not inputs;
//! they are what the produced ones are compared with ("recorded"). With `-o` the output bag holds
//! every other input message unchanged (same log times) plus the produced ones, so replaying
//! the output bag must reproduce its recorded commands exactly (`--expect-recorded` fails
//! otherwise).
//!
//! Against a live recording, clouds and targets are compared by header stamp. Fusion poses the
//! self-filter's arm from the joint state at the camera set's stamp, live and here, so a live
//! cloud is reproduced byte for byte. The live policy reads, at each step, the newest inputs
//! that had arrived (which of the twin's part messages had, varies with load); it publishes
//! what each step read on `/policy/inputs` (`StepInputs`), and when the bag holds that, the
//! policy core here steps at the same stamps on exactly those inputs, waiting in bag order for
//! one logged after the record. Without it the policy steps at the live step stamps (its
//! recorded targets) on the newest inputs in bag order (`--own-schedule`: on its own clock).
//! Either way its episode memory starts and advances with the live one's. The live controller
//! ticks on the wall clock on whatever arrived last; it publishes what each tick took on
//! `/controller/inputs` (`TickInputs`), and when the bag holds that, the controller core here
//! ticks at the same times on the same inputs (the targets being the replayed policy's), so
//! the live commands come out again bit for bit. Without it (or with `--own-schedule`) the
//! controller ticks at `rate_hz` on bag time and the difference from the live commands is
//! reported.
//!
//! The node adapters' message handling is reused (their `extrinsics`, `robot_shapes`, `inputs`
//! and `part` modules); what is not: the fusion node's "fuse only the newest of a burst"
//! (each message is handled at once here, so there are no bursts) and the policy node's
//! wall-clock "quiet driver" check.

use crate::controller::TickInputs;
use crate::digest::Fnv;
use crate::fusion_node::{extrinsics, robot_shapes};
use crate::policy_node::{inputs, package_dir, part, roles, PolicyInfo};
use anyhow::{bail, Context as _, Result};
use clap::{ArgAction, Args};
use inputs::{joint_obs, CloudBuf, JointHistory, JointNames, StepClock, StepInputs};
use part::{PartInputs, PartTracker};
use std::collections::{BTreeMap, HashMap, HashSet, VecDeque};
use std::path::PathBuf;
use twinloop_bag::{BagMessage, BagReader, BagWriter, ChannelHandle, ReadFilter, WriterOptions};
use twinloop_fusion::{
    validate_camera_info, validate_color, validate_depth, ApproxSync, CameraFrame, FusionConfig,
    FusionPipeline, InputError, RawImage, RobotShape, SyncConfig, SyncEvent, BASE_FRAME,
};
use twinloop_msgs::*;
use twinloop_policy::{CloudRef, Observation, PolicyRunner};
use twinloop_robot::{ArmTick, ControllerConfig, ControllerCore};
use twinloop_runtime::tf::TfBuffer;
use twinloop_runtime::RosArgs;

const CLOUD: &str = "/fusion/points";
const TARGET: &str = "/policy/target_pose";
const GRIP_TARGET: &str = "/policy/gripper_target";
const ARM_CMD: &str = "/panda_arm_controller/joint_trajectory";
const GRIP_CMD: &str = "/panda_gripper/joint_trajectory";
const PRODUCED: [&str; 5] = [CLOUD, TARGET, GRIP_TARGET, ARM_CMD, GRIP_CMD];
const CAMERAS: [&str; 3] = ["top", "left", "right"];
/// The live controller's record of what each tick consumed (`TickInputs`).
const TICK_INPUTS: &str = "/controller/inputs";
/// How long a journal tick waits in bag time for the target it took.
const JOURNAL_WAIT_NS: i64 = 1_000_000_000;
/// Targets kept for the controller's journal to pick by stamp.
const JOURNAL_KEEP: usize = 4096;
/// The live policy's record of what each step read (`StepInputs`).
const STEP_INPUTS: &str = "/policy/inputs";
/// Which policy ran (`PolicyInfo`, latched).
const POLICY_INFO: &str = "/policy/info";
/// The policy replayed when neither `--policy` nor the bag names one.
const DEFAULT_POLICY: &str = "policies/expert";
/// With the policy's record, inputs are kept longer (its steps can be logged after them):
/// joint states (4 s at 1 kHz), clouds, GAPart snapshots and object joint states.
const STEP_KEEP_JOINTS: usize = 4096;
const STEP_KEEP_CLOUDS: usize = 64;
const STEP_KEEP_PARTS: (usize, usize) = (40, 1024);
const PAIR_TOLERANCE_NS: i64 = 1_000_000;
const PAIR_QUEUE: usize = 4;

#[derive(Args)]
pub struct ReplayArgs {
    /// The recorded bag (MCAP): cameras (color, aligned depth, camera_info), /tf_static (/tf),
    /// /joint_states, and for the expert /twin/task, /twin/gaparts, /twin/object_joint_states.
    pub bag: PathBuf,
    /// Write the input messages and the produced ones to this bag.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Policy package directory [default: the one the bag's `/policy/info` names (the live
    /// policy's), else policies/expert].
    #[arg(long)]
    pub policy: Option<String>,
    /// Fusion's self-filter [default: as the policy's manifest asks (`robot` on its points
    /// input), else on, as in sim.yaml and twin.yaml].
    #[arg(long, action = ArgAction::Set)]
    pub self_filter: Option<bool>,
    /// The policy's max_delay_s (log time minus the triggering stamp); 0: off. Not applied to
    /// the steps of a `/policy/inputs` record (the live policy published those).
    #[arg(long, default_value_t = 1.0)]
    pub max_delay_s: f64,
    /// Controller parameters as JSON, named as the node's (e.g. `{"rate_hz": 100}`).
    #[arg(long, default_value = "{}")]
    pub controller: String,
    /// Exit 1 unless the produced commands (and targets) equal those recorded in the bag byte
    /// for byte, in order.
    #[arg(long)]
    pub expect_recorded: bool,
    /// Step the policy on its own schedule (every control period from the bag's first driving
    /// message) and tick the controller at `rate_hz` on bag time, even when the bag holds the
    /// live nodes' records (`/policy/inputs`, `/controller/inputs`) or targets. By default the
    /// policy steps as its record says (else at the recorded targets' stamps) and the
    /// controller ticks as its record says, as the live nodes did.
    #[arg(long)]
    pub own_schedule: bool,
}

/// The produced messages of one topic: (log time, CDR).
#[derive(Default)]
struct Stream {
    msgs: Vec<(u64, Vec<u8>)>,
}

struct Out {
    writer: Option<BagWriter>,
    handles: HashMap<String, ChannelHandle>,
    produced: BTreeMap<&'static str, Stream>,
}

impl Out {
    fn emit<T: RosMessage>(&mut self, topic: &'static str, log_ns: i64, msg: &T) -> Result<()> {
        let cdr = to_cdr(msg)?;
        let t = log_ns.max(0) as u64;
        if let Some(w) = self.writer.as_mut() {
            let h = match self.handles.get(topic) {
                Some(h) => *h,
                None => {
                    let schema = twinloop_msgs::schema::ros2msg_schema(T::TYPE_NAME)?;
                    let h = w.add_topic(topic, T::TYPE_NAME, &schema, &[])?;
                    self.handles.insert(topic.to_string(), h);
                    h
                }
            };
            w.write(h, t, t, &cdr)?;
        }
        self.produced.entry(topic).or_default().msgs.push((t, cdr));
        Ok(())
    }
}

/// A camera's validated color + depth pair, posed, waiting for the other cameras.
struct Pending {
    color: Image,
    depth: Image,
    info: CameraInfo,
    base_t_optical: nalgebra::Isometry3<f64>,
}

fn raw(img: &Image) -> RawImage<'_> {
    RawImage {
        width: img.width,
        height: img.height,
        encoding: &img.encoding,
        is_bigendian: img.is_bigendian,
        step: img.step,
        data: &img.data,
        frame_id: img.header.frame_id.trim_start_matches('/'),
    }
}

impl Pending {
    fn frame(&self, stamp_ns: i64) -> Result<CameraFrame<'_>, InputError> {
        let depth = validate_depth(&raw(&self.depth))?;
        let color = validate_color(&raw(&self.color))?;
        let frame = self.info.header.frame_id.trim_start_matches('/');
        let k = validate_camera_info(self.info.width, self.info.height, &self.info.k, frame)?;
        CameraFrame::with_info_frame(depth, color, k, frame, self.base_t_optical, stamp_ns)
    }
}

#[derive(Default)]
struct Camera {
    info: Option<CameraInfo>,
    colors: VecDeque<Image>,
    depths: VecDeque<Image>,
}

fn stamp_ns(h: &Header) -> i64 {
    h.stamp.as_nanos()
}

/// Oldest color/depth pair within tolerance, dropping every image older than it (as the node).
fn take_pair(cam: &mut Camera) -> Option<(Image, Image)> {
    let (ci, di) = cam.colors.iter().enumerate().find_map(|(ci, c)| {
        let sc = stamp_ns(&c.header);
        cam.depths
            .iter()
            .position(|d| (stamp_ns(&d.header) - sc).abs() <= PAIR_TOLERANCE_NS)
            .map(|di| (ci, di))
    })?;
    cam.colors.drain(..ci);
    cam.depths.drain(..di);
    Some((cam.colors.pop_front()?, cam.depths.pop_front()?))
}

struct Replay {
    tfs: TfBuffer,
    // fusion
    cams: Vec<Camera>,
    sync: ApproxSync<Pending>,
    pipeline: FusionPipeline,
    robot: Option<robot_shapes::RobotShapes>,
    joints: robot_shapes::JointsByStamp,
    shapes: Vec<RobotShape>,
    cloud_data: Vec<u8>,
    // policy
    runner: PolicyRunner,
    expert: bool,
    reads_points: bool,
    names: JointNames,
    clock: StepClock,
    /// The live policy's step stamps (its recorded targets), when the policy follows them.
    live_steps: Option<HashSet<i64>>,
    history: JointHistory,
    cloud: CloudBuf,
    have_cloud: bool,
    /// The bag holds the live policy's `~/inputs`: step where it stepped, on what it read.
    step_journal: bool,
    /// Its steps waiting for an input they read (logged after the step's record).
    pending_steps: VecDeque<(i64, StepInputs)>,
    /// The newest clouds, for the steps of the record to pick by stamp.
    clouds: VecDeque<CloudBuf>,
    parts: PartTracker,
    indicator: Option<(PointStamped, [f64; 3])>,
    max_delay_ns: i64,
    // controller
    core: ControllerCore,
    period_ns: i64,
    next_tick_ns: Option<i64>,
    /// The bag holds the live controller's `~/inputs`: tick where it ticked, on what it took.
    journal: bool,
    journal_targets: BTreeMap<i64, PoseStamped>,
    /// Ticks of the journal waiting for a target they took: the recorder can log a tick before
    /// the message that made its target (two writers, no order between them).
    pending_ticks: VecDeque<(i64, TickInputs)>,
    /// What was dropped or skipped, by kind.
    problems: BTreeMap<String, u64>,
    ticks: u64,
    steps: u64,
}

impl Replay {
    /// The policy record's steps, in order, once every input each read is held (or the bag,
    /// now at `now_ns`, has moved `JOURNAL_WAIT_NS` past it; at the end, all of them).
    fn run_pending_steps(&mut self, now_ns: i64, at_end: bool, out: &mut Out) -> Result<()> {
        while let Some((logged_ns, took)) = self.pending_steps.front() {
            if !self.holds(took) && !at_end && now_ns < logged_ns + JOURNAL_WAIT_NS {
                break;
            }
            let (_, took) = self.pending_steps.pop_front().expect("front");
            self.journal_step(&took, now_ns, out)?;
        }
        Ok(())
    }

    fn part_inputs(took: &StepInputs) -> Option<PartInputs> {
        Some(PartInputs {
            joint_ns: took.object_joints_ns?,
            snapshot_ns: took.gaparts_ns?,
        })
    }

    /// Whether every input a recorded step read is here.
    fn holds(&self, took: &StepInputs) -> bool {
        took.joints_ns
            .is_none_or(|s| self.history.exact(s).is_some())
            && took
                .cloud_ns
                .is_none_or(|s| self.clouds.iter().any(|c| c.stamp_ns == s))
            && Self::part_inputs(took).is_none_or(|i| self.parts.observation_from(&i).is_ok())
    }

    /// A step of the live policy, repeated on the inputs it read (found by stamp); one not in
    /// the bag is replaced by the newest at or before the step's stamp, and counted.
    fn journal_step(&mut self, took: &StepInputs, now: i64, out: &mut Out) -> Result<()> {
        let step_ns = took.stamp_ns;
        let mut missing = false;
        let joints = took.joints_ns.map(|s| {
            self.history.exact(s).or_else(|| {
                missing = true;
                self.history.at(step_ns)
            })
        });
        let cloud = match took.cloud_ns {
            Some(s) => match self.clouds.iter().find(|c| c.stamp_ns == s) {
                Some(c) => Some(c.clone()),
                None => {
                    missing = true;
                    self.have_cloud.then(|| self.cloud.clone())
                }
            },
            None => None,
        };
        let part = match Self::part_inputs(took) {
            Some(i) => match self.parts.observation_from(&i) {
                Ok(p) => Some(p),
                Err(_) => {
                    missing = true;
                    self.parts.observation(step_ns).ok()
                }
            },
            None => None,
        };
        if missing {
            self.problem("policy: an input a live step read is not in the bag");
        }
        if self.expert && part.is_none() {
            self.problem("policy: no part state");
            return Ok(());
        }
        self.step_on(step_ns, now, joints.flatten(), cloud.as_ref(), part, out)
    }

    /// The journal's ticks, in order, once every target each took has been made again (or the
    /// bag, now at `now_ns`, has moved `JOURNAL_WAIT_NS` past it; at the end, all of them).
    /// Their commands are logged at `now_ns`.
    fn run_pending_ticks(&mut self, now_ns: i64, at_end: bool, out: &mut Out) -> Result<()> {
        while let Some((logged_ns, inputs)) = self.pending_ticks.front() {
            let ready = inputs
                .targets
                .iter()
                .all(|s| self.journal_targets.contains_key(s));
            if !ready && !at_end && now_ns < logged_ns + JOURNAL_WAIT_NS {
                break;
            }
            let (_, inputs) = self.pending_ticks.pop_front().expect("front");
            self.journal_tick(&inputs, now_ns, out)?;
        }
        Ok(())
    }

    /// A tick of the live controller, repeated: the joint states and targets it took (found by
    /// stamp), its gripper targets and enable calls, each at the tick's time, then the tick.
    fn journal_tick(&mut self, inputs: &TickInputs, log_ns: i64, out: &mut Out) -> Result<()> {
        let now_s = inputs.now_ns as f64 * 1e-9;
        for js in &inputs.joint_states {
            let header_s = (js.stamp_ns != 0).then_some(js.stamp_ns as f64 * 1e-9);
            if self
                .core
                .on_joint_state_sample(now_s, header_s, &js.names, &js.positions)
                .is_err()
            {
                self.problem("controller: joint_states rejected");
            }
        }
        for stamp in &inputs.targets {
            let Some(t) = self.journal_targets.get(stamp) else {
                self.problem("controller: a target it took was not produced");
                continue;
            };
            let frame = t.header.frame_id.trim_start_matches('/');
            match crate::controller::target_in_base(&t.pose, frame, &self.tfs) {
                Ok(iso) => self.target_to_core(now_s, &iso),
                Err(_) => self.problem("controller: target rejected"),
            }
        }
        for g in &inputs.gripper {
            if self.core.on_gripper(*g).is_err() {
                self.problem("controller: gripper target rejected");
            }
        }
        for on in &inputs.enable {
            self.core.set_enabled(*on);
        }
        if inputs.early {
            self.ticks += 1;
            match self.core.tick_on_target(now_s) {
                Some(tick) => self.emit_tick(&tick, inputs.now_ns, log_ns, out),
                None => Ok(()),
            }
        } else {
            self.tick(inputs.now_ns, log_ns, out)
        }
    }

    /// Whether the policy steps on a driving message stamped `stamp_ns`.
    fn due(&mut self, stamp_ns: i64) -> bool {
        match &self.live_steps {
            Some(live) => live.contains(&stamp_ns),
            None => self.clock.due(stamp_ns),
        }
    }

    fn problem(&mut self, key: impl Into<String>) {
        *self.problems.entry(key.into()).or_default() += 1;
    }

    /// A target pose, already in the base frame, to the controller core (as the node does).
    fn target_to_core(&mut self, now_s: f64, iso: &nalgebra::Isometry3<f64>) {
        let (q, t) = (iso.rotation, iso.translation.vector);
        let base = twinloop_robot::panda::BASE_LINK;
        let quat = [q.i, q.j, q.k, q.w];
        if self
            .core
            .on_target(now_s, base, [t.x, t.y, t.z], quat)
            .is_err()
        {
            self.problem("controller: target rejected");
        }
    }

    /// Controller ticks strictly before `until_ns` (a tick at T follows every message logged at
    /// or before T).
    fn tick_until(&mut self, until_ns: i64, out: &mut Out) -> Result<()> {
        let mut next = *self.next_tick_ns.get_or_insert(until_ns);
        while next < until_ns {
            self.tick(next, next, out)?;
            next += self.period_ns;
        }
        self.next_tick_ns = Some(next);
        Ok(())
    }

    /// One controller tick at clock time `now_ns`, its commands logged at `log_ns`.
    fn tick(&mut self, now_ns: i64, log_ns: i64, out: &mut Out) -> Result<()> {
        self.ticks += 1;
        let tick = self.core.tick(now_ns as f64 * 1e-9);
        self.emit_tick(&tick, now_ns, log_ns, out)
    }

    /// A tick's commands, stamped `now_ns`, logged at `log_ns`.
    fn emit_tick(
        &mut self,
        tick: &twinloop_robot::Tick,
        now_ns: i64,
        log_ns: i64,
        out: &mut Out,
    ) -> Result<()> {
        let header = Header::new(now_ns, "");
        let point = |tp: &twinloop_robot::TrajectoryPoint| JointTrajectoryPoint {
            positions: tp.positions.to_vec(),
            velocities: tp.velocities.to_vec(),
            time_from_start: twinloop_msgs::Duration::from_secs_f64(tp.time_from_start_s),
            ..Default::default()
        };
        let names = self.core.joint_names().to_vec();
        match &tick.arm {
            ArmTick::Command(tp) | ArmTick::Hold(tp, _) => {
                if let ArmTick::Hold(_, r) = &tick.arm {
                    self.problem(format!("controller holding: {}", reason_kind(r)));
                }
                out.emit(
                    ARM_CMD,
                    log_ns,
                    &JointTrajectory {
                        header: header.clone(),
                        joint_names: names,
                        points: vec![point(tp)],
                    },
                )?;
            }
            ArmTick::Nothing(_) => {}
        }
        if let Some(g) = tick.gripper {
            let finger = g.finger_m;
            out.emit(
                GRIP_CMD,
                log_ns,
                &JointTrajectory {
                    header,
                    joint_names: self.core.finger_joint_names().to_vec(),
                    points: vec![JointTrajectoryPoint {
                        positions: vec![finger, finger],
                        time_from_start: twinloop_msgs::Duration::from_secs_f64(0.1),
                        ..Default::default()
                    }],
                },
            )?;
        }
        Ok(())
    }

    fn on_message(&mut self, m: &BagMessage, out: &mut Out) -> Result<()> {
        let now = m.log_time_ns as i64;
        let topic: &str = &m.topic;
        match topic {
            "/tf" | "/tf_static" => {
                let tf: TFMessage = from_cdr(&m.data)?;
                if self.tfs.insert(&tf) > 0 {
                    self.problem("tf: bad transforms dropped");
                }
            }
            "/joint_states" => self.on_joint_state(from_cdr(&m.data)?, now, out)?,
            STEP_INPUTS if self.step_journal => {
                let s: StringMsg = from_cdr(&m.data)?;
                match serde_json::from_str::<StepInputs>(&s.data) {
                    Ok(took) => self.pending_steps.push_back((now, took)),
                    Err(_) => self.problem("policy: step inputs unreadable"),
                }
            }
            TICK_INPUTS if self.journal => {
                let s: StringMsg = from_cdr(&m.data)?;
                match serde_json::from_str::<TickInputs>(&s.data) {
                    Ok(inputs) => self.pending_ticks.push_back((now, inputs)),
                    Err(_) => self.problem("controller: tick inputs unreadable"),
                }
            }
            "/twin/point_indicator" | "/clicked_point" => {
                let p: PointStamped = from_cdr(&m.data)?;
                self.on_indicator(p);
            }
            "/twin/task" if self.expert => {
                let s: StringMsg = from_cdr(&m.data)?;
                match self.parts.on_task(&s.data) {
                    Ok(true) => self.runner.reset(),
                    Ok(false) => {}
                    Err(_) => self.problem("policy: task rejected"),
                }
            }
            "/twin/gaparts" if self.expert => {
                let ma: MarkerArray = from_cdr(&m.data)?;
                if !self.parts.on_gaparts(&ma).is_empty() {
                    self.problem("policy: GAPart markers skipped");
                }
            }
            "/twin/object_joint_states" if self.expert => {
                let js: JointState = from_cdr(&m.data)?;
                if self.parts.on_object_joints(&js).is_err() {
                    self.problem("policy: object joint state rejected");
                }
            }
            _ => {
                if let Some((ci, kind)) = camera_topic(topic) {
                    self.on_camera(ci, kind, m, now, out)?;
                }
            }
        }
        Ok(())
    }

    fn on_joint_state(&mut self, js: JointState, now: i64, out: &mut Out) -> Result<()> {
        let now_s = now as f64 * 1e-9;
        // fusion's self-filter
        if js.name.len() == js.position.len() {
            self.joints
                .push(stamp_ns(&js.header), &js.name, &js.position);
        } else {
            self.problem("fusion: joint_states dropped");
        }
        // controller (with the live controller's journal, the joint states it took come in it)
        let header_ns = stamp_ns(&js.header);
        let header_s = (header_ns != 0).then_some(header_ns as f64 * 1e-9);
        if !self.journal
            && self
                .core
                .on_joint_state_sample(now_s, header_s, &js.name, &js.position)
                .is_err()
        {
            self.problem("controller: joint_states rejected");
        }
        // policy
        match joint_obs(&js, &self.names) {
            Ok(j) => {
                self.history.push(header_ns, j);
                if !self.reads_points && !self.step_journal && self.due(header_ns) {
                    self.step(header_ns, now, out)?;
                }
            }
            Err(_) => self.problem("policy: joint state rejected"),
        }
        Ok(())
    }

    fn on_indicator(&mut self, m: PointStamped) {
        let p = [m.point.x, m.point.y, m.point.z];
        let frame = m.header.frame_id.trim_start_matches('/');
        let in_base = if !p.iter().all(|v| v.is_finite()) {
            None
        } else if frame.is_empty() || frame == BASE_FRAME {
            Some(p)
        } else {
            self.tfs.lookup(BASE_FRAME, frame).ok().map(|t| {
                let q = t * nalgebra::Point3::from(p);
                [q.x, q.y, q.z]
            })
        };
        let Some(p) = in_base else {
            self.problem("policy: indicator rejected");
            return;
        };
        if self.indicator.as_ref().is_none_or(|(old, _)| *old != m) {
            if self.indicator.is_some() {
                self.runner.reset();
            }
            self.indicator = Some((m, p));
        }
    }

    fn on_camera(
        &mut self,
        ci: usize,
        kind: CamTopic,
        m: &BagMessage,
        now: i64,
        out: &mut Out,
    ) -> Result<()> {
        match kind {
            CamTopic::Info => {
                let info: CameraInfo = from_cdr(&m.data)?;
                let frame = info.header.frame_id.trim_start_matches('/');
                if validate_camera_info(info.width, info.height, &info.k, frame).is_ok() {
                    self.cams[ci].info = Some(info);
                } else {
                    self.problem("fusion: camera_info dropped");
                }
                return Ok(());
            }
            CamTopic::Color | CamTopic::Depth => {
                let img: Image = from_cdr(&m.data)?;
                let ok = if kind == CamTopic::Depth {
                    validate_depth(&raw(&img)).is_ok()
                } else {
                    validate_color(&raw(&img)).is_ok()
                };
                if !ok {
                    self.problem("fusion: image dropped");
                    return Ok(());
                }
                let q = if kind == CamTopic::Depth {
                    &mut self.cams[ci].depths
                } else {
                    &mut self.cams[ci].colors
                };
                q.push_back(img);
                if q.len() > PAIR_QUEUE {
                    q.pop_front();
                }
            }
        }
        let mut events = Vec::new();
        while let Some((color, depth)) = take_pair(&mut self.cams[ci]) {
            let stamp = stamp_ns(&color.header);
            let Some(info) = self.cams[ci].info.clone() else {
                self.problem("fusion: pair without camera_info");
                continue;
            };
            let frame_id = color.header.frame_id.trim_start_matches('/').to_string();
            let Ok((base_t_optical, _)) =
                extrinsics::resolve(&self.tfs, BASE_FRAME, &frame_id, None)
            else {
                self.problem("fusion: pair without extrinsics");
                continue;
            };
            let pending = Pending {
                color,
                depth,
                info,
                base_t_optical,
            };
            if pending.frame(stamp).is_err() {
                self.problem("fusion: inconsistent pair");
                continue;
            }
            match self.sync.push(ci, stamp, pending, now) {
                Ok(ev) => events.extend(ev),
                Err(_) => self.problem("fusion: sync error"),
            }
        }
        events.extend(self.sync.poll(now));
        for ev in events {
            if let SyncEvent::Set(set) = ev {
                self.fuse(&set.frames, set.stamp_ns, now, out)?;
            }
        }
        Ok(())
    }

    fn fuse(
        &mut self,
        frames: &[(usize, i64, Pending)],
        set_stamp: i64,
        now: i64,
        out: &mut Out,
    ) -> Result<()> {
        if let Some(r) = self.robot.as_mut() {
            match self.joints.pose_at(set_stamp, r, &mut self.shapes) {
                Ok(true) => {}
                Ok(false) => self.problem("fusion: self-filter without a joint state"),
                Err(_) => self.problem("fusion: self-filter"),
            }
        }
        let frames: Vec<CameraFrame<'_>> = frames
            .iter()
            .filter_map(|(_, stamp, p)| p.frame(*stamp).ok())
            .collect();
        let shapes: &[RobotShape] = if self.robot.is_some() {
            &self.shapes
        } else {
            &[]
        };
        let cloud = match self.pipeline.run(&frames, shapes) {
            Ok(c) => c,
            Err(_) => {
                self.problem("fusion: no cloud for a set");
                return Ok(());
            }
        };
        let layout = cloud.pack_pointcloud2(&mut self.cloud_data);
        let msg = PointCloud2 {
            header: Header::new(set_stamp, BASE_FRAME),
            height: layout.height,
            width: layout.width,
            fields: layout
                .fields
                .iter()
                .map(|f| PointField {
                    name: f.name.into(),
                    offset: f.offset,
                    datatype: f.datatype,
                    count: f.count,
                })
                .collect(),
            is_bigendian: layout.is_bigendian,
            point_step: layout.point_step,
            row_step: layout.row_step,
            data: self.cloud_data.clone(),
            is_dense: layout.is_dense,
        };
        out.emit(CLOUD, now, &msg)?;
        if self.reads_points {
            match self.cloud.fill(&msg, BASE_FRAME) {
                Ok(()) => {
                    self.have_cloud = true;
                    if self.step_journal {
                        self.clouds.push_back(self.cloud.clone());
                        if self.clouds.len() > STEP_KEEP_CLOUDS {
                            self.clouds.pop_front();
                        }
                    } else if self.due(self.cloud.stamp_ns) {
                        self.step(self.cloud.stamp_ns, now, out)?;
                    }
                }
                Err(_) => {
                    self.have_cloud = false;
                    self.problem("policy: cloud rejected");
                }
            }
        }
        Ok(())
    }

    /// One policy step at `step_ns` (the triggering stamp), handled at log time `now`, on the
    /// newest inputs stamped at or before it.
    fn step(&mut self, step_ns: i64, now: i64, out: &mut Out) -> Result<()> {
        if self.max_delay_ns > 0 && now - step_ns > self.max_delay_ns {
            self.problem("policy: trigger too late (max_delay_s)");
            return Ok(());
        }
        let part = if self.expert {
            match self.parts.observation(step_ns) {
                Ok(p) => Some(p),
                Err(_) => {
                    self.problem("policy: no part state");
                    return Ok(());
                }
            }
        } else {
            None
        };
        let cloud = self.have_cloud.then(|| self.cloud.clone());
        let joints = self.history.at(step_ns);
        self.step_on(step_ns, now, joints, cloud.as_ref(), part, out)
    }

    /// One policy step on these inputs; its target and gripper go to the controller at once.
    fn step_on(
        &mut self,
        step_ns: i64,
        now: i64,
        joints: Option<twinloop_policy::JointObs>,
        cloud: Option<&CloudBuf>,
        part: Option<twinloop_policy::PartObservation>,
        out: &mut Out,
    ) -> Result<()> {
        let obs = Observation {
            cloud: cloud.map(|c| CloudRef {
                stamp_s: c.stamp_s,
                xyz_m: &c.xyz_m,
                rgb: &c.rgb,
            }),
            joints,
            indicator_m: self.indicator.as_ref().map(|(_, p)| *p),
            part: part.as_ref(),
        };
        let action = match self.runner.step(&obs, step_ns as f64 * 1e-9) {
            Ok(a) => a,
            Err(e) => {
                self.problem(format!(
                    "policy: no action ({})",
                    first_word(&e.to_string())
                ));
                return Ok(());
            }
        };
        let pose = Pose::from_isometry(&action.tcp_target);
        let (p, o) = (pose.position, pose.orientation);
        let values = [p.x, p.y, p.z, o.x, o.y, o.z, o.w, action.gripper_width_m];
        if !values.iter().all(|v| v.is_finite()) {
            self.problem("policy: non-finite action");
            return Ok(());
        }
        self.steps += 1;
        let target = PoseStamped {
            header: Header::new(step_ns, BASE_FRAME),
            pose,
        };
        out.emit(TARGET, now, &target)?;
        out.emit(
            GRIP_TARGET,
            now,
            &Float64 {
                data: action.gripper_width_m,
            },
        )?;
        if self.journal {
            // The live controller's journal says when it took this target.
            self.journal_targets.insert(step_ns, target);
            if self.journal_targets.len() > JOURNAL_KEEP {
                self.journal_targets.pop_first();
            }
            return Ok(());
        }
        // The controller gets what it would get over the wire.
        let now_s = now as f64 * 1e-9;
        match target.pose.to_isometry() {
            Some(iso) => self.target_to_core(now_s, &iso),
            None => self.problem("controller: target quaternion"),
        }
        if self.core.on_gripper(action.gripper_width_m).is_err() {
            self.problem("controller: gripper target rejected");
        }
        Ok(())
    }
}

fn first_word(s: &str) -> String {
    s.split([':', '('])
        .next()
        .unwrap_or_default()
        .trim()
        .to_string()
}

fn reason_kind(r: &twinloop_robot::Reason) -> String {
    format!("{r:?}")
        .split([' ', '(', '{'])
        .next()
        .unwrap_or_default()
        .to_string()
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum CamTopic {
    Color,
    Depth,
    Info,
}

/// The fusion node's default topics: `/camera_{name}/color/image_raw`,
/// `/camera_{name}/color/camera_info`, `/camera_{name}/aligned_depth_to_color/image_raw`.
fn camera_topic(topic: &str) -> Option<(usize, CamTopic)> {
    CAMERAS.iter().enumerate().find_map(|(i, name)| {
        let rest = topic.strip_prefix(&format!("/camera_{name}/"))?;
        let kind = match rest {
            "color/image_raw" => CamTopic::Color,
            "color/camera_info" => CamTopic::Info,
            "aligned_depth_to_color/image_raw" => CamTopic::Depth,
            _ => return None,
        };
        Some((i, kind))
    })
}

/// The live policy's `/policy/info` in the bag; `None` when it has none.
fn recorded_policy(reader: &BagReader) -> Result<Option<PolicyInfo>> {
    let filter = ReadFilter {
        topics: Some(vec![POLICY_INFO.to_string()]),
        ..Default::default()
    };
    let Some(m) = reader.messages(&filter)?.next() else {
        return Ok(None);
    };
    let s: StringMsg = from_cdr(&m?.data).with_context(|| format!("decoding {POLICY_INFO}"))?;
    serde_json::from_str(&s.data).map(Some).with_context(|| {
        format!(
            "the bag's {POLICY_INFO} is not a policy record: {:?}",
            s.data
        )
    })
}

/// Which policy this replay runs, against the one the bag says ran.
fn policy_line(running: &PolicyInfo, recorded: Option<&PolicyInfo>) -> String {
    let this = format!(
        "`{}` ({}, digest {}) from {}",
        running.name, running.kind, running.digest, running.package
    );
    match recorded {
        None => format!("policy: {this}; the bag does not say which policy ran (no {POLICY_INFO})"),
        Some(r) if r.digest == running.digest => {
            format!("policy: {this}, the one the bag's {POLICY_INFO} says ran")
        }
        Some(r) => format!(
            "policy: {this}, NOT the one that ran: the bag's {POLICY_INFO} says `{}` ({}, digest {}) from {}; the replayed targets are not the live policy's",
            r.name, r.kind, r.digest, r.package
        ),
    }
}

fn has_topic(reader: &BagReader, topic: &str) -> bool {
    reader.topics().any(|t| t.topic == topic)
}

/// The header stamps of every message on `topic`; `None` when there is none.
fn recorded_stamps(reader: &BagReader, topic: &str) -> Result<Option<HashSet<i64>>> {
    let filter = ReadFilter {
        topics: Some(vec![topic.to_string()]),
        ..Default::default()
    };
    let mut stamps = HashSet::new();
    for m in reader.messages(&filter)? {
        stamps.extend(cdr_header_stamp_ns(&m?.data));
    }
    Ok((!stamps.is_empty()).then_some(stamps))
}

/// The header stamp of a CDR message that starts with a std_msgs/Header (little-endian).
fn cdr_header_stamp_ns(cdr: &[u8]) -> Option<i64> {
    let le = matches!(cdr.get(..2)?, [0, 1] | [0, 3]);
    let word = |at: usize| -> Option<[u8; 4]> { cdr.get(at..at + 4)?.try_into().ok() };
    let (sec, nsec) = if le {
        (i32::from_le_bytes(word(4)?), u32::from_le_bytes(word(8)?))
    } else {
        (i32::from_be_bytes(word(4)?), u32::from_be_bytes(word(8)?))
    };
    Some(i64::from(sec) * 1_000_000_000 + i64::from(nsec))
}

/// Produced and recorded messages paired by header stamp: (recorded, paired, identical).
/// A live node publishes one message per input stamp (a cloud per camera set, a target per
/// driving message), so its outputs are compared with the replay's at the same stamps; stamps
/// one side skipped (a live node under load fuses only the newest set) are not pairs.
fn stamp_pairs(produced: &[(u64, Vec<u8>)], recorded: &[(u64, Vec<u8>)]) -> (usize, usize, usize) {
    let by_stamp: HashMap<i64, &[u8]> = produced
        .iter()
        .filter_map(|(_, b)| Some((cdr_header_stamp_ns(b)?, b.as_slice())))
        .collect();
    let (mut paired, mut same) = (0, 0);
    for (_, b) in recorded {
        if let Some(p) = cdr_header_stamp_ns(b).and_then(|s| by_stamp.get(&s)) {
            paired += 1;
            same += usize::from(*p == b.as_slice());
        }
    }
    (recorded.len(), paired, same)
}

/// Largest joint-position difference between each produced arm command and the recorded one
/// nearest in header stamp.
fn nearest_command_diff(produced: &[(u64, Vec<u8>)], recorded: &[(u64, Vec<u8>)]) -> Option<f64> {
    let decode = |v: &[(u64, Vec<u8>)]| -> Vec<(i64, Vec<f64>)> {
        v.iter()
            .filter_map(|(_, b)| from_cdr::<JointTrajectory>(b).ok())
            .filter_map(|m| Some((stamp_ns(&m.header), m.points.first()?.positions.clone())))
            .collect()
    };
    let (p, r) = (decode(produced), decode(recorded));
    if p.is_empty() || r.is_empty() {
        return None;
    }
    let mut worst: f64 = 0.0;
    for (s, q) in &p {
        let i = r.partition_point(|(t, _)| t < s);
        let near = [i.checked_sub(1), Some(i)]
            .into_iter()
            .flatten()
            .filter_map(|k| r.get(k))
            .min_by_key(|(t, _)| t.abs_diff(*s))?;
        let d = q
            .iter()
            .zip(&near.1)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        worst = worst.max(d);
    }
    Some(worst)
}

pub fn run(args: ReplayArgs, _ros: RosArgs) -> Result<()> {
    let reader =
        BagReader::open(&args.bag).with_context(|| format!("opening {}", args.bag.display()))?;
    // controller
    let ccfg: ControllerConfig = serde_json::from_str(&args.controller)
        .context("--controller: controller parameters as JSON")?;
    let core = ControllerCore::new(ccfg.clone()).context("controller config")?;
    // policy
    let recorded_policy = match recorded_policy(&reader) {
        Ok(info) => info,
        Err(e) if args.policy.is_some() => {
            println!("policy: {e:#} (ignored: --policy given)");
            None
        }
        Err(e) => return Err(e.context("pass --policy")),
    };
    let package = args
        .policy
        .clone()
        .or_else(|| recorded_policy.as_ref().map(|i| i.package.clone()))
        .unwrap_or_else(|| DEFAULT_POLICY.into());
    let dir = package_dir(&package);
    let runner = PolicyRunner::load(&dir)
        .map_err(|e| anyhow::anyhow!("{e}"))
        .with_context(|| match (&args.policy, &recorded_policy) {
            (None, Some(_)) => format!(
                "policy package {} (the bag's {POLICY_INFO} names it; pass --policy)",
                dir.display()
            ),
            _ => format!("policy package {}", dir.display()),
        })?;
    let manifest = runner.manifest().clone();
    let info = PolicyInfo::of(&package, &dir, &manifest)?;
    println!("{}", policy_line(&info, recorded_policy.as_ref()));
    let (expert, reads_points) = roles(&manifest);
    // fusion
    let self_filter = args.self_filter.or(manifest.self_filter()).unwrap_or(true);
    let robot = if self_filter {
        let path = twinloop_robot::panda::urdf_path();
        let model = twinloop_robot::UrdfModel::from_file(&path, &[])
            .with_context(|| format!("self-filter URDF {}", path.display()))?;
        Some(robot_shapes::RobotShapes::new(
            &model,
            BASE_FRAME,
            twinloop_robot::panda::TCP_LINK,
        )?)
    } else {
        None
    };
    let (t0, t1) = reader.time_bounds_ns();
    let step_journal = !args.own_schedule && has_topic(&reader, STEP_INPUTS);
    let mut st = Replay {
        tfs: TfBuffer::default(),
        cams: CAMERAS.iter().map(|_| Camera::default()).collect(),
        sync: ApproxSync::new(CAMERAS.len(), SyncConfig::default(), t0 as i64)?,
        pipeline: FusionPipeline::new(FusionConfig::default())?,
        robot,
        joints: robot_shapes::JointsByStamp::default(),
        shapes: vec![],
        cloud_data: vec![],
        runner,
        expert,
        reads_points,
        names: JointNames::new(&ccfg.joint_prefix),
        clock: StepClock::new(manifest.control_rate_hz),
        live_steps: if args.own_schedule {
            None
        } else {
            recorded_stamps(&reader, TARGET)?
        },
        history: if step_journal {
            JointHistory::keeping(STEP_KEEP_JOINTS)
        } else {
            JointHistory::default()
        },
        cloud: CloudBuf::default(),
        have_cloud: false,
        step_journal,
        pending_steps: VecDeque::new(),
        clouds: VecDeque::new(),
        parts: if step_journal {
            PartTracker::keeping(STEP_KEEP_PARTS.0, STEP_KEEP_PARTS.1)
        } else {
            PartTracker::default()
        },
        indicator: None,
        max_delay_ns: (args.max_delay_s * 1e9) as i64,
        core,
        period_ns: ((1e9 / ccfg.rate_hz).round() as i64).max(1),
        next_tick_ns: None,
        journal: !args.own_schedule && has_topic(&reader, TICK_INPUTS),
        journal_targets: BTreeMap::new(),
        pending_ticks: VecDeque::new(),
        problems: BTreeMap::new(),
        ticks: 0,
        steps: 0,
    };

    let mut writer = match &args.output {
        Some(p) => Some(
            BagWriter::create(p, WriterOptions::default())
                .with_context(|| format!("creating {}", p.display()))?,
        ),
        None => None,
    };
    let mut handles = HashMap::new();
    if let Some(w) = writer.as_mut() {
        for t in reader.topics() {
            if PRODUCED.contains(&t.topic.as_str()) {
                continue;
            }
            let h = w.add_topic_with_qos_yaml(
                &t.topic,
                &t.type_name,
                &t.schema_text,
                t.qos_yaml.clone(),
            )?;
            handles.insert(t.topic.clone(), h);
        }
    }
    let mut out = Out {
        writer,
        handles,
        produced: BTreeMap::new(),
    };
    let mut recorded: BTreeMap<String, Vec<(u64, Vec<u8>)>> = BTreeMap::new();
    let mut n_in = 0u64;
    let mut last = t0 as i64;
    for m in reader.messages(&ReadFilter::default())? {
        let m = m?;
        if PRODUCED.contains(&&*m.topic) {
            recorded
                .entry(m.topic.to_string())
                .or_default()
                .push((m.log_time_ns, m.data));
            continue;
        }
        n_in += 1;
        let now = m.log_time_ns as i64;
        if !st.journal {
            st.tick_until(now, &mut out)?;
        }
        if let (Some(w), Some(h)) = (out.writer.as_mut(), out.handles.get(&*m.topic)) {
            w.write(*h, m.log_time_ns, m.publish_time_ns, &m.data)?;
        }
        st.on_message(&m, &mut out)
            .with_context(|| format!("decoding a message of {}", m.topic))?;
        if st.step_journal {
            st.run_pending_steps(now, false, &mut out)?;
        }
        if st.journal {
            st.run_pending_ticks(now, false, &mut out)?;
        }
        last = now;
    }
    if st.step_journal {
        st.run_pending_steps(last, true, &mut out)?;
    }
    if st.journal {
        st.run_pending_ticks(last, true, &mut out)?;
    } else {
        st.tick_until(last + 1, &mut out)?;
    }
    if let Some(w) = out.writer.take() {
        w.finish()?;
    }

    println!(
        "replay: {n_in} input messages over {:.2} s of bag time; {} policy steps, {} controller ticks",
        t1.saturating_sub(t0) as f64 * 1e-9,
        st.steps,
        st.ticks
    );
    for (k, n) in &st.problems {
        println!("  skipped: {k}: {n}");
    }
    let mut mismatch = vec![];
    for topic in PRODUCED {
        let empty = Stream::default();
        let s = out.produced.get(topic).unwrap_or(&empty);
        let mut d = Fnv::new();
        for (t, b) in &s.msgs {
            d.eat(&t.to_le_bytes());
            d.eat(b);
        }
        println!(
            "produced {topic}: {} messages, digest {:016x}",
            s.msgs.len(),
            d.0
        );
        let Some(rec) = recorded.get(topic) else {
            println!("recorded {topic}: none in the bag");
            mismatch.push(format!("{topic}: none recorded"));
            continue;
        };
        let same_len = rec.len() == s.msgs.len();
        let first_diff = rec
            .iter()
            .zip(&s.msgs)
            .position(|((_, a), (_, b))| a != b)
            .or((!same_len).then_some(rec.len().min(s.msgs.len())));
        match first_diff {
            None => println!(
                "recorded {topic}: {} messages: identical to the produced ones, byte for byte",
                rec.len()
            ),
            Some(i) => {
                if topic == CLOUD || topic == TARGET || topic == ARM_CMD {
                    let (n, paired, same) = stamp_pairs(&s.msgs, rec);
                    println!(
                        "recorded {topic} by stamp: {n} messages, {paired} at a produced stamp, {same} of those identical byte for byte"
                    );
                }
                let near = if topic == ARM_CMD {
                    nearest_command_diff(&s.msgs, rec)
                        .map(|d| format!("; each produced command within {d:.4} rad of the recorded one nearest in stamp"))
                        .unwrap_or_default()
                } else {
                    String::new()
                };
                println!(
                    "recorded {topic}: {} messages: differ from the produced ones (first at #{i}){near}",
                    rec.len()
                );
                mismatch.push(format!("{topic}: differs at #{i}"));
            }
        }
    }
    if args.expect_recorded && !mismatch.is_empty() {
        bail!(
            "the produced messages are not the recorded ones: {}",
            mismatch.join(", ")
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn camera_topics_are_the_fusion_nodes_defaults() {
        assert_eq!(
            camera_topic("/camera_left/color/image_raw").map(|(i, _)| i),
            Some(1)
        );
        assert!(matches!(
            camera_topic("/camera_right/aligned_depth_to_color/image_raw"),
            Some((2, CamTopic::Depth))
        ));
        assert!(matches!(
            camera_topic("/camera_top/color/camera_info"),
            Some((0, CamTopic::Info))
        ));
        assert!(camera_topic("/camera_top/aligned_depth_to_color/camera_info").is_none());
        assert!(camera_topic("/camera_back/color/image_raw").is_none());
    }

    #[test]
    fn live_outputs_are_paired_by_header_stamp() {
        let pose = |stamp_ns: i64, x: f64| {
            let m = PoseStamped {
                header: Header::new(stamp_ns, "panda_link0"),
                pose: Pose {
                    position: Point { x, y: 0.0, z: 0.0 },
                    ..Default::default()
                },
            };
            let b = to_cdr(&m).unwrap();
            assert_eq!(cdr_header_stamp_ns(&b), Some(stamp_ns));
            (0u64, b)
        };
        let produced = [
            pose(1_500_000_000, 1.0),
            pose(2_000_000_000, 2.0),
            pose(3_000_000_000, 3.0),
        ];
        let recorded = [
            pose(2_000_000_000, 2.0),
            pose(2_500_000_000, 2.0),
            pose(3_000_000_000, 3.5),
        ];
        assert_eq!(stamp_pairs(&produced, &recorded), (3, 2, 1));
        assert_eq!(cdr_header_stamp_ns(&[0, 1, 0]), None);
    }

    #[test]
    fn digest_is_fnv1a_64() {
        let mut d = Fnv::new();
        d.eat(b"a");
        assert_eq!(d.0, 0xaf63_dc4c_8601_ec8c);
    }

    fn info(package: &str) -> PolicyInfo {
        let dir = package_dir(package);
        let m = PolicyRunner::load(&dir).unwrap().manifest().clone();
        PolicyInfo::of(package, &dir, &m).unwrap()
    }

    #[test]
    fn the_bag_says_which_policy_ran_and_replay_checks_it() {
        let (expert, student) = (info("policies/expert"), info("policies/student"));
        assert_eq!((&*expert.kind, &*student.kind), ("expert", "onnx"));
        assert_ne!(expert.digest, student.digest);
        let path =
            std::env::temp_dir().join(format!("twinloop_policy_info_{}.mcap", std::process::id()));
        let mut w = BagWriter::create(&path, WriterOptions::default()).unwrap();
        let schema = twinloop_msgs::schema::ros2msg_schema(StringMsg::TYPE_NAME).unwrap();
        let h = w
            .add_topic(POLICY_INFO, StringMsg::TYPE_NAME, &schema, &[])
            .unwrap();
        let data = serde_json::to_string(&student).unwrap();
        w.write(h, 1, 1, &to_cdr(&StringMsg { data }).unwrap())
            .unwrap();
        w.finish().unwrap();
        let recorded = recorded_policy(&BagReader::open(&path).unwrap()).unwrap();
        std::fs::remove_file(&path).unwrap();
        assert_eq!(recorded.as_ref(), Some(&student));
        assert!(policy_line(&student, recorded.as_ref())
            .contains("the one the bag's /policy/info says ran"));
        assert!(policy_line(&expert, recorded.as_ref()).contains("NOT the one that ran"));
        assert!(policy_line(&expert, None).contains("does not say which policy ran"));
    }

    #[test]
    fn live_commands_are_compared_by_nearest_stamp() {
        let cmd = |stamp_ns: i64, q: f64| {
            let m = JointTrajectory {
                header: Header::new(stamp_ns, ""),
                joint_names: vec!["j".into()],
                points: vec![JointTrajectoryPoint {
                    positions: vec![q],
                    ..Default::default()
                }],
            };
            (stamp_ns as u64, to_cdr(&m).unwrap())
        };
        let produced = [cmd(10, 1.0), cmd(20, 2.0)];
        let recorded = [cmd(9, 1.25), cmd(22, 2.5), cmd(100, 9.0)];
        let d = nearest_command_diff(&produced, &recorded).unwrap();
        assert!((d - 0.5).abs() < 1e-12, "{d}");
        assert!(nearest_command_diff(&produced, &[]).is_none());
    }
}
