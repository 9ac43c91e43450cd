//! Manifest checks against the model, observation building, bad inputs, decoding, and the
//! onnxruntime peer on the torch.onnx.export-style fixture.

use twinloop_policy::synthetic;

use std::path::PathBuf;
use synthetic::Synthetic;
use twinloop_policy::manifest::{ClipConfig, GripperRepr, OutputConfig, PoseMode, RotationRepr};
use twinloop_policy::obs::{ObsFrame, RobotState};
use twinloop_policy::{action, Input, JointObs, Observation, PolicyError, PolicyRunner};

fn workspace() -> PathBuf {
    twinloop_common::repo_root()
}

fn fixture_dir() -> PathBuf {
    workspace().join("tests/policy/fixtures/pointnet")
}

fn fixture_manifest() -> String {
    std::fs::read_to_string(fixture_dir().join("policy.toml")).expect("fixture manifest")
}

/// A package directory with the fixture model and an edited manifest.
fn package_with(edit: impl Fn(String) -> String, tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("twinloop-policy-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    std::fs::copy(fixture_dir().join("policy.onnx"), dir.join("policy.onnx")).expect("copy model");
    std::fs::write(dir.join("policy.toml"), edit(fixture_manifest())).expect("write manifest");
    dir
}

fn load_err(edit: impl Fn(String) -> String, tag: &str) -> String {
    match PolicyRunner::load(package_with(edit, tag)) {
        Ok(_) => panic!("{tag}: loaded a mismatching package"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn torch_style_fixture_loads_and_steps_within_clip() {
    let mut r = PolicyRunner::load(fixture_dir()).expect("fixture loads");
    let s = Synthetic::new(1, 4096);
    let a = r.step(&s.observation(), s.now_s).expect("step");
    let c = &r.manifest().output.clip;
    let p = a.tcp_target.translation.vector;
    for i in 0..3 {
        assert!(p[i] >= c.position_min_m[i] && p[i] <= c.position_max_m[i]);
    }
    assert!((0.0..=0.08).contains(&a.gripper_width_m));
    // Reused buffers: a second step allocates no new input tensors and is deterministic.
    let b = r.step(&s.observation(), s.now_s).expect("step");
    assert_eq!(a, b);
    assert_eq!(r.latency().steps, 2);
}

#[test]
fn manifest_mismatches_fail_with_clear_messages() {
    let e = load_err(
        |m| m.replace("name = \"state\"", "name = \"robot_state\""),
        "name",
    );
    assert!(e.contains("robot_state") && e.contains("state"), "{e}");
    let e = load_err(
        |m| {
            m.replace("shape = [1, 4096, 6]", "shape = [1, 2048, 6]")
                .replace("count = 4096", "count = 2048")
        },
        "dim",
    );
    assert!(
        e.contains("dim 1 is 4096 in the model, 2048 in the manifest"),
        "{e}"
    );
    let e = load_err(
        |m| m.replace("shape = [1, 4096, 6]", "shape = [4096, 6]"),
        "rank",
    );
    assert!(e.contains("rank 3") && e.contains("rank 2"), "{e}");
    let e = load_err(
        |m| m.replace("name = \"action\"", "name = \"actions\""),
        "outname",
    );
    assert!(
        e.contains("output `actions` not in the model's outputs [\"action\"]"),
        "{e}"
    );
    let e = load_err(
        |m| m.replace("rotation = \"rot6d\"", "rotation = \"quat_xyzw\""),
        "outlen",
    );
    assert!(
        e.contains("holds 10 values") && e.contains("needs 8"),
        "{e}"
    );
    let e = load_err(|m| m.replace("\"tcp_rot6d\", ", ""), "statelen");
    assert!(
        e.contains("holds 24 values but its source builds 18"),
        "{e}"
    );
    let e = load_err(
        |m| m.replace("control_rate_hz = 30.0", "control_rate_hz = 30.0\nrate = 1"),
        "unknown",
    );
    assert!(e.contains("unknown field `rate`"), "{e}");
    let e = load_err(
        |m| {
            let cut = m
                .find("[[policy.inputs]]\nname = \"indicator\"")
                .expect("indicator input");
            let end = m.find("[policy.output]").expect("output");
            format!("{}{}", &m[..cut], &m[end..])
        },
        "missing",
    );
    assert!(
        e.contains("model inputs the manifest does not describe: [\"indicator\"]"),
        "{e}"
    );
    let e = load_err(
        |m| m.replace("model = \"policy.onnx\"", "model = \"nope.onnx\""),
        "file",
    );
    assert!(e.contains("nope.onnx") && e.contains("cannot load"), "{e}");
}

/// A manifest edit that adds `key = value` to the fixture's points source.
fn points_key(key: &'static str) -> impl Fn(&'static str) -> Box<dyn Fn(String) -> String> {
    move |v| {
        Box::new(move |m: String| {
            m.replace(
                "resample = \"stride\"",
                &format!("resample = \"stride\", {key} = {v}"),
            )
        })
    }
}

#[test]
fn the_points_input_says_whether_the_robot_stays_in_the_cloud() {
    use twinloop_policy::manifest::RobotPoints;
    let with = points_key("robot");
    let r = PolicyRunner::load(fixture_dir()).expect("fixture loads");
    assert_eq!(r.manifest().robot_points(), None);
    for (v, want) in [
        ("\"kept\"", RobotPoints::Kept),
        ("\"removed\"", RobotPoints::Removed),
    ] {
        let r = PolicyRunner::load(package_with(with(v), "robot")).expect("loads");
        assert_eq!(r.manifest().robot_points(), Some(want));
    }
    let e = load_err(with("\"filtered\""), "robotbad");
    assert!(e.contains("filtered") && e.contains("kept"), "{e}");
    // The shipped student was trained on clouds that keep the arm.
    let student = workspace().join("policies/student");
    let m = twinloop_policy::Manifest::from_dir(&student).expect("student manifest");
    assert_eq!(m.robot_points(), Some(RobotPoints::Kept));
}

#[test]
fn the_points_input_names_the_camera_resolution_it_was_trained_at() {
    let with = points_key("camera_px");
    let r = PolicyRunner::load(fixture_dir()).expect("fixture loads");
    assert_eq!(r.manifest().camera_px(), None);
    let r = PolicyRunner::load(package_with(with("[320, 240]"), "px")).expect("loads");
    assert_eq!(r.manifest().camera_px(), Some([320, 240]));
    for bad in ["[320, 0]", "[99999, 240]"] {
        let e = load_err(with(bad), "pxbad");
        assert!(e.contains("camera_px"), "{e}");
    }
    let e = load_err(with("[320]"), "pxshort");
    assert!(e.contains("camera_px") || e.contains("length"), "{e}");
    // The shipped student's clouds were rendered at 320x240 (policies/student/pipeline.py).
    let student = workspace().join("policies/student");
    let m = twinloop_policy::Manifest::from_dir(&student).expect("student manifest");
    assert_eq!(m.camera_px(), Some([320, 240]));
}

#[test]
fn a_crop_keeps_only_the_points_near_the_indicator() {
    let with = points_key("crop_radius_m");
    let s = Synthetic::new(4, 5000);
    let ind = s.indicator_m.map(|v| v as f32);
    let dist = |p: &[f32; 3]| {
        ((p[0] - ind[0]).powi(2) + (p[1] - ind[1]).powi(2) + (p[2] - ind[2]).powi(2)).sqrt()
    };
    // A radius that keeps about a third of the cloud (fewer points than the model's 4096, so
    // some are repeated).
    let mut d: Vec<f32> = s.xyz.iter().map(dist).collect();
    d.sort_by(f32::total_cmp);
    let r = d[d.len() / 3];
    let r_text: &'static str = Box::leak(format!("{r}").into_boxed_str());
    let runner = PolicyRunner::load(package_with(with(r_text), "crop")).expect("loads");
    let t = runner
        .build_inputs(&s.observation(), s.now_s)
        .expect("inputs");
    let points = &t[0].2;
    let kept: Vec<usize> = (0..s.xyz.len()).filter(|&i| dist(&s.xyz[i]) <= r).collect();
    let (m, count) = (kept.len(), 4096);
    assert!(m > 100 && m < count, "{m} points kept");
    // Slot k holds kept point k * m / count, centred on the indicator: evenly spread over the
    // kept points, each of them used.
    for k in [0, 1, 777, 2048, count - 1] {
        let src = kept[k * m / count];
        for c in 0..3 {
            let want = s.xyz[src][c] - ind[c];
            assert!((points[k * 6 + c] - want).abs() < 1e-6, "slot {k}");
        }
    }
    for k in 0..count {
        let p = [points[k * 6], points[k * 6 + 1], points[k * 6 + 2]];
        assert!((p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt() <= r + 1e-5);
    }
    // A crop that holds nothing: the step is refused with a reason, and nothing is decided.
    let mut empty = PolicyRunner::load(package_with(with("1e-9"), "crop0")).expect("loads");
    match empty.step(&s.observation(), s.now_s) {
        Err(PolicyError::BadInput(e)) => assert!(e.contains("crop_radius_m"), "{e}"),
        other => panic!("expected a rejected cloud, got {other:?}"),
    }
    for bad in ["0.0", "-0.2", "inf"] {
        let e = load_err(with(bad), "cropbad");
        assert!(e.contains("crop_radius_m"), "{bad}: {e}");
    }
    // The shipped student reads the 0.25 m around its handle (policies/student/pipeline.py).
    let student = workspace().join("policies/student");
    let m = twinloop_policy::Manifest::from_dir(&student).expect("student manifest");
    assert!(matches!(
        m.points_input(),
        Some(twinloop_policy::manifest::InputSource::Points {
            crop_radius_m: Some(r),
            ..
        }) if *r == 0.25
    ));
    // Without a crop the stride is unchanged (observation_tensors_follow_the_manifest).
    let r = PolicyRunner::load(fixture_dir()).expect("fixture loads");
    assert!(matches!(
        r.manifest().points_input(),
        Some(twinloop_policy::manifest::InputSource::Points {
            crop_radius_m: None,
            ..
        })
    ));
}

#[test]
fn missing_stale_and_bad_inputs_are_typed_errors() {
    let mut r = PolicyRunner::load(fixture_dir()).expect("fixture loads");
    let s = Synthetic::new(2, 4096);
    let base = s.observation();
    let no_cloud = Observation {
        cloud: None,
        ..base
    };
    assert_eq!(
        r.step(&no_cloud, s.now_s),
        Err(PolicyError::Missing(Input::Cloud))
    );
    let no_joints = Observation {
        joints: None,
        ..base
    };
    assert_eq!(
        r.step(&no_joints, s.now_s),
        Err(PolicyError::Missing(Input::Joints))
    );
    let no_ind = Observation {
        indicator_m: None,
        ..base
    };
    assert_eq!(
        r.step(&no_ind, s.now_s),
        Err(PolicyError::Missing(Input::Indicator))
    );
    match r.step(&base, s.now_s + 1.0) {
        Err(PolicyError::Stale {
            input: Input::Joints,
            age_s,
        }) => assert!((age_s - 1.02).abs() < 1e-9),
        other => panic!("expected stale joints, got {other:?}"),
    }
    let mut j = s.joints;
    j.q[3] = f64::NAN;
    let nan = Observation {
        joints: Some(j),
        ..base
    };
    assert!(matches!(
        r.step(&nan, s.now_s),
        Err(PolicyError::BadInput(_))
    ));
    let mut bad_xyz = s.xyz.clone();
    bad_xyz[17][1] = f32::INFINITY;
    let cloud = twinloop_policy::CloudRef {
        stamp_s: 10.0,
        xyz_m: &bad_xyz,
        rgb: &s.rgb,
    };
    let inf = Observation {
        cloud: Some(cloud),
        ..base
    };
    assert!(matches!(r.step(&inf, s.now_s), Err(PolicyError::BadInput(m)) if m.contains("17")));
    let short = twinloop_policy::CloudRef {
        stamp_s: 10.0,
        xyz_m: &s.xyz[..10],
        rgb: &s.rgb,
    };
    let mis = Observation {
        cloud: Some(short),
        ..base
    };
    assert!(
        matches!(r.step(&mis, s.now_s), Err(PolicyError::BadInput(m)) if m.contains("colours"))
    );
    assert!(matches!(
        r.step(&base, f64::NAN),
        Err(PolicyError::BadInput(_))
    ));
    // Huge but finite points overflow inside the network: whatever comes out is either dropped
    // as non-finite or a finite, clipped action (never a NaN target).
    let huge: Vec<[f32; 3]> = s.xyz.iter().map(|_| [3e38, -3e38, 3e38]).collect();
    let cloud = twinloop_policy::CloudRef {
        stamp_s: 10.0,
        xyz_m: &huge,
        rgb: &s.rgb,
    };
    let over = Observation {
        cloud: Some(cloud),
        ..base
    };
    match r.step(&over, s.now_s) {
        Err(PolicyError::NonFinite(_)) => {}
        Ok(a) => assert!(a
            .tcp_target
            .translation
            .vector
            .iter()
            .all(|v| v.is_finite())),
        Err(e) => panic!("unexpected {e}"),
    }
    // And it still works afterwards.
    assert!(r.step(&base, s.now_s).is_ok());
}

#[test]
fn observation_tensors_follow_the_manifest() {
    let r = PolicyRunner::load(fixture_dir()).expect("fixture loads");
    let arm = r.builder().arm().clone();
    let mut s = Synthetic::new(3, 5000);
    s.joints.q = arm.lower;
    s.joints.q[6] = arm.upper[6];
    let obs = s.observation();
    let t = r.build_inputs(&obs, s.now_s).expect("inputs");
    let names: Vec<&str> = t.iter().map(|x| x.0.as_str()).collect();
    assert_eq!(names, ["points", "state", "indicator"]);
    let (points, state, ind) = (&t[0].2, &t[1].2, &t[2].2);
    assert_eq!(points.len(), 4096 * 6);
    // Stride resampling from 5000: point k is source k * 5000 / 4096, centred on the indicator.
    let k = 1234;
    let src = k * 5000 / 4096;
    for c in 0..3 {
        let want = s.xyz[src][c] - s.indicator_m[c] as f32;
        assert!((points[k * 6 + c] - want).abs() < 1e-6);
        assert!((points[k * 6 + 3 + c] - s.rgb[src][c] as f32 / 255.0).abs() < 1e-6);
    }
    // Joint positions normalised to [-1, 1] by the limits.
    for (i, x) in state.iter().enumerate().take(6) {
        assert!((x + 1.0).abs() < 1e-6, "joint {i}: {x}");
    }
    assert!((state[6] - 1.0).abs() < 1e-6);
    for i in 0..7 {
        assert!((state[7 + i] - s.joints.qd[i] as f32).abs() < 1e-6);
    }
    // TCP position relative to the indicator, then the first two rotation columns, then width.
    let tcp = arm.fk(&s.joints.q);
    for c in 0..3 {
        let want = tcp.translation.vector[c] - s.indicator_m[c];
        assert!((state[14 + c] as f64 - want).abs() < 1e-6);
    }
    let m = tcp.rotation.to_rotation_matrix().into_inner();
    for c in 0..3 {
        assert!((state[17 + c] as f64 - m[(c, 0)]).abs() < 1e-6);
        assert!((state[20 + c] as f64 - m[(c, 1)]).abs() < 1e-6);
    }
    assert!((state[23] - 0.08).abs() < 1e-7);
    assert_eq!(
        ind,
        &vec![0.0f32; 3],
        "indicator is the origin of the observation frame"
    );
}

fn out_cfg(pose: PoseMode, rotation: RotationRepr, gripper: GripperRepr) -> OutputConfig {
    OutputConfig {
        pose,
        rotation,
        gripper,
        clip: ClipConfig {
            position_min_m: [-2.0; 3],
            position_max_m: [2.0; 3],
            max_step_m: 10.0,
            max_step_rad: 4.0,
            gripper_min_m: 0.0,
            gripper_max_m: 0.08,
        },
    }
}

#[test]
fn decoding_rotations_deltas_and_clipping() {
    let r = PolicyRunner::load(fixture_dir()).expect("fixture loads");
    let arm = r.builder().arm().clone();
    let j = JointObs {
        stamp_s: 0.0,
        q: twinloop_robot::panda::READY,
        qd: [0.0; 7],
        gripper_width_m: 0.0,
    };
    let robot = RobotState::new(&arm, &j).expect("state");
    let frame = ObsFrame {
        origin_m: nalgebra::Vector3::new(0.5, 0.0, 0.2),
        scale: 2.0,
    };
    let target = nalgebra::UnitQuaternion::from_euler_angles(0.3, -0.2, 1.0);
    let aa = target.scaled_axis();
    let cfg = out_cfg(
        PoseMode::Absolute,
        RotationRepr::AxisAngle,
        GripperRepr::Fingers,
    );
    let raw = [
        0.2f32,
        -0.4,
        0.6,
        aa.x as f32,
        aa.y as f32,
        aa.z as f32,
        0.01,
        0.015,
    ];
    let a = action::decode(&raw, &cfg, &robot, &frame).expect("decode");
    let p = a.tcp_target.translation.vector;
    assert!(
        (p - nalgebra::Vector3::new(0.6, -0.2, 0.5)).norm() < 1e-6,
        "{p}"
    );
    assert!(a.tcp_target.rotation.angle_to(&target) < 1e-6);
    assert!((a.gripper_width_m - 0.025).abs() < 1e-7);
    let m = target.to_rotation_matrix().into_inner();
    let six = [
        m[(0, 0)],
        m[(1, 0)],
        m[(2, 0)],
        m[(0, 1)] * 3.0,
        m[(1, 1)] * 3.0,
        m[(2, 1)] * 3.0,
    ];
    let mut raw6 = vec![0.0f32, 0.0, 0.0];
    raw6.extend(six.iter().map(|v| *v as f32));
    raw6.push(0.5);
    let cfg = out_cfg(PoseMode::Delta, RotationRepr::Rot6d, GripperRepr::Width);
    let a = action::decode(&raw6, &cfg, &robot, &frame).expect("decode");
    assert!(
        a.tcp_target
            .rotation
            .angle_to(&(target * robot.tcp.rotation))
            < 1e-5
    );
    assert!((a.tcp_target.translation.vector - robot.tcp.translation.vector).norm() < 1e-9);
    assert!(a.clipped && a.gripper_width_m == 0.08);
    let q = target.coords;
    let cfg = out_cfg(
        PoseMode::Absolute,
        RotationRepr::QuatXyzw,
        GripperRepr::Width,
    );
    let raw = [
        0.0f32,
        0.0,
        0.0,
        2.0 * q.x as f32,
        2.0 * q.y as f32,
        2.0 * q.z as f32,
        2.0 * q.w as f32,
        0.04,
    ];
    let a = action::decode(&raw, &cfg, &robot, &frame).expect("decode");
    assert!(a.tcp_target.rotation.angle_to(&target) < 1e-6);
    let zero = [0.0f32; 8];
    assert!(matches!(
        action::decode(&zero, &cfg, &robot, &frame),
        Err(PolicyError::NonFinite(_))
    ));
    let mut nan = raw;
    nan[2] = f32::NAN;
    assert!(matches!(
        action::decode(&nan, &cfg, &robot, &frame),
        Err(PolicyError::NonFinite(_))
    ));
    // Step clipping: at most max_step_m from the current TCP and max_step_rad of rotation.
    let mut cfg = out_cfg(
        PoseMode::Absolute,
        RotationRepr::QuatXyzw,
        GripperRepr::Width,
    );
    cfg.clip.max_step_m = 0.05;
    cfg.clip.max_step_rad = 0.1;
    let a = action::decode(&raw, &cfg, &robot, &frame).expect("decode");
    assert!(
        ((a.tcp_target.translation.vector - robot.tcp.translation.vector).norm() - 0.05).abs()
            < 1e-9
    );
    assert!((a.tcp_target.rotation.angle_to(&robot.tcp.rotation) - 0.1).abs() < 1e-9);
    assert!(a.clipped);
}

fn python() -> PathBuf {
    std::env::var_os("TWINLOOP_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace().join(".venv/bin/python"))
}

#[test]
fn onnxruntime_computes_the_same_output_on_the_same_tensors() {
    let py = python();
    assert!(
        py.exists(),
        "Python peer missing: {} (run tests/setup.sh or set TWINLOOP_PYTHON)",
        py.display()
    );
    let mut r = PolicyRunner::load(fixture_dir()).expect("fixture loads");
    let s = Synthetic::new(4, 4096);
    let obs = s.observation();
    let inputs = r.build_inputs(&obs, s.now_s).expect("inputs");
    r.step(&obs, s.now_s).expect("step");
    let raw = r.last_output().expect("raw").to_vec();
    let json = serde_json::json!({
        "inputs": inputs.iter().map(|(n, sh, v)| serde_json::json!({"name": n, "shape": sh, "data": v})).collect::<Vec<_>>(),
        "output": raw,
    });
    let path =
        std::env::temp_dir().join(format!("twinloop-policy-dump-{}.json", std::process::id()));
    std::fs::write(&path, json.to_string()).expect("write dump");
    let out = std::process::Command::new(&py)
        .arg(workspace().join("tests/policy/ort_check.py"))
        .arg(fixture_dir().join("policy.onnx"))
        .arg(&path)
        .output()
        .expect("run python peer");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        !text.contains("No module named"),
        "Python peer lacks a package (tests/requirements/policy.txt): {text}"
    );
    assert!(out.status.success(), "tract and onnxruntime differ: {text}");
}
