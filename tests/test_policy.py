"""`twinloop policy` through DDS: rclpy peers in a private netns per case
(tests/interop/scenario_policy.py says what each checks)."""
import pytest

CASES = ["onnx", "nonfinite", "replay", "expert"]


@pytest.mark.parametrize("case", CASES)
def test_policy(scenario, case):
    out = scenario("scenario_policy.py", case, timeout=240)
    assert f"OK policy {case}" in out, out
