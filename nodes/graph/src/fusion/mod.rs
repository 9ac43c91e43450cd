//! The fusion node as a state machine around `twinloop_fusion`: N RGB-D cameras (aligned depth,
//! color and CameraInfo as realsense2_camera publishes them) -> one fixed-size colored
//! PointCloud2 in `panda_link0`, stamped with the synchronized set's stamp.
//!
//! [`FusionNode::on`] validates each message (a bad one is dropped with a log line), pairs a
//! camera's color and depth by stamp, poses the pair's optical frame from TF (or the camera's
//! configured fallback pose) and hands it to the approximate synchronizer; with
//! `stream_frames`, a camera's newest pair is projected into the open cloud at once, so a set
//! needs only its last frame projected when it completes. [`FusionNode::poll`] fuses the newest
//! completed set (older ones completed meanwhile are skipped: after a stall the cloud stays
//! current instead of a backlog building up) and reports silent cameras. The self-filter poses
//! the arm from the joint state at the set's stamp, so a cloud depends only on the messages,
//! never on when they arrived: `twinloop replay` reproduces the live clouds byte for byte.

pub mod extrinsics;
pub mod robot_shapes;

use crate::interfaces::camera;
use crate::log::Log;
use crate::tf::TfBuffer;
use crate::BASE_FRAME;
use extrinsics::{Fallback, Source};
use nalgebra::Isometry3;
use robot_shapes::{JointsByStamp, RobotShapes};
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;
use std::time::Instant;
use twinloop_common::{kind_of, NodeConfig};
use twinloop_fusion::{
    validate_camera_info, validate_color, validate_depth, ApproxSync, CameraFrame, FusionConfig,
    FusionPipeline, InputError, RawImage, RobotShape, SyncConfig, SyncEvent,
};
use twinloop_msgs::*;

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
    /// Per-set stage timings on `~/timing`.
    pub publish_timing: bool,
    /// Project each camera's frame as soon as its pair arrives, so a set's cloud needs only its
    /// last frame projected once the set is complete (same cloud as fusing the set at once).
    pub stream_frames: bool,
    /// Remove points inside the robot's collision shapes posed from `joint_states_topic`.
    pub self_filter: bool,
    pub joint_states_topic: String,
    /// URDF for the self-filter; empty: the repository's Panda.
    pub urdf_path: String,
    /// Leave out collision meshes of the self-filter's URDF that cannot be loaded (a warning
    /// names each) instead of refusing to start; those parts of the arm stay in the cloud.
    pub self_filter_allow_missing_meshes: bool,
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
            camera_names: crate::interfaces::CAMERA_NAMES.map(String::from).to_vec(),
            color_topic: camera::COLOR_TEMPLATE.into(),
            camera_info_topic: camera::COLOR_INFO_TEMPLATE.into(),
            depth_topic: camera::DEPTH_TEMPLATE.into(),
            optical_frame: camera::OPTICAL_FRAME_TEMPLATE.into(),
            fallback_extrinsics: vec![],
            output_topic: crate::interfaces::CLOUD.name.into(),
            publish_timing: false,
            stream_frames: true,
            self_filter: false,
            joint_states_topic: crate::interfaces::JOINT_STATES.name.into(),
            urdf_path: String::new(),
            self_filter_allow_missing_meshes: false,
            pair_tolerance_s: 0.001,
            log_interval_s: 2.0,
            sync: SyncConfig::default(),
            fusion: FusionConfig::default(),
        }
    }
}

impl FusionNodeConfig {
    pub fn expand(template: &str, name: &str) -> String {
        template.replace("{name}", name)
    }

