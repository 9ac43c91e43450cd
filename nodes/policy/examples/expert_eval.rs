//! Closed-loop success of the scripted expert in the twin core, per split and task.
//!
//! `cargo run --release -p twinloop-policy --example expert_eval -- [EPISODES_PER_TASK] [TASKS]`
//! (TASKS: comma-separated, default all four). Episodes cycle through the split's objects that
//! have the task's part, with seeds 0, 1, 2, ...

#[path = "../tests/common/mod.rs"]
mod common;

use twinloop_policy::PolicyRunner;
use twinloop_twin::objects::OBJECTS_PER_SPLIT;
use twinloop_twin::{EpisodeSpec, Task};

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args
        .get(1)
        .map(|s| s.parse().map_err(|_| "episodes must be a number"))
        .transpose()?
        .unwrap_or(20);
    let tasks: Vec<Task> = match args.get(2) {
        Some(s) => s
            .split(',')
            .map(|t| Task::parse(t).map_err(|e| e.to_string()))
            .collect::<Result<_, _>>()?,
        None => common::TASKS.to_vec(),
    };
    let mut world = common::new_world();
    let mut runner = PolicyRunner::load(common::expert_dir()).map_err(|e| e.to_string())?;
    let wall = std::time::Instant::now();
    for split in common::SPLITS {
        let (mut ok_all, mut n_all) = (0, 0);
        for &task in &tasks {
            let (mut ok, mut done, mut idx, mut seed) = (0, 0, 0usize, 0u64);
            let mut failures = vec![];
            while done < n && idx < OBJECTS_PER_SPLIT * 4 {
                let spec = EpisodeSpec {
                    split,
                    object_index: idx % OBJECTS_PER_SPLIT,
                    seed,
                    task,
                };
                idx += 1;
                match common::run_episode(&mut world, &mut runner, spec, 14.0)? {
                    None => continue,
                    Some(r) => {
                        done += 1;
                        seed += 1;
                        if r.success {
                            ok += 1;
                        } else {
                            failures
                                .push(format!("{} ({:.3}, {})", r.object_id, r.progress, r.phase));
                        }
                    }
                }
            }
            println!(
                "{:<14} {:<13} {ok:>3}/{done:<3} {:5.1} %  failures: {failures:?}",
                split.name(),
                format!("{task:?}"),
                100.0 * ok as f64 / done.max(1) as f64
            );
            ok_all += ok;
            n_all += done;
        }
        println!(
            "{:<14} {:<13} {ok_all:>3}/{n_all:<3} {:5.1} %",
            split.name(),
            "all",
            100.0 * ok_all as f64 / n_all.max(1) as f64
        );
    }
    eprintln!("wall {:.1} s", wall.elapsed().as_secs_f64());
    Ok(())
}
