#!/usr/bin/env python3
"""A Franka cell that is not the twin: a user's franka_ros2 robot PC with a real cabinet in front
of the arm, simulated by pybullet (its own Panda, `pybullet_data/franka_panda/panda.urdf`, and its
own dynamics), as one rclpy process.

- Arm: 1 kHz torque control. A joint_trajectory_controller (tests/cell/jtc.py: the stock
  checks, replacement and spline; tests/cell/jtc_goal.py: goals, tolerances, results) computes
  effort = Kp e + Kd de with franka_ros2's panda_arm_controller gains; the robot adds gravity
  (libfranka takes torques "without gravity and friction") and saturates at the joint torque
  limits. `/<controller>/joint_trajectory`, `/<controller>/follow_joint_trajectory`,
  `/<controller>/controller_state`; `/joint_states` (arm and fingers, as franka_ros2's bringup
  merges them).
- Gripper `/panda_gripper` (tests/cell/franka_gripper.py): `~/homing`, `~/move`, `~/grasp`,
  `~/gripper_action`, `~/stop`, `~/joint_states`. Fingers are force-limited motors; a grasp
  holds by contact and friction only.
- Cabinet: the episode on `/twin/task` (or the --object-* options) loaded at its pose, on a
  plinth when lifted; a new episode resets cabinet, arm (READY) and gripper (open), as an
  operator sets the cell up. `/cell/reset` (std_srvs/Trigger) does the same for the current
  episode. Scoring, which the stack never reads: `/cell/object_joint_states`,
  `/cell/task_progress` (motion in the task's direction), `/cell/task_success`, and
  `/cell/task` (latched: the /twin/task episode set up and scored).
- `--cameras`: the twin's three RGB-D cameras rendered in this world (tests/cell/bullet_cameras.py).

    bullet_cell.py [--controller panda_arm_controller] [--latency-ms 0] [--noise-rad 0] ...
Prints `bullet cell ready` once it serves."""
import argparse
import bisect
import faulthandler
import json
import math
import os
import random
import signal
import sys
import threading
import time
import traceback
from collections import deque
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pybullet as pb
import pybullet_data
import rclpy
from builtin_interfaces.msg import Time
from control_msgs.action import FollowJointTrajectory
from control_msgs.msg import JointTrajectoryControllerState
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.executors import MultiThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState
from std_msgs.msg import Bool, Float64
from std_srvs.srv import Trigger
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint
from twinloop_msgs.msg import TaskInfo

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # tests/
from cell import franka_gripper as fg  # noqa: E402
from cell.gripper_node import GripperActions  # noqa: E402
from cell.jtc import Jtc, Rejected, stamp_ns, validate  # noqa: E402
from cell.jtc_goal import DEACTIVATED, INVALID_GOAL, PREEMPTED, GoalSupervisor, default_tolerances, goal_tolerances  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
DT = 0.001  # franka_ros2's controller_manager update_rate 1000
READY = [0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4]  # twinloop's panda::READY
# franka_moveit_config/config/panda_ros_controllers.yaml, panda_arm_controller gains.
KP = np.array([600.0, 600.0, 600.0, 600.0, 250.0, 150.0, 50.0])
KD = np.array([30.0, 30.0, 30.0, 30.0, 10.0, 10.0, 5.0])
TAU_MAX = np.array([87.0] * 4 + [12.0] * 3)  # franka.md
ARM, FINGERS = list(range(7)), [9, 10]  # panda.urdf joint indices
TASKS = {"open_drawer": ("drawer", True), "close_drawer": ("drawer", False), "open_door": ("door", True), "close_door": ("door", False)}
TARGET_MOTION = {"drawer": 0.2, "door": 0.53}  # PartManip's success distances, as the twin's
SUCCESS_TOLERANCE = 0.01
TABLE = ([0.5, 0.0, -0.05], [1.0, 1.0, 0.05])  # the twin's table: centre and half extents, top at z = 0


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--controller", default="panda_arm_controller", help="joint_trajectory_controller name")
    p.add_argument("--gripper", default="panda_gripper", help="franka_gripper node name")
    p.add_argument("--prefix", default="panda_", help="joint name prefix in messages (panda_ or fr3_)")
    p.add_argument("--joint-states-hz", type=float, default=250.0)
    p.add_argument("--state-hz", type=float, default=50.0, help="controller_state and scoring topics")
    p.add_argument("--latency-ms", type=float, default=0.0, help="delay before the controller sees a trajectory or goal")
    p.add_argument("--noise-rad", type=float, default=0.0, help="std dev of the noise on /joint_states' arm positions")
    p.add_argument("--object-urdf", help="cabinet URDF (absolute or repository-relative) when /twin/task does not name one")
    p.add_argument("--object-pose", type=float, nargs=7, metavar=("X", "Y", "Z", "QX", "QY", "QZ", "QW"),
                   help="the cabinet base's pose in panda_link0 (default: the twin's placement without jitter)")
    p.add_argument("--start-position", type=float, default=None, help="target joint's start value (default: the task's)")
    p.add_argument("--task", choices=sorted(TASKS), default="open_drawer", help="task without /twin/task")
    p.add_argument("--pose-error-m", type=float, default=0.0, help="cabinet displaced by this, in a random horizontal direction per episode")
    p.add_argument("--pose-offset", type=float, nargs=3, default=[0.0, 0.0, 0.0], metavar=("DX", "DY", "DZ"),
                   help="cabinet displaced by this (m, panda_link0), on top of --pose-error-m")
    p.add_argument("--finger-friction", type=float, default=1.2, help="lateral friction of the fingers (the twin's default)")
    p.add_argument("--handle-friction", type=float, default=1.0, help="lateral friction of the handles (the twin's default)")
    p.add_argument("--object-damping", type=float, default=None, help="joint damping of the cabinet's joints (default: the URDF's)")
    p.add_argument("--goal-time", type=float, default=0.0, help="the controller's constraints.goal_time (s)")
    p.add_argument("--stopped-velocity-tolerance", type=float, default=0.01, help="the controller's constraints.stopped_velocity_tolerance")
    p.add_argument("--move-stall-timeout-s", type=float, default=100.0, help="a blocked gripper move gives up after this")
    p.add_argument("--cameras", action="store_true", help="render the twin's three RGB-D cameras in this world")
    p.add_argument("--camera-hz", type=float, default=0.5, help="camera frame sets per second (CPU rendering: about 1.3 s a set at 640x480)")
    p.add_argument("--camera-prefix", default="/cell", help="camera topics go under this prefix")
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args(argv)
    rates = (a.joint_states_hz, a.state_hz, a.camera_hz)
    if not all(math.isfinite(r) and 0 < r <= 1000 for r in rates):
        p.error("rates must be in (0, 1000] Hz")
    if not (a.latency_ms >= 0 and a.noise_rad >= 0 and a.pose_error_m >= 0 and a.goal_time >= 0 and a.stopped_velocity_tolerance >= 0):
        p.error("latency, noise, pose error and tolerances must be >= 0")
    if not (a.finger_friction > 0 and a.handle_friction > 0 and (a.object_damping is None or a.object_damping >= 0)):
        p.error("frictions must be > 0, damping >= 0")
    if a.object_pose is not None and abs(np.linalg.norm(a.object_pose[3:]) - 1) > 1e-3:
        p.error(f"--object-pose quaternion {a.object_pose[3:]} is not a unit quaternion")
    if a.object_urdf and not resolve(a.object_urdf).is_file():
        p.error(f"--object-urdf {a.object_urdf}: no such file ({resolve(a.object_urdf)})")
    return a


