//! `twinloop bag load-pub`: the twin's recording load (N cameras x 640x480 rgb8 color and
//! 16UC1 depth at 30 Hz, plus 1 kHz JointState) for measuring what `bag record` loses.
//! Prints `SENT {topic: count, ...}` (successful publish calls) as JSON at the end, after a
//! `LOAD` line with failed calls and how many were due (a slow machine falls behind the rates).

use anyhow::{bail, Result};
use clap::Args;
use std::time::{Duration, Instant};
use twinloop_msgs::{Header, Image, JointState, Time};
use twinloop_runtime::{qos, Publisher, RosArgs, RosNode};

#[derive(Args)]
pub struct LoadArgs {
    #[arg(long, default_value_t = 10.0)]
    seconds: f64,
    #[arg(long, default_value_t = 3)]
    cameras: usize,
    #[arg(long = "camera-hz", default_value_t = 30.0)]
    camera_hz: f64,
    #[arg(long = "joint-hz", default_value_t = 1000.0)]
    joint_hz: f64,
    /// Writer history depth; the default is the twin's (its presets: cameras
    /// `reliable_stream`, joints `command`, both reliable keep-last-10).
    #[arg(long, default_value_t = 10)]
    depth: usize,
    /// Offer best effort instead of the twin's reliable QoS (like a `sensor_data` camera driver).
    #[arg(long = "best-effort")]
    best_effort: bool,
    /// Seconds to stay after the last message so reliable repairs reach a reader that lags.
    #[arg(long, default_value_t = 3.0)]
    linger: f64,
    /// Wait at most this long for every topic to have a subscriber.
    #[arg(long = "discovery-timeout", default_value_t = 20.0)]
    discovery_timeout_s: f64,
}

fn stamp(ns: u64) -> Time {
    Time::from_nanos(ns.min(i64::MAX as u64) as i64)
}

fn image(encoding: &str, bytes_per_px: u32, frame: &str) -> Image {
    let (w, h) = (640u32, 480u32);
    Image {
        header: Header {
            stamp: Time::default(),
            frame_id: frame.into(),
        },
        height: h,
        width: w,
        encoding: encoding.into(),
        is_bigendian: 0,
        step: w * bytes_per_px,
        data: (0..(w * h * bytes_per_px))
            .map(|i| (i % 251) as u8)
            .collect(),
    }
}

pub fn run(args: LoadArgs, ros: RosArgs) -> Result<()> {
    if !(args.camera_hz > 0.0 && args.joint_hz > 0.0 && args.seconds > 0.0) {
        bail!("rates and duration must be positive");
    }
    let mut node: RosNode<()> = RosNode::new("twinloop_bag_load", ros, ())?;
    let history = ros2_client::qos::History::KeepLast {
        depth: args.depth.max(1),
    };
    let (mut cam_qos, mut joint_qos) = (qos::reliable_stream(), qos::command());
    if args.best_effort {
        cam_qos = qos::sensor();
        joint_qos = qos::sensor();
    }
    let (cam_qos, joint_qos) = (cam_qos.history(history), joint_qos.history(history));
    let mut cams: Vec<(String, Publisher<Image>, Image, u64)> = Vec::new();
    for i in 0..args.cameras {
        for (kind, enc, bpp) in [("color", "rgb8", 3), ("depth", "16UC1", 2)] {
            let topic = format!("/cam{i}/{kind}/image_raw");
            let p = node.publisher::<Image>(&topic, cam_qos.clone())?;
            cams.push((topic, p, image(enc, bpp, &format!("cam{i}_{kind}")), 0));
        }
    }
    let joints = node.publisher::<JointState>("/joint_states", joint_qos)?;
    let (mut joint_count, mut joint_ticks) = (0u64, 0u64);
    println!("READY");
    let deadline = Instant::now() + Duration::from_secs_f64(args.discovery_timeout_s);
    loop {
        let all = cams
            .iter()
            .all(|c| c.1.get_subscription_count(node.ros_node()) > 0)
            && joints.get_subscription_count(node.ros_node()) > 0;
        if all {
            break;
        }
        if Instant::now() > deadline || !node.ok() {
            bail!("not every topic got a subscriber in time");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    node.sleep_until(Instant::now() + Duration::from_secs(1));
    let start = Instant::now();
    let cam_period = Duration::from_secs_f64(1.0 / args.camera_hz);
    let joint_period = Duration::from_secs_f64(1.0 / args.joint_hz);
    let (mut next_cam, mut next_joint) = (start, start);
    let end = start + Duration::from_secs_f64(args.seconds);
    let mut failed = 0u64;
    while node.ok() && Instant::now() < end {
        let now = Instant::now();
        if now >= next_joint {
            next_joint += joint_period;
            joint_ticks += 1;
            let msg = JointState {
                header: Header {
                    stamp: stamp(super::wall_ns()),
                    frame_id: String::new(),
                },
                name: (1..=7).map(|j| format!("panda_joint{j}")).collect(),
                position: (0..7)
                    .map(|j| (joint_count as f64) * 1e-3 + j as f64)
                    .collect(),
                velocity: vec![0.0; 7],
                effort: vec![0.0; 7],
            };
            match joints.publish(msg) {
                Ok(()) => joint_count += 1,
                Err(_) => failed += 1,
            }
        }
        if now >= next_cam {
            next_cam += cam_period;
            for (_, p, img, n) in cams.iter_mut() {
                img.header.stamp = stamp(super::wall_ns());
                match p.publish(img.clone()) {
                    Ok(()) => *n += 1,
                    Err(_) => failed += 1,
                }
            }
        }
        let wake = next_cam.min(next_joint);
        if let Some(d) = wake.checked_duration_since(Instant::now()) {
            std::thread::sleep(d);
        }
    }
    let mut parts: Vec<String> = cams
        .iter()
        .map(|(t, _, _, n)| format!("\"{t}\": {n}"))
        .collect();
    parts.push(format!("\"/joint_states\": {joint_count}"));
    // Failed calls (a reliable writer whose reader fell behind) were never sent.
    let due_joints = (args.seconds * args.joint_hz).round() as u64;
    let due_frames = (args.seconds * args.camera_hz).round() as u64;
    println!(
        "LOAD {{\"failed_publish_calls\": {failed}, \"joint_ticks\": {joint_ticks}, \"due_joint_states\": {due_joints}, \"due_frames_per_camera_topic\": {due_frames}}}"
    );
    println!("SENT {{{}}}", parts.join(", "));
    // Let the reliable writers finish retransmissions before the participant goes away.
    node.sleep_until(Instant::now() + Duration::from_secs_f64(args.linger.clamp(0.0, 3600.0)));
    Ok(())
}
