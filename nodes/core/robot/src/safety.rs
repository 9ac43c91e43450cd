//! The safety filter: the one function every outgoing joint command passes through.
//!
//! The arm's commanded motion is a chain of knots every `dt`, each a joint state (position,
//! velocity, acceleration), joined by constant-jerk segments: the cubic between two knots is
//! exactly what a joint_trajectory_controller executes between two points that carry positions,
//! velocities and accelerations (its quintic spline reproduces a cubic), so the limits checked
//! here hold on the motion the controller plays at 1 kHz, not only on the points.
//!
//! [`SafetyLimits::filter`] chooses the next knot: as far toward the requested position as the
//! position (with margin), velocity, acceleration, jerk and step limits allow over the whole
//! segment, and only one from which a jerk-limited stop inside the position limits still
//! exists (checked by playing a fixed braking policy to rest). The braking policy's own next
//! knot is always such a knot again, so the filter never runs out of safe commands; anything it
//! cannot make safe is an error, never an emitted command. [`SafetyLimits::stop`] gives that
//! stop's knots, ending exactly at rest: appended to every command, they make the robot's
//! controller stop within the limits by itself when commands cease.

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
    /// Largest change of one joint between two knots.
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

/// A knot: position, velocity and acceleration (the last emitted command's end state).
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

    /// At rest: zero velocity and acceleration on every joint.
    pub fn is_at_rest(&self) -> bool {
        self.qd.iter().chain(&self.qdd).all(|v| *v == 0.0)
    }
}

/// A knot that passed the filter; also the next [`SafetyState`].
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

/// Internal limits sit this fraction inside the configured ones, so values a receiver
/// recomputes from the emitted knots stay within the configured limits despite rounding.
const SHRINK: f64 = 1e-7;
/// Velocities (rad/s) and accelerations (rad/s^2) below this are zero.
const REST_EPS: f64 = 1e-12;
/// Braking longer than this many knots counts as "cannot stop".
const MAX_BRAKE_STEPS: usize = 100_000;

/// One joint's knot.
#[derive(Debug, Clone, Copy, PartialEq)]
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

    fn check(&self, state: &SafetyState, requested: &[f64], dt: f64) -> Result<(), SafetyError> {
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
        if let Some(joint) = requested.iter().position(|v| !v.is_finite()) {
            return Err(SafetyError::NonFinite { joint });
        }
        for (i, lim) in self.joints.iter().enumerate() {
            let s = joint_state(state, i);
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
        }
        Ok(())
    }

    /// The next knot, `dt` after `state` (the previous knot, or [`SafetyState::at_rest`]),
    /// toward the `requested` joint positions.
    pub fn filter(
        &self,
        state: &SafetyState,
        requested: &[f64],
        dt: f64,
    ) -> Result<Command, SafetyError> {
        self.check(state, requested, dt)?;
        let n = self.dof();
        let mut out = Command {
            q: vec![0.0; n],
            qd: vec![0.0; n],
            qdd: vec![0.0; n],
            limited: false,
        };
        for (i, lim) in self.joints.iter().enumerate() {
            let (next, limited) = joint_step(lim, joint_state(state, i), requested[i], dt)
                .ok_or(SafetyError::Infeasible { joint: i })?;
            out.q[i] = next.q;
            out.qd[i] = next.v;
            out.qdd[i] = next.a;
            out.limited |= limited;
        }
        Ok(out)
    }

    /// The knots, every `dt`, of the braking policy's stop from `state`, the last one exactly
    /// at rest (all joints together; a joint at rest early stays there). Empty at rest.
    pub fn stop(&self, state: &SafetyState, dt: f64) -> Result<Vec<SafetyState>, SafetyError> {
        self.check(state, &state.q, dt)?;
        let per_joint: Vec<Vec<St>> = self
            .joints
            .iter()
            .enumerate()
            .map(|(i, lim)| {
                stop_knots(lim, joint_state(state, i), dt)
                    .ok_or(SafetyError::Infeasible { joint: i })
            })
            .collect::<Result<_, _>>()?;
        let len = per_joint.iter().map(Vec::len).max().unwrap_or(0);
        Ok((0..len)
            .map(|k| {
                let at = |i: usize| {
                    let knots = &per_joint[i];
                    knots
                        .get(k)
                        .or(knots.last())
                        .copied()
                        .unwrap_or(joint_state(state, i))
                };
                SafetyState {
                    q: (0..self.dof()).map(|i| at(i).q).collect(),
                    qd: (0..self.dof()).map(|i| at(i).v).collect(),
                    qdd: (0..self.dof()).map(|i| at(i).a).collect(),
                }
            })
            .collect())
    }

    /// Whether the constant-jerk segment from knot `a` to knot `b` over `h` keeps every limit
    /// (position, velocity, acceleration, jerk, step) over its whole duration, with relative
    /// slack `tol`: what an independent check of emitted commands asks.
    pub fn segment_within(&self, a: &SafetyState, b: &SafetyState, h: f64, tol: f64) -> bool {
        self.config.lower_rad.iter().enumerate().all(|(i, lo)| {
            let c = &self.config;
            let lim = Joint {
                lo: lo + c.position_margin_rad - tol,
                hi: c.upper_rad[i] - c.position_margin_rad + tol,
                v: c.max_vel_rad_s[i] * (1.0 + tol),
                a: c.max_acc_rad_s2[i] * (1.0 + tol),
                j: c.max_jerk_rad_s3[i] * (1.0 + tol),
                step: c.max_step_rad * (1.0 + tol),
            };
            let (s, e) = (joint_state(a, i), joint_state(b, i));
            let j = (e.a - s.a) / h;
            segment(&lim, s, e.a, h).is_some_and(|n| {
                let scale = 1.0 + s.q.abs() + s.v.abs() + s.a.abs();
                (n.q - e.q).abs() <= tol * scale
                    && (n.v - e.v).abs() <= tol * scale
                    && j.abs() <= lim.j
            })
        })
    }
}

