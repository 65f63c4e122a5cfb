//! The best suspension within limits: a ride objective ([`crate::objective`]) minimised over
//! some parameters inside bounds, under a minimum critical speed and a minimum damping ratio of
//! every mode at the service speed, by sequential quadratic programming (SLSQP, Kraft 1988, in
//! the `slsqp` crate's translation of NLopt's) with the exact gradients of objective and
//! constraints.
//!
//! The optimiser works in the parameters scaled to [0, 1] over their bounds, with the objective
//! divided by its value at the start and each constraint written as a relative shortfall that
//! must not be positive: (Q − V*)/Q for the critical speed V* and its limit Q, (ζ_min − ζ)/ζ_min
//! for the least-damped mode, and (g − ε)/ε for a second objective g held below ε (the
//! ε-constraint method of a Pareto front). A start that breaks a constraint is first moved to
//! feasibility, by minimising the sum of the squared shortfalls over the bounds; when that sum
//! cannot be brought to zero the problem is infeasible, and the least infeasible point is the
//! answer. At the optimum the Lagrange multipliers come from the stationarity of the Lagrangian
//! over the parameters that are not at a bound (least squares), and are given as the price of
//! each limit: how much objective one unit more of it costs.
//!
//! The critical speed is the lowest speed in the searched range at which a mode grows, as
//! [`crate::critical_speed::search`] finds it for every caller: a scan, a bisection and Newton's
//! method on the crossing mode's growth rate, so that it is a smooth function of the parameters
//! to rounding and its exact derivative ([`crate::critical_speed::derivatives`]) is the
//! derivative of the value the optimiser sees.

use std::cell::{Cell, RefCell};

use nalgebra::{DMatrix, DVector};
use slsqp::{FailStatus, Func, StopTols, SuccessStatus};

use crate::critical_speed::{self, CriticalSpeed, CriticalSpeedError, SpeedScan};
use crate::model::{Model, ParameterError};
use crate::modes::{self, ModeError, ZERO_EIGENVALUE_TOLERANCE};
use crate::objective::{self, Objective, ObjectiveError};
use crate::operating_point::OperatingPoint;
use crate::realisation::SplitMix64;
use crate::stability::{self, StabilityError};
use crate::system::SystemError;

/// The relative change of the objective below which SLSQP stops.
pub const OBJECTIVE_TOLERANCE: f64 = 1e-10;

/// The change of every scaled parameter (a fraction of its bounds' width) below which SLSQP
/// stops.
pub const PARAMETER_TOLERANCE: f64 = 1e-8;

/// A constraint whose relative shortfall is above −this at the optimum is active.
pub const ACTIVE: f64 = 1e-5;

/// A scaled parameter this close to 0 or 1 is at its bound.
const AT_BOUND: f64 = 1e-6;

/// The relative margin by which a start moved to feasibility is moved inside the limits, so that
/// the optimisation starts strictly feasible.
const FEASIBILITY_MARGIN: f64 = 1e-6;

/// How far inside each limit SLSQP aims (of the relative shortfall).
const INSIDE: f64 = 1e-9;

/// The step of the central differences of [`Gradients::CentralDifferences`], of the scaled
/// parameters.
const DIFFERENCE_STEP: f64 = 1e-5;

/// The lowest critical speed allowed, and where to look for it.
#[derive(Clone, Debug, PartialEq)]
pub struct CriticalSpeedLimit {
    /// Q, m/s.
    pub minimum: f64,
    /// The searched speeds: a vehicle stable all through them meets the limit.
    pub scan: SpeedScan,
}

/// How the gradients are formed: the exact ones, or central differences of the values (the
/// baseline of the benchmark, and a check).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Gradients {
    Exact,
    CentralDifferences,
}

/// What to minimise, over what and within which limits.
#[derive(Clone, Debug)]
pub struct Problem {
    /// The operating point at the start: the model with its parameters, speed and track.
    pub start: OperatingPoint,
    pub objective: Objective,
    /// The analysis frequencies of the objective, Hz.
    pub frequencies: Vec<f64>,
    /// The parameters varied (indices into the model's).
    pub parameters: Vec<usize>,
    /// Their bounds, SI, each lower < upper and inside the parameter's range.
    pub bounds: Vec<(f64, f64)>,
    pub critical_speed: Option<CriticalSpeedLimit>,
    /// The smallest damping ratio allowed for any mode at the service speed.
    pub min_damping: Option<f64>,
    pub gradients: Gradients,
    /// The most evaluations SLSQP may make in one optimisation: of the squared shortfalls in
    /// the descent of an infeasible start to the limits and of the objective after it, together.
    pub max_evaluations: usize,
}

