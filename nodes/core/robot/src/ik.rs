//! Inverse kinematics for a full 6-DoF tip pose: damped Newton (Levenberg-Marquardt) on the
//! analytic Jacobian with joint-limit clamping, a null-space pull toward the seed so the answer is
//! the solution near the current configuration, and random restarts when an attempt stalls.
//! The solver is immutable (`&self`); randomness comes from a seed in the call.

use crate::model::Arm;
use nalgebra::{Isometry3, SMatrix, SVector, Vector3, Vector6};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use thiserror::Error;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IkConfig {
    /// Converged when the tip is this close to the target position.
    pub pos_tol_m: f64,
    /// ... and this close to the target orientation.
    pub rot_tol_rad: f64,
    /// Iterations of one attempt before it counts as stuck.
    pub max_iters_per_attempt: u32,
    /// Attempts from random seeds after the first one (from the caller's seed).
    pub max_restarts: u32,
    /// Gain of the null-space pull toward the seed configuration (per iteration, 0..1),
    /// applied after convergence: it slides the solution along the self-motion manifold
    /// toward the seed while the Newton term holds the pose.
    pub null_space_gain: f64,
    /// Iterations of that pull (0: off).
    pub null_space_iters: u32,
    /// Largest joint change of one iteration (keeps Newton steps inside the linear region).
    pub max_step_rad: f64,
    /// Solutions stay this far inside the URDF position limits.
    pub limit_margin_rad: f64,
    /// Base damping added to the Levenberg-Marquardt term (`lambda = E + base`).
    pub base_damping: f64,
}

impl Default for IkConfig {
    fn default() -> Self {
        Self {
            pos_tol_m: 1e-5,
            rot_tol_rad: 1e-5,
            max_iters_per_attempt: 64,
            max_restarts: 64,
            null_space_gain: 0.5,
            null_space_iters: 8,
            max_step_rad: 0.4,
            limit_margin_rad: 0.0,
            base_damping: 1e-6,
        }
    }
}

impl IkConfig {
    pub fn validate(&self) -> Result<(), String> {
        let pos = |v: f64, n: &str| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(format!("ik.{n} must be finite and > 0, got {v}"))
            }
        };
        pos(self.pos_tol_m, "pos_tol_m")?;
        pos(self.rot_tol_rad, "rot_tol_rad")?;
        pos(self.max_step_rad, "max_step_rad")?;
        pos(self.base_damping, "base_damping")?;
        if !(0.0..1.0).contains(&self.null_space_gain) {
            return Err(format!(
                "ik.null_space_gain must be in [0, 1), got {}",
                self.null_space_gain
            ));
        }
        if !(self.limit_margin_rad.is_finite() && self.limit_margin_rad >= 0.0) {
            return Err("ik.limit_margin_rad must be finite and >= 0".into());
        }
        if self.max_iters_per_attempt == 0 {
            return Err("ik.max_iters_per_attempt must be > 0".into());
        }
        Ok(())
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkSolution<const N: usize> {
    pub q: [f64; N],
    pub pos_err_m: f64,
    pub rot_err_rad: f64,
    /// Newton iterations over all attempts.
    pub iterations: u32,
    /// Attempts from random seeds that were needed (0: converged from the caller's seed).
    pub restarts: u32,
}

