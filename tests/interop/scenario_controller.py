"""`twinloop controller` driven through DDS by rclpy: this script plays the robot (publishes
/joint_states at 200 Hz; its arm follows a stock joint_trajectory_controller, tests/cell/jtc.py,
which checks every command with the controller's rules and plays it with its spline) and the
policy (publishes target poses at 50 Hz), and checks the commands with its own FK
(tests/robot/panda_fk.py, pinocchio) and the motion the controller plays at 1 kHz against the
Panda's limits.

    scenario_controller.py CASE     CASE: reach | prefix | timeout | joint_states | bad_input
                                          | unreachable | midmotion | enable
"""
import bisect
import math
import sys
import time

import numpy as np
import rclpy
from geometry_msgs.msg import PoseStamped
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64
from std_srvs.srv import SetBool
from trajectory_msgs.msg import JointTrajectory
from twinloop_msgs.msg import ControllerTickInputs, GripperGoal

from cell.jtc import Jtc, Rejected, played_limits
from peer import Proc, check, fail, spin_until
from robot.panda_fk import PandaFk

CASE = sys.argv[1] if len(sys.argv) > 1 else "reach"
PREFIX = "fr3_" if CASE == "prefix" else "panda_"
READY = [0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4]
DT = 0.01  # the controller's default rate_hz 100
MARGIN = 0.02  # its default position_margin_rad
FK = PandaFk(prefix=PREFIX)
LIM = {k: np.asarray(v) for k, v in FK.limits.items()}


def quat_mul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return [aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz]


def quat_rotate(q, v):
    x, y, z, w = quat_mul(quat_mul(q, [*v, 0.0]), [-q[0], -q[1], -q[2], q[3]])
    return [x, y, z]


def pose_error(a, b):
    """Position (m) and rotation angle (rad) between two (xyz, quat_xyzw) poses."""
    dp = math.dist(a[0], b[0])
    dot = abs(sum(x * y for x, y in zip(a[1], b[1])))
    return dp, 2 * math.acos(min(1.0, dot))


