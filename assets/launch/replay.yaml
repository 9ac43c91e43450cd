# Replays a recorded bag's sensor streams through fusion + policy + controller:
#   twinloop launch assets/launch/replay.yaml bag:=bags/demo_....mcap [policy:=policies/student]
# The bag supplies the robot state, TF, cameras and the twin's part topics; its recorded
# policy and controller outputs are left out so the live nodes' commands are the only ones
# (remapped under /replay so they cannot reach a robot). The player publishes /clock and the
# nodes run on it (use_sim_time), so the recorded stamps are fresh to them.
launch:
  - arg: {name: bag, description: "the bag (a file or a bag directory)"}
  - arg: {name: policy, default: policies/expert}
  - arg: {name: rate, default: "1.0"}
  # The fusion's self-filter (drop the robot's own points); demo and eval set it from the
  # policy's manifest (`robot = "kept"` or `"removed"` on its points input).
  - arg: {name: self_filter, default: "true"}
  - node:
      pkg: twinloop
      exec: bag
      name: player
      on_exit: shutdown
      args: >-
        play $(var bag) --rate $(var rate) --delay 2 --clock 100 --topics
        /tf /tf_static /joint_states /twin/gaparts /twin/point_indicator /twin/task
        /twin/object_joint_states
        /camera_top/color/image_raw /camera_top/color/camera_info
        /camera_top/aligned_depth_to_color/image_raw /camera_top/aligned_depth_to_color/camera_info
        /camera_left/color/image_raw /camera_left/color/camera_info
        /camera_left/aligned_depth_to_color/image_raw /camera_left/aligned_depth_to_color/camera_info
        /camera_right/color/image_raw /camera_right/color/camera_info
        /camera_right/aligned_depth_to_color/image_raw /camera_right/aligned_depth_to_color/camera_info
  - node:
      pkg: twinloop
      exec: fusion
      name: fusion
      param:
        - {name: self_filter, value: $(var self_filter)}
        - {name: use_sim_time, value: true}
      respawn: on-failure
  - node:
      pkg: twinloop
      exec: policy
      name: policy
      param:
        - {name: policy, value: $(var policy)}
        - {name: use_sim_time, value: true}
      remap:
        - {from: /policy/target_pose, to: /replay/policy/target_pose}
        - {from: /policy/gripper_target, to: /replay/policy/gripper_target}
      respawn: on-failure
  - node:
      pkg: twinloop
      exec: controller
      name: controller
      param:
        - {name: use_sim_time, value: true}
        - name: topics
          param:
            - {name: target_pose, value: /replay/policy/target_pose}
            - {name: gripper_target, value: /replay/policy/gripper_target}
        # The replayed commands go where no robot listens.
        - name: cell
          param:
            - {name: arm_controller, value: /replay/panda_arm_controller}
            - {name: gripper, value: /replay/panda_gripper}
      respawn: on-failure
