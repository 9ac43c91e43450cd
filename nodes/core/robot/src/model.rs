//! Serial kinematic chains loaded from URDF: forward kinematics of every link and the geometric
//! Jacobian. Fixed joints are folded into the transforms at load time, so a call only composes one
//! precomputed transform and one joint motion per movable joint.

use nalgebra::{
    Isometry3, Matrix3, Matrix6xX, Rotation3, SMatrix, Translation3, UnitQuaternion, Vector3,
    Vector6,
};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use thiserror::Error;

#[derive(Debug, Error, PartialEq)]
pub enum ModelError {
    #[error("cannot read URDF {path}: {msg}")]
    Read { path: String, msg: String },
    #[error("URDF parse error: {0}")]
    Parse(String),
    #[error("link `{0}` is not in the URDF")]
    UnknownLink(String),
    #[error("no serial path from `{base}` down to `{tip}`")]
    NoPath { base: String, tip: String },
    #[error("joint `{name}`: type {kind} is not supported in a serial chain")]
    UnsupportedJoint { name: String, kind: String },
    #[error("joint `{name}`: {msg}")]
    InvalidJoint { name: String, msg: String },
    #[error("expected {expected} joint values, got {got}")]
    WrongDof { expected: usize, got: usize },
    #[error("joint value {index} is not finite")]
    NonFinite { index: usize },
    #[error("output buffer holds {got} poses, the chain has {expected} links")]
    WrongBuffer { expected: usize, got: usize },
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JointKind {
    Revolute,
    Prismatic,
}

/// Position/velocity/effort limits of one joint as the URDF gives them (continuous joints:
/// infinite position limits).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointLimits {
    pub lower: f64,
    pub upper: f64,
    pub velocity: f64,
    pub effort: f64,
}

#[derive(Debug, Clone)]
pub struct ChainJoint {
    pub name: String,
    pub kind: JointKind,
    /// Unit axis in the joint frame.
    pub axis: Vector3<f64>,
    /// From the previous movable joint's frame (after its motion) to this joint's frame (before
    /// its motion), fixed joints in between folded in.
    pub origin: Isometry3<f64>,
    pub limits: JointLimits,
}

#[derive(Debug, Clone)]
pub struct ChainLink {
    pub name: String,
    /// 0: rigid with the base; i + 1: moves with movable joint i.
    pub frame: usize,
    /// Pose of the link in that frame.
    pub offset: Isometry3<f64>,
}

/// A serial chain from `base` to `tip` with every link on the way.
#[derive(Debug, Clone)]
pub struct Chain {
    pub base: String,
    pub tip: String,
    pub joints: Vec<ChainJoint>,
    pub links: Vec<ChainLink>,
}

/// A URDF link that moves rigidly with a link of a chain: on the chain, or hanging off it (the
/// fingers) through joints held at fixed values; see [`UrdfModel::attach_to_chain`].
#[derive(Debug, Clone, Copy)]
pub struct AttachedLink<'a> {
    pub link: &'a urdf_rs::Link,
    /// Index into [`Chain::links`] of the chain link it moves with.
    pub chain_link: usize,
    /// Pose of `link` in that chain link's frame.
    pub offset: Isometry3<f64>,
}

