//! FK, Jacobian, IK, collision and safety-filter timings on the repository's Panda.
//!   cargo bench -p twinloop-robot --bench kinematics
use criterion::{criterion_group, criterion_main, Criterion};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;
use twinloop_robot::panda::{self, JointDynLimits, DOF, READY};
use twinloop_robot::{CollisionConfig, CollisionModel, SafetyConfig, SafetyLimits, SafetyState};

fn benches(c: &mut Criterion) {
    let (urdf, chain) = panda::load_chain(panda::urdf_path()).unwrap();
    let solver = panda::default_solver().unwrap();
    let arm = solver.arm().clone();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let qs: Vec<[f64; DOF]> = (0..1024)
        .map(|_| std::array::from_fn(|i| rng.random_range(solver.lower()[i]..=solver.upper()[i])))
        .collect();
    let targets: Vec<_> = qs.iter().map(|q| arm.fk(q)).collect();
    let mut k = 0;
    c.bench_function("fk_tcp_fixed", |b| {
        b.iter(|| {
            k = (k + 1) % qs.len();
            black_box(arm.fk(black_box(&qs[k])))
        })
    });
    let mut buf = vec![nalgebra::Isometry3::identity(); chain.links.len()];
    c.bench_function("fk_all_links", |b| {
        b.iter(|| {
            k = (k + 1) % qs.len();
            chain.fk_links(black_box(&qs[k]), &mut buf).unwrap();
            black_box(&buf);
        })
    });
    c.bench_function("fk_jacobian_fixed", |b| {
        b.iter(|| {
            k = (k + 1) % qs.len();
            black_box(arm.fk_jacobian(black_box(&qs[k])))
        })
    });
    c.bench_function("ik_from_nearby_seed", |b| {
        b.iter(|| {
            k = (k + 1) % qs.len();
            let seed = qs[k].map(|v| v + 0.1);
            black_box(solver.solve(&targets[k], &seed, k as u64).ok())
        })
    });
    c.bench_function("ik_from_ready", |b| {
        b.iter(|| {
            k = (k + 1) % qs.len();
            black_box(solver.solve(&targets[k], &READY, k as u64).ok())
        })
    });
    c.bench_function("dls_step", |b| {
        b.iter(|| {
            k = (k + 1) % qs.len();
            black_box(solver.dls_step(&targets[k], &READY, 0.05).ok())
        })
    });
    let coll = CollisionModel::new(&urdf, &chain, &CollisionConfig::default(), &READY).unwrap();
    c.bench_function("self_collision_check", |b| {
        b.iter(|| {
            k = (k + 1) % qs.len();
            black_box(coll.is_free(&qs[k]))
        })
    });
    let dynl = JointDynLimits::from_file(panda::limits_path()).unwrap();
    let lim = SafetyLimits::new(SafetyConfig {
        lower_rad: chain.joints.iter().map(|j| j.limits.lower).collect(),
        upper_rad: chain.joints.iter().map(|j| j.limits.upper).collect(),
        position_margin_rad: 0.02,
        max_vel_rad_s: chain.joints.iter().map(|j| j.limits.velocity).collect(),
        max_acc_rad_s2: dynl.max_acc_rad_s2,
        max_jerk_rad_s3: dynl.max_jerk_rad_s3,
        max_step_rad: 0.1,
    })
    .unwrap();
    let mut state = SafetyState::at_rest(&READY);
    c.bench_function("safety_filter_tracking_100hz", |b| {
        b.iter(|| {
            k = (k + 1) % qs.len();
            // Alternate between far targets so the filter works at its limits.
            let goal = if (k / 200) % 2 == 0 { qs[0] } else { qs[1] };
            let cmd = lim.filter(&state, &goal, 0.01).unwrap();
            state = cmd.state();
            black_box(&state);
        })
    });
}

criterion_group!(kinematics, benches);
criterion_main!(kinematics);
