//! Every topic and service of the twinloop graph, in one place: name, message type, QoS role
//! and what it carries. Node defaults, launch files, `twinloop replay`, `twinloop demo` and the
//! recorder's topic list read these; nothing else spells a topic name.
//!
//! Names follow franka_ros2 and realsense2_camera where a real cell has the topic (the arm's
//! `/joint_states`, `<controller>/joint_trajectory`, `/camera_<name>/color/image_raw`); the
//! project's own topics sit under their node's name (`/policy/target_pose`, `~/status`).

use std::marker::PhantomData;
use twinloop_msgs::*;

/// How a topic is used, which sets its QoS on each side (the DDS adapter maps a role to the
/// ROS 2 profiles; rclpy peers with their usual profiles match them).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// Images and clouds: published reliable (retransmissions when a reader keeps up),
    /// subscribed best effort, latest few (rmw's sensor_data), so a slow reader only drops.
    Sensor,
    /// High-rate state (joint states, task status): published reliable without blocking the
    /// publisher for long; subscribed best effort (matches reliable and best-effort writers).
    State,
    /// Commands and targets: reliable, keep last 10; the publisher never blocks for long.
    Command,
    /// Latched: transient local, keep last 1; late joiners get the last value.
    Latched,
    /// `/tf`: reliable, subscribed 100 deep (many frames per burst).
    Tf,
    /// `/tf_static`: latched, 100 deep.
    TfStatic,
    /// A node's record of what it consumed: transient local, 200 deep, so a recorder that
    /// matches late still gets the first entries.
    Journal,
    /// Timing and latency reports: reliable, keep last 10.
    Report,
    /// Snapshots a reader needs each of (GAPart boxes, object joints): reliable, 50 deep.
    Snapshot,
    /// `/clock`: best effort, keep last 1 (rclcpp's ClockQoS).
    Clock,
}

/// A topic of message type `T`.
pub struct Topic<T> {
    /// `/absolute` or `~/private` (resolved against the node's name, as rcl does).
    pub name: &'static str,
    /// The node a `~/` name belongs to (its default name).
    pub node: Option<&'static str>,
    pub role: Role,
    pub doc: &'static str,
    ty: PhantomData<fn() -> T>,
}

// Manual: a derive would require `T: Copy`.
impl<T> Clone for Topic<T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T> Copy for Topic<T> {}

impl<T: RosMessage> Topic<T> {
    const fn public(name: &'static str, role: Role, doc: &'static str) -> Self {
        Topic {
            name,
            node: None,
            role,
            doc,
            ty: PhantomData,
        }
    }

    const fn private(
        node: &'static str,
        name: &'static str,
        role: Role,
        doc: &'static str,
    ) -> Self {
        Topic {
            name,
            node: Some(node),
            role,
            doc,
            ty: PhantomData,
        }
    }

    /// The name with `~/` resolved against the node's default name.
    pub fn absolute(&self) -> String {
        absolute(self.node, self.name)
    }

    pub fn type_name(&self) -> &'static str {
        T::TYPE_NAME
    }

    pub fn info(&self) -> TopicInfo {
        TopicInfo {
            name: self.absolute(),
            type_name: T::TYPE_NAME,
            role: self.role,
            doc: self.doc,
        }
    }
}

/// A topic's description without its type parameter (listings, checks, the recorder).
#[derive(Clone, Debug, PartialEq)]
pub struct TopicInfo {
    pub name: String,
    pub type_name: &'static str,
    pub role: Role,
    pub doc: &'static str,
}

/// A service of type `S` (`/absolute` or `~/private` as topics).
pub struct Service<S> {
    pub name: &'static str,
    pub node: Option<&'static str>,
    pub doc: &'static str,
    ty: PhantomData<fn() -> S>,
}

impl<S> Clone for Service<S> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<S> Copy for Service<S> {}

impl<S: RosService> Service<S> {
    const fn private(node: &'static str, name: &'static str, doc: &'static str) -> Self {
        Service {
            name,
            node: Some(node),
            doc,
            ty: PhantomData,
        }
    }

    pub fn absolute(&self) -> String {
        absolute(self.node, self.name)
    }
}

