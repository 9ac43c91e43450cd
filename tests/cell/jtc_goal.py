"""What a joint_trajectory_controller does about FollowJointTrajectory goals while it plays
their trajectory (tests/cell/jtc.py plays it), sans IO: each control step takes the played
(desired) and measured state and says whether the active goal ends and whether to hold.

Facts from ros2_controllers (joint_trajectory_controller.cpp `update`, `goal_accepted_callback`,
`goal_cancelled_callback`, `preempt_active_goal`, `set_hold_position`,
`set_success_trajectory_point`; tolerances.hpp; the parameter defaults in
joint_trajectory_controller_parameters.yaml):
- default constraints: goal_time 0 (wait for the goal tolerances as long as it takes),
  stopped_velocity_tolerance 0.01 rad/s as every joint's goal velocity tolerance, trajectory and
  goal position tolerances 0 (not checked); a tolerance of 0 is not checked;
- a goal's tolerances: > 0 replaces the default, 0 keeps it, -1 erases it (no check), any
  other negative value is illegal and the defaults are used for the whole goal;
- path tolerances apply before the last point's time (and on the first sample), goal tolerances
  after it; errors are desired - measured (positions and velocities: an effort-commanded arm
  with position and velocity state, as franka_ros2's panda_arm_controller);
- past the last point inside the goal tolerances: SUCCESSFUL "Goal successfully reached!", the
  last point held; outside them for longer than goal_time (when non-zero):
  GOAL_TOLERANCE_VIOLATED "Aborted due to goal_time_tolerance exceeding by <s> seconds", the
  current position held; a path violation: PATH_TOLERANCE_VIOLATED "Aborted due to path
  tolerance violation", the current position held; while holding, nothing is checked;
- a new goal aborts the active one: INVALID_GOAL "Current goal preempted by new incoming
  action."; a cancel of the active goal: canceled with an empty result, current position held;
- a topic trajectory does not end the active goal: the goal is judged on what is played now."""
from dataclasses import dataclass

SUCCESSFUL, INVALID_GOAL, PATH_TOLERANCE_VIOLATED, GOAL_TOLERANCE_VIOLATED = 0, -1, -4, -5
PREEMPTED = "Current goal preempted by new incoming action."
DEACTIVATED = "Current goal cancelled during deactivate transition."
ERASE = -1.0
FLOAT_EPS = 1.1920928955078125e-07  # std::numeric_limits<float>::epsilon(), the erase test


@dataclass
class Tol:
    position: float = 0.0
    velocity: float = 0.0
    acceleration: float = 0.0


@dataclass
class Tolerances:
    state: list
    goal: list
    goal_time: float = 0.0


def default_tolerances(n, goal_time=0.0, stopped_velocity=0.01, trajectory=0.0, goal=0.0):
    return Tolerances([Tol(trajectory) for _ in range(n)], [Tol(goal, stopped_velocity) for _ in range(n)], goal_time)


def _resolve(default, value):
    if value > 0.0:
        return value
    if abs(value - ERASE) < FLOAT_EPS:
        return 0.0
    if value < 0.0:
        raise ValueError
    return default


def goal_tolerances(defaults, goal, joints):
    """(Tolerances for a FollowJointTrajectory goal, the controller's ERROR line or "")."""
    gt = goal.goal_time_tolerance
    gt_s = gt.sec + gt.nanosec * 1e-9
    try:
        goal_time = _resolve(defaults.goal_time, gt_s)
    except ValueError:
        return defaults, f"Specified illegal goal_time_tolerance: {gt_s:f}. Using default tolerances"
    out = Tolerances([Tol(**vars(t)) for t in defaults.state], [Tol(**vars(t)) for t in defaults.goal], goal_time)
    for which, items, into in (("path_tolerance", goal.path_tolerance, out.state), ("goal_tolerance", goal.goal_tolerance, out.goal)):
        for jt in items:
            if jt.name not in joints:
                return defaults, f"joint '{jt.name}' specified in goal.{which} does not exist. Using default tolerances."
            i = joints.index(jt.name)
            for comp in ("position", "velocity", "acceleration"):
                try:
                    setattr(into[i], comp, _resolve(getattr(into[i], comp), getattr(jt, comp)))
                except ValueError:
                    return defaults, f"joint '{jt.name}' specified in goal.{which} has a invalid {comp} tolerance. Using default tolerances."
    return out, ""


