"""`twinloop demo --episodes 1` with the expert, in a private netns: finishes with a success
summary and leaves a bag that the mcap Python reader opens with the expected topics
(tests/interop/scenario_demo.py)."""


def test_demo_one_episode(scenario):
    out = scenario("scenario_demo.py", timeout=240)
    assert "OK demo" in out, out
