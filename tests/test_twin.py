"""`twinloop twin` through DDS: rclpy peers in a private netns per case
(tests/interop/scenario_twin.py says what each checks)."""
import pytest

CASES = ["streams", "reset", "clock", "twin", "drawer", "door", "twin_push", "cell"]


@pytest.mark.parametrize("case", CASES)
def test_twin(scenario, case):
    out = scenario("scenario_twin.py", case, timeout=180)
    assert f"OK twin {case}" in out, out