fn joint_state(s: &SafetyState, i: usize) -> St {
    St {
        q: s.q[i],
        v: s.qd[i],
        a: s.qdd[i],
    }
}

/// The knot `h` after `s` when the acceleration goes linearly to `a1` (constant jerk), or
/// `None` if the segment breaks a limit anywhere along it.
fn segment(lim: &Joint, s: St, a1: f64, h: f64) -> Option<St> {
    let j = (a1 - s.a) / h;
    let v_at = |t: f64| s.v + s.a * t + 0.5 * j * t * t;
    let q_at = |t: f64| s.q + s.v * t + 0.5 * s.a * t * t + j * t * t * t / 6.0;
    // Values this small are rounding left over from a stop: exact zeros keep "at rest" exact.
    let snap = |x: f64| if x.abs() < REST_EPS { 0.0 } else { x };
    let n = St {
        q: q_at(h),
        v: snap(v_at(h)),
        a: snap(a1),
    };
    let finite = n.q.is_finite() && n.v.is_finite() && n.a.is_finite();
    // Acceleration is linear and velocity quadratic in t: their extremes are at the ends or
    // where the next derivative vanishes inside the segment.
    let t_flat = if j != 0.0 { -s.a / j } else { 0.0 };
    let v_peak = if t_flat > 0.0 && t_flat < h {
        v_at(t_flat).abs()
    } else {
        0.0
    };
    // Position is cubic: its extremes inside are where the velocity crosses zero.
    let mut q_lo = n.q.min(s.q);
    let mut q_hi = n.q.max(s.q);
    for t in velocity_roots(s, j, h) {
        let q = q_at(t);
        q_lo = q_lo.min(q);
        q_hi = q_hi.max(q);
    }
    let ok = finite
        && j.abs() <= lim.j
        && n.a.abs() <= lim.a
        && n.v.abs() <= lim.v
        && v_peak <= lim.v
        && q_lo >= lim.lo
        && q_hi <= lim.hi
        && (n.q - s.q).abs() <= lim.step;
    ok.then_some(n)
}

/// The times in (0, h) where v + a t + j t^2 / 2 = 0.
fn velocity_roots(s: St, j: f64, h: f64) -> Vec<f64> {
    let inside = |t: &f64| *t > 0.0 && *t < h;
    if j == 0.0 {
        return if s.a != 0.0 {
            [-s.v / s.a].into_iter().filter(inside).collect()
        } else {
            vec![]
        };
    }
    let d = s.a * s.a - 2.0 * j * s.v;
    if d < 0.0 {
        return vec![];
    }
    let r = d.sqrt();
    [(-s.a - r) / j, (-s.a + r) / j]
        .into_iter()
        .filter(inside)
        .collect()
}

