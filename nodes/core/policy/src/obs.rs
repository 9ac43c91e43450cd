//! Observations as the adapter receives them, and the tensors a manifest asks for.
//!
//! [`ObservationBuilder::fill`] is the one place inputs are built: the runner, the
//! `dump_observation` example (which a training script reads to check its own builder) and
//! the tests all go through it.

use crate::expert::PartObservation;
use crate::manifest::{
    Channel, InputSource, Manifest, ObservationConfig, Origin, PointLayout, Resample, StateField,
};
use crate::PolicyError;
use nalgebra::{Isometry3, Vector3};
use twinloop_robot::Arm;

pub const ARM_DOF: usize = 7;

/// The fused cloud (`/fusion/points`) in `panda_link0`.
#[derive(Debug, Clone, Copy)]
pub struct CloudRef<'a> {
    pub stamp_s: f64,
    pub xyz_m: &'a [[f32; 3]],
    pub rgb: &'a [[u8; 3]],
}

/// `/joint_states` for the arm and the gripper.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointObs {
    pub stamp_s: f64,
    pub q: [f64; ARM_DOF],
    pub qd: [f64; ARM_DOF],
    pub gripper_width_m: f64,
}

/// Everything a policy may read at one step; absent inputs are `None`.
#[derive(Debug, Clone, Copy, Default)]
pub struct Observation<'a> {
    pub cloud: Option<CloudRef<'a>>,
    pub joints: Option<JointObs>,
    /// Point indicator in `panda_link0` (fixed for the episode, so never stale).
    pub indicator_m: Option<[f64; 3]>,
    /// Privileged part state (the expert only; students never see it).
    pub part: Option<&'a PartObservation>,
}

/// Which input was missing or stale.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Input {
    Cloud,
    Joints,
    Indicator,
    Part,
}

impl std::fmt::Display for Input {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Input::Cloud => "point cloud",
            Input::Joints => "joint states",
            Input::Indicator => "point indicator",
            Input::Part => "part state",
        })
    }
}

/// Checks stamps: an input older than `max_age_s`, or newer than `now` by more than that
/// (another clock), is stale.
pub fn check_age(what: Input, stamp_s: f64, now_s: f64, max_age_s: f64) -> Result<(), PolicyError> {
    let age_s = now_s - stamp_s;
    if !age_s.is_finite() || age_s.abs() > max_age_s {
        return Err(PolicyError::Stale { input: what, age_s });
    }
    Ok(())
}

/// Validated joint observation with its TCP pose.
#[derive(Debug, Clone, Copy)]
pub struct RobotState {
    pub joints: JointObs,
    pub tcp: Isometry3<f64>,
}

impl RobotState {
    pub fn new(arm: &Arm<ARM_DOF>, j: &JointObs) -> Result<RobotState, PolicyError> {
        let finite = j.q.iter().chain(&j.qd).all(|v| v.is_finite())
            && j.gripper_width_m.is_finite()
            && j.stamp_s.is_finite();
        if !finite {
            return Err(PolicyError::BadInput(
                "joint states contain NaN or infinity".into(),
            ));
        }
        Ok(RobotState {
            joints: *j,
            tcp: arm.fk(&j.q),
        })
    }
}

/// Maps base-frame positions into the observation frame and back.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObsFrame {
    pub origin_m: Vector3<f64>,
    pub scale: f64,
}

impl ObsFrame {
    pub fn new(
        cfg: &ObservationConfig,
        indicator_m: Option<[f64; 3]>,
    ) -> Result<ObsFrame, PolicyError> {
        let origin_m = match cfg.origin {
            Origin::Base => Vector3::zeros(),
            Origin::Indicator => {
                Vector3::from(indicator_m.ok_or(PolicyError::Missing(Input::Indicator))?)
            }
        };
        Ok(ObsFrame {
            origin_m,
            scale: cfg.position_scale,
        })
    }
    pub fn to_obs(&self, p_m: &Vector3<f64>) -> Vector3<f64> {
        (p_m - self.origin_m) * self.scale
    }
    pub fn to_base(&self, p_obs: &Vector3<f64>) -> Vector3<f64> {
        p_obs / self.scale + self.origin_m
    }
}

/// Builds input tensors into caller-owned buffers.
#[derive(Debug, Clone)]
pub struct ObservationBuilder {
    arm: Arm<ARM_DOF>,
    cfg: ObservationConfig,
    max_age_s: f64,
}

