"""The Rust node as rclpy's graph and parameter APIs see it: name and namespace from
`-r __node/__ns`, a topic remap, parameters from `--params-file` and `-p`, parameters listed,
read, changed (and invalid changes rejected with the reason) through rclpy's parameter
services, /rosout logging, and use_sim_time following a rosgraph_msgs/Clock."""
import os
import tempfile
import time

import rclpy
from rcl_interfaces.msg import Log, Parameter, ParameterType, ParameterValue
from rcl_interfaces.srv import DescribeParameters, GetParameters, ListParameters, SetParameters
from builtin_interfaces.msg import Time
from rclpy.node import Node
from rclpy.qos import QoSProfile, DurabilityPolicy, ReliabilityPolicy
from rosgraph_msgs.msg import Clock
from std_msgs.msg import String
from std_srvs.srv import Trigger

from peer import Proc, call_service, check, spin_until

params = tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False)
params.write("/**:\n  ros__parameters:\n    use_sim_time: true\n"
             "/robot/prb:\n  ros__parameters:\n    rate_hz: 40.0\n    limits:\n      max_vel_rad_s: 1.5\n")
params.close()
probe = Proc("probe", "--ros-args", "-r", "__ns:=/robot", "-r", "__node:=prb", "-r", "chatter:=/talk",
             "--params-file", params.name, "-p", "label:=from_cli")
probe.wait_for("READY /robot/prb")
rclpy.init()
node = Node("graph_checker")

# Graph: name, namespace, remapped topic with its type.
spin_until(node, lambda: ("prb", "/robot") in node.get_node_names_and_namespaces(), what="node /robot/prb in graph")
pubs = dict(node.get_publisher_names_and_types_by_node("prb", "/robot"))
check(pubs.get("/talk") == ["std_msgs/msg/String"], f"remapped /talk missing from the node's publishers: {sorted(pubs)[:8]}")
check("/robot/prb/now" in pubs, "private topic ~/now not expanded to /robot/prb/now")
check("/robot/chatter" not in pubs, "chatter was not remapped")

chatter = []
node.create_subscription(String, "/talk", lambda m: chatter.append(m.data), 10)
spin_until(node, lambda: chatter, what="chatter on /talk")
check(chatter[-1].startswith("from_cli "), f"-p label:=from_cli not applied: {chatter[-1]}")


def call(srv_type, name, req):
    return call_service(node, srv_type, name, req)


names = call(ListParameters, "/robot/prb/list_parameters", ListParameters.Request()).result.names
for want in ["rate_hz", "label", "gains", "limits.max_vel_rad_s", "use_sim_time"]:
    check(want in names, f"parameter {want} not listed: {names}")
got = call(GetParameters, "/robot/prb/get_parameters", GetParameters.Request(names=["rate_hz", "limits.max_vel_rad_s", "label"])).values
check(got[0].double_value == 40.0, f"rate_hz from params file: {got[0]}")
check(got[1].double_value == 1.5, f"nested limits.max_vel_rad_s from params file: {got[1]}")
check(got[2].string_value == "from_cli", f"label from -p: {got[2]}")
desc = call(DescribeParameters, "/robot/prb/describe_parameters", DescribeParameters.Request(names=["rate_hz"])).descriptors
check(desc[0].type == ParameterType.PARAMETER_DOUBLE, f"rate_hz described as type {desc[0].type}")


def set_param(name, **value):
    v = ParameterValue(**value)
    return call(SetParameters, "/robot/prb/set_parameters", SetParameters.Request(parameters=[Parameter(name=name, value=v)])).results[0]


r = set_param("label", type=ParameterType.PARAMETER_STRING, string_value="changed")
check(r.successful, f"setting label failed: {r.reason}")
chatter.clear()
spin_until(node, lambda: chatter and chatter[-1].startswith("changed "), what="chatter with the new label")
r = set_param("rate_hz", type=ParameterType.PARAMETER_DOUBLE, double_value=-5.0)
check(not r.successful and "rate_hz must be in" in r.reason, f"invalid rate_hz not rejected with a reason: {r}")
r = set_param("limits.max_vel_rad_s", type=ParameterType.PARAMETER_STRING, string_value="fast")
check(not r.successful, "a string for a float parameter was accepted")
got = call(GetParameters, "/robot/prb/get_parameters", GetParameters.Request(names=["rate_hz"])).values
check(got[0].double_value == 40.0, f"rejected value leaked into the node: {got[0]}")

# /rosout: the probe logs each served trigger.
logs = []
node.create_subscription(Log, "/rosout", lambda m: logs.append(m), QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE))
time.sleep(0.5)
call(Trigger, "/robot/prb/trigger", Trigger.Request())
spin_until(node, lambda: any(l.msg.startswith("trigger #") and l.msg.endswith(" served") for l in logs),
           what="the probe's log line on /rosout")

# use_sim_time: the node's clock is the /clock we publish.
now = []
node.create_subscription(Time, "/robot/prb/now", lambda m: now.append(m), 10)
clock = node.create_publisher(Clock, "/clock", QoSProfile(depth=1, reliability=ReliabilityPolicy.BEST_EFFORT))
t0 = time.time()
while time.time() - t0 < 10 and not any(t.sec == 4242 for t in now):
    clock.publish(Clock(clock=Time(sec=4242, nanosec=5)))
    rclpy.spin_once(node, timeout_sec=0.05)
check(any(t.sec == 4242 and t.nanosec == 5 for t in now), f"node time did not follow /clock: {[(t.sec, t.nanosec) for t in now[-3:]]}")

check(probe.stop() == 0, "probe did not exit cleanly")
os.unlink(params.name)
print("OK graph, remaps, params file, -p, parameter services, rosout and sim time")
