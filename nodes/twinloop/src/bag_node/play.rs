//! `twinloop bag play`: publish a bag's raw payloads on the Scheduler's timing.

use anyhow::{bail, Context as _, Result};
use clap::Args;
use ros2_client::qos::{Durability as DdsDurability, History, Reliability as DdsReliability};
use ros2_client::Server;
use std::collections::HashMap;
use std::io::{IsTerminal, Read, Write};
use std::path::PathBuf;
use std::sync::mpsc;
use std::time::{Duration, Instant};
use twinloop_bag::{
    Bag, BagMessage, ClockTicker, Durability, PlaybackSettings, QosProfile, ReadFilter,
    Reliability, Scheduler, Step,
};
use twinloop_common::stats::percentile_sorted;
use twinloop_msgs::rosbag2::*;
use twinloop_msgs::{Clock, Time};
use twinloop_runtime::raw::RawPublisher;
use twinloop_runtime::{qos, RosArgs, RosNode};

#[derive(Args)]
pub struct PlayArgs {
    /// The bag: a rosbag2 bag directory or an MCAP file.
    file: PathBuf,
    /// Playback speed (2.0 = twice as fast as recorded).
    #[arg(short = 'r', long, default_value_t = 1.0)]
    rate: f64,
    /// Start over at the end, without a gap.
    #[arg(short = 'l', long = "loop")]
    loop_playback: bool,
    /// Play only these topics (names as recorded).
    #[arg(long, num_args = 1..)]
    topics: Vec<String>,
    /// Play only topics whose name matches this regular expression (with --topics: either).
    #[arg(short = 'e', long)]
    regex: Option<String>,
    /// Leave out topics whose name matches this regular expression.
    #[arg(short = 'x', long = "exclude-regex")]
    exclude_regex: Option<String>,
    /// Storage plugin: `mcap` (the only one twinloop reads).
    #[arg(short = 's', long = "storage", default_value = "mcap")]
    storage: String,
    /// Start this many seconds into the bag.
    #[arg(long = "start-offset", default_value_t = 0.0)]
    start_offset_s: f64,
    /// Publish /clock (rosgraph_msgs/Clock) at this rate, for nodes with use_sim_time.
    #[arg(long, num_args = 0..=1, default_missing_value = "40")]
    clock: Option<f64>,
    /// Publish topic `a` as `b` (repeatable).
    #[arg(short = 'm', long, num_args = 1..)]
    remap: Vec<String>,
    /// Load every message into memory before starting (steadier timing for small bags).
    #[arg(long = "read-ahead")]
    read_ahead: bool,
    /// Before starting, wait (up to 10 s) until every topic has a matched subscription.
    #[arg(long = "wait-for-subscribers")]
    wait_for_subscribers: bool,
    /// Seconds to wait after setting up publishers (and subscribers) before the first message.
    #[arg(short = 'd', long = "delay", default_value_t = 0.0)]
    delay_s: f64,
    /// Start paused (resume with space, `~/resume` or `~/toggle_paused`).
    #[arg(short = 'p', long = "start-paused")]
    start_paused: bool,
    /// Shift every std_msgs/Header stamp by the time between recording and playing, so a
    /// replayed trajectory starts now rather than in the past, where a stock
    /// joint_trajectory_controller rejects it (a twinloop extension; zero stamps stay zero).
    #[arg(long)]
    restamp: bool,
    /// A YAML file of QoS profiles by topic (rosbag2's format) to publish with instead of the
    /// recorded ones; the recorded topic name or the remapped one.
    #[arg(long = "qos-profile-overrides-path")]
    qos_profile_overrides_path: Option<PathBuf>,
}

/// Whether a message definition begins with a std_msgs/Header (its stamp then sits at CDR
/// bytes 4..12, right after the encapsulation header).
fn starts_with_header(schema_text: &str) -> bool {
    schema_text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'))
        .and_then(|l| l.split_whitespace().next())
        .is_some_and(|t| t == "std_msgs/Header" || t == "Header")
}

