//! The controller's side of the cell's actions, without DDS: which franka_gripper goal a
//! gripper target becomes and what its result means, and what the trajectory goals'
//! answers mean for the arm (a refused or aborted goal is a fault that halts commanding).
//! Goals are numbered here; the DDS adapter maps the numbers to action goal ids.

use crate::action::GoalStatus;
use serde::{Deserialize, Serialize};
use twinloop_msgs::{GripperGoal as GoalRecord, Time};

/// The Franka Hand's stroke.
const MAX_WIDTH_M: f64 = 0.08;

/// The gripper's interface and how targets become goals (`cell.*` parameters).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CellConfig {
    /// The arm's joint_trajectory_controller (`/name`): its `~/joint_trajectory` topic and
    /// `~/follow_joint_trajectory` action.
    pub arm_controller: String,
    /// `topic` (every command a JointTrajectory message) or `action` (a FollowJointTrajectory
    /// goal each, whose rejection or abort halts commanding).
    pub arm_interface: String,
    /// franka_gripper's node (`/name`).
    pub gripper: String,
    /// `franka` (`~/move` to open, `~/grasp` to close) or `gripper_action`
    /// (control_msgs/GripperCommand on `~/gripper_action`).
    pub gripper_interface: String,
    pub gripper_speed_m_s: f64,
    /// Grasp force (N; libfranka takes up to 70). A pull on a small knob held by friction
    /// alone slips at 20 N (the Bullet cell: 0 of 2 drawers opened) and holds at 60 N.
    pub grasp_force_n: f64,
    /// A grasp holds when the fingers stop within [width - inner, width + outer] (libfranka's
    /// rule). The default outer accepts any object wider than the target width.
    pub grasp_epsilon_inner_m: f64,
    pub grasp_epsilon_outer_m: f64,
    /// A target this close to the last goal's width sends nothing (the policy repeats its
    /// gripper target every step; the hand takes one command at a time).
    pub gripper_min_change_m: f64,
    /// A grasp that ends narrower than this closed on nothing.
    pub grasp_empty_width_m: f64,
    /// Home the gripper (`~/homing`) once at start.
    pub home_gripper: bool,
    /// An action server that has not answered a goal in this long has failed it.
    pub response_timeout_s: f64,
    /// How many subscriptions of the command topic mean the robot's controller hears the
    /// commands (the divergence monitor judges following only then): 1, or 2 beside a twin in
    /// twin mode, which reads the commands too. With the action, the first accepted goal.
    pub arm_listeners: u32,
}

impl Default for CellConfig {
    fn default() -> Self {
        CellConfig {
            arm_controller: crate::interfaces::ARM_CONTROLLER.into(),
            arm_interface: "topic".into(),
            gripper: crate::interfaces::GRIPPER.into(),
            gripper_interface: "franka".into(),
            gripper_speed_m_s: 0.1,
            grasp_force_n: 60.0,
            grasp_epsilon_inner_m: 0.005,
            grasp_epsilon_outer_m: 0.08,
            gripper_min_change_m: 0.005,
            grasp_empty_width_m: 0.002,
            home_gripper: false,
            response_timeout_s: 5.0,
            arm_listeners: 1,
        }
    }
}

impl CellConfig {
    pub fn validate(&self) -> Result<(), String> {
        if !matches!(self.arm_interface.as_str(), "topic" | "action") {
            return Err(format!(
                "cell.arm_interface must be topic or action, got `{}`",
                self.arm_interface
            ));
        }
        if !matches!(self.gripper_interface.as_str(), "franka" | "gripper_action") {
            return Err(format!(
                "cell.gripper_interface must be franka or gripper_action, got `{}`",
                self.gripper_interface
            ));
        }
        for (v, name) in [
            (self.gripper_speed_m_s, "gripper_speed_m_s"),
            (self.grasp_force_n, "grasp_force_n"),
            (self.response_timeout_s, "response_timeout_s"),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("cell.{name} must be > 0, got {v}"));
            }
        }
        for (v, name) in [
            (self.grasp_epsilon_inner_m, "grasp_epsilon_inner_m"),
            (self.grasp_epsilon_outer_m, "grasp_epsilon_outer_m"),
            (self.gripper_min_change_m, "gripper_min_change_m"),
            (self.grasp_empty_width_m, "grasp_empty_width_m"),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("cell.{name} must be >= 0, got {v}"));
            }
        }
        for (n, name) in [
            (&self.arm_controller, "arm_controller"),
            (&self.gripper, "gripper"),
        ] {
            if !n.starts_with('/') || n.len() < 2 || n.ends_with('/') {
                return Err(format!(
                    "cell.{name} must be an absolute name like /panda_gripper, got `{n}`"
                ));
            }
        }
        Ok(())
    }

    pub fn arm_by_action(&self) -> bool {
        self.arm_interface == "action"
    }
}