/// The stop in two knots, exactly at rest: the first segment's jerk brings the velocity to
/// zero by the end of the second, whose jerk brings the acceleration to zero. `None` when
/// either breaks a limit (then braking continues).
fn exact_stop(lim: &Joint, s: St, h: f64) -> Option<[St; 2]> {
    if s.v == 0.0 && s.a == 0.0 {
        return Some([s, s]);
    }
    let j1 = -(s.v + 1.5 * s.a * h) / (h * h);
    let mid = segment(lim, s, s.a + j1 * h, h)?;
    let end = segment(lim, mid, 0.0, h)?;
    (end.v.abs() <= 1e-9 * lim.v).then_some(())?;
    Some([mid, St { v: 0.0, ..end }])
}

/// The braking policy's end acceleration, for moving in +v (mirrored for -v): the hardest
/// deceleration from which ramping the acceleration back to zero at full jerk does not carry
/// the velocity past zero, within this segment's jerk and acceleration bounds.
fn brake_accel(lim: &Joint, s: St, h: f64) -> f64 {
    let sign = if s.v != 0.0 {
        s.v.signum()
    } else {
        -s.a.signum()
    };
    let (v, a) = (sign * s.v, sign * s.a);
    let jj = lim.j;
    // v + (a + a1) h / 2 - a1^2 / (2 J) = 0 for a1 <= 0 (the ramp lands at v = 0).
    let disc = jj * jj * h * h + 4.0 * (2.0 * jj * v + jj * a * h);
    let a1 = if disc >= 0.0 {
        0.5 * (jj * h - disc.sqrt())
    } else {
        a + jj * h // already overshooting: ease off as fast as allowed
    };
    let lo = (a - jj * h).max(-lim.a);
    let hi = (a + jj * h).min(lim.a);
    sign * a1.clamp(lo.min(hi), hi.max(lo))
}

/// The next knot of a stop: the exact two-knot stop's first knot when that stop is possible,
/// else the braking policy's knot.
fn brake_step(lim: &Joint, s: St, h: f64) -> Option<St> {
    match exact_stop(lim, s, h) {
        Some([first, _]) => Some(first),
        None => segment(lim, s, brake_accel(lim, s, h), h),
    }
}

/// The stop's knots from `s`, ending exactly at rest (empty at rest).
fn stop_knots(lim: &Joint, mut s: St, h: f64) -> Option<Vec<St>> {
    let mut knots = vec![];
    for _ in 0..MAX_BRAKE_STEPS {
        if s.v == 0.0 && s.a == 0.0 {
            return Some(knots);
        }
        if let Some([first, last]) = exact_stop(lim, s, h) {
            knots.extend([first, last]);
            return Some(knots);
        }
        s = segment(lim, s, brake_accel(lim, s, h), h)?;
        knots.push(s);
    }
    None
}

fn can_stop(lim: &Joint, mut s: St, h: f64) -> bool {
    for _ in 0..MAX_BRAKE_STEPS {
        if exact_stop(lim, s, h).is_some() {
            return true;
        }
        match segment(lim, s, brake_accel(lim, s, h), h) {
            Some(n) => s = n,
            None => return false,
        }
    }
    false
}

/// The arrival at `goal` exactly at rest in three segments (three jerks solve for position,
/// velocity and acceleration): its first knot, when all three segments keep the limits.
fn arrive(lim: &Joint, s: St, goal: f64, h: f64) -> Option<St> {
    // The end state is affine in the three jerks: find the map from unit jerks.
    let play = |jerks: [f64; 3]| -> St {
        let mut x = s;
        for j in jerks {
            let a1 = x.a + j * h;
            x = St {
                q: x.q + x.v * h + 0.5 * x.a * h * h + j * h * h * h / 6.0,
                v: x.v + 0.5 * (x.a + a1) * h,
                a: a1,
            };
        }
        x
    };
    let base = play([0.0; 3]);
    let col = |k: usize| {
        let mut e = [0.0; 3];
        e[k] = 1.0;
        let x = play(e);
        [x.q - base.q, x.v - base.v, x.a - base.a]
    };
    let m = [col(0), col(1), col(2)];
    let rhs = [goal - base.q, -base.v, -base.a];
    let det = |c: [[f64; 3]; 3]| {
        c[0][0] * (c[1][1] * c[2][2] - c[1][2] * c[2][1])
            - c[1][0] * (c[0][1] * c[2][2] - c[0][2] * c[2][1])
            + c[2][0] * (c[0][1] * c[1][2] - c[0][2] * c[1][1])
    };
    let d = det(m);
    if d == 0.0 || !d.is_finite() {
        return None;
    }
    let jerk = |k: usize| {
        let mut c = m;
        c[k] = rhs;
        det(c) / d
    };
    let (mut x, mut first) = (s, None);
    for k in 0..3 {
        x = segment(lim, x, x.a + jerk(k) * h, h)?;
        first.get_or_insert(x);
    }
    ((x.q - goal).abs() <= 1e-9 && x.v.abs() <= 1e-9 && x.a.abs() <= 1e-6).then_some(())?;
    first
}

