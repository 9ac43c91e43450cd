//! The episode loop behind `twinloop demo` and `twinloop eval`, as plain logic: which episodes
//! to run, when one has succeeded or timed out, and the summary. The node-side actions (set the
//! twin's episode, reset, read its task status) are behind [`Cell`], so tests drive it with a
//! scripted stand-in.

use std::collections::BTreeMap;

pub use twinloop_common::stats::percentile;
use twinloop_common::stats::wilson;

/// One planned episode: the twin's `split`, `object_index`, `seed`, `task` parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct EpisodePlan {
    pub split: String,
    pub object_index: usize,
    pub seed: u64,
    pub task: String,
    /// For the summary (from the object annotation).
    pub object_id: String,
    pub family: String,
}

/// The task status, as the judge publishes it on `task_success` and `task_progress` (the twin's
/// `/twin/...`, or a real cell's own scoring); when the judge is not the twin, the twin's own
/// progress and the controller's halts too.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Status {
    pub success: Option<bool>,
    pub progress: Option<f64>,
    /// The twin's progress when the judge is elsewhere (its state against the real one).
    pub twin_progress: Option<f64>,
    /// The controller reported a halt, with its reason.
    pub halt: Option<String>,
}

/// What the loop needs from the running system.
pub trait Cell {
    /// Seconds on a monotonic clock.
    fn now_s(&self) -> f64;
    /// Sets the twin's episode and resets it (and the policy); returns the twin's message.
    fn start_episode(&mut self, ep: &EpisodePlan) -> Result<String, String>;
    /// Task status messages that arrived since the last call, oldest first.
    fn poll_status(&mut self) -> Vec<Status>;
    /// Waits about `dt_s`; false when the user asked to stop (Ctrl-C) or the system failed
    /// (the reason then comes from [`Cell::failure`]).
    fn wait(&mut self, dt_s: f64) -> bool;
    /// Why `wait` returned false, if the system failed (None: the user stopped it).
    fn failure(&mut self) -> Option<String>;
}

#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    Success,
    Timeout,
    /// The episode could not be set up (reset failed, service missing).
    Error(String),
    /// Stopped by the user or a failing node before it ended.
    Interrupted,
}

#[derive(Clone, Debug, PartialEq)]
pub struct EpisodeResult {
    pub plan: EpisodePlan,
    pub outcome: Outcome,
    /// From the reset's answer to success (or the end).
    pub time_s: f64,
    /// Best progress seen (m for drawers, rad for doors).
    pub max_progress: f64,
    /// Judged elsewhere than in the twin: the largest and the last |judge's progress - twin's
    /// progress| (the twin's part state against the real one, m or rad).
    pub state_error: Option<(f64, f64)>,
    /// The controller's halts during the episode, their reasons in order.
    pub halts: Vec<String>,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoopOptions {
    pub episode_timeout_s: f64,
    /// Progress events at most this often.
    pub progress_every_s: f64,
    pub poll_s: f64,
}

impl Default for LoopOptions {
    fn default() -> Self {
        LoopOptions {
            episode_timeout_s: 40.0,
            progress_every_s: 1.0,
            poll_s: 0.05,
        }
    }
}

/// What the loop reports as it goes (printed by the CLI).
#[derive(Clone, Debug, PartialEq)]
pub enum Event<'a> {
    Starting {
        index: usize,
        count: usize,
        plan: &'a EpisodePlan,
    },
    Reset(String),
    Progress {
        index: usize,
        elapsed_s: f64,
        progress: f64,
    },
    Finished {
        index: usize,
        result: &'a EpisodeResult,
    },
}

