//! The ride study: how does this vehicle ride at this speed on this track? Acceleration spectra
//! of the outputs, their values at the model's report frequencies (the paper's Table 2 for
//! rajdhani37), PSD peaks, one-third-octave band rms against the ISO 2631 8-hour reduced
//! comfort boundary, ride indices, comfort along the car and, at fitted values, each figure's
//! standard error (the prediction bands).

use std::collections::BTreeMap;
use std::fmt;

use railride::runtime::comfort::{self, SperlingGrade};
use railride::runtime::modes::Stability;
use railride::runtime::prediction::{self, Covariance, Variable};
use railride::runtime::response::IfUnstable;
use railride::runtime::ride::{self, RideAnalysis};
use railride::runtime::{Direction, ModelInfo, OperatingPoint, units};
use serde::Serialize;

use crate::along_car::{self, Station};
use crate::deliver::{File, Report};
use crate::failure::{Failure, analysis_failure, coarse_grid};
use crate::parts::{
    BandJson, Keyed, ModeJson, Spectrum, TrackJson, direction_word, do_not_respond, short,
    spectrum_files, write_bands,
};
use crate::study::fit::FitReport;

/// The analysis band of the ride unless the caller says otherwise, Hz.
pub const BAND: (f64, f64) = (0.5, 100.0);

/// The ride of `point` over `frequencies` (Hz).
pub fn ride(
    point: &OperatingPoint,
    frequencies: &[f64],
    if_unstable: IfUnstable,
) -> Result<RideReport, Failure> {
    let analysis = ride::analyse(point, frequencies, if_unstable).map_err(|e| match &e {
        ride::RideError::Grid(grid) => coarse_grid("", grid),
        _ => {
            let not_stable = e.is_not_stable();
            let what = format!("ride analysis of {}", point.info().name);
            analysis_failure(what, e, not_stable)
        }
    })?;
    Ok(RideReport::of(point, analysis))
}

/// The ride at the values `fit` found (the fit.json `file`), each rms and Wz with its standard
/// error propagated from the fit's covariance through the exact derivatives.
///
/// The fit's record fixed its speed and track; a run at another speed, on another track or with
/// other components is refused, or with `force` made and named in the report. A fitted track
/// level is the factor on the track's PSD that the ride runs at.
pub fn ride_at_fit(
    point: &OperatingPoint,
    frequencies: &[f64],
    if_unstable: IfUnstable,
    fit: &FitReport,
    file: &str,
    force: bool,
) -> Result<RideReport, Failure> {
    let info = point.info();
    let usage = |what: String| Failure::Usage(format!("--parameters {file}: {what}"));
    if fit.model != info.name {
        return Err(usage(format!(
            "a fit of {}, not of {} (give --model {})",
            fit.model, info.name, fit.model
        )));
    }
    let differences = fit.differences(point);
    if !differences.is_empty() && !force {
        return Err(usage(format!(
            "{}; ride where the fit was made (--speed, --track, --components, --axle-coherence), or give --force to apply its values here anyway",
            differences.join("; ")
        )));
    }
    let index = |name: &str| {
        info.parameter_index(name)
            .ok_or_else(|| usage(format!("{} has no parameter {name}", info.name)))
    };
    let mut model = point.model().clone();
    for p in &fit.parameters {
        model
            .set_index(index(&p.name)?, p.fitted)
            .map_err(|e| usage(e.to_string()))?;
    }
    let variables = fit
        .variables
        .iter()
        .map(|name| match name.as_str() {
            "track_level" => Ok(Variable::TrackLevel),
            name => index(name).map(Variable::Parameter),
        })
        .collect::<Result<Vec<_>, Failure>>()?;
    let k = variables.len();
    if fit.covariance.len() != k || fit.covariance.iter().any(|row| row.len() != k) {
        return Err(usage(format!(
            "its covariance is not {k} × {k}, one row and column per variable"
        )));
    }
    if fit.undetermined.iter().any(|u| u.len() != k) {
        return Err(usage(format!(
            "an undetermined direction is not of {k} variables"
        )));
    }
    let covariance = Covariance {
        variables,
        covariance: fit.covariance.clone(),
        undetermined: fit.undetermined.clone(),
    };
    let mut track = *point.track();
    if let Some(level) = &fit.track_level {
        track = track
            .with_level(level.factor)
            .map_err(|e| usage(format!("its track level: {e}")))?;
    }
    let point = OperatingPoint::new(model, track)
        .map_err(|e| analysis_failure(file.to_string(), e, false))?;
    let mut report = ride(&point, frequencies, if_unstable)?;
    let spread = prediction::propagate(&point, frequencies, if_unstable, &covariance)
        .map_err(|e| analysis_failure("the prediction bands".to_string(), e, false))?;
    for ((_, o), s) in report.outputs.0.iter_mut().zip(spread) {
        o.rms_std_error = s.rms.map(|e| e * o.rms);
        o.sperling_wz_std_error = s.sperling_wz.map(|e| e * o.sperling_wz);
        o.undetermined = s.rms.is_none() || s.sperling_wz.is_none();
    }
    report.parameters_from = Some(file.to_string());
    report.fit_differences = differences;
    Ok(report)
}

