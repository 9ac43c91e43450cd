//! `twinloop fusion`: the ROS adapter around `twinloop_fusion`. N RGB-D cameras (aligned depth,
//! color and CameraInfo as realsense2_camera publishes them) -> one fixed-size colored
//! PointCloud2 in `panda_link0` on `/fusion/points`, stamped with the synchronized set's stamp.
//!
//! Every message is validated on arrival and a bad one is dropped with a rate-limited log line;
//! color and depth of one camera are paired by stamp, the pair's optical frame is posed from TF
//! (or the camera's configured fallback pose), and the cameras are synchronized approximately.

pub(crate) mod extrinsics;
pub(crate) mod robot_shapes;

use anyhow::{Context as _, Result};
use clap::Args;
use extrinsics::{Fallback, Source};
use nalgebra::Isometry3;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;
use std::fmt::Write as _;
use std::time::{Duration, Instant};
use twinloop_fusion::{
    validate_camera_info, validate_color, validate_depth, ApproxSync, CameraFrame, FusionConfig,
    FusionPipeline, InputError, LogLimiter, RawImage, RobotShape, SyncConfig, SyncEvent,
    BASE_FRAME,
};
use twinloop_msgs::{
    CameraInfo, Header, Image, JointState, PointCloud2, PointField, StringMsg, TFMessage,
};
use twinloop_runtime::tf::TfBuffer;
use twinloop_runtime::{qos, NodeConfig, RosArgs, RosNode, Subscription, Wake};

#[derive(Args)]
pub struct FusionArgs {}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FusionNodeConfig {
    /// One entry per camera; `{name}` in the topic and frame templates is replaced by it.
    pub camera_names: Vec<String>,
    pub color_topic: String,
    pub camera_info_topic: String,
    pub depth_topic: String,
    /// The optical frame each camera's fallback pose is for.
    pub optical_frame: String,
    /// `panda_link0_T_<optical frame>` per camera, 7 numbers each (x y z qx qy qz qw, metres),
    /// in `camera_names` order; used only while TF has no path to that frame. Empty: TF only.
    pub fallback_extrinsics: Vec<f64>,
    pub output_topic: String,
    /// Per-set stage timings as JSON (std_msgs/String) on `~/timing`.
    pub publish_timing: bool,
    /// Project each camera's frame as soon as its pair arrives, so a set's cloud needs only its
    /// last frame projected once the set is complete (same cloud as fusing the set at once).
    pub stream_frames: bool,
    /// Remove points inside the robot's collision shapes posed from `joint_states_topic`.
    pub self_filter: bool,
    pub joint_states_topic: String,
    /// URDF for the self-filter; empty: the repository's Panda.
    pub urdf_path: String,
    /// Color and depth of one camera pair when their stamps differ by at most this.
    pub pair_tolerance_s: f64,
    /// At most one log line per kind of problem per camera in this interval.
    pub log_interval_s: f64,
    pub sync: SyncConfig,
    pub fusion: FusionConfig,
}

impl Default for FusionNodeConfig {
    fn default() -> Self {
        FusionNodeConfig {
            camera_names: ["top", "left", "right"].map(String::from).to_vec(),
            color_topic: "/camera_{name}/color/image_raw".into(),
            camera_info_topic: "/camera_{name}/color/camera_info".into(),
            depth_topic: "/camera_{name}/aligned_depth_to_color/image_raw".into(),
            optical_frame: "camera_{name}_color_optical_frame".into(),
            fallback_extrinsics: vec![],
            output_topic: "/fusion/points".into(),
            publish_timing: false,
            stream_frames: true,
            self_filter: false,
            joint_states_topic: "/joint_states".into(),
            urdf_path: String::new(),
            pair_tolerance_s: 0.001,
            log_interval_s: 2.0,
            sync: SyncConfig::default(),
            fusion: FusionConfig::default(),
        }
    }
}

impl FusionNodeConfig {
    fn expand(template: &str, name: &str) -> String {
        template.replace("{name}", name)
    }