class Robot(Node):
    """A Panda behind a stock joint_trajectory_controller, tracking perfectly: the arm is where
    the controller's played trajectory is; /joint_states at 200 Hz (system clock stamps, as the
    twinloop controller's clock here)."""

    def __init__(self):
        super().__init__("fake_panda")
        self.q = np.array(READY)
        self.jtc = Jtc(FK.joint_names, READY)
        self.cmds = []  # (arrival, monotonic s, JointTrajectory)
        self.arrival_ns = []  # the same arrivals on the system clock (the controller's clock here)
        self.rejected = []  # (JointTrajectory, the controller's reason)
        self.states, self.state_times = [], []  # q and wall time of each /joint_states published
        self.grip = []
        self.publish_states = True
        self.drop = None  # a joint name left out of /joint_states
        self.target = None  # (frame, xyz, quat) published at 50 Hz, or None
        self.extra_targets = []  # also published each policy period (bad input)
        self.last_target_stamp = None  # header stamp (s) of the last target published
        deep = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
        self.js_pub = self.create_publisher(JointState, "/joint_states", 10)
        self.target_pub = self.create_publisher(PoseStamped, "/policy/target_pose", 10)
        self.grip_pub = self.create_publisher(Float64, "/policy/gripper_target", 10)
        self.create_subscription(JointTrajectory, "/panda_arm_controller/joint_trajectory", self.on_cmd, deep)
        # What the controller sent to franka_gripper's actions (action goals are not topics).
        self.create_subscription(GripperGoal, "/controller/gripper_goal", lambda m: self.grip.append(m), deep)
        # The controller's journal says which ticks came early, on a target's arrival.
        self.early = set()  # header stamps (ns) of early ticks
        self.create_subscription(ControllerTickInputs, "/controller/inputs", self.on_inputs, deep)
        self.create_timer(0.005, self.step)
        self.create_timer(0.02, self.policy)

    def on_inputs(self, m):
        if m.early:
            self.early.add(m.stamp.sec * 1_000_000_000 + m.stamp.nanosec)

    def on_cmd(self, m, info):
        # Checked at the middleware's reception time, as a JTC checks it on arrival: this script
        # stops spinning while it checks the limits, and takes what queued meanwhile late.
        now = info.get("received_timestamp") or time.time_ns()
        self.step()
        if list(m.joint_names) != FK.joint_names:
            fail(f"command has joints {list(m.joint_names)}")
        try:
            self.jtc.command(m, now)
        except Rejected as e:
            self.rejected.append((m, str(e)))
            return
        self.cmds.append((time.monotonic(), m))
        self.arrival_ns.append(now)

    def step(self):
        self.q = np.array(self.jtc.sample(time.time_ns(), list(self.q))[0])
        if not self.publish_states:
            return
        names = list(FK.joint_names) + [f"{PREFIX}finger_joint1", f"{PREFIX}finger_joint2"]
        pos = list(self.q) + [0.02, 0.02]
        keep = [i for i, n in enumerate(names) if n != self.drop]
        msg = JointState(name=[names[i] for i in keep], position=[pos[i] for i in keep])
        msg.header.stamp = self.get_clock().now().to_msg()
        self.js_pub.publish(msg)
        self.states.append(self.q.copy())
        self.state_times.append(time.time())

    def send_target(self, frame, xyz, quat):
        m = PoseStamped()
        m.header.frame_id = frame
        m.header.stamp = self.get_clock().now().to_msg()
        m.pose.position.x, m.pose.position.y, m.pose.position.z = map(float, xyz)
        o = m.pose.orientation
        o.x, o.y, o.z, o.w = map(float, quat)
        self.target_pub.publish(m)
        self.last_target_stamp = m.header.stamp.sec + m.header.stamp.nanosec * 1e-9

    def policy(self):
        if self.target is not None:
            self.send_target(*self.target)
        for t in self.extra_targets:
            self.send_target(*t)

    def spin_for(self, seconds):
        t0 = time.monotonic()
        while time.monotonic() - t0 < seconds:
            rclpy.spin_once(self, timeout_sec=0.005)

    def moving(self):
        """True unless the last command holds the arm at rest where it is (every point)."""
        if not self.cmds:
            return True
        pts = self.cmds[-1][1].points
        final = np.array(pts[-1].positions)
        return any(max(map(abs, p.velocities), default=0.0) > 1e-12 or np.abs(np.array(p.positions) - final).max() > 1e-12
                   for p in pts) or np.abs(self.q - final).max() > 1e-9

    def go(self, q_goal, frame="panda_link0", frame_t=None, timeout=12.0):
        """Publishes FK(q_goal) (expressed in `frame` when frame_t = panda_link0_T_frame), waits
        until the arm has stopped, returns the final TCP error (m, rad) by our FK."""
        xyz, quat = FK.tcp_pose(q_goal)
        want = (xyz, quat)
        if frame_t is not None:  # frame_T_tcp = inv(link0_T_frame) * link0_T_tcp
            t, r = frame_t
            r_inv = [-r[0], -r[1], -r[2], r[3]]
            xyz = quat_rotate(r_inv, [a - b for a, b in zip(xyz, t)])
            quat = quat_mul(r_inv, quat)
        self.target = (frame, xyz, quat)
        n0 = len(self.cmds)

        def arrived():
            return len(self.cmds) > n0 + 5 and not self.moving() and pose_error(FK.tcp_pose(self.q), want)[0] < 1e-3

        spin_until(self, arrived, timeout=timeout, what=lambda: f"the arm to reach {list(q_goal)} (now at {list(self.q)}, "
                   f"{len(self.cmds) - n0} commands, {len(self.rejected)} rejected by the stock controller"
                   f"{': ' + self.rejected[-1][1] if self.rejected else ''}); controller log:\n" + "\n".join((ctl.out + ctl.err)[-15:] + [f"{len(ctl.out)} out, {len(ctl.err)} err lines"]))
        self.spin_for(0.1)
        return pose_error(FK.tcp_pose(self.q), want)

    def commands_in(self, t0, t1=math.inf):
        return [m for t, m in self.cmds if t0 <= t < t1]

    def stamped_after(self, wall_s):
        """Commands made after wall time `wall_s`: the controller stamps each with its first
        knot's time, at most a period before it makes it."""
        return [m for _, m in self.cmds if m.header.stamp.sec + m.header.stamp.nanosec * 1e-9 > wall_s]

    def state_near(self, t, q, window=0.5):
        """Of the states published in the `window` s before wall time `t` (a command's header
        stamp: its arrival can lag far behind when this script is starved), the one nearest `q`:
        what the controller may have measured when its samples came late (a loaded machine)."""
        times = self.state_times
        lo, hi = bisect.bisect_left(times, t - window), bisect.bisect_right(times, t)
        near = self.states[lo:hi]
        return min(near, key=lambda qs: np.abs(qs - q).max()) if near else None


