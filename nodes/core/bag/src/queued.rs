//! A [`BagWriter`] on its own thread behind a byte-bounded queue, so a subscriber callback hands
//! a message over in microseconds and a slow disk or compressor never stalls reception.

use std::collections::VecDeque;
use std::sync::{mpsc, Arc, Condvar, Mutex, MutexGuard};
use std::thread::JoinHandle;

use crate::qos::QosProfile;
use crate::writer::{BagWriter, ChannelHandle, Split, WrittenBag};
use crate::BagError;

struct Item {
    channel: ChannelHandle,
    log_time_ns: u64,
    publish_time_ns: u64,
    cdr: Vec<u8>,
}

struct NewTopic {
    topic: String,
    type_name: String,
    schema_text: String,
    qos: Vec<QosProfile>,
    reply: mpsc::Sender<Result<ChannelHandle, BagError>>,
}

enum Cmd {
    Message(Item),
    Topic(NewTopic),
    /// Split after what was queued before it; the reply says whether it could.
    Split(mpsc::Sender<Result<(), BagError>>),
}

impl Cmd {
    fn bytes(&self) -> usize {
        match self {
            Cmd::Message(m) => m.cdr.len(),
            Cmd::Topic(_) | Cmd::Split(_) => 0,
        }
    }
}

#[derive(Default)]
struct State {
    items: VecDeque<Cmd>,
    queued_bytes: usize,
    closing: bool,
    /// Set by the writer thread when a write fails; later submissions are refused.
    failed: Option<String>,
    written: u64,
    peak_bytes: usize,
    /// Splits the writer made (by size, duration or request) not yet taken.
    splits: Vec<Split>,
}

struct Shared {
    state: Mutex<State>,
    /// Signalled when items arrive or closing starts.
    work: Condvar,
    /// Signalled when room frees up.
    room: Condvar,
}

impl Shared {
    fn lock(&self) -> MutexGuard<'_, State> {
        // A poisoned lock only means the other side panicked; the counters are still usable.
        self.state.lock().unwrap_or_else(|p| p.into_inner())
    }
}

/// Counters for the recorder's progress line and loss report.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct QueueStats {
    pub written: u64,
    pub queued_messages: usize,
    pub queued_bytes: usize,
    pub peak_queued_bytes: usize,
}

/// Why a message was not queued.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum QueueError {
    #[error("write queue is full ({queued_bytes} bytes queued)")]
    Full { queued_bytes: usize },
    #[error("bag writer failed: {0}")]
    Failed(String),
    #[error("bag writer is finishing")]
    Closed,
}

/// Owns a writer thread; topics can be added before spawning or at any time after.
pub struct QueuedWriter {
    shared: Arc<Shared>,
    max_queued_bytes: usize,
    thread: Option<JoinHandle<Result<WrittenBag, BagError>>>,
}

impl QueuedWriter {
    /// Starts the writer thread. At most `max_queued_bytes` of payload wait in memory (one
    /// message larger than that is still accepted into an empty queue).
    pub fn spawn(writer: BagWriter, max_queued_bytes: usize) -> Result<Self, BagError> {
        let shared = Arc::new(Shared {
            state: Mutex::new(State::default()),
            work: Condvar::new(),
            room: Condvar::new(),
        });
        let worker = shared.clone();
        let thread = std::thread::Builder::new()
            .name("bag-writer".into())
            .spawn(move || run(writer, &worker))
            .map_err(|e| BagError::WriterFailed(format!("cannot start writer thread: {e}")))?;
        Ok(QueuedWriter {
            shared,
            max_queued_bytes,
            thread: Some(thread),
        })
    }

    fn push(&self, item: Cmd, block: bool) -> Result<(), QueueError> {
        let mut s = self.shared.lock();
        loop {
            if let Some(f) = &s.failed {
                return Err(QueueError::Failed(f.clone()));
            }
            if s.closing {
                return Err(QueueError::Closed);
            }
            if s.queued_bytes == 0 || s.queued_bytes + item.bytes() <= self.max_queued_bytes {
                break;
            }
            if !block {
                return Err(QueueError::Full {
                    queued_bytes: s.queued_bytes,
                });
            }
            s = self.shared.room.wait(s).unwrap_or_else(|p| p.into_inner());
        }
        s.queued_bytes += item.bytes();
        s.peak_bytes = s.peak_bytes.max(s.queued_bytes);
        s.items.push_back(item);
        self.shared.work.notify_one();
        Ok(())
    }

