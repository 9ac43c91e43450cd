//! Crashes, truncation, full disks, splitting and hostile input.
mod common;

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

use common::{joint_state_topic, payload, peer, scratch, write_synthetic, Lcg, T0};
use twinloop_bag::{
    recover, BagError, BagReader, BagWriter, Compression, QosProfile, ReadFilter, WriterOptions,
};

fn small_chunks(compression: Compression) -> WriterOptions {
    WriterOptions {
        compression,
        chunk_size_bytes: 4096,
        ..Default::default()
    }
}

/// Messages per chunk and the byte where each chunk ends, from the complete file's index.
fn chunk_layout(path: &Path) -> Vec<(u64, u64)> {
    let buf = std::fs::read(path).unwrap();
    let summary = mcap::Summary::read(&buf).unwrap().unwrap();
    let mut chunks = summary.chunk_indexes.clone();
    chunks.sort_by_key(|c| c.chunk_start_offset);
    chunks
        .iter()
        .map(|c| {
            let n = summary.stream_chunk(&buf, c).unwrap().count() as u64;
            (c.chunk_start_offset + c.chunk_length, n)
        })
        .collect()
}

/// The reader yields exactly messages 0..n (checked through their payload index).
fn assert_prefix(path: &Path, expected: u64, len: usize) {
    let bag = BagReader::open(path).unwrap();
    let got: Vec<_> = bag
        .messages(&ReadFilter::default())
        .unwrap()
        .map(|m| m.unwrap())
        .collect();
    assert_eq!(got.len() as u64, expected, "{}", path.display());
    for (i, m) in got.iter().enumerate() {
        assert_eq!(
            m.data,
            payload(i as u64, len),
            "message {i} of {}",
            path.display()
        );
        assert_eq!(m.log_time_ns, T0 + i as u64 * 1_000_000);
    }
    assert_eq!(bag.message_count(), expected);
}

#[test]
fn truncated_files_keep_every_complete_chunk_and_recover() {
    let dir = scratch("truncate");
    for compression in [Compression::None, Compression::Zstd, Compression::Lz4] {
        let full = dir.join(format!("full-{compression:?}.mcap"));
        write_synthetic(&full, small_chunks(compression), 3000, 100);
        let layout = chunk_layout(&full);
        assert!(layout.len() > 20, "want many chunks, got {}", layout.len());
        let bytes = std::fs::read(&full).unwrap();
        let data_end = layout.last().unwrap().0;
        let mut rng = Lcg(7 + compression as u64);
        let mut cuts: Vec<u64> = (0..20)
            .map(|_| 200 + rng.next() % (data_end + 200))
            .collect();
        cuts.extend(layout.iter().take(3).map(|c| c.0)); // exactly at chunk boundaries
        for cut in cuts {
            let cut = cut.min(bytes.len() as u64);
            let path = dir.join("cut.mcap");
            std::fs::write(&path, &bytes[..cut as usize]).unwrap();
            let expected: u64 = layout.iter().filter(|c| c.0 <= cut).map(|c| c.1).sum();
            let bag = BagReader::open(&path).unwrap();
            let report = bag.scan_report().expect("a cut file has no summary");
            assert!(!report.reached_data_end);
            assert!(report.valid_bytes <= cut);
            if expected > 0 {
                assert_eq!(bag.topics().count(), 2, "channels precede the first chunk");
            }
            assert_prefix(&path, expected, 100);
            let only_tf = ReadFilter {
                topics: Some(vec!["/tf_static".into()]),
                start_offset_ns: 0,
            };
            let tf: Vec<_> = bag
                .messages(&only_tf)
                .unwrap()
                .map(|m| m.unwrap())
                .collect();
            assert_eq!(
                tf.len() as u64,
                expected / 10,
                "every 10th message is on /tf_static"
            );
            assert!(tf.iter().all(|m| &*m.topic == "/tf_static"));
            let fixed = dir.join("fixed.mcap");
            let r = recover(&path, &fixed, WriterOptions::default()).unwrap();
            assert_eq!(r.messages, expected);
            assert!(
                BagReader::open(&fixed).unwrap().scan_report().is_none(),
                "recovered file is indexed"
            );
            assert_prefix(&fixed, expected, 100);
        }
    }
    // The Python readers accept a recovered file.
    let counts = peer(&["count", dir.join("fixed.mcap").to_str().unwrap()]);
    let n = BagReader::open(dir.join("fixed.mcap"))
        .unwrap()
        .message_count();
    let total: u64 = counts["mcap"]
        .as_object()
        .unwrap()
        .values()
        .map(|v| v.as_u64().unwrap())
        .sum();
    assert_eq!(total, n);
}

