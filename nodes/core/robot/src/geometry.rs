//! URDF collision elements as the checkers use them: primitives as given, meshes as the convex
//! hull of their vertices with the URDF scale applied. The collision model and the fusion
//! self-filter both read links through here, so they agree on every shape.

use crate::mesh::read_vertices;
use crate::model::{pose_to_isometry, UrdfModel};
use nalgebra::{Isometry3, Point3, Vector3};
use parry3d::math::Vector;
use parry3d::shape::{ConvexPolyhedron, Shape};
use std::sync::Arc;
use thiserror::Error;

/// A hull with less volume than this (1 mm^3) is flat or a point: no body.
const MIN_HULL_VOLUME_M3: f64 = 1e-9;

/// A convex polyhedron in its collision element's frame.
#[derive(Debug, Clone)]
pub struct ConvexHull {
    pub(crate) poly: ConvexPolyhedron,
    volume_m3: f64,
}

impl ConvexHull {
    /// The hull of `points`; an error when they span no volume.
    pub fn from_points(points: &[[f64; 3]]) -> Result<Self, String> {
        if let Some(v) = points.iter().flatten().find(|v| !v.is_finite()) {
            return Err(format!("vertex coordinate {v}"));
        }
        let pts: Vec<Vector> = points
            .iter()
            .map(|p| Vector::new(p[0] as f32, p[1] as f32, p[2] as f32))
            .collect();
        let degenerate = || {
            format!(
                "degenerate hull: {} vertices span no volume (flat, a line or a point)",
                points.len()
            )
        };
        let poly = ConvexPolyhedron::from_convex_hull(&pts).ok_or_else(degenerate)?;
        let volume_m3 = poly.mass_properties(1.0).mass() as f64;
        if volume_m3.is_nan() || volume_m3 < MIN_HULL_VOLUME_M3 {
            return Err(degenerate());
        }
        Ok(ConvexHull { poly, volume_m3 })
    }

    pub fn volume_m3(&self) -> f64 {
        self.volume_m3
    }

    pub fn vertices(&self) -> impl Iterator<Item = Point3<f64>> + '_ {
        self.poly
            .points()
            .iter()
            .map(|p| Point3::new(p.x as f64, p.y as f64, p.z as f64))
    }

    /// Corners of the axis-aligned box around the hull.
    pub fn aabb(&self) -> (Point3<f64>, Point3<f64>) {
        self.vertices().fold(
            (
                Point3::from([f64::INFINITY; 3]),
                Point3::from([f64::NEG_INFINITY; 3]),
            ),
            |(lo, hi), p| (lo.inf(&p), hi.sup(&p)),
        )
    }

    /// The faces as half-spaces `[nx, ny, nz, d]`: a point `x` is inside where `n . x <= d`
    /// for every face (`n` the unit outward normal).
    pub fn planes(&self) -> Vec<[f64; 4]> {
        let (points, ids) = (self.poly.points(), self.poly.vertices_adj_to_face());
        self.poly
            .faces()
            .iter()
            .filter_map(|f| {
                let v = points.get(*ids.get(f.first_vertex_or_edge as usize)? as usize)?;
                let n = f.normal;
                Some([n.x, n.y, n.z, n.dot(*v)].map(|c| c as f64))
            })
            .collect()
    }
}

/// One collision element's geometry (lengths in metres, in the element's frame; cylinders and
/// capsules along z).
#[derive(Debug, Clone)]
pub enum CollisionShape {
    Box { half_extents: [f64; 3] },
    Sphere { radius: f64 },
    Cylinder { radius: f64, length: f64 },
    Capsule { radius: f64, length: f64 },
    Hull(Arc<ConvexHull>),
}

/// A mesh collision element that could not be loaded.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("link `{link}`: collision mesh `{filename}`: {reason}")]
pub struct MeshError {
    pub link: String,
    pub filename: String,
    pub reason: String,
}

