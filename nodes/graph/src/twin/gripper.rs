//! The twin's franka_gripper: the `~/move`, `~/grasp`, `~/homing` and `~/gripper_action`
//! goals and the `~/stop` service as franka_gripper serves them on the real hand (libfranka's
//! rules: widths within 0..max, a grasp succeeds when the fingers stop within
//! `[width - epsilon.inner, width + epsilon.outer]`, one command at a time), played on the
//! twin's finger motors. Plain state: the twin node feeds it goals and the measured width.

use crate::action::{GoalId, GoalStatus};

/// A goal of one of the gripper's actions: what the controller's client sends.
pub use crate::cell_client::GripperRequest as GripperGoal;

/// How a gripper goal ended.
#[derive(Clone, Debug, PartialEq)]
pub enum GripperResult {
    /// franka_msgs Move/Grasp/Homing result.
    Franka { success: bool, error: String },
    /// control_msgs/GripperCommand result.
    Command {
        position: f64,
        effort: f64,
        stalled: bool,
        reached_goal: bool,
    },
}

/// libfranka's error texts (its CommandException for a failed or aborted gripper command).
pub const FAILED: &str = "libfranka gripper: Command failed!";
pub const ABORTED: &str = "libfranka gripper: Command aborted!";

#[derive(Clone, Debug)]
pub struct GripperLimits {
    pub max_width_m: f64,
    pub max_speed_m_s: f64,
    pub max_force_n: f64,
    /// franka_gripper's default_speed (homing, GripperCommand) and default_grasp_epsilon.
    pub default_speed_m_s: f64,
    pub default_epsilon_m: f64,
    /// Fingers that moved less than max(0.2 mm, a fifth of the speed) over this have stopped.
    pub stall_window_s: f64,
    /// A move has arrived within this of its width.
    pub move_tolerance_m: f64,
    /// A move an object blocks keeps pushing this long before the hand gives up.
    pub move_stall_timeout_s: f64,
}

impl Default for GripperLimits {
    /// The Franka Hand (franka.md): 80 mm stroke, 0.2 m/s, 70 N grasp force.
    fn default() -> Self {
        GripperLimits {
            max_width_m: 0.08,
            max_speed_m_s: 0.2,
            max_force_n: 70.0,
            default_speed_m_s: 0.1,
            default_epsilon_m: 0.005,
            stall_window_s: 0.1,
            move_tolerance_m: 1e-3,
            move_stall_timeout_s: 100.0,
        }
    }
}

/// One libfranka command the hand runs.
#[derive(Clone, Debug)]
enum Kind {
    Move {
        width: f64,
    },
    Grasp {
        width: f64,
        inner: f64,
        outer: f64,
    },
    /// Homing closes, then opens to the end of the stroke.
    Homing {
        opening: bool,
    },
}

struct Active {
    id: GoalId,
    kind: Kind,
    /// A GripperCommand goal (its result says position / reached_goal).
    command: Option<f64>,
    speed: f64,
    /// The commanded width moves from here toward the drive target at the command's speed.
    ramp_from: f64,
    started_s: f64,
    /// (time, width) over the last stall window.
    trace: std::collections::VecDeque<(f64, f64)>,
}

/// What the server asks of the world and the action layer.
#[derive(Debug, PartialEq)]
pub enum GripperOut {
    /// Command the finger motors to this width.
    Width(f64),
    Done {
        id: GoalId,
        status: GoalStatus,
        result: GripperResult,
    },
    /// Why libfranka refused a command (franka_gripper logs it).
    Refused(String),
}

/// The hand: one command at a time, as libfranka runs them.
pub struct GripperServer {
    limits: GripperLimits,
    active: Option<Active>,
    /// Where the fingers stay with no command running.
    hold: f64,
    /// The last successful grasp keeps squeezing (until stop or a new command).
    squeezing: bool,
}

fn done(id: GoalId, command: Option<f64>, success: bool, error: &str, width: f64) -> GripperOut {
    let result = match command {
        Some(max_effort) => GripperResult::Command {
            position: width,
            effort: if success { max_effort } else { 0.0 },
            stalled: false,
            reached_goal: success,
        },
        None => GripperResult::Franka {
            success,
            error: error.into(),
        },
    };
    let status = if success {
        GoalStatus::Succeeded
    } else {
        GoalStatus::Aborted
    };
    GripperOut::Done { id, status, result }
}

