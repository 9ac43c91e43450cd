"""rosbag2's QoS override files (`--qos-profile-overrides-path`), seen from rclpy's graph:
`bag record` subscribes to a reliable publisher best-effort when the file says so (and still
records it); `bag play` publishes one topic transient-local and another best-effort as the file
says, the rest as recorded; a misspelt value is refused with the topic and the choices. The
endpoints are found under the nodes rosbag2 uses, rosbag2_recorder and rosbag2_player."""
import signal
import subprocess
import tempfile
import threading
import time
from pathlib import Path

import rclpy
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import String

from peer import BIN, Proc, check

tmp = Path(tempfile.mkdtemp(prefix="bag_qos_overrides_"))
rclpy.init()
node = Node("py_qos_overrides")
pubs = {t: node.create_publisher(String, t, QoSProfile(depth=100)) for t in ("/chatter", "/other")}
threading.Thread(target=lambda: rclpy.spin(node), daemon=True).start()


def endpoint(topic, kind, node_name, timeout=15):
    """The QoS of NODE's publisher or subscription on TOPIC, as rclpy's graph reports it (the
    bag tools' raw endpoints are listed under their node, as rosbag2's are)."""
    get = node.get_subscriptions_info_by_topic if kind == "sub" else node.get_publishers_info_by_topic
    t0 = time.time()
    while time.time() - t0 < timeout:
        for e in get(topic):
            if e.node_name == node_name:
                return e.qos_profile
        time.sleep(0.1)
    check(False, f"no {kind} of {node_name} on {topic}: {[e.node_name for e in get(topic)]}")


rec_file = tmp / "record_qos.yaml"
rec_file.write_text("/chatter:\n  reliability: best_effort\n  history: keep_last\n  depth: 100\n")
bag = tmp / "bag"
rec = Proc("bag", "record", "-o", str(bag), "--qos-profile-overrides-path", str(rec_file), "/chatter", "/other")
rec.wait_for("from the QoS override file", timeout=20)
q = endpoint("/chatter", "sub", "rosbag2_recorder")
check(q.reliability == ReliabilityPolicy.BEST_EFFORT, f"recorder subscribes /chatter {q.reliability}")
q = endpoint("/other", "sub", "rosbag2_recorder")
check(q.reliability == ReliabilityPolicy.RELIABLE, f"recorder subscribes /other {q.reliability}")
time.sleep(1.0)
for i in range(20):
    for p in pubs.values():
        p.publish(String(data=f"m{i}"))
    time.sleep(0.02)
time.sleep(1.0)
check(rec.stop(signal.SIGINT, timeout=15) == 0, f"recorder failed:\n{rec.output()}")
check("RECORDED /chatter 20" in rec.output() and "RECORDED /other 20" in rec.output(),
      f"recorded counts:\n{rec.output()[-1500:]}")

play_file = tmp / "play_qos.yaml"
play_file.write_text("/chatter:\n  durability: transient_local\n  depth: 50\n/other:\n  reliability: 2\n")
player = Proc("bag", "play", str(bag), "-p", "--qos-profile-overrides-path", str(play_file))
player.wait_for("PLAYING", timeout=30)
q = endpoint("/chatter", "pub", "rosbag2_player")
check(q.durability == DurabilityPolicy.TRANSIENT_LOCAL and q.reliability == ReliabilityPolicy.RELIABLE,
      f"player publishes /chatter {q.durability}, {q.reliability}")
q = endpoint("/other", "pub", "rosbag2_player")
check(q.reliability == ReliabilityPolicy.BEST_EFFORT and q.durability == DurabilityPolicy.VOLATILE,
      f"player publishes /other {q.reliability}, {q.durability}")
player.stop()

bad = tmp / "bad_qos.yaml"
bad.write_text("/chatter:\n  reliability: reliabel\n")
r = subprocess.run([BIN, "bag", "play", str(bag), "--qos-profile-overrides-path", str(bad)],
                   capture_output=True, text=True, timeout=30)
check(r.returncode != 0 and "/chatter" in r.stderr and "best_effort" in r.stderr,
      f"a misspelt override: exit {r.returncode}, {r.stderr[-500:]}")
print("OK qos overrides")