/// Why an optimisation could not be made.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum OptimiseError {
    #[error(transparent)]
    Objective(#[from] ObjectiveError),
    #[error(transparent)]
    Stability(#[from] StabilityError),
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    #[error(transparent)]
    System(#[from] SystemError),
    #[error(transparent)]
    Modes(#[from] ModeError),
    #[error("critical speed: {0}")]
    CriticalSpeed(#[from] CriticalSpeedError),
    /// The problem is not well posed (bounds, limits).
    #[error("{0}")]
    Problem(String),
    /// SLSQP failed outright.
    #[error("SLSQP failed ({0})")]
    Solver(String),
}

/// One of the limits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ConstraintKind {
    /// The critical speed at least the limit, m/s.
    CriticalSpeed,
    /// Every mode's damping ratio at the service speed at least the limit.
    MinDamping,
    /// A second objective at most ε (a point of a Pareto front).
    Against,
}

/// A constraint at a point.
#[derive(Clone, Debug, PartialEq)]
pub struct ConstraintValue {
    pub kind: ConstraintKind,
    /// The constrained figure: the critical speed (m/s), the least damping ratio, or the second
    /// objective.
    pub value: f64,
    /// For the critical speed: no mode grows anywhere in the searched range, whose top `value`
    /// then is.
    pub stable_through_range: bool,
    pub limit: f64,
    /// The relative shortfall, positive when the limit is broken.
    pub shortfall: f64,
    pub active: bool,
    /// How many of its slots are at the limit: for the critical speed, the modes that cross at
    /// it (two where the optimum is the kink of the two lowest crossings); 0 when inactive.
    pub at_limit: usize,
    /// ∂(optimal objective)/∂(limit), objective units per unit of the limit (per m/s for the
    /// critical speed): what one unit more of the limit costs. Zero for an inactive constraint;
    /// `None` when the active constraints' gradients do not determine it.
    pub multiplier: Option<f64>,
}

/// How an optimisation ended.
#[derive(Clone, Debug, PartialEq)]
pub struct Termination {
    /// SLSQP's words: "objective tolerance reached", "evaluation limit reached", ….
    pub status: &'static str,
    /// Whether SLSQP stopped on one of its tolerances at a point that meets every limit.
    pub converged: bool,
    /// Evaluations of the objective (and of the constraints at the same points).
    pub evaluations: usize,
    /// Evaluations of the squared shortfalls, when the start had to be moved to feasibility.
    pub feasibility_evaluations: usize,
}

/// One evaluation of the objective during an optimisation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HistoryPoint {
    pub objective: f64,
    /// The largest relative shortfall of a constraint there (0 when every limit is met, and
    /// when there are none).
    pub shortfall: f64,
}

/// An iterate of the optimisation: a point of the parameters with its objective and constraints.
#[derive(Clone, Debug, PartialEq)]
pub struct Iterate {
    /// The parameters' values, SI.
    pub values: Vec<f64>,
    /// The objective, `None` where it does not exist (the vehicle does not settle at the
    /// service speed); always there at an optimum.
    pub objective: Option<f64>,
    /// Its gradient, objective units per unit of each parameter (SI); empty without objective.
    pub gradient: Vec<f64>,
    pub constraints: Vec<ConstraintValue>,
    /// Per parameter: `Some(false)` at its lower bound, `Some(true)` at its upper, `None` inside.
    pub at_bound: Vec<Option<bool>>,
    /// The norm of the Lagrangian's gradient over the parameters not at a bound, in objectives
    /// at the start per width of the bounds: about 0 at an optimum, where no first-order change
    /// of a free parameter lowers the objective within the active limits.
    pub stationarity: f64,
}

impl Iterate {
    /// Whether every limit is met.
    pub fn feasible(&self) -> bool {
        self.constraints.iter().all(|c| c.shortfall <= 0.0)
    }

    /// The largest relative shortfall (0 when every limit is met).
    pub fn shortfall(&self) -> f64 {
        self.constraints
            .iter()
            .map(|c| c.shortfall)
            .fold(0.0, f64::max)
    }
}

/// An optimisation from one start.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// The best feasible point found.
    Optimum {
        point: Iterate,
        termination: Termination,
        history: Vec<HistoryPoint>,
    },
    /// No point within the bounds meets every limit: the least infeasible one found.
    Infeasible {
        point: Iterate,
        termination: Termination,
    },
}

impl Outcome {
    pub fn point(&self) -> &Iterate {
        match self {
            Outcome::Optimum { point, .. } | Outcome::Infeasible { point, .. } => point,
        }
    }

    pub fn termination(&self) -> &Termination {
        match self {
            Outcome::Optimum { termination, .. } | Outcome::Infeasible { termination, .. } => {
                termination
            }
        }
    }
}

/// The optimisation from several starts.
#[derive(Clone, Debug, PartialEq)]
pub struct Optimisation {
    /// The start: the model's values, inside the bounds.
    pub start: Iterate,
    /// Each start's values and outcome; the first is the model's values.
    pub runs: Vec<(Vec<f64>, Outcome)>,
    /// Index into `runs` of the best: the feasible optimum with the lowest objective, or, when
    /// none is feasible, the least infeasible point.
    pub best: usize,
}

impl Optimisation {
    pub fn best(&self) -> &Outcome {
        &self.runs[self.best].1
    }
}

/// The critical speed's constraints: one per crossing that may limit it, the lowest and the
/// next mode's. Where two modes cross close together the critical speed is the lower of two
/// smooth functions of the parameters, and an optimum on the limit is often where both reach
/// it: with the lowest alone SLSQP sees one mode's gradient at a time and zig-zags between
/// them without converging, while the two slots give it both and a multiplier each.
pub const CROSSING_SLOTS: usize = 2;

/// A slot of the critical speed: its value, m/s, and its derivatives, m/s per unit of each
/// parameter (empty when not asked).
type Slot = (f64, Vec<f64>);

/// The critical speed's slots at the parameters' `values`, with their derivatives or not.
struct SlotsAt {
    values: Vec<f64>,
    with_gradient: bool,
    slots: Vec<Slot>,
}

/// The slots of the critical speed of `model` within `limit`'s scan, refined to rounding, each
/// with its derivatives with respect to `parameters` when `gradient`, m/s and m/s per unit:
/// the critical speed, then the crossing of the next mode within a scan step above it. With no
/// other crossing there, the next slot is the critical speed plus that step (never active; a
/// mode whose crossing enters the step takes its place continuously). With no mode growing in
/// the scan, every slot is the top of the scan and its derivatives are zero: the limit is met
/// through it.
fn critical_speed_slots(
    model: &Model,
    limit: &CriticalSpeedLimit,
    parameters: &[usize],
    gradient: bool,
) -> Result<Vec<Slot>, OptimiseError> {
    let (search, crossings) = critical_speed::close_crossings(model, &limit.scan)?;
    if let CriticalSpeed::StableThrough { top } = search.critical {
        return Ok(vec![(top, vec![0.0; parameters.len()]); CROSSING_SLOTS]);
    }
    let mut slots = Vec::with_capacity(CROSSING_SLOTS);
    for crossing in crossings.iter().take(CROSSING_SLOTS) {
        let derivatives = if gradient {
            let mut at = model.clone();
            at.set_speed(crossing.speed)?;
            critical_speed::derivatives(&at, crossing.eigenvalue, parameters)?
        } else {
            Vec::new()
        };
        slots.push((crossing.speed, derivatives));
    }
    let (lowest, derivatives) = slots[0].clone();
    slots.resize(CROSSING_SLOTS, (lowest + limit.scan.step(), derivatives));
    Ok(slots)
}

/// The least damping ratio of `model`'s modes (rigid-body modes, of zero eigenvalue, left out),
/// with its derivatives with respect to `parameters` when `gradient`.
pub fn least_damping(
    model: &Model,
    parameters: &[usize],
    gradient: bool,
) -> Result<(f64, Vec<f64>), OptimiseError> {
    let modes = modes::modes(&model.matrices())?;
    let radius = modes
        .iter()
        .map(|m| m.eigenvalue.norm())
        .fold(0.0, f64::max);
    let least = modes
        .iter()
        .filter(|m| m.eigenvalue.norm() > ZERO_EIGENVALUE_TOLERANCE * radius)
        .min_by(|a, b| a.damping_ratio.total_cmp(&b.damping_ratio))
        .ok_or_else(|| OptimiseError::Problem("the model has no modes to damp".into()))?;
    let derivatives = if gradient {
        stability::damping_ratio_derivatives(model, least.eigenvalue, parameters)?
    } else {
        Vec::new()
    };
    Ok((least.damping_ratio, derivatives))
}

/// A function SLSQP minimises: a value at the scaled parameters, and its gradient written into
/// the slice when one is asked.
type Function<'a> = dyn Fn(&[f64], Option<&mut [f64]>) -> f64 + 'a;

/// A constraint at a point as the optimiser sees it: its physical value, its relative shortfall
/// and the shortfall's gradient over the scaled parameters.
struct Row {
    kind: ConstraintKind,
    slot: usize,
    value: f64,
    shortfall: f64,
    gradient: Vec<f64>,
}

/// A second objective held at most `epsilon`.
#[derive(Clone, Debug)]
struct Against {
    objective: Objective,
    epsilon: f64,
}

/// A value and, when asked, its gradient over the scaled parameters.
#[derive(Clone, Debug)]
struct Scaled {
    value: f64,
    gradient: Option<Vec<f64>>,
}

/// What one callback of SLSQP computes.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Callback {
    Objective,
    /// A limit and its slot (the critical speed has [`CROSSING_SLOTS`], the others one).
    Constraint(ConstraintKind, usize),
}

