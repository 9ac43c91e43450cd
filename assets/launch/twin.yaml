# Twin deployment on a real Panda (PartManip section 5.4), in launch_ros's YAML format:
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
launch:
  - arg: {name: policy, default: policies/expert}
  # The cabinet in front of the real robot, as the twin's episode (split, index, seed, task).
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
  # false: leave the policy out and publish /policy/target_pose yourself (teleoperation, tests).
  - arg: {name: with_policy, default: "true"}
  # The divergence monitor's window: the arm may trail the commands by this long (s).
  - arg: {name: divergence_lag_s, default: "0.25"}
  # The real cell's interfaces (docs/deployment.md): the arm's joint_trajectory_controller
  # (franka_bringup's own is /joint_trajectory_controller), `topic` or `action`, and
  # franka_gripper's node and grasp force (N, at most 70).
  - arg: {name: arm_controller, default: /panda_arm_controller}
  - arg: {name: arm_interface, default: topic}
  - arg: {name: gripper, default: /panda_gripper}
  - arg: {name: grasp_force_n, default: "60"}
  # Which half runs here: twin + controller (robot host), fusion + policy (compute host).
  - arg: {name: robot_host, default: "true"}
  - arg: {name: compute_host, default: "true"}
  - node:
      pkg: twinloop
      exec: twin
      name: twin
      if: $(var robot_host)
      param:
        - {name: mode, value: twin}
        - {name: split, value: $(var split)}
        - {name: object_index, value: $(var object_index)}
        - {name: seed, value: $(var seed)}
        - {name: task, value: $(var task)}
        - {name: camera_hz, value: $(var camera_hz)}
        - {name: camera_width_px, value: $(var camera_width_px)}
        - {name: camera_height_px, value: $(var camera_height_px)}
        - {name: real_joint_states_topic, value: /robot/joint_states}
        - {name: arm_controller, value: $(var arm_controller)}
        - {name: gripper, value: $(var gripper)}
        # The mirrored fingers only touch the handle (the real fingers stop on it): hold the
        # part while both touch it and the command squeezes.
        - name: world
          param: [{name: grasp_assist, value: true}]
      remap:
        - {from: /robot/joint_states, to: /joint_states}
        - {from: /joint_states, to: /twin/joint_states}
        - {from: /tf, to: /twin/tf}
        - {from: /robot_description, to: /twin/robot_description}
      respawn: on-failure
      on_exit: shutdown
  - node:
      pkg: twinloop
      exec: fusion
      name: fusion
      if: $(var compute_host)
      param: [{name: self_filter, value: $(var self_filter)}]
      respawn: on-failure
  - node:
      pkg: twinloop
      exec: policy
      name: policy
      if: $(var with_policy)
      param: [{name: policy, value: $(var policy)}]
      respawn: on-failure
  - node:
      pkg: twinloop
      exec: controller
      name: controller
      if: $(var robot_host)
      param:
        - name: divergence
          param:
            - {name: enabled, value: true}
            - {name: stale_s, value: 0.5}
            - {name: max_error_rad, value: 0.1}
            - {name: for_s, value: 0.3}
            - {name: lag_s, value: $(var divergence_lag_s)}
        # arm_listeners 2: the robot's controller and the twin, which reads the commands too.
        - name: cell
          param:
            - {name: arm_controller, value: $(var arm_controller)}
            - {name: arm_interface, value: $(var arm_interface)}
            - {name: gripper, value: $(var gripper)}
            - {name: grasp_force_n, value: $(var grasp_force_n)}
            - {name: arm_listeners, value: 2}
      on_exit: shutdown