/// The report of `ride`: its JSON (`--json`), its text and its files.
#[derive(Serialize)]
pub struct RideReport {
    pub model: &'static str,
    pub speed_kmh: f64,
    #[serde(flatten)]
    pub track: TrackJson,
    pub frequencies_hz: Vec<f64>,
    pub outputs: Keyed<OutputJson>,
    /// The acceleration PSD at each report of the model.
    pub reports: Vec<ReportJson>,
    /// The first vertical and the first lateral report, under the key of the first release.
    pub table2: Table2,
    pub en12299_n_mv_estimate: BTreeMap<&'static str, f64>,
    /// The outputs that the track components that enter do not reach (every figure 0).
    pub no_response: Vec<&'static str>,
    /// The figures at each place along the car, front first (models whose outputs have
    /// positions).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub along_car: Vec<Station>,
    /// Whether every subsystem was solved by modal superposition.
    pub modal: bool,
    /// Whether the vehicle is stable at this speed (only with --allow-unstable can it be false).
    pub stable: bool,
    /// "stable", "marginal" or "unstable".
    pub stability: &'static str,
    /// The mode that decides the stability: the least stable, and among those the least damped.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub least_damped: Option<ModeJson>,
    /// With --parameters: the fit.json whose values and covariance were used.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub parameters_from: Option<String>,
    /// With --parameters and --force: how this run differs from the one the fit was made at.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub fit_differences: Vec<String>,
}

#[derive(Serialize)]
pub struct OutputJson {
    #[serde(serialize_with = "direction_word")]
    pub direction: Direction,
    /// (m/s²)²/Hz at `frequencies_hz`.
    pub psd: Vec<f64>,
    /// m/s².
    pub rms: f64,
    /// With --parameters: the standard errors of rms and Wz from the fit's covariance.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rms_std_error: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sperling_wz_std_error: Option<f64>,
    /// With --parameters: a figure changes along a direction the fit left undetermined, so it
    /// has no standard error from it.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub undetermined: bool,
    pub bands: Vec<BandJson>,
    pub uncomfortable_hz: Vec<[f64; 2]>,
    pub peaks_hz: Vec<f64>,
    /// The local maxima of the PSD, highest first (at most five).
    pub peaks: Vec<PeakJson>,
    pub sperling_wz: f64,
    pub iso2631_weighted_rms: f64,
    pub weighting: &'static str,
}

#[derive(Serialize)]
pub struct PeakJson {
    pub frequency_hz: f64,
    /// (m/s²)²/Hz.
    pub psd: f64,
}

#[derive(Clone, Serialize)]
pub struct ReportJson {
    pub output: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub direction: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub description: Option<&'static str>,
    pub frequencies_hz: Vec<f64>,
    pub psd: Vec<f64>,
}

#[derive(Serialize)]
pub struct Table2 {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub vertical: Option<ReportJson>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lateral: Option<ReportJson>,
}

impl RideReport {
    /// Each output's name, rms (m/s²), Sperling's Wz and ISO 2631-1 a_w (m/s²).
    pub fn indices(&self) -> Vec<(&str, f64, f64, f64)> {
        self.outputs
            .iter()
            .map(|(name, o)| (name, o.rms, o.sperling_wz, o.iso2631_weighted_rms))
            .collect()
    }