#[derive(Debug, Clone, PartialEq, Error)]
pub enum IkError {
    #[error("target is out of reach: {distance_m:.3} m from the shoulder, reach {reach_m:.3} m")]
    Unreachable { distance_m: f64, reach_m: f64 },
    #[error("no solution inside the joint limits (best attempt ended on a limit, {pos_err_m:.2e} m / {rot_err_rad:.2e} rad off)")]
    JointLimits { pos_err_m: f64, rot_err_rad: f64 },
    #[error("every solution found collides")]
    Collision,
    #[error("no solution within {iterations} iterations ({attempts} attempts; best {pos_err_m:.2e} m / {rot_err_rad:.2e} rad off)")]
    Timeout {
        iterations: u32,
        attempts: u32,
        pos_err_m: f64,
        rot_err_rad: f64,
    },
    #[error("invalid input: {0}")]
    InvalidInput(&'static str),
}

/// IK for an `N`-joint arm. Thread-safe to share: solving never mutates it.
#[derive(Debug, Clone)]
pub struct IkSolver<const N: usize> {
    arm: Arm<N>,
    lower: [f64; N],
    upper: [f64; N],
    config: IkConfig,
    /// Position of joint 2's axis (fixed: joint 1 turns about it) and the arm's reach from it.
    shoulder: Vector3<f64>,
    reach_m: f64,
}

/// Pose error as a twist: target minus current position, and the rotation vector taking the
/// current orientation to the target one, both in the base frame.
#[inline]
pub fn pose_error(current: &Isometry3<f64>, target: &Isometry3<f64>) -> Vector6<f64> {
    let dp = target.translation.vector - current.translation.vector;
    let dr = (target.rotation * current.rotation.inverse()).scaled_axis();
    Vector6::new(dp.x, dp.y, dp.z, dr.x, dr.y, dr.z)
}

fn norms(e: &Vector6<f64>) -> (f64, f64) {
    (e.fixed_rows::<3>(0).norm(), e.fixed_rows::<3>(3).norm())
}

impl<const N: usize> IkSolver<N> {
    pub fn new(arm: Arm<N>, config: IkConfig) -> Result<Self, String> {
        config.validate()?;
        let m = config.limit_margin_rad;
        let mut lower = arm.lower;
        let mut upper = arm.upper;
        for i in 0..N {
            // Continuous joints: keep the search within one turn either way.
            lower[i] = if lower[i].is_finite() {
                lower[i] + m
            } else {
                -std::f64::consts::TAU
            };
            upper[i] = if upper[i].is_finite() {
                upper[i] - m
            } else {
                std::f64::consts::TAU
            };
            if lower[i].is_nan() || upper[i].is_nan() || lower[i] > upper[i] {
                return Err(format!("joint {i}: limit margin {m} rad leaves no range"));
            }
        }
        // Reach: an upper bound on the distance from joint 2's origin to the tip over random
        // configurations, from the sum of the distances between successive joint origins.
        let mut frame = Isometry3::identity();
        let mut points = Vec::with_capacity(N + 1);
        for i in 0..N {
            frame *= arm.origins[i];
            points.push(frame.translation.vector);
        }
        points.push((frame * arm.tip).translation.vector);
        let start = points.get(1).copied().unwrap_or_else(Vector3::zeros);
        let reach_m: f64 = points
            .windows(2)
            .skip(1)
            .map(|w| (w[1] - w[0]).norm())
            .sum::<f64>()
            + arm.prismatic.iter().filter(|p| **p).count() as f64 * 10.0; // prismatic: no bound
        Ok(Self {
            arm,
            lower,
            upper,
            config,
            shoulder: start,
            reach_m,
        })
    }

    pub fn arm(&self) -> &Arm<N> {
        &self.arm
    }

    pub fn config(&self) -> &IkConfig {
        &self.config
    }

    pub fn lower(&self) -> &[f64; N] {
        &self.lower
    }

    pub fn upper(&self) -> &[f64; N] {
        &self.upper
    }

    fn clamp(&self, q: &mut [f64; N]) -> bool {
        let mut hit = false;
        for i in 0..N {
            if q[i] <= self.lower[i] {
                q[i] = self.lower[i];
                hit = true;
            } else if q[i] >= self.upper[i] {
                q[i] = self.upper[i];
                hit = true;
            }
        }
        hit
    }

    /// Solves for `target` (tip pose in the base frame) from `seed`.
    pub fn solve(
        &self,
        target: &Isometry3<f64>,
        seed: &[f64; N],
        rng_seed: u64,
    ) -> Result<IkSolution<N>, IkError> {
        self.solve_checked(target, seed, rng_seed, &|_| true)
    }

