//! FASTSIM, Kalker's simplified theory of steady rolling contact [Kalker 1982]: on the
//! contact ellipse x²/a² + y²/b² ≤ 1 (x the rolling direction, material entering at the leading
//! edge x = a(y) = a·√(1 − y²/b²)) the surface displacement is taken proportional to the local
//! traction, u = L·p, with one flexibility per creepage (L1 longitudinal, L2 lateral, L3 spin).
//! Strip by strip the traction grows from zero at the leading edge as the material moves to the
//! trailing edge, dp_x = −(ξ/L1 − φ·y/L3)·dx and dp_y = −(η/L2 + φ·x/L3)·dx, and where it
//! exceeds μ times the normal pressure it is scaled back onto that bound (slip). The forces
//! oppose the creepages: F_x < 0 for ξ > 0.
//!
//! The flexibilities that give Kalker's linear theory at small creepage are
//! L1 = 8a/(3·C11·G), L2 = 8a/(3·C22·G) and L3 = π·a·√(a/b)/(4·C23·G) ([`Flexibility::kalker`]):
//! with them F_x = −G·a·b·C11·ξ and F_y = −G·a·b·C22·η − G·(ab)^{3/2}·C23·φ while nothing slips.

/// The creepages of a contact: longitudinal ξ and lateral η (dimensionless) and the spin φ (1/m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Creepages {
    pub longitudinal: f64,
    pub lateral: f64,
    pub spin: f64,
}

impl Creepages {
    /// Whether every creepage is a finite number.
    pub fn is_finite(&self) -> bool {
        self.longitudinal.is_finite() && self.lateral.is_finite() && self.spin.is_finite()
    }
}

/// The first of `(what, value)` that is not positive and finite.
pub(super) fn not_positive(
    values: impl IntoIterator<Item = (&'static str, f64)>,
) -> Option<(&'static str, f64)> {
    values
        .into_iter()
        .find(|&(_, value)| !(value > 0.0 && value.is_finite()))
}

/// FASTSIM's flexibilities L1, L2, L3, m/Pa (L3 in m²/Pa).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flexibility {
    pub longitudinal: f64,
    pub lateral: f64,
    pub spin: f64,
}

impl Flexibility {
    /// The flexibilities that reproduce Kalker's linear theory for the semi-axes `a` (rolling
    /// direction) and `b` (m), the shear modulus `g` (Pa) and his coefficients C11, C22, C23.
    pub fn kalker(a: f64, b: f64, g: f64, c11: f64, c22: f64, c23: f64) -> Flexibility {
        Flexibility {
            longitudinal: 8.0 * a / (3.0 * c11 * g),
            lateral: 8.0 * a / (3.0 * c22 * g),
            spin: std::f64::consts::PI * a * (a / b).sqrt() / (4.0 * c23 * g),
        }
    }
}

/// The normal pressure FASTSIM bounds the traction with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pressure {
    /// (2N/(πab))·(1 − x²/a² − y²/b²), the simplified theory's own.
    Parabolic,
    /// (3N/(2πab))·√(1 − x²/a² − y²/b²), Hertz's.
    Elliptical,
}

/// One contact for FASTSIM: its ellipse, load, friction, flexibilities and discretisation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    /// The semi-axis in the rolling direction, m.
    pub a: f64,
    /// The lateral semi-axis, m.
    pub b: f64,
    /// The normal load N, N.
    pub load: f64,
    /// The coefficient of friction μ.
    pub friction: f64,
    pub flexibility: Flexibility,
    pub pressure: Pressure,
    /// Elements along each strip and strips across the ellipse.
    pub elements: (usize, usize),
}

/// Why FASTSIM was not run.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FastsimError {
    #[error("the contact's {what} must be positive and finite, not {value}")]
    NotPositive { what: &'static str, value: f64 },
    #[error("the creepages must be finite")]
    Creepage,
    #[error(
        "FASTSIM needs at least one element along and one strip across, not {along} × {across}"
    )]
    Elements { along: usize, across: usize },
}

/// What FASTSIM gives: the forces on the wheel and the share of the area that slips.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Forces {
    /// F_x, N.
    pub longitudinal: f64,
    /// F_y, N.
    pub lateral: f64,
    /// M_z, N·m.
    pub spin_moment: f64,
    /// The share of the elements' area in slip, 0 to 1.
    pub slip: f64,
    /// The friction bound's total over the elements, Σ μ·p_n·ΔxΔy: μN to the discretisation, the
    /// resultant force's limit on this grid.
    pub bound: f64,
}