/// A goal for one of franka_gripper's actions.
#[derive(Clone, Debug, PartialEq)]
pub enum GripperRequest {
    Move {
        width: f64,
        speed: f64,
    },
    Grasp {
        width: f64,
        inner: f64,
        outer: f64,
        speed: f64,
        force: f64,
    },
    Homing,
    Command {
        position: f64,
        max_effort: f64,
    },
}

impl GripperRequest {
    /// The action's name under the gripper node.
    pub fn action(&self) -> &'static str {
        use crate::interfaces::gripper::*;
        match self {
            GripperRequest::Move { .. } => MOVE,
            GripperRequest::Grasp { .. } => GRASP,
            GripperRequest::Homing => HOMING,
            GripperRequest::Command { .. } => COMMAND,
        }
    }

    /// The record of this goal for `~/gripper_goal`.
    pub fn record(&self, stamp_ns: i64) -> GoalRecord {
        let mut r = GoalRecord {
            stamp: Time::from_nanos(stamp_ns),
            action: self.action().into(),
            ..Default::default()
        };
        match *self {
            GripperRequest::Move { width, speed } => (r.width, r.speed) = (width, speed),
            GripperRequest::Grasp {
                width,
                inner,
                outer,
                speed,
                force,
            } => {
                (r.width, r.speed, r.force) = (width, speed, force);
                (r.epsilon_inner, r.epsilon_outer) = (inner, outer);
            }
            GripperRequest::Homing => {}
            GripperRequest::Command {
                position,
                max_effort,
            } => (r.width, r.force) = (position, max_effort),
        }
        r
    }
}

/// How a gripper goal ended, as the action server said.
#[derive(Clone, Debug, PartialEq)]
pub enum GripperReply {
    /// The goal was accepted (its result comes later).
    Accepted,
    /// The goal was refused.
    Rejected,
    /// franka_msgs result.
    Franka {
        status: GoalStatus,
        success: bool,
        error: String,
    },
    /// control_msgs/GripperCommand result.
    Command {
        status: GoalStatus,
        position: f64,
        stalled: bool,
        reached_goal: bool,
    },
}

#[derive(Debug, PartialEq)]
pub enum GripperOut {
    /// Send this goal, numbered `seq` (a running goal is canceled first: `cancel`).
    Send {
        seq: u64,
        request: GripperRequest,
        cancel: Option<u64>,
    },
    /// The gripper's state changed (for `~/status`); `warn` when it is a failure to log.
    State {
        state: &'static str,
        reason: String,
        warn: bool,
    },
}

#[derive(Clone, Debug)]
struct Pending {
    seq: u64,
    request: GripperRequest,
    sent_s: f64,
    accepted: bool,
    /// It closes the hand (a grasp, or a GripperCommand below the last width).
    closing: bool,
}

/// The controller's gripper: turns the core's gripper targets into franka_gripper goals and
/// reads their results.
pub struct GripperClient {
    cfg: CellConfig,
    next_seq: u64,
    /// The goal in flight.
    pending: Option<Pending>,
    /// The width of the last goal sent (the fingers' reference for open vs close).
    last_width: Option<f64>,
    /// The width the gripper last reported.
    measured: Option<f64>,
    state: &'static str,
}

impl GripperClient {
    pub fn new(cfg: CellConfig) -> GripperClient {
        GripperClient {
            cfg,
            next_seq: 1,
            pending: None,
            last_width: None,
            measured: None,
            state: "idle",
        }
    }

