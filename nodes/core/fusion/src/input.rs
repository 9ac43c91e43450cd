//! Camera inputs: validated views over raw sensor_msgs fields.
//!
//! The adapter hands the raw `Image` / `CameraInfo` fields to the `validate_*` functions; each
//! returns a typed view or an [`InputError`] whose `Display` text is the log line for the dropped
//! message. Views borrow the message bytes, so validated frames cost no copy.

use nalgebra::Isometry3;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Why a camera message was rejected.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum InputError {
    #[error("{what}: empty image ({width}x{height})")]
    EmptyImage {
        what: &'static str,
        width: u32,
        height: u32,
    },
    #[error("{what}: unsupported encoding {encoding:?} (expected {expected})")]
    Encoding {
        what: &'static str,
        encoding: String,
        expected: &'static str,
    },
    #[error("{what}: big-endian data is not supported")]
    BigEndian { what: &'static str },
    #[error(
        "{what}: step {step} is shorter than width {width} x {bytes_per_pixel} bytes per pixel"
    )]
    Step {
        what: &'static str,
        step: u32,
        width: u32,
        bytes_per_pixel: u32,
    },
    #[error("{what}: data length {len} != step {step} x height {height}")]
    DataLength {
        what: &'static str,
        len: usize,
        step: u32,
        height: u32,
    },
    #[error("{what}: empty frame_id")]
    EmptyFrameId { what: &'static str },
    #[error("camera_info: K has a non-finite entry {k:?}")]
    KNonFinite { k: [f64; 9] },
    #[error("camera_info: K is singular or not a pinhole matrix (fx, fy > 0, K[8] = 1) {k:?}")]
    KSingular { k: [f64; 9] },
    #[error("camera_info: skewed K (K[1] = {skew}) is not supported")]
    KSkew { skew: f64 },
    #[error("{a} is {aw}x{ah} but {b} is {bw}x{bh}")]
    SizeMismatch {
        a: &'static str,
        aw: u32,
        ah: u32,
        b: &'static str,
        bw: u32,
        bh: u32,
    },
    #[error("frame_id mismatch: {a} is {a_frame:?}, {b} is {b_frame:?}")]
    FrameMismatch {
        a: &'static str,
        a_frame: String,
        b: &'static str,
        b_frame: String,
    },
    #[error("extrinsic base_T_optical is not finite")]
    ExtrinsicNonFinite,
}

/// The raw fields of a sensor_msgs/Image, as received.
#[derive(Debug, Clone, Copy)]
pub struct RawImage<'a> {
    pub width: u32,
    pub height: u32,
    pub encoding: &'a str,
    pub is_bigendian: u8,
    pub step: u32,
    pub data: &'a [u8],
    pub frame_id: &'a str,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DepthEncoding {
    /// `16UC1` (or `mono16`): unsigned millimetres, 0 = no return.
    U16Millimetres,
    /// `32FC1`: float metres, 0 / NaN / inf = no return.
    F32Metres,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColorEncoding {
    Rgb8,
    Bgr8,
    Rgba8,
    Bgra8,
}

impl ColorEncoding {
    pub(crate) fn bytes_per_pixel(self) -> usize {
        match self {
            ColorEncoding::Rgb8 | ColorEncoding::Bgr8 => 3,
            ColorEncoding::Rgba8 | ColorEncoding::Bgra8 => 4,
        }
    }
    /// Byte offsets of red and blue inside one pixel.
    pub(crate) fn red_blue(self) -> (usize, usize) {
        match self {
            ColorEncoding::Rgb8 | ColorEncoding::Rgba8 => (0, 2),
            ColorEncoding::Bgr8 | ColorEncoding::Bgra8 => (2, 0),
        }
    }
}

/// A validated image with its encoding `E` (fields private: the pipeline relies on their
/// consistency).
#[derive(Debug, Clone, Copy)]
pub struct ValidImage<'a, E> {
    width: u32,
    height: u32,
    step: u32,
    encoding: E,
    data: &'a [u8],
    frame_id: &'a str,
}

/// A validated depth image.
pub type DepthImage<'a> = ValidImage<'a, DepthEncoding>;
/// A validated color image.
pub type ColorImage<'a> = ValidImage<'a, ColorEncoding>;

impl<'a, E: Copy> ValidImage<'a, E> {
    /// `img` once its layout checks out for `bytes_per_pixel` (see [`check_layout`]).
    fn checked(
        what: &'static str,
        img: &RawImage<'a>,
        encoding: E,
        bytes_per_pixel: u32,
    ) -> Result<Self, InputError> {
        check_layout(what, img, bytes_per_pixel)?;
        Ok(ValidImage {
            width: img.width,
            height: img.height,
            step: img.step,
            encoding,
            data: img.data,
            frame_id: img.frame_id,
        })
    }

