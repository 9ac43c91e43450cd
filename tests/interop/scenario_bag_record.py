"""rclpy publishers -> `twinloop bag record` -> the file decodes with mcap_ros2 and rosbags to
exactly what was published; `bag info` agrees with both readers; SIGINT leaves a summary;
an unknown type is reported and skipped, and recorded when its definition is given."""
import os
import signal
import subprocess
import tempfile
import threading
import time
from pathlib import Path

import rclpy
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from geometry_msgs.msg import Accel, Wrench
from sensor_msgs.msg import Image, JointState
from std_msgs.msg import String

from peer import BIN, Proc, check, fail, run_cli

tmp = Path(tempfile.mkdtemp(prefix="bag_record_"))
out = tmp / "run.mcap"
accel_msg = tmp / "Accel.msg"
accel_msg.write_text("Vector3 linear\nVector3 angular\n")

rclpy.init()
node = Node("py_bag_talkers")
reliable = QoSProfile(depth=100)
latched_qos = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
best_effort = QoSProfile(depth=100, reliability=ReliabilityPolicy.BEST_EFFORT)
pubs = {
    "/chatter": node.create_publisher(String, "/chatter", reliable),
    "/joint_states": node.create_publisher(JointState, "/joint_states", reliable),
    "/camera/image_raw": node.create_publisher(Image, "/camera/image_raw", reliable),
    "/latched": node.create_publisher(String, "/latched", latched_qos),
    "/accel": node.create_publisher(Accel, "/accel", reliable),
    "/wrench": node.create_publisher(Wrench, "/wrench", best_effort),
}
threading.Thread(target=lambda: rclpy.spin(node), daemon=True).start()

# The latched message exists before the recorder does: it must still be recorded.
pubs["/latched"].publish(String(data="latched before the recorder started"))
sent = {t: [] for t in pubs}
sent["/latched"].append({"data": "latched before the recorder started"})

rec = Proc("bag", "record", "-o", str(out), "--all", "--exclude", "^/(rosout|parameter_events)$",
           "--compression", "zstd", "--chunk-size", "200000", "--schema", f"geometry_msgs/msg/Accel={accel_msg}")
for t in ["/chatter", "/joint_states", "/camera/image_raw", "/latched", "/accel"]:
    rec.wait_for(f"Subscribed to topic '{t}'", timeout=20)
rec.wait_for("Skipping topic '/wrench' [geometry_msgs/msg/Wrench]", timeout=10)
# Publish only once the recorder's readers are matched on our side, plus a settle for its side.
t0 = time.time()
while any(p.get_subscription_count() == 0 for t, p in pubs.items() if t not in ("/wrench",)):
    if time.time() - t0 > 15:
        fail("recorder's subscriptions never matched")
    time.sleep(0.05)
time.sleep(1.0)


def joint_state(i):
    m = JointState()
    m.header.stamp.sec = 1_700_000_000 + i
    m.header.stamp.nanosec = i * 1000
    m.header.frame_id = "panda_link0"
    m.name = [f"panda_joint{j + 1}" for j in range(7)]
    m.position = [0.1 * j + 0.001 * i for j in range(7)]
    m.velocity = [0.01 * j * i for j in range(7)]
    m.effort = [float(-j) for j in range(7)]
    return m


def js_values(m):
    return {"stamp": [m.header.stamp.sec, m.header.stamp.nanosec], "frame_id": m.header.frame_id, "name": list(m.name),
            "position": [float(x) for x in m.position], "velocity": [float(x) for x in m.velocity],
            "effort": [float(x) for x in m.effort]}


def img_values(m):
    return {"h": m.height, "w": m.width, "enc": m.encoding, "step": m.step, "frame": m.header.frame_id, "data": bytes(m.data)}


def accel_values(m):
    return [m.linear.x, m.linear.y, m.linear.z, m.angular.x, m.angular.y, m.angular.z]


for i in range(200):  # 100 Hz joint states for 2 s, with strings, images and accels in between
    js = joint_state(i)
    pubs["/joint_states"].publish(js)
    sent["/joint_states"].append(js_values(js))
    if i % 10 == 0:
        s = String(data=f"hello {i} \u00e9")
        pubs["/chatter"].publish(s)
        sent["/chatter"].append({"data": s.data})
        a = Accel()
        a.linear.x, a.angular.z = float(i), -0.5 * i
        pubs["/accel"].publish(a)
        sent["/accel"].append(accel_values(a))
        pubs["/wrench"].publish(Wrench())
    if i % 20 == 0:
        m = Image(height=480, width=640, encoding="rgb8", is_bigendian=0, step=640 * 3)
        m.header.frame_id = "camera_color_optical_frame"
        m.data = bytes((j * 7 + i) % 251 for j in range(640 * 480 * 3))
        pubs["/camera/image_raw"].publish(m)
        sent["/camera/image_raw"].append(img_values(m))
    time.sleep(0.01)