def check_limits():
    """Every command was accepted by the stock controller, every point within the position limits
    less the margin, and the motion the controller plays at 1 kHz (the commands arriving when
    they did) within the velocity, acceleration and jerk limits. Its played position may jump
    only where the controller restarted from a measured position at rest (after stale joint
    states or a tracking error: the arm is there, the reference catches up)."""
    check(not robot.rejected, f"{len(robot.rejected)} commands rejected by the stock controller, e.g. {robot.rejected[0][1] if robot.rejected else ''}")
    lo, hi = LIM["lower"] + MARGIN - 1e-9, LIM["upper"] - MARGIN + 1e-9
    for _, m in robot.cmds:
        for p in m.points:
            q = np.array(p.positions)
            check(len(q) == 7 and np.all(np.isfinite(q)), f"bad point {p}")
            check(np.all(q >= lo) and np.all(q <= hi), f"position outside limits less margin: {q}")

    def restart_ok(t_ns, q_new):
        seen = robot.state_near(t_ns * 1e-9, np.array(q_new))
        return seen is not None and np.abs(seen - np.array(q_new)).max() < 1e-6

    # A command reaches a real controller within a millisecond or two; this script receives
    # them late when it is starved. What is judged is what was sent: each command is played at
    # its arrival here but no later than the end of its tick's commit window (the first knot's
    # stamp plus a period), where the controller guarantees a seamless hand-over.
    stamp = lambda m: m.header.stamp.sec * 1_000_000_000 + m.header.stamp.nanosec  # noqa: E731
    commands = [(min(a, stamp(m) + int(DT * 1e9)), m) for a, (_, m) in zip(robot.arrival_ns, robot.cmds)]
    limits = {"velocity": LIM["velocity"], "acceleration": LIM["acceleration"], "jerk": LIM["jerk"]}
    try:
        worst, restarts = played_limits(FK.joint_names, READY, commands, limits, restart_ok)
    except Rejected as e:
        import json, os
        if os.environ.get("DUMP"):
            json.dump([(a, stamp(m), [(p.time_from_start.sec * 10**9 + p.time_from_start.nanosec, list(p.positions), list(p.velocities), list(p.accelerations)) for p in m.points]) for a, m in commands[:20]], open(os.environ["DUMP"], "w"))
        fail(f"played through a stock controller: {e}")
    tol = 1e-6
    check(max(worst.values()) <= 1 + tol, f"the played motion breaks a limit: vel/acc/jerk as fraction of limit {worst}")
    worst["restarts"] = restarts
    return worst


def log_count(ctl, text):
    return sum(text in line for line in ctl.out + ctl.err)


def random_configs(n, seed):
    """In-limit configurations (less the margin) within 0.6 rad of ready: reachable and clear of
    self-collision, so the IK has an answer the controller may use."""
    rng = np.random.default_rng(seed)
    lo, hi = LIM["lower"] + MARGIN + 0.05, LIM["upper"] - MARGIN - 0.05
    return [np.clip(np.array(READY) + rng.uniform(-0.6, 0.6, 7), lo, hi) for _ in range(n)]


