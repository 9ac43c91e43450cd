"""`twinloop twin` through DDS, checked by rclpy.

    scenario_twin.py CASE     CASE: streams | reset | clock | twin | drawer | door | twin_push

streams: cameras (realsense2_camera topics, sizes, encodings, frames, camera_info, depth that
         lands on the scene), /tf_static optical frames, /joint_states names and rate (by stamps),
         /tf, object joint states, GAPart LINE_LIST markers, latched point indicator, task status.
reset:   sets object_index/seed through the parameter service, calls ~/reset, checks the new
         episode is reported and the indicator republished.
clock:   publish_clock: /clock advances in sim time and stamps follow it.
twin:    mode twin: the arm mirrors an rclpy /robot/joint_states; tracking error and the stale
         flag are published.
drawer:  `twinloop twin` + `twinloop controller`; this script computes TCP targets from the
         handle box on /twin/gaparts (pre-grasp in front, grasp, close, pull 0.25 m along the
         drawer axis) and waits for /twin/task_success.
door:    the same for a revolute door (heldout_intra #6, open_door): the hinge comes from the
         `joint` ARROW marker on /twin/gaparts named by /twin/task; after the grasp the TCP
         follows the arc about the hinge (the hand turning by half the door angle, as the handle
         pivots between the fingers) until /twin/task_success.
cell:    the twin serves the real cell's interfaces to rclpy clients: FollowJointTrajectory
         (a stock JTC's rejection, a goal played to its end, a preempted goal canceled),
         ~/controller_state, franka_gripper's move / grasp / homing / gripper_action and
         ~/joint_states (a grasp on nothing fails, libfranka's rules).
twin_push: mode twin on close_drawer (the drawer starts open): an rclpy stand-in robot follows
         the controller's JointTrajectory (rate-limited) and publishes /robot/joint_states; the
         twin mirrors it, so TCP targets sent to the controller push the open drawer closed
         through the mirrored arm; the object joint must move.
"""
import math
import sys
import time
import xml.etree.ElementTree as ET

import numpy as np
import rclpy
from geometry_msgs.msg import PointStamped, PoseStamped
from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
from rcl_interfaces.srv import SetParameters
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import CameraInfo, Image, JointState
from std_msgs.msg import Bool, Float64, String
from twinloop_msgs.msg import TaskInfo
from trajectory_msgs.msg import JointTrajectory
from std_srvs.srv import Trigger
from visualization_msgs.msg import MarkerArray
from builtin_interfaces.msg import Duration
from control_msgs.action import FollowJointTrajectory, GripperCommand
from control_msgs.msg import JointTrajectoryControllerState
from franka_msgs.action import Grasp, Homing, Move
from rclpy.action import ActionClient
from trajectory_msgs.msg import JointTrajectoryPoint

import yaml
from peer import Proc, check, fail, fields, keep_recent, run_cli, spin_until
from robot.panda_fk import PandaFk

CASE = sys.argv[1] if len(sys.argv) > 1 else "streams"
CAMS = ["top", "left", "right"]
FRANKA = [f"panda_joint{i}" for i in range(1, 8)] + ["panda_finger_joint1", "panda_finger_joint2"]
LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
SENSOR = QoSProfile(depth=5, reliability=ReliabilityPolicy.BEST_EFFORT)
FK = PandaFk()


def echo(topic):
    """One tf2_msgs/TFMessage (no Python tf2_msgs wheel exists) via `twinloop topic echo`."""
    docs = [d for d in yaml.safe_load_all(run_cli("topic", "echo", topic, "--once", "--full-length", timeout=30)) if d]
    check(docs and "transforms" in docs[0], f"no message from `topic echo {topic}`")
    return docs[0]["transforms"]


def stamp_s(h):
    return h.stamp.sec + h.stamp.nanosec * 1e-9


def quat_to_mat(x, y, z, w):
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def slerp(q0, q1, f):
    """Unit quaternions (x, y, z, w), same hemisphere."""
    d = float(np.clip(np.dot(q0, q1), -1.0, 1.0))
    if d > 0.9995:
        q = q0 + f * (q1 - q0)
        return q / np.linalg.norm(q)
    th = math.acos(d)
    return (math.sin((1 - f) * th) * q0 + math.sin(f * th) * q1) / math.sin(th)


def mat_to_quat(m):
    t = np.trace(m)
    if t > 0:
        s = math.sqrt(t + 1.0) * 2
        return [(m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, 0.25 * s]
    i = int(np.argmax(np.diag(m)))
    j, k = (i + 1) % 3, (i + 2) % 3
    s = math.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k]) * 2
    q = [0.0] * 4
    q[i] = 0.25 * s
    q[j] = (m[j, i] + m[i, j]) / s
    q[k] = (m[k, i] + m[i, k]) / s
    q[3] = (m[k, j] - m[j, k]) / s
    return q


