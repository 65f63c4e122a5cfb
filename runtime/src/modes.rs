//! Eigenmodes of a linear model: the eigen-decomposition of its first-order state matrix
//! `A = [[0, I], [−M⁻¹K, −M⁻¹C]]` (by faer, since nalgebra has no eigenvectors for
//! non-symmetric matrices), turned into natural frequencies, damping ratios, mode shapes with
//! their dominant coordinates and a name a ride engineer reads ("car body bounce"), and whether
//! each decays (the critical speed is [`crate::critical_speed`]'s).

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use crate::first_order::{self, SingularMass};
use crate::linalg::{self, DecompositionError};
use crate::model::{Matrices, MatrixError, ModelInfo, Motion};
use crate::subsystem::subsystems;

/// A mode whose growth rate |Re λ| is at most this (1/s) is marginal: neither decaying nor
/// growing to the precision that matters for a vehicle (a time constant above 10⁶ s, 11 days).
///
/// An absolute bound, so a mode is judged by how fast it grows, whatever the other modes of
/// the system; it is far above the rounding of an undamped mode's Re λ (a few ε·‖A‖).
pub const MARGINAL_GROWTH_RATE: f64 = 1e-6;

/// An eigenvalue with |λ| ≤ `ZERO_EIGENVALUE_TOLERANCE`·ρ, ρ the largest |λ| of the system, is a
/// zero (rigid-body) eigenvalue to rounding, and so marginal.
///
/// A rigid-body mode without stiffness or damping is a double zero eigenvalue, which rounding
/// splits into ±√(ε)·ρ ≈ ±1.5e-8·ρ, so one of the two would otherwise look unstable. The price: a
/// real eigenvalue crossing zero (a divergence) is reported as marginal until it exceeds this
/// bound, never as stable.
pub const ZERO_EIGENVALUE_TOLERANCE: f64 = 1e-7;

/// Whether a mode, or a whole system, decays.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Stability {
    /// Re λ < −[`MARGINAL_GROWTH_RATE`]: every free motion decays.
    Stable,
    /// |Re λ| ≤ [`MARGINAL_GROWTH_RATE`], or λ is zero to rounding: an undamped or rigid-body
    /// mode, whose free motion neither decays nor grows.
    Marginal,
    /// Re λ > [`MARGINAL_GROWTH_RATE`]: a free motion grows without bound (hunting, divergence).
    Unstable,
}

impl Stability {
    /// "stable", "marginal" or "unstable".
    pub fn word(self) -> &'static str {
        match self {
            Stability::Stable => "stable",
            Stability::Marginal => "marginal",
            Stability::Unstable => "unstable",
        }
    }

    /// The stability of an eigenvalue λ of a system whose eigenvalues are zero to rounding at
    /// |λ| ≤ `zero_below` ([`zero_below`]; [`ZERO_EIGENVALUE_TOLERANCE`]·ρ where the system may
    /// have a rigid-body mode).
    pub fn of(lambda: Complex64, zero_below: f64) -> Stability {
        if lambda.norm() <= zero_below || lambda.re.abs() <= MARGINAL_GROWTH_RATE {
            Stability::Marginal
        } else if lambda.re < 0.0 {
            Stability::Stable
        } else {
            Stability::Unstable
        }
    }
}

/// A coordinate is listed as dominant in a mode when its energy share is at least this fraction of
/// the largest share in that mode.
pub const DOMINANCE_THRESHOLD: f64 = 0.2;

/// Eigenvalues closer than this, relative to the largest |λ| of their system, are one repeated
/// eigenvalue: rounding splits an exactly repeated one by some ε·‖A‖ (1.5e-14·ρ for the two
/// bogie frames' pitch of rajdhani37), while the nearly equal modes of weakly coupled coaches
/// differ by 1e-9·ρ and more.
pub const REPEATED: f64 = 1e-10;

/// Why the modes of a model could not be computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ModeError {
    /// A matrix has the wrong shape or an entry that is not finite.
    #[error(transparent)]
    Matrix(#[from] MatrixError),
    /// The mass matrix is (numerically) singular, so the first-order system does not exist.
    #[error("the mass matrix is singular (coordinate {coordinate} has no independent inertia)")]
    SingularMass { coordinate: usize },
    /// [`ModeError::SingularMass`] with the coordinate named.
    #[error(
        "the mass matrix is singular: coordinate `{coordinate}` ({description}) has no independent inertia; is a mass or an inertia zero?"
    )]
    NoInertia {
        coordinate: &'static str,
        description: &'static str,
    },
    /// The eigenvalue iteration did not converge.
    #[error("the eigen-decomposition of the state matrix did not converge")]
    NoConvergence,
    /// A mode that decays or grows is as small as rounding makes a rigid-body mode next to the
    /// stiffest one, and the stiffness has no rigid-body mode: its stability cannot be told.
    #[error(
        "a mode at {frequency:.4e} Hz (Re λ = {growth_rate:.4e} 1/s) cannot be resolved beside the stiffest mode, at {top_hz:.4e} Hz: its growth rate is below the rounding of an eigen-decomposition that spans them both (100·ε·ρ², ρ the stiffest |λ|), so whether it decays is not known; the model spans more decades of frequency than double precision resolves (a stiffness far above the others, or the creep damping f/V of a vanishing running speed): lower that stiffness, or run faster"
    )]
    Unresolved {
        frequency: f64,
        growth_rate: f64,
        top_hz: f64,
    },
}

impl ModeError {
    /// This error with the coordinate of a singular mass matrix named from `info` (the index
    /// must be the model's, not a subsystem's).
    pub fn named(self, info: &ModelInfo) -> ModeError {
        match self {
            ModeError::SingularMass { coordinate } => match info.coordinates.get(coordinate) {
                Some(c) => ModeError::NoInertia {
                    coordinate: c.name,
                    description: c.description,
                },
                None => self,
            },
            other => other,
        }
    }
}

impl From<SingularMass> for ModeError {
    fn from(e: SingularMass) -> ModeError {
        ModeError::SingularMass {
            coordinate: e.coordinate,
        }
    }
}

