# Replays a recorded bag's sensor streams through fusion + policy + controller:
#   twinloop launch assets/launch/replay.yaml bag:=bags/demo_....mcap [policy:=policies/student]
# The bag supplies the robot state, TF, cameras and the twin's part topics; its recorded
# policy and controller outputs are left out so the live nodes' commands are the only ones
# (remapped under /replay so they cannot reach a robot). The player publishes /clock and the
# nodes run on it (use_sim_time), so the recorded stamps are fresh to them.
description: "bag play + fusion + policy + controller"
args:
  bag: null
  policy: policies/expert
  rate: 1.0
  # The fusion's self-filter (drop the robot's own points); demo and eval set it from the
  # policy's manifest (`robot = "kept"` or `"removed"` on its points input).
  self_filter: true
nodes:
  - name: player
    command: bag play
    required: true
    arguments:
      - "${bag}"
      - --rate
      - "${rate}"
      - --delay
      - "2"
      - --clock
      - "100"
      - --topics
      - /tf
      - /tf_static
      - /joint_states
      - /twin/gaparts
      - /twin/point_indicator
      - /twin/task
      - /twin/object_joint_states
      - /camera_top/color/image_raw
      - /camera_top/color/camera_info
      - /camera_top/aligned_depth_to_color/image_raw
      - /camera_top/aligned_depth_to_color/camera_info
      - /camera_left/color/image_raw
      - /camera_left/color/camera_info
      - /camera_left/aligned_depth_to_color/image_raw
      - /camera_left/aligned_depth_to_color/camera_info
      - /camera_right/color/image_raw
      - /camera_right/color/camera_info
      - /camera_right/aligned_depth_to_color/image_raw
      - /camera_right/aligned_depth_to_color/camera_info
  - name: fusion
    command: fusion
    parameters: {self_filter: "${self_filter}", use_sim_time: true}
    restart: on-failure
  - name: policy
    command: policy
    parameters: {policy: "${policy}", use_sim_time: true}
    remap: {/policy/target_pose: /replay/policy/target_pose, /policy/gripper_target: /replay/policy/gripper_target}
    restart: on-failure
  - name: controller
    command: controller
    parameters:
      use_sim_time: true
      topics:
        target_pose: /replay/policy/target_pose
        gripper_target: /replay/policy/gripper_target
      # The replayed commands go where no robot listens.
      cell: {arm_controller: /replay/panda_arm_controller, gripper: /replay/panda_gripper}
    restart: on-failure
