//! A joint_trajectory_controller (ros2_controllers) as it treats every command: the checks of
//! `validate_trajectory_msg` with its default parameters, the replacement of the active
//! trajectory, and its spline sampling (`Trajectory::sample`: linear between points with
//! positions only, cubic with velocities, quintic with accelerations; from the state at the
//! start before the first point; the last point held after the end). The twin plays commands
//! through it, and tests check the motion it plays against the arm's limits.
//!
//! Read from ros2_controllers' joint_trajectory_controller (trajectory.cpp, the topic and
//! action callbacks), the Humble and Jazzy behaviour franka_ros2 runs: a new trajectory
//! replaces the active one; a zero header stamp means "start now"; the state before the first
//! point is the measured one (`interpolate_from_desired_state` false).

use thiserror::Error;

/// A joint state the controller samples or measures: positions, velocities, accelerations.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct JointPoint {
    pub positions: Vec<f64>,
    pub velocities: Vec<f64>,
    pub accelerations: Vec<f64>,
}

/// One point of a commanded trajectory, as trajectory_msgs/JointTrajectoryPoint.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TrajPoint {
    pub positions: Vec<f64>,
    pub velocities: Vec<f64>,
    pub accelerations: Vec<f64>,
    pub effort: Vec<f64>,
    pub time_from_start_ns: i64,
}

/// A commanded trajectory, as trajectory_msgs/JointTrajectory (header stamp in ns, 0: now).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Trajectory {
    pub stamp_ns: i64,
    pub joint_names: Vec<String>,
    pub points: Vec<TrajPoint>,
}

/// The controller's parameters that its checks read (ros2_controllers' defaults otherwise).
#[derive(Debug, Clone, PartialEq)]
pub struct JtcConfig {
    pub joints: Vec<String>,
    pub allow_partial_joints_goal: bool,
    pub allow_nonzero_velocity_at_trajectory_end: bool,
    /// An effort command interface (franka_ros2's bringup JTC has one).
    pub effort_command_interface: bool,
}

impl JtcConfig {
    /// Stock defaults for these joints: full goals only, zero velocity at the end.
    pub fn stock(joints: &[String]) -> JtcConfig {
        JtcConfig {
            joints: joints.to_vec(),
            allow_partial_joints_goal: false,
            allow_nonzero_velocity_at_trajectory_end: false,
            effort_command_interface: false,
        }
    }
}

/// Why a trajectory was rejected, in the controller's words.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Rejected {
    #[error("Joints on incoming trajectory don't match the controller joints.")]
    PartialJoints,
    #[error("Empty joint names on incoming trajectory.")]
    NoJointNames,
    #[error("Empty trajectory received.")]
    NoPoints,
    #[error("Incoming joint {0} doesn't match the controller's joints.")]
    UnknownJoint(String),
    #[error("Velocity of last trajectory point of joint {joint} is not zero: {velocity}")]
    NonzeroEndVelocity { joint: String, velocity: f64 },
    #[error(
        "Received trajectory with non-zero start time ({start_s:.9}) that ends in the past ({end_s:.9})"
    )]
    EndsInThePast { start_s: f64, end_s: f64 },
    #[error(
        "Time between points {before} and {after} is not strictly increasing, it is {before_s} and {after_s} respectively"
    )]
    TimeNotIncreasing {
        before: usize,
        after: usize,
        before_s: f64,
        after_s: f64,
    },
    #[error("Mismatch between joint_names size ({joints}) and positions ({positions}) at point #{point}.")]
    PositionsSize {
        joints: usize,
        positions: usize,
        point: usize,
    },
    #[error(
        "Mismatch between joint_names size ({joints}) and velocities ({velocities}) at point #{point}."
    )]
    VelocitiesSize {
        joints: usize,
        velocities: usize,
        point: usize,
    },
    #[error(
        "Mismatch between joint_names size ({joints}) and accelerations ({accelerations}) at point #{point}."
    )]
    AccelerationsSize {
        joints: usize,
        accelerations: usize,
        point: usize,
    },
    #[error("Trajectory point {0} has effort but the controller has no effort command interface.")]
    Effort(usize),
    #[error("Trajectory point {point} of joint {joint} is not finite.")]
    NonFinite { point: usize, joint: String },
}

