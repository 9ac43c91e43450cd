//! Robot self-filter: remove points inside the robot's posed collision shapes.

use nalgebra::{Isometry3, Point3, Vector3};
use std::sync::Arc;
use thiserror::Error;

/// A collision shape in its own frame.
#[derive(Debug, Clone, PartialEq)]
pub enum ShapeKind {
    Sphere {
        radius_m: f64,
    },
    /// Segment from `-half_length_m` to `+half_length_m` along the local z axis, swept by `radius_m`.
    Capsule {
        half_length_m: f64,
        radius_m: f64,
    },
    /// Axis-aligned in its own frame, centered on the origin.
    Box {
        half_extents_m: [f64; 3],
    },
    /// A convex polyhedron (a collision mesh's hull): the points `x` with `n . x <= d` for every
    /// plane `[nx, ny, nz, d]` (`n` the unit outward normal), inside the origin-centred box of
    /// half extents `bounds_m` that holds them. Padding moves every plane and the box out, as it
    /// grows a box: the padded shape holds every point within the padding of the polyhedron.
    Convex {
        planes: Arc<[[f64; 4]]>,
        bounds_m: [f64; 3],
    },
}

/// A shape posed in the base frame (the adapter fills `base_t_shape` from forward kinematics).
#[derive(Debug, Clone, PartialEq)]
pub struct RobotShape {
    pub base_t_shape: Isometry3<f64>,
    pub kind: ShapeKind,
}

#[derive(Debug, Clone, PartialEq, Error)]
pub enum ShapeError {
    #[error("robot shape {index}: pose or size not finite, or size negative")]
    Invalid { index: usize },
    #[error("{count} robot shapes given, at most {MAX_SHAPES} are supported")]
    TooMany { count: usize },
}

pub const MAX_SHAPES: usize = 64;

/// A shape prepared for point tests: `shape_t_base` as f32 plus the padded size (a convex
/// shape's padded planes are in [`SelfFilter::planes`]).
#[derive(Debug, Clone, Copy)]
struct Prepared {
    rot: [[f32; 3]; 3],
    trans: [f32; 3],
    kind: PreparedKind,
}

#[derive(Debug, Clone, Copy)]
enum PreparedKind {
    Sphere {
        r2: f32,
    },
    Capsule {
        half: f32,
        r2: f32,
    },
    Box {
        half: [f32; 3],
    },
    Convex {
        half: [f32; 3],
        first: u32,
        count: u32,
    },
}

impl Prepared {
    #[inline]
    fn contains(&self, p: [f32; 3], planes: &[[f32; 4]]) -> bool {
        let r = &self.rot;
        let l = [
            r[0][0] * p[0] + r[0][1] * p[1] + r[0][2] * p[2] + self.trans[0],
            r[1][0] * p[0] + r[1][1] * p[1] + r[1][2] * p[2] + self.trans[1],
            r[2][0] * p[0] + r[2][1] * p[1] + r[2][2] * p[2] + self.trans[2],
        ];
        match self.kind {
            PreparedKind::Sphere { r2 } => l[0] * l[0] + l[1] * l[1] + l[2] * l[2] < r2,
            PreparedKind::Capsule { half, r2 } => {
                let dz = l[2] - l[2].clamp(-half, half);
                l[0] * l[0] + l[1] * l[1] + dz * dz < r2
            }
            PreparedKind::Box { half } => {
                l[0].abs() <= half[0] && l[1].abs() <= half[1] && l[2].abs() <= half[2]
            }
            PreparedKind::Convex { half, first, count } => {
                l[0].abs() <= half[0]
                    && l[1].abs() <= half[1]
                    && l[2].abs() <= half[2]
                    && planes
                        .get(first as usize..(first + count) as usize)
                        .is_some_and(|ps| {
                            ps.iter()
                                .all(|n| n[0] * l[0] + n[1] * l[1] + n[2] * l[2] <= n[3])
                        })
            }
        }
    }
}

/// Shapes binned into a coarse grid over the workspace, so that a point far from the robot costs
/// one lookup: each cell holds a bit mask of the shapes whose padded bounds touch it.
#[derive(Debug, Default)]
pub(crate) struct SelfFilter {
    shapes: Vec<Prepared>,
    /// Padded planes of the convex shapes.
    planes: Vec<[f32; 4]>,
    masks: Vec<u64>,
    origin: [f32; 3],
    inv_cell: f32,
    dims: [usize; 3],
    /// `dims - 1` as f32.
    max_cell: [f32; 3],
}

const CELL_M: f64 = 0.04;
const MAX_CELLS: f64 = (1 << 18) as f64;

impl SelfFilter {
    pub(crate) fn is_empty(&self) -> bool {
        self.shapes.is_empty()
    }