impl<'a> AttachedLink<'a> {
    /// The link's collision elements: pose in the chain link's frame, and geometry.
    pub fn collisions(&self) -> impl Iterator<Item = (Isometry3<f64>, &'a urdf_rs::Geometry)> + '_ {
        self.link
            .collision
            .iter()
            .map(|c| (self.offset * pose_to_isometry(&c.origin), &c.geometry))
    }
}

/// Off-chain joint poses for [`UrdfModel::attach_to_chain`]: fixed joints, and prismatic joints
/// at their upper limit (fingers open: the larger volume); any other joint leaves the links
/// below it out.
pub fn fixed_or_upper_prismatic(j: &urdf_rs::Joint) -> Option<Isometry3<f64>> {
    let axis = Vector3::from(j.axis.xyz.0);
    let v = j.limit.upper;
    match j.joint_type {
        urdf_rs::JointType::Fixed => Some(Isometry3::identity()),
        urdf_rs::JointType::Prismatic if v.is_finite() && axis.norm() > 1e-12 => Some(
            Isometry3::from_parts((axis.normalize() * v).into(), Default::default()),
        ),
        _ => None,
    }
}

/// A parsed URDF with the directories used to resolve its mesh paths.
#[derive(Debug, Clone)]
pub struct UrdfModel {
    pub robot: urdf_rs::Robot,
    /// Directory of the URDF file (relative mesh paths), if it came from a file.
    pub dir: Option<PathBuf>,
    /// Where `package://NAME/...` is looked up: `DIR/NAME/...`, or `DIR/...` when DIR is named NAME.
    pub search_path: Vec<PathBuf>,
}

pub fn pose_to_isometry(p: &urdf_rs::Pose) -> Isometry3<f64> {
    let [x, y, z] = p.xyz.0;
    let [r, pi, yw] = p.rpy.0;
    // URDF rpy is fixed-axis X, then Y, then Z: R = Rz(yaw) Ry(pitch) Rx(roll).
    let rot = Rotation3::from_euler_angles(r, pi, yw);
    Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_rotation_matrix(&rot),
    )
}

/// Package search directories from the environment: `ROS_PACKAGE_PATH` entries, then
/// `share/` of each `AMENT_PREFIX_PATH` prefix.
pub fn env_search_path() -> Vec<PathBuf> {
    search_path_from(
        std::env::var_os("ROS_PACKAGE_PATH").as_deref(),
        std::env::var_os("AMENT_PREFIX_PATH").as_deref(),
    )
}

/// [`env_search_path`] for given variable values.
pub fn search_path_from(
    ros_package_path: Option<&std::ffi::OsStr>,
    ament_prefix_path: Option<&std::ffi::OsStr>,
) -> Vec<PathBuf> {
    let split = |v: Option<&std::ffi::OsStr>| {
        v.map(|v| std::env::split_paths(v).collect::<Vec<_>>())
            .unwrap_or_default()
            .into_iter()
            .filter(|p| !p.as_os_str().is_empty())
    };
    split(ros_package_path)
        .chain(split(ament_prefix_path).map(|p| p.join("share")))
        .collect()
}

fn finite_pose(p: &urdf_rs::Pose) -> bool {
    p.xyz.0.iter().chain(p.rpy.0.iter()).all(|v| v.is_finite())
}

