//! Golden tests against real ROS 2: for every message type, rclpy's `serialize_message` bytes
//! decode to the values rclpy was given, our encoder reproduces those bytes exactly (except the
//! alignment padding, which Fast CDR leaves uninitialized), and rclpy reads our bytes back to
//! equal values. Needs the test venv (`tests/setup.sh`).

use serde_json::Value as Json;
use std::path::PathBuf;
use std::process::Command;
use twinloop_msgs::dynamic::{self, Definitions, Value};
use twinloop_msgs::*;

fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn python() -> PathBuf {
    std::env::var_os("TWINLOOP_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace().join(".venv/bin/python"))
}

fn run_python(args: &[&str]) -> String {
    let py = python();
    let out = Command::new(&py)
        .arg(workspace().join("tests/msgs/golden.py"))
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {py:?} ({e}): run tests/setup.sh first"));
    let text =
        String::from_utf8_lossy(&out.stdout).to_string() + &String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "golden.py {args:?} failed:\n{text}");
    text
}

const PLACEHOLDER: &str = "structure_needs_at_least_one_member";

fn unhex(s: &str) -> Vec<u8> {
    (0..s.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(&s[i..i + 2], 16).unwrap())
        .collect()
}

fn hex(b: &[u8]) -> String {
    b.iter().map(|x| format!("{x:02x}")).collect()
}

/// Compares a float with rclpy's JSON, where non-finite values are the strings nan/inf/-inf.
fn float_matches(got: f64, want: &Json) -> bool {
    match want {
        Json::String(s) if s == "nan" => got.is_nan(),
        Json::String(s) if s == "inf" => got == f64::INFINITY,
        Json::String(s) if s == "-inf" => got == f64::NEG_INFINITY,
        Json::Number(n) => n
            .as_f64()
            .is_some_and(|w| w == got || (w as f32) as f64 == got),
        _ => false,
    }
}

fn dynamic_matches(path: &str, got: &Value, want: &Json) -> Result<(), String> {
    let fail = || Err(format!("{path}: ours {got:?}, rclpy {want}"));
    match (got, want) {
        (Value::Struct(fields), Json::Object(map)) => {
            // rclpy hides the placeholder member of empty structs.
            let fields: Vec<_> = fields.iter().filter(|(n, _)| n != PLACEHOLDER).collect();
            if fields.len() != map.len() {
                return Err(format!(
                    "{path}: {} fields, rclpy has {}",
                    fields.len(),
                    map.len()
                ));
            }
            for (name, v) in fields {
                let w = map
                    .get(name)
                    .ok_or_else(|| format!("{path}.{name}: rclpy has no such field"))?;
                dynamic_matches(&format!("{path}.{name}"), v, w)?;
            }
            Ok(())
        }
        (Value::Array(items), Json::Array(ws)) if items.len() == ws.len() => items
            .iter()
            .zip(ws)
            .enumerate()
            .try_for_each(|(i, (v, w))| dynamic_matches(&format!("{path}[{i}]"), v, w)),
        (Value::Float(f), w) if float_matches(*f, w) => Ok(()),
        (Value::Int(i), Json::Number(n)) if n.as_i64() == Some(*i) => Ok(()),
        (Value::UInt(u), Json::Number(n)) if n.as_u64() == Some(*u) => Ok(()),
        (Value::Bool(b), Json::Bool(w)) if b == w => Ok(()),
        (Value::Str(s), Json::String(w)) if s == w => Ok(()),
        _ => fail(),
    }
}

/// serde_json writes non-finite floats as null; everything else must equal rclpy's values.
fn typed_matches(path: &str, got: &Json, want: &Json) -> Result<(), String> {
    match (got, want) {
        (Json::Object(g), Json::Object(w)) => {
            let mut g = g.clone();
            g.remove(PLACEHOLDER);
            if g.len() != w.len() {
                return Err(format!(
                    "{path}: field sets differ: ours {:?} rclpy {:?}",
                    g.keys(),
                    w.keys()
                ));
            }
            w.iter().try_for_each(|(k, wv)| {
                let gv = g
                    .get(k)
                    .ok_or_else(|| format!("{path}.{k}: missing in our struct"))?;
                typed_matches(&format!("{path}.{k}"), gv, wv)
            })
        }
        (Json::Array(g), Json::Array(w)) if g.len() == w.len() => g
            .iter()
            .zip(w)
            .enumerate()
            .try_for_each(|(i, (a, b))| typed_matches(&format!("{path}[{i}]"), a, b)),
        (Json::Null, Json::String(s)) if ["nan", "inf", "-inf"].contains(&s.as_str()) => Ok(()),
        (Json::Number(a), b) if a.as_f64().is_some_and(|f| float_matches(f, b)) => Ok(()),
        (a, b) if a == b => Ok(()),
        (a, b) => Err(format!("{path}: ours {a}, rclpy {b}")),
    }
}

