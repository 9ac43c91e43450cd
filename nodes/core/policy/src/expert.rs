//! The scripted part-canonicalised expert (PartManip's state-based teacher, as a script rather
//! than a PPO policy). It reads the privileged part state (GAPart boxes of the handle and the
//! drawer/door, the joint axis and position), expresses the grasp in the handle's canonical
//! frame, and runs approach -> insert -> close -> move along the joint -> release -> retreat.
//! Output: the same TCP target + gripper width as a learned policy.
//!
//! Handle box convention (GAPart canonical frame as the twin annotates it): x = outward normal
//! of the front, y = the handle's long axis, z = x × y; untilted, the hand approaches along -x
//! with the fingers closing along z. A bar or lip can be pinched from any angle about its long
//! axis, so the grasp may tilt about y; before each approach the expert picks the first tilt
//! (and finger direction) for which the Panda's IK reaches the stand-off, the straight insert
//! and the whole motion along the joint without a branch change, and approaches that stand-off
//! in joint space (a Cartesian line from the ready pose crosses wrist singularities).

use crate::obs::RobotState;
use crate::PolicyError;
use nalgebra::{
    Isometry3, Matrix3, Point3, Rotation3, Translation3, Unit, UnitQuaternion, Vector3,
};
use serde::{Deserialize, Serialize};
use std::sync::Arc;
use twinloop_robot::{CollisionConfig, CollisionModel, IkConfig, IkSolver};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ExpertTask {
    OpenDrawer,
    CloseDrawer,
    OpenDoor,
    CloseDoor,
}

impl ExpertTask {
    pub fn opens(self) -> bool {
        matches!(self, ExpertTask::OpenDrawer | ExpertTask::OpenDoor)
    }
    pub fn revolute(self) -> bool {
        matches!(self, ExpertTask::OpenDoor | ExpertTask::CloseDoor)
    }
}

/// An oriented GAPart box: pose of its canonical frame in `panda_link0` and its edge lengths.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PartBox {
    pub pose: Isometry3<f64>,
    pub size_m: Vector3<f64>,
}

/// The target part's joint in `panda_link0`: positive motion opens.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PartJoint {
    pub revolute: bool,
    pub axis: Unit<Vector3<f64>>,
    pub origin_m: Point3<f64>,
    /// Current position (m or rad).
    pub position: f64,
    pub lower: f64,
    pub upper: f64,
}

/// Privileged state the expert reads (from the twin: annotations + object joint state).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PartObservation {
    pub stamp_s: f64,
    pub task: ExpertTask,
    /// Required motion in the task direction (PartManip: 0.2 m or 0.53 rad).
    pub target_motion: f64,
    pub handle: PartBox,
    pub part: PartBox,
    pub joint: PartJoint,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ExpertConfig {
    /// Pre-grasp distance in front of the handle (along the approach), metres: the insert
    /// slows down from here.
    pub pregrasp_m: f64,
    /// The approach (in joint space when the reach check is on) ends this far out, then the
    /// hand goes straight in.
    pub standoff_m: f64,
    /// TCP depth behind the handle centre at the grasp (along -x), metres.
    pub grasp_depth_m: f64,
    pub approach_speed_m_s: f64,
    pub insert_speed_m_s: f64,
    pub turn_speed_rad_s: f64,
    /// Fastest joint in the joint-space approach, rad/s.
    pub joint_speed_rad_s: f64,
    /// Pre-grasp reached within this distance / angle.
    pub reach_tol_m: f64,
    pub reach_tol_rad: f64,
    /// Approach or insert taking longer than this goes on to the next phase (the arm may stop
    /// short of a target it cannot quite reach).
    pub phase_timeout_s: f64,
    pub close_s: f64,
    /// How far ahead of the part's current position the target leads while moving it.
    pub lead_m: f64,
    pub lead_rad: f64,
    /// Speed of the moving target along the joint (m/s for drawers, rad/s for doors).
    pub move_speed_m_s: f64,
    pub move_speed_rad_s: f64,
    /// The part held at the end for this long before releasing (so it does not coast back).
    pub settle_s: f64,
    /// Motion beyond the task's target before releasing (m for drawers, rad for doors).
    pub overshoot_m: f64,
    pub overshoot_rad: f64,
    /// While a door turns, the hand turns by this fraction of the door angle: 1 keeps the
    /// grasp rigid (the twin's grasp assist holds the handle), less lets the handle pivot
    /// between the fingers (a friction grasp).
    pub door_hand_turn_ratio: f64,
    /// TCP farther than this from the grasp point while moving: the grasp slipped, re-grasp.
    pub slip_m: f64,
    /// The part not moving for this long while moving it: done if past the target, else
    /// re-grasp.
    pub stall_s: f64,
    pub max_regrasps: u32,
    pub release_s: f64,
    pub retreat_m: f64,
    pub open_width_m: f64,
    /// Hand tilts about the handle's long axis (rad) the grasp may use, in order of
    /// preference; a bar or lip can be pinched from any of them. The first one whose whole
    /// path (approach, grasp, motion) the arm can reach is used.
    pub tilt_candidates_rad: Vec<f64>,
    /// Check candidate grasps with the Panda's IK (joint limits, self-collision) before the
    /// approach; off: tilt 0, the finger direction nearer the current hand.
    pub plan_reach: bool,
    /// Prefer the finger direction (TCP y) that points along this base-frame vector, and take
    /// the other only when it is out of reach. None: the one with less joint travel. The two
    /// directions are the same grasp for the symmetric hand, but a student that regresses the
    /// rotation needs one of them, chosen by what it sees rather than by the arm's history.
    pub prefer_fingers_along: Option<[f64; 3]>,
}

