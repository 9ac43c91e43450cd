//! Camera configuration: pinhole intrinsics, optical-frame pose, range and depth noise.

use crate::TwinError;
use nalgebra::{Isometry3, Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

/// The fusion crate's pinhole intrinsics, in CameraInfo's convention: pixel (u, v) (integer
/// coordinates at pixel centres) is the ray ((u - cx) / fx, (v - cy) / fy, 1).
pub use twinloop_fusion::Intrinsics;

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DepthNoise {
    /// Depth noise standard deviation at 1 m; grows with z^2 as on stereo depth cameras.
    pub sigma_at_1m_m: f64,
    /// Probability that a pixel returns no depth (0).
    pub dropout_prob: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraConfig {
    pub name: String,
    pub intrinsics: Intrinsics,
    /// Optical frame position in `panda_link0`, metres.
    pub position_m: [f64; 3],
    /// Optical frame orientation in `panda_link0`, quaternion x, y, z, w.
    pub orientation_xyzw: [f64; 4],
    pub min_range_m: f64,
    pub max_range_m: f64,
    #[serde(default)]
    pub noise: Option<DepthNoise>,
}

impl CameraConfig {
    pub fn validate(&self) -> Result<(), TwinError> {
        let i = &self.intrinsics;
        let bad = |m: &str| Err(TwinError::Config(format!("camera {}: {m}", self.name)));
        if i.width == 0 || i.height == 0 || i.width > 1920 || i.height > 1080 {
            return bad("resolution must be 1..1920 x 1..1080");
        }
        if ![i.fx, i.fy, i.cx, i.cy].iter().all(|x| x.is_finite()) || i.fx <= 0.0 || i.fy <= 0.0 {
            return bad("intrinsics must be finite with fx, fy > 0");
        }
        if !self
            .position_m
            .iter()
            .chain(&self.orientation_xyzw)
            .all(|x| x.is_finite())
        {
            return bad("pose must be finite");
        }
        let qn: f64 = self
            .orientation_xyzw
            .iter()
            .map(|x| x * x)
            .sum::<f64>()
            .sqrt();
        if (qn - 1.0).abs() > 1e-3 {
            return bad("orientation_xyzw must be a unit quaternion");
        }
        if !(self.min_range_m >= 0.0
            && self.max_range_m > self.min_range_m
            && self.max_range_m <= 65.0)
        {
            return bad("need 0 <= min_range_m < max_range_m <= 65");
        }
        if let Some(n) = &self.noise {
            if !(n.sigma_at_1m_m >= 0.0
                && n.sigma_at_1m_m < 1.0
                && (0.0..=1.0).contains(&n.dropout_prob))
            {
                return bad("noise: sigma_at_1m_m in [0, 1), dropout_prob in [0, 1]");
            }
        }
        Ok(())
    }

    /// Optical frame pose in the base frame.
    pub fn pose(&self) -> Isometry3<f64> {
        let [x, y, z, w] = self.orientation_xyzw;
        Isometry3::from_parts(
            Translation3::new(self.position_m[0], self.position_m[1], self.position_m[2]),
            UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, x, y, z)),
        )
    }

    /// A camera at `eye` looking at `target` (optical frame, image "up" towards `up`).
    pub fn looking_at(
        name: &str,
        intrinsics: Intrinsics,
        eye: [f64; 3],
        target: [f64; 3],
        up: [f64; 3],
    ) -> CameraConfig {
        let q = optical_look_at(
            &Point3::from(eye),
            &Point3::from(target),
            &Vector3::from(up),
        );
        let c = q.coords;
        CameraConfig {
            name: name.into(),
            intrinsics,
            position_m: eye,
            orientation_xyzw: [c.x, c.y, c.z, c.w],
            min_range_m: 0.1,
            max_range_m: 10.0,
            noise: None,
        }
    }
}

/// Rotation of an optical frame at `eye` with z towards `target` and -y towards `up`.
pub fn optical_look_at(
    eye: &Point3<f64>,
    target: &Point3<f64>,
    up: &Vector3<f64>,
) -> UnitQuaternion<f64> {
    let z = (target - eye).try_normalize(1e-12).unwrap_or(Vector3::x());
    let mut x = z.cross(up);
    if x.norm() < 1e-9 {
        // Looking along `up`: pick any perpendicular image x axis.
        x = z.cross(&Vector3::x());
    }
    let x = x.normalize();
    let y = z.cross(&x);
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(Matrix3::from_columns(
        &[x, y, z],
    )))
}