time.sleep(1.5)
code = rec.stop(signal.SIGINT, timeout=15)
check(code == 0, f"recorder exited {code} on SIGINT:\n{rec.output()}")
rec.wait_for("Recorded ", timeout=5)
print("\n".join(rec.out))

# --- Decode with mcap_ros2 (and check the summary is there: SIGINT finished the file) ---
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory

with open(out, "rb") as f:
    reader = make_reader(f, decoder_factories=[DecoderFactory()])
    check(reader.get_header().profile == "ros2", "header profile is not ros2")
    summary = reader.get_summary()
    check(summary is not None and summary.statistics is not None and summary.chunk_indexes,
          "no summary / statistics / chunk index after SIGINT")
    got_mcap = {t: [] for t in pubs}
    qos_meta = {}
    for sc, ch, msg, dec in reader.iter_decoded_messages(log_time_order=True):
        check(sc.encoding == "ros2msg" and ch.message_encoding == "cdr", f"{ch.topic}: encodings {sc.encoding}/{ch.message_encoding}")
        check(msg.publish_time <= msg.log_time + 50_000_000, f"{ch.topic}: publish_time after log_time")
        qos_meta[ch.topic] = ch.metadata.get("offered_qos_profiles", "")
        conv = {"/chatter": lambda d: {"data": d.data}, "/latched": lambda d: {"data": d.data},
                "/joint_states": js_values, "/camera/image_raw": img_values, "/accel": accel_values}[ch.topic]
        got_mcap[ch.topic].append(conv(dec))
check("/wrench" not in qos_meta, "/wrench (unknown type) was recorded")
check("durability: 1" in qos_meta.get("/latched", ""), f"/latched QoS metadata: {qos_meta.get('/latched')!r}")
for t in sent:
    if t == "/wrench":
        continue
    check(got_mcap[t] == sent[t], f"mcap_ros2: {t}: got {len(got_mcap[t])} messages, sent {len(sent[t])}; "
          f"first diff at {next((i for i, (a, b) in enumerate(zip(got_mcap[t], sent[t])) if a != b), None)}")

# --- Decode with rosbags ---
from rosbags.highlevel import AnyReader

got_rb = {t: [] for t in pubs}
with AnyReader([out]) as reader:
    rb_counts = {c.topic: c.msgcount for c in reader.connections}
    durability = {c.topic: [q.durability.value for q in c.ext.offered_qos_profiles] for c in reader.connections}
    for conn, ts, raw in reader.messages():
        d = reader.deserialize(raw, conn.msgtype)
        conv = {"/chatter": lambda d: {"data": d.data}, "/latched": lambda d: {"data": d.data},
                "/joint_states": js_values, "/camera/image_raw": img_values, "/accel": accel_values}[conn.topic]
        got_rb[conn.topic].append(conv(d))
check(durability.get("/latched") == [1], f"rosbags sees /latched durability {durability.get('/latched')}")
for t in sent:
    if t != "/wrench":
        check(got_rb[t] == sent[t], f"rosbags: {t}: got {len(got_rb[t])}, sent {len(sent[t])}")

# --- bag info agrees with both readers ---
info = run_cli("bag", "info", str(out))
counts = {}
for line in info.splitlines():
    if "Topic: " in line and "| Count: " in line:
        parts = dict(p.strip().split(": ", 1) for p in line[line.index("Topic: /"):].split(" | "))
        counts[parts["Topic"]] = int(parts["Count"])
mcap_counts = {t: len(v) for t, v in got_mcap.items() if v}
check(counts == mcap_counts == rb_counts, f"bag info {counts} vs mcap {mcap_counts} vs rosbags {rb_counts}")
total = int(next(l.split()[-1] for l in info.splitlines() if l.startswith("Messages:")))
check(total == sum(mcap_counts.values()), f"bag info total {total}")
check("Compression:       zstd" in info, f"bag info compression:\n{info}")
print(info)
print(f"OK bag record: {sum(mcap_counts.values())} messages on {len(mcap_counts)} topics, identical in mcap_ros2 and rosbags")
