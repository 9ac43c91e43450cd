//! The self-filter's robot: every URDF collision element attached to the arm chain (meshes as
//! their convex hulls, read by twinloop-robot as the collision model reads them), posed by
//! forward kinematics from `/joint_states`.

use nalgebra::Isometry3;
use std::collections::{HashMap, VecDeque};
use twinloop_fusion::{RobotShape, ShapeKind};
use twinloop_robot::{fixed_or_upper_prismatic, Chain, CollisionShape, MeshError, UrdfModel};

pub struct RobotShapes {
    chain: Chain,
    /// (chain link index, link_T_shape, shape)
    parts: Vec<(usize, Isometry3<f64>, ShapeKind)>,
    links: Vec<Isometry3<f64>>,
    q: Vec<f64>,
    /// Mesh elements left out under `allow_missing_meshes`, with why.
    pub skipped_meshes: Vec<MeshError>,
}

fn kind(shape: &CollisionShape) -> ShapeKind {
    match shape {
        CollisionShape::Sphere { radius } => ShapeKind::Sphere { radius_m: *radius },
        // A capsule covers its cylinder (and overhangs the flat ends by the radius, which only
        // makes the filter a little more conservative there).
        CollisionShape::Cylinder { radius, length }
        | CollisionShape::Capsule { radius, length } => ShapeKind::Capsule {
            half_length_m: length / 2.0,
            radius_m: *radius,
        },
        CollisionShape::Box { half_extents } => ShapeKind::Box {
            half_extents_m: *half_extents,
        },
        CollisionShape::Hull(h) => {
            let bounds_m = h.vertices().fold([0.0; 3], |b, p| {
                [0, 1, 2].map(|a| f64::max(b[a], p[a].abs()))
            });
            ShapeKind::Convex {
                planes: h.planes().into(),
                bounds_m,
            }
        }
    }
}

impl RobotShapes {
    /// Collision shapes of every link on `base -> tip` and of the links hanging off it
    /// (fingers, posed at their joints' upper limit: open, the larger volume). A collision mesh
    /// that cannot be loaded is an error; with `allow_missing_meshes` it is left out and listed
    /// in `skipped_meshes`.
    pub fn new(
        model: &UrdfModel,
        base: &str,
        tip: &str,
        allow_missing_meshes: bool,
    ) -> Result<Self, String> {
        let chain = model
            .chain(base, tip)
            .map_err(|e| format!("self-filter chain: {e}"))?;
        let mut parts = Vec::new();
        let mut skipped_meshes = Vec::new();
        for a in model.attach_to_chain(&chain, |j| Ok::<_, String>(fixed_or_upper_prismatic(j)))? {
            let (shapes, skipped) = model
                .collision_shapes(a.link, allow_missing_meshes)
                .map_err(|e| format!("self-filter: {e}"))?;
            skipped_meshes.extend(skipped);
            parts.extend(
                shapes
                    .iter()
                    .map(|(origin, s)| (a.chain_link, a.offset * origin, kind(s))),
            );
        }
        if parts.len() > twinloop_fusion::MAX_SHAPES {
            return Err(format!(
                "{} collision primitives, the self-filter takes at most {}",
                parts.len(),
                twinloop_fusion::MAX_SHAPES
            ));
        }
        let links = vec![Isometry3::identity(); chain.links.len()];
        let q = vec![0.0; chain.dof()];
        Ok(RobotShapes {
            chain,
            parts,
            links,
            q,
            skipped_meshes,
        })
    }

    /// Poses every shape for the joint positions `by_name` (from /joint_states).
    pub fn posed(&mut self, by_name: &HashMap<String, f64>) -> Result<Vec<RobotShape>, String> {
        for (qi, j) in self.q.iter_mut().zip(&self.chain.joints) {
            *qi = *by_name
                .get(&j.name)
                .ok_or_else(|| format!("joint `{}` missing from /joint_states", j.name))?;
        }
        self.chain
            .fk_links(&self.q, &mut self.links)
            .map_err(|e| e.to_string())?;
        Ok(self
            .parts
            .iter()
            .filter_map(|(l, offset, kind)| {
                Some(RobotShape {
                    base_t_shape: self.links.get(*l)? * offset,
                    kind: kind.clone(),
                })
            })
            .collect())
    }
}

/// How much joint-state history the self-filter keeps (behind the newest stamp).
const JOINT_HISTORY_NS: i64 = 2_000_000_000;
const JOINT_HISTORY_MAX: usize = 4096;

