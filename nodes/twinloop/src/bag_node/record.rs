//! `twinloop bag record`: subscribe raw to discovered topics, hand payloads to a QueuedWriter.

use super::{wall_ns, CompressionArg};
use anyhow::{bail, Context as _, Result};
use clap::Args;
use regex::Regex;
use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::path::PathBuf;
use std::time::{Duration, Instant};
use twinloop_bag::{
    BagWriter, ChannelHandle, Durability, QosProfile, QueueError, QueuedWriter, Reliability,
    WriterOptions,
};
use twinloop_runtime::graph::{self, OfferedQos, TopicInfo};
use twinloop_runtime::raw::{RawMessage, RawSubscription};
use twinloop_runtime::{RosArgs, RosNode};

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
}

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

fn describe_qos(t: &TopicInfo) -> String {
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

impl Recorded {
    /// Queues a received message: log time now, publish time the sender's source timestamp
    /// (else the log time).
    fn write(&mut self, queue: &QueuedWriter, msg: RawMessage) -> Result<(), QueueError> {
        let log_ns = wall_ns();
        let pub_ns = msg
            .source_time_ns
            .and_then(|t| u64::try_from(t).ok())
            .unwrap_or(log_ns);
        queue.write(self.handle, log_ns, pub_ns, msg.payload)?;
        self.count += 1;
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
    let output = args.output.clone().unwrap_or_else(default_bag_name);
    let user_defs = user_definitions(&args.schemas)?;
    twinloop_runtime::transport::set_forced_receive_buffer_bytes(
        args.receive_buffer_mib.clamp(1, 1024) << 20,
    );
    let node: RosNode<()> = RosNode::new("twinloop_bag_recorder", ros, ())?;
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
        ros_distro: Some(
            ros2_client::distributions::COMPILED_ROS_DISTRO
                .as_str()
                .into(),
        ),
    };
    let writer = BagWriter::create_bag(&output, options)?;
    let queue = QueuedWriter::spawn(writer, args.queue_mib.max(1) << 20)?;
    let ctx = twinloop_runtime::shared_context()?;
    println!("Recording to {}", output.display());

    let mut recorded: BTreeMap<String, Recorded> = BTreeMap::new();
    let mut skipped: BTreeSet<String> = BTreeSet::new();
    let mut next_discovery = Instant::now();
    let mut next_stats = Instant::now() + Duration::from_secs(5);
    let mut failure = None;
    'outer: while node.ok() {
        if Instant::now() >= next_discovery {
            next_discovery = Instant::now() + Duration::from_millis(200);
            for t in graph::topics(&ctx) {
                if t.publishers.is_empty()
                    || recorded.contains_key(&t.name)
                    || skipped.contains(&t.name)
                    || !selection.wants(&t.name)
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
                let handle = queue.add_topic(&t.name, &ty, &schema, &offered)?;
                // A deep reader history rides out stalls of this process (a loaded machine
                // can pause it for 100 ms: 100 joint states) without dropping reliable samples;
                // a shallower one for large messages bounds the memory RustDDS holds.
                let depth = if LARGE_TYPES.contains(&ty.as_str()) {
                    args.large_reader_depth
                } else {
                    args.reader_depth
                };
                let qos = t
                    .compatible_qos()
                    .history(ros2_client::qos::History::KeepLast {
                        depth: depth.max(1),
                    });
                let sub = RawSubscription::new(&ctx, &t.name, &ty, &qos)?;
                println!(
                    "Subscribed to topic '{}' [{ty}] ({})",
                    t.name,
                    describe_qos(&t)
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
        let mut got = 0usize;
        for r in recorded.values_mut() {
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
                if let Err(e) = r.write(&queue, msg) {
                    failure = Some(e);
                    break 'outer;
                }
                got += 1;
            }
        }
        if Instant::now() >= next_stats {
            next_stats = Instant::now() + Duration::from_secs(5);
            let s = queue.stats();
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
            for r in recorded.values_mut() {
                while let Some(msg) = r.sub.take()? {
                    if let Err(e) = r.write(&queue, msg) {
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
    let peak = queue.stats().peak_queued_bytes;
    let written = queue.finish();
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
