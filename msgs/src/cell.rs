//! The real cell's interfaces beyond the common packages: control_msgs (the
//! joint_trajectory_controller's action and state, the gripper command action) and franka_msgs
//! (franka_gripper's actions), mirrored from their .msg/.action files field for field. An
//! action's goal, result and feedback are the messages `pkg/action/Name_Goal`, `_Result` and
//! `_Feedback`; [`RosAction`] names the three.

use crate::{Duration, Header, JointTrajectory, JointTrajectoryPoint, MultiDOFJointTrajectory};
use crate::{MultiDOFJointTrajectoryPoint, RosMessage};
use serde::{Deserialize, Serialize};

/// A ROS action type: its goal, result and feedback messages and its full name.
pub trait RosAction {
    type Goal: RosMessage;
    type Result: RosMessage;
    type Feedback: RosMessage;
    /// e.g. `franka_msgs/action/Grasp`.
    const TYPE_NAME: &'static str;
}

// ---------------------------------------------------------------- control_msgs
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GripperCommand {
    pub position: f64,
    pub max_effort: f64,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct JointTolerance {
    pub name: String,
    pub position: f64,
    pub velocity: f64,
    pub acceleration: f64,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct JointComponentTolerance {
    pub joint_name: String,
    pub component: u16,
    pub position: f64,
    pub velocity: f64,
    pub acceleration: f64,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct JointTrajectoryControllerState {
    pub header: Header,
    pub joint_names: Vec<String>,
    pub reference: JointTrajectoryPoint,
    pub feedback: JointTrajectoryPoint,
    pub error: JointTrajectoryPoint,
    pub output: JointTrajectoryPoint,
    pub multi_dof_joint_names: Vec<String>,
    pub multi_dof_reference: MultiDOFJointTrajectoryPoint,
    pub multi_dof_feedback: MultiDOFJointTrajectoryPoint,
    pub multi_dof_error: MultiDOFJointTrajectoryPoint,
    pub multi_dof_output: MultiDOFJointTrajectoryPoint,
    pub speed_scaling_factor: f64,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FollowJointTrajectoryGoal {
    pub trajectory: JointTrajectory,
    pub multi_dof_trajectory: MultiDOFJointTrajectory,
    pub path_tolerance: Vec<JointTolerance>,
    pub component_path_tolerance: Vec<JointComponentTolerance>,
    pub goal_tolerance: Vec<JointTolerance>,
    pub component_goal_tolerance: Vec<JointComponentTolerance>,
    pub goal_time_tolerance: Duration,
}

/// `error_code` values of a FollowJointTrajectory result.
pub mod follow_error {
    pub const SUCCESSFUL: i32 = 0;
    pub const INVALID_GOAL: i32 = -1;
    pub const INVALID_JOINTS: i32 = -2;
    pub const OLD_HEADER_TIMESTAMP: i32 = -3;
    pub const PATH_TOLERANCE_VIOLATED: i32 = -4;
    pub const GOAL_TOLERANCE_VIOLATED: i32 = -5;
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FollowJointTrajectoryResult {
    pub error_code: i32,
    pub error_string: String,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FollowJointTrajectoryFeedback {
    pub header: Header,
    pub joint_names: Vec<String>,
    pub desired: JointTrajectoryPoint,
    pub actual: JointTrajectoryPoint,
    pub error: JointTrajectoryPoint,
    pub index: i32,
    pub multi_dof_joint_names: Vec<String>,
    pub multi_dof_desired: MultiDOFJointTrajectoryPoint,
    pub multi_dof_actual: MultiDOFJointTrajectoryPoint,
    pub multi_dof_error: MultiDOFJointTrajectoryPoint,
    pub multi_dof_index: i32,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GripperCommandGoal {
    pub command: GripperCommand,
}

/// GripperCommand's result and feedback (the same fields).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GripperCommandResult {
    pub position: f64,
    pub effort: f64,
    pub stalled: bool,
    pub reached_goal: bool,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GripperCommandFeedback {
    pub position: f64,
    pub effort: f64,
    pub stalled: bool,
    pub reached_goal: bool,
}

// ---------------------------------------------------------------- franka_msgs
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GraspEpsilon {
    pub inner: f64,
    pub outer: f64,
}

impl Default for GraspEpsilon {
    /// The .msg defaults (5 mm each way).
    fn default() -> Self {
        GraspEpsilon {
            inner: 0.005,
            outer: 0.005,
        }
    }
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GraspGoal {
    pub width: f64,
    pub epsilon: GraspEpsilon,
    pub speed: f64,
    pub force: f64,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MoveGoal {
    pub width: f64,
    pub speed: f64,
}

/// Homing's goal has no fields; the wire carries one placeholder byte, as rosidl generates.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct HomingGoal {
    pub structure_needs_at_least_one_member: u8,
}

macro_rules! cell_messages {
    ($($ty:ident => $name:literal),* $(,)?) => {
        $(
            impl RosMessage for $ty {
                const TYPE_NAME: &'static str = $name;
            }
            impl ros2_client::Message for $ty {}
        )*
        /// Every type this module defines, by full ROS name.
        pub const CELL_TYPES: &[&str] = &[$($name),*];
    };
}

/// The franka_gripper actions share their result and feedback layouts but not the type
/// names, so each gets its own pair.
macro_rules! franka_action {
    ($action:ident, $goal:ty, $result:ident, $feedback:ident) => {
        #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
        pub struct $result {
            pub success: bool,
            pub error: String,
        }
        #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
        pub struct $feedback {
            pub current_width: f64,
        }
        pub struct $action;
        impl RosAction for $action {
            type Goal = $goal;
            type Result = $result;
            type Feedback = $feedback;
            const TYPE_NAME: &'static str = concat!("franka_msgs/action/", stringify!($action));
        }
    };
}

franka_action!(Grasp, GraspGoal, GraspResult, GraspFeedback);
franka_action!(Move, MoveGoal, MoveResult, MoveFeedback);
franka_action!(Homing, HomingGoal, HomingResult, HomingFeedback);

pub struct FollowJointTrajectory;
impl RosAction for FollowJointTrajectory {
    type Goal = FollowJointTrajectoryGoal;
    type Result = FollowJointTrajectoryResult;
    type Feedback = FollowJointTrajectoryFeedback;
    const TYPE_NAME: &'static str = "control_msgs/action/FollowJointTrajectory";
}

pub struct GripperCommandAction;
impl RosAction for GripperCommandAction {
    type Goal = GripperCommandGoal;
    type Result = GripperCommandResult;
    type Feedback = GripperCommandFeedback;
    const TYPE_NAME: &'static str = "control_msgs/action/GripperCommand";
}

cell_messages! {
    GripperCommand => "control_msgs/msg/GripperCommand",
    JointTolerance => "control_msgs/msg/JointTolerance",
    JointComponentTolerance => "control_msgs/msg/JointComponentTolerance",
    JointTrajectoryControllerState => "control_msgs/msg/JointTrajectoryControllerState",
    FollowJointTrajectoryGoal => "control_msgs/action/FollowJointTrajectory_Goal",
    FollowJointTrajectoryResult => "control_msgs/action/FollowJointTrajectory_Result",
    FollowJointTrajectoryFeedback => "control_msgs/action/FollowJointTrajectory_Feedback",
    GripperCommandGoal => "control_msgs/action/GripperCommand_Goal",
    GripperCommandResult => "control_msgs/action/GripperCommand_Result",
    GripperCommandFeedback => "control_msgs/action/GripperCommand_Feedback",
    GraspEpsilon => "franka_msgs/msg/GraspEpsilon",
    GraspGoal => "franka_msgs/action/Grasp_Goal",
    GraspResult => "franka_msgs/action/Grasp_Result",
    GraspFeedback => "franka_msgs/action/Grasp_Feedback",
    MoveGoal => "franka_msgs/action/Move_Goal",
    MoveResult => "franka_msgs/action/Move_Result",
    MoveFeedback => "franka_msgs/action/Move_Feedback",
    HomingGoal => "franka_msgs/action/Homing_Goal",
    HomingResult => "franka_msgs/action/Homing_Result",
    HomingFeedback => "franka_msgs/action/Homing_Feedback",
}

const GRIPPER_RESULT: &str = "bool success\nstring error\n";
const GRIPPER_FEEDBACK: &str = "float64 current_width\n";
const GRIPPER_COMMAND_STATE: &str =
    "float64 position\nfloat64 effort\nbool stalled\nbool reached_goal\n";

/// Field lists of the .msg/.action files (comments left out), by full type name.
pub(crate) const DEFINITIONS: &[(&str, &str)] = &[
    (
        "control_msgs/msg/GripperCommand",
        "float64 position\nfloat64 max_effort\n",
    ),
    (
        "control_msgs/msg/JointTolerance",
        "string name\nfloat64 position\nfloat64 velocity\nfloat64 acceleration\n",
    ),
    (
        "control_msgs/msg/JointComponentTolerance",
        "uint16 X_AXIS=1\nuint16 Y_AXIS=2\nuint16 Z_AXIS=3\nuint16 TRANSLATION=4\nuint16 ROTATION=5\n\
string joint_name\nuint16 component\nfloat64 position\nfloat64 velocity\nfloat64 acceleration\n",
    ),
    (
        "control_msgs/msg/JointTrajectoryControllerState",
        "std_msgs/Header header\nstring[] joint_names\n\
trajectory_msgs/JointTrajectoryPoint reference\ntrajectory_msgs/JointTrajectoryPoint feedback\n\
trajectory_msgs/JointTrajectoryPoint error\ntrajectory_msgs/JointTrajectoryPoint output\n\
string[] multi_dof_joint_names\n\
trajectory_msgs/MultiDOFJointTrajectoryPoint multi_dof_reference\n\
trajectory_msgs/MultiDOFJointTrajectoryPoint multi_dof_feedback\n\
trajectory_msgs/MultiDOFJointTrajectoryPoint multi_dof_error\n\
trajectory_msgs/MultiDOFJointTrajectoryPoint multi_dof_output\n\
float64 speed_scaling_factor\n",
    ),
    (
        "control_msgs/action/FollowJointTrajectory_Goal",
        "trajectory_msgs/JointTrajectory trajectory\n\
trajectory_msgs/MultiDOFJointTrajectory multi_dof_trajectory\n\
control_msgs/JointTolerance[] path_tolerance\n\
control_msgs/JointComponentTolerance[] component_path_tolerance\n\
control_msgs/JointTolerance[] goal_tolerance\n\
control_msgs/JointComponentTolerance[] component_goal_tolerance\n\
builtin_interfaces/Duration goal_time_tolerance\n",
    ),
    (
        "control_msgs/action/FollowJointTrajectory_Result",
        "int32 SUCCESSFUL=0\nint32 INVALID_GOAL=-1\nint32 INVALID_JOINTS=-2\n\
int32 OLD_HEADER_TIMESTAMP=-3\nint32 PATH_TOLERANCE_VIOLATED=-4\nint32 GOAL_TOLERANCE_VIOLATED=-5\n\
int32 error_code\nstring error_string\n",
    ),
    (
        "control_msgs/action/FollowJointTrajectory_Feedback",
        "std_msgs/Header header\nstring[] joint_names\n\
trajectory_msgs/JointTrajectoryPoint desired\ntrajectory_msgs/JointTrajectoryPoint actual\n\
trajectory_msgs/JointTrajectoryPoint error\nint32 index\nstring[] multi_dof_joint_names\n\
trajectory_msgs/MultiDOFJointTrajectoryPoint multi_dof_desired\n\
trajectory_msgs/MultiDOFJointTrajectoryPoint multi_dof_actual\n\
trajectory_msgs/MultiDOFJointTrajectoryPoint multi_dof_error\nint32 multi_dof_index\n",
    ),
    (
        "control_msgs/action/GripperCommand_Goal",
        "control_msgs/GripperCommand command\n",
    ),
    ("control_msgs/action/GripperCommand_Result", GRIPPER_COMMAND_STATE),
    ("control_msgs/action/GripperCommand_Feedback", GRIPPER_COMMAND_STATE),
    ("franka_msgs/msg/GraspEpsilon", "float64 inner 0.005\nfloat64 outer 0.005\n"),
    (
        "franka_msgs/action/Grasp_Goal",
        "float64 width\nfranka_msgs/GraspEpsilon epsilon\nfloat64 speed\nfloat64 force\n",
    ),
    ("franka_msgs/action/Grasp_Result", GRIPPER_RESULT),
    ("franka_msgs/action/Grasp_Feedback", GRIPPER_FEEDBACK),
    ("franka_msgs/action/Move_Goal", "float64 width\nfloat64 speed\n"),
    ("franka_msgs/action/Move_Result", GRIPPER_RESULT),
    ("franka_msgs/action/Move_Feedback", GRIPPER_FEEDBACK),
    (
        "franka_msgs/action/Homing_Goal",
        "uint8 structure_needs_at_least_one_member\n",
    ),
    ("franka_msgs/action/Homing_Result", GRIPPER_RESULT),
    ("franka_msgs/action/Homing_Feedback", GRIPPER_FEEDBACK),
];
