//! Forward kinematics against two independent references: pybullet on the real Panda URDF from
//! PyPI, and the modified-DH table for our own URDF.
mod common;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::PathBuf;
use twinloop_robot::UrdfModel;

/// Rotation angle between two orientations, from the relative quaternion's vector part (acos of
/// its scalar part loses half the digits near zero).
fn angle_between(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>) -> f64 {
    let r = a.inverse() * b;
    2.0 * r.imag().norm().atan2(r.scalar().abs())
}

fn errors(a: &Isometry3<f64>, b: &Isometry3<f64>) -> (f64, f64) {
    let dp = (a.translation.vector - b.translation.vector).norm();
    (dp, angle_between(&a.rotation, &b.rotation))
}

fn assert_close(a: &Isometry3<f64>, b: &Isometry3<f64>, what: &str) {
    let dp = (a.translation.vector - b.translation.vector).norm();
    let dr = angle_between(&a.rotation, &b.rotation);
    assert!(
        dp < 1e-6 && dr < 1e-6,
        "{what}: position error {dp:e} m, rotation error {dr:e} rad"
    );
}

#[test]
fn fk_matches_pybullet_on_pypi_panda() {
    // pybullet's pip build computes in single precision (it reports 0.649 m as
    // 0.6489999890327454): its orientations carry up to ~1.1e-6 rad of float32 noise, so the
    // rotation bound against it is 2e-6 rad; pinocchio (double) is held to 1e-9 below.
    compare_with_peer("pybullet_fk.py", 1e-6, 2e-6);
}

#[test]
fn fk_matches_pinocchio_on_pypi_panda() {
    compare_with_peer("pinocchio_fk.py", 1e-9, 1e-9);
}

fn compare_with_peer(script: &str, tol_m: f64, tol_rad: f64) {
    let urdf = PathBuf::from(common::run_peer("pybullet_fk.py", &["urdf-path"], "").trim());
    let search = vec![urdf.parent().unwrap().to_path_buf()];
    let model = UrdfModel::from_file(&urdf, &search).unwrap();
    // Every mesh the file names resolves against the search path.
    let meshes = model.mesh_paths();
    assert!(!meshes.is_empty());
    for (name, found) in &meshes {
        assert!(found.is_some(), "mesh {name} not resolved");
    }
    let chains = [
        model.chain("panda_link0", "panda_grasptarget").unwrap(),
        model.chain("panda_link0", "panda_leftfinger").unwrap(),
        model.chain("panda_link0", "panda_rightfinger").unwrap(),
    ];
    assert_eq!(chains[0].dof(), 7);
    assert_eq!(chains[1].dof(), 8);
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let names: Vec<String> =
        chains[1..]
            .iter()
            .flat_map(|c| c.joint_names())
            .fold(Vec::new(), |mut v, n| {
                if !v.contains(&n) {
                    v.push(n)
                }
                v
            });
    assert_eq!(names.len(), 9);
    let all_joints: Vec<_> = chains[1]
        .joints
        .iter()
        .chain(chains[2].joints.last())
        .collect();
    let qs: Vec<Vec<f64>> = (0..1000)
        .map(|_| {
            all_joints
                .iter()
                // pybullet computes in single precision: give both sides the same f32-exact q.
                .map(|j| rng.random_range(j.limits.lower..=j.limits.upper) as f32 as f64)
                .collect()
        })
        .collect();
    let req = serde_json::json!({"joints": names, "q": qs});
    let out: serde_json::Value = serde_json::from_str(&common::run_peer(
        script,
        &["fk", urdf.to_str().unwrap()],
        &req.to_string(),
    ))
    .unwrap();
    let links: Vec<String> = serde_json::from_value(out["links"].clone()).unwrap();
    let poses: Vec<Vec<[f64; 7]>> = serde_json::from_value(out["poses"].clone()).unwrap();
    let mut worst = std::collections::BTreeMap::new();
    for (q, row) in qs.iter().zip(&poses) {
        for chain in &chains {
            // Chain joint values in the order of `names` (arm, finger1, finger2).
            let cq: Vec<f64> = chain
                .joint_names()
                .iter()
                .map(|n| q[names.iter().position(|m| m == n).unwrap()])
                .collect();
            let ours = chain.fk_links_vec(&cq).unwrap();
            for (link, pose) in chain.links.iter().zip(&ours).skip(1) {
                let k = links
                    .iter()
                    .position(|l| *l == link.name)
                    .unwrap_or_else(|| panic!("{script} has no link {}", link.name));
                let r = row[k];
                let theirs = Isometry3::from_parts(
                    Translation3::new(r[0], r[1], r[2]),
                    UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
                        r[6], r[3], r[4], r[5],
                    )),
                );
                let (dp, dr) = errors(pose, &theirs);
                let e = worst.entry(link.name.clone()).or_insert((0.0f64, 0.0f64));
                *e = (e.0.max(dp), e.1.max(dr));
            }
            assert_close(
                &chain.fk(&cq).unwrap(),
                ours.last().unwrap(),
                "fk vs fk_links",
            );
        }
    }
    // Every link of the file except the base was compared.
    eprintln!("{script}: worst errors per link (m, rad): {worst:?}");
    let others: Vec<_> = links.iter().filter(|l| !worst.contains_key(*l)).collect();
    assert!(
        others
            .iter()
            .all(|l| *l == "panda_link0" || *l == "universe"),
        "not compared: {others:?}"
    );
    for (link, (dp, dr)) in &worst {
        assert!(
            *dp < tol_m && *dr < tol_rad,
            "{link}: position error {dp:e} m, rotation error {dr:e} rad"
        );
    }
}

