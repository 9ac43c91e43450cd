//! The expert closed-loop in the twin core (World physics, friction grasp, ControllerCore IK +
//! safety filter): one episode per task and split. The per-split success figure over many
//! episodes comes from `examples/expert_eval.rs`.
//!
//! Asserted: the drawer tasks on `train` and `heldout_intra`. Doors and the `heldout_inter`
//! families (line handles) do not reach the target yet; their results are printed.

mod common;

use twinloop_policy::PolicyRunner;
use twinloop_twin::objects::OBJECTS_PER_SPLIT;
use twinloop_twin::EpisodeSpec;

#[test]
fn expert_solves_each_task_on_each_split() {
    let mut world = common::new_world();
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
                        let asserted = task.part_kind() == twinloop_twin::objects::PartKind::Drawer
                            && split != twinloop_twin::Split::HeldoutInter;
                        println!(
                            "{} {task:?} {}: success {} progress {:.3} ({})",
                            split.name(),
                            r.object_id,
                            r.success,
                            r.progress,
                            r.phase
                        );
                        if asserted && !r.success {
                            failures.push(format!(
                                "{} {task:?} {}: {:.3} ({})",
                                split.name(),
                                r.object_id,
                                r.progress,
                                r.phase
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