    fn fallbacks(&self) -> Result<Vec<Option<Fallback>>, String> {
        let n = self.camera_names.len();
        if self.fallback_extrinsics.is_empty() {
            return Ok(vec![None; n]);
        }
        if self.fallback_extrinsics.len() != 7 * n {
            return Err(format!(
                "fallback_extrinsics: {} numbers for {n} cameras (need 7 per camera, or none)",
                self.fallback_extrinsics.len()
            ));
        }
        self.fallback_extrinsics
            .chunks(7)
            .zip(&self.camera_names)
            .map(|(v, name)| {
                let pose = extrinsics::pose_from_xyz_quat(v)
                    .map_err(|e| format!("fallback_extrinsics of camera `{name}`: {e}"))?;
                Ok(Some(Fallback {
                    frame: Self::expand(&self.optical_frame, name),
                    base_t_frame: pose,
                }))
            })
            .collect()
    }
}

impl NodeConfig for FusionNodeConfig {
    fn validate(&self) -> Result<(), String> {
        let names = &self.camera_names;
        if names.is_empty() || names.iter().any(|n| n.is_empty()) {
            return Err("camera_names must name at least one camera, none empty".into());
        }
        if (1..names.len()).any(|i| names[..i].contains(&names[i])) {
            return Err(format!("camera_names has duplicates: {names:?}"));
        }
        for (what, v) in [
            ("pair_tolerance_s", self.pair_tolerance_s),
            ("log_interval_s", self.log_interval_s),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("{what} must be finite and >= 0, got {v}"));
            }
        }
        self.fallbacks()?;
        self.sync.validate().map_err(|e| e.to_string())?;
        FusionPipeline::new(self.fusion.clone()).map_err(|e| e.to_string())?;
        Ok(())
    }
}

/// The frames of a set already projected into the pipeline's open cloud as they arrived. The set
/// that completes reuses them when they are its first frames and the self-filter was posed from
/// the same joint state; otherwise it is fused from scratch, so the cloud never depends on
/// whether frames were streamed (`twinloop replay` fuses whole sets and gets the same bytes).
struct Streamed {
    /// (camera index, stamp) of each frame added, in order.
    frames: Vec<(usize, i64)>,
    /// The joint state (`JointsByStamp` sequence number) the self-filter was posed from.
    posed: Option<u64>,
}

/// A camera's validated color + depth pair, posed, waiting for the other cameras.
struct Pending {
    color: Image,
    depth: Image,
    info: CameraInfo,
    base_t_optical: Isometry3<f64>,
    /// When the pair was complete here (node clock), for `~/timing`.
    received_ns: i64,
}

fn raw(img: &Image) -> RawImage<'_> {
    RawImage {
        width: img.width,
        height: img.height,
        encoding: &img.encoding,
        is_bigendian: img.is_bigendian,
        step: img.step,
        data: &img.data,
        frame_id: img.header.frame_id.trim_start_matches('/'),
    }
}

impl Pending {
    /// The frame the pipeline takes; also the pair's consistency check.
    fn frame(&self, stamp_ns: i64) -> Result<CameraFrame<'_>, InputError> {
        let depth = validate_depth(&raw(&self.depth))?;
        let color = validate_color(&raw(&self.color))?;
        let k = validate_camera_info(
            self.info.width,
            self.info.height,
            &self.info.k,
            self.info.header.frame_id.trim_start_matches('/'),
        )?;
        CameraFrame::with_info_frame(
            depth,
            color,
            k,
            self.info.header.frame_id.trim_start_matches('/'),
            self.base_t_optical,
            stamp_ns,
        )
    }
}

/// Log key of an input error: its kind, so one kind of trouble cannot hide another.
fn kind_of(e: &InputError) -> String {
    format!("{e:?}")
        .split([' ', '(', '{'])
        .next()
        .unwrap_or_default()
        .to_string()
}

fn stamp_ns(h: &Header) -> i64 {
    i64::from(h.stamp.sec) * 1_000_000_000 + i64::from(h.stamp.nanosec)
}

