//! Closed-loop episodes in the twin core: twin World -> observation -> PolicyRunner ->
//! twinloop-robot ControllerCore (IK + safety filter, as the controller node) -> World.
#![allow(dead_code)]

use nalgebra::{Point3, Unit, Vector3};
use twinloop_policy::{
    ExpertTask, JointObs, Observation, PartBox, PartJoint, PartObservation, PolicyRunner,
};
use twinloop_robot::{ArmTick, ControllerConfig, ControllerCore};
use twinloop_twin::objects::PartKind;
use twinloop_twin::{EpisodeSpec, Split, Task, World, WorldConfig};

pub fn expert_dir() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../policies/expert")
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
    pub success: bool,
    pub progress: f64,
    pub phase: String,
}

/// Runs one episode with the policy at its control rate and the controller at 100 Hz.
/// `Ok(None)`: the object has no part for this task.
pub fn run_episode(
    world: &mut World,
    runner: &mut PolicyRunner,
    spec: EpisodeSpec,
    duration_s: f64,
) -> Result<Option<EpisodeResult>, String> {
    let info = match world.reset(spec.clone()) {
        Ok(i) => i,
        Err(twinloop_twin::TwinError::Config(m)) if m.contains("has no") => return Ok(None),
        Err(e) => return Err(e.to_string()),
    };
    runner.reset();
    let mut ctl = ControllerCore::new(ControllerConfig::default()).map_err(|e| e.to_string())?;
    let dt = 0.01;
    let policy_every = (runner.period_s() / dt).round().max(1.0) as usize;
    let steps = (duration_s / dt).round() as usize;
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
            let a = runner.step(&obs, t).map_err(|e| e.to_string())?;
            let p = a.tcp_target.translation.vector;
            let r = a.tcp_target.rotation.coords;
            ctl.on_target(t, "panda_link0", [p.x, p.y, p.z], [r.x, r.y, r.z, r.w])
                .map_err(|e| e.to_string())?;
            ctl.on_gripper(a.gripper_width_m)
                .map_err(|e| e.to_string())?;
        }
        let tick = ctl.tick(t);
        match tick.arm {
            ArmTick::Command(p) | ArmTick::Hold(p, _) => world
                .set_arm_command(&p.positions, &p.velocities)
                .map_err(|e| e.to_string())?,
            ArmTick::Nothing(_) => {}
        }
        if let Some(g) = tick.gripper {
            world.set_gripper(g.width_m).map_err(|e| e.to_string())?;
        }
        let rep = world.step(dt);
        if let Some(b) = rep.blow_up {
            return Err(format!("blow-up: {b}"));
        }
        if matches!(runner.expert_phase(), Some(twinloop_policy::Phase::Done)) {
            break;
        }
    }
    let st = world.task_status().ok_or("no status")?;
    Ok(Some(EpisodeResult {
        object_id: info.object_id,
        success: st.success,
        progress: st.progress,
        phase: format!("{:?}", runner.expert_phase()),
    }))
}

pub fn new_world() -> World {
    World::with_default_robot(WorldConfig::default()).expect("twin world")
}

pub const SPLITS: [Split; 3] = Split::ALL;
pub const TASKS: [Task; 4] = [
    Task::OpenDrawer,
    Task::CloseDrawer,
    Task::OpenDoor,
    Task::CloseDoor,
];
