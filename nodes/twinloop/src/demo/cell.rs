//! The DDS side of the episode loop: a small node that sets the twin's episode parameters
//! (rcl_interfaces/SetParameters), calls `/twin/reset` and the policy's `~/reset`
//! (std_srvs/Trigger) with the controller disabled around them (`~/enable`, std_srvs/SetBool:
//! the arm jumps home at a reset, so the controller starts again from there), reads
//! `/twin/task_success` + `/twin/task_progress` (or a judge's, after waiting until that judge
//! has taken the twin's new episode: its `NS/task`), and measures the loop latency from the policy's
//! target stamps (the stamp of the sensor data it acted on).

use super::core::{Cell, EpisodePlan, Status};
use ros2_client::parameters::raw;
use ros2_client::rcl_interfaces::{SetParametersRequest, SetParametersResponse};
use ros2_client::{Client, Name, ServiceMapping, ServiceTypeName};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use twinloop_graph::interfaces as io;
use twinloop_msgs::*;
use twinloop_runtime::{qos, RosArgs, RosNode, Subscription};

/// Node names the cell talks to.
#[derive(Clone, Debug)]
pub struct CellNames {
    pub twin: String,
    pub policy: String,
    pub controller: String,
    /// Whose `task_success` and `task_progress` judge an episode: the twin's (`/twin`), or a
    /// real cell's own scoring (then the twin's progress is compared with it).
    pub judge: String,
    /// A std_srvs/Trigger service that sets the real cell up for the next episode (arm home,
    /// the part closed), called before the twin's reset; none in sim.
    pub cell_reset: Option<String>,
}

impl Default for CellNames {
    fn default() -> Self {
        CellNames {
            twin: format!("/{}", io::nodes::TWIN),
            policy: format!("/{}", io::nodes::POLICY),
            controller: format!("/{}", io::nodes::CONTROLLER),
            judge: format!("/{}", io::nodes::TWIN),
            cell_reset: None,
        }
    }
}

/// How the launch is doing: `Some(code)` once it ended.
pub type LaunchState = Arc<Mutex<Option<i32>>>;

pub struct DdsCell {
    node: RosNode<()>,
    t0: Instant,
    set_params: Client<SetParametersRequest, SetParametersResponse>,
    twin_reset: Client<TriggerRequest, TriggerResponse>,
    policy_reset: Client<TriggerRequest, TriggerResponse>,
    controller_enable: Client<SetBoolRequest, SetBoolResponse>,
    /// The controller did not answer `~/enable` once: not asked again (a launch without it).
    controller_absent: bool,
    success: Subscription<Bool>,
    progress: Subscription<Float64>,
    /// The twin's own progress, when the judge is elsewhere.
    twin_progress: Option<Subscription<Float64>>,
    /// When the judge is elsewhere: the twin's `/twin/task` and the judge's `NS/task` (the
    /// episode it has set up and scores), and the newest episode number seen on each.
    tasks: Option<(Subscription<TaskInfo>, Subscription<TaskInfo>)>,
    twin_episode: Option<u64>,
    judge_episode: Option<u64>,
    cell_reset: Option<(String, Client<TriggerRequest, TriggerResponse>)>,
    status: Subscription<ControllerStatus>,
    halted: bool,
    targets: Subscription<PoseStamped>,
    arm: Subscription<JointTrajectory>,
    launch: LaunchState,
    /// Kept alive so late subscribers (the recorder) get the latched URDF.
    /// Loop latency samples (ms): sensor stamp -> policy target received, since the loop ran.
    pub latency_ms: Vec<f64>,
    pub targets_seen: usize,
    pub commands_seen: usize,
    pub service_timeout_s: f64,
}

fn string_param(name: &str, v: &str) -> raw::Parameter {
    raw::Parameter {
        name: name.into(),
        value: ros2_client::ParameterValue::String(v.into()).into(),
    }
}

