//! The decompositions every analysis uses, from faer and nalgebra: a complex LU with partial
//! pivoting that factors a new matrix in place without allocating (one per frequency), an
//! estimate of the 1-norm of its inverse, and the eigen-decomposition of a real matrix checked
//! by its residual.

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::perm::PermRef;
use faer::{Conj, MatMut, MatRef, Par};
use nalgebra::DMatrix;
use num_complex::Complex64;

/// Why a decomposition failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DecompositionError {
    /// The eigenvalue iteration did not converge or returned non-finite values.
    #[error("the eigen-decomposition did not converge")]
    NoConvergence,
}

/// LU factors P·A = L·U of a complex n × n matrix, refactored in place for each new matrix.
/// Work space is allocated once, so a frequency sweep allocates nothing per frequency.
pub(crate) struct ComplexLu {
    n: usize,
    /// The factors, column-major: L below the diagonal (unit diagonal implied), U on and above.
    factors: Vec<Complex64>,
    forward: Vec<usize>,
    inverse: Vec<usize>,
    memory: MemBuffer,
    /// Most right-hand-side columns the work space holds.
    columns: usize,
}

impl ComplexLu {
    /// Work space for n × n matrices and right-hand sides of up to `columns` columns.
    pub(crate) fn new(n: usize, columns: usize) -> ComplexLu {
        ComplexLu {
            n,
            factors: vec![Complex64::default(); n * n],
            forward: vec![0; n],
            inverse: vec![0; n],
            memory: MemBuffer::new(Self::scratch(n, columns)),
            columns,
        }
    }

    fn scratch(n: usize, columns: usize) -> StackReq {
        StackReq::any_of(&[
            factor::lu_in_place_scratch::<usize, Complex64>(n, n, Par::Seq, Default::default()),
            solve::solve_in_place_scratch::<usize, Complex64>(n, columns.max(1), Par::Seq),
            solve::solve_transpose_in_place_scratch::<usize, Complex64>(
                n,
                columns.max(1),
                Par::Seq,
            ),
        ])
    }

    /// Factors the matrix with entries `entry(i, j)`. Returns false when it is numerically
    /// singular: a pivot of modulus at most n·ε·max|a_ij|, so that a solution would be
    /// rounding noise.
    pub(crate) fn factor(&mut self, mut entry: impl FnMut(usize, usize) -> Complex64) -> bool {
        let n = self.n;
        let mut scale: f64 = 0.0;
        for j in 0..n {
            for i in 0..n {
                let a = entry(i, j);
                scale = scale.max(a.norm());
                self.factors[j * n + i] = a;
            }
        }
        let matrix = MatMut::from_column_major_slice_mut(&mut self.factors, n, n);
        factor::lu_in_place(
            matrix,
            &mut self.forward,
            &mut self.inverse,
            Par::Seq,
            MemStack::new(&mut self.memory),
            Default::default(),
        );
        let threshold = n as f64 * f64::EPSILON * scale;
        // A NaN pivot fails the comparison too.
        (0..n).all(|i| self.factors[i * n + i].norm() > threshold)
    }

    /// Solves A·X = B in place of B (n × `columns`, column-major).
    pub(crate) fn solve_in_place(&mut self, b: &mut [Complex64], columns: usize) {
        self.reserve(columns);
        let n = self.n;
        let factors = MatRef::from_column_major_slice(&self.factors, n, n);
        let perm = PermRef::new_checked(&self.forward, &self.inverse, n);
        let rhs = MatMut::from_column_major_slice_mut(b, n, columns);
        solve::solve_in_place(
            factors,
            factors,
            perm,
            rhs,
            Par::Seq,
            MemStack::new(&mut self.memory),
        );
    }

    /// Solves Aᴴ·X = B in place of B (n × `columns`, column-major).
    pub(crate) fn solve_adjoint_in_place(&mut self, b: &mut [Complex64], columns: usize) {
        self.reserve(columns);
        let n = self.n;
        let factors = MatRef::from_column_major_slice(&self.factors, n, n);
        let perm = PermRef::new_checked(&self.forward, &self.inverse, n);
        let rhs = MatMut::from_column_major_slice_mut(b, n, columns);
        solve::solve_transpose_in_place_with_conj(
            factors,
            factors,
            perm,
            Conj::Yes,
            rhs,
            Par::Seq,
            MemStack::new(&mut self.memory),
        );
    }

    /// Grows the work space for `columns` right-hand sides (only the first time they are more).
    fn reserve(&mut self, columns: usize) {
        if columns > self.columns {
            self.memory = MemBuffer::new(Self::scratch(self.n, columns));
            self.columns = columns;
        }
    }

    /// An estimate of ‖A⁻¹‖₁ from the factors, by Hager's method as refined by Higham
    /// (LAPACK's xLACON): a few solves with A and Aᴴ instead of forming A⁻¹. It is a lower bound,
    /// in practice within a small factor of the true norm. faer has no condition estimator.
    pub(crate) fn inverse_one_norm_estimate(&mut self) -> f64 {
        let n = self.n;
        if n == 0 {
            return 0.0;
        }
        let mut x = vec![Complex64::new(1.0 / n as f64, 0.0); n];
        let mut estimate = 0.0;
        for iteration in 0..5 {
            let mut y = x.clone();
            self.solve_in_place(&mut y, 1);
            let norm: f64 = y.iter().map(|v| v.norm()).sum();
            if iteration > 0 && norm <= estimate {
                break;
            }
            estimate = norm;
            let mut z: Vec<Complex64> = y
                .iter()
                .map(|v| {
                    if v.norm() > 0.0 {
                        v / v.norm()
                    } else {
                        Complex64::new(1.0, 0.0)
                    }
                })
                .collect();
            self.solve_adjoint_in_place(&mut z, 1);
            let (j, largest) = z
                .iter()
                .enumerate()
                .map(|(j, v)| (j, v.norm()))
                .fold((0, 0.0), |best, c| if c.1 > best.1 { c } else { best });
            let current: f64 = z.iter().zip(&x).map(|(z, x)| (z.conj() * x).re).sum();
            if iteration > 0 && largest <= current {
                break;
            }
            x.fill(Complex64::new(0.0, 0.0));
            x[j] = Complex64::new(1.0, 0.0);
        }
        estimate
    }
}

