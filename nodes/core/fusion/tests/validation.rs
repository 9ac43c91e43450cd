//! Bad inputs are rejected with typed errors and readable messages; nothing panics.

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use proptest::prelude::*;
use twinloop_fusion::shapes::shape_contains;
use twinloop_fusion::synthetic::{
    bench_config, cabinet_scene, d435_640x480, partmanip_rig, ViewMessages,
};
use twinloop_fusion::{
    pack_rgb, validate_camera_info, validate_color, validate_depth, CameraFrame, Cloud,
    FusionConfig, FusionError, FusionPipeline, InputError, RawImage, RobotShape, ShapeError,
    ShapeKind, FIELDS,
};

fn raw<'a>(encoding: &'a str, width: u32, height: u32, step: u32, data: &'a [u8]) -> RawImage<'a> {
    RawImage {
        width,
        height,
        encoding,
        is_bigendian: 0,
        step,
        data,
        frame_id: "cam",
    }
}

#[test]
fn image_errors() {
    let d = [0u8; 4 * 3 * 2];
    let ok = validate_depth(&raw("16UC1", 4, 3, 8, &d[..24])).unwrap();
    assert_eq!((ok.width(), ok.height(), ok.step()), (4, 3, 8));
    assert!(validate_depth(&raw("mono16", 4, 3, 8, &d[..24])).is_ok());
    assert!(validate_depth(&raw("32FC1", 2, 3, 8, &d[..24])).is_ok());
    // Padded rows are fine.
    assert!(validate_depth(&raw("16UC1", 3, 3, 8, &d[..24])).is_ok());

    let cases: Vec<(RawImage<'_>, &str)> = vec![
        (raw("16UC1", 0, 3, 8, &d[..0]), "empty image"),
        (
            raw("8UC1", 4, 3, 8, &d[..24]),
            "unsupported encoding \"8UC1\"",
        ),
        (
            raw("16UC1", 4, 3, 7, &d[..21]),
            "step 7 is shorter than width 4 x 2",
        ),
        (
            raw("16UC1", 4, 3, 8, &d[..23]),
            "data length 23 != step 8 x height 3",
        ),
        (
            raw("32FC1", 4, 3, 8, &d[..24]),
            "step 8 is shorter than width 4 x 4",
        ),
        (
            RawImage {
                is_bigendian: 1,
                ..raw("16UC1", 4, 3, 8, &d[..24])
            },
            "big-endian",
        ),
        (
            RawImage {
                frame_id: "",
                ..raw("16UC1", 4, 3, 8, &d[..24])
            },
            "empty frame_id",
        ),
    ];
    for (img, want) in cases {
        let err = validate_depth(&img).unwrap_err();
        assert!(
            err.to_string().contains(want),
            "{err} does not say {want:?}"
        );
        assert!(err.to_string().starts_with("depth"), "{err}");
    }
    let c = [0u8; 4 * 3 * 4];
    assert!(validate_color(&raw("rgb8", 4, 3, 12, &c[..36])).is_ok());
    assert!(validate_color(&raw("bgra8", 4, 3, 16, &c[..48])).is_ok());
    let err = validate_color(&raw("mono8", 4, 3, 4, &c[..12])).unwrap_err();
    assert!(matches!(err, InputError::Encoding { .. }), "{err}");
    let err = validate_color(&raw("rgb8", 4, 3, 12, &c[..40])).unwrap_err();
    assert_eq!(
        err.to_string(),
        "color: data length 40 != step 12 x height 3"
    );
}

#[test]
fn camera_info_errors() {
    let k = d435_640x480().k();
    assert!(validate_camera_info(640, 480, &k, "cam").is_ok());
    let mut nan = k;
    nan[2] = f64::NAN;
    let mut skew = k;
    skew[1] = 0.5;
    let mut neg = k;
    neg[0] = -615.0;
    let mut proj = k;
    proj[6] = 0.1;
    let cases = [
        (validate_camera_info(640, 480, &[0.0; 9], "cam"), "singular"),
        (validate_camera_info(640, 480, &nan, "cam"), "non-finite"),
        (validate_camera_info(640, 480, &skew, "cam"), "skewed"),
        (validate_camera_info(640, 480, &neg, "cam"), "singular"),
        (validate_camera_info(640, 480, &proj, "cam"), "singular"),
        (validate_camera_info(0, 480, &k, "cam"), "empty image"),
        (validate_camera_info(640, 480, &k, ""), "empty frame_id"),
    ];
    for (r, want) in cases {
        let err = r.unwrap_err();
        assert!(
            err.to_string().contains(want),
            "{err} does not say {want:?}"
        );
    }
}

