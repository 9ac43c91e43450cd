//! Procedural articulated cabinets with GAPart-style annotations.
//!
//! Object frame: origin at the bottom centre of the cabinet body, +x is the outward normal of
//! the front face, +z up. Every part box uses the same axis convention (see [`PartFrame`]):
//! box x = outward normal of the front, box y = the part's long horizontal/along axis, box z =
//! x × y. For handles the fingers close along box z and approach along -x.
//!
//! Corner order of every bounding box: corner `k` has sign `-` or `+` along box x, y, z given
//! by bits 0, 1, 2 of `k` (corner 0 = (-,-,-), 1 = (+,-,-), 2 = (-,+,-), 4 = (-,-,+), 7 = (+,+,+)).

use crate::TwinError;
use nalgebra::{Isometry3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The fixed dataset splits (PartManip's Train / Val-Intra / Val-Inter).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Split {
    Train,
    HeldoutIntra,
    HeldoutInter,
}

impl Split {
    pub const ALL: [Split; 3] = [Split::Train, Split::HeldoutIntra, Split::HeldoutInter];

    pub fn name(self) -> &'static str {
        match self {
            Split::Train => "train",
            Split::HeldoutIntra => "heldout_intra",
            Split::HeldoutInter => "heldout_inter",
        }
    }

    pub fn parse(s: &str) -> Result<Split, TwinError> {
        Split::ALL
            .into_iter()
            .find(|x| x.name() == s)
            .ok_or_else(|| {
                TwinError::Config(format!(
                    "unknown split {s:?} (train, heldout_intra, heldout_inter)"
                ))
            })
    }

    /// Families drawn for this split. Held-out-inter families never appear in train.
    pub fn families(self) -> &'static [Family] {
        match self {
            Split::Train | Split::HeldoutIntra => &[
                Family::DrawerBar,
                Family::DrawerKnob,
                Family::DoorBar,
                Family::DoorKnob,
            ],
            Split::HeldoutInter => &[Family::DrawerLine, Family::DoorLine, Family::DoorOverDrawer],
        }
    }

    /// Seed offset so the intra split gets new instances of the same families.
    fn seed_salt(self) -> u64 {
        match self {
            Split::Train => 0x7261_696e,
            Split::HeldoutIntra => 0x696e_7472,
            Split::HeldoutInter => 0x696e_7465,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Family {
    DrawerBar,
    DrawerKnob,
    DrawerLine,
    DoorBar,
    DoorKnob,
    DoorLine,
    DoorOverDrawer,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PartKind {
    Drawer,
    Door,
    Handle,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HandleKind {
    /// A bar on two posts.
    Bar,
    /// A round knob (cylinder along the front normal).
    Round,
    /// A thin lip along the front's top edge.
    Line,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum JointType {
    Prismatic,
    Revolute,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointAnnotation {
    pub name: String,
    #[serde(rename = "type")]
    pub joint_type: JointType,
    /// Unit axis in the parent link frame.
    pub axis: [f64; 3],
    /// Joint origin (a point on the axis) in the parent link frame, metres.
    pub origin_m: [f64; 3],
    pub parent_link: String,
    /// Lower/upper limit (m for prismatic, rad for revolute); 0 = closed.
    pub lower: f64,
    pub upper: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PartAnnotation {
    pub name: String,
    pub kind: PartKind,
    pub link: String,
    /// Oriented bounding box, 8 corners in the link frame (order in the module docs).
    pub bbox_link_m: [[f64; 3]; 8],
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joint: Option<JointAnnotation>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub handle_kind: Option<HandleKind>,
    /// For a drawer/door: its handle part; for a handle: the drawer/door it moves with.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub related_part: Option<String>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectAnnotation {
    pub id: String,
    pub split: Split,
    pub family: Family,
    pub seed: u64,
    pub urdf: String,
    pub base_link: String,
    /// Size of the cabinet body (depth x, width y, height z), metres.
    pub body_size_m: [f64; 3],
    pub parts: Vec<PartAnnotation>,
}

impl ObjectAnnotation {
    pub fn part(&self, name: &str) -> Option<&PartAnnotation> {
        self.parts.iter().find(|p| p.name == name)
    }

    /// The first part of `kind` (the task target for open/close tasks).
    pub fn first_part(&self, kind: PartKind) -> Option<&PartAnnotation> {
        self.parts.iter().find(|p| p.kind == kind)
    }

    /// Copy with lengths rounded to 10 micrometres, as written in the URDF.
    pub fn rounded(&self) -> ObjectAnnotation {
        let r = |x: f64| (x * 1e5).round() / 1e5;
        let mut a = self.clone();
        a.body_size_m = a.body_size_m.map(r);
        for p in &mut a.parts {
            p.bbox_link_m = p.bbox_link_m.map(|c| c.map(r));
            if let Some(j) = &mut p.joint {
                j.origin_m = j.origin_m.map(r);
                j.axis = j.axis.map(r);
                j.lower = r(j.lower);
                j.upper = r(j.upper);
            }
        }
        a
    }

    pub fn handle_of(&self, part: &PartAnnotation) -> Option<&PartAnnotation> {
        part.related_part.as_deref().and_then(|n| self.part(n))
    }
}

/// One generated object: URDF text plus its annotation.
#[derive(Clone, Debug)]
pub struct GeneratedObject {
    pub urdf: String,
    pub annotation: ObjectAnnotation,
}

/// GAPart canonical frame: origin at the box centre, axes along the box edges, no scale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PartFrame {
    /// Box frame expressed in the frame the corners were given in.
    pub pose: Isometry3<f64>,
    /// Full edge lengths along the box x, y, z axes.
    pub size_m: Vector3<f64>,
}

impl PartFrame {
    /// Frame of an 8-corner box in this module's corner order. Edges are re-orthonormalised
    /// (Gram-Schmidt from x, then y) so slightly noisy boxes still give a rotation.
    pub fn from_corners(c: &[[f64; 3]; 8]) -> Result<PartFrame, TwinError> {
        let p = |i: usize| Vector3::new(c[i][0], c[i][1], c[i][2]);
        let ex = p(1) - p(0);
        let ey = p(2) - p(0);
        let ez = p(4) - p(0);
        let size = Vector3::new(ex.norm(), ey.norm(), ez.norm());
        if !size.iter().all(|s| s.is_finite() && *s > 1e-9) {
            return Err(TwinError::Geometry("degenerate part box".into()));
        }
        let x = ex / size.x;
        let y = (ey - x * x.dot(&ey)).normalize();
        let mut z = x.cross(&y);
        if z.dot(&ez) < 0.0 {
            // Left-handed corner set: keep x, y and flip z so the frame stays a rotation.
            z = -z;
        }
        let centre = (0..8).map(p).sum::<Vector3<f64>>() / 8.0;
        let rot = Rotation3::from_matrix_unchecked(nalgebra::Matrix3::from_columns(&[x, y, z]));
        Ok(PartFrame {
            pose: Isometry3::from_parts(
                Translation3::from(centre),
                UnitQuaternion::from_rotation_matrix(&rot),
            ),
            size_m: size,
        })
    }

    /// Corners of this frame's box, in the frame the pose is expressed in.
    pub fn corners(&self) -> [[f64; 3]; 8] {
        box_corners(&self.pose, &(self.size_m * 0.5))
    }

    /// Express a point given in the outer frame in this part frame (part-canonicalisation).
    pub fn to_canonical(&self, p: &Point3<f64>) -> Point3<f64> {
        self.pose.inverse_transform_point(p)
    }

    /// The same frame after moving the box by `t` (e.g. link pose in the base frame).
    pub fn transformed(&self, t: &Isometry3<f64>) -> PartFrame {
        PartFrame {
            pose: t * self.pose,
            size_m: self.size_m,
        }
    }
}

pub fn box_corners(pose: &Isometry3<f64>, half: &Vector3<f64>) -> [[f64; 3]; 8] {
    let mut out = [[0.0; 3]; 8];
    for (k, o) in out.iter_mut().enumerate() {
        let s = |bit: usize| if k >> bit & 1 == 1 { 1.0 } else { -1.0 };
        let q = pose * Point3::new(s(0) * half.x, s(1) * half.y, s(2) * half.z);
        *o = [q.x, q.y, q.z];
    }
    out
}

/// Transform 8 corners (e.g. link frame -> base frame).
pub fn transform_corners(t: &Isometry3<f64>, c: &[[f64; 3]; 8]) -> [[f64; 3]; 8] {
    c.map(|p| {
        let q = t * Point3::new(p[0], p[1], p[2]);
        [q.x, q.y, q.z]
    })
}

// ---------------------------------------------------------------------------------------------
// Generator

const PANEL_M: f64 = 0.015;

/// One box collider of a link, in the link frame.
struct BoxGeom {
    centre: Vector3<f64>,
    size: Vector3<f64>,
}

struct CylGeom {
    centre: Vector3<f64>,
    /// Cylinder axis along link x (URDF cylinders are along z; rotated with rpy).
    radius: f64,
    length: f64,
}

#[derive(Default)]
struct UrdfBuilder {
    links: String,
    joints: String,
}

fn fmt3(v: &Vector3<f64>) -> String {
    format!("{:.5} {:.5} {:.5}", v.x, v.y, v.z)
}

impl UrdfBuilder {
    fn link(&mut self, name: &str, boxes: &[BoxGeom], cyls: &[CylGeom], density_kg_m3: f64) {
        let mut mass = 0.0;
        let mut com = Vector3::zeros();
        for b in boxes {
            let m = b.size.x * b.size.y * b.size.z * density_kg_m3;
            mass += m;
            com += b.centre * m;
        }
        for c in cyls {
            let m = std::f64::consts::PI * c.radius * c.radius * c.length * density_kg_m3;
            mass += m;
            com += c.centre * m;
        }
        let mass = mass.max(1e-3);
        com /= mass;
        // Inertia as a solid box spanning the geometry's extent: adequate for the solver.
        let (lo, hi) = boxes.iter().fold(
            (Vector3::repeat(f64::MAX), Vector3::repeat(f64::MIN)),
            |(lo, hi), b| {
                (
                    lo.inf(&(b.centre - b.size / 2.0)),
                    hi.sup(&(b.centre + b.size / 2.0)),
                )
            },
        );
        let ext = if boxes.is_empty() {
            Vector3::repeat(0.04)
        } else {
            hi - lo
        };
        let i = |a: f64, b: f64| mass * (a * a + b * b) / 12.0;
        let _ = writeln!(self.links, "  <link name=\"{name}\">");
        let _ = writeln!(
            self.links,
            "    <inertial><origin xyz=\"{}\" rpy=\"0 0 0\"/><mass value=\"{mass:.5}\"/><inertia ixx=\"{:.6}\" ixy=\"0\" ixz=\"0\" iyy=\"{:.6}\" iyz=\"0\" izz=\"{:.6}\"/></inertial>",
            fmt3(&com),
            i(ext.y, ext.z),
            i(ext.x, ext.z),
            i(ext.x, ext.y)
        );
        for b in boxes {
            for tag in ["visual", "collision"] {
                let _ = writeln!(
                    self.links,
                    "    <{tag}><origin xyz=\"{}\" rpy=\"0 0 0\"/><geometry><box size=\"{}\"/></geometry></{tag}>",
                    fmt3(&b.centre),
                    fmt3(&b.size)
                );
            }
        }
        for c in cyls {
            for tag in ["visual", "collision"] {
                let _ = writeln!(
                    self.links,
                    "    <{tag}><origin xyz=\"{}\" rpy=\"0 1.5707963 0\"/><geometry><cylinder radius=\"{:.5}\" length=\"{:.5}\"/></geometry></{tag}>",
                    fmt3(&c.centre),
                    c.radius,
                    c.length
                );
            }
        }
        let _ = writeln!(self.links, "  </link>");
    }

    #[allow(clippy::too_many_arguments)]
    fn joint(
        &mut self,
        name: &str,
        kind: &str,
        parent: &str,
        child: &str,
        origin: &Vector3<f64>,
        axis: &Vector3<f64>,
        limits: Option<(f64, f64)>,
    ) {
        let _ = writeln!(self.joints, "  <joint name=\"{name}\" type=\"{kind}\">");
        let _ = writeln!(
            self.joints,
            "    <parent link=\"{parent}\"/><child link=\"{child}\"/>"
        );
        let _ = writeln!(
            self.joints,
            "    <origin xyz=\"{}\" rpy=\"0 0 0\"/><axis xyz=\"{}\"/>",
            fmt3(origin),
            fmt3(axis)
        );
        if let Some((lo, hi)) = limits {
            let _ = writeln!(
                self.joints,
                "    <limit lower=\"{lo:.5}\" upper=\"{hi:.5}\" effort=\"100\" velocity=\"2\"/>"
            );
            let _ = writeln!(
                self.joints,
                "    <dynamics damping=\"2.0\" friction=\"0.0\"/>"
            );
        }
        let _ = writeln!(self.joints, "  </joint>");
    }

    fn finish(self, name: &str) -> String {
        format!(
            "<?xml version=\"1.0\"?>\n<robot name=\"{name}\">\n{}{}</robot>\n",
            self.links, self.joints
        )
    }
}

fn aabb_corners(lo: Vector3<f64>, hi: Vector3<f64>) -> [[f64; 3]; 8] {
    box_corners(
        &Isometry3::translation(
            (lo.x + hi.x) / 2.0,
            (lo.y + hi.y) / 2.0,
            (lo.z + hi.z) / 2.0,
        ),
        &((hi - lo) / 2.0),
    )
}

/// Link axis of a handle's long side: z for vertical (door) handles, y otherwise.
fn long_axis(vertical: bool) -> Vector3<f64> {
    if vertical {
        Vector3::z()
    } else {
        Vector3::y()
    }
}

/// Size of a bar `depth` out of the front, `len` along `long` and `thick` across.
fn bar_size(depth: f64, long: &Vector3<f64>, len: f64, thick: f64) -> Vector3<f64> {
    Vector3::new(depth, 0.0, 0.0) + long * len + (Vector3::new(0.0, 1.0, 1.0) - long) * thick
}

/// Handle box frame in the link frame: box y along the long axis (for vertical handles, box y
/// along link z and box z = x × y = -link y).
fn box_rotation(vertical: bool) -> UnitQuaternion<f64> {
    if vertical {
        UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2)
    } else {
        UnitQuaternion::identity()
    }
}

/// Handle geometry in the handle link frame (origin on the front surface it is mounted on).
/// `vertical`: the long axis runs along z (door bars) instead of y.
/// Returns boxes, cylinders and the handle box (frame per the module docs: x out, y long axis).
fn handle_geometry(
    kind: HandleKind,
    vertical: bool,
    rng: &mut ChaCha8Rng,
) -> (Vec<BoxGeom>, Vec<CylGeom>, PartFrame) {
    match kind {
        HandleKind::Bar => {
            let len = rng.random_range(0.08..0.16);
            let thick = rng.random_range(0.012..0.02);
            let standoff = rng.random_range(0.03..0.045);
            let long = long_axis(vertical);
            let grip_c = Vector3::new(standoff + thick / 2.0, 0.0, 0.0);
            let grip_size = bar_size(thick, &long, len, thick);
            let post = |s: f64| BoxGeom {
                centre: Vector3::new(standoff / 2.0, 0.0, 0.0) + long * s * (len / 2.0 - thick),
                size: Vector3::new(standoff, 0.0, 0.0)
                    + (Vector3::new(0.0, 1.0, 1.0)) * (thick * 0.8),
            };
            let boxes = vec![
                BoxGeom {
                    centre: grip_c,
                    size: grip_size,
                },
                post(1.0),
                post(-1.0),
            ];
            // The annotated handle box is the graspable bar itself.
            let frame = PartFrame {
                pose: Isometry3::from_parts(Translation3::from(grip_c), box_rotation(vertical)),
                size_m: Vector3::new(thick, len, thick),
            };
            (boxes, vec![], frame)
        }
        HandleKind::Round => {
            let radius = rng.random_range(0.012..0.02);
            let length = rng.random_range(0.03..0.045);
            let c = Vector3::new(length / 2.0, 0.0, 0.0);
            let frame = PartFrame {
                pose: Isometry3::translation(c.x, c.y, c.z),
                size_m: Vector3::new(length, 2.0 * radius, 2.0 * radius),
            };
            (
                vec![],
                vec![CylGeom {
                    centre: c,
                    radius,
                    length,
                }],
                frame,
            )
        }
        HandleKind::Line => {
            let len = rng.random_range(0.10..0.2);
            let out = rng.random_range(0.025..0.035);
            let thick = rng.random_range(0.008..0.012);
            let c = Vector3::new(out / 2.0, 0.0, 0.0);
            let size = bar_size(out, &long_axis(vertical), len, thick);
            let frame = PartFrame {
                pose: Isometry3::from_parts(Translation3::from(c), box_rotation(vertical)),
                size_m: Vector3::new(out, len, thick),
            };
            (vec![BoxGeom { centre: c, size }], vec![], frame)
        }
    }
}

struct Gen<'a> {
    rng: &'a mut ChaCha8Rng,
    urdf: UrdfBuilder,
    parts: Vec<PartAnnotation>,
}

impl Gen<'_> {
    fn handle(
        &mut self,
        idx: usize,
        parent: &str,
        kind: HandleKind,
        vertical: bool,
        mount: Vector3<f64>,
    ) -> String {
        let name = format!("handle_{idx}");
        let (boxes, cyls, frame) = handle_geometry(kind, vertical, self.rng);
        self.urdf.link(&name, &boxes, &cyls, 700.0);
        self.urdf.joint(
            &format!("{name}_fixed"),
            "fixed",
            parent,
            &name,
            &mount,
            &Vector3::x(),
            None,
        );
        self.parts.push(PartAnnotation {
            name: name.clone(),
            kind: PartKind::Handle,
            link: name.clone(),
            bbox_link_m: frame.corners(),
            joint: None,
            handle_kind: Some(kind),
            related_part: Some(parent.to_string()),
        });
        name
    }

    /// The joint of drawer or door `part` to the cabinet base (closed at 0, open up to
    /// `upper`), written to the URDF; returned as annotated.
    fn part_joint(
        &mut self,
        part: &str,
        joint_type: JointType,
        origin: Vector3<f64>,
        axis: Vector3<f64>,
        upper: f64,
    ) -> JointAnnotation {
        let name = format!("{part}_joint");
        let kind = match joint_type {
            JointType::Prismatic => "prismatic",
            JointType::Revolute => "revolute",
        };
        let limits = Some((0.0, upper));
        self.urdf
            .joint(&name, kind, "base", part, &origin, &axis, limits);
        JointAnnotation {
            name,
            joint_type,
            axis: [axis.x, axis.y, axis.z],
            origin_m: [origin.x, origin.y, origin.z],
            parent_link: "base".into(),
            lower: 0.0,
            upper,
        }
    }

    /// Annotate drawer or door `name` (its link has the same name) with its handle.
    fn push_part(
        &mut self,
        name: String,
        kind: PartKind,
        bbox_link_m: [[f64; 3]; 8],
        joint: JointAnnotation,
        handle: String,
    ) {
        self.parts.push(PartAnnotation {
            link: name.clone(),
            name,
            kind,
            bbox_link_m,
            joint: Some(joint),
            handle_kind: None,
            related_part: Some(handle),
        });
    }

    /// A drawer whose front is centred at (depth/2, y, z) in the body frame.
    #[allow(clippy::too_many_arguments)]
    fn drawer(
        &mut self,
        idx: usize,
        depth: f64,
        y: f64,
        z: f64,
        w: f64,
        h: f64,
        handle: HandleKind,
    ) {
        let name = format!("drawer_{idx}");
        let t = PANEL_M;
        let tray_d = depth - 2.0 * t - 0.01;
        let tray_w = w - 0.01;
        let tray_h = h - 0.02;
        let boxes = [
            // front
            BoxGeom {
                centre: Vector3::new(t / 2.0 - t, 0.0, 0.0),
                size: Vector3::new(t, w - 0.004, h - 0.004),
            },
            // bottom
            BoxGeom {
                centre: Vector3::new(-t - tray_d / 2.0, 0.0, -tray_h / 2.0 + t / 2.0),
                size: Vector3::new(tray_d, tray_w, t),
            },
            // sides
            BoxGeom {
                centre: Vector3::new(-t - tray_d / 2.0, tray_w / 2.0 - t / 2.0, 0.0),
                size: Vector3::new(tray_d, t, tray_h),
            },
            BoxGeom {
                centre: Vector3::new(-t - tray_d / 2.0, -tray_w / 2.0 + t / 2.0, 0.0),
                size: Vector3::new(tray_d, t, tray_h),
            },
            // back
            BoxGeom {
                centre: Vector3::new(-t - tray_d + t / 2.0, 0.0, 0.0),
                size: Vector3::new(t, tray_w, tray_h),
            },
        ];
        self.urdf.link(&name, &boxes, &[], 500.0);
        let origin = Vector3::new(depth / 2.0, y, z);
        let upper = (0.85 * tray_d).min(0.45);
        let joint = self.part_joint(&name, JointType::Prismatic, origin, Vector3::x(), upper);
        let handle_z = match handle {
            // Edge handles sit on the top edge of the front.
            HandleKind::Line => h / 2.0 - 0.02,
            _ => self.rng.random_range(-0.2..0.25) * h,
        };
        let hname = self.handle(idx, &name, handle, false, Vector3::new(0.0, 0.0, handle_z));
        let bbox = aabb_corners(
            Vector3::new(-t - tray_d, -w / 2.0, -h / 2.0),
            Vector3::new(0.0, w / 2.0, h / 2.0),
        );
        self.push_part(name, PartKind::Drawer, bbox, joint, hname);
    }

    /// A door covering the front opening between heights z0..z0+h; `left`: hinged on -y.
    #[allow(clippy::too_many_arguments)]
    fn door(
        &mut self,
        idx: usize,
        depth: f64,
        width: f64,
        z0: f64,
        h: f64,
        left: bool,
        handle: HandleKind,
    ) {
        let name = format!("door_{idx}");
        let t = PANEL_M;
        let side = if left { -1.0 } else { 1.0 };
        // Hinge on the front plane at the hinged edge; door panel extends towards -side.
        let origin = Vector3::new(depth / 2.0, side * width / 2.0, z0);
        let w = width - 0.004;
        let panel = BoxGeom {
            centre: Vector3::new(t / 2.0, -side * w / 2.0, h / 2.0),
            size: Vector3::new(t, w, h - 0.004),
        };
        self.urdf.link(&name, &[panel], &[], 500.0);
        // Positive angle swings the free edge outward (+x) for both hinge sides.
        let axis = Vector3::new(0.0, 0.0, side);
        let upper = 1.6;
        let joint = self.part_joint(&name, JointType::Revolute, origin, axis, upper);
        let edge = self.rng.random_range(0.05..0.08);
        let hz = h * self.rng.random_range(0.4..0.6);
        let mount = match handle {
            // Edge handle runs vertically along the free edge.
            HandleKind::Line => Vector3::new(t, -side * (w - 0.015), h / 2.0),
            _ => Vector3::new(t, -side * (w - edge), hz),
        };
        let hname = self.handle(idx, &name, handle, handle != HandleKind::Round, mount);
        let (ylo, yhi) = if left { (0.0, w) } else { (-w, 0.0) };
        let bbox = aabb_corners(Vector3::new(0.0, ylo, 0.0), Vector3::new(t, yhi, h));
        self.push_part(name, PartKind::Door, bbox, joint, hname);
    }
}

/// Body shell: bottom, top, sides, back and horizontal dividers at `dividers` heights.
fn shell(d: f64, w: f64, h: f64, dividers: &[f64]) -> Vec<BoxGeom> {
    let t = PANEL_M;
    let mut b = vec![
        BoxGeom {
            centre: Vector3::new(0.0, 0.0, t / 2.0),
            size: Vector3::new(d, w, t),
        },
        BoxGeom {
            centre: Vector3::new(0.0, 0.0, h - t / 2.0),
            size: Vector3::new(d, w, t),
        },
        BoxGeom {
            centre: Vector3::new(0.0, w / 2.0 - t / 2.0, h / 2.0),
            size: Vector3::new(d, t, h),
        },
        BoxGeom {
            centre: Vector3::new(0.0, -w / 2.0 + t / 2.0, h / 2.0),
            size: Vector3::new(d, t, h),
        },
        BoxGeom {
            centre: Vector3::new(-d / 2.0 + t / 2.0, 0.0, h / 2.0),
            size: Vector3::new(t, w, h),
        },
    ];
    for z in dividers {
        b.push(BoxGeom {
            centre: Vector3::new(0.0, 0.0, *z),
            size: Vector3::new(d, w, t),
        });
    }
    b
}

/// Generate object `index` of `split` from `seed`; deterministic.
pub fn generate(split: Split, index: usize, seed: u64) -> GeneratedObject {
    let families = split.families();
    let family = families[index % families.len()];
    let obj_seed = seed ^ split.seed_salt() ^ (index as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15);
    let mut rng = ChaCha8Rng::seed_from_u64(obj_seed);
    let id = format!("{}_{index:03}", split.name());
    let mut g = Gen {
        rng: &mut rng,
        urdf: UrdfBuilder::default(),
        parts: vec![],
    };

    let depth = g.rng.random_range(0.35..0.5);
    let width = g.rng.random_range(0.4..0.65);
    let t = PANEL_M;
    let (height, dividers): (f64, Vec<f64>) = match family {
        Family::DrawerBar | Family::DrawerKnob | Family::DrawerLine => {
            let n = g.rng.random_range(1..=3usize);
            let dh = g.rng.random_range(0.14..0.22);
            let plinth = g.rng.random_range(0.05..0.15);
            let height = plinth + n as f64 * dh + t;
            let handle = match family {
                Family::DrawerBar => HandleKind::Bar,
                Family::DrawerKnob => HandleKind::Round,
                _ => HandleKind::Line,
            };
            let mut dividers = vec![plinth];
            for i in 0..n {
                let z = plinth + (i as f64 + 0.5) * dh;
                g.drawer(i, depth, 0.0, z, width - 2.0 * t, dh - t, handle);
                dividers.push(plinth + (i + 1) as f64 * dh);
            }
            dividers.pop();
            (height, dividers)
        }
        Family::DoorBar | Family::DoorKnob | Family::DoorLine => {
            let plinth = g.rng.random_range(0.04..0.12);
            let h = g.rng.random_range(0.35..0.6);
            let left = g.rng.random_bool(0.5);
            let handle = match family {
                Family::DoorBar => HandleKind::Bar,
                Family::DoorKnob => HandleKind::Round,
                _ => HandleKind::Line,
            };
            g.door(0, depth, width, plinth, h, left, handle);
            (plinth + h + t, vec![plinth])
        }
        Family::DoorOverDrawer => {
            let plinth = g.rng.random_range(0.04..0.1);
            let dh = g.rng.random_range(0.14..0.2);
            let h = g.rng.random_range(0.3..0.45);
            let left = g.rng.random_bool(0.5);
            let handle = if g.rng.random_bool(0.5) {
                HandleKind::Bar
            } else {
                HandleKind::Round
            };
            g.drawer(
                0,
                depth,
                0.0,
                plinth + dh / 2.0,
                width - 2.0 * t,
                dh - t,
                handle,
            );
            g.door(1, depth, width, plinth + dh, h, left, HandleKind::Bar);
            (plinth + dh + h + t, vec![plinth, plinth + dh])
        }
    };
    let body = shell(depth, width, height, &dividers);
    let mut urdf = std::mem::take(&mut g.urdf);
    let mut base = UrdfBuilder::default();
    // Base first so it is the root link in file order.
    base.link("base", &body, &[], 400.0);
    urdf.links = base.links + &urdf.links;
    let urdf = urdf.finish(&id);
    let parts = std::mem::take(&mut g.parts);
    GeneratedObject {
        urdf,
        annotation: ObjectAnnotation {
            id: id.clone(),
            split,
            family,
            seed,
            urdf: format!("{id}.urdf"),
            base_link: "base".into(),
            body_size_m: [depth, width, height],
            parts,
        },
    }
}

/// Number of objects per split in the committed asset set.
pub const OBJECTS_PER_SPLIT: usize = 24;
/// Seed of the committed asset set.
pub const ASSET_SEED: u64 = 20_261_212;

/// Write `count` objects per split under `dir/<split>/<id>.urdf` + `<id>.json`.
pub fn write_dataset(dir: &Path, seed: u64, count: usize) -> Result<Vec<PathBuf>, TwinError> {
    let mut written = vec![];
    for split in Split::ALL {
        let sdir = dir.join(split.name());
        std::fs::create_dir_all(&sdir)
            .map_err(|e| TwinError::Io(format!("{}: {e}", sdir.display())))?;
        for i in 0..count {
            let obj = generate(split, i, seed);
            let base = sdir.join(&obj.annotation.id);
            let urdf_path = base.with_extension("urdf");
            let json_path = base.with_extension("json");
            let json = serde_json::to_string(&obj.annotation.rounded())
                .map_err(|e| TwinError::Io(e.to_string()))?;
            std::fs::write(&urdf_path, &obj.urdf)
                .map_err(|e| TwinError::Io(format!("{}: {e}", urdf_path.display())))?;
            std::fs::write(&json_path, json + "\n")
                .map_err(|e| TwinError::Io(format!("{}: {e}", json_path.display())))?;
            written.push(urdf_path);
        }
    }
    Ok(written)
}

/// Load a committed object: its URDF text and annotation.
pub fn load_object(
    assets_dir: &Path,
    split: Split,
    index: usize,
) -> Result<GeneratedObject, TwinError> {
    let sdir = assets_dir.join(split.name());
    let id = format!("{}_{index:03}", split.name());
    let json_path = sdir.join(format!("{id}.json"));
    let json = std::fs::read_to_string(&json_path)
        .map_err(|e| TwinError::Io(format!("{}: {e}", json_path.display())))?;
    let annotation: ObjectAnnotation = serde_json::from_str(&json)
        .map_err(|e| TwinError::Config(format!("{}: {e}", json_path.display())))?;
    let urdf_path = sdir.join(&annotation.urdf);
    let urdf = std::fs::read_to_string(&urdf_path)
        .map_err(|e| TwinError::Io(format!("{}: {e}", urdf_path.display())))?;
    Ok(GeneratedObject { urdf, annotation })
}

/// Number of committed objects in a split (consecutive `<split>_NNN.json` from 000).
pub fn split_len(assets_dir: &Path, split: Split) -> usize {
    let sdir = assets_dir.join(split.name());
    (0..)
        .take_while(|i| sdir.join(format!("{}_{i:03}.json", split.name())).is_file())
        .count()
}

/// Default asset directory (`<workspace>/assets/objects`).
pub fn default_assets_dir() -> PathBuf {
    twinloop_common::repo_root().join("assets/objects")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generation_is_deterministic_and_parses() {
        for split in Split::ALL {
            for i in 0..8 {
                let a = generate(split, i, 7);
                let b = generate(split, i, 7);
                assert_eq!(a.urdf, b.urdf);
                assert_eq!(a.annotation, b.annotation);
                let robot = urdf_rs::read_from_string(&a.urdf).unwrap();
                for p in &a.annotation.parts {
                    assert!(robot.links.iter().any(|l| l.name == p.link), "{}", p.link);
                }
                assert!(a
                    .annotation
                    .parts
                    .iter()
                    .any(|p| p.kind == PartKind::Handle));
            }
        }
    }

    #[test]
    fn committed_assets_match_the_generator() {
        let dir = default_assets_dir();
        for split in Split::ALL {
            assert_eq!(split_len(&dir, split), OBJECTS_PER_SPLIT);
            for i in [0, OBJECTS_PER_SPLIT - 1] {
                let committed = load_object(&dir, split, i).unwrap();
                let fresh = generate(split, i, ASSET_SEED);
                assert_eq!(
                    committed.urdf, fresh.urdf,
                    "{} regenerate with the gen_objects example",
                    fresh.annotation.id
                );
                assert_eq!(committed.annotation, fresh.annotation.rounded());
            }
        }
    }

    #[test]
    fn doors_open_outward() {
        // A positive joint angle must swing the free edge out of the front (+x), for both
        // hinge sides.
        for i in 0..16 {
            let obj = generate(Split::Train, i, 5);
            for p in obj
                .annotation
                .parts
                .iter()
                .filter(|p| p.kind == PartKind::Door)
            {
                let j = p.joint.as_ref().unwrap();
                let frame = PartFrame::from_corners(&p.bbox_link_m).unwrap();
                // Door centre relative to the hinge, in the base frame (door link = hinge).
                let c = frame.pose.translation.vector;
                let rot = UnitQuaternion::from_axis_angle(
                    &nalgebra::Unit::new_normalize(Vector3::from(j.axis)),
                    0.3,
                );
                assert!(
                    (rot * c).x > c.x + 0.01,
                    "{} door opens outward",
                    obj.annotation.id
                );
            }
        }
    }

    #[test]
    fn inter_families_are_not_in_train() {
        for f in Split::HeldoutInter.families() {
            assert!(!Split::Train.families().contains(f));
        }
        // Intra differs from train by instance, not family.
        assert_ne!(
            generate(Split::Train, 0, 1).urdf,
            generate(Split::HeldoutIntra, 0, 1).urdf
        );
    }

    #[test]
    fn part_frame_round_trips() {
        let pose = Isometry3::new(Vector3::new(0.1, -0.2, 0.3), Vector3::new(0.3, -0.5, 0.9));
        let f = PartFrame {
            pose,
            size_m: Vector3::new(0.02, 0.12, 0.03),
        };
        let g = PartFrame::from_corners(&f.corners()).unwrap();
        assert!((g.pose.translation.vector - pose.translation.vector).norm() < 1e-12);
        assert!(g.pose.rotation.angle_to(&pose.rotation) < 1e-9);
        assert!((g.size_m - f.size_m).norm() < 1e-12);
        let c = g.to_canonical(&(pose * Point3::new(0.01, 0.0, 0.0)));
        assert!((c - Point3::new(0.01, 0.0, 0.0)).norm() < 1e-12);
    }
}
