"""Twin deployment against a stand-in robot (tests/deploy/standin_robot.py, an rclpy process that
behaves like franka_ros2 with its own latency and dynamics). The nodes and their parameters and
remaps come from assets/launch/twin.yaml, as `twinloop launch --print` resolves it; this script
starts them itself so it can place them (and the robot) where each case needs.

    scenario_deploy.py CASE     CASE: loop | restart | drawer | halt | replay | determinism | two_hosts

loop:      stand-in + twin (twin mode) + fusion + controller, targets from this script: the
           commands reach the stand-in, it gets there by its own dynamics, the twin mirrors it
           (/twin/joint_states, /twin/tracking_error), only the robot publishes /joint_states,
           fusion publishes clouds of the twin's cameras, the controller reports `commanding`.
restart:   each node killed and started again while the others run: the graph forms again.
drawer:    the same with the policy node (expert): it opens the twin's drawer through the
           stand-in (the stand-in's fingers stop on the handle, as real ones would).
halt:      the stand-in freezes, stops publishing, stops following: each time the controller's
           divergence monitor halts (ERROR log and /controller/status say why), nothing is
           commanded after that even when the robot recovers, and ~/enable true resumes.
replay:    sim-plan, real-execute: a drawer episode in sim (twin sim mode + controller, targets
           from the handle box) recorded with `twinloop bag record`, its command stream played
           with `twinloop bag play` to the stand-in, which ends in the recorded final joint
           state.
determinism: a live sim episode's bag replayed through the fusion, policy and controller
           cores (`twinloop replay`, no DDS): twice the same commands bit for bit, and its output
           bag replayed reproduces the commands recorded in it (case_determinism).
two_hosts: two network namespaces joined by a veth pair: stand-in + twin + controller on the
           "robot host", fusion + policy (or this script's targets) on the "compute host";
           discovery, camera images and clouds across the link, and the loop closes.
"""
import json
import math
import os
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np
import rclpy
from geometry_msgs.msg import PoseStamped
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState, PointCloud2
from std_msgs.msg import Bool, Float64, String
from std_srvs.srv import SetBool
from trajectory_msgs.msg import JointTrajectory
from twinloop_msgs.msg import ControllerStatus
from visualization_msgs.msg import MarkerArray

from peer import BIN, check, collect_lines, fail, keep_recent, spin_until
from robot.panda_fk import PandaFk

CASE = sys.argv[1] if len(sys.argv) > 1 else "loop"
ROOT = Path(__file__).resolve().parents[2]
TWIN_YAML = Path(os.environ.get("DEPLOY_LAUNCH_FILE", ROOT / "assets" / "launch" / "twin.yaml"))
STANDIN = ROOT / "tests" / "deploy" / "standin_robot.py"
ARM = [f"panda_joint{i}" for i in range(1, 8)]
READY = [0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4]
SENSOR = QoSProfile(depth=5, reliability=ReliabilityPolicy.BEST_EFFORT)
DEEP = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
FK = PandaFk()
# rclpy (Fast DDS) receiving 640x480 images needs the larger receive buffer (README).
os.environ.setdefault("FASTDDS_DEFAULT_PROFILES_FILE", str(ROOT / "tests" / "fastdds_profile.xml"))
# Lighter than a deployment: cameras at 5 Hz keep the 2-core CI machine from falling behind.
# The stand-in (Python) on the loaded 2-core CI machine trails fast moves by more than the 0.25 s
# a Panda needs at times (the process is starved): a wider divergence window for the tests.
TEST_ARGS = ["camera_hz:=5", "divergence_lag_s:=0.6"]


class Child:
    """A subprocess whose output lines are collected; `prefix` runs it elsewhere (nsenter)."""

    def __init__(self, name, argv, prefix=(), env=None):
        self.name, self.argv = name, [*prefix, *argv]
        self.p = subprocess.Popen(self.argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                  env=env, start_new_session=False)
        self.out, self.err = collect_lines(self.p)

    def lines(self):
        return self.out + self.err

    def wait_for(self, text, timeout=20.0):
        t0 = time.time()
        while time.time() - t0 < timeout:
            hit = next((l for l in self.lines() if text in l), None)
            if hit:
                return hit
            if self.p.poll() is not None:
                break
            time.sleep(0.05)
        fail_with_logs(f"`{text}` not seen from {self.name} in {timeout} s")

    def count(self, text):
        return sum(text in l for l in self.lines())

    def tail(self, n=int(os.environ.get("DEPLOY_TAIL", "15"))):
        return f"--- {self.name} ---\n" + "\n".join(self.lines()[-n:])

    def stop(self, timeout=8.0):
        if self.p.poll() is None:
            self.p.send_signal(signal.SIGINT)
            try:
                self.p.wait(timeout)
            except subprocess.TimeoutExpired:
                self.p.kill()
                self.p.wait()
        return self.p.returncode


CHILDREN = []


def status_text(m):
    """A ControllerStatus as one line: `state` or `state: reason`."""
    return f"{m.state}: {m.reason}" if m.reason else m.state


def start(name, argv, prefix=(), env=None):
    c = Child(name, argv, prefix, env)
    CHILDREN.append(c)
    return c


def stop_all():
    for c in reversed(CHILDREN):
        c.stop()


def logs():
    return "\n".join(c.tail() for c in CHILDREN)


def dump_logs(stacks=False):
    """Every line of every child into $DEPLOY_LOG_DIR/NAME.log, where set (for a post-mortem)."""
    if os.environ.get("DEPLOY_LOG_DIR"):
        for c in CHILDREN:
            if stacks and c.p.poll() is None and "twinloop" in " ".join(c.argv):
                r = subprocess.run(["gdb", "-p", str(c.p.pid), "-batch", "-ex", "thread apply all bt"],
                                   capture_output=True, text=True, timeout=120)
                (Path(os.environ["DEPLOY_LOG_DIR"]) / f"{c.name}.stacks").write_text(r.stdout + r.stderr)
            (Path(os.environ["DEPLOY_LOG_DIR"]) / f"{c.name}.log").write_text("\n".join(c.lines()) + "\n")


def fail_with_logs(msg):
    fail(f"{msg}\n{logs()}")


