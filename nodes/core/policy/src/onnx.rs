//! ONNX models through tract: the manifest is checked against the model's declared inputs and
//! outputs, the plan is optimised once for the manifest's shapes, and input tensors are reused.

use crate::manifest::{DType, InputSpec, TensorSpec};
use crate::PolicyError;
use std::path::Path;
use std::sync::Arc;
use tract_onnx::prelude::*;
use tract_onnx::tract_hir::infer::{Factoid, InferenceFact};

type Plan = Arc<TypedRunnableModel>;

pub struct OnnxModel {
    state: TypedSimpleState,
    /// Input specs in the model's input order, each with its reusable tensor.
    inputs: Vec<(InputSpec, Arc<Tensor>)>,
    output: TensorSpec,
    out_buf: Vec<f32>,
    /// Times an input buffer was still shared after a run and had to be reallocated.
    pub reallocations: u64,
}

fn model_err(path: &Path, msg: impl std::fmt::Display) -> PolicyError {
    PolicyError::Model(format!("{}: {msg}", path.display()))
}

fn dtype_of(d: DType) -> DatumType {
    match d {
        DType::F32 => f32::datum_type(),
    }
}

/// Compares a declared fact with the manifest: dtype, rank, and every concrete dim (symbolic
/// dims, such as torch.onnx.export's dynamic `batch_size`, accept any manifest value).
fn check_fact(what: &str, fact: &InferenceFact, spec: &TensorSpec) -> Result<(), String> {
    if let Some(dt) = fact.datum_type.concretize() {
        if dt != dtype_of(spec.dtype) {
            return Err(format!(
                "{what} `{}`: model declares {dt:?}, manifest says {:?}",
                spec.name, spec.dtype
            ));
        }
    }
    if fact.shape.is_open() {
        return Ok(());
    }
    let dims: Vec<_> = fact.shape.dims().cloned().collect();
    if dims.len() != spec.shape.len() {
        return Err(format!(
            "{what} `{}`: model declares rank {} ({}), manifest shape {:?} has rank {}",
            spec.name,
            dims.len(),
            fact.format_dt_shape(),
            spec.shape,
            spec.shape.len()
        ));
    }
    for (i, (d, want)) in dims.iter().zip(&spec.shape).enumerate() {
        if let Some(n) = d.concretize().and_then(|t| t.to_i64().ok()) {
            if n != *want as i64 {
                return Err(format!(
                    "{what} `{}`: dim {i} is {n} in the model, {want} in the manifest (model {})",
                    spec.name,
                    fact.format_dt_shape()
                ));
            }
        }
    }
    Ok(())
}

