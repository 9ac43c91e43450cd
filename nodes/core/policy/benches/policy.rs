//! Criterion: the whole policy step on the PointNet-style fixture (4096 x 6 points + state).

use twinloop_policy::synthetic;

use criterion::{criterion_group, criterion_main, Criterion};
use twinloop_policy::PolicyRunner;

fn step(c: &mut Criterion) {
    let dir = format!(
        "{}/tests/policy/fixtures/pointnet",
        twinloop_common::repo_root().display()
    );
    let Ok(mut runner) = PolicyRunner::load(&dir) else {
        eprintln!("fixture missing: {dir}");
        return;
    };
    let s = synthetic::Synthetic::new(0, 4096);
    let obs = s.observation();
    c.bench_function("policy_step_pointnet_4096", |b| {
        b.iter(|| runner.step(&obs, s.now_s).map(|a| a.gripper_width_m))
    });
}

criterion_group!(benches, step);
criterion_main!(benches);
