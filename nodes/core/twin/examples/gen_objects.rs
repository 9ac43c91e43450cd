//! Regenerate the committed GAPart object set:
//! `cargo run -p twinloop-twin --example gen_objects -- [SEED] [COUNT_PER_SPLIT] [OUT_DIR]`
use twinloop_twin::objects::{default_assets_dir, write_dataset, ASSET_SEED, OBJECTS_PER_SPLIT};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let seed = args
        .first()
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(ASSET_SEED);
    let count = args
        .get(1)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(OBJECTS_PER_SPLIT);
    let out = args
        .get(2)
        .map(std::path::PathBuf::from)
        .unwrap_or_else(default_assets_dir);
    let written = write_dataset(&out, seed, count)?;
    println!("wrote {} objects under {}", written.len(), out.display());
    Ok(())
}
