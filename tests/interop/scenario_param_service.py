"""`twinloop param list|get|set|describe|dump|load`, `service list|type|find|call`, `action
list|info|send_goal` and `node info`
against an rclpy node with typed parameters (one read-only, one with a rejecting callback), a
service, a publisher, a subscription and an action server."""
import subprocess
import tempfile
import threading
import time

import rclpy
import yaml
from control_msgs.action import FollowJointTrajectory
from rcl_interfaces.msg import ParameterDescriptor, SetParametersResult
from rclpy.action import ActionServer
from rclpy.node import Node
from sensor_msgs.msg import JointState
from std_msgs.msg import String
from std_srvs.srv import SetBool, Trigger

from peer import BIN, check, run_cli

rclpy.init()
node = Node("py_params", namespace="/arm")
node.declare_parameter("rate_hz", 10)
node.declare_parameter("gain", 0.5)
node.declare_parameter("mode", "sim")
node.declare_parameter("joints", ["a", "b"])
node.declare_parameter("flags", [True, False])
node.declare_parameter("camera.slop_s", 0.05)
node.declare_parameter("robot", "panda", ParameterDescriptor(description="which arm", read_only=True))


def refuse_negative_gain(params):
    for p in params:
        if p.name == "gain" and p.value < 0:
            return SetParametersResult(successful=False, reason="gain must be >= 0")
    return SetParametersResult(successful=True)


node.add_on_set_parameters_callback(refuse_negative_gain)
def reset(req, resp):
    resp.success, resp.message = True, "reset"
    return resp


def enable(req, resp):
    resp.success, resp.message = req.data, "on" if req.data else "off"
    return resp


node.create_service(Trigger, "~/reset", reset)
node.create_service(SetBool, "~/enable", enable)
node.create_publisher(JointState, "/joint_states", 10)
node.create_subscription(String, "/cmd", lambda m: None, 10)
def follow(gh):
    t = gh.request.trajectory
    gh.publish_feedback(FollowJointTrajectory.Feedback(joint_names=list(t.joint_names)))
    time.sleep(0.2)
    gh.succeed()
    return FollowJointTrajectory.Result(error_code=0, error_string=f"{len(t.points)} point(s) for {list(t.joint_names)}")


ActionServer(node, FollowJointTrajectory, "/arm/follow", follow)
threading.Thread(target=lambda: rclpy.spin(node), daemon=True).start()

N = "/arm/py_params"


def fails(*args):
    r = subprocess.run([BIN, *args], capture_output=True, text=True, timeout=60)
    return r.returncode != 0, r.stdout + r.stderr


listed = run_cli("param", "list", N)
want = ["  camera.slop_s", "  flags", "  gain", "  joints", "  mode", "  rate_hz", "  robot", "  use_sim_time"]
lines = listed.splitlines()  # rclpy adds its own (start_type_description_service on Jazzy and later)
check(set(want) <= set(lines) and lines == sorted(lines), f"param list {N}:\n{listed}")
everyone = run_cli("param", "list", timeout=60)
check(f"{N}:\n  camera.slop_s\n" in everyone, f"param list (all nodes):\n{everyone}")
typed = run_cli("param", "list", N, "--param-type", "--filter", "ga|ra")
check(typed == "  gain (type: double)\n  rate_hz (type: integer)\n", f"param list --param-type --filter:\n{typed}")

for name, line in [("rate_hz", "Integer value is: 10"), ("gain", "Double value is: 0.5"), ("mode", "String value is: sim"),
                   ("joints", "String values are: ['a', 'b']"), ("flags", "Boolean values are: [True, False]")]:
    got = run_cli("param", "get", N, name).strip()
    check(got == line, f"param get {name}: {got!r}")
check(run_cli("param", "get", N, "rate_hz", "--hide-type") == "10\n", "param get --hide-type")

check(run_cli("param", "set", N, "gain", "0.75") == "Set parameter successful\n", "param set gain 0.75")
check(node.get_parameter("gain").value == 0.75, f"rclpy gain after set: {node.get_parameter('gain').value}")
bad, out = fails("param", "set", N, "gain", "-1.0")
check(bad and "Setting parameter failed: gain must be >= 0" in out and node.get_parameter("gain").value == 0.75,
      f"param set gain -1.0: {out}")
bad, out = fails("param", "set", N, "robot", "fr3")
check(bad and "Setting parameter failed" in out and node.get_parameter("robot").value == "panda", f"read-only robot: {out}")

