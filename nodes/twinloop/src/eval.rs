//! `twinloop eval`: closed-loop episodes through the real nodes (twin -> fusion -> policy ->
//! controller, the demo's machinery without the recorder); prints the success rate with a 95 %
//! Wilson interval, per object family, and writes a summary JSON.

use crate::demo::core::{self, EpisodeResult, LoopOptions, Outcome, Tally};
use crate::demo::{self, plan, RunConfig};
use anyhow::{bail, Context as _, Result};
use clap::Args;
use std::fmt::Write as _;
use std::path::PathBuf;
use twinloop_runtime::RosArgs;
use twinloop_twin::{Split, Task};

#[derive(Args)]
pub struct EvalArgs {
    /// `expert`, `student` or a policy package directory.
    #[arg(long)]
    policy: String,
    #[arg(long, default_value = "open_drawer", value_parser = plan::parse_task)]
    task: Task,
    #[arg(long, default_value = "heldout_inter", value_parser = plan::parse_split)]
    split: Split,
    #[arg(long, default_value_t = 20, value_parser = plan::parse_episodes)]
    episodes: usize,
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Write the summary here (JSON).
    #[arg(long)]
    json: Option<PathBuf>,
    #[arg(long = "episode-timeout-s", default_value_t = 40.0, value_parser = plan::parse_timeout_s)]
    episode_timeout_s: f64,
    /// Camera rate [default: the policy's control rate when it reads the fused cloud, else 0:
    /// cameras off, since the expert reads only the part state].
    #[arg(long = "camera-hz", value_parser = plan::parse_camera_hz)]
    camera_hz: Option<f64>,
    /// Camera resolution, WIDTHxHEIGHT [default: the policy manifest's `camera_px`, the one
    /// its training clouds were rendered at, else the launch file's].
    #[arg(long = "camera-px", value_parser = parse_px)]
    camera_px: Option<[u32; 2]>,
    #[arg(long, default_value = "assets/launch/sim.yaml")]
    launch: PathBuf,
    /// Whose `task_success` / `task_progress` judge an episode: `/twin`, or a real cell's own
    /// scoring namespace (the twin's progress is then compared with it, per episode).
    #[arg(long, default_value = "/twin")]
    judge: String,
    /// A std_srvs/Trigger service that sets the real cell up before each episode (arm home,
    /// part closed), called before the twin's reset.
    #[arg(long = "cell-reset")]
    cell_reset: Option<String>,
    /// Launch arguments on top of the episode's, NAME:=VALUE (repeatable; names the launch
    /// file declares).
    #[arg(long = "arg", value_parser = parse_launch_arg)]
    launch_args: Vec<(String, String)>,
    /// Node logs.
    #[arg(long = "log", default_value = "bags/eval.log")]
    log: PathBuf,
    #[arg(long, short)]
    verbose: bool,
}

fn parse_px(s: &str) -> Result<[u32; 2], String> {
    let bad = || format!("expected WIDTHxHEIGHT (16-4096 px each, e.g. 640x480), got {s:?}");
    let (w, h) = s.split_once('x').ok_or_else(bad)?;
    let px = [w.parse().map_err(|_| bad())?, h.parse().map_err(|_| bad())?];
    if px
        .iter()
        .all(|v| twinloop_policy::manifest::CAMERA_PX.contains(v))
    {
        Ok(px)
    } else {
        Err(bad())
    }
}

fn parse_launch_arg(s: &str) -> Result<(String, String), String> {
    match s.split_once(":=") {
        Some((k, v)) if !k.is_empty() => Ok((k.into(), v.into())),
        _ => Err(format!("expected NAME:=VALUE, got {s:?}")),
    }
}

fn json_str(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

fn json_num(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.6}")
    } else {
        "null".into()
    }
}

fn tally_json(t: &Tally) -> String {
    let (lo, hi) = t.interval95();
    format!(
        "{{\"successes\":{},\"episodes\":{},\"rate\":{},\"ci95\":[{},{}]}}",
        t.successes,
        t.trials,
        json_num(t.rate()),
        json_num(lo),
        json_num(hi)
    )
}

pub struct SummaryInput<'a> {
    pub policy: &'a str,
    pub task: &'a str,
    pub split: &'a str,
    pub seed: u64,
    pub camera_hz: f64,
    /// None: the launch file's default.
    pub camera_px: Option<[u32; 2]>,
    pub results: &'a [EpisodeResult],
    pub latency_ms: &'a [f64],
    pub wall_s: f64,
}

