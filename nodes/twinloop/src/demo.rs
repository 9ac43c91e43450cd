//! `twinloop demo`: the closed loop in one command. Launches `assets/launch/sim.yaml` (twin in
//! sim mode, fusion, the policy, the controller, an MCAP recorder), runs N open_drawer episodes
//! on held-out objects through the real nodes, prints progress and a summary, stops everything
//! and leaves the bag under `bags/`.
//!
//! The session machinery (launch in the background, the DDS cell, the episode loop) is shared
//! with `twinloop eval`.

pub mod cell;
pub mod core;
pub mod plan;

use crate::launch::{run as launch_run, spec as launch_spec, ProcessMode};
use anyhow::{bail, Context as _, Result};
use clap::Args;
use std::collections::BTreeMap;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use twinloop_runtime::RosArgs;
use twinloop_twin::{Split, Task};

use self::core::{EpisodeResult, Event, LoopOptions, Outcome};

pub use twinloop_common::find_in_repo as find;

/// `expert`, `student` or a package directory -> the directory, plus a notice when the
/// default student is missing and the expert stands in.
pub fn resolve_policy(choice: Option<&str>) -> Result<(PathBuf, Option<String>)> {
    let has_manifest = |d: &Path| d.join("policy.toml").is_file();
    match choice {
        None => {
            let student = find(Path::new("policies/student"));
            if has_manifest(&student) {
                Ok((student, None))
            } else {
                Ok((
                    find(Path::new("policies/expert")),
                    Some(
                        "policies/student has no policy.toml (not trained yet): using the scripted expert"
                            .into(),
                    ),
                ))
            }
        }
        Some("expert") => Ok((find(Path::new("policies/expert")), None)),
        Some("student") => {
            let d = find(Path::new("policies/student"));
            if !has_manifest(&d) {
                bail!(
                    "{} has no policy.toml: train the student first, or pass --policy expert",
                    d.display()
                );
            }
            Ok((d, None))
        }
        Some(dir) => {
            let d = find(Path::new(dir));
            if !has_manifest(&d) {
                bail!("--policy {dir}: {} has no policy.toml", d.display());
            }
            Ok((d, None))
        }
    }
}

/// Whether the policy reads the fused cloud (else the cameras only feed the bag).
pub struct PolicyNeeds {
    pub reads_points: bool,
    pub control_hz: f64,
    /// The fusion's `self_filter` the model was trained with (None: the launch file's default).
    pub self_filter: Option<bool>,
    /// The camera resolution its clouds were rendered at (None: the launch file's default).
    pub camera_px: Option<[u32; 2]>,
}

impl PolicyNeeds {
    /// Launch arguments that give the policy the cloud it was trained on: with or without the
    /// robot's own points, rendered at the same camera resolution.
    pub fn launch_overrides(&self) -> Vec<(String, String)> {
        let mut out = vec![];
        if let Some(on) = self.self_filter {
            out.push(("self_filter".into(), on.to_string()));
        }
        if let Some([w, h]) = self.camera_px {
            out.push(("camera_width_px".into(), w.to_string()));
            out.push(("camera_height_px".into(), h.to_string()));
        }
        out
    }
}

/// The launch arguments that start the cell on the `first` episode (the loop sets the later
/// ones itself) with the policy at `policy_dir`, the cameras at `camera_hz` and what the
/// policy needs.
pub fn episode_overrides(
    policy_dir: &Path,
    first: &core::EpisodePlan,
    camera_hz: f64,
    needs: &PolicyNeeds,
) -> BTreeMap<String, String> {
    let mut overrides: BTreeMap<String, String> = [
        ("policy", policy_dir.display().to_string()),
        ("split", first.split.clone()),
        ("object_index", first.object_index.to_string()),
        ("seed", first.seed.to_string()),
        ("task", first.task.clone()),
        ("camera_hz", format!("{camera_hz}")),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v))
    .collect();
    overrides.extend(needs.launch_overrides());
    overrides
}