impl ObservationBuilder {
    pub fn new(manifest: &Manifest, arm: Arm<ARM_DOF>) -> ObservationBuilder {
        ObservationBuilder {
            arm,
            cfg: manifest.observation.clone(),
            max_age_s: manifest.max_input_age_s,
        }
    }

    pub fn arm(&self) -> &Arm<ARM_DOF> {
        &self.arm
    }

    /// Robot state checked for presence, age and finiteness.
    pub fn robot(&self, obs: &Observation, now_s: f64) -> Result<RobotState, PolicyError> {
        let j = obs
            .joints
            .as_ref()
            .ok_or(PolicyError::Missing(Input::Joints))?;
        check_age(Input::Joints, j.stamp_s, now_s, self.max_age_s)?;
        RobotState::new(&self.arm, j)
    }

    pub fn frame(&self, obs: &Observation) -> Result<ObsFrame, PolicyError> {
        ObsFrame::new(&self.cfg, obs.indicator_m)
    }

    /// Writes `source` for `obs` into `out` (exactly `source.len()` values).
    pub fn fill(
        &self,
        source: &InputSource,
        obs: &Observation,
        robot: &RobotState,
        frame: &ObsFrame,
        now_s: f64,
        out: &mut [f32],
    ) -> Result<(), PolicyError> {
        if out.len() != source.len() {
            return Err(PolicyError::Internal(format!(
                "buffer holds {} values, source builds {}",
                out.len(),
                source.len()
            )));
        }
        match source {
            InputSource::Points {
                count,
                channels,
                layout,
                resample,
                crop_radius_m,
                ..
            } => {
                let cloud = obs
                    .cloud
                    .as_ref()
                    .ok_or(PolicyError::Missing(Input::Cloud))?;
                check_age(Input::Cloud, cloud.stamp_s, now_s, self.max_age_s)?;
                let spec = PointsSpec {
                    count: *count,
                    channels,
                    layout: *layout,
                    resample: *resample,
                    crop_radius_m: *crop_radius_m,
                };
                fill_points(cloud, &spec, frame, out)
            }
            InputSource::State {
                fields,
                joint_vel_scale,
            } => {
                let mut k = 0;
                for f in fields {
                    let v = state_field(*f, robot, frame, obs, &self.arm, *joint_vel_scale)?;
                    let n = f.len();
                    for (o, x) in out[k..k + n].iter_mut().zip(&v[..n]) {
                        *o = *x as f32;
                    }
                    k += n;
                }
                Ok(())
            }
            InputSource::Indicator => {
                let p = obs
                    .indicator_m
                    .ok_or(PolicyError::Missing(Input::Indicator))?;
                let v = frame.to_obs(&Vector3::from(p));
                for (o, x) in out.iter_mut().zip(v.iter()) {
                    *o = *x as f32;
                }
                Ok(())
            }
        }
    }
}

fn state_field(
    f: StateField,
    robot: &RobotState,
    frame: &ObsFrame,
    obs: &Observation,
    arm: &Arm<ARM_DOF>,
    joint_vel_scale: f64,
) -> Result<[f64; 7], PolicyError> {
    let mut v = [0.0; 7];
    let j = &robot.joints;
    let r = robot.tcp.rotation.to_rotation_matrix();
    match f {
        StateField::JointPosNorm => {
            for (i, vi) in v.iter_mut().enumerate().take(ARM_DOF) {
                let (lo, hi) = (arm.lower[i], arm.upper[i]);
                *vi = if hi > lo {
                    2.0 * (j.q[i] - lo) / (hi - lo) - 1.0
                } else {
                    0.0
                };
            }
        }
        StateField::JointVel => {
            for (vi, qd) in v.iter_mut().zip(&j.qd) {
                *vi = qd * joint_vel_scale;
            }
        }
        StateField::TcpPos => {
            let p = frame.to_obs(&robot.tcp.translation.vector);
            v[..3].copy_from_slice(p.as_slice());
        }
        StateField::TcpQuatXyzw => {
            let q = robot.tcp.rotation.coords;
            let s = if q.w < 0.0 { -1.0 } else { 1.0 };
            v[..4].copy_from_slice(&[q.x * s, q.y * s, q.z * s, q.w * s]);
        }
        StateField::TcpRot6d => {
            let m = r.matrix();
            v[..6].copy_from_slice(&[
                m[(0, 0)],
                m[(1, 0)],
                m[(2, 0)],
                m[(0, 1)],
                m[(1, 1)],
                m[(2, 1)],
            ]);
        }
        StateField::TcpAxisAngle => {
            let a = robot.tcp.rotation.scaled_axis();
            v[..3].copy_from_slice(a.as_slice());
        }
        StateField::GripperWidth => v[0] = j.gripper_width_m,
        StateField::Indicator => {
            let p = obs
                .indicator_m
                .ok_or(PolicyError::Missing(Input::Indicator))?;
            v[..3].copy_from_slice(frame.to_obs(&Vector3::from(p)).as_slice());
        }
    }
    Ok(v)
}

