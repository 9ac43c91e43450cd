//! Interop against independent Python peers: rclpy CDR, mcap + mcap-ros2-support, rosbags.
mod common;

use common::{peer, scratch};
use serde_json::Value;
use twinloop_bag::{
    BagReader, BagWriter, Compression, Durability, QosProfile, ReadFilter, WriterOptions,
};

fn hex(s: &str) -> Vec<u8> {
    (0..s.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(&s[i..i + 2], 16).unwrap())
        .collect()
}

fn to_hex(b: &[u8]) -> String {
    b.iter().map(|x| format!("{x:02x}")).collect()
}

/// Writes rclpy-serialized messages with our writer, returns the peer's description of them.
fn write_rclpy_bag(path: &std::path::Path, compression: Compression) -> Value {
    let p = peer(&["payloads", "3"]);
    let mut w = BagWriter::create(
        path,
        WriterOptions {
            compression,
            ..Default::default()
        },
    )
    .unwrap();
    write_peer_messages(&mut w, &p, QosProfile::sensor_data(5));
    w.finish().unwrap();
    p
}

/// Writes the peer's messages (`p["messages"]`), one topic each as they first appear:
/// `/chatter` latched, the others offered with `qos`.
fn write_peer_messages(w: &mut BagWriter, p: &Value, qos: QosProfile) {
    let mut handles = std::collections::HashMap::new();
    for m in p["messages"].as_array().unwrap() {
        let topic = m["topic"].as_str().unwrap();
        let ty = m["type"].as_str().unwrap();
        let h = *handles.entry(topic.to_string()).or_insert_with(|| {
            let qos = if topic == "/chatter" {
                QosProfile::latched()
            } else {
                qos
            };
            w.add_topic(topic, ty, p["schemas"][ty].as_str().unwrap(), &[qos])
                .unwrap()
        });
        w.write(
            h,
            m["log_time"].as_u64().unwrap(),
            m["publish_time"].as_u64().unwrap(),
            &hex(m["cdr"].as_str().unwrap()),
        )
        .unwrap();
    }
}

#[test]
fn our_files_decode_to_published_values_in_mcap_ros2_and_rosbags() {
    let dir = scratch("decode");
    for compression in [Compression::None, Compression::Zstd, Compression::Lz4] {
        let path = dir.join(format!("{compression:?}.mcap"));
        let sent = write_rclpy_bag(&path, compression);
        let sent = sent["messages"].as_array().unwrap();
        // For manual checks with other readers (tests/bag/foxglove_check.mjs).
        if let Some(keep) = std::env::var_os("TWINLOOP_BAG_KEEP") {
            std::fs::copy(
                &path,
                std::path::Path::new(&keep).join(path.file_name().unwrap()),
            )
            .unwrap();
        }
        let got = peer(&["decode", path.to_str().unwrap()]);
        assert_eq!(got["profile"], "ros2");
        for reader in ["mcap_ros2", "rosbags"] {
            let decoded = got[reader].as_array().unwrap();
            assert_eq!(
                decoded.len(),
                sent.len(),
                "{reader} {compression:?}: message count"
            );
            for (d, s) in decoded.iter().zip(sent) {
                assert_eq!(d["topic"], s["topic"], "{reader} {compression:?}");
                assert_eq!(d["type"], s["type"], "{reader} {compression:?}");
                assert_eq!(d["log_time"], s["log_time"], "{reader} {compression:?}");
                assert_eq!(
                    d["values"], s["values"],
                    "{reader} {compression:?}: {}",
                    s["topic"]
                );
                if reader == "mcap_ros2" {
                    assert_eq!(d["publish_time"], s["publish_time"]);
                }
            }
        }
        // rosbags parsed our integer-enum QoS: /chatter is transient-local (1), the rest volatile (2).
        assert_eq!(
            got["rosbags_durability"]["/chatter"],
            serde_json::json!([1])
        );
        assert_eq!(
            got["rosbags_durability"]["/joint_states"],
            serde_json::json!([2])
        );
        let qos = got["mcap_ros2"][0]["qos"].as_str().unwrap();
        assert!(
            qos.contains("reliability: ") && qos.contains("avoid_ros_namespace_conventions: false"),
            "{qos}"
        );
    }
}

fn read_all(path: &std::path::Path, filter: &ReadFilter) -> Vec<twinloop_bag::BagMessage> {
    let bag = BagReader::open(path).unwrap();
    bag.messages(filter).unwrap().map(|m| m.unwrap()).collect()
}

