//! `railride optimise`: the suspension that gives the best ride within bounds, with a minimum
//! critical speed and a minimum damping ratio as constraints: SLSQP on the exact gradients of
//! the objective and the constraints ([`railride::runtime::optimise`]). It reports the optimum,
//! each parameter's change and active bound, each constraint with its Lagrange multiplier (what
//! one unit more of the limit costs in objective), `ride`'s figures at the optimum and, with
//! `--pareto`, the trade-off against a second objective.

use std::fmt;

use anyhow::Context;
use model_dsl::Quantity;
use railride::runtime::objective::Objective;
use railride::runtime::optimise::{
    self, ACTIVE, ConstraintKind, ConstraintValue, CriticalSpeedLimit, Gradients,
    OBJECTIVE_TOLERANCE, Outcome, PARAMETER_TOLERANCE, ParetoPoint, Point, Problem, Step,
};
use railride::runtime::response::IfUnstable;
use railride::runtime::{Dimension, ModelInfo, OperatingPoint};
use serde::Serialize;

use super::ride::{self, RideReport};
use super::{Command, Failure, GridArgs, KMH, ModelArgs, Options, OutputArgs, RunArgs};
use crate::charts::{self, Series, Style};
use crate::progress::Progress;
use crate::report::{File, Report, TrackJson, csv_file, csv_writer, exact, short};

/// The default bounds: this fraction of the start either side.
const DEFAULT_SPAN: f64 = 0.2;

/// The scan of the critical-speed search, km/h, as `modes --speeds LO:HI:10` scans.
const SCAN_STEP_KMH: f64 = 10.0;

/// The lowest speed of the default searched range, km/h.
const LOWEST_SPEED_KMH: f64 = 10.0;

/// The top of the default searched range, as a multiple of the limit.
const RANGE_ABOVE_LIMIT: f64 = 1.5;

const OBJECTIVE_HELP: &str = "The ride figure to minimise: `wz:OUTPUT` (Sperling's Wz), \
`aw:OUTPUT` (ISO 2631-1 weighted rms, m/s²), `rms:OUTPUT` or `rms:OUTPUT:LO:HI` (rms \
acceleration over the analysed range or a band in Hz, m/s²), `nmv:PLACE` (EN 12299 N_MV \
estimate), or a weighted sum: `wz:body_vertical+0.5*wz:body_lateral`";

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    run: RunArgs,
    /// The parameters to optimise, comma-separated (not the running speed, which is the
    /// service condition).
    #[arg(long, value_delimiter = ',', required = true)]
    params: Vec<String>,
    /// Bounds of one parameter, NAME=LO:HI, each in SI or with its unit
    /// (`k_bbf_y=150kN/m:250kN/m`) [default: ±20 % of the start, inside the parameter's
    /// range]. Repeatable.
    #[arg(long = "bounds", value_name = "NAME=LO:HI")]
    bounds: Vec<String>,
    #[arg(long, value_name = "SPEC", help = OBJECTIVE_HELP)]
    objective: String,
    /// The lowest critical speed allowed: a number in km/h, or with its unit. The critical
    /// speed is the lowest speed of --critical-range at which a mode grows.
    #[arg(long, value_name = "SPEED", value_parser = super::speed)]
    min_critical_speed: Option<f64>,
    /// The speeds searched for the critical speed, LO:HI in km/h, scanned every 10 km/h and
    /// refined to rounding [default: 10 km/h to 1.5 times --min-critical-speed].
    #[arg(long, value_name = "LO:HI", requires = "min_critical_speed")]
    critical_range: Option<String>,
    /// The smallest damping ratio allowed for any mode at the service speed (rigid-body modes
    /// aside), e.g. 0.05.
    #[arg(long, value_name = "ZETA")]
    min_damping: Option<f64>,
    /// Optimisations from this many starts: the model's values and points of a Latin hypercube
    /// inside the bounds; the best is reported.
    #[arg(long, value_name = "N", default_value_t = 1,
          value_parser = clap::value_parser!(u32).range(1..=1000))]
    starts: u32,
    /// The seed of the Latin hypercube of --starts.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Trace this many points of the trade-off between --objective and --against, by the
    /// ε-constraint method.
    #[arg(long, value_name = "N", requires = "against",
          value_parser = clap::value_parser!(u32).range(2..=100))]
    pareto: Option<u32>,
    /// The second objective of --pareto, written as --objective.
    #[arg(long, value_name = "SPEC", requires = "pareto")]
    against: Option<String>,
    /// The most evaluations of the objective in one optimisation.
    #[arg(long, value_name = "N", default_value_t = 300,
          value_parser = clap::value_parser!(u32).range(2..=100_000))]
    max_evaluations: u32,
    /// `exact` (the generator's derivatives) or `differences` (central differences of the
    /// values: slower, for a check).
    #[arg(long, value_name = "HOW", default_value = "exact", value_parser = gradients)]
    gradients: Gradients,
    #[command(flatten)]
    grid: GridArgs,
    #[command(flatten)]
    output: OutputArgs,
}

