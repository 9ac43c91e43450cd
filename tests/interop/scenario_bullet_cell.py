"""The pybullet Franka cell (tests/cell/bullet_cell.py) driven only by rclpy clients, as a stack
drives a franka_ros2 robot PC: no twinloop binary.

    scenario_bullet_cell.py CASE     CASE: trajectory | invalid | action | gripper | cabinet | cameras

trajectory  a multi-point JointTrajectory on the topic is followed (the controller's tracking
            error, the final error), the motion stays within the Panda's limits, the
            --latency-ms knob delays its start, /joint_states carries arm and fingers at 250 Hz
invalid     messages a stock controller rejects are rejected with its reason and the arm holds
            (--noise-rad is on /joint_states only); a later valid one is followed; the
            --pose-error-m knob moves the cabinet by that distance, horizontally
action      FollowJointTrajectory: success with feedback, a rejected goal, preemption by a goal,
            a topic trajectory that takes over an active goal, the goal and path tolerances of a
            goal, cancel
gripper     homing, move, grasp on nothing (fails by the epsilon rule, the real width
            reported), gripper_action both ways and out of range, a bad move, preemption, stop
cabinet     the episode on /twin/task loads the cabinet at its pose; a scripted grasp-and-pull
            (pybullet IK here) opens the drawer on the scoring topics; a new episode (lifted, on
            a plinth) resets cabinet, arm and gripper; /cell/reset
cameras     --cameras with this script as the twin (camera_info and /tf_static of its rig):
            rgb8 and 16UC1 frames under /cell at the twin's intrinsics and frames, their depth
            deprojected through those poses lands on the table and on the cabinet's top
"""
import math
import os
import re
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import rclpy
from action_msgs.msg import GoalStatus
from builtin_interfaces.msg import Duration
from control_msgs.action import FollowJointTrajectory, GripperCommand
from control_msgs.msg import GripperCommand as GripperCommandMsg
from control_msgs.msg import JointTolerance, JointTrajectoryControllerState
from franka_msgs.action import Grasp, Homing, Move
from rclpy.action import ActionClient
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64
from std_srvs.srv import Trigger
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint
from twinloop_msgs.msg import TaskInfo

from peer import check, fail, spin_until
from robot.panda_fk import PandaFk

CASE = sys.argv[1] if len(sys.argv) > 1 else "trajectory"
ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
READY = np.array([0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4])
ARM = [f"panda_joint{i}" for i in range(1, 8)]
FINGERS = ["panda_finger_joint1", "panda_finger_joint2"]
LIM = {k: np.asarray(v) for k, v in PandaFk().limits.items()}
OBJECT = "assets/objects/heldout_intra/heldout_intra_000.urdf"
_cells = []


def _die_with_parent():
    """The cell gets SIGKILL when this script dies, also when a timeout kills it."""
    import ctypes
    ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG


class Cell:
    """The cell process, its output collected line by line."""

    def __init__(self, *args):
        self.args = [sys.executable, os.path.join(ROOT, "tests", "cell", "bullet_cell.py"), *args]
        self.p = subprocess.Popen(self.args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, preexec_fn=_die_with_parent)
        _cells.append(self)
        self.lines = []
        threading.Thread(target=lambda: [self.lines.append(l.rstrip("\n")) for l in self.p.stdout], daemon=True).start()
        self.wait_for("bullet cell ready", 30)

    def wait_for(self, text, timeout=10.0, node=None):
        t0 = time.time()
        while time.time() - t0 < timeout:
            hit = next((l for l in list(self.lines) if text in l), None)
            if hit:
                return hit
            if self.p.poll() is not None:
                break
            if node is not None:
                rclpy.spin_once(node, timeout_sec=0.05)
            else:
                time.sleep(0.05)
        fail(f"`{text}` not seen from the cell in {timeout}s (exit {self.p.poll()}):\n" + "\n".join(self.lines[-30:]))

    def count(self, text):
        return sum(text in l for l in list(self.lines))

    def stop(self):
        if self.p.poll() is None:
            self.p.send_signal(signal.SIGINT)
            try:
                self.p.wait(10)
            except subprocess.TimeoutExpired:
                self.p.kill()
                self.p.wait()
                fail("the cell did not stop within 10 s of SIGINT")
        check(self.p.returncode == 0, f"the cell exited {self.p.returncode}:\n" + "\n".join(self.lines[-20:]))


def _stop_cells(failed):
    for c in _cells:
        if c.p.poll() is None:
            if failed:
                c.p.send_signal(signal.SIGUSR1)
                time.sleep(0.5)
            c.p.kill()
        if failed:
            print("the cell's last lines:\n" + "\n".join(c.lines[-80:]))