    /// Queues a message, waiting for room if the queue is full (back-pressure, no loss).
    pub fn write(
        &self,
        channel: ChannelHandle,
        log_time_ns: u64,
        publish_time_ns: u64,
        cdr: Vec<u8>,
    ) -> Result<(), QueueError> {
        let item = Item {
            channel,
            log_time_ns,
            publish_time_ns,
            cdr,
        };
        self.push(Cmd::Message(item), true)
    }

    /// Queues a message or returns [`QueueError::Full`] at once (the caller counts the loss).
    pub fn try_write(
        &self,
        channel: ChannelHandle,
        log_time_ns: u64,
        publish_time_ns: u64,
        cdr: Vec<u8>,
    ) -> Result<(), QueueError> {
        let item = Item {
            channel,
            log_time_ns,
            publish_time_ns,
            cdr,
        };
        self.push(Cmd::Message(item), false)
    }

    /// Declares a topic (see [`BagWriter::add_topic`]); waits until the writer thread has it,
    /// so messages queued afterwards can use the handle.
    pub fn add_topic(
        &self,
        topic: &str,
        type_name: &str,
        schema_text: &str,
        qos: &[QosProfile],
    ) -> Result<ChannelHandle, BagError> {
        let (reply, answer) = mpsc::channel();
        let cmd = NewTopic {
            topic: topic.into(),
            type_name: type_name.into(),
            schema_text: schema_text.into(),
            qos: qos.to_vec(),
            reply,
        };
        self.push(Cmd::Topic(cmd), true)
            .map_err(|e| BagError::WriterFailed(e.to_string()))?;
        answer
            .recv()
            .unwrap_or_else(|_| Err(BagError::WriterFailed("writer thread stopped".into())))
    }

    /// Splits the bag once everything queued before is written (see [`BagWriter::split`]).
    pub fn split(&self) -> Result<(), BagError> {
        let (reply, answer) = mpsc::channel();
        self.push(Cmd::Split(reply), true)
            .map_err(|e| BagError::WriterFailed(e.to_string()))?;
        answer
            .recv()
            .unwrap_or_else(|_| Err(BagError::WriterFailed("writer thread stopped".into())))
    }

    /// The splits made since the last call, oldest first.
    pub fn take_splits(&self) -> Vec<Split> {
        std::mem::take(&mut self.shared.lock().splits)
    }

    pub fn stats(&self) -> QueueStats {
        let s = self.shared.lock();
        QueueStats {
            written: s.written,
            queued_messages: s.items.len(),
            queued_bytes: s.queued_bytes,
            peak_queued_bytes: s.peak_bytes,
        }
    }

    /// Writes everything still queued, then the summary.
    pub fn finish(mut self) -> Result<WrittenBag, BagError> {
        self.close()
    }

    fn close(&mut self) -> Result<WrittenBag, BagError> {
        self.shared.lock().closing = true;
        self.shared.work.notify_all();
        self.shared.room.notify_all();
        match self.thread.take() {
            Some(t) => t
                .join()
                .unwrap_or_else(|_| Err(BagError::WriterFailed("writer thread panicked".into()))),
            None => Err(BagError::WriterFailed("already finished".into())),
        }
    }
}

impl Drop for QueuedWriter {
    fn drop(&mut self) {
        if self.thread.is_some() {
            let _ = self.close();
        }
    }
}

