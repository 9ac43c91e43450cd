//! `twinloop dds-bench`: one side of the large-message benchmark (tests/interop/large/).
//! As `--role pub` it publishes `--count` Images or PointCloud2s at `--rate-hz` once a
//! subscriber is matched; as `--role sub` it receives them and prints one `RESULT` line with
//! delivery, corruption and latency. Each message carries its sequence number and the CRC-32
//! of its data in `header.frame_id` (`bench <seq> <crc32 hex>`) and its send time in
//! `header.stamp`, so the peer (this tool or tests/interop/large/peer.py) checks content and
//! latency on the same clock.

use anyhow::{bail, Context as _, Result};
use clap::{Args, ValueEnum};
use std::time::{Duration, Instant};
use twinloop_common::stats::percentile;
use twinloop_msgs::{Header, Image, PointCloud2, RosMessage, Time};
use twinloop_runtime::{qos, RosArgs, RosNode};

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Role {
    Pub,
    Sub,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Payload {
    /// 640x480 rgb8 Image, 921,600 B of data.
    Rgb8,
    /// 640x480 16UC1 Image (depth), 614,400 B of data.
    Mono16,
    /// 4096-point PointCloud2 with x, y, z, rgb float32 fields, 65,536 B of data.
    Cloud,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum BenchQos {
    Reliable,
    BestEffort,
}

#[derive(Args)]
pub struct DdsBenchArgs {
    #[arg(long, value_enum)]
    role: Role,
    #[arg(long, value_enum)]
    payload: Payload,
    #[arg(long, value_enum, default_value = "reliable")]
    qos: BenchQos,
    #[arg(long, default_value = "bench")]
    topic: String,
    #[arg(long, default_value_t = 30.0)]
    rate_hz: f64,
    /// Messages to send (pub), or expected (sub).
    #[arg(long, default_value_t = 900)]
    count: u32,
    /// Publisher: seconds to wait after the first subscriber matched, so the reader has
    /// matched us too before the first sample (what "after discovery" means here).
    #[arg(long, default_value_t = 1.0)]
    settle_s: f64,
    /// Subscriber: stop once nothing arrived for this long after the first message.
    #[arg(long, default_value_t = 4.0)]
    idle_timeout_s: f64,
    /// Give up when no peer matched (pub) or no message arrived (sub) within this time.
    #[arg(long, default_value_t = 30.0)]
    discovery_timeout_s: f64,
    /// Keep-last history depth (default: the QoS profile's, 10 reliable, 5 best-effort). A
    /// reader that falls behind loses the oldest samples of a full history, reliable or not.
    #[arg(long)]
    depth: Option<usize>,
}

/// CRC-32 (IEEE 802.3, as zlib.crc32), so the Python peer checks with the standard library.
pub fn crc32(data: &[u8]) -> u32 {
    static TABLE: std::sync::OnceLock<[[u32; 256]; 8]> = std::sync::OnceLock::new();
    let t = TABLE.get_or_init(|| {
        let mut t = [[0u32; 256]; 8];
        for i in 0..256u32 {
            let mut c = i;
            for _ in 0..8 {
                c = if c & 1 != 0 {
                    0xEDB8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
            }
            t[0][i as usize] = c;
        }
        for i in 0..256 {
            for k in 1..8 {
                let prev = t[k - 1][i];
                t[k][i] = (prev >> 8) ^ t[0][(prev & 0xFF) as usize];
            }
        }
        t
    });
    // Slicing-by-8: a 900 KB image checks in well under a millisecond.
    let mut crc = !0u32;
    let mut chunks = data.chunks_exact(8);
    for c in &mut chunks {
        let lo = u32::from_le_bytes([c[0], c[1], c[2], c[3]]) ^ crc;
        crc = t[7][(lo & 0xFF) as usize]
            ^ t[6][((lo >> 8) & 0xFF) as usize]
            ^ t[5][((lo >> 16) & 0xFF) as usize]
            ^ t[4][(lo >> 24) as usize]
            ^ t[3][c[4] as usize]
            ^ t[2][c[5] as usize]
            ^ t[1][c[6] as usize]
            ^ t[0][c[7] as usize];
    }
    for &b in chunks.remainder() {
        crc = (crc >> 8) ^ t[0][((crc ^ b as u32) & 0xFF) as usize];
    }
    !crc
}

/// The bench tag put in `frame_id`.
pub fn tag(seq: u32, data: &[u8]) -> String {
    format!("bench {seq} {:08x}", crc32(data))
}

/// Parses a tag and checks it against `data`: `Some((seq, content_ok))`, `None` when the tag
/// itself is unreadable (counted as corrupt by the caller).
pub fn check_tag(frame_id: &str, data: &[u8]) -> Option<(u32, bool)> {
    let mut it = frame_id.split(' ');
    if it.next()? != "bench" {
        return None;
    }
    let seq = it.next()?.parse().ok()?;
    let crc = u32::from_str_radix(it.next()?, 16).ok()?;
    Some((seq, crc == crc32(data)))
}

/// Data that differs in every message, so a mix of fragments from two samples is caught.
fn fill(seq: u32, len: usize) -> Vec<u8> {
    let mut x = 0x9E37_79B9_7F4A_7C15u64 ^ ((seq as u64 + 1) << 17);
    let mut out = Vec::with_capacity(len + 8);
    while out.len() < len {
        // xorshift64*
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        out.extend_from_slice(&x.wrapping_mul(0x2545_F491_4F6C_DD1D).to_le_bytes());
    }
    out.truncate(len);
    out
}

fn stamp_now() -> Time {
    let ns = ros2_client::SystemTime::now().to_nanos();
    Time {
        sec: (ns / 1_000_000_000) as i32,
        nanosec: (ns % 1_000_000_000) as u32,
    }
}

fn image(seq: u32, encoding: &str, bytes_per_px: u32) -> Image {
    let (w, h) = (640, 480);
    let data = fill(seq, (w * h * bytes_per_px) as usize);
    Image {
        header: Header {
            stamp: stamp_now(),
            frame_id: tag(seq, &data),
        },
        height: h,
        width: w,
        encoding: encoding.into(),
        is_bigendian: 0,
        step: w * bytes_per_px,
        data,
    }
}

fn cloud(seq: u32) -> PointCloud2 {
    let points = 4096u32;
    let data = fill(seq, (points * 16) as usize);
    let header = Header {
        stamp: stamp_now(),
        frame_id: tag(seq, &data),
    };
    PointCloud2::from_packed_xyzrgb(header, data)
}

/// What a bench message exposes to the receiver.
trait BenchMsg: RosMessage {
    fn make(seq: u32, payload: Payload) -> Self;
    fn header(&self) -> &Header;
    fn data(&self) -> &[u8];
}

impl BenchMsg for Image {
    fn make(seq: u32, payload: Payload) -> Self {
        match payload {
            Payload::Mono16 => image(seq, "16UC1", 2),
            _ => image(seq, "rgb8", 3),
        }
    }
    fn header(&self) -> &Header {
        &self.header
    }
    fn data(&self) -> &[u8] {
        &self.data
    }
}

impl BenchMsg for PointCloud2 {
    fn make(seq: u32, _: Payload) -> Self {
        cloud(seq)
    }
    fn header(&self) -> &Header {
        &self.header
    }
    fn data(&self) -> &[u8] {
        &self.data
    }
}

/// Receiver-side tally: distinct sequence numbers, corrupt samples and latencies.
#[derive(Debug, Default)]
pub struct Tally {
    seen: Vec<bool>,
    pub received: u32,
    pub duplicates: u32,
    pub corrupt: u32,
    pub first_seq: Option<u32>,
    pub last_seq: Option<u32>,
    latencies_ms: Vec<f64>,
}

impl Tally {
    /// Records one sample; `latency_ms` is receive time minus the stamp.
    pub fn record(&mut self, check: Option<(u32, bool)>, latency_ms: f64) {
        let Some((seq, ok)) = check else {
            self.corrupt += 1;
            return;
        };
        if !ok {
            self.corrupt += 1;
            return;
        }
        let i = seq as usize;
        if i >= self.seen.len() {
            self.seen.resize(i + 1, false);
        }
        if self.seen[i] {
            self.duplicates += 1;
            return;
        }
        self.seen[i] = true;
        self.received += 1;
        self.first_seq = Some(self.first_seq.map_or(seq, |f| f.min(seq)));
        self.last_seq = Some(self.last_seq.map_or(seq, |l| l.max(seq)));
        if latency_ms.is_finite() {
            self.latencies_ms.push(latency_ms);
        }
    }

    /// The `RESULT` line: a JSON object the driver scripts parse.
    pub fn report(&self, expected: u32) -> String {
        let opt = |v: Option<f64>| v.map_or("null".to_string(), |x| format!("{x:.3}"));
        let opt_u = |v: Option<u32>| v.map_or("null".to_string(), |x| x.to_string());
        format!(
            "RESULT {{\"side\": \"rust\", \"expected\": {expected}, \"received\": {}, \"corrupt\": {}, \
             \"duplicates\": {}, \"first_seq\": {}, \"last_seq\": {}, \"p50_ms\": {}, \"p99_ms\": {}}}",
            self.received,
            self.corrupt,
            self.duplicates,
            opt_u(self.first_seq),
            opt_u(self.last_seq),
            opt(percentile(&self.latencies_ms, 50.0)),
            opt(percentile(&self.latencies_ms, 99.0)),
        )
    }
}

fn qos_of(q: BenchQos) -> ros2_client::QosProfile {
    match q {
        BenchQos::Reliable => qos::reliable_stream(),
        BenchQos::BestEffort => qos::sensor(),
    }
}

pub fn run(args: DdsBenchArgs, ros: RosArgs) -> Result<()> {
    if !(args.rate_hz > 0.0 && args.rate_hz <= 1000.0) {
        bail!("--rate-hz must be in (0, 1000], got {}", args.rate_hz);
    }
    for (name, v) in [
        ("--settle-s", args.settle_s),
        ("--idle-timeout-s", args.idle_timeout_s),
        ("--discovery-timeout-s", args.discovery_timeout_s),
    ] {
        if !(v >= 0.0 && v.is_finite()) {
            bail!("{name} must be a non-negative number of seconds, got {v}");
        }
    }
    match args.payload {
        Payload::Cloud => run_typed::<PointCloud2>(args, ros),
        _ => run_typed::<Image>(args, ros),
    }
}

fn run_typed<M: BenchMsg>(args: DdsBenchArgs, ros: RosArgs) -> Result<()> {
    let name = match args.role {
        Role::Pub => "dds_bench_pub",
        Role::Sub => "dds_bench_sub",
    };
    let mut node: RosNode<()> = RosNode::new(name, ros, ())?;
    let mut q = qos_of(args.qos);
    if let Some(depth) = args.depth {
        if depth == 0 {
            bail!("--depth must be at least 1");
        }
        q = q.history(ros2_client::qos::History::KeepLast { depth });
    }
    match args.role {
        Role::Pub => publish::<M>(&mut node, &args, q),
        Role::Sub => receive::<M>(&mut node, &args, q),
    }
}

fn publish<M: BenchMsg>(
    node: &mut RosNode<()>,
    args: &DdsBenchArgs,
    q: ros2_client::QosProfile,
) -> Result<()> {
    let publ = node.publisher::<M>(&args.topic, q)?;
    println!("READY");
    let deadline = Instant::now() + Duration::from_secs_f64(args.discovery_timeout_s);
    while publ.get_subscription_count(node.ros_node()) == 0 {
        if Instant::now() > deadline || !node.ok() {
            bail!("no subscriber matched on {} in time", args.topic);
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    node.sleep_until(Instant::now() + Duration::from_secs_f64(args.settle_s));
    let period = Duration::from_secs_f64(1.0 / args.rate_hz);
    let mut next = Instant::now();
    let (mut sent, mut failed) = (0u32, 0u32);
    for seq in 0..args.count {
        if !node.sleep_until(next) {
            break;
        }
        next += period;
        match publ.publish(M::make(seq, args.payload)) {
            Ok(()) => sent += 1,
            Err(e) => {
                failed += 1;
                node.log.throttled(
                    "publish",
                    Duration::from_secs(1),
                    twinloop_runtime::LogLevel::Warn,
                    &format!("publish failed: {e:?}"),
                );
            }
        }
    }
    println!("SENT {{\"sent\": {sent}, \"failed\": {failed}}}");
    // Stay up so the reliable writer can answer the last NACKs before it goes away.
    node.sleep_until(Instant::now() + Duration::from_secs(3));
    Ok(())
}

fn receive<M: BenchMsg>(
    node: &mut RosNode<()>,
    args: &DdsBenchArgs,
    q: ros2_client::QosProfile,
) -> Result<()> {
    let sub = node.subscription::<M>(&args.topic, q)?;
    println!("READY");
    let start = Instant::now();
    let idle = Duration::from_secs_f64(args.idle_timeout_s);
    let mut last_rx: Option<Instant> = None;
    let mut tally = Tally::default();
    while node.ok() && tally.received < args.count {
        let mut got = false;
        while let Some((msg, _)) = sub.take().context("take")? {
            let now_ns = ros2_client::SystemTime::now().to_nanos();
            let st = &msg.header().stamp;
            let sent_ns = st.sec as i64 * 1_000_000_000 + st.nanosec as i64;
            let latency_ms = (now_ns - sent_ns) as f64 / 1e6;
            tally.record(check_tag(&msg.header().frame_id, msg.data()), latency_ms);
            got = true;
        }
        let now = Instant::now();
        if got {
            last_rx = Some(now);
        }
        match last_rx {
            Some(t) if now - t > idle => break,
            None if now - start > Duration::from_secs_f64(args.discovery_timeout_s) => break,
            _ => {}
        }
        std::thread::sleep(Duration::from_micros(300));
    }
    println!("{}", tally.report(args.count));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crc32_matches_zlib() {
        // zlib.crc32(b"123456789") == 0xCBF43926, the standard check value.
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
        assert_eq!(crc32(b""), 0);
        let data = fill(3, 1001);
        let slow = data.iter().fold(!0u32, |mut c, &b| {
            c ^= b as u32;
            for _ in 0..8 {
                c = if c & 1 != 0 {
                    0xEDB8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
            }
            c
        });
        assert_eq!(crc32(&data), !slow);
    }

    #[test]
    fn tag_round_trip_and_corruption() {
        let mut data = fill(7, 4096);
        let t = tag(7, &data);
        assert_eq!(check_tag(&t, &data), Some((7, true)));
        data[100] ^= 1;
        assert_eq!(check_tag(&t, &data), Some((7, false)));
        assert_eq!(check_tag("camera", &data), None);
        assert_eq!(check_tag("bench x 00", &data), None);
        assert_ne!(fill(1, 64), fill(2, 64));
    }

    #[test]
    fn tally_counts_and_percentiles() {
        let mut t = Tally::default();
        for (i, seq) in [0u32, 1, 1, 3].into_iter().enumerate() {
            t.record(Some((seq, true)), i as f64);
        }
        t.record(Some((9, false)), 0.0);
        t.record(None, 0.0);
        assert_eq!((t.received, t.duplicates, t.corrupt), (3, 1, 2));
        assert_eq!((t.first_seq, t.last_seq), (Some(0), Some(3)));
        assert_eq!(percentile(&t.latencies_ms, 50.0), Some(1.0));
        assert_eq!(percentile(&t.latencies_ms, 99.0), Some(3.0));
        assert!(t.report(4).contains("\"received\": 3"));
    }

    #[test]
    fn payload_sizes() {
        assert_eq!(Image::make(0, Payload::Rgb8).data.len(), 921_600);
        assert_eq!(Image::make(0, Payload::Mono16).data.len(), 614_400);
        assert_eq!(PointCloud2::make(0, Payload::Cloud).data.len(), 65_536);
    }
}
