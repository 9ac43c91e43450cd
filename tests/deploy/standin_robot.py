#!/usr/bin/env python3
"""A stand-in for a real Franka Panda behind franka_ros2, for twin-deployment tests.

It is a separate rclpy process, a peer like a user's robot PC:

- takes trajectory_msgs/JointTrajectory on /panda_arm_controller/joint_trajectory through a
  stock joint_trajectory_controller (tests/cell/jtc.py: its checks with default parameters, a
  rejected command logged and dropped; its replacement and spline), and franka_gripper's
  actions and `~/stop` on /panda_gripper (tests/cell/gripper_node.py: libfranka's grasp, move
  and homing rules) with `~/joint_states`;
- has its own dynamics, unlike the twin's: every command acts after --latency-ms; each arm joint
  follows its reference as a second-order system (--bandwidth-hz, --damping, no velocity
  feed-forward, so it lags), limited to the Panda's joint and velocity limits; the measurement
  carries a per-joint bias (--bias-rad, alternating sign) and Gaussian noise (--noise-rad);
  the fingers move at the commanded speed and stop at --grasp-width-m when closing (an object
  there; 0: nothing, a grasp then fails as on the real hand);
- publishes /joint_states (franka_ros2 names, header stamped) at --rate-hz (30 Hz as the
  Panda's bringup);
- injects faults, from the command line (--fault KIND --fault-after S) or at run time on
  /standin/fault (std_msgs/String): `none`, `stop_following` (brakes and ignores commands, keeps
  publishing), `freeze` (republishes its last message unchanged, stamp included), and
  `stop_publishing` (keeps following, publishes nothing);
- reports on /standin/status (std_msgs/String, JSON, 5 Hz): commands received, fault, time of
  the last command, positions.

    standin_robot.py [--latency-ms 20] [--bandwidth-hz 5] [--noise-rad 1e-4] ...
"""
import argparse
import bisect
import json
import math
import os
import random
import signal
import sys
import threading
import time
from collections import deque

import rclpy
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.executors import MultiThreadedExecutor
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState
from std_msgs.msg import String
from trajectory_msgs.msg import JointTrajectory

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))  # tests/
from cell import franka_gripper as fg  # noqa: E402
from cell.gripper_node import GripperActions  # noqa: E402
from cell.jtc import Jtc, Rejected  # noqa: E402

READY = [0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4]
# Franka's FCI limits (shared/reference/franka.md).
Q_MIN = [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973]
Q_MAX = [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973]
V_MAX = [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61]
FAULTS = ("none", "stop_following", "freeze", "stop_publishing")
DT = 0.001  # integration step


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--prefix", default="panda_", help="joint name prefix (panda_ or fr3_)")
    p.add_argument("--command-topic", default="/panda_arm_controller/joint_trajectory")
    p.add_argument("--gripper", default="panda_gripper", help="franka_gripper's node name")
    p.add_argument("--joint-states-topic", default="/joint_states")
    p.add_argument("--rate-hz", type=float, default=30.0, help="/joint_states rate")
    p.add_argument("--latency-ms", type=float, default=20.0, help="command latency")
    p.add_argument("--bandwidth-hz", type=float, default=5.0, help="joint response bandwidth")
    p.add_argument("--damping", type=float, default=0.9, help="joint response damping ratio")
    p.add_argument("--bias-rad", type=float, default=0.002, help="measurement bias (sign alternates per joint)")
    p.add_argument("--noise-rad", type=float, default=1e-4, help="measurement noise (std dev)")
    p.add_argument("--grasp-width-m", type=float, default=0.0, help="closing fingers stop at this width")
    p.add_argument("--initial", type=float, nargs=7, default=READY, help="initial arm joints (rad)")
    p.add_argument("--initial-width-m", type=float, default=0.08)
    p.add_argument("--fault", choices=FAULTS, default="none")
    p.add_argument("--fault-after", type=float, default=0.0, help="seconds after start before --fault")
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args(argv)
    if not (a.rate_hz > 0 and a.bandwidth_hz > 0 and a.damping > 0 and a.latency_ms >= 0 and a.noise_rad >= 0):
        p.error("rates, bandwidth and damping must be > 0, latency and noise >= 0")
    return a


