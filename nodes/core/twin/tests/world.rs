//! In-core behaviour of the twin world: determinism, scripted drawer/door opening from the
//! GAPart annotation, twin-mode mirroring, camera geometry, bad input.

use twinloop_twin::camera::{default_rig, deproject, Intrinsics};
use twinloop_twin::objects::{PartKind, Split};
use twinloop_twin::script::{execute, plan_grasp_and_move, sample};
use twinloop_twin::world::{EpisodeSpec, Mode, Task, World, WorldConfig, READY_POSE};

fn world() -> World {
    World::with_default_robot(WorldConfig::default())
        .expect("robot URDF at assets/panda/panda.urdf")
}

fn spec(split: Split, object_index: usize, task: Task) -> EpisodeSpec {
    EpisodeSpec {
        split,
        object_index,
        seed: 3,
        task,
    }
}

#[test]
fn same_seed_and_commands_give_bit_identical_state() {
    let run = || {
        let mut w = world();
        w.reset(spec(Split::Train, 1, Task::OpenDrawer)).unwrap();
        let plan = plan_grasp_and_move(&w, 0.1).unwrap();
        let mut digests = vec![];
        // 5 s covers the approach, the finger contacts and the start of the pull.
        for k in 0..500 {
            let (q, g) = sample(&plan, k as f64 * 0.01).unwrap();
            w.set_arm_command(&q, &[]).unwrap();
            w.set_gripper(g).unwrap();
            assert!(w.step(0.01).blow_up.is_none());
            if k % 50 == 0 {
                digests.push(w.state_digest());
            }
        }
        (
            digests,
            w.robot_joint_state().position,
            w.object_joint_state().position,
        )
    };
    let a = run();
    let b = run();
    assert_eq!(a, b);
    assert!(a.0.windows(2).any(|d| d[0] != d[1]), "state must evolve");
}

#[test]
fn scripted_grasp_opens_drawer_by_0_2_m() {
    let mut w = world();
    let info = w.reset(spec(Split::Train, 1, Task::OpenDrawer)).unwrap();
    // The point indicator is the handle centre of the target drawer.
    let boxes = w.gapart_boxes();
    let ann = w.annotation().unwrap();
    let handle = ann.handle_of(ann.part(&info.target_part).unwrap()).unwrap();
    let hb = boxes.iter().find(|b| b.name == handle.name).unwrap();
    assert!(
        (hb.frame.pose.translation.vector - nalgebra::Vector3::from(info.point_indicator_m)).norm()
            < 1e-5
    );
    let plan = plan_grasp_and_move(&w, 0.23).unwrap();
    let status = execute(&mut w, &plan, 100.0).unwrap();
    assert!(status.success, "{status:?}");
    assert!(
        w.gripper_width() > 0.005,
        "fingers hold the handle, not closed on air"
    );
    // The drawer box moved with its joint.
    let moved = w
        .gapart_boxes()
        .into_iter()
        .find(|b| b.name == info.target_part)
        .unwrap();
    let before = boxes.iter().find(|b| b.name == info.target_part).unwrap();
    let d = (moved.frame.pose.translation.vector - before.frame.pose.translation.vector).norm();
    assert!(
        (d - status.progress).abs() < 1e-3,
        "box moved {d}, joint {}",
        status.progress
    );
}

#[test]
fn scripted_grasp_opens_and_closes_a_door_by_0_53_rad() {
    for (split, index, task) in [
        (Split::HeldoutIntra, 6, Task::OpenDoor),
        (Split::Train, 3, Task::CloseDoor),
    ] {
        let mut w = world();
        w.reset(spec(split, index, task)).unwrap();
        assert!(w.annotation().unwrap().first_part(PartKind::Door).is_some());
        let plan = plan_grasp_and_move(&w, 0.56).unwrap();
        let status = execute(&mut w, &plan, 100.0).unwrap();
        assert!(status.success, "{split:?} {index} {task:?}: {status:?}");
    }
}

