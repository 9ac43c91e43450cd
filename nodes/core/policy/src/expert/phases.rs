//! One function per phase: each decides the step's TCP target and gripper width, updates the
//! episode memory and says which phase comes next.

use super::geometry::{backed_off, dist, lerp, max_joint_gap, on_insert_line, step_toward};
use super::grasp::GraspChoice;
use super::memory::{Episode, Phase};
use super::part::PartObservation;
use super::Expert;
use nalgebra::Isometry3;

/// What every phase reads in one step.
pub(super) struct Tick<'a> {
    pub part: &'a PartObservation,
    pub tcp: Isometry3<f64>,
    pub now_s: f64,
    /// Time since the last step, clamped to 0..=0.1 s.
    pub dt: f64,
    /// The episode's grasp and its TCP pose on the handle now (for Move and Release: at the
    /// joint position the grasp closed at).
    pub g: GraspChoice,
    pub grasp: Isometry3<f64>,
}

/// A phase's output: TCP target, gripper width and the phase for the next step.
pub(super) struct Decision {
    pub target: Isometry3<f64>,
    pub width: f64,
    pub next: Phase,
}

impl Expert {
    /// To the stand-off in front of the grasp, along the path the reach check solved (in
    /// joint space when it found an arm configuration there).
    pub(super) fn approach(&self, ep: &mut Episode, s: &Tick, since_s: f64) -> Decision {
        let c = &self.cfg;
        let standoff = backed_off(&s.grasp, s.g.standoff_m);
        let joint_path = s.g.q_standoff.zip(self.reach.as_ref());
        let (lp, lr) = dist(&ep.approach_from, &standoff);
        let mut total_s = (lp / c.approach_speed_m_s).max(lr / c.turn_speed_rad_s);
        if let Some((q_to, _)) = joint_path {
            let dq = max_joint_gap(&q_to, &ep.approach_q_from);
            total_s = total_s.max(dq / c.joint_speed_rad_s);
        }
        ep.approach_frac = if total_s > 1e-9 {
            (ep.approach_frac + s.dt / total_s).min(1.0)
        } else {
            1.0
        };
        let f = ep.approach_frac;
        ep.carrot = match joint_path {
            Some((q_to, reach)) => reach.fk(&std::array::from_fn(|i| {
                ep.approach_q_from[i] + f * (q_to[i] - ep.approach_q_from[i])
            })),
            None => lerp(&ep.approach_from, &standoff, f),
        };
        let (dp, dr) = dist(&s.tcp, &standoff);
        let arrived = f >= 1.0 && dp < c.reach_tol_m && dr < c.reach_tol_rad;
        let late = s.now_s - since_s > c.phase_timeout_s;
        // Already on the way in (a student that went straight for the handle, or a hand
        // placed there): insert from here. The expert's own approach gets there only at the
        // stand-off.
        let on_line = on_insert_line(
            &s.tcp,
            &standoff,
            &s.grasp,
            2.0 * c.reach_tol_m,
            3.0 * c.reach_tol_rad,
        );
        if on_line {
            ep.carrot = s.tcp;
        }
        let next = if arrived || late || on_line {
            Phase::Insert { since_s: s.now_s }
        } else {
            Phase::Approach { since_s }
        };
        self.open(ep.carrot, next)
    }

    /// Straight in to the grasp: fast to the pre-grasp, slow from there.
    pub(super) fn insert(&self, ep: &mut Episode, s: &Tick, since_s: f64) -> Decision {
        let c = &self.cfg;
        let speed = if dist(&ep.carrot, &s.grasp).0 > c.pregrasp_m + 0.005 {
            c.approach_speed_m_s
        } else {
            c.insert_speed_m_s
        };
        ep.carrot = step_toward(
            &ep.carrot,
            &s.grasp,
            speed * s.dt,
            c.turn_speed_rad_s * s.dt,
        );
        let inside = dist(&s.tcp, &s.grasp).0 < 0.5 * c.reach_tol_m;
        let next = if inside || s.now_s - since_s > c.phase_timeout_s {
            Phase::Close { since_s: s.now_s }
        } else {
            Phase::Insert { since_s }
        };
        self.open(ep.carrot, next)
    }

    /// Fingers closed on the handle for `close_s`, then the motion starts from where the
    /// part is.
    pub(super) fn close(&self, ep: &mut Episode, s: &Tick, since_s: f64) -> Decision {
        ep.carrot = s.grasp;
        let next = if s.now_s - since_s >= self.cfg.close_s {
            let q = s.part.joint.position;
            ep.q_grasp = q;
            ep.moved = (s.now_s, q);
            ep.carrot_q = q;
            ep.at_end_since = None;
            Phase::Move
        } else {
            Phase::Close { since_s }
        };
        Decision {
            target: ep.carrot,
            width: 0.0,
            next,
        }
    }