/// Modified (Craig) DH transform: RotX(alpha) TransX(a) RotZ(theta) TransZ(d).
fn mdh(a: f64, d: f64, alpha: f64, theta: f64) -> Isometry3<f64> {
    Isometry3::rotation(Vector3::x() * alpha)
        * Isometry3::translation(a, 0.0, 0.0)
        * Isometry3::rotation(Vector3::z() * theta)
        * Isometry3::translation(0.0, 0.0, d)
}

#[test]
fn own_panda_urdf_matches_dh_table() {
    use std::f64::consts::{FRAC_PI_2 as H, FRAC_PI_4};
    let dh = [
        (0.0, 0.333, 0.0),
        (0.0, 0.0, -H),
        (0.0, 0.316, H),
        (0.0825, 0.0, H),
        (-0.0825, 0.384, -H),
        (0.0, 0.0, H),
        (0.088, 0.0, H),
    ];
    let lim = [
        (-2.8973, 2.8973, 2.175, 87.0),
        (-1.7628, 1.7628, 2.175, 87.0),
        (-2.8973, 2.8973, 2.175, 87.0),
        (-3.0718, -0.0698, 2.175, 87.0),
        (-2.8973, 2.8973, 2.61, 12.0),
        (-0.0175, 3.7525, 2.61, 12.0),
        (-2.8973, 2.8973, 2.61, 12.0),
    ];
    let model = UrdfModel::from_file(common::panda_urdf(), &[]).unwrap();
    let chain = model.chain("panda_link0", "panda_hand_tcp").unwrap();
    assert_eq!(chain.dof(), 7);
    for (j, l) in chain.joints.iter().zip(lim) {
        let got = (
            j.limits.lower,
            j.limits.upper,
            j.limits.velocity,
            j.limits.effort,
        );
        assert_eq!(got, l, "{}", j.name);
    }
    let names: Vec<&str> = chain.links.iter().map(|l| l.name.as_str()).collect();
    let mut want: Vec<String> = (0..=8).map(|i| format!("panda_link{i}")).collect();
    want.extend(["panda_hand".into(), "panda_hand_tcp".into()]);
    assert_eq!(names, want);
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for _ in 0..1000 {
        let q: Vec<f64> = lim.iter().map(|l| rng.random_range(l.0..=l.1)).collect();
        let got = chain.fk_links_vec(&q).unwrap();
        let mut t = Isometry3::identity();
        assert_close(&got[0], &t, "panda_link0");
        for i in 0..7 {
            t *= mdh(dh[i].0, dh[i].1, dh[i].2, q[i]);
            assert_close(&got[i + 1], &t, names[i + 1]);
        }
        t *= mdh(0.0, 0.107, 0.0, 0.0);
        assert_close(&got[8], &t, "flange");
        t *= Isometry3::rotation(Vector3::z() * -FRAC_PI_4);
        assert_close(&got[9], &t, "hand");
        t *= Isometry3::translation(0.0, 0.0, 0.1034);
        assert_close(&got[10], &t, "tcp");
    }
    // Fingers: prismatic, 0 .. 0.04 m, 0.0584 m above the hand base.
    let f = model.chain("panda_link0", "panda_leftfinger").unwrap();
    let fj = f.joints.last().unwrap();
    assert_eq!((fj.limits.lower, fj.limits.upper), (0.0, 0.04));
    let q0 = [0.0; 7];
    let hand = chain.fk_links_vec(&q0).unwrap()[9];
    let finger = f.fk(&[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.03]).unwrap();
    let rel = hand.inverse() * finger;
    assert!((rel.translation.vector - Vector3::new(0.0, 0.03, 0.0584)).norm() < 1e-12);
}

