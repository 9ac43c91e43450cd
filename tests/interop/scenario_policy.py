"""`twinloop policy` through DDS, checked by rclpy.

    scenario_policy.py CASE     CASE: onnx | nonfinite | replay | expert

onnx:      the PointNet fixture (tests/policy/fixtures/pointnet): rclpy publishes a 4096-point
           cloud at 30 Hz, joint states at 100 Hz and a latched indicator; targets appear on
           /policy/target_pose (panda_link0, stamped with the cloud stamps, ~30 Hz) and
           /policy/gripper_target, step timing on /policy/latency. Stopping the cloud, then
           the joint states, stops the targets with a log line saying why; NaN clouds, joint
           states and indicators and malformed clouds are rejected without a crash; a new
           /clicked_point resets the episode; ~/reset answers.
nonfinite: a package whose model is `action = log(state)` (written here with the onnx helper
           API): finite while every normalised joint is positive, NaN when one is negative.
           NaN outputs are dropped with an error line, and publishing resumes after.
replay:    use_sim_time: the same stamped sequence of /clock, joint states and clouds sent
           twice (a policy restart between; a warm-up on earlier stamps first, until targets
           flow) gives bit-identical targets for the clouds both runs answered.
expert:    `twinloop twin` (camera_hz 0, publish_clock) + `twinloop controller` + `twinloop
           policy` (expert), both on sim time, open train #1's drawer; success on
           /twin/task_success.
"""
import math
import os
import sys
import tempfile
import time

import numpy as np
import rclpy
from geometry_msgs.msg import PointStamped, PoseStamped
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState, PointCloud2, PointField
from std_msgs.msg import Bool, Float64, String
from std_srvs.srv import Trigger

from peer import Proc, check, fail, fields, spin_until
from twinloop_msgs.msg import PolicyInfo, PolicyStepTiming
from robot.panda_fk import PandaFk

CASE = sys.argv[1] if len(sys.argv) > 1 else "onnx"
ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
FIXTURE = os.path.join(ROOT, "tests", "policy", "fixtures", "pointnet")
FRANKA = [f"panda_joint{i}" for i in range(1, 8)] + ["panda_finger_joint1", "panda_finger_joint2"]
READY = [0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4]
LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
SENSOR = QoSProfile(depth=5, reliability=ReliabilityPolicy.BEST_EFFORT)
FK = PandaFk()


def stamp_ns(h):
    return h.stamp.sec * 1_000_000_000 + h.stamp.nanosec


def set_stamp(h, ns):
    h.stamp.sec, h.stamp.nanosec = ns // 1_000_000_000, ns % 1_000_000_000


def cloud_msg(ns, n=4096, seed=0, xyz=None):
    rng = np.random.default_rng(seed)
    if xyz is None:
        xyz = rng.uniform([0.4, -0.3, 0.0], [0.9, 0.3, 0.6], (n, 3)).astype(np.float32)
    rgb = rng.integers(0, 256, (n, 3)).astype(np.uint32)
    packed = ((rgb[:, 0] << 16) | (rgb[:, 1] << 8) | rgb[:, 2]).view(np.float32)
    data = np.column_stack([xyz.astype(np.float32), packed]).astype(np.float32).tobytes()
    m = PointCloud2()
    set_stamp(m.header, ns)
    m.header.frame_id = "panda_link0"
    m.height, m.width = 1, n
    m.fields = [PointField(name=c, offset=4 * i, datatype=PointField.FLOAT32, count=1) for i, c in enumerate(["x", "y", "z", "rgb"])]
    m.is_bigendian, m.point_step, m.row_step, m.is_dense = False, 16, 16 * n, True
    m.data = data
    return m


def joints_msg(ns, q=READY, fingers=(0.02, 0.02)):
    m = JointState()
    set_stamp(m.header, ns)
    m.name = FRANKA
    m.position = [float(v) for v in list(q) + list(fingers)]
    m.velocity = [0.0] * 9
    return m


def point_msg(p, frame="panda_link0"):
    m = PointStamped()
    m.header.frame_id = frame
    m.point.x, m.point.y, m.point.z = map(float, p)
    return m


