//! Rate limiting of repeated log lines; time is an input, so the same inputs give the same
//! lines in a node, a replay or a test.

use std::collections::HashMap;

/// Lets one line per key through every interval, counting what it held back meanwhile.
#[derive(Debug, Clone, Default)]
pub struct LogLimiter {
    interval_ns: i64,
    keys: HashMap<String, (i64, u64)>,
}

impl LogLimiter {
    pub fn new(interval_s: f64) -> Self {
        LogLimiter {
            interval_ns: (interval_s.max(0.0) * 1e9) as i64,
            keys: HashMap::new(),
        }
    }

    /// `Some(suppressed)` when a line for `key` (say, topic + error kind) may be logged at
    /// `now_ns`, with how many were held back since the last one; `None` to stay quiet.
    pub fn allow(&mut self, key: &str, now_ns: i64) -> Option<u64> {
        self.allow_every(key, now_ns, self.interval_ns)
    }

    /// [`LogLimiter::allow`] with this key's own interval.
    pub fn allow_every(&mut self, key: &str, now_ns: i64, interval_ns: i64) -> Option<u64> {
        match self.keys.get_mut(key) {
            Some((last, held)) if now_ns.saturating_sub(*last) < interval_ns => {
                *held += 1;
                None
            }
            Some((last, held)) => {
                *last = now_ns;
                Some(std::mem::take(held))
            }
            None => {
                self.keys.insert(key.to_owned(), (now_ns, 0));
                Some(0)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_line_per_interval_with_count() {
        let mut l = LogLimiter::new(1.0);
        assert_eq!(l.allow("a", 0), Some(0));
        assert_eq!(l.allow("a", 100), None);
        assert_eq!(l.allow("b", 100), Some(0));
        assert_eq!(l.allow("a", 500_000_000), None);
        assert_eq!(l.allow("a", 1_000_000_000), Some(2));
        assert_eq!(l.allow("a", 1_000_000_001), None);
    }
}