    /// Along the joint with the part: release once it has settled at the end (or stalled
    /// past the target), re-grasp when the grasp slipped or the part stalled short of it.
    pub(super) fn move_part(&self, ep: &mut Episode, s: &Tick) -> Decision {
        let c = &self.cfg;
        let q = s.part.joint.position;
        let remaining = self.remaining_motion(s.part, ep.q0);
        let (tol, lead, speed) = if s.part.joint.revolute {
            (0.01, c.lead_rad, c.move_speed_rad_s)
        } else {
            (0.004, c.lead_m, c.move_speed_m_s)
        };
        if (q - ep.moved.1).abs() > 0.5 * tol {
            ep.moved = (s.now_s, q);
        }
        if remaining.abs() < tol {
            ep.at_end_since.get_or_insert(s.now_s);
        } else {
            ep.at_end_since = None;
        }
        // Stopped short of the overshoot (a contact before the joint limit) but past the
        // task's target: done; short of the target: re-grasp.
        let stalled = s.now_s - ep.moved.0 > c.stall_s;
        let past_target = s.part.progress(ep.q0) >= s.part.target_motion;
        // At the end and settled (the part no longer moving), so it stays there.
        let settled = ep.at_end_since.is_some_and(|t| s.now_s - t >= c.settle_s);
        if settled || (stalled && past_target) {
            return self.open(ep.carrot, Phase::Release { since_s: s.now_s });
        }
        if stalled || dist(&s.tcp, &s.grasp).0 > c.slip_m {
            return self.regrasp(ep, s);
        }
        ep.carrot_q = Self::joint_target(ep, q, q + remaining, lead, speed * s.dt);
        let target = self.grasp_at(s.part, &s.g, ep.carrot_q - q, ep.q_grasp);
        ep.carrot = target;
        Decision {
            target,
            width: 0.0,
            next: Phase::Move,
        }
    }

    /// The joint position the Move target goes to next: `step` further toward `end_q`, never
    /// more than `lead` ahead of the part at `q` (so a blocked part does not wind up the
    /// arm), and the part's own position once at the end (no pull either way when it is let
    /// go).
    fn joint_target(ep: &Episode, q: f64, end_q: f64, lead: f64, step: f64) -> f64 {
        if ep.at_end_since.is_some() {
            return q;
        }
        if end_q >= ep.carrot_q {
            (ep.carrot_q + step).min(end_q).min(q + lead)
        } else {
            (ep.carrot_q - step).max(end_q).max(q - lead)
        }
    }

    /// Lets go where the hand is and approaches again with a new grasp, or releases for good
    /// after `max_regrasps`.
    fn regrasp(&self, ep: &mut Episode, s: &Tick) -> Decision {
        ep.regrasps += 1;
        let next = if ep.regrasps > self.cfg.max_regrasps {
            Phase::Release { since_s: s.now_s }
        } else {
            ep.grasp = None;
            Phase::Approach { since_s: f64::NAN }
        };
        ep.carrot = s.tcp;
        self.open(s.tcp, next)
    }

    /// Fingers open for `release_s` where the hand is, then the retreat.
    pub(super) fn release(&self, ep: &mut Episode, s: &Tick, since_s: f64) -> Decision {
        let next = if s.now_s - since_s >= self.cfg.release_s {
            ep.retreat_from = Some(s.tcp);
            Phase::Retreat
        } else {
            Phase::Release { since_s }
        };
        self.open(ep.carrot, next)
    }

    /// Back out along the approach by `retreat_m`, then done.
    pub(super) fn retreat(&self, ep: &mut Episode, s: &Tick) -> Decision {
        let c = &self.cfg;
        let back = self.retreat_goal(ep, s);
        ep.carrot = step_toward(
            &ep.carrot,
            &back,
            c.insert_speed_m_s * s.dt,
            c.turn_speed_rad_s * s.dt,
        );
        let next = if dist(&ep.carrot, &back).0 < 1e-6 {
            Phase::Done
        } else {
            Phase::Retreat
        };
        self.open(ep.carrot, next)
    }

    /// Where the phase the expert is in now goes (as opposed to the carrot moving there);
    /// `target` is this step's.
    pub(super) fn phase_goal(
        &self,
        ep: &Episode,
        s: &Tick,
        target: Isometry3<f64>,
    ) -> (Isometry3<f64>, f64) {
        let open = self.cfg.open_width_m;
        match self.phase {
            Phase::Approach { .. } => (backed_off(&s.grasp, s.g.standoff_m), open),
            Phase::Insert { .. } => (s.grasp, open),
            Phase::Close { .. } => (s.grasp, 0.0),
            Phase::Move if ep.at_end_since.is_some() => (target, 0.0),
            Phase::Move => {
                let remaining = self.remaining_motion(s.part, ep.q0);
                (self.grasp_at(s.part, &s.g, remaining, ep.q_grasp), 0.0)
            }
            Phase::Retreat => (self.retreat_goal(ep, s), open),
            Phase::Release { .. } | Phase::Done => (ep.carrot, open),
        }
    }

    fn retreat_goal(&self, ep: &Episode, s: &Tick) -> Isometry3<f64> {
        backed_off(&ep.retreat_from.unwrap_or(s.tcp), self.cfg.retreat_m)
    }

    /// `target` with the fingers open.
    pub(super) fn open(&self, target: Isometry3<f64>, next: Phase) -> Decision {
        Decision {
            target,
            width: self.cfg.open_width_m,
            next,
        }
    }
}
