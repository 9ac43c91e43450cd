use crate::TwinError;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WorldConfig {
    pub physics_hz: f64,
    /// Arm joint tracking bandwidth (natural frequency of the PD), Hz.
    pub arm_bandwidth_hz: f64,
    pub arm_damping_ratio: f64,
    /// Squeeze force per finger when the commanded width is not reached, N.
    pub finger_force_n: f64,
    pub finger_friction: f64,
    pub handle_friction: f64,
    /// Glue the hand to the handle while both fingers touch it and squeeze (see README).
    pub grasp_assist: bool,
    /// Distance from the robot base to the object's front face along base x, metres.
    pub object_front_x_m: f64,
    /// Uniform placement jitter (x and y), metres, drawn from the episode seed.
    pub placement_jitter_m: f64,
    /// The object stands on a plinth of its own footprint, lifted by a height drawn uniformly
    /// in [0, height_jitter_m] from the episode seed, metres. 0 keeps it on the floor (and the
    /// episode's other draws unchanged).
    pub height_jitter_m: f64,
    /// Damping of the object's drawer/door joints, N s/m or N m s/rad.
    pub object_joint_damping: f64,
    /// Joint name prefix (`panda_` or `fr3_`).
    pub joint_prefix: String,
    pub objects_dir: PathBuf,
    /// Max penetration before the episode is declared blown up, metres.
    pub max_penetration_m: f64,
    /// Max body speed before the episode is declared blown up, m/s.
    pub max_speed_m_s: f64,
    /// Max joint speed (any arm/object joint) before the episode is declared blown up,
    /// rad/s or m/s.
    pub max_joint_speed: f64,
}

impl Default for WorldConfig {
    fn default() -> Self {
        WorldConfig {
            physics_hz: 1000.0,
            arm_bandwidth_hz: 8.0,
            arm_damping_ratio: 1.0,
            finger_force_n: 35.0,
            finger_friction: 1.2,
            handle_friction: 1.0,
            grasp_assist: false,
            object_front_x_m: 0.7,
            placement_jitter_m: 0.03,
            height_jitter_m: 0.0,
            object_joint_damping: 2.0,
            joint_prefix: "panda_".into(),
            objects_dir: crate::objects::default_assets_dir(),
            max_penetration_m: 0.03,
            max_speed_m_s: 50.0,
            max_joint_speed: 100.0,
        }
    }
}

impl WorldConfig {
    pub fn validate(&self) -> Result<(), TwinError> {
        let pos = |x: f64| x.is_finite() && x > 0.0;
        let bad = |m: &str| Err(TwinError::Config(m.into()));
        if !(pos(self.physics_hz) && self.physics_hz <= 20_000.0) {
            return bad("physics_hz must be in (0, 20000]");
        }
        if !(pos(self.arm_bandwidth_hz) && self.arm_bandwidth_hz < self.physics_hz / 10.0) {
            return bad("arm_bandwidth_hz must be > 0 and below physics_hz / 10");
        }
        if !pos(self.arm_damping_ratio)
            || !pos(self.finger_force_n)
            || !pos(self.finger_friction)
            || !pos(self.handle_friction)
        {
            return bad(
                "arm_damping_ratio, finger_force_n, finger_friction, handle_friction must be > 0",
            );
        }
        if !(self.object_front_x_m.is_finite() && (0.2..2.0).contains(&self.object_front_x_m)) {
            return bad("object_front_x_m must be in [0.2, 2)");
        }
        if !(self.placement_jitter_m.is_finite() && (0.0..0.2).contains(&self.placement_jitter_m)) {
            return bad("placement_jitter_m must be in [0, 0.2)");
        }
        if !(self.height_jitter_m.is_finite() && (0.0..0.3).contains(&self.height_jitter_m)) {
            return bad("height_jitter_m must be in [0, 0.3)");
        }
        if !(self.object_joint_damping.is_finite()
            && self.object_joint_damping >= 0.0
            && pos(self.max_penetration_m))
        {
            return bad("object_joint_damping >= 0 and max_penetration_m > 0 required");
        }
        Ok(())
    }
}