impl Default for ExpertConfig {
    fn default() -> Self {
        ExpertConfig {
            pregrasp_m: 0.10,
            standoff_m: 0.16,
            grasp_depth_m: 0.0,
            approach_speed_m_s: 0.25,
            insert_speed_m_s: 0.08,
            turn_speed_rad_s: 1.2,
            joint_speed_rad_s: 0.8,
            reach_tol_m: 0.01,
            reach_tol_rad: 0.08,
            phase_timeout_s: 4.0,
            close_s: 0.6,
            lead_m: 0.03,
            lead_rad: 0.12,
            move_speed_m_s: 0.12,
            move_speed_rad_s: 0.4,
            settle_s: 0.3,
            overshoot_m: 0.03,
            overshoot_rad: 0.05,
            door_hand_turn_ratio: 1.0,
            slip_m: 0.05,
            stall_s: 1.5,
            max_regrasps: 2,
            release_s: 0.4,
            retreat_m: 0.08,
            open_width_m: 0.08,
            tilt_candidates_rad: vec![0.0, 0.3, -0.3, 0.6, -0.6, 0.9, -0.9],
            plan_reach: true,
            prefer_fingers_along: None,
        }
    }
}

impl ExpertConfig {
    pub fn validate(&self) -> Result<(), PolicyError> {
        let vals = [
            self.pregrasp_m,
            self.standoff_m,
            self.approach_speed_m_s,
            self.insert_speed_m_s,
            self.turn_speed_rad_s,
            self.joint_speed_rad_s,
            self.reach_tol_m,
            self.reach_tol_rad,
            self.phase_timeout_s,
            self.close_s,
            self.lead_m,
            self.lead_rad,
            self.move_speed_m_s,
            self.move_speed_rad_s,
            self.settle_s,
            self.slip_m,
            self.stall_s,
            self.release_s,
            self.open_width_m,
        ];
        if !vals.iter().all(|v| v.is_finite() && *v > 0.0) {
            return Err(PolicyError::Manifest(
                "expert: distances, speeds, tolerances and times must be finite and > 0".into(),
            ));
        }
        let nonneg = [
            self.grasp_depth_m,
            self.overshoot_m,
            self.overshoot_rad,
            self.retreat_m,
            self.door_hand_turn_ratio,
        ];
        if self.tilt_candidates_rad.is_empty()
            || !self
                .tilt_candidates_rad
                .iter()
                .all(|t| t.is_finite() && t.abs() < 1.5)
        {
            return Err(PolicyError::Manifest(
                "expert: tilt_candidates_rad must hold 1 or more finite angles within (-1.5, 1.5) rad"
                    .into(),
            ));
        }
        if !nonneg.iter().all(|v| v.is_finite() && *v >= 0.0) || self.door_hand_turn_ratio > 1.0 {
            return Err(PolicyError::Manifest(
                "expert: grasp_depth_m, overshoot_*, retreat_m must be >= 0, door_hand_turn_ratio in [0, 1]"
                    .into(),
            ));
        }
        Ok(())
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Phase {
    Approach { since_s: f64 },
    Insert { since_s: f64 },
    Close { since_s: f64 },
    Move,
    Release { since_s: f64 },
    Retreat,
    Done,
}

/// The grasp chosen for an episode: the TCP pose in the handle's canonical frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GraspChoice {
    pub in_handle: Isometry3<f64>,
    pub tilt_rad: f64,
    /// +1: TCP y along the handle box z, -1: against it.
    pub flip: f64,
    /// The reach check found a path for it (false: nothing passed, the fallback is used).
    pub reachable: bool,
    /// Arm configuration at the stand-off pose the approach goes to (in joint space, so the
    /// arm does not cross a singularity or change branch on the way); None: Cartesian.
    pub q_standoff: Option<[f64; 7]>,
    /// How far out along the approach the stand-off is, metres.
    pub standoff_m: f64,
}

/// Episode memory, cleared by [`Expert::reset`].
#[derive(Debug, Clone, Copy)]
struct Episode {
    q0: f64,
    /// Joint position when the grasp closed (the door angle the hand rotation is relative to).
    q_grasp: f64,
    /// Moving target ("carrot") in the base frame.
    carrot: Isometry3<f64>,
    last_s: f64,
    regrasps: u32,
    retreat_from: Option<Isometry3<f64>>,
    grasp: Option<GraspChoice>,
    /// Where the approach started and how far along it the carrot is (0..1): the carrot
    /// moves along the same interpolated path the reach check solved.
    approach_from: Isometry3<f64>,
    approach_q_from: [f64; 7],
    approach_frac: f64,
    /// Last time the part moved by more than a few mm while moving it: (time, position).
    moved: (f64, f64),
    /// Joint position the Move target is at (advances at the move speed, at most the lead
    /// ahead of the part) and since when the part has been at the end.
    carrot_q: f64,
    at_end_since: Option<f64>,
}

/// The Panda's IK and self-collision model, to check candidate grasps for reach.
struct Reach {
    ik: IkSolver<7>,
    collision: Option<CollisionModel>,
}

impl std::fmt::Debug for Reach {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Reach")
    }
}