def resolve(path):
    p = Path(path)
    return p if p.is_absolute() else ROOT / p


@dataclass
class Episode:
    """A cabinet as an episode placed it (TaskInfo's fields or the command line)."""
    episode: int
    urdf: Path
    position: list  # as announced, before the pose error
    orientation: list  # x y z w
    start_position: float
    task: str
    joint: str
    target_motion: float


def annotation(urdf):
    j = urdf.with_suffix(".json")
    if not j.is_file():
        raise ValueError(f"{urdf}: no annotation {j.name} beside it (body_size_m, parts)")
    return json.loads(j.read_text())


def cli_episode(a, n):
    urdf = resolve(a.object_urdf)
    ann = annotation(urdf)
    kind, opens = TASKS[a.task]
    part = next((q for q in ann["parts"] if q["kind"] == kind and q.get("joint")), None)
    if part is None:
        raise ValueError(f"{urdf.name} has no {kind} for {a.task}")
    depth = ann["body_size_m"][0]
    pose = a.object_pose or [0.7 + depth / 2, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0]  # front (+x) facing the robot
    target = TARGET_MOTION[kind]
    start = a.start_position if a.start_position is not None else (0.0 if opens else min(target + 0.02, part["joint"]["upper"]))
    return Episode(n, urdf, list(pose[:3]), list(pose[3:]), start, a.task, part["joint"]["name"], target)


