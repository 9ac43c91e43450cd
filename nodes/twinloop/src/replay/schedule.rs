//! The replay's scheduler: which state machine gets which bag message when, and when a
//! recorded policy step or controller tick is repeated (the module docs of `replay` say how).

use super::report;
use anyhow::Result;
use std::collections::{BTreeMap, HashMap, VecDeque};
use twinloop_bag::{BagMessage, BagWriter, ChannelHandle};
use twinloop_graph::controller::{ControllerIn, ControllerNode, ControllerOut};
use twinloop_graph::fusion::{FusionIn, FusionNode, FusionOut};
use twinloop_graph::interfaces::{self as io, camera, camera::Stream as Cam};
use twinloop_graph::policy::{PolicyIn, PolicyNode, PolicyOut};
use twinloop_graph::{Level, Log};
use twinloop_msgs::*;

/// How long (bag time) a recorded step or tick waits for an input it read to be logged.
const RECORD_WAIT_NS: i64 = 1_000_000_000;
/// Produced targets kept for recorded ticks to pick by stamp.
const TARGETS_KEPT: usize = 4096;
/// The produced messages, and the bag they go to.
pub(super) struct Out {
    pub(super) writer: Option<BagWriter>,
    pub(super) handles: HashMap<String, ChannelHandle>,
    pub(super) produced: BTreeMap<&'static str, report::Stream>,
}

impl Out {
    pub(super) fn emit<T: RosMessage>(
        &mut self,
        topic: &'static str,
        log_ns: i64,
        msg: &T,
    ) -> Result<()> {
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
        self.produced.entry(topic).or_default().push((t, cdr));
        Ok(())
    }
}

pub(super) const CLOUD: &str = io::CLOUD.name;
pub(super) const TARGET: &str = io::TARGET_POSE.name;
pub(super) const GRIP_TARGET: &str = io::GRIPPER_TARGET.name;
pub(super) const ARM_CMD: &str = io::ARM_COMMAND.name;
/// `io::CONTROLLER_GRIPPER_GOAL` resolved for the node's default name (checked by a test).
pub(super) const GRIP_CMD: &str = "/controller/gripper_goal";
pub(super) const PRODUCED: [&str; 5] = [CLOUD, TARGET, GRIP_TARGET, ARM_CMD, GRIP_CMD];

/// The three machines and what the schedule holds for them.
pub(super) struct Replay {
    pub(super) fusion: FusionNode,
    pub(super) policy: PolicyNode,
    pub(super) controller: ControllerNode,
    /// The bag holds the policy's records: it steps on them only.
    pub(super) step_records: bool,
    /// The bag holds the controller's records: it ticks on them only.
    pub(super) tick_records: bool,
    pub(super) pending_steps: VecDeque<(i64, PolicyStepInputs)>,
    pub(super) pending_ticks: VecDeque<(i64, ControllerTickInputs)>,
    /// Log times of the last policy step and controller tick records in the bag.
    pub(super) last_step_record_ns: Option<u64>,
    pub(super) last_tick_record_ns: Option<u64>,
    /// The produced targets by stamp, for recorded ticks.
    pub(super) targets: BTreeMap<i64, PoseStamped>,
    pub(super) period_ns: i64,
    pub(super) next_tick_ns: Option<i64>,
    /// The machines' warnings and errors, by node and kind.
    pub(super) problems: BTreeMap<String, u64>,
    pub(super) ticks: u64,
    pub(super) steps: u64,
}

impl Replay {
    /// Counts the machines' warnings and errors by kind, printing the first of each kind.
    pub(super) fn tally(&mut self, node: &str, log: &Log) {
        if log.level >= Level::Warn {
            let n = self
                .problems
                .entry(format!("{node}: {}", log.key))
                .or_default();
            if *n == 0 {
                println!("  {node}: {}", log.text);
            }
            *n += 1;
        }
    }

    /// One bag message to the machines that read it.
    pub(super) fn on_message(&mut self, m: &BagMessage, now: i64, out: &mut Out) -> Result<()> {
        let mut fusion_out = vec![];
        let mut policy_out = vec![];
        let names = io::CAMERA_NAMES;
        match &*m.topic {
            t if t == io::TF.name || t == io::TF_STATIC.name => {
                let tf: TFMessage = from_cdr(&m.data)?;
                self.controller.on(ControllerIn::Tf(tf.clone()));
                self.policy
                    .on(PolicyIn::Tf(tf.clone()), now, &mut policy_out);
                self.fusion.on(FusionIn::Tf(tf), now, &mut fusion_out);
            }
            t if t == io::JOINT_STATES.name => {
                let js: JointState = from_cdr(&m.data)?;
                if !self.tick_records {
                    self.controller.on(ControllerIn::JointState(js.clone()));
                }
                self.policy
                    .on(PolicyIn::JointState(js.clone()), now, &mut policy_out);
                self.fusion
                    .on(FusionIn::JointState(js), now, &mut fusion_out);
            }
            t if self.step_records && t == io::POLICY_INPUTS.absolute() => {
                self.pending_steps.push_back((now, from_cdr(&m.data)?));
                self.last_step_record_ns = Some(m.log_time_ns);
            }
            t if self.tick_records && t == io::CONTROLLER_INPUTS.absolute() => {
                self.pending_ticks.push_back((now, from_cdr(&m.data)?));
                self.last_tick_record_ns = Some(m.log_time_ns);
            }
            t if t == io::POINT_INDICATOR.name || t == io::CLICKED_POINT.name => {
                self.policy.on(
                    PolicyIn::Indicator(from_cdr(&m.data)?),
                    now,
                    &mut policy_out,
                );
            }
            t if t == io::TASK.name => {
                self.policy
                    .on(PolicyIn::Task(from_cdr(&m.data)?), now, &mut policy_out);
            }
            t if t == io::GAPARTS.name => {
                self.policy
                    .on(PolicyIn::GaParts(from_cdr(&m.data)?), now, &mut policy_out);
            }
            t if t == io::OBJECT_JOINT_STATES.name => {
                self.policy.on(
                    PolicyIn::ObjectJoints(from_cdr(&m.data)?),
                    now,
                    &mut policy_out,
                );
            }
            t => {
                let input = match camera::parse(t, &names) {
                    Some((i, Cam::Color)) => FusionIn::Color(i, from_cdr(&m.data)?),
                    Some((i, Cam::Depth)) => FusionIn::Depth(i, from_cdr(&m.data)?),
                    Some((i, Cam::Info)) => FusionIn::Info(i, from_cdr(&m.data)?),
                    None => return Ok(()),
                };
                self.fusion.on(input, now, &mut fusion_out);
            }
        }
        self.fusion.poll(now, &mut fusion_out);
        for o in fusion_out {
            match o {
                FusionOut::Cloud(c) => {
                    out.emit(CLOUD, now, &c)?;
                    self.policy.on(PolicyIn::Cloud(c), now, &mut policy_out);
                }
                FusionOut::Log(l) => self.tally("fusion", &l),
                FusionOut::Timing(_) => {}
            }
        }
        if self.step_records {
            self.run_recorded_steps(now, false, &mut policy_out);
        } else {
            self.policy.poll(now, &mut policy_out);
        }
        self.policy_outputs(policy_out, now, out)?;
        if self.tick_records {
            self.run_recorded_ticks(now, false, out)?;
        }
        Ok(())
    }

