#![allow(dead_code)]
use std::path::{Path, PathBuf};
use std::process::Command;

use twinloop_bag::{BagWriter, ChannelHandle, QosProfile, WriterOptions};

pub fn workspace() -> PathBuf {
    twinloop_common::repo_root()
}

/// `$TWINLOOP_PYTHON`, else the workspace venv; panics with instructions if neither exists.
pub fn python() -> PathBuf {
    let p = std::env::var_os("TWINLOOP_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace().join(".venv/bin/python"));
    assert!(p.exists(), "Python peer missing: {} does not exist; run tests/setup.sh (needs mcap, mcap-ros2-support, rosbags, rclpy)", p.display());
    p
}

/// Runs `tests/bag/peer.py ARGS` and parses its JSON output.
pub fn peer(args: &[&str]) -> serde_json::Value {
    let script = workspace().join("tests/bag/peer.py");
    let out = Command::new(python())
        .arg(&script)
        .args(args)
        .output()
        .expect("cannot run the Python peer");
    assert!(
        out.status.success(),
        "peer {:?} failed ({}); is tests/requirements/bag.txt installed?\n{}",
        args,
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("peer printed invalid JSON")
}

/// A fresh, empty directory for one test, removed when dropped.
pub struct Scratch(PathBuf);

impl std::ops::Deref for Scratch {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.0
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

pub fn scratch(name: &str) -> Scratch {
    let dir = std::env::temp_dir().join(format!("twinloop-bag-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("cannot create scratch dir");
    Scratch(dir)
}

pub const JOINT_STATE_SCHEMA: &str = "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort\n================================================================================\nMSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n================================================================================\nMSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n";

/// A payload that encodes its own index, so a reader's output can be checked as a prefix.
pub fn payload(i: u64, len: usize) -> Vec<u8> {
    let mut v = vec![0u8; len.max(8)];
    v[..8].copy_from_slice(&i.to_le_bytes());
    for (j, b) in v.iter_mut().enumerate().skip(8) {
        *b = (i as usize).wrapping_mul(31).wrapping_add(j) as u8;
    }
    v
}

pub const T0: u64 = 1_700_000_000_000_000_000;

/// Adds a `sensor_msgs/msg/JointState` topic offered with `qos`.
pub fn joint_state_topic(w: &mut BagWriter, topic: &str, qos: &[QosProfile]) -> ChannelHandle {
    w.add_topic(topic, "sensor_msgs/msg/JointState", JOINT_STATE_SCHEMA, qos)
        .unwrap()
}

/// Writes `n` messages on two topics, 1 ms apart, payload `payload(i, len)`.
pub fn write_synthetic(path: &Path, options: WriterOptions, n: u64, len: usize) {
    let mut w = BagWriter::create(path, options).unwrap();
    let a = joint_state_topic(&mut w, "/joint_states", &[QosProfile::default()]);
    let b = joint_state_topic(&mut w, "/tf_static", &[QosProfile::latched()]);
    for i in 0..n {
        let ch = if i % 10 == 9 { b } else { a };
        w.write(
            ch,
            T0 + i * 1_000_000,
            T0 + i * 1_000_000 - 500,
            &payload(i, len),
        )
        .unwrap();
    }
    w.finish().unwrap();
}

/// Tiny deterministic generator for cut points and byte flips.
pub struct Lcg(pub u64);
impl Lcg {
    pub fn next(&mut self) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        self.0 >> 33
    }
}
