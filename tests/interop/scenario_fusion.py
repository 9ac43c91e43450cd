"""`twinloop fusion` driven through DDS by rclpy: this script plays three RGB-D cameras
(realsense2_camera topics, aligned depth) looking at a known scene (tests/fusion/scene.py,
rendered with numpy) and checks the fused /fusion/points against the scene geometry.

    scenario_fusion.py CASE    CASE: geometry | bad_input | silent | tf | self_filter | twin

geometry:  extrinsics from the config fallback; every point within 2 mm of a scene surface,
           colors of points away from surface edges exactly their surface's paint, exactly
           4096 points, x/y/z/rgb float32 fields, frame panda_link0, stamp of a published set;
           16UC1+rgb8 and 32FC1+bgr8 cameras mixed; ~/timing.
bad_input: while the good streams run, camera `top` also gets messages with a wrong encoding,
           wrong step, short data, singular and NaN K, and an unknown frame; each is dropped
           with its log line (rate-limited) and the clouds stay right; NaN or non-unit fallback
           poses set over the parameter service are refused.
silent:    camera `right` stops: reported silent, the others keep fusing (partial sets), and it
           is reported resumed when it comes back.
self_filter: /joint_states holds the arm with its hand frame 3 cm above the box top (pointing
           down, so the hand's collision box cuts the top); with self_filter on, no box-top
           point lies under the hand, where the geometry case finds some.
tf:        no fallback poses; `twinloop tf-static` publishes the three camera frames on
           /tf_static and the clouds are right (extrinsics from TF).
twin:      the twin's own cameras (`twinloop twin`, camera_hz 5, extrinsics from its /tf_static)
           feed `twinloop fusion` (self_filter on, the arm posed from the twin's /joint_states):
           4096 points in panda_link0 inside the workspace box, above the table top, nearly all
           on the cabinet body (train #1, box from its annotation and the front plane of the
           drawer's GAPart box on /twin/gaparts), points within 3 mm of the cabinet front and
           inside the handle's box, drawer and handle points in their paint's hue.
"""
import json
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
os.environ.setdefault("FASTDDS_DEFAULT_PROFILES_FILE", str(ROOT / "tests" / "fastdds_profile.xml"))
sys.path.insert(0, str(ROOT / "tests" / "fusion"))

import numpy as np  # noqa: E402
import rclpy  # noqa: E402
from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue  # noqa: E402
from rcl_interfaces.srv import SetParameters  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rclpy.qos import QoSProfile, ReliabilityPolicy, qos_profile_sensor_data  # noqa: E402
from sensor_msgs.msg import CameraInfo, Image, JointState, PointCloud2  # noqa: E402
from twinloop_msgs.msg import FusionTiming, TaskInfo  # noqa: E402
from visualization_msgs.msg import MarkerArray  # noqa: E402

import scene  # noqa: E402
from peer import Proc, check, fail, fields, spin_until, stamp_ns  # noqa: E402

CASE = sys.argv[1] if len(sys.argv) > 1 else "geometry"
NAMES = ["top", "left", "right"]
RATE_HZ = 10.0
# Arm pose with the panda_hand frame at (0.6, 0, 0.33), z down (found with tests/robot/panda_fk.py):
# its 6 x 20 cm collision box (x along world x) spans z 0.264..0.33 and cuts the box top (z 0.3).
HAND_Q = [0.0, 0.27346, 0.0, -1.96854, 0.0, 2.198, 0.7854]


def under_hand(xyz):
    """Box-top points inside the hand's footprint (less 5 mm; the filter pads it by 1 cm)."""
    on_top = scene.rect_distance(xyz, scene.RECTS[0]) < 0.002
    return on_top & (np.abs(xyz[:, 0] - 0.6) < 0.025) & (np.abs(xyz[:, 1]) < 0.095)


ENCODINGS = {"top": ("16UC1", "rgb8"), "left": ("16UC1", "rgb8"), "right": ("32FC1", "bgr8")}


def image(frame, width, height, encoding, step, data):
    m = Image()
    m.header.frame_id = frame
    m.width, m.height, m.encoding, m.step = width, height, encoding, step
    m.data = bytes(data)
    return m


