#!/usr/bin/env bash
# End-to-end latency benchmark (issue 7 item 6): the sim loop (twin + fusion + policy +
# controller as separate processes over DDS, three 640x480 RGB-D cameras), measured by an rclpy
# peer in a private loopback-only netns. Usage (repository root):
#   BIN=target/release/twinloop bash tests/e2e/bench.sh [SECONDS=60] [POLICY] [CAMERA_HZ=30]
# POLICY defaults to policies/student if trained, else the random-weight PointNet fixture
# (tests/policy/fixtures/pointnet), so the path runs through the cameras and fusion.
set -euo pipefail
cd "$(dirname "$0")/../.."
export TWINLOOP_BIN="${BIN:-$PWD/target/release/twinloop}"
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-77}"
exec bash tests/netns.sh .venv/bin/python tests/e2e/latency.py "${1:-60}" ${2:+"$2"} ${3:+"$3"}
