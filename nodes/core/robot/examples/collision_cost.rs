//! The cost of collision meshes: one `CollisionModel::check` at READY (collision-free, so every
//! checked pair is tested) on the repository's primitive Panda and on a Panda with mesh
//! collision elements, and how long building each model takes (reading and hulling meshes).
//!
//!   cargo run --release -p twinloop-robot --example collision_cost -- MESH_URDF [PACKAGE_DIR...]
//!
//! e.g. example-robot-data's `panda.urdf` with its `share/` directory as the package directory.

use std::hint::black_box;
use std::path::PathBuf;
use std::time::Instant;
use twinloop_robot::panda::{self, READY};
use twinloop_robot::{CollisionConfig, CollisionModel, UrdfModel};

/// Per-call microseconds of `f`: the minimum and the median over `rounds` rounds of `calls`.
fn per_call_us(rounds: usize, calls: usize, mut f: impl FnMut()) -> (f64, f64) {
    let mut t: Vec<f64> = (0..rounds)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..calls {
                f();
            }
            start.elapsed().as_secs_f64() * 1e6 / calls as f64
        })
        .collect();
    t.sort_by(f64::total_cmp);
    (t[0], t[rounds / 2])
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(mesh_urdf) = args.first() else {
        return Err("usage: collision_cost MESH_URDF [PACKAGE_DIR...]".into());
    };
    let search: Vec<PathBuf> = args[1..].iter().map(PathBuf::from).collect();
    let cfg = CollisionConfig::default();
    for (name, path, search) in [
        ("primitives", panda::urdf_path(), vec![]),
        ("meshes", PathBuf::from(mesh_urdf), search),
    ] {
        let start = Instant::now();
        let model = UrdfModel::from_file(&path, &search).map_err(|e| e.to_string())?;
        let chain = model
            .chain(panda::BASE_LINK, panda::TCP_LINK)
            .map_err(|e| e.to_string())?;
        let m = CollisionModel::new(&model, &chain, &cfg, &READY).map_err(|e| e.to_string())?;
        let build_ms = start.elapsed().as_secs_f64() * 1e3;
        assert_eq!(m.check(&READY), Ok(None), "{name}: READY collides");
        let (min, median) = per_call_us(21, 2000, || {
            black_box(m.check(black_box(&READY)).ok());
        });
        println!(
            "{name:>10}: {} bodies, {} pairs checked; check(READY) {min:.2} us min, {median:.2} us \
             median per call; model built in {build_ms:.1} ms ({})",
            m.body_names().len(),
            m.checked_pairs().len(),
            path.display()
        );
    }
    Ok(())
}
