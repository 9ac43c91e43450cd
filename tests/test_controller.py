"""`twinloop controller` through DDS: an rclpy robot and policy in a private netns per case
(tests/interop/scenario_controller.py says what each checks)."""
import pytest

CASES = ["reach", "prefix", "timeout", "joint_states", "bad_input", "unreachable", "midmotion", "enable"]


@pytest.mark.parametrize("case", CASES)
def test_controller(scenario, case):
    out = scenario("scenario_controller.py", case, timeout=90)
    assert f"OK controller {case}" in out, out
