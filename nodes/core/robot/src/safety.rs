//! The safety filter: the one function every outgoing joint command passes through.
//!
//! A command is a joint position sent every `dt`; its velocity, acceleration and jerk are the
//! finite differences of successive commands. [`SafetyLimits::filter`] moves as far toward the
//! requested position as position (with margin), velocity, acceleration, jerk and step limits
//! allow, and only emits a state from which a jerk-limited stop inside the position limits still
//! exists (checked by simulating a fixed braking policy). Because that policy is deterministic,
//! its own next step is always such a state again, so with a constant `dt` the filter never runs
//! out of safe commands; anything it cannot make safe is an error, never an emitted command.
//!
//! [`SafetyLimits::filter_step`] emits one command after a shorter interval `h` (a tick taken
//! early, on a new target's arrival) with the finite differences over `h`, and checks the
//! braking at the period `dt` that follows it, so the next `dt` call has a safe command again.
//! It may find none (then it is an error and the caller waits for its regular tick).

use serde::{Deserialize, Serialize};
use thiserror::Error;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SafetyConfig {
    pub lower_rad: Vec<f64>,
    pub upper_rad: Vec<f64>,
    /// Commands stay this far inside the position limits.
    pub position_margin_rad: f64,
    pub max_vel_rad_s: Vec<f64>,
    pub max_acc_rad_s2: Vec<f64>,
    pub max_jerk_rad_s3: Vec<f64>,
    /// Largest change of one joint between two commands.
    pub max_step_rad: f64,
}

