//! Typed node parameters: a serde config struct is flattened into ROS parameters
//! (`camera.slop_s`), overridden from `--params-file` and `-p`, and kept settable from rclpy's
//! parameter services. Every change is checked by deserializing the whole struct and running
//! its `validate`, so a node never sees an invalid config; rejections carry the reason.

pub use ros2_client::ParameterValue as ParamValue;
use serde_json::{Number, Value as Json};
use std::sync::{
    atomic::{AtomicU64, Ordering},
    Arc, Mutex, RwLock,
};
use thiserror::Error;

#[derive(Debug, Error)]
pub enum ParamError {
    #[error("cannot read params file {path}: {reason}")]
    File { path: String, reason: String },
    #[error("params file {path}: {reason}")]
    FileFormat { path: String, reason: String },
    #[error("node {node} has no parameter `{name}` (it has: {known})")]
    Unknown {
        node: String,
        name: String,
        known: String,
    },
    #[error("parameter `{name}`: {reason}")]
    Invalid { name: String, reason: String },
}

pub use twinloop_common::NodeConfig;

/// Parses a `-p name:=value` value with YAML scalar/list rules, as rcl does.
pub fn parse_cli_value(raw: &str) -> ParamValue {
    match serde_yaml::from_str::<serde_yaml::Value>(raw) {
        Ok(v) => yaml_to_param(&v).unwrap_or_else(|| ParamValue::String(raw.to_string())),
        Err(_) => ParamValue::String(raw.to_string()),
    }
}

fn yaml_to_param(v: &serde_yaml::Value) -> Option<ParamValue> {
    use serde_yaml::Value as Y;
    Some(match v {
        Y::Bool(b) => ParamValue::Boolean(*b),
        Y::Number(n) if n.is_i64() => ParamValue::Integer(n.as_i64()?),
        Y::Number(n) => ParamValue::Double(n.as_f64()?),
        Y::String(s) => ParamValue::String(s.clone()),
        Y::Sequence(items) if items.is_empty() => ParamValue::StringArray(vec![]),
        Y::Sequence(items) => {
            if items.iter().all(|i| i.is_bool()) {
                ParamValue::BooleanArray(items.iter().filter_map(|i| i.as_bool()).collect())
            } else if items.iter().all(|i| i.is_i64()) {
                ParamValue::IntegerArray(items.iter().filter_map(|i| i.as_i64()).collect())
            } else if items.iter().all(|i| i.is_number()) {
                ParamValue::DoubleArray(items.iter().filter_map(|i| i.as_f64()).collect())
            } else if items.iter().all(|i| i.is_string()) {
                ParamValue::StringArray(
                    items
                        .iter()
                        .filter_map(|i| i.as_str().map(String::from))
                        .collect(),
                )
            } else {
                return None;
            }
        }
        _ => return None,
    })
}

fn param_to_json(v: &ParamValue) -> Json {
    let f = |x: f64| Number::from_f64(x).map(Json::Number).unwrap_or(Json::Null);
    match v {
        ParamValue::NotSet => Json::Null,
        ParamValue::Boolean(b) => Json::Bool(*b),
        ParamValue::Integer(i) => Json::Number((*i).into()),
        ParamValue::Double(d) => f(*d),
        ParamValue::String(s) => Json::String(s.clone()),
        ParamValue::ByteArray(b) => {
            Json::Array(b.iter().map(|x| Json::Number((*x).into())).collect())
        }
        ParamValue::BooleanArray(b) => Json::Array(b.iter().map(|x| Json::Bool(*x)).collect()),
        ParamValue::IntegerArray(a) => {
            Json::Array(a.iter().map(|x| Json::Number((*x).into())).collect())
        }
        ParamValue::DoubleArray(a) => Json::Array(a.iter().map(|x| f(*x)).collect()),
        ParamValue::StringArray(a) => {
            Json::Array(a.iter().map(|x| Json::String(x.clone())).collect())
        }
    }
}