/// Adds `shift_ns` to the Header stamp of a CDR payload; a zero stamp ("now") is kept.
/// False when the payload is too short or its stamp would leave the representable range.
fn restamp(data: &mut [u8], shift_ns: i64) -> bool {
    if data.len() < 12 {
        return false;
    }
    let le = data[1] & 1 == 1;
    let (sec, nsec) = if le {
        (
            i32::from_le_bytes(data[4..8].try_into().unwrap()),
            u32::from_le_bytes(data[8..12].try_into().unwrap()),
        )
    } else {
        (
            i32::from_be_bytes(data[4..8].try_into().unwrap()),
            u32::from_be_bytes(data[8..12].try_into().unwrap()),
        )
    };
    if sec == 0 && nsec == 0 {
        return true;
    }
    let t = sec as i64 * 1_000_000_000 + nsec as i64 + shift_ns;
    let (s, n) = (
        t.div_euclid(1_000_000_000),
        t.rem_euclid(1_000_000_000) as u32,
    );
    let Ok(s) = i32::try_from(s) else {
        return false;
    };
    let (sb, nb) = if le {
        (s.to_le_bytes(), n.to_le_bytes())
    } else {
        (s.to_be_bytes(), n.to_be_bytes())
    };
    data[4..8].copy_from_slice(&sb);
    data[8..12].copy_from_slice(&nb);
    true
}

/// The DDS QoS to replay a channel with: what all its recorded publishers agreed on.
/// `/tf_static` always latches (a bag recorded without that metadata would not otherwise).
fn playback_qos(topic: &str, recorded: &[QosProfile]) -> ros2_client::QosProfile {
    let reliable = recorded.is_empty()
        || recorded
            .iter()
            .all(|p| p.reliability != Reliability::BestEffort);
    let latched = topic == "/tf_static"
        || (!recorded.is_empty()
            && recorded
                .iter()
                .all(|p| p.durability == Durability::TransientLocal));
    let depth = recorded.iter().map(|p| p.depth).max().unwrap_or(10).max(10);
    let mut q = qos::reliable().history(History::KeepLast {
        depth: depth.min(10_000) as usize,
    });
    if !reliable {
        q = q.reliability(DdsReliability::BestEffort);
    }
    if latched {
        q = q.durability(DdsDurability::TransientLocal);
    }
    q
}

fn parse_remaps(remaps: &[String]) -> Result<HashMap<String, String>> {
    remaps
        .iter()
        .map(|r| {
            let (a, b) = r
                .split_once(":=")
                .with_context(|| format!("--remap wants FROM:=TO, got `{r}`"))?;
            Ok((a.to_string(), b.to_string()))
        })
        .collect()
}

/// Puts the terminal in non-canonical mode so single keys arrive, and back on drop.
struct RawTty;
impl RawTty {
    fn enable() -> Option<RawTty> {
        let ok = std::process::Command::new("stty")
            .args(["-icanon", "-echo", "min", "1"])
            .stdin(std::process::Stdio::inherit())
            .status()
            .is_ok_and(|s| s.success());
        ok.then_some(RawTty)
    }
}
impl Drop for RawTty {
    fn drop(&mut self) {
        let _ = std::process::Command::new("stty")
            .args(["icanon", "echo"])
            .stdin(std::process::Stdio::inherit())
            .status();
    }
}

fn spawn_key_reader() -> mpsc::Receiver<u8> {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let mut b = [0u8; 1];
        let mut stdin = std::io::stdin();
        while stdin.read_exact(&mut b).is_ok() {
            if tx.send(b[0]).is_err() {
                break;
            }
        }
    });
    rx
}