#[derive(Debug, Clone, PartialEq, Error)]
pub enum GeometryError {
    #[error("link `{link}`: invalid collision geometry: {what}")]
    Invalid { link: String, what: String },
    #[error(transparent)]
    Mesh(#[from] MeshError),
}

/// A link's collision elements: origin in the link frame, and shape.
pub type ElementShapes = Vec<(Isometry3<f64>, CollisionShape)>;

fn primitive(geom: &urdf_rs::Geometry) -> Option<CollisionShape> {
    use urdf_rs::Geometry as G;
    let pos = |v: f64| v.is_finite() && v > 0.0;
    Some(match *geom {
        G::Box { ref size } if size.0.iter().all(|&v| pos(v)) => CollisionShape::Box {
            half_extents: size.0.map(|v| v / 2.0),
        },
        G::Sphere { radius } if pos(radius) => CollisionShape::Sphere { radius },
        G::Cylinder { radius, length } if pos(radius) && pos(length) => {
            CollisionShape::Cylinder { radius, length }
        }
        G::Capsule { radius, length } if pos(radius) && pos(length) => {
            CollisionShape::Capsule { radius, length }
        }
        _ => return None,
    })
}

impl UrdfModel {
    /// The convex hull of the mesh `filename` names, scaled by the URDF `scale`.
    pub fn mesh_hull(&self, filename: &str, scale: Option<[f64; 3]>) -> Result<ConvexHull, String> {
        let s = scale.unwrap_or([1.0; 3]);
        if s.iter().any(|v| !v.is_finite() || *v == 0.0) {
            return Err(format!("scale {s:?} has a zero or non-finite factor"));
        }
        let path = self.locate_mesh(filename)?;
        let points: Vec<[f64; 3]> = read_vertices(&path)?
            .into_iter()
            .map(|p| [p[0] * s[0], p[1] * s[1], p[2] * s[2]])
            .collect();
        ConvexHull::from_points(&points).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// The collision elements of `link`. A mesh that cannot be loaded is an error naming the
    /// link, the file and why; with `allow_missing_meshes` it is left out and returned in the
    /// list of skipped elements instead (for the caller to report).
    pub fn collision_shapes(
        &self,
        link: &urdf_rs::Link,
        allow_missing_meshes: bool,
    ) -> Result<(ElementShapes, Vec<MeshError>), GeometryError> {
        let mut shapes = Vec::new();
        let mut skipped = Vec::new();
        for c in &link.collision {
            let invalid = |what: String| GeometryError::Invalid {
                link: link.name.clone(),
                what,
            };
            let o = &c.origin;
            if !o.xyz.0.iter().chain(&o.rpy.0).all(|v| v.is_finite()) {
                return Err(invalid("origin is not finite".into()));
            }
            let shape = match &c.geometry {
                urdf_rs::Geometry::Mesh { filename, scale } => {
                    match self.mesh_hull(filename, scale.as_ref().map(|s| s.0)) {
                        Ok(h) => CollisionShape::Hull(Arc::new(h)),
                        Err(reason) => {
                            let e = MeshError {
                                link: link.name.clone(),
                                filename: filename.clone(),
                                reason,
                            };
                            if !allow_missing_meshes {
                                return Err(e.into());
                            }
                            skipped.push(e);
                            continue;
                        }
                    }
                }
                g => primitive(g).ok_or_else(|| invalid(format!("{g:?}")))?,
            };
            shapes.push((pose_to_isometry(o), shape));
        }
        Ok((shapes, skipped))
    }
}

/// Bounding sphere of a shape in its element's frame: centre and radius.
pub(crate) fn bounding_sphere(shape: &CollisionShape) -> (Vector3<f64>, f64) {
    match shape {
        CollisionShape::Box { half_extents: h } => (Vector3::zeros(), Vector3::from(*h).norm()),
        CollisionShape::Sphere { radius } => (Vector3::zeros(), *radius),
        CollisionShape::Cylinder { radius, length } => (
            Vector3::zeros(),
            (radius * radius + length * length / 4.0).sqrt(),
        ),
        CollisionShape::Capsule { radius, length } => (Vector3::zeros(), radius + length / 2.0),
        CollisionShape::Hull(h) => {
            let (lo, hi) = h.aabb();
            let c = nalgebra::center(&lo, &hi);
            let r = h.vertices().map(|p| (p - c).norm()).fold(0.0, f64::max);
            (c.coords, r)
        }
    }
}