class Client(Node):
    def __init__(self):
        super().__init__("cell_client")
        deep = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
        self.js, self.grip_js, self.state, self.obj, self.progress = [], [], [], [], []
        self.create_subscription(JointState, "/joint_states", lambda m: self.js.append(m), deep)
        self.create_subscription(JointState, "/panda_gripper/joint_states", lambda m: self.grip_js.append(m), deep)
        self.create_subscription(JointTrajectoryControllerState, "/panda_arm_controller/controller_state", lambda m: self.state.append(m), deep)
        self.create_subscription(JointState, "/cell/object_joint_states", lambda m: self.obj.append(m), deep)
        self.create_subscription(Float64, "/cell/task_progress", lambda m: self.progress.append(m.data), deep)
        self.traj_pub = self.create_publisher(JointTrajectory, "/panda_arm_controller/joint_trajectory", 10)
        latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.task_pub = self.create_publisher(TaskInfo, "/twin/task", latched)
        self.judged = []  # /cell/task: the episodes the cell has set up
        self.create_subscription(TaskInfo, "/cell/task", lambda m: self.judged.append(m.episode), latched)
        self.fjt = ActionClient(self, FollowJointTrajectory, "/panda_arm_controller/follow_joint_trajectory")
        self.grip = {n: ActionClient(self, t, f"/panda_gripper/{n}") for n, t in
                     (("homing", Homing), ("move", Move), ("grasp", Grasp), ("gripper_action", GripperCommand))}
        self.stop_srv = self.create_client(Trigger, "/panda_gripper/stop")
        self.reset_srv = self.create_client(Trigger, "/cell/reset")

    def spin_for(self, s):
        t0 = time.time()
        while time.time() - t0 < s:
            rclpy.spin_once(self, timeout_sec=0.01)

    def q(self):
        return np.array(self.js[-1].position[:7])

    def width(self):
        return self.grip_js[-1].position[0] * 2

    def ready(self, actions=()):
        spin_until(self, lambda: self.js and self.grip_js and self.state, timeout=15, what="the cell's /joint_states, gripper states and controller_state")
        for c in actions:
            check(c.wait_for_server(timeout_sec=10), f"action server {c._action_name} not found")

    def send(self, client, goal, feedback=None):
        fut = client.send_goal_async(goal, feedback_callback=feedback)
        spin_until(self, fut.done, timeout=10, what=f"{client._action_name} to answer a goal")
        return fut.result()

    def result(self, gh, timeout=15):
        fut = gh.get_result_async()
        spin_until(self, fut.done, timeout=timeout, what=lambda: f"a goal's result (last /joint_states {time.time() - stamp_s(self.js[-1]):.2f} s ago)")
        return fut.result()

    def call(self, cli, timeout=10):
        check(cli.wait_for_service(timeout_sec=10), f"service {cli.srv_name} not found")
        fut = cli.call_async(Trigger.Request())
        spin_until(self, fut.done, timeout=timeout, what=f"{cli.srv_name} to answer")
        return fut.result()


def dur(s):
    return Duration(sec=int(s), nanosec=int(round((s - int(s)) * 1e9)))


def min_jerk(q0, q1, T, t):
    """Position, velocity, acceleration of a rest-to-rest minimum-jerk move at t in [0, T]."""
    s = min(max(t / T, 0.0), 1.0)
    d = np.asarray(q1) - np.asarray(q0)
    return (q0 + d * (10 * s**3 - 15 * s**4 + 6 * s**5), d * (30 * s**2 - 60 * s**3 + 30 * s**4) / T,
            d * (60 * s - 180 * s**2 + 120 * s**3) / T**2)


def trajectory(segments, dt=0.25):
    """JointTrajectory through rest-to-rest minimum-jerk segments [(q0, q1, T)], points every dt
    with exact positions, velocities and accelerations (what the controller's quintic replays)."""
    m, t0 = JointTrajectory(joint_names=ARM), 0.0
    for q0, q1, T in segments:
        for k in range(1, int(round(T / dt)) + 1):
            p, v, a = min_jerk(q0, q1, T, k * dt)
            if k == int(round(T / dt)):
                v, a = np.zeros(7), np.zeros(7)
            m.points.append(JointTrajectoryPoint(positions=p.tolist(), velocities=v.tolist(), accelerations=a.tolist(),
                                                 time_from_start=dur(t0 + k * dt)))
        t0 += T
    return m


def stamp_s(m):
    return m.header.stamp.sec + m.header.stamp.nanosec * 1e-9


def check_limits(states):
    """Measured positions and velocities within the Panda's limits; accelerations (differences of
    the measured velocities) within its acceleration limits."""
    q = np.array([m.position[:7] for m in states])
    v = np.array([m.velocity[:7] for m in states])
    t = np.array([stamp_s(m) for m in states])
    check(np.all(q >= LIM["lower"]) and np.all(q <= LIM["upper"]), "a position outside the Panda's limits")
    vmax = np.abs(v).max(axis=0) / LIM["velocity"]
    check(vmax.max() <= 1.0, f"velocity beyond the limits (fractions {vmax.round(3)})")
    dt = np.diff(t)
    ok = dt > 1e-4
    acc = np.abs(np.diff(v, axis=0)[ok] / dt[ok, None]).max(axis=0) / LIM["acceleration"]
    check(acc.max() <= 1.0, f"acceleration beyond the limits (fractions {acc.round(3)})")
    return vmax.max(), acc.max()


