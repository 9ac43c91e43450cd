//! Log records from the libraries under the node (RustDDS, ros2-client) on stderr, filtered by
//! `RUST_LOG` (`warn`, `rustdds=debug`, `rustdds::discovery=trace,warn`, ...). Off when unset:
//! those libraries are chatty and a node's own lines go through [`crate::Logger`].

use log::{Level, LevelFilter, Log, Metadata, Record};
use std::sync::OnceLock;

struct EnvFilter {
    /// (target prefix, level); the longest matching prefix wins; "" is the default.
    rules: Vec<(String, LevelFilter)>,
}

fn parse_level(s: &str) -> Option<LevelFilter> {
    s.trim().parse().ok()
}

impl EnvFilter {
    fn parse(spec: &str) -> Self {
        let mut rules = vec![];
        for part in spec.split(',').map(str::trim).filter(|p| !p.is_empty()) {
            match part.split_once('=') {
                Some((target, level)) => {
                    if let Some(l) = parse_level(level) {
                        rules.push((target.trim().to_string(), l));
                    }
                }
                None => match parse_level(part) {
                    Some(l) => rules.push((String::new(), l)),
                    None => rules.push((part.to_string(), LevelFilter::Trace)),
                },
            }
        }
        rules.sort_by_key(|(t, _)| std::cmp::Reverse(t.len()));
        EnvFilter { rules }
    }

    fn level_for(&self, target: &str) -> LevelFilter {
        self.rules
            .iter()
            .find(|(t, _)| target.starts_with(t.as_str()))
            .map(|(_, l)| *l)
            .unwrap_or(LevelFilter::Off)
    }

    fn max(&self) -> LevelFilter {
        self.rules
            .iter()
            .map(|(_, l)| *l)
            .max()
            .unwrap_or(LevelFilter::Off)
    }
}

impl Log for EnvFilter {
    fn enabled(&self, m: &Metadata) -> bool {
        m.level() <= self.level_for(m.target())
    }

    fn log(&self, r: &Record) {
        if self.enabled(r.metadata()) {
            let t = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .unwrap_or_default();
            let level = match r.level() {
                Level::Error => "ERROR",
                Level::Warn => "WARN",
                Level::Info => "INFO",
                Level::Debug => "DEBUG",
                Level::Trace => "TRACE",
            };
            eprintln!(
                "[{level}] [{}.{:09}] [{}]: {}",
                t.as_secs(),
                t.subsec_nanos(),
                r.target(),
                r.args()
            );
        }
    }

    fn flush(&self) {}
}

/// Installs the filter once per process if `RUST_LOG` is set.
pub fn init_from_env() {
    static DONE: OnceLock<()> = OnceLock::new();
    DONE.get_or_init(|| {
        let Ok(spec) = std::env::var("RUST_LOG") else {
            return;
        };
        let filter = EnvFilter::parse(&spec);
        let max = filter.max();
        if log::set_boxed_logger(Box::new(filter)).is_ok() {
            log::set_max_level(max);
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn longest_prefix_wins() {
        let f = EnvFilter::parse("warn, rustdds=debug, rustdds::discovery=trace");
        assert_eq!(f.level_for("rustdds::discovery::sedp"), LevelFilter::Trace);
        assert_eq!(f.level_for("rustdds::rtps"), LevelFilter::Debug);
        assert_eq!(f.level_for("ros2_client"), LevelFilter::Warn);
        assert_eq!(f.max(), LevelFilter::Trace);
        assert_eq!(EnvFilter::parse("").level_for("x"), LevelFilter::Off);
        assert_eq!(
            EnvFilter::parse("rustdds").level_for("rustdds::a"),
            LevelFilter::Trace
        );
    }
}