    /// Rebuilds the filter for this run's shape poses, reusing buffers.
    pub(crate) fn rebuild(
        &mut self,
        shapes: &[RobotShape],
        padding_m: f64,
        ws_min: [f64; 3],
        ws_max: [f64; 3],
    ) -> Result<(), ShapeError> {
        self.shapes.clear();
        self.planes.clear();
        if shapes.is_empty() {
            return Ok(());
        }
        if shapes.len() > MAX_SHAPES {
            return Err(ShapeError::TooMany {
                count: shapes.len(),
            });
        }
        // 4 cm cells, coarser for huge workspaces so the grid stays small.
        let mut cell_m = CELL_M;
        let cells = |c: f64| {
            (0..3)
                .map(|a| ((ws_max[a] - ws_min[a]) / c).ceil().max(1.0))
                .product::<f64>()
        };
        while cells(cell_m) > MAX_CELLS {
            cell_m *= 1.5;
        }
        for a in 0..3 {
            self.dims[a] = (((ws_max[a] - ws_min[a]) / cell_m).ceil() as usize).max(1);
            self.origin[a] = ws_min[a] as f32;
            self.max_cell[a] = (self.dims[a] - 1) as f32;
        }
        self.inv_cell = (1.0 / cell_m) as f32;
        self.masks.clear();
        self.masks.resize(self.dims.iter().product(), 0);
        for (index, s) in shapes.iter().enumerate() {
            let (kind, local_half) = prepare_kind(&s.kind, padding_m, &mut self.planes)
                .ok_or(ShapeError::Invalid { index })?;
            let m = s.base_t_shape.to_homogeneous();
            if m.iter().any(|v| !v.is_finite()) {
                return Err(ShapeError::Invalid { index });
            }
            let inv = s.base_t_shape.inverse();
            let r = inv.rotation.to_rotation_matrix();
            let rm = r.matrix();
            let mut rot = [[0f32; 3]; 3];
            for (i, row) in rot.iter_mut().enumerate() {
                for (j, v) in row.iter_mut().enumerate() {
                    *v = rm[(i, j)] as f32;
                }
            }
            let t = inv.translation.vector;
            self.shapes.push(Prepared {
                rot,
                trans: [t.x as f32, t.y as f32, t.z as f32],
                kind,
            });
            // World bounds of the local box [-half, half], plus a small margin for f32 rounding.
            let c = s.base_t_shape.translation.vector;
            let world_rot = s.base_t_shape.rotation.to_rotation_matrix();
            let wr = world_rot.matrix();
            let bit = 1u64 << index;
            let mut lo = [0usize; 3];
            let mut hi = [0usize; 3];
            for a in 0..3 {
                let ext = (0..3)
                    .map(|j| wr[(a, j)].abs() * local_half[j])
                    .sum::<f64>()
                    + 1e-4;
                let cell = |x: f64| ((x - ws_min[a]) / cell_m).floor();
                let (l, h) = (cell(c[a] - ext), cell(c[a] + ext));
                if h < 0.0 || l >= self.dims[a] as f64 {
                    lo[a] = 1;
                    hi[a] = 0; // outside the workspace on this axis: no cells
                } else {
                    lo[a] = l.max(0.0) as usize;
                    hi[a] = (h as usize).min(self.dims[a] - 1);
                }
            }
            for z in lo[2]..=hi[2] {
                for y in lo[1]..=hi[1] {
                    for x in lo[0]..=hi[0] {
                        if let Some(m) = self
                            .masks
                            .get_mut(x + self.dims[0] * (y + self.dims[1] * z))
                        {
                            *m |= bit;
                        }
                    }
                }
            }
        }
        Ok(())
    }

    /// The grid cell of a point (any point: outside ones clamp to the border cells).
    #[inline(always)]
    fn cell_of(&self, p: [f32; 3]) -> u32 {
        let axis = |a: usize| {
            let c = ((p[a] - self.origin[a]) * self.inv_cell)
                .max(0.0)
                .min(self.max_cell[a]);
            // SAFETY: `c` is finite (max() maps NaN to 0) and within [0, dims - 1], so it fits
            // a u32; the checked `as` conversion would stop the row loop from vectorizing.
            let c = unsafe { c.to_int_unchecked::<u32>() };
            c.min(self.dims[a] as u32 - 1)
        };
        let (nx, ny) = (self.dims[0] as u32, self.dims[1] as u32);
        axis(0).wrapping_add(nx.wrapping_mul(axis(1).wrapping_add(ny.wrapping_mul(axis(2)))))
    }

