"""Shared fixtures for the interop suite: the twinloop binary and a runner that puts each
scenario (an rclpy peer script that starts the Rust nodes it needs) in its own loopback-only
network namespace with its own ROS_DOMAIN_ID."""
import itertools
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
_domain = itertools.count(10 + os.getpid() % 50)


def twinloop_bin():
    env = os.environ.get("TWINLOOP_BIN")
    if env:
        return env
    for profile in ("release", "debug"):
        p = ROOT / "target" / profile / "twinloop"
        if p.exists():
            return str(p)
    pytest.fail("no twinloop binary: run `cargo build --release` or set TWINLOOP_BIN")


def _kill_leftovers(bin_path):
    """After a failed scenario: stop twinloop processes it left (a timeout kills only the
    script), so one failure does not spill into the next test. Returns their pids."""
    pids = subprocess.run(["pgrep", "-f", bin_path], capture_output=True, text=True).stdout.split()
    for pid in pids:
        subprocess.run(["kill", "-KILL", pid], capture_output=True)
    return pids


def run_scenario(script, *args, timeout=120, env=None, binary=True):
    """Runs tests/interop/<script> in a fresh netns; fails the test with its output on error.
    binary=False: a scenario of Python peers only, which needs no twinloop binary.
    The scenario's temporary files (recordings of up to a few GB) go in a TMPDIR of its own,
    removed when it ends however it ends: a killed scenario cannot clean up after itself."""
    tmp = tempfile.mkdtemp(prefix=f"{Path(script).stem}_")
    try:
        return _run_scenario(script, args, timeout, env, binary, tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _run_scenario(script, args, timeout, env, binary, tmp):
    e = dict(os.environ, TMPDIR=tmp)
    if binary:
        e["TWINLOOP_BIN"] = twinloop_bin()
    e.update({
        "ROS_DOMAIN_ID": str(next(_domain) % 200),
        "PYTHONPATH": os.pathsep.join(filter(None, [str(ROOT / "tests" / "interop"), str(ROOT / "tests"),
                                                    os.environ.get("PYTHONPATH")])),
        "PYTHONUNBUFFERED": "1",
    })
    e.update(env or {})
    cmd = ["bash", str(ROOT / "tests" / "netns.sh"), sys.executable, str(ROOT / "tests" / "interop" / script), *args]
    try:
        r = subprocess.run(cmd, env=e, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired as t:
        out = (t.stdout or b"").decode(errors="replace") if isinstance(t.stdout, bytes) else (t.stdout or "")
        left = _kill_leftovers(e["TWINLOOP_BIN"]) if binary else []
        pytest.fail(f"{script} timed out after {timeout}s (killed leftover processes {left})\n{out[-4000:]}")
    if r.returncode != 0:
        left = _kill_leftovers(e["TWINLOOP_BIN"]) if binary else []
        pytest.fail(f"{script} failed ({r.returncode}; killed leftover processes {left}):\n{r.stdout[-6000:]}\n{r.stderr[-6000:]}")
    return r.stdout


@pytest.fixture
def scenario():
    return run_scenario
