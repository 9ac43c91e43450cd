//! Episodes: the task, placing the object from the seed, reset, and PartManip's success test.

use super::scene::{Articulation, Plinth};
use super::{Mode, World, ARM_DOF, MAX_GRIPPER_WIDTH_M, READY_POSE};
use crate::model::Model;
use crate::objects::{load_object, ObjectAnnotation, PartFrame, PartKind, Split};
use crate::TwinError;
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Task {
    OpenDrawer,
    CloseDrawer,
    OpenDoor,
    CloseDoor,
}

impl Task {
    pub fn parse(s: &str) -> Result<Task, TwinError> {
        match s {
            "open_drawer" => Ok(Task::OpenDrawer),
            "close_drawer" => Ok(Task::CloseDrawer),
            "open_door" => Ok(Task::OpenDoor),
            "close_door" => Ok(Task::CloseDoor),
            _ => Err(TwinError::Config(format!(
                "unknown task {s:?} (open_drawer, close_drawer, open_door, close_door)"
            ))),
        }
    }
    pub fn part_kind(self) -> PartKind {
        match self {
            Task::OpenDrawer | Task::CloseDrawer => PartKind::Drawer,
            Task::OpenDoor | Task::CloseDoor => PartKind::Door,
        }
    }
    pub fn opens(self) -> bool {
        matches!(self, Task::OpenDrawer | Task::OpenDoor)
    }
    /// PartManip success distance: 0.2 m for drawers, 0.53 rad for doors.
    pub fn target_motion(self) -> f64 {
        match self.part_kind() {
            PartKind::Door => 0.53,
            _ => 0.2,
        }
    }
}

/// Success tolerance on the target motion (PartManip: within 0.01).
pub const SUCCESS_TOLERANCE: f64 = 0.01;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EpisodeSpec {
    pub split: Split,
    pub object_index: usize,
    pub seed: u64,
    pub task: Task,
}

#[derive(Clone, Debug, PartialEq)]
pub struct TaskStatus {
    pub task: Task,
    pub part: String,
    /// Motion so far in the task direction (m or rad).
    pub progress: f64,
    pub target: f64,
    pub success: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ResetInfo {
    pub object_id: String,
    pub target_part: String,
    /// Centre of the target part's handle at t = 0 in `panda_link0` (the point indicator).
    pub point_indicator_m: [f64; 3],
    pub object_pose: Isometry3<f64>,
}

pub(super) struct Episode {
    pub(super) spec: EpisodeSpec,
    pub(super) annotation: ObjectAnnotation,
    pub(super) object: Articulation,
    object_pose: Isometry3<f64>,
    target_part: String,
    target_body: usize,
    q0: f64,
    point_indicator: [f64; 3],
    pub(super) plinth: Option<Plinth>,
}

impl World {
    /// Start an episode: a fresh physics world (so episodes are independent and replayable),
    /// arm at the ready pose, gripper open, object placed from the seed.
    pub fn reset(&mut self, spec: EpisodeSpec) -> Result<ResetInfo, TwinError> {
        let obj = load_object(&self.cfg.objects_dir, spec.split, spec.object_index)?;
        let kind = spec.task.part_kind();
        let part = obj.annotation.first_part(kind).ok_or_else(|| {
            TwinError::Config(format!(
                "object {} has no {kind:?} for task {:?}",
                obj.annotation.id, spec.task
            ))
        })?;
        let target_part = part.name.clone();
        let handle = obj
            .annotation
            .handle_of(part)
            .ok_or_else(|| TwinError::Config(format!("part {target_part} has no handle")))?
            .clone();
        let joint = part
            .joint
            .clone()
            .ok_or_else(|| TwinError::Config(format!("part {target_part} has no joint")))?;
        let model = Model::from_urdf_str(&obj.urdf)?;
        let target_body = model
            .joint_body(&joint.name)
            .ok_or_else(|| TwinError::Urdf(format!("joint {} missing in URDF", joint.name)))?;

        let (object_pose, plinth) = self.placement(spec.seed, obj.annotation.body_size_m);
        let q0 = if spec.task.opens() {
            0.0
        } else {
            (spec.task.target_motion() + 0.02).min(joint.upper)
        };

        self.grasp = None;
        self.last_width = MAX_GRIPPER_WIDTH_M;
        self.contacts_back_after = None;
        self.time_s = 0.0;
        self.steps = 0;
        self.residual_s = 0.0;
        self.mode = Mode::Sim;
        self.mirror_q = None;
        self.q_cmd = READY_POSE;
        self.qd_cmd = [0.0; ARM_DOF];
        self.width_cmd = MAX_GRIPPER_WIDTH_M;
        let mut obj_q = vec![0.0; model.bodies.len()];
        obj_q[target_body] = q0;
        let object = self.build_scene(&model, &object_pose, &obj_q, plinth)?;
        self.configure_robot_motors();

        // Point indicator: centre of the target part's handle at t = 0.
        let handle_link = model
            .link(&handle.link)
            .ok_or_else(|| TwinError::Urdf(format!("link {} missing", handle.link)))?;
        let poses = model.body_poses(&object_pose, &obj_q);
        let hf = PartFrame::from_corners(&handle.bbox_link_m)?;
        let c = poses[handle_link.body] * handle_link.offset * hf.pose * Point3::origin();
        let info = ResetInfo {
            object_id: obj.annotation.id.clone(),
            target_part: target_part.clone(),
            point_indicator_m: [c.x, c.y, c.z],
            object_pose,
        };
        self.episode = Some(Episode {
            spec,
            annotation: obj.annotation,
            object,
            object_pose,
            target_part,
            target_body,
            q0,
            point_indicator: info.point_indicator_m,
            plinth,
        });
        Ok(info)
    }