impl From<DecompositionError> for ModeError {
    fn from(e: DecompositionError) -> ModeError {
        match e {
            DecompositionError::NoConvergence => ModeError::NoConvergence,
        }
    }
}

/// One coordinate's part in a mode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Participation {
    /// Index of the coordinate (a row of M).
    pub coordinate: usize,
    /// The coordinate's share of the modal kinetic energy, m_ii·|φ_i|² / Σ_j m_jj·|φ_j|², in 0..=1.
    pub share: f64,
}

/// A mode of the first-order system: one eigenvalue with Im λ ≥ 0 and its shape over q.
#[derive(Clone, Debug, PartialEq)]
pub struct Mode {
    /// The eigenvalue λ, 1/s (Re λ is the growth rate, Im λ the damped angular frequency).
    pub eigenvalue: Complex64,
    /// Undamped natural frequency |λ|/2π, Hz.
    pub natural_frequency: f64,
    /// Damped frequency Im λ/2π, Hz (0 for a real eigenvalue).
    pub damped_frequency: f64,
    /// Damping ratio −Re λ/|λ| (negative for an unstable mode, 1 for a real decaying one, 0 for
    /// a zero eigenvalue).
    pub damping_ratio: f64,
    /// Whether the mode decays, see [`Stability::of`].
    pub stability: Stability,
    /// The mode shape over q (the first n components of the eigenvector), scaled so that the
    /// coordinate with the largest energy share is exactly 1.
    pub shape: DVector<Complex64>,
    /// The coordinates whose energy share is at least [`DOMINANCE_THRESHOLD`] of the largest,
    /// largest share first.
    ///
    /// The share m_ii·|φ_i|² uses the diagonal of M, so a rotation (rad, kg·m²) and a translation
    /// (m, kg) compare by the energy they carry rather than by their numbers, and the ranking does
    /// not change when a coordinate's unit does.
    pub dominant: Vec<Participation>,
    /// How many modes of the system share this eigenvalue (to [`REPEATED`] of the largest |λ|):
    /// 1 for a simple one, 2 for the pitch of rajdhani37's two identical bogie frames. The shapes of repeated
    /// modes are any basis of their common space; they are given as the one that moves the
    /// fewest coordinates (Gauss–Jordan elimination with complete pivoting on the energy-weighted shapes). Equal eigenvalues of two subsystems that nothing
    /// couples count together (the roll of two identical cars not coupled laterally), as those
    /// of one subsystem do.
    pub multiplicity: usize,
}

/// Assembles the first-order state matrix A = [[0, I], [−M⁻¹K, −M⁻¹C]] (2n × 2n, 1/s and 1/s²)
/// of the state x = [q; q̇].
pub fn state_matrix(matrices: &Matrices) -> Result<DMatrix<f64>, ModeError> {
    matrices.check()?;
    Ok(first_order::state_matrix(matrices)?)
}

/// The eigenvalues λ and right eigenvectors Φ of the state matrix A, so A·Φ = Φ·diag(λ); rows
/// 0..n of Φ are the coordinates q, rows n..2n their velocities q̇ = λ·q.
pub fn state_eigen(matrices: &Matrices) -> Result<linalg::Eigen, ModeError> {
    Ok(linalg::eigen(&state_matrix(matrices)?)?)
}

/// A mode's growth rate is resolved where it exceeds this many times ε·ρ², the rounding of an
/// eigenvalue of a state matrix whose norm is of the order of ρ², the square of its largest |λ|
/// (the stiffest mode's ω²).
pub const RESOLVED: f64 = 100.0;

/// The |λ| at or below which an eigenvalue of a system with eigenvalues `values` and stiffness
/// `k` is zero to rounding ([`Stability::of`]). Rounding splits a rigid-body mode's double zero
/// into ±√ε·ρ, so [`ZERO_EIGENVALUE_TOLERANCE`]·ρ is zero where the stiffness leaves a
/// rigid-body motion free; where it leaves none, no eigenvalue is zero, and a mode below that
/// bound that decays or grows is judged by its growth rate, if rounding resolves it
/// ([`RESOLVED`]), or is an error that names it.
pub fn zero_below(values: &[Complex64], k: &DMatrix<f64>) -> Result<f64, ModeError> {
    let radius = values.iter().map(|v| v.norm()).fold(0.0, f64::max);
    let bound = ZERO_EIGENVALUE_TOLERANCE * radius;
    let hidden: Vec<Complex64> = values
        .iter()
        .copied()
        .filter(|l| l.norm() <= bound && l.re.abs() > MARGINAL_GROWTH_RATE)
        .collect();
    if hidden.is_empty() || has_null_space(k) {
        return Ok(bound);
    }
    let rounding = RESOLVED * f64::EPSILON * radius * radius.max(1.0);
    match hidden
        .iter()
        .filter(|l| l.re.abs() <= rounding)
        .max_by(|a, b| a.norm().total_cmp(&b.norm()))
    {
        Some(l) => Err(ModeError::Unresolved {
            frequency: l.norm() / (2.0 * PI),
            growth_rate: l.re,
            top_hz: radius / (2.0 * PI),
        }),
        None => Ok(0.0),
    }
}

/// Whether a stiffness matrix has a null space, as a rigid-body mode needs: a coordinate on no
/// spring, or a combination of them that the stiffness, equilibrated to a unit diagonal
/// (D^-½·K·D^-½, D = diag|K_ii|), maps to zero within n·ε. The equilibration takes out a
/// coordinate's own scale, so a very stiff coordinate beside soft ones does not read as
/// singularity, while the springs' couplings that leave a rigid-body motion free keep theirs.
fn has_null_space(k: &DMatrix<f64>) -> bool {
    let n = k.nrows();
    let diagonal: Vec<f64> = (0..n).map(|i| k[(i, i)].abs()).collect();
    if diagonal.contains(&0.0) {
        return true;
    }
    let equilibrated = DMatrix::from_fn(n, n, |i, j| {
        k[(i, j)] / (diagonal[i].sqrt() * diagonal[j].sqrt())
    });
    let singular = equilibrated.singular_values();
    let largest = singular.iter().copied().fold(0.0, f64::max);
    let smallest = singular.iter().copied().fold(f64::INFINITY, f64::min);
    smallest <= n as f64 * f64::EPSILON * largest
}

