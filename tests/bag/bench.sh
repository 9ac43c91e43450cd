#!/usr/bin/env bash
# Write throughput of twinloop-bag vs the PyPI `mcap` writer on the same messages (3 cameras x
# (640x480 rgb8 + 16UC1) at 30 Hz + 1 kHz joint states) into tmpfs, side by side, as a ratio;
# then the playback scheduler's timing error driving a real sleep loop.
# Usage: tests/bag/bench.sh [SECONDS_OF_DATA=10]   (ROUNDS=3 rounds, median reported)
set -euo pipefail
cd "$(dirname "$0")/../.."
secs=${1:-10}
rounds=${ROUNDS:-3}
py=${TWINLOOP_PYTHON:-$PWD/.venv/bin/python}
target=${CARGO_TARGET_DIR:-$PWD/target}
CARGO_TARGET_DIR=$target cargo build -q --release -p twinloop-bag --example write_throughput --example playback_timing
dir=$(mktemp -d /dev/shm/twinloop-bag-bench.XXXXXX)
trap 'rm -rf "$dir"' EXIT
results=$dir/results.jsonl
for comp in none zstd lz4; do
  for _ in $(seq "$rounds"); do
    # Interleaved so both writers see the same machine load.
    "$target/release/examples/write_throughput" "$dir/rust.mcap" "$secs" "$comp" | sed "s/^{/{\"compression\": \"$comp\", /" >>"$results"
    rm -f "$dir/rust.mcap"
    "$py" tests/bag/bench_write.py "$dir/py.mcap" "$secs" "$comp" | sed "s/^{/{\"compression\": \"$comp\", /" >>"$results"
    rm -f "$dir/py.mcap"
  done
done
"$py" - "$results" <<'PY'
import json, statistics, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
print(f"{'compression':<12}{'twinloop-bag MB/s':>18}{'PyPI mcap MB/s':>16}{'ratio':>8}   (median of rounds, payload MB per wall second)")
for comp in ("none", "zstd", "lz4"):
    ours = statistics.median(r["mb_s"] for r in rows if r["compression"] == comp and r["writer"] == "twinloop-bag")
    theirs = statistics.median(r["mb_s"] for r in rows if r["compression"] == comp and r["writer"] == "pypi-mcap")
    print(f"{comp:<12}{ours:>18.1f}{theirs:>16.1f}{ours / theirs:>8.2f}")
PY
echo "playback timing (lateness of each message vs its scheduled wall time):"
"$target/release/examples/playback_timing" "$secs" 1.0
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
