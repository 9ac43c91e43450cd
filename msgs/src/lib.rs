//! ROS 2 message types used by twinloop: wire-exact Rust mirrors of the .msg layouts, their ROS
//! type names and definition text (for MCAP `ros2msg` schemas), and CDR encoding as the ROS 2
//! middleware puts it on the wire (4-byte encapsulation header + XCDR1 body).
//!
//! Conversions to nalgebra and to pixel/point buffers live in [`convert`], apart from the wire
//! types.

pub mod cdr;
pub mod cell;
pub mod convert;
pub mod dynamic;
pub mod rosbag2;
pub mod schema;
pub mod twinloop;
mod types;
pub mod yaml;

pub use cdr::{from_cdr, to_cdr, CdrError};
pub use cell::*;
pub use twinloop::{
    ControllerStatus, ControllerTickInputs, ControllerTiming, FusionTiming, GripperGoal,
    JointSample, PolicyInfo, PolicyStepInputs, PolicyStepTiming, TaskInfo,
};
pub use types::*;

/// A message type with its ROS identity.
pub trait RosMessage:
    serde::Serialize
    + serde::de::DeserializeOwned
    + ros2_client::Message
    + Clone
    + std::fmt::Debug
    + PartialEq
    + Default
    + Send
    + 'static
{
    /// Full type name as ROS 2 graph tools show it, e.g. `sensor_msgs/msg/Image`.
    const TYPE_NAME: &'static str;

    /// `(package, name)` as ros2-client's `MessageTypeName::new` wants them.
    fn package_and_name() -> (&'static str, &'static str) {
        split_type_name(Self::TYPE_NAME).unwrap_or(("", Self::TYPE_NAME))
    }
}

/// Splits `pkg/msg/Name` (or `pkg/Name`) into `(pkg, Name)`.
pub fn split_type_name(full: &str) -> Option<(&str, &str)> {
    let mut parts = full.split('/');
    let pkg = parts.next()?;
    let second = parts.next()?;
    match parts.next() {
        Some(name) if parts.next().is_none() => Some((pkg, name)),
        None => Some((pkg, second)),
        _ => None,
    }
}

macro_rules! messages {
    ($($ty:ident => $name:literal),* $(,)?) => {
        $(
            impl RosMessage for $ty {
                const TYPE_NAME: &'static str = $name;
            }
            impl ros2_client::Message for $ty {}
        )*
        /// Every message type this crate defines, by full ROS name.
        pub const MESSAGE_TYPES: &[&str] = &[$($name),*];
    };
}

messages! {
    Time => "builtin_interfaces/msg/Time",
    Duration => "builtin_interfaces/msg/Duration",
    Header => "std_msgs/msg/Header",
    StringMsg => "std_msgs/msg/String",
    Float64 => "std_msgs/msg/Float64",
    Bool => "std_msgs/msg/Bool",
    ColorRGBA => "std_msgs/msg/ColorRGBA",
    Point => "geometry_msgs/msg/Point",
    Vector3 => "geometry_msgs/msg/Vector3",
    Quaternion => "geometry_msgs/msg/Quaternion",
    Pose => "geometry_msgs/msg/Pose",
    PointStamped => "geometry_msgs/msg/PointStamped",
    PoseStamped => "geometry_msgs/msg/PoseStamped",
    Transform => "geometry_msgs/msg/Transform",
    TransformStamped => "geometry_msgs/msg/TransformStamped",
    Image => "sensor_msgs/msg/Image",
    CompressedImage => "sensor_msgs/msg/CompressedImage",
    RegionOfInterest => "sensor_msgs/msg/RegionOfInterest",
    CameraInfo => "sensor_msgs/msg/CameraInfo",
    PointField => "sensor_msgs/msg/PointField",
    PointCloud2 => "sensor_msgs/msg/PointCloud2",
    JointState => "sensor_msgs/msg/JointState",
    JointTrajectoryPoint => "trajectory_msgs/msg/JointTrajectoryPoint",
    JointTrajectory => "trajectory_msgs/msg/JointTrajectory",
    Twist => "geometry_msgs/msg/Twist",
    MultiDOFJointTrajectoryPoint => "trajectory_msgs/msg/MultiDOFJointTrajectoryPoint",
    MultiDOFJointTrajectory => "trajectory_msgs/msg/MultiDOFJointTrajectory",
    TFMessage => "tf2_msgs/msg/TFMessage",
    Clock => "rosgraph_msgs/msg/Clock",
    UVCoordinate => "visualization_msgs/msg/UVCoordinate",
    MeshFile => "visualization_msgs/msg/MeshFile",
    Marker => "visualization_msgs/msg/Marker",
    MarkerArray => "visualization_msgs/msg/MarkerArray",
    TriggerRequest => "std_srvs/srv/Trigger_Request",
    TriggerResponse => "std_srvs/srv/Trigger_Response",
    SetBoolRequest => "std_srvs/srv/SetBool_Request",
    SetBoolResponse => "std_srvs/srv/SetBool_Response",
    JointSample => "twinloop_msgs/msg/JointSample",
    ControllerTickInputs => "twinloop_msgs/msg/ControllerTickInputs",
    PolicyStepInputs => "twinloop_msgs/msg/PolicyStepInputs",
    PolicyInfo => "twinloop_msgs/msg/PolicyInfo",
    PolicyStepTiming => "twinloop_msgs/msg/PolicyStepTiming",
    TaskInfo => "twinloop_msgs/msg/TaskInfo",
    ControllerStatus => "twinloop_msgs/msg/ControllerStatus",
    GripperGoal => "twinloop_msgs/msg/GripperGoal",
    ControllerTiming => "twinloop_msgs/msg/ControllerTiming",
    FusionTiming => "twinloop_msgs/msg/FusionTiming",
}