#[test]
fn bad_inputs_are_errors_not_panics() {
    let model = UrdfModel::from_file(common::panda_urdf(), &[]).unwrap();
    let chain = model.chain("panda_link0", "panda_hand_tcp").unwrap();
    assert!(chain.fk(&[0.0; 6]).is_err());
    assert!(chain.fk(&[0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0]).is_err());
    assert!(chain.jacobian(&[f64::INFINITY; 7]).is_err());
    assert!(model.chain("panda_link0", "nope").is_err());
    assert!(model.chain("panda_hand", "panda_link0").is_err());
    assert!(UrdfModel::from_str("<robot", &[]).is_err());
    assert!(UrdfModel::from_file("/nonexistent.urdf", &[]).is_err());
}

#[test]
fn jacobian_matches_finite_differences() {
    let model = UrdfModel::from_file(common::panda_urdf(), &[]).unwrap();
    let chain = model.chain("panda_link0", "panda_hand_tcp").unwrap();
    let arm = chain.to_arm::<7>().unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..100 {
        let q: [f64; 7] = std::array::from_fn(|i| {
            let j = &chain.joints[i].limits;
            rng.random_range(j.lower..=j.upper)
        });
        let jd = chain.jacobian(&q).unwrap();
        let (tip, js) = arm.fk_jacobian(&q);
        assert_close(&tip, &chain.fk(&q).unwrap(), "arm fk");
        assert!((jd.clone() - js).norm() < 1e-12);
        for i in 0..7 {
            let h = 1e-7;
            let mut qp = q;
            qp[i] += h;
            let tp = arm.fk(&qp);
            let dv = (tp.translation.vector - tip.translation.vector) / h;
            let dw = (tp.rotation * tip.rotation.inverse()).scaled_axis() / h;
            assert!((dv - jd.fixed_view::<3, 1>(0, i)).norm() < 1e-5);
            assert!((dw - jd.fixed_view::<3, 1>(3, i)).norm() < 1e-5);
        }
    }
}

#[test]
fn fixed_size_arm_matches_chain_for_any_axis_and_prismatic_joints() {
    let urdf = r#"<robot name="t">
      <link name="a"/><link name="b"/><link name="c"/><link name="d"/><link name="e"/>
      <joint name="j1" type="revolute"><parent link="a"/><child link="b"/>
        <origin xyz="0.1 0.2 0.3" rpy="0.3 -0.2 0.1"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
      <joint name="j2" type="continuous"><parent link="b"/><child link="c"/>
        <origin xyz="0 0.4 0" rpy="0 0 0"/><axis xyz="0 1 1"/></joint>
      <joint name="j3" type="prismatic"><parent link="c"/><child link="d"/>
        <origin xyz="0.2 0 0" rpy="1 0 0"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.5" effort="1" velocity="1"/></joint>
      <joint name="j4" type="fixed"><parent link="d"/><child link="e"/><origin xyz="0 0 0.1" rpy="0 1 0"/></joint>
    </robot>"#;
    let model = UrdfModel::from_str(urdf, &[]).unwrap();
    let chain = model.chain("a", "e").unwrap();
    assert_eq!(chain.joints[1].limits.lower, f64::NEG_INFINITY);
    let arm = chain.to_arm::<3>().unwrap();
    assert!(chain.to_arm::<7>().is_err());
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    for _ in 0..200 {
        let q = [
            rng.random_range(-3.0..3.0),
            rng.random_range(-6.0..6.0),
            rng.random_range(0.0..0.5),
        ];
        let (tip, jac) = arm.fk_jacobian(&q);
        assert_close(&tip, &chain.fk(&q).unwrap(), "tip");
        assert_close(&arm.fk(&q), &tip, "fk");
        assert!((chain.jacobian(&q).unwrap() - jac).norm() < 1e-12);
    }
}