def camera_messages(cam):
    depth_m, rgb = cam.render()
    denc, cenc = ENCODINGS[cam.name]
    if denc == "16UC1":
        depth = image(cam.frame, cam.width, cam.height, denc, cam.width * 2,
                      np.round(depth_m * 1000).astype("<u2").tobytes())
    else:
        depth = image(cam.frame, cam.width, cam.height, denc, cam.width * 4, depth_m.astype("<f4").tobytes())
    pixels = rgb if cenc == "rgb8" else rgb[..., ::-1]
    color = image(cam.frame, cam.width, cam.height, cenc, cam.width * 3, np.ascontiguousarray(pixels).tobytes())
    info = CameraInfo()
    info.header.frame_id = cam.frame
    info.width, info.height = cam.width, cam.height
    info.k = [float(v) for v in cam.K]
    info.distortion_model = "plumb_bob"
    info.d = [0.0] * 5
    return color, depth, info


class Cameras(Node):
    def __init__(self):
        super().__init__("fake_cameras")
        self.cams = {n: scene.Camera(n) for n in NAMES}
        self.msgs = {n: camera_messages(c) for n, c in self.cams.items()}
        self.pubs = {}
        for n in NAMES:
            base = f"/camera_{n}"
            self.pubs[n] = (
                self.create_publisher(Image, f"{base}/color/image_raw", qos_profile_sensor_data),
                self.create_publisher(Image, f"{base}/aligned_depth_to_color/image_raw", qos_profile_sensor_data),
                self.create_publisher(CameraInfo, f"{base}/color/camera_info", qos_profile_sensor_data),
            )
        self.live = set(NAMES)
        self.stamps = set()
        self.extra = []  # (camera, which, message) published every tick, stamped 3 ms later
        self.js_pub = self.create_publisher(JointState, "/joint_states", 10)
        self.create_timer(1.0 / RATE_HZ, self.tick)

    def tick(self):
        now = self.get_clock().now()
        stamp = now.to_msg()
        self.stamps.add(now.nanoseconds)
        for n in NAMES:
            if n not in self.live:
                continue
            for pub, m in zip(self.pubs[n], self.msgs[n]):
                m.header.stamp = stamp
                pub.publish(m)
        js = JointState(name=[f"panda_joint{i}" for i in range(1, 8)] + ["panda_finger_joint1", "panda_finger_joint2"],
                        position=HAND_Q + [0.04, 0.04])
        js.header.stamp = stamp
        self.js_pub.publish(js)
        later = rclpy.time.Time(nanoseconds=now.nanoseconds + 3_000_000).to_msg()
        for n, which, m in self.extra:
            m.header.stamp = later
            self.pubs[n][which].publish(m)


def timing(m):
    """The parts of a FusionTiming report the checks read."""
    return {"stamp_ns": stamp_ns(m.stamp), "cameras": list(m.cameras), "partial": m.partial, "total_ms": m.total_ms}


class Clouds(Node):
    def __init__(self):
        super().__init__("cloud_checker")
        deep = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE)
        self.clouds, self.timings = [], []
        self.create_subscription(PointCloud2, "/fusion/points", lambda m: self.clouds.append((time.time(), m)), deep)
        self.create_subscription(FusionTiming, "/fusion/timing", lambda m: self.timings.append(timing(m)), deep)


