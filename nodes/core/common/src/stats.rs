//! Sample statistics for reports and benchmarks.

/// Nearest-rank percentile (`q` in 0..=100) of unsorted samples; non-finite samples are left
/// out. `None` when no sample is left.
pub fn percentile(samples: &[f64], q: f64) -> Option<f64> {
    let mut v: Vec<f64> = samples.iter().copied().filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    percentile_sorted(&v, q)
}

/// Nearest-rank percentile (`q` in 0..=100) of samples sorted ascending. `None` when there is
/// no sample.
pub fn percentile_sorted<T: Copy>(sorted: &[T], q: f64) -> Option<T> {
    let rank = ((q.clamp(0.0, 100.0) / 100.0) * sorted.len() as f64).ceil() as usize;
    sorted.get(rank.clamp(1, sorted.len().max(1)) - 1).copied()
}

/// Wilson score interval for `k` successes in `n` trials at `z` (1.96: 95 %).
pub fn wilson(k: usize, n: usize, z: f64) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let (k, n) = (k as f64, n as f64);
    let p = k / n;
    let z2 = z * z;
    let denom = 1.0 + z2 / n;
    let centre = (p + z2 / (2.0 * n)) / denom;
    let half = z * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt() / denom;
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_rank() {
        let s = [5.0, 1.0, f64::NAN, 3.0, 2.0, 4.0];
        assert_eq!(percentile(&s, 50.0), Some(3.0));
        assert_eq!(percentile(&s, 100.0), Some(5.0));
        assert_eq!(percentile(&s, 0.0), Some(1.0));
        assert_eq!(percentile(&[], 50.0), None);
        assert_eq!(percentile(&[f64::NAN], 50.0), None);
        let v: Vec<f64> = (1..=100).map(f64::from).collect();
        assert_eq!(percentile(&v, 50.0), Some(50.0));
        assert_eq!(percentile(&v, 99.0), Some(99.0));
        assert_eq!(percentile_sorted(&[10u64, 20, 30, 40], 99.0), Some(40));
        assert_eq!(percentile_sorted(&[10u64, 20, 30, 40], 50.0), Some(20));
        assert_eq!(percentile_sorted::<u64>(&[], 50.0), None);
    }

    #[test]
    fn wilson_matches_known_values() {
        // 8 of 10 at 95 %: (0.490, 0.943).
        let (lo, hi) = wilson(8, 10, 1.96);
        assert!(
            (lo - 0.4902).abs() < 1e-3 && (hi - 0.9433).abs() < 1e-3,
            "{lo} {hi}"
        );
        assert_eq!(wilson(0, 0, 1.96), (0.0, 1.0));
        let (lo, hi) = wilson(0, 5, 1.96);
        assert_eq!(lo, 0.0);
        assert!((hi - 0.4345).abs() < 1e-3, "{hi}");
        let (lo, hi) = wilson(10, 10, 1.96);
        assert!(lo > 0.69 && hi == 1.0);
    }
}
