# Per command that carries a new target (/controller/timing, when publish_timing is on).
# The target's header stamp (the camera set it came from).
builtin_interfaces/Time target_stamp
# Its DDS arrival, system clock (zero when unknown).
builtin_interfaces/Time target_received
# The tick that commanded it, and when the command was published (the controller's clock).
builtin_interfaces/Time tick
builtin_interfaces/Time published
bool early
