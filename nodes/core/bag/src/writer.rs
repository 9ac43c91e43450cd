//! Writes rosbag2-compatible MCAP: profile `ros2`, `ros2msg` schemas, `cdr` channels with
//! `offered_qos_profiles`, raw CDR payloads, full summary and indexes, optional size/duration split.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::{self, BufWriter, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use serde::Deserialize;

use crate::qos::{qos_profiles_to_yaml, QosProfile};
use crate::BagError;

/// rosbag2's default chunk size for MCAP.
pub const DEFAULT_CHUNK_SIZE_BYTES: u64 = 768 * 1024;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Compression {
    #[default]
    None,
    Zstd,
    Lz4,
}

/// rosbag2's own compression (`ros2 bag record --compression-mode M --compression-format zstd`),
/// apart from MCAP's chunk compression: each finished file zstd-compressed to `NAME.mcap.zstd`,
/// or each message's CDR compressed inside a plain MCAP file. Either needs a rosbag2-aware reader.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Rosbag2Compression {
    #[default]
    None,
    File,
    Message,
}

impl Rosbag2Compression {
    /// `metadata.yaml`'s `compression_mode` and `compression_format`, as rosbag2 writes them.
    fn metadata(self) -> (&'static str, &'static str) {
        match self {
            Rosbag2Compression::None => ("", ""),
            Rosbag2Compression::File => ("FILE", "zstd"),
            Rosbag2Compression::Message => ("MESSAGE", "zstd"),
        }
    }
}

/// rosbag2_compression_zstd's level.
const ROSBAG2_ZSTD_LEVEL: i32 = 1;

impl Compression {
    fn to_mcap(self) -> Option<mcap::Compression> {
        match self {
            Compression::None => None,
            Compression::Zstd => Some(mcap::Compression::Zstd),
            Compression::Lz4 => Some(mcap::Compression::Lz4),
        }
    }
}

/// How to write a bag. Splitting writes `NAME_0.mcap`, `NAME_1.mcap`, ... beside `NAME.mcap`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WriterOptions {
    pub compression: Compression,
    /// Uncompressed bytes after which a chunk is closed.
    pub chunk_size_bytes: u64,
    /// Start a new file once the current one reaches this size.
    pub split_max_bytes: Option<u64>,
    /// Start a new file once a message's log time is this far past the file's first message.
    pub split_max_duration_ns: Option<u64>,
    /// If set, a `rosbag2` metadata record per file with `ROS_DISTRO` (what Humble reads) and
    /// `serialized_metadata`, the complete bag metadata YAML that Jazzy and later read. It is
    /// written as metadata version 8 (Iron's layout: integer QoS enums, which every distro
    /// parses; version 9 would need string enums, which Humble cannot read), with empty type
    /// description hashes (we do not compute RIHS01 hashes; rosbag2 reads them as optional).
    pub ros_distro: Option<String>,
    /// rosbag2's file or message compression (zstd), on top of or instead of `compression`.
    pub rosbag2_compression: Rosbag2Compression,
}

impl Default for WriterOptions {
    fn default() -> Self {
        WriterOptions {
            rosbag2_compression: Rosbag2Compression::None,
            compression: Compression::None,
            chunk_size_bytes: DEFAULT_CHUNK_SIZE_BYTES,
            split_max_bytes: None,
            split_max_duration_ns: None,
            ros_distro: None,
        }
    }
}

impl WriterOptions {
    pub fn validate(&self) -> Result<(), BagError> {
        let bad = |m: &str| Err(BagError::Options(m.to_string()));
        if self.chunk_size_bytes == 0 {
            return bad("chunk_size_bytes must be > 0");
        }
        if self.split_max_bytes == Some(0) {
            return bad("split_max_bytes must be > 0 (or absent for no size split)");
        }
        if self.split_max_duration_ns == Some(0) {
            return bad("split_max_duration_ns must be > 0 (or absent for no duration split)");
        }
        if self
            .ros_distro
            .as_deref()
            .is_some_and(|d| d.is_empty() || !d.chars().all(|c| c.is_ascii_alphanumeric()))
        {
            return bad("ros_distro must be a plain name such as `kilted`");
        }
        Ok(())
    }