    /// `[color, depth, camera_info]` topics of each camera.
    pub fn camera_topics(&self) -> Vec<[String; 3]> {
        self.camera_names
            .iter()
            .map(|n| {
                [
                    Self::expand(&self.color_topic, n),
                    Self::expand(&self.depth_topic, n),
                    Self::expand(&self.camera_info_topic, n),
                ]
            })
            .collect()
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

/// What arrives for fusion: a camera's stream (by index in `camera_names`), TF, joint states.
// Built and handed to `on` at once, never stored in bulk: boxing the CameraInfo would only add
// an allocation per message.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
pub enum FusionIn {
    Color(usize, Image),
    Depth(usize, Image),
    Info(usize, CameraInfo),
    Tf(TFMessage),
    JointState(JointState),
}

#[derive(Clone, Debug, PartialEq)]
pub enum FusionOut {
    Cloud(PointCloud2),
    Timing(FusionTiming),
    Log(Log),
}

/// The frames of a set already projected into the pipeline's open cloud as they arrived. The set
/// that completes reuses them when they are its first frames and the self-filter was posed from
/// the same joint state; otherwise it is fused from scratch, so the cloud never depends on
/// whether frames were streamed.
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
    /// When the pair was complete here, for `~/timing`.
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
        let frame = self.info.header.frame_id.trim_start_matches('/');
        let depth = validate_depth(&raw(&self.depth))?;
        let color = validate_color(&raw(&self.color))?;
        let k = validate_camera_info(self.info.width, self.info.height, &self.info.k, frame)?;
        CameraFrame::with_info_frame(depth, color, k, frame, self.base_t_optical, stamp_ns)
    }
}

struct Camera {
    name: String,
    /// `[color, depth, camera_info]`, for log lines.
    topics: [String; 3],
    info: Option<CameraInfo>,
    colors: VecDeque<Image>,
    depths: VecDeque<Image>,
    source: Option<Source>,
}

/// Images kept per camera and stream while waiting for their other half.
const PAIR_QUEUE: usize = 4;
/// The synchronizer's timeouts are checked at most this often.
const SYNC_POLL_NS: i64 = 20_000_000;

/// Oldest color/depth pair within `tol_ns`, dropping every image older than it.
fn take_pair(
    colors: &mut VecDeque<Image>,
    depths: &mut VecDeque<Image>,
    tol_ns: i64,
) -> Option<(Image, Image)> {
    let (ci, di) = colors.iter().enumerate().find_map(|(ci, c)| {
        let sc = c.header.stamp.as_nanos();
        depths
            .iter()
            .position(|d| (d.header.stamp.as_nanos() - sc).abs() <= tol_ns)
            .map(|di| (ci, di))
    })?;
    colors.drain(..ci);
    depths.drain(..di);
    Some((colors.pop_front()?, depths.pop_front()?))
}

pub struct FusionNode {
    cfg: FusionNodeConfig,
    cams: Vec<Camera>,
    robot: Option<RobotShapes>,
    joints: JointsByStamp,
    shapes: Vec<RobotShape>,
    pipeline: FusionPipeline,
    streamed: Option<Streamed>,
    sync: ApproxSync<Pending>,
    /// What the synchronizer said since the last poll.
    events: Vec<SyncEvent<Pending>>,
    last_sync_poll_ns: i64,
    fallbacks: Vec<Option<Fallback>>,
    tfs: TfBuffer,
    cloud_data: Vec<u8>,
    sets: u64,
    published: u64,
    skipped: u64,
    /// Said at the first poll: what construction left out.
    startup_logs: Vec<Log>,
}

