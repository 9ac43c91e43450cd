//! `twinloop controller`: the ROS adapter around `twinloop_robot::ControllerCore`. It turns
//! target TCP poses (geometry_msgs/PoseStamped, any frame TF can express in `panda_link0`) into
//! trajectory_msgs/JointTrajectory for franka_ros2's joint_trajectory_controller, at a fixed
//! rate, through the core's IK and safety filter. With `tick_on_target` (the default) a target
//! arriving between ticks is commanded at once (`ControllerCore::tick_on_target`, the filter
//! stepping over the shorter interval), and the period restarts from that command: no target
//! waits for the grid, and no interval is longer than the period.
//!
//! Staleness is judged by arrival time on this node's clock, so clock offsets between the robot
//! PC and this one cannot make fresh data look old (or old data fresh); the header stamp only
//! tells the divergence monitor whether a sample is new (a frozen driver repeats it).
//!
//! `~/status` (std_msgs/String, latched) says what the controller is doing: `commanding`,
//! `holding: WHY`, `idle: WHY`, `disabled`, or `halted: WHY` after the divergence monitor
//! (`divergence.enabled`) stopped commanding; a halt is also logged once at ERROR and lasts until
//! `~/enable` is called with `true`.

use anyhow::{Context as _, Result};
use nalgebra::Isometry3;
use serde::{Deserialize, Serialize};
use std::time::{Duration, Instant};
use twinloop_msgs::*;
use twinloop_robot::{ArmTick, ControllerConfig, ControllerCore, InputError, LogLimiter, Reason};
use twinloop_runtime::tf::TfBuffer;
use twinloop_runtime::{qos, LogLevel, NodeConfig, RosArgs, RosNode, Wake};

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(default)]
pub struct ControllerNodeConfig {
    #[serde(flatten)]
    pub core: ControllerConfig,
    pub topics: Topics,
    /// SCHED_FIFO priority of the control loop, 1-99 (ros2_control's controller_manager asks
    /// for 50 too); 0 keeps normal scheduling. Refused (no rtprio): a warning, normal scheduling.
    pub thread_priority: i64,
    /// Per command that carries a new target, its timing as JSON (std_msgs/String) on
    /// `~/timing`: the target's stamp, its DDS arrival (system clock), the tick and when the
    /// command was published (this node's clock), all ns, and whether an early tick sent it;
    /// as the fusion's `~/timing`.
    pub publish_timing: bool,
    /// Command a target when it arrives (an early tick; the period restarts from it) instead
    /// of at the next tick of the fixed grid (false: up to a period later).
    pub tick_on_target: bool,
}

