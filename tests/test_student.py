"""Smoke run of the whole student pipeline (policies/student/pipeline.py --smoke): expert demos
in the twin core through render + fusion + the runner's observation builder, behavior cloning,
one DAgger round with the student acting through tract, ONNX export checked against
onnxruntime and tract, a package the runner loads, evaluation on the three splits, model card.
No DDS. Builds the collector with cargo (CARGO_TARGET_DIR is honoured)."""
import json
import os
import subprocess
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_student_pipeline_smoke(tmp_path):
    out = tmp_path / "student"
    r = subprocess.run([sys.executable, str(ROOT / "policies/student/pipeline.py"), "--smoke", "--out", str(out)],
                       cwd=ROOT, capture_output=True, text=True, timeout=1500)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    for f in ["policy.toml", "policy.onnx", "MODEL_CARD.md", "training.json"]:
        assert (out / f).is_file(), f
    manifest = tomllib.loads((out / "policy.toml").read_text())
    assert manifest["policy"]["kind"] == "onnx"
    assert manifest["output"]["pose"] == "absolute" and manifest["output"]["rotation"] == "rot6d"
    info = json.loads((out / "training.json").read_text())
    # The manifest names the camera resolution the training clouds were rendered at.
    assert manifest["policy"]["inputs"][0]["source"]["camera_px"] == list(info["config"]["camera"])
    # ... and the crop around the indicator it was trained with.
    assert info["config"]["crop_radius_m"] > 0
    assert manifest["policy"]["inputs"][0]["source"]["crop_radius_m"] == info["config"]["crop_radius_m"]
    # Round 0 recorded demonstrations acting on the expert's goals, round 1 student states
    # labelled by the expert.
    assert [r["act"] for r in info["rounds"]] == ["goal", "student"]
    assert info["rounds"][1]["rows_kept"] > 0
    assert info["checks"]["tract_vs_onnxruntime_max_abs"] <= 1e-4 * max(1.0, info["checks"]["output_scale"])
    assert info["checks"]["numpy_vs_onnxruntime_max_abs"] < 1e-3
    # The runner (tract, inside the collector) loaded the exported package and ran episodes.
    for split in ["train", "heldout_intra", "heldout_inter"]:
        assert info["eval"][split]["episodes"] == info["config"]["eval_episodes"]
    card = (out / "MODEL_CARD.md").read_text()
    assert "heldout_inter" in card and "Dataset:" in card
    # Training lifted the cabinets (the twin's height_jitter_m), and the card says so.
    assert info["config"]["height_jitter_m"] > 0 and "plinth" in card
