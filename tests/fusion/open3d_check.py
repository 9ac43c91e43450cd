"""Cross-check of twinloop-fusion against Open3D's legacy pipeline on the same frames.

Reads FRAMES_DIR (frames.json + raw images, written by the Rust test) and OURS (our voxel
centroids: float32 xyz followed by uint8 rgb per voxel, little-endian), runs Open3D's
back-projection, crop and voxel downsampling, and prints one JSON line comparing the two voxel
sets: sizes, Hausdorff distance, and color differences between nearest neighbours.

usage: open3d_check.py FRAMES_DIR OURS
"""

import json
import sys

import numpy as np

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from bench_open3d import back_projected, load, o3d  # noqa: E402  (o3d import errors exit with a clear message)


def nearest(tree_pts, query):
    tree = o3d.geometry.KDTreeFlann(o3d.geometry.PointCloud(o3d.utility.Vector3dVector(tree_pts)))
    idx = np.empty(len(query), dtype=np.int64)
    dist = np.empty(len(query))
    for i, p in enumerate(query):
        _, j, d2 = tree.search_knn_vector_3d(p, 1)
        idx[i], dist[i] = j[0], np.sqrt(d2[0])
    return idx, dist


def main():
    frames_dir, ours_path = sys.argv[1], sys.argv[2]
    cfg, cams = load(frames_dir)
    raw = np.fromfile(ours_path, dtype=np.uint8)
    n = len(raw) // 15
    ours = raw[: n * 12].view("<f4").reshape(n, 3).astype(np.float64)
    ours_rgb = raw[n * 12 :].reshape(n, 3).astype(np.float64)
    cropped = back_projected(cfg, cams)
    down = cropped.voxel_down_sample(cfg["voxel_size_m"])
    theirs = np.asarray(down.points)
    theirs_rgb = np.asarray(down.colors) * 255.0
    i_to_theirs, d_to_theirs = nearest(theirs, ours)
    _, d_to_ours = nearest(ours, theirs)
    # Each of our voxel centroids sits within a voxel of Open3D's raw cropped points too.
    _, d_to_raw = nearest(np.asarray(cropped.points), ours)
    color_diff = np.abs(ours_rgb - theirs_rgb[i_to_theirs]).max(1)
    print(json.dumps({
        "raw_points_in_box": len(cropped.points),
        "open3d_voxels": len(theirs),
        "our_voxels": n,
        "hausdorff_m": float(max(d_to_theirs.max(), d_to_ours.max())),
        "max_to_raw_m": float(d_to_raw.max()),
        "color_diff_median": float(np.median(color_diff)),
        "color_diff_p90": float(np.percentile(color_diff, 90)),
    }))


if __name__ == "__main__":
    main()