class StandinRobot(Node):
    def __init__(self, a):
        super().__init__("standin_robot")
        self.a = a
        self.rng = random.Random(a.seed)
        self.arm = [f"{a.prefix}joint{i}" for i in range(1, 8)]
        self.fingers = [f"{a.prefix}finger_joint1", f"{a.prefix}finger_joint2"]
        self.q, self.qd = list(a.initial), [0.0] * 7
        self.lock = threading.RLock()
        self.hand = fg.FrankaHand(width=a.initial_width_m)
        self.width = a.initial_width_m
        self.jtc = Jtc(self.arm, self.q)
        self.pending = deque()  # (apply time, arrival number, kind, payload)
        self.arrivals = 0
        # The controller's clock is the system clock (command stamps); the dynamics run on the
        # monotonic one.
        self.wall_offset = time.time() - time.monotonic()
        self.t_sim = time.monotonic()
        self.t_start = self.t_sim
        self.fault = "none"
        self.frozen = None  # the last message, republished while frozen
        self.n_cmds = self.n_rejected = 0
        self.last_cmd_t = None
        self.bias = [a.bias_rad * (1 if i % 2 == 0 else -1) for i in range(7)]
        deep = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
        self.js_pub = self.create_publisher(JointState, a.joint_states_topic, 10)
        self.status_pub = self.create_publisher(String, "/standin/status", 10)
        self.create_subscription(JointTrajectory, a.command_topic, lambda m, info: self.on_traj(m, info, "arm"), deep)
        self.create_subscription(String, "/standin/fault", lambda m: self.set_fault(m.data.strip()), 10)
        self.create_timer(0.005, self.advance)
        self.create_timer(1.0 / a.rate_hz, self.publish_state)
        self.grip_node = Node(a.gripper)
        self.gripper = GripperActions(self.grip_node, self.hand, self.lock, lambda: self.t_sim, self.fingers,
                                      ReentrantCallbackGroup())
        self.grip_node.create_timer(0.02, self.publish_gripper)
        self.create_timer(0.2, self.publish_status)
        if a.fault != "none":
            self.create_timer(max(a.fault_after, 1e-3), self.scheduled_fault)
        self.scheduled = False

    def scheduled_fault(self):
        if not self.scheduled:
            self.scheduled = True
            self.set_fault(self.a.fault)

    def set_fault(self, kind):
        if kind not in FAULTS:
            self.get_logger().warning(f"unknown fault `{kind}` (one of {', '.join(FAULTS)})")
            return
        self.advance()
        if kind == "stop_following":
            self.jtc = Jtc(self.arm, self.q)  # brakes where it is
            self.qd = [0.0] * 7
        self.fault = kind
        print(f"FAULT {kind} at {time.monotonic() - self.t_start:.3f} s", flush=True)

    def wall_ns(self, t_mono):
        return int((t_mono + self.wall_offset) * 1e9)

    def on_traj(self, m, info, kind):
        # A real JTC takes a message when it arrives; this callback can run late (the executor
        # busy with the 200 Hz loop), so the arrival is the middleware's reception time, and
        # pending messages stay in arrival order.
        rx_ns = info.get("received_timestamp") or 0
        now = rx_ns * 1e-9 - self.wall_offset if rx_ns else time.monotonic()
        self.n_cmds += 1
        self.last_cmd_t = now
        self.arrivals += 1
        bisect.insort(self.pending, (now + self.a.latency_ms * 1e-3, self.arrivals, kind, m))

    def apply(self, t, kind, payload):
        if self.fault in ("stop_following", "freeze"):
            return
        try:
            self.jtc.command(payload, self.wall_ns(t))
        except Rejected as e:
            self.n_rejected += 1
            self.get_logger().error(f"Rejected trajectory: {e}")

    def advance(self):
        """Integrates the arm and fingers up to now, applying commands as their latency expires."""
        with self.lock:
            self.advance_locked()

    def advance_locked(self):
        now = time.monotonic()
        if self.fault == "freeze":
            self.t_sim = now
            return
        w = 2 * math.pi * self.a.bandwidth_hz
        z = self.a.damping
        steps = 0
        while self.t_sim + DT <= now and steps < 1000:
            self.t_sim += DT
            steps += 1
            while self.pending and self.pending[0][0] <= self.t_sim:
                due, _, kind, pts = self.pending.popleft()
                self.apply(due, kind, pts)  # checked when it arrived (+ latency), as a JTC does
            r = self.jtc.sample(self.wall_ns(self.t_sim), self.q, self.qd)[0]
            for i in range(7):
                acc = w * w * (r[i] - self.q[i]) - 2 * z * w * self.qd[i]
                self.qd[i] = max(-V_MAX[i], min(V_MAX[i], self.qd[i] + acc * DT))
                self.q[i] += self.qd[i] * DT
                if not Q_MIN[i] <= self.q[i] <= Q_MAX[i]:
                    self.q[i] = min(Q_MAX[i], max(Q_MIN[i], self.q[i]))
                    self.qd[i] = 0.0
            goal, speed, _ = self.hand.drive()
            step = max(-speed * DT, min(speed * DT, goal - self.width))
            nxt = self.width + step
            if step < 0 and nxt < self.a.grasp_width_m <= self.width:
                nxt = self.a.grasp_width_m  # stopped by the object
            self.width = nxt
            self.hand.update(self.t_sim, self.width)
        self.gripper.release_finished()
        if steps >= 1000:
            self.t_sim = now  # the process stalled for over a second: do not replay it

    def publish_state(self):
        if self.fault == "stop_publishing":
            return
        if self.fault == "freeze":
            if self.frozen is not None:
                self.js_pub.publish(self.frozen)
            return
        self.advance()
        m = JointState()
        m.header.stamp = self.get_clock().now().to_msg()
        m.name = self.arm + self.fingers
        noise = self.a.noise_rad
        m.position = [q + b + (self.rng.gauss(0.0, noise) if noise > 0 else 0.0) for q, b in zip(self.q, self.bias)] + [self.width / 2] * 2
        m.velocity = list(self.qd) + [0.0, 0.0]
        m.effort = [0.0] * 9
        self.frozen = m
        self.js_pub.publish(m)

    def publish_gripper(self):
        if self.fault in ("stop_publishing", "freeze"):
            return
        self.advance()
        with self.lock:
            self.gripper.publish_joint_states(self.get_clock().now().to_msg())

    def status(self):
        return {
            "commands": self.n_cmds,
            "rejected": self.n_rejected,
            "fault": self.fault,
            "last_command_age_s": None if self.last_cmd_t is None else time.monotonic() - self.last_cmd_t,
            "q": self.q,
            "width": self.width,
        }

    def publish_status(self):
        self.status_pub.publish(String(data=json.dumps(self.status())))


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    rclpy.init()
    node = StandinRobot(a)
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
    signal.signal(signal.SIGINT, lambda *_: stop.append(1))
    print(f"READY standin robot: {a.command_topic} -> {a.joint_states_topic} at {a.rate_hz} Hz, "
          f"latency {a.latency_ms} ms, bandwidth {a.bandwidth_hz} Hz", flush=True)
    # The gripper's goals wait for the hand in their callbacks: they get their own executor and
    # threads, so the arm's timers keep their pace.
    grip_ex = MultiThreadedExecutor(num_threads=4)
    grip_ex.add_node(node.grip_node)
    spinner = threading.Thread(target=grip_ex.spin, daemon=True)
    spinner.start()
    try:
        while not stop and rclpy.ok():
            rclpy.spin_once(node, timeout_sec=0.05)
    finally:
        print("FINAL " + json.dumps(node.status()), flush=True)
        node.gripper.close()
        grip_ex.shutdown(timeout_sec=2.0)
        spinner.join(2.0)
        node.grip_node.destroy_node()
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == "__main__":
    main()
