//! twinloop-fusion: N calibrated RGB-D views -> one fixed-size colored cloud in `panda_link0`.
//!
//! Plain library code, no DDS: the node adapter validates messages with [`validate_depth`],
//! [`validate_color`] and [`validate_camera_info`], pairs them with [`ApproxSync`], builds
//! [`CameraFrame`]s and calls [`FusionPipeline::run`], then publishes
//! [`Cloud::pack_pointcloud2`].

pub mod cloud;
pub mod config;
pub mod fps;
pub mod input;
pub mod pipeline;
pub mod ratelimit;
pub mod shapes;
pub mod sync;
pub mod synthetic;
mod voxel;

pub use cloud::{pack_rgb, Cloud, PointCloud2Layout, PointFieldSpec, FIELDS, POINT_STEP};
pub use config::{ConfigError, FusionConfig};
pub use fps::{coverage_radius, fps_exact, FpsSampler};
pub use input::{
    validate_camera_info, validate_color, validate_depth, CameraFrame, ColorEncoding, ColorImage,
    DepthEncoding, DepthImage, InputError, Intrinsics, RawImage,
};
pub use pipeline::{FusionError, FusionPipeline, StageTimings};
pub use ratelimit::LogLimiter;
pub use shapes::{shape_contains, RobotShape, ShapeError, ShapeKind, MAX_SHAPES};
pub use sync::{ApproxSync, SyncConfig, SyncConfigError, SyncError, SyncEvent, SyncedSet};

/// The frame every output point is expressed in.
pub const BASE_FRAME: &str = "panda_link0";
