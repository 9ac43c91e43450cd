//! Ray-cast RGB-D cameras. Poses are optical frames (REP-103: z forward, x right, y down)
//! in the base frame `panda_link0`. Depth is z-depth in millimetres (u16, 0 = no return),
//! aligned to the colour image (one ray per pixel gives both).
//!
//! - `config`: intrinsics, pose, range and noise of one camera;
//! - `rig`: PartManip's three cameras;
//! - `render`: scene preparation, tile culling and the threads that cast the tiles;
//! - `simd`: the branch-free tile kernels, compiled a second time for AVX2;
//! - `cache`: frame-to-frame reuse of unchanged tiles;
//! - `depth`: depth noise and deprojection.

mod cache;
mod config;
mod depth;
mod render;
mod rig;
mod simd;
#[cfg(test)]
mod tests;

pub use cache::RenderCache;
pub use config::{optical_look_at, CameraConfig, DepthNoise, Intrinsics};
pub use depth::deproject;
pub use render::{render, render_cached};
pub use rig::default_rig;

use crate::shapes::Shape;
use nalgebra::Isometry3;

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