#[test]
fn frame_pairing_errors() {
    let d = vec![0u8; 8 * 4 * 2];
    let c = vec![0u8; 8 * 4 * 3];
    let depth = validate_depth(&raw("16UC1", 8, 4, 16, &d)).unwrap();
    let color = validate_color(&raw("rgb8", 8, 4, 24, &c)).unwrap();
    let small = validate_color(&raw("rgb8", 4, 4, 12, &c[..48])).unwrap();
    let other = validate_color(&RawImage {
        frame_id: "other",
        ..raw("rgb8", 8, 4, 24, &c)
    })
    .unwrap();
    let k = [5.0, 0.0, 4.0, 0.0, 5.0, 2.0, 0.0, 0.0, 1.0];
    let info = validate_camera_info(8, 4, &k, "cam").unwrap();
    let info_big = validate_camera_info(16, 4, &k, "cam").unwrap();
    let id = Isometry3::identity();
    assert!(CameraFrame::new(depth, color, info, id, 0).is_ok());
    let err = CameraFrame::new(depth, small, info, id, 0).unwrap_err();
    assert_eq!(err.to_string(), "depth is 8x4 but color is 4x4");
    let err = CameraFrame::new(depth, color, info_big, id, 0).unwrap_err();
    assert_eq!(err.to_string(), "depth is 8x4 but camera_info is 16x4");
    let err = CameraFrame::new(depth, other, info, id, 0).unwrap_err();
    assert!(matches!(err, InputError::FrameMismatch { .. }), "{err}");
    let err = CameraFrame::with_info_frame(depth, color, info, "elsewhere", id, 0).unwrap_err();
    assert!(
        err.to_string().contains("camera_info is \"elsewhere\""),
        "{err}"
    );
    let bad = Isometry3::translation(f64::NAN, 0.0, 0.0);
    assert_eq!(
        CameraFrame::new(depth, color, info, bad, 0).unwrap_err(),
        InputError::ExtrinsicNonFinite
    );
}

