"""A joint_trajectory_controller (ros2_controllers, Humble/Jazzy behaviour) for the rclpy robots
of the tests: every command passes the controller's checks with its default parameters
(`validate_trajectory_msg`), a new trajectory replaces the active one, a zero stamp starts it
now, and it is sampled as the controller samples (`Trajectory::sample`): from the measured state
before the first point, linear / cubic / quintic between points by what they carry, the last
point held. Written independently of twinloop's Rust model (nodes/core/robot/src/jtc.rs) from
the same source."""
import math

EPS = 2.220446049250313e-16  # the controller's `std::numeric_limits<double>::epsilon()`


class Rejected(Exception):
    pass


def stamp_ns(t):
    return t.sec * 1_000_000_000 + t.nanosec


def validate(joints, msg, now_ns):
    """Raises Rejected with the controller's reason; joints: the controller's joint names."""
    names = list(msg.joint_names)
    if len(names) != len(joints):
        raise Rejected("Joints on incoming trajectory don't match the controller joints.")
    if not names:
        raise Rejected("Empty joint names on incoming trajectory.")
    if not msg.points:
        raise Rejected("Empty trajectory received.")
    for n in names:
        if n not in joints:
            raise Rejected(f"Incoming joint {n} doesn't match the controller's joints.")
    last = msg.points[-1]
    for n, v in zip(names, last.velocities):
        if abs(v) > EPS:
            raise Rejected(f"Velocity of last trajectory point of joint {n} is not zero: {v}")
    start = stamp_ns(msg.header.stamp)
    if start != 0:
        end = start + stamp_ns(last.time_from_start)
        if end < now_ns:
            raise Rejected(f"Received trajectory with non-zero start time ({start * 1e-9:.9f}) that ends in the past ({end * 1e-9:.9f})")
    for i in range(1, len(msg.points)):
        if stamp_ns(msg.points[i].time_from_start) <= stamp_ns(msg.points[i - 1].time_from_start):
            raise Rejected(f"Time between points {i - 1} and {i} is not strictly increasing")
    for i, p in enumerate(msg.points):
        if len(p.positions) != len(names):
            raise Rejected(f"Mismatch between joint_names size ({len(names)}) and positions ({len(p.positions)}) at point #{i}.")
        if len(p.velocities) not in (0, len(names)) or len(p.accelerations) not in (0, len(names)):
            raise Rejected(f"Mismatch between joint_names size and velocities or accelerations at point #{i}.")
        if len(p.effort):
            raise Rejected(f"Trajectory point {i} has effort but the controller has no effort command interface.")


def quintic(p0, v0, a0, p1, v1, a1, h, t):
    """Position, velocity, acceleration at t of the controller's quintic between two points."""
    c = [p0, v0, 0.5 * a0,
         (-20 * p0 + 20 * p1 - 3 * a0 * h * h + a1 * h * h - 12 * v0 * h - 8 * v1 * h) / (2 * h ** 3),
         (30 * p0 - 30 * p1 + 3 * a0 * h * h - 2 * a1 * h * h + 16 * v0 * h + 14 * v1 * h) / (2 * h ** 4),
         (-12 * p0 + 12 * p1 - a0 * h * h + a1 * h * h - 6 * v0 * h - 6 * v1 * h) / (2 * h ** 5)]
    q = sum(c[k] * t ** k for k in range(6))
    v = sum(k * c[k] * t ** (k - 1) for k in range(1, 6))
    a = sum(k * (k - 1) * c[k] * t ** (k - 2) for k in range(2, 6))
    return q, v, a


def interpolate(a, ta, b, tb, t):
    """a, b: (positions, velocities or [], accelerations or []); times in ns."""
    n = len(a[0])
    h = (tb - ta) * 1e-9
    s = min(max((t - ta) * 1e-9, 0.0), h)
    outside = t < ta or t > tb
    has_v = a[1] and b[1] and not outside
    has_a = has_v and a[2] and b[2]
    out = ([0.0] * n, [0.0] * n, [0.0] * n)
    for i in range(n):
        p0, p1 = a[0][i], b[0][i]
        if not has_v:
            slope = (p1 - p0) / h if h else 0.0
            out[0][i], out[1][i] = p0 + slope * s, slope
        elif not has_a:
            v0, v1 = a[1][i], b[1][i]
            c2 = (-3 * p0 + 3 * p1 - 2 * v0 * h - v1 * h) / (h * h)
            c3 = (2 * p0 - 2 * p1 + v0 * h + v1 * h) / (h ** 3)
            out[0][i] = p0 + v0 * s + c2 * s * s + c3 * s ** 3
            out[1][i] = v0 + 2 * c2 * s + 3 * c3 * s * s
            out[2][i] = 2 * c2 + 6 * c3 * s
        else:
            out[0][i], out[1][i], out[2][i] = quintic(p0, a[1][i], a[2][i], p1, b[1][i], b[2][i], h, s)
    return out