    /// Like [`solve`](Self::solve), but a converged configuration is accepted only when
    /// `accept(q)` (for example: collision-free); otherwise the search restarts.
    pub fn solve_checked(
        &self,
        target: &Isometry3<f64>,
        seed: &[f64; N],
        rng_seed: u64,
        accept: &dyn Fn(&[f64; N]) -> bool,
    ) -> Result<IkSolution<N>, IkError> {
        let finite = target.translation.vector.iter().all(|v| v.is_finite())
            && target.rotation.coords.iter().all(|v| v.is_finite());
        if !finite {
            return Err(IkError::InvalidInput("target pose is not finite"));
        }
        if seed.iter().any(|v| !v.is_finite()) {
            return Err(IkError::InvalidInput("seed configuration is not finite"));
        }
        let distance_m = (target.translation.vector - self.shoulder).norm();
        if distance_m > self.reach_m {
            return Err(IkError::Unreachable {
                distance_m,
                reach_m: self.reach_m,
            });
        }
        let mut home = *seed;
        self.clamp(&mut home);
        let mut rng: Option<ChaCha8Rng> = None;
        let mut iterations = 0;
        let mut rejected = false;
        let mut best = (f64::INFINITY, f64::INFINITY, false);
        for attempt in 0..=self.config.max_restarts {
            let start = if attempt == 0 {
                home
            } else {
                let r = rng.get_or_insert_with(|| ChaCha8Rng::seed_from_u64(rng_seed));
                std::array::from_fn(|i| r.random_range(self.lower[i]..=self.upper[i]))
            };
            let mut out = self.attempt(target, start);
            if out.converged {
                out = self.toward_seed(target, out, &home);
            }
            iterations += out.iterations;
            if out.converged {
                if accept(&out.q) {
                    return Ok(IkSolution {
                        q: out.q,
                        pos_err_m: out.pos_err_m,
                        rot_err_rad: out.rot_err_rad,
                        iterations,
                        restarts: attempt,
                    });
                }
                rejected = true;
            } else if out.pos_err_m + out.rot_err_rad < best.0 + best.1 {
                best = (out.pos_err_m, out.rot_err_rad, out.at_limit);
            }
        }
        if rejected {
            return Err(IkError::Collision);
        }
        if best.2 {
            return Err(IkError::JointLimits {
                pos_err_m: best.0,
                rot_err_rad: best.1,
            });
        }
        Err(IkError::Timeout {
            iterations,
            attempts: self.config.max_restarts + 1,
            pos_err_m: best.0,
            rot_err_rad: best.1,
        })
    }

    fn attempt(&self, target: &Isometry3<f64>, mut q: [f64; N]) -> Attempt<N> {
        let c = &self.config;
        let mut at_limit = false;
        let mut last = (f64::INFINITY, f64::INFINITY);
        // Stall detection: the error must shrink by a quarter every `WINDOW` iterations.
        const WINDOW: u32 = 12;
        let mut checkpoint = f64::INFINITY;
        for it in 0..c.max_iters_per_attempt {
            let (tip, mut jac) = self.arm.fk_jacobian(&q);
            let e = pose_error(&tip, target);
            let (ep, er) = norms(&e);
            last = (ep, er);
            if ep < c.pos_tol_m && er < c.rot_tol_rad {
                return Attempt {
                    q,
                    converged: true,
                    at_limit,
                    iterations: it + 1,
                    pos_err_m: ep,
                    rot_err_rad: er,
                };
            }
            if it % WINDOW == 0 {
                let err = ep + er;
                if err > 0.75 * checkpoint {
                    return Attempt {
                        q,
                        converged: false,
                        at_limit,
                        iterations: it + 1,
                        pos_err_m: ep,
                        rot_err_rad: er,
                    };
                }
                checkpoint = err;
            }
            // Levenberg-Marquardt damping that vanishes with the error (Sugihara 2011).
            let lambda = 0.5 * e.norm_squared() + c.base_damping;
            let mut dq = SVector::<f64, N>::zeros();
            // Up to two passes: joints that the first step would push through a limit are
            // frozen (their Jacobian column removed) and the step is recomputed without them.
            for _pass in 0..2 {
                let mut a: SMatrix<f64, 6, 6> = jac * jac.transpose();
                for k in 0..6 {
                    a[(k, k)] += lambda;
                }
                let Some(chol) = a.cholesky() else {
                    break;
                };
                dq = jac.transpose() * chol.solve(&e);
                let mut frozen = false;
                for i in 0..N {
                    let out = (q[i] <= self.lower[i] && dq[i] < 0.0)
                        || (q[i] >= self.upper[i] && dq[i] > 0.0);
                    if out && jac.column(i).iter().any(|v| *v != 0.0) {
                        jac.column_mut(i).fill(0.0);
                        frozen = true;
                    }
                }
                if !frozen {
                    break;
                }
            }
            let biggest = dq.amax();
            if biggest > c.max_step_rad {
                dq *= c.max_step_rad / biggest;
            }
            for i in 0..N {
                q[i] += dq[i];
            }
            at_limit = self.clamp(&mut q);
        }
        Attempt {
            q,
            converged: false,
            at_limit,
            iterations: c.max_iters_per_attempt,
            pos_err_m: last.0,
            rot_err_rad: last.1,
        }
    }