impl UrdfModel {
    pub fn from_file(path: impl AsRef<Path>, search_path: &[PathBuf]) -> Result<Self, ModelError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| ModelError::Read {
            path: path.display().to_string(),
            msg: e.to_string(),
        })?;
        let mut model = Self::from_str(&text, search_path)?;
        model.dir = path.parent().map(Path::to_path_buf);
        Ok(model)
    }

    pub fn from_str(text: &str, search_path: &[PathBuf]) -> Result<Self, ModelError> {
        let robot =
            urdf_rs::read_from_string(text).map_err(|e| ModelError::Parse(e.to_string()))?;
        Ok(Self {
            robot,
            dir: None,
            search_path: search_path.to_vec(),
        })
    }

    /// Resolves a mesh `filename` (`package://`, `file://`, absolute or relative to the URDF) to
    /// an existing file, or `None`.
    pub fn resolve_mesh(&self, filename: &str) -> Option<PathBuf> {
        self.locate_mesh(filename).ok()
    }

    /// [`UrdfModel::resolve_mesh`], or why the file is not there. `package://NAME/...` is
    /// looked up in `search_path`, then in `ROS_PACKAGE_PATH` (the same way) and in
    /// `AMENT_PREFIX_PATH` (`PREFIX/share/NAME/...`), as ROS 1 and ROS 2 find packages.
    pub fn locate_mesh(&self, filename: &str) -> Result<PathBuf, String> {
        if let Some(rest) = filename.strip_prefix("package://") {
            let (pkg, sub) = rest
                .split_once('/')
                .filter(|(p, s)| !p.is_empty() && !s.is_empty())
                .ok_or_else(|| format!("`{filename}` is not package://NAME/PATH"))?;
            let dirs: Vec<PathBuf> = self
                .search_path
                .iter()
                .cloned()
                .chain(env_search_path())
                .collect();
            let mut package_dirs = dirs.iter().filter_map(|dir| {
                let inside = dir.join(pkg);
                if inside.is_dir() {
                    return Some(inside);
                }
                let named = dir.file_name().is_some_and(|n| n == pkg);
                (named && dir.is_dir()).then(|| dir.clone())
            });
            let Some(first) = package_dirs.next() else {
                return Err(format!(
                    "package `{pkg}` not found in the search path {:?}, ROS_PACKAGE_PATH or \
                     AMENT_PREFIX_PATH",
                    self.search_path
                ));
            };
            let tried = first.join(sub);
            return std::iter::once(first)
                .chain(package_dirs)
                .map(|d| d.join(sub))
                .find(|p| p.is_file())
                .ok_or_else(|| format!("no file {} in package `{pkg}`", tried.display()));
        }
        if let Some((scheme, _)) = filename.split_once("://") {
            if scheme != "file" {
                return Err(format!("unsupported URI scheme `{scheme}://`"));
            }
        }
        let p = Path::new(filename.strip_prefix("file://").unwrap_or(filename));
        let full = match (&self.dir, p.is_absolute()) {
            (Some(dir), false) => dir.join(p),
            _ => p.to_path_buf(),
        };
        if full.is_file() {
            Ok(full)
        } else {
            Err(format!("no file {}", full.display()))
        }
    }

    /// Every mesh filename the URDF names (visual and collision), with its resolution.
    pub fn mesh_paths(&self) -> Vec<(String, Option<PathBuf>)> {
        let geoms = self.robot.links.iter().flat_map(|l| {
            l.visual
                .iter()
                .map(|v| &v.geometry)
                .chain(l.collision.iter().map(|c| &c.geometry))
        });
        geoms
            .filter_map(|g| match g {
                urdf_rs::Geometry::Mesh { filename, .. } => {
                    Some((filename.clone(), self.resolve_mesh(filename)))
                }
                _ => None,
            })
            .collect()
    }

    pub fn link(&self, name: &str) -> Option<&urdf_rs::Link> {
        self.robot.links.iter().find(|l| l.name == name)
    }

    /// The joint whose child is `link`.
    pub fn parent_joint(&self, link: &str) -> Option<&urdf_rs::Joint> {
        self.robot.joints.iter().find(|j| j.child.link == link)
    }

    /// Every link that is on `chain` or hangs off it, in URDF order, with the chain link it moves
    /// with: walking up from each link to the chain, `motion` poses each joint on the way
    /// (`Ok(Some(joint motion))`; `Ok(None)` leaves the link out, `Err` stops the walk). Links
    /// that do not reach the chain are left out.
    pub fn attach_to_chain<E>(
        &self,
        chain: &Chain,
        mut motion: impl FnMut(&urdf_rs::Joint) -> Result<Option<Isometry3<f64>>, E>,
    ) -> Result<Vec<AttachedLink<'_>>, E> {
        let on_chain: HashMap<&str, usize> = chain
            .links
            .iter()
            .enumerate()
            .map(|(i, l)| (l.name.as_str(), i))
            .collect();
        let mut attached = Vec::new();
        for link in &self.robot.links {
            let mut offset = Isometry3::identity();
            let mut cur = link.name.as_str();
            for steps in 0.. {
                if let Some(&chain_link) = on_chain.get(cur) {
                    attached.push(AttachedLink {
                        link,
                        chain_link,
                        offset,
                    });
                    break;
                }
                // A tree has no longer path up (a loop in the joints would).
                if steps == self.robot.joints.len() {
                    break;
                }
                let Some(j) = self.parent_joint(cur) else {
                    break;
                };
                let Some(m) = motion(j)? else {
                    break;
                };
                offset = pose_to_isometry(&j.origin) * m * offset;
                cur = j.parent.link.as_str();
            }
        }
        Ok(attached)
    }

    /// The serial chain from `base` down to `tip`.
    pub fn chain(&self, base: &str, tip: &str) -> Result<Chain, ModelError> {
        for l in [base, tip] {
            if self.link(l).is_none() {
                return Err(ModelError::UnknownLink(l.to_string()));
            }
        }
        let by_child: HashMap<&str, &urdf_rs::Joint> = self
            .robot
            .joints
            .iter()
            .map(|j| (j.child.link.as_str(), j))
            .collect();
        let mut path = Vec::new();
        let mut cur = tip;
        while cur != base {
            let j = by_child.get(cur).ok_or_else(|| ModelError::NoPath {
                base: base.into(),
                tip: tip.into(),
            })?;
            if path.len() > self.robot.joints.len() {
                return Err(ModelError::NoPath {
                    base: base.into(),
                    tip: tip.into(),
                });
            }
            path.push(*j);
            cur = j.parent.link.as_str();
        }
        path.reverse();

        let mut joints = Vec::new();
        let mut links = vec![ChainLink {
            name: base.to_string(),
            frame: 0,
            offset: Isometry3::identity(),
        }];
        // Transform from the current movable frame to the current link.
        let mut acc = Isometry3::identity();
        for j in path {
            let bad = |msg: &str| ModelError::InvalidJoint {
                name: j.name.clone(),
                msg: msg.to_string(),
            };
            if !finite_pose(&j.origin) {
                return Err(bad("origin is not finite"));
            }
            let origin = acc * pose_to_isometry(&j.origin);
            let kind = match j.joint_type {
                urdf_rs::JointType::Fixed => None,
                urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => {
                    Some(JointKind::Revolute)
                }
                urdf_rs::JointType::Prismatic => Some(JointKind::Prismatic),
                ref other => {
                    return Err(ModelError::UnsupportedJoint {
                        name: j.name.clone(),
                        kind: format!("{other:?}"),
                    })
                }
            };
            match kind {
                None => acc = origin,
                Some(kind) => {
                    let a = Vector3::from(j.axis.xyz.0);
                    let n = a.norm();
                    if !(n.is_finite() && n > 1e-12) {
                        return Err(bad("axis is zero or not finite"));
                    }
                    let continuous = j.joint_type == urdf_rs::JointType::Continuous;
                    let (lower, upper) = if continuous {
                        (f64::NEG_INFINITY, f64::INFINITY)
                    } else {
                        (j.limit.lower, j.limit.upper)
                    };
                    if lower.is_nan() || upper.is_nan() || lower > upper {
                        return Err(bad("position limits are invalid"));
                    }
                    joints.push(ChainJoint {
                        name: j.name.clone(),
                        kind,
                        axis: a / n,
                        origin,
                        limits: JointLimits {
                            lower,
                            upper,
                            velocity: j.limit.velocity,
                            effort: j.limit.effort,
                        },
                    });
                    acc = Isometry3::identity();
                }
            }
            links.push(ChainLink {
                name: j.child.link.clone(),
                frame: joints.len(),
                offset: acc,
            });
        }
        Ok(Chain {
            base: base.into(),
            tip: tip.into(),
            joints,
            links,
        })
    }
}

