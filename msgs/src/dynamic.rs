//! Schema-driven CDR decoding into a generic value tree, for any type whose definition is known
//! (ours, or a `ros2msg` schema from a bag). Used by `topic echo`, bag tools, and the golden
//! tests (it also reports which body bytes are alignment padding, which Fast CDR leaves
//! uninitialized).

use crate::schema::{self, ArrayKind, FieldDef, SchemaError};
use std::collections::HashMap;
use thiserror::Error;

#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Bool(bool),
    Int(i64),
    UInt(u64),
    Float(f64),
    Str(String),
    Array(Vec<Value>),
    Struct(Vec<(String, Value)>),
}

#[derive(Debug, Error)]
pub enum DecodeError {
    #[error(transparent)]
    Schema(#[from] SchemaError),
    #[error(transparent)]
    Cdr(#[from] crate::CdrError),
    #[error("payload ends at byte {at} while reading {what}")]
    Truncated { at: usize, what: String },
    #[error("field `{0}` is not valid UTF-8")]
    Utf8(String),
    #[error("type `{0}` is not supported by the dynamic decoder")]
    Unsupported(String),
    #[error("definitions nest deeper than 32 levels (recursive type?)")]
    TooDeep,
}

/// Definitions by full type name (`pkg/msg/Name`).
#[derive(Debug, Clone, Default)]
pub struct Definitions {
    map: HashMap<String, String>,
}

impl Definitions {
    /// Every definition this crate knows.
    pub fn builtin() -> Self {
        let map = schema::known_types()
            .filter_map(|t| schema::definition(t).map(|d| (t.to_string(), d.to_string())))
            .collect();
        Definitions { map }
    }

    /// Parses an MCAP `ros2msg` schema: the root definition, then `=====` / `MSG: pkg/Name`
    /// sections for each dependency.
    pub fn from_ros2msg(root_type: &str, text: &str) -> Self {
        let mut map = HashMap::new();
        let mut current = schema::normalize_type_name(root_type);
        let mut body = String::new();
        for line in text.lines() {
            if line.len() >= 10 && line.chars().all(|c| c == '=') {
                map.insert(std::mem::take(&mut current), std::mem::take(&mut body));
            } else if let Some(name) = line.strip_prefix("MSG: ") {
                current = schema::normalize_type_name(name.trim());
            } else {
                body.push_str(line);
                body.push('\n');
            }
        }
        map.insert(current, body);
        map.remove("");
        Definitions { map }
    }

    pub fn get(&self, type_name: &str) -> Option<&str> {
        self.map
            .get(&schema::normalize_type_name(type_name))
            .map(String::as_str)
    }

    pub fn contains(&self, type_name: &str) -> bool {
        self.get(type_name).is_some()
    }

    /// These definitions and one more (`text` in .msg syntax).
    pub fn with(mut self, type_name: &str, text: &str) -> Self {
        self.map
            .insert(schema::normalize_type_name(type_name), text.to_string());
        self
    }
}

/// Decodes a full CDR payload (with encapsulation header) of `type_name`.
pub fn decode(defs: &Definitions, type_name: &str, payload: &[u8]) -> Result<Value, DecodeError> {
    Ok(decode_with_padding(defs, type_name, payload)?.0)
}

/// Like [`decode`], also returning the payload offsets that are alignment padding.
pub fn decode_with_padding(
    defs: &Definitions,
    type_name: &str,
    payload: &[u8],
) -> Result<(Value, Vec<usize>), DecodeError> {
    let little = crate::cdr::encapsulation(payload)?;
    let mut r = Reader {
        buf: &payload[4..],
        pos: 0,
        little,
        padding: Vec::new(),
    };
    let v = r.read_struct(defs, &schema::normalize_type_name(type_name), 0)?;
    Ok((v, r.padding.into_iter().map(|p| p + 4).collect()))
}

struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
    little: bool,
    padding: Vec<usize>,
}

impl Reader<'_> {
    fn align(&mut self, n: usize) {
        while !self.pos.is_multiple_of(n) {
            self.padding.push(self.pos);
            self.pos += 1;
        }
    }

