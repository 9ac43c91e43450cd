//! twinloop-twin: the digital twin core (no DDS).
//!
//! - [`objects`]: procedural GAPart-annotated cabinets and part canonical frames.
//! - [`model`]: URDF -> rigid-body model (primitive shapes, fixed links merged).
//! - [`world`]: rapier3d world with the Panda multibody, one articulated object, the table.
//! - [`camera`]: ray-cast RGB-D cameras (RealSense-style u16 millimetre depth).
//! - [`script`]: a scripted grasp-and-move expert for tests and benchmarks.

pub mod camera;
pub mod model;
pub mod objects;
pub mod script;
pub mod shapes;
pub mod world;

pub use camera::{CameraConfig, Intrinsics, RgbdFrame};
pub use objects::{ObjectAnnotation, PartFrame, PartKind, Split};
pub use world::{EpisodeSpec, Mode, Task, World, WorldConfig};

#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum TwinError {
    #[error("config: {0}")]
    Config(String),
    #[error("io: {0}")]
    Io(String),
    #[error("urdf: {0}")]
    Urdf(String),
    #[error("geometry: {0}")]
    Geometry(String),
    #[error("bad command: {0}")]
    Command(String),
    #[error("physics blow-up: {0}")]
    BlowUp(String),
}

impl From<twinloop_robot::ModelError> for TwinError {
    fn from(e: twinloop_robot::ModelError) -> TwinError {
        match e {
            twinloop_robot::ModelError::Parse(m) => TwinError::Urdf(m),
            e => TwinError::Urdf(e.to_string()),
        }
    }
}
