//! The physics world of an episode: table, plinth, the robot and the object as rapier bodies,
//! and the primitives the cameras render.

use super::World;
use crate::camera::{render, CameraConfig, RenderPrimitive, RgbdFrame};
use crate::model::{JointKind, Model};
use crate::shapes::Shape;
use crate::TwinError;
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use rapier3d::prelude::*;

/// A model instantiated in rapier.
pub(super) struct Articulation {
    pub(super) model: Model,
    pub(super) bodies: Vec<RigidBodyHandle>,
    /// One per model collider: (handle, body index, collider index in body).
    pub(super) colliders: Vec<(ColliderHandle, usize, usize)>,
}

pub(super) fn to_pose(p: &Isometry3<f64>) -> Pose {
    let t = p.translation.vector;
    let q = p.rotation.coords;
    Pose::from_parts(
        Vector::new(t.x as f32, t.y as f32, t.z as f32),
        Rotation::from_xyzw(q.x as f32, q.y as f32, q.z as f32, q.w as f32),
    )
}

pub(super) fn from_pose(p: &Pose) -> Isometry3<f64> {
    let t = p.translation;
    let r = p.rotation;
    Isometry3::from_parts(
        Translation3::new(t.x as f64, t.y as f64, t.z as f64),
        UnitQuaternion::new_normalize(nalgebra::Quaternion::new(
            r.w as f64, r.x as f64, r.y as f64, r.z as f64,
        )),
    )
}

pub(super) fn vec3(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x as f32, v.y as f32, v.z as f32)
}

/// Handle links of the generated objects are named `handle_<i>`.
pub(super) fn is_handle(link: &str) -> bool {
    link.starts_with("handle")
}

pub(super) const GROUP_ROBOT: Group = Group::GROUP_1;
pub(super) const GROUP_OBJECT: Group = Group::GROUP_2;
pub(super) const GROUP_TABLE: Group = Group::GROUP_3;

/// Table top at z = 0 under the robot and the object.
const TABLE_HALF_M: [f64; 3] = [1.0, 1.0, 0.05];
const TABLE_CENTRE_M: [f64; 3] = [0.5, 0.0, -0.05];

/// The plinth under a lifted object: centre and half extents in `panda_link0`.
pub(super) type Plinth = (Isometry3<f64>, Vector3<f64>);

/// A rapier collider of `shape` at `pose` in its body (rapier cylinders and capsules run along
/// y, URDF ones along z).
fn collider(shape: &Shape, pose: &Isometry3<f64>) -> ColliderBuilder {
    let (builder, local) = match *shape {
        Shape::Box { half_m } => (
            ColliderBuilder::cuboid(half_m.x as f32, half_m.y as f32, half_m.z as f32),
            *pose,
        ),
        Shape::Sphere { radius_m } => (ColliderBuilder::ball(radius_m as f32), *pose),
        Shape::Cylinder {
            radius_m,
            half_len_m,
        } => (
            ColliderBuilder::cylinder(half_len_m as f32, radius_m as f32),
            z_to_y(pose),
        ),
        Shape::Capsule {
            radius_m,
            half_len_m,
        } => (
            ColliderBuilder::capsule_y(half_len_m as f32, radius_m as f32),
            z_to_y(pose),
        ),
    };
    builder.position(to_pose(&local))
}

fn z_to_y(pose: &Isometry3<f64>) -> Isometry3<f64> {
    pose * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2)
}

impl World {
    /// A fresh physics world (so episodes are independent and replayable): the table, the
    /// plinth if any, the robot at the ready pose with the gripper
    /// open, and `object` at `pose` with joint positions `q`, returned.
    pub(super) fn build_scene(
        &mut self,
        object: &Model,
        pose: &Isometry3<f64>,
        q: &[f64],
        plinth: Option<Plinth>,
    ) -> Result<Articulation, TwinError> {
        self.pw = PhysicsWorld::new();
        self.pw.gravity = Vector::new(0.0, 0.0, -9.81);
        self.pw.integration_parameters.dt = (1.0 / self.cfg.physics_hz) as f32;
        self.insert_fixed_box(Vector3::from(TABLE_CENTRE_M), Vector3::from(TABLE_HALF_M));
        if let Some((pose, half)) = plinth {
            self.insert_fixed_box(pose.translation.vector, half);
        }
        let mut robot_q = vec![0.0; self.robot_model.bodies.len()];
        for (k, b) in self.arm_bodies.iter().enumerate() {
            robot_q[*b] = super::READY_POSE[k];
        }
        for b in self.finger_bodies {
            robot_q[b] = super::MAX_GRIPPER_WIDTH_M / 2.0;
        }
        let robot_model = self.robot_model.clone();
        let robot = self.instantiate(&robot_model, &Isometry3::identity(), &robot_q, true)?;
        let object = self.instantiate(object, pose, q, false)?;
        self.robot = Some(robot);
        Ok(object)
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
                let friction = if is_finger {
                    self.cfg.finger_friction
                } else if !is_robot && is_handle(model.link_name(c)) {
                    self.cfg.handle_friction
                } else {
                    0.5
                };
                let ch = self.pw.insert_collider(
                    collider(&c.shape, &c.pose)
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
                    out.push(RenderPrimitive {
                        pose: bp * c.pose,
                        shape: c.shape,
                        color: color(a.model.link_name(c)),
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
                if is_handle(n) {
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
}
