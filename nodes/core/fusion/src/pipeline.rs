//! The fusion pipeline: back-project, transform, crop, self-filter, voxelize, sample.

use std::time::{Duration, Instant};

use thiserror::Error;

use crate::cloud::Cloud;
use crate::config::{ConfigError, FusionConfig};
use crate::fps::FpsSampler;
use crate::input::{CameraFrame, ColorImage, DepthEncoding};
use crate::shapes::{RobotShape, SelfFilter, ShapeError};
use crate::voxel::VoxelAccum;

#[derive(Debug, Clone, PartialEq, Error)]
pub enum FusionError {
    #[error(transparent)]
    Config(#[from] ConfigError),
    #[error(transparent)]
    Shape(#[from] ShapeError),
    #[error("no valid depth point inside the workspace in {frames} frame(s)")]
    NoPoints { frames: usize },
}

/// Wall time of each stage of the last run (for the debug topic; outputs never depend on it).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StageTimings {
    /// Building the robot self-filter from the shape poses.
    pub self_filter_setup: Duration,
    /// Back-projection, transform, crop, self-filter and voxel accumulation: one pass per pixel.
    pub project_voxelize: Duration,
    /// Voxel centroids and mean colors.
    pub voxel_finish: Duration,
    pub fps: Duration,
    pub total: Duration,
}

/// Reusable pipeline: buffers persist across runs, so steady-state runs do not allocate.
#[derive(Debug)]
pub struct FusionPipeline {
    config: FusionConfig,
    voxels: VoxelAccum,
    filter: SelfFilter,
    fps: FpsSampler,
    col_ray: Vec<f32>,
    /// Per column: (voxel key, voxel number) of the pixel above, to skip most hash probes.
    row_cache: Vec<(u32, u32)>,
    /// One row's transformed points and voxel keys (`NO_VOXEL` when rejected).
    row_x: Vec<f32>,
    row_y: Vec<f32>,
    row_z: Vec<f32>,
    row_key: Vec<u32>,
    /// Self-filter grid cell of each pixel of the row.
    row_fcell: Vec<u32>,
    voxel_xyz: Vec<[f32; 3]>,
    voxel_rgb: Vec<[u8; 3]>,
    samples: Vec<u32>,
    cloud: Cloud,
    timings: StageTimings,
    portable: bool,
    /// The cloud between `begin` and `finish`.
    open: Option<Open>,
}

#[derive(Debug, Clone, Copy)]
struct Open {
    grid: Grid,
    frames: usize,
    stamp_ns: Option<i64>,
}

/// The crop box and voxel grid in f32, shared by every frame of a run.
#[derive(Debug, Clone, Copy)]
struct Grid {
    lo: [f32; 3],
    hi: [f32; 3],
    inv_voxel: f32,
    dims: [u32; 3],
    /// `dims - 1` as f32, for clamping cell coordinates before conversion.
    dims_max_f32: [f32; 3],
    min_depth: f32,
    max_depth: f32,
}

impl FusionPipeline {
    pub fn new(config: FusionConfig) -> Result<Self, FusionError> {
        config.validate()?;
        Ok(FusionPipeline {
            config,
            voxels: VoxelAccum::default(),
            filter: SelfFilter::default(),
            fps: FpsSampler::new(),
            col_ray: Vec::new(),
            row_cache: Vec::new(),
            row_x: Vec::new(),
            row_y: Vec::new(),
            row_z: Vec::new(),
            row_key: Vec::new(),
            row_fcell: Vec::new(),
            voxel_xyz: Vec::new(),
            voxel_rgb: Vec::new(),
            samples: Vec::new(),
            cloud: Cloud::default(),
            timings: StageTimings::default(),
            portable: false,
            open: None,
        })
    }

    /// Use only the baseline-ISA build of the hot loops (for tests: results must not change).
    #[doc(hidden)]
    pub fn force_portable(&mut self, portable: bool) {
        self.portable = portable;
        self.fps.force_portable(portable);
    }

    pub fn config(&self) -> &FusionConfig {
        &self.config
    }

    /// Stage timings of the last successful or failed run.
    pub fn timings(&self) -> &StageTimings {
        &self.timings
    }

