//! Reads any ROS 2 MCAP (ours, rosbag2's, rosbags', the Python mcap writers'). Uses the summary
//! index when the file has one; otherwise (a crashed writer, an unindexed file) falls back to a
//! linear scan that keeps every chunk up to the first incomplete or damaged one.

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::fs::File;
use std::io::{Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use mcap::records::{op, ChunkIndex, MessageHeader, Record};
use mcap::sans_io::indexed_reader::{IndexedReadEvent, IndexedReader, IndexedReaderOptions};
use mcap::sans_io::linear_reader::{LinearReadEvent, LinearReader, LinearReaderOptions};
use mcap::sans_io::summary_reader::{SummaryReadEvent, SummaryReader};

use crate::qos::{qos_profiles_from_yaml, QosProfile};
use crate::BagError;

/// A topic (MCAP channel) of the bag.
#[derive(Debug, Clone, PartialEq)]
pub struct TopicInfo {
    pub channel_id: u16,
    pub topic: String,
    /// Full type name, e.g. `sensor_msgs/msg/JointState` (the schema name); empty if no schema.
    pub type_name: String,
    /// `ros2msg`, `ros2idl`, ... ; empty if the channel has no schema.
    pub schema_encoding: String,
    pub schema_text: String,
    /// The channel's message encoding (`cdr` for ROS 2), rosbag2's "serialization format".
    pub message_encoding: String,
    /// `offered_qos_profiles` exactly as stored (integer or string enums).
    pub qos_yaml: String,
    /// Parsed QoS; empty if absent or unparsable (see `qos_error`).
    pub qos: Vec<QosProfile>,
    pub qos_error: Option<String>,
    pub message_count: u64,
}

/// One message with its raw CDR payload.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BagMessage {
    pub channel_id: u16,
    pub topic: Arc<str>,
    pub sequence: u32,
    pub log_time_ns: u64,
    pub publish_time_ns: u64,
    pub data: Vec<u8>,
}

/// Which messages to iterate.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ReadFilter {
    /// Only these topics; `None` for all.
    pub topics: Option<Vec<String>>,
    /// Skip messages logged earlier than the bag's first message plus this.
    pub start_offset_ns: u64,
}

/// Set when the file had no usable summary and was read by a linear scan.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ScanReport {
    /// Bytes from the start of the file through the last complete record that was kept.
    pub valid_bytes: u64,
    pub file_bytes: u64,
    /// Whether the scan reached the end of the data section (false: the file was cut short).
    pub reached_data_end: bool,
    /// Why the scan stopped early, if it did.
    pub stopped_because: Option<String>,
}

/// An open bag file.
pub struct BagReader {
    path: PathBuf,
    file_bytes: u64,
    profile: String,
    library: String,
    ros_distro: Option<String>,
    /// Real or (after a scan) reconstructed index: chunk indexes and channels.
    index: mcap::Summary,
    /// Messages outside chunks (unchunked files), sorted by log time.
    loose: Vec<(MessageHeader, Vec<u8>)>,
    topics: BTreeMap<u16, TopicInfo>,
    topic_names: HashMap<u16, Arc<str>>,
    message_count: u64,
    start_ns: u64,
    end_ns: u64,
    compression: BTreeSet<String>,
    scan: Option<ScanReport>,
}

/// No sane bag has a chunk this big; a larger size field is damage, not data.
const MAX_CHUNK_BYTES: u64 = 1 << 30;

fn mcap_err(path: &Path, source: mcap::McapError) -> BagError {
    BagError::Mcap {
        path: path.to_path_buf(),
        source,
    }
}

