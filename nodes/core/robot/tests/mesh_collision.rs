//! Collision meshes on real Panda descriptions from PyPI: example-robot-data's `panda.urdf`
//! (STL collision meshes, COLLADA visuals) and pybullet's (OBJ). Hulls are checked for size and
//! against the files' own vertices; the collision model on them keeps the pair rule of the
//! primitive Panda (adjacent links and the fingers ignored, pairs touching at READY allowed).
mod common;

use nalgebra::Point3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::{Path, PathBuf};
use twinloop_robot::mesh::read_vertices;
use twinloop_robot::panda::{self, DOF, READY};
use twinloop_robot::{
    search_path_from, CollisionConfig, CollisionError, CollisionModel, CollisionShape, ConvexHull,
    EnvBox, GeometryError, UrdfModel,
};

fn mesh_panda() -> UrdfModel {
    let (urdf, share) = common::example_robot_data_panda();
    UrdfModel::from_file(urdf, &[share]).unwrap()
}

fn collision_model(
    model: &UrdfModel,
    cfg: &CollisionConfig,
) -> Result<CollisionModel, CollisionError> {
    let chain = model.chain(panda::BASE_LINK, panda::TCP_LINK).unwrap();
    CollisionModel::new(model, &chain, cfg, &READY)
}

/// The hull of each link that has one, by link name.
fn hulls(model: &UrdfModel) -> Vec<(String, std::sync::Arc<ConvexHull>)> {
    model
        .robot
        .links
        .iter()
        .flat_map(|l| {
            let (shapes, skipped) = model.collision_shapes(l, false).unwrap();
            assert!(skipped.is_empty());
            shapes.into_iter().filter_map(|(_, s)| match s {
                CollisionShape::Hull(h) => Some((l.name.clone(), h)),
                _ => None,
            })
        })
        .collect()
}

fn inside(h: &ConvexHull, p: Point3<f64>, tol: f64) -> bool {
    h.planes()
        .iter()
        .all(|n| n[0] * p.x + n[1] * p.y + n[2] * p.z <= n[3] + tol)
}

fn table() -> EnvBox {
    EnvBox {
        name: "table".into(),
        center_m: [0.5, 0.0, -0.06],
        size_m: [1.6, 1.6, 0.1],
        rpy_rad: [0.0; 3],
    }
}

#[test]
fn every_collision_mesh_of_example_robot_data_panda_loads_as_a_sane_hull() {
    let model = mesh_panda();
    let meshes = model
        .robot
        .links
        .iter()
        .flat_map(|l| &l.collision)
        .filter(|c| matches!(c.geometry, urdf_rs::Geometry::Mesh { .. }))
        .count();
    let hulls = hulls(&model);
    assert_eq!(meshes, 9, "link0..7 and the hand");
    assert_eq!(hulls.len(), meshes);
    for (link, h) in &hulls {
        let (lo, hi) = h.aabb();
        let size = hi - lo;
        eprintln!(
            "{link}: {:.2} l, {} faces, extent {:.3} x {:.3} x {:.3} m",
            h.volume_m3() * 1e3,
            h.planes().len(),
            size.x,
            size.y,
            size.z
        );
        // Metres, not millimetres: each link is a few decimetres and 0.4 to 4 litres.
        assert!(
            size.iter().all(|s| *s > 0.05 && *s < 0.4),
            "{link}: {size:?}"
        );
        assert!(h.volume_m3() > 4e-4 && h.volume_m3() < 4e-3, "{link}");
    }
    // The base: 14 cm tall, standing on its frame's z = 0, about 3 litres.
    let (_, link0) = &hulls[0];
    let (lo, hi) = link0.aabb();
    assert!(lo.z.abs() < 1e-3 && (hi.z - 0.14).abs() < 0.01, "{lo} {hi}");
    assert!((link0.volume_m3() - 3.0e-3).abs() < 0.3e-3);
    // Each hull holds every vertex of its file, and its corners are vertices of the file.
    let (_, share) = common::example_robot_data_panda();
    let dir = share.join("example-robot-data/robots/panda_description/meshes/collision");
    for (name, h) in [("link0", link0), ("link5", &hulls[5].1)] {
        let v = read_vertices(&dir.join(format!("{name}.stl"))).unwrap();
        assert!(v.iter().all(|p| inside(h, Point3::from(*p), 1e-5)));
        assert!(h
            .vertices()
            .all(|c| v.iter().any(|p| (Point3::from(*p) - c).norm() < 1e-6)));
    }
}

