//! `railride fit --measured FILE --params P1,P2,…`: the model calibrated on a measured record
//! ([`crate::study::fit`]): the record, the parameters and their bounds (SI or with units, by
//! default a factor 10 either side inside each range), the track level, and `--strict`.

use std::path::Path;

use railride::runtime::{Model, ModelInfo};

use super::Command;
use super::args::{ModelArgs, OutputArgs, RunArgs};
use super::records::MeasuredArgs;
use crate::failure::Failure;
use crate::study::fit::{self, FitReport};

/// Default bounds of a fitted parameter, as factors on its starting value.
const DEFAULT_FACTOR: f64 = 10.0;

/// A parameter's bounds: NAME=LO:HI, SI or with a unit.
#[derive(Clone, Debug)]
pub struct Bound {
    name: String,
    lower: model_dsl::Quantity,
    upper: model_dsl::Quantity,
}

impl std::str::FromStr for Bound {
    type Err = String;

    fn from_str(s: &str) -> Result<Bound, String> {
        let (name, range) = s
            .split_once('=')
            .ok_or_else(|| format!("expected NAME=LO:HI, found `{s}`"))?;
        let (lo, hi) = range
            .split_once(':')
            .ok_or_else(|| format!("expected NAME=LO:HI, found `{s}`"))?;
        let quantity =
            |t: &str| model_dsl::parse_quantity(t.trim()).map_err(|e| format!("`{s}`: {e}"));
        Ok(Bound {
            name: name.trim().to_string(),
            lower: quantity(lo)?,
            upper: quantity(hi)?,
        })
    }
}

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    measured: MeasuredArgs,
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    run: RunArgs,
    /// The parameters to fit, comma-separated (see `railride models`).
    #[arg(long, value_name = "P1,P2,...", value_delimiter = ',', required = true)]
    params: Vec<String>,
    /// Bounds of a fitted parameter, NAME=LO:HI in SI or with units; repeatable [default: a
    /// factor 10 either side of the starting value, inside the parameter's range].
    #[arg(long = "bounds", value_name = "P=LO:HI")]
    bounds: Vec<Bound>,
    /// Fit the level of the track spectrum too (a factor on its PSD).
    #[arg(long)]
    fit_track_level: bool,
    /// Fail (exit 1, after the report) where the model does not explain the record: a misfit
    /// more than 1.5 times the record's own scatter.
    #[arg(long)]
    strict: bool,
    #[command(flatten)]
    output: OutputArgs,
}

impl Command for Args {
    type Report = FitReport;

    fn output(&self) -> &OutputArgs {
        &self.output
    }

    fn model(&self) -> Option<&ModelArgs> {
        Some(&self.model)
    }

    fn inputs(&self) -> Vec<&Path> {
        vec![&self.measured.measured]
    }

    fn run(&self) -> Result<FitReport, Failure> {
        let point = self.run.point(&self.model)?;
        let info = point.info();
        let mut parameters = Vec::new();
        for name in &self.params {
            let index = info.parameter_index(name.trim()).ok_or_else(|| {
                Failure::Usage(format!(
                    "--params: {} has no parameter `{}` (see `railride models --model {}`)",
                    info.name, name, info.name
                ))
            })?;
            if parameters.contains(&index) {
                return Err(Failure::Usage(format!("--params: `{name}` twice")));
            }
            parameters.push(index);
        }
        let bounds = bounds(info, point.model(), &parameters, &self.bounds)?;
        let measured = self.measured.measured(info)?;
        fit::fit(&point, &measured, parameters, bounds, self.fit_track_level)
    }

    fn check(&self, report: &FitReport) -> Option<String> {
        (self.strict && !report.adequacy.adequate).then(|| {
            format!(
                "--strict: the model does not explain the record (misfit {:.4}, {:.1} times the {:.4} its scatter leaves)",
                report.misfit_after, report.adequacy.ratio, report.adequacy.expected_misfit
            )
        })
    }
}

/// Each parameter's bounds: those given, else a factor 10 either side of its value; inside its
/// admissible range, and around its value.
fn bounds(
    info: &ModelInfo,
    model: &Model,
    parameters: &[usize],
    given: &[Bound],
) -> Result<Vec<(f64, f64)>, Failure> {
    for (a, b) in given.iter().enumerate() {
        if given[..a].iter().any(|other| other.name == b.name) {
            return Err(Failure::Usage(format!("--bounds {}: given twice", b.name)));
        }
        let known = parameters
            .iter()
            .any(|&i| info.parameters[i].name == b.name);
        if !known {
            return Err(Failure::Usage(format!(
                "--bounds {}: not one of --params",
                b.name
            )));
        }
    }
    parameters
        .iter()
        .map(|&i| {
            let p = info.parameters[i];
            let value = model.values()[i];
            let (lo, hi) = match given.iter().find(|b| b.name == p.name) {
                Some(b) => {
                    for q in [&b.lower, &b.upper] {
                        if let Some(written) = q.dimension
                            && written != p.dimension
                        {
                            return Err(Failure::Usage(format!(
                                "--bounds {}: a {} is not a {} ({})",
                                p.name,
                                written.describe(),
                                p.dimension.describe(),
                                p.unit
                            )));
                        }
                    }
                    (b.lower.value, b.upper.value)
                }
                // Inside the parameter's range, a hair inside an open end.
                None => {
                    let r = p.range;
                    let inside = |v: f64, end: f64, closed: bool, up: bool| {
                        if (up && v <= end) || (!up && v >= end) {
                            v
                        } else if closed {
                            end
                        } else {
                            end + if up { -1e-9 } else { 1e-9 } * end.abs().max(value)
                        }
                    };
                    (
                        inside(value / DEFAULT_FACTOR, r.lower, r.lower_closed, false),
                        inside(value * DEFAULT_FACTOR, r.upper, r.upper_closed, true),
                    )
                }
            };
            if !(lo > 0.0 && lo <= value && value <= hi && hi.is_finite()) {
                return Err(Failure::Usage(format!(
                    "--bounds {}: {lo}:{hi} must be positive and hold the starting value {value} {}",
                    p.name, p.unit
                )));
            }
            if !(p.range.contains(lo) && p.range.contains(hi)) {
                return Err(Failure::Usage(format!(
                    "--bounds {}: {lo}:{hi} leaves the parameter's range {}",
                    p.name, p.range
                )));
            }
            Ok((lo, hi))
        })
        .collect()
}