fn json_to_param(v: &Json) -> Option<ParamValue> {
    Some(match v {
        Json::Bool(b) => ParamValue::Boolean(*b),
        Json::Number(n) if n.is_f64() => ParamValue::Double(n.as_f64()?),
        Json::Number(n) => ParamValue::Integer(n.as_i64()?),
        Json::String(s) => ParamValue::String(s.clone()),
        Json::Array(items) => {
            if items.iter().all(Json::is_boolean) {
                ParamValue::BooleanArray(items.iter().filter_map(Json::as_bool).collect())
            } else if items.iter().all(|i| i.is_i64() || i.is_u64()) && !items.is_empty() {
                ParamValue::IntegerArray(items.iter().filter_map(Json::as_i64).collect())
            } else if items.iter().all(Json::is_number) && !items.is_empty() {
                ParamValue::DoubleArray(items.iter().filter_map(Json::as_f64).collect())
            } else if items.iter().all(Json::is_string) {
                ParamValue::StringArray(
                    items
                        .iter()
                        .filter_map(|s| s.as_str().map(String::from))
                        .collect(),
                )
            } else {
                return None;
            }
        }
        Json::Null | Json::Object(_) => return None,
    })
}

/// Leaf parameters of a JSON tree, with dotted names.
fn flatten(prefix: &str, v: &Json, out: &mut Vec<(String, ParamValue)>) {
    match v {
        Json::Object(map) => {
            for (k, child) in map {
                let name = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                flatten(&name, child, out);
            }
        }
        leaf => {
            if let Some(p) = json_to_param(leaf) {
                out.push((prefix.to_string(), p));
            }
        }
    }
}

fn set_path(tree: &mut Json, name: &str, value: Json) -> bool {
    let mut node = tree;
    let parts: Vec<&str> = name.split('.').collect();
    for (i, part) in parts.iter().enumerate() {
        let Json::Object(map) = node else {
            return false;
        };
        if i + 1 == parts.len() {
            if !map.contains_key(*part) {
                return false;
            }
            map.insert(part.to_string(), value);
            return true;
        }
        match map.get_mut(*part) {
            Some(child) => node = child,
            None => return false,
        }
    }
    false
}

/// Overrides for one node from a standard ROS 2 params YAML file: sections keyed by node name
/// patterns (`/**`, `/*`, `name`, `/ns/name`), each with `ros__parameters` (nested maps become
/// dotted names). Returns `(name, value, from_wildcard)` in file order.
pub fn params_file_overrides(
    path: &str,
    fq_node: &str,
) -> Result<Vec<(String, ParamValue, bool)>, ParamError> {
    let text = std::fs::read_to_string(path).map_err(|e| ParamError::File {
        path: path.into(),
        reason: e.to_string(),
    })?;
    parse_params_yaml(path, &text, fq_node)
}

pub fn parse_params_yaml(
    path: &str,
    text: &str,
    fq_node: &str,
) -> Result<Vec<(String, ParamValue, bool)>, ParamError> {
    let fmt = |reason: String| ParamError::FileFormat {
        path: path.into(),
        reason,
    };
    let doc: serde_yaml::Value = serde_yaml::from_str(text).map_err(|e| fmt(e.to_string()))?;
    let top = doc
        .as_mapping()
        .ok_or_else(|| fmt("top level is not a map of node names".into()))?;
    let mut out = Vec::new();
    for (key, section) in top {
        let pattern = key
            .as_str()
            .ok_or_else(|| fmt("node keys must be strings".into()))?;
        let pattern = if pattern.starts_with('/') {
            pattern.to_string()
        } else {
            format!("/{pattern}")
        };
        if !name_matches(&pattern, fq_node) && !basename_matches(&pattern, fq_node) {
            continue;
        }
        let params = section
            .get("ros__parameters")
            .ok_or_else(|| fmt(format!("section `{pattern}` has no ros__parameters")))?;
        let json: Json = serde_json::to_value(params).map_err(|e| fmt(e.to_string()))?;
        let mut flat = Vec::new();
        flatten("", &json, &mut flat);
        let wildcard = pattern.contains('*');
        out.extend(flat.into_iter().map(|(n, v)| (n, v, wildcard)));
    }
    Ok(out)
}

/// A bare `/name` key applies to a node of that name in any namespace (as rcl's yaml parser
/// treats a key without namespace).
fn basename_matches(pattern: &str, fq_node: &str) -> bool {
    let p = pattern.trim_start_matches('/');
    !p.contains('/') && !p.contains('*') && fq_node.rsplit('/').next() == Some(p)
}

