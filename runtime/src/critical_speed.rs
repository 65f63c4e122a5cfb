//! The critical speed: the lowest speed at which a mode of the vehicle grows, found once for
//! every caller (`modes --speeds`, the report's stability section, the optimiser's limit). A
//! scan over a range of speeds, on the eigenvalues alone; a bisection of the first step from a
//! stable to an unstable speed; then Newton's method on the growth rate of the crossing mode,
//! Re λ(V) = 0, with the exact ∂λ/∂V of [`crate::stability::eigenvalue_derivatives`], to
//! rounding. The value is so a smooth function of the parameters, and its derivative
//! dV*/dp = −(∂Re λ/∂p)/(∂Re λ/∂V) (the implicit function theorem, the speed being a parameter
//! like the others) is the derivative of the value every caller sees.
//!
//! One set of tolerances, [`TOLERANCES`], for every caller; a report prints them.

use num_complex::Complex64;
use rayon::prelude::*;

use crate::model::{Model, ParameterError};
use crate::modes::{self, ModeError, Stability};
use crate::stability::{self, StabilityError};

/// The tolerances of every critical-speed search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    /// The bisection stops when its bracket is this fraction of the scan's step wide.
    pub bisection_of_step: f64,
    /// Newton's method has converged when its step is below this fraction of the speed …
    pub newton_relative: f64,
    /// … or when its steps stop shrinking below this fraction (the eigenvalues' rounding, about
    /// 1e-12 of the largest |λ|, moves the crossing by 1e-9 of the speed or so).
    pub rounding_relative: f64,
    /// The most Newton steps.
    pub newton_steps: usize,
    /// Where Newton's method does not converge, the bisection goes on to this fraction of the
    /// speed.
    pub fallback_relative: f64,
}

/// The tolerances of every critical-speed search.
pub const TOLERANCES: Tolerances = Tolerances {
    bisection_of_step: 1.0 / 16.0,
    newton_relative: 1e-10,
    rounding_relative: 1e-7,
    newton_steps: 30,
    fallback_relative: 1e-9,
};

/// The speeds a search scans: `low`, `low + step`, … up to `high`, which is always scanned,
/// m/s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedScan {
    low: f64,
    high: f64,
    step: f64,
}

/// The most speeds one scan may hold.
pub const MOST_SPEEDS: usize = 100_000;

impl SpeedScan {
    /// The scan from `low` to `high` in steps of `step`, m/s: 0 < low < high, step > 0, and at
    /// most [`MOST_SPEEDS`] speeds.
    pub fn new(low: f64, high: f64, step: f64) -> Result<SpeedScan, CriticalSpeedError> {
        let bad = CriticalSpeedError::Scan { low, high, step };
        if !(low > 0.0 && high > low && high.is_finite() && step > 0.0 && step.is_finite()) {
            return Err(bad);
        }
        if (high - low) / step >= MOST_SPEEDS as f64 {
            return Err(CriticalSpeedError::TooManySpeeds {
                count: ((high - low) / step).floor() + 1.0,
            });
        }
        Ok(SpeedScan { low, high, step })
    }

    /// The lowest speed, m/s.
    pub fn low(&self) -> f64 {
        self.low
    }

    /// The highest speed, m/s.
    pub fn high(&self) -> f64 {
        self.high
    }

    /// The step, m/s.
    pub fn step(&self) -> f64 {
        self.step
    }

    /// The speeds scanned, ascending, m/s.
    pub fn speeds(&self) -> Vec<f64> {
        let count = ((self.high - self.low) / self.step * (1.0 + 1e-12)).floor() as usize;
        let mut speeds: Vec<f64> = (0..=count)
            .map(|i| self.low + i as f64 * self.step)
            .collect();
        if speeds
            .last()
            .is_some_and(|&v| v < self.high * (1.0 - 1e-12))
        {
            speeds.push(self.high);
        }
        speeds
    }
}

/// Why a critical speed could not be found.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CriticalSpeedError {
    /// The model declares no running speed: nothing depends on the speed.
    #[error("the model declares no running speed, so it has no critical speed")]
    NoRunningSpeed,
    /// The scan is not a range of speeds.
    #[error(
        "a scan runs from a positive speed to a higher one in positive steps, not {low}–{high} m/s in steps of {step} m/s"
    )]
    Scan { low: f64, high: f64, step: f64 },
    /// The scan holds too many speeds.
    #[error("the scan holds {count} speeds, more than {MOST_SPEEDS}: take a larger step")]
    TooManySpeeds { count: f64 },
    /// A speed of the scan is outside the running speed's range.
    #[error(transparent)]
    Speed(#[from] ParameterError),
    /// The eigenvalues at a speed could not be computed.
    #[error("at {:.1} km/h: {source}", crate::units::kmh(*speed))]
    Modes {
        speed: f64,
        #[source]
        source: ModeError,
    },
    /// The crossing mode's eigenvalue has no derivative (it is repeated).
    #[error(transparent)]
    Stability(#[from] StabilityError),
    /// Newton's method did not converge on a crossing near the bisection's bracket: the
    /// crossing mode's growth rate does not cross zero there.
    #[error(
        "the critical speed near {speed:.2} m/s could not be refined: the crossing mode's growth rate does not cross zero there"
    )]
    Refinement { speed: f64 },
    /// Unstable at the scan's lowest speed, and Newton's method found no crossing below it: the
    /// critical speed is lower than the scan and not known.
    #[error(
        "the vehicle is unstable already at {speed:.2} m/s, the lowest speed scanned, and no crossing below it was found: scan from a lower speed"
    )]
    UnstableThroughout { speed: f64 },
}