    pub fn state(&self) -> &'static str {
        self.state
    }

    pub fn measured_width(&self) -> Option<f64> {
        self.measured
    }

    fn send(
        &mut self,
        request: GripperRequest,
        closing: bool,
        now_s: f64,
        out: &mut Vec<GripperOut>,
    ) {
        let seq = self.next_seq;
        self.next_seq += 1;
        let cancel = self.pending.take().map(|p| p.seq);
        self.state = if closing { "grasping" } else { "moving" };
        self.pending = Some(Pending {
            seq,
            request: request.clone(),
            sent_s: now_s,
            accepted: false,
            closing,
        });
        out.push(GripperOut::Send {
            seq,
            request,
            cancel,
        });
        out.push(GripperOut::State {
            state: self.state,
            reason: String::new(),
            warn: false,
        });
    }

    /// Start-up: home the gripper when configured to.
    pub fn start(&mut self, now_s: f64, out: &mut Vec<GripperOut>) {
        if self.cfg.home_gripper {
            self.send(GripperRequest::Homing, false, now_s, out);
            // Homing ends open.
            self.last_width = Some(MAX_WIDTH_M);
        }
    }

    /// A gripper target (validated by the core). Closing becomes a grasp at that width,
    /// opening a move; a target within `gripper_min_change_m` of the last goal sends nothing.
    pub fn target(&mut self, width: f64, now_s: f64, out: &mut Vec<GripperOut>) {
        let c = &self.cfg;
        if self
            .last_width
            .is_some_and(|w| (width - w).abs() < c.gripper_min_change_m)
        {
            return;
        }
        // Before any goal the hand counts as open (as after homing): the choice depends on
        // the targets alone, so a replay makes the same goals.
        let reference = self.last_width.unwrap_or(MAX_WIDTH_M);
        let closing = width < reference;
        let request = if c.gripper_interface == "gripper_action" {
            // franka_gripper reads a GripperCommand's position per finger.
            GripperRequest::Command {
                position: width / 2.0,
                max_effort: c.grasp_force_n,
            }
        } else if closing {
            GripperRequest::Grasp {
                width,
                inner: c.grasp_epsilon_inner_m,
                outer: c.grasp_epsilon_outer_m,
                speed: c.gripper_speed_m_s,
                force: c.grasp_force_n,
            }
        } else {
            GripperRequest::Move {
                width,
                speed: c.gripper_speed_m_s,
            }
        };
        self.last_width = Some(width);
        self.send(request, closing, now_s, out);
    }

    /// The gripper's `~/joint_states` (or the finger joints of `/joint_states`): the opening.
    pub fn measured(&mut self, width: f64) {
        if width.is_finite() {
            self.measured = Some(width);
        }
    }

    /// The action server's answer to goal `seq` (answers to goals already replaced are
    /// dropped: the server ended them because a newer one came).
    pub fn reply(&mut self, seq: u64, reply: GripperReply, out: &mut Vec<GripperOut>) {
        let Some(p) = self.pending.as_mut().filter(|p| p.seq == seq) else {
            return;
        };
        if reply == GripperReply::Accepted {
            p.accepted = true;
            return;
        }
        let (request, closing) = (p.request.clone(), p.closing);
        let action = request.action();
        let width = self.measured;
        let w = |w: Option<f64>| w.map_or("unknown".into(), |w| format!("{w:.4} m"));
        let held = |width: Option<f64>, empty_below: f64| {
            if width.is_some_and(|x| x < empty_below) {
                (
                    "empty",
                    format!("the grasp closed on nothing (width {})", w(width)),
                    true,
                )
            } else {
                ("holding", String::new(), false)
            }
        };
        let empty = self.cfg.grasp_empty_width_m;
        let (state, reason, warn) = match reply {
            GripperReply::Accepted => return,
            GripperReply::Rejected => (
                "failed",
                format!("the gripper refused the {action} goal"),
                true,
            ),
            GripperReply::Franka {
                status,
                success,
                error,
            } => {
                if status == GoalStatus::Succeeded && success {
                    if closing {
                        held(width, empty)
                    } else {
                        ("open", String::new(), false)
                    }
                } else {
                    // libfranka's unsuccessful command has no text: a grasp that stopped
                    // outside its epsilon window, a move that gave up.
                    let why = match (&request, error.is_empty()) {
                        (
                            GripperRequest::Grasp {
                                width: g,
                                inner,
                                outer,
                                ..
                            },
                            true,
                        ) => format!(
                            "nothing grasped within ({:.4}, {:.4}) m",
                            g - inner,
                            g + outer
                        ),
                        (_, true) => format!("ended {status:?}, unsuccessful"),
                        (_, false) => error,
                    };
                    (
                        "failed",
                        format!("{action} failed: {why} (width {})", w(width)),
                        true,
                    )
                }
            }
            GripperReply::Command {
                status,
                position,
                reached_goal,
                ..
            } => {
                if status == GoalStatus::Succeeded && reached_goal {
                    if closing {
                        held(Some(position), empty)
                    } else {
                        ("open", String::new(), false)
                    }
                } else {
                    (
                        "failed",
                        format!("{action} ended {status:?} at {position:.4} m without reaching its goal"),
                        true,
                    )
                }
            }
        };
        self.pending = None;
        self.state = state;
        out.push(GripperOut::State {
            state,
            reason,
            warn,
        });
    }

    /// Time passes: a goal not accepted within `response_timeout_s` has failed (an accepted
    /// one may run long: a move an object blocks pushes for minutes).
    pub fn tick(&mut self, now_s: f64, out: &mut Vec<GripperOut>) {
        if let Some(Pending {
            request,
            sent_s,
            accepted: false,
            ..
        }) = &self.pending
        {
            if now_s - sent_s > self.cfg.response_timeout_s {
                let reason = format!(
                    "no answer to the {} goal from {} in {} s (is franka_gripper running?)",
                    request.action(),
                    self.cfg.gripper,
                    self.cfg.response_timeout_s
                );
                self.pending = None;
                self.state = "failed";
                out.push(GripperOut::State {
                    state: "failed",
                    reason,
                    warn: true,
                });
            }
        }
    }
}