/// Runs the episodes in order. A status counts for an episode only after the first `success =
/// false` seen since its reset: a sample of the previous (solved) episode still in flight
/// cannot make a fresh one look solved.
pub fn run_episodes(
    cell: &mut dyn Cell,
    plans: &[EpisodePlan],
    opts: &LoopOptions,
    report: &mut dyn FnMut(Event),
) -> Vec<EpisodeResult> {
    let mut results = Vec::new();
    let mut stopped = false;
    for (index, plan) in plans.iter().enumerate() {
        if stopped {
            break;
        }
        report(Event::Starting {
            index,
            count: plans.len(),
            plan,
        });
        let reset = cell.start_episode(plan);
        let t0 = cell.now_s();
        let msg = match reset {
            Ok(m) => m,
            Err(e) => {
                let result = EpisodeResult {
                    plan: plan.clone(),
                    outcome: Outcome::Error(e),
                    time_s: 0.0,
                    max_progress: 0.0,
                    state_error: None,
                    halts: vec![],
                };
                report(Event::Finished {
                    index,
                    result: &result,
                });
                results.push(result);
                continue;
            }
        };
        report(Event::Reset(msg));
        let mut armed = false;
        let mut progress = 0.0f64;
        let mut max_progress = 0.0f64;
        let (mut twin, mut state_error, mut halts) = (None, None::<(f64, f64)>, vec![]);
        let mut next_report = t0 + opts.progress_every_s;
        let outcome = loop {
            let mut solved = false;
            for s in cell.poll_status() {
                if s.success == Some(false) {
                    armed = true;
                }
                if let Some(h) = s.halt {
                    halts.push(h);
                }
                if armed {
                    if let Some(t) = s.twin_progress.filter(|p| p.is_finite()) {
                        twin = Some(t);
                    }
                    if let Some(p) = s.progress.filter(|p| p.is_finite()) {
                        progress = p;
                        max_progress = max_progress.max(p);
                        if let Some(t) = twin {
                            let e = (p - t).abs();
                            state_error = Some((state_error.map_or(e, |(m, _)| m.max(e)), e));
                        }
                    }
                    if s.success == Some(true) {
                        solved = true;
                    }
                }
            }
            let now = cell.now_s();
            if solved {
                break Outcome::Success;
            }
            if now - t0 >= opts.episode_timeout_s {
                break Outcome::Timeout;
            }
            if now >= next_report {
                next_report = now + opts.progress_every_s;
                report(Event::Progress {
                    index,
                    elapsed_s: now - t0,
                    progress,
                });
            }
            if !cell.wait(opts.poll_s) {
                stopped = true;
                break Outcome::Interrupted;
            }
        };
        let result = EpisodeResult {
            plan: plan.clone(),
            outcome,
            time_s: cell.now_s() - t0,
            max_progress,
            state_error,
            halts,
        };
        report(Event::Finished {
            index,
            result: &result,
        });
        results.push(result);
    }
    results
}

#[derive(Clone, Debug, PartialEq)]
pub struct Tally {
    pub successes: usize,
    /// Episodes that ran to an end (success or timeout); errors and interruptions are not
    /// trials.
    pub trials: usize,
}

impl Tally {
    pub fn rate(&self) -> f64 {
        if self.trials == 0 {
            0.0
        } else {
            self.successes as f64 / self.trials as f64
        }
    }
    pub fn interval95(&self) -> (f64, f64) {
        wilson(self.successes, self.trials, 1.96)
    }
}

fn tally<'a>(results: impl Iterator<Item = &'a EpisodeResult>) -> Tally {
    let mut t = Tally {
        successes: 0,
        trials: 0,
    };
    for r in results {
        match r.outcome {
            Outcome::Success => {
                t.successes += 1;
                t.trials += 1;
            }
            Outcome::Timeout => t.trials += 1,
            Outcome::Error(_) | Outcome::Interrupted => {}
        }
    }
    t
}

pub fn overall(results: &[EpisodeResult]) -> Tally {
    tally(results.iter())
}