described = run_cli("param", "describe", N, "robot")
check(described.startswith("Parameter name: robot\n  Type: string\n  Description: which arm\n  Constraints:\n    Read only: true"),
      f"param describe:\n{described}")

dumped = yaml.safe_load(run_cli("param", "dump", N))
params = dumped[N]["ros__parameters"]
check(params["camera"] == {"slop_s": 0.05} and params["gain"] == 0.75 and params["joints"] == ["a", "b"]
      and params["flags"] == [True, False] and params["use_sim_time"] is False, f"param dump: {dumped}")

with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
    yaml.safe_dump({N: {"ros__parameters": {"rate_hz": 20, "camera": {"slop_s": 0.1}}},
                    "/**": {"ros__parameters": {"mode": "real"}}}, f)
loaded = run_cli("param", "load", N, f.name)
for name in ("rate_hz", "camera.slop_s", "mode"):
    check(f"Set parameter {name} successful" in loaded, f"param load: {loaded}")
check((node.get_parameter("rate_hz").value, node.get_parameter("camera.slop_s").value, node.get_parameter("mode").value)
      == (20, 0.1, "real"), "rclpy values after param load")
run_cli("param", "load", N, f.name, "--no-use-wildcard")

services = run_cli("service", "list", "-t").splitlines()
for line in (f"{N}/reset [std_srvs/srv/Trigger]", f"{N}/get_parameters [rcl_interfaces/srv/GetParameters]"):
    check(line in services, f"service list -t has no {line}:\n{services}")
check(not any("_action" in s for s in services), f"service list shows action internals: {services}")
check(run_cli("service", "type", f"{N}/reset") == "std_srvs/srv/Trigger\n", "service type")
check(f"{N}/reset" in run_cli("service", "find", "std_srvs/srv/Trigger").split(), "service find")

called = run_cli("service", "call", f"{N}/reset", "std_srvs/srv/Trigger")
called = called.removeprefix("waiting for service to become available...\n")  # as ros2, while discovery runs
check(called == "requester: making request: std_srvs.srv.Trigger_Request()\n\n"
      "response:\nstd_srvs.srv.Trigger_Response(success=True, message='reset')\n\n", f"service call Trigger:\n{called!r}")
called = run_cli("service", "call", f"{N}/enable", "std_srvs/SetBool", "{data: true}")
check("making request: std_srvs.srv.SetBool_Request(data=True)" in called
      and "std_srvs.srv.SetBool_Response(success=True, message='on')" in called, f"service call SetBool:\n{called}")
bad, out = fails("service", "call", f"{N}/enable", "std_srvs/srv/SetBool", "{dat: true}")
check(bad and 'no field "dat"' in out, f"service call with a bad field: {out}")

info = run_cli("node", "info", N)
for part in (f"{N}\n  Subscribers:\n", "    /cmd: std_msgs/msg/String\n", "  Publishers:\n",
             "    /joint_states: sensor_msgs/msg/JointState\n", "  Service Servers:\n",
             f"    {N}/reset: std_srvs/srv/Trigger\n", "  Action Servers:\n    /arm/follow: control_msgs/action/FollowJointTrajectory\n",
             "  Action Clients:\n"):
    check(part in info, f"node info has no {part!r}:\n{info}")
check("_action" not in info, f"node info shows action internals:\n{info}")
actions = run_cli("action", "list", "-t")
check("/arm/follow [control_msgs/action/FollowJointTrajectory]\n" in actions, f"action list -t:\n{actions}")
ainfo = run_cli("action", "info", "/arm/follow")
check(ainfo == f"Action: /arm/follow\nAction clients: 0\nAction servers: 1\n    {N}\n", f"action info:\n{ainfo!r}")
goal = "{trajectory: {joint_names: [j1, j2], points: [{positions: [0.5, -0.5], time_from_start: {sec: 1}}]}}"
sent = run_cli("action", "send_goal", "-f", "/arm/follow", "control_msgs/action/FollowJointTrajectory", goal, timeout=60)
for part in ("Waiting for an action server to become available...\nSending goal:\n     trajectory:\n", "Goal accepted with ID: ",
             "Feedback:\n    header:", "joint_names:\n- j1\n- j2\n", "Result:\n    error_code: 0\nerror_string: ", "1 point(s) for",
             "Goal finished with status: SUCCEEDED\n"):
    check(part in sent, f"action send_goal has no {part!r}:\n{sent}")
print("OK param list/get/set/describe/dump/load, service list/type/find/call, action list/info/send_goal, node info")
