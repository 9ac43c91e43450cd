//! Pose arithmetic in the handle's canonical frame and along the part's joint.

use super::part::PartJoint;
use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};

/// TCP pose in the handle frame for a tilt about the handle's long axis (y) and a finger
/// direction: untilted, TCP z = -x_h (approach against the outward normal), TCP y = flip z_h.
pub(super) fn grasp_in_handle(tilt: f64, flip: f64, depth_m: f64) -> Isometry3<f64> {
    let z = -Vector3::x();
    let y = Vector3::z() * flip;
    let r0 = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
        Matrix3::from_columns(&[y.cross(&z), y, z]),
    ));
    let r = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), tilt) * r0;
    Isometry3::from_parts(Translation3::new(-depth_m, 0.0, 0.0), r)
}

/// The rigid motion of the part when its joint moves by `dq` (from its current position).
pub(super) fn joint_motion(joint: &PartJoint, dq: f64) -> Isometry3<f64> {
    if joint.revolute {
        let r = UnitQuaternion::from_axis_angle(&joint.axis, dq);
        let o = joint.origin_m.coords;
        Isometry3::from_parts(Translation3::from(o - r * o), r)
    } else {
        Isometry3::from_parts(
            Translation3::from(joint.axis.into_inner() * dq),
            UnitQuaternion::identity(),
        )
    }
}

/// `pose` moved `m` back along its own z (the approach direction): the stand-off in front of
/// a grasp, the retreat from a release.
pub(super) fn backed_off(pose: &Isometry3<f64>, m: f64) -> Isometry3<f64> {
    pose * Translation3::new(0.0, 0.0, -m)
}

/// Moves `from` toward `to` by at most `max_m` and `max_rad`.
pub(super) fn step_toward(
    from: &Isometry3<f64>,
    to: &Isometry3<f64>,
    max_m: f64,
    max_rad: f64,
) -> Isometry3<f64> {
    let d = to.translation.vector - from.translation.vector;
    let p = if d.norm() > max_m {
        from.translation.vector + d * (max_m / d.norm())
    } else {
        to.translation.vector
    };
    let angle = from.rotation.angle_to(&to.rotation);
    let r = if angle > max_rad {
        from.rotation
            .try_slerp(&to.rotation, max_rad / angle, 1e-9)
            .unwrap_or(to.rotation)
    } else {
        to.rotation
    };
    Isometry3::from_parts(Translation3::from(p), r)
}

/// The pose a fraction `f` of the way from `a` to `b`.
pub(super) fn lerp(a: &Isometry3<f64>, b: &Isometry3<f64>, f: f64) -> Isometry3<f64> {
    let p = a.translation.vector.lerp(&b.translation.vector, f);
    let r = a
        .rotation
        .try_slerp(&b.rotation, f, 1e-9)
        .unwrap_or(b.rotation);
    Isometry3::from_parts(Translation3::from(p), r)
}

/// Distance and angle between two poses.
pub(super) fn dist(a: &Isometry3<f64>, b: &Isometry3<f64>) -> (f64, f64) {
    (
        (a.translation.vector - b.translation.vector).norm(),
        a.rotation.angle_to(&b.rotation),
    )
}

/// Whether `tcp` is on the straight line in from `standoff` to `grasp`, at least a quarter of
/// the way along (nearer the stand-off, the end of the approach decides), within `tol_m` of
/// the line and `tol_rad` of the grasp orientation.
pub(super) fn on_insert_line(
    tcp: &Isometry3<f64>,
    standoff: &Isometry3<f64>,
    grasp: &Isometry3<f64>,
    tol_m: f64,
    tol_rad: f64,
) -> bool {
    let (a, b) = (standoff.translation.vector, grasp.translation.vector);
    let ab = b - a;
    let f = (tcp.translation.vector - a).dot(&ab) / ab.norm_squared().max(1e-12);
    (0.25..=1.0).contains(&f)
        && (tcp.translation.vector - (a + ab * f)).norm() < tol_m
        && tcp.rotation.angle_to(&grasp.rotation) < tol_rad
}

/// Largest joint difference between two arm configurations, rad.
pub(super) fn max_joint_gap(a: &[f64; 7], b: &[f64; 7]) -> f64 {
    (0..7).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max)
}