class Peer(Node):
    def __init__(self):
        super().__init__("policy_peer")
        self.targets, self.grips, self.latency = [], [], []
        self.create_subscription(PoseStamped, "/policy/target_pose", lambda m: self.targets.append((time.monotonic(), m)), 50)
        self.create_subscription(Float64, "/policy/gripper_target", lambda m: self.grips.append(m.data), 50)
        self.create_subscription(PolicyStepTiming, "/policy/latency", lambda m: self.latency.append(fields(m)), 50)
        self.cloud_pub = self.create_publisher(PointCloud2, "/fusion/points", SENSOR)
        self.js_pub = self.create_publisher(JointState, "/joint_states", 10)
        self.ind_pub = self.create_publisher(PointStamped, "/twin/point_indicator", LATCHED)
        self.click_pub = self.create_publisher(PointStamped, "/clicked_point", 10)

    def spin_for(self, seconds):
        t0 = time.monotonic()
        while time.monotonic() - t0 < seconds:
            rclpy.spin_once(self, timeout_sec=0.005)

    def now_ns(self):
        return self.get_clock().now().nanoseconds

    def targets_since(self, t):
        return [m for (tm, m) in self.targets if tm >= t]


class Streams:
    """Cloud at 30 Hz and joint states at 100 Hz on timers, each switchable."""

    def __init__(self, peer, q=READY):
        self.peer, self.q = peer, q
        self.cloud_on, self.js_on = True, True
        self.cloud_stamps = []
        self.base = cloud_msg(0)
        peer.create_timer(1 / 30, self.cloud)
        peer.create_timer(0.01, self.joints)

    def cloud(self):
        if self.cloud_on:
            ns = self.peer.now_ns()
            set_stamp(self.base.header, ns)
            self.cloud_stamps.append(ns)
            self.peer.cloud_pub.publish(self.base)

    def joints(self):
        if self.js_on:
            self.peer.js_pub.publish(joints_msg(self.peer.now_ns(), self.q))


def finite_target(m):
    p, o = m.pose.position, m.pose.orientation
    return all(math.isfinite(v) for v in (p.x, p.y, p.z, o.x, o.y, o.z, o.w))


def wait_quiet(peer, what, timeout=5.0):
    """Targets stop: none newer than 0.3 s after `what` began, for 1 s."""
    t0 = time.monotonic()
    peer.spin_for(1.5)
    late = peer.targets_since(t0 + 0.5)
    check(not late, f"{len(late)} targets still published after {what}")


