//! Where each camera's optical frame is in `panda_link0`: TF first, then the configured fallback
//! pose for that camera's frame, else the message is dropped (unknown frame).

use crate::tf::TfBuffer;
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};

/// `base_T_frame` from `[x, y, z, qx, qy, qz, qw]`, or why not.
pub fn pose_from_xyz_quat(v: &[f64]) -> Result<Isometry3<f64>, String> {
    let [x, y, z, qx, qy, qz, qw] = v else {
        return Err(format!(
            "a pose has 7 numbers (x y z qx qy qz qw), got {}",
            v.len()
        ));
    };
    if !v.iter().all(|c| c.is_finite()) {
        return Err(format!("pose {v:?} is not finite"));
    }
    let q = Quaternion::new(*qw, *qx, *qy, *qz);
    if (q.norm() - 1.0).abs() > 1e-3 {
        return Err(format!("pose {v:?}: quaternion norm {} is not 1", q.norm()));
    }
    Ok(Isometry3::from_parts(
        Translation3::new(*x, *y, *z),
        UnitQuaternion::from_quaternion(q),
    ))
}

/// Where an extrinsic came from (reported once per camera and source change).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    Tf,
    Fallback,
}

/// One camera's fallback: the optical frame it is for and its pose in the base frame.
#[derive(Debug, Clone)]
pub struct Fallback {
    pub frame: String,
    pub base_t_frame: Isometry3<f64>,
}

/// `base_T_frame` for a message of one camera stamped in `frame`.
pub fn resolve(
    tf: &TfBuffer,
    base: &str,
    frame: &str,
    fallback: Option<&Fallback>,
) -> Result<(Isometry3<f64>, Source), String> {
    let frame = frame.trim_start_matches('/');
    match tf.lookup(base, frame) {
        Ok(iso) => Ok((iso, Source::Tf)),
        Err(e) => match fallback {
            Some(f) if f.frame.trim_start_matches('/') == frame => {
                Ok((f.base_t_frame, Source::Fallback))
            }
            Some(f) => Err(format!(
                "unknown frame `{frame}` (no TF {base} <- {frame}: {e}; the fallback pose is for `{}`)",
                f.frame
            )),
            None => Err(format!(
                "unknown frame `{frame}` (no TF {base} <- {frame}: {e}; no fallback pose configured)"
            )),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;
    use twinloop_msgs::{Header, TFMessage, Transform, TransformStamped};

    fn msg(parent: &str, child: &str, iso: Isometry3<f64>) -> TFMessage {
        TFMessage {
            transforms: vec![TransformStamped {
                header: Header::new(0, parent),
                child_frame_id: child.into(),
                transform: Transform::from_isometry(&iso),
            }],
        }
    }

    const CAM: &str = "camera_top_color_optical_frame";

    #[test]
    fn tf_wins_over_fallback_and_moving_the_frame_moves_the_pose() {
        let fallback = Fallback {
            frame: CAM.into(),
            base_t_frame: Isometry3::translation(9.0, 9.0, 9.0),
        };
        let mut tf = TfBuffer::default();
        let (iso, src) = resolve(&tf, "panda_link0", CAM, Some(&fallback)).unwrap();
        assert_eq!((iso, src), (fallback.base_t_frame, Source::Fallback));

        // A chain base -> camera_link -> optical, as realsense's URDF publishes it.
        let base_link = Isometry3::new(Vector3::new(0.5, 0.0, 1.2), Vector3::new(0.0, 0.3, 0.0));
        let link_opt = Isometry3::new(Vector3::zeros(), Vector3::new(-1.2, 0.0, -1.57));
        tf.insert(&msg("panda_link0", "camera_top_link", base_link));
        tf.insert(&msg("camera_top_link", CAM, link_opt));
        let (iso, src) = resolve(&tf, "/panda_link0", &format!("/{CAM}"), Some(&fallback)).unwrap();
        assert_eq!(src, Source::Tf);
        assert!((iso.to_homogeneous() - (base_link * link_opt).to_homogeneous()).norm() < 1e-12);

        // /tf moves the camera link 10 cm: the resolved pose moves with it.
        let moved = Isometry3::translation(0.1, 0.0, 0.0) * base_link;
        tf.insert(&msg("panda_link0", "camera_top_link", moved));
        let (iso2, _) = resolve(&tf, "panda_link0", CAM, None).unwrap();
        let d = iso2.translation.vector - iso.translation.vector;
        assert!((d - Vector3::new(0.1, 0.0, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn unknown_frames_are_refused_with_the_reason() {
        let tf = TfBuffer::default();
        let e = resolve(&tf, "panda_link0", "mystery", None).unwrap_err();
        assert!(e.contains("`mystery`") && e.contains("no fallback"), "{e}");
        let fb = Fallback {
            frame: CAM.into(),
            base_t_frame: Isometry3::identity(),
        };
        let e = resolve(&tf, "panda_link0", "mystery", Some(&fb)).unwrap_err();
        assert!(e.contains(CAM), "{e}");
        // A tree that does not reach the base is unknown too, even if TF knows the frame.
        let mut tf = TfBuffer::default();
        tf.insert(&msg("world", "mystery", Isometry3::identity()));
        assert!(resolve(&tf, "panda_link0", "mystery", None).is_err());
    }

    #[test]
    fn poses_must_be_finite_unit_quaternions() {
        assert!(pose_from_xyz_quat(&[0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]).is_ok());
        assert!(pose_from_xyz_quat(&[f64::NAN, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]).is_err());
        assert!(pose_from_xyz_quat(&[0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 2.0]).is_err());
        assert!(pose_from_xyz_quat(&[0.0; 6]).is_err());
    }
}