fn int_param(name: &str, v: i64) -> raw::Parameter {
    raw::Parameter {
        name: name.into(),
        value: ros2_client::ParameterValue::Integer(v).into(),
    }
}

impl DdsCell {
    pub fn new(names: &CellNames, launch: LaunchState) -> anyhow::Result<DdsCell> {
        let (args, _) = RosArgs::parse(["--ros-args", "-r", "__node:=twinloop_demo"])?;
        let mut node: RosNode<()> = RosNode::new("twinloop_demo", args, ())?;
        // The parameter services of ros2-client (what the twin serves): reliable, keep last 1.
        let service_qos = ros2_client::QosProfile::publisher_default()
            .history(ros2_client::qos::History::KeepLast { depth: 1 });
        let set_name = Name::new(&names.twin, "set_parameters")
            .map_err(|e| anyhow::anyhow!("bad twin node name {}: {e:?}", names.twin))?;
        let set_params = node
            .ros_node()
            .create_client(
                ServiceMapping::Enhanced,
                &set_name,
                &ServiceTypeName::new("rcl_interfaces", "SetParameters"),
                service_qos.clone(),
                service_qos,
            )
            .map_err(|e| anyhow::anyhow!("SetParameters client: {e:?}"))?;
        let twin_reset = node.client::<Trigger>(&format!("{}/reset", names.twin))?;
        let policy_reset = node.client::<Trigger>(&format!("{}/reset", names.policy))?;
        let controller_enable = node.client::<SetBool>(&format!("{}/enable", names.controller))?;
        let judged = |t: &str| format!("{}/{}", names.judge.trim_end_matches('/'), t);
        // Every verdict counts (one `true` may be the episode's only one), and this loop polls
        // at 20 Hz on a machine the cell may be starving: a history that holds seconds of the
        // judge's 50 Hz, not ten samples.
        let verdicts = qos::reliable().history(ros2_client::qos::History::KeepLast { depth: 500 });
        let success = node.subscription::<Bool>(&judged("task_success"), verdicts.clone())?;
        let progress = node.subscription::<Float64>(&judged("task_progress"), verdicts.clone())?;
        let judge_is_twin = judged("task_progress") == io::TASK_PROGRESS.name;
        let twin_progress = match judge_is_twin {
            true => None,
            false => Some(node.subscription::<Float64>(io::TASK_PROGRESS.name, verdicts)?),
        };
        let tasks = match judge_is_twin {
            true => None,
            false => Some((
                node.subscription::<TaskInfo>(io::TASK.name, qos::latched())?,
                node.subscription::<TaskInfo>(&judged("task"), qos::latched())?,
            )),
        };
        let cell_reset = match &names.cell_reset {
            Some(name) => Some((name.clone(), node.client::<Trigger>(name)?)),
            None => None,
        };
        let status = node.subscription::<ControllerStatus>(
            &format!("{}/status", names.controller),
            qos::latched(),
        )?;
        let targets = node.subscription::<PoseStamped>(io::TARGET_POSE.name, qos::reliable())?;
        let arm = node.subscription::<JointTrajectory>(io::ARM_COMMAND.name, qos::reliable())?;
        Ok(DdsCell {
            node,
            t0: Instant::now(),
            set_params,
            twin_reset,
            policy_reset,
            controller_enable,
            controller_absent: false,
            success,
            progress,
            twin_progress,
            tasks,
            twin_episode: None,
            judge_episode: None,
            cell_reset,
            status,
            halted: false,
            targets,
            arm,
            launch,
            latency_ms: vec![],
            targets_seen: 0,
            commands_seen: 0,
            service_timeout_s: 30.0,
        })
    }

    pub fn ok(&self) -> bool {
        self.node.ok() && self.launch_code().is_none()
    }