fn secs(ns: i64) -> f64 {
    ns as f64 * 1e-9
}

/// `validate_trajectory_msg`: the checks, in the controller's order, against its clock
/// `now_ns`.
pub fn validate(cfg: &JtcConfig, t: &Trajectory, now_ns: i64) -> Result<(), Rejected> {
    let n = t.joint_names.len();
    if !cfg.allow_partial_joints_goal && n != cfg.joints.len() {
        return Err(Rejected::PartialJoints);
    }
    if n == 0 {
        return Err(Rejected::NoJointNames);
    }
    if t.points.is_empty() {
        return Err(Rejected::NoPoints);
    }
    if let Some(j) = t.joint_names.iter().find(|j| !cfg.joints.contains(j)) {
        return Err(Rejected::UnknownJoint(j.clone()));
    }
    if !cfg.allow_nonzero_velocity_at_trajectory_end {
        let last = t.points.last().expect("points");
        for (k, v) in last.velocities.iter().enumerate() {
            if v.abs() > f64::EPSILON {
                return Err(Rejected::NonzeroEndVelocity {
                    joint: t.joint_names.get(k).cloned().unwrap_or_default(),
                    velocity: *v,
                });
            }
        }
    }
    if t.stamp_ns != 0 {
        let end_ns = t.stamp_ns + t.points.last().expect("points").time_from_start_ns;
        if end_ns < now_ns {
            return Err(Rejected::EndsInThePast {
                start_s: secs(t.stamp_ns),
                end_s: secs(end_ns),
            });
        }
    }
    for (i, w) in t.points.windows(2).enumerate() {
        if w[1].time_from_start_ns <= w[0].time_from_start_ns {
            return Err(Rejected::TimeNotIncreasing {
                before: i,
                after: i + 1,
                before_s: secs(w[0].time_from_start_ns),
                after_s: secs(w[1].time_from_start_ns),
            });
        }
    }
    for (i, p) in t.points.iter().enumerate() {
        if p.positions.len() != n {
            return Err(Rejected::PositionsSize {
                joints: n,
                positions: p.positions.len(),
                point: i,
            });
        }
        if !p.velocities.is_empty() && p.velocities.len() != n {
            return Err(Rejected::VelocitiesSize {
                joints: n,
                velocities: p.velocities.len(),
                point: i,
            });
        }
        if !p.accelerations.is_empty() && p.accelerations.len() != n {
            return Err(Rejected::AccelerationsSize {
                joints: n,
                accelerations: p.accelerations.len(),
                point: i,
            });
        }
        if !p.effort.is_empty() && !cfg.effort_command_interface {
            return Err(Rejected::Effort(i));
        }
        // Not one of the controller's checks, but a NaN it would play: refused here so the
        // twin never commands one.
        let values = p
            .positions
            .iter()
            .chain(&p.velocities)
            .chain(&p.accelerations);
        if let Some(k) = values.clone().position(|v| !v.is_finite()) {
            return Err(Rejected::NonFinite {
                point: i,
                joint: t.joint_names.get(k % n).cloned().unwrap_or_default(),
            });
        }
    }
    Ok(())
}

/// The active trajectory, in the controller's joint order.
#[derive(Debug, Clone)]
struct Active {
    points: Vec<TrajPoint>,
    /// The start (header stamp; set at the first sample when it was zero).
    start_ns: Option<i64>,
    /// The state and time before the first point (set at the first sample).
    before: Option<(i64, JointPoint)>,
}

/// The controller: its active trajectory and what it plays.
#[derive(Debug, Clone)]
pub struct Jtc {
    cfg: JtcConfig,
    active: Option<Active>,
    /// What it holds without a trajectory (the position at activation).
    hold: JointPoint,
}

