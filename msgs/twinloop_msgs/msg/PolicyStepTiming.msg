# One published policy step (/policy/latency).
# The step's stamp: the stamp of the sensor data it acted on.
builtin_interfaces/Time stamp
# This step's inference and decoding, and the running p50 / p99 over the last steps, ms.
float64 step_ms
float64 p50_ms
float64 p99_ms
uint64 steps
uint64 published
# The action was clipped to the manifest's limits.
bool clipped
# The expert's phase (empty for a network).
string phase