def case_onnx(peer, pol):
    ind = [0.65, 0.0, 0.3]
    peer.ind_pub.publish(point_msg(ind))
    s = Streams(peer)
    spin_until(peer, lambda: len(peer.targets) >= 10, 60, "10 targets")
    t0 = time.monotonic()
    peer.spin_for(3.0)
    got = peer.targets_since(t0)
    stamps = [stamp_ns(m.header) for m in got]
    check(len(got) >= 30, f"only {len(got)} targets in 3 s (want ~90 at 30 Hz)")
    dts = np.diff(stamps) * 1e-9
    # Never faster than 30 Hz; as fast as the clouds come, give or take a skipped cloud when a
    # loaded machine delays a step (this script's own clouds come late then, too).
    cloud_dts = np.diff([c for c in s.cloud_stamps if stamps[0] <= c <= stamps[-1]]) * 1e-9
    want_max = max(0.050, 2.5 * float(np.median(cloud_dts)))
    check(0.028 <= np.median(dts) <= want_max,
          f"median target spacing {np.median(dts):.4f} s, want 1/30 (at most {want_max:.4f} s: clouds every {np.median(cloud_dts):.4f} s)")
    clouds = set(s.cloud_stamps)
    check(all(st in clouds for st in stamps), "a target stamp is not a cloud stamp")
    check(all(m.header.frame_id == "panda_link0" and finite_target(m) for m in got), "bad target")
    check(peer.grips and all(0.0 <= g <= 0.08 for g in peer.grips[-10:]), f"gripper targets {peer.grips[-5:]}")
    lat = peer.latency[-1]
    check(lat["step_ms"] > 0 and lat["steps"] >= len(got), f"latency {lat}")
    # Which policy runs, latched: a subscriber that comes after the first steps still gets it.
    info = []
    peer.create_subscription(PolicyInfo, "/policy/info", lambda m: info.append(fields(m)), LATCHED)
    spin_until(peer, lambda: info, 10, "/policy/info")
    check(info[0]["kind"] == "onnx" and info[0]["package"] == FIXTURE and len(info[0]["digest"]) == 16,
          f"/policy/info {info}")
    print(f"onnx: {len(got)} targets in 3 s, median spacing {np.median(dts) * 1e3:.1f} ms, step p50 {lat['p50_ms']} ms; "
          f"/policy/info {info[0]}", flush=True)

    # Stale / missing inputs.
    s.cloud_on = False
    wait_quiet(peer, "the cloud stopped")
    pol.wait_for("not publishing: no new point cloud", timeout=5, stream="err")
    s.cloud_on = True
    spin_until(peer, lambda: len(peer.targets_since(time.monotonic() - 0.2)) > 0, 10, "targets after the cloud resumed")
    s.js_on = False
    wait_quiet(peer, "the joint states stopped")
    pol.wait_for("joint states is stale", timeout=5, stream="err")
    s.js_on = True
    spin_until(peer, lambda: len(peer.targets_since(time.monotonic() - 0.2)) > 0, 10, "targets after joint states resumed")

    # Bad inputs: each is rejected with a reason and the node keeps going.
    s.cloud_on = False
    nan = cloud_msg(0, xyz=np.full((4096, 3), np.nan, dtype=np.float32))
    short = cloud_msg(0)
    short.data = short.data[:1000]
    for _ in range(10):
        for m in (nan, short):
            set_stamp(m.header, peer.now_ns())
            peer.cloud_pub.publish(m)
            peer.spin_for(0.03)
    pol.wait_for("not finite", timeout=5, stream="err")
    pol.wait_for("point cloud rejected", timeout=5, stream="err")
    bad = joints_msg(peer.now_ns())
    bad.position[3] = float("nan")
    peer.js_pub.publish(bad)
    peer.js_pub.publish(JointState(name=["panda_joint1"], position=[0.0, 1.0]))
    pol.wait_for("joint state rejected", timeout=5, stream="err")
    peer.click_pub.publish(point_msg([float("nan"), 0.0, 0.0]))
    pol.wait_for("indicator rejected", timeout=5, stream="err")
    check(pol.p.poll() is None, "policy node died on bad input")
    s.cloud_on = True
    spin_until(peer, lambda: len(peer.targets_since(time.monotonic() - 0.2)) > 0, 10, "targets after bad inputs")

    # A clicked point replaces the indicator (a new episode) and ~/reset answers.
    peer.click_pub.publish(point_msg([0.6, 0.1, 0.25]))
    pol.wait_for("new point indicator (0.600, 0.100, 0.250)", timeout=5, stream="err")
    cli = peer.create_client(Trigger, "/policy/reset")
    check(cli.wait_for_service(timeout_sec=10), "no /policy/reset")
    fut = cli.call_async(Trigger.Request())
    spin_until(peer, fut.done, 10, "/policy/reset response")
    check(fut.result().success, f"reset: {fut.result()}")


LOG_MANIFEST = """
name = "log_state"
description = "test model: action = log(state); NaN when a normalised joint is negative"
control_rate_hz = 30.0
max_input_age_s = 0.5

[observation]
frame = "panda_link0"
origin = "base"
position_scale = 1.0

[policy]
kind = "onnx"
model = "policy.onnx"

[[policy.inputs]]
name = "state"
dtype = "f32"
shape = [1, 8]
source = { kind = "state", fields = ["joint_pos_norm", "gripper_width"] }

[policy.output]
name = "action"
dtype = "f32"
shape = [1, 8]

[output]
pose = "delta"
rotation = "quat_xyzw"
gripper = "width"

[output.clip]
position_min_m = [0.1, -0.6, 0.0]
position_max_m = [1.0, 0.6, 1.0]
max_step_m = 0.05
max_step_rad = 0.2
gripper_min_m = 0.0
gripper_max_m = 0.08
"""