impl Reach {
    /// The repository's Panda (the arm the controller commands), with a joint-limit margin a
    /// little wider than the controller's so its own IK has room.
    fn panda() -> Option<Reach> {
        let (model, chain) =
            twinloop_robot::panda::load_chain(twinloop_robot::panda::urdf_path()).ok()?;
        let arm = chain.to_arm::<7>().ok()?;
        let ik = IkSolver::new(
            arm,
            IkConfig {
                max_restarts: 2,
                limit_margin_rad: 0.06,
                ..IkConfig::default()
            },
        )
        .ok()?;
        let collision = CollisionModel::new(
            &model,
            &chain,
            &CollisionConfig::default(),
            &twinloop_robot::panda::READY,
        )
        .ok();
        Some(Reach { ik, collision })
    }

    /// Solves `poses` in order, each seeded with the previous answer. Returns the joint travel,
    /// or None when one is unreachable or the arm would have to jump to another branch.
    /// Distinct collision-free arm configurations reaching `pose`, from seeds around the
    /// current one (as is, wrist rolled either way) and a forward-reaching posture aimed at it.
    fn configurations(&self, pose: &Isometry3<f64>, q_now: &[f64; 7]) -> Vec<[f64; 7]> {
        let p = pose.translation.vector;
        let yaw = p.y.atan2(p.x);
        let half = std::f64::consts::FRAC_PI_2;
        let reach_fwd = [yaw, 0.2, 0.0, -2.0, 0.0, 2.2, std::f64::consts::FRAC_PI_4];
        let mut seeds = vec![*q_now];
        for base in [*q_now, reach_fwd] {
            for roll in [0.0, half, -half] {
                let mut s = base;
                s[6] += roll;
                seeds.push(s);
            }
        }
        let accept = |q: &[f64; 7]| self.collision.as_ref().is_none_or(|c| c.is_free(q));
        let mut out: Vec<[f64; 7]> = vec![];
        for (k, seed) in seeds.iter().enumerate() {
            if let Ok(sol) = self.ik.solve_checked(pose, seed, 100 + k as u64, &accept) {
                let distinct = out
                    .iter()
                    .all(|q| (0..7).map(|i| (q[i] - sol.q[i]).abs()).fold(0.0, f64::max) > 0.2);
                if distinct {
                    out.push(sol.q);
                }
            }
        }
        out
    }

    /// The TCP pose at `q`.
    fn fk(&self, q: &[f64; 7]) -> Isometry3<f64> {
        self.ik.arm().fk(q)
    }

    fn path(&self, q0: &[f64; 7], poses: &[Isometry3<f64>]) -> Result<f64, String> {
        let mut q = *q0;
        let mut travel = 0.0;
        for (k, p) in poses.iter().enumerate() {
            let accept = |q: &[f64; 7]| self.collision.as_ref().is_none_or(|c| c.is_free(q));
            let sol = self
                .ik
                .solve_checked(p, &q, k as u64 + 1, &accept)
                .map_err(|e| format!("waypoint {k}: {e}"))?;
            let (joint, jump) = (0..7)
                .map(|i| (i, (sol.q[i] - q[i]).abs()))
                .fold((0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
            if jump > 1.2 {
                return Err(format!(
                    "waypoint {k}: joint {} jumps {jump:.2} rad",
                    joint + 1
                ));
            }
            travel += jump;
            q = sol.q;
        }
        Ok(travel)
    }
}

#[derive(Debug, Clone)]
pub struct Expert {
    cfg: ExpertConfig,
    phase: Phase,
    ep: Option<Episode>,
    goal: Option<(Isometry3<f64>, f64)>,
    reach: Option<Arc<Reach>>,
}

/// TCP pose in the handle frame for a tilt about the handle's long axis (y) and a finger
/// direction: untilted, TCP z = -x_h (approach against the outward normal), TCP y = flip z_h.
fn grasp_in_handle(tilt: f64, flip: f64, depth_m: f64) -> Isometry3<f64> {
    let z = -Vector3::x();
    let y = Vector3::z() * flip;
    let r0 = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
        Matrix3::from_columns(&[y.cross(&z), y, z]),
    ));
    let r = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), tilt) * r0;
    Isometry3::from_parts(Translation3::new(-depth_m, 0.0, 0.0), r)
}

/// The rigid motion of the part when its joint moves by `dq` (from its current position).
fn joint_motion(joint: &PartJoint, dq: f64) -> Isometry3<f64> {
    if joint.revolute {
        let r = UnitQuaternion::from_axis_angle(&joint.axis, dq);
        let o = joint.origin_m.coords;
        Isometry3::from_parts(Translation3::from(o - r * o), r)
    } else {
        Isometry3::from_parts(
            Translation3::from(joint.axis.into_inner() * dq),
            UnitQuaternion::identity(),
        )
    }
}

