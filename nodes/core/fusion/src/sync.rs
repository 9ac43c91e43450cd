//! Approximate time synchronization across N cameras.
//!
//! Frames are pushed per camera with their header stamp and the receive time `now_ns` (an input:
//! the core never reads a clock). A set is emitted as soon as every live camera has a frame and
//! the frames nearest to the pivot (the oldest of the cameras' newest stamps) lie within
//! `slop_s` of each other. A camera that has received nothing for `camera_timeout_s` is reported
//! silent; with `continue_without_silent` the others keep fusing without it.

use std::collections::VecDeque;

use serde::{Deserialize, Serialize};
use thiserror::Error;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SyncConfig {
    /// Largest spread of stamps inside one synchronized set.
    pub slop_s: f64,
    /// A camera with no frame for this long is reported silent.
    pub camera_timeout_s: f64,
    /// Keep emitting sets from the remaining cameras while some are silent.
    pub continue_without_silent: bool,
    /// Frames kept per camera while waiting for the others.
    pub queue_len: usize,
}

impl Default for SyncConfig {
    fn default() -> Self {
        SyncConfig {
            slop_s: 0.02,
            camera_timeout_s: 1.0,
            continue_without_silent: true,
            queue_len: 8,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Error)]
#[error("sync config: {0}")]
pub struct SyncConfigError(pub String);

impl SyncConfig {
    pub fn validate(&self) -> Result<(), SyncConfigError> {
        let bad = |m: String| Err(SyncConfigError(m));
        if !(self.slop_s.is_finite() && self.slop_s >= 0.0) {
            return bad(format!(
                "slop_s must be finite and >= 0, got {}",
                self.slop_s
            ));
        }
        if !(self.camera_timeout_s.is_finite() && self.camera_timeout_s > 0.0) {
            return bad(format!(
                "camera_timeout_s must be finite and > 0, got {}",
                self.camera_timeout_s
            ));
        }
        if self.queue_len == 0 {
            return bad("queue_len must be at least 1".into());
        }
        Ok(())
    }
}

/// What the synchronizer has to say after a push or poll.
#[derive(Debug, Clone, PartialEq)]
pub enum SyncEvent<T> {
    /// One frame per live camera, ordered by camera index.
    Set(SyncedSet<T>),
    /// `camera` received nothing for `silent_for_s` (reported once per silence).
    CameraSilent { camera: usize, silent_for_s: f64 },
    /// `camera` publishes again.
    CameraResumed { camera: usize },
}

#[derive(Debug, Clone, PartialEq)]
pub struct SyncedSet<T> {
    /// `(camera index, stamp_ns, frame)` for each camera in the set.
    pub frames: Vec<(usize, i64, T)>,
    /// Newest stamp of the set (the stamp of the fused cloud).
    pub stamp_ns: i64,
    /// True when some configured camera is missing because it is silent.
    pub partial: bool,
}

#[derive(Debug)]
struct Camera<T> {
    queue: VecDeque<(i64, T)>,
    last_rx_ns: i64,
    silent: bool,
}

#[derive(Debug)]
pub struct ApproxSync<T> {
    config: SyncConfig,
    cams: Vec<Camera<T>>,
    slop_ns: i64,
    timeout_ns: i64,
}

#[derive(Debug, Clone, PartialEq, Error)]
pub enum SyncError {
    #[error("camera index {camera} out of range (have {cameras})")]
    UnknownCamera { camera: usize, cameras: usize },
}

impl<T> ApproxSync<T> {
    /// `now_ns` starts every camera's silence clock.
    pub fn new(cameras: usize, config: SyncConfig, now_ns: i64) -> Result<Self, SyncConfigError> {
        config.validate()?;
        if cameras == 0 {
            return Err(SyncConfigError("need at least one camera".into()));
        }
        Ok(ApproxSync {
            slop_ns: (config.slop_s * 1e9).round() as i64, // saturating; validated >= 0
            timeout_ns: (config.camera_timeout_s * 1e9).round() as i64,
            cams: (0..cameras)
                .map(|_| Camera {
                    queue: VecDeque::new(),
                    last_rx_ns: now_ns,
                    silent: false,
                })
                .collect(),
            config,
        })
    }

