#!/usr/bin/env bash
# Runs COMMAND beside the pybullet cell (tests/cell/bullet_cell.py) and stops the cell after it:
#   tests/cell/with_cell.sh [CELL OPTIONS...] -- COMMAND...
# e.g. the twin deployment measured in Bullet (in a loopback-only namespace):
#   bash tests/netns.sh tests/cell/with_cell.sh --pose-error-m 0.01 -- target/release/twinloop eval \
#     --policy expert --split heldout_intra --episodes 50 --launch assets/launch/twin.yaml \
#     --judge /cell --cell-reset /cell/reset
# Python and the generated typesupport come from .venv (tests/setup.sh); the cell's log goes to
# $CELL_LOG (default bags/cell.log).
set -euo pipefail
cd "$(dirname "$0")/../.."
cell_args=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do cell_args+=("$1"); shift; done
[ "${1:-}" = "--" ] && shift || { echo "usage: $0 [CELL OPTIONS...] -- COMMAND..." >&2; exit 2; }
[ $# -gt 0 ] || { echo "with_cell.sh: no command after --" >&2; exit 2; }
venv=${TWINLOOP_VENV:-.venv}  # the Python (and its typesupport) the cell runs on
[ -s "$venv/typesupport/pythonpath" ] || { echo "with_cell.sh: no $venv/typesupport: run tests/setup.sh" >&2; exit 2; }
export PYTHONPATH="$(cat "$venv/typesupport/pythonpath"):$PWD/tests${PYTHONPATH:+:$PYTHONPATH}"
export LD_LIBRARY_PATH="$(cat "$venv/typesupport/ldpath")${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export FASTDDS_DEFAULT_PROFILES_FILE=${FASTDDS_DEFAULT_PROFILES_FILE:-$PWD/tests/fastdds_profile.xml}
log=${CELL_LOG:-bags/cell.log}
mkdir -p "$(dirname "$log")"
# The cell stands for the robot and its controller, which run real-time on the robot's side: run
# as root it goes first, so its 1 kHz loop and /joint_states do not wait behind the nodes' CPU.
prio=()
[ "$(id -u)" = 0 ] && prio=(nice -n -10)
"${prio[@]}" "$venv/bin/python" tests/cell/bullet_cell.py "${cell_args[@]}" >"$log" 2>&1 &
cell=$!
trap 'kill -INT $cell 2>/dev/null; wait $cell 2>/dev/null || true' EXIT
for _ in $(seq 300); do
  grep -q 'bullet cell ready' "$log" && break
  kill -0 $cell 2>/dev/null || { echo "with_cell.sh: the cell did not start:" >&2; cat "$log" >&2; exit 1; }
  sleep 0.1
done
grep -q 'bullet cell ready' "$log" || { echo "with_cell.sh: the cell is not ready after 30 s ($log)" >&2; exit 1; }
"$@"