    fn splits(&self) -> bool {
        self.split_max_bytes.is_some() || self.split_max_duration_ns.is_some()
    }
}

/// A handle returned by [`BagWriter::add_topic`], valid across split files.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ChannelHandle(usize);

struct TopicDef {
    topic: String,
    type_name: String,
    schema_text: String,
    qos_yaml: String,
    sequence: u32,
}

/// A `Write + Seek` file that reports its size without a syscall (for size-based splitting).
struct SizedFile {
    inner: BufWriter<File>,
    pos: u64,
    size: Arc<AtomicU64>,
}

impl Write for SizedFile {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let n = self.inner.write(buf)?;
        self.pos += n as u64;
        self.size.fetch_max(self.pos, Ordering::Relaxed);
        Ok(n)
    }
    fn flush(&mut self) -> io::Result<()> {
        self.inner.flush()
    }
}

impl Seek for SizedFile {
    fn seek(&mut self, to: SeekFrom) -> io::Result<u64> {
        self.pos = self.inner.seek(to)?;
        Ok(self.pos)
    }
    fn stream_position(&mut self) -> io::Result<u64> {
        Ok(self.pos)
    }
}

struct OpenFile {
    path: PathBuf,
    mcap: mcap::Writer<SizedFile>,
    size: Arc<AtomicU64>,
    /// mcap channel id of each topic in this file, indexed like `BagWriter::topics`.
    channel_ids: Vec<u16>,
    first_log_time_ns: Option<u64>,
    message_count: u64,
    /// Messages per topic in this file, indexed like `BagWriter::topics`.
    topic_counts: Vec<u64>,
    /// Smallest and largest log time in this file.
    log_time_range_ns: Option<(u64, u64)>,
}

/// What a finished bag consists of.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct WrittenBag {
    pub files: Vec<PathBuf>,
    pub message_count: u64,
}

/// Streaming MCAP writer. Call [`BagWriter::finish`] to write the summary; dropping without it
/// finishes on a best-effort basis and ignores errors.
pub struct BagWriter {
    base: PathBuf,
    /// A rosbag2 bag directory: files `NAME_<i>.mcap` in it and its `metadata.yaml`.
    directory: Option<PathBuf>,
    /// The files finished so far, for the directory's `metadata.yaml`.
    finished: Vec<FileSummary>,
    options: WriterOptions,
    topics: Vec<TopicDef>,
    current: Option<OpenFile>,
    files: Vec<PathBuf>,
    message_count: u64,
    failure: Option<String>,
    /// Splits since [`BagWriter::take_splits`] last ran.
    splits: Vec<Split>,
}

/// One split: the file finished and the one opened after it (rosbag2's `WriteSplitEvent`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Split {
    pub closed: PathBuf,
    pub opened: PathBuf,
}

fn split_path(base: &Path, index: usize) -> PathBuf {
    let stem = base
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "bag".into());
    base.with_file_name(format!("{stem}_{index}.mcap"))
}

impl BagWriter {
    /// Creates `path` (or `NAME_0.mcap` beside it when splitting) and writes the MCAP header.
    pub fn create(path: impl AsRef<Path>, options: WriterOptions) -> Result<Self, BagError> {
        options.validate()?;
        Self::start(path.as_ref().to_path_buf(), None, options)
    }

    /// The writer with its first file open.
    fn start(
        base: PathBuf,
        directory: Option<PathBuf>,
        options: WriterOptions,
    ) -> Result<Self, BagError> {
        let mut w = BagWriter {
            base,
            directory,
            finished: Vec::new(),
            options,
            topics: Vec::new(),
            current: None,
            files: Vec::new(),
            message_count: 0,
            failure: None,
            splits: Vec::new(),
        };
        w.open_next()?;
        Ok(w)
    }