    /// The object's pose from the episode seed (front facing the robot, jittered in x and y,
    /// lifted by up to `height_jitter_m`), and the plinth under it when lifted.
    fn placement(
        &self,
        seed: u64,
        [depth, width, _]: [f64; 3],
    ) -> (Isometry3<f64>, Option<Plinth>) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let j = self.cfg.placement_jitter_m;
        let (dx, dy) = if j > 0.0 {
            (rng.random_range(-j..=j), rng.random_range(-j..=j))
        } else {
            (0.0, 0.0)
        };
        // Drawn after x and y so that episodes without a lift keep their placement.
        let h = self.cfg.height_jitter_m;
        let dz = if h > 0.0 {
            rng.random_range(0.0..=h)
        } else {
            0.0
        };
        // Front (+x of the object) faces the robot.
        let pose = Isometry3::from_parts(
            Translation3::new(self.cfg.object_front_x_m + depth / 2.0 + dx, dy, dz),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::PI),
        );
        let plinth = (dz > 1e-3).then(|| {
            let t = pose.translation.vector;
            (
                Isometry3::translation(t.x, t.y, dz / 2.0),
                Vector3::new(depth / 2.0, width / 2.0, dz / 2.0),
            )
        });
        (pose, plinth)
    }

    /// Target part centre at reset (PartManip's point indicator).
    pub fn point_indicator(&self) -> Option<[f64; 3]> {
        self.episode.as_ref().map(|e| e.point_indicator)
    }

    pub fn object_pose(&self) -> Option<Isometry3<f64>> {
        self.episode.as_ref().map(|e| e.object_pose)
    }

    /// Where the target part's joint started the episode (its other joints start at 0).
    pub fn start_position(&self) -> Option<f64> {
        self.episode.as_ref().map(|e| e.q0)
    }

    pub fn task_status(&self) -> Option<TaskStatus> {
        let ep = self.episode.as_ref()?;
        let (q, _) = self.joint_coord(*ep.object.bodies.get(ep.target_body)?);
        let task = ep.spec.task;
        let progress = if task.opens() { q - ep.q0 } else { ep.q0 - q };
        let target = task.target_motion();
        Some(TaskStatus {
            task,
            part: ep.target_part.clone(),
            progress,
            target,
            success: progress >= target - SUCCESS_TOLERANCE,
        })
    }
}