def launch_nodes(overrides):
    """{node: argv} for twin.yaml with `overrides` (NAME:=VALUE): the launcher's own resolution
    (`twinloop launch --print`)."""
    r = subprocess.run([BIN, "launch", str(TWIN_YAML), "--print", *overrides], capture_output=True, text=True, timeout=30)
    if r.returncode != 0:
        fail(f"twinloop launch {TWIN_YAML} --print failed:\n{r.stderr}")
    nodes = {}
    for line in r.stdout.splitlines():
        if " (" not in line or "): " not in line:
            continue
        name, rest = line.split(" (", 1)
        nodes[name.strip()] = shlex.split(rest.split("): ", 1)[1])
    check(nodes, f"`twinloop launch --print` listed no nodes:\n{r.stdout}\n{r.stderr}")
    return nodes


def standin(*extra, prefix=()):
    # A real arm's control loop is real-time; the Python stand-in must not be starved by the CI
    # machine's other load (a starved stand-in trails fast moves by tenths of a second and the
    # divergence monitor rightly halts): a higher priority where we may set one.
    boost = ["nice", "-n", "-10"] if os.geteuid() == 0 else []
    c = start("standin", [*boost, sys.executable, str(STANDIN), *extra], prefix)
    t0 = time.time()
    while not any("READY" in l for l in c.out):
        if time.time() - t0 > 20 or c.p.poll() is not None:
            fail_with_logs("the stand-in robot did not start")
        time.sleep(0.05)
    return c


class Checker(Node):
    """Watches the deployment's topics; publishes targets and faults; calls ~/enable."""

    def __init__(self):
        super().__init__("deploy_checker")
        self.msgs = {}

        def keep(topic, typ, qos, n=200):
            keep_recent(self, self.msgs, topic, typ, qos, n)

        keep("/joint_states", JointState, 10)
        keep("/twin/joint_states", JointState, 10)
        keep("/twin/tracking_error", JointState, 10, 2000)
        keep("/twin/real_state_stale", Bool, 10)
        keep("/twin/task_success", Bool, 10)
        keep("/twin/task_progress", Float64, 10)
        keep("/fusion/points", PointCloud2, SENSOR, 5)
        keep("/policy/target_pose", PoseStamped, 10)
        keep("/controller/status", ControllerStatus, LATCHED, 1000)
        keep("/standin/status", String, 10)
        keep("/twin/gaparts", MarkerArray, 10, 5)
        self.cmds = []  # arrival times of arm commands
        self.create_subscription(JointTrajectory, "/panda_arm_controller/joint_trajectory",
                                 lambda m: self.cmds.append((time.monotonic(), m)), DEEP)
        self.target_pub = self.create_publisher(PoseStamped, "/policy/target_pose", 10)
        self.grip_pub = self.create_publisher(Float64, "/policy/gripper_target", 10)
        self.fault_pub = self.create_publisher(String, "/standin/fault", 10)
        self.target = None  # (xyz, quat), or a function of time giving one
        self.create_timer(0.02, self.send_target)

    def send_target(self):
        if self.target is None:
            return
        xyz, quat = self.target(time.monotonic()) if callable(self.target) else self.target
        m = PoseStamped()
        m.header.frame_id = "panda_link0"
        m.header.stamp = self.get_clock().now().to_msg()
        m.pose.position.x, m.pose.position.y, m.pose.position.z = map(float, xyz)
        o = m.pose.orientation
        o.x, o.y, o.z, o.w = map(float, quat)
        self.target_pub.publish(m)

    def last(self, topic):
        lst = self.msgs[topic]
        return lst[-1][1] if lst else None

    def since(self, topic, t0):
        return [m for t, m in self.msgs[topic] if t >= t0]

    def graph(self, topic):
        """What this peer's DDS has discovered of `topic`'s writers, and what it has received."""
        pubs = [f"{p.node_name} ({p.qos_profile.reliability.name.lower()})" for p in self.get_publishers_info_by_topic(topic)]
        got = {t: len(v) for t, v in self.msgs.items() if v}
        return f"{topic} publishers seen here: {pubs or 'none'}; messages received so far: {got}; nodes: {self.get_node_names()}"

    def wait(self, topic, count=1, timeout=30.0):
        spin_until(self, lambda: len(self.msgs[topic]) >= count, timeout,
                   lambda: f"{count} message(s) on {topic}\n{self.graph(topic)}\n{logs()}")
        return self.last(topic)

    def fresh(self, topic, count=1, timeout=30.0):
        """Waits for `count` messages that arrive from now on."""
        t0 = time.monotonic()
        spin_until(self, lambda: len(self.since(topic, t0)) >= count, timeout,
                   lambda: f"{count} new message(s) on {topic}\n{self.graph(topic)}\n{logs()}")
        return self.last(topic)

    def spin_for(self, seconds):
        t0 = time.monotonic()
        while time.monotonic() - t0 < seconds:
            rclpy.spin_once(self, timeout_sec=0.01)

    def status(self):
        m = self.last("/controller/status")
        return status_text(m) if m else ""

    def standin_status(self):
        m = self.last("/standin/status")
        return json.loads(m.data) if m else {}

    def arm(self, topic="/joint_states"):
        js = self.last(topic)
        if js is None:
            return None
        d = dict(zip(js.name, js.position))
        return np.array([d[n] for n in ARM]) if all(n in d for n in ARM) else None

    def enable(self, on=True):
        cli = self.create_client(SetBool, "/controller/enable")
        check(cli.wait_for_service(timeout_sec=10), "/controller/enable not available")
        for _ in range(4):  # a reply sent before the reply path matched is lost: resend
            fut = cli.call_async(SetBool.Request(data=on))
            t = time.monotonic()
            while not fut.done() and time.monotonic() - t < 2.5:
                rclpy.spin_once(self, timeout_sec=0.02)
            if fut.done():
                return fut.result()
        fail_with_logs("no reply from /controller/enable")


def sweep(amplitude_rad, rate):
    """A moving target (a function of time): READY with joint 1 swinging, so commands keep coming."""
    def at(t):
        q = np.array(READY)
        q[0] += amplitude_rad * math.sin(rate * t)
        return FK.tcp_pose(q)
    return at