impl FusionNode {
    pub fn new(cfg: FusionNodeConfig, now_ns: i64) -> Result<FusionNode, String> {
        cfg.validate()?;
        let robot = if cfg.self_filter {
            let path = if cfg.urdf_path.is_empty() {
                twinloop_robot::panda::urdf_path()
            } else {
                cfg.urdf_path.clone().into()
            };
            let model = twinloop_robot::UrdfModel::from_file(&path, &[])
                .map_err(|e| format!("self-filter URDF {}: {e}", path.display()))?;
            Some(RobotShapes::new(
                &model,
                BASE_FRAME,
                twinloop_robot::panda::TCP_LINK,
                cfg.self_filter_allow_missing_meshes,
            )?)
        } else {
            None
        };
        let startup_logs = robot
            .iter()
            .flat_map(|r| &r.skipped_meshes)
            .map(|e| Log {
                always: true,
                ..Log::warn(
                    "self_filter_mesh",
                    format!("self-filter: left out {e} (self_filter_allow_missing_meshes)"),
                )
            })
            .collect();
        let cams = cfg
            .camera_names
            .iter()
            .zip(cfg.camera_topics())
            .map(|(name, topics)| Camera {
                name: name.clone(),
                topics,
                info: None,
                colors: VecDeque::new(),
                depths: VecDeque::new(),
                source: None,
            })
            .collect::<Vec<_>>();
        Ok(FusionNode {
            pipeline: FusionPipeline::new(cfg.fusion.clone()).map_err(|e| e.to_string())?,
            sync: ApproxSync::new(cams.len(), cfg.sync.clone(), now_ns)
                .map_err(|e| e.to_string())?,
            fallbacks: cfg.fallbacks()?,
            cams,
            robot,
            joints: JointsByStamp::default(),
            shapes: vec![],
            streamed: None,
            events: vec![],
            last_sync_poll_ns: now_ns,
            tfs: TfBuffer::default(),
            cloud_data: vec![],
            sets: 0,
            published: 0,
            skipped: 0,
            startup_logs,
            cfg,
        })
    }

    pub fn config(&self) -> &FusionNodeConfig {
        &self.cfg
    }

    /// New parameters (already validated): the pipeline, the synchronizer, the fallback poses
    /// and the log interval change now; topics, cameras and the self-filter at restart.
    pub fn reconfigure(&mut self, new: FusionNodeConfig, now_ns: i64) -> Result<(), String> {
        let pipeline = FusionPipeline::new(new.fusion.clone()).map_err(|e| e.to_string())?;
        let sync = ApproxSync::new(self.cams.len(), new.sync.clone(), now_ns)
            .map_err(|e| e.to_string())?;
        self.fallbacks = new.fallbacks()?;
        (self.pipeline, self.sync) = (pipeline, sync);
        self.streamed = None;
        self.events.clear();
        self.cfg = FusionNodeConfig {
            camera_names: std::mem::take(&mut self.cfg.camera_names),
            ..new
        };
        Ok(())
    }

    /// One message, received at `now_ns`.
    pub fn on(&mut self, input: FusionIn, now_ns: i64, out: &mut Vec<FusionOut>) {
        let warn = |out: &mut Vec<FusionOut>, key: String, text: String| {
            out.push(FusionOut::Log(Log::warn(key, text)));
        };
        match input {
            FusionIn::Tf(m) => {
                let rejected = self.tfs.insert(&m);
                if rejected > 0 {
                    warn(out, "tf".into(), format!("TF: dropped {rejected} transform(s) with non-finite or non-unit poses or bad frame names"));
                }
            }
            FusionIn::JointState(js) => {
                if js.name.len() != js.position.len() {
                    let text = format!(
                        "joint_states dropped: {} names but {} positions",
                        js.name.len(),
                        js.position.len()
                    );
                    return warn(out, "joint_states".into(), text);
                }
                self.joints
                    .push(js.header.stamp.as_nanos(), &js.name, &js.position);
            }
            FusionIn::Info(ci, info) => {
                let Some(cam) = self.cams.get_mut(ci) else {
                    return;
                };
                let frame = info.header.frame_id.trim_start_matches('/');
                match validate_camera_info(info.width, info.height, &info.k, frame) {
                    Ok(_) => cam.info = Some(info),
                    Err(e) => {
                        let text = format!("camera `{}`: dropped {}: {e}", cam.name, cam.topics[2]);
                        warn(out, format!("{}/info/{}", cam.name, kind_of(&e)), text);
                    }
                }
            }
            FusionIn::Color(ci, img) => self.on_image(ci, img, false, now_ns, out),
            FusionIn::Depth(ci, img) => self.on_image(ci, img, true, now_ns, out),
        }
    }

