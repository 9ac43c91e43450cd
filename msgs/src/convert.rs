//! Conversions between wire types and the types the cores compute with (nalgebra, nanoseconds,
//! point buffers). Kept apart from the wire types so those stay exact mirrors of the .msg files.

use crate::*;
use nalgebra as na;

impl Time {
    /// From nanoseconds since the epoch (or since sim start); negative values clamp to zero.
    pub fn from_nanos(ns: i64) -> Time {
        let ns = ns.max(0);
        Time {
            sec: (ns / 1_000_000_000).min(i32::MAX as i64) as i32,
            nanosec: (ns % 1_000_000_000) as u32,
        }
    }
    pub fn as_nanos(&self) -> i64 {
        self.sec as i64 * 1_000_000_000 + self.nanosec as i64
    }
    pub fn as_secs_f64(&self) -> f64 {
        self.sec as f64 + self.nanosec as f64 * 1e-9
    }
}

impl Duration {
    pub fn from_nanos(ns: i64) -> Duration {
        Duration {
            sec: ns.div_euclid(1_000_000_000) as i32,
            nanosec: ns.rem_euclid(1_000_000_000) as u32,
        }
    }
    pub fn from_secs_f64(s: f64) -> Duration {
        Duration::from_nanos((s * 1e9).round() as i64)
    }
    pub fn as_nanos(&self) -> i64 {
        self.sec as i64 * 1_000_000_000 + self.nanosec as i64
    }
    pub fn as_secs_f64(&self) -> f64 {
        self.as_nanos() as f64 * 1e-9
    }
}

impl Header {
    pub fn new(stamp_ns: i64, frame_id: impl Into<String>) -> Header {
        Header {
            stamp: Time::from_nanos(stamp_ns),
            frame_id: frame_id.into(),
        }
    }
}

impl From<Point> for na::Point3<f64> {
    fn from(p: Point) -> Self {
        na::Point3::new(p.x, p.y, p.z)
    }
}
impl From<na::Point3<f64>> for Point {
    fn from(p: na::Point3<f64>) -> Self {
        Point {
            x: p.x,
            y: p.y,
            z: p.z,
        }
    }
}
impl From<Vector3> for na::Vector3<f64> {
    fn from(v: Vector3) -> Self {
        na::Vector3::new(v.x, v.y, v.z)
    }
}
impl From<na::Vector3<f64>> for Vector3 {
    fn from(v: na::Vector3<f64>) -> Self {
        Vector3 {
            x: v.x,
            y: v.y,
            z: v.z,
        }
    }
}
impl From<na::UnitQuaternion<f64>> for Quaternion {
    fn from(q: na::UnitQuaternion<f64>) -> Self {
        Quaternion {
            x: q.i,
            y: q.j,
            z: q.k,
            w: q.w,
        }
    }
}

impl Quaternion {
    /// The unit quaternion, or `None` if this one is non-finite or far from unit length
    /// (a sign of a bad or uninitialized message).
    pub fn to_unit(&self) -> Option<na::UnitQuaternion<f64>> {
        let q = na::Quaternion::new(self.w, self.x, self.y, self.z);
        let n = q.norm();
        (n.is_finite() && (n - 1.0).abs() < 1e-3).then(|| na::UnitQuaternion::from_quaternion(q))
    }
}

impl Pose {
    pub fn from_isometry(iso: &na::Isometry3<f64>) -> Pose {
        Pose {
            position: na::Point3::from(iso.translation.vector).into(),
            orientation: iso.rotation.into(),
        }
    }
    /// `None` for non-finite positions or non-unit quaternions.
    pub fn to_isometry(&self) -> Option<na::Isometry3<f64>> {
        let p = self.position;
        let finite = p.x.is_finite() && p.y.is_finite() && p.z.is_finite();
        let rot = self.orientation.to_unit()?;
        finite.then(|| na::Isometry3::from_parts(na::Translation3::new(p.x, p.y, p.z), rot))
    }
}

impl Transform {
    pub fn from_isometry(iso: &na::Isometry3<f64>) -> Transform {
        Transform {
            translation: iso.translation.vector.into(),
            rotation: iso.rotation.into(),
        }
    }
    pub fn to_isometry(&self) -> Option<na::Isometry3<f64>> {
        Pose {
            position: Point {
                x: self.translation.x,
                y: self.translation.y,
                z: self.translation.z,
            },
            orientation: self.rotation,
        }
        .to_isometry()
    }
}

/// PCL's packing of an rgb8 color into the bits of a float32 field named `rgb`.
pub fn pack_rgb(r: u8, g: u8, b: u8) -> f32 {
    f32::from_bits(((r as u32) << 16) | ((g as u32) << 8) | b as u32)
}

pub fn unpack_rgb(v: f32) -> [u8; 3] {
    let b = v.to_bits();
    [(b >> 16) as u8, (b >> 8) as u8, b as u8]
}

/// A point with color, as twinloop's clouds carry them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct XyzRgb {
    pub xyz: [f32; 3],
    pub rgb: [u8; 3],
}

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum CloudError {
    #[error("PointCloud2 has no float32 field `{0}`")]
    MissingField(&'static str),
    #[error("PointCloud2 is big-endian; only little-endian clouds are supported")]
    BigEndian,
    #[error(
        "PointCloud2 data is {got} bytes, expected {want} (width*height*point_step, row_step)"
    )]
    Size { got: usize, want: usize },
    #[error("PointCloud2 field `{0}` lies outside point_step")]
    FieldOutside(&'static str),
}

