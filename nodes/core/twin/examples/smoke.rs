use twinloop_twin::{objects::Split, world::*};
fn main() {
    let bw: f64 = std::env::var("BW")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(8.0);
    let mut w = World::with_default_robot(WorldConfig {
        arm_bandwidth_hz: bw,
        ..WorldConfig::default()
    })
    .unwrap();
    let info = w
        .reset(EpisodeSpec {
            split: Split::Train,
            object_index: 0,
            seed: 1,
            task: Task::OpenDrawer,
        })
        .unwrap();
    println!("{info:?}");
    println!("tcp {:?}", w.tcp_pose().map(|p| p.translation.vector));
    let t = std::time::Instant::now();
    for i in 0..10 {
        let r = w.step(0.1);
        let s = w.robot_joint_state();
        println!(
            "{i} {r:?} q={:?} w={:.4}",
            s.position
                .iter()
                .map(|x| format!("{x:.3}"))
                .collect::<Vec<_>>(),
            w.gripper_width()
        );
    }
    println!("1 s sim in {:?}", t.elapsed());
    println!("obj {:?}", w.object_joint_state());
    println!("tcp {:?}", w.tcp_pose().map(|p| p.translation.vector));
}