/// An action of type `A` (absolute names: the cell's actions).
pub struct Action<A> {
    pub name: &'static str,
    pub doc: &'static str,
    ty: PhantomData<fn() -> A>,
}

impl<A> Clone for Action<A> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<A> Copy for Action<A> {}

impl<A: RosAction> Action<A> {
    const fn public(name: &'static str, doc: &'static str) -> Self {
        Action {
            name,
            doc,
            ty: PhantomData,
        }
    }

    pub fn type_name(&self) -> &'static str {
        A::TYPE_NAME
    }
}

/// `name` with `~/` resolved against `node` (a default node name), as rcl does.
fn absolute(node: Option<&str>, name: &str) -> String {
    match (node, name.strip_prefix("~/")) {
        (Some(node), Some(rest)) => format!("/{node}/{rest}"),
        _ => name.to_string(),
    }
}

/// The nodes' default names.
pub mod nodes {
    pub const TWIN: &str = "twin";
    pub const FUSION: &str = "fusion";
    pub const POLICY: &str = "policy";
    pub const CONTROLLER: &str = "controller";
    pub const RECORDER: &str = "recorder";
}

use nodes::{CONTROLLER, FUSION, POLICY, TWIN};

// ------------------------------------------------------------------ the robot (franka_ros2)
pub const JOINT_STATES: Topic<JointState> = Topic::public(
    "/joint_states",
    Role::State,
    "the arm's and fingers' joint states (joint_state_broadcaster; the twin's in sim mode)",
);
pub const TF: Topic<TFMessage> = Topic::public("/tf", Role::Tf, "link poses");
pub const TF_STATIC: Topic<TFMessage> = Topic::public(
    "/tf_static",
    Role::TfStatic,
    "fixed frames: the cameras' optical frames",
);
pub const ROBOT_DESCRIPTION: Topic<StringMsg> = Topic::public(
    "/robot_description",
    Role::Latched,
    "the robot's URDF (as robot_state_publisher)",
);
pub const CLOCK: Topic<Clock> = Topic::public("/clock", Role::Clock, "sim time (use_sim_time)");
/// The arm's joint_trajectory_controller: MoveIt's franka config names it
/// `panda_arm_controller` (franka_bringup's `joint_trajectory_controller`; the controller's
/// `cell.arm_controller` parameter picks).
pub const ARM_CONTROLLER: &str = "/panda_arm_controller";
/// franka_gripper's node (`<arm_id>_gripper`).
pub const GRIPPER: &str = "/panda_gripper";

pub const ARM_COMMAND: Topic<JointTrajectory> = Topic::public(
    "/panda_arm_controller/joint_trajectory",
    Role::Command,
    "arm commands to the robot's joint_trajectory_controller",
);
pub const ARM_FOLLOW: Action<FollowJointTrajectory> = Action::public(
    "/panda_arm_controller/follow_joint_trajectory",
    "the joint_trajectory_controller's action (the controller's cell.arm_interface: action)",
);
pub const ARM_CONTROLLER_STATE: Topic<JointTrajectoryControllerState> = Topic::public(
    "/panda_arm_controller/controller_state",
    Role::State,
    "the joint_trajectory_controller's reference, feedback and error",
);
pub const GRIPPER_JOINT_STATES: Topic<JointState> = Topic::public(
    "/panda_gripper/joint_states",
    Role::State,
    "the two finger joints, each at half the opening",
);
pub const GRIPPER_MOVE: Action<Move> =
    Action::public("/panda_gripper/move", "open or close to a width at a speed");
pub const GRIPPER_GRASP: Action<Grasp> = Action::public(
    "/panda_gripper/grasp",
    "close on an object: width, epsilon, speed, force",
);
pub const GRIPPER_HOMING: Action<Homing> =
    Action::public("/panda_gripper/homing", "calibrate the fingers (ends open)");
pub const GRIPPER_COMMAND: Action<GripperCommandAction> = Action::public(
    "/panda_gripper/gripper_action",
    "control_msgs/GripperCommand: position and max effort",
);

/// The topics and actions of a joint_trajectory_controller named `controller` (`/name`).
pub mod arm {
    pub fn joint_trajectory(controller: &str) -> String {
        format!("{controller}/joint_trajectory")
    }
    pub fn follow_joint_trajectory(controller: &str) -> String {
        format!("{controller}/follow_joint_trajectory")
    }
    pub fn controller_state(controller: &str) -> String {
        format!("{controller}/controller_state")
    }
}