    fn take(&mut self, n: usize, what: &str) -> Result<&[u8], DecodeError> {
        let end = self.pos.checked_add(n).filter(|&e| e <= self.buf.len());
        let Some(end) = end else {
            return Err(DecodeError::Truncated {
                at: self.buf.len() + 4,
                what: what.into(),
            });
        };
        let s = &self.buf[self.pos..end];
        self.pos = end;
        Ok(s)
    }

    fn uint(&mut self, size: usize, what: &str) -> Result<u64, DecodeError> {
        self.align(size);
        let little = self.little;
        let b = self.take(size, what)?;
        let mut v = 0u64;
        for i in 0..size {
            let byte = if little { b[size - 1 - i] } else { b[i] };
            v = (v << 8) | byte as u64;
        }
        Ok(v)
    }

    fn primitive(&mut self, ty: &str, what: &str) -> Result<Value, DecodeError> {
        let sign = |v: u64, bits: u32| ((v << (64 - bits)) as i64) >> (64 - bits);
        Ok(match ty {
            "bool" => Value::Bool(self.uint(1, what)? != 0),
            "byte" | "uint8" | "char" => Value::UInt(self.uint(1, what)?),
            "int8" => Value::Int(sign(self.uint(1, what)?, 8)),
            "uint16" => Value::UInt(self.uint(2, what)?),
            "int16" => Value::Int(sign(self.uint(2, what)?, 16)),
            "uint32" => Value::UInt(self.uint(4, what)?),
            "int32" => Value::Int(sign(self.uint(4, what)?, 32)),
            "uint64" => Value::UInt(self.uint(8, what)?),
            "int64" => Value::Int(self.uint(8, what)? as i64),
            "float32" => Value::Float(f32::from_bits(self.uint(4, what)? as u32) as f64),
            "float64" => Value::Float(f64::from_bits(self.uint(8, what)?)),
            "string" => {
                let len = self.uint(4, what)? as usize;
                let raw = self.take(len, what)?;
                // The length counts the terminating NUL.
                let text = raw.strip_suffix(&[0]).unwrap_or(raw);
                Value::Str(
                    std::str::from_utf8(text)
                        .map_err(|_| DecodeError::Utf8(what.into()))?
                        .to_string(),
                )
            }
            other => return Err(DecodeError::Unsupported(other.into())),
        })
    }

    fn element(
        &mut self,
        defs: &Definitions,
        field: &FieldDef,
        depth: usize,
    ) -> Result<Value, DecodeError> {
        if field.base_type.contains('/') {
            self.read_struct(defs, &field.base_type, depth + 1)
        } else {
            self.primitive(&field.base_type, &field.name)
        }
    }

    fn read_struct(
        &mut self,
        defs: &Definitions,
        ty: &str,
        depth: usize,
    ) -> Result<Value, DecodeError> {
        if depth > 32 {
            return Err(DecodeError::TooDeep);
        }
        let text = defs
            .get(ty)
            .ok_or_else(|| SchemaError::Unknown(ty.to_string()))?;
        let fields = schema::parse_fields(ty, text)?;
        let mut out = Vec::with_capacity(fields.len());
        for f in &fields {
            let v = match f.array {
                ArrayKind::Scalar => self.element(defs, f, depth)?,
                ArrayKind::Fixed(n) => self.array(defs, f, n, depth)?,
                ArrayKind::Sequence => {
                    let n = self.uint(4, &f.name)? as usize;
                    // Every element takes at least one byte: reject absurd lengths up front.
                    if n > self.buf.len().saturating_sub(self.pos) {
                        return Err(DecodeError::Truncated {
                            at: self.pos + 4,
                            what: f.name.clone(),
                        });
                    }
                    self.array(defs, f, n, depth)?
                }
            };
            out.push((f.name.clone(), v));
        }
        Ok(Value::Struct(out))
    }

