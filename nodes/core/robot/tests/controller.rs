//! The controller core's user-facing behaviour: tracking, watchdogs, bad input, enable/disable.
mod common;

use common::target_of;
use twinloop_robot::panda::{self, DOF, READY};
use twinloop_robot::{
    ArmTick, ArmTrajectory, ControllerConfig, ControllerCore, IkError, IkMode, InputError, Reason,
    TrajectoryPoint,
};

/// The knot a command has the robot reach `dt` (0.01 s) after `now`: where a perfect follower
/// is at the next tick.
fn next_knot(t: &ArmTrajectory, now: f64) -> TrajectoryPoint {
    t.points
        .iter()
        .find(|p| (t.start_s + p.time_from_start_s - (now + 0.01)).abs() < 1e-9)
        .cloned()
        .unwrap_or_else(|| panic!("no knot at {} in {t:?}", now + 0.01))
}

fn names(prefix: &str) -> Vec<String> {
    let mut v: Vec<String> = (1..=7).map(|i| format!("{prefix}joint{i}")).collect();
    v.push(format!("{prefix}finger_joint1"));
    v
}

fn js(c: &mut ControllerCore, t: f64, q: &[f64; DOF]) {
    let mut p = q.to_vec();
    p.push(0.02);
    c.on_joint_state(t, &names("panda_"), &p).unwrap();
}

fn core() -> ControllerCore {
    ControllerCore::new(ControllerConfig::default()).unwrap()
}

#[test]
fn tracks_a_target_within_limits() {
    for mode in [IkMode::Full, IkMode::DlsStep { lambda: 0.05 }] {
        let mut c = ControllerCore::new(ControllerConfig {
            ik_mode: mode,
            ..Default::default()
        })
        .unwrap();
        let goal_q = [0.3, -0.5, 0.2, -2.0, 0.1, 1.8, 0.5];
        let (p, r) = target_of(&goal_q);
        let mut q = READY;
        let vmax = [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61];
        let mut last = q;
        for k in 0..300 {
            let now = k as f64 * 0.01;
            js(&mut c, now, &q);
            c.on_target(now, "panda_link0", p, r).unwrap();
            match c.tick(now).arm {
                ArmTick::Command(traj) => {
                    let pt = next_knot(&traj, now);
                    for i in 0..DOF {
                        let v = (pt.positions[i] - last[i]) / 0.01;
                        assert!(
                            v.abs() <= vmax[i] * (1.0 + 1e-6),
                            "{mode:?} joint {i} at {v} rad/s"
                        );
                        assert!(pt.positions[i] - q[i] <= 0.05 + 1e-9);
                    }
                    last = pt.positions;
                    q = pt.positions; // a perfect follower
                }
                other => panic!("{mode:?} tick {k}: {other:?}"),
            }
        }
        let s = panda::default_solver().unwrap();
        let e = twinloop_robot::pose_error(&s.arm().fk(&q), &s.arm().fk(&goal_q));
        assert!(
            e.fixed_rows::<3>(0).norm() < 1e-4 && e.fixed_rows::<3>(3).norm() < 1e-3,
            "{mode:?}: {e:?}"
        );
    }
}

#[test]
fn stale_target_holds_once_then_resumes() {
    let mut c = core();
    let (p, r) = target_of(&READY);
    js(&mut c, 0.0, &READY);
    c.on_target(0.0, "panda_link0", p, r).unwrap();
    assert!(matches!(c.tick(0.0).arm, ArmTick::Command(_)));
    js(&mut c, 0.3, &READY);
    match c.tick(0.3).arm {
        ArmTick::Hold(traj, Reason::TargetTimeout { age_s }) => {
            let pt = next_knot(&traj, 0.3);
            assert!((age_s - 0.3).abs() < 1e-12);
            assert_eq!(pt.positions, READY);
            assert_eq!(pt.velocities, [0.0; DOF]);
        }
        other => panic!("{other:?}"),
    }
    js(&mut c, 0.31, &READY);
    assert_eq!(c.tick(0.31).arm, ArmTick::Nothing(Reason::AlreadyHeld));
    c.on_target(0.32, "panda_link0", p, r).unwrap();
    js(&mut c, 0.32, &READY);
    assert!(matches!(c.tick(0.32).arm, ArmTick::Command(_)));
}