pub fn policy_needs(dir: &Path) -> Result<PolicyNeeds> {
    let m = twinloop_policy::Manifest::from_dir(dir)
        .map_err(|e| anyhow::anyhow!("policy {}: {e}", dir.display()))?;
    Ok(PolicyNeeds {
        reads_points: m.points_input().is_some(),
        control_hz: m.control_rate_hz,
        self_filter: m.self_filter(),
        camera_px: m.camera_px(),
    })
}

/// A launch running on a background thread.
pub struct Session {
    stop: Arc<AtomicBool>,
    thread: Option<std::thread::JoinHandle<()>>,
    pub state: cell::LaunchState,
    /// The topics the launch's recorder has subscribed to (from its log lines).
    pub recorded: Arc<Mutex<std::collections::BTreeSet<String>>>,
}

pub struct SessionOptions {
    pub launch_file: PathBuf,
    pub overrides: BTreeMap<String, String>,
    /// Every node line goes here; errors are echoed to stderr.
    pub log_file: PathBuf,
    pub verbose: bool,
}

impl Session {
    pub fn start(opts: &SessionOptions) -> Result<Session> {
        let spec = launch_spec::load(&opts.launch_file, &opts.overrides)?;
        if let Some(dir) = opts.log_file.parent() {
            std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        }
        let log = std::fs::File::create(&opts.log_file)
            .with_context(|| format!("creating {}", opts.log_file.display()))?;
        let log = Mutex::new(std::io::BufWriter::new(log));
        let verbose = opts.verbose;
        let recorded: Arc<Mutex<std::collections::BTreeSet<String>>> = Arc::default();
        let recorder_saw = Arc::clone(&recorded);
        let sink: launch_run::LogSink = Arc::new(move |name, line, _err| {
            if name == twinloop_graph::interfaces::nodes::RECORDER {
                if let Some(topic) = subscribed_topic(line) {
                    recorder_saw
                        .lock()
                        .unwrap_or_else(|e| e.into_inner())
                        .insert(topic.to_string());
                }
            }
            {
                let mut f = log.lock().unwrap_or_else(|e| e.into_inner());
                let _ = writeln!(f, "[{name}] {line}");
                let _ = f.flush();
            }
            if verbose || name == "launch" || line.contains("[ERROR]") || line.contains("[FATAL]") {
                eprintln!("  [{name}] {line}");
            }
        });
        let run_opts = launch_run::RunOptions {
            exe: crate::launch::current_exe()?,
            sink,
            mode: ProcessMode::Separate,
        };
        let stop = Arc::new(AtomicBool::new(false));
        let state: cell::LaunchState = Arc::default();
        let (stop2, state2) = (Arc::clone(&stop), Arc::clone(&state));
        let thread = std::thread::Builder::new()
            .name("launch".into())
            .spawn(move || {
                let code = launch_run::run(&spec, &run_opts, &stop2);
                *state2.lock().unwrap_or_else(|e| e.into_inner()) = Some(code);
            })
            .context("launch thread")?;
        Ok(Session {
            stop,
            recorded,
            thread: Some(thread),
            state,
        })
    }

    /// Stops every node (SIGINT, then SIGTERM/SIGKILL after the grace) and waits.
    pub fn stop(&mut self) -> Option<i32> {
        self.stop.store(true, Ordering::SeqCst);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
        *self.state.lock().unwrap_or_else(|e| e.into_inner())
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        self.stop();
    }
}

/// Waits until the recorder has subscribed to every one of `topics`.
fn wait_for_recorder(
    session: &Session,
    dds: &mut cell::DdsCell,
    topics: &[String],
    timeout_s: f64,
) -> Result<(), String> {
    use self::core::Cell as _;
    eprintln!(
        "waiting for the recorder to subscribe to {} topics ...",
        topics.len()
    );
    let until = std::time::Instant::now() + std::time::Duration::from_secs_f64(timeout_s);
    loop {
        let missing: Vec<String> = {
            let have = session.recorded.lock().unwrap_or_else(|e| e.into_inner());
            topics
                .iter()
                .filter(|t| !have.contains(*t))
                .cloned()
                .collect()
        };
        if missing.is_empty() {
            return Ok(());
        }
        if std::time::Instant::now() > until {
            return Err(format!(
                "the recorder did not subscribe to {} within {timeout_s:.0} s (see the node log)",
                missing.join(", ")
            ));
        }
        if !dds.wait(0.05) {
            return Err(dds
                .failure()
                .unwrap_or_else(|| "stopped while starting".into()));
        }
    }
}

