#!/usr/bin/env bash
# Side-by-side IK benchmark: twinloop-robot's solver and pinocchio's CLIK on the same 10,000
# random reachable Panda TCP poses, seeds and tolerances, in one run.
#   tests/robot/bench_ik.sh [N]
set -euo pipefail
cd "$(dirname "$0")/../.."
py=${TWINLOOP_PYTHON:-$PWD/.venv/bin/python}
"$py" -c "import pinocchio" 2>/dev/null || { echo "pinocchio missing: run tests/setup.sh (pin is in tests/requirements/robot.txt)" >&2; exit 1; }
out=${TMPDIR:-/tmp}/twinloop_ik_bench.json
cargo run --release -q -p twinloop-robot --example ik_bench -- "$out" "${1:-10000}"
"$py" tests/robot/bench_pinocchio.py "$out"
