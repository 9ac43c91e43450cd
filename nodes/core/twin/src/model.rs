//! URDF -> rigid-body model: links joined by fixed joints are merged into one body, every
//! revolute/prismatic joint becomes a body of its own. Only primitive collision shapes are
//! used (box, cylinder, sphere, capsule); mesh collisions are counted and skipped.

use crate::shapes::Shape;
use crate::TwinError;
use nalgebra::{Isometry3, Matrix3, Translation3, Unit, UnitQuaternion, Vector3};
use std::collections::HashMap;
use twinloop_robot::UrdfModel;

pub use twinloop_robot::JointKind;

#[derive(Clone, Debug)]
pub struct ModelJoint {
    pub name: String,
    pub kind: JointKind,
    /// Joint frame at q = 0 in the parent body frame.
    pub frame_in_parent: Isometry3<f64>,
    /// Unit axis in the joint frame.
    pub axis: Unit<Vector3<f64>>,
    pub lower: f64,
    pub upper: f64,
    pub effort: f64,
    pub velocity: f64,
    pub damping: f64,
}

impl ModelJoint {
    /// Child body pose in the parent body frame at joint position `q`.
    pub fn child_in_parent(&self, q: f64) -> Isometry3<f64> {
        let motion = match self.kind {
            JointKind::Revolute => Isometry3::from_parts(
                Translation3::identity(),
                UnitQuaternion::from_axis_angle(&self.axis, q),
            ),
            JointKind::Prismatic => Isometry3::from_parts(
                Translation3::from(self.axis.into_inner() * q),
                UnitQuaternion::identity(),
            ),
        };
        self.frame_in_parent * motion
    }
}

#[derive(Clone, Debug)]
pub struct ModelCollider {
    /// Pose in the body frame.
    pub pose: Isometry3<f64>,
    pub shape: Shape,
    /// Index into [`Model::links`] of the URDF link this shape came from.
    pub link: usize,
}

#[derive(Clone, Debug)]
pub struct Body {
    pub name: String,
    pub parent: Option<usize>,
    pub joint: Option<ModelJoint>,
    pub colliders: Vec<ModelCollider>,
    pub mass_kg: f64,
    /// Centre of mass in the body frame.
    pub com_m: Vector3<f64>,
    /// Inertia about the centre of mass, body axes.
    pub inertia: Matrix3<f64>,
}

/// Every URDF link, located on the body it was merged into.
#[derive(Clone, Debug)]
pub struct LinkFrame {
    pub name: String,
    pub body: usize,
    pub offset: Isometry3<f64>,
}

#[derive(Clone, Debug)]
pub struct Model {
    pub name: String,
    /// Bodies in topological order (parents before children); body 0 is the root.
    pub bodies: Vec<Body>,
    pub links: Vec<LinkFrame>,
    pub skipped_meshes: usize,
}

type Inertial = (f64, Vector3<f64>, Matrix3<f64>);

fn pose_of(p: &urdf_rs::Pose) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(p.xyz[0], p.xyz[1], p.xyz[2]),
        UnitQuaternion::from_euler_angles(p.rpy[0], p.rpy[1], p.rpy[2]),
    )
}

fn finite_pose(p: &Isometry3<f64>) -> bool {
    p.translation.vector.iter().all(|x| x.is_finite())
        && p.rotation.coords.iter().all(|x| x.is_finite())
}

impl Model {
    pub fn from_urdf_str(text: &str) -> Result<Model, TwinError> {
        Model::from_urdf(&UrdfModel::from_str(text, &[])?.robot)
    }

