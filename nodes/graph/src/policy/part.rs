//! The expert's privileged part state, rebuilt from the twin's topics:
//! `/twin/task` (which part, handle and joint; limits; target motion), `/twin/gaparts` (box
//! LINE_LISTs and joint ARROWs) and `/twin/object_joint_states` (joint positions).
//!
//! The boxes arrive at the twin's marker rate (10 Hz by default) but the expert re-reads the
//! part every step, so each box snapshot is carried forward rigidly along its joint, from the
//! joint position at the snapshot's stamp (the twin publishes an object joint state with the
//! same stamp as every marker array) to the position at the step's `now`.

use crate::twin::msgs::box_edges;
use nalgebra::{Isometry3, Point3, Translation3, Unit, UnitQuaternion, Vector3};
use std::collections::VecDeque;
use twinloop_msgs::{JointState, Marker, MarkerArray, TaskInfo};
use twinloop_policy::{ExpertTask, PartBox, PartJoint, PartObservation};
use twinloop_twin::objects::PartFrame;

/// Object joint positions kept for matching snapshots (50 Hz x 5 s).
const JOINT_HISTORY: usize = 256;
const SNAPSHOTS: usize = 4;

#[derive(Debug, Clone, PartialEq)]
struct NamedBox {
    name: String,
    part: PartBox,
}

#[derive(Debug, Clone, PartialEq)]
struct JointArrow {
    name: String,
    origin_m: Point3<f64>,
    axis: Unit<Vector3<f64>>,
}

/// One `/twin/gaparts` message, parsed.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    stamp_ns: i64,
    boxes: Vec<NamedBox>,
    joints: Vec<JointArrow>,
}

fn finite_point(p: &twinloop_msgs::Point) -> Option<[f64; 3]> {
    [p.x, p.y, p.z]
        .iter()
        .all(|v| v.is_finite())
        .then_some([p.x, p.y, p.z])
}

/// The 8 corners back from a box LINE_LIST (edges in [`box_edges`] order).
fn box_of(m: &Marker) -> Result<PartBox, String> {
    if m.points.len() != 24 {
        return Err(format!("{} points, a box has 24", m.points.len()));
    }
    let mut c = [[0.0; 3]; 8];
    for (k, (a, b)) in box_edges().enumerate() {
        let pa = m.points.get(2 * k).and_then(finite_point);
        let pb = m.points.get(2 * k + 1).and_then(finite_point);
        match (pa, pb) {
            (Some(pa), Some(pb)) => {
                c[a] = pa;
                c[b] = pb;
            }
            _ => return Err("non-finite corner".into()),
        }
    }
    let f = PartFrame::from_corners(&c).map_err(|e| e.to_string())?;
    let finite = f.pose.translation.vector.iter().all(|v| v.is_finite())
        && f.pose.rotation.coords.iter().all(|v| v.is_finite());
    if !finite {
        return Err("degenerate box".into());
    }
    Ok(PartBox {
        pose: f.pose,
        size_m: f.size_m,
    })
}

fn arrow_of(m: &Marker) -> Result<JointArrow, String> {
    let (Some(a), Some(b)) = (
        m.points.first().and_then(finite_point),
        m.points.get(1).and_then(finite_point),
    ) else {
        return Err("a joint arrow needs 2 finite points".into());
    };
    let (a, b) = (Point3::from(a), Point3::from(b));
    let axis = Unit::try_new(b - a, 1e-9).ok_or("zero-length joint arrow")?;
    Ok(JointArrow {
        name: m.text.clone(),
        origin_m: a,
        axis,
    })
}

/// Parses the box and joint markers (frame `panda_link0`); malformed markers are skipped and
/// reported in the second value.
pub fn parse_gaparts(ma: &MarkerArray) -> (Snapshot, Vec<String>) {
    let mut snap = Snapshot {
        stamp_ns: ma
            .markers
            .first()
            .map(|m| m.header.stamp.as_nanos())
            .unwrap_or(0),
        boxes: vec![],
        joints: vec![],
    };
    let mut bad = vec![];
    for m in &ma.markers {
        let frame = m.header.frame_id.trim_start_matches('/');
        if !(frame.is_empty() || frame == crate::BASE_FRAME) {
            bad.push(format!("{} `{}`: frame {frame}", m.ns, m.text));
            continue;
        }
        match (m.ns.as_str(), m.type_) {
            ("joint", Marker::ARROW) => match arrow_of(m) {
                Ok(j) => snap.joints.push(j),
                Err(e) => bad.push(format!("joint `{}`: {e}", m.text)),
            },
            (_, Marker::LINE_LIST) => match box_of(m) {
                Ok(b) => snap.boxes.push(NamedBox {
                    name: m.text.clone(),
                    part: b,
                }),
                Err(e) => bad.push(format!("{} `{}`: {e}", m.ns, m.text)),
            },
            _ => {}
        }
    }
    (snap, bad)
}