class Jtc:
    def __init__(self, joints, q0):
        self.joints = list(joints)
        self.hold = (list(q0), [0.0] * len(q0), [0.0] * len(q0))
        self.points = None  # [(tfs_ns, positions, velocities, accelerations)] in controller order
        self.start = None
        self.before = None
        self.accepted = self.rejected = 0
        self.last_error = None

    def command(self, msg, now_ns):
        """Checks and takes a trajectory; raises Rejected (the controller logs it and drops it)."""
        try:
            validate(self.joints, msg, now_ns)
        except Rejected as e:
            self.rejected += 1
            self.last_error = str(e)
            raise
        order = [list(msg.joint_names).index(j) for j in self.joints]
        pick = lambda v: [v[k] for k in order] if len(v) else []  # noqa: E731
        self.points = [(stamp_ns(p.time_from_start), pick(p.positions), pick(p.velocities), pick(p.accelerations))
                       for p in msg.points]
        s = stamp_ns(msg.header.stamp)
        self.start = s if s != 0 else None
        self.before = None
        self.accepted += 1

    def done(self, now_ns):
        return self.points is None or (self.start is not None and now_ns >= self.start + self.points[-1][0])

    def sample(self, now_ns, measured_q, measured_v=None):
        """(positions, velocities, accelerations) desired at now_ns."""
        if self.points is None:
            return self.hold
        n = len(self.joints)
        if self.start is None:
            self.start = now_ns
        if self.before is None:
            self.before = (now_ns, (list(measured_q), list(measured_v or [0.0] * n), [0.0] * n))
        if now_ns < self.before[0]:
            return self.before[1]
        first = self.points[0]
        t_first = self.start + first[0]
        if now_ns < t_first:
            b = self.before[1]
            a = (b[0], b[1] if first[2] else [], b[2] if first[3] else [])
            return interpolate(a, self.before[0], first[1:], t_first, now_ns)
        for p, nxt in zip(self.points, self.points[1:]):
            t0, t1 = self.start + p[0], self.start + nxt[0]
            if t0 <= now_ns < t1:
                return interpolate(p[1:], t0, nxt[1:], t1, now_ns)
        last = self.points[-1]
        return (list(last[1]), list(last[2]) or [0.0] * n, list(last[3]) or [0.0] * n)


def played_limits(joints, q0, commands, limits, restart_ok=lambda t_ns, q: False, step_ns=1_000_000):
    """Plays (arrival_ns, JointTrajectory) commands through a fresh controller at 1 kHz, the arm
    tracking perfectly, and returns the worst velocity / acceleration / jerk as fractions of
    `limits` ({"velocity", "acceleration", "jerk"}: per-joint lists) and the number of restarts:
    commands whose played position jumps (more than 1e-6 rad) from where the arm was, which are
    allowed only where restart_ok(t_ns, q_new) says (a controller restarting from a measured
    position at rest). Raises Rejected for a command the controller refuses."""
    jtc = Jtc(joints, q0)
    if not commands:
        return {"vel": 0.0, "acc": 0.0, "jerk": 0.0}, 0
    t = commands[0][0]
    end = max(c[0] for c in commands)
    end = max(end, max(stamp_ns(m.header.stamp) + stamp_ns(m.points[-1].time_from_start) for _, m in commands))
    k, prev, worst, restarts = 0, None, {"vel": 0.0, "acc": 0.0, "jerk": 0.0}, 0
    q = list(q0)
    while t <= end + step_ns:
        jumped = False
        before = jtc.sample(t, q)  # what the active trajectory plays now
        while k < len(commands) and commands[k][0] <= t:
            jtc.command(commands[k][1], t)
            k += 1
            jumped = True
        s = jtc.sample(t, q)
        gap = max(abs(a - b) for a, b in zip(s[0], before[0]))
        if jumped and prev is not None and gap > 1e-6:
            if not restart_ok(t, s[0]):
                m, prev_m = commands[k - 1][1], commands[k - 2][1] if k >= 2 else None
                raise Rejected(f"the played position jumps {gap:.3g} rad at {t * 1e-9:.3f} s "
                               f"(command {k - 1} of {len(commands)}, stamped {stamp_ns(m.header.stamp) * 1e-9:.4f}, "
                               f"{len(m.points)} points, arriving {(t - stamp_ns(m.header.stamp)) * 1e-6:.2f} ms after its stamp; "
                               f"the one before stamped {stamp_ns(prev_m.header.stamp) * 1e-9 if prev_m else 0:.4f})")
            restarts += 1
            prev = None
        for i in range(len(joints)):
            worst["vel"] = max(worst["vel"], abs(s[1][i]) / limits["velocity"][i])
            worst["acc"] = max(worst["acc"], abs(s[2][i]) / limits["acceleration"][i])
            if prev is not None:
                worst["jerk"] = max(worst["jerk"], abs(s[2][i] - prev[2][i]) / (step_ns * 1e-9) / limits["jerk"][i])
        prev, q = s, s[0]
        t += step_ns
    return worst, restarts
