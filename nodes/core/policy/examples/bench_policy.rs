//! Latency of a policy package on one thread: inference alone (tract, inputs prebuilt) and the
//! whole `PolicyRunner::step` (observation build + inference + decode + clip).
//!
//! `cargo run --release -p twinloop-policy --example bench_policy -- [POLICY_DIR] [REPS]`
//! Prints one JSON line (milliseconds).

use twinloop_policy::synthetic;

use std::time::Instant;
use twinloop_policy::manifest::PolicyKind;
use twinloop_policy::onnx::OnnxModel;
use twinloop_policy::PolicyRunner;

fn stats(mut v: Vec<f64>) -> serde_json::Value {
    v.sort_by(f64::total_cmp);
    let p = |q: f64| v[((v.len() - 1) as f64 * q).round() as usize];
    serde_json::json!({"min": v[0], "p50": p(0.5), "p99": p(0.99), "max": v[v.len() - 1]})
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let dir = args.get(1).cloned().unwrap_or_else(|| {
        format!(
            "{}/tests/policy/fixtures/pointnet",
            twinloop_common::repo_root().display()
        )
    });
    let reps: usize = args
        .get(2)
        .map(|s| s.parse().map_err(|_| "reps must be a number"))
        .transpose()?
        .unwrap_or(300);
    let mut runner = PolicyRunner::load(&dir).map_err(|e| e.to_string())?;
    let s = synthetic::Synthetic::new(0, 4096);
    let obs = s.observation();
    let inputs = runner
        .build_inputs(&obs, s.now_s)
        .map_err(|e| e.to_string())?;
    let PolicyKind::Onnx {
        model,
        inputs: specs,
        output,
    } = runner.manifest().policy.clone()
    else {
        return Err("bench_policy needs an onnx package".into());
    };
    let mut m = OnnxModel::load(&std::path::Path::new(&dir).join(model), &specs, &output)
        .map_err(|e| e.to_string())?;
    let mut infer = vec![];
    let mut step = vec![];
    for i in 0..reps + 20 {
        let t = Instant::now();
        m.run(|spec, buf| {
            let src = inputs
                .iter()
                .find(|x| x.0 == spec.name)
                .map(|x| &x.2[..])
                .unwrap_or(&[]);
            buf.copy_from_slice(src);
            Ok(())
        })
        .map_err(|e| e.to_string())?;
        let a = t.elapsed().as_secs_f64() * 1e3;
        let t = Instant::now();
        runner.step(&obs, s.now_s).map_err(|e| e.to_string())?;
        let b = t.elapsed().as_secs_f64() * 1e3;
        if i >= 20 {
            infer.push(a);
            step.push(b);
        }
    }
    println!(
        "{}",
        serde_json::json!({"engine": "tract", "threads": 1, "reps": reps, "infer_ms": stats(infer), "step_ms": stats(step), "buffer_reallocations": m.reallocations})
    );
    Ok(())
}
