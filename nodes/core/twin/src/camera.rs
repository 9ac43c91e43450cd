//! Ray-cast RGB-D cameras. Poses are optical frames (REP-103: z forward, x right, y down)
//! in the base frame `panda_link0`. Depth is z-depth in millimetres (u16, 0 = no return),
//! aligned to the colour image (one ray per pixel gives both).

use crate::shapes::{curved_hit, RayShape, Shape};
use crate::TwinError;
use nalgebra::{Isometry3, Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Intrinsics {
    pub width_px: u32,
    pub height_px: u32,
    pub fx_px: f64,
    pub fy_px: f64,
    pub cx_px: f64,
    pub cy_px: f64,
}

impl Intrinsics {
    /// RealSense D435-like colour intrinsics scaled to `width x height` (69 deg horizontal FOV).
    pub fn realsense(width_px: u32, height_px: u32) -> Intrinsics {
        let f = width_px as f64 * 615.0 / 640.0;
        Intrinsics {
            width_px,
            height_px,
            fx_px: f,
            fy_px: f,
            cx_px: width_px as f64 / 2.0,
            cy_px: height_px as f64 / 2.0,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DepthNoise {
    /// Depth noise standard deviation at 1 m; grows with z^2 as on stereo depth cameras.
    pub sigma_at_1m_m: f64,
    /// Probability that a pixel returns no depth (0).
    pub dropout_prob: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraConfig {
    pub name: String,
    pub intrinsics: Intrinsics,
    /// Optical frame position in `panda_link0`, metres.
    pub position_m: [f64; 3],
    /// Optical frame orientation in `panda_link0`, quaternion x, y, z, w.
    pub orientation_xyzw: [f64; 4],
    pub min_range_m: f64,
    pub max_range_m: f64,
    #[serde(default)]
    pub noise: Option<DepthNoise>,
}

impl CameraConfig {
    pub fn validate(&self) -> Result<(), TwinError> {
        let i = &self.intrinsics;
        let bad = |m: &str| Err(TwinError::Config(format!("camera {}: {m}", self.name)));
        if i.width_px == 0 || i.height_px == 0 || i.width_px > 1920 || i.height_px > 1080 {
            return bad("resolution must be 1..1920 x 1..1080");
        }
        if ![i.fx_px, i.fy_px, i.cx_px, i.cy_px]
            .iter()
            .all(|x| x.is_finite())
            || i.fx_px <= 0.0
            || i.fy_px <= 0.0
        {
            return bad("intrinsics must be finite with fx, fy > 0");
        }
        if !self
            .position_m
            .iter()
            .chain(&self.orientation_xyzw)
            .all(|x| x.is_finite())
        {
            return bad("pose must be finite");
        }
        let qn: f64 = self
            .orientation_xyzw
            .iter()
            .map(|x| x * x)
            .sum::<f64>()
            .sqrt();
        if (qn - 1.0).abs() > 1e-3 {
            return bad("orientation_xyzw must be a unit quaternion");
        }
        if !(self.min_range_m >= 0.0
            && self.max_range_m > self.min_range_m
            && self.max_range_m <= 65.0)
        {
            return bad("need 0 <= min_range_m < max_range_m <= 65");
        }
        if let Some(n) = &self.noise {
            if !(n.sigma_at_1m_m >= 0.0
                && n.sigma_at_1m_m < 1.0
                && (0.0..=1.0).contains(&n.dropout_prob))
            {
                return bad("noise: sigma_at_1m_m in [0, 1), dropout_prob in [0, 1]");
            }
        }
        Ok(())
    }

    /// Optical frame pose in the base frame.
    pub fn pose(&self) -> Isometry3<f64> {
        let [x, y, z, w] = self.orientation_xyzw;
        Isometry3::from_parts(
            Translation3::new(self.position_m[0], self.position_m[1], self.position_m[2]),
            UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, x, y, z)),
        )
    }

    /// A camera at `eye` looking at `target` (optical frame, image "up" towards `up`).
    pub fn looking_at(
        name: &str,
        intrinsics: Intrinsics,
        eye: [f64; 3],
        target: [f64; 3],
        up: [f64; 3],
    ) -> CameraConfig {
        let q = optical_look_at(
            &Point3::from(eye),
            &Point3::from(target),
            &Vector3::from(up),
        );
        let c = q.coords;
        CameraConfig {
            name: name.into(),
            intrinsics,
            position_m: eye,
            orientation_xyzw: [c.x, c.y, c.z, c.w],
            min_range_m: 0.1,
            max_range_m: 10.0,
            noise: None,
        }
    }
}

/// Rotation of an optical frame at `eye` with z towards `target` and -y towards `up`.
pub fn optical_look_at(
    eye: &Point3<f64>,
    target: &Point3<f64>,
    up: &Vector3<f64>,
) -> UnitQuaternion<f64> {
    let z = (target - eye).try_normalize(1e-12).unwrap_or(Vector3::x());
    let mut x = z.cross(up);
    if x.norm() < 1e-9 {
        // Looking along `up`: pick any perpendicular image x axis.
        x = z.cross(&Vector3::x());
    }
    let x = x.normalize();
    let y = z.cross(&x);
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(Matrix3::from_columns(
        &[x, y, z],
    )))
}

/// PartManip-style rig around an object centred at `target` (base frame): one camera above
/// looking down, two at either side of the object looking at it.
pub fn default_rig(target: [f64; 3], intrinsics: Intrinsics) -> Vec<CameraConfig> {
    let [x, y, z] = target;
    vec![
        // Image up = base +x: the top of the image points away from the robot.
        CameraConfig::looking_at(
            "top",
            intrinsics,
            [x - 0.05, y, z + 1.3],
            target,
            [1.0, 0.0, 0.0],
        ),
        CameraConfig::looking_at(
            "left",
            intrinsics,
            [x - 0.55, y + 0.75, z + 0.55],
            target,
            [0.0, 0.0, 1.0],
        ),
        CameraConfig::looking_at(
            "right",
            intrinsics,
            [x - 0.55, y - 0.75, z + 0.55],
            target,
            [0.0, 0.0, 1.0],
        ),
    ]
}

/// One primitive to render, posed in the base frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderPrimitive {
    pub pose: Isometry3<f64>,
    pub shape: Shape,
    pub color: [u8; 3],
}

#[derive(Clone, Debug, PartialEq)]
pub struct RgbdFrame {
    pub width: u32,
    pub height: u32,
    /// Row-major rgb8.
    pub rgb: Vec<u8>,
    /// Row-major z-depth in millimetres, 0 = no return; aligned to `rgb`.
    pub depth_mm: Vec<u16>,
}

const TILE: usize = 16;
const BACKGROUND: [u8; 3] = [40, 44, 52];

impl Prepared {
    /// Camera ray (a, b, 1) in the shape frame.
    #[inline]
    fn dir(&self, a: f32, b: f32) -> [f32; 3] {
        let m = &self.rot;
        [
            m[0][0] * a + m[0][1] * b + m[0][2],
            m[1][0] * a + m[1][1] * b + m[1][2],
            m[2][0] * a + m[2][1] * b + m[2][2],
        ]
    }
}

struct Prepared {
    shape: RayShape,
    /// Camera -> shape rotation (row-major) and camera origin in the shape frame.
    rot: [[f32; 3]; 3],
    origin: [f32; 3],
    color: [f32; 3],
    z_min: f32,
}

/// Render one camera. `threads` >= 1 splits tile rows across scoped threads.
pub fn render(
    cam: &CameraConfig,
    scene: &[RenderPrimitive],
    threads: usize,
    noise_seed: u64,
) -> Result<RgbdFrame, TwinError> {
    render_with(cam, scene, threads, noise_seed, BAND, true, None)
}

/// [`render`] for a camera that renders a sequence of frames: tiles whose candidate primitives
/// did not change since the frame in `cache` are copied from it, not ray-cast again. The image
/// is bit-identical to [`render`]'s (a tile's pixels depend only on its candidates, in order).
/// Fixed cameras over a scene where only the arm and one part move re-cast a fraction of it.
pub fn render_cached(
    cam: &CameraConfig,
    scene: &[RenderPrimitive],
    threads: usize,
    noise_seed: u64,
    cache: &mut RenderCache,
) -> Result<RgbdFrame, TwinError> {
    render_with(cam, scene, threads, noise_seed, BAND, true, Some(cache))
}

const BAND: BandFn = |c, ty, rgb, depth| c.band(ty, rgb, depth);

/// One camera's last frame for [`render_cached`]: its config and scene, each tile's candidates
/// (scene indices, in test order) and the image before noise.
#[derive(Clone, Debug, Default)]
pub struct RenderCache {
    cam: Option<CameraConfig>,
    scene: Vec<RenderPrimitive>,
    tiles: Vec<Vec<u32>>,
    rgb: Vec<u8>,
    depth_mm: Vec<u16>,
    tiles_cast: usize,
}

impl RenderCache {
    /// Tiles ray-cast for the last frame, and tiles in the image.
    pub fn last_tiles_cast(&self) -> (usize, usize) {
        (self.tiles_cast, self.tiles.len())
    }
}

type BandFn = fn(&Ctx<'_>, usize, &mut [u8], &mut [u16]);

fn render_with(
    cam: &CameraConfig,
    scene: &[RenderPrimitive],
    threads: usize,
    noise_seed: u64,
    band: BandFn,
    cull_curved: bool,
    mut cache: Option<&mut RenderCache>,
) -> Result<RgbdFrame, TwinError> {
    cam.validate()?;
    let k = cam.intrinsics;
    let (w, h) = (k.width_px as usize, k.height_px as usize);
    let cam_inv = cam.pose().inverse();
    let near = cam.min_range_m.max(1e-3);
    let tiles_x = w.div_ceil(TILE);
    let tiles_y = h.div_ceil(TILE);
    let cones: Vec<TileCone> = (0..tiles_x * tiles_y)
        .map(|t| TileCone::new(&k, t % tiles_x, t / tiles_x))
        .collect();
    let mut prepared = Vec::with_capacity(scene.len());
    // Scene index of each prepared primitive.
    let mut scene_of: Vec<u32> = Vec::with_capacity(scene.len());
    let mut tile_lists: Vec<Vec<u32>> = vec![vec![]; tiles_x * tiles_y];
    for (si, prim) in scene.iter().enumerate() {
        if !prim.shape.is_valid() {
            continue;
        }
        let in_cam = cam_inv * prim.pose;
        if !in_cam.translation.vector.iter().all(|x| x.is_finite()) {
            continue;
        }
        let he = prim.shape.half_extents();
        let (mut u0, mut v0, mut u1, mut v1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
        let mut z_min = f64::MAX;
        let mut z_max = f64::MIN;
        let mut crosses_near = false;
        for c in 0..8 {
            let s = |b: usize| if c >> b & 1 == 1 { 1.0 } else { -1.0 };
            let p = in_cam * Point3::new(s(0) * he.x, s(1) * he.y, s(2) * he.z);
            z_min = z_min.min(p.z);
            z_max = z_max.max(p.z);
            if p.z <= near {
                crosses_near = true;
                continue;
            }
            let u = k.fx_px * p.x / p.z + k.cx_px;
            let v = k.fy_px * p.y / p.z + k.cy_px;
            u0 = u0.min(u);
            v0 = v0.min(v);
            u1 = u1.max(u);
            v1 = v1.max(v);
        }
        if z_max <= near || z_min > cam.max_range_m {
            continue;
        }
        let (tx0, ty0, tx1, ty1) = if crosses_near {
            (0, 0, tiles_x - 1, tiles_y - 1)
        } else {
            if u1 < 0.0 || v1 < 0.0 || u0 >= w as f64 || v0 >= h as f64 {
                continue;
            }
            let t = |x: f64, n: usize| ((x.max(0.0) as usize) / TILE).min(n - 1);
            (
                t(u0, tiles_x),
                t(v0, tiles_y),
                t(u1, tiles_x),
                t(v1, tiles_y),
            )
        };
        let shape_from_cam = in_cam.inverse();
        let r = shape_from_cam.rotation.to_rotation_matrix();
        let m = r.matrix();
        let o = shape_from_cam.translation.vector;
        let idx = prepared.len() as u32;
        prepared.push(Prepared {
            shape: RayShape::from(&prim.shape),
            rot: [0, 1, 2].map(|i| [m[(i, 0)] as f32, m[(i, 1)] as f32, m[(i, 2)] as f32]),
            origin: [o.x as f32, o.y as f32, o.z as f32],
            color: prim.color.map(|c| c as f32),
            z_min: z_min.max(0.0) as f32,
        });
        scene_of.push(si as u32);
        // A sphere, cylinder or capsule: within its screen box, only the tiles whose cone of
        // rays it can reach (an arm link seen at a slant covers a thin diagonal of its box).
        let segment = prim
            .shape
            .bounding_capsule()
            .filter(|_| cull_curved)
            .map(|(hl, r)| {
                (
                    in_cam * Point3::new(0.0, 0.0, -hl),
                    in_cam * Point3::new(0.0, 0.0, hl),
                    r,
                )
            });
        for ty in ty0..=ty1 {
            for tx in tx0..=tx1 {
                let t = ty * tiles_x + tx;
                if let Some((p0, p1, r)) = &segment {
                    if cones.get(t).is_some_and(|c| c.misses_capsule(p0, p1, *r)) {
                        continue;
                    }
                }
                if let Some(l) = tile_lists.get_mut(t) {
                    l.push(idx);
                }
            }
        }
    }
    for l in &mut tile_lists {
        l.sort_by(|a, b| {
            prepared[*a as usize]
                .z_min
                .total_cmp(&prepared[*b as usize].z_min)
        });
    }

    // Tiles to cast: all, or (with a cache of this camera and a scene of the same length)
    // those whose candidates differ from the cached frame's or include a changed primitive.
    let reuse = cache.as_ref().is_some_and(|c| {
        c.cam.as_ref() == Some(cam)
            && c.scene.len() == scene.len()
            && c.tiles.len() == tile_lists.len()
            && c.depth_mm.len() == w * h
    });
    let dirty: Vec<bool> = match &cache {
        Some(c) if reuse => {
            let changed: Vec<bool> = scene.iter().zip(&c.scene).map(|(a, b)| a != b).collect();
            tile_lists
                .iter()
                .zip(&c.tiles)
                .map(|(new, old)| {
                    new.len() != old.len()
                        || new
                            .iter()
                            .zip(old)
                            .any(|(&p, &s)| scene_of[p as usize] != s || changed[s as usize])
                })
                .collect()
        }
        _ => vec![true; tile_lists.len()],
    };
    // Cast into the cached image itself (its other tiles are already right); the frame
    // returned is one copy of it.
    let (mut rgb, mut depth) = match cache.as_deref_mut() {
        Some(c) if reuse => (std::mem::take(&mut c.rgb), std::mem::take(&mut c.depth_mm)),
        _ => (vec![0u8; w * h * 3], vec![0u16; w * h]),
    };
    // Bands of tile rows holding a tile to cast, handed out one at a time: the cast tiles of a
    // cached frame gather where the arm is, so fixed shares would leave a thread idle.
    let work: Vec<(usize, &mut [u8], &mut [u16])> = rgb
        .chunks_mut(TILE * w * 3)
        .zip(depth.chunks_mut(TILE * w))
        .enumerate()
        .filter(|(ty, _)| {
            dirty[ty * tiles_x..((ty + 1) * tiles_x).min(dirty.len())].contains(&true)
        })
        .map(|(ty, (c, d))| (ty, c, d))
        .collect();
    let threads = threads.max(1).min(work.len().max(1));
    let queue = std::sync::Mutex::new(work.into_iter());
    let ctx = Ctx {
        k,
        w,
        tiles_x,
        prepared: &prepared,
        tiles: &tile_lists,
        dirty: &dirty,
        near: near as f32,
        far: cam.max_range_m as f32,
    };
    let run = || loop {
        // A poisoned lock only means another band panicked; its bands are still valid.
        let next = queue.lock().unwrap_or_else(|e| e.into_inner()).next();
        let Some((ty, c, d)) = next else { break };
        band(&ctx, ty, c, d);
    };
    std::thread::scope(|s| {
        for _ in 1..threads {
            s.spawn(run);
        }
        run();
    });
    if let Some(c) = cache {
        c.tiles_cast = dirty.iter().filter(|d| **d).count();
        c.tiles = tile_lists
            .iter()
            .map(|l| l.iter().map(|&p| scene_of[p as usize]).collect())
            .collect();
        c.cam = Some(cam.clone());
        c.scene.clear();
        c.scene.extend_from_slice(scene);
        c.rgb = rgb.clone();
        c.depth_mm = depth.clone();
    }
    if let Some(n) = cam.noise {
        apply_noise(&mut depth, &n, noise_seed);
    }
    Ok(RgbdFrame {
        width: k.width_px,
        height: k.height_px,
        rgb,
        depth_mm: depth,
    })
}

/// The rays of one tile lie in a circular cone about its centre ray: unit axis and half-angle.
struct TileCone {
    axis: Vector3<f64>,
    cos: f64,
    sin: f64,
}

impl TileCone {
    fn new(k: &Intrinsics, tx: usize, ty: usize) -> TileCone {
        // Ray (a, b, 1) through pixel-edge coordinates (the pixel centres lie inside).
        let ray = |u: f64, v: f64| {
            Vector3::new((u - k.cx_px) / k.fx_px, (v - k.cy_px) / k.fy_px, 1.0).normalize()
        };
        let (u0, v0) = ((tx * TILE) as f64, (ty * TILE) as f64);
        let t = TILE as f64;
        let axis = ray(u0 + t / 2.0, v0 + t / 2.0);
        let cos = [(0.0, 0.0), (t, 0.0), (0.0, t), (t, t)]
            .iter()
            .map(|(du, dv)| axis.dot(&ray(u0 + du, v0 + dv)))
            .fold(1.0f64, f64::min)
            .clamp(0.0, 1.0);
        TileCone {
            axis,
            cos,
            sin: (1.0 - cos * cos).sqrt(),
        }
    }

    /// True when no point of the capsule (segment p0-p1 in the camera frame, radius r) is in
    /// the cone. A point at depth t along the axis and distance rho from it is at least
    /// rho cos - t sin from the cone, so the segment's smallest rho and largest t bound every
    /// point of it from below; a margin covers the f32 ray-caster's rounding.
    fn misses_capsule(&self, p0: &Point3<f64>, p1: &Point3<f64>, r: f64) -> bool {
        let (t0, t1) = (p0.coords.dot(&self.axis), p1.coords.dot(&self.axis));
        let u = p0.coords - self.axis * t0;
        let v = (p1.coords - self.axis * t1) - u;
        let vv = v.norm_squared();
        let s = if vv > 0.0 {
            (-u.dot(&v) / vv).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let rho_min = (u + v * s).norm();
        let bound = rho_min * self.cos - t0.max(t1) * self.sin;
        bound.is_finite() && bound > r + 1e-4
    }
}

struct Ctx<'a> {
    k: Intrinsics,
    w: usize,
    tiles_x: usize,
    prepared: &'a [Prepared],
    tiles: &'a [Vec<u32>],
    /// Tiles to cast; the others keep the pixels already in the buffer.
    dirty: &'a [bool],
    near: f32,
    far: f32,
}

/// Per-tile hit buffers, rows of `TILE` pixels (columns past the image edge are computed and
/// ignored, so every row loop has the same fixed, vectorisable length).
struct TileHits {
    best: [[f32; TILE]; TILE],
    id: [[u32; TILE]; TILE],
    /// Box hits: `2 * axis + (d[axis] > 0)`, the face normal is -/+ that axis; `NORMAL_STORED`:
    /// the normal is in `normal`.
    face: [[u32; TILE]; TILE],
    normal: [[[f32; 3]; TILE]; TILE],
}

const NORMAL_STORED: u32 = 6;

impl TileHits {
    fn new() -> Box<TileHits> {
        Box::new(TileHits {
            best: [[f32::INFINITY; TILE]; TILE],
            id: [[u32::MAX; TILE]; TILE],
            face: [[0; TILE]; TILE],
            normal: [[[0.0; 3]; TILE]; TILE],
        })
    }

    #[inline]
    fn normal(&self, r: usize, c: usize) -> [f32; 3] {
        let f = self.face[r][c];
        if f >= NORMAL_STORED {
            return self.normal[r][c];
        }
        let mut n = [0.0; 3];
        n[(f >> 1) as usize] = if f & 1 == 1 { -1.0 } else { 1.0 };
        n
    }
}

/// The camera rays (a, b, 1) of a tile's pixels in a shape frame: (m0 a + m1 b) + m2 per row of
/// the rotation m, the a products shared down the columns and the b products along a row (the
/// same operations as `Prepared::dir`, so the same bits).
struct TileRays<'a> {
    m: &'a [[f32; 3]; 3],
    ma: [[f32; TILE]; 3],
}

impl<'a> TileRays<'a> {
    #[inline(always)]
    fn new(m: &'a [[f32; 3]; 3], as_: &[f32; TILE]) -> Self {
        let ma = std::array::from_fn(|i| std::array::from_fn(|c| m[i][0] * as_[c]));
        TileRays { m, ma }
    }

    /// The b products of one pixel row.
    #[inline(always)]
    fn row(&self, b: f32) -> [f32; 3] {
        let m = self.m;
        [m[0][1] * b, m[1][1] * b, m[2][1] * b]
    }

    #[inline(always)]
    fn dir(&self, mb: &[f32; 3], c: usize) -> [f32; 3] {
        let (m, ma) = (self.m, &self.ma);
        [
            ma[0][c] + mb[0] + m[0][2],
            ma[1][c] + mb[1] + m[1][2],
            ma[2][c] + mb[2] + m[2][2],
        ]
    }
}

/// Slab test of one box against every pixel of a tile, branch-free so that the column loop
/// vectorises: per pixel the nearest positive entry `tmin` wins if it beats the tile's best.
/// Same operations, in the same order, as a per-pixel scalar slab test (bit-identical).
#[inline(always)]
fn box_tile(
    p: &Prepared,
    h: [f32; 3],
    pi: u32,
    as_: &[f32; TILE],
    bs: &[f32],
    hits: &mut TileHits,
) {
    let m = &p.rot;
    let o = p.origin;
    let lo = [-h[0] - o[0], -h[1] - o[1], -h[2] - o[2]];
    let hi = [h[0] - o[0], h[1] - o[1], h[2] - o[2]];
    let rays = TileRays::new(m, as_);
    for (r, &b) in bs.iter().enumerate().take(TILE) {
        let mb = rays.row(b);
        let best = &mut hits.best[r];
        let id = &mut hits.id[r];
        let face = &mut hits.face[r];
        for c in 0..TILE {
            let d = rays.dir(&mb, c);
            let mut tn = [0.0f32; 3];
            let mut tf = [0.0f32; 3];
            for i in 0..3 {
                let inv = 1.0 / d[i];
                let t0 = lo[i] * inv;
                let t1 = hi[i] * inv;
                tn[i] = t0.min(t1);
                tf[i] = t0.max(t1);
            }
            let tmin = tn[0].max(tn[1]).max(tn[2]);
            let tmax = tf[0].min(tf[1]).min(tf[2]);
            let hit = (tmin <= tmax) & (tmin > 0.0) & (tmin < best[c]);
            // The entry face: the axis whose slab is entered last (first on ties).
            let x_last = (tn[0] >= tn[1]) & (tn[0] >= tn[2]);
            let y_last = tn[1] >= tn[2];
            let f = if x_last {
                (d[0] > 0.0) as u32
            } else if y_last {
                2 + (d[1] > 0.0) as u32
            } else {
                4 + (d[2] > 0.0) as u32
            };
            best[c] = if hit { tmin } else { best[c] };
            id[c] = if hit { pi } else { id[c] };
            face[c] = if hit { f } else { face[c] };
        }
    }
}

/// A sphere, cylinder or capsule against every pixel of a tile, as [`box_tile`] does a box: the
/// same rays and the same intersection as the scalar `ray_hit` (bit-identical), a whole row of
/// the tile per loop.
#[inline(always)]
fn curved_tile(p: &Prepared, pi: u32, as_: &[f32; TILE], bs: &[f32], hits: &mut TileHits) {
    let rays = TileRays::new(&p.rot, as_);
    for (r, &b) in bs.iter().enumerate().take(TILE) {
        let mb = rays.row(b);
        let best = &mut hits.best[r];
        let id = &mut hits.id[r];
        let face = &mut hits.face[r];
        let normal = &mut hits.normal[r];
        for c in 0..TILE {
            let d = rays.dir(&mb, c);
            let (ok, t, n) = curved_hit(p.shape, p.origin, d);
            let hit = ok & (t < best[c]);
            best[c] = if hit { t } else { best[c] };
            id[c] = if hit { pi } else { id[c] };
            face[c] = if hit { NORMAL_STORED } else { face[c] };
            normal[c] = if hit { n } else { normal[c] };
        }
    }
}

impl Ctx<'_> {
    /// Render one band of tile rows (AVX2 where the CPU has it: the same IEEE operations, so
    /// the same image, just more pixels per instruction).
    fn band(&self, ty: usize, rgb: &mut [u8], depth: &mut [u16]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2 (checked above).
            unsafe { self.band_avx2(ty, rgb, depth) };
            return;
        }
        self.band_impl(ty, rgb, depth)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn band_avx2(&self, ty: usize, rgb: &mut [u8], depth: &mut [u16]) {
        self.band_impl(ty, rgb, depth)
    }

    /// Primitive-major per tile: each candidate is tested against all pixels of the tile in
    /// one loop, keeping the nearest hit per pixel; candidates are sorted by their nearest
    /// possible depth, so the loop stops once no pixel can get closer.
    #[inline(always)]
    fn band_impl(&self, ty: usize, rgb: &mut [u8], depth: &mut [u16]) {
        let (fx, fy, cx, cy) = (
            self.k.fx_px as f32,
            self.k.fy_px as f32,
            self.k.cx_px as f32,
            self.k.cy_px as f32,
        );
        let rows = (depth.len() / self.w).min(TILE);
        let mut hits = TileHits::new();
        let bs: Vec<f32> = (0..rows)
            .map(|r| ((ty * TILE + r) as f32 + 0.5 - cy) / fy)
            .collect();
        for tx in 0..self.tiles_x {
            if !self
                .dirty
                .get(ty * self.tiles_x + tx)
                .copied()
                .unwrap_or(true)
            {
                continue;
            }
            let list = self
                .tiles
                .get(ty * self.tiles_x + tx)
                .map(|l| l.as_slice())
                .unwrap_or(&[]);
            let x0 = tx * TILE;
            let tw = (x0 + TILE).min(self.w).saturating_sub(x0);
            let as_: [f32; TILE] = std::array::from_fn(|c| ((x0 + c) as f32 + 0.5 - cx) / fx);
            for r in 0..rows {
                hits.best[r] = [f32::INFINITY; TILE];
                hits.id[r] = [u32::MAX; TILE];
            }
            let mut tile_far = f32::INFINITY;
            for &pi in list {
                let Some(p) = self.prepared.get(pi as usize) else {
                    continue;
                };
                if p.z_min >= tile_far {
                    break;
                }
                match p.shape {
                    RayShape::Box(h) => box_tile(p, h, pi, &as_, &bs, &mut hits),
                    _ => curved_tile(p, pi, &as_, &bs, &mut hits),
                }
                // The farthest hit of the tile (columns past the image edge left out), per
                // column first so that it vectorises; hits are never NaN.
                let mut far = [0.0f32; TILE];
                for row in &hits.best[..rows] {
                    for c in 0..TILE {
                        let x = if c < tw { row[c] } else { 0.0 };
                        far[c] = if x > far[c] { x } else { far[c] };
                    }
                }
                tile_far = far.iter().fold(0.0f32, |m, &x| if x > m { x } else { m });
            }
            for (r, &b) in bs.iter().enumerate() {
                for (c, &a) in as_.iter().enumerate().take(tw) {
                    let i = r * self.w + x0 + c;
                    let (d, color) = match self.prepared.get(hits.id[r][c] as usize) {
                        Some(p) => {
                            let z = hits.best[r][c];
                            // Headlight shading: brightness from the angle between normal and ray.
                            let (nv, dv) = (hits.normal(r, c), p.dir(a, b));
                            let nn = (nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2])
                                .sqrt()
                                .max(1e-12);
                            let dn = (dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2])
                                .sqrt()
                                .max(1e-12);
                            let cos =
                                ((nv[0] * dv[0] + nv[1] * dv[1] + nv[2] * dv[2]) / (nn * dn)).abs();
                            let shade = 0.45 + 0.55 * cos;
                            let color = p.color.map(|x| (x * shade).min(255.0) as u8);
                            // +0.5 then truncate: f32::round is a libm call without SSE4.1.
                            let mm = if z >= self.near && z <= self.far {
                                (z * 1000.0 + 0.5).min(65535.0) as u16
                            } else {
                                0
                            };
                            (mm, color)
                        }
                        None => (0, BACKGROUND),
                    };
                    if let (Some(dp), Some(px)) = (depth.get_mut(i), rgb.get_mut(3 * i..3 * i + 3))
                    {
                        *dp = d;
                        px.copy_from_slice(&color);
                    }
                }
            }
        }
    }
}