/// Moves `from` toward `to` by at most `max_m` and `max_rad`.
fn step_toward(
    from: &Isometry3<f64>,
    to: &Isometry3<f64>,
    max_m: f64,
    max_rad: f64,
) -> Isometry3<f64> {
    let d = to.translation.vector - from.translation.vector;
    let p = if d.norm() > max_m {
        from.translation.vector + d * (max_m / d.norm())
    } else {
        to.translation.vector
    };
    let angle = from.rotation.angle_to(&to.rotation);
    let r = if angle > max_rad {
        from.rotation
            .try_slerp(&to.rotation, max_rad / angle, 1e-9)
            .unwrap_or(to.rotation)
    } else {
        to.rotation
    };
    Isometry3::from_parts(Translation3::from(p), r)
}

/// The pose a fraction `f` of the way from `a` to `b`.
fn lerp(a: &Isometry3<f64>, b: &Isometry3<f64>, f: f64) -> Isometry3<f64> {
    let p = a.translation.vector.lerp(&b.translation.vector, f);
    let r = a
        .rotation
        .try_slerp(&b.rotation, f, 1e-9)
        .unwrap_or(b.rotation);
    Isometry3::from_parts(Translation3::from(p), r)
}

fn dist(a: &Isometry3<f64>, b: &Isometry3<f64>) -> (f64, f64) {
    (
        (a.translation.vector - b.translation.vector).norm(),
        a.rotation.angle_to(&b.rotation),
    )
}

impl Expert {
    pub fn new(cfg: ExpertConfig) -> Expert {
        let reach = if cfg.plan_reach {
            Reach::panda().map(Arc::new)
        } else {
            None
        };
        Expert {
            cfg,
            phase: Phase::Approach { since_s: f64::NAN },
            ep: None,
            goal: None,
            reach,
        }
    }

    pub fn reset(&mut self) {
        self.phase = Phase::Approach { since_s: f64::NAN };
        self.ep = None;
        self.goal = None;
    }

    /// The end pose and gripper width of the phase the expert is in after its last step (the
    /// stand-off, the grasp, the end of the joint motion, ...), which the carrot moves toward.
    /// Students learn it as a waypoint: it does not depend on where the TCP is on the way.
    pub fn goal(&self) -> Option<(Isometry3<f64>, f64)> {
        self.goal
    }

    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The grasp chosen for the current approach (None before the first step).
    pub fn grasp_choice(&self) -> Option<GraspChoice> {
        self.ep.and_then(|e| e.grasp)
    }

    /// Signed progress in the task direction since the episode's first step.
    fn progress(&self, part: &PartObservation, q0: f64) -> f64 {
        let q = part.joint.position;
        if part.task.opens() {
            q - q0
        } else {
            q0 - q
        }
    }

    /// Joint motion still to go in the task direction (signed, from the current position):
    /// to the target plus overshoot, within the joint's range.
    fn remaining_motion(&self, part: &PartObservation, q0: f64) -> f64 {
        let c = &self.cfg;
        let goal = part.target_motion
            + if part.joint.revolute {
                c.overshoot_rad
            } else {
                c.overshoot_m
            };
        let left = (goal - self.progress(part, q0)).max(0.0);
        if part.task.opens() {
            left.min(part.joint.upper - part.joint.position)
        } else {
            -left.min(part.joint.position - part.joint.lower)
        }
    }

    /// The TCP target grasping the handle after the part moved by `dq` from where it is now;
    /// for doors the hand turns by `door_hand_turn_ratio` of the door's turn since the grasp.
    fn grasp_at(
        &self,
        part: &PartObservation,
        g: &GraspChoice,
        dq: f64,
        q_grasp: f64,
    ) -> Isometry3<f64> {
        let pose = joint_motion(&part.joint, dq) * part.handle.pose * g.in_handle;
        if !part.joint.revolute {
            return pose;
        }
        let turned = part.joint.position + dq - q_grasp;
        let back = UnitQuaternion::from_axis_angle(
            &part.joint.axis,
            -(1.0 - self.cfg.door_hand_turn_ratio) * turned,
        );
        Isometry3::from_parts(pose.translation, back * pose.rotation)
    }

    fn pregrasp(grasp: &Isometry3<f64>, m: f64) -> Isometry3<f64> {
        grasp * Translation3::new(0.0, 0.0, -m)
    }

    /// Picks the grasp: the first tilt (in the configured order) for which the arm reaches
    /// the approach, the grasp and the whole motion along the joint without changing branch;
    /// of its two finger directions the one with less joint travel.
    /// The grasp the expert would choose now for an episode that started at joint position
    /// `q0` (diagnostics; `step` calls it at each approach).
    pub fn choose_grasp(&self, robot: &RobotState, part: &PartObservation, q0: f64) -> GraspChoice {
        self.choose_grasp_noted(robot, part, q0, &mut None)
    }

    /// [`Self::choose_grasp`], and why each candidate tried was refused.
    pub fn explain_grasp(
        &self,
        robot: &RobotState,
        part: &PartObservation,
        q0: f64,
    ) -> (GraspChoice, Vec<String>) {
        let mut notes = Some(vec![]);
        let g = self.choose_grasp_noted(robot, part, q0, &mut notes);
        (g, notes.unwrap_or_default())
    }

