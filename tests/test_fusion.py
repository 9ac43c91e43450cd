"""`twinloop fusion` through DDS: rclpy cameras of a known scene in a private netns per case
(tests/interop/scenario_fusion.py says what each checks)."""
import pytest

CASES = ["geometry", "bad_input", "silent", "tf", "self_filter", "twin"]


@pytest.mark.parametrize("case", CASES)
def test_fusion(scenario, case):
    out = scenario("scenario_fusion.py", case, timeout=120)
    assert f"OK fusion {case}" in out, out
