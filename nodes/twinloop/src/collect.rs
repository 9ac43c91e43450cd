//! Data collection and closed-loop evaluation for the point-cloud student, in the twin core.
//!
//! Each policy step renders the twin's three cameras (the twin node's PartManip rig around the
//! point indicator), fuses them with the fusion core (`twinloop_fusion`, default config as the
//! fusion node), builds the student's input tensors with `PolicyRunner::build_inputs` of the
//! student package (so the tensors are exactly what the runner feeds), and asks the expert
//! for its action in the same state (the label). Either the expert or the student acts.
//!
//! ```text
//! twinloop collect --student DIR [--expert DIR] [--act expert|student|goal] [--label carrot|goal]
//!         [--split S] [--task T]
//!         [--episodes N] [--seed0 S] [--object0 K] [--out DIR] [--width W --height H]
//!         [--duration S] [--record-every K] [--render-threads T] [--latency-ms L] [--stats]
//!         [--trace] [--height-jitter-m H]
//! ```
//!
//! `--out DIR` writes `DIR/steps.f32` (one row per recorded step: the inputs in model order,
//! then the label `[delta position (3, obs scale), delta rotation axis-angle (3), gripper
//! width (1)]`, then the episode index) and `DIR/meta.json` (row layout, episodes). Without
//! `--out` it only evaluates. One JSON line per episode on stdout, a summary at the end.
//! `--trace` prints one JSON line per policy step on stderr (TCP, the acting target and the
//! expert's goal relative to the indicator, widths, the expert's phase, the controller's hold
//! reasons since the last step): where an episode went wrong.
//! `--stats` instead compares fused-cloud statistics at `--width x --height` against 640x480.

use twinloop_graph::core_loop as common;
use twinloop_graph::twin::drive::{arm_trajectory, ArmDrive};

use nalgebra::{Isometry3, UnitQuaternion};
use std::io::Write;
use twinloop_fusion::{
    validate_camera_info, validate_color, validate_depth, CameraFrame, Cloud, FusionConfig,
    FusionPipeline, RawImage,
};
use twinloop_policy::action::clip;
use twinloop_policy::manifest::PolicyKind;
use twinloop_policy::{Action, CloudRef, JointObs, Observation, Phase, PolicyRunner};
use twinloop_robot::{ArmTick, ControllerConfig, ControllerCore};
use twinloop_twin::camera::{default_rig, CameraConfig, Intrinsics, RgbdFrame};
use twinloop_twin::objects::OBJECTS_PER_SPLIT;
use twinloop_twin::{EpisodeSpec, Split, Task, World, WorldConfig};

const LABEL_LEN: usize = 7;

/// Who moves the arm.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Acting {
    Expert,
    Student,
    /// The expert's phase goal, clipped as the student's manifest clips its output and at the
    /// student's rate: what a perfect waypoint student would do.
    Goal,
}

impl Acting {
    fn name(self) -> &'static str {
        match self {
            Acting::Expert => "expert",
            Acting::Student => "student",
            Acting::Goal => "goal",
        }
    }
}

struct Args {
    student: String,
    expert: String,
    acting: Acting,
    /// Label with the expert's phase goal instead of its carrot.
    label_goal: bool,
    split: Split,
    task: Task,
    episodes: usize,
    seed0: u64,
    object0: usize,
    out: Option<String>,
    width: u32,
    height: u32,
    duration_s: f64,
    record_every: usize,
    render_threads: usize,
    /// Sense-to-act latency: the cloud is rendered at a policy tick, and the policy decides
    /// (joints read, expert labels, target sent) this much sim time later, as in the nodes.
    latency_s: f64,
    /// The twin's `height_jitter_m`: objects lifted on a plinth by up to this much.
    height_jitter_m: f64,
    stats: bool,
    trace: bool,
}

