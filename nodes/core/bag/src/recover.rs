//! Rewrites a damaged or unindexed bag (e.g. from a SIGKILLed recorder) as a complete MCAP file
//! or bag directory.

use std::path::Path;

use crate::bag::Bag;
use crate::reader::{ReadFilter, ScanReport};
use crate::writer::{BagWriter, WriterOptions};
use crate::BagError;

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RecoverReport {
    pub messages: u64,
    /// Present when the input (its first such file) had no usable summary (the usual case
    /// for a crashed writer).
    pub scan: Option<ScanReport>,
    /// Topics dropped because the input lacks what a ROS 2 bag needs (`topic: reason`).
    pub skipped_topics: Vec<String>,
}

/// Copies every readable message of `input` (a file or bag directory) into a new, fully indexed
/// `output` (`*.mcap`: a file, else a bag directory), file by file in log-time order, keeping
/// schemas and `offered_qos_profiles` verbatim. `output` must not split.
pub fn recover(
    input: impl AsRef<Path>,
    output: impl AsRef<Path>,
    options: WriterOptions,
) -> Result<RecoverReport, BagError> {
    if options.split_max_bytes.is_some() || options.split_max_duration_ns.is_some() {
        return Err(BagError::Options(
            "recover writes one file: remove the split options".into(),
        ));
    }
    let bag = Bag::open(&input)?;
    let mut writer = BagWriter::create_bag(output, options)?;
    let mut handles = std::collections::HashMap::new();
    let mut skipped_topics = Vec::new();
    for t in bag.topics() {
        match writer.add_topic_with_qos_yaml(
            &t.topic,
            &t.type_name,
            &t.schema_text,
            t.qos_yaml.clone(),
        ) {
            Ok(h) => {
                handles.insert(t.channel_id, h);
            }
            Err(BagError::Topic { reason, .. }) => {
                skipped_topics.push(format!("{}: {reason}", t.topic))
            }
            Err(e) => return Err(e),
        }
    }
    let mut messages = 0;
    for m in bag.messages(&ReadFilter::default())? {
        let m = m?;
        if let Some(&h) = handles.get(&m.channel_id) {
            writer.write(h, m.log_time_ns, m.publish_time_ns, &m.data)?;
            messages += 1;
        }
    }
    writer.finish()?;
    let scan = bag.scan_reports().next().map(|(_, s)| s.clone());
    Ok(RecoverReport {
        messages,
        scan,
        skipped_topics,
    })
}
