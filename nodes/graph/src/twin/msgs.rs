//! Twin state <-> ROS messages. Pure functions: no DDS, nothing here panics on bad input.

use crate::BASE_FRAME;
use nalgebra::Isometry3;
use twinloop_msgs::*;
use twinloop_twin::camera::RgbdFrame;
use twinloop_twin::objects::PartKind;
use twinloop_twin::world::{JointState as TwinJointState, PartBox, ARM_DOF};
use twinloop_twin::{CameraConfig, Intrinsics};

pub use crate::interfaces::camera::optical_frame;

pub fn joint_state(stamp_ns: i64, s: &TwinJointState) -> JointState {
    JointState {
        header: Header::new(stamp_ns, ""),
        name: s.names.clone(),
        position: s.position.clone(),
        velocity: s.velocity.clone(),
        effort: vec![],
    }
}

fn transform(stamp_ns: i64, parent: &str, child: &str, iso: &Isometry3<f64>) -> TransformStamped {
    TransformStamped {
        header: Header::new(stamp_ns, parent),
        child_frame_id: child.to_string(),
        transform: Transform::from_isometry(iso),
    }
}

/// `<gripper>/joint_states`: both finger joints at half the opening.
pub fn gripper_joint_state(stamp_ns: i64, fingers: &[String; 2], width_m: f64) -> JointState {
    JointState {
        header: Header::new(stamp_ns, ""),
        name: fingers.to_vec(),
        position: vec![width_m / 2.0; 2],
        velocity: vec![],
        effort: vec![],
    }
}

/// `~/controller_state` as a position-interface joint_trajectory_controller fills it: the
/// reference it plays, the measured state, their difference, and the reference as output.
pub fn controller_state(
    stamp_ns: i64,
    names: &[String],
    desired: &twinloop_robot::jtc::JointPoint,
    measured: &TwinJointState,
) -> JointTrajectoryControllerState {
    let n = names.len();
    let take = |v: &[f64]| v.iter().take(n).copied().collect::<Vec<f64>>();
    let reference = JointTrajectoryPoint {
        positions: take(&desired.positions),
        velocities: take(&desired.velocities),
        ..Default::default()
    };
    let feedback = JointTrajectoryPoint {
        positions: take(&measured.position),
        velocities: take(&measured.velocity),
        ..Default::default()
    };
    let diff = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x - y).collect::<Vec<f64>>();
    let error = JointTrajectoryPoint {
        positions: diff(&reference.positions, &feedback.positions),
        velocities: diff(&reference.velocities, &feedback.velocities),
        ..Default::default()
    };
    JointTrajectoryControllerState {
        header: Header::new(stamp_ns, ""),
        joint_names: names.to_vec(),
        output: reference.clone(),
        reference,
        feedback,
        error,
        speed_scaling_factor: 1.0,
        ..Default::default()
    }
}

/// Every link in `panda_link0` (the base itself left out: a frame cannot be its own child).
pub fn link_tf(stamp_ns: i64, links: &[(String, Isometry3<f64>)]) -> TFMessage {
    TFMessage {
        transforms: links
            .iter()
            .filter(|(name, _)| name != BASE_FRAME)
            .map(|(name, iso)| transform(stamp_ns, BASE_FRAME, name, iso))
            .collect(),
    }
}

/// The cameras' optical frames, one latched TFMessage.
pub fn camera_tf_static(rig: &[CameraConfig], stamp_ns: i64) -> TFMessage {
    TFMessage {
        transforms: rig
            .iter()
            .map(|c| transform(stamp_ns, BASE_FRAME, &optical_frame(&c.name), &c.pose()))
            .collect(),
    }
}

/// Pinhole CameraInfo (no distortion: the renderer is an ideal pinhole).
pub fn camera_info(header: Header, k: &Intrinsics) -> CameraInfo {
    let (fx, fy, cx, cy) = (k.fx, k.fy, k.cx, k.cy);
    CameraInfo {
        header,
        height: k.height,
        width: k.width,
        distortion_model: "plumb_bob".into(),
        d: vec![0.0; 5],
        k: k.k(),
        r: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        p: [fx, 0.0, cx, 0.0, 0.0, fy, cy, 0.0, 0.0, 0.0, 1.0, 0.0],
        ..Default::default()
    }
}

