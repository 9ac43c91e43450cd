//! Output decoding and clipping.

use crate::manifest::{ClipConfig, GripperRepr, OutputConfig, PoseMode, RotationRepr};
use crate::obs::{ObsFrame, RobotState};
use crate::PolicyError;
use nalgebra::{Isometry3, Matrix3, Quaternion, Rotation3, Translation3, UnitQuaternion, Vector3};

/// What the adapter publishes: `/policy/target_pose` (frame `panda_link0`) and the finger target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Action {
    pub tcp_target: Isometry3<f64>,
    /// Opening of both fingers, metres.
    pub gripper_width_m: f64,
    /// True when a clip bound changed the raw output.
    pub clipped: bool,
}

/// Reads `[position(3), rotation(k), gripper(1|2)]` as the manifest says, then clips.
pub fn decode(
    raw: &[f32],
    cfg: &OutputConfig,
    robot: &RobotState,
    frame: &ObsFrame,
) -> Result<Action, PolicyError> {
    if raw.len() != cfg.len() {
        return Err(PolicyError::Internal(format!(
            "output has {} values, expected {}",
            raw.len(),
            cfg.len()
        )));
    }
    if let Some(i) = raw.iter().position(|v| !v.is_finite()) {
        return Err(PolicyError::NonFinite(format!(
            "output value {i} is {}",
            raw[i]
        )));
    }
    let v: Vec<f64> = raw.iter().map(|x| *x as f64).collect();
    let p = Vector3::new(v[0], v[1], v[2]);
    let nr = cfg.rotation.len();
    let rot = rotation_from(cfg.rotation, &v[3..3 + nr])?;
    let g = &v[3 + nr..];
    let gripper = match cfg.gripper {
        GripperRepr::Width => g[0],
        GripperRepr::Fingers => g[0] + g[1],
    };
    let tcp = &robot.tcp;
    let target = match cfg.pose {
        PoseMode::Absolute => Isometry3::from_parts(Translation3::from(frame.to_base(&p)), rot),
        PoseMode::Delta => Isometry3::from_parts(
            Translation3::from(tcp.translation.vector + p / frame.scale),
            rot * tcp.rotation,
        ),
    };
    Ok(clip(target, gripper, tcp, &cfg.clip))
}

fn rotation_from(repr: RotationRepr, v: &[f64]) -> Result<UnitQuaternion<f64>, PolicyError> {
    match repr {
        RotationRepr::AxisAngle => Ok(UnitQuaternion::from_scaled_axis(Vector3::new(
            v[0], v[1], v[2],
        ))),
        RotationRepr::QuatXyzw => {
            let q = Quaternion::new(v[3], v[0], v[1], v[2]);
            if q.norm() < 1e-6 {
                return Err(PolicyError::NonFinite(
                    "output quaternion has zero norm".into(),
                ));
            }
            Ok(UnitQuaternion::from_quaternion(q))
        }
        RotationRepr::Rot6d => {
            // Gram-Schmidt on the two predicted columns (Zhou et al. 6-D representation).
            let a = Vector3::new(v[0], v[1], v[2]);
            let b = Vector3::new(v[3], v[4], v[5]);
            let x = a.try_normalize(1e-6).ok_or_else(|| {
                PolicyError::NonFinite("output 6-D rotation is degenerate".into())
            })?;
            let y = (b - x * x.dot(&b)).try_normalize(1e-6).ok_or_else(|| {
                PolicyError::NonFinite("output 6-D rotation is degenerate".into())
            })?;
            let m = Matrix3::from_columns(&[x, y, x.cross(&y)]);
            Ok(UnitQuaternion::from_rotation_matrix(
                &Rotation3::from_matrix_unchecked(m),
            ))
        }
    }
}

/// Clips a target to the workspace box, the per-step distance and rotation from the current
/// TCP, and the gripper range.
pub fn clip(
    target: Isometry3<f64>,
    gripper_width_m: f64,
    tcp: &Isometry3<f64>,
    c: &ClipConfig,
) -> Action {
    let mut clipped = false;
    let mut p = target.translation.vector;
    let cur = tcp.translation.vector;
    let step = p - cur;
    if step.norm() > c.max_step_m {
        p = cur + step * (c.max_step_m / step.norm());
        clipped = true;
    }
    for i in 0..3 {
        let v = p[i].clamp(c.position_min_m[i], c.position_max_m[i]);
        clipped |= v != p[i];
        p[i] = v;
    }
    let mut rot = target.rotation;
    let angle = tcp.rotation.angle_to(&rot);
    if angle > c.max_step_rad {
        rot = tcp
            .rotation
            .try_slerp(&rot, c.max_step_rad / angle, 1e-9)
            // Half-turn: no unique slerp path, so keep the current orientation.
            .unwrap_or(tcp.rotation);
        clipped = true;
    }
    let g = gripper_width_m.clamp(c.gripper_min_m, c.gripper_max_m);
    clipped |= g != gripper_width_m;
    Action {
        tcp_target: Isometry3::from_parts(Translation3::from(p), rot),
        gripper_width_m: g,
        clipped,
    }
}
