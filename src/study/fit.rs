//! The calibration study: the model fitted to a measured record: the chosen parameters, and
//! optionally the track spectrum's level, moved to minimise the misfit of the comparison by
//! Levenberg–Marquardt on the exact parameter derivatives of the generated code; the fitted
//! values with their standard errors and correlation, what the record leaves undetermined, the
//! misfit before and after, the iterations and the time. Its report is also the file the ride
//! at the fitted values reads (fit.json): written and read as the one type [`FitReport`].

use std::fmt;
use std::path::Path;
use std::time::Instant;

use anyhow::Context;
use railride::runtime::calibrate::{CalibrationError, Fit, FitSpec, fit as fitted};
use railride::runtime::spectra::TrackSpectrum;
use railride::runtime::{OperatingPoint, units};
use serde::{Deserialize, Serialize};

use crate::deliver::{File, Report, csv_file, csv_writer};
use crate::failure::{Failure, analysis_failure, no_response};
use crate::parts::TrackJson;
use crate::study::Measured;

/// The fit of `parameters` (indices, each within its `bounds`, SI) and, with
/// `fit_track_level`, of the track level, at `point` to `measured`.
pub fn fit(
    point: &OperatingPoint,
    measured: &Measured,
    parameters: Vec<usize>,
    bounds: Vec<(f64, f64)>,
    fit_track_level: bool,
) -> Result<FitReport, Failure> {
    let info = point.info();
    let spectra = &measured.spectra;
    let spec = FitSpec {
        parameters,
        bounds,
        fit_track_level,
        outputs: spectra.outputs.clone(),
        measured: spectra.psd.clone(),
        frequencies: spectra.frequencies.clone(),
        window: spectra.window.clone(),
        degrees_of_freedom: spectra.degrees_of_freedom,
    };
    let start = Instant::now();
    let result = fitted(point, &spec).map_err(|e| match e {
        CalibrationError::LowBand { .. } => Failure::Usage(format!("--fmin: {e}")),
        CalibrationError::NoResponse { .. } => no_response(e),
        e => analysis_failure(format!("fit of {}", info.name), e, false),
    })?;
    let seconds = start.elapsed().as_secs_f64();
    Ok(FitReport::of(point, measured, &spec, &result, seconds))
}

/// The fit.json of `fit --out` at `path`; bad input, naming `option`, where it cannot be read or
/// is not one.
pub fn read(path: &Path, option: &str) -> Result<FitReport, Failure> {
    let usage = |what: String| Failure::Usage(format!("{option} {}: {what}", path.display()));
    let text = std::fs::read_to_string(path).map_err(|e| usage(e.to_string()))?;
    serde_json::from_str(&text)
        .map_err(|e| usage(format!("not a fit.json of `railride fit --out`: {e}")))
}

/// The report of `fit`: its JSON (`--json`), its text and its file.
#[derive(Serialize, Deserialize)]
pub struct FitReport {
    pub model: String,
    pub speed_kmh: f64,
    #[serde(flatten)]
    pub track: TrackJson,
    pub measured: String,
    /// The record's channels that are outputs but do not move (every sample equal), left out.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub dead_channels: Vec<String>,
    pub fmin_hz: f64,
    pub fmax_hz: f64,
    /// Frequencies × outputs fitted.
    pub residuals: usize,
    pub parameters: Vec<ParameterJson>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub track_level: Option<LevelJson>,
    /// The identified variables, in the order of `parameters`, then the track level.
    pub correlated: Vec<String>,
    /// Their correlation, in [−1, 1], in the order of `correlated`.
    pub correlation: Vec<Vec<f64>>,
    /// Every fitted variable, parameters then track level, and the covariance of their natural
    /// logarithms over the directions the record determines, in that order; the directions it
    /// leaves undetermined (unit vectors in that order). `ride --parameters` propagates them.
    pub variables: Vec<String>,
    pub covariance: Vec<Vec<f64>>,
    pub undetermined: Vec<Vec<f64>>,
    /// The combinations of the variables that are not identified that the record determines.
    pub determined: Vec<CombinationJson>,
    pub misfit_before: f64,
    pub misfit_after: f64,
    /// The Whittle deviance the fit minimises, at the start (`None` where the start cannot be
    /// analysed) and at the fit; absent from the fit.json of an older railride.
    #[serde(default)]
    pub deviance_before: Option<f64>,
    #[serde(default)]
    pub deviance_after: Option<f64>,
    pub adequacy: AdequacyJson,
    pub iterations: usize,
    /// Trial points stepped back from: not stable, or not solvable.
    pub refused: usize,
    /// Points evaluated by the scan for a start along each parameter's bounds.
    pub scanned: usize,
    /// Whether the fit ended at a minimum: a Gauss–Newton step from there would lower the sum
    /// of squares by less than a thousandth of one residual's variance.
    pub converged: bool,
    pub seconds: f64,
}

