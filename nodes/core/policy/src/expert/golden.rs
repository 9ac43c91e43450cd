//! Pins the expert's exact output: fixed closed-loop runs over synthetic part states, every bit
//! of every target, width, goal, phase and grasp hashed per run. A change to the expert's
//! arithmetic or phase logic changes a digest; update the table only for an intended change.

use super::geometry::lerp;
use super::*;
use crate::obs::{JointObs, RobotState};
use nalgebra::{
    Isometry3, Matrix3, Point3, Rotation3, Translation3, Unit, UnitQuaternion, Vector3,
};

/// A handle on a part moving along its joint; the part follows the TCP while it is grasped.
pub(super) struct Sim {
    revolute: bool,
    axis: Unit<Vector3<f64>>,
    origin: Point3<f64>,
    handle0: Isometry3<f64>,
    pub(super) q: f64,
    /// Where the part stops (a contact short of the joint's upper limit).
    block: f64,
}

impl Sim {
    pub(super) fn new(task: ExpertTask, q: f64, block: f64) -> Sim {
        let revolute = task.revolute();
        let (hx, hy) = (
            -Vector3::x(),
            if revolute { Vector3::z() } else { Vector3::y() },
        );
        let rot = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
            Matrix3::from_columns(&[hx, hy, hx.cross(&hy)]),
        ));
        Sim {
            revolute,
            axis: if revolute {
                -Vector3::z_axis()
            } else {
                Unit::new_normalize(hx)
            },
            origin: Point3::new(0.6, 0.2, 0.35),
            handle0: Isometry3::from_parts(Translation3::new(0.55, -0.1, 0.35), rot),
            q,
            block,
        }
    }

    /// The same part elsewhere.
    fn shifted(mut self, by: Vector3<f64>) -> Sim {
        self.origin += by;
        self.handle0.translation.vector += by;
        self
    }

    pub(super) fn upper(&self) -> f64 {
        if self.revolute {
            1.6
        } else {
            0.4
        }
    }

    pub(super) fn handle(&self) -> Isometry3<f64> {
        let m = if self.revolute {
            let r = UnitQuaternion::from_axis_angle(&self.axis, self.q);
            Isometry3::from_parts(Translation3::from(self.origin.coords), r)
                * Translation3::from(-self.origin.coords)
        } else {
            Isometry3::from_parts(
                Translation3::from(self.axis.into_inner() * self.q),
                UnitQuaternion::identity(),
            )
        };
        m * self.handle0
    }

    pub(super) fn follow(&mut self, tcp: &Isometry3<f64>) {
        let d = tcp.translation.vector - self.origin.coords;
        self.q = if self.revolute {
            let h = self.handle0.translation.vector - self.origin.coords;
            let a = self.axis.into_inner();
            let (hp, dp) = (h - a * a.dot(&h), d - a * a.dot(&d));
            hp.cross(&dp).dot(&a).atan2(hp.dot(&dp))
        } else {
            (tcp.translation.vector - self.handle0.translation.vector).dot(&self.axis)
        }
        .clamp(0.0, self.block);
    }

    pub(super) fn observation(&self, task: ExpertTask, t: f64) -> PartObservation {
        PartObservation {
            stamp_s: t,
            task,
            target_motion: if self.revolute { 0.53 } else { 0.2 },
            handle: PartBox {
                pose: self.handle(),
                size_m: Vector3::new(0.02, 0.1, 0.02),
            },
            part: PartBox {
                pose: self.handle(),
                size_m: Vector3::new(0.02, 0.4, 0.3),
            },
            joint: PartJoint {
                revolute: self.revolute,
                axis: self.axis,
                origin_m: self.origin,
                position: self.q,
                lower: 0.0,
                upper: self.upper(),
            },
        }
    }
}

/// One scripted run.
struct Case {
    task: ExpertTask,
    cfg: ExpertConfig,
    q_start: f64,
    /// Joint position the part cannot pass (None: its upper limit).
    block: Option<f64>,
    /// Fraction of the way to the target the TCP gets each step (1: perfect tracking).
    tracking: f64,
    /// At this step the part jumps by this much and is not held for a second.
    kick: Option<(usize, f64)>,
    /// Start on the straight line in (between the stand-off and the grasp), not at the
    /// ready pose.
    start_on_line: bool,
    /// Steps with a NaN joint position, a clock that jumps or goes back, and a reset.
    disturb: bool,
    /// The handle and the joint moved by this from the usual place in front of the robot.
    shift: Vector3<f64>,
    steps: usize,
}