const CHILD_ENV: &str = "TWINLOOP_BAG_CHILD_WRITER";

/// Not a test: the child process of the SIGKILL and full-disk tests (runs only with CHILD_ENV).
#[test]
#[ignore]
fn child_writer() {
    let Some(path) = std::env::var_os(CHILD_ENV) else {
        return;
    };
    let mut w = BagWriter::create(&path, small_chunks(Compression::Zstd)).unwrap();
    let ch = joint_state_topic(&mut w, "/joint_states", &[QosProfile::default()]);
    for i in 0.. {
        if let Err(e) = w.write(ch, T0 + i * 1_000_000, T0 + i * 1_000_000, &payload(i, 100)) {
            println!("WRITE-ERROR {e}");
            return;
        }
    }
}

fn spawn_child(path: &Path, shell_prefix: &str) -> std::process::Child {
    let exe = std::env::current_exe().unwrap();
    Command::new("bash")
        .arg("-c")
        .arg(format!("{shell_prefix} exec \"$0\" child_writer --exact --ignored --nocapture --test-threads 1"))
        .arg(exe)
        .env(CHILD_ENV, path)
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap()
}

#[test]
fn sigkilled_writer_leaves_a_readable_recoverable_file() {
    let dir = scratch("sigkill");
    let path = dir.join("killed.mcap");
    let mut child = spawn_child(&path, "");
    let deadline = Instant::now() + Duration::from_secs(60);
    while std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0) < 3 << 20 {
        assert!(
            Instant::now() < deadline,
            "child writer produced too little"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    let bag = BagReader::open(&path).unwrap();
    assert!(bag.scan_report().is_some());
    let n = bag.message_count();
    assert!(n > 1000, "only {n} messages survived");
    assert_prefix(&path, n, 100);
    let fixed = dir.join("fixed.mcap");
    assert_eq!(
        recover(&path, &fixed, WriterOptions::default())
            .unwrap()
            .messages,
        n
    );
    assert_prefix(&fixed, n, 100);
}

#[test]
fn full_disk_is_a_clear_error_and_keeps_what_was_written() {
    // A real ENOSPC device.
    let mut w = BagWriter::create("/dev/full", WriterOptions::default()).unwrap();
    let ch = joint_state_topic(&mut w, "/a", &[]);
    let err = (0..10_000)
        .find_map(|i| w.write(ch, i, i, &payload(i, 1000)).err())
        .expect("writing to /dev/full must fail");
    assert!(matches!(err, BagError::NoSpace { .. }), "{err:?}");
    assert!(err.to_string().contains("no space left"), "{err}");
    assert!(matches!(
        w.write(ch, 0, 0, b"x"),
        Err(BagError::WriterFailed(_))
    ));
    drop(w);

    // A file-size limit (what a full disk looks like to the writer) in a child process.
    let dir = scratch("full");
    let path = dir.join("limited.mcap");
    let out = spawn_child(&path, "trap '' XFSZ; ulimit -f 512;")
        .wait_with_output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("WRITE-ERROR no space left"),
        "child said: {stdout}"
    );
    let size = std::fs::metadata(&path).unwrap().len();
    assert!(size <= 512 * 1024);
    let bag = BagReader::open(&path).unwrap();
    assert!(
        bag.message_count() > 500,
        "{} messages kept in {size} bytes",
        bag.message_count()
    );
    assert_prefix(&path, bag.message_count(), 100);
}