    /// What `ros2 bag record -o PATH` makes of PATH: a bag directory ([`BagWriter::create_dir`]),
    /// or, for a name ending in `.mcap`, a single file ([`BagWriter::create`]).
    pub fn create_bag(path: impl AsRef<Path>, options: WriterOptions) -> Result<Self, BagError> {
        let path = path.as_ref();
        if path.extension().is_some_and(|e| e == "mcap") {
            Self::create(path, options)
        } else {
            Self::create_dir(path, options)
        }
    }

    /// Creates the rosbag2 bag directory `dir` (which must not exist, as with `ros2 bag record
    /// -o`) with its first file `NAME_0.mcap` (NAME: the directory's name); `metadata.yaml` is
    /// written after each file is finished, so a split bag's completed files are listed even if
    /// the recorder dies.
    pub fn create_dir(dir: impl AsRef<Path>, options: WriterOptions) -> Result<Self, BagError> {
        options.validate()?;
        let dir = dir.as_ref().to_path_buf();
        let name = dir
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .filter(|n| !n.is_empty() && n != "." && n != "..")
            .ok_or_else(|| BagError::BagDirectory {
                path: dir.clone(),
                why: "needs a name".into(),
            })?;
        if dir.exists() {
            return Err(BagError::BagDirectory {
                path: dir.clone(),
                why: "already exists (rosbag2 does not write into an existing bag either)".into(),
            });
        }
        std::fs::create_dir_all(&dir).map_err(|source| BagError::Create {
            path: dir.clone(),
            source,
        })?;
        Self::start(dir.join(format!("{name}.mcap")), Some(dir), options)
    }

    /// Finishes the open file and, for a bag directory, rewrites its `metadata.yaml`.
    fn finish_current(&mut self) -> Result<(), BagError> {
        let Some(cur) = self.current.take() else {
            return Ok(());
        };
        let distro = self.options.ros_distro.as_deref();
        let compression = self.options.rosbag2_compression;
        let mut summary = finish_file(cur, &self.topics, distro, compression)?;
        if compression == Rosbag2Compression::File {
            if let Some(last) = self.files.last_mut() {
                *last = compress_file(last)?;
                summary.name = file_name(last);
            }
        }
        self.finished.push(summary);
        if let Some(dir) = &self.directory {
            let yaml = bag_metadata(
                &self.finished,
                &self.topics,
                distro.unwrap_or(""),
                compression,
            );
            let text = format!("rosbag2_bagfile_information:\n{}", indent(&yaml));
            let path = dir.join("metadata.yaml");
            let tmp = dir.join(".metadata.yaml.tmp");
            std::fs::write(&tmp, text)
                .and_then(|_| std::fs::rename(&tmp, &path))
                .map_err(|e| BagError::write_io(&path, e))?;
        }
        Ok(())
    }

    fn open_next(&mut self) -> Result<(), BagError> {
        let path = if self.options.splits() || self.directory.is_some() {
            split_path(&self.base, self.files.len())
        } else {
            self.base.clone()
        };
        let file = File::create(&path).map_err(|source| BagError::Create {
            path: path.clone(),
            source,
        })?;
        let size = Arc::new(AtomicU64::new(0));
        // Large buffer so camera frames go out in few syscalls; big writes bypass it anyway.
        let sink = SizedFile {
            inner: BufWriter::with_capacity(1 << 20, file),
            pos: 0,
            size: size.clone(),
        };
        let opts = mcap::WriteOptions::new()
            .profile("ros2")
            .library(concat!(
                "twinloop-bag/",
                env!("CARGO_PKG_VERSION"),
                " mcap-rust/0.26"
            ))
            .compression(self.options.compression.to_mcap())
            .chunk_size(Some(self.options.chunk_size_bytes));
        let mut mcap =
            mcap::Writer::with_options(sink, opts).map_err(|e| BagError::write_mcap(&path, e))?;
        let mut channel_ids = Vec::with_capacity(self.topics.len());
        for t in &self.topics {
            channel_ids
                .push(add_channel(&mut mcap, t).map_err(|e| BagError::write_mcap(&path, e))?);
        }
        self.files.push(path.clone());
        self.current = Some(OpenFile {
            path,
            mcap,
            size,
            topic_counts: vec![0; channel_ids.len()],
            channel_ids,
            first_log_time_ns: None,
            message_count: 0,
            log_time_range_ns: None,
        });
        Ok(())
    }