rclpy.init()
robot = Robot()
tfpub = None
if CASE == "reach":
    # panda_link0_T_table: 0.3 m ahead, 0.1 m left, 0.05 m down, rotated 30 deg about z.
    TABLE = ([0.3, 0.1, -0.05], [0.0, 0.0, math.sin(math.pi / 12), math.cos(math.pi / 12)])
    tfpub = Proc("tf-static", "panda_link0", "table", *map(str, TABLE[0] + TABLE[1]))
    tfpub.wait_for("READY")
ros = ["--ros-args", "-p", f"joint_prefix:={PREFIX}"] if CASE == "prefix" else []
ctl = Proc("controller", *ros)
spin_until(robot, lambda: robot.count_subscribers("/joint_states") > 0 and robot.count_publishers("/panda_arm_controller/joint_trajectory") > 0,
           timeout=15, what="the controller to appear in the graph")
robot.spin_for(0.3)
check(not robot.cmds, f"commands before any target: {robot.cmds[:1]}")
spin_until(robot, lambda: log_count(ctl, "not commanding: no target received yet"), timeout=10, what="the 'no target' log line")
# Hold where the arm is until commands arrive: then discovery has matched both ways and no
# command is lost to a late match (the limit checks need every one).
robot.target = ("panda_link0", *FK.tcp_pose(READY))
spin_until(robot, lambda: len(robot.cmds) >= 5, timeout=10, what="commands at the ready pose")


def hold_at_rest(before):
    """The arm stopped on the last target: every point of the commands is its position at rest."""
    q = robot.q.copy()
    for m in robot.commands_in(before):
        for p in m.points:
            check(np.abs(np.array(p.positions) - q).max() < 1e-9 and max(map(abs, p.velocities)) < 1e-12,
                  f"expected the last safe command {list(q)}, got {list(p.positions)} v={list(p.velocities)}")


if CASE in ("reach", "prefix"):
    errs = []
    for q in random_configs(4 if CASE == "reach" else 2, seed=7 if CASE == "reach" else 8):
        errs.append(robot.go(q))
    if CASE == "reach":
        errs.append(robot.go(random_configs(1, seed=9)[0], frame="table", frame_t=TABLE))
        robot.grip_pub.publish(Float64(data=0.06))
        spin_until(robot, lambda: robot.grip, timeout=5, what="a gripper goal")
        g = robot.grip[-1]
        # From open, 0.06 m is closing: a grasp at that width (libfranka's epsilon rule).
        check(g.action == "grasp" and g.width == 0.06 and g.force > 0 and g.epsilon_inner == 0.005,
              f"gripper goal {g}")
    # Whether a target lands far enough from a tick to get an early one depends on scheduling (a
    # starved host got 7 in 246 commands): reach more targets until the limit checks below have
    # covered enough early ticks, rather than hoping two or five targets did.
    more = iter(random_configs(8, seed=11))
    while len(robot.early) < 20 and (q := next(more, None)) is not None:
        errs.append(robot.go(q))
    for i, (dp, dr) in enumerate(errs):
        check(dp < 1e-3 and dr < 0.01, f"target {i}: final TCP error {dp} m, {dr} rad")
    worst = check_limits()
    # Targets come at 50 Hz, half of them on a 100 Hz tick's heels (too soon for an early one,
    # the next tick takes them): the limits above were checked across early ticks too.
    check(len(robot.early) >= 20, f"{len(robot.early)} early ticks of {len(robot.cmds)} commands")
    print(f"reached {len(errs)} targets: worst TCP error {max(e[0] for e in errs):.2e} m, {max(e[1] for e in errs):.2e} rad; "
          f"{len(robot.cmds)} commands ({len(robot.early)} early, on a target's arrival), all accepted by a stock controller, "
          f"worst played vel/acc/jerk as fraction of limit {worst['vel']:.3f}/{worst['acc']:.3f}/{worst['jerk']:.3f}, "
          f"{worst['restarts']} restarts from rest")

