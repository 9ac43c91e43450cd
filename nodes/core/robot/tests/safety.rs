#![allow(clippy::needless_range_loop)]
//! The safety filter under random and adversarial input: no emitted command breaks a limit.
use proptest::prelude::*;
use twinloop_robot::panda::{self, JointDynLimits};
use twinloop_robot::{SafetyConfig, SafetyError, SafetyLimits, SafetyState};

fn panda_config(margin: f64, step: f64) -> SafetyConfig {
    let (_, chain) = panda::load_chain(panda::urdf_path()).unwrap();
    let dynl = JointDynLimits::from_file(panda::limits_path()).unwrap();
    assert_eq!(dynl.joint_names, chain.joint_names());
    SafetyConfig {
        lower_rad: chain.joints.iter().map(|j| j.limits.lower).collect(),
        upper_rad: chain.joints.iter().map(|j| j.limits.upper).collect(),
        position_margin_rad: margin,
        max_vel_rad_s: chain.joints.iter().map(|j| j.limits.velocity).collect(),
        max_acc_rad_s2: dynl.max_acc_rad_s2,
        max_jerk_rad_s3: dynl.max_jerk_rad_s3,
        max_step_rad: step,
    }
}

/// A joint_trajectory_controller's quintic spline between two points with positions,
/// velocities and accelerations (ros2_controllers' `interpolate_between_points`), written here
/// independently of the filter: its position, velocity, acceleration and jerk at `t`.
fn quintic(a: (f64, f64, f64), b: (f64, f64, f64), h: f64, t: f64) -> [f64; 4] {
    let (p0, v0, a0) = a;
    let (p1, v1, a1) = b;
    let c = [
        p0,
        v0,
        0.5 * a0,
        (-20.0 * p0 + 20.0 * p1 - 3.0 * a0 * h * h + a1 * h * h - 12.0 * v0 * h - 8.0 * v1 * h)
            / (2.0 * h.powi(3)),
        (30.0 * p0 - 30.0 * p1 + 3.0 * a0 * h * h - 2.0 * a1 * h * h
            + 16.0 * v0 * h
            + 14.0 * v1 * h)
            / (2.0 * h.powi(4)),
        (-12.0 * p0 + 12.0 * p1 - a0 * h * h + a1 * h * h - 6.0 * v0 * h - 6.0 * v1 * h)
            / (2.0 * h.powi(5)),
    ];
    [
        c[0] + c[1] * t + c[2] * t * t + c[3] * t.powi(3) + c[4] * t.powi(4) + c[5] * t.powi(5),
        c[1] + 2.0 * c[2] * t
            + 3.0 * c[3] * t * t
            + 4.0 * c[4] * t.powi(3)
            + 5.0 * c[5] * t.powi(4),
        2.0 * c[2] + 6.0 * c[3] * t + 12.0 * c[4] * t * t + 20.0 * c[5] * t.powi(3),
        6.0 * c[3] + 24.0 * c[4] * t + 60.0 * c[5] * t * t,
    ]
}

/// Checks the motion a joint_trajectory_controller plays from knot `prev` to knot `next`
/// (`dt` apart) against the configured limits, sampled finer than its 1 kHz loop.
fn assert_within(cfg: &SafetyConfig, prev: &SafetyState, next: &SafetyState, dt: f64) {
    let n = 40;
    for i in 0..prev.q.len() {
        let lo = cfg.lower_rad[i] + cfg.position_margin_rad;
        let hi = cfg.upper_rad[i] - cfg.position_margin_rad;
        let dq = next.q[i] - prev.q[i];
        assert!(
            dq.abs() <= cfg.max_step_rad * (1.0 + 1e-9),
            "joint {i} step {dq}"
        );
        for k in 0..=n {
            let t = dt * k as f64 / n as f64;
            let [q, v, a, j] = quintic(
                (prev.q[i], prev.qd[i], prev.qdd[i]),
                (next.q[i], next.qd[i], next.qdd[i]),
                dt,
                t,
            );
            let tol = 1e-6;
            assert!(
                q >= lo - 1e-9 && q <= hi + 1e-9,
                "joint {i} position {q} outside [{lo}, {hi}] at {t}"
            );
            assert!(
                v.abs() <= cfg.max_vel_rad_s[i] * (1.0 + tol),
                "joint {i} velocity {v} at {t}"
            );
            assert!(
                a.abs() <= cfg.max_acc_rad_s2[i] * (1.0 + tol),
                "joint {i} acceleration {a} at {t}"
            );
            // The quintic's jerk from rounded knot values: allow the rounding it amplifies.
            let jtol =
                1e-6 * cfg.max_jerk_rad_s3[i] + 1e3 * f64::EPSILON * (1.0 + q.abs()) / dt.powi(3);
            assert!(
                j.abs() <= cfg.max_jerk_rad_s3[i] + jtol,
                "joint {i} jerk {j} at {t}"
            );
        }
    }
}

