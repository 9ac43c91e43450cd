//! Which episodes to run: the split's objects that have the task's part, in a seeded order,
//! each with its own placement seed.

use super::core::EpisodePlan;
use std::path::Path;
use twinloop_twin::objects::{load_object, split_len};
use twinloop_twin::{Split, Task};

pub fn task_name(task: Task) -> &'static str {
    match task {
        Task::OpenDrawer => "open_drawer",
        Task::CloseDrawer => "close_drawer",
        Task::OpenDoor => "open_door",
        _ => "close_door",
    }
}

/// The unit of the task's progress: the part's joint travel.
pub fn progress_unit(task: Task) -> &'static str {
    if task.part_kind() == twinloop_twin::PartKind::Door {
        "rad"
    } else {
        "m"
    }
}

pub fn parse_task(s: &str) -> Result<Task, String> {
    Task::parse(s).map_err(|e| e.to_string())
}

// Parsers of the arguments `demo` and `eval` share (clap `value_parser`s).

pub fn parse_split(s: &str) -> Result<Split, String> {
    Split::parse(s).map_err(|e| e.to_string())
}

/// `--episodes`: at least 1.
pub fn parse_episodes(s: &str) -> Result<usize, String> {
    match s.parse() {
        Ok(n) if n >= 1 => Ok(n),
        _ => Err(format!("must be a whole number >= 1, got {s:?}")),
    }
}

/// `--episode-timeout-s`: seconds, > 0.
pub fn parse_timeout_s(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(t) if t.is_finite() && t > 0.0 => Ok(t),
        _ => Err(format!("must be a number of seconds > 0, got {s:?}")),
    }
}

/// `--camera-hz`: in [0, 120].
pub fn parse_camera_hz(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(hz) if hz.is_finite() && (0.0..=120.0).contains(&hz) => Ok(hz),
        _ => Err(format!("must be in [0, 120] Hz, got {s:?}")),
    }
}

/// A permutation of `0..n` from `seed` (Fisher-Yates on SplitMix64): the same seed gives the
/// same episode list on every machine.
fn shuffled(n: usize, seed: u64) -> Vec<usize> {
    let mut state = seed ^ 0x9E37_79B9_7F4A_7C15;
    let mut next = || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    };
    let mut v: Vec<usize> = (0..n).collect();
    for i in (1..n).rev() {
        let j = (next() % (i as u64 + 1)) as usize;
        v.swap(i, j);
    }
    v
}

/// `count` episodes of `task` on `split`: objects with the task's part, shuffled by `seed`
/// and cycled; episode `i` gets placement seed `seed + i`.
pub fn plan_episodes(
    assets: &Path,
    split: Split,
    task: Task,
    count: usize,
    seed: u64,
) -> Result<Vec<EpisodePlan>, String> {
    let n = split_len(assets, split);
    let mut usable = Vec::new();
    for index in 0..n {
        let obj = load_object(assets, split, index).map_err(|e| e.to_string())?;
        if obj.annotation.first_part(task.part_kind()).is_some() {
            let family = serde_yaml::to_string(&obj.annotation.family)
                .map(|s| s.trim().to_string())
                .unwrap_or_default();
            usable.push((index, obj.annotation.id.clone(), family));
        }
    }
    if usable.is_empty() {
        return Err(format!(
            "no object in {} ({} objects under {}) has a {:?} for {}",
            split.name(),
            n,
            assets.display(),
            task.part_kind(),
            task_name(task)
        ));
    }
    let order = shuffled(usable.len(), seed);
    Ok((0..count)
        .filter_map(|i| {
            let (index, id, family) = order
                .get(i % order.len())
                .and_then(|&k| usable.get(k))?
                .clone();
            Some(EpisodePlan {
                split: split.name().to_string(),
                object_index: index,
                seed: seed.wrapping_add(i as u64),
                task: task_name(task).to_string(),
                object_id: id,
                family,
            })
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use twinloop_twin::objects::PartKind;

    #[test]
    fn plans_only_objects_with_the_part_deterministically() {
        let assets = twinloop_twin::objects::default_assets_dir();
        let a = plan_episodes(&assets, Split::HeldoutInter, Task::OpenDrawer, 30, 3).unwrap();
        let b = plan_episodes(&assets, Split::HeldoutInter, Task::OpenDrawer, 30, 3).unwrap();
        assert_eq!(a, b);
        assert_eq!(a.len(), 30);
        for p in &a {
            let obj = load_object(&assets, Split::HeldoutInter, p.object_index).unwrap();
            assert!(obj.annotation.first_part(PartKind::Drawer).is_some());
            assert_eq!(p.object_id, obj.annotation.id);
            assert!(!p.family.is_empty());
        }
        assert_eq!(a[1].seed, 4);
        let c = plan_episodes(&assets, Split::HeldoutInter, Task::OpenDrawer, 30, 4).unwrap();
        assert_ne!(a, c);
        let p = shuffled(10, 1);
        let mut s = p.clone();
        s.sort();
        assert_eq!(s, (0..10).collect::<Vec<_>>());
    }
}