struct PointsSpec<'a> {
    count: usize,
    channels: &'a [Channel],
    layout: PointLayout,
    resample: Resample,
    crop_radius_m: Option<f64>,
}

fn fill_points(
    cloud: &CloudRef,
    spec: &PointsSpec<'_>,
    frame: &ObsFrame,
    out: &mut [f32],
) -> Result<(), PolicyError> {
    let n = cloud.xyz_m.len();
    let count = spec.count;
    if cloud.rgb.len() != n {
        return Err(PolicyError::BadInput(format!(
            "cloud has {n} points but {} colours",
            cloud.rgb.len()
        )));
    }
    if n == 0 {
        return Err(PolicyError::BadInput("cloud is empty".into()));
    }
    let origin = frame.origin_m.map(|v| v as f32);
    // Which points are kept: all, or those within the crop radius of the origin (a first pass
    // counts them, so no per-step allocation is needed).
    let r2 = spec.crop_radius_m.map(|r| (r * r) as f32);
    let kept = |p: &[f32; 3]| {
        r2.is_none_or(|r2| {
            let d = [p[0] - origin.x, p[1] - origin.y, p[2] - origin.z];
            d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= r2
        })
    };
    let mut m = n;
    if r2.is_some() {
        // One pass checks every point (a NaN would silently fall outside the crop) and counts
        // the kept ones.
        m = 0;
        for (i, p) in cloud.xyz_m.iter().enumerate() {
            if !p.iter().all(|v| v.is_finite()) {
                return Err(PolicyError::BadInput(format!(
                    "cloud point {i} is not finite"
                )));
            }
            m += usize::from(kept(p));
        }
        if m == 0 {
            return Err(PolicyError::BadInput(format!(
                "no cloud point within crop_radius_m {} m of the observation origin",
                spec.crop_radius_m.unwrap_or_default()
            )));
        }
    }
    if spec.resample == Resample::Exact && m != count {
        return Err(PolicyError::BadInput(format!(
            "cloud has {m} points{}, the policy takes exactly {count}",
            if r2.is_some() { " within the crop" } else { "" }
        )));
    }
    let c = spec.channels.len();
    let scale = frame.scale as f32;
    // Output slot k takes the kept point of ordinal k * m / count (evenly spaced; the identity
    // when m == count), so kept point j fills slots ceil(j * count / m) .. ceil((j+1) * count / m).
    let mut j = 0usize;
    for (src, p) in cloud.xyz_m.iter().enumerate() {
        if !kept(p) {
            continue;
        }
        let k0 = (j * count).div_ceil(m);
        let k1 = ((j + 1) * count).div_ceil(m).min(count);
        j += 1;
        if k0 >= k1 {
            continue;
        }
        if !p.iter().all(|v| v.is_finite()) {
            return Err(PolicyError::BadInput(format!(
                "cloud point {src} is not finite"
            )));
        }
        let col = cloud.rgb[src];
        for k in k0..k1 {
            for (ci, ch) in spec.channels.iter().enumerate() {
                let v = match ch {
                    Channel::X => (p[0] - origin.x) * scale,
                    Channel::Y => (p[1] - origin.y) * scale,
                    Channel::Z => (p[2] - origin.z) * scale,
                    Channel::R => col[0] as f32 / 255.0,
                    Channel::G => col[1] as f32 / 255.0,
                    Channel::B => col[2] as f32 / 255.0,
                };
                let idx = match spec.layout {
                    PointLayout::PointsChannels => k * c + ci,
                    PointLayout::ChannelsPoints => ci * count + k,
                };
                out[idx] = v;
            }
        }
    }
    Ok(())
}
