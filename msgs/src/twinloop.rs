//! The `twinloop_msgs` package: the types of twinloop's own topics. Their .msg files are in
//! `msgs/twinloop_msgs/msg/` (a ROS package: build it in a colcon workspace so rclpy/rclcpp
//! peers can read these topics); field order here mirrors them exactly.

use crate::Time;
use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct JointSample {
    pub stamp: Time,
    pub name: Vec<String>,
    pub position: Vec<f64>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ControllerTickInputs {
    pub stamp: Time,
    pub time_origin: Time,
    pub early: bool,
    pub joint_states: Vec<JointSample>,
    pub targets: Vec<Time>,
    pub gripper_widths: Vec<f64>,
    pub enable: Vec<bool>,
    pub cell_faults: Vec<String>,
    pub arm_linked: Vec<bool>,
}

/// Bounded sequences of at most one element (`Time[<=1]`) stand for optional stamps.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PolicyStepInputs {
    pub stamp: Time,
    pub reset: bool,
    pub indicator: Vec<Time>,
    pub joint_state: Vec<Time>,
    pub cloud: Vec<Time>,
    pub object_joint_state: Vec<Time>,
    pub gaparts: Vec<Time>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PolicyInfo {
    pub name: String,
    pub kind: String,
    pub package: String,
    pub digest: String,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PolicyStepTiming {
    pub stamp: Time,
    pub step_ms: f64,
    pub p50_ms: f64,
    pub p99_ms: f64,
    pub steps: u64,
    pub published: u64,
    pub clipped: bool,
    pub phase: String,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TaskInfo {
    pub stamp: Time,
    pub episode: u64,
    pub object_id: String,
    pub split: String,
    pub object_index: u64,
    pub seed: u64,
    pub task: String,
    pub target_part: String,
    pub handle: String,
    pub joint: String,
    pub joint_type: String,
    pub lower: f64,
    pub upper: f64,
    pub target_motion: f64,
    pub object_urdf: String,
    pub object_pose: crate::Pose,
    pub start_position: f64,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ControllerStatus {
    pub stamp: Time,
    pub state: String,
    pub reason: String,
    pub gripper: String,
    pub gripper_width: f64,
    pub gripper_reason: String,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GripperGoal {
    pub stamp: Time,
    pub action: String,
    pub width: f64,
    pub speed: f64,
    pub force: f64,
    pub epsilon_inner: f64,
    pub epsilon_outer: f64,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ControllerTiming {
    pub target_stamp: Time,
    pub target_received: Time,
    pub tick: Time,
    pub published: Time,
    pub early: bool,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FusionTiming {
    pub stamp: Time,
    pub latency_ms: f64,
    pub cameras: Vec<String>,
    pub partial: bool,
    pub self_filter_setup_ms: f64,
    pub project_voxelize_ms: f64,
    pub voxel_finish_ms: f64,
    pub fps_ms: f64,
    pub total_ms: f64,
    pub sets: u64,
    pub published: u64,
    pub skipped_stale: u64,
    pub streamed_frames: u64,
    pub set_to_publish_ms: f64,
    pub received_ms: Vec<f64>,
}

/// An optional stamp as a `Time[<=1]` field, and back.
pub fn optional_stamp(ns: Option<i64>) -> Vec<Time> {
    ns.map(Time::from_nanos).into_iter().collect()
}

/// The stamp of a `Time[<=1]` field (`None` when empty).
pub fn stamp_of(field: &[Time]) -> Option<i64> {
    field.first().map(Time::as_nanos)
}

/// The .msg definitions, by full type name (for the schema table).
pub(crate) const DEFINITIONS: &[(&str, &str)] = &[
    (
        "twinloop_msgs/msg/JointSample",
        include_str!("../twinloop_msgs/msg/JointSample.msg"),
    ),
    (
        "twinloop_msgs/msg/ControllerTickInputs",
        include_str!("../twinloop_msgs/msg/ControllerTickInputs.msg"),
    ),
    (
        "twinloop_msgs/msg/PolicyStepInputs",
        include_str!("../twinloop_msgs/msg/PolicyStepInputs.msg"),
    ),
    (
        "twinloop_msgs/msg/PolicyInfo",
        include_str!("../twinloop_msgs/msg/PolicyInfo.msg"),
    ),
    (
        "twinloop_msgs/msg/PolicyStepTiming",
        include_str!("../twinloop_msgs/msg/PolicyStepTiming.msg"),
    ),
    (
        "twinloop_msgs/msg/TaskInfo",
        include_str!("../twinloop_msgs/msg/TaskInfo.msg"),
    ),
    (
        "twinloop_msgs/msg/ControllerStatus",
        include_str!("../twinloop_msgs/msg/ControllerStatus.msg"),
    ),
    (
        "twinloop_msgs/msg/GripperGoal",
        include_str!("../twinloop_msgs/msg/GripperGoal.msg"),
    ),
    (
        "twinloop_msgs/msg/ControllerTiming",
        include_str!("../twinloop_msgs/msg/ControllerTiming.msg"),
    ),
    (
        "twinloop_msgs/msg/FusionTiming",
        include_str!("../twinloop_msgs/msg/FusionTiming.msg"),
    ),
];
