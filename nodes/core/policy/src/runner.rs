//! `PolicyRunner`: one policy package, stepped by the adapter with the latest inputs and `now`.

use crate::action::{clip, decode, Action};
use crate::expert::Expert;
use crate::manifest::{Manifest, PolicyKind};
use crate::obs::{check_age, Input, Observation, ObservationBuilder, ARM_DOF};
use crate::onnx::OnnxModel;
use crate::PolicyError;
use std::path::Path;
use std::time::{Duration, Instant};
use twinloop_common::stats::percentile_sorted;
use twinloop_robot::Arm;

enum Engine {
    Onnx(Box<OnnxModel>),
    Expert(Box<Expert>),
}

/// One model input: name, shape and values.
pub type InputTensor = (String, Vec<usize>, Vec<f32>);

/// Compute time of the last steps (a measurement only: no output depends on it).
#[derive(Debug, Clone, Default)]
pub struct Latency {
    /// Ring buffer of the last [`Latency::WINDOW`] step durations.
    samples: Vec<Duration>,
    next: usize,
    pub last: Duration,
    pub steps: u64,
}

impl Latency {
    pub const WINDOW: usize = 4096;

    fn record(&mut self, d: Duration) {
        self.last = d;
        self.steps += 1;
        if self.samples.len() < Self::WINDOW {
            self.samples.push(d);
        } else {
            self.samples[self.next] = d;
        }
        self.next = (self.next + 1) % Self::WINDOW;
    }

    /// Nearest-rank percentile (0..=100) over the window, as the workspace's other reports
    /// compute it; zero before the first step.
    pub fn percentile(&self, p: f64) -> Duration {
        let mut s = self.samples.clone();
        s.sort_unstable();
        percentile_sorted(&s, p).unwrap_or(Duration::ZERO)
    }
}

pub struct PolicyRunner {
    manifest: Manifest,
    builder: ObservationBuilder,
    engine: Engine,
    latency: Latency,
}

impl PolicyRunner {
    /// Loads `dir/policy.toml` (and its model) for the repository's Panda.
    pub fn load(dir: impl AsRef<Path>) -> Result<PolicyRunner, PolicyError> {
        let (_, chain) = twinloop_robot::panda::load_chain(twinloop_robot::panda::urdf_path())
            .map_err(|e| PolicyError::Io(format!("Panda URDF: {e}")))?;
        let arm = chain
            .to_arm::<ARM_DOF>()
            .map_err(|e| PolicyError::Io(format!("Panda chain: {e}")))?;
        Self::load_with_arm(dir, arm)
    }

    /// Loads a package for a given arm (its joint limits normalise the state, its FK gives the TCP).
    pub fn load_with_arm(
        dir: impl AsRef<Path>,
        arm: Arm<ARM_DOF>,
    ) -> Result<PolicyRunner, PolicyError> {
        let dir = dir.as_ref();
        let manifest = Manifest::from_dir(dir)?;
        Self::new(manifest, dir, arm)
    }

    /// From a manifest already parsed; the model path is relative to `dir`.
    pub fn new(
        manifest: Manifest,
        dir: &Path,
        arm: Arm<ARM_DOF>,
    ) -> Result<PolicyRunner, PolicyError> {
        manifest.validate()?;
        let engine = match &manifest.policy {
            PolicyKind::Onnx {
                model,
                inputs,
                output,
            } => Engine::Onnx(Box::new(OnnxModel::load(&dir.join(model), inputs, output)?)),
            PolicyKind::Expert(cfg) => Engine::Expert(Box::new(Expert::new(cfg.clone()))),
        };
        Ok(PolicyRunner {
            builder: ObservationBuilder::new(&manifest, arm),
            manifest,
            engine,
            latency: Latency::default(),
        })
    }

    pub fn manifest(&self) -> &Manifest {
        &self.manifest
    }

    pub fn builder(&self) -> &ObservationBuilder {
        &self.builder
    }

    pub fn latency(&self) -> &Latency {
        &self.latency
    }

    /// Period between steps at the manifest's control rate.
    pub fn period_s(&self) -> f64 {
        1.0 / self.manifest.control_rate_hz
    }

