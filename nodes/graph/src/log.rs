//! Log lines as outputs. A state machine says what happened and under which key (its kind of
//! trouble); the adapter prints them through the node's logger, rate-limited per key, and
//! `twinloop replay` tallies them by key.

/// Severity, as ROS's logging levels.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Level {
    Debug,
    Info,
    Warn,
    Error,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Log {
    pub level: Level,
    /// What kind of line this is ("joint_states", "target_frame"): lines of one key are
    /// rate-limited together, and one kind of trouble cannot silence another.
    pub key: String,
    pub text: String,
    /// Log every occurrence (a state change said once), not rate-limited.
    pub always: bool,
}

impl Log {
    pub fn warn(key: impl Into<String>, text: impl Into<String>) -> Log {
        Log::new(Level::Warn, key, text)
    }
    pub fn error(key: impl Into<String>, text: impl Into<String>) -> Log {
        Log::new(Level::Error, key, text)
    }
    /// An informational line, always shown (state changes).
    pub fn info(text: impl Into<String>) -> Log {
        Log {
            always: true,
            ..Log::new(Level::Info, "info", text)
        }
    }
    pub fn new(level: Level, key: impl Into<String>, text: impl Into<String>) -> Log {
        Log {
            level,
            key: key.into(),
            text: text.into(),
            always: false,
        }
    }
}
