//! PartManip's camera rig.

use super::{CameraConfig, Intrinsics};

/// PartManip-style rig around an object centred at `target` (base frame): one camera above
/// looking down, two at either side of the object looking at it.
pub fn default_rig(target: [f64; 3], intrinsics: Intrinsics) -> Vec<CameraConfig> {
    let [x, y, z] = target;
    vec![
        // Image up = base +x: the top of the image points away from the robot.
        CameraConfig::looking_at(
            "top",
            intrinsics,
            [x - 0.05, y, z + 1.3],
            target,
            [1.0, 0.0, 0.0],
        ),
        CameraConfig::looking_at(
            "left",
            intrinsics,
            [x - 0.55, y + 0.75, z + 0.55],
            target,
            [0.0, 0.0, 1.0],
        ),
        CameraConfig::looking_at(
            "right",
            intrinsics,
            [x - 0.55, y - 0.75, z + 0.55],
            target,
            [0.0, 0.0, 1.0],
        ),
    ]
}