fn motion(kind: JointKind, axis: &Vector3<f64>, q: f64) -> Isometry3<f64> {
    match kind {
        JointKind::Revolute => {
            let (s, c) = (0.5 * q).sin_cos();
            let v = axis * s;
            Isometry3::from_parts(
                Translation3::identity(),
                UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(c, v.x, v.y, v.z)),
            )
        }
        JointKind::Prismatic => {
            Isometry3::from_parts(Translation3::from(axis * q), UnitQuaternion::identity())
        }
    }
}

impl Chain {
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    pub fn joint_names(&self) -> Vec<String> {
        self.joints.iter().map(|j| j.name.clone()).collect()
    }

    pub fn link_index(&self, name: &str) -> Option<usize> {
        self.links.iter().position(|l| l.name == name)
    }

    fn check_q(&self, q: &[f64]) -> Result<(), ModelError> {
        if q.len() != self.dof() {
            return Err(ModelError::WrongDof {
                expected: self.dof(),
                got: q.len(),
            });
        }
        match q.iter().position(|v| !v.is_finite()) {
            Some(index) => Err(ModelError::NonFinite { index }),
            None => Ok(()),
        }
    }

    /// Poses of every chain link in the base frame, written to `out` (one per `self.links`).
    pub fn fk_links(&self, q: &[f64], out: &mut [Isometry3<f64>]) -> Result<(), ModelError> {
        self.check_q(q)?;
        if out.len() != self.links.len() {
            return Err(ModelError::WrongBuffer {
                expected: self.links.len(),
                got: out.len(),
            });
        }
        let mut frame = Isometry3::identity();
        let mut done = 0;
        for (li, link) in self.links.iter().enumerate() {
            while done < link.frame {
                let j = &self.joints[done];
                frame = frame * j.origin * motion(j.kind, &j.axis, q[done]);
                done += 1;
            }
            out[li] = frame * link.offset;
        }
        Ok(())
    }