/// One speed of a scan and the eigenvalues of the vehicle there.
#[derive(Clone, Debug, PartialEq)]
pub struct ScanPoint {
    /// m/s.
    pub speed: f64,
    /// Every eigenvalue of the first-order system, both of each conjugate pair, 1/s.
    pub eigenvalues: Vec<Complex64>,
}

impl ScanPoint {
    /// Whether some mode grows here.
    pub fn is_unstable(&self) -> bool {
        unstable(&self.eigenvalues).is_some()
    }

    /// The damping ratios −Re λ/|λ| of the modes (one per conjugate pair, rigid-body modes of
    /// zero eigenvalue left out), smallest first.
    pub fn damping_ratios(&self) -> Vec<f64> {
        let radius = spectral_radius(&self.eigenvalues);
        let mut ratios: Vec<f64> = self
            .eigenvalues
            .iter()
            .filter(|l| l.im >= 0.0 && l.norm() > modes::ZERO_EIGENVALUE_TOLERANCE * radius)
            .map(|l| -l.re / l.norm())
            .collect();
        ratios.sort_by(f64::total_cmp);
        ratios
    }
}

/// Where a mode first grows.
#[derive(Clone, Debug, PartialEq)]
pub struct Crossing {
    /// The critical speed V*, m/s, where the crossing mode's growth rate is zero.
    pub speed: f64,
    /// The crossing mode's eigenvalue at V* (Re λ zero to rounding), 1/s.
    pub eigenvalue: Complex64,
    /// The bisection's bracket: the highest speed seen stable below the crossing (`None` when
    /// the lowest speed scanned is already unstable, and V* then lies below the scan) and the
    /// lowest seen unstable, m/s.
    pub stable_below: Option<f64>,
    pub unstable_at: f64,
    /// The Newton steps taken.
    pub newton_steps: usize,
    /// Whether Newton's method refined the crossing; where it did not, `speed` is the
    /// bisection's, to [`Tolerances::fallback_relative`], and `eigenvalue` the growing mode's
    /// there.
    pub refined: bool,
}

/// The critical speed of a scan.
#[derive(Clone, Debug, PartialEq)]
pub enum CriticalSpeed {
    /// No mode grows at any speed scanned, up to the top, m/s.
    StableThrough { top: f64 },
    /// A mode first grows at the crossing.
    At(Crossing),
}

impl CriticalSpeed {
    /// The critical speed, or the top of the scan when none was found there, m/s.
    pub fn speed(&self) -> f64 {
        match self {
            CriticalSpeed::StableThrough { top } => *top,
            CriticalSpeed::At(c) => c.speed,
        }
    }
}

/// A scan and the critical speed found in it.
#[derive(Clone, Debug, PartialEq)]
pub struct Search {
    pub scan: Vec<ScanPoint>,
    pub critical: CriticalSpeed,
}

/// The eigenvalues of `model` at each speed of `scan`, the speeds in parallel over the cores.
pub fn scan(model: &Model, scan: &SpeedScan) -> Result<Vec<ScanPoint>, CriticalSpeedError> {
    model
        .info()
        .running_speed()
        .ok_or(CriticalSpeedError::NoRunningSpeed)?;
    // Collected in order before the first error is taken, so that a failure is the lowest
    // speed's whichever core met it first.
    let points: Vec<_> = scan
        .speeds()
        .into_par_iter()
        .map_init(|| model.clone(), eigenvalues_at)
        .collect();
    points.into_iter().collect()
}

/// The critical speed of `model` over `speeds`: the scan, the bisection of its first step into
/// instability to [`Tolerances::bisection_of_step`], and Newton's method from there.
pub fn search(model: &Model, speeds: &SpeedScan) -> Result<Search, CriticalSpeedError> {
    let points = scan(model, speeds)?;
    let critical = match points.iter().position(ScanPoint::is_unstable) {
        None => CriticalSpeed::StableThrough { top: speeds.high() },
        Some(first) => {
            let below = first.checked_sub(1).map(|i| points[i].speed);
            CriticalSpeed::At(crossing(model, below, &points[first], speeds.step())?)
        }
    };
    Ok(Search {
        scan: points,
        critical,
    })
}

