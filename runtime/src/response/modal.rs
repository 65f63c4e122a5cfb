//! Modal superposition of a subsystem's first-order system x = [q; q̇],
//! ẋ = A·x + B₀·u + B₁·u̇ with A = Φ·diag(λ)·Φ⁻¹ (see [`ModalBasis`]):
//! y_e(ω) = Σ_j (CoΦ)_j·g_ej(ω)/(iω − λ_j), g_ej = Σ_{k∈e} w_k·(Φ⁻¹(B₀ + iωB₁))_jk·e^{−iωτ_k},
//! one eigen-decomposition and then O(modes·(inputs + outputs)) per frequency. The Cu term
//! enters exactly, as u̇ = iω·u.

use std::f64::consts::PI;

use nalgebra::DMatrix;
use num_complex::Complex64;

use super::values::Responses;
use crate::geometry::{InputGeometry, columns_by_delay};
use crate::linalg::kernels::{self, Vectorised};
use crate::modal_basis::ModalBasis;
use crate::model::Component;
use crate::subsystem::Subsystem;

/// One decoupled subsystem driven by one excitation: its modes, the projections of the
/// excitation's inputs (summed, with their weights, over inputs of one delay) and of the outputs
/// it reaches. Parts are stored as separate real and imaginary
/// `f64`s, input-major (`[k·size + j]`) and output-major (`[slot·size + j]`), so the inner loops
/// over the modes j run over contiguous memory and vectorise.
#[derive(Clone, Debug)]
struct Block {
    /// The index of the excitation.
    excitation: usize,
    /// Re and Im of the eigenvalues λ_j.
    lambda_re: Vec<f64>,
    lambda_im: Vec<f64>,
    /// For each column of the block, the index of its delay in [`ModalSweep::delays`].
    delays: Vec<usize>,
    /// Re and Im of Σ_k w_k·(Φ⁻¹B₀)_jk and Σ_k w_k·(Φ⁻¹B₁)_jk over the inputs k of each delay.
    b0_re: Vec<f64>,
    b0_im: Vec<f64>,
    b1_re: Vec<f64>,
    b1_im: Vec<f64>,
    /// The outputs the block reaches, and Re and Im of their rows of Co·Φ.
    outputs: Vec<usize>,
    co_phi_re: Vec<f64>,
    co_phi_im: Vec<f64>,
}

impl Block {
    fn size(&self) -> usize {
        self.lambda_re.len()
    }
}

/// Modal superposition of a subsystem's first-order system x = [q; q̇],
/// ẋ = A·x + B₀·u + B₁·u̇ with A = Φ·diag(λ)·Φ⁻¹, B₀ = [0; M⁻¹Ku], B₁ = [0; M⁻¹Cu]:
/// y_e(ω) = Σ_j (CoΦ)_j·g_ej(ω)/(iω − λ_j), g_ej = Σ_{k∈e} w_k·(Φ⁻¹(B₀ + iωB₁))_jk·e^{−iωτ_k}.
/// The Cu term enters exactly, as u̇ = iω·u. Accurate to about ε·cond(Φ) relative.
#[derive(Clone, Debug)]
pub(super) struct ModalSweep {
    blocks: Vec<Block>,
    /// The distinct input delays τ, s: inputs at the same place share their phase factor.
    delays: Vec<f64>,
    basis: ModalBasis,
}