impl OnnxModel {
    pub fn load(
        path: &Path,
        inputs: &[InputSpec],
        output: &TensorSpec,
    ) -> Result<OnnxModel, PolicyError> {
        let mut model = tract_onnx::onnx()
            .model_for_path(path)
            .map_err(|e| model_err(path, format!("cannot load: {e:#}")))?;

        let names: Vec<String> = model
            .input_outlets()
            .map_err(|e| model_err(path, e))?
            .iter()
            .map(|o| model.node(o.node).name.clone())
            .collect();
        let missing: Vec<&str> = inputs
            .iter()
            .map(|i| i.name.as_str())
            .filter(|n| !names.iter().any(|m| m == n))
            .collect();
        let extra: Vec<&str> = names
            .iter()
            .map(|s| s.as_str())
            .filter(|n| !inputs.iter().any(|i| i.name == *n))
            .collect();
        if !missing.is_empty() || !extra.is_empty() {
            return Err(model_err(
                path,
                format!(
                    "inputs differ: model has {names:?}; manifest inputs missing from the model: \
                     {missing:?}; model inputs the manifest does not describe: {extra:?}"
                ),
            ));
        }
        let mut ordered = Vec::with_capacity(names.len());
        for (ix, name) in names.iter().enumerate() {
            let spec = inputs
                .iter()
                .find(|i| &i.name == name)
                .ok_or_else(|| PolicyError::Internal(format!("input {name} vanished")))?;
            let fact = model.input_fact(ix).map_err(|e| model_err(path, e))?;
            check_fact("input", fact, &spec.tensor()).map_err(|m| model_err(path, m))?;
            model
                .set_input_fact(
                    ix,
                    InferenceFact::dt_shape(dtype_of(spec.dtype), spec.shape.clone()),
                )
                .map_err(|e| model_err(path, e))?;
            ordered.push(spec.clone());
        }

        let outlets = model
            .output_outlets()
            .map_err(|e| model_err(path, e))?
            .to_vec();
        let labels: Vec<String> = outlets
            .iter()
            .map(|o| {
                model
                    .outlet_label(*o)
                    .map(str::to_string)
                    .unwrap_or_else(|| model.node(o.node).name.clone())
            })
            .collect();
        let Some(out_ix) = labels.iter().position(|l| *l == output.name) else {
            return Err(model_err(
                path,
                format!(
                    "output `{}` not in the model's outputs {labels:?}",
                    output.name
                ),
            ));
        };
        let fact = model
            .outlet_fact(outlets[out_ix])
            .map_err(|e| model_err(path, e))?;
        check_fact("output", fact, output).map_err(|m| model_err(path, m))?;
        // Only the policy's output is computed (e.g. a value head exported alongside is pruned).
        model
            .select_output_outlets(&[outlets[out_ix]])
            .map_err(|e| model_err(path, e))?;

        let typed = model.into_optimized().map_err(|e| {
            model_err(
                path,
                format!("cannot optimise for the manifest shapes: {e:#}"),
            )
        })?;
        let (typed, _) = crate::onnx_ops::rewrite_reductions(typed)
            .map_err(|e| model_err(path, format!("cannot rewrite the plan: {e:#}")))?;
        let out_fact = typed.output_fact(0).map_err(|e| model_err(path, e))?;
        let shape = out_fact.shape.as_concrete().map(|s| s.to_vec());
        if shape.as_deref() != Some(&output.shape[..])
            || out_fact.datum_type != dtype_of(output.dtype)
        {
            return Err(model_err(
                path,
                format!(
                    "output `{}` computes {:?} {:?} for the manifest's inputs, manifest says {:?} {:?}",
                    output.name, out_fact.datum_type, shape, output.dtype, output.shape
                ),
            ));
        }
        let plan: Plan = typed.into_runnable().map_err(|e| model_err(path, e))?;
        let state = plan.spawn().map_err(|e| model_err(path, e))?;
        let inputs = ordered
            .into_iter()
            .map(|s| {
                let t = Tensor::zero::<f32>(&s.shape).map_err(|e| model_err(path, e))?;
                Ok((s, Arc::new(t)))
            })
            .collect::<Result<Vec<_>, PolicyError>>()?;
        Ok(OnnxModel {
            state,
            inputs,
            output: output.clone(),
            out_buf: vec![0.0; output.len()],
            reallocations: 0,
        })
    }

    /// Input specs in the model's order.
    pub fn inputs(&self) -> impl Iterator<Item = &InputSpec> {
        self.inputs.iter().map(|(s, _)| s)
    }

    pub fn last_output(&self) -> &[f32] {
        &self.out_buf
    }

    /// Fills every input with `fill(spec, buffer)`, runs the plan, returns the output values.
    pub fn run(
        &mut self,
        mut fill: impl FnMut(&InputSpec, &mut [f32]) -> Result<(), PolicyError>,
    ) -> Result<&[f32], PolicyError> {
        let mut values = TVec::with_capacity(self.inputs.len());
        for (spec, buf) in self.inputs.iter_mut() {
            if Arc::get_mut(buf).is_none() {
                *buf = Arc::new(buf.as_ref().clone());
                self.reallocations += 1;
            }
            let t = Arc::get_mut(buf)
                .ok_or_else(|| PolicyError::Internal("input buffer is shared".into()))?;
            let mut view = t
                .try_as_plain_ram_mut()
                .map_err(|e| PolicyError::Internal(format!("{e}")))?;
            let slice = view
                .as_slice_mut::<f32>()
                .map_err(|e| PolicyError::Internal(format!("{e}")))?;
            fill(spec, slice)?;
            values.push(TValue::from_const(buf.clone()));
        }
        let out = self
            .state
            .run(values)
            .map_err(|e| PolicyError::Inference(format!("{e:#}")))?;
        let first = out
            .first()
            .ok_or_else(|| PolicyError::Inference("model returned no output".into()))?;
        let vals = first
            .try_as_plain_ram()
            .and_then(|v| v.as_slice::<f32>())
            .map_err(|e| PolicyError::Inference(format!("{e}")))?;
        if vals.len() != self.output.len() {
            return Err(PolicyError::Inference(format!(
                "output has {} values, expected {}",
                vals.len(),
                self.output.len()
            )));
        }
        self.out_buf.copy_from_slice(vals);
        Ok(&self.out_buf)
    }
}
