# What one controller tick consumed, in order (/controller/inputs). The controller's commands
# are a function of these, so `twinloop replay` repeats a recorded bag's commands bit for bit.
# The tick's time on the controller's clock.
builtin_interfaces/Time stamp
# Where the controller's plan counts time from (its first tick's whole second): plan times are
# seconds after it, exact to far below a nanosecond.
builtin_interfaces/Time time_origin
# An early tick: woken by a target's arrival instead of the fixed grid.
bool early
# Joint states taken since the last tick (whole: a recorder may drop best-effort samples).
JointSample[] joint_states
# Header stamps of the target poses taken (the replayed policy makes them again).
builtin_interfaces/Time[] targets
# Gripper opening targets taken, m.
float64[] gripper_widths
# ~/enable calls.
bool[] enable
# Faults the robot's side reported (a trajectory goal rejected or aborted): each halts
# commanding, as the divergence monitor does.
string[] cell_faults
# The link to the robot's trajectory controller changed: true once it can hear the commands (a
# subscription matched the command topic, or a trajectory goal was accepted), false when it is
# gone. The divergence monitor judges following only on a live link.
bool[] arm_linked
