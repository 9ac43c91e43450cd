//! The rapier3d world: table, Panda multibody, one articulated GAPart object per episode.
//!
//! Frames: everything is expressed in the robot base frame `panda_link0` (z up).
//! The arm joints are position-driven motors (implicit PD in acceleration units, so the
//! tracking bandwidth does not depend on the link inertia, like the Panda's joint impedance
//! controller with its own dynamics compensation); arm links ignore gravity because the real
//! controller compensates it. Fingers are force-limited prismatic motors.

use crate::camera::{render, CameraConfig, RenderPrimitive, RgbdFrame};
use crate::model::{JointKind, Model};
use crate::objects::{load_object, ObjectAnnotation, PartFrame, PartKind, Split};
use crate::shapes::Shape;
use crate::TwinError;
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rapier3d::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

pub const ARM_DOF: usize = 7;
/// Franka Hand maximum opening (both fingers), metres.
pub const MAX_GRIPPER_WIDTH_M: f64 = 0.08;
/// PartManip ready pose.
pub const READY_POSE: [f64; 7] = [
    0.0,
    -std::f64::consts::FRAC_PI_4,
    0.0,
    -3.0 * std::f64::consts::FRAC_PI_4,
    0.0,
    std::f64::consts::FRAC_PI_2,
    std::f64::consts::FRAC_PI_4,
];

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

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// Physics moves the arm from the commands.
    Sim,
    /// The arm follows mirrored external joint positions (position-locked, not force-driven).
    Twin,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WorldConfig {
    pub physics_hz: f64,
    /// Arm joint tracking bandwidth (natural frequency of the PD), Hz.
    pub arm_bandwidth_hz: f64,
    pub arm_damping_ratio: f64,
    /// Squeeze force per finger when the commanded width is not reached, N.
    pub finger_force_n: f64,
    pub finger_friction: f64,
    pub handle_friction: f64,
    /// Glue the hand to the handle while both fingers touch it and squeeze (see README).
    pub grasp_assist: bool,
    /// Distance from the robot base to the object's front face along base x, metres.
    pub object_front_x_m: f64,
    /// Uniform placement jitter (x and y), metres, drawn from the episode seed.
    pub placement_jitter_m: f64,
    /// The object stands on a plinth of its own footprint, lifted by a height drawn uniformly
    /// in [0, height_jitter_m] from the episode seed, metres. 0 keeps it on the floor (and the
    /// episode's other draws unchanged).
    pub height_jitter_m: f64,
    /// Damping of the object's drawer/door joints, N s/m or N m s/rad.
    pub object_joint_damping: f64,
    /// Joint name prefix (`panda_` or `fr3_`).
    pub joint_prefix: String,
    pub objects_dir: PathBuf,
    /// Max penetration before the episode is declared blown up, metres.
    pub max_penetration_m: f64,
    /// Max body speed before the episode is declared blown up, m/s.
    pub max_speed_m_s: f64,
    /// Max joint speed (any arm/object joint) before the episode is declared blown up,
    /// rad/s or m/s.
    pub max_joint_speed: f64,
}

impl Default for WorldConfig {
    fn default() -> Self {
        WorldConfig {
            physics_hz: 1000.0,
            arm_bandwidth_hz: 8.0,
            arm_damping_ratio: 1.0,
            finger_force_n: 35.0,
            finger_friction: 1.2,
            handle_friction: 1.0,
            grasp_assist: false,
            object_front_x_m: 0.7,
            placement_jitter_m: 0.03,
            height_jitter_m: 0.0,
            object_joint_damping: 2.0,
            joint_prefix: "panda_".into(),
            objects_dir: crate::objects::default_assets_dir(),
            max_penetration_m: 0.03,
            max_speed_m_s: 50.0,
            max_joint_speed: 100.0,
        }
    }
}

