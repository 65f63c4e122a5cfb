//! What a fit on Welch estimates can claim. A Welch estimate of ν equivalent degrees of freedom
//! is S·χ²_ν/ν, so its logarithm is biased by ψ(ν/2) − ln(ν/2) (−0.25 decades for one segment)
//! and scattered by √ψ′(ν/2): the fit's residuals are corrected by that bias, and the record's
//! length predicts the misfit a model that explains the record leaves. What the record
//! determines comes from the Fisher information JᵀJ of the residuals: its eigenvectors split the
//! fitted variables' space into directions the record determines and directions it does not; the
//! covariance lives on the first, and a variable with a share in the second is "not identified",
//! with the combinations of its group that are determined named instead.

use nalgebra::{DMatrix, DVector, SymmetricEigen};

/// ψ(x), the digamma function, for x > 0: the recurrence ψ(x) = ψ(x + 1) − 1/x up to x ≥ 10,
/// then the asymptotic series (error below 1e-13 there).
pub fn digamma(mut x: f64) -> f64 {
    let mut shift = 0.0;
    while x < 10.0 {
        shift -= 1.0 / x;
        x += 1.0;
    }
    let r = 1.0 / (x * x);
    shift + x.ln()
        - 0.5 / x
        - r * (1.0 / 12.0 - r * (1.0 / 120.0 - r * (1.0 / 252.0 - r * (1.0 / 240.0 - r / 132.0))))
}

/// ψ′(x), the trigamma function, for x > 0, the same way.
pub fn trigamma(mut x: f64) -> f64 {
    let mut shift = 0.0;
    while x < 10.0 {
        shift += 1.0 / (x * x);
        x += 1.0;
    }
    let r = 1.0 / (x * x);
    shift
        + 1.0 / x
        + r / 2.0
        + r / x
            * (1.0 / 6.0 - r * (1.0 / 30.0 - r * (1.0 / 42.0 - r * (1.0 / 30.0 - r * 5.0 / 66.0))))
}

/// The bias and the standard deviation of log10 of a Welch estimate of ν degrees of freedom
/// against log10 of the PSD it estimates.
pub fn log10_welch_scatter(degrees_of_freedom: f64) -> (f64, f64) {
    let half = degrees_of_freedom / 2.0;
    let ln10 = std::f64::consts::LN_10;
    (
        (digamma(half) - half.ln()) / ln10,
        trigamma(half).sqrt() / ln10,
    )
}

/// A direction of the fitted variables' space that the record leaves undetermined is one whose
/// standard error exceeds this, in ln units (a factor e), or whose information is numerically
/// zero.
pub const UNDETERMINED_LN: f64 = 1.0;

/// A variable with more than this share (squared loading) in the undetermined directions is
/// not identified.
const UNDETERMINED_SHARE: f64 = 0.01;

/// What the record determines of the fitted variables θ (ln factors).
#[derive(Clone, Debug, PartialEq)]
pub struct Identification {
    /// The covariance of θ on the determined directions, (JᵀJ)⁺·S·(JᵀJ)⁺ with the
    /// pseudo-inverse over those directions and S the residuals' score sum.
    pub covariance: DMatrix<f64>,
    /// Whether each variable is identified.
    pub identified: Vec<bool>,
    /// The combinations of the variables that are not identified that the record does
    /// determine: exponents w of Π p^w by variable index (summing to 1 where all have one
    /// sign, else the largest 1 in size).
    pub determined: Vec<Vec<(usize, f64)>>,
    /// The directions the record leaves undetermined (unit vectors over the variables): a
    /// figure that changes along one has no standard error from this fit.
    pub undetermined: Vec<Vec<f64>>,
}

