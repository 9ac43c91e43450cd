"""Twin deployment against a stand-in robot (tests/deploy/standin_robot.py), each case in its own
netns (tests/interop/scenario_deploy.py says what each checks)."""
import pytest

CASES = ["loop", "restart", "halt", "replay", "determinism", "two_hosts"]


@pytest.mark.parametrize("case", CASES)
def test_deploy(scenario, case):
    out = scenario("scenario_deploy.py", case, timeout=240)
    assert f"OK deploy {case}" in out, out
    print(out)
