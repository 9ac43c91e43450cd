"""Pinocchio half of the side-by-side IK benchmark.

Reads the cases written by `cargo run --release -p twinloop-robot --example ik_bench -- FILE`
(same URDF, same TCP frame, same poses and seeds, same tolerances), solves them with pinocchio's
CLIK loop (damped Newton on the frame Jacobian through Jlog6, joint limits clamped), and prints
both solvers' figures and the time ratio.

  bench_pinocchio.py FILE [--max-iters 500] [--dt 1.0] [--damp 1e-6]
"""
import argparse
import json
import time

import numpy as np
import pinocchio as pin


def solve(model, data, fid, target, q0, pos_tol, rot_tol, max_iters, dt, damp):
    q = q0.copy()
    for it in range(max_iters):
        pin.framesForwardKinematics(model, data, q)
        dMi = target.actInv(data.oMf[fid])  # current expressed in the target frame
        err = pin.log6(dMi).vector
        if np.linalg.norm(err[:3]) < pos_tol and np.linalg.norm(err[3:]) < rot_tol:
            return q, it + 1, True
        J = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL)
        J = pin.Jlog6(dMi).dot(J)
        v = -J.T.dot(np.linalg.solve(J.dot(J.T) + damp * np.eye(6), err))
        q = np.clip(pin.integrate(model, q, v * dt), model.lowerPositionLimit, model.upperPositionLimit)
    return q, max_iters, False


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("file")
    ap.add_argument("--max-iters", type=int, default=500)
    ap.add_argument("--dt", type=float, default=1.0)
    ap.add_argument("--damp", type=float, default=1e-6)
    a = ap.parse_args()
    doc = json.load(open(a.file))
    model = pin.buildModelFromUrdf(doc["urdf"])
    # Only the 7 arm joints move; the fingers are locked at 0 (they do not affect the TCP).
    locked = [model.getJointId(n) for n in ("panda_finger_joint1", "panda_finger_joint2")]
    model = pin.buildReducedModel(model, locked, pin.neutral(model))
    data = model.createData()
    fid = model.getFrameId(doc["tip"])
    pos_tol, rot_tol = doc["pos_tol_m"], doc["rot_tol_rad"]
    cases = doc["cases"]
    ours = {r["seed"]: r for r in doc["twinloop"]}
    print(f"{len(cases)} poses, tolerance {pos_tol:g} m / {rot_tol:g} rad; pinocchio {pin.__version__} CLIK "
          f"(max {a.max_iters} iterations, dt {a.dt}, damping {a.damp})")
    for label in ("nearby", "ready"):
        times, perr, rerr, ok = [], [], [], 0
        for c in cases:
            target = pin.SE3(pin.Quaternion(c["quat_xyzw"][3], *c["quat_xyzw"][:3]).matrix(), np.array(c["xyz"]))
            seed = np.array(c["near"] if label == "nearby" else doc["ready"])
            t0 = time.perf_counter()
            q, _, good = solve(model, data, fid, target, seed, pos_tol, rot_tol, a.max_iters, a.dt, a.damp)
            times.append(time.perf_counter() - t0)
            if good:
                ok += 1
                # Reported like twinloop's: world position distance and rotation angle.
                pin.framesForwardKinematics(model, data, q)
                m = data.oMf[fid]
                perr.append(np.linalg.norm(m.translation - target.translation))
                rerr.append(np.linalg.norm(pin.log3(target.rotation.T.dot(m.rotation))))
        n = len(cases)
        times = np.sort(times)
        med, p99 = times[n // 2], times[n * 99 // 100]
        r = ours[label]
        print(f"seed={label}")
        print(f"  twinloop   success {100 * r['success']:6.2f}%  max err {r['max_pos_err_m']:.1e} m {r['max_rot_err_rad']:.1e} rad"
              f"  median {r['median_s'] * 1e6:8.1f} us  p99 {r['p99_s'] * 1e6:8.1f} us")
        print(f"  pinocchio  success {100 * ok / n:6.2f}%  max err {max(perr, default=0):.1e} m {max(rerr, default=0):.1e} rad"
              f"  median {med * 1e6:8.1f} us  p99 {p99 * 1e6:8.1f} us")
        print(f"  ratio (pinocchio / twinloop): median {med / r['median_s']:.1f}x  p99 {p99 / r['p99_s']:.1f}x")


if __name__ == "__main__":
    main()