#[test]
fn mirrored_arm_pushes_the_object() {
    // Close-drawer starts with the drawer open; the mirrored (kinematic) arm follows a push
    // trajectory and the dynamic drawer must move with it.
    let mut w = world();
    w.reset(spec(Split::Train, 1, Task::CloseDrawer)).unwrap();
    let q0 = w.object_joint_state().position[0];
    assert!(q0 > 0.2);
    let plan = plan_grasp_and_move(&w, 0.15).unwrap();
    let end = plan.last().unwrap().t_s;
    let mut t = 0.0;
    while t < end {
        let (q, _) = sample(&plan, t).unwrap();
        let mut m = q.to_vec();
        m.extend([0.0, 0.0]);
        w.mirror_joints(&m).unwrap();
        assert!(w.step(0.01).blow_up.is_none());
        t += 0.01;
    }
    assert_eq!(w.mode(), Mode::Twin);
    let (q, _) = sample(&plan, end).unwrap();
    let arm = w.robot_joint_state().position;
    for i in 0..7 {
        assert!((arm[i] - q[i]).abs() < 1e-3, "joint {i} mirrors");
    }
    let status = w.task_status().unwrap();
    assert!(status.progress > 0.1, "drawer pushed closed: {status:?}");
}

#[test]
fn cameras_see_the_scene_where_it_is() {
    let mut w = world();
    let info = w
        .reset(spec(Split::HeldoutIntra, 0, Task::OpenDrawer))
        .unwrap();
    let rig = default_rig(info.point_indicator_m, Intrinsics::realsense(160, 120));
    let frames = w.render_cameras(&rig, 2).unwrap();
    let size = w.annotation().unwrap().body_size_m;
    for (cam, f) in rig.iter().zip(&frames) {
        let pose = cam.pose();
        let mut hits = 0;
        for v in 0..f.height {
            for u in 0..f.width {
                let d = f.depth_mm[(v * f.width + u) as usize];
                let Some(p) = deproject(&cam.intrinsics, u, v, d) else {
                    continue;
                };
                let p = pose * p;
                hits += 1;
                // Everything visible lies on or above the table and within the scene.
                assert!(
                    p.z > -0.003 && p.z < 1.5 && p.x > -0.6 && p.x < 1.6,
                    "{} sees {p:?}",
                    cam.name
                );
            }
        }
        assert!(
            hits > (f.width * f.height) as usize / 2,
            "{} sees the scene",
            cam.name
        );
        // The point indicator is in view and not hidden behind anything far away.
        let c = pose.inverse() * nalgebra::Point3::from(info.point_indicator_m);
        let k = &cam.intrinsics;
        let u = (k.fx * c.x / c.z + k.cx).round() as u32;
        let v = (k.fy * c.y / c.z + k.cy).round() as u32;
        assert!(
            u < f.width && v < f.height,
            "{} frames the target",
            cam.name
        );
        let d = f.depth_mm[(v * f.width + u) as usize] as f64 / 1000.0;
        assert!(
            d > 0.0 && d <= c.z + 0.01 + size[0],
            "{}: depth {d} vs {}",
            cam.name,
            c.z
        );
    }
}

#[test]
fn bad_commands_are_errors_not_panics() {
    let mut w = world();
    assert!(w.set_arm_command(&[0.0; 3], &[]).is_err());
    assert!(w.set_arm_command(&[f64::NAN; 7], &[]).is_err());
    assert!(w.set_gripper(f64::INFINITY).is_err());
    assert!(w.mirror_joints(&[0.0; 5]).is_err());
    assert!(w.reset(spec(Split::Train, 999, Task::OpenDrawer)).is_err());
    // A drawer-only object has no door.
    assert!(w.reset(spec(Split::Train, 0, Task::OpenDoor)).is_err());
    w.reset(spec(Split::Train, 0, Task::OpenDrawer)).unwrap();
    // Out-of-range targets are clamped to the joint limits, then tracked.
    w.set_arm_command(&[10.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], &[])
        .unwrap();
    assert_eq!(w.step(f64::NAN).physics_steps, 0);
    assert_eq!(w.step(0.05).physics_steps, 50);
    assert!(w.robot_joint_state().position.iter().all(|x| x.is_finite()));
    let _ = READY_POSE;
}

