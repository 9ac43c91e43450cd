//! ROS 2 actions without DDS: goal ids and statuses, the bookkeeping an action server keeps
//! (statuses to publish, results for requests that come before or after a goal ends) and the
//! cancel request's matching rule. The adapters map these to ros2-client's action types.

use std::collections::VecDeque;

/// A goal's UUID.
pub type GoalId = [u8; 16];

/// action_msgs/GoalStatus values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GoalStatus {
    Unknown = 0,
    Accepted = 1,
    Executing = 2,
    Canceling = 3,
    Succeeded = 4,
    Canceled = 5,
    Aborted = 6,
}

impl GoalStatus {
    pub fn is_terminal(self) -> bool {
        matches!(
            self,
            GoalStatus::Succeeded | GoalStatus::Canceled | GoalStatus::Aborted
        )
    }

    pub fn from_code(code: i8) -> GoalStatus {
        match code {
            1 => GoalStatus::Accepted,
            2 => GoalStatus::Executing,
            3 => GoalStatus::Canceling,
            4 => GoalStatus::Succeeded,
            5 => GoalStatus::Canceled,
            6 => GoalStatus::Aborted,
            _ => GoalStatus::Unknown,
        }
    }
}

/// action_msgs/CancelGoal response codes.
pub mod cancel_code {
    pub const NONE: i8 = 0;
    pub const REJECTED: i8 = 1;
    pub const UNKNOWN_GOAL_ID: i8 = 2;
    pub const GOAL_TERMINATED: i8 = 3;
}

struct Entry<R, Q> {
    id: GoalId,
    accepted_ns: i64,
    status: GoalStatus,
    result: Option<R>,
    /// Result requests that came before the goal ended.
    waiting: Vec<Q>,
}

/// The goals of one action server. `R` is the result type, `Q` the adapter's token for a
/// result request (its request id). Ended goals are kept (the newest [`GoalTable::KEEP`]) so a
/// late result request still gets its answer, as rcl_action keeps results for a while.
pub struct GoalTable<R, Q> {
    goals: VecDeque<Entry<R, Q>>,
}

impl<R: Clone + Default, Q> Default for GoalTable<R, Q> {
    fn default() -> Self {
        GoalTable {
            goals: VecDeque::new(),
        }
    }
}

impl<R: Clone + Default, Q> GoalTable<R, Q> {
    pub const KEEP: usize = 64;

    fn entry(&mut self, id: &GoalId) -> Option<&mut Entry<R, Q>> {
        self.goals.iter_mut().find(|e| &e.id == id)
    }

    /// An accepted goal, executing from `now_ns`.
    pub fn accept(&mut self, id: GoalId, now_ns: i64) {
        self.goals.push_back(Entry {
            id,
            accepted_ns: now_ns,
            status: GoalStatus::Executing,
            result: None,
            waiting: vec![],
        });
        let mut ended = self.goals.iter().filter(|e| e.status.is_terminal()).count();
        while ended > Self::KEEP {
            match self.goals.iter().position(|e| e.status.is_terminal()) {
                Some(i) => {
                    self.goals.remove(i);
                    ended -= 1;
                }
                None => break,
            }
        }
    }

    pub fn status(&self, id: &GoalId) -> Option<GoalStatus> {
        self.goals.iter().find(|e| &e.id == id).map(|e| e.status)
    }

    /// A goal is being canceled (its end comes with [`GoalTable::finish`]).
    pub fn canceling(&mut self, id: &GoalId) {
        if let Some(e) = self.entry(id).filter(|e| !e.status.is_terminal()) {
            e.status = GoalStatus::Canceling;
        }
    }

    /// A goal ended: the answers owed to the result requests that were waiting for it. A goal
    /// that already ended keeps its first end.
    pub fn finish(
        &mut self,
        id: &GoalId,
        status: GoalStatus,
        result: R,
    ) -> Vec<(Q, GoalStatus, R)> {
        let Some(e) = self.entry(id).filter(|e| !e.status.is_terminal()) else {
            return vec![];
        };
        e.status = status;
        e.result = Some(result.clone());
        std::mem::take(&mut e.waiting)
            .into_iter()
            .map(|q| (q, status, result.clone()))
            .collect()
    }

