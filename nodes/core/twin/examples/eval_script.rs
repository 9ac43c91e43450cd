//! Success rate of the scripted expert over a split:
//! `cargo run --release -p twinloop-twin --example eval_script -- SPLIT TASK [COUNT] [OBJECT_FRONT_X_M]`
use twinloop_twin::objects::{default_assets_dir, load_object, Split};
use twinloop_twin::script::{execute, plan_grasp_and_move};
use twinloop_twin::world::{EpisodeSpec, Task, World, WorldConfig};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let split = Split::parse(a.first().map(|s| s.as_str()).unwrap_or("train"))?;
    let task = Task::parse(a.get(1).map(|s| s.as_str()).unwrap_or("open_drawer"))?;
    let count: usize = a.get(2).map(|s| s.parse()).transpose()?.unwrap_or(24);
    let mut cfg = WorldConfig::default();
    if let Some(x) = a.get(3) {
        cfg.object_front_x_m = x.parse()?;
    }
    let mut w = World::with_default_robot(cfg)?;
    let (mut tried, mut ok) = (0, 0);
    for i in 0..count {
        let obj = load_object(&default_assets_dir(), split, i)?;
        if obj.annotation.first_part(task.part_kind()).is_none() {
            continue;
        }
        tried += 1;
        w.reset(EpisodeSpec {
            split,
            object_index: i,
            seed: i as u64,
            task,
        })?;
        let extra: f64 = std::env::var("EXTRA")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(0.03);
        let outcome = plan_grasp_and_move(&w, task.target_motion() + extra)
            .and_then(|p| execute(&mut w, &p, 100.0));
        match outcome {
            Ok(s) if s.success => ok += 1,
            Ok(s) => println!(
                "{} {:?}: progress {:.3}",
                obj.annotation.id, obj.annotation.family, s.progress
            ),
            Err(e) => println!("{} {:?}: {e}", obj.annotation.id, obj.annotation.family),
        }
    }
    println!("{} {:?}: {ok}/{tried} succeeded", split.name(), task);
    Ok(())
}
