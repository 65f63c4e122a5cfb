//! The solve on the Hessenberg form of a subsystem's state matrix, where its modal basis is
//! refused: O(n²) per frequency and excitation, as backward stable as a dense LU (Laub's
//! method).

use std::f64::consts::PI;

use nalgebra::DMatrix;
use num_complex::Complex64;

use super::error::ResponseError;
use super::values::Responses;
use crate::first_order::{SingularMass, input_matrices, state_matrix};
use crate::geometry::{InputGeometry, columns_by_delay};
use crate::linalg::{Hessenberg, HessenbergLu};
use crate::subsystem::Subsystem;

/// The solve on the Hessenberg form of a subsystem's state matrix, where its modal basis is
/// refused: A = Q·H·Qᵀ once (Q orthogonal, so nothing is amplified), then at each frequency
/// (H − iωI)·z_e = −Qᵀ·b_e(ω) by elimination between neighbouring rows, and y_e = Co·Q_q·z_e
/// with Q_q the coordinate rows of Q (Laub's method). O(n²) per frequency and excitation, where
/// a dense LU is O(n³), and as backward stable.
#[derive(Clone, Debug)]
pub(super) struct HessenbergSweep {
    h: DMatrix<f64>,
    /// Qᵀ·[0; M⁻¹·Ku] and Qᵀ·[0; M⁻¹·Cu], 2n × inputs: the state equation's inputs.
    qt_b0: DMatrix<f64>,
    qt_b1: DMatrix<f64>,
    /// (Co·Q_q)ᵀ, 2n × outputs: an output's row is one column, along memory.
    co_q: DMatrix<f64>,
    /// For each excitation, its inputs in the subsystem with their weights.
    groups: Vec<Vec<(usize, f64)>>,
    outputs: Vec<usize>,
}

impl HessenbergSweep {
    pub(super) fn new(
        subsystem: &Subsystem,
        geometry: &InputGeometry,
    ) -> Result<HessenbergSweep, SingularMass> {
        let matrices = &subsystem.matrices;
        let n = matrices.m.nrows();
        let form = Hessenberg::of(&state_matrix(matrices)?);
        let (minv_ku, minv_cu) = input_matrices(matrices)?;
        let lower = |b: DMatrix<f64>| {
            let mut state = DMatrix::zeros(2 * n, b.ncols());
            state.rows_mut(n, n).copy_from(&b);
            form.q.tr_mul(&state)
        };
        let (qt_b0, qt_b1) = (lower(minv_ku), lower(minv_cu));
        let groups = geometry
            .excitations()
            .iter()
            .map(|e| {
                columns_by_delay(subsystem, geometry, e)
                    .into_iter()
                    .flat_map(|(_, inputs)| inputs)
                    .collect()
            })
            .collect();
        Ok(HessenbergSweep {
            co_q: (&matrices.co * form.q.rows(0, n)).transpose(),
            h: form.h,
            qt_b0,
            qt_b1,
            groups,
            outputs: subsystem.outputs.clone(),
        })
    }

    pub(super) fn responses(
        &self,
        geometry: &InputGeometry,
        frequencies: &[f64],
        outputs: usize,
    ) -> Result<Responses, ResponseError> {
        let size = self.h.nrows();
        let mut out = Responses::zeros(geometry.components(), frequencies.len(), outputs);
        let mut lu = HessenbergLu::new(&self.h);
        let mut z = vec![Complex64::default(); size];
        for (i, &frequency) in frequencies.iter().enumerate() {
            let iw = Complex64::new(0.0, 2.0 * PI * frequency);
            if !lu.factor(iw) {
                return Err(ResponseError::Singular { frequency });
            }
            for (e, members) in self.groups.iter().enumerate() {
                if members.is_empty() {
                    continue;
                }
                z.fill(Complex64::default());
                for &(k, w) in members {
                    let p = -geometry.phase(k, frequency) * w;
                    let (b0, b1) = (self.qt_b0.column(k), self.qt_b1.column(k));
                    for (j, v) in z.iter_mut().enumerate() {
                        *v += (b0[j] + iw * b1[j]) * p;
                    }
                }
                lu.solve(&mut z);
                for &o in &self.outputs {
                    let row = self.co_q.column(o);
                    let y: Complex64 = z.iter().zip(row.iter()).map(|(z, c)| z * c).sum();
                    out.add_at(e, o, i, y.re, y.im);
                }
            }
        }
        Ok(out)
    }
}
