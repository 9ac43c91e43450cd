//! Known geometry in, known geometry out: synthetic views of a floor, a cabinet and its handle
//! from the PartManip-style three-camera rig.

use nalgebra::{Isometry3, Point3, Translation3, Vector3};
use twinloop_fusion::synthetic::{
    bench_config, cabinet_scene, d435_640x480, partmanip_rig, Paint, Rendered, Scene, Surface,
};
use twinloop_fusion::{
    fps_exact, validate_camera_info, validate_color, validate_depth, CameraFrame, Cloud,
    FusionConfig, FusionError, FusionPipeline, Intrinsics, RawImage,
};

/// Owned message bytes for one view in a chosen encoding.
struct Msg {
    depth: Vec<u8>,
    depth_enc: &'static str,
    color: Vec<u8>,
    color_enc: &'static str,
    view: Rendered,
}

impl Msg {
    fn new(view: &Rendered, depth_enc: &'static str, color_enc: &'static str) -> Msg {
        let depth = match depth_enc {
            "16UC1" => view.depth_16uc1(),
            _ => view.depth_32fc1(),
        };
        let color = match color_enc {
            "rgb8" => view.rgb8(),
            _ => view.bgr8(),
        };
        Msg {
            depth,
            depth_enc,
            color,
            color_enc,
            view: view.clone(),
        }
    }

    fn frame_at(&self, base_t_optical: Isometry3<f64>) -> CameraFrame<'_> {
        let k = self.view.intrinsics;
        let bpp = |enc: &str| match enc {
            "16UC1" => 2,
            "32FC1" => 4,
            _ => 3,
        };
        let raw = |encoding: &'static str, data: &'static [u8]| RawImage {
            width: k.width,
            height: k.height,
            encoding,
            is_bigendian: 0,
            step: k.width * bpp(encoding),
            data,
            frame_id: "cam_optical",
        };
        // Lifetimes: the raw views borrow self's buffers.
        let depth = validate_depth(&RawImage {
            data: &self.depth,
            ..raw(self.depth_enc, &[])
        })
        .expect("valid depth");
        let color = validate_color(&RawImage {
            data: &self.color,
            ..raw(self.color_enc, &[])
        })
        .expect("valid color");
        let info = validate_camera_info(k.width, k.height, &k.k(), "cam_optical").expect("valid K");
        CameraFrame::new(depth, color, info, base_t_optical, 7).expect("consistent frame")
    }

    fn frame(&self) -> CameraFrame<'_> {
        self.frame_at(self.view.base_t_optical)
    }
}

fn rig_views(scene: &Scene, center: Point3<f64>) -> Vec<Rendered> {
    partmanip_rig(center)
        .iter()
        .map(|p| scene.render(d435_640x480(), *p))
        .collect()
}

