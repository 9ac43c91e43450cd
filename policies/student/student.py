"""The point-cloud student: a small PointNet trained by behavior cloning in numpy.

PyTorch from PyPI pulls several GB of CUDA libraries (too large for CI), so the network is
written out by hand: forward, backward, Adam, and the ONNX export with the `onnx` helper API.
The exported graph is what `torch.onnx.export` writes for the equivalent module (opset 17,
Conv1d with kernel 1 for the shared per-point MLP, ReduceMax over points, Concat, Gemm head)::

    points (B, P, 6) -> Transpose -> Conv 6->C1, ReLU -> Conv C1->C2, ReLU -> Conv C2->C3
                     -> max over points -> concat [feature (C3), state (S)]
                     -> Gemm H1, ReLU -> Gemm H2, ReLU -> Gemm 7 = action

Input and output normalisation (per-channel mean / standard deviation of the training set) is
folded into the first and last layers at export, so the runner feeds the raw tensors the
manifest describes and reads the raw action.
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass, field

import numpy as np

# What the collector records per step: the expert's target as a delta from the TCP.
LABEL = ["dx", "dy", "dz", "rx", "ry", "rz", "gripper_width_m"]
OUT_DIM = len(LABEL)
# What an `absolute` network outputs: the target in the indicator-centred frame, its rotation as
# the first two columns of the matrix (6-D, continuous), and the width.
ABS_LABEL = ["x", "y", "z", "r00", "r10", "r20", "r01", "r11", "r21", "gripper_width_m"]
GRIPPER_OPEN_M = 0.08


@dataclass
class Arch:
    points: int = 512
    state: int = 24
    conv: tuple = (32, 64, 128)
    head: tuple = (256, 128)
    # "delta": a step from the current TCP (axis-angle); "absolute": the target itself. Absolute
    # targets do not integrate a bias step after step, so small errors do not compound into drift.
    pose: str = "delta"

    @property
    def out(self) -> int:
        return len(ABS_LABEL) if self.pose == "absolute" else OUT_DIM


@dataclass
class Norm:
    pts_mu: np.ndarray
    pts_sd: np.ndarray
    st_mu: np.ndarray
    st_sd: np.ndarray
    y_mu: np.ndarray
    y_sd: np.ndarray

    @staticmethod
    def fit(pts, st, y):
        def ms(a, axes):
            mu = a.mean(axis=axes, dtype=np.float64)
            sd = a.std(axis=axes, dtype=np.float64)
            return mu.astype(np.float32), np.maximum(sd, 1e-3).astype(np.float32)
        sub = pts[:: max(1, len(pts) // 2000)]
        pm, ps = ms(sub.astype(np.float32), (0, 1))
        sm, ss = ms(st, 0)
        ym, ys = ms(y, 0)
        return Norm(pm, ps, sm, ss, ym, ys)


def init_params(arch: Arch, rng: np.random.Generator) -> dict:
    """He-initialised weights, stored as (in, out) matrices."""
    p = {}
    dims = [6, *arch.conv]
    for i in range(len(dims) - 1):
        p[f"c{i}.w"] = (rng.standard_normal((dims[i], dims[i + 1])) * np.sqrt(2.0 / dims[i])).astype(np.float32)
        p[f"c{i}.b"] = np.zeros(dims[i + 1], np.float32)
    hd = [arch.conv[-1] + arch.state, *arch.head, arch.out]
    for i in range(len(hd) - 1):
        scale = np.sqrt(2.0 / hd[i]) if i < len(hd) - 2 else 0.1 / np.sqrt(hd[i])
        p[f"h{i}.w"] = (rng.standard_normal((hd[i], hd[i + 1])) * scale).astype(np.float32)
        p[f"h{i}.b"] = np.zeros(hd[i + 1], np.float32)
    return p


def forward(p: dict, arch: Arch, pts: np.ndarray, st: np.ndarray, keep: bool = False):
    """pts (B, P, 6) and st (B, S) already normalised; returns y (B, 7) [and the cache]."""
    b, n, _ = pts.shape
    x = pts.reshape(b * n, 6)
    nc = len(arch.conv)
    acts = [x]
    for i in range(nc):
        x = x @ p[f"c{i}.w"] + p[f"c{i}.b"]
        if i < nc - 1:
            x = np.maximum(x, 0.0)
        acts.append(x)
    f3 = x.reshape(b, n, -1)
    arg = f3.argmax(axis=1)  # (B, C3)
    feat = np.take_along_axis(f3, arg[:, None, :], axis=1)[:, 0, :]
    z = np.concatenate([feat, st], axis=1)
    hs = [z]
    nh = len(arch.head) + 1
    for i in range(nh):
        z = z @ p[f"h{i}.w"] + p[f"h{i}.b"]
        if i < nh - 1:
            z = np.maximum(z, 0.0)
        hs.append(z)
    if keep:
        return z, (acts, arg, hs, (b, n))
    return z


def _xt_d(x: np.ndarray, d: np.ndarray) -> np.ndarray:
    """x.T @ d for a weight gradient. OpenBLAS is an order of magnitude slower on x.T @ d with a
    long inner dimension and few columns than on the same product computed as (d.T @ x).T."""
    if x.shape[1] <= d.shape[1]:
        return np.ascontiguousarray((d.T @ x).T)
    return x.T @ d


def backward(p: dict, arch: Arch, cache, dy: np.ndarray) -> dict:
    acts, arg, hs, (b, n) = cache
    g = {}
    nh = len(arch.head) + 1
    d = dy
    for i in reversed(range(nh)):
        g[f"h{i}.w"] = _xt_d(hs[i], d)
        g[f"h{i}.b"] = d.sum(axis=0)
        d = d @ p[f"h{i}.w"].T
        if i > 0:
            d = d * (hs[i] > 0)
    c3 = arch.conv[-1]
    dfeat = d[:, :c3]
    df3 = np.zeros((b, n, c3), np.float32)
    np.put_along_axis(df3, arg[:, None, :], dfeat[:, None, :], axis=1)
    d = df3.reshape(b * n, c3)
    nc = len(arch.conv)
    for i in reversed(range(nc)):
        g[f"c{i}.w"] = _xt_d(acts[i], d)
        g[f"c{i}.b"] = d.sum(axis=0)
        if i > 0:
            d = (d @ p[f"c{i}.w"].T) * (acts[i] > 0)
    return g


class Adam:
    def __init__(self, params: dict, lr: float, wd: float = 0.0):
        self.lr, self.wd, self.t = lr, wd, 0
        self.m = {k: np.zeros_like(v) for k, v in params.items()}
        self.v = {k: np.zeros_like(v) for k, v in params.items()}

    def step(self, params: dict, grads: dict, lr: float | None = None):
        self.t += 1
        lr = self.lr if lr is None else lr
        b1, b2 = 0.9, 0.999
        for k, gk in grads.items():
            if self.wd and k.endswith(".w"):
                gk = gk + self.wd * params[k]
            self.m[k] = b1 * self.m[k] + (1 - b1) * gk
            self.v[k] = b2 * self.v[k] + (1 - b2) * gk * gk
            mh = self.m[k] / (1 - b1 ** self.t)
            vh = self.v[k] / (1 - b2 ** self.t)
            params[k] -= (lr * mh / (np.sqrt(vh) + 1e-8)).astype(np.float32)


def normalise(norm: Norm, pts, st):
    return ((pts - norm.pts_mu) / norm.pts_sd).astype(np.float32), ((st - norm.st_mu) / norm.st_sd).astype(np.float32)


def folded(p: dict, arch: Arch, norm: Norm) -> dict:
    """Weights with normalisation folded in, for raw inputs and raw outputs."""
    q = {k: v.astype(np.float64) for k, v in p.items()}
    w0 = q["c0.w"] / norm.pts_sd[:, None]
    q["c0.b"] = q["c0.b"] - (norm.pts_mu / norm.pts_sd) @ q["c0.w"]
    q["c0.w"] = w0
    c3 = arch.conv[-1]
    wh = q["h0.w"].copy()
    ws = wh[c3:] / norm.st_sd[:, None]
    q["h0.b"] = q["h0.b"] - (norm.st_mu / norm.st_sd) @ wh[c3:]
    wh[c3:] = ws
    q["h0.w"] = wh
    last = len(arch.head)
    q[f"h{last}.w"] = q[f"h{last}.w"] * norm.y_sd[None, :]
    q[f"h{last}.b"] = q[f"h{last}.b"] * norm.y_sd + norm.y_mu
    return {k: v.astype(np.float32) for k, v in q.items()}


def predict_raw(p: dict, arch: Arch, norm: Norm, pts, st, batch: int = 256, gripper_binary: bool = True):
    """What the exported model outputs (for checks against onnxruntime)."""
    out = []
    for i in range(0, len(pts), batch):
        a, s = normalise(norm, pts[i:i + batch].astype(np.float32), st[i:i + batch])
        out.append(forward(p, arch, a, s) * norm.y_sd + norm.y_mu)
    y = np.concatenate(out) if out else np.zeros((0, arch.out), np.float32)
    if gripper_binary:
        y[:, -1] = np.where(y[:, -1] > GRIPPER_OPEN_M / 2, GRIPPER_OPEN_M, 0.0)
    return y


def export_onnx(p: dict, arch: Arch, norm: Norm, path: str, doc: str = "", gripper_binary: bool = True):
    """Writes the folded network as `torch.onnx.export` would (names, opset 17, dynamic batch)."""
    import onnx
    from onnx import TensorProto, helper, numpy_helper

    q = folded(p, arch, norm)
    inits, nodes = [], []

    def init(name, arr):
        inits.append(numpy_helper.from_array(np.ascontiguousarray(arr, dtype=np.float32), name))
        return name

    nodes.append(helper.make_node("Transpose", ["points"], ["/Transpose_output_0"], name="/Transpose", perm=[0, 2, 1]))
    x = "/Transpose_output_0"
    nc = len(arch.conv)
    for i in range(nc):
        idx = 2 * i
        w = init(f"backbone.{idx}.weight", q[f"c{i}.w"].T[:, :, None])
        b = init(f"backbone.{idx}.bias", q[f"c{i}.b"])
        out = f"/backbone/backbone.{idx}/Conv_output_0"
        nodes.append(helper.make_node("Conv", [x, w, b], [out], name=f"/backbone/backbone.{idx}/Conv",
                                      dilations=[1], group=1, kernel_shape=[1], pads=[0, 0], strides=[1]))
        x = out
        if i < nc - 1:
            out = f"/backbone/backbone.{idx + 1}/Relu_output_0"
            nodes.append(helper.make_node("Relu", [x], [out], name=f"/backbone/backbone.{idx + 1}/Relu"))
            x = out
    nodes.append(helper.make_node("ReduceMax", [x], ["/ReduceMax_output_0"], name="/ReduceMax", axes=[2], keepdims=0))
    nodes.append(helper.make_node("Concat", ["/ReduceMax_output_0", "state"], ["/Concat_output_0"], name="/Concat", axis=1))
    x = "/Concat_output_0"
    nh = len(arch.head) + 1
    for i in range(nh):
        idx = 2 * i
        w = init(f"head.{idx}.weight", q[f"h{i}.w"].T)
        b = init(f"head.{idx}.bias", q[f"h{i}.b"])
        last = i == nh - 1
        out = ("action" if not gripper_binary else "/head/raw") if last else f"/head/head.{idx}/Gemm_output_0"
        nodes.append(helper.make_node("Gemm", [x, w, b], [out], name=f"/head/head.{idx}/Gemm",
                                      alpha=1.0, beta=1.0, transB=1))
        x = out
        if not last:
            out = f"/head/head.{idx + 1}/Relu_output_0"
            nodes.append(helper.make_node("Relu", [x], [out], name=f"/head/head.{idx + 1}/Relu"))
            x = out

    if gripper_binary:
        # The expert commands open or closed; a regressed width in between half-closes the hand
        # on the way, so the width head becomes a step at mid-range.
        inits.append(numpy_helper.from_array(np.array([0], np.int64), "/gripper/start"))
        inits.append(numpy_helper.from_array(np.array([arch.out - 1], np.int64), "/gripper/split"))
        inits.append(numpy_helper.from_array(np.array([arch.out], np.int64), "/gripper/end"))
        inits.append(numpy_helper.from_array(np.array([1], np.int64), "/gripper/axis"))
        init("/gripper/threshold", np.array(GRIPPER_OPEN_M / 2, np.float32))
        init("/gripper/open", np.array(GRIPPER_OPEN_M, np.float32))
        init("/gripper/closed", np.array(0.0, np.float32))
        nodes += [
            helper.make_node("Slice", ["/head/raw", "/gripper/start", "/gripper/split", "/gripper/axis"], ["/gripper/pose"], name="/gripper/SlicePose"),
            helper.make_node("Slice", ["/head/raw", "/gripper/split", "/gripper/end", "/gripper/axis"], ["/gripper/width"], name="/gripper/SliceWidth"),
            helper.make_node("Greater", ["/gripper/width", "/gripper/threshold"], ["/gripper/is_open"], name="/gripper/Greater"),
            helper.make_node("Where", ["/gripper/is_open", "/gripper/open", "/gripper/closed"], ["/gripper/step"], name="/gripper/Where"),
            helper.make_node("Concat", ["/gripper/pose", "/gripper/step"], ["action"], name="/gripper/Concat", axis=1),
        ]

    def io(name, *dims):
        return helper.make_tensor_value_info(name, TensorProto.FLOAT, ["batch_size", *dims])

    graph = helper.make_graph(nodes, "main_graph",
                              [io("points", arch.points, 6), io("state", arch.state)],
                              [io("action", arch.out)], inits)
    model = helper.make_model(graph, producer_name="pytorch", producer_version="2.5.1",
                              opset_imports=[helper.make_opsetid("", 17)], doc_string=doc)
    model.ir_version = 8
    onnx.checker.check_model(model)
    onnx.save(model, path)


OUTPUT_SECTION = {
    "delta": """# Delta from the current TCP: position (m), rotation (axis-angle, applied on the left), width (m).
