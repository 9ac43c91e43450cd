//! The twin's recording load: 3 cameras x (640x480 rgb8 + 640x480 16UC1) at 30 Hz plus 1 kHz
//! joint states, as payloads of the messages' CDR sizes. tests/bag/bench_write.py builds the
//! same bytes for the Python writer.
#![allow(dead_code)]

pub const RGB_BYTES: usize = 640 * 480 * 3 + 64;
pub const DEPTH_BYTES: usize = 640 * 480 * 2 + 64;
pub const JOINT_BYTES: usize = 330;
pub const T0: u64 = 1_700_000_000_000_000_000;

/// Image-like bytes (ramps plus 3 bits of hashed noise, so compression has work to do),
/// identical to the Python side's formula.
pub fn base(len: usize) -> Vec<u8> {
    (0..len as u64)
        .map(|j| {
            ((((j * 31) ^ (j >> 9)) + ((j.wrapping_mul(2_654_435_761) >> 16) & 7)) & 0xff) as u8
        })
        .collect()
}

/// (topic index, log time) of every message in `seconds`, in log-time order. Topics 0..6 are
/// cameras (color, depth alternating), 6 is joint states.
pub fn schedule(seconds: u64) -> Vec<(usize, u64)> {
    let mut out = Vec::new();
    for ms in 0..seconds * 1000 {
        let t = T0 + ms * 1_000_000;
        // 30 camera frames per second: the milliseconds where ms * 30 crosses a multiple of 1000.
        if (ms * 30) % 1000 < 30 {
            for cam in 0..6 {
                out.push((cam, t));
            }
        }
        out.push((6, t));
    }
    out
}

pub const TOPICS: [(&str, &str); 7] = [
    ("/cam0/color/image_raw", "sensor_msgs/msg/Image"),
    ("/cam0/depth/image_raw", "sensor_msgs/msg/Image"),
    ("/cam1/color/image_raw", "sensor_msgs/msg/Image"),
    ("/cam1/depth/image_raw", "sensor_msgs/msg/Image"),
    ("/cam2/color/image_raw", "sensor_msgs/msg/Image"),
    ("/cam2/depth/image_raw", "sensor_msgs/msg/Image"),
    ("/joint_states", "sensor_msgs/msg/JointState"),
];

/// One payload per topic of [`TOPICS`], of its size.
pub fn payloads() -> Vec<Vec<u8>> {
    (0..TOPICS.len()).map(|t| base(size_of(t))).collect()
}

/// A compression named on the command line: `none`, `zstd` or `lz4`.
pub fn compression(name: &str) -> Result<twinloop_bag::Compression, String> {
    use twinloop_bag::Compression;
    match name {
        "none" => Ok(Compression::None),
        "zstd" => Ok(Compression::Zstd),
        "lz4" => Ok(Compression::Lz4),
        other => Err(format!("unknown compression {other}")),
    }
}

pub fn size_of(topic: usize) -> usize {
    match topic {
        6 => JOINT_BYTES,
        t if t % 2 == 0 => RGB_BYTES,
        _ => DEPTH_BYTES,
    }
}
