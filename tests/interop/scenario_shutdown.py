"""SIGINT (and SIGTERM) stop a node cleanly: it exits 0 promptly and peers see it leave the
graph (RustDDS announces the participant's departure instead of letting the lease expire)."""
import signal
import time

import rclpy
from rclpy.node import Node

from peer import Proc, check, spin_until

rclpy.init()
node = Node("watcher")
for sig in (signal.SIGINT, signal.SIGTERM):
    probe = Proc("probe", "--ros-args", "-r", "__node:=leaver")
    probe.wait_for("READY")
    spin_until(node, lambda: ("leaver", "/") in node.get_node_names_and_namespaces(), what="leaver in graph")
    t0 = time.time()
    code = probe.stop(sig, timeout=5)
    took = time.time() - t0
    check(code == 0, f"exit code {code} after {sig!r}")
    gone = spin_until(node, lambda: ("leaver", "/") not in node.get_node_names_and_namespaces(), timeout=5,
                      what="the node to leave rclpy's graph")
    print(f"{sig!r}: exited in {took:.2f}s, gone from the graph {gone:.2f}s later")
print("OK clean shutdown")
