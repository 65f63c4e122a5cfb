//! `railride fit --measured FILE --params P1,P2,…`: the model calibrated on a measured record:
//! the chosen parameters, and with `--fit-track-level` the track spectrum's level, moved to
//! minimise the misfit of `compare` by Levenberg–Marquardt on the exact parameter derivatives of
//! the generated code; the fitted values with their standard errors and correlation, the misfit
//! before and after, the iterations and the time.

use std::fmt;
use std::time::Instant;

use anyhow::Context;
use railride::runtime::calibrate::{CalibrationError, Fit, FitSpec, fit};
use railride::runtime::{Model, ModelInfo, OperatingPoint};
use serde::Serialize;

use super::{
    Command, Failure, KMH, MeasuredArgs, MeasuredSpectra, ModelArgs, Options, OutputArgs, RunArgs,
    analysis_failure, no_response,
};
use crate::report::{File, Report, TrackJson, csv_file, csv_writer};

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

    fn options(&self) -> Options<'_> {
        Options::model(&self.output, &self.model)
    }

    fn inputs(&self) -> Vec<&std::path::Path> {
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
        let spectra = self.measured.spectra(info)?;
        let spec = FitSpec {
            parameters,
            bounds,
            fit_track_level: self.fit_track_level,
            outputs: spectra.matched.iter().map(|&(_, o)| o).collect(),
            measured: spectra.psd.clone(),
            frequencies: spectra.frequencies.clone(),
            window: spectra.window.clone(),
            degrees_of_freedom: spectra.degrees_of_freedom,
        };
        let start = Instant::now();
        let result = fit(&point, &spec).map_err(|e| match e {
            CalibrationError::LowBand { .. } => Failure::Usage(format!("--fmin: {e}")),
            CalibrationError::NoResponse { .. } => no_response(e),
            e => analysis_failure(format!("fit of {}", info.name), e, false),
        })?;
        let seconds = start.elapsed().as_secs_f64();
        Ok(FitReport::of(
            &point, self, &spectra, &spec, &result, seconds,
        ))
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

/// The report of `fit`: its JSON (`--json`), its text and its file.
#[derive(Serialize)]
pub struct FitReport {
    model: &'static str,
    speed_kmh: f64,
    #[serde(flatten)]
    track: TrackJson,
    measured: String,
    fmin_hz: f64,
    fmax_hz: f64,
    /// Frequencies × outputs fitted.
    residuals: usize,
    parameters: Vec<ParameterJson>,
    #[serde(skip_serializing_if = "Option::is_none")]
    track_level: Option<LevelJson>,
    /// The identified variables, in the order of `parameters`, then the track level.
    correlated: Vec<&'static str>,
    /// Their correlation, in [−1, 1], in the order of `correlated`.
    correlation: Vec<Vec<f64>>,
    /// Every fitted variable, parameters then track level, and the covariance of their natural
    /// logarithms over the directions the record determines, in that order; the directions it
    /// leaves undetermined (unit vectors in that order). `ride --parameters` propagates them.
    variables: Vec<&'static str>,
    covariance: Vec<Vec<f64>>,
    undetermined: Vec<Vec<f64>>,
    /// The combinations of the variables that are not identified that the record determines.
    determined: Vec<CombinationJson>,
    misfit_before: f64,
    misfit_after: f64,
    adequacy: AdequacyJson,
    iterations: usize,
    /// Trial points stepped back from: not stable, or not solvable.
    refused: usize,
    /// Points evaluated by the scan for a start along each parameter's bounds.
    scanned: usize,
    /// Whether the fit ended at a minimum: a Gauss–Newton step from there would lower the sum
    /// of squares by less than a thousandth of one residual's variance.
    converged: bool,
    seconds: f64,
}

#[derive(Serialize)]
struct CombinationJson {
    /// Π name^exponent, as text.
    combination: String,
    exponents: Vec<ExponentJson>,
    value: f64,
    /// The standard error of the combination relative to its value.
    relative_std_error: f64,
}

#[derive(Serialize)]
struct ExponentJson {
    name: &'static str,
    exponent: f64,
}

#[derive(Serialize)]
struct AdequacyJson {
    /// The misfit a model that explains the record leaves: its Welch estimates' own scatter,
    /// from their degrees of freedom.
    expected_misfit: f64,
    degrees_of_freedom: f64,
    /// misfit_after / expected_misfit.
    ratio: f64,
    /// Whether the ratio is at most 1.5.
    adequate: bool,
}

#[derive(Serialize)]
struct ParameterJson {
    name: &'static str,
    /// The SI unit of the values.
    unit: &'static str,
    initial: f64,
    fitted: f64,
    /// Absent where the record does not identify the parameter (see `determined`).
    #[serde(skip_serializing_if = "Option::is_none")]
    std_error: Option<f64>,
    identified: bool,
    lower: f64,
    upper: f64,
    /// Whether the fit ended on a bound.
    at_bound: bool,
}

#[derive(Serialize)]
struct LevelJson {
    /// The factor on the track spectrum's PSD.
    factor: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    std_error: Option<f64>,
    identified: bool,
}

impl FitReport {
    fn of(
        point: &OperatingPoint,
        args: &Args,
        spectra: &MeasuredSpectra,
        spec: &FitSpec,
        result: &Fit,
        seconds: f64,
    ) -> FitReport {
        let info = point.info();
        let parameters = result
            .parameters
            .iter()
            .map(|p| ParameterJson {
                name: info.parameters[p.index].name,
                unit: info.parameters[p.index].unit,
                initial: p.initial,
                fitted: p.fitted,
                std_error: p.std_error,
                identified: p.std_error.is_some(),
                lower: p.lower,
                upper: p.upper,
                at_bound: (p.fitted / p.lower - 1.0).abs() < 1e-9
                    || (p.fitted / p.upper - 1.0).abs() < 1e-9,
            })
            .collect();
        let variable = |a: usize| match result.parameters.get(a) {
            Some(p) => info.parameters[p.index].name,
            None => "track_level",
        };
        let identified: Vec<usize> = (0..result.correlation.len())
            .filter(|&a| result.correlation[a][a].is_some())
            .collect();
        let determined = result
            .determined
            .iter()
            .map(|c| CombinationJson {
                combination: c
                    .exponents
                    .iter()
                    .map(|&(a, w)| format!("{}^{w:.3}", variable(a)))
                    .collect::<Vec<_>>()
                    .join("·"),
                exponents: c
                    .exponents
                    .iter()
                    .map(|&(a, exponent)| ExponentJson {
                        name: variable(a),
                        exponent,
                    })
                    .collect(),
                value: c.value,
                relative_std_error: c.ln_std_error,
            })
            .collect();
        FitReport {
            model: info.name,
            speed_kmh: point.speed() * KMH,
            track: TrackJson::of(point.track()),
            measured: args.measured.measured.display().to_string(),
            fmin_hz: spectra.band.0,
            fmax_hz: spectra.band.1,
            residuals: spec.outputs.len() * spec.frequencies.len(),
            parameters,
            track_level: result.track_level.map(|(factor, std_error)| LevelJson {
                factor,
                std_error,
                identified: std_error.is_some(),
            }),
            correlated: identified.iter().map(|&a| variable(a)).collect(),
            variables: (0..result.correlation.len()).map(variable).collect(),
            covariance: (0..result.correlation.len())
                .map(|a| {
                    (0..result.correlation.len())
                        .map(|b| result.covariance[(a, b)])
                        .collect()
                })
                .collect(),
            undetermined: result.undetermined.clone(),
            correlation: identified
                .iter()
                .map(|&a| {
                    identified
                        .iter()
                        .map(|&b| result.correlation[a][b].unwrap_or(0.0))
                        .collect()
                })
                .collect(),
            determined,
            misfit_before: result.misfit_before,
            misfit_after: result.misfit_after,
            adequacy: AdequacyJson {
                expected_misfit: result.expected_misfit,
                degrees_of_freedom: spec.degrees_of_freedom,
                ratio: result.misfit_after / result.expected_misfit,
                adequate: !result.inadequate(),
            },
            iterations: result.iterations,
            refused: result.refused,
            scanned: result.scanned,
            converged: result.converged,
            seconds,
        }
    }
}

impl fmt::Display for FitReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{} fitted to {} at {:.1} km/h on {}, {}–{} Hz ({} residuals)\n",
            self.model,
            self.measured,
            self.speed_kmh,
            self.track.short(),
            self.fmin_hz,
            self.fmax_hz,
            self.residuals
        )?;
        writeln!(
            f,
            "{:<14} {:>12} {:>12} {:>12} {:>8}  {:<10} bounds",
            "parameter", "initial", "fitted", "std error", "change", "unit"
        )?;
        for p in &self.parameters {
            let sd = p
                .std_error
                .map_or("not identified".to_string(), |s| format!("{s:.4e}"));
            writeln!(
                f,
                "{:<14} {:>12.4e} {:>12.4e} {:>12} {:>+7.1}%  {:<10} {:.4e}–{:.4e}{}",
                p.name,
                p.initial,
                p.fitted,
                sd,
                100.0 * (p.fitted / p.initial - 1.0),
                p.unit,
                p.lower,
                p.upper,
                if p.at_bound { " (at a bound)" } else { "" }
            )?;
        }
        if let Some(level) = &self.track_level {
            writeln!(
                f,
                "{:<14} {:>12} {:>12.4} {:>12}",
                "track level",
                "1",
                level.factor,
                level
                    .std_error
                    .map_or("—".to_string(), |s| format!("{s:.4}"))
            )?;
        }
        for c in &self.determined {
            writeln!(
                f,
                "the record determines only {} = {:.4e} (± {:.1} %) of the parameters not identified",
                c.combination,
                c.value,
                100.0 * c.relative_std_error
            )?;
        }
        if self.correlation.len() > 1 {
            writeln!(
                f,
                "\ncorrelation of the identified variables ({}):",
                self.correlated.join(", ")
            )?;
            for row in &self.correlation {
                let cells: Vec<String> = row.iter().map(|v| format!("{v:+.3}")).collect();
                writeln!(f, "  {}", cells.join("  "))?;
            }
        }
        writeln!(
            f,
            "\nmisfit (rms of log10 PSD ratio) {:.4} before, {:.4} after, {:.4} expected from the record's scatter ({:.0} degrees of freedom); {} iterations, {} trial points refused (unstable or singular), {} points scanned for a start, {:.2} s",
            self.misfit_before,
            self.misfit_after,
            self.adequacy.expected_misfit,
            self.adequacy.degrees_of_freedom,
            self.iterations,
            self.refused,
            self.scanned,
            self.seconds
        )?;
        if !self.adequacy.adequate {
            writeln!(
                f,
                "warning: the model does not explain the record: the misfit is {:.1} times what the record's scatter leaves, so the fitted values and their errors describe the nearest model, not the vehicle measured.",
                self.adequacy.ratio
            )?;
        }
        if !self.converged {
            writeln!(
                f,
                "warning: the fit did not end at a minimum: a Gauss–Newton step from there would still lower the misfit."
            )?;
        }
        writeln!(
            f,
            "note: standard errors from the Jacobian and the residuals at the fit, with their correlation across outputs and neighbouring frequencies (Newey–West, 4 bins)."
        )
    }
}

