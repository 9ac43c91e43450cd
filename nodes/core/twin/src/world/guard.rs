//! The blow-up guard (non-finite state, runaway bodies or joints, deep interpenetration) and
//! diagnostics of the physics state.

use super::scene::Articulation;
use super::World;
use crate::TwinError;
use rapier3d::prelude::*;

impl World {
    fn body_name(&self, h: RigidBodyHandle) -> String {
        let find = |a: &Articulation| {
            a.bodies
                .iter()
                .position(|x| *x == h)
                .and_then(|i| a.model.bodies.get(i))
                .map(|b| b.name.clone())
        };
        self.robot
            .as_ref()
            .and_then(find)
            .or_else(|| self.episode.as_ref().and_then(|e| find(&e.object)))
            .unwrap_or_else(|| "table".into())
    }

    pub(super) fn check_health(&self) -> Result<(), TwinError> {
        for (h, b) in self.pw.bodies.iter() {
            let p = b.position();
            let ok = p.translation.is_finite()
                && p.rotation.is_finite()
                && b.linvel().is_finite()
                && b.angvel().is_finite();
            if !ok {
                return Err(TwinError::BlowUp(format!(
                    "non-finite state of {} at step {}",
                    self.body_name(h),
                    self.steps
                )));
            }
            if b.linvel().length() > 50.0
                || b.angvel().length() > 200.0
                || p.translation.length() > 20.0
            {
                return Err(TwinError::BlowUp(format!(
                    "{} runaway at step {} (|v| = {:.1} m/s)",
                    self.body_name(h),
                    self.steps,
                    b.linvel().length()
                )));
            }
        }
        for mb in self.pw.multibody_joints.multibodies() {
            let v = mb.generalized_velocity();
            if v.iter()
                .any(|x| !x.is_finite() || x.abs() as f64 > self.cfg.max_joint_speed)
            {
                let dof = v
                    .iter()
                    .map(|x| x.abs())
                    .enumerate()
                    .fold(
                        (0, 0.0f32),
                        |a, (i, x)| if x > a.1 || x.is_nan() { (i, x) } else { a },
                    );
                let root = mb.root().rigid_body_handle();
                return Err(TwinError::BlowUp(format!(
                    "joint runaway at step {} (max |qd| = {:.1}, dof {} of the multibody rooted at {})",
                    self.steps,
                    v.amax(),
                    dof.0,
                    self.body_name(root)
                )));
            }
        }
        // Interpenetration check every 10 steps (contact queries are not free).
        if self.steps.is_multiple_of(10) {
            for pair in self.pw.narrow_phase.contact_pairs() {
                if let Some((_, c)) = pair.find_deepest_contact() {
                    if (c.dist as f64) < -self.cfg.max_penetration_m {
                        return Err(TwinError::BlowUp(format!(
                            "interpenetration {:.3} m at step {}",
                            -c.dist, self.steps
                        )));
                    }
                }
            }
        }
        Ok(())
    }

    /// Touching body pairs (names) and their deepest penetration, metres (diagnostics).
    pub fn active_contacts(&self) -> Vec<(String, String, f64)> {
        let mut out = vec![];
        for pair in self.pw.narrow_phase.contact_pairs() {
            if !pair.has_any_active_contact() {
                continue;
            }
            let body = |c: ColliderHandle| {
                self.pw
                    .colliders
                    .get(c)
                    .and_then(|c| c.parent())
                    .map(|h| self.body_name(h))
                    .unwrap_or_default()
            };
            let depth = pair
                .find_deepest_contact()
                .map(|(_, c)| -c.dist as f64)
                .unwrap_or(0.0);
            out.push((body(pair.collider1), body(pair.collider2), depth));
        }
        out
    }

    /// Fastest body speed (m/s) and fastest joint speed (generalized, m/s or rad/s).
    pub fn max_speeds(&self) -> (f64, f64) {
        let body = self
            .pw
            .bodies
            .iter()
            .map(|(_, b)| b.linvel().length() as f64)
            .fold(0.0, f64::max);
        let joint = self
            .pw
            .multibody_joints
            .multibodies()
            .flat_map(|m| {
                m.generalized_velocity()
                    .iter()
                    .map(|v| v.abs() as f64)
                    .collect::<Vec<_>>()
            })
            .fold(0.0, f64::max);
        (body, joint)
    }

    /// A digest of the full dynamic state (body poses and velocities, bit-exact), for
    /// determinism checks.
    pub fn state_digest(&self) -> u64 {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        let mut eat = |x: f32| {
            for b in x.to_bits().to_le_bytes() {
                h ^= b as u64;
                h = h.wrapping_mul(0x100_0000_01b3);
            }
        };
        for (_, b) in self.pw.bodies.iter() {
            let p = b.position();
            for x in [
                p.translation.x,
                p.translation.y,
                p.translation.z,
                p.rotation.x,
                p.rotation.y,
                p.rotation.z,
                p.rotation.w,
            ] {
                eat(x);
            }
            let (v, w) = (b.linvel(), b.angvel());
            for x in [v.x, v.y, v.z, w.x, w.y, w.z] {
                eat(x);
            }
        }
        h
    }
}
