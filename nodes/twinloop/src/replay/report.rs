//! What `twinloop replay` says about a replay: which policy ran against the one the bag
//! names, and how the produced messages compare with the recorded ones.

use std::collections::HashMap;
use twinloop_bag::{Bag, ReadFilter};
use twinloop_common::Fnv;
use twinloop_msgs::*;

/// The live policy's `/policy/info` in the bag; `None` when it has none.
pub fn recorded_policy(reader: &Bag) -> anyhow::Result<Option<PolicyInfo>> {
    let topic = twinloop_graph::interfaces::POLICY_INFO.absolute();
    if let Some(t) = reader.topics().find(|t| t.topic == topic) {
        if t.type_name != PolicyInfo::TYPE_NAME {
            anyhow::bail!(
                "the bag's {topic} is a {}, not a {} (recorded by an older twinloop)",
                t.type_name,
                PolicyInfo::TYPE_NAME
            );
        }
    }
    let filter = ReadFilter {
        topics: Some(vec![topic.clone()]),
        ..Default::default()
    };
    let Some(m) = reader.messages(&filter)?.next() else {
        return Ok(None);
    };
    let info =
        from_cdr::<PolicyInfo>(&m?.data).map_err(|e| anyhow::anyhow!("decoding {topic}: {e}"))?;
    Ok(Some(info))
}

/// Which policy this replay runs, against the one the bag says ran.
pub fn policy_line(running: &PolicyInfo, recorded: Option<&PolicyInfo>) -> String {
    let topic = twinloop_graph::interfaces::POLICY_INFO.absolute();
    let this = format!(
        "`{}` ({}, digest {}) from {}",
        running.name, running.kind, running.digest, running.package
    );
    match recorded {
        None => format!("policy: {this}; the bag does not say which policy ran (no {topic})"),
        Some(r) if r.digest == running.digest => {
            format!("policy: {this}, the one the bag's {topic} says ran")
        }
        Some(r) => format!(
            "policy: {this}, NOT the one that ran: the bag's {topic} says `{}` ({}, digest {}) from {}; the replayed targets are not the live policy's",
            r.name, r.kind, r.digest, r.package
        ),
    }
}

/// Log time and CDR of each message of a topic.
pub type Stream = Vec<(u64, Vec<u8>)>;

pub fn digest(stream: &Stream) -> u64 {
    let mut d = Fnv::new();
    for (t, b) in stream {
        d.eat(&t.to_le_bytes());
        d.eat(b);
    }
    d.0
}

/// The header stamp of a CDR message that starts with a std_msgs/Header.
pub fn cdr_header_stamp_ns(cdr: &[u8]) -> Option<i64> {
    let le = matches!(cdr.get(..2)?, [0, 1] | [0, 3]);
    let word = |at: usize| -> Option<[u8; 4]> { cdr.get(at..at + 4)?.try_into().ok() };
    let (sec, nsec) = if le {
        (i32::from_le_bytes(word(4)?), u32::from_le_bytes(word(8)?))
    } else {
        (i32::from_be_bytes(word(4)?), u32::from_be_bytes(word(8)?))
    };
    Some(i64::from(sec) * 1_000_000_000 + i64::from(nsec))
}

/// Produced and recorded messages paired by header stamp: (recorded, paired, identical).
/// A live node publishes one message per input stamp (a cloud per camera set, a target per
/// driving message), so its outputs are compared with the replay's at the same stamps; stamps
/// one side skipped (a live node under load fuses only the newest set) are not pairs.
pub fn stamp_pairs(produced: &Stream, recorded: &Stream) -> (usize, usize, usize) {
    let by_stamp: HashMap<i64, &[u8]> = produced
        .iter()
        .filter_map(|(_, b)| Some((cdr_header_stamp_ns(b)?, b.as_slice())))
        .collect();
    let (mut paired, mut same) = (0, 0);
    for (_, b) in recorded {
        if let Some(p) = cdr_header_stamp_ns(b).and_then(|s| by_stamp.get(&s)) {
            paired += 1;
            same += usize::from(*p == b.as_slice());
        }
    }
    (recorded.len(), paired, same)
}

/// Largest joint-position difference between each produced arm command and the recorded one
/// nearest in header stamp.
pub fn nearest_command_diff(produced: &Stream, recorded: &Stream) -> Option<f64> {
    let decode = |v: &Stream| -> Vec<(i64, Vec<f64>)> {
        v.iter()
            .filter_map(|(_, b)| from_cdr::<JointTrajectory>(b).ok())
            .filter_map(|m| {
                Some((
                    m.header.stamp.as_nanos(),
                    m.points.first()?.positions.clone(),
                ))
            })
            .collect()
    };
    let (p, r) = (decode(produced), decode(recorded));
    if p.is_empty() || r.is_empty() {
        return None;
    }
    let mut worst: f64 = 0.0;
    for (s, q) in &p {
        let i = r.partition_point(|(t, _)| t < s);
        let near = [i.checked_sub(1), Some(i)]
            .into_iter()
            .flatten()
            .filter_map(|k| r.get(k))
            .min_by_key(|(t, _)| t.abs_diff(*s))?;
        let d = q
            .iter()
            .zip(&near.1)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        worst = worst.max(d);
    }
    Some(worst)
}