impl Jtc {
    /// A controller activated with the arm at `current` (it holds there).
    pub fn new(cfg: JtcConfig, current: &JointPoint) -> Jtc {
        let n = cfg.joints.len();
        Jtc {
            hold: JointPoint {
                positions: current.positions.clone(),
                velocities: vec![0.0; n],
                accelerations: vec![0.0; n],
            },
            cfg,
            active: None,
        }
    }

    pub fn config(&self) -> &JtcConfig {
        &self.cfg
    }

    /// A trajectory on `~/joint_trajectory` or as an action goal: checked, then it replaces
    /// the active one. Joints are reordered to the controller's order.
    pub fn command(&mut self, t: &Trajectory, now_ns: i64) -> Result<(), Rejected> {
        validate(&self.cfg, t, now_ns)?;
        let order: Vec<usize> = self
            .cfg
            .joints
            .iter()
            .map(|j| {
                t.joint_names
                    .iter()
                    .position(|n| n == j)
                    .expect("validated")
            })
            .collect();
        let pick = |v: &[f64]| {
            if v.is_empty() {
                vec![]
            } else {
                order.iter().map(|&k| v[k]).collect()
            }
        };
        let points = t
            .points
            .iter()
            .map(|p| TrajPoint {
                positions: pick(&p.positions),
                velocities: pick(&p.velocities),
                accelerations: pick(&p.accelerations),
                effort: pick(&p.effort),
                time_from_start_ns: p.time_from_start_ns,
            })
            .collect();
        self.active = Some(Active {
            points,
            start_ns: (t.stamp_ns != 0).then_some(t.stamp_ns),
            before: None,
        });
        Ok(())
    }

    /// Drops the active trajectory and holds `at` (a cancelled goal, `~/controller_state`'s
    /// hold on deactivation).
    pub fn hold(&mut self, at: &JointPoint) {
        let n = self.cfg.joints.len();
        self.active = None;
        self.hold = JointPoint {
            positions: at.positions.clone(),
            velocities: vec![0.0; n],
            accelerations: vec![0.0; n],
        };
    }

    /// Whether the active trajectory has played out by `now_ns` (or there is none).
    pub fn done(&self, now_ns: i64) -> bool {
        match &self.active {
            Some(a) => match (a.start_ns, a.points.last()) {
                (Some(s), Some(p)) => now_ns >= s + p.time_from_start_ns,
                _ => false,
            },
            None => true,
        }
    }

    /// The desired state at `now_ns`, `measured` being the arm's state (the start of a new
    /// trajectory's first segment).
    pub fn sample(&mut self, now_ns: i64, measured: &JointPoint) -> JointPoint {
        let n = self.cfg.joints.len();
        let Some(a) = self.active.as_mut() else {
            return self.hold.clone();
        };
        let start = *a.start_ns.get_or_insert(now_ns);
        let before = a
            .before
            .get_or_insert_with(|| {
                let mut s = measured.clone();
                s.velocities.resize(n, 0.0);
                s.accelerations.resize(n, 0.0);
                (now_ns, s)
            })
            .clone();
        if now_ns < before.0 {
            return before.1;
        }
        let first = &a.points[0];
        let t_first = start + first.time_from_start_ns;
        if now_ns < t_first {
            let b = with_derivatives(&before.1, first);
            return interpolate(&b, before.0, first, t_first, now_ns);
        }
        for w in a.points.windows(2) {
            let (t0, t1) = (
                start + w[0].time_from_start_ns,
                start + w[1].time_from_start_ns,
            );
            if now_ns >= t0 && now_ns < t1 {
                let s0 = JointPoint {
                    positions: w[0].positions.clone(),
                    velocities: w[0].velocities.clone(),
                    accelerations: w[0].accelerations.clone(),
                };
                return interpolate(&s0, t0, &w[1], t1, now_ns);
            }
        }
        let last = a.points.last().expect("points");
        JointPoint {
            positions: last.positions.clone(),
            velocities: or_zeros(&last.velocities, n),
            accelerations: or_zeros(&last.accelerations, n),
        }
    }
}