fn gradients(text: &str) -> Result<Gradients, String> {
    match text {
        "exact" => Ok(Gradients::Exact),
        "differences" => Ok(Gradients::CentralDifferences),
        _ => Err(format!("`{text}` is neither `exact` nor `differences`")),
    }
}

/// A bound as written: SI when bare, else in a unit of the parameter's dimension.
fn bound_value(text: &str, name: &str, dimension: Dimension, unit: &str) -> Result<f64, Failure> {
    let usage = |why: String| Failure::Usage(format!("--bounds {name}: {why}"));
    let q: Quantity =
        model_dsl::parse_quantity(text.trim()).map_err(|e| usage(format!("`{text}`: {e}")))?;
    match q.dimension {
        Some(d) if d != dimension => Err(usage(format!(
            "`{text}` is a {}, but {name} is in {unit}",
            d.describe()
        ))),
        _ => Ok(q.value),
    }
}

impl Args {
    /// The indices of `--params`, each once.
    fn parameters(&self, info: &ModelInfo) -> Result<Vec<usize>, Failure> {
        let mut indices = Vec::new();
        for name in self.params.iter().map(|p| p.trim()) {
            let index = info.parameter_index(name).ok_or_else(|| {
                Failure::Usage(format!(
                    "--params: unknown parameter `{name}` of model {}; `railride models` lists them",
                    info.name
                ))
            })?;
            if info.running_speed() == Some(index) {
                return Err(Failure::Usage(format!(
                    "--params: `{name}` is the running speed, the service condition, not a design parameter; give it with --speed"
                )));
            }
            if !indices.contains(&index) {
                indices.push(index);
            }
        }
        Ok(indices)
    }

