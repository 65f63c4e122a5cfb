//! `railride ride`: how does this vehicle ride at this speed on this track? Acceleration
//! spectra of the outputs, their values at the model's report frequencies (the paper's Table 2
//! for rajdhani37), PSD peaks, one-third-octave band rms against the ISO 2631 8-hour reduced
//! comfort boundary, and ride indices; optionally CSV and SVG files, or one JSON object.

use std::collections::BTreeMap;
use std::fmt;
use std::path::PathBuf;

use railride::runtime::OperatingPoint;
use railride::runtime::comfort::{self, SperlingGrade};
use railride::runtime::modes::Stability;
use railride::runtime::response::IfUnstable;
use railride::runtime::ride::{self, RideAnalysis};
use railride::runtime::{Direction, ModelInfo};
use serde::Serialize;

use super::{AnalysisArgs, Command, Failure, KMH, Options, analysis_failure, coarse_grid};
use crate::along_car::{self, Station};
use crate::report::{
    BandJson, File, Keyed, ModeJson, Report, Spectrum, TrackJson, direction_word, do_not_respond,
    spectrum_files, write_bands,
};

/// The analysis band of `ride` unless `--fmin`/`--fmax` say otherwise, Hz.
pub const BAND: (f64, f64) = (0.5, 100.0);

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    analysis: AnalysisArgs,
    /// A `fit --out` result (its fit.json): ride at the fitted values, each rms and Wz with its
    /// standard error propagated from the fit's covariance through the exact derivatives.
    #[arg(long, value_name = "FIT.json")]
    parameters: Option<PathBuf>,
}

impl Command for Args {
    type Report = RideReport;

    fn options(&self) -> Options<'_> {
        Options::model(&self.analysis.output, &self.analysis.model)
    }

    fn inputs(&self) -> Vec<&std::path::Path> {
        self.parameters.iter().map(|p| p.as_path()).collect()
    }

    fn run(&self) -> Result<RideReport, Failure> {
        let args = &self.analysis;
        let mut point = args.run.point(&args.model)?;
        let fitted = match &self.parameters {
            Some(path) => {
                let fitted = FittedFile::read(path, point.info())?;
                let mut model = point.model().clone();
                for &(index, value) in &fitted.values {
                    model.set_index(index, value).map_err(|e| {
                        Failure::Usage(format!("--parameters {}: {e}", path.display()))
                    })?;
                }
                point = point
                    .with_model(model)
                    .map_err(|e| analysis_failure(format!("{}", path.display()), e, false))?;
                Some(fitted)
            }
            None => None,
        };
        let frequencies = args.grid.frequencies(BAND)?;
        let mut report = figures(&point, &frequencies, args.if_unstable())?;
        if let Some(fitted) = fitted {
            let uncertainty = fitted
                .propagate(&point, &frequencies, args.if_unstable())
                .map_err(|e| analysis_failure("the prediction bands".to_string(), e, false))?;
            for (name, o) in report.outputs.0.iter_mut() {
                if let Some(&(rms, wz)) = uncertainty.get(name.as_str()) {
                    o.rms_std_error = rms.map(|e| e * o.rms);
                    o.sperling_wz_std_error = wz.map(|e| e * o.sperling_wz);
                    o.undetermined = rms.is_none() || wz.is_none();
                }
            }
            report.parameters_from = Some(fitted.file);
        }
        Ok(report)
    }
}