fn or_zeros(v: &[f64], n: usize) -> Vec<f64> {
    if v.is_empty() {
        vec![0.0; n]
    } else {
        v.to_vec()
    }
}

/// The state before the trajectory with the derivatives the first point has (zeros added
/// where the state lacks them, as the controller does).
fn with_derivatives(s: &JointPoint, first: &TrajPoint) -> JointPoint {
    let n = s.positions.len();
    JointPoint {
        positions: s.positions.clone(),
        velocities: if first.velocities.is_empty() {
            vec![]
        } else {
            or_zeros(&s.velocities, n)
        },
        accelerations: if first.accelerations.is_empty() {
            vec![]
        } else {
            or_zeros(&s.accelerations, n)
        },
    }
}

/// `interpolate_between_points`: linear, cubic or quintic by what both ends carry.
fn interpolate(a: &JointPoint, ta: i64, b: &TrajPoint, tb: i64, t: i64) -> JointPoint {
    let n = a.positions.len();
    let h = secs(tb - ta);
    let mut s = secs(t - ta).clamp(0.0, h);
    let has_v = !a.velocities.is_empty() && !b.velocities.is_empty();
    let has_a = has_v && !a.accelerations.is_empty() && !b.accelerations.is_empty();
    let outside = t < ta || t > tb;
    let mut out = JointPoint {
        positions: vec![0.0; n],
        velocities: vec![0.0; n],
        accelerations: vec![0.0; n],
    };
    if outside {
        s = s.clamp(0.0, h);
    }
    for i in 0..n {
        let (p0, p1) = (a.positions[i], b.positions[i]);
        if !has_v || outside {
            let slope = if h != 0.0 { (p1 - p0) / h } else { 0.0 };
            out.positions[i] = p0 + slope * s;
            out.velocities[i] = slope;
        } else if !has_a {
            let (v0, v1) = (a.velocities[i], b.velocities[i]);
            let c2 = (-3.0 * p0 + 3.0 * p1 - 2.0 * v0 * h - v1 * h) / (h * h);
            let c3 = (2.0 * p0 - 2.0 * p1 + v0 * h + v1 * h) / (h * h * h);
            out.positions[i] = p0 + v0 * s + c2 * s * s + c3 * s * s * s;
            out.velocities[i] = v0 + 2.0 * c2 * s + 3.0 * c3 * s * s;
            out.accelerations[i] = 2.0 * c2 + 6.0 * c3 * s;
        } else {
            let c = quintic(
                (p0, a.velocities[i], a.accelerations[i]),
                (p1, b.velocities[i], b.accelerations[i]),
                h,
            );
            out.positions[i] = c[0]
                + c[1] * s
                + c[2] * s * s
                + c[3] * s.powi(3)
                + c[4] * s.powi(4)
                + c[5] * s.powi(5);
            out.velocities[i] = c[1]
                + 2.0 * c[2] * s
                + 3.0 * c[3] * s * s
                + 4.0 * c[4] * s.powi(3)
                + 5.0 * c[5] * s.powi(4);
            out.accelerations[i] =
                2.0 * c[2] + 6.0 * c[3] * s + 12.0 * c[4] * s * s + 20.0 * c[5] * s.powi(3);
        }
    }
    out
}