    pub fn from_urdf(robot: &urdf_rs::Robot) -> Result<Model, TwinError> {
        let link_index: HashMap<&str, usize> = robot
            .links
            .iter()
            .enumerate()
            .map(|(i, l)| (l.name.as_str(), i))
            .collect();
        let mut child_joints: HashMap<usize, Vec<&urdf_rs::Joint>> = HashMap::new();
        let mut is_child = vec![false; robot.links.len()];
        for j in &robot.joints {
            let p = *link_index.get(j.parent.link.as_str()).ok_or_else(|| {
                TwinError::Urdf(format!(
                    "joint {}: unknown parent {}",
                    j.name, j.parent.link
                ))
            })?;
            let c = *link_index.get(j.child.link.as_str()).ok_or_else(|| {
                TwinError::Urdf(format!("joint {}: unknown child {}", j.name, j.child.link))
            })?;
            if is_child[c] {
                return Err(TwinError::Urdf(format!(
                    "link {} has two parents",
                    j.child.link
                )));
            }
            is_child[c] = true;
            child_joints.entry(p).or_default().push(j);
        }
        let roots: Vec<usize> = (0..robot.links.len()).filter(|i| !is_child[*i]).collect();
        let [root] = roots[..] else {
            return Err(TwinError::Urdf(format!(
                "expected one root link, found {}",
                roots.len()
            )));
        };

        let mut model = Model {
            name: robot.name.clone(),
            bodies: vec![],
            links: vec![],
            skipped_meshes: 0,
        };
        // Per body, each merged link's mass, centre of mass and inertia about it (body axes):
        // combined after the walk.
        let mut inertials: Vec<Vec<Inertial>> = vec![];
        // (urdf link index, body, offset of link in body)
        let mut stack = vec![(
            root,
            None::<(usize, &urdf_rs::Joint)>,
            Isometry3::identity(),
        )];
        while let Some((li, via, offset)) = stack.pop() {
            let link = &robot.links[li];
            let body = match via {
                None => {
                    model.bodies.push(Body::empty(&link.name, None, None));
                    inertials.push(vec![]);
                    model.bodies.len() - 1
                }
                Some((parent_body, j)) => match j.joint_type {
                    urdf_rs::JointType::Fixed => parent_body,
                    urdf_rs::JointType::Revolute
                    | urdf_rs::JointType::Continuous
                    | urdf_rs::JointType::Prismatic => {
                        let parent_link_offset = model
                            .links
                            .iter()
                            .find(|l| l.name == j.parent.link)
                            .map(|l| l.offset)
                            .unwrap_or_default();
                        let axis = Vector3::new(j.axis.xyz[0], j.axis.xyz[1], j.axis.xyz[2]);
                        let axis = Unit::try_new(axis, 1e-9).ok_or_else(|| {
                            TwinError::Urdf(format!("joint {}: zero axis", j.name))
                        })?;
                        let (lower, upper) =
                            if matches!(j.joint_type, urdf_rs::JointType::Continuous) {
                                (f64::NEG_INFINITY, f64::INFINITY)
                            } else {
                                (j.limit.lower, j.limit.upper)
                            };
                        let kind = if matches!(j.joint_type, urdf_rs::JointType::Prismatic) {
                            JointKind::Prismatic
                        } else {
                            JointKind::Revolute
                        };
                        let frame_in_parent = parent_link_offset * pose_of(&j.origin);
                        if !finite_pose(&frame_in_parent)
                            || lower.is_nan()
                            || upper.is_nan()
                            || lower > upper
                        {
                            return Err(TwinError::Urdf(format!(
                                "joint {}: bad origin or limits",
                                j.name
                            )));
                        }
                        let joint = ModelJoint {
                            name: j.name.clone(),
                            kind,
                            frame_in_parent,
                            axis,
                            lower,
                            upper,
                            effort: j.limit.effort,
                            velocity: j.limit.velocity,
                            damping: j.dynamics.as_ref().map(|d| d.damping).unwrap_or(0.0),
                        };
                        model
                            .bodies
                            .push(Body::empty(&link.name, Some(parent_body), Some(joint)));
                        inertials.push(vec![]);
                        model.bodies.len() - 1
                    }
                    _ => {
                        return Err(TwinError::Urdf(format!(
                            "joint {}: unsupported type",
                            j.name
                        )))
                    }
                },
            };
            let link_idx = model.links.len();
            model.links.push(LinkFrame {
                name: link.name.clone(),
                body,
                offset,
            });
            for c in &link.collision {
                let pose = offset * pose_of(&c.origin);
                let shape = match &c.geometry {
                    urdf_rs::Geometry::Box { size } => Shape::Box {
                        half_m: Vector3::new(size[0], size[1], size[2]) / 2.0,
                    },
                    urdf_rs::Geometry::Sphere { radius } => Shape::Sphere { radius_m: *radius },
                    urdf_rs::Geometry::Cylinder { radius, length } => Shape::Cylinder {
                        radius_m: *radius,
                        half_len_m: length / 2.0,
                    },
                    urdf_rs::Geometry::Capsule { radius, length } => Shape::Capsule {
                        radius_m: *radius,
                        half_len_m: length / 2.0,
                    },
                    urdf_rs::Geometry::Mesh { .. } => {
                        model.skipped_meshes += 1;
                        continue;
                    }
                };
                if !shape.is_valid() || !finite_pose(&pose) {
                    return Err(TwinError::Urdf(format!(
                        "link {}: bad collision shape",
                        link.name
                    )));
                }
                model.bodies[body].colliders.push(ModelCollider {
                    pose,
                    shape,
                    link: link_idx,
                });
            }
            let m = link.inertial.mass.value;
            if m.is_finite() && m > 0.0 {
                let io = offset * pose_of(&link.inertial.origin);
                let i = &link.inertial.inertia;
                let local = Matrix3::new(
                    i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
                );
                let r = io.rotation.to_rotation_matrix();
                inertials[body].push((m, io.translation.vector, r * local * r.transpose()));
            }
            // Children in reverse so the stack pops them in file order.
            for j in child_joints
                .get(&li)
                .map(|v| v.as_slice())
                .unwrap_or(&[])
                .iter()
                .rev()
            {
                let c = link_index[j.child.link.as_str()];
                if matches!(j.joint_type, urdf_rs::JointType::Fixed) {
                    stack.push((c, Some((body, j)), offset * pose_of(&j.origin)));
                } else {
                    stack.push((c, Some((body, j)), Isometry3::identity()));
                }
            }
        }
        for (b, parts) in model.bodies.iter_mut().zip(inertials) {
            let mass: f64 = parts.iter().map(|p| p.0).sum();
            if mass > 0.0 {
                let com = parts.iter().map(|p| p.1 * p.0).sum::<Vector3<f64>>() / mass;
                let mut inertia = Matrix3::zeros();
                for (m, c, i) in parts {
                    let r = c - com;
                    inertia += i + (Matrix3::identity() * r.norm_squared() - r * r.transpose()) * m;
                }
                b.mass_kg = mass;
                b.com_m = com;
                b.inertia = inertia;
            }
        }
        Ok(model)
    }