    /// Fuses `frames` (any subset of the cameras) into exactly `num_points` points in the base
    /// frame, removing points inside `robot` shapes (pass `&[]` to skip the self-filter).
    /// The same inputs always give the same cloud. Equivalent to [`FusionPipeline::begin`],
    /// [`FusionPipeline::add`] for each frame in order, then [`FusionPipeline::finish`].
    pub fn run(
        &mut self,
        frames: &[CameraFrame<'_>],
        robot: &[RobotShape],
    ) -> Result<&Cloud, FusionError> {
        self.begin(robot)?;
        for f in frames {
            self.add(f);
        }
        self.finish()
    }

    /// Starts a cloud: the self-filter from `robot`, an empty voxel grid. Frames are then
    /// projected one by one with [`FusionPipeline::add`] as they arrive, so a live node can
    /// project the first cameras of a set while the last is still on its way; the result is
    /// bit-identical to [`FusionPipeline::run`] on the same frames in the same order.
    pub fn begin(&mut self, robot: &[RobotShape]) -> Result<(), FusionError> {
        let t0 = Instant::now();
        self.open = None;
        let c = &self.config;
        self.filter.rebuild(
            robot,
            c.self_filter_padding_m,
            c.workspace_min_m,
            c.workspace_max_m,
        )?;
        // Validation keeps the grid under 2^32 cells, so each axis fits an i32.
        let dims = [0, 1, 2].map(|a| {
            (((c.workspace_max_m[a] - c.workspace_min_m[a]) / c.voxel_size_m).ceil() as u32)
                .clamp(1, i32::MAX as u32)
        });
        let grid = Grid {
            lo: c.workspace_min_m.map(|v| v as f32),
            hi: c.workspace_max_m.map(|v| v as f32),
            inv_voxel: (1.0 / c.voxel_size_m) as f32,
            dims,
            dims_max_f32: dims.map(|d| (d - 1) as f32),
            min_depth: c.min_depth_m as f32,
            max_depth: c.max_depth_m as f32,
        };
        self.voxels.reset();
        self.open = Some(Open {
            grid,
            frames: 0,
            stamp_ns: None,
        });
        self.timings = StageTimings {
            self_filter_setup: t0.elapsed(),
            ..StageTimings::default()
        };
        Ok(())
    }

    /// Projects one more frame into the cloud begun by [`FusionPipeline::begin`] (ignored when
    /// none is open).
    pub fn add(&mut self, f: &CameraFrame<'_>) {
        let t0 = Instant::now();
        let Some(open) = self.open.as_mut() else {
            return;
        };
        open.frames += 1;
        open.stamp_ns = open.stamp_ns.max(Some(f.stamp_ns()));
        let grid = open.grid;
        self.project(f, &grid);
        self.timings.project_voxelize += t0.elapsed();
    }

    /// Frames projected into the open cloud so far.
    pub fn frames_added(&self) -> usize {
        self.open.as_ref().map_or(0, |o| o.frames)
    }

    /// Voxel centroids and FPS over the frames added since [`FusionPipeline::begin`]; closes
    /// the cloud (the next one starts with `begin`).
    pub fn finish(&mut self) -> Result<&Cloud, FusionError> {
        let t2 = Instant::now();
        let Some(open) = self.open.take() else {
            return Err(FusionError::NoPoints { frames: 0 });
        };
        let kept = self.voxels.finish(&mut self.voxel_xyz, &mut self.voxel_rgb);
        let t3 = Instant::now();
        self.timings.voxel_finish = t3 - t2;
        let n = self.voxel_xyz.len();
        if n == 0 {
            let t = &mut self.timings;
            t.total = t.self_filter_setup + t.project_voxelize + t.voxel_finish;
            return Err(FusionError::NoPoints {
                frames: open.frames,
            });
        }
        let want = self.config.num_points;
        self.fps.sample(
            &self.voxel_xyz,
            want,
            self.config.voxel_size_m as f32,
            &mut self.samples,
        );
        let cloud = &mut self.cloud;
        cloud.points.clear();
        cloud.colors.clear();
        // Fewer voxels than wanted: repeat the FPS order cyclically, as the issue asks.
        for &i in self.samples.iter().cycle().take(want) {
            cloud.points.push(self.voxel_xyz[i as usize]);
            cloud.colors.push(self.voxel_rgb[i as usize]);
        }
        cloud.stamp_ns = open.stamp_ns.unwrap_or(0);
        cloud.distinct_points = n;
        cloud.kept_points = kept;
        cloud.coverage_radius_m = self.fps.coverage_radius();
        let t = &mut self.timings;
        t.fps = t3.elapsed();
        // The stages' sum, not begin-to-finish wall time: a streamed cloud waits for frames
        // in between.
        t.total = t.self_filter_setup + t.project_voxelize + t.voxel_finish + t.fps;
        Ok(&self.cloud)
    }

    /// The voxel centroids of the last run, before sampling (for coverage measurements).
    pub fn voxel_points(&self) -> &[[f32; 3]] {
        &self.voxel_xyz
    }

    /// The voxels' mean colors, parallel to [`FusionPipeline::voxel_points`].
    pub fn voxel_colors(&self) -> &[[u8; 3]] {
        &self.voxel_rgb
    }

    fn project(&mut self, f: &CameraFrame<'_>, grid: &Grid) {
        let k = f.intrinsics();
        self.col_ray.clear();
        self.col_ray
            .extend((0..k.width).map(|u| ((f64::from(u) - k.cx) / k.fx) as f32));
        let w = k.width as usize;
        self.row_cache.clear();
        self.row_cache.resize(w, (u32::MAX, 0));
        for buf in [&mut self.row_x, &mut self.row_y, &mut self.row_z] {
            buf.clear();
            buf.resize(w, 0.0);
        }
        self.row_key.clear();
        self.row_key.resize(w, NO_VOXEL);
        self.row_fcell.clear();
        self.row_fcell.resize(w, 0);
        let u16 = f.depth().encoding() == DepthEncoding::U16Millimetres;
        #[cfg(target_arch = "x86_64")]
        if !self.portable && std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2, the only feature `project_avx2` is compiled for.
            unsafe { self.project_avx2(f, grid, u16) };
            return;
        }
        self.project_any(f, grid, u16);
    }