/// The quintic's coefficients between (position, velocity, acceleration) at 0 and at `h`.
pub fn quintic(a: (f64, f64, f64), b: (f64, f64, f64), h: f64) -> [f64; 6] {
    let (p0, v0, a0) = a;
    let (p1, v1, a1) = b;
    if h == 0.0 {
        return [p0, v0, 0.5 * a0, 0.0, 0.0, 0.0];
    }
    let (h2, h3) = (h * h, h * h * h);
    [
        p0,
        v0,
        0.5 * a0,
        (-20.0 * p0 + 20.0 * p1 - 3.0 * a0 * h2 + a1 * h2 - 12.0 * v0 * h - 8.0 * v1 * h)
            / (2.0 * h3),
        (30.0 * p0 - 30.0 * p1 + 3.0 * a0 * h2 - 2.0 * a1 * h2 + 16.0 * v0 * h + 14.0 * v1 * h)
            / (2.0 * h3 * h),
        (-12.0 * p0 + 12.0 * p1 - a0 * h2 + a1 * h2 - 6.0 * v0 * h - 6.0 * v1 * h)
            / (2.0 * h3 * h2),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names() -> Vec<String> {
        vec!["a".into(), "b".into()]
    }

    fn point(t_ms: i64, q: f64, v: f64) -> TrajPoint {
        TrajPoint {
            positions: vec![q, -q],
            velocities: vec![v, -v],
            time_from_start_ns: t_ms * 1_000_000,
            ..Default::default()
        }
    }

    #[test]
    fn stock_checks_refuse_what_a_real_controller_refuses() {
        let cfg = JtcConfig::stock(&names());
        let ok = Trajectory {
            stamp_ns: 0,
            joint_names: names(),
            points: vec![point(10, 0.1, 0.5), point(20, 0.2, 0.0)],
        };
        assert_eq!(validate(&cfg, &ok, 5), Ok(()));
        let mut t = ok.clone();
        t.points.pop();
        assert!(matches!(
            validate(&cfg, &t, 5),
            Err(Rejected::NonzeroEndVelocity { .. })
        ));
        let mut t = ok.clone();
        t.stamp_ns = 1_000_000_000;
        assert!(matches!(
            validate(&cfg, &t, 2_000_000_000),
            Err(Rejected::EndsInThePast { .. })
        ));
        assert_eq!(validate(&cfg, &t, 1_010_000_000), Ok(()));
        let mut t = ok.clone();
        t.points[1].time_from_start_ns = t.points[0].time_from_start_ns;
        assert!(matches!(
            validate(&cfg, &t, 5),
            Err(Rejected::TimeNotIncreasing { .. })
        ));
        let mut t = ok.clone();
        t.joint_names.pop();
        assert_eq!(validate(&cfg, &t, 5), Err(Rejected::PartialJoints));
        let mut t = ok.clone();
        t.joint_names[1] = "c".into();
        assert!(matches!(
            validate(&cfg, &t, 5),
            Err(Rejected::UnknownJoint(_))
        ));
        let mut t = ok;
        t.points[0].velocities.pop();
        assert!(matches!(
            validate(&cfg, &t, 5),
            Err(Rejected::VelocitiesSize { .. })
        ));
    }

    #[test]
    fn plays_from_the_measured_state_then_between_points_then_holds() {
        let cfg = JtcConfig::stock(&names());
        let at = JointPoint {
            positions: vec![0.0, 0.0],
            ..Default::default()
        };
        let mut c = Jtc::new(cfg, &at);
        assert_eq!(c.sample(0, &at).positions, vec![0.0, 0.0]);
        let t = Trajectory {
            stamp_ns: 0,
            joint_names: vec!["b".into(), "a".into()],
            points: vec![point(10, 0.1, 0.0), point(20, 0.3, 0.0)],
        };
        c.command(&t, 100).unwrap();
        // Starts when first sampled (stamp 0): the first segment from the measured state.
        let s = c.sample(100_000_000, &at);
        assert_eq!(s.positions, vec![0.0, 0.0]);
        let mid = c.sample(105_000_000, &at);
        assert!((mid.positions[1] - 0.05).abs() < 1e-12, "{mid:?}");
        // Reordered: joint a is the message's second column (-q).
        assert!((mid.positions[0] + 0.05).abs() < 1e-12);
        let end = c.sample(130_000_000, &at);
        assert_eq!(end.positions, vec![-0.3, 0.3]);
        assert!(c.done(130_000_000));
    }
}
