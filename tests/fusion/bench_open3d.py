"""Side-by-side peer of the Rust fusion bench: the same steps on the same frames with Open3D's
legacy API (and optionally plain numpy).

Reads the frames written by `cargo run --release -p twinloop-fusion --example fusion_bench`:
back-projects each 16UC1 + rgb8 view, transforms to the base frame, crops to the workspace box,
voxel-downsamples and farthest-point-samples `num_points`. Prints `key=value` lines.

usage: bench_open3d.py FRAMES_DIR [--iters N] [--numpy-iters N]
"""

import argparse
import json
import os
import sys
import time

import numpy as np

try:
    import open3d as o3d
except ImportError as e:  # the driver reports this as a missing peer, never a skip
    sys.exit(f"open3d is not importable ({e}); install tests/requirements/fusion.txt")


def load(frames_dir):
    with open(os.path.join(frames_dir, "frames.json")) as f:
        meta = json.load(f)
    cams = []
    for c in meta["cameras"]:
        w, h = c["width"], c["height"]
        depth = np.fromfile(os.path.join(frames_dir, c["depth"]), dtype="<u2").reshape(h, w)
        rgb = np.fromfile(os.path.join(frames_dir, c["color"]), dtype=np.uint8).reshape(h, w, 3)
        cams.append(dict(c, depth_img=depth, rgb_img=rgb, T=np.array(c["base_T_optical"])))
    return meta["config"], cams


def back_projected(cfg, cams):
    """Every camera's RGB-D view back-projected into the base frame and cropped to the
    workspace (Open3D's legacy API)."""
    merged = o3d.geometry.PointCloud()
    for c in cams:
        rgbd = o3d.geometry.RGBDImage.create_from_color_and_depth(
            o3d.geometry.Image(c["rgb_img"]),
            o3d.geometry.Image(c["depth_img"]),
            depth_scale=c["depth_scale"],
            depth_trunc=cfg["max_depth_m"],
            convert_rgb_to_intensity=False,
        )
        intr = o3d.camera.PinholeCameraIntrinsic(c["width"], c["height"], c["fx"], c["fy"], c["cx"], c["cy"])
        merged += o3d.geometry.PointCloud.create_from_rgbd_image(rgbd, intr, np.linalg.inv(c["T"]))
    box = o3d.geometry.AxisAlignedBoundingBox(cfg["workspace_min_m"], cfg["workspace_max_m"])
    return merged.crop(box)


def open3d_pipeline(cfg, cams, timings):
    t0 = time.perf_counter()
    cropped = back_projected(cfg, cams)
    t1 = time.perf_counter()
    down = cropped.voxel_down_sample(cfg["voxel_size_m"])
    t2 = time.perf_counter()
    out = down.farthest_point_down_sample(cfg["num_points"])
    t3 = time.perf_counter()
    timings.append((t1 - t0, t2 - t1, t3 - t2, t3 - t0))
    return np.asarray(down.points), np.asarray(out.points)


def numpy_pipeline(cfg, cams):
    pts, cols = [], []
    lo, hi = np.array(cfg["workspace_min_m"]), np.array(cfg["workspace_max_m"])
    for c in cams:
        h, w = c["depth_img"].shape
        z = c["depth_img"].astype(np.float64) / c["depth_scale"]
        u, v = np.meshgrid(np.arange(w), np.arange(h))
        xyz = np.stack([(u - c["cx"]) / c["fx"] * z, (v - c["cy"]) / c["fy"] * z, z], -1).reshape(-1, 3)
        p = xyz @ c["T"][:3, :3].T + c["T"][:3, 3]
        zf = z.reshape(-1)
        ok = (zf >= cfg["min_depth_m"]) & (zf <= cfg["max_depth_m"]) & np.all(p >= lo, 1) & np.all(p < hi, 1)
        pts.append(p[ok])
        cols.append(c["rgb_img"].reshape(-1, 3)[ok])
    p, col = np.concatenate(pts), np.concatenate(cols).astype(np.float64)
    keys = np.floor((p - lo) / cfg["voxel_size_m"]).astype(np.int64)
    _, inv, counts = np.unique(keys, axis=0, return_inverse=True, return_counts=True)
    inv = inv.reshape(-1)
    vox = np.stack([np.bincount(inv, p[:, a]) for a in range(3)], -1) / counts[:, None]
    vcol = np.stack([np.bincount(inv, col[:, a]) for a in range(3)], -1) / counts[:, None]
    k = min(cfg["num_points"], len(vox))
    mind = np.full(len(vox), np.inf)
    sel = np.empty(k, dtype=np.int64)
    cur = 0
    for i in range(k):
        sel[i] = cur
        mind = np.minimum(mind, ((vox - vox[cur]) ** 2).sum(1))
        cur = int(np.argmax(mind))
    return vox[sel], vcol[sel]


def coverage(points, samples):
    """Largest distance from any point to its nearest sample."""
    tree = o3d.geometry.KDTreeFlann(o3d.geometry.PointCloud(o3d.utility.Vector3dVector(samples)))
    worst = 0.0
    for p in points:
        _, _, d2 = tree.search_knn_vector_3d(p, 1)
        worst = max(worst, d2[0])
    return float(np.sqrt(worst))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("frames_dir")
    ap.add_argument("--iters", type=int, default=30)
    ap.add_argument("--numpy-iters", type=int, default=0)
    a = ap.parse_args()
    cfg, cams = load(a.frames_dir)
    timings = []
    open3d_pipeline(cfg, cams, [])  # warm-up
    cpu = []
    for _ in range(a.iters):
        c0 = time.thread_time()
        voxels, samples = open3d_pipeline(cfg, cams, timings)
        cpu.append(time.thread_time() - c0)
    med = lambda xs: float(np.median(xs)) * 1e3
    print(f"open3d {o3d.__version__}: {len(voxels)} voxels -> {len(samples)} points")
    print(
        "open3d stages median ms: project+crop %.3f, voxel %.3f, fps %.3f"
        % tuple(med([t[i] for t in timings]) for i in range(3))
    )
    print(f"open3d_median_wall_ms={med([t[3] for t in timings]):.3f}")
    print(f"open3d_median_cpu_ms={med(cpu):.3f}")
    print(f"open3d_fps_median_ms={med([t[2] for t in timings]):.3f}")
    print(f"open3d_coverage_m={coverage(voxels, samples):.5f}")
    if a.numpy_iters > 0:
        wall = []
        for _ in range(a.numpy_iters):
            t0 = time.perf_counter()
            numpy_pipeline(cfg, cams)
            wall.append(time.perf_counter() - t0)
        print(f"numpy_median_wall_ms={med(wall):.3f}")


if __name__ == "__main__":
    main()
