# A goal the controller sent to the gripper (/controller/gripper_goal): what it asked of
# franka_gripper's actions, for bags and `twinloop replay` (action goals are not topics).
builtin_interfaces/Time stamp
# move | grasp | homing | gripper_action
string action
# Move/Grasp width, or GripperCommand position, m.
float64 width
float64 speed
# Grasp force, or GripperCommand max_effort, N.
float64 force
float64 epsilon_inner
float64 epsilon_outer
