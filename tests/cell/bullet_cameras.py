#!/usr/bin/env python3
"""The twin's three RGB-D cameras rendered in the Bullet cell's world (the direct baseline: the
stack fed the real world's images instead of the twin's), as a process of its own so that CPU
rendering (pybullet's ER_TINY_RENDERER) never stalls the cell's 1 kHz loop.

The cell (tests/cell/bullet_cell.py --cameras) starts it and writes one JSON line per frame on
its stdin: the scene (arm joints, the cabinet as placed and its joints, the plinth) and the
stamp. Intrinsics and poses are the twin's own, read at run time from its
`/camera_<name>/color/camera_info` and `/tf_static` (the optical frames in panda_link0); the
frames go out as the twin publishes them (realsense2_camera names, rgb8 colour, 16UC1
little-endian millimetre depth aligned to colour, 0 = no return, ranges 0.1-10 m, the optical
frame as frame_id, CameraInfo for both streams) under a prefix:
`<prefix>/camera_<name>/color/image_raw` ..., so fusion can be remapped to them.

Reading /tf_static needs rclpy typesupport for tf2_msgs, which PyPI lacks: tests/typesupport.sh
builds it from tests/msgs/tf2_msgs."""
import argparse
import json
import math
import os
import signal
import sys
import threading

import numpy as np
import pybullet as pb
import pybullet_data
import rclpy
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import CameraInfo, Image

NAMES = ["top", "left", "right"]  # the twin's rig
NEAR_M, FAR_M = 0.1, 10.0  # the twin's camera ranges: depth outside is no return (0)
TABLE = ([0.5, 0.0, -0.05], [1.0, 1.0, 0.05])


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--prefix", default="/cell", help="topics go under this prefix")
    p.add_argument("--names", default=",".join(NAMES), help="camera names of the twin's rig")
    return p.parse_args(argv)


def quat_matrix(x, y, z, w):
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def view_matrix(position, orientation):
    """OpenGL view matrix (column-major, as pybullet takes it) of an optical frame (z forward, y
    down) at this pose in the world: the GL camera looks down -z with y up."""
    r = quat_matrix(*orientation) @ np.diag([1.0, -1.0, -1.0])
    m = np.eye(4)
    m[:3, :3] = r.T
    m[:3, 3] = -r.T @ np.asarray(position)
    return m.T.flatten().tolist()


def projection_matrix(k, width, height):
    """OpenGL projection (column-major) of a pinhole K, pixel (u, v) seeing the ray through
    image point (u, v). The tiny renderer samples column u at NDC x = 2u/w - 1 and row v (top
    down) at NDC y = 1 - 2(v + 1)/h (measured: spheres land on their projected centres)."""
    fx, cx, fy, cy = k[0], k[2], k[4], k[5]
    m = np.zeros((4, 4))
    m[0, 0], m[0, 2] = 2 * fx / width, 1 - 2 * cx / width
    m[1, 1], m[1, 2] = 2 * fy / height, (2 * cy + 2) / height - 1
    m[2, 2], m[2, 3] = -(FAR_M + NEAR_M) / (FAR_M - NEAR_M), -2 * FAR_M * NEAR_M / (FAR_M - NEAR_M)
    m[3, 2] = -1.0
    return m.T.flatten().tolist()


def depth_mm(zbuf):
    """pybullet's depth buffer -> z along the optical axis in mm, 0 where nothing is in range."""
    z = FAR_M * NEAR_M / (FAR_M - (FAR_M - NEAR_M) * zbuf)
    mm = np.rint(z * 1000.0)
    mm[(zbuf >= 1.0) | (z < NEAR_M) | (z > FAR_M)] = 0
    return mm.astype("<u2")


class Scene:
    """The cell's world without physics: poses set from the cell's lines."""

    def __init__(self):
        self.c = pb.connect(pb.DIRECT)
        pb.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=self.c)
        self.box(*TABLE)
        self.panda = pb.loadURDF("franka_panda/panda.urdf", useFixedBase=True, physicsClientId=self.c)
        self.obj = self.plinth = None
        self.placed = None

    def box(self, centre, half, orientation=(0, 0, 0, 1)):
        vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=half, rgbaColor=[0.6, 0.5, 0.4, 1], physicsClientId=self.c)
        return pb.createMultiBody(0, -1, vis, basePosition=centre, baseOrientation=orientation, physicsClientId=self.c)

    def set(self, s):
        for i, q in zip([0, 1, 2, 3, 4, 5, 6, 9, 10], s["arm"]):
            pb.resetJointState(self.panda, i, q, physicsClientId=self.c)
        o = s.get("object")
        placed = (o["urdf"], o["position"], o["orientation"], s.get("plinth")) if o else None
        if placed != self.placed:
            for b in (self.obj, self.plinth):
                if b is not None:
                    pb.removeBody(b, physicsClientId=self.c)
            self.obj = self.plinth = None
            if o:
                self.obj = pb.loadURDF(o["urdf"], basePosition=o["position"], baseOrientation=o["orientation"], useFixedBase=True,
                                       physicsClientId=self.c)
            if s.get("plinth"):
                self.plinth = self.box(*s["plinth"])
            self.placed = placed
        if o:
            for j, q in o["joints"]:
                pb.resetJointState(self.obj, j, q, physicsClientId=self.c)

    def render(self, pose, k, width, height):
        _, _, rgba, zbuf, _ = pb.getCameraImage(width, height, view_matrix(*pose), projection_matrix(k, width, height),
                                                renderer=pb.ER_TINY_RENDERER, flags=pb.ER_NO_SEGMENTATION_MASK, physicsClientId=self.c)
        rgb = np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3]
        return np.ascontiguousarray(rgb), depth_mm(np.asarray(zbuf, dtype=np.float64).reshape(height, width))


