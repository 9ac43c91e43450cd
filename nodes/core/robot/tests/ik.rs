#![allow(clippy::needless_range_loop)]
//! IK behaviour: FK -> IK round trips, limits, determinism, typed failures, the DLS step.
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use twinloop_robot::panda::{self, DOF, READY};
use twinloop_robot::{pose_error, IkError, IkSolver};

fn solver() -> IkSolver<DOF> {
    panda::default_solver().unwrap()
}

fn random_q(s: &IkSolver<DOF>, rng: &mut ChaCha8Rng) -> [f64; DOF] {
    std::array::from_fn(|i| rng.random_range(s.lower()[i]..=s.upper()[i]))
}

#[test]
fn round_trip_random_reachable_poses() {
    let s = solver();
    let cfg = s.config().clone();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let n = 2000;
    let mut ok = 0;
    for k in 0..n {
        let q = random_q(&s, &mut rng);
        let target = s.arm().fk(&q);
        let seed = if k % 2 == 0 {
            READY
        } else {
            q.map(|v| v + 0.1)
        };
        if let Ok(sol) = s.solve(&target, &seed, k) {
            ok += 1;
            let e = pose_error(&s.arm().fk(&sol.q), &target);
            assert!(e.fixed_rows::<3>(0).norm() < cfg.pos_tol_m);
            assert!(e.fixed_rows::<3>(3).norm() < cfg.rot_tol_rad);
            for i in 0..DOF {
                assert!(sol.q[i] >= s.lower()[i] && sol.q[i] <= s.upper()[i]);
            }
        }
    }
    assert!(ok as f64 >= 0.999 * n as f64, "success {ok}/{n}");
}

#[test]
fn nearby_seed_gives_nearby_solution_and_is_deterministic() {
    let s = solver();
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    let mut worst: f64 = 0.0;
    for k in 0..200 {
        let q = random_q(&s, &mut rng);
        let seed: [f64; DOF] = std::array::from_fn(|i| {
            (q[i] + rng.random_range(-0.05..0.05)).clamp(s.lower()[i], s.upper()[i])
        });
        let target = s.arm().fk(&q);
        let a = s.solve(&target, &seed, k).unwrap();
        let b = s.solve(&target, &seed, k).unwrap();
        assert_eq!(a, b, "same inputs, same answer");
        let d_sol: f64 =
            a.q.iter()
                .zip(&seed)
                .map(|(x, y)| (x - y).powi(2))
                .sum::<f64>()
                .sqrt();
        let d_true: f64 = q
            .iter()
            .zip(&seed)
            .map(|(x, y)| (x - y).powi(2))
            .sum::<f64>()
            .sqrt();
        // The generating configuration is one solution; ours is at least about as close.
        assert!(
            d_sol <= d_true + 1e-3,
            "solution {d_sol} rad from seed, generator {d_true}"
        );
        // And locally the closest: (seed - q) has (almost) no component along the self-motion
        // direction (the Jacobian's null space), unless a joint sits on a limit.
        let (_, jac) = s.arm().fk_jacobian(&a.q);
        let on_limit =
            (0..DOF).any(|i| a.q[i] <= s.lower()[i] + 1e-9 || a.q[i] >= s.upper()[i] - 1e-9);
        let jd = nalgebra::DMatrix::from_fn(6, DOF, |r, c| jac[(r, c)]);
        let u = jd.transpose().svd(true, false).u.unwrap(); // row-space basis, 7x6
        let d = nalgebra::DVector::from_fn(DOF, |i, _| seed[i] - a.q[i]);
        let null_part = (&d - &u * (u.transpose() * &d)).norm();
        if !on_limit {
            worst = worst.max(null_part);
        }
    }
    eprintln!("worst null-space distance to the seed: {worst:.2e} rad");
    assert!(worst < 2.5e-3, "null-space distance to seed {worst}");
}

#[test]
fn typed_failures() {
    let s = solver();
    let far = Isometry3::from_parts(Translation3::new(2.0, 0.0, 0.5), UnitQuaternion::identity());
    assert!(matches!(
        s.solve(&far, &READY, 0),
        Err(IkError::Unreachable { .. })
    ));
    let nan = Isometry3::from_parts(
        Translation3::new(f64::NAN, 0.0, 0.5),
        UnitQuaternion::identity(),
    );
    assert!(matches!(
        s.solve(&nan, &READY, 0),
        Err(IkError::InvalidInput(_))
    ));
    let target = s.arm().fk(&READY);
    let mut bad = READY;
    bad[3] = f64::INFINITY;
    assert!(matches!(
        s.solve(&target, &bad, 0),
        Err(IkError::InvalidInput(_))
    ));
    // Inside the reach sphere, but 0.77 m straight above the shoulder with the gripper pointing
    // down needs the wrist ~1 m up: more than the upper arm and forearm can give.
    let inside = Isometry3::from_parts(
        Translation3::new(0.0, 0.0, 1.1),
        UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI),
    );
    match s.solve(&inside, &READY, 0) {
        Err(IkError::Timeout { .. } | IkError::JointLimits { .. }) => {}
        other => panic!("expected a failure, got {other:?}"),
    }
    // A rejecting acceptance check (collision) is reported as such.
    let r = s.solve_checked(&target, &READY, 0, &|_| false);
    assert_eq!(r, Err(IkError::Collision));
}

#[test]
fn dls_step_moves_toward_target() {
    let s = solver();
    let mut rng = ChaCha8Rng::seed_from_u64(13);
    for _ in 0..200 {
        let q = random_q(&s, &mut rng);
        let target = s.arm().fk(&q);
        let start: [f64; DOF] = std::array::from_fn(|i| {
            (q[i] + rng.random_range(-0.05..0.05)).clamp(s.lower()[i], s.upper()[i])
        });
        let e0 = pose_error(&s.arm().fk(&start), &target).norm();
        let next = s.dls_step(&target, &start, 0.05).unwrap();
        let e1 = pose_error(&s.arm().fk(&next), &target).norm();
        assert!(e1 < e0, "{e1} >= {e0}");
        for i in 0..DOF {
            assert!(next[i] >= s.lower()[i] && next[i] <= s.upper()[i]);
        }
    }
    assert!(s
        .dls_step(&s.arm().fk(&READY), &[f64::NAN; DOF], 0.05)
        .is_err());
}

#[test]
fn solver_is_shareable_across_threads() {
    fn assert_sync<T: Send + Sync>() {}
    assert_sync::<IkSolver<DOF>>();
}
