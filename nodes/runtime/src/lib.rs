//! The node runtime every twinloop node shares: ROS 2 command-line conventions, typed
//! parameters, QoS presets by role, sim time, logging and clean shutdown, on ros2-client.
//! Node logic lives in the cores; this crate is only the adapter side.

// One ROS 2 distro per build (Cargo.toml's features): ros2-client's distro features are cumulative,
// so two of them would silently build the newer one.
#[cfg(any(
    all(feature = "humble", any(feature = "jazzy", feature = "kilted")),
    all(feature = "jazzy", feature = "kilted")
))]
compile_error!(
    "choose one ROS 2 distro feature: build with --no-default-features --features jazzy (or humble)"
);

pub mod args;
pub mod graph;
pub mod liblog;
pub mod names;
pub mod node;
pub mod params;
pub mod qos;
pub mod raw;
pub mod realtime;
pub mod transport;
pub mod wake;

pub use args::{LogLevel, RosArgs};
pub use node::{
    domain_id_from_env, request_shutdown, shared_context, shutdown_requested, Logger, RosNode,
    RuntimeError,
};
pub use params::{NodeConfig, ParamBinding, ParamValue};
pub use ros2_client::{Publisher, Subscription};
pub use wake::Wake;