    /// The bounds of each parameter: `--bounds`, or ±20 % of the start inside its range.
    fn bounds(
        &self,
        point: &OperatingPoint,
        parameters: &[usize],
    ) -> Result<Vec<(f64, f64)>, Failure> {
        let info = point.info();
        let mut given: Vec<(usize, (f64, f64))> = Vec::new();
        for spec in &self.bounds {
            let usage = |why: String| Failure::Usage(format!("--bounds {spec}: {why}"));
            let (name, range) = spec
                .split_once('=')
                .ok_or_else(|| usage("expected NAME=LO:HI".into()))?;
            let name = name.trim();
            let index = parameters
                .iter()
                .copied()
                .find(|&i| info.parameters[i].name == name)
                .ok_or_else(|| usage(format!("`{name}` is not one of --params")))?;
            let p = &info.parameters[index];
            let (lo, hi) = range
                .split_once(':')
                .ok_or_else(|| usage("expected NAME=LO:HI".into()))?;
            let lo = bound_value(lo, name, p.dimension, p.unit)?;
            let hi = bound_value(hi, name, p.dimension, p.unit)?;
            if lo >= hi || lo.is_nan() || hi.is_nan() {
                return Err(usage(format!(
                    "the lower bound {lo} is not below the upper {hi}"
                )));
            }
            for v in [lo, hi] {
                if !p.range.contains(v) {
                    return Err(usage(format!(
                        "{} {} is outside the range of {name}, {}",
                        exact(v),
                        p.unit,
                        p.range
                    )));
                }
            }
            if given.iter().any(|(i, _)| *i == index) {
                return Err(usage(
                    "given twice; give each parameter's bounds once".into(),
                ));
            }
            given.push((index, (lo, hi)));
        }
        parameters
            .iter()
            .map(|&i| {
                if let Some((_, b)) = given.iter().find(|(g, _)| *g == i) {
                    return Ok(*b);
                }
                let p = &info.parameters[i];
                let start = point.model().values()[i];
                let inside = |v: f64| {
                    if p.range.contains(v) {
                        v
                    } else {
                        v.clamp(p.range.lower, p.range.upper)
                    }
                };
                let (lo, hi) = (
                    inside(start * (1.0 - DEFAULT_SPAN)),
                    inside(start * (1.0 + DEFAULT_SPAN)),
                );
                if !(lo < hi && p.range.contains(lo) && p.range.contains(hi)) {
                    return Err(Failure::Usage(format!(
                        "{} starts at {} {}, where ±20 % is no interval inside its range {}: give --bounds {}=LO:HI",
                        p.name,
                        exact(start),
                        p.unit,
                        p.range,
                        p.name
                    )));
                }
                Ok((lo, hi))
            })
            .collect()
    }

    /// The critical-speed limit and its searched range, m/s.
    fn critical_speed(&self, info: &ModelInfo) -> Result<Option<CriticalSpeedLimit>, Failure> {
        let Some(minimum) = self.min_critical_speed else {
            return Ok(None);
        };
        if info.running_speed().is_none() {
            return Err(Failure::Usage(format!(
                "--min-critical-speed: model {} has no running speed, so no critical speed",
                info.name
            )));
        }
        let range = match &self.critical_range {
            None => (LOWEST_SPEED_KMH / KMH, RANGE_ABOVE_LIMIT * minimum),
            Some(text) => {
                let usage = |why: String| Failure::Usage(format!("--critical-range {text}: {why}"));
                let (lo, hi) = text
                    .split_once(':')
                    .ok_or_else(|| usage("expected LO:HI in km/h".into()))?;
                let lo = super::speed(lo).map_err(usage)?;
                let hi = super::speed(hi).map_err(usage)?;
                if !(lo < minimum && minimum < hi) {
                    return Err(usage(format!(
                        "the range must contain the limit {} km/h",
                        short(minimum * KMH)
                    )));
                }
                (lo, hi)
            }
        };
        Ok(Some(CriticalSpeedLimit {
            minimum,
            range,
            step: (SCAN_STEP_KMH / KMH).min((range.1 - range.0) / 4.0),
        }))
    }
}

impl Command for Args {
    type Report = OptimiseReport;