/// The stop from `state`: every segment within the limits, the last knot exactly at rest.
fn assert_stops(cfg: &SafetyConfig, lim: &SafetyLimits, state: &SafetyState, dt: f64) {
    let stop = lim
        .stop(state, dt)
        .expect("a stop from every emitted state");
    let mut prev = state.clone();
    for s in &stop {
        assert_within(cfg, &prev, s, dt);
        prev = s.clone();
    }
    assert!(prev.is_at_rest(), "the stop ends at rest: {prev:?}");
}

#[derive(Debug, Clone)]
enum Req {
    Near(Vec<f64>),     // small offsets from the current command
    Anywhere(Vec<f64>), // anywhere, also far outside the limits
    Special(usize, u8), // a NaN / inf / -inf / huge value in one joint
    WrongLen(usize),
}

fn req() -> impl Strategy<Value = Req> {
    prop_oneof![
        4 => prop::collection::vec(-0.3f64..0.3, 7).prop_map(Req::Near),
        3 => prop::collection::vec(-10.0f64..10.0, 7).prop_map(Req::Anywhere),
        1 => (0usize..7, 0u8..4).prop_map(|(j, k)| Req::Special(j, k)),
        1 => (0usize..12).prop_filter("not 7", |n| *n != 7).prop_map(Req::WrongLen),
    ]
}

impl Req {
    /// The requested positions, relative to the current command where it says so.
    fn from(&self, state: &SafetyState) -> Vec<f64> {
        match self {
            Req::Near(d) => state.q.iter().zip(d).map(|(q, d)| q + d).collect(),
            Req::Anywhere(v) => v.clone(),
            Req::Special(j, k) => {
                let mut v = state.q.clone();
                v[*j] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e300][*k as usize];
                v
            }
            Req::WrongLen(n) => vec![0.0; *n],
        }
    }
}

/// Limits with `margin` and `step`, and a start at rest at fractions `start` of each range.
fn start_at(margin: f64, step: f64, start: &[f64]) -> (SafetyConfig, SafetyLimits, SafetyState) {
    let cfg = panda_config(margin, step);
    let lim = SafetyLimits::new(cfg.clone()).unwrap();
    let mut q0: Vec<f64> = (0..7)
        .map(|i| {
            let lo = cfg.lower_rad[i] + margin;
            let hi = cfg.upper_rad[i] - margin;
            lo + start[i] * (hi - lo)
        })
        .collect();
    lim.clamp_position(&mut q0);
    let state = SafetyState::at_rest(&q0);
    (cfg, lim, state)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    #[test]
    fn no_emitted_command_breaks_a_limit(
        dt in prop::sample::select(vec![0.001, 0.004, 0.01, 1.0 / 30.0]),
        margin in 0.0f64..0.1,
        step in 0.005f64..0.5,
        start in prop::collection::vec(0.0f64..1.0, 7),
        reqs in prop::collection::vec(req(), 1..300),
    ) {
        let (cfg, lim, mut state) = start_at(margin, step, &start);
        let mut commands = 0usize;
        for r in reqs {
            let requested = r.from(&state);
            match lim.filter(&state, &requested, dt) {
                Ok(cmd) => {
                    assert_within(&cfg, &state, &cmd.state(), dt);
                    state = cmd.state();
                    // Every command carries the stop from its knot: check it now and then.
                    if commands.is_multiple_of(25) {
                        assert_stops(&cfg, &lim, &state, dt);
                    }
                    commands += 1;
                }
                Err(e) => {
                    // Only bad input is refused; a valid request always gets a safe command.
                    let bad_input = matches!(r, Req::WrongLen(_))
                        || matches!(r, Req::Special(_, k) if k < 3);
                    prop_assert!(bad_input, "refused valid input {:?}: {}", r, e);
                    match r {
                        Req::WrongLen(_) => prop_assert!(matches!(e, SafetyError::WrongLength { .. }), "{}", e),
                        _ => prop_assert!(matches!(e, SafetyError::NonFinite { .. }), "{}", e),
                    }
                }
            }
        }
    }

    #[test]
    fn reaches_a_reachable_target(
        dt in prop::sample::select(vec![0.001, 0.01]),
        target in prop::collection::vec(0.05f64..0.95, 7),
    ) {
        let cfg = panda_config(0.02, 0.2);
        let lim = SafetyLimits::new(cfg.clone()).unwrap();
        let goal: Vec<f64> = (0..7).map(|i| {
            let lo = cfg.lower_rad[i] + 0.02;
            let hi = cfg.upper_rad[i] - 0.02;
            lo + target[i] * (hi - lo)
        }).collect();
        let mut q0 = vec![0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785];
        lim.clamp_position(&mut q0);
        let mut state = SafetyState::at_rest(&q0);
        // Worst case ~6.7 rad at >= 2.175 rad/s plus ramps: 6 s is plenty.
        for _ in 0..(6.0 / dt) as usize {
            let cmd = lim.filter(&state, &goal, dt).unwrap();
            assert_within(&cfg, &state, &cmd.state(), dt);
            state = cmd.state();
        }
        for i in 0..7 {
            prop_assert!((state.q[i] - goal[i]).abs() < 1e-6, "joint {} at {} want {}", i, state.q[i], goal[i]);
            prop_assert!(state.qd[i].abs() < 1e-6);
        }
    }
}

