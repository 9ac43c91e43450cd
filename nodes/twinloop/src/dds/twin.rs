//! `twinloop twin`: the DDS adapter of [`TwinNode`]. The loop runs at the twin's fastest
//! stream rate; rendering runs on its own thread (a busy renderer skips a frame: the camera
//! rate drops, nothing queues up), so a slow frame never stalls the joint-state stream.

use super::{advertise, drain, emit, publisher_qos, send, subscribe, LOG_EVERY};
use anyhow::{Context as _, Result};
use clap::Args;
use std::sync::mpsc;
use std::time::{Duration, Instant};
use twinloop_graph::interfaces::{self as io, camera, Role};
use twinloop_graph::twin::{RenderJob, Renderer, TwinIn, TwinNode, TwinNodeConfig, TwinOut};
use twinloop_msgs::*;
use twinloop_runtime::{Logger, Publisher, RosArgs, RosNode};

#[derive(Args)]
pub struct TwinArgs {}

struct CameraPubs {
    color: Publisher<Image>,
    color_info: Publisher<CameraInfo>,
    depth: Publisher<Image>,
    depth_info: Publisher<CameraInfo>,
}

/// The render thread: renders each job and publishes its frames; exits when the sender goes.
fn spawn_renderer(
    jobs: mpsc::Receiver<RenderJob>,
    pubs: Vec<CameraPubs>,
    threads: usize,
    log: Logger,
) -> std::io::Result<std::thread::JoinHandle<()>> {
    std::thread::Builder::new()
        .name("twin-render".into())
        .spawn(move || {
            let mut renderer = Renderer::new(threads);
            while let Ok(job) = jobs.recv() {
                let (frames, logs) = renderer.render(job);
                for l in &logs {
                    emit(&log, l, LOG_EVERY);
                }
                for f in frames {
                    let Some(p) = pubs.get(f.camera) else {
                        continue;
                    };
                    let _ = p.color_info.publish(f.info.clone());
                    let _ = p.color.publish(f.color);
                    let _ = p.depth_info.publish(f.info);
                    let _ = p.depth.publish(f.depth);
                }
            }
        })
}