    fn options(&self) -> Options<'_> {
        Options::model(&self.output, &self.model)
    }

    fn run(&self) -> Result<OptimiseReport, Failure> {
        let point = self.run.point(&self.model)?;
        let info = point.info();
        let parameters = self.parameters(info)?;
        let bounds = self.bounds(&point, &parameters)?;
        let objective = Objective::parse(&self.objective, info)
            .map_err(|e| Failure::Usage(format!("--objective: {e}")))?;
        let against = match &self.against {
            Some(text) => Some(
                Objective::parse(text, info)
                    .map_err(|e| Failure::Usage(format!("--against: {e}")))?,
            ),
            None => None,
        };
        if let Some(z) = self.min_damping
            && !(z > 0.0 && z < 1.0)
        {
            return Err(Failure::Usage(format!(
                "--min-damping must lie between 0 and 1, not {z}"
            )));
        }
        let frequencies = self.grid.frequencies(ride::BAND)?;
        let problem = Problem {
            start: point.clone(),
            objective,
            frequencies: frequencies.clone(),
            parameters: parameters.clone(),
            bounds: bounds.clone(),
            critical_speed: self.critical_speed(info)?,
            min_damping: self.min_damping,
            gradients: self.gradients,
            max_evaluations: self.max_evaluations as usize,
        };
        let fail = |e: optimise::OptimiseError| {
            Failure::Run(anyhow::anyhow!("optimisation of {}: {e}", info.name))
        };
        let progress = Progress::new("optimise");
        let share = if self.pareto.is_some() { 0.5 } else { 1.0 };
        let optimisation = optimise::optimise(&problem, self.starts as usize, self.seed, &|f| {
            progress.update(share * f)
        })
        .map_err(fail)?;
        let best = optimisation.best();
        let at = |values: &[f64]| -> Result<OperatingPoint, Failure> {
            let mut model = point.model().clone();
            for (&p, &v) in parameters.iter().zip(values) {
                model
                    .set_index(p, v)
                    .map_err(|e| Failure::Run(anyhow::anyhow!("{e}")))?;
            }
            point
                .with_model(model)
                .map_err(|e| Failure::Run(anyhow::anyhow!("the model {}: {e}", info.name)))
        };
        let figures = ride::figures(&at(&best.point().values)?, &frequencies, IfUnstable::Fail);
        let start_figures = ride::figures(
            &at(&optimisation.start.values)?,
            &frequencies,
            IfUnstable::Fail,
        )
        .ok();
        let pareto = match (&against, self.pareto, best) {
            (Some(against), Some(count), Outcome::Optimum { point: optimum, .. }) => Some(
                optimise::pareto(&problem, against, &optimum.values, count as usize, &|f| {
                    progress.update(0.5 + 0.5 * f)
                })
                .map_err(fail)?,
            ),
            _ => None,
        };
        drop(progress);
        let feasible = matches!(best, Outcome::Optimum { .. });
        let figures = match (figures, feasible) {
            (Ok(f), _) => Some(f),
            (Err(e), true) => return Err(e),
            // The least infeasible point may not settle at the service speed: no figures.
            (Err(_), false) => None,
        };
        Ok(OptimiseReport::of(
            self,
            &point,
            &problem,
            &optimisation,
            figures,
            start_figures,
            pareto,
        ))
    }

    fn check(&self, report: &OptimiseReport) -> Option<String> {
        (!report.feasible).then(|| {
            format!(
                "no point within the bounds meets every limit; the least infeasible found misses by {}",
                report.shortfall_words()
            )
        })
    }
}

#[derive(Serialize)]
struct ObjectiveJson {
    spec: String,
    /// Absent when the objective does not exist at the start (the vehicle does not settle
    /// there at the service speed).
    #[serde(skip_serializing_if = "Option::is_none")]
    start: Option<f64>,
    /// At the optimum (at the least infeasible point when no point meets the limits); absent
    /// when the objective does not exist there.
    #[serde(skip_serializing_if = "Option::is_none")]
    optimum: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    change_percent: Option<f64>,
}

#[derive(Serialize)]
struct ParameterJson {
    name: &'static str,
    unit: &'static str,
    start: f64,
    optimum: f64,
    lower: f64,
    upper: f64,
    change_percent: f64,
    at_bound: bool,
    /// "lower" or "upper" when at a bound.
    #[serde(skip_serializing_if = "Option::is_none")]
    bound: Option<&'static str>,
    /// ∂objective/∂parameter at the optimum, objective units per unit of the parameter.
    #[serde(skip_serializing_if = "Option::is_none")]
    gradient: Option<f64>,
}

#[derive(Serialize)]
struct ConstraintJson {
    /// `critical_speed`, `min_damping` or `against`.
    name: &'static str,
    unit: &'static str,
    value: f64,
    limit: f64,
    /// For the critical speed: no mode grows anywhere in the searched range, whose top `value`
    /// is.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    stable_through_range: bool,
    active: bool,
    /// ∂(optimal objective)/∂(limit): the objective one unit more of the limit costs (per km/h
    /// for the critical speed); 0 when inactive, absent when undetermined.
    #[serde(skip_serializing_if = "Option::is_none")]
    multiplier: Option<f64>,
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    multiplier_undetermined: bool,
}

