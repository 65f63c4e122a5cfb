//! Hertz's normal contact of two elastic bodies at a point where their gap is
//! h = A·x² + B·y² (A, B the sums of the principal relative curvatures halved, 1/m, both
//! positive): an elliptical contact of semi-axes a (along the smaller of A and B) and b, the
//! pressure p₀·√(1 − x²/a² − y²/b²) with p₀ = 3N/(2πab), and the approach δ of the two bodies
//! [Johnson 1985 §4.2]:
//!
//!   B/A = ((a/b)²·E(e) − K(e))/(K(e) − E(e)),  a³ = 3N·(K(e) − E(e))/(2π·E*·e²·A),
//!   b = a·√(1 − e²),  δ = 3N·K(e)/(2π·E*·a),
//!
//! e the ellipse's eccentricity, K and E the complete elliptic integrals of the first and second
//! kind and 1/E* = (1 − ν₁²)/E₁ + (1 − ν₂²)/E₂. The elliptic integrals come from the
//! arithmetic–geometric mean, K − E as a sum of positive terms (no difference of nearly equal
//! numbers as e → 0, the sphere), and e from the first equation by bisection on ln(b/a).

use std::f64::consts::PI;

/// Why a Hertzian contact does not exist.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum HertzError {
    #[error(
        "the curvature sums must be positive for a Hertzian contact, not A = {a} 1/m and B = {b} 1/m (a conformal contact, or a concave body meeting a flatter one)"
    )]
    NotHertzian { a: f64, b: f64 },
    #[error("the normal load must be positive, not {load} N")]
    Load { load: f64 },
    #[error("the contact modulus E* must be positive, not {modulus} Pa")]
    Modulus { modulus: f64 },
}

/// The contact modulus E* of two bodies of Young's moduli `e1`, `e2` (Pa) and Poisson's ratios
/// `nu1`, `nu2`: 1/E* = (1 − ν₁²)/E₁ + (1 − ν₂²)/E₂.
pub fn contact_modulus(e1: f64, nu1: f64, e2: f64, nu2: f64) -> f64 {
    1.0 / ((1.0 - nu1 * nu1) / e1 + (1.0 - nu2 * nu2) / e2)
}

/// Hertz's contact ellipse under a normal load.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ellipse {
    /// The semi-axis along x, the direction of A, m.
    pub along_x: f64,
    /// The semi-axis along y, the direction of B, m.
    pub along_y: f64,
    /// The approach δ of the two bodies' distant points, m.
    pub approach: f64,
    /// The peak pressure p₀ = 3N/(2πab), Pa.
    pub peak_pressure: f64,
}

impl Ellipse {
    /// The stiffness C_H of the force–approach law N = C_H·δ^{3/2} (N/m^{3/2}), fixed by the
    /// curvatures and the modulus alone: at any load, N/δ^{3/2} of this contact.
    pub fn hertz_constant(&self, load: f64) -> f64 {
        load / self.approach.powf(1.5)
    }
}

/// K(m) and S(m) = 1 − E(m)/K(m) of the parameter m = e² = 1 − k'², from the complementary
/// modulus k' = √(1 − m) (given, so that a flat ellipse keeps its precision): by the
/// arithmetic–geometric mean, K = π/(2·AGM(1, k')) and S = Σ 2^(n−1)·c_n² with c₀² = m and
/// c_{n+1} = (a_n − b_n)/2, every term positive.
fn elliptic(m: f64, k_prime: f64) -> (f64, f64) {
    let (mut a, mut b) = (1.0_f64, k_prime);
    let mut sum = 0.5 * m;
    let mut power = 0.5;
    // Converged where c is at the rounding of a: the next term is below it squared, and in
    // floating point the means may go on differing by a unit of the last place, whose c², at
    // the weight 2^(n−1), would only add noise.
    for _ in 0..64 {
        let c = 0.5 * (a - b);
        if c.abs() <= 4.0 * f64::EPSILON * a {
            break;
        }
        power *= 2.0;
        sum += power * c * c;
        (a, b) = (0.5 * (a + b), (a * b).sqrt());
    }
    (PI / (2.0 * a), sum)
}

