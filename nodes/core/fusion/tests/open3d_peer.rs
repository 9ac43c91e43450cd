//! Same frames through Open3D's legacy pipeline (the Python peer, tests/fusion/open3d_check.py):
//! our voxels must match Open3D's voxels of the same crop. Needs `open3d` in the workspace venv
//! (tests/requirements/fusion.txt) or `$TWINLOOP_PYTHON`; fails, never skips, without it.

use std::path::PathBuf;
use std::process::Command;

use twinloop_fusion::synthetic::{bench_config, bench_views, ViewMessages};
use twinloop_fusion::FusionPipeline;

#[path = "../examples/support/frames.rs"]
mod frames;

fn workspace() -> PathBuf {
    twinloop_common::repo_root()
}

fn python() -> PathBuf {
    std::env::var_os("TWINLOOP_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace().join(".venv/bin/python"))
}

#[test]
fn voxels_match_open3d_on_the_same_frames() {
    let dir = std::env::temp_dir().join(format!("twinloop-fusion-peer-{}", std::process::id()));
    let config = bench_config();
    let views: Vec<ViewMessages> = bench_views().into_iter().map(ViewMessages::new).collect();
    frames::write_frames(&dir, &views, &config).expect("write frames");
    let frames: Vec<_> = views
        .iter()
        .map(|v| v.frame("cam", 0).expect("frame"))
        .collect();
    let mut pipe = FusionPipeline::new(config.clone()).expect("config");
    let kept = pipe.run(&frames, &[]).expect("fusion").kept_points as f64;
    let mut ours: Vec<u8> = pipe
        .voxel_points()
        .iter()
        .flatten()
        .flat_map(|v| v.to_le_bytes())
        .collect();
    ours.extend(pipe.voxel_colors().iter().flatten());
    let ours_path = dir.join("ours.bin");
    std::fs::write(&ours_path, ours).expect("write voxels");

    let py = python();
    let script = workspace().join("tests/fusion/open3d_check.py");
    let out = Command::new(&py)
        .arg(&script)
        .arg(&dir)
        .arg(&ours_path)
        .env("OMP_NUM_THREADS", "1")
        .output()
        .unwrap_or_else(|e| {
            panic!(
                "cannot run the Open3D peer {} ({e}); run tests/setup.sh or set TWINLOOP_PYTHON",
                py.display()
            )
        });
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "Open3D peer failed (is open3d installed? tests/requirements/fusion.txt):\n{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r: serde_json::Value = serde_json::from_str(stdout.trim()).expect("peer JSON");
    eprintln!("open3d peer: {r}");
    let f = |k: &str| r[k].as_f64().unwrap_or(f64::NAN);
    let voxel = config.voxel_size_m;
    let (theirs, n) = (f("open3d_voxels"), f("our_voxels"));
    assert!(
        (theirs - n).abs() < 0.05 * n,
        "voxel counts differ: Open3D {theirs}, ours {n}"
    );
    // Grids with different origins: nearest centroids lie within about a voxel of each other.
    assert!(f("hausdorff_m") < 1.5 * voxel, "{r}");
    assert!(f("max_to_raw_m") < voxel, "{r}");
    // Same crop: the same depth points (up to points exactly on the box faces).
    assert!(
        (f("raw_points_in_box") - kept).abs() < 1e-3 * kept,
        "kept {kept} points: {r}"
    );
    assert!(
        f("color_diff_median") <= 1.0 && f("color_diff_p90") <= 5.0,
        "{r}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