    fn fail(&mut self, e: BagError) -> BagError {
        self.failure = Some(e.to_string());
        e
    }

    fn check_usable(&self) -> Result<(), BagError> {
        match &self.failure {
            Some(f) => Err(BagError::WriterFailed(f.clone())),
            None => Ok(()),
        }
    }

    /// Declares a topic. `schema_text` is the full `ros2msg` text with every dependency appended
    /// (rosbag2's layout); the caller must supply it, since no bag is useful without it.
    pub fn add_topic(
        &mut self,
        topic: &str,
        type_name: &str,
        schema_text: &str,
        qos: &[QosProfile],
    ) -> Result<ChannelHandle, BagError> {
        self.add_topic_with_qos_yaml(topic, type_name, schema_text, qos_profiles_to_yaml(qos))
    }

    /// Like [`Self::add_topic`] with `offered_qos_profiles` already serialized (copied from another bag).
    pub fn add_topic_with_qos_yaml(
        &mut self,
        topic: &str,
        type_name: &str,
        schema_text: &str,
        qos_yaml: String,
    ) -> Result<ChannelHandle, BagError> {
        self.check_usable()?;
        let reject = |reason: &str| {
            Err(BagError::Topic {
                topic: topic.to_string(),
                reason: reason.to_string(),
            })
        };
        if topic.is_empty() {
            return reject("topic name is empty");
        }
        if type_name.split('/').count() != 3 || type_name.split('/').any(str::is_empty) {
            return reject("type must be fully qualified, like `sensor_msgs/msg/JointState`");
        }
        if schema_text.trim().is_empty() {
            return reject(
                "schema text is empty: supply the .msg definition with its dependencies",
            );
        }
        if let Some(i) = self.topics.iter().position(|t| t.topic == topic) {
            if self.topics.get(i).is_some_and(|t| t.type_name == type_name) {
                return Ok(ChannelHandle(i));
            }
            return reject("already recorded with a different type");
        }
        let def = TopicDef {
            topic: topic.to_string(),
            type_name: type_name.to_string(),
            schema_text: schema_text.to_string(),
            qos_yaml,
            sequence: 0,
        };
        if let Some(cur) = self.current.as_mut() {
            match add_channel(&mut cur.mcap, &def) {
                Ok(id) => {
                    cur.channel_ids.push(id);
                    cur.topic_counts.push(0);
                }
                Err(e) => {
                    let e = BagError::write_mcap(&cur.path, e);
                    return Err(self.fail(e));
                }
            }
        }
        self.topics.push(def);
        Ok(ChannelHandle(self.topics.len() - 1))
    }

