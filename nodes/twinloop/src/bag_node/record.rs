//! `twinloop bag record`: subscribe raw to discovered topics, hand payloads to a QueuedWriter;
//! rosbag2's recorder services (`~/pause`, `~/resume`, `~/is_paused`, `~/split_bagfile`,
//! `~/snapshot` in snapshot mode) and its `events/write_split`.

use super::{wall_ns, CompressionArg};
use anyhow::{bail, Context as _, Result};
use clap::Args;
use regex::Regex;
use ros2_client::Server;
use std::collections::{BTreeMap, BTreeSet, HashMap, VecDeque};
use std::path::PathBuf;
use std::time::{Duration, Instant};
use twinloop_bag::{
    BagWriter, ChannelHandle, Durability, QosProfile, QueueError, QueuedWriter, Reliability,
    WriterOptions,
};
use twinloop_msgs::rosbag2::*;
use twinloop_runtime::graph::{self, OfferedQos, TopicInfo};
use twinloop_runtime::raw::{RawMessage, RawSubscription};
use twinloop_runtime::{qos, Publisher, RosArgs, RosNode};

#[derive(Args)]
pub struct RecordArgs {
    /// The bag directory to create (rosbag2's: `metadata.yaml` and `NAME_0.mcap`, `NAME_1.mcap`,
    /// ... when split; default `rosbag2_YYYY_MM_DD-HH_MM_SS`), or, named `*.mcap`, a single file
    /// (split files then become `NAME_0.mcap`, `NAME_1.mcap`, ... beside it).
    #[arg(short = 'o', long = "output")]
    output: Option<PathBuf>,
    /// Storage plugin: `mcap`, the only one twinloop writes.
    #[arg(short = 's', long = "storage", default_value = "mcap")]
    storage: String,
    /// Topics to record (relative names resolve in the node's namespace).
    topics: Vec<String>,
    /// Topics to record, as rosbag2 Jazzy and later spell it.
    #[arg(long = "topics", num_args = 1.., value_name = "TOPIC")]
    topic_list: Vec<String>,
    /// Record every topic (except hidden ones, whose names have a part starting with `_`).
    #[arg(short = 'a', long)]
    all: bool,
    /// Record topics whose name matches this regular expression.
    #[arg(short = 'e', long)]
    regex: Option<String>,
    /// Leave out topics whose name matches this regular expression.
    #[arg(short = 'x', long, visible_alias = "exclude-regex")]
    exclude: Option<String>,
    /// MCAP chunk compression.
    #[arg(long, value_enum, default_value_t = CompressionArg::None)]
    compression: CompressionArg,
    /// rosbag2's own compression (needs --compression-format): `file` compresses each finished
    /// file to NAME.mcap.zstd, `message` each message inside a plain MCAP file.
    #[arg(long = "compression-mode", value_parser = ["none", "file", "message"], default_value = "none")]
    compression_mode: String,
    /// The format for --compression-mode: `zstd`.
    #[arg(long = "compression-format", value_parser = ["zstd"])]
    compression_format: Option<String>,
    /// rosbag2_storage_mcap's presets, as chunk compression: `zstd_fast` and `zstd_small` are
    /// zstd, `fastwrite` and `none` none (overrides --compression).
    #[arg(long = "storage-preset-profile")]
    storage_preset_profile: Option<String>,
    /// Chunk size in bytes (rosbag2's default is 768 KiB).
    #[arg(long = "chunk-size", default_value_t = twinloop_bag::DEFAULT_CHUNK_SIZE_BYTES)]
    chunk_size_bytes: u64,
    /// Start a new file once this many bytes are written.
    #[arg(short = 'b', long = "max-bag-size")]
    max_bag_size_bytes: Option<u64>,
    /// Start a new file after this many seconds of recording.
    #[arg(short = 'd', long = "max-bag-duration")]
    max_bag_duration_s: Option<f64>,
    /// A definition for a type twinloop does not know: `pkg/msg/Type=FILE.msg` (repeatable).
    #[arg(long = "schema")]
    schemas: Vec<String>,
    /// Memory for payloads waiting to be written, in MiB (a full queue holds up reception).
    #[arg(long = "queue-mib", default_value_t = 512)]
    queue_mib: usize,
    /// Messages each subscription may hold before the recorder takes them: 10 s of 1 kHz joint
    /// states (a recorder starved by its host fell 2-3 s behind in CI runs).
    #[arg(long = "reader-depth", default_value_t = 10000)]
    reader_depth: usize,
    /// The same for image and point cloud topics (see `LARGE_TYPES`). RustDDS keeps a topic's
    /// newest `depth` samples in memory even once they are taken, so 2000 camera frames would
    /// hold 1.8 GB per 640x480 topic; 60 ride out a 2 s stall at 30 Hz.
    #[arg(long = "large-reader-depth", default_value_t = 60)]
    large_reader_depth: usize,
    /// Include hidden topics with --all / --regex.
    #[arg(long)]
    include_hidden_topics: bool,
    /// Datagrams each DDS socket's receive thread may queue, in MiB, and its kernel buffer
    /// where the process may raise it (CAP_NET_ADMIN): at 140 MB/s of images, 128 MiB rides
    /// out a 0.9 s stall of the recording (the kernel's share covers the receive thread's
    /// own); an overflow costs repairs.
    #[arg(long = "receive-buffer-mib", default_value_t = 128)]
    receive_buffer_mib: usize,
    /// The recorder's node name (its services are `/NAME/pause`, `/NAME/split_bagfile`, ...).
    #[arg(long = "node-name", default_value = "rosbag2_recorder")]
    node_name: String,
    /// Subscribe but write nothing until `~/resume` is called.
    #[arg(long = "start-paused")]
    start_paused: bool,
    /// Keep the newest messages in memory (up to --max-cache-size) and write them only when
    /// `~/snapshot` is called.
    #[arg(long = "snapshot-mode")]
    snapshot_mode: bool,
    /// Bytes of messages held in memory: the snapshot buffer in --snapshot-mode, else the write
    /// queue (overrides --queue-mib).
    #[arg(long = "max-cache-size")]
    max_cache_size_bytes: Option<usize>,
    /// A YAML file of QoS profiles by topic (rosbag2's format) to subscribe with instead of
    /// one compatible with every publisher.
    #[arg(long = "qos-profile-overrides-path")]
    qos_profile_overrides_path: Option<PathBuf>,
}

