"""`twinloop bag record | play | info | recover` against rclpy, mcap_ros2 and rosbags; each
scenario in its own loopback-only network namespace (see tests/interop/scenario_bag_*.py)."""
import json
import re

import pytest


def test_bag_record_decodes_with_python_readers(scenario):
    out = scenario("scenario_bag_record.py", timeout=180)
    assert "OK bag record" in out, out


def test_bag_play_python_written_files(scenario):
    out = scenario("scenario_bag_play.py", timeout=180)
    assert "OK bag play" in out, out


def test_bag_directories_as_rosbag2_writes_them(scenario):
    out = scenario("scenario_bag_directory.py", timeout=180)
    assert "OK bag directory" in out, out


def test_recorder_services_pause_resume_split_snapshot(scenario):
    out = scenario("scenario_bag_recorder_services.py", timeout=180)
    assert "OK recorder services" in out, out


def test_qos_override_files_for_record_and_play(scenario):
    out = scenario("scenario_bag_qos_overrides.py", timeout=120)
    assert "OK qos overrides" in out, out


def test_rosbag2_zstd_compression_both_ways(scenario):
    out = scenario("scenario_bag_compression.py", timeout=180)
    assert "OK bag compression" in out, out


def test_bag_record_twin_camera_load_loses_nothing(scenario):
    # The twin's three 640x480 color + depth cameras at 30 Hz and 1 kHz joint states, with the
    # twin's QoS (reliable keep-last-10), for 10 s: the CI version of the 60 s README figure.
    try:
        out = scenario("scenario_bag_load.py", "10", "3", "zstd", timeout=240)
    except pytest.fail.Exception as e:
        # When the host starves the load generator itself (it published under 80 % of the
        # joint states due), that run did not apply the load it claims: run it once more.
        load = re.search(r"LOAD (\{.*?\})", str(e))
        d = json.loads(load.group(1)) if load else None
        if not d or d["joint_ticks"] >= 0.8 * d["due_joint_states"]:
            raise
        print(f"load generator starved ({d['joint_ticks']} of {d['due_joint_states']} joint states): again")
        out = scenario("scenario_bag_load.py", "10", "3", "zstd", timeout=240)
    assert "OK recorded all" in out, out


def test_bag_recover_after_sigkill(scenario):
    out = scenario("scenario_bag_load.py", "6", "1", "none", "--kill", timeout=180)
    assert "OK SIGKILLed recorder" in out, out


def test_bag_record_camera_load_with_os_socket_buffers(scenario):
    # The same load with every twinloop socket at the OS default receive buffer (208 KiB, as a
    # process without CAP_NET_ADMIN has it): RustDDS's receive threads, send pacing and
    # fragment repair by runs carry it with nothing lost.
    out = scenario("scenario_bag_load.py", "10", "3", "none", timeout=240,
                   env={"TWINLOOP_DDS_OS_SOCKET_BUFFERS": "1"})
    assert "OK recorded all" in out, out


@pytest.mark.parametrize("qos", ["reliable", "best-effort"])
def test_stalled_reader_catches_up_or_resumes(scenario, qos):
    out = scenario("scenario_stalled_reader.py", "14", "3", *(["--best-effort"] if qos == "best-effort" else []),
                   timeout=240)
    assert "OK stalled" in out, out


def test_camera_load_reaches_rclpy_with_default_buffers(scenario):
    # The same camera load into an rclpy subscriber, twinloop's sockets at the OS default (so it
    # paces) and Fast DDS at its defaults (no profile): nothing lost, reliable.
    out = scenario("scenario_camera_load_rclpy.py", "10", timeout=180,
                   env={"TWINLOOP_DDS_OS_SOCKET_BUFFERS": "1"})
    assert "OK rclpy received all" in out, out
