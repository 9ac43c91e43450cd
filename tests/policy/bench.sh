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
# --workspace: the same features as `cargo test --release --workspace`, so its build is reused.
cargo build -q --release --workspace --bins --example bench_policy
bin="$CARGO_TARGET_DIR/release/examples"
dump="$(mktemp --suffix .json)"
trap 'rm -f "$dump"' EXIT
"$CARGO_TARGET_DIR/release/twinloop" dump-observation "$dir" "$dump"
model="$dir/$(sed -n 's/^model = "\(.*\)"/\1/p' "$dir/policy.toml")"
# Alternate the engines so both see the same machine load; this machine's neighbours come and
# go within a round, so the summary takes each engine's best minimum and the median of the
# rounds' p50 ratios.
results=()
for r in $(seq "$rounds"); do
  t="$(OMP_NUM_THREADS=1 "$bin/bench_policy" "$dir" "$reps")"
  o="$(OMP_NUM_THREADS=1 "$py" "$root/tests/policy/bench_ort.py" "$model" "$dump" "$reps")"
  echo "tract:       $t"
  echo "onnxruntime: $o"
  results+=("$t" "$o")
done
"$py" - "${results[@]}" <<'PY'
import json, statistics, sys
runs = [json.loads(a) for a in sys.argv[1:]]
tract, ort = runs[0::2], runs[1::2]
for i, (t, o) in enumerate(zip(tract, ort), 1):
    print(f"round {i}: tract/onnxruntime p50 {t['infer_ms']['p50'] / o['infer_ms']['p50']:.2f}x "
          f"(IOBinding {t['infer_ms']['p50'] / o['infer_bound_ms']['p50']:.2f}x); "
          f"policy step p99 {t['step_ms']['p99']:.2f} ms")
best = lambda rs, k: min(r[k]["min"] for r in rs)
med = lambda k: statistics.median(t["infer_ms"]["p50"] / o[k]["p50"] for t, o in zip(tract, ort))
tmin = best(tract, "infer_ms")
for k, what in (("infer_ms", "sess.run"), ("infer_bound_ms", "IOBinding")):
    omin = best(ort, k)
    print(f"summary vs onnxruntime {what}: best min tract {tmin * 1e3:.1f} us, onnxruntime "
          f"{omin * 1e3:.1f} us: {tmin / omin:.2f}x; median of the rounds' p50 ratios {med(k):.2f}x "
          f"(target 1.2x)")
print(f"worst policy step p99 {max(t['step_ms']['p99'] for t in tract):.2f} ms (target < 10 ms)")
PY