/// `twinloop collect`: demonstrations and closed-loop evaluation in the twin core.
#[derive(clap::Args)]
pub struct CollectArgs {
    /// The student's package: its manifest builds the recorded inputs (and it acts with
    /// `--act student`).
    #[arg(long)]
    student: String,
    /// The expert's package [default: the repository's policies/expert].
    #[arg(long)]
    expert: Option<String>,
    /// Who moves the arm: expert, student, or goal (the expert's phase goal, clipped as the
    /// student's manifest clips its output).
    #[arg(long, default_value = "expert")]
    act: String,
    /// The label: the expert's carrot, or its phase goal.
    #[arg(long, default_value = "carrot")]
    label: String,
    #[arg(long, default_value = "train")]
    split: String,
    #[arg(long, default_value = "open_drawer")]
    task: String,
    #[arg(long, default_value_t = 10)]
    episodes: usize,
    /// Episode e gets placement seed SEED0 + e.
    #[arg(long, default_value_t = 0)]
    seed0: u64,
    /// The first object index of the split.
    #[arg(long, default_value_t = 0)]
    object0: usize,
    /// Write DIR/steps.f32 and DIR/meta.json (without it, only evaluate).
    #[arg(long)]
    out: Option<String>,
    #[arg(long, default_value_t = 640)]
    width: u32,
    #[arg(long, default_value_t = 480)]
    height: u32,
    /// Episode length, sim seconds.
    #[arg(long, default_value_t = 14.0)]
    duration: f64,
    /// Record every k-th policy step.
    #[arg(long = "record-every", default_value_t = 1)]
    record_every: usize,
    #[arg(long = "render-threads", default_value_t = 1)]
    render_threads: usize,
    /// Sense-to-act latency, sim ms (the cloud rendered at a policy tick, the action taken
    /// this much later, as through the nodes).
    #[arg(long = "latency-ms", default_value_t = 0.0)]
    latency_ms: f64,
    /// Objects lifted on a plinth by up to this much (the twin's `height_jitter_m`).
    #[arg(long = "height-jitter-m", default_value_t = 0.0)]
    height_jitter_m: f64,
    /// Compare fused-cloud statistics at --width x --height against 640x480 instead.
    #[arg(long)]
    stats: bool,
    /// One JSON line per policy step on stderr: where an episode went wrong.
    #[arg(long)]
    trace: bool,
}

fn parse_args(c: CollectArgs) -> Result<Args, String> {
    let acting = match c.act.as_str() {
        "student" => Acting::Student,
        "expert" => Acting::Expert,
        "goal" => Acting::Goal,
        v => return Err(format!("--act is expert, student or goal, got {v:?}")),
    };
    let label_goal = match c.label.as_str() {
        "goal" => true,
        "carrot" => false,
        v => return Err(format!("--label is carrot or goal, got {v:?}")),
    };
    let a = Args {
        student: c.student,
        expert: c
            .expert
            .unwrap_or_else(|| common::expert_dir().to_string_lossy().into_owned()),
        acting,
        label_goal,
        split: Split::parse(&c.split).map_err(|e| e.to_string())?,
        task: Task::parse(&c.task).map_err(|e| e.to_string())?,
        episodes: c.episodes,
        seed0: c.seed0,
        object0: c.object0,
        out: c.out,
        width: c.width,
        height: c.height,
        duration_s: c.duration,
        record_every: c.record_every,
        render_threads: c.render_threads,
        latency_s: c.latency_ms / 1e3,
        height_jitter_m: c.height_jitter_m,
        stats: c.stats,
        trace: c.trace,
    };
    if a.record_every == 0 || a.render_threads == 0 || a.width == 0 || a.height == 0 {
        return Err("--record-every, --render-threads, --width, --height must be >= 1".into());
    }
    if !(a.latency_s.is_finite() && a.latency_s >= 0.0) {
        return Err("--latency-ms must be >= 0".into());
    }
    Ok(a)
}

/// Renders the rig and fuses it as the fusion node does (default config, no self-filter).
struct Eyes {
    rig: Vec<CameraConfig>,
    fusion: FusionPipeline,
    threads: usize,
}