/// rosbag2's default `--max-cache-size` (100 MiB), the snapshot buffer when none is given.
const DEFAULT_MAX_CACHE_SIZE_BYTES: usize = 100 << 20;

/// Types whose messages are large (images, clouds): their readers get `--large-reader-depth`.
const LARGE_TYPES: [&str; 5] = [
    "sensor_msgs/msg/Image",
    "sensor_msgs/msg/CompressedImage",
    "sensor_msgs/msg/PointCloud2",
    "sensor_msgs/msg/PointCloud",
    "nav_msgs/msg/OccupancyGrid",
];

/// What one pass of the recording loop takes from one topic at most.
const PASS_MAX_BYTES: usize = 2 << 20;
const PASS_MAX_MESSAGES: usize = 4096;

/// Which discovered topics to record.
struct TopicSelection {
    names: BTreeSet<String>,
    all: bool,
    regex: Option<Regex>,
    exclude: Option<Regex>,
    include_hidden: bool,
}

impl TopicSelection {
    fn wants(&self, topic: &str) -> bool {
        if self.exclude.as_ref().is_some_and(|x| x.is_match(topic)) {
            return false;
        }
        if self.names.contains(topic) {
            return true;
        }
        let hidden = topic.split('/').any(|part| part.starts_with('_'));
        if hidden && !self.include_hidden {
            return false;
        }
        self.all || self.regex.as_ref().is_some_and(|r| r.is_match(topic))
    }
}

/// What rosbag2 would store for a publisher offering `o`: we only learn reliability and
/// durability from discovery, the rest is rmw's default.
fn offered_profile(o: &OfferedQos) -> QosProfile {
    QosProfile {
        reliability: if o.reliable {
            Reliability::Reliable
        } else {
            Reliability::BestEffort
        },
        durability: if o.transient_local {
            Durability::TransientLocal
        } else {
            Durability::Volatile
        },
        depth: if o.transient_local { 1 } else { 10 },
        ..QosProfile::default()
    }
}

fn describe_qos(t: &TopicInfo, over: Option<&QosProfile>) -> String {
    if let Some(o) = over {
        let rel = match o.reliability {
            Reliability::BestEffort => "best_effort",
            _ => "reliable",
        };
        let dur = match o.durability {
            Durability::TransientLocal => "transient_local",
            _ => "volatile",
        };
        return format!("{rel}, {dur}, from the QoS override file");
    }
    let rel = if !t.publishers.is_empty() && t.publishers.iter().all(|p| p.reliable) {
        "reliable"
    } else {
        "best_effort"
    };
    let dur = if !t.publishers.is_empty() && t.publishers.iter().all(|p| p.transient_local) {
        "transient_local"
    } else {
        "volatile"
    };
    format!("{rel}, {dur}")
}