def check_cloud(msg, published_stamps, surfaces_needed=(0,)):
    check(msg.header.frame_id == "panda_link0", f"frame_id {msg.header.frame_id!r}")
    stamp = msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec
    check(stamp in published_stamps, f"cloud stamp {stamp} is not the stamp of a published camera set")
    check(msg.height * msg.width == 4096 and len(msg.data) == 4096 * msg.point_step,
          f"{msg.height}x{msg.width} points, {len(msg.data)} bytes")
    fields = [(f.name, f.offset, f.datatype, f.count) for f in msg.fields]
    check(fields == [("x", 0, 7, 1), ("y", 4, 7, 1), ("z", 8, 7, 1), ("rgb", 12, 7, 1)], f"fields {fields}")
    check(msg.point_step == 16 and not msg.is_bigendian, f"point_step {msg.point_step}")
    xyz, rgb = scene.decode_cloud(msg)
    dist = scene.surface_distances(xyz)
    order = np.sort(dist, axis=1)
    worst = order[:, 0].max()
    check(worst < 0.002, f"a point is {worst * 1000:.2f} mm from every scene surface (max allowed 2 mm)")
    # Away from edges (second surface > 1 cm), a voxel holds one surface only: its paint exactly.
    clear = order[:, 1] > 0.01
    want = np.array([r[4] for r in scene.RECTS], np.uint8)[np.argmin(dist, axis=1)]
    bad = np.abs(rgb[clear].astype(int) - want[clear].astype(int)).max(axis=1) > 1
    check(clear.mean() > 0.5, f"only {clear.mean():.0%} of the points are away from edges")
    check(not bad.any(), f"{bad.sum()} of {clear.sum()} points away from edges have the wrong color, "
          f"e.g. {rgb[clear][bad][:3].tolist()} instead of {want[clear][bad][:3].tolist()}")
    surfaces = set(np.argmin(dist, axis=1)[clear].tolist())
    check(set(surfaces_needed) <= surfaces, f"surfaces seen: {sorted(surfaces)}, need {sorted(surfaces_needed)}")
    return stamp, worst


def box_corners(marker):
    """The 8 corners of a GAPart LINE_LIST marker (edges (i, i|bit) in order, bits 0/1/2 =
    box x/y/z; box x is the part's outward normal)."""
    pts = [np.array([p.x, p.y, p.z]) for p in marker.points]
    c, k = [None] * 8, 0
    for i in range(8):
        for b in (1, 2, 4):
            if i & b == 0:
                c[i], c[i | b] = pts[k], pts[k + 1]
                k += 2
    return np.array(c)


def box_frame(c):
    """(centre, unit axes as rows, half extents) of a box from its corners."""
    axes = np.array([c[1] - c[0], c[2] - c[0], c[4] - c[0]])
    half = np.linalg.norm(axes, axis=1) / 2
    return c.mean(axis=0), axes / (2 * half[:, None]), half


def in_box(xyz, frame, grow):
    centre, axes, half = frame
    return np.all(np.abs((xyz - centre) @ axes.T) <= half + grow, axis=1)