#[derive(Serialize, Deserialize)]
pub struct CombinationJson {
    /// Π name^exponent, as text.
    pub combination: String,
    pub exponents: Vec<ExponentJson>,
    pub value: f64,
    /// The standard error of the combination relative to its value.
    pub relative_std_error: f64,
}

#[derive(Serialize, Deserialize)]
pub struct ExponentJson {
    pub name: String,
    pub exponent: f64,
}

#[derive(Serialize, Deserialize)]
pub struct AdequacyJson {
    /// The misfit a model that explains the record leaves: its Welch estimates' own scatter,
    /// from their degrees of freedom.
    pub expected_misfit: f64,
    pub degrees_of_freedom: f64,
    /// misfit_after / expected_misfit.
    pub ratio: f64,
    /// Whether the ratio is at most 1.5.
    pub adequate: bool,
}

#[derive(Serialize, Deserialize)]
pub struct ParameterJson {
    pub name: String,
    /// The SI unit of the values.
    pub unit: String,
    pub initial: f64,
    pub fitted: f64,
    /// Absent where the record does not identify the parameter (see `determined`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub std_error: Option<f64>,
    pub identified: bool,
    /// Whether it is not identified because the record determines it too loosely for a
    /// standard error (the deviance two standard errors away is not the one the error's
    /// linearisation predicts); absent from the fit.json of an older railride.
    #[serde(default)]
    pub beyond_linearisation: bool,
    pub lower: f64,
    pub upper: f64,
    /// Whether the fit ended on a bound.
    pub at_bound: bool,
}

#[derive(Serialize, Deserialize)]
pub struct LevelJson {
    /// The factor on the track spectrum's PSD.
    pub factor: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub std_error: Option<f64>,
    pub identified: bool,
}

impl FitReport {
    /// How the run at `point` differs from the one this fit was made at (model aside): the
    /// speed, the track spectrum, the components that enter and the axles' coherence, each as
    /// a phrase; empty where they agree. Fitted values carry the conditions of their record, so
    /// whoever applies them elsewhere must say so.
    pub fn differences(&self, point: &OperatingPoint) -> Vec<String> {
        let run = TrackJson::of(point.track());
        let speed = units::kmh(point.speed());
        let mut differences = Vec::new();
        if (self.speed_kmh / speed - 1.0).abs() > 1e-9 {
            // To a tenth of a km/h, unless that hides the difference.
            let (mut fit, mut run) = (format!("{:.1}", self.speed_kmh), format!("{speed:.1}"));
            if fit == run {
                (fit, run) = (self.speed_kmh.to_string(), speed.to_string());
            }
            differences.push(format!(
                "the fit was made at {fit} km/h, this run is at {run} km/h"
            ));
        }
        // As spectra, so that `default` is its power law whichever way it was written.
        let same_spectrum = match self.track.track.parse::<TrackSpectrum>() {
            Ok(spectrum) => spectrum == point.track().spectrum(),
            Err(_) => self.track.track == run.track,
        };
        if !same_spectrum {
            differences.push(format!(
                "the fit was made on track {}, this run is on {}",
                self.track.track, run.track
            ));
        }
        if self.track.components != run.components {
            differences.push(format!(
                "the fit's track components were {}, this run's are {}",
                self.track.components.join(", "),
                run.components.join(", ")
            ));
        }
        if self.track.axle_coherence != run.axle_coherence {
            differences.push(format!(
                "the fit's axle coherence was {}, this run's is {}",
                self.track.axle_coherence, run.axle_coherence
            ));
        }
        differences
    }
}

