"""The Franka Hand as franka_gripper and libfranka present it, sans IO: commands and the measured
finger width go in, finger set-points and command outcomes come out. The physics (or a
kinematic stand-in) moves the fingers; this decides what the gripper does and what it reports.

Facts it follows (franka_ros2 franka_gripper/src/gripper_action_server.cpp, libfranka
include/franka/gripper.h and src/gripper.cpp):
- every goal is accepted; homing, move and grasp each run one libfranka command whose result
  is `success` (the goal succeeds) or not (aborted), `error` the text of a CommandException;
- libfranka maps the hand's reply: success -> true, unsuccessful -> false (no error text),
  failed -> "libfranka gripper: Command failed!", aborted -> "libfranka gripper: Command aborted!";
- grasp succeeds iff (width - epsilon.inner) < d < (width + epsilon.outer), d the finger
  distance once the fingers stop;
- stop ends a running move or grasp (it replies aborted) and succeeds;
- GripperCommand: target = 2 * position; out of [0, max_width] -> aborted with an empty result;
  within 1e-4 of the current width -> succeeded at once; opening -> move(target, default_speed),
  closing -> grasp(target, default_speed, max_effort, default epsilons); the result's position
  is the width after the command, reached_goal its success.
The hand runs one command at a time: a new one aborts the running one (franka_ros issue 238:
a grasp answered "Command aborted!" while moves kept arriving). Limits: franka.md (max width
0.08 m, 0.2 m/s, 70 N grasp force)."""
import math
from dataclasses import dataclass, field

MAX_WIDTH_M = 0.08
MAX_SPEED_M_S = 0.2
MAX_FORCE_N = 70.0
MOVE_FORCE_N = 20.0  # the hand's continuous force, what a move pushes with
DEFAULT_SPEED_M_S = 0.1  # franka_gripper default_speed
DEFAULT_EPSILON_M = 0.005  # franka_gripper default_grasp_epsilon.inner / .outer
SAME_POSITION_M = 1e-4  # GripperCommand's kSamePositionThreshold
MOVE_TOLERANCE_M = 1e-3  # a move has arrived within this
STALL_WINDOW_S = 0.1  # fingers that moved less than a fifth of their speed over this have stopped

FAILED = "libfranka gripper: Command failed!"
ABORTED = "libfranka gripper: Command aborted!"


@dataclass
class Outcome:
    success: bool
    error: str = ""


@dataclass
class Command:
    """One libfranka gripper command; `outcome` is set when the hand replies."""
    kind: str  # homing | move | grasp
    width: float = 0.0
    speed: float = DEFAULT_SPEED_M_S
    force: float = MOVE_FORCE_N
    epsilon_inner: float = DEFAULT_EPSILON_M
    epsilon_outer: float = DEFAULT_EPSILON_M
    started_s: float = 0.0
    phase: str = ""  # homing: close, then open
    outcome: Outcome | None = None
    trace: list = field(default_factory=list)  # (t, width) over the stall window


@dataclass
class GripperCommandPlan:
    """What franka_gripper does with a GripperCommand goal: finish at once (`immediate`, with the
    result's reached_goal and whether the goal succeeds) or run `command`."""
    immediate: bool
    reached_goal: bool = False
    succeed: bool = False
    position: float = 0.0
    command: Command | None = None
    log: str = ""


def _finite(*xs):
    return all(isinstance(x, (int, float)) and math.isfinite(x) for x in xs)


