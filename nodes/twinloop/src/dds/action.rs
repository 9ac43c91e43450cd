//! ROS 2 actions over ros2-client's synchronous action client and server: goals numbered or
//! identified as the graph's state machines know them ([`twinloop_graph::action`]), the
//! bookkeeping of results and statuses in [`GoalTable`], the wire in ros2-client.

use ros2_client::action::{ActionClient, ActionServer, GetResultResponse, SendGoalResponse};
use ros2_client::action_msgs::{
    CancelGoalResponse, CancelGoalResponseEnum, GoalInfo, GoalStatus as WireStatus,
    GoalStatusArray, GoalStatusEnum,
};
use ros2_client::builtin_interfaces::Time as WireTime;
use ros2_client::unique_identifier_msgs::UUID;
use ros2_client::RmwRequestId;
use serde::{Deserialize, Serialize};
use twinloop_graph::action::{cancel_code, GoalId, GoalStatus, GoalTable};
use twinloop_msgs::{RosAction, Time};
use twinloop_runtime::{NodeConfig, RosNode, RuntimeError};

fn wire_id(id: &GoalId) -> UUID {
    UUID {
        uuid: uuid::Uuid::from_bytes(*id),
    }
}

fn wire_status(s: GoalStatus) -> GoalStatusEnum {
    match s {
        GoalStatus::Unknown => GoalStatusEnum::Unknown,
        GoalStatus::Accepted => GoalStatusEnum::Accepted,
        GoalStatus::Executing => GoalStatusEnum::Executing,
        GoalStatus::Canceling => GoalStatusEnum::Canceling,
        GoalStatus::Succeeded => GoalStatusEnum::Succeeded,
        GoalStatus::Canceled => GoalStatusEnum::Canceled,
        GoalStatus::Aborted => GoalStatusEnum::Aborted,
    }
}

/// What happened to a goal a client sent.
pub enum ClientEvent<R> {
    Accepted,
    Rejected,
    Ended(GoalStatus, R),
}

struct Sent {
    seq: u64,
    goal_request: RmwRequestId,
    goal_id: UUID,
    result_request: Option<RmwRequestId>,
}

/// An action client whose goals carry the numbers the state machine gave them.
pub struct GoalClient<A: RosAction> {
    client: ActionClient<A::Goal, A::Result, A::Feedback>,
    sent: Vec<Sent>,
}

impl<A: RosAction> GoalClient<A>
where
    A::Goal: 'static,
    A::Result: 'static,
    A::Feedback: 'static,
{
    pub fn new<C: NodeConfig>(node: &mut RosNode<C>, name: &str) -> Result<Self, RuntimeError> {
        Ok(GoalClient {
            client: node.action_client::<A>(name)?,
            sent: vec![],
        })
    }

    /// Sends goal `seq`; false when the write failed (no server has matched yet, or DDS).
    pub fn send(&mut self, seq: u64, goal: A::Goal) -> bool {
        match self.client.send_goal(goal) {
            Ok((goal_request, goal_id)) => {
                self.sent.push(Sent {
                    seq,
                    goal_request,
                    goal_id,
                    result_request: None,
                });
                true
            }
            Err(_) => false,
        }
    }

    /// Asks the server to cancel goal `seq` (its end comes as usual).
    pub fn cancel(&mut self, seq: u64) {
        if let Some(s) = self.sent.iter().find(|s| s.seq == seq) {
            let _ = self.client.cancel_goal(s.goal_id);
        }
    }

    /// The answers that arrived: acceptance, and results (requested as soon as accepted).
    pub fn poll(&mut self) -> Vec<(u64, ClientEvent<A::Result>)> {
        let mut events = vec![];
        while let Ok(Some((req, SendGoalResponse { accepted, .. }))) =
            self.client.goal_client().receive_response()
        {
            let Some(i) = self.sent.iter().position(|s| s.goal_request == req) else {
                continue;
            };
            if accepted {
                self.sent[i].result_request = self.client.request_result(self.sent[i].goal_id).ok();
                events.push((self.sent[i].seq, ClientEvent::Accepted));
            } else {
                events.push((self.sent.remove(i).seq, ClientEvent::Rejected));
            }
        }
        while let Ok(Some((req, GetResultResponse { status, result }))) =
            self.client.result_client().receive_response()
        {
            if let Some(i) = self.sent.iter().position(|s| s.result_request == Some(req)) {
                let status = GoalStatus::from_code(status as i8);
                events.push((self.sent.remove(i).seq, ClientEvent::Ended(status, result)));
            }
        }
        // Cancel answers, feedback and statuses carry nothing the machines use.
        while let Ok(Some(_)) = self.client.cancel_client().receive_response() {}
        while let Ok(Some(_)) = self.client.feedback_subscription().take() {}
        while let Ok(Some(_)) = self.client.status_subscription().take() {}
        events
    }
}