    fn array(
        &mut self,
        defs: &Definitions,
        f: &FieldDef,
        n: usize,
        depth: usize,
    ) -> Result<Value, DecodeError> {
        let mut items = Vec::with_capacity(n.min(1 << 16));
        for _ in 0..n {
            items.push(self.element(defs, f, depth)?);
        }
        Ok(Value::Array(items))
    }
}

#[derive(Debug, Error)]
pub enum EncodeError {
    #[error(transparent)]
    Schema(#[from] SchemaError),
    #[error("`{field}`: {why}")]
    Field { field: String, why: String },
    #[error("definitions nest deeper than 32 levels (recursive type?)")]
    TooDeep,
}

fn field_error(field: &str, why: impl Into<String>) -> EncodeError {
    EncodeError::Field {
        field: field.into(),
        why: why.into(),
    }
}

/// Encodes `v` (a [`Value::Struct`] of `type_name`, as [`decode`] gives or [`from_yaml`]
/// builds) as a full little-endian CDR payload, encapsulation header included.
pub fn encode(defs: &Definitions, type_name: &str, v: &Value) -> Result<Vec<u8>, EncodeError> {
    let mut w = Writer {
        buf: crate::cdr::CDR_LE_HEADER.to_vec(),
    };
    w.write_struct(defs, &schema::normalize_type_name(type_name), v, "", 0)?;
    Ok(w.buf)
}

struct Writer {
    buf: Vec<u8>,
}

impl Writer {
    fn align(&mut self, n: usize) {
        // Alignment counts from the end of the 4-byte encapsulation header.
        while !(self.buf.len() - 4).is_multiple_of(n) {
            self.buf.push(0);
        }
    }

    fn put(&mut self, bytes: &[u8]) {
        self.align(bytes.len().min(8));
        self.buf.extend_from_slice(bytes);
    }

    fn primitive(&mut self, ty: &str, v: &Value, what: &str) -> Result<(), EncodeError> {
        let int = |lo: i64, hi: u64| -> Result<i128, EncodeError> {
            let n: i128 = match v {
                Value::Int(i) => *i as i128,
                Value::UInt(u) => *u as i128,
                Value::Bool(b) => *b as i128,
                other => {
                    return Err(field_error(
                        what,
                        format!("{ty} wants an integer, not {other:?}"),
                    ))
                }
            };
            if n < lo as i128 || n > hi as i128 {
                return Err(field_error(what, format!("{n} is out of range for {ty}")));
            }
            Ok(n)
        };
        let float = || -> Result<f64, EncodeError> {
            match v {
                Value::Float(f) => Ok(*f),
                Value::Int(i) => Ok(*i as f64),
                Value::UInt(u) => Ok(*u as f64),
                other => Err(field_error(
                    what,
                    format!("{ty} wants a number, not {other:?}"),
                )),
            }
        };
        match ty {
            "bool" => match v {
                Value::Bool(b) => self.put(&[*b as u8]),
                other => {
                    return Err(field_error(
                        what,
                        format!("bool wants true or false, not {other:?}"),
                    ))
                }
            },
            "byte" | "uint8" | "char" => self.put(&[int(0, 255)? as u8]),
            "int8" => self.put(&(int(-128, 127)? as i8).to_le_bytes()),
            "uint16" => self.put(&(int(0, u16::MAX as u64)? as u16).to_le_bytes()),
            "int16" => self.put(&(int(i16::MIN as i64, i16::MAX as u64)? as i16).to_le_bytes()),
            "uint32" => self.put(&(int(0, u32::MAX as u64)? as u32).to_le_bytes()),
            "int32" => self.put(&(int(i32::MIN as i64, i32::MAX as u64)? as i32).to_le_bytes()),
            "uint64" => self.put(&(int(0, u64::MAX)? as u64).to_le_bytes()),
            "int64" => self.put(&(int(i64::MIN, i64::MAX as u64)? as i64).to_le_bytes()),
            "float32" => self.put(&(float()? as f32).to_le_bytes()),
            "float64" => self.put(&float()?.to_le_bytes()),
            "string" => {
                let Value::Str(text) = v else {
                    return Err(field_error(what, format!("string wants text, not {v:?}")));
                };
                if text.contains('\0') {
                    return Err(field_error(what, "a ROS string cannot hold NUL"));
                }
                self.put(&(text.len() as u32 + 1).to_le_bytes());
                self.buf.extend_from_slice(text.as_bytes());
                self.buf.push(0);
            }
            other => return Err(field_error(what, format!("type {other} is not supported"))),
        }
        Ok(())
    }

