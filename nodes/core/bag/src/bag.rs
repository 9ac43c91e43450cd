//! A bag as `ros2 bag` names one: a single `.mcap` file, or a rosbag2 bag directory
//! (`metadata.yaml` listing its files, split bags included). Files are read in the order the
//! metadata lists them (rosbag2's sequential reader does the same); without a `metadata.yaml`,
//! a directory's `.mcap` files are taken in the order of their split index.

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};

use crate::reader::{BagMessage, BagReader, Messages, ReadFilter, ScanReport, TopicInfo};
use crate::{BagError, BagInfo};

/// The files of the bag at `path`: the file itself, or a bag directory's files.
pub fn bag_files(path: &Path) -> Result<Vec<PathBuf>, BagError> {
    Ok(layout(path)?.0)
}

/// The files, and whether each message is zstd-compressed (rosbag2's `--compression-mode
/// message`; `file` mode shows in the files' `.zstd` names).
fn layout(path: &Path) -> Result<(Vec<PathBuf>, bool), BagError> {
    if !path.is_dir() {
        return Ok((vec![path.to_path_buf()], false));
    }
    let bad = |why: String| BagError::BagDirectory {
        path: path.to_path_buf(),
        why,
    };
    let meta = path.join("metadata.yaml");
    if meta.exists() {
        let text =
            std::fs::read_to_string(&meta).map_err(|e| bad(format!("metadata.yaml: {e}")))?;
        let yaml: serde_yaml::Value =
            serde_yaml::from_str(&text).map_err(|e| bad(format!("metadata.yaml: {e}")))?;
        let info = yaml
            .get("rosbag2_bagfile_information")
            .ok_or_else(|| bad("metadata.yaml has no rosbag2_bagfile_information".into()))?;
        let storage = info
            .get("storage_identifier")
            .and_then(|s| s.as_str())
            .unwrap_or("");
        if storage != "mcap" {
            return Err(bad(format!(
                "storage `{storage}`: twinloop reads MCAP bags (record them with `-s mcap`)"
            )));
        }
        let files: Vec<PathBuf> = info
            .get("relative_file_paths")
            .and_then(|f| f.as_sequence())
            .map(|s| {
                s.iter()
                    .filter_map(|p| p.as_str())
                    .map(|p| path.join(p))
                    .collect()
            })
            .unwrap_or_default();
        if files.is_empty() {
            return Err(bad("metadata.yaml lists no relative_file_paths".into()));
        }
        let field = |k: &str| {
            info.get(k)
                .and_then(|s| s.as_str())
                .unwrap_or("")
                .to_ascii_lowercase()
        };
        let (mode, format) = (field("compression_mode"), field("compression_format"));
        let per_message = match mode.as_str() {
            "" | "none" => false,
            "file" | "message" if format == "zstd" => mode == "message",
            "file" | "message" => {
                return Err(bad(format!(
                    "compression format `{format}`: twinloop reads rosbag2's zstd compression"
                )))
            }
            _ => return Err(bad(format!("unknown compression_mode `{mode}`"))),
        };
        return Ok((files, per_message));
    }
    let mut files: Vec<PathBuf> = std::fs::read_dir(path)
        .map_err(|e| bad(e.to_string()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "mcap"))
        .collect();
    files.sort_by_key(|p| (split_index(p), p.clone()));
    if files.is_empty() {
        return Err(bad("no metadata.yaml and no .mcap file in it".into()));
    }
    Ok((files, false))
}

/// Where a bag's `.zstd` files are decompressed to be read, removed with the bag.
struct Unpacked(PathBuf);