class Cameras(Node):
    def __init__(self, a):
        super().__init__("bullet_cameras")
        try:
            from tf2_msgs.msg import TFMessage
        except ImportError:
            raise SystemExit("bullet cameras: no rclpy typesupport for tf2_msgs (not on PyPI) to read the twin's /tf_static: "
                             "run tests/typesupport.sh, which builds it from tests/msgs/tf2_msgs, and put it on PYTHONPATH")
        self.names = a.names.split(",")
        self.info, self.pose = {}, {}
        self.lock = threading.Lock()
        latched = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.create_subscription(TFMessage, "/tf_static", self.on_tf, latched)
        sensor = QoSProfile(depth=5, reliability=ReliabilityPolicy.BEST_EFFORT)
        self.pubs = {}
        for n in self.names:
            self.create_subscription(CameraInfo, f"/camera_{n}/color/camera_info", lambda m, n=n: self.on_info(n, m), sensor)
            base = f"{a.prefix.rstrip('/')}/camera_{n}"
            q = QoSProfile(depth=5, reliability=ReliabilityPolicy.RELIABLE)
            self.pubs[n] = [self.create_publisher(t, base + s, q) for t, s in
                            ((Image, "/color/image_raw"), (CameraInfo, "/color/camera_info"),
                             (Image, "/aligned_depth_to_color/image_raw"), (CameraInfo, "/aligned_depth_to_color/camera_info"))]
        self.frames = {f"camera_{n}_color_optical_frame": n for n in self.names}

    def on_tf(self, m):
        with self.lock:
            for t in m.transforms:
                n = self.frames.get(t.child_frame_id)
                if n is not None and t.header.frame_id == "panda_link0":
                    p, r = t.transform.translation, t.transform.rotation
                    self.pose[n] = ([p.x, p.y, p.z], [r.x, r.y, r.z, r.w])

    def on_info(self, n, m):
        with self.lock:
            self.info[n] = m

    def ready(self):
        with self.lock:
            return [n for n in self.names if n not in self.info or n not in self.pose]

    def publish(self, scene, stamp):
        with self.lock:
            cams = [(n, self.info[n], self.pose[n]) for n in self.names if n in self.info and n in self.pose]
        for n, info, pose in cams:
            rgb, depth = scene.render(pose, list(info.k), info.width, info.height)
            frame = f"camera_{n}_color_optical_frame"
            color = Image(height=info.height, width=info.width, encoding="rgb8", is_bigendian=0, step=info.width * 3, data=rgb.tobytes())
            dimg = Image(height=info.height, width=info.width, encoding="16UC1", is_bigendian=0, step=info.width * 2, data=depth.tobytes())
            ci = CameraInfo(height=info.height, width=info.width, distortion_model=info.distortion_model, d=list(info.d),
                            k=list(info.k), r=list(info.r), p=list(info.p))
            for m in (color, dimg, ci):
                m.header.stamp.sec, m.header.stamp.nanosec = stamp
                m.header.frame_id = frame
            c_pub, ci_pub, d_pub, di_pub = self.pubs[n]
            c_pub.publish(color)
            ci_pub.publish(ci)
            d_pub.publish(dimg)
            di_pub.publish(ci)


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    rclpy.init()
    node = Cameras(a)
    scene = Scene()
    latest, have = [None], threading.Event()

    def read():
        for line in sys.stdin:
            latest[0] = line
            have.set()
        have.set()  # stdin closed: the cell is gone
    threading.Thread(target=read, daemon=True).start()
    threading.Thread(target=rclpy.spin, args=(node,), daemon=True).start()
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
    signal.signal(signal.SIGINT, lambda *_: stop.append(1))
    waiting = None
    while not stop:
        if not have.wait(0.5):
            continue
        have.clear()
        line, latest[0] = latest[0], None
        if line is None:
            break
        missing = node.ready()
        if missing:
            if missing != waiting:
                node.get_logger().info(f"waiting for the twin's camera_info and /tf_static of {', '.join(missing)}")
                waiting = missing
            continue
        s = json.loads(line)
        scene.set(s)
        node.publish(scene, tuple(s["stamp"]))
    node.destroy_node()
    rclpy.try_shutdown()


class BulletCameras:
    """The cell's side: starts the renderer process and hands it the scene at the camera rate
    (dropped while it is busy: a pipe that would block is skipped)."""

    def __init__(self, prefix):
        import subprocess
        self.p = subprocess.Popen([sys.executable, os.path.abspath(__file__), "--prefix", prefix], stdin=subprocess.PIPE)
        os.set_blocking(self.p.stdin.fileno(), False)

    def send(self, stamp, world):
        line = (json.dumps({"stamp": [stamp.sec, stamp.nanosec], **world.scene()}) + "\n").encode()
        try:
            os.write(self.p.stdin.fileno(), line)
        except (BlockingIOError, BrokenPipeError):
            pass

    def close(self):
        try:
            self.p.stdin.close()
        except OSError:
            pass
        self.p.send_signal(signal.SIGINT)
        try:
            self.p.wait(5)
        except Exception:
            self.p.kill()


if __name__ == "__main__":
    main()
