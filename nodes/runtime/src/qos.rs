//! QoS presets by the role a topic plays, matching what ROS 2 tools use for the same roles, so
//! rclpy peers with their usual profiles connect.

use ros2_client::qos::{Durability, History, Reliability, WhenFull};
use ros2_client::QosProfile;
use std::time::Duration;

/// Camera images, clouds, high-rate state: best effort, latest few (rmw `sensor_data`).
pub fn sensor() -> QosProfile {
    QosProfile::subscription_default()
        .reliability(Reliability::BestEffort)
        .history(History::KeepLast { depth: 5 })
}

/// Reliable keep-last-10, volatile: rmw's default profile, what rclpy uses when given a depth.
pub fn reliable() -> QosProfile {
    QosProfile::publisher_default().history(History::KeepLast { depth: 10 })
}

/// Commands to the robot: reliable, but a publisher never blocks the control loop for long
/// waiting on a slow reader (a late command is worse than a dropped one).
pub fn command() -> QosProfile {
    reliable().reliability(Reliability::Reliable {
        when_full: WhenFull::Wait(Duration::from_millis(2)),
    })
}

/// Large reliable streams (images at 30 Hz): a deeper history gives retransmissions room.
pub fn reliable_stream() -> QosProfile {
    reliable()
}

/// Latched data (`/tf_static`, robot description, the part indicator): late joiners get it.
pub fn latched() -> QosProfile {
    QosProfile::publisher_default()
        .durability(Durability::TransientLocal)
        .history(History::KeepLast { depth: 1 })
}

/// `/clock`: rclcpp's ClockQoS (best effort, keep last 1).
pub fn clock() -> QosProfile {
    QosProfile::subscription_default()
}

/// Services: reliable, volatile, keep last 10 (rmw's services default).
pub fn services() -> QosProfile {
    reliable()
}

/// Subscribing to state that others publish (`/joint_states`): best effort matches both
/// reliable and best-effort publishers, and a late sample is useless anyway.
pub fn state_subscription() -> QosProfile {
    sensor().history(History::KeepLast { depth: 10 })
}

/// An action's status topic: rcl_action's default (reliable, transient local, keep last 1).
pub fn action_status() -> QosProfile {
    latched()
}