def log_package(tmp):
    import onnx
    from onnx import TensorProto, helper
    x = helper.make_tensor_value_info("state", TensorProto.FLOAT, ["batch_size", 8])
    y = helper.make_tensor_value_info("action", TensorProto.FLOAT, ["batch_size", 8])
    g = helper.make_graph([helper.make_node("Log", ["state"], ["action"], name="/module/Log")], "log_state", [x], [y])
    model = helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)], producer_name="pytorch")
    onnx.checker.check_model(model)
    d = os.path.join(tmp, "log_state")
    os.makedirs(d)
    onnx.save(model, os.path.join(d, "policy.onnx"))
    with open(os.path.join(d, "policy.toml"), "w") as f:
        f.write(LOG_MANIFEST)
    return d


def case_nonfinite(peer, pol):
    lo, hi = np.array(FK.limits["lower"]), np.array(FK.limits["upper"])
    good = lo + 0.75 * (hi - lo)  # every normalised joint 0.5: log finite
    bad = good.copy()
    bad[0] = lo[0] + 0.25 * (hi[0] - lo[0])  # joint 1 normalised -0.5: log NaN
    state = {"q": good}
    peer.create_timer(0.01, lambda: peer.js_pub.publish(joints_msg(peer.now_ns(), state["q"])))
    spin_until(peer, lambda: len(peer.targets) >= 5, 60, "5 targets from the log model")
    state["q"] = bad
    peer.spin_for(0.3)
    t_bad = time.monotonic()
    peer.spin_for(1.5)
    late = peer.targets_since(t_bad)
    check(not late, f"{len(late)} targets published while the model outputs NaN")
    line = pol.wait_for("non-finite output dropped", timeout=5, stream="err")
    check("[ERROR]" in line, f"not logged as an error: {line}")
    check(pol.p.poll() is None, "policy node died on a NaN output")
    state["q"] = good
    spin_until(peer, lambda: len(peer.targets_since(time.monotonic() - 0.2)) > 0, 10, "targets after the output is finite again")
    check(all(finite_target(m) for _, m in peer.targets), "a non-finite target was published")


def case_replay(peer, pol_args):
    """Two runs over the same sim-time sequence must publish the same targets."""
    from rosgraph_msgs.msg import Clock
    clock_pub = peer.create_publisher(Clock, "/clock", 10)
    runs = []
    for run in range(2):
        pol = Proc(*pol_args)
        pol.wait_for("stepping on point cloud", timeout=60, stream="err")
        ind = [0.65, 0.0, 0.3]
        peer.ind_pub.publish(point_msg(ind))

        def tick(t0, k, sent=None, wall_s=0.033):
            for j in range(0, 10, 3):  # joint states (and /clock) at 100 Hz
                ns = t0 + (k * 10 + j) * 3_333_333
                c = Clock()
                c.clock.sec, c.clock.nanosec = ns // 1_000_000_000, ns % 1_000_000_000
                clock_pub.publish(c)
                q = list(READY)
                q[0] = 0.2 * math.sin(ns * 1e-9)
                peer.js_pub.publish(joints_msg(ns, q))
            ns = t0 + k * 33_333_333 + 20_000_000
            peer.cloud_pub.publish(cloud_msg(ns, seed=k % 50))
            if sent is not None:
                sent.append(ns)
            peer.spin_for(wall_s)

        # Warm up on earlier stamps until targets flow (discovery and the latched indicator
        # take a variable time), then the recorded sequence.
        t_warm = time.monotonic()
        k = 0
        while not peer.targets:
            check(time.monotonic() - t_warm < 40, "no target during warm-up\n" + "\n".join(pol.err[-15:]))
            tick(50_000_000_000, k)
            k += 1
        peer.spin_for(0.3)
        peer.targets.clear()
        sent = []
        # 2 s of sim time, the same stamps in both runs, paced slower than real time: a node
        # that falls behind steps on the newest cloud only, so a loaded machine answers fewer
        # clouds, but each answered stamp must give the same target.
        for k in range(60):
            tick(100_000_000_000, k, sent, wall_s=0.1)
        peer.spin_for(1.0)
        out = {stamp_ns(m.header): (m.pose.position.x, m.pose.position.y, m.pose.position.z,
                                    m.pose.orientation.x, m.pose.orientation.y, m.pose.orientation.z, m.pose.orientation.w)
               for _, m in peer.targets}
        lat = peer.latency[-1] if peer.latency else {}
        print(f"run {run}: {len(out)} targets received for {len(sent)} clouds; node: {lat}", flush=True)
        check(len(out) >= 15, f"run {run}: only {len(out)} targets for {len(sent)} clouds\n" + "\n".join(pol.err[-15:]))
        runs.append(out)
        check(pol.stop() == 0, "policy did not stop cleanly")
    common = sorted(set(runs[0]) & set(runs[1]))
    check(len(common) >= 15, f"only {len(common)} cloud stamps answered in both runs")
    diff = [s for s in common if runs[0][s] != runs[1][s]]
    check(not diff, f"{len(diff)} of {len(common)} targets differ between runs: {diff[:3]}")
    lat = peer.latency[-1] if peer.latency else {}
    print(f"replay: {len(common)} targets identical in both runs (step p50 {lat.get('p50_ms')} ms)", flush=True)