class Peer(Node):
    def __init__(self):
        super().__init__("twin_peer")
        self.msgs = {}

        def keep(topic, typ, qos, n=50):
            keep_recent(self, self.msgs, topic, typ, qos, n)

        for c in CAMS:
            keep(f"/camera_{c}/color/image_raw", Image, SENSOR, 3)
            keep(f"/camera_{c}/aligned_depth_to_color/image_raw", Image, SENSOR, 3)
            keep(f"/camera_{c}/color/camera_info", CameraInfo, SENSOR)
            keep(f"/camera_{c}/aligned_depth_to_color/camera_info", CameraInfo, SENSOR)
        keep("/joint_states", JointState, 10, 400)
        keep("/twin/object_joint_states", JointState, 10)
        keep("/twin/gaparts", MarkerArray, 10)
        keep("/twin/point_indicator", PointStamped, LATCHED)
        keep("/twin/task_success", Bool, 10)
        keep("/twin/task_progress", Float64, 10)
        keep("/twin/tracking_error", JointState, 10)
        keep("/twin/real_state_stale", Bool, 10)
        keep("/twin/task", TaskInfo, LATCHED)
        keep("/robot_description", String, LATCHED)

    def last(self, topic):
        lst = self.msgs[topic]
        return lst[-1][1] if lst else None

    def wait(self, topic, timeout=30.0, count=1):
        spin_until(self, lambda: len(self.msgs[topic]) >= count, timeout, f"{count} message(s) on {topic}")
        return self.last(topic)

    def spin_for(self, seconds):
        t0 = time.monotonic()
        while time.monotonic() - t0 < seconds:
            rclpy.spin_once(self, timeout_sec=0.01)

    def tcp(self):
        """TCP pose in panda_link0 from the latest /joint_states (pinocchio FK)."""
        js = self.last("/joint_states")
        q = dict(zip(js.name, js.position))
        return FK.tcp_pose([q[n] for n in FRANKA[:7]])

    def call(self, client, req, timeout=10.0):
        check(client.wait_for_service(timeout_sec=timeout), f"service {client.srv_name} not available")
        fut = client.call_async(req)
        spin_until(self, fut.done, timeout, f"response from {client.srv_name}")
        return fut.result()

    def set_params(self, node, **values):
        cli = self.create_client(SetParameters, f"/{node}/set_parameters")
        req = SetParameters.Request()
        for name, v in values.items():
            pv = ParameterValue()
            if isinstance(v, str):
                pv.type, pv.string_value = ParameterType.PARAMETER_STRING, v
            else:
                pv.type, pv.integer_value = ParameterType.PARAMETER_INTEGER, int(v)
            req.parameters.append(Parameter(name=name, value=pv))
        res = self.call(cli, req)
        for r in res.results:
            check(r.successful, f"set_parameters {values} refused: {r.reason}")


def handle_box(peer):
    ma = peer.wait("/twin/gaparts")
    handles = [m for m in ma.markers if m.ns == "handle"]
    check(handles, f"no handle box in /twin/gaparts: {[m.ns for m in ma.markers]}")
    return handles[0]


def joint_arrow(peer, name):
    """(origin, unit axis) of the joint's ARROW marker on /twin/gaparts."""
    ma = peer.wait("/twin/gaparts")
    arrows = [m for m in ma.markers if m.ns == "joint" and m.text == name]
    check(arrows, f"no joint arrow {name} in /twin/gaparts: {[(m.ns, m.text) for m in ma.markers]}")
    a, b = [np.array([p.x, p.y, p.z]) for p in arrows[0].points[:2]]
    return a, (b - a) / np.linalg.norm(b - a)


def rot(axis, angle):
    """Rotation matrix about a unit axis (Rodrigues)."""
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)


def corners(marker):
    """The 8 corners back from the LINE_LIST (edges (i, i|bit) in order)."""
    pts = [np.array([p.x, p.y, p.z]) for p in marker.points]
    c = [None] * 8
    k = 0
    for i in range(8):
        for b in (1, 2, 4):
            if i & b == 0:
                c[i], c[i | b] = pts[k], pts[k + 1]
                k += 2
    return c


