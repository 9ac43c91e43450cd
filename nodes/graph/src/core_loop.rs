//! Closed-loop episodes of the cores in one thread, without DDS or cameras: the twin's World
//! -> the expert's part observation -> PolicyRunner -> ControllerCore (IK + safety filter, as
//! the controller node) -> World, the policy at its control rate and the controller at 100 Hz.
//! What the expert's tests and `expert_eval` run, and what `twinloop collect` builds on.

use crate::twin::drive::{arm_trajectory, ArmDrive};
use nalgebra::{Point3, Unit, Vector3};
use twinloop_common::kind_of;
use twinloop_policy::{
    ExpertTask, JointObs, Observation, PartBox, PartJoint, PartObservation, PolicyRunner,
};
use twinloop_robot::{ArmTick, ControllerConfig, ControllerCore};
use twinloop_twin::objects::PartKind;
use twinloop_twin::{EpisodeSpec, Split, Task, World, WorldConfig};

/// The repository's expert package.
pub fn expert_dir() -> std::path::PathBuf {
    twinloop_common::repo_root().join("policies/expert")
}

pub fn expert_task(t: Task) -> ExpertTask {
    match t {
        Task::OpenDrawer => ExpertTask::OpenDrawer,
        Task::CloseDrawer => ExpertTask::CloseDrawer,
        Task::OpenDoor => ExpertTask::OpenDoor,
        Task::CloseDoor => ExpertTask::CloseDoor,
    }
}

/// The privileged part state the twin adapter would publish for the expert.
pub fn part_observation(w: &World, now_s: f64) -> Option<PartObservation> {
    let ann = w.annotation()?;
    let status = w.task_status()?;
    let part = ann.part(&status.part)?;
    let handle = ann.handle_of(part)?;
    let boxes = w.gapart_boxes();
    let frame_of = |name: &str| {
        boxes.iter().find(|b| b.name == name).map(|b| PartBox {
            pose: b.frame.pose,
            size_m: b.frame.size_m,
        })
    };
    let joint = part.joint.as_ref()?;
    let pose = w.object_pose()?;
    let js = w.object_joint_state();
    let k = js.names.iter().position(|n| *n == joint.name)?;
    Some(PartObservation {
        stamp_s: now_s,
        task: expert_task(status.task),
        target_motion: status.target,
        handle: frame_of(&handle.name)?,
        part: frame_of(&part.name)?,
        joint: PartJoint {
            revolute: part.kind == PartKind::Door,
            axis: Unit::new_normalize(pose.rotation * Vector3::from(joint.axis)),
            origin_m: pose * Point3::from(joint.origin_m),
            position: *js.position.get(k)?,
            lower: joint.lower,
            upper: joint.upper,
        },
    })
}

#[derive(Debug, Clone)]
pub struct EpisodeResult {
    pub object_id: String,
    /// Object family (`DrawerBar`, ...).
    pub family: String,
    pub success: bool,
    pub progress: f64,
    pub phase: String,
    /// Phases entered, with the time (s), e.g. `Insert@2.1`.
    pub phases: Vec<(f64, String)>,
    /// Controller ticks that held instead of commanding, by reason (IK, safety, tracking).
    pub holds: Vec<(String, usize)>,
    /// Why it failed, in a few words (empty on success).
    pub why: String,
}

/// What `run_episode_with` prints while it runs.
#[derive(Debug, Clone, Copy, Default)]
pub struct TraceOpts {
    /// Print one line every this many policy steps (0: no trace).
    pub every: usize,
}

fn phase_name(p: Option<twinloop_policy::Phase>) -> String {
    p.as_ref().map_or_else(|| "None".into(), kind_of)
}

fn hold_reason(r: &twinloop_robot::controller::Reason) -> String {
    use twinloop_robot::controller::Reason as R;
    match r {
        R::Ik(e) => format!("ik:{}", kind_of(e)),
        R::Safety(_) => "safety".into(),
        R::TrackingError { .. } => "tracking".into(),
        R::TargetTimeout { .. } | R::AlreadyHeld => "stale".into(),
        other => kind_of(other),
    }
}

/// Runs one episode with the policy at its control rate and the controller at 100 Hz.
/// `Ok(None)`: the object has no part for this task.
pub fn run_episode(
    world: &mut World,
    runner: &mut PolicyRunner,
    spec: EpisodeSpec,
    duration_s: f64,
) -> Result<Option<EpisodeResult>, String> {
    run_episode_with(world, runner, spec, duration_s, TraceOpts::default())
}

