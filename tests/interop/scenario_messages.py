"""Every twinloop message type, both directions: rclpy publishes a non-trivial value on
relay_in/<pkg>/<Type>; the Rust probe decodes it into its typed struct and re-encodes it on
relay_out/<pkg>/<Type>; rclpy checks every field (NaN-aware) against what it sent."""
import time

import rclpy
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy

from msgs.golden import to_plain, values
from peer import Proc, check

probe = Proc("probe")
probe.wait_for("READY")
rclpy.init()
node = Node("relay_checker")
qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)

cases = {k: v for k, v in values().items() if v is not None and "/msg/" in k}
received = {}
pubs = {}
for name, msg in cases.items():
    short = name.replace("/msg/", "/")
    node.create_subscription(type(msg), f"/relay_out/{short}", lambda m, n=name: received.setdefault(n, m), qos)
    pubs[name] = node.create_publisher(type(msg), f"/relay_in/{short}", qos)

# Publish until each relay answers (discovery of ~60 endpoints takes a moment).
t0 = time.time()
while len(received) < len(cases) and time.time() - t0 < 30:
    for name, msg in cases.items():
        if name not in received:
            pubs[name].publish(msg)
    for _ in range(5):
        rclpy.spin_once(node, timeout_sec=0.05)

missing = sorted(set(cases) - set(received))
check(not missing, f"no relayed message for {missing}")
bad = [n for n in cases if to_plain(received[n]) != to_plain(cases[n])]
for n in bad:
    print(f"MISMATCH {n}:\n sent {to_plain(cases[n])}\n got  {to_plain(received[n])}")
check(not bad, f"{len(bad)} types changed in the round trip")
check(probe.stop() == 0, "probe did not exit cleanly on SIGINT")
print(f"OK {len(cases)} message types relayed both ways with equal fields")
