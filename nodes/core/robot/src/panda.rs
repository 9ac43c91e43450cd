//! The Panda as this project describes it: `assets/panda/panda.urdf` plus `limits.toml`.

use crate::ik::{IkConfig, IkSolver};
use crate::model::{Chain, ModelError, UrdfModel};
use serde::Deserialize;
use std::path::{Path, PathBuf};

pub const DOF: usize = 7;
pub const BASE_LINK: &str = "panda_link0";
pub const TCP_LINK: &str = "panda_hand_tcp";
/// A common ready pose (franka.md).
pub const READY: [f64; DOF] = [
    0.0,
    -std::f64::consts::FRAC_PI_4,
    0.0,
    -3.0 * std::f64::consts::FRAC_PI_4,
    0.0,
    std::f64::consts::FRAC_PI_2,
    std::f64::consts::FRAC_PI_4,
];

/// The URDF in this repository (compile-time path; node configs may point elsewhere).
pub fn urdf_path() -> PathBuf {
    twinloop_common::repo_root().join("assets/panda/panda.urdf")
}

/// `limits.toml` beside the URDF.
pub fn limits_path() -> PathBuf {
    twinloop_common::repo_root().join("assets/panda/limits.toml")
}

/// Acceleration and jerk limits per joint (URDF has no place for them).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointDynLimits {
    pub joint_names: Vec<String>,
    pub max_acc_rad_s2: Vec<f64>,
    pub max_jerk_rad_s3: Vec<f64>,
}

impl JointDynLimits {
    pub fn from_toml_str(text: &str) -> Result<Self, String> {
        let l: Self = toml::from_str(text).map_err(|e| format!("limits: {e}"))?;
        let n = l.joint_names.len();
        if l.max_acc_rad_s2.len() != n || l.max_jerk_rad_s3.len() != n {
            return Err(format!(
                "limits: {n} joint names but {} accelerations and {} jerks",
                l.max_acc_rad_s2.len(),
                l.max_jerk_rad_s3.len()
            ));
        }
        if let Some(v) = l
            .max_acc_rad_s2
            .iter()
            .chain(&l.max_jerk_rad_s3)
            .find(|v| !(v.is_finite() && **v > 0.0))
        {
            return Err(format!(
                "limits: every limit must be finite and > 0, got {v}"
            ));
        }
        Ok(l)
    }

    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, String> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        Self::from_toml_str(&text)
    }
}

/// Loads the arm chain `panda_link0 -> panda_hand_tcp` from a URDF.
pub fn load_chain(urdf: impl AsRef<Path>) -> Result<(UrdfModel, Chain), ModelError> {
    let model = UrdfModel::from_file(urdf, &[])?;
    let chain = model.chain(BASE_LINK, TCP_LINK)?;
    Ok((model, chain))
}

/// IK solver for the repository's Panda with the default configuration.
pub fn default_solver() -> Result<IkSolver<DOF>, String> {
    let (_, chain) = load_chain(urdf_path()).map_err(|e| e.to_string())?;
    let arm = chain.to_arm::<DOF>().map_err(|e| e.to_string())?;
    IkSolver::new(arm, IkConfig::default())
}