impl ModalSweep {
    /// The sweep of `subsystem` in its modal `basis`: the projections of each excitation's
    /// inputs, summed with their weights over inputs of one delay, and the rows of the outputs
    /// the subsystem reaches.
    pub(super) fn new(
        subsystem: &Subsystem,
        geometry: &InputGeometry,
        basis: ModalBasis,
    ) -> ModalSweep {
        let size = basis.size();
        let mut delays: Vec<f64> = Vec::new();
        let mut delay_index = |tau: f64| match delays.iter().position(|&t| t == tau) {
            Some(i) => i,
            None => {
                delays.push(tau);
                delays.len() - 1
            }
        };
        let mut blocks = Vec::new();
        for (e, excitation) in geometry.excitations().iter().enumerate() {
            let columns: Vec<(usize, Vec<(usize, f64)>)> =
                columns_by_delay(subsystem, geometry, excitation)
                    .into_iter()
                    .map(|(tau, inputs)| (delay_index(tau), inputs))
                    .collect();
            if columns.is_empty() {
                continue;
            }
            let gather = |b: &DMatrix<Complex64>, part: fn(&Complex64) -> f64| {
                columns
                    .iter()
                    .flat_map(|(_, inputs)| {
                        (0..size).map(move |j| {
                            let sum: Complex64 = inputs.iter().map(|&(k, w)| b[(j, k)] * w).sum();
                            part(&sum)
                        })
                    })
                    .collect()
            };
            let co_q = &basis.co_q;
            let rows = |part: fn(&Complex64) -> f64| {
                subsystem
                    .outputs
                    .iter()
                    .flat_map(|&y| (0..size).map(move |j| part(&co_q[(y, j)])))
                    .collect()
            };
            blocks.push(Block {
                excitation: e,
                lambda_re: basis.values.iter().map(|l| l.re).collect(),
                lambda_im: basis.values.iter().map(|l| l.im).collect(),
                delays: columns.iter().map(|(d, _)| *d).collect(),
                b0_re: gather(&basis.b0, |z| z.re),
                b0_im: gather(&basis.b0, |z| z.im),
                b1_re: gather(&basis.b1, |z| z.re),
                b1_im: gather(&basis.b1, |z| z.im),
                outputs: subsystem.outputs.clone(),
                co_phi_re: rows(|z| z.re),
                co_phi_im: rows(|z| z.im),
            });
        }
        ModalSweep {
            blocks,
            delays,
            basis,
        }
    }

    /// The subsystem's modal basis.
    pub(super) fn basis(&self) -> &ModalBasis {
        &self.basis
    }

    /// The responses of the model's `outputs` outputs at `frequencies`.
    pub(super) fn responses(
        &self,
        geometry: &InputGeometry,
        frequencies: &[f64],
        outputs: usize,
    ) -> Responses {
        // Compiled again for the SIMD features the processor has (AVX2 on current x86), chosen
        // at run time; the arithmetic and its order are the same on every path.
        kernels::vectorised(Kernel {
            sweep: self,
            components: geometry.components(),
            frequencies,
            outputs,
        })
    }

