//! `twinloop controller`: the DDS adapter of [`ControllerNode`]. The control loop runs at
//! SCHED_FIFO priority when allowed; it sleeps until the next tick of [`TickSchedule`] or, with
//! early ticks, until a target arrives (mio readiness of the target subscription).

use super::action::{ClientEvent, GoalClient};
use super::{advertise, drain, emit, subscribe, LOG_EVERY};
use anyhow::{Context as _, Result};
use std::time::{Duration, Instant};
use twinloop_graph::cell_client::{ArmReply, GripperReply, GripperRequest};
use twinloop_graph::controller::{
    ControllerIn, ControllerNode, ControllerNodeConfig, ControllerOut, Tick, TickSchedule,
};
use twinloop_graph::interfaces as io;
use twinloop_msgs::*;
use twinloop_runtime::{RosArgs, RosNode, Wake};

/// Sleeps until `deadline`; true when a target arrived first (`wake` watches the target
/// subscription, when early ticks are on), false at the deadline or on shutdown.
fn wait_for_target(
    node: &RosNode<ControllerNodeConfig>,
    wake: &mut Wake,
    deadline: Instant,
) -> bool {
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
    let mut node: RosNode<ControllerNodeConfig> = RosNode::new(
        io::nodes::CONTROLLER,
        ros_args,
        ControllerNodeConfig::default(),
    )?;
    let cfg = node.params.get();
    let mut ctl = ControllerNode::new(&cfg)
        .map_err(anyhow::Error::msg)
        .context("controller config")?;
    let t = &cfg.topics;
    let joint_states = subscribe(&mut node, &io::JOINT_STATES, &t.joint_states)?;
    let mut targets = subscribe(&mut node, &io::TARGET_POSE, &t.target_pose)?;
    let gripper = subscribe(&mut node, &io::GRIPPER_TARGET, &t.gripper_target)?;
    let tf = subscribe(&mut node, &io::TF, io::TF.name)?;
    let tf_static = subscribe(&mut node, &io::TF_STATIC, io::TF_STATIC.name)?;
    let mut wake = Wake::new().context("controller: event poll")?;
    if cfg.tick_on_target {
        wake.watch(&mut targets)
            .context("controller: watching the target subscription")?;
    }
    let cell = &cfg.cell;
    let arm_topic = io::arm::joint_trajectory(&cell.arm_controller);
    let arm_pub = advertise(&mut node, &io::ARM_COMMAND, &arm_topic)?;
    let mut arm_goals = if cell.arm_by_action() {
        let name = io::arm::follow_joint_trajectory(&cell.arm_controller);
        Some(GoalClient::<FollowJointTrajectory>::new(&mut node, &name)?)
    } else {
        None
    };
    let mut gripper_actions = GripperActions::new(&mut node, &cell.gripper)?;
    let gripper_states = subscribe(
        &mut node,
        &io::GRIPPER_JOINT_STATES,
        &io::gripper::joint_states(&cell.gripper),
    )?;
    let fingers = ctl.core().finger_joint_names();
    let goal_pub = advertise(
        &mut node,
        &io::CONTROLLER_GRIPPER_GOAL,
        io::CONTROLLER_GRIPPER_GOAL.name,
    )?;
    let enable = node.server::<SetBool>(io::CONTROLLER_ENABLE.name)?;
    let status_pub = advertise(
        &mut node,
        &io::CONTROLLER_STATUS,
        io::CONTROLLER_STATUS.name,
    )?;
    let inputs_pub = advertise(
        &mut node,
        &io::CONTROLLER_INPUTS,
        io::CONTROLLER_INPUTS.name,
    )?;
    let timing_pub = advertise(
        &mut node,
        &io::CONTROLLER_TIMING,
        io::CONTROLLER_TIMING.name,
    )?;
    node.log.info(&format!(
        "controller at {} Hz{}: {} -> {} {} (joints {}joint1..7); gripper {} ({})",
        cfg.core.rate_hz,
        if cfg.tick_on_target {
            ", and on each target's arrival"
        } else {
            ""
        },
        t.target_pose,
        cell.arm_controller,
        if cell.arm_by_action() {
            "follow_joint_trajectory goals"
        } else {
            "joint_trajectory topic"
        },
        cfg.core.joint_prefix,
        cell.gripper,
        cell.gripper_interface,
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
    let epoch = Instant::now();
    let mono_ns = || epoch.elapsed().as_nanos() as i64;
    let at = |ns: i64| epoch + Duration::from_nanos(ns.max(0) as u64);
    let mut schedule = TickSchedule::new(cfg.core.rate_hz, mono_ns());
    // Who called `~/enable`, in order, to answer each as the tick applies it.
    let mut callers = std::collections::VecDeque::new();
    let mut early = false;
    let mut out = Vec::new();
    // Until the robot's controller hears the commands, not following them is no fault.
    let mut linked = false;
    ctl.on(ControllerIn::ArmLinked(false));
    while node.ok() {
        if early {
            let start = schedule.early_start_ns(mono_ns());
            std::thread::sleep(at(start).saturating_duration_since(Instant::now()));
        }
        let started = mono_ns();
        let now_ns = node.now_ns();
        for m in drain(&tf).chain(drain(&tf_static)) {
            ctl.on(ControllerIn::Tf(m));
        }
        for m in drain(&joint_states) {
            // franka_ros2's merged /joint_states carries the fingers too.
            if let Some(w) = finger_width(&m, &fingers) {
                ctl.on(ControllerIn::GripperWidth(w));
            }
            ctl.on(ControllerIn::JointState(m));
        }
        for m in drain(&gripper_states) {
            if let Some(w) = finger_width(&m, &fingers) {
                ctl.on(ControllerIn::GripperWidth(w));
            }
        }
        for (seq, reply) in gripper_actions.poll() {
            ctl.on(ControllerIn::GripperReply { seq, reply });
        }
        if arm_goals.is_none() {
            let listeners = arm_pub.get_subscription_count(node.ros_node());
            if (listeners >= cell.arm_listeners as usize) != linked {
                linked = !linked;
                ctl.on(ControllerIn::ArmLinked(linked));
            }
        }
        if let Some(goals) = arm_goals.as_mut() {
            for (seq, e) in goals.poll() {
                if matches!(e, ClientEvent::Accepted) && !linked {
                    linked = true;
                    ctl.on(ControllerIn::ArmLinked(true));
                }
                let reply = match e {
                    ClientEvent::Accepted => ArmReply::Accepted,
                    ClientEvent::Rejected => ArmReply::Rejected,
                    ClientEvent::Ended(status, r) => ArmReply::Ended {
                        status,
                        error_code: r.error_code,
                        error_string: r.error_string,
                    },
                };
                ctl.on(ControllerIn::ArmReply { seq, reply });
            }
        }
        while let Ok(Some((pose, info))) = targets.take() {
            // RustDDS's receive stamp (system clock), for `~/timing`.
            let received_ns = info.received_timestamp().map_or(0, |r| r.to_nanos());
            ctl.on(ControllerIn::Target { pose, received_ns });
        }
        for m in drain(&gripper) {
            ctl.on(ControllerIn::Gripper(m.data));
        }
        while let Ok(Some((id, req))) = enable.receive_request() {
            callers.push_back(id);
            ctl.on(ControllerIn::Enable(req.data));
        }
        let tick = ctl.tick(now_ns, early, &mut out);
        let mut timing = None;
        for o in out.drain(..) {
            match o {
                ControllerOut::Arm(m) => {
                    let _ = arm_pub.publish(m);
                }
                ControllerOut::ArmGoal { seq, trajectory } => {
                    if let Some(goals) = arm_goals.as_mut() {
                        goals.send(
                            seq,
                            FollowJointTrajectoryGoal {
                                trajectory,
                                ..Default::default()
                            },
                        );
                    }
                }
                ControllerOut::Gripper {
                    seq,
                    request,
                    cancel,
                    record,
                } => {
                    if let Some(c) = cancel {
                        gripper_actions.cancel(c);
                    }
                    gripper_actions.send(seq, request);
                    let _ = goal_pub.publish(record);
                }
                ControllerOut::Status(m) => {
                    let _ = status_pub.publish(m);
                }
                ControllerOut::Inputs(m) => {
                    let _ = inputs_pub.publish(m);
                }
                ControllerOut::Timing(m) => timing = Some(m),
                ControllerOut::EnableReply(message) => {
                    if let Some(id) = callers.pop_front() {
                        let _ = enable.send_response(
                            id,
                            SetBoolResponse {
                                success: true,
                                message,
                            },
                        );
                    }
                }
                ControllerOut::Log(l) => emit(&node.log, &l, LOG_EVERY),
            }
        }
        if let Some(mut m) = timing {
            m.published = Time::from_nanos(node.now_ns());
            let _ = timing_pub.publish(m);
        }
        match tick {
            // Not commanded early: the regular tick decides, on the same grid.
            Tick::Declined => {}
            Tick::Ran { sent } => schedule.ran(started, early, sent, mono_ns()),
        }
        early = wait_for_target(&node, &mut wake, at(schedule.next_ns()));
    }
    node.log.info("controller stopped");
    Ok(())
}

/// The opening from the finger joints of a joint state (both, or twice the one present).
fn finger_width(m: &JointState, fingers: &[String; 2]) -> Option<f64> {
    let found: Vec<f64> = fingers
        .iter()
        .filter_map(|f| m.name.iter().position(|n| n == f))
        .filter_map(|i| m.position.get(i).copied())
        .collect();
    match found.as_slice() {
        [a, b] => Some(a + b),
        [a] => Some(2.0 * a),
        _ => None,
    }
}

/// franka_gripper's four actions, and which one each numbered goal went to.
struct GripperActions {
    moves: GoalClient<Move>,
    grasps: GoalClient<Grasp>,
    homing: GoalClient<Homing>,
    command: GoalClient<GripperCommandAction>,
    sent_to: Vec<(u64, &'static str)>,
}

impl GripperActions {
    fn new(node: &mut RosNode<ControllerNodeConfig>, gripper: &str) -> Result<Self> {
        use io::gripper::{action, COMMAND, GRASP, HOMING, MOVE};
        Ok(GripperActions {
            moves: GoalClient::new(node, &action(gripper, MOVE))?,
            grasps: GoalClient::new(node, &action(gripper, GRASP))?,
            homing: GoalClient::new(node, &action(gripper, HOMING))?,
            command: GoalClient::new(node, &action(gripper, COMMAND))?,
            sent_to: vec![],
        })
    }

    fn send(&mut self, seq: u64, r: GripperRequest) {
        let action = r.action();
        match r {
            GripperRequest::Move { width, speed } => {
                self.moves.send(seq, MoveGoal { width, speed })
            }
            GripperRequest::Grasp {
                width,
                inner,
                outer,
                speed,
                force,
            } => self.grasps.send(
                seq,
                GraspGoal {
                    width,
                    epsilon: GraspEpsilon { inner, outer },
                    speed,
                    force,
                },
            ),
            GripperRequest::Homing => self.homing.send(seq, HomingGoal::default()),
            GripperRequest::Command {
                position,
                max_effort,
            } => self.command.send(
                seq,
                GripperCommandGoal {
                    command: GripperCommand {
                        position,
                        max_effort,
                    },
                },
            ),
        };
        self.sent_to.retain(|(s, _)| *s + 64 > seq);
        self.sent_to.push((seq, action));
    }

    fn cancel(&mut self, seq: u64) {
        use io::gripper::{COMMAND, GRASP, HOMING, MOVE};
        match self
            .sent_to
            .iter()
            .find(|(s, _)| *s == seq)
            .map(|(_, a)| *a)
        {
            Some(MOVE) => self.moves.cancel(seq),
            Some(GRASP) => self.grasps.cancel(seq),
            Some(HOMING) => self.homing.cancel(seq),
            Some(COMMAND) => self.command.cancel(seq),
            _ => {}
        }
    }

    fn poll(&mut self) -> Vec<(u64, GripperReply)> {
        fn franka<R>(
            events: Vec<(u64, ClientEvent<R>)>,
            result: impl Fn(R) -> (bool, String),
        ) -> impl Iterator<Item = (u64, GripperReply)> {
            events.into_iter().map(move |(seq, e)| match e {
                ClientEvent::Accepted => (seq, GripperReply::Accepted),
                ClientEvent::Rejected => (seq, GripperReply::Rejected),
                ClientEvent::Ended(status, r) => {
                    let (success, error) = result(r);
                    let reply = GripperReply::Franka {
                        status,
                        success,
                        error,
                    };
                    (seq, reply)
                }
            })
        }
        let mut out: Vec<(u64, GripperReply)> = vec![];
        out.extend(franka(self.moves.poll(), |r| (r.success, r.error)));
        out.extend(franka(self.grasps.poll(), |r| (r.success, r.error)));
        out.extend(franka(self.homing.poll(), |r| (r.success, r.error)));
        for (seq, e) in self.command.poll() {
            match e {
                ClientEvent::Accepted => out.push((seq, GripperReply::Accepted)),
                ClientEvent::Rejected => out.push((seq, GripperReply::Rejected)),
                ClientEvent::Ended(status, r) => out.push((
                    seq,
                    GripperReply::Command {
                        status,
                        position: r.position,
                        stalled: r.stalled,
                        reached_goal: r.reached_goal,
                    },
                )),
            }
        }
        out
    }
}