/// The topic of the recorder's "Subscribed to topic '/x' ..." line.
fn subscribed_topic(line: &str) -> Option<&str> {
    let rest = line.strip_prefix("Subscribed to topic '")?;
    rest.split('\'').next()
}

/// What both `demo` and `eval` run.
pub struct RunConfig {
    pub launch_file: PathBuf,
    pub overrides: BTreeMap<String, String>,
    pub log_file: PathBuf,
    pub verbose: bool,
    pub plans: Vec<core::EpisodePlan>,
    pub loop_opts: LoopOptions,
    pub startup_timeout_s: f64,
    /// What the launch's recorder records: the twin starts only once it has subscribed to all
    /// of them (the launch file's `twin_autostart:=false`). Empty: no recorder, no wait.
    pub recorded_topics: Vec<String>,
    /// The nodes it talks to and who judges an episode.
    pub names: cell::CellNames,
}

pub struct RunOutcome {
    pub results: Vec<EpisodeResult>,
    pub latency_ms: Vec<f64>,
    pub launch_code: Option<i32>,
    pub wall_s: f64,
    /// Set when the loop never started.
    pub startup_error: Option<String>,
}

pub fn run_session(cfg: &RunConfig, report: &mut dyn FnMut(Event)) -> Result<RunOutcome> {
    let t0 = std::time::Instant::now();
    let mut session = Session::start(&SessionOptions {
        launch_file: cfg.launch_file.clone(),
        overrides: cfg.overrides.clone(),
        log_file: cfg.log_file.clone(),
        verbose: cfg.verbose,
    })?;
    let mut dds = cell::DdsCell::new(&cfg.names, Arc::clone(&session.state))?;
    let startup = match cfg.recorded_topics.is_empty() {
        true => Ok(()),
        // The twin waits for its first reset: it comes once the recorder has subscribed to
        // every stream, so the bag holds every message the nodes read.
        false => wait_for_recorder(
            &session,
            &mut dds,
            &cfg.recorded_topics,
            cfg.startup_timeout_s,
        )
        .and_then(|()| dds.start_twin()),
    };
    eprintln!("waiting for the loop to run (policy targets and controller commands) ...");
    let startup = startup.and_then(|()| dds.wait_until_running(cfg.startup_timeout_s));
    let mut results = vec![];
    let mut startup_error = None;
    match startup {
        Ok(()) => {
            eprintln!("loop running after {:.1} s", t0.elapsed().as_secs_f64());
            results = core::run_episodes(&mut dds, &cfg.plans, &cfg.loop_opts, report);
        }
        Err(e) => startup_error = Some(e),
    }
    let latency_ms = std::mem::take(&mut dds.latency_ms);
    drop(dds);
    eprintln!("stopping the nodes ...");
    let launch_code = session.stop();
    Ok(RunOutcome {
        results,
        latency_ms,
        launch_code,
        wall_s: t0.elapsed().as_secs_f64(),
        startup_error,
    })
}

/// `YYYYmmdd_HHMMSS` in UTC, for file names.
pub fn utc_stamp() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs() as i64)
        .unwrap_or(0);
    let [y, m, d, hh, mm, ss] = utc_fields(secs);
    format!("{y:04}{m:02}{d:02}_{hh:02}{mm:02}{ss:02}")
}