#[test]
fn mesh_paths_resolve_relative_file_and_package_forms() {
    let dir = std::env::temp_dir().join(format!("twinloop_mesh_{}", std::process::id()));
    std::fs::create_dir_all(dir.join("pkg/meshes")).unwrap();
    std::fs::create_dir_all(dir.join("robot")).unwrap();
    std::fs::write(dir.join("pkg/meshes/a.stl"), b"solid").unwrap();
    std::fs::write(dir.join("robot/b.stl"), b"solid").unwrap();
    let abs = dir.join("robot/b.stl");
    let urdf = format!(
        r#"<robot name="t"><link name="a">
          <visual><geometry><mesh filename="package://pkg/meshes/a.stl"/></geometry></visual>
          <collision><geometry><mesh filename="b.stl"/></geometry></collision>
          <collision><geometry><mesh filename="file://{}"/></geometry></collision>
          <collision><geometry><mesh filename="package://nope/x.stl"/></geometry></collision>
        </link></robot>"#,
        abs.display()
    );
    let path = dir.join("robot/t.urdf");
    std::fs::write(&path, urdf).unwrap();
    let model = UrdfModel::from_file(&path, std::slice::from_ref(&dir)).unwrap();
    let got: Vec<_> = model.mesh_paths().into_iter().map(|(_, p)| p).collect();
    assert_eq!(
        got,
        vec![
            Some(dir.join("pkg/meshes/a.stl")),
            Some(dir.join("robot/b.stl")),
            Some(abs),
            None
        ]
    );
    // A search-path entry that is the package directory itself also works.
    let m2 = UrdfModel::from_file(&path, &[dir.join("pkg")]).unwrap();
    assert_eq!(
        m2.resolve_mesh("package://pkg/meshes/a.stl"),
        Some(dir.join("pkg/meshes/a.stl"))
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn malformed_urdfs_are_errors() {
    let cyc = r#"<robot name="c"><link name="a"/><link name="b"/><link name="x"/>
      <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
      <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint></robot>"#;
    let m = UrdfModel::from_str(cyc, &[]).unwrap();
    assert!(matches!(
        m.chain("x", "b"),
        Err(twinloop_robot::ModelError::NoPath { .. })
    ));
    let zero_axis = r#"<robot name="z"><link name="a"/><link name="b"/>
      <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 0"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>"#;
    let m = UrdfModel::from_str(zero_axis, &[]).unwrap();
    assert!(matches!(
        m.chain("a", "b"),
        Err(twinloop_robot::ModelError::InvalidJoint { .. })
    ));
    let inverted = zero_axis
        .replace("0 0 0", "0 0 1")
        .replace("lower=\"-1\" upper=\"1\"", "lower=\"1\" upper=\"-1\"");
    let m = UrdfModel::from_str(&inverted, &[]).unwrap();
    assert!(matches!(
        m.chain("a", "b"),
        Err(twinloop_robot::ModelError::InvalidJoint { .. })
    ));
    let floating = zero_axis.replace("revolute", "floating");
    let m = UrdfModel::from_str(&floating, &[]).unwrap();
    assert!(matches!(
        m.chain("a", "b"),
        Err(twinloop_robot::ModelError::UnsupportedJoint { .. })
    ));
    for junk in [
        "",
        "<robot/>",
        "<robot name='x'><joint name='j' type='nope'/></robot>",
        "\u{0}\u{1}",
    ] {
        if let Ok(m) = UrdfModel::from_str(junk, &[]) {
            assert!(m.chain("a", "b").is_err());
        }
    }
}

#[test]
fn python_peer_helper_agrees_on_our_panda() {
    // tests/robot/panda_fk.py is what the DDS suite uses to check commands; it must agree.
    let s = twinloop_robot::panda::default_solver().unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    let qs: Vec<[f64; 7]> = (0..200)
        .map(|_| std::array::from_fn(|i| rng.random_range(s.lower()[i]..=s.upper()[i])))
        .collect();
    let out: serde_json::Value = serde_json::from_str(&common::run_peer(
        "panda_fk.py",
        &["tcp"],
        &serde_json::json!({ "q": qs }).to_string(),
    ))
    .unwrap();
    let poses: Vec<[f64; 7]> = serde_json::from_value(out["poses"].clone()).unwrap();
    for (q, r) in qs.iter().zip(&poses) {
        let theirs = Isometry3::from_parts(
            Translation3::new(r[0], r[1], r[2]),
            UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(r[6], r[3], r[4], r[5])),
        );
        let (dp, dr) = errors(&s.arm().fk(q), &theirs);
        assert!(dp < 1e-9 && dr < 1e-9, "{dp:e} m {dr:e} rad");
    }
    let lower: Vec<f64> = serde_json::from_value(out["limits"]["lower"].clone()).unwrap();
    assert_eq!(lower.as_slice(), s.lower());
}
