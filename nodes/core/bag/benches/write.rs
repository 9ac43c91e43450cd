//! Criterion: BagWriter throughput on one second of the twin's recording load, into tmpfs.
//! The side-by-side comparison with the PyPI writer is tests/bag/bench.sh.
mod workload;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use twinloop_bag::{BagWriter, Compression, QosProfile, WriterOptions};

fn write_one_second(c: &mut Criterion) {
    let schedule = workload::schedule(1);
    let payloads = workload::payloads();
    let bytes: u64 = schedule
        .iter()
        .map(|&(t, _)| workload::size_of(t) as u64)
        .sum();
    let dir = if std::path::Path::new("/dev/shm").is_dir() {
        "/dev/shm".into()
    } else {
        std::env::temp_dir()
    };
    let path = dir.join(format!(
        "twinloop-bag-criterion-{}.mcap",
        std::process::id()
    ));
    let mut group = c.benchmark_group("write_1s_cameras_and_joints");
    group.throughput(Throughput::Bytes(bytes)).sample_size(10);
    for compression in [Compression::None, Compression::Zstd, Compression::Lz4] {
        group.bench_function(format!("{compression:?}"), |b| {
            b.iter(|| {
                let mut w = BagWriter::create(
                    &path,
                    WriterOptions {
                        compression,
                        ..Default::default()
                    },
                )
                .unwrap();
                let h: Vec<_> = workload::TOPICS
                    .iter()
                    .map(|(topic, ty)| {
                        w.add_topic(topic, ty, "# schema\n", &[QosProfile::default()])
                            .unwrap()
                    })
                    .collect();
                for &(topic, t) in &schedule {
                    w.write(h[topic], t, t, &payloads[topic]).unwrap();
                }
                w.finish().unwrap()
            })
        });
    }
    group.finish();
    let _ = std::fs::remove_file(&path);
}

criterion_group!(benches, write_one_second);
criterion_main!(benches);