fn io_err(path: &Path, source: std::io::Error) -> BagError {
    BagError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Reads magic and the header record (profile, library).
fn read_header(file: &mut File, path: &Path) -> Result<(String, String), BagError> {
    let not_mcap = || BagError::NotMcap {
        path: path.to_path_buf(),
    };
    let mut start = [0u8; 17];
    file.read_exact(&mut start).map_err(|_| not_mcap())?;
    if &start[..8] != mcap::MAGIC || start[8] != op::HEADER {
        return Err(not_mcap());
    }
    let len = u64::from_le_bytes(start[9..17].try_into().map_err(|_| not_mcap())?);
    if len > 1 << 20 {
        return Err(not_mcap());
    }
    let mut body = vec![0u8; len as usize];
    file.read_exact(&mut body).map_err(|_| not_mcap())?;
    match mcap::parse_record(op::HEADER, &body) {
        Ok(Record::Header(h)) => Ok((h.profile, h.library)),
        _ => Err(not_mcap()),
    }
}

fn read_summary(file: &mut File, file_bytes: u64) -> Option<mcap::Summary> {
    let limit = usize::try_from(file_bytes).unwrap_or(usize::MAX);
    let opts = mcap::sans_io::summary_reader::SummaryReaderOptions::default()
        .with_file_size(file_bytes)
        .with_record_length_limit(limit);
    let mut reader = SummaryReader::new_with_options(opts);
    while let Some(event) = reader.next_event() {
        match event.ok()? {
            SummaryReadEvent::ReadRequest(need) => {
                let n = file.read(reader.insert(need)).ok()?;
                reader.notify_read(n);
            }
            SummaryReadEvent::SeekRequest(to) => {
                let pos = file.seek(to).ok()?;
                reader.notify_seeked(pos);
            }
        }
    }
    reader.finish()
}

fn read_ros_distro(file: &mut File, index: &mcap::records::MetadataIndex) -> Option<String> {
    if index.name != "rosbag2" || index.length < 9 || index.length > 1 << 24 {
        return None;
    }
    file.seek(SeekFrom::Start(index.offset)).ok()?;
    let mut buf = vec![0u8; index.length as usize];
    file.read_exact(&mut buf).ok()?;
    match mcap::parse_record(*buf.first()?, buf.get(9..)?) {
        Ok(Record::Metadata(m)) => ros_distro_of(&m.metadata),
        _ => None,
    }
}

/// The distro from a `rosbag2` metadata record: Humble's `ROS_DISTRO` key, else the
/// `ros_distro` field of the `serialized_metadata` YAML (Jazzy and later, rosbags).
fn ros_distro_of(metadata: &BTreeMap<String, String>) -> Option<String> {
    if let Some(d) = metadata.get("ROS_DISTRO") {
        return Some(d.clone());
    }
    let yaml: serde_yaml::Value =
        serde_yaml::from_str(metadata.get("serialized_metadata")?).ok()?;
    // The record holds the bare bag metadata; metadata.yaml wraps it in a top-level key.
    let info = yaml.get("rosbag2_bagfile_information").unwrap_or(&yaml);
    info.get("ros_distro")?.as_str().map(str::to_string)
}

/// Accumulates what a linear scan finds.
#[derive(Default)]
struct Scan {
    schemas: HashMap<u16, Arc<mcap::Schema<'static>>>,
    channels: BTreeMap<u16, mcap::records::Channel>,
    chunk_indexes: Vec<ChunkIndex>,
    loose: Vec<(MessageHeader, Vec<u8>)>,
    counts: BTreeMap<u16, u64>,
    bounds: Option<(u64, u64)>,
    ros_distro: Option<String>,
}

impl Scan {
    fn note_message(&mut self, h: &MessageHeader) {
        *self.counts.entry(h.channel_id).or_insert(0) += 1;
        self.bounds = Some(match self.bounds {
            None => (h.log_time, h.log_time),
            Some((a, b)) => (a.min(h.log_time), b.max(h.log_time)),
        });
    }

    /// Takes a non-chunk record; returns false when it ends the data section.
    fn take(&mut self, record: Record<'_>) -> bool {
        match record {
            Record::Schema { header, data } => {
                let schema = mcap::Schema {
                    id: header.id,
                    name: header.name,
                    encoding: header.encoding,
                    data: data.into_owned().into(),
                };
                self.schemas.insert(header.id, Arc::new(schema));
            }
            Record::Channel(c) => {
                self.channels.insert(c.id, c);
            }
            Record::Message { header, data } => {
                self.note_message(&header);
                self.loose.push((header, data.into_owned()));
            }
            Record::Metadata(m) if m.name == "rosbag2" => {
                self.ros_distro = ros_distro_of(&m.metadata).or(self.ros_distro.take());
            }
            Record::DataEnd(_) | Record::Footer(_) => return false,
            _ => {}
        }
        true
    }

    /// Reads a whole chunk; only a chunk that decodes completely is kept.
    fn take_chunk(
        &mut self,
        header: mcap::records::ChunkHeader,
        data: &[u8],
        start: u64,
        length: u64,
    ) -> Result<(), String> {
        if header.uncompressed_size > MAX_CHUNK_BYTES || header.compressed_size > data.len() as u64
        {
            return Err(format!(
                "implausible chunk sizes {} / {}",
                header.compressed_size, header.uncompressed_size
            ));
        }
        let mut inner = Vec::new();
        for record in
            mcap::read::ChunkReader::new(header.clone(), data).map_err(|e| e.to_string())?
        {
            inner.push(record.map_err(|e| e.to_string())?);
        }
        let mut bounds: Option<(u64, u64)> = None;
        for record in inner {
            if let Record::Message { header: h, .. } = &record {
                self.note_message(h);
                bounds = Some(bounds.map_or((h.log_time, h.log_time), |(a, b)| {
                    (a.min(h.log_time), b.max(h.log_time))
                }));
            } else {
                self.take(record);
            }
        }
        let (message_start_time, message_end_time) =
            bounds.unwrap_or((header.message_start_time, header.message_end_time));
        self.chunk_indexes.push(ChunkIndex {
            message_start_time,
            message_end_time,
            chunk_start_offset: start,
            chunk_length: length,
            message_index_offsets: BTreeMap::new(),
            message_index_length: 0,
            compression: header.compression,
            compressed_size: header.compressed_size,
            uncompressed_size: header.uncompressed_size,
        });
        Ok(())
    }
}

fn linear_scan(
    file: &mut File,
    path: &Path,
    file_bytes: u64,
) -> Result<(Scan, ScanReport), BagError> {
    file.seek(SeekFrom::Start(0)).map_err(|e| io_err(path, e))?;
    let limit = usize::try_from(file_bytes).unwrap_or(usize::MAX);
    let options = LinearReaderOptions::default()
        .with_emit_chunks(true)
        .with_record_length_limit(limit);
    let mut reader = LinearReader::new_with_options(options);
    let mut read_pos = 0u64;
    let mut scan = Scan::default();
    // Records start after the 8-byte magic; each is opcode (1) + length (8) + body.
    let mut pos = mcap::MAGIC.len() as u64;
    let mut valid_bytes = pos;
    let mut reached_data_end = false;
    let mut stopped_because = None;
    while let Some(event) = reader.next_event() {
        match event {
            Ok(LinearReadEvent::ReadRequest(need)) => {
                // A damaged length can ask for anything; never buffer more than the file holds.
                let left =
                    usize::try_from(file_bytes.saturating_sub(read_pos)).unwrap_or(usize::MAX);
                let buf = reader.insert(need.max(1 << 16).min(left));
                let n = file.read(buf).map_err(|e| io_err(path, e))?;
                read_pos += n as u64;
                reader.notify_read(n);
            }
            Ok(LinearReadEvent::Record { data, opcode }) => {
                let start = pos;
                let length = 9 + data.len() as u64;
                pos += length;
                let record = match mcap::parse_record(opcode, data) {
                    Ok(r) => r,
                    Err(e) => {
                        stopped_because = Some(format!("unreadable record at byte {start}: {e}"));
                        break;
                    }
                };
                if let Record::Chunk { header, data } = record {
                    if let Err(e) = scan.take_chunk(header, &data, start, length) {
                        stopped_because = Some(format!("damaged chunk at byte {start}: {e}"));
                        break;
                    }
                } else if !scan.take(record) {
                    reached_data_end = true;
                    valid_bytes = pos;
                    break;
                }
                valid_bytes = pos;
            }
            Err(e) => {
                stopped_because = Some(format!(
                    "file ends inside a record after byte {valid_bytes}: {e}"
                ));
                break;
            }
        }
    }
    if !reached_data_end && stopped_because.is_none() {
        stopped_because = Some("file ends without a data-end record".into());
    }
    Ok((
        scan,
        ScanReport {
            valid_bytes,
            file_bytes,
            reached_data_end,
            stopped_because,
        },
    ))
}

impl BagReader {
    pub fn open(path: impl AsRef<Path>) -> Result<Self, BagError> {
        let path = path.as_ref().to_path_buf();
        let mut file = File::open(&path).map_err(|source| BagError::Open {
            path: path.clone(),
            source,
        })?;
        let file_bytes = file.metadata().map_err(|e| io_err(&path, e))?.len();
        let (profile, library) = read_header(&mut file, &path)?;

        // The index is trusted only if it is complete enough to answer every question.
        let summary = read_summary(&mut file, file_bytes).filter(|s| {
            let messages = s.stats.as_ref().map(|st| st.message_count);
            let chunks_fit = s.chunk_indexes.iter().all(|c| {
                c.uncompressed_size <= MAX_CHUNK_BYTES
                    && c.compressed_data_offset()
                        .ok()
                        .and_then(|o| o.checked_add(c.compressed_size))
                        .is_some_and(|end| end <= file_bytes)
            });
            let has_data = !s.channels.is_empty() && !s.chunk_indexes.is_empty();
            // Per-topic counts must be there too, or `info()` would report zeros.
            let counted = s.stats.as_ref().is_some_and(|st| {
                st.channel_message_counts.values().sum::<u64>() == st.message_count
            });
            chunks_fit && counted && (messages == Some(0) || has_data)
        });
        let (index, loose, counts, bounds, ros_distro, scan_report) = match summary {
            Some(s) => {
                let stats = s.stats.clone().unwrap_or_default();
                let distro = s
                    .metadata_indexes
                    .iter()
                    .find_map(|m| read_ros_distro(&mut file, m));
                let bounds = (stats.message_count > 0)
                    .then_some((stats.message_start_time, stats.message_end_time));
                (
                    s,
                    Vec::new(),
                    stats.channel_message_counts,
                    bounds,
                    distro,
                    None,
                )
            }
            None => {
                let (mut scan, report) = linear_scan(&mut file, &path, file_bytes)?;
                let mut channels = HashMap::new();
                for (id, c) in &scan.channels {
                    let schema = scan.schemas.get(&c.schema_id).cloned();
                    channels.insert(
                        *id,
                        Arc::new(mcap::Channel {
                            id: *id,
                            topic: c.topic.clone(),
                            schema,
                            message_encoding: c.message_encoding.clone(),
                            metadata: c.metadata.clone(),
                        }),
                    );
                }
                let index = mcap::Summary {
                    channels,
                    chunk_indexes: std::mem::take(&mut scan.chunk_indexes),
                    ..Default::default()
                };
                // Stable sort keeps file order for equal log times.
                scan.loose.sort_by_key(|(h, _)| h.log_time);
                (
                    index,
                    scan.loose,
                    scan.counts,
                    scan.bounds,
                    scan.ros_distro,
                    Some(report),
                )
            }
        };

        let mut topics = BTreeMap::new();
        let mut topic_names = HashMap::new();
        for (id, c) in &index.channels {
            let qos_yaml = c
                .metadata
                .get("offered_qos_profiles")
                .cloned()
                .unwrap_or_default();
            let (qos, qos_error) = match qos_profiles_from_yaml(&qos_yaml) {
                Ok(q) => (q, None),
                Err(e) => (Vec::new(), Some(e.to_string())),
            };
            let schema = c.schema.as_deref();
            topics.insert(
                *id,
                TopicInfo {
                    channel_id: *id,
                    topic: c.topic.clone(),
                    type_name: schema.map(|s| s.name.clone()).unwrap_or_default(),
                    schema_encoding: schema.map(|s| s.encoding.clone()).unwrap_or_default(),
                    schema_text: schema
                        .map(|s| String::from_utf8_lossy(&s.data).into_owned())
                        .unwrap_or_default(),
                    message_encoding: c.message_encoding.clone(),
                    qos_yaml,
                    qos,
                    qos_error,
                    message_count: counts.get(id).copied().unwrap_or(0),
                },
            );
            topic_names.insert(*id, Arc::<str>::from(c.topic.as_str()));
        }
        let compression = index
            .chunk_indexes
            .iter()
            .map(|c| c.compression.clone())
            .collect();
        let (start_ns, end_ns) = bounds.unwrap_or((0, 0));
        Ok(BagReader {
            path,
            file_bytes,
            profile,
            library,
            ros_distro,
            index,
            loose,
            message_count: counts.values().sum(),
            topics,
            topic_names,
            start_ns,
            end_ns,
            compression,
            scan: scan_report,
        })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }
    /// The MCAP header profile (`ros2` for ROS 2 bags).
    pub fn profile(&self) -> &str {
        &self.profile
    }
    pub fn library(&self) -> &str {
        &self.library
    }
    /// Topics ordered by channel id.
    pub fn topics(&self) -> impl Iterator<Item = &TopicInfo> {
        self.topics.values()
    }
    pub fn topic(&self, channel_id: u16) -> Option<&TopicInfo> {
        self.topics.get(&channel_id)
    }
    pub fn message_count(&self) -> u64 {
        self.message_count
    }
    /// First and last log time (ns), both 0 for an empty bag.
    pub fn time_bounds_ns(&self) -> (u64, u64) {
        (self.start_ns, self.end_ns)
    }
    /// `Some` when the file had no usable summary and was read by a linear scan.
    pub fn scan_report(&self) -> Option<&ScanReport> {
        self.scan.as_ref()
    }

    /// Messages in log-time order (file order among equal times).
    pub fn messages(&self, filter: &ReadFilter) -> Result<Messages<'_>, BagError> {
        let file = File::open(&self.path).map_err(|source| BagError::Open {
            path: self.path.clone(),
            source,
        })?;
        let start = self.start_ns.saturating_add(filter.start_offset_ns);
        let mut opts = IndexedReaderOptions::new()
            .starting_at(start)
            .with_record_length_limit(MAX_CHUNK_BYTES as usize);
        let allowed = match &filter.topics {
            Some(names) => {
                opts = opts.include_topics(names.clone());
                Some(
                    self.topics
                        .values()
                        .filter(|t| names.contains(&t.topic))
                        .map(|t| t.channel_id)
                        .collect(),
                )
            }
            None => None,
        };
        let indexed = IndexedReader::new_with_options(&self.index, opts)
            .map_err(|e| mcap_err(&self.path, e))?;
        Ok(Messages {
            bag: self,
            file,
            indexed,
            chunk_buf: Vec::new(),
            pending: None,
            indexed_done: false,
            loose_pos: 0,
            allowed,
            start,
            failed: false,
        })
    }

    /// What `ros2 bag info` reports.
    pub fn info(&self) -> crate::info::BagInfo {
        let mut topics: Vec<_> = self
            .topics
            .values()
            .map(|t| crate::info::TopicCount {
                topic: t.topic.clone(),
                type_name: t.type_name.clone(),
                count: t.message_count,
                serialization_format: t.message_encoding.clone(),
            })
            .collect();
        topics.sort_by(|a, b| a.topic.cmp(&b.topic));
        let compression = self
            .compression
            .iter()
            .map(|c| {
                if c.is_empty() {
                    "none".to_string()
                } else {
                    c.clone()
                }
            })
            .collect();
        crate::info::BagInfo {
            files: vec![self.path.clone()],
            size_bytes: self.file_bytes,
            ros_distro: self.ros_distro.clone(),
            start_ns: self.start_ns,
            end_ns: self.end_ns,
            message_count: self.message_count,
            compression,
            topics,
            recovered: self
                .scan
                .as_ref()
                .map(|s| !s.reached_data_end)
                .unwrap_or(false),
        }
    }
}

