# What one policy step read (/policy/inputs): its stamp and the header stamps of the inputs it
# took. `twinloop replay` steps a recorded bag on exactly these. An empty field: not read.
builtin_interfaces/Time stamp
# The step began from a cleared episode memory (a new indicator or task, or ~/reset).
bool reset
# The point indicator it used (its header stamp).
builtin_interfaces/Time[<=1] indicator
builtin_interfaces/Time[<=1] joint_state
builtin_interfaces/Time[<=1] cloud
# The expert's part state: the twin's object joint state and GAPart snapshot.
builtin_interfaces/Time[<=1] object_joint_state
builtin_interfaces/Time[<=1] gaparts
