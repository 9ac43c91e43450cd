//! The fused cloud and its sensor_msgs/PointCloud2 byte layout.

/// sensor_msgs/PointField datatype FLOAT32.
pub const FLOAT32: u8 = 7;

/// One PointCloud2 field, as the message carries it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PointFieldSpec {
    pub name: &'static str,
    pub offset: u32,
    pub datatype: u8,
    pub count: u32,
}

/// x, y, z as float32 and rgb as a float32 holding `0x00RRGGBB` bits (the PCL convention).
pub const FIELDS: [PointFieldSpec; 4] = [
    PointFieldSpec {
        name: "x",
        offset: 0,
        datatype: FLOAT32,
        count: 1,
    },
    PointFieldSpec {
        name: "y",
        offset: 4,
        datatype: FLOAT32,
        count: 1,
    },
    PointFieldSpec {
        name: "z",
        offset: 8,
        datatype: FLOAT32,
        count: 1,
    },
    PointFieldSpec {
        name: "rgb",
        offset: 12,
        datatype: FLOAT32,
        count: 1,
    },
];
pub const POINT_STEP: u32 = 16;

/// Everything of a PointCloud2 except header and data.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PointCloud2Layout {
    pub height: u32,
    pub width: u32,
    pub fields: [PointFieldSpec; 4],
    pub is_bigendian: bool,
    pub point_step: u32,
    pub row_step: u32,
    pub is_dense: bool,
}

/// The fused output: `points[i]` (metres, base frame) has color `colors[i]`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Cloud {
    pub points: Vec<[f32; 3]>,
    pub colors: Vec<[u8; 3]>,
    /// Newest stamp among the fused frames.
    pub stamp_ns: i64,
    /// Depth points that passed the range, crop and self-filter (before voxelization).
    pub kept_points: usize,
    /// Distinct points (voxels) before sampling; below `points.len()` when padded by repetition.
    pub distinct_points: usize,
    /// Largest distance from any voxel point to its nearest output point (metres).
    pub coverage_radius_m: f32,
}

/// Packs one point's color the PCL way: `0x00RRGGBB` reinterpreted as a float32.
pub fn pack_rgb(c: [u8; 3]) -> f32 {
    f32::from_bits((u32::from(c[0]) << 16) | (u32::from(c[1]) << 8) | u32::from(c[2]))
}

impl Cloud {
    /// Writes the PointCloud2 `data` bytes (little-endian, 16 bytes a point) into `data` and
    /// returns the matching layout (height 1, dense).
    pub fn pack_pointcloud2(&self, data: &mut Vec<u8>) -> PointCloud2Layout {
        data.clear();
        data.reserve(self.points.len() * POINT_STEP as usize);
        for (p, c) in self.points.iter().zip(&self.colors) {
            for v in p {
                data.extend_from_slice(&v.to_le_bytes());
            }
            data.extend_from_slice(&pack_rgb(*c).to_bits().to_le_bytes());
        }
        let width = self.points.len().min(self.colors.len()) as u32;
        PointCloud2Layout {
            height: 1,
            width,
            fields: FIELDS,
            is_bigendian: false,
            point_step: POINT_STEP,
            row_step: POINT_STEP * width,
            is_dense: true,
        }
    }

    /// The policy's 6-channel observation: xyz and rgb / 255.
    pub fn features(&self) -> Vec<[f32; 6]> {
        self.points
            .iter()
            .zip(&self.colors)
            .map(|(p, c)| {
                let f = |v: u8| f32::from(v) / 255.0;
                [p[0], p[1], p[2], f(c[0]), f(c[1]), f(c[2])]
            })
            .collect()
    }
}
