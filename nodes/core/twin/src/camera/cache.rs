//! Frame-to-frame reuse: a tile's pixels depend only on its candidate primitives, in order, so
//! a tile whose candidates are the same unchanged primitives as in the previous frame keeps
//! its pixels.

use super::{CameraConfig, RenderPrimitive};

/// One camera's last frame for [`render_cached`](super::render_cached): its config and scene,
/// each tile's candidates (scene indices, in test order) and the image before noise.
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

    /// Keep this frame (`tiles`: each tile's candidates as prepared indices, `scene_of`: the
    /// scene index of each prepared primitive; the image before noise) for the next one.
    pub(super) fn store(
        &mut self,
        cam: &CameraConfig,
        scene: &[RenderPrimitive],
        (tiles, scene_of): (&[Vec<u32>], &[u32]),
        dirty: &[bool],
        (rgb, depth_mm): (&[u8], &[u16]),
    ) {
        self.tiles_cast = dirty.iter().filter(|d| **d).count();
        self.tiles = tiles
            .iter()
            .map(|l| l.iter().map(|&p| scene_of[p as usize]).collect())
            .collect();
        self.cam = Some(cam.clone());
        self.scene.clear();
        self.scene.extend_from_slice(scene);
        self.rgb = rgb.to_vec();
        self.depth_mm = depth_mm.to_vec();
    }
}

/// The tiles to cast (`tiles` and `scene_of` as for [`RenderCache::store`]) and the image to
/// cast them into. With a cache of this camera over a scene of the same length: the tiles
/// whose candidates differ from the cached frame's or include a changed primitive, into the
/// cached image itself (its other tiles are already right). Otherwise every tile, into a
/// blank image of `pixels` pixels.
pub(super) fn tiles_to_cast(
    cache: Option<&mut RenderCache>,
    cam: &CameraConfig,
    scene: &[RenderPrimitive],
    (tiles, scene_of): (&[Vec<u32>], &[u32]),
    pixels: usize,
) -> (Vec<bool>, Vec<u8>, Vec<u16>) {
    match cache {
        Some(c)
            if c.cam.as_ref() == Some(cam)
                && c.scene.len() == scene.len()
                && c.tiles.len() == tiles.len()
                && c.depth_mm.len() == pixels =>
        {
            let changed: Vec<bool> = scene.iter().zip(&c.scene).map(|(a, b)| a != b).collect();
            let dirty = tiles
                .iter()
                .zip(&c.tiles)
                .map(|(new, old)| {
                    new.len() != old.len()
                        || new
                            .iter()
                            .zip(old)
                            .any(|(&p, &s)| scene_of[p as usize] != s || changed[s as usize])
                })
                .collect();
            (
                dirty,
                std::mem::take(&mut c.rgb),
                std::mem::take(&mut c.depth_mm),
            )
        }
        _ => (
            vec![true; tiles.len()],
            vec![0u8; pixels * 3],
            vec![0u16; pixels],
        ),
    }
}
