"""`twinloop launch` cases (argv[1]):

basic     two probes from one YAML file: names, namespace, parameters (nested, lists, a string
          that looks like a bool, a launch argument given on the command line) and remaps as
          rclpy sees them; output prefixed with the node name; SIGINT stops every child and
          grandchild (no orphans) and the launch exits 0.
restart   restart: on-failure restarts a failing program with backoff, never does not, a
          success ends an on-failure node for good.
required  a required node exiting ends the launch with its exit code, the others stopped.
single    --single-process: two probes as threads of one process, both in the graph and
          publishing; SIGINT stops it.
kill      SIGKILL of the launcher: its children die with it (parent-death signal).
"""
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time

from peer import BIN, check, fail

case = sys.argv[1]


def graph_with(node, wanted, timeout_s=10.0):
    """The node names rclpy's graph holds once it lists every `wanted` (name, namespace), or at
    the timeout. A node's name reaches the graph on its own discovery message
    (ros_discovery_info), which can come after its topics' data has."""
    import rclpy
    t0 = time.time()
    names = node.get_node_names_and_namespaces()
    while not all(w in names for w in wanted) and time.time() - t0 < timeout_s:
        rclpy.spin_once(node, timeout_sec=0.1)
        names = node.get_node_names_and_namespaces()
    return names
tmp = tempfile.mkdtemp(prefix="launch_")
MARK = str(7000 + os.getpid() % 1000)  # sleep duration that marks our helper processes


def write(name, text):
    path = os.path.join(tmp, name)
    with open(path, "w") as f:
        f.write(text)
    return path


class Launch:
    def __init__(self, *args):
        self.p = subprocess.Popen([BIN, "launch", *args], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                  text=True)
        self.lines = []
        threading.Thread(target=self._pump, daemon=True).start()

    def _pump(self):
        for line in self.p.stdout:
            self.lines.append(line.rstrip("\n"))

    def wait_for(self, text, timeout=20.0, count=1):
        t0 = time.time()
        while time.time() - t0 < timeout:
            if sum(text in l for l in list(self.lines)) >= count:
                return
            time.sleep(0.05)
        fail(f"`{text}` x{count} not seen in {timeout}s:\n" + "\n".join(self.lines[-40:]))

    def count(self, text):
        return sum(text in l for l in list(self.lines))

    def wait(self, timeout=20.0):
        try:
            return self.p.wait(timeout)
        except subprocess.TimeoutExpired:
            self.p.kill()
            fail("launch did not end in time:\n" + "\n".join(self.lines[-40:]))

    def output(self):
        return "\n".join(self.lines)


