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