impl Drop for Unpacked {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// `file.zstd` decompressed into `dir` (created on first use).
fn unpack(file: &Path, dir: &mut Option<Unpacked>) -> Result<PathBuf, BagError> {
    let err = |why: String| BagError::Decompress {
        path: file.to_path_buf(),
        why,
    };
    let d = match dir {
        Some(u) => u.0.clone(),
        None => {
            static N: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
            let n = N.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            let d =
                std::env::temp_dir().join(format!("twinloop-unzstd-{}-{n}", std::process::id()));
            std::fs::create_dir_all(&d)
                .map_err(|e| err(format!("cannot create {}: {e}", d.display())))?;
            *dir = Some(Unpacked(d.clone()));
            d
        }
    };
    let out = d.join(file.file_stem().unwrap_or_default());
    let src = std::fs::File::open(file).map_err(|source| BagError::Open {
        path: file.to_path_buf(),
        source,
    })?;
    let mut dst = std::fs::File::create(&out).map_err(|e| err(e.to_string()))?;
    zstd::stream::copy_decode(src, &mut dst).map_err(|e| err(e.to_string()))?;
    Ok(out)
}

/// `NAME_7.mcap` -> 7 (files without an index first).
fn split_index(p: &Path) -> Option<u64> {
    let stem = p.file_stem()?.to_str()?;
    stem.rsplit_once('_')?.1.parse().ok()
}

/// An open bag: one or more MCAP files read as one, topics merged by name.
pub struct Bag {
    path: PathBuf,
    parts: Vec<BagReader>,
    /// Merged topics by the bag-wide channel id.
    topics: BTreeMap<u16, TopicInfo>,
    /// Per file: its channel id -> the bag-wide one.
    ids: Vec<HashMap<u16, u16>>,
    start_ns: u64,
    end_ns: u64,
    /// rosbag2 message compression: each payload is a zstd frame.
    per_message_zstd: bool,
    /// The files as the bag names them (`parts` may read decompressed copies of them).
    sources: Vec<PathBuf>,
    _unpacked: Option<Unpacked>,
}

impl Bag {
    pub fn open(path: impl AsRef<Path>) -> Result<Bag, BagError> {
        let path = path.as_ref().to_path_buf();
        let (files, per_message_zstd) = layout(&path)?;
        let mut unpacked = None;
        let parts = files
            .iter()
            .map(|f| match f.extension().is_some_and(|e| e == "zstd") {
                true => BagReader::open(unpack(f, &mut unpacked)?),
                false => BagReader::open(f.clone()),
            })
            .collect::<Result<Vec<_>, _>>()?;
        let mut topics: BTreeMap<u16, TopicInfo> = BTreeMap::new();
        let mut by_name: HashMap<String, u16> = HashMap::new();
        let mut ids = Vec::with_capacity(parts.len());
        for part in &parts {
            let mut map = HashMap::new();
            for t in part.topics() {
                let id = match by_name.get(&t.topic) {
                    Some(&id) => {
                        if let Some(m) = topics.get_mut(&id) {
                            m.message_count += t.message_count;
                        }
                        id
                    }
                    None => {
                        let id = u16::try_from(topics.len() + 1).map_err(|_| {
                            BagError::BagDirectory {
                                path: path.clone(),
                                why: "more than 65535 topics".into(),
                            }
                        })?;
                        by_name.insert(t.topic.clone(), id);
                        topics.insert(
                            id,
                            TopicInfo {
                                channel_id: id,
                                ..t.clone()
                            },
                        );
                        id
                    }
                };
                map.insert(t.channel_id, id);
            }
            ids.push(map);
        }
        let nonempty: Vec<_> = parts.iter().filter(|p| p.message_count() > 0).collect();
        let start_ns = nonempty
            .iter()
            .map(|p| p.time_bounds_ns().0)
            .min()
            .unwrap_or(0);
        let end_ns = nonempty
            .iter()
            .map(|p| p.time_bounds_ns().1)
            .max()
            .unwrap_or(0);
        Ok(Bag {
            path,
            parts,
            topics,
            ids,
            start_ns,
            end_ns,
            per_message_zstd,
            sources: files,
            _unpacked: unpacked,
        })
    }

    /// What was opened: a file or a bag directory.
    pub fn path(&self) -> &Path {
        &self.path
    }
    /// The files, in reading order.
    pub fn files(&self) -> &[BagReader] {
        &self.parts
    }
    /// Topics ordered by (bag-wide) channel id.
    pub fn topics(&self) -> impl Iterator<Item = &TopicInfo> {
        self.topics.values()
    }
    pub fn topic(&self, channel_id: u16) -> Option<&TopicInfo> {
        self.topics.get(&channel_id)
    }
    pub fn message_count(&self) -> u64 {
        self.parts.iter().map(|p| p.message_count()).sum()
    }
    /// First and last log time (ns), both 0 for an empty bag.
    pub fn time_bounds_ns(&self) -> (u64, u64) {
        (self.start_ns, self.end_ns)
    }
    /// Files that had no usable summary and were read by a linear scan.
    pub fn scan_reports(&self) -> impl Iterator<Item = (&Path, &ScanReport)> {
        self.parts
            .iter()
            .filter_map(|p| p.scan_report().map(|s| (p.path(), s)))
    }

    /// Messages file by file, each file's in log-time order; `start_offset_ns` counts from the
    /// bag's first message. Channel ids are the bag-wide ones.
    pub fn messages(&self, filter: &ReadFilter) -> Result<BagMessages<'_>, BagError> {
        Ok(BagMessages {
            bag: self,
            filter: filter.clone(),
            part: 0,
            current: None,
        })
    }

    /// What `ros2 bag info` reports, for all the files.
    pub fn info(&self) -> BagInfo {
        let parts: Vec<BagInfo> = (self.parts.iter().zip(&self.sources))
            .map(|(p, source)| {
                let info = p.info();
                BagInfo {
                    files: vec![source.clone()],
                    size_bytes: std::fs::metadata(source).map_or(info.size_bytes, |m| m.len()),
                    ..info
                }
            })
            .collect();
        BagInfo::combine(&parts)
    }
}

