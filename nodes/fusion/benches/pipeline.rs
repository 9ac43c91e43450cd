//! The whole pipeline on the bench scene: three 640x480 16UC1 + rgb8 views -> 4096 points.
//! `cargo bench -p twinloop-fusion --bench pipeline`

use criterion::{criterion_group, criterion_main, Criterion};
use twinloop_fusion::synthetic::{bench_config, bench_views, ViewMessages};
use twinloop_fusion::{FpsSampler, FusionPipeline};

fn pipeline(c: &mut Criterion) {
    let views: Vec<ViewMessages> = bench_views().into_iter().map(ViewMessages::new).collect();
    let ids = ["cam0", "cam1", "cam2"];
    let frames: Vec<_> = views
        .iter()
        .zip(ids)
        .map(|(v, id)| v.frame(id, 0).expect("valid bench frame"))
        .collect();
    let mut pipe = FusionPipeline::new(bench_config()).expect("bench config");
    pipe.run(&frames, &[]).expect("fusion");
    let voxels = pipe.voxel_points().to_vec();
    let mut data = Vec::new();
    c.bench_function("fusion 3x640x480 -> 4096 (pack included)", |b| {
        b.iter(|| {
            let cloud = pipe.run(&frames, &[]).expect("fusion");
            cloud.pack_pointcloud2(&mut data);
        })
    });
    let mut fps = FpsSampler::new();
    let mut out = Vec::new();
    c.bench_function(&format!("fps {} voxels -> 4096", voxels.len()), |b| {
        b.iter(|| fps.sample(&voxels, 4096, 0.005, &mut out))
    });
}

criterion_group!(benches, pipeline);
criterion_main!(benches);