class FrankaHand:
    def __init__(self, width=MAX_WIDTH_M, max_width=MAX_WIDTH_M, move_stall_timeout_s=100.0):
        self.width = width  # measured finger distance (m)
        self.max_width = max_width  # what homing measured
        self.is_grasped = False
        self.active: Command | None = None
        self.grasped: Command | None = None  # the last successful grasp, while it holds
        # A move blocked by an object keeps pushing for about 100 s before it gives up (franka_ros
        # issue 281; libfranka issue 18: "2-3 minutes").
        self.move_stall_timeout_s = move_stall_timeout_s
        self.hold_width = width  # where the fingers stay with no command

    # ---------------------------------------------------------------- commands
    def _start(self, cmd, now_s, reason):
        """Starts `cmd`, aborting the running one; an invalid one fails at once (the caller logs
        `reason`) and leaves the running one alone."""
        cmd.started_s = now_s
        if reason:
            cmd.outcome = Outcome(False, FAILED)
            return cmd, reason
        self._abort_active()
        self.grasped = None
        self.is_grasped = False
        self.active = cmd
        return cmd, ""

    def _abort_active(self):
        if self.active is not None:
            self.active.outcome = Outcome(False, ABORTED)
            self.hold_width = self.width
            self.active = None

    def homing(self, now_s):
        return self._start(Command("homing", phase="close", speed=MAX_SPEED_M_S / 2), now_s, "")

    def move(self, width, speed, now_s):
        reason = ""
        if not _finite(width, speed):
            reason = f"move: width {width} and speed {speed} must be finite"
        elif not 0.0 <= width <= self.max_width:
            reason = f"move: width {width} m outside [0, {self.max_width}] m"
        elif not 0.0 < speed <= MAX_SPEED_M_S:
            reason = f"move: speed {speed} m/s outside (0, {MAX_SPEED_M_S}] m/s"
        return self._start(Command("move", width=width, speed=speed), now_s, reason)

    def grasp(self, width, speed, force, epsilon_inner, epsilon_outer, now_s):
        reason = ""
        if not _finite(width, speed, force, epsilon_inner, epsilon_outer):
            reason = "grasp: width, speed, force and epsilons must be finite"
        elif not 0.0 <= width <= self.max_width:
            reason = f"grasp: width {width} m outside [0, {self.max_width}] m"
        elif not 0.0 < speed <= MAX_SPEED_M_S:
            reason = f"grasp: speed {speed} m/s outside (0, {MAX_SPEED_M_S}] m/s"
        elif not 0.0 < force <= MAX_FORCE_N:
            reason = f"grasp: force {force} N outside (0, {MAX_FORCE_N}] N"
        elif epsilon_inner < 0 or epsilon_outer < 0:
            reason = f"grasp: epsilons ({epsilon_inner}, {epsilon_outer}) must be >= 0"
        cmd = Command("grasp", width=width, speed=speed, force=force,
                      epsilon_inner=epsilon_inner, epsilon_outer=epsilon_outer)
        return self._start(cmd, now_s, reason)

    def stop(self):
        """libfranka stop(): ends a running move or grasp (it replies aborted) and releases the
        grasp force; returns its own Outcome."""
        self._abort_active()
        self.grasped = None
        self.is_grasped = False
        self.hold_width = self.width
        return Outcome(True)

    def gripper_command(self, position, max_effort, now_s):
        target = 2.0 * position
        if not _finite(target) or target > self.max_width or target < 0:
            return GripperCommandPlan(True, log=f"GripperServer: Commanding out of range width! max_width = {self.max_width:f} command = {target:f}")
        if abs(target - self.width) < SAME_POSITION_M:
            return GripperCommandPlan(True, reached_goal=True, succeed=True, position=self.width)
        if target >= self.width:
            cmd, log = self.move(target, DEFAULT_SPEED_M_S, now_s)
        else:
            cmd, log = self.grasp(target, DEFAULT_SPEED_M_S, max_effort, DEFAULT_EPSILON_M, DEFAULT_EPSILON_M, now_s)
        return GripperCommandPlan(False, command=cmd, log=log)

    # ---------------------------------------------------------------- the hand's loop
    def drive(self):
        """Finger set-point now: (target width m, width rate m/s, force per finger N)."""
        c = self.active
        if c is None:
            if self.grasped is not None:  # a grasp keeps squeezing until stop or a new command
                return 0.0, self.grasped.speed, self.grasped.force
            return self.hold_width, DEFAULT_SPEED_M_S, MOVE_FORCE_N
        if c.kind == "homing":
            return (0.0 if c.phase == "close" else MAX_WIDTH_M), c.speed, MOVE_FORCE_N
        if c.kind == "move":
            return c.width, c.speed, MOVE_FORCE_N
        return 0.0, c.speed, c.force  # grasp: close until the fingers stop

    def _stopped(self, c, now_s):
        c.trace.append((now_s, self.width))
        while c.trace and c.trace[0][0] < now_s - STALL_WINDOW_S:
            c.trace.pop(0)
        if now_s - c.started_s < STALL_WINDOW_S or not c.trace:
            return False
        moved = abs(self.width - c.trace[0][1])
        return moved < max(2e-4, 0.2 * c.speed * STALL_WINDOW_S)

    def update(self, now_s, width):
        """Feeds the measured finger distance; returns the command that finished now, if any."""
        self.width = width
        if self.grasped is not None:
            g = self.grasped
            self.is_grasped = g.width - g.epsilon_inner < width < g.width + g.epsilon_outer
        c = self.active
        if c is None:
            return None
        stopped = self._stopped(c, now_s)
        if c.kind == "move":
            if abs(width - c.width) <= MOVE_TOLERANCE_M and stopped:
                return self._finish(Outcome(True))
            if stopped and now_s - c.started_s > self.move_stall_timeout_s:
                return self._finish(Outcome(False))
        elif c.kind == "grasp":
            if stopped:
                ok = c.width - c.epsilon_inner < width < c.width + c.epsilon_outer
                if ok:
                    self.grasped, self.is_grasped = c, True
                return self._finish(Outcome(ok))
        elif c.kind == "homing" and stopped:
            if c.phase == "close":
                c.phase, c.trace, c.started_s = "open", [], now_s
            else:
                # Homing measures the finger travel: full travel unless something blocked it.
                self.max_width = MAX_WIDTH_M if width > MAX_WIDTH_M - MOVE_TOLERANCE_M else width
                return self._finish(Outcome(True))
        return None

    def _finish(self, outcome):
        c = self.active
        c.outcome = outcome
        self.active = None
        self.hold_width = self.width
        return c

    def reset(self, width=MAX_WIDTH_M):
        """An operator setting the cell up: the running command is aborted, fingers open."""
        self._abort_active()
        self.grasped, self.is_grasped = None, False
        self.width = self.hold_width = width