/// The eigenvalues of the model's first-order system, both of each conjugate pair, subsystem
/// by subsystem as [`modes`] finds them, but without shapes: what following one eigenvalue
/// through a parameter needs (the critical speed's Newton steps).
pub fn eigenvalues(matrices: &Matrices) -> Result<Vec<Complex64>, ModeError> {
    matrices.check()?;
    first_order::check_mass(matrices)?;
    let mut values = Vec::new();
    for subsystem in subsystems(matrices) {
        let found = linalg::eigenvalues(&state_matrix(&subsystem.matrices)?)?;
        // A growth rate that rounding does not resolve is an error here as in [`modes`]: a scan
        // would otherwise read its sign as the vehicle's stability.
        zero_below(&found, &subsystem.matrices.k)?;
        values.extend(found);
    }
    Ok(values)
}

/// Computes the modes of the model — one per eigenvalue of A with Im λ ≥ 0 — sorted by natural
/// frequency |λ|/2π (Hz), then by damped frequency. Each set of coordinates that M, C and K
/// couple is decomposed on its own (a vehicle's vertical and lateral motions, say), which is
/// exact and, the cost growing as the cube of the size, much cheaper.
pub fn modes(matrices: &Matrices) -> Result<Vec<Mode>, ModeError> {
    let (n, _, _) = matrices.check()?;
    first_order::check_mass(matrices)?;
    let mut modes = Vec::new();
    for subsystem in subsystems(matrices) {
        let eigen = state_eigen(&subsystem.matrices)?;
        modes.extend(
            modes_of(&eigen, &subsystem.matrices)?
                .into_iter()
                .map(|m| m.embedded(&subsystem.coordinates, n)),
        );
    }
    Ok(sorted(modes))
}

/// `modes` with each one's multiplicity counted and sorted by natural frequency, then by
/// damped frequency.
pub(crate) fn sorted(mut modes: Vec<Mode>) -> Vec<Mode> {
    // Two identical cars that nothing couples laterally have their car-body roll in two
    // subsystems; counted per subsystem, that roll would be simple while the same cars' wheelset
    // pairs, which share a subsystem, are tagged. So the multiplicity is counted over the whole
    // system, with the tolerance of its largest |λ|.
    let values: Vec<Complex64> = modes.iter().map(|m| m.eigenvalue).collect();
    let spectral_radius = values.iter().map(|v| v.norm()).fold(0.0, f64::max);
    let everything = (0..values.len()).collect();
    for cluster in linalg::clusters(&values, everything, REPEATED * spectral_radius.max(1.0)) {
        for &j in &cluster {
            modes[j].multiplicity = cluster.len();
        }
    }
    modes.sort_by(|a, b| {
        a.natural_frequency
            .total_cmp(&b.natural_frequency)
            .then(a.damped_frequency.total_cmp(&b.damped_frequency))
    });
    modes
}

/// The modes of a first-order system from its eigen-decomposition, in the order of Re λ;
/// the mass (M) of `matrices` weighs the coordinates' energy shares, and the stiffness tells
/// which eigenvalues may be zero ([`zero_below`]).
pub(crate) fn modes_of(eigen: &linalg::Eigen, matrices: &Matrices) -> Result<Vec<Mode>, ModeError> {
    let mass = &matrices.m;
    let n = mass.nrows();
    let spectral_radius = eigen.values.iter().map(|v| v.norm()).fold(0.0, f64::max);
    let zero = zero_below(&eigen.values, &matrices.k)?;
    let mass_diagonal: Vec<f64> = (0..n).map(|i| mass[(i, i)].abs()).collect();
    // Conjugate pairs have exactly opposite imaginary parts, so this keeps one of each pair and
    // every real eigenvalue.
    let kept: Vec<usize> = (0..eigen.values.len())
        .filter(|&j| eigen.values[j].im >= 0.0)
        .collect();
    let tolerance = REPEATED * spectral_radius.max(1.0);
    let mut modes = Vec::with_capacity(kept.len());
    for cluster in linalg::clusters(&eigen.values, kept, tolerance) {
        let shapes = DMatrix::from_fn(n, cluster.len(), |i, c| eigen.vectors[(i, cluster[c])]);
        let shapes = if cluster.len() > 1 {
            localised(shapes, &mass_diagonal)
        } else {
            shapes
        };
        for (c, &j) in cluster.iter().enumerate() {
            let shape = shapes.column(c).into_owned();
            let mut mode = mode_from(eigen.values[j], shape, &mass_diagonal, zero);
            mode.multiplicity = cluster.len();
            modes.push(mode);
        }
    }
    Ok(modes)
}

/// The basis of the space spanned by the columns of `shapes` (modes of one repeated eigenvalue)
/// that moves the fewest coordinates: Gauss–Jordan elimination with complete pivoting on the
/// energy-weighted components √m_ii·φ_i, so that each new shape has its own pivot coordinate,
/// where it is 1 and every other shape 0. Two uncoupled identical bogie frames come out as
/// "front frame pitch" and "rear frame pitch", a body whose roll and pitch repeat as roll and
/// pitch; the shapes are ordered by their pivot coordinate.
fn localised(mut shapes: DMatrix<Complex64>, mass_diagonal: &[f64]) -> DMatrix<Complex64> {
    let (n, m) = shapes.shape();
    let original = shapes.clone();
    let mut first_pivot = None;
    let weight: Vec<f64> = mass_diagonal.iter().map(|w| w.sqrt()).collect();
    let mut pivots: Vec<(usize, usize)> = Vec::with_capacity(m);
    for _ in 0..m {
        let free = (0..m).filter(|c| pivots.iter().all(|&(_, p)| p != *c));
        let Some((row, column, size)) = free
            .flat_map(|c| (0..n).map(move |i| (i, c)))
            .map(|(i, c)| (i, c, weight[i] * shapes[(i, c)].norm()))
            .max_by(|a, b| a.2.total_cmp(&b.2))
        else {
            break;
        };
        // Shapes that are (nearly) dependent on those already pivoted, as at a defective
        // eigenvalue, would come out as rounding noise: they keep their computed shapes.
        let first = *first_pivot.get_or_insert(size);
        if size.is_nan() || size <= 1e-10 * first {
            break;
        }
        let pivot = shapes[(row, column)];
        for i in 0..n {
            shapes[(i, column)] /= pivot;
        }
        for c in (0..m).filter(|&c| c != column) {
            let factor = shapes[(row, c)];
            for i in 0..n {
                let v = shapes[(i, column)];
                shapes[(i, c)] -= factor * v;
            }
        }
        pivots.push((row, column));
    }
    pivots.sort();
    let pivoted = |c: usize| pivots.iter().any(|&(_, p)| p == c);
    let order: Vec<usize> = pivots
        .iter()
        .map(|&(_, c)| c)
        .chain((0..m).filter(|&c| !pivoted(c)))
        .collect();
    DMatrix::from_fn(n, m, |i, c| {
        let column = order[c];
        if pivoted(column) {
            shapes[(i, column)]
        } else {
            original[(i, column)]
        }
    })
}