elif CASE == "timeout":
    robot.go(random_configs(1, seed=1)[0])
    robot.target = None
    t_stop = time.monotonic()
    robot.spin_for(1.5)
    after = [(t, m) for t, m in robot.cmds if t > t_stop]
    check(after, "no command after the policy stopped")
    # By stamps (both wall time here): when this script is starved, commands arrive late, but
    # the controller stamps each when it ticks.
    m_last = after[-1][1]
    dt = m_last.header.stamp.sec + m_last.header.stamp.nanosec * 1e-9 - robot.last_target_stamp
    check(0.1 < dt < 0.6, f"last command stamped {dt:.3f} s after the last target (timeout 0.2 s)")
    hold_at_rest(t_stop)
    check(log_count(ctl, "(command_timeout_s): holding position") == 1, f"hold log line:\n{ctl.output()[-2000:]}")
    # A fresh target resumes commanding.
    robot.go(random_configs(1, seed=2)[0])
    check_limits()
    t_last = after[-1][0]
    print(f"timeout: last command stamped {dt:.3f} s after the last target, then silence for {t_stop + 1.5 - t_last:.2f} s")

elif CASE == "joint_states":
    robot.go(random_configs(1, seed=3)[0])
    for what in ("stale", "missing"):
        if what == "stale":
            robot.publish_states = False
        else:
            robot.drop = f"{PREFIX}joint4"
        t0 = time.monotonic()
        robot.spin_for(1.2)
        late = [t for t, _ in robot.cmds if t > t0 + (0.45 if what == "stale" else 0.1)]
        check(not late, f"{what} joint_states: {len(late)} commands")
        text = "joint_states are stale" if what == "stale" else 'joint_states lack joints ["panda_joint4"]'
        check(log_count(ctl, text) >= 1, f"no `{text}` in the log:\n{ctl.output()[-2000:]}")
        robot.publish_states, robot.drop = True, None
        n = len(robot.cmds)
        spin_until(robot, lambda: len(robot.cmds) > n + 5, timeout=5, what=f"commands after {what} joint_states recover")
    robot.go(random_configs(1, seed=4)[0])
    check_limits()
    print("joint_states: stale and missing joints command nothing, with the reason logged; both recover")

elif CASE == "bad_input":
    q_a = random_configs(1, seed=5)[0]
    robot.go(q_a)
    xyz, quat = FK.tcp_pose(random_configs(1, seed=6)[0])
    bad = {  # NaN and inf share a log key (2 s rate limit): the other two come between
        "NaN": (("panda_link0", [math.nan, xyz[1], xyz[2]], quat), "contains NaN or infinity"),
        "unknown frame": (("nowhere", xyz, quat), "frame `nowhere` is unknown"),
        "non-unit quaternion": (("panda_link0", xyz, [0.0, 0.0, 0.0, 2.0]), "norm 2"),
        "inf": (("panda_link0", xyz, [math.inf, 0, 0, 1]), "contains NaN or infinity"),
    }
    for name, (target, text) in bad.items():
        robot.extra_targets = [target]  # alongside the good one, which stays fresh
        t0, n_lines = time.monotonic(), len(ctl.err)
        robot.spin_for(0.75)
        robot.extra_targets = []
        check(len(robot.commands_in(t0)) >= 20, f"{name}: the controller stopped commanding")
        hold_at_rest(t0)
        line = next((l for l in ctl.err[n_lines:] if "rejected" in l and text in l), None)
        check(line, f"{name}: no rejection line with `{text}`:\n{ctl.output()[-3000:]}")
        print(f"{name}: {line.split(']: ', 1)[-1]}")
    check_limits()
    print("bad_input: NaN, inf, unknown frame and non-unit quaternion rejected, last safe command kept")

elif CASE == "unreachable":
    robot.go(random_configs(1, seed=10)[0])
    t0 = time.monotonic()
    robot.target = ("panda_link0", [1.5, 0.0, 0.5], [1.0, 0.0, 0.0, 0.0])  # 1.58 m out: past the reach
    robot.spin_for(3.0)
    check(len(robot.commands_in(t0)) >= 100, f"only {len(robot.commands_in(t0))} commands in 3 s")
    hold_at_rest(t0)
    n_log = log_count(ctl, "IK failed, keeping the last safe command")
    check(1 <= n_log <= 3, f"{n_log} IK-failure log lines in 3 s (rate limit 2 s):\n{ctl.output()[-2000:]}")
    robot.go(random_configs(1, seed=11)[0])
    check_limits()
    print(f"unreachable: last safe command kept, {n_log} IK-failure log lines over 3 s of failures")

