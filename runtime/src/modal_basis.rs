//! A subsystem in its modal basis: the first-order system ẋ = A·x + B₀·u + B₁·u̇ with
//! A = Φ·diag(λ)·Φ⁻¹ becomes one equation per mode, η̇_j = λ_j·η_j + (Φ⁻¹B₀·u + Φ⁻¹B₁·u̇)_j,
//! x = Φ·η. The basis is refused where it would lose the result's digits: an inexact
//! decomposition, or eigenvectors so ill-conditioned (a nearly defective state matrix, e.g. a
//! critically damped mode) that the modal result loses about log₁₀ of their condition number.
//! The frequency-response sweep and the exact simulation both work in it.

use nalgebra::DMatrix;
use num_complex::Complex64;

use crate::first_order::{SingularMass, input_matrices};
use crate::linalg::{ComplexLu, Eigen, one_norm};
use crate::subsystem::Subsystem;

/// A modal basis is refused when the 1-norm condition number ‖Φ‖₁·‖Φ⁻¹‖₁ of its eigenvectors
/// exceeds this.
pub const MAX_EIGENVECTOR_CONDITION: f64 = 1e8;

/// A modal basis is refused when the relative residual of its eigen-decomposition exceeds this.
pub const MAX_EIGEN_RESIDUAL: f64 = 1e-8;

/// One subsystem's modes: their eigenvalues, the projections of its inputs onto them and the
/// rows of its outputs over them. Accurate to about ε·cond(Φ) relative.
#[derive(Clone, Debug, PartialEq)]
pub struct ModalBasis {
    /// The eigenvalues λ_j, 1/s; complex ones in conjugate pairs.
    pub values: Vec<Complex64>,
    /// Φ⁻¹·B₀ and Φ⁻¹·B₁, modes × inputs (all the model's inputs).
    pub b0: DMatrix<Complex64>,
    pub b1: DMatrix<Complex64>,
    /// Co·Φ over the coordinate rows of Φ, outputs × modes (all the model's outputs): a mode's
    /// displacement at each output. Its velocity there is λ_j times it, since the velocity rows
    /// of an eigenvector of the first-order system are λ_j times its coordinate rows.
    pub co_q: DMatrix<Complex64>,
}

impl ModalBasis {
    /// The modal basis of `subsystem` from the eigen-decomposition of its state matrix; `None`
    /// where the decomposition's residual exceeds [`MAX_EIGEN_RESIDUAL`] or the eigenvectors'
    /// condition number [`MAX_EIGENVECTOR_CONDITION`].
    pub fn new(subsystem: &Subsystem, eigen: &Eigen) -> Result<Option<ModalBasis>, SingularMass> {
        let matrices = &subsystem.matrices;
        let (n, r) = (matrices.m.nrows(), matrices.ku.ncols());
        if eigen.residual > MAX_EIGEN_RESIDUAL {
            return Ok(None);
        }
        let phi = &eigen.vectors;
        let mut lu = ComplexLu::new(2 * n, 2 * r);
        if !lu.factor(|i, j| phi[(i, j)]) {
            return Ok(None);
        }
        let condition = one_norm(phi) * lu.inverse_one_norm_estimate();
        if condition.is_nan() || condition > MAX_EIGENVECTOR_CONDITION {
            return Ok(None);
        }
        let (minv_ku, minv_cu) = input_matrices(matrices)?;
        // Φ⁻¹·B₀ and Φ⁻¹·B₁ by one solve with the factors of Φ; B is zero in the q rows.
        let mut b = DMatrix::<Complex64>::zeros(2 * n, 2 * r);
        for i in 0..n {
            for k in 0..r {
                b[(n + i, k)] = Complex64::new(minv_ku[(i, k)], 0.0);
                b[(n + i, r + k)] = Complex64::new(minv_cu[(i, k)], 0.0);
            }
        }
        lu.solve_in_place(b.as_mut_slice(), 2 * r);
        let co = matrices.co.map(|x| Complex64::new(x, 0.0));
        Ok(Some(ModalBasis {
            values: eigen.values.clone(),
            b0: b.columns(0, r).into_owned(),
            b1: b.columns(r, r).into_owned(),
            co_q: &co * phi.rows(0, n),
        }))
    }

    /// The number of modes, 2n.
    pub fn size(&self) -> usize {
        self.values.len()
    }
}