impl Eyes {
    fn new(indicator: [f64; 3], w: u32, h: u32, threads: usize) -> Result<Eyes, String> {
        Ok(Eyes {
            rig: default_rig(indicator, Intrinsics::realsense(w, h)),
            fusion: FusionPipeline::new(FusionConfig::default()).map_err(|e| e.to_string())?,
            threads,
        })
    }

    fn cloud(&mut self, world: &World, stamp_ns: i64) -> Result<&Cloud, String> {
        let frames: Vec<RgbdFrame> = world
            .render_cameras(&self.rig, self.threads)
            .map_err(|e| e.to_string())?;
        let depth_bytes: Vec<Vec<u8>> = frames
            .iter()
            .map(|f| f.depth_mm.iter().flat_map(|d| d.to_le_bytes()).collect())
            .collect();
        let mut cams = Vec::with_capacity(frames.len());
        for ((f, d), c) in frames.iter().zip(&depth_bytes).zip(&self.rig) {
            let frame_id = "optical";
            let raw = |encoding, bpp: u32, data| RawImage {
                width: f.width,
                height: f.height,
                encoding,
                is_bigendian: 0,
                step: f.width * bpp,
                data,
                frame_id,
            };
            let depth = validate_depth(&raw("16UC1", 2, d)).map_err(|e| e.to_string())?;
            let color = validate_color(&raw("rgb8", 3, &f.rgb)).map_err(|e| e.to_string())?;
            let info = validate_camera_info(f.width, f.height, &c.intrinsics.k(), frame_id)
                .map_err(|e| e.to_string())?;
            cams.push(
                CameraFrame::new(depth, color, info, c.pose(), stamp_ns)
                    .map_err(|e| e.to_string())?,
            );
        }
        self.fusion.run(&cams, &[]).map_err(|e| e.to_string())
    }
}

/// The expert's action as the student's output: delta from the current TCP (rotation on the
/// left, as `decode` applies it) and the gripper width.
fn label(a: &Action, tcp: &Isometry3<f64>, scale: f64) -> [f32; LABEL_LEN] {
    let dp = (a.tcp_target.translation.vector - tcp.translation.vector) * scale;
    let dr: UnitQuaternion<f64> = a.tcp_target.rotation * tcp.rotation.inverse();
    let r = dr.scaled_axis();
    [
        dp.x as f32,
        dp.y as f32,
        dp.z as f32,
        r.x as f32,
        r.y as f32,
        r.z as f32,
        a.gripper_width_m as f32,
    ]
}

struct EpisodeOut {
    object_id: String,
    success: bool,
    blow_up: Option<String>,
    progress: f64,
    steps: usize,
    recorded: usize,
    sim_s: f64,
}