    /// Start of an episode: clears the expert's memory (learned policies are stateless).
    pub fn reset(&mut self) {
        if let Engine::Expert(e) = &mut self.engine {
            e.reset();
        }
    }

    /// The expert's current phase, if this is the expert.
    pub fn expert_phase(&self) -> Option<crate::expert::Phase> {
        match &self.engine {
            Engine::Expert(e) => Some(e.phase()),
            Engine::Onnx(_) => None,
        }
    }

    /// The expert's current phase goal (pose, width), if this is the expert.
    pub fn expert_goal(&self) -> Option<(nalgebra::Isometry3<f64>, f64)> {
        match &self.engine {
            Engine::Expert(e) => e.goal(),
            Engine::Onnx(_) => None,
        }
    }

    /// The input tensors `step` would feed for `obs` at `now_s`: (name, shape, values) in the
    /// model's input order. Training scripts and the dump example use this to get identical
    /// tensors. Empty for the expert.
    pub fn build_inputs(
        &self,
        obs: &Observation,
        now_s: f64,
    ) -> Result<Vec<InputTensor>, PolicyError> {
        let Engine::Onnx(model) = &self.engine else {
            return Ok(vec![]);
        };
        let robot = self.builder.robot(obs, now_s)?;
        let frame = self.builder.frame(obs)?;
        model
            .inputs()
            .map(|spec| {
                let mut buf = vec![0.0; spec.source.len()];
                self.builder
                    .fill(&spec.source, obs, &robot, &frame, now_s, &mut buf)?;
                Ok((spec.name.clone(), spec.shape.clone(), buf))
            })
            .collect()
    }

    /// Raw output values of the last successful inference (before decoding and clipping).
    pub fn last_output(&self) -> Option<&[f32]> {
        match &self.engine {
            Engine::Onnx(m) => Some(m.last_output()),
            Engine::Expert(_) => None,
        }
    }

    /// One control step: checks inputs, builds the tensors, runs, decodes and clips.
    pub fn step(&mut self, obs: &Observation, now_s: f64) -> Result<Action, PolicyError> {
        let start = Instant::now();
        let out = self.step_inner(obs, now_s);
        self.latency.record(start.elapsed());
        out
    }

    fn step_inner(&mut self, obs: &Observation, now_s: f64) -> Result<Action, PolicyError> {
        if !now_s.is_finite() {
            return Err(PolicyError::BadInput("now is not finite".into()));
        }
        let robot = self.builder.robot(obs, now_s)?;
        let frame = self.builder.frame(obs)?;
        let clip_cfg = &self.manifest.output.clip;
        match &mut self.engine {
            Engine::Onnx(model) => {
                let builder = &self.builder;
                let raw = model
                    .run(|spec, buf| builder.fill(&spec.source, obs, &robot, &frame, now_s, buf))?;
                decode(raw, &self.manifest.output, &robot, &frame)
            }
            Engine::Expert(expert) => {
                let part = obs.part.ok_or(PolicyError::Missing(Input::Part))?;
                check_age(
                    Input::Part,
                    part.stamp_s,
                    now_s,
                    self.manifest.max_input_age_s,
                )?;
                let (target, width) = expert.step(&robot, part, now_s)?;
                Ok(clip(target, width, &robot.tcp, clip_cfg))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn latency_percentiles_over_the_window() {
        let mut l = Latency::default();
        assert_eq!(l.percentile(50.0), Duration::ZERO);
        for ms in [40, 10, 30, 20] {
            l.record(Duration::from_millis(ms));
        }
        let ms = |p| l.percentile(p).as_millis();
        assert_eq!((ms(0.0), ms(50.0), ms(99.0), ms(100.0)), (10, 20, 40, 40));
        // The window keeps the last WINDOW steps: 4 ms ones push out all the early ones.
        for _ in 0..Latency::WINDOW {
            l.record(Duration::from_millis(4));
        }
        assert_eq!(
            (l.percentile(100.0), l.steps),
            (Duration::from_millis(4), 4100)
        );
        assert_eq!(l.last, Duration::from_millis(4));
    }
}