/// `/joint_states` by header stamp, merged across messages (arm and fingers may come apart), so
/// a camera set is filtered with the arm where it was at the set's stamp, not where it is when
/// the set happens to be fused: the cloud then depends only on the messages, not on arrival
/// timing (`twinloop replay` reproduces the live node's clouds bit for bit).
#[derive(Default)]
pub struct JointsByStamp {
    current: HashMap<String, f64>,
    /// (stamp, sequence number, merged positions)
    items: VecDeque<(i64, u64, HashMap<String, f64>)>,
    seq: u64,
    posed: Option<u64>,
}

impl JointsByStamp {
    pub fn push(&mut self, stamp_ns: i64, names: &[String], positions: &[f64]) {
        if self.items.back().is_some_and(|(s, _, _)| *s > stamp_ns) {
            self.items.clear(); // time went back: another run
        }
        for (n, p) in names.iter().zip(positions) {
            self.current.insert(n.clone(), *p);
        }
        self.seq += 1;
        self.items
            .push_back((stamp_ns, self.seq, self.current.clone()));
        while self.items.len() > JOINT_HISTORY_MAX
            || self
                .items
                .front()
                .is_some_and(|(s, _, _)| *s < stamp_ns - JOINT_HISTORY_NS)
        {
            self.items.pop_front();
        }
    }

    /// The newest state stamped at or before `stamp_ns`, else the newest (clocks that disagree
    /// fall back to "the latest known").
    fn at(&self, stamp_ns: i64) -> Option<&(i64, u64, HashMap<String, f64>)> {
        self.items
            .iter()
            .rev()
            .find(|(s, _, _)| *s <= stamp_ns)
            .or(self.items.back())
    }

    /// The joint state (sequence number) the shapes were last posed from.
    pub fn posed(&self) -> Option<u64> {
        self.posed
    }

