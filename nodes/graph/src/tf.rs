//! A small TF buffer: the latest transform of every frame from `/tf` and `/tf_static`, and
//! lookups between any two frames of one tree. Time interpolation is not done: nodes here
//! ask for "now", and static camera or base frames dominate.

use nalgebra::Isometry3;
use std::collections::HashMap;
use thiserror::Error;
use twinloop_msgs::TFMessage;

#[derive(Debug, Error, PartialEq)]
pub enum TfError {
    #[error("frame `{0}` is unknown (nothing on /tf or /tf_static names it)")]
    UnknownFrame(String),
    #[error("frames `{0}` and `{1}` are not connected in the TF tree")]
    NotConnected(String, String),
}

#[derive(Clone, Debug)]
struct Edge {
    parent: String,
    /// parent_T_child
    transform: Isometry3<f64>,
}

#[derive(Default, Clone, Debug)]
pub struct TfBuffer {
    edges: HashMap<String, Edge>,
}

fn strip(frame: &str) -> &str {
    frame.trim_start_matches('/')
}

impl TfBuffer {
    /// Adds every valid transform of a TFMessage; returns how many were rejected (non-finite
    /// or non-unit rotations, empty or self-referencing frames).
    pub fn insert(&mut self, msg: &TFMessage) -> usize {
        let mut rejected = 0;
        for t in &msg.transforms {
            let (parent, child) = (strip(&t.header.frame_id), strip(&t.child_frame_id));
            match t.transform.to_isometry() {
                Some(iso) if !parent.is_empty() && !child.is_empty() && parent != child => {
                    self.set(parent, child, iso);
                }
                _ => rejected += 1,
            }
        }
        rejected
    }

    pub fn set(&mut self, parent: &str, child: &str, parent_t_child: Isometry3<f64>) {
        self.edges.insert(
            strip(child).to_string(),
            Edge {
                parent: strip(parent).to_string(),
                transform: parent_t_child,
            },
        );
    }

    /// `root_T_frame` and the root's name, walking parents (bounded, so a cycle ends).
    fn to_root(&self, frame: &str) -> (String, Isometry3<f64>) {
        let mut current = frame.to_string();
        let mut acc = Isometry3::identity();
        for _ in 0..64 {
            match self.edges.get(&current) {
                Some(e) => {
                    acc = e.transform * acc;
                    current = e.parent.clone();
                }
                None => break,
            }
        }
        (current, acc)
    }

    pub fn knows(&self, frame: &str) -> bool {
        let f = strip(frame);
        self.edges.contains_key(f) || self.edges.values().any(|e| e.parent == f)
    }

    /// `target_T_source`: maps coordinates in `source` into `target`.
    pub fn lookup(&self, target: &str, source: &str) -> Result<Isometry3<f64>, TfError> {
        let (target, source) = (strip(target), strip(source));
        if target == source {
            return Ok(Isometry3::identity());
        }
        for f in [target, source] {
            if !self.knows(f) {
                return Err(TfError::UnknownFrame(f.to_string()));
            }
        }
        let (rt, root_t_target) = self.to_root(target);
        let (rs, root_t_source) = self.to_root(source);
        if rt != rs {
            return Err(TfError::NotConnected(
                target.to_string(),
                source.to_string(),
            ));
        }
        Ok(root_t_target.inverse() * root_t_source)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Translation3, UnitQuaternion, Vector3};
    use twinloop_msgs::{Header, Transform, TransformStamped};

    fn tf(parent: &str, child: &str, iso: Isometry3<f64>) -> TransformStamped {
        TransformStamped {
            header: Header::new(0, parent),
            child_frame_id: child.into(),
            transform: Transform::from_isometry(&iso),
        }
    }

    #[test]
    fn lookups_across_branches() {
        let base_cam = Isometry3::from_parts(
            Translation3::new(0.5, 0.0, 1.0),
            UnitQuaternion::from_euler_angles(3.0, 0.1, 0.2),
        );
        let base_obj = Isometry3::new(Vector3::new(0.8, 0.1, 0.0), Vector3::new(0.0, 0.0, 0.5));
        let mut b = TfBuffer::default();
        let msg = TFMessage {
            transforms: vec![
                tf("world", "panda_link0", Isometry3::identity()),
                tf("panda_link0", "cam", base_cam),
                tf("/world", "obj", base_obj),
            ],
        };
        assert_eq!(b.insert(&msg), 0);
        let cam_t_obj = b.lookup("cam", "obj").unwrap();
        let want = base_cam.inverse() * base_obj;
        assert!((cam_t_obj.translation.vector - want.translation.vector).norm() < 1e-12);
        assert_eq!(b.lookup("cam", "cam").unwrap(), Isometry3::identity());
        assert_eq!(
            b.lookup("cam", "nowhere"),
            Err(TfError::UnknownFrame("nowhere".into()))
        );
        b.set("other_root", "island", Isometry3::identity());
        assert!(matches!(
            b.lookup("cam", "island"),
            Err(TfError::NotConnected(..))
        ));
    }

    #[test]
    fn rejects_bad_transforms() {
        let mut b = TfBuffer::default();
        let mut bad = tf("a", "b", Isometry3::identity());
        bad.transform.rotation.w = 0.0;
        let msg = TFMessage {
            transforms: vec![
                bad,
                tf("a", "a", Isometry3::identity()),
                tf("", "c", Isometry3::identity()),
            ],
        };
        assert_eq!(b.insert(&msg), 3);
        assert!(!b.knows("b"));
    }
}
