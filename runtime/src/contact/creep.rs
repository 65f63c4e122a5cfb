//! The creep laws behind one interface: from a contact patch (Hertz's ellipse, its normal load,
//! the friction, the shear modulus and Kalker's coefficients) and the creepages (ξ, η, φ) to the
//! creep forces on the wheel, F_x, F_y and the spin moment M_z, each opposing its creepage.
//!
//! - **linear** (Kalker's theory without slip): F_x = −f11·ξ, F_y = −f22·η − f23·φ,
//!   M_z = f23·η − f33·φ with f11 = G·a·b·C11, f22 = G·a·b·C22, f23 = G·(ab)^{3/2}·C23,
//!   f33 = G·(ab)²·C33;
//! - **Shen–Hedrick–Elkins** [SHE 1983]: the linear forces' resultant F, β = F/(μN), saturated by
//!   Johnson and Vermeulen's cubic, μN·(β − β²/3 + β³/27) up to β = 3 and μN beyond (C¹ there),
//!   every component, the spin moment too, scaled by the saturated over the linear resultant;
//! - **FASTSIM** ([`super::fastsim`]) with the flexibilities that give the linear theory at small
//!   creepage.

use super::fastsim::{self, Contact, Creepages, FastsimError, Flexibility, Pressure};

/// Kalker's dimensionless creepage coefficients of a contact ellipse (functions of a/b and
/// Poisson's ratio, [Kalker 1990] Table E.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KalkerCoefficients {
    pub c11: f64,
    pub c22: f64,
    pub c23: f64,
    pub c33: f64,
}

/// A wheel–rail contact as a creep law sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactPatch {
    /// The semi-axis in the rolling direction, m.
    pub a: f64,
    /// The lateral semi-axis, m.
    pub b: f64,
    /// The normal load N, N.
    pub load: f64,
    /// The coefficient of friction μ.
    pub friction: f64,
    /// The combined shear modulus G, Pa.
    pub shear_modulus: f64,
    pub coefficients: KalkerCoefficients,
}

/// Kalker's linear creep coefficients of a patch: f11, f22 (N), f23 (N·m), f33 (N·m²).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearCoefficients {
    pub f11: f64,
    pub f22: f64,
    pub f23: f64,
    pub f33: f64,
}

impl ContactPatch {
    /// f11 = G·a·b·C11, f22 = G·a·b·C22, f23 = G·(ab)^{3/2}·C23, f33 = G·(ab)²·C33.
    pub fn linear_coefficients(&self) -> LinearCoefficients {
        let (g, ab) = (self.shear_modulus, self.a * self.b);
        let c = self.coefficients;
        LinearCoefficients {
            f11: g * ab * c.c11,
            f22: g * ab * c.c22,
            f23: g * ab.powf(1.5) * c.c23,
            f33: g * ab * ab * c.c33,
        }
    }
}

/// A creep law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CreepLaw {
    Linear,
    ShenHedrickElkins,
    /// FASTSIM on `elements` (along each strip, strips across) with `pressure`.
    Fastsim {
        elements: (usize, usize),
        pressure: Pressure,
    },
}

/// The creep forces on the wheel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CreepForces {
    /// F_x, N.
    pub longitudinal: f64,
    /// F_y, N.
    pub lateral: f64,
    /// M_z, N·m.
    pub spin_moment: f64,
}

