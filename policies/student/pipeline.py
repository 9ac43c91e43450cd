"""Reproducible student pipeline: expert demos -> behavior cloning -> DAgger -> ONNX -> package.

    .venv/bin/python policies/student/pipeline.py            # full run, writes policies/student/
    .venv/bin/python policies/student/pipeline.py --smoke --out /tmp/student   # minutes (CI)

Every stage runs the Rust collector (`twinloop collect`) in the twin core:
three cameras rendered and fused by the fusion core into the 4096-point cloud, inputs built by
`PolicyRunner::build_inputs` of the student package, labels from the scripted expert
(`policies/expert`) in the same state. Round 0 acts with the expert and keeps only successful
episodes; each DAgger round acts with the current student (through tract) and keeps every
labelled state. Training is the numpy PointNet in `student.py`. The final package is checked
against onnxruntime and tract, evaluated per split, and described in MODEL_CARD.md.
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass, asdict

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
import student as S  # noqa: E402


@dataclass
class Config:
    task: str = "open_drawer"
    expert_episodes: int = 300
    dagger_rounds: int = 3
    dagger_episodes: int = 30
    bc_epochs: int = 60
    dagger_epochs: int = 15
    eval_episodes: int = 100
    duration_s: float = 20.0
    eval_duration_s: float = 20.0
    camera: tuple = (320, 240)
    points: int = 256
    rate_hz: float = 10.0
    batch: int = 64
    lr: float = 1e-3
    jobs: int = 2
    seed: int = 0
    max_rows: int = 60000
    # State fields the network must not read (their first-layer weights are held at zero, so the
    # exported graph ignores them). Joint velocities would let behavior cloning copy the expert's
    # momentum ("copycat"): a student that reads them predicts a near-zero step at rest and never
    # starts.
    ignore_state: str = "joint_vel"
    # Output: "absolute" target in the indicator frame, or "delta" from the TCP (see student.Arch).
    pose: str = "absolute"
    # Labels: "goal" = the end pose of the expert's current phase (stand-off, grasp, end of the
    # pull), a waypoint that does not move with the TCP; "carrot" = the expert's moving target
    # one student period ahead. Carrot labels sit within millimetres of the TCP, so a network
    # that reads the TCP learns to copy it ("copycat"), and as deltas they integrate every bias
    # into drift. The goal is a target a student can act on directly: acting on the clipped goal
    # itself ("goal" demos) opens the drawers.
    label: str = "goal"
    # Round 0's actor: "goal" (the expert's goal, clipped as the student's output is: the
    # demonstrations visit the states a good student will) or "expert" (its own carrot at 30 Hz).
    demo_act: str = "goal"
    # The expert's finger direction preference (ExpertConfig::prefer_fingers_along, base frame),
    # "" for its default (less joint travel). The hand is symmetric, so either direction grasps,
    # but labels that pick one by the arm's history are a two-mode target that regression
    # averages into a rotation 180 degrees off half the time. "Fingers down" (the default here)
    # grasps best of the fixed directions.
    expert_fingers: str = "0,-0.3,-1"
    # Handle-shape augmentation: in this share of training samples every point within a radius
    # (uniform in [aug_handle_r_min, aug_handle_r_max] m) of the indicator is replaced by other
    # points of the same cloud. The grasp for open_drawer does not depend on the handle's shape
    # (the indicator gives its place; fingers close vertically on bars, knobs and plates alike),
    # but a network that keys on it extrapolates on unseen handles (heldout_inter's thin "line"
    # handles). Off by default: it shows no gain in a reduced run (docs/policies.md).
    aug_handle_p: float = 0.0
    aug_handle_r_min: float = 0.02
    aug_handle_r_max: float = 0.06
    # The network sees only the points within this radius (m) of the indicator (the manifest's
    # crop_radius_m; 0: the whole cloud). Of 4096 points spread over the scene, every 16th leaves
    # 1-3 on a handle, and the rest describe the cabinet around it: a door above the target
    # drawer (heldout_inter's door_over_drawer) is a scene the train split never shows. Within
    # 0.25 m of the indicator are the handle, the drawer front around it and the hand.
    crop_radius_m: float = 0.25
    # Sense-to-act latency (ms) of the DAgger rounds' student (`collect --latency-ms`): through the
    # nodes the loop acts 50-90 ms after its cameras, and a student trained on fresh observations
    # only meets the states it reaches with its own delay. 0: act on fresh observations.
    dagger_latency_ms: float = 60.0
    # Training episodes (demonstrations, DAgger rounds, selection) lift the cabinet on a plinth
    # by up to this much (the twin's height_jitter_m; evaluation keeps it on the floor). The
    # cropped student sees its handle's surroundings but not the floor, so the handle's height
    # reaches it only through the arm's state, where it extrapolates: two heldout_intra cabinets
    # have their handles 3 cm above every train drawer's.
    height_jitter_m: float = 0.06

    @staticmethod
    def smoke() -> "Config":
        return Config(expert_episodes=3, dagger_rounds=1, dagger_episodes=2, bc_epochs=1, dagger_epochs=1,
                      eval_episodes=2, duration_s=8.0, eval_duration_s=4.0, points=64, batch=32)


def log(msg: str):
    print(f"[{time.strftime('%H:%M:%S')}] {msg}", flush=True)


def target_dir() -> str:
    return os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))


def binaries(work: str, do_build: bool, cfg: "Config | None" = None) -> dict:
    """The collector and dump commands (`twinloop collect`, `twinloop dump-observation`), built
    now, and a snapshot of the expert package taken at the same moment, so the labels come from
    the manifest that matches the built expert code; `cfg.expert_fingers` is written into the
    snapshot's manifest."""
    if do_build:
        build()
    twinloop = os.path.join(target_dir(), "release", "twinloop")
    expert = os.path.join(work, "expert")
    shutil.copytree(os.path.join(ROOT, "policies", "expert"), expert)
    if cfg is not None and cfg.expert_fingers:
        u = ", ".join(str(float(x)) for x in cfg.expert_fingers.split(","))
        path = os.path.join(expert, "policy.toml")
        with open(path) as f:
            text = f.read()
        assert '\nkind = "expert"\n' in text, "policies/expert/policy.toml: no kind = \"expert\" line"
        with open(path, "w") as f:
            f.write(text.replace('\nkind = "expert"\n', f'\nkind = "expert"\nprefer_fingers_along = [{u}]\n', 1))
    logs = os.path.join(work, "logs")
    os.makedirs(logs, exist_ok=True)
    return {"collect": [twinloop, "collect"], "dump": [twinloop, "dump-observation"],
            "expert": expert, "logs": logs}