impl Case {
    fn new(task: ExpertTask) -> Case {
        Case {
            task,
            cfg: ExpertConfig {
                plan_reach: false,
                ..ExpertConfig::default()
            },
            q_start: if task.opens() {
                0.0
            } else if task.revolute() {
                0.58
            } else {
                0.25
            },
            block: None,
            tracking: 1.0,
            kick: None,
            start_on_line: false,
            disturb: false,
            shift: Vector3::zeros(),
            steps: 600,
        }
    }
}

struct Fnv(u64);

impl Fnv {
    fn u64(&mut self, v: u64) {
        for b in v.to_le_bytes() {
            self.0 = (self.0 ^ b as u64).wrapping_mul(0x100_0000_01b3);
        }
    }
    fn f(&mut self, v: f64) {
        self.u64(v.to_bits());
    }
    fn pose(&mut self, p: &Isometry3<f64>) {
        p.translation.vector.iter().for_each(|v| self.f(*v));
        p.rotation.coords.iter().for_each(|v| self.f(*v));
    }
    fn str(&mut self, s: &str) {
        s.bytes().for_each(|b| self.u64(b as u64));
    }
    /// What the expert shows after a step besides its output: phase, goal and grasp.
    fn expert(&mut self, e: &Expert) {
        let (code, since) = phase_code(e.phase());
        self.u64(code);
        self.f(since);
        match e.goal() {
            Some((pose, w)) => {
                self.pose(&pose);
                self.f(w);
            }
            None => self.u64(0),
        }
        match e.grasp_choice() {
            Some(g) => {
                self.pose(&g.in_handle);
                self.f(g.tilt_rad);
                self.f(g.flip);
                self.u64(g.reachable as u64);
                g.q_standoff.iter().flatten().for_each(|v| self.f(*v));
                self.f(g.standoff_m);
            }
            None => self.u64(0),
        }
    }
}

fn phase_code(p: Phase) -> (u64, f64) {
    match p {
        Phase::Approach { since_s } => (1, since_s),
        Phase::Insert { since_s } => (2, since_s),
        Phase::Close { since_s } => (3, since_s),
        Phase::Move => (4, 0.0),
        Phase::Release { since_s } => (5, since_s),
        Phase::Retreat => (6, 0.0),
        Phase::Done => (7, 0.0),
    }
}

pub(super) fn ready_tcp() -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(0.3, 0.0, 0.5),
        UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0),
    )
}

/// The arm state at `t`: the joints at the ready configuration (the reach check's seed), the
/// TCP where the sim put it.
pub(super) fn robot(t: f64, width: f64, tcp: Isometry3<f64>) -> RobotState {
    RobotState {
        joints: JointObs {
            stamp_s: t,
            q: twinloop_robot::panda::READY,
            qd: [0.0; 7],
            gripper_width_m: width,
        },
        tcp,
    }
}

/// Halfway along the straight line in to the grasp the expert picks from the ready pose.
fn on_the_line(e: &Expert, sim: &Sim, task: ExpertTask) -> Isometry3<f64> {
    let part = sim.observation(task, 0.0);
    let g = e.choose_grasp(&robot(0.0, 0.08, ready_tcp()), &part, sim.q);
    let grasp = part.handle.pose * g.in_handle;
    grasp * Translation3::new(0.0, 0.0, -0.5 * g.standoff_m)
}