    pub fn width(&self) -> u32 {
        self.width
    }
    pub fn height(&self) -> u32 {
        self.height
    }
    pub fn step(&self) -> u32 {
        self.step
    }
    pub fn encoding(&self) -> E {
        self.encoding
    }
    pub fn data(&self) -> &'a [u8] {
        self.data
    }
    pub fn frame_id(&self) -> &'a str {
        self.frame_id
    }
}

/// Pinhole intrinsics from a CameraInfo (no distortion: aligned RealSense depth is rectified).
/// CameraInfo's convention: pixel (u, v) is the ray through ((u - cx) / fx, (v - cy) / fy, 1),
/// integer coordinates at pixel centres (a centred principal point is at w/2 - 0.5, h/2 - 0.5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Intrinsics {
    pub fx: f64,
    pub fy: f64,
    pub cx: f64,
    pub cy: f64,
    pub width: u32,
    pub height: u32,
}

impl Intrinsics {
    /// RealSense D435-like colour intrinsics scaled to `width x height` (69 deg horizontal FOV,
    /// 615 px focal length at 640 px wide), principal point at the image centre.
    pub fn realsense(width: u32, height: u32) -> Intrinsics {
        let f = width as f64 * 615.0 / 640.0;
        Intrinsics {
            fx: f,
            fy: f,
            cx: width as f64 / 2.0 - 0.5,
            cy: height as f64 / 2.0 - 0.5,
            width,
            height,
        }
    }

    /// A 3x3 row-major K as CameraInfo carries it.
    pub fn k(&self) -> [f64; 9] {
        [self.fx, 0.0, self.cx, 0.0, self.fy, self.cy, 0.0, 0.0, 1.0]
    }
}

/// Checks the fields every image shares: size, endianness, step, data length, frame id.
fn check_layout(
    what: &'static str,
    img: &RawImage<'_>,
    bytes_per_pixel: u32,
) -> Result<(), InputError> {
    if img.width == 0 || img.height == 0 {
        return Err(InputError::EmptyImage {
            what,
            width: img.width,
            height: img.height,
        });
    }
    if img.is_bigendian != 0 && bytes_per_pixel > 1 {
        return Err(InputError::BigEndian { what });
    }
    let row_bytes = u64::from(img.width) * u64::from(bytes_per_pixel);
    if u64::from(img.step) < row_bytes {
        return Err(InputError::Step {
            what,
            step: img.step,
            width: img.width,
            bytes_per_pixel,
        });
    }
    let expected = u64::from(img.step) * u64::from(img.height);
    if img.data.len() as u64 != expected {
        return Err(InputError::DataLength {
            what,
            len: img.data.len(),
            step: img.step,
            height: img.height,
        });
    }
    if img.frame_id.is_empty() {
        return Err(InputError::EmptyFrameId { what });
    }
    Ok(())
}

/// Validates an aligned depth image (`16UC1`/`mono16` millimetres or `32FC1` metres).
pub fn validate_depth<'a>(img: &RawImage<'a>) -> Result<DepthImage<'a>, InputError> {
    let what = "depth";
    let (encoding, bpp) = match img.encoding {
        "16UC1" | "mono16" => (DepthEncoding::U16Millimetres, 2),
        "32FC1" => (DepthEncoding::F32Metres, 4),
        other => {
            return Err(InputError::Encoding {
                what,
                encoding: other.to_owned(),
                expected: "16UC1, mono16 or 32FC1",
            })
        }
    };
    ValidImage::checked(what, img, encoding, bpp)
}

/// Validates a color image (`rgb8`, `bgr8`, `rgba8`, `bgra8`).
pub fn validate_color<'a>(img: &RawImage<'a>) -> Result<ColorImage<'a>, InputError> {
    let what = "color";
    let encoding = match img.encoding {
        "rgb8" => ColorEncoding::Rgb8,
        "bgr8" => ColorEncoding::Bgr8,
        "rgba8" => ColorEncoding::Rgba8,
        "bgra8" => ColorEncoding::Bgra8,
        other => {
            return Err(InputError::Encoding {
                what,
                encoding: other.to_owned(),
                expected: "rgb8, bgr8, rgba8 or bgra8",
            })
        }
    };
    ValidImage::checked(what, img, encoding, encoding.bytes_per_pixel() as u32)
}