fn fuse(config: FusionConfig, frames: &[CameraFrame<'_>]) -> Cloud {
    FusionPipeline::new(config)
        .expect("config")
        .run(frames, &[])
        .expect("fusion")
        .clone()
}

fn max_error(scene: &Scene, pts: &[[f32; 3]]) -> f64 {
    pts.iter()
        .map(|p| scene.distance(&Point3::new(p[0] as f64, p[1] as f64, p[2] as f64)))
        .fold(0.0, f64::max)
}

#[test]
fn three_views_fuse_onto_the_surfaces_in_every_encoding() {
    let (scene, center) = cabinet_scene();
    let views = rig_views(&scene, center);
    let mut clouds = Vec::new();
    for (denc, cenc) in [
        ("16UC1", "rgb8"),
        ("16UC1", "bgr8"),
        ("32FC1", "rgb8"),
        ("32FC1", "bgr8"),
    ] {
        let msgs: Vec<Msg> = views.iter().map(|v| Msg::new(v, denc, cenc)).collect();
        let frames: Vec<CameraFrame<'_>> = msgs.iter().map(Msg::frame).collect();
        let mut pipe = FusionPipeline::new(bench_config()).unwrap();
        let cloud = pipe.run(&frames, &[]).unwrap().clone();
        assert_eq!(cloud.points.len(), 4096);
        assert_eq!(cloud.colors.len(), 4096);
        assert_eq!(cloud.stamp_ns, 7);
        assert!(
            cloud.distinct_points > 20_000,
            "{denc}: only {} voxels",
            cloud.distinct_points
        );
        // Every voxel centroid, not only the samples, lies on a surface.
        let err = max_error(&scene, pipe.voxel_points());
        eprintln!(
            "{denc}/{cenc}: {} voxels, max surface error {:.3} mm",
            cloud.distinct_points,
            err * 1e3
        );
        assert!(err < 0.002, "{denc}/{cenc}: max surface error {err} m");
        let lo = bench_config().workspace_min_m;
        let hi = bench_config().workspace_max_m;
        for p in &cloud.points {
            for a in 0..3 {
                assert!(
                    p[a] as f64 >= lo[a] && (p[a] as f64) < hi[a],
                    "point {p:?} outside the crop box"
                );
            }
        }
        clouds.push(cloud);
    }
    // The color encoding changes nothing; the depth encoding only moves points within rounding.
    assert_eq!(clouds[0], clouds[1]);
    assert_eq!(clouds[2], clouds[3]);
}

#[test]
fn colors_land_on_the_right_points() {
    let (scene, center) = cabinet_scene();
    let views = rig_views(&scene, center);
    let msgs: Vec<Msg> = views.iter().map(|v| Msg::new(v, "32FC1", "bgr8")).collect();
    let frames: Vec<CameraFrame<'_>> = msgs.iter().map(Msg::frame).collect();
    let cloud = fuse(bench_config(), &frames);
    let (floor, cabinet, handle) = (&scene.surfaces[0], &scene.surfaces[1], &scene.surfaces[2]);
    let mut checked = [0usize; 3];
    for (p, c) in cloud.points.iter().zip(&cloud.colors) {
        let q = Point3::new(p[0] as f64, p[1] as f64, p[2] as f64);
        let Paint::Checker { a, b, cell_m } = *floor.paint() else {
            unreachable!()
        };
        let to_line = |v: f64| {
            let f = (v / cell_m).rem_euclid(1.0);
            f.min(1.0 - f) * cell_m
        };
        let voxel = bench_config().voxel_size_m;
        if floor.distance(&q) < 0.002
            && cabinet.distance(&q) > 2.0 * voxel
            && handle.distance(&q) > 2.0 * voxel
        {
            if to_line(q.x) > voxel && to_line(q.y) > voxel {
                assert_eq!(*c, floor.paint().at(&q), "floor point {q} has {c:?}");
                assert!(*c == a || *c == b);
                checked[0] += 1;
            }
        } else if cabinet.distance(&q) < 0.002
            && q.z > 2.0 * voxel
            && handle.distance(&q) > 2.0 * voxel
        {
            assert_eq!(*c, [180, 40, 40], "cabinet point {q} has {c:?}");
            checked[1] += 1;
        } else if handle.distance(&q) < 0.002 && cabinet.distance(&q) > 2.0 * voxel {
            assert_eq!(*c, [30, 160, 60], "handle point {q} has {c:?}");
            checked[2] += 1;
        }
    }
    assert!(
        checked[0] > 300 && checked[1] > 1000 && checked[2] > 3,
        "too few points checked: {checked:?}"
    );
}

#[test]
fn moving_a_camera_extrinsic_moves_its_points() {
    let plane = Scene {
        surfaces: vec![Surface::Plane {
            point: Point3::origin(),
            normal: Vector3::z(),
            paint: Paint::Solid([9, 99, 199]),
        }],
    };
    let center = Point3::new(0.7, 0.0, 0.0);
    let pose = partmanip_rig(center)[1];
    let view = plane.render(d435_640x480(), pose);
    let msg = Msg::new(&view, "32FC1", "rgb8");
    let config = FusionConfig {
        workspace_min_m: [0.2, -0.6, -0.1],
        workspace_max_m: [1.4, 0.6, 0.5],
        ..FusionConfig::default()
    };
    let at_pose = fuse(config.clone(), &[msg.frame()]);
    assert!(max_error(&plane, &at_pose.points) < 0.002);
    // The same images with the camera 5 cm higher and turned 10 degrees about base z.
    let delta = Isometry3::from_parts(
        Translation3::new(0.0, 0.0, 0.05),
        nalgebra::UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 10f64.to_radians()),
    );
    let moved = fuse(config, &[msg.frame_at(delta * pose)]);
    for p in &moved.points {
        assert!(
            (p[2] - 0.05).abs() < 0.002,
            "moved point {p:?} not on z = 0.05"
        );
        let back =
            delta.inverse_transform_point(&Point3::new(p[0] as f64, p[1] as f64, p[2] as f64));
        assert!(plane.distance(&back) < 0.002);
    }
    assert_eq!(moved.colors[0], [9, 99, 199]);
}