impl Callback {
    /// Whether this is a limit's slot after its first, whose figure the first's computation
    /// made (not a figure of its own for the progress).
    fn is_later_slot(self) -> bool {
        matches!(self, Callback::Constraint(_, slot) if slot > 0)
    }
}

/// The last point a part was evaluated at, so that SLSQP's calls of the objective and the
/// constraints at one point, with and without gradients, compute each figure once.
#[derive(Default)]
struct Cache {
    entries: Vec<(Callback, Vec<f64>, Result<Scaled, String>)>,
}

/// The problem as SLSQP sees it: scaled parameters, scaled objective, relative shortfalls.
struct Scaling<'a> {
    problem: &'a Problem,
    objective: &'a Objective,
    against: Option<&'a Against>,
    /// The objective at the start of the optimisation (its scale).
    scale: f64,
    cache: RefCell<Cache>,
    /// The critical speed's slots at the last values they were computed at, and whether with
    /// their gradients: one search serves every slot.
    crossings: RefCell<Option<SlotsAt>>,
    /// Each evaluation of the objective with its scaled parameters.
    history: RefCell<Vec<(HistoryPoint, Vec<f64>)>>,
    evaluations: RefCell<usize>,
    /// Told of every figure computed (not taken from the cache): the progress of a long run.
    on_evaluation: &'a dyn Fn(),
}

impl<'a> Scaling<'a> {
    /// `factor` times a physical gradient over the parameters, as a gradient over the scaled
    /// parameters (each a fraction of its bounds' width).
    fn per_width(&self, factor: f64, physical: &[f64]) -> Vec<f64> {
        physical
            .iter()
            .zip(&self.problem.bounds)
            .map(|(d, (low, high))| factor * d * (high - low))
            .collect()
    }

    /// The constraints SLSQP sees: each limit, the critical speed's in each of its slots.
    fn limits(&self) -> Vec<Callback> {
        let p = self.problem;
        let mut limits = Vec::new();
        if p.critical_speed.is_some() {
            limits.extend(
                (0..CROSSING_SLOTS)
                    .map(|slot| Callback::Constraint(ConstraintKind::CriticalSpeed, slot)),
            );
        }
        if p.min_damping.is_some() {
            limits.push(Callback::Constraint(ConstraintKind::MinDamping, 0));
        }
        if self.against.is_some() {
            limits.push(Callback::Constraint(ConstraintKind::Against, 0));
        }
        limits
    }

    /// The critical speed's slots at `values` ([`critical_speed_slots`]), computed once for all
    /// of them.
    fn crossing_slots(&self, values: &[f64], gradient: bool) -> Result<Vec<Slot>, OptimiseError> {
        if let Some(known) = &*self.crossings.borrow()
            && known.values == values
            && (known.with_gradient || !gradient)
        {
            return Ok(known.slots.clone());
        }
        let p = self.problem;
        let limit = p.critical_speed.as_ref().expect("a critical-speed limit");
        let asked: &[usize] = if gradient { &p.parameters } else { &[] };
        let slots = critical_speed_slots(&self.model(values)?, limit, asked, gradient)?;
        *self.crossings.borrow_mut() = Some(SlotsAt {
            values: values.to_vec(),
            with_gradient: gradient,
            slots: slots.clone(),
        });
        Ok(slots)
    }