impl GripperServer {
    pub fn new(limits: GripperLimits) -> GripperServer {
        let hold = limits.max_width_m;
        GripperServer {
            limits,
            active: None,
            hold,
            squeezing: false,
        }
    }

    pub fn limits(&self) -> &GripperLimits {
        &self.limits
    }

    /// The id of the goal running now.
    pub fn active_id(&self) -> Option<GoalId> {
        self.active.as_ref().map(|a| a.id)
    }

    /// Why libfranka refuses a command (none: it runs).
    fn refusal(&self, kind: &Kind, speed: f64, force: f64) -> Option<String> {
        let l = &self.limits;
        let width_ok = |w: f64| w.is_finite() && (0.0..=l.max_width_m).contains(&w);
        let speed_ok = speed.is_finite() && speed > 0.0 && speed <= l.max_speed_m_s;
        match *kind {
            Kind::Move { width } if !width_ok(width) => Some(format!(
                "move: width {width} m outside [0, {}] m",
                l.max_width_m
            )),
            Kind::Grasp { width, .. } if !width_ok(width) => Some(format!(
                "grasp: width {width} m outside [0, {}] m",
                l.max_width_m
            )),
            Kind::Grasp { inner, outer, .. } if !(inner >= 0.0 && outer >= 0.0) => {
                Some(format!("grasp: epsilons ({inner}, {outer}) must be >= 0"))
            }
            Kind::Grasp { .. } if !(force.is_finite() && force > 0.0 && force <= l.max_force_n) => {
                Some(format!(
                    "grasp: force {force} N outside (0, {}] N",
                    l.max_force_n
                ))
            }
            Kind::Move { .. } | Kind::Grasp { .. } if !speed_ok => Some(format!(
                "speed {speed} m/s outside (0, {}] m/s",
                l.max_speed_m_s
            )),
            _ => None,
        }
    }

    /// A new goal at `now_s` with the fingers at `width`. franka_gripper accepts every goal:
    /// one libfranka refuses fails at once (aborted, "Command failed!") and leaves the running
    /// command alone; a valid one aborts the running command ("Command aborted!").
    pub fn goal(
        &mut self,
        id: GoalId,
        goal: GripperGoal,
        now_s: f64,
        width: f64,
        out: &mut Vec<GripperOut>,
    ) {
        let l = self.limits.clone();
        let (kind, speed, force, command) = match goal {
            GripperGoal::Move { width, speed } => (Kind::Move { width }, speed, 0.0, None),
            GripperGoal::Grasp {
                width,
                inner,
                outer,
                speed,
                force,
            } => (
                Kind::Grasp {
                    width,
                    inner,
                    outer,
                },
                speed,
                force,
                None,
            ),
            GripperGoal::Homing => (
                Kind::Homing { opening: false },
                l.max_speed_m_s / 2.0,
                0.0,
                None,
            ),
            GripperGoal::Command {
                position,
                max_effort,
            } => {
                // franka_gripper reads the position as each finger's: the width is twice it.
                let target = 2.0 * position;
                if !(target.is_finite() && (0.0..=l.max_width_m).contains(&target)) {
                    out.push(GripperOut::Refused(format!(
                        "GripperServer: Commanding out of range width! max_width = {} command = {target}",
                        l.max_width_m
                    )));
                    out.push(GripperOut::Done {
                        id,
                        status: GoalStatus::Aborted,
                        result: GripperResult::Command {
                            position: 0.0,
                            effort: 0.0,
                            stalled: false,
                            reached_goal: false,
                        },
                    });
                    return;
                }
                if (target - width).abs() < 1e-4 {
                    out.push(done(id, Some(max_effort), true, "", width));
                    return;
                }
                let e = l.default_epsilon_m;
                let kind = if target >= width {
                    Kind::Move { width: target }
                } else {
                    Kind::Grasp {
                        width: target,
                        inner: e,
                        outer: e,
                    }
                };
                (kind, l.default_speed_m_s, max_effort, Some(max_effort))
            }
        };
        if let Some(why) = self.refusal(&kind, speed, force) {
            out.push(GripperOut::Refused(why));
            out.push(done(id, command, false, FAILED, width));
            return;
        }
        self.abort_active(width, out);
        self.squeezing = false;
        self.active = Some(Active {
            id,
            kind,
            command,
            speed,
            ramp_from: width,
            started_s: now_s,
            trace: Default::default(),
        });
    }

