//! Side-by-side IK benchmark, our half: 10,000 random reachable TCP poses (FK of random in-limit
//! configurations), each solved from a random nearby configuration and from the ready pose.
//! Writes the cases and our results to a JSON file for `tests/robot/bench_pinocchio.py`.
//!
//!   cargo run --release -p twinloop-robot --example ik_bench -- [OUT.json] [N]

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::time::Instant;
use twinloop_robot::panda::{self, DOF, READY};
use twinloop_robot::pose_error;

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let out = args
        .get(1)
        .cloned()
        .unwrap_or_else(|| "target/ik_bench.json".into());
    let n: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(10_000);
    let solver = panda::default_solver()?;
    let (lo, hi) = (*solver.lower(), *solver.upper());
    let mut rng = ChaCha8Rng::seed_from_u64(2026);
    let mut cases = Vec::with_capacity(n);
    for _ in 0..n {
        let q: [f64; DOF] = std::array::from_fn(|i| rng.random_range(lo[i]..=hi[i]));
        let near: [f64; DOF] =
            std::array::from_fn(|i| (q[i] + rng.random_range(-0.2..=0.2)).clamp(lo[i], hi[i]));
        cases.push((q, near));
    }
    let mut json_cases = Vec::new();
    let mut report = Vec::new();
    for (label, seed_of) in [("nearby", 0usize), ("ready", 1)] {
        let mut times = Vec::with_capacity(n);
        let (mut ok, mut max_p, mut max_r, mut restarts) = (0usize, 0f64, 0f64, 0u64);
        let mut results = Vec::with_capacity(n);
        for (k, (q, near)) in cases.iter().enumerate() {
            let target = solver.arm().fk(q);
            let seed = if seed_of == 0 { *near } else { READY };
            let t0 = Instant::now();
            let r = solver.solve(&target, &seed, k as u64);
            let dt = t0.elapsed().as_secs_f64();
            times.push(dt);
            match r {
                Ok(s) => {
                    let e = pose_error(&solver.arm().fk(&s.q), &target);
                    ok += 1;
                    max_p = max_p.max(e.fixed_rows::<3>(0).norm());
                    max_r = max_r.max(e.fixed_rows::<3>(3).norm());
                    restarts += s.restarts as u64;
                    results.push(serde_json::json!({"ok": true, "q": s.q, "t_s": dt}));
                }
                Err(e) => {
                    results.push(serde_json::json!({"ok": false, "err": e.to_string(), "t_s": dt}))
                }
            }
        }
        times.sort_by(f64::total_cmp);
        let med = times[n / 2];
        let p99 = times[(n * 99) / 100];
        println!(
            "twinloop seed={label:6} success {:.2}% ({ok}/{n})  max err {max_p:.1e} m {max_r:.1e} rad  median {:.1} us  p99 {:.1} us  restarts {restarts}",
            100.0 * ok as f64 / n as f64,
            med * 1e6,
            p99 * 1e6
        );
        report.push(serde_json::json!({"seed": label, "success": ok as f64 / n as f64, "median_s": med, "p99_s": p99,
            "max_pos_err_m": max_p, "max_rot_err_rad": max_r, "results": results}));
    }
    for (q, near) in &cases {
        let t = solver.arm().fk(q);
        let r = t.rotation.coords;
        json_cases.push(serde_json::json!({"q": q, "near": near,
            "xyz": [t.translation.x, t.translation.y, t.translation.z], "quat_xyzw": [r.x, r.y, r.z, r.w]}));
    }
    let cfg = solver.config();
    let doc = serde_json::json!({
        "urdf": panda::urdf_path(), "tip": panda::TCP_LINK, "ready": READY,
        "pos_tol_m": cfg.pos_tol_m, "rot_tol_rad": cfg.rot_tol_rad,
        "cases": json_cases, "twinloop": report,
    });
    std::fs::write(&out, doc.to_string()).map_err(|e| format!("{out}: {e}"))?;
    println!("wrote {out}");
    Ok(())
}
