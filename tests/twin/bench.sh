#!/usr/bin/env bash
# Side-by-side speed run: the twin (physics RTF, three 640x480 RGB-D frames by ray casting)
# and pybullet's CPU getCameraImage on a comparable scene, reported as a ratio.
# Usage: tests/twin/bench.sh [THREADS] [REPS]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
threads=${1:-2}
reps=${2:-20}
py=${TWINLOOP_PYTHON:-$root/.venv/bin/python}
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-$root/target}
"$py" -c "import pybullet" 2>/dev/null || { echo "bench.sh: pybullet missing for $py (pip install pybullet)" >&2; exit 1; }
cargo build --release -q -p twinloop-twin --example bench_twin
rust=$("$CARGO_TARGET_DIR/release/examples/bench_twin" "$threads" "$reps")
target=$("$py" -c 'import json,sys; print(json.loads(sys.argv[1])["point_indicator"])' "$rust")
pyb=$("$py" tests/twin/bench_pybullet.py --object train/train_001 --target "$target" --reps 3 2>/dev/null | tail -1)
"$py" - "$rust" "$pyb" <<'PY'
import json, sys
r, b = json.loads(sys.argv[1]), json.loads(sys.argv[2])
print(json.dumps({**r, **b}))
print(f"physics: {r['physics_steps_per_s']:.0f} steps/s at 1 kHz (real-time factor {r['rtf_episode']:.2f}, "
      f"{r['rtf_grasp_phase']:.2f} while grasping; {r['rtf_cpu_time']:.2f} per CPU second)")
print(f"render three 640x480 RGB-D: {r['render_three_640x480_cpu_ms']:.1f} ms of CPU time per set (all threads)")
print(f"frame after frame at 30 Hz through the episode (per-camera cache, {100 * r['cached_30hz_tiles_cast']:.0f} % of tiles cast): "
      f"{r['cached_30hz_ms_per_set']:.1f} ms wall, {r['cached_30hz_cpu_ms_per_set']:.1f} ms CPU per set of three")
print(f"render three 640x480 RGB-D: twin {r['render_three_640x480_ms']:.1f} ms ({r['render_threads']} threads), "
      f"pybullet TinyRenderer {b['pybullet_three_640x480_ms']:.1f} ms -> twin is "
      f"{b['pybullet_three_640x480_ms'] / r['render_three_640x480_ms']:.1f}x faster")
print(f"CPU time per three frames: twin {r['render_three_640x480_cpu_ms']:.1f} ms, pybullet {b['pybullet_three_640x480_cpu_ms']:.1f} ms "
      f"-> ratio {b['pybullet_three_640x480_cpu_ms'] / r['render_three_640x480_cpu_ms']:.1f}x")
PY