    /// Writes one raw CDR payload as received (no decoding). Times are nanoseconds since the epoch.
    pub fn write(
        &mut self,
        channel: ChannelHandle,
        log_time_ns: u64,
        publish_time_ns: u64,
        cdr: &[u8],
    ) -> Result<(), BagError> {
        self.check_usable()?;
        if channel.0 >= self.topics.len() {
            return Err(BagError::UnknownChannel(channel.0));
        }
        if self.should_split(log_time_ns) {
            if let Err(e) = self.rotate() {
                return Err(self.fail(e));
            }
        }
        let Some(def) = self.topics.get_mut(channel.0) else {
            return Err(BagError::UnknownChannel(channel.0));
        };
        let sequence = def.sequence;
        def.sequence = def.sequence.wrapping_add(1);
        let Some(cur) = self.current.as_mut() else {
            return Err(BagError::WriterFailed("no open file".into()));
        };
        let Some(&channel_id) = cur.channel_ids.get(channel.0) else {
            return Err(BagError::UnknownChannel(channel.0));
        };
        let header = mcap::records::MessageHeader {
            channel_id,
            sequence,
            log_time: log_time_ns,
            publish_time: publish_time_ns,
        };
        let compressed;
        let data = if self.options.rosbag2_compression == Rosbag2Compression::Message {
            compressed = match zstd::bulk::compress(cdr, ROSBAG2_ZSTD_LEVEL) {
                Ok(c) => c,
                Err(e) => {
                    let e = BagError::write_io(&cur.path, e);
                    return Err(self.fail(e));
                }
            };
            &compressed[..]
        } else {
            cdr
        };
        if let Err(e) = cur.mcap.write_to_known_channel(&header, data) {
            let e = BagError::write_mcap(&cur.path, e);
            return Err(self.fail(e));
        }
        cur.first_log_time_ns.get_or_insert(log_time_ns);
        cur.message_count += 1;
        if let Some(n) = cur.topic_counts.get_mut(channel.0) {
            *n += 1;
        }
        cur.log_time_range_ns = Some(match cur.log_time_range_ns {
            Some((lo, hi)) => (lo.min(log_time_ns), hi.max(log_time_ns)),
            None => (log_time_ns, log_time_ns),
        });
        self.message_count += 1;
        Ok(())
    }

    fn should_split(&self, log_time_ns: u64) -> bool {
        let Some(cur) = &self.current else {
            return false;
        };
        if cur.message_count == 0 {
            return false;
        }
        let too_big = self
            .options
            .split_max_bytes
            .is_some_and(|max| cur.size.load(Ordering::Relaxed) >= max);
        let too_long = match (self.options.split_max_duration_ns, cur.first_log_time_ns) {
            (Some(max), Some(first)) => log_time_ns.saturating_sub(first) >= max,
            _ => false,
        };
        too_big || too_long
    }

    fn rotate(&mut self) -> Result<(), BagError> {
        self.finish_current()?;
        let closed = self.files.last().cloned();
        self.open_next()?;
        if let (Some(closed), Some(opened)) = (closed, self.files.last().cloned()) {
            self.splits.push(Split { closed, opened });
        }
        Ok(())
    }

    /// Finishes the open file and continues in the next one now (`ros2 bag record`'s
    /// `~/split_bagfile`). Needs a file name per split: a bag directory, or a file bag created
    /// with a split size or duration.
    pub fn split(&mut self) -> Result<(), BagError> {
        self.check_usable()?;
        if self.directory.is_none() && !self.options.splits() {
            return Err(BagError::WriterFailed(
                "a single-file bag cannot split: record into a bag directory (`-o DIR`) or give \
                 --max-bag-size / --max-bag-duration"
                    .into(),
            ));
        }
        self.rotate().map_err(|e| self.fail(e))
    }

    /// The splits made since the last call, oldest first.
    pub fn take_splits(&mut self) -> Vec<Split> {
        std::mem::take(&mut self.splits)
    }

    /// Files written so far (the last one still open).
    pub fn files(&self) -> &[PathBuf] {
        &self.files
    }

    /// Flushes the current chunk to disk, so a crash after this loses nothing before it.
    pub fn flush(&mut self) -> Result<(), BagError> {
        self.check_usable()?;
        let Some(cur) = self.current.as_mut() else {
            return Ok(());
        };
        let r = cur
            .mcap
            .flush()
            .map_err(|e| BagError::write_mcap(&cur.path, e));
        r.map_err(|e| self.fail(e))
    }

