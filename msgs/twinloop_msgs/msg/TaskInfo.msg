# The twin's current episode (/twin/task, latched).
# When it started, on the twin's clock (also its point indicator's stamp): what the episode's
# streams are newer than.
builtin_interfaces/Time stamp
# Counts resets since the twin started: a new value is a new episode.
uint64 episode
string object_id
string split
uint64 object_index
uint64 seed
# open_drawer | close_drawer | open_door | close_door
string task
# GAPart box names (marker text on /twin/gaparts).
string target_part
string handle
# The part's joint (on /twin/object_joint_states and the ARROW marker's text).
string joint
# prismatic | revolute
string joint_type
# Joint limits, m or rad; positive motion opens, 0 is closed.
float64 lower
float64 upper
# Motion in the task's direction that counts as success, m or rad.
float64 target_motion
# The object as the episode placed it, for a world beside the twin: its URDF
# (repository-relative, assets/objects/<split>/<file>), the pose of its base link in
# panda_link0, and the target joint's start position (its other joints start at 0). When the
# base is lifted (z > 0) it stands on a plinth of its footprint.
string object_urdf
geometry_msgs/Pose object_pose
float64 start_position