/// The crossing between the stable speed `below` (if any) and the unstable scan point `above`,
/// `step` apart: bisected to [`Tolerances::bisection_of_step`] of the step, then refined by
/// Newton's method; where Newton's method does not converge on a crossing there (a growth
/// rate that bends over, two modes that cross within the bracket), bisected on to
/// [`Tolerances::fallback_relative`] of the speed instead, and said so.
fn crossing(
    model: &Model,
    below: Option<f64>,
    above: &ScanPoint,
    step: f64,
) -> Result<Crossing, CriticalSpeedError> {
    let mut at = model.clone();
    let mut high = above.clone();
    // With no stable speed below there is no bracket to bisect: a crossing Newton's method
    // does not find is below the scan, and its speed is not known.
    let Some(mut low) = below else {
        return match lowest(&mut at, None, &high, step) {
            Err(CriticalSpeedError::Refinement { speed }) => {
                Err(CriticalSpeedError::UnstableThroughout { speed })
            }
            result => result,
        };
    };
    let bisect = |at: &mut Model, low: &mut f64, high: &mut ScanPoint, width: f64| {
        while high.speed - *low > width {
            let middle = 0.5 * (*low + high.speed);
            // Stop when the bracket can no longer be halved in floating point.
            if middle <= *low || middle >= high.speed {
                break;
            }
            let point = eigenvalues_at(at, middle)?;
            if point.is_unstable() {
                *high = point;
            } else {
                *low = middle;
            }
        }
        Ok::<_, CriticalSpeedError>(())
    };
    bisect(
        &mut at,
        &mut low,
        &mut high,
        step * TOLERANCES.bisection_of_step,
    )?;
    match lowest(&mut at, Some(low), &high, step) {
        Err(CriticalSpeedError::Refinement { .. }) => {
            let width = TOLERANCES.fallback_relative * high.speed;
            bisect(&mut at, &mut low, &mut high, width)?;
            unrefined(low, &high)
        }
        result => result,
    }
}

/// The crossing as the bisection leaves it, at its unstable end `high`, where Newton's method
/// did not refine it.
fn unrefined(low: f64, high: &ScanPoint) -> Result<Crossing, CriticalSpeedError> {
    let eigenvalue =
        unstable(&high.eigenvalues).ok_or(CriticalSpeedError::Refinement { speed: high.speed })?;
    Ok(Crossing {
        speed: high.speed,
        eigenvalue,
        stable_below: Some(low),
        unstable_at: high.speed,
        newton_steps: 0,
        refined: false,
    })
}

/// The lowest crossing into instability below the unstable point `high`: Newton's method
/// ([`refine`]) from each mode that grows there, since two modes may cross within one bracket
/// and the one that grows fastest at `high` need not be the one that crossed first. The
/// critical speed is the lowest of them; where none converges, the error of the fastest.
fn lowest(
    at: &mut Model,
    low: Option<f64>,
    high: &ScanPoint,
    step: f64,
) -> Result<Crossing, CriticalSpeedError> {
    let (crossings, first_error) = crossings_below(at, low, high, step);
    match (crossings.into_iter().next(), first_error) {
        (Some(c), _) => Ok(c),
        (None, Some(e)) => Err(e),
        (None, None) => Err(CriticalSpeedError::Refinement { speed: high.speed }),
    }
}

/// The crossings that Newton's method finds from each mode growing at the unstable point
/// `high`, lowest first, and the error of the fastest-growing mode whose crossing it did not
/// find (the mode the scan saw, so the one to report where none is found).
fn crossings_below(
    at: &mut Model,
    low: Option<f64>,
    high: &ScanPoint,
    step: f64,
) -> (Vec<Crossing>, Option<CriticalSpeedError>) {
    let mut growing = growing(&high.eigenvalues);
    growing.sort_by(|a, b| b.re.total_cmp(&a.re));
    let mut first_error = None;
    let mut crossings = Vec::new();
    for eigenvalue in growing {
        match refine(at, low, high, step, eigenvalue) {
            Ok(c) => crossings.push(c),
            Err(e) => {
                first_error.get_or_insert(e);
            }
        }
    }
    if crossings.is_empty() && first_error.is_none() {
        first_error = Some(CriticalSpeedError::Refinement { speed: high.speed });
    }
    crossings.sort_by(|a, b| a.speed.total_cmp(&b.speed));
    (crossings, first_error)
}