#[test]
fn unwritable_path_is_a_clear_error() {
    let err = BagWriter::create("/nonexistent-dir/x.mcap", WriterOptions::default())
        .err()
        .unwrap();
    assert!(matches!(err, BagError::Create { .. }), "{err:?}");
    assert!(err.to_string().contains("/nonexistent-dir/x.mcap"));
}

#[test]
fn splits_by_size_and_duration_with_all_topics_in_each_file() {
    let dir = scratch("split");
    let by_size = WriterOptions {
        split_max_bytes: Some(100_000),
        chunk_size_bytes: 16_384,
        ..Default::default()
    };
    let mut w = BagWriter::create(dir.join("size.mcap"), by_size).unwrap();
    let a = joint_state_topic(&mut w, "/a", &[]);
    let b = joint_state_topic(&mut w, "/b", &[QosProfile::latched()]);
    for i in 0..100u64 {
        w.write(
            if i == 0 { b } else { a },
            T0 + i * 1_000_000,
            T0,
            &payload(i, 10_000),
        )
        .unwrap();
    }
    let bag = w.finish().unwrap();
    assert_eq!(bag.message_count, 100);
    assert!(
        bag.files.len() >= 9 && bag.files.len() <= 11,
        "{:?}",
        bag.files
    );
    let mut next = 0u64;
    for (k, f) in bag.files.iter().enumerate() {
        assert_eq!(
            f.file_name().unwrap().to_str().unwrap(),
            format!("size_{k}.mcap")
        );
        let r = BagReader::open(f).unwrap();
        assert_eq!(
            r.topics().count(),
            2,
            "every split file declares every topic"
        );
        assert!(r.scan_report().is_none());
        for m in r.messages(&ReadFilter::default()).unwrap() {
            assert_eq!(m.unwrap().data, payload(next, 10_000));
            next += 1;
        }
    }
    assert_eq!(next, 100);
    let parts: Vec<_> = bag
        .files
        .iter()
        .map(|f| BagReader::open(f).unwrap().info())
        .collect();
    let all = twinloop_bag::BagInfo::combine(&parts);
    assert_eq!(
        (all.message_count, all.files.len(), all.topics.len()),
        (100, bag.files.len(), 2)
    );
    assert_eq!((all.start_ns, all.end_ns), (T0, T0 + 99_000_000));
    assert_eq!(
        all.topics.iter().find(|t| t.topic == "/a").map(|t| t.count),
        Some(99)
    );

    let by_time = WriterOptions {
        split_max_duration_ns: Some(1_000_000_000),
        ..Default::default()
    };
    let mut w = BagWriter::create(dir.join("time.mcap"), by_time).unwrap();
    let a = joint_state_topic(&mut w, "/a", &[]);
    for i in 0..35u64 {
        w.write(a, T0 + i * 100_000_000, T0, &payload(i, 10))
            .unwrap();
    }
    let bag = w.finish().unwrap();
    let counts: Vec<u64> = bag
        .files
        .iter()
        .map(|f| BagReader::open(f).unwrap().message_count())
        .collect();
    assert_eq!(counts, vec![10, 10, 10, 5]);
}

