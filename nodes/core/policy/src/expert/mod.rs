//! The scripted part-canonicalised expert (PartManip's state-based teacher, as a script rather
//! than a PPO policy). It reads the privileged part state (GAPart boxes of the handle and the
//! drawer/door, the joint axis and position), expresses the grasp in the handle's canonical
//! frame, and runs approach -> insert -> close -> move along the joint -> release -> retreat.
//! Output: the same TCP target + gripper width as a learned policy.
//!
//! Handle box convention (GAPart canonical frame as the twin annotates it): x = outward normal
//! of the front, y = the handle's long axis, z = x × y; untilted, the hand approaches along -x
//! with the fingers closing along z. A bar or lip can be pinched from any angle about its long
//! axis, so the grasp may tilt about y; before each approach the expert picks the first tilt
//! (and finger direction) for which the Panda's IK reaches the stand-off, the straight insert
//! and the whole motion along the joint without a branch change, and approaches that stand-off
//! in joint space (a Cartesian line from the ready pose crosses wrist singularities).
//!
//! Layout: `part` (what the expert reads), `config` (its tuning), `grasp` (choosing the grasp
//! and the TCP targets that hold it along the joint), `phases` (one function per phase),
//! `memory` (the phase and the episode so far), `geometry` (pose arithmetic), `reach` (the
//! Panda's IK for the reach check).

mod config;
mod geometry;
mod grasp;
mod memory;
mod part;
mod phases;
mod reach;

pub use config::ExpertConfig;
pub use grasp::GraspChoice;
pub use memory::Phase;
pub use part::{ExpertTask, PartBox, PartJoint, PartObservation};

use crate::obs::RobotState;
use crate::PolicyError;
use memory::Episode;
use nalgebra::Isometry3;
use phases::Tick;
use reach::Reach;
use std::sync::Arc;

/// The scripted expert: stepped once per control step, it keeps its phase and the episode
/// memory between steps until [`Expert::reset`].
#[derive(Debug, Clone)]
pub struct Expert {
    cfg: ExpertConfig,
    phase: Phase,
    ep: Option<Episode>,
    goal: Option<(Isometry3<f64>, f64)>,
    reach: Option<Arc<Reach>>,
}

impl Expert {
    pub fn new(cfg: ExpertConfig) -> Expert {
        let reach = if cfg.plan_reach {
            Reach::panda().map(Arc::new)
        } else {
            None
        };
        Expert {
            cfg,
            phase: Phase::Approach { since_s: f64::NAN },
            ep: None,
            goal: None,
            reach,
        }
    }

    pub fn reset(&mut self) {
        self.phase = Phase::Approach { since_s: f64::NAN };
        self.ep = None;
        self.goal = None;
    }

    /// The end pose and gripper width of the phase the expert is in after its last step (the
    /// stand-off, the grasp, the end of the joint motion, ...), which the carrot moves toward.
    /// Students learn it as a waypoint: it does not depend on where the TCP is on the way.
    pub fn goal(&self) -> Option<(Isometry3<f64>, f64)> {
        self.goal
    }

    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The grasp chosen for the current approach (None before the first step).
    pub fn grasp_choice(&self) -> Option<GraspChoice> {
        self.ep.and_then(|e| e.grasp)
    }

    /// One control step. `now_s` is the observation clock; the expert keeps its own memory
    /// (phase, start position of the part, the chosen grasp, the moving target).
    pub fn step(
        &mut self,
        robot: &RobotState,
        part: &PartObservation,
        now_s: f64,
    ) -> Result<(Isometry3<f64>, f64), PolicyError> {
        if !part.is_finite() {
            return Err(PolicyError::BadInput("part state is not finite".into()));
        }
        let mut ep = self
            .ep
            .unwrap_or_else(|| Episode::start(robot, part, now_s));
        let s = self.tick(&mut ep, robot, part, now_s);
        let d = match self.phase {
            Phase::Approach { since_s } => self.approach(&mut ep, &s, since_s),
            Phase::Insert { since_s } => self.insert(&mut ep, &s, since_s),
            Phase::Close { since_s } => self.close(&mut ep, &s, since_s),
            Phase::Move => self.move_part(&mut ep, &s),
            Phase::Release { since_s } => self.release(&mut ep, &s, since_s),
            Phase::Retreat => self.retreat(&mut ep, &s),
            Phase::Done => self.open(ep.carrot, Phase::Done),
        };
        self.phase = d.next;
        self.goal = Some(self.phase_goal(&ep, &s, d.target));
        self.ep = Some(ep);
        Ok((d.target, d.width))
    }

    /// Advances the episode's clock, starts an approach (choosing its grasp) when one is due,
    /// and gathers what the phase reads this step.
    fn tick<'a>(
        &mut self,
        ep: &mut Episode,
        robot: &RobotState,
        part: &'a PartObservation,
        now_s: f64,
    ) -> Tick<'a> {
        let dt = (now_s - ep.last_s).clamp(0.0, 0.1);
        ep.last_s = now_s;
        if let Phase::Approach { since_s } = self.phase {
            if since_s.is_nan() || ep.grasp.is_none() {
                ep.begin_approach(self.choose_grasp(robot, part, ep.q0), robot);
                self.phase = Phase::Approach { since_s: now_s };
            }
        }
        let g = *ep
            .grasp
            .get_or_insert_with(|| self.choose_grasp(robot, part, ep.q0));
        // While the part is held, a door's turn of the hand counts from where the grasp closed.
        let q_ref = if matches!(self.phase, Phase::Move | Phase::Release { .. }) {
            ep.q_grasp
        } else {
            part.joint.position
        };
        Tick {
            part,
            tcp: robot.tcp,
            now_s,
            dt,
            g,
            grasp: self.grasp_at(part, &g, 0.0, q_ref),
        }
    }
}

#[cfg(test)]
mod golden;
#[cfg(test)]
mod tests;