    /// A result request: answered now when the goal has ended (or is unknown: status UNKNOWN
    /// and an empty result, as rcl_action answers), else held until it ends.
    pub fn request_result(&mut self, id: &GoalId, q: Q) -> Option<(Q, GoalStatus, R)> {
        match self.entry(id) {
            None => Some((q, GoalStatus::Unknown, R::default())),
            Some(e) => match &e.result {
                Some(r) => Some((q, e.status, r.clone())),
                None => {
                    e.waiting.push(q);
                    None
                }
            },
        }
    }

    /// Every kept goal: id, acceptance stamp and status (the status topic's content).
    pub fn statuses(&self) -> Vec<(GoalId, i64, GoalStatus)> {
        self.goals
            .iter()
            .map(|e| (e.id, e.accepted_ns, e.status))
            .collect()
    }

    /// The goals a CancelGoal request names (action_msgs/CancelGoal's rule): all of them when
    /// both id and stamp are zero; those accepted at or before `stamp_ns` when only the id is
    /// zero; the one goal otherwise, plus those accepted at or before a non-zero stamp.
    /// Only goals that have not ended; the response code goes with them.
    pub fn cancel_targets(&self, id: &GoalId, stamp_ns: i64) -> (Vec<GoalId>, i8) {
        let zero_id = id.iter().all(|b| *b == 0);
        let named = self.goals.iter().find(|e| &e.id == id);
        let picked: Vec<GoalId> = self
            .goals
            .iter()
            .filter(|e| !e.status.is_terminal())
            .filter(|e| {
                (zero_id && stamp_ns == 0)
                    || (&e.id == id)
                    || (stamp_ns != 0 && e.accepted_ns <= stamp_ns)
            })
            .map(|e| e.id)
            .collect();
        let code = if !picked.is_empty() {
            cancel_code::NONE
        } else if !zero_id && named.is_none() {
            cancel_code::UNKNOWN_GOAL_ID
        } else if named.is_some_and(|e| e.status.is_terminal()) {
            cancel_code::GOAL_TERMINATED
        } else {
            cancel_code::REJECTED
        };
        (picked, code)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn id(n: u8) -> GoalId {
        [n; 16]
    }

    #[test]
    fn results_reach_requests_before_and_after_the_end() {
        let mut t: GoalTable<u32, &str> = GoalTable::default();
        t.accept(id(1), 10);
        assert!(t.request_result(&id(1), "early").is_none());
        let owed = t.finish(&id(1), GoalStatus::Succeeded, 7);
        assert_eq!(owed, vec![("early", GoalStatus::Succeeded, 7)]);
        assert_eq!(
            t.request_result(&id(1), "late"),
            Some(("late", GoalStatus::Succeeded, 7))
        );
        // A second end does not overwrite the first.
        assert!(t.finish(&id(1), GoalStatus::Aborted, 9).is_empty());
        assert_eq!(t.status(&id(1)), Some(GoalStatus::Succeeded));
        assert_eq!(
            t.request_result(&id(2), "unknown"),
            Some(("unknown", GoalStatus::Unknown, 0))
        );
    }

    #[test]
    fn cancel_requests_pick_goals_by_rcl_action_rules() {
        let mut t: GoalTable<u32, ()> = GoalTable::default();
        t.accept(id(1), 100);
        t.accept(id(2), 200);
        t.accept(id(3), 300);
        t.finish(&id(3), GoalStatus::Succeeded, 0);
        assert_eq!(t.cancel_targets(&[0; 16], 0), (vec![id(1), id(2)], 0));
        assert_eq!(t.cancel_targets(&[0; 16], 150), (vec![id(1)], 0));
        assert_eq!(t.cancel_targets(&id(2), 0), (vec![id(2)], 0));
        assert_eq!(t.cancel_targets(&id(9), 0).1, cancel_code::UNKNOWN_GOAL_ID);
        assert_eq!(t.cancel_targets(&id(3), 0).1, cancel_code::GOAL_TERMINATED);
    }

    #[test]
    fn ended_goals_are_kept_up_to_a_bound() {
        let mut t: GoalTable<u32, ()> = GoalTable::default();
        for n in 0..200u32 {
            let mut g = [0u8; 16];
            g[..4].copy_from_slice(&n.to_le_bytes());
            t.accept(g, n as i64);
            t.finish(&g, GoalStatus::Succeeded, n);
        }
        assert!(t.statuses().len() <= GoalTable::<u32, ()>::KEEP + 1);
    }
}