/// The arm's trajectory goals (`cell.arm_interface: action`): what their answers mean.
pub struct ArmGoalClient {
    timeout_s: f64,
    next_seq: u64,
    /// The newest goal and when it was sent; older ones were replaced by it (the JTC
    /// preempts), so their ends mean nothing.
    newest: Option<(u64, f64, bool)>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ArmReply {
    Accepted,
    Rejected,
    Ended {
        status: GoalStatus,
        error_code: i32,
        error_string: String,
    },
}

impl ArmGoalClient {
    pub fn new(timeout_s: f64) -> ArmGoalClient {
        ArmGoalClient {
            timeout_s,
            next_seq: 1,
            newest: None,
        }
    }

    /// A goal goes out at `now_s`: its number.
    pub fn sent(&mut self, now_s: f64) -> u64 {
        let seq = self.next_seq;
        self.next_seq += 1;
        self.newest = Some((seq, now_s, false));
        seq
    }

    /// An answer about goal `seq`: a fault (why commanding must stop) or nothing.
    pub fn reply(&mut self, seq: u64, reply: ArmReply) -> Option<String> {
        let newest = self.newest.as_mut().filter(|(s, _, _)| *s == seq);
        match reply {
            ArmReply::Accepted => {
                if let Some(n) = newest {
                    n.2 = true;
                }
                None
            }
            // Any refusal is a fault: the JTC checks a goal before preempting the active one.
            ArmReply::Rejected => Some("the arm's controller rejected the trajectory goal".into()),
            ArmReply::Ended {
                status,
                error_code,
                error_string,
            } => {
                newest?;
                match status {
                    GoalStatus::Succeeded => None,
                    _ => Some(format!(
                        "the arm's controller ended the trajectory goal {status:?} (error_code {error_code}: {error_string})"
                    )),
                }
            }
        }
    }

