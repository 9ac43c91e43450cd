"""`twinloop bag record | play | info | recover` against rclpy, mcap_ros2 and rosbags; each
scenario in its own loopback-only network namespace (see tests/interop/scenario_bag_*.py)."""


def test_bag_record_decodes_with_python_readers(scenario):
    out = scenario("scenario_bag_record.py", timeout=180)
    assert "OK bag record" in out, out


def test_bag_play_python_written_files(scenario):
    out = scenario("scenario_bag_play.py", timeout=180)
    assert "OK bag play" in out, out


def test_bag_record_twin_camera_load_loses_nothing(scenario):
    # The twin's three 640x480 color + depth cameras at 30 Hz and 1 kHz joint states, with the
    # twin's QoS (reliable keep-last-10), for 10 s: the CI version of the 60 s README figure.
    out = scenario("scenario_bag_load.py", "10", "3", "zstd", timeout=240)
    assert "OK recorded all" in out, out


def test_bag_recover_after_sigkill(scenario):
    out = scenario("scenario_bag_load.py", "6", "1", "none", "--kill", timeout=180)
    assert "OK SIGKILLed recorder" in out, out