    /// Closes the last chunk and writes the summary section and footer.
    pub fn finish(mut self) -> Result<WrittenBag, BagError> {
        self.check_usable()?;
        self.finish_current()?;
        Ok(WrittenBag {
            files: std::mem::take(&mut self.files),
            message_count: self.message_count,
        })
    }
}

impl Drop for BagWriter {
    fn drop(&mut self) {
        if self.failure.is_none() {
            let _ = self.finish_current();
        }
    }
}

fn add_channel(mcap: &mut mcap::Writer<SizedFile>, t: &TopicDef) -> mcap::McapResult<u16> {
    let schema_id = mcap.add_schema(&t.type_name, "ros2msg", t.schema_text.as_bytes())?;
    let mut metadata = BTreeMap::new();
    metadata.insert("offered_qos_profiles".to_string(), t.qos_yaml.clone());
    mcap.add_channel(schema_id, &t.topic, "cdr", &metadata)
}

/// rosbag2's `BagMetadata` as its YAML encoder lays it out (rosbag2_storage/yaml.hpp), for
/// metadata version 8: every key that version's decoder requires.
#[derive(serde::Serialize)]
struct Rosbag2Metadata<'a> {
    version: u32,
    storage_identifier: &'static str,
    duration: Nanoseconds,
    starting_time: SinceEpoch,
    message_count: u64,
    topics_with_message_count: Vec<Rosbag2TopicInfo<'a>>,
    compression_format: &'static str,
    compression_mode: &'static str,
    relative_file_paths: Vec<String>,
    files: Vec<Rosbag2FileInfo>,
    custom_data: BTreeMap<String, String>,
    ros_distro: &'a str,
}

#[derive(serde::Serialize)]
struct Nanoseconds {
    nanoseconds: u64,
}

#[derive(serde::Serialize)]
struct SinceEpoch {
    nanoseconds_since_epoch: u64,
}

#[derive(serde::Serialize)]
struct Rosbag2TopicInfo<'a> {
    topic_metadata: Rosbag2Topic<'a>,
    message_count: u64,
}

#[derive(serde::Serialize)]
struct Rosbag2Topic<'a> {
    name: &'a str,
    #[serde(rename = "type")]
    type_name: &'a str,
    serialization_format: &'static str,
    offered_qos_profiles: &'a str,
    type_description_hash: &'static str,
}

#[derive(serde::Serialize)]
struct Rosbag2FileInfo {
    path: String,
    starting_time: SinceEpoch,
    duration: Nanoseconds,
    message_count: u64,
}

/// What the bag metadata says of one finished file.
struct FileSummary {
    name: String,
    /// Smallest and largest log time.
    range_ns: Option<(u64, u64)>,
    message_count: u64,
    /// Indexed like `BagWriter::topics` (topics added later have none in earlier files).
    topic_counts: Vec<u64>,
}

impl FileSummary {
    fn of(f: &OpenFile) -> FileSummary {
        FileSummary {
            name: f
                .path
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default(),
            range_ns: f.log_time_range_ns,
            message_count: f.message_count,
            topic_counts: f.topic_counts.clone(),
        }
    }
}

fn indent(yaml: &str) -> String {
    yaml.lines().map(|l| format!("  {l}\n")).collect()
}

