//! twinloop-bag: the MCAP bag core behind `twinloop bag record | play | info`.
//!
//! Plain library code with no DDS: [`BagWriter`] stores raw CDR payloads in rosbag2-compatible
//! MCAP files or rosbag2 bag directories, [`BagReader`] reads any ROS 2 MCAP (falling back to a
//! linear scan for crashed files), [`Bag`] a file or a bag directory (split files as one),
//! [`recover()`] rewrites such a file complete, and [`Scheduler`]/[`ClockTicker`] time playback.

pub mod bag;
mod error;
pub mod info;
pub mod playback;
pub mod qos;
pub mod queued;
pub mod reader;
pub mod recover;
pub mod writer;

pub use bag::{bag_files, Bag, BagMessages};
pub use error::BagError;
pub use info::{BagInfo, TopicCount};
pub use playback::{ClockTicker, PlaybackClock, PlaybackSettings, Scheduler, Step};
pub use qos::{
    qos_overrides_from_yaml, qos_profiles_from_yaml, qos_profiles_to_yaml, Durability, History,
    Liveliness, QosDuration, QosProfile, Reliability,
};
pub use queued::{QueueError, QueueStats, QueuedWriter};
pub use reader::{BagMessage, BagReader, Messages, ReadFilter, ScanReport, TopicInfo};
pub use recover::{recover, RecoverReport};
pub use writer::{
    BagWriter, ChannelHandle, Compression, Rosbag2Compression, Split, WriterOptions, WrittenBag,
    DEFAULT_CHUNK_SIZE_BYTES,
};

#[cfg(test)]
mod tests {
    /// The recorder writes from its own thread and the player reads from another.
    #[test]
    fn core_types_are_send() {
        fn send<T: Send>() {}
        send::<crate::BagWriter>();
        send::<crate::BagReader>();
        send::<crate::Bag>();
        send::<crate::Messages<'static>>();
        send::<crate::Scheduler>();
        send::<crate::QueuedWriter>();
    }
}