#[derive(Debug, Clone, PartialEq, Error)]
pub enum SafetyError {
    #[error("config: {0}")]
    Config(String),
    #[error("expected {expected} joint values, got {got}")]
    WrongLength { expected: usize, got: usize },
    #[error("requested position of joint {joint} is not finite")]
    NonFinite { joint: usize },
    #[error("dt must be finite and > 0, got {0}")]
    BadDt(f64),
    #[error("joint {joint}: current state is outside the limits ({what})")]
    StateOutsideLimits { joint: usize, what: &'static str },
    #[error("joint {joint}: no command keeps a safe stop possible (was dt changed?)")]
    Infeasible { joint: usize },
}

/// The last emitted command: position, and its finite-difference velocity and acceleration.
#[derive(Debug, Clone, PartialEq)]
pub struct SafetyState {
    pub q: Vec<f64>,
    pub qd: Vec<f64>,
    pub qdd: Vec<f64>,
}

impl SafetyState {
    /// At rest at `q` (the measured position when commanding starts).
    pub fn at_rest(q: &[f64]) -> Self {
        Self {
            q: q.to_vec(),
            qd: vec![0.0; q.len()],
            qdd: vec![0.0; q.len()],
        }
    }
}

/// A command that passed the filter; also the next [`SafetyState`].
#[derive(Debug, Clone, PartialEq)]
pub struct Command {
    pub q: Vec<f64>,
    pub qd: Vec<f64>,
    pub qdd: Vec<f64>,
    /// True when some joint was slowed or stopped short of the request.
    pub limited: bool,
}

impl Command {
    pub fn state(&self) -> SafetyState {
        SafetyState {
            q: self.q.clone(),
            qd: self.qd.clone(),
            qdd: self.qdd.clone(),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Joint {
    lo: f64,
    hi: f64,
    v: f64,
    a: f64,
    j: f64,
    step: f64,
}

/// Validated limits (use [`SafetyLimits::new`]).
#[derive(Debug, Clone, PartialEq)]
pub struct SafetyLimits {
    joints: Vec<Joint>,
    config: SafetyConfig,
}

/// Internal limits sit this fraction inside the configured ones, so the finite differences a
/// receiver computes from the emitted positions stay within the configured limits despite
/// rounding.
const SHRINK: f64 = 1e-7;
/// Planned values stay this fraction of the (internal) limits.
const INNER: f64 = 1.0 - 1e-6;
/// Braking simulations longer than this count as "cannot stop".
const MAX_BRAKE_STEPS: usize = 200_000;

#[derive(Debug, Clone, Copy)]
struct St {
    q: f64,
    v: f64,
    a: f64,
}

impl SafetyLimits {
    pub fn new(config: SafetyConfig) -> Result<Self, SafetyError> {
        let n = config.lower_rad.len();
        let c = &config;
        let bad = |m: String| Err(SafetyError::Config(m));
        for (name, len) in [
            ("upper_rad", c.upper_rad.len()),
            ("max_vel_rad_s", c.max_vel_rad_s.len()),
            ("max_acc_rad_s2", c.max_acc_rad_s2.len()),
            ("max_jerk_rad_s3", c.max_jerk_rad_s3.len()),
        ] {
            if len != n {
                return bad(format!("{name} has {len} entries, lower_rad has {n}"));
            }
        }
        if n == 0 {
            return bad("no joints".into());
        }
        if !(c.position_margin_rad.is_finite() && c.position_margin_rad >= 0.0) {
            return bad("position_margin_rad must be finite and >= 0".into());
        }
        if !(c.max_step_rad.is_finite() && c.max_step_rad > 0.0) {
            return bad("max_step_rad must be finite and > 0".into());
        }
        let mut joints = Vec::with_capacity(n);
        for i in 0..n {
            let lo = c.lower_rad[i] + c.position_margin_rad;
            let hi = c.upper_rad[i] - c.position_margin_rad;
            if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                return bad(format!(
                    "joint {i}: empty or non-finite position range after margin"
                ));
            }
            let pos = |v: f64| v.is_finite() && v > 0.0;
            if !(pos(c.max_vel_rad_s[i]) && pos(c.max_acc_rad_s2[i]) && pos(c.max_jerk_rad_s3[i])) {
                return bad(format!(
                    "joint {i}: velocity, acceleration and jerk limits must be finite and > 0"
                ));
            }
            let k = 1.0 - SHRINK;
            let mid = 0.5 * (lo + hi);
            joints.push(Joint {
                lo: mid + (lo - mid) * k,
                hi: mid + (hi - mid) * k,
                v: c.max_vel_rad_s[i] * k,
                a: c.max_acc_rad_s2[i] * k,
                j: c.max_jerk_rad_s3[i] * k,
                step: c.max_step_rad * k,
            });
        }
        Ok(Self { joints, config })
    }

    pub fn config(&self) -> &SafetyConfig {
        &self.config
    }

    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// Clamps a position into the commandable range (limits with margin).
    pub fn clamp_position(&self, q: &mut [f64]) {
        for (v, j) in q.iter_mut().zip(&self.joints) {
            *v = v.clamp(j.lo, j.hi);
        }
    }

    /// Filters one command. `state` is the previous output (or [`SafetyState::at_rest`]),
    /// `requested` the wanted joint positions, `dt` the command period in seconds.
    pub fn filter(
        &self,
        state: &SafetyState,
        requested: &[f64],
        dt: f64,
    ) -> Result<Command, SafetyError> {
        self.filter_step(state, requested, dt, dt)
    }

    /// Filters one command emitted `step_dt` after the previous one (`0 < step_dt <= dt`), the
    /// commands after it coming every `dt`: its velocity, acceleration and jerk are the finite
    /// differences over `step_dt`, and a stop from it must exist at period `dt`. Only
    /// `step_dt == dt` is sure to have a safe command ([`SafetyError::Infeasible`] otherwise).
    pub fn filter_step(
        &self,
        state: &SafetyState,
        requested: &[f64],
        step_dt: f64,
        dt: f64,
    ) -> Result<Command, SafetyError> {
        let n = self.dof();
        for len in [
            requested.len(),
            state.q.len(),
            state.qd.len(),
            state.qdd.len(),
        ] {
            if len != n {
                return Err(SafetyError::WrongLength {
                    expected: n,
                    got: len,
                });
            }
        }
        if !(dt.is_finite() && dt > 0.0) {
            return Err(SafetyError::BadDt(dt));
        }
        if !(step_dt.is_finite() && step_dt > 0.0 && step_dt <= dt) {
            return Err(SafetyError::BadDt(step_dt));
        }
        if let Some(joint) = requested.iter().position(|v| !v.is_finite()) {
            return Err(SafetyError::NonFinite { joint });
        }
        let mut out = Command {
            q: vec![0.0; n],
            qd: vec![0.0; n],
            qdd: vec![0.0; n],
            limited: false,
        };
        for (i, lim) in self.joints.iter().enumerate() {
            let s = St {
                q: state.q[i],
                v: state.qd[i],
                a: state.qdd[i],
            };
            let tol = 1e-6;
            let what = if !(s.q.is_finite() && s.v.is_finite() && s.a.is_finite()) {
                Some("not finite")
            } else if s.q < lim.lo - tol || s.q > lim.hi + tol {
                Some("position")
            } else if s.v.abs() > lim.v * (1.0 + tol) {
                Some("velocity")
            } else if s.a.abs() > lim.a * (1.0 + tol) {
                Some("acceleration")
            } else {
                None
            };
            if let Some(what) = what {
                return Err(SafetyError::StateOutsideLimits { joint: i, what });
            }
            let (next, limited) = self
                .joint_step(lim, s, requested[i], step_dt, dt)
                .ok_or(SafetyError::Infeasible { joint: i })?;
            out.q[i] = next.q;
            out.qd[i] = next.v;
            out.qdd[i] = next.a;
            out.limited |= limited;
        }
        Ok(out)
    }

    /// Best acceleration command for one joint toward `target`: the one nearest the exact
    /// one-step `want` that can still stop by the target (a virtual limit there, so the joint
    /// does not overshoot) and inside the limits; when stopping by the target is no longer
    /// possible, the braking policy's own choice, which is safe by construction (when
    /// `h == dt`). The step lasts `h`; the stops are checked at period `dt`.
    fn joint_step(&self, lim: &Joint, s: St, target: f64, h: f64, dt: f64) -> Option<(St, bool)> {
        let safe_step = |lim: &Joint, s: St, a_cmd: f64| {
            let n = step(lim, s, a_cmd, h)?;
            can_stop(lim, n, dt).then_some(n)
        };
        let want = ((target - s.q) / h - s.v) / h;
        let goal = target.clamp(lim.lo, lim.hi);
        let mut virt = *lim;
        if goal >= s.q {
            virt.hi = goal.max(s.q);
        } else {
            virt.lo = goal.min(s.q);
        }
        if let Some(n) = safe_step(&virt, s, want) {
            return Some((n, goal != target));
        }
        // Cheap bounds first (jerk, acceleration, velocity), then the search.
        let (jdt, amax, vmax) = (INNER * lim.j * h, INNER * lim.a, INNER * lim.v);
        let lo = (s.a - jdt).max(-amax).max((-vmax - s.v) / h);
        let hi = (s.a + jdt).min(amax).min((vmax - s.v) / h);
        let want = if lo <= hi { want.clamp(lo, hi) } else { want };
        if let Some(n) = safe_step(&virt, s, want) {
            return Some((n, true));
        }
        let brake = brake_accel(lim, s, h);
        let Some(mut good) = safe_step(&virt, s, brake) else {
            return safe_step(lim, s, brake).map(|n| (n, true));
        };
        let (mut ok, mut bad) = (brake, want);
        for _ in 0..40 {
            let mid = 0.5 * (ok + bad);
            match safe_step(&virt, s, mid) {
                Some(n) => {
                    ok = mid;
                    good = n;
                }
                None => bad = mid,
            }
            if (bad - ok).abs() <= 1e-9 * lim.a {
                break;
            }
        }
        Some((good, true))
    }
}

/// One step with acceleration command `a_cmd`, expressed as the emitted position and the finite
/// differences a receiver computes from it; `None` if any limit is broken.
fn step(lim: &Joint, s: St, a_cmd: f64, dt: f64) -> Option<St> {
    let q = s.q + (s.v + a_cmd * dt) * dt;
    let v = (q - s.q) / dt;
    let a = (v - s.v) / dt;
    let jerk = (a - s.a) / dt;
    let ok = q.is_finite()
        && q >= lim.lo
        && q <= lim.hi
        && (q - s.q).abs() <= lim.step
        && v.abs() <= lim.v
        && a.abs() <= lim.a
        && jerk.abs() <= lim.j;
    ok.then_some(St { q, v, a })
}

/// Stopped: the next command can hold velocity at zero (and then acceleration) within the
/// acceleration and jerk limits, without moving.
/// Checked with 1 % to spare so that rounding in the two holding steps cannot break a limit.
fn holdable(lim: &Joint, s: St, dt: f64) -> bool {
    let a1 = -s.v / dt;
    let (a, jdt) = (0.99 * lim.a, 0.99 * lim.j * dt);
    a1.abs() <= a && (a1 - s.a).abs() <= jdt && a1.abs() <= jdt
}

/// The braking policy, for moving in +v (mirrored for -v): the hardest deceleration `a'` from
/// which ramping the acceleration back to zero at full jerk does not carry the velocity below
/// zero. With `a' = -m J dt` that ramp removes `J dt^2 * (n m - n (n + 1) / 2)`, `n = floor(m)`,
/// of velocity after this step, which gives `m` in closed form; then clamp to this step's jerk
/// and acceleration bounds.
fn brake_accel(lim: &Joint, s: St, dt: f64) -> f64 {
    if holdable(lim, s, dt) {
        return -s.v / dt;
    }
    // A hair inside the limits: `step` re-derives the values from rounded positions.
    let (jdt, amax) = (INNER * lim.j * dt, INNER * lim.a);
    let lo = (s.a - jdt).max(-amax);
    let hi = (s.a + jdt).min(amax);
    let clamp = |x: f64| x.clamp(lo.min(hi), hi.max(lo));
    if s.v == 0.0 {
        return clamp(0.0);
    }
    let sign = s.v.signum();
    let w = s.v.abs() / (jdt * dt);
    let n = ((-1.0 + (1.0 + 8.0 * w).sqrt()) / 2.0).floor().max(0.0);
    let m = (w + n * (n + 1.0) / 2.0) / (n + 1.0);
    clamp(-sign * (m * jdt).min(amax))
}

fn can_stop(lim: &Joint, mut s: St, dt: f64) -> bool {
    for _ in 0..MAX_BRAKE_STEPS {
        if holdable(lim, s, dt) {
            return true;
        }
        match step(lim, s, brake_accel(lim, s, dt), dt) {
            Some(n) => s = n,
            None => return false,
        }
    }
    false
}