#[test]
fn stale_or_incomplete_joint_states_command_nothing() {
    let mut c = core();
    let (p, r) = target_of(&READY);
    assert_eq!(c.tick(0.0).arm, ArmTick::Nothing(Reason::NoJointState));
    js(&mut c, 0.0, &READY);
    c.on_target(1.0, "panda_link0", p, r).unwrap();
    assert!(matches!(
        c.tick(1.0).arm,
        ArmTick::Nothing(Reason::StaleJointState { .. })
    ));
    let partial: Vec<String> = names("panda_")
        .into_iter()
        .filter(|n| n != "panda_joint3")
        .collect();
    let err = c.on_joint_state(1.0, &partial, &[0.0; 7]).unwrap_err();
    assert_eq!(err, InputError::MissingJoints(vec!["panda_joint3".into()]));
    assert_eq!(
        c.tick(1.0).arm,
        ArmTick::Nothing(Reason::MissingJoints(vec!["panda_joint3".into()]))
    );
    assert!(matches!(
        c.on_joint_state(1.0, &names("panda_"), &[0.0; 3]),
        Err(InputError::Mismatched { .. })
    ));
    let mut bad = READY.to_vec();
    bad.push(0.0);
    bad[2] = f64::NAN;
    assert!(matches!(
        c.on_joint_state(1.0, &names("panda_"), &bad),
        Err(InputError::NonFinite { .. })
    ));
}

#[test]
fn ik_failure_keeps_the_last_safe_command() {
    let mut c = core();
    let (p, r) = target_of(&READY);
    js(&mut c, 0.0, &READY);
    c.on_target(0.0, "panda_link0", p, r).unwrap();
    let ArmTick::Command(first) = c.tick(0.0).arm else {
        panic!()
    };
    c.on_target(0.01, "panda_link0", [3.0, 0.0, 0.5], r)
        .unwrap();
    js(&mut c, 0.01, &READY);
    match c.tick(0.01).arm {
        ArmTick::Hold(traj, Reason::Ik(IkError::Unreachable { .. })) => {
            assert_eq!(
                next_knot(&traj, 0.01).positions,
                next_knot(&first, 0.0).positions
            )
        }
        other => panic!("{other:?}"),
    }
    // A target inside the table (from config) collides: also kept.
    let mut cfg = ControllerConfig::default();
    cfg.collision.boxes.push(twinloop_robot::EnvBox {
        name: "table".into(),
        center_m: [0.5, 0.0, -0.06],
        size_m: [1.6, 1.6, 0.1],
        rpy_rad: [0.0; 3],
    });
    let mut c = ControllerCore::new(cfg).unwrap();
    js(&mut c, 0.0, &READY);
    let (p2, r2) = target_of(&[0.0, 1.7628, 0.0, -0.0698, 0.0, 1.5, 0.0]);
    c.on_target(0.0, "panda_link0", p2, r2).unwrap();
    assert_eq!(
        c.tick(0.0).arm,
        ArmTick::Nothing(Reason::Ik(IkError::Collision))
    );
    // The failed search is not repeated for the same target on later ticks; a new target
    // (even at the same pose) is searched again.
    let searches = c.ik_searches();
    js(&mut c, 0.01, &READY);
    assert_eq!(
        c.tick(0.01).arm,
        ArmTick::Nothing(Reason::Ik(IkError::Collision))
    );
    assert_eq!(c.ik_searches(), searches);
    c.on_target(0.02, "panda_link0", p2, r2).unwrap();
    js(&mut c, 0.02, &READY);
    assert_eq!(
        c.tick(0.02).arm,
        ArmTick::Nothing(Reason::Ik(IkError::Collision))
    );
    assert_eq!(c.ik_searches(), searches + 1);
    c.on_target(0.03, "panda_link0", p, r).unwrap();
    js(&mut c, 0.03, &READY);
    assert!(matches!(c.tick(0.03).arm, ArmTick::Command(_)));
}