def near_ready(seed, spread=0.4):
    rng = np.random.default_rng(seed)
    return np.array(READY) + rng.uniform(-spread, spread, 7) * np.array([1, 0.5, 1, 0.5, 1, 0.5, 1])


def reach(peer, q_goal, tol_m=0.004, timeout=25.0):
    """Targets FK(q_goal) and waits until the robot's TCP (its /joint_states, our FK) is there."""
    want = FK.tcp_pose(q_goal)
    peer.target = want

    def err():
        q = peer.arm()
        return math.inf if q is None else math.dist(FK.tcp_pose(q)[0], want[0])

    spin_until(peer, lambda: err() < tol_m, timeout,
               f"the stand-in at {np.round(q_goal, 3).tolist()} (TCP error {err():.4f} m, controller `{peer.status()}`)\n{logs()}")
    return err()


def deployment(overrides, prefix_for=lambda name: (), standin_args=(), peer=None):
    """Starts the stand-in and twin.yaml's nodes, once. With `peer`, waits until the whole graph
    talks (the twin's mirror, the cloud, the controller's status, the twin following the robot);
    DEPLOY_GRAPH_TIMEOUT_S (default 30) bounds the wait (tests/deploy/bench_starts.sh counts the
    starts that form)."""
    nodes = launch_nodes(TEST_ARGS + overrides)
    check(set(nodes) >= {"twin", "fusion", "controller"}, f"twin.yaml nodes: {sorted(nodes)}")
    robot = standin(*standin_args, prefix=prefix_for("standin"))
    # The controller too: on a robot PC it runs with priority; starved here it can see a fresh
    # joint state as stale (its tick runs before its DDS thread delivers) and halt.
    boost = ["nice", "-n", "-10"] if os.geteuid() == 0 else []
    procs = {name: start(name, [*(boost if name == "controller" else []), *argv], prefix_for(name))
             for name, argv in nodes.items()}
    if peer is not None and not graph_ready(peer, timeout=float(os.environ.get("DEPLOY_GRAPH_TIMEOUT_S", "30"))):
        fail_with_logs(f"the deployment's graph did not form: {missing(peer)}")
    return robot, procs, nodes


def missing(peer):
    stale = peer.last("/twin/real_state_stale")
    want = {"/twin/joint_states": peer.msgs["/twin/joint_states"], "/fusion/points": peer.msgs["/fusion/points"],
            "/controller/status": peer.msgs["/controller/status"], "/joint_states": peer.msgs["/joint_states"]}
    gone = [t for t, v in want.items() if not v]
    if stale is None or stale.data:
        gone.append("/twin/real_state_stale false")
    return f"nothing yet from {gone}; {peer.graph('/twin/joint_states')}"


def graph_ready(peer, timeout):
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        stale = peer.last("/twin/real_state_stale")
        if all(peer.msgs[t] for t in ("/twin/joint_states", "/fusion/points", "/controller/status", "/joint_states")) \
                and stale is not None and stale.data is False:
            print(f"graph formed in {time.monotonic() - t0:.1f} s", flush=True)
            return True
        rclpy.spin_once(peer, timeout_sec=0.05)
    return False


def case_loop(peer):
    robot, procs, nodes = deployment(["with_policy:=false"], peer=peer)
    twin_cmd = " ".join(nodes["twin"])
    for want in ("mode:=twin", "/robot/joint_states:=/joint_states", "/joint_states:=/twin/joint_states"):
        check(want in twin_cmd, f"twin command lacks `{want}`: {twin_cmd}")
    peer.wait("/twin/joint_states", timeout=60)
    peer.wait("/joint_states")
    spin_until(peer, lambda: peer.status() == "idle: no target received yet", 30, f"the controller idle ({peer.status()})")
    # Only the robot publishes /joint_states; the twin's mirror is on its own topic.
    # (A publisher's node name arrives by discovery a little after the publisher itself.)
    names = lambda: [p.node_name for p in peer.get_publishers_info_by_topic("/joint_states")]  # noqa: E731
    spin_until(peer, lambda: "_NODE_NAME_UNKNOWN_" not in names(), 10, f"/joint_states publishers' node names: {names()}")
    check(names() == ["standin_robot"], f"/joint_states publishers: {names()}")
    stale = lambda: peer.last("/twin/real_state_stale")  # noqa: E731
    spin_until(peer, lambda: stale() is not None and stale().data is False, 10,
               f"the twin's /twin/real_state_stale false (last {stale()})\n{logs()}")
    n0 = peer.standin_status().get("commands", 0)
    errs, lags = [], []
    for k in range(3):
        q = near_ready(20 + k)
        t0 = time.monotonic()
        errs.append(reach(peer, q))
        lags += [max(map(abs, m.position)) for m in peer.since("/twin/tracking_error", t0)]
        peer.spin_for(0.5)
        # The twin mirrors the robot: its arm is where the robot says it is.
        mirror = peer.arm("/twin/joint_states")
        real = peer.arm()
        check(mirror is not None and np.abs(mirror - real).max() < 0.01,
              f"twin mirror off the robot by {np.abs(mirror - real).max():.4f} rad")
        at_rest = max(map(abs, peer.last("/twin/tracking_error").position))
        check(at_rest < 0.02, f"tracking error at rest {at_rest:.4f} rad")
    n = peer.standin_status().get("commands", 0)
    check(n - n0 > 100, f"the stand-in received {n - n0} commands")
    check(peer.status() == "commanding", f"controller status `{peer.status()}`")
    clouds = peer.wait("/fusion/points", count=3, timeout=30)
    check(clouds.width * clouds.height == 4096, f"cloud of {clouds.width}x{clouds.height} points")
    check(not procs["controller"].count("halted"), "the divergence monitor halted a following robot:\n" + procs["controller"].tail())
    print(f"loop: 3 targets reached by the stand-in (TCP error <= {max(errs) * 1000:.2f} mm by its own /joint_states), "
          f"{n - n0} commands received, twin tracking error while moving up to {max(lags):.3f} rad, at rest < 0.02; "
          f"{len(peer.msgs['/fusion/points'])} clouds of 4096 points", flush=True)


