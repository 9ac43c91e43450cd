//! The Panda's IK and self-collision model, to check candidate grasps for reach.

use super::geometry::max_joint_gap;
use nalgebra::Isometry3;
use twinloop_robot::{CollisionConfig, CollisionModel, IkConfig, IkSolver};

pub(super) struct Reach {
    ik: IkSolver<7>,
    collision: Option<CollisionModel>,
}

impl std::fmt::Debug for Reach {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Reach")
    }
}

impl Reach {
    /// The repository's Panda (the arm the controller commands), with a joint-limit margin a
    /// little wider than the controller's so its own IK has room.
    pub(super) fn panda() -> Option<Reach> {
        let (model, chain) =
            twinloop_robot::panda::load_chain(twinloop_robot::panda::urdf_path()).ok()?;
        let arm = chain.to_arm::<7>().ok()?;
        let ik = IkSolver::new(
            arm,
            IkConfig {
                max_restarts: 2,
                limit_margin_rad: 0.06,
                ..IkConfig::default()
            },
        )
        .ok()?;
        let collision = CollisionModel::new(
            &model,
            &chain,
            &CollisionConfig::default(),
            &twinloop_robot::panda::READY,
        )
        .ok();
        Some(Reach { ik, collision })
    }

    fn collision_free(&self, q: &[f64; 7]) -> bool {
        self.collision.as_ref().is_none_or(|c| c.is_free(q))
    }

    /// Distinct collision-free arm configurations reaching `pose`, from seeds around the
    /// current one (as is, wrist rolled either way) and a forward-reaching posture aimed at it.
    pub(super) fn configurations(&self, pose: &Isometry3<f64>, q_now: &[f64; 7]) -> Vec<[f64; 7]> {
        let p = pose.translation.vector;
        let yaw = p.y.atan2(p.x);
        let half = std::f64::consts::FRAC_PI_2;
        let reach_fwd = [yaw, 0.2, 0.0, -2.0, 0.0, 2.2, std::f64::consts::FRAC_PI_4];
        let mut seeds = vec![*q_now];
        for base in [*q_now, reach_fwd] {
            for roll in [0.0, half, -half] {
                let mut s = base;
                s[6] += roll;
                seeds.push(s);
            }
        }
        let accept = |q: &[f64; 7]| self.collision_free(q);
        let mut out: Vec<[f64; 7]> = vec![];
        for (k, seed) in seeds.iter().enumerate() {
            if let Ok(sol) = self.ik.solve_checked(pose, seed, 100 + k as u64, &accept) {
                if out.iter().all(|q| max_joint_gap(q, &sol.q) > 0.2) {
                    out.push(sol.q);
                }
            }
        }
        out
    }

    /// The TCP pose at `q`.
    pub(super) fn fk(&self, q: &[f64; 7]) -> Isometry3<f64> {
        self.ik.arm().fk(q)
    }

    /// Solves `poses` in order from `q0`, each seeded with the previous answer. Returns the
    /// joint travel, or why a waypoint is unreachable or would make the arm jump to another
    /// branch.
    pub(super) fn path(&self, q0: &[f64; 7], poses: &[Isometry3<f64>]) -> Result<f64, String> {
        let accept = |q: &[f64; 7]| self.collision_free(q);
        let mut q = *q0;
        let mut travel = 0.0;
        for (k, p) in poses.iter().enumerate() {
            let sol = self
                .ik
                .solve_checked(p, &q, k as u64 + 1, &accept)
                .map_err(|e| format!("waypoint {k}: {e}"))?;
            let (joint, jump) = (0..7)
                .map(|i| (i, (sol.q[i] - q[i]).abs()))
                .fold((0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
            if jump > 1.2 {
                return Err(format!(
                    "waypoint {k}: joint {} jumps {jump:.2} rad",
                    joint + 1
                ));
            }
            travel += jump;
            q = sol.q;
        }
        Ok(travel)
    }
}