#[test]
fn blow_up_is_detected_reported_and_the_episode_reset() {
    // A speed limit far below the arm's motion makes the first fast move count as a
    // blow-up: the guard must report it and restart the episode, never panic.
    let cfg = WorldConfig {
        max_joint_speed: 0.05,
        ..WorldConfig::default()
    };
    let mut w = World::new(
        cfg,
        &std::fs::read_to_string(twinloop_twin::world::default_robot_urdf()).unwrap(),
    )
    .unwrap();
    w.reset(spec(Split::Train, 1, Task::OpenDrawer)).unwrap();
    let plan = plan_grasp_and_move(&w, 0.1).unwrap();
    let mut report = None;
    for k in 0..600 {
        let (q, g) = sample(&plan, k as f64 * 0.01).unwrap();
        w.set_arm_command(&q, &[]).unwrap();
        w.set_gripper(g).unwrap();
        if let Some(b) = w.step(0.01).blow_up {
            report = Some(b);
            break;
        }
    }
    let msg = report.expect("runaway detected");
    assert!(msg.contains("runaway"), "{msg}");
    assert_eq!(w.faults().0, 1);
    assert_eq!(w.time_s(), 0.0, "episode restarted");
    let q = w.robot_joint_state().position;
    for i in 0..7 {
        assert!((q[i] - READY_POSE[i]).abs() < 1e-6);
    }
}

#[test]
fn a_lifted_object_stands_on_a_plinth_and_still_opens() {
    let sp = spec(Split::Train, 1, Task::OpenDrawer);
    let mut floor = world();
    let base = floor.reset(sp.clone()).unwrap();
    let cfg = WorldConfig {
        height_jitter_m: 0.06,
        ..WorldConfig::default()
    };
    let mut w = World::with_default_robot(cfg).unwrap();
    let info = w.reset(sp).unwrap();
    let dz = info.object_pose.translation.z;
    assert!(dz > 1e-3 && dz <= 0.06, "lift {dz}");
    // Only the height is new: x, y and the indicator's offset from the object are unchanged.
    let (a, b) = (base.object_pose.translation, info.object_pose.translation);
    assert_eq!((a.x, a.y), (b.x, b.y));
    for k in 0..3 {
        let lift = if k == 2 { dz } else { 0.0 };
        assert!((info.point_indicator_m[k] - base.point_indicator_m[k] - lift).abs() < 1e-9);
    }
    // The plinth fills the gap from the floor to the object's bottom, and the cameras see it.
    let scene = w.render_scene();
    assert_eq!(scene.len(), floor.render_scene().len() + 1);
    let plinth = scene
        .iter()
        .find(|p| match p.shape {
            twinloop_twin::shapes::Shape::Box { half_m } => {
                (p.pose.translation.z - dz / 2.0).abs() < 1e-9 && (half_m.z - dz / 2.0).abs() < 1e-9
            }
            _ => false,
        })
        .expect("a plinth primitive under the object");
    assert!((plinth.pose.translation.x - b.x).abs() < 1e-9);
    let plan = plan_grasp_and_move(&w, 0.23).unwrap();
    let status = execute(&mut w, &plan, 100.0).unwrap();
    assert!(status.success, "{status:?}");
    // Out-of-range lifts are configuration errors.
    for h in [-0.01, 0.3, f64::NAN] {
        let bad = WorldConfig {
            height_jitter_m: h,
            ..WorldConfig::default()
        };
        assert!(bad.validate().is_err(), "{h}");
    }
}