/// Glob over fully qualified names: `**` any sequence, `*` one path segment's characters.
fn name_matches(pattern: &str, name: &str) -> bool {
    fn go(p: &[u8], n: &[u8]) -> bool {
        match p {
            [] => n.is_empty(),
            [b'*', b'*', rest @ ..] => (0..=n.len()).any(|i| go(rest, &n[i..])),
            [b'*', rest @ ..] => (0..=n.len())
                .take_while(|&i| i == 0 || n[i - 1] != b'/')
                .any(|i| go(rest, &n[i..])),
            [c, rest @ ..] => n.first() == Some(c) && go(rest, &n[1..]),
        }
    }
    go(pattern.as_bytes(), name.as_bytes())
}

/// The live, validated configuration of a node, shared with the parameter services.
pub struct ParamBinding<T: NodeConfig> {
    tree: Mutex<Json>,
    current: RwLock<Arc<T>>,
    version: AtomicU64,
}

impl<T: NodeConfig> ParamBinding<T> {
    /// Starts from `initial`, applies overrides in order, and validates the result.
    /// Overrides from wildcard sections may name parameters this node lacks; others may not.
    pub fn new(
        node: &str,
        initial: T,
        overrides: impl IntoIterator<Item = (String, ParamValue, bool)>,
    ) -> Result<Self, ParamError> {
        let mut tree = serde_json::to_value(&initial).map_err(|e| ParamError::Invalid {
            name: "<config>".into(),
            reason: e.to_string(),
        })?;
        for (name, value, wildcard) in overrides {
            if name == "use_sim_time" {
                continue; // owned by the runtime's clock, not the node config
            }
            if !set_path(&mut tree, &name, param_to_json(&value)) {
                if wildcard {
                    continue;
                }
                let mut known = Vec::new();
                flatten("", &tree, &mut known);
                let known: Vec<String> = known.into_iter().map(|(n, _)| n).collect();
                return Err(ParamError::Unknown {
                    node: node.into(),
                    name,
                    known: known.join(", "),
                });
            }
            // Check each override on its own so the error names the culprit.
            Self::check(&tree).map_err(|reason| ParamError::Invalid {
                name: name.clone(),
                reason,
            })?;
        }
        let config = Self::check(&tree).map_err(|reason| ParamError::Invalid {
            name: "<config>".into(),
            reason,
        })?;
        Ok(ParamBinding {
            tree: Mutex::new(tree),
            current: RwLock::new(Arc::new(config)),
            version: AtomicU64::new(0),
        })
    }

    fn check(tree: &Json) -> Result<T, String> {
        let config: T = serde_json::from_value(tree.clone()).map_err(|e| e.to_string())?;
        config.validate()?;
        Ok(config)
    }

    /// The parameters to declare, with their current values.
    pub fn parameters(&self) -> Vec<(String, ParamValue)> {
        let mut out = Vec::new();
        flatten(
            "",
            &self.tree.lock().unwrap_or_else(|e| e.into_inner()),
            &mut out,
        );
        out
    }

    /// Would setting `name` to `value` give a valid config? `Err` holds the reason.
    pub fn try_set(&self, name: &str, value: &ParamValue, commit: bool) -> Result<(), String> {
        if name == "use_sim_time" {
            return Ok(());
        }
        let mut tree = self.tree.lock().unwrap_or_else(|e| e.into_inner());
        let mut candidate = tree.clone();
        if !set_path(&mut candidate, name, param_to_json(value)) {
            return Err(format!("no parameter `{name}`"));
        }
        let config = Self::check(&candidate)?;
        if commit {
            *tree = candidate;
            *self.current.write().unwrap_or_else(|e| e.into_inner()) = Arc::new(config);
            self.version.fetch_add(1, Ordering::SeqCst);
        }
        Ok(())
    }

    /// The current config (cheap: an `Arc` clone).
    pub fn get(&self) -> Arc<T> {
        self.current
            .read()
            .unwrap_or_else(|e| e.into_inner())
            .clone()
    }

