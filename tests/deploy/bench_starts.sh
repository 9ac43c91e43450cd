#!/usr/bin/env bash
# Starts the five-process twin deployment (tests/interop/scenario_deploy.py `loop`: the stand-in
# robot and the rclpy checker, twin, fusion and controller) N times, each in a fresh netns, with
# BUSY busy loops beside it, and no restart: counts the starts whose graph formed (every topic the
# checker waits for, and the twin hearing the robot) and prints time-to-formed p50 / p99 / max.
#
#   bash tests/deploy/bench_starts.sh [N=100] [BUSY=2]
# `restart` instead kills each node in turn (SIGKILL) and starts it again, ROUNDS times each, in
# one deployment (scenario_deploy.py restart), and prints how long the graph took to form again:
#   bash tests/deploy/bench_starts.sh restart [ROUNDS=20] [BUSY=2]
set -uo pipefail
cd "$(dirname "$0")/../.."
mode=starts
[ "${1:-}" = restart ] && { mode=restart; shift; }
N=${1:-$([ $mode = restart ] && echo 20 || echo 100)}
BUSY=${2:-2}
export PYTHONPATH="$(cat .venv/typesupport/pythonpath):$PWD/tests/interop:$PWD/tests"
export LD_LIBRARY_PATH="$(cat .venv/typesupport/ldpath)"
export TWINLOOP_BIN="${TWINLOOP_BIN:-$PWD/target/release/twinloop}" PYTHONUNBUFFERED=1
export DEPLOY_GRAPH_TIMEOUT_S=20
log=$(mktemp -d)
busy=()
for _ in $(seq "$BUSY"); do (while :; do :; done) & busy+=($!); done
trap 'kill "${busy[@]}" 2>/dev/null' EXIT
if [ $mode = restart ]; then
  RESTART_ROUNDS=$N ROS_DOMAIN_ID=19 bash tests/netns.sh .venv/bin/python tests/interop/scenario_deploy.py restart \
    | grep -E '^(restart:|FAIL)'
  exit "${PIPESTATUS[0]}"
fi
formed=()
failed=0
for i in $(seq "$N"); do
  out="$log/start_$i.log"
  ROS_DOMAIN_ID=$((20 + i % 150)) timeout 120 bash tests/netns.sh .venv/bin/python \
    tests/interop/scenario_deploy.py loop >"$out" 2>&1
  t=$(sed -n 's/^graph formed in \([0-9.]*\) s$/\1/p' "$out" | head -1)
  if [ -n "$t" ]; then
    formed+=("$t")
    rm -f "$out"
  else
    failed=$((failed + 1))
    echo "start $i: graph not formed ($out): $(grep -m1 -E 'FAIL' "$out")"
  fi
done
printf '%s\n' "${formed[@]}" | sort -n | awk -v n="$N" -v failed="$failed" -v busy="$BUSY" '
  { t[NR] = $1 }
  END {
    k = NR
    printf "graphs formed: %d of %d starts (%d busy loops); time to formed", k, n, busy
    if (k > 0) printf " p50 %.1f s, p99 %.1f s, max %.1f s", t[int((k - 1) * 0.5) + 1], t[int((k - 1) * 0.99) + 1], t[k]
    printf "\n"
  }'
