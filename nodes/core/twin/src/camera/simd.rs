//! The tile kernels: each candidate primitive against every pixel of a 16x16 tile in one
//! branch-free loop, so the column loops vectorise. The band loop is compiled a second time
//! with AVX2 and chosen at run time; the IEEE operations are the same, so is the image.

use super::render::{put_pixel, Ctx, Prepared, BACKGROUND, TILE};
use crate::shapes::{curved_hit, RayShape};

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
    pub(super) fn band(&self, ty: usize, rgb: &mut [u8], depth: &mut [u16]) {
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
        let rows = (depth.len() / self.w).min(TILE);
        let mut hits = TileHits::new();
        let bs: Vec<f32> = (0..rows).map(|r| self.ray_b(ty * TILE + r)).collect();
        for tx in 0..self.tiles_x {
            if !self
                .dirty
                .get(ty * self.tiles_x + tx)
                .copied()
                .unwrap_or(true)
            {
                continue;
            }
            let (list, x0, tw) = self.tile(tx, ty);
            let as_: [f32; TILE] = std::array::from_fn(|c| self.ray_a(x0 + c));
            for r in 0..rows {
                hits.best[r] = [f32::INFINITY; TILE];
                hits.id[r] = [u32::MAX; TILE];
            }
            let (mut candidates, mut tile_far) = (list.iter(), f32::INFINITY);
            while let Some((pi, p)) = self.next_candidate(&mut candidates, tile_far) {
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
                    let px = match self.prepared.get(hits.id[r][c] as usize) {
                        Some(p) => self.shade(p, hits.best[r][c], hits.normal(r, c), a, b),
                        None => (0, BACKGROUND),
                    };
                    put_pixel(rgb, depth, r * self.w + x0 + c, px);
                }
            }
        }
    }
}
