//! Synthetic RGB-D frames of known geometry, for tests, benches and demo streams.
//!
//! Each pixel's ray (through the pixel center, the ROS convention) is intersected with planes and
//! posed boxes; the nearest hit gives depth along the optical axis and the surface color.

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

use crate::input::Intrinsics;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Paint {
    Solid([u8; 3]),
    /// Alternating colors in squares of `cell_m`, indexed by the hit's base-frame x and y.
    Checker {
        a: [u8; 3],
        b: [u8; 3],
        cell_m: f64,
    },
}

impl Paint {
    pub fn at(&self, p: &Point3<f64>) -> [u8; 3] {
        match *self {
            Paint::Solid(c) => c,
            Paint::Checker { a, b, cell_m } => {
                let i = (p.x / cell_m).floor() as i64 + (p.y / cell_m).floor() as i64;
                if i.rem_euclid(2) == 0 {
                    a
                } else {
                    b
                }
            }
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Surface {
    /// Infinite plane through `point` with `normal`.
    Plane {
        point: Point3<f64>,
        normal: Vector3<f64>,
        paint: Paint,
    },
    /// Box of `half_extents_m` about the origin of `pose`.
    Cuboid {
        pose: Isometry3<f64>,
        half_extents_m: Vector3<f64>,
        paint: Paint,
    },
}

impl Surface {
    /// Ray parameter of the first hit with `t > 1e-9` (ray `o + t d`).
    fn hit(&self, o: &Point3<f64>, d: &Vector3<f64>) -> Option<f64> {
        match self {
            Surface::Plane { point, normal, .. } => {
                let den = d.dot(normal);
                if den.abs() < 1e-12 {
                    return None;
                }
                let t = (point - o).dot(normal) / den;
                (t > 1e-9).then_some(t)
            }
            Surface::Cuboid {
                pose,
                half_extents_m: h,
                ..
            } => {
                let lo_o = pose.inverse_transform_point(o);
                let ld = pose.inverse_transform_vector(d);
                let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
                for a in 0..3 {
                    if ld[a].abs() < 1e-15 {
                        if lo_o[a].abs() > h[a] {
                            return None;
                        }
                        continue;
                    }
                    let (ta, tb) = ((-h[a] - lo_o[a]) / ld[a], (h[a] - lo_o[a]) / ld[a]);
                    t0 = t0.max(ta.min(tb));
                    t1 = t1.min(ta.max(tb));
                }
                if t0 > t1 {
                    return None;
                }
                if t0 > 1e-9 {
                    Some(t0)
                } else if t1 > 1e-9 {
                    Some(t1)
                } else {
                    None
                }
            }
        }
    }

    /// Distance from `p` to this surface (not the solid).
    pub fn distance(&self, p: &Point3<f64>) -> f64 {
        match self {
            Surface::Plane { point, normal, .. } => (p - point).dot(&normal.normalize()).abs(),
            Surface::Cuboid {
                pose,
                half_extents_m: h,
                ..
            } => {
                let l = pose.inverse_transform_point(p);
                let q = l.coords.abs() - h;
                let outside = q.map(|v| v.max(0.0)).norm();
                let inside = q.max().min(0.0);
                (outside + inside).abs()
            }
        }
    }

    pub fn paint(&self) -> &Paint {
        match self {
            Surface::Plane { paint, .. } | Surface::Cuboid { paint, .. } => paint,
        }
    }
}

/// A rendered view: depth in metres along the optical axis (NaN where nothing is hit), rgb8.
#[derive(Debug, Clone, PartialEq)]
pub struct Rendered {
    pub intrinsics: Intrinsics,
    pub base_t_optical: Isometry3<f64>,
    pub depth_m: Vec<f32>,
    pub rgb: Vec<[u8; 3]>,
}

impl Rendered {
    /// `16UC1` bytes (millimetres, rounded; 0 = no return), step `2 * width`.
    pub fn depth_16uc1(&self) -> Vec<u8> {
        self.depth_m
            .iter()
            .flat_map(|&d| {
                let mm = if d.is_finite() {
                    (d * 1000.0).round().clamp(0.0, 65535.0) as u16
                } else {
                    0
                };
                mm.to_le_bytes()
            })
            .collect()
    }
    /// `32FC1` bytes (metres; NaN = no return), step `4 * width`.
    pub fn depth_32fc1(&self) -> Vec<u8> {
        self.depth_m.iter().flat_map(|d| d.to_le_bytes()).collect()
    }
    pub fn rgb8(&self) -> Vec<u8> {
        self.rgb.iter().flatten().copied().collect()
    }
    pub fn bgr8(&self) -> Vec<u8> {
        self.rgb.iter().flat_map(|c| [c[2], c[1], c[0]]).collect()
    }
}

/// Planes and boxes to render.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Scene {
    pub surfaces: Vec<Surface>,
}

impl Scene {
    pub fn render(&self, intrinsics: Intrinsics, base_t_optical: Isometry3<f64>) -> Rendered {
        let (w, h) = (intrinsics.width as usize, intrinsics.height as usize);
        let mut depth_m = Vec::with_capacity(w * h);
        let mut rgb = Vec::with_capacity(w * h);
        let o = Point3::from(base_t_optical.translation.vector);
        for v in 0..h {
            for u in 0..w {
                // Optical ray with unit z, so the ray parameter is the depth.
                let ray = Vector3::new(
                    (u as f64 - intrinsics.cx) / intrinsics.fx,
                    (v as f64 - intrinsics.cy) / intrinsics.fy,
                    1.0,
                );
                let d = base_t_optical.rotation * ray;
                let best = self
                    .surfaces
                    .iter()
                    .filter_map(|s| s.hit(&o, &d).map(|t| (t, s)))
                    .min_by(|a, b| a.0.total_cmp(&b.0));
                match best {
                    Some((t, s)) => {
                        depth_m.push(t as f32);
                        rgb.push(s.paint().at(&(o + d * t)));
                    }
                    None => {
                        depth_m.push(f32::NAN);
                        rgb.push([0, 0, 0]);
                    }
                }
            }
        }
        Rendered {
            intrinsics,
            base_t_optical,
            depth_m,
            rgb,
        }
    }

    /// Distance from `p` to the nearest surface.
    pub fn distance(&self, p: &Point3<f64>) -> f64 {
        self.surfaces
            .iter()
            .map(|s| s.distance(p))
            .fold(f64::INFINITY, f64::min)
    }
}

/// Pose of a REP-103 optical frame (z forward, x right, y down) at `eye` looking at `target`,
/// with `up` pointing up in the image.
pub fn look_at(eye: Point3<f64>, target: Point3<f64>, up: Vector3<f64>) -> Isometry3<f64> {
    let z = (target - eye).normalize();
    let down = -up;
    let y = (down - z * down.dot(&z)).normalize();
    let x = y.cross(&z);
    let m = nalgebra::Matrix3::from_columns(&[x, y, z]);
    let r = UnitQuaternion::from_matrix(&m);
    Isometry3::from_parts(Translation3::from(eye.coords), r)
}

/// RealSense-D435-like 640x480 color intrinsics.
pub fn d435_640x480() -> Intrinsics {
    Intrinsics::realsense(640, 480)
}

/// The PartManip-style camera rig around an object at `center`: one above looking down, two on
/// either side (in base-frame y) looking at it, slightly from above.
pub fn partmanip_rig(center: Point3<f64>) -> [Isometry3<f64>; 3] {
    let z = Vector3::z();
    [
        look_at(center + Vector3::new(-0.15, 0.0, 1.1), center, Vector3::x()),
        look_at(center + Vector3::new(0.35, 0.9, 0.5), center, z),
        look_at(center + Vector3::new(0.35, -0.9, 0.5), center, z),
    ]
}

/// A floor with a checker pattern and a cabinet-like box with a handle: the bench and test scene.
pub fn cabinet_scene() -> (Scene, Point3<f64>) {
    let center = Point3::new(0.7, 0.0, 0.3);
    let id = |x: f64, y: f64, z: f64| Isometry3::translation(x, y, z);
    let scene = Scene {
        surfaces: vec![
            Surface::Plane {
                point: Point3::origin(),
                normal: Vector3::z(),
                paint: Paint::Checker {
                    a: [200, 200, 200],
                    b: [60, 60, 60],
                    cell_m: 0.1,
                },
            },
            Surface::Cuboid {
                pose: id(0.75, 0.0, 0.3),
                half_extents_m: Vector3::new(0.2, 0.25, 0.3),
                paint: Paint::Solid([180, 40, 40]),
            },
            Surface::Cuboid {
                pose: id(0.54, 0.0, 0.45),
                half_extents_m: Vector3::new(0.01, 0.08, 0.012),
                paint: Paint::Solid([30, 160, 60]),
            },
        ],
    };
    (scene, center)
}

/// The three 640x480 views of [`cabinet_scene`] used by the bench and the speed comparison.
pub fn bench_views() -> Vec<Rendered> {
    let (scene, center) = cabinet_scene();
    partmanip_rig(center)
        .iter()
        .map(|pose| scene.render(d435_640x480(), *pose))
        .collect()
}

/// The bench's crop box around the cabinet with a margin of floor (about 50k voxels of 5 mm).
/// Its odd corner keeps the box faces off voxel boundaries, here and in Open3D's grid (which
/// starts half a voxel below the cropped cloud), so both count about the same voxels.
pub fn bench_config() -> crate::FusionConfig {
    crate::FusionConfig {
        workspace_min_m: [0.4013, -0.4013, -0.0125],
        workspace_max_m: [1.05, 0.4, 0.75],
        ..crate::FusionConfig::default()
    }
}

/// Owned 16UC1 + rgb8 message bytes of a view, as a camera driver would publish them.
#[derive(Debug, Clone)]
pub struct ViewMessages {
    pub depth: Vec<u8>,
    pub color: Vec<u8>,
    pub view: Rendered,
}

impl ViewMessages {
    pub fn new(view: Rendered) -> Self {
        ViewMessages {
            depth: view.depth_16uc1(),
            color: view.rgb8(),
            view,
        }
    }

    /// Validates the bytes like the adapter does and pairs them into a frame.
    pub fn frame<'a>(
        &'a self,
        frame_id: &'a str,
        stamp_ns: i64,
    ) -> Result<crate::CameraFrame<'a>, crate::InputError> {
        let k = &self.view.intrinsics;
        let raw = |encoding, bpp: u32, data| crate::RawImage {
            width: k.width,
            height: k.height,
            encoding,
            is_bigendian: 0,
            step: k.width * bpp,
            data,
            frame_id,
        };
        let depth = crate::validate_depth(&raw("16UC1", 2, &self.depth))?;
        let color = crate::validate_color(&raw("rgb8", 3, &self.color))?;
        let intr = crate::validate_camera_info(k.width, k.height, &k.k(), frame_id)?;
        crate::CameraFrame::new(depth, color, intr, self.view.base_t_optical, stamp_ns)
    }
}