def task_episode(m, a):
    """The episode of a TaskInfo; the object from its fields when it carries them, else from the
    command line."""
    urdf = getattr(m, "object_urdf", "")
    if urdf:
        p, o = m.object_pose.position, m.object_pose.orientation
        ep = Episode(m.episode, resolve(urdf), [p.x, p.y, p.z], [o.x, o.y, o.z, o.w], m.start_position, m.task, m.joint, m.target_motion)
    elif a.object_urdf:
        ep = cli_episode(a, m.episode)
        ep.task, ep.joint, ep.target_motion = m.task, m.joint, m.target_motion
    else:
        raise ValueError("/twin/task names no object_urdf (an older twin) and there is no --object-urdf")
    if ep.task not in TASKS:
        raise ValueError(f"unknown task {ep.task!r}")
    if not ep.urdf.is_file():
        raise ValueError(f"object URDF {ep.urdf} not found")
    return ep


class World:
    """The pybullet scene: table, Panda, cabinet (and its plinth). No ROS here."""

    def __init__(self, a):
        self.a = a
        self.c = pb.connect(pb.DIRECT)
        pb.setTimeStep(DT, physicsClientId=self.c)
        pb.setGravity(0, 0, -9.81, physicsClientId=self.c)
        pb.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=self.c)
        self.static_box(*TABLE)
        self.panda = pb.loadURDF("franka_panda/panda.urdf", useFixedBase=True, flags=pb.URDF_USE_INERTIA_FROM_FILE, physicsClientId=self.c)
        for link in range(-1, pb.getNumJoints(self.panda, physicsClientId=self.c)):
            pb.changeDynamics(self.panda, link, linearDamping=0.0, angularDamping=0.0, physicsClientId=self.c)
        for f in FINGERS:
            pb.changeDynamics(self.panda, f, lateralFriction=a.finger_friction, physicsClientId=self.c)
        # Torque control: the default velocity motors off (they would act as brakes).
        pb.setJointMotorControlArray(self.panda, ARM, pb.VELOCITY_CONTROL, forces=[0.0] * 7, physicsClientId=self.c)
        self.obj = self.plinth = self.plinth_box = None
        self.obj_joints = []  # (index, name) of the cabinet's moving joints
        self.target = None  # index of the episode's joint
        self.tau = self.applied = np.zeros(7)
        self.reset_arm()

    def static_box(self, centre, half, orientation=(0, 0, 0, 1)):
        col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, physicsClientId=self.c)
        vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=half, rgbaColor=[0.6, 0.5, 0.4, 1], physicsClientId=self.c)
        return pb.createMultiBody(0, col, vis, basePosition=centre, baseOrientation=orientation, physicsClientId=self.c)

    def reset_arm(self):
        for i, q in zip(ARM, READY):
            pb.resetJointState(self.panda, i, q, 0.0, physicsClientId=self.c)
        for f in FINGERS:
            pb.resetJointState(self.panda, f, fg.MAX_WIDTH_M / 2, 0.0, physicsClientId=self.c)

    def load(self, ep, offset):
        """Places the episode's cabinet (displaced by `offset`) at its start position."""
        for b in (self.obj, self.plinth):
            if b is not None:
                pb.removeBody(b, physicsClientId=self.c)
        self.obj = self.plinth = self.plinth_box = None
        pos = [p + d for p, d in zip(ep.position, offset)]
        ann = annotation(ep.urdf)
        if pos[2] > 1e-3:  # stands on a plinth of its footprint, from the floor to its base
            depth, width = ann["body_size_m"][:2]
            self.plinth_box = ([pos[0], pos[1], pos[2] / 2], [depth / 2, width / 2, pos[2] / 2], list(ep.orientation))
            self.plinth = self.static_box(*self.plinth_box)
        self.placed = (str(ep.urdf), pos, list(ep.orientation))
        self.obj = pb.loadURDF(str(ep.urdf), basePosition=pos, baseOrientation=ep.orientation, useFixedBase=True, physicsClientId=self.c)
        handles = {q["link"] for q in ann["parts"] if q["kind"] == "handle"}
        self.obj_joints, self.target = [], None
        for j in range(pb.getNumJoints(self.obj, physicsClientId=self.c)):
            info = pb.getJointInfo(self.obj, j, physicsClientId=self.c)
            name, link = info[1].decode(), info[12].decode()
            if link in handles:
                pb.changeDynamics(self.obj, j, lateralFriction=self.a.handle_friction, physicsClientId=self.c)
            if info[2] == pb.JOINT_FIXED:
                continue
            pb.setJointMotorControl2(self.obj, j, pb.VELOCITY_CONTROL, force=0.0, physicsClientId=self.c)  # free joints
            if self.a.object_damping is not None:
                pb.changeDynamics(self.obj, j, jointDamping=self.a.object_damping, physicsClientId=self.c)
            q0 = ep.start_position if name == ep.joint else 0.0
            pb.resetJointState(self.obj, j, q0, 0.0, physicsClientId=self.c)
            self.obj_joints.append((j, name))
            if name == ep.joint:
                self.target = j
        if self.target is None:
            raise ValueError(f"{ep.urdf.name} has no joint {ep.joint!r} (has {[n for _, n in self.obj_joints]})")
        return pos

    def arm_state(self):
        st = pb.getJointStates(self.panda, ARM + FINGERS, physicsClientId=self.c)
        q = np.array([s[0] for s in st])
        v = np.array([s[1] for s in st])
        return q, v

    def step(self, effort, q_all, finger):
        """effort: the controller's 7 torques; finger: (width, width rate, force per finger)."""
        g = pb.calculateInverseDynamics(self.panda, list(q_all), [0.0] * 9, [0.0] * 9, physicsClientId=self.c)
        self.tau = np.clip(effort, -TAU_MAX, TAU_MAX)
        self.applied = self.tau + np.array(g[:7])
        pb.setJointMotorControlArray(self.panda, ARM, pb.TORQUE_CONTROL, forces=list(self.applied), physicsClientId=self.c)
        w, rate, force = finger
        for f in FINGERS:
            pb.setJointMotorControl2(self.panda, f, pb.POSITION_CONTROL, targetPosition=w / 2, force=force,
                                     maxVelocity=max(rate / 2, 1e-4), physicsClientId=self.c)
        pb.stepSimulation(physicsClientId=self.c)

    def object_state(self):
        if self.obj is None:
            return [], [], []
        st = pb.getJointStates(self.obj, [j for j, _ in self.obj_joints], physicsClientId=self.c)
        return [n for _, n in self.obj_joints], [s[0] for s in st], [s[1] for s in st]

    def scene(self):
        """What a renderer needs to draw the world now."""
        q, _ = self.arm_state()
        s = {"arm": q.tolist(), "plinth": self.plinth_box}
        if self.obj is not None:
            st = pb.getJointStates(self.obj, [j for j, _ in self.obj_joints], physicsClientId=self.c)
            s["object"] = {"urdf": self.placed[0], "position": self.placed[1], "orientation": self.placed[2],
                           "joints": [[j, x[0]] for (j, _), x in zip(self.obj_joints, st)]}
        return s

    def target_q(self):
        return pb.getJointState(self.obj, self.target, physicsClientId=self.c)[0] if self.obj is not None else None


