//! Plan rewrites for what tract runs slowly in the models we ship.
//!
//! tract 0.23 evaluates `Reduce<Max>` one output element at a time, building an ndarray slice
//! for each: the PointNet's max over 256 points x 128 channels took 43 us of a 170 us step (the
//! four matmuls together take less than 120). [`LastAxisMax`] computes the same reduction over
//! the contiguous last axis in one pass.

use tract_onnx::prelude::*;
use tract_onnx::tract_core::internal::*;
use tract_onnx::tract_core::ops::nn::{Reduce, Reducer};

/// Max over the last axis of an f32 tensor (kept as size 1). A row holding a NaN gives NaN, so
/// a broken input cannot hide behind a larger value (the runner drops non-finite outputs).
#[derive(Debug, Clone, Hash, PartialEq, Eq)]
pub struct LastAxisMax;

impl Op for LastAxisMax {
    fn name(&self) -> StaticName {
        "LastAxisMax".into()
    }
    op_as_typed_op!();
}

impl EvalOp for LastAxisMax {
    op_out_of_plan!();

    fn eval(&self, _ctx: &EvalContext, inputs: TVec<TValue>) -> TractResult<TVec<TValue>> {
        let x = &inputs[0];
        let n = x.shape().last().copied().unwrap_or(0);
        ensure!(n > 0, "LastAxisMax over an empty axis");
        let mut shape: TVec<usize> = x.shape().into();
        if let Some(last) = shape.last_mut() {
            *last = 1;
        }
        let ram = x.try_as_plain_ram()?;
        let out: Vec<f32> = ram
            .as_slice::<f32>()?
            .chunks_exact(n)
            .map(row_max)
            .collect();
        Ok(tvec!(Tensor::from_shape(&shape, &out)?.into_tvalue()))
    }
}

impl TypedOp for LastAxisMax {
    fn output_facts(&self, inputs: &[&TypedFact]) -> TractResult<TVec<TypedFact>> {
        let mut shape = inputs[0].shape.to_tvec();
        if let Some(last) = shape.last_mut() {
            *last = 1.to_dim();
        }
        Ok(tvec!(f32::fact(shape)))
    }
    as_op!();
}

/// Max of a row, 16 lanes wide so that it vectorises (with AVX2 where the CPU has it).
pub fn row_max(row: &[f32]) -> f32 {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, checked just above.
        return unsafe { row_max_avx2(row) };
    }
    row_max_impl(row)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn row_max_avx2(row: &[f32]) -> f32 {
    row_max_impl(row)
}

#[inline(always)]
fn row_max_impl(row: &[f32]) -> f32 {
    const L: usize = 16;
    let mut acc = [f32::NEG_INFINITY; L];
    let mut nan = [false; L];
    let mut chunks = row.chunks_exact(L);
    for c in &mut chunks {
        for i in 0..L {
            acc[i] = if c[i] > acc[i] { c[i] } else { acc[i] };
            nan[i] |= c[i].is_nan();
        }
    }
    let mut any_nan = nan.iter().any(|&b| b);
    let mut m = f32::NEG_INFINITY;
    for &x in acc.iter().chain(chunks.remainder()) {
        any_nan |= x.is_nan();
        if x > m {
            m = x;
        }
    }
    if any_nan {
        f32::NAN
    } else {
        m
    }
}

/// Replaces every f32 `Reduce<Max>` over the (non-empty, concrete) last axis with
/// [`LastAxisMax`]; returns the model and how many it replaced.
pub fn rewrite_reductions(mut model: TypedModel) -> TractResult<(TypedModel, usize)> {
    let mut replaced = 0;
    for id in 0..model.nodes().len() {
        let node = model.node(id);
        let Some(reduce) = node.op_as::<Reduce>() else {
            continue;
        };
        let fact = model.outlet_fact(node.inputs[0])?;
        let rank = fact.rank();
        let last_known = fact
            .shape
            .as_concrete()
            .is_some_and(|s| s.last().is_some_and(|&n| n > 0));
        // `last_known` first: it implies rank > 0, so `rank - 1` cannot underflow.
        if last_known
            && reduce.reducer == Reducer::Max
            && reduce.axes.as_slice() == [rank - 1]
            && fact.datum_type == f32::datum_type()
        {
            let patch =
                TypedModelPatch::replace_single_op(&model, node, &node.inputs, LastAxisMax)?;
            patch.apply(&mut model)?;
            replaced += 1;
        }
    }
    Ok((model, replaced))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn row_max_matches_a_plain_fold_at_every_length() {
        let mut seed = 7u64;
        for n in 1..70 {
            let row: Vec<f32> = (0..n)
                .map(|_| {
                    seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1);
                    (seed >> 40) as f32 / 1e5 - 50.0
                })
                .collect();
            let want = row.iter().copied().fold(f32::NEG_INFINITY, f32::max);
            assert_eq!(row_max(&row), want, "length {n}");
        }
    }

    #[test]
    fn a_nan_anywhere_in_the_row_gives_nan() {
        for at in [0, 5, 15, 16, 31, 40] {
            let mut row = vec![1.0f32; 41];
            row[at] = f32::NAN;
            assert!(row_max(&row).is_nan(), "NaN at {at}");
        }
        assert_eq!(row_max(&[f32::NEG_INFINITY, -3.0]), -3.0);
    }

    /// The shipped student and the test fixture: the rewritten plan computes the same bits.
    #[test]
    fn rewritten_plans_give_the_same_output_bit_for_bit() {
        let root = twinloop_common::repo_root();
        let cases: [(&str, &[&[usize]]); 2] = [
            ("policies/student/policy.onnx", &[&[1, 256, 6], &[1, 24]]),
            (
                "tests/policy/fixtures/pointnet/policy.onnx",
                &[&[1, 4096, 6], &[1, 24], &[1, 3]],
            ),
        ];
        for (file, shapes) in cases {
            let mut m = tract_onnx::onnx().model_for_path(root.join(file)).unwrap();
            for (i, s) in shapes.iter().enumerate() {
                m.set_input_fact(i, f32::fact(*s).into()).unwrap();
            }
            let plain = m.into_optimized().unwrap();
            let (fast, n) = rewrite_reductions(plain.clone()).unwrap();
            assert_eq!(n, 1, "{file}: one max over points");
            let mut seed = 3u64;
            let inputs: TVec<TValue> = shapes
                .iter()
                .map(|s| {
                    let len = s.iter().product();
                    let v: Vec<f32> = (0..len)
                        .map(|_| {
                            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1);
                            (seed >> 40) as f32 / 16777216.0 - 0.5
                        })
                        .collect();
                    Tensor::from_shape(s, &v).unwrap().into_tvalue()
                })
                .collect();
            let run = |m: TypedModel| {
                let out = m.into_runnable().unwrap().run(inputs.clone()).unwrap();
                out[0]
                    .try_as_plain_ram()
                    .unwrap()
                    .as_slice::<f32>()
                    .unwrap()
                    .to_vec()
            };
            let (a, b) = (run(plain), run(fast));
            assert_eq!(
                a.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                b.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                "{file}"
            );
        }
    }
}
