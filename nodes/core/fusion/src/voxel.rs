//! Voxel downsampling: points accumulate into an open-addressing hash keyed by voxel index;
//! each occupied voxel yields the centroid and mean color of its points, in first-seen order.

#[derive(Debug, Clone, Copy, Default)]
struct Acc {
    sum: [f32; 3],
    rgb: [u32; 3],
    n: u32,
}

const EMPTY: u64 = u64::MAX;

#[derive(Debug)]
pub(crate) struct VoxelAccum {
    /// `key << 32 | voxel index`; `EMPTY` marks a free slot.
    table: Vec<u64>,
    bits: u32,
    acc: Vec<Acc>,
}

impl Default for VoxelAccum {
    fn default() -> Self {
        VoxelAccum {
            table: vec![EMPTY; 1 << 16],
            bits: 16,
            acc: Vec::new(),
        }
    }
}

impl VoxelAccum {
    pub(crate) fn reset(&mut self) {
        self.table.fill(EMPTY);
        self.acc.clear();
    }

    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.acc.len()
    }

    #[inline]
    fn slot(key: u32, bits: u32) -> usize {
        (key.wrapping_mul(0x9E37_79B1) >> (32 - bits)) as usize
    }

    /// Adds `n` points with coordinate sum `sum` and color sum `rgb` to voxel number `idx`
    /// (from [`VoxelAccum::find_or_insert`]).
    #[inline]
    pub(crate) fn add(&mut self, idx: u32, sum: [f32; 3], rgb: [u32; 3], n: u32) {
        if let Some(a) = self.acc.get_mut(idx as usize) {
            for i in 0..3 {
                a.sum[i] += sum[i];
                a.rgb[i] += rgb[i];
            }
            a.n += n;
        }
    }

    /// The voxel number of `key` (`key != u32::MAX`), allocating it on first sight.
    pub(crate) fn find_or_insert(&mut self, key: u32) -> u32 {
        let mask = self.table.len() - 1;
        let mut s = Self::slot(key, self.bits);
        loop {
            let e = self.table[s];
            if e == EMPTY {
                let idx = self.acc.len() as u32;
                self.table[s] = (u64::from(key) << 32) | u64::from(idx);
                self.acc.push(Acc::default());
                if self.acc.len() * 2 > self.table.len() {
                    self.grow();
                }
                return idx;
            }
            if (e >> 32) as u32 == key {
                return e as u32;
            }
            s = (s + 1) & mask;
        }
    }

    fn grow(&mut self) {
        self.bits += 1;
        let old = std::mem::replace(&mut self.table, vec![EMPTY; 1 << self.bits]);
        let mask = self.table.len() - 1;
        for e in old.into_iter().filter(|&e| e != EMPTY) {
            let mut s = Self::slot((e >> 32) as u32, self.bits);
            while self.table[s] != EMPTY {
                s = (s + 1) & mask;
            }
            self.table[s] = e;
        }
    }

    /// Writes each voxel's centroid and rounded mean color; returns how many points they hold.
    pub(crate) fn finish(&self, xyz: &mut Vec<[f32; 3]>, rgb: &mut Vec<[u8; 3]>) -> usize {
        xyz.clear();
        rgb.clear();
        let mut total = 0usize;
        for a in &self.acc {
            let n = a.n.max(1);
            let inv = 1.0 / n as f32;
            xyz.push([a.sum[0] * inv, a.sum[1] * inv, a.sum[2] * inv]);
            rgb.push(a.rgb.map(|s| ((s + n / 2) / n).min(255) as u8));
            total += a.n as usize;
        }
        total
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn centroids_and_growth() {
        let mut v = VoxelAccum::default();
        // Enough distinct keys to force several table growths.
        for k in 0..200_000u32 {
            let i = v.find_or_insert(k * 7);
            v.add(i, [k as f32, 0.0, 0.0], [10, 20, 30], 1);
            let j = v.find_or_insert(k * 7);
            assert_eq!(i, j);
            v.add(j, [k as f32 + 1.0, 2.0, 0.0], [11, 20, 31], 1);
        }
        assert_eq!(v.len(), 200_000);
        let (mut xyz, mut rgb) = (Vec::new(), Vec::new());
        assert_eq!(v.finish(&mut xyz, &mut rgb), 400_000);
        assert_eq!(xyz[5], [5.5, 1.0, 0.0]);
        assert_eq!(rgb[5], [11, 20, 31]); // (10 + 11 + 1) / 2 rounds half up
        v.reset();
        assert_eq!(v.len(), 0);
    }
}