def case_streams(peer, twin):
    w, h = 640, 480
    for c in CAMS:
        frame = f"camera_{c}_color_optical_frame"
        col = peer.wait(f"/camera_{c}/color/image_raw", 60)
        dep = peer.wait(f"/camera_{c}/aligned_depth_to_color/image_raw")
        info = peer.wait(f"/camera_{c}/color/camera_info")
        dinfo = peer.wait(f"/camera_{c}/aligned_depth_to_color/camera_info")
        check((col.encoding, col.width, col.height, col.step, len(col.data)) == ("rgb8", w, h, 3 * w, 3 * w * h),
              f"{c} color: {col.encoding} {col.width}x{col.height} step {col.step} len {len(col.data)}")
        check((dep.encoding, dep.width, dep.height, dep.step, len(dep.data), dep.is_bigendian) == ("16UC1", w, h, 2 * w, 2 * w * h, 0),
              f"{c} depth: {dep.encoding} {dep.width}x{dep.height} step {dep.step} len {len(dep.data)}")
        for m in (col, dep, info, dinfo):
            check(m.header.frame_id == frame, f"{c}: frame {m.header.frame_id!r}, want {frame}")
        check((info.width, info.height) == (w, h) and info.k[0] > 0 and info.k[8] == 1.0, f"{c} camera_info {info}")
        check(list(dinfo.k) == list(info.k), f"{c}: depth K {dinfo.k} != color K {info.k}")
        d = np.frombuffer(bytes(dep.data), dtype="<u2").reshape(h, w)
        valid = (d > 0).mean()
        check(valid > 0.5, f"{c}: only {valid:.0%} of depth pixels have a return")
        rgb = np.frombuffer(bytes(col.data), dtype=np.uint8).reshape(h, w, 3)
        check(rgb.std() > 5, f"{c}: color image is flat")

    # Camera poses: one latched TFMessage with the three optical frames in panda_link0.
    st = echo("/tf_static")
    kids = {t["child_frame_id"]: t for t in st}
    check(set(kids) == {f"camera_{c}_color_optical_frame" for c in CAMS}, f"/tf_static frames {sorted(kids)}")
    check(all(t["header"]["frame_id"] == "panda_link0" for t in st), "tf_static parent not panda_link0")

    # The top camera's centre pixel deprojects (through /tf_static) onto the target region.
    ind = peer.wait("/twin/point_indicator")
    check(ind.header.frame_id == "panda_link0", f"indicator frame {ind.header.frame_id}")
    p_ind = np.array([ind.point.x, ind.point.y, ind.point.z])
    info = peer.last("/camera_top/color/camera_info")
    dep = peer.last("/camera_top/aligned_depth_to_color/image_raw")
    d = np.frombuffer(bytes(dep.data), dtype="<u2").reshape(h, w)
    fx, cx, fy, cy = info.k[0], info.k[2], info.k[4], info.k[5]
    u, v = int(cx), int(cy)
    z = d[v, u] / 1000.0
    check(z > 0, "top camera centre pixel has no depth")
    p_cam = np.array([(u - cx) / fx * z, (v - cy) / fy * z, z])
    t = kids["camera_top_color_optical_frame"]["transform"]
    r, tr = t["rotation"], t["translation"]
    R = quat_to_mat(r["x"], r["y"], r["z"], r["w"])
    p_base = R @ p_cam + np.array([tr["x"], tr["y"], tr["z"]])
    check(np.linalg.norm(p_base - p_ind) < 0.25, f"top centre pixel at {p_base} in base, indicator {p_ind}")

    # Joint states: franka names, 100+ Hz by their stamps.
    peer.wait("/joint_states", count=100)
    js = peer.last("/joint_states")
    check(list(js.name) == FRANKA and len(js.position) == 9, f"/joint_states names {list(js.name)}")
    stamps = [stamp_s(m.header) for _, m in peer.msgs["/joint_states"]]
    dts = np.diff(stamps)
    check(np.all(dts >= 0), "joint_states stamps go backwards")
    check(np.median(dts) <= 0.0101, f"joint_states median stamp spacing {np.median(dts):.4f} s (want 100+ Hz)")

    tf = {t["child_frame_id"]: t for t in echo("/tf")}
    for link in ("panda_link7", "panda_hand", "panda_hand_tcp"):
        check(link in tf, f"/tf has no {link}: {sorted(tf)}")
    check(any(k.startswith("object_") for k in tf), f"/tf has no object links: {sorted(tf)}")
    # /robot_description, latched as robot_state_publisher's: a URDF whose links are the
    # robot's frames on /tf, so RViz and Foxglove draw the arm where it is.
    urdf = ET.fromstring(peer.wait("/robot_description").data)
    links = {l.get("name") for l in urdf.iter("link")}
    robot_frames = {k for k in tf if not k.startswith("object_")}
    check(urdf.tag == "robot" and robot_frames <= links, f"/tf frames {sorted(robot_frames - links)} not in /robot_description")
    # The hand's TCP on /tf agrees with FK of the published joint states.
    xyz, _ = peer.tcp()
    t = tf["panda_hand_tcp"]["transform"]["translation"]
    check(math.dist(xyz, (t["x"], t["y"], t["z"])) < 0.01, f"TCP on /tf {t} vs FK {xyz}")
    oj = peer.wait("/twin/object_joint_states")
    check(len(oj.name) >= 1 and len(oj.name) == len(oj.position), f"object joints {oj}")
    ma = peer.wait("/twin/gaparts")
    check(len(ma.markers) >= 2, f"{len(ma.markers)} GAPart markers")
    for m in ma.markers:
        if m.ns == "joint":
            check(m.type == 0 and len(m.points) == 2 and m.text in oj.name, f"joint arrow {m.text} {m.type} {len(m.points)}")
        else:
            check(m.type == 5 and len(m.points) == 24 and m.header.frame_id == "panda_link0", f"marker {m.ns} {m.type} {len(m.points)}")
    task = fields(peer.wait("/twin/task"))
    check(task["task"] == "open_drawer" and task["joint_type"] == "prismatic" and task["joint"] in oj.name,
          f"/twin/task {task}")
    check({task["target_part"], task["handle"]} <= {m.text for m in ma.markers}, f"/twin/task parts {task} not on /twin/gaparts")
    hinge = joint_arrow(peer, task["joint"])
    check(abs(np.linalg.norm(hinge[1]) - 1) < 1e-6, f"joint axis {hinge}")
    hb = corners(handle_box(peer))
    check(np.linalg.norm(np.mean(hb, axis=0) - p_ind) < 0.05, f"handle centre {np.mean(hb, axis=0)} far from indicator {p_ind}")
    check(peer.wait("/twin/task_success").data is False, "task success at the start")
    check(abs(peer.wait("/twin/task_progress").data) < 0.01, "progress at the start")