impl Report for FitReport {
    /// fit.csv: each fitted variable's start, value, standard error and bounds; fit.json: this
    /// report as `--json` gives it, which `ride --parameters` reads.
    fn files(&self) -> Result<Vec<File>, Failure> {
        let mut w = csv_writer();
        w.write_record([
            "parameter",
            "unit",
            "initial",
            "fitted",
            "std_error",
            "lower",
            "upper",
            "at_bound",
        ])
        .context("fit.csv")?;
        let cell = |v: Option<f64>| v.map_or(String::new(), |v| v.to_string());
        for p in &self.parameters {
            w.write_record([
                p.name.to_string(),
                p.unit.to_string(),
                p.initial.to_string(),
                p.fitted.to_string(),
                cell(p.std_error),
                p.lower.to_string(),
                p.upper.to_string(),
                p.at_bound.to_string(),
            ])
            .context("fit.csv")?;
        }
        if let Some(level) = &self.track_level {
            w.write_record([
                "track_level".to_string(),
                String::new(),
                "1".to_string(),
                level.factor.to_string(),
                cell(level.std_error),
                String::new(),
                String::new(),
                "false".to_string(),
            ])
            .context("fit.csv")?;
        }
        let json = serde_json::to_string_pretty(self).context("fit.json")?;
        Ok(vec![
            csv_file("fit.csv", w)?,
            File {
                name: "fit.json".into(),
                contents: format!("{json}\n").into_bytes(),
            },
        ])
    }
}