    /// The same code compiled for AVX2: the row pass runs 8 pixels a step instead of 4. No FMA
    /// is enabled, so results are bit-identical to the baseline build.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn project_avx2(&mut self, f: &CameraFrame<'_>, grid: &Grid, u16: bool) {
        self.project_any(f, grid, u16);
    }

    #[inline(always)]
    fn project_any(&mut self, f: &CameraFrame<'_>, grid: &Grid, u16: bool) {
        if u16 {
            self.project_rows::<2>(f, grid, |b| {
                f32::from(u16::from_le_bytes([b[0], b[1]])) * 0.001
            })
        } else {
            self.project_rows::<4>(f, grid, |b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        }
    }

    /// The per-pixel work, specialised per depth format (`depth_m` reads one `BPP`-byte pixel).
    /// Each row goes in two passes: a branch-free one the compiler vectorizes (back-project,
    /// transform, crop, voxel key), then a scalar one over the surviving pixels (self-filter,
    /// voxel lookup, accumulation).
    #[inline(always)]
    fn project_rows<const BPP: usize>(
        &mut self,
        f: &CameraFrame<'_>,
        grid: &Grid,
        depth_m: impl Fn(&[u8; BPP]) -> f32,
    ) {
        let k = f.intrinsics();
        let iso = f.base_t_optical();
        let r = iso.rotation.to_rotation_matrix();
        let m = r.matrix();
        let col = |j: usize| [m[(0, j)] as f32, m[(1, j)] as f32, m[(2, j)] as f32];
        let (rx, ry, rz) = (col(0), col(1), col(2));
        let t = iso.translation.vector;
        let t = [t.x as f32, t.y as f32, t.z as f32];
        let depth = f.depth();
        let color: &ColorImage<'_> = f.color();
        let (cbpp, (ri, bi)) = (
            color.encoding().bytes_per_pixel(),
            color.encoding().red_blue(),
        );
        let width = k.width as usize;
        let filter = (!self.filter.is_empty()).then_some(&self.filter);
        let rows = depth
            .data()
            .chunks_exact(depth.step() as usize)
            .zip(color.data().chunks_exact(color.step() as usize));
        for (v, (drow, crow)) in rows.enumerate() {
            let (Some(drow), Some(crow)) = (drow.get(..width * BPP), crow.get(..width * cbpp))
            else {
                continue;
            };
            let yv = ((v as f64 - k.cy) / k.fy) as f32;
            // Ray of pixel u in the base frame: col_ray[u] * rx + row.
            let row = [0, 1, 2].map(|a| yv * ry[a] + rz[a]);
            let pass1 = drow
                .chunks_exact(BPP)
                .zip(&self.col_ray)
                .zip(self.row_x.iter_mut().zip(self.row_y.iter_mut()))
                .zip(self.row_z.iter_mut().zip(self.row_key.iter_mut()));
            for (((px, &xu), (ox, oy)), (oz, okey)) in pass1 {
                let z = <&[u8; BPP]>::try_from(px).map_or(f32::NAN, &depth_m);
                let p = [0, 1, 2].map(|a| z * (xu * rx[a] + row[a]) + t[a]);
                // Also rejects NaN (comparisons are false) and 0 = no return.
                let mut keep = z >= grid.min_depth && z <= grid.max_depth;
                for ((v, lo), hi) in p.iter().zip(&grid.lo).zip(&grid.hi) {
                    keep &= v >= lo && v < hi;
                }
                // Only kept pixels' keys are used, and those lie inside the grid; the clamp just
                // keeps the others' conversion defined. A plain `as` conversion would check each
                // lane for NaN and overflow and stop the loop from vectorizing.
                let cell = |a: usize| {
                    let c = ((p[a] - grid.lo[a]) * grid.inv_voxel)
                        .max(0.0)
                        .min(grid.dims_max_f32[a]);
                    // SAFETY: `c` is finite and within [0, dims - 1] (max() maps NaN to 0), so it
                    // fits an i32.
                    let c = unsafe { c.to_int_unchecked::<i32>() } as u32;
                    c.min(grid.dims[a] - 1)
                };
                let key =
                    cell(0)
                        .wrapping_add(grid.dims[0].wrapping_mul(
                            cell(1).wrapping_add(grid.dims[1].wrapping_mul(cell(2))),
                        ));
                (*ox, *oy, *oz) = (p[0], p[1], p[2]);
                *okey = if keep { key } else { NO_VOXEL };
            }
            if let Some(sf) = filter {
                sf.cells(&self.row_x, &self.row_y, &self.row_z, &mut self.row_fcell);
            }
            // Consecutive pixels of a row mostly share a voxel: sum the run in registers and
            // look a new key up in the row above before probing the hash table.
            let mut run = Run::new();
            let pass2 = self
                .row_key
                .iter()
                .zip(&self.row_x)
                .zip(&self.row_y)
                .zip(&self.row_z)
                .zip(self.row_cache.iter_mut())
                .zip(crow.chunks_exact(cbpp))
                .zip(&self.row_fcell);
            for ((((((&key, &x), &y), &z), up), c), &fcell) in pass2 {
                if key == NO_VOXEL {
                    continue;
                }
                let p = [x, y, z];
                if filter.is_some_and(|sf| sf.contains_in(fcell, p)) {
                    continue;
                }
                if key != run.key {
                    run.flush(&mut self.voxels);
                    let idx = if key == up.0 {
                        up.1
                    } else {
                        self.voxels.find_or_insert(key)
                    };
                    run = Run::start(key, idx);
                }
                *up = (key, run.idx);
                let ch = |i: usize| c.get(i).copied().unwrap_or(0);
                run.add(p, [ch(ri), ch(1), ch(bi)]);
            }
            run.flush(&mut self.voxels);
        }
    }
}

const NO_VOXEL: u32 = u32::MAX;

/// Sums of a run of pixels falling into the same voxel.
struct Run {
    key: u32,
    idx: u32,
    sum: [f32; 3],
    rgb: [u32; 3],
    n: u32,
}

impl Run {
    fn new() -> Self {
        Self::start(NO_VOXEL, 0)
    }
    fn start(key: u32, idx: u32) -> Self {
        Run {
            key,
            idx,
            sum: [0.0; 3],
            rgb: [0; 3],
            n: 0,
        }
    }
    #[inline]
    fn add(&mut self, p: [f32; 3], c: [u8; 3]) {
        for a in 0..3 {
            self.sum[a] += p[a];
            self.rgb[a] += u32::from(c[a]);
        }
        self.n += 1;
    }
    #[inline]
    fn flush(&self, voxels: &mut VoxelAccum) {
        if self.n > 0 {
            voxels.add(self.idx, self.sum, self.rgb, self.n);
        }
    }
}