#[test]
fn bad_targets_are_rejected_with_reasons() {
    let mut c = core();
    let (p, r) = target_of(&READY);
    assert_eq!(
        c.on_target(0.0, "panda_link0", [f64::NAN, 0.0, 0.0], r),
        Err(InputError::NonFinite {
            what: "target pose"
        })
    );
    assert!(matches!(
        c.on_target(0.0, "panda_link0", p, [0.0, 0.0, f64::INFINITY, 1.0]),
        Err(InputError::NonFinite { .. })
    ));
    assert!(matches!(
        c.on_target(0.0, "camera", p, r),
        Err(InputError::UnknownFrame { .. })
    ));
    assert!(matches!(
        c.on_target(0.0, "panda_link0", p, [0.0; 4]),
        Err(InputError::BadQuaternion { .. })
    ));
    // Nothing was accepted.
    js(&mut c, 0.0, &READY);
    assert_eq!(c.tick(0.0).arm, ArmTick::Nothing(Reason::NoTarget));
}

#[test]
fn enable_disable_gripper_and_prefix() {
    let mut c = ControllerCore::new(ControllerConfig {
        joint_prefix: "fr3_".into(),
        ..Default::default()
    })
    .unwrap();
    assert_eq!(c.joint_names()[6], "fr3_joint7");
    assert_eq!(c.finger_joint_names()[1], "fr3_finger_joint2");
    let (p, r) = target_of(&READY);
    let mut pos = READY.to_vec();
    pos.push(0.0);
    c.on_joint_state(0.0, &names("fr3_"), &pos).unwrap();
    c.on_target(0.0, "panda_link0", p, r).unwrap();
    c.on_gripper(0.06).unwrap();
    assert!(matches!(
        c.on_gripper(0.2),
        Err(InputError::GripperRange(_))
    ));
    assert!(c.on_gripper(f64::NAN).is_err());
    c.set_enabled(false);
    let t = c.tick(0.0);
    assert_eq!(t.arm, ArmTick::Nothing(Reason::Disabled));
    assert_eq!(t.gripper, None);
    c.set_enabled(true);
    // A target from before the re-enable is dropped; the next one is followed.
    let t = c.tick(0.0);
    assert_eq!(t.arm, ArmTick::Nothing(Reason::NoTarget));
    assert_eq!(
        t.gripper,
        Some(twinloop_robot::GripperTarget {
            width_m: 0.06,
            finger_m: 0.03
        })
    );
    assert_eq!(c.tick(0.0).gripper, None, "sent once");
    c.on_target(0.0, "panda_link0", p, r).unwrap();
    assert!(matches!(c.tick(0.0).arm, ArmTick::Command(_)));
    // panda_ names are missing for an fr3_ controller.
    assert!(c.on_joint_state(0.0, &names("panda_"), &pos).is_err());
}

