//! A deterministic synthetic observation (a cloud around a cabinet front, a reachable arm pose):
//! the same inputs for checking a policy package's tensors across engines (`twinloop
//! dump-observation`, `tests/policy/ort_check.py`) and for benchmarks.

use crate::{CloudRef, JointObs, Observation};

pub struct Synthetic {
    pub xyz: Vec<[f32; 3]>,
    pub rgb: Vec<[u8; 3]>,
    pub joints: JointObs,
    pub indicator_m: [f64; 3],
    pub now_s: f64,
}

impl Synthetic {
    pub fn new(seed: u64, n: usize) -> Synthetic {
        // SplitMix64: no rand dependency for a fixture generator.
        let mut s = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut next = move || {
            s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = s;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        };
        let xyz = (0..n)
            .map(|_| {
                [
                    (0.6 + 0.4 * next()) as f32,
                    (-0.3 + 0.6 * next()) as f32,
                    (0.8 * next()) as f32,
                ]
            })
            .collect();
        let rgb = (0..n)
            .map(|_| {
                [
                    (next() * 255.0) as u8,
                    (next() * 255.0) as u8,
                    (next() * 255.0) as u8,
                ]
            })
            .collect();
        let q = twinloop_robot::panda::READY;
        let qd = std::array::from_fn(|i| 0.01 * i as f64);
        Synthetic {
            xyz,
            rgb,
            joints: JointObs {
                stamp_s: 10.0,
                q,
                qd,
                gripper_width_m: 0.08,
            },
            indicator_m: [0.65, 0.05, 0.35],
            now_s: 10.02,
        }
    }

    pub fn observation(&self) -> Observation<'_> {
        Observation {
            cloud: Some(CloudRef {
                stamp_s: 10.0,
                xyz_m: &self.xyz,
                rgb: &self.rgb,
            }),
            joints: Some(self.joints),
            indicator_m: Some(self.indicator_m),
            part: None,
        }
    }
}
