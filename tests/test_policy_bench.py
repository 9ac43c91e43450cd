"""Smoke run of the inference benchmark (tests/policy/bench.sh): tract and onnxruntime on the
shipped student, side by side. Asserts that it runs and reports, not how fast (README has the
figures)."""
import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_inference_bench_smoke():
    r = subprocess.run(["bash", str(ROOT / "tests/policy/bench.sh"), str(ROOT / "policies/student"), "50", "2"],
                       cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    for what in ("sess.run", "IOBinding"):
        m = re.search(rf"summary vs onnxruntime {what}: .*: ([0-9.]+)x;", r.stdout)
        assert m and float(m.group(1)) > 0, r.stdout
    assert re.search(r"worst policy step p99 [0-9.]+ ms", r.stdout), r.stdout