    /// Increments on every accepted change, so loops can notice updates cheaply.
    pub fn version(&self) -> u64 {
        self.version.load(Ordering::SeqCst)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::{Deserialize, Serialize};

    #[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
    #[serde(deny_unknown_fields, default)]
    struct Cam {
        slop_s: f64,
        names: Vec<String>,
    }
    #[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
    #[serde(deny_unknown_fields, default)]
    struct Cfg {
        rate_hz: f64,
        num_points: u32,
        enabled: bool,
        camera: Cam,
    }
    impl Default for Cam {
        fn default() -> Self {
            Cam {
                slop_s: 0.01,
                names: vec!["top".into()],
            }
        }
    }
    impl Default for Cfg {
        fn default() -> Self {
            Cfg {
                rate_hz: 30.0,
                num_points: 4096,
                enabled: true,
                camera: Cam::default(),
            }
        }
    }
    impl NodeConfig for Cfg {
        fn validate(&self) -> Result<(), String> {
            if !(self.rate_hz > 0.0 && self.rate_hz <= 1000.0) {
                return Err(format!(
                    "rate_hz must be in (0, 1000], got {}",
                    self.rate_hz
                ));
            }
            Ok(())
        }
    }

    #[test]
    fn cli_values() {
        assert_eq!(parse_cli_value("3"), ParamValue::Integer(3));
        assert_eq!(parse_cli_value("3.5"), ParamValue::Double(3.5));
        assert_eq!(parse_cli_value("true"), ParamValue::Boolean(true));
        assert_eq!(parse_cli_value("hello"), ParamValue::String("hello".into()));
        assert_eq!(
            parse_cli_value("[1.0, 2]"),
            ParamValue::DoubleArray(vec![1.0, 2.0])
        );
    }

    #[test]
    fn flattens_overrides_and_validates() {
        let b = ParamBinding::new(
            "fusion",
            Cfg::default(),
            vec![
                ("camera.slop_s".into(), ParamValue::Double(0.02), false),
                ("rate_hz".into(), ParamValue::Integer(60), false),
                ("not_mine".into(), ParamValue::Integer(1), true),
            ],
        )
        .unwrap();
        let cfg = b.get();
        assert_eq!(cfg.camera.slop_s, 0.02);
        assert_eq!(cfg.rate_hz, 60.0);
        let names: Vec<String> = b.parameters().into_iter().map(|(n, _)| n).collect();
        assert!(
            names.contains(&"camera.names".to_string())
                && names.contains(&"num_points".to_string())
        );

        assert!(b
            .try_set("rate_hz", &ParamValue::Double(-1.0), true)
            .unwrap_err()
            .contains("rate_hz must be"));
        assert!(b
            .try_set("num_points", &ParamValue::String("many".into()), true)
            .is_err());
        assert!(b.try_set("nope", &ParamValue::Integer(1), true).is_err());
        assert_eq!(b.version(), 0);
        b.try_set("enabled", &ParamValue::Boolean(false), true)
            .unwrap();
        assert!(!b.get().enabled);
        assert_eq!(b.version(), 1);

        let err = ParamBinding::new(
            "fusion",
            Cfg::default(),
            vec![("nope".into(), ParamValue::Integer(1), false)],
        );
        assert!(matches!(err, Err(ParamError::Unknown { .. })));
        let err = ParamBinding::new(
            "fusion",
            Cfg::default(),
            vec![("rate_hz".into(), ParamValue::Double(0.0), false)],
        );
        assert!(matches!(err, Err(ParamError::Invalid { .. })));
    }

    #[test]
    fn params_yaml_sections() {
        let yaml = "/**:\n  ros__parameters:\n    use_sim_time: true\n    rate_hz: 10.0\n\
fusion:\n  ros__parameters:\n    camera:\n      slop_s: 0.05\n\
/robot/fusion:\n  ros__parameters:\n    num_points: 1024\n\
other:\n  ros__parameters:\n    num_points: 1\n";
        let o = parse_params_yaml("p.yaml", yaml, "/robot/fusion").unwrap();
        let names: Vec<&str> = o.iter().map(|(n, _, _)| n.as_str()).collect();
        assert_eq!(
            names,
            ["use_sim_time", "rate_hz", "camera.slop_s", "num_points"]
        );
        assert!(o[0].2 && !o[2].2);
        assert!(parse_params_yaml("p.yaml", "- 1", "/x").is_err());
        assert!(parse_params_yaml("p.yaml", "x:\n  y: 1\n", "/x").is_err());
        assert!(name_matches("/*/fusion", "/robot/fusion") && !name_matches("/*", "/robot/fusion"));
        assert!(name_matches("/**", "/robot/fusion"));
    }
}
