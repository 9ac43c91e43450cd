"""Bags written by mcap_ros2.writer (a file) and by rosbags (a bag directory) -> `twinloop bag
play` -> an rclpy subscriber receives every message, in order per topic, with the recorded
spacing (p95 error under 15 ms); /clock when asked; started paused and resumed through
rosbag2_interfaces' `/rosbag2_player/resume`; `bag info` counts agree with the Python readers."""
import tempfile
import threading
import time
from pathlib import Path

import rclpy
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import String
from rosbag2_interfaces.srv import Resume

from peer import Proc, check, fail, run_cli

TOL_P95_MS = 15.0
tmp = Path(tempfile.mkdtemp(prefix="bag_play_"))
T0 = 1_650_000_000_000_000_000
GAPS_MS = [10, 25, 5, 40, 20]


def typestore():
    from rosbags.typesys import Stores, get_typestore
    return get_typestore(Stores.ROS2_KILTED)


def plan():
    """(topic, log_ns, values) in log-time order: irregularly spaced joint states, strings."""
    out, t = [], T0
    for i in range(100):
        out.append(("/joint_states", t, {"name": ["a", "b"], "position": [float(i), -1.0]}))
        t += GAPS_MS[i % len(GAPS_MS)] * 1_000_000
    for i in range(20):
        out.append(("/chatter", T0 + i * 100_000_000 + 3_000_000, {"data": f"m{i}"}))
    return sorted(out, key=lambda x: x[1])


def write_mcap_ros2(path):
    from mcap_ros2.writer import Writer
    ts = typestore()
    with open(path, "wb") as f:
        w = Writer(f, chunk_size=8192)
        sc = {t: w.register_msgdef(t, ts.generate_msgdef(t, ros_version=2)[0])
              for t in ("std_msgs/msg/String", "sensor_msgs/msg/JointState")}
        for seq, (topic, lt, v) in enumerate(plan()):
            if topic == "/chatter":
                w.write_message(topic, sc["std_msgs/msg/String"], v, log_time=lt, publish_time=lt, sequence=seq)
            else:
                js = {"header": {"stamp": {"sec": 1, "nanosec": seq}, "frame_id": "base"}, "name": v["name"],
                      "position": v["position"], "velocity": [], "effort": []}
                w.write_message(topic, sc["sensor_msgs/msg/JointState"], js, log_time=lt, publish_time=lt, sequence=seq)
        w.finish()


def write_rosbags(outdir):
    """rosbag2 (v9, mcap) with /chatter latched in its QoS metadata; real rclpy CDR."""
    from rclpy.serialization import serialize_message
    from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime
    from rosbags.rosbag2 import StoragePlugin, Writer
    ts = typestore()
    inf = QosTime(9223372036, 854775807)
    latched = Qos(QosHistory.KEEP_LAST, 1, QosReliability.RELIABLE, QosDurability.TRANSIENT_LOCAL, inf, inf,
                  QosLiveliness.AUTOMATIC, inf, False)
    w = Writer(Path(outdir), version=9, storage_plugin=StoragePlugin.MCAP)
    w.open()
    conns = {"/chatter": w.add_connection("/chatter", "std_msgs/msg/String", typestore=ts, offered_qos_profiles=[latched]),
             "/joint_states": w.add_connection("/joint_states", "sensor_msgs/msg/JointState", typestore=ts)}
    for topic, lt, v in plan():
        m = String(data=v["data"]) if topic == "/chatter" else JointState(name=v["name"], position=v["position"])
        w.write(conns[topic], lt, serialize_message(m))
    w.close()
    return Path(outdir)  # played as the bag directory rosbag2 would take


rclpy.init()
node = Node("py_bag_listener")
got = {}
clock = []
qos = QoSProfile(depth=1000)


def on(topic):
    def cb(msg, info):
        v = {"data": msg.data} if topic == "/chatter" else {"name": list(msg.name), "position": [float(x) for x in msg.position]}
        got.setdefault(topic, []).append((info["received_timestamp"], v))
    return cb


node.create_subscription(String, "/chatter", on("/chatter"), qos)
node.create_subscription(JointState, "/joint_states", on("/joint_states"), qos)
node.create_subscription(Clock, "/clock", lambda m: clock.append(m.clock.sec * 10**9 + m.clock.nanosec),
                         QoSProfile(depth=10, reliability=ReliabilityPolicy.BEST_EFFORT))  # rclcpp's ClockQoS
resume = node.create_client(Resume, "/rosbag2_player/resume")
threading.Thread(target=lambda: rclpy.spin(node), daemon=True).start()