#[allow(clippy::too_many_arguments)]
fn run_episode(
    a: &Args,
    world: &mut World,
    expert: &mut PolicyRunner,
    student: &mut PolicyRunner,
    spec: EpisodeSpec,
    episode: usize,
    rows: &mut Option<std::io::BufWriter<std::fs::File>>,
) -> Result<Option<EpisodeOut>, String> {
    let info = match world.reset(spec.clone()) {
        Ok(i) => i,
        Err(twinloop_twin::TwinError::Config(m)) if m.contains("has no") => return Ok(None),
        Err(e) => return Err(e.to_string()),
    };
    expert.reset();
    student.reset();
    let mut eyes = Eyes::new(info.point_indicator_m, a.width, a.height, a.render_threads)?;
    let mut ctl = ControllerCore::new(ControllerConfig::default()).map_err(|e| e.to_string())?;
    let mut arm = ArmDrive::new(ctl.joint_names(), world);
    let scale = student.manifest().observation.position_scale;
    let dt = 0.01;
    let period = match a.acting {
        Acting::Expert => expert.period_s(),
        Acting::Student | Acting::Goal => student.period_s(),
    };
    let policy_every = (period / dt).round().max(1.0) as usize;
    let steps = (a.duration_s / dt).round() as usize;
    let (mut policy_steps, mut recorded) = (0usize, 0usize);
    let mut blow_up = None;
    let mut t = 0.0;
    let latency_steps = (a.latency_s / dt).round() as usize;
    // Clouds sensed at policy ticks, each with the step at which the policy decides on it (a
    // queue: in the nodes on a loaded machine the loop's latency spans several periods).
    type Sensed = Option<(Vec<[f32; 3]>, Vec<[u8; 3]>)>;
    let mut pending: std::collections::VecDeque<(usize, f64, Sensed)> = Default::default();
    let mut holds: Vec<String> = vec![];
    for k in 0..steps {
        t = k as f64 * dt;
        let js = world.robot_joint_state();
        ctl.on_joint_state(t, &js.names, &js.position)
            .map_err(|e| e.to_string())?;
        let record = rows.is_some() && policy_steps % a.record_every == 0;
        let need_cloud = a.acting == Acting::Student || record;
        if k % policy_every == 0 {
            let cloud = if need_cloud {
                let c = eyes.cloud(world, (t * 1e9) as i64)?;
                Some((c.points.clone(), c.colors.clone()))
            } else {
                None
            };
            pending.push_back((k + latency_steps, t, cloud));
        }
        let due = pending.front().is_some_and(|(due, _, _)| *due == k);
        if let Some((_, sensed_s, cloud)) = due.then(|| pending.pop_front()).flatten() {
            let joints = JointObs {
                stamp_s: t,
                q: std::array::from_fn(|i| js.position[i]),
                qd: std::array::from_fn(|i| js.velocity[i]),
                gripper_width_m: world.gripper_width(),
            };
            let part = common::part_observation(world, t).ok_or("no part state")?;
            let obs = Observation {
                cloud: cloud.as_ref().map(|(xyz, rgb)| CloudRef {
                    stamp_s: sensed_s,
                    xyz_m: xyz,
                    rgb,
                }),
                joints: Some(joints),
                indicator_m: Some(info.point_indicator_m),
                part: Some(&part),
            };
            let expert_action = expert.step(&obs, t).map_err(|e| e.to_string())?;
            let tcp = student
                .builder()
                .robot(&obs, t)
                .map_err(|e| e.to_string())?
                .tcp;
            // The goal is recorded as it is (constant through a phase); acting on it clips it.
            let goal = match expert.expert_goal() {
                Some((tcp_target, gripper_width_m)) => Action {
                    tcp_target,
                    gripper_width_m,
                    clipped: false,
                },
                None => expert_action,
            };
            'step: {
                // Inputs the runner rejects (a cloud with no point in the crop): this step sends
                // nothing and records nothing, as the policy node publishes nothing.
                let inputs = if record {
                    match student.build_inputs(&obs, t) {
                        Ok(i) => i,
                        Err(e) => {
                            eprintln!("t {t:.2} s: policy inputs rejected, nothing sent: {e}");
                            break 'step;
                        }
                    }
                } else {
                    vec![]
                };
                if record {
                    let target = if a.label_goal { &goal } else { &expert_action };
                    let lab = label(target, &tcp, scale);
                    if let Some(w) = rows.as_mut() {
                        let mut row: Vec<f32> =
                            inputs.into_iter().flat_map(|(_, _, v)| v).collect();
                        row.extend_from_slice(&lab);
                        row.push(episode as f32);
                        let bytes: Vec<u8> = row.iter().flat_map(|v| v.to_le_bytes()).collect();
                        w.write_all(&bytes).map_err(|e| e.to_string())?;
                    }
                    recorded += 1;
                }
                let act = match a.acting {
                    Acting::Student => match student.step(&obs, t) {
                        Ok(act) => act,
                        Err(e) => {
                            eprintln!("t {t:.2} s: student step failed, nothing sent: {e}");
                            break 'step;
                        }
                    },
                    Acting::Goal => {
                        let c = &student.manifest().output.clip;
                        clip(goal.tcp_target, goal.gripper_width_m, &tcp, c)
                    }
                    Acting::Expert => expert_action,
                };
                policy_steps += 1;
                if a.trace {
                    let ind = nalgebra::Vector3::from(info.point_indicator_m);
                    let rel = |v: nalgebra::Vector3<f64>| {
                        let d = v - ind;
                        [d.x, d.y, d.z].map(|x| (x * 1e4).round() / 10.0)
                    };
                    eprintln!(
                        "{}",
                        serde_json::json!({
                            "t": (t * 100.0).round() / 100.0,
                            "tcp_mm": rel(tcp.translation.vector),
                            "act_mm": rel(act.tcp_target.translation.vector),
                            "goal_mm": rel(goal.tcp_target.translation.vector),
                            "act_deg_from_goal": (act.tcp_target.rotation.angle_to(&goal.tcp_target.rotation)).to_degrees().round(),
                            "tcp_deg_from_goal": (tcp.rotation.angle_to(&goal.tcp_target.rotation)).to_degrees().round(),
                            "width_mm": (world.gripper_width() * 1e3).round(),
                            "act_width_mm": (act.gripper_width_m * 1e3).round(),
                            "goal_width_mm": (goal.gripper_width_m * 1e3).round(),
                            "phase": format!("{:?}", expert.expert_phase()),
                            "progress": world.task_status().map(|s| (s.progress * 1e3).round() / 1e3),
                            "holds": std::mem::take(&mut holds),
                        })
                    );
                }
                let p = act.tcp_target.translation.vector;
                let r = act.tcp_target.rotation.coords;
                // As the policy node stamps it: a student's target carries its cloud's stamp, so
                // the controller's `command_timeout_s` counts the latency, as in the nodes.
                let stamp_s = if a.acting == Acting::Student {
                    sensed_s
                } else {
                    t
                };
                ctl.on_target(
                    stamp_s,
                    "panda_link0",
                    [p.x, p.y, p.z],
                    [r.x, r.y, r.z, r.w],
                )
                .map_err(|e| e.to_string())?;
                ctl.on_gripper(act.gripper_width_m)
                    .map_err(|e| e.to_string())?;
            }
        }
        let tick = ctl.tick(t);
        if a.trace {
            if let ArmTick::Hold(_, r) | ArmTick::Nothing(r) = &tick.arm {
                // The controller's reasons since the last policy step, each once.
                let r = r.to_string();
                if !holds.contains(&r) {
                    holds.push(r);
                }
            }
        }
        let now_ns = (t * 1e9).round() as i64;
        if let ArmTick::Command(p) | ArmTick::Hold(p, _) = &tick.arm {
            arm.command(&arm_trajectory(ctl.joint_names(), p), now_ns)
                .map_err(|e| format!("the arm's controller rejected a command: {e}"))?;
        }
        if let Some(g) = tick.gripper {
            world.set_gripper(g.width_m).map_err(|e| e.to_string())?;
        }
        let rep = arm.step(world, now_ns, dt);
        if let Some(b) = rep.blow_up {
            // The twin resets the episode after a blow-up: it ends here, as a failure.
            blow_up = Some(b.to_string());
            break;
        }
        let st = world.task_status().ok_or("no status")?;
        let acting_expert = a.acting == Acting::Expert;
        if st.success || (acting_expert && matches!(expert.expert_phase(), Some(Phase::Done))) {
            break;
        }
    }
    let st = world.task_status().ok_or("no status")?;
    Ok(Some(EpisodeOut {
        object_id: info.object_id,
        success: st.success && blow_up.is_none(),
        blow_up,
        progress: st.progress,
        steps: policy_steps,
        recorded,
        sim_s: t,
    }))
}

