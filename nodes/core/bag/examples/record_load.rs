//! Loss check of the storage path: a producer publishes the twin's recording load in real time
//! (paced by the playback Scheduler) into a QueuedWriter with `try_write` (a full queue is a
//! lost message), then the file is re-read and counted.
//! Usage: record_load OUT.mcap SECONDS none|zstd|lz4 QUEUE_MB   (prints one JSON line)
#[path = "../benches/workload.rs"]
mod workload;

use std::time::{Duration, Instant};
use twinloop_bag::{
    BagReader, BagWriter, PlaybackSettings, QosProfile, QueuedWriter, ReadFilter, Scheduler, Step,
    WriterOptions,
};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let [_, out, seconds, compression, queue_mb] = args.as_slice() else {
        return Err("usage: record_load OUT.mcap SECONDS none|zstd|lz4 QUEUE_MB".into());
    };
    let compression = workload::compression(compression)?;
    let schedule = workload::schedule(seconds.parse()?);
    let payloads = workload::payloads();
    let q = QueuedWriter::spawn(
        BagWriter::create(
            out,
            WriterOptions {
                compression,
                ..Default::default()
            },
        )?,
        queue_mb.parse::<usize>()? << 20,
    )?;
    let handles = workload::TOPICS
        .iter()
        .map(|(topic, ty)| q.add_topic(topic, ty, "# schema\n", &[QosProfile::sensor_data(5)]))
        .collect::<Result<Vec<_>, _>>()?;
    let clock = Instant::now();
    let now = || clock.elapsed().as_nanos() as u64;
    let mut s = Scheduler::new(
        schedule.iter().map(|e| e.1).collect(),
        &PlaybackSettings::default(),
        now(),
    )?;
    let (mut published, mut dropped) = (0u64, 0u64);
    loop {
        match s.next(now()) {
            Step::Publish { index, .. } => {
                let (topic, t) = schedule[index];
                let mut data = payloads[topic].clone();
                data[..8].copy_from_slice(&(index as u64).to_le_bytes());
                match q.try_write(handles[topic], t, t, data) {
                    Ok(()) => published += 1,
                    Err(twinloop_bag::QueueError::Full { .. }) => dropped += 1,
                    Err(e) => return Err(e.into()),
                }
            }
            Step::Wait { ns } => std::thread::sleep(Duration::from_nanos(ns)),
            Step::Paused | Step::Finished => break,
        }
    }
    let peak = q.stats().peak_queued_bytes;
    let finish_start = Instant::now();
    q.finish()?;
    let drain_s = finish_start.elapsed().as_secs_f64();
    let recorded = BagReader::open(out)?
        .messages(&ReadFilter::default())?
        .count();
    println!(
        "{{\"offered\": {}, \"queued\": {published}, \"dropped_queue_full\": {dropped}, \"recorded\": {recorded}, \"peak_queue_mb\": {:.1}, \"drain_after_end_s\": {drain_s:.3}}}",
        schedule.len(),
        peak as f64 / 1e6
    );
    Ok(())
}
