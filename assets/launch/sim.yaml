# The closed loop in simulation (what `twinloop demo` starts), in launch_ros's YAML format:
#   twinloop launch assets/launch/sim.yaml [policy:=policies/student] [record:=false] [bag:=bags/x.mcap]
# The twin in sim mode publishes the robot, three RGB-D cameras and the GAPart boxes; fusion
# turns the cameras into /fusion/points; the policy acts on them; the controller turns its
# target poses into JointTrajectory commands that the twin executes; the recorder writes an
# MCAP that Foxglove opens. `pkg: twinloop` nodes are twinloop subcommands; `respawn:
# on-failure` is twinloop's restart policy (launch's `respawn: true` restarts on every exit).
launch:
  - arg: {name: policy, default: policies/expert}
  - arg: {name: split, default: heldout_intra}
  - arg: {name: object_index, default: "0"}
  - arg: {name: seed, default: "0"}
  - arg: {name: task, default: open_drawer}
  - arg: {name: camera_hz, default: "15"}
  # The cameras' resolution; demo and eval set it from the policy's manifest (`camera_px` on
  # its points input: the resolution its training clouds were rendered at).
  - arg: {name: camera_width_px, default: "640"}
  - arg: {name: camera_height_px, default: "480"}
  # The fusion's self-filter (drop the robot's own points); demo and eval set it from the
  # policy's manifest (`robot = "kept"` or `"removed"` on its points input).
  - arg: {name: self_filter, default: "true"}
  # Per-set fusion stage timings on /fusion/timing (the end-to-end benchmark reads them).
  - arg: {name: fusion_timing, default: "false"}
  # Project each camera as it arrives instead of after the whole set (same clouds).
  - arg: {name: fusion_stream, default: "true"}
  # The controller's per-command timing on /controller/timing (for the end-to-end benchmark).
  - arg: {name: controller_timing, default: "false"}
  # The controller's tick rate.
  - arg: {name: controller_rate_hz, default: "100"}
  # Command each target on arrival (an early tick) instead of at the next tick (up to a period).
  - arg: {name: controller_tick_on_target, default: "true"}
  - arg: {name: record, default: "true"}
  - arg: {name: bag, default: bags/sim.mcap}
  # false: the twin streams nothing but its latched episode messages until /twin/reset is
  # called; `twinloop demo` starts it once the recorder has subscribed to every stream, so the
  # bag holds every message the nodes read (and `twinloop replay` reproduces them exactly).
  - arg: {name: twin_autostart, default: "true"}
  - node:
      pkg: twinloop
      exec: twin
      name: twin
      param:
        - {name: mode, value: sim}
        - {name: split, value: $(var split)}
        - {name: object_index, value: $(var object_index)}
        - {name: seed, value: $(var seed)}
        - {name: task, value: $(var task)}
        - {name: camera_hz, value: $(var camera_hz)}
        - {name: camera_width_px, value: $(var camera_width_px)}
        - {name: camera_height_px, value: $(var camera_height_px)}
        - {name: autostart, value: $(var twin_autostart)}
      on_exit: shutdown
  - node:
      pkg: twinloop
      exec: fusion
      name: fusion
      param:
        - {name: self_filter, value: $(var self_filter)}
        - {name: publish_timing, value: $(var fusion_timing)}
        - {name: stream_frames, value: $(var fusion_stream)}
      respawn: on-failure
  - node:
      pkg: twinloop
      exec: policy
      name: policy
      param: [{name: policy, value: $(var policy)}]
      respawn: on-failure
  - node:
      pkg: twinloop
      exec: controller
      name: controller
      param:
        - {name: publish_timing, value: $(var controller_timing)}
        - {name: rate_hz, value: $(var controller_rate_hz)}
        - {name: tick_on_target, value: $(var controller_tick_on_target)}
      respawn: on-failure
  # The robot (the twin's URDF on /robot_description, /tf, joint states), the cameras (colour,
  # depth, intrinsics), the fused cloud, the GAPart boxes, the part indicator, task status and
  # the commands: enough for Foxglove and for replay (/policy/inputs and /controller/inputs:
  # what each policy step read and each controller tick took, so a replay repeats their targets
  # and commands exactly; /policy/info: which policy ran, the one `twinloop replay` then loads).
  - node:
      pkg: twinloop
      exec: bag
      name: recorder
      if: $(var record)
      args: >-
        record -o $(var bag) --compression zstd
        /tf /tf_static /robot_description /joint_states /fusion/points
        /twin/gaparts /twin/point_indicator /twin/task /twin/object_joint_states
        /twin/task_progress /twin/task_success /policy/target_pose /policy/gripper_target
        /panda_arm_controller/joint_trajectory /panda_gripper/joint_states
        /controller/gripper_goal /controller/inputs /policy/inputs /policy/info
        -e '^/camera_(top|left|right)/'