pub fn run(_args: TwinArgs, ros_args: RosArgs) -> Result<()> {
    let mut node: RosNode<TwinNodeConfig> =
        RosNode::new(io::nodes::TWIN, ros_args, TwinNodeConfig::default())?;
    let cfg = node.params.get();
    let epoch = Instant::now();
    let wall_ns = || epoch.elapsed().as_nanos() as i64;
    let (mut twin, hello) = TwinNode::new((*cfg).clone(), wall_ns())
        .map_err(anyhow::Error::msg)
        .context("twin world")?;
    let arm_sub = subscribe(&mut node, &io::ARM_COMMAND, &cfg.arm_command_topic)?;
    let grip_sub = subscribe(&mut node, &io::GRIPPER_COMMAND, &cfg.gripper_command_topic)?;
    let real_sub = subscribe(
        &mut node,
        &io::REAL_JOINT_STATES,
        &cfg.real_joint_states_topic,
    )?;
    let js_pub = advertise(&mut node, &io::JOINT_STATES, io::JOINT_STATES.name)?;
    let tf_pub = advertise(&mut node, &io::TF, io::TF.name)?;
    let tf_static_pub = advertise(&mut node, &io::TF_STATIC, io::TF_STATIC.name)?;
    let obj_pub = advertise(
        &mut node,
        &io::OBJECT_JOINT_STATES,
        io::OBJECT_JOINT_STATES.name,
    )?;
    let gaparts_pub = advertise(&mut node, &io::GAPARTS, io::GAPARTS.name)?;
    let indicator_pub = advertise(&mut node, &io::POINT_INDICATOR, io::POINT_INDICATOR.name)?;
    let task_pub = advertise(&mut node, &io::TASK, io::TASK.name)?;
    let success_pub = advertise(&mut node, &io::TASK_SUCCESS, io::TASK_SUCCESS.name)?;
    let progress_pub = advertise(&mut node, &io::TASK_PROGRESS, io::TASK_PROGRESS.name)?;
    let tracking_pub = advertise(&mut node, &io::TRACKING_ERROR, io::TRACKING_ERROR.name)?;
    let stale_pub = advertise(&mut node, &io::REAL_STATE_STALE, io::REAL_STATE_STALE.name)?;
    let clock_pub = if cfg.publish_clock {
        Some(advertise(&mut node, &io::CLOCK, io::CLOCK.name)?)
    } else {
        None
    };
    let reset_srv = node.server::<Trigger>(io::TWIN_RESET.name)?;

    let (job_tx, job_rx) = mpsc::sync_channel::<RenderJob>(1);
    let mut renderer = None;
    if cfg.camera_hz > 0.0 {
        let q = publisher_qos(Role::Sensor);
        let mut pubs = vec![];
        for name in twin.camera_names() {
            pubs.push(CameraPubs {
                color: node.publisher(&camera::color(&name), q.clone())?,
                color_info: node.publisher(&camera::color_info(&name), q.clone())?,
                depth: node.publisher(&camera::depth(&name), q.clone())?,
                depth_info: node.publisher(&camera::depth_info(&name), q.clone())?,
            });
        }
        renderer = Some(spawn_renderer(
            job_rx,
            pubs,
            cfg.render_threads as usize,
            node.log.clone(),
        )?);
    }
    node.log.info(&hello);

    let loop_period = Duration::from_secs_f64(twin.poll_period_s());
    let mut next = Instant::now();
    let mut resets = std::collections::VecDeque::new();
    let mut out = Vec::new();
    while node.ok() {
        let (wall, ros) = (wall_ns(), node.now_ns());
        for m in drain(&arm_sub) {
            twin.on(TwinIn::ArmCommand(m), wall, ros, &mut out);
        }
        for m in drain(&grip_sub) {
            twin.on(TwinIn::GripperCommand(m), wall, ros, &mut out);
        }
        for m in drain(&real_sub) {
            twin.on(TwinIn::RealJointState(m), wall, ros, &mut out);
        }
        while let Ok(Some((id, _))) = reset_srv.receive_request() {
            resets.push_back(id);
            let episode = Box::new((*node.params.get()).clone());
            twin.on(TwinIn::Reset(episode), wall, ros, &mut out);
        }
        twin.poll(wall_ns(), node.now_ns(), &mut out);
        for o in out.drain(..) {
            match o {
                TwinOut::Clock(m) => {
                    if let Some(p) = &clock_pub {
                        let _ = p.publish(m);
                    }
                }
                TwinOut::JointStates(m) => send(&js_pub, m),
                TwinOut::Tf(m) => send(&tf_pub, m),
                TwinOut::TfStatic(m) => send(&tf_static_pub, m),
                TwinOut::ObjectJointStates(m) => send(&obj_pub, m),
                TwinOut::GaParts(m) => send(&gaparts_pub, m),
                TwinOut::PointIndicator(m) => send(&indicator_pub, m),
                TwinOut::Task(m) => send(&task_pub, m),
                TwinOut::TaskSuccess(m) => send(&success_pub, m),
                TwinOut::TaskProgress(m) => send(&progress_pub, m),
                TwinOut::TrackingError(m) => send(&tracking_pub, m),
                TwinOut::RealStateStale(m) => send(&stale_pub, m),
                TwinOut::Render(job) => {
                    // A busy renderer skips this frame.
                    let _ = job_tx.try_send(job);
                }
                TwinOut::ResetReply(r) => {
                    if let Some(id) = resets.pop_front() {
                        let (success, message) = match r {
                            Ok(m) => (true, m),
                            Err(m) => (false, m),
                        };
                        let _ = reset_srv.send_response(id, TriggerResponse { success, message });
                    }
                }
                TwinOut::Log(l) => emit(&node.log, &l, LOG_EVERY),
            }
        }
        next += loop_period;
        if !node.sleep_until(next) {
            break;
        }
        if Instant::now() > next + loop_period * 10 {
            next = Instant::now();
        }
    }
    drop(job_tx);
    if let Some(r) = renderer {
        let _ = r.join();
    }
    node.log.info("twin stopped");
    Ok(())
}
