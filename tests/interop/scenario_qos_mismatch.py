"""A QoS mismatch is reported clearly on our side: rclpy publishes best-effort where the Rust
node subscribes reliable (DDS then silently never matches them), and the node says so."""
import time

import rclpy
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from std_msgs.msg import String

from peer import Proc, check

probe = Proc("probe")
probe.wait_for("READY")
rclpy.init()
node = Node("be_publisher")
pub = node.create_publisher(String, "/relay_in/std_msgs/String", QoSProfile(depth=5, reliability=ReliabilityPolicy.BEST_EFFORT))
t0 = time.time()
while time.time() - t0 < 8 and not any("QoS incompatible on /relay_in/std_msgs/String" in l for l in probe.err):
    pub.publish(String(data="x"))
    rclpy.spin_once(node, timeout_sec=0.1)
line = probe.wait_for("QoS incompatible on /relay_in/std_msgs/String", timeout=1, stream="err")
check("best_effort" in line and "reliable" in line, f"report does not name both QoS: {line}")
check(probe.stop() == 0, "probe did not exit cleanly")
print("OK", line)
