//! The free–free Euler–Bernoulli beam's bending modes: the closed-form shapes a model gives a
//! flexible car body (`free_beam(n, s)` in its energies) and that a bending coordinate declares
//! for the drawings (`shape free_beam(n)`).
//!
//! Mode n of a uniform beam of length L free at both ends is
//! φₙ(s) = cosh βₙs + cos βₙs − σₙ(sinh βₙs + sin βₙs), s = x/L ∈ [0, 1] from one end, where
//! βₙ (βₙL of the textbooks) is the n-th positive root of cos β · cosh β = 1 and
//! σₙ = (cosh βₙ − cos βₙ)/(sinh βₙ − sin βₙ). So normalised, φₙ is 2 at s = 0, ±2 at s = 1
//! (+ for odd n) and its mean square over the length is 1: a uniform beam of mass m has the
//! modal mass m in every mode. Its frequency is fₙ = βₙ²/(2πL²)·√(EI/μ).

/// βₙL, n = 1 … 4: the positive roots of cos β · cosh β = 1 (Blevins, Formulas for Natural
/// Frequency and Mode Shape, table 8-1), to the last digit of an `f64`.
pub const FREE_FREE_BETA: [f64; 4] = [
    4.730_040_744_862_704,
    7.853_204_624_095_838,
    10.995_607_838_001_671,
    14.137_165_491_257_464,
];

/// σₙ of mode `n` (1 … 4), from its β; `None` for another n.
pub fn free_free_sigma(n: usize) -> Option<f64> {
    let beta = *FREE_FREE_BETA.get(n.checked_sub(1)?)?;
    Some((beta.cosh() - beta.cos()) / (beta.sinh() - beta.sin()))
}

/// φₙ(s) of mode `n` (1 … 4) at `s`, the fraction of the length from the end where φ = 2;
/// `None` for another n.
pub fn free_free_mode(n: usize, s: f64) -> Option<f64> {
    let sigma = free_free_sigma(n)?;
    let b = FREE_FREE_BETA[n - 1] * s;
    Some(b.cosh() + b.cos() - sigma * (b.sinh() + b.sin()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each β is a root of cos β cosh β = 1, and each shape has the free ends' zero moment and
    /// shear, φ″ = φ‴ = 0 at both ends (at s = 0 and, for φ″ at s = 1, by the form of φ and σ;
    /// φ‴(1) = 0 only where β is a root), unit mean square by Simpson's rule, and the end
    /// values ±2.
    #[test]
    fn the_shapes_are_the_free_free_modes() {
        for n in 1..=4 {
            let beta = FREE_FREE_BETA[n - 1];
            assert!((beta.cos() * beta.cosh() - 1.0).abs() < 1e-9 * beta.cosh());
            let sigma = free_free_sigma(n).unwrap();
            // φ″ and φ‴ over β² and β³.
            let second = |s: f64| {
                let b = beta * s;
                b.cosh() - b.cos() - sigma * (b.sinh() - b.sin())
            };
            let third = |s: f64| {
                let b = beta * s;
                b.sinh() + b.sin() - sigma * (b.cosh() - b.cos())
            };
            for s in [0.0, 1.0] {
                assert!(second(s).abs() < 1e-9, "mode {n}: φ″({s}) = {}", second(s));
                assert!(third(s).abs() < 1e-9, "mode {n}: φ‴({s}) = {}", third(s));
            }
            // Simpson's rule over 2000 panels.
            let panels = 2000;
            let h = 1.0 / panels as f64;
            let mean_square: f64 = (0..=panels)
                .map(|k| {
                    let w = if k == 0 || k == panels {
                        1.0
                    } else if k % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    w * free_free_mode(n, k as f64 * h).unwrap().powi(2)
                })
                .sum::<f64>()
                * h
                / 3.0;
            assert!((mean_square - 1.0).abs() < 1e-9, "mode {n}: {mean_square}");
            assert!((free_free_mode(n, 0.0).unwrap() - 2.0).abs() < 1e-12);
            let end = if n % 2 == 1 { 2.0 } else { -2.0 };
            assert!((free_free_mode(n, 1.0).unwrap() - end).abs() < 1e-6);
        }
        assert_eq!(free_free_mode(0, 0.5), None);
        assert_eq!(free_free_mode(5, 0.5), None);
    }
}
