//! The optimisation study: the suspension that gives the best ride within bounds, with a
//! minimum critical speed and a minimum damping ratio as constraints, by SLSQP on the exact
//! gradients of the objective and the constraints ([`railride::runtime::optimise`]): the
//! optimum, each parameter's change and active bound, each constraint with its Lagrange
//! multiplier (what one unit more of the limit costs in objective), the ride's figures at the
//! optimum and, optionally, the trade-off against a second objective.

use std::fmt;

use anyhow::Context;
use railride::runtime::objective::Objective;
use railride::runtime::optimise::{
    self, ACTIVE, ConstraintKind, ConstraintValue, Gradients, HistoryPoint, Iterate,
    OBJECTIVE_TOLERANCE, Outcome, PARAMETER_TOLERANCE, ParetoPoint, Problem,
};
use railride::runtime::response::IfUnstable;
use railride::runtime::{OperatingPoint, units};
use serde::Serialize;

use crate::charts::{self, Series, Style};
use crate::deliver::{File, Report, csv_file, csv_writer};
use crate::failure::Failure;
use crate::parts::{TrackJson, exact, short};
use crate::study::ride::{self, RideReport};

/// The default bounds: this fraction of the start either side.
pub const DEFAULT_SPAN: f64 = 0.2;

/// A trade-off to trace: `count` points between the optimum of the problem's objective and that
/// of `against` (written `spec`), by the ε-constraint method.
pub struct Pareto {
    pub against: Objective,
    pub spec: String,
    pub count: usize,
}

/// Each of `parameters` within ±[`DEFAULT_SPAN`] of its value at `point`, inside its range.
pub fn default_bounds(point: &OperatingPoint, parameter: usize) -> Result<(f64, f64), Failure> {
    let p = &point.info().parameters[parameter];
    let start = point.model().values()[parameter];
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
}

/// The optimisation of `problem` (its objective written `spec`) from `starts` starts (the
/// model's values and a Latin hypercube of `seed`), and with `pareto` the trade-off; `progress`
/// hears the fraction done.
pub fn optimise(
    problem: &Problem,
    spec: &str,
    starts: usize,
    seed: u64,
    pareto: Option<&Pareto>,
    progress: &dyn Fn(f64),
) -> Result<OptimiseReport, Failure> {
    let point = &problem.start;
    let info = point.info();
    let fail = |e: optimise::OptimiseError| {
        Failure::Run(anyhow::anyhow!("optimisation of {}: {e}", info.name))
    };
    let share = if pareto.is_some() { 0.5 } else { 1.0 };
    let optimisation =
        optimise::optimise(problem, starts, seed, &|f| progress(share * f)).map_err(fail)?;
    let best = optimisation.best();
    let at = |values: &[f64]| -> Result<OperatingPoint, Failure> {
        let mut model = point.model().clone();
        for (&p, &v) in problem.parameters.iter().zip(values) {
            model
                .set_index(p, v)
                .map_err(|e| Failure::Run(anyhow::anyhow!("{e}")))?;
        }
        point
            .with_model(model)
            .map_err(|e| Failure::Run(anyhow::anyhow!("the model {}: {e}", info.name)))
    };
    let frequencies = &problem.frequencies;
    let figures = ride::ride(&at(&best.point().values)?, frequencies, IfUnstable::Fail);
    let start_figures = ride::ride(
        &at(&optimisation.start.values)?,
        frequencies,
        IfUnstable::Fail,
    )
    .ok();
    let front = match (pareto, best) {
        (Some(p), Outcome::Optimum { point: optimum, .. }) => Some((
            p.spec.clone(),
            optimise::pareto(problem, &p.against, &optimum.values, p.count, &|f| {
                progress(0.5 + 0.5 * f)
            })
            .map_err(fail)?,
        )),
        _ => None,
    };
    let feasible = matches!(best, Outcome::Optimum { .. });
    let figures = match (figures, feasible) {
        (Ok(f), _) => Some(f),
        (Err(e), true) => return Err(e),
        // The least infeasible point may not settle at the service speed: no figures.
        (Err(_), false) => None,
    };
    Ok(OptimiseReport::of(
        spec,
        problem,
        &optimisation,
        figures,
        start_figures,
        front,
    ))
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
    /// The objective does not depend on the parameter: its derivative at the start moves it by
    /// less than 1e-9 of itself over the bounds' width, so only the limits move the parameter.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    objective_independent: bool,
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
    /// For the critical speed at its limit: how many modes cross there (two at the kink where
    /// the two lowest crossings meet the limit together).
    #[serde(skip_serializing_if = "Option::is_none")]
    modes_at_limit: Option<usize>,
    /// The point misses the limit (a least infeasible point).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    broken: bool,
    /// ∂(optimal objective)/∂(limit): the objective one unit more of the limit costs (per km/h
    /// for the critical speed; where two modes cross at it, the sum of both crossings'); 0 when
    /// inactive, absent when undetermined.
    #[serde(skip_serializing_if = "Option::is_none")]
    multiplier: Option<f64>,
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    multiplier_undetermined: bool,
}

impl ConstraintJson {
    fn of(c: &ConstraintValue) -> ConstraintJson {
        let (name, unit, scale) = match c.kind {
            ConstraintKind::CriticalSpeed => ("critical_speed", "km/h", units::kmh(1.0)),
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
            modes_at_limit: (c.kind == ConstraintKind::CriticalSpeed
                && c.active
                && c.shortfall <= 0.0)
                .then_some(c.at_limit),
            broken: c.shortfall > 0.0,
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
    pub model: &'static str,
    speed_kmh: f64,
    #[serde(flatten)]
    track: TrackJson,
    objective: ObjectiveJson,
    parameters: Vec<ParameterJson>,
    constraints: Vec<ConstraintJson>,
    /// Whether the optimum meets every limit; false for the least infeasible point.
    pub feasible: bool,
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
    history: Vec<HistoryPoint>,
}

impl OptimiseReport {
    fn of(
        spec: &str,
        problem: &Problem,
        optimisation: &optimise::Optimisation,
        figures: Option<RideReport>,
        start_figures: Option<RideReport>,
        pareto: Option<(String, Vec<ParetoPoint>)>,
    ) -> OptimiseReport {
        let point = &problem.start;
        let info = point.info();
        let best = optimisation.best();
        let optimum: &Iterate = best.point();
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
                    objective_independent: match (start.objective, start.gradient.get(j)) {
                        (Some(o), Some(g)) => (g * (upper - lower)).abs() <= 1e-9 * o.abs(),
                        _ => false,
                    },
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
            speed_kmh: units::kmh_stated(point.speed()),
            track: TrackJson::of(point.track()),
            objective: ObjectiveJson {
                spec: spec.to_string(),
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
            pareto: pareto.map(|(against, points)| ParetoJson {
                against,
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
    pub fn shortfall_words(&self) -> String {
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
        let independent: Vec<&str> = self
            .parameters
            .iter()
            .filter(|p| p.objective_independent)
            .map(|p| p.name)
            .collect();
        if !independent.is_empty() {
            writeln!(
                f,
                "note: the objective does not depend on {} (its derivative at the start is zero to rounding): only the limits move {}",
                independent.join(", "),
                if independent.len() == 1 { "it" } else { "them" }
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
                let crossing = match c.modes_at_limit {
                    Some(modes) if modes > 1 => format!(" ({modes} modes cross at the limit)"),
                    _ => String::new(),
                };
                let price = match (c.active, c.multiplier) {
                    _ if c.broken => "BROKEN".to_string(),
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
                    "  {what:<20} {value} {relation} {}{unit}: {price}{crossing}",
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
