#!/usr/bin/env bash
# The twin's camera load (3 x 640x480 rgb8 + 16UC1 at 30 Hz, 1 kHz JointState; `twinloop bag
# load-pub`) into one rclpy subscriber, reliable, for SECONDS, in a loopback-only netns; prints
# published vs received per topic. The environment picks the buffers: TWINLOOP_DDS_OS_SOCKET_BUFFERS=1
# (twinloop at the OS default), FASTDDS_DEFAULT_PROFILES_FILE (Fast DDS's, default: none).
# usage: tests/bag/rclpy_load.sh [SECONDS=20]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
export TWINLOOP_BIN="${TWINLOOP_BIN:-$root/target/release/twinloop}"
export PYTHONPATH="$(cat "$root/.venv/typesupport/pythonpath"):$root/tests/interop:$root/tests"
export LD_LIBRARY_PATH="$(cat "$root/.venv/typesupport/ldpath")${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export PYTHONUNBUFFERED=1
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-78}"
exec bash "$root/tests/netns.sh" "${TWINLOOP_PYTHON:-$root/.venv/bin/python}" \
  "$root/tests/interop/scenario_camera_load_rclpy.py" "${1:-20}"
