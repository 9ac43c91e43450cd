//! Rendering a frame: each primitive is prepared in the camera's terms and listed for the
//! screen tiles it can cover (projected-box culling, a cone test for curved shapes), nearest
//! first; then bands of tile rows are cast on scoped threads (the image does not depend on the
//! count).

use super::cache::{tiles_to_cast, RenderCache};
use super::depth::apply_noise;
use super::{CameraConfig, Intrinsics, RenderPrimitive, RgbdFrame};
use crate::shapes::RayShape;
use crate::TwinError;
use nalgebra::{Point3, Vector3};

pub(super) const TILE: usize = 16;
pub(super) const BACKGROUND: [u8; 3] = [40, 44, 52];

pub(super) struct Prepared {
    pub(super) shape: RayShape,
    /// Camera -> shape rotation (row-major) and camera origin in the shape frame.
    pub(super) rot: [[f32; 3]; 3],
    pub(super) origin: [f32; 3],
    pub(super) color: [f32; 3],
    pub(super) z_min: f32,
}

impl Prepared {
    /// Camera ray (a, b, 1) in the shape frame.
    #[inline]
    pub(super) fn dir(&self, a: f32, b: f32) -> [f32; 3] {
        let m = &self.rot;
        [
            m[0][0] * a + m[0][1] * b + m[0][2],
            m[1][0] * a + m[1][1] * b + m[1][2],
            m[2][0] * a + m[2][1] * b + m[2][2],
        ]
    }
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

/// Casts one band of tile rows into its rows of the image.
pub(super) type BandFn = fn(&Ctx<'_>, usize, &mut [u8], &mut [u16]);

/// `band` casts the tiles; `cull_curved` applies the cone test to curved shapes.
pub(super) fn render_with(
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
    let (w, h) = (k.width as usize, k.height as usize);
    let near = cam.min_range_m.max(1e-3);
    let tiles_x = w.div_ceil(TILE);
    let tiles_y = h.div_ceil(TILE);
    let seen = CameraScene::new(cam, scene, (tiles_x, tiles_y), near, cull_curved);
    let lists = (seen.tiles.as_slice(), seen.scene_of.as_slice());
    let (dirty, mut rgb, mut depth) = tiles_to_cast(cache.as_deref_mut(), cam, scene, lists, w * h);
    let ctx = Ctx {
        k,
        w,
        tiles_x,
        prepared: &seen.prims,
        tiles: &seen.tiles,
        dirty: &dirty,
        near: near as f32,
        far: cam.max_range_m as f32,
    };
    ctx.cast(band, threads, &mut rgb, &mut depth);
    if let Some(c) = cache {
        c.store(cam, scene, lists, &dirty, (&rgb, &depth));
    }
    if let Some(n) = cam.noise {
        apply_noise(&mut depth, &n, noise_seed);
    }
    Ok(RgbdFrame {
        width: k.width,
        height: k.height,
        rgb,
        depth_mm: depth,
    })
}

/// The scene as one camera sees it: the primitives that can appear, and for each tile the
/// candidates to test (indices into `prims`, nearest possible depth first).
struct CameraScene {
    prims: Vec<Prepared>,
    /// Scene index of each prepared primitive.
    scene_of: Vec<u32>,
    tiles: Vec<Vec<u32>>,
}

impl CameraScene {
    fn new(
        cam: &CameraConfig,
        scene: &[RenderPrimitive],
        (tiles_x, tiles_y): (usize, usize),
        near: f64,
        cull_curved: bool,
    ) -> CameraScene {
        let k = cam.intrinsics;
        let (w, h) = (k.width as usize, k.height as usize);
        let cam_inv = cam.pose().inverse();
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
                // Pixel-edge coordinates (pixel u spans [u, u + 1)), as the tiles are cut.
                let u = k.fx * p.x / p.z + (k.cx + 0.5);
                let v = k.fy * p.y / p.z + (k.cy + 0.5);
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

        CameraScene {
            prims: prepared,
            scene_of,
            tiles: tile_lists,
        }
    }
}

/// The rays of one tile lie in a circular cone about its centre ray: unit axis and half-angle.
struct TileCone {
    axis: Vector3<f64>,
    cos: f64,
    sin: f64,
}

impl TileCone {
    fn new(k: &Intrinsics, tx: usize, ty: usize) -> TileCone {
        // Ray (a, b, 1) through pixel coordinates (centres at integers); the tile's corners are
        // the outer edges of its corner pixels, half a pixel out.
        let ray =
            |u: f64, v: f64| Vector3::new((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0).normalize();
        let (u0, v0) = ((tx * TILE) as f64 - 0.5, (ty * TILE) as f64 - 0.5);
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

/// What the tile kernels read: the camera, the prepared primitives and each tile's candidates.
pub(super) struct Ctx<'a> {
    pub(super) k: Intrinsics,
    pub(super) w: usize,
    pub(super) tiles_x: usize,
    pub(super) prepared: &'a [Prepared],
    pub(super) tiles: &'a [Vec<u32>],
    /// Tiles to cast; the others keep the pixels already in the buffer.
    pub(super) dirty: &'a [bool],
    pub(super) near: f32,
    pub(super) far: f32,
}

impl Ctx<'_> {
    /// Cast the tiles to cast into the image: bands of tile rows holding one, handed out one
    /// at a time (the cast tiles of a cached frame gather where the arm is, so fixed shares
    /// would leave a thread idle).
    fn cast(&self, band: BandFn, threads: usize, rgb: &mut [u8], depth: &mut [u16]) {
        let (w, tiles_x, dirty) = (self.w, self.tiles_x, self.dirty);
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
        let run = || loop {
            // A poisoned lock only means another band panicked; its bands are still valid.
            let next = queue.lock().unwrap_or_else(|e| e.into_inner()).next();
            let Some((ty, c, d)) = next else { break };
            band(self, ty, c, d);
        };
        std::thread::scope(|s| {
            for _ in 1..threads {
                s.spawn(run);
            }
            run();
        });
    }

    /// Ray coordinate a = x / z of the centre of pixel column `u`.
    #[inline(always)]
    pub(super) fn ray_a(&self, u: usize) -> f32 {
        (u as f32 - self.k.cx as f32) / self.k.fx as f32
    }

    /// Ray coordinate b = y / z of the centre of pixel row `v`.
    #[inline(always)]
    pub(super) fn ray_b(&self, v: usize) -> f32 {
        (v as f32 - self.k.cy as f32) / self.k.fy as f32
    }

    /// Candidates of tile (tx, ty), its first pixel column and its width in the image.
    #[inline(always)]
    pub(super) fn tile(&self, tx: usize, ty: usize) -> (&[u32], usize, usize) {
        let list = self
            .tiles
            .get(ty * self.tiles_x + tx)
            .map(|l| l.as_slice())
            .unwrap_or(&[]);
        let x0 = tx * TILE;
        (list, x0, (x0 + TILE).min(self.w).saturating_sub(x0))
    }

    /// The next of a tile's candidates (nearest possible depth first) that can still come
    /// nearer than the tile's farthest hit so far, `tile_far`; none once one cannot (no later
    /// one can either).
    #[inline(always)]
    pub(super) fn next_candidate(
        &self,
        list: &mut std::slice::Iter<'_, u32>,
        tile_far: f32,
    ) -> Option<(u32, &Prepared)> {
        for &pi in list {
            let Some(p) = self.prepared.get(pi as usize) else {
                continue;
            };
            if p.z_min >= tile_far {
                return None;
            }
            return Some((pi, p));
        }
        None
    }

    /// Depth (mm, 0 out of range) and colour of the pixel whose ray (a, b, 1) first hits `p`
    /// at depth `z` with normal `nv`.
    #[inline(always)]
    pub(super) fn shade(
        &self,
        p: &Prepared,
        z: f32,
        nv: [f32; 3],
        a: f32,
        b: f32,
    ) -> (u16, [u8; 3]) {
        // Headlight shading: brightness from the angle between normal and ray.
        let dv = p.dir(a, b);
        let nn = (nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2])
            .sqrt()
            .max(1e-12);
        let dn = (dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2])
            .sqrt()
            .max(1e-12);
        let cos = ((nv[0] * dv[0] + nv[1] * dv[1] + nv[2] * dv[2]) / (nn * dn)).abs();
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
}

/// Write pixel `i` of a band.
#[inline(always)]
pub(super) fn put_pixel(rgb: &mut [u8], depth: &mut [u16], i: usize, (d, color): (u16, [u8; 3])) {
    if let (Some(dp), Some(px)) = (depth.get_mut(i), rgb.get_mut(3 * i..3 * i + 3)) {
        *dp = d;
        px.copy_from_slice(&color);
    }
}
