use std::path::PathBuf;

/// Everything that can go wrong reading, writing or recovering a bag.
#[derive(Debug, thiserror::Error)]
pub enum BagError {
    #[error("cannot create bag file {path}: {source}")]
    Create {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("cannot open bag file {path}: {source}")]
    Open {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("no space left while writing {path} ({source}); chunks written before this point stay readable")]
    NoSpace {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("I/O error on {path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("MCAP error in {path}: {source}")]
    Mcap {
        path: PathBuf,
        source: mcap::McapError,
    },
    #[error("bag directory {path}: {why}")]
    BagDirectory { path: PathBuf, why: String },
    #[error("{path}: {why} (rosbag2's zstd compression)")]
    Decompress { path: PathBuf, why: String },
    #[error("{path} is not an MCAP file (bad magic or header)")]
    NotMcap { path: PathBuf },
    #[error("the writer already failed ({0}); finish() or drop it and start a new bag")]
    WriterFailed(String),
    #[error("invalid writer options: {0}")]
    Options(String),
    #[error("invalid topic `{topic}`: {reason}")]
    Topic { topic: String, reason: String },
    #[error("unknown channel handle {0}")]
    UnknownChannel(usize),
    #[error("invalid offered_qos_profiles: {0}")]
    Qos(String),
    #[error("invalid playback settings: {0}")]
    Playback(String),
}

impl BagError {
    /// Maps an I/O failure while writing `path`, singling out a full disk or a file-size limit.
    pub(crate) fn write_io(path: &std::path::Path, source: std::io::Error) -> Self {
        use std::io::ErrorKind::{FileTooLarge, StorageFull};
        match source.kind() {
            StorageFull | FileTooLarge => BagError::NoSpace {
                path: path.to_path_buf(),
                source,
            },
            _ => BagError::Io {
                path: path.to_path_buf(),
                source,
            },
        }
    }

    pub(crate) fn write_mcap(path: &std::path::Path, source: mcap::McapError) -> Self {
        match source {
            mcap::McapError::Io(e) => Self::write_io(path, e),
            source => BagError::Mcap {
                path: path.to_path_buf(),
                source,
            },
        }
    }
}