    /// Adds a frame of `camera` stamped `stamp_ns`, received at `now_ns`; returns the events.
    pub fn push(
        &mut self,
        camera: usize,
        stamp_ns: i64,
        frame: T,
        now_ns: i64,
    ) -> Result<Vec<SyncEvent<T>>, SyncError> {
        let cameras = self.cams.len();
        let cam = self
            .cams
            .get_mut(camera)
            .ok_or(SyncError::UnknownCamera { camera, cameras })?;
        let mut events = Vec::new();
        cam.last_rx_ns = now_ns;
        if cam.silent {
            cam.silent = false;
            events.push(SyncEvent::CameraResumed { camera });
        }
        // Out-of-order stamps would break the pivot logic: a camera's queue stays sorted.
        if cam.queue.back().is_some_and(|(s, _)| *s >= stamp_ns) {
            cam.queue.retain(|(s, _)| *s < stamp_ns);
        }
        cam.queue.push_back((stamp_ns, frame));
        while cam.queue.len() > self.config.queue_len {
            cam.queue.pop_front();
        }
        self.poll_into(now_ns, &mut events);
        Ok(events)
    }

    /// Checks for silent cameras (and, once they are dropped, sets that can now be made).
    pub fn poll(&mut self, now_ns: i64) -> Vec<SyncEvent<T>> {
        let mut events = Vec::new();
        self.poll_into(now_ns, &mut events);
        events
    }

    /// Which cameras are currently silent.
    pub fn silent_cameras(&self) -> Vec<usize> {
        (0..self.cams.len())
            .filter(|&i| self.cams[i].silent)
            .collect()
    }

    fn poll_into(&mut self, now_ns: i64, events: &mut Vec<SyncEvent<T>>) {
        for (camera, cam) in self.cams.iter_mut().enumerate() {
            let quiet = now_ns.saturating_sub(cam.last_rx_ns);
            if !cam.silent && quiet > self.timeout_ns {
                cam.silent = true;
                cam.queue.clear();
                events.push(SyncEvent::CameraSilent {
                    camera,
                    silent_for_s: quiet as f64 * 1e-9,
                });
            }
        }
        while let Some(set) = self.try_match() {
            events.push(SyncEvent::Set(set));
        }
    }

    fn try_match(&mut self) -> Option<SyncedSet<T>> {
        let any_silent = self.cams.iter().any(|c| c.silent);
        if any_silent && !self.config.continue_without_silent {
            return None;
        }
        let live: Vec<usize> = (0..self.cams.len())
            .filter(|&i| !self.cams[i].silent)
            .collect();
        if live.is_empty() {
            return None;
        }
        loop {
            // Every live camera must have something; the pivot is the oldest newest stamp.
            let mut pivot = i64::MAX;
            for &i in &live {
                pivot = pivot.min(self.cams[i].queue.back()?.0);
            }
            // Frames older than pivot - slop can never join a set: any future set contains a
            // frame at or after the pivot.
            for &i in &live {
                let q = &mut self.cams[i].queue;
                while q
                    .front()
                    .is_some_and(|(s, _)| *s < pivot.saturating_sub(self.slop_ns))
                {
                    q.pop_front();
                }
            }
            let nearest: Vec<usize> = live
                .iter()
                .map(|&i| {
                    let q = &self.cams[i].queue;
                    (0..q.len())
                        .min_by_key(|&j| q[j].0.abs_diff(pivot))
                        .unwrap_or(0)
                })
                .collect();
            let stamps: Vec<i64> = live
                .iter()
                .zip(&nearest)
                .filter_map(|(&i, &j)| self.cams[i].queue.get(j).map(|f| f.0))
                .collect();
            if stamps.len() != live.len() {
                return None;
            }
            let (lo, hi) = (stamps.iter().min()?, stamps.iter().max()?);
            if hi.abs_diff(*lo) <= self.slop_ns as u64 {
                let stamp_ns = *hi;
                let mut frames = Vec::with_capacity(live.len());
                for (&i, &j) in live.iter().zip(&nearest) {
                    let q = &mut self.cams[i].queue;
                    let f = q.drain(..=j).last()?;
                    frames.push((i, f.0, f.1));
                }
                return Some(SyncedSet {
                    frames,
                    stamp_ns,
                    partial: live.len() != self.cams.len(),
                });
            }
            // The pivot frame cannot be matched if some camera has already moved past its window
            // and has nothing inside it: drop it and look again; otherwise wait for more frames.
            let pivot_dead = live.iter().any(|&i| {
                let q = &self.cams[i].queue;
                let newest = q.back().map_or(i64::MIN, |f| f.0);
                newest > pivot.saturating_add(self.slop_ns)
                    && !q.iter().any(|f| f.0.abs_diff(pivot) <= self.slop_ns as u64)
            });
            if !pivot_dead {
                return None;
            }
            for &i in &live {
                let q = &mut self.cams[i].queue;
                if q.back().is_some_and(|f| f.0 == pivot) {
                    q.pop_back();
                }
            }
        }
    }
}
