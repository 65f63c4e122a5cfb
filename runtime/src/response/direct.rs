//! The direct solve, one frequency at a time: D(ω) = K − ω²M + iωC factored by a dense complex
//! LU, O(n³) per frequency, and the coordinate responses q_e = D⁻¹·F_e to a unit profile of each
//! excitation, F_e = Σ_{k∈e} w_k·(Ku_k + iωCu_k)·e^{−iωτ_k}. The reference of the faster
//! solves, and the base of the exact parameter derivatives, which solve more right-hand sides
//! with the same factors.

use std::f64::consts::PI;

use num_complex::Complex64;

use super::error::ResponseError;
use super::values::Responses;
use crate::geometry::InputGeometry;
use crate::linalg::ComplexLu;
use crate::model::Matrices;

/// D(ω) factored at one frequency, and q_e for every excitation.
pub(crate) struct DirectSolve<'a> {
    matrices: &'a Matrices,
    geometry: &'a InputGeometry,
    lu: ComplexLu,
    /// q_e for the excitations, n × excitations, column-major.
    q: Vec<Complex64>,
}

impl<'a> DirectSolve<'a> {
    pub(crate) fn new(matrices: &'a Matrices, geometry: &'a InputGeometry) -> DirectSolve<'a> {
        let (n, excitations) = (matrices.m.nrows(), geometry.excitations().len());
        DirectSolve {
            matrices,
            geometry,
            lu: ComplexLu::new(n, excitations),
            q: vec![Complex64::default(); n * excitations],
        }
    }

    /// Factors D(2πf) and solves for every q_e.
    pub(crate) fn solve(&mut self, frequency: f64) -> Result<(), ResponseError> {
        let m = self.matrices;
        let n = m.m.nrows();
        let w = 2.0 * PI * frequency;
        let iw = Complex64::new(0.0, w);
        if !self
            .lu
            .factor(|i, j| Complex64::new(m.k[(i, j)] - w * w * m.m[(i, j)], w * m.c[(i, j)]))
        {
            return Err(ResponseError::Singular { frequency });
        }
        self.q.fill(Complex64::default());
        let excitations = self.geometry.excitations();
        for (g, excitation) in excitations.iter().enumerate() {
            for &(k, w) in &excitation.inputs {
                let p = self.geometry.phase(k, frequency) * w;
                for i in 0..n {
                    self.q[g * n + i] += (m.ku[(i, k)] + iw * m.cu[(i, k)]) * p;
                }
            }
        }
        self.lu.solve_in_place(&mut self.q, excitations.len());
        Ok(())
    }

    /// q_e of excitation `e` at the frequency last solved.
    pub(crate) fn coordinates(&self, e: usize) -> &[Complex64] {
        let n = self.matrices.m.nrows();
        &self.q[e * n..(e + 1) * n]
    }

    /// D⁻¹·B in place of B (n × `columns`, column-major), with the factors of the frequency
    /// last solved.
    pub(crate) fn solve_more(&mut self, b: &mut [Complex64], columns: usize) {
        self.lu.solve_in_place(b, columns);
    }
}

/// The responses of a subsystem by the direct solve at every frequency.
pub(super) fn direct_responses(
    matrices: &Matrices,
    geometry: &InputGeometry,
    frequencies: &[f64],
    outputs: usize,
) -> Result<Responses, ResponseError> {
    let n = matrices.m.nrows();
    let mut solve = DirectSolve::new(matrices, geometry);
    let mut out = Responses::zeros(geometry.components(), frequencies.len(), outputs);
    for (i, &f) in frequencies.iter().enumerate() {
        solve.solve(f)?;
        for e in 0..geometry.excitations().len() {
            let q = solve.coordinates(e);
            for o in 0..outputs {
                let y: Complex64 = (0..n).map(|c| q[c] * matrices.co[(o, c)]).sum();
                out.add_at(e, o, i, y.re, y.im);
            }
        }
    }
    Ok(out)
}