impl Default for ControllerNodeConfig {
    fn default() -> Self {
        ControllerNodeConfig {
            core: ControllerConfig::default(),
            topics: Topics::default(),
            thread_priority: 50,
            publish_timing: false,
            tick_on_target: true,
        }
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Topics {
    pub joint_states: String,
    /// geometry_msgs/PoseStamped of the TCP (`panda_hand_tcp`).
    pub target_pose: String,
    /// std_msgs/Float64: gripper opening, both fingers together, metres.
    pub gripper_target: String,
    pub arm_command: String,
    /// trajectory_msgs/JointTrajectory for the finger joints.
    pub gripper_command: String,
}

/// What `~/status` says for a tick; the first part (before `:`) is the state.
fn status_of(arm: &ArmTick) -> String {
    match arm {
        ArmTick::Command(_) => "commanding".into(),
        ArmTick::Hold(_, reason) => format!("holding: {reason}"),
        ArmTick::Nothing(Reason::Disabled) => "disabled".into(),
        ArmTick::Nothing(Reason::Halted(h)) => {
            format!("halted: {h}; call ~/enable with true to resume")
        }
        ArmTick::Nothing(reason) => format!("idle: {reason}"),
    }
}

impl Default for Topics {
    fn default() -> Self {
        Topics {
            joint_states: "/joint_states".into(),
            target_pose: "/policy/target_pose".into(),
            gripper_target: "/policy/gripper_target".into(),
            arm_command: "/panda_arm_controller/joint_trajectory".into(),
            gripper_command: "/panda_gripper/joint_trajectory".into(),
        }
    }
}

impl NodeConfig for ControllerNodeConfig {
    fn validate(&self) -> Result<(), String> {
        if !(0..=99).contains(&self.thread_priority) {
            return Err(format!(
                "thread_priority must be in 0..=99 (0: normal scheduling), got {}",
                self.thread_priority
            ));
        }
        // The core checks its own numbers; building one is the validation.
        ControllerCore::new(self.core.clone())
            .map(|_| ())
            .map_err(|e| e.to_string())
    }
}

/// Rate-limiter key: the reason's kind, so one kind of trouble cannot silence another.
fn reason_key(reason: &Reason) -> String {
    let debug = format!("{reason:?}");
    debug
        .split([' ', '('])
        .next()
        .unwrap_or_default()
        .to_string()
}

/// What one controller tick consumed, in order, published on `~/inputs`: the tick's clock
/// time, the joint states taken since the last tick (whole: a recorder may drop best-effort
/// samples), the header stamps of the targets taken (the replayed policy makes them again),
/// the gripper targets and `~/enable` calls. The core's output is a function of these, so
/// `twinloop replay` reproduces the live commands from them bit for bit (floats written in
/// shortest round-trip form and read back exactly).
#[derive(Debug, Default, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub(crate) struct TickInputs {
    #[serde(rename = "t")]
    pub now_ns: i64,
    #[serde(rename = "js", default)]
    pub joint_states: Vec<JointSample>,
    #[serde(rename = "tg", default)]
    pub targets: Vec<i64>,
    #[serde(rename = "gr", default)]
    pub gripper: Vec<f64>,
    #[serde(rename = "en", default, skip_serializing_if = "Vec::is_empty")]
    pub enable: Vec<bool>,
    /// An early tick (`ControllerCore::tick_on_target`), woken by a target's arrival.
    #[serde(rename = "e", default, skip_serializing_if = "std::ops::Not::not")]
    pub early: bool,
}

#[derive(Debug, Default, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub(crate) struct JointSample {
    #[serde(rename = "s")]
    pub stamp_ns: i64,
    #[serde(rename = "n")]
    pub names: Vec<String>,
    #[serde(rename = "p")]
    pub positions: Vec<f64>,
}

/// The target pose in the robot base frame, or a log key and a message saying why not.
pub(crate) fn target_in_base(
    pose: &Pose,
    frame: &str,
    tfs: &TfBuffer,
) -> Result<Isometry3<f64>, (&'static str, String)> {
    let (p, o) = (pose.position, pose.orientation);
    if ![p.x, p.y, p.z, o.x, o.y, o.z, o.w]
        .iter()
        .all(|v| v.is_finite())
    {
        let e = InputError::NonFinite {
            what: "target pose",
        };
        return Err((
            "target_nonfinite",
            format!(
                "{e}: position ({}, {}, {}), orientation ({}, {}, {}, {})",
                p.x, p.y, p.z, o.x, o.y, o.z, o.w
            ),
        ));
    }
    let Some(iso) = pose.to_isometry() else {
        let norm = (o.x * o.x + o.y * o.y + o.z * o.z + o.w * o.w).sqrt();
        return Err((
            "target_quaternion",
            InputError::BadQuaternion { norm }.to_string(),
        ));
    };
    let base = twinloop_robot::panda::BASE_LINK;
    if frame.is_empty() || frame == base {
        return Ok(iso);
    }
    if !tfs.knows(frame) {
        // Say which frame is missing: the lookup names the base first when TF is empty.
        let e = twinloop_runtime::tf::TfError::UnknownFrame(frame.to_string());
        return Err(("target_frame", e.to_string()));
    }
    tfs.lookup(base, frame)
        .map(|b_t_f| b_t_f * iso)
        .map_err(|e| ("target_frame", e.to_string()))
}

fn secs(ns: i64) -> f64 {
    ns as f64 * 1e-9
}

