# Twin deployment on a real Panda (PartManip section 5.4):
#   twinloop launch assets/launch/twin.yaml [policy:=policies/student] [object_index:=3] ...
# Run it beside franka_ros2 (same ROS_DOMAIN_ID): the robot's bringup publishes /joint_states
# and runs a joint_trajectory_controller named panda_arm_controller.
#
# The twin runs in twin mode: its arm mirrors the robot's /joint_states (read through the
# remap of its `real_joint_states_topic`), the cabinet stays simulated and is moved by the
# mirrored arm, and its three cameras render that scene. The twin's own joint states go to
# /twin/joint_states, its link transforms to /twin/tf and its URDF to /twin/robot_description,
# so that the robot's /joint_states and robot_state_publisher's /tf and /robot_description
# have one source each. Fusion fuses the twin's cameras, the policy
# acts on the cloud, and the controller sends JointTrajectory to the robot's
# /panda_arm_controller/joint_trajectory (the twin reads the same commands for its tracking
# error on /twin/tracking_error).
#
# The controller's divergence monitor is on: when the robot's state is stale or frozen, or the
# robot stops following, it stops commanding, logs why at ERROR and on /controller/status, and
# stays stopped until `twinloop service call /controller/enable std_srvs/srv/SetBool "{data: true}"`
# (`ros2 service call` takes the same words).
# The controller has no restart: a controller that died must not come back by itself.
#
# Two machines (the policy's GPU box beside the robot PC): on the robot host
#   twinloop launch assets/launch/twin.yaml compute_host:=false with_policy:=false
# and on the compute host, same ROS_DOMAIN_ID,
#   twinloop launch assets/launch/twin.yaml robot_host:=false
# (DDS discovery by multicast; cameras and clouds cross the link).
#
# The gripper is franka_gripper's: Grasp and Move goals to /panda_gripper/{grasp,move}, its
# width read from /panda_gripper/joint_states. franka_bringup's own arm controller is named
# joint_trajectory_controller: run with arm_controller:=/joint_trajectory_controller there
# (docs/deployment.md lists the controller's cell.* parameters).
description: "twin deployment: twin (mirroring the real robot) + fusion + policy + controller -> real arm"
args:
  policy: policies/expert
  # The cabinet in front of the real robot, as the twin's episode (split, index, seed, task).
  split: heldout_intra
  object_index: 0
  seed: 0
  task: open_drawer
  camera_hz: 15
  # The cameras' resolution; demo and eval set it from the policy's manifest (`camera_px` on
  # its points input: the resolution its training clouds were rendered at).
  camera_width_px: 640
  camera_height_px: 480
  # The fusion's self-filter (drop the robot's own points); demo and eval set it from the
  # policy's manifest (`robot = "kept"` or `"removed"` on its points input).
  self_filter: true
  # false: leave the policy out and publish /policy/target_pose yourself (teleoperation, tests).
  with_policy: true
  # The divergence monitor's window: the arm may trail the commands by this long (s).
  divergence_lag_s: 0.25
  # The real cell's interfaces (docs/deployment.md): the arm's joint_trajectory_controller
  # (franka_bringup's own is /joint_trajectory_controller), `topic` or `action`, and
  # franka_gripper's node and grasp force (N, at most 70).
  arm_controller: /panda_arm_controller
  arm_interface: topic
  gripper: /panda_gripper
  grasp_force_n: 60
  # Which half runs here: twin + controller (robot host), fusion + policy (compute host).
  robot_host: true
  compute_host: true
nodes:
  - name: twin
    command: twin
    enabled: "${robot_host}"
    parameters:
      mode: twin
      split: "${split}"
      object_index: "${object_index}"
      seed: "${seed}"
      task: "${task}"
      camera_hz: "${camera_hz}"
      camera_width_px: "${camera_width_px}"
      camera_height_px: "${camera_height_px}"
      real_joint_states_topic: /robot/joint_states
      arm_controller: "${arm_controller}"
      gripper: "${gripper}"
      # The mirrored fingers only touch the handle (the real fingers stop on it): hold the part
      # while both touch it and the command squeezes.
      world: {grasp_assist: true}
    remap:
      /robot/joint_states: /joint_states
      /joint_states: /twin/joint_states
      /tf: /twin/tf
      /robot_description: /twin/robot_description
    restart: on-failure
    required: true
  - name: fusion
    command: fusion
    enabled: "${compute_host}"
    parameters: {self_filter: "${self_filter}"}
    restart: on-failure
  - name: policy
    command: policy
    enabled: "${with_policy}"
    parameters: {policy: "${policy}"}
    restart: on-failure
  - name: controller
    command: controller
    enabled: "${robot_host}"
    parameters:
      divergence: {enabled: true, stale_s: 0.5, max_error_rad: 0.1, for_s: 0.3, lag_s: "${divergence_lag_s}"}
      # arm_listeners 2: the robot's controller and the twin, which reads the commands too.
      cell: {arm_controller: "${arm_controller}", arm_interface: "${arm_interface}", gripper: "${gripper}", grasp_force_n: "${grasp_force_n}", arm_listeners: 2}
    restart: never
    required: true