/// franka_gripper's interfaces under its node name `gripper` (`/panda_gripper`).
pub mod gripper {
    pub fn joint_states(gripper: &str) -> String {
        format!("{gripper}/joint_states")
    }
    pub fn action(gripper: &str, name: &str) -> String {
        format!("{gripper}/{name}")
    }
    pub const MOVE: &str = "move";
    pub const GRASP: &str = "grasp";
    pub const HOMING: &str = "homing";
    pub const COMMAND: &str = "gripper_action";
    pub const STOP: &str = "stop";
}

pub const REAL_JOINT_STATES: Topic<JointState> = Topic::public(
    "/robot/joint_states",
    Role::State,
    "twin mode: the real robot's joint states the twin mirrors",
);

// ------------------------------------------------------------------ cameras (realsense2_camera)
/// The three RGB-D cameras of the twin's rig (PartManip's layout).
pub const CAMERA_NAMES: [&str; 3] = ["top", "left", "right"];

/// One camera's topics and frame, as realsense2_camera names them for `camera_<name>`.
pub mod camera {
    pub fn color(name: &str) -> String {
        format!("/camera_{name}/color/image_raw")
    }
    pub fn color_info(name: &str) -> String {
        format!("/camera_{name}/color/camera_info")
    }
    pub fn depth(name: &str) -> String {
        format!("/camera_{name}/aligned_depth_to_color/image_raw")
    }
    pub fn depth_info(name: &str) -> String {
        format!("/camera_{name}/aligned_depth_to_color/camera_info")
    }
    pub fn optical_frame(name: &str) -> String {
        format!("camera_{name}_color_optical_frame")
    }
    /// Topic templates with `{name}` for the camera (the fusion node's parameters).
    pub const COLOR_TEMPLATE: &str = "/camera_{name}/color/image_raw";
    pub const COLOR_INFO_TEMPLATE: &str = "/camera_{name}/color/camera_info";
    pub const DEPTH_TEMPLATE: &str = "/camera_{name}/aligned_depth_to_color/image_raw";
    pub const OPTICAL_FRAME_TEMPLATE: &str = "camera_{name}_color_optical_frame";

    /// `(camera index in `names`, which stream)` of a camera topic, if it is one.
    pub fn parse(topic: &str, names: &[&str]) -> Option<(usize, Stream)> {
        names.iter().enumerate().find_map(|(i, name)| {
            let stream = match topic {
                t if t == color(name) => Stream::Color,
                t if t == depth(name) => Stream::Depth,
                t if t == color_info(name) => Stream::Info,
                _ => return None,
            };
            Some((i, stream))
        })
    }

    /// The streams fusion reads from each camera.
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub enum Stream {
        Color,
        Depth,
        Info,
    }
}

// ------------------------------------------------------------------ fusion
pub const CLOUD: Topic<PointCloud2> = Topic::public(
    "/fusion/points",
    Role::Sensor,
    "the fused cloud: 4096 points in panda_link0, stamped with its camera set's stamp",
);
pub const FUSION_TIMING: Topic<FusionTiming> = Topic::private(
    FUSION,
    "~/timing",
    Role::Report,
    "per set: stage timings (publish_timing)",
);

// ------------------------------------------------------------------ policy
pub const TARGET_POSE: Topic<PoseStamped> = Topic::public(
    "/policy/target_pose",
    Role::Command,
    "the TCP target (panda_hand_tcp), stamped with the sensor data it came from",
);
pub const GRIPPER_TARGET: Topic<Float64> = Topic::public(
    "/policy/gripper_target",
    Role::Command,
    "the gripper opening, both fingers together, m",
);
pub const CLICKED_POINT: Topic<PointStamped> = Topic::public(
    "/clicked_point",
    Role::Command,
    "a point indicator from RViz or Foxglove (\"Publish point\")",
);
pub const POLICY_INPUTS: Topic<PolicyStepInputs> = Topic::private(
    POLICY,
    "~/inputs",
    Role::Journal,
    "what each step read (replay steps on it)",
);
pub const POLICY_INFO: Topic<PolicyInfo> = Topic::private(
    POLICY,
    "~/info",
    Role::Latched,
    "which policy package runs, with its digest",
);
pub const POLICY_LATENCY: Topic<PolicyStepTiming> = Topic::private(
    POLICY,
    "~/latency",
    Role::Report,
    "per step: inference time",
);