fn assert_same_messages(ours: &[twinloop_bag::BagMessage], theirs: &[Value], what: &str) {
    assert_eq!(ours.len(), theirs.len(), "{what}: message count");
    for (i, (o, t)) in ours.iter().zip(theirs).enumerate() {
        assert_eq!(&*o.topic, t["topic"].as_str().unwrap(), "{what} #{i}");
        assert_eq!(
            o.log_time_ns,
            t["log_time"].as_u64().unwrap(),
            "{what} #{i}"
        );
        assert_eq!(
            o.publish_time_ns,
            t["publish_time"].as_u64().unwrap(),
            "{what} #{i}"
        );
        assert_eq!(to_hex(&o.data), t["data"].as_str().unwrap(), "{what} #{i}");
    }
    assert!(
        ours.windows(2)
            .all(|w| w[0].log_time_ns <= w[1].log_time_ns),
        "{what}: not in log-time order"
    );
}

#[test]
fn reads_mcap_ros2_writer_files_in_log_time_order() {
    let dir = scratch("mcap_ros2");
    for comp in ["none", "zstd", "lz4"] {
        let path = dir.join(format!("{comp}.mcap"));
        let listing = peer(&["write-mcap-ros2", path.to_str().unwrap(), comp]);
        let theirs = listing.as_array().unwrap();
        let ours = read_all(&path, &ReadFilter::default());
        assert_same_messages(&ours, theirs, &format!("mcap_ros2 {comp}"));

        let bag = BagReader::open(&path).unwrap();
        assert!(
            bag.scan_report().is_none(),
            "indexed file should not need a scan"
        );
        let js = bag.topics().find(|t| t.topic == "/joint_states").unwrap();
        assert_eq!(js.type_name, "sensor_msgs/msg/JointState");
        assert_eq!(js.schema_encoding, "ros2msg");
        assert!(js.schema_text.contains("MSG: std_msgs/Header"));

        // Topic filter and start offset.
        let chatter: Vec<_> = theirs
            .iter()
            .filter(|t| t["topic"] == "/chatter")
            .cloned()
            .collect();
        let only = read_all(
            &path,
            &ReadFilter {
                topics: Some(vec!["/chatter".into()]),
                start_offset_ns: 0,
            },
        );
        assert_same_messages(&only, &chatter, "filtered");
        assert!(read_all(
            &path,
            &ReadFilter {
                topics: Some(vec!["/nope".into()]),
                start_offset_ns: 0
            }
        )
        .is_empty());
        let start = theirs[0]["log_time"].as_u64().unwrap();
        let late: Vec<_> = theirs
            .iter()
            .filter(|t| t["log_time"].as_u64().unwrap() >= start + 1_000_000_000)
            .cloned()
            .collect();
        let offset = read_all(
            &path,
            &ReadFilter {
                topics: None,
                start_offset_ns: 1_000_000_000,
            },
        );
        assert_same_messages(&offset, &late, "offset");
    }
}

#[test]
fn reads_rosbags_writer_files_with_qos() {
    let dir = scratch("rosbags");
    let out = peer(&["write-rosbags", dir.join("bag").to_str().unwrap(), "none"]);
    let file = out["files"][0].as_str().unwrap();
    let ours = read_all(std::path::Path::new(file), &ReadFilter::default());
    assert_same_messages(&ours, out["messages"].as_array().unwrap(), "rosbags");
    let bag = BagReader::open(file).unwrap();
    let chatter = bag.topics().find(|t| t.topic == "/chatter").unwrap();
    assert_eq!(chatter.qos_error, None);
    assert_eq!(chatter.qos.len(), 1, "qos yaml: {}", chatter.qos_yaml);
    assert_eq!(chatter.qos[0].durability, Durability::TransientLocal);
    assert_eq!(chatter.qos[0].depth, 1);
    // rosbags writes Jazzy's `serialized_metadata`, naming itself as the distro.
    assert_eq!(bag.info().ros_distro.as_deref(), Some("rosbags"));
}

#[test]
fn info_counts_agree_with_python_readers() {
    let dir = scratch("info");
    let ours_path = dir.join("ours.mcap");
    write_rclpy_bag(&ours_path, Compression::Zstd);
    let theirs_path = dir.join("theirs.mcap");
    peer(&["write-mcap-ros2", theirs_path.to_str().unwrap(), "lz4"]);
    for path in [ours_path, theirs_path] {
        let info = BagReader::open(&path).unwrap().info();
        let counts = peer(&["count", path.to_str().unwrap()]);
        for reader in ["mcap", "rosbags"] {
            let theirs = counts[reader].as_object().unwrap();
            assert_eq!(theirs.len(), info.topics.len(), "{reader}: topic count");
            for t in &info.topics {
                assert_eq!(
                    theirs[&t.topic].as_u64(),
                    Some(t.count),
                    "{reader} {}",
                    t.topic
                );
            }
        }
        let total: u64 = info.topics.iter().map(|t| t.count).sum();
        assert_eq!(info.message_count, total);
        assert_eq!(counts["rosbags_start"].as_u64(), Some(info.start_ns));
        // rosbags reports an exclusive end (last log time + 1).
        assert_eq!(counts["rosbags_end"].as_u64(), Some(info.end_ns + 1));
        let text = info.to_string();
        assert!(text.contains("Storage id:        mcap"), "{text}");
        assert!(
            text.contains(&format!("Messages:          {total}")),
            "{text}"
        );
        assert!(text.contains("| Serialization Format: cdr"), "{text}");
    }
}