def case_reset(peer, twin):
    first = peer.wait("/twin/point_indicator")
    peer.set_params("twin", object_index=3, seed=2, task="close_door")
    res = peer.call(peer.create_client(Trigger, "/twin/reset"), Trigger.Request())
    check(res.success and "#3" in res.message and "seed 2" in res.message, f"reset: {res.success} {res.message}")
    n = len(peer.msgs["/twin/point_indicator"])
    peer.wait("/twin/point_indicator", count=n + 1, timeout=10) if n < 2 else None
    second = peer.last("/twin/point_indicator")
    moved = math.dist((first.point.x, first.point.y, first.point.z), (second.point.x, second.point.y, second.point.z))
    check(moved > 1e-4, "point indicator unchanged after resetting to another object")
    bad = SetParameters.Request()
    bad.parameters.append(Parameter(name="object_index", value=ParameterValue(type=ParameterType.PARAMETER_INTEGER, integer_value=-1)))
    r = peer.call(peer.create_client(SetParameters, "/twin/set_parameters"), bad)
    check(not r.results[0].successful, "object_index -1 accepted")


def case_twin(peer, twin):
    pub = peer.create_publisher(JointState, "/robot/joint_states", 10)
    ready = [0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4]
    t0 = time.monotonic()
    target = None
    while time.monotonic() - t0 < 4.0:
        s = min(1.0, (time.monotonic() - t0) / 2.0)
        target = list(ready)
        target[0] = 0.3 * s
        pub.publish(JointState(name=FRANKA[:7], position=target))
        peer.spin_for(0.01)
    js = peer.last("/joint_states")
    q = dict(zip(js.name, js.position))
    err = max(abs(q[n] - v) for n, v in zip(FRANKA[:7], target))
    check(err < 0.02, f"mirrored arm off by {err:.4f} rad: {q} vs {target}")
    check(peer.last("/twin/real_state_stale") is not None and peer.last("/twin/real_state_stale").data is False,
          "stale flag set while the real state streams")
    peer.spin_for(1.0)
    check(peer.last("/twin/real_state_stale").data is True, "stale flag not set after 1 s without real state")


def case_clock(peer, twin):
    from rosgraph_msgs.msg import Clock
    clocks = []
    peer.create_subscription(Clock, "/clock", lambda m: clocks.append(m.clock.sec + m.clock.nanosec * 1e-9), SENSOR)
    spin_until(peer, lambda: len(clocks) >= 50, 20, "50 /clock messages")
    check(all(b > a for a, b in zip(clocks, clocks[1:])), "/clock not increasing")
    check(clocks[-1] < 1e6, f"/clock {clocks[-1]} is not sim time")
    peer.wait("/joint_states", count=20)
    js = stamp_s(peer.last("/joint_states").header)
    check(abs(js - clocks[-1]) < 0.5, f"/joint_states stamped {js}, /clock at {clocks[-1]}")