    /// A goal not even accepted within the timeout is a fault.
    pub fn tick(&mut self, now_s: f64) -> Option<String> {
        let (seq, sent, accepted) = self.newest?;
        if !accepted && now_s - sent > self.timeout_s {
            self.newest = None;
            return Some(format!(
                "the arm's controller did not answer trajectory goal {seq} in {} s",
                self.timeout_s
            ));
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sends(out: &[GripperOut]) -> Vec<GripperRequest> {
        out.iter()
            .filter_map(|o| match o {
                GripperOut::Send { request, .. } => Some(request.clone()),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn targets_become_grasps_and_moves_once_each() {
        let mut c = GripperClient::new(CellConfig::default());
        let mut out = vec![];
        c.measured(0.08);
        c.target(0.08, 0.0, &mut out);
        c.target(0.079, 0.1, &mut out);
        c.target(0.0, 0.2, &mut out);
        c.target(0.001, 0.3, &mut out);
        c.target(0.08, 0.4, &mut out);
        let s = sends(&out);
        assert_eq!(s.len(), 3, "{s:?}");
        assert!(matches!(s[0], GripperRequest::Move { width, .. } if width == 0.08));
        assert!(
            matches!(s[1], GripperRequest::Grasp { width, inner, outer, .. } if width == 0.0 && inner == 0.005 && outer == 0.08)
        );
        assert!(matches!(s[2], GripperRequest::Move { .. }));
    }

    #[test]
    fn grasp_results_are_judged() {
        let mut c = GripperClient::new(CellConfig::default());
        let mut out = vec![];
        c.measured(0.08);
        c.target(0.0, 0.0, &mut out);
        let seq = match out[0] {
            GripperOut::Send { seq, .. } => seq,
            _ => panic!(),
        };
        c.measured(0.0004);
        out.clear();
        c.reply(
            seq,
            GripperReply::Franka {
                status: GoalStatus::Succeeded,
                success: true,
                error: String::new(),
            },
            &mut out,
        );
        assert_eq!(c.state(), "empty");
        assert!(
            matches!(&out[0], GripperOut::State { warn: true, reason, .. } if reason.contains("nothing"))
        );
        // A failed franka grasp carries franka_gripper's text and the real width.
        c.target(0.05, 1.0, &mut out);
        c.target(0.02, 1.1, &mut out);
        let seq = c.pending.as_ref().unwrap().seq;
        c.measured(0.0);
        out.clear();
        c.reply(
            seq,
            GripperReply::Franka {
                status: GoalStatus::Aborted,
                success: false,
                error: "grasp failed".into(),
            },
            &mut out,
        );
        assert!(
            matches!(&out[0], GripperOut::State { state: "failed", reason, .. } if reason.contains("grasp failed") && reason.contains("0.0000 m")),
            "{out:?}"
        );
        // No answer at all.
        c.target(0.08, 2.0, &mut out);
        out.clear();
        c.tick(2.0 + 6.0, &mut out);
        assert_eq!(c.state(), "failed");
    }

    #[test]
    fn replaced_goals_answers_are_dropped() {
        let mut c = GripperClient::new(CellConfig::default());
        let mut out = vec![];
        c.target(0.0, 0.0, &mut out);
        c.target(0.08, 0.1, &mut out);
        let (first, second) = match (&out[0], &out[2]) {
            (GripperOut::Send { seq: a, .. }, GripperOut::Send { seq: b, cancel, .. }) => {
                assert_eq!(*cancel, Some(*a));
                (*a, *b)
            }
            _ => panic!("{out:?}"),
        };
        out.clear();
        c.reply(
            first,
            GripperReply::Franka {
                status: GoalStatus::Aborted,
                success: false,
                error: "preempted".into(),
            },
            &mut out,
        );
        assert!(out.is_empty());
        c.reply(
            second,
            GripperReply::Franka {
                status: GoalStatus::Succeeded,
                success: true,
                error: String::new(),
            },
            &mut out,
        );
        assert_eq!(c.state(), "open");
    }

    #[test]
    fn arm_goal_faults() {
        let mut a = ArmGoalClient::new(1.0);
        let g1 = a.sent(0.0);
        assert_eq!(a.reply(g1, ArmReply::Accepted), None);
        let g2 = a.sent(0.1);
        // The first goal's end (preempted by the second) means nothing.
        assert_eq!(
            a.reply(
                g1,
                ArmReply::Ended {
                    status: GoalStatus::Canceled,
                    error_code: 0,
                    error_string: String::new()
                }
            ),
            None
        );
        assert!(a.reply(g2, ArmReply::Rejected).is_some());
        let g3 = a.sent(1.0);
        assert!(a
            .reply(
                g3,
                ArmReply::Ended {
                    status: GoalStatus::Aborted,
                    error_code: -4,
                    error_string: "path".into()
                }
            )
            .unwrap()
            .contains("-4"));
        let _ = a.sent(2.0);
        assert!(a.tick(3.5).is_some());
    }
}
