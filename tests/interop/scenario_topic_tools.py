"""`twinloop topic list -t | echo | hz | bw | info [-v] | type | find | pub` and `node list`
against topics and nodes that rclpy creates, and rclpy subscriptions that `topic pub` feeds."""
import subprocess
import threading
import time

import rclpy
from rclpy.node import Node
from builtin_interfaces.msg import Time
from geometry_msgs.msg import PoseStamped
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState
from std_msgs.msg import Header, String

from peer import BIN, check, run_cli

rclpy.init()
node = Node("py_talker", namespace="/arm")
pub = node.create_publisher(JointState, "/joint_states", 10)
stop = False
sent = []  # when the talker published (monotonic)


def talk():
    i = 0
    while not stop:
        i += 1
        pub.publish(JointState(header=Header(stamp=Time(sec=7, nanosec=i), frame_id=""),
                               name=["panda_joint1", "panda_joint2"], position=[0.5, -1.25], velocity=[], effort=[float("nan")]))
        sent.append(time.monotonic())
        time.sleep(0.02)  # 50 Hz, or less on a loaded machine


threading.Thread(target=talk, daemon=True).start()
threading.Thread(target=lambda: rclpy.spin(node), daemon=True).start()

out = run_cli("topic", "list", "-t", "--spin-time", "4")
check("/joint_states [sensor_msgs/msg/JointState]" in out.splitlines(), f"topic list -t:\n{out}")
echo = run_cli("topic", "echo", "/joint_states", "--once")
want = ("header:\n  stamp:\n    sec: 7\n    nanosec: ", "  frame_id: ''\nname:\n- panda_joint1\n- panda_joint2\nposition:\n- 0.5\n- -1.25\nvelocity: []\neffort:\n- .nan\n---\n")
check(echo.startswith(want[0]) and echo.endswith(want[1]), f"topic echo layout:\n{echo}")
t_hz = time.monotonic()
hz = run_cli("topic", "hz", "/joint_states", "--duration", "3.5")
t_end = time.monotonic()
rates = [float(l.split()[-1]) for l in hz.splitlines() if l.startswith("average rate:")]
# Against what the talker really sent meanwhile (a starved host slows its thread, not hz).
window = [t for t in sent if t_hz + 1.0 <= t <= t_end]
real = (len(window) - 1) / (window[-1] - window[0]) if len(window) > 10 else 0.0
check(rates and real > 10 and abs(rates[-1] - real) < 0.2 * real, f"topic hz saw {rates}, the talker sent {real:.1f} Hz:\n{hz}")
nodes = run_cli("node", "list", "--spin-time", "5").split()
check("/arm/py_talker" in nodes, f"node list: {nodes}")

# echo --field and --no-arr / --no-str, as rosidl_runtime_py prints them.
field = run_cli("topic", "echo", "/joint_states", "--once", "--field", "position")
check(field == "[0.5, -1.25]\n---\n", f"echo --field position: {field!r}")
field = run_cli("topic", "echo", "/joint_states", "--once", "--field", "header.stamp")
check(field.startswith("sec: 7\nnanosec: ") and field.endswith("\n---\n"), f"echo --field header.stamp: {field!r}")
no_arr = run_cli("topic", "echo", "/joint_states", "--once", "--no-arr", "--no-str")
check("name: '<sequence type: string, length: 2>'\nposition: '<sequence type: double, length: 2>'\n" in no_arr
      and "frame_id: '<string length: 0>'" in no_arr, f"echo --no-arr --no-str:\n{no_arr}")

# bw: bytes per second from what arrives (a JointState of two joints is ~100 bytes).
bw = run_cli("topic", "bw", "/joint_states", "--duration", "2.5").splitlines()
check(bw[0] == "Subscribed to [/joint_states]" and any(l.endswith(" messages") and "/s from " in l for l in bw)
      and any(l.startswith("\tMessage size mean: ") for l in bw), f"topic bw:\n{bw}")

# info, type, find.
info = run_cli("topic", "info", "/joint_states")
check(info == "Type: sensor_msgs/msg/JointState\nPublisher count: 1\nSubscription count: 0\n", f"topic info:\n{info}")
verbose = run_cli("topic", "info", "-v", "/joint_states")
for line in ("Type: sensor_msgs/msg/JointState\n\nPublisher count: 1\n\n", "Node name: py_talker\nNode namespace: /arm\n",
             "Endpoint type: PUBLISHER\n", "  Reliability: RELIABLE\n", "  Durability: VOLATILE\n", "  Liveliness: AUTOMATIC\n",
             "\n\nSubscription count: 0\n\n"):
    check(line in verbose, f"topic info -v has no {line!r}:\n{verbose}")
gid = [l for l in verbose.splitlines() if l.startswith("GID: ")]
check(len(gid) == 1 and len(gid[0][5:].split(".")) == 16, f"topic info -v GID: {gid}")
check(run_cli("topic", "type", "/joint_states") == "sensor_msgs/msg/JointState\n", "topic type")
check(run_cli("topic", "find", "sensor_msgs/msg/JointState") == "/joint_states\n", "topic find")
check(run_cli("topic", "find", "-c", "sensor_msgs/JointState") == "1\n", "topic find -c")

# pub: rclpy subscriptions get what the YAML says; `auto` stamps the header now.
got = {"/chatter": [], "/goal": []}
node.create_subscription(String, "/chatter", lambda m: got["/chatter"].append(m.data), 10)
latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
node.create_subscription(PoseStamped, "/goal", lambda m: got["/goal"].append((m, time.time())), latched)
out = run_cli("topic", "pub", "--once", "/chatter", "std_msgs/msg/String", "{data: 'hello: world'}")
check("publisher: beginning loop\n" in out and "publishing #1: std_msgs.msg.String(data='hello: world')\n" in out, f"topic pub:\n{out}")
out = run_cli("topic", "pub", "-t", "3", "-r", "20", "-p", "2", "--qos-durability", "transient_local", "--qos-depth", "1",
              "/goal", "geometry_msgs/PoseStamped", "{header: auto, pose: {position: {x: 0.5, z: -1}}}")
check(out.count("publishing #") == 1 and "publishing #2: geometry_msgs.msg.PoseStamped(header=std_msgs.msg.Header(stamp="
      "builtin_interfaces.msg.Time(sec=" in out, f"topic pub -t 3 -p 2:\n{out}")
deadline = time.time() + 5
while time.time() < deadline and (len(got["/chatter"]) < 1 or len(got["/goal"]) < 3):
    time.sleep(0.05)
check(got["/chatter"] == ["hello: world"], f"/chatter got {got['/chatter']}")
check(len(got["/goal"]) == 3, f"/goal got {len(got['/goal'])} of 3")
m, at = got["/goal"][-1]
stamp = m.header.stamp.sec + m.header.stamp.nanosec * 1e-9
check(m.pose.position.x == 0.5 and m.pose.position.z == -1.0 and m.pose.orientation.w == 1.0 and abs(at - stamp) < 2.0,
      f"/goal: {m} received at {at}")
# A field that does not exist fails before anything is published, naming it.
r = subprocess.run([BIN, "topic", "pub", "--once", "/chatter", "std_msgs/msg/String", "{dta: x}"], capture_output=True, text=True, timeout=30)
check(r.returncode != 0 and 'no field "dta"' in r.stderr and got["/chatter"] == ["hello: world"], f"bad field: {r.returncode} {r.stderr}")
stop = True
print("OK topic list/echo/hz/bw/info/type/find/pub and node list")