/// The search over `speeds` and the crossings of every mode that grows within one scan step
/// above its critical speed, each mode once, lowest first (the critical speed's first; none
/// when no mode grows in the scan, and the critical speed's alone when Newton's method did not
/// refine it). Where two modes cross close together the critical speed is the lower of two
/// smooth functions of the parameters, with a kink where they swap, and an optimiser that
/// limits it sees both to converge there. Every crossing within a step above the critical
/// speed is found: its mode grows at one of the two scan points above the critical speed.
pub fn close_crossings(
    model: &Model,
    speeds: &SpeedScan,
) -> Result<(Search, Vec<Crossing>), CriticalSpeedError> {
    let found = search(model, speeds)?;
    let CriticalSpeed::At(critical) = &found.critical else {
        return Ok((found, Vec::new()));
    };
    let mut crossings = vec![critical.clone()];
    if critical.refined {
        let step = speeds.step();
        let first = found
            .scan
            .iter()
            .position(ScanPoint::is_unstable)
            .expect("a crossing is found at an unstable scan point");
        let mut at = model.clone();
        for i in first..found.scan.len().min(first + 2) {
            let low = i.checked_sub(1).map(|j| found.scan[j].speed);
            for c in crossings_below(&mut at, low, &found.scan[i], step).0 {
                // A mode that crosses at the critical speed itself may come out below it by
                // the refinement's rounding.
                let above = c.speed >= critical.speed * (1.0 - TOLERANCES.rounding_relative);
                let near = above && c.speed <= critical.speed + step;
                if near && !crossings.iter().any(|known| same_mode(known, &c)) {
                    crossings.push(c);
                }
            }
        }
        crossings[1..].sort_by(|a, b| a.speed.total_cmp(&b.speed));
    }
    Ok((found, crossings))
}

/// Whether two refined crossings are one mode's: the same speed and eigenvalue to well within
/// the refinement's rounding.
fn same_mode(a: &Crossing, b: &Crossing) -> bool {
    const SAME: f64 = 1e-6;
    (a.speed - b.speed).abs() <= SAME * a.speed
        && (a.eigenvalue - b.eigenvalue).norm() <= SAME * a.eigenvalue.norm().max(1.0)
}

/// Newton's method on Re λ(V) = 0 from the unstable point `high`, following the mode of
/// eigenvalue `eigenvalue` there as the eigenvalue nearest the last one. The crossing must lie
/// within a scan `step` of [`low`, `high`] (or below `high` when there is no stable speed
/// below).
fn refine(
    at: &mut Model,
    low: Option<f64>,
    high: &ScanPoint,
    step: f64,
    mut eigenvalue: Complex64,
) -> Result<Crossing, CriticalSpeedError> {
    let speed_index = at
        .info()
        .running_speed()
        .ok_or(CriticalSpeedError::NoRunningSpeed)?;
    let refinement = CriticalSpeedError::Refinement { speed: high.speed };
    let mut speed = high.speed;
    let floor = low.unwrap_or(0.0) - step;
    let mut last_step = f64::INFINITY;
    for newton_step in 1..=TOLERANCES.newton_steps {
        at.set_speed(speed)?;
        eigenvalue = nearest(at, speed, eigenvalue)?;
        let rate = stability::eigenvalue_derivatives(at, eigenvalue, &[speed_index])?[0].re;
        let next = speed - eigenvalue.re / rate;
        let inside = next > floor.max(0.0) && next <= high.speed + step;
        if !(rate.is_finite() && rate > 0.0 && inside) {
            return Err(refinement);
        }
        let size = (next - speed).abs();
        speed = next;
        let converged = size <= TOLERANCES.newton_relative * speed;
        let at_rounding = size <= TOLERANCES.rounding_relative * speed && size >= 0.5 * last_step;
        last_step = size;
        if converged || at_rounding {
            at.set_speed(speed)?;
            return Ok(Crossing {
                speed,
                eigenvalue: nearest(at, speed, eigenvalue)?,
                stable_below: low,
                unstable_at: high.speed,
                newton_steps: newton_step,
                refined: true,
            });
        }
    }
    Err(refinement)
}

/// dV*/dp of the critical speed V* at which the mode of eigenvalue `lambda` (Re λ ≈ 0) crosses
/// into instability, for each parameter index of `parameters`: m/s per unit of the parameter.
/// `model` is at the critical speed.
pub fn derivatives(
    model: &Model,
    lambda: Complex64,
    parameters: &[usize],
) -> Result<Vec<f64>, CriticalSpeedError> {
    let speed = model
        .info()
        .running_speed()
        .ok_or(CriticalSpeedError::NoRunningSpeed)?;
    let mut asked = vec![speed];
    asked.extend_from_slice(parameters);
    let derivatives = stability::eigenvalue_derivatives(model, lambda, &asked)?;
    let rate = derivatives[0].re;
    if !(rate.abs() > 0.0 && rate.is_finite()) {
        return Err(StabilityError::Tangent { rate }.into());
    }
    Ok(derivatives[1..].iter().map(|d| -d.re / rate).collect())
}

/// The eigenvalues of `model` at `speed`.
fn eigenvalues_at(model: &mut Model, speed: f64) -> Result<ScanPoint, CriticalSpeedError> {
    model.set_speed(speed)?;
    let eigenvalues = modes::eigenvalues(&model.matrices())
        .map_err(|source| CriticalSpeedError::Modes { speed, source })?;
    Ok(ScanPoint { speed, eigenvalues })
}

/// The eigenvalue of `model` (at `speed`) nearest `lambda`.
fn nearest(model: &Model, speed: f64, lambda: Complex64) -> Result<Complex64, CriticalSpeedError> {
    let values = modes::eigenvalues(&model.matrices())
        .map_err(|source| CriticalSpeedError::Modes { speed, source })?;
    values
        .into_iter()
        .min_by(|a, b| (a - lambda).norm().total_cmp(&(b - lambda).norm()))
        .ok_or(CriticalSpeedError::Refinement { speed })
}