    pub fn body_index(&self, name: &str) -> Option<usize> {
        self.bodies.iter().position(|b| b.name == name)
    }

    pub fn link(&self, name: &str) -> Option<&LinkFrame> {
        self.links.iter().find(|l| l.name == name)
    }

    /// Name of the URDF link a collider came from.
    pub fn link_name(&self, collider: &ModelCollider) -> &str {
        self.links
            .get(collider.link)
            .map(|l| l.name.as_str())
            .unwrap_or("")
    }

    pub fn joint_body(&self, joint_name: &str) -> Option<usize> {
        self.bodies
            .iter()
            .position(|b| b.joint.as_ref().is_some_and(|j| j.name == joint_name))
    }

    /// Body poses for joint positions `q` (one per body; the root's entry is ignored).
    pub fn body_poses(&self, base: &Isometry3<f64>, q: &[f64]) -> Vec<Isometry3<f64>> {
        let mut out: Vec<Isometry3<f64>> = Vec::with_capacity(self.bodies.len());
        for (i, b) in self.bodies.iter().enumerate() {
            let pose = match (b.parent, &b.joint) {
                (Some(p), Some(j)) => out[p] * j.child_in_parent(q.get(i).copied().unwrap_or(0.0)),
                _ => *base,
            };
            out.push(pose);
        }
        out
    }
}

impl Body {
    fn empty(name: &str, parent: Option<usize>, joint: Option<ModelJoint>) -> Body {
        Body {
            name: name.into(),
            parent,
            joint,
            colliders: vec![],
            mass_kg: 0.0,
            com_m: Vector3::zeros(),
            inertia: Matrix3::zeros(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::{generate, PartKind, Split};

    #[test]
    fn cabinet_bodies_and_handle_merge() {
        let obj = generate(Split::Train, 0, 3);
        let m = Model::from_urdf_str(&obj.urdf).unwrap();
        let movable = obj
            .annotation
            .parts
            .iter()
            .filter(|p| p.kind != PartKind::Handle)
            .count();
        assert_eq!(m.bodies.len(), 1 + movable);
        for p in obj
            .annotation
            .parts
            .iter()
            .filter(|p| p.kind == PartKind::Handle)
        {
            let lf = m.link(&p.link).unwrap();
            assert!(
                m.bodies[lf.body].joint.is_some(),
                "handle merged into its moving part"
            );
        }
        assert!(m.bodies.iter().all(|b| b.mass_kg > 0.0));
    }

    #[test]
    fn rejects_bad_input() {
        assert!(Model::from_urdf_str("not xml").is_err());
        let two_roots = r#"<robot name="r"><link name="a"/><link name="b"/></robot>"#;
        assert!(Model::from_urdf_str(two_roots).is_err());
    }
}