def case_trajectory():
    latency = 0.08
    cell = Cell("--latency-ms", str(latency * 1e3))
    c = Client()
    c.ready()
    c.spin_for(0.5)
    check(np.abs(c.q() - READY).max() < 1e-3, f"not at READY under gravity: {c.q() - READY}")
    names = list(c.js[-1].name)
    check(names == ARM + FINGERS, f"/joint_states names {names}")
    check(abs(c.js[-1].position[7] - 0.04) < 1e-3 and abs(c.js[-1].position[8] - 0.04) < 1e-3, "fingers not open at start")
    q1 = READY + np.array([0.4, 0.3, -0.3, 0.4, 0.3, -0.3, 0.5])
    q2 = READY + np.array([-0.2, 0.1, 0.2, 0.2, -0.2, 0.2, -0.3])
    m = trajectory([(READY, q1, 2.0), (q1, q2, 1.5)])
    n_js = len(c.js)
    t_pub = time.time()
    c.traj_pub.publish(m)
    c.spin_for(4.5)
    states = c.js[n_js:]
    err = np.abs(c.q() - q2)
    check(err.max() < 2e-3, f"final joint error {err.round(5)}")
    # Started only after the latency: the first sample 1 mrad from READY comes no earlier than
    # the reference itself gets there, counted from publish + latency.
    t_thr = next(t for t in np.arange(0, 2, 1e-3) if np.abs(min_jerk(READY, q1, 2.0, t)[0] - READY).max() > 1e-3)
    onset = next(stamp_s(s) for s in states if np.abs(np.array(s.position[:7]) - READY).max() > 1e-3)
    check(onset >= t_pub + latency + t_thr - 0.02, f"moved {onset - t_pub:.3f} s after publish: before latency {latency} + {t_thr:.3f} s")
    check(onset <= t_pub + latency + t_thr + 0.5, f"moved only {onset - t_pub:.3f} s after publish")
    moving = [s for s in c.state if t_pub + latency + 0.05 < stamp_s(s) < t_pub + latency + 3.5]
    track = max(np.abs(s.error.positions).max() for s in moving)
    check(track < 0.05, f"tracking error {track:.4f} rad while moving")
    check(len(moving[0].reference.positions) == 7 and len(moving[0].output.effort) == 7, "controller_state fields")
    vmax, amax = check_limits(states)
    gaps = np.diff([stamp_s(s) for s in states])
    check(abs(np.median(gaps) - 0.004) < 0.001, f"/joint_states median period {np.median(gaps) * 1e3:.2f} ms (250 Hz wanted)")
    cell.stop()
    print(f"followed {len(m.points)} points: final error {err.max():.2e} rad, tracking {track:.4f} rad, onset {onset - t_pub:.3f} s "
          f"(latency {latency} s + {t_thr:.3f} s), peak velocity {vmax:.2f} / acceleration {amax:.2f} of the limits")


def case_invalid():
    cell = Cell("--noise-rad", "1e-4", "--object-urdf", OBJECT, "--pose-error-m", "0.03", "--seed", "3")
    c = Client()
    c.ready()
    line = cell.wait_for("episode -1:")
    off = np.array([float(x) for x in re.search(r"pose error \[([^\]]*)\]", line).group(1).split(",")])
    check(abs(np.hypot(off[0], off[1]) - 0.03) < 1e-3 and off[2] == 0.0, f"pose error {off} is not 0.03 m horizontally")
    q_far = (READY + 0.3).tolist()

    def msg(points, names=ARM, stamp=None):
        m = JointTrajectory(joint_names=names, points=points)
        if stamp is not None:
            m.header.stamp.sec, m.header.stamp.nanosec = int(stamp), int((stamp % 1) * 1e9)
        return m

    P = lambda q, t, v=(): JointTrajectoryPoint(positions=list(q), velocities=list(v), time_from_start=dur(t))  # noqa: E731
    bad = [
        (msg([P(q_far, 1.0, [0.1] + [0.0] * 6)]), "Velocity of last trajectory point of joint panda_joint1 is not zero: 0.1"),
        (msg([P(q_far[:6], 1.0)], names=ARM[:6]), "Joints on incoming trajectory don't match the controller joints."),
        (msg([P(q_far, 1.0)], stamp=time.time() - 5.0), "that ends in the past"),
        (msg([P(q_far, 1.0), P(q_far, 1.0)]), "Time between points 0 and 1 is not strictly increasing"),
        (msg([P(q_far[:6], 1.0)]), "Mismatch between joint_names size (7) and positions (6) at point #0."),
    ]
    c.spin_for(0.3)
    n0 = len(c.js)
    for m, _ in bad:
        c.traj_pub.publish(m)
    for _, text in bad:
        cell.wait_for(text, 5, node=c)
    c.spin_for(1.5)
    q = np.array([s.position[:7] for s in c.js[n0:]])
    dev, sd = np.abs(q.mean(axis=0) - READY).max(), q.std(axis=0)
    check(dev < 2e-4, f"the arm moved after rejected commands: mean off READY by {dev:.2e} rad")
    check(np.all(sd > 0.5e-4) and np.all(sd < 2e-4), f"/joint_states noise std {sd.round(6)} (1e-4 wanted)")
    c.traj_pub.publish(msg([P(q_far, 2.0, [0.0] * 7)]))
    c.spin_for(3.0)
    err = np.abs(c.q() - q_far).max()
    check(err < 2e-3, f"a valid command after the rejected ones not followed: error {err:.4f}")
    cell.stop()
    print(f"{len(bad)} invalid commands rejected with the controller's reasons; held (mean {dev:.1e} rad off, noise std "
          f"{sd.mean():.1e}); then followed a valid one to {err:.1e} rad; pose error {np.round(off, 4).tolist()}")


def goal(m, **kw):
    return FollowJointTrajectory.Goal(trajectory=m, **kw)


