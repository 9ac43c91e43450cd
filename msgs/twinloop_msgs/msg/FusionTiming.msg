# Per fused camera set (/fusion/timing, when publish_timing is on).
# The set's stamp (the cloud's header stamp).
builtin_interfaces/Time stamp
# Stamp -> cloud published, on the fusion node's clock, ms.
float64 latency_ms
string[] cameras
# Fused without a camera that had gone silent.
bool partial
# Pipeline stages, ms.
float64 self_filter_setup_ms
float64 project_voxelize_ms
float64 voxel_finish_ms
float64 fps_ms
float64 total_ms
# Sets completed, clouds published, sets skipped as stale (a newer set was complete).
uint64 sets
uint64 published
uint64 skipped_stale
# Frames already projected as they arrived (streaming), and set complete -> published, ms.
uint64 streamed_frames
float64 set_to_publish_ms
# Per camera of the set: stamp -> its pair complete here, ms.
float64[] received_ms