fn expert_task(name: &str) -> Result<ExpertTask, String> {
    match name {
        "open_drawer" => Ok(ExpertTask::OpenDrawer),
        "close_drawer" => Ok(ExpertTask::CloseDrawer),
        "open_door" => Ok(ExpertTask::OpenDoor),
        "close_door" => Ok(ExpertTask::CloseDoor),
        _ => Err(format!("unknown task `{name}`")),
    }
}

/// The validated `/twin/task`.
#[derive(Debug, Clone, PartialEq)]
struct Task {
    info: TaskInfo,
    task: ExpertTask,
    revolute: bool,
}

/// The stamps of the object joint state and the box snapshot a part state is made of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PartInputs {
    pub joint_ns: i64,
    pub snapshot_ns: i64,
}

/// Collects the twin's part topics and builds [`PartObservation`]s at a given `now`. Messages
/// are kept as they come, whatever their order: a box snapshot or object joint state of a new
/// episode may arrive before its `/twin/task` (three writers, no order between them), and only
/// what is stamped at or after the task's episode start counts for it.
#[derive(Debug)]
pub struct PartTracker {
    /// How many box snapshots and object joint states are kept.
    keep: (usize, usize),
    task: Option<Task>,
    snapshots: VecDeque<Snapshot>,
    /// Object joint states: (stamp, names, positions), oldest first.
    joints: VecDeque<(i64, Vec<String>, Vec<f64>)>,
}

impl Default for PartTracker {
    fn default() -> Self {
        PartTracker::keeping(SNAPSHOTS, JOINT_HISTORY)
    }
}

impl PartTracker {
    /// A tracker keeping this many box snapshots and object joint states.
    pub fn keeping(snapshots: usize, joints: usize) -> PartTracker {
        PartTracker {
            keep: (snapshots.max(1), joints.max(1)),
            task: None,
            snapshots: VecDeque::new(),
            joints: VecDeque::new(),
        }
    }

    /// A new `/twin/task`. Returns true when it starts a new episode.
    pub fn on_task(&mut self, info: &TaskInfo) -> Result<bool, String> {
        let task = expert_task(&info.task)?;
        let revolute = match info.joint_type.as_str() {
            "revolute" => true,
            "prismatic" => false,
            t => return Err(format!("unknown joint_type `{t}`")),
        };
        if ![info.lower, info.upper, info.target_motion]
            .iter()
            .all(|v| v.is_finite())
        {
            return Err("non-finite limits or target motion".into());
        }
        let new = self.task.as_ref().map(|t| &t.info) != Some(info);
        self.task = Some(Task {
            info: info.clone(),
            task,
            revolute,
        });
        Ok(new)
    }

    /// Where the current episode starts: older messages belong to another one.
    fn episode_start_ns(&self) -> i64 {
        self.task
            .as_ref()
            .map_or(i64::MIN, |t| t.info.stamp.as_nanos())
    }

    pub fn on_gaparts(&mut self, ma: &MarkerArray) -> Vec<String> {
        let (snap, bad) = parse_gaparts(ma);
        if self
            .snapshots
            .back()
            .is_some_and(|s| s.stamp_ns > snap.stamp_ns)
        {
            // Time went back (a restarted sim): older snapshots are from another run.
            self.snapshots.clear();
        }
        self.snapshots.push_back(snap);
        while self.snapshots.len() > self.keep.0 {
            self.snapshots.pop_front();
        }
        bad
    }

    pub fn on_object_joints(&mut self, js: &JointState) -> Result<(), String> {
        if js.name.len() != js.position.len() {
            return Err(format!(
                "object joint state: {} names but {} positions",
                js.name.len(),
                js.position.len()
            ));
        }
        if let Some(t) = &self.task {
            match js.name.iter().position(|n| *n == t.info.joint) {
                None => {
                    return Err(format!(
                        "/twin/object_joint_states has no joint `{}`",
                        t.info.joint
                    ))
                }
                Some(k) if !js.position[k].is_finite() => {
                    return Err(format!(
                        "object joint `{}` position is not finite",
                        t.info.joint
                    ))
                }
                Some(_) => {}
            }
        }
        let stamp = js.header.stamp.as_nanos();
        if self.joints.back().is_some_and(|(s, _, _)| *s > stamp) {
            self.joints.clear();
        }
        self.joints
            .push_back((stamp, js.name.clone(), js.position.clone()));
        while self.joints.len() > self.keep.1 {
            self.joints.pop_front();
        }
        Ok(())
    }

