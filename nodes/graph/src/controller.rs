//! The controller node as a state machine around `twinloop_robot::ControllerCore`: target TCP
//! poses (any frame TF can express in `panda_link0`) become trajectory_msgs/JointTrajectory for
//! the robot's joint_trajectory_controller, through the core's IK and safety filter.
//!
//! Inputs are queued as they arrive ([`ControllerNode::on`]) and consumed by the next tick
//! ([`ControllerNode::tick`]), on the tick's clock: the tick's outputs are a function of what it
//! consumed, which it reports ([`ControllerOut::Inputs`], `~/inputs`), so `twinloop replay`
//! repeats a recorded bag's commands bit for bit by feeding those records to this same machine.
//! When ticks happen is [`TickSchedule`]'s business: a fixed grid at `rate_hz` and, with
//! `tick_on_target`, an early tick as soon as a target arrives (the period restarts there).
//!
//! Staleness is judged by the tick's clock, so clock offsets between the robot PC and this one
//! cannot make fresh data look old; a joint state's header stamp only tells the divergence
//! monitor whether a sample is new (a frozen driver repeats it).

use crate::cell_client::{
    ArmGoalClient, ArmReply, CellConfig, GripperClient, GripperOut, GripperReply, GripperRequest,
};
use crate::interfaces;
use crate::log::Log;
use crate::tf::{TfBuffer, TfError};
use nalgebra::Isometry3;
use serde::{Deserialize, Serialize};
use twinloop_common::{kind_of, NodeConfig};
use twinloop_msgs::*;
use twinloop_robot::{
    ArmTick, ArmTrajectory, ControllerConfig, ControllerCore, InputError, Reason, MIN_EARLY_TICK,
};

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(default)]
pub struct ControllerNodeConfig {
    #[serde(flatten)]
    pub core: ControllerConfig,
    pub topics: Topics,
    /// The robot's controllers: the arm's joint_trajectory_controller and franka_gripper.
    pub cell: CellConfig,
    /// SCHED_FIFO priority of the control loop, 1-99 (ros2_control's controller_manager asks
    /// for 50 too); 0 keeps normal scheduling. Refused (no rtprio): a warning, normal scheduling.
    pub thread_priority: i64,
    /// Per command that carries a new target, its timing on `~/timing`.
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
            cell: CellConfig::default(),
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
}

