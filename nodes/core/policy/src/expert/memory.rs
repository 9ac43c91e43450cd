//! What the expert remembers between steps: its phase and the episode so far.

use super::grasp::GraspChoice;
use super::part::PartObservation;
use crate::obs::RobotState;
use nalgebra::Isometry3;

/// The expert's phase; `since_s` is when it began (NaN: an approach not started yet).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Phase {
    Approach { since_s: f64 },
    Insert { since_s: f64 },
    Close { since_s: f64 },
    Move,
    Release { since_s: f64 },
    Retreat,
    Done,
}

/// Episode memory, cleared by [`super::Expert::reset`].
#[derive(Debug, Clone, Copy)]
pub(super) struct Episode {
    pub q0: f64,
    /// Joint position when the grasp closed (the door angle the hand rotation is relative to).
    pub q_grasp: f64,
    /// Moving target ("carrot") in the base frame.
    pub carrot: Isometry3<f64>,
    pub last_s: f64,
    pub regrasps: u32,
    pub retreat_from: Option<Isometry3<f64>>,
    pub grasp: Option<GraspChoice>,
    /// Where the approach started and how far along it the carrot is (0..1): the carrot
    /// moves along the same interpolated path the reach check solved.
    pub approach_from: Isometry3<f64>,
    pub approach_q_from: [f64; 7],
    pub approach_frac: f64,
    /// Last time the part moved by more than a few mm while moving it: (time, position).
    pub moved: (f64, f64),
    /// Joint position the Move target is at (advances at the move speed, at most the lead
    /// ahead of the part) and since when the part has been at the end.
    pub carrot_q: f64,
    pub at_end_since: Option<f64>,
}

impl Episode {
    /// The memory at an episode's first step.
    pub fn start(robot: &RobotState, part: &PartObservation, now_s: f64) -> Episode {
        let q = part.joint.position;
        Episode {
            q0: q,
            q_grasp: q,
            carrot: robot.tcp,
            last_s: now_s,
            regrasps: 0,
            retreat_from: None,
            grasp: None,
            approach_from: robot.tcp,
            approach_q_from: robot.joints.q,
            approach_frac: 0.0,
            moved: (now_s, q),
            carrot_q: q,
            at_end_since: None,
        }
    }

    /// An approach to `grasp` starts from where the arm is now.
    pub fn begin_approach(&mut self, grasp: GraspChoice, robot: &RobotState) {
        self.grasp = Some(grasp);
        self.approach_from = robot.tcp;
        self.approach_q_from = robot.joints.q;
        self.approach_frac = 0.0;
    }
}
