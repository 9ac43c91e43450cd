//! twinloop-fusion: N calibrated RGB-D views -> one fixed-size colored cloud in `panda_link0`.
//!
//! Plain library code, no DDS: the node adapter validates messages with [`validate_depth`],
//! [`validate_color`] and [`validate_camera_info`], pairs them with [`ApproxSync`], builds
//! [`CameraFrame`]s and calls [`FusionPipeline::run`], then publishes
//! [`Cloud::pack_pointcloud2`].
//!
//! ```
//! use twinloop_fusion::synthetic::{bench_config, bench_views, ViewMessages};
//! use twinloop_fusion::*;
//!
//! // Three rendered 640x480 views as a camera driver would publish them (16UC1 + rgb8).
//! let views: Vec<ViewMessages> = bench_views().into_iter().map(ViewMessages::new).collect();
//! let mut frames = Vec::new();
//! for v in &views {
//!     let k = &v.view.intrinsics;
//!     let raw = |encoding, bpp: u32, data| RawImage {
//!         width: k.width, height: k.height, encoding, is_bigendian: 0,
//!         step: k.width * bpp, data, frame_id: "cam_color_optical_frame",
//!     };
//!     let depth = validate_depth(&raw("16UC1", 2, &v.depth))?;
//!     let color = validate_color(&raw("rgb8", 3, &v.color))?;
//!     let info = validate_camera_info(k.width, k.height, &k.k(), "cam_color_optical_frame")?;
//!     // base_T_optical comes from TF in the node.
//!     frames.push(CameraFrame::new(depth, color, info, v.view.base_t_optical, 42)?);
//! }
//! let mut pipeline = FusionPipeline::new(bench_config())?;
//! let cloud = pipeline.run(&frames, &[])?;
//! assert_eq!(cloud.points.len(), 4096);
//! let mut data = Vec::new();
//! let layout = cloud.pack_pointcloud2(&mut data);
//! assert_eq!((layout.width, layout.point_step, data.len()), (4096, 16, 4096 * 16));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod cloud;
pub mod config;
pub mod fps;
pub mod input;
pub mod pipeline;
pub mod shapes;
pub mod sync;
pub mod synthetic;
mod voxel;

pub use cloud::{pack_rgb, Cloud, PointCloud2Layout, PointFieldSpec, FIELDS, POINT_STEP};
pub use config::{ConfigError, FusionConfig};
pub use fps::{coverage_radius, fps_exact, FpsSampler};
pub use input::{
    validate_camera_info, validate_color, validate_depth, CameraFrame, ColorEncoding, ColorImage,
    DepthEncoding, DepthImage, InputError, Intrinsics, RawImage, ValidImage,
};
pub use pipeline::{FusionError, FusionPipeline, StageTimings};
pub use shapes::{shape_contains, RobotShape, ShapeError, ShapeKind, MAX_SHAPES};
pub use sync::{ApproxSync, SyncConfig, SyncConfigError, SyncError, SyncEvent, SyncedSet};

/// The frame every output point is expressed in.
pub const BASE_FRAME: &str = "panda_link0";