    pub fn fk_links_vec(&self, q: &[f64]) -> Result<Vec<Isometry3<f64>>, ModelError> {
        let mut out = vec![Isometry3::identity(); self.links.len()];
        self.fk_links(q, &mut out)?;
        Ok(out)
    }

    /// Pose of the tip link in the base frame.
    pub fn fk(&self, q: &[f64]) -> Result<Isometry3<f64>, ModelError> {
        self.check_q(q)?;
        let mut frame = Isometry3::identity();
        for (j, &qi) in self.joints.iter().zip(q) {
            frame = frame * j.origin * motion(j.kind, &j.axis, qi);
        }
        Ok(frame * self.tip_offset())
    }

    fn tip_offset(&self) -> Isometry3<f64> {
        self.links
            .last()
            .map(|l| l.offset)
            .unwrap_or_else(Isometry3::identity)
    }

    /// Geometric Jacobian of the tip in the base frame: rows 0..3 linear, 3..6 angular velocity.
    pub fn jacobian(&self, q: &[f64]) -> Result<Matrix6xX<f64>, ModelError> {
        self.check_q(q)?;
        let mut frames = Vec::with_capacity(self.dof());
        let mut frame = Isometry3::identity();
        for (j, &qi) in self.joints.iter().zip(q) {
            frame *= j.origin;
            frames.push((frame, j));
            frame *= motion(j.kind, &j.axis, qi);
        }
        let tip = (frame * self.tip_offset()).translation.vector;
        let mut jac = Matrix6xX::zeros(self.dof());
        for (i, (f, j)) in frames.iter().enumerate() {
            jac.set_column(i, &column(f, j.kind, &j.axis, &tip));
        }
        Ok(jac)
    }

    /// The fixed-size fast path for an `N`-joint chain (the IK works on this).
    pub fn to_arm<const N: usize>(&self) -> Result<Arm<N>, ModelError> {
        if self.dof() != N {
            return Err(ModelError::WrongDof {
                expected: N,
                got: self.dof(),
            });
        }
        let tip = self.tip_offset();
        let mut arm = Arm {
            origins: [Isometry3::identity(); N],
            axes: [Vector3::z(); N],
            prismatic: [false; N],
            lower: [0.0; N],
            upper: [0.0; N],
            tip,
            rot: [Matrix3::identity(); N],
            trans: [Vector3::zeros(); N],
            z_axis: [true; N],
            tip_rot: tip.rotation.to_rotation_matrix().into_inner(),
            tip_trans: tip.translation.vector,
        };
        for (i, j) in self.joints.iter().enumerate() {
            arm.origins[i] = j.origin;
            arm.axes[i] = j.axis;
            arm.prismatic[i] = j.kind == JointKind::Prismatic;
            arm.lower[i] = j.limits.lower;
            arm.upper[i] = j.limits.upper;
            arm.rot[i] = j.origin.rotation.to_rotation_matrix().into_inner();
            arm.trans[i] = j.origin.translation.vector;
            arm.z_axis[i] = j.axis == Vector3::z();
        }
        Ok(arm)
    }
}