/// action_msgs/CancelGoal's request as it is on the wire (ros2-client keeps its fields
/// private, so the adapter reads the same bytes into this mirror).
#[derive(Serialize, Deserialize)]
struct CancelRequest {
    goal_info: CancelInfo,
}
#[derive(Serialize, Deserialize)]
struct CancelInfo {
    goal_id: [u8; 16],
    stamp: Time,
}

/// An action server: goals in, results and statuses out, with rcl_action's bookkeeping.
pub struct GoalServer<A: RosAction> {
    server: ActionServer<A::Goal, A::Result, A::Feedback>,
    table: GoalTable<A::Result, RmwRequestId>,
    goals: Vec<(GoalId, RmwRequestId)>,
}

impl<A: RosAction> GoalServer<A>
where
    A::Goal: 'static,
    A::Result: 'static,
    A::Feedback: 'static,
{
    pub fn new<C: NodeConfig>(node: &mut RosNode<C>, name: &str) -> Result<Self, RuntimeError> {
        Ok(GoalServer {
            server: node.action_server::<A>(name)?,
            table: GoalTable::default(),
            goals: vec![],
        })
    }

    /// New goals, to accept or reject with [`GoalServer::respond`].
    pub fn goals(&mut self) -> Vec<(GoalId, A::Goal)> {
        let mut got = vec![];
        while let Ok(Some((req, g))) = self.server.receive_goal() {
            let id = *g.goal_id.uuid.as_bytes();
            self.goals.push((id, req));
            got.push((id, g.goal));
        }
        got
    }

    /// Answers a goal request; an accepted goal executes from `now_ns`.
    pub fn respond(&mut self, id: &GoalId, accepted: bool, now_ns: i64) {
        let Some(i) = self.goals.iter().position(|(g, _)| g == id) else {
            return;
        };
        let (_, req) = self.goals.remove(i);
        let _ = self.server.send_goal_response(
            req,
            SendGoalResponse {
                accepted,
                stamp: WireTime::from_nanos(now_ns),
            },
        );
        if accepted {
            self.table.accept(*id, now_ns);
            self.publish_statuses();
        }
    }

    /// Cancel requests: answered at once (the goals they name go to CANCELING); the ids are
    /// for the machine to stop, which then ends them with [`GoalServer::finish`].
    pub fn cancels(&mut self) -> Vec<GoalId> {
        let mut ids = vec![];
        while let Ok(Some((req, wire))) = self.server.receive_cancel_request() {
            let parsed = twinloop_msgs::to_cdr(&wire)
                .ok()
                .and_then(|b| twinloop_msgs::from_cdr::<CancelRequest>(&b).ok());
            let (picked, code) = match parsed {
                Some(c) => self
                    .table
                    .cancel_targets(&c.goal_info.goal_id, c.goal_info.stamp.as_nanos()),
                None => (vec![], cancel_code::REJECTED),
            };
            let infos = self
                .table
                .statuses()
                .into_iter()
                .filter(|(id, _, _)| picked.contains(id))
                .map(|(id, at, _)| GoalInfo {
                    goal_id: wire_id(&id),
                    stamp: WireTime::from_nanos(at),
                })
                .collect();
            let return_code = match code {
                cancel_code::NONE => CancelGoalResponseEnum::None,
                cancel_code::UNKNOWN_GOAL_ID => CancelGoalResponseEnum::UnknownGoal,
                cancel_code::GOAL_TERMINATED => CancelGoalResponseEnum::GoalTerminated,
                _ => CancelGoalResponseEnum::Rejected,
            };
            let _ = self.server.send_cancel_response(
                req,
                CancelGoalResponse {
                    return_code,
                    goals_canceling: infos,
                },
            );
            for id in &picked {
                self.table.canceling(id);
            }
            ids.extend(picked);
        }
        if !ids.is_empty() {
            self.publish_statuses();
        }
        ids
    }

    /// Result requests: answered now for ended goals, held for running ones.
    pub fn serve_results(&mut self) {
        while let Ok(Some((req, r))) = self.server.receive_result_request() {
            let id = *r.goal_id.uuid.as_bytes();
            if let Some((q, status, result)) = self.table.request_result(&id, req) {
                self.answer(q, status, result);
            }
        }
    }

    fn answer(&self, q: RmwRequestId, status: GoalStatus, result: A::Result) {
        let _ = self.server.send_result(
            q,
            GetResultResponse {
                status: wire_status(status),
                result,
            },
        );
    }

    /// A goal ended: its held result requests are answered, the status published.
    pub fn finish(&mut self, id: &GoalId, status: GoalStatus, result: A::Result) {
        for (q, s, r) in self.table.finish(id, status, result) {
            self.answer(q, s, r);
        }
        self.publish_statuses();
    }

    fn publish_statuses(&self) {
        let status_list = self
            .table
            .statuses()
            .into_iter()
            .map(|(id, at, s)| WireStatus {
                goal_info: GoalInfo {
                    goal_id: wire_id(&id),
                    stamp: WireTime::from_nanos(at),
                },
                status: wire_status(s),
            })
            .collect();
        let _ = self
            .server
            .send_goal_statuses(GoalStatusArray { status_list });
    }
}
