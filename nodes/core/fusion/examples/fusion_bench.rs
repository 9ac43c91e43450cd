//! Renders the bench scene (three 640x480 views), writes the frames for the Python peers, and
//! times the Rust pipeline on them. Usage: fusion_bench [--out DIR] [--iters N] [--exact]
//! `--exact` also runs textbook FPS to compare coverage (slow).

use std::time::Instant;

#[path = "support/frames.rs"]
mod frames;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use twinloop_fusion::synthetic::{bench_config, bench_views, ViewMessages};
use twinloop_fusion::{
    coverage_radius, fps_exact, FpsSampler, FusionConfig, FusionPipeline, RobotShape, ShapeKind,
};

/// CPU time of this thread in ms: unlike wall time, it does not count time spent descheduled.
fn thread_cpu_ms() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime only writes the timespec we pass.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 * 1e3 + ts.tv_nsec as f64 * 1e-6
}

/// A Panda-like arm: capsules from the base up and over the cabinet, ending in a box hand.
fn arm_shapes() -> Vec<RobotShape> {
    let joints = [
        [0.0, 0.0, 0.0],
        [0.0, 0.0, 0.33],
        [0.1, 0.0, 0.6],
        [0.3, 0.05, 0.85],
        [0.5, 0.05, 0.9],
        [0.65, 0.0, 0.85],
        [0.72, 0.0, 0.72],
    ];
    let mut shapes: Vec<RobotShape> = joints
        .windows(2)
        .map(|w| {
            let (a, b) = (Vector3::from(w[0]), Vector3::from(w[1]));
            let axis = b - a;
            let rot = UnitQuaternion::rotation_between(&Vector3::z(), &axis).unwrap_or_default();
            RobotShape {
                base_t_shape: Isometry3::from_parts(Translation3::from((a + b) / 2.0), rot),
                kind: ShapeKind::Capsule {
                    half_length_m: axis.norm() / 2.0,
                    radius_m: 0.06,
                },
            }
        })
        .collect();
    shapes.extend(joints.iter().map(|j| RobotShape {
        base_t_shape: Isometry3::translation(j[0], j[1], j[2]),
        kind: ShapeKind::Sphere { radius_m: 0.07 },
    }));
    shapes.push(RobotShape {
        base_t_shape: Isometry3::translation(0.72, 0.0, 0.63),
        kind: ShapeKind::Box {
            half_extents_m: [0.03, 0.1, 0.04],
        },
    });
    shapes
}

