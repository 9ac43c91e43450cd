//! `twinloop controller`: the DDS adapter of [`ControllerNode`]. The control loop runs at
//! SCHED_FIFO priority when allowed; it sleeps until the next tick of [`TickSchedule`] or, with
//! early ticks, until a target arrives (mio readiness of the target subscription).

use super::{advertise, drain, emit, subscribe, LOG_EVERY};
use anyhow::{Context as _, Result};
use std::time::{Duration, Instant};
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
    let arm_pub = advertise(&mut node, &io::ARM_COMMAND, &t.arm_command)?;
    let grip_pub = advertise(&mut node, &io::GRIPPER_COMMAND, &t.gripper_command)?;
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
    let epoch = Instant::now();
    let mono_ns = || epoch.elapsed().as_nanos() as i64;
    let at = |ns: i64| epoch + Duration::from_nanos(ns.max(0) as u64);
    let mut schedule = TickSchedule::new(cfg.core.rate_hz, mono_ns());
    // Who called `~/enable`, in order, to answer each as the tick applies it.
    let mut callers = std::collections::VecDeque::new();
    let mut early = false;
    let mut out = Vec::new();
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
            ctl.on(ControllerIn::JointState(m));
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
                ControllerOut::Gripper(m) => {
                    let _ = grip_pub.publish(m);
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