/// The largest column sum of moduli, ‖X‖₁.
pub(crate) fn one_norm(x: &DMatrix<Complex64>) -> f64 {
    x.column_iter()
        .map(|col| col.iter().map(|v| v.norm()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// The eigen-decomposition A·Φ = Φ·diag(λ) of a real square matrix.
#[derive(Clone, Debug, PartialEq)]
pub struct Eigen {
    /// The eigenvalues; complex ones come in adjacent, exactly conjugate pairs.
    pub values: Vec<Complex64>,
    /// The right eigenvectors as columns, each of unit Euclidean norm.
    pub vectors: DMatrix<Complex64>,
    /// The relative residual ‖A·Φ − Φ·Λ‖_F / (‖A‖_F·√m) of the m unit-norm eigenvectors: how
    /// far the decomposition is from exact, to compare with ε.
    pub residual: f64,
}

/// The eigenvalues and right eigenvectors of `a`, by faer, with their residual.
pub fn eigen(a: &DMatrix<f64>) -> Result<Eigen, DecompositionError> {
    let size = a.nrows();
    let a_faer = MatRef::from_column_major_slice(a.as_slice(), size, a.ncols());
    let eigen = faer::linalg::solvers::Eigen::new_from_real(a_faer)
        .map_err(|_| DecompositionError::NoConvergence)?;
    let u = eigen.U();
    let s = eigen.S().column_vector();
    let values: Vec<Complex64> = (0..size).map(|j| s[j]).collect();
    let vectors = DMatrix::from_fn(size, size, |i, j| u[(i, j)]);
    if values.iter().any(|v| !v.is_finite()) || vectors.iter().any(|v| !v.is_finite()) {
        return Err(DecompositionError::NoConvergence);
    }
    let complex_a = a.map(|x| Complex64::new(x, 0.0));
    let mut defect = &complex_a * &vectors;
    for (j, lambda) in values.iter().enumerate() {
        for i in 0..size {
            defect[(i, j)] -= vectors[(i, j)] * lambda;
        }
    }
    let scale = a.norm() * (size.max(1) as f64).sqrt();
    let residual = if scale > 0.0 {
        defect.norm() / scale
    } else {
        0.0
    };
    Ok(Eigen {
        values,
        vectors,
        residual,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lu_solves_and_adjoint_solves_and_refuses_singular_matrices() {
        let a = [
            [Complex64::new(2.0, 1.0), Complex64::new(0.5, 0.0)],
            [Complex64::new(-1.0, 0.0), Complex64::new(3.0, -2.0)],
        ];
        let mut lu = ComplexLu::new(2, 1);
        assert!(lu.factor(|i, j| a[i][j]));
        let x = [Complex64::new(1.0, -1.0), Complex64::new(0.25, 2.0)];
        let mut b: Vec<Complex64> = (0..2).map(|i| a[i][0] * x[0] + a[i][1] * x[1]).collect();
        lu.solve_in_place(&mut b, 1);
        for i in 0..2 {
            assert!((b[i] - x[i]).norm() < 1e-14, "{b:?}");
        }
        let mut c: Vec<Complex64> = (0..2)
            .map(|j| a[0][j].conj() * x[0] + a[1][j].conj() * x[1])
            .collect();
        lu.solve_adjoint_in_place(&mut c, 1);
        for i in 0..2 {
            assert!((c[i] - x[i]).norm() < 1e-14, "{c:?}");
        }
        // ‖A⁻¹‖₁ of a diagonal matrix is its largest 1/|a_ii|.
        assert!(lu.factor(|i, j| if i == j {
            Complex64::new([4.0, 0.5][i], 0.0)
        } else {
            Complex64::default()
        }));
        assert!((lu.inverse_one_norm_estimate() - 2.0).abs() < 1e-14);
        assert!(!lu.factor(|i, _| Complex64::new(i as f64 + 1.0, 0.0)));
        assert!(!lu.factor(|_, _| Complex64::new(f64::NAN, 0.0)));
        // More right-hand sides than reserved grow the work space.
        assert!(lu.factor(|i, j| a[i][j]));
        let mut many = vec![Complex64::new(1.0, 0.0); 2 * 7];
        lu.solve_in_place(&mut many, 7);
        assert!(many.iter().all(|v| v.is_finite()));
    }

    #[test]
    fn eigen_decomposition_has_a_small_residual() {
        let a = DMatrix::from_row_slice(3, 3, &[0.0, 1.0, 0.0, -4.0, -0.4, 1.0, 0.5, 0.0, -2.0]);
        let e = eigen(&a).unwrap();
        assert!(e.residual < 1e-14, "residual {}", e.residual);
        let trace: Complex64 = e.values.iter().sum();
        assert!((trace.re + 2.4).abs() < 1e-12 && trace.im.abs() < 1e-12);
    }
}