/// The mode that decides a system's stability: the least stable one (unstable before marginal
/// before stable) and, among those, the one with the smallest damping ratio. For a stable
/// system it is the least-damped mode, whose resonance a ride spectrum shows sharpest.
pub fn least_damped<'a>(modes: impl IntoIterator<Item = &'a Mode>) -> Option<&'a Mode> {
    modes.into_iter().max_by(|a, b| {
        a.stability
            .cmp(&b.stability)
            .then(b.damping_ratio.total_cmp(&a.damping_ratio))
    })
}

/// Builds a [`Mode`] from an eigenvalue and the q-part of its eigenvector.
fn mode_from(
    lambda: Complex64,
    shape: DVector<Complex64>,
    mass_diagonal: &[f64],
    zero_below: f64,
) -> Mode {
    let modulus = lambda.norm();
    let energies: Vec<f64> = shape
        .iter()
        .zip(mass_diagonal)
        .map(|(phi, m)| m * phi.norm_sqr())
        .collect();
    let total: f64 = energies.iter().sum();
    let largest = energies
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map(|(i, &e)| (i, e));

    let mut shape = shape;
    let mut dominant = Vec::new();
    if let Some((reference, largest_energy)) = largest.filter(|&(_, e)| total > 0.0 && e > 0.0) {
        // Dividing by the reference component makes the shape independent of the eigenvector's
        // arbitrary complex scale, so shapes from different runs compare directly.
        let scale = shape[reference];
        shape.iter_mut().for_each(|phi| *phi /= scale);
        dominant = energies
            .iter()
            .enumerate()
            .filter(|&(_, &e)| e >= DOMINANCE_THRESHOLD * largest_energy)
            .map(|(coordinate, &e)| Participation {
                coordinate,
                share: e / total,
            })
            .collect();
        dominant.sort_by(|a, b| {
            b.share
                .total_cmp(&a.share)
                .then(a.coordinate.cmp(&b.coordinate))
        });
    }

    let stability = Stability::of(lambda, zero_below);
    let zero = modulus <= zero_below;
    Mode {
        eigenvalue: lambda,
        natural_frequency: modulus / (2.0 * PI),
        damped_frequency: lambda.im / (2.0 * PI),
        // A zero eigenvalue's ratio would be the sign of its rounding.
        damping_ratio: if zero { 0.0 } else { -lambda.re / modulus },
        stability,
        shape,
        dominant,
        multiplicity: 1,
    }
}

/// "car body bounce", "car body first vertical bending": how a mode name calls coordinate `i`
/// of `info`.
fn coordinate_name(info: &ModelInfo, i: usize) -> String {
    // A bending coordinate is one shape of its body's, which its description names ("car
    // body first vertical bending"); the others are a body's motion.
    match info.coordinates.get(i) {
        Some(c) if c.motion == Motion::Bending => c.description.to_string(),
        Some(c) => format!("{} {}", c.body, c.motion.mode_word()),
        None => format!("coordinate {i}"),
    }
}

impl Mode {
    /// "car body bounce", "front bogie frame yaw with wheel axle 1 lateral": the body and motion
    /// of the dominant coordinate, and of the second one when it carries at least half as much
    /// energy; "—" for a mode without shape. Where the two are the same motion of two bodies
    /// (the bounce of two bogie frames), the name says whether they move in phase or in
    /// anti-phase, which tells a symmetric pair's two modes apart. An oscillating lateral mode
    /// with a yaw among its dominant coordinates is named with that yaw ("wheel axle lateral
    /// and yaw"), however small its share: that is how hunting looks, and what an engineer
    /// looks for in the table.
    pub fn name(&self, info: &ModelInfo) -> String {
        let Some(first) = self.dominant.first() else {
            return "—".to_string();
        };
        let coordinate = |p: &Participation| info.coordinates.get(p.coordinate);
        let second = self
            .dominant
            .get(1)
            .filter(|second| second.share >= 0.5 * first.share)
            .or_else(|| self.hunting_yaw(info));
        let mut name = coordinate_name(info, first.coordinate);
        if let Some(second) = second {
            name = match (coordinate(first), coordinate(second)) {
                // A bending shape keeps its own name beside the other coordinate.
                (Some(c1), Some(c2))
                    if c1.motion == Motion::Bending || c2.motion == Motion::Bending =>
                {
                    format!("{name} with {}", coordinate_name(info, second.coordinate))
                }
                (Some(c1), Some(c2)) if c1.body == c2.body => format!(
                    "{} {} and {}",
                    c1.body,
                    c1.motion.mode_word(),
                    c2.motion.mode_word()
                ),
                (Some(c1), Some(c2)) if c1.motion == c2.motion => {
                    let ratio = self.shape[second.coordinate] / self.shape[first.coordinate];
                    let phase = ratio.arg().abs().to_degrees();
                    let relation = if phase <= 45.0 {
                        ", in phase"
                    } else if phase >= 135.0 {
                        ", in anti-phase"
                    } else {
                        ""
                    };
                    format!(
                        "{name} with {}{relation}",
                        coordinate_name(info, second.coordinate)
                    )
                }
                _ => format!("{name} with {}", coordinate_name(info, second.coordinate)),
            };
        }
        name
    }

