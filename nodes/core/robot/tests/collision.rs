//! Collision checks on our Panda: allowed pairs, self-collision, the table, waypoints, IK
//! rejection of colliding solutions.
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use twinloop_robot::panda::{self, DOF, READY};
use twinloop_robot::{CollisionConfig, CollisionModel, EnvBox, IkError};

fn table() -> EnvBox {
    // Table top 1 cm below the base plate.
    EnvBox {
        name: "table".into(),
        center_m: [0.5, 0.0, -0.06],
        size_m: [1.6, 1.6, 0.1],
        rpy_rad: [0.0; 3],
    }
}

fn model(boxes: Vec<EnvBox>) -> CollisionModel {
    let (urdf, chain) = panda::load_chain(panda::urdf_path()).unwrap();
    let cfg = CollisionConfig {
        boxes,
        ..Default::default()
    };
    CollisionModel::new(&urdf, &chain, &cfg, &READY).unwrap()
}

#[test]
fn ready_pose_is_free_and_adjacent_pairs_are_allowed() {
    let m = model(vec![table()]);
    assert!(m.skipped_meshes.is_empty());
    let names = m.body_names();
    for l in [
        "panda_link0",
        "panda_link7",
        "panda_hand",
        "panda_leftfinger",
        "panda_rightfinger",
    ] {
        assert!(names.iter().any(|n| n == l), "{l} missing from {names:?}");
    }
    let pairs = m.checked_pairs();
    eprintln!("checked pairs: {pairs:?}");
    let has = |a: &str, b: &str| {
        pairs
            .iter()
            .any(|(x, y)| (x == a && y == b) || (x == b && y == a))
    };
    assert!(!has("panda_link3", "panda_link4"));
    assert!(
        !has("panda_link7", "panda_hand"),
        "flange link has no shape: hand is adjacent to link7"
    );
    assert!(!has("panda_leftfinger", "panda_rightfinger"));
    assert!(has("panda_link1", "panda_link5"));
    assert!(has("panda_hand", "panda_link2"));
    assert_eq!(m.check(&READY).unwrap(), None);
}

#[test]
fn folded_elbow_and_table_collide() {
    let m = model(vec![table()]);
    // Elbow folded fully: the forearm comes down onto the upper arm.
    let folded = [0.0, 0.0, 0.0, -3.0718, 0.0, 1.5, 0.0];
    let c = m.check(&folded).unwrap().expect("folded elbow collides");
    assert!(
        c.a.starts_with("panda_") && c.b.starts_with("panda_"),
        "{c:?}"
    );
    // Shoulder pitched far forward with a straight arm: the hand goes through the table.
    let down = [0.0, 1.7628, 0.0, -0.0698, 0.0, 1.5, 0.0];
    let c = m.check(&down).unwrap().expect("hand below the table");
    assert!(c.a == "table" || c.b == "table", "{c:?}");
    // Without the table the same pose is fine.
    assert_eq!(model(vec![]).check(&down).unwrap(), None);
    // A segment from ready to the table pose hits it on the way; ready -> ready is free.
    let hit = m
        .check_segment(&READY, &down, 0.05)
        .unwrap()
        .expect("segment collides");
    assert!(hit.1.a == "table" || hit.1.b == "table");
    assert_eq!(m.check_segment(&READY, &READY, 0.05).unwrap(), None);
    // Bad input is an error, not a panic.
    assert!(m.check(&[0.0; 3]).is_err());
    assert!(m.check(&[f64::NAN; DOF]).is_err());
    assert!(!m.is_free(&[f64::NAN; DOF]));
}

#[test]
fn random_configurations_collide_sometimes() {
    let m = model(vec![table()]);
    let s = panda::default_solver().unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    let n = 2000;
    let hits = (0..n)
        .filter(|_| {
            let q: Vec<f64> = (0..DOF)
                .map(|i| rng.random_range(s.lower()[i]..=s.upper()[i]))
                .collect();
            !m.is_free(&q)
        })
        .count();
    // Plausible geometry: neither everything nor nothing collides.
    eprintln!("{hits}/{n} random configurations collide");
    assert!(hits > n / 20 && hits < n * 4 / 5, "{hits}/{n} colliding");
}

#[test]
fn ik_rejects_colliding_solutions() {
    let m = model(vec![table()]);
    let s = panda::default_solver().unwrap();
    let accept = |q: &[f64; DOF]| m.is_free(q);
    // A reachable pose the arm can take without collision.
    let free_target = s.arm().fk(&READY);
    let sol = s.solve_checked(&free_target, &READY, 0, &accept).unwrap();
    assert!(m.is_free(&sol.q));
    // A pose inside the table: every solution collides.
    let down = [0.0, 1.7628, 0.0, -0.0698, 0.0, 1.5, 0.0];
    let target = s.arm().fk(&down);
    assert_eq!(
        s.solve_checked(&target, &READY, 0, &accept),
        Err(IkError::Collision)
    );
}
