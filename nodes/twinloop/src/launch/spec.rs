//! Launch descriptions: twinloop's `nodes:` layout with `${arg}` substitution (launch_ros YAML
//! is translated to it by `ros_yaml`), validation, and the command line each node gets (the
//! same `--ros-args` a user would type).

use serde::Deserialize;
use serde_yaml::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

#[derive(Debug)]
pub enum LaunchError {
    Read {
        path: String,
        reason: String,
    },
    Format {
        path: String,
        reason: String,
    },
    Node {
        path: String,
        node: String,
        reason: String,
    },
    Arg {
        given: String,
        reason: String,
    },
}

impl std::fmt::Display for LaunchError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LaunchError::Read { path, reason } => {
                write!(f, "cannot read launch file {path}: {reason}")
            }
            LaunchError::Format { path, reason } => write!(f, "launch file {path}: {reason}"),
            LaunchError::Node { path, node, reason } => {
                write!(f, "launch file {path}: node `{node}`: {reason}")
            }
            LaunchError::Arg { given, reason } => {
                write!(f, "launch argument `{given}`: {reason}")
            }
        }
    }
}

impl std::error::Error for LaunchError {}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Restart {
    #[default]
    Never,
    OnFailure,
    Always,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ProcessMode {
    /// One child process per node.
    #[default]
    Separate,
    /// twinloop nodes as threads of the launching process (foreign programs and nodes with
    /// their own `env` still run as child processes).
    Single,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    #[serde(default)]
    description: String,
    nodes: Vec<RawNode>,
    #[serde(default)]
    args: BTreeMap<String, Value>,
    #[serde(default)]
    process: ProcessMode,
    /// After SIGINT, how long nodes get before SIGTERM (and as long again before SIGKILL).
    #[serde(default)]
    shutdown_grace_s: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawNode {
    name: String,
    command: Option<String>,
    exec: Option<Vec<String>>,
    #[serde(default)]
    arguments: Vec<String>,
    namespace: Option<String>,
    #[serde(default)]
    parameters: BTreeMap<String, Value>,
    params_file: Option<String>,
    #[serde(default)]
    remap: BTreeMap<String, String>,
    #[serde(default)]
    env: BTreeMap<String, String>,
    #[serde(default)]
    restart: Restart,
    #[serde(default)]
    required: bool,
    /// `exec` programs get `--ros-args ...` unless this is false.
    #[serde(default = "yes")]
    ros_args: bool,
    /// `false` (or an argument that substitutes to false) leaves the node out.
    #[serde(default = "enabled_default")]
    enabled: Value,
}

fn yes() -> bool {
    true
}

fn enabled_default() -> Value {
    Value::Bool(true)
}

/// What to run for one node.
#[derive(Clone, Debug, PartialEq)]
pub enum Program {
    /// A `twinloop` subcommand (its words, e.g. `["bag", "record"]`).
    Twinloop(Vec<String>),
    /// A foreign program and its leading arguments.
    Exec(Vec<String>),
}

#[derive(Clone, Debug, PartialEq)]
pub struct NodeSpec {
    pub name: String,
    pub program: Program,
    /// Everything after the program: subcommand flags, then `--ros-args ...`.
    pub args: Vec<String>,
    pub env: BTreeMap<String, String>,
    pub restart: Restart,
    pub required: bool,
}

impl NodeSpec {
    /// `twinloop bag record` or `ros2 bag record`: stopped after the rest, so the bag holds
    /// everything they sent.
    pub fn is_recorder(&self) -> bool {
        let words = match &self.program {
            Program::Twinloop(w) | Program::Exec(w) => w,
        };
        words
            .iter()
            .chain(&self.args)
            .collect::<Vec<_>>()
            .windows(2)
            .any(|w| w[0] == "bag" && w[1] == "record")
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct LaunchSpec {
    pub path: PathBuf,
    pub description: String,
    pub nodes: Vec<NodeSpec>,
    pub process: ProcessMode,
    pub shutdown_grace_s: f64,
    /// The launch arguments after overrides.
    pub args: BTreeMap<String, String>,
}

pub const DEFAULT_GRACE_S: f64 = 5.0;

/// Splits `name:=value` launch arguments.
pub fn parse_overrides(given: &[String]) -> Result<BTreeMap<String, String>, LaunchError> {
    let mut out = BTreeMap::new();
    for g in given {
        let Some((k, v)) = g.split_once(":=") else {
            return Err(LaunchError::Arg {
                given: g.clone(),
                reason: "expected NAME:=VALUE".into(),
            });
        };
        if !is_ros_identifier(k) {
            return Err(LaunchError::Arg {
                given: g.clone(),
                reason: "the name must be letters, digits and `_`".into(),
            });
        }
        out.insert(k.to_string(), v.to_string());
    }
    Ok(out)
}

/// The argument names a launch file declares.
pub fn declared_args(path: &Path) -> Result<std::collections::BTreeSet<String>, LaunchError> {
    #[derive(Deserialize)]
    struct ArgsOnly {
        #[serde(default)]
        args: BTreeMap<String, Value>,
    }
    let text = std::fs::read_to_string(path).map_err(|e| LaunchError::Read {
        path: path.display().to_string(),
        reason: e.to_string(),
    })?;
    let format = |e: serde_yaml::Error| LaunchError::Format {
        path: path.display().to_string(),
        reason: e.to_string(),
    };
    let doc: Value = serde_yaml::from_str(&text).map_err(format)?;
    if super::ros_yaml::is_ros_launch(&doc) {
        return Ok(super::ros_yaml::declared_args(&doc).into_iter().collect());
    }
    let a: ArgsOnly = serde_yaml::from_str(&text).map_err(format)?;
    Ok(a.args.into_keys().collect())
}

pub fn load(path: &Path, overrides: &BTreeMap<String, String>) -> Result<LaunchSpec, LaunchError> {
    let text = std::fs::read_to_string(path).map_err(|e| LaunchError::Read {
        path: path.display().to_string(),
        reason: e.to_string(),
    })?;
    parse(&text, path, overrides)
}

/// Parses a launch description; `path` names it in errors and anchors relative `params_file`s.
pub fn parse(
    text: &str,
    path: &Path,
    overrides: &BTreeMap<String, String>,
) -> Result<LaunchSpec, LaunchError> {
    let shown = path.display().to_string();
    let format = |reason: String| LaunchError::Format {
        path: shown.clone(),
        reason,
    };
    let doc: Value = serde_yaml::from_str(text).map_err(|e| format(e.to_string()))?;
    let no_overrides = BTreeMap::new();
    let (raw, overrides): (RawFile, _) = match super::ros_yaml::is_ros_launch(&doc) {
        // launch_ros's YAML: its own frontend resolves args, conditions, includes and groups.
        true => {
            let t = super::ros_yaml::translate(&doc, path, overrides).map_err(&format)?;
            let raw = serde_yaml::from_value(t).map_err(|e| format(e.to_string()))?;
            (raw, &no_overrides)
        }
        false => (
            serde_yaml::from_str(text).map_err(|e| format(e.to_string()))?,
            overrides,
        ),
    };
    let base_dir = path
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."));

    let mut args = BTreeMap::new();
    for (k, v) in &raw.args {
        if !is_ros_identifier(k) {
            return Err(format(format!(
                "argument name `{k}` must be letters, digits and `_`"
            )));
        }
        let v = match v {
            Value::Null => None,
            Value::String(s) => Some(s.clone()),
            Value::Bool(_) | Value::Number(_) => Some(scalar_text(v)),
            _ => {
                return Err(format(format!(
                    "argument `{k}` needs a scalar default (string, number, bool or null)"
                )))
            }
        };
        args.insert(k.clone(), v);
    }
    for (k, v) in overrides {
        if !args.contains_key(k) {
            let known: Vec<&str> = args.keys().map(String::as_str).collect();
            return Err(LaunchError::Arg {
                given: format!("{k}:={v}"),
                reason: format!(
                    "{shown} declares no such argument (it has: {})",
                    if known.is_empty() {
                        "none".into()
                    } else {
                        known.join(", ")
                    }
                ),
            });
        }
        args.insert(k.clone(), Some(v.clone()));
    }
    let mut resolved = BTreeMap::new();
    for (k, v) in args {
        match v {
            Some(v) => {
                resolved.insert(k, v);
            }
            None => {
                return Err(LaunchError::Arg {
                    given: k.clone(),
                    reason: format!("{shown} requires it: pass `{k}:=VALUE`"),
                })
            }
        }
    }
    resolved
        .entry("launch_dir".to_string())
        .or_insert_with(|| base_dir.display().to_string());

    let grace = raw.shutdown_grace_s.unwrap_or(DEFAULT_GRACE_S);
    if !(grace.is_finite() && (0.0..=600.0).contains(&grace)) {
        return Err(format(format!(
            "shutdown_grace_s must be in [0, 600] s, got {grace}"
        )));
    }
    if raw.nodes.is_empty() {
        return Err(format("`nodes` is empty: nothing to launch".into()));
    }

    let mut nodes = Vec::new();
    let mut seen = std::collections::BTreeSet::new();
    for (i, n) in raw.nodes.into_iter().enumerate() {
        let label = if n.name.is_empty() {
            format!("#{}", i + 1)
        } else {
            n.name.clone()
        };
        let node_err = |reason: String| LaunchError::Node {
            path: shown.clone(),
            node: label.clone(),
            reason,
        };
        let sub = |s: &str| substitute(s, &resolved).map_err(&node_err);
        let enabled = match &n.enabled {
            Value::Bool(b) => *b,
            Value::String(s) => match sub(s)?.trim() {
                "true" | "1" | "yes" => true,
                "false" | "0" | "no" | "" => false,
                other => {
                    return Err(node_err(format!(
                        "enabled must be true or false, got `{other}`"
                    )))
                }
            },
            other => {
                return Err(node_err(format!(
                    "enabled must be true or false, got {other:?}"
                )))
            }
        };
        let name = sub(&n.name)?;
        if !is_ros_identifier(&name) {
            return Err(node_err(
                "name must be a ROS name: letters, digits and `_`, not starting with a digit"
                    .into(),
            ));
        }
        if !enabled {
            continue;
        }
        if !seen.insert(name.clone()) {
            return Err(node_err("two nodes have this name".into()));
        }
        let program = match (&n.command, &n.exec) {
            (Some(c), None) => {
                let words: Vec<String> = sub(c)?.split_whitespace().map(String::from).collect();
                if words.is_empty() {
                    return Err(node_err("`command` is empty".into()));
                }
                Program::Twinloop(words)
            }
            (None, Some(e)) => {
                let words = e.iter().map(|w| sub(w)).collect::<Result<Vec<_>, _>>()?;
                if words.first().is_none_or(|p| p.is_empty()) {
                    return Err(node_err("`exec` needs a program".into()));
                }
                Program::Exec(words)
            }
            (Some(_), Some(_)) => {
                return Err(node_err(
                    "give either `command` (a twinloop subcommand) or `exec`, not both".into(),
                ))
            }
            (None, None) => {
                return Err(node_err(
                    "needs `command` (a twinloop subcommand) or `exec: [program, args...]`".into(),
                ))
            }
        };
        let mut argv = n
            .arguments
            .iter()
            .map(|a| sub(a))
            .collect::<Result<Vec<_>, _>>()?;
        let mut ros = vec!["-r".to_string(), format!("__node:={name}")];
        if let Some(ns) = &n.namespace {
            let ns = sub(ns)?;
            if !ns.starts_with('/') {
                return Err(node_err(format!(
                    "namespace `{ns}` must be absolute (start with `/`)"
                )));
            }
            ros.extend(["-r".to_string(), format!("__ns:={ns}")]);
        }
        if let Some(f) = &n.params_file {
            let f = PathBuf::from(sub(f)?);
            let f = if f.is_absolute() { f } else { base_dir.join(f) };
            if !f.is_file() {
                return Err(node_err(format!(
                    "params_file {} does not exist",
                    f.display()
                )));
            }
            ros.extend(["--params-file".to_string(), f.display().to_string()]);
        }
        let mut flat = Vec::new();
        for (k, v) in &n.parameters {
            flatten_param(k, v, &mut flat).map_err(&node_err)?;
        }
        for (k, v) in flat {
            let v = match v {
                // Only a substituted string takes YAML's type: a quoted "true" stays a string.
                Value::String(s) if s.contains("${") => reparse_scalar(&sub(&s)?),
                Value::String(s) => Value::String(sub(&s)?),
                other => other,
            };
            let text = param_text(&v).map_err(|e| node_err(format!("parameter `{k}`: {e}")))?;
            ros.extend(["-p".to_string(), format!("{k}:={text}")]);
        }
        for (from, to) in &n.remap {
            let (from, to) = (sub(from)?, sub(to)?);
            if from.is_empty() || to.is_empty() || from.contains(":=") || to.contains(":=") {
                return Err(node_err(format!("bad remap `{from}` -> `{to}`")));
            }
            ros.extend(["-r".to_string(), format!("{from}:={to}")]);
        }
        if matches!(program, Program::Twinloop(_)) || n.ros_args {
            argv.push("--ros-args".to_string());
            argv.extend(ros);
        } else if !n.parameters.is_empty() || !n.remap.is_empty() || n.namespace.is_some() {
            return Err(node_err(
                "parameters, remap and namespace need ros_args (it is false)".into(),
            ));
        }
        let mut env = BTreeMap::new();
        for (k, v) in &n.env {
            if k.is_empty() || k.contains('=') || k.contains('\0') {
                return Err(node_err(format!("bad environment variable name `{k}`")));
            }
            env.insert(k.clone(), sub(v)?);
        }
        nodes.push(NodeSpec {
            name,
            program,
            args: argv,
            env,
            restart: n.restart,
            required: n.required,
        });
    }
    if nodes.is_empty() {
        return Err(format("every node is disabled: nothing to launch".into()));
    }
    Ok(LaunchSpec {
        path: path.to_path_buf(),
        description: raw.description,
        nodes,
        process: raw.process,
        shutdown_grace_s: grace,
        args: resolved,
    })
}

fn is_ros_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// Replaces `${name}` with the argument's value; `$$` is a literal `$`.
pub fn substitute(s: &str, args: &BTreeMap<String, String>) -> Result<String, String> {
    let mut out = String::with_capacity(s.len());
    let mut rest = s;
    while let Some(i) = rest.find('$') {
        out.push_str(&rest[..i]);
        let after = &rest[i + 1..];
        if let Some(tail) = after.strip_prefix('$') {
            out.push('$');
            rest = tail;
        } else if let Some(body) = after.strip_prefix('{') {
            let Some(end) = body.find('}') else {
                return Err(format!("unclosed `${{` in `{s}`"));
            };
            let name = &body[..end];
            match args.get(name) {
                Some(v) => out.push_str(v),
                None => {
                    let known: Vec<&str> = args.keys().map(String::as_str).collect();
                    return Err(format!(
                        "`${{{name}}}` is not a launch argument (declared: {})",
                        known.join(", ")
                    ));
                }
            }
            rest = &body[end + 1..];
        } else {
            out.push('$');
            rest = after;
        }
    }
    out.push_str(rest);
    Ok(out)
}

/// A string parameter that came from substitution takes YAML's type (`${hz}` -> 15), as a
/// `-p` value would.
fn reparse_scalar(s: &str) -> Value {
    match serde_yaml::from_str::<Value>(s) {
        Ok(v @ (Value::Bool(_) | Value::Number(_) | Value::String(_))) => v,
        _ => Value::String(s.to_string()),
    }
}

/// Nested mappings become dotted parameter names (`world: {joint_prefix: x}` ->
/// `world.joint_prefix`), the runtime's naming of nested config structs.
fn flatten_param(prefix: &str, v: &Value, out: &mut Vec<(String, Value)>) -> Result<(), String> {
    if prefix.is_empty() || prefix.split('.').any(|p| !is_ros_identifier(p)) {
        return Err(format!(
            "parameter name `{prefix}` must be letters, digits and `_` (dots between levels)"
        ));
    }
    match v {
        Value::Mapping(m) => {
            for (k, v) in m {
                let Some(k) = k.as_str() else {
                    return Err(format!("parameter `{prefix}` has a non-string key"));
                };
                flatten_param(&format!("{prefix}.{k}"), v, out)?;
            }
            Ok(())
        }
        other => {
            out.push((prefix.to_string(), other.clone()));
            Ok(())
        }
    }
}

fn scalar_text(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        Value::Bool(b) => b.to_string(),
        Value::Number(n) => n.to_string(),
        _ => String::new(),
    }
}

/// The `-p name:=VALUE` text that the runtime parses back into the same YAML value.
fn param_text(v: &Value) -> Result<String, String> {
    match v {
        Value::Sequence(items) => {
            let parts = items
                .iter()
                .map(|i| match i {
                    Value::Sequence(_) | Value::Mapping(_) => {
                        Err("lists of lists or mappings are not ROS parameters".to_string())
                    }
                    other => param_text(other),
                })
                .collect::<Result<Vec<_>, _>>()?;
            Ok(format!("[{}]", parts.join(", ")))
        }
        Value::Null => Err("null is not a ROS parameter value".into()),
        Value::Tagged(_) => Err("tagged YAML values are not ROS parameters".into()),
        Value::Mapping(_) => Err("nested mapping left after flattening".into()),
        // serde_yaml quotes strings that would read back as another type ("true", "1").
        other => serde_yaml::to_string(other)
            .map(|s| s.trim_end().to_string())
            .map_err(|e| e.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use twinloop_runtime::params::parse_cli_value;
    use twinloop_runtime::params::ParamValue;

    fn parse_str(text: &str, over: &[&str]) -> Result<LaunchSpec, LaunchError> {
        let over: Vec<String> = over.iter().map(|s| s.to_string()).collect();
        parse(
            text,
            Path::new("/tmp/x/test.yaml"),
            &parse_overrides(&over)?,
        )
    }

    const SIM: &str = r#"
description: "test"
args: {policy: policies/expert, hz: 15, record: true}
nodes:
  - name: twin
    command: twin
    namespace: /sim
    parameters: {camera_hz: "${hz}", split: heldout_inter, flag: "true", world: {joint_prefix: fr3_}, v: [1, 2.5]}
    remap: {/a: /b}
    restart: on-failure
    required: true
  - name: policy
    command: policy
    parameters: {policy: "${policy}"}
  - name: rec
    command: bag record
    arguments: [-o, "bags/x.mcap", /tf]
    enabled: "${record}"
  - name: peer
    exec: [python3, peer.py]
    env: {FOO: "${hz}"}
    restart: always
"#;

    #[test]
    fn builds_ros_args_from_the_description() {
        let s = parse_str(SIM, &[]).unwrap();
        assert_eq!(s.nodes.len(), 4);
        let twin = &s.nodes[0];
        assert_eq!(twin.program, Program::Twinloop(vec!["twin".into()]));
        assert_eq!(twin.restart, Restart::OnFailure);
        assert!(twin.required);
        let a = twin.args.join(" ");
        assert!(
            a.starts_with("--ros-args -r __node:=twin -r __ns:=/sim"),
            "{a}"
        );
        assert!(a.contains("-p camera_hz:=15"), "{a}");
        assert!(a.contains("-p world.joint_prefix:=fr3_"), "{a}");
        assert!(a.contains("-r /a:=/b"), "{a}");
        let rec = &s.nodes[2];
        assert_eq!(
            rec.program,
            Program::Twinloop(vec!["bag".into(), "record".into()])
        );
        assert_eq!(&rec.args[..3], &["-o", "bags/x.mcap", "/tf"]);
        assert_eq!(s.nodes[3].env.get("FOO").map(String::as_str), Some("15"));
        assert_eq!(s.nodes[3].restart, Restart::Always);
    }

    #[test]
    fn parameter_values_keep_their_yaml_type_through_the_command_line() {
        let s = parse_str(SIM, &[]).unwrap();
        let args = &s.nodes[0].args;
        let value = |name: &str| {
            args.iter()
                .find_map(|a| a.strip_prefix(&format!("{name}:=")))
                .map(parse_cli_value)
        };
        assert_eq!(value("camera_hz"), Some(ParamValue::Integer(15)));
        assert_eq!(value("flag"), Some(ParamValue::String("true".into())));
        assert_eq!(
            value("split"),
            Some(ParamValue::String("heldout_inter".into()))
        );
        assert_eq!(value("v"), Some(ParamValue::DoubleArray(vec![1.0, 2.5])));
    }

    #[test]
    fn overrides_replace_defaults_and_can_disable_nodes() {
        let s = parse_str(SIM, &["policy:=policies/student", "record:=false"]).unwrap();
        assert_eq!(s.nodes.len(), 3);
        assert!(s.nodes[1]
            .args
            .contains(&"policy:=policies/student".to_string()));
        assert_eq!(s.args["policy"], "policies/student");
    }

    #[test]
    fn bad_files_say_what_is_wrong() {
        let err = |text: &str, over: &[&str]| parse_str(text, over).unwrap_err().to_string();
        let e = err("nodes: [{name: a, command: twin, restrt: always}]", &[]);
        assert!(e.contains("unknown field `restrt`"), "{e}");
        let e = err("nodes: [{name: a, command: twin, restart: sometimes}]", &[]);
        assert!(e.contains("unknown variant `sometimes`"), "{e}");
        let e = err("nodes: [{name: a}]", &[]);
        assert!(
            e.contains("node `a`") && e.contains("needs `command`"),
            "{e}"
        );
        let e = err("nodes: [{name: a, command: twin, exec: [x]}]", &[]);
        assert!(e.contains("not both"), "{e}");
        let e = err(
            "nodes: [{name: a, command: twin}, {name: a, command: fusion}]",
            &[],
        );
        assert!(e.contains("two nodes have this name"), "{e}");
        let e = err("nodes: [{name: 1a, command: twin}]", &[]);
        assert!(e.contains("ROS name"), "{e}");
        let e = err("nodes: [{name: a, command: twin, namespace: rel}]", &[]);
        assert!(e.contains("must be absolute"), "{e}");
        let e = err("nodes: [{name: a, command: \"${nope}\"}]", &[]);
        assert!(e.contains("`${nope}` is not a launch argument"), "{e}");
        let e = err("nodes: [{name: a, command: twin}]", &["x:=1"]);
        assert!(e.contains("declares no such argument"), "{e}");
        let e = err("args: {p: null}\nnodes: [{name: a, command: twin}]", &[]);
        assert!(e.contains("requires it: pass `p:=VALUE`"), "{e}");
        let e = err("nodes: []", &[]);
        assert!(e.contains("nothing to launch"), "{e}");
        let e = err(
            "nodes: [{name: a, command: twin, params_file: missing.yaml}]",
            &[],
        );
        assert!(e.contains("/tmp/x/missing.yaml does not exist"), "{e}");
        let e = err(
            "nodes: [{name: a, command: twin, parameters: {x: null}}]",
            &[],
        );
        assert!(e.contains("parameter `x`"), "{e}");
        let e = err("nodes: [{name: a, command: twin, enabled: maybe}]", &[]);
        assert!(e.contains("enabled must be true or false"), "{e}");
        let e = err("nodes: {name: a}", &[]);
        assert!(e.contains("launch file /tmp/x/test.yaml"), "{e}");
        let e = err(": : :", &[]);
        assert!(e.contains("launch file"), "{e}");
        assert!(parse_overrides(&["novalue".into()]).is_err());
    }

    #[test]
    fn substitution_rules() {
        let args: BTreeMap<String, String> = [("a".to_string(), "1".to_string())].into();
        assert_eq!(substitute("x${a}y$${a}$", &args).unwrap(), "x1y${a}$");
        assert!(substitute("${a", &args).is_err());
    }

    /// The closed-loop recording holds what the registry says it needs, cameras included, so
    /// a demo bag replays (`twinloop replay`) and opens in Foxglove.
    #[test]
    fn sim_launch_records_the_registrys_loop_topics() {
        let path = twinloop_common::repo_root().join("assets/launch/sim.yaml");
        let spec = load(&path, &BTreeMap::new()).unwrap();
        let rec = spec
            .nodes
            .iter()
            .find(|n| n.is_recorder())
            .expect("sim.yaml has a recorder");
        assert_eq!(spec.nodes.iter().filter(|n| n.is_recorder()).count(), 1);
        let listed: Vec<&str> = rec
            .args
            .iter()
            .skip_while(|a| !a.starts_with('/'))
            .take_while(|a| a.starts_with('/'))
            .map(String::as_str)
            .collect();
        let want = twinloop_graph::interfaces::loop_recording();
        assert_eq!(listed, want.iter().map(String::as_str).collect::<Vec<_>>());
        let regex = rec
            .args
            .iter()
            .skip_while(|a| *a != "-e")
            .nth(1)
            .expect("a camera regex");
        let re = regex::Regex::new(regex).unwrap();
        for t in twinloop_graph::interfaces::camera_topics() {
            assert!(re.is_match(&t.name), "{} not recorded by {regex}", t.name);
        }
    }

    #[test]
    fn shipped_launch_files_are_launch_ros_yaml_and_load() {
        let dir = twinloop_common::repo_root().join("assets/launch");
        for (file, over) in [
            ("sim.yaml", vec![]),
            ("twin.yaml", vec![]),
            ("replay.yaml", vec!["bag:=b.mcap"]),
        ] {
            let path = dir.join(file);
            let text = std::fs::read_to_string(&path).unwrap();
            let doc: Value = serde_yaml::from_str(&text).unwrap();
            assert!(super::super::ros_yaml::is_ros_launch(&doc), "{file}");
            let over: Vec<String> = over.iter().map(|s| s.to_string()).collect();
            let spec = load(&path, &parse_overrides(&over).unwrap()).unwrap();
            assert!(spec.nodes.len() >= 4, "{file}: {:?}", spec.nodes);
            assert!(declared_args(&path).unwrap().len() >= 4, "{file}");
        }
        // A launch argument reaches a node's parameter with its YAML type, and a condition.
        let twin = load(
            &dir.join("twin.yaml"),
            &parse_overrides(&["grasp_force_n:=40".into(), "with_policy:=false".into()]).unwrap(),
        )
        .unwrap();
        assert!(twin.nodes.iter().all(|n| n.name != "policy"));
        let controller = twin.nodes.iter().find(|n| n.name == "controller").unwrap();
        assert!(
            controller
                .args
                .contains(&"cell.grasp_force_n:=40".to_string()),
            "{:?}",
            controller.args
        );
        assert!(controller.required && controller.restart == Restart::Never);
    }
}