    fn choose_grasp_noted(
        &self,
        robot: &RobotState,
        part: &PartObservation,
        q0: f64,
        notes: &mut Option<Vec<String>>,
    ) -> GraspChoice {
        let c = &self.cfg;
        // The finger direction to try first at a tilt (+1 or -1), if there is a preference.
        let preferred = |tilt: f64| {
            c.prefer_fingers_along.map(|u| {
                let r = (part.handle.pose * grasp_in_handle(tilt, 1.0, c.grasp_depth_m)).rotation;
                if (r * Vector3::y()).dot(&Vector3::from(u)) >= 0.0 {
                    1.0
                } else {
                    -1.0
                }
            })
        };
        let nearest = |tilt: f64| {
            let a = grasp_in_handle(tilt, 1.0, c.grasp_depth_m);
            let b = grasp_in_handle(tilt, -1.0, c.grasp_depth_m);
            let ra = (part.handle.pose * a).rotation;
            let rb = (part.handle.pose * b).rotation;
            if let Some(f) = preferred(tilt) {
                return if f > 0.0 { (a, 1.0) } else { (b, -1.0) };
            }
            if ra.angle_to(&robot.tcp.rotation) <= rb.angle_to(&robot.tcp.rotation) {
                (a, 1.0)
            } else {
                (b, -1.0)
            }
        };
        let fallback = {
            let tilt = c.tilt_candidates_rad.first().copied().unwrap_or(0.0);
            let (in_handle, flip) = nearest(tilt);
            GraspChoice {
                in_handle,
                tilt_rad: tilt,
                flip,
                reachable: false,
                q_standoff: None,
                standoff_m: c.standoff_m,
            }
        };
        let Some(reach) = &self.reach else {
            return fallback;
        };
        let remaining = self.remaining_motion(part, q0);
        let q_now = robot.joints.q;
        for &tilt in &c.tilt_candidates_rad {
            let mut best: Option<(f64, GraspChoice)> = None;
            let first = preferred(tilt);
            for flip in [first.unwrap_or(1.0), -first.unwrap_or(1.0)] {
                if first.is_some() && best.is_some() {
                    break; // the preferred direction is reachable
                }
                let in_handle = grasp_in_handle(tilt, flip, c.grasp_depth_m);
                let mut g = GraspChoice {
                    in_handle,
                    tilt_rad: tilt,
                    flip,
                    reachable: true,
                    q_standoff: None,
                    standoff_m: c.standoff_m,
                };
                let grasp = self.grasp_at(part, &g, 0.0, part.joint.position);
                let mut why = String::from("no arm configuration at the stand-off");
                // Nearer stand-offs when the far one is out of reach (a low handle close to
                // the base).
                for standoff_m in [c.standoff_m, c.pregrasp_m, 0.5 * c.pregrasp_m] {
                    let standoff = Self::pregrasp(&grasp, standoff_m);
                    // From the stand-off on, a straight line in and the motion along the joint.
                    let mut poses: Vec<Isometry3<f64>> = (1..=4)
                        .map(|k| lerp(&standoff, &grasp, k as f64 / 4.0))
                        .collect();
                    for k in 1..=5 {
                        let dq = remaining * k as f64 / 5.0;
                        poses.push(self.grasp_at(part, &g, dq, part.joint.position));
                    }
                    let mut found = false;
                    for q_s in reach.configurations(&standoff, &q_now) {
                        match reach.path(&q_s, &poses) {
                            Ok(travel) => {
                                found = true;
                                let to = (0..7)
                                    .map(|i| (q_s[i] - q_now[i]).abs())
                                    .fold(0.0, f64::max);
                                let cost = to + travel;
                                if best.as_ref().is_none_or(|(t, _)| cost < *t) {
                                    g.q_standoff = Some(q_s);
                                    g.standoff_m = standoff_m;
                                    best = Some((cost, g));
                                }
                            }
                            Err(w) => why = w,
                        }
                    }
                    if found {
                        break;
                    }
                }
                if best.as_ref().is_none_or(|(_, b)| b.flip != flip) {
                    if let Some(n) = notes {
                        n.push(format!("tilt {tilt:.2} flip {flip}: {why}"));
                    }
                }
            }
            if let Some((_, g)) = best {
                return g;
            }
        }
        fallback
    }

