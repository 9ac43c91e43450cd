//! The expert closed-loop in the twin core (World physics with the grasp assist, ControllerCore
//! IK + safety filter): one episode per task and split, each asserted. The per-split success
//! figures over many episodes come from `examples/expert_eval.rs`.

use twinloop_graph::core_loop as common;

use twinloop_policy::PolicyRunner;
use twinloop_twin::objects::OBJECTS_PER_SPLIT;
use twinloop_twin::EpisodeSpec;

#[test]
fn expert_solves_each_task_on_each_split() {
    let mut world = common::new_world().expect("twin world");
    let mut runner = PolicyRunner::load(common::expert_dir()).expect("expert package");
    let mut failures = vec![];
    let mut n = 0;
    for split in common::SPLITS {
        for task in common::TASKS {
            // First object of the split that has this task's part.
            for idx in 0..OBJECTS_PER_SPLIT {
                let spec = EpisodeSpec {
                    split,
                    object_index: idx,
                    seed: 11,
                    task,
                };
                match common::run_episode(&mut world, &mut runner, spec, 14.0).expect("episode") {
                    None => continue,
                    Some(r) => {
                        n += 1;
                        println!(
                            "{} {task:?} {}: success {} progress {:.3} ({})",
                            split.name(),
                            r.object_id,
                            r.success,
                            r.progress,
                            r.phase
                        );
                        if !r.success {
                            failures.push(format!(
                                "{} {task:?} {}: {} {:?}",
                                split.name(),
                                r.object_id,
                                r.why,
                                r.holds
                            ));
                        }
                        break;
                    }
                }
            }
        }
    }
    assert_eq!(n, 12, "every split has every task");
    assert!(failures.is_empty(), "failed episodes: {failures:#?}");
}