pub fn run(args: PlayArgs, ros: RosArgs) -> Result<()> {
    if !(args.start_offset_s.is_finite() && args.start_offset_s >= 0.0) {
        bail!("--start-offset must be a non-negative number of seconds");
    }
    if args.storage != "mcap" {
        bail!(
            "storage `{}`: twinloop reads MCAP bags only (`-s mcap`)",
            args.storage
        );
    }
    let regex = args.regex.as_deref().map(regex::Regex::new).transpose()?;
    let exclude = args
        .exclude_regex
        .as_deref()
        .map(regex::Regex::new)
        .transpose()?;
    let bag = Bag::open(&args.file)?;
    for (path, scan) in bag.scan_reports() {
        eprintln!(
            "note: {} has no usable summary; playing what a scan recovered ({} of {} bytes)",
            path.display(),
            scan.valid_bytes,
            scan.file_bytes
        );
    }
    let remaps = parse_remaps(&args.remap)?;
    let overrides = super::qos_overrides(args.qos_profile_overrides_path.as_deref())?;
    let mut node: RosNode<()> = RosNode::new("rosbag2_player", ros, ())?;
    let ctx = twinloop_runtime::shared_context()?;

    let mut publishers: HashMap<u16, (RawPublisher, String)> = HashMap::new();
    let mut stamped: std::collections::HashSet<u16> = std::collections::HashSet::new();
    for t in bag.topics() {
        let named =
            args.topics.contains(&t.topic) || regex.as_ref().is_some_and(|r| r.is_match(&t.topic));
        let chosen = (args.topics.is_empty() && regex.is_none()) || named;
        if !chosen || exclude.as_ref().is_some_and(|x| x.is_match(&t.topic)) {
            continue;
        }
        if t.message_encoding != "cdr" {
            eprintln!(
                "skipping {}: message encoding `{}` is not cdr",
                t.topic, t.message_encoding
            );
            continue;
        }
        if let Some(e) = &t.qos_error {
            eprintln!(
                "note: {}: recorded QoS unreadable ({e}); using defaults",
                t.topic
            );
        }
        let out = remaps
            .get(&t.topic)
            .cloned()
            .unwrap_or_else(|| t.topic.clone());
        let q = match overrides.get(&t.topic).or_else(|| overrides.get(&out)) {
            Some(o) => super::dds_qos(o),
            None => playback_qos(&out, &t.qos),
        };
        match RawPublisher::new(&ctx, &out, &t.type_name, &q) {
            Ok(p) => {
                node.ros_node().register_writer(p.gid());
                println!(
                    "Publishing '{out}' [{}] ({} messages)",
                    t.type_name, t.message_count
                );
                publishers.insert(t.channel_id, (p, out));
                if args.restamp && starts_with_header(&t.schema_text) {
                    stamped.insert(t.channel_id);
                }
            }
            Err(e) => eprintln!("skipping {}: {e}", t.topic),
        }
    }
    if publishers.is_empty() {
        bail!(
            "nothing to play: no playable topic in {}",
            args.file.display()
        );
    }
    let clock_pub = match args.clock {
        Some(_) => Some(node.publisher::<Clock>("/clock", qos::clock())?),
        None => None,
    };
    let controls = Controls::new(&mut node)?;

    let filter = ReadFilter {
        topics: Some(
            bag.topics()
                .filter(|t| publishers.contains_key(&t.channel_id))
                .map(|t| t.topic.clone())
                .collect(),
        ),
        start_offset_ns: (args.start_offset_s * 1e9) as u64,
    };
    // Log times for the scheduler; payloads either all now (--read-ahead) or streamed.
    let mut preloaded: Vec<BagMessage> = Vec::new();
    let mut log_times = Vec::new();
    for m in bag.messages(&filter)? {
        let m = m?;
        log_times.push(m.log_time_ns);
        if args.read_ahead {
            preloaded.push(m);
        }
    }
    let total = log_times.len();
    let (bag_first, bag_last) = (
        log_times.first().copied().unwrap_or(0),
        log_times.last().copied().unwrap_or(0),
    );

    if args.wait_for_subscribers {
        let deadline = Instant::now() + Duration::from_secs(10);
        while node.ok()
            && Instant::now() < deadline
            && publishers
                .values()
                .any(|(p, _)| p.matched_subscriptions() == 0)
        {
            std::thread::sleep(Duration::from_millis(20));
        }
        for (p, name) in publishers.values() {
            if p.matched_subscriptions() == 0 {
                eprintln!("note: no subscriber on {name}; playing anyway");
            }
        }
    }
    if args.delay_s > 0.0 && args.delay_s.is_finite() {
        node.sleep_until(Instant::now() + Duration::from_secs_f64(args.delay_s));
    }

    let t0 = Instant::now();
    let now = || t0.elapsed().as_nanos() as u64;
    let settings = PlaybackSettings {
        rate: args.rate,
        start_offset_ns: 0,
        loop_playback: args.loop_playback,
    };
    let mut sched = Scheduler::new(log_times, &settings, now())?;
    if args.start_paused {
        sched.clock_mut().pause(now());
    }
    let mut ticker = match args.clock {
        Some(hz) => Some(ClockTicker::new(hz, now())?),
        None => None,
    };
    let is_tty = std::io::stdin().is_terminal();
    let _tty = if is_tty { RawTty::enable() } else { None };
    let keys = _tty.as_ref().map(|_| spawn_key_reader());
    let progress_tty = std::io::stderr().is_terminal();
    if keys.is_some() {
        eprintln!("press space to pause/resume");
    }

    let mut stream = if args.read_ahead {
        None
    } else {
        Some(bag.messages(&filter)?)
    };
    let mut next_index = 0usize;
    let mut published = 0u64;
    let mut errors: HashMap<String, u64> = HashMap::new();
    let mut lateness: Vec<u64> = Vec::with_capacity(total.min(1 << 20));
    let mut next_progress = Instant::now();
    let mut slowest_publish = Duration::ZERO;
    // Publishes message `index` of the playback order (streamed: read on up to it).
    let mut emit = |index: usize| -> Result<()> {
        let msg = match &mut stream {
            None => preloaded.get(index).cloned(),
            Some(s) => {
                if index < next_index {
                    // Looped or sought back: read from the start again.
                    *s = bag.messages(&filter)?;
                    next_index = 0;
                }
                let mut found = None;
                while next_index <= index {
                    found = s.next().transpose()?;
                    next_index += 1;
                }
                found
            }
        };
        let Some(mut m) = msg else {
            return Ok(());
        };
        let Some((p, name)) = publishers.get(&m.channel_id) else {
            return Ok(());
        };
        if stamped.contains(&m.channel_id) {
            let now_ns = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |d| d.as_nanos() as i64);
            let shift = now_ns - m.log_time_ns as i64;
            if !restamp(&mut m.data, shift) {
                *errors.entry(name.clone()).or_insert(0) += 1;
                return Ok(());
            }
        }
        let started = Instant::now();
        let result = p.publish(&m.data);
        slowest_publish = slowest_publish.max(started.elapsed());
        match result {
            Ok(()) => published += 1,
            Err(e) => {
                let n = errors.entry(name.clone()).or_insert(0);
                if *n == 0 {
                    eprintln!("cannot publish on {name}: {e}");
                }
                *n += 1;
            }
        }
        Ok(())
    };
    println!("PLAYING {total} messages");
    while node.ok() {
        let t = now();
        // Pause and rate: keys, then rosbag2's player services; played now: play_next, burst.
        let mut toggle = false;
        if let Some(k) = &keys {
            while let Ok(c) = k.try_recv() {
                toggle ^= c == b' ';
            }
        }
        if toggle {
            controls.toggle(&mut sched, t);
        }
        for index in controls.serve(&mut sched, t) {
            emit(index)?;
        }

        let mut wait_ns = 20_000_000u64;
        if let (Some(tk), Some(cp)) = (ticker.as_mut(), clock_pub.as_ref()) {
            match tk.poll(sched.clock(), t) {
                Ok(bag_ns) => {
                    let _ = cp.publish(Clock {
                        clock: Time::from_nanos(bag_ns.min(i64::MAX as u64) as i64),
                    });
                }
                Err(w) => wait_ns = wait_ns.min(w),
            }
        }
        match sched.next(t) {
            Step::Publish { index, due_wall_ns } => {
                emit(index)?;
                lateness.push(now().saturating_sub(due_wall_ns));
                continue;
            }
            Step::Wait { ns } => wait_ns = wait_ns.min(ns),
            Step::Paused => {}
            Step::Finished => break,
        }
        if Instant::now() >= next_progress {
            let bag_ns = sched.clock().bag_time_ns(now());
            let state = if sched.clock().is_paused() {
                "PAUSED "
            } else {
                "RUNNING"
            };
            let line = format!(
                "[{state}] Bag Time {:.6}  Duration {:.3}/{:.3}",
                bag_ns as f64 / 1e9,
                bag_ns.saturating_sub(bag_first) as f64 / 1e9,
                bag_last.saturating_sub(bag_first) as f64 / 1e9
            );
            let mut err = std::io::stderr();
            if progress_tty {
                let _ = write!(err, "\r{line}");
                next_progress = Instant::now() + Duration::from_millis(100);
            } else {
                let _ = writeln!(err, "{line}");
                next_progress = Instant::now() + Duration::from_secs(1);
            }
        }
        std::thread::sleep(Duration::from_nanos(wait_ns));
    }
    if progress_tty {
        eprintln!();
    }
    // Reliable readers may still be acknowledging the last samples.
    for (p, _) in publishers.values() {
        p.wait_for_acknowledgments(Duration::from_secs(2));
    }
    lateness.sort_unstable();
    // Nearest-rank, in ms (0 when nothing was published).
    let ms = |q| percentile_sorted(&lateness, q).map_or(0.0, |ns| ns as f64 / 1e6);
    println!(
        "Played {published} of {total} messages (lateness p50 {:.3} ms, p99 {:.3} ms, max {:.3} ms; slowest publish call {:.3} ms)",
        ms(50.0),
        ms(99.0),
        ms(100.0),
        slowest_publish.as_secs_f64() * 1e3
    );
    for (topic, n) in &errors {
        eprintln!("{n} messages on {topic} could not be published");
    }
    Ok(())
}