    fn launch_code(&self) -> Option<i32> {
        *self.launch.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn drain_loop_topics(&mut self) {
        let now = self.node.now_ns();
        while let Ok(Some((m, _))) = self.targets.take() {
            self.targets_seen += 1;
            let stamp = m.header.stamp.as_nanos();
            if stamp > 0 {
                let ms = (now - stamp) as f64 * 1e-6;
                if ms.is_finite() && (0.0..60_000.0).contains(&ms) {
                    self.latency_ms.push(ms);
                }
            }
        }
        while let Ok(Some(_)) = self.arm.take() {
            self.commands_seen += 1;
        }
    }

    /// Starts a twin launched with `autostart` off: its first `~/reset` (the launch's episode).
    pub fn start_twin(&mut self) -> Result<(), String> {
        let r = Self::call(
            &self.node,
            &self.twin_reset,
            TriggerRequest::default(),
            "twin reset",
            self.service_timeout_s,
        )?;
        if r.success {
            Ok(())
        } else {
            Err(r.message)
        }
    }

    /// Waits until the loop runs end to end (policy targets and controller commands seen).
    pub fn wait_until_running(&mut self, timeout_s: f64) -> Result<(), String> {
        let until = Instant::now() + Duration::from_secs_f64(timeout_s);
        while Instant::now() < until {
            self.drain_loop_topics();
            if self.targets_seen > 0 && self.commands_seen > 0 {
                self.latency_ms.clear();
                return Ok(());
            }
            if !self.wait(0.1) {
                return Err(self
                    .failure()
                    .unwrap_or_else(|| "stopped while starting".into()));
            }
        }
        Err(format!(
            "the loop did not start within {timeout_s:.0} s: {} policy targets on /policy/target_pose, {} controller commands on /panda_arm_controller/joint_trajectory (see the node log)",
            self.targets_seen, self.commands_seen
        ))
    }

    /// Sends until answered (a request sent before the server was discovered is lost), at
    /// most once a second.
    fn call<Req: Clone + ros2_client::Message + 'static, Resp: ros2_client::Message + 'static>(
        node: &RosNode<()>,
        client: &Client<Req, Resp>,
        req: Req,
        what: &str,
        timeout_s: f64,
    ) -> Result<Resp, String> {
        let until = Instant::now() + Duration::from_secs_f64(timeout_s);
        let mut ids = Vec::new();
        let mut next_send = Instant::now();
        while node.ok() && Instant::now() < until {
            if Instant::now() >= next_send {
                if let Ok(id) = client.send_request(req.clone()) {
                    ids.push(id);
                }
                next_send = Instant::now() + Duration::from_secs(1);
            }
            while let Ok(Some((id, resp))) = client.receive_response() {
                if ids.contains(&id) {
                    return Ok(resp);
                }
            }
            std::thread::sleep(Duration::from_millis(10));
        }
        Err(format!("{what}: no answer within {timeout_s:.0} s"))
    }

    fn drain_tasks(&mut self) {
        if let Some((twin, judge)) = &self.tasks {
            while let Ok(Some((m, _))) = twin.take() {
                self.twin_episode = Some(m.episode);
            }
            while let Ok(Some((m, _))) = judge.take() {
                self.judge_episode = Some(m.episode);
            }
        }
    }

    /// After the twin's reset, with a judge elsewhere that says what it scores (`NS/task`):
    /// waits until it has set up the twin's new episode. The judge hears of it on `/twin/task`
    /// (a world that follows the twin's episodes), possibly after this process does: a twin
    /// that has just started is still being discovered there. A judge without `NS/task` (a
    /// person at the cell) is not waited for.
    fn await_judge(&mut self, before: Option<u64>, timeout_s: f64) -> Result<(), String> {
        let Some((_, judge)) = &self.tasks else {
            return Ok(());
        };
        if judge.get_publisher_count(self.node.ros_node()) == 0 {
            return Ok(());
        }
        let until = Instant::now() + Duration::from_secs_f64(timeout_s);
        loop {
            self.drain_tasks();
            if let Some(e) = self.twin_episode.filter(|e| Some(*e) != before) {
                if self.judge_episode == Some(e) {
                    return Ok(());
                }
            }
            if Instant::now() >= until || !self.wait(0.01) {
                return Err(format!(
                    "the judge did not take the twin's new episode within {timeout_s:.0} s: twin episode {:?} (before the reset {before:?}), judge episode {:?}",
                    self.twin_episode, self.judge_episode
                ));
            }
        }
    }

    fn enable_controller(&mut self, on: bool) {
        if self.controller_absent {
            return;
        }
        let req = SetBoolRequest { data: on };
        let what = "controller enable";
        if Self::call(&self.node, &self.controller_enable, req, what, 3.0).is_err() {
            self.controller_absent = true;
        }
    }
}

impl Cell for DdsCell {
    fn now_s(&self) -> f64 {
        self.t0.elapsed().as_secs_f64()
    }