impl WorldConfig {
    pub fn validate(&self) -> Result<(), TwinError> {
        let pos = |x: f64| x.is_finite() && x > 0.0;
        let bad = |m: &str| Err(TwinError::Config(m.into()));
        if !(pos(self.physics_hz) && self.physics_hz <= 20_000.0) {
            return bad("physics_hz must be in (0, 20000]");
        }
        if !(pos(self.arm_bandwidth_hz) && self.arm_bandwidth_hz < self.physics_hz / 10.0) {
            return bad("arm_bandwidth_hz must be > 0 and below physics_hz / 10");
        }
        if !pos(self.arm_damping_ratio)
            || !pos(self.finger_force_n)
            || !pos(self.finger_friction)
            || !pos(self.handle_friction)
        {
            return bad(
                "arm_damping_ratio, finger_force_n, finger_friction, handle_friction must be > 0",
            );
        }
        if !(self.object_front_x_m.is_finite() && (0.2..2.0).contains(&self.object_front_x_m)) {
            return bad("object_front_x_m must be in [0.2, 2)");
        }
        if !(self.placement_jitter_m.is_finite() && (0.0..0.2).contains(&self.placement_jitter_m)) {
            return bad("placement_jitter_m must be in [0, 0.2)");
        }
        if !(self.height_jitter_m.is_finite() && (0.0..0.3).contains(&self.height_jitter_m)) {
            return bad("height_jitter_m must be in [0, 0.3)");
        }
        if !(self.object_joint_damping.is_finite() && self.object_joint_damping >= 0.0)
            || !pos(self.max_penetration_m)
        {
            return bad("object_joint_damping >= 0 and max_penetration_m > 0 required");
        }
        Ok(())
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct JointState {
    pub names: Vec<String>,
    pub position: Vec<f64>,
    pub velocity: Vec<f64>,
}

/// One GAPart box in its current pose.
#[derive(Clone, Debug, PartialEq)]
pub struct PartBox {
    pub name: String,
    pub kind: PartKind,
    /// 8 corners in `panda_link0` (corner order in [`crate::objects`]).
    pub corners_base_m: [[f64; 3]; 8],
    pub frame: PartFrame,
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

#[derive(Clone, Debug, PartialEq, Default)]
pub struct StepReport {
    pub physics_steps: u32,
    /// Set when the physics blew up during this call; the episode was reset.
    pub blow_up: Option<String>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ResetInfo {
    pub object_id: String,
    pub target_part: String,
    /// Centre of the target part's handle at t = 0 in `panda_link0` (the point indicator).
    pub point_indicator_m: [f64; 3],
    pub object_pose: Isometry3<f64>,
}

/// A model instantiated in rapier.
struct Articulation {
    model: Model,
    bodies: Vec<RigidBodyHandle>,
    /// One per model collider: (handle, body index, collider index in body).
    colliders: Vec<(ColliderHandle, usize, usize)>,
}

struct Episode {
    spec: EpisodeSpec,
    annotation: ObjectAnnotation,
    object: Articulation,
    object_pose: Isometry3<f64>,
    target_part: String,
    target_body: usize,
    q0: f64,
    point_indicator: [f64; 3],
    /// The plinth under a lifted object: centre and half extents in `panda_link0`.
    plinth: Option<(Isometry3<f64>, Vector3<f64>)>,
}

pub struct World {
    cfg: WorldConfig,
    robot_model: Model,
    pw: PhysicsWorld,
    robot: Option<Articulation>,
    episode: Option<Episode>,
    arm_bodies: [usize; ARM_DOF],
    finger_bodies: [usize; 2],
    hand_body: usize,
    mode: Mode,
    q_cmd: [f64; ARM_DOF],
    qd_cmd: [f64; ARM_DOF],
    width_cmd: f64,
    mirror_q: Option<[f64; 9]>,
    grasp: Option<ImpulseJointHandle>,
    /// Measured gripper width at the previous physics step (the assist waits for the fingers
    /// to stop closing).
    last_width: f64,
    /// Width the fingers closed to when the grasp joint was made (held while it holds).
    grasp_width: f64,
    /// After a release, finger-object contacts come back once the hand has moved this far
    /// from this position (the fingers clear of the part: a finger left inside it would kick it).
    contacts_back_after: Option<(Vector3<f64>, f64)>,
    time_s: f64,
    steps: u64,
    residual_s: f64,
    faults: u64,
    last_fault: Option<String>,
}

fn to_pose(p: &Isometry3<f64>) -> Pose {
    let t = p.translation.vector;
    let q = p.rotation.coords;
    Pose::from_parts(
        Vector::new(t.x as f32, t.y as f32, t.z as f32),
        Rotation::from_xyzw(q.x as f32, q.y as f32, q.z as f32, q.w as f32),
    )
}

fn from_pose(p: &Pose) -> Isometry3<f64> {
    let t = p.translation;
    let r = p.rotation;
    Isometry3::from_parts(
        Translation3::new(t.x as f64, t.y as f64, t.z as f64),
        UnitQuaternion::new_normalize(nalgebra::Quaternion::new(
            r.w as f64, r.x as f64, r.y as f64, r.z as f64,
        )),
    )
}

fn vec3(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x as f32, v.y as f32, v.z as f32)
}

const GROUP_ROBOT: Group = Group::GROUP_1;
const GROUP_OBJECT: Group = Group::GROUP_2;
const GROUP_TABLE: Group = Group::GROUP_3;

/// Table top at z = 0 under the robot and the object.
const TABLE_HALF_M: [f64; 3] = [1.0, 1.0, 0.05];
const TABLE_CENTRE_M: [f64; 3] = [0.5, 0.0, -0.05];

impl World {
    /// A world for the robot described by `robot_urdf` (our `assets/panda/panda.urdf`).
    pub fn new(cfg: WorldConfig, robot_urdf: &str) -> Result<World, TwinError> {
        cfg.validate()?;
        let robot_model = Model::from_urdf_str(robot_urdf)?;
        let p = &cfg.joint_prefix;
        let body_of = |joint: &str| {
            robot_model
                .joint_body(joint)
                .ok_or_else(|| TwinError::Urdf(format!("robot URDF has no movable joint {joint}")))
        };
        let mut arm_bodies = [0; ARM_DOF];
        for (i, b) in arm_bodies.iter_mut().enumerate() {
            *b = body_of(&format!("{p}joint{}", i + 1))?;
        }
        let finger_bodies = [
            body_of(&format!("{p}finger_joint1"))?,
            body_of(&format!("{p}finger_joint2"))?,
        ];
        let hand_body = robot_model
            .link(&format!("{p}hand"))
            .map(|l| l.body)
            .ok_or_else(|| TwinError::Urdf(format!("robot URDF has no link {p}hand")))?;
        let tcp = format!("{p}hand_tcp");
        if robot_model.link(&tcp).is_none() {
            return Err(TwinError::Urdf(format!("robot URDF has no link {tcp}")));
        }
        Ok(World {
            cfg,
            robot_model,
            pw: PhysicsWorld::new(),
            robot: None,
            episode: None,
            arm_bodies,
            finger_bodies,
            hand_body,
            mode: Mode::Sim,
            q_cmd: READY_POSE,
            qd_cmd: [0.0; ARM_DOF],
            width_cmd: MAX_GRIPPER_WIDTH_M,
            mirror_q: None,
            grasp: None,
            last_width: MAX_GRIPPER_WIDTH_M,
            grasp_width: 0.0,
            contacts_back_after: None,
            time_s: 0.0,
            steps: 0,
            residual_s: 0.0,
            faults: 0,
            last_fault: None,
        })
    }

    /// Load the default robot URDF (`<workspace>/assets/panda/panda.urdf`).
    pub fn with_default_robot(cfg: WorldConfig) -> Result<World, TwinError> {
        let path = default_robot_urdf();
        let text = std::fs::read_to_string(&path)
            .map_err(|e| TwinError::Io(format!("{}: {e}", path.display())))?;
        World::new(cfg, &text)
    }

    pub fn config(&self) -> &WorldConfig {
        &self.cfg
    }
    pub fn robot_model(&self) -> &Model {
        &self.robot_model
    }
    pub fn time_s(&self) -> f64 {
        self.time_s
    }
    pub fn physics_steps(&self) -> u64 {
        self.steps
    }
    pub fn mode(&self) -> Mode {
        self.mode
    }
    /// Number of blow-ups detected since creation and the last message.
    pub fn faults(&self) -> (u64, Option<&str>) {
        (self.faults, self.last_fault.as_deref())
    }
    pub fn annotation(&self) -> Option<&ObjectAnnotation> {
        self.episode.as_ref().map(|e| &e.annotation)
    }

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

        let mut rng = ChaCha8Rng::seed_from_u64(spec.seed);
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
        let [depth, width, _] = obj.annotation.body_size_m;
        // Front (+x of the object) faces the robot.
        let object_pose = Isometry3::from_parts(
            Translation3::new(self.cfg.object_front_x_m + depth / 2.0 + dx, dy, dz),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::PI),
        );
        let q0 = if spec.task.opens() {
            0.0
        } else {
            (spec.task.target_motion() + 0.02).min(joint.upper)
        };

        self.pw = PhysicsWorld::new();
        self.pw.gravity = Vector::new(0.0, 0.0, -9.81);
        self.pw.integration_parameters.dt = (1.0 / self.cfg.physics_hz) as f32;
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

        self.insert_fixed_box(Vector3::from(TABLE_CENTRE_M), Vector3::from(TABLE_HALF_M));
        let plinth = (dz > 1e-3).then(|| {
            let t = object_pose.translation.vector;
            (
                Isometry3::translation(t.x, t.y, dz / 2.0),
                Vector3::new(depth / 2.0, width / 2.0, dz / 2.0),
            )
        });
        if let Some((pose, half)) = plinth {
            self.insert_fixed_box(pose.translation.vector, half);
        }

        let mut robot_q = vec![0.0; self.robot_model.bodies.len()];
        for (k, b) in self.arm_bodies.iter().enumerate() {
            robot_q[*b] = READY_POSE[k];
        }
        for b in self.finger_bodies {
            robot_q[b] = MAX_GRIPPER_WIDTH_M / 2.0;
        }
        let robot_model = self.robot_model.clone();
        let robot = self.instantiate(&robot_model, &Isometry3::identity(), &robot_q, true)?;
        let mut obj_q = vec![0.0; model.bodies.len()];
        obj_q[target_body] = q0;
        let object = self.instantiate(&model, &object_pose, &obj_q, false)?;
        self.robot = Some(robot);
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

    /// A fixed box (table, plinth) that only the robot collides with.
    fn insert_fixed_box(&mut self, centre: Vector3<f64>, half: Vector3<f64>) {
        let c = centre.map(|v| v as f32);
        let body = self
            .pw
            .insert_body(RigidBodyBuilder::fixed().translation(Vector::new(c.x, c.y, c.z)));
        self.pw.insert_collider(
            ColliderBuilder::cuboid(half.x as f32, half.y as f32, half.z as f32).collision_groups(
                InteractionGroups::new(GROUP_TABLE, GROUP_ROBOT, InteractionTestMode::And),
            ),
            Some(body),
        );
    }

    fn instantiate(
        &mut self,
        model: &Model,
        base: &Isometry3<f64>,
        q: &[f64],
        is_robot: bool,
    ) -> Result<Articulation, TwinError> {
        let poses = model.body_poses(base, q);
        let (member, filter) = if is_robot {
            (GROUP_ROBOT, GROUP_OBJECT | GROUP_TABLE)
        } else {
            (GROUP_OBJECT, GROUP_ROBOT)
        };
        let groups = InteractionGroups::new(member, filter, InteractionTestMode::And);
        let mut bodies = Vec::with_capacity(model.bodies.len());
        let mut colliders = vec![];
        for (i, b) in model.bodies.iter().enumerate() {
            let builder = if b.parent.is_none() {
                RigidBodyBuilder::fixed()
            } else {
                RigidBodyBuilder::dynamic()
            };
            let mut builder = builder
                .pose(to_pose(&poses[i]))
                .gravity_scale(if is_robot { 0.0 } else { 1.0 })
                // Motor target changes do not wake sleeping bodies; the scene is small anyway.
                .can_sleep(false);
            if b.mass_kg > 0.0 {
                let m = &b.inertia;
                let inertia = Matrix::from_cols_array(&[
                    m[(0, 0)] as f32,
                    m[(1, 0)] as f32,
                    m[(2, 0)] as f32,
                    m[(0, 1)] as f32,
                    m[(1, 1)] as f32,
                    m[(2, 1)] as f32,
                    m[(0, 2)] as f32,
                    m[(1, 2)] as f32,
                    m[(2, 2)] as f32,
                ]);
                builder = builder.additional_mass_properties(MassProperties::with_inertia_matrix(
                    vec3(&b.com_m),
                    b.mass_kg as f32,
                    inertia,
                ));
            } else if b.parent.is_some() {
                builder = builder.additional_mass(0.01);
            }
            let h = self.pw.insert_body(builder);
            bodies.push(h);
            let is_finger = is_robot && self.finger_bodies.contains(&i);
            for (ci, c) in b.colliders.iter().enumerate() {
                let is_handle = !is_robot
                    && model
                        .links
                        .get(c.link)
                        .is_some_and(|l| l.name.starts_with("handle"));
                let friction = if is_finger {
                    self.cfg.finger_friction
                } else if is_handle {
                    self.cfg.handle_friction
                } else {
                    0.5
                };
                let cb = match c.shape {
                    Shape::Box { half_m } => {
                        ColliderBuilder::cuboid(half_m.x as f32, half_m.y as f32, half_m.z as f32)
                    }
                    Shape::Sphere { radius_m } => ColliderBuilder::ball(radius_m as f32),
                    // rapier cylinders/capsules run along y; URDF ones along z.
                    Shape::Cylinder {
                        radius_m,
                        half_len_m,
                    } => ColliderBuilder::cylinder(half_len_m as f32, radius_m as f32),
                    Shape::Capsule {
                        radius_m,
                        half_len_m,
                    } => ColliderBuilder::capsule_y(half_len_m as f32, radius_m as f32),
                };
                let local = match c.shape {
                    Shape::Cylinder { .. } | Shape::Capsule { .. } => {
                        c.pose
                            * UnitQuaternion::from_axis_angle(
                                &Vector3::x_axis(),
                                std::f64::consts::FRAC_PI_2,
                            )
                    }
                    _ => c.pose,
                };
                let ch = self.pw.insert_collider(
                    cb.position(to_pose(&local))
                        .density(0.0)
                        .friction(friction as f32)
                        .collision_groups(groups),
                    Some(h),
                );
                colliders.push((ch, i, ci));
            }
        }
        for (i, b) in model.bodies.iter().enumerate() {
            let (Some(p), Some(j)) = (b.parent, &b.joint) else {
                continue;
            };
            // Joint frame x along the URDF axis: rapier's free axis is local x.
            let align =
                UnitQuaternion::rotation_between(&Vector3::x(), &j.axis).unwrap_or_else(|| {
                    UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::PI)
                });
            let f1 = j.frame_in_parent * Isometry3::from_parts(Translation3::identity(), align);
            let f2 = Isometry3::from_parts(Translation3::identity(), align);
            let (locked, axis) = match j.kind {
                JointKind::Revolute => (JointAxesMask::LOCKED_REVOLUTE_AXES, JointAxis::AngX),
                JointKind::Prismatic => (JointAxesMask::LOCKED_PRISMATIC_AXES, JointAxis::LinX),
            };
            let mut gj = GenericJointBuilder::new(locked)
                .local_frame1(to_pose(&f1))
                .local_frame2(to_pose(&f2))
                .contacts_enabled(false)
                .build();
            if j.lower.is_finite() && j.upper.is_finite() {
                gj.set_limits(axis, [j.lower as f32, j.upper as f32]);
            }
            if !is_robot {
                // Passive part: a zero-stiffness motor acts as viscous joint damping.
                gj.set_motor(axis, 0.0, 0.0, 0.0, self.cfg.object_joint_damping as f32);
                gj.set_motor_model(axis, MotorModel::ForceBased);
            }
            self.pw
                .insert_multibody_joint(bodies[p], bodies[i], gj)
                .ok_or_else(|| TwinError::Urdf(format!("rapier refused joint {}", j.name)))?;
        }
        // Start at q: multibody coordinates begin at zero.
        let link_ids: Vec<Option<usize>> = bodies
            .iter()
            .map(|h| self.pw.multibody_joints.rigid_body_link(*h).map(|l| l.id))
            .collect();
        let root_link = bodies
            .first()
            .and_then(|r| self.pw.multibody_joints.rigid_body_link(*r).copied());
        if let Some(mb) =
            root_link.and_then(|l| self.pw.multibody_joints.get_multibody_mut(l.multibody))
        {
            // Settles the root type first (a new multibody root counts as free, 6 extra dofs).
            mb.forward_kinematics(&self.pw.bodies, false);
            let mut disp = vec![0.0f32; mb.ndofs()];
            for (i, id) in link_ids.iter().enumerate() {
                let Some(ml) = id.and_then(|id| mb.link(id)) else {
                    continue;
                };
                if ml.joint.ndofs() == 1 {
                    if let Some(d) = disp.get_mut(ml.assembly_id()) {
                        *d = q.get(i).copied().unwrap_or(0.0) as f32;
                    }
                }
            }
            // Primitive link shapes overlap at the joints; parts touch their cabinet.
            mb.set_self_contacts_enabled(false);
            // Bodies already sit at FK(q); running rapier's FK + body update here corrupts the
            // first step, the pipeline does it itself.
            mb.apply_displacements(&disp);
        }
        Ok(Articulation {
            model: model.clone(),
            bodies,
            colliders,
        })
    }

    fn arm_gains(&self) -> (f32, f32) {
        let w = std::f64::consts::TAU * self.cfg.arm_bandwidth_hz;
        (
            (w * w) as f32,
            (2.0 * self.cfg.arm_damping_ratio * w) as f32,
        )
    }

    /// Push the sim-mode motor targets into the multibody.
    fn configure_robot_motors(&mut self) {
        let Some(robot) = &self.robot else { return };
        let (k, d) = self.arm_gains();
        if self.mode == Mode::Twin {
            // Twin mode drives the joints per step in `drive_mirror`.
            return;
        }
        let half_w = if self.grasp.is_some() {
            self.grasp_width / 2.0
        } else {
            self.width_cmd / 2.0
        } as f32;
        for (bi, h) in robot.bodies.iter().enumerate() {
            let Some((mb, link_id)) = self.pw.multibody_joints.get_mut(MultibodyJointHandle(h.0))
            else {
                continue;
            };
            let Some(link) = mb.link_mut(link_id) else {
                continue;
            };
            let jd = &mut link.joint.data;
            let model_joint = robot.model.bodies.get(bi).and_then(|b| b.joint.as_ref());
            let effort = model_joint
                .map(|j| j.effort)
                .filter(|e| *e > 0.0)
                .unwrap_or(87.0) as f32;
            if let Some(ai) = self.arm_bodies.iter().position(|b| *b == bi) {
                jd.set_motor(
                    JointAxis::AngX,
                    self.q_cmd[ai] as f32,
                    self.qd_cmd[ai] as f32,
                    k,
                    d,
                );
                jd.set_motor_max_force(JointAxis::AngX, effort);
                jd.set_motor_model(JointAxis::AngX, MotorModel::AccelerationBased);
            } else if self.finger_bodies.contains(&bi) {
                jd.set_motor(JointAxis::LinX, half_w, 0.0, k * 4.0, d * 2.0);
                jd.set_motor_max_force(JointAxis::LinX, self.cfg.finger_force_n as f32);
                jd.set_motor_model(JointAxis::LinX, MotorModel::AccelerationBased);
            }
        }
    }

    /// Arm position targets (rad) and feed-forward velocities (rad/s), clamped to the joint
    /// limits. Rejects wrong lengths and non-finite values.
    pub fn set_arm_command(&mut self, q: &[f64], qd: &[f64]) -> Result<(), TwinError> {
        if q.len() != ARM_DOF || !(qd.is_empty() || qd.len() == ARM_DOF) {
            return Err(TwinError::Command(format!(
                "need {ARM_DOF} positions and 0 or {ARM_DOF} velocities, got {} and {}",
                q.len(),
                qd.len()
            )));
        }
        if !q.iter().chain(qd).all(|x| x.is_finite()) {
            return Err(TwinError::Command("non-finite joint command".into()));
        }
        for i in 0..ARM_DOF {
            let j = self
                .robot_model
                .bodies
                .get(self.arm_bodies[i])
                .and_then(|b| b.joint.as_ref());
            let (lo, hi, vmax) = j
                .map(|j| (j.lower, j.upper, j.velocity))
                .unwrap_or((-3.0, 3.0, 2.0));
            self.q_cmd[i] = q[i].clamp(lo, hi);
            self.qd_cmd[i] = qd.get(i).copied().unwrap_or(0.0).clamp(-vmax, vmax);
        }
        self.configure_robot_motors();
        Ok(())
    }

    /// Gripper opening (distance between the fingers), metres, clamped to 0..0.08.
    pub fn set_gripper(&mut self, width_m: f64) -> Result<(), TwinError> {
        if !width_m.is_finite() {
            return Err(TwinError::Command("non-finite gripper width".into()));
        }
        self.width_cmd = width_m.clamp(0.0, MAX_GRIPPER_WIDTH_M);
        self.configure_robot_motors();
        Ok(())
    }

    pub fn set_mode(&mut self, mode: Mode) {
        self.mode = mode;
        if mode == Mode::Sim {
            self.mirror_q = None;
            // Hold where the mirrored arm is so switching back does not jump.
            let q = self.arm_q();
            self.q_cmd = q;
            self.qd_cmd = [0.0; ARM_DOF];
        }
        self.configure_robot_motors();
    }

    /// Twin mode: the arm follows these joint positions (7 arm joints, optionally the two
    /// finger joints) kinematically; the object stays dynamic. Switches to [`Mode::Twin`].
    pub fn mirror_joints(&mut self, q: &[f64]) -> Result<(), TwinError> {
        if !(q.len() == ARM_DOF || q.len() == ARM_DOF + 2) || !q.iter().all(|x| x.is_finite()) {
            return Err(TwinError::Command(format!(
                "mirror needs 7 or 9 finite joint positions, got {}",
                q.len()
            )));
        }
        let mut m = [0.0; 9];
        let cur = self.finger_q();
        m[7] = cur[0];
        m[8] = cur[1];
        m[..q.len()].copy_from_slice(q);
        self.mirror_q = Some(m);
        if self.mode != Mode::Twin {
            self.set_mode(Mode::Twin);
        }
        Ok(())
    }

    /// Commanded minus mirrored arm joints (twin mode), rad.
    pub fn tracking_error(&self) -> Option<[f64; ARM_DOF]> {
        let m = self.mirror_q?;
        Some(std::array::from_fn(|i| self.q_cmd[i] - m[i]))
    }

    /// Advance by `dt_s` of simulated time in fixed physics steps (the remainder carries over).
    pub fn step(&mut self, dt_s: f64) -> StepReport {
        let mut report = StepReport::default();
        if !(dt_s.is_finite() && dt_s >= 0.0) || self.episode.is_none() {
            return report;
        }
        let h = 1.0 / self.cfg.physics_hz;
        self.residual_s += dt_s;
        // Small epsilon so that dt = k / hz runs exactly k steps.
        let n = ((self.residual_s + 1e-9) / h).floor().min(1e6) as u32;
        self.residual_s = (self.residual_s - n as f64 * h).max(0.0);
        for _ in 0..n {
            if let Err(e) = self.physics_step() {
                self.faults += 1;
                self.last_fault = Some(e.to_string());
                report.blow_up = Some(e.to_string());
                if let Some(spec) = self.episode.as_ref().map(|e| e.spec.clone()) {
                    // Reset cannot fail here: the same spec loaded fine before.
                    let _ = self.reset(spec);
                }
                break;
            }
            report.physics_steps += 1;
        }
        report
    }

    fn physics_step(&mut self) -> Result<(), TwinError> {
        let h = 1.0 / self.cfg.physics_hz;
        if self.mode == Mode::Twin {
            self.drive_mirror(h);
        }
        if self.cfg.grasp_assist {
            self.update_grasp();
        }
        // A rapier panic on a degenerate state is reported as a blow-up, never propagated.
        let pw = &mut self.pw;
        if std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| pw.step())).is_err() {
            return Err(TwinError::BlowUp(format!(
                "physics engine panicked at step {}",
                self.steps
            )));
        }
        self.steps += 1;
        self.time_s = self.steps as f64 * h;
        self.check_health()
    }

    /// Twin mode: rapier's kinematic multibody joints cannot be toggled at run time, so the
    /// mirrored joints are driven by very stiff motors with a large force limit instead: the
    /// arm lands on the mirrored position every step (rate-limited to 1.5x the joint's
    /// velocity limit so a stale jump does not teleport it) and is not pushed back by the
    /// object, while contacts still push the object.
    fn drive_mirror(&mut self, h: f64) {
        let (Some(m), Some(robot)) = (self.mirror_q, &self.robot) else {
            return;
        };
        let w = std::f64::consts::TAU * (self.cfg.physics_hz / 20.0);
        let (k, d) = ((w * w) as f32, (2.0 * w) as f32);
        for (slot, b) in self
            .arm_bodies
            .iter()
            .chain(&self.finger_bodies)
            .enumerate()
        {
            let j = self
                .robot_model
                .bodies
                .get(*b)
                .and_then(|x| x.joint.as_ref());
            let vmax = j.map(|j| j.velocity).filter(|v| *v > 0.0).unwrap_or(2.0) * 1.5;
            let (lo, hi) = j.map(|j| (j.lower, j.upper)).unwrap_or((-3.0, 3.0));
            let target = m[slot].clamp(lo, hi);
            let Some(hnd) = robot.bodies.get(*b) else {
                continue;
            };
            let Some((mb, link_id)) = self
                .pw
                .multibody_joints
                .get_mut(MultibodyJointHandle(hnd.0))
            else {
                continue;
            };
            let Some(link) = mb.link_mut(link_id) else {
                continue;
            };
            let prismatic = !link.joint.data.locked_axes.contains(JointAxesMask::LIN_X);
            let coords = link.joint.coords();
            let q = if prismatic { coords[0] } else { coords[3] } as f64;
            let step = (target - q).clamp(-vmax * h, vmax * h);
            let axis = if prismatic {
                JointAxis::LinX
            } else {
                JointAxis::AngX
            };
            let jd = &mut link.joint.data;
            jd.set_motor(axis, (q + step) as f32, (step / h) as f32, k, d);
            jd.set_motor_max_force(axis, 1.0e4);
            jd.set_motor_model(axis, MotorModel::AccelerationBased);
        }
    }

    fn both_fingers_touch(&self) -> Option<usize> {
        let (robot, ep) = (self.robot.as_ref()?, self.episode.as_ref()?);
        let mut touched: [Option<usize>; 2] = [None, None];
        for (fi, fb) in self.finger_bodies.iter().enumerate() {
            for (fc, b, _) in robot.colliders.iter().filter(|c| c.1 == *fb) {
                let _ = b;
                for (oc, ob, ci) in &ep.object.colliders {
                    let is_handle = ep
                        .object
                        .model
                        .bodies
                        .get(*ob)
                        .and_then(|bd| bd.colliders.get(*ci))
                        .and_then(|c| ep.object.model.links.get(c.link))
                        .is_some_and(|l| l.name.starts_with("handle"));
                    if !is_handle {
                        continue;
                    }
                    if self
                        .pw
                        .narrow_phase
                        .contact_pair(*fc, *oc)
                        .is_some_and(|p| p.has_any_active_contact())
                    {
                        touched[fi] = Some(*ob);
                    }
                }
            }
        }
        match touched {
            [Some(a), Some(b)] if a == b => Some(a),
            _ => None,
        }
    }

    /// Grasp assist: a fixed joint hand <-> part while both fingers touch the same handle and
    /// the command squeezes (commanded width below the measured one), made once the fingers
    /// have stopped closing; released as soon as the command opens.
    fn update_grasp(&mut self) {
        let width = self.gripper_width();
        let squeezing = self.width_cmd + 0.002 < width;
        // The fingers have come to rest on the handle (closing slower than 1 cm/s): locking
        // while they still move would fight the finger motors through the joint.
        let settled = (width - self.last_width).abs() * self.cfg.physics_hz < 0.01;
        self.last_width = width;
        if let Some((p, d)) = self.contacts_back_after {
            let moved = self.hand_position().is_none_or(|h| (h - p).norm() >= d);
            if moved || squeezing {
                self.contacts_back_after = None;
                self.set_finger_object_contacts(true);
            }
        }
        if let Some(g) = self.grasp {
            if !squeezing {
                self.pw.remove_impulse_joint(g);
                self.grasp = None;
                // Contacts come back once the fingers have opened clear of the handle, so
                // the opening does not kick the part.
                if let Some(p) = self.hand_position() {
                    self.contacts_back_after = Some((p, 0.03));
                } else {
                    self.set_finger_object_contacts(true);
                }
                self.configure_robot_motors();
            }
            return;
        }
        if !(squeezing && settled) {
            return;
        }
        let Some(part_body) = self.both_fingers_touch() else {
            return;
        };
        let (Some(robot), Some(ep)) = (&self.robot, &self.episode) else {
            return;
        };
        let hb = robot.bodies[self.hand_body];
        let pb = ep.object.bodies[part_body];
        let (Some(hand), Some(part)) = (self.pw.bodies.get(hb), self.pw.bodies.get(pb)) else {
            return;
        };
        let (hand_pose, part_pose) = (from_pose(hand.position()), from_pose(part.position()));
        let revolute = ep
            .object
            .model
            .bodies
            .get(part_body)
            .and_then(|b| b.joint.as_ref())
            .is_some_and(|j| j.kind == JointKind::Revolute);
        // No contacts between the hand and the part it holds: a palm touching the door
        // panel would fight the joint (the fingers' contacts are off while it holds).
        let joint = match (revolute, self.tcp_pose()) {
            // A door: a ball joint at the TCP (the handle pivots between the fingers). A
            // fixed joint there couples the light wrist to the door's swing and runs away.
            (true, Some(tcp)) => {
                let at = tcp.translation.vector;
                let a1 = hand_pose.inverse() * Point3::from(at);
                let a2 = part_pose.inverse() * Point3::from(at);
                GenericJointBuilder::new(JointAxesMask::LOCKED_SPHERICAL_AXES)
                    .local_anchor1(vec3(&a1.coords))
                    .local_anchor2(vec3(&a2.coords))
                    .contacts_enabled(false)
                    .build()
            }
            _ => GenericJointBuilder::new(JointAxesMask::LOCKED_FIXED_AXES)
                .local_frame1(to_pose(&(hand_pose.inverse() * part_pose)))
                .local_frame2(Pose::IDENTITY)
                .contacts_enabled(false)
                .build(),
        };
        self.grasp = Some(self.pw.insert_impulse_joint(hb, pb, joint));
        // While the joint holds the part, the fingers' contacts with it would only fight the
        // joint (a stiff loop through the light fingers that can run away on door arcs).
        self.set_finger_object_contacts(false);
        // The fingers stay where they closed on the handle (no squeeze into it).
        self.grasp_width = width;
        self.configure_robot_motors();
    }

    fn hand_position(&self) -> Option<Vector3<f64>> {
        let r = self.robot.as_ref()?;
        Some(self.body_pose(r, self.hand_body)?.translation.vector)
    }

    fn set_finger_object_contacts(&mut self, on: bool) {
        let Some(robot) = &self.robot else { return };
        let filter = if on {
            GROUP_OBJECT | GROUP_TABLE
        } else {
            GROUP_TABLE
        };
        let groups = InteractionGroups::new(GROUP_ROBOT, filter, InteractionTestMode::And);
        for (h, b, _) in &robot.colliders {
            if self.finger_bodies.contains(b) {
                if let Some(c) = self.pw.colliders.get_mut(*h) {
                    c.set_collision_groups(groups);
                }
            }
        }
    }

    fn body_name(&self, h: RigidBodyHandle) -> String {
        let find = |a: &Articulation| {
            a.bodies
                .iter()
                .position(|x| *x == h)
                .and_then(|i| a.model.bodies.get(i))
                .map(|b| b.name.clone())
        };
        self.robot
            .as_ref()
            .and_then(find)
            .or_else(|| self.episode.as_ref().and_then(|e| find(&e.object)))
            .unwrap_or_else(|| "table".into())
    }

    fn check_health(&self) -> Result<(), TwinError> {
        for (h, b) in self.pw.bodies.iter() {
            let p = b.position();
            let ok = p.translation.is_finite()
                && p.rotation.is_finite()
                && b.linvel().is_finite()
                && b.angvel().is_finite();
            if !ok {
                return Err(TwinError::BlowUp(format!(
                    "non-finite state of {} at step {}",
                    self.body_name(h),
                    self.steps
                )));
            }
            if b.linvel().length() > 50.0
                || b.angvel().length() > 200.0
                || p.translation.length() > 20.0
            {
                return Err(TwinError::BlowUp(format!(
                    "{} runaway at step {} (|v| = {:.1} m/s)",
                    self.body_name(h),
                    self.steps,
                    b.linvel().length()
                )));
            }
        }
        for mb in self.pw.multibody_joints.multibodies() {
            let v = mb.generalized_velocity();
            if v.iter()
                .any(|x| !x.is_finite() || x.abs() as f64 > self.cfg.max_joint_speed)
            {
                let dof = v
                    .iter()
                    .map(|x| x.abs())
                    .enumerate()
                    .fold(
                        (0, 0.0f32),
                        |a, (i, x)| if x > a.1 || x.is_nan() { (i, x) } else { a },
                    );
                let root = mb.root().rigid_body_handle();
                return Err(TwinError::BlowUp(format!(
                    "joint runaway at step {} (max |qd| = {:.1}, dof {} of the multibody rooted at {})",
                    self.steps,
                    v.amax(),
                    dof.0,
                    self.body_name(root)
                )));
            }
        }
        // Interpenetration check every 10 steps (contact queries are not free).
        if self.steps % 10 == 0 {
            for pair in self.pw.narrow_phase.contact_pairs() {
                if let Some((_, c)) = pair.find_deepest_contact() {
                    if (c.dist as f64) < -self.cfg.max_penetration_m {
                        return Err(TwinError::BlowUp(format!(
                            "interpenetration {:.3} m at step {}",
                            -c.dist, self.steps
                        )));
                    }
                }
            }
        }
        Ok(())
    }

    fn joint_coord(&self, h: RigidBodyHandle) -> (f64, f64) {
        let Some((mb, id)) = self.pw.multibody_joints.get(MultibodyJointHandle(h.0)) else {
            return (0.0, 0.0);
        };
        let Some(link) = mb.link(id) else {
            return (0.0, 0.0);
        };
        let c = link.joint.coords();
        let q = if link.joint.data.locked_axes.contains(JointAxesMask::LIN_X) {
            c[3]
        } else {
            c[0]
        };
        let v = mb.joint_velocity(link).get(0).copied().unwrap_or(0.0);
        (q as f64, v as f64)
    }

    fn arm_q(&self) -> [f64; ARM_DOF] {
        let Some(r) = &self.robot else {
            return READY_POSE;
        };
        std::array::from_fn(|i| self.joint_coord(r.bodies[self.arm_bodies[i]]).0)
    }

    fn finger_q(&self) -> [f64; 2] {
        let Some(r) = &self.robot else {
            return [0.04; 2];
        };
        std::array::from_fn(|i| self.joint_coord(r.bodies[self.finger_bodies[i]]).0)
    }

    /// Measured distance between the fingers, metres.
    pub fn gripper_width(&self) -> f64 {
        let f = self.finger_q();
        f[0] + f[1]
    }

    /// Robot joints, franka_ros2 names: 7 arm joints then the two finger joints.
    pub fn robot_joint_state(&self) -> JointState {
        let p = &self.cfg.joint_prefix;
        let mut names: Vec<String> = (1..=ARM_DOF).map(|i| format!("{p}joint{i}")).collect();
        names.push(format!("{p}finger_joint1"));
        names.push(format!("{p}finger_joint2"));
        let mut position = vec![];
        let mut velocity = vec![];
        if let Some(r) = &self.robot {
            for b in self.arm_bodies.iter().chain(&self.finger_bodies) {
                let (q, v) = self.joint_coord(r.bodies[*b]);
                position.push(q);
                velocity.push(v);
            }
        }
        JointState {
            names,
            position,
            velocity,
        }
    }

    /// The object's drawer/door joints.
    pub fn object_joint_state(&self) -> JointState {
        let mut s = JointState {
            names: vec![],
            position: vec![],
            velocity: vec![],
        };
        if let Some(ep) = &self.episode {
            for (i, b) in ep.object.model.bodies.iter().enumerate() {
                if let Some(j) = &b.joint {
                    let (q, v) = self.joint_coord(ep.object.bodies[i]);
                    s.names.push(j.name.clone());
                    s.position.push(q);
                    s.velocity.push(v);
                }
            }
        }
        s
    }

    fn body_pose(&self, a: &Articulation, body: usize) -> Option<Isometry3<f64>> {
        a.bodies
            .get(body)
            .and_then(|h| self.pw.bodies.get(*h))
            .map(|b| from_pose(b.position()))
    }

    /// Every URDF link pose in `panda_link0`, robot links by name, object links prefixed
    /// `object_` (for /tf).
    pub fn link_poses(&self) -> Vec<(String, Isometry3<f64>)> {
        let mut out = vec![];
        if let Some(r) = &self.robot {
            for l in &r.model.links {
                if let Some(p) = self.body_pose(r, l.body) {
                    out.push((l.name.clone(), p * l.offset));
                }
            }
        }
        if let Some(ep) = &self.episode {
            for l in &ep.object.model.links {
                if let Some(p) = self.body_pose(&ep.object, l.body) {
                    out.push((format!("object_{}", l.name), p * l.offset));
                }
            }
        }
        out
    }

    /// TCP pose (`panda_hand_tcp`) in `panda_link0`.
    pub fn tcp_pose(&self) -> Option<Isometry3<f64>> {
        let r = self.robot.as_ref()?;
        let l = r
            .model
            .link(&format!("{}hand_tcp", self.cfg.joint_prefix))?;
        Some(self.body_pose(r, l.body)? * l.offset)
    }

    /// GAPart boxes of the object in their current pose.
    pub fn gapart_boxes(&self) -> Vec<PartBox> {
        let Some(ep) = &self.episode else {
            return vec![];
        };
        let mut out = vec![];
        for p in &ep.annotation.parts {
            let Some(l) = ep.object.model.link(&p.link) else {
                continue;
            };
            let Some(bp) = self.body_pose(&ep.object, l.body) else {
                continue;
            };
            let Ok(f) = PartFrame::from_corners(&p.bbox_link_m) else {
                continue;
            };
            let frame = f.transformed(&(bp * l.offset));
            out.push(PartBox {
                name: p.name.clone(),
                kind: p.kind,
                corners_base_m: frame.corners(),
                frame,
            });
        }
        out
    }

    /// Target part centre at reset (PartManip's point indicator).
    pub fn point_indicator(&self) -> Option<[f64; 3]> {
        self.episode.as_ref().map(|e| e.point_indicator)
    }

    pub fn object_pose(&self) -> Option<Isometry3<f64>> {
        self.episode.as_ref().map(|e| e.object_pose)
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

    /// Touching body pairs (names) and their deepest penetration, metres (diagnostics).
    pub fn active_contacts(&self) -> Vec<(String, String, f64)> {
        let mut out = vec![];
        for pair in self.pw.narrow_phase.contact_pairs() {
            if !pair.has_any_active_contact() {
                continue;
            }
            let body = |c: ColliderHandle| {
                self.pw
                    .colliders
                    .get(c)
                    .and_then(|c| c.parent())
                    .map(|h| self.body_name(h))
                    .unwrap_or_default()
            };
            let depth = pair
                .find_deepest_contact()
                .map(|(_, c)| -c.dist as f64)
                .unwrap_or(0.0);
            out.push((body(pair.collider1), body(pair.collider2), depth));
        }
        out
    }

    /// Fastest body speed (m/s) and fastest joint speed (generalized, m/s or rad/s).
    pub fn max_speeds(&self) -> (f64, f64) {
        let body = self
            .pw
            .bodies
            .iter()
            .map(|(_, b)| b.linvel().length() as f64)
            .fold(0.0, f64::max);
        let joint = self
            .pw
            .multibody_joints
            .multibodies()
            .flat_map(|m| {
                m.generalized_velocity()
                    .iter()
                    .map(|v| v.abs() as f64)
                    .collect::<Vec<_>>()
            })
            .fold(0.0, f64::max);
        (body, joint)
    }

    /// Whether the grasp assist currently holds a part.
    pub fn grasp_active(&self) -> bool {
        self.grasp.is_some()
    }

    /// Everything visible, as primitives in `panda_link0` with per-part colours.
    pub fn render_scene(&self) -> Vec<RenderPrimitive> {
        let mut out = vec![RenderPrimitive {
            pose: Isometry3::translation(TABLE_CENTRE_M[0], TABLE_CENTRE_M[1], TABLE_CENTRE_M[2]),
            shape: Shape::Box {
                half_m: Vector3::from(TABLE_HALF_M),
            },
            color: [122, 96, 70],
        }];
        if let Some((pose, half)) = self.episode.as_ref().and_then(|e| e.plinth) {
            out.push(RenderPrimitive {
                pose,
                shape: Shape::Box { half_m: half },
                color: [140, 140, 145],
            });
        }
        let mut add = |a: &Articulation, color: &dyn Fn(&str) -> [u8; 3]| {
            for (bi, b) in a.model.bodies.iter().enumerate() {
                let Some(bp) = self.body_pose(a, bi) else {
                    continue;
                };
                for c in &b.colliders {
                    let name = a
                        .model
                        .links
                        .get(c.link)
                        .map(|l| l.name.as_str())
                        .unwrap_or("");
                    out.push(RenderPrimitive {
                        pose: bp * c.pose,
                        shape: c.shape,
                        color: color(name),
                    });
                }
            }
        };
        if let Some(r) = &self.robot {
            add(r, &|n: &str| {
                if n.contains("finger") || n.contains("hand") {
                    [70, 70, 75]
                } else {
                    [236, 236, 236]
                }
            });
        }
        if let Some(ep) = &self.episode {
            add(&ep.object, &|n: &str| {
                if n.starts_with("handle") {
                    [230, 190, 40]
                } else if n.starts_with("drawer") {
                    [70, 130, 200]
                } else if n.starts_with("door") {
                    [80, 170, 110]
                } else {
                    [190, 180, 165]
                }
            });
        }
        out
    }

    /// Render each camera (threads split each image's rows).
    pub fn render_cameras(
        &self,
        cams: &[CameraConfig],
        threads: usize,
    ) -> Result<Vec<RgbdFrame>, TwinError> {
        let scene = self.render_scene();
        cams.iter()
            .enumerate()
            .map(|(i, c)| {
                render(
                    c,
                    &scene,
                    threads,
                    self.steps.wrapping_mul(31).wrapping_add(i as u64),
                )
            })
            .collect()
    }

    /// A digest of the full dynamic state (body poses and velocities, bit-exact), for
    /// determinism checks.
    pub fn state_digest(&self) -> u64 {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        let mut eat = |x: f32| {
            for b in x.to_bits().to_le_bytes() {
                h ^= b as u64;
                h = h.wrapping_mul(0x100_0000_01b3);
            }
        };
        for (_, b) in self.pw.bodies.iter() {
            let p = b.position();
            for x in [
                p.translation.x,
                p.translation.y,
                p.translation.z,
                p.rotation.x,
                p.rotation.y,
                p.rotation.z,
                p.rotation.w,
            ] {
                eat(x);
            }
            let (v, w) = (b.linvel(), b.angvel());
            for x in [v.x, v.y, v.z, w.x, w.y, w.z] {
                eat(x);
            }
        }
        h
    }
}

pub fn default_robot_urdf() -> PathBuf {
    twinloop_common::repo_root().join("assets/panda/panda.urdf")
}
