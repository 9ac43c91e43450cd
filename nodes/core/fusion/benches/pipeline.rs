//! The whole pipeline on the bench scene: three 640x480 16UC1 + rgb8 views -> 4096 points.
//! `cargo bench -p twinloop-fusion --bench pipeline`
//!
//! Each case is measured twice: in wall time (criterion's default) and in this thread's CPU time,
//! which does not count time spent descheduled and so stays meaningful on a loaded machine.

use criterion::measurement::{Measurement, ValueFormatter};
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use twinloop_fusion::synthetic::{bench_config, bench_views, ViewMessages};
use twinloop_fusion::{FpsSampler, FusionPipeline};

/// CPU time of the calling thread, in nanoseconds.
struct ThreadCpu;

fn thread_cpu_ns() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime only writes the timespec we pass.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 * 1e9 + ts.tv_nsec as f64
}

struct NsFormatter;

impl ValueFormatter for NsFormatter {
    fn scale_values(&self, typical: f64, values: &mut [f64]) -> &'static str {
        let (div, unit) = if typical >= 1e6 {
            (1e6, "ms (cpu)")
        } else {
            (1e3, "us (cpu)")
        };
        values.iter_mut().for_each(|v| *v /= div);
        unit
    }
    fn scale_throughputs(&self, _: f64, _: &Throughput, values: &mut [f64]) -> &'static str {
        self.scale_for_machines(values)
    }
    fn scale_for_machines(&self, _: &mut [f64]) -> &'static str {
        "ns (cpu)"
    }
}

impl Measurement for ThreadCpu {
    type Intermediate = f64;
    type Value = f64;
    fn start(&self) -> f64 {
        thread_cpu_ns()
    }
    fn end(&self, start: f64) -> f64 {
        thread_cpu_ns() - start
    }
    fn add(&self, a: &f64, b: &f64) -> f64 {
        a + b
    }
    fn zero(&self) -> f64 {
        0.0
    }
    fn to_f64(&self, v: &f64) -> f64 {
        *v
    }
    fn formatter(&self) -> &dyn ValueFormatter {
        &NsFormatter
    }
}

fn pipeline<M: Measurement + 'static>(c: &mut Criterion<M>, label: &str) {
    let views: Vec<ViewMessages> = bench_views().into_iter().map(ViewMessages::new).collect();
    let frames: Vec<_> = views
        .iter()
        .map(|v| v.frame("cam", 0).expect("valid bench frame"))
        .collect();
    let mut pipe = FusionPipeline::new(bench_config()).expect("bench config");
    pipe.run(&frames, &[]).expect("fusion");
    let voxels = pipe.voxel_points().to_vec();
    let mut data = Vec::new();
    c.bench_function(
        &format!("{label}: fusion 3x640x480 -> 4096 (pack included)"),
        |b| {
            b.iter(|| {
                let cloud = pipe.run(&frames, &[]).expect("fusion");
                cloud.pack_pointcloud2(&mut data);
            })
        },
    );
    let mut fps = FpsSampler::new();
    let mut out = Vec::new();
    c.bench_function(
        &format!("{label}: fps {} voxels -> 4096", voxels.len()),
        |b| b.iter(|| fps.sample(&voxels, 4096, 0.005, &mut out)),
    );
}

fn wall(c: &mut Criterion) {
    pipeline(c, "wall");
}

fn cpu(c: &mut Criterion<ThreadCpu>) {
    pipeline(c, "cpu");
}

criterion_group!(wall_time, wall);
criterion_group! {
    name = cpu_time;
    config = Criterion::default().with_measurement(ThreadCpu);
    targets = cpu
}
criterion_main!(wall_time, cpu_time);