    fn abort_active(&mut self, width: f64, out: &mut Vec<GripperOut>) {
        self.end_active(width, GoalStatus::Aborted, out);
    }

    fn end_active(&mut self, width: f64, status: GoalStatus, out: &mut Vec<GripperOut>) {
        if let Some(a) = self.active.take() {
            if let GripperOut::Done { id, result, .. } =
                done(a.id, a.command, false, ABORTED, width)
            {
                out.push(GripperOut::Done { id, status, result });
            }
            self.hold = width;
        }
    }

    /// `~/stop` (aborted) or a cancel of the running goal (canceled): the running command
    /// ends, the grasp force is released, the fingers hold where they are.
    pub fn stop(&mut self, width: f64, status: GoalStatus, out: &mut Vec<GripperOut>) {
        self.end_active(width, status, out);
        self.squeezing = false;
        self.hold = width;
        out.push(GripperOut::Width(width));
    }

    /// A new episode: the operator opened the hand; a running command ends aborted.
    pub fn reset(&mut self, width: f64, out: &mut Vec<GripperOut>) {
        self.abort_active(width, out);
        self.squeezing = false;
        self.hold = width;
    }

    /// Where the fingers are driven now, and at what speed.
    fn drive(&self, a: &Active) -> f64 {
        match a.kind {
            Kind::Move { width } => width,
            Kind::Grasp { .. } | Kind::Homing { opening: false } => 0.0,
            Kind::Homing { opening: true } => self.limits.max_width_m,
        }
    }