    /// The parameters' SI values of the scaled `u`.
    fn values(&self, u: &[f64]) -> Vec<f64> {
        u.iter()
            .zip(&self.problem.bounds)
            .map(|(&u, &(lo, hi))| (lo + u.clamp(0.0, 1.0) * (hi - lo)).clamp(lo, hi))
            .collect()
    }

    fn unscaled(&self, values: &[f64]) -> Vec<f64> {
        values
            .iter()
            .zip(&self.problem.bounds)
            .map(|(&x, &(lo, hi))| ((x - lo) / (hi - lo)).clamp(0.0, 1.0))
            .collect()
    }

    fn model(&self, values: &[f64]) -> Result<Model, OptimiseError> {
        let mut model = self.problem.start.model().clone();
        for (&p, &v) in self.problem.parameters.iter().zip(values) {
            model.set_index(p, v)?;
        }
        Ok(model)
    }

    /// A part's value and physical gradient (per unit of each parameter, SI) at `values`.
    fn physical(
        &self,
        part: Callback,
        values: &[f64],
        gradient: bool,
    ) -> Result<(f64, Vec<f64>), OptimiseError> {
        let p = self.problem;
        let asked: &[usize] = if gradient { &p.parameters } else { &[] };
        if let Callback::Constraint(ConstraintKind::CriticalSpeed, slot) = part {
            return Ok(self.crossing_slots(values, gradient)?.swap_remove(slot));
        }
        let model = self.model(values)?;
        match part {
            Callback::Objective | Callback::Constraint(ConstraintKind::Against, _) => {
                let objective = match part {
                    Callback::Objective => self.objective,
                    _ => &self.against.expect("a second objective").objective,
                };
                let point = p.start.with_model(model)?;
                let e = objective::evaluate(&point, objective, &p.frequencies, asked)?;
                Ok((e.value, e.gradient))
            }
            Callback::Constraint(ConstraintKind::CriticalSpeed, _) => {
                unreachable!("the critical speed's slots are computed above")
            }
            Callback::Constraint(ConstraintKind::MinDamping, _) => {
                least_damping(&model, asked, gradient)
            }
        }
    }

    /// The scaled value of a part from its physical value: the objective over its scale, a
    /// constraint as its relative shortfall.
    fn scale_of(&self, part: Callback) -> (f64, f64) {
        // value ↦ sign·(value − offset)/divisor, as (sign/divisor, offset)
        let p = self.problem;
        match part {
            Callback::Objective => (1.0 / self.scale, 0.0),
            Callback::Constraint(ConstraintKind::CriticalSpeed, _) => {
                let q = p.critical_speed.as_ref().expect("a limit").minimum;
                (-1.0 / q, q)
            }
            Callback::Constraint(ConstraintKind::MinDamping, _) => {
                let z = p.min_damping.expect("a limit");
                (-1.0 / z, z)
            }
            Callback::Constraint(ConstraintKind::Against, _) => {
                let e = self.against.expect("a second objective").epsilon;
                (1.0 / e, e)
            }
        }
    }

    /// A part at the scaled `u`: value and scaled gradient when asked.
    fn scaled(&self, part: Callback, u: &[f64], gradient: bool) -> Result<Scaled, OptimiseError> {
        let values = self.values(u);
        let (factor, offset) = self.scale_of(part);
        let exact = self.problem.gradients == Gradients::Exact;
        let (value, physical) = self.physical(part, &values, gradient && exact)?;
        let value = factor * (value - offset);
        let gradient = match (gradient, exact) {
            (false, _) => None,
            (true, true) => Some(self.per_width(factor, &physical)),
            (true, false) => {
                let mut g = Vec::with_capacity(u.len());
                for j in 0..u.len() {
                    let at = |h: f64| -> Result<f64, OptimiseError> {
                        let mut v = u.to_vec();
                        v[j] += h;
                        let values = self.values(&v);
                        Ok(factor * self.physical(part, &values, false)?.0)
                    };
                    // One-sided at a bound, so that no step leaves it.
                    let (up, down) = ((1.0 - u[j]).min(DIFFERENCE_STEP), u[j].min(DIFFERENCE_STEP));
                    g.push((at(up)? - at(-down)?) / (up + down));
                }
                Some(g)
            }
        };
        Ok(Scaled { value, gradient })
    }

    /// A part through the cache, as a callback returns it: failures (a vehicle unstable at the
    /// service speed, a mode whose derivative does not exist) are an infinite objective or an
    /// infinite shortfall, which SLSQP's line search backs away from.
    fn callback(&self, part: Callback, u: &[f64], gradient: Option<&mut [f64]>) -> f64 {
        let wanted = gradient.is_some();
        let cached = self.cache.borrow().entries.iter().find_map(|(p, x, r)| {
            (*p == part && x == u)
                .then(|| r.clone())
                .filter(|r| !wanted || r.as_ref().map_or(true, |s| s.gradient.is_some()))
        });
        let result = match cached {
            Some(r) => r,
            None => {
                if !part.is_later_slot() {
                    (self.on_evaluation)();
                }
                let r = self.scaled(part, u, wanted).map_err(|e| e.to_string());
                let mut cache = self.cache.borrow_mut();
                cache.entries.retain(|(p, _, _)| *p != part);
                cache.entries.push((part, u.to_vec(), r.clone()));
                r
            }
        };
        if part == Callback::Objective {
            *self.evaluations.borrow_mut() += 1;
        }
        match result {
            Ok(s) => {
                if let (Some(g), Some(s)) = (gradient, &s.gradient) {
                    g.copy_from_slice(s);
                }
                self.record(part, u, s.value);
                // SLSQP counts a point feasible only at a shortfall of at most 0, and converges
                // onto an active limit to rounding either side: aiming just inside keeps its
                // optimum feasible.
                match part {
                    Callback::Objective => s.value,
                    Callback::Constraint(..) => s.value + INSIDE,
                }
            }
            Err(_) => {
                if let Some(g) = gradient {
                    g.fill(0.0);
                }
                self.record(part, u, f64::INFINITY);
                f64::INFINITY
            }
        }
    }