struct Camera {
    name: String,
    topics: [String; 3],
    color_sub: Subscription<Image>,
    depth_sub: Subscription<Image>,
    info_sub: Subscription<CameraInfo>,
    info: Option<CameraInfo>,
    colors: VecDeque<Image>,
    depths: VecDeque<Image>,
    source: Option<Source>,
}

const PAIR_QUEUE: usize = 4;

/// Oldest color/depth pair within `tol_ns`, dropping every image older than it.
fn take_pair(
    colors: &mut VecDeque<Image>,
    depths: &mut VecDeque<Image>,
    tol_ns: i64,
) -> Option<(Image, Image)> {
    let (ci, di) = colors.iter().enumerate().find_map(|(ci, c)| {
        let sc = stamp_ns(&c.header);
        depths
            .iter()
            .position(|d| (stamp_ns(&d.header) - sc).abs() <= tol_ns)
            .map(|di| (ci, di))
    })?;
    colors.drain(..ci);
    depths.drain(..di);
    Some((colors.pop_front()?, depths.pop_front()?))
}

/// What the fusion loop reports per set on `~/timing`.
fn timing_json(
    stamp: i64,
    latency_ms: f64,
    cams: &[&str],
    partial: bool,
    t: &twinloop_fusion::StageTimings,
    counts: (u64, u64, u64),
    streamed_frames: usize,
    set_to_publish: Duration,
    received_ms: &[f64],
) -> String {
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    let mut s = format!("{{\"stamp_ns\":{stamp},\"latency_ms\":{latency_ms:.3},\"cameras\":[");
    for (i, c) in cams.iter().enumerate() {
        let _ = write!(
            s,
            "{}\"{}\"",
            if i > 0 { "," } else { "" },
            c.replace('"', "")
        );
    }
    let _ = write!(
        s,
        "],\"partial\":{partial},\"stages_ms\":{{\"self_filter_setup\":{:.3},\"project_voxelize\":{:.3},\
         \"voxel_finish\":{:.3},\"fps\":{:.3},\"total\":{:.3}}},\"sets\":{},\"published\":{},\"skipped_stale\":{},\
         \"streamed_frames\":{},\"set_to_publish_ms\":{:.3},\"received_ms\":[",
        ms(t.self_filter_setup),
        ms(t.project_voxelize),
        ms(t.voxel_finish),
        ms(t.fps),
        ms(t.total),
        counts.0,
        counts.1,
        counts.2,
        streamed_frames,
        ms(set_to_publish)
    );
    for (i, r) in received_ms.iter().enumerate() {
        let _ = write!(s, "{}{r:.3}", if i > 0 { "," } else { "" });
    }
    s.push_str("]}");
    s
}