fn wanted(bag: &BagReader, allowed: Option<&BTreeSet<u16>>, start: u64, h: &MessageHeader) -> bool {
    h.log_time >= start
        && allowed.is_none_or(|a| a.contains(&h.channel_id))
        && bag.topic_names.contains_key(&h.channel_id)
}

/// Iterator over a bag's messages; yields an error at most once, then ends.
pub struct Messages<'a> {
    bag: &'a BagReader,
    file: File,
    indexed: IndexedReader,
    chunk_buf: Vec<u8>,
    pending: Option<BagMessage>,
    indexed_done: bool,
    loose_pos: usize,
    allowed: Option<BTreeSet<u16>>,
    start: u64,
    failed: bool,
}

impl Messages<'_> {
    fn wanted(&self, h: &MessageHeader) -> bool {
        wanted(self.bag, self.allowed.as_ref(), self.start, h)
    }

    fn message(&self, h: &MessageHeader, data: Vec<u8>) -> BagMessage {
        let topic = self
            .bag
            .topic_names
            .get(&h.channel_id)
            .cloned()
            .unwrap_or_else(|| Arc::from(""));
        BagMessage {
            channel_id: h.channel_id,
            topic,
            sequence: h.sequence,
            log_time_ns: h.log_time,
            publish_time_ns: h.publish_time,
            data,
        }
    }

    fn next_indexed(&mut self) -> Result<Option<BagMessage>, BagError> {
        let path = &self.bag.path;
        loop {
            let Some(event) = self.indexed.next_event() else {
                return Ok(None);
            };
            match event.map_err(|e| mcap_err(path, e))? {
                IndexedReadEvent::ReadChunkRequest { offset, length } => {
                    self.file
                        .seek(SeekFrom::Start(offset))
                        .map_err(|e| io_err(path, e))?;
                    self.chunk_buf.resize(length, 0);
                    self.file
                        .read_exact(&mut self.chunk_buf)
                        .map_err(|e| io_err(path, e))?;
                    self.indexed
                        .insert_chunk_record_data(offset, &self.chunk_buf)
                        .map_err(|e| mcap_err(path, e))?;
                }
                IndexedReadEvent::Message { header, data } => {
                    // Unknown channels cannot be published or decoded; skip them. The topic
                    // filter is applied here too: mcap's own filter passes everything when no
                    // channel matches the requested topics.
                    if wanted(self.bag, self.allowed.as_ref(), self.start, &header) {
                        let data = data.to_vec();
                        return Ok(Some(self.message(&header, data)));
                    }
                }
            }
        }
    }

    fn next_loose(&mut self) -> Option<usize> {
        while let Some((h, _)) = self.bag.loose.get(self.loose_pos) {
            if self.wanted(h) {
                return Some(self.loose_pos);
            }
            self.loose_pos += 1;
        }
        None
    }
}