    /// The part state at `now_ns` from the newest inputs stamped at or before it.
    pub fn observation(&self, now_ns: i64) -> Result<PartObservation, String> {
        self.observation_from(&self.inputs_at(now_ns)?)
    }

    /// Which inputs the part state at `now_ns` is made of: the newest object joint state and
    /// the newest box snapshot (with a joint state of its stamp) of the episode stamped at or
    /// before `now_ns`, else its oldest ones.
    pub fn inputs_at(&self, now_ns: i64) -> Result<PartInputs, String> {
        self.task.as_ref().ok_or("no /twin/task yet")?;
        let start = self.episode_start_ns();
        let episode: Vec<i64> = self
            .joints
            .iter()
            .map(|(s, _, _)| *s)
            .filter(|s| *s >= start && self.joint_at(*s).is_some())
            .collect();
        let joint_ns = *episode
            .iter()
            .rev()
            .find(|s| **s <= now_ns)
            .or(episode.first())
            .ok_or("no object joint state of this episode yet")?;
        let usable = |s: &&Snapshot| s.stamp_ns >= start && self.joint_at(s.stamp_ns).is_some();
        let snap = self
            .snapshots
            .iter()
            .rev()
            .filter(usable)
            .find(|s| s.stamp_ns <= now_ns)
            .or_else(|| self.snapshots.iter().rfind(usable))
            .ok_or("no GAPart markers of this episode matching an object joint state yet")?;
        Ok(PartInputs {
            joint_ns,
            snapshot_ns: snap.stamp_ns,
        })
    }

    /// The part state made of exactly these inputs (an error when one is not held).
    pub fn observation_from(&self, inputs: &PartInputs) -> Result<PartObservation, String> {
        let t = self.task.as_ref().ok_or("no /twin/task yet")?;
        let stamp_ns = inputs.joint_ns;
        let q = self
            .joint_at(stamp_ns)
            .ok_or_else(|| format!("no object joint state stamped {stamp_ns} ns"))?;
        let snap = self
            .snapshots
            .iter()
            .rev()
            .find(|s| s.stamp_ns == inputs.snapshot_ns)
            .ok_or_else(|| format!("no GAPart markers stamped {} ns", inputs.snapshot_ns))?;
        let q_snap = self.joint_at(snap.stamp_ns).unwrap_or(q);
        let find = |name: &str| {
            snap.boxes
                .iter()
                .find(|b| b.name == name)
                .map(|b| b.part)
                .ok_or_else(|| format!("no GAPart box `{name}` on /twin/gaparts"))
        };
        let part = find(&t.info.target_part)?;
        let handle = find(&t.info.handle)?;
        let arrow = snap
            .joints
            .iter()
            .find(|j| j.name == t.info.joint)
            .ok_or_else(|| format!("no joint arrow `{}` on /twin/gaparts", t.info.joint))?;
        let motion = joint_motion(t.revolute, arrow, q - q_snap);
        let carry = |b: PartBox| PartBox {
            pose: motion * b.pose,
            size_m: b.size_m,
        };
        Ok(PartObservation {
            stamp_s: stamp_ns as f64 * 1e-9,
            task: t.task,
            target_motion: t.info.target_motion,
            handle: carry(handle),
            part: carry(part),
            joint: PartJoint {
                revolute: t.revolute,
                axis: arrow.axis,
                origin_m: arrow.origin_m,
                position: q,
                lower: t.info.lower,
                upper: t.info.upper,
            },
        })
    }

    /// The task joint's position stamped exactly `stamp_ns` (finite, or none).
    fn joint_at(&self, stamp_ns: i64) -> Option<f64> {
        let name = &self.task.as_ref()?.info.joint;
        let (_, names, positions) = self.joints.iter().rev().find(|(s, _, _)| *s == stamp_ns)?;
        let k = names.iter().position(|n| n == name)?;
        positions.get(k).copied().filter(|q| q.is_finite())
    }
}