impl Identification {
    /// From the Jacobian `j` of the residuals with respect to θ, the score sum of the sandwich
    /// (`score_sum` of the pseudo-inverse of JᵀJ over the directions the record determines),
    /// and the variance `scale` of one residual.
    pub fn new(
        j: &DMatrix<f64>,
        score_sum: impl FnOnce(&DMatrix<f64>) -> DMatrix<f64>,
        scale: f64,
    ) -> Identification {
        let k = j.ncols();
        let information = j.transpose() * j;
        let eigen = SymmetricEigen::new(information);
        let largest = eigen.eigenvalues.iter().cloned().fold(0.0, f64::max);
        let determined_direction: Vec<bool> = eigen
            .eigenvalues
            .iter()
            .map(|&l| l > 1e-12 * largest && (scale / l).sqrt() <= UNDETERMINED_LN)
            .collect();
        let mut inverse = DMatrix::zeros(k, k);
        for (i, &d) in determined_direction.iter().enumerate() {
            if d {
                let v = eigen.eigenvectors.column(i);
                inverse += v * v.transpose() / eigen.eigenvalues[i];
            }
        }
        let covariance = &inverse * score_sum(&inverse) * &inverse;
        let share = |a: usize| -> f64 {
            (0..k)
                .filter(|&i| !determined_direction[i])
                .map(|i| eigen.eigenvectors[(a, i)].powi(2))
                .sum()
        };
        let identified: Vec<bool> = (0..k).map(|a| share(a) <= UNDETERMINED_SHARE).collect();
        // Within the group that is not identified, the determined combinations are the
        // directions orthogonal to the undetermined ones: eigenvectors of I − Σ v·vᵀ over the
        // group with eigenvalue near 1.
        let group: Vec<usize> = (0..k).filter(|&a| !identified[a]).collect();
        let mut projector = DMatrix::<f64>::identity(group.len(), group.len());
        for (i, &d) in determined_direction.iter().enumerate() {
            if !d {
                let v = DVector::from_iterator(
                    group.len(),
                    group.iter().map(|&a| eigen.eigenvectors[(a, i)]),
                );
                projector -= &v * v.transpose();
            }
        }
        let determined = if group.is_empty() {
            Vec::new()
        } else {
            determined_combinations(&group, projector)
        };
        let undetermined = (0..k)
            .filter(|&i| !determined_direction[i])
            .map(|i| eigen.eigenvectors.column(i).iter().copied().collect())
            .collect();
        Identification {
            covariance,
            identified,
            determined,
            undetermined,
        }
    }
    /// The standard error of variable `a` in ln units, `None` where it is not identified.
    pub fn std_error(&self, a: usize) -> Option<f64> {
        self.identified[a].then(|| self.covariance[(a, a)].max(0.0).sqrt())
    }

    /// The correlation of variables a and b, in [−1, 1]; `None` where either is not identified.
    pub fn correlation(&self, a: usize, b: usize) -> Option<f64> {
        let (sa, sb) = (self.std_error(a)?, self.std_error(b)?);
        if a == b {
            return Some(1.0);
        }
        let c = self.covariance[(a, b)] / (sa * sb);
        c.is_finite().then(|| c.clamp(-1.0, 1.0))
    }

    /// Takes variable `a` as not identified after all: no standard error, and its direction
    /// among the undetermined ones, so that no prediction band leans on it.
    pub fn leave_out(&mut self, a: usize) {
        self.identified[a] = false;
        let k = self.identified.len();
        self.undetermined
            .push((0..k).map(|b| if b == a { 1.0 } else { 0.0 }).collect());
    }

    /// The standard error in ln units of the combination Π p^w.
    pub fn combination_std_error(&self, combination: &[(usize, f64)]) -> f64 {
        let k = self.covariance.nrows();
        let mut w = DVector::zeros(k);
        for &(a, x) in combination {
            w[a] = x;
        }
        (w.transpose() * &self.covariance * &w)[(0, 0)]
            .max(0.0)
            .sqrt()
    }
}