def case_restart(peer):
    """Each node in turn killed (SIGKILL, no goodbye) and started again while the others run,
    RESTART_ROUNDS times (default 1): the graph forms again with the new participant (fresh
    commands reach the robot, the twin mirrors it, fusion publishes clouds); prints the time from
    the new instance's start to that, per node."""
    robot, procs, nodes = deployment(["with_policy:=false"], peer=peer)
    peer.target = sweep(0.2, 0.5)
    spin_until(peer, lambda: peer.status() == "commanding", 30, f"the controller commanding ({peer.status()})")
    rounds = int(os.environ.get("RESTART_ROUNDS", "1"))
    times = {name: [] for name in ("twin", "fusion", "controller", "standin")}
    for _ in range(rounds):
        for name in times:
            old = robot if name == "standin" else procs[name]
            old.p.kill()
            old.p.wait()
            CHILDREN.remove(old)
            # What the killed node sent before it died is taken first, so "fresh" means its new
            # instance (the time counts from the start of that).
            peer.spin_for(0.3)
            t0 = time.monotonic()
            if name == "standin":
                robot = standin()  # from its READY: the robot driver's start is not ours to count
                t0 = time.monotonic()
            else:
                boost = ["nice", "-n", "-10"] if name == "controller" and os.geteuid() == 0 else []
                procs[name] = start(name, [*boost, *nodes[name]])

            def formed():
                fresh = all(peer.since(t, t0) for t in ("/joint_states", "/twin/joint_states", "/fusion/points"))
                return fresh and any(t >= t0 for t, _ in peer.cmds[-5:])
            # A robot that went silent halts the controller, as it must: the operator re-enables.
            deadline = time.monotonic() + 30
            while not formed() and time.monotonic() < deadline:
                if name == "standin" and peer.since("/joint_states", t0) and peer.status().startswith("halted"):
                    peer.enable(True)
                rclpy.spin_once(peer, timeout_sec=0.02)
            check(formed(), f"the graph did not form again after {name} restarted: {missing(peer)}\n{logs()}")
            times[name].append(time.monotonic() - t0)
    peer.target = None
    summary = ", ".join(f"{n} median {np.median(v):.2f} s max {max(v):.2f} s" for n, v in times.items())
    print(f"restart: each node killed and started again {rounds} time(s), graph formed again after: {summary}", flush=True)


def case_halt(peer):
    robot, procs, _ = deployment(["with_policy:=false"], peer=peer)
    ctl = procs["controller"]
    peer.wait("/twin/joint_states", timeout=60)
    reach(peer, np.array(READY))
    base = np.array(READY)

    def sweep(t):  # joints 1 and 4 back and forth, up to about 0.7 rad/s
        q = base.copy()
        q[0] += 0.5 * math.sin(1.4 * t)
        q[3] += 0.25 * math.sin(1.1 * t)
        return FK.tcp_pose(q)

    peer.target = sweep
    for fault, words in (("freeze", ("frozen", "stopped following")), ("stop_publishing", ("stale",)),
                         ("stop_following", ("stopped following",))):
        peer.spin_for(1.5)
        check(peer.status() == "commanding", f"before {fault}: controller status `{peer.status()}`")
        n_err = ctl.count("[ERROR]")
        t_fault = time.monotonic()
        peer.fault_pub.publish(String(data=fault))
        spin_until(peer, lambda: peer.status().startswith("halted:"), 5, f"a halt after `{fault}` (status `{peer.status()}`)\n{logs()}")
        t_halt = next(t for t, m in peer.msgs["/controller/status"] if m.state == "halted" and t >= t_fault)
        text = peer.status()
        check(any(w in text for w in words), f"{fault}: halt says `{text}`")
        check("/enable" in text, f"the halt does not say how to resume: `{text}`")
        spin_until(peer, lambda: ctl.count("[ERROR]") > n_err, 5, f"an ERROR log line after {fault}")
        line = [l for l in ctl.lines() if "[ERROR]" in l][-1]
        check(line.startswith("[ERROR]") and "halted: " in line and any(w in line for w in words), f"{fault}: ERROR line `{line}`")
        # Nothing is commanded after the halt, also once the robot is fine again.
        peer.spin_for(1.0)
        peer.fault_pub.publish(String(data="none"))
        peer.spin_for(1.0)
        # By the controller's own clock: the ERROR line's time against each command's header
        # stamp (arrival times here are no use on a loaded machine: a backlog of commands sent
        # before the halt can be taken after the status that says it).
        t_err = float(line.split("] [", 1)[1].split("]", 1)[0])
        late = [m for _, m in peer.cmds if m.header.stamp.sec + m.header.stamp.nanosec * 1e-9 > t_err + 1e-3]
        check(not late, f"{fault}: {len(late)} commands after the halt")
        check(peer.status().startswith("halted:"), f"{fault}: the halt did not last (`{peer.status()}`)")
        n_cleared = ctl.count("divergence halt cleared")
        r = peer.enable(True)
        # A lost reply makes enable() resend: the second request finds the halt already cleared
        # and says only "commanding enabled"; the controller's log has the clearing either way.
        check(r.success and ("halt cleared" in r.message or "commanding enabled" in r.message), f"enable reply {r}")
        spin_until(peer, lambda: ctl.count("divergence halt cleared") > n_cleared, 5,
                   f"`divergence halt cleared` in the controller's log after ~/enable true\n{logs()}")
        n = len(peer.cmds)
        spin_until(peer, lambda: len(peer.cmds) > n + 20, 10, f"commands after re-enabling ({peer.status()})\n{logs()}")
        print(f"{fault}: halted {t_halt - t_fault:.2f} s after the fault, nothing commanded for 2 s after, "
              f"resumed on ~/enable: {line.split(']: ', 1)[-1]}", flush=True)