    /// Adds an evaluation to the history: the objective starts a step, the constraints at its
    /// point raise its shortfall.
    fn record(&self, part: Callback, u: &[f64], value: f64) {
        let mut history = self.history.borrow_mut();
        match part {
            // An objective that does not exist there is no step.
            Callback::Objective if value.is_finite() => history.push((
                HistoryPoint {
                    objective: value * self.scale,
                    shortfall: 0.0,
                },
                u.to_vec(),
            )),
            Callback::Objective => {}
            Callback::Constraint(..) => {
                let same = self
                    .cache
                    .borrow()
                    .entries
                    .iter()
                    .any(|(p, x, _)| *p == Callback::Objective && x == u);
                if let (true, Some((last, at))) = (same, history.last_mut())
                    && at == u
                {
                    last.shortfall = last.shortfall.max(value);
                }
            }
        }
    }

    /// Every constraint at `values` as SLSQP sees it (the critical speed in each of its slots),
    /// with the exact gradients when `gradient`.
    fn constraints(&self, values: &[f64], gradient: bool) -> Result<Vec<Row>, OptimiseError> {
        self.limits()
            .into_iter()
            .map(|part| {
                let Callback::Constraint(kind, slot) = part else {
                    unreachable!("a limit is a constraint")
                };
                let (value, d) = self.physical(part, values, gradient)?;
                let (factor, offset) = self.scale_of(part);
                Ok(Row {
                    kind,
                    slot,
                    value,
                    shortfall: factor * (value - offset),
                    gradient: self.per_width(factor, &d),
                })
            })
            .collect()
    }

    /// The full account of a point: objective, gradient, constraints, bounds and multipliers.
    fn point(&self, values: &[f64]) -> Result<Iterate, OptimiseError> {
        let p = self.problem;
        let u = self.unscaled(values);
        let at_bound: Vec<Option<bool>> = u
            .iter()
            .map(|&u| {
                if u <= AT_BOUND {
                    Some(false)
                } else if u >= 1.0 - AT_BOUND {
                    Some(true)
                } else {
                    None
                }
            })
            .collect();
        let (objective, gradient) = match self.physical(Callback::Objective, values, true) {
            Ok((v, g)) => (Some(v), g),
            Err(_) => (None, Vec::new()),
        };
        let constraints = self.constraints(values, true)?;
        // No gradient where the objective does not exist there.
        let scaled_gradient = match gradient.is_empty() {
            true => vec![0.0; u.len()],
            false => self.per_width(1.0 / self.scale, &gradient),
        };
        // Stationarity over the free parameters: ∇F + Σ μᵢ∇Gᵢ = 0 for the active constraints.
        let free: Vec<usize> = (0..u.len()).filter(|&j| at_bound[j].is_none()).collect();
        let active: Vec<usize> = (0..constraints.len())
            .filter(|&i| constraints[i].shortfall >= -ACTIVE)
            .collect();
        let a = DMatrix::from_fn(free.len(), active.len(), |r, c| {
            constraints[active[c]].gradient[free[r]]
        });
        let b = DVector::from_fn(free.len(), |r, _| -scaled_gradient[free[r]]);
        let (mu, determined) = if active.is_empty() {
            (DVector::zeros(0), true)
        } else if free.is_empty() {
            // Every parameter at a bound: the bounds alone hold the point.
            (DVector::zeros(active.len()), false)
        } else {
            let svd = a.clone().svd(true, true);
            let largest = svd.singular_values.max();
            let rank = svd
                .singular_values
                .iter()
                .filter(|&&s| s > 1e-9 * largest.max(f64::MIN_POSITIVE))
                .count();
            let mu = svd
                .solve(&b, 1e-9 * largest.max(f64::MIN_POSITIVE))
                .unwrap_or_else(|_| DVector::zeros(active.len()));
            (mu, rank == active.len() && objective.is_some())
        };
        let residual = if free.is_empty() {
            0.0
        } else {
            (&a * &mu - &b).norm()
        };
        let stationarity = residual;
        // A point that breaks a limit is no optimum: its multipliers price nothing.
        let feasible = constraints.iter().all(|r| r.shortfall <= 0.0);
        // ∂F*/∂limit = μ·∂G/∂limit = −μ·factor (G = factor·(value − limit)), and the objective
        // is F·scale; a limit of several slots (the critical speed's crossings) moves them all,
        // so its multiplier is their sum.
        let multiplier = |i: usize| match active.iter().position(|&a| a == i) {
            None => Some(0.0),
            Some(_) if !determined || !feasible => None,
            Some(s) => {
                let (factor, _) = self.scale_of(Callback::Constraint(constraints[i].kind, 0));
                Some(-mu[s] * factor * self.scale)
            }
        };
        let constraints = constraints
            .iter()
            .enumerate()
            .filter(|(_, row)| row.slot == 0)
            .map(|(i, row)| {
                let kind = &row.kind;
                let slots: Vec<usize> = (i..constraints.len())
                    .filter(|&j| constraints[j].kind == *kind)
                    .collect();
                let limit = match kind {
                    ConstraintKind::CriticalSpeed => {
                        p.critical_speed.as_ref().expect("a limit").minimum
                    }
                    ConstraintKind::MinDamping => p.min_damping.expect("a limit"),
                    ConstraintKind::Against => self.against.expect("ε").epsilon,
                };
                let stable_through_range = *kind == ConstraintKind::CriticalSpeed
                    && p.critical_speed
                        .as_ref()
                        .is_some_and(|l| row.value >= l.scan.high());
                let at_limit = slots.iter().filter(|j| active.contains(j)).count();
                ConstraintValue {
                    kind: *kind,
                    value: row.value,
                    stable_through_range,
                    limit,
                    shortfall: row.shortfall,
                    active: at_limit > 0,
                    at_limit,
                    multiplier: slots.iter().map(|&j| multiplier(j)).sum(),
                }
            })
            .collect();
        Ok(Iterate {
            values: values.to_vec(),
            objective,
            gradient,
            constraints,
            at_bound,
            stationarity,
        })
    }

