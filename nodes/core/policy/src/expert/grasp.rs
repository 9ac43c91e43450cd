//! Choosing the grasp (tilt, finger direction, stand-off) and the TCP targets that hold it
//! along the part's motion.

use super::geometry::{backed_off, grasp_in_handle, joint_motion, lerp, max_joint_gap};
use super::part::PartObservation;
use super::reach::Reach;
use super::Expert;
use crate::obs::RobotState;
use nalgebra::{Isometry3, UnitQuaternion, Vector3};

/// The grasp chosen for an episode: the TCP pose in the handle's canonical frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GraspChoice {
    pub in_handle: Isometry3<f64>,
    pub tilt_rad: f64,
    /// +1: TCP y along the handle box z, -1: against it.
    pub flip: f64,
    /// The reach check found a path for it (false: nothing passed, the fallback is used).
    pub reachable: bool,
    /// Arm configuration at the stand-off pose the approach goes to (in joint space, so the
    /// arm does not cross a singularity or change branch on the way); None: Cartesian.
    pub q_standoff: Option<[f64; 7]>,
    /// How far out along the approach the stand-off is, metres.
    pub standoff_m: f64,
}

/// The cheapest reachable grasp found so far: (joint travel, grasp).
type Best = Option<(f64, GraspChoice)>;

impl Expert {
    /// The grasp the expert would choose now for an episode that started at joint position
    /// `q0` (`step` calls it at each approach; public for diagnostics): the first tilt (in
    /// the configured order) for which the arm reaches the approach, the grasp and the whole
    /// motion along the joint without changing branch; of its two finger directions the
    /// preferred one, or else the one with less joint travel.
    pub fn choose_grasp(&self, robot: &RobotState, part: &PartObservation, q0: f64) -> GraspChoice {
        self.choose_grasp_noted(robot, part, q0, &mut None)
    }

    /// [`Self::choose_grasp`], and why each candidate tried was refused.
    pub fn explain_grasp(
        &self,
        robot: &RobotState,
        part: &PartObservation,
        q0: f64,
    ) -> (GraspChoice, Vec<String>) {
        let mut notes = Some(vec![]);
        let g = self.choose_grasp_noted(robot, part, q0, &mut notes);
        (g, notes.unwrap_or_default())
    }

    fn choose_grasp_noted(
        &self,
        robot: &RobotState,
        part: &PartObservation,
        q0: f64,
        notes: &mut Option<Vec<String>>,
    ) -> GraspChoice {
        let Some(reach) = &self.reach else {
            return self.fallback_grasp(robot, part);
        };
        let remaining = self.remaining_motion(part, q0);
        self.cfg
            .tilt_candidates_rad
            .iter()
            .find_map(|&tilt| self.reachable_grasp(reach, robot, part, tilt, remaining, notes))
            .unwrap_or_else(|| self.fallback_grasp(robot, part))
    }

    /// The finger direction (+1 or -1) to try first at `tilt`, if the config prefers one.
    fn preferred_flip(&self, part: &PartObservation, tilt: f64) -> Option<f64> {
        let c = &self.cfg;
        c.prefer_fingers_along.map(|u| {
            let r = (part.handle.pose * grasp_in_handle(tilt, 1.0, c.grasp_depth_m)).rotation;
            if (r * Vector3::y()).dot(&Vector3::from(u)) >= 0.0 {
                1.0
            } else {
                -1.0
            }
        })
    }

    /// The grasp without a reach check (none configured, or nothing passed it): the first
    /// tilt, the preferred finger direction or else the one nearer the hand's orientation.
    fn fallback_grasp(&self, robot: &RobotState, part: &PartObservation) -> GraspChoice {
        let c = &self.cfg;
        let tilt = c.tilt_candidates_rad.first().copied().unwrap_or(0.0);
        let flip = self.preferred_flip(part, tilt).unwrap_or_else(|| {
            let turn = |flip: f64| {
                (part.handle.pose * grasp_in_handle(tilt, flip, c.grasp_depth_m))
                    .rotation
                    .angle_to(&robot.tcp.rotation)
            };
            if turn(1.0) <= turn(-1.0) {
                1.0
            } else {
                -1.0
            }
        });
        GraspChoice {
            in_handle: grasp_in_handle(tilt, flip, c.grasp_depth_m),
            tilt_rad: tilt,
            flip,
            reachable: false,
            q_standoff: None,
            standoff_m: c.standoff_m,
        }
    }