def point(positions=(), velocities=(), accelerations=(), effort=()):
    return JointTrajectoryPoint(positions=[float(x) for x in positions], velocities=[float(x) for x in velocities],
                                accelerations=[float(x) for x in accelerations], effort=[float(x) for x in effort])


class Every:
    def __init__(self, hz):
        self.period, self.next = 1.0 / hz, 0.0

    def due(self, t):
        if t + 1e-9 < self.next:
            return False
        self.next = max(self.next + self.period, t)
        return True


class Cell:
    def __init__(self, a):
        self.a = a
        self.lock = threading.RLock()
        self.world = World(a)
        self.arm_names = [f"{a.prefix}joint{i}" for i in range(1, 8)]
        self.finger_names = [f"{a.prefix}finger_joint1", f"{a.prefix}finger_joint2"]
        self.jtc = Jtc(self.arm_names, READY)
        self.sup = GoalSupervisor(default_tolerances(7, a.goal_time, a.stopped_velocity_tolerance))
        self.hand = fg.FrankaHand(move_stall_timeout_s=a.move_stall_timeout_s)
        self.first_sample = False
        self.pending = deque()  # (arrival + latency in monotonic s, arrival number, JointTrajectory)
        self.arrivals = 0
        self.late, self.late_said = [], 0.0  # trajectories taken late, for the log
        self.homed_at = 0.0  # monotonic s of the last controller restart
        self.arm_goals = {}  # goal id -> [threading.Event, (state, Result) or None]
        self.rng = random.Random(a.seed)
        self.episode = None
        self.offset = [0.0, 0.0, 0.0]
        self.wall_offset = time.time() - time.monotonic()
        self.t_sim = time.monotonic()
        self.q, self.v = self.world.arm_state()
        self.desired = (list(READY), [0.0] * 7, [0.0] * 7)
        self.effort = np.zeros(7)
        self.every = {k: Every(hz) for k, hz in (("js", a.joint_states_hz), ("state", a.state_hz), ("grip", 50.0),
                                                 ("score", a.state_hz), ("cam", a.camera_hz))}
        self.build_ros()
        if a.object_urdf:  # episode -1: whatever /twin/task announces replaces it
            self.set_episode(cli_episode(a, -1))

    # ------------------------------------------------------------------ ROS interfaces
    def build_ros(self):
        a, g = self.a, ReentrantCallbackGroup()
        self.node = Node("bullet_cell")
        self.arm = Node(a.controller)
        self.grip = Node(a.gripper)
        cmd_qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
        latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.arm.create_subscription(JointTrajectory, "~/joint_trajectory", self.on_trajectory, cmd_qos, callback_group=g)
        ActionServer(self.arm, FollowJointTrajectory, "~/follow_joint_trajectory", self.execute_arm, callback_group=g,
                     goal_callback=self.on_arm_goal, handle_accepted_callback=self.on_arm_accepted, cancel_callback=self.on_arm_cancel)
        self.state_pub = self.arm.create_publisher(JointTrajectoryControllerState, "~/controller_state", 10)
        self.js_pub = self.node.create_publisher(JointState, "/joint_states", 10)
        self.gripper = GripperActions(self.grip, self.hand, self.lock, lambda: self.t_sim, self.finger_names, g)
        self.node.create_subscription(TaskInfo, "/twin/task", self.on_task, latched, callback_group=g)
        self.task_pub = self.node.create_publisher(TaskInfo, "/cell/task", latched)
        self.node.create_service(Trigger, "/cell/reset", self.on_reset, callback_group=g)
        self.obj_pub = self.node.create_publisher(JointState, "/cell/object_joint_states", 10)
        # The verdicts: a reader starved for a while must still get every one (keep seconds).
        self.progress_pub = self.node.create_publisher(Float64, "/cell/task_progress", 500)
        self.success_pub = self.node.create_publisher(Bool, "/cell/task_success", 500)
        self.cameras = None
        if a.cameras:
            from cell.bullet_cameras import BulletCameras
            self.cameras = BulletCameras(a.camera_prefix)
        self.nodes = [self.node, self.arm, self.grip]

    def log(self, node=None):
        return (node or self.node).get_logger()

    @staticmethod
    def log_at(node, level, text):
        # rclpy fixes a call site's severity at its first call: one site per severity.
        logger = node.get_logger()
        if level == "error":
            logger.error(text)
        elif level == "warn":
            logger.warning(text)
        else:
            logger.info(text)

    def wall_ns(self, t_mono):
        return int((t_mono + self.wall_offset) * 1e9)

    def stamp(self, t_mono):
        ns = self.wall_ns(t_mono)
        return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)

    # ------------------------------------------------------------------ episodes
    def on_task(self, m):
        with self.lock:
            if self.episode is not None and self.episode.episode == m.episode:
                return
            try:
                self.set_episode(task_episode(m, self.a))
            except ValueError as e:
                self.log().error(f"/twin/task episode {m.episode}: {e}")
                return
            self.task_pub.publish(m)  # the episode this judge now scores (`twinloop eval` waits for it)

    def set_episode(self, ep):
        """A new episode: a fresh pose error, then the cell set up for it."""
        d = self.a.pose_error_m
        th = random.Random(self.a.seed * 1_000_003 + ep.episode).uniform(0, 2 * math.pi)
        offset = [d * math.cos(th) + self.a.pose_offset[0], d * math.sin(th) + self.a.pose_offset[1], self.a.pose_offset[2]]
        self.set_up(ep, offset)

    def set_up(self, ep, offset):
        """As an operator between episodes: cabinet placed at its start, the arm at READY (its
        controller restarted: an active goal ends as on deactivation), the gripper open."""
        self.episode = None
        pos = self.world.load(ep, offset)  # raises ValueError for a cabinet that does not fit the episode
        self.episode, self.offset = ep, offset
        self.home()
        self.log().info(f"episode {ep.episode}: {ep.urdf.name} at {np.round(pos, 4).tolist()} (pose error "
                        f"{np.round(self.offset, 4).tolist()} m), {ep.joint} = {ep.start_position:.4f}, task {ep.task}")

    def home(self):
        """The arm at READY (its controller restarted: an active goal ends as on
        deactivation), the gripper open."""
        self.world.reset_arm()
        old = self.sup.goal
        self.sup = GoalSupervisor(self.sup.defaults)
        if old is not None:
            self.finish_arm_goal(old, "aborted", INVALID_GOAL, DEACTIVATED)
        self.jtc = Jtc(self.arm_names, READY)
        self.pending.clear()
        self.homed_at = time.monotonic()
        self.hand.reset()
        self.q, self.v = self.world.arm_state()

    def on_reset(self, _req, resp):
        with self.lock:
            if self.episode is None:  # the arm only: the cabinet comes with the first /twin/task
                self.home()
                resp.success, resp.message = True, "arm at READY; no episode yet (nothing on /twin/task, no --object-urdf)"
                return resp
            self.set_up(self.episode, self.offset)
        resp.success, resp.message = True, f"episode {self.episode.episode} set up again"
        return resp

    # ------------------------------------------------------------------ arm
    def on_trajectory(self, m, info):
        # A real JTC validates a message in its subscription callback, when it arrives, and its
        # 1 kHz loop never falls behind. Here the callback waits for the lock while the loop
        # catches up on physics (or an episode is set up), so the message is validated and
        # applied at the middleware's reception time (+ the modelled latency), in that order.
        # A message that arrived before the controller restarted (home()) went to the old
        # instance and is gone.
        rx_ns = info.get("received_timestamp") or 0  # 0 where the RMW does not give one
        arrived = rx_ns * 1e-9 - self.wall_offset if rx_ns else time.monotonic()
        with self.lock:
            now = time.monotonic()
            if now - arrived > 0.2:
                self.late.append(now - arrived)
                if now - self.late_said > 5.0:  # a summary every 5 s at most
                    self.log(self.arm).info(f"{len(self.late)} trajectories taken up to {max(self.late):.2f} s after they "
                                            "arrived (the cell's loop was behind; each applied at its arrival)")
                    self.late, self.late_said = [], now
            if arrived >= self.homed_at:
                self.arrivals += 1
                bisect.insort(self.pending, (arrived + self.a.latency_ms * 1e-3, self.arrivals, m))

    def take(self, m, now_ns, node=None):
        """The controller takes a trajectory (or logs why not and drops it)."""
        try:
            self.jtc.command(m, now_ns)
        except Rejected as e:
            self.log(node or self.arm).error(str(e))
            return False
        self.first_sample = True
        self.sup.new_trajectory()
        return True

    def hold(self, positions, now_ns):
        m = JointTrajectory(joint_names=self.arm_names, points=[point(positions)])
        self.jtc.command(m, now_ns)
        self.first_sample = True

    def on_arm_goal(self, goal):
        self.log(self.arm).info("Received new action goal")
        if self.a.latency_ms > 0:
            time.sleep(self.a.latency_ms * 1e-3)
        with self.lock:
            try:
                validate(self.arm_names, goal.trajectory, time.time_ns())
            except Rejected as e:
                self.log(self.arm).error(str(e))
                return GoalResponse.REJECT
        self.log(self.arm).info("Accepted new action goal")
        return GoalResponse.ACCEPT

    def on_arm_accepted(self, gh):
        with self.lock:
            self.arm_goals[key(gh)] = [threading.Event(), None]
            old = self.sup.goal
            if old is not None:
                self.finish_arm_goal(old, "aborted", INVALID_GOAL, PREEMPTED)
            if self.take(gh.request.trajectory, time.time_ns()):
                tol, err = goal_tolerances(self.sup.defaults, gh.request, self.arm_names)
                if err:
                    self.log(self.arm).error(err)
                self.sup.accept(gh, tol)
            else:  # it ended in the past between acceptance and now
                self.finish_arm_goal(gh, "aborted", INVALID_GOAL, self.jtc.last_error)
        gh.execute()

    def on_arm_cancel(self, gh):
        self.log(self.arm).info("Got request to cancel goal")
        with self.lock:
            if self.sup.cancel(gh):
                self.log(self.arm).info("Canceling active action goal because cancel callback received.")
                self.hold(self.q[:7], time.time_ns())
                self.finish_arm_goal(gh, "canceled", 0, "")
        return CancelResponse.ACCEPT

    def finish_arm_goal(self, gh, state, code, text):
        slot = self.arm_goals.get(key(gh))
        if slot is None or slot[1] is not None:
            return
        slot[1] = (state, FollowJointTrajectory.Result(error_code=code, error_string=text))
        if self.sup.goal is gh:
            self.sup.goal = None
        slot[0].set()

    def execute_arm(self, gh):
        slot = self.arm_goals[key(gh)]
        while not slot[0].wait(1.0 / 20):  # action_monitor_rate 20 Hz: feedback while it runs
            with self.lock:
                if slot[1] is None:
                    gh.publish_feedback(self.arm_feedback())
        with self.lock:
            state, result = self.arm_goals.pop(key(gh))[1]
        {"succeeded": gh.succeed, "aborted": gh.abort, "canceled": gh.canceled}[state]()
        return result

    def arm_feedback(self):
        now = self.wall_ns(self.t_sim)
        fb = FollowJointTrajectory.Feedback(joint_names=self.arm_names)
        fb.header.stamp = self.stamp(self.t_sim)
        fb.desired = point(*self.desired)
        fb.actual = point(self.q[:7], self.v[:7])
        fb.error = point(np.subtract(self.desired[0], self.q[:7]), np.subtract(self.desired[1], self.v[:7]))
        pts, start = self.jtc.points or [], self.jtc.start
        fb.index = sum(1 for p in pts if start is not None and start + p[0] <= now)
        return fb

    def control(self, t):
        """One 1 kHz cycle: the controller's update, the robot's torque, the hand, physics."""
        now_ns = self.wall_ns(t)
        while self.pending and self.pending[0][0] <= t:
            due, _, m = self.pending.popleft()
            self.take(m, self.wall_ns(due))
        q, v = self.q[:7], self.v[:7]
        des = self.jtc.sample(now_ns, list(q), list(v))
        self.desired = des
        e_p, e_v = np.subtract(des[0], q), np.subtract(des[1], v)
        last = self.jtc.points[-1] if self.jtc.points else None
        verdict = self.sup.step(now_ns, self.jtc.start, last[0] if last else None, e_p, e_v, self.first_sample)
        self.first_sample = False
        if verdict.log:
            self.log_at(self.arm, verdict.level, verdict.log)
        if verdict.result is not None:
            self.finish_arm_goal(verdict.goal, "succeeded" if verdict.succeeded else "aborted", *verdict.result)
        if verdict.hold == "current":
            self.hold(q, now_ns)
        elif verdict.hold == "last":
            self.hold(last[1], now_ns)
        self.effort = KP * e_p + KD * e_v
        self.world.step(self.effort, self.q, self.hand.drive())
        self.q, self.v = self.world.arm_state()
        self.hand.update(t, float(self.q[7] + self.q[8]))

    def close(self):
        """Ends every goal still waiting (the executor's threads must finish to shut down)."""
        self.gripper.close()
        with self.lock:
            for gh_id, slot in self.arm_goals.items():
                if slot[1] is None:
                    slot[1] = ("aborted", FollowJointTrajectory.Result(error_code=INVALID_GOAL, error_string=DEACTIVATED))
                slot[0].set()

    # ------------------------------------------------------------------ the loop
    def advance(self):
        """Runs the 1 kHz cycles up to now, publishing what falls due on the way."""
        now = time.monotonic()
        with self.lock:
            if now - self.t_sim > 1.0:  # the process stalled: do not replay a second at once
                self.log().warning(f"stalled {now - self.t_sim:.2f} s: physics skips ahead")
                self.t_sim = now - DT
            while self.t_sim + DT <= now:
                self.t_sim += DT
                self.control(self.t_sim)
                self.publish(self.t_sim)  # at its instants even when a batch covers several
            self.gripper.release_finished()

    def publish(self, t):
        stamp = self.stamp(t)
        q, v = self.q, self.v
        if self.every["js"].due(t):
            noise = [self.rng.gauss(0.0, self.a.noise_rad) for _ in range(7)] if self.a.noise_rad > 0 else [0.0] * 7
            m = JointState(name=self.arm_names + self.finger_names, position=[float(x) for x in np.add(q[:7], noise)] + [float(x) for x in q[7:]],
                           velocity=[float(x) for x in v], effort=[float(x) for x in self.world.applied] + [0.0, 0.0])
            m.header.stamp = stamp
            self.js_pub.publish(m)
        if self.every["grip"].due(t):
            self.gripper.publish_joint_states(stamp)
        if self.every["state"].due(t):
            m = JointTrajectoryControllerState(joint_names=self.arm_names, speed_scaling_factor=1.0)
            m.header.stamp = stamp
            m.reference = point(*self.desired)
            m.feedback = point(q[:7], v[:7])
            m.error = point(np.subtract(self.desired[0], q[:7]), np.subtract(self.desired[1], v[:7]))
            m.output = point(effort=self.effort)
            self.state_pub.publish(m)
        if self.episode is not None and self.every["score"].due(t):
            names, pos, vel = self.world.object_state()
            m = JointState(name=names, position=pos, velocity=vel)
            m.header.stamp = stamp
            self.obj_pub.publish(m)
            progress = self.progress()
            self.progress_pub.publish(Float64(data=progress))
            self.success_pub.publish(Bool(data=progress >= self.episode.target_motion - SUCCESS_TOLERANCE))
        if self.cameras is not None and self.every["cam"].due(t):
            self.cameras.send(stamp, self.world)

    def progress(self):
        """Motion of the episode's joint in the task's direction since the start (the twin's rule)."""
        q = self.world.target_q()
        return (q - self.episode.start_position) if TASKS[self.episode.task][1] else (self.episode.start_position - q)


