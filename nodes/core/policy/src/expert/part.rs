//! The privileged part state the expert reads: the task, the GAPart boxes of the handle and
//! the part, and the part's joint.

use nalgebra::{Isometry3, Point3, Unit, Vector3};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ExpertTask {
    OpenDrawer,
    CloseDrawer,
    OpenDoor,
    CloseDoor,
}

impl ExpertTask {
    pub fn opens(self) -> bool {
        matches!(self, ExpertTask::OpenDrawer | ExpertTask::OpenDoor)
    }
    pub fn revolute(self) -> bool {
        matches!(self, ExpertTask::OpenDoor | ExpertTask::CloseDoor)
    }
}

/// An oriented GAPart box: pose of its canonical frame in `panda_link0` and its edge lengths.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PartBox {
    pub pose: Isometry3<f64>,
    pub size_m: Vector3<f64>,
}

/// The target part's joint in `panda_link0`: positive motion opens.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PartJoint {
    pub revolute: bool,
    pub axis: Unit<Vector3<f64>>,
    pub origin_m: Point3<f64>,
    /// Current position (m or rad).
    pub position: f64,
    pub lower: f64,
    pub upper: f64,
}

/// Privileged state the expert reads (from the twin: annotations + object joint state).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PartObservation {
    pub stamp_s: f64,
    pub task: ExpertTask,
    /// Required motion in the task direction (PartManip: 0.2 m or 0.53 rad).
    pub target_motion: f64,
    pub handle: PartBox,
    pub part: PartBox,
    pub joint: PartJoint,
}

impl PartObservation {
    /// Whether the joint and the handle pose the expert computes with are all finite.
    pub(super) fn is_finite(&self) -> bool {
        let joint = self.joint.position.is_finite()
            && self.joint.origin_m.coords.iter().all(|v| v.is_finite())
            && self.joint.axis.iter().all(|v| v.is_finite());
        let pose = &self.handle.pose;
        joint
            && pose.translation.vector.iter().all(|v| v.is_finite())
            && pose.rotation.coords.iter().all(|v| v.is_finite())
    }

    /// Signed progress in the task direction since the joint was at `q0`.
    pub(super) fn progress(&self, q0: f64) -> f64 {
        let q = self.joint.position;
        if self.task.opens() {
            q - q0
        } else {
            q0 - q
        }
    }
}
