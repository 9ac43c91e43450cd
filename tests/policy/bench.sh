#!/usr/bin/env bash
# Side by side, in one run, one thread each: tract (our runner) vs onnxruntime on the same
# PointNet-style model and the same tensors; also the whole policy step.
# Usage: tests/policy/bench.sh [POLICY_DIR] [REPS] [ROUNDS]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
dir="${1:-$root/tests/policy/fixtures/pointnet}"
reps="${2:-300}"
rounds="${3:-3}"
py="${TWINLOOP_PYTHON:-$root/.venv/bin/python}"
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$root/target}"
cd "$root"
cargo build -q --release -p twinloop-policy --example bench_policy --example dump_observation
bin="$CARGO_TARGET_DIR/release/examples"
dump="$(mktemp --suffix .json)"
trap 'rm -f "$dump"' EXIT
"$bin/dump_observation" "$dir" "$dump"
model="$dir/$(sed -n 's/^model = "\(.*\)"/\1/p' "$dir/policy.toml")"
# Alternate the engines so both see the same machine load.
for r in $(seq "$rounds"); do
  t="$(OMP_NUM_THREADS=1 "$bin/bench_policy" "$dir" "$reps")"
  o="$(OMP_NUM_THREADS=1 "$py" "$root/tests/policy/bench_ort.py" "$model" "$dump" "$reps")"
  echo "tract:       $t"
  echo "onnxruntime: $o"
  "$py" - "$t" "$o" <<'PY'
import json, sys
t, o = json.loads(sys.argv[1]), json.loads(sys.argv[2])
for k in ("min", "p50"):
    print(f"  ratio tract/onnxruntime ({k}): {t['infer_ms'][k] / o['infer_ms'][k]:.2f}x")
print(f"  policy step p99: {t['step_ms']['p99']:.2f} ms (target < 10 ms)")
PY
done