    fn element(
        &mut self,
        defs: &Definitions,
        f: &FieldDef,
        v: &Value,
        what: &str,
        depth: usize,
    ) -> Result<(), EncodeError> {
        if f.base_type.contains('/') {
            self.write_struct(defs, &f.base_type, v, what, depth + 1)
        } else {
            self.primitive(&f.base_type, v, what)
        }
    }

    fn write_struct(
        &mut self,
        defs: &Definitions,
        ty: &str,
        v: &Value,
        at: &str,
        depth: usize,
    ) -> Result<(), EncodeError> {
        if depth > 32 {
            return Err(EncodeError::TooDeep);
        }
        let text = defs
            .get(ty)
            .ok_or_else(|| SchemaError::Unknown(ty.to_string()))?;
        let fields = schema::parse_fields(ty, text)?;
        let Value::Struct(given) = v else {
            return Err(field_error(at, format!("{ty} wants a mapping, not {v:?}")));
        };
        if fields.is_empty() {
            self.put(&[0]); // an empty message is one byte on the wire (rosidl's structure_needs_at_least_one_field)
            return Ok(());
        }
        for f in &fields {
            let what = if at.is_empty() {
                f.name.clone()
            } else {
                format!("{at}.{}", f.name)
            };
            let value = given
                .iter()
                .find(|(n, _)| *n == f.name)
                .map(|(_, v)| v)
                .ok_or_else(|| field_error(&what, "missing"))?;
            match f.array {
                ArrayKind::Scalar => self.element(defs, f, value, &what, depth)?,
                ArrayKind::Fixed(_) | ArrayKind::Sequence => {
                    let Value::Array(items) = value else {
                        return Err(field_error(&what, format!("wants a list, not {value:?}")));
                    };
                    match f.array {
                        ArrayKind::Fixed(n) if items.len() != n => {
                            return Err(field_error(
                                &what,
                                format!("wants exactly {n} items, got {}", items.len()),
                            ))
                        }
                        ArrayKind::Sequence => self.put(&(items.len() as u32).to_le_bytes()),
                        _ => {}
                    }
                    for (i, item) in items.iter().enumerate() {
                        self.element(defs, f, item, &format!("{what}[{i}]"), depth)?;
                    }
                }
            }
        }
        Ok(())
    }
}

/// The message `ros2 topic pub TOPIC TYPE VALUES` sends: the fields `yaml` (a mapping, or null)
/// names, every other field at its zero value. As ros2 does, a `std_msgs/Header` given as
/// `auto` and a `builtin_interfaces/Time` given as `now` take the time `now_ns`.
pub fn from_yaml(
    defs: &Definitions,
    type_name: &str,
    yaml: &serde_yaml::Value,
    now_ns: i64,
) -> Result<Value, EncodeError> {
    let mut b = YamlBuilder { defs, now_ns };
    b.struct_value(&schema::normalize_type_name(type_name), Some(yaml), "", 0)
}

/// A YAML value as an error message names it.
fn yaml_kind(y: &serde_yaml::Value) -> String {
    use serde_yaml::Value as Y;
    match y {
        Y::Null => "null".into(),
        Y::Bool(b) => format!("{b}"),
        Y::Number(n) => format!("the number {n}"),
        Y::String(s) => format!("the text {s:?}"),
        Y::Sequence(_) => "a list".into(),
        Y::Mapping(_) => "a mapping".into(),
        Y::Tagged(t) => format!("a value tagged {}", t.tag),
    }
}

struct YamlBuilder<'a> {
    defs: &'a Definitions,
    now_ns: i64,
}