def key(gh):
    """Goal handles are not hashable: their goal id is."""
    return bytes(gh.goal_id.uuid)


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    faulthandler.register(signal.SIGUSR1)  # `kill -USR1` prints every thread's stack
    rclpy.init()
    try:
        cell = Cell(a)
    except ValueError as e:
        print(f"bullet cell: {e}", file=sys.stderr)
        rclpy.try_shutdown()
        return 2
    ex = MultiThreadedExecutor(num_threads=8)
    for n in cell.nodes:
        ex.add_node(n)
    stop, crashed = threading.Event(), []

    def spin():
        try:
            ex.spin()
        except Exception:  # a callback raised: the cell is broken, say so and exit
            crashed.append(traceback.format_exc())
            print(f"bullet cell: a callback failed:\n{crashed[0]}", file=sys.stderr, flush=True)
            stop.set()
    spinner = threading.Thread(target=spin, daemon=True)
    spinner.start()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    ep = cell.episode
    print(f"bullet cell ready: /{a.controller} and /{a.gripper} at 1 kHz, /joint_states at {a.joint_states_hz:g} Hz, "
          f"latency {a.latency_ms:g} ms, noise {a.noise_rad:g} rad, "
          f"{'object ' + ep.urdf.name if ep else 'waiting for /twin/task'}{', cameras' if a.cameras else ''}", flush=True)
    try:
        while not stop.is_set():
            cell.advance()
            stop.wait(0.002)
    except Exception:
        crashed.append(traceback.format_exc())
        print(f"bullet cell: the control loop failed:\n{crashed[-1]}", file=sys.stderr, flush=True)
    finally:
        cell.close()
        if cell.cameras is not None:
            cell.cameras.close()
        ex.shutdown(timeout_sec=2.0)
        spinner.join(2.0)
        for n in cell.nodes:
            n.destroy_node()
        rclpy.try_shutdown()
        pb.disconnect(cell.world.c)
    if crashed:
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
