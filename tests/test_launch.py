"""`twinloop launch`: the DDS cases run in a private netns (tests/interop/scenario_launch.py says
what each checks); launch-file errors and --print need no network."""
import subprocess

import pytest

from conftest import ROOT, twinloop_bin

CASES = ["basic", "restart", "required", "single", "kill"]


@pytest.mark.parametrize("case", CASES)
def test_launch(scenario, case):
    out = scenario("scenario_launch.py", case, timeout=90)
    assert f"OK launch {case}" in out, out


def run(*args):
    return subprocess.run([twinloop_bin(), "launch", *args], capture_output=True, text=True, timeout=30)


def test_bad_launch_files_say_what_is_wrong(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("nodes:\n  - name: twin\n    command: twin\n    restart: sometimes\n")
    r = run(str(bad))
    assert r.returncode != 0
    assert "unknown variant `sometimes`" in r.stderr, r.stderr
    r = run(str(tmp_path / "missing.yaml"))
    assert r.returncode != 0 and "cannot read launch file" in r.stderr, r.stderr
    r = run(str(ROOT / "assets/launch/sim.yaml"), "nope:=1")
    assert r.returncode != 0 and "declares no such argument" in r.stderr, r.stderr
    r = run(str(ROOT / "assets/launch/replay.yaml"))
    assert r.returncode != 0 and "pass `bag:=VALUE`" in r.stderr, r.stderr


def test_print_shows_the_command_lines():
    r = run(str(ROOT / "assets/launch/sim.yaml"), "policy:=policies/student", "record:=false", "--print")
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert [l.split(" ")[0] for l in lines] == ["twin", "fusion", "policy", "controller"], r.stdout
    assert "-p policy:=policies/student" in r.stdout
    assert "-r __node:=twin" in r.stdout and "-p camera_hz:=15" in r.stdout