fn median_ms(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut out = twinloop_common::repo_root().join("target/fusion_bench");
    let mut iters = 200usize;
    let mut exact = false;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--out" => out = args.next().ok_or("--out needs a directory")?.into(),
            "--iters" => iters = args.next().ok_or("--iters needs a number")?.parse()?,
            "--exact" => exact = true,
            other => return Err(format!("unknown argument {other}").into()),
        }
    }
    let config = bench_config();
    let views: Vec<ViewMessages> = bench_views().into_iter().map(ViewMessages::new).collect();
    frames::write_frames(&out, &views, &config)?;

    let ids: Vec<String> = (0..views.len())
        .map(|i| format!("cam{i}_color_optical_frame"))
        .collect();
    let frames = views
        .iter()
        .zip(&ids)
        .map(|(v, id)| v.frame(id, 0))
        .collect::<Result<Vec<_>, _>>()?;
    let mut pipe = FusionPipeline::new(config)?;
    let mut total = Vec::new();
    let mut cpu = Vec::new();
    let mut stages = [Vec::new(), Vec::new(), Vec::new()];
    let mut packed = Vec::new();
    for _ in 0..iters.max(1) {
        let (t, c) = (Instant::now(), thread_cpu_ms());
        let cloud = pipe.run(&frames, &[])?;
        cloud.pack_pointcloud2(&mut packed);
        cpu.push(thread_cpu_ms() - c);
        total.push(t.elapsed().as_secs_f64() * 1e3);
        let s = pipe.timings();
        for (v, d) in stages
            .iter_mut()
            .zip([s.project_voxelize, s.voxel_finish, s.fps])
        {
            v.push(d.as_secs_f64() * 1e3);
        }
    }
    let cloud = pipe.run(&frames, &[])?.clone();
    println!(
        "frames: 3 x 640x480 16UC1 + rgb8, voxel {} m, {} voxels -> {} points",
        pipe.config().voxel_size_m,
        cloud.distinct_points,
        cloud.points.len()
    );
    let mins = stages
        .clone()
        .map(|v| v.into_iter().fold(f64::INFINITY, f64::min));
    let [p, f, s] = stages.map(median_ms);
    println!(
        "rust stages median ms: project+crop+voxelize {p:.3}, voxel centroids {f:.3}, fps {s:.3}"
    );
    println!(
        "rust stages min ms: project+crop+voxelize {:.3}, voxel centroids {:.3}, fps {:.3}",
        mins[0], mins[1], mins[2]
    );
    println!(
        "rust_min_wall_ms={:.3}",
        total.iter().copied().fold(f64::INFINITY, f64::min)
    );
    println!("rust_median_wall_ms={:.3}", median_ms(total));
    println!("rust_median_cpu_ms={:.3}", median_ms(cpu));
    println!("rust_coverage_m={:.5}", cloud.coverage_radius_m);
    if exact {
        let pts = pipe.voxel_points().to_vec();
        let t = Instant::now();
        let idx = fps_exact(&pts, cloud.points.len());
        let exact_ms = t.elapsed().as_secs_f64() * 1e3;
        let samples: Vec<[f32; 3]> = idx.iter().map(|&i| pts[i as usize]).collect();
        println!(
            "textbook fps: {exact_ms:.1} ms, coverage {:.5} m, same samples as ours: {}",
            coverage_radius(&pts, &samples),
            samples == cloud.points
        );
        // FPS alone over other voxel counts (coarser and finer voxels of the same frames).
        for voxel in [0.008, 0.006, 0.004] {
            let mut p = FusionPipeline::new(FusionConfig {
                voxel_size_m: voxel,
                ..pipe.config().clone()
            })?;
            let pts = p.run(&frames, &[])?.clone();
            let pts_all = p.voxel_points().to_vec();
            let mut sampler = FpsSampler::new();
            let mut out = Vec::new();
            let ours: Vec<f64> = (0..20)
                .map(|_| {
                    let t = Instant::now();
                    sampler.sample(&pts_all, 4096, voxel as f32, &mut out);
                    t.elapsed().as_secs_f64() * 1e3
                })
                .collect();
            let t = Instant::now();
            let idx = fps_exact(&pts_all, 4096);
            let exact_ms = t.elapsed().as_secs_f64() * 1e3;
            let exact: Vec<[f32; 3]> = idx.iter().map(|&i| pts_all[i as usize]).collect();
            println!(
                "fps over {} voxels ({voxel} m): ours {:.2} ms, textbook {exact_ms:.1} ms; coverage ours {:.5} m, textbook {:.5} m",
                pts_all.len(),
                median_ms(ours),
                pts.coverage_radius_m,
                coverage_radius(&pts_all, &exact)
            );
        }
    }
    // With a robot self-filter: an arm of capsules reaching over the cabinet, its box hand
    // touching the top.
    let shapes = arm_shapes();
    let with_filter: Vec<f64> = (0..iters.max(1))
        .map(|_| {
            let c = thread_cpu_ms();
            let _ = pipe.run(&frames, &shapes);
            thread_cpu_ms() - c
        })
        .collect();
    let removed = cloud.kept_points - pipe.run(&frames, &shapes)?.kept_points;
    println!(
        "with self-filter ({} shapes, {removed} points removed): median cpu ms {:.3}",
        shapes.len(),
        median_ms(with_filter)
    );
    println!("frames written to {}", out.display());
    Ok(())
}
