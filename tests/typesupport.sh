#!/usr/bin/env bash
# Generates rclpy typesupport for the interface packages that PyPI lacks, so the interop tests'
# rclpy peers can speak them: twinloop_msgs (msgs/twinloop_msgs), tf2_msgs (tests/msgs/tf2_msgs)
# and, from the interface definitions beside the repository (../shared/interfaces, or
# $TWINLOOP_INTERFACES), the real cell's control_msgs, franka_msgs and rosbag2_interfaces. It runs
# that folder's build-typesupport.sh (the ROS 2 build tools from PyPI) on a staging copy holding
# them all.
#
#   tests/typesupport.sh [VENV [PKG_PREFIX]]   -> VENV/typesupport/{pythonpath,ldpath}
# PKG_PREFIX: the distro's PyPI prefix, ros- (Kilted, default) or ros-jazzy-.
# Idempotent: skipped when the inputs have not changed.
set -euo pipefail
cd "$(dirname "$0")/.."
venv=$(cd "${1:-.venv}" && pwd)
prefix=${2:-ros-}
out=$venv/typesupport
ifaces=${TWINLOOP_INTERFACES:-$PWD/../shared/interfaces}
[ -f "$ifaces/build-typesupport.sh" ] || {
  echo "typesupport: no interface definitions at $ifaces (set TWINLOOP_INTERFACES to the folder with build-typesupport.sh)" >&2
  exit 1
}
want=$( (cd "$ifaces" && find . -type f | sort | xargs cat) | cat - msgs/twinloop_msgs/msg/*.msg tests/msgs/tf2_msgs/msg/*.msg <(echo "$prefix") | sha256sum | cut -d' ' -f1)
if [ "$(cat "$out/.inputs.sha" 2>/dev/null)" = "$want" ] && [ -s "$out/pythonpath" ]; then
  exit 0
fi
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
cp "$ifaces/build-typesupport.sh" "$stage/"
for d in "$ifaces"/*/; do cp -r "$d" "$stage/"; done
mkdir -p "$stage/twinloop_msgs" && cp -r msgs/twinloop_msgs/msg "$stage/twinloop_msgs/"
mkdir -p "$stage/tf2_msgs" && cp -r tests/msgs/tf2_msgs/msg "$stage/tf2_msgs/"  # /tf, /tf_static (the Bullet cell's cameras)
rm -rf "$out"
bash "$stage/build-typesupport.sh" "$venv" "$out" "$prefix"
echo "$want" >"$out/.inputs.sha"