#[test]
fn bad_state_dt_and_config_are_errors() {
    let cfg = panda_config(0.01, 0.1);
    let lim = SafetyLimits::new(cfg.clone()).unwrap();
    let ok = SafetyState::at_rest(&[0.0, 0.0, 0.0, -1.5, 0.0, 1.5, 0.0]);
    let q = ok.q.clone();
    for dt in [0.0, -0.01, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            lim.filter(&ok, &q, dt),
            Err(SafetyError::BadDt(_))
        ));
    }
    let mut s = ok.clone();
    s.q[3] = 0.5; // outside joint 4's range
    assert!(matches!(
        lim.filter(&s, &q, 0.01),
        Err(SafetyError::StateOutsideLimits { joint: 3, .. })
    ));
    let mut s = ok.clone();
    s.qd[0] = f64::NAN;
    assert!(matches!(
        lim.filter(&s, &q, 0.01),
        Err(SafetyError::StateOutsideLimits { joint: 0, .. })
    ));
    let mut s = ok.clone();
    s.qd.pop();
    assert!(matches!(
        lim.filter(&s, &q, 0.01),
        Err(SafetyError::WrongLength { .. })
    ));
    let mut c = cfg.clone();
    c.max_vel_rad_s[2] = f64::NAN;
    assert!(SafetyLimits::new(c).is_err());
    let mut c = cfg.clone();
    c.position_margin_rad = 10.0;
    assert!(SafetyLimits::new(c).is_err());
    let mut c = cfg;
    c.upper_rad.pop();
    assert!(SafetyLimits::new(c).is_err());
}

#[test]
fn limits_toml_rejects_bad_files() {
    assert!(JointDynLimits::from_toml_str(
        "joint_names = [\"a\"]\nmax_acc_rad_s2 = [1.0]\nmax_jerk_rad_s3 = [1.0]\n"
    )
    .is_ok());
    assert!(JointDynLimits::from_toml_str(
        "joint_names = [\"a\"]\nmax_acc_rad_s2 = [1.0, 2.0]\nmax_jerk_rad_s3 = [1.0]\n"
    )
    .is_err());
    assert!(JointDynLimits::from_toml_str(
        "joint_names = [\"a\"]\nmax_acc_rad_s2 = [-1.0]\nmax_jerk_rad_s3 = [1.0]\n"
    )
    .is_err());
    assert!(JointDynLimits::from_toml_str(
        "joint_names = [\"a\"]\nmax_acc_rad_s2 = [1.0]\nmax_jerk_rad_s3 = [1.0]\nextra = 1\n"
    )
    .is_err());
}
