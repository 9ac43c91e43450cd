//! `twinloop twin`: the DDS adapter of [`TwinNode`]. The loop runs at the twin's fastest
//! stream rate; rendering runs on its own thread (a busy renderer skips a frame: the camera
//! rate drops, nothing queues up), so a slow frame never stalls the joint-state stream.

use super::action::GoalServer;
use super::{advertise, drain, emit, publisher_qos, send, subscribe, LOG_EVERY};
use anyhow::{Context as _, Result};
use clap::Args;
use std::sync::mpsc;
use std::time::{Duration, Instant};
use twinloop_graph::action::GoalId;
use twinloop_graph::interfaces::{self as io, camera, Role};
use twinloop_graph::twin::gripper::{GripperGoal, GripperResult};
use twinloop_graph::twin::{RenderJob, Renderer, TwinIn, TwinNode, TwinNodeConfig, TwinOut};
use twinloop_msgs::*;
use twinloop_runtime::{Logger, Publisher, RosArgs, RosNode};
use twinloop_twin::Mode;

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
    let arm_sub = subscribe(
        &mut node,
        &io::ARM_COMMAND,
        &io::arm::joint_trajectory(&cfg.arm_controller),
    )?;
    let real_sub = subscribe(
        &mut node,
        &io::REAL_JOINT_STATES,
        &cfg.real_joint_states_topic,
    )?;
    let gripper_states = io::gripper::joint_states(&cfg.gripper);
    // Sim mode: the twin is the cell and serves its interfaces. Twin mode: the real cell
    // serves them; the twin reads the real gripper's state.
    let mut cell = if cfg.mode == Mode::Sim {
        Some(CellServers::new(
            &mut node,
            &cfg.arm_controller,
            &cfg.gripper,
        )?)
    } else {
        None
    };
    let real_gripper_sub = if cfg.mode == Mode::Twin {
        Some(subscribe(
            &mut node,
            &io::GRIPPER_JOINT_STATES,
            &gripper_states,
        )?)
    } else {
        None
    };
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
    let description_pub = match cfg.robot_description {
        true => Some(advertise(
            &mut node,
            &io::ROBOT_DESCRIPTION,
            io::ROBOT_DESCRIPTION.name,
        )?),
        false => None,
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
        for m in drain(&real_sub) {
            twin.on(TwinIn::RealJointState(m), wall, ros, &mut out);
        }
        if let Some(sub) = &real_gripper_sub {
            for m in drain(sub) {
                twin.on(TwinIn::RealGripperState(m), wall, ros, &mut out);
            }
        }
        if let Some(c) = cell.as_mut() {
            for input in c.inputs(node.now_ns()) {
                twin.on(input, wall, ros, &mut out);
            }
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
                TwinOut::RobotDescription(m) => {
                    if let Some(p) = &description_pub {
                        send(p, m);
                    }
                }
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
                other => {
                    if let Some(c) = cell.as_mut() {
                        c.output(other, node.now_ns());
                    }
                }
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

/// The cell's interfaces the twin serves in sim mode: the arm's joint_trajectory_controller
/// (FollowJointTrajectory, `~/controller_state`) and franka_gripper (its four actions,
/// `~/stop`, `~/joint_states`).
struct CellServers {
    follow: GoalServer<FollowJointTrajectory>,
    moves: GoalServer<Move>,
    grasps: GoalServer<Grasp>,
    homing: GoalServer<Homing>,
    command: GoalServer<GripperCommandAction>,
    stop: ros2_client::Server<TriggerRequest, TriggerResponse>,
    /// `~/stop` calls to answer, oldest first.
    pending_stop: std::collections::VecDeque<ros2_client::RmwRequestId>,
    state_pub: Publisher<JointTrajectoryControllerState>,
    gripper_pub: Publisher<JointState>,
    /// Which gripper action each goal came through.
    gripper_goals: Vec<(GoalId, &'static str)>,
}

impl CellServers {
    fn new(node: &mut RosNode<TwinNodeConfig>, arm: &str, gripper: &str) -> Result<CellServers> {
        use io::gripper::{action, COMMAND, GRASP, HOMING, MOVE, STOP};
        Ok(CellServers {
            follow: GoalServer::new(node, &io::arm::follow_joint_trajectory(arm))?,
            moves: GoalServer::new(node, &action(gripper, MOVE))?,
            grasps: GoalServer::new(node, &action(gripper, GRASP))?,
            homing: GoalServer::new(node, &action(gripper, HOMING))?,
            command: GoalServer::new(node, &action(gripper, COMMAND))?,
            stop: node.server::<Trigger>(&action(gripper, STOP))?,
            pending_stop: Default::default(),
            state_pub: advertise(
                node,
                &io::ARM_CONTROLLER_STATE,
                &io::arm::controller_state(arm),
            )?,
            gripper_pub: advertise(
                node,
                &io::GRIPPER_JOINT_STATES,
                &io::gripper::joint_states(gripper),
            )?,
            gripper_goals: vec![],
        })
    }

    /// What arrived on the servers, as the twin's inputs.
    fn inputs(&mut self, now_ns: i64) -> Vec<TwinIn> {
        use io::gripper::{COMMAND, GRASP, HOMING, MOVE};
        let mut ins = vec![];
        for (id, goal) in self.follow.goals() {
            ins.push(TwinIn::ArmGoal {
                id,
                goal: Box::new(goal),
            });
        }
        ins.extend(self.follow.cancels().into_iter().map(TwinIn::ArmCancel));
        let mut gripper: Vec<(GoalId, &'static str, GripperGoal)> = vec![];
        gripper.extend(self.moves.goals().into_iter().map(|(id, g)| {
            (
                id,
                MOVE,
                GripperGoal::Move {
                    width: g.width,
                    speed: g.speed,
                },
            )
        }));
        gripper.extend(self.grasps.goals().into_iter().map(|(id, g)| {
            let goal = GripperGoal::Grasp {
                width: g.width,
                inner: g.epsilon.inner,
                outer: g.epsilon.outer,
                speed: g.speed,
                force: g.force,
            };
            (id, GRASP, goal)
        }));
        gripper.extend(
            self.homing
                .goals()
                .into_iter()
                .map(|(id, _)| (id, HOMING, GripperGoal::Homing)),
        );
        gripper.extend(self.command.goals().into_iter().map(|(id, g)| {
            let goal = GripperGoal::Command {
                position: g.command.position,
                max_effort: g.command.max_effort,
            };
            (id, COMMAND, goal)
        }));
        for (id, action, goal) in gripper {
            // franka_gripper accepts every goal; one it cannot carry out is aborted.
            self.accept_gripper_goal(action, &id, now_ns);
            self.gripper_goals.retain(|(g, _)| *g != id);
            self.gripper_goals.push((id, action));
            if self.gripper_goals.len() > 64 {
                self.gripper_goals.remove(0);
            }
            ins.push(TwinIn::GripperGoal { id, goal });
        }
        for id in self
            .moves
            .cancels()
            .into_iter()
            .chain(self.grasps.cancels())
            .chain(self.homing.cancels())
            .chain(self.command.cancels())
        {
            ins.push(TwinIn::GripperCancel(id));
        }
        while let Ok(Some((req, _))) = self.stop.receive_request() {
            self.pending_stop.push_back(req);
            ins.push(TwinIn::GripperStop);
        }
        self.follow.serve_results();
        self.moves.serve_results();
        self.grasps.serve_results();
        self.homing.serve_results();
        self.command.serve_results();
        ins
    }

    fn accept_gripper_goal(&mut self, action: &str, id: &GoalId, now: i64) {
        use io::gripper::{COMMAND, GRASP, HOMING, MOVE};
        match action {
            MOVE => self.moves.respond(id, true, now),
            GRASP => self.grasps.respond(id, true, now),
            HOMING => self.homing.respond(id, true, now),
            COMMAND => self.command.respond(id, true, now),
            _ => {}
        }
    }

    /// A twin output for the cell's interfaces.
    fn output(&mut self, o: TwinOut, now_ns: i64) {
        use io::gripper::{COMMAND, GRASP, HOMING, MOVE};
        match o {
            TwinOut::ArmGoalAccepted { id, accepted } => self.follow.respond(&id, accepted, now_ns),
            TwinOut::ArmGoalDone { id, status, result } => self.follow.finish(&id, status, result),
            TwinOut::GripperGoalDone { id, status, result } => {
                let action = self
                    .gripper_goals
                    .iter()
                    .find(|(g, _)| *g == id)
                    .map(|(_, a)| *a);
                let (success, error) = match &result {
                    GripperResult::Franka { success, error } => (*success, error.clone()),
                    GripperResult::Command { .. } => (false, String::new()),
                };
                match (action, result) {
                    (Some(MOVE), _) => {
                        self.moves
                            .finish(&id, status, MoveResult { success, error })
                    }
                    (Some(GRASP), _) => {
                        self.grasps
                            .finish(&id, status, GraspResult { success, error })
                    }
                    (Some(HOMING), _) => {
                        self.homing
                            .finish(&id, status, HomingResult { success, error })
                    }
                    (
                        Some(COMMAND),
                        GripperResult::Command {
                            position,
                            effort,
                            stalled,
                            reached_goal,
                        },
                    ) => self.command.finish(
                        &id,
                        status,
                        GripperCommandResult {
                            position,
                            effort,
                            stalled,
                            reached_goal,
                        },
                    ),
                    _ => {}
                }
            }
            TwinOut::GripperStopReply(message) => {
                if let Some(req) = self.pending_stop.pop_front() {
                    let _ = self.stop.send_response(
                        req,
                        TriggerResponse {
                            success: true,
                            message,
                        },
                    );
                }
            }
            TwinOut::ControllerState(m) => send(&self.state_pub, *m),
            TwinOut::GripperJointStates(m) => send(&self.gripper_pub, m),
            _ => {}
        }
    }
}