    /// One step at `now_s` with the fingers at `width`: the commanded width, and the running
    /// command's end once the fingers have stopped (at the width, or on an object).
    pub fn step(&mut self, now_s: f64, width: f64, out: &mut Vec<GripperOut>) {
        let l = self.limits.clone();
        let Some(mut a) = self.active.take() else {
            out.push(GripperOut::Width(if self.squeezing {
                0.0
            } else {
                self.hold
            }));
            return;
        };
        let target = self.drive(&a);
        let t = now_s - a.started_s;
        let travel = target - a.ramp_from;
        out.push(GripperOut::Width(
            a.ramp_from + travel.signum() * (a.speed * t).min(travel.abs()),
        ));
        a.trace.push_back((now_s, width));
        while a
            .trace
            .front()
            .is_some_and(|(ts, _)| *ts < now_s - l.stall_window_s)
        {
            a.trace.pop_front();
        }
        let moved = a
            .trace
            .front()
            .map_or(f64::INFINITY, |(_, w0)| (width - w0).abs());
        let stopped = t >= l.stall_window_s && moved < (0.2 * a.speed * l.stall_window_s).max(2e-4);
        let finished = match a.kind {
            Kind::Move { width: w } => {
                if stopped && (width - w).abs() <= l.move_tolerance_m {
                    Some(true)
                } else if stopped && t > l.move_stall_timeout_s {
                    Some(false)
                } else {
                    None
                }
            }
            Kind::Grasp {
                width: w,
                inner,
                outer,
            } => stopped.then(|| {
                let ok = width > w - inner && width < w + outer;
                self.squeezing = ok;
                ok
            }),
            Kind::Homing { opening: false } if stopped => {
                a.kind = Kind::Homing { opening: true };
                (a.ramp_from, a.started_s) = (width, now_s);
                a.trace.clear();
                None
            }
            Kind::Homing { opening: true } => stopped.then_some(true),
            Kind::Homing { .. } => None,
        };
        match finished {
            None => self.active = Some(a),
            Some(ok) => {
                self.hold = width;
                out.push(done(a.id, a.command, ok, "", width));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Fingers that follow the command at most 0.2 m/s and stop at `block` when closing.
    fn run(goal: GripperGoal, start: f64, block: f64) -> (GoalStatus, GripperResult, f64) {
        let mut s = GripperServer::new(GripperLimits::default());
        let mut out = vec![];
        let (mut w, dt) = (start, 0.005);
        s.goal([1; 16], goal, 0.0, w, &mut out);
        for k in 1..20000 {
            for o in out.drain(..) {
                match o {
                    GripperOut::Width(c) => {
                        let step = (c - w).clamp(-0.2 * dt, 0.2 * dt);
                        w = (w + step).max(block);
                    }
                    GripperOut::Done { status, result, .. } => return (status, result, w),
                    GripperOut::Refused(_) => {}
                }
            }
            s.step(k as f64 * dt, w, &mut out);
        }
        panic!("goal never ended");
    }

    fn grasp(width: f64) -> GripperGoal {
        GripperGoal::Grasp {
            width,
            inner: 0.005,
            outer: 0.005,
            speed: 0.1,
            force: 20.0,
        }
    }

    #[test]
    fn grasp_succeeds_only_within_epsilon_of_the_width() {
        // A 20 mm handle, grasped at 20 mm: held.
        let (st, r, w) = run(grasp(0.02), 0.08, 0.02);
        assert_eq!(st, GoalStatus::Succeeded, "{r:?}");
        assert!((w - 0.02).abs() < 1e-9);
        // Nothing between the fingers: they close fully, outside the window.
        let (st, r, w) = run(grasp(0.02), 0.08, 0.0);
        assert_eq!(st, GoalStatus::Aborted);
        assert!(w < 0.001);
        assert_eq!(
            r,
            GripperResult::Franka {
                success: false,
                error: String::new()
            }
        );
    }

    #[test]
    fn move_reaches_and_refuses_what_libfranka_refuses() {
        let (st, _, w) = run(
            GripperGoal::Move {
                width: 0.05,
                speed: 0.05,
            },
            0.08,
            0.0,
        );
        assert_eq!(st, GoalStatus::Succeeded);
        assert!((w - 0.05).abs() < 0.001);
        let (st, r, _) = run(
            GripperGoal::Move {
                width: 0.2,
                speed: 0.05,
            },
            0.08,
            0.0,
        );
        assert_eq!(st, GoalStatus::Aborted);
        assert_eq!(
            r,
            GripperResult::Franka {
                success: false,
                error: FAILED.into()
            }
        );
        let (st, _, _) = run(
            GripperGoal::Move {
                width: 0.04,
                speed: 0.5,
            },
            0.08,
            0.0,
        );
        assert_eq!(st, GoalStatus::Aborted);
    }

    #[test]
    fn gripper_command_is_per_finger_and_closes_by_grasping() {
        // position 0.01 per finger: a 20 mm grasp, which a 25 mm object holds open too wide.
        let (st, r, _) = run(
            GripperGoal::Command {
                position: 0.01,
                max_effort: 30.0,
            },
            0.08,
            0.025,
        );
        assert_eq!(st, GoalStatus::Aborted);
        assert!(matches!(
            r,
            GripperResult::Command {
                reached_goal: false,
                ..
            }
        ));
        // Opening is a move.
        let (st, r, w) = run(
            GripperGoal::Command {
                position: 0.03,
                max_effort: 30.0,
            },
            0.02,
            0.0,
        );
        assert_eq!(st, GoalStatus::Succeeded);
        assert!(
            matches!(r, GripperResult::Command { reached_goal: true, position, .. } if (position - w).abs() < 1e-12)
        );
        assert!((w - 0.06).abs() < 0.001);
    }

    #[test]
    fn a_new_command_aborts_the_running_one_an_invalid_one_does_not() {
        let mut s = GripperServer::new(GripperLimits::default());
        let mut out = vec![];
        s.goal([1; 16], GripperGoal::Homing, 0.0, 0.04, &mut out);
        s.goal(
            [2; 16],
            GripperGoal::Move {
                width: 1.0,
                speed: 0.1,
            },
            0.05,
            0.04,
            &mut out,
        );
        assert_eq!(s.active_id(), Some([1; 16]));
        out.clear();
        s.goal(
            [3; 16],
            GripperGoal::Move {
                width: 0.01,
                speed: 0.1,
            },
            0.1,
            0.05,
            &mut out,
        );
        assert!(
            matches!(&out[0], GripperOut::Done { id, status: GoalStatus::Aborted, result: GripperResult::Franka { error, .. } } if *id == [1; 16] && error == ABORTED)
        );
        assert_eq!(s.active_id(), Some([3; 16]));
    }
}