impl Default for Topics {
    fn default() -> Self {
        Topics {
            joint_states: interfaces::JOINT_STATES.name.into(),
            target_pose: interfaces::TARGET_POSE.name.into(),
            gripper_target: interfaces::GRIPPER_TARGET.name.into(),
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
        self.cell.validate()?;
        // The core checks its own numbers; building one is the validation.
        ControllerCore::new(self.core.clone())
            .map(|_| ())
            .map_err(|e| e.to_string())
    }
}

/// What arrives for the controller.
#[derive(Clone, Debug)]
pub enum ControllerIn {
    JointState(JointState),
    /// A target pose and when it arrived (system clock, ns; 0 when unknown), for `~/timing`.
    Target {
        pose: PoseStamped,
        received_ns: i64,
    },
    /// Gripper opening, m.
    Gripper(f64),
    Tf(TFMessage),
    /// `~/enable` with its value; the tick answers with [`ControllerOut::EnableReply`].
    Enable(bool),
    /// The gripper's opening as it reports it (`<gripper>/joint_states`), m.
    GripperWidth(f64),
    /// The gripper's answer to goal `seq`.
    GripperReply {
        seq: u64,
        reply: GripperReply,
    },
    /// The robot's controller can hear the commands now, or no longer (the adapter counts
    /// the command topic's subscriptions or sees a goal accepted).
    ArmLinked(bool),
    /// The arm's controller's answer to trajectory goal `seq`.
    ArmReply {
        seq: u64,
        reply: ArmReply,
    },
}

/// What the controller sends.
#[derive(Clone, Debug, PartialEq)]
pub enum ControllerOut {
    /// An arm command for the `~/joint_trajectory` topic.
    Arm(JointTrajectory),
    /// The same as a FollowJointTrajectory goal, numbered `seq` (`cell.arm_interface: action`).
    ArmGoal {
        seq: u64,
        trajectory: JointTrajectory,
    },
    /// A goal for the gripper's actions (cancel goal `cancel` first), and its record for
    /// `~/gripper_goal`.
    Gripper {
        seq: u64,
        request: GripperRequest,
        cancel: Option<u64>,
        record: twinloop_msgs::GripperGoal,
    },
    Status(ControllerStatus),
    /// What the tick consumed (`~/inputs`).
    Inputs(ControllerTickInputs),
    /// The timing of a command that carried a new target; the adapter sets `published` when
    /// it has published the command.
    Timing(ControllerTiming),
    /// The answer to each `~/enable` call the tick applied, in order.
    EnableReply(String),
    Log(Log),
}

/// The target pose in the robot base frame, or a log key and a message saying why not.
pub fn target_in_base(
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
    let base = crate::BASE_FRAME;
    if frame.is_empty() || frame == base {
        return Ok(iso);
    }
    if !tfs.knows(frame) {
        // Say which frame is missing: the lookup names the base first when TF is empty.
        return Err((
            "target_frame",
            TfError::UnknownFrame(frame.into()).to_string(),
        ));
    }
    tfs.lookup(base, frame)
        .map(|b_t_f| b_t_f * iso)
        .map_err(|e| ("target_frame", e.to_string()))
}

/// `~/status` for a tick: the state and why, and the gripper's.
fn status_of(arm: &ArmTick, stamp: Time, gripper: &GripperStatus) -> ControllerStatus {
    let (state, reason) = match arm {
        ArmTick::Command(_) => ("commanding", String::new()),
        ArmTick::Hold(_, reason) => ("holding", reason.to_string()),
        ArmTick::Nothing(Reason::Disabled) => ("disabled", String::new()),
        ArmTick::Nothing(Reason::Halted(h)) => {
            ("halted", format!("{h}; call ~/enable with true to resume"))
        }
        ArmTick::Nothing(reason) => ("idle", reason.to_string()),
    };
    ControllerStatus {
        stamp,
        state: state.into(),
        reason,
        gripper: gripper.state.into(),
        gripper_width: gripper.width.unwrap_or(f64::NAN),
        gripper_reason: gripper.reason.clone(),
    }
}

/// What `~/status` says about the gripper.
#[derive(Clone, Debug, PartialEq)]
struct GripperStatus {
    state: &'static str,
    width: Option<f64>,
    reason: String,
}

/// The status is sent on a change of state and at least this often.
const STATUS_EVERY_NS: i64 = 1_000_000_000;

pub struct ControllerNode {
    core: ControllerCore,
    publish_timing: bool,
    tfs: TfBuffer,
    /// Inputs since the last tick, in arrival order per kind (the tick takes TF first, then
    /// joint states, targets, gripper targets and enable calls, as they arrived).
    joint_states: Vec<JointState>,
    targets: Vec<(PoseStamped, i64)>,
    gripper: Vec<f64>,
    enable: Vec<bool>,
    arm_linked: Vec<bool>,
    /// Answers from the cell's actions since the last tick.
    gripper_replies: Vec<(u64, GripperReply)>,
    arm_replies: Vec<(u64, ArmReply)>,
    gripper_client: GripperClient,
    /// Some when arm commands go as FollowJointTrajectory goals.
    arm_goals: Option<ArmGoalClient>,
    gripper_status: GripperStatus,
    started: bool,
    /// Fed from a recording: the cell's faults come from the record, not from answers.
    replaying: bool,
    /// The last status sent: its states and when.
    status: Option<((String, &'static str), i64)>,
    was_halted: bool,
    /// The newest target taken and not yet carried by a command: (stamp, arrival), for
    /// `~/timing`.
    newest: Option<(i64, i64)>,
    /// The core's seconds count from here (the first tick's whole second): seconds since the
    /// Unix epoch in f64 resolve only 0.24 us, which would shift plan knots between commands.
    origin_ns: Option<i64>,
    /// The first tick warns about collision meshes the core left out.
    mesh_warnings_due: bool,
}

impl ControllerNode {
    pub fn new(cfg: &ControllerNodeConfig) -> Result<ControllerNode, String> {
        Ok(ControllerNode {
            core: ControllerCore::new(cfg.core.clone()).map_err(|e| e.to_string())?,
            publish_timing: cfg.publish_timing,
            tfs: TfBuffer::default(),
            joint_states: vec![],
            targets: vec![],
            gripper: vec![],
            enable: vec![],
            arm_linked: vec![],
            gripper_replies: vec![],
            arm_replies: vec![],
            gripper_client: GripperClient::new(cfg.cell.clone()),
            arm_goals: cfg
                .cell
                .arm_by_action()
                .then(|| ArmGoalClient::new(cfg.cell.response_timeout_s)),
            gripper_status: GripperStatus {
                state: "idle",
                width: None,
                reason: String::new(),
            },
            started: false,
            replaying: false,
            status: None,
            was_halted: false,
            newest: None,
            origin_ns: None,
            mesh_warnings_due: true,
        })
    }

    pub fn core(&self) -> &ControllerCore {
        &self.core
    }

    /// Queues an input for the next tick (TF is taken at once: it only poses targets).
    pub fn on(&mut self, input: ControllerIn) {
        match input {
            ControllerIn::JointState(js) => self.joint_states.push(js),
            ControllerIn::Target { pose, received_ns } => self.targets.push((pose, received_ns)),
            ControllerIn::Gripper(w) => self.gripper.push(w),
            ControllerIn::Tf(tf) => {
                self.tfs.insert(&tf);
            }
            ControllerIn::Enable(on) => self.enable.push(on),
            ControllerIn::ArmLinked(on) => self.arm_linked.push(on),
            ControllerIn::GripperWidth(w) => {
                self.gripper_client.measured(w);
                self.gripper_status.width = self.gripper_client.measured_width();
            }
            ControllerIn::GripperReply { seq, reply } => self.gripper_replies.push((seq, reply)),
            ControllerIn::ArmReply { seq, reply } => self.arm_replies.push((seq, reply)),
        }
    }

    /// The gripper client's outputs as the node's.
    fn gripper_outputs(&mut self, now_ns: i64, g: Vec<GripperOut>, out: &mut Vec<ControllerOut>) {
        for o in g {
            match o {
                GripperOut::Send {
                    seq,
                    request,
                    cancel,
                } => {
                    let record = request.record(now_ns);
                    out.push(ControllerOut::Gripper {
                        seq,
                        request,
                        cancel,
                        record,
                    });
                }
                GripperOut::State {
                    state,
                    reason,
                    warn,
                } => {
                    if warn {
                        out.push(ControllerOut::Log(Log::warn(
                            "gripper",
                            format!("gripper: {reason}"),
                        )));
                    }
                    self.gripper_status.state = state;
                    self.gripper_status.reason = reason;
                }
            }
        }
    }

    /// One tick at `now_ns` (the controller's clock): consumes the queued inputs, then steps
    /// the core (`early`: an early tick, [`ControllerCore::tick_on_target`]). Returns whether
    /// the tick ran (an early tick declines when it would not command the new target: the
    /// regular tick then decides) and, if so, whether it sent an arm command.
    pub fn tick(&mut self, now_ns: i64, early: bool, out: &mut Vec<ControllerOut>) -> Tick {
        if std::mem::take(&mut self.mesh_warnings_due) {
            out.extend(self.core.skipped_meshes().iter().map(|e| {
                ControllerOut::Log(Log {
                    always: true,
                    ..Log::warn(
                        "collision_mesh",
                        format!("collision checks leave out {e} (collision.allow_missing_meshes)"),
                    )
                })
            }));
        }
        let origin = *self
            .origin_ns
            .get_or_insert(now_ns - now_ns.rem_euclid(1_000_000_000));
        let secs = |ns: i64| (ns - origin) as f64 * 1e-9;
        let now = secs(now_ns);
        let mut consumed = ControllerTickInputs {
            stamp: Time::from_nanos(now_ns),
            time_origin: Time::from_nanos(origin),
            early,
            ..Default::default()
        };
        for js in std::mem::take(&mut self.joint_states) {
            let header_ns = js.header.stamp.as_nanos();
            let header_s = (header_ns != 0).then(|| secs(header_ns));
            if let Err(e) = self
                .core
                .on_joint_state_sample(now, header_s, &js.name, &js.position)
            {
                out.push(ControllerOut::Log(Log::warn(
                    "joint_states",
                    format!("joint_states: {e}"),
                )));
            }
            consumed.joint_states.push(JointSample {
                stamp: js.header.stamp,
                name: js.name,
                position: js.position,
            });
        }
        for (pose, received_ns) in std::mem::take(&mut self.targets) {
            consumed.targets.push(pose.header.stamp);
            self.newest = Some((pose.header.stamp.as_nanos(), received_ns));
            let frame = pose.header.frame_id.trim_start_matches('/');
            let in_base = match target_in_base(&pose.pose, frame, &self.tfs) {
                Ok(iso) => iso,
                Err((key, msg)) => {
                    out.push(ControllerOut::Log(Log::warn(
                        key,
                        format!("target pose in frame `{frame}` rejected: {msg}"),
                    )));
                    continue;
                }
            };
            let (q, t) = (in_base.rotation, in_base.translation.vector);
            if let Err(e) = self.core.on_target(
                now,
                crate::BASE_FRAME,
                [t.x, t.y, t.z],
                [q.i, q.j, q.k, q.w],
            ) {
                out.push(ControllerOut::Log(Log::warn(
                    "target",
                    format!("target pose rejected: {e}"),
                )));
            }
        }
        for w in std::mem::take(&mut self.gripper) {
            consumed.gripper_widths.push(w);
            if let Err(e) = self.core.on_gripper(w) {
                out.push(ControllerOut::Log(Log::warn(
                    "gripper",
                    format!("gripper target rejected: {e}"),
                )));
            }
        }
        for on in std::mem::take(&mut self.enable) {
            let cleared = on && self.core.halted().is_some();
            consumed.enable.push(on);
            self.core.set_enabled(on);
            let msg = match (on, cleared) {
                (true, true) => {
                    "commanding enabled: divergence halt cleared, resuming from the measured position"
                }
                (true, false) => "commanding enabled",
                _ => "commanding disabled",
            };
            out.push(ControllerOut::Log(Log::info(msg)));
            out.push(ControllerOut::EnableReply(msg.into()));
        }
        for linked in std::mem::take(&mut self.arm_linked) {
            consumed.arm_linked.push(linked);
            self.core.set_arm_linked(linked, now);
        }
        // The cell's answers: a refused or aborted trajectory goal halts (recorded, so a
        // replay halts at the same tick); the gripper's only change what `~/status` says.
        let mut faults = vec![];
        if let Some(goals) = self.arm_goals.as_mut().filter(|_| !self.replaying) {
            for (seq, reply) in std::mem::take(&mut self.arm_replies) {
                faults.extend(goals.reply(seq, reply));
            }
            faults.extend(goals.tick(now));
        }
        for reason in faults {
            self.core.cell_fault(reason.clone());
            consumed.cell_faults.push(reason);
        }
        let mut g = vec![];
        if !self.started {
            self.started = true;
            self.gripper_client.start(now, &mut g);
        }
        for (seq, reply) in std::mem::take(&mut self.gripper_replies) {
            self.gripper_client.reply(seq, reply, &mut g);
        }
        if !self.replaying {
            self.gripper_client.tick(now, &mut g);
        }
        self.gripper_outputs(now_ns, g, out);
        out.push(ControllerOut::Inputs(consumed));

        let tick = if early {
            self.core.tick_on_target(now)
        } else {
            Some(self.core.tick(now))
        };
        let Some(tick) = tick else {
            return Tick::Declined;
        };
        self.outputs(&tick, now_ns, early, out)
    }

    /// The messages of a tick the core decided.
    fn outputs(
        &mut self,
        tick: &twinloop_robot::Tick,
        now_ns: i64,
        early: bool,
        out: &mut Vec<ControllerOut>,
    ) -> Tick {
        if let (false, ArmTick::Nothing(reason @ Reason::Halted(_))) = (self.was_halted, &tick.arm)
        {
            out.push(ControllerOut::Log(Log::error("halt", reason.to_string())));
        }
        self.was_halted = self.core.halted().is_some();
        let status = status_of(&tick.arm, Time::from_nanos(now_ns), &self.gripper_status);
        let states = (status.state.clone(), self.gripper_status.state);
        let due = match &self.status {
            Some((s, at)) => *s != states || now_ns - at >= STATUS_EVERY_NS,
            None => true,
        };
        if due {
            self.status = Some((states, now_ns));
            out.push(ControllerOut::Status(status));
        }
        let sent = match &tick.arm {
            ArmTick::Command(traj) => {
                self.send_arm(traj, now_ns, out);
                true
            }
            ArmTick::Hold(traj, reason) => {
                self.send_arm(traj, now_ns, out);
                out.push(ControllerOut::Log(Log::warn(
                    kind_of(reason),
                    format!("holding: {reason}"),
                )));
                true
            }
            ArmTick::Nothing(reason) => {
                out.push(ControllerOut::Log(Log::new(
                    crate::Level::Info,
                    kind_of(reason),
                    format!("not commanding: {reason}"),
                )));
                false
            }
        };
        // A tick that sent reports the target it carried, or forgets it (nothing was sent).
        if let (true, Some((stamp_ns, received_ns)), true) =
            (self.publish_timing, self.newest.take(), sent)
        {
            out.push(ControllerOut::Timing(ControllerTiming {
                target_stamp: Time::from_nanos(stamp_ns),
                target_received: Time::from_nanos(received_ns),
                tick: Time::from_nanos(now_ns),
                published: Time::default(),
                early,
            }));
        }
        if let Some(g) = tick.gripper {
            let mut o = vec![];
            let now_s = (now_ns - self.origin_ns.unwrap_or(0)) as f64 * 1e-9;
            self.gripper_client.target(g.width_m, now_s, &mut o);
            self.gripper_outputs(now_ns, o, out);
        }
        Tick::Ran { sent }
    }

    /// An arm trajectory on the topic, or as a goal.
    fn send_arm(&mut self, traj: &ArmTrajectory, now_ns: i64, out: &mut Vec<ControllerOut>) {
        let trajectory = self.arm_command(traj);
        let now_s = (now_ns - self.origin_ns.unwrap_or(0)) as f64 * 1e-9;
        match self.arm_goals.as_mut() {
            Some(goals) => out.push(ControllerOut::ArmGoal {
                seq: goals.sent(now_s),
                trajectory,
            }),
            None => out.push(ControllerOut::Arm(trajectory)),
        }
    }

    /// The trajectory as a stock joint_trajectory_controller takes it: stamped with its first
    /// knot's time, every point with positions, velocities and accelerations, the last at rest.
    fn arm_command(&self, traj: &ArmTrajectory) -> JointTrajectory {
        let origin = self.origin_ns.unwrap_or(0);
        JointTrajectory {
            header: Header::new(origin + (traj.start_s * 1e9).round() as i64, ""),
            joint_names: self.core.joint_names().to_vec(),
            points: traj
                .points
                .iter()
                .map(|p| JointTrajectoryPoint {
                    positions: p.positions.to_vec(),
                    velocities: p.velocities.to_vec(),
                    accelerations: p.accelerations.to_vec(),
                    time_from_start: Duration::from_secs_f64(p.time_from_start_s),
                    ..Default::default()
                })
                .collect(),
        }
    }

    /// Feeds a recorded tick (`~/inputs`) and runs it: the joint states, gripper targets and
    /// enable calls it took, and the targets it took found by stamp through `target` (the
    /// replayed policy's; one not found is left out and counted in the returned number).
    pub fn replay_tick(
        &mut self,
        rec: &ControllerTickInputs,
        mut target: impl FnMut(i64) -> Option<PoseStamped>,
        out: &mut Vec<ControllerOut>,
    ) -> usize {
        let mut missing = 0;
        // A replay starts where the live controller's time began.
        self.origin_ns.get_or_insert(rec.time_origin.as_nanos());
        for js in &rec.joint_states {
            self.on(ControllerIn::JointState(JointState {
                header: Header {
                    stamp: js.stamp,
                    frame_id: String::new(),
                },
                name: js.name.clone(),
                position: js.position.clone(),
                ..Default::default()
            }));
        }
        for stamp in &rec.targets {
            match target(stamp.as_nanos()) {
                Some(pose) => self.on(ControllerIn::Target {
                    pose,
                    received_ns: 0,
                }),
                None => missing += 1,
            }
        }
        for w in &rec.gripper_widths {
            self.on(ControllerIn::Gripper(*w));
        }
        for on in &rec.enable {
            self.on(ControllerIn::Enable(*on));
        }
        for linked in &rec.arm_linked {
            self.on(ControllerIn::ArmLinked(*linked));
        }
        self.replaying = true;
        // The recorded faults stand in for the cell's answers, which a replay has not got.
        for reason in &rec.cell_faults {
            self.core.cell_fault(reason.clone());
        }
        self.tick(rec.stamp.as_nanos(), rec.early, out);
        missing
    }
}

/// What a tick did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tick {
    /// An early tick that would not command its target: the regular tick decides.
    Declined,
    /// It ran; `sent`: an arm command (or hold) went out.
    Ran { sent: bool },
}

/// When the controller ticks, on a monotonic clock (ns): a fixed grid at the rate and, with
/// early ticks on, one as soon as a target arrives, no sooner than [`MIN_EARLY_TICK`] of a
/// period after the last command (the core's minimum, plus a margin for its clock being the
/// system clock); an early tick's command restarts the period.
#[derive(Clone, Debug)]
pub struct TickSchedule {
    period_ns: i64,
    min_gap_ns: i64,
    next_ns: i64,
    last_sent_ns: Option<i64>,
}

impl TickSchedule {
    pub fn new(rate_hz: f64, start_ns: i64) -> TickSchedule {
        let period_ns = ((1e9 / rate_hz).round() as i64).max(1);
        TickSchedule {
            period_ns,
            min_gap_ns: (period_ns as f64 * MIN_EARLY_TICK) as i64 + 50_000,
            next_ns: start_ns,
            last_sent_ns: None,
        }
    }

