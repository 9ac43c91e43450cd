# What the controller is doing (/controller/status, latched; on a change and once a second).
builtin_interfaces/Time stamp
# commanding | holding | idle | disabled | halted
string state
# Why it holds, idles or halted (empty while commanding).
string reason
# The gripper: idle | moving | grasping | holding | open | failed | empty | unavailable
# (holding: a grasp ended with something between the fingers; empty: it closed on nothing;
# failed: franka_gripper refused or aborted the goal, or never answered).
string gripper
# The fingers' opening as the gripper last reported it (~/joint_states), m; NaN before.
float64 gripper_width
# What the gripper said about its last goal (franka_gripper's error text, or ours).
string gripper_reason
