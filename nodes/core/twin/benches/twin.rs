//! `cargo bench -p twinloop-twin --bench twin`: physics steps with arm + cabinet + grasp
//! contacts, and rendering the three 640x480 RGB-D cameras (1 and 2 threads).
use criterion::{criterion_group, criterion_main, Criterion};
use twinloop_twin::camera::{default_rig, Intrinsics};
use twinloop_twin::objects::Split;
use twinloop_twin::script::{plan_grasp_and_move, sample};
use twinloop_twin::world::{EpisodeSpec, Task, World, WorldConfig};

/// A world mid-pull: fingers squeezing the handle, drawer moving.
fn grasping_world() -> (World, Vec<twinloop_twin::script::Waypoint>, [f64; 3]) {
    let mut w = World::with_default_robot(WorldConfig::default()).expect("robot URDF");
    let info = w
        .reset(EpisodeSpec {
            split: Split::Train,
            object_index: 1,
            seed: 1,
            task: Task::OpenDrawer,
        })
        .expect("reset");
    let plan = plan_grasp_and_move(&w, 0.23).expect("plan");
    let mut t = 0.0;
    while t < 5.0 {
        let (q, g) = sample(&plan, t).expect("plan");
        w.set_arm_command(&q, &[]).expect("cmd");
        w.set_gripper(g).expect("cmd");
        w.step(0.01);
        t += 0.01;
    }
    (w, plan, info.point_indicator_m)
}

fn physics(c: &mut Criterion) {
    let (mut w, plan, _) = grasping_world();
    let mut t = 5.0;
    c.bench_function("physics_10_steps_1khz_grasping", |b| {
        b.iter(|| {
            // Stay in the pull phase: cycle the command time within it.
            if t > 8.0 {
                t = 5.0;
            }
            if let Some((q, g)) = sample(&plan, t) {
                let _ = w.set_arm_command(&q, &[]);
                let _ = w.set_gripper(g);
            }
            t += 0.01;
            w.step(0.01)
        })
    });
}

fn cameras(c: &mut Criterion) {
    let (w, _, target) = grasping_world();
    let rig = default_rig(target, Intrinsics::realsense(640, 480));
    for threads in [1, 2] {
        c.bench_function(
            &format!("render_three_640x480_rgbd_{threads}_threads"),
            |b| b.iter(|| w.render_cameras(&rig, threads)),
        );
    }
}

criterion_group! { name = benches; config = Criterion::default().sample_size(10); targets = physics, cameras }
criterion_main!(benches);
