//! Write throughput of BagWriter on the twin's recording load (see benches/workload.rs).
//! Usage: write_throughput OUT.mcap SECONDS none|zstd|lz4   (prints one JSON line)
#[path = "../benches/workload.rs"]
mod workload;

use std::time::Instant;
use twinloop_bag::{BagWriter, QosProfile, WriterOptions};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let [_, out, seconds, compression] = args.as_slice() else {
        return Err("usage: write_throughput OUT.mcap SECONDS none|zstd|lz4".into());
    };
    let compression = workload::compression(compression)?;
    let schedule = workload::schedule(seconds.parse()?);
    let payloads = workload::payloads();
    let start = Instant::now();
    let mut w = BagWriter::create(
        out,
        WriterOptions {
            compression,
            ..Default::default()
        },
    )?;
    let handles = workload::TOPICS
        .iter()
        .map(|(topic, ty)| {
            w.add_topic(
                topic,
                ty,
                "# schema text supplied by the recorder\n",
                &[QosProfile::sensor_data(5)],
            )
        })
        .collect::<Result<Vec<_>, _>>()?;
    let mut payload_bytes = 0u64;
    for (i, &(topic, t)) in schedule.iter().enumerate() {
        let mut data = payloads[topic].clone();
        data[..8].copy_from_slice(&(i as u64).to_le_bytes());
        payload_bytes += data.len() as u64;
        w.write(handles[topic], t, t, &data)?;
    }
    let bag = w.finish()?;
    let secs = start.elapsed().as_secs_f64();
    let file_bytes: u64 = bag
        .files
        .iter()
        .map(|f| std::fs::metadata(f).map(|m| m.len()).unwrap_or(0))
        .sum();
    println!(
        "{{\"writer\": \"twinloop-bag\", \"messages\": {}, \"payload_bytes\": {payload_bytes}, \"file_bytes\": {file_bytes}, \"seconds\": {secs:.4}, \"mb_s\": {:.1}}}",
        bag.message_count,
        payload_bytes as f64 / 1e6 / secs
    );
    Ok(())
}