/// Fused-cloud statistics at the requested resolution against 640x480, for the same states.
fn cloud_stats(a: &Args, world: &mut World, expert: &mut PolicyRunner) -> Result<(), String> {
    let mut done = 0;
    let mut idx = a.object0;
    while done < a.episodes && idx < a.object0 + OBJECTS_PER_SPLIT * 4 {
        let spec = EpisodeSpec {
            split: a.split,
            object_index: idx % OBJECTS_PER_SPLIT,
            seed: a.seed0 + done as u64,
            task: a.task,
        };
        idx += 1;
        let info = match world.reset(spec) {
            Ok(i) => i,
            Err(twinloop_twin::TwinError::Config(m)) if m.contains("has no") => continue,
            Err(e) => return Err(e.to_string()),
        };
        expert.reset();
        // Let the expert move the arm towards the handle so the arm is in view.
        let mut ctl =
            ControllerCore::new(ControllerConfig::default()).map_err(|e| e.to_string())?;
        let mut arm = ArmDrive::new(ctl.joint_names(), world);
        for k in 0..150 {
            let t = k as f64 * 0.01;
            let js = world.robot_joint_state();
            ctl.on_joint_state(t, &js.names, &js.position)
                .map_err(|e| e.to_string())?;
            if k % 3 == 0 {
                let part = common::part_observation(world, t).ok_or("no part state")?;
                let obs = Observation {
                    cloud: None,
                    joints: Some(JointObs {
                        stamp_s: t,
                        q: std::array::from_fn(|i| js.position[i]),
                        qd: std::array::from_fn(|i| js.velocity[i]),
                        gripper_width_m: world.gripper_width(),
                    }),
                    indicator_m: Some(info.point_indicator_m),
                    part: Some(&part),
                };
                let act = expert.step(&obs, t).map_err(|e| e.to_string())?;
                let p = act.tcp_target.translation.vector;
                let r = act.tcp_target.rotation.coords;
                ctl.on_target(t, "panda_link0", [p.x, p.y, p.z], [r.x, r.y, r.z, r.w])
                    .map_err(|e| e.to_string())?;
            }
            let now_ns = (t * 1e9).round() as i64;
            if let ArmTick::Command(p) | ArmTick::Hold(p, _) = &ctl.tick(t).arm {
                arm.command(&arm_trajectory(ctl.joint_names(), p), now_ns)
                    .map_err(|e| format!("the arm's controller rejected a command: {e}"))?;
            }
            arm.step(world, now_ns, 0.01);
        }
        let mut full = Eyes::new(info.point_indicator_m, 640, 480, a.render_threads)?;
        let mut low = Eyes::new(info.point_indicator_m, a.width, a.height, a.render_threads)?;
        let t0 = std::time::Instant::now();
        let cf = full.cloud(world, 0)?.clone();
        let t_full = t0.elapsed().as_secs_f64();
        let t0 = std::time::Instant::now();
        let cl = low.cloud(world, 0)?.clone();
        let t_low = t0.elapsed().as_secs_f64();
        let ind = info.point_indicator_m;
        let summary = |c: &Cloud| {
            let n = c.points.len() as f64;
            let mut mean = [0.0; 3];
            for p in &c.points {
                for i in 0..3 {
                    mean[i] += p[i] as f64 / n;
                }
            }
            let mut sd = [0.0; 3];
            for p in &c.points {
                for i in 0..3 {
                    sd[i] += (p[i] as f64 - mean[i]).powi(2) / n;
                }
            }
            // Points within 10 cm of the indicator: how well the handle region is sampled.
            let near = c
                .points
                .iter()
                .filter(|p| (0..3).map(|i| (p[i] as f64 - ind[i]).powi(2)).sum::<f64>() < 0.01)
                .count();
            let rgb: f64 = c
                .colors
                .iter()
                .map(|q| q[0] as f64 + q[1] as f64 + q[2] as f64)
                .sum::<f64>()
                / (3.0 * n * 255.0);
            serde_json::json!({
                "kept": c.kept_points, "voxels": c.distinct_points, "coverage_mm": c.coverage_radius_m * 1e3,
                "mean_m": mean, "sd_m": sd.map(f64::sqrt), "near_indicator": near, "mean_rgb": rgb,
            })
        };
        let chamfer = |x: &Cloud, y: &Cloud| {
            let mut s = 0.0;
            for p in &x.points {
                let mut best = f32::MAX;
                for q in &y.points {
                    let d = (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2);
                    best = best.min(d);
                }
                s += (best as f64).sqrt();
            }
            s / x.points.len() as f64
        };
        println!(
            "{}",
            serde_json::json!({
                "object": info.object_id, "full": summary(&cf), "low": summary(&cl),
                "chamfer_low_to_full_mm": chamfer(&cl, &cf) * 1e3,
                "chamfer_full_to_low_mm": chamfer(&cf, &cl) * 1e3,
                "render_fuse_s": {"full": t_full, "low": t_low},
            })
        );
        done += 1;
    }
    Ok(())
}