impl FitReport {
    fn of(
        point: &OperatingPoint,
        record: &Measured,
        spec: &FitSpec,
        result: &Fit,
        seconds: f64,
    ) -> FitReport {
        let spectra = &record.spectra;
        let info = point.info();
        let parameters = result
            .parameters
            .iter()
            .map(|p| ParameterJson {
                name: info.parameters[p.index].name.to_string(),
                unit: info.parameters[p.index].unit.to_string(),
                initial: p.initial,
                fitted: p.fitted,
                std_error: p.std_error,
                identified: p.std_error.is_some(),
                beyond_linearisation: p.beyond_linearisation,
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
                        name: variable(a).to_string(),
                        exponent,
                    })
                    .collect(),
                value: c.value,
                relative_std_error: c.ln_std_error,
            })
            .collect();
        FitReport {
            model: info.name.to_string(),
            speed_kmh: units::kmh_stated(point.speed()),
            track: TrackJson::of(point.track()),
            measured: record.file.clone(),
            dead_channels: record.dead.clone(),
            fmin_hz: spectra.band.0,
            fmax_hz: spectra.band.1,
            residuals: spec.outputs.len() * spec.frequencies.len(),
            parameters,
            track_level: result.track_level.map(|(factor, std_error)| LevelJson {
                factor,
                std_error,
                identified: std_error.is_some(),
            }),
            correlated: identified
                .iter()
                .map(|&a| variable(a).to_string())
                .collect(),
            variables: (0..result.correlation.len())
                .map(|a| variable(a).to_string())
                .collect(),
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
            deviance_before: Some(result.deviance_before).filter(|d| d.is_finite()),
            deviance_after: Some(result.deviance_after),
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
        if !self.dead_channels.is_empty() {
            writeln!(
                f,
                "warning: channel(s) {} do not move (every sample equal): left out, the others fitted\n",
                self.dead_channels.join(", ")
            )?;
        }
        writeln!(
            f,
            "{:<14} {:>12} {:>12} {:>14} {:>8}  {:<10} bounds",
            "parameter", "initial", "fitted", "std error", "change", "unit"
        )?;
        for p in &self.parameters {
            let sd = match p.std_error {
                Some(s) => format!("{s:.4e}"),
                None if p.beyond_linearisation => "too loose".to_string(),
                None => "not identified".to_string(),
            };
            writeln!(
                f,
                "{:<14} {:>12.4e} {:>12.4e} {:>14} {:>+7.1}%  {:<10} {:.4e}–{:.4e}{}",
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
                "{:<14} {:>12} {:>12.4} {:>14}",
                "track level",
                "1",
                level.factor,
                level
                    .std_error
                    .map_or("—".to_string(), |s| format!("{s:.4}"))
            )?;
        }
        let loose: Vec<&str> = self
            .parameters
            .iter()
            .filter(|p| p.beyond_linearisation)
            .map(|p| p.name.as_str())
            .collect();
        if !loose.is_empty() {
            writeln!(
                f,
                "too loose: the record determines {} so loosely that a standard error would not hold (the misfit two standard errors away is not what the error's linearisation predicts, or that interval leaves the bounds): a longer record, or the parameter fixed, gives one",
                loose.join(", ")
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
            "\nmisfit (rms of log10 PSD ratio) {:.4} before, {:.4} after, {:.4} expected from the record's scatter ({:.0} degrees of freedom); Whittle deviance, which the fit minimises, {} before, {} after; {} iterations, {} trial points refused (unstable or singular), {} points scanned for a start, {:.2} s",
            self.misfit_before,
            self.misfit_after,
            self.adequacy.expected_misfit,
            self.adequacy.degrees_of_freedom,
            self.deviance_before.map_or(
                "not defined (the start cannot be analysed)".to_string(),
                |d| format!("{d:.4}")
            ),
            self.deviance_after
                .map_or("—".to_string(), |d| format!("{d:.4}")),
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
            "note: standard errors from the Jacobian and the residuals at the fit, with their correlation across outputs and neighbouring frequencies (Newey–West, 4 bins), each bin's covariance estimated over ±40 bins."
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