/// The largest |λ|.
fn spectral_radius(eigenvalues: &[Complex64]) -> f64 {
    eigenvalues.iter().map(|l| l.norm()).fold(0.0, f64::max)
}

/// The unstable eigenvalue with the largest growth rate, if any.
fn unstable(eigenvalues: &[Complex64]) -> Option<Complex64> {
    growing(eigenvalues)
        .into_iter()
        .max_by(|a, b| a.re.total_cmp(&b.re))
}

/// The unstable eigenvalues, one of each conjugate pair (Im λ ≥ 0).
fn growing(eigenvalues: &[Complex64]) -> Vec<Complex64> {
    let radius = spectral_radius(eigenvalues);
    eigenvalues
        .iter()
        .copied()
        .filter(|&l| {
            l.im >= 0.0
                && Stability::of(l, modes::ZERO_EIGENVALUE_TOLERANCE * radius)
                    == Stability::Unstable
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{
        CoordinateInfo, Declarations, Definition, DerivativeEntry, DerivativeValue, Dimension,
        Entry, Interval, MatrixKind, ModelInfo, Motion, ParameterDerivatives, ParameterInfo,
        Target,
    };

    const fn parameter(name: &'static str, default: f64, dimension: Dimension) -> ParameterInfo {
        ParameterInfo {
            name,
            default,
            unit: "",
            dimension,
            written: "",
            written_unit: "",
            range: Interval::POSITIVE,
            description: name,
            source: "test",
        }
    }

    const DAMPING: Target = Target::Matrix(MatrixKind::C, 0, 0);

    /// The mass and the spring of the test models below: M = m, K = k, and their derivatives.
    const MASS: Entry = Entry::new(Target::Matrix(MatrixKind::M, 0, 0), "m");
    const STIFFNESS: Entry = Entry::new(Target::Matrix(MatrixKind::K, 0, 0), "k");
    const BY_MASS: ParameterDerivatives = ParameterDerivatives {
        entries: &[DerivativeEntry::constant(
            Target::Matrix(MatrixKind::M, 0, 0),
            1.0,
        )],
        compute: None,
    };
    const BY_STIFFNESS: ParameterDerivatives = ParameterDerivatives {
        entries: &[DerivativeEntry::constant(
            Target::Matrix(MatrixKind::K, 0, 0),
            1.0,
        )],
        compute: None,
    };

    /// One mass m = 10 kg on k = 4000 N/m whose damping c₀ − α·V (c₀ = 120 N·s/m,
    /// α = 2.5 N·s²/m²) falls with the speed V: Re λ = (α·V − c₀)/(2m) crosses zero at
    /// V* = c₀/α = 48 m/s, at ω = √(k/m) = 20 rad/s, and dV*/dc₀ = 1/α, dV*/dα = −c₀/α².
    static FALLING_DAMPING: Definition = Definition {
        info: ModelInfo {
            name: "falling_damping",
            description: "a mass whose damping falls with speed",
            declarations: Declarations {
                running_speed: Some(4),
                ..Declarations::NONE
            },
            coordinates: &[CoordinateInfo {
                name: "z",
                description: "mass displacement",
                body: "mass",
                motion: Motion::Vertical,
                bending_shape: &[],
            }],
            inputs: &[],
            outputs: &[],
            parameters: &[
                parameter("m", 10.0, Dimension::new(1, 0, 0)),
                parameter("k", 4000.0, Dimension::new(1, 0, -2)),
                parameter("c0", 120.0, Dimension::new(1, 0, -1)),
                parameter("alpha", 2.5, Dimension::new(1, -1, 0)),
                parameter("v", 10.0, Dimension::SPEED),
            ],
        },
        entries: &[MASS, STIFFNESS, Entry::new(DAMPING, "c0 - alpha*v")],
        assemble: |p, values| {
            values[0] = p[0];
            values[1] = p[1];
            values[2] = p[2] - p[3] * p[4];
        },
        derivatives: &[
            BY_MASS,
            BY_STIFFNESS,
            ParameterDerivatives {
                entries: &[DerivativeEntry::constant(DAMPING, 1.0)],
                compute: None,
            },
            ParameterDerivatives {
                entries: &[DerivativeEntry {
                    target: DAMPING,
                    value: DerivativeValue::Computed(0),
                }],
                compute: Some(|p, values| values[0] = -p[4]),
            },
            ParameterDerivatives {
                entries: &[DerivativeEntry {
                    target: DAMPING,
                    value: DerivativeValue::Computed(0),
                }],
                compute: Some(|p, values| values[0] = -p[3]),
            },
        ],
        source_sha256: "",
    };

    /// The mass of [`FALLING_DAMPING`] with the damping −κ·∛(V − 48 m/s) (κ = 10 N·s/m per
    /// (m/s)^⅓): Re λ = κ·∛(V − 48)/(2m) crosses zero at V* = 48 m/s with an infinite slope,
    /// where Newton's method doubles its distance from the root at every step (x − 3x = −2x).
    static CUBE_ROOT_DAMPING: Definition = Definition {
        info: ModelInfo {
            name: "cube_root_damping",
            description: "a mass whose damping goes through zero as a cube root of the speed",
            declarations: Declarations {
                running_speed: Some(3),
                ..Declarations::NONE
            },
            coordinates: FALLING_DAMPING.info.coordinates,
            inputs: &[],
            outputs: &[],
            parameters: &[
                parameter("m", 10.0, Dimension::new(1, 0, 0)),
                parameter("k", 4000.0, Dimension::new(1, 0, -2)),
                parameter("kappa", 10.0, Dimension::new(1, 0, -1)),
                parameter("v", 10.0, Dimension::SPEED),
            ],
        },
        entries: &[MASS, STIFFNESS, Entry::new(DAMPING, "-kappa*cbrt(v - 48)")],
        assemble: |p, values| {
            values[0] = p[0];
            values[1] = p[1];
            values[2] = -p[2] * (p[3] - 48.0).cbrt();
        },
        derivatives: &[
            BY_MASS,
            BY_STIFFNESS,
            ParameterDerivatives {
                entries: &[DerivativeEntry {
                    target: DAMPING,
                    value: DerivativeValue::Computed(0),
                }],
                compute: Some(|p, values| values[0] = -(p[3] - 48.0).cbrt()),
            },
            ParameterDerivatives {
                entries: &[DerivativeEntry {
                    target: DAMPING,
                    value: DerivativeValue::Computed(0),
                }],
                compute: Some(|p, values| {
                    values[0] = -p[2] / (3.0 * (p[3] - 48.0).cbrt().powi(2));
                }),
            },
        ],
        source_sha256: "",
    };

    /// Two uncoupled masses of 10 kg on k₁ = 4000 N/m and k₂ = 9000 N/m, damped by c₁ = c₀₁ − α₁·V
    /// and c₂ = c₀₂ − α₂·V: the first (α₁ = 2.5 N·s²/m², c₀₁ = 120 N·s/m) crosses zero at
    /// 48 m/s and grows slowly, Re λ₁ = α₁(V − 48)/(2m); the second (α₂ = 50, c₀₂ = 2401) at
    /// 48.02 m/s, 20 times faster. Just above both, the second grows fastest.
    static TWO_CROSSINGS: Definition = {
        const fn at(kind: MatrixKind, i: usize) -> Target {
            Target::Matrix(kind, i, i)
        }
        const fn computed(kind: MatrixKind, i: usize, slot: usize) -> DerivativeEntry {
            DerivativeEntry {
                target: at(kind, i),
                value: DerivativeValue::Computed(slot),
            }
        }
        Definition {
            info: ModelInfo {
                name: "two_crossings",
                description: "two masses whose damping falls with speed, crossing zero 0.02 m/s apart",
                declarations: Declarations {
                    running_speed: Some(7),
                    ..Declarations::NONE
                },
                coordinates: &[
                    CoordinateInfo {
                        name: "z1",
                        description: "first mass displacement",
                        body: "first",
                        motion: Motion::Vertical,
                        bending_shape: &[],
                    },
                    CoordinateInfo {
                        name: "z2",
                        description: "second mass displacement",
                        body: "second",
                        motion: Motion::Vertical,
                        bending_shape: &[],
                    },
                ],
                inputs: &[],
                outputs: &[],
                parameters: &[
                    parameter("m", 10.0, Dimension::new(1, 0, 0)),
                    parameter("k1", 4000.0, Dimension::new(1, 0, -2)),
                    parameter("k2", 9000.0, Dimension::new(1, 0, -2)),
                    parameter("c01", 120.0, Dimension::new(1, 0, -1)),
                    parameter("alpha1", 2.5, Dimension::new(1, -1, 0)),
                    parameter("c02", 2401.0, Dimension::new(1, 0, -1)),
                    parameter("alpha2", 50.0, Dimension::new(1, -1, 0)),
                    parameter("v", 10.0, Dimension::SPEED),
                ],
            },
            entries: &[
                Entry::new(at(MatrixKind::M, 0), "m"),
                Entry::new(at(MatrixKind::M, 1), "m"),
                Entry::new(at(MatrixKind::K, 0), "k1"),
                Entry::new(at(MatrixKind::K, 1), "k2"),
                Entry::new(at(MatrixKind::C, 0), "c01 - alpha1*v"),
                Entry::new(at(MatrixKind::C, 1), "c02 - alpha2*v"),
            ],
            assemble: |p, values| {
                values[0] = p[0];
                values[1] = p[0];
                values[2] = p[1];
                values[3] = p[2];
                values[4] = p[3] - p[4] * p[7];
                values[5] = p[5] - p[6] * p[7];
            },
            derivatives: &[
                ParameterDerivatives {
                    entries: &[
                        DerivativeEntry::constant(at(MatrixKind::M, 0), 1.0),
                        DerivativeEntry::constant(at(MatrixKind::M, 1), 1.0),
                    ],
                    compute: None,
                },
                ParameterDerivatives {
                    entries: &[DerivativeEntry::constant(at(MatrixKind::K, 0), 1.0)],
                    compute: None,
                },
                ParameterDerivatives {
                    entries: &[DerivativeEntry::constant(at(MatrixKind::K, 1), 1.0)],
                    compute: None,
                },
                ParameterDerivatives {
                    entries: &[DerivativeEntry::constant(at(MatrixKind::C, 0), 1.0)],
                    compute: None,
                },
                ParameterDerivatives {
                    entries: &[computed(MatrixKind::C, 0, 0)],
                    compute: Some(|p, values| values[0] = -p[7]),
                },
                ParameterDerivatives {
                    entries: &[DerivativeEntry::constant(at(MatrixKind::C, 1), 1.0)],
                    compute: None,
                },
                ParameterDerivatives {
                    entries: &[computed(MatrixKind::C, 1, 0)],
                    compute: Some(|p, values| values[0] = -p[7]),
                },
                ParameterDerivatives {
                    entries: &[computed(MatrixKind::C, 0, 0), computed(MatrixKind::C, 1, 1)],
                    compute: Some(|p, values| {
                        values[0] = -p[4];
                        values[1] = -p[6];
                    }),
                },
            ],
            source_sha256: "",
        }
    };

    fn scan_of(low: f64, high: f64, step: f64) -> SpeedScan {
        SpeedScan::new(low, high, step).unwrap()
    }

    #[test]
    fn the_crossing_of_a_falling_damping_in_closed_form() {
        let model = Model::new(&FALLING_DAMPING);
        let found = search(&model, &scan_of(7.0, 140.0, 7.0)).unwrap();
        let CriticalSpeed::At(c) = &found.critical else {
            panic!("no crossing: {found:?}");
        };
        assert!((c.speed - 48.0).abs() <= 1e-9 * 48.0, "{c:?}");
        assert!(c.eigenvalue.re.abs() <= 1e-9, "{c:?}");
        assert!((c.eigenvalue.im.abs() - 20.0).abs() <= 1e-9, "{c:?}");
        // The bracket is the bisection's, a sixteenth of the step, around the crossing.
        let low = c.stable_below.unwrap();
        assert!(low < 48.0 && c.unstable_at > 48.0, "{c:?}");
        assert!(c.unstable_at - low <= 7.0 / 16.0, "{c:?}");
        // The scan holds every speed, the last one included.
        assert_eq!(found.scan.len(), 20);
        assert_eq!(found.scan[19].speed, 140.0);
        // Damping ratio at 7 m/s: (c₀ − αV)/(2√(km)).
        let zeta = (120.0 - 2.5 * 7.0) / (2.0 * (4000.0f64 * 10.0).sqrt());
        assert!((found.scan[0].damping_ratios()[0] - zeta).abs() < 1e-12);
    }

    #[test]
    fn where_newton_cannot_refine_the_crossing_is_bisected_and_said_unrefined() {
        let model = Model::new(&CUBE_ROOT_DAMPING);
        let found = search(&model, &scan_of(7.0, 140.0, 7.0)).unwrap();
        let CriticalSpeed::At(c) = &found.critical else {
            panic!("no crossing: {found:?}");
        };
        assert!(!c.refined && c.newton_steps == 0, "{c:?}");
        // The unstable end of a bracket bisected to the fallback's width around V* = 48 m/s.
        let low = c.stable_below.unwrap();
        assert!(low < 48.0 && 48.0 < c.unstable_at, "{c:?}");
        assert!(
            c.unstable_at - low <= TOLERANCES.fallback_relative * c.unstable_at,
            "{c:?}"
        );
        assert_eq!(c.speed, c.unstable_at);
        // Its eigenvalue grows, barely: κ·∛(V − 48)/(2m) at that speed.
        let growth = 10.0 * (c.speed - 48.0).cbrt() / 20.0;
        assert!(c.eigenvalue.re > 0.0, "{c:?}");
        assert!((c.eigenvalue.re - growth).abs() <= 1e-6 * growth, "{c:?}");
        // Unstable from the scan's first speed there is no bracket: no figure, but the cause.
        assert!(matches!(
            search(&model, &scan_of(50.0, 60.0, 5.0)),
            Err(CriticalSpeedError::UnstableThroughout { speed: 50.0 })
        ));
    }

    #[test]
    fn the_critical_speed_is_the_lowest_crossing_when_a_faster_mode_crosses_just_above() {
        let model = Model::new(&TWO_CROSSINGS);
        // Steps of 7 m/s bisected to 7/16: both crossings in the bracket, the second mode
        // growing fastest at its unstable end.
        for scan in [scan_of(7.0, 140.0, 7.0), scan_of(50.0, 60.0, 5.0)] {
            let found = search(&model, &scan).unwrap();
            let CriticalSpeed::At(c) = &found.critical else {
                panic!("no crossing: {found:?}");
            };
            assert!(c.refined, "{c:?}");
            assert!((c.speed - 48.0).abs() <= 1e-9 * 48.0, "{c:?}");
            // The first mode's: ω₁ = √(k₁/m) = 20 rad/s, not √(k₂/m) = 30 rad/s.
            assert!((c.eigenvalue.im.abs() - 20.0).abs() <= 1e-9, "{c:?}");
        }
    }

    #[test]
    fn the_crossings_of_every_mode_within_a_step_above_the_critical_speed() {
        let mut model = Model::new(&TWO_CROSSINGS);
        let scan = scan_of(7.0, 140.0, 7.0);
        // V₂* = c₀₂/α₂ for c₀₂ of 2401 (both modes grow at the first unstable speed, 49 m/s),
        // 2500 (only at the next, 56 m/s: V₂* = 50 m/s, within a step of V₁* = 48 m/s) and
        // 3000 (60 m/s, beyond the step: not a close crossing).
        for (c02, second) in [(2401.0, Some(48.02)), (2500.0, Some(50.0)), (3000.0, None)] {
            model.set_index(5, c02).unwrap();
            let (found, crossings) = close_crossings(&model, &scan).unwrap();
            assert_eq!(CriticalSpeed::At(crossings[0].clone()), found.critical);
            assert!(
                (crossings[0].speed - 48.0).abs() <= 1e-9 * 48.0,
                "{crossings:?}"
            );
            let speeds: Vec<f64> = crossings[1..].iter().map(|c| c.speed).collect();
            match second {
                Some(v) => {
                    assert_eq!(speeds.len(), 1, "{crossings:?}");
                    assert!((speeds[0] - v).abs() <= 1e-9 * v, "{crossings:?}");
                    // The second mode's, ω₂ = √(k₂/m) = 30 rad/s, and dV₂*/dc₀₂ = 1/α₂.
                    let c = &crossings[1];
                    assert!((c.eigenvalue.im.abs() - 30.0).abs() <= 1e-9, "{c:?}");
                    let mut at = model.clone();
                    at.set_speed(c.speed).unwrap();
                    let d = derivatives(&at, c.eigenvalue, &[5, 3]).unwrap();
                    assert!(
                        (d[0] - 1.0 / 50.0).abs() <= 1e-9 && d[1].abs() <= 1e-9,
                        "{d:?}"
                    );
                }
                None => assert!(speeds.is_empty(), "{crossings:?}"),
            }
        }
        // Stable through the scan: no crossing.
        let stable = close_crossings(&model, &scan_of(1.0, 40.0, 10.0)).unwrap();
        assert!(stable.1.is_empty());
    }

    #[test]
    fn the_derivative_of_the_crossing_in_closed_form() {
        let mut model = Model::new(&FALLING_DAMPING);
        model.set_speed(48.0).unwrap();
        let lambda = Complex64::new(0.0, 20.0);
        let d = derivatives(&model, lambda, &[2, 3, 0]).unwrap();
        assert!((d[0] - 1.0 / 2.5).abs() < 1e-9, "{d:?}");
        assert!((d[1] + 120.0 / 6.25).abs() < 1e-9, "{d:?}");
        // The mass scales Re λ but not where it vanishes.
        assert!(d[2].abs() < 1e-9, "{d:?}");
    }

    #[test]
    fn stable_through_the_scan_or_unstable_from_its_start() {
        let model = Model::new(&FALLING_DAMPING);
        let stable = search(&model, &scan_of(1.0, 40.0, 10.0)).unwrap();
        assert_eq!(stable.critical, CriticalSpeed::StableThrough { top: 40.0 });
        // Unstable from the first speed: Newton finds the crossing below the scan.
        let above = search(&model, &scan_of(50.0, 60.0, 5.0)).unwrap();
        let CriticalSpeed::At(c) = above.critical else {
            panic!("no crossing");
        };
        assert_eq!(c.stable_below, None);
        assert!((c.speed - 48.0).abs() < 1e-9 * 48.0, "{c:?}");
    }

    #[test]
    fn bad_scans_are_refused() {
        assert!(matches!(
            SpeedScan::new(10.0, 5.0, 1.0),
            Err(CriticalSpeedError::Scan { .. })
        ));
        assert!(matches!(
            SpeedScan::new(0.0, 5.0, 1.0),
            Err(CriticalSpeedError::Scan { .. })
        ));
        assert!(matches!(
            SpeedScan::new(1.0, 5.0, 0.0),
            Err(CriticalSpeedError::Scan { .. })
        ));
        assert!(matches!(
            SpeedScan::new(1.0, 1e9, 1e-3),
            Err(CriticalSpeedError::TooManySpeeds { .. })
        ));
        assert_eq!(scan_of(10.0, 30.0, 10.0).speeds(), vec![10.0, 20.0, 30.0]);
        assert_eq!(
            scan_of(10.0, 35.0, 10.0).speeds(),
            vec![10.0, 20.0, 30.0, 35.0]
        );
    }
}
