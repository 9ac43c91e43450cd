#!/usr/bin/env bash
# Side-by-side speed of the fusion pipeline: Rust (twinloop-fusion) vs Open3D's legacy API (and
# plain numpy), same steps on the same three 640x480 frames, both on one core.
# usage: tests/fusion/bench.sh [RUST_ITERS] [OPEN3D_ITERS] [NUMPY_ITERS]
set -euo pipefail
cd "$(dirname "$0")/../.."
py=${TWINLOOP_PYTHON:-.venv/bin/python}
out=target/fusion_bench
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-target}
# One thread for Open3D/numpy too, so the comparison is core for core.
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
rust=$(cargo run -q --release -p twinloop-fusion --example fusion_bench -- --out "$out" --iters "${1:-300}" --exact)
echo "$rust"
peer=$("$py" tests/fusion/bench_open3d.py "$out" --iters "${2:-20}" --numpy-iters "${3:-2}")
echo "$peer"
all="$rust"$'\n'"$peer"
val() { sed -n "s/^$1=//p" <<<"$all"; }
awk -v rw="$(val rust_median_wall_ms)" -v ow="$(val open3d_median_wall_ms)" \
    -v rc="$(val rust_median_cpu_ms)" -v oc="$(val open3d_median_cpu_ms)" \
    -v nw="$(val numpy_median_wall_ms)" 'BEGIN {
  printf "median wall ms: rust %.2f, open3d %.1f -> open3d/rust = %.1fx\n", rw, ow, ow / rw
  printf "median cpu  ms: rust %.2f, open3d %.1f -> open3d/rust = %.1fx\n", rc, oc, oc / rc
  if (nw != "") printf "numpy median wall ms: %.0f -> numpy/rust = %.0fx\n", nw, nw / rw
}'