    /// Moves a converged solution toward `home` in the Jacobian's null space, keeping the pose
    /// within tolerance; returns the last configuration that still met it.
    fn toward_seed(
        &self,
        target: &Isometry3<f64>,
        best: Attempt<N>,
        home: &[f64; N],
    ) -> Attempt<N> {
        let c = &self.config;
        if c.null_space_gain <= 0.0 || c.null_space_iters == 0 {
            return best;
        }
        let mut best = best;
        let mut q = best.q;
        for _ in 0..c.null_space_iters {
            let (tip, jac) = self.arm.fk_jacobian(&q);
            let e = pose_error(&tip, target);
            let (ep, er) = norms(&e);
            best.iterations += 1;
            if ep < c.pos_tol_m && er < c.rot_tol_rad {
                best.q = q;
                best.pos_err_m = ep;
                best.rot_err_rad = er;
            } else if q != best.q {
                break;
            }
            let z = SVector::<f64, N>::from_fn(|i, _| {
                let pull = c.null_space_gain * (home[i] - q[i]);
                // A joint on a limit does not take part in the pull toward it.
                let blocked =
                    (q[i] <= self.lower[i] && pull < 0.0) || (q[i] >= self.upper[i] && pull > 0.0);
                if blocked {
                    0.0
                } else {
                    pull
                }
            });
            let mut a: SMatrix<f64, 6, 6> = jac * jac.transpose();
            for k in 0..6 {
                a[(k, k)] += c.base_damping;
            }
            let Some(chol) = a.cholesky() else { break };
            let mut zp = z - jac.transpose() * chol.solve(&(jac * z));
            let zn = zp.norm();
            // Already the closest point of the self-motion manifold (to this precision).
            if zn < NULL_DONE_RAD {
                break;
            }
            if zn > MAX_PULL_RAD {
                zp *= MAX_PULL_RAD / zn;
            }
            let dq = jac.transpose() * chol.solve(&e) + zp;
            for i in 0..N {
                q[i] += dq[i];
            }
            self.clamp(&mut q);
        }
        let (tip, _) = self.arm.fk_jacobian(&q);
        let (ep, er) = norms(&pose_error(&tip, target));
        if ep < c.pos_tol_m && er < c.rot_tol_rad {
            best.q = q;
            best.pos_err_m = ep;
            best.rot_err_rad = er;
        }
        best
    }

    /// One damped-least-squares step toward `target` from `q` (PartManip's controller uses
    /// `lambda = 0.05`): `q + J^T (J J^T + lambda^2 I)^-1 e`, clamped to the limits.
    pub fn dls_step(
        &self,
        target: &Isometry3<f64>,
        q: &[f64; N],
        lambda: f64,
    ) -> Result<[f64; N], IkError> {
        if q.iter().any(|v| !v.is_finite()) || !lambda.is_finite() || lambda <= 0.0 {
            return Err(IkError::InvalidInput(
                "configuration or lambda is not finite",
            ));
        }
        let (tip, jac) = self.arm.fk_jacobian(q);
        let e = pose_error(&tip, target);
        if e.iter().any(|v| !v.is_finite()) {
            return Err(IkError::InvalidInput("target pose is not finite"));
        }
        let mut a: SMatrix<f64, 6, 6> = jac * jac.transpose();
        for k in 0..6 {
            a[(k, k)] += lambda * lambda;
        }
        let chol = a.cholesky().ok_or(IkError::InvalidInput(
            "damped system is not positive definite",
        ))?;
        let dq = jac.transpose() * chol.solve(&e);
        let mut out: [f64; N] = std::array::from_fn(|i| q[i] + dq[i]);
        self.clamp(&mut out);
        Ok(out)
    }
}

/// The null-space pull stops when its projected step is below this.
const NULL_DONE_RAD: f64 = 1e-3;
/// Largest null-space pull per iteration (keeps the pose inside the tolerance).
const MAX_PULL_RAD: f64 = 0.05;

struct Attempt<const N: usize> {
    q: [f64; N],
    converged: bool,
    at_limit: bool,
    iterations: u32,
    pos_err_m: f64,
    rot_err_rad: f64,
}