#[test]
fn config_is_validated_and_strict() {
    assert!(FusionPipeline::new(FusionConfig::default()).is_ok());
    let bad = [
        FusionConfig {
            voxel_size_m: 0.0,
            ..Default::default()
        },
        FusionConfig {
            min_depth_m: 2.0,
            max_depth_m: 1.0,
            ..Default::default()
        },
        FusionConfig {
            workspace_min_m: [1.0, 0.0, 0.0],
            workspace_max_m: [0.0, 1.0, 1.0],
            ..Default::default()
        },
        FusionConfig {
            num_points: 0,
            ..Default::default()
        },
        FusionConfig {
            voxel_size_m: 0.0001,
            workspace_max_m: [100.0, 100.0, 100.0],
            ..Default::default()
        },
        FusionConfig {
            max_depth_m: f64::NAN,
            ..Default::default()
        },
        FusionConfig {
            self_filter_padding_m: -0.1,
            ..Default::default()
        },
    ];
    for c in bad {
        let err = FusionPipeline::new(c.clone()).unwrap_err();
        assert!(matches!(err, FusionError::Config(_)), "{c:?}");
        assert!(err.to_string().starts_with("fusion config: "), "{err}");
    }
    let parsed: FusionConfig = serde_json::from_str(r#"{"voxel_size_m": 0.01}"#).unwrap();
    assert_eq!(parsed.voxel_size_m, 0.01);
    assert_eq!(parsed.num_points, 4096);
    let unknown = serde_json::from_str::<FusionConfig>(r#"{"voxel_size": 0.01}"#).unwrap_err();
    assert!(unknown.to_string().contains("unknown field"), "{unknown}");
}

#[test]
fn pointcloud2_layout_and_bytes() {
    let cloud = Cloud {
        points: vec![[1.0, -2.0, 0.5], [0.25, 0.0, 3.0]],
        colors: vec![[255, 128, 1], [0, 0, 0]],
        ..Default::default()
    };
    let mut data = Vec::new();
    let l = cloud.pack_pointcloud2(&mut data);
    assert_eq!(
        (l.height, l.width, l.point_step, l.row_step),
        (1, 2, 16, 32)
    );
    assert!(!l.is_bigendian && l.is_dense);
    let names: Vec<_> = l
        .fields
        .iter()
        .map(|f| (f.name, f.offset, f.datatype, f.count))
        .collect();
    assert_eq!(
        names,
        [
            ("x", 0, 7, 1),
            ("y", 4, 7, 1),
            ("z", 8, 7, 1),
            ("rgb", 12, 7, 1)
        ]
    );
    assert_eq!(l.fields, FIELDS);
    assert_eq!(data.len(), 32);
    let f = |o: usize| f32::from_le_bytes(data[o..o + 4].try_into().unwrap());
    assert_eq!([f(0), f(4), f(8)], [1.0, -2.0, 0.5]);
    assert_eq!([f(16), f(20), f(24)], [0.25, 0.0, 3.0]);
    let rgb = u32::from_le_bytes(data[12..16].try_into().unwrap());
    assert_eq!(rgb, 0x00FF_8001);
    assert_eq!(pack_rgb([255, 128, 1]).to_bits(), 0x00FF_8001);
    assert_eq!(
        cloud.features()[0],
        [1.0, -2.0, 0.5, 1.0, 128.0 / 255.0, 1.0 / 255.0]
    );
}

#[test]
fn self_filter_removes_points_inside_robot_shapes() {
    let (scene, center) = cabinet_scene();
    let views: Vec<ViewMessages> = partmanip_rig(center)
        .iter()
        .map(|p| ViewMessages::new(scene.render(d435_640x480(), *p)))
        .collect();
    let frames: Vec<_> = views.iter().map(|v| v.frame("cam", 0).unwrap()).collect();
    // A "gripper" resting on the cabinet top, a "forearm" capsule across its front, a box link.
    let shapes = [
        RobotShape {
            base_t_shape: Isometry3::translation(0.75, 0.0, 0.6),
            kind: ShapeKind::Sphere { radius_m: 0.06 },
        },
        RobotShape {
            base_t_shape: Isometry3::from_parts(
                Translation3::new(0.55, 0.1, 0.3),
                UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 1.2),
            ),
            kind: ShapeKind::Capsule {
                half_length_m: 0.1,
                radius_m: 0.04,
            },
        },
        RobotShape {
            base_t_shape: Isometry3::from_parts(
                Translation3::new(0.95, -0.25, 0.3),
                UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.5),
            ),
            kind: ShapeKind::Box {
                half_extents_m: [0.05, 0.05, 0.1],
            },
        },
    ];
    let config = bench_config();
    let pad = config.self_filter_padding_m;
    let mut pipe = FusionPipeline::new(config).unwrap();
    let unfiltered = pipe.run(&frames, &[]).unwrap().distinct_points;
    let cloud = pipe.run(&frames, &shapes).unwrap().clone();
    let mut portable = FusionPipeline::new(bench_config()).unwrap();
    portable.force_portable(true);
    assert_eq!(
        &cloud,
        portable.run(&frames, &shapes).unwrap(),
        "AVX2 and baseline builds differ"
    );
    // Frames projected one by one as they arrive give the batch's cloud, bit for bit; an
    // abandoned partial cloud leaves nothing behind.
    let mut streamed = FusionPipeline::new(bench_config()).unwrap();
    streamed.begin(&[]).unwrap();
    streamed.add(&frames[0]);
    streamed.begin(&shapes).unwrap();
    for (i, f) in frames.iter().enumerate() {
        assert_eq!(streamed.frames_added(), i);
        streamed.add(f);
    }
    assert_eq!(
        &cloud,
        streamed.finish().unwrap(),
        "streamed and batch differ"
    );
    assert!(
        matches!(streamed.finish(), Err(FusionError::NoPoints { frames: 0 })),
        "finish closes the cloud"
    );
    assert!(
        cloud.distinct_points < unfiltered - 500,
        "{} vs {unfiltered}",
        cloud.distinct_points
    );
    // Voxel centroids may sit up to half a voxel from the raw points they average.
    let slack = 0.5 * pipe.config().voxel_size_m * 3f64.sqrt();
    for p in pipe.voxel_points() {
        let q = Point3::new(p[0] as f64, p[1] as f64, p[2] as f64);
        for s in &shapes {
            assert!(!shape_contains(s, pad - slack, q), "{q} inside {s:?}");
        }
    }
    let bad = RobotShape {
        base_t_shape: Isometry3::identity(),
        kind: ShapeKind::Sphere { radius_m: f64::NAN },
    };
    let err = pipe.run(&frames, &[shapes[0].clone(), bad]).unwrap_err();
    assert_eq!(err, FusionError::Shape(ShapeError::Invalid { index: 1 }));
    let many = vec![shapes[0].clone(); 65];
    assert!(matches!(
        pipe.run(&frames, &many).unwrap_err(),
        FusionError::Shape(ShapeError::TooMany { .. })
    ));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    /// Arbitrary message fields never panic validation, and whatever validates fuses safely.
    #[test]
    fn arbitrary_messages_never_panic(
        w in 0u32..12, h in 0u32..12, extra_step in 0u32..6, short in 0usize..3,
        denc in prop::sample::select(vec!["16UC1", "32FC1", "mono16", "rgb8", ""]),
        cenc in prop::sample::select(vec!["rgb8", "bgr8", "rgba8", "16UC1"]),
        k in prop::array::uniform9(prop::num::f64::ANY),
        bytes in prop::collection::vec(any::<u8>(), 0..2000),
        bigendian in 0u8..2,
    ) {
        let dbpp = if denc == "32FC1" { 4 } else { 2 };
        let dstep = w * dbpp + extra_step;
        let dlen = ((dstep * h) as usize).saturating_sub(short).min(bytes.len());
        let cstep = w * 4;
        let clen = ((cstep * h) as usize).min(bytes.len());
        let d = validate_depth(&RawImage { is_bigendian: bigendian, ..raw(denc, w, h, dstep, &bytes[..dlen]) });
        let c = validate_color(&raw(cenc, w, h, cstep, &bytes[..clen]));
        let info = validate_camera_info(w, h, &k, "cam");
        let good_k = [1.0 + (w as f64), 0.0, 3.0, 0.0, 2.0, 1.5, 0.0, 0.0, 1.0];
        let info2 = validate_camera_info(w, h, &good_k, "cam");
        for i in [info, info2] {
            if let (Ok(d), Ok(c), Ok(i)) = (&d, &c, i) {
                if let Ok(f) = CameraFrame::new(*d, *c, i, Isometry3::translation(0.5, 0.0, 0.5), 0) {
                    let config = FusionConfig { num_points: 16, ..Default::default() };
                    let mut pipe = FusionPipeline::new(config).unwrap();
                    let r = pipe.run(&[f], &[]);
                    if let Ok(cloud) = r {
                        prop_assert_eq!(cloud.points.len(), 16);
                        prop_assert!(cloud.points.iter().flatten().all(|v| v.is_finite()));
                    }
                }
            }
        }
    }

    /// The grid-accelerated f32 self-filter agrees with the f64 reference away from the boundary.
    #[test]
    fn self_filter_matches_reference(
        px in 0.0f64..1.0, py in -0.5f64..0.5, pz in 0.0f64..1.0,
        cx in 0.2f64..0.8, cy in -0.3f64..0.3, cz in 0.2f64..0.8,
        ax in -1.0f64..1.0, ay in -1.0f64..1.0, az in -1.0f64..1.0,
        a in 0.01f64..0.2, b in 0.01f64..0.2, c in 0.01f64..0.2, kind in 0usize..4,
    ) {
        let pose = Isometry3::from_parts(Translation3::new(cx, cy, cz), UnitQuaternion::from_scaled_axis(Vector3::new(ax, ay, az)));
        let kind = match kind {
            0 => ShapeKind::Sphere { radius_m: a },
            1 => ShapeKind::Capsule { half_length_m: a, radius_m: b },
            2 => ShapeKind::Box { half_extents_m: [a, b, c] },
            // The octahedron |x|/a + |y|/b + |z|/c <= 1: sharp corners, where padded planes
            // reach past the padded bounds.
            _ => {
                let n = Vector3::new(1.0 / a, 1.0 / b, 1.0 / c);
                let planes: Vec<[f64; 4]> = (0..8)
                    .map(|k| {
                        let s = [1, 2, 4].map(|bit| if k & bit == 0 { 1.0 } else { -1.0 });
                        let m = Vector3::new(s[0] * n.x, s[1] * n.y, s[2] * n.z) / n.norm();
                        [m.x, m.y, m.z, 1.0 / n.norm()]
                    })
                    .collect();
                ShapeKind::Convex { planes: planes.into(), bounds_m: [a, b, c] }
            }
        };
        let shape = RobotShape { base_t_shape: pose, kind };
        let p = Point3::new(px, py, pz);
        let inside = shape_contains(&shape, 0.01, p);
        // Skip points within 0.1 mm of the boundary, where f32 rounding may decide either way.
        prop_assume!(shape_contains(&shape, 0.0101, p) == shape_contains(&shape, 0.0099, p));
        let got = twinloop_fusion::shapes::filter_contains_for_test(std::slice::from_ref(&shape), 0.01, [px as f32, py as f32, pz as f32]);
        prop_assert_eq!(got, inside);
    }
}