pub fn summary_json(s: &SummaryInput) -> String {
    let overall = core::overall(s.results);
    let families = core::by_family(s.results);
    let mut out = String::from("{");
    let _ = write!(
        out,
        "\"policy\":{},\"task\":{},\"split\":{},\"seed\":{},\"camera_hz\":{},\"camera_px\":{},\"wall_s\":{},",
        json_str(s.policy),
        json_str(s.task),
        json_str(s.split),
        s.seed,
        json_num(s.camera_hz),
        s.camera_px.map_or("null".into(), |[w, h]| format!("[{w},{h}]")),
        json_num(s.wall_s)
    );
    let _ = write!(out, "\"overall\":{},\"families\":{{", tally_json(&overall));
    let fam: Vec<String> = families
        .iter()
        .map(|(f, t)| format!("{}:{}", json_str(f), tally_json(t)))
        .collect();
    out.push_str(&fam.join(","));
    out.push_str("},");
    let lat = |q| core::percentile(s.latency_ms, q).map_or("null".into(), json_num);
    let _ = write!(
        out,
        "\"loop_latency_ms\":{{\"p50\":{},\"p99\":{},\"samples\":{}}},\"episodes\":[",
        lat(50.0),
        lat(99.0),
        s.latency_ms.len()
    );
    let eps: Vec<String> = s
        .results
        .iter()
        .map(|r| {
            let (outcome, error) = match &r.outcome {
                Outcome::Success => ("success", None),
                Outcome::Timeout => ("timeout", None),
                Outcome::Error(e) => ("error", Some(e.as_str())),
                Outcome::Interrupted => ("interrupted", None),
            };
            format!(
                "{{\"object\":{},\"object_index\":{},\"family\":{},\"seed\":{},\"outcome\":{},\"time_s\":{},\"max_progress\":{},\"halts\":[{}],\"state_error\":{}{}}}",
                json_str(&r.plan.object_id),
                r.plan.object_index,
                json_str(&r.plan.family),
                r.plan.seed,
                json_str(outcome),
                json_num(r.time_s),
                json_num(r.max_progress),
                r.halts.iter().map(|h| json_str(h)).collect::<Vec<_>>().join(","),
                r.state_error.map_or("null".into(), |(max, last)| format!(
                    "{{\"max\":{},\"final\":{}}}",
                    json_num(max),
                    json_num(last)
                )),
                error.map(|e| format!(",\"error\":{}", json_str(e))).unwrap_or_default()
            )
        })
        .collect();
    out.push_str(&eps.join(","));
    out.push_str("]}");
    out
}

/// The twin's part state against the judge's, over the episodes that measured it.
fn state_error_line(results: &[EpisodeResult], unit: &str) -> Option<String> {
    let (max, last): (Vec<f64>, Vec<f64>) = results.iter().filter_map(|r| r.state_error).unzip();
    let n = last.len();
    let p = |v: &[f64], q| core::percentile(v, q).unwrap_or(f64::NAN);
    (n > 0).then(|| {
        format!(
            "twin vs judge, part state error: at the end median {:.4} {unit}, p90 {:.4}; worst during an episode median {:.4}, max {:.4} ({n} episodes)",
            p(&last, 50.0),
            p(&last, 90.0),
            p(&max, 50.0),
            p(&max, 100.0)
        )
    })
}

fn pct(x: f64) -> String {
    format!("{:.1} %", 100.0 * x)
}