def build():
    # --workspace: the features unified over the whole workspace, as `cargo test --release
    # --workspace` builds them (another feature set rebuilds tract and friends: minutes).
    cmd = ["cargo", "build", "--release", "--workspace", "--bins"]
    log(" ".join(cmd))
    subprocess.run(cmd, cwd=ROOT, check=True)


def write_package(dirname: str, p, arch, norm, cfg: Config, description: str, doc: str = ""):
    os.makedirs(dirname, exist_ok=True)
    S.export_onnx(p, arch, norm, os.path.join(dirname, "policy.onnx"), doc)
    with open(os.path.join(dirname, "policy.toml"), "w") as f:
        f.write(S.manifest_toml(arch, cfg.rate_hz, description, cfg.camera, cfg.crop_radius_m))


def collect(bins, cfg: Config, package: str, act: str, split: str, episodes: int, seed0: int, out: str | None,
            duration_s: float, record_every: int, latency_ms: float = 0.0, lift_m: float = 0.0) -> list[dict]:
    """Runs `cfg.jobs` collectors in parallel over disjoint seeds; returns per-episode results."""
    return wait(start_collect(bins, cfg, package, act, split, episodes, seed0, out, duration_s, record_every,
                              latency_ms, lift_m))


def start_collect(bins, cfg: Config, package: str, act: str, split: str, episodes: int, seed0: int, out: str | None,
                  duration_s: float, record_every: int, latency_ms: float = 0.0, lift_m: float = 0.0):
    jobs = max(1, min(cfg.jobs, episodes))
    per = [episodes // jobs + (1 if j < episodes % jobs else 0) for j in range(jobs)]
    procs = []
    for j in range(jobs):
        if per[j] == 0:
            continue
        cmd = [*bins["collect"], "--student", package, "--act", act, "--split", split, "--task", cfg.task,
               "--episodes", str(per[j]), "--seed0", str(seed0 + 10000 * j), "--object0", str(7 * j),
               "--width", str(cfg.camera[0]), "--height", str(cfg.camera[1]),
               "--duration", str(duration_s), "--record-every", str(record_every), "--label", cfg.label]
        cmd += ["--expert", bins["expert"]]
        if latency_ms > 0:
            cmd += ["--latency-ms", str(latency_ms)]
        if lift_m > 0:
            cmd += ["--height-jitter-m", str(lift_m)]
        if out:
            cmd += ["--out", f"{out}/job{j}"]
        tag = f"{act}_{split}_{seed0}_job{j}"
        so = open(os.path.join(bins["logs"], tag + ".jsonl"), "w")
        se = open(os.path.join(bins["logs"], tag + ".err"), "w")
        procs.append((subprocess.Popen(cmd, cwd=ROOT, stdout=so, stderr=se, text=True), so, se))
    return procs


def wait(procs) -> list[dict]:
    results = []
    for j, (pr, so, se) in enumerate(procs):
        pr.wait()
        so.close()
        se.close()
        if pr.returncode != 0:
            with open(se.name) as f:
                raise RuntimeError(f"collector failed ({pr.returncode}): {f.read().strip()[-2000:]}")
        results += read_results(so.name, j)
    return results


def read_results(path: str, job: int = 0) -> list[dict]:
    out = []
    with open(path) as f:
        for line in f:
            if line.startswith("{"):
                r = json.loads(line)
                r["job"] = job
                out.append(r)
    return out


TCP_POS = slice(14, 17)  # state fields: joint_pos_norm (7), joint_vel (7), tcp_pos (3), ...
TCP_ROT6D = slice(17, 23)
STATE_FIELDS = {"joint_pos_norm": slice(0, 7), "joint_vel": slice(7, 14), "tcp_pos": slice(14, 17),
                "tcp_rot6d": slice(17, 23), "gripper_width": slice(23, 24)}


def state_mask(cfg: "Config", arch) -> np.ndarray:
    """1 for the state inputs the network reads, 0 for the ignored fields."""
    m = np.ones(arch.state, np.float32)
    for f in filter(None, (x.strip() for x in cfg.ignore_state.split(","))):
        m[STATE_FIELDS[f]] = 0.0
    return m


def apply_state_mask(p, arch, mask: np.ndarray, g=None):
    c3 = arch.conv[-1]
    for d in (p, g):
        if d is not None:
            d["h0.w"][c3:] *= mask[:, None]


def one_row_ahead(v: np.ndarray, ep: np.ndarray) -> np.ndarray:
    """Each row's values replaced by the next row's of the same episode (one student period
    later); an episode's last row keeps its own."""
    same = ep[1:] == ep[:-1]
    out = v.copy()
    out[:-1][same] = v[1:][same]
    return out


def relabel_one_step_ahead(rows: np.ndarray, arch) -> np.ndarray:
    """Position label = the expert's target one student step later, relative to the TCP now.

    The expert moves a carrot that the controller tracks within a few millimetres (the recorded
    label target - TCP is 2-3 mm while pulling at 9 cm/s), so as a delta command at the student's
    rate it would crawl. Rows of an episode are one student period apart, so the expert's target
    at the next row (its TCP + its label, in the indicator-centred frame) is where the student
    should send the TCP now. The last row of an episode keeps its own label."""
    npt = arch.points * 6
    st = rows[:, npt:npt + arch.state]
    lab = rows[:, npt + arch.state:npt + arch.state + S.OUT_DIM]
    ep = rows[:, -1]
    new = lab.copy()
    new[:, :3] = one_row_ahead(st[:, TCP_POS] + lab[:, :3], ep) - st[:, TCP_POS]
    out = rows.copy()
    out[:, npt + arch.state:npt + arch.state + S.OUT_DIM] = new
    return out


def clip_labels(y: np.ndarray, lim: np.ndarray) -> np.ndarray:
    """Pose labels bounded per component by `lim` (the demonstrations' 99th percentile of |label|).

    On states the student drifted into, the expert's target can be 10 cm away (the manifest's
    step clip): a valid correction, but squared errors that large outweigh every demonstration
    row. Clipping keeps the direction and bounds each row's weight; the gripper width is left as
    it is."""
    out = y.copy()
    out[:, :6] = np.clip(out[:, :6], -lim[:6], lim[:6])
    return out


def label_limits(y: np.ndarray) -> np.ndarray:
    return np.percentile(np.abs(y), 99, axis=0).astype(np.float32)


def rot6d_matrix(r6: np.ndarray) -> np.ndarray:
    """(N, 6) first two columns -> (N, 3, 3) rotation matrices (Gram-Schmidt, as the runner decodes)."""
    a = r6[:, :3] / np.linalg.norm(r6[:, :3], axis=1, keepdims=True)
    b = r6[:, 3:] - a * (a * r6[:, 3:]).sum(1, keepdims=True)
    b /= np.linalg.norm(b, axis=1, keepdims=True)
    return np.stack([a, b, np.cross(a, b)], axis=2)


def axis_angle_matrix(v: np.ndarray) -> np.ndarray:
    """(N, 3) scaled axes -> (N, 3, 3) (Rodrigues)."""
    th = np.linalg.norm(v, axis=1)
    k = v / np.maximum(th, 1e-12)[:, None]
    kx = np.zeros((len(v), 3, 3))
    kx[:, 0, 1], kx[:, 0, 2], kx[:, 1, 2] = -k[:, 2], k[:, 1], -k[:, 0]
    kx -= kx.transpose(0, 2, 1)
    s, c = np.sin(th)[:, None, None], np.cos(th)[:, None, None]
    return np.eye(3)[None] + s * kx + (1 - c) * (kx @ kx)


def absolute_labels(rows: np.ndarray, arch, ahead: bool = True) -> np.ndarray:
    """The recorded delta labels as absolute targets: position in the observation frame (the
    state's TCP position + the delta), rotation (delta applied on the left of the state's TCP
    rotation) as 6-D, width; each row's target replaced by the next row's (one student period
    ahead, as `relabel_one_step_ahead` does for deltas)."""
    npt = arch.points * 6
    st = rows[:, npt:npt + arch.state].astype(np.float64)
    lab = rows[:, npt + arch.state:npt + arch.state + S.OUT_DIM].astype(np.float64)
    ep = rows[:, -1]
    rot = axis_angle_matrix(lab[:, 3:6]) @ rot6d_matrix(st[:, TCP_ROT6D])
    y = np.concatenate([st[:, TCP_POS] + lab[:, :3], rot[:, :, 0], rot[:, :, 1], lab[:, 6:7]], axis=1)
    if ahead:
        y[:, :9] = one_row_ahead(y[:, :9], ep)
    return y.astype(np.float32)


def load_rows(out: str, arch, only_success: bool, label: str = "carrot"):
    """Returns points (float16), state, label arrays from every job of one collection."""
    pts, st, y = [], [], []
    for job in sorted(os.listdir(out)):
        d = os.path.join(out, job)
        meta_path = os.path.join(d, "meta.json")
        if not os.path.exists(meta_path):
            continue
        with open(meta_path) as f:
            meta = json.load(f)
        rl = meta["row_len"]
        rows = np.fromfile(os.path.join(d, "steps.f32"), dtype=np.float32)
        if rows.size == 0:
            continue
        rows = rows.reshape(-1, rl)
        ep = rows[:, -1].astype(np.int64)
        ok = {e["episode"] for e in meta["episodes"] if e["success"]}
        keep = np.isin(ep, list(ok)) if only_success else np.ones(len(rows), bool)
        rows = rows[keep]
        npt = arch.points * 6
        if arch.pose == "absolute":
            y.append(absolute_labels(rows, arch, ahead=label == "carrot"))
        else:
            rows = relabel_one_step_ahead(rows, arch)
            y.append(rows[:, npt + arch.state:npt + arch.state + S.OUT_DIM].copy())
        pts.append(rows[:, :npt].reshape(-1, arch.points, 6).astype(np.float16))
        st.append(rows[:, npt:npt + arch.state].copy())
    if not pts:
        return (np.zeros((0, arch.points, 6), np.float16), np.zeros((0, arch.state), np.float32),
                np.zeros((0, arch.out), np.float32))
    return np.concatenate(pts), np.concatenate(st), np.concatenate(y)


def drop_near_origin(pts: np.ndarray, rng, p: float, r_min: float, r_max: float) -> np.ndarray:
    """(B, N, 6) clouds centred on the indicator: in a share `p` of them, the points within a
    random radius of the origin are replaced by random other points of the same cloud (max
    pooling ignores duplicates, so this is the cloud without the handle)."""
    out = pts.copy()
    for b in np.flatnonzero(rng.random(len(pts)) < p):
        r = rng.uniform(r_min, r_max)
        near = np.linalg.norm(out[b, :, :3], axis=1) < r
        keep = np.flatnonzero(~near)
        if near.any() and len(keep):
            out[b, near] = out[b, rng.choice(keep, int(near.sum()))]
    return out


def train(p, arch, norm, data, epochs: int, cfg: Config, rng) -> dict:
    pts, st, y = data
    n = len(pts)
    if n == 0 or epochs == 0:
        return {"samples": n, "steps": 0, "loss": None}
    opt = S.Adam(p, cfg.lr)
    mask = state_mask(cfg, arch)
    apply_state_mask(p, arch, mask)
    steps_per_epoch = max(1, n // cfg.batch)
    total = epochs * steps_per_epoch
    yn = ((y - norm.y_mu) / norm.y_sd).astype(np.float32)
    k, losses = 0, []
    for ep in range(epochs):
        order = rng.permutation(n)
        run = []
        for b in range(steps_per_epoch):
            idx = np.sort(order[b * cfg.batch:(b + 1) * cfg.batch])
            raw = pts[idx].astype(np.float32)
            if cfg.aug_handle_p > 0:
                raw = drop_near_origin(raw, rng, cfg.aug_handle_p, cfg.aug_handle_r_min, cfg.aug_handle_r_max)
            a, s = S.normalise(norm, raw, st[idx])
            # Point jitter (1 mm) and random point order: the net must not key on either.
            a = a + (rng.standard_normal(a.shape).astype(np.float32) * (0.001 / norm.pts_sd))
            out, cache = S.forward(p, arch, a, s, keep=True)
            err = out - yn[idx]
            run.append(float((err ** 2).mean()))
            lr = cfg.lr * (0.1 + 0.9 * 0.5 * (1 + np.cos(np.pi * k / total)))
            g = S.backward(p, arch, cache, 2.0 * err / err.size)
            apply_state_mask(p, arch, mask, g)
            opt.step(p, g, lr)
            k += 1
        losses.append(float(np.mean(run)))
        log(f"  epoch {ep + 1}/{epochs}: loss {losses[-1]:.4f} ({n} samples)")
    return {"samples": n, "steps": k, "loss": losses}


def summarise(results: list[dict]) -> dict:
    fam = {}
    for r in results:
        f = object_family(r["split"], r["object_id"])
        a = fam.setdefault(f, [0, 0])
        a[0] += r["success"]
        a[1] += 1
    n = len(results)
    k = sum(r["success"] for r in results)
    lo, hi = wilson(k, n)
    return {"episodes": n, "successes": k, "rate": k / max(1, n), "ci95": [lo, hi],
            "per_family": {f: {"successes": a[0], "episodes": a[1]} for f, a in sorted(fam.items())}}


def wilson(k: int, n: int, z: float = 1.96):
    if n == 0:
        return (0.0, 0.0)
    ph = k / n
    d = 1 + z * z / n
    c = (ph + z * z / (2 * n)) / d
    h = z * np.sqrt(ph * (1 - ph) / n + z * z / (4 * n * n)) / d
    return (float(max(0.0, c - h)), float(min(1.0, c + h)))


def object_family(split: str, object_id: str) -> str:
    try:
        with open(os.path.join(ROOT, "assets", "objects", split, f"{object_id}.json")) as f:
            return json.load(f)["family"]
    except (OSError, KeyError, ValueError):
        return "unknown"


def check_runtimes(bins, package: str, p, arch, norm, data) -> dict:
    """onnxruntime vs numpy on recorded tensors; tract (`twinloop dump-observation`) vs onnxruntime."""
    import onnxruntime as ort

    opts = ort.SessionOptions()
    opts.intra_op_num_threads = 1
    sess = ort.InferenceSession(os.path.join(package, "policy.onnx"), opts, providers=["CPUExecutionProvider"])
    pts, st, _ = data
    m = min(64, len(pts))
    res = {}
    if m:
        ref = S.predict_raw(p, arch, norm, pts[:m].astype(np.float32), st[:m])
        got = np.concatenate([sess.run(None, {"points": pts[i:i + 1].astype(np.float32), "state": st[i:i + 1]})[0]
                              for i in range(m)])
        res["numpy_vs_onnxruntime_max_abs"] = float(np.abs(ref - got).max())
    dump = os.path.join(package, "..", f".dump_{os.getpid()}.json")
    subprocess.run([*bins["dump"], package, dump, "3"], cwd=ROOT, check=True)
    with open(dump) as f:
        d = json.load(f)
    os.remove(dump)
    feeds = {i["name"]: np.asarray(i["data"], np.float32).reshape(i["shape"]) for i in d["inputs"]}
    ort_out = sess.run(None, feeds)[0].reshape(-1)
    tract = np.asarray(d["output"], np.float32)
    res["tract_vs_onnxruntime_max_abs"] = float(np.abs(ort_out - tract).max())
    res["output_scale"] = float(np.abs(ort_out).max())
    tol = 1e-4 * max(1.0, res["output_scale"])
    if res["tract_vs_onnxruntime_max_abs"] > tol or res.get("numpy_vs_onnxruntime_max_abs", 0.0) > 1e-3 * max(1.0, res["output_scale"]):
        raise RuntimeError(f"runtimes disagree: {res}")
    return res


LABEL_TEXT = {
    "goal": "the end pose and width of the expert's current phase (stand-off, grasp, end of the pull), a waypoint",
    "carrot": "the expert's moving target one student period ahead",
}
DEMO_TEXT = {
    "goal": "the expert's goal, clipped as the student's output is clipped, at the student's rate",
    "expert": "the expert's own moving target at 30 Hz",
}
OUTPUT_TEXT = {
    "delta": "TCP target as a delta from the current TCP (position in m, rotation axis-angle), gripper width",
    "absolute": "the TCP target itself (position in m relative to the indicator, rotation 6-D in panda_link0), gripper width",
}


def selection_text(sel) -> str:
    if not sel:
        return "Shipped: the policy after the last round."
    by = ", ".join(f"after {'BC' if k == '0' else f'round {k}'}: {v}/{sel['episodes']}"
                   for k, v in sel["train_successes_by_rounds_trained"].items())
    k = sel["selected_rounds_trained"]
    return (f"Shipped: the policy after {'BC (round 0)' if k == 0 else f'DAgger round {k}'}, the one that solved most "
            f"train episodes when it acted ({by}; held-out splits not used).")


def aug_text(cfg: Config) -> str:
    if getattr(cfg, "aug_handle_p", 0.0) <= 0:
        return ""
    return (f"\n- **Augmentation**: in {100 * cfg.aug_handle_p:.0f} % of training samples the points within "
            f"{100 * cfg.aug_handle_r_min:.0f}-{100 * cfg.aug_handle_r_max:.0f} cm of the indicator are replaced by "
            f"other points of the cloud (the handle's shape must not matter), besides 1 mm point jitter.")


def points_text(cfg: Config, points: int) -> str:
    r = cfg.crop_radius_m
    if r > 0:
        return (f"the points of the fused 4096-point cloud within {r:g} m of the indicator, resampled evenly to "
                f"{points}")
    return f"every {4096 // points}th of the fused 4096-point cloud"


def dagger_latency_text(cfg: Config) -> str:
    ms = cfg.dagger_latency_ms
    return f", deciding {ms:g} ms after its cameras as in the nodes" if ms > 0 else ""


def lift_text(cfg: Config) -> str:
    h = cfg.height_jitter_m
    if h <= 0:
        return ""
    return (f"\n- **Object height**: in every training episode the cabinet stands on a plinth {100 * h:g} cm high "
            f"at most (uniform from the episode seed; the twin's `height_jitter_m`). Evaluation keeps it on the floor.")


def model_card(cfg: Config, info: dict) -> str:
    ev = info["eval"]
    rows = "\n".join(
        f"| {s} | {e['successes']}/{e['episodes']} | {100 * e['rate']:.1f} % | {100 * e['ci95'][0]:.1f}-{100 * e['ci95'][1]:.1f} % | "
        + ", ".join(f"{f} {v['successes']}/{v['episodes']}" for f, v in e["per_family"].items()) + " |"
        for s, e in ev.items())
    rounds = "\n".join(
        f"| {r['name']} | {r['act']} | {r['episodes']} ({r['successes']} successful) | {r['rows_kept']} | {r['collect_s']:.0f} s | {r['train_s']:.0f} s |"
        for r in info["rounds"])
    a = info["arch"]
    return f"""# Model card: `student` (point-cloud policy for {cfg.task})

Made by `{info['command']}` ({info['machine']}).

## What it is

A PointNet-style network (shared per-point MLP {' -> '.join(map(str, [6, *a['conv']]))}, max-pool, head
{' -> '.join(map(str, [a['conv'][-1] + a['state'], *a['head'], 10 if a.get('pose') == 'absolute' else 7]))} with ReLU), {info['params']} parameters,
trained by behavior cloning on the scripted expert (`policies/expert`) and {cfg.dagger_rounds} DAgger
round(s) (the student acts through tract{dagger_latency_text(cfg)}, the expert labels the states it visits).

- **Inputs** (built by the runner from `policy.toml`): {a['points']} points ({points_text(cfg, a['points'])},
  xyz centred on the point indicator, rgb / 255) and the robot state (normalised joint positions, joint velocities, TCP position
  relative to the indicator, TCP rotation 6-D, gripper width). The indicator enters through the
  centring (`origin = "indicator"`). State fields the network ignores (first-layer weights held
  at zero in training, so the graph reads but does not use them): {cfg.ignore_state or "none"}.
- **Output**: {OUTPUT_TEXT[cfg.pose]}; clipped by the manifest (10 cm / 0.5 rad per step
  from the current TCP). Labels: {LABEL_TEXT[cfg.label]}. Control rate {cfg.rate_hz} Hz.
- **Round 0** acted with {DEMO_TEXT[cfg.demo_act]}.{aug_text(cfg)}{lift_text(cfg)}
- **Observation pipeline during training**: the twin's three cameras (PartManip rig around the
  indicator) rendered at {cfg.camera[0]}x{cfg.camera[1]} (the fused clouds stay close to 640x480's, see
  below), fused by `twinloop_fusion` with the fusion node's default config.

## Data and training

| round | acting | episodes | rows kept | collection | training |
|---|---|---|---|---|---|
{rounds}

{selection_text(info.get('selection'))}

Dataset: {info['rows_total']} labelled steps in total ({info['dataset_mb']:.0f} MB as recorded float32).
Training: numpy (hand-written backprop, Adam, cosine learning rate), {info['train_s']:.0f} s in total;
whole pipeline {info['total_s'] / 60:.1f} min wall. Final BC loss (normalised MSE): {info['final_loss']}.

## Success (closed loop in the twin core, {cfg.task}, seeds 0.., episodes up to {cfg.eval_duration_s:.0f} s)

| split | successes | rate | 95 % (Wilson) | per family |
|---|---|---|---|---|
{rows}

Evaluation command: `{info.get('eval_command', info['command'])}` (`collect --act student` episodes of the pipeline (twin core -> render -> fusion ->
runner (tract) -> controller core)), the episode loop of `twinloop_graph::core_loop`; object index
cycles through the split's objects with the task's part, placement seed = episode number
(training used seeds >= 100000). Targets: >= 85 % train, >= 80 % heldout_intra, >= 60 % heldout_inter.

## Checks

- onnxruntime vs the numpy network on recorded tensors: max abs diff {info['checks'].get('numpy_vs_onnxruntime_max_abs', float('nan')):.2e}
- tract (the runner, `twinloop dump-observation`) vs onnxruntime on the same tensors: max abs diff {info['checks']['tract_vs_onnxruntime_max_abs']:.2e}

## Limits

The expert it imitates is itself imperfect (demonstrations keep only its successful episodes);
the student never sees the privileged part state.
"""


def evaluate(bins, cfg: Config, out: str) -> dict:
    """All three splits at once (cfg.jobs collectors each); per-episode lines land in work/logs."""
    ev, running = {}, {}
    t0 = time.time()
    for split in ["train", "heldout_intra", "heldout_inter"]:
        log(f"eval {split}: {cfg.eval_episodes} episodes")
        running[split] = start_collect(bins, cfg, out, "student", split, cfg.eval_episodes, 0, None,
                                       cfg.eval_duration_s, 1)
    for split, procs in running.items():
        rs = wait(procs)
        ev[split] = summarise(rs)
        ev[split]["wall_s"] = time.time() - t0
        ev[split]["results"] = rs
        log(f"  {split}: {ev[split]['successes']}/{ev[split]['episodes']} ({100 * ev[split]['rate']:.1f} %)")
    return ev


def trained_config(info: dict) -> Config:
    """The config a package was trained with; a field its training.json lacks takes the value
    that turns its option off (what a package trained without the option did)."""
    before = {"crop_radius_m": 0.0, "dagger_latency_ms": 0.0, "height_jitter_m": 0.0}
    return Config(**{k: tuple(v) if isinstance(v, list) else v for k, v in {**before, **info["config"]}.items()})


def eval_only(cfg: Config, args, out: str):
    work = os.path.join(out, ".work", f"eval_{os.getpid()}")
    os.makedirs(os.path.dirname(work), exist_ok=True)
    with open(os.path.join(out, "training.json")) as f:
        info = json.load(f)
    trained = trained_config(info)
    bins = binaries(work, not args.no_build, trained)
    trained.eval_episodes, trained.eval_duration_s, trained.jobs = cfg.eval_episodes, cfg.eval_duration_s, cfg.jobs
    ev = evaluate(bins, trained, out)
    info["eval"] = {k: {kk: vv for kk, vv in v.items() if kk != "results"} for k, v in ev.items()}
    info["eval_command"] = "python policies/student/pipeline.py --eval-only" + "".join(f" --set {s}" for s in args.set)
    info["config"]["eval_episodes"] = cfg.eval_episodes
    with open(os.path.join(out, "MODEL_CARD.md"), "w") as f:
        f.write(model_card(trained, info))
    with open(os.path.join(out, "training.json"), "w") as f:
        json.dump({**info, "eval_episodes": {k: v["results"] for k, v in ev.items()}}, f, indent=1)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--smoke", action="store_true", help="tiny run of every stage (CI)")
    ap.add_argument("--out", default=HERE, help="package directory to write (default policies/student)")
    ap.add_argument("--work", default=None, help="scratch directory for datasets (default OUT/.work)")
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--no-build", action="store_true")
    ap.add_argument("--bc-checkpoint", default=None,
                    help="round-0 weights (ckpt0.npz of an earlier run on the same demos) instead of training them")
    ap.add_argument("--reuse-demos", default=None,
                    help="round-0 expert demonstrations recorded by an earlier run (its .work/r0) instead of collecting")
    ap.add_argument("--eval-only", action="store_true",
                    help="re-evaluate the package in OUT (episodes from --set eval_episodes=N) and rewrite its card")
    ap.add_argument("--card-only", action="store_true",
                    help="rewrite OUT/MODEL_CARD.md from OUT/training.json (no runs)")
    ap.add_argument("--set", action="append", default=[], help="override a Config field, e.g. --set expert_episodes=80")
    args = ap.parse_args()
    cfg = Config.smoke() if args.smoke else Config()
    for kv in args.set:
        k, v = kv.split("=", 1)
        cur = getattr(cfg, k)
        setattr(cfg, k, type(cur)(v) if not isinstance(cur, tuple) else tuple(int(x) for x in v.split("x")))
    if args.jobs:
        cfg.jobs = args.jobs
    out = os.path.abspath(args.out)
    if args.eval_only:
        return eval_only(cfg, args, out)
    if args.card_only:
        with open(os.path.join(out, "training.json")) as f:
            info = json.load(f)
        trained = trained_config(info)
        with open(os.path.join(out, "MODEL_CARD.md"), "w") as f:
            f.write(model_card(trained, info))
        return
    work = os.path.abspath(args.work or os.path.join(out, ".work"))
    if os.path.exists(work):
        shutil.rmtree(work)
    os.makedirs(work)
    t_all = time.time()
    bins = binaries(work, not args.no_build, cfg)
    rng = np.random.default_rng(cfg.seed)
    arch = S.Arch(points=cfg.points, pose=cfg.pose)
    p = S.init_params(arch, rng)
    apply_state_mask(p, arch, state_mask(cfg, arch))
    ident = S.Norm(np.zeros(6, np.float32), np.ones(6, np.float32), np.zeros(arch.state, np.float32),
                   np.ones(arch.state, np.float32), np.zeros(arch.out, np.float32), np.full(arch.out, 0.01, np.float32))
    pkg0 = os.path.join(work, "pkg0")
    write_package(pkg0, p, arch, ident, cfg, "untrained: builds the inputs for round 0")

    rounds, train_s = [], 0.0
    log(f"round 0: {cfg.expert_episodes} expert ({cfg.demo_act}) episodes on train")
    t0 = time.time()
    # The expert acts at its own 30 Hz, its goal at the student's rate; states are recorded at
    # the student's rate.
    every = 1 if cfg.demo_act == "goal" else max(1, round(30.0 / cfg.rate_hz))
    if args.reuse_demos:
        shutil.copytree(args.reuse_demos, f"{work}/r0")
        res = [e for j in sorted(os.listdir(f"{work}/r0"))
               for e in json.load(open(f"{work}/r0/{j}/meta.json"))["episodes"]]
    else:
        res = collect(bins, cfg, pkg0, cfg.demo_act, "train", cfg.expert_episodes, 100000, f"{work}/r0", cfg.duration_s, every,
                      lift_m=cfg.height_jitter_m)
    data = load_rows(f"{work}/r0", arch, only_success=True, label=cfg.label)
    collect_s = time.time() - t0
    norm = S.Norm.fit(*data) if len(data[0]) else ident
    if arch.pose == "absolute":
        # Fixed output scales: the targets' spread over a whole approach (~15 cm) would make a
        # 1 cm miss at the handle nearly free in the loss.
        # The width gets the same weight as 1 cm: closing at the handle is a handful of rows per
        # demonstration, too few for a student to learn to close at the data's own scale.
        norm.y_sd[:3], norm.y_sd[3:9], norm.y_sd[9] = 0.01, 0.05, 0.01
    limits = label_limits(data[2]) if len(data[0]) else np.full(arch.out, 0.1, np.float32)
    if args.bc_checkpoint:
        p, arch, norm = S.load_checkpoint(args.bc_checkpoint)
        cfg.bc_epochs = 0
    log(f"  {sum(r['success'] for r in res)}/{len(res)} expert successes, {len(data[0])} rows, {collect_s:.0f} s")
    t0 = time.time()
    tr = train(p, arch, norm, data, cfg.bc_epochs, cfg, rng)
    S.save_checkpoint(os.path.join(work, "ckpt0.npz"), p, arch, norm)
    dt = time.time() - t0
    train_s += dt
    rounds.append({"name": "0 (BC)", "act": cfg.demo_act, "episodes": len(res), "successes": sum(r["success"] for r in res),
                   "rows_kept": len(data[0]), "collect_s": collect_s, "train_s": dt})
    last = tr
    # (train-split successes, rounds trained, weights) of every policy that acted in a round.
    candidates = []
    for r in range(1, cfg.dagger_rounds + 1):
        pkg = os.path.join(work, f"pkg{r}")
        write_package(pkg, p, arch, norm, cfg, f"DAgger round {r} policy")
        log(f"round {r}: {cfg.dagger_episodes} student episodes on train (expert labels)")
        t0 = time.time()
        res = collect(bins, cfg, pkg, "student", "train", cfg.dagger_episodes, 100000 + 1000 * r, f"{work}/r{r}",
                      cfg.duration_s, 1, cfg.dagger_latency_ms, cfg.height_jitter_m)
        new = load_rows(f"{work}/r{r}", arch, only_success=False, label=cfg.label)
        if arch.pose == "delta":
            new = (new[0], new[1], clip_labels(new[2], limits))
        collect_s = time.time() - t0
        log(f"  student {sum(x['success'] for x in res)}/{len(res)} successes, {len(new[0])} new rows, {collect_s:.0f} s")
        candidates.append((sum(x["success"] for x in res), r - 1, {k: v.copy() for k, v in p.items()}))
        data = tuple(np.concatenate([a, b]) for a, b in zip(data, new))
        if len(data[0]) > cfg.max_rows:  # keep the newest rows within the memory budget
            data = tuple(a[-cfg.max_rows:] for a in data)
        t0 = time.time()
        last = train(p, arch, norm, data, cfg.dagger_epochs, cfg, rng)
        S.save_checkpoint(os.path.join(work, f"ckpt{r}.npz"), p, arch, norm)
        dt = time.time() - t0
        train_s += dt
        rounds.append({"name": f"{r} (DAgger)", "act": "student", "episodes": len(res),
                       "successes": sum(x["success"] for x in res), "rows_kept": len(new[0]),
                       "collect_s": collect_s, "train_s": dt})

    selection = None
    if cfg.dagger_rounds:
        # The last round's policy acts too; then the one that solved most train episodes is
        # kept (ties: more rounds). The expert labels a student's states from its own phase
        # memory, which can lag the student (a "back to the stand-off" label at the handle), so
        # a DAgger round can make the student worse; selection on train keeps the held-out
        # splits for the evaluation alone.
        pkg = os.path.join(work, f"pkg{cfg.dagger_rounds + 1}")
        write_package(pkg, p, arch, norm, cfg, "last DAgger round policy")
        res = collect(bins, cfg, pkg, "student", "train", cfg.dagger_episodes, 100000 + 1000 * (cfg.dagger_rounds + 1),
                      None, cfg.duration_s, 1, cfg.dagger_latency_ms, cfg.height_jitter_m)
        candidates.append((sum(x["success"] for x in res), cfg.dagger_rounds, p))
        best = max(candidates, key=lambda c: (c[0], c[1]))
        p = best[2]
        selection = {"train_successes_by_rounds_trained": {str(c[1]): c[0] for c in candidates},
                     "episodes": cfg.dagger_episodes, "selected_rounds_trained": best[1]}
        log(f"selection on train ({cfg.dagger_episodes} episodes each): {selection}")

    os.makedirs(out, exist_ok=True)
    desc = (f"PointNet BC + {cfg.dagger_rounds} DAgger rounds on the scripted expert, {cfg.task}; "
            f"made by policies/student/pipeline.py")
    write_package(out, p, arch, norm, cfg, desc, doc="twinloop student: " + desc)
    S.save_checkpoint(os.path.join(work, "final.npz"), p, arch, norm)
    checks = check_runtimes(bins, out, p, arch, norm, data)
    log(f"runtime checks: {checks}")

    ev = evaluate(bins, cfg, out)
    rows_total = sum(r["rows_kept"] for r in rounds)
    n_params = int(sum(v.size for v in p.values()))
    info = {
        "command": "python policies/student/pipeline.py" + (" --smoke" if args.smoke else "")
                   + "".join(f" --set {s}" for s in args.set)
                   + (f" --reuse-demos {args.reuse_demos}" if args.reuse_demos else "")
                   + (f" --bc-checkpoint {args.bc_checkpoint}" if args.bc_checkpoint else ""),
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "machine": f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f} at the end",
        "config": asdict(cfg), "arch": {"points": arch.points, "state": arch.state, "conv": list(arch.conv), "head": list(arch.head),
                 "pose": arch.pose},
        "params": n_params, "rounds": rounds, "rows_total": rows_total,
        "dataset_mb": rows_total * (arch.points * 6 + arch.state + S.OUT_DIM + 1) * 4 / 1e6,
        "train_s": train_s, "total_s": time.time() - t_all,
        "final_loss": None if not last.get("loss") else round(last["loss"][-1], 4),
        "selection": selection,
        "checks": checks, "eval": {k: {kk: vv for kk, vv in v.items() if kk != "results"} for k, v in ev.items()},
    }
    with open(os.path.join(out, "MODEL_CARD.md"), "w") as f:
        f.write(model_card(cfg, info))
    with open(os.path.join(out, "training.json"), "w") as f:
        json.dump({**info, "eval_episodes": {k: v["results"] for k, v in ev.items()}}, f, indent=1)
    log(f"wrote {out} in {(time.time() - t_all) / 60:.1f} min")


if __name__ == "__main__":
    main()
