//! `twinloop policy`: the ROS adapter around `twinloop_policy::PolicyRunner`. Subscribes the
//! fused cloud, the joint states, the point indicator (and, for the expert, the twin's part
//! state), steps the runner at the manifest's control rate and publishes the TCP target
//! (`/policy/target_pose`) and the gripper opening (`/policy/gripper_target`) that
//! `twinloop controller` follows.
//!
//! Steps are triggered by messages, not by a timer: by each new cloud when the policy reads
//! points, else by joint states, at most once per control period by their stamps, with `now`
//! = the triggering stamp and the other inputs taken as the newest received stamped at or
//! before it. Which ones those were goes out on `~/inputs` with every target (`StepInputs`),
//! so `twinloop replay` repeats each step on the same inputs; under `use_sim_time` everything
//! follows the sim's stamps.

pub(crate) mod inputs;
pub(crate) mod part;

use crate::digest::Fnv;
use anyhow::{Context as _, Result};
use clap::Args;
use inputs::{joint_obs, CloudBuf, JointHistory, JointNames, StepClock, StepInputs};
use part::PartTracker;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};
use twinloop_msgs::*;
use twinloop_policy::manifest::{InputSource, Manifest, PolicyKind};
use twinloop_policy::{CloudRef, Observation, PolicyError, PolicyRunner};
use twinloop_runtime::tf::TfBuffer;
use twinloop_runtime::{qos, LogLevel, NodeConfig, RosArgs, RosNode, Wake};

const BASE_FRAME: &str = "panda_link0";
/// How often one kind of complaint may be logged.
const LOG_EVERY: Duration = Duration::from_secs(2);

#[derive(Args)]
pub struct PolicyArgs {}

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
    /// A triggering message older than this on the node's clock when it arrives is skipped
    /// as stale (the policy must not act on old data); 0 turns the check off (offline replay).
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
            cloud: "/fusion/points".into(),
            joint_states: "/joint_states".into(),
            indicator: "/twin/point_indicator".into(),
            clicked_point: "/clicked_point".into(),
            task: "/twin/task".into(),
            gaparts: "/twin/gaparts".into(),
            object_joint_states: "/twin/object_joint_states".into(),
            target_pose: "/policy/target_pose".into(),
            gripper_target: "/policy/gripper_target".into(),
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
pub(crate) fn package_dir(p: &str) -> PathBuf {
    twinloop_common::find_in_repo(Path::new(p))
}

/// (the expert, reads points): the expert reads the twin's part state, a network that reads
/// points steps on clouds.
pub(crate) fn roles(manifest: &Manifest) -> (bool, bool) {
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

/// What the node says on `~/info` (latched, once): which policy package runs, so that a bag
/// records it and `twinloop replay` loads the same one (or says that it does not).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct PolicyInfo {
    /// The manifest's name.
    pub name: String,
    /// `expert` or `onnx`.
    pub kind: String,
    /// The package directory as the `policy` parameter names it.
    pub package: String,
    /// FNV-1a 64 of `policy.toml` and the model file, hex: the same name can hold other weights.
    pub digest: String,
}

impl PolicyInfo {
    pub(crate) fn of(package: &str, dir: &Path, manifest: &Manifest) -> Result<PolicyInfo> {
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
            d.eat(&std::fs::read(&f).with_context(|| format!("reading {}", f.display()))?);
        }
        Ok(PolicyInfo {
            name: manifest.name.clone(),
            kind: kind.into(),
            package: package.into(),
            digest: format!("{:016x}", d.0),
        })
    }
}

/// Logger key for a step error: its kind and input, so one trouble cannot hide another.
fn error_key(e: &PolicyError) -> String {
    match e {
        PolicyError::Missing(i) => format!("missing {i}"),
        PolicyError::Stale { input, .. } => format!("stale {input}"),
        other => format!("{:?}", std::mem::discriminant(other)),
    }
}

/// The indicator in `panda_link0`, through TF for other frames.
fn indicator_in_base(m: &PointStamped, tfs: &TfBuffer) -> Result<[f64; 3], String> {
    let p = [m.point.x, m.point.y, m.point.z];
    if !p.iter().all(|v| v.is_finite()) {
        return Err(format!("indicator {p:?} is not finite"));
    }
    let frame = m.header.frame_id.trim_start_matches('/');
    if frame.is_empty() || frame == BASE_FRAME {
        return Ok(p);
    }
    let t = tfs
        .lookup(BASE_FRAME, frame)
        .map_err(|e| format!("indicator in frame `{frame}`: {e}"))?;
    let q = t * nalgebra::Point3::from(p);
    Ok([q.x, q.y, q.z])
}

