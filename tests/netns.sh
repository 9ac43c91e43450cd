#!/usr/bin/env bash
# Runs a command in a fresh network namespace that has only loopback, so DDS
# discovery and data never leave this machine. Needs root (or unprivileged
# user namespaces: then it maps the caller to root inside).
set -euo pipefail
inner='ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo && exec "$@"'
if [ "$(id -u)" = 0 ]; then
  exec unshare --net -- bash -c "$inner" netns "$@"
else
  exec unshare --user --map-root-user --net -- bash -c "$inner" netns "$@"
fi