/// Parses `--schema TYPE=FILE` into type -> .msg text.
fn user_definitions(args: &[String]) -> Result<HashMap<String, String>> {
    let mut defs = HashMap::new();
    for a in args {
        let (ty, file) = a
            .split_once('=')
            .with_context(|| format!("--schema wants TYPE=FILE.msg, got `{a}`"))?;
        let text = std::fs::read_to_string(file)
            .with_context(|| format!("reading the definition of {ty} from {file}"))?;
        defs.insert(twinloop_msgs::schema::normalize_type_name(ty), text);
    }
    Ok(defs)
}

struct Recorded {
    sub: RawSubscription,
    handle: ChannelHandle,
    count: u64,
}

struct Held {
    topic: String,
    handle: ChannelHandle,
    log_ns: u64,
    pub_ns: u64,
    payload: Vec<u8>,
}

/// Where received messages go: the write queue, nowhere while paused, or the snapshot buffer.
struct Sink {
    queue: QueuedWriter,
    paused: bool,
    /// Snapshot mode: the newest messages, at most `snapshot_max_bytes` of payload.
    snapshot: Option<VecDeque<Held>>,
    snapshot_bytes: usize,
    snapshot_max_bytes: usize,
}

impl Sink {
    /// Takes a received message: log time now, publish time the sender's source timestamp
    /// (else the log time).
    fn take(&mut self, r: &mut Recorded, topic: &str, msg: RawMessage) -> Result<(), QueueError> {
        if self.paused {
            return Ok(());
        }
        let log_ns = wall_ns();
        let pub_ns = msg
            .source_time_ns
            .and_then(|t| u64::try_from(t).ok())
            .unwrap_or(log_ns);
        if let Some(buf) = &mut self.snapshot {
            self.snapshot_bytes += msg.payload.len();
            buf.push_back(Held {
                topic: topic.to_string(),
                handle: r.handle,
                log_ns,
                pub_ns,
                payload: msg.payload,
            });
            while self.snapshot_bytes > self.snapshot_max_bytes {
                let Some(old) = buf.pop_front() else { break };
                self.snapshot_bytes -= old.payload.len();
            }
            return Ok(());
        }
        self.queue.write(r.handle, log_ns, pub_ns, msg.payload)?;
        r.count += 1;
        Ok(())
    }

    /// Writes the snapshot buffer; false outside snapshot mode.
    fn write_snapshot(
        &mut self,
        recorded: &mut BTreeMap<String, Recorded>,
    ) -> Result<bool, QueueError> {
        let Some(buf) = &mut self.snapshot else {
            return Ok(false);
        };
        for h in buf.drain(..) {
            self.queue.write(h.handle, h.log_ns, h.pub_ns, h.payload)?;
            if let Some(r) = recorded.get_mut(&h.topic) {
                r.count += 1;
            }
        }
        self.snapshot_bytes = 0;
        Ok(true)
    }
}

/// rosbag2's recorder services and split event, under the recorder's node.
struct Services {
    pause: Server<PauseRequest, PauseResponse>,
    resume: Server<ResumeRequest, ResumeResponse>,
    is_paused: Server<IsPausedRequest, IsPausedResponse>,
    split_bagfile: Server<SplitBagfileRequest, SplitBagfileResponse>,
    snapshot: Option<Server<SnapshotRequest, SnapshotResponse>>,
    split_events: Publisher<WriteSplitEvent>,
    node_name: String,
}

impl Services {
    fn new(node: &mut RosNode<()>, snapshot_mode: bool) -> Result<Services> {
        Ok(Services {
            pause: node.server::<Pause>("~/pause")?,
            resume: node.server::<Resume>("~/resume")?,
            is_paused: node.server::<IsPaused>("~/is_paused")?,
            split_bagfile: node.server::<SplitBagfile>("~/split_bagfile")?,
            snapshot: if snapshot_mode {
                Some(node.server::<Snapshot>("~/snapshot")?)
            } else {
                None
            },
            split_events: node.publisher::<WriteSplitEvent>(
                "events/write_split",
                qos::reliable().history(ros2_client::qos::History::KeepLast { depth: 1 }),
            )?,
            node_name: node.fully_qualified_name(),
        })
    }

