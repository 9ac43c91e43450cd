"""The twin's camera load into an rclpy subscriber: `twinloop bag load-pub` (3 cameras x
640x480 rgb8 + 16UC1 at 30 Hz, 1 kHz JointState, the twin's reliable QoS) -> one rclpy node
subscribed to all seven topics (reliable, keep-last 100) -> published vs received per topic.
The subscriber drains each subscription in a take loop, as raw CDR: rclpy's executor takes one
message per subscription per wake-up and, on a loaded 2-core host, fell more than the reader's
history (100 ms of joint states) behind, so Fast DDS overwrote samples it had acknowledged.
Fast DDS's own settings come from the environment (FASTDDS_DEFAULT_PROFILES_FILE or none).

usage: scenario_camera_load_rclpy.py [SECONDS=20]"""
import json
import sys
import threading
import time

import rclpy
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import Image, JointState

from peer import Proc, check

seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 20.0
topics = [f"/cam{i}/{k}/image_raw" for i in range(3) for k in ("color", "depth")]
rclpy.init()
node = rclpy.create_node("camera_load_counter")
qos = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST)
counts = {t: 0 for t in topics + ["/joint_states"]}
subs = {t: node.create_subscription(Image, t, lambda _: None, qos, raw=True) for t in topics}
subs["/joint_states"] = node.create_subscription(JointState, "/joint_states", lambda _: None, qos, raw=True)


def drain():
    while True:
        for t, sub in subs.items():
            with sub.handle:
                while sub.handle.take_message(sub.msg_type, True) is not None:
                    counts[t] += 1
        time.sleep(0.002)


threading.Thread(target=drain, daemon=True).start()
load = Proc("bag", "load-pub", "--seconds", str(seconds), "--cameras", "3", "--linger", "8")
load.wait_for("READY", timeout=30)
sent = json.loads(load.wait_for("SENT ", timeout=seconds + 60).split("SENT ", 1)[1])
load.p.wait(timeout=30)
time.sleep(1.0)
print("topic, published, received")
for t, n in counts.items():
    print(f"{t}, {sent.get(t, 0)}, {n}")
lost = sum(sent.get(t, 0) - n for t, n in counts.items())
print(f"RESULT {json.dumps({'seconds': seconds, 'published': sum(sent.values()), 'received': sum(counts.values()), 'lost': lost})}")
check(lost == 0, f"{lost} messages lost")
print("OK rclpy received all")