#[test]
fn rejects_bad_options_and_topics() {
    let dir = scratch("bad");
    assert!(matches!(
        BagWriter::create(
            dir.join("x.mcap"),
            WriterOptions {
                chunk_size_bytes: 0,
                ..Default::default()
            }
        ),
        Err(BagError::Options(_))
    ));
    let mut w = BagWriter::create(dir.join("x.mcap"), WriterOptions::default()).unwrap();
    assert!(matches!(
        w.add_topic("/a", "JointState", "int32 x", &[]),
        Err(BagError::Topic { .. })
    ));
    assert!(matches!(
        w.add_topic("/a", "pkg/msg/T", "  ", &[]),
        Err(BagError::Topic { .. })
    ));
    let h = w.add_topic("/a", "pkg/msg/T", "int32 x", &[]).unwrap();
    assert_eq!(w.add_topic("/a", "pkg/msg/T", "int32 x", &[]).unwrap(), h);
    assert!(matches!(
        w.add_topic("/a", "pkg/msg/U", "int32 x", &[]),
        Err(BagError::Topic { .. })
    ));
    let opts: Result<WriterOptions, _> =
        serde_json::from_str(r#"{"compression": "zstd", "chunk_size": 5}"#);
    assert!(opts.is_err(), "unknown fields are rejected");
}

#[test]
fn hostile_input_never_panics() {
    let dir = scratch("hostile");
    for (name, bytes) in [
        ("empty", &b""[..]),
        ("text", &b"hello, not an mcap file at all"[..]),
        ("magic", mcap::MAGIC),
    ] {
        let p = dir.join(name);
        std::fs::write(&p, bytes).unwrap();
        assert!(
            matches!(BagReader::open(&p), Err(BagError::NotMcap { .. })),
            "{name}"
        );
    }
    let good = dir.join("good.mcap");
    write_synthetic(&good, small_chunks(Compression::Zstd), 500, 50);
    let bytes = std::fs::read(&good).unwrap();
    let mut rng = Lcg(99);
    for _ in 0..300 {
        let mut b = bytes.clone();
        for _ in 0..1 + rng.next() % 4 {
            let at = (rng.next() as usize) % b.len();
            b[at] = rng.next() as u8;
        }
        let p = dir.join("flipped.mcap");
        std::fs::write(&p, &b).unwrap();
        if let Ok(bag) = BagReader::open(&p) {
            let _ = bag.info().to_string();
            // Iteration may end in an error, but must end.
            let _ = bag
                .messages(&ReadFilter::default())
                .map(|it| it.take(10_000).count());
        }
    }
}

#[test]
fn ros_distro_metadata_round_trips() {
    let dir = scratch("distro");
    let path = dir.join("d.mcap");
    write_synthetic(
        &path,
        WriterOptions {
            ros_distro: Some("kilted".into()),
            ..Default::default()
        },
        10,
        10,
    );
    let info = BagReader::open(&path).unwrap().info();
    assert_eq!(info.ros_distro.as_deref(), Some("kilted"));
    assert!(info.to_string().contains("ROS Distro:        kilted"));
    let without = dir.join("n.mcap");
    write_synthetic(&without, WriterOptions::default(), 10, 10);
    assert_eq!(BagReader::open(&without).unwrap().info().ros_distro, None);
    assert!(WriterOptions {
        ros_distro: Some("kil ted".into()),
        ..Default::default()
    }
    .validate()
    .is_err());
}

#[test]
fn truncated_foreign_file_reads_its_complete_chunks_in_log_time_order() {
    // mcap_ros2 puts schemas and channels inside chunks and interleaves log times.
    let dir = scratch("foreign");
    let full = dir.join("full.mcap");
    common::peer(&["write-mcap-ros2", full.to_str().unwrap(), "zstd"]);
    let buf = std::fs::read(&full).unwrap();
    let summary = mcap::Summary::read(&buf).unwrap().unwrap();
    let mut chunks = summary.chunk_indexes.clone();
    chunks.sort_by_key(|c| c.chunk_start_offset);
    assert!(chunks.len() > 5);
    for k in [1, chunks.len() / 2, chunks.len() - 1] {
        let cut = (chunks[k - 1].chunk_start_offset + chunks[k - 1].chunk_length + 5) as usize;
        let mut expected: Vec<(u64, Vec<u8>)> = chunks[..k]
            .iter()
            .flat_map(|c| {
                summary
                    .stream_chunk(&buf, c)
                    .unwrap()
                    .map(|m| m.unwrap())
                    .map(|m| (m.log_time, m.data.into_owned()))
                    .collect::<Vec<_>>()
            })
            .collect();
        expected.sort_by_key(|e| e.0);
        let path = dir.join("cut.mcap");
        std::fs::write(&path, &buf[..cut]).unwrap();
        let bag = BagReader::open(&path).unwrap();
        assert!(bag.scan_report().is_some());
        assert_eq!(bag.topics().count(), 2);
        let got: Vec<(u64, Vec<u8>)> = bag
            .messages(&ReadFilter::default())
            .unwrap()
            .map(|m| m.unwrap())
            .map(|m| (m.log_time_ns, m.data))
            .collect();
        assert_eq!(got, expected, "cut after chunk {k}");
    }
}