/// Why a creep law was not evaluated.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CreepError {
    #[error("the contact's {what} must be positive and finite, not {value}")]
    NotPositive { what: &'static str, value: f64 },
    #[error("the creepages must be finite")]
    Creepage,
    #[error(transparent)]
    Fastsim(#[from] FastsimError),
}

/// The forces of `law` at `patch` under `creepages`.
pub fn forces(
    law: CreepLaw,
    patch: &ContactPatch,
    creepages: Creepages,
) -> Result<CreepForces, CreepError> {
    let c = patch.coefficients;
    if let Some((what, value)) = fastsim::not_positive([
        ("semi-axis a", patch.a),
        ("semi-axis b", patch.b),
        ("normal load", patch.load),
        ("coefficient of friction", patch.friction),
        ("shear modulus", patch.shear_modulus),
        ("C11", c.c11),
        ("C22", c.c22),
        ("C23", c.c23),
        ("C33", c.c33),
    ]) {
        return Err(CreepError::NotPositive { what, value });
    }
    if !creepages.is_finite() {
        return Err(CreepError::Creepage);
    }
    let Creepages {
        longitudinal: xi,
        lateral: eta,
        spin: phi,
    } = creepages;
    let f = patch.linear_coefficients();
    let linear = CreepForces {
        longitudinal: -f.f11 * xi,
        lateral: -f.f22 * eta - f.f23 * phi,
        spin_moment: f.f23 * eta - f.f33 * phi,
    };
    Ok(match law {
        CreepLaw::Linear => linear,
        CreepLaw::ShenHedrickElkins => {
            let resultant = linear.longitudinal.hypot(linear.lateral);
            let limit = patch.friction * patch.load;
            let beta = resultant / limit;
            let saturated = if beta < 3.0 {
                limit * (beta - beta * beta / 3.0 + beta.powi(3) / 27.0)
            } else {
                limit
            };
            let scale = if resultant > 0.0 {
                saturated / resultant
            } else {
                1.0
            };
            CreepForces {
                longitudinal: scale * linear.longitudinal,
                lateral: scale * linear.lateral,
                spin_moment: scale * linear.spin_moment,
            }
        }
        CreepLaw::Fastsim { elements, pressure } => {
            let contact = Contact {
                a: patch.a,
                b: patch.b,
                load: patch.load,
                friction: patch.friction,
                flexibility: Flexibility::kalker(
                    patch.a,
                    patch.b,
                    patch.shear_modulus,
                    c.c11,
                    c.c22,
                    c.c23,
                ),
                pressure,
                elements,
            };
            let f = fastsim::fastsim(&contact, creepages)?;
            CreepForces {
                longitudinal: f.longitudinal,
                lateral: f.lateral,
                spin_moment: f.spin_moment,
            }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 6 × 4-mm patch under 80 kN, μ = 0.3, G = 82 GPa, coefficients of the order of
    /// Kalker's at a/b = 1.5.
    const PATCH: ContactPatch = ContactPatch {
        a: 6e-3,
        b: 4e-3,
        load: 8e4,
        friction: 0.3,
        shear_modulus: 82e9,
        coefficients: KalkerCoefficients {
            c11: 4.1,
            c22: 3.5,
            c23: 1.6,
            c33: 1.1,
        },
    };

    const FASTSIM: CreepLaw = CreepLaw::Fastsim {
        elements: (200, 400),
        pressure: Pressure::Parabolic,
    };

    fn creep(xi: f64, eta: f64, phi: f64) -> Creepages {
        Creepages {
            longitudinal: xi,
            lateral: eta,
            spin: phi,
        }
    }

    fn close(a: f64, b: f64, relative: f64) -> bool {
        (a - b).abs() <= relative * b.abs()
    }

    #[test]
    fn every_law_is_kalker_s_linear_theory_at_small_creepage() {
        let small = creep(1e-7, -2e-7, 1e-6);
        // The linear law is Kalker's formulas themselves; the others reach it by their own
        // computations.
        let linear = forces(CreepLaw::Linear, &PATCH, small).unwrap();
        for law in [CreepLaw::ShenHedrickElkins, FASTSIM] {
            let got = forces(law, &PATCH, small).unwrap();
            assert!(
                close(got.longitudinal, linear.longitudinal, 1e-4),
                "{law:?}: {got:?}"
            );
            assert!(close(got.lateral, linear.lateral, 1e-4), "{law:?}: {got:?}");
        }
    }

    #[test]
    fn shen_hedrick_elkins_saturates_at_mu_n_smoothly() {
        let limit = PATCH.friction * PATCH.load;
        let f = PATCH.linear_coefficients();
        // The longitudinal creepage at which the linear force is β·μN.
        let at = |beta: f64| {
            -forces(
                CreepLaw::ShenHedrickElkins,
                &PATCH,
                creep(beta * limit / f.f11, 0.0, 0.0),
            )
            .unwrap()
            .longitudinal
        };
        assert!(close(at(3.0), limit, 1e-12) && close(at(10.0), limit, 1e-12));
        assert!(close(
            at(1.0),
            limit * (1.0 - 1.0 / 3.0 + 1.0 / 27.0),
            1e-12
        ));
        // C¹ at β = 3: the slope vanishes from below as it does above.
        let h = 1e-4;
        let below = (at(3.0) - at(3.0 - h)) / h;
        assert!(below.abs() < 1e-3 * limit, "{below}");
        // Any direction: the resultant at μN, along the linear forces.
        let g = forces(CreepLaw::ShenHedrickElkins, &PATCH, creep(0.02, 0.03, 0.0)).unwrap();
        assert!(
            close(g.longitudinal.hypot(g.lateral), limit, 1e-12),
            "{g:?}"
        );
    }

    #[test]
    fn fastsim_and_shen_hedrick_elkins_meet_the_friction_limit_at_large_creepage() {
        let limit = PATCH.friction * PATCH.load;
        for law in [
            CreepLaw::ShenHedrickElkins,
            CreepLaw::Fastsim {
                elements: (50, 50),
                pressure: Pressure::Elliptical,
            },
        ] {
            let f = forces(law, &PATCH, creep(0.0, 0.2, 0.0)).unwrap();
            assert!(close(-f.lateral, limit, 2e-2), "{law:?}: {f:?}");
        }
    }

    #[test]
    fn bad_patches_are_refused() {
        let mut patch = PATCH;
        patch.coefficients.c23 = 0.0;
        assert!(matches!(
            forces(CreepLaw::Linear, &patch, creep(1e-3, 0.0, 0.0)),
            Err(CreepError::NotPositive { what: "C23", .. })
        ));
        assert!(matches!(
            forces(CreepLaw::Linear, &PATCH, creep(f64::INFINITY, 0.0, 0.0)),
            Err(CreepError::Creepage)
        ));
    }
}