    /// Answers what was asked since the last pass and announces the splits made meanwhile.
    fn serve(
        &self,
        sink: &mut Sink,
        recorded: &mut BTreeMap<String, Recorded>,
    ) -> Result<(), QueueError> {
        while let Ok(Some((id, _))) = self.pause.receive_request() {
            if !sink.paused {
                println!("Pausing recording.");
            }
            sink.paused = true;
            let _ = self.pause.send_response(id, PauseResponse::default());
        }
        while let Ok(Some((id, _))) = self.resume.receive_request() {
            if sink.paused {
                println!("Resuming recording.");
            }
            sink.paused = false;
            let _ = self.resume.send_response(id, ResumeResponse::default());
        }
        while let Ok(Some((id, _))) = self.is_paused.receive_request() {
            let paused = sink.paused;
            let _ = self
                .is_paused
                .send_response(id, IsPausedResponse { paused });
        }
        while let Ok(Some((id, _))) = self.split_bagfile.receive_request() {
            if let Err(e) = sink.queue.split() {
                eprintln!("warning: split_bagfile: {e}");
            }
            let _ = self
                .split_bagfile
                .send_response(id, SplitBagfileResponse::default());
        }
        if let Some(srv) = &self.snapshot {
            while let Ok(Some((id, _))) = srv.receive_request() {
                let success = sink.write_snapshot(recorded)?;
                let _ = srv.send_response(id, SnapshotResponse { success });
            }
        }
        for s in sink.queue.take_splits() {
            let event = WriteSplitEvent {
                closed_file: s.closed.display().to_string(),
                opened_file: s.opened.display().to_string(),
                node_name: self.node_name.clone(),
            };
            let _ = self.split_events.publish(event);
        }
        Ok(())
    }
}