#[test]
fn config_is_validated() {
    let e = serde_json::from_str::<ControllerConfig>(r#"{"rate_hz": 100, "bogus": 1}"#);
    assert!(e.is_err());
    let cfg: ControllerConfig = serde_json::from_str(
        r#"{"rate_hz": 250, "ik_mode": {"kind": "dls_step", "lambda": 0.05}}"#,
    )
    .unwrap();
    assert_eq!(cfg.ik_mode, IkMode::DlsStep { lambda: 0.05 });
    for bad in [
        ControllerConfig {
            rate_hz: 0.0,
            ..Default::default()
        },
        ControllerConfig {
            command_timeout_s: f64::NAN,
            ..Default::default()
        },
        ControllerConfig {
            joint_prefix: String::new(),
            ..Default::default()
        },
        ControllerConfig {
            urdf_path: "/nonexistent.urdf".into(),
            ..Default::default()
        },
        ControllerConfig {
            ik_mode: IkMode::DlsStep { lambda: -1.0 },
            ..Default::default()
        },
    ] {
        assert!(ControllerCore::new(bad).is_err());
    }
}

#[test]
fn arm_not_following_stops_then_holds_where_it_is() {
    let mut c = core();
    let goal = [0.3, -0.5, 0.2, -2.0, 0.1, 1.8, 0.5];
    let (p, r) = target_of(&goal);
    let mut prev = READY;
    let mut vel = [0.0; DOF];
    for k in 0..20 {
        let now = k as f64 * 0.01;
        js(&mut c, now, &prev);
        c.on_target(now, "panda_link0", p, r).unwrap();
        let ArmTick::Command(traj) = c.tick(now).arm else {
            panic!()
        };
        let pt = next_knot(&traj, now);
        vel = std::array::from_fn(|i| (pt.positions[i] - prev[i]) / 0.01);
        prev = pt.positions;
    }
    assert!(vel.iter().any(|v| v.abs() > 0.5), "moving fast: {vel:?}");
    // The arm is pushed 0.5 rad away on joint 1 (or a controller switch left it there).
    let mut pushed = prev;
    pushed[0] += 0.5;
    let acc = panda::JointDynLimits::from_file(panda::limits_path())
        .unwrap()
        .max_acc_rad_s2;
    let mut stopping = 0;
    let mut k = 20;
    let held = loop {
        let now = k as f64 * 0.01;
        js(&mut c, now, &pushed);
        c.on_target(now, "panda_link0", p, r).unwrap();
        match c.tick(now).arm {
            // First a stop within the limits: no jump in velocity.
            ArmTick::Hold(traj, Reason::TrackingError { joint: 0, .. })
                if next_knot(&traj, now).positions != pushed =>
            {
                let pt = next_knot(&traj, now);
                let v: [f64; DOF] = std::array::from_fn(|i| (pt.positions[i] - prev[i]) / 0.01);
                for i in 0..DOF {
                    let dv = (v[i] - vel[i]).abs();
                    assert!(
                        dv <= acc[i] * 0.01 * (1.0 + 1e-6),
                        "joint {i}: {vel:?} -> {v:?}"
                    );
                }
                (prev, vel) = (pt.positions, v);
                stopping += 1;
            }
            ArmTick::Hold(traj, Reason::TrackingError { joint: 0, .. }) => {
                break next_knot(&traj, now)
            }
            other => panic!("tick {k}: {other:?}"),
        }
        k += 1;
        assert!(k < 200, "never held");
    };
    assert!(stopping > 0, "held at once, without a stop");
    assert_eq!(held.velocities, [0.0; DOF]);
    // Then it continues from where the arm is.
    let now = k as f64 * 0.01 + 0.01;
    js(&mut c, now, &pushed);
    c.on_target(now, "panda_link0", p, r).unwrap();
    let ArmTick::Command(traj) = c.tick(now).arm else {
        panic!()
    };
    assert!((next_knot(&traj, now).positions[0] - pushed[0]).abs() < 0.05);
}

#[test]
fn a_late_joint_state_is_not_a_tracking_error() {
    // The state arrives 0.1 s late while the arm moves fast: it is far from the last command
    // but near an earlier one, so the controller goes on commanding.
    let mut c = ControllerCore::new(ControllerConfig {
        max_tracking_error_rad: 0.1,
        ..Default::default()
    })
    .unwrap();
    let goal = [1.5, -0.5, 0.2, -2.0, 0.1, 1.8, 0.5];
    let (p, r) = target_of(&goal);
    let mut sent = vec![READY];
    for k in 0..40 {
        let now = k as f64 * 0.01;
        let measured = sent[sent.len().saturating_sub(11)];
        js(&mut c, now, &measured);
        c.on_target(now, "panda_link0", p, r).unwrap();
        match c.tick(now).arm {
            ArmTick::Command(traj) => sent.push(next_knot(&traj, now).positions),
            other => panic!("tick {k}: {other:?}"),
        }
    }
    let lag = (sent[sent.len() - 1][0] - sent[sent.len() - 11][0]).abs();
    assert!(lag > 0.1, "the late state is only {lag} rad behind");
}

#[test]
fn same_inputs_same_outputs() {
    let run = || {
        let mut c = core();
        let mut out = Vec::new();
        let mut q = READY;
        for k in 0..100 {
            let now = k as f64 * 0.01;
            let goal = [
                0.3 * (k as f64 * 0.05).sin(),
                -0.5,
                0.2,
                -2.0,
                0.1,
                1.8,
                0.5,
            ];
            let (p, r) = target_of(&goal);
            js(&mut c, now, &q);
            c.on_target(now, "panda_link0", p, r).unwrap();
            let t = c.tick(now);
            if let ArmTick::Command(traj) = &t.arm {
                q = next_knot(traj, now).positions;
            }
            out.push(t);
        }
        out
    };
    assert_eq!(run(), run());
}

/// The Panda's velocity, acceleration and jerk limits.
const VEL: [f64; DOF] = [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61];
const ACC: [f64; DOF] = [15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0];
const JERK: [f64; DOF] = [7500.0, 3750.0, 5000.0, 6250.0, 7500.0, 10000.0, 10000.0];

/// Plays `commands` (each with the time it reaches the robot) through a stock
/// joint_trajectory_controller at 1 kHz, from rest at `q0`, the arm tracking perfectly, and
/// returns the motion's worst velocity, acceleration and jerk (the last from the 1 kHz
/// differences of the played accelerations) as a fraction of the Panda's limits, and whether
/// every command was accepted.
fn played(q0: &[f64; DOF], commands: &[(f64, ArmTrajectory)]) -> (f64, bool) {
    use twinloop_robot::jtc::{JointPoint, Jtc, JtcConfig, TrajPoint, Trajectory};
    let names: Vec<String> = (1..=7).map(|i| format!("panda_joint{i}")).collect();
    let mut at = JointPoint {
        positions: q0.to_vec(),
        velocities: vec![0.0; DOF],
        accelerations: vec![0.0; DOF],
    };
    let mut jtc = Jtc::new(JtcConfig::stock(&names), &at);
    // The controller's clock starts a second in: a zero stamp would mean "start now".
    let ns = |s: f64| ((s + 1.0) * 1e9).round() as i64;
    let end = commands.last().map_or(0.0, |(t, c)| {
        t.max(c.start_s + c.last().map_or(0.0, |p| p.time_from_start_s))
    });
    let (mut worst, mut accepted) = (0.0f64, true);
    let mut next = commands.iter().peekable();
    let mut prev_acc: Option<Vec<f64>> = None;
    let mut k = ns(commands.first().map_or(0.0, |c| c.0));
    while k <= ns(end) + 1_000_000 {
        let before = jtc.sample(k, &at);
        let mut switched = false;
        while let Some((_, c)) = next.next_if(|(t, _)| ns(*t) <= k) {
            switched = true;
            let traj = Trajectory {
                stamp_ns: ns(c.start_s),
                joint_names: names.clone(),
                points: c
                    .points
                    .iter()
                    .map(|p| TrajPoint {
                        positions: p.positions.to_vec(),
                        velocities: p.velocities.to_vec(),
                        accelerations: p.accelerations.to_vec(),
                        effort: vec![],
                        time_from_start_ns: (p.time_from_start_s * 1e9).round() as i64,
                    })
                    .collect(),
            };
            accepted &= jtc.command(&traj, k).is_ok();
        }
        let s = jtc.sample(k, &at);
        if switched && prev_acc.is_some() {
            // Replacing the trajectory is seamless: the new one plays what the old one did.
            for i in 0..DOF {
                let gap = (s.positions[i] - before.positions[i]).abs()
                    + (s.velocities[i] - before.velocities[i]).abs() * 1e-2
                    + (s.accelerations[i] - before.accelerations[i]).abs() * 1e-4;
                assert!(gap < 1e-9, "joint {i} jumps at {k} ns: {before:?} -> {s:?}");
            }
        }
        for i in 0..DOF {
            worst = worst
                .max((s.velocities[i] / VEL[i]).abs())
                .max((s.accelerations[i] / ACC[i]).abs());
            if let Some(a) = &prev_acc {
                worst =
                    worst.max(((s.accelerations[i] - a[i]) / 1e-3 / JERK[i]).abs() / (1.0 + 1e-4));
            }
        }
        prev_acc = Some(s.accelerations.clone());
        at = s;
        k += 1_000_000;
    }
    (worst, accepted)
}

#[test]
fn stops_within_limits_when_the_target_fails_while_moving() {
    let far = [0.6, -0.485, -0.5, -1.956, 0.5, 1.171, 1.285];
    let (p, r) = target_of(&far);
    for stale in [false, true] {
        let mut c = core();
        let mut cmds = Vec::new();
        let mut sent = Vec::new();
        let mut held = 0;
        // Both take effect 0.25 s in, at speed (a stale target after command_timeout_s 0.2 s).
        let last_good = if stale { 5 } else { 25 };
        for k in 0..200 {
            let now = k as f64 * 0.01;
            js(&mut c, now, cmds.last().unwrap_or(&READY));
            if k < last_good {
                c.on_target(now, "panda_link0", p, r).unwrap();
            } else if !stale {
                c.on_target(now, "panda_link0", [3.0, 0.0, 0.5], r).unwrap();
            }
            match c.tick(now).arm {
                ArmTick::Command(traj) => {
                    cmds.push(next_knot(&traj, now).positions);
                    sent.push((now, traj));
                }
                ArmTick::Hold(traj, reason) => {
                    assert!(matches!(
                        (stale, &reason),
                        (true, Reason::TargetTimeout { .. }) | (false, Reason::Ik(_))
                    ));
                    cmds.push(next_knot(&traj, now).positions);
                    sent.push((now, traj));
                    held += 1;
                }
                ArmTick::Nothing(Reason::AlreadyHeld) if stale => {}
                other => panic!("stale={stale} tick {k}: {other:?}"),
            }
        }
        // The stock controller accepts every command and plays them within the limits, the
        // commands arriving 3 ms after they were sent.
        let late: Vec<(f64, ArmTrajectory)> =
            sent.iter().map(|(t, c)| (t + 0.003, c.clone())).collect();
        let (ratio, accepted) = played(&READY, &late);
        assert!(accepted, "stale={stale}: a command was rejected");
        assert!(ratio <= 1.0 + 1e-6, "stale={stale}: {ratio} of a limit");
        let n = cmds.len();
        assert_eq!(cmds[n - 1], cmds[n - 2], "stale={stale}: not at rest");
        // More than one hold: it braked over several periods instead of stopping at once.
        assert!(held > 5, "stale={stale}: {held} holds");
    }
}

#[test]
fn an_arm_moved_during_a_long_hold_is_held_where_it_is() {
    // The target went stale and the controller stopped commanding; meanwhile the arm was moved
    // (no recent command to compare with): a new target starts from where the arm is.
    let mut c = core();
    let (p, r) = target_of(&READY);
    js(&mut c, 0.0, &READY);
    c.on_target(0.0, "panda_link0", p, r).unwrap();
    assert!(matches!(c.tick(0.0).arm, ArmTick::Command(_)));
    for k in 1..100 {
        let now = k as f64 * 0.01;
        js(&mut c, now, &READY);
        c.tick(now);
    }
    let mut moved = READY;
    moved[2] += 0.5;
    js(&mut c, 1.0, &moved);
    c.on_target(1.0, "panda_link0", p, r).unwrap();
    match c.tick(1.0).arm {
        ArmTick::Hold(traj, Reason::TrackingError { joint: 2, .. }) => {
            assert_eq!(next_knot(&traj, 1.0).positions, moved)
        }
        other => panic!("{other:?}"),
    }
}

/// The adapter's loop, simulated: a 100 Hz grid, targets arriving between its ticks (some
/// unreachable), each taken by an early tick at its arrival that restarts the grid from there.
fn run_with_early_ticks(
    targets: &[(f64, [f64; DOF])],
    unreachable_every: usize,
) -> (Vec<(f64, ArmTrajectory)>, Vec<f64>) {
    let mut c = core();
    let (mut cmds, mut first_command_after) = (Vec::new(), Vec::new());
    let mut q = READY;
    let mut next = 0.0;
    let mut pending = targets.iter().enumerate().peekable();
    // A perfect follower: the arm is where it was last commanded.
    let mut handle = |arm: &ArmTick, now: f64, q: &mut [f64; DOF]| {
        if let ArmTick::Command(traj) | ArmTick::Hold(traj, _) = arm {
            cmds.push((now, traj.clone()));
            if let Some(p) = traj.reference_at(now) {
                *q = p.positions;
            }
        }
    };
    while next < 4.0 {
        if let Some((k, (t, goal))) = pending.next_if(|(_, (t, _))| *t < next) {
            js(&mut c, *t, &q);
            let (p, r) = if unreachable_every > 0 && k % unreachable_every == 1 {
                ([3.0, 0.0, 0.5], target_of(goal).1)
            } else {
                target_of(goal)
            };
            c.on_target(*t, "panda_link0", p, r).unwrap();
            if let Some(tick) = c.tick_on_target(*t) {
                handle(&tick.arm, *t, &mut q);
                first_command_after.push(0.0);
                next = t + 0.01;
            } else {
                first_command_after.push(next - t);
            }
            // Nothing new arrived: no second early tick.
            assert!(c.tick_on_target(*t + 0.005).is_none());
            continue;
        }
        js(&mut c, next, &q);
        let tick = c.tick(next);
        handle(&tick.arm, next, &mut q);
        next += 0.01;
    }
    (cmds, first_command_after)
}

#[test]
fn early_ticks_on_target_arrival_stay_within_limits() {
    // Targets at ~10 Hz, arriving at varied phases of the grid, far enough apart to move fast.
    let goals = [
        [0.3, -0.5, 0.2, -2.0, 0.1, 1.8, 0.5],
        [-0.4, -0.2, -0.3, -2.4, -0.2, 2.2, 1.2],
        [0.6, -0.9, 0.4, -1.7, 0.5, 1.4, 0.1],
    ];
    let targets: Vec<(f64, [f64; DOF])> = (0..35)
        .map(|k| {
            let t = 0.05 + k as f64 * 0.1 + 0.0013 * ((k * 7) % 9) as f64;
            (t, goals[(k / 3) % goals.len()])
        })
        .collect();
    for unreachable_every in [0, 4] {
        let (cmds, waits) = run_with_early_ticks(&targets, unreachable_every);
        // Each command reaches the robot 2 ms after it was sent.
        let late: Vec<(f64, ArmTrajectory)> =
            cmds.iter().map(|(t, c)| (t + 0.002, c.clone())).collect();
        let (ratio, accepted) = played(&READY, &late);
        assert!(
            accepted,
            "unreachable_every {unreachable_every}: a command was rejected"
        );
        assert!(
            ratio <= 1.0 + 1e-6,
            "unreachable_every {unreachable_every}: {ratio} of a limit"
        );
        // No interval longer than the period, and most targets commanded on arrival.
        assert!(cmds.windows(2).all(|w| w[1].0 - w[0].0 <= 0.01 + 1e-9));
        let on_arrival = waits.iter().filter(|w| **w == 0.0).count();
        assert!(
            on_arrival * 10 >= waits.len() * 8,
            "unreachable_every {unreachable_every}: {on_arrival} of {} on arrival",
            waits.len()
        );
    }
}

#[test]
fn no_early_tick_without_a_new_commandable_target() {
    let mut c = core();
    let (p, r) = target_of(&READY);
    assert!(c.tick_on_target(0.0).is_none(), "no target");
    js(&mut c, 0.0, &READY);
    c.on_target(0.0, "panda_link0", p, r).unwrap();
    assert!(matches!(
        c.tick_on_target(0.0).map(|t| t.arm),
        Some(ArmTick::Command(_))
    ));
    assert!(c.tick_on_target(0.001).is_none(), "the same target again");
    c.on_target(0.0005, "panda_link0", p, r).unwrap();
    assert!(
        c.tick_on_target(0.0005).is_none(),
        "too soon after the last command"
    );
    assert!(matches!(c.tick(0.01).arm, ArmTick::Command(_)));
    // Stale joint states, disabled: the regular tick decides (and says why).
    c.on_target(0.5, "panda_link0", p, r).unwrap();
    assert!(c.tick_on_target(0.5).is_none(), "stale joint state");
    assert!(matches!(
        c.tick(0.5).arm,
        ArmTick::Nothing(Reason::StaleJointState { .. })
    ));
    js(&mut c, 0.6, &READY);
    c.set_enabled(false);
    c.on_target(0.6, "panda_link0", p, r).unwrap();
    assert!(c.tick_on_target(0.6).is_none(), "disabled");
    assert!(matches!(
        c.tick(0.6).arm,
        ArmTick::Nothing(Reason::Disabled)
    ));
}
