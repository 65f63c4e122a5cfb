//! The first-order form of M·q̈ + C·q̇ + K·q = Ku·u + Cu·u̇ in the state x = [q; q̇]:
//! ẋ = A·x + B₀·u + B₁·u̇ with A = [[0, I], [−M⁻¹K, −M⁻¹C]], B₀ = [0; M⁻¹Ku] and
//! B₁ = [0; M⁻¹Cu], from one LU factorisation of the mass matrix, which is refused when M is
//! singular (a coordinate without independent inertia).

use nalgebra::{DMatrix, Dyn, LU};

use crate::model::Matrices;

/// The mass matrix is (numerically) singular, so the first-order system does not exist.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("the mass matrix is singular (coordinate {coordinate} has no independent inertia)")]
pub struct SingularMass {
    /// The row of the first pivot found zero.
    pub coordinate: usize,
}

/// Factors M = P·L·U, failing when a pivot is at most n·ε·max|M_ij|.
fn mass_lu(m: &DMatrix<f64>) -> Result<LU<f64, Dyn, Dyn>, SingularMass> {
    let n = m.nrows();
    let threshold = n as f64 * f64::EPSILON * m.amax();
    let lu = m.clone().lu();
    let u = lu.u();
    match (0..n).find(|&i| u[(i, i)].abs() <= threshold || u[(i, i)].is_nan()) {
        Some(coordinate) => Err(SingularMass { coordinate }),
        None => Ok(lu),
    }
}

/// Checks that the mass matrix of checked `matrices` can be inverted.
pub(crate) fn check_mass(matrices: &Matrices) -> Result<(), SingularMass> {
    mass_lu(&matrices.m).map(|_| ())
}

/// M⁻¹·X for each of `xs`.
fn mass_solve<const N: usize>(
    matrices: &Matrices,
    xs: [&DMatrix<f64>; N],
) -> Result<[DMatrix<f64>; N], SingularMass> {
    let lu = mass_lu(&matrices.m)?;
    // The pivots were checked, so a solve cannot fail; a failure is reported as singular.
    let singular = SingularMass { coordinate: 0 };
    let mut out = Vec::with_capacity(N);
    for x in xs {
        out.push(lu.solve(x).ok_or(singular)?);
    }
    out.try_into().map_err(|_| singular)
}

/// The state matrix A = [[0, I], [−M⁻¹K, −M⁻¹C]] (2n × 2n, 1/s and 1/s²) of checked `matrices`.
pub(crate) fn state_matrix(matrices: &Matrices) -> Result<DMatrix<f64>, SingularMass> {
    let n = matrices.m.nrows();
    let [minv_k, minv_c] = mass_solve(matrices, [&matrices.k, &matrices.c])?;
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n)).fill_with_identity();
    a.view_mut((n, 0), (n, n)).copy_from(&(-minv_k));
    a.view_mut((n, n), (n, n)).copy_from(&(-minv_c));
    Ok(a)
}

/// M⁻¹ of checked `matrices`.
pub(crate) fn mass_inverse(matrices: &Matrices) -> Result<DMatrix<f64>, SingularMass> {
    let n = matrices.m.nrows();
    let [inverse] = mass_solve(matrices, [&DMatrix::identity(n, n)])?;
    Ok(inverse)
}

/// (M⁻¹·Ku, M⁻¹·Cu), n × r each: the velocity rows of B₀ and B₁ of checked `matrices`.
pub(crate) fn input_matrices(
    matrices: &Matrices,
) -> Result<(DMatrix<f64>, DMatrix<f64>), SingularMass> {
    let [b0, b1] = mass_solve(matrices, [&matrices.ku, &matrices.cu])?;
    Ok((b0, b1))
}