// ------------------------------------------------------------------ controller
pub const CONTROLLER_INPUTS: Topic<ControllerTickInputs> = Topic::private(
    CONTROLLER,
    "~/inputs",
    Role::Journal,
    "what each tick consumed (replay ticks on it)",
);
pub const CONTROLLER_STATUS: Topic<ControllerStatus> = Topic::private(
    CONTROLLER,
    "~/status",
    Role::Latched,
    "commanding, holding, idle, disabled or halted, and why",
);
pub const CONTROLLER_GRIPPER_GOAL: Topic<twinloop_msgs::GripperGoal> = Topic::private(
    CONTROLLER,
    "~/gripper_goal",
    Role::Report,
    "each goal sent to the gripper's actions (bags and replay see what actions carry)",
);
pub const CONTROLLER_TIMING: Topic<ControllerTiming> = Topic::private(
    CONTROLLER,
    "~/timing",
    Role::Report,
    "per command that carries a new target: its timing (publish_timing)",
);

// ------------------------------------------------------------------ twin
pub const POINT_INDICATOR: Topic<PointStamped> = Topic::public(
    "/twin/point_indicator",
    Role::Latched,
    "the episode's point indicator (PartManip: the target part's centre at t = 0)",
);
pub const TASK: Topic<TaskInfo> = Topic::public(
    "/twin/task",
    Role::Latched,
    "the episode: object, task, target part and its joint",
);
pub const GAPARTS: Topic<MarkerArray> = Topic::public(
    "/twin/gaparts",
    Role::Snapshot,
    "GAPart boxes (LINE_LIST) and joint axes (ARROW) in panda_link0",
);
pub const OBJECT_JOINT_STATES: Topic<JointState> = Topic::public(
    "/twin/object_joint_states",
    Role::Snapshot,
    "the object's joint positions (one with every GAPart snapshot's stamp)",
);
pub const TASK_SUCCESS: Topic<Bool> = Topic::public(
    "/twin/task_success",
    Role::State,
    "the episode's task is done",
);
pub const TASK_PROGRESS: Topic<Float64> = Topic::public(
    "/twin/task_progress",
    Role::State,
    "motion in the task's direction, m or rad",
);
pub const TRACKING_ERROR: Topic<JointState> = Topic::public(
    "/twin/tracking_error",
    Role::State,
    "twin mode: commanded minus mirrored joint positions",
);
pub const REAL_STATE_STALE: Topic<Bool> = Topic::public(
    "/twin/real_state_stale",
    Role::State,
    "twin mode: the real robot's joint states stopped",
);

// ------------------------------------------------------------------ services
pub const TWIN_RESET: Service<Trigger> =
    Service::private(TWIN, "~/reset", "start the episode its parameters name");
pub const POLICY_RESET: Service<Trigger> =
    Service::private(POLICY, "~/reset", "clear the policy's episode memory");
pub const CONTROLLER_ENABLE: Service<SetBool> = Service::private(
    CONTROLLER,
    "~/enable",
    "start or stop commanding (true also clears a divergence halt)",
);

/// Every fixed-name topic of the graph (cameras: [`camera_topics`]).
pub fn all() -> Vec<TopicInfo> {
    vec![
        JOINT_STATES.info(),
        TF.info(),
        TF_STATIC.info(),
        ROBOT_DESCRIPTION.info(),
        CLOCK.info(),
        ARM_COMMAND.info(),
        ARM_CONTROLLER_STATE.info(),
        GRIPPER_JOINT_STATES.info(),
        REAL_JOINT_STATES.info(),
        CLOUD.info(),
        FUSION_TIMING.info(),
        TARGET_POSE.info(),
        GRIPPER_TARGET.info(),
        CLICKED_POINT.info(),
        POLICY_INPUTS.info(),
        POLICY_INFO.info(),
        POLICY_LATENCY.info(),
        CONTROLLER_INPUTS.info(),
        CONTROLLER_STATUS.info(),
        CONTROLLER_GRIPPER_GOAL.info(),
        CONTROLLER_TIMING.info(),
        POINT_INDICATOR.info(),
        TASK.info(),
        GAPARTS.info(),
        OBJECT_JOINT_STATES.info(),
        TASK_SUCCESS.info(),
        TASK_PROGRESS.info(),
        TRACKING_ERROR.info(),
        REAL_STATE_STALE.info(),
    ]
}