/// Prints how a produced topic compares with the recorded one; `Err` describes a difference.
/// `last_record_ns` is the log time of the producer's last record in the bag, where it has
/// them: the recorder stops between one topic and another, so a recorded output logged after
/// it may come from a tick whose record was never recorded, and cannot be reproduced.
pub fn compare(
    topic: &str,
    produced: &Stream,
    recorded: Option<&Stream>,
    by_stamp: bool,
    last_record_ns: Option<u64>,
) -> Result<(), String> {
    println!(
        "produced {topic}: {} messages, digest {:016x}",
        produced.len(),
        digest(produced)
    );
    let Some(rec) = recorded else {
        println!("recorded {topic}: none in the bag");
        return Err(format!("{topic}: none recorded"));
    };
    // The recorder stops before the nodes do: outputs produced from the bag's last inputs may
    // never have been recorded, so the recorded ones must be a prefix of the produced ones.
    let first_diff = rec
        .iter()
        .zip(produced)
        .position(|((_, a), (_, b))| a != b)
        .or((rec.len() > produced.len()).then_some(produced.len()));
    let unrecorded_cause = |i: usize| {
        i == produced.len() && last_record_ns.is_some_and(|l| rec[i..].iter().all(|(t, _)| *t > l))
    };
    if let Some(i) = first_diff.filter(|&i| unrecorded_cause(i)) {
        println!(
            "recorded {topic}: {} messages: the first {i} identical to the produced ones, byte for byte; \
             {} logged after the bag's last record of its producer, whose inputs the bag lacks",
            rec.len(),
            rec.len() - i
        );
        return Ok(());
    }
    let Some(i) = first_diff else {
        let more = produced.len() - rec.len();
        let tail = if more > 0 {
            format!(" ({more} more produced from the bag's last inputs)")
        } else {
            String::new()
        };
        println!(
            "recorded {topic}: {} messages: identical to the produced ones, byte for byte{tail}",
            rec.len()
        );
        return Ok(());
    };
    if by_stamp {
        let (n, paired, same) = stamp_pairs(produced, rec);
        println!(
            "recorded {topic} by stamp: {n} messages, {paired} at a produced stamp, {same} of those identical byte for byte"
        );
    }
    let near = if topic == twinloop_graph::interfaces::ARM_COMMAND.name {
        nearest_command_diff(produced, rec)
            .map(|d| format!("; each produced command within {d:.4} rad of the recorded one nearest in stamp"))
            .unwrap_or_default()
    } else {
        String::new()
    };
    println!(
        "recorded {topic}: {} messages: differ from the produced ones (first at #{i}){near}",
        rec.len()
    );
    Err(format!("{topic}: differs at #{i}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn live_outputs_are_paired_by_header_stamp() {
        let pose = |stamp_ns: i64, x: f64| {
            let m = PoseStamped {
                header: Header::new(stamp_ns, "panda_link0"),
                pose: Pose {
                    position: Point { x, y: 0.0, z: 0.0 },
                    ..Default::default()
                },
            };
            let b = to_cdr(&m).unwrap();
            assert_eq!(cdr_header_stamp_ns(&b), Some(stamp_ns));
            (0u64, b)
        };
        let produced = vec![
            pose(1_500_000_000, 1.0),
            pose(2_000_000_000, 2.0),
            pose(3_000_000_000, 3.0),
        ];
        let recorded = vec![
            pose(2_000_000_000, 2.0),
            pose(2_500_000_000, 2.0),
            pose(3_000_000_000, 3.5),
        ];
        assert_eq!(stamp_pairs(&produced, &recorded), (3, 2, 1));
        assert_eq!(cdr_header_stamp_ns(&[0, 1, 0]), None);
    }

    #[test]
    fn live_commands_are_compared_by_nearest_stamp() {
        let cmd = |stamp_ns: i64, q: f64| {
            let m = JointTrajectory {
                header: Header::new(stamp_ns, ""),
                joint_names: vec!["j".into()],
                points: vec![JointTrajectoryPoint {
                    positions: vec![q],
                    ..Default::default()
                }],
            };
            (stamp_ns as u64, to_cdr(&m).unwrap())
        };
        let produced = vec![cmd(10, 1.0), cmd(20, 2.0)];
        let recorded = vec![cmd(9, 1.25), cmd(22, 2.5), cmd(100, 9.0)];
        let d = nearest_command_diff(&produced, &recorded).unwrap();
        assert!((d - 0.5).abs() < 1e-12, "{d}");
        assert!(nearest_command_diff(&produced, &vec![]).is_none());
    }

    #[test]
    fn outputs_whose_producer_record_the_bag_lacks_are_not_a_difference() {
        let m = |log: u64, b: u8| (log, vec![b]);
        let produced = vec![m(10, 1), m(20, 2)];
        let recorded = vec![m(11, 1), m(21, 2), m(31, 3)];
        // The producer's last record was logged at 25: the third output's record is missing.
        assert!(compare("/t", &produced, Some(&recorded), false, Some(25)).is_ok());
        // Its record is in the bag (logged at 35): replay should have produced it.
        assert!(compare("/t", &produced, Some(&recorded), false, Some(35)).is_err());
        assert!(compare("/t", &produced, Some(&recorded), false, None).is_err());
        // A differing output is a difference whatever the records say.
        let changed = vec![m(11, 1), m(21, 9), m(31, 3)];
        assert!(compare("/t", &produced, Some(&changed), false, Some(25)).is_err());
    }
}