fn run(mut writer: BagWriter, shared: &Shared) -> Result<WrittenBag, BagError> {
    loop {
        let item = {
            let mut s = shared.lock();
            loop {
                if let Some(item) = s.items.pop_front() {
                    break Some(item);
                }
                if s.closing {
                    break None;
                }
                s = shared.work.wait(s).unwrap_or_else(|p| p.into_inner());
            }
        };
        let Some(item) = item else {
            return writer.finish();
        };
        let item = match item {
            Cmd::Message(m) => m,
            Cmd::Topic(t) => {
                // A rejected topic is the caller's error, not the writer's.
                let _ =
                    t.reply
                        .send(writer.add_topic(&t.topic, &t.type_name, &t.schema_text, &t.qos));
                continue;
            }
            Cmd::Split(reply) => {
                let r = writer.split();
                shared.lock().splits.extend(writer.take_splits());
                let _ = reply.send(r);
                continue;
            }
        };
        let result = writer.write(
            item.channel,
            item.log_time_ns,
            item.publish_time_ns,
            &item.cdr,
        );
        let splits = writer.take_splits();
        let mut s = shared.lock();
        s.splits.extend(splits);
        s.queued_bytes -= item.cdr.len();
        shared.room.notify_all();
        match result {
            Ok(()) => s.written += 1,
            Err(e) => {
                s.failed = Some(e.to_string());
                s.items.clear();
                s.queued_bytes = 0;
                return Err(e);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BagReader, ReadFilter, WriterOptions};

    #[test]
    fn queued_messages_all_arrive_in_order() {
        let dir = std::env::temp_dir().join(format!("twinloop-bag-queued-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("q.mcap");
        let q = QueuedWriter::spawn(
            BagWriter::create(&path, WriterOptions::default()).unwrap(),
            10_000,
        )
        .unwrap();
        let a = q
            .add_topic("/a", "std_msgs/msg/String", "string data\n", &[])
            .unwrap();
        assert!(q.add_topic("/b", "bad", "x", &[]).is_err());
        for i in 0..2000u64 {
            q.write(a, i, i, i.to_le_bytes().repeat(100)).unwrap();
        }
        assert!(q.stats().peak_queued_bytes <= 10_000);
        let bag = q.finish().unwrap();
        assert_eq!(bag.message_count, 2000);
        let r = BagReader::open(&path).unwrap();
        let got: Vec<u64> = r
            .messages(&ReadFilter::default())
            .unwrap()
            .map(|m| m.unwrap().log_time_ns)
            .collect();
        assert_eq!(got, (0..2000).collect::<Vec<_>>());
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_requested_split_comes_after_what_was_queued_and_is_reported() {
        let dir = std::env::temp_dir().join(format!("twinloop-bag-split-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let bag = dir.join("b");
        let q = QueuedWriter::spawn(
            BagWriter::create_dir(&bag, WriterOptions::default()).unwrap(),
            1 << 20,
        )
        .unwrap();
        let a = q
            .add_topic("/a", "std_msgs/msg/String", "string data\n", &[])
            .unwrap();
        for i in 0..10u64 {
            q.write(a, i, i, vec![0, 1, 0, 0, 1, 0, 0, 0, b'x', 0])
                .unwrap();
        }
        q.split().unwrap();
        q.write(a, 10, 10, vec![0, 1, 0, 0, 1, 0, 0, 0, b'y', 0])
            .unwrap();
        let splits = q.take_splits();
        assert_eq!(
            splits,
            vec![Split {
                closed: bag.join("b_0.mcap"),
                opened: bag.join("b_1.mcap")
            }]
        );
        assert!(q.take_splits().is_empty());
        let written = q.finish().unwrap();
        assert_eq!(written.files.len(), 2);
        let count = |f: &str| {
            BagReader::open(bag.join(f))
                .unwrap()
                .messages(&ReadFilter::default())
                .unwrap()
                .count()
        };
        assert_eq!((count("b_0.mcap"), count("b_1.mcap")), (10, 1));
        let meta = std::fs::read_to_string(bag.join("metadata.yaml")).unwrap();
        assert!(
            meta.contains("b_0.mcap") && meta.contains("b_1.mcap"),
            "{meta}"
        );
        let _ = std::fs::remove_dir_all(&dir);

        // A single file has no name for a second part.
        let file = dir.with_extension("mcap");
        let q = QueuedWriter::spawn(
            BagWriter::create(&file, WriterOptions::default()).unwrap(),
            1 << 20,
        )
        .unwrap();
        assert!(q.split().is_err());
        assert_eq!(q.finish().unwrap().files, vec![file.clone()]);
        let _ = std::fs::remove_file(&file);
    }

    #[test]
    fn try_write_reports_a_full_queue_and_failures_surface() {
        let q = QueuedWriter::spawn(
            BagWriter::create("/dev/full", WriterOptions::default()).unwrap(),
            1,
        )
        .unwrap();
        let a = q
            .add_topic("/a", "std_msgs/msg/String", "string data\n", &[])
            .unwrap();
        let mut saw_full = false;
        let mut failure = None;
        // The write fails once the file's 1 MiB buffer goes to /dev/full: some 256 messages must
        // pass the 1-byte queue first, each only once the writer thread has taken the last one,
        // so the loop runs until then (a fixed count of tries ran out on a loaded machine).
        let deadline = std::time::Instant::now() + std::time::Duration::from_secs(60);
        let mut i = 0u64;
        while std::time::Instant::now() < deadline {
            i += 1;
            match q.try_write(a, i, i, vec![0; 4096]) {
                Ok(()) => {}
                Err(QueueError::Full { .. }) => {
                    saw_full = true;
                    std::thread::yield_now();
                }
                Err(e) => {
                    failure = Some(e);
                    break;
                }
            }
        }
        assert!(saw_full, "a 1-byte queue fills up");
        assert!(
            matches!(failure, Some(QueueError::Failed(ref m)) if m.contains("no space left")),
            "{failure:?}"
        );
        assert!(matches!(q.finish(), Err(BagError::NoSpace { .. })));
    }
}
