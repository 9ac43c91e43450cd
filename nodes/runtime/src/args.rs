//! The ROS 2 command-line conventions (`--ros-args ... [--]`), which ros2-client does not parse:
//! `-r/--remap [node:]from:=to` (including `__ns` and `__node`), `-p/--param name:=value`,
//! `--params-file FILE`, `--log-level [name:=]LEVEL`. Anything outside `--ros-args` is left for
//! the program's own parser.

use crate::params::{parse_cli_value, ParamValue};
use thiserror::Error;

#[derive(Debug, Error, PartialEq)]
pub enum ArgsError {
    #[error("`{flag}` needs an argument")]
    MissingValue { flag: String },
    #[error("remap `{0}` is not of the form from:=to")]
    BadRemap(String),
    #[error("parameter `{0}` is not of the form name:=value")]
    BadParam(String),
    #[error("unknown log level `{0}` (debug, info, warn, error, fatal)")]
    BadLogLevel(String),
    #[error("unknown ROS argument `{0}`")]
    Unknown(String),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum LogLevel {
    Debug,
    Info,
    Warn,
    Error,
    Fatal,
}

impl std::str::FromStr for LogLevel {
    type Err = ArgsError;
    fn from_str(s: &str) -> Result<Self, ArgsError> {
        Ok(match s.to_ascii_lowercase().as_str() {
            "debug" => LogLevel::Debug,
            "info" => LogLevel::Info,
            "warn" | "warning" => LogLevel::Warn,
            "error" => LogLevel::Error,
            "fatal" => LogLevel::Fatal,
            _ => return Err(ArgsError::BadLogLevel(s.into())),
        })
    }
}

/// One `-r` rule; `node` restricts it to the node with that name (`talker:chatter:=x`).
#[derive(Debug, Clone, PartialEq)]
pub struct Remap {
    pub node: Option<String>,
    pub from: String,
    pub to: String,
}

#[derive(Debug, Clone, Default, PartialEq)]
pub struct RosArgs {
    pub remaps: Vec<Remap>,
    pub params: Vec<(String, ParamValue)>,
    pub params_files: Vec<String>,
    pub log_level: Option<LogLevel>,
}

impl RosArgs {
    /// Splits `argv` (without the program name) into ROS arguments and the rest.
    pub fn parse<I, S>(argv: I) -> Result<(RosArgs, Vec<String>), ArgsError>
    where
        I: IntoIterator<Item = S>,
        S: Into<String>,
    {
        let mut ros = RosArgs::default();
        let mut rest = Vec::new();
        let mut it = argv.into_iter().map(Into::into);
        while let Some(arg) = it.next() {
            if arg != "--ros-args" {
                rest.push(arg);
                continue;
            }
            // Inside a --ros-args section until `--` or the next --ros-args.
            while let Some(flag) = it.next() {
                let mut value = |flag: &str| {
                    it.next()
                        .ok_or(ArgsError::MissingValue { flag: flag.into() })
                };
                match flag.as_str() {
                    "--" => break,
                    "--ros-args" => continue,
                    "-r" | "--remap" => ros.remaps.push(parse_remap(&value(&flag)?)?),
                    "-p" | "--param" => {
                        let v = value(&flag)?;
                        let (name, raw) = v
                            .split_once(":=")
                            .ok_or_else(|| ArgsError::BadParam(v.clone()))?;
                        if name.is_empty() {
                            return Err(ArgsError::BadParam(v.clone()));
                        }
                        ros.params.push((name.to_string(), parse_cli_value(raw)));
                    }
                    "--params-file" => ros.params_files.push(value(&flag)?),
                    "--log-level" => {
                        let v = value(&flag)?;
                        // `name:=level` sets one logger; we have one per node, so take the level.
                        let level = v.rsplit_once(":=").map_or(v.as_str(), |(_, l)| l);
                        ros.log_level = Some(level.parse()?);
                    }
                    "-e" | "--enclave" | "--log-config-file" => {
                        value(&flag)?;
                    }
                    "--enable-rosout-logs"
                    | "--disable-rosout-logs"
                    | "--enable-stdout-logs"
                    | "--disable-stdout-logs"
                    | "--enable-external-lib-logs"
                    | "--disable-external-lib-logs" => {}
                    other => return Err(ArgsError::Unknown(other.into())),
                }
            }
        }
        Ok((ros, rest))
    }