    /// Re-poses `shapes` for a set stamped `stamp_ns` when that picks another joint state than
    /// last time. `Ok(false)`: no joint state yet.
    pub fn pose_at(
        &mut self,
        stamp_ns: i64,
        robot: &mut RobotShapes,
        shapes: &mut Vec<RobotShape>,
    ) -> Result<bool, String> {
        let Some((_, seq, joints)) = self.at(stamp_ns) else {
            return Ok(false);
        };
        if self.posed != Some(*seq) {
            let seq = *seq;
            *shapes = robot.posed(joints)?;
            self.posed = Some(seq);
        }
        Ok(true)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Point3;
    use twinloop_fusion::shape_contains;
    use twinloop_robot::panda;

    fn ready() -> HashMap<String, f64> {
        (1..=7)
            .map(|i| format!("panda_joint{i}"))
            .zip(panda::READY)
            .collect()
    }

    #[test]
    fn shapes_follow_the_arm() {
        let model = UrdfModel::from_file(panda::urdf_path(), &[]).unwrap();
        let mut r = RobotShapes::new(&model, panda::BASE_LINK, panda::TCP_LINK, false).unwrap();
        let shapes = r.posed(&ready()).unwrap();
        let primitives = model
            .robot
            .links
            .iter()
            .flat_map(|l| &l.collision)
            .filter(|c| !matches!(c.geometry, urdf_rs::Geometry::Mesh { .. }))
            .count();
        assert_eq!(shapes.len(), primitives);
        let inside = |p: Point3<f64>, s: &[RobotShape]| s.iter().any(|s| shape_contains(s, 0.0, p));
        // Link origins lie in the robot (but link3's: its simplified primitives start 5 cm
        // below it, as in the URDF); a point a metre above the arm does not.
        let links = r.chain.fk_links_vec(&panda::READY).unwrap();
        for (link, pose) in r.chain.links.iter().zip(&links) {
            if link.name.starts_with("panda_link") && link.name != "panda_link3" {
                assert!(inside(pose * Point3::origin(), &shapes), "{}", link.name);
            }
        }
        assert!(!inside(Point3::new(0.3, 0.0, 2.0), &shapes));
        // Turning joint 1 by 90 degrees swings the hand from +x to +y.
        let hand = links[r.chain.link_index("panda_hand").unwrap()] * Point3::origin();
        let mut q = ready();
        q.insert("panda_joint1".into(), std::f64::consts::FRAC_PI_2);
        let turned = r.posed(&q).unwrap();
        let swung = Point3::new(-hand.y, hand.x, hand.z);
        assert!(inside(swung, &turned) && !inside(swung, &shapes));
    }

    #[test]
    fn missing_or_bad_joints_are_errors() {
        let model = UrdfModel::from_file(panda::urdf_path(), &[]).unwrap();
        let mut r = RobotShapes::new(&model, panda::BASE_LINK, panda::TCP_LINK, false).unwrap();
        let mut q = ready();
        q.remove("panda_joint3");
        assert!(r.posed(&q).unwrap_err().contains("panda_joint3"));
        let mut q = ready();
        q.insert("panda_joint2".into(), f64::NAN);
        assert!(r.posed(&q).is_err());
    }

    #[test]
    fn the_arm_is_posed_at_the_sets_stamp() {
        let model = UrdfModel::from_file(panda::urdf_path(), &[]).unwrap();
        let mut r = RobotShapes::new(&model, panda::BASE_LINK, panda::TCP_LINK, false).unwrap();
        let mut h = JointsByStamp::default();
        let mut shapes = vec![];
        assert_eq!(h.pose_at(5, &mut r, &mut shapes), Ok(false));
        let at_ready = r.posed(&ready()).unwrap().last().unwrap().base_t_shape;
        let (names, q0): (Vec<String>, Vec<f64>) = ready().into_iter().unzip();
        let turned: Vec<f64> = names
            .iter()
            .zip(&q0)
            .map(|(n, q)| if n == "panda_joint1" { q + 1.0 } else { *q })
            .collect();
        h.push(100, &names, &q0);
        h.push(200, &names, &turned);
        // The fingers come on their own: merged into the newest state.
        h.push(200, &["panda_finger_joint1".into()], &[0.04]);
        let mut at = |stamp| {
            assert_eq!(h.pose_at(stamp, &mut r, &mut shapes), Ok(true));
            shapes.last().unwrap().base_t_shape
        };
        let before = at(150);
        assert_eq!(before, at_ready);
        let late = at(250);
        assert_ne!(late, before);
        assert_eq!(at(150), before);
        // A set older than the history gets the newest state (not the oldest kept one).
        assert_eq!(at(50), late);
        assert_eq!(h.at(250).unwrap().2.get("panda_finger_joint1"), Some(&0.04));
        // Time going back (a new run) forgets the old run's states.
        h.push(10, &names, &q0);
        assert_eq!(h.items.len(), 1);
    }
}

#[cfg(test)]
mod mesh_tests {
    use super::*;
    use crate::fusion::{FusionNode, FusionNodeConfig, FusionOut};
    use crate::log::Level;
    use nalgebra::{Point3, Vector3};
    use std::path::PathBuf;
    use twinloop_fusion::shapes::filter_contains_for_test;
    use twinloop_fusion::{shape_contains, FusionConfig};
    use twinloop_robot::panda;

    /// example-robot-data's Panda (STL collision meshes) and the directory its package URIs
    /// resolve in, from the test venv (tests/requirements/robot.txt); never skipped.
    fn example_robot_data_panda() -> (PathBuf, PathBuf) {
        let py = std::env::var_os("TWINLOOP_PYTHON")
            .map(PathBuf::from)
            .unwrap_or_else(|| twinloop_common::repo_root().join(".venv/bin/python"));
        let out = std::process::Command::new(&py)
            .args([
                "-c",
                "import sysconfig; print(sysconfig.get_paths()['purelib'])",
            ])
            .output()
            .unwrap_or_else(|e| panic!("{} not runnable ({e}): run tests/setup.sh", py.display()));
        let share =
            PathBuf::from(String::from_utf8_lossy(&out.stdout).trim()).join("cmeel.prefix/share");
        let urdf = share.join("example-robot-data/robots/panda_description/urdf/panda.urdf");
        assert!(
            urdf.is_file(),
            "{} missing: example-robot-data is not installed for {} (run tests/setup.sh)",
            urdf.display(),
            py.display()
        );
        (urdf, share)
    }

    fn ready() -> HashMap<String, f64> {
        (1..=7)
            .map(|i| format!("panda_joint{i}"))
            .zip(panda::READY)
            .collect()
    }

