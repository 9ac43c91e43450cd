//! Prints a decoded message the way `ros2 topic echo` does (block YAML, fields in .msg order,
//! sequences longer than the truncate length cut with `'...'`).

use crate::dynamic::Value;
use std::fmt::Write;

/// Formats one message; `truncate` is ros2 echo's `--truncate-length` (None = full arrays).
pub fn to_echo_yaml(v: &Value, truncate: Option<usize>) -> String {
    let mut out = String::new();
    if let Value::Struct(fields) = v {
        write_fields(&mut out, fields, 0, truncate);
    } else {
        let _ = writeln!(out, "{}", scalar(v));
    }
    out
}

fn write_fields(
    out: &mut String,
    fields: &[(String, Value)],
    indent: usize,
    truncate: Option<usize>,
) {
    for (name, value) in fields {
        let pad = " ".repeat(indent);
        match value {
            Value::Struct(inner) if inner.is_empty() => {
                let _ = writeln!(out, "{pad}{name}: {{}}");
            }
            Value::Struct(inner) => {
                let _ = writeln!(out, "{pad}{name}:");
                write_fields(out, inner, indent + 2, truncate);
            }
            Value::Array(items) if items.is_empty() => {
                let _ = writeln!(out, "{pad}{name}: []");
            }
            Value::Array(items) => {
                let _ = writeln!(out, "{pad}{name}:");
                write_items(out, items, indent, truncate);
            }
            other => {
                let _ = writeln!(out, "{pad}{name}: {}", scalar(other));
            }
        }
    }
}

fn write_items(out: &mut String, items: &[Value], indent: usize, truncate: Option<usize>) {
    let pad = " ".repeat(indent);
    let shown = truncate.map_or(items.len(), |t| t.min(items.len()));
    for item in &items[..shown] {
        match item {
            Value::Struct(inner) if !inner.is_empty() => {
                // First field on the dash line, the rest aligned under it (PyYAML's layout).
                let mut sub = String::new();
                write_fields(&mut sub, inner, indent + 2, truncate);
                for (i, line) in sub.lines().enumerate() {
                    let body = &line[(indent + 2).min(line.len())..];
                    if i == 0 {
                        let _ = writeln!(out, "{pad}- {body}");
                    } else {
                        let _ = writeln!(out, "{pad}  {body}");
                    }
                }
            }
            Value::Array(inner) => {
                let _ = writeln!(out, "{pad}- {}", flow(inner));
            }
            other => {
                let _ = writeln!(out, "{pad}- {}", scalar(other));
            }
        }
    }
    if shown < items.len() {
        let _ = writeln!(out, "{pad}- '...'");
    }
}

fn flow(items: &[Value]) -> String {
    let parts: Vec<String> = items.iter().map(scalar).collect();
    format!("[{}]", parts.join(", "))
}

fn scalar(v: &Value) -> String {
    match v {
        Value::Bool(b) => if *b { "true" } else { "false" }.to_string(),
        Value::Int(i) => i.to_string(),
        Value::UInt(u) => u.to_string(),
        Value::Float(f) => float(*f),
        Value::Str(s) => string(s),
        Value::Array(items) => flow(items),
        Value::Struct(_) => "{...}".to_string(),
    }
}

fn float(f: f64) -> String {
    if f.is_nan() {
        ".nan".into()
    } else if f.is_infinite() {
        if f > 0.0 { ".inf" } else { "-.inf" }.into()
    } else {
        let s = format!("{f:?}");
        // Python writes exponents with a sign and at least two digits: 1e+20, 1e-07.
        match s.split_once('e') {
            Some((m, e)) => {
                let (sign, digits) = e.strip_prefix('-').map_or(("+", e), |d| ("-", d));
                let m = if m.contains('.') {
                    m.to_string()
                } else {
                    format!("{m}.0")
                };
                format!("{m}e{sign}{digits:0>2}")
            }
            None => s,
        }
    }
}

/// Quotes strings that plain YAML would read as something else, as PyYAML does.
fn string(s: &str) -> String {
    let reserved = [
        "", "~", "null", "true", "false", "yes", "no", "on", "off", "y", "n",
    ];
    let looks_numeric =
        s.parse::<f64>().is_ok() || s.starts_with('.') && s[1..].parse::<f64>().is_ok();
    let special = s.starts_with(|c: char| "-?:,[]{}#&*!|>'\"%@`".contains(c) || c.is_whitespace())
        || s.ends_with(char::is_whitespace)
        || s.contains(": ")
        || s.contains(" #")
        || s.chars().any(|c| c.is_control());
    if reserved.contains(&s.to_ascii_lowercase().as_str()) || looks_numeric || special {
        format!("'{}'", s.replace('\'', "''"))
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamic::{decode, Definitions};
    use crate::*;

    #[test]
    fn joint_state_layout() {
        let js = JointState {
            header: Header {
                stamp: Time { sec: 1, nanosec: 2 },
                frame_id: String::new(),
            },
            name: vec!["panda_joint1".into()],
            position: vec![1.0, f64::NAN, 1e20],
            velocity: vec![],
            effort: vec![-0.5],
        };
        let v = decode(
            &Definitions::builtin(),
            JointState::TYPE_NAME,
            &to_cdr(&js).unwrap(),
        )
        .unwrap();
        let y = to_echo_yaml(&v, Some(128));
        assert_eq!(
            y,
            "header:\n  stamp:\n    sec: 1\n    nanosec: 2\n  frame_id: ''\nname:\n- panda_joint1\nposition:\n- 1.0\n- .nan\n- 1.0e+20\nvelocity: []\neffort:\n- -0.5\n"
        );
    }

    #[test]
    fn struct_sequences_and_truncation() {
        let jt = JointTrajectory {
            joint_names: vec!["a".into()],
            points: vec![JointTrajectoryPoint {
                positions: vec![0.5; 3],
                ..Default::default()
            }],
            ..Default::default()
        };
        let v = decode(
            &Definitions::builtin(),
            JointTrajectory::TYPE_NAME,
            &to_cdr(&jt).unwrap(),
        )
        .unwrap();
        let y = to_echo_yaml(&v, Some(2));
        assert!(
            y.contains("points:\n- positions:\n  - 0.5\n  - 0.5\n  - '...'\n  velocities: []\n"),
            "{y}"
        );
        assert!(y.contains("  time_from_start:\n    sec: 0\n"), "{y}");
    }
}