/// rosbag2's bag metadata (version 8) of these files: one file's `serialized_metadata`, or a
/// bag directory's `metadata.yaml` (under its top-level key).
fn bag_metadata(
    files: &[FileSummary],
    topics: &[TopicDef],
    ros_distro: &str,
    compression: Rosbag2Compression,
) -> String {
    let (compression_mode, compression_format) = compression.metadata();
    let ranges: Vec<(u64, u64)> = files.iter().filter_map(|f| f.range_ns).collect();
    let start = ranges.iter().map(|r| r.0).min().unwrap_or(0);
    let end = ranges.iter().map(|r| r.1).max().unwrap_or(0);
    let count = |i: usize| {
        files
            .iter()
            .map(|f| f.topic_counts.get(i).copied().unwrap_or(0))
            .sum()
    };
    let meta = Rosbag2Metadata {
        version: 8,
        storage_identifier: "mcap",
        duration: Nanoseconds {
            nanoseconds: end - start,
        },
        starting_time: SinceEpoch {
            nanoseconds_since_epoch: start,
        },
        message_count: files.iter().map(|f| f.message_count).sum(),
        topics_with_message_count: topics
            .iter()
            .enumerate()
            .map(|(i, t)| (t, count(i)))
            .map(|(t, n)| Rosbag2TopicInfo {
                topic_metadata: Rosbag2Topic {
                    name: &t.topic,
                    type_name: &t.type_name,
                    serialization_format: "cdr",
                    offered_qos_profiles: &t.qos_yaml,
                    type_description_hash: "",
                },
                message_count: n,
            })
            .collect(),
        // rosbag2's own (file or message) compression; MCAP chunk compression is not it.
        compression_format,
        compression_mode,
        relative_file_paths: files.iter().map(|f| f.name.clone()).collect(),
        files: files
            .iter()
            .map(|f| {
                let (s, e) = f.range_ns.unwrap_or((0, 0));
                Rosbag2FileInfo {
                    path: f.name.clone(),
                    starting_time: SinceEpoch {
                        nanoseconds_since_epoch: s,
                    },
                    duration: Nanoseconds { nanoseconds: e - s },
                    message_count: f.message_count,
                }
            })
            .collect(),
        custom_data: BTreeMap::new(),
        ros_distro,
    };
    // Serializing plain strings and integers cannot fail; an empty string would only make
    // rosbag2 fall back to the summary, which it reads anyway.
    serde_yaml::to_string(&meta).unwrap_or_default()
}

/// `path` zstd-compressed to `path.zstd` (rosbag2's file compression); the original removed.
fn compress_file(path: &Path) -> Result<PathBuf, BagError> {
    let mut out = path.as_os_str().to_owned();
    out.push(".zstd");
    let out = PathBuf::from(out);
    let io = |e| BagError::write_io(&out, e);
    let src = File::open(path).map_err(|e| BagError::write_io(path, e))?;
    let dst = File::create(&out).map_err(io)?;
    let mut enc = zstd::Encoder::new(BufWriter::new(dst), ROSBAG2_ZSTD_LEVEL).map_err(io)?;
    std::io::copy(&mut std::io::BufReader::new(src), &mut enc).map_err(io)?;
    let mut w = enc.finish().map_err(io)?;
    std::io::Write::flush(&mut w).map_err(io)?;
    w.get_ref().sync_all().map_err(io)?;
    std::fs::remove_file(path).map_err(|e| BagError::write_io(path, e))?;
    Ok(out)
}

fn file_name(p: &Path) -> String {
    p.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}

fn finish_file(
    mut f: OpenFile,
    topics: &[TopicDef],
    ros_distro: Option<&str>,
    compression: Rosbag2Compression,
) -> Result<FileSummary, BagError> {
    let path = f.path.clone();
    let summary = FileSummary::of(&f);
    if let Some(distro) = ros_distro {
        let metadata = mcap::records::Metadata {
            name: "rosbag2".into(),
            metadata: BTreeMap::from([
                ("ROS_DISTRO".to_string(), distro.to_string()),
                (
                    "serialized_metadata".to_string(),
                    bag_metadata(std::slice::from_ref(&summary), topics, distro, compression),
                ),
            ]),
        };
        f.mcap
            .write_metadata(&metadata)
            .map_err(|e| BagError::write_mcap(&path, e))?;
    }
    f.mcap
        .finish()
        .map_err(|e| BagError::write_mcap(&path, e))?;
    let mut sink = f.mcap.into_inner();
    sink.inner
        .flush()
        .map_err(|e| BagError::write_io(&path, e))?;
    sink.inner
        .get_ref()
        .sync_all()
        .map_err(|e| BagError::write_io(&path, e))?;
    Ok(summary)
}
