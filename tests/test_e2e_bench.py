"""Smoke run of the end-to-end latency benchmark (tests/e2e/latency.py, what tests/e2e/bench.sh
runs): the sim loop as separate processes over DDS, a few seconds at a light camera rate.
Asserts that it measures every figure, not how fast (README has the figures)."""
import json
import os
import subprocess
import sys

from conftest import ROOT, twinloop_bin


def test_e2e_bench_smoke():
    env = dict(os.environ, TWINLOOP_BIN=twinloop_bin(), ROS_DOMAIN_ID="213")
    cmd = ["bash", str(ROOT / "tests/netns.sh"), sys.executable, str(ROOT / "tests/e2e/latency.py"),
           "8", "tests/policy/fixtures/pointnet", "10"]
    r = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=240)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    d = json.loads(r.stdout[r.stdout.index("{"):])
    assert d["policy_steps"] > 0 and d["commands"] > 0, d
    lat = d["camera_stamp_to_command_ms"]
    assert lat["samples"] > 0 and 0 < lat["p50"] <= lat["p99"] <= lat["max"], d
    assert d["camera_stamp_to_cloud_received_ms"]["samples"] > 0, d
    # The controller's own report (/controller/timing): stamp -> published, no probe hop.
    pub = d["camera_stamp_to_command_published_ms"]
    assert pub["samples"] > 0 and 0 < pub["p50"] <= pub["p99"] <= pub["max"], d
    assert 0 <= d["controller_target_wait_ms"]["p50"] <= 15, d
    assert 0 < d["controller_tick_to_publish_ms"]["p50"] < pub["p50"], d
    # Early ticks: targets commanded on their arrival, not at the next tick.
    assert d["controller_tick_on_target"] and d["controller_targets_on_arrival"] > 0, d
    # The fusion's own report (/fusion/timing) splits the camera -> cloud time.
    assert d["fusion_pipeline_ms"]["samples"] > 0, d
    assert 0 < d["fusion_pipeline_ms"]["p50"] <= d["fusion_stamp_to_publish_ms"]["p50"], d
    # Fusion projects each camera as it arrives: the completed sets reuse those projections.
    assert d["fusion_stream"] and d["fusion_sets_streamed"] > 0, d
    assert 0 < d["fusion_set_to_publish_ms"]["p50"] <= d["fusion_stamp_to_publish_ms"]["p50"], d
    assert len(d["fusion_received_ms"]) == 3, d
    assert isinstance(d["missed_control_periods_by_stamp"], int), d
    assert d["longest_tick_gap_ms"] > 0, d
    assert set(d["cpu_percent_of_one_core"]) >= {"twin", "fusion", "policy", "controller", "probe"}, d
    # Per minute (one here): the figure, late periods and the host's steal side by side.
    m = d["per_minute"]
    assert len(m) == 1 and m[0]["published_p99_ms"] > 0 and m[0]["host_steal_percent"] >= 0, d
    assert 0 <= d["host_steal_percent"] <= 100, d
    assert 0 < d["core_speed_ms"]["min"] <= m[0]["core_speed_ms"] <= d["core_speed_ms"]["max"], d