impl ConstraintJson {
    fn of(c: &ConstraintValue) -> ConstraintJson {
        let (name, unit, scale) = match c.kind {
            ConstraintKind::CriticalSpeed => ("critical_speed", "km/h", KMH),
            ConstraintKind::MinDamping => ("min_damping", "", 1.0),
            ConstraintKind::Against => ("against", "", 1.0),
        };
        ConstraintJson {
            name,
            unit,
            value: c.value * scale,
            limit: c.limit * scale,
            stable_through_range: c.stable_through_range,
            active: c.active,
            multiplier: c.multiplier.map(|m| m / scale),
            multiplier_undetermined: c.multiplier.is_none(),
        }
    }
}

#[derive(Serialize)]
struct StartJson {
    /// The start's values, SI, in the order of `parameters`.
    values: Vec<f64>,
    feasible: bool,
    converged: bool,
    status: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    objective: Option<f64>,
    evaluations: usize,
}

#[derive(Serialize)]
struct ToleranceJson {
    /// SLSQP stops when the objective changes by less than this fraction.
    objective_relative: f64,
    /// … or when every parameter moves by less than this fraction of its bounds' width.
    parameter_of_bounds: f64,
    /// A constraint within this fraction of its limit is active.
    active_relative: f64,
}

#[derive(Serialize)]
struct ParetoJson {
    against: String,
    points: Vec<ParetoPointJson>,
}

#[derive(Serialize)]
struct ParetoPointJson {
    epsilon: f64,
    objective: f64,
    against: f64,
    /// ∂objective/∂ε, the front's slope; absent when undetermined.
    #[serde(skip_serializing_if = "Option::is_none")]
    slope: Option<f64>,
    converged: bool,
    /// The parameters' values, SI, in the order of `parameters`.
    values: Vec<f64>,
}

#[derive(Serialize)]
pub struct OptimiseReport {
    model: &'static str,
    speed_kmh: f64,
    #[serde(flatten)]
    track: TrackJson,
    objective: ObjectiveJson,
    parameters: Vec<ParameterJson>,
    constraints: Vec<ConstraintJson>,
    /// Whether the optimum meets every limit; false for the least infeasible point.
    feasible: bool,
    /// SLSQP stopped on a tolerance at a feasible point.
    converged: bool,
    status: &'static str,
    evaluations: usize,
    /// Evaluations spent moving an infeasible start to the limits.
    feasibility_evaluations: usize,
    /// The Lagrangian's gradient over the parameters not at a bound, in objectives at the start
    /// per width of the bounds: about zero at an optimum.
    stationarity: f64,
    gradients: &'static str,
    tolerances: ToleranceJson,
    starts: Vec<StartJson>,
    /// Index into `starts` of the reported optimum.
    best: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    pareto: Option<ParetoJson>,
    /// `ride`'s report at the optimum; absent at a least infeasible point that does not settle.
    #[serde(skip_serializing_if = "Option::is_none")]
    figures: Option<RideReport>,
    #[serde(skip)]
    start_figures: Option<RideReport>,
    #[serde(skip)]
    history: Vec<Step>,
}