def case_action():
    cell = Cell()
    c = Client()
    c.ready([c.fjt])
    q1 = READY + np.array([0.3, 0.2, -0.2, 0.3, 0.2, -0.2, 0.3])
    fb = []
    gh = c.send(c.fjt, goal(trajectory([(READY, q1, 1.5)])), lambda f: fb.append(f.feedback))
    check(gh.accepted, "a valid goal was rejected")
    r = c.result(gh)
    check(r.status == GoalStatus.STATUS_SUCCEEDED and r.result.error_code == 0 and r.result.error_string == "Goal successfully reached!",
          f"valid goal: status {r.status}, {r.result.error_code} {r.result.error_string!r}")
    check(len(fb) >= 10 and len(fb[-1].actual.positions) == 7 and fb[-1].joint_names == ARM, f"{len(fb)} feedback messages")
    check(np.abs(c.q() - q1).max() < 3e-3, f"succeeded {np.abs(c.q() - q1).max():.4f} rad from the goal")
    indices = [f.index for f in fb]
    check(indices == sorted(indices) and indices[-1] >= 5, f"feedback index {indices}")

    bad = trajectory([(q1, READY, 1.0)])
    bad.points[-1].velocities[3] = 0.2
    gh = c.send(c.fjt, goal(bad))
    check(not gh.accepted, "a goal with a moving last point was accepted")
    cell.wait_for("Velocity of last trajectory point of joint panda_joint4 is not zero: 0.2", 5, node=c)

    first = c.send(c.fjt, goal(trajectory([(q1, READY, 3.0)])))
    c.spin_for(0.5)
    second = c.send(c.fjt, goal(trajectory([(c.q(), q1, 1.5)])))
    r1, r2 = c.result(first), c.result(second)
    check(r1.status == GoalStatus.STATUS_ABORTED and r1.result.error_code == FollowJointTrajectory.Result.INVALID_GOAL
          and r1.result.error_string == "Current goal preempted by new incoming action.", f"preempted goal: {r1.status} {r1.result}")
    check(r2.status == GoalStatus.STATUS_SUCCEEDED, f"preempting goal: {r2.status} {r2.result}")

    # A topic trajectory does not end the active goal: the goal is judged on what plays now.
    gh = c.send(c.fjt, goal(trajectory([(q1, READY, 3.0)])))
    c.spin_for(0.5)
    q_mid, t_topic = c.q(), time.time()
    c.traj_pub.publish(trajectory([(q_mid, q1, 1.0)]))
    r = c.result(gh)
    check(r.status == GoalStatus.STATUS_SUCCEEDED and time.time() - t_topic < 2.0 and np.abs(c.q() - q1).max() < 3e-3,
          f"goal overtaken by a topic trajectory: {r.status} {r.result} after {time.time() - t_topic:.2f} s, {np.abs(c.q() - q1).max():.4f} rad from its end")

    tight = [JointTolerance(name=n, position=1e-6) for n in ARM]
    gh = c.send(c.fjt, goal(trajectory([(q1, READY, 1.0)]), goal_tolerance=tight, goal_time_tolerance=dur(0.02)))
    r = c.result(gh)
    check(r.status == GoalStatus.STATUS_ABORTED and r.result.error_code == FollowJointTrajectory.Result.GOAL_TOLERANCE_VIOLATED
          and re.fullmatch(r"Aborted due to goal_time_tolerance exceeding by 0\.0\d{5} seconds", r.result.error_string),
          f"goal tolerance 1e-6 rad within 0.02 s: {r.status} {r.result}")

    c.spin_for(0.3)
    gh = c.send(c.fjt, goal(trajectory([(c.q(), q1, 1.0)]), path_tolerance=[JointTolerance(name=n, position=1e-5) for n in ARM]))
    r = c.result(gh)
    check(r.status == GoalStatus.STATUS_ABORTED and r.result.error_code == FollowJointTrajectory.Result.PATH_TOLERANCE_VIOLATED
          and r.result.error_string == "Aborted due to path tolerance violation", f"path tolerance 1e-5 rad: {r.status} {r.result}")

    c.spin_for(0.3)
    q_from = c.q()
    gh = c.send(c.fjt, goal(trajectory([(q_from, q1, 3.0)])))
    c.spin_for(0.6)
    fut = gh.cancel_goal_async()
    spin_until(c, fut.done, timeout=5, what="the cancel answer")
    q_cancel = c.q()
    r = c.result(gh)
    check(r.status == GoalStatus.STATUS_CANCELED and r.result.error_code == 0, f"canceled goal: {r.status} {r.result}")
    c.spin_for(1.0)
    q_c = c.q()
    c.spin_for(0.5)
    check(np.abs(c.q() - q_c).max() < 1e-3, f"the arm kept moving after cancel: {np.abs(c.q() - q_c).max():.4f} rad")
    check(np.abs(q_c - q_cancel).max() < 0.02, f"not held where canceled: {np.abs(q_c - q_cancel).max():.4f} rad away")
    check(np.abs(q_c - q_from).max() > 0.01 and np.abs(q_c - q1).max() > 0.05, f"the canceled goal did not stop midway: at {q_c}")
    cell.stop()
    print(f"goal succeeded ({len(fb)} feedback), bad goal rejected, preemption aborted the first with INVALID_GOAL, "
          f"goal and path tolerances aborted, cancel held the arm")