    /// SLSQP from `u0` on `function` (the objective, or the squared shortfalls) under the
    /// constraints of `constrained`, in at most `evaluations` evaluations.
    fn minimise(
        &self,
        function: &Function<'_>,
        u0: &[f64],
        constrained: &[Callback],
        evaluations: usize,
    ) -> Result<(&'static str, bool, Vec<f64>), OptimiseError> {
        let bounds = vec![(0.0, 1.0); u0.len()];
        let closures: Vec<_> = constrained
            .iter()
            .map(|&limit| {
                move |u: &[f64], g: Option<&mut [f64]>, _: &mut ()| self.callback(limit, u, g)
            })
            .collect();
        let cons: Vec<&dyn Func<()>> = closures.iter().map(|c| c as &dyn Func<()>).collect();
        let tolerances = StopTols {
            ftol_rel: OBJECTIVE_TOLERANCE,
            xtol_rel: 0.0,
            xtol_abs: vec![PARAMETER_TOLERANCE; u0.len()],
            ..StopTols::default()
        };
        let result = slsqp::minimize(
            |u: &[f64], g: Option<&mut [f64]>, _: &mut ()| function(u, g),
            u0,
            &bounds,
            &cons,
            (),
            evaluations,
            Some(tolerances),
        );
        match result {
            Ok((status, u, _)) => {
                let (word, converged) = match status {
                    SuccessStatus::Success => ("converged", true),
                    SuccessStatus::StopValReached => ("stop value reached", true),
                    SuccessStatus::FtolReached => ("objective tolerance reached", true),
                    SuccessStatus::XtolReached => ("parameter tolerance reached", true),
                    SuccessStatus::MaxEvalReached => ("evaluation limit reached", false),
                    SuccessStatus::MaxTimeReached => ("time limit reached", false),
                };
                Ok((word, converged, u))
            }
            // Rounding limits the last steps: the point is as good as SLSQP can make it, and the
            // stationarity of the report says how good.
            Err((FailStatus::RoundoffLimited, u, _)) => Ok(("limited by rounding", true, u)),
            Err((status, _, _)) => Err(OptimiseError::Solver(format!("{status:?}"))),
        }
    }

    /// One optimisation from the SI values `start`.
    fn run(&self, start: &[f64]) -> Result<Outcome, OptimiseError> {
        let limits = self.limits();
        let mut u = self.unscaled(start);
        let mut feasibility_evaluations = 0;
        // Moved to feasibility first: the squared shortfalls (each pushed a little inside its
        // limit) minimised over the bounds.
        let shortfall_at = |u: &[f64], gradient: bool| -> Result<Vec<Scaled>, OptimiseError> {
            limits
                .iter()
                .map(|&limit| {
                    if !limit.is_later_slot() {
                        (self.on_evaluation)();
                    }
                    self.scaled(limit, u, gradient)
                })
                .collect()
        };
        let broken = |s: &[Scaled]| s.iter().any(|s| s.value > 0.0);
        if !limits.is_empty() && broken(&shortfall_at(&u, false)?) {
            let count = RefCell::new(0usize);
            let squared = |u: &[f64], g: Option<&mut [f64]>| -> f64 {
                *count.borrow_mut() += 1;
                let Ok(parts) = shortfall_at(u, g.is_some()) else {
                    return f64::INFINITY;
                };
                let mut sum = 0.0;
                let mut grad = vec![0.0; u.len()];
                for s in &parts {
                    let excess = (s.value + FEASIBILITY_MARGIN).max(0.0);
                    sum += excess * excess;
                    if let Some(d) = &s.gradient {
                        for (g, d) in grad.iter_mut().zip(d) {
                            *g += 2.0 * excess * d;
                        }
                    }
                }
                if let Some(g) = g {
                    g.copy_from_slice(&grad);
                }
                sum
            };
            let (word, _, moved) =
                self.minimise(&squared, &u, &[], self.problem.max_evaluations)?;
            feasibility_evaluations = *count.borrow();
            if broken(&shortfall_at(&moved, false)?) {
                let point = self.point(&self.values(&moved))?;
                return Ok(Outcome::Infeasible {
                    point,
                    termination: Termination {
                        status: word,
                        converged: false,
                        evaluations: 0,
                        feasibility_evaluations,
                    },
                });
            }
            u = moved;
        }
        let objective =
            |u: &[f64], g: Option<&mut [f64]>| -> f64 { self.callback(Callback::Objective, u, g) };
        self.history.borrow_mut().clear();
        *self.evaluations.borrow_mut() = 0;
        // The descent and the optimisation share one budget, so that --max-evaluations bounds
        // the work of a start; a descent that spent it leaves its feasible point unoptimised.
        let left = self
            .problem
            .max_evaluations
            .saturating_sub(feasibility_evaluations);
        let (word, converged, returned) = if left == 0 {
            (
                "evaluation limit reached in the descent to the limits",
                false,
                u.clone(),
            )
        } else {
            self.minimise(&objective, &u, &limits, left)?
        };
        // SLSQP returns the best point it counts feasible, at a shortfall of at most 0 to the
        // last bit, which rounding denies a point on an active limit; the best point of the
        // history within the limits (each aimed just inside them) is the optimum.
        let optimum = self
            .history
            .borrow()
            .iter()
            .filter(|(step, _)| step.shortfall <= 0.0)
            .min_by(|a, b| a.0.objective.total_cmp(&b.0.objective))
            .map_or(returned, |(_, u)| u.clone());
        let point = self.point(&self.values(&optimum))?;
        if point.objective.is_none() {
            return Err(OptimiseError::Problem(
                "the objective does not exist at the point SLSQP returned".into(),
            ));
        }
        let termination = Termination {
            status: word,
            converged: converged && point.feasible(),
            evaluations: *self.evaluations.borrow(),
            feasibility_evaluations,
        };
        let history = self.history.borrow().iter().map(|(s, _)| *s).collect();
        Ok(if point.feasible() {
            Outcome::Optimum {
                point,
                termination,
                history,
            }
        } else {
            Outcome::Infeasible { point, termination }
        })
    }
}