    /// One control step. `now_s` is the observation clock; the expert keeps its own memory
    /// (phase, start position of the part, the chosen grasp, the moving target).
    pub fn step(
        &mut self,
        robot: &RobotState,
        part: &PartObservation,
        now_s: f64,
    ) -> Result<(Isometry3<f64>, f64), PolicyError> {
        let finite = part.joint.position.is_finite()
            && part.joint.origin_m.coords.iter().all(|v| v.is_finite())
            && part.joint.axis.iter().all(|v| v.is_finite())
            && part
                .handle
                .pose
                .translation
                .vector
                .iter()
                .all(|v| v.is_finite())
            && part
                .handle
                .pose
                .rotation
                .coords
                .iter()
                .all(|v| v.is_finite());
        if !finite {
            return Err(PolicyError::BadInput("part state is not finite".into()));
        }
        let tcp = robot.tcp;
        let mut ep = self.ep.unwrap_or(Episode {
            q0: part.joint.position,
            q_grasp: part.joint.position,
            carrot: tcp,
            last_s: now_s,
            regrasps: 0,
            retreat_from: None,
            grasp: None,
            approach_from: tcp,
            approach_q_from: robot.joints.q,
            approach_frac: 0.0,
            moved: (now_s, part.joint.position),
            carrot_q: part.joint.position,
            at_end_since: None,
        });
        let dt = (now_s - ep.last_s).clamp(0.0, 0.1);
        ep.last_s = now_s;
        let c = self.cfg.clone();
        let open = c.open_width_m;
        if let Phase::Approach { since_s } = self.phase {
            if since_s.is_nan() || ep.grasp.is_none() {
                ep.grasp = Some(self.choose_grasp(robot, part, ep.q0));
                self.phase = Phase::Approach { since_s: now_s };
                ep.approach_from = tcp;
                ep.approach_q_from = robot.joints.q;
                ep.approach_frac = 0.0;
            }
        }
        let g = match ep.grasp {
            Some(g) => g,
            None => {
                let g = self.choose_grasp(robot, part, ep.q0);
                ep.grasp = Some(g);
                g
            }
        };
        let q_ref = if matches!(self.phase, Phase::Move | Phase::Release { .. }) {
            ep.q_grasp
        } else {
            part.joint.position
        };
        let grasp = self.grasp_at(part, &g, 0.0, q_ref);
        let (target, width) = match self.phase {
            Phase::Approach { since_s } => {
                let since_s = if since_s.is_nan() { now_s } else { since_s };
                let late = now_s - since_s > c.phase_timeout_s;
                let standoff = Self::pregrasp(&grasp, g.standoff_m);
                let joint_path = g.q_standoff.zip(self.reach.as_ref());
                let (lp, lr) = dist(&ep.approach_from, &standoff);
                let mut total_s = (lp / c.approach_speed_m_s).max(lr / c.turn_speed_rad_s);
                if let Some((q_to, _)) = joint_path {
                    let dq = (0..7)
                        .map(|i| (q_to[i] - ep.approach_q_from[i]).abs())
                        .fold(0.0, f64::max);
                    total_s = total_s.max(dq / c.joint_speed_rad_s);
                }
                ep.approach_frac = if total_s > 1e-9 {
                    (ep.approach_frac + dt / total_s).min(1.0)
                } else {
                    1.0
                };
                ep.carrot = match joint_path {
                    Some((q_to, reach)) => {
                        let f = ep.approach_frac;
                        let q: [f64; 7] = std::array::from_fn(|i| {
                            ep.approach_q_from[i] + f * (q_to[i] - ep.approach_q_from[i])
                        });
                        reach.fk(&q)
                    }
                    None => lerp(&ep.approach_from, &standoff, ep.approach_frac),
                };
                let (dp, dr) = dist(&tcp, &standoff);
                // Already on the way in, between the stand-off and the grasp (a student that
                // went straight for the handle, or a hand placed there): insert from here. The
                // expert's own approach gets there only at the stand-off.
                let on_line = {
                    let (a, b) = (standoff.translation.vector, grasp.translation.vector);
                    let ab = b - a;
                    let f = (tcp.translation.vector - a).dot(&ab) / ab.norm_squared().max(1e-12);
                    // A quarter of the way in at least: near the stand-off the usual check
                    // (tighter, at the end of the approach path) decides.
                    (0.25..=1.0).contains(&f)
                        && (tcp.translation.vector - (a + ab * f)).norm() < 2.0 * c.reach_tol_m
                        && tcp.rotation.angle_to(&grasp.rotation) < 3.0 * c.reach_tol_rad
                };
                if (ep.approach_frac >= 1.0 && dp < c.reach_tol_m && dr < c.reach_tol_rad)
                    || late
                    || on_line
                {
                    self.phase = Phase::Insert { since_s: now_s };
                    if on_line {
                        ep.carrot = tcp;
                    }
                }
                (ep.carrot, open)
            }
            Phase::Insert { since_s } => {
                let late = now_s - since_s > c.phase_timeout_s;
                // Fast to the pre-grasp, slow from there in.
                let speed = if dist(&ep.carrot, &grasp).0 > c.pregrasp_m + 0.005 {
                    c.approach_speed_m_s
                } else {
                    c.insert_speed_m_s
                };
                ep.carrot = step_toward(&ep.carrot, &grasp, speed * dt, c.turn_speed_rad_s * dt);
                let (dp, _) = dist(&tcp, &grasp);
                if dp < 0.5 * c.reach_tol_m || late {
                    self.phase = Phase::Close { since_s: now_s };
                }
                (ep.carrot, open)
            }
            Phase::Close { since_s } => {
                ep.carrot = grasp;
                if now_s - since_s >= c.close_s {
                    ep.q_grasp = part.joint.position;
                    ep.moved = (now_s, part.joint.position);
                    ep.carrot_q = part.joint.position;
                    ep.at_end_since = None;
                    self.phase = Phase::Move;
                }
                (ep.carrot, 0.0)
            }
            Phase::Move => {
                let q = part.joint.position;
                let remaining = self.remaining_motion(part, ep.q0);
                let end_q = q + remaining;
                let slipped = dist(&tcp, &grasp).0 > c.slip_m;
                let (tol, lead, speed) = if part.joint.revolute {
                    (0.01, c.lead_rad, c.move_speed_rad_s)
                } else {
                    (0.004, c.lead_m, c.move_speed_m_s)
                };
                if (q - ep.moved.1).abs() > 0.5 * tol {
                    ep.moved = (now_s, q);
                }
                // Stopped short of the overshoot (a contact before the joint limit) but past
                // the task's target: done; short of the target: re-grasp.
                let stalled = now_s - ep.moved.0 > c.stall_s;
                let past_target = self.progress(part, ep.q0) >= part.target_motion;
                if remaining.abs() < tol {
                    ep.at_end_since.get_or_insert(now_s);
                } else {
                    ep.at_end_since = None;
                }
                // At the end and settled (the part no longer moving), so it stays there.
                let settled = ep.at_end_since.is_some_and(|t| now_s - t >= c.settle_s);
                if settled || (stalled && past_target) {
                    self.phase = Phase::Release { since_s: now_s };
                    (ep.carrot, open)
                } else if slipped || stalled {
                    ep.regrasps += 1;
                    self.phase = if ep.regrasps > c.max_regrasps {
                        Phase::Release { since_s: now_s }
                    } else {
                        ep.grasp = None;
                        Phase::Approach { since_s: f64::NAN }
                    };
                    ep.carrot = tcp;
                    (tcp, open)
                } else {
                    // The target advances at the move speed toward the end, never more than
                    // the lead ahead of the part (so a blocked part does not wind up the arm).
                    let sign = if end_q >= ep.carrot_q { 1.0 } else { -1.0 };
                    let mut cq = ep.carrot_q + sign * speed * dt;
                    cq = if sign > 0.0 {
                        cq.min(end_q).min(q + lead)
                    } else {
                        cq.max(end_q).max(q - lead)
                    };
                    if ep.at_end_since.is_some() {
                        // Hold the part where it is: no pull either way when it is let go.
                        cq = q;
                    }
                    ep.carrot_q = cq;
                    let target = self.grasp_at(part, &g, cq - q, ep.q_grasp);
                    ep.carrot = target;
                    (target, 0.0)
                }
            }
            Phase::Release { since_s } => {
                if now_s - since_s >= c.release_s {
                    self.phase = Phase::Retreat;
                    ep.retreat_from = Some(tcp);
                }
                (ep.carrot, open)
            }
            Phase::Retreat => {
                let from = ep.retreat_from.unwrap_or(tcp);
                let back = from * Translation3::new(0.0, 0.0, -c.retreat_m);
                ep.carrot = step_toward(
                    &ep.carrot,
                    &back,
                    c.insert_speed_m_s * dt,
                    c.turn_speed_rad_s * dt,
                );
                if dist(&ep.carrot, &back).0 < 1e-6 {
                    self.phase = Phase::Done;
                }
                (ep.carrot, open)
            }
            Phase::Done => (ep.carrot, open),
        };
        // Where the phase the expert is now in goes, as opposed to the carrot moving there.
        self.goal = Some(match self.phase {
            Phase::Approach { .. } => (Self::pregrasp(&grasp, g.standoff_m), open),
            Phase::Insert { .. } => (grasp, open),
            Phase::Close { .. } => (grasp, 0.0),
            Phase::Move if ep.at_end_since.is_some() => (target, 0.0),
            Phase::Move => {
                let remaining = self.remaining_motion(part, ep.q0);
                (self.grasp_at(part, &g, remaining, ep.q_grasp), 0.0)
            }
            Phase::Retreat => {
                let from = ep.retreat_from.unwrap_or(tcp);
                (from * Translation3::new(0.0, 0.0, -c.retreat_m), open)
            }
            Phase::Release { .. } | Phase::Done => (ep.carrot, open),
        });
        self.ep = Some(ep);
        Ok((target, width))
    }
}