/// [`run_episode`] with a trace (TCP vs target and handle, gripper, controller holds, contacts).
pub fn run_episode_with(
    world: &mut World,
    runner: &mut PolicyRunner,
    spec: EpisodeSpec,
    duration_s: f64,
    trace: TraceOpts,
) -> Result<Option<EpisodeResult>, String> {
    let info = match world.reset(spec.clone()) {
        Ok(i) => i,
        Err(twinloop_twin::TwinError::Config(m)) if m.contains("has no") => return Ok(None),
        Err(e) => return Err(e.to_string()),
    };
    runner.reset();
    let mut ctl = ControllerCore::new(controller_config()).map_err(|e| e.to_string())?;
    let mut arm = ArmDrive::new(ctl.joint_names(), world);
    let dt = 0.01;
    let policy_every = (runner.period_s() / dt).round().max(1.0) as usize;
    let steps = (duration_s / dt).round() as usize;
    let mut phases: Vec<(f64, String)> = vec![];
    let mut holds: std::collections::BTreeMap<String, usize> = Default::default();
    let mut last_target = None;
    let mut last_hold = String::new();
    let mut policy_steps = 0usize;
    let mut last_cmd = [0.0; 7];
    for k in 0..steps {
        let t = k as f64 * dt;
        let js = world.robot_joint_state();
        ctl.on_joint_state(t, &js.names, &js.position)
            .map_err(|e| e.to_string())?;
        if k % policy_every == 0 {
            let q: [f64; 7] = std::array::from_fn(|i| js.position[i]);
            let qd: [f64; 7] = std::array::from_fn(|i| js.velocity[i]);
            let part = part_observation(world, t).ok_or("no part state")?;
            let obs = Observation {
                cloud: None,
                joints: Some(JointObs {
                    stamp_s: t,
                    q,
                    qd,
                    gripper_width_m: world.gripper_width(),
                }),
                indicator_m: Some(info.point_indicator_m),
                part: Some(&part),
            };
            if trace.every > 0 && k == 0 {
                if let twinloop_policy::manifest::PolicyKind::Expert(cfg) =
                    &runner.manifest().policy
                {
                    let e = twinloop_policy::expert::Expert::new(cfg.clone());
                    if let Ok(robot) = runner.builder().robot(&obs, t) {
                        let (g, notes) = e.explain_grasp(&robot, &part, part.joint.position);
                        println!(
                            "grasp: tilt {:.2} flip {} reachable {}; refused: {notes:#?}",
                            g.tilt_rad, g.flip, g.reachable
                        );
                    }
                }
            }
            let a = runner.step(&obs, t).map_err(|e| e.to_string())?;
            let p = a.tcp_target.translation.vector;
            let r = a.tcp_target.rotation.coords;
            ctl.on_target(t, "panda_link0", [p.x, p.y, p.z], [r.x, r.y, r.z, r.w])
                .map_err(|e| e.to_string())?;
            ctl.on_gripper(a.gripper_width_m)
                .map_err(|e| e.to_string())?;
            let name = phase_name(runner.expert_phase());
            if phases.last().is_none_or(|(_, n)| *n != name) {
                phases.push((t, name.clone()));
            }
            last_target = Some((a.tcp_target, part));
            if trace.every > 0 && policy_steps.is_multiple_of(trace.every) {
                print_trace(
                    world,
                    t,
                    &name,
                    &a.tcp_target,
                    &part,
                    a.gripper_width_m,
                    &last_hold,
                );
                println!(
                    "        q   {:?}\n        cmd {:?}",
                    q.map(|v| (v * 100.0).round() / 100.0),
                    last_cmd.map(|v: f64| (v * 100.0).round() / 100.0)
                );
            }
            policy_steps += 1;
        }
        let tick = ctl.tick(t);
        let now_ns = (t * 1e9).round() as i64;
        match &tick.arm {
            ArmTick::Command(p) | ArmTick::Hold(p, _) => {
                match &tick.arm {
                    ArmTick::Hold(_, reason) => {
                        let r = hold_reason(reason);
                        *holds.entry(r.clone()).or_default() += 1;
                        last_hold = r;
                    }
                    _ => last_hold.clear(),
                }
                if let Some(k) = p.reference_at(t + dt) {
                    last_cmd = k.positions;
                }
                let names = ctl.joint_names().to_vec();
                arm.command(&arm_trajectory(&names, p), now_ns)
                    .map_err(|e| format!("the arm's controller rejected a command: {e}"))?;
            }
            ArmTick::Nothing(_) => {}
        }
        if let Some(g) = tick.gripper {
            world.set_gripper(g.width_m).map_err(|e| e.to_string())?;
        }
        let rep = arm.step(world, now_ns, dt);
        if let Some(b) = rep.blow_up {
            return Err(format!("blow-up: {b}"));
        }
        if matches!(runner.expert_phase(), Some(twinloop_policy::Phase::Done)) {
            break;
        }
    }
    let _ = last_target;
    let st = world.task_status().ok_or("no status")?;
    let why = if st.success {
        String::new()
    } else {
        failure_reason(&phases, st.progress, st.target)
    };
    let family = world
        .annotation()
        .map(|a| format!("{:?}", a.family))
        .unwrap_or_default();
    Ok(Some(EpisodeResult {
        object_id: info.object_id,
        family,
        success: st.success,
        progress: st.progress,
        phase: format!("{:?}", runner.expert_phase()),
        phases,
        holds: holds.into_iter().collect(),
        why,
    }))
}