#[test]
fn ready_is_free_and_only_adjacent_links_and_the_fingers_are_ignored() {
    let model = mesh_panda();
    let m = collision_model(
        &model,
        &CollisionConfig {
            boxes: vec![table()],
            ..Default::default()
        },
    )
    .unwrap();
    assert!(m.skipped_meshes.is_empty());
    assert_eq!(m.check(&READY).unwrap(), None);
    let names = m.body_names();
    assert_eq!(names.len(), 11, "{names:?}");
    // Ignored: each link with its parent (link7 -> hand through the shapeless link8), and the
    // fingers with the hand and each other. No other pair touches at READY, so every other pair
    // is checked (franka's SRDF also disables pairs its sampling never saw collide, and
    // link5-link7 and hand-link5; their meshes do overlap for joint 6 below 0.07 rad, so
    // those stay checked here).
    let pairs = m.checked_pairs();
    let ignored: Vec<(String, String)> = (0..names.len())
        .flat_map(|i| (i + 1..names.len()).map(move |j| (i, j)))
        .map(|(i, j)| (names[i].clone(), names[j].clone()))
        .filter(|(a, b)| {
            !pairs
                .iter()
                .any(|(x, y)| (x == a && y == b) || (x == b && y == a))
        })
        .collect();
    let mut adjacent: Vec<(String, String)> = (0..7)
        .map(|i| (format!("panda_link{i}"), format!("panda_link{}", i + 1)))
        .collect();
    for (a, b) in [
        ("panda_link7", "panda_hand"),
        ("panda_hand", "panda_leftfinger"),
        ("panda_hand", "panda_rightfinger"),
        ("panda_leftfinger", "panda_rightfinger"),
    ] {
        adjacent.push((a.into(), b.into()));
    }
    let key = |(a, b): &(String, String)| {
        if a < b {
            (a.clone(), b.clone())
        } else {
            (b.clone(), a.clone())
        }
    };
    let mut got: Vec<_> = ignored.iter().map(key).collect();
    let mut want: Vec<_> = adjacent.iter().map(key).collect();
    got.sort();
    want.sort();
    assert_eq!(got, want);
    assert_eq!(pairs.len(), 55 - 11);
    // Why adjacency is ignored: the real meshes of neighbours overlap at every pose (the
    // elbow's hull reaches into the upper arm's), so a check of that pair would always fail.
    let hulls = hulls(&model);
    let chain = model.chain(panda::BASE_LINK, panda::TCP_LINK).unwrap();
    let links = chain.fk_links_vec(&READY).unwrap();
    let pose = |n: &str| links[chain.link_index(n).unwrap()];
    let hull = |n: &str| hulls.iter().find(|(l, _)| l == n).unwrap().1.clone();
    for (a, b) in [
        ("panda_link3", "panda_link4"),
        ("panda_link1", "panda_link2"),
    ] {
        let to_a = pose(a).inverse() * pose(b);
        assert!(
            hull(b)
                .vertices()
                .any(|v| inside(&hull(a), to_a * v, -1e-3)),
            "{a} and {b} overlap"
        );
    }
}

#[test]
fn folding_the_arm_into_itself_or_the_table_collides() {
    let model = mesh_panda();
    let m = collision_model(
        &model,
        &CollisionConfig {
            boxes: vec![table()],
            ..Default::default()
        },
    )
    .unwrap();
    // Elbow folded fully: the hand comes down onto the base.
    let folded = [0.0, 0.0, 0.0, -3.0718, 0.0, 1.5, 0.0];
    let c = m.check(&folded).unwrap().expect("folded arm collides");
    assert!(
        c.a.starts_with("panda_") && c.b.starts_with("panda_"),
        "{c:?}"
    );
    let hit = m
        .check_segment(&READY, &folded, 0.05)
        .unwrap()
        .expect("on the way");
    assert!(hit.1.b.starts_with("panda_"));
    // The wrist bent to joint 6's lower limit puts the flange into the forearm's mesh.
    let mut wrist = READY;
    wrist[5] = -0.0175;
    let c = m.check(&wrist).unwrap().expect("wrist collides");
    assert_eq!((c.a.as_str(), c.b.as_str()), ("panda_link5", "panda_link7"));
    // Shoulder pitched forward with a straight arm: the hand goes through the table.
    let down = [0.0, 1.7628, 0.0, -0.0698, 0.0, 1.5, 0.0];
    let c = m.check(&down).unwrap().expect("hand below the table");
    assert!(c.a == "table" || c.b == "table", "{c:?}");
    assert!(!m.is_free(&[f64::NAN; DOF]));
}