class TcpDriver:
    """Sends TCP targets and a gripper opening to `twinloop controller` at 50 Hz."""

    def __init__(self, peer, ctl):
        self.peer, self.ctl = peer, ctl
        self.target_pub = peer.create_publisher(PoseStamped, "/policy/target_pose", 10)
        self.grip_pub = peer.create_publisher(Float64, "/policy/gripper_target", 10)
        self.pos, self.R, self.grip = None, None, 0.08
        peer.create_timer(0.02, self.send)

    def send(self):
        if self.pos is None:
            return
        m = PoseStamped()
        m.header.frame_id = "panda_link0"
        m.pose.position.x, m.pose.position.y, m.pose.position.z = map(float, self.pos)
        o = m.pose.orientation
        o.x, o.y, o.z, o.w = map(float, mat_to_quat(self.R))
        self.target_pub.publish(m)
        self.grip_pub.publish(Float64(data=float(self.grip)))

    def err(self):
        return np.linalg.norm(np.array(self.peer.tcp()[0]) - self.pos)

    def go(self, pos, tol, timeout, what, speed_m_s=0.15, turn_rad_s=0.6):
        """Glide the target from the current TCP pose (position straight, rotation by slerp)
        so no joint jumps far ahead of the arm, then wait until the TCP is within `tol`."""
        p0, q0 = np.array(self.peer.tcp()[0]), np.array(self.peer.tcp()[1])
        q1 = np.array(mat_to_quat(self.R))
        if np.dot(q0, q1) < 0:
            q1 = -q1
        turn = 2 * math.acos(min(1.0, abs(float(np.dot(q0, q1)))))
        R1 = self.R
        steps = max(1, int(max(np.linalg.norm(np.array(pos) - p0) / speed_m_s, turn / turn_rad_s) / 0.05))
        for k in range(1, steps + 1):
            f = k / steps
            self.pos = p0 + f * (np.array(pos) - p0)
            q = slerp(q0, q1, f)
            self.R = quat_to_mat(*q)
            self.peer.spin_for(0.05)
        self.R = R1
        self.pos = np.array(pos)
        spin_until(self.peer, lambda: self.err() < tol, timeout, f"TCP at {what} (error {self.err():.3f} m); controller:\n"
                   + "\n".join(self.ctl.err[-10:]))


def grasp_frame(peer):
    """Handle centre, box axes, and the TCP rotation that grasps it: TCP z along -box x,
    fingers closing along box z; of the two such frames the one nearer the current hand."""
    c = corners(handle_box(peer))
    centre = np.mean(c, axis=0)
    bx, by, bz = [(c[b] - c[0]) / np.linalg.norm(c[b] - c[0]) for b in (1, 2, 4)]
    R_now = quat_to_mat(*peer.tcp()[1])
    cands = [np.column_stack([-by, bz, -bx]), np.column_stack([by, -bz, -bx])]
    R = min(cands, key=lambda m: np.arccos(np.clip((np.trace(R_now.T @ m) - 1) / 2, -1, 1)))
    return centre, bx, R


def grasp(peer, drv, centre, out, R):
    """Approach the handle centre from `out` (unit vector away from the part), fingers open,
    then close them."""
    drv.R, drv.grip = R, 0.08
    drv.go(centre + 0.10 * out, 0.01, 40, "pre-grasp")
    drv.go(centre + 0.06 * out, 0.01, 20, "pre-grasp 6 cm")
    drv.go(centre, 0.008, 20, "grasp")
    # Close only once the hand has settled there: at the door's grasp the wrist presses on the
    # panel and the arm rings about the target (up to 15 mm, decaying over ~2 s); fingers
    # closed mid-swing caught the handle's edge (width 3 mm) in a CI run.
    since = [None]  # when the error last came under 3 mm and has stayed there

    def settled():
        since[0] = (since[0] or time.monotonic()) if drv.err() < 0.003 else None
        return since[0] is not None and time.monotonic() - since[0] > 0.3
    spin_until(peer, settled, 20, lambda: f"the hand to settle at the handle (error {drv.err():.4f} m)")
    drv.grip = 0.0
    peer.spin_for(1.5)
    fingers = dict(zip(peer.last("/joint_states").name, peer.last("/joint_states").position))
    width = fingers["panda_finger_joint1"] + fingers["panda_finger_joint2"]
    check(width > 0.005, f"fingers closed on nothing (width {width:.4f} m)")


