//! `twinloop policy`: the DDS adapter of [`PolicyNode`]. It wakes when its driver (the cloud,
//! or joint states) brings data, hands everything that arrived to the machine in a fixed order
//! (TF, indicator, part state, joint states, clouds, reset), polls it and publishes.

use super::{advertise, drain, emit, subscribe, LOG_EVERY};
use anyhow::{Context as _, Result};
use clap::Args;
use std::time::Duration;
use twinloop_graph::interfaces as io;
use twinloop_graph::policy::{
    package_dir, policy_info, PolicyIn, PolicyNode, PolicyNodeConfig, PolicyOut, Stepping,
};
use twinloop_msgs::*;
use twinloop_policy::PolicyRunner;
use twinloop_runtime::{RosArgs, RosNode, Wake};

#[derive(Args)]
pub struct PolicyArgs {}

pub fn run(_args: PolicyArgs, ros_args: RosArgs) -> Result<()> {
    let mut node: RosNode<PolicyNodeConfig> =
        RosNode::new(io::nodes::POLICY, ros_args, PolicyNodeConfig::default())?;
    let cfg = node.params.get();
    let dir = package_dir(&cfg.policy);
    let runner = PolicyRunner::load(&dir)
        .map_err(|e| anyhow::anyhow!("{e}"))
        .with_context(|| format!("policy package {}", dir.display()))?;
    let info = policy_info(&cfg.policy, &dir, runner.manifest()).map_err(anyhow::Error::msg)?;
    let mut policy = PolicyNode::new(runner, &cfg, Stepping::Live, node.now_ns());
    let t = &cfg.topics;
    let mut clouds = if policy.reads_points() || policy.steps_on_clouds() {
        Some(subscribe(&mut node, &io::CLOUD, &t.cloud)?)
    } else {
        None
    };
    let mut joints = subscribe(&mut node, &io::JOINT_STATES, &t.joint_states)?;
    let mut wake = Wake::new().context("policy: event poll")?;
    match (&mut clouds, policy.steps_on_clouds()) {
        (Some(sub), true) => wake.watch(sub),
        _ => wake.watch(&mut joints),
    }
    .context("policy: watching its driver")?;
    let indicator = subscribe(&mut node, &io::POINT_INDICATOR, &t.indicator)?;
    let clicked = subscribe(&mut node, &io::CLICKED_POINT, &t.clicked_point)?;
    let tf = subscribe(&mut node, &io::TF, io::TF.name)?;
    let tf_static = subscribe(&mut node, &io::TF_STATIC, io::TF_STATIC.name)?;
    let parts = if policy.is_expert() {
        Some((
            subscribe(&mut node, &io::TASK, &t.task)?,
            subscribe(&mut node, &io::GAPARTS, &t.gaparts)?,
            subscribe(&mut node, &io::OBJECT_JOINT_STATES, &t.object_joint_states)?,
        ))
    } else {
        None
    };
    let pose_pub = advertise(&mut node, &io::TARGET_POSE, &t.target_pose)?;
    let grip_pub = advertise(&mut node, &io::GRIPPER_TARGET, &t.gripper_target)?;
    let latency_pub = advertise(&mut node, &io::POLICY_LATENCY, io::POLICY_LATENCY.name)?;
    let inputs_pub = advertise(&mut node, &io::POLICY_INPUTS, io::POLICY_INPUTS.name)?;
    let reset_srv = node.server::<Trigger>(io::POLICY_RESET.name)?;
    // Kept to the end: a recorder that subscribes later still gets it (transient local).
    let info_pub = advertise(&mut node, &io::POLICY_INFO, io::POLICY_INFO.name)?;
    if let Err(e) = info_pub.publish(info) {
        node.log.warn(&format!("policy: publishing ~/info: {e:?}"));
    }
    let m = policy.manifest();
    node.log.info(&format!(
        "policy `{}` ({}) from {}: {} Hz, stepping on {}{}; -> {} + {}",
        m.name,
        if policy.is_expert() { "expert" } else { "onnx" },
        dir.display(),
        m.control_rate_hz,
        if policy.steps_on_clouds() {
            "point cloud"
        } else {
            "joint states"
        },
        if node.clock.is_sim() {
            " (sim time)"
        } else {
            ""
        },
        t.target_pose,
        t.gripper_target
    ));
    let mut callers = std::collections::VecDeque::new();
    let mut out = Vec::new();
    while node.ok() {
        let now = node.now_ns();
        let mut feed = |input| policy.on(input, now, &mut out);
        for m in drain(&tf_static).chain(drain(&tf)) {
            feed(PolicyIn::Tf(m));
        }
        for m in drain(&indicator).chain(drain(&clicked)) {
            feed(PolicyIn::Indicator(m));
        }
        if let Some((task, gaparts, objects)) = &parts {
            for m in drain(task) {
                feed(PolicyIn::Task(m));
            }
            for m in drain(gaparts) {
                feed(PolicyIn::GaParts(m));
            }
            for m in drain(objects) {
                feed(PolicyIn::ObjectJoints(m));
            }
        }
        for m in drain(&joints) {
            feed(PolicyIn::JointState(m));
        }
        if let Some(sub) = &clouds {
            // Only the newest cloud matters; older ones in the queue are skipped.
            if let Some(m) = drain(sub).last() {
                feed(PolicyIn::Cloud(m));
            }
        }
        while let Ok(Some((id, _))) = reset_srv.receive_request() {
            callers.push_back(id);
            feed(PolicyIn::Reset);
        }
        policy.poll(node.now_ns(), &mut out);
        for o in out.drain(..) {
            match o {
                PolicyOut::Target(m) => {
                    let _ = pose_pub.publish(m);
                }
                PolicyOut::Gripper(m) => {
                    let _ = grip_pub.publish(m);
                }
                PolicyOut::Inputs(m) => {
                    let _ = inputs_pub.publish(m);
                }
                PolicyOut::Latency(m) => {
                    let _ = latency_pub.publish(m);
                }
                PolicyOut::ResetReply(message) => {
                    if let Some(id) = callers.pop_front() {
                        let resp = TriggerResponse {
                            success: true,
                            message,
                        };
                        let _ = reset_srv.send_response(id, resp);
                    }
                }
                PolicyOut::Log(l) => emit(&node.log, &l, LOG_EVERY),
            }
        }
        wake.wait(Duration::from_millis(1));
    }
    node.log.info("policy stopped");
    Ok(())
}
