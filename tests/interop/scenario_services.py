"""Services both ways: rclpy calls std_srvs services the Rust node serves, and the Rust node
calls a std_srvs/Trigger service that rclpy serves."""
import re
import time

import rclpy
from rclpy.node import Node
from std_srvs.srv import SetBool, Trigger

from peer import Proc, call_service, check, spin_until

rclpy.init()
node = Node("service_peer")
served = []


def on_trigger(req, resp):
    served.append(1)
    resp.success = True
    resp.message = "served by rclpy"
    return resp


node.create_service(Trigger, "/py_trigger", on_trigger)
probe = Proc("probe", "--call-trigger", "/py_trigger")
probe.wait_for("READY")


def call(srv_type, name, req):
    return call_service(node, srv_type, name, req)


r = call(Trigger, "/probe/trigger", Trigger.Request())
# A resent request is served again, so the count may be above 1.
check(r.success and re.fullmatch(r"trigger #\d+ from probe", r.message), f"Rust Trigger reply: {r}")
r = call(SetBool, "/set_enabled", SetBool.Request(data=False))
check(r.success and r.message == "enabled=false", f"Rust SetBool reply: {r}")

# The probe calls our service once, prints the answer, and keeps serving.
spin_until(node, lambda: any("CALL_RESULT" in l for l in probe.out), timeout=15, what="the Rust client's call")
line = probe.wait_for("CALL_RESULT")
check(line == "CALL_RESULT success=true message=served by rclpy", f"Rust client saw: {line}")
check(served, "our service was never called")
check(probe.stop() == 0, "probe did not exit cleanly")
print("OK services both ways")
