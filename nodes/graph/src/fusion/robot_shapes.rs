//! The self-filter's robot: every URDF collision primitive attached to the arm chain, posed by
//! forward kinematics from `/joint_states`.

use nalgebra::Isometry3;
use std::collections::{HashMap, VecDeque};
use twinloop_fusion::{RobotShape, ShapeKind};
use twinloop_robot::{fixed_or_upper_prismatic, Chain, UrdfModel};

pub struct RobotShapes {
    chain: Chain,
    /// (chain link index, link_T_shape, shape)
    parts: Vec<(usize, Isometry3<f64>, ShapeKind)>,
    links: Vec<Isometry3<f64>>,
    q: Vec<f64>,
}

fn kind(geom: &urdf_rs::Geometry) -> Option<ShapeKind> {
    use urdf_rs::Geometry as G;
    Some(match geom {
        G::Sphere { radius } => ShapeKind::Sphere { radius_m: *radius },
        // A capsule covers its cylinder (and overhangs the flat ends by the radius, which only
        // makes the filter a little more conservative there).
        G::Cylinder { radius, length } | G::Capsule { radius, length } => ShapeKind::Capsule {
            half_length_m: length / 2.0,
            radius_m: *radius,
        },
        G::Box { size } => ShapeKind::Box {
            half_extents_m: size.0.map(|s| s / 2.0),
        },
        G::Mesh { .. } => return None,
    })
}

impl RobotShapes {
    /// Collision primitives of every link on `base -> tip` and of the links hanging off it
    /// (fingers, posed at their joints' upper limit: open, the larger volume).
    pub fn new(model: &UrdfModel, base: &str, tip: &str) -> Result<Self, String> {
        let chain = model
            .chain(base, tip)
            .map_err(|e| format!("self-filter chain: {e}"))?;
        let parts: Vec<_> = model
            .attach_to_chain(&chain, |j| Ok::<_, String>(fixed_or_upper_prismatic(j)))?
            .iter()
            .flat_map(|a| {
                a.collisions()
                    .filter_map(move |(pose, g)| Some((a.chain_link, pose, kind(g)?)))
            })
            .collect();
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
                    kind: *kind,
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
        let mut r = RobotShapes::new(&model, panda::BASE_LINK, panda::TCP_LINK).unwrap();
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
        let mut r = RobotShapes::new(&model, panda::BASE_LINK, panda::TCP_LINK).unwrap();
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
        let mut r = RobotShapes::new(&model, panda::BASE_LINK, panda::TCP_LINK).unwrap();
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
