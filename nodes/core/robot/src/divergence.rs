//! The divergence monitor: in a twin deployment the controller commands a real arm whose state
//! comes back over the network. When that state stops coming (stale), keeps coming unchanged
//! (frozen driver: the header stamp stops advancing), or no longer follows the commands, the
//! monitor latches a [`Halt`] and the controller commands nothing until it is re-enabled.
//!
//! "Follows" allows for the arm's lag: the measured position is compared with every command of
//! the last `lag_s` (and the newest one), and the nearest of them counts. A position-controlled
//! arm with latency and a finite bandwidth passes through the recent commands a little late; an
//! arm that stopped drifts away from all of them.

use crate::panda::DOF;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;
use thiserror::Error;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DivergenceConfig {
    /// Off by default: the plain controller resumes by itself when the state recovers (as in
    /// sim); a twin deployment turns the monitor on (`assets/launch/twin.yaml`).
    pub enabled: bool,
    /// Halt when no new joint state (one whose header stamp advanced) came for this long.
    pub stale_s: f64,
    /// Halt when the measured arm is farther than this from every recent command ...
    pub max_error_rad: f64,
    /// ... continuously for this long.
    pub for_s: f64,
    /// How far the measured state may lag the commands: command latency, the arm's response
    /// and the joint-state period together.
    pub lag_s: f64,
}

impl Default for DivergenceConfig {
    fn default() -> Self {
        Self {
            enabled: false,
            stale_s: 0.5,
            max_error_rad: 0.1,
            for_s: 0.3,
            lag_s: 0.25,
        }
    }
}

impl DivergenceConfig {
    pub fn validate(&self) -> Result<(), String> {
        for (name, v) in [
            ("divergence.stale_s", self.stale_s),
            ("divergence.max_error_rad", self.max_error_rad),
            ("divergence.lag_s", self.lag_s),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{name} must be finite and > 0, got {v}"));
            }
        }
        if !(self.for_s.is_finite() && self.for_s >= 0.0) {
            return Err(format!(
                "divergence.for_s must be finite and >= 0, got {}",
                self.for_s
            ));
        }
        Ok(())
    }
}

/// Why the monitor halted commanding.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Halt {
    #[error(
        "the robot's joint state is stale: nothing new for {age_s:.3} s (divergence.stale_s {limit_s})"
    )]
    Stale { age_s: f64, limit_s: f64 },
    #[error(
        "the robot's joint state is frozen: samples arrive but their stamp has not advanced for {age_s:.3} s (divergence.stale_s {limit_s})"
    )]
    Frozen { age_s: f64, limit_s: f64 },
    #[error(
        "the robot stopped following: {joint} is {error_rad:.3} rad from every command of the last {lag_s} s, for {for_s:.3} s (divergence.max_error_rad {limit_rad}, divergence.for_s {limit_for_s})"
    )]
    NotFollowing {
        joint: String,
        error_rad: f64,
        for_s: f64,
        lag_s: f64,
        limit_rad: f64,
        limit_for_s: f64,
    },
    #[error(
        "the robot stopped following: {joint} is {error_rad:.3} rad from every command of the last {lag_s} s (max_tracking_error_rad {limit_rad})"
    )]
    FarFromCommands {
        joint: String,
        error_rad: f64,
        lag_s: f64,
        limit_rad: f64,
    },
    /// The robot's side refused or aborted a command (a trajectory goal rejected, aborted).
    #[error("{reason}")]
    Cell { reason: String },
}

/// The monitor's state. The controller core feeds it samples and commands and asks it once per
/// tick; it is plain data, so the core stays deterministic.
#[derive(Debug, Clone)]
pub struct DivergenceMonitor {
    cfg: DivergenceConfig,
    /// Hard limit: beyond it the monitor halts at once.
    max_tracking_error_rad: f64,
    /// Arrival time of the newest sample, and of the newest one whose stamp advanced.
    arrived_s: Option<f64>,
    fresh_s: Option<f64>,
    last_header_s: Option<f64>,
    /// Commands sent, oldest first: (time, positions).
    sent: VecDeque<(f64, [f64; DOF])>,
    /// Since when the error has been above `max_error_rad`.
    diverging_since: Option<f64>,
    /// Since when the robot's controller can hear the commands (None: it cannot; a command
    /// sent then never arrives, so not following it is no fault). Linked from the start
    /// unless told otherwise.
    linked_since: Option<f64>,
    halt: Option<Halt>,
}

impl DivergenceMonitor {
    pub fn new(cfg: DivergenceConfig, max_tracking_error_rad: f64) -> Self {
        Self {
            cfg,
            max_tracking_error_rad,
            arrived_s: None,
            fresh_s: None,
            last_header_s: None,
            sent: VecDeque::new(),
            diverging_since: None,
            linked_since: Some(f64::NEG_INFINITY),
            halt: None,
        }
    }

    pub fn config(&self) -> &DivergenceConfig {
        &self.cfg
    }

    pub fn halted(&self) -> Option<&Halt> {
        self.halt.as_ref()
    }

    /// Whether the robot's controller can hear the commands.
    pub fn linked(&self) -> bool {
        self.linked_since.is_some()
    }