#[test]
fn serialized_metadata_is_complete_for_rosbag2_and_read_by_rosbags() {
    let dir = scratch("serialized-metadata");
    let path = dir.join("meta.mcap");
    let p = peer(&["payloads", "2"]);
    let mut w = BagWriter::create(
        &path,
        WriterOptions {
            compression: Compression::Zstd,
            ros_distro: Some("kilted".into()),
            ..Default::default()
        },
    )
    .unwrap();
    write_peer_messages(&mut w, &p, QosProfile::default());
    // A topic without messages is listed too, with count 0.
    w.add_topic(
        "/unused",
        "std_msgs/msg/String",
        p["schemas"]["std_msgs/msg/String"].as_str().unwrap(),
        &[QosProfile::default()],
    )
    .unwrap();
    w.finish().unwrap();

    let info = BagReader::open(&path).unwrap().info();
    let out = peer(&["rosbag2-metadata", path.to_str().unwrap()]);
    assert_eq!(out["problems"], serde_json::json!([]), "{out}");
    let meta = &out["meta"];
    assert_eq!(meta["version"], 8);
    assert_eq!(meta["storage_identifier"], "mcap");
    assert_eq!(meta["ros_distro"], "kilted");
    assert_eq!(out["ros_distro"], "kilted");
    // MCAP chunk compression is not rosbag2's file/message compression.
    assert_eq!(meta["compression_format"], "");
    assert_eq!(meta["compression_mode"], "");
    assert_eq!(
        meta["relative_file_paths"],
        serde_json::json!(["meta.mcap"])
    );
    assert_eq!(meta["message_count"].as_u64(), Some(info.message_count));
    assert_eq!(
        meta["starting_time"]["nanoseconds_since_epoch"].as_u64(),
        Some(info.start_ns)
    );
    assert_eq!(
        meta["duration"]["nanoseconds"].as_u64(),
        Some(info.end_ns - info.start_ns)
    );
    assert_eq!(
        meta["files"][0]["message_count"].as_u64(),
        Some(info.message_count)
    );
    let listed = out["rosbags_listed"].as_object().unwrap();
    // Our reader lists the channel without messages too.
    assert_eq!(
        listed.len(),
        info.topics.len(),
        "{listed:?} vs {:?}",
        info.topics
    );
    assert_eq!(listed["/unused"], 0);
    for t in &info.topics {
        assert_eq!(listed[&t.topic].as_u64(), Some(t.count), "{}", t.topic);
        let read = out["rosbags_read"][&t.topic].as_u64().unwrap_or(0);
        assert_eq!(read, t.count, "{}", t.topic);
    }
    // Integer QoS enums at version 8, read back as the profiles we wrote.
    assert_eq!(
        out["rosbags_qos"]["/chatter"],
        serde_json::json!([["RELIABLE", "TRANSIENT_LOCAL"]])
    );
    assert_eq!(out["rosbags_start"].as_u64(), Some(info.start_ns));
    assert_eq!(out["rosbags_end"].as_u64(), Some(info.end_ns + 1));
}

fn sha256_hex(data: &[u8]) -> String {
    let out = std::process::Command::new("sha256sum")
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .and_then(|mut c| {
            use std::io::Write;
            c.stdin.take().unwrap().write_all(data)?;
            c.wait_with_output()
        })
        .unwrap();
    String::from_utf8_lossy(&out.stdout)[..64].to_string()
}

