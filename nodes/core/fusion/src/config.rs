//! Pipeline configuration (serde, units in names, validated).

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The fusion pipeline's settings. All lengths in metres, in the base frame `panda_link0`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FusionConfig {
    /// Depth readings outside `[min_depth_m, max_depth_m]` (along the optical axis) are dropped.
    pub min_depth_m: f64,
    pub max_depth_m: f64,
    /// Workspace crop box corners in the base frame. The default starts 5 mm above z = 0, so a
    /// ground plane under the robot base is cropped away while objects standing on it stay.
    pub workspace_min_m: [f64; 3],
    pub workspace_max_m: [f64; 3],
    /// Edge of the downsampling voxel; each occupied voxel becomes its points' centroid and mean color.
    pub voxel_size_m: f64,
    /// Exact size of the output cloud.
    pub num_points: usize,
    /// Robot shapes are inflated by this margin before removing points inside them.
    pub self_filter_padding_m: f64,
}

impl Default for FusionConfig {
    fn default() -> Self {
        FusionConfig {
            min_depth_m: 0.1,
            max_depth_m: 3.0,
            workspace_min_m: [-0.2, -0.8, 0.005],
            workspace_max_m: [1.4, 0.8, 1.5],
            voxel_size_m: 0.005,
            num_points: 4096,
            self_filter_padding_m: 0.01,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Error)]
#[error("fusion config: {0}")]
pub struct ConfigError(pub String);

/// Voxel keys are `u32`, so the workspace may hold at most this many voxels.
pub(crate) const MAX_VOXELS: u64 = u32::MAX as u64;

impl FusionConfig {
    pub fn validate(&self) -> Result<(), ConfigError> {
        let err = |m: String| Err(ConfigError(m));
        let finite = [
            self.min_depth_m,
            self.max_depth_m,
            self.voxel_size_m,
            self.self_filter_padding_m,
        ]
        .iter()
        .chain(&self.workspace_min_m)
        .chain(&self.workspace_max_m)
        .all(|v| v.is_finite());
        if !finite {
            return err("every value must be finite".into());
        }
        if !(self.min_depth_m >= 0.0 && self.min_depth_m < self.max_depth_m) {
            return err(format!(
                "need 0 <= min_depth_m < max_depth_m, got {} and {}",
                self.min_depth_m, self.max_depth_m
            ));
        }
        for a in 0..3 {
            if self.workspace_min_m[a] >= self.workspace_max_m[a] {
                return err(format!(
                    "workspace_min_m {:?} must be below workspace_max_m {:?} on every axis",
                    self.workspace_min_m, self.workspace_max_m
                ));
            }
        }
        if self.voxel_size_m < 1e-4 {
            return err(format!(
                "voxel_size_m must be at least 0.0001, got {}",
                self.voxel_size_m
            ));
        }
        let cells: f64 = (0..3)
            .map(|a| {
                ((self.workspace_max_m[a] - self.workspace_min_m[a]) / self.voxel_size_m).ceil()
            })
            .product();
        if cells > MAX_VOXELS as f64 {
            return err(format!(
                "workspace holds {cells:.3e} voxels of {} m, more than {MAX_VOXELS}: use a larger voxel_size_m or a smaller box",
                self.voxel_size_m
            ));
        }
        if self.num_points == 0 || self.num_points > u32::MAX as usize {
            return err(format!(
                "num_points must be in 1..=2^32-1, got {}",
                self.num_points
            ));
        }
        if self.self_filter_padding_m < 0.0 {
            return err(format!(
                "self_filter_padding_m must be >= 0, got {}",
                self.self_filter_padding_m
            ));
        }
        Ok(())
    }
}
