//! twinloop-policy: the policy runner core (no DDS).
//!
//! - [`manifest`]: `policies/<name>/policy.toml`, the typed description of a policy package.
//! - [`obs`]: observations (cloud, joints, indicator, privileged part state) and the tensor
//!   builder shared by the runner and training-data dumps.
//! - [`onnx`]: tract-onnx models checked against the manifest, optimised once.
//! - [`onnx_ops`]: plan rewrites for what tract runs slowly (the PointNet's max over points).
//! - [`action`]: output decoding and clipping into a TCP target + gripper width.
//! - [`expert`]: the scripted part-canonicalised expert.
//! - [`runner`]: [`PolicyRunner`], what the node adapter calls.
//! - [`synthetic`]: a deterministic observation for cross-engine checks and benchmarks.

pub mod action;
pub mod expert;
pub mod manifest;
pub mod obs;
pub mod onnx;
pub mod onnx_ops;
pub mod runner;
pub mod synthetic;

pub use action::Action;
pub use expert::{ExpertConfig, ExpertTask, PartBox, PartJoint, PartObservation, Phase};
pub use manifest::Manifest;
pub use obs::{CloudRef, Input, JointObs, Observation};
pub use runner::{InputTensor, Latency, PolicyRunner};

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PolicyError {
    #[error("io: {0}")]
    Io(String),
    #[error("manifest: {0}")]
    Manifest(String),
    #[error("model: {0}")]
    Model(String),
    #[error("no {0} received yet")]
    Missing(Input),
    #[error("{input} is stale ({age_s:.3} s old)")]
    Stale { input: Input, age_s: f64 },
    #[error("bad input: {0}")]
    BadInput(String),
    #[error("non-finite output dropped: {0}")]
    NonFinite(String),
    #[error("inference failed: {0}")]
    Inference(String),
    #[error("internal: {0}")]
    Internal(String),
}
