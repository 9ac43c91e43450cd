"""Large messages between a Rust node (`twinloop dds-bench`) and an rclpy node, both ways,
reliable and best-effort: with a history deep enough to hold them all (keep-last drops the
oldest sample of a full history, reliable or not, when a loaded reader falls behind), every
reliable message sent after discovery arrives, and best-effort at least 80 % of them; each
one's data matches the CRC-32 the sender put in frame_id. Each combination runs in its own loopback-only network
namespace with its own ROS_DOMAIN_ID. The rclpy side uses tests/fastdds_profile.xml (the
Fast DDS socket buffer setting users need for large data, see the README)."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import twinloop_bin

ROOT = Path(__file__).resolve().parent.parent
SECONDS = float(os.environ.get("TWINLOOP_LARGE_SECONDS", "5"))
RATE_HZ = 30.0




COMBOS = [(p, d, q) for p in ("rgb8", "mono16", "cloud")
          for d in ("rust2py", "py2rust") for q in ("reliable", "best-effort")]


@pytest.mark.parametrize("payload,direction,qos", COMBOS)
def test_large_messages(payload, direction, qos):
    domain = 150 + COMBOS.index((payload, direction, qos))
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain))
    proc = subprocess.run(
        ["bash", str(ROOT / "tests" / "netns.sh"), sys.executable,
         str(ROOT / "tests" / "interop" / "large" / "combo.py"), "--bin", twinloop_bin(),
         "--payload", payload, "--direction", direction, "--qos", qos,
         "--seconds", str(SECONDS), "--rate-hz", str(RATE_HZ),
         "--depth", str(int(round(SECONDS * RATE_HZ))),
         "--profile", str(ROOT / "tests" / "fastdds_profile.xml")],
        capture_output=True, text=True, env=env, timeout=SECONDS + 90)
    lines = [l for l in proc.stdout.splitlines() if l.startswith("COMBO ")]
    assert lines, f"no result (rc={proc.returncode}):\n{proc.stdout}\n{proc.stderr[-4000:]}"
    r = json.loads(lines[0][6:])
    count = int(round(SECONDS * RATE_HZ))
    assert r["sent"] == count and r["publish_failed"] == 0, (r, proc.stderr[-4000:])
    assert r["corrupt"] == 0, r
    if qos == "reliable":
        assert r["received"] == count, (r, proc.stderr[-4000:])
        assert r["first_seq"] == 0 and r["last_seq"] == count - 1, r
    else:
        # Best effort is allowed to drop (a full socket buffer on a loaded machine).
        assert r["received"] >= 0.8 * count, (r, proc.stderr[-4000:])