/// Sleeps until `deadline`; true when a target arrived first (`wake` watches the target
/// subscription, when early ticks are on), false at the deadline or on shutdown.
fn wait_for_target<C: NodeConfig>(node: &RosNode<C>, wake: &mut Wake, deadline: Instant) -> bool {
    while node.ok() {
        let left = deadline.saturating_duration_since(Instant::now());
        if left < Duration::from_millis(1) {
            // epoll waits whole milliseconds: the last one is slept precisely (a target in it
            // is taken by that tick anyway).
            std::thread::sleep(left);
            return false;
        }
        if wake.wait(left.min(Duration::from_millis(50))) {
            return true;
        }
    }
    false
}

pub fn run(ros_args: RosArgs) -> Result<()> {
    let mut node: RosNode<ControllerNodeConfig> =
        RosNode::new("controller", ros_args, ControllerNodeConfig::default())?;
    let cfg = node.params.get();
    let mut core = ControllerCore::new(cfg.core.clone()).context("controller config")?;
    let t = &cfg.topics;
    let joint_states =
        node.subscription::<JointState>(&t.joint_states, qos::state_subscription())?;
    let mut targets = node.subscription::<PoseStamped>(&t.target_pose, qos::reliable())?;
    // Wakes the loop when a target arrives.
    let mut wake = Wake::new().context("controller: event poll")?;
    if cfg.tick_on_target {
        wake.watch(&mut targets)
            .context("controller: watching the target subscription")?;
    }
    let gripper = node.subscription::<Float64>(&t.gripper_target, qos::reliable())?;
    let tf = node.subscription::<TFMessage>(
        "/tf",
        qos::reliable().history(ros2_client::qos::History::KeepLast { depth: 100 }),
    )?;
    let tf_static = node.subscription::<TFMessage>(
        "/tf_static",
        qos::latched().history(ros2_client::qos::History::KeepLast { depth: 100 }),
    )?;
    let arm_pub = node.publisher::<JointTrajectory>(&t.arm_command, qos::command())?;
    let grip_pub = node.publisher::<JointTrajectory>(&t.gripper_command, qos::command())?;
    let enable = node.server::<SetBool>("~/enable")?;
    let status_pub = node.publisher::<StringMsg>("~/status", qos::latched())?;
    // What each tick consumed (see `TickInputs`): with it a bag replays the controller exactly.
    let inputs_pub = node.publisher::<StringMsg>(
        "~/inputs",
        qos::reliable().history(ros2_client::qos::History::KeepLast { depth: 200 }),
    )?;
    let timing_pub = node.publisher::<StringMsg>("~/timing", qos::reliable())?;
    let mut status_key = String::new();
    let mut status_at = Instant::now();
    let mut was_halted = false;
    let mut tfs = TfBuffer::default();
    let mut limiter = LogLimiter::new(2.0);
    let period = Duration::from_secs_f64(1.0 / cfg.core.rate_hz);
    let mut next = Instant::now();
    // This pass is an early tick (a target arrived before `next`).
    let mut early = false;
    // When the last tick that sent an arm command started (its `now`).
    let mut last_sent: Option<Instant> = None;
    // An early tick comes at least this long after the last command (the core's minimum, and
    // a margin for its clock being the system clock).
    let min_gap = period.mul_f64(twinloop_robot::MIN_EARLY_TICK) + Duration::from_micros(50);
    // The newest target taken and not yet carried by a command: (stamp, arrival), both ns,
    // for `~/timing`.
    let mut newest: Option<(i64, i64)> = None;
    node.log.info(&format!(
        "controller at {} Hz{}: {} -> {} (joints {}joint1..7)",
        cfg.core.rate_hz,
        if cfg.tick_on_target {
            ", and on each target's arrival"
        } else {
            ""
        },
        t.target_pose,
        t.arm_command,
        cfg.core.joint_prefix
    ));
    // After the DDS threads exist, so that only this loop runs at real-time priority.
    match twinloop_runtime::realtime::set_thread_fifo(cfg.thread_priority as i32) {
        Ok(()) if cfg.thread_priority > 0 => node.log.info(&format!(
            "control loop at SCHED_FIFO priority {}",
            cfg.thread_priority
        )),
        Ok(()) => {}
        Err(e) => node.log.warn(&format!(
            "{e}: the control loop runs at normal priority and may miss periods under load"
        )),
    }
    while node.ok() {
        if let Some(at) = last_sent
            .map(|t| t + min_gap)
            .filter(|at| early && *at < next)
        {
            // A target on the last tick's heels: commanded a moment later, not a period.
            std::thread::sleep(at.saturating_duration_since(Instant::now()));
        }
        let started = Instant::now();
        let now_ns = node.now_ns();
        let now = secs(now_ns);
        let mut consumed = TickInputs {
            now_ns,
            early,
            ..Default::default()
        };
        let mut warn = |key: &str, msg: String| {
            if limiter.allow(key, now) {
                node.log.warn(&msg);
            }
        };
        while let Ok(Some((m, _))) = tf.take() {
            tfs.insert(&m);
        }
        while let Ok(Some((m, _))) = tf_static.take() {
            tfs.insert(&m);
        }
        while let Ok(Some((js, _))) = joint_states.take() {
            let h = &js.header.stamp;
            let header_ns = i64::from(h.sec) * 1_000_000_000 + i64::from(h.nanosec);
            let header_s = (header_ns != 0).then(|| secs(header_ns));
            consumed.joint_states.push(JointSample {
                stamp_ns: header_ns,
                names: js.name.clone(),
                positions: js.position.clone(),
            });
            if let Err(e) = core.on_joint_state_sample(now, header_s, &js.name, &js.position) {
                warn("joint_states", format!("joint_states: {e}"));
            }
        }
        while let Ok(Some((p, info))) = targets.take() {
            consumed.targets.push(p.header.stamp.as_nanos());
            // RustDDS's receive stamp (system clock), for `~/timing`.
            let received = info.received_timestamp();
            newest = Some((
                p.header.stamp.as_nanos(),
                received.map_or(0, |r| r.to_nanos() as i64),
            ));
            let frame = p.header.frame_id.trim_start_matches('/');
            let base = twinloop_robot::panda::BASE_LINK;
            let in_base = match target_in_base(&p.pose, frame, &tfs) {
                Ok(iso) => iso,
                Err((key, msg)) => {
                    warn(
                        key,
                        format!("target pose in frame `{frame}` rejected: {msg}"),
                    );
                    continue;
                }
            };
            let (q, tr) = (in_base.rotation, in_base.translation.vector);
            if let Err(e) = core.on_target(now, base, [tr.x, tr.y, tr.z], [q.i, q.j, q.k, q.w]) {
                warn("target", format!("target pose rejected: {e}"));
            }
        }
        while let Ok(Some((g, _))) = gripper.take() {
            consumed.gripper.push(g.data);
            if let Err(e) = core.on_gripper(g.data) {
                warn("gripper", format!("gripper target rejected: {e}"));
            }
        }
        while let Ok(Some((id, req))) = enable.receive_request() {
            let cleared = req.data && core.halted().is_some();
            consumed.enable.push(req.data);
            core.set_enabled(req.data);
            let msg = match (req.data, cleared) {
                (true, true) => {
                    "commanding enabled: divergence halt cleared, resuming from the measured position"
                }
                (true, false) => "commanding enabled",
                _ => "commanding disabled",
            };
            node.log.info(msg);
            let _ = enable.send_response(
                id,
                SetBoolResponse {
                    success: true,
                    message: msg.into(),
                },
            );
        }

        let tick = if early {
            core.tick_on_target(now)
        } else {
            Some(core.tick(now))
        };
        if let Ok(data) = serde_json::to_string(&consumed) {
            let _ = inputs_pub.publish(StringMsg { data });
        }
        let Some(tick) = tick else {
            // Not commanded early: it waits for the regular tick, on the same grid.
            early = wait_for_target(&node, &mut wake, next);
            continue;
        };
        if let (false, ArmTick::Nothing(reason @ Reason::Halted(_))) = (was_halted, &tick.arm) {
            node.log.error(&reason.to_string());
        }
        was_halted = core.halted().is_some();
        let status = status_of(&tick.arm);
        let key = status.split(':').next().unwrap_or_default();
        if key != status_key || status_at.elapsed() >= Duration::from_secs(1) {
            status_key = key.to_string();
            status_at = Instant::now();
            let _ = status_pub.publish(StringMsg { data: status });
        }
        let header = Header::new(now_ns, "");
        let point = |tp: &twinloop_robot::TrajectoryPoint| JointTrajectoryPoint {
            positions: tp.positions.to_vec(),
            velocities: tp.velocities.to_vec(),
            time_from_start: twinloop_msgs::Duration::from_secs_f64(tp.time_from_start_s),
            ..Default::default()
        };
        let names = core.joint_names().to_vec();
        if let ArmTick::Command(_) | ArmTick::Hold(..) = &tick.arm {
            last_sent = Some(started);
        }
        match &tick.arm {
            ArmTick::Command(tp) => {
                let _ = arm_pub.publish(JointTrajectory {
                    header: header.clone(),
                    joint_names: names,
                    points: vec![point(tp)],
                });
            }
            ArmTick::Hold(tp, reason) => {
                let _ = arm_pub.publish(JointTrajectory {
                    header: header.clone(),
                    joint_names: names,
                    points: vec![point(tp)],
                });
                if limiter.allow(&reason_key(reason), now) {
                    node.log.warn(&format!("holding: {reason}"));
                }
            }
            ArmTick::Nothing(reason) => {
                if limiter.allow(&reason_key(reason), now) {
                    node.log
                        .log(LogLevel::Info, &format!("not commanding: {reason}"));
                }
            }
        }
        // A tick that ran reports the target it carried, or forgets it (nothing was sent).
        if let (true, Some((stamp_ns, received_ns)), ArmTick::Command(_) | ArmTick::Hold(..)) =
            (cfg.publish_timing, newest.take(), &tick.arm)
        {
            let data = serde_json::json!({
                "target_stamp_ns": stamp_ns,
                "target_received_ns": received_ns,
                "tick_ns": now_ns,
                "published_ns": node.now_ns(),
                "early": early,
            });
            let _ = timing_pub.publish(StringMsg {
                data: data.to_string(),
            });
        }
        if let Some(g) = tick.gripper {
            let finger = g.finger_m;
            let fingers = core.finger_joint_names().to_vec();
            let _ = grip_pub.publish(JointTrajectory {
                header,
                joint_names: fingers,
                points: vec![JointTrajectoryPoint {
                    positions: vec![finger, finger],
                    time_from_start: twinloop_msgs::Duration::from_secs_f64(0.1),
                    ..Default::default()
                }],
            });
        }
        // An early tick's command restarts the period; a regular one keeps the grid.
        next = if early {
            started + period
        } else {
            next + period
        };
        if Instant::now() > next + period * 10 {
            next = Instant::now(); // fell far behind (suspended?): do not burst to catch up
        }
        early = wait_for_target(&node, &mut wake, next);
    }
    node.log.info("controller stopped");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_inputs_read_back_exactly() {
        // Values whose shortest decimal form a best-effort float parser can read one ULP off.
        let awkward = [
            0.1 + 0.2,
            -1.234_567_890_123_456_7e-5,
            2.220_446_049_250_313e-16,
            std::f64::consts::PI,
        ];
        let t = TickInputs {
            now_ns: 1_765_000_000_123_456_789,
            joint_states: vec![JointSample {
                stamp_ns: 42,
                names: vec!["panda_joint1".into(), "panda_joint2".into()],
                positions: awkward[..2].to_vec(),
            }],
            targets: vec![7, 8],
            gripper: awkward[2..].to_vec(),
            enable: vec![],
            early: true,
        };
        let text = serde_json::to_string(&t).unwrap();
        assert!(!text.contains("\"en\""), "{text}");
        assert!(text.contains("\"e\":true"), "{text}");
        let back: TickInputs = serde_json::from_str(&text).unwrap();
        assert_eq!(back, t);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&back.joint_states[0].positions), bits(&awkward[..2]));
        assert_eq!(bits(&back.gripper), bits(&awkward[2..]));
        // A tick that took nothing is a bare time.
        let idle: TickInputs = serde_json::from_str(r#"{"t":5}"#).unwrap();
        assert_eq!(idle.now_ns, 5);
        assert!(idle.joint_states.is_empty() && idle.targets.is_empty() && !idle.early);
        let regular = TickInputs { early: false, ..t };
        assert!(!serde_json::to_string(&regular).unwrap().contains("\"e\""));
    }
}