    /// The yaw that names a hunting mode beside its lateral dominant coordinate: the largest
    /// yaw among the dominant coordinates of an oscillating mode whose dominant coordinate is a
    /// lateral one (the same body's first); `None` for any other mode.
    fn hunting_yaw(&self, info: &ModelInfo) -> Option<&Participation> {
        let motion = |p: &Participation| info.coordinates.get(p.coordinate).map(|c| c.motion);
        let body = |p: &Participation| info.coordinates.get(p.coordinate).map(|c| c.body);
        let first = self.dominant.first()?;
        if self.is_aperiodic() || motion(first) != Some(Motion::Lateral) {
            return None;
        }
        let yaws = || {
            self.dominant
                .iter()
                .filter(|p| motion(p) == Some(Motion::Yaw))
        };
        yaws()
            .find(|p| body(p) == body(first))
            .or_else(|| yaws().next())
    }

    /// This mode of a subsystem made of the model's `coordinates` (in the subsystem's order) as a
    /// mode of the whole model with `n` coordinates: zero shape elsewhere, indices the model's.
    pub(crate) fn embedded(mut self, coordinates: &[usize], n: usize) -> Mode {
        let mut shape = DVector::zeros(n);
        for (local, &global) in coordinates.iter().enumerate() {
            shape[global] = self.shape[local];
        }
        self.shape = shape;
        for p in &mut self.dominant {
            p.coordinate = coordinates[p.coordinate];
        }
        self
    }

    /// Whether λ is real to rounding: the mode decays (or grows) without oscillating.
    pub fn is_aperiodic(&self) -> bool {
        self.eigenvalue.im.abs() <= 1e-9 * self.eigenvalue.norm()
    }
}

/// Eigenvalues closer than this, relative to |λ|, print alike in a table of four or five
/// significant digits, so modes of one name there need more than their eigenvalue to tell them
/// apart.
const ALIKE: f64 = 1e-4;

/// The names of `modes` as one table lists them: each one's [`Mode::name`], and where modes of
/// (nearly) one eigenvalue would share a name (train3's wheel axle yaws, alike in every coach),
/// the dominant coordinate that tells them apart ("…; also wheel axle 2 of coach 3 yaw"), and
/// failing one, their order among the modes so named ("… #2 of 3"), so that no two modes of a
/// table read alike. Modes of one name at different eigenvalues (the car body's yaw at 2.2 and
/// 4.4 Hz) keep it: their frequencies tell them apart.
pub fn names(modes: &[Mode], info: &ModelInfo) -> Vec<String> {
    let mut names: Vec<String> = modes.iter().map(|m| m.name(info)).collect();
    let close = |i: usize, j: usize| {
        let (a, b) = (modes[i].eigenvalue, modes[j].eigenvalue);
        (a - b).norm() <= ALIKE * a.norm().max(b.norm())
    };
    let alike = |names: &[String]| -> Vec<Vec<usize>> {
        let mut groups: Vec<Vec<usize>> = Vec::new();
        for (i, name) in names.iter().enumerate() {
            match groups
                .iter_mut()
                .find(|g| names[g[0]] == *name && close(g[0], i))
            {
                Some(group) => group.push(i),
                None => groups.push(vec![i]),
            }
        }
        groups.retain(|g| g.len() > 1);
        groups
    };
    // Each round names, for every group still alike, the first dominant coordinate in which its
    // modes differ; a few rounds separate all but modes of the same coordinates.
    for _ in 0..4 {
        let groups = alike(&names);
        if groups.is_empty() {
            return names;
        }
        for group in groups {
            let at = |i: usize, k: usize| modes[i].dominant.get(k).map(|p| p.coordinate);
            let longest = group.iter().map(|&i| modes[i].dominant.len()).max();
            let differs = (0..longest.unwrap_or(0))
                .find(|&k| group.iter().any(|&i| at(i, k) != at(group[0], k)));
            if let Some(k) = differs {
                for &i in &group {
                    if let Some(c) = at(i, k) {
                        names[i] = format!("{}; also {}", names[i], coordinate_name(info, c));
                    }
                }
            }
        }
    }
    for group in alike(&names) {
        let n = group.len();
        for (j, &i) in group.iter().enumerate() {
            names[i] = format!("{} #{} of {n}", names[i], j + 1);
        }
    }
    names
}

