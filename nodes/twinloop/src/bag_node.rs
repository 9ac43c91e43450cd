//! `twinloop bag record | play | info | recover`: the DDS side of MCAP bags. The file format,
//! playback timing and repair live in twinloop-bag; this module discovers topics, moves raw
//! CDR payloads between DDS and that core, and talks to the user.

mod load;
mod play;
mod record;

use anyhow::{Context as _, Result};
use clap::{Args, Subcommand, ValueEnum};
use std::path::PathBuf;
use twinloop_bag::{Bag, BagInfo, Compression, WriterOptions};
use twinloop_runtime::RosArgs;

#[derive(Args)]
pub struct BagArgs {
    #[command(subcommand)]
    command: BagCommand,
}

#[derive(Subcommand)]
enum BagCommand {
    /// Record topics from the DDS graph into a bag directory or MCAP file (like `ros2 bag record -s mcap`).
    Record(record::RecordArgs),
    /// Publish a bag's messages (directory or MCAP file) with their recorded timing (like `ros2 bag play`).
    Play(play::PlayArgs),
    /// Print what `ros2 bag info` prints: duration, start/end, size, counts per topic.
    Info {
        /// A bag directory or file; several for the files of a split bag.
        #[arg(required = true)]
        files: Vec<PathBuf>,
    },
    /// Rewrite a damaged or unfinished bag (e.g. a SIGKILLed recorder's) as a complete file.
    Recover {
        /// A bag directory or MCAP file.
        input: PathBuf,
        /// `*.mcap`: one file; else a new bag directory.
        output: PathBuf,
        #[arg(long, value_enum, default_value_t = CompressionArg::None)]
        compression: CompressionArg,
    },
    /// Benchmark load: publish the twin's cameras and joint states (for `record` loss tests).
    #[command(name = "load-pub", hide = true)]
    LoadPub(load::LoadArgs),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum CompressionArg {
    None,
    Zstd,
    Lz4,
}

impl From<CompressionArg> for Compression {
    fn from(c: CompressionArg) -> Self {
        match c {
            CompressionArg::None => Compression::None,
            CompressionArg::Zstd => Compression::Zstd,
            CompressionArg::Lz4 => Compression::Lz4,
        }
    }
}

pub fn run(args: BagArgs, ros: RosArgs) -> Result<()> {
    if matches!(
        args.command,
        BagCommand::Record(_) | BagCommand::Play(_) | BagCommand::LoadPub(_)
    ) {
        keep_freed_memory();
    }
    match args.command {
        BagCommand::Record(a) => record::run(a, ros),
        BagCommand::Play(a) => play::run(a, ros),
        BagCommand::Info { files } => {
            let mut parts = Vec::new();
            for f in &files {
                let bag = Bag::open(f)?;
                for (path, scan) in bag.scan_reports() {
                    eprintln!(
                        "note: {} has no usable summary; counted by a scan ({} of {} bytes readable{})",
                        path.display(),
                        scan.valid_bytes,
                        scan.file_bytes,
                        scan.stopped_because
                            .as_deref()
                            .map(|r| format!(", stopped: {r}"))
                            .unwrap_or_default()
                    );
                }
                parts.push(bag.info());
            }
            let info = if parts.len() == 1 {
                parts.remove(0)
            } else {
                BagInfo::combine(&parts)
            };
            println!("{info}");
            Ok(())
        }
        BagCommand::Recover {
            input,
            output,
            compression,
        } => {
            let options = WriterOptions {
                compression: compression.into(),
                ..Default::default()
            };
            let report = twinloop_bag::recover(&input, &output, options)
                .with_context(|| format!("recovering {}", input.display()))?;
            if let Some(scan) = &report.scan {
                println!(
                    "{}: no usable summary; read {} of {} bytes{}",
                    input.display(),
                    scan.valid_bytes,
                    scan.file_bytes,
                    scan.stopped_because
                        .as_deref()
                        .map(|r| format!(" (stopped: {r})"))
                        .unwrap_or_default()
                );
            }
            for s in &report.skipped_topics {
                println!("skipped topic {s}");
            }
            println!(
                "recovered {} messages into {}",
                report.messages,
                output.display()
            );
            Ok(())
        }
        BagCommand::LoadPub(a) => load::run(a, ros),
    }
}

/// Every received image passes through several fresh ~1 MB buffers (RustDDS's datagram chunks
/// and fragment assembly, the payload copy). glibc serves those from mmap or trims them back to
/// the OS on free, so each one is page-faulted and zeroed again: 40 % of the DDS receive
/// thread's time at the camera load (perf). Keeping freed memory in the heap removes that.
fn keep_freed_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        const M_TRIM_THRESHOLD: std::ffi::c_int = -1;
        const M_MMAP_THRESHOLD: std::ffi::c_int = -3;
        extern "C" {
            fn mallopt(param: std::ffi::c_int, value: std::ffi::c_int) -> std::ffi::c_int;
        }
        // SAFETY: mallopt only changes allocator tuning; both values are in glibc's range
        // (the mmap threshold's maximum is 32 MiB on 64-bit).
        unsafe {
            mallopt(M_MMAP_THRESHOLD, 32 << 20);
            mallopt(M_TRIM_THRESHOLD, 512 << 20);
        }
    }
}

/// A `--qos-profile-overrides-path` file: topic -> profile (empty without a file).
fn qos_overrides(
    path: Option<&std::path::Path>,
) -> Result<std::collections::BTreeMap<String, twinloop_bag::QosProfile>> {
    let Some(path) = path else {
        return Ok(Default::default());
    };
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("reading the QoS override file {}", path.display()))?;
    twinloop_bag::qos_overrides_from_yaml(&text)
        .with_context(|| format!("in the QoS override file {}", path.display()))
}

/// A bag's QoS profile as a DDS one. Zero or "infinite" durations are no limit; reliable
/// writers wait as `reliable` ones do when the window is full.
fn dds_qos(p: &twinloop_bag::QosProfile) -> ros2_client::QosProfile {
    use ros2_client::qos::{Durability as D, History as H, Liveliness as L, Reliability as R};
    use twinloop_bag::{Durability, History, Liveliness, QosDuration, Reliability};
    let limit = |d: QosDuration| {
        (d != QosDuration::INFINITE && d != QosDuration::UNSPECIFIED)
            .then(|| std::time::Duration::new(d.sec, d.nsec.min(999_999_999) as u32))
    };
    let reliable = twinloop_runtime::qos::reliable().reliability;
    ros2_client::QosProfile {
        reliability: match p.reliability {
            Reliability::BestEffort => R::BestEffort,
            _ => reliable,
        },
        durability: match p.durability {
            Durability::TransientLocal => D::TransientLocal,
            _ => D::Volatile,
        },
        history: match p.history {
            History::KeepAll => H::KeepAll,
            _ => H::KeepLast {
                depth: (p.depth as usize).max(1),
            },
        },
        deadline: limit(p.deadline),
        lifespan: limit(p.lifespan),
        liveliness: match p.liveliness {
            Liveliness::ManualByTopic => L::ManualByTopic,
            _ => L::Automatic,
        },
        liveliness_lease: limit(p.liveliness_lease_duration),
    }
}

/// Wall-clock time in ns since the epoch (bag log times are wall time, as rosbag2's).
fn wall_ns() -> u64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_nanos().min(u64::MAX as u128) as u64)
        .unwrap_or(0)
}
