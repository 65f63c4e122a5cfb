//! Exact derivatives of a vehicle's stability with respect to its parameters: of a simple
//! eigenvalue λ of `M q̈ + C q̇ + K q = 0` and of a mode's damping ratio, for an optimisation of
//! the suspension under a hunting constraint (the critical speed's derivative,
//! [`crate::critical_speed::derivatives`], is built on them).
//!
//! For the quadratic eigenproblem Q(λ)·φ = (λ²M + λC + K)·φ = 0 with the left vector ψ,
//! ψᴴ·Q(λ) = 0 (the singular vectors of Q(λ)'s zero singular value), a change of a parameter p moves a simple eigenvalue by
//! ∂λ/∂p = −ψᴴ(λ²∂M + λ∂C + ∂K)φ / ψᴴ(2λM + C)φ (the first-order perturbation of the
//! eigenvalue, as of the state matrix's ψᴴ(∂A/∂p)φ / ψᴴφ without forming ∂A). ∂M, ∂C and ∂K
//! are the generator's exact derivatives.

use nalgebra::DMatrix;
use num_complex::Complex64;

use crate::model::{MatrixKind, Model};

/// Why a derivative of the stability could not be formed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum StabilityError {
    /// The eigenvalue is repeated (or defective): its derivative is not one number.
    #[error(
        "the eigenvalue {lambda} is repeated or defective: its derivative with respect to a parameter is not defined"
    )]
    Repeated { lambda: Complex64 },
    /// The growth rate does not change with speed at the critical speed: the crossing is
    /// tangent, and the critical speed's derivative is not finite.
    #[error(
        "the critical mode's growth rate does not change with speed there (∂Re λ/∂V = {rate:e}): the critical speed has no finite derivative"
    )]
    Tangent { rate: f64 },
}

/// How far above rounding the second-smallest singular value of Q(λ) must be, relative to the
/// largest, for λ to count as simple: below it, Q(λ) has two null directions, and λ is repeated
/// (two identical bogies' pitch) or nearly so.
const SIMPLE: f64 = 1e-9;

/// ∂λ/∂p of the simple eigenvalue `lambda` of `model`'s matrices, for each parameter index of
/// `parameters`, 1/s per unit of the parameter (SI).
pub fn eigenvalue_derivatives(
    model: &Model,
    lambda: Complex64,
    parameters: &[usize],
) -> Result<Vec<Complex64>, StabilityError> {
    let matrices = model.matrices();
    let complex = |m: &DMatrix<f64>| m.map(|v| Complex64::new(v, 0.0));
    let (m, c, k) = (
        complex(&matrices.m),
        complex(&matrices.c),
        complex(&matrices.k),
    );
    // φ and ψ are the right and left singular vectors of Q(λ)'s smallest singular value.
    let q = &m * (lambda * lambda) + &c * lambda + &k;
    let repeated = StabilityError::Repeated { lambda };
    let svd = q.svd(true, true);
    let (Some(u), Some(v_t)) = (svd.u, svd.v_t) else {
        return Err(repeated);
    };
    let mut order: Vec<usize> = (0..svd.singular_values.len()).collect();
    order.sort_by(|&a, &b| svd.singular_values[a].total_cmp(&svd.singular_values[b]));
    let largest = svd.singular_values[order[order.len() - 1]];
    if order.len() > 1 && svd.singular_values[order[1]] <= SIMPLE * largest {
        return Err(repeated);
    }
    let phi = v_t.row(order[0]).adjoint();
    let psi = u.column(order[0]).into_owned();
    let slope = (&m * (Complex64::new(2.0, 0.0) * lambda) + &c) * &phi;
    let denominator = psi.dotc(&slope);
    // For a repeated or defective eigenvalue the left and right vectors are orthogonal through
    // the slope: the first-order perturbation does not exist.
    if denominator.norm() <= 1e-10 * psi.norm() * slope.norm() {
        return Err(repeated);
    }
    Ok(parameters
        .iter()
        .map(|&p| {
            let d = model.derivatives(p);
            let mut numerator = Complex64::new(0.0, 0.0);
            for (kind, weight) in [
                (MatrixKind::M, lambda * lambda),
                (MatrixKind::C, lambda),
                (MatrixKind::K, Complex64::new(1.0, 0.0)),
            ] {
                for (i, j, value) in d.matrix(kind) {
                    numerator += psi[i].conj() * weight * value * phi[j];
                }
            }
            -numerator / denominator
        })
        .collect())
}

/// ∂ζ/∂p of the damping ratio ζ = −Re λ/|λ| of the mode of the simple eigenvalue `lambda`,
/// for each parameter index of `parameters`, per unit of the parameter: a minimum damping of
/// every mode is the other constraint of a suspension optimisation. With ∂|λ| = Re(λ̄·∂λ)/|λ|,
/// ∂ζ = −(Re ∂λ·|λ| − Re λ·∂|λ|)/|λ|².
pub fn damping_ratio_derivatives(
    model: &Model,
    lambda: Complex64,
    parameters: &[usize],
) -> Result<Vec<f64>, StabilityError> {
    let modulus = lambda.norm();
    if modulus == 0.0 {
        // A rigid-body mode has no damping ratio to change.
        return Err(StabilityError::Repeated { lambda });
    }
    Ok(eigenvalue_derivatives(model, lambda, parameters)?
        .into_iter()
        .map(|d| {
            let d_modulus = (lambda.conj() * d).re / modulus;
            -(d.re * modulus - lambda.re * d_modulus) / (modulus * modulus)
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::tests::ONE_MASS;

    #[test]
    fn an_undamped_mass_on_a_spring_in_closed_form() {
        // λ = i·√(k/m): ∂λ/∂m = −i·√k/(2·m^{3/2}), ∂λ/∂k = i/(2·√(k·m)), and nothing moves
        // with the speed, which no matrix reads.
        let model = Model::new(&ONE_MASS);
        let (m, k) = (model.values()[0], model.values()[1]);
        let lambda = Complex64::new(0.0, (k / m).sqrt());
        let d = eigenvalue_derivatives(&model, lambda, &[0, 1, 2]).unwrap();
        let expected = [
            Complex64::new(0.0, -k.sqrt() / (2.0 * m.powf(1.5))),
            Complex64::new(0.0, 1.0 / (2.0 * (k * m).sqrt())),
            Complex64::new(0.0, 0.0),
        ];
        for (d, e) in d.iter().zip(expected) {
            assert!((d - e).norm() <= 1e-9 * e.norm().max(1e-3), "{d} vs {e}");
        }
    }
}