impl PointCloud2 {
    /// An unorganized (height 1) cloud with fields x, y, z, rgb (float32; point_step 16).
    pub fn from_xyzrgb(header: Header, points: &[XyzRgb]) -> PointCloud2 {
        let mut data = Vec::with_capacity(points.len() * 16);
        for p in points {
            for c in p.xyz {
                data.extend_from_slice(&c.to_le_bytes());
            }
            data.extend_from_slice(&pack_rgb(p.rgb[0], p.rgb[1], p.rgb[2]).to_le_bytes());
        }
        PointCloud2::from_packed_xyzrgb(header, data)
    }

    /// [`PointCloud2::from_xyzrgb`] of points already packed: 16 bytes each, x, y, z and rgb
    /// as little-endian float32 (`data.len() / 16` points).
    pub fn from_packed_xyzrgb(header: Header, data: Vec<u8>) -> PointCloud2 {
        let field = |name: &str, offset| PointField {
            name: name.into(),
            offset,
            datatype: PointField::FLOAT32,
            count: 1,
        };
        let width = (data.len() / 16) as u32;
        PointCloud2 {
            header,
            height: 1,
            width,
            fields: vec![
                field("x", 0),
                field("y", 4),
                field("z", 8),
                field("rgb", 12),
            ],
            is_bigendian: false,
            point_step: 16,
            row_step: 16 * width,
            data,
            is_dense: true,
        }
    }

    /// Reads x, y, z and (if present) rgb from any little-endian cloud layout.
    pub fn to_xyzrgb(&self) -> Result<Vec<XyzRgb>, CloudError> {
        if self.is_bigendian {
            return Err(CloudError::BigEndian);
        }
        let step = self.point_step as usize;
        let n = self.width as usize * self.height as usize;
        let want = n * step;
        if self.data.len() < want || (self.row_step as usize) < self.width as usize * step {
            return Err(CloudError::Size {
                got: self.data.len(),
                want,
            });
        }
        let off = |name: &'static str| -> Result<Option<usize>, CloudError> {
            match self
                .fields
                .iter()
                .find(|f| f.name == name && f.datatype == PointField::FLOAT32)
            {
                Some(f) if f.offset as usize + 4 <= step => Ok(Some(f.offset as usize)),
                Some(_) => Err(CloudError::FieldOutside(name)),
                None => Ok(None),
            }
        };
        let need = |name| off(name)?.ok_or(CloudError::MissingField(name));
        let (ox, oy, oz, orgb) = (need("x")?, need("y")?, need("z")?, off("rgb")?);
        let f = |at: usize| {
            f32::from_le_bytes([
                self.data[at],
                self.data[at + 1],
                self.data[at + 2],
                self.data[at + 3],
            ])
        };
        let row = self.row_step as usize;
        let mut out = Vec::with_capacity(n);
        for r in 0..self.height as usize {
            for c in 0..self.width as usize {
                let b = r * row + c * step;
                if b + step > self.data.len() {
                    return Err(CloudError::Size {
                        got: self.data.len(),
                        want: b + step,
                    });
                }
                let rgb = orgb.map(|o| unpack_rgb(f(b + o))).unwrap_or([0; 3]);
                out.push(XyzRgb {
                    xyz: [f(b + ox), f(b + oy), f(b + oz)],
                    rgb,
                });
            }
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_round_trip() {
        let t = Time::from_nanos(1_700_000_000_123_456_789);
        assert_eq!(t.as_nanos(), 1_700_000_000_123_456_789);
        assert_eq!(
            Duration::from_nanos(-1),
            Duration {
                sec: -1,
                nanosec: 999_999_999
            }
        );
        assert_eq!(Duration::from_secs_f64(0.25).as_nanos(), 250_000_000);
    }

    #[test]
    fn pose_round_trip_and_rejection() {
        let iso = na::Isometry3::new(
            na::Vector3::new(0.1, -0.2, 0.3),
            na::Vector3::new(0.4, 0.5, -0.6),
        );
        let back = Pose::from_isometry(&iso).to_isometry().unwrap();
        assert!((back.translation.vector - iso.translation.vector).norm() < 1e-12);
        assert!(back.rotation.angle_to(&iso.rotation) < 1e-12);
        let mut bad = Pose::default();
        bad.position.x = f64::NAN;
        assert!(bad.to_isometry().is_none());
        bad = Pose::default();
        bad.orientation.w = 0.0;
        assert!(bad.to_isometry().is_none());
        assert!(Transform::from_isometry(&iso).to_isometry().is_some());
    }

    #[test]
    fn cloud_round_trip() {
        let pts = vec![
            XyzRgb {
                xyz: [1.0, -2.0, 3.5],
                rgb: [255, 7, 0],
            },
            XyzRgb {
                xyz: [0.0; 3],
                rgb: [1, 2, 3],
            },
        ];
        let pc = PointCloud2::from_xyzrgb(Header::default(), &pts);
        assert_eq!(pc.to_xyzrgb().unwrap(), pts);
        let mut short = pc.clone();
        short.data.pop();
        assert!(short.to_xyzrgb().is_err());
        let mut nofield = pc;
        nofield.fields.remove(1);
        assert_eq!(nofield.to_xyzrgb(), Err(CloudError::MissingField("y")));
    }
}
