//! Depth-image post-processing: stereo-like noise, and back-projection of depth pixels.

use super::{DepthNoise, Intrinsics};
use nalgebra::Point3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Per-pixel dropout, then Gaussian noise with a standard deviation growing with z^2.
pub(super) fn apply_noise(depth: &mut [u16], n: &DepthNoise, seed: u64) {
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
        (u as f64 - k.cx) / k.fx * z,
        (v as f64 - k.cy) / k.fy * z,
        z,
    ))
}