/// (digest, steps run, final phase).
fn run(case: &Case) -> (u64, usize, String) {
    let mut sim = Sim::new(
        case.task,
        case.q_start,
        case.block
            .unwrap_or(if case.task.revolute() { 1.6 } else { 0.4 }),
    )
    .shifted(case.shift);
    let mut e = Expert::new(case.cfg.clone());
    let mut h = Fnv(0xcbf2_9ce4_8422_2325);
    let mut tcp = if case.start_on_line {
        on_the_line(&e, &sim, case.task)
    } else {
        ready_tcp()
    };
    let mut width = 0.08;
    let mut unheld_until = 0;
    let mut k = 0;
    while k < case.steps {
        let t = match k {
            40 if case.disturb => k as f64 / 30.0 + 0.5, // the clock jumps: dt is clamped
            41 if case.disturb => k as f64 / 30.0 - 0.2, // and goes back
            _ => k as f64 / 30.0,
        };
        if let Some((_, dq)) = case.kick.filter(|(at, _)| *at == k) {
            sim.q = (sim.q + dq).clamp(0.0, sim.upper());
            unheld_until = k + 30;
        }
        let mut part = sim.observation(case.task, t);
        if case.disturb && k == 20 {
            part.joint.position = f64::NAN;
        }
        if case.disturb && k == 120 {
            e.reset();
            h.u64(0xeeee);
        }
        match e.step(&robot(t, width, tcp), &part, t) {
            Ok((target, w)) => {
                h.pose(&target);
                h.f(w);
                let grasped = width < 0.01 && w < 0.01;
                tcp = if case.tracking >= 1.0 {
                    target
                } else {
                    lerp(&tcp, &target, case.tracking)
                };
                width = w;
                if grasped && k >= unheld_until {
                    sim.follow(&tcp);
                }
            }
            Err(err) => h.str(&err.to_string()),
        }
        h.expert(&e);
        k += 1;
        if e.phase() == Phase::Done {
            break;
        }
    }
    (h.0, k, format!("{:?}", e.phase()))
}

fn cases() -> Vec<(&'static str, Case)> {
    use ExpertTask::*;
    let reach = |task| Case {
        cfg: ExpertConfig::default(),
        ..Case::new(task)
    };
    let mut out = vec![];
    for (name, task) in [
        ("open_drawer", OpenDrawer),
        ("close_drawer", CloseDrawer),
        ("open_door", OpenDoor),
        ("close_door", CloseDoor),
    ] {
        out.push((name, Case::new(task)));
        out.push((
            name,
            Case {
                tracking: 0.35,
                ..Case::new(task)
            },
        ));
        out.push((name, reach(task)));
    }
    out.extend([
        (
            "stall_short_of_target",
            Case {
                block: Some(0.1),
                ..Case::new(OpenDrawer)
            },
        ),
        (
            "stall_past_target",
            Case {
                block: Some(0.21),
                ..Case::new(OpenDrawer)
            },
        ),
        (
            "door_stall_past_target",
            Case {
                block: Some(0.55),
                ..Case::new(OpenDoor)
            },
        ),
        (
            "slip_kick",
            Case {
                kick: Some((140, 0.12)),
                ..Case::new(OpenDrawer)
            },
        ),
        (
            "door_slip_kick",
            Case {
                kick: Some((125, 0.4)),
                ..Case::new(OpenDoor)
            },
        ),
        (
            "start_on_line",
            Case {
                start_on_line: true,
                ..Case::new(OpenDrawer)
            },
        ),
        (
            "disturbed",
            Case {
                disturb: true,
                ..Case::new(OpenDoor)
            },
        ),
        (
            "friction_door_preferred_fingers",
            Case {
                cfg: ExpertConfig {
                    plan_reach: false,
                    door_hand_turn_ratio: 0.5,
                    prefer_fingers_along: Some([0.0, 1.0, 0.0]),
                    ..ExpertConfig::default()
                },
                ..Case::new(OpenDoor)
            },
        ),
        (
            "reach_preferred_fingers",
            Case {
                cfg: ExpertConfig {
                    prefer_fingers_along: Some([0.0, 0.0, -1.0]),
                    ..ExpertConfig::default()
                },
                ..Case::new(OpenDrawer)
            },
        ),
        (
            "reach_lagging_door",
            Case {
                tracking: 0.35,
                ..reach(CloseDoor)
            },
        ),
        (
            "reach_nothing_reachable",
            Case {
                shift: Vector3::new(0.6, 0.0, 0.0),
                ..reach(OpenDrawer)
            },
        ),
        (
            "slip_kick_gives_up",
            Case {
                cfg: ExpertConfig {
                    plan_reach: false,
                    max_regrasps: 0,
                    ..ExpertConfig::default()
                },
                kick: Some((140, 0.12)),
                ..Case::new(OpenDrawer)
            },
        ),
        (
            "timeouts",
            Case {
                cfg: ExpertConfig {
                    plan_reach: false,
                    phase_timeout_s: 0.5,
                    ..ExpertConfig::default()
                },
                tracking: 0.1,
                ..Case::new(OpenDrawer)
            },
        ),
    ]);
    out
}

