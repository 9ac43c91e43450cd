//! Kinematic ground truth: the TCP lands on every target (perfect tracking) and a grasped
//! part follows the hand along its joint.

use super::golden::{ready_tcp, robot, Sim};
use super::*;
use nalgebra::{Translation3, Vector3};

fn run(task: ExpertTask, q_start: f64) -> (f64, Phase) {
    let mut sim = Sim::new(task, q_start, if task.revolute() { 1.6 } else { 0.4 });
    // Perfect tracking: the phase logic alone (the reach check needs a real arm state).
    let mut e = Expert::new(ExpertConfig {
        plan_reach: false,
        ..ExpertConfig::default()
    });
    let mut tcp = ready_tcp();
    let mut width = 0.08;
    for k in 0..600 {
        let t = k as f64 / 30.0;
        let part = sim.observation(task, t);
        let (target, w) = e.step(&robot(t, width, tcp), &part, t).expect("step");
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
    let part = Sim::new(ExpertTask::OpenDrawer, 0.0, 0.4).observation(ExpertTask::OpenDrawer, 0.0);
    let pose = part.handle.pose;
    for u in [[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]] {
        let mut e = Expert::new(ExpertConfig {
            plan_reach: false,
            prefer_fingers_along: Some(u),
            ..ExpertConfig::default()
        });
        let (carrot, _) = e
            .step(&robot(0.0, 0.08, ready_tcp()), &part, 0.0)
            .expect("step");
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
