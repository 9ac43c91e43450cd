//! `twinloop fusion`: the DDS adapter of [`FusionNode`]. It wakes when an image arrives (else
//! after a millisecond), hands everything that arrived to the machine, polls it and publishes
//! the cloud; parameter changes reconfigure the machine.

use super::{advertise, drain, emit, subscribe};
use anyhow::{Context as _, Result};
use clap::Args;
use std::time::Duration;
use twinloop_graph::fusion::{FusionIn, FusionNode, FusionNodeConfig, FusionOut};
use twinloop_graph::interfaces as io;
use twinloop_graph::BASE_FRAME;
use twinloop_runtime::{qos, RosArgs, RosNode, Wake};

#[derive(Args)]
pub struct FusionArgs {}

pub fn run(_args: FusionArgs, ros_args: RosArgs) -> Result<()> {
    let mut node: RosNode<FusionNodeConfig> =
        RosNode::new(io::nodes::FUSION, ros_args, FusionNodeConfig::default())?;
    let cfg = node.params.get();
    let mut version = node.params.version();
    let mut fusion = FusionNode::new((*cfg).clone(), node.now_ns()).map_err(anyhow::Error::msg)?;
    let mut cams = vec![];
    let mut wake = Wake::new().context("fusion: event poll")?;
    for [color, depth, info] in cfg.camera_topics() {
        let mut c = node.subscription::<twinloop_msgs::Image>(&color, qos::sensor())?;
        let mut d = node.subscription::<twinloop_msgs::Image>(&depth, qos::sensor())?;
        let i = node.subscription::<twinloop_msgs::CameraInfo>(&info, qos::sensor())?;
        wake.watch(&mut c)
            .and_then(|()| wake.watch(&mut d))
            .context("fusion: watching the cameras")?;
        cams.push((c, d, i));
    }
    let tf = subscribe(&mut node, &io::TF, io::TF.name)?;
    let tf_static = subscribe(&mut node, &io::TF_STATIC, io::TF_STATIC.name)?;
    let joints = subscribe(&mut node, &io::JOINT_STATES, &cfg.joint_states_topic)?;
    let cloud_pub = advertise(&mut node, &io::CLOUD, &cfg.output_topic)?;
    let timing_pub = advertise(&mut node, &io::FUSION_TIMING, io::FUSION_TIMING.name)?;
    node.log.info(&format!(
        "fusing {} camera(s) [{}] -> {} in {BASE_FRAME}: {} points, slop {} s, camera timeout {} s{}{}",
        cams.len(),
        cfg.camera_names.join(", "),
        cfg.output_topic,
        cfg.fusion.num_points,
        cfg.sync.slop_s,
        cfg.sync.camera_timeout_s,
        if cfg.self_filter { ", self-filter on" } else { "" },
        if cfg.publish_timing { ", timing on ~/timing" } else { "" },
    ));
    let mut out = Vec::new();
    while node.ok() {
        let now = node.now_ns();
        if node.params.version() != version {
            // Parameters were set (already validated): topics, cameras and the self-filter
            // take effect at restart.
            version = node.params.version();
            match fusion.reconfigure((*node.params.get()).clone(), now) {
                Ok(()) => node
                    .log
                    .info("parameters changed: fusion and sync reconfigured"),
                Err(e) => node
                    .log
                    .warn(&format!("parameters changed but could not be applied: {e}")),
            }
        }
        let mut busy = false;
        for m in drain(&tf).chain(drain(&tf_static)) {
            fusion.on(FusionIn::Tf(m), now, &mut out);
        }
        for m in drain(&joints) {
            fusion.on(FusionIn::JointState(m), now, &mut out);
        }
        for (ci, (color, depth, info)) in cams.iter().enumerate() {
            for m in drain(info) {
                fusion.on(FusionIn::Info(ci, m), now, &mut out);
            }
            for m in drain(color) {
                busy = true;
                fusion.on(FusionIn::Color(ci, m), node.now_ns(), &mut out);
            }
            for m in drain(depth) {
                busy = true;
                fusion.on(FusionIn::Depth(ci, m), node.now_ns(), &mut out);
            }
        }
        fusion.poll(node.now_ns(), &mut out);
        let every = Duration::from_secs_f64(fusion.config().log_interval_s);
        for o in out.drain(..) {
            match o {
                FusionOut::Cloud(m) => {
                    if let Err(e) = cloud_pub.publish(m) {
                        node.log.throttled(
                            "publish",
                            every,
                            twinloop_runtime::LogLevel::Warn,
                            &format!("publishing the cloud failed: {e:?}"),
                        );
                    }
                }
                FusionOut::Timing(m) => {
                    let _ = timing_pub.publish(m);
                }
                FusionOut::Log(l) => emit(&node.log, &l, every),
            }
        }
        if !busy {
            wake.wait(Duration::from_millis(1));
        }
    }
    Ok(())
}
