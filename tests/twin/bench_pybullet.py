"""pybullet CPU (TinyRenderer) RGB-D rendering of a scene comparable to the twin's:
table, our Panda URDF (primitive shapes), one committed GAPart cabinet, three 640x480 cameras
placed like twinloop_twin::camera::default_rig. Prints one JSON line."""
import argparse
import json
import math
import os
import time

import pybullet as p

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--object", default="train/train_001")
    ap.add_argument("--target", default="0.67,0.0,0.2", help="rig target (point indicator), base frame")
    ap.add_argument("--front-x", type=float, default=0.7)
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--width", type=int, default=640)
    ap.add_argument("--height", type=int, default=480)
    a = ap.parse_args()

    p.connect(p.DIRECT)
    table = p.createCollisionShape(p.GEOM_BOX, halfExtents=[1.0, 1.0, 0.05])
    table_vis = p.createVisualShape(p.GEOM_BOX, halfExtents=[1.0, 1.0, 0.05], rgbaColor=[0.48, 0.38, 0.27, 1])
    p.createMultiBody(0, table, table_vis, basePosition=[0.5, 0, -0.05])
    p.loadURDF(os.path.join(ROOT, "assets/panda/panda.urdf"), useFixedBase=True)
    ann = json.load(open(os.path.join(ROOT, "assets/objects", a.object + ".json")))
    depth = ann["body_size_m"][0]
    p.loadURDF(
        os.path.join(ROOT, "assets/objects", a.object + ".urdf"),
        basePosition=[a.front_x + depth / 2, 0, 0],
        baseOrientation=p.getQuaternionFromEuler([0, 0, math.pi]),
        useFixedBase=True,
    )
    x, y, z = (float(v) for v in a.target.split(","))
    rig = [
        ([x - 0.05, y, z + 1.3], [1, 0, 0]),
        ([x - 0.55, y + 0.75, z + 0.55], [0, 0, 1]),
        ([x - 0.55, y - 0.75, z + 0.55], [0, 0, 1]),
    ]
    f = a.width * 615.0 / 640.0
    fov = 2 * math.degrees(math.atan(a.height / 2 / f))
    proj = p.computeProjectionMatrixFOV(fov, a.width / a.height, 0.1, 10.0)
    views = [p.computeViewMatrix(eye, [x, y, z], up) for eye, up in rig]

    def frame_set():
        for v in views:
            p.getCameraImage(a.width, a.height, v, proj, renderer=p.ER_TINY_RENDERER)

    frame_set()  # warm-up
    times = []
    c0 = time.process_time()
    for _ in range(a.reps):
        t0 = time.perf_counter()
        frame_set()
        times.append((time.perf_counter() - t0) * 1000)
    cpu_ms = (time.process_time() - c0) * 1000 / a.reps
    times.sort()
    # Minimum, like the twin's figure: robust to other load on the machine.
    ms = times[0]
    print(json.dumps({"pybullet_three_640x480_ms": round(ms, 2), "pybullet_three_640x480_cpu_ms": round(cpu_ms, 1), "pybullet_three_640x480_median_ms": round(times[len(times) // 2], 2), "pybullet_per_frame_ms": round(ms / 3, 2), "reps": a.reps}))


if __name__ == "__main__":
    main()