fn check<T: RosMessage>(entry: &Json, failures: &mut Vec<String>) -> Option<Vec<u8>> {
    let name = T::TYPE_NAME;
    let rclpy = unhex(entry["cdr"].as_str().unwrap());
    let want = &entry["value"];
    let defs = Definitions::builtin();
    let mut fail = |m: String| failures.push(format!("{name}: {m}"));

    // Our definition text decodes rclpy's bytes to rclpy's values.
    match dynamic::decode(&defs, name, &rclpy) {
        Ok(v) => {
            if let Err(e) = dynamic_matches(name, &v, want) {
                fail(format!("definition: {e}"));
            }
        }
        Err(e) => fail(format!("dynamic decode of rclpy bytes: {e}")),
    }
    // Our Rust struct decodes them to the same values, field by field.
    let typed: T = match from_cdr(&rclpy) {
        Ok(t) => t,
        Err(e) => {
            fail(format!("typed decode: {e}"));
            return None;
        }
    };
    if let Err(e) = typed_matches(name, &serde_json::to_value(&typed).unwrap(), want) {
        fail(format!("typed values: {e}"));
    }
    // And encodes them back to rclpy's exact bytes, padding aside.
    let ours = to_cdr(&typed).unwrap();
    let (_, padding) = dynamic::decode_with_padding(&defs, name, &ours).unwrap();
    // rclpy's buffer is sized by Fast CDR's size estimate, which counts alignment for empty
    // sequences that is never written: its tail past the message is uninitialized memory.
    if rclpy.len() < ours.len() {
        fail(format!("length: ours {} rclpy {}", ours.len(), rclpy.len()));
    }
    for (i, (a, b)) in ours.iter().zip(&rclpy).enumerate() {
        if a != b && !padding.contains(&i) {
            fail(format!(
                "byte {i}: ours {a:#04x} rclpy {b:#04x}\n ours  {}\n rclpy {}",
                hex(&ours),
                hex(&rclpy)
            ));
            break;
        }
    }
    Some(ours)
}

macro_rules! check_all {
    ($golden:expr, $fail:expr, $ours:expr, $($t:ty),*) => {$(
        if let Some(entry) = $golden.get(<$t>::TYPE_NAME) {
            if let Some(bytes) = check::<$t>(entry, $fail) {
                $ours.insert(<$t>::TYPE_NAME.to_string(), Json::String(hex(&bytes)));
            }
        }
    )*};
}

#[test]
fn every_type_matches_rclpy_both_ways() {
    let dir = std::env::temp_dir().join(format!("twinloop-golden-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let golden_path = dir.join("golden.json");
    run_python(&["dump", golden_path.to_str().unwrap()]);
    let golden: serde_json::Map<String, Json> =
        serde_json::from_str(&std::fs::read_to_string(&golden_path).unwrap()).unwrap();

    let mut failures = Vec::new();
    let mut ours = serde_json::Map::new();
    twinloop_msgs::with_message_types!(check_all!(golden, &mut failures, ours,));
    check_all!(
        golden,
        &mut failures,
        ours,
        TriggerRequest,
        TriggerResponse,
        SetBoolRequest,
        SetBoolResponse
    );
    // Every type we define is covered, except TFMessage (tf2_msgs is not on PyPI for rclpy;
    // `tf_message_matches_rosbags` checks it against rosbags instead).
    for t in MESSAGE_TYPES {
        if *t != "tf2_msgs/msg/TFMessage" && !golden.contains_key(*t) {
            failures.push(format!("{t}: no golden vector"));
        }
    }
    assert!(
        failures.is_empty(),
        "golden mismatches:\n{}",
        failures.join("\n")
    );

    let ours_path = dir.join("ours.json");
    std::fs::write(&ours_path, Json::Object(ours).to_string()).unwrap();
    let report = run_python(&["check", ours_path.to_str().unwrap()]);
    assert!(report.contains(" 0 mismatches"), "{report}");
}

/// tf2_msgs is not on PyPI as an rclpy package: TFMessage is checked against rosbags' own CDR
/// serializer and Kilted definitions instead (tests/msgs/tf_golden.py builds the same values).
#[test]
fn tf_message_matches_rosbags() {
    let py = python();
    let out = Command::new(&py)
        .arg(workspace().join("tests/msgs/tf_golden.py"))
        .output()
        .unwrap_or_else(|e| panic!("cannot run {py:?} ({e}): run tests/setup.sh first"));
    assert!(
        out.status.success(),
        "tf_golden.py failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let want = unhex(String::from_utf8_lossy(&out.stdout).trim());
    let t = |parent: &str, child: &str, x: f64, sec: i32, nanosec: u32| TransformStamped {
        header: Header {
            stamp: Time { sec, nanosec },
            frame_id: parent.into(),
        },
        child_frame_id: child.into(),
        transform: Transform {
            translation: Vector3 {
                x,
                y: -0.25,
                z: 1.5,
            },
            rotation: Quaternion {
                x: 0.0,
                y: 0.0,
                z: 0.6,
                w: 0.8,
            },
        },
    };
    let msg = TFMessage {
        transforms: vec![
            t("panda_link0", "camera_top_color_optical_frame", 0.5, 17, 3),
            t("world", "odd", -1.0, 1, 999),
        ],
    };
    let ours = to_cdr(&msg).unwrap();
    assert_eq!(
        hex(&ours),
        hex(&want),
        "TFMessage bytes differ from rosbags'"
    );
    assert_eq!(from_cdr::<TFMessage>(&want).unwrap(), msg);
}