/// Invokes `$mac!(ARGS.. T1, T2, ..)` with every message type (not the service halves), so
/// code that must cover each type (relays, golden tests) shares one list.
#[macro_export]
macro_rules! with_message_types {
    ($mac:ident!($($args:tt)*)) => {
        $mac!($($args)* $crate::Time, $crate::Duration, $crate::Header, $crate::StringMsg, $crate::Float64, $crate::Bool, $crate::ColorRGBA, $crate::Point, $crate::Vector3, $crate::Quaternion, $crate::Pose, $crate::PointStamped, $crate::PoseStamped, $crate::Transform, $crate::TransformStamped, $crate::Image, $crate::CompressedImage, $crate::RegionOfInterest, $crate::CameraInfo, $crate::PointField, $crate::PointCloud2, $crate::JointState, $crate::JointTrajectoryPoint, $crate::JointTrajectory, $crate::Twist, $crate::MultiDOFJointTrajectoryPoint, $crate::MultiDOFJointTrajectory, $crate::TFMessage, $crate::Clock, $crate::UVCoordinate, $crate::MeshFile, $crate::Marker, $crate::MarkerArray, $crate::JointSample, $crate::ControllerTickInputs, $crate::PolicyStepInputs, $crate::PolicyInfo, $crate::PolicyStepTiming, $crate::TaskInfo, $crate::ControllerStatus, $crate::GripperGoal, $crate::ControllerTiming, $crate::FusionTiming, $crate::GripperCommand, $crate::JointTolerance, $crate::JointComponentTolerance, $crate::JointTrajectoryControllerState, $crate::FollowJointTrajectoryGoal, $crate::FollowJointTrajectoryResult, $crate::FollowJointTrajectoryFeedback, $crate::GripperCommandGoal, $crate::GripperCommandResult, $crate::GripperCommandFeedback, $crate::GraspEpsilon, $crate::GraspGoal, $crate::GraspResult, $crate::GraspFeedback, $crate::MoveGoal, $crate::MoveResult, $crate::MoveFeedback, $crate::HomingGoal, $crate::HomingResult, $crate::HomingFeedback)
    };
}

/// ROS service types: request and response messages and the service's full name.
pub trait RosService {
    type Request: RosMessage;
    type Response: RosMessage;
    const TYPE_NAME: &'static str;
}

pub struct Trigger;
impl RosService for Trigger {
    type Request = TriggerRequest;
    type Response = TriggerResponse;
    const TYPE_NAME: &'static str = "std_srvs/srv/Trigger";
}

pub struct SetBool;
impl RosService for SetBool {
    type Request = SetBoolRequest;
    type Response = SetBoolResponse;
    const TYPE_NAME: &'static str = "std_srvs/srv/SetBool";
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn type_names_split() {
        assert_eq!(
            split_type_name("sensor_msgs/msg/Image"),
            Some(("sensor_msgs", "Image"))
        );
        assert_eq!(
            split_type_name("std_msgs/Header"),
            Some(("std_msgs", "Header"))
        );
        assert_eq!(split_type_name("Image"), None);
        assert_eq!(split_type_name("a/b/c/d"), None);
        assert_eq!(Image::package_and_name(), ("sensor_msgs", "Image"));
    }

    #[test]
    fn every_type_has_a_definition() {
        for t in MESSAGE_TYPES.iter().chain(CELL_TYPES) {
            assert!(schema::definition(t).is_some(), "no definition for {t}");
            assert!(schema::ros2msg_schema(t).is_ok(), "no schema for {t}");
        }
    }
}