def case_expert(peer, _pol):
    success = []
    progress = []
    peer.create_subscription(Bool, "/twin/task_success", lambda m: success.append(m.data), 10)
    peer.create_subscription(Float64, "/twin/task_progress", lambda m: progress.append(m.data), 10)
    spin_until(peer, lambda: progress, 60, "twin task progress")
    check(success and success[-1] is False, "task already successful at the start")
    t0 = time.monotonic()
    spin_until(peer, lambda: len(peer.targets) >= 10, 60, "expert targets")
    spin_until(peer, lambda: success and success[-1], 90,
               f"/twin/task_success (progress {progress[-1] if progress else None})")
    phases = [l["phase"] for l in peer.latency[-5:]]
    print(f"expert opened the drawer in {time.monotonic() - t0:.1f} s: progress {progress[-1]:.3f} m, phases {phases}", flush=True)


def main():
    rclpy.init()
    peer = Peer()
    procs = []
    try:
        if CASE == "onnx":
            pol = Proc("policy", "--ros-args", "-p", f"policy:={FIXTURE}")
            procs.append(pol)
            pol.wait_for("stepping on point cloud", timeout=60, stream="err")
            case_onnx(peer, pol)
        elif CASE == "nonfinite":
            with tempfile.TemporaryDirectory() as tmp:
                pol = Proc("policy", "--ros-args", "-p", f"policy:={log_package(tmp)}")
                procs.append(pol)
                pol.wait_for("stepping on joint states", timeout=60, stream="err")
                case_nonfinite(peer, pol)
        elif CASE == "replay":
            case_replay(peer, ["policy", "--ros-args", "-p", f"policy:={FIXTURE}", "-p", "use_sim_time:=true"])
        elif CASE == "expert":
            twin = Proc("twin", "--ros-args", "-p", "camera_hz:=0.0", "-p", "split:=train", "-p", "object_index:=1",
                        "-p", "seed:=0", "-p", "task:=open_drawer", "-p", "publish_clock:=true")
            procs.append(twin)
            twin.wait_for("twin (", timeout=60, stream="err")
            # Everyone on the twin's clock: a loaded machine slows the physics, not the plan.
            procs.append(Proc("controller", "--ros-args", "-p", "use_sim_time:=true"))
            pol = Proc("policy", "--ros-args", "-p", "policy:=policies/expert", "-p", "use_sim_time:=true")
            procs.append(pol)
            pol.wait_for("stepping on joint states", timeout=60, stream="err")
            case_expert(peer, pol)
        else:
            fail(f"unknown case {CASE}")
    except SystemExit:
        for p in procs:
            print(f"--- {' '.join(p.args)}:\n" + "\n".join(p.err[-25:]), flush=True)
        raise
    for p in reversed(procs):
        rc = p.stop()
        check(rc == 0, f"{' '.join(p.args)} exited {rc}:\n" + "\n".join(p.err[-20:]))
    print(f"OK policy {CASE}", flush=True)


if __name__ == "__main__":
    main()