pub fn run(args: RecordArgs, ros: RosArgs) -> Result<()> {
    if args.topics.is_empty() && args.topic_list.is_empty() && !args.all && args.regex.is_none() {
        bail!("say what to record: topic names, --all or --regex RE");
    }
    if args.storage != "mcap" {
        bail!(
            "storage `{}`: twinloop writes MCAP only (`-s mcap`, what rosbag2 records by default since Iron)",
            args.storage
        );
    }
    let compression = match args.storage_preset_profile.as_deref() {
        None => args.compression.into(),
        Some("zstd_fast" | "zstd_small") => twinloop_bag::Compression::Zstd,
        Some("fastwrite" | "none") => twinloop_bag::Compression::None,
        Some(p) => {
            bail!("--storage-preset-profile {p}: one of zstd_fast, zstd_small, fastwrite, none")
        }
    };
    let rosbag2_compression = match (args.compression_mode.as_str(), &args.compression_format) {
        ("none", None) => twinloop_bag::Rosbag2Compression::None,
        ("none", Some(_)) => {
            bail!("--compression-format needs a --compression-mode (file or message)")
        }
        (_, None) => bail!(
            "--compression-mode {} needs --compression-format zstd",
            args.compression_mode
        ),
        ("file", Some(_)) => twinloop_bag::Rosbag2Compression::File,
        (_, Some(_)) => twinloop_bag::Rosbag2Compression::Message,
    };
    let output = args.output.clone().unwrap_or_else(default_bag_name);
    let user_defs = user_definitions(&args.schemas)?;
    let overrides = super::qos_overrides(args.qos_profile_overrides_path.as_deref())?;
    twinloop_runtime::transport::set_forced_receive_buffer_bytes(
        args.receive_buffer_mib.clamp(1, 1024) << 20,
    );
    if args.snapshot_mode && args.max_cache_size_bytes == Some(0) {
        bail!("--snapshot-mode needs a --max-cache-size above 0");
    }
    let mut node: RosNode<()> = RosNode::new(&args.node_name, ros, ())?;
    let selection = TopicSelection {
        names: args
            .topics
            .iter()
            .chain(&args.topic_list)
            .map(|t| node.resolve(t))
            .collect(),
        all: args.all,
        regex: args.regex.as_deref().map(Regex::new).transpose()?,
        exclude: args.exclude.as_deref().map(Regex::new).transpose()?,
        include_hidden: args.include_hidden_topics,
    };
    let options = WriterOptions {
        compression,
        chunk_size_bytes: args.chunk_size_bytes,
        split_max_bytes: args.max_bag_size_bytes,
        split_max_duration_ns: args
            .max_bag_duration_s
            .map(|s| {
                if s.is_finite() && s > 0.0 {
                    Ok((s * 1e9) as u64)
                } else {
                    Err(anyhow::anyhow!(
                        "--max-bag-duration must be a positive number of seconds"
                    ))
                }
            })
            .transpose()?,
        rosbag2_compression,
        ros_distro: Some(
            ros2_client::distributions::COMPILED_ROS_DISTRO
                .as_str()
                .into(),
        ),
    };
    let writer = BagWriter::create_bag(&output, options)?;
    let queue_bytes = match args.max_cache_size_bytes {
        Some(b) if !args.snapshot_mode => b.max(1),
        _ => args.queue_mib.max(1) << 20,
    };
    let mut sink = Sink {
        queue: QueuedWriter::spawn(writer, queue_bytes)?,
        paused: args.start_paused,
        snapshot: args.snapshot_mode.then(VecDeque::new),
        snapshot_bytes: 0,
        snapshot_max_bytes: args
            .max_cache_size_bytes
            .unwrap_or(DEFAULT_MAX_CACHE_SIZE_BYTES),
    };
    let services = Services::new(&mut node, args.snapshot_mode)?;
    // The recorder's own split events are recorded only when asked for by name.
    let own_events = node.resolve("events/write_split");
    let ctx = twinloop_runtime::shared_context()?;
    println!("Recording to {}", output.display());
    if args.start_paused {
        println!("Paused: call {}/resume to start.", services.node_name);
    }

    let mut recorded: BTreeMap<String, Recorded> = BTreeMap::new();
    let mut skipped: BTreeSet<String> = BTreeSet::new();
    let mut next_discovery = Instant::now();
    let mut next_stats = Instant::now() + Duration::from_secs(5);
    // Service requests are answered every 10 ms, well inside a caller's timeout, rather than
    // polling five servers on every pass of the loop (up to 2000 a second).
    let mut next_serve = Instant::now();
    let mut failure = None;
    'outer: while node.ok() {
        if Instant::now() >= next_discovery {
            next_discovery = Instant::now() + Duration::from_millis(200);
            for t in graph::topics(&ctx) {
                if t.publishers.is_empty()
                    || recorded.contains_key(&t.name)
                    || skipped.contains(&t.name)
                    || !selection.wants(&t.name)
                    || (t.name == own_events && !selection.names.contains(&t.name))
                {
                    continue;
                }
                let Some(ty) = t.types.first().cloned() else {
                    continue;
                };
                if t.types.len() > 1 {
                    eprintln!(
                        "warning: {} has several types ({}); recording it as {ty}",
                        t.name,
                        t.types.join(", ")
                    );
                }
                let lookup = |name: &str| {
                    user_defs
                        .get(name)
                        .cloned()
                        .or_else(|| twinloop_msgs::schema::definition(name).map(str::to_string))
                };
                let schema = match twinloop_msgs::schema::ros2msg_schema_with(&ty, &lookup) {
                    Ok(s) => s,
                    Err(e) => {
                        println!(
                            "Skipping topic '{}' [{ty}]: no definition for its type ({e}); pass --schema {ty}=FILE.msg to record it",
                            t.name
                        );
                        skipped.insert(t.name.clone());
                        continue;
                    }
                };
                let offered: Vec<QosProfile> = t.publishers.iter().map(offered_profile).collect();
                let handle = sink.queue.add_topic(&t.name, &ty, &schema, &offered)?;
                // A deep reader history rides out stalls of this process (a loaded machine
                // can pause it for 100 ms: 100 joint states) without dropping reliable samples;
                // a shallower one for large messages bounds the memory RustDDS holds.
                let depth = if LARGE_TYPES.contains(&ty.as_str()) {
                    args.large_reader_depth
                } else {
                    args.reader_depth
                };
                let qos = match overrides.get(&t.name) {
                    Some(o) => super::dds_qos(o),
                    None => t
                        .compatible_qos()
                        .history(ros2_client::qos::History::KeepLast {
                            depth: depth.max(1),
                        }),
                };
                let sub = RawSubscription::new(&ctx, &t.name, &ty, &qos)?;
                node.ros_node().register_reader(sub.gid());
                println!(
                    "Subscribed to topic '{}' [{ty}] ({})",
                    t.name,
                    describe_qos(&t, overrides.get(&t.name))
                );
                recorded.insert(
                    t.name.clone(),
                    Recorded {
                        sub,
                        handle,
                        count: 0,
                    },
                );
            }
        }
        if Instant::now() >= next_serve {
            next_serve = Instant::now() + Duration::from_millis(10);
            if let Err(e) = services.serve(&mut sink, &mut recorded) {
                failure = Some(e);
                break 'outer;
            }
        }
        let mut got = 0usize;
        for (topic, r) in recorded.iter_mut() {
            // Bounded per topic and pass by bytes, so a backlog of images cannot starve the
            // others, while a small-message topic (1 kHz joint states) is drained each pass: a
            // count bound let a few slow passes leave it seconds behind, past its reader depth.
            let mut bytes = 0usize;
            for _ in 0..PASS_MAX_MESSAGES {
                if bytes >= PASS_MAX_BYTES {
                    break;
                }
                let Some(msg) = r.sub.take()? else { break };
                bytes += msg.payload.len();
                if let Err(e) = sink.take(r, topic, msg) {
                    failure = Some(e);
                    break 'outer;
                }
                got += 1;
            }
        }
        if Instant::now() >= next_stats {
            next_stats = Instant::now() + Duration::from_secs(5);
            let s = sink.queue.stats();
            eprintln!(
                "recording: {} messages written, {} queued ({:.1} MB, peak {:.1} MB)",
                s.written,
                s.queued_messages,
                s.queued_bytes as f64 / 1e6,
                s.peak_queued_bytes as f64 / 1e6
            );
        }
        if got == 0 {
            std::thread::sleep(Duration::from_micros(500));
        }
    }
    // What arrived before the stop request is recorded too: take until the subscriptions stay
    // empty (bounded, in case a publisher keeps sending).
    if failure.is_none() {
        let drain_end = Instant::now() + Duration::from_secs(2);
        let mut quiet_since = Instant::now();
        'drain: while Instant::now() < drain_end {
            let mut got = 0usize;
            for (topic, r) in recorded.iter_mut() {
                while let Some(msg) = r.sub.take()? {
                    if let Err(e) = sink.take(r, topic, msg) {
                        failure = Some(e);
                        break 'drain;
                    }
                    got += 1;
                }
            }
            if got > 0 {
                quiet_since = Instant::now();
            } else if quiet_since.elapsed() > Duration::from_millis(100) {
                break;
            } else {
                std::thread::sleep(Duration::from_millis(5));
            }
        }
    }
    let peak = sink.queue.stats().peak_queued_bytes;
    let written = sink.queue.finish();
    for (name, r) in &recorded {
        println!("RECORDED {name} {}", r.count);
    }
    if let Some(e) = failure {
        bail!("recording stopped: {e} (what was written before stays readable)");
    }
    let written = written?;
    let files: Vec<String> = written
        .files
        .iter()
        .map(|f| f.display().to_string())
        .collect();
    println!(
        "Recorded {} messages on {} topics into {} (peak queue {:.1} MB)",
        written.message_count,
        recorded.len(),
        files.join(", "),
        peak as f64 / 1e6
    );
    Ok(())
}