#[test]
fn configurations_near_ready_are_free_and_random_ones_collide_sometimes() {
    let model = mesh_panda();
    let m = collision_model(&model, &CollisionConfig::default()).unwrap();
    let s = panda::default_solver().unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    // Hulls overestimate the links, but not so much that working poses look blocked.
    for _ in 0..500 {
        let q: Vec<f64> = (0..DOF)
            .map(|i| (READY[i] + rng.random_range(-0.4..0.4)).clamp(s.lower()[i], s.upper()[i]))
            .collect();
        assert_eq!(m.check(&q).unwrap(), None, "{q:?}");
    }
    let n = 2000;
    let hits = (0..n)
        .filter(|_| {
            let q: Vec<f64> = (0..DOF)
                .map(|i| rng.random_range(s.lower()[i]..=s.upper()[i]))
                .collect();
            !m.is_free(&q)
        })
        .count();
    eprintln!("{hits}/{n} random configurations collide");
    assert!(hits > n / 50 && hits < n / 2, "{hits}/{n}");
}

/// The example-robot-data URDF with its package URIs as `file://` paths, written to a fresh
/// directory after `edit`.
fn urdf_copy(tag: &str, edit: impl Fn(String) -> String) -> PathBuf {
    let (urdf, share) = common::example_robot_data_panda();
    let text = std::fs::read_to_string(urdf)
        .unwrap()
        .replace("package://", &format!("file://{}/", share.display()));
    let dir = std::env::temp_dir().join(format!("twinloop_mesh_{tag}_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("panda.urdf");
    std::fs::write(&path, edit(text)).unwrap();
    path
}

#[test]
fn an_unloadable_mesh_is_an_error_naming_link_and_file_or_with_the_flag_a_skip() {
    let path = urdf_copy("missing", |t| {
        t.replace("collision/link3.stl", "collision/link3_missing.stl")
    });
    let model = UrdfModel::from_file(&path, &[]).unwrap();
    let e = collision_model(&model, &CollisionConfig::default())
        .err()
        .expect("missing mesh refused")
        .to_string();
    assert!(
        e.contains("link `panda_link3`")
            && e.contains("link3_missing.stl")
            && e.contains("no file"),
        "{e}"
    );
    let m = collision_model(
        &model,
        &CollisionConfig {
            allow_missing_meshes: true,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(m.skipped_meshes.len(), 1);
    assert_eq!(m.skipped_meshes[0].link, "panda_link3");
    assert!(m.skipped_meshes[0].filename.ends_with("link3_missing.stl"));
    assert!(!m.body_names().contains(&"panda_link3".to_string()));
    assert_eq!(m.check(&READY).unwrap(), None);
    std::fs::remove_dir_all(path.parent().unwrap()).ok();

    // An unknown package, a file that is no STL, a flat mesh, an unknown format: each names
    // the link, the file and the reason.
    let dir = std::env::temp_dir().join(format!("twinloop_mesh_bad_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("junk.stl"),
        b"not a mesh at all, and long enough for a header.....................................",
    )
    .unwrap();
    let flat = "solid f\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 1 1 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid f\n";
    std::fs::write(dir.join("flat.stl"), flat).unwrap();
    std::fs::write(dir.join("part.ply"), "ply\n").unwrap();
    for (file, reason) in [
        (
            "package://no_such_pkg/a.stl".to_string(),
            "package `no_such_pkg` not found",
        ),
        (dir.join("junk.stl").display().to_string(), "binary STL of"),
        (
            dir.join("flat.stl").display().to_string(),
            "degenerate hull",
        ),
        (
            dir.join("part.ply").display().to_string(),
            "unsupported mesh format `.ply`",
        ),
    ] {
        let urdf = format!(
            r#"<robot name="t"><link name="base"/><link name="arm">
              <collision><geometry><mesh filename="{file}" scale="0.5 0.5 0.5"/></geometry></collision>
              </link><joint name="j" type="revolute"><parent link="base"/><child link="arm"/>
              <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>"#
        );
        let model = UrdfModel::from_str(&urdf, &[]).unwrap();
        let chain = model.chain("base", "arm").unwrap();
        let e = CollisionModel::new(&model, &chain, &CollisionConfig::default(), &[0.0]).err();
        let Some(CollisionError::Geometry(GeometryError::Mesh(e))) = e else {
            panic!("{file}: {e:?}");
        };
        assert_eq!(
            (e.link.as_str(), e.filename.as_str()),
            ("arm", file.as_str())
        );
        assert!(e.reason.contains(reason), "{file}: {e}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn package_uris_resolve_through_ament_prefixes_and_ros_package_path() {
    let (urdf, share) = common::example_robot_data_panda();
    let prefix = share.parent().unwrap();
    // AMENT_PREFIX_PATH names install prefixes: packages are in PREFIX/share/NAME.
    let path = search_path_from(None, Some(prefix.as_os_str()));
    assert_eq!(path, vec![share.clone()]);
    let model = UrdfModel::from_file(&urdf, &path).unwrap();
    for (name, found) in model.mesh_paths() {
        assert!(found.is_some_and(|p| p.is_file()), "{name}");
    }
    // ROS_PACKAGE_PATH names directories that hold packages (or are one).
    let joined = std::env::join_paths([Path::new("/nonexistent"), &share]).unwrap();
    assert_eq!(
        search_path_from(Some(&joined), None),
        vec![PathBuf::from("/nonexistent"), share.clone()]
    );
    let e = model
        .locate_mesh("package://example-robot-data/robots/none.stl")
        .unwrap_err();
    assert!(e.contains("no file") && e.contains("none.stl"), "{e}");
    assert!(model.locate_mesh("http://example.com/a.stl").is_err());
}

#[test]
fn pybullet_obj_and_collada_meshes_hull_like_the_stl_ones() {
    // The same robot described twice: pybullet's OBJ collision meshes and example-robot-data's
    // STL ones give the same hulls. Its COLLADA visual meshes (parts placed by node matrices)
    // lie within 1 cm of the collision hulls and hull to about the same volume.
    let stl = mesh_panda();
    let stl_hulls = hulls(&stl);
    let urdf = PathBuf::from(common::run_peer("pybullet_fk.py", &["urdf-path"], "").trim());
    let obj = UrdfModel::from_file(&urdf, &[urdf.parent().unwrap().to_path_buf()]).unwrap();
    let obj_hulls = hulls(&obj);
    for (link, h) in &stl_hulls {
        let Some((_, o)) = obj_hulls.iter().find(|(l, _)| l == link) else {
            continue;
        };
        let ratio = o.volume_m3() / h.volume_m3();
        eprintln!("{link}: OBJ/STL hull volume {ratio:.3}");
        assert!((ratio - 1.0).abs() < 0.1, "{link}: {ratio}");
    }
    let (_, share) = common::example_robot_data_panda();
    let dir = share.join("example-robot-data/robots/panda_description/meshes/visual");
    for (link, h) in &stl_hulls {
        let file = link.trim_start_matches("panda_");
        let t = std::time::Instant::now();
        let v = read_vertices(&dir.join(format!("{file}.dae"))).unwrap();
        let visual = ConvexHull::from_points(&v).unwrap();
        let outside = v
            .iter()
            .filter(|p| !inside(h, Point3::from(**p), 0.01))
            .count();
        eprintln!(
            "{link}: {} DAE vertices in {:.0} ms, visual/collision hull volume {:.2}, {outside} outside",
            v.len(),
            t.elapsed().as_secs_f64() * 1e3,
            visual.volume_m3() / h.volume_m3()
        );
        assert!(outside * 1000 < v.len(), "{link}: {outside} of {}", v.len());
        let ratio = visual.volume_m3() / h.volume_m3();
        assert!((ratio - 1.0).abs() < 0.1, "{link}: {ratio}");
    }
}