/// The determined combinations of the variables `group` from the projector onto the directions
/// orthogonal to the undetermined ones: its eigenvectors of eigenvalue near 1, each scaled to
/// exponents that sum to 1 where all have one sign, else with the largest 1 in size.
fn determined_combinations(group: &[usize], projector: DMatrix<f64>) -> Vec<Vec<(usize, f64)>> {
    let combinations = SymmetricEigen::new(projector);
    (0..group.len())
        .filter(|&c| combinations.eigenvalues[c] > 0.5)
        .map(|c| {
            let w = combinations.eigenvectors.column(c);
            let sum: f64 = w.iter().sum();
            let one_sign = w.iter().all(|&x| x >= -1e-9) || w.iter().all(|&x| x <= 1e-9);
            let scale = if one_sign {
                sum
            } else {
                w.iter()
                    .cloned()
                    .fold(0.0, |m: f64, x| if x.abs() > m.abs() { x } else { m })
            };
            group
                .iter()
                .zip(w.iter())
                .map(|(&a, &x)| (a, x / scale))
                .filter(|(_, x)| x.abs() > 1e-6)
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn digamma_and_trigamma_meet_their_closed_forms() {
        // ψ(1) = −γ, ψ(1/2) = −γ − 2 ln 2, ψ′(1) = π²/6, ψ′(1/2) = π²/2; ψ(n+1) = H_n − γ.
        let gamma = 0.577_215_664_901_532_9;
        let pi2 = std::f64::consts::PI.powi(2);
        assert!((digamma(1.0) + gamma).abs() < 1e-12);
        assert!((digamma(0.5) + gamma + 2.0 * 2f64.ln()).abs() < 1e-12);
        assert!((trigamma(1.0) - pi2 / 6.0).abs() < 1e-12);
        assert!((trigamma(0.5) - pi2 / 2.0).abs() < 1e-12);
        let harmonic: f64 = (1..=20).map(|i| 1.0 / i as f64).sum();
        assert!((digamma(21.0) - (harmonic - gamma)).abs() < 1e-12);
        // One segment (ν = 2, an exponential): E[ln Ŝ/S] = −γ, −0.25 decades.
        let (bias, sd) = log10_welch_scatter(2.0);
        assert!((bias + gamma / std::f64::consts::LN_10).abs() < 1e-12);
        assert!((sd - (pi2 / 6.0).sqrt() / std::f64::consts::LN_10).abs() < 1e-12);
    }

    #[test]
    fn a_product_the_record_determines_is_named_and_its_factors_are_not() {
        // Residuals that depend on θ₁ + θ₂ only (the log of a product p₁·p₂), and on θ₃.
        let n = 50;
        let j = DMatrix::from_fn(n, 3, |i, c| {
            let x = i as f64 / n as f64;
            match c {
                0 | 1 => 1.0 + x,
                _ => (3.0 * x).sin(),
            }
        });
        let s = j.transpose() * &j * 1e-4;
        let id = Identification::new(&j, |_| s, 1e-4);
        assert_eq!(id.identified, vec![false, false, true]);
        assert_eq!(id.determined.len(), 1);
        let w = &id.determined[0];
        assert_eq!(w.len(), 2);
        assert!(w.iter().all(|&(_, x)| (x - 0.5).abs() < 1e-9), "{w:?}");
        assert!(id.std_error(0).is_none() && id.std_error(2).is_some());
        assert!(id.correlation(0, 2).is_none());
        assert_eq!(id.correlation(2, 2), Some(1.0));
        // √(p₁·p₂) has half the error of φ = θ₁ + θ₂, which the problem in (φ, θ₃) gives by
        // the ordinary inverse: var φ = 1e-4·[(J′ᵀJ′)⁻¹]₀₀ with J′ = [1 + x, sin 3x].
        let reduced = j.columns(1, 2).into_owned();
        let var_phi = 1e-4 * (reduced.transpose() * &reduced).try_inverse().unwrap()[(0, 0)];
        let e = id.combination_std_error(w);
        assert!((e - var_phi.sqrt() / 2.0).abs() < 1e-9 * e, "{e}");
    }
}