/// rosbag2's player services (rosbag2_interfaces, under the node `rosbag2_player`).
struct Controls {
    pause: Server<PauseRequest, PauseResponse>,
    resume: Server<ResumeRequest, ResumeResponse>,
    toggle_paused: Server<TogglePausedRequest, TogglePausedResponse>,
    is_paused: Server<IsPausedRequest, IsPausedResponse>,
    get_rate: Server<GetRateRequest, GetRateResponse>,
    set_rate: Server<SetRateRequest, SetRateResponse>,
    play_next: Server<PlayNextRequest, PlayNextResponse>,
    burst: Server<BurstRequest, BurstResponse>,
    seek: Server<SeekRequest, SeekResponse>,
}

impl Controls {
    fn new(node: &mut RosNode<()>) -> Result<Controls> {
        Ok(Controls {
            pause: node.server::<Pause>("~/pause")?,
            resume: node.server::<Resume>("~/resume")?,
            toggle_paused: node.server::<TogglePaused>("~/toggle_paused")?,
            is_paused: node.server::<IsPaused>("~/is_paused")?,
            get_rate: node.server::<GetRate>("~/get_rate")?,
            set_rate: node.server::<SetRate>("~/set_rate")?,
            play_next: node.server::<PlayNext>("~/play_next")?,
            burst: node.server::<Burst>("~/burst")?,
            seek: node.server::<Seek>("~/seek")?,
        })
    }

