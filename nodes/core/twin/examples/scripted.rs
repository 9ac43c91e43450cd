//! Scripted grasp-and-move episodes: `cargo run --release -p twinloop-twin --example scripted -- [SPLIT] [INDEX] [TASK] [MOTION]`
use twinloop_twin::{objects::Split, script, world::*};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let split = Split::parse(a.first().map(|s| s.as_str()).unwrap_or("train"))?;
    let index: usize = a.get(1).map(|s| s.parse()).transpose()?.unwrap_or(0);
    let task = Task::parse(a.get(2).map(|s| s.as_str()).unwrap_or("open_drawer"))?;
    let motion: f64 = a
        .get(3)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(task.target_motion() + 0.03);
    let assist = std::env::var("ASSIST").map(|v| v == "1").unwrap_or(false);
    let mut w = World::with_default_robot(WorldConfig {
        grasp_assist: assist,
        ..WorldConfig::default()
    })?;
    let info = w.reset(EpisodeSpec {
        split,
        object_index: index,
        seed: 1,
        task,
    })?;
    println!(
        "{} {:?} indicator {:?}",
        info.object_id, task, info.point_indicator_m
    );
    let plan = script::plan_grasp_and_move(&w, motion)?;
    let t0 = std::time::Instant::now();
    let end = plan.last().map(|p| p.t_s).unwrap_or(0.0) + 0.5;
    let mut t = 0.0;
    while t < end {
        if let Some((q, g)) = script::sample(&plan, t) {
            w.set_arm_command(&q, &[])?;
            w.set_gripper(g)?;
        }
        let r = w.step(0.01);
        if let Some(b) = r.blow_up {
            println!("blow-up: {b}");
            break;
        }
        t += 0.01;
        if (t * 100.0).round() as i64 % 50 == 0 {
            let tcp = w
                .tcp_pose()
                .map(|p| p.translation.vector)
                .unwrap_or_default();
            println!(
                "t={t:.1} tcp=({:.3},{:.3},{:.3}) width={:.4} grasp={} status={:?}",
                tcp.x,
                tcp.y,
                tcp.z,
                w.gripper_width(),
                w.grasp_active(),
                w.task_status().map(|s| (s.progress, s.success))
            );
            println!(
                "   contacts {:?} obj {:?}",
                w.active_contacts(),
                w.object_joint_state().position
            );
            let q = w.robot_joint_state().position;
            let c = script::sample(&plan, t).map(|x| x.0).unwrap_or_default();
            println!(
                "   q   {:?}\n   cmd {:?}",
                q.iter().map(|x| format!("{x:.3}")).collect::<Vec<_>>(),
                c.iter().map(|x| format!("{x:.3}")).collect::<Vec<_>>()
            );
        }
    }
    let wall = t0.elapsed().as_secs_f64();
    println!(
        "final {:?}; {:.1} s simulated in {:.2} s wall (RTF {:.1})",
        w.task_status(),
        t,
        wall,
        t / wall
    );
    Ok(())
}