/// The rigid motion of a part when its joint moves by `delta` (m or rad).
fn joint_motion(revolute: bool, j: &JointArrow, delta: f64) -> Isometry3<f64> {
    if revolute {
        let o = Translation3::from(j.origin_m.coords);
        o * Isometry3::from_parts(
            Translation3::identity(),
            UnitQuaternion::from_axis_angle(&j.axis, delta),
        ) * o.inverse()
    } else {
        Isometry3::from_parts(
            Translation3::from(j.axis.into_inner() * delta),
            UnitQuaternion::identity(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::twin::msgs::{gapart_markers, joint_markers, JointAxis};
    use twinloop_msgs::Header;
    use twinloop_twin::objects::PartKind;
    use twinloop_twin::world::PartBox as TwinBox;

    fn twin_box(name: &str, kind: PartKind, pose: Isometry3<f64>, size: Vector3<f64>) -> TwinBox {
        let frame = PartFrame { pose, size_m: size };
        TwinBox {
            name: name.into(),
            kind,
            corners_base_m: frame.corners(),
            frame,
        }
    }

    fn task_info(joint_type: &str, task: &str) -> TaskInfo {
        TaskInfo {
            stamp: twinloop_msgs::Time::default(),
            episode: 1,
            object_id: "obj".into(),
            split: "train".into(),
            object_index: 0,
            seed: 0,
            task: task.into(),
            target_part: "door_0".into(),
            handle: "handle_0".into(),
            joint: "j0".into(),
            joint_type: joint_type.into(),
            lower: 0.0,
            upper: 1.5,
            target_motion: 0.53,
            ..Default::default()
        }
    }

    fn joints(stamp_ns: i64, q: f64) -> JointState {
        JointState {
            header: Header::new(stamp_ns, ""),
            name: vec!["j0".into()],
            position: vec![q],
            ..Default::default()
        }
    }

    /// A door hinged on a vertical axis at (0.5, 0.2, 0.3): the box snapshot at q = 0.1 is
    /// carried to q = 0.4 by rotating it 0.3 rad about the hinge.
    #[test]
    fn carries_boxes_along_a_revolute_joint() {
        let mut tr = PartTracker::default();
        assert!(tr.on_task(&task_info("revolute", "open_door")).unwrap());
        assert!(!tr.on_task(&task_info("revolute", "open_door")).unwrap());
        let hinge = Point3::new(0.5, 0.2, 0.3);
        let axis = Vector3::z_axis();
        let door_at = |q: f64| {
            let r = UnitQuaternion::from_axis_angle(&axis, q);
            let c = hinge + r * Vector3::new(0.0, -0.2, 0.0);
            Isometry3::from_parts(Translation3::from(c.coords), r)
        };
        let handle_at = |q: f64| door_at(q) * Isometry3::translation(0.02, -0.15, 0.0);
        let size = Vector3::new(0.02, 0.4, 0.5);
        let mut ma = gapart_markers(
            1_000,
            &[
                twin_box("door_0", PartKind::Door, door_at(0.1), size),
                twin_box("handle_0", PartKind::Handle, handle_at(0.1), size * 0.2),
            ],
        );
        ma.markers.extend(joint_markers(
            1_000,
            &[JointAxis {
                name: "j0".into(),
                revolute: true,
                origin_m: hinge.coords.into(),
                axis: axis.into_inner().into(),
            }],
        ));
        assert!(tr.on_gaparts(&ma).is_empty());
        tr.on_object_joints(&joints(1_000, 0.1)).unwrap();
        tr.on_object_joints(&joints(2_000, 0.4)).unwrap();
        let obs = tr.observation(2_500).unwrap();
        assert_eq!(obs.task, ExpertTask::OpenDoor);
        assert!((obs.joint.position - 0.4).abs() < 1e-12);
        assert!((obs.stamp_s - 2e-6).abs() < 1e-15);
        let want = handle_at(0.4);
        assert!((obs.handle.pose.translation.vector - want.translation.vector).norm() < 1e-9);
        assert!(obs.handle.pose.rotation.angle_to(&want.rotation) < 1e-9);
        assert!((obs.part.size_m - size).norm() < 1e-9);
        assert!((obs.joint.origin_m - hinge).norm() < 1e-12);
        // At now = 1500 only the q = 0.1 sample is old enough: no motion applied.
        let early = tr.observation(1_500).unwrap();
        assert!(
            (early.handle.pose.translation.vector - handle_at(0.1).translation.vector).norm()
                < 1e-9
        );
    }

    /// A step's inputs are named by stamp, and the same inputs give the same observation even
    /// after newer ones arrived (what `twinloop replay` relies on); unknown stamps are errors.
    #[test]
    fn observation_from_named_inputs() {
        let mut tr = PartTracker::keeping(2, 8);
        tr.on_task(&task_info("prismatic", "open_drawer")).unwrap();
        tr.on_gaparts(&drawer_markers(1_000));
        tr.on_object_joints(&joints(1_000, 0.0)).unwrap();
        tr.on_object_joints(&joints(2_000, 0.1)).unwrap();
        let took = tr.inputs_at(2_500).unwrap();
        assert_eq!(
            took,
            PartInputs {
                joint_ns: 2_000,
                snapshot_ns: 1_000
            }
        );
        let before = tr.observation_from(&took).unwrap();
        tr.on_gaparts(&drawer_markers(3_000));
        tr.on_object_joints(&joints(3_000, 0.2)).unwrap();
        assert_ne!(tr.inputs_at(3_000).unwrap(), took);
        let again = tr.observation_from(&took).unwrap();
        assert_eq!(again.handle.pose, before.handle.pose);
        assert!((again.handle.pose.translation.x - 0.1).abs() < 1e-12);
        let gone = PartInputs {
            joint_ns: 2_000,
            snapshot_ns: 999,
        };
        assert!(tr
            .observation_from(&gone)
            .unwrap_err()
            .contains("no GAPart markers stamped 999"));
        let gone = PartInputs {
            joint_ns: 1_500,
            snapshot_ns: 1_000,
        };
        assert!(tr
            .observation_from(&gone)
            .unwrap_err()
            .contains("no object joint state stamped"));
        // Kept: the newest 2 snapshots.
        tr.on_gaparts(&drawer_markers(4_000));
        tr.on_object_joints(&joints(4_000, 0.3)).unwrap();
        assert!(tr.observation_from(&took).is_err());
    }

    fn drawer_markers(stamp: i64) -> MarkerArray {
        let mut ma = gapart_markers(
            stamp,
            &[
                twin_box(
                    "door_0",
                    PartKind::Door,
                    Isometry3::identity(),
                    Vector3::repeat(0.1),
                ),
                twin_box(
                    "handle_0",
                    PartKind::Handle,
                    Isometry3::identity(),
                    Vector3::repeat(0.02),
                ),
            ],
        );
        ma.markers.extend(joint_markers(
            stamp,
            &[JointAxis {
                name: "j0".into(),
                revolute: false,
                origin_m: [0.0; 3],
                axis: [1.0, 0.0, 0.0],
            }],
        ));
        ma
    }

    /// A new episode's part messages count for it whether they arrive before or after its
    /// `/twin/task`; the previous episode's never do.
    #[test]
    fn episodes_are_told_apart_by_stamp_not_arrival() {
        let mut tr = PartTracker::default();
        tr.on_task(&task_info("prismatic", "open_drawer")).unwrap();
        tr.on_gaparts(&drawer_markers(1_000));
        tr.on_object_joints(&joints(1_000, 0.3)).unwrap();
        assert!(tr.observation(1_500).is_ok());
        // Episode 2 starts at 5000: its first joint state and boxes arrive before its task.
        tr.on_object_joints(&joints(5_000, 0.0)).unwrap();
        tr.on_gaparts(&drawer_markers(5_000));
        let mut second = task_info("prismatic", "open_drawer");
        second.episode = 2;
        second.stamp = twinloop_msgs::Time::from_nanos(5_000);
        assert!(tr.on_task(&second).unwrap());
        let obs = tr.observation(5_200).unwrap();
        assert_eq!(obs.joint.position, 0.0);
        // Before anything of episode 2 is stamped, nothing of episode 1 stands in.
        let mut third = second.clone();
        third.episode = 3;
        third.stamp = twinloop_msgs::Time::from_nanos(9_000);
        tr.on_task(&third).unwrap();
        assert!(tr.observation(9_100).is_err());
    }

    #[test]
    fn rejects_bad_inputs_without_panicking() {
        let mut tr = PartTracker::default();
        assert!(tr.observation(0).is_err());
        assert!(tr.on_task(&task_info("screw", "open_door")).is_err());
        assert!(tr.on_task(&task_info("prismatic", "fly")).is_err());
        tr.on_task(&task_info("prismatic", "open_drawer")).unwrap();
        let mut nan = joints(1, f64::NAN);
        assert!(tr.on_object_joints(&nan).is_err());
        nan.position.clear();
        assert!(tr.on_object_joints(&nan).is_err());
        let mut ma = gapart_markers(
            1,
            &[twin_box(
                "door_0",
                PartKind::Door,
                Isometry3::identity(),
                Vector3::new(0.1, 0.1, 0.1),
            )],
        );
        ma.markers[0].points[3].x = f64::NAN;
        let mut short = ma.markers[0].clone();
        short.points.truncate(5);
        ma.markers.push(short);
        ma.markers.push(Marker {
            ns: "joint".into(),
            type_: Marker::ARROW,
            ..Default::default()
        });
        assert_eq!(tr.on_gaparts(&ma).len(), 3);
        tr.on_object_joints(&joints(1, 0.0)).unwrap();
        assert!(tr.observation(1).unwrap_err().contains("no GAPart box"));
    }
}