impl Problem {
    /// Checks the bounds and limits against the parameters and the model.
    fn check(&self) -> Result<(), OptimiseError> {
        let info = self.start.info();
        if self.parameters.is_empty() {
            return Err(OptimiseError::Problem("no parameters to optimise".into()));
        }
        if self.bounds.len() != self.parameters.len() {
            return Err(OptimiseError::Problem(
                "one pair of bounds per parameter".into(),
            ));
        }
        for (&p, &(lo, hi)) in self.parameters.iter().zip(&self.bounds) {
            let parameter = &info.parameters[p];
            if !(lo < hi && parameter.range.contains(lo) && parameter.range.contains(hi)) {
                return Err(OptimiseError::Problem(format!(
                    "the bounds {lo}–{hi} {} of {} are not an interval inside its range",
                    parameter.unit, parameter.name
                )));
            }
        }
        if let Some(limit) = &self.critical_speed {
            let (lo, hi) = (limit.scan.low(), limit.scan.high());
            if !(limit.minimum > 0.0 && lo < limit.minimum && limit.minimum < hi) {
                return Err(OptimiseError::Problem(format!(
                    "the critical-speed limit {} m/s must lie inside the searched range {lo}–{hi} m/s",
                    limit.minimum
                )));
            }
        }
        if let Some(z) = self.min_damping
            && !(z > 0.0 && z < 1.0)
        {
            return Err(OptimiseError::Problem(format!(
                "the minimum damping ratio must lie between 0 and 1, not {z}"
            )));
        }
        Ok(())
    }

    /// The model's values of the parameters, moved inside the bounds.
    pub fn start_values(&self) -> Vec<f64> {
        self.parameters
            .iter()
            .zip(&self.bounds)
            .map(|(&p, &(lo, hi))| self.start.model().values()[p].clamp(lo, hi))
            .collect()
    }

    fn scaling<'a>(
        &'a self,
        objective: &'a Objective,
        against: Option<&'a Against>,
        on_evaluation: &'a dyn Fn(),
    ) -> Result<Scaling<'a>, OptimiseError> {
        self.check()?;
        let mut scaling = Scaling {
            problem: self,
            objective,
            against,
            scale: 1.0,
            cache: RefCell::new(Cache::default()),
            crossings: RefCell::new(None),
            history: RefCell::new(Vec::new()),
            evaluations: RefCell::new(0),
            on_evaluation,
        };
        // The objective at the start scales it; a start where it does not exist (unstable at
        // the service speed) leaves it unscaled.
        if let Ok((value, _)) = scaling.physical(Callback::Objective, &self.start_values(), false)
            && value > 0.0
        {
            scaling.scale = value;
        }
        Ok(scaling)
    }
}

/// `samples` points of a Latin hypercube in [0, 1]^`dimensions`, drawn from `seed`: each
/// coordinate's `samples` strata each hold one point.
pub fn latin_hypercube(samples: usize, dimensions: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut random = SplitMix64(seed);
    let mut points = vec![vec![0.0; dimensions]; samples];
    for d in 0..dimensions {
        let mut strata: Vec<usize> = (0..samples).collect();
        // Fisher–Yates.
        for i in (1..samples).rev() {
            let j = (random.next() % (i as u64 + 1)) as usize;
            strata.swap(i, j);
        }
        for (point, &s) in points.iter_mut().zip(&strata) {
            point[d] = (s as f64 + random.uniform()) / samples as f64;
        }
    }
    points
}

/// Minimises the problem's objective from the model's values and from `starts − 1` more points
/// of a Latin hypercube inside the bounds (drawn from `seed`); `progress` hears the fraction of
/// the work done, after every figure computed.
pub fn optimise(
    problem: &Problem,
    starts: usize,
    seed: u64,
    progress: &dyn Fn(f64),
) -> Result<Optimisation, OptimiseError> {
    let counted = Counted::new(problem, starts, progress);
    let tick = || counted.evaluated();
    let scaling = problem.scaling(&problem.objective, None, &tick)?;
    let start_values = problem.start_values();
    let start = scaling.point(&start_values)?;
    let mut values = vec![start_values.clone()];
    for u in latin_hypercube(starts.saturating_sub(1), problem.parameters.len(), seed) {
        values.push(scaling.values(&u));
    }
    let mut runs = Vec::new();
    for (i, v) in values.into_iter().enumerate() {
        let outcome = scaling.run(&v)?;
        runs.push((v, outcome));
        counted.finished(i + 1);
    }
    let best = best_run(&runs);
    Ok(Optimisation { start, runs, best })
}

/// The progress of a run of `runs` optimisations (starts, or points of a front), counted in
/// the figures computed: each optimisation may compute the objective and every limit at each
/// of at most `max_evaluations` points, the descent to feasibility and the optimisation together.
struct Counted<'a> {
    runs: f64,
    budget: f64,
    finished: Cell<usize>,
    in_run: Cell<usize>,
    progress: &'a dyn Fn(f64),
}