/// Iterator over a [`Bag`]'s messages; yields an error at most once, then ends.
pub struct BagMessages<'a> {
    bag: &'a Bag,
    filter: ReadFilter,
    part: usize,
    current: Option<Messages<'a>>,
}

impl Iterator for BagMessages<'_> {
    type Item = Result<BagMessage, BagError>;

    fn next(&mut self) -> Option<Self::Item> {
        loop {
            if self.current.is_none() {
                let part = self.bag.parts.get(self.part)?;
                let from = self
                    .bag
                    .start_ns
                    .saturating_add(self.filter.start_offset_ns);
                let filter = ReadFilter {
                    topics: self.filter.topics.clone(),
                    start_offset_ns: from.saturating_sub(part.time_bounds_ns().0),
                };
                match part.messages(&filter) {
                    Ok(m) => self.current = Some(m),
                    Err(e) => {
                        self.part = usize::MAX;
                        return Some(Err(e));
                    }
                }
            }
            match self.current.as_mut()?.next() {
                Some(Ok(mut m)) => {
                    let ids = &self.bag.ids[self.part];
                    let Some(&id) = ids.get(&m.channel_id) else {
                        continue;
                    };
                    m.channel_id = id; // the topic name is the same in every file
                    if self.bag.per_message_zstd {
                        match zstd::decode_all(&m.data[..]) {
                            Ok(d) => m.data = d,
                            Err(e) => {
                                self.part = usize::MAX;
                                self.current = None;
                                return Some(Err(BagError::Decompress {
                                    path: self.bag.path.clone(),
                                    why: format!(
                                        "a message on {} does not decompress: {e}",
                                        m.topic
                                    ),
                                }));
                            }
                        }
                    }
                    return Some(Ok(m));
                }
                Some(Err(e)) => {
                    self.part = usize::MAX;
                    self.current = None;
                    return Some(Err(e));
                }
                None => {
                    self.current = None;
                    self.part += 1;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BagWriter, Rosbag2Compression, WriterOptions};

    fn round_trip(mode: Rosbag2Compression) -> (Vec<String>, Vec<Vec<u8>>) {
        let dir = std::env::temp_dir().join(format!(
            "twinloop-bag-rosbag2-zstd-{mode:?}-{}",
            std::process::id()
        ));
        let _ = std::fs::remove_dir_all(&dir);
        let bag = dir.join("b");
        let options = WriterOptions {
            rosbag2_compression: mode,
            split_max_bytes: Some(4096),
            ..WriterOptions::default()
        };
        let mut w = BagWriter::create_dir(&bag, options).unwrap();
        let a = w
            .add_topic("/a", "std_msgs/msg/String", "string data\n", &[])
            .unwrap();
        let payloads: Vec<Vec<u8>> = (0..100u8).map(|i| vec![i; 300]).collect();
        for (i, p) in payloads.iter().enumerate() {
            w.write(a, i as u64, i as u64, p).unwrap();
        }
        w.finish().unwrap();
        let mut names: Vec<String> = std::fs::read_dir(&bag)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        let opened = Bag::open(&bag).unwrap();
        // `bag info` names the bag's own files and sizes, not the decompressed copies.
        let info = opened.info();
        let mut listed: Vec<String> = (info.files.iter())
            .map(|f| f.file_name().unwrap().to_string_lossy().into_owned())
            .collect();
        listed.sort();
        let on_disk: Vec<&String> = names.iter().filter(|n| *n != "metadata.yaml").collect();
        assert_eq!(listed.iter().collect::<Vec<_>>(), on_disk, "{mode:?}");
        let disk_bytes: u64 = (info.files.iter())
            .map(|f| {
                std::fs::metadata(bag.join(f.file_name().unwrap()))
                    .unwrap()
                    .len()
            })
            .sum();
        assert_eq!(info.size_bytes, disk_bytes, "{mode:?}");
        let read: Vec<Vec<u8>> = opened
            .messages(&ReadFilter::default())
            .unwrap()
            .map(|m| m.unwrap().data)
            .collect();
        assert_eq!(read, payloads, "{mode:?}");
        let _ = std::fs::remove_dir_all(&dir);
        (names, read)
    }

    #[test]
    fn rosbag2_file_and_message_compression_read_back() {
        let (names, _) = round_trip(Rosbag2Compression::File);
        assert!(names.len() > 2, "split into several files: {names:?}");
        assert!(
            names
                .iter()
                .all(|n| n == "metadata.yaml" || n.ends_with(".mcap.zstd")),
            "{names:?}"
        );
        let (names, _) = round_trip(Rosbag2Compression::Message);
        assert!(names
            .iter()
            .all(|n| n == "metadata.yaml" || n.ends_with(".mcap")));
    }
}