    #[inline(always)]
    fn responses_inline(
        &self,
        components: Vec<Component>,
        frequencies: &[f64],
        outputs: usize,
    ) -> Responses {
        let widest = self.blocks.iter().map(Block::size).max().unwrap_or(0);
        let reached = self
            .blocks
            .iter()
            .flat_map(|b| b.outputs.iter().map(|&o| (b.excitation, o)));
        let mut out = Responses::reaching(components, frequencies.len(), outputs, reached);
        // Scratch, allocated once per sweep: modal inputs g_j and modal responses η_j.
        let (mut g_re, mut g_im) = (vec![0.0; widest], vec![0.0; widest]);
        let (mut e_re, mut e_im) = (vec![0.0; widest], vec![0.0; widest]);
        let mut phases = vec![(0.0, 1.0); self.delays.len()];
        for (i, &f) in frequencies.iter().enumerate() {
            let omega = 2.0 * PI * f;
            for (p, &tau) in phases.iter_mut().zip(&self.delays) {
                *p = if tau == 0.0 {
                    (0.0, 1.0)
                } else {
                    (-omega * tau).sin_cos()
                };
            }
            for block in &self.blocks {
                let size = block.size();
                let (g_re, g_im) = (&mut g_re[..size], &mut g_im[..size]);
                let (e_re, e_im) = (&mut e_re[..size], &mut e_im[..size]);
                g_re.fill(0.0);
                g_im.fill(0.0);
                for (k, &delay) in block.delays.iter().enumerate() {
                    let (p_im, p_re) = phases[delay];
                    let columns = k * size..(k + 1) * size;
                    let b0_re = &block.b0_re[columns.clone()];
                    let b0_im = &block.b0_im[columns.clone()];
                    let b1_re = &block.b1_re[columns.clone()];
                    let b1_im = &block.b1_im[columns];
                    // Zipped iterators carry no bounds checks, so the loop vectorises.
                    let b0 = b0_re.iter().zip(b0_im);
                    let b1 = b1_re.iter().zip(b1_im);
                    let g = g_re.iter_mut().zip(g_im.iter_mut());
                    for ((g_re, g_im), ((b0_re, b0_im), (b1_re, b1_im))) in g.zip(b0.zip(b1)) {
                        // (b0 + iω·b1)·p
                        let a_re = b0_re - omega * b1_im;
                        let a_im = b0_im + omega * b1_re;
                        *g_re += a_re * p_re - a_im * p_im;
                        *g_im += a_re * p_im + a_im * p_re;
                    }
                }
                let lambda = block.lambda_re.iter().zip(&block.lambda_im);
                let g = g_re.iter().zip(g_im.iter());
                let e = e_re.iter_mut().zip(e_im.iter_mut());
                for ((e_re, e_im), ((g_re, g_im), (l_re, l_im))) in e.zip(g.zip(lambda)) {
                    // η = g/(iω − λ)
                    let d_re = -l_re;
                    let d_im = omega - l_im;
                    let inv = 1.0 / (d_re * d_re + d_im * d_im);
                    *e_re = (g_re * d_re + g_im * d_im) * inv;
                    *e_im = (g_im * d_re - g_re * d_im) * inv;
                }
                for (slot, &o) in block.outputs.iter().enumerate() {
                    let c_re = &block.co_phi_re[slot * size..(slot + 1) * size];
                    let c_im = &block.co_phi_im[slot * size..(slot + 1) * size];
                    let (re, im) = dot(c_re, c_im, e_re, e_im);
                    out.add_at(block.excitation, o, i, re, im);
                }
            }
        }
        out
    }
}

/// [`ModalSweep::responses`] as a kernel for the run-time SIMD dispatch.
struct Kernel<'a> {
    sweep: &'a ModalSweep,
    components: Vec<Component>,
    frequencies: &'a [f64],
    outputs: usize,
}

impl Vectorised for Kernel<'_> {
    type Output = Responses;

    #[inline(always)]
    fn run(self) -> Responses {
        self.sweep
            .responses_inline(self.components, self.frequencies, self.outputs)
    }
}

/// Σ_j c_j·e_j for complex vectors given as real and imaginary parts, with four partial sums so
/// the loop vectorises.
#[inline(always)]
fn dot(c_re: &[f64], c_im: &[f64], e_re: &[f64], e_im: &[f64]) -> (f64, f64) {
    let mut re = [0.0; 4];
    let mut im = [0.0; 4];
    let chunks = c_re
        .chunks_exact(4)
        .zip(c_im.chunks_exact(4))
        .zip(e_re.chunks_exact(4).zip(e_im.chunks_exact(4)));
    for ((c_re, c_im), (e_re, e_im)) in chunks {
        for l in 0..4 {
            re[l] += c_re[l] * e_re[l] - c_im[l] * e_im[l];
            im[l] += c_re[l] * e_im[l] + c_im[l] * e_re[l];
        }
    }
    let whole = c_re.len() - c_re.len() % 4;
    let tail = c_re[whole..]
        .iter()
        .zip(&c_im[whole..])
        .zip(e_re[whole..].iter().zip(&e_im[whole..]));
    for ((c_re, c_im), (e_re, e_im)) in tail {
        re[0] += c_re * e_re - c_im * e_im;
        im[0] += c_re * e_im + c_im * e_re;
    }
    (re.iter().sum(), im.iter().sum())
}