def case_gripper():
    cell = Cell("--move-stall-timeout-s", "1.0")
    c = Client()
    c.ready(c.grip.values())

    def run(name, g, timeout=15, fb=None):
        gh = c.send(c.grip[name], g, fb)
        check(gh.accepted, f"{name} goal rejected (franka_gripper accepts every goal)")
        return c.result(gh, timeout)

    r = run("homing", Homing.Goal())
    check(r.status == GoalStatus.STATUS_SUCCEEDED and r.result.success and r.result.error == "", f"homing: {r.status} {r.result}")
    fb = []
    r = run("move", Move.Goal(width=0.05, speed=0.1), fb=lambda f: fb.append(f.feedback.current_width))
    c.spin_for(0.1)
    check(r.status == GoalStatus.STATUS_SUCCEEDED and r.result.success, f"move to 0.05: {r.status} {r.result}")
    check(abs(c.width() - 0.05) < 1e-3 and fb and fb[0] > fb[-1], f"after move to 0.05: width {c.width():.4f}, feedback {fb[:1]}..{fb[-1:]}")
    js = c.js[-1]
    check(abs(js.position[7] + js.position[8] - c.width()) < 1e-3, "/joint_states fingers disagree with the gripper's")

    fb = []
    g = Grasp.Goal(width=0.03, speed=0.1, force=20.0)
    g.epsilon.inner = g.epsilon.outer = 0.005
    r = run("grasp", g, fb=lambda f: fb.append(f.feedback.current_width))
    c.spin_for(0.1)
    check(r.status == GoalStatus.STATUS_ABORTED and not r.result.success and r.result.error == "", f"grasp on nothing: {r.status} {r.result}")
    check(c.width() < 0.03 - 0.005 and fb[-1] < 0.025, f"grasp on nothing: width {c.width():.4f}, last feedback {fb[-1]:.4f}")

    r = run("gripper_action", GripperCommand.Goal(command=GripperCommandMsg(position=0.03, max_effort=20.0)))
    check(r.status == GoalStatus.STATUS_SUCCEEDED and r.result.reached_goal and abs(r.result.position - 0.06) < 1e-3,
          f"gripper_action open to 0.06: {r.status} {r.result}")
    r = run("gripper_action", GripperCommand.Goal(command=GripperCommandMsg(position=0.01, max_effort=20.0)))
    check(r.status == GoalStatus.STATUS_ABORTED and not r.result.reached_goal and r.result.position < 0.015,
          f"gripper_action grasp at 0.02 on nothing: {r.status} {r.result}")
    r = run("gripper_action", GripperCommand.Goal(command=GripperCommandMsg(position=0.05, max_effort=20.0)))
    check(r.status == GoalStatus.STATUS_ABORTED and not r.result.reached_goal and r.result.position == 0.0, f"out of range: {r.status} {r.result}")
    cell.wait_for("GripperServer: Commanding out of range width! max_width = 0.080000 command = 0.100000", 5, node=c)

    r = run("move", Move.Goal(width=0.1, speed=0.1))
    check(r.status == GoalStatus.STATUS_ABORTED and r.result.error == "libfranka gripper: Command failed!", f"move to 0.1: {r.status} {r.result}")
    cell.wait_for("move: width 0.1 m outside [0, 0.08] m", 5, node=c)

    slow = c.send(c.grip["move"], Move.Goal(width=0.08, speed=0.02))
    c.spin_for(0.4)
    fast = c.send(c.grip["move"], Move.Goal(width=0.04, speed=0.1))
    r1, r2 = c.result(slow), c.result(fast)
    check(r1.status == GoalStatus.STATUS_ABORTED and r1.result.error == "libfranka gripper: Command aborted!", f"preempted move: {r1.status} {r1.result}")
    check(r2.status == GoalStatus.STATUS_SUCCEEDED, f"preempting move: {r2.status} {r2.result}")

    slow = c.send(c.grip["move"], Move.Goal(width=0.0, speed=0.02))
    c.spin_for(0.3)
    resp = c.call(c.stop_srv)
    r = c.result(slow)
    check(resp.success and r.status == GoalStatus.STATUS_ABORTED and r.result.error == "libfranka gripper: Command aborted!",
          f"stop: {resp}, the running move: {r.status} {r.result}")
    w = c.width()
    c.spin_for(0.3)
    check(0.005 < w < 0.04 and abs(c.width() - w) < 5e-4, f"after stop the fingers moved on: {w:.4f} -> {c.width():.4f}")
    cell.stop()
    print("homing, move, grasp on nothing (the real width), gripper_action both ways and out of range, bad move, preemption, stop: as franka_gripper")


def handle_target(urdf, joint, pos, orn, start):
    """Where the centre of the handle of `joint`'s part is for this pose (a pybullet of our own
    with the same URDF)."""
    import json
    import pybullet as pb
    cid = pb.connect(pb.DIRECT)
    body = pb.loadURDF(os.path.join(ROOT, urdf), basePosition=pos, baseOrientation=orn, useFixedBase=True, physicsClientId=cid)
    ann = json.load(open(os.path.join(ROOT, urdf.replace(".urdf", ".json"))))
    drawer = next(p for p in ann["parts"] if p.get("joint") and p["joint"]["name"] == joint)
    handle = next(p for p in ann["parts"] if p["kind"] == "handle" and p["related_part"] == drawer["name"])
    by_name = {pb.getJointInfo(body, j, physicsClientId=cid)[1].decode(): j for j in range(pb.getNumJoints(body, physicsClientId=cid))}
    link = next(j for j in by_name.values() if pb.getJointInfo(body, j, physicsClientId=cid)[12].decode() == handle["link"])
    pb.resetJointState(body, by_name[joint], start, physicsClientId=cid)
    ls = pb.getLinkState(body, link, computeForwardKinematics=True, physicsClientId=cid)
    centre = np.mean(np.array(handle["bbox_link_m"]), axis=0)
    world = pb.multiplyTransforms(ls[4], ls[5], centre.tolist(), [0, 0, 0, 1])[0]
    pb.disconnect(cid)
    return np.array(world)