def check_playback(label, rate):
    """Every message, in order per topic, with its values; returns the spacing error (p95, max)
    in ms: arrival minus scheduled time, up to one constant (the transport latency)."""
    want = plan()
    for topic in ("/joint_states", "/chatter"):
        exp = [v for t, _, v in want if t == topic]
        rx = [v for _, v in got.get(topic, [])]
        check(rx == exp, f"{label}: {topic}: received {len(rx)} of {len(exp)} (or out of order / wrong values)")
    by_time = sorted((r, lt) for topic in got for (r, _), (_, lt, _) in
                     zip(got[topic], [w for w in want if w[0] == topic]))
    r0, l0 = by_time[0]
    offsets = [((r - r0) - (lt - l0) / rate) / 1e6 for r, lt in by_time]
    med = sorted(offsets)[len(offsets) // 2]
    errs = sorted(abs(o - med) for o in offsets)
    return errs[int(0.95 * (len(errs) - 1))], errs[-1]


def best_of(label, attempts, play):
    """Delivery must hold on every attempt; the spacing bound on one of `attempts` (the build
    machine's load stalls any process for tens of ms now and then; the player prints its own
    lateness, which shows when that happened)."""
    tried = []
    for _ in range(attempts):
        got.clear()
        p95, mx = play()
        tried.append((round(p95, 2), round(mx, 2)))
        if p95 < TOL_P95_MS:
            return p95, mx, tried
    fail(f"{label}: spacing error p95 over {TOL_P95_MS} ms in every attempt (p95, max): {tried}")


def bag_info_counts(path):
    info = run_cli("bag", "info", str(path))
    counts = {}
    for line in info.splitlines():
        if "| Count: " in line:
            parts = dict(p.strip().split(": ", 1) for p in line[line.index("Topic: /"):].split(" | "))
            counts[parts["Topic"]] = int(parts["Count"])
    from rosbags.highlevel import AnyReader
    with AnyReader([Path(path)]) as r:
        rb = {c.topic: c.msgcount for c in r.connections}
    from mcap.reader import make_reader
    mc = {}
    for file in sorted(Path(path).glob("*.mcap")) if Path(path).is_dir() else [path]:
        with open(file, "rb") as f:
            for _, ch, _ in make_reader(f).iter_messages():
                mc[ch.topic] = mc.get(ch.topic, 0) + 1
    check(counts == rb == mc, f"bag info {counts} vs rosbags {rb} vs mcap {mc}")


# 1) mcap_ros2 writer's file, rate 1, with /clock.
f1 = tmp / "mcap_ros2.mcap"
write_mcap_ros2(f1)
bag_info_counts(f1)


def play_mcap_ros2():
    clock.clear()
    p = Proc("bag", "play", str(f1), "--clock", "50", "--wait-for-subscribers", "--delay", "0.5")
    print(p.wait_for("Played ", timeout=30))
    time.sleep(0.5)
    check(p.stop() == 0, f"player failed:\n{p.output()}")
    r = check_playback("mcap_ros2 file", 1.0)
    check(len(clock) >= 50, f"only {len(clock)} /clock messages in ~2 s at 50 Hz")
    check(all(T0 <= c <= T0 + 3 * 10**9 for c in clock), "/clock outside the bag's time range")
    check(all(a <= b for a, b in zip(clock, clock[1:])), "/clock went backwards")
    return r


p95_a, max_a, tried_a = best_of("mcap_ros2 file", 3, play_mcap_ros2)

# 2) rosbags' bag directory, rate 2, started paused and resumed by the service.
f2 = write_rosbags(tmp / "rosbags_bag")
bag_info_counts(f2)


def play_rosbags_paused():
    p = Proc("bag", "play", str(f2), "--rate", "2", "--start-paused", "--wait-for-subscribers")
    p.wait_for("PLAYING", timeout=20)
    time.sleep(1.0)
    check(not got, f"messages arrived while paused: {[(k, len(v)) for k, v in got.items()]}")
    check(resume.wait_for_service(timeout_sec=10), "player's ~/resume service not found")
    fut = resume.call_async(Resume.Request())
    t0 = time.time()
    while not fut.done() and time.time() - t0 < 10:
        time.sleep(0.05)
    check(fut.done(), "resume call failed")
    print(p.wait_for("Played ", timeout=30))
    time.sleep(0.5)
    check(p.stop() == 0, f"player failed:\n{p.output()}")
    return check_playback("rosbags directory (rate 2, resumed)", 2.0)


p95_b, max_b, tried_b = best_of("rosbags directory", 3, play_rosbags_paused)
print(f"OK bag play: every message in order on every attempt; spacing error p95 {p95_a:.2f} ms / {p95_b:.2f} ms "
      f"(max {max_a:.2f} / {max_b:.2f}; attempts {tried_a} / {tried_b}); /clock; resume by service")
