#!/usr/bin/env bash
# Installs what the tests need beside cargo: a Python venv with the real peers
# (rclpy, pybullet, open3d, mcap readers ...) and the system packages they load.
# Idempotent; safe to rerun.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
  need=()
  command -v ip >/dev/null || need+=(iproute2)
  command -v unshare >/dev/null || need+=(util-linux)
  dpkg -s libusb-1.0-0 >/dev/null 2>&1 || need+=(libusb-1.0-0)   # open3d imports it
  dpkg -s libgl1 >/dev/null 2>&1 || need+=(libgl1)               # open3d imports it
  dpkg -s libgomp1 >/dev/null 2>&1 || need+=(libgomp1)
  if [ ${#need[@]} -gt 0 ]; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" >/dev/null
  fi
fi
py=${PYTHON:-python3}
[ -x .venv/bin/python ] || "$py" -m venv .venv
stamp=.venv/.requirements.sha
want=$(cat tests/requirements/*.txt | sha256sum | cut -d' ' -f1)
if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  .venv/bin/pip install -q --upgrade pip >/dev/null
  .venv/bin/pip install -q $(cat tests/requirements/*.txt | sed 's/#.*//' | tr '\n' ' ')
  echo "$want" > "$stamp"
fi
# rclpy typesupport for twinloop_msgs and the real cell's interfaces (not on PyPI).
bash tests/typesupport.sh .venv
# ROS 2 Jazzy beside Kilted: a second venv for tests/run.sh's Jazzy pass.
[ -x .venv-jazzy/bin/python ] || "$py" -m venv .venv-jazzy
stamp=.venv-jazzy/.requirements.sha
want=$(cat tests/requirements/jazzy/*.txt | sha256sum | cut -d' ' -f1)
if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  .venv-jazzy/bin/pip install -q --upgrade pip >/dev/null
  .venv-jazzy/bin/pip install -q $(cat tests/requirements/jazzy/*.txt | sed 's/#.*//' | tr '\n' ' ')
  echo "$want" > "$stamp"
fi
bash tests/typesupport.sh .venv-jazzy ros-jazzy-