class Ik:
    """IK for pybullet's Panda to panda_grasptarget, the hand pointing forward (base +x) with the
    fingers closing vertically (across a horizontal bar that runs along y)."""

    def __init__(self):
        import pybullet as pb
        import pybullet_data
        self.pb = pb
        self.c = pb.connect(pb.DIRECT)
        self.panda = pb.loadURDF(os.path.join(pybullet_data.getDataPath(), "franka_panda/panda.urdf"), useFixedBase=True, physicsClientId=self.c)
        # Hand z (approach) = base +x, hand y (finger travel) = base z, so hand x = base y.
        self.orn = [0.5, 0.5, 0.5, 0.5]
        self.seed = np.array([0.0, -0.2, 0.0, -2.3, 0.0, 3.5, -math.pi / 4])  # near such poses, within the limits

    def tcp(self, q):
        for i, v in enumerate(q):
            self.pb.resetJointState(self.panda, i, v, physicsClientId=self.c)
        return np.array(self.pb.getLinkState(self.panda, 11, computeForwardKinematics=True, physicsClientId=self.c)[4])

    def solve(self, xyz, seed):
        """Damped least squares on pybullet's Jacobian, clamped to the Panda's limits."""
        pb, q = self.pb, np.array(seed, dtype=float)
        want = np.array(pb.getMatrixFromQuaternion(self.orn)).reshape(3, 3)
        for _ in range(300):
            for i, v in enumerate(q):
                pb.resetJointState(self.panda, i, v, physicsClientId=self.c)
            st = pb.getLinkState(self.panda, 11, computeForwardKinematics=True, physicsClientId=self.c)
            r = np.array(pb.getMatrixFromQuaternion(st[5])).reshape(3, 3)
            e_rot = 0.5 * sum(np.cross(r[:, k], want[:, k]) for k in range(3))
            e = np.concatenate([np.subtract(xyz, st[4]), e_rot])
            if np.linalg.norm(e[:3]) < 2e-4 and np.linalg.norm(e[3:]) < 2e-3:
                return q
            full = q.tolist() + [0.04, 0.04]
            lin, ang = pb.calculateJacobian(self.panda, 11, [0, 0, 0], full, [0.0] * 9, [0.0] * 9, physicsClientId=self.c)
            j = np.vstack([np.array(lin)[:, :7], np.array(ang)[:, :7]])
            dq = j.T @ np.linalg.solve(j @ j.T + 1e-3 * np.eye(6), e)
            dq *= min(1.0, 0.1 / np.abs(dq).max())  # small steps: it converges from READY
            q = np.clip(q + dq, LIM["lower"] + 0.005, LIM["upper"] - 0.005)
        fail(f"IK to {list(xyz)} did not converge: {np.linalg.norm(e[:3]):.4f} m, {np.linalg.norm(e[3:]):.3f} rad off")


CABINET = "assets/objects/heldout_intra/heldout_intra_020.urdf"  # three drawers, the top one's handle high enough to reach


def task(episode, pos, yaw, start=0.0):
    """A TaskInfo as the twin announces an open_drawer episode of CABINET placed at pos, yaw."""
    import json
    ann = json.load(open(os.path.join(ROOT, CABINET.replace(".urdf", ".json"))))
    part = max((p for p in ann["parts"] if p["kind"] == "drawer"), key=lambda p: p["joint"]["origin_m"][2])  # the top drawer
    m = TaskInfo(episode=episode, task="open_drawer", object_id=ann["id"], split=ann["split"], joint=part["joint"]["name"],
                 target_part=part["name"], joint_type="prismatic", lower=part["joint"]["lower"], upper=part["joint"]["upper"],
                 target_motion=0.2, object_urdf=CABINET, start_position=start)
    m.object_pose.position.x, m.object_pose.position.y, m.object_pose.position.z = map(float, pos)
    m.object_pose.orientation.z, m.object_pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return m