pub fn run(_args: FusionArgs, ros_args: RosArgs) -> Result<()> {
    let mut node: RosNode<FusionNodeConfig> =
        RosNode::new("fusion", ros_args, FusionNodeConfig::default())?;
    let mut cfg = node.params.get();
    let mut version = node.params.version();
    let mut cams = Vec::new();
    for name in &cfg.camera_names {
        let e = |t: &str| FusionNodeConfig::expand(t, name);
        let topics = [
            e(&cfg.color_topic),
            e(&cfg.depth_topic),
            e(&cfg.camera_info_topic),
        ];
        cams.push(Camera {
            name: name.clone(),
            color_sub: node.subscription::<Image>(&topics[0], qos::sensor())?,
            depth_sub: node.subscription::<Image>(&topics[1], qos::sensor())?,
            info_sub: node.subscription::<CameraInfo>(&topics[2], qos::sensor())?,
            topics,
            info: None,
            colors: VecDeque::new(),
            depths: VecDeque::new(),
            source: None,
        });
    }
    // The loop wakes when an image arrives, else after a millisecond.
    let mut wake = Wake::new().context("fusion: event poll")?;
    for cam in &mut cams {
        wake.watch(&mut cam.color_sub)
            .and_then(|()| wake.watch(&mut cam.depth_sub))
            .context("fusion: watching the cameras")?;
    }
    let deep =
        |q: ros2_client::QosProfile| q.history(ros2_client::qos::History::KeepLast { depth: 100 });
    let tf_sub = node.subscription::<TFMessage>("/tf", deep(qos::reliable()))?;
    let tf_static_sub = node.subscription::<TFMessage>("/tf_static", deep(qos::latched()))?;
    let js_sub =
        node.subscription::<JointState>(&cfg.joint_states_topic, qos::state_subscription())?;
    let cloud_pub = node.publisher::<PointCloud2>(&cfg.output_topic, qos::reliable())?;
    let timing_pub = node.publisher::<StringMsg>("~/timing", qos::reliable())?;

    let mut robot = if cfg.self_filter {
        let path = if cfg.urdf_path.is_empty() {
            twinloop_robot::panda::urdf_path()
        } else {
            cfg.urdf_path.clone().into()
        };
        let model = twinloop_robot::UrdfModel::from_file(&path, &[])
            .with_context(|| format!("self-filter URDF {}", path.display()))?;
        Some(robot_shapes::RobotShapes::new(
            &model,
            BASE_FRAME,
            twinloop_robot::panda::TCP_LINK,
        )?)
    } else {
        None
    };
    let mut joints = robot_shapes::JointsByStamp::default();
    let mut shapes: Vec<RobotShape> = Vec::new();

    let mut pipeline = FusionPipeline::new(cfg.fusion.clone())?;
    let mut streamed: Option<Streamed> = None;
    let mut sync: ApproxSync<Pending> =
        ApproxSync::new(cams.len(), cfg.sync.clone(), node.now_ns())?;
    let mut fallbacks = cfg.fallbacks().map_err(anyhow::Error::msg)?;
    let mut tfs = TfBuffer::default();
    let mut limiter = LogLimiter::new(cfg.log_interval_s);
    let mut cloud_data = Vec::new();
    let (mut sets, mut published, mut skipped) = (0u64, 0u64, 0u64);
    let mut last_poll = Instant::now();
    node.log.info(&format!(
        "fusing {} camera(s) [{}] -> {} in {BASE_FRAME}: {} points, slop {} s, camera timeout {} s{}{}",
        cams.len(),
        cfg.camera_names.join(", "),
        cfg.output_topic,
        cfg.fusion.num_points,
        cfg.sync.slop_s,
        cfg.sync.camera_timeout_s,
        if cfg.self_filter { ", self-filter on" } else { "" },
        if cfg.publish_timing { ", timing on ~/timing" } else { "" },
    ));

    while node.ok() {
        let now = node.now_ns();
        if node.params.version() != version {
            // Parameters were set (already validated): rebuild what depends on them. Topics,
            // camera names and the self-filter switch take effect at restart.
            version = node.params.version();
            let new = node.params.get();
            match (
                FusionPipeline::new(new.fusion.clone()),
                ApproxSync::new(cams.len(), new.sync.clone(), now),
                new.fallbacks(),
            ) {
                (Ok(p), Ok(s), Ok(f)) => {
                    (pipeline, sync, fallbacks) = (p, s, f);
                    streamed = None;
                    limiter = LogLimiter::new(new.log_interval_s);
                    cfg = new;
                    node.log
                        .info("parameters changed: fusion and sync reconfigured");
                }
                _ => node.log.warn("parameters changed but could not be applied"),
            }
        }

        let mut warn = |key: String, msg: String| {
            if let Some(held) = limiter.allow(&key, now) {
                let more = if held > 0 {
                    format!(" ({held} more like it since the last report)")
                } else {
                    String::new()
                };
                node.log.warn(&format!("{msg}{more}"));
            }
        };
        let mut busy = false;

        for sub in [&tf_sub, &tf_static_sub] {
            while let Ok(Some((m, _))) = sub.take() {
                let rejected = tfs.insert(&m);
                if rejected > 0 {
                    warn(
                        "tf".into(),
                        format!("TF: dropped {rejected} transform(s) with non-finite or non-unit poses or bad frame names"),
                    );
                }
            }
        }
        while let Ok(Some((js, _))) = js_sub.take() {
            if js.name.len() != js.position.len() {
                warn(
                    "joint_states".into(),
                    format!(
                        "joint_states dropped: {} names but {} positions",
                        js.name.len(),
                        js.position.len()
                    ),
                );
                continue;
            }
            joints.push(js.header.stamp.as_nanos(), &js.name, &js.position);
        }

        let mut events = Vec::new();
        for (ci, cam) in cams.iter_mut().enumerate() {
            let name = cam.name.clone();
            while let Ok(Some((info, _))) = cam.info_sub.take() {
                busy = true;
                let frame = info.header.frame_id.trim_start_matches('/');
                match validate_camera_info(info.width, info.height, &info.k, frame) {
                    Ok(_) => cam.info = Some(info),
                    Err(e) => warn(
                        format!("{name}/info/{}", kind_of(&e)),
                        format!("camera `{name}`: dropped {}: {e}", cam.topics[2]),
                    ),
                }
            }
            for (is_depth, sub) in [(false, &cam.color_sub), (true, &cam.depth_sub)] {
                while let Ok(Some((img, _))) = sub.take() {
                    busy = true;
                    let r = raw(&img);
                    let checked = if is_depth {
                        validate_depth(&r).map(|_| ())
                    } else {
                        validate_color(&r).map(|_| ())
                    };
                    if let Err(e) = checked {
                        let topic = &cam.topics[usize::from(is_depth)];
                        warn(
                            format!("{name}/{is_depth}/{}", kind_of(&e)),
                            format!("camera `{name}`: dropped {topic}: {e}"),
                        );
                        continue;
                    }
                    let q = if is_depth {
                        &mut cam.depths
                    } else {
                        &mut cam.colors
                    };
                    q.push_back(img);
                    if q.len() > PAIR_QUEUE {
                        q.pop_front();
                    }
                }
            }
            let tol = (cfg.pair_tolerance_s * 1e9) as i64;
            while let Some((color, depth)) = take_pair(&mut cam.colors, &mut cam.depths, tol) {
                let stamp = stamp_ns(&color.header);
                let Some(info) = cam.info.clone() else {
                    warn(
                        format!("{name}/noinfo"),
                        format!(
                            "camera `{name}`: dropped an image pair: no valid {} yet",
                            cam.topics[2]
                        ),
                    );
                    continue;
                };
                let frame_id = color.header.frame_id.trim_start_matches('/').to_string();
                let fallback = fallbacks.get(ci).and_then(|f| f.as_ref());
                let base_t_optical =
                    match extrinsics::resolve(&tfs, BASE_FRAME, &frame_id, fallback) {
                        Ok((iso, src)) => {
                            if cam.source != Some(src) {
                                cam.source = Some(src);
                                node.log.info(&format!(
                                "camera `{name}`: extrinsics {BASE_FRAME} <- {frame_id} from {}",
                                if src == Source::Tf { "TF" } else { "the fallback pose" }
                            ));
                            }
                            iso
                        }
                        Err(e) => {
                            warn(
                                format!("{name}/frame"),
                                format!("camera `{name}`: dropped an image pair: {e}"),
                            );
                            continue;
                        }
                    };
                let pending = Pending {
                    color,
                    depth,
                    info,
                    base_t_optical,
                    received_ns: node.now_ns(),
                };
                let frame = match pending.frame(stamp) {
                    Ok(f) => f,
                    Err(e) => {
                        warn(
                            format!("{name}/pair/{}", kind_of(&e)),
                            format!("camera `{name}`: dropped an image pair: {e}"),
                        );
                        continue;
                    }
                };
                // Only the newest pair: older ones queued up mean a burst, of which only the
                // newest set is fused.
                if cfg.stream_frames && cam.colors.is_empty() && cam.depths.is_empty() {
                    let extends = streamed.as_ref().is_some_and(|s| {
                        s.frames.first().is_some_and(|f| f.1 == stamp)
                            && s.frames.last().is_some_and(|f| f.0 < ci)
                    });
                    if !extends {
                        streamed = None;
                        if let Some(r) = robot.as_mut() {
                            // Problems are reported when the set is fused, which poses again.
                            let _ = joints.pose_at(stamp, r, &mut shapes);
                        }
                        let robot_shapes: &[RobotShape] =
                            if robot.is_some() { &shapes } else { &[] };
                        if pipeline.begin(robot_shapes).is_ok() {
                            streamed = Some(Streamed {
                                frames: Vec::new(),
                                posed: joints.posed(),
                            });
                        }
                    }
                    if let Some(s) = streamed.as_mut() {
                        pipeline.add(&frame);
                        s.frames.push((ci, stamp));
                    }
                }
                match sync.push(ci, stamp, pending, now) {
                    Ok(ev) => events.extend(ev),
                    Err(e) => warn("sync".into(), format!("sync: {e}")),
                }
            }
        }
        if last_poll.elapsed() >= Duration::from_millis(20) {
            last_poll = Instant::now();
            events.extend(sync.poll(now));
        }

        // Behind (several sets completed since the last pass, e.g. a burst after a stall): fuse
        // only the newest, so latency stays bounded instead of a backlog building up.
        let newest = events.iter().rposition(|e| matches!(e, SyncEvent::Set(_)));
        for (i, ev) in events.into_iter().enumerate() {
            if matches!(ev, SyncEvent::Set(_)) {
                sets += 1;
                if Some(i) != newest {
                    skipped += 1;
                    continue;
                }
            }
            match ev {
                SyncEvent::CameraSilent {
                    camera,
                    silent_for_s,
                } => {
                    let c = cams.get(camera).map(|c| c.name.as_str()).unwrap_or("?");
                    let what = if cfg.sync.continue_without_silent {
                        "fusing the other cameras without it"
                    } else {
                        "waiting for it (sync.continue_without_silent is false)"
                    };
                    node.log.warn(&format!(
                        "camera `{c}` silent for {silent_for_s:.1} s: {what}"
                    ));
                }
                SyncEvent::CameraResumed { camera } => {
                    let c = cams.get(camera).map(|c| c.name.as_str()).unwrap_or("?");
                    node.log.info(&format!("camera `{c}` resumed"));
                }
                SyncEvent::Set(set) => {
                    let set_at = Instant::now();
                    let (ids, frames): (Vec<(usize, i64)>, Vec<CameraFrame<'_>>) = set
                        .frames
                        .iter()
                        .filter_map(|(ci, stamp, p)| Some(((*ci, *stamp), p.frame(*stamp).ok()?)))
                        .unzip();
                    if let Some(r) = robot.as_mut() {
                        match joints.pose_at(set.stamp_ns, r, &mut shapes) {
                            Ok(true) => {}
                            Ok(false) => warn(
                                "self_filter".into(),
                                "self-filter: no joint state yet, the arm is not filtered out"
                                    .into(),
                            ),
                            Err(e) => warn("self_filter".into(), format!("self-filter: {e}")),
                        }
                    }
                    let robot_shapes: &[RobotShape] = if robot.is_some() { &shapes } else { &[] };
                    let reuse = streamed.take().filter(|s| {
                        s.posed == joints.posed()
                            && ids.starts_with(&s.frames)
                            && pipeline.frames_added() == s.frames.len()
                    });
                    let streamed_frames = reuse.as_ref().map_or(0, |s| s.frames.len());
                    let result = if reuse.is_some() {
                        for f in &frames[streamed_frames..] {
                            pipeline.add(f);
                        }
                        pipeline.finish()
                    } else {
                        pipeline.run(&frames, robot_shapes)
                    };
                    let cloud = match result {
                        Ok(c) => c,
                        Err(e) => {
                            warn(
                                "fusion".into(),
                                format!("no cloud for the set at {} ns: {e}", set.stamp_ns),
                            );
                            continue;
                        }
                    };
                    let layout = cloud.pack_pointcloud2(&mut cloud_data);
                    let msg = PointCloud2 {
                        header: Header::new(set.stamp_ns, BASE_FRAME),
                        height: layout.height,
                        width: layout.width,
                        fields: layout
                            .fields
                            .iter()
                            .map(|f| PointField {
                                name: f.name.into(),
                                offset: f.offset,
                                datatype: f.datatype,
                                count: f.count,
                            })
                            .collect(),
                        is_bigendian: layout.is_bigendian,
                        point_step: layout.point_step,
                        row_step: layout.row_step,
                        data: cloud_data.clone(),
                        is_dense: layout.is_dense,
                    };
                    match cloud_pub.publish(msg) {
                        Ok(()) => published += 1,
                        Err(e) => warn(
                            "publish".into(),
                            format!("publishing the cloud failed: {e:?}"),
                        ),
                    }
                    if cfg.publish_timing {
                        let names: Vec<&str> = set
                            .frames
                            .iter()
                            .filter_map(|(i, _, _)| cams.get(*i).map(|c| c.name.as_str()))
                            .collect();
                        let latency_ms = (node.now_ns() - set.stamp_ns) as f64 * 1e-6;
                        let data = timing_json(
                            set.stamp_ns,
                            latency_ms,
                            &names,
                            set.partial,
                            pipeline.timings(),
                            (sets, published, skipped),
                            streamed_frames,
                            set_at.elapsed(),
                            &set.frames
                                .iter()
                                .map(|(_, stamp, p)| (p.received_ns - stamp) as f64 * 1e-6)
                                .collect::<Vec<_>>(),
                        );
                        let _ = timing_pub.publish(StringMsg { data });
                    }
                }
            }
        }
        if !busy {
            wake.wait(Duration::from_millis(1));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn image(stamp_ns: i64) -> Image {
        Image {
            header: Header::new(stamp_ns, "cam"),
            ..Default::default()
        }
    }

    #[test]
    fn config_defaults_are_valid_and_bad_values_are_refused_with_reasons() {
        let ok = FusionNodeConfig::default();
        assert_eq!(ok.validate(), Ok(()));
        let pose = [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
        let with = |f: &dyn Fn(&mut FusionNodeConfig)| {
            let mut c = FusionNodeConfig::default();
            f(&mut c);
            c.validate()
        };
        assert_eq!(with(&|c| c.fallback_extrinsics = pose.repeat(3)), Ok(()));
        let e = with(&|c| c.fallback_extrinsics = pose.repeat(2)).unwrap_err();
        assert!(e.contains("14 numbers for 3 cameras"), "{e}");
        let e = with(&|c| {
            c.fallback_extrinsics = pose.repeat(3);
            c.fallback_extrinsics[15] = f64::NAN;
        })
        .unwrap_err();
        assert!(
            e.contains("camera `right`") && e.contains("not finite"),
            "{e}"
        );
        assert!(with(&|c| c.camera_names.push("top".into())).is_err());
        assert!(with(&|c| c.camera_names.clear()).is_err());
        assert!(with(&|c| c.sync.slop_s = -1.0).is_err());
        assert!(with(&|c| c.fusion.num_points = 0).is_err());
        assert!(with(&|c| c.pair_tolerance_s = f64::INFINITY).is_err());
        let fb = FusionNodeConfig {
            fallback_extrinsics: pose.repeat(3),
            ..Default::default()
        }
        .fallbacks()
        .unwrap();
        let frames: Vec<_> = fb
            .iter()
            .map(|f| f.as_ref().unwrap().frame.clone())
            .collect();
        assert_eq!(frames[1], "camera_left_color_optical_frame");
    }

    #[test]
    fn pairs_by_stamp_and_drops_older_unpaired_images() {
        let mut colors: VecDeque<Image> = [100, 200, 300].map(image).into();
        let mut depths: VecDeque<Image> = [150, 300].map(image).into();
        let pair = take_pair(&mut colors, &mut depths, 10).unwrap();
        assert_eq!(stamp_ns(&pair.0.header), 300);
        assert_eq!(stamp_ns(&pair.1.header), 300);
        assert!(colors.is_empty() && depths.is_empty());
        let mut colors: VecDeque<Image> = [100].map(image).into();
        let mut depths: VecDeque<Image> = [105].map(image).into();
        assert!(take_pair(&mut colors, &mut depths, 4).is_none());
        assert!(take_pair(&mut colors, &mut depths, 5).is_some());
    }
}
