//! `policy.toml`: everything needed to build a policy's inputs and read its output.
//!
//! Frames: all positions are in `panda_link0`, translated by [`ObservationConfig::origin`] and
//! multiplied by `position_scale`; rotations keep the base axes. The output position is read
//! back through the inverse of the same map.

use crate::PolicyError;
use serde::{Deserialize, Serialize};
use std::path::Path;

pub const BASE_FRAME: &str = "panda_link0";
pub const MANIFEST_FILE: &str = "policy.toml";

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    pub name: String,
    /// Free text: where the policy comes from (training run, fixture script).
    #[serde(default)]
    pub description: String,
    pub control_rate_hz: f64,
    /// Inputs older than this at `step(now)` are stale.
    pub max_input_age_s: f64,
    pub observation: ObservationConfig,
    pub policy: PolicyKind,
    pub output: OutputConfig,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case", tag = "kind")]
pub enum PolicyKind {
    /// A network in `model` (relative to the package directory) with these inputs and output.
    Onnx {
        model: String,
        inputs: Vec<InputSpec>,
        output: TensorSpec,
    },
    /// The scripted part-canonicalised expert; reads the privileged part state.
    Expert(crate::expert::ExpertConfig),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Origin {
    /// `panda_link0` itself.
    Base,
    /// The point indicator (fixed for the episode, so the frame does not move).
    Indicator,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObservationConfig {
    /// Must be `panda_link0`: observations arrive in the base frame.
    pub frame: String,
    pub origin: Origin,
    /// Positions (points, TCP, indicator, output) are multiplied by this after centring.
    pub position_scale: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DType {
    F32,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TensorSpec {
    pub name: String,
    pub dtype: DType,
    pub shape: Vec<usize>,
}

impl TensorSpec {
    pub fn len(&self) -> usize {
        self.shape.iter().product()
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InputSpec {
    pub name: String,
    pub dtype: DType,
    pub shape: Vec<usize>,
    pub source: InputSource,
}

impl InputSpec {
    pub fn tensor(&self) -> TensorSpec {
        TensorSpec {
            name: self.name.clone(),
            dtype: self.dtype,
            shape: self.shape.clone(),
        }
    }

    /// Why the source cannot fill this input as declared, if it cannot.
    fn check(&self) -> Result<(), String> {
        let name = &self.name;
        match &self.source {
            InputSource::Points {
                count,
                channels,
                camera_px,
                crop_radius_m,
                ..
            } => {
                if crop_radius_m.is_some_and(|r| !(r.is_finite() && r > 0.0)) {
                    return Err(format!(
                        "input `{name}`: crop_radius_m {} must be a finite distance > 0 m",
                        crop_radius_m.unwrap_or_default()
                    ));
                }
                if *count == 0 || channels.is_empty() {
                    return Err(format!("input `{name}`: count and channels must be > 0"));
                }
                if camera_px.is_some_and(|p| p.iter().any(|v| !CAMERA_PX.contains(v))) {
                    return Err(format!(
                        "input `{name}`: camera_px {:?} must be [width, height], 16-4096 px each",
                        camera_px.unwrap_or_default()
                    ));
                }
            }
            InputSource::State {
                fields,
                joint_vel_scale,
            } => {
                if fields.is_empty() || !joint_vel_scale.is_finite() {
                    return Err(format!(
                        "input `{name}`: fields must not be empty, joint_vel_scale finite"
                    ));
                }
            }
            InputSource::Indicator => {}
        }
        let t = self.tensor();
        if t.len() != self.source.len() {
            let needs = format!("its source builds {}", self.source.len());
            return Err(shape_mismatch("input", &t, &needs));
        }
        Ok(())
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Channel {
    X,
    Y,
    Z,
    /// Colour channels in [0, 1] (8-bit value / 255).
    R,
    G,
    B,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PointLayout {
    /// `[.., count, channels]` (PyTorch code usually transposes inside the model).
    PointsChannels,
    /// `[.., channels, count]`.
    ChannelsPoints,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Resample {
    /// The cloud must hold exactly `count` points (the fusion node samples them).
    Exact,
    /// Evenly spaced indices: drops points when there are more, repeats when fewer.
    Stride,
}

/// Whether the fused cloud the model was trained on holds the robot's own points. The fusion
/// node's `self_filter` decides it; `twinloop demo` and `eval` set it from this.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RobotPoints {
    /// The arm and hand stay in the cloud (`self_filter` off).
    Kept,
    /// The self-filter removed them (`self_filter` on).
    Removed,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StateField {
    /// 7 values: 2 (q - lower) / (upper - lower) - 1 with the Panda limits.
    JointPosNorm,
    /// 7 values, rad/s times `joint_vel_scale`.
    JointVel,
    /// 3 values, observation frame.
    TcpPos,
    /// 4 values, x y z w, w >= 0.
    TcpQuatXyzw,
    /// 6 values: first two columns of the rotation matrix (column-major).
    TcpRot6d,
    /// 3 values: rotation vector (axis times angle, rad).
    TcpAxisAngle,
    /// 1 value, metres (both fingers together).
    GripperWidth,
    /// 3 values, observation frame.
    Indicator,
}

impl StateField {
    /// How many values it takes in the vector.
    // A fixed value count, never zero: an `is_empty` would always be false.
    #[allow(clippy::len_without_is_empty)]
    pub fn len(self) -> usize {
        match self {
            StateField::JointPosNorm | StateField::JointVel => 7,
            StateField::TcpPos | StateField::TcpAxisAngle | StateField::Indicator => 3,
            StateField::TcpQuatXyzw => 4,
            StateField::TcpRot6d => 6,
            StateField::GripperWidth => 1,
        }
    }
}

/// Accepted camera width and height (px) of a points source's `camera_px`.
pub const CAMERA_PX: std::ops::RangeInclusive<u32> = 16..=4096;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case", tag = "kind")]
pub enum InputSource {
    Points {
        count: usize,
        channels: Vec<Channel>,
        layout: PointLayout,
        resample: Resample,
        /// Absent: the model does not care (the launch file's default applies).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        robot: Option<RobotPoints>,
        /// Width and height (px) of the twin's cameras when the training clouds were rendered:
        /// `twinloop demo` and `eval` render at it. Absent: the launch file's.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        camera_px: Option<[u32; 2]>,
        /// Keep only the points within this distance (m, before `position_scale`) of the
        /// observation frame's origin, then resample those to `count`: with `origin =
        /// "indicator"` the network sees the target part's neighbourhood densely, and none of
        /// the scene farther away. Absent: the whole cloud.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        crop_radius_m: Option<f64>,
    },
    State {
        fields: Vec<StateField>,
        #[serde(default = "one")]
        joint_vel_scale: f64,
    },
    Indicator,
}

fn one() -> f64 {
    1.0
}

impl InputSource {
    /// Number of values this source writes (per batch element).
    pub fn len(&self) -> usize {
        match self {
            InputSource::Points {
                count, channels, ..
            } => count * channels.len(),
            InputSource::State { fields, .. } => fields.iter().map(|f| f.len()).sum(),
            InputSource::Indicator => 3,
        }
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PoseMode {
    /// The target pose itself (observation frame).
    Absolute,
    /// Added to the current TCP pose: position offset, rotation applied on the left (base axes).
    Delta,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RotationRepr {
    AxisAngle,
    QuatXyzw,
    Rot6d,
}

impl RotationRepr {
    /// How many values it takes in the vector.
    // A fixed value count, never zero: an `is_empty` would always be false.
    #[allow(clippy::len_without_is_empty)]
    pub fn len(self) -> usize {
        match self {
            RotationRepr::AxisAngle => 3,
            RotationRepr::QuatXyzw => 4,
            RotationRepr::Rot6d => 6,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GripperRepr {
    /// One value: opening of both fingers, metres.
    Width,
    /// Two values: each finger's position, metres (width = sum).
    Fingers,
}

impl GripperRepr {
    /// How many values it takes in the vector.
    // A fixed value count, never zero: an `is_empty` would always be false.
    #[allow(clippy::len_without_is_empty)]
    pub fn len(self) -> usize {
        match self {
            GripperRepr::Width => 1,
            GripperRepr::Fingers => 2,
        }
    }
}

/// How the output vector `[position(3), rotation(k), gripper(1|2)]` is read.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputConfig {
    pub pose: PoseMode,
    pub rotation: RotationRepr,
    pub gripper: GripperRepr,
    pub clip: ClipConfig,
}

impl OutputConfig {
    pub fn len(&self) -> usize {
        3 + self.rotation.len() + self.gripper.len()
    }
    pub fn is_empty(&self) -> bool {
        false
    }
}

/// Bounds every decoded action is clipped to (all in `panda_link0`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClipConfig {
    pub position_min_m: [f64; 3],
    pub position_max_m: [f64; 3],
    /// Largest distance of the target from the current TCP, metres.
    pub max_step_m: f64,
    /// Largest rotation of the target from the current TCP, rad.
    pub max_step_rad: f64,
    pub gripper_min_m: f64,
    pub gripper_max_m: f64,
}

impl Manifest {
    pub fn from_toml_str(text: &str) -> Result<Manifest, PolicyError> {
        let m: Manifest =
            toml::from_str(text).map_err(|e| PolicyError::Manifest(format!("{e}")))?;
        m.validate()?;
        Ok(m)
    }

    /// The point-cloud input, if the policy reads one.
    pub fn points_input(&self) -> Option<&InputSource> {
        match &self.policy {
            PolicyKind::Onnx { inputs, .. } => inputs
                .iter()
                .map(|i| &i.source)
                .find(|s| matches!(s, InputSource::Points { .. })),
            PolicyKind::Expert(_) => None,
        }
    }

    /// What the model wants of the fusion's self-filter (None: no preference or no cloud).
    pub fn robot_points(&self) -> Option<RobotPoints> {
        match self.points_input() {
            Some(InputSource::Points { robot, .. }) => *robot,
            _ => None,
        }
    }

    /// The fusion `self_filter` the model was trained with (None: no preference or no cloud).
    pub fn self_filter(&self) -> Option<bool> {
        self.robot_points().map(|r| r == RobotPoints::Removed)
    }

    /// The twin cameras' resolution the model's clouds were rendered at (None: no preference).
    pub fn camera_px(&self) -> Option<[u32; 2]> {
        match self.points_input() {
            Some(InputSource::Points { camera_px, .. }) => *camera_px,
            _ => None,
        }
    }

    pub fn from_dir(dir: &Path) -> Result<Manifest, PolicyError> {
        let path = dir.join(MANIFEST_FILE);
        let text = std::fs::read_to_string(&path)
            .map_err(|e| PolicyError::Io(format!("cannot read {}: {e}", path.display())))?;
        Manifest::from_toml_str(&text)
            .map_err(|e| PolicyError::Manifest(format!("{}: {e}", path.display())))
    }

    pub fn validate(&self) -> Result<(), PolicyError> {
        let bad = |m: String| Err(PolicyError::Manifest(m));
        let finite_pos = |x: f64| x.is_finite() && x > 0.0;
        if !(finite_pos(self.control_rate_hz) && self.control_rate_hz <= 1000.0) {
            return bad(format!(
                "control_rate_hz must be in (0, 1000], got {}",
                self.control_rate_hz
            ));
        }
        if !finite_pos(self.max_input_age_s) {
            return bad("max_input_age_s must be > 0".into());
        }
        if self.observation.frame != BASE_FRAME {
            return bad(format!(
                "observation.frame must be `{BASE_FRAME}`, got `{}`",
                self.observation.frame
            ));
        }
        if !finite_pos(self.observation.position_scale) {
            return bad("observation.position_scale must be > 0".into());
        }
        let c = &self.output.clip;
        let ordered = (0..3).all(|i| {
            c.position_min_m[i].is_finite()
                && c.position_max_m[i].is_finite()
                && c.position_min_m[i] <= c.position_max_m[i]
        });
        if !ordered {
            return bad("output.clip: position_min_m must be finite and <= position_max_m".into());
        }
        if !(finite_pos(c.max_step_m) && finite_pos(c.max_step_rad)) {
            return bad("output.clip: max_step_m and max_step_rad must be > 0".into());
        }
        if !(c.gripper_min_m.is_finite()
            && c.gripper_max_m.is_finite()
            && 0.0 <= c.gripper_min_m
            && c.gripper_min_m <= c.gripper_max_m)
        {
            return bad("output.clip: need 0 <= gripper_min_m <= gripper_max_m".into());
        }
        match &self.policy {
            PolicyKind::Onnx {
                model,
                inputs,
                output,
            } => {
                if model.is_empty() {
                    return bad("policy.model is empty".into());
                }
                if inputs.is_empty() {
                    return bad("policy.inputs is empty".into());
                }
                for (i, inp) in inputs.iter().enumerate() {
                    if inputs[..i].iter().any(|o| o.name == inp.name) {
                        return bad(format!("input `{}` is listed twice", inp.name));
                    }
                    inp.check().map_err(PolicyError::Manifest)?;
                }
                if output.len() != self.output.len() {
                    let o = &self.output;
                    let needs = format!(
                        "position + {:?} + {:?} needs {}",
                        o.rotation,
                        o.gripper,
                        o.len()
                    );
                    return bad(shape_mismatch("output", output, &needs));
                }
            }
            PolicyKind::Expert(cfg) => cfg.validate()?,
        }
        Ok(())
    }
}

/// "`kind` `name`: shape [..] holds N values but `needs`".
fn shape_mismatch(kind: &str, t: &TensorSpec, needs: &str) -> String {
    format!(
        "{kind} `{}`: shape {:?} holds {} values but {needs}",
        t.name,
        t.shape,
        t.len()
    )
}