/// One joint's next knot toward `target`: the one nearest the exact one-segment reach that can
/// still stop by the target (a virtual limit there, so the joint does not overshoot) and inside
/// the limits; when stopping by the target is no longer possible, the stop's own next knot,
/// which is safe by construction.
fn joint_step(lim: &Joint, s: St, target: f64, h: f64) -> Option<(St, bool)> {
    let goal = target.clamp(lim.lo, lim.hi);
    let mut virt = *lim;
    if goal >= s.q {
        virt.hi = goal.max(s.q);
    } else {
        virt.lo = goal.min(s.q);
    }
    let safe = |lim: &Joint, a1: f64| {
        let n = segment(lim, s, a1, h)?;
        can_stop(lim, n, h).then_some(n)
    };
    // Near the goal: settle on it exactly, at rest.
    if let Some(n) = arrive(lim, s, goal, h).filter(|n| can_stop(lim, *n, h)) {
        return Some((n, goal != target));
    }
    // The end acceleration that reaches the goal exactly at the end of the segment.
    let want = s.a + 6.0 * (goal - s.q - s.v * h - 0.5 * s.a * h * h) / (h * h);
    if let Some(n) = safe(&virt, want) {
        return Some((n, goal != target));
    }
    let (lo, hi) = ((s.a - lim.j * h).max(-lim.a), (s.a + lim.j * h).min(lim.a));
    let want = if lo <= hi { want.clamp(lo, hi) } else { want };
    if let Some(n) = safe(&virt, want) {
        return Some((n, true));
    }
    // Between the stop's own next knot (safe) and the wanted one, the farthest safe.
    let stop = brake_step(&virt, s, h)
        .or_else(|| brake_step(lim, s, h))
        .filter(|n| can_stop(lim, *n, h))?;
    let Some(mut good) = Some(stop).filter(|n| can_stop(&virt, *n, h)) else {
        return Some((stop, true));
    };
    let (mut ok, mut bad) = (stop.a, want);
    for _ in 0..40 {
        let mid = 0.5 * (ok + bad);
        match safe(&virt, mid) {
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

#[cfg(test)]
mod tests {
    use super::*;

    fn joint() -> Joint {
        Joint {
            lo: -2.0,
            hi: 2.0,
            v: 2.0,
            a: 10.0,
            j: 5000.0,
            step: 0.05,
        }
    }

    #[test]
    fn segments_are_checked_inside_not_only_at_the_ends() {
        let lim = joint();
        // Decelerating through zero velocity inside the segment: the position peak is inside.
        let s = St {
            q: 1.99,
            v: 0.5,
            a: -9.0,
        };
        let n = segment(&lim, s, -9.0, 0.1);
        assert!(n.is_none(), "the peak at t = v / a passes the limit: {n:?}");
        let inside = St { q: 1.9, ..s };
        assert!(segment(&lim, inside, -9.0, 0.1).is_some());
    }

    #[test]
    fn stops_end_exactly_at_rest_within_the_limits() {
        let lim = joint();
        for (v, a) in [
            (1.9, 9.0),
            (-1.5, 3.0),
            (0.001, -0.5),
            (0.0, 4.0),
            (2.0, -10.0),
        ] {
            let s = St { q: 0.0, v, a };
            let knots = stop_knots(&lim, s, 0.01).expect("a stop");
            let last = knots.last().copied().unwrap_or(s);
            assert_eq!((last.v, last.a), (0.0, 0.0), "from {s:?}");
            let mut prev = s;
            for k in &knots {
                assert!(
                    segment(&lim, prev, k.a, 0.01).is_some(),
                    "{prev:?} -> {k:?}"
                );
                prev = *k;
            }
        }
    }
}
