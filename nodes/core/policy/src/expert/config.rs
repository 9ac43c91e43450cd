//! The expert's tuning (`[policy]` of an expert package's `policy.toml`).

use crate::PolicyError;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ExpertConfig {
    /// Pre-grasp distance in front of the handle (along the approach), metres: the insert
    /// slows down from here.
    pub pregrasp_m: f64,
    /// The approach (in joint space when the reach check is on) ends this far out, then the
    /// hand goes straight in.
    pub standoff_m: f64,
    /// TCP depth behind the handle centre at the grasp (along -x), metres.
    pub grasp_depth_m: f64,
    pub approach_speed_m_s: f64,
    pub insert_speed_m_s: f64,
    pub turn_speed_rad_s: f64,
    /// Fastest joint in the joint-space approach, rad/s.
    pub joint_speed_rad_s: f64,
    /// Pre-grasp reached within this distance / angle.
    pub reach_tol_m: f64,
    pub reach_tol_rad: f64,
    /// Approach or insert taking longer than this goes on to the next phase (the arm may stop
    /// short of a target it cannot quite reach).
    pub phase_timeout_s: f64,
    pub close_s: f64,
    /// How far ahead of the part's current position the target leads while moving it.
    pub lead_m: f64,
    pub lead_rad: f64,
    /// Speed of the moving target along the joint (m/s for drawers, rad/s for doors).
    pub move_speed_m_s: f64,
    pub move_speed_rad_s: f64,
    /// The part held at the end for this long before releasing (so it does not coast back).
    pub settle_s: f64,
    /// Motion beyond the task's target before releasing (m for drawers, rad for doors).
    pub overshoot_m: f64,
    pub overshoot_rad: f64,
    /// While a door turns, the hand turns by this fraction of the door angle: 1 keeps the
    /// grasp rigid (the twin's grasp assist holds the handle), less lets the handle pivot
    /// between the fingers (a friction grasp).
    pub door_hand_turn_ratio: f64,
    /// TCP farther than this from the grasp point while moving: the grasp slipped, re-grasp.
    pub slip_m: f64,
    /// The part not moving for this long while moving it: done if past the target, else
    /// re-grasp.
    pub stall_s: f64,
    pub max_regrasps: u32,
    pub release_s: f64,
    pub retreat_m: f64,
    pub open_width_m: f64,
    /// Hand tilts about the handle's long axis (rad) the grasp may use, in order of
    /// preference; a bar or lip can be pinched from any of them. The first one whose whole
    /// path (approach, grasp, motion) the arm can reach is used.
    pub tilt_candidates_rad: Vec<f64>,
    /// Check candidate grasps with the Panda's IK (joint limits, self-collision) before the
    /// approach; off: tilt 0, the finger direction nearer the current hand.
    pub plan_reach: bool,
    /// Prefer the finger direction (TCP y) that points along this base-frame vector, and take
    /// the other only when it is out of reach. None: the one with less joint travel. The two
    /// directions are the same grasp for the symmetric hand, but a student that regresses the
    /// rotation needs one of them, chosen by what it sees rather than by the arm's history.
    pub prefer_fingers_along: Option<[f64; 3]>,
}

impl Default for ExpertConfig {
    fn default() -> Self {
        ExpertConfig {
            pregrasp_m: 0.10,
            standoff_m: 0.16,
            grasp_depth_m: 0.0,
            approach_speed_m_s: 0.25,
            insert_speed_m_s: 0.08,
            turn_speed_rad_s: 1.2,
            joint_speed_rad_s: 0.8,
            reach_tol_m: 0.01,
            reach_tol_rad: 0.08,
            phase_timeout_s: 4.0,
            close_s: 0.6,
            lead_m: 0.03,
            lead_rad: 0.12,
            move_speed_m_s: 0.12,
            move_speed_rad_s: 0.4,
            settle_s: 0.3,
            overshoot_m: 0.03,
            overshoot_rad: 0.05,
            door_hand_turn_ratio: 1.0,
            slip_m: 0.05,
            stall_s: 1.5,
            max_regrasps: 2,
            release_s: 0.4,
            retreat_m: 0.08,
            open_width_m: 0.08,
            tilt_candidates_rad: vec![0.0, 0.3, -0.3, 0.6, -0.6, 0.9, -0.9],
            plan_reach: true,
            prefer_fingers_along: None,
        }
    }
}

impl ExpertConfig {
    pub fn validate(&self) -> Result<(), PolicyError> {
        let vals = [
            self.pregrasp_m,
            self.standoff_m,
            self.approach_speed_m_s,
            self.insert_speed_m_s,
            self.turn_speed_rad_s,
            self.joint_speed_rad_s,
            self.reach_tol_m,
            self.reach_tol_rad,
            self.phase_timeout_s,
            self.close_s,
            self.lead_m,
            self.lead_rad,
            self.move_speed_m_s,
            self.move_speed_rad_s,
            self.settle_s,
            self.slip_m,
            self.stall_s,
            self.release_s,
            self.open_width_m,
        ];
        if !vals.iter().all(|v| v.is_finite() && *v > 0.0) {
            return Err(PolicyError::Manifest(
                "expert: distances, speeds, tolerances and times must be finite and > 0".into(),
            ));
        }
        let nonneg = [
            self.grasp_depth_m,
            self.overshoot_m,
            self.overshoot_rad,
            self.retreat_m,
            self.door_hand_turn_ratio,
        ];
        if self.tilt_candidates_rad.is_empty()
            || !self
                .tilt_candidates_rad
                .iter()
                .all(|t| t.is_finite() && t.abs() < 1.5)
        {
            return Err(PolicyError::Manifest(
                "expert: tilt_candidates_rad must hold 1 or more finite angles within (-1.5, 1.5) rad"
                    .into(),
            ));
        }
        if !nonneg.iter().all(|v| v.is_finite() && *v >= 0.0) || self.door_hand_turn_ratio > 1.0 {
            return Err(PolicyError::Manifest(
                "expert: grasp_depth_m, overshoot_*, retreat_m must be >= 0, door_hand_turn_ratio in [0, 1]"
                    .into(),
            ));
        }
        Ok(())
    }
}