/// (digest, steps, final phase) per case, in the order of [`cases`].
const EXPECTED: &[(u64, usize, &str)] = &[
    (0x388928206b3f6333, 228, "Done"), // open_drawer
    (0xd99056e842c6d5c2, 232, "Done"), // open_drawer
    (0x8d7e1e70db5e4e9c, 216, "Done"), // open_drawer
    (0x8eac972c982083f6, 228, "Done"), // close_drawer
    (0x40c09029aa518f41, 233, "Done"), // close_drawer
    (0x5cf4bdf3b32f01fa, 216, "Done"), // close_drawer
    (0x636892bd6d038c25, 201, "Done"), // open_door
    (0x52531831dc2959e2, 206, "Done"), // open_door
    (0x5b4ce0e522f12a9e, 240, "Done"), // open_door
    (0x2a97a308877d7eca, 202, "Done"), // close_door
    (0x9674bf9cb902a4a8, 208, "Done"), // close_door
    (0x16f199b5f885ae23, 221, "Done"), // close_door
    (0x5d58b9220bd8ee54, 384, "Done"), // stall_short_of_target
    (0x4933429f6bc291f9, 260, "Done"), // stall_past_target
    (0x536710aa417058a4, 236, "Done"), // door_stall_past_target
    (0x3eb575079a0a4bca, 236, "Done"), // slip_kick
    (0xe4daeb91b39179d2, 215, "Done"), // door_slip_kick
    (0xd12ed2870361e4ca, 159, "Done"), // start_on_line
    (0xd3da1cbf05c3de48, 241, "Done"), // disturbed
    (0xda229001f9482b79, 240, "Done"), // friction_door_preferred_fingers
    (0x0b762900d8f1f646, 216, "Done"), // reach_preferred_fingers
    (0xf403412b2172cd5a, 225, "Done"), // reach_lagging_door
    (0x877908455c18f405, 260, "Done"), // reach_nothing_reachable
    (0x929331ccacbb9ee3, 184, "Done"), // slip_kick_gives_up
    (0xbe5b6518822a4aca, 151, "Done"), // timeouts
];

#[test]
fn expert_output_is_bit_identical_to_the_pinned_runs() {
    let got: Vec<(u64, usize, String)> = cases().iter().map(|(_, c)| run(c)).collect();
    let table: String = got
        .iter()
        .zip(cases())
        .map(|((d, n, p), (name, _))| format!("    ({d:#018x}, {n}, {p:?}), // {name}\n"))
        .collect();
    let expected: Vec<(u64, usize, String)> = EXPECTED
        .iter()
        .map(|(d, n, p)| (*d, *n, p.to_string()))
        .collect();
    assert_eq!(got, expected, "runs now give:\n{table}");
    // The explanation of the refused grasps is part of the output too: a door whose first
    // tilts are out of reach and a drawer too far away for any.
    let robot = robot(0.0, 0.08, ready_tcp());
    let e = Expert::new(ExpertConfig::default());
    let mut h = Fnv(0xcbf2_9ce4_8422_2325);
    let mut counts = vec![];
    for (task, shift) in [
        (ExpertTask::OpenDoor, Vector3::zeros()),
        (ExpertTask::OpenDrawer, Vector3::new(0.6, 0.0, 0.0)),
    ] {
        let part = Sim::new(task, 0.0, 0.4)
            .shifted(shift)
            .observation(task, 0.0);
        let (g, notes) = e.explain_grasp(&robot, &part, 0.0);
        h.pose(&g.in_handle);
        h.f(g.tilt_rad);
        h.u64(g.reachable as u64);
        notes.iter().for_each(|n| h.str(n));
        counts.push(notes.len());
    }
    assert_eq!(
        (h.0, counts.as_slice()),
        EXPLAIN,
        "explain_grasp now gives ({:#018x}, &{counts:?})",
        h.0
    );
}

const EXPLAIN: (u64, &[usize]) = (0xa82731cde0ca9010, &[9, 14]);
