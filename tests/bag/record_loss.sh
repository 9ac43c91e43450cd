#!/usr/bin/env bash
# Reliability figure for `twinloop bag record`: the twin's camera load (3 x 640x480 rgb8 + 16UC1
# at 30 Hz, 1 kHz JointState) for SECONDS, published by `twinloop bag load-pub` and recorded by
# `twinloop bag record`, both in a loopback-only netns; prints published vs recorded per topic.
# usage: tests/bag/record_loss.sh [SECONDS=60] [CAMERAS=3] [COMPRESSION=zstd] [OUT_DIR=/tmp/bag_load]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
export TWINLOOP_BIN="${TWINLOOP_BIN:-$root/target/release/twinloop}"
export PYTHONPATH="$root/tests/interop:$root/tests"
export PYTHONUNBUFFERED=1
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-77}"
py="${TWINLOOP_PYTHON:-$root/.venv/bin/python}"
exec bash "$root/tests/netns.sh" "$py" "$root/tests/interop/scenario_bag_load.py" \
  "${1:-60}" "${2:-3}" "${3:-zstd}" "${4:-/tmp/bag_load}"