elif CASE == "enable":
    robot.go(random_configs(1, seed=12)[0])
    cli = robot.create_client(SetBool, "/controller/enable")
    check(cli.wait_for_service(timeout_sec=10), "/controller/enable not available")

    def call(on):
        for _ in range(4):  # resend: a reply sent before the reply path matched is lost
            fut = cli.call_async(SetBool.Request(data=on))
            t = time.monotonic()
            while not fut.done() and time.monotonic() - t < 2.5:
                rclpy.spin_once(robot, timeout_sec=0.02)
            if fut.done():
                return fut.result()
        fail("no reply from /controller/enable")

    r = call(False)
    check(r.success and "disabled" in r.message, f"disable reply {r}")
    t_reply = time.time()
    robot.target = ("panda_link0", *FK.tcp_pose(random_configs(1, seed=13)[0]))
    robot.spin_for(1.0)
    # By header stamp: commands made before the reply may still be on their way when loaded.
    late = robot.stamped_after(t_reply)
    check(not late, f"{len(late)} commands made while disabled")
    check(log_count(ctl, "commanding is disabled") >= 1, "no 'disabled' reason in the log")
    r = call(True)
    check(r.success and "enabled" in r.message, f"enable reply {r}")
    err = robot.go(random_configs(1, seed=13)[0])
    check(err[0] < 1e-3 and err[1] < 0.01, f"after re-enable: TCP error {err}")
    check_limits()
    print("enable: false -> no commands, true -> resumes and reaches the target")
elif CASE == "midmotion":
    # An IK failure or a target timeout while the arm moves fast: the controller stops it within
    # the limits (an instant hold would be far past the acceleration limit), then holds.
    far = np.array(READY) + np.array([0.6, 0.3, -0.5, 0.4, 0.5, -0.4, 0.5])
    for what in ("unreachable", "timeout"):
        robot.go(np.array(READY))
        robot.target = ("panda_link0", *FK.tcp_pose(far))
        robot.spin_for(0.25)
        v = max(map(abs, robot.jtc.sample(time.time_ns(), list(robot.q))[1]))
        check(v > 1.0, f"only {v} rad/s after 0.25 s")
        robot.target = ("panda_link0", [1.5, 0.0, 0.5], [1.0, 0.0, 0.0, 0.0]) if what == "unreachable" else None
        t0 = time.monotonic()
        robot.spin_for(1.2)
        t_end = time.monotonic()  # before the checks: they take a while on a slow machine
        last = robot.cmds[-1]
        worst = check_limits()
        check(not robot.moving(), f"{what}: still moving after 1.2 s")
        if what == "timeout":
            check(t_end - last[0] > 0.5, f"timeout: commands went on {last[0] - t0:.2f} s after the policy stopped")
        else:
            # Holding means commanding on: at 100 Hz, commands all through the last 0.3 s.
            held = [t for t, _ in robot.cmds if t > t_end - 0.3]
            check(len(held) >= 10 and t_end - last[0] < 0.1,
                  f"unreachable: the last safe command was not kept ({len(held)} commands in the last 0.3 s, "
                  f"the last {t_end - last[0]:.3f} s before the end)")
        print(f"{what} at {v:.2f} rad/s: stopped within limits (worst acc/jerk {worst['acc']:.3f}/{worst['jerk']:.3f} of limit), "
              f"last command {last[0] - t0:.2f} s after")
        robot.target = ("panda_link0", *FK.tcp_pose(READY))
        robot.cmds.clear()
        robot.arrival_ns.clear()
else:
    fail(f"unknown case {CASE}")

code = ctl.stop()
check(code == 0, f"controller exited {code}:\n{ctl.output()[-2000:]}")
if tfpub:
    tfpub.stop()
robot.destroy_node()
rclpy.shutdown()
print(f"OK controller {CASE}")