impl OptimiseReport {
    #[allow(clippy::too_many_arguments)]
    fn of(
        args: &Args,
        point: &OperatingPoint,
        problem: &Problem,
        optimisation: &optimise::Optimisation,
        figures: Option<RideReport>,
        start_figures: Option<RideReport>,
        pareto: Option<Vec<ParetoPoint>>,
    ) -> OptimiseReport {
        let info = point.info();
        let best = optimisation.best();
        let optimum: &Point = best.point();
        let start = &optimisation.start;
        let parameters = problem
            .parameters
            .iter()
            .enumerate()
            .map(|(j, &p)| {
                let parameter = &info.parameters[p];
                let (lower, upper) = problem.bounds[j];
                ParameterJson {
                    name: parameter.name,
                    unit: parameter.unit,
                    start: start.values[j],
                    optimum: optimum.values[j],
                    lower,
                    upper,
                    change_percent: 100.0 * (optimum.values[j] / start.values[j] - 1.0),
                    at_bound: optimum.at_bound[j].is_some(),
                    bound: optimum.at_bound[j].map(|upper| if upper { "upper" } else { "lower" }),
                    gradient: optimum.gradient.get(j).copied(),
                }
            })
            .collect();
        let history = match best {
            Outcome::Optimum { history, .. } => history.clone(),
            Outcome::Infeasible { .. } => Vec::new(),
        };
        let termination = best.termination();
        OptimiseReport {
            model: info.name,
            speed_kmh: point.speed() * KMH,
            track: TrackJson::of(point.track()),
            objective: ObjectiveJson {
                spec: args.objective.clone(),
                start: start.objective,
                optimum: optimum.objective,
                change_percent: match (start.objective, optimum.objective) {
                    (Some(s), Some(o)) => Some(100.0 * (o / s - 1.0)),
                    _ => None,
                },
            },
            parameters,
            constraints: optimum.constraints.iter().map(ConstraintJson::of).collect(),
            feasible: matches!(best, Outcome::Optimum { .. }),
            converged: termination.converged,
            status: termination.status,
            evaluations: termination.evaluations,
            feasibility_evaluations: termination.feasibility_evaluations,
            stationarity: optimum.stationarity,
            gradients: match problem.gradients {
                Gradients::Exact => "exact",
                Gradients::CentralDifferences => "central differences",
            },
            tolerances: ToleranceJson {
                objective_relative: OBJECTIVE_TOLERANCE,
                parameter_of_bounds: PARAMETER_TOLERANCE,
                active_relative: ACTIVE,
            },
            starts: optimisation
                .runs
                .iter()
                .map(|(values, outcome)| StartJson {
                    values: values.clone(),
                    feasible: matches!(outcome, Outcome::Optimum { .. }),
                    converged: outcome.termination().converged,
                    status: outcome.termination().status,
                    objective: outcome.point().objective,
                    evaluations: outcome.termination().evaluations,
                })
                .collect(),
            best: optimisation.best,
            pareto: pareto.map(|points| ParetoJson {
                against: args.against.clone().unwrap_or_default(),
                points: points
                    .into_iter()
                    .map(|p| ParetoPointJson {
                        epsilon: p.epsilon,
                        objective: p.objective,
                        against: p.against,
                        slope: p.slope,
                        converged: p.converged,
                        values: p.values,
                    })
                    .collect(),
            }),
            figures,
            start_figures,
            history,
        }
    }

    /// The broken limits of a least infeasible point, in words.
    fn shortfall_words(&self) -> String {
        let broken: Vec<String> = self
            .constraints
            .iter()
            .filter(|c| match c.name {
                "min_damping" | "critical_speed" => c.value < c.limit,
                _ => c.value > c.limit,
            })
            .map(|c| {
                format!(
                    "{} {} {} against the limit {} {}",
                    c.name.replace('_', " "),
                    short(c.value),
                    c.unit,
                    short(c.limit),
                    c.unit
                )
                .replace("  ", " ")
            })
            .collect();
        broken.join(", ")
    }
}

