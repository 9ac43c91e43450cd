"""Reproducible student pipeline: expert demos -> behavior cloning -> DAgger -> ONNX -> package.

    .venv/bin/python policies/student/pipeline.py            # full run, writes policies/student/
    .venv/bin/python policies/student/pipeline.py --smoke --out /tmp/student   # minutes (CI)

Every stage runs the Rust collector (`nodes/policy/examples/collect.rs`) in the twin core:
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
    expert_episodes: int = 100
    dagger_rounds: int = 2
    dagger_episodes: int = 30
    bc_epochs: int = 10
    dagger_epochs: int = 5
    eval_episodes: int = 100
    duration_s: float = 14.0
    eval_duration_s: float = 12.0
    camera: tuple = (320, 240)
    points: int = 256
    rate_hz: float = 10.0
    batch: int = 64
    lr: float = 1e-3
    jobs: int = 2
    seed: int = 0
    max_rows: int = 60000
    # State fields the network must not read (their first-layer weights are held at zero, so the
    # exported graph ignores them). Joint velocities let behavior cloning copy the expert's
    # momentum ("copycat"): at rest the student predicted a near-zero step and never started.
    ignore_state: str = "joint_vel"

    @staticmethod
    def smoke() -> "Config":
        return Config(expert_episodes=3, dagger_rounds=1, dagger_episodes=2, bc_epochs=1, dagger_epochs=1,
                      eval_episodes=2, duration_s=8.0, eval_duration_s=4.0, points=64, batch=32)


def log(msg: str):
    print(f"[{time.strftime('%H:%M:%S')}] {msg}", flush=True)


def target_dir() -> str:
    return os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))


def binaries(work: str, do_build: bool) -> dict:
    """The collector and dump binaries, built now, and a snapshot of the expert package taken at
    the same moment (the expert's code and manifest change together while it is improved)."""
    if do_build:
        build()
    ex = os.path.join(target_dir(), "release", "examples")
    expert = os.path.join(work, "expert")
    shutil.copytree(os.path.join(ROOT, "policies", "expert"), expert)
    logs = os.path.join(work, "logs")
    os.makedirs(logs, exist_ok=True)
    return {"collect": os.path.join(ex, "collect"), "dump": os.path.join(ex, "dump_observation"),
            "expert": expert, "logs": logs}


def build():
    # --workspace: the features unified over the whole workspace, as `cargo test --release
    # --workspace` builds them; `-p twinloop-policy` alone resolves other features and rebuilds
    # tract and friends (minutes on 2 cores).
    cmd = ["cargo", "build", "--release", "--workspace", "--example", "collect", "--example", "dump_observation"]
    log(" ".join(cmd))
    subprocess.run(cmd, cwd=ROOT, check=True)


def write_package(dirname: str, p, arch, norm, cfg: Config, description: str, doc: str = ""):
    os.makedirs(dirname, exist_ok=True)
    S.export_onnx(p, arch, norm, os.path.join(dirname, "policy.onnx"), doc)
    with open(os.path.join(dirname, "policy.toml"), "w") as f:
        f.write(S.manifest_toml(arch, cfg.rate_hz, description))


def collect(bins, cfg: Config, package: str, act: str, split: str, episodes: int, seed0: int, out: str | None,
            duration_s: float, record_every: int) -> list[dict]:
    """Runs `cfg.jobs` collectors in parallel over disjoint seeds; returns per-episode results."""
    return wait(start_collect(bins, cfg, package, act, split, episodes, seed0, out, duration_s, record_every))


def start_collect(bins, cfg: Config, package: str, act: str, split: str, episodes: int, seed0: int, out: str | None,
                  duration_s: float, record_every: int):
    jobs = max(1, min(cfg.jobs, episodes))
    per = [episodes // jobs + (1 if j < episodes % jobs else 0) for j in range(jobs)]
    procs = []
    for j in range(jobs):
        if per[j] == 0:
            continue
        cmd = [bins["collect"], "--student", package, "--act", act, "--split", split, "--task", cfg.task,
               "--episodes", str(per[j]), "--seed0", str(seed0 + 10000 * j), "--object0", str(7 * j),
               "--width", str(cfg.camera[0]), "--height", str(cfg.camera[1]),
               "--duration", str(duration_s), "--record-every", str(record_every)]
        cmd += ["--expert", bins["expert"]]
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
    carrot = st[:, TCP_POS] + lab[:, :3]
    same = ep[1:] == ep[:-1]
    new = lab.copy()
    new[:-1][same, :3] = carrot[1:][same] - st[:-1][same, TCP_POS]
    out = rows.copy()
    out[:, npt + arch.state:npt + arch.state + S.OUT_DIM] = new
    return out


def load_rows(out: str, arch, only_success: bool):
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
        rows = relabel_one_step_ahead(rows[keep], arch)
        npt = arch.points * 6
        pts.append(rows[:, :npt].reshape(-1, arch.points, 6).astype(np.float16))
        st.append(rows[:, npt:npt + arch.state].copy())
        y.append(rows[:, npt + arch.state:npt + arch.state + S.OUT_DIM].copy())
    if not pts:
        return (np.zeros((0, arch.points, 6), np.float16), np.zeros((0, arch.state), np.float32),
                np.zeros((0, S.OUT_DIM), np.float32))
    return np.concatenate(pts), np.concatenate(st), np.concatenate(y)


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
            a, s = S.normalise(norm, pts[idx].astype(np.float32), st[idx])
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
    """onnxruntime vs numpy on recorded tensors; tract (dump_observation) vs onnxruntime."""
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
    subprocess.run([bins["dump"], package, dump, "3"], cwd=ROOT, check=True)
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

Made by `{info['command']}` ({info['date']}; {info['machine']}).

## What it is

A PointNet-style network (shared per-point MLP {' -> '.join(map(str, [6, *a['conv']]))}, max-pool, head
{' -> '.join(map(str, [a['conv'][-1] + a['state'], *a['head'], 7]))} with ReLU), {info['params']} parameters,
trained by behavior cloning on the scripted expert (`policies/expert`) and {cfg.dagger_rounds} DAgger
round(s) (the student acts through tract, the expert labels the states it visits).

- **Inputs** (built by the runner from `policy.toml`): {a['points']} points (every
  {4096 // a['points']}th of the fused 4096-point cloud, xyz centred on the point indicator,
  rgb / 255) and the robot state (normalised joint positions, joint velocities, TCP position
  relative to the indicator, TCP rotation 6-D, gripper width). The indicator enters through the
  centring (`origin = "indicator"`). State fields the network ignores (first-layer weights held
  at zero in training, so the graph reads but does not use them): {cfg.ignore_state or "none"}.
- **Output**: TCP target as a delta from the current TCP (position in m, rotation axis-angle),
  gripper width; clipped by the manifest (10 cm / 0.5 rad per step). Control rate {cfg.rate_hz} Hz.
- **Observation pipeline during training**: the twin's three cameras (PartManip rig around the
  indicator) rendered at {cfg.camera[0]}x{cfg.camera[1]} (the fused clouds stay close to 640x480's, see
  below), fused by `twinloop_fusion` with the fusion node's default config.

## Data and training

| round | acting | episodes | rows kept | collection | training |
|---|---|---|---|---|---|
{rounds}

Dataset: {info['rows_total']} labelled steps in total ({info['dataset_mb']:.0f} MB as recorded float32).
Training: numpy (hand-written backprop, Adam, cosine learning rate), {info['train_s']:.0f} s in total;
whole pipeline {info['total_s'] / 60:.1f} min wall. Final BC loss (normalised MSE): {info['final_loss']}.

## Success (closed loop in the twin core, {cfg.task}, seeds 0.., episodes up to {cfg.eval_duration_s:.0f} s)

| split | successes | rate | 95 % (Wilson) | per family |
|---|---|---|---|---|
{rows}

Evaluation command: `{info.get('eval_command', info['command'])}` (`collect --act student` episodes of the pipeline (twin core -> render -> fusion ->
runner (tract) -> controller core)), the same loop as `nodes/policy/tests/common`; object index
cycles through the split's objects with the task's part, placement seed = episode number
(training used seeds >= 100000). Targets: >= 85 % train, >= 80 % heldout_intra, >= 60 % heldout_inter.

## Checks

- onnxruntime vs the numpy network on recorded tensors: max abs diff {info['checks'].get('numpy_vs_onnxruntime_max_abs', float('nan')):.2e}
- tract (the runner, `dump_observation`) vs onnxruntime on the same tensors: max abs diff {info['checks']['tract_vs_onnxruntime_max_abs']:.2e}

## Limits

The expert it imitates is itself imperfect (demonstrations keep only its successful episodes);
the student never sees the privileged part state. Machine: 2 shared cores, other builds running.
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


def eval_only(cfg: Config, args, out: str):
    work = os.path.join(out, ".work", f"eval_{os.getpid()}")
    os.makedirs(os.path.dirname(work), exist_ok=True)
    bins = binaries(work, not args.no_build)
    with open(os.path.join(out, "training.json")) as f:
        info = json.load(f)
    trained = Config(**{k: tuple(v) if isinstance(v, list) else v for k, v in info["config"].items()})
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
        trained = Config(**{k: tuple(v) if isinstance(v, list) else v for k, v in info["config"].items()})
        with open(os.path.join(out, "MODEL_CARD.md"), "w") as f:
            f.write(model_card(trained, info))
        return
    work = os.path.abspath(args.work or os.path.join(out, ".work"))
    if os.path.exists(work):
        shutil.rmtree(work)
    os.makedirs(work)
    t_all = time.time()
    bins = binaries(work, not args.no_build)
    rng = np.random.default_rng(cfg.seed)
    arch = S.Arch(points=cfg.points)
    p = S.init_params(arch, rng)
    apply_state_mask(p, arch, state_mask(cfg, arch))
    ident = S.Norm(np.zeros(6, np.float32), np.ones(6, np.float32), np.zeros(arch.state, np.float32),
                   np.ones(arch.state, np.float32), np.zeros(S.OUT_DIM, np.float32), np.full(S.OUT_DIM, 0.01, np.float32))
    pkg0 = os.path.join(work, "pkg0")
    write_package(pkg0, p, arch, ident, cfg, "untrained: builds the inputs for round 0")

    rounds, train_s = [], 0.0
    log(f"round 0: {cfg.expert_episodes} expert episodes on train")
    t0 = time.time()
    # The expert acts at its own 30 Hz; states are recorded at the student's rate.
    every = max(1, round(30.0 / cfg.rate_hz))
    if args.reuse_demos:
        shutil.copytree(args.reuse_demos, f"{work}/r0")
        res = [e for j in sorted(os.listdir(f"{work}/r0"))
               for e in json.load(open(f"{work}/r0/{j}/meta.json"))["episodes"]]
    else:
        res = collect(bins, cfg, pkg0, "expert", "train", cfg.expert_episodes, 100000, f"{work}/r0", cfg.duration_s, every)
    data = load_rows(f"{work}/r0", arch, only_success=True)
    collect_s = time.time() - t0
    norm = S.Norm.fit(*data) if len(data[0]) else ident
    if args.bc_checkpoint:
        p, arch, norm = S.load_checkpoint(args.bc_checkpoint)
        cfg.bc_epochs = 0
    log(f"  {sum(r['success'] for r in res)}/{len(res)} expert successes, {len(data[0])} rows, {collect_s:.0f} s")
    t0 = time.time()
    tr = train(p, arch, norm, data, cfg.bc_epochs, cfg, rng)
    S.save_checkpoint(os.path.join(work, "ckpt0.npz"), p, arch, norm)
    dt = time.time() - t0
    train_s += dt
    rounds.append({"name": "0 (BC)", "act": "expert", "episodes": len(res), "successes": sum(r["success"] for r in res),
                   "rows_kept": len(data[0]), "collect_s": collect_s, "train_s": dt})
    last = tr
    for r in range(1, cfg.dagger_rounds + 1):
        pkg = os.path.join(work, f"pkg{r}")
        write_package(pkg, p, arch, norm, cfg, f"DAgger round {r} policy")
        log(f"round {r}: {cfg.dagger_episodes} student episodes on train (expert labels)")
        t0 = time.time()
        res = collect(bins, cfg, pkg, "student", "train", cfg.dagger_episodes, 100000 + 1000 * r, f"{work}/r{r}",
                      cfg.duration_s, 1)
        new = load_rows(f"{work}/r{r}", arch, only_success=False)
        collect_s = time.time() - t0
        log(f"  student {sum(x['success'] for x in res)}/{len(res)} successes, {len(new[0])} new rows, {collect_s:.0f} s")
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
        "config": asdict(cfg), "arch": {"points": arch.points, "state": arch.state, "conv": list(arch.conv), "head": list(arch.head)},
        "params": n_params, "rounds": rounds, "rows_total": rows_total,
        "dataset_mb": rows_total * (arch.points * 6 + arch.state + S.OUT_DIM + 1) * 4 / 1e6,
        "train_s": train_s, "total_s": time.time() - t_all,
        "final_loss": None if not last.get("loss") else round(last["loss"][-1], 4),
        "checks": checks, "eval": {k: {kk: vv for kk, vv in v.items() if kk != "results"} for k, v in ev.items()},
    }
    with open(os.path.join(out, "MODEL_CARD.md"), "w") as f:
        f.write(model_card(cfg, info))
    with open(os.path.join(out, "training.json"), "w") as f:
        json.dump({**info, "eval_episodes": {k: v["results"] for k, v in ev.items()}}, f, indent=1)
    log(f"wrote {out} in {(time.time() - t_all) / 60:.1f} min")


if __name__ == "__main__":
    main()