    /// `__node:=` for this node (node-scoped rules first, as rcl does).
    pub fn node_name_override(&self, node: &str) -> Option<&str> {
        self.special("__node", node)
    }

    pub fn namespace_override(&self, node: &str) -> Option<&str> {
        self.special("__ns", node)
    }

    fn special(&self, key: &str, node: &str) -> Option<&str> {
        let applies = |r: &&Remap| r.from == key && r.node.as_deref().is_none_or(|n| n == node);
        self.remaps.iter().find(applies).map(|r| r.to.as_str())
    }

    /// Topic/service remap rules that apply to `node` (excluding `__node`/`__ns`).
    pub fn name_remaps<'a>(&'a self, node: &'a str) -> impl Iterator<Item = &'a Remap> + 'a {
        self.remaps.iter().filter(move |r| {
            !r.from.starts_with("__") && r.node.as_deref().is_none_or(|n| n == node)
        })
    }
}

fn parse_remap(s: &str) -> Result<Remap, ArgsError> {
    let (lhs, to) = s
        .split_once(":=")
        .ok_or_else(|| ArgsError::BadRemap(s.into()))?;
    // `node:from` — but not `~/x` or a bare `from`; node names hold no `/`.
    let (node, from) = match lhs.split_once(':') {
        Some((n, f)) if !n.contains('/') && !n.is_empty() => (Some(n.to_string()), f),
        _ => (None, lhs),
    };
    if from.is_empty() || to.is_empty() {
        return Err(ArgsError::BadRemap(s.into()));
    }
    Ok(Remap {
        node,
        from: from.into(),
        to: to.into(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_ros_args_and_keeps_the_rest() {
        let argv = [
            "--rate",
            "30",
            "--ros-args",
            "-r",
            "__ns:=/robot",
            "-r",
            "__node:=ctl",
            "-r",
            "chatter:=/talk",
            "-r",
            "other:a:=b",
            "-p",
            "rate_hz:=250.0",
            "-p",
            "names:=[a, b]",
            "--params-file",
            "p.yaml",
            "--log-level",
            "debug",
            "--",
            "extra",
        ];
        let (ros, rest) = RosArgs::parse(argv).unwrap();
        assert_eq!(rest, ["--rate", "30", "extra"]);
        assert_eq!(ros.namespace_override("x"), Some("/robot"));
        assert_eq!(ros.node_name_override("x"), Some("ctl"));
        let remaps: Vec<_> = ros.name_remaps("x").collect();
        assert_eq!(remaps.len(), 1);
        assert_eq!(remaps[0].to, "/talk");
        assert_eq!(ros.name_remaps("other").count(), 2);
        assert_eq!(ros.params[0], ("rate_hz".into(), ParamValue::Double(250.0)));
        assert_eq!(
            ros.params[1].1,
            ParamValue::StringArray(vec!["a".into(), "b".into()])
        );
        assert_eq!(ros.params_files, ["p.yaml"]);
        assert_eq!(ros.log_level, Some(LogLevel::Debug));
    }

    #[test]
    fn rejects_malformed() {
        assert_eq!(
            RosArgs::parse(["--ros-args", "-r"]).unwrap_err(),
            ArgsError::MissingValue { flag: "-r".into() }
        );
        assert_eq!(
            RosArgs::parse(["--ros-args", "-r", "nope"]).unwrap_err(),
            ArgsError::BadRemap("nope".into())
        );
        assert_eq!(
            RosArgs::parse(["--ros-args", "-p", "x=1"]).unwrap_err(),
            ArgsError::BadParam("x=1".into())
        );
        assert!(matches!(
            RosArgs::parse(["--ros-args", "--log-level", "loud"]),
            Err(ArgsError::BadLogLevel(_))
        ));
        assert!(matches!(
            RosArgs::parse(["--ros-args", "--frobnicate"]),
            Err(ArgsError::Unknown(_))
        ));
    }
}