def twin_case():
    """The twin's cameras through `twinloop fusion` (see the module docstring)."""
    twin = Proc("twin", "--ros-args", "-p", "camera_hz:=5.0", "-p", "split:=train", "-p", "object_index:=1",
                "-p", "seed:=0", "-p", "task:=open_drawer")
    fusion = Proc("fusion", "--ros-args", "-p", "self_filter:=true", "-p", "publish_timing:=true")
    sink = Clouds()
    parts, tasks = [], []
    latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                         durability=rclpy.qos.DurabilityPolicy.TRANSIENT_LOCAL)
    sink.create_subscription(MarkerArray, "/twin/gaparts", parts.append, 10)
    sink.create_subscription(TaskInfo, "/twin/task", lambda m: tasks.append(fields(m)), latched)

    def spin(cond, timeout, what):
        t0 = time.time()
        while time.time() - t0 < timeout:
            if cond():
                return
            rclpy.spin_once(sink, timeout_sec=0.02)
        fail(f"timed out after {timeout}s waiting for {what}\ntwin stderr: {twin.err[-15:]}\n"
             f"fusion stderr: {fusion.err[-15:]}")

    try:
        twin.wait_for("twin (", timeout=60, stream="err")
        fusion.wait_for("fusing 3 camera(s)", stream="err", timeout=20)
        spin(lambda: tasks and parts, 30, "/twin/task and /twin/gaparts")
        # Clouds of full sets only, after the self-filter has seen /joint_states.
        spin(lambda: sum(t["cameras"] == NAMES for t in sink.timings) >= 4, 60, "4 fused sets of the twin's cameras")
        task = tasks[-1]
        ann = json.loads((ROOT / "assets" / "objects" / task["split"] / f"{task['object_id']}.json").read_text())
        depth, width, height = ann["body_size_m"]
        boxes = {m.text: box_frame(box_corners(m)) for m in parts[-1].markers if m.ns in ("drawer", "handle")}
        check(task["target_part"] in boxes and task["handle"] in boxes, f"no GAPart boxes for {task} in {list(boxes)}")
        # The drawer's front face (box +x) is the cabinet front plane while the drawer is shut.
        d_centre, d_axes, d_half = boxes[task["target_part"]]
        normal = d_axes[0]
        front = d_centre + d_half[0] * normal
        full = {t["stamp_ns"] for t in sink.timings if t["cameras"] == NAMES}
        clouds = [m for _, m in sink.clouds if m.header.stamp.sec * 10**9 + m.header.stamp.nanosec in full][1:]
        check(len(clouds) >= 3, f"only {len(clouds)} clouds of full sets")
        lo, hi = np.array([-0.2, -0.8, 0.005]), np.array([1.4, 0.8, 1.5])
        for m in clouds:
            check(m.header.frame_id == "panda_link0", f"frame_id {m.header.frame_id!r}")
            check(m.height * m.width == 4096 and len(m.data) == 4096 * m.point_step, f"{m.width} points")
            xyz, rgb = scene.decode_cloud(m)
            check(np.isfinite(xyz).all(), "non-finite points")
            check(np.all((xyz >= lo - 1e-4) & (xyz <= hi + 1e-4)), "points outside the workspace box")
            check(xyz[:, 2].min() >= -0.002, f"a point {-xyz[:, 2].min() * 1000:.1f} mm under the table top")
            # The cabinet body: from the front plane back by its depth (the handle reaches out in
            # front), its width about the drawer's centre line, from the table top to its height.
            out = -(xyz - front) @ normal
            side = (xyz - d_centre) @ d_axes[1]
            body = (out >= -0.06) & (out <= depth + 0.01) & (np.abs(side) <= width / 2 + 0.01) & \
                   (xyz[:, 2] <= height + 0.01)
            check(body.mean() >= 0.98, f"only {body.mean():.1%} of the points are on the cabinet; others e.g. "
                  f"{xyz[~body][:3].round(3).tolist()}")
            on_front = (np.abs(out) < 0.003) & in_box(xyz, boxes[task["target_part"]], 0.003)
            check(on_front.sum() >= 50, f"{on_front.sum()} points within 3 mm of the cabinet front")
            handle = in_box(xyz, boxes[task["handle"]], 0.004)
            check(handle.sum() >= 3, f"{handle.sum()} points on the handle")
            # Paint (shaded by the headlight): drawer blue, handle yellow; nothing black.
            col = rgb.astype(int)
            check((col.sum(axis=1) > 30).all(), "black points (no color)")
            front_only = on_front & ~in_box(xyz, boxes[task["handle"]], 0.02)
            blue = (col[front_only, 2] > col[front_only, 0] + 40).mean()
            check(blue >= 0.9, f"only {blue:.0%} of the drawer-front points are drawer blue")
            yellow = (col[handle, 0] > col[handle, 2] + 40).mean()
            check(yellow >= 0.5, f"only {yellow:.0%} of the handle points are handle yellow")
        print(f"{len(clouds)} clouds of the twin's cameras; last: {body.mean():.1%} on the cabinet, {on_front.sum()} "
              f"points on its front ({blue:.0%} drawer blue), {handle.sum()} on the handle ({yellow:.0%} yellow)")
        check(fusion.stop() == 0, "fusion exited non-zero")
        check(twin.stop() == 0, "twin exited non-zero")
    except SystemExit:
        print("twin log:\n" + "\n".join(twin.err[-15:]) + "\nfusion log:\n" + "\n".join(fusion.err[-15:]), flush=True)
        fusion.stop()
        twin.stop()
        raise
    print("OK fusion twin")
    sink.destroy_node()
    rclpy.shutdown()