    fn of(point: &OperatingPoint, a: RideAnalysis) -> RideReport {
        let info: &ModelInfo = point.info();
        let reports: Vec<ReportJson> = a
            .reports
            .into_iter()
            .map(|r| ReportJson {
                output: info.outputs[r.output].name,
                direction: Some(info.outputs[r.output].direction.word()),
                description: Some(r.description),
                frequencies_hz: r.frequencies,
                psd: r.psd,
            })
            .collect();
        let first = |direction: Direction| {
            reports
                .iter()
                .find(|r| r.direction == Some(direction.word()))
                .map(|r| ReportJson {
                    direction: None,
                    description: None,
                    ..r.clone()
                })
        };
        let table2 = Table2 {
            vertical: first(Direction::Vertical),
            lateral: first(Direction::Lateral),
        };
        let silent = point.silent_outputs();
        let along_car = along_car::stations(
            info,
            &point.model().places(),
            |o| {
                let name = info.outputs[o].name;
                let figures = a
                    .outputs
                    .iter()
                    .find(|x| x.name == name && !silent.contains(&o))?;
                Some((figures.sperling_wz, figures.weighted_rms))
            },
            |place| {
                a.places
                    .iter()
                    .find(|p| p.place == place)
                    .map(|p| p.n_mv_estimate)
            },
        );
        let outputs = a
            .outputs
            .into_iter()
            .map(|o| {
                let value = OutputJson {
                    direction: o.direction,
                    rms: o.rms,
                    rms_std_error: None,
                    sperling_wz_std_error: None,
                    undetermined: false,
                    bands: BandJson::all(&o.bands),
                    uncomfortable_hz: o.uncomfortable.iter().map(|&(lo, hi)| [lo, hi]).collect(),
                    peaks_hz: o.peaks.iter().map(|p| p.frequency).collect(),
                    peaks: o
                        .peaks
                        .iter()
                        .map(|p| PeakJson {
                            frequency_hz: p.frequency,
                            psd: p.value,
                        })
                        .collect(),
                    sperling_wz: o.sperling_wz,
                    iso2631_weighted_rms: o.weighted_rms,
                    weighting: o.weighting.as_str(),
                    psd: o.psd,
                };
                (o.name.to_string(), value)
            })
            .collect();
        RideReport {
            model: info.name,
            speed_kmh: units::kmh_stated(point.speed()),
            track: TrackJson::of(point.track()),
            frequencies_hz: a.frequencies,
            outputs: Keyed(outputs),
            table2,
            reports,
            en12299_n_mv_estimate: a
                .places
                .iter()
                .map(|p| (p.place, p.n_mv_estimate))
                .collect(),
            no_response: point.output_names(silent),
            along_car,
            modal: a.modal,
            stable: a.stability == Stability::Stable,
            stability: a.stability.word(),
            least_damped: a
                .least_damped
                .as_ref()
                .map(|m| ModeJson::of(info, m, point.speed())),
            parameters_from: None,
            fit_differences: Vec::new(),
        }
    }

    /// The spectra of the outputs, as the band table and the files show them.
    fn spectra(&self) -> Vec<Spectrum<'_>> {
        self.outputs
            .iter()
            .map(|(name, o)| Spectrum {
                name,
                direction: o.direction,
                psd: &o.psd,
                bands: &o.bands,
            })
            .collect()
    }

    /// The PSD at the report frequencies, one column pair per report.
    fn write_reports(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.reports.is_empty() {
            return Ok(());
        }
        let mut descriptions: Vec<&str> =
            self.reports.iter().filter_map(|r| r.description).collect();
        descriptions.dedup();
        writeln!(
            f,
            "\nAcceleration PSD, (m/s²)²/Hz, at the frequencies of {}:",
            descriptions.join(" and ")
        )?;
        let line = |cells: Vec<String>| cells.concat().trim_end().to_string();
        let headings = self.reports.iter().map(|r| {
            format!(
                "  {:<30}",
                format!("{} ({})", r.direction.unwrap_or(""), r.output)
            )
        });
        writeln!(f, "{}", line(headings.collect()))?;
        let titles = self
            .reports
            .iter()
            .map(|_| format!("  {:>7}  {:<20}", "f, Hz", "PSD"));
        writeln!(f, "{}", line(titles.collect()))?;
        let rows = self.reports.iter().map(|r| r.psd.len()).max().unwrap_or(0);
        for i in 0..rows {
            let cells =
                self.reports
                    .iter()
                    .map(|r| match (r.frequencies_hz.get(i), r.psd.get(i)) {
                        (Some(freq), Some(p)) => format!("  {freq:>7}  {:<20}", format!("{p:.4e}")),
                        _ => format!("  {:>7}  {:<20}", "", ""),
                    });
            writeln!(f, "{}", line(cells.collect()))?;
        }
        Ok(())
    }
}

