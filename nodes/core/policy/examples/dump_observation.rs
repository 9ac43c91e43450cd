//! Writes, as JSON, the tensors a policy package builds for a synthetic observation, the raw
//! output tract computes for them and the decoded action. A training script reads the same
//! file to check that its observation builder matches, and `tests/policy/ort_check.py` runs
//! onnxruntime on the same tensors.
//!
//! `cargo run --release -p twinloop-policy --example dump_observation -- POLICY_DIR OUT.json [SEED]`

#[path = "../tests/common/synthetic.rs"]
mod synthetic;

use twinloop_policy::PolicyRunner;

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let (Some(dir), Some(out)) = (args.get(1), args.get(2)) else {
        return Err("usage: dump_observation POLICY_DIR OUT.json [SEED]".into());
    };
    let seed: u64 = args
        .get(3)
        .map(|s| s.parse().map_err(|_| "seed must be a number"))
        .transpose()?
        .unwrap_or(0);
    let mut runner = PolicyRunner::load(dir).map_err(|e| e.to_string())?;
    let s = synthetic::Synthetic::new(seed, 4096);
    let obs = s.observation();
    let inputs = runner
        .build_inputs(&obs, s.now_s)
        .map_err(|e| e.to_string())?;
    let action = runner.step(&obs, s.now_s).map_err(|e| e.to_string())?;
    let raw = runner.last_output().unwrap_or(&[]).to_vec();
    let p = action.tcp_target.translation.vector;
    let q = action.tcp_target.rotation.coords;
    let json = serde_json::json!({
        "policy": runner.manifest().name,
        "inputs": inputs.iter().map(|(n, shape, v)| serde_json::json!({"name": n, "shape": shape, "data": v})).collect::<Vec<_>>(),
        "output": raw,
        "action": {"position_m": [p.x, p.y, p.z], "quat_xyzw": [q.x, q.y, q.z, q.w], "gripper_width_m": action.gripper_width_m},
    });
    std::fs::write(out, json.to_string()).map_err(|e| format!("{out}: {e}"))?;
    Ok(())
}
