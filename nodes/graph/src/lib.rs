//! The twinloop node graph without DDS. Each node's behaviour is a state machine: typed ROS
//! messages in with the time they arrived, typed messages out, time always given, never read.
//! The DDS adapters (`twinloop <node>`), `twinloop replay` and the tests drive the same
//! machines, so a bag replayed through them gives the live nodes' outputs again.
//!
//! - [`interfaces`]: every topic and service of the graph: name, type and QoS role.
//! - [`controller`], [`fusion`], [`policy`], [`twin`]: one state machine per node.
//! - [`tf`]: the TF buffer the nodes share; [`log`]: the log lines they emit.
//! - [`core_loop`]: the cores' closed loop in one thread (the expert's episodes in the twin).

pub mod action;
pub mod cell_client;
pub mod controller;
pub mod core_loop;
pub mod fusion;
pub mod interfaces;
pub mod log;
pub mod policy;
pub mod tf;
pub mod twin;

pub use log::{Level, Log};

/// The robot base frame every node works in (REP-103, franka_ros2's name).
pub const BASE_FRAME: &str = twinloop_robot::panda::BASE_LINK;