impl fmt::Display for OptimiseReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "optimise {} at {} km/h, track {}",
            self.model,
            short(self.speed_kmh),
            self.track.short()
        )?;
        let o = &self.objective;
        let at = |v: Option<f64>| {
            v.map_or(
                "none (the vehicle does not settle at the service speed)".to_string(),
                short,
            )
        };
        writeln!(
            f,
            "objective {}: {} at the start, {} at the {}{}",
            o.spec,
            at(o.start),
            at(o.optimum),
            if self.feasible {
                "optimum"
            } else {
                "least infeasible point"
            },
            o.change_percent
                .map_or(String::new(), |c| format!(" ({c:+.2} %)"))
        )?;
        writeln!(f)?;
        writeln!(
            f,
            "{:<12} {:>14} {:>14} {:>14} {:>14} {:>9}  unit",
            "parameter", "start", "optimum", "lower", "upper", "change"
        )?;
        for p in &self.parameters {
            writeln!(
                f,
                "{:<12} {:>14} {:>14} {:>14} {:>14} {:>8.2}%  {}{}",
                p.name,
                short(p.start),
                short(p.optimum),
                short(p.lower),
                short(p.upper),
                p.change_percent,
                p.unit,
                p.bound
                    .map_or(String::new(), |b| format!("  (at the {b} bound)")),
            )?;
        }
        if !self.constraints.is_empty() {
            writeln!(f)?;
            writeln!(f, "constraints:")?;
            for c in &self.constraints {
                let (what, relation) = match c.name {
                    "critical_speed" => ("critical speed", "≥"),
                    "min_damping" => ("least damping ratio", "≥"),
                    _ => ("second objective", "≤"),
                };
                let unit = if c.unit.is_empty() {
                    String::new()
                } else {
                    format!(" {}", c.unit)
                };
                let value = if c.stable_through_range {
                    format!(
                        "above {}{unit} (no mode grows in the searched range)",
                        short(c.value)
                    )
                } else {
                    format!("{}{unit}", short(c.value))
                };
                let price = match (c.active, c.multiplier) {
                    (false, _) => "inactive".to_string(),
                    (true, Some(m)) => format!(
                        "active, multiplier {} objective per{}",
                        short(m),
                        if c.unit.is_empty() { " unit".to_string() } else { unit.clone() }
                    ),
                    (true, None) => "active, multiplier undetermined (the active limits' gradients are dependent)".to_string(),
                };
                writeln!(
                    f,
                    "  {what:<20} {value} {relation} {}{unit}: {price}",
                    short(c.limit)
                )?;
            }
        }
        writeln!(f)?;
        if self.feasible {
            writeln!(
                f,
                "SLSQP ({} gradients): {} after {} evaluations{}; {}",
                self.gradients,
                self.status,
                self.evaluations,
                if self.feasibility_evaluations > 0 {
                    format!(
                        " (and {} to move the start to the limits)",
                        self.feasibility_evaluations
                    )
                } else {
                    String::new()
                },
                if self.converged {
                    "converged"
                } else {
                    "NOT converged"
                }
            )?;
        } else {
            writeln!(
                f,
                "NO POINT WITHIN THE BOUNDS MEETS THE LIMITS: the least squared shortfall ({} gradients) stopped on {} after {} evaluations; the point shown is the least infeasible found",
                self.gradients, self.status, self.feasibility_evaluations
            )?;
        }
        writeln!(
            f,
            "tolerances: objective change {:e} relative, parameter step {:e} of the bounds' width; a limit within {:e} of it is active; stationarity {:.1e}",
            self.tolerances.objective_relative,
            self.tolerances.parameter_of_bounds,
            self.tolerances.active_relative,
            self.stationarity
        )?;
        if self.starts.len() > 1 {
            writeln!(
                f,
                "starts ({}, the first the model's values):",
                self.starts.len()
            )?;
            for (i, s) in self.starts.iter().enumerate() {
                let value = s.objective.map_or("—".to_string(), short);
                writeln!(
                    f,
                    "  {:>3}: {value:>10}  {}{}",
                    i + 1,
                    if s.feasible { s.status } else { "infeasible" },
                    if i == self.best { "  (best)" } else { "" }
                )?;
            }
        }
        if let Some(figures) = &self.figures {
            writeln!(f)?;
            writeln!(
                f,
                "ride at the {} (start → optimum):",
                if self.feasible {
                    "optimum"
                } else {
                    "least infeasible point"
                }
            )?;
            let indices = figures.indices();
            // The names' column as wide as the longest (rajdhani37_flex's run to 20).
            let width = indices
                .iter()
                .map(|(name, ..)| name.chars().count())
                .max()
                .unwrap_or(0)
                .max("output".len());
            writeln!(
                f,
                "{:<width$} {:>22} {:>20} {:>22}",
                "output", "rms m/s²", "Wz", "a_w m/s²"
            )?;
            let starts = self.start_figures.as_ref().map(|s| s.indices());
            for (i, (name, rms, wz, aw)) in indices.into_iter().enumerate() {
                let before = starts.as_ref().and_then(|s| s.get(i).copied());
                let pair = |b: Option<f64>, a: f64| match b {
                    Some(b) => format!("{} → {}", short(b), short(a)),
                    None => short(a),
                };
                writeln!(
                    f,
                    "{name:<width$} {:>22} {:>20} {:>22}",
                    pair(before.map(|b| b.1), rms),
                    pair(before.map(|b| b.2), wz),
                    pair(before.map(|b| b.3), aw)
                )?;
            }
        }
        if let Some(p) = &self.pareto {
            writeln!(f)?;
            writeln!(
                f,
                "Pareto front, {} against {}:",
                self.objective.spec, p.against
            )?;
            writeln!(
                f,
                "{:>14} {:>14} {:>14}  slope",
                "ε", "objective", "against"
            )?;
            for q in &p.points {
                writeln!(
                    f,
                    "{:>14} {:>14} {:>14}  {}{}",
                    short(q.epsilon),
                    short(q.objective),
                    short(q.against),
                    q.slope.map_or("undetermined".to_string(), short),
                    if q.converged { "" } else { "  (not converged)" }
                )?;
            }
        }
        Ok(())
    }
}