    /// A complete joint state arrived at `arrival_s`; `header_s` is its header stamp, when the
    /// publisher sets one (a stamp that repeats means the driver republishes an old sample).
    pub fn on_sample(&mut self, arrival_s: f64, header_s: Option<f64>) {
        self.arrived_s = Some(arrival_s);
        let advanced = match (header_s, self.last_header_s) {
            (Some(h), Some(prev)) => h != prev,
            _ => true,
        };
        if advanced {
            self.fresh_s = Some(arrival_s);
        }
        if header_s.is_some() {
            self.last_header_s = header_s;
        }
    }

    /// A command (or hold) went to the arm at `now_s` (kept only while the monitor judges:
    /// off, nothing would ever prune them).
    pub fn on_command(&mut self, now_s: f64, q: &[f64; DOF]) {
        if self.cfg.enabled && self.linked_since.is_some() {
            self.sent.push_back((now_s, *q));
        }
    }

    /// The link to the robot's controller came up or went away at `now_s`. Following is
    /// judged only on commands sent over a live link, and only once the first of them has had
    /// `lag_s` to act.
    pub fn set_linked(&mut self, linked: bool, now_s: f64) {
        if linked != self.linked_since.is_some() {
            self.linked_since = linked.then_some(now_s);
            self.forget_commands();
        }
    }

    /// The robot's side reported a fault: halt (whether or not the checks are enabled).
    pub fn fault(&mut self, reason: String) {
        if self.halt.is_none() {
            self.halt = Some(Halt::Cell { reason });
        }
    }

    /// Forget the commands (the controller restarts from the measured position).
    pub fn forget_commands(&mut self) {
        self.sent.clear();
        self.diverging_since = None;
    }

    /// Clears a halt (re-enable); the state freshness is kept, so a still-stale robot halts
    /// again on the next check, with the reason.
    pub fn resume(&mut self) {
        self.halt = None;
        self.forget_commands();
    }

    /// The staleness check, at `now_s`; latches and returns the halt.
    pub fn check_fresh(&mut self, now_s: f64) -> Option<&Halt> {
        if !self.cfg.enabled || self.halt.is_some() {
            return self.halt.as_ref();
        }
        let (Some(fresh), Some(arrived)) = (self.fresh_s, self.arrived_s) else {
            return None;
        };
        let age_s = now_s - fresh;
        if age_s.is_nan() || age_s > self.cfg.stale_s {
            let limit_s = self.cfg.stale_s;
            // Samples still arriving recently, only their stamp stuck: a frozen driver.
            let frozen = now_s - arrived <= self.cfg.stale_s && arrived > fresh;
            self.halt = Some(if frozen {
                Halt::Frozen { age_s, limit_s }
            } else {
                Halt::Stale { age_s, limit_s }
            });
        }
        self.halt.as_ref()
    }

    /// The following check, with the measured arm position at `now_s`.
    pub fn check_following(
        &mut self,
        now_s: f64,
        measured: &[f64; DOF],
        joint_names: &[String; DOF],
    ) -> Option<&Halt> {
        if !self.cfg.enabled || self.halt.is_some() {
            return self.halt.as_ref();
        }
        // `!(a >= b)` so that a NaN time does not judge.
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !self
            .linked_since
            .is_some_and(|t| now_s - t >= self.cfg.lag_s)
        {
            return None;
        }
        let keep_after = now_s - self.cfg.lag_s;
        while self.sent.len() > 1 && self.sent.front().is_some_and(|(t, _)| *t < keep_after) {
            self.sent.pop_front();
        }
        let (joint, error_rad) =
            nearest_command(measured, self.sent.iter().map(|(_, q)| q.as_slice()))?;
        let joint = joint_names
            .get(joint)
            .cloned()
            .unwrap_or_else(|| format!("joint {}", joint + 1));
        // Written so that a NaN error counts as far.
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        let far = !(error_rad <= self.max_tracking_error_rad);
        if far {
            self.halt = Some(Halt::FarFromCommands {
                joint,
                error_rad,
                lag_s: self.cfg.lag_s,
                limit_rad: self.max_tracking_error_rad,
            });
        } else if error_rad > self.cfg.max_error_rad {
            let since = *self.diverging_since.get_or_insert(now_s);
            if now_s - since >= self.cfg.for_s {
                self.halt = Some(Halt::NotFollowing {
                    joint,
                    error_rad,
                    for_s: now_s - since,
                    lag_s: self.cfg.lag_s,
                    limit_rad: self.cfg.max_error_rad,
                    limit_for_s: self.cfg.for_s,
                });
            }
        } else {
            self.diverging_since = None;
        }
        self.halt.as_ref()
    }
}

/// Of `commands`, the one nearest `measured`, each judged on its farthest joint: that joint and
/// its error (rad). None when there are no commands.
pub(crate) fn nearest_command<'a>(
    measured: &[f64; DOF],
    commands: impl Iterator<Item = &'a [f64]>,
) -> Option<(usize, f64)> {
    commands
        .map(|q| {
            (0..DOF)
                .map(|i| (i, (measured[i] - q[i]).abs()))
                .fold((0, 0.0), |a, b| if b.1 > a.1 { b } else { a })
        })
        .min_by(|a, b| a.1.total_cmp(&b.1))
}
