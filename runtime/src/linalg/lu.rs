//! A complex LU with partial pivoting, P·A = L·U, that factors a new matrix in place without
//! allocating (one per frequency of a sweep), its solves with A and Aᴴ, and an estimate of the
//! 1-norm of its inverse, for the condition of a modal basis.

use nalgebra::DMatrix;
use num_complex::Complex64;

use super::kernels::{self, Workspace};

/// LU factors P·A = L·U of a complex n × n matrix, refactored in place for each new matrix.
/// Work space is allocated once, so a frequency sweep allocates nothing per frequency.
pub(crate) struct ComplexLu {
    n: usize,
    /// The factors, column-major: L below the diagonal (unit diagonal implied), U on and above.
    factors: Vec<Complex64>,
    forward: Vec<usize>,
    inverse: Vec<usize>,
    workspace: Workspace,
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
            workspace: Workspace::new(n, columns),
            columns,
        }
    }

    /// Factors the matrix with entries `entry(i, j)`. Returns false when it is numerically
    /// singular: a pivot of modulus at most n·ε·max|a_ij|, so that a solution would be
    /// rounding noise.
    pub(crate) fn factor(&mut self, mut entry: impl FnMut(usize, usize) -> Complex64) -> bool {
        let n = self.n;
        // The largest |a_ij|, from the largest |a_ij|² (a square root once, not a hypot per
        // entry: the entries are far from overflowing their squares).
        let mut scale: f64 = 0.0;
        for j in 0..n {
            for i in 0..n {
                let a = entry(i, j);
                scale = scale.max(a.norm_sqr());
                self.factors[j * n + i] = a;
            }
        }
        let scale = scale.sqrt();
        kernels::lu_factor(
            &mut self.factors,
            n,
            &mut self.forward,
            &mut self.inverse,
            &mut self.workspace,
        );
        let threshold = n as f64 * f64::EPSILON * scale;
        // A NaN pivot fails the comparison too.
        (0..n).all(|i| self.factors[i * n + i].norm() > threshold)
    }

    /// Solves A·X = B in place of B (n × `columns`, column-major).
    pub(crate) fn solve_in_place(&mut self, b: &mut [Complex64], columns: usize) {
        self.solve(b, columns, false);
    }

    /// Solves Aᴴ·X = B in place of B (n × `columns`, column-major).
    pub(crate) fn solve_adjoint_in_place(&mut self, b: &mut [Complex64], columns: usize) {
        self.solve(b, columns, true);
    }

    fn solve(&mut self, b: &mut [Complex64], columns: usize, adjoint: bool) {
        // The work space grows for more right-hand sides (only the first time they are more).
        if columns > self.columns {
            self.workspace = Workspace::new(self.n, columns);
            self.columns = columns;
        }
        kernels::lu_solve(
            &self.factors,
            self.n,
            (&self.forward, &self.inverse),
            b,
            columns,
            adjoint,
            &mut self.workspace,
        );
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
}