#[cfg(test)]
mod tests {
    //! Kinematic ground truth: the TCP lands on every target (perfect tracking) and a grasped
    //! part follows the hand along its joint.
    use super::*;
    use crate::obs::{JointObs, RobotState};

    struct Sim {
        revolute: bool,
        axis: Unit<Vector3<f64>>,
        origin: Point3<f64>,
        handle0: Isometry3<f64>,
        q: f64,
    }

    impl Sim {
        fn motion(&self, q: f64) -> Isometry3<f64> {
            if self.revolute {
                let r = UnitQuaternion::from_axis_angle(&self.axis, q);
                Isometry3::from_parts(Translation3::from(self.origin.coords), r)
                    * Translation3::from(-self.origin.coords)
            } else {
                Isometry3::from_parts(
                    Translation3::from(self.axis.into_inner() * q),
                    UnitQuaternion::identity(),
                )
            }
        }
        fn handle(&self) -> Isometry3<f64> {
            self.motion(self.q) * self.handle0
        }
        /// Joint position that puts the handle centre nearest the TCP.
        fn follow(&mut self, tcp: &Isometry3<f64>) {
            let d = tcp.translation.vector - self.origin.coords;
            self.q = if self.revolute {
                let h = self.handle0.translation.vector - self.origin.coords;
                let a = self.axis.into_inner();
                let (hp, dp) = (h - a * a.dot(&h), d - a * a.dot(&d));
                hp.cross(&dp).dot(&a).atan2(hp.dot(&dp))
            } else {
                (tcp.translation.vector - self.handle0.translation.vector).dot(&self.axis)
            }
            .clamp(0.0, if self.revolute { 1.6 } else { 0.4 });
        }
    }