    /// Grid cells of a row of points, in a loop the compiler vectorizes.
    #[inline(always)]
    pub(crate) fn cells(&self, xs: &[f32], ys: &[f32], zs: &[f32], out: &mut [u32]) {
        for (((x, y), z), o) in xs.iter().zip(ys).zip(zs).zip(out.iter_mut()) {
            *o = self.cell_of([*x, *y, *z]);
        }
    }

    /// True when `p` (inside the workspace) lies in a padded robot shape.
    #[inline]
    pub(crate) fn contains(&self, p: [f32; 3]) -> bool {
        self.contains_in(self.cell_of(p), p)
    }

    /// [`SelfFilter::contains`] with `p`'s grid cell already known.
    #[inline]
    pub(crate) fn contains_in(&self, cell: u32, p: [f32; 3]) -> bool {
        let mut mask = match self.masks.get(cell as usize) {
            Some(&m) => m,
            None => return false,
        };
        while mask != 0 {
            let i = mask.trailing_zeros() as usize;
            mask &= mask - 1;
            if self
                .shapes
                .get(i)
                .is_some_and(|s| s.contains(p, &self.planes))
            {
                return true;
            }
        }
        false
    }
}

/// The padded prepared kind and the local half extents of its bounds (a convex shape's padded
/// planes appended to `planes`); None if invalid.
fn prepare_kind(
    kind: &ShapeKind,
    pad: f64,
    planes: &mut Vec<[f32; 4]>,
) -> Option<(PreparedKind, [f64; 3])> {
    let ok = |v: f64| v.is_finite() && v >= 0.0;
    match *kind {
        ShapeKind::Sphere { radius_m } if ok(radius_m) => {
            let r = radius_m + pad;
            Some((PreparedKind::Sphere { r2: (r * r) as f32 }, [r; 3]))
        }
        ShapeKind::Capsule {
            half_length_m,
            radius_m,
        } if ok(half_length_m) && ok(radius_m) => {
            let r = radius_m + pad;
            Some((
                PreparedKind::Capsule {
                    half: half_length_m as f32,
                    r2: (r * r) as f32,
                },
                [r, r, half_length_m + r],
            ))
        }
        ShapeKind::Box { half_extents_m } if half_extents_m.iter().all(|&v| ok(v)) => {
            let h = half_extents_m.map(|v| v + pad);
            Some((
                PreparedKind::Box {
                    half: h.map(|v| v as f32),
                },
                h,
            ))
        }
        ShapeKind::Convex {
            planes: ref ps,
            bounds_m,
        } if !ps.is_empty()
            && bounds_m.iter().all(|&v| ok(v))
            && ps.iter().all(|p| {
                p.iter().all(|v| v.is_finite())
                    && (Vector3::new(p[0], p[1], p[2]).norm() - 1.0).abs() < 1e-3
            }) =>
        {
            let first = u32::try_from(planes.len()).ok()?;
            let count = u32::try_from(ps.len()).ok()?;
            planes.extend(
                ps.iter()
                    .map(|p| [p[0], p[1], p[2], p[3] + pad].map(|v| v as f32)),
            );
            let h = bounds_m.map(|v| v + pad);
            Some((
                PreparedKind::Convex {
                    half: h.map(|v| v as f32),
                    first,
                    count,
                },
                h,
            ))
        }
        _ => None,
    }
}

/// Reference point test in f64 (used by tests to check the fast path).
pub fn shape_contains(shape: &RobotShape, padding_m: f64, p: Point3<f64>) -> bool {
    let l = shape.base_t_shape.inverse_transform_point(&p);
    match shape.kind {
        ShapeKind::Sphere { radius_m } => l.coords.norm() < radius_m + padding_m,
        ShapeKind::Capsule {
            half_length_m,
            radius_m,
        } => {
            let axis = Vector3::new(0.0, 0.0, l.z.clamp(-half_length_m, half_length_m));
            (l.coords - axis).norm() < radius_m + padding_m
        }
        ShapeKind::Box { half_extents_m } => {
            (0..3).all(|a| l[a].abs() <= half_extents_m[a] + padding_m)
        }
        ShapeKind::Convex {
            ref planes,
            bounds_m,
        } => {
            (0..3).all(|a| l[a].abs() <= bounds_m[a] + padding_m)
                && planes
                    .iter()
                    .all(|n| n[0] * l.x + n[1] * l.y + n[2] * l.z <= n[3] + padding_m)
        }
    }
}

/// The pipeline's fast test (f32, binned) for one point, over a workspace covering the shapes.
#[doc(hidden)]
pub fn filter_contains_for_test(shapes: &[RobotShape], padding_m: f64, p: [f32; 3]) -> bool {
    let mut f = SelfFilter::default();
    f.rebuild(shapes, padding_m, [-2.0; 3], [2.0; 3]).is_ok() && f.contains(p)
}