fn apply_noise(depth: &mut [u16], n: &DepthNoise, seed: u64) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for d in depth.iter_mut() {
        if *d == 0 {
            continue;
        }
        if rng.random::<f64>() < n.dropout_prob {
            *d = 0;
            continue;
        }
        let z = *d as f64 / 1000.0;
        // Box-Muller normal sample.
        let u1: f64 = rng.random::<f64>().max(1e-12);
        let u2: f64 = rng.random();
        let g = (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
        let zn = z + g * n.sigma_at_1m_m * z * z;
        *d = (zn * 1000.0).round().clamp(1.0, 65535.0) as u16;
    }
}

/// Back-project a depth pixel to a point in the optical frame (metres); None for no return.
pub fn deproject(k: &Intrinsics, u: u32, v: u32, depth_mm: u16) -> Option<Point3<f64>> {
    if depth_mm == 0 {
        return None;
    }
    let z = depth_mm as f64 / 1000.0;
    Some(Point3::new(
        (u as f64 + 0.5 - k.cx_px) / k.fx_px * z,
        (v as f64 + 0.5 - k.cy_px) / k.fy_px * z,
        z,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes::ray_hit;

    impl Ctx<'_> {
        /// The scalar tile loop the renderer had before its vectorised box kernel (commit
        /// dc442af): the oracle that the image stays bit-identical.
        fn band_reference(&self, ty: usize, rgb: &mut [u8], depth: &mut [u16]) {
            let (fx, fy, cx, cy) = (
                self.k.fx_px as f32,
                self.k.fy_px as f32,
                self.k.cx_px as f32,
                self.k.cy_px as f32,
            );
            let rows = depth.len() / self.w;
            let mut best = [f32::INFINITY; TILE * TILE];
            let mut hit_id = [u32::MAX; TILE * TILE];
            let mut normal = [[0.0f32; 3]; TILE * TILE];
            let bs: Vec<f32> = (0..rows)
                .map(|r| ((ty * TILE + r) as f32 + 0.5 - cy) / fy)
                .collect();
            for tx in 0..self.tiles_x {
                let list = self
                    .tiles
                    .get(ty * self.tiles_x + tx)
                    .map(|l| l.as_slice())
                    .unwrap_or(&[]);
                let x0 = tx * TILE;
                let tw = (x0 + TILE).min(self.w).saturating_sub(x0);
                let n = tw * rows;
                let as_: Vec<f32> = (0..tw).map(|c| ((x0 + c) as f32 + 0.5 - cx) / fx).collect();
                best[..n].fill(f32::INFINITY);
                hit_id[..n].fill(u32::MAX);
                let mut tile_far = f32::INFINITY;
                for &pi in list {
                    let Some(p) = self.prepared.get(pi as usize) else {
                        continue;
                    };
                    if p.z_min >= tile_far {
                        break;
                    }
                    if let RayShape::Box(h) = p.shape {
                        // Branch-free slab test (most of the scene is boxes).
                        let o = p.origin;
                        for (r, &b) in bs.iter().enumerate() {
                            for (c, &a) in as_.iter().enumerate() {
                                let k = r * tw + c;
                                let d = p.dir(a, b);
                                let mut tn = [0.0f32; 3];
                                let mut tf = [0.0f32; 3];
                                for i in 0..3 {
                                    let inv = 1.0 / d[i];
                                    let t0 = (-h[i] - o[i]) * inv;
                                    let t1 = (h[i] - o[i]) * inv;
                                    tn[i] = t0.min(t1);
                                    tf[i] = t0.max(t1);
                                }
                                let tmin = tn[0].max(tn[1]).max(tn[2]);
                                let tmax = tf[0].min(tf[1]).min(tf[2]);
                                if tmin <= tmax && tmin > 0.0 && tmin < best[k] {
                                    let axis = if tn[0] >= tn[1] && tn[0] >= tn[2] {
                                        0
                                    } else if tn[1] >= tn[2] {
                                        1
                                    } else {
                                        2
                                    };
                                    let mut nrm = [0.0; 3];
                                    nrm[axis] = if d[axis] > 0.0 { -1.0 } else { 1.0 };
                                    best[k] = tmin;
                                    hit_id[k] = pi;
                                    normal[k] = nrm;
                                }
                            }
                        }
                    } else {
                        for (r, &b) in bs.iter().enumerate() {
                            for (c, &a) in as_.iter().enumerate() {
                                let k = r * tw + c;
                                let d = p.dir(a, b);
                                if let Some((t, nrm)) = ray_hit(&p.shape, p.origin, d) {
                                    if t < best[k] {
                                        best[k] = t;
                                        hit_id[k] = pi;
                                        normal[k] = nrm;
                                    }
                                }
                            }
                        }
                    }
                    tile_far = best[..n].iter().fold(0.0f32, |m, x| m.max(*x));
                }
                for (r, &b) in bs.iter().enumerate() {
                    for (c, &a) in as_.iter().enumerate() {
                        let k = r * tw + c;
                        let i = r * self.w + x0 + c;
                        let (d, color) = match self.prepared.get(hit_id[k] as usize) {
                            Some(p) => {
                                let z = best[k];
                                // Headlight shading: brightness from the angle between normal and ray.
                                let (nv, dv) = (normal[k], p.dir(a, b));
                                let nn = (nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2])
                                    .sqrt()
                                    .max(1e-12);
                                let dn = (dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2])
                                    .sqrt()
                                    .max(1e-12);
                                let cos = ((nv[0] * dv[0] + nv[1] * dv[1] + nv[2] * dv[2])
                                    / (nn * dn))
                                    .abs();
                                let shade = 0.45 + 0.55 * cos;
                                let color = p.color.map(|x| (x * shade).min(255.0) as u8);
                                // +0.5 then truncate: f32::round is a libm call without SSE4.1.
                                let mm = if z >= self.near && z <= self.far {
                                    (z * 1000.0 + 0.5).min(65535.0) as u16
                                } else {
                                    0
                                };
                                (mm, color)
                            }
                            None => (0, BACKGROUND),
                        };
                        if let (Some(dp), Some(px)) =
                            (depth.get_mut(i), rgb.get_mut(3 * i..3 * i + 3))
                        {
                            *dp = d;
                            px.copy_from_slice(&color);
                        }
                    }
                }
            }
        }
    }

    /// Every pixel as the reference loop gives it, on the twin's real scenes (objects of each
    /// split, the arm at rest and moved) and on random primitives of every kind at an odd
    /// resolution (partial edge tiles, shapes crossing the near plane).
    #[test]
    fn image_is_bit_identical_to_the_scalar_reference() {
        use crate::objects::Split;
        use crate::world::{EpisodeSpec, Task, World, WorldConfig};
        let reference: BandFn = |c, ty, rgb, depth| c.band_reference(ty, rgb, depth);
        let same = |cam: &CameraConfig, scene: &[RenderPrimitive], what: &str| {
            let a = render(cam, scene, 2, 3).unwrap();
            let b = render_with(cam, scene, 1, 3, reference, true, None).unwrap();
            // Tiles left out by the cone test: the same image as with every tile of the box.
            let c = render_with(cam, scene, 1, 3, reference, false, None).unwrap();
            assert!(
                b == c,
                "{what}, camera {}: the tile cone test lost hits",
                cam.name
            );
            let diff = a
                .depth_mm
                .iter()
                .zip(&b.depth_mm)
                .filter(|(x, y)| x != y)
                .count();
            assert!(
                a == b,
                "{what}, camera {}: {diff} depth pixels differ",
                cam.name
            );
        };
        let mut w = World::with_default_robot(WorldConfig::default()).unwrap();
        for (i, split) in Split::ALL.iter().enumerate() {
            for object_index in [i, 7 + i] {
                // Whichever task the object has (some have only doors).
                let spec = |task| EpisodeSpec {
                    split: *split,
                    object_index,
                    seed: i as u64,
                    task,
                };
                let info = w
                    .reset(spec(Task::OpenDrawer))
                    .or_else(|_| w.reset(spec(Task::OpenDoor)))
                    .unwrap();
                let size = if object_index == 0 {
                    (640, 480)
                } else {
                    (320, 240)
                };
                let rig = default_rig(
                    info.point_indicator_m,
                    Intrinsics::realsense(size.0, size.1),
                );
                let scene = w.render_scene();
                for cam in &rig {
                    same(cam, &scene, &format!("{} #{object_index}", split.name()));
                }
                if object_index == i {
                    // Arm moved towards the object, fingers closed.
                    w.set_arm_command(&[0.3, 0.4, -0.2, -1.8, 0.2, 2.2, 0.5], &[])
                        .unwrap();
                    w.set_gripper(0.0).unwrap();
                    w.step(0.5);
                    let scene = w.render_scene();
                    for cam in &rig {
                        same(
                            cam,
                            &scene,
                            &format!("{} #{object_index} arm moved", split.name()),
                        );
                    }
                }
            }
        }
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let mut scene = vec![];
        for i in 0..60 {
            let pose = Isometry3::new(
                Vector3::new(
                    rng.random_range(-0.6..0.6),
                    rng.random_range(-0.6..0.6),
                    rng.random_range(-0.2..1.1),
                ),
                Vector3::new(
                    rng.random_range(-3.0..3.0),
                    rng.random_range(-3.0..3.0),
                    rng.random_range(-3.0..3.0),
                ),
            );
            let (r, l) = (rng.random_range(0.01..0.15), rng.random_range(0.01..0.2));
            let shape = match i % 4 {
                0 => Shape::Box {
                    half_m: Vector3::new(r, l, rng.random_range(0.01..0.3)),
                },
                1 => Shape::Sphere { radius_m: r },
                2 => Shape::Cylinder {
                    radius_m: r,
                    half_len_m: l,
                },
                _ => Shape::Capsule {
                    radius_m: r,
                    half_len_m: l,
                },
            };
            scene.push(RenderPrimitive {
                pose,
                shape,
                color: [(i * 4) as u8, 100, 200],
            });
        }
        let k = Intrinsics::realsense(203, 157);
        for (n, eye) in [[0.0, 0.0, 1.2], [0.9, 0.5, 0.6], [0.1, 0.1, 0.3]]
            .iter()
            .enumerate()
        {
            let cam = CameraConfig::looking_at(
                &format!("random{n}"),
                k,
                *eye,
                [0.0, 0.0, 0.2],
                [1.0, 0.0, 0.0],
            );
            same(&cam, &scene, "random primitives");
        }
    }

    /// Frame after frame, with the arm moving, depth noise on, an episode reset to another
    /// object (a scene of another length) and a camera moved: the cached renderer gives
    /// every frame exactly as a full render does, and casts only the changed tiles.
    #[test]
    fn cached_frames_are_bit_identical_to_full_renders() {
        use crate::objects::Split;
        use crate::world::{EpisodeSpec, Task, World, WorldConfig};
        let mut w = World::with_default_robot(WorldConfig::default()).unwrap();
        let spec = |object_index| EpisodeSpec {
            split: Split::Train,
            object_index,
            seed: 4,
            task: Task::OpenDrawer,
        };
        let info = w.reset(spec(0)).unwrap();
        let mut rig = default_rig(info.point_indicator_m, Intrinsics::realsense(320, 240));
        rig[1].noise = Some(DepthNoise {
            sigma_at_1m_m: 0.002,
            dropout_prob: 0.01,
        });
        let mut caches = vec![RenderCache::default(); rig.len()];
        let mut check = |rig: &[CameraConfig], scene: &[RenderPrimitive], seed: u64| {
            rig.iter()
                .zip(&mut caches)
                .map(|(cam, cache)| {
                    let cached = render_cached(cam, scene, 2, seed, cache).unwrap();
                    assert!(
                        cached == render(cam, scene, 2, seed).unwrap(),
                        "camera {}",
                        cam.name
                    );
                    cache.last_tiles_cast()
                })
                .collect::<Vec<_>>()
        };
        let full = check(&rig, &w.render_scene(), 1);
        assert!(full.iter().all(|(cast, all)| cast == all && *all > 0));
        // Nothing moved: nothing is cast (the noise still differs per seed).
        let still = check(&rig, &w.render_scene(), 2);
        assert!(still.iter().all(|(cast, _)| *cast == 0), "{still:?}");
        w.set_arm_command(&[0.3, 0.4, -0.2, -1.8, 0.2, 2.2, 0.5], &[])
            .unwrap();
        let mut partial = false;
        for k in 0..6 {
            w.step(0.1);
            let cast = check(&rig, &w.render_scene(), 3 + k);
            partial |= cast.iter().any(|(c, all)| *c > 0 && c < all);
        }
        assert!(partial, "a moving arm recasts only part of an image");
        let before = w.render_scene().len();
        w.reset(spec(1)).unwrap();
        assert_ne!(w.render_scene().len(), before);
        check(&rig, &w.render_scene(), 10);
        rig[0].position_m[2] += 0.05;
        let moved = check(&rig, &w.render_scene(), 11);
        assert_eq!(moved[0].0, moved[0].1, "a moved camera is cast whole");
    }

    #[test]
    fn plane_depth_is_exact_and_projection_matches() {
        // Camera 1 m above a large box top (z = 0), looking straight down.
        let k = Intrinsics::realsense(64, 48);
        let cam =
            CameraConfig::looking_at("t", k, [0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0]);
        let plane = RenderPrimitive {
            pose: Isometry3::translation(0.0, 0.0, -0.05),
            shape: Shape::Box {
                half_m: Vector3::new(5.0, 5.0, 0.05),
            },
            color: [200, 10, 10],
        };
        let cube = RenderPrimitive {
            pose: Isometry3::translation(0.1, 0.0, 0.1),
            shape: Shape::Box {
                half_m: Vector3::new(0.05, 0.05, 0.1),
            },
            color: [10, 200, 10],
        };
        let f = render(&cam, &[plane, cube], 2, 0).unwrap();
        let single = render(&cam, &[plane, cube], 1, 0).unwrap();
        assert_eq!(f, single, "thread count must not change the image");
        let pose = cam.pose();
        for v in 0..48 {
            for u in 0..64 {
                let d = f.depth_mm[v * 64 + u];
                let p = pose * deproject(&k, u as u32, v as u32, d).unwrap();
                // On the cube surface: inside the box grown by the depth quantisation, on a face.
                let tol = 1.5e-3;
                let rel = [p.x - 0.1, p.y, p.z - 0.1];
                let half = [0.05, 0.05, 0.1];
                let inside = (0..3).all(|i| rel[i].abs() <= half[i] + tol);
                let on_face = (0..3).any(|i| (rel[i].abs() - half[i]).abs() <= tol);
                let on_plane = p.z.abs() < tol;
                assert!((inside && on_face) || on_plane, "pixel {u},{v} -> {p:?}");
            }
        }
        // Image centre sees the plane at exactly 1 m (half-pixel offset: still within 1 mm).
        assert_eq!(f.depth_mm[24 * 64 + 31], 1000);
        // The cube top (x = 0.1) appears above the image centre: image up is base +x.
        let cube_px = 24 * 64 + 32;
        let v_cube = (k.cy_px - k.fy_px * 0.1 / 0.8) as usize;
        assert_eq!(f.depth_mm[v_cube * 64 + 32], 800);
        assert!(f.depth_mm[cube_px] == 1000 || f.depth_mm[cube_px] == 800);
    }

    #[test]
    fn noise_is_off_by_default_and_seeded_when_on() {
        let k = Intrinsics::realsense(32, 24);
        let mut cam =
            CameraConfig::looking_at("t", k, [0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0]);
        let plane = RenderPrimitive {
            pose: Isometry3::translation(0.0, 0.0, -0.05),
            shape: Shape::Box {
                half_m: Vector3::new(5.0, 5.0, 0.05),
            },
            color: [200, 10, 10],
        };
        let clean = render(&cam, &[plane], 1, 0).unwrap();
        assert!(clean.depth_mm.iter().all(|d| (990..=1010).contains(d)));
        cam.noise = Some(DepthNoise {
            sigma_at_1m_m: 0.01,
            dropout_prob: 0.1,
        });
        let a = render(&cam, &[plane], 1, 5).unwrap();
        assert_eq!(
            a,
            render(&cam, &[plane], 2, 5).unwrap(),
            "same seed, same noise"
        );
        assert_ne!(a, render(&cam, &[plane], 1, 6).unwrap());
        let dropped = a.depth_mm.iter().filter(|d| **d == 0).count();
        assert!(
            dropped > 20 && dropped < 150,
            "about 10% of 768 dropped: {dropped}"
        );
        assert_eq!(a.rgb, clean.rgb, "noise only touches depth");
    }

    #[test]
    fn rejects_bad_config() {
        let mut cam = CameraConfig::looking_at(
            "t",
            Intrinsics::realsense(64, 48),
            [0.0; 3],
            [1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0],
        );
        cam.intrinsics.fx_px = f64::NAN;
        assert!(render(&cam, &[], 1, 0).is_err());
    }
}