    fn toggle(&self, sched: &mut Scheduler, now_ns: u64) {
        if sched.clock().is_paused() {
            sched.clock_mut().resume(now_ns);
        } else {
            sched.clock_mut().pause(now_ns);
        }
    }

    /// Answers every pending request; returns the messages to publish now (play_next, burst),
    /// in order. Seek takes a bag time (a log time within the bag).
    fn serve(&self, sched: &mut Scheduler, now_ns: u64) -> Vec<usize> {
        let mut play = Vec::new();
        while let Ok(Some((id, _))) = self.pause.receive_request() {
            sched.clock_mut().pause(now_ns);
            let _ = self.pause.send_response(id, PauseResponse::default());
        }
        while let Ok(Some((id, _))) = self.resume.receive_request() {
            sched.clock_mut().resume(now_ns);
            let _ = self.resume.send_response(id, ResumeResponse::default());
        }
        while let Ok(Some((id, _))) = self.toggle_paused.receive_request() {
            self.toggle(sched, now_ns);
            let _ = self
                .toggle_paused
                .send_response(id, TogglePausedResponse::default());
        }
        while let Ok(Some((id, _))) = self.is_paused.receive_request() {
            let paused = sched.clock().is_paused();
            let _ = self
                .is_paused
                .send_response(id, IsPausedResponse { paused });
        }
        while let Ok(Some((id, _))) = self.get_rate.receive_request() {
            let rate = sched.clock().rate();
            let _ = self.get_rate.send_response(id, GetRateResponse { rate });
        }
        while let Ok(Some((id, req))) = self.set_rate.receive_request() {
            let success = sched.clock_mut().set_rate(req.rate, now_ns).is_ok();
            let _ = self.set_rate.send_response(id, SetRateResponse { success });
        }
        while let Ok(Some((id, _))) = self.play_next.receive_request() {
            let next = sched.play_next(now_ns);
            play.extend(next);
            let success = next.is_some();
            let _ = self
                .play_next
                .send_response(id, PlayNextResponse { success });
        }
        while let Ok(Some((id, req))) = self.burst.receive_request() {
            let burst = if sched.clock().is_paused() {
                sched.burst(req.num_messages, now_ns)
            } else {
                0..0
            };
            let actually_burst = burst.len() as u64;
            play.extend(burst);
            let _ = self
                .burst
                .send_response(id, BurstResponse { actually_burst });
        }
        while let Ok(Some((id, req))) = self.seek.receive_request() {
            let to = req.time.as_nanos();
            let success = to >= 0 && sched.seek(to as u64, now_ns);
            let _ = self.seek.send_response(id, SeekResponse { success });
        }
        play
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tf_static_latches_and_best_effort_carries_over() {
        let q = playback_qos("/tf_static", &[]);
        assert_eq!(q.durability, DdsDurability::TransientLocal);
        let q = playback_qos("/cam", &[QosProfile::sensor_data(5)]);
        assert_eq!(q.reliability, DdsReliability::BestEffort);
        assert_eq!(q.durability, DdsDurability::Volatile);
    }

    #[test]
    fn remaps_parse() {
        let m = parse_remaps(&["/a:=/b".into()]).unwrap();
        assert_eq!(m.get("/a").map(String::as_str), Some("/b"));
        assert!(parse_remaps(&["/a".into()]).is_err());
    }

    #[test]
    fn restamp_shifts_nonzero_stamps_only() {
        let mut le = vec![0u8, 1, 0, 0];
        le.extend(5i32.to_le_bytes());
        le.extend(900_000_000u32.to_le_bytes());
        assert!(restamp(&mut le, 200_000_000));
        assert_eq!(i32::from_le_bytes(le[4..8].try_into().unwrap()), 6);
        assert_eq!(
            u32::from_le_bytes(le[8..12].try_into().unwrap()),
            100_000_000
        );
        let mut zero = vec![0u8, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0];
        assert!(restamp(&mut zero, 7));
        assert_eq!(zero, vec![0u8, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]);
        let mut be = vec![0u8, 0, 0, 0];
        be.extend(5i32.to_be_bytes());
        be.extend(0u32.to_be_bytes());
        assert!(restamp(&mut be, -1));
        assert_eq!(i32::from_be_bytes(be[4..8].try_into().unwrap()), 4);
        assert!(!restamp(&mut [0u8; 8], 1));
        assert!(starts_with_header(
            "# c\n\nstd_msgs/Header header\nstring[] joint_names"
        ));
        assert!(!starts_with_header("float64 x"));
    }
}
