//! The few helpers every twinloop crate shares: where the repository's assets are, sample
//! statistics (percentiles, Wilson intervals), and rate limiting of repeated log lines.

pub mod limit;
pub mod stats;

pub use limit::LogLimiter;

/// A node's configuration: a serde struct with defaults, plus semantic checks. The runtime
/// serves it as ROS parameters; every change is deserialized whole and validated first.
pub trait NodeConfig:
    serde::Serialize + serde::de::DeserializeOwned + Default + Clone + Send + Sync + 'static
{
    /// Checks beyond types (ranges, consistency). The message is shown to whoever set it.
    fn validate(&self) -> Result<(), String> {
        Ok(())
    }
}

/// Tools without parameters.
impl NodeConfig for () {}

use std::path::{Path, PathBuf};

/// The repository root, where `assets/`, `policies/` and `tests/` are (known at build time).
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../..")
}

/// `path` as given when it exists (or is absolute), else the same path under the repository
/// root when that exists, else `path` unchanged (so the caller's error names what was asked).
pub fn find_in_repo(path: &Path) -> PathBuf {
    if path.exists() || path.is_absolute() {
        return path.to_path_buf();
    }
    let in_repo = repo_root().join(path);
    if in_repo.exists() {
        in_repo
    } else {
        path.to_path_buf()
    }
}

/// FNV-1a, 64 bit: a cheap digest to tell byte streams apart by (not a cryptographic hash).
#[derive(Clone, Copy, Debug)]
pub struct Fnv(pub u64);

impl Default for Fnv {
    fn default() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }
}

impl Fnv {
    pub fn new() -> Fnv {
        Fnv::default()
    }
    pub fn eat(&mut self, bytes: &[u8]) {
        for b in bytes {
            self.0 ^= u64::from(*b);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
}

/// The first word of a value's `Debug` form (`Stale { age_s: .. }` -> `Stale`): a key that
/// tells kinds of trouble apart for log limiting and tallies, whatever their details.
pub fn kind_of(value: &impl std::fmt::Debug) -> String {
    format!("{value:?}")
        .split([' ', '(', '{'])
        .next()
        .unwrap_or_default()
        .to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug)]
    #[allow(dead_code)]
    enum E {
        Stale { age_s: f64 },
        Missing(String),
        Plain,
    }

    #[test]
    fn kinds_and_paths() {
        assert_eq!(kind_of(&E::Stale { age_s: 1.0 }), "Stale");
        assert_eq!(kind_of(&E::Missing("x".into())), "Missing");
        assert_eq!(kind_of(&E::Plain), "Plain");
        assert!(repo_root().join("assets/panda/panda.urdf").is_file());
        assert!(find_in_repo(Path::new("assets/panda")).is_dir());
        assert_eq!(find_in_repo(Path::new("no/such")), PathBuf::from("no/such"));
        let mut d = Fnv::new();
        d.eat(b"a");
        assert_eq!(d.0, 0xaf63_dc4c_8601_ec8c);
    }
}