/// Year, month, day, hour, minute, second (UTC) of `secs` since the epoch.
pub fn utc_fields(secs: i64) -> [i64; 6] {
    let (days, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    // Civil date from days since 1970-01-01 (Howard Hinnant's algorithm).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    [y, m, d, rem / 3600, rem % 3600 / 60, rem % 60]
}

/// Prints the episode loop's events as progress lines.
pub fn print_event(e: Event, unit: &str) {
    match e {
        Event::Starting { index, count, plan } => println!(
            "[{}/{count}] {} ({}), placement seed {}: resetting the twin",
            index + 1,
            plan.object_id,
            plan.family,
            plan.seed
        ),
        Event::Reset(msg) => println!("        {msg}"),
        Event::Progress {
            index,
            elapsed_s,
            progress,
        } => println!(
            "[{}]     {elapsed_s:5.1} s  progress {progress:.3} {unit}",
            index + 1
        ),
        Event::Finished { index, result } => println!(
            "[{}] {} in {:.1} s (best progress {:.3} {unit})",
            index + 1,
            outcome_text(&result.outcome),
            result.time_s,
            result.max_progress
        ),
    }
}

pub fn outcome_text(o: &Outcome) -> String {
    match o {
        Outcome::Success => "SUCCESS".into(),
        Outcome::Timeout => "timeout".into(),
        Outcome::Error(e) => format!("error: {e}"),
        Outcome::Interrupted => "interrupted".into(),
    }
}

pub fn latency_line(samples: &[f64]) -> String {
    match (
        core::percentile(samples, 50.0),
        core::percentile(samples, 99.0),
        core::percentile(samples, 100.0),
    ) {
        (Some(p50), Some(p99), Some(max)) => format!(
            "p50 {p50:.1} ms, p99 {p99:.1} ms, max {max:.1} ms over {} policy steps",
            samples.len()
        ),
        _ => "no samples (no policy target arrived)".into(),
    }
}

#[derive(Args)]
pub struct DemoArgs {
    /// Episodes to run.
    #[arg(long, default_value_t = 5, value_parser = plan::parse_episodes)]
    episodes: usize,
    /// `expert`, `student` or a policy package directory [default: the shipped student when
    /// policies/student/policy.toml exists, else the expert].
    #[arg(long)]
    policy: Option<String>,
    #[arg(long, default_value = "heldout_intra", value_parser = plan::parse_split)]
    split: Split,
    #[arg(long, default_value = "open_drawer", value_parser = plan::parse_task)]
    task: Task,
    /// Picks the objects and their placements (episode i gets placement seed SEED + i).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    #[arg(long = "episode-timeout-s", default_value_t = 40.0, value_parser = plan::parse_timeout_s)]
    episode_timeout_s: f64,
    /// Camera rate of the twin (3 x 640x480 RGB-D) [default: the policy's control rate when it
    /// reads the fused cloud (it steps on each cloud), else 15 Hz for the bag].
    #[arg(long = "camera-hz", value_parser = plan::parse_camera_hz)]
    camera_hz: Option<f64>,
    /// Directory for the MCAP bag and the node log.
    #[arg(long = "bag-dir", default_value = "bags")]
    bag_dir: PathBuf,
    /// Do not record a bag.
    #[arg(long = "no-bag")]
    no_bag: bool,
    #[arg(long, default_value = "assets/launch/sim.yaml")]
    launch: PathBuf,
    /// Show every node's log lines (they always go to the log file).
    #[arg(long, short)]
    verbose: bool,
}

pub fn run(args: DemoArgs, _ros: RosArgs) -> Result<()> {
    let (policy_dir, notice) = resolve_policy(args.policy.as_deref())?;
    if let Some(n) = notice {
        println!("note: {n}");
    }
    let needs = policy_needs(&policy_dir)?;
    let camera_hz = match args.camera_hz {
        Some(hz) => hz,
        None if needs.reads_points => needs.control_hz.clamp(1.0, 120.0),
        None => 15.0,
    };
    let assets = twinloop_twin::objects::default_assets_dir();
    let (split, task) = (args.split, args.task);
    let plans = plan::plan_episodes(&assets, split, task, args.episodes, args.seed)
        .map_err(|e| anyhow::anyhow!(e))?;
    let stamp = utc_stamp();
    let bag = args.bag_dir.join(format!("demo_{stamp}.mcap"));
    let log_file = args.bag_dir.join(format!("demo_{stamp}.log"));
    let first = plans.first().context("no episode planned")?;
    let mut overrides = episode_overrides(&policy_dir, first, camera_hz, &needs);
    overrides.insert("record".into(), (!args.no_bag).to_string());
    overrides.insert("bag".into(), bag.display().to_string());
    let mut recorded_topics = if args.no_bag {
        vec![]
    } else {
        overrides.insert("twin_autostart".into(), "false".into());
        let mut t = twinloop_graph::interfaces::loop_recording();
        t.extend(
            twinloop_graph::interfaces::camera_topics()
                .into_iter()
                .map(|c| c.name),
        );
        t
    };
    let launch_file = find(&args.launch);
    // A custom launch file may declare fewer arguments: pass only those it has.
    let declared = launch_spec::declared_args(&launch_file)?;
    overrides.retain(|k, _| declared.contains(k));
    if !overrides.contains_key("twin_autostart") {
        recorded_topics.clear(); // a launch file without the switch: its twin starts by itself
    }
    let unit = plan::progress_unit(task);
    println!(
        "twinloop demo: {} x {} on {} with policy {}",
        plans.len(),
        plan::task_name(task),
        split.name(),
        policy_dir.display()
    );
    println!(
        "  nodes from {}; node logs in {}{}",
        launch_file.display(),
        log_file.display(),
        if args.no_bag {
            String::new()
        } else {
            format!("; bag {}", bag.display())
        }
    );
    let cfg = RunConfig {
        launch_file,
        overrides,
        log_file: log_file.clone(),
        verbose: args.verbose,
        plans,
        loop_opts: LoopOptions {
            episode_timeout_s: args.episode_timeout_s,
            progress_every_s: 2.0,
            poll_s: 0.05,
        },
        startup_timeout_s: 90.0,
        recorded_topics,
        names: cell::CellNames::default(),
    };
    let out = run_session(&cfg, &mut |e| print_event(e, unit))?;
    println!();
    println!(
        "Summary ({} policy, {:.0} s wall)",
        policy_dir.display(),
        out.wall_s
    );
    if let Some(e) = &out.startup_error {
        println!("  the loop never ran: {e}");
        println!("  node log: {}", log_file.display());
        bail!("demo failed to start");
    }
    println!(
        "  {:<3} {:<20} {:<16} {:<12} {:>7} {:>10}",
        "#", "object", "family", "result", "time", "progress"
    );
    for (i, r) in out.results.iter().enumerate() {
        println!(
            "  {:<3} {:<20} {:<16} {:<12} {:>5.1} s {:>8.3} {unit}",
            i + 1,
            r.plan.object_id,
            r.plan.family,
            outcome_text(&r.outcome)
                .split(':')
                .next()
                .unwrap_or_default(),
            r.time_s,
            r.max_progress
        );
    }
    let t = core::overall(&out.results);
    let ended: Vec<f64> = out
        .results
        .iter()
        .filter(|r| matches!(r.outcome, Outcome::Success))
        .map(|r| r.time_s)
        .collect();
    println!(
        "  success {}/{} ({:.0} %); time to success mean {}",
        t.successes,
        t.trials,
        100.0 * t.rate(),
        if ended.is_empty() {
            "-".to_string()
        } else {
            format!("{:.1} s", ended.iter().sum::<f64>() / ended.len() as f64)
        }
    );
    println!(
        "  loop latency (sensor stamp -> policy target received): {}",
        latency_line(&out.latency_ms)
    );
    match out.launch_code {
        Some(0) => println!("  all nodes stopped cleanly"),
        Some(c) => println!(
            "  nodes stopped, launch exit code {c} (see {})",
            log_file.display()
        ),
        None => println!("  the launch did not report an exit code"),
    }
    if !args.no_bag {
        match twinloop_bag::Bag::open(&bag) {
            Ok(reader) => {
                let info = reader.info();
                println!(
                    "  bag {}: {:.1} MB, {} messages on {} topics (open it in Foxglove; `twinloop bag info {}`)",
                    bag.display(),
                    info.size_bytes as f64 / 1e6,
                    info.message_count,
                    info.topics.len(),
                    bag.display()
                );
            }
            Err(e) => println!("  bag {}: not readable: {e}", bag.display()),
        }
    }
    let failed = out
        .results
        .iter()
        .any(|r| matches!(r.outcome, Outcome::Error(_) | Outcome::Interrupted));
    if twinloop_runtime::shutdown_requested() {
        std::process::exit(130); // stopped by Ctrl-C: the shell's 128 + SIGINT
    }
    if failed || out.results.len() < cfg.plans.len() {
        std::process::exit(1);
    }
    Ok(())
}