[output]
pose = "delta"
rotation = "axis_angle"
""",
    "absolute": """# The TCP target: position (m) in the observation frame (centred on the indicator), rotation in
# panda_link0 as the first two matrix columns (6-D), width (m).
[output]
pose = "absolute"
rotation = "rot6d"
""",
}


def manifest_toml(arch: Arch, rate_hz: float, description: str, camera: tuple = (320, 240),
                  crop_radius_m: float = 0.0) -> str:
    if crop_radius_m > 0:
        which = (f"the points within {crop_radius_m:g} m of the indicator (crop_radius_m),\n# resampled "
                 f"to {arch.points} evenly along the fusion core's farthest-point order")
        crop = f", crop_radius_m = {crop_radius_m:g}"
    else:
        which = f"every {4096 // arch.points}th point (the fusion core's farthest-point order)"
        crop = ""
    return f'''# The point-cloud student (policies/student/pipeline.py): a PointNet trained by behavior
# cloning + DAgger on the scripted expert's labels in the twin core.
name = "student"
description = "{description}"
control_rate_hz = {rate_hz}
max_input_age_s = 0.2

[observation]
frame = "panda_link0"
# Positions are centred on the point indicator (the target handle), fixed for the episode.
origin = "indicator"
position_scale = 1.0

[policy]
kind = "onnx"
model = "policy.onnx"

[[policy.inputs]]
name = "points"
dtype = "f32"
shape = [1, {arch.points}, 6]
# Of the fused 4096-point cloud, {which}.
# The collector fuses without the self-filter, so the arm and hand stay in the cloud, and renders
# the cameras at {camera[0]}x{camera[1]} (camera_px: demo and eval render at it).
source = {{ kind = "points", count = {arch.points}, channels = ["x", "y", "z", "r", "g", "b"], layout = "points_channels", resample = "stride", robot = "kept", camera_px = [{camera[0]}, {camera[1]}]{crop} }}

[[policy.inputs]]
name = "state"
dtype = "f32"
shape = [1, {arch.state}]
source = {{ kind = "state", fields = ["joint_pos_norm", "joint_vel", "tcp_pos", "tcp_rot6d", "gripper_width"] }}

[policy.output]
name = "action"
dtype = "f32"
shape = [1, {arch.out}]

{OUTPUT_SECTION[arch.pose]}gripper = "width"

[output.clip]
position_min_m = [0.1, -0.6, 0.0]
position_max_m = [1.0, 0.6, 1.0]
max_step_m = 0.1
max_step_rad = 0.5
gripper_min_m = 0.0
gripper_max_m = 0.08
'''


def save_checkpoint(path: str, p: dict, arch: Arch, norm: Norm):
    np.savez(path, **{f"p/{k}": v for k, v in p.items()}, **{f"n/{k}": getattr(norm, k) for k in norm.__dataclass_fields__},
             arch=json.dumps({"points": arch.points, "state": arch.state, "conv": list(arch.conv), "head": list(arch.head),
                              "pose": arch.pose}))


def load_checkpoint(path: str):
    z = np.load(path)
    a = json.loads(str(z["arch"]))
    arch = Arch(a["points"], a["state"], tuple(a["conv"]), tuple(a["head"]), a.get("pose", "delta"))
    p = {k[2:]: z[k] for k in z.files if k.startswith("p/")}
    norm = Norm(**{k[2:]: z[k] for k in z.files if k.startswith("n/")})
    return p, arch, norm
