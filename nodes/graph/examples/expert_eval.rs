//! Closed-loop success of the scripted expert in the twin core (twin World -> PolicyRunner ->
//! ControllerCore IK + safety -> World), per split, task and object family, with a 95 % Wilson
//! interval and the reason of each failure.
//!
//! `cargo run --release -p twinloop-policy --example expert_eval -- [EPISODES] [TASKS] [SPLITS] [SEED0]`
//! - EPISODES per task and split (default 20); episode `e` runs the `e % n`-th object of the
//!   split that has the task's part, placement seed `SEED0 + e` (default SEED0 = 0);
//! - TASKS, SPLITS: comma-separated (default all);
//! - `THREADS=k` runs episodes on k threads (results do not depend on it).
//!
//! Trace one episode: `... --example expert_eval -- trace SPLIT OBJECT_INDEX TASK SEED [EVERY]`.

use twinloop_graph::core_loop as common;

use common::EpisodeResult;
use std::collections::BTreeMap;
use twinloop_common::stats::wilson;
use twinloop_policy::PolicyRunner;
use twinloop_twin::objects::{load_object, OBJECTS_PER_SPLIT};
use twinloop_twin::{EpisodeSpec, Split, Task};

const DURATION_S: f64 = 14.0;

fn parse_list<T>(
    arg: Option<&String>,
    all: &[T],
    parse: impl Fn(&str) -> Result<T, String>,
) -> Result<Vec<T>, String>
where
    T: Copy,
{
    match arg {
        Some(s) if s != "all" => s.split(',').map(parse).collect(),
        _ => Ok(all.to_vec()),
    }
}

fn trace(args: &[String]) -> Result<(), String> {
    let get = |i: usize| {
        args.get(i)
            .ok_or("trace SPLIT OBJECT_INDEX TASK SEED [EVERY]")
    };
    let split = Split::parse(get(2)?).map_err(|e| e.to_string())?;
    let object_index = get(3)?.parse().map_err(|_| "bad object index")?;
    let task = Task::parse(get(4)?).map_err(|e| e.to_string())?;
    let seed = get(5)?.parse().map_err(|_| "bad seed")?;
    let every = args.get(6).and_then(|s| s.parse().ok()).unwrap_or(3);
    let mut world = common::new_world().expect("twin world");
    let mut runner = PolicyRunner::load(common::expert_dir()).map_err(|e| e.to_string())?;
    let spec = EpisodeSpec {
        split,
        object_index,
        seed,
        task,
    };
    let r = common::run_episode_with(
        &mut world,
        &mut runner,
        spec,
        DURATION_S,
        common::TraceOpts { every },
    )?
    .ok_or("object has no part for this task")?;
    println!("{r:#?}");
    Ok(())
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    if args.get(1).map(String::as_str) == Some("trace") {
        return trace(&args);
    }
    let n: usize = args
        .get(1)
        .map(|s| s.parse().map_err(|_| "episodes must be a number"))
        .transpose()?
        .unwrap_or(20);
    let tasks = parse_list(args.get(2), &common::TASKS, |t| {
        Task::parse(t).map_err(|e| e.to_string())
    })?;
    let splits = parse_list(args.get(3), &common::SPLITS, |s| {
        Split::parse(s).map_err(|e| e.to_string())
    })?;
    let seed0: u64 = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(0);
    let threads: usize = std::env::var("THREADS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1)
        .max(1);
    let dir = twinloop_twin::objects::default_assets_dir();
    // Every episode up front: (split, task, spec).
    let mut jobs = vec![];
    for &split in &splits {
        for &task in &tasks {
            let objects: Vec<usize> = (0..OBJECTS_PER_SPLIT)
                .filter(|i| {
                    load_object(&dir, split, *i)
                        .is_ok_and(|o| o.annotation.first_part(task.part_kind()).is_some())
                })
                .collect();
            for e in 0..n {
                let Some(&object_index) = objects.get(e % objects.len().max(1)) else {
                    continue;
                };
                jobs.push(EpisodeSpec {
                    split,
                    object_index,
                    seed: seed0 + e as u64,
                    task,
                });
            }
        }
    }
    let wall = std::time::Instant::now();
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results: Vec<(usize, Result<EpisodeResult, String>)> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|_| {
                s.spawn(|| {
                    let mut out = vec![];
                    let mut world = common::new_world().expect("twin world");
                    let mut runner = match PolicyRunner::load(common::expert_dir()) {
                        Ok(r) => r,
                        Err(e) => return vec![(usize::MAX, Err(e.to_string()))],
                    };
                    loop {
                        let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        let Some(spec) = jobs.get(k) else { break };
                        let r =
                            common::run_episode(&mut world, &mut runner, spec.clone(), DURATION_S)
                                .and_then(|r| r.ok_or_else(|| "no part".to_string()));
                        out.push((k, r));
                    }
                    out
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap_or_default())
            .collect()
    });
    let mut by_job: Vec<Option<Result<EpisodeResult, String>>> = vec![None; jobs.len()];
    for (k, r) in results {
        match by_job.get_mut(k) {
            Some(slot) => *slot = Some(r),
            None => return Err(r.err().unwrap_or_default()),
        }
    }
    // (split, task) -> (ok, n); (split, task, family) -> (ok, n); failures per (split, task).
    let mut cell: BTreeMap<(String, String), (usize, usize)> = BTreeMap::new();
    let mut fam: BTreeMap<(String, String, String), (usize, usize)> = BTreeMap::new();
    let mut fails: BTreeMap<(String, String), Vec<String>> = BTreeMap::new();
    for (spec, r) in jobs.iter().zip(&by_job) {
        let key = (spec.split.name().to_string(), format!("{:?}", spec.task));
        let (ok, family, note) = match r {
            Some(Ok(r)) => (
                r.success,
                r.family.clone(),
                format!(
                    "{} seed {}: {} {:?}",
                    r.object_id, spec.seed, r.why, r.holds
                ),
            ),
            Some(Err(e)) => (
                false,
                "?".into(),
                format!("#{} seed {}: error {e}", spec.object_index, spec.seed),
            ),
            None => (false, "?".into(), "not run".into()),
        };
        let c = cell.entry(key.clone()).or_default();
        c.0 += ok as usize;
        c.1 += 1;
        let f = fam
            .entry((key.0.clone(), key.1.clone(), family))
            .or_default();
        f.0 += ok as usize;
        f.1 += 1;
        if !ok {
            fails.entry(key).or_default().push(note);
        }
    }
    println!("split          task          success          95 % interval");
    for ((split, task), (ok, n)) in &cell {
        let (lo, hi) = wilson(*ok, *n, 1.96);
        println!(
            "{split:<14} {task:<13} {ok:>4}/{n:<4} {:5.1} %  [{:5.1}, {:5.1}]",
            100.0 * *ok as f64 / (*n).max(1) as f64,
            100.0 * lo,
            100.0 * hi
        );
        for ((s2, t2, family), (fo, fnn)) in &fam {
            if s2 == split && t2 == task {
                println!("    {family:<16} {fo:>4}/{fnn}");
            }
        }
        for f in fails
            .get(&(split.clone(), task.clone()))
            .into_iter()
            .flatten()
        {
            println!("    fail: {f}");
        }
    }
    eprintln!(
        "{} episodes, wall {:.1} s, {threads} threads",
        jobs.len(),
        wall.elapsed().as_secs_f64()
    );
    Ok(())
}