def drawer_episode(peer, what):
    """Opens the twin's drawer with targets from its handle box (pre-grasp in front, grasp,
    close, pull 0.25 m along the drawer axis, as tests/interop/scenario_twin.py does), through
    whatever robot answers on /joint_states; returns the final progress."""
    from scenario_twin import corners, mat_to_quat, quat_to_mat
    ma = peer.wait("/twin/gaparts", timeout=30)
    handles = [m for m in ma.markers if m.ns == "handle"]
    check(handles, f"no handle box in /twin/gaparts: {[m.ns for m in ma.markers]}")
    c = corners(handles[0])
    centre = np.mean(c, axis=0)
    bx, by, bz = [(c[b] - c[0]) / np.linalg.norm(c[b] - c[0]) for b in (1, 2, 4)]
    R_now = quat_to_mat(*FK.tcp_pose(peer.arm())[1])
    cands = [np.column_stack([-by, bz, -bx]), np.column_stack([by, -bz, -bx])]
    R = min(cands, key=lambda m: np.arccos(np.clip((np.trace(R_now.T @ m) - 1) / 2, -1, 1)))
    quat = mat_to_quat(R)

    def tcp_err(pos):
        return np.linalg.norm(np.array(FK.tcp_pose(peer.arm())[0]) - pos)

    def go(pos, tol, timeout, label):
        peer.target = (pos, quat)
        spin_until(peer, lambda: tcp_err(pos) < tol, timeout,
                   f"{what}: TCP at {label} (error {tcp_err(pos):.3f} m)\n{logs()}")

    peer.grip_pub.publish(Float64(data=0.08))
    go(centre + 0.10 * bx, 0.01, 40, "pre-grasp")
    go(centre + 0.06 * bx, 0.01, 20, "pre-grasp 6 cm")
    go(centre, 0.008, 20, "grasp")
    peer.spin_for(0.5)
    for _ in range(3):
        peer.grip_pub.publish(Float64(data=0.0))
        peer.spin_for(0.5)
    peer.spin_for(1.0)
    for k in range(1, 51):  # pull 0.25 m along the drawer axis at 5 cm/s
        peer.target = (centre + bx * (0.25 * k / 50), quat)
        peer.spin_for(0.1)
        if peer.last("/twin/task_success") is not None and peer.last("/twin/task_success").data:
            break
    spin_until(peer, lambda: peer.last("/twin/task_success").data, 10,
               f"{what}: /twin/task_success (progress {peer.last('/twin/task_progress').data:.3f} m)\n{logs()}")
    peer.spin_for(0.5)
    return peer.last("/twin/task_progress").data


def case_drawer(peer):
    """The expert policy (or, without the policy node, this script's handle-box targets) opens
    the twin's drawer while the stand-in is the robot."""
    from scenario_twin import corners
    use_policy = has_policy_node()
    nodes = launch_nodes(TEST_ARGS + [f"with_policy:={str(use_policy).lower()}", "split:=train", "object_index:=1"])
    twin = start("twin", nodes.pop("twin"))
    ma = peer.wait("/twin/gaparts", timeout=60)
    handle = next((m for m in ma.markers if m.ns == "handle"), None)
    check(handle is not None, "no handle box on /twin/gaparts")
    c = corners(handle)
    width = float(np.linalg.norm(c[4] - c[0]))
    # The real fingers stop on the handle: the stand-in's stop 2 mm inside its width, so the
    # mirrored fingers press on it.
    robot = standin("--grasp-width-m", f"{max(width - 0.002, 0.0):.4f}")
    procs = {name: start(name, argv) for name, argv in nodes.items()}
    peer.wait("/joint_states")
    t0 = time.monotonic()
    if use_policy:
        peer.wait("/policy/target_pose", timeout=60)
        spin_until(peer, lambda: peer.last("/twin/task_success") is not None and peer.last("/twin/task_success").data, 120,
                   f"/twin/task_success with the expert (progress {peer.last('/twin/task_progress').data:.3f} m, "
                   f"controller `{peer.status()}`)\n{logs()}")
        progress = peer.last("/twin/task_progress").data
    else:
        progress = drawer_episode(peer, "twin")
    st = peer.standin_status()
    check(not procs["controller"].count("halted"), "the divergence monitor halted:\n" + procs["controller"].tail())
    print(f"drawer: {'the expert policy' if use_policy else 'handle-box targets'} opened the twin's drawer {progress:.3f} m "
          f"in {time.monotonic() - t0:.1f} s through the stand-in ({st.get('commands')} commands, fingers stopped at "
          f"{st.get('width', 0.0):.4f} m on a {width:.4f} m handle)", flush=True)


def bag_messages(path, topic):
    """(log time s, message) of one topic of an MCAP bag, decoded by mcap_ros2."""
    from mcap_ros2.reader import read_ros2_messages
    return [(m.log_time_ns * 1e-9, m.ros_msg) for m in read_ros2_messages(str(path), topics=[topic])]


