# The closed loop in simulation (what `twinloop demo` starts):
#   twinloop launch assets/launch/sim.yaml [policy:=policies/student] [record:=false] [bag:=bags/x.mcap]
# The twin in sim mode publishes the robot, three RGB-D cameras and the GAPart boxes; fusion
# turns the cameras into /fusion/points; the policy acts on them; the controller turns its
# target poses into JointTrajectory commands that the twin executes; the recorder writes an
# MCAP that Foxglove opens.
description: "twin (sim) + fusion + policy + controller + bag recorder"
args:
  policy: policies/expert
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
  # Per-set fusion stage timings on /fusion/timing (the end-to-end benchmark reads them).
  fusion_timing: false
  # Project each camera as it arrives instead of after the whole set (same clouds).
  fusion_stream: true
  # The controller's per-command timing on /controller/timing (for the end-to-end benchmark).
  controller_timing: false
  # The controller's tick rate.
  controller_rate_hz: 100
  # Command each target on arrival (an early tick) instead of at the next tick (up to a period).
  controller_tick_on_target: true
  record: true
  bag: bags/sim.mcap
  # false: the twin streams nothing but its latched episode messages until /twin/reset is
  # called; `twinloop demo` starts it once the recorder has subscribed to every stream, so the
  # bag holds every message the nodes read (and `twinloop replay` reproduces them exactly).
  twin_autostart: true
nodes:
  - name: twin
    command: twin
    parameters:
      mode: sim
      split: "${split}"
      object_index: "${object_index}"
      seed: "${seed}"
      task: "${task}"
      camera_hz: "${camera_hz}"
      camera_width_px: "${camera_width_px}"
      camera_height_px: "${camera_height_px}"
      autostart: "${twin_autostart}"
    required: true
  - name: fusion
    command: fusion
    parameters: {self_filter: "${self_filter}", publish_timing: "${fusion_timing}", stream_frames: "${fusion_stream}"}
    restart: on-failure
  - name: policy
    command: policy
    parameters: {policy: "${policy}"}
    restart: on-failure
  - name: controller
    command: controller
    parameters: {publish_timing: "${controller_timing}", rate_hz: "${controller_rate_hz}", tick_on_target: "${controller_tick_on_target}"}
    restart: on-failure
  - name: recorder
    command: bag record
    enabled: "${record}"
    # The robot (the twin's URDF on /robot_description, /tf, joint states), the cameras (colour, depth, intrinsics), the fused cloud, the GAPart boxes,
    # the part indicator, task status and the commands: enough for Foxglove and for replay
    # (/policy/inputs and /controller/inputs: what each policy step read and each controller tick
    # took, so a replay repeats their targets and commands exactly; /policy/info: which policy ran,
    # the one `twinloop replay` then loads).
    arguments:
      - -o
      - "${bag}"
      - --compression
      - zstd
      - /tf
      - /tf_static
      - /robot_description
      - /joint_states
      - /fusion/points
      - /twin/gaparts
      - /twin/point_indicator
      - /twin/task
      - /twin/object_joint_states
      - /twin/task_progress
      - /twin/task_success
      - /policy/target_pose
      - /policy/gripper_target
      - /panda_arm_controller/joint_trajectory
      - /panda_gripper/joint_states
      - /controller/gripper_goal
      - /controller/inputs
      - /policy/inputs
      - /policy/info
      - -e
      - "^/camera_(top|left|right)/"