impl Report for OptimiseReport {
    /// history.csv and .svg (the objective at each evaluation of the best run) and, with
    /// --pareto, pareto.csv and .svg.
    fn files(&self) -> Result<Vec<File>, Failure> {
        let mut files = Vec::new();
        if !self.history.is_empty() {
            let mut w = csv_writer();
            w.write_record(["evaluation", "objective", "shortfall"])
                .context("history.csv")?;
            for (i, s) in self.history.iter().enumerate() {
                w.write_record([
                    (i + 1).to_string(),
                    s.objective.to_string(),
                    s.shortfall.to_string(),
                ])
                .context("history.csv")?;
            }
            files.push(csv_file("history.csv", w)?);
            let points: Vec<(f64, f64)> = self
                .history
                .iter()
                .enumerate()
                .map(|(i, s)| ((i + 1) as f64, s.objective))
                .collect();
            if points.len() >= 2 {
                let svg = charts::linear(
                    &format!("{}: convergence of {}", self.model, self.objective.spec),
                    "evaluation",
                    &format!("objective {}", self.objective.spec),
                    &[Series {
                        label: "objective".into(),
                        points,
                        style: Style::Line,
                    }],
                )
                .map_err(Failure::Run)?;
                files.push(File::new("history.svg", svg));
            }
        }
        if let Some(p) = &self.pareto {
            let mut w = csv_writer();
            let mut header = vec!["epsilon".to_string(), "objective".into(), "against".into()];
            header.extend(
                self.parameters
                    .iter()
                    .map(|q| format!("{}_{}", q.name, q.unit)),
            );
            w.write_record(&header).context("pareto.csv")?;
            for q in &p.points {
                let mut row = vec![
                    q.epsilon.to_string(),
                    q.objective.to_string(),
                    q.against.to_string(),
                ];
                row.extend(q.values.iter().map(|v| v.to_string()));
                w.write_record(&row).context("pareto.csv")?;
            }
            files.push(csv_file("pareto.csv", w)?);
            let svg = charts::linear(
                &format!("{}: Pareto front", self.model),
                &p.against,
                &self.objective.spec,
                &[Series {
                    label: "ε-constraint optima".into(),
                    points: p.points.iter().map(|q| (q.against, q.objective)).collect(),
                    style: Style::Markers,
                }],
            )
            .map_err(Failure::Run)?;
            files.push(File::new("pareto.svg", svg));
        }
        Ok(files)
    }
}
