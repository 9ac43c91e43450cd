"""DDS interop with real rclpy (ROS 2 Kilted from PyPI). Each scenario runs in its own
loopback-only network namespace; see tests/interop/scenario_*.py for what each checks."""
import pytest

SCENARIOS = ["messages", "graph_params", "services", "qos_mismatch", "shutdown", "topic_tools", "param_service"]


@pytest.mark.parametrize("name", SCENARIOS)
def test_rclpy_interop(scenario, name):
    out = scenario(f"scenario_{name}.py", timeout=120)
    assert "OK" in out, out