def wait_success(peer, what):
    spin_until(peer, lambda: peer.last("/twin/task_success").data, 10,
               f"/twin/task_success (progress {peer.last('/twin/task_progress').data:.3f})")
    print(f"{what}: progress {peer.last('/twin/task_progress').data:.3f}", flush=True)


def case_drawer(peer, twin):
    ctl = Proc("controller")
    drv = TcpDriver(peer, ctl)
    peer.wait("/joint_states", count=5)
    centre, bx, R = grasp_frame(peer)
    grasp(peer, drv, centre, bx, R)
    for k in range(1, 51):  # pull 0.25 m along the drawer axis at 5 cm/s
        drv.pos = centre + bx * (0.25 * k / 50)
        peer.spin_for(0.1)
        if peer.last("/twin/task_success").data:
            break
    wait_success(peer, "drawer opened")
    ctl.stop()


def case_door(peer, twin):
    ctl = Proc("controller")
    drv = TcpDriver(peer, ctl)
    peer.wait("/joint_states", count=5)
    task = fields(peer.wait("/twin/task"))
    check(task["joint_type"] == "revolute", f"not a door: {task}")
    origin, axis = joint_arrow(peer, task["joint"])
    c = corners(handle_box(peer))
    centre = np.mean(c, axis=0)
    bx, by, bz = [(c[b] - c[0]) / np.linalg.norm(c[b] - c[0]) for b in (1, 2, 4)]
    # This door's handle sits where the arm reaches it, and turns with it through the whole
    # opening, only with the hand tilted 0.6 rad about the handle's long axis (the same grasp
    # the expert's reach check picks for it), approaching along the tilted TCP z.
    R = rot(by, 0.6) @ np.column_stack([-by, bz, -bx])
    grasp(peer, drv, centre, -R[:, 2], R)
    def door_angle():
        m = peer.last("/twin/object_joint_states")
        return dict(zip(m.name, m.position))[task["joint"]]

    # Along the arc at about 0.16 rad/s, up to 0.8 rad, never more than 0.15 rad ahead of the
    # door (on a loaded machine the physics falls behind real time and the hand lags).
    a, deadline = 0.0, time.monotonic() + 40.0
    while a < 0.8 and not peer.last("/twin/task_success").data and time.monotonic() < deadline:
        if a - door_angle() < 0.15:
            a = min(a + 0.011, 0.8)
        drv.pos = origin + rot(axis, a) @ (centre - origin)
        drv.R = rot(axis, a) @ R
        peer.spin_for(0.067)
    if not peer.last("/twin/task_success").data:
        print(f"door at {door_angle():.3f} rad, commanded {a:.2f} rad, TCP error {drv.err():.3f} m; controller:\n" + "\n".join(ctl.err[-10:]), flush=True)
    wait_success(peer, f"door opened (commanded {a:.2f} rad, door {door_angle():.3f} rad)")
    ctl.stop()


class StandInRobot:
    """A stand-in for the real arm: follows the controller's JointTrajectory at a limited joint
    speed and publishes /robot/joint_states at 100 Hz (fingers closed)."""

    def __init__(self, peer, speed_rad_s=0.8):
        self.peer, self.speed = peer, speed_rad_s
        self.q = np.array([0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4])
        self.cmd = self.q.copy()
        self.commands = 0
        self.pub = peer.create_publisher(JointState, "/robot/joint_states", 10)
        peer.create_subscription(JointTrajectory, "/panda_arm_controller/joint_trajectory", self.on_cmd, 10)
        peer.create_timer(0.01, self.tick)

    def on_cmd(self, m):
        if m.points:
            pos = dict(zip(m.joint_names, m.points[-1].positions))
            self.cmd = np.array([pos.get(n, v) for n, v in zip(FRANKA[:7], self.cmd)])
            self.commands += 1

    def tick(self):
        step = np.clip(self.cmd - self.q, -self.speed * 0.01, self.speed * 0.01)
        self.q = self.q + step
        m = JointState(name=FRANKA, position=[float(v) for v in self.q] + [0.0, 0.0])
        m.header.stamp = self.peer.get_clock().now().to_msg()
        self.pub.publish(m)


