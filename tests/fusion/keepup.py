"""Does `twinloop fusion` keep up with three 640x480 RGB-D cameras at 30 Hz? A measurement, not
a test. Run it in a private netns from the repository root:

    bash tests/netns.sh .venv/bin/python tests/fusion/keepup.py [SECONDS] [RATE_HZ]

A publisher process (rclpy) sends the scene of tests/fusion/scene.py from the three cameras
(16UC1 depth + rgb8, realsense topics, all three stamped alike per tick) for SECONDS (30) at
RATE_HZ (30); this process runs the node and an rclpy subscriber, and prints: camera sets sent,
sets the node synchronized and clouds it published (from its ~/timing JSON), clouds received,
the output rate, and latency stamp -> node publish and stamp -> arrival here (p50/p99).
"""
import json
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
os.environ.setdefault("FASTDDS_DEFAULT_PROFILES_FILE", str(ROOT / "tests" / "fastdds_profile.xml"))
sys.path.insert(0, str(ROOT / "tests" / "fusion"))
sys.path.insert(0, str(ROOT / "tests" / "interop"))

import numpy as np  # noqa: E402
import rclpy  # noqa: E402
from rclpy.node import Node  # noqa: E402

import scene  # noqa: E402

NAMES = ["top", "left", "right"]


def cameras():
    return {n: scene.Camera(n, width=640, height=480, f=560.0) for n in NAMES}


def publish(seconds, rate_hz):
    from rclpy.qos import qos_profile_sensor_data
    from sensor_msgs.msg import CameraInfo, Image

    rclpy.init()
    node = Node("keepup_cameras")
    msgs = []
    for n, cam in cameras().items():
        depth_m, rgb = cam.render()
        def img(enc, step, data):
            m = Image()
            m.header.frame_id = cam.frame
            m.width, m.height, m.encoding, m.step, m.data = cam.width, cam.height, enc, step, data
            return m
        color = img("rgb8", cam.width * 3, rgb.tobytes())
        depth = img("16UC1", cam.width * 2, np.round(depth_m * 1000).astype("<u2").tobytes())
        info = CameraInfo()
        info.header.frame_id = cam.frame
        info.width, info.height, info.k = cam.width, cam.height, [float(v) for v in cam.K]
        base = f"/camera_{n}"
        for topic, m, ty in ((f"{base}/color/image_raw", color, Image),
                             (f"{base}/aligned_depth_to_color/image_raw", depth, Image),
                             (f"{base}/color/camera_info", info, CameraInfo)):
            msgs.append((node.create_publisher(ty, topic, qos_profile_sensor_data), m))
    time.sleep(3.0)  # discovery
    period = 1.0 / rate_hz
    start = time.monotonic()
    sent, late = 0, 0
    while sent < int(seconds * rate_hz):
        due = start + sent * period
        now = time.monotonic()
        if now < due:
            time.sleep(due - now)
        elif now - due > period:
            late += 1
        stamp = node.get_clock().now().to_msg()
        for pub, m in msgs:
            m.header.stamp = stamp
            pub.publish(m)
        sent += 1
    print(json.dumps({"sent": sent, "late_ticks": late, "elapsed_s": time.monotonic() - start}), flush=True)
    time.sleep(1.0)
    rclpy.shutdown()


def measure(seconds, rate_hz):
    from peer import Proc
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from sensor_msgs.msg import PointCloud2
    from twinloop_msgs.msg import FusionTiming

    fallback = [v for cam in cameras().values() for v in cam.pose7()]
    os.environ.setdefault("TWINLOOP_BIN", str(ROOT / "target" / "release" / "twinloop"))
    import peer
    peer.BIN = os.environ["TWINLOOP_BIN"]
    fusion = Proc("fusion", "--ros-args", "-p", "publish_timing:=true",
                  "-p", "fallback_extrinsics:=[" + ", ".join(repr(v) for v in fallback) + "]")
    fusion.wait_for("fusing 3 camera(s)", stream="err", timeout=20)
    rclpy.init()
    node = Node("keepup_sink")
    deep = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
    arrivals, timings = [], []

    def on_cloud(m):
        now = node.get_clock().now().nanoseconds
        arrivals.append((now - (m.header.stamp.sec * 10**9 + m.header.stamp.nanosec)) * 1e-6)

    node.create_subscription(PointCloud2, "/fusion/points", on_cloud, deep)
    node.create_subscription(FusionTiming, "/fusion/timing", lambda m: timings.append({
        "partial": m.partial, "stamp_ns": m.stamp.sec * 10**9 + m.stamp.nanosec, "latency_ms": m.latency_ms,
        "total_ms": m.total_ms, "sets": m.sets, "published": m.published, "skipped_stale": m.skipped_stale}), deep)
    pub = subprocess.Popen([sys.executable, __file__, "--publish", str(seconds), str(rate_hz)],
                           stdout=subprocess.PIPE, text=True)
    t_end = time.time() + seconds + 15
    while pub.poll() is None and time.time() < t_end:
        rclpy.spin_once(node, timeout_sec=0.01)
    t_drain = time.time() + 2
    while time.time() < t_drain:
        rclpy.spin_once(node, timeout_sec=0.01)
    sent = json.loads(pub.stdout.read().strip().splitlines()[-1])
    fusion.stop()
    if not timings:
        print("no clouds:", "\n".join(fusion.err[-20:]))
        sys.exit(1)
    full = [t for t in timings if not t["partial"]]
    stamps = np.array([t["stamp_ns"] for t in timings]) * 1e-9
    span = stamps.max() - stamps.min()
    node_lat = np.array([t["latency_ms"] for t in timings])
    total = np.array([t["total_ms"] for t in timings])
    pct = lambda a, q: float(np.percentile(a, q)) if len(a) else float("nan")  # noqa: E731
    drops = [line for line in fusion.err if "dropped" in line or "silent" in line]
    print(json.dumps({
        "camera_sets_sent": sent["sent"], "publisher_late_ticks": sent["late_ticks"],
        "publisher_rate_hz": sent["sent"] / sent["elapsed_s"],
        "sets_synced_by_node": timings[-1]["sets"], "clouds_published": timings[-1]["published"],
        "stale_sets_skipped": timings[-1]["skipped_stale"],
        "clouds_received": len(arrivals), "full_sets": len(full), "partial_sets": len(timings) - len(full),
        "output_rate_hz": (len(timings) - 1) / span if span > 0 else 0.0,
        "latency_stamp_to_publish_ms": {"p50": pct(node_lat, 50), "p99": pct(node_lat, 99)},
        "latency_stamp_to_arrival_ms": {"p50": pct(arrivals, 50), "p99": pct(arrivals, 99)},
        "pipeline_ms": {"p50": pct(total, 50), "p99": pct(total, 99)},
        "node_warnings": len(drops),
    }, indent=1))
    for line in drops[:5]:
        print("  ", line)
    rclpy.shutdown()


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--publish":
        publish(float(sys.argv[2]), float(sys.argv[3]))
    else:
        measure(float(sys.argv[1]) if len(sys.argv) > 1 else 30.0,
                float(sys.argv[2]) if len(sys.argv) > 2 else 30.0)
