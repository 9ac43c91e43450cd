//! Farthest point sampling.
//!
//! [`FpsSampler`] gives exactly the samples of the textbook O(N·K) algorithm ([`fps_exact`]),
//! at a fraction of the cost: points are binned into grid buckets, and every bucket keeps the
//! largest "distance to the nearest sample so far" among its points. A new sample only updates
//! the buckets whose bounds are closer to it than that largest distance, since no other point
//! can get nearer. Late samples touch only the few buckets around themselves.
//!
//! Both start from point 0 and break ties toward the lowest index, with the same f32 arithmetic,
//! so their outputs are identical (the tests check this).

#[inline]
fn d2(a: [f32; 3], b: [f32; 3]) -> f32 {
    let (dx, dy, dz) = (a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    dx * dx + dy * dy + dz * dz
}

/// Textbook farthest point sampling of `k.min(points.len())` indices, starting at index 0.
pub fn fps_exact(points: &[[f32; 3]], k: usize) -> Vec<u32> {
    let k = k.min(points.len());
    let mut out = Vec::with_capacity(k);
    let mut mind = vec![f32::INFINITY; points.len()];
    let mut cur = 0usize;
    for _ in 0..k {
        out.push(cur as u32);
        let s = points[cur];
        let (mut best, mut best_i) = (-1.0f32, 0usize);
        for (i, (p, m)) in points.iter().zip(mind.iter_mut()).enumerate() {
            let d = d2(*p, s);
            if d < *m {
                *m = d;
            }
            if *m > best {
                best = *m;
                best_i = i;
            }
        }
        cur = best_i;
    }
    out
}

/// The largest distance from any point to its nearest sample (metres): how well samples cover.
pub fn coverage_radius(points: &[[f32; 3]], samples: &[[f32; 3]]) -> f32 {
    let mut worst = 0.0f32;
    for p in points {
        let near = samples
            .iter()
            .map(|s| d2(*p, *s))
            .fold(f32::INFINITY, f32::min);
        worst = worst.max(near);
    }
    worst.sqrt()
}

/// Folds sample `s` into a bucket's nearest distances; returns the bucket's largest one.
#[inline(always)]
fn bucket_update(xs: &[f32], ys: &[f32], zs: &[f32], mind: &mut [f32], s: [f32; 3]) -> f32 {
    for (((x, y), z), m) in xs.iter().zip(ys).zip(zs).zip(mind.iter_mut()) {
        let d = d2([*x, *y, *z], s);
        if d < *m {
            *m = d;
        }
    }
    // Distances are >= 0, where f32 order equals the order of the bit patterns as integers:
    // an integer max reduction vectorizes, a float one does not.
    f32::from_bits(mind.iter().map(|m| m.to_bits()).max().unwrap_or(0))
}

/// Indices of the non-zero bytes of `flags`, skipping eight zero bytes at a time (most are zero).
#[inline(always)]
fn flagged(flags: &[u8]) -> impl Iterator<Item = usize> + '_ {
    flags.chunks_exact(8).enumerate().flat_map(|(c, w)| {
        let mut word = u64::from_le_bytes(w.try_into().unwrap_or([0; 8]));
        std::iter::from_fn(move || {
            (word != 0).then(|| {
                let byte = word.trailing_zeros() / 8;
                word &= !(0xFF << (byte * 8));
                c * 8 + byte as usize
            })
        })
    })
}

/// Reusable exact FPS with spatial pruning.
#[derive(Debug, Default)]
pub struct FpsSampler {
    /// Points grouped by bucket, one array per axis so the bucket loop vectorizes.
    xs: Vec<f32>,
    ys: Vec<f32>,
    zs: Vec<f32>,
    orig: Vec<u32>,
    mind: Vec<f32>,
    /// Per bucket: bounds, point range and largest nearest-sample distance.
    lo: [Vec<f32>; 3],
    hi: [Vec<f32>; 3],
    start: Vec<u32>,
    end: Vec<u32>,
    best: Vec<f32>,
    /// Position of each original index in the bucket-sorted arrays.
    pos_of: Vec<u32>,
    /// One byte per bucket, scratch for [`flagged`].
    flags: Vec<u8>,
    keys: Vec<u32>,
    counts: Vec<u32>,
    radius2: f32,
    /// Never use the AVX2 build (to test that both give the same samples).
    portable: bool,
}