def case_cabinet():
    cell = Cell()
    c = Client()
    c.ready([c.grip["grasp"]])
    pos, yaw = [0.95, 0.03, 0.05], math.pi  # front 0.7 m ahead, as the twin places it, on a 5 cm plinth
    ep1 = task(1, pos, yaw)
    c.task_pub.publish(ep1)
    cell.wait_for("episode 1: heldout_intra_020.urdf at [0.95, 0.03, 0.05]", 10, node=c)
    joints = ["drawer_0_joint", "drawer_1_joint", "drawer_2_joint"]
    spin_until(c, lambda: c.obj and c.obj[-1].name == joints and c.progress, timeout=5, what="/cell/object_joint_states and task_progress")
    check(np.abs(c.obj[-1].position).max() < 1e-3 and abs(c.progress[-1]) < 1e-3, f"drawers at start {c.obj[-1].position}, progress {c.progress[-1]}")
    target = joints.index(ep1.joint)

    h = handle_target(CABINET, ep1.joint, pos, [0, 0, math.sin(yaw / 2), math.cos(yaw / 2)], 0.0)
    ik = Ik()
    q_pre = ik.solve(h - [0.10, 0, 0], ik.seed)
    q_grasp = ik.solve(h, q_pre)
    c.traj_pub.publish(trajectory([(READY, q_pre, 2.5), (q_pre, q_grasp, 1.0)]))
    c.spin_for(4.0)
    tcp = ik.tcp(c.q())
    check(np.linalg.norm(tcp - h) < 3e-3, f"the TCP {tcp.round(4).tolist()} is not at the handle {h.round(4).tolist()}: "
          f"q {c.q().round(3).tolist()}, wanted {q_grasp.round(3).tolist()} via {q_pre.round(3).tolist()}")
    g = Grasp.Goal(width=0.014, speed=0.05, force=40.0)
    g.epsilon.inner = g.epsilon.outer = 0.005
    r = c.result(c.send(c.grip["grasp"], g))
    check(r.status == GoalStatus.STATUS_SUCCEEDED and r.result.success,
          f"grasp of the handle (a bar 14 mm thick) at {h.round(4).tolist()}: {r.status} {r.result}, width {c.width():.4f}")
    pull, seg, q = 0.15, [], q_grasp
    for k in range(1, 6):
        nxt = ik.solve(h - [pull * k / 5, 0, 0], q)
        seg.append((q, nxt, 0.6))
        q = nxt
    c.traj_pub.publish(trajectory(seg, dt=0.2))
    c.spin_for(3.5)
    # The drawer's state and the score are two topics: their latest samples are of the same
    # instant only once the drawer is at rest (a loaded cell may still be finishing the pull).
    same = lambda: abs(c.progress[-1] - c.obj[-1].position[target]) < 1e-6  # noqa: E731
    t0 = time.time()
    while not same() and time.time() - t0 < 10:
        rclpy.spin_once(c, timeout_sec=0.01)
    opened, progress = c.obj[-1].position[target], c.progress[-1]
    check(opened > 0.1 and same(), f"pulled {pull} m: drawer at {opened:.6f}, progress {progress:.6f}")
    others = np.delete(np.array(c.obj[-1].position), target)
    check(np.abs(others).max() < 2e-3, f"the other drawers moved: {c.obj[-1].position}")
    check(0.009 < c.width() < 0.019, f"the handle slipped: width {c.width():.4f}")

    floor = [0.93, -0.04, 0.0]
    c.task_pub.publish(task(2, floor, yaw, start=0.05))
    cell.wait_for("episode 2: heldout_intra_020.urdf at [0.93, -0.04, 0.0]", 10, node=c)
    c.spin_for(0.5)
    check(np.abs(c.q() - READY).max() < 2e-3 and abs(c.width() - 0.08) < 1e-3, f"not set up: arm {c.q() - READY}, width {c.width()}")
    want = [0.05 if j == target else 0.0 for j in range(3)]
    check(np.abs(np.subtract(c.obj[-1].position, want)).max() < 1e-3 and abs(c.progress[-1]) < 1e-3, f"drawers {c.obj[-1].position} ({want} wanted)")
    check(c.judged[-1:] == [2], f"/cell/task shows episodes {c.judged}, not the one set up (2)")
    resp = c.call(c.reset_srv)
    check(resp.success, f"/cell/reset: {resp}")
    spin_until(c, lambda: cell.count("episode 2:") == 2, timeout=5, what="/cell/reset to set the episode up again")
    cell.stop()
    print(f"cabinet at the announced pose on a plinth: handle grasped by contact and friction at {h.round(3).tolist()}, drawer pulled to "
          f"{opened:.3f} m (progress {progress:.3f}); episode 2 on the floor reset arm, gripper and drawer; /cell/reset")


def look_at(eye, target, up):
    """An optical frame's quaternion (x y z w) at eye: z towards target, -y towards up."""
    z = np.subtract(target, eye) / np.linalg.norm(np.subtract(target, eye))
    y = -(np.asarray(up) - np.dot(up, z) * z)
    y /= np.linalg.norm(y)
    r = np.stack([np.cross(y, z), y, z], axis=1)
    w = math.sqrt(max(1e-12, 1 + np.trace(r))) / 2
    if w > 0.1:
        return [(r[2, 1] - r[1, 2]) / (4 * w), (r[0, 2] - r[2, 0]) / (4 * w), (r[1, 0] - r[0, 1]) / (4 * w), w]
    i = int(np.argmax(np.diag(r)))
    j, k = (i + 1) % 3, (i + 2) % 3
    v = math.sqrt(1 + r[i, i] - r[j, j] - r[k, k]) / 2
    q = [0.0] * 3
    q[i], q[j], q[k] = v, (r[j, i] + r[i, j]) / (4 * v), (r[k, i] + r[i, k]) / (4 * v)
    return q + [(r[k, j] - r[j, k]) / (4 * v)]


