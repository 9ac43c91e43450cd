//! The policy node as a state machine around `twinloop_policy::PolicyRunner`: the fused cloud,
//! joint states, the point indicator (and, for the expert, the twin's part state) in; the TCP
//! target (`/policy/target_pose`) and gripper opening (`/policy/gripper_target`) out.
//!
//! Steps are triggered by messages, not a timer: by each new cloud when the policy reads
//! points, else by joint states, at most once per control period by their stamps
//! ([`inputs::StepClock`]); a step's `now` is the triggering stamp and its other inputs are the
//! newest received stamped at or before it. Which ones those were goes out with every target
//! ([`PolicyOut::Inputs`], `~/inputs`), and [`PolicyNode::step_recorded`] repeats a step on
//! exactly those: `twinloop replay` reproduces the live targets, whatever order a recorder
//! logged the inputs in.

pub mod inputs;
pub mod part;

use crate::interfaces;
use crate::log::Log;
use crate::tf::TfBuffer;
use crate::BASE_FRAME;
use inputs::{joint_obs, CloudBuf, JointHistory, JointNames, StepClock};
use part::{PartInputs, PartTracker};
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use twinloop_common::{Fnv, NodeConfig};
use twinloop_msgs::twinloop::{optional_stamp, stamp_of};
use twinloop_msgs::*;
use twinloop_policy::manifest::{InputSource, Manifest, PolicyKind};
use twinloop_policy::{
    CloudRef, JointObs, Observation, PartObservation, PolicyError, PolicyRunner,
};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StepTrigger {
    /// `cloud` when the policy reads points, else `joint_states`.
    Auto,
    Cloud,
    JointStates,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PolicyNodeConfig {
    /// Policy package directory (`policy.toml` + model). Relative paths are tried from the
    /// working directory, then from the repository root.
    pub policy: String,
    pub trigger: StepTrigger,
    /// A triggering message older than this on the node's clock when it is stepped on is
    /// skipped as stale (the policy must not act on old data); 0 turns the check off.
    pub max_delay_s: f64,
    pub joint_prefix: String,
    pub topics: Topics,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Topics {
    /// sensor_msgs/PointCloud2 in `panda_link0` (x, y, z float32 + PCL rgb).
    pub cloud: String,
    pub joint_states: String,
    /// The gripper's own joint states (franka_gripper's `~/joint_states`): the opening when
    /// `/joint_states` carries no finger joints.
    pub gripper_joint_states: String,
    /// geometry_msgs/PointStamped, latched (the twin's); the newest of it and `clicked_point`
    /// is the indicator.
    pub indicator: String,
    /// geometry_msgs/PointStamped, volatile (RViz/Foxglove "Publish point").
    pub clicked_point: String,
    /// The expert's part state (the twin's topics).
    pub task: String,
    pub gaparts: String,
    pub object_joint_states: String,
    pub target_pose: String,
    pub gripper_target: String,
}

impl Default for Topics {
    fn default() -> Self {
        Topics {
            cloud: interfaces::CLOUD.name.into(),
            joint_states: interfaces::JOINT_STATES.name.into(),
            gripper_joint_states: interfaces::GRIPPER_JOINT_STATES.name.into(),
            indicator: interfaces::POINT_INDICATOR.name.into(),
            clicked_point: interfaces::CLICKED_POINT.name.into(),
            task: interfaces::TASK.name.into(),
            gaparts: interfaces::GAPARTS.name.into(),
            object_joint_states: interfaces::OBJECT_JOINT_STATES.name.into(),
            target_pose: interfaces::TARGET_POSE.name.into(),
            gripper_target: interfaces::GRIPPER_TARGET.name.into(),
        }
    }
}

impl Default for PolicyNodeConfig {
    fn default() -> Self {
        PolicyNodeConfig {
            policy: "policies/expert".into(),
            trigger: StepTrigger::Auto,
            max_delay_s: 1.0,
            joint_prefix: "panda_".into(),
            topics: Topics::default(),
        }
    }
}

impl NodeConfig for PolicyNodeConfig {
    fn validate(&self) -> Result<(), String> {
        if self.policy.trim().is_empty() {
            return Err("policy (package directory) is empty".into());
        }
        if !(self.max_delay_s.is_finite() && self.max_delay_s >= 0.0) {
            return Err(format!(
                "max_delay_s must be >= 0, got {}",
                self.max_delay_s
            ));
        }
        Ok(())
    }
}

/// A policy package directory: as given, else (relative and missing) under the repository root.
pub fn package_dir(p: &str) -> PathBuf {
    twinloop_common::find_in_repo(Path::new(p))
}

/// (the expert, reads points): the expert reads the twin's part state, a network that reads
/// points steps on clouds.
pub fn roles(manifest: &Manifest) -> (bool, bool) {
    match &manifest.policy {
        PolicyKind::Expert(_) => (true, false),
        PolicyKind::Onnx { inputs, .. } => (
            false,
            inputs
                .iter()
                .any(|i| matches!(i.source, InputSource::Points { .. })),
        ),
    }
}

/// What `~/info` says: which package runs, named as the `policy` parameter names it, with a
/// digest of its manifest and model (the same name can hold other weights).
pub fn policy_info(package: &str, dir: &Path, manifest: &Manifest) -> Result<PolicyInfo, String> {
    let mut files = vec![dir.join(twinloop_policy::manifest::MANIFEST_FILE)];
    let kind = match &manifest.policy {
        PolicyKind::Expert(_) => "expert",
        PolicyKind::Onnx { model, .. } => {
            files.push(dir.join(model));
            "onnx"
        }
    };
    let mut d = Fnv::new();
    for f in files {
        d.eat(&std::fs::read(&f).map_err(|e| format!("reading {}: {e}", f.display()))?);
    }
    Ok(PolicyInfo {
        name: manifest.name.clone(),
        kind: kind.into(),
        package: package.into(),
        digest: format!("{:016x}", d.0),
    })
}

/// What arrives for the policy.
#[derive(Clone, Debug)]
pub enum PolicyIn {
    Cloud(PointCloud2),
    JointState(JointState),
    /// The gripper's `~/joint_states` (the opening when `/joint_states` lacks the fingers).
    GripperState(JointState),
    /// The twin's indicator (latched) or a clicked point: the newest is the indicator.
    Indicator(PointStamped),
    Task(TaskInfo),
    GaParts(MarkerArray),
    ObjectJoints(JointState),
    Tf(TFMessage),
    /// `~/reset`: clear the episode memory; answered with [`PolicyOut::ResetReply`].
    Reset,
}

#[derive(Clone, Debug, PartialEq)]
pub enum PolicyOut {
    Target(PoseStamped),
    Gripper(Float64),
    /// What the step that made the target read (`~/inputs`).
    Inputs(PolicyStepInputs),
    Latency(PolicyStepTiming),
    ResetReply(String),
    Log(Log),
}

/// How steps are scheduled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stepping {
    /// On driving messages, as the live node does.
    Live,
    /// Only through [`PolicyNode::step_recorded`] (a replay of a bag with `~/inputs`): inputs
    /// are kept longer, since a record can be logged well after what it read.
    Recorded,
}

/// Point indicators kept for recorded steps to pick by stamp.
const INDICATORS_KEPT: usize = 8;
/// What a live node keeps: clouds, joint states, box snapshots and object joint states.
const LIVE_KEEP: (usize, usize, (usize, usize)) = (4, 128, (4, 256));
/// What a replay on records keeps: 64 clouds, 4 s of 1 kHz joint states.
const RECORDED_KEEP: (usize, usize, (usize, usize)) = (64, 4096, (40, 1024));

pub struct PolicyNode {
    runner: PolicyRunner,
    manifest: Manifest,
    expert: bool,
    on_cloud: bool,
    stepping: Stepping,
    names: JointNames,
    /// The newest opening the gripper's own joint states gave.
    gripper_width: Option<f64>,
    clock: StepClock,
    joints: JointHistory,
    clouds: VecDeque<CloudBuf>,
    keep_clouds: usize,
    parts: PartTracker,
    tfs: TfBuffer,
    /// The newest point indicators (message, in the base frame), oldest first.
    indicators: VecDeque<(PointStamped, [f64; 3])>,
    /// The next step starts from a cleared episode memory.
    pending_reset: bool,
    /// Driving stamps due for a step.
    due: Vec<i64>,
    /// When the driver last brought data (`None`: never).
    last_driver_ns: Option<i64>,
    started_ns: i64,
    max_delay_ns: i64,
    published: u64,
}

impl PolicyNode {
    /// A node running `runner` (loaded from the package the config names).
    pub fn new(
        runner: PolicyRunner,
        cfg: &PolicyNodeConfig,
        stepping: Stepping,
        now_ns: i64,
    ) -> PolicyNode {
        let manifest = runner.manifest().clone();
        let (expert, reads_points) = roles(&manifest);
        let on_cloud = match cfg.trigger {
            StepTrigger::Auto => reads_points,
            StepTrigger::Cloud => true,
            StepTrigger::JointStates => false,
        };
        let (clouds, joints, parts) = match stepping {
            Stepping::Live => LIVE_KEEP,
            Stepping::Recorded => RECORDED_KEEP,
        };
        PolicyNode {
            clock: StepClock::new(manifest.control_rate_hz),
            runner,
            manifest,
            expert,
            on_cloud,
            stepping,
            names: JointNames::new(&cfg.joint_prefix),
            gripper_width: None,
            joints: JointHistory::keeping(joints),
            clouds: VecDeque::new(),
            keep_clouds: clouds,
            parts: PartTracker::keeping(parts.0, parts.1),
            tfs: TfBuffer::default(),
            indicators: VecDeque::new(),
            pending_reset: false,
            due: vec![],
            last_driver_ns: None,
            started_ns: now_ns,
            max_delay_ns: (cfg.max_delay_s * 1e9) as i64,
            published: 0,
        }
    }

    pub fn manifest(&self) -> &Manifest {
        &self.manifest
    }

    pub fn is_expert(&self) -> bool {
        self.expert
    }

    /// Whether clouds drive the steps (else joint states do).
    pub fn steps_on_clouds(&self) -> bool {
        self.on_cloud
    }

    /// Whether the policy reads the cloud at all.
    pub fn reads_points(&self) -> bool {
        roles(&self.manifest).1
    }

    /// The episode memory is cleared before the next step (which records that it was).
    fn reset(&mut self, why: String, out: &mut Vec<PolicyOut>) {
        self.pending_reset = true;
        out.push(PolicyOut::Log(Log::info(why)));
    }

    /// One message, received at `now_ns` (the node's clock).
    pub fn on(&mut self, input: PolicyIn, now_ns: i64, out: &mut Vec<PolicyOut>) {
        let warn = |out: &mut Vec<PolicyOut>, key: &str, text: String| {
            out.push(PolicyOut::Log(Log::warn(key, text)));
        };
        match input {
            PolicyIn::Tf(m) => {
                self.tfs.insert(&m);
            }
            PolicyIn::Indicator(m) => match self.indicator_in_base(&m) {
                // A new indicator is a new episode (the twin publishes one per reset).
                Ok(p) if self.indicators.back().is_none_or(|(old, _)| *old != m) => {
                    if !self.indicators.is_empty() {
                        self.reset(
                            format!(
                                "new point indicator ({:.3}, {:.3}, {:.3}): episode reset",
                                p[0], p[1], p[2]
                            ),
                            out,
                        );
                    }
                    self.indicators.push_back((m, p));
                    if self.indicators.len() > INDICATORS_KEPT {
                        self.indicators.pop_front();
                    }
                }
                Ok(_) => {}
                Err(e) => warn(out, "indicator", format!("indicator rejected: {e}")),
            },
            PolicyIn::Task(info) if self.expert => match self.parts.on_task(&info) {
                Ok(true) => self.reset("new task on /twin/task: episode reset".into(), out),
                Ok(false) => {}
                Err(e) => warn(out, "task", format!("task rejected: {e}")),
            },
            PolicyIn::GaParts(m) if self.expert => {
                let bad = self.parts.on_gaparts(&m);
                if !bad.is_empty() {
                    let text = format!("GAPart markers skipped: {}", bad.join("; "));
                    warn(out, "gaparts", text);
                }
            }
            PolicyIn::ObjectJoints(m) if self.expert => {
                if let Err(e) = self.parts.on_object_joints(&m) {
                    warn(
                        out,
                        "object_joints",
                        format!("object joint state rejected: {e}"),
                    );
                }
            }
            PolicyIn::Task(_) | PolicyIn::GaParts(_) | PolicyIn::ObjectJoints(_) => {}
            PolicyIn::GripperState(m) => {
                if let Some(w) = inputs::gripper_width(&m, &self.names) {
                    self.gripper_width = Some(w);
                }
            }
            PolicyIn::JointState(m) => match joint_obs(&m, &self.names, self.gripper_width) {
                Ok(j) => {
                    let stamp = m.header.stamp.as_nanos();
                    self.joints.push(stamp, j);
                    if !self.on_cloud {
                        self.driver(stamp, now_ns);
                    }
                }
                Err(e) => warn(out, "joint_states", format!("joint state rejected: {e}")),
            },
            PolicyIn::Cloud(m) => {
                let mut buf = if self.clouds.len() >= self.keep_clouds {
                    self.clouds.pop_front().unwrap_or_default()
                } else {
                    CloudBuf::default()
                };
                match buf.fill(&m, BASE_FRAME) {
                    Ok(()) => {
                        let stamp = buf.stamp_ns;
                        self.clouds.push_back(buf);
                        if self.on_cloud {
                            self.driver(stamp, now_ns);
                        }
                    }
                    Err(e) => {
                        self.clouds.clear();
                        warn(out, "cloud", format!("point cloud rejected: {e}"));
                    }
                }
            }
            PolicyIn::Reset => {
                self.reset("episode reset (~/reset)".into(), out);
                out.push(PolicyOut::ResetReply(
                    "policy episode memory cleared".into(),
                ));
            }
        }
    }

    fn driver(&mut self, stamp: i64, now_ns: i64) {
        self.last_driver_ns = Some(now_ns);
        if self.stepping == Stepping::Live && self.clock.due(stamp) {
            self.due.push(stamp);
        }
    }

    fn driver_name(&self) -> &'static str {
        if self.on_cloud {
            "point cloud"
        } else {
            "joint states"
        }
    }

    /// Runs the steps that are due, then checks that the driver still brings data (a quiet
    /// driver clears what it brought, so nothing stale is acted on).
    pub fn poll(&mut self, now_ns: i64, out: &mut Vec<PolicyOut>) {
        for stamp in std::mem::take(&mut self.due) {
            self.step_live(stamp, now_ns, out);
        }
        if self.stepping == Stepping::Recorded {
            return;
        }
        let since = self.last_driver_ns.unwrap_or(self.started_ns);
        let quiet_s = (now_ns - since) as f64 * 1e-9;
        if quiet_s
            > self
                .manifest
                .max_input_age_s
                .max(2.0 * self.runner.period_s())
        {
            let why = match self.last_driver_ns {
                Some(_) => format!("no new {} for {quiet_s:.1} s", self.driver_name()),
                None => format!("no {} received yet", self.driver_name()),
            };
            out.push(PolicyOut::Log(Log::warn(
                "quiet",
                format!("not publishing: {why}"),
            )));
            if self.on_cloud {
                self.clouds.clear();
            } else {
                self.joints.clear();
            }
        }
    }

    /// A live step at `stamp` on the newest inputs stamped at or before it.
    fn step_live(&mut self, stamp: i64, now_ns: i64, out: &mut Vec<PolicyOut>) {
        if self.max_delay_ns > 0 && now_ns - stamp > self.max_delay_ns {
            let text = format!(
                "not publishing: the {} stamped {:.3} s arrived {:.3} s late (max_delay_s {})",
                self.driver_name(),
                stamp as f64 * 1e-9,
                (now_ns - stamp) as f64 * 1e-9,
                self.max_delay_ns as f64 * 1e-9
            );
            out.push(PolicyOut::Log(Log::warn("delay", text)));
            return;
        }
        let part = if self.expert {
            match self
                .parts
                .inputs_at(stamp)
                .and_then(|i| Ok((self.parts.observation_from(&i)?, i)))
            {
                Ok(p) => Some(p),
                Err(e) => {
                    let text = format!("not publishing: no part state ({e})");
                    out.push(PolicyOut::Log(Log::warn("part", text)));
                    return;
                }
            }
        } else {
            None
        };
        let joint = self.joints.at_stamped(stamp);
        let cloud = self.clouds.len().checked_sub(1);
        let indicator = self.indicators.len().checked_sub(1);
        // Cleared once a step with the reset is recorded: a step that fails after clearing
        // the memory clears it again in the next one, which is what a replay does.
        let reset = self.pending_reset;
        self.step_on(stamp, reset, indicator, joint, cloud, part, out);
    }

    /// Whether every input a recorded step read is held (else its replay waits, or falls back).
    pub fn holds(&self, rec: &PolicyStepInputs) -> bool {
        stamp_of(&rec.joint_state).is_none_or(|s| self.joints.exact(s).is_some())
            && stamp_of(&rec.cloud).is_none_or(|s| self.clouds.iter().any(|c| c.stamp_ns == s))
            && record_parts(rec).is_none_or(|i| self.parts.observation_from(&i).is_ok())
    }

    /// Repeats a recorded step (`~/inputs`) on the inputs it read, found by stamp; one that is
    /// not held is replaced by the newest at or before the step's stamp, with a log line.
    pub fn step_recorded(&mut self, rec: &PolicyStepInputs, out: &mut Vec<PolicyOut>) {
        let stamp = rec.stamp.as_nanos();
        let mut missing = vec![];
        let indicator = stamp_of(&rec.indicator).and_then(|s| {
            let i = self
                .indicators
                .iter()
                .position(|(m, _)| m.header.stamp.as_nanos() == s);
            if i.is_none() {
                missing.push(format!("point indicator {s}"));
            }
            i.or(self.indicators.len().checked_sub(1))
        });
        let joint = stamp_of(&rec.joint_state).and_then(|s| match self.joints.exact(s) {
            Some(j) => Some((s, j)),
            None => {
                missing.push(format!("joint state {s}"));
                self.joints.at_stamped(stamp)
            }
        });
        let cloud = stamp_of(&rec.cloud).and_then(|s| {
            let i = self.clouds.iter().position(|c| c.stamp_ns == s);
            if i.is_none() {
                missing.push(format!("cloud {s}"));
            }
            i.or(self.clouds.len().checked_sub(1))
        });
        let part = match record_parts(rec) {
            Some(i) => match self.parts.observation_from(&i) {
                Ok(p) => Some((p, i)),
                Err(e) => {
                    missing.push(e);
                    self.parts
                        .inputs_at(stamp)
                        .and_then(|i| Ok((self.parts.observation_from(&i)?, i)))
                        .ok()
                }
            },
            None => None,
        };
        if !missing.is_empty() {
            let text = format!(
                "the step at {stamp} ns read inputs the bag lacks ({}): the newest before it stands in",
                missing.join("; ")
            );
            out.push(PolicyOut::Log(Log::warn("record_input_missing", text)));
        }
        if self.expert && part.is_none() {
            out.push(PolicyOut::Log(Log::warn(
                "part",
                "not publishing: no part state",
            )));
            return;
        }
        self.step_on(stamp, rec.reset, indicator, joint, cloud, part, out);
    }

    /// One step on these inputs (`indicator`, `cloud`: indices into what is kept), from a
    /// cleared episode memory when `reset`.
    #[allow(clippy::too_many_arguments)]
    fn step_on(
        &mut self,
        stamp: i64,
        reset: bool,
        indicator: Option<usize>,
        joint: Option<(i64, JointObs)>,
        cloud: Option<usize>,
        part: Option<(PartObservation, PartInputs)>,
        out: &mut Vec<PolicyOut>,
    ) {
        if reset {
            self.runner.reset();
        }
        let cloud = cloud.and_then(|i| self.clouds.get(i));
        let indicator = indicator.and_then(|i| self.indicators.get(i));
        let obs = Observation {
            cloud: cloud.map(|c| CloudRef {
                stamp_s: c.stamp_s,
                xyz_m: &c.xyz_m,
                rgb: &c.rgb,
            }),
            joints: joint.map(|(_, j)| j),
            indicator_m: indicator.map(|(_, p)| *p),
            part: part.as_ref().map(|(p, _)| p),
        };
        let action = match self.runner.step(&obs, stamp as f64 * 1e-9) {
            Ok(a) => a,
            Err(e @ PolicyError::NonFinite(_)) => {
                out.push(PolicyOut::Log(Log::error("nonfinite", e.to_string())));
                return;
            }
            Err(e) => {
                let text = format!("not publishing: {e}");
                out.push(PolicyOut::Log(Log::warn(error_key(&e), text)));
                return;
            }
        };
        let pose = Pose::from_isometry(&action.tcp_target);
        let (p, o) = (pose.position, pose.orientation);
        let values = [p.x, p.y, p.z, o.x, o.y, o.z, o.w, action.gripper_width_m];
        if !values.iter().all(|v| v.is_finite()) {
            let text = format!("non-finite action dropped: {values:?}");
            out.push(PolicyOut::Log(Log::error("nonfinite_action", text)));
            return;
        }
        let record = PolicyStepInputs {
            stamp: Time::from_nanos(stamp),
            reset,
            indicator: optional_stamp(indicator.map(|(m, _)| m.header.stamp.as_nanos())),
            joint_state: optional_stamp(joint.map(|(s, _)| s)),
            cloud: optional_stamp(cloud.map(|c| c.stamp_ns)),
            object_joint_state: optional_stamp(part.as_ref().map(|(_, i)| i.joint_ns)),
            gaparts: optional_stamp(part.as_ref().map(|(_, i)| i.snapshot_ns)),
        };
        out.push(PolicyOut::Target(PoseStamped {
            header: Header::new(stamp, BASE_FRAME),
            pose,
        }));
        out.push(PolicyOut::Gripper(Float64 {
            data: action.gripper_width_m,
        }));
        out.push(PolicyOut::Inputs(record));
        self.pending_reset &= !reset;
        self.published += 1;
        if self.published == 1 {
            out.push(PolicyOut::Log(Log::info("first target published")));
        }
        let lat = self.runner.latency();
        let ms = |d: std::time::Duration| d.as_secs_f64() * 1e3;
        out.push(PolicyOut::Latency(PolicyStepTiming {
            stamp: Time::from_nanos(stamp),
            step_ms: ms(lat.last),
            p50_ms: ms(lat.percentile(50.0)),
            p99_ms: ms(lat.percentile(99.0)),
            steps: lat.steps,
            published: self.published,
            clipped: action.clipped,
            phase: self
                .runner
                .expert_phase()
                .map(|p| format!("{p:?}"))
                .unwrap_or_default(),
        }));
    }

    /// The indicator in `panda_link0`, through TF for other frames.
    fn indicator_in_base(&self, m: &PointStamped) -> Result<[f64; 3], String> {
        let p = [m.point.x, m.point.y, m.point.z];
        if !p.iter().all(|v| v.is_finite()) {
            return Err(format!("indicator {p:?} is not finite"));
        }
        let frame = m.header.frame_id.trim_start_matches('/');
        if frame.is_empty() || frame == BASE_FRAME {
            return Ok(p);
        }
        let t = self
            .tfs
            .lookup(BASE_FRAME, frame)
            .map_err(|e| format!("indicator in frame `{frame}`: {e}"))?;
        let q = t * nalgebra::Point3::from(p);
        Ok([q.x, q.y, q.z])
    }
}

/// The part inputs a record names (both stamps, or none).
fn record_parts(rec: &PolicyStepInputs) -> Option<PartInputs> {
    Some(PartInputs {
        joint_ns: stamp_of(&rec.object_joint_state)?,
        snapshot_ns: stamp_of(&rec.gaparts)?,
    })
}

/// Log key for a step error: its kind and input, so one trouble cannot hide another.
fn error_key(e: &PolicyError) -> String {
    match e {
        PolicyError::Missing(i) => format!("missing {i}"),
        PolicyError::Stale { input, .. } => format!("stale {input}"),
        other => twinloop_common::kind_of(other),
    }
}