/// A short failure label from the phase history.
fn failure_reason(phases: &[(f64, String)], progress: f64, target: f64) -> String {
    let approaches = phases.iter().filter(|(_, n)| n == "Approach").count();
    let last = phases.last().map(|(_, n)| n.as_str()).unwrap_or("");
    let reached_move = phases.iter().any(|(_, n)| n == "Move");
    let mut s = if !reached_move {
        format!("never grasped (ended in {last})")
    } else if matches!(last, "Move") {
        "episode ran out while moving".into()
    } else if approaches > 1 {
        format!("slipped {} times, ended in {last}", approaches - 1)
    } else {
        format!("released short, ended in {last}")
    };
    s += &format!(" ({progress:.3}/{target:.2})");
    s
}

fn print_trace(
    world: &World,
    t: f64,
    phase: &str,
    target: &nalgebra::Isometry3<f64>,
    part: &PartObservation,
    width_cmd: f64,
    hold: &str,
) {
    let Some(tcp) = world.tcp_pose() else { return };
    let d = target.translation.vector - tcp.translation.vector;
    let h = part.handle.pose.translation.vector - tcp.translation.vector;
    let rot_err = tcp.rotation.angle_to(&target.rotation);
    let contacts: Vec<String> = world
        .active_contacts()
        .into_iter()
        .filter(|(a, b, _)| a.starts_with("panda") || b.starts_with("panda"))
        .map(|(a, b, depth)| format!("{}-{}:{:.3}", short(&a), short(&b), depth))
        .collect();
    let st = world.task_status();
    let qd = world
        .object_joint_state()
        .velocity
        .iter()
        .fold(0.0f64, |a, v| if v.abs() > a.abs() { *v } else { a });
    println!(
        "t={t:5.2} {phase:<8} qd={qd:+.3} grasp={}",
        world.grasp_active() as u8
    );
    println!(
        "       tcp=({:.3},{:.3},{:.3}) tgt-tcp=({:+.3},{:+.3},{:+.3}) rot={:.2} handle-tcp=({:+.3},{:+.3},{:+.3}) q={:.3} prog={:.3} w={:.3}/{:.3} {hold} {}",
        tcp.translation.x,
        tcp.translation.y,
        tcp.translation.z,
        d.x,
        d.y,
        d.z,
        rot_err,
        h.x,
        h.y,
        h.z,
        part.joint.position,
        st.map(|s| s.progress).unwrap_or(f64::NAN),
        world.gripper_width(),
        width_cmd,
        contacts.join(" ")
    );
}

fn short(name: &str) -> String {
    name.trim_start_matches("panda_").to_string()
}

/// The controller configuration used in the loop (the controller node's defaults).
pub fn controller_config() -> ControllerConfig {
    ControllerConfig::default()
}

/// The twin's configuration in the loop: the twin node's, the grasp assist as given (on, as
/// the expert and the student are evaluated).
pub fn world_config(grasp_assist: bool) -> WorldConfig {
    WorldConfig {
        grasp_assist,
        ..WorldConfig::default()
    }
}

/// A world with the repository's Panda and the grasp assist on.
pub fn new_world() -> Result<World, String> {
    World::with_default_robot(world_config(true)).map_err(|e| e.to_string())
}

pub const SPLITS: [Split; 3] = Split::ALL;
pub const TASKS: [Task; 4] = [
    Task::OpenDrawer,
    Task::CloseDrawer,
    Task::OpenDoor,
    Task::CloseDoor,
];
