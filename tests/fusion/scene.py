"""A known scene for the fusion node tests, rendered with numpy: a painted box on the floor in
front of a wall, seen by three pinhole cameras (REP-103 optical frames) from known poses.
Every surface is an axis-aligned rectangle, so depth is exact and distances are easy."""
import numpy as np

# (axis, coordinate, bounds of the two other axes in increasing axis order, rgb)
RECTS = [
    (2, 0.30, (0.45, 0.75), (-0.20, 0.20), (220, 30, 30)),    # box top
    (0, 0.45, (-0.20, 0.20), (0.0, 0.30), (230, 200, 20)),    # box -x face
    (0, 0.75, (-0.20, 0.20), (0.0, 0.30), (240, 120, 0)),     # box +x face
    (1, -0.20, (0.45, 0.75), (0.0, 0.30), (30, 200, 60)),     # box -y face
    (1, 0.20, (0.45, 0.75), (0.0, 0.30), (20, 180, 200)),     # box +y face
    (0, 1.10, (-0.80, 0.80), (0.0, 1.20), (40, 60, 220)),     # wall
    (2, 0.0, (-0.20, 1.10), (-0.80, 0.80), (128, 128, 128)),  # floor (cropped by the node)
]

CAMERAS = {  # name: (eye, target, up hint), in panda_link0
    "top": ((0.60, 0.0, 1.30), (0.60, 0.0, 0.0), (1.0, 0.0, 0.0)),
    "left": ((0.20, 0.85, 0.60), (0.65, 0.0, 0.15), (0.0, 0.0, 1.0)),
    "right": ((0.20, -0.85, 0.60), (0.65, 0.0, 0.15), (0.0, 0.0, 1.0)),
}


def others(axis):
    return [a for a in range(3) if a != axis]


def look_at(eye, target, up):
    """base_R_optical (z forward, x right, y down) and the eye."""
    eye, target, up = (np.asarray(v, float) for v in (eye, target, up))
    z = target - eye
    z /= np.linalg.norm(z)
    x = np.cross(z, up)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return np.stack([x, y, z], axis=1), eye


def quat_xyzw(R):
    """Unit quaternion of a rotation matrix (Shepperd's method)."""
    t = np.trace(R)
    if t > 0:
        s = 2.0 * np.sqrt(t + 1.0)
        q = [(R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s, 0.25 * s]
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + R[i, i] - R[j, j] - R[k, k])
        q = [0.0] * 4
        q[i] = 0.25 * s
        q[j] = (R[j, i] + R[i, j]) / s
        q[k] = (R[k, i] + R[i, k]) / s
        q[3] = (R[k, j] - R[j, k]) / s
    q = np.asarray(q)
    return q / np.linalg.norm(q)


class Camera:
    def __init__(self, name, width=320, height=240, f=280.0):
        self.name = name
        self.width, self.height = width, height
        self.K = [f, 0.0, (width - 1) / 2, 0.0, f, (height - 1) / 2, 0.0, 0.0, 1.0]
        self.R, self.eye = look_at(*CAMERAS[name])
        self.frame = f"camera_{name}_color_optical_frame"

    def pose7(self, shift=(0.0, 0.0, 0.0)):
        """x y z qx qy qz qw of panda_link0_T_optical."""
        return [float(v) for v in (*(self.eye + np.asarray(shift)), *quat_xyzw(self.R))]

    def render(self, max_depth_m=3.0):
        """Depth along the optical axis in metres (0: no return) and rgb8."""
        fx, _, cx, _, fy, cy = self.K[:6]
        u, v = np.meshgrid(np.arange(self.width), np.arange(self.height))
        rays = np.stack([(u - cx) / fx, (v - cy) / fy, np.ones_like(u, float)], axis=-1) @ self.R.T
        best = np.full(u.shape, np.inf)
        rgb = np.zeros((*u.shape, 3), np.uint8)
        for axis, c, b1, b2, color in RECTS:
            with np.errstate(divide="ignore", invalid="ignore"):
                t = (c - self.eye[axis]) / rays[..., axis]
            p = self.eye + t[..., None] * rays
            a1, a2 = others(axis)
            hit = ((t > 0) & (t < best) & (p[..., a1] >= b1[0]) & (p[..., a1] <= b1[1])
                   & (p[..., a2] >= b2[0]) & (p[..., a2] <= b2[1]))
            best[hit] = t[hit]
            rgb[hit] = color
        # A ray in the optical frame has z = 1, so t is the depth along the optical axis.
        depth = np.where(np.isfinite(best) & (best <= max_depth_m), best, 0.0).astype(np.float32)
        return depth, rgb


def rect_distance(points, rect):
    axis, c, b1, b2, _ = rect
    a1, a2 = others(axis)
    d = np.zeros((len(points), 3))
    d[:, axis] = points[:, axis] - c
    d[:, a1] = points[:, a1] - np.clip(points[:, a1], *b1)
    d[:, a2] = points[:, a2] - np.clip(points[:, a2], *b2)
    return np.linalg.norm(d, axis=1)


def surface_distances(points):
    """(N, len(RECTS)) distances from each point to each surface rectangle."""
    return np.stack([rect_distance(points, r) for r in RECTS], axis=1)


def decode_cloud(msg):
    """xyz (N,3) float and rgb (N,3) uint8 from a PointCloud2 with x,y,z,rgb float32 fields."""
    raw = np.frombuffer(bytes(msg.data), dtype=np.uint8).reshape(-1, msg.point_step)
    xyz = raw[:, :12].copy().view(np.float32).reshape(-1, 3).astype(float)
    packed = raw[:, 12:16].copy().view(np.uint32).reshape(-1)
    rgb = np.stack([(packed >> 16) & 255, (packed >> 8) & 255, packed & 255], axis=1).astype(np.uint8)
    return xyz, rgb
