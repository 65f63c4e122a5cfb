//! The direct solve, one frequency at a time: D(ω) = K − ω²M + iωC factored by a dense complex
//! LU, O(n³) per frequency, and the coordinate responses q_e = D⁻¹·F_e to a unit profile of each
//! excitation, F_e = Σ_{k∈e} w_k·(Ku_k + iωCu_k)·e^{−iωτ_k}. The reference of the faster
//! solves, and the base of the exact parameter derivatives, which solve more right-hand sides
//! with the same factors. Where D is block diagonal (the subsystems that M, C and K couple), each
//! block is factored and solved on its own: the same solution, at the cost of the blocks.

use std::f64::consts::PI;

use num_complex::Complex64;

use super::error::ResponseError;
use super::values::Responses;
use crate::geometry::InputGeometry;
use crate::linalg::ComplexLu;
use crate::model::Matrices;

/// One diagonal block of D: its coordinates, its factors, and room for its rows of the
/// right-hand sides.
struct FactoredBlock {
    coordinates: Vec<usize>,
    lu: ComplexLu,
    rows: Vec<Complex64>,
}

/// D(ω) factored at one frequency, block by block, and q_e for every excitation.
pub(crate) struct DirectSolve<'a> {
    matrices: &'a Matrices,
    geometry: &'a InputGeometry,
    blocks: Vec<FactoredBlock>,
    /// q_e for the excitations, n × excitations, column-major.
    q: Vec<Complex64>,
}

impl<'a> DirectSolve<'a> {
    /// The solve of the whole of D as one block.
    pub(crate) fn new(matrices: &'a Matrices, geometry: &'a InputGeometry) -> DirectSolve<'a> {
        let n = matrices.m.nrows();
        DirectSolve::blocked(matrices, geometry, vec![(0..n).collect()], 0)
    }

    /// The solve of D in the diagonal `blocks` (each a list of coordinates; together every
    /// coordinate once, and no entry of M, C or K between two), with room for `columns`
    /// right-hand sides at once (at least the excitations; [`DirectSolve::solve_more`]).
    pub(crate) fn blocked(
        matrices: &'a Matrices,
        geometry: &'a InputGeometry,
        blocks: Vec<Vec<usize>>,
        columns: usize,
    ) -> DirectSolve<'a> {
        let (n, excitations) = (matrices.m.nrows(), geometry.excitations().len());
        let columns = columns.max(excitations);
        DirectSolve {
            matrices,
            geometry,
            blocks: blocks
                .into_iter()
                .map(|coordinates| FactoredBlock {
                    lu: ComplexLu::new(coordinates.len(), columns),
                    rows: vec![Complex64::default(); coordinates.len() * columns],
                    coordinates,
                })
                .collect(),
            q: vec![Complex64::default(); n * excitations],
        }
    }

    /// Factors D(2πf) and solves for every q_e.
    pub(crate) fn solve(&mut self, frequency: f64) -> Result<(), ResponseError> {
        let m = self.matrices;
        let n = m.m.nrows();
        let w = 2.0 * PI * frequency;
        let iw = Complex64::new(0.0, w);
        for block in &mut self.blocks {
            let c = &block.coordinates;
            let entry = |i: usize, j: usize| {
                let (i, j) = (c[i], c[j]);
                Complex64::new(m.k[(i, j)] - w * w * m.m[(i, j)], w * m.c[(i, j)])
            };
            if !block.lu.factor(entry) {
                return Err(ResponseError::Singular { frequency });
            }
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
        let columns = excitations.len();
        solve_blocks(&mut self.blocks, &mut self.q, n, columns);
        Ok(())
    }

    /// q_e of excitation `e` at the frequency last solved.
    pub(crate) fn coordinates(&self, e: usize) -> &[Complex64] {
        let n = self.matrices.m.nrows();
        &self.q[e * n..(e + 1) * n]
    }

    /// D⁻¹·B in place of B (n × `columns`, column-major, `columns` at most what
    /// [`DirectSolve::blocked`] made room for), with the factors of the frequency last solved.
    pub(crate) fn solve_more(&mut self, b: &mut [Complex64], columns: usize) {
        let n = self.matrices.m.nrows();
        solve_blocks(&mut self.blocks, b, n, columns);
    }
}

/// D⁻¹·B in place of B (n × `columns`, column-major), block by block: each block's rows of B
/// gathered, solved with its factors and put back.
fn solve_blocks(blocks: &mut [FactoredBlock], b: &mut [Complex64], n: usize, columns: usize) {
    debug_assert!(b.len() >= n * columns, "fewer right-hand sides than said");
    if let [block] = blocks
        && block.coordinates.len() == n
    {
        // One block of every coordinate, in order: solved in place.
        block.lu.solve_in_place(b, columns);
        return;
    }
    for block in blocks {
        let size = block.coordinates.len();
        // Room for more columns than were reserved, where a caller asks for them.
        if block.rows.len() < size * columns {
            block.rows.resize(size * columns, Complex64::default());
        }
        let rows = &mut block.rows[..size * columns];
        for c in 0..columns {
            for (r, &i) in block.coordinates.iter().enumerate() {
                rows[c * size + r] = b[c * n + i];
            }
        }
        block.lu.solve_in_place(rows, columns);
        for c in 0..columns {
            for (r, &i) in block.coordinates.iter().enumerate() {
                b[c * n + i] = rows[c * size + r];
            }
        }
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