impl fmt::Display for RideReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(warning) = self
            .least_damped
            .as_ref()
            .and_then(|m| m.instability_warning())
        {
            writeln!(f, "{warning}")?;
        }
        let frequencies = &self.frequencies_hz;
        let (first, last) = (frequencies[0], frequencies[frequencies.len() - 1]);
        writeln!(
            f,
            "{} at {:.1} km/h on {}",
            self.model, self.speed_kmh, self.track.track_description
        )?;
        writeln!(
            f,
            "{} frequencies, {}–{} Hz; accelerations in SI",
            frequencies.len(),
            short(first),
            short(last)
        )?;
        if let Some(m) = &self.least_damped {
            writeln!(
                f,
                "{}; least-damped mode: {} at {:.3} Hz, damping ratio {:.4}",
                self.stability, m.name, m.frequency_hz, m.damping_ratio
            )?;
        }
        self.write_reports(f)?;
        writeln!(f, "\nPSD peaks (highest first):")?;
        for (name, o) in self.outputs.iter() {
            let peaks: Vec<String> = o
                .peaks
                .iter()
                .take(3)
                .map(|p| format!("{:.2} Hz ({:.3e})", p.frequency_hz, p.psd))
                .collect();
            writeln!(f, "  {name:<22} {}", peaks.join(", "))?;
        }
        write_bands(f, &self.spectra())?;
        writeln!(
            f,
            "\nJudged uncomfortable (band rms above the ISO 2631 8-hour reduced comfort boundary):"
        )?;
        for (name, o) in self.outputs.iter() {
            let ranges: Vec<String> = o
                .uncomfortable_hz
                .iter()
                .map(|[lo, hi]| format!("{lo:.2}–{hi:.2} Hz"))
                .collect();
            let text = if ranges.is_empty() {
                "none".to_string()
            } else {
                ranges.join(", ")
            };
            writeln!(f, "  {name:<22} {text}")?;
        }
        writeln!(f, "\nRide indices:")?;
        writeln!(
            f,
            "  {:<22} {:>9}  {:>6}  {:<24}  {:>12}  ISO 2631-1 (Annex C)",
            "output", "rms m/s²", "Wz", "Sperling", "a_w m/s²"
        )?;
        for (name, o) in self.outputs.iter() {
            let grade = SperlingGrade::of(o.sperling_wz).map_or("—", |g| g.as_str());
            let feel = comfort::iso2631_comfort(o.iso2631_weighted_rms)
                .map_or("—".to_string(), |c| c.to_string());
            writeln!(
                f,
                "  {name:<22} {:>9.4}  {:>6.2}  {grade:<24}  {:>8.4} ({})  {feel}",
                o.rms, o.sperling_wz, o.iso2631_weighted_rms, o.weighting
            )?;
        }
        if let Some(file) = &self.parameters_from {
            writeln!(
                f,
                "\nAt the values fitted in {file}, with standard errors from its covariance (exact derivatives):"
            )?;
            for difference in &self.fit_differences {
                writeln!(f, "  note (--force): {difference}")?;
            }
            for (name, o) in self.outputs.iter() {
                let plus = |e: Option<f64>| {
                    e.map_or("± undetermined".to_string(), |e| format!("± {e:.2e}"))
                };
                writeln!(
                    f,
                    "  {name:<22} rms {:.4} {} m/s²   Wz {:.3} {}",
                    o.rms,
                    plus(o.rms_std_error),
                    o.sperling_wz,
                    plus(o.sperling_wz_std_error)
                )?;
            }
            if self.outputs.iter().any(|(_, o)| o.undetermined) {
                writeln!(
                    f,
                    "  (undetermined: the figure changes along a combination of parameters that the fitted record did not determine)"
                )?;
            }
        }
        along_car::write_table(f, "Comfort along the car", "N_MV ≈", &self.along_car)?;
        if !self.en12299_n_mv_estimate.is_empty() {
            writeln!(
                f,
                "\nEN 12299 mean comfort, estimate from the stationary PSD (not the standard's method):"
            )?;
            for (place, n_mv) in &self.en12299_n_mv_estimate {
                writeln!(f, "  {place:<22} N_MV ≈ {n_mv:.2}")?;
            }
        }
        if self.track.track_assumed {
            writeln!(
                f,
                "\nnote: the default track spectrum is an assumption (its Csp and N are not the model's data; --track gives another)."
            )?;
        }
        if !self.no_response.is_empty() {
            writeln!(
                f,
                "\nnote: {} to the track components that enter ({}): their figures are 0, not a judgement of their ride.",
                do_not_respond(&self.no_response),
                self.track.components.join(", ")
            )?;
        }
        if !self.modal {
            writeln!(
                f,
                "note: an ill-conditioned modal basis was replaced by the solve on the Hessenberg form at every frequency."
            )?;
        }
        writeln!(
            f,
            "note: the ISO 2631 (1985) boundary values and the comfort scales are unconfirmed (from the curve definitions)."
        )
    }
}

impl Report for RideReport {
    /// psd.csv, bands.csv and, per direction, the PSD and band charts.
    fn files(&self) -> Result<Vec<File>, Failure> {
        let title = |t: String| match self.stable {
            true => t,
            false => format!("{}, no steady state: {t}", self.stability.to_uppercase()),
        };
        let mut files = spectrum_files(&self.frequencies_hz, &self.spectra(), self.stable, &title)?;
        files.extend(along_car::charts(&self.along_car, &title)?);
        Ok(files)
    }
}