impl<'a> Counted<'a> {
    fn new(problem: &Problem, runs: usize, progress: &'a dyn Fn(f64)) -> Counted<'a> {
        let limits = usize::from(problem.critical_speed.is_some())
            + usize::from(problem.min_damping.is_some());
        Counted {
            runs: runs.max(1) as f64,
            budget: (problem.max_evaluations * (1 + limits)).max(1) as f64,
            finished: Cell::new(0),
            in_run: Cell::new(0),
            progress,
        }
    }

    /// One more figure computed in the current run (never past 99 % of it).
    fn evaluated(&self) {
        self.in_run.set(self.in_run.get() + 1);
        let within = (self.in_run.get() as f64 / self.budget).min(0.99);
        (self.progress)((self.finished.get() as f64 + within) / self.runs);
    }

    /// `runs` runs finished.
    fn finished(&self, runs: usize) {
        self.finished.set(runs);
        self.in_run.set(0);
        (self.progress)(runs as f64 / self.runs);
    }
}

fn best_run(runs: &[(Vec<f64>, Outcome)]) -> usize {
    let key = |o: &Outcome| match o {
        Outcome::Optimum { point, .. } => (0, point.objective.unwrap_or(f64::INFINITY)),
        Outcome::Infeasible { point, .. } => (1, point.shortfall()),
    };
    (0..runs.len())
        .min_by(|&a, &b| {
            let (ka, kb) = (key(&runs[a].1), key(&runs[b].1));
            ka.0.cmp(&kb.0).then(ka.1.total_cmp(&kb.1))
        })
        .unwrap_or(0)
}

/// A point of the trade-off between the objective and a second one.
#[derive(Clone, Debug, PartialEq)]
pub struct ParetoPoint {
    /// The second objective's limit ε of this point.
    pub epsilon: f64,
    pub objective: f64,
    pub against: f64,
    pub values: Vec<f64>,
    /// ∂objective/∂ε along the front (the multiplier of the ε-constraint): the objective gained
    /// per unit of the second objective given up; `None` when not determined.
    pub slope: Option<f64>,
    pub converged: bool,
}

/// `count` points (at least 2) of the Pareto front between the problem's objective and
/// `against`, by the ε-constraint method: the objective minimised with `against` at most ε, for
/// ε evenly spaced between the least `against` can be (its own optimum) and its value at the
/// objective's optimum `optimum` (SI values of the parameters).
pub fn pareto(
    problem: &Problem,
    against: &Objective,
    optimum: &[f64],
    count: usize,
    progress: &dyn Fn(f64),
) -> Result<Vec<ParetoPoint>, OptimiseError> {
    let count = count.max(2);
    let counted = Counted::new(problem, count, progress);
    let tick = || counted.evaluated();
    let first = problem.scaling(&problem.objective, None, &tick)?;
    let (objective_at_optimum, _) = first.physical(Callback::Objective, optimum, false)?;
    // The second objective's own optimum, from the first objective's.
    let second = Problem {
        objective: against.clone(),
        ..problem.clone()
    };
    let second = second.scaling(against, None, &tick)?;
    let (against_at_optimum, _) = second.physical(Callback::Objective, optimum, false)?;
    let Outcome::Optimum { point: low, .. } = second.run(optimum)? else {
        return Err(OptimiseError::Problem(
            "no point within the limits was found for the second objective alone".into(),
        ));
    };
    counted.finished(1);
    let lowest = low.objective.expect("an optimum's objective");
    let highest = against_at_optimum;
    let mut front = Vec::new();
    let mut from = low.values.clone();
    for j in 0..count {
        let epsilon = lowest + (highest - lowest) * j as f64 / (count - 1) as f64;
        if j + 1 == count || highest - lowest <= 1e-9 * highest.abs() {
            front.push(ParetoPoint {
                epsilon,
                objective: objective_at_optimum,
                against: against_at_optimum,
                values: optimum.to_vec(),
                slope: Some(0.0),
                converged: true,
            });
            if j + 1 < count {
                // The objectives do not conflict: one point is the whole front.
                break;
            }
            continue;
        }
        // Just above the second objective's least value, so that its own optimum is feasible.
        let epsilon = epsilon.max(lowest * (1.0 + 1e-6));
        let limit = Against {
            objective: against.clone(),
            epsilon,
        };
        let scaling = problem.scaling(&problem.objective, Some(&limit), &tick)?;
        let outcome = scaling.run(&from)?;
        let Outcome::Optimum {
            point, termination, ..
        } = &outcome
        else {
            return Err(OptimiseError::Problem(format!(
                "no point within the limits has the second objective at most {epsilon}"
            )));
        };
        let bound = point
            .constraints
            .iter()
            .find(|c| c.kind == ConstraintKind::Against)
            .expect("the ε-constraint");
        front.push(ParetoPoint {
            epsilon,
            objective: point.objective.expect("an optimum's objective"),
            against: bound.value,
            values: point.values.clone(),
            slope: bound.multiplier,
            converged: termination.converged,
        });
        from = point.values.clone();
        counted.finished(j + 2);
    }
    Ok(front)
}

#[cfg(test)]
mod tests {
    use super::latin_hypercube;

    #[test]
    fn a_latin_hypercube_puts_one_point_in_each_stratum_of_each_coordinate() {
        let points = latin_hypercube(7, 3, 11);
        assert_eq!(points.len(), 7);
        for d in 0..3 {
            let mut strata: Vec<usize> = points.iter().map(|p| (p[d] * 7.0) as usize).collect();
            strata.sort_unstable();
            assert_eq!(strata, (0..7).collect::<Vec<_>>(), "coordinate {d}");
        }
        // Another seed, another design; the same seed, the same.
        assert_ne!(points, latin_hypercube(7, 3, 12));
        assert_eq!(points, latin_hypercube(7, 3, 11));
    }
}