fn column(
    frame: &Isometry3<f64>,
    kind: JointKind,
    axis: &Vector3<f64>,
    tip: &Vector3<f64>,
) -> Vector6<f64> {
    let z = frame.rotation * axis;
    match kind {
        JointKind::Revolute => {
            let v = z.cross(&(tip - frame.translation.vector));
            Vector6::new(v.x, v.y, v.z, z.x, z.y, z.z)
        }
        JointKind::Prismatic => Vector6::new(z.x, z.y, z.z, 0.0, 0.0, 0.0),
    }
}

/// Fixed-size serial arm: joint origins, axes, limits and tip offset copied out of a [`Chain`].
#[derive(Debug, Clone)]
pub struct Arm<const N: usize> {
    pub origins: [Isometry3<f64>; N],
    pub axes: [Vector3<f64>; N],
    pub prismatic: [bool; N],
    pub lower: [f64; N],
    pub upper: [f64; N],
    pub tip: Isometry3<f64>,
    // The same transforms as rotation matrices: composing 3x3 matrices, with joint motions
    // about z applied as two column updates, is about twice as fast as unit quaternions.
    rot: [Matrix3<f64>; N],
    trans: [Vector3<f64>; N],
    z_axis: [bool; N],
    tip_rot: Matrix3<f64>,
    tip_trans: Vector3<f64>,
}

/// `r * rotation(axis, q)`, with the common +z axis as a column update.
#[inline(always)]
fn rotate_by(r: &mut Matrix3<f64>, axis: &Vector3<f64>, z: bool, q: f64) {
    if z {
        let (s, c) = q.sin_cos();
        let c0 = r.column(0).into_owned();
        let c1 = r.column(1).into_owned();
        r.set_column(0, &(c0 * c + c1 * s));
        r.set_column(1, &(c1 * c - c0 * s));
    } else {
        *r *= Rotation3::from_axis_angle(&nalgebra::Unit::new_unchecked(*axis), q).into_inner();
    }
}

fn to_isometry(r: &Matrix3<f64>, p: &Vector3<f64>) -> Isometry3<f64> {
    let rot = Rotation3::from_matrix_unchecked(*r);
    Isometry3::from_parts(
        Translation3::from(*p),
        UnitQuaternion::from_rotation_matrix(&rot),
    )
}

impl<const N: usize> Arm<N> {
    /// Tip pose; `q` is assumed finite (the IK checks its inputs).
    #[inline]
    pub fn fk(&self, q: &[f64; N]) -> Isometry3<f64> {
        let (r, p) = self.fk_matrix(q, |_, _, _| ());
        to_isometry(&r, &p)
    }

    /// Walks the chain; `visit(i, rotation, position)` sees joint i's frame before its motion.
    #[inline(always)]
    fn fk_matrix(
        &self,
        q: &[f64; N],
        mut visit: impl FnMut(usize, &Matrix3<f64>, &Vector3<f64>),
    ) -> (Matrix3<f64>, Vector3<f64>) {
        let mut r = Matrix3::identity();
        let mut p = Vector3::zeros();
        for i in 0..N {
            p += r * self.trans[i];
            r *= self.rot[i];
            visit(i, &r, &p);
            if self.prismatic[i] {
                p += r * (self.axes[i] * q[i]);
            } else {
                rotate_by(&mut r, &self.axes[i], self.z_axis[i], q[i]);
            }
        }
        p += r * self.tip_trans;
        r *= self.tip_rot;
        (r, p)
    }

    /// Tip pose and geometric Jacobian (base frame) in one pass.
    #[inline]
    pub fn fk_jacobian(&self, q: &[f64; N]) -> (Isometry3<f64>, SMatrix<f64, 6, N>) {
        let mut axes = [Vector3::zeros(); N];
        let mut origins = [Vector3::zeros(); N];
        let (r, p) = self.fk_matrix(q, |i, r, p| {
            axes[i] = r * self.axes[i];
            origins[i] = *p;
        });
        let mut jac = SMatrix::<f64, 6, N>::zeros();
        for i in 0..N {
            let z = axes[i];
            let v = if self.prismatic[i] {
                z
            } else {
                z.cross(&(p - origins[i]))
            };
            let w = if self.prismatic[i] {
                Vector3::zeros()
            } else {
                z
            };
            jac.set_column(i, &Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z));
        }
        (to_isometry(&r, &p), jac)
    }
}