def case_twin_push(peer, twin):
    robot = StandInRobot(peer)
    peer.wait("/joint_states", count=5)
    oj = peer.wait("/twin/object_joint_states")
    task = fields(peer.wait("/twin/task"))
    check(task["task"] == "close_drawer", f"task {task}")
    k = list(oj.name).index(task["joint"])
    q0 = oj.position[k]
    check(q0 > 0.15, f"drawer not open at the start: {q0:.3f} m")
    ctl = Proc("controller")
    drv = TcpDriver(peer, ctl)
    centre, bx, R = grasp_frame(peer)
    drv.R, drv.grip = R, 0.0
    drv.go(centre + 0.06 * bx, 0.015, 60, "in front of the handle")
    check(robot.commands > 0, "the stand-in robot got no JointTrajectory")
    for i in range(1, 41):  # push 0.2 m along -drawer axis at 5 cm/s
        drv.pos = centre + 0.06 * bx - bx * (0.26 * i / 40)
        peer.spin_for(0.1)
    peer.spin_for(1.0)
    q = dict(zip(peer.last("/twin/object_joint_states").name, peer.last("/twin/object_joint_states").position))[task["joint"]]
    err = peer.last("/twin/tracking_error")
    check(q0 - q > 0.08, f"the mirrored arm did not push the drawer: {q0:.3f} -> {q:.3f} m")
    check(peer.last("/twin/real_state_stale").data is False, "real state flagged stale while streaming")
    print(f"mirrored push: drawer {q0:.3f} -> {q:.3f} m; tracking error max "
          f"{max(abs(v) for v in err.position) if err else float('nan'):.3f} rad", flush=True)
    ctl.stop()


def run_goal(peer, client, goal, timeout=20.0):
    """Sends `goal`; (accepted, status, result) once it ends (result None when rejected)."""
    check(client.wait_for_server(timeout_sec=20), f"no action server {client._action_name}")
    fut = client.send_goal_async(goal)
    spin_until(peer, fut.done, timeout, "the goal response")
    handle = fut.result()
    if not handle.accepted:
        return False, None, None
    res = handle.get_result_async()
    spin_until(peer, res.done, timeout, "the goal result")
    r = res.result()
    return True, r.status, r.result