pub fn run(args: EvalArgs, _ros: RosArgs) -> Result<()> {
    let (policy_dir, _) = demo::resolve_policy(Some(&args.policy))?;
    let mut needs = demo::policy_needs(&policy_dir)?;
    if args.camera_px.is_some() {
        needs.camera_px = args.camera_px;
    }
    let camera_hz = match args.camera_hz {
        Some(hz) => hz,
        None if needs.reads_points => needs.control_hz.min(120.0),
        None => 0.0,
    };
    let assets = twinloop_twin::objects::default_assets_dir();
    let (split, task) = (args.split, args.task);
    let plans = plan::plan_episodes(&assets, split, task, args.episodes, args.seed)
        .map_err(|e| anyhow::anyhow!(e))?;
    let first = plans.first().context("no episode planned")?;
    let launch_file = demo::find(&args.launch);
    let mut overrides = demo::episode_overrides(&policy_dir, first, camera_hz, &needs);
    overrides.insert("record".into(), "false".into());
    let declared = crate::launch::spec::declared_args(&launch_file)?;
    overrides.retain(|k, _| declared.contains(k));
    for (k, v) in &args.launch_args {
        if !declared.contains(k) {
            bail!(
                "--arg {k}: {} declares no such argument",
                launch_file.display()
            );
        }
        overrides.insert(k.clone(), v.clone());
    }
    let unit = plan::progress_unit(task);
    println!(
        "twinloop eval: {} x {} on {}, policy {}, seed {}, cameras {}{}{}",
        plans.len(),
        plan::task_name(task),
        split.name(),
        policy_dir.display(),
        args.seed,
        if camera_hz > 0.0 {
            format!("{camera_hz} Hz")
        } else {
            "off (the policy reads no points)".into()
        },
        match needs.camera_px {
            Some([w, h]) if camera_hz > 0.0 => format!(" at {w}x{h}"),
            _ => String::new(),
        },
        match needs.self_filter {
            Some(true) => ", fusion self-filter on (the policy's manifest)",
            Some(false) => ", fusion self-filter off: the policy sees the arm (its manifest)",
            None => "",
        }
    );
    let cfg = RunConfig {
        launch_file,
        overrides,
        log_file: args.log.clone(),
        verbose: args.verbose,
        plans,
        loop_opts: LoopOptions {
            episode_timeout_s: args.episode_timeout_s,
            progress_every_s: 10.0,
            poll_s: 0.05,
        },
        startup_timeout_s: 90.0,
        recorded_topics: vec![],
        names: crate::demo::cell::CellNames {
            judge: args.judge.clone(),
            cell_reset: args.cell_reset.clone(),
            ..Default::default()
        },
    };
    let out = demo::run_session(&cfg, &mut |e| demo::print_event(e, unit))?;
    if let Some(e) = &out.startup_error {
        bail!("the loop never ran: {e} (node log {})", args.log.display());
    }
    let overall = core::overall(&out.results);
    let (lo, hi) = overall.interval95();
    println!();
    println!(
        "success {}/{} = {} (95 % Wilson interval {} - {}) on {} {}, policy {}",
        overall.successes,
        overall.trials,
        pct(overall.rate()),
        pct(lo),
        pct(hi),
        split.name(),
        plan::task_name(task),
        policy_dir.display()
    );
    for (family, t) in core::by_family(&out.results) {
        let (lo, hi) = t.interval95();
        println!(
            "  {family:<18} {}/{} = {} ({} - {})",
            t.successes,
            t.trials,
            pct(t.rate()),
            pct(lo),
            pct(hi)
        );
    }
    println!(
        "loop latency (sensor stamp -> policy target received): {}",
        demo::latency_line(&out.latency_ms)
    );
    let halted = out.results.iter().filter(|r| !r.halts.is_empty()).count();
    println!(
        "controller halts: {} in {halted} of {} episodes",
        out.results.iter().map(|r| r.halts.len()).sum::<usize>(),
        out.results.len()
    );
    if let Some(line) = state_error_line(&out.results, unit) {
        println!("{line}");
    }
    let json = summary_json(&SummaryInput {
        policy: &policy_dir.display().to_string(),
        task: plan::task_name(task),
        split: split.name(),
        seed: args.seed,
        camera_hz,
        camera_px: needs.camera_px,
        results: &out.results,
        latency_ms: &out.latency_ms,
        wall_s: out.wall_s,
    });
    if let Some(path) = &args.json {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir)?;
        }
        std::fs::write(path, json + "\n").with_context(|| format!("writing {}", path.display()))?;
        println!("summary: {}", path.display());
    }
    if twinloop_runtime::shutdown_requested() {
        std::process::exit(130); // stopped by Ctrl-C: the shell's 128 + SIGINT
    }
    if out.results.len() < cfg.plans.len() {
        std::process::exit(1);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn camera_px_parses_width_x_height() {
        assert_eq!(parse_px("320x240"), Ok([320, 240]));
        for bad in [
            "320",
            "320x",
            "x240",
            "320x240x1",
            "8x8",
            "-1x240",
            "320 x 240",
        ] {
            let e = parse_px(bad).unwrap_err();
            assert!(e.contains("WIDTHxHEIGHT"), "{bad}: {e}");
        }
    }

    #[test]
    fn summary_json_is_valid_and_complete() {
        let plan = |f: &str| core::EpisodePlan {
            split: "heldout_inter".into(),
            object_index: 3,
            seed: 1,
            task: "open_drawer".into(),
            object_id: "heldout_inter_003".into(),
            family: f.into(),
        };
        let results = vec![
            EpisodeResult {
                state_error: None,
                halts: vec![],
                plan: plan("drawer_line"),
                outcome: Outcome::Success,
                time_s: 9.5,
                max_progress: 0.21,
            },
            EpisodeResult {
                state_error: None,
                halts: vec![],
                plan: plan("door_over_drawer"),
                outcome: Outcome::Error("reset \"failed\"\n".into()),
                time_s: 0.0,
                max_progress: f64::NAN,
            },
        ];
        let j = summary_json(&SummaryInput {
            policy: "policies/expert",
            task: "open_drawer",
            split: "heldout_inter",
            seed: 1,
            camera_hz: 0.0,
            camera_px: None,
            results: &results,
            latency_ms: &[1.0, 2.0],
            wall_s: 12.0,
        });
        let v: serde_yaml::Value = serde_yaml::from_str(&j).expect("JSON is YAML");
        assert_eq!(v["overall"]["successes"].as_u64(), Some(1));
        assert_eq!(v["overall"]["episodes"].as_u64(), Some(1));
        assert_eq!(v["families"]["drawer_line"]["episodes"].as_u64(), Some(1));
        assert_eq!(
            v["episodes"][1]["error"].as_str(),
            Some("reset \"failed\"\n")
        );
        assert!(v["episodes"][1]["max_progress"].is_null());
        assert_eq!(v["loop_latency_ms"]["samples"].as_u64(), Some(2));
        assert!(v["camera_px"].is_null(), "the launch file's default");
    }
}