/// rgb8 color and 16UC1 (little-endian millimetres) aligned depth.
pub fn images(header: Header, f: RgbdFrame) -> (Image, Image) {
    // 16UC1 little-endian, as is_bigendian = 0 says (a loop over fixed pairs vectorises).
    let mut depth_le = vec![0u8; f.depth_mm.len() * 2];
    for (o, d) in depth_le.chunks_exact_mut(2).zip(&f.depth_mm) {
        o.copy_from_slice(&d.to_le_bytes());
    }
    let color = Image {
        header: header.clone(),
        height: f.height,
        width: f.width,
        encoding: "rgb8".into(),
        is_bigendian: 0,
        step: f.width * 3,
        data: f.rgb,
    };
    let depth = Image {
        header,
        height: f.height,
        width: f.width,
        encoding: "16UC1".into(),
        is_bigendian: 0,
        step: f.width * 2,
        data: depth_le,
    };
    (color, depth)
}

/// The 12 edges of a box whose corner `k` has sign bit 0/1/2 along x/y/z: corner pairs that
/// differ in exactly one bit. A box marker's LINE_LIST holds them in this order.
pub fn box_edges() -> impl Iterator<Item = (usize, usize)> {
    (0..8usize).flat_map(|i| {
        [1usize, 2, 4]
            .into_iter()
            .filter(move |b| i & b == 0)
            .map(move |b| (i, i | b))
    })
}

pub fn gapart_markers(stamp_ns: i64, boxes: &[PartBox]) -> MarkerArray {
    let markers = boxes
        .iter()
        .enumerate()
        .map(|(i, b)| {
            let (ns, color) = match b.kind {
                PartKind::Drawer => ("drawer", [0.2, 0.5, 0.9]),
                PartKind::Door => ("door", [0.3, 0.8, 0.4]),
                PartKind::Handle => ("handle", [1.0, 0.8, 0.1]),
            };
            let p = |k: usize| {
                let c = b.corners_base_m[k];
                Point {
                    x: c[0],
                    y: c[1],
                    z: c[2],
                }
            };
            Marker {
                header: Header::new(stamp_ns, BASE_FRAME),
                ns: ns.into(),
                id: i as i32,
                type_: Marker::LINE_LIST,
                action: Marker::ADD,
                pose: Pose::default(),
                scale: Vector3 {
                    x: 0.004,
                    ..Default::default()
                },
                color: ColorRGBA {
                    r: color[0],
                    g: color[1],
                    b: color[2],
                    a: 1.0,
                },
                points: box_edges().flat_map(|(a, c)| [p(a), p(c)]).collect(),
                text: b.name.clone(),
                ..Default::default()
            }
        })
        .collect();
    MarkerArray { markers }
}

/// One articulation axis in `panda_link0`: a point on the axis and the unit direction of
/// positive (opening) motion.
#[derive(Clone, Debug, PartialEq)]
pub struct JointAxis {
    pub name: String,
    pub revolute: bool,
    pub origin_m: [f64; 3],
    pub axis: [f64; 3],
}

/// Length of the joint arrows on `/twin/gaparts` (display only: readers normalise).
pub const JOINT_ARROW_M: f64 = 0.15;

/// The object's joints as ARROW markers in namespace `joint`: `points` = [origin, origin +
/// 0.15 m x axis], `text` = the joint name (as on `/twin/object_joint_states`).
pub fn joint_markers(stamp_ns: i64, joints: &[JointAxis]) -> Vec<Marker> {
    joints
        .iter()
        .enumerate()
        .map(|(i, j)| {
            let pt = |s: f64| Point {
                x: j.origin_m[0] + s * j.axis[0],
                y: j.origin_m[1] + s * j.axis[1],
                z: j.origin_m[2] + s * j.axis[2],
            };
            let color = if j.revolute {
                [0.9, 0.2, 0.8]
            } else {
                [0.9, 0.3, 0.2]
            };
            Marker {
                header: Header::new(stamp_ns, BASE_FRAME),
                ns: "joint".into(),
                id: i as i32,
                type_: Marker::ARROW,
                action: Marker::ADD,
                pose: Pose::default(),
                // ARROW with points: shaft diameter, head diameter, head length.
                scale: Vector3 {
                    x: 0.008,
                    y: 0.016,
                    z: 0.03,
                },
                color: ColorRGBA {
                    r: color[0],
                    g: color[1],
                    b: color[2],
                    a: 1.0,
                },
                points: vec![pt(0.0), pt(JOINT_ARROW_M)],
                text: j.name.clone(),
                ..Default::default()
            }
        })
        .collect()
}

