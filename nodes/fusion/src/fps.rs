//! Farthest point sampling.
//!
//! [`FpsSampler`] gives exactly the samples of the textbook O(N·K) algorithm ([`fps_exact`]),
//! at a fraction of the cost: points are binned into grid buckets, the buckets are arranged in a
//! k-d tree, and every node keeps the largest "distance to the nearest sample so far" below it.
//! A new sample only visits nodes whose bounds are closer to it than that largest distance, since
//! no other point can get nearer. Late samples touch only a few buckets around themselves.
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

/// Folds sample `s` into a leaf's nearest distances; returns the leaf's largest one and its
/// first position. Buckets hold points in ascending original index, so "first" is the lowest.
#[inline(always)]
fn leaf_update(xs: &[f32], ys: &[f32], zs: &[f32], mind: &mut [f32], s: [f32; 3]) -> (f32, usize) {
    for (((x, y), z), m) in xs.iter().zip(ys).zip(zs).zip(mind.iter_mut()) {
        let d = d2([*x, *y, *z], s);
        if d < *m {
            *m = d;
        }
    }
    // Distances are >= 0, where f32 order equals the order of the bit patterns as integers:
    // an integer max reduction vectorizes, a float one does not.
    let best = mind.iter().map(|m| m.to_bits()).max().unwrap_or(0);
    let i = mind.iter().position(|m| m.to_bits() == best).unwrap_or(0);
    (f32::from_bits(best), i)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn leaf_update_avx2(
    xs: &[f32],
    ys: &[f32],
    zs: &[f32],
    mind: &mut [f32],
    s: [f32; 3],
) -> (f32, usize) {
    leaf_update(xs, ys, zs, mind, s)
}

#[derive(Debug, Clone, Copy)]
struct Node {
    lo: [f32; 3],
    hi: [f32; 3],
    start: u32,
    end: u32,
    /// Children; `left == u32::MAX` marks a leaf (one bucket).
    left: u32,
    right: u32,
    max_d: f32,
    /// Position (in the bucket-sorted arrays) of the point holding `max_d`.
    arg: u32,
}

#[derive(Debug, Clone, Copy)]
struct Bucket {
    start: u32,
    end: u32,
    center: [f32; 3],
}

/// Reusable exact FPS with spatial pruning.
#[derive(Debug, Default)]
pub struct FpsSampler {
    /// Points in tree order, one array per axis so the leaf loop vectorizes.
    xs: Vec<f32>,
    ys: Vec<f32>,
    zs: Vec<f32>,
    orig: Vec<u32>,
    mind: Vec<f32>,
    nodes: Vec<Node>,
    buckets: Vec<Bucket>,
    keys: Vec<u32>,
    counts: Vec<u32>,
    sorted_pos: Vec<[f32; 3]>,
    sorted_orig: Vec<u32>,
    radius2: f32,
    avx2: bool,
}

/// Bucket edge relative to the mean spacing between points; keeps buckets at a few dozen points.
const BUCKET_CELLS: f32 = 6.0;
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
        #[cfg(target_arch = "x86_64")]
        {
            self.avx2 = std::arch::is_x86_feature_detected!("avx2");
        }
        self.build(points, spacing_m);
        let root = self.nodes.len() - 1;
        let mut cur = self.orig.iter().position(|&o| o == 0).unwrap_or(0);
        for _ in 0..k {
            out.push(self.orig[cur]);
            let s = [self.xs[cur], self.ys[cur], self.zs[cur]];
            self.update(root, s);
            cur = self.nodes[root].arg as usize;
        }
        self.radius2 = self.nodes[root].max_d;
    }

    /// Coverage of the last `sample` call: the largest distance from a point to its nearest sample.
    pub fn coverage_radius(&self) -> f32 {
        self.radius2.sqrt()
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
        // Counting sort of the points by bucket cell.
        self.keys.clear();
        self.keys.extend(points.iter().map(|p| {
            let c = |a: usize| (((p[a] - lo[a]) * inv) as u32).min(dims[a] - 1);
            c(0) + dims[0] * (c(1) + dims[1] * c(2))
        }));
        self.counts.clear();
        self.counts
            .resize((dims[0] * dims[1] * dims[2]) as usize + 1, 0);
        for &k in &self.keys {
            self.counts[k as usize + 1] += 1;
        }
        self.buckets.clear();
        let mut acc = 0u32;
        for (key, c) in self.counts.iter_mut().enumerate().skip(1) {
            if *c > 0 {
                let k = key as u32 - 1;
                let (x, y, z) = (
                    k % dims[0],
                    (k / dims[0]) % dims[1],
                    k / (dims[0] * dims[1]),
                );
                self.buckets.push(Bucket {
                    start: acc,
                    end: acc + *c,
                    center: [x as f32, y as f32, z as f32],
                });
            }
            let n = *c;
            *c = acc; // now: first slot of the cell
            acc += n;
        }
        self.sorted_pos.resize(points.len(), [0.0; 3]);
        self.sorted_orig.resize(points.len(), 0);
        for (i, (&k, p)) in self.keys.iter().zip(points).enumerate() {
            let slot = &mut self.counts[k as usize + 1];
            self.sorted_pos[*slot as usize] = *p;
            self.sorted_orig[*slot as usize] = i as u32;
            *slot += 1;
        }
        // Arrange buckets as a k-d tree, then lay points out in tree order so every node is a range.
        self.nodes.clear();
        let mut buckets = std::mem::take(&mut self.buckets);
        for v in [&mut self.xs, &mut self.ys, &mut self.zs] {
            v.clear();
        }
        self.orig.clear();
        self.build_node(&mut buckets);
        self.buckets = buckets;
        self.mind.clear();
        self.mind.resize(points.len(), f32::INFINITY);
    }

    /// Builds the subtree over `buckets` (post-order, so the root is pushed last); returns its index.
    fn build_node(&mut self, buckets: &mut [Bucket]) -> u32 {
        if let [b] = buckets {
            let start = self.xs.len() as u32;
            let (s, e) = (b.start as usize, b.end as usize);
            for p in &self.sorted_pos[s..e] {
                self.xs.push(p[0]);
                self.ys.push(p[1]);
                self.zs.push(p[2]);
            }
            self.orig.extend_from_slice(&self.sorted_orig[s..e]);
            let (mut lo, mut hi) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
            for p in &self.sorted_pos[s..e] {
                for a in 0..3 {
                    lo[a] = lo[a].min(p[a]);
                    hi[a] = hi[a].max(p[a]);
                }
            }
            self.nodes.push(Node {
                lo,
                hi,
                start,
                end: self.xs.len() as u32,
                left: u32::MAX,
                right: u32::MAX,
                max_d: f32::INFINITY,
                arg: start,
            });
            return self.nodes.len() as u32 - 1;
        }
        let (mut lo, mut hi) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
        for b in buckets.iter() {
            for a in 0..3 {
                lo[a] = lo[a].min(b.center[a]);
                hi[a] = hi[a].max(b.center[a]);
            }
        }
        let axis = (0..3)
            .max_by(|&a, &b| (hi[a] - lo[a]).total_cmp(&(hi[b] - lo[b])))
            .unwrap_or(0);
        let mid = buckets.len() / 2;
        // Ties resolved by the bucket's grid order, which keeps the build deterministic.
        buckets.select_nth_unstable_by(mid, |x, y| {
            x.center[axis]
                .total_cmp(&y.center[axis])
                .then(x.start.cmp(&y.start))
        });
        let (l, r) = buckets.split_at_mut(mid);
        let left = self.build_node(l);
        let right = self.build_node(r);
        let (ln, rn) = (self.nodes[left as usize], self.nodes[right as usize]);
        self.nodes.push(Node {
            lo: [0, 1, 2].map(|a| ln.lo[a].min(rn.lo[a])),
            hi: [0, 1, 2].map(|a| ln.hi[a].max(rn.hi[a])),
            start: ln.start,
            end: rn.end,
            left,
            right,
            max_d: f32::INFINITY,
            arg: ln.arg,
        });
        self.nodes.len() as u32 - 1
    }

    /// Folds the new sample `s` into every point it may be nearest to, under `node`.
    fn update(&mut self, node: usize, s: [f32; 3]) {
        let n = self.nodes[node];
        let gap = |a: usize| (n.lo[a] - s[a]).max(s[a] - n.hi[a]).max(0.0);
        let (gx, gy, gz) = (gap(0), gap(1), gap(2));
        // Every point inside is at least this far from s, so none would get nearer: skip.
        if gx * gx + gy * gy + gz * gz >= n.max_d {
            return;
        }
        if n.left == u32::MAX {
            let r = n.start as usize..n.end as usize;
            let (xs, ys, zs) = (
                &self.xs[r.clone()],
                &self.ys[r.clone()],
                &self.zs[r.clone()],
            );
            let mind = &mut self.mind[r];
            #[cfg(target_arch = "x86_64")]
            let (best, i) = if self.avx2 {
                // SAFETY: AVX2 was detected at run time.
                unsafe { leaf_update_avx2(xs, ys, zs, mind, s) }
            } else {
                leaf_update(xs, ys, zs, mind, s)
            };
            #[cfg(not(target_arch = "x86_64"))]
            let (best, i) = leaf_update(xs, ys, zs, mind, s);
            let node = &mut self.nodes[node];
            node.max_d = best;
            node.arg = n.start + i as u32;
            return;
        }
        self.update(n.left as usize, s);
        self.update(n.right as usize, s);
        let (l, r) = (self.nodes[n.left as usize], self.nodes[n.right as usize]);
        let take_right = r.max_d > l.max_d
            || (r.max_d == l.max_d && self.orig[r.arg as usize] < self.orig[l.arg as usize]);
        let (max_d, arg) = if take_right {
            (r.max_d, r.arg)
        } else {
            (l.max_d, l.arg)
        };
        let node = &mut self.nodes[node];
        node.max_d = max_d;
        node.arg = arg;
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