def descendants(pid):
    """All processes below `pid` (by /proc parent links)."""
    parents = {}
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                with open(f"/proc/{d}/stat") as f:
                    parents[int(d)] = int(f.read().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                pass
    out, frontier = set(), {pid}
    while frontier:
        kids = {p for p, pp in parents.items() if pp in frontier}
        frontier = kids - out
        out |= kids
    return out


def alive(pids):
    live = []
    for p in pids:
        try:
            with open(f"/proc/{p}/stat") as f:
                state = f.read().rsplit(")", 1)[1].split()[0]
            if state != "Z":
                live.append(p)
        except OSError:
            pass
    return live


def marked():
    """Our marker sleeps still running anywhere (orphans included)."""
    found = []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                with open(f"/proc/{d}/cmdline", "rb") as f:
                    argv = f.read().split(b"\0")
                if argv[:2] == [b"sleep", MARK.encode()]:
                    found.append(int(d))
            except OSError:
                pass
    return found


def wait_gone(pids, timeout=5.0):
    t0 = time.time()
    while time.time() - t0 < timeout:
        if not alive(pids) and not marked():
            return
        time.sleep(0.05)
    fail(f"still running after the launch ended: {alive(pids)} marked sleeps {marked()}")


if case == "basic":
    import rclpy
    from rclpy.node import Node
    from rcl_interfaces.srv import GetParameters
    from std_msgs.msg import String

    f = write("basic.yaml", f"""
description: "two probes"
args: {{label: default_label, hz: 20}}
nodes:
  - name: talker
    command: probe
    namespace: /ns
    parameters:
      label: "${{label}}"
      rate_hz: "${{hz}}"
      gains: [0.5, 1.5, 2.5]
      limits: {{max_vel_rad_s: 1.25}}
    remap: {{chatter: /renamed}}
  - name: other
    command: probe
    parameters: {{label: "true"}}
  - name: helper
    exec: [sh, -c, "sleep {MARK} & echo helper up; wait"]
    ros_args: false
""")
    la = Launch(f, "label:=from_cli")
    la.wait_for("[helper] helper up")
    la.wait_for("[talker]")
    rclpy.init()
    node = Node("launch_checker")
    got = {}
    node.create_subscription(String, "/renamed", lambda m: got.setdefault("renamed", m.data), 10)
    node.create_subscription(String, "/chatter", lambda m: got.setdefault("chatter", m.data), 10)
    t0 = time.time()
    while time.time() - t0 < 20 and not ("renamed" in got and "chatter" in got):
        rclpy.spin_once(node, timeout_sec=0.1)
    check("renamed" in got, f"nothing on /renamed (remap); got {got}\n{la.output()[-3000:]}")
    check("from_cli" in got["renamed"], f"label from the launch argument: {got['renamed']!r}")
    check("true" in got.get("chatter", ""), f"string 'true' kept as a string: {got.get('chatter')!r}")
    names = graph_with(node, [("talker", "/ns"), ("other", "/")])
    check(("talker", "/ns") in names and ("other", "/") in names, f"graph: {names}")

    cli = node.create_client(GetParameters, "/ns/talker/get_parameters")
    check(cli.wait_for_service(timeout_sec=10), "talker parameter service")
    req = GetParameters.Request(names=["rate_hz", "gains", "limits.max_vel_rad_s", "label"])
    fut = cli.call_async(req)
    rclpy.spin_until_future_complete(node, fut, timeout_sec=10)
    vals = fut.result().values
    check(vals[0].integer_value == 20 or vals[0].double_value == 20.0, f"rate_hz {vals[0]}")
    check(list(vals[1].double_array_value) == [0.5, 1.5, 2.5], f"gains {vals[1]}")
    check(abs(vals[2].double_value - 1.25) < 1e-12, f"limits.max_vel_rad_s {vals[2]}")
    check(vals[3].string_value == "from_cli", f"label {vals[3]}")
    print(f"params: rate_hz={vals[0].integer_value or vals[0].double_value} gains={list(vals[1].double_array_value)}")

    kids = descendants(la.p.pid)
    check(len(kids) >= 4, f"expected 3 nodes + the helper's sleep below the launcher, got {kids}")
    check(marked(), "the helper's grandchild sleep is running")
    t0 = time.time()
    la.p.send_signal(signal.SIGINT)
    code = la.wait(20)
    took = time.time() - t0
    check(code == 0, f"launch exit code {code} after SIGINT\n{la.output()[-3000:]}")
    wait_gone(kids)
    check(la.count("[launch] stopping all nodes") == 1, la.output()[-2000:])
    print(f"SIGINT: launch exited 0 after {took:.2f} s, {len(kids)} descendants gone")
    print("OK launch basic")

elif case == "restart":
    f = write("restart.yaml", f"""
nodes:
  - name: flaky
    exec: [sh, -c, "echo flaky run; sleep 0.2; exit 3"]
    ros_args: false
    restart: on-failure
  - name: once
    exec: [sh, -c, "echo once run; exit 5"]
    ros_args: false
  - name: fine
    exec: [sh, -c, "echo fine run; exit 0"]
    ros_args: false
    restart: on-failure
  - name: keeper
    exec: [sleep, "{MARK}"]
    ros_args: false
""")
    la = Launch(f)
    # Backoff 1 s, 2 s: three runs take about 3.4 s.
    la.wait_for("[flaky] flaky run", timeout=20, count=3)
    la.wait_for("flaky exited with code 3; restarting in 2.0 s (restart 2)")
    time.sleep(0.5)
    check(la.count("[once] once run") == 1, "restart: never ran once only")
    check(la.count("[fine] fine run") == 1, "on-failure does not restart a success")
    check("once exited with code 5" in la.output(), la.output())
    kids = descendants(la.p.pid)
    la.p.send_signal(signal.SIGTERM)
    code = la.wait(20)
    check(code == 0, f"exit code {code}\n{la.output()}")
    wait_gone(kids)
    print("OK launch restart")

elif case == "required":
    for want in (0, 4):
        f = write(f"required{want}.yaml", f"""
nodes:
  - name: boss
    exec: [sh, -c, "sleep 1; exit {want}"]
    ros_args: false
    required: true
  - name: worker
    command: probe
    restart: always
""")
        la = Launch(f)
        code = la.wait(30)
        check(code == want, f"exit code {code}, want {want}\n{la.output()}")
        check(f"boss exited with code {want} and is required: stopping everything" in la.output(), la.output())
        check("restarting" not in la.output(), "no restart while stopping")
        check(not marked(), "nothing left")
    print("OK launch required")

elif case == "single":
    import rclpy
    from rclpy.node import Node
    from std_msgs.msg import String

    f = write("single.yaml", """
process: single
nodes:
  - name: one
    command: probe
    parameters: {label: first}
    remap: {chatter: /one_out}
  - name: two
    command: probe
    parameters: {label: second}
    remap: {chatter: /two_out}
""")
    la = Launch(f)
    rclpy.init()
    node = Node("single_checker")
    got = {}
    node.create_subscription(String, "/one_out", lambda m: got.setdefault("one", m.data), 10)
    node.create_subscription(String, "/two_out", lambda m: got.setdefault("two", m.data), 10)
    t0 = time.time()
    while time.time() - t0 < 20 and len(got) < 2:
        rclpy.spin_once(node, timeout_sec=0.1)
    check(len(got) == 2, f"both threads publish: {got}\n{la.output()[-3000:]}")
    check("first" in got["one"] and "second" in got["two"], f"{got}")
    kids = descendants(la.p.pid)
    check(not kids, f"single process: no children, got {kids}")
    names = graph_with(node, [("one", "/"), ("two", "/")])
    check(("one", "/") in names and ("two", "/") in names, f"graph {names}")
    la.p.send_signal(signal.SIGINT)
    code = la.wait(20)
    check(code == 0, f"exit code {code}\n{la.output()[-3000:]}")
    print("OK launch single")

elif case == "kill":
    f = write("kill.yaml", f"""
nodes:
  - name: a
    command: probe
  - name: b
    exec: [sleep, "{MARK}"]
    ros_args: false
""")
    la = Launch(f)
    la.wait_for("[a]")
    t0 = time.time()
    while time.time() - t0 < 10 and not marked():
        time.sleep(0.05)
    kids = descendants(la.p.pid)
    check(len(kids) >= 2, f"children {kids}")
    la.p.send_signal(signal.SIGKILL)
    la.wait(10)
    wait_gone(kids, timeout=10)
    print("OK launch kill")

else:
    fail(f"unknown case {case}")
