//! The supervision rules as plain logic over time: when to start, restart (with backoff), stop
//! and escalate, and the launch's exit code. The process layer (`process.rs`) carries out the
//! actions; tests drive this with made-up exits and clocks.

use super::spec::Restart;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sig {
    Int,
    Term,
    Kill,
}

/// How a node ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Exit {
    Code(i32),
    Signal(i32),
}

impl Exit {
    pub fn success(self) -> bool {
        self == Exit::Code(0)
    }
    /// The shell's convention: 128 + signal number.
    pub fn code(self) -> i32 {
        match self {
            Exit::Code(c) => c,
            Exit::Signal(s) => 128 + s,
        }
    }
    pub fn describe(self) -> String {
        match self {
            Exit::Code(c) => format!("exited with code {c}"),
            Exit::Signal(s) => format!("was killed by signal {s}"),
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    Start(usize),
    Signal(usize, Sig),
    Say(String),
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Backoff {
    pub first_s: f64,
    pub max_s: f64,
    /// A run at least this long counts as healthy: the next delay starts over.
    pub healthy_after_s: f64,
}

impl Default for Backoff {
    fn default() -> Self {
        Backoff {
            first_s: 1.0,
            max_s: 30.0,
            healthy_after_s: 10.0,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum State {
    Waiting { start_at_s: f64 },
    Running { since_s: f64 },
    Done(Exit),
}

struct Unit {
    name: String,
    restart: Restart,
    required: bool,
    state: State,
    delay_s: f64,
    restarts: u32,
    /// Interrupted only once the others have ended (a recorder: it keeps what they sent
    /// while they stop).
    stops_last: bool,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Phase {
    Interrupted,
    Terminated,
    Killed,
}

struct Stopping {
    phase: Phase,
    since_s: f64,
    /// The `stops_last` units are not interrupted yet.
    holding_last: bool,
}

pub struct Supervisor {
    units: Vec<Unit>,
    backoff: Backoff,
    grace_s: f64,
    stopping: Option<Stopping>,
    /// Set by the event that decides the launch's exit code.
    code: Option<i32>,
    had_to_kill: bool,
}

impl Supervisor {
    /// `nodes`: name, restart policy, required.
    pub fn new(nodes: &[(String, Restart, bool)], grace_s: f64, backoff: Backoff) -> Self {
        Supervisor {
            units: nodes
                .iter()
                .map(|(name, restart, required)| Unit {
                    name: name.clone(),
                    restart: *restart,
                    required: *required,
                    state: State::Waiting { start_at_s: 0.0 },
                    delay_s: backoff.first_s,
                    restarts: 0,
                    stops_last: false,
                })
                .collect(),
            backoff,
            grace_s,
            stopping: None,
            code: None,
            had_to_kill: false,
        }
    }

    /// Unit `i` gets SIGINT only after every other unit has ended (or when the stop escalates).
    pub fn stop_last(&mut self, i: usize) {
        if let Some(u) = self.units.get_mut(i) {
            u.stops_last = true;
        }
    }

    /// The caller started unit `i` (after an `Action::Start`).
    pub fn started(&mut self, i: usize, now_s: f64) {
        if let Some(u) = self.units.get_mut(i) {
            u.state = State::Running { since_s: now_s };
        }
    }

    pub fn is_running(&self, i: usize) -> bool {
        matches!(
            self.units.get(i).map(|u| u.state),
            Some(State::Running { .. })
        )
    }

    pub fn is_stopping(&self) -> bool {
        self.stopping.is_some()
    }

    /// Unit `i` ended (or failed to start).
    pub fn exited(&mut self, i: usize, exit: Exit, now_s: f64) -> Vec<Action> {
        let mut out = vec![];
        let stopping = self.stopping.is_some();
        let backoff = self.backoff;
        let Some(u) = self.units.get_mut(i) else {
            return out;
        };
        let ran_s = match u.state {
            State::Running { since_s } => now_s - since_s,
            _ => 0.0,
        };
        if stopping {
            u.state = State::Done(exit);
            return self.release_last(now_s);
        }
        let again = match u.restart {
            Restart::Never => false,
            Restart::OnFailure => !exit.success(),
            Restart::Always => true,
        };
        if again {
            if ran_s >= backoff.healthy_after_s {
                u.delay_s = backoff.first_s;
            }
            let delay = u.delay_s;
            u.delay_s = (u.delay_s * 2.0).min(backoff.max_s);
            u.restarts += 1;
            u.state = State::Waiting {
                start_at_s: now_s + delay,
            };
            out.push(Action::Say(format!(
                "{} {}; restarting in {delay:.1} s (restart {})",
                u.name,
                exit.describe(),
                u.restarts
            )));
            return out;
        }
        u.state = State::Done(exit);
        if u.required {
            let msg = format!(
                "{} {} and is required: stopping everything",
                u.name,
                exit.describe()
            );
            self.code.get_or_insert(exit.code());
            out.push(Action::Say(msg));
            out.extend(self.stop(now_s));
        } else {
            out.push(Action::Say(format!("{} {}", u.name, exit.describe())));
        }
        out
    }

    /// Stop everything: SIGINT now, SIGTERM after the grace, SIGKILL after another. Asking
    /// again while stopping skips to the next signal at once.
    pub fn stop(&mut self, now_s: f64) -> Vec<Action> {
        let phase = match self.stopping.as_ref().map(|s| s.phase) {
            None => Phase::Interrupted,
            Some(Phase::Interrupted) => Phase::Terminated,
            Some(_) => Phase::Killed,
        };
        self.stopping = Some(Stopping {
            phase,
            since_s: now_s,
            holding_last: phase == Phase::Interrupted,
        });
        for u in &mut self.units {
            if let State::Waiting { .. } = u.state {
                u.state = State::Done(Exit::Code(0));
            }
        }
        if phase == Phase::Interrupted {
            let others: Vec<Action> = (0..self.units.len())
                .filter(|&i| self.is_running(i) && !self.units[i].stops_last)
                .map(|i| Action::Signal(i, Sig::Int))
                .collect();
            if !others.is_empty() {
                return others;
            }
            if let Some(s) = &mut self.stopping {
                s.holding_last = false;
            }
        }
        self.signal_running(phase)
    }

    /// While interrupting: once only `stops_last` units run, they get their SIGINT, and a
    /// full grace from then.
    fn release_last(&mut self, now_s: f64) -> Vec<Action> {
        let others_running =
            (0..self.units.len()).any(|i| self.is_running(i) && !self.units[i].stops_last);
        match &mut self.stopping {
            Some(s) if s.holding_last && !others_running => {
                s.holding_last = false;
                s.since_s = now_s;
            }
            _ => return vec![],
        }
        self.signal_running(Phase::Interrupted)
    }

    fn signal_running(&mut self, phase: Phase) -> Vec<Action> {
        let sig = match phase {
            Phase::Interrupted => Sig::Int,
            Phase::Terminated => Sig::Term,
            Phase::Killed => Sig::Kill,
        };
        let running: Vec<usize> = (0..self.units.len())
            .filter(|&i| self.is_running(i))
            .collect();
        if phase != Phase::Interrupted && !running.is_empty() {
            let names: Vec<&str> = running
                .iter()
                .filter_map(|&i| self.units.get(i).map(|u| u.name.as_str()))
                .collect();
            if phase == Phase::Killed {
                self.had_to_kill = true;
            }
            let mut out = vec![Action::Say(format!(
                "still running after {:.1} s: {}; sending {}",
                self.grace_s,
                names.join(", "),
                if sig == Sig::Kill {
                    "SIGKILL"
                } else {
                    "SIGTERM"
                }
            ))];
            out.extend(running.into_iter().map(|i| Action::Signal(i, sig)));
            return out;
        }
        running
            .into_iter()
            .map(|i| Action::Signal(i, sig))
            .collect()
    }

    /// Due restarts and shutdown escalation.
    pub fn tick(&mut self, now_s: f64) -> Vec<Action> {
        let mut out = vec![];
        if let Some(s) = &self.stopping {
            let (phase, since) = (s.phase, s.since_s);
            if phase != Phase::Killed && now_s - since >= self.grace_s {
                out.extend(self.stop(now_s));
            }
            return out;
        }
        for (i, u) in self.units.iter_mut().enumerate() {
            if let State::Waiting { start_at_s } = u.state {
                if now_s >= start_at_s {
                    out.push(Action::Start(i));
                }
            }
        }
        out
    }

    /// The launch's exit code once nothing runs or waits any more: the exit code of the
    /// required node that ended it; after a stop request 0 if all left cleanly (1 if some had
    /// to be killed); when all ended on their own, 0 if they all succeeded, else the first
    /// failure's code.
    pub fn finished(&self) -> Option<i32> {
        let mut first_failure = None;
        for u in &self.units {
            match u.state {
                State::Done(e) => {
                    if !e.success() && first_failure.is_none() {
                        first_failure = Some(e.code());
                    }
                }
                _ => return None,
            }
        }
        Some(if let Some(c) = self.code {
            c
        } else if self.stopping.is_some() {
            i32::from(self.had_to_kill)
        } else {
            first_failure.unwrap_or(0)
        })
    }

    pub fn name(&self, i: usize) -> &str {
        self.units.get(i).map(|u| u.name.as_str()).unwrap_or("?")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sup(nodes: &[(&str, Restart, bool)]) -> Supervisor {
        let n: Vec<_> = nodes
            .iter()
            .map(|(n, r, q)| (n.to_string(), *r, *q))
            .collect();
        Supervisor::new(&n, 5.0, Backoff::default())
    }

    fn start_all(s: &mut Supervisor, now: f64) {
        for a in s.tick(now) {
            if let Action::Start(i) = a {
                s.started(i, now);
            }
        }
    }

    fn signals(actions: &[Action]) -> Vec<(usize, Sig)> {
        actions
            .iter()
            .filter_map(|a| match a {
                Action::Signal(i, s) => Some((*i, *s)),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn on_failure_restarts_with_doubling_backoff_reset_after_a_healthy_run() {
        let mut s = sup(&[("a", Restart::OnFailure, false)]);
        start_all(&mut s, 0.0);
        s.exited(0, Exit::Code(1), 0.5);
        assert!(s.tick(0.9).is_empty());
        assert_eq!(s.tick(1.5), vec![Action::Start(0)]);
        s.started(0, 1.5);
        s.exited(0, Exit::Code(1), 2.0);
        assert!(s.tick(3.9).is_empty(), "second delay is 2 s");
        assert_eq!(s.tick(4.0), vec![Action::Start(0)]);
        s.started(0, 4.0);
        s.exited(0, Exit::Signal(11), 20.0); // ran 16 s: healthy, delay back to 1 s
        assert_eq!(s.tick(21.0), vec![Action::Start(0)]);
        s.started(0, 21.0);
        s.exited(0, Exit::Code(0), 22.0); // success: no restart
        assert!(s.tick(100.0).is_empty());
        assert_eq!(s.finished(), Some(0));
    }

    #[test]
    fn always_restarts_even_after_success_and_never_does_not() {
        let mut s = sup(&[("a", Restart::Always, false), ("b", Restart::Never, false)]);
        start_all(&mut s, 0.0);
        s.exited(0, Exit::Code(0), 1.0);
        s.exited(1, Exit::Code(3), 1.0);
        assert_eq!(s.tick(2.0), vec![Action::Start(0)]);
        s.started(0, 2.0);
        assert_eq!(s.finished(), None);
    }

    #[test]
    fn a_required_node_ending_stops_all_and_gives_its_code() {
        let mut s = sup(&[("a", Restart::Never, true), ("b", Restart::Always, false)]);
        start_all(&mut s, 0.0);
        let acts = s.exited(0, Exit::Code(4), 1.0);
        assert_eq!(signals(&acts), vec![(1, Sig::Int)]);
        assert!(s.is_stopping());
        assert_eq!(s.finished(), None);
        s.exited(1, Exit::Code(0), 1.2);
        assert!(s.tick(10.0).is_empty(), "no restart while stopping");
        assert_eq!(s.finished(), Some(4));
    }

    #[test]
    fn stop_escalates_after_the_grace_and_on_a_second_request() {
        let mut s = sup(&[("a", Restart::Always, false), ("b", Restart::Never, false)]);
        start_all(&mut s, 0.0);
        assert_eq!(signals(&s.stop(1.0)), vec![(0, Sig::Int), (1, Sig::Int)]);
        s.exited(1, Exit::Code(0), 1.5);
        assert!(signals(&s.tick(5.9)).is_empty());
        assert_eq!(signals(&s.tick(6.0)), vec![(0, Sig::Term)]);
        assert_eq!(
            signals(&s.stop(6.5)),
            vec![(0, Sig::Kill)],
            "second request"
        );
        s.exited(0, Exit::Signal(9), 6.6);
        assert_eq!(s.finished(), Some(1), "had to kill");

        let mut clean = sup(&[("a", Restart::Never, false)]);
        start_all(&mut clean, 0.0);
        clean.stop(1.0);
        clean.exited(0, Exit::Signal(2), 1.1);
        assert_eq!(clean.finished(), Some(0));
    }

    #[test]
    fn a_recorder_is_interrupted_after_the_others_have_ended() {
        let mut s = sup(&[
            ("rec", Restart::Never, false),
            ("a", Restart::Never, false),
            ("b", Restart::Always, false),
        ]);
        s.stop_last(0);
        start_all(&mut s, 0.0);
        assert_eq!(signals(&s.stop(1.0)), vec![(1, Sig::Int), (2, Sig::Int)]);
        assert!(signals(&s.exited(1, Exit::Code(0), 1.5)).is_empty());
        assert!(signals(&s.tick(5.9)).is_empty());
        assert_eq!(
            signals(&s.exited(2, Exit::Code(0), 5.9)),
            vec![(0, Sig::Int)]
        );
        assert!(
            signals(&s.tick(10.8)).is_empty(),
            "the recorder's grace runs from its SIGINT"
        );
        assert_eq!(signals(&s.tick(10.9)), vec![(0, Sig::Term)]);
        s.exited(0, Exit::Code(0), 11.0);
        assert_eq!(s.finished(), Some(0));

        // Alone, or when the stop escalates, it is signalled with the rest.
        let mut alone = sup(&[("rec", Restart::Never, false)]);
        alone.stop_last(0);
        start_all(&mut alone, 0.0);
        assert_eq!(signals(&alone.stop(1.0)), vec![(0, Sig::Int)]);
        let mut stuck = sup(&[("rec", Restart::Never, false), ("a", Restart::Never, false)]);
        stuck.stop_last(0);
        start_all(&mut stuck, 0.0);
        assert_eq!(signals(&stuck.stop(1.0)), vec![(1, Sig::Int)]);
        assert_eq!(
            signals(&stuck.tick(6.0)),
            vec![(0, Sig::Term), (1, Sig::Term)]
        );
    }

    #[test]
    fn a_node_waiting_to_restart_is_dropped_by_a_stop() {
        let mut s = sup(&[("a", Restart::OnFailure, false)]);
        start_all(&mut s, 0.0);
        s.exited(0, Exit::Code(1), 0.1);
        assert!(signals(&s.stop(0.2)).is_empty());
        assert_eq!(s.finished(), Some(0));
    }

    #[test]
    fn all_ending_on_their_own_reports_the_first_failure() {
        let mut s = sup(&[("a", Restart::Never, false), ("b", Restart::Never, false)]);
        start_all(&mut s, 0.0);
        s.exited(0, Exit::Code(0), 1.0);
        assert_eq!(s.finished(), None);
        s.exited(1, Exit::Signal(15), 2.0);
        assert_eq!(s.finished(), Some(143));
    }
}