    fn run(task: ExpertTask, q_start: f64) -> (f64, Phase) {
        let revolute = task.revolute();
        // Cabinet front facing the robot (-x); handle long axis vertical for doors.
        let (hx, hy) = (
            -Vector3::x(),
            if revolute { Vector3::z() } else { Vector3::y() },
        );
        let rot = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
            Matrix3::from_columns(&[hx, hy, hx.cross(&hy)]),
        ));
        let handle0 = Isometry3::from_parts(Translation3::new(0.55, -0.1, 0.35), rot);
        let mut sim = Sim {
            revolute,
            axis: if revolute {
                -Vector3::z_axis()
            } else {
                Unit::new_normalize(hx)
            },
            origin: Point3::new(0.6, 0.2, 0.35),
            handle0,
            q: q_start,
        };
        // Perfect tracking: the phase logic alone (the reach check needs a real arm state).
        let mut e = Expert::new(ExpertConfig {
            plan_reach: false,
            ..ExpertConfig::default()
        });
        let mut tcp = Isometry3::from_parts(
            Translation3::new(0.3, 0.0, 0.5),
            UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0),
        );
        let mut width = 0.08;
        for k in 0..600 {
            let t = k as f64 / 30.0;
            let robot = RobotState {
                joints: JointObs {
                    stamp_s: t,
                    q: [0.0; 7],
                    qd: [0.0; 7],
                    gripper_width_m: width,
                },
                tcp,
            };
            let part = PartObservation {
                stamp_s: t,
                task,
                target_motion: if revolute { 0.53 } else { 0.2 },
                handle: PartBox {
                    pose: sim.handle(),
                    size_m: Vector3::new(0.02, 0.1, 0.02),
                },
                part: PartBox {
                    pose: sim.handle(),
                    size_m: Vector3::new(0.02, 0.4, 0.3),
                },
                joint: PartJoint {
                    revolute,
                    axis: sim.axis,
                    origin_m: sim.origin,
                    position: sim.q,
                    lower: 0.0,
                    upper: if revolute { 1.6 } else { 0.4 },
                },
            };
            let (target, w) = e.step(&robot, &part, t).expect("step");
            let grasped = width < 0.01 && w < 0.01;
            tcp = target;
            width = w;
            if grasped {
                sim.follow(&tcp);
            }
            if e.phase() == Phase::Done {
                break;
            }
        }
        (sim.q, e.phase())
    }

    #[test]
    fn finger_preference_picks_the_direction_and_goal_is_the_standoff() {
        // A drawer handle facing the robot, long axis along y: the fingers close along z.
        let (hx, hy) = (-Vector3::x(), Vector3::y());
        let rot = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
            Matrix3::from_columns(&[hx, hy, hx.cross(&hy)]),
        ));
        let pose = Isometry3::from_parts(Translation3::new(0.55, -0.1, 0.35), rot);
        let part = PartObservation {
            stamp_s: 0.0,
            task: ExpertTask::OpenDrawer,
            target_motion: 0.2,
            handle: PartBox {
                pose,
                size_m: Vector3::new(0.02, 0.1, 0.02),
            },
            part: PartBox {
                pose,
                size_m: Vector3::new(0.02, 0.4, 0.3),
            },
            joint: PartJoint {
                revolute: false,
                axis: Unit::new_normalize(hx),
                origin_m: Point3::new(0.6, 0.2, 0.35),
                position: 0.0,
                lower: 0.0,
                upper: 0.4,
            },
        };
        let robot = RobotState {
            joints: JointObs {
                stamp_s: 0.0,
                q: [0.0; 7],
                qd: [0.0; 7],
                gripper_width_m: 0.08,
            },
            tcp: Isometry3::from_parts(
                Translation3::new(0.3, 0.0, 0.5),
                UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0),
            ),
        };
        for u in [[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]] {
            let mut e = Expert::new(ExpertConfig {
                plan_reach: false,
                prefer_fingers_along: Some(u),
                ..ExpertConfig::default()
            });
            let (carrot, _) = e.step(&robot, &part, 0.0).expect("step");
            let g = e.grasp_choice().expect("grasp chosen");
            let fingers = (pose * g.in_handle).rotation * Vector3::y();
            assert!(
                fingers.dot(&Vector3::from(u)) > 0.9,
                "{u:?}: fingers {fingers:?}"
            );
            // The goal is the stand-off in front of the handle, not the carrot near the hand.
            let (goal, width) = e.goal().expect("goal");
            let standoff = pose * g.in_handle * Translation3::new(0.0, 0.0, -g.standoff_m);
            assert!((goal.translation.vector - standoff.translation.vector).norm() < 1e-9);
            assert!((goal.translation.vector - carrot.translation.vector).norm() > 0.05);
            assert_eq!(width, 0.08);
        }
    }

    #[test]
    fn opens_and_closes_drawers_and_doors_kinematically() {
        let (q, p) = run(ExpertTask::OpenDrawer, 0.0);
        assert!(q >= 0.2 && p == Phase::Done, "open drawer: {q} {p:?}");
        let (q, p) = run(ExpertTask::CloseDrawer, 0.25);
        assert!(q <= 0.05 && p == Phase::Done, "close drawer: {q} {p:?}");
        let (q, p) = run(ExpertTask::OpenDoor, 0.0);
        assert!(q >= 0.53 && p == Phase::Done, "open door: {q} {p:?}");
        let (q, p) = run(ExpertTask::CloseDoor, 0.58);
        assert!(q <= 0.05 && p == Phase::Done, "close door: {q} {p:?}");
    }
}