/// rosbag2's default bag name: `rosbag2_` and the start time (UTC here; rosbag2 uses local time).
fn default_bag_name() -> PathBuf {
    bag_name_at((wall_ns() / 1_000_000_000) as i64)
}

fn bag_name_at(secs: i64) -> PathBuf {
    let [y, m, d, hh, mm, ss] = crate::demo::utc_fields(secs);
    PathBuf::from(format!(
        "rosbag2_{y:04}_{m:02}_{d:02}-{hh:02}_{mm:02}_{ss:02}"
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_bag_name_is_rosbag2s() {
        assert_eq!(
            bag_name_at(1_798_156_100),
            PathBuf::from("rosbag2_2026_12_24-23_48_20")
        );
        assert_eq!(
            bag_name_at(951_782_400),
            PathBuf::from("rosbag2_2000_02_29-00_00_00")
        );
    }

    #[test]
    fn selection_by_name_regex_exclude_hidden() {
        let sel = TopicSelection {
            names: ["/a".to_string()].into(),
            all: false,
            regex: Some(Regex::new("^/cam").unwrap()),
            exclude: Some(Regex::new("depth").unwrap()),
            include_hidden: false,
        };
        assert!(sel.wants("/a"));
        assert!(sel.wants("/cam0/color"));
        assert!(!sel.wants("/cam0/depth"));
        assert!(!sel.wants("/cam/_hidden"));
        assert!(!sel.wants("/b"));
    }

    #[test]
    fn offered_latched_profile() {
        let p = offered_profile(&OfferedQos {
            reliable: true,
            transient_local: true,
        });
        assert_eq!(p.durability, Durability::TransientLocal);
        assert_eq!(p.reliability, Reliability::Reliable);
    }
}