/// The camera topics of the rig: color, depth and both camera_infos of each camera.
pub fn camera_topics() -> Vec<TopicInfo> {
    let info = |name: String, type_name| TopicInfo {
        name,
        type_name,
        role: Role::Sensor,
        doc: "a camera of the rig (realsense2_camera's names)",
    };
    CAMERA_NAMES
        .iter()
        .flat_map(|c| {
            [
                info(camera::color(c), Image::TYPE_NAME),
                info(camera::depth(c), Image::TYPE_NAME),
                info(camera::color_info(c), CameraInfo::TYPE_NAME),
                info(camera::depth_info(c), CameraInfo::TYPE_NAME),
            ]
        })
        .collect()
}

/// What a closed-loop recording holds besides the cameras: the robot (for Foxglove), the
/// cloud, the twin's episode and status, the policy's and controller's outputs and records
/// (so `twinloop replay` reproduces them). `assets/launch/sim.yaml`'s recorder lists these.
pub fn loop_recording() -> Vec<String> {
    [
        TF.info(),
        TF_STATIC.info(),
        ROBOT_DESCRIPTION.info(),
        JOINT_STATES.info(),
        CLOUD.info(),
        GAPARTS.info(),
        POINT_INDICATOR.info(),
        TASK.info(),
        OBJECT_JOINT_STATES.info(),
        TASK_PROGRESS.info(),
        TASK_SUCCESS.info(),
        TARGET_POSE.info(),
        GRIPPER_TARGET.info(),
        ARM_COMMAND.info(),
        GRIPPER_JOINT_STATES.info(),
        CONTROLLER_GRIPPER_GOAL.info(),
        CONTROLLER_INPUTS.info(),
        POLICY_INPUTS.info(),
        POLICY_INFO.info(),
    ]
    .into_iter()
    .map(|t| t.name)
    .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_resolve() {
        let mut names: Vec<String> = all().into_iter().map(|t| t.name).collect();
        names.extend(camera_topics().into_iter().map(|t| t.name));
        let n = names.len();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), n, "a topic name appears twice");
        assert_eq!(CONTROLLER_INPUTS.absolute(), "/controller/inputs");
        assert_eq!(
            CONTROLLER_INPUTS.type_name(),
            "twinloop_msgs/msg/ControllerTickInputs"
        );
        assert_eq!(TWIN_RESET.absolute(), "/twin/reset");
        assert_eq!(CLOUD.absolute(), "/fusion/points");
        assert!(loop_recording()
            .iter()
            .all(|t| all().iter().any(|a| &a.name == t)));
    }

    #[test]
    fn camera_topics_parse_back() {
        use camera::Stream;
        let names = CAMERA_NAMES;
        assert_eq!(
            camera::parse("/camera_left/color/image_raw", &names),
            Some((1, Stream::Color))
        );
        assert_eq!(
            camera::parse("/camera_right/aligned_depth_to_color/image_raw", &names),
            Some((2, Stream::Depth))
        );
        assert_eq!(
            camera::parse("/camera_top/color/camera_info", &names),
            Some((0, Stream::Info))
        );
        assert_eq!(
            camera::parse("/camera_top/aligned_depth_to_color/camera_info", &names),
            None
        );
        assert_eq!(camera::parse("/camera_back/color/image_raw", &names), None);
        assert_eq!(
            camera::COLOR_TEMPLATE.replace("{name}", "top"),
            camera::color("top")
        );
        assert_eq!(
            camera::DEPTH_TEMPLATE.replace("{name}", "top"),
            camera::depth("top")
        );
        assert_eq!(
            camera::COLOR_INFO_TEMPLATE.replace("{name}", "top"),
            camera::color_info("top")
        );
        assert_eq!(
            camera::OPTICAL_FRAME_TEMPLATE.replace("{name}", "top"),
            camera::optical_frame("top")
        );
    }
}