/// Bucket edge in units of the point spacing. Buckets are scanned linearly for every sample,
/// so fewer, larger buckets win until the point updates inside them dominate (measured).
const BUCKET_CELLS: f32 = 16.0;
const MAX_GRID_CELLS: f32 = (1 << 18) as f32;

impl FpsSampler {
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends to `out` the indices of `k.min(points.len())` farthest point samples of `points`
    /// (finite coordinates), identical to [`fps_exact`]. `spacing_m` is the typical distance
    /// between neighbouring points (the voxel size), used only to size the buckets.
    pub fn sample(&mut self, points: &[[f32; 3]], k: usize, spacing_m: f32, out: &mut Vec<u32>) {
        out.clear();
        self.radius2 = 0.0;
        let k = k.min(points.len());
        if k == 0 {
            return;
        }
        self.build(points, spacing_m);
        #[cfg(target_arch = "x86_64")]
        if !self.portable && std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2, the only feature `run_avx2` is compiled for.
            unsafe { self.run_avx2(k, out) };
            return;
        }
        self.run(k, out);
    }

    /// Use only the baseline-ISA build of the loops (for tests: results must not change).
    #[doc(hidden)]
    pub fn force_portable(&mut self, portable: bool) {
        self.portable = portable;
    }

    /// Coverage of the last `sample` call: the largest distance from a point to its nearest sample.
    pub fn coverage_radius(&self) -> f32 {
        self.radius2.sqrt()
    }

    /// The same code compiled for AVX2 (no FMA, so results are bit-identical).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn run_avx2(&mut self, k: usize, out: &mut Vec<u32>) {
        self.run(k, out);
    }

    #[inline(always)]
    fn run(&mut self, k: usize, out: &mut Vec<u32>) {
        let mut cur = self.orig_pos(0);
        for _ in 0..k {
            out.push(self.orig[cur]);
            let s = [self.xs[cur], self.ys[cur], self.zs[cur]];
            // Which buckets s may bring nearer, as one flag byte each (a vectorized pass): every
            // point of a bucket is at least `gap` from s (f32 subtraction and squaring are
            // monotonic), so if that is no less than the bucket's largest distance, none of its
            // points would get nearer.
            let bounds = self.lo[0]
                .iter()
                .zip(&self.hi[0])
                .zip(self.lo[1].iter().zip(&self.hi[1]));
            let bounds = bounds
                .zip(self.lo[2].iter().zip(&self.hi[2]))
                .zip(&self.best);
            for (((((lx, hx), (ly, hy)), (lz, hz)), best), flag) in
                bounds.zip(self.flags.iter_mut())
            {
                let gap = |lo: f32, hi: f32, v: f32| (lo - v).max(v - hi).max(0.0);
                let (gx, gy, gz) = (
                    gap(*lx, *hx, s[0]),
                    gap(*ly, *hy, s[1]),
                    gap(*lz, *hz, s[2]),
                );
                *flag = u8::from(gx * gx + gy * gy + gz * gz < *best);
            }
            for j in flagged(&self.flags) {
                let r = self.start[j] as usize..self.end[j] as usize;
                self.best[j] = bucket_update(
                    &self.xs[r.clone()],
                    &self.ys[r.clone()],
                    &self.zs[r.clone()],
                    &mut self.mind[r],
                    s,
                );
            }
            // The next sample: the largest distance overall (a vectorized integer max), at the
            // lowest original index on ties. Only the buckets holding that maximum (almost
            // always one) are searched for where it is; buckets list points in ascending
            // original index, so the first match in each is its lowest.
            let top = self.best.iter().map(|b| b.to_bits()).max().unwrap_or(0);
            for (b, flag) in self.best.iter().zip(self.flags.iter_mut()) {
                *flag = u8::from(b.to_bits() == top);
            }
            let mut pick = u32::MAX;
            for j in flagged(&self.flags) {
                let r = self.start[j] as usize..self.end[j] as usize;
                let first = self.mind[r.clone()].iter().position(|m| m.to_bits() == top);
                let at = r.start + first.unwrap_or(0);
                if self.orig[at] < pick {
                    pick = self.orig[at];
                    cur = at;
                }
            }
            self.radius2 = f32::from_bits(top);
        }
    }

    fn orig_pos(&self, orig: u32) -> usize {
        self.pos_of.get(orig as usize).map_or(0, |&p| p as usize)
    }

    fn build(&mut self, points: &[[f32; 3]], spacing_m: f32) {
        let (mut lo, mut hi) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
        for p in points {
            for a in 0..3 {
                lo[a] = lo[a].min(p[a]);
                hi[a] = hi[a].max(p[a]);
            }
        }
        let ext = [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]];
        let mut cell = (spacing_m * BUCKET_CELLS).max(1e-6);
        let volume_cells = |c: f32| ext.iter().map(|e| (e / c).floor() + 1.0).product::<f32>();
        while volume_cells(cell) > MAX_GRID_CELLS {
            cell *= 1.5;
        }
        let dims = ext.map(|e| (e / cell) as u32 + 1);
        let inv = 1.0 / cell;
        // Counting sort of the points by bucket cell (stable: ascending index inside a bucket).
        self.keys.clear();
        self.keys.extend(points.iter().map(|p| {
            let c = |a: usize| (((p[a] - lo[a]) * inv) as u32).min(dims[a] - 1);
            c(0) + dims[0] * (c(1) + dims[1] * c(2))
        }));
        self.counts.clear();
        self.counts
            .resize((dims[0] * dims[1] * dims[2]) as usize, 0);
        for &k in &self.keys {
            self.counts[k as usize] += 1;
        }
        self.start.clear();
        self.end.clear();
        let mut acc = 0u32;
        for c in self.counts.iter_mut() {
            let n = *c;
            if n > 0 {
                self.start.push(acc);
                self.end.push(acc + n);
            }
            *c = acc; // now: the cell's next free slot
            acc += n;
        }
        let n = points.len();
        for v in [&mut self.xs, &mut self.ys, &mut self.zs] {
            v.clear();
            v.resize(n, 0.0);
        }
        self.orig.clear();
        self.orig.resize(n, 0);
        for (i, (&k, p)) in self.keys.iter().zip(points).enumerate() {
            let slot = &mut self.counts[k as usize];
            let j = *slot as usize;
            *slot += 1;
            (self.xs[j], self.ys[j], self.zs[j]) = (p[0], p[1], p[2]);
            self.orig[j] = i as u32;
        }
        let nb = self.start.len();
        for a in 0..3 {
            let coord = [&self.xs, &self.ys, &self.zs][a];
            self.lo[a].clear();
            self.hi[a].clear();
            for (&s, &e) in self.start.iter().zip(&self.end) {
                let r = &coord[s as usize..e as usize];
                self.lo[a].push(r.iter().copied().fold(f32::INFINITY, f32::min));
                self.hi[a].push(r.iter().copied().fold(f32::NEG_INFINITY, f32::max));
            }
        }
        self.best.clear();
        self.best.resize(nb, f32::INFINITY);
        self.pos_of.clear();
        self.pos_of.resize(n, 0);
        for (j, &o) in self.orig.iter().enumerate() {
            self.pos_of[o as usize] = j as u32;
        }
        self.flags.clear();
        // Padded to whole words for `flagged`.
        self.flags.resize(nb.div_ceil(8) * 8, 0);
        self.mind.clear();
        self.mind.resize(n, f32::INFINITY);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cloud(n: usize, seed: u64) -> Vec<[f32; 3]> {
        // Small LCG: deterministic points on two planes and a blob, without a rand dependency.
        let mut s = seed;
        let mut r = move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 40) as f32) / (1u64 << 24) as f32
        };
        (0..n)
            .map(|i| match i % 3 {
                0 => [r(), r(), 0.0],
                1 => [r(), 0.5, r()],
                _ => [0.3 + 0.1 * r(), 0.3 + 0.1 * r(), 0.3 + 0.1 * r()],
            })
            .collect()
    }

    #[test]
    fn pruned_equals_exact() {
        let mut s = FpsSampler::new();
        let mut out = Vec::new();
        for (n, k) in [(1, 5), (7, 7), (500, 64), (5000, 700)] {
            let pts = cloud(n, n as u64);
            s.sample(&pts, k, 0.01, &mut out);
            assert_eq!(out, fps_exact(&pts, k), "n={n} k={k}");
        }
    }

    #[test]
    fn ties_go_to_lowest_index() {
        // A regular grid has many equal distances.
        let pts: Vec<[f32; 3]> = (0..1000)
            .map(|i| [(i % 10) as f32, ((i / 10) % 10) as f32, (i / 100) as f32])
            .collect();
        let mut out = Vec::new();
        FpsSampler::new().sample(&pts, 300, 1.0, &mut out);
        assert_eq!(out, fps_exact(&pts, 300));
    }
}