impl YamlBuilder<'_> {
    fn time(&self) -> Value {
        Value::Struct(vec![
            (
                "sec".into(),
                Value::Int(self.now_ns.div_euclid(1_000_000_000)),
            ),
            (
                "nanosec".into(),
                Value::UInt(self.now_ns.rem_euclid(1_000_000_000) as u64),
            ),
        ])
    }

    fn struct_value(
        &mut self,
        ty: &str,
        y: Option<&serde_yaml::Value>,
        at: &str,
        depth: usize,
    ) -> Result<Value, EncodeError> {
        use serde_yaml::Value as Y;
        if depth > 32 {
            return Err(EncodeError::TooDeep);
        }
        let text = self
            .defs
            .get(ty)
            .ok_or_else(|| SchemaError::Unknown(ty.to_string()))?;
        let fields = schema::parse_fields(ty, text)?;
        let map = match y {
            None | Some(Y::Null) => None,
            Some(Y::String(s)) if s == "now" && ty == "builtin_interfaces/msg/Time" => {
                return Ok(self.time())
            }
            Some(Y::String(s)) if s == "auto" && ty == "std_msgs/msg/Header" => {
                return Ok(Value::Struct(vec![
                    ("stamp".into(), self.time()),
                    ("frame_id".into(), Value::Str(String::new())),
                ]))
            }
            Some(Y::Mapping(m)) => Some(m),
            Some(other) => {
                return Err(field_error(
                    at,
                    format!("{ty} wants a mapping, not {}", yaml_kind(other)),
                ))
            }
        };
        if let Some(m) = map {
            for k in m.keys() {
                let known = k
                    .as_str()
                    .is_some_and(|k| fields.iter().any(|f| f.name == k));
                if !known {
                    let k = k
                        .as_str()
                        .map_or_else(|| format!("{k:?}"), |k| format!("{k:?}"));
                    return Err(field_error(
                        at,
                        format!(
                            "{ty} has no field {k} (fields: {})",
                            fields
                                .iter()
                                .map(|f| f.name.as_str())
                                .collect::<Vec<_>>()
                                .join(", ")
                        ),
                    ));
                }
            }
        }
        let mut out = Vec::with_capacity(fields.len());
        for f in &fields {
            let what = if at.is_empty() {
                f.name.clone()
            } else {
                format!("{at}.{}", f.name)
            };
            let default = match &f.default {
                Some(text) => Some(serde_yaml::from_str::<serde_yaml::Value>(text).map_err(
                    |e| field_error(&what, format!("the definition's default {text:?}: {e}")),
                )?),
                None => None,
            };
            let given = map
                .and_then(|m| m.get(f.name.as_str()))
                .or(default.as_ref());
            let v = match f.array {
                ArrayKind::Scalar => self.element(f, given, &what, depth)?,
                ArrayKind::Fixed(_) | ArrayKind::Sequence => {
                    let items: Vec<&Y> = match given {
                        None | Some(Y::Null) => vec![],
                        Some(Y::Sequence(s)) => s.iter().collect(),
                        Some(other) => {
                            return Err(field_error(
                                &what,
                                format!("wants a list, not {}", yaml_kind(other)),
                            ))
                        }
                    };
                    let n = match f.array {
                        ArrayKind::Fixed(n) if items.is_empty() => n,
                        ArrayKind::Fixed(n) if items.len() != n => {
                            return Err(field_error(
                                &what,
                                format!("wants exactly {n} items, got {}", items.len()),
                            ))
                        }
                        _ => items.len(),
                    };
                    let mut vals = Vec::with_capacity(n);
                    for i in 0..n {
                        vals.push(self.element(
                            f,
                            items.get(i).copied(),
                            &format!("{what}[{i}]"),
                            depth,
                        )?);
                    }
                    Value::Array(vals)
                }
            };
            out.push((f.name.clone(), v));
        }
        Ok(Value::Struct(out))
    }

    fn element(
        &mut self,
        f: &FieldDef,
        y: Option<&serde_yaml::Value>,
        what: &str,
        depth: usize,
    ) -> Result<Value, EncodeError> {
        use serde_yaml::Value as Y;
        let ty = f.base_type.as_str();
        if ty.contains('/') {
            return self.struct_value(ty, y, what, depth + 1);
        }
        let wrong = |y: &Y| field_error(what, format!("{ty} cannot be {}", yaml_kind(y)));
        Ok(match (ty, y) {
            ("bool", None) => Value::Bool(false),
            ("bool", Some(Y::Bool(b))) => Value::Bool(*b),
            ("string", None) => Value::Str(String::new()),
            ("string", Some(Y::String(s))) => Value::Str(s.clone()),
            ("float32" | "float64", None) => Value::Float(0.0),
            ("float32" | "float64", Some(Y::Number(n))) => {
                Value::Float(n.as_f64().ok_or_else(|| wrong(y.unwrap()))?)
            }
            (_, None) => Value::Int(0),
            (_, Some(Y::Number(n))) if n.is_i64() || n.is_u64() => match n.as_u64() {
                Some(u) => Value::UInt(u),
                None => Value::Int(n.as_i64().unwrap_or_default()),
            },
            (_, Some(Y::Bool(b))) if matches!(ty, "byte" | "uint8" | "char") => {
                Value::UInt(*b as u64)
            }
            (_, Some(other)) => return Err(wrong(other)),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::*;

    #[test]
    fn decodes_what_the_typed_encoder_wrote() {
        let js = JointState {
            header: Header {
                stamp: Time {
                    sec: -3,
                    nanosec: 7,
                },
                frame_id: "base".into(),
            },
            name: vec!["j1".into(), "joint_2".into()],
            position: vec![1.5, f64::NAN],
            velocity: vec![],
            effort: vec![-0.25],
        };
        let bytes = to_cdr(&js).unwrap();
        let (v, pad) =
            decode_with_padding(&Definitions::builtin(), JointState::TYPE_NAME, &bytes).unwrap();
        let Value::Struct(fields) = v else { panic!() };
        assert_eq!(
            fields[1].1,
            Value::Array(vec![Value::Str("j1".into()), Value::Str("joint_2".into())])
        );
        let Value::Struct(h) = &fields[0].1 else {
            panic!()
        };
        assert_eq!(
            h[0].1,
            Value::Struct(vec![
                ("sec".into(), Value::Int(-3)),
                ("nanosec".into(), Value::UInt(7))
            ])
        );
        assert!(pad.iter().all(|&p| bytes[p] == 0));
        assert!(!pad.is_empty());
    }

    #[test]
    fn schema_text_round_trips_into_definitions() {
        let text = schema::ros2msg_schema("sensor_msgs/msg/PointCloud2").unwrap();
        let defs = Definitions::from_ros2msg("sensor_msgs/msg/PointCloud2", &text);
        assert!(defs.contains("std_msgs/msg/Header"));
        assert!(defs.contains("builtin_interfaces/Time"));
        let pc = PointCloud2 {
            width: 1,
            data: vec![1, 2, 3],
            ..Default::default()
        };
        assert!(decode(&defs, "sensor_msgs/msg/PointCloud2", &to_cdr(&pc).unwrap()).is_ok());
    }

    #[test]
    fn yaml_values_encode_as_the_typed_encoder_does() {
        let defs = Definitions::builtin();
        let y: serde_yaml::Value = serde_yaml::from_str(
            "{header: {stamp: {sec: 3, nanosec: 7}, frame_id: base}, name: [a, b], position: [1.5, -2], effort: [.nan]}",
        )
        .unwrap();
        let v = from_yaml(&defs, JointState::TYPE_NAME, &y, 0).unwrap();
        let want = JointState {
            header: Header {
                stamp: Time { sec: 3, nanosec: 7 },
                frame_id: "base".into(),
            },
            name: vec!["a".into(), "b".into()],
            position: vec![1.5, -2.0],
            velocity: vec![],
            effort: vec![f64::NAN],
        };
        assert_eq!(
            encode(&defs, JointState::TYPE_NAME, &v).unwrap(),
            to_cdr(&want).unwrap()
        );
        // Fields left out are zero; `auto` stamps a header, `now` a time.
        let empty = from_yaml(&defs, PoseStamped::TYPE_NAME, &serde_yaml::Value::Null, 0).unwrap();
        assert_eq!(
            encode(&defs, PoseStamped::TYPE_NAME, &empty).unwrap(),
            to_cdr(&PoseStamped::default()).unwrap()
        );
        let auto: serde_yaml::Value = serde_yaml::from_str("{header: auto}").unwrap();
        let v = from_yaml(&defs, PoseStamped::TYPE_NAME, &auto, 5_000_000_123).unwrap();
        let decoded = decode(
            &defs,
            PoseStamped::TYPE_NAME,
            &encode(&defs, PoseStamped::TYPE_NAME, &v).unwrap(),
        )
        .unwrap();
        assert_eq!(decoded, v);
        let Value::Struct(f) = &v else { panic!() };
        let Value::Struct(h) = &f[0].1 else { panic!() };
        assert_eq!(
            h[0].1,
            Value::Struct(vec![
                ("sec".into(), Value::Int(5)),
                ("nanosec".into(), Value::UInt(123))
            ])
        );
    }

    #[test]
    fn bad_yaml_values_say_which_field() {
        let defs = Definitions::builtin();
        let err = |text: &str, ty: &str| {
            let y: serde_yaml::Value = serde_yaml::from_str(text).unwrap();
            from_yaml(&defs, ty, &y, 0)
                .and_then(|v| encode(&defs, ty, &v))
                .unwrap_err()
                .to_string()
        };
        assert!(err("{dta: x}", "std_msgs/msg/String").contains("no field \"dta\""));
        assert!(err("{data: 3}", "std_msgs/msg/String").contains("`data`"));
        assert!(err("{header: {stamp: {sec: 1e3}}}", PoseStamped::TYPE_NAME)
            .contains("header.stamp.sec"));
        assert!(
            err("{header: {stamp: {nanosec: -1}}}", PoseStamped::TYPE_NAME)
                .contains("out of range")
        );
        assert!(err("[1, 2]", "std_msgs/msg/Float64").contains("wants a mapping"));
    }

    #[test]
    fn truncated_or_hostile_payloads_are_errors() {
        let defs = Definitions::builtin();
        let bytes = to_cdr(&JointState {
            name: vec!["a".into()],
            ..Default::default()
        })
        .unwrap();
        for cut in 0..bytes.len() {
            assert!(decode(&defs, JointState::TYPE_NAME, &bytes[..cut]).is_err());
        }
        let mut hostile = cdr::CDR_LE_HEADER.to_vec();
        hostile.extend_from_slice(&[0; 12]);
        hostile.extend_from_slice(&u32::MAX.to_le_bytes());
        assert!(decode(&defs, JointState::TYPE_NAME, &hostile).is_err());
    }
}
