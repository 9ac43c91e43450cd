"""`twinloop topic list -t | echo | hz` and `node list` against topics and nodes that rclpy
creates."""
import threading
import time

import rclpy
from rclpy.node import Node
from builtin_interfaces.msg import Time
from sensor_msgs.msg import JointState
from std_msgs.msg import Header

from peer import check, run_cli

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
stop = True
print("OK topic list/echo/hz and node list")
