// Writes views as raw 16UC1 / rgb8 files plus a frames.json the Python peers read. Shared by the
// fusion_bench example and the Open3D peer test (included with #[path]).

use std::path::Path;

use twinloop_fusion::synthetic::ViewMessages;
use twinloop_fusion::FusionConfig;

pub fn write_frames(
    dir: &Path,
    views: &[ViewMessages],
    config: &FusionConfig,
) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    let mut cams = Vec::new();
    for (i, v) in views.iter().enumerate() {
        let (d, c) = (
            format!("cam{i}_depth_16uc1.bin"),
            format!("cam{i}_rgb8.bin"),
        );
        std::fs::write(dir.join(&d), &v.depth)?;
        std::fs::write(dir.join(&c), &v.color)?;
        let k = &v.view.intrinsics;
        let m = v.view.base_t_optical.to_homogeneous();
        let rows: Vec<Vec<f64>> = (0..4)
            .map(|r| (0..4).map(|c| m[(r, c)]).collect())
            .collect();
        cams.push(serde_json::json!({
            "width": k.width, "height": k.height, "fx": k.fx, "fy": k.fy, "cx": k.cx, "cy": k.cy,
            "base_T_optical": rows, "depth": d, "color": c, "depth_scale": 1000.0,
        }));
    }
    let meta = serde_json::json!({ "cameras": cams, "config": config });
    std::fs::write(
        dir.join("frames.json"),
        serde_json::to_string_pretty(&meta)?,
    )
}
