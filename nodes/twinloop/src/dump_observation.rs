//! Writes, as JSON, the tensors a policy package builds for a synthetic observation, the raw
//! output tract computes for them and the decoded action. A training script reads the same
//! file to check that its observation builder matches, and `tests/policy/ort_check.py` runs
//! onnxruntime on the same tensors.
//!
//! `twinloop dump-observation POLICY_DIR OUT.json [SEED]`

use twinloop_policy::{synthetic, PolicyRunner};

#[derive(clap::Args)]
pub struct DumpObservationArgs {
    /// The policy package.
    dir: String,
    /// Where the JSON goes.
    out: String,
    /// Seeds the synthetic observation.
    #[arg(default_value_t = 0)]
    seed: u64,
}

pub fn run(a: DumpObservationArgs) -> Result<(), String> {
    let (dir, out, seed) = (&a.dir, &a.out, a.seed);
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