def case_cameras():
    from sensor_msgs.msg import CameraInfo, Image
    from geometry_msgs.msg import TransformStamped
    from tf2_msgs.msg import TFMessage
    body = [0.36091, 0.43015, 0.31974]  # heldout_intra_000's body_size_m
    centre = [0.7 + body[0] / 2, 0.0, 0.0]  # the cell's default placement of it
    cell = Cell("--cameras", "--camera-hz", "2", "--object-urdf", OBJECT)
    c = Client()
    c.ready()
    # The twin's rig around a target (nodes/core/twin/src/camera/rig.rs), small images.
    target = [centre[0] - body[0] / 2, 0.0, 0.25]
    rig = {"top": ([target[0] - 0.05, 0.0, target[2] + 1.3], [1.0, 0, 0]),
           "left": ([target[0] - 0.55, 0.75, target[2] + 0.55], [0, 0, 1.0]),
           "right": ([target[0] - 0.55, -0.75, target[2] + 0.55], [0, 0, 1.0])}
    w, h = 160, 120
    f = w * 615.0 / 640.0
    K = [f, 0.0, w / 2 - 0.5, 0.0, f, h / 2 - 0.5, 0.0, 0.0, 1.0]
    latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    tf_pub = c.create_publisher(TFMessage, "/tf_static", latched)
    poses, tfm = {}, TFMessage()
    for n, (eye, up) in rig.items():
        t = TransformStamped(child_frame_id=f"camera_{n}_color_optical_frame")
        t.header.frame_id = "panda_link0"
        t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = eye
        q = look_at(eye, target, up)
        t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w = q
        tfm.transforms.append(t)
        poses[n] = (np.array(eye), q)
    tf_pub.publish(tfm)
    info_pubs = {n: c.create_publisher(CameraInfo, f"/camera_{n}/color/camera_info", 10) for n in rig}
    got = {}
    for n in rig:
        for stream in ("color/image_raw", "aligned_depth_to_color/image_raw", "color/camera_info", "aligned_depth_to_color/camera_info"):
            typ = Image if stream.endswith("image_raw") else CameraInfo
            c.create_subscription(typ, f"/cell/camera_{n}/{stream}", lambda m, k=(n, stream): got.setdefault(k, []).append(m), 10)
    c.create_timer(0.2, lambda: [p.publish(CameraInfo(width=w, height=h, k=K, distortion_model="plumb_bob", d=[0.0] * 5,
                                                       r=[1.0, 0, 0, 0, 1.0, 0, 0, 0, 1.0], p=[f, 0, K[2], 0, 0, f, K[5], 0, 0, 0, 1, 0]))
                                 for p in info_pubs.values()])
    spin_until(c, lambda: len(got) == 12 and all(len(v) >= 2 for v in got.values()), timeout=40,
               what=lambda: f"two frames on every camera topic under /cell (have {sorted((k, len(v)) for k, v in got.items())})")
    for n in rig:
        color, depth = got[(n, "color/image_raw")][-1], got[(n, "aligned_depth_to_color/image_raw")][-1]
        info = got[(n, "color/camera_info")][-1]
        frame = f"camera_{n}_color_optical_frame"
        check((color.encoding, color.width, color.height, color.step, len(color.data)) == ("rgb8", w, h, 3 * w, 3 * w * h), f"{n} color {color.encoding} {color.width}x{color.height}")
        check((depth.encoding, depth.step, depth.is_bigendian, len(depth.data)) == ("16UC1", 2 * w, 0, 2 * w * h), f"{n} depth {depth.encoding}")
        check(color.header.frame_id == frame == depth.header.frame_id == info.header.frame_id, f"{n} frames {color.header.frame_id}")
        check(color.header.stamp == depth.header.stamp and list(info.k) == K, f"{n}: color and depth stamps or K differ")
    # The top camera's depth deprojected into panda_link0: the table at z = 0, the cabinet's top
    # at its height, where they are.
    d = np.frombuffer(bytes(got[("top", "aligned_depth_to_color/image_raw")][-1].data), dtype="<u2").reshape(h, w) / 1000.0
    v, u = np.nonzero(d > 0)
    z = d[v, u]
    pts_cam = np.stack([(u - K[2]) / f * z, (v - K[5]) / f * z, z], axis=1)
    eye, q = poses["top"]
    x_, y_, z_, w_ = q
    R = np.array([[1 - 2 * (y_ * y_ + z_ * z_), 2 * (x_ * y_ - z_ * w_), 2 * (x_ * z_ + y_ * w_)],
                  [2 * (x_ * y_ + z_ * w_), 1 - 2 * (x_ * x_ + z_ * z_), 2 * (y_ * z_ - x_ * w_)],
                  [2 * (x_ * z_ - y_ * w_), 2 * (y_ * z_ + x_ * w_), 1 - 2 * (x_ * x_ + y_ * y_)]])
    pts = pts_cam @ R.T + eye
    inside = (np.abs(pts[:, 0] - centre[0]) < body[0] / 2 - 0.03) & (np.abs(pts[:, 1]) < body[1] / 2 - 0.03)
    table = (pts[:, 0] > -0.4) & (np.abs(pts[:, 1]) < 0.9) & ~((np.abs(pts[:, 0] - centre[0]) < body[0] / 2 + 0.03) & (np.abs(pts[:, 1]) < body[1] / 2 + 0.03))
    top_z, table_z = np.median(pts[inside, 2]), np.abs(pts[table & (pts[:, 2] < 0.05), 2])
    check(inside.sum() > 100 and abs(top_z - body[2]) < 0.01, f"cabinet top at {top_z:.4f} m ({inside.sum()} points), {body[2]} wanted")
    check(len(table_z) > 500 and np.percentile(table_z, 90) < 0.005, f"table points {len(table_z)}, 90th percentile |z| {np.percentile(table_z, 90) if len(table_z) else 0:.4f}")
    cell.stop()
    print(f"3 cameras under /cell at {w}x{h}: rgb8 + 16UC1 in the twin's optical frames; top depth through /tf_static: "
          f"cabinet top {top_z:.4f} m ({body[2]}), {len(table_z)} table points within {np.percentile(table_z, 90) * 1e3:.1f} mm of z = 0")


rclpy.init()
ok = False
try:
    {"trajectory": case_trajectory, "invalid": case_invalid, "action": case_action, "gripper": case_gripper,
     "cabinet": case_cabinet, "cameras": case_cameras}[CASE]()
    ok = True
finally:
    _stop_cells(not ok)
print(f"OK bullet_cell {CASE}")