    /// The policy's targets to the bag and to the controller (as over the wire).
    pub(super) fn policy_outputs(
        &mut self,
        outs: Vec<PolicyOut>,
        now: i64,
        out: &mut Out,
    ) -> Result<()> {
        for o in outs {
            match o {
                PolicyOut::Target(t) => {
                    self.steps += 1;
                    out.emit(TARGET, now, &t)?;
                    if self.tick_records {
                        self.targets.insert(t.header.stamp.as_nanos(), t);
                        if self.targets.len() > TARGETS_KEPT {
                            self.targets.pop_first();
                        }
                    } else {
                        self.controller.on(ControllerIn::Target {
                            pose: t,
                            received_ns: now,
                        });
                    }
                }
                PolicyOut::Gripper(g) => {
                    out.emit(GRIP_TARGET, now, &g)?;
                    if !self.tick_records {
                        self.controller.on(ControllerIn::Gripper(g.data));
                    }
                }
                PolicyOut::Log(l) => self.tally("policy", &l),
                PolicyOut::Inputs(_) | PolicyOut::Latency(_) | PolicyOut::ResetReply(_) => {}
            }
        }
        Ok(())
    }

    /// The recorded steps, in order, once every input each read is held (or the bag, now at
    /// `now`, has moved `RECORD_WAIT_NS` past it; at the end, all of them).
    pub(super) fn run_recorded_steps(&mut self, now: i64, at_end: bool, out: &mut Vec<PolicyOut>) {
        while let Some((logged, rec)) = self.pending_steps.front() {
            if !(at_end || now >= logged + RECORD_WAIT_NS || self.policy.holds(rec)) {
                break;
            }
            let (_, rec) = self.pending_steps.pop_front().expect("front");
            self.policy.step_recorded(&rec, out);
        }
    }

    /// The recorded ticks, in order, once the targets each took have been made again (or the
    /// bag has moved `RECORD_WAIT_NS` past it); their commands are logged at `now`.
    pub(super) fn run_recorded_ticks(
        &mut self,
        now: i64,
        at_end: bool,
        out: &mut Out,
    ) -> Result<()> {
        while let Some((logged, rec)) = self.pending_ticks.front() {
            let ready = rec
                .targets
                .iter()
                .all(|s| self.targets.contains_key(&s.as_nanos()));
            if !(ready || at_end || now >= logged + RECORD_WAIT_NS) {
                break;
            }
            let (_, rec) = self.pending_ticks.pop_front().expect("front");
            let mut outs = vec![];
            let targets = &self.targets;
            let missing =
                self.controller
                    .replay_tick(&rec, |s| targets.get(&s).cloned(), &mut outs);
            if missing > 0 {
                *self
                    .problems
                    .entry("controller: a target it took was not produced".into())
                    .or_default() += missing as u64;
            }
            self.controller_outputs(outs, now, out)?;
        }
        Ok(())
    }

    /// Controller ticks strictly before `until` on the grid (a tick at T follows every message
    /// logged at or before T).
    pub(super) fn tick_until(&mut self, until: i64, out: &mut Out) -> Result<()> {
        let mut next = *self.next_tick_ns.get_or_insert(until);
        while next < until {
            let mut outs = vec![];
            self.controller.tick(next, false, &mut outs);
            self.controller_outputs(outs, next, out)?;
            next += self.period_ns;
        }
        self.next_tick_ns = Some(next);
        Ok(())
    }

    pub(super) fn controller_outputs(
        &mut self,
        outs: Vec<ControllerOut>,
        log_ns: i64,
        out: &mut Out,
    ) -> Result<()> {
        self.ticks += 1;
        for o in outs {
            match o {
                ControllerOut::Arm(m) | ControllerOut::ArmGoal { trajectory: m, .. } => {
                    out.emit(ARM_CMD, log_ns, &m)?
                }
                ControllerOut::Gripper { record, .. } => out.emit(GRIP_CMD, log_ns, &record)?,
                ControllerOut::Log(l) => self.tally("controller", &l),
                _ => {}
            }
        }
        Ok(())
    }
}