#[test]
fn bag_directories_both_ways_with_rosbags() {
    use common::{joint_state_topic, payload, T0};
    use twinloop_bag::{Bag, BagError};
    let dir = scratch("bag-directory");
    let bag_dir = dir.join("run_bag");
    let options = WriterOptions {
        split_max_bytes: Some(100_000),
        chunk_size_bytes: 16_384,
        ros_distro: Some("kilted".into()),
        ..Default::default()
    };
    let mut w = BagWriter::create_bag(&bag_dir, options.clone()).unwrap();
    let a = joint_state_topic(&mut w, "/a", &[]);
    let b = joint_state_topic(&mut w, "/b", &[QosProfile::latched()]);
    for i in 0..100u64 {
        let ch = if i % 10 == 0 { b } else { a };
        w.write(ch, T0 + i * 1_000_000, T0, &payload(i, 10_000))
            .unwrap();
    }
    let written = w.finish().unwrap();
    let names: Vec<String> = written
        .files
        .iter()
        .map(|f| f.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert!(names.len() >= 9, "{names:?}");
    assert_eq!(names[0], "run_bag_0.mcap");
    assert!(written.files.iter().all(|f| f.parent() == Some(&*bag_dir)));

    // rosbags' rosbag2 reader follows our metadata.yaml through every split file.
    let out = peer(&["rosbag2-dir", bag_dir.to_str().unwrap()]);
    assert_eq!(out["problems"], serde_json::json!([]), "{}", out["meta"]);
    assert_eq!(out["meta"]["relative_file_paths"], serde_json::json!(names));
    assert_eq!(out["meta"]["message_count"], 100);
    assert_eq!(out["meta"]["ros_distro"], "kilted");
    assert_eq!(
        out["rosbags_listed"],
        serde_json::json!({"/a": 90, "/b": 10})
    );
    let theirs = out["messages"].as_array().unwrap();
    assert_eq!(theirs.len(), 100);
    for (i, m) in theirs.iter().enumerate() {
        assert_eq!(m[1].as_u64(), Some(T0 + i as u64 * 1_000_000));
        assert_eq!(
            m[2].as_str().unwrap(),
            sha256_hex(&payload(i as u64, 10_000))
        );
    }

    // Ours reads the directory as one bag: topics merged, messages in order across files.
    let check_ours = |path: &std::path::Path| {
        let bag = Bag::open(path).unwrap();
        assert_eq!(bag.message_count(), 100);
        assert_eq!(bag.topics().count(), 2);
        assert_eq!(bag.time_bounds_ns(), (T0, T0 + 99_000_000));
        let got: Vec<_> = bag
            .messages(&ReadFilter::default())
            .unwrap()
            .map(|m| m.unwrap())
            .collect();
        assert_eq!(got.len(), 100);
        for (i, m) in got.iter().enumerate() {
            assert_eq!(m.data, payload(i as u64, 10_000));
            assert_eq!(bag.topic(m.channel_id).unwrap().topic, &*m.topic);
        }
        let late = bag
            .messages(&ReadFilter {
                topics: Some(vec!["/b".into()]),
                start_offset_ns: 45_000_000,
            })
            .unwrap()
            .count();
        assert_eq!(late, 5, "/b from 45 ms on: messages 50, 60, 70, 80, 90");
        let info = bag.info();
        assert_eq!((info.message_count, info.files.len()), (100, names.len()));
    };
    check_ours(&bag_dir);
    // Without metadata.yaml, the files in split-index order (run_bag_10 after run_bag_9).
    let bare = dir.join("bare");
    std::fs::create_dir(&bare).unwrap();
    for n in &names {
        std::fs::copy(bag_dir.join(n), bare.join(n)).unwrap();
    }
    check_ours(&bare);

    // rosbags' directory opens as a bag too.
    let theirs = peer(&[
        "write-rosbags",
        dir.join("rosbags").to_str().unwrap(),
        "none",
    ]);
    let bag = Bag::open(dir.join("rosbags")).unwrap();
    let ours: Vec<_> = bag
        .messages(&ReadFilter::default())
        .unwrap()
        .map(|m| m.unwrap())
        .collect();
    assert_same_messages(&ours, theirs["messages"].as_array().unwrap(), "rosbags dir");

    // What rosbag2 refuses, refused with the reason.
    let e = BagWriter::create_bag(&bag_dir, options).err().unwrap();
    assert!(
        matches!(e, BagError::BagDirectory { .. }) && e.to_string().contains("already exists"),
        "{e}"
    );
    let sqlite = dir.join("sqlite");
    std::fs::create_dir(&sqlite).unwrap();
    std::fs::write(
        sqlite.join("metadata.yaml"),
        "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n  relative_file_paths: [sqlite_0.db3]\n",
    )
    .unwrap();
    let e = Bag::open(&sqlite).err().unwrap();
    assert!(
        e.to_string().contains("sqlite3") && e.to_string().contains("-s mcap"),
        "{e}"
    );
    let empty = dir.join("empty");
    std::fs::create_dir(&empty).unwrap();
    assert!(Bag::open(&empty)
        .err()
        .unwrap()
        .to_string()
        .contains("no metadata.yaml"));
}