/// What a vehicle that is not stable at speed V (m/s) is, from its least-damped `mode` and
/// the mode's `name`: "the vehicle is unstable: at … m/s (… km/h), mode `…` (… Hz, Re λ = …
/// 1/s, damping ratio …) grows without bound, so no steady-state response to the track exists".
pub fn not_stable(speed: f64, mode: &Mode, name: &str) -> String {
    let kmh = crate::units::kmh(speed);
    let kmh = if kmh >= 0.1 {
        format!("{kmh:.1}")
    } else {
        format!("{kmh:.3e}")
    };
    // Four decimals read well for a vehicle's modes; a model set to absurd values (a mass of
    // 1e-300 kg) has frequencies that would print as 0.0000 or with 280 digits.
    let hz = mode.natural_frequency;
    let hz = if hz == 0.0 || (1e-3..1e6).contains(&hz) {
        format!("{hz:.4}")
    } else {
        format!("{hz:.4e}")
    };
    let at = format!(
        "at {kmh} km/h, mode `{name}` ({hz} Hz, Re λ = {:+.4e} 1/s, damping ratio {:.4})",
        mode.eigenvalue.re, mode.damping_ratio
    );
    match mode.stability {
        Stability::Stable => format!("the vehicle is stable: {at} is its least-damped mode"),
        Stability::Marginal => format!(
            "the vehicle is only marginally stable: {at} neither decays nor grows to the precision of the computation (|Re λ| ≤ {MARGINAL_GROWTH_RATE:e} 1/s, or |λ| zero to rounding: an undamped or a rigid-body mode), so its response to the track has no steady state"
        ),
        Stability::Unstable => format!(
            "the vehicle is unstable: {at} grows without bound, so no steady-state response to the track exists"
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A model with the given M, C, K, no inputs and every coordinate as an output.
    fn model(m: DMatrix<f64>, c: DMatrix<f64>, k: DMatrix<f64>) -> Matrices {
        let n = m.nrows();
        Matrices {
            m,
            c,
            k,
            ku: DMatrix::zeros(n, 0),
            cu: DMatrix::zeros(n, 0),
            static_load: DVector::zeros(n),
            co: DMatrix::identity(n, n),
            input_positions: Vec::new(),
        }
    }

    fn one_dof(m: f64, c: f64, k: f64) -> Matrices {
        model(
            DMatrix::from_element(1, 1, m),
            DMatrix::from_element(1, 1, c),
            DMatrix::from_element(1, 1, k),
        )
    }

    fn close(actual: f64, expected: f64, relative: f64) -> bool {
        (actual - expected).abs() <= relative * expected.abs().max(f64::MIN_POSITIVE)
    }

    #[test]
    fn one_dof_frequency_and_damping_ratio() {
        let (m, c, k) = (250.0, 800.0, 1.6e5);
        let modes = modes(&one_dof(m, c, k)).unwrap();
        assert_eq!(modes.len(), 1);
        let mode = &modes[0];
        let omega_n = (k / m).sqrt();
        let zeta = c / (2.0 * (k * m).sqrt());
        assert!(close(mode.natural_frequency, omega_n / (2.0 * PI), 1e-12));
        assert!(close(mode.damping_ratio, zeta, 1e-10));
        let damped = omega_n * (1.0 - zeta * zeta).sqrt() / (2.0 * PI);
        assert!(close(mode.damped_frequency, damped, 1e-12));
        assert_eq!(mode.stability, Stability::Stable);
        assert_eq!(mode.dominant.len(), 1);
        assert_eq!(mode.dominant[0].coordinate, 0);
        assert!(close(mode.dominant[0].share, 1.0, 1e-12));
        assert!((mode.shape[0] - Complex64::new(1.0, 0.0)).norm() < 1e-15);
    }

    #[test]
    fn two_dof_chain_with_proportional_damping() {
        // Two unit masses, springs k to ground and k between them: ω² = k/m and 3k/m with shapes
        // [1, 1] and [1, −1]; Rayleigh damping C = αM + βK gives ζ = α/(2ω) + βω/2.
        let (mass, k, alpha, beta) = (1.0, 1.0, 0.1, 0.01);
        let m = DMatrix::identity(2, 2) * mass;
        let kk = DMatrix::from_row_slice(2, 2, &[2.0 * k, -k, -k, 2.0 * k]);
        let c = &m * alpha + &kk * beta;
        let modes = modes(&model(m, c, kk)).unwrap();
        assert_eq!(modes.len(), 2);
        for (mode, (omega, sign)) in modes
            .iter()
            .zip([((k / mass).sqrt(), 1.0), ((3.0 * k / mass).sqrt(), -1.0)])
        {
            let zeta = alpha / (2.0 * omega) + beta * omega / 2.0;
            let expected = Complex64::new(-zeta * omega, omega * (1.0 - zeta * zeta).sqrt());
            assert!(
                (mode.eigenvalue - expected).norm() < 1e-12,
                "{:?} vs {expected}",
                mode.eigenvalue
            );
            assert!(close(mode.natural_frequency, omega / (2.0 * PI), 1e-12));
            assert!(close(mode.damping_ratio, zeta, 1e-10));
            assert_eq!(mode.stability, Stability::Stable);
            // Equal amplitude in both coordinates: both dominant, half the energy each.
            assert_eq!(mode.dominant.len(), 2);
            for p in &mode.dominant {
                assert!(close(p.share, 0.5, 1e-10));
            }
            let other = if mode.dominant[0].coordinate == 0 {
                1
            } else {
                0
            };
            assert!((mode.shape[other] - Complex64::new(sign, 0.0)).norm() < 1e-10);
        }
    }

    #[test]
    fn identical_uncoupled_oscillators_are_one_repeated_eigenvalue() {
        // Two identical mass–spring–dampers that nothing couples are two subsystems; a third,
        // stiffer one is not their twin. Their common eigenvalue counts twice, as it would if a
        // weightless link made them one subsystem.
        let diagonal = |values: [f64; 3]| DMatrix::from_diagonal(&DVector::from_row_slice(&values));
        let apart = model(
            diagonal([3.0, 3.0, 3.0]),
            diagonal([1.0, 1.0, 1.0]),
            diagonal([50.0, 50.0, 80.0]),
        );
        assert_eq!(subsystems(&apart).len(), 3);
        let found = modes(&apart).unwrap();
        let twins: Vec<_> = found.iter().filter(|m| m.multiplicity == 2).collect();
        assert_eq!(twins.len(), 2, "{found:?}");
        let single = found.iter().find(|m| m.multiplicity == 1).unwrap();
        assert!(single.shape[2].norm() == 1.0, "{single:?}");
    }

    #[test]
    fn the_eigenvalues_alone_are_the_modes_and_their_conjugates() {
        // Three uncoupled mass–spring–dampers, one overdamped: λ = −c/2m ± √((c/2m)² − k/m)
        // each, both of each pair, as `modes` has them (one per pair, Im λ ≥ 0).
        let diagonal = |values: [f64; 3]| DMatrix::from_diagonal(&DVector::from_row_slice(&values));
        let (m, c, k) = ([3.0, 2.0, 1.0], [1.0, 0.5, 9.0], [50.0, 80.0, 4.0]);
        let system = model(diagonal(m), diagonal(c), diagonal(k));
        let mut values = eigenvalues(&system).unwrap();
        let mut expected: Vec<Complex64> = (0..3)
            .flat_map(|i| {
                let half = c[i] / (2.0 * m[i]);
                let root = Complex64::new(half * half - k[i] / m[i], 0.0).sqrt();
                [-half + root, -half - root]
            })
            .collect();
        let order =
            |a: &Complex64, b: &Complex64| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im));
        values.sort_by(order);
        expected.sort_by(order);
        assert_eq!(values.len(), 6);
        for (v, e) in values.iter().zip(&expected) {
            assert!((v - e).norm() <= 1e-12 * e.norm(), "{v} against {e}");
        }
        for mode in modes(&system).unwrap() {
            assert!(values.iter().any(|v| (v - mode.eigenvalue).norm() <= 1e-12));
        }
    }

    #[test]
    fn a_mode_at_an_absurd_frequency_is_named_in_scientific_notation() {
        // An undamped 1e-300 kg mass on 1 N/m: f = √(1e300)/2π = 1.5915e149 Hz, marginal.
        let mode = &modes(&one_dof(1e-300, 0.0, 1.0)).unwrap()[0];
        let message = not_stable(30.0, mode, "mass bounce");
        assert!(message.contains("(1.5915e149 Hz,"), "{message}");
        assert!(message.contains("only marginally stable"), "{message}");
        let mode = &modes(&one_dof(1.0, 0.1, 4.0)).unwrap()[0];
        assert!(not_stable(30.0, mode, "m").contains("(0.3183 Hz,"));
    }

    #[test]
    fn negative_damping_is_unstable() {
        let modes = modes(&one_dof(1.0, -0.2, 4.0)).unwrap();
        assert_eq!(modes.len(), 1);
        assert_eq!(modes[0].stability, Stability::Unstable);
        assert!(modes[0].damping_ratio < 0.0);
        assert!(close(modes[0].damping_ratio, -0.2 / (2.0 * 2.0), 1e-10));
    }

    #[test]
    fn undamped_and_rigid_modes_are_marginal_never_stable() {
        let undamped = modes(&one_dof(2.0, 0.0, 8.0)).unwrap();
        assert_eq!(undamped[0].stability, Stability::Marginal);
        // A free mass: a double zero eigenvalue, which rounding may split either way.
        let free = modes(&one_dof(2.0, 0.0, 0.0)).unwrap();
        assert!(
            free.iter().all(|m| m.stability == Stability::Marginal),
            "{free:?}"
        );
        assert!(free.iter().all(|m| m.damping_ratio == 0.0));
        // A damped free mass: λ = 0 (marginal) and λ = −c/m (stable).
        let damped = modes(&one_dof(2.0, 3.0, 0.0)).unwrap();
        assert_eq!(damped.len(), 2);
        assert_eq!(damped[0].stability, Stability::Marginal);
        assert_eq!(damped[1].stability, Stability::Stable);
        assert_eq!(
            least_damped(&damped).map(|m| m.stability),
            Some(Stability::Marginal)
        );
        assert!(damped[0].natural_frequency.abs() < 1e-12);
        assert!(close(damped[1].natural_frequency, 1.5 / (2.0 * PI), 1e-12));
    }

    /// A soft mode (m = 1 kg, k = 1e-4 N/m, c = 2e-3 N·s/m: |λ| ≈ 0.01 rad/s, ζ ≈ 0.1) beside a
    /// stiff one of ω rad/s, coupled by a spring of κ = 1e-6 N/m so that one decomposition
    /// holds both (the soft mode's stiffness is then k + κ − κ²/ω² ≈ 1.01e-4 N/m).
    fn soft_beside_stiff(omega: f64) -> Matrices {
        let kappa = 1e-6;
        model(
            DMatrix::identity(2, 2),
            DMatrix::from_diagonal(&DVector::from_vec(vec![2e-3, 0.0])),
            DMatrix::from_row_slice(2, 2, &[1e-4 + kappa, -kappa, -kappa, omega * omega + kappa]),
        )
    }

    #[test]
    fn a_soft_mode_beside_a_stiff_one_is_judged_by_its_growth_rate_or_refused() {
        // At ω = 1.5e5 rad/s the soft mode lies below 1e-7·ρ = 0.015 rad/s, where a rigid-body
        // mode's rounding would put it; with no rigid-body mode in K it is judged by its
        // Re λ = −1e-3 1/s, which rounding resolves (100·ε·ρ² = 5e-4 1/s): stable, with its
        // own damping ratio.
        let found = modes(&soft_beside_stiff(1.5e5)).unwrap();
        let soft = &found[0];
        assert!(soft.natural_frequency * 2.0 * PI <= ZERO_EIGENVALUE_TOLERANCE * 1.5e5);
        assert_eq!(soft.stability, Stability::Stable, "{soft:?}");
        let k_soft: f64 = 1.01e-4 - 1e-12 / 2.25e10;
        // To the rounding of the decomposition, ε·ρ² = 5e-6 1/s on Re λ: 5e-4 on ζ here.
        let zeta = 2e-3 / (2.0 * k_soft.sqrt());
        let rounding = f64::EPSILON * 2.25e10 / k_soft.sqrt();
        assert!((soft.damping_ratio - zeta).abs() <= rounding, "{soft:?}");
        // At ω = 1e7 rad/s rounding (100·ε·ρ² = 2.2 1/s) hides its growth rate: an error
        // naming it, not a verdict.
        match modes(&soft_beside_stiff(1e7)) {
            Err(ModeError::Unresolved {
                frequency,
                growth_rate,
                top_hz,
            }) => {
                assert!(
                    close(frequency, 1.01e-4f64.sqrt() / (2.0 * PI), 1e-3),
                    "{frequency}"
                );
                // Rounding may have given it either sign: that is the point.
                assert!(growth_rate.abs() < 0.1, "{growth_rate}");
                assert!(close(top_hz, 1e7 / (2.0 * PI), 1e-2), "{top_hz}");
            }
            other => panic!("{other:?}"),
        }
        // A free mass beside the same stiff one is a rigid-body mode: marginal, as always.
        let mut free = soft_beside_stiff(1e7);
        free.k[(0, 0)] = 0.0;
        let found = modes(&free).unwrap();
        assert_eq!(found[0].stability, Stability::Marginal);
        // And a rigid-body motion of two coupled masses, which no diagonal entry shows.
        let mut pair = model(
            DMatrix::identity(2, 2),
            DMatrix::zeros(2, 2),
            DMatrix::from_row_slice(2, 2, &[1e4, -1e4, -1e4, 1e4]),
        );
        pair.c[(0, 0)] = 1e-3;
        assert!(has_null_space(&pair.k));
        assert!(!has_null_space(&soft_beside_stiff(1e7).k));
    }

    #[test]
    fn growth_is_judged_by_an_absolute_rate() {
        // Re λ = −c/2m = +2e-6 1/s beside |λ| = 1e4 rad/s: slow, but it grows. A tolerance
        // relative to |λ| (1e-9·|λ| = 1e-5) called it stable.
        let slow = modes(&one_dof(1.0, -4e-6, 1e8)).unwrap();
        assert!(close(slow[0].eigenvalue.re, 2e-6, 1e-6), "{slow:?}");
        assert_eq!(slow[0].stability, Stability::Unstable);
        // Re λ = +5e-7 1/s lies inside the marginal band.
        let marginal = modes(&one_dof(1.0, -1e-6, 1e8)).unwrap();
        assert_eq!(marginal[0].stability, Stability::Marginal);
        assert_eq!(
            Stability::of(Complex64::new(-2e-6, 3.0), ZERO_EIGENVALUE_TOLERANCE * 3.0),
            Stability::Stable
        );
    }

    #[test]
    fn overdamped_mode_gives_two_real_modes() {
        // λ² + 3λ + 1 = 0: λ = (−3 ± √5)/2.
        let modes = modes(&one_dof(1.0, 3.0, 1.0)).unwrap();
        assert_eq!(modes.len(), 2);
        let slow = (3.0 - 5f64.sqrt()) / 2.0;
        let fast = (3.0 + 5f64.sqrt()) / 2.0;
        for (mode, rate) in modes.iter().zip([slow, fast]) {
            assert_eq!(mode.damped_frequency, 0.0);
            assert!(close(mode.damping_ratio, 1.0, 1e-12));
            assert!(close(mode.natural_frequency, rate / (2.0 * PI), 1e-12));
            assert_eq!(mode.stability, Stability::Stable);
        }
    }

    #[test]
    fn modes_are_sorted_by_frequency() {
        let m = DMatrix::from_diagonal(&DVector::from_vec(vec![1.0, 2.0, 0.5]));
        let k = DMatrix::from_diagonal(&DVector::from_vec(vec![900.0, 20.0, 50.0]));
        let c = DMatrix::from_diagonal(&DVector::from_vec(vec![1.0, 0.5, 0.2]));
        let modes = modes(&model(m, c, k)).unwrap();
        assert_eq!(modes.len(), 3);
        assert!(
            modes
                .windows(2)
                .all(|w| w[0].natural_frequency <= w[1].natural_frequency)
        );
        let order: Vec<usize> = modes.iter().map(|m| m.dominant[0].coordinate).collect();
        assert_eq!(order, [1, 2, 0]);
    }

    #[test]
    fn energy_shares_do_not_depend_on_coordinate_units() {
        // Rescaling coordinate 1 (q₁ = q₁'/s, e.g. radians to milliradians) turns M into S·M·S and
        // K into S·K·S with S = diag(1, 1/s): the raw amplitudes change by s, the shares must not.
        let m = DMatrix::from_row_slice(2, 2, &[2.0, 0.0, 0.0, 3.0]);
        let k = DMatrix::from_row_slice(2, 2, &[5.0, -1.5, -1.5, 4.0]);
        let c = &k * 0.01;
        let s = DMatrix::from_diagonal(&DVector::from_vec(vec![1.0, 1e-3]));
        let original = modes(&model(m.clone(), c.clone(), k.clone())).unwrap();
        let rescaled = modes(&model(&s * &m * &s, &s * &c * &s, &s * &k * &s)).unwrap();
        for (a, b) in original.iter().zip(&rescaled) {
            assert!(close(a.natural_frequency, b.natural_frequency, 1e-10));
            assert_eq!(a.dominant.len(), b.dominant.len());
            for (pa, pb) in a.dominant.iter().zip(&b.dominant) {
                assert_eq!(pa.coordinate, pb.coordinate);
                assert!(close(pa.share, pb.share, 1e-8));
            }
            let total: f64 = a.dominant.iter().map(|p| p.share).sum();
            assert!(total <= 1.0 + 1e-12);
        }
    }

    #[test]
    fn eigenvectors_satisfy_the_state_equation() {
        let m = DMatrix::from_row_slice(2, 2, &[2.0, 0.3, 0.3, 1.0]);
        let k = DMatrix::from_row_slice(2, 2, &[40.0, -3.0, 5.0, 20.0]);
        let c = DMatrix::from_row_slice(2, 2, &[0.4, 1.5, -1.5, 0.2]);
        let matrices = model(m, c, k);
        let a = state_matrix(&matrices)
            .unwrap()
            .map(|x| Complex64::new(x, 0.0));
        let eigen = state_eigen(&matrices).unwrap();
        let lambda = DMatrix::from_diagonal(&DVector::from_vec(eigen.values.clone()));
        let residual = &a * &eigen.vectors - &eigen.vectors * lambda;
        assert!(residual.camax() < 1e-12 * a.camax(), "{residual}");
    }

    #[test]
    fn bad_matrices_are_errors() {
        let mut wrong = one_dof(1.0, 1.0, 1.0);
        wrong.k = DMatrix::zeros(2, 2);
        assert!(matches!(
            modes(&wrong),
            Err(ModeError::Matrix(MatrixError::Shape { name: "K", .. }))
        ));
        assert!(matches!(
            modes(&one_dof(0.0, 1.0, 1.0)),
            Err(ModeError::SingularMass { coordinate: 0 })
        ));
        assert!(matches!(
            modes(&one_dof(1.0, f64::NAN, 1.0)),
            Err(ModeError::Matrix(MatrixError::NotFinite { name: "C", .. }))
        ));
    }
}