def main():
    rclpy.init()
    if CASE == "twin":
        return twin_case()
    cams, sink = Cameras(), Clouds()
    fallback = [v for n in NAMES for v in cams.cams[n].pose7()]
    args = ["fusion", "--ros-args", "-p", "publish_timing:=true", "-p", "log_interval_s:=1.0"]
    tfs = []
    if CASE == "tf":
        for n in NAMES:
            c = cams.cams[n]
            tfs.append(Proc("tf-static", "panda_link0", c.frame, *map(str, c.pose7())))
    else:
        if CASE == "self_filter":
            args += ["-p", "self_filter:=true"]
        args += ["-p", "fallback_extrinsics:=[" + ", ".join(repr(v) for v in fallback) + "]"]
    fusion = Proc(*args)
    fusion.wait_for("fusing 3 camera(s)", stream="err", timeout=20)

    class Spinner(Node):
        pass

    def spin(cond, timeout, what):
        t0 = time.time()
        while time.time() - t0 < timeout:
            if cond():
                return
            rclpy.spin_once(cams, timeout_sec=0.005)
            rclpy.spin_once(sink, timeout_sec=0.005)
        fail(f"timed out after {timeout}s waiting for {what}\nfusion stderr: {fusion.err[-25:]}")

    def log_lines(text):
        return [line for line in fusion.err if text in line]

    spin(lambda: len(sink.clouds) >= 5, 30, "5 clouds")
    for _, m in sink.clouds:
        check_cloud(m, cams.stamps)
    worst = max(check_cloud(m, cams.stamps)[1] for _, m in sink.clouds)
    print(f"first {len(sink.clouds)} clouds right: worst point {worst * 1000:.3f} mm from the surfaces")

    ALL = (0, 3, 4, 5)  # box top, both long sides (one per side camera), wall

    def check_full_sets(count):
        # A camera whose first CameraInfo was lost (best effort) sits out the first sets.
        n = len(sink.timings)
        spin(lambda: sum(t["cameras"] == NAMES for t in sink.timings[n:]) >= count, 20, f"{count} full sets")
        full = {t["stamp_ns"] for t in sink.timings[n:] if t["cameras"] == NAMES}
        checked = 0
        for _, m in sink.clouds:
            if m.header.stamp.sec * 10**9 + m.header.stamp.nanosec in full:
                check_cloud(m, cams.stamps, ALL)
                checked += 1
        check(checked >= count - 1, f"only {checked} clouds of full sets arrived")
        return checked

    def full_clouds():
        full = {t["stamp_ns"] for t in sink.timings if t["cameras"] == NAMES}
        return [m for _, m in sink.clouds if m.header.stamp.sec * 10**9 + m.header.stamp.nanosec in full]

    if CASE == "geometry":
        print(f"{check_full_sets(5)} clouds of full sets right, every surface seen")
        under = [int(under_hand(scene.decode_cloud(m)[0]).sum()) for m in full_clouds()]
        check(min(under) >= 3, f"box-top points where the self_filter case puts the hand: {under}")
        print(f"box-top points under the (absent) hand: {min(under)}..{max(under)} per cloud")
        spin(lambda: len(sink.timings) >= 3, 10, "~/timing")
        t = sink.timings[-1]
        check(t["cameras"] == NAMES and not t["partial"] and t["total_ms"] > 0, f"timing {t}")
        check(log_lines("extrinsics panda_link0 <- camera_top_color_optical_frame from the fallback pose"),
              "no log line says where top's extrinsics came from")
    elif CASE == "self_filter":
        check(log_lines("self-filter on"), "self-filter not on")
        print(f"{check_full_sets(5)} clouds of full sets right")
        # The first clouds may predate the first /joint_states (no shapes yet).
        under = [int(under_hand(scene.decode_cloud(m)[0]).sum()) for m in full_clouds()[3:]]
        check(len(under) >= 3 and max(under) == 0, f"box-top points under the hand survived the self-filter: {under}")
        print(f"self-filter: no box-top point under the hand in {len(under)} clouds")
    elif CASE == "tf":
        # Until a camera's frame is on /tf_static its pairs are dropped (no fallback here).
        spin(lambda: all(log_lines(f"extrinsics panda_link0 <- camera_{n}_color_optical_frame from TF")
                         for n in NAMES), 20, "every camera's extrinsics from TF")
        n = check_full_sets(5)
        check(not log_lines("from the fallback pose"), "a fallback pose was used")
        print(f"{n} clouds of full sets with extrinsics from /tf_static: right")
    elif CASE == "bad_input":
        top = cams.cams["top"]
        color, depth, info = cams.msgs["top"]
        wrong_enc = image(top.frame, top.width, top.height, "yuv422", top.width * 3, color.data)
        wrong_step = image(top.frame, top.width, top.height, "16UC1", top.width * 2 - 2, depth.data)
        short = image(top.frame, top.width, top.height, "rgb8", top.width * 3, bytes(color.data)[:-5])
        singular = CameraInfo(header=info.header, width=info.width, height=info.height, k=[0.0] * 9)
        nan_k = CameraInfo(header=info.header, width=info.width, height=info.height,
                           k=[float("nan")] + list(info.k)[1:])
        mystery_c = image("mystery_optical_frame", top.width, top.height, "rgb8", top.width * 3, color.data)
        mystery_d = image("mystery_optical_frame", top.width, top.height, "16UC1", top.width * 2, depth.data)
        cams.extra = [("top", 0, wrong_enc), ("top", 1, wrong_step), ("top", 0, short),
                      ("top", 2, singular), ("top", 2, nan_k), ("top", 0, mystery_c), ("top", 1, mystery_d)]
        before = len(sink.clouds)
        t0 = time.time()
        expect = ["color: unsupported encoding \"yuv422\"", "depth: step", "color: data length",
                  "K is singular", "K has a non-finite entry", "unknown frame `mystery_optical_frame`"]
        spin(lambda: all(log_lines(e) for e in expect) and len(sink.clouds) >= before + 15, 30,
             "a log line for every bad input while clouds keep coming")
        elapsed = time.time() - t0
        for _, m in sink.clouds[before:]:
            check_cloud(m, cams.stamps)
        # Rate-limited: one line per kind per log_interval_s (1 s), not one per message.
        n = len(log_lines("unsupported encoding"))
        check(n <= elapsed / 1.0 + 2, f"{n} encoding lines in {elapsed:.1f} s: not rate-limited")
        print(f"bad inputs dropped with {sum(len(log_lines(e)) for e in expect)} log lines in {elapsed:.1f} s; "
              f"{len(sink.clouds) - before} good clouds meanwhile, all right")
        for e in expect:
            print("  ", log_lines(e)[0].split("]: ", 1)[-1])
        cli = sink.create_client(SetParameters, "/fusion/set_parameters")
        check(cli.wait_for_service(timeout_sec=10), "no /fusion/set_parameters")
        for bad, why in ((float("nan"), "NaN"), (2.0, "norm")):
            pose = list(fallback)
            pose[0 if why == "NaN" else 6] = bad
            req = SetParameters.Request(parameters=[Parameter(
                name="fallback_extrinsics",
                value=ParameterValue(type=ParameterType.PARAMETER_DOUBLE_ARRAY, double_array_value=pose))])
            fut = cli.call_async(req)
            spin(fut.done, 10, "set_parameters reply")
            r = fut.result().results[0]
            check(not r.successful, f"a {why} fallback pose was accepted")
            if why == "norm":
                check("norm" in r.reason, f"reason {r.reason!r}")
            print(f"  {why} fallback pose refused: {r.reason}")
        before = len(sink.clouds)
        spin(lambda: len(sink.clouds) >= before + 3, 10, "clouds after the refused parameters")
        check_cloud(sink.clouds[-1][1], cams.stamps)
    elif CASE == "silent":
        cams.live.discard("right")
        t_off = time.time()
        spin(lambda: log_lines("camera `right` silent"), 10, "the silent report")
        print(f"reported after {time.time() - t_off:.2f} s:", log_lines("camera `right` silent")[0].split("]: ", 1)[-1])
        t_rep = time.time()
        spin(lambda: sum(1 for t, _ in sink.clouds if t > t_rep) >= 10, 15, "clouds without camera right")
        for t, m in sink.clouds:
            if t > t_rep:
                check_cloud(m, cams.stamps)
        spin(lambda: any(t["cameras"] == ["top", "left"] and t["partial"] for t in sink.timings), 10,
             "a partial set of top and left on ~/timing")
        cams.live.add("right")
        spin(lambda: log_lines("camera `right` resumed"), 10, "the resumed report")
        n = len(sink.timings)
        spin(lambda: any(t["cameras"] == NAMES for t in sink.timings[n:]), 10, "full sets again")
        print("right silent: reported, top+left kept fusing; resumed: full sets again")
    else:
        fail(f"unknown case {CASE}")

    rc = fusion.stop()
    for p in tfs:
        p.stop()
    check(rc == 0, f"fusion exited {rc}")
    print(f"OK fusion {CASE}")
    cams.destroy_node()
    sink.destroy_node()
    rclpy.shutdown()


if __name__ == "__main__":
    main()