pub fn run(args: CollectArgs) -> Result<(), String> {
    let a = parse_args(args)?;
    let cfg = WorldConfig {
        height_jitter_m: a.height_jitter_m,
        ..common::world_config(true)
    };
    let mut world = World::with_default_robot(cfg).map_err(|e| e.to_string())?;
    let mut expert = PolicyRunner::load(&a.expert).map_err(|e| format!("{}: {e}", a.expert))?;
    let mut student = PolicyRunner::load(&a.student).map_err(|e| format!("{}: {e}", a.student))?;
    if a.stats {
        return cloud_stats(&a, &mut world, &mut expert);
    }
    let mut rows = match &a.out {
        Some(dir) => {
            std::fs::create_dir_all(dir).map_err(|e| format!("{dir}: {e}"))?;
            let f = std::fs::File::create(format!("{dir}/steps.f32"))
                .map_err(|e| format!("{dir}: {e}"))?;
            Some(std::io::BufWriter::new(f))
        }
        None => None,
    };
    let wall = std::time::Instant::now();
    let mut episodes = vec![];
    let (mut idx, mut ok) = (a.object0, 0usize);
    while episodes.len() < a.episodes && idx < a.object0 + OBJECTS_PER_SPLIT * a.episodes.max(1) {
        let spec = EpisodeSpec {
            split: a.split,
            object_index: idx % OBJECTS_PER_SPLIT,
            seed: a.seed0 + episodes.len() as u64,
            task: a.task,
        };
        idx += 1;
        let e = episodes.len();
        let Some(r) = run_episode(
            &a,
            &mut world,
            &mut expert,
            &mut student,
            spec.clone(),
            e,
            &mut rows,
        )?
        else {
            continue;
        };
        ok += r.success as usize;
        let j = serde_json::json!({
            "episode": e, "split": a.split.name(), "object_index": spec.object_index, "seed": spec.seed,
            "object_id": r.object_id, "success": r.success, "progress": r.progress,
            "steps": r.steps, "recorded": r.recorded, "sim_s": r.sim_s, "blow_up": r.blow_up,
        });
        println!("{j}");
        episodes.push(j);
    }
    if let Some(mut w) = rows.take() {
        w.flush().map_err(|e| e.to_string())?;
    }
    let n = episodes.len();
    let wall_s = wall.elapsed().as_secs_f64();
    let summary = serde_json::json!({
        "split": a.split.name(), "task": format!("{:?}", a.task), "act": a.acting.name(),
        "episodes": n, "successes": ok, "success_rate": ok as f64 / n.max(1) as f64, "wall_s": wall_s,
    });
    eprintln!("{summary}");
    if let Some(dir) = &a.out {
        let specs = match &student.manifest().policy {
            PolicyKind::Onnx { inputs, .. } => inputs.clone(),
            PolicyKind::Expert(_) => return Err("--student must be an onnx package".into()),
        };
        let inputs: Vec<_> = specs
            .iter()
            .map(|i| serde_json::json!({"name": i.name, "shape": i.shape}))
            .collect();
        let row_len = specs
            .iter()
            .map(|i| i.shape.iter().product::<usize>())
            .sum::<usize>()
            + LABEL_LEN
            + 1;
        let meta = serde_json::json!({
            "inputs": inputs, "label": ["dx", "dy", "dz", "rx", "ry", "rz", "gripper_width_m"],
            "row_len": row_len,
            "episodes": episodes, "summary": summary,
            "camera": [a.width, a.height],
        });
        std::fs::write(format!("{dir}/meta.json"), meta.to_string())
            .map_err(|e| format!("{dir}: {e}"))?;
    }
    Ok(())
}