def case_replay(peer):
    tmp = Path(tempfile.mkdtemp(prefix="deploy_replay_"))
    bag = tmp / "sim_episode.mcap"
    # Plan in sim: the twin's physics executes the controller's commands.
    # The grasp assist as in twin.yaml: without it the fingers can slip off the handle mid-pull.
    twin = start("twin", [BIN, "twin", "--ros-args", "-p", "camera_hz:=0.0", "-p", "object_index:=1", "-p", "seed:=0",
                          "-p", "world.grasp_assist:=true"])
    twin.wait_for("twin (", timeout=60)
    ctl = start("controller", [BIN, "controller"])
    rec = start("recorder", [BIN, "bag", "record", "-o", str(bag), "/panda_arm_controller/joint_trajectory",
                             "/controller/gripper_goal", "/joint_states"])
    for t in ("/panda_arm_controller/joint_trajectory", "/controller/gripper_goal", "/joint_states"):
        rec.wait_for(f"Subscribed to topic '{t}'", timeout=30)
    peer.wait("/joint_states", count=5)
    progress = drawer_episode(peer, "sim")
    peer.target = None
    peer.spin_for(1.0)  # the controller holds, then goes quiet
    for c in (rec, ctl, twin):
        c.stop()
    CHILDREN.clear()
    arm_cmds = bag_messages(bag, "/panda_arm_controller/joint_trajectory")
    grips = bag_messages(bag, "/controller/gripper_goal")  # franka_gripper goals, as sent
    states = bag_messages(bag, "/joint_states")
    check(len(arm_cmds) > 500 and grips and len(states) > 100,
          f"bag holds {len(arm_cmds)} arm commands, {len(grips)} gripper commands, {len(states)} joint states")
    first = dict(zip(states[0][1].name, states[0][1].position))
    final = dict(zip(states[-1][1].name, states[-1][1].position))
    q0 = [first[n] for n in ARM]
    q_final = np.array([final[n] for n in ARM])
    width0 = first["panda_finger_joint1"] + first["panda_finger_joint2"]
    # Execute on the "real" robot: the stand-in starts where the sim episode started.
    robot = standin("--initial", *map(str, q0), "--initial-width-m", str(width0), "--bias-rad", "0.001")
    peer.fresh("/joint_states", 5)
    # Arm commands only: gripper goals are actions, which a bag holds as the record of what was sent.
    play = start("player", [BIN, "bag", "play", str(bag), "--topics", "/panda_arm_controller/joint_trajectory",
                            "--wait-for-subscribers", "--read-ahead", "--restamp"])
    play.wait_for("Played ", timeout=(arm_cmds[-1][0] - arm_cmds[0][0]) * 2 + 30)
    peer.spin_for(1.5)
    q_real = peer.arm()
    err = np.abs(q_real - q_final)
    st = peer.standin_status()
    check(err.max() < 0.02, f"stand-in ended {err.max():.4f} rad from the recorded final state: {np.round(q_real, 4).tolist()} vs "
          f"{np.round(q_final, 4).tolist()} ({st.get('commands')} of {len(arm_cmds)} commands received)")
    # Under heavy load the player's reliable writer can overwrite samples the (slow) stand-in has
    # not taken yet; the final state is the criterion, the count only a sanity check.
    check(st.get("commands", 0) >= len(arm_cmds) // 2, f"the stand-in received {st.get('commands')} of {len(arm_cmds)} commands")
    print(f"replay: sim episode opened the drawer {progress:.3f} m; {len(arm_cmds)} arm and {len(grips)} gripper commands "
          f"recorded over {arm_cmds[-1][0] - arm_cmds[0][0]:.1f} s and played to the stand-in, which ended "
          f"{err.max():.4f} rad (worst joint) from the recorded final joint state ({st.get('commands')} of "
          f"{len(arm_cmds)} commands received)", flush=True)


CAMERA_TOPICS = [f"/camera_{c}/{t}" for c in ("top", "left", "right")
                 for t in ("color/image_raw", "color/camera_info", "aligned_depth_to_color/image_raw")]
REPLAY_PRODUCED = ["/fusion/points", "/policy/target_pose", "/policy/gripper_target",
                   "/panda_arm_controller/joint_trajectory", "/controller/gripper_goal"]


def replay(bag, out, *extra):
    """`twinloop replay BAG -o OUT` (no DDS): {topic: (count, digest)} of what it produced, and
    its output."""
    r = subprocess.run([BIN, "replay", str(bag), "-o", str(out), *extra], capture_output=True, text=True, timeout=120)
    check(r.returncode == 0, f"twinloop replay {bag.name} {' '.join(extra)} failed ({r.returncode}):\n{r.stdout}\n{r.stderr}")
    produced = {}
    for line in r.stdout.splitlines():
        if line.startswith("produced "):
            topic, rest = line[len("produced "):].split(": ", 1)
            produced[topic] = (int(rest.split()[0]), rest.rsplit(" ", 1)[1])
    check(set(produced) == set(REPLAY_PRODUCED), f"replay output lacks topics:\n{r.stdout}")
    return produced, r.stdout


def case_determinism(peer):
    """4a: a live sim episode (twin cameras at 160x120, fusion with the self-filter, expert
    policy, controller) recorded with `twinloop bag record`; `twinloop replay` runs its cameras,
    joint states and part topics through the fusion, policy and controller cores on bag time:
    twice from the live bag (the same commands bit for bit), and once from its own output bag
    with --expect-recorded (the commands recorded there are reproduced byte for byte). Against
    the live recording: every live cloud the replay fused at the same stamp is the live one byte
    for byte (the self-filter poses the arm by stamp, so the cloud depends on the messages
    alone), every live target (the policy steps as `/policy/inputs` says the live one did) and
    every live arm command (the controller ticks as `/controller/inputs` says the live one did)."""
    tmp = Path(tempfile.mkdtemp(prefix="deploy_determinism_"))
    live = tmp / "live.mcap"
    twin = start("twin", [BIN, "twin", "--ros-args", "-p", "camera_hz:=5.0", "-p", "camera_width_px:=160",
                          "-p", "camera_height_px:=120", "-p", "split:=train", "-p", "object_index:=1"])
    twin.wait_for("twin (", timeout=60)
    topics = ["/tf", "/tf_static", "/joint_states", "/twin/task", "/twin/gaparts", "/twin/object_joint_states",
              "/twin/point_indicator", "/controller/inputs", "/policy/inputs", "/policy/info", *CAMERA_TOPICS, *REPLAY_PRODUCED]
    rec = start("recorder", [BIN, "bag", "record", "-o", str(live), *topics])
    for t in ["/joint_states", "/twin/task", "/twin/gaparts", *CAMERA_TOPICS]:
        rec.wait_for(f"Subscribed to topic '{t}'", timeout=40)
    start("fusion", [BIN, "fusion", "--ros-args", "-p", "self_filter:=true"])
    # The controller's record of every tick is in the bag from before the first target on.
    start("controller", [BIN, "controller"])
    rec.wait_for("Subscribed to topic '/controller/inputs'", timeout=40)
    start("policy", [BIN, "policy"])
    # The policy's record of what each step read is transient local: all of it from the first
    # step on, even when the recorder subscribes after that step.
    rec.wait_for("Subscribed to topic '/policy/inputs'", timeout=40)
    peer.wait("/policy/target_pose", timeout=60)
    n0 = len(peer.cmds)
    # Enough of both to mean something; a loaded machine steps the policy less often per second.
    spin_until(peer, lambda: len(peer.cmds) > n0 + 400 and len(peer.msgs["/policy/target_pose"]) >= 120, 90,
               lambda: f"live commands and targets ({len(peer.cmds) - n0}, {len(peer.msgs['/policy/target_pose'])}; "
                       f"{peer.status()})\n{logs()}")
    for c in reversed(CHILDREN):
        c.stop()
    CHILDREN.clear()
    size_mb = live.stat().st_size / 1e6
    a, out_a = replay(live, tmp / "a.mcap")
    b, _ = replay(live, tmp / "b.mcap")
    check(a == b, f"two replays of the same bag differ:\n{a}\n{b}")
    n_arm = a["/panda_arm_controller/joint_trajectory"][0]
    check(n_arm > 300 and a["/fusion/points"][0] >= 10 and a["/policy/target_pose"][0] > 100,
          f"replay produced too little:\n{out_a}")
    # No --policy: the replay loads the package the bag's /policy/info names, and says so.
    check("from policies/expert, the one the bag's /policy/info says ran" in out_a,
          f"replay did not run the recorded policy:\n{out_a}")
    c, out_c = replay(tmp / "a.mcap", tmp / "c.mcap", "--expect-recorded")
    check(c == a, f"the replay of the output bag differs from the first:\n{a}\n{c}")
    clouds = live_pairs(out_a, "/fusion/points")
    targets = live_pairs(out_a, "/policy/target_pose")
    arm = live_pairs(out_a, "/panda_arm_controller/joint_trajectory")
    check(clouds[1] >= 5 and clouds[2] == clouds[1],
          f"live clouds (recorded, at a replayed stamp, identical) {clouds}:\n{out_a}")
    # The policy steps where the live one did, on the inputs its /policy/inputs says it read
    # (which of the twin's part messages had arrived when the live step ran varies with load).
    check(targets[1] >= 50 and targets[2] == targets[1],
          f"live targets (recorded, at a replayed stamp, identical) {targets}:\n{out_a}")
    # The controller ticks where the live one did, on the inputs its /controller/inputs says it took.
    check(arm[1] >= 300 and arm[2] == arm[1],
          f"live arm commands (recorded, at a replayed tick, identical) {arm}:\n{out_a}")
    summary = next(line for line in out_a.splitlines() if line.startswith("replay: "))
    print(f"determinism: live bag {size_mb:.1f} MB ({summary}); two replays: identical digests "
          f"({n_arm} arm commands, {a['/fusion/points'][0]} clouds, {a['/policy/target_pose'][0]} targets); "
          f"replaying the output bag reproduced its recorded commands byte for byte; vs the live recording: "
          f"clouds {clouds[2]}/{clouds[1]} identical at the same stamp ({clouds[0]} live), targets "
          f"{targets[2]}/{targets[1]} ({targets[0]} live), arm commands {arm[2]}/{arm[1]} ({arm[0]} live); "
          f"{out_of_order_steps(live)} live steps read part messages other than the newest the recorder had "
          f"logged before their joint state (what a replay in bag order would have read)", flush=True)
    shutil.rmtree(tmp, ignore_errors=True)


def out_of_order_steps(bag):
    """'N of M': live policy steps (/policy/inputs) whose object joint state and GAPart stamps
    are not the newest ones at or before the step that the bag logged before its joint state."""
    from mcap_ros2.reader import read_ros2_messages
    ns = lambda t: t.sec * 10**9 + t.nanosec
    newest = {"oj": [], "gp": []}
    in_bag_order, steps = {}, []
    topics = ["/joint_states", "/twin/object_joint_states", "/twin/gaparts", "/policy/inputs"]
    for m in read_ros2_messages(str(bag), topics=topics):
        t, r = m.channel.topic, m.ros_msg
        if t == "/policy/inputs":
            first = lambda v: ns(v[0]) if len(v) else None
            steps.append({"t": ns(r.stamp), "oj": first(r.object_joint_state), "gp": first(r.gaparts)})
        elif t == "/twin/gaparts":
            if r.markers:
                newest["gp"].append(ns(r.markers[0].header.stamp))
        elif t == "/twin/object_joint_states":
            newest["oj"].append(ns(r.header.stamp))
        else:
            s = ns(r.header.stamp)
            in_bag_order[s] = tuple(max((x for x in newest[k] if x <= s), default=None) for k in ("oj", "gp"))
    n = sum(1 for st in steps if in_bag_order.get(st["t"]) != (st.get("oj"), st.get("gp")))
    return f"{n} of {len(steps)}"


def live_pairs(out, topic):
    """(live messages, paired with a replayed one by stamp, identical) from replay's report."""
    for line in out.splitlines():
        if line.startswith(f"recorded {topic}: ") and "identical to the produced ones" in line:
            n = int(line.split(": ", 1)[1].split()[0])
            return (n, n, n)
        if line.startswith(f"recorded {topic} by stamp: "):
            w = line.split(": ", 1)[1].replace(",", "").split()
            return (int(w[0]), int(w[2]), int(w[7]))
    return (0, 0, 0)


def has_policy_node():
    return subprocess.run([BIN, "policy", "--help"], capture_output=True, timeout=30).returncode == 0


class HostPair:
    """Two network namespaces joined by a veth pair (10.231.0.1 robot, .2 compute, /30, no
    route anywhere else), each held open by a sleeping process; commands enter one by nsenter."""

    def __init__(self):
        self.holders = [subprocess.Popen(["unshare", "--net", "--", "sleep", "3600"]) for _ in range(2)]
        time.sleep(0.3)
        tag = str(os.getpid() % 100000)
        devs = [f"vr{tag}", f"vc{tag}"]
        self.run_ip("link", "add", devs[0], "type", "veth", "peer", "name", devs[1])
        for h, dev, addr in zip(self.holders, devs, ("10.231.0.1/30", "10.231.0.2/30")):
            self.run_ip("link", "set", dev, "netns", str(h.pid))
            for cmd in (["link", "set", "lo", "up"], ["addr", "add", addr, "dev", dev], ["link", "set", dev, "up"],
                        ["route", "add", "224.0.0.0/4", "dev", dev]):
                self.run_ip(*cmd, prefix=self.enter(h))

    @staticmethod
    def enter(holder):
        return ["nsenter", f"--net=/proc/{holder.pid}/ns/net", "--"]

    @staticmethod
    def run_ip(*args, prefix=()):
        r = subprocess.run([*prefix, "ip", *args], capture_output=True, text=True)
        check(r.returncode == 0, f"ip {' '.join(args)}: {r.stderr}")

    @property
    def robot(self):
        return self.enter(self.holders[0])

    @property
    def compute(self):
        return self.enter(self.holders[1])

    def close(self):
        for h in self.holders:
            h.kill()
            h.wait()


def has_launch():
    r = subprocess.run([BIN, "launch", "--help"], capture_output=True, text=True, timeout=30)
    return r.returncode == 0


def case_two_hosts(_peer):
    """Each host runs its half of twin.yaml the way a user would (`twinloop launch` with the
    host arguments; without the launch subcommand, the commands it would run)."""
    pair = HostPair()
    try:
        use_policy = has_policy_node()
        halves = {"robot": (pair.robot, ["compute_host:=false", "with_policy:=false"]),
                  "compute": (pair.compute, ["robot_host:=false", f"with_policy:={str(use_policy).lower()}"])}
        me = [sys.executable, os.path.abspath(__file__)]
        standin(prefix=pair.robot)
        for host, (prefix, args) in halves.items():
            nodes = launch_nodes(TEST_ARGS + args)
            want = {"robot": {"twin", "controller"}, "compute": {"fusion", "policy"} if use_policy else {"fusion"}}[host]
            check(set(nodes) == want, f"{host} host half of twin.yaml: {sorted(nodes)}")
            if has_launch():
                start(f"launch_{host}", [BIN, "launch", str(TWIN_YAML), *TEST_ARGS, *args], prefix)
            else:
                for name, argv in nodes.items():
                    start(name, argv, prefix)
        compute = start("compute_probe", [*me, "two_hosts_compute", str(not use_policy)], pair.compute)
        robot_checker = start("robot_checker", [*me, "two_hosts_robot", str(use_policy)], pair.robot)
        robot_checker.p.wait(timeout=150)
        compute.stop()
        out = "\n".join(robot_checker.lines())
        probe = next((l for l in compute.lines() if l.startswith("IMAGES")), "")
        if robot_checker.p.returncode != 0 or "LOOP CLOSED" not in out:
            fail_with_logs(f"robot-host checker failed ({robot_checker.p.returncode})")
        n_img = int(probe.split()[1]) if probe else 0
        check(n_img >= 3, f"the compute host saw {n_img} camera images from the robot host\n{compute.tail()}")
        print(next(l for l in robot_checker.lines() if "LOOP CLOSED" in l), flush=True)
        if os.environ.get("DEPLOY_LOGS"):  # every process's output, also on success
            print("\n".join(c.tail(400) for c in CHILDREN), flush=True)
        print(f"two_hosts: {probe.split(' ', 1)[1]} on the compute host; targets from "
              f"{'the policy node' if use_policy else 'this script'}; nodes started by "
              f"{'twinloop launch' if has_launch() else 'this script'}", flush=True)
        codes = {c.name: c.stop(timeout=15) for c in reversed(CHILDREN)}
        CHILDREN.clear()
        check(all(c == 0 for c in codes.values()), f"exit codes {codes}")
    finally:
        stop_all()
        pair.close()


def two_hosts_robot(use_policy):
    """Robot host: the compute host's nodes are discovered, its clouds and targets arrive here,
    the controller commands the stand-in from them."""
    rclpy.init()
    peer = Checker()
    spin_until(peer, lambda: "fusion" in peer.get_node_names(), 40, f"the fusion node across the link: {peer.get_node_names()}")
    if use_policy:
        spin_until(peer, lambda: "policy" in peer.get_node_names(), 20, f"the policy node across the link: {peer.get_node_names()}")
    cloud = peer.wait("/fusion/points", count=3, timeout=60)
    check(cloud.width * cloud.height == 4096, f"cloud of {cloud.width}x{cloud.height}")
    peer.wait("/policy/target_pose", count=10, timeout=60)
    n0, c0 = peer.standin_status().get("commands", 0), len(peer.cmds)
    t0 = time.monotonic()
    spin_until(peer, lambda: len(peer.cmds) > c0 + 50 and peer.standin_status().get("commands", 0) > n0 + 50, 30,
               f"trajectories from the targets (controller `{peer.status()}`)")
    peer.wait("/joint_states", timeout=20)
    spin_until(peer, lambda: peer.arm() is not None, 20, "the stand-in's /joint_states on the robot host")
    q_start = peer.arm()
    peer.spin_for(2.0)
    moved = float(np.abs(peer.arm() - q_start).max())
    print(f"LOOP CLOSED: {len(peer.msgs['/fusion/points'])} clouds and {len(peer.since('/policy/target_pose', t0))} targets "
          f"from the compute host, {len(peer.cmds) - c0} trajectories to the stand-in (moved {moved:.3f} rad in 2 s), "
          f"controller `{peer.status()}` (states since the first target: "
          f"{sorted({m.state for m in peer.since('/controller/status', t0)})})", flush=True)
    peer.destroy_node()
    rclpy.shutdown()


def two_hosts_compute(send_targets):
    """Compute host: counts the robot host's camera images; plays the policy when asked."""
    from sensor_msgs.msg import Image
    rclpy.init()
    peer = Checker()
    imgs = []
    peer.create_subscription(Image, "/camera_top/color/image_raw",
                             lambda m: imgs.append((m.width, m.height, len(m.data))), SENSOR)
    if send_targets:
        peer.target = sweep(0.3, 0.8)
    stop = []
    signal.signal(signal.SIGINT, lambda *_: stop.append(1))
    while not stop:
        rclpy.spin_once(peer, timeout_sec=0.05)
    ok = [i for i in imgs if i == (640, 480, 640 * 480 * 3)]
    print(f"IMAGES {len(ok)} 640x480 rgb8 images of /camera_top/color/image_raw ({len(imgs)} in all)", flush=True)


def main():
    if CASE == "two_hosts_robot":
        return two_hosts_robot(sys.argv[2] == "True")
    if CASE == "two_hosts_compute":
        return two_hosts_compute(sys.argv[2] == "True")
    rclpy.init()
    peer = Checker()
    try:
        {"loop": case_loop, "restart": case_restart, "halt": case_halt, "replay": case_replay, "two_hosts": case_two_hosts, "drawer": case_drawer,
         "determinism": case_determinism}[CASE](peer)
    except BaseException:  # a failed check, or a bug in this script: never leave children behind
        print(logs(), flush=True)
        dump_logs(stacks=True)
        stop_all()
        dump_logs()
        raise
    codes = {c.name: c.stop() for c in reversed(CHILDREN)}
    dump_logs()
    check(all(c == 0 for c in codes.values()), f"exit codes {codes}\n{logs()}")
    print(f"OK deploy {CASE}", flush=True)


if __name__ == "__main__":
    main()