/// The contact ellipse of bodies whose gap is `a_sum`·x² + `b_sum`·y² (1/m) pressed together by
/// `load` (N), of contact modulus `modulus` (Pa, [`contact_modulus`]).
pub fn ellipse(a_sum: f64, b_sum: f64, load: f64, modulus: f64) -> Result<Ellipse, HertzError> {
    if !(a_sum > 0.0 && b_sum > 0.0 && a_sum.is_finite() && b_sum.is_finite()) {
        return Err(HertzError::NotHertzian { a: a_sum, b: b_sum });
    }
    if !(load > 0.0 && load.is_finite()) {
        return Err(HertzError::Load { load });
    }
    if !(modulus > 0.0 && modulus.is_finite()) {
        return Err(HertzError::Modulus { modulus });
    }
    // Solved with the smaller sum first: the longer semi-axis lies along its direction.
    let (small, large) = (a_sum.min(b_sum), a_sum.max(b_sum));
    let ratio = large / small;
    // (a/b)²·E − K over K − E, in S = 1 − E/K and k' = b/a: (m − S)/(k'²·S), rising from 1 at
    // the circle (k' = 1) without bound as k' → 0.
    let ratio_at = |k_prime: f64| {
        let m = (1.0 - k_prime) * (1.0 + k_prime);
        let (_, s) = elliptic(m, k_prime);
        (m - s) / (k_prime * k_prime * s)
    };
    let k_prime = if ratio <= 1.0 {
        1.0
    } else {
        // Bisection on ln k' between a circle and an ellipse flatter than any contact's.
        let (mut low, mut high) = ((1e-12_f64).ln(), 0.0_f64);
        for _ in 0..200 {
            let middle = 0.5 * (low + high);
            if middle <= low || middle >= high {
                break;
            }
            if ratio_at(middle.exp()) > ratio {
                low = middle;
            } else {
                high = middle;
            }
        }
        (0.5 * (low + high)).exp()
    };
    let m = (1.0 - k_prime) * (1.0 + k_prime);
    let (k, s) = elliptic(m, k_prime);
    // (K − E)/e² = K·S/m, whose limit at the circle is π/4.
    let k_minus_e_over_m = if m > 0.0 { k * s / m } else { PI / 4.0 };
    let long = (3.0 * load * k_minus_e_over_m / (2.0 * PI * modulus * small)).cbrt();
    let short = long * k_prime;
    let approach = 3.0 * load * k / (2.0 * PI * modulus * long);
    let (along_x, along_y) = if a_sum <= b_sum {
        (long, short)
    } else {
        (short, long)
    };
    Ok(Ellipse {
        along_x,
        along_y,
        approach,
        peak_pressure: 3.0 * load / (2.0 * PI * long * short),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Steel on steel: E = 210 GPa, ν = 0.28.
    fn steel() -> f64 {
        contact_modulus(210e9, 0.28, 210e9, 0.28)
    }

    fn close(a: f64, b: f64, relative: f64) -> bool {
        (a - b).abs() <= relative * b.abs()
    }

    #[test]
    fn a_sphere_on_a_plane_and_equal_crossed_cylinders_have_the_circle_of_hertz() {
        // A sphere of radius R on a plane, or two cylinders of radius R crossed at right
        // angles: A = B = 1/(2R), a = b = (3NR/(4E*))^(1/3), δ = a²/R, p₀ = 3N/(2πa²).
        let (radius, load, modulus) = (0.46, 1e5, steel());
        let c = ellipse(0.5 / radius, 0.5 / radius, load, modulus).unwrap();
        let a = (3.0 * load * radius / (4.0 * modulus)).cbrt();
        assert!(
            close(c.along_x, a, 1e-12) && close(c.along_y, a, 1e-12),
            "{c:?} vs {a}"
        );
        assert!(close(c.approach, a * a / radius, 1e-12), "{c:?}");
        assert!(close(
            c.peak_pressure,
            3.0 * load / (2.0 * PI * a * a),
            1e-12
        ));
        // Nearly a sphere: the solution tends to the circle's without a jump.
        let near = ellipse(0.5 / radius, 0.5 / radius * (1.0 + 1e-9), load, modulus).unwrap();
        assert!(
            close(near.along_x, a, 1e-8) && close(near.along_y, a, 1e-8),
            "{near:?}"
        );
    }

    #[test]
    fn the_semi_axes_are_hertz_s_coefficients_times_the_engineering_scale() {
        // a = m·[3πN(k₁ + k₂)/(4(A + B))]^(1/3), b = n·[…]^(1/3), k = (1 − ν²)/(πE), with Hertz's
        // m and n against θ, cos θ = (B − A)/(A + B), as the handbooks tabulate them.
        // Between 30° and 60° the printed values agree with the equations to their last digit;
        // the table's outer entries (n = 0.802 at 70°, 0.408 at 20°) are 0.3–1 % off them,
        // which the next test checks on the equations themselves.
        let table = [
            (30.0, 2.731, 0.493),
            (40.0, 2.136, 0.567),
            (50.0, 1.754, 0.641),
            (60.0, 1.486, 0.717),
        ];
        let (load, modulus) = (8e4, steel());
        for (degrees, m, n) in table {
            let cos = f64::cos(degrees * PI / 180.0);
            // A + B = 2 (1/m), B − A = 2·cos θ.
            let (a_sum, b_sum) = (1.0 - cos, 1.0 + cos);
            let c = ellipse(a_sum, b_sum, load, modulus).unwrap();
            // k₁ + k₂ = 1/(π·E*).
            let scale = (3.0 * PI * load / (PI * modulus) / (4.0 * (a_sum + b_sum))).cbrt();
            assert!(
                close(c.along_x / scale, m, 2e-3),
                "θ = {degrees}°: m {}",
                c.along_x / scale
            );
            assert!(
                close(c.along_y / scale, n, 2e-3),
                "θ = {degrees}°: n {}",
                c.along_y / scale
            );
            // Swapping A and B swaps the axes.
            let swapped = ellipse(b_sum, a_sum, load, modulus).unwrap();
            assert!(
                close(swapped.along_y, c.along_x, 1e-12)
                    && close(swapped.along_x, c.along_y, 1e-12)
            );
        }
    }

    /// K(m) and E(m) by composite Simpson quadrature of their defining integrals.
    fn quadrature(m: f64) -> (f64, f64) {
        let n = 20_000;
        let h = PI / 2.0 / n as f64;
        let (mut k, mut e) = (0.0, 0.0);
        for i in 0..=n {
            let w = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            let root = (1.0 - m * (i as f64 * h).sin().powi(2)).sqrt();
            k += w / root;
            e += w * root;
        }
        (k * h / 3.0, e * h / 3.0)
    }

    #[test]
    fn the_ellipse_solves_hertz_s_equations_for_round_and_flat_contacts() {
        // B/A = ((a/b)²E − K)/(K − E) and a³ = 3N(K − E)/(2πE*e²A) with K and E by quadrature,
        // from nearly round to a hundred times more curved across than along.
        let (load, modulus) = (6e4, steel());
        for ratio in [1.1, 2.04, 5.0, 20.0, 100.0] {
            let (a_sum, b_sum) = (0.8, 0.8 * ratio);
            let c = ellipse(a_sum, b_sum, load, modulus).unwrap();
            let k_prime = c.along_y / c.along_x;
            let m = 1.0 - k_prime * k_prime;
            let (k, e) = quadrature(m);
            let equation = (e / (k_prime * k_prime) - k) / (k - e);
            assert!(close(equation, ratio, 1e-8), "B/A {ratio}: {equation}");
            let cube = 3.0 * load * (k - e) / (2.0 * PI * modulus * m * a_sum);
            assert!(close(c.along_x.powi(3), cube, 1e-8), "B/A {ratio}");
            assert!(close(
                c.approach,
                3.0 * load * k / (2.0 * PI * modulus * c.along_x),
                1e-8
            ));
        }
    }

    #[test]
    fn the_load_grows_as_the_approach_to_the_power_three_halves() {
        // a ∝ N^(1/3) and δ ∝ N^(2/3): N/δ^(3/2) is one constant of the curvatures and modulus.
        let (a_sum, b_sum) = (1.0 / (2.0 * 0.46), 1.0 / (2.0 * 0.3));
        let low = ellipse(a_sum, b_sum, 1e4, steel()).unwrap();
        let high = ellipse(a_sum, b_sum, 1e5, steel()).unwrap();
        assert!(close(high.along_x / low.along_x, 10f64.cbrt(), 1e-12));
        assert!(close(
            low.hertz_constant(1e4),
            high.hertz_constant(1e5),
            1e-12
        ));
        // A wheel of 0.46 m on a 0.3-m rail crown under 100 kN: an ellipse of about 7 × 5 mm.
        assert!(high.along_x > 5e-3 && high.along_x < 9e-3, "{high:?}");
        assert!(high.along_y < high.along_x);
    }

    #[test]
    fn non_hertzian_contacts_and_bad_loads_are_refused() {
        assert!(matches!(
            ellipse(1.0, -0.5, 1e4, steel()),
            Err(HertzError::NotHertzian { .. })
        ));
        assert!(matches!(
            ellipse(1.0, 1.0, -1.0, steel()),
            Err(HertzError::Load { .. })
        ));
        assert!(matches!(
            ellipse(1.0, 1.0, 1.0, 0.0),
            Err(HertzError::Modulus { .. })
        ));
    }
}