    /// The cheapest reachable grasp at `tilt` over both finger directions (only the
    /// preferred one when it is reachable); a note for each direction that did not win.
    fn reachable_grasp(
        &self,
        reach: &Reach,
        robot: &RobotState,
        part: &PartObservation,
        tilt: f64,
        remaining: f64,
        notes: &mut Option<Vec<String>>,
    ) -> Option<GraspChoice> {
        let mut best: Best = None;
        let first = self.preferred_flip(part, tilt);
        for flip in [first.unwrap_or(1.0), -first.unwrap_or(1.0)] {
            if first.is_some() && best.is_some() {
                break;
            }
            let why = self.cheapest_path(reach, robot, part, (tilt, flip), remaining, &mut best);
            if best.as_ref().is_none_or(|(_, b)| b.flip != flip) {
                if let Some(n) = notes {
                    n.push(format!("tilt {tilt:.2} flip {flip}: {why}"));
                }
            }
        }
        best.map(|(_, g)| g)
    }

    /// Tries the grasp at `(tilt, flip)` from the configured stand-off and, when no arm
    /// configuration there reaches the whole path, from nearer ones (a low handle close to the
    /// base); each path cheaper than `best` replaces it. Returns why the last one failed.
    fn cheapest_path(
        &self,
        reach: &Reach,
        robot: &RobotState,
        part: &PartObservation,
        (tilt, flip): (f64, f64),
        remaining: f64,
        best: &mut Best,
    ) -> String {
        let c = &self.cfg;
        let q_now = robot.joints.q;
        let mut g = GraspChoice {
            in_handle: grasp_in_handle(tilt, flip, c.grasp_depth_m),
            tilt_rad: tilt,
            flip,
            reachable: true,
            q_standoff: None,
            standoff_m: c.standoff_m,
        };
        let grasp = self.grasp_at(part, &g, 0.0, part.joint.position);
        let mut why = String::from("no arm configuration at the stand-off");
        for standoff_m in [c.standoff_m, c.pregrasp_m, 0.5 * c.pregrasp_m] {
            let standoff = backed_off(&grasp, standoff_m);
            let poses = self.path_from_standoff(part, &g, &standoff, &grasp, remaining);
            let mut found = false;
            for q_s in reach.configurations(&standoff, &q_now) {
                match reach.path(&q_s, &poses) {
                    Ok(travel) => {
                        found = true;
                        let cost = max_joint_gap(&q_s, &q_now) + travel;
                        if best.as_ref().is_none_or(|(t, _)| cost < *t) {
                            g.q_standoff = Some(q_s);
                            g.standoff_m = standoff_m;
                            *best = Some((cost, g));
                        }
                    }
                    Err(w) => why = w,
                }
            }
            if found {
                break;
            }
        }
        why
    }

    /// Waypoints after the stand-off: a straight line in, then the motion along the joint.
    fn path_from_standoff(
        &self,
        part: &PartObservation,
        g: &GraspChoice,
        standoff: &Isometry3<f64>,
        grasp: &Isometry3<f64>,
        remaining: f64,
    ) -> Vec<Isometry3<f64>> {
        let insert = (1..=4).map(|k| lerp(standoff, grasp, k as f64 / 4.0));
        let motion = (1..=5).map(|k| {
            let dq = remaining * k as f64 / 5.0;
            self.grasp_at(part, g, dq, part.joint.position)
        });
        insert.chain(motion).collect()
    }

    /// Joint motion still to go in the task direction (signed, from the current position):
    /// to the target plus overshoot, within the joint's range.
    pub(super) fn remaining_motion(&self, part: &PartObservation, q0: f64) -> f64 {
        let c = &self.cfg;
        let goal = part.target_motion
            + if part.joint.revolute {
                c.overshoot_rad
            } else {
                c.overshoot_m
            };
        let left = (goal - part.progress(q0)).max(0.0);
        if part.task.opens() {
            left.min(part.joint.upper - part.joint.position)
        } else {
            -left.min(part.joint.position - part.joint.lower)
        }
    }

    /// The TCP target grasping the handle after the part moved by `dq` from where it is now;
    /// for doors the hand turns by `door_hand_turn_ratio` of the door's turn since the grasp.
    pub(super) fn grasp_at(
        &self,
        part: &PartObservation,
        g: &GraspChoice,
        dq: f64,
        q_grasp: f64,
    ) -> Isometry3<f64> {
        let pose = joint_motion(&part.joint, dq) * part.handle.pose * g.in_handle;
        if !part.joint.revolute {
            return pose;
        }
        let turned = part.joint.position + dq - q_grasp;
        let back = UnitQuaternion::from_axis_angle(
            &part.joint.axis,
            -(1.0 - self.cfg.door_hand_turn_ratio) * turned,
        );
        Isometry3::from_parts(pose.translation, back * pose.rotation)
    }
}