/// Positions of `names` in a message's name/value lists.
pub fn pick(
    names: &[String],
    have: &[String],
    values: &[f64],
    what: &str,
) -> Result<Vec<f64>, String> {
    if have.len() != values.len() {
        return Err(format!(
            "{what}: {} names but {} values",
            have.len(),
            values.len()
        ));
    }
    names
        .iter()
        .map(|n| {
            let i = have
                .iter()
                .position(|h| h == n)
                .ok_or_else(|| format!("{what}: joint {n} missing (have {have:?})"))?;
            Ok(values[i])
        })
        .collect()
}

/// The last point of an arm trajectory, reordered to `arm_names`; velocities optional.
pub fn arm_command(
    m: &JointTrajectory,
    arm_names: &[String],
) -> Result<(Vec<f64>, Vec<f64>), String> {
    let pt = m.points.last().ok_or("trajectory has no points")?;
    let q = pick(arm_names, &m.joint_names, &pt.positions, "positions")?;
    let qd = if pt.velocities.is_empty() {
        vec![]
    } else {
        pick(arm_names, &m.joint_names, &pt.velocities, "velocities")?
    };
    Ok((q, qd))
}

/// Gripper width from a finger trajectory: the sum of both fingers' openings (twice the one
/// given when only one finger is named).
pub fn gripper_width(m: &JointTrajectory, finger_names: &[String; 2]) -> Result<f64, String> {
    let pt = m.points.last().ok_or("trajectory has no points")?;
    if m.joint_names.len() != pt.positions.len() {
        return Err("joint_names and positions differ in length".into());
    }
    let found: Vec<f64> = finger_names
        .iter()
        .filter_map(|n| m.joint_names.iter().position(|h| h == n))
        .map(|i| pt.positions[i])
        .collect();
    let w = match found.as_slice() {
        [a, b] => a + b,
        [a] => 2.0 * a,
        _ => {
            return Err(format!(
                "no finger joint {finger_names:?} in {:?}",
                m.joint_names
            ))
        }
    };
    if w.is_finite() {
        Ok(w)
    } else {
        Err("non-finite finger position".into())
    }
}

/// Twin mode: the real arm's 7 joints (plus both fingers when the message has them).
pub fn mirror_positions(
    m: &JointState,
    arm_names: &[String],
    finger_names: &[String; 2],
) -> Result<Vec<f64>, String> {
    let mut q = pick(arm_names, &m.name, &m.position, "joint_states")?;
    if let Ok(f) = pick(finger_names, &m.name, &m.position, "joint_states") {
        q.extend(f);
    }
    debug_assert!(q.len() == ARM_DOF || q.len() == ARM_DOF + 2);
    Ok(q)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn box_has_twelve_unit_edges() {
        let e: Vec<_> = box_edges().collect();
        assert_eq!(e.len(), 12);
        assert!(e.iter().all(|(a, b)| (a ^ b).count_ones() == 1));
    }

    #[test]
    fn commands_reorder_and_reject() {
        let names: Vec<String> = (1..=7).map(|i| format!("panda_joint{i}")).collect();
        let mut rev = names.clone();
        rev.reverse();
        let m = JointTrajectory {
            joint_names: rev,
            points: vec![JointTrajectoryPoint {
                positions: (0..7).map(f64::from).collect(),
                ..Default::default()
            }],
            ..Default::default()
        };
        let (q, qd) = arm_command(&m, &names).unwrap();
        assert_eq!(q, vec![6.0, 5.0, 4.0, 3.0, 2.0, 1.0, 0.0]);
        assert!(qd.is_empty());
        assert!(arm_command(&JointTrajectory::default(), &names).is_err());
        let fingers = [
            "panda_finger_joint1".to_string(),
            "panda_finger_joint2".to_string(),
        ];
        let g = JointTrajectory {
            joint_names: fingers.to_vec(),
            points: vec![JointTrajectoryPoint {
                positions: vec![0.01, 0.02],
                ..Default::default()
            }],
            ..Default::default()
        };
        assert!((gripper_width(&g, &fingers).unwrap() - 0.03).abs() < 1e-12);
    }
}
