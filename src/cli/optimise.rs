//! `railride optimise`: the suspension with the best ride within bounds, under a minimum
//! critical speed and a minimum damping ratio ([`crate::study::optimise`]): the parameters and
//! their bounds, the objective, the limits, the starts, the Pareto front and the gradients.

use model_dsl::Quantity;
use railride::runtime::Dimension;
use railride::runtime::ModelInfo;
use railride::runtime::OperatingPoint;
use railride::runtime::modes::{Stability, least_damped, not_stable};
use railride::runtime::objective::Objective;
use railride::runtime::optimise::{CriticalSpeedLimit, Gradients, Problem};

use super::Command;
use super::args::{GridArgs, ModelArgs, OutputArgs, RunArgs, speed};
use crate::failure::Failure;
use crate::parts::{exact, short};
use crate::progress::{Progress, duration_words};
use crate::study::critical_speed::limit_scan;
use crate::study::optimise::{self, OptimiseReport, Pareto, default_bounds};
use crate::study::ride;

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
    #[arg(long, value_name = "SPEC", help = OBJECTIVE_HELP, allow_hyphen_values = true)]
    objective: String,
    /// The lowest critical speed allowed: a number in km/h, or with its unit. The critical
    /// speed is the lowest speed of --critical-range at which a mode grows.
    #[arg(long, value_name = "SPEED", value_parser = speed, allow_hyphen_values = true)]
    min_critical_speed: Option<f64>,
    /// The speeds searched for the critical speed, LO:HI in km/h, scanned every 10 km/h and
    /// refined to rounding [default: 10 km/h to 1.5 times --min-critical-speed].
    #[arg(
        long,
        value_name = "LO:HI",
        requires = "min_critical_speed",
        allow_hyphen_values = true
    )]
    critical_range: Option<String>,
    /// The smallest damping ratio allowed for any mode at the service speed (rigid-body modes
    /// aside), e.g. 0.05.
    #[arg(long, value_name = "ZETA", allow_hyphen_values = true)]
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
    #[arg(
        long,
        value_name = "SPEC",
        requires = "pareto",
        allow_hyphen_values = true
    )]
    against: Option<String>,
    /// The most evaluations in one optimisation (one start, one point of a front), the descent
    /// of a start that misses a limit to the limits included; each computes the objective or
    /// the limits' shortfalls with their exact gradients.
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
    /// The indices of `--params`; a parameter given twice is refused.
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
            if indices.contains(&index) {
                return Err(Failure::Usage(format!(
                    "--params: `{name}` is given twice; give each parameter once"
                )));
            }
            indices.push(index);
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
            .map(|&i| match given.iter().find(|(g, _)| *g == i) {
                Some((_, b)) => Ok(*b),
                None => default_bounds(point, i),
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
            None => None,
            Some(text) => {
                let usage = |why: String| Failure::Usage(format!("--critical-range {text}: {why}"));
                let (lo, hi) = text
                    .split_once(':')
                    .ok_or_else(|| usage("expected LO:HI in km/h".into()))?;
                let lo = speed(lo).map_err(usage)?;
                let hi = speed(hi).map_err(usage)?;
                if !(lo < minimum && minimum < hi) {
                    return Err(usage(format!(
                        "the range must contain the limit {} km/h",
                        short(railride::runtime::units::kmh(minimum))
                    )));
                }
                Some((lo, hi))
            }
        };
        Ok(Some(CriticalSpeedLimit {
            minimum,
            scan: limit_scan(minimum, range)?,
        }))
    }
}

impl Command for Args {
    type Report = OptimiseReport;

    fn output(&self) -> &OutputArgs {
        &self.output
    }

    fn model(&self) -> Option<&ModelArgs> {
        Some(&self.model)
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
        // What no optimisation can do is refused before one starts: a start whose vehicle is
        // not stable at the service speed has no ride to improve (its figures do not exist).
        let modes = point
            .system()
            .modes()
            .map_err(|e| Failure::Run(anyhow::anyhow!("the start's modes: {e}")))?;
        if let Some(mode) = least_damped(&modes).filter(|m| m.stability != Stability::Stable) {
            return Err(Failure::Run(anyhow::anyhow!(
                "the start: {}; start from a stable design (--set the parameters that make it unstable, or a lower --speed), since the ride figures do not exist where the vehicle is not stable",
                not_stable(point.speed(), mode, &mode.name(info))
            )));
        }
        objective
            .check(&point, &frequencies)
            .map_err(|e| Failure::Usage(format!("--objective: {e}")))?;
        if let Some(against) = &against {
            against
                .check(&point, &frequencies)
                .map_err(|e| Failure::Usage(format!("--against: {e}")))?;
        }
        let problem = Problem {
            start: point.clone(),
            objective,
            frequencies,
            parameters,
            bounds,
            critical_speed: self.critical_speed(info)?,
            min_damping: self.min_damping,
            gradients: self.gradients,
            max_evaluations: self.max_evaluations as usize,
        };
        let pareto = match (against, self.pareto) {
            (Some(against), Some(count)) => Some(Pareto {
                against,
                spec: self.against.clone().unwrap_or_default(),
                count: count as usize,
            }),
            _ => None,
        };
        let runs = self.starts.max(1) as usize * pareto.as_ref().map_or(1, |p| 1 + p.count);
        let (evaluations, scan) = (problem.max_evaluations, problem.critical_speed.is_some());
        let progress = Progress::new("optimise").advising(move |total| {
            format!(
                "at its pace so far this run may take up to {} ({runs} optimisation(s) of at most {evaluations} evaluations{}); --max-evaluations bounds it{}",
                duration_words(total),
                if scan {
                    ", each with a scan for the critical speed"
                } else {
                    ""
                },
                if scan {
                    ", and a narrower --critical-range shortens each scan"
                } else {
                    ""
                }
            )
        });
        let report = optimise::optimise(
            &problem,
            &self.objective,
            self.starts as usize,
            self.seed,
            pareto.as_ref(),
            &|f| progress.update(f),
        );
        drop(progress);
        report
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
