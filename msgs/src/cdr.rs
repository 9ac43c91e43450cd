//! CDR as ROS 2 puts it on the wire and in bags: a 4-byte encapsulation header
//! (`00 01 00 00` = CDR little-endian, `00 00 00 00` = big-endian) followed by the XCDR1 body,
//! whose alignment counts from the end of the header.

use byteorder::{BigEndian, LittleEndian};
use serde::{de::DeserializeOwned, Serialize};
use thiserror::Error;

pub const CDR_LE_HEADER: [u8; 4] = [0x00, 0x01, 0x00, 0x00];

#[derive(Debug, Error)]
pub enum CdrError {
    #[error("CDR payload too short ({0} bytes): no encapsulation header")]
    TooShort(usize),
    #[error("unsupported CDR encapsulation {0:#06x} (only plain CDR, little or big endian)")]
    Encapsulation(u16),
    #[error("malformed CDR body: {0}")]
    Body(String),
    #[error("CDR encoding failed: {0}")]
    Encode(String),
}

/// Encodes a message as little-endian CDR with the encapsulation header.
pub fn to_cdr<T: Serialize>(msg: &T) -> Result<Vec<u8>, CdrError> {
    let mut out = Vec::with_capacity(64);
    out.extend_from_slice(&CDR_LE_HEADER);
    cdr_encoding::to_writer::<T, LittleEndian, _>(&mut out, msg)
        .map_err(|e| CdrError::Encode(e.to_string()))?;
    Ok(out)
}

/// Which byte order the encapsulation header declares.
pub fn encapsulation(bytes: &[u8]) -> Result<bool, CdrError> {
    if bytes.len() < 4 {
        return Err(CdrError::TooShort(bytes.len()));
    }
    match u16::from_be_bytes([bytes[0], bytes[1]]) {
        0x0001 => Ok(true),
        0x0000 => Ok(false),
        other => Err(CdrError::Encapsulation(other)),
    }
}

/// Decodes a CDR payload (with encapsulation header) of either byte order.
pub fn from_cdr<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, CdrError> {
    let little = encapsulation(bytes)?;
    let body = &bytes[4..];
    let decoded = if little {
        cdr_encoding::from_bytes::<T, LittleEndian>(body)
    } else {
        cdr_encoding::from_bytes::<T, BigEndian>(body)
    };
    decoded
        .map(|(v, _)| v)
        .map_err(|e| CdrError::Body(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::*;

    #[test]
    fn known_bytes() {
        // Same bytes rclpy's serialize_message gives for std_msgs/String(data='a').
        let b = to_cdr(&StringMsg { data: "a".into() }).unwrap();
        assert_eq!(b, [0, 1, 0, 0, 2, 0, 0, 0, b'a', 0]);
        assert_eq!(from_cdr::<StringMsg>(&b).unwrap().data, "a");
    }

    #[test]
    fn bad_payloads_are_errors_not_panics() {
        assert!(matches!(
            from_cdr::<Image>(&[0, 1]),
            Err(CdrError::TooShort(2))
        ));
        assert!(matches!(
            from_cdr::<Image>(&[0, 7, 0, 0, 1]),
            Err(CdrError::Encapsulation(7))
        ));
        let mut img = to_cdr(&Image {
            data: vec![1; 100],
            ..Default::default()
        })
        .unwrap();
        img.truncate(img.len() - 10);
        assert!(matches!(from_cdr::<Image>(&img), Err(CdrError::Body(_))));
        // A length prefix claiming far more data than present must not allocate or panic.
        let mut huge = CDR_LE_HEADER.to_vec();
        huge.extend_from_slice(&u32::MAX.to_le_bytes());
        assert!(from_cdr::<JointState>(&huge).is_err());
    }
}
