//! Self- and environment-collision checks with parry3d on the URDF's collision elements:
//! primitives as given, meshes as their convex hulls ([`crate::geometry`]). Pairs that are
//! adjacent in the kinematic tree, siblings (the fingers) or already touching in a reference pose
//! (the ready pose) are allowed; the environment is a list of boxes from config.

use crate::geometry::{bounding_sphere, CollisionShape, GeometryError, MeshError};
use crate::model::{Chain, JointKind, ModelError, UrdfModel};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use parry3d::math::{Pose, Rot3, Vector};
use parry3d::shape::SharedShape;
use serde::{Deserialize, Serialize};
use std::collections::{BTreeSet, HashMap};
use thiserror::Error;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvBox {
    pub name: String,
    /// Box center in the base frame.
    pub center_m: [f64; 3],
    pub size_m: [f64; 3],
    /// Orientation as URDF roll-pitch-yaw.
    #[serde(default)]
    pub rpy_rad: [f64; 3],
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CollisionConfig {
    /// Obstacles (the table, boxes), in the base frame.
    pub boxes: Vec<EnvBox>,
    /// Shapes closer than this count as colliding.
    pub padding_m: f64,
    /// Links never checked against the environment (the base stands on the table).
    pub env_exempt_links: Vec<String>,
    /// More link pairs to ignore.
    pub allowed_pairs: Vec<[String; 2]>,
    /// Joint values for movable joints off the chain (the fingers), by joint name; others sit
    /// at their lower limit (or 0 when inside the limits).
    pub off_chain_joint_values: HashMap<String, f64>,
    /// Leave out collision meshes that cannot be loaded (listed in
    /// [`CollisionModel::skipped_meshes`]) instead of refusing the URDF. Those links are then
    /// not checked, or checked only by their other elements.
    pub allow_missing_meshes: bool,
}

impl Default for CollisionConfig {
    fn default() -> Self {
        Self {
            boxes: Vec::new(),
            padding_m: 0.0,
            env_exempt_links: vec!["panda_link0".into()],
            allowed_pairs: Vec::new(),
            off_chain_joint_values: HashMap::new(),
            allow_missing_meshes: false,
        }
    }
}

#[derive(Debug, Error, PartialEq)]
pub enum CollisionError {
    #[error(transparent)]
    Model(#[from] ModelError),
    #[error("collision config: {0}")]
    Config(String),
    #[error(transparent)]
    Geometry(#[from] GeometryError),
}

/// The first colliding pair found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Contact {
    pub a: String,
    pub b: String,
}

struct Piece {
    /// Pose in the link frame.
    local: Pose,
    shape: SharedShape,
    /// Bounding sphere in the link frame (cheap cull before the exact test).
    center: Vector3<f64>,
    radius: f64,
}

struct Body {
    name: String,
    /// Index into the chain's links, and the fixed offset from that link.
    chain_link: usize,
    offset: Isometry3<f64>,
    pieces: Vec<Piece>,
}

pub struct CollisionModel {
    chain: Chain,
    bodies: Vec<Body>,
    /// Body index pairs (i < j) that are checked.
    pairs: Vec<(usize, usize)>,
    env: Vec<(String, Pose, SharedShape, Vector3<f64>, f64)>,
    env_checked: Vec<bool>,
    padding: f64,
    /// Mesh collision elements left out under `allow_missing_meshes`, with why.
    pub skipped_meshes: Vec<MeshError>,
}

fn to_pose(iso: &Isometry3<f64>) -> Pose {
    let t = iso.translation.vector;
    let r = iso.rotation.coords;
    Pose::from_parts(
        Vector::new(t.x as f32, t.y as f32, t.z as f32),
        Rot3::from_xyzw(r.x as f32, r.y as f32, r.z as f32, r.w as f32),
    )
}

fn piece(origin: Isometry3<f64>, shape: &CollisionShape) -> Piece {
    let (center, radius) = bounding_sphere(shape);
    let (s, local) = match shape {
        CollisionShape::Box {
            half_extents: [x, y, z],
        } => (SharedShape::cuboid(*x as f32, *y as f32, *z as f32), origin),
        CollisionShape::Sphere { radius } => (SharedShape::ball(*radius as f32), origin),
        CollisionShape::Cylinder { radius, length } => {
            // parry's cylinder runs along y, URDF's along z.
            let to_z = Isometry3::rotation(Vector3::x() * std::f64::consts::FRAC_PI_2);
            let s = SharedShape::cylinder(*length as f32 / 2.0, *radius as f32);
            (s, origin * to_z)
        }
        CollisionShape::Capsule { radius, length } => (
            SharedShape::capsule_z(*length as f32 / 2.0, *radius as f32),
            origin,
        ),
        CollisionShape::Hull(h) => (SharedShape::new(h.poly.clone()), origin),
    };
    Piece {
        local: to_pose(&local),
        shape: s,
        center: (origin * nalgebra::Point3::from(center)).coords,
        radius,
    }
}

impl CollisionModel {
    /// Builds the model for `chain` (and the links hanging off it, such as the fingers) and
    /// allows every pair that already touches at `reference_q`.
    pub fn new(
        model: &UrdfModel,
        chain: &Chain,
        cfg: &CollisionConfig,
        reference_q: &[f64],
    ) -> Result<Self, CollisionError> {
        if !(cfg.padding_m.is_finite() && cfg.padding_m >= 0.0) {
            return Err(CollisionError::Config(
                "padding_m must be finite and >= 0".into(),
            ));
        }
        // Off-chain joints (the fingers) at their configured value, else their lower limit (or
        // 0 when inside the limits).
        let off_chain = |j: &urdf_rs::Joint| -> Result<Option<Isometry3<f64>>, CollisionError> {
            let kind = match j.joint_type {
                urdf_rs::JointType::Fixed => return Ok(Some(Isometry3::identity())),
                urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => {
                    JointKind::Revolute
                }
                urdf_rs::JointType::Prismatic => JointKind::Prismatic,
                _ => return Ok(None),
            };
            let v = cfg.off_chain_joint_values.get(&j.name).copied().unwrap_or(
                if j.limit.lower > 0.0 {
                    j.limit.lower
                } else {
                    0.0_f64.min(j.limit.upper)
                },
            );
            let axis = Vector3::from(j.axis.xyz.0);
            let n = axis.norm();
            if !(v.is_finite() && n > 1e-12) {
                return Err(CollisionError::Config(format!(
                    "joint {}: bad value or axis",
                    j.name
                )));
            }
            Ok(Some(match kind {
                JointKind::Prismatic => Isometry3::from_parts(
                    Translation3::from(axis / n * v),
                    UnitQuaternion::identity(),
                ),
                JointKind::Revolute => Isometry3::rotation(axis / n * v),
            }))
        };
        let mut bodies = Vec::new();
        let mut skipped = Vec::new();
        for a in model.attach_to_chain(chain, off_chain)? {
            let (shapes, missing) = model.collision_shapes(a.link, cfg.allow_missing_meshes)?;
            skipped.extend(missing);
            if !shapes.is_empty() {
                bodies.push(Body {
                    name: a.link.name.clone(),
                    chain_link: a.chain_link,
                    offset: a.offset,
                    pieces: shapes.iter().map(|(o, s)| piece(*o, s)).collect(),
                });
            }
        }
        // Parent link of each link in the URDF tree (for adjacency).
        let parent_of: HashMap<String, String> = model
            .robot
            .links
            .iter()
            .filter_map(|l| {
                Some((
                    l.name.clone(),
                    model.parent_joint(&l.name)?.parent.link.clone(),
                ))
            })
            .collect();
        // Nearest ancestor that has collision geometry: links without shapes (flange, TCP) are
        // see-through for adjacency.
        let with_geom: BTreeSet<&str> = bodies.iter().map(|b| b.name.as_str()).collect();
        let geom_parent = |name: &str| -> Option<String> {
            let mut cur = parent_of.get(name)?;
            for _ in 0..=parent_of.len() {
                if with_geom.contains(cur.as_str()) {
                    return Some(cur.clone());
                }
                cur = parent_of.get(cur)?;
            }
            None
        };
        let mut allowed: BTreeSet<(String, String)> = BTreeSet::new();
        let mut allow = |a: &str, b: &str| {
            let (a, b) = if a < b { (a, b) } else { (b, a) };
            allowed.insert((a.to_string(), b.to_string()));
        };
        let gp: Vec<Option<String>> = bodies.iter().map(|b| geom_parent(&b.name)).collect();
        for (i, b) in bodies.iter().enumerate() {
            if let Some(p) = &gp[i] {
                allow(&b.name, p);
            }
            for (j, c) in bodies.iter().enumerate().skip(i + 1) {
                if gp[i].is_some() && gp[i] == gp[j] {
                    allow(&b.name, &c.name);
                }
            }
        }
        for [a, b] in &cfg.allowed_pairs {
            allow(a, b);
        }
        let mut env = Vec::new();
        for b in &cfg.boxes {
            let ok = b.center_m.iter().chain(&b.rpy_rad).all(|v| v.is_finite())
                && b.size_m.iter().all(|v| v.is_finite() && *v > 0.0);
            if !ok {
                return Err(CollisionError::Config(format!(
                    "box {}: bad numbers",
                    b.name
                )));
            }
            let [x, y, z] = b.size_m;
            let [r, p, yw] = b.rpy_rad;
            let iso = Isometry3::from_parts(
                Translation3::from(Vector3::from(b.center_m)),
                UnitQuaternion::from_euler_angles(r, p, yw),
            );
            env.push((
                b.name.clone(),
                to_pose(&iso),
                SharedShape::cuboid(x as f32 / 2.0, y as f32 / 2.0, z as f32 / 2.0),
                iso.translation.vector,
                0.5 * (x * x + y * y + z * z).sqrt(),
            ));
        }
        let env_checked = bodies
            .iter()
            .map(|b| !cfg.env_exempt_links.contains(&b.name))
            .collect();
        let mut me = Self {
            chain: chain.clone(),
            pairs: Vec::new(),
            bodies,
            env,
            env_checked,
            padding: cfg.padding_m,
            skipped_meshes: skipped,
        };
        let names = |i: usize, j: usize, m: &Self| {
            let (a, b) = (&m.bodies[i].name, &m.bodies[j].name);
            if a < b {
                (a.clone(), b.clone())
            } else {
                (b.clone(), a.clone())
            }
        };
        let n = me.bodies.len();
        me.pairs = (0..n)
            .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
            .filter(|&(i, j)| !allowed.contains(&names(i, j, &me)))
            .collect();
        // Pairs touching in the reference pose are part of the design, not collisions.
        let poses = me.body_poses(reference_q)?;
        let touching: Vec<(usize, usize)> = me
            .pairs
            .iter()
            .copied()
            .filter(|&(i, j)| me.bodies_touch(i, j, &poses))
            .collect();
        me.pairs.retain(|p| !touching.contains(p));
        Ok(me)
    }

    /// Body pairs that are checked, by link name.
    pub fn checked_pairs(&self) -> Vec<(String, String)> {
        self.pairs
            .iter()
            .map(|&(i, j)| (self.bodies[i].name.clone(), self.bodies[j].name.clone()))
            .collect()
    }

    pub fn body_names(&self) -> Vec<String> {
        self.bodies.iter().map(|b| b.name.clone()).collect()
    }

    fn body_poses(&self, q: &[f64]) -> Result<Vec<Isometry3<f64>>, ModelError> {
        let links = self.chain.fk_links_vec(q)?;
        Ok(self
            .bodies
            .iter()
            .map(|b| links.get(b.chain_link).copied().unwrap_or_default() * b.offset)
            .collect())
    }

    fn pieces_touch(
        &self,
        pa: &Isometry3<f64>,
        a: &Piece,
        pb_center: Vector3<f64>,
        pb_radius: f64,
        pb_pose: &Pose,
        b: &SharedShape,
    ) -> bool {
        let ca = pa * nalgebra::Point3::from(a.center);
        if (ca.coords - pb_center).norm() > a.radius + pb_radius + self.padding {
            return false;
        }
        let pose_a = to_pose(pa) * a.local;
        match parry3d::query::distance(&pose_a, a.shape.as_ref(), pb_pose, b.as_ref()) {
            Ok(d) => (d.distance as f64) <= self.padding,
            // An unsupported pair cannot be proven free: count it as touching.
            Err(_) => true,
        }
    }

    fn bodies_touch(&self, i: usize, j: usize, poses: &[Isometry3<f64>]) -> bool {
        let (bi, bj) = (&self.bodies[i], &self.bodies[j]);
        bj.pieces.iter().any(|pj| {
            let c = poses[j] * nalgebra::Point3::from(pj.center);
            let pose_j = to_pose(&poses[j]) * pj.local;
            bi.pieces
                .iter()
                .any(|pi| self.pieces_touch(&poses[i], pi, c.coords, pj.radius, &pose_j, &pj.shape))
        })
    }

    /// The first colliding pair at configuration `q` (self or environment), or `None`.
    pub fn check(&self, q: &[f64]) -> Result<Option<Contact>, ModelError> {
        let poses = self.body_poses(q)?;
        for &(i, j) in &self.pairs {
            if self.bodies_touch(i, j, &poses) {
                return Ok(Some(Contact {
                    a: self.bodies[i].name.clone(),
                    b: self.bodies[j].name.clone(),
                }));
            }
        }
        for (i, b) in self.bodies.iter().enumerate() {
            if !self.env_checked[i] {
                continue;
            }
            for (name, pose, shape, center, radius) in &self.env {
                let hit = b
                    .pieces
                    .iter()
                    .any(|p| self.pieces_touch(&poses[i], p, *center, *radius, pose, shape));
                if hit {
                    return Ok(Some(Contact {
                        a: b.name.clone(),
                        b: name.clone(),
                    }));
                }
            }
        }
        Ok(None)
    }

    /// True when `q` is valid and collision-free (a waypoint check; errors count as not free).
    pub fn is_free(&self, q: &[f64]) -> bool {
        matches!(self.check(q), Ok(None))
    }

    /// Checks the straight joint-space segment `from -> to` at steps of at most `max_step_rad`;
    /// returns the first colliding waypoint.
    pub fn check_segment(
        &self,
        from: &[f64],
        to: &[f64],
        max_step_rad: f64,
    ) -> Result<Option<(Vec<f64>, Contact)>, ModelError> {
        if from.len() != to.len() {
            return Err(ModelError::WrongDof {
                expected: from.len(),
                got: to.len(),
            });
        }
        let span = from
            .iter()
            .zip(to)
            .map(|(a, b)| (b - a).abs())
            .fold(0.0, f64::max);
        let steps = if max_step_rad > 0.0 && span.is_finite() {
            ((span / max_step_rad).ceil() as usize).clamp(1, 100_000)
        } else {
            1
        };
        for k in 0..=steps {
            let t = k as f64 / steps as f64;
            let q: Vec<f64> = from.iter().zip(to).map(|(a, b)| a + t * (b - a)).collect();
            if let Some(c) = self.check(&q)? {
                return Ok(Some((q, c)));
            }
        }
        Ok(None)
    }
}
