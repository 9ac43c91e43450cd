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


def talk():
    i = 0
    while not stop:
        i += 1
        pub.publish(JointState(header=Header(stamp=Time(sec=7, nanosec=i), frame_id=""),
                               name=["panda_joint1", "panda_joint2"], position=[0.5, -1.25], velocity=[], effort=[float("nan")]))
        time.sleep(0.02)  # 50 Hz


threading.Thread(target=talk, daemon=True).start()
threading.Thread(target=lambda: rclpy.spin(node), daemon=True).start()

out = run_cli("topic", "list", "-t", "--spin-time", "4")
check("/joint_states [sensor_msgs/msg/JointState]" in out.splitlines(), f"topic list -t:\n{out}")
echo = run_cli("topic", "echo", "/joint_states", "--once")
want = ("header:\n  stamp:\n    sec: 7\n    nanosec: ", "  frame_id: ''\nname:\n- panda_joint1\n- panda_joint2\nposition:\n- 0.5\n- -1.25\nvelocity: []\neffort:\n- .nan\n---\n")
check(echo.startswith(want[0]) and echo.endswith(want[1]), f"topic echo layout:\n{echo}")
hz = run_cli("topic", "hz", "/joint_states", "--duration", "3.5")
rates = [float(l.split()[-1]) for l in hz.splitlines() if l.startswith("average rate:")]
check(rates and 40 < rates[-1] < 60, f"topic hz saw {rates} (want ~50):\n{hz}")
nodes = run_cli("node", "list", "--spin-time", "5").split()
check("/arm/py_talker" in nodes, f"node list: {nodes}")
stop = True
print("OK topic list/echo/hz and node list")