/// `ride`'s report of `point` over `frequencies` (Hz): what `optimise` gives at its optimum.
pub fn figures(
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

/// The relative standard errors of rms and Wz of each output, by name; `None` where the figure
/// changes along a direction the fit left undetermined.
type Bands = BTreeMap<&'static str, (Option<f64>, Option<f64>)>;

/// The fitted values and the covariance of their logarithms that `fit --out` writes to
/// fit.json.
struct FittedFile {
    file: String,
    /// (parameter index, fitted value, SI).
    values: Vec<(usize, f64)>,
    /// The variables of the covariance: a parameter index, or `None` for the track level.
    variables: Vec<Option<usize>>,
    covariance: Vec<Vec<f64>>,
    /// The directions the fit left undetermined, over `variables`.
    undetermined: Vec<Vec<f64>>,
}

#[derive(serde::Deserialize)]
struct FitJson {
    model: String,
    parameters: Vec<FittedJson>,
    variables: Vec<String>,
    covariance: Vec<Vec<f64>>,
    #[serde(default)]
    undetermined: Vec<Vec<f64>>,
}

#[derive(serde::Deserialize)]
struct FittedJson {
    name: String,
    fitted: f64,
}

impl FittedFile {
    fn read(path: &std::path::Path, info: &ModelInfo) -> Result<FittedFile, Failure> {
        let file = path.display().to_string();
        let usage = |what: String| Failure::Usage(format!("--parameters {file}: {what}"));
        let text = std::fs::read_to_string(path).map_err(|e| usage(e.to_string()))?;
        let json: FitJson = serde_json::from_str(&text)
            .map_err(|e| usage(format!("not a fit.json of `railride fit --out`: {e}")))?;
        if json.model != info.name {
            return Err(usage(format!(
                "a fit of {}, not of {} (give --model {})",
                json.model, info.name, json.model
            )));
        }
        let index = |name: &str| {
            info.parameter_index(name)
                .ok_or_else(|| usage(format!("{} has no parameter {name}", info.name)))
        };
        let values = json
            .parameters
            .iter()
            .map(|p| Ok((index(&p.name)?, p.fitted)))
            .collect::<Result<Vec<_>, Failure>>()?;
        let variables = json
            .variables
            .iter()
            .map(|name| match name.as_str() {
                "track_level" => Ok(None),
                name => index(name).map(Some),
            })
            .collect::<Result<Vec<_>, Failure>>()?;
        let k = variables.len();
        if json.covariance.len() != k || json.covariance.iter().any(|row| row.len() != k) {
            return Err(usage(format!(
                "its covariance is not {k} × {k}, one row and column per variable"
            )));
        }
        if json.undetermined.iter().any(|u| u.len() != k) {
            return Err(usage(format!(
                "an undetermined direction is not of {k} variables"
            )));
        }
        Ok(FittedFile {
            file,
            values,
            variables,
            covariance: json.covariance,
            undetermined: json.undetermined,
        })
    }

    /// The standard errors of ln rms and ln Wz of every output, by name: √(eᵀ·C·e) with e the
    /// exact elasticities at `point` (0.5 and 0.15 for the track level, which scales the PSD).
    fn propagate(
        &self,
        point: &OperatingPoint,
        frequencies: &[f64],
        if_unstable: railride::runtime::response::IfUnstable,
    ) -> Result<Bands, railride::runtime::sensitivity::StudyError> {
        use railride::runtime::sensitivity::{StudySpec, one_at_a_time};
        let info = point.info();
        let parameters: Vec<usize> = self.variables.iter().flatten().copied().collect();
        let outputs: Vec<usize> = (0..info.outputs.len()).collect();
        let study = one_at_a_time(
            point,
            &StudySpec {
                parameters: parameters.clone(),
                steps: Vec::new(),
                outputs: outputs.clone(),
                frequencies: frequencies.to_vec(),
                if_unstable,
            },
        )?;
        let elasticity = |variable: Option<usize>, o: usize, wz: bool| -> f64 {
            match variable {
                None => {
                    if wz {
                        0.15
                    } else {
                        0.5
                    }
                }
                Some(i) => {
                    let s = &study.studies[parameters.iter().position(|&p| p == i).unwrap_or(0)];
                    let e = if wz {
                        s.elasticity_wz[o]
                    } else {
                        s.elasticity_rms[o]
                    };
                    e.unwrap_or(0.0)
                }
            }
        };
        let spread = |o: usize, wz: bool| {
            let e: Vec<f64> = self
                .variables
                .iter()
                .map(|&v| elasticity(v, o, wz))
                .collect();
            // A figure that changes along a direction the fit left undetermined has no error
            // from it.
            let size = e.iter().map(|x| x * x).sum::<f64>().sqrt();
            let along = |u: &Vec<f64>| u.iter().zip(&e).map(|(u, e)| u * e).sum::<f64>().abs();
            if self.undetermined.iter().any(|u| along(u) > 0.01 * size) {
                return None;
            }
            let mut variance = 0.0;
            for (a, ea) in e.iter().enumerate() {
                for (b, eb) in e.iter().enumerate() {
                    variance += ea * self.covariance[a][b] * eb;
                }
            }
            Some(variance.max(0.0).sqrt())
        };
        Ok(outputs
            .iter()
            .map(|&o| (info.outputs[o].name, (spread(o, false), spread(o, true))))
            .collect())
    }
}

/// The report of `ride`: its JSON (`--json`), its text and its files.
#[derive(Serialize)]
pub struct RideReport {
    model: &'static str,
    speed_kmh: f64,
    #[serde(flatten)]
    track: TrackJson,
    frequencies_hz: Vec<f64>,
    outputs: Keyed<OutputJson>,
    /// The acceleration PSD at each report of the model.
    reports: Vec<ReportJson>,
    /// The first vertical and the first lateral report, under the key of the first release.
    table2: Table2,
    en12299_n_mv_estimate: BTreeMap<&'static str, f64>,
    /// The outputs that the track components that enter do not reach (every figure 0).
    no_response: Vec<&'static str>,
    /// The figures at each place along the car, front first (models whose outputs have
    /// positions).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    along_car: Vec<Station>,
    /// The parameters changed here that the stations' positions are written in: the positions
    /// are the model file's.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    along_car_moved_by: Vec<&'static str>,
    /// Whether every subsystem was solved by modal superposition.
    modal: bool,
    /// Whether the vehicle is stable at this speed (only with --allow-unstable can it be false).
    stable: bool,
    /// "stable", "marginal" or "unstable".
    stability: &'static str,
    /// The mode that decides the stability: the least stable, and among those the least damped.
    #[serde(skip_serializing_if = "Option::is_none")]
    least_damped: Option<ModeJson>,
    /// With --parameters: the fit.json whose values and covariance were used.
    #[serde(skip_serializing_if = "Option::is_none")]
    parameters_from: Option<String>,
}

#[derive(Serialize)]
struct OutputJson {
    #[serde(serialize_with = "direction_word")]
    direction: Direction,
    /// (m/s²)²/Hz at `frequencies_hz`.
    psd: Vec<f64>,
    /// m/s².
    rms: f64,
    /// With --parameters: the standard errors of rms and Wz from the fit's covariance.
    #[serde(skip_serializing_if = "Option::is_none")]
    rms_std_error: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    sperling_wz_std_error: Option<f64>,
    /// With --parameters: a figure changes along a direction the fit left undetermined, so it
    /// has no standard error from it.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    undetermined: bool,
    bands: Vec<BandJson>,
    uncomfortable_hz: Vec<[f64; 2]>,
    peaks_hz: Vec<f64>,
    /// The local maxima of the PSD, highest first (at most five).
    peaks: Vec<PeakJson>,
    sperling_wz: f64,
    iso2631_weighted_rms: f64,
    weighting: &'static str,
}

#[derive(Serialize)]
struct PeakJson {
    frequency_hz: f64,
    /// (m/s²)²/Hz.
    psd: f64,
}

#[derive(Clone, Serialize)]
struct ReportJson {
    output: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    direction: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    description: Option<&'static str>,
    frequencies_hz: Vec<f64>,
    psd: Vec<f64>,
}

#[derive(Serialize)]
struct Table2 {
    #[serde(skip_serializing_if = "Option::is_none")]
    vertical: Option<ReportJson>,
    #[serde(skip_serializing_if = "Option::is_none")]
    lateral: Option<ReportJson>,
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
            speed_kmh: point.speed() * KMH,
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
            along_car_moved_by: along_car::moved_by(info, point.model().values()),
            modal: a.modal,
            stable: a.stability == Stability::Stable,
            stability: a.stability.word(),
            least_damped: a
                .least_damped
                .as_ref()
                .map(|m| ModeJson::of(info, m, point.speed())),
            parameters_from: None,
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
            "{} frequencies, {first:.3}–{last:.1} Hz; accelerations in SI",
            frequencies.len()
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
        along_car::write_table(
            f,
            "Comfort along the car",
            "N_MV ≈",
            &self.along_car,
            &self.along_car_moved_by,
        )?;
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
