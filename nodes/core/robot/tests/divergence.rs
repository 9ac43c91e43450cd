//! The divergence monitor inside the controller core: a lagging but following arm never trips
//! it; an arm that stops following, a stale or frozen joint state halt commanding (latched,
//! with the reason) until re-enabled.
mod common;

use common::target_of;
use std::collections::VecDeque;
use twinloop_robot::panda::{DOF, READY};
use twinloop_robot::{
    ArmTick, ControllerConfig, ControllerCore, DivergenceConfig, DivergenceMonitor, Halt, Reason,
};

fn names() -> Vec<String> {
    (1..=7).map(|i| format!("panda_joint{i}")).collect()
}

fn monitored() -> ControllerCore {
    ControllerCore::new(ControllerConfig {
        divergence: DivergenceConfig {
            enabled: true,
            ..Default::default()
        },
        ..Default::default()
    })
    .unwrap()
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Fault {
    None,
    StopFollowing,
    Freeze,
    StopPublishing,
}

/// A position-controlled arm unlike the controller's model: commands act after a latency, each
/// joint responds as a second-order system of its own bandwidth, the measurement has a bias,
/// and the joint state comes at 30 Hz.
struct LaggyArm {
    q: [f64; DOF],
    qd: [f64; DOF],
    reference: [f64; DOF],
    queue: VecDeque<(f64, [f64; DOF])>,
    latency_s: f64,
    bandwidth_hz: f64,
    bias_rad: f64,
    next_state_s: f64,
    header_s: f64,
    fault: Fault,
}

impl LaggyArm {
    fn new() -> Self {
        Self {
            q: READY,
            qd: [0.0; DOF],
            reference: READY,
            queue: VecDeque::new(),
            latency_s: 0.02,
            bandwidth_hz: 4.0,
            bias_rad: 0.004,
            next_state_s: 0.0,
            header_s: 0.0,
            fault: Fault::None,
        }
    }

    fn command(&mut self, now_s: f64, q: [f64; DOF]) {
        self.queue.push_back((now_s + self.latency_s, q));
    }

    /// Advance to `now_s` in 1 ms steps; publish a state to the core when one is due.
    fn run_to(&mut self, now_s: f64, t_s: &mut f64, core: &mut ControllerCore) {
        while *t_s < now_s - 1e-12 {
            *t_s += 0.001;
            while self.queue.front().is_some_and(|(t, _)| *t <= *t_s) {
                let (_, q) = self.queue.pop_front().unwrap();
                if self.fault == Fault::None {
                    self.reference = q;
                }
            }
            if self.fault == Fault::None || self.fault == Fault::StopPublishing {
                let w = std::f64::consts::TAU * self.bandwidth_hz;
                for i in 0..DOF {
                    let acc = w * w * (self.reference[i] - self.q[i]) - 1.8 * w * self.qd[i];
                    self.qd[i] += acc * 0.001;
                    self.q[i] += self.qd[i] * 0.001;
                }
            } else {
                self.qd = [0.0; DOF]; // braked
            }
            if *t_s >= self.next_state_s {
                self.next_state_s += 1.0 / 30.0;
                match self.fault {
                    Fault::StopPublishing => continue,
                    Fault::Freeze => {} // same stamp, same positions
                    _ => self.header_s = *t_s,
                }
                let meas: Vec<f64> = self.q.iter().map(|x| x + self.bias_rad).collect();
                core.on_joint_state_sample(*t_s, Some(self.header_s), &names(), &meas)
                    .unwrap();
            }
        }
    }
}

/// Runs the loop for `seconds` from `*t`: the target sweeps joint 1 and 4 back and forth
/// (about 1 rad/s at the joints). Returns the ticks.
fn run(
    core: &mut ControllerCore,
    arm: &mut LaggyArm,
    t: &mut f64,
    seconds: f64,
) -> Vec<(f64, ArmTick)> {
    let mut out = Vec::new();
    let end = *t + seconds;
    while *t < end - 1e-9 {
        let now = *t + 0.01;
        arm.run_to(now, t, core);
        let mut goal = READY;
        goal[0] = 0.5 * (now * 2.0).sin();
        goal[3] = READY[3] + 0.4 * (now * 2.5).sin();
        let (p, r) = target_of(&goal);
        core.on_target(now, "panda_link0", p, r).unwrap();
        let tick = core.tick(now);
        if let ArmTick::Command(traj) | ArmTick::Hold(traj, _) = &tick.arm {
            arm.command(now, next_knot(traj, now));
        }
        out.push((now, tick.arm));
    }
    out
}

/// Where a command has the arm one period after `now`.
fn next_knot(t: &twinloop_robot::ArmTrajectory, now: f64) -> [f64; DOF] {
    t.points
        .iter()
        .find(|p| (t.start_s + p.time_from_start_s - (now + 0.01)).abs() < 1e-9)
        .map(|p| p.positions)
        .unwrap_or_else(|| panic!("no knot at {}", now + 0.01))
}

fn commands(ticks: &[(f64, ArmTick)]) -> usize {
    ticks
        .iter()
        .filter(|(_, a)| !matches!(a, ArmTick::Nothing(_)))
        .count()
}

fn first_halt(ticks: &[(f64, ArmTick)]) -> Option<(f64, Halt)> {
    ticks.iter().find_map(|(t, a)| match a {
        ArmTick::Nothing(Reason::Halted(h)) => Some((*t, h.clone())),
        _ => None,
    })
}

#[test]
fn a_lagging_arm_that_follows_is_never_halted() {
    let mut core = monitored();
    let mut arm = LaggyArm::new();
    let mut t = 0.0;
    let ticks = run(&mut core, &mut arm, &mut t, 6.0);
    assert_eq!(first_halt(&ticks), None);
    assert!(commands(&ticks) > 590, "{} commands", commands(&ticks));
    // It did lag: the arm is well behind the newest command while it moves.
    let (now, ArmTick::Command(last)) = &ticks.last().unwrap() else {
        panic!()
    };
    let last = next_knot(last, *now);
    let lag = (0..DOF)
        .map(|i| (last[i] - arm.q[i]).abs())
        .fold(0.0, f64::max);
    assert!(lag > 0.02, "lag {lag}");
}

#[test]
fn an_arm_that_stops_following_halts_commanding_until_re_enabled() {
    let mut core = monitored();
    let mut arm = LaggyArm::new();
    let mut t = 0.0;
    run(&mut core, &mut arm, &mut t, 1.0);
    arm.fault = Fault::StopFollowing;
    let t_fault = t;
    let ticks = run(&mut core, &mut arm, &mut t, 2.0);
    let (t_halt, halt) = first_halt(&ticks).expect("no halt");
    match &halt {
        Halt::NotFollowing {
            error_rad, for_s, ..
        } => assert!(*error_rad > 0.1 && *for_s >= 0.3),
        Halt::FarFromCommands { error_rad, .. } => assert!(*error_rad > 0.3),
        other => panic!("{other:?}"),
    }
    let msg = Reason::Halted(halt.clone()).to_string();
    assert!(
        msg.contains("stopped following") && msg.contains("~/enable"),
        "{msg}"
    );
    assert!(
        t_halt - t_fault < 1.0,
        "halted {} s after",
        t_halt - t_fault
    );
    // Latched: nothing after the halt, even when the arm follows again.
    let after: Vec<_> = ticks.iter().filter(|(tt, _)| *tt >= t_halt).collect();
    assert!(after
        .iter()
        .all(|(_, a)| matches!(a, ArmTick::Nothing(Reason::Halted(_)))));
    arm.fault = Fault::None;
    let ticks = run(&mut core, &mut arm, &mut t, 0.5);
    assert_eq!(commands(&ticks), 0);
    assert!(core.halted().is_some());
    core.set_enabled(true);
    assert!(core.halted().is_none());
    let q_resume = arm.q;
    let ticks = run(&mut core, &mut arm, &mut t, 2.0);
    assert_eq!(first_halt(&ticks), None);
    assert!(commands(&ticks) > 190);
    // The first command after resuming starts from where the arm is.
    let (now, ArmTick::Command(p)) = &ticks[0] else {
        panic!("{:?}", ticks[0].1)
    };
    let p = next_knot(p, *now);
    assert!(
        (0..DOF).all(|i| (p[i] - q_resume[i]).abs() < 0.06),
        "{p:?} vs {q_resume:?}"
    );
}

#[test]
fn stale_and_frozen_joint_states_halt() {
    for (fault, frozen) in [(Fault::StopPublishing, false), (Fault::Freeze, true)] {
        let mut core = monitored();
        let mut arm = LaggyArm::new();
        let mut t = 0.0;
        run(&mut core, &mut arm, &mut t, 1.0);
        arm.fault = fault;
        let t_fault = t;
        let ticks = run(&mut core, &mut arm, &mut t, 1.5);
        let (t_halt, halt) = first_halt(&ticks).expect("no halt");
        match halt {
            Halt::Stale { age_s, limit_s } if !frozen => {
                assert!(age_s > limit_s && limit_s == 0.5)
            }
            Halt::Frozen { age_s, .. } if frozen => assert!(age_s > 0.5),
            // A frozen arm also stops following; either reason is right, whichever is first.
            Halt::NotFollowing { .. } | Halt::FarFromCommands { .. } if frozen => {}
            other => panic!("{other:?}"),
        }
        assert!(t_halt - t_fault < 0.6, "{}", t_halt - t_fault);
        assert_eq!(
            commands(&ticks[ticks.iter().position(|x| x.0 >= t_halt).unwrap()..]),
            0
        );
        // The state comes back: still halted until re-enabled.
        arm.fault = Fault::None;
        let ticks = run(&mut core, &mut arm, &mut t, 0.5);
        assert_eq!(commands(&ticks), 0);
        core.set_enabled(true);
        let ticks = run(&mut core, &mut arm, &mut t, 0.5);
        assert!(commands(&ticks) > 45, "{fault:?}: {}", commands(&ticks));
    }
}

#[test]
fn frozen_stamps_are_told_apart_from_silence() {
    let cfg = DivergenceConfig {
        enabled: true,
        ..Default::default()
    };
    let names: [String; DOF] = std::array::from_fn(|i| format!("panda_joint{}", i + 1));
    let mut m = DivergenceMonitor::new(cfg.clone(), 0.3);
    for k in 0..30 {
        m.on_sample(k as f64 * 0.033, Some(7.0)); // the same stamp every time
    }
    assert!(matches!(m.check_fresh(0.99), Some(Halt::Frozen { .. })));
    let mut m = DivergenceMonitor::new(cfg.clone(), 0.3);
    m.on_sample(0.0, Some(1.0));
    assert!(m.check_fresh(0.4).is_none());
    assert!(matches!(m.check_fresh(0.6), Some(Halt::Stale { .. })));
    // Publishers that leave the stamp zero are judged by arrival alone.
    let mut m = DivergenceMonitor::new(cfg.clone(), 0.3);
    for k in 0..30 {
        m.on_sample(k as f64 * 0.033, None);
    }
    assert!(m.check_fresh(0.99).is_none());
    // Off: never halts.
    let mut m = DivergenceMonitor::new(DivergenceConfig::default(), 0.3);
    m.on_sample(0.0, Some(1.0));
    m.on_command(0.0, &READY);
    let mut far = READY;
    far[2] += 1.0;
    assert!(m.check_fresh(10.0).is_none());
    assert!(m.check_following(10.0, &far, &names).is_none());
    // A jump past max_tracking_error_rad halts at once, naming the joint.
    let mut m = DivergenceMonitor::new(cfg, 0.3);
    m.on_command(0.0, &READY);
    match m.check_following(0.01, &far, &names) {
        Some(Halt::FarFromCommands {
            joint, error_rad, ..
        }) => {
            assert_eq!(joint, "panda_joint3");
            assert!((error_rad - 1.0).abs() < 1e-12);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn following_is_judged_only_over_a_live_link_and_after_the_lag() {
    let cfg = DivergenceConfig {
        enabled: true,
        ..Default::default()
    };
    let names: [String; DOF] = std::array::from_fn(|i| format!("panda_joint{}", i + 1));
    let mut far = READY;
    far[5] += 0.2; // beyond max_error_rad, within the hard limit
    let mut m = DivergenceMonitor::new(cfg.clone(), 0.3);
    // The robot's controller has not matched the command publisher: what is sent never
    // arrives, and an arm that stays put is no fault.
    m.set_linked(false, 0.0);
    let mut t = 0.0;
    while t < 2.0 {
        m.on_command(t, &READY);
        assert!(m.check_following(t, &far, &names).is_none(), "{t}");
        t += 0.01;
    }
    // Linked at 2 s: nothing is judged for lag_s, then an arm that does not follow halts.
    m.set_linked(true, 2.0);
    let mut halted = None;
    while t < 3.5 && halted.is_none() {
        m.on_command(t, &READY);
        halted = m.check_following(t, &far, &names).cloned().map(|h| (t, h));
        t += 0.01;
    }
    let (at, h) = halted.expect("halts once linked");
    assert!(at >= 2.0 + cfg.lag_s + cfg.for_s - 0.02, "{at}");
    assert!(
        matches!(h, Halt::NotFollowing { ref joint, .. } if joint == "panda_joint6"),
        "{h:?}"
    );
}

#[test]
fn the_monitor_is_off_by_default_and_validated() {
    assert!(!ControllerConfig::default().divergence.enabled);
    let cfg: ControllerConfig = serde_json::from_str(
        r#"{"divergence": {"enabled": true, "stale_s": 0.4, "max_error_rad": 0.2, "for_s": 0.5, "lag_s": 0.3}}"#,
    )
    .unwrap();
    assert_eq!(cfg.divergence.stale_s, 0.4);
    assert!(serde_json::from_str::<ControllerConfig>(r#"{"divergence": {"stael_s": 1}}"#).is_err());
    for bad in [
        DivergenceConfig {
            stale_s: 0.0,
            ..Default::default()
        },
        DivergenceConfig {
            max_error_rad: f64::NAN,
            ..Default::default()
        },
        DivergenceConfig {
            for_s: -1.0,
            ..Default::default()
        },
        DivergenceConfig {
            lag_s: f64::INFINITY,
            ..Default::default()
        },
    ] {
        let e = ControllerCore::new(ControllerConfig {
            divergence: bad,
            ..Default::default()
        })
        .err()
        .expect("accepted");
        assert!(e.to_string().contains("divergence."), "{e}");
    }
}