    #[test]
    fn points_on_the_mesh_links_surfaces_are_filtered() {
        let (urdf, share) = example_robot_data_panda();
        let model = UrdfModel::from_file(&urdf, &[share]).unwrap();
        let mut r = RobotShapes::new(&model, panda::BASE_LINK, panda::TCP_LINK, false).unwrap();
        assert!(r.skipped_meshes.is_empty());
        let shapes = r.posed(&ready()).unwrap();
        let convex = |s: &RobotShape| matches!(s.kind, ShapeKind::Convex { .. });
        // Nine link hulls, and the fingers' eight boxes.
        assert_eq!(shapes.iter().filter(|s| convex(s)).count(), 9);
        assert_eq!(shapes.len(), 17);
        let pad = FusionConfig::default().self_filter_padding_m;
        let links = r.chain.fk_links_vec(&panda::READY).unwrap();
        // Every vertex of every collision mesh, where the arm is at READY, is removed by the
        // pipeline's filter; a point far above the arm is not.
        let mut n = 0;
        for a in model
            .attach_to_chain(&r.chain, |j| Ok::<_, String>(fixed_or_upper_prismatic(j)))
            .unwrap()
        {
            for (origin, s) in model.collision_shapes(a.link, false).unwrap().0 {
                let CollisionShape::Hull(h) = s else { continue };
                let to_base = links[a.chain_link] * a.offset * origin;
                for v in h.vertices() {
                    let p = (to_base * v).map(|c| c as f32);
                    assert!(
                        filter_contains_for_test(&shapes, pad, p.into()),
                        "{}",
                        a.link.name
                    );
                    n += 1;
                }
            }
        }
        assert!(n > 900, "{n} surface points");
        assert!(!filter_contains_for_test(&shapes, pad, [0.3, 0.0, 2.0]));
        // The padding grows a hull as it grows a box: off each face of the hand, a point
        // within the padding is removed, one beyond it is not.
        let hand = shapes.iter().rfind(|s| convex(s)).unwrap();
        let ShapeKind::Convex { planes, .. } = &hand.kind else {
            unreachable!()
        };
        let (hand_shapes, _) = model
            .collision_shapes(model.link("panda_hand").unwrap(), false)
            .unwrap();
        let CollisionShape::Hull(hand_hull) = &hand_shapes[0].1 else {
            panic!("the hand is a mesh")
        };
        let corners: Vec<Point3<f64>> = hand_hull.vertices().collect();
        for p in planes.iter() {
            let n = Vector3::new(p[0], p[1], p[2]);
            let on_face = corners
                .iter()
                .max_by(|a, b| n.dot(&a.coords).total_cmp(&n.dot(&b.coords)))
                .unwrap();
            let at = |out: f64| {
                let q = hand.base_t_shape * (on_face + n * out);
                let only = [hand.clone()];
                (
                    filter_contains_for_test(&only, pad, q.map(|c| c as f32).into()),
                    shape_contains(hand, pad, q),
                )
            };
            assert_eq!(at(pad - 0.002), (true, true));
            assert_eq!(at(pad + 0.002), (false, false));
        }
    }

    #[test]
    fn an_unloadable_mesh_stops_the_node_or_with_the_flag_is_a_warning() {
        let (urdf, share) = example_robot_data_panda();
        let text = std::fs::read_to_string(urdf)
            .unwrap()
            .replace("package://", &format!("file://{}/", share.display()))
            .replace("collision/hand.stl", "collision/hand_missing.stl");
        let dir = std::env::temp_dir().join(format!("twinloop_fusion_mesh_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("panda.urdf");
        std::fs::write(&path, text).unwrap();
        let cfg = FusionNodeConfig {
            self_filter: true,
            urdf_path: path.display().to_string(),
            ..Default::default()
        };
        let e = FusionNode::new(cfg.clone(), 0).err().expect("refused");
        assert!(
            e.contains("link `panda_hand`") && e.contains("hand_missing.stl"),
            "{e}"
        );
        let mut node = FusionNode::new(
            FusionNodeConfig {
                self_filter_allow_missing_meshes: true,
                ..cfg
            },
            0,
        )
        .unwrap();
        let mut out = vec![];
        node.poll(1, &mut out);
        let warnings: Vec<_> = out
            .iter()
            .filter_map(|o| match o {
                FusionOut::Log(l) if l.level == Level::Warn => Some(&l.text),
                _ => None,
            })
            .collect();
        assert_eq!(warnings.len(), 1, "{out:?}");
        assert!(
            warnings[0].contains("panda_hand") && warnings[0].contains("hand_missing.stl"),
            "{}",
            warnings[0]
        );
        out.clear();
        node.poll(2, &mut out);
        assert!(out.is_empty(), "said once: {out:?}");
        std::fs::remove_dir_all(&dir).ok();
    }
}