#[test]
fn output_is_deterministic_and_fps_is_exact() {
    let (scene, center) = cabinet_scene();
    let views = rig_views(&scene, center);
    let msgs: Vec<Msg> = views.iter().map(|v| Msg::new(v, "16UC1", "rgb8")).collect();
    let frames: Vec<CameraFrame<'_>> = msgs.iter().map(Msg::frame).collect();
    let mut pipe = FusionPipeline::new(bench_config()).unwrap();
    let first = pipe.run(&frames, &[]).unwrap().clone();
    let again = pipe.run(&frames, &[]).unwrap().clone();
    let fresh = fuse(bench_config(), &frames);
    assert_eq!(first, again);
    assert_eq!(first, fresh);
    // The AVX2 build of the hot loops (used when the CPU has it) changes nothing.
    let mut portable = FusionPipeline::new(bench_config()).unwrap();
    portable.force_portable(true);
    assert_eq!(&first, portable.run(&frames, &[]).unwrap());
    // The pruned sampler picks exactly what textbook FPS picks.
    let voxels = pipe.voxel_points().to_vec();
    let exact: Vec<[f32; 3]> = fps_exact(&voxels, 4096)
        .iter()
        .map(|&i| voxels[i as usize])
        .collect();
    assert_eq!(first.points, exact);
    assert!(first.coverage_radius_m > 0.0 && first.coverage_radius_m < 0.03);
}

#[test]
fn few_points_are_padded_by_repetition() {
    let (scene, center) = cabinet_scene();
    let views = rig_views(&scene, center);
    let msgs: Vec<Msg> = views.iter().map(|v| Msg::new(v, "16UC1", "rgb8")).collect();
    let frames: Vec<CameraFrame<'_>> = msgs.iter().map(Msg::frame).collect();
    // A 6 cm patch of the cabinet top at 1 cm voxels: a few dozen voxels.
    let config = FusionConfig {
        workspace_min_m: [0.72, -0.03, 0.55],
        workspace_max_m: [0.78, 0.03, 0.65],
        voxel_size_m: 0.01,
        num_points: 100,
        ..FusionConfig::default()
    };
    let cloud = fuse(config, &frames);
    let n = cloud.distinct_points;
    assert!(n > 10 && n < 100, "{n} voxels");
    assert_eq!(cloud.points.len(), 100);
    for i in n..100 {
        assert_eq!(cloud.points[i], cloud.points[i % n]);
        assert_eq!(cloud.colors[i], cloud.colors[i % n]);
    }
    let distinct: std::collections::HashSet<[u32; 3]> = cloud.points[..n]
        .iter()
        .map(|p| p.map(f32::to_bits))
        .collect();
    assert_eq!(distinct.len(), n);
}

#[test]
fn empty_or_invalid_depth_gives_no_points_not_a_panic() {
    let view =
        Scene::default().render(d435_640x480(), partmanip_rig(Point3::new(0.7, 0.0, 0.3))[0]);
    assert!(view.depth_m.iter().all(|d| d.is_nan()));
    let mut msg = Msg::new(&view, "32FC1", "rgb8");
    // NaN, +-inf, negative and huge depths are all "no return".
    for (i, chunk) in msg.depth.chunks_exact_mut(4).enumerate() {
        let v = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, -1.0, 1e30, 0.0][i % 6];
        chunk.copy_from_slice(&v.to_le_bytes());
    }
    let mut pipe = FusionPipeline::new(bench_config()).unwrap();
    let err = pipe.run(&[msg.frame()], &[]).unwrap_err();
    assert_eq!(err, FusionError::NoPoints { frames: 1 });
    assert!(err.to_string().contains("no valid depth point"));
    assert_eq!(
        pipe.run(&[], &[]).unwrap_err(),
        FusionError::NoPoints { frames: 0 }
    );
}

#[test]
fn cameras_of_different_resolutions_fuse_together() {
    let (scene, center) = cabinet_scene();
    let rig = partmanip_rig(center);
    let half = Intrinsics {
        fx: 307.5,
        fy: 307.5,
        cx: 159.5,
        cy: 119.5,
        width: 320,
        height: 240,
    };
    let wide = Intrinsics {
        fx: 900.0,
        fy: 900.0,
        cx: 639.5,
        cy: 359.5,
        width: 1280,
        height: 720,
    };
    let views = [
        scene.render(half, rig[0]),
        scene.render(d435_640x480(), rig[1]),
        scene.render(wide, rig[2]),
    ];
    let msgs: Vec<Msg> = views.iter().map(|v| Msg::new(v, "16UC1", "bgr8")).collect();
    let frames: Vec<CameraFrame<'_>> = msgs.iter().map(Msg::frame).collect();
    let mut pipe = FusionPipeline::new(bench_config()).unwrap();
    let cloud = pipe.run(&frames, &[]).unwrap().clone();
    assert_eq!(cloud.points.len(), 4096);
    assert!(max_error(&scene, pipe.voxel_points()) < 0.002);
}