/// FASTSIM's forces of `contact` at `creepages`.
pub fn fastsim(contact: &Contact, creepages: Creepages) -> Result<Forces, FastsimError> {
    let c = contact;
    if let Some((what, value)) = not_positive([
        ("semi-axis a", c.a),
        ("semi-axis b", c.b),
        ("normal load", c.load),
        ("coefficient of friction", c.friction),
        ("longitudinal flexibility", c.flexibility.longitudinal),
        ("lateral flexibility", c.flexibility.lateral),
        ("spin flexibility", c.flexibility.spin),
    ]) {
        return Err(FastsimError::NotPositive { what, value });
    }
    if !creepages.is_finite() {
        return Err(FastsimError::Creepage);
    }
    let Creepages {
        longitudinal: xi,
        lateral: eta,
        spin: phi,
    } = creepages;
    let (along, across) = c.elements;
    if along == 0 || across == 0 {
        return Err(FastsimError::Elements { along, across });
    }
    let Flexibility {
        longitudinal: l1,
        lateral: l2,
        spin: l3,
    } = c.flexibility;
    let area = std::f64::consts::PI * c.a * c.b;
    let pressure = |x: f64, y: f64| {
        let r = (1.0 - (x / c.a).powi(2) - (y / c.b).powi(2)).max(0.0);
        match c.pressure {
            Pressure::Parabolic => 2.0 * c.load / area * r,
            Pressure::Elliptical => 1.5 * c.load / area * r.sqrt(),
        }
    };
    let dy = 2.0 * c.b / across as f64;
    let (mut fx, mut fy, mut mz, mut slipping, mut bound) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for j in 0..across {
        let y = -c.b + (j as f64 + 0.5) * dy;
        let half = c.a * (1.0 - (y / c.b).powi(2)).max(0.0).sqrt();
        let dx = 2.0 * half / along as f64;
        let (mut px, mut py) = (0.0, 0.0);
        let mut previous = half;
        for i in 0..along {
            let x = half - (i as f64 + 0.5) * dx;
            // From the leading edge to the first centre half a step, then from centre to centre.
            let step = previous - x;
            let middle = 0.5 * (previous + x);
            previous = x;
            px -= step * (xi / l1 - phi * y / l3);
            py -= step * (eta / l2 + phi * middle / l3);
            let limit = c.friction * pressure(x, y);
            let size = px.hypot(py);
            let element = dx * dy;
            if size > limit {
                let scale = if size > 0.0 { limit / size } else { 0.0 };
                px *= scale;
                py *= scale;
                slipping += element;
            }
            bound += limit * element;
            fx += px * element;
            fy += py * element;
            mz += (x * py - y * px) * element;
        }
    }
    let total: f64 = (0..across)
        .map(|j| {
            let y = -c.b + (j as f64 + 0.5) * dy;
            2.0 * c.a * (1.0 - (y / c.b).powi(2)).max(0.0).sqrt() * dy
        })
        .sum();
    Ok(Forces {
        longitudinal: fx,
        lateral: fy,
        spin_moment: mz,
        slip: if total > 0.0 { slipping / total } else { 0.0 },
        bound,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A wheel–rail contact of 6 × 4 mm under 80 kN, μ = 0.3, G = 82 GPa, with coefficients
    /// of the order of Kalker's for a/b = 1.5 (their values matter here only through the
    /// flexibilities, whose linear limit is checked).
    fn contact(elements: (usize, usize), pressure: Pressure) -> Contact {
        let (a, b, g) = (6e-3, 4e-3, 82e9);
        Contact {
            a,
            b,
            load: 8e4,
            friction: 0.3,
            flexibility: Flexibility::kalker(a, b, g, 4.1, 3.5, 1.6),
            pressure,
            elements,
        }
    }

    fn close(a: f64, b: f64, relative: f64) -> bool {
        (a - b).abs() <= relative * b.abs()
    }

    #[test]
    fn at_small_creepage_fastsim_is_kalker_s_linear_theory() {
        // Nothing slips: F_x = −G·a·b·C11·ξ, F_y = −G·a·b·C22·η − G·(ab)^{3/2}·C23·φ, to the
        // strips' discretisation of the ellipse (∑ 2a(y)²Δy → 8a²b/3, ∑ a(y)³Δy → 3πa³b/8).
        let (a, b, g) = (6e-3, 4e-3, 82e9);
        for pressure in [Pressure::Parabolic, Pressure::Elliptical] {
            let c = contact((200, 400), pressure);
            let f = fastsim(
                &c,
                Creepages {
                    longitudinal: 1e-7,
                    lateral: 0.0,
                    spin: 0.0,
                },
            )
            .unwrap();
            assert_eq!(f.slip, 0.0);
            assert!(
                close(f.longitudinal, -g * a * b * 4.1 * 1e-7, 1e-4),
                "{f:?}"
            );
            assert!(f.lateral.abs() < 1e-12 * f.longitudinal.abs(), "{f:?}");
            let f = fastsim(
                &c,
                Creepages {
                    longitudinal: 0.0,
                    lateral: 1e-7,
                    spin: 1e-6,
                },
            )
            .unwrap();
            let linear = -g * a * b * 3.5 * 1e-7 - g * (a * b).powf(1.5) * 1.6 * 1e-6;
            assert!(close(f.lateral, linear, 1e-4), "{f:?} vs {linear}");
        }
    }

    #[test]
    fn at_large_creepage_the_force_saturates_at_the_friction_bound() {
        for pressure in [Pressure::Parabolic, Pressure::Elliptical] {
            let c = contact((50, 50), pressure);
            // The bound's total is μN to the discretisation of the ellipse.
            let f = fastsim(
                &c,
                Creepages {
                    longitudinal: 0.5,
                    lateral: 0.0,
                    spin: 0.0,
                },
            )
            .unwrap();
            assert!(close(f.bound, 0.3 * 8e4, 2e-2), "{f:?}");
            // Everything slips but the first half element of each strip, and the force opposes
            // the creepage at the bound.
            assert!(f.slip > 0.95, "{f:?}");
            assert!(close(-f.longitudinal, f.bound, 2e-2), "{f:?}");
            // Any direction of creepage: the resultant reaches the bound, never exceeds it.
            for (xi, eta) in [(0.3, 0.4), (-0.02, 0.05), (0.0, -1.0)] {
                let f = fastsim(
                    &c,
                    Creepages {
                        longitudinal: xi,
                        lateral: eta,
                        spin: 0.0,
                    },
                )
                .unwrap();
                let resultant = f.longitudinal.hypot(f.lateral);
                assert!(resultant <= f.bound * (1.0 + 1e-12), "{f:?}");
                assert!(close(resultant, f.bound, 3e-2), "({xi}, {eta}): {f:?}");
                // In full slip the traction lies along the last increment, opposite to
                // (ξ/L1, η/L2): the creepage seen through the flexibilities.
                let l = c.flexibility;
                let (ux, uy) = (xi / l.longitudinal, eta / l.lateral);
                let dot = f.longitudinal * ux + f.lateral * uy;
                assert!(
                    close(-dot, resultant * ux.hypot(uy), 1e-3),
                    "({xi}, {eta}): {f:?}"
                );
            }
        }
    }

    #[test]
    fn the_force_rises_monotonically_from_the_linear_slope_to_the_bound() {
        let c = contact((40, 40), Pressure::Parabolic);
        let force = |xi: f64| {
            -fastsim(
                &c,
                Creepages {
                    longitudinal: xi,
                    lateral: 0.0,
                    spin: 0.0,
                },
            )
            .unwrap()
            .longitudinal
        };
        let slope = 82e9 * 6e-3 * 4e-3 * 4.1;
        let mut last = 0.0;
        for k in 1..=60 {
            let xi = 1e-5 * 1.2f64.powi(k);
            let f = force(xi);
            // Rising, until full slip holds it at the bound.
            assert!(f >= last && f <= slope * xi * (1.0 + 1e-2), "ξ = {xi}: {f}");
            last = f;
        }
        assert!(close(last, 0.3 * 8e4, 3e-2), "{last}");
    }

    #[test]
    fn bad_contacts_are_refused() {
        let mut c = contact((10, 10), Pressure::Parabolic);
        let creep = Creepages {
            longitudinal: 1e-3,
            lateral: 0.0,
            spin: 0.0,
        };
        c.load = -1.0;
        assert!(matches!(
            fastsim(&c, creep),
            Err(FastsimError::NotPositive { .. })
        ));
        c.load = 1e4;
        c.elements = (0, 10);
        assert!(matches!(
            fastsim(&c, creep),
            Err(FastsimError::Elements { .. })
        ));
        c.elements = (10, 10);
        let nan = Creepages {
            longitudinal: f64::NAN,
            ..creep
        };
        assert!(matches!(fastsim(&c, nan), Err(FastsimError::Creepage)));
    }
}