def case_cell(peer, twin):
    from action_msgs.msg import GoalStatus
    states = []
    peer.create_subscription(JointTrajectoryControllerState, "/panda_arm_controller/controller_state",
                             lambda m: states.append(m), 10)
    fingers = []
    peer.create_subscription(JointState, "/panda_gripper/joint_states", lambda m: fingers.append(m), SENSOR)
    follow = ActionClient(peer, FollowJointTrajectory, "/panda_arm_controller/follow_joint_trajectory")
    js = peer.wait("/joint_states", count=5)
    q0 = list(js.position[:7])
    names = FRANKA[:7]

    def traj(q1, end_v=0.0, secs=1.0):
        t = JointTrajectory(joint_names=names)
        t.points = [JointTrajectoryPoint(positions=q0, velocities=[0.0] * 7, time_from_start=Duration(sec=0)),
                    JointTrajectoryPoint(positions=q1, velocities=[end_v] * 7,
                                         time_from_start=Duration(sec=int(secs), nanosec=int(secs % 1 * 1e9)))]
        return t
    q1 = list(q0)
    q1[0] += 0.2
    # A stock JTC rejects a trajectory that does not end at rest.
    acc, _, _ = run_goal(peer, follow, FollowJointTrajectory.Goal(trajectory=traj(q1, end_v=0.1)))
    check(not acc, "a goal ending with non-zero velocity was accepted")
    check(twin.wait_for("Velocity of last trajectory point", timeout=5, stream="err"), "no JTC rejection logged")
    acc, status, result = run_goal(peer, follow, FollowJointTrajectory.Goal(trajectory=traj(q1, secs=1.0)))
    check(acc and status == GoalStatus.STATUS_SUCCEEDED and result.error_code == 0, f"goal: {status} {result}")
    peer.spin_for(0.5)
    q = np.array(peer.last("/joint_states").position[:7])
    check(abs(q[0] - q1[0]) < 0.02, f"joint 1 at {q[0]:.3f} after the goal, wanted {q1[0]:.3f}")
    check(states and list(states[-1].joint_names) == names and len(states[-1].feedback.positions) == 7,
          f"~/controller_state: {states[-1] if states else None}")
    # A second goal preempts a running one: the first ends canceled.
    q0 = list(q)
    q2 = list(q0)
    q2[0] -= 0.3
    check(follow.wait_for_server(timeout_sec=5), "no follow server")
    f1 = follow.send_goal_async(FollowJointTrajectory.Goal(trajectory=traj(q2, secs=3.0)))
    spin_until(peer, f1.done, 10, "first goal response")
    first = f1.result().get_result_async()
    peer.spin_for(0.3)
    acc, status, _ = run_goal(peer, follow, FollowJointTrajectory.Goal(trajectory=traj(q1, secs=1.0)))
    spin_until(peer, first.done, 10, "the preempted goal's result")
    check(first.result().status == GoalStatus.STATUS_CANCELED, f"preempted goal ended {first.result().status}")
    check(acc and status == GoalStatus.STATUS_SUCCEEDED, f"second goal {status}")

    # franka_gripper: homing, a move, a grasp on nothing (fails), GripperCommand per finger.
    grip = {n: ActionClient(peer, t, f"/panda_gripper/{n}") for n, t in
            (("homing", Homing), ("move", Move), ("grasp", Grasp), ("gripper_action", GripperCommand))}
    acc, status, r = run_goal(peer, grip["homing"], Homing.Goal())
    check(acc and status == GoalStatus.STATUS_SUCCEEDED and r.success, f"homing {status} {r}")
    acc, status, r = run_goal(peer, grip["move"], Move.Goal(width=0.05, speed=0.1))
    check(acc and status == GoalStatus.STATUS_SUCCEEDED and r.success, f"move {status} {r}")
    peer.spin_for(0.2)
    w = sum(fingers[-1].position)
    check(abs(w - 0.05) < 0.002, f"/panda_gripper/joint_states width {w:.4f} after a move to 0.05")
    g = Grasp.Goal(width=0.03, speed=0.1, force=20.0)
    g.epsilon.inner, g.epsilon.outer = 0.005, 0.005
    acc, status, r = run_goal(peer, grip["grasp"], g)
    w = sum(fingers[-1].position)
    check(acc and status == GoalStatus.STATUS_ABORTED and not r.success and w < 0.01,
          f"a grasp on nothing: {status} {r}, width {w:.4f}")
    acc, status, r = run_goal(peer, grip["move"], Move.Goal(width=0.5, speed=0.1))
    check(acc and status == GoalStatus.STATUS_ABORTED and r.error == "libfranka gripper: Command failed!",
          f"an impossible move: {status} {r}")
    acc, status, r = run_goal(peer, grip["gripper_action"], GripperCommand.Goal(command=dict_to_cmd(0.02, 10.0)))
    check(acc and status == GoalStatus.STATUS_SUCCEEDED and r.reached_goal and abs(r.position - 0.04) < 0.002,
          f"GripperCommand to 0.02 per finger: {status} {r}")
    print(f"cell interfaces: FollowJointTrajectory rejected/succeeded/preempted as a stock JTC; {len(states)} "
          f"controller_state messages; gripper homing, move, failed grasp, refused move, GripperCommand", flush=True)


def dict_to_cmd(position, max_effort):
    from control_msgs.msg import GripperCommand as Cmd
    return Cmd(position=position, max_effort=max_effort)


def main():
    rclpy.init()
    args = ["twin", "--ros-args", "-p", "camera_hz:=10.0"]
    if CASE == "twin":
        args += ["-p", "mode:=twin", "-p", "camera_hz:=0.0"]
    if CASE == "clock":
        args += ["-p", "publish_clock:=true", "-p", "camera_hz:=0.0"]
    if CASE == "cell":
        args += ["-p", "camera_hz:=0.0"]
    if CASE == "drawer":
        args += ["-p", "camera_hz:=0.0", "-p", "object_index:=1", "-p", "seed:=0"]
    if CASE == "door":
        args += ["-p", "camera_hz:=0.0", "-p", "world.grasp_assist:=true", "-p", "split:=heldout_intra", "-p", "object_index:=6", "-p", "seed:=0",
                 "-p", "task:=open_door"]
    if CASE == "twin_push":
        args += ["-p", "mode:=twin", "-p", "camera_hz:=0.0", "-p", "object_index:=1", "-p", "seed:=0",
                 "-p", "task:=close_drawer"]
    twin = Proc(*args)
    peer = Peer()
    try:
        twin.wait_for("twin (", timeout=60, stream="err")
        cases = {"streams": case_streams, "reset": case_reset, "clock": case_clock, "twin": case_twin,
                 "drawer": case_drawer, "door": case_door, "twin_push": case_twin_push, "cell": case_cell}
        cases[CASE](peer, twin)
    except SystemExit:
        print("twin log:\n" + "\n".join(twin.err[-20:]), flush=True)
        raise
    rc = twin.stop()
    check(rc == 0, f"twin exited {rc}:\n" + "\n".join(twin.err[-20:]))
    print(f"OK twin {CASE}", flush=True)


if __name__ == "__main__":
    main()