impl Iterator for Messages<'_> {
    type Item = Result<BagMessage, BagError>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.failed {
            return None;
        }
        if self.pending.is_none() && !self.indexed_done {
            match self.next_indexed() {
                Ok(Some(m)) => self.pending = Some(m),
                Ok(None) => self.indexed_done = true,
                Err(e) => {
                    self.failed = true;
                    return Some(Err(e));
                }
            }
        }
        let loose = self.next_loose();
        let loose_time = loose
            .and_then(|i| self.bag.loose.get(i))
            .map(|(h, _)| h.log_time);
        match (&self.pending, loose_time) {
            (Some(p), Some(t)) if t < p.log_time_ns => {}
            (Some(_), _) => return self.pending.take().map(Ok),
            (None, None) => return None,
            (None, Some(_)) => {}
        }
        let (h, data) = self.bag.loose.get(loose?)?;
        self.loose_pos += 1;
        Some(Ok(self.message(h, data.clone())))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ros_distro_from_either_metadata_form() {
        let humble = BTreeMap::from([("ROS_DISTRO".to_string(), "humble".to_string())]);
        assert_eq!(ros_distro_of(&humble).as_deref(), Some("humble"));
        let jazzy_yaml = "rosbag2_bagfile_information:\n  version: 9\n  storage_identifier: mcap\n  ros_distro: jazzy\n";
        let jazzy = BTreeMap::from([("serialized_metadata".to_string(), jazzy_yaml.to_string())]);
        assert_eq!(ros_distro_of(&jazzy).as_deref(), Some("jazzy"));
        let bare_yaml = "version: 9\nros_distro: kilted\n".to_string();
        let bare = BTreeMap::from([("serialized_metadata".to_string(), bare_yaml)]);
        assert_eq!(ros_distro_of(&bare).as_deref(), Some("kilted"));
        let junk = BTreeMap::from([("serialized_metadata".to_string(), "{[".to_string())]);
        assert_eq!(ros_distro_of(&junk), None);
    }
}