    /// The next regular tick.
    pub fn next_ns(&self) -> i64 {
        self.next_ns
    }

    /// When an early tick woken at `now_ns` should run: at once, or a moment later when a
    /// command went out just before (a target on the last tick's heels).
    pub fn early_start_ns(&self, now_ns: i64) -> i64 {
        match self.last_sent_ns {
            Some(t) if t + self.min_gap_ns < self.next_ns => now_ns.max(t + self.min_gap_ns),
            _ => now_ns,
        }
    }

    /// After a tick that started at `started_ns` ran: an early tick's command restarts the
    /// period, a regular one keeps the grid; far behind (a suspended process), the grid
    /// restarts at `now_ns` instead of bursting to catch up.
    pub fn ran(&mut self, started_ns: i64, early: bool, sent: bool, now_ns: i64) {
        if sent {
            self.last_sent_ns = Some(started_ns);
        }
        self.next_ns = if early {
            started_ns + self.period_ns
        } else {
            self.next_ns + self.period_ns
        };
        if now_ns > self.next_ns + 10 * self.period_ns {
            self.next_ns = now_ns;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn joint_state(stamp_ns: i64, q: f64) -> JointState {
        let mut name: Vec<String> = (1..=7).map(|i| format!("panda_joint{i}")).collect();
        name.extend(["panda_finger_joint1".into(), "panda_finger_joint2".into()]);
        let mut position = twinloop_robot::panda::READY.to_vec();
        position[0] = q;
        position.extend([0.02, 0.02]);
        JointState {
            header: Header::new(stamp_ns, ""),
            name,
            position,
            ..Default::default()
        }
    }

    fn target(stamp_ns: i64) -> PoseStamped {
        PoseStamped {
            header: Header::new(stamp_ns, crate::BASE_FRAME),
            pose: Pose {
                position: Point {
                    x: 0.45,
                    y: 0.05,
                    z: 0.45,
                },
                orientation: Quaternion {
                    x: 1.0,
                    y: 0.0,
                    z: 0.0,
                    w: 0.0,
                },
            },
        }
    }

    fn arm(out: &[ControllerOut]) -> Vec<JointTrajectory> {
        out.iter()
            .filter_map(|o| match o {
                ControllerOut::Arm(a) => Some(a.clone()),
                _ => None,
            })
            .collect()
    }

    fn record(out: &[ControllerOut]) -> ControllerTickInputs {
        out.iter()
            .find_map(|o| match o {
                ControllerOut::Inputs(r) => Some(r.clone()),
                _ => None,
            })
            .unwrap()
    }

    /// A live run's records, fed to a fresh machine, give the live commands bit for bit.
    #[test]
    fn recorded_ticks_replay_exactly() {
        let cfg = ControllerNodeConfig::default();
        let mut live = ControllerNode::new(&cfg).unwrap();
        let mut records = vec![];
        let mut commands = vec![];
        let mut targets = std::collections::HashMap::new();
        for k in 0..60i64 {
            let t = 1_000_000_000 + k * 10_000_000;
            live.on(ControllerIn::JointState(joint_state(
                t - 2_000_000,
                0.001 * k as f64,
            )));
            if k % 10 == 3 {
                let p = target(t - 5_000_000);
                targets.insert(p.header.stamp.as_nanos(), p.clone());
                live.on(ControllerIn::Target {
                    pose: p,
                    received_ns: t,
                });
                live.on(ControllerIn::Gripper(0.04));
            }
            if k == 30 {
                live.on(ControllerIn::Enable(false));
            }
            if k == 35 {
                live.on(ControllerIn::Enable(true));
            }
            let mut out = vec![];
            live.tick(t, k % 10 == 3, &mut out);
            records.push(record(&out));
            commands.extend(arm(&out));
        }
        assert!(commands.len() > 20, "{} commands", commands.len());
        let mut again = ControllerNode::new(&cfg).unwrap();
        let mut replayed = vec![];
        for r in &records {
            let mut out = vec![];
            let missing = again.replay_tick(r, |s| targets.get(&s).cloned(), &mut out);
            assert_eq!(missing, 0);
            assert_eq!(
                &record(&out),
                r,
                "the replayed tick consumed what the live one did"
            );
            replayed.extend(arm(&out));
        }
        assert_eq!(replayed, commands);
    }

    #[test]
    fn bad_targets_are_logged_and_dropped() {
        let mut c = ControllerNode::new(&ControllerNodeConfig::default()).unwrap();
        let mut p = target(1);
        p.header.frame_id = "nowhere".into();
        c.on(ControllerIn::Target {
            pose: p.clone(),
            received_ns: 0,
        });
        p.header.frame_id = crate::BASE_FRAME.into();
        p.pose.position.x = f64::NAN;
        c.on(ControllerIn::Target {
            pose: p,
            received_ns: 0,
        });
        let mut out = vec![];
        c.tick(10, false, &mut out);
        let keys: Vec<&str> = out
            .iter()
            .filter_map(|o| match o {
                ControllerOut::Log(l) => Some(l.key.as_str()),
                _ => None,
            })
            .collect();
        assert!(keys.contains(&"target_frame"), "{keys:?}");
        assert!(keys.contains(&"target_nonfinite"), "{keys:?}");
        assert!(arm(&out).is_empty());
    }

    #[test]
    fn schedule_keeps_the_grid_and_restarts_on_early_ticks() {
        let mut s = TickSchedule::new(100.0, 0);
        assert_eq!(s.next_ns(), 0);
        s.ran(0, false, true, 0);
        assert_eq!(s.next_ns(), 10_000_000);
        // A target 0.5 ms after that command waits for the minimum gap (1 ms + margin).
        assert_eq!(s.early_start_ns(500_000), 1_050_000);
        s.ran(4_000_000, true, true, 4_000_000);
        assert_eq!(s.next_ns(), 14_000_000);
        // Far behind: restart instead of bursting.
        s.ran(14_000_000, false, true, 500_000_000);
        assert_eq!(s.next_ns(), 500_000_000);
    }
}
