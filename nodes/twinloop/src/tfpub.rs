//! `twinloop tf-static`: publishes one static transform on `/tf_static` (latched) until stopped,
//! like `ros2 run tf2_ros static_transform_publisher`. Tests use it because tf2_msgs is not on
//! PyPI, so rclpy peers cannot publish TFMessage themselves.

use anyhow::{bail, Result};
use clap::Args;
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use std::time::{Duration, Instant};
use twinloop_msgs::{Header, TFMessage, Transform, TransformStamped};
use twinloop_runtime::{qos, RosArgs, RosNode};

#[derive(Args)]
pub struct TfStaticArgs {
    parent: String,
    child: String,
    /// x y z (m) qx qy qz qw: parent_T_child.
    #[arg(num_args = 7, allow_negative_numbers = true)]
    xyz_quat_xyzw: Vec<f64>,
}

pub fn run(args: TfStaticArgs, ros_args: RosArgs) -> Result<()> {
    let [x, y, z, qx, qy, qz, qw] = args.xyz_quat_xyzw[..] else {
        bail!("need x y z qx qy qz qw")
    };
    let q = Quaternion::new(qw, qx, qy, qz);
    let unit = (q.norm() - 1.0).abs() < 1e-6; // false for NaN too
    if !unit || ![x, y, z].iter().all(|v| v.is_finite()) {
        bail!(
            "transform must be finite with a unit quaternion, got norm {}",
            q.norm()
        );
    }
    let iso = Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_quaternion(q),
    );
    let mut node: RosNode<()> = RosNode::new("tf_static", ros_args, ())?;
    let publ = node.publisher::<TFMessage>("/tf_static", qos::latched())?;
    let msg = TFMessage {
        transforms: vec![TransformStamped {
            header: Header::new(node.now_ns(), args.parent.as_str()),
            child_frame_id: args.child.clone(),
            transform: Transform::from_isometry(&iso),
        }],
    };
    publ.publish(msg)?;
    println!("READY {} -> {}", args.parent, args.child);
    // Latched: late subscribers get the sample from the writer's history; stay alive to serve it.
    while node.ok() && node.sleep_until(Instant::now() + Duration::from_millis(100)) {}
    Ok(())
}