    fn start_episode(&mut self, ep: &EpisodePlan) -> Result<String, String> {
        let t = self.service_timeout_s;
        let req = SetParametersRequest {
            parameter: vec![
                string_param("split", &ep.split),
                int_param("object_index", ep.object_index as i64),
                int_param("seed", ep.seed.min(i64::MAX as u64) as i64),
                string_param("task", &ep.task),
            ],
        };
        // Disabled, the controller drops its command history and target: without it, it would
        // keep stopping along the previous episode's trajectory after the arm jumped home
        // (2-3 rad away), and then steer to the previous episode's last target.
        self.enable_controller(false);
        if let Some((name, client)) = &self.cell_reset {
            let r = Self::call(&self.node, client, TriggerRequest::default(), name, t)?;
            if !r.success {
                return Err(format!("{name}: {}", r.message));
            }
        }
        let resp = Self::call(&self.node, &self.set_params, req, "twin set_parameters", t)?;
        for r in &resp.results {
            if !r.successful {
                return Err(format!(
                    "twin rejected the episode parameters: {}",
                    r.reason
                ));
            }
        }
        self.drain_tasks();
        let before = self.twin_episode;
        let r = Self::call(
            &self.node,
            &self.twin_reset,
            TriggerRequest::default(),
            "twin reset",
            t,
        )?;
        if !r.success {
            return Err(r.message);
        }
        self.await_judge(before, t)?;
        // The policy also resets on the twin's new point indicator; the call makes it
        // certain. A policy without the service only costs this short wait.
        let _ = Self::call(
            &self.node,
            &self.policy_reset,
            TriggerRequest::default(),
            "policy reset",
            3.0,
        );
        self.enable_controller(true);
        Ok(r.message)
    }

    fn poll_status(&mut self) -> Vec<Status> {
        self.drain_loop_topics();
        let mut out = vec![];
        while let Ok(Some((m, _))) = self.status.take() {
            let halted = m.state == "halted";
            if halted && !self.halted {
                out.push(Status {
                    halt: Some(m.reason),
                    ..Default::default()
                });
            }
            self.halted = halted;
        }
        if let Some(sub) = &self.twin_progress {
            while let Ok(Some((m, _))) = sub.take() {
                out.push(Status {
                    twin_progress: Some(m.data),
                    ..Default::default()
                });
            }
        }
        while let Ok(Some((m, _))) = self.success.take() {
            out.push(Status {
                success: Some(m.data),
                ..Default::default()
            });
        }
        while let Ok(Some((m, _))) = self.progress.take() {
            out.push(Status {
                progress: Some(m.data),
                ..Default::default()
            });
        }
        out
    }

    fn wait(&mut self, dt_s: f64) -> bool {
        std::thread::sleep(Duration::from_secs_f64(dt_s.max(0.0)));
        self.ok()
    }

    fn failure(&mut self) -> Option<String> {
        self.launch_code()
            .map(|c| format!("the launch stopped (exit code {c}); see the node log"))
    }
}