pub fn run(_args: PolicyArgs, ros_args: RosArgs) -> Result<()> {
    let mut node: RosNode<PolicyNodeConfig> =
        RosNode::new("policy", ros_args, PolicyNodeConfig::default())?;
    let cfg = node.params.get();
    let dir = package_dir(&cfg.policy);
    let mut runner = PolicyRunner::load(&dir)
        .map_err(|e| anyhow::anyhow!("{e}"))
        .with_context(|| format!("policy package {}", dir.display()))?;
    let manifest = runner.manifest().clone();
    let (expert, reads_points) = roles(&manifest);
    let on_cloud = match cfg.trigger {
        StepTrigger::Auto => reads_points,
        StepTrigger::Cloud => true,
        StepTrigger::JointStates => false,
    };
    let t = &cfg.topics;
    let mut cloud_sub = if reads_points || on_cloud {
        Some(node.subscription::<PointCloud2>(&t.cloud, qos::sensor())?)
    } else {
        None
    };
    let mut joint_sub =
        node.subscription::<JointState>(&t.joint_states, qos::state_subscription())?;
    // The loop wakes when its driver (what it steps on) brings data, else after `poll`.
    let mut wake = Wake::new().context("policy: event poll")?;
    match (&mut cloud_sub, on_cloud) {
        (Some(sub), true) => wake.watch(sub),
        _ => wake.watch(&mut joint_sub),
    }
    .context("policy: watching its driver")?;
    let indicator_sub = node.subscription::<PointStamped>(&t.indicator, qos::latched())?;
    let clicked_sub = node.subscription::<PointStamped>(&t.clicked_point, qos::reliable())?;
    let deep = |n| qos::reliable().history(ros2_client::qos::History::KeepLast { depth: n });
    let tf_sub = node.subscription::<TFMessage>("/tf", deep(100))?;
    let tf_static_sub = node.subscription::<TFMessage>(
        "/tf_static",
        qos::latched().history(ros2_client::qos::History::KeepLast { depth: 100 }),
    )?;
    let part_subs = if expert {
        Some((
            node.subscription::<StringMsg>(&t.task, qos::latched())?,
            node.subscription::<MarkerArray>(&t.gaparts, deep(10))?,
            node.subscription::<JointState>(&t.object_joint_states, deep(50))?,
        ))
    } else {
        None
    };
    let pose_pub = node.publisher::<PoseStamped>(&t.target_pose, qos::command())?;
    let grip_pub = node.publisher::<Float64>(&t.gripper_target, qos::command())?;
    let latency_pub = node.publisher::<StringMsg>("~/latency", qos::reliable())?;
    // What each step read (see `StepInputs`): with it a bag replays the policy exactly.
    // Transient local, so a recorder that subscribes after the first steps still gets them.
    let inputs_pub = node.publisher::<StringMsg>(
        "~/inputs",
        qos::latched().history(ros2_client::qos::History::KeepLast { depth: 200 }),
    )?;
    let reset_srv = node.server::<Trigger>("~/reset")?;
    let info = PolicyInfo::of(&cfg.policy, &dir, &manifest)?;
    // Kept to the end: a recorder that subscribes later still gets it (transient local).
    let info_pub = node.publisher::<StringMsg>("~/info", qos::latched())?;
    if let Err(e) = info_pub.publish(StringMsg {
        data: serde_json::to_string(&info)?,
    }) {
        node.log.warn(&format!("policy: publishing ~/info: {e:?}"));
    }

    let names = JointNames::new(&cfg.joint_prefix);
    let driver = if on_cloud {
        "point cloud"
    } else {
        "joint states"
    };
    let mut clock = StepClock::new(manifest.control_rate_hz);
    let mut joints = JointHistory::default();
    let mut cloud = CloudBuf::default();
    let mut have_cloud = false;
    let mut parts = PartTracker::default();
    let mut tfs = TfBuffer::default();
    let mut indicator: Option<(PointStamped, [f64; 3])> = None;
    let mut due: Vec<i64> = vec![];
    let mut last_driver = Instant::now();
    let mut seen_driver = false;
    let mut published = 0u64;
    let log = node.log.clone();
    let warn = |key: &str, msg: &str| log.throttled(key, LOG_EVERY, LogLevel::Warn, msg);
    node.log.info(&format!(
        "policy `{}` ({}) from {}: {} Hz, stepping on {driver}{}; -> {} + {}",
        manifest.name,
        if expert { "expert" } else { "onnx" },
        dir.display(),
        manifest.control_rate_hz,
        if node.clock.is_sim() {
            " (sim time)"
        } else {
            ""
        },
        t.target_pose,
        t.gripper_target
    ));

    let poll = Duration::from_millis(1);
    while node.ok() {
        while let Ok(Some((m, _))) = tf_static_sub.take() {
            tfs.insert(&m);
        }
        while let Ok(Some((m, _))) = tf_sub.take() {
            tfs.insert(&m);
        }
        // The indicator: the newest of the twin's and a clicked point. A new one is a new
        // episode (the twin publishes it once per reset): the runner's memory is cleared.
        let mut fresh = vec![];
        while let Ok(Some((m, _))) = indicator_sub.take() {
            fresh.push(m);
        }
        while let Ok(Some((m, _))) = clicked_sub.take() {
            fresh.push(m);
        }
        for m in fresh {
            match indicator_in_base(&m, &tfs) {
                Ok(p) => {
                    if indicator.as_ref().is_none_or(|(old, _)| *old != m) {
                        if indicator.is_some() {
                            runner.reset();
                            node.log.info(&format!(
                                "new point indicator ({:.3}, {:.3}, {:.3}): episode reset",
                                p[0], p[1], p[2]
                            ));
                        }
                        indicator = Some((m, p));
                    }
                }
                Err(e) => warn("indicator", &format!("indicator rejected: {e}")),
            }
        }
        if let Some((task_sub, gaparts_sub, obj_sub)) = &part_subs {
            while let Ok(Some((m, _))) = task_sub.take() {
                match parts.on_task(&m.data) {
                    Ok(true) => {
                        runner.reset();
                        node.log
                            .info(&format!("new task from {}: episode reset", t.task));
                    }
                    Ok(false) => {}
                    Err(e) => warn("task", &format!("task rejected: {e}")),
                }
            }
            while let Ok(Some((m, _))) = gaparts_sub.take() {
                let bad = parts.on_gaparts(&m);
                if !bad.is_empty() {
                    warn(
                        "gaparts",
                        &format!("GAPart markers skipped: {}", bad.join("; ")),
                    );
                }
            }
            while let Ok(Some((m, _))) = obj_sub.take() {
                if let Err(e) = parts.on_object_joints(&m) {
                    warn(
                        "object_joints",
                        &format!("object joint state rejected: {e}"),
                    );
                }
            }
        }
        while let Ok(Some((m, _))) = joint_sub.take() {
            match joint_obs(&m, &names) {
                Ok(j) => {
                    let stamp = m.header.stamp.as_nanos();
                    joints.push(stamp, j);
                    if !on_cloud {
                        last_driver = Instant::now();
                        seen_driver = true;
                        if clock.due(stamp) {
                            due.push(stamp);
                        }
                    }
                }
                Err(e) => warn("joint_states", &format!("joint state rejected: {e}")),
            }
        }
        if let Some(sub) = &cloud_sub {
            // Only the newest cloud matters; older ones in the queue are skipped.
            let mut newest = None;
            while let Ok(Some((m, _))) = sub.take() {
                newest = Some(m);
            }
            if let Some(m) = newest {
                match cloud.fill(&m, BASE_FRAME) {
                    Ok(()) => {
                        have_cloud = true;
                        if on_cloud {
                            last_driver = Instant::now();
                            seen_driver = true;
                            if clock.due(cloud.stamp_ns) {
                                due.push(cloud.stamp_ns);
                            }
                        }
                    }
                    Err(e) => {
                        have_cloud = false;
                        warn("cloud", &format!("point cloud rejected: {e}"));
                    }
                }
            }
        }
        while let Ok(Some((id, _))) = reset_srv.receive_request() {
            runner.reset();
            node.log.info("episode reset (~/reset)");
            let _ = reset_srv.send_response(
                id,
                TriggerResponse {
                    success: true,
                    message: "policy episode memory cleared".into(),
                },
            );
        }

        for now_ns in due.drain(..) {
            if cfg.max_delay_s > 0.0 {
                let delay_s = (node.now_ns() - now_ns) as f64 * 1e-9;
                if delay_s > cfg.max_delay_s {
                    warn(
                        "delay",
                        &format!(
                            "not publishing: the {driver} stamped {:.3} s arrived {delay_s:.3} s late (max_delay_s {})",
                            now_ns as f64 * 1e-9,
                            cfg.max_delay_s
                        ),
                    );
                    continue;
                }
            }
            let now_s = now_ns as f64 * 1e-9;
            let (part_obs, part_in) = if expert {
                match parts
                    .inputs_at(now_ns)
                    .and_then(|i| Ok((parts.observation_from(&i)?, i)))
                {
                    Ok((p, i)) => (Some(p), Some(i)),
                    Err(e) => {
                        warn("part", &format!("not publishing: no part state ({e})"));
                        continue;
                    }
                }
            } else {
                (None, None)
            };
            let joint = joints.at_stamped(now_ns);
            let took = StepInputs {
                stamp_ns: now_ns,
                joints_ns: joint.map(|(s, _)| s),
                cloud_ns: have_cloud.then_some(cloud.stamp_ns),
                object_joints_ns: part_in.map(|i| i.joint_ns),
                gaparts_ns: part_in.map(|i| i.snapshot_ns),
            };
            let obs = Observation {
                cloud: have_cloud.then_some(CloudRef {
                    stamp_s: cloud.stamp_s,
                    xyz_m: &cloud.xyz_m,
                    rgb: &cloud.rgb,
                }),
                joints: joint.map(|(_, j)| j),
                indicator_m: indicator.as_ref().map(|(_, p)| *p),
                part: part_obs.as_ref(),
            };
            let action = match runner.step(&obs, now_s) {
                Ok(a) => a,
                Err(e @ PolicyError::NonFinite(_)) => {
                    log.throttled(&error_key(&e), LOG_EVERY, LogLevel::Error, &e.to_string());
                    continue;
                }
                Err(e) => {
                    warn(&error_key(&e), &format!("not publishing: {e}"));
                    continue;
                }
            };
            let pose = Pose::from_isometry(&action.tcp_target);
            let values = [
                pose.position.x,
                pose.position.y,
                pose.position.z,
                pose.orientation.x,
                pose.orientation.y,
                pose.orientation.z,
                pose.orientation.w,
                action.gripper_width_m,
            ];
            if !values.iter().all(|v| v.is_finite()) {
                log.throttled(
                    "nonfinite_action",
                    LOG_EVERY,
                    LogLevel::Error,
                    &format!("non-finite action dropped: {values:?}"),
                );
                continue;
            }
            let _ = pose_pub.publish(PoseStamped {
                header: Header::new(now_ns, BASE_FRAME),
                pose,
            });
            let _ = grip_pub.publish(Float64 {
                data: action.gripper_width_m,
            });
            if let Ok(data) = serde_json::to_string(&took) {
                let _ = inputs_pub.publish(StringMsg { data });
            }
            published += 1;
            if published == 1 {
                node.log.info("first target published");
            }
            let lat = runner.latency();
            let ms = |d: Duration| d.as_secs_f64() * 1e3;
            let phase = runner
                .expert_phase()
                .map(|p| format!(",\"phase\":\"{p:?}\""))
                .unwrap_or_default();
            let _ = latency_pub.publish(StringMsg {
                data: format!(
                    "{{\"stamp_ns\":{now_ns},\"step_ms\":{:.3},\"p50_ms\":{:.3},\"p99_ms\":{:.3},\"steps\":{},\"published\":{published},\"clipped\":{}{phase}}}",
                    ms(lat.last),
                    ms(lat.percentile(50.0)),
                    ms(lat.percentile(99.0)),
                    lat.steps,
                    action.clipped,
                ),
            });
        }

        let quiet_s = last_driver.elapsed().as_secs_f64();
        if quiet_s > manifest.max_input_age_s.max(2.0 * runner.period_s()) {
            let why = if seen_driver {
                format!("no new {driver} for {quiet_s:.1} s")
            } else {
                format!("no {driver} received yet")
            };
            warn("quiet", &format!("not publishing: {why}"));
            if on_cloud {
                have_cloud = false;
            } else {
                joints.clear();
            }
        }
        wake.wait(poll);
    }
    node.log.info("policy stopped");
    Ok(())
}