def within(tol, e_pos, e_vel, e_acc=0.0):
    return not ((tol.position > 0 and abs(e_pos) > tol.position) or (tol.velocity > 0 and abs(e_vel) > tol.velocity)
                or (tol.acceleration > 0 and abs(e_acc) > tol.acceleration))


@dataclass
class Step:
    """One control step's verdict: `result` (error_code, error_string) when the active `goal`
    ends (`succeeded` says how), `hold` = "current" | "last" | None, `log` a line for the log."""
    result: tuple | None = None
    goal: object = None  # the goal that ended
    succeeded: bool = False
    hold: str | None = None
    log: str = ""
    level: str = "info"  # the controller's severity for `log`: info | warn | error


class GoalSupervisor:
    def __init__(self, defaults):
        self.defaults = defaults
        self.tol = defaults
        self.goal = None  # the active goal's handle (opaque here)
        self.holding = False

    def new_trajectory(self):
        """A trajectory (topic or goal) replaced the played one."""
        self.holding = False

    def accept(self, goal_handle, tolerances):
        """A goal accepted: returns the preempted goal (to abort with INVALID_GOAL, PREEMPTED) or None."""
        old, self.goal, self.tol = self.goal, goal_handle, tolerances
        self.holding = False
        return old

    def cancel(self, goal_handle):
        """A cancel request: True when it was the active goal (canceled, current position held)."""
        if self.goal is not None and self.goal is goal_handle:
            self.goal = None
            self.holding = True
            return True
        return False

    def step(self, now_ns, start_ns, last_tfs_ns, err_pos, err_vel, first_sample):
        """start_ns + last_tfs_ns: when the played trajectory's last point is due (None: nothing
        played); err_*: desired - measured per joint."""
        if start_ns is None or last_tfs_ns is None:
            return Step()
        before_last = now_ns < start_ns + last_tfs_ns
        since_last_s = (now_ns - start_ns - last_tfs_ns) * 1e-9
        moving_bad = outside = False
        within_time = True
        if not self.holding:
            for i in range(len(err_pos)):
                if (before_last or first_sample) and not within(self.tol.state[i], err_pos[i], err_vel[i]):
                    moving_bad = True
                if not before_last and not within(self.tol.goal[i], err_pos[i], err_vel[i]):
                    outside = True
                    if self.tol.goal_time != 0.0 and since_last_s > self.tol.goal_time:
                        within_time = False
        if self.goal is not None:
            if moving_bad:
                return self._end((PATH_TOLERANCE_VIOLATED, "Aborted due to path tolerance violation"), False, "current",
                                 "Aborted due to state tolerance violation", "warn")
            if not before_last and not self.holding:
                if not outside:
                    return self._end((SUCCESSFUL, "Goal successfully reached!"), True, "last", "Goal reached, success!", "info")
                if not within_time:
                    s = f"Aborted due to goal_time_tolerance exceeding by {since_last_s:f} seconds"
                    return self._end((GOAL_TOLERANCE_VIOLATED, s), False, "current", s, "warn")
            return Step()
        if moving_bad:
            self.holding = True
            return Step(hold="current", log="Holding position due to state tolerance violation", level="error")
        if not before_last and not within_time:
            self.holding = True
            return Step(hold="current", log="Exceeded goal_time_tolerance: holding position...", level="error")
        return Step()

    def _end(self, result, succeeded, hold, log, level):
        goal, self.goal = self.goal, None
        self.holding = True
        return Step(result=result, goal=goal, succeeded=succeeded, hold=hold, log=log, level=level)
