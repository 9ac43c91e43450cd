//! twinloop-robot: the Panda model, forward/inverse kinematics, collision checking, the safety
//! filter every outgoing joint command passes through, and the controller core. Plain library
//! code: time and state are inputs, failures are typed values.

// Fixed-size joint loops index several arrays at once.
#![allow(clippy::needless_range_loop)]

pub mod collision;
pub mod controller;
pub mod divergence;
pub mod geometry;
pub mod ik;
pub mod jtc;
pub mod mesh;
pub mod model;
pub mod panda;
pub mod safety;

pub use collision::{CollisionConfig, CollisionError, CollisionModel, Contact, EnvBox};
pub use controller::{
    ArmTick, ArmTrajectory, ControllerConfig, ControllerCore, ControllerError, GripperTarget,
    IkMode, InputError, Reason, Tick, TrajectoryPoint, MIN_EARLY_TICK,
};
pub use divergence::{DivergenceConfig, DivergenceMonitor, Halt};
pub use geometry::{CollisionShape, ConvexHull, ElementShapes, GeometryError, MeshError};
pub use ik::{pose_error, IkConfig, IkError, IkSolution, IkSolver};
pub use model::{
    env_search_path, fixed_or_upper_prismatic, search_path_from, Arm, AttachedLink, Chain,
    ChainJoint, ChainLink, JointKind, JointLimits, ModelError, UrdfModel,
};
pub use safety::{Command, SafetyConfig, SafetyError, SafetyLimits, SafetyState};