    fn on_image(
        &mut self,
        ci: usize,
        img: Image,
        is_depth: bool,
        now_ns: i64,
        out: &mut Vec<FusionOut>,
    ) {
        let Some(cam) = self.cams.get_mut(ci) else {
            return;
        };
        let r = raw(&img);
        let checked = if is_depth {
            validate_depth(&r).map(|_| ())
        } else {
            validate_color(&r).map(|_| ())
        };
        if let Err(e) = checked {
            let key = format!("{}/{is_depth}/{}", cam.name, kind_of(&e));
            let text = format!(
                "camera `{}`: dropped {}: {e}",
                cam.name,
                cam.topics[usize::from(is_depth)]
            );
            out.push(FusionOut::Log(Log::warn(key, text)));
            return;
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
        let tol = (self.cfg.pair_tolerance_s * 1e9) as i64;
        loop {
            let cam = &mut self.cams[ci];
            let Some((color, depth)) = take_pair(&mut cam.colors, &mut cam.depths, tol) else {
                break;
            };
            // Only the newest pair streams: older ones queued up mean a burst, of which only
            // the newest set is fused.
            let newest = cam.colors.is_empty() && cam.depths.is_empty();
            if let Some(pending) = self.pose_pair(ci, color, depth, now_ns, out) {
                self.stage(ci, pending, newest, now_ns, out);
            }
        }
    }

    /// A pair with its camera_info and extrinsics, checked; `None` (and a log line) if not.
    fn pose_pair(
        &mut self,
        ci: usize,
        color: Image,
        depth: Image,
        now_ns: i64,
        out: &mut Vec<FusionOut>,
    ) -> Option<Pending> {
        let cam = &mut self.cams[ci];
        let name = cam.name.clone();
        let warn = |out: &mut Vec<FusionOut>, key: String, text: String| {
            out.push(FusionOut::Log(Log::warn(key, text)));
        };
        let Some(info) = cam.info.clone() else {
            let text = format!(
                "camera `{name}`: dropped an image pair: no valid {} yet",
                cam.topics[2]
            );
            warn(out, format!("{name}/noinfo"), text);
            return None;
        };
        let frame_id = color.header.frame_id.trim_start_matches('/').to_string();
        let fallback = self.fallbacks.get(ci).and_then(|f| f.as_ref());
        let base_t_optical = match extrinsics::resolve(&self.tfs, BASE_FRAME, &frame_id, fallback) {
            Ok((iso, src)) => {
                if cam.source != Some(src) {
                    cam.source = Some(src);
                    let from = if src == Source::Tf {
                        "TF"
                    } else {
                        "the fallback pose"
                    };
                    out.push(FusionOut::Log(Log::info(format!(
                        "camera `{name}`: extrinsics {BASE_FRAME} <- {frame_id} from {from}"
                    ))));
                }
                iso
            }
            Err(e) => {
                let text = format!("camera `{name}`: dropped an image pair: {e}");
                warn(out, format!("{name}/frame"), text);
                return None;
            }
        };
        let pending = Pending {
            color,
            depth,
            info,
            base_t_optical,
            received_ns: now_ns,
        };
        if let Err(e) = pending.frame(pending.color.header.stamp.as_nanos()) {
            let text = format!("camera `{name}`: dropped an image pair: {e}");
            warn(out, format!("{name}/pair/{}", kind_of(&e)), text);
            return None;
        }
        Some(pending)
    }

    /// Streams a camera's newest pair into the open cloud and hands it to the synchronizer.
    fn stage(
        &mut self,
        ci: usize,
        pending: Pending,
        newest: bool,
        now_ns: i64,
        out: &mut Vec<FusionOut>,
    ) {
        let stamp = pending.color.header.stamp.as_nanos();
        if self.cfg.stream_frames && newest {
            let extends = self.streamed.as_ref().is_some_and(|s| {
                s.frames.first().is_some_and(|f| f.1 == stamp)
                    && s.frames.last().is_some_and(|f| f.0 < ci)
            });
            if !extends {
                self.streamed = None;
                if let Some(r) = self.robot.as_mut() {
                    // Problems are reported when the set is fused, which poses again.
                    let _ = self.joints.pose_at(stamp, r, &mut self.shapes);
                }
                let shapes: &[RobotShape] = if self.robot.is_some() {
                    &self.shapes
                } else {
                    &[]
                };
                if self.pipeline.begin(shapes).is_ok() {
                    self.streamed = Some(Streamed {
                        frames: vec![],
                        posed: self.joints.posed(),
                    });
                }
            }
            if let (Some(s), Ok(frame)) = (self.streamed.as_mut(), pending.frame(stamp)) {
                self.pipeline.add(&frame);
                s.frames.push((ci, stamp));
            }
        }
        match self.sync.push(ci, stamp, pending, now_ns) {
            Ok(ev) => self.events.extend(ev),
            Err(e) => out.push(FusionOut::Log(Log::warn("sync", format!("sync: {e}")))),
        }
    }

    /// Fuses the newest set completed since the last poll (skipping older ones) and reports
    /// cameras that went silent or came back; checks the synchronizer's timeouts every 20 ms.
    pub fn poll(&mut self, now_ns: i64, out: &mut Vec<FusionOut>) {
        out.extend(self.startup_logs.drain(..).map(FusionOut::Log));
        if now_ns - self.last_sync_poll_ns >= SYNC_POLL_NS {
            self.last_sync_poll_ns = now_ns;
            let ev = self.sync.poll(now_ns);
            self.events.extend(ev);
        }
        let events = std::mem::take(&mut self.events);
        let newest = events.iter().rposition(|e| matches!(e, SyncEvent::Set(_)));
        for (i, ev) in events.into_iter().enumerate() {
            match ev {
                SyncEvent::Set(set) => {
                    self.sets += 1;
                    if Some(i) == newest {
                        self.fuse(set, now_ns, out);
                    } else {
                        self.skipped += 1;
                    }
                }
                SyncEvent::CameraSilent {
                    camera,
                    silent_for_s,
                } => {
                    let what = if self.cfg.sync.continue_without_silent {
                        "fusing the other cameras without it"
                    } else {
                        "waiting for it (sync.continue_without_silent is false)"
                    };
                    let text = format!(
                        "camera `{}` silent for {silent_for_s:.1} s: {what}",
                        self.camera_name(camera)
                    );
                    out.push(FusionOut::Log(Log {
                        always: true,
                        ..Log::warn("camera_silent", text)
                    }));
                }
                SyncEvent::CameraResumed { camera } => out.push(FusionOut::Log(Log::info(
                    format!("camera `{}` resumed", self.camera_name(camera)),
                ))),
            }
        }
    }

    fn camera_name(&self, i: usize) -> &str {
        self.cams.get(i).map(|c| c.name.as_str()).unwrap_or("?")
    }

    fn fuse(
        &mut self,
        set: twinloop_fusion::SyncedSet<Pending>,
        now_ns: i64,
        out: &mut Vec<FusionOut>,
    ) {
        let set_at = Instant::now();
        let (ids, frames): (Vec<(usize, i64)>, Vec<CameraFrame<'_>>) = set
            .frames
            .iter()
            .filter_map(|(ci, stamp, p)| Some(((*ci, *stamp), p.frame(*stamp).ok()?)))
            .unzip();
        if let Some(r) = self.robot.as_mut() {
            let problem = match self.joints.pose_at(set.stamp_ns, r, &mut self.shapes) {
                Ok(true) => None,
                Ok(false) => {
                    Some("self-filter: no joint state yet, the arm is not filtered out".into())
                }
                Err(e) => Some(format!("self-filter: {e}")),
            };
            if let Some(text) = problem {
                out.push(FusionOut::Log(Log::warn("self_filter", text)));
            }
        }
        let shapes: &[RobotShape] = if self.robot.is_some() {
            &self.shapes
        } else {
            &[]
        };
        let reuse = self.streamed.take().filter(|s| {
            s.posed == self.joints.posed()
                && ids.starts_with(&s.frames)
                && self.pipeline.frames_added() == s.frames.len()
        });
        let streamed_frames = reuse.as_ref().map_or(0, |s| s.frames.len());
        let result = if reuse.is_some() {
            for f in &frames[streamed_frames..] {
                self.pipeline.add(f);
            }
            self.pipeline.finish()
        } else {
            self.pipeline.run(&frames, shapes)
        };
        let cloud = match result {
            Ok(c) => c,
            Err(e) => {
                let text = format!("no cloud for the set at {} ns: {e}", set.stamp_ns);
                out.push(FusionOut::Log(Log::warn("fusion", text)));
                return;
            }
        };
        let layout = cloud.pack_pointcloud2(&mut self.cloud_data);
        out.push(FusionOut::Cloud(PointCloud2 {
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
            data: self.cloud_data.clone(),
            is_dense: layout.is_dense,
        }));
        self.published += 1;
        if self.cfg.publish_timing {
            let t = self.pipeline.timings();
            let ms = |d: std::time::Duration| d.as_secs_f64() * 1e3;
            out.push(FusionOut::Timing(FusionTiming {
                stamp: Time::from_nanos(set.stamp_ns),
                latency_ms: (now_ns - set.stamp_ns) as f64 * 1e-6,
                cameras: set
                    .frames
                    .iter()
                    .map(|(i, _, _)| self.camera_name(*i).to_string())
                    .collect(),
                partial: set.partial,
                self_filter_setup_ms: ms(t.self_filter_setup),
                project_voxelize_ms: ms(t.project_voxelize),
                voxel_finish_ms: ms(t.voxel_finish),
                fps_ms: ms(t.fps),
                total_ms: ms(t.total),
                sets: self.sets,
                published: self.published,
                skipped_stale: self.skipped,
                streamed_frames: streamed_frames as u64,
                set_to_publish_ms: ms(set_at.elapsed()),
                received_ms: set
                    .frames
                    .iter()
                    .map(|(_, stamp, p)| (p.received_ns - stamp) as f64 * 1e-6)
                    .collect(),
            }));
        }
    }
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
        assert_eq!(ok.camera_topics()[0][0], camera::color("top"));
    }

    #[test]
    fn pairs_by_stamp_and_drops_older_unpaired_images() {
        let mut colors: VecDeque<Image> = [100, 200, 300].map(image).into();
        let mut depths: VecDeque<Image> = [150, 300].map(image).into();
        let pair = take_pair(&mut colors, &mut depths, 10).unwrap();
        assert_eq!(pair.0.header.stamp.as_nanos(), 300);
        assert_eq!(pair.1.header.stamp.as_nanos(), 300);
        assert!(colors.is_empty() && depths.is_empty());
        let mut colors: VecDeque<Image> = [100].map(image).into();
        let mut depths: VecDeque<Image> = [105].map(image).into();
        assert!(take_pair(&mut colors, &mut depths, 4).is_none());
        assert!(take_pair(&mut colors, &mut depths, 5).is_some());
    }

    #[test]
    fn bad_images_are_dropped_with_a_line() {
        let mut f = FusionNode::new(FusionNodeConfig::default(), 0).unwrap();
        let mut out = vec![];
        f.on(FusionIn::Color(0, image(5)), 0, &mut out);
        f.on(FusionIn::Depth(9, image(5)), 0, &mut out);
        f.poll(1_000_000_000, &mut out);
        let logs: Vec<&Log> = out
            .iter()
            .filter_map(|o| match o {
                FusionOut::Log(l) => Some(l),
                _ => None,
            })
            .collect();
        assert!(
            logs.iter().any(|l| l.key.starts_with("top/false/")),
            "{logs:?}"
        );
        assert!(!out.iter().any(|o| matches!(o, FusionOut::Cloud(_))));
    }
}