/// Validates CameraInfo fields: a finite, non-singular, unskewed pinhole K.
pub fn validate_camera_info(
    width: u32,
    height: u32,
    k: &[f64; 9],
    frame_id: &str,
) -> Result<Intrinsics, InputError> {
    let what = "camera_info";
    if width == 0 || height == 0 {
        return Err(InputError::EmptyImage {
            what,
            width,
            height,
        });
    }
    if frame_id.is_empty() {
        return Err(InputError::EmptyFrameId { what });
    }
    if k.iter().any(|v| !v.is_finite()) {
        return Err(InputError::KNonFinite { k: *k });
    }
    let [fx, skew, cx, k3, fy, cy, k6, k7, k8] = *k;
    // A pinhole K is upper triangular with K[8] = 1; anything else is not a calibration we can
    // back-project with (an all-zero K means "uncalibrated" in CameraInfo).
    if fx <= 0.0 || fy <= 0.0 || k3 != 0.0 || k6 != 0.0 || k7 != 0.0 || (k8 - 1.0).abs() > 1e-9 {
        return Err(InputError::KSingular { k: *k });
    }
    if skew != 0.0 {
        return Err(InputError::KSkew { skew });
    }
    Ok(Intrinsics {
        fx,
        fy,
        cx,
        cy,
        width,
        height,
    })
}

/// One camera's synchronized, validated input.
#[derive(Debug, Clone, Copy)]
pub struct CameraFrame<'a> {
    depth: DepthImage<'a>,
    color: ColorImage<'a>,
    intrinsics: Intrinsics,
    base_t_optical: Isometry3<f64>,
    stamp_ns: i64,
}

impl<'a> CameraFrame<'a> {
    /// Pairs aligned depth and color with their intrinsics and the pose of the optical frame
    /// (REP-103 optical: z forward, x right, y down) in the base frame. Sizes and frame ids of
    /// depth, color and camera info must agree.
    pub fn new(
        depth: DepthImage<'a>,
        color: ColorImage<'a>,
        intrinsics: Intrinsics,
        base_t_optical: Isometry3<f64>,
        stamp_ns: i64,
    ) -> Result<Self, InputError> {
        let size = |w: u32, h: u32| (w, h);
        let d = size(depth.width, depth.height);
        for (name, (w, h)) in [
            ("color", size(color.width, color.height)),
            ("camera_info", size(intrinsics.width, intrinsics.height)),
        ] {
            if (w, h) != d {
                return Err(InputError::SizeMismatch {
                    a: "depth",
                    aw: d.0,
                    ah: d.1,
                    b: name,
                    bw: w,
                    bh: h,
                });
            }
        }
        if depth.frame_id != color.frame_id {
            return Err(InputError::FrameMismatch {
                a: "depth",
                a_frame: depth.frame_id.to_owned(),
                b: "color",
                b_frame: color.frame_id.to_owned(),
            });
        }
        let m = base_t_optical.to_homogeneous();
        if m.iter().any(|v| !v.is_finite()) {
            return Err(InputError::ExtrinsicNonFinite);
        }
        Ok(CameraFrame {
            depth,
            color,
            intrinsics,
            base_t_optical,
            stamp_ns,
        })
    }

    /// Like [`CameraFrame::new`] but also checks the CameraInfo frame id against the images'.
    pub fn with_info_frame(
        depth: DepthImage<'a>,
        color: ColorImage<'a>,
        intrinsics: Intrinsics,
        info_frame_id: &str,
        base_t_optical: Isometry3<f64>,
        stamp_ns: i64,
    ) -> Result<Self, InputError> {
        if info_frame_id != depth.frame_id {
            return Err(InputError::FrameMismatch {
                a: "depth",
                a_frame: depth.frame_id.to_owned(),
                b: "camera_info",
                b_frame: info_frame_id.to_owned(),
            });
        }
        Self::new(depth, color, intrinsics, base_t_optical, stamp_ns)
    }

    pub fn depth(&self) -> &DepthImage<'a> {
        &self.depth
    }
    pub fn color(&self) -> &ColorImage<'a> {
        &self.color
    }
    pub fn intrinsics(&self) -> &Intrinsics {
        &self.intrinsics
    }
    pub fn base_t_optical(&self) -> &Isometry3<f64> {
        &self.base_t_optical
    }
    pub fn stamp_ns(&self) -> i64 {
        self.stamp_ns
    }
    /// The optical frame id the images carry (the adapter looks its pose up in TF).
    pub fn frame_id(&self) -> &'a str {
        self.depth.frame_id
    }
}