pub fn by_family(results: &[EpisodeResult]) -> BTreeMap<String, Tally> {
    let mut families: Vec<&str> = results.iter().map(|r| r.plan.family.as_str()).collect();
    families.sort_unstable();
    families.dedup();
    families
        .into_iter()
        .map(|f| {
            (
                f.to_string(),
                tally(results.iter().filter(|r| r.plan.family == f)),
            )
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A scripted system: time advances by each wait; per episode a list of (time after
    /// reset, status) samples.
    struct Script {
        t: f64,
        reset_at: f64,
        episodes: Vec<Result<Vec<(f64, Status)>, String>>,
        current: Vec<(f64, Status)>,
        stale: Vec<Status>,
        stop_at: Option<f64>,
    }

    fn st(success: bool, progress: f64) -> Status {
        Status {
            success: Some(success),
            progress: Some(progress),
            ..Default::default()
        }
    }

    impl Cell for Script {
        fn now_s(&self) -> f64 {
            self.t
        }
        fn start_episode(&mut self, _ep: &EpisodePlan) -> Result<String, String> {
            self.reset_at = self.t;
            let ep = self.episodes.remove(0)?;
            self.current = ep;
            Ok("reset".into())
        }
        fn poll_status(&mut self) -> Vec<Status> {
            let mut out: Vec<Status> = self.stale.drain(..).collect();
            let dt = self.t - self.reset_at;
            while self.current.first().is_some_and(|(at, _)| *at <= dt) {
                out.push(self.current.remove(0).1);
            }
            out
        }
        fn wait(&mut self, dt_s: f64) -> bool {
            self.t += dt_s;
            self.stop_at.is_none_or(|s| self.t < s)
        }
        fn failure(&mut self) -> Option<String> {
            None
        }
    }

    fn plan(family: &str) -> EpisodePlan {
        EpisodePlan {
            split: "heldout_intra".into(),
            object_index: 0,
            seed: 0,
            task: "open_drawer".into(),
            object_id: "x".into(),
            family: family.into(),
        }
    }

    #[test]
    fn success_timeout_error_and_stale_samples() {
        let mut cell = Script {
            t: 0.0,
            reset_at: 0.0,
            episodes: vec![
                Ok(vec![
                    (0.5, st(false, 0.0)),
                    (2.0, st(false, 0.1)),
                    (3.0, st(true, 0.21)),
                ]),
                Ok(vec![(0.5, st(false, 0.0)), (1.0, st(false, 0.05))]),
                Err("no such object".into()),
            ],
            current: vec![],
            stale: vec![],
            stop_at: None,
        };
        let opts = LoopOptions {
            episode_timeout_s: 5.0,
            progress_every_s: 1.0,
            poll_s: 0.1,
        };
        let plans = vec![plan("a"), plan("a"), plan("b")];
        let mut progress_events = 0;
        let r = run_episodes(&mut cell, &plans, &opts, &mut |e| {
            if matches!(e, Event::Progress { .. }) {
                progress_events += 1;
            }
        });
        assert_eq!(r[0].outcome, Outcome::Success);
        assert!((r[0].time_s - 3.0).abs() < 0.11, "{}", r[0].time_s);
        assert!((r[0].max_progress - 0.21).abs() < 1e-9);
        assert_eq!(r[1].outcome, Outcome::Timeout);
        assert!((r[1].max_progress - 0.05).abs() < 1e-9);
        assert_eq!(r[2].outcome, Outcome::Error("no such object".into()));
        assert!(progress_events >= 6);
        let t = overall(&r);
        assert_eq!((t.successes, t.trials), (1, 2));
        let fam = by_family(&r);
        assert_eq!(fam["a"].trials, 2);
        assert_eq!(fam["b"].trials, 0);
    }

    #[test]
    fn a_solved_sample_from_before_the_reset_does_not_count() {
        let mut cell = Script {
            t: 0.0,
            reset_at: 0.0,
            episodes: vec![Ok(vec![(1.0, st(false, 0.0))])],
            current: vec![],
            stale: vec![st(true, 0.3)],
            stop_at: None,
        };
        let opts = LoopOptions {
            episode_timeout_s: 2.0,
            ..Default::default()
        };
        let r = run_episodes(&mut cell, &[plan("a")], &opts, &mut |_| {});
        assert_eq!(r[0].outcome, Outcome::Timeout);
        assert_eq!(r[0].max_progress, 0.0);
    }

    #[test]
    fn a_stop_ends_the_run() {
        let mut cell = Script {
            t: 0.0,
            reset_at: 0.0,
            episodes: vec![Ok(vec![]), Ok(vec![])],
            current: vec![],
            stale: vec![],
            stop_at: Some(1.0),
        };
        let r = run_episodes(
            &mut cell,
            &[plan("a"), plan("a")],
            &LoopOptions::default(),
            &mut |_| {},
        );
        assert_eq!(r.len(), 1);
        assert_eq!(r[0].outcome, Outcome::Interrupted);
        assert_eq!(overall(&r).trials, 0);
    }
}
