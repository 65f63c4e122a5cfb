//! `railride ride`: how does this vehicle ride at this speed on this track? Acceleration
//! spectra of the outputs, their values at the model's report frequencies (the paper's Table 2
//! for rajdhani37), PSD peaks, one-third-octave band rms against the ISO 2631 8-hour reduced
//! comfort boundary, and ride indices; optionally CSV and SVG files, or one JSON object.

use std::collections::BTreeMap;
use std::fmt;
use std::path::Path;

use anyhow::Context;
use railride::runtime::comfort::{self, BandValue, SperlingGrade};
use railride::runtime::modes::Stability;
use railride::runtime::ride::{self, RideAnalysis};
use railride::runtime::{Direction, ModelInfo};
use serde::Serialize;

use super::{
    Failure, KMH, ModeJson, TrackJson, analysis_failure, apply_speed, coarse_grid,
    instability_warning, load_model, write_file,
};
use crate::charts::{self, Series, Style};

/// The analysis band of `ride` unless `--fmin`/`--fmax` say otherwise, Hz.
const BAND: (f64, f64) = (0.5, 100.0);

pub use super::AnalysisArgs as Args;

pub fn run(args: &Args) -> Result<(), Failure> {
    let mut model = load_model(&args.model)?;
    let speed = apply_speed(&mut model, &args.run.speed)?;
    let frequencies = args.grid.frequencies(BAND)?;
    let dir = args.output.folder()?;
    let info = model.info();
    let analysis = ride::analyse(
        &model,
        speed,
        &args.run.track()?,
        &frequencies,
        args.if_unstable(),
    )
    .map_err(|e| match &e {
        ride::RideError::Grid(grid) => coarse_grid("", grid),
        _ => {
            let not_stable = e.is_not_stable();
            analysis_failure(format!("ride analysis of {}", info.name), e, not_stable)
        }
    })?;
    let report = RideReport::of(model.info(), &analysis);
    if let Some(dir) = dir {
        write_files(dir, &analysis)?;
    }
    args.output.print(&report)
}

/// The JSON of `ride --json`; its text form is the report `ride` prints.
#[derive(Serialize)]
struct RideReport<'a> {
    model: &'static str,
    speed_kmh: f64,
    #[serde(flatten)]
    track: TrackJson,
    frequencies_hz: &'a [f64],
    outputs: BTreeMap<&'static str, OutputJson<'a>>,
    /// The acceleration PSD at each report of the model.
    reports: Vec<ReportJson<'a>>,
    /// The first vertical and the first lateral report, under the key of the first release.
    table2: Table2<'a>,
    en12299_n_mv_estimate: BTreeMap<&'static str, f64>,
    /// The outputs that do not respond to the track components that enter (every figure 0).
    no_response: Vec<&'static str>,
    /// Whether every subsystem was solved by modal superposition.
    modal: bool,
    /// Whether the vehicle is stable at this speed (only with --allow-unstable can it be false).
    stable: bool,
    /// "stable", "marginal" or "unstable".
    stability: &'static str,
    /// The mode that decides the stability: the least stable, and among those the least damped.
    #[serde(skip_serializing_if = "Option::is_none")]
    least_damped: Option<ModeJson>,
    #[serde(skip)]
    warning: Option<String>,
    #[serde(skip)]
    analysis: &'a RideAnalysis,
}

#[derive(Serialize)]
struct OutputJson<'a> {
    direction: &'static str,
    /// (m/s²)²/Hz at `frequencies_hz`.
    psd: &'a [f64],
    /// m/s².
    rms: f64,
    bands: Vec<BandJson>,
    uncomfortable_hz: Vec<[f64; 2]>,
    peaks_hz: Vec<f64>,
    sperling_wz: f64,
    iso2631_weighted_rms: f64,
    weighting: &'static str,
}

/// The JSON of every band of one output.
pub fn band_json(bands: &[BandValue]) -> Vec<BandJson> {
    bands
        .iter()
        .map(|b| BandJson {
            fc_hz: b.band.centre,
            nominal_hz: b.band.nominal,
            in_range: b.rms.is_some(),
            rms: b.rms,
            limit_8h: b.limit_8h,
            exceeds: b.exceeds,
        })
        .collect()
}

#[derive(Serialize)]
pub struct BandJson {
    fc_hz: f64,
    nominal_hz: f64,
    /// Whether the band lies inside the analysed range, so that it has an `rms`.
    in_range: bool,
    /// m/s²; absent for a band outside the analysed range.
    #[serde(skip_serializing_if = "Option::is_none")]
    rms: Option<f64>,
    limit_8h: f64,
    exceeds: bool,
}

#[derive(Clone, Serialize)]
struct ReportJson<'a> {
    output: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    direction: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    description: Option<&'static str>,
    frequencies_hz: &'a [f64],
    psd: &'a [f64],
}

#[derive(Serialize)]
struct Table2<'a> {
    #[serde(skip_serializing_if = "Option::is_none")]
    vertical: Option<ReportJson<'a>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    lateral: Option<ReportJson<'a>>,
}

impl<'a> RideReport<'a> {
    fn of(info: &'static ModelInfo, a: &'a RideAnalysis) -> RideReport<'a> {
        let outputs = a
            .outputs
            .iter()
            .map(|o| {
                let value = OutputJson {
                    direction: o.direction.word(),
                    psd: &o.psd,
                    rms: o.rms,
                    bands: band_json(&o.bands),
                    uncomfortable_hz: o.uncomfortable.iter().map(|&(lo, hi)| [lo, hi]).collect(),
                    peaks_hz: o.peaks.iter().map(|p| p.frequency).collect(),
                    sperling_wz: o.sperling_wz,
                    iso2631_weighted_rms: o.weighted_rms,
                    weighting: o.weighting.as_str(),
                };
                (o.name, value)
            })
            .collect();
        let reports: Vec<ReportJson<'a>> = a
            .reports
            .iter()
            .map(|r| ReportJson {
                output: info.outputs[r.output].name,
                direction: Some(info.outputs[r.output].direction.word()),
                description: Some(r.description),
                frequencies_hz: &r.frequencies,
                psd: &r.psd,
            })
            .collect();
        let first = |direction: Direction| {
            a.reports
                .iter()
                .find(|r| info.outputs[r.output].direction == direction)
                .map(|r| ReportJson {
                    output: info.outputs[r.output].name,
                    direction: None,
                    description: None,
                    frequencies_hz: &r.frequencies,
                    psd: &r.psd,
                })
        };
        RideReport {
            model: info.name,
            speed_kmh: a.speed * KMH,
            track: TrackJson::of(&a.track),
            frequencies_hz: &a.frequencies,
            outputs,
            table2: Table2 {
                vertical: first(Direction::Vertical),
                lateral: first(Direction::Lateral),
            },
            reports,
            en12299_n_mv_estimate: a
                .places
                .iter()
                .map(|p| (p.place, p.n_mv_estimate))
                .collect(),
            no_response: a
                .outputs
                .iter()
                .filter(|o| o.rms == 0.0)
                .map(|o| o.name)
                .collect(),
            modal: a.modal,
            stable: a.stability == Stability::Stable,
            stability: a.stability.word(),
            least_damped: a.least_damped.as_ref().map(|m| ModeJson::of(info, m)),
            warning: instability_warning(info, a.speed, a.least_damped.as_ref()),
            analysis: a,
        }
    }
}

impl fmt::Display for RideReport<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.analysis;
        if let Some(warning) = &self.warning {
            writeln!(f, "{warning}")?;
        }
        let (first, last) = (a.frequencies[0], a.frequencies[a.frequencies.len() - 1]);
        writeln!(
            f,
            "{} at {:.1} km/h on {}",
            self.model, self.speed_kmh, self.track.track_description
        )?;
        writeln!(
            f,
            "{} frequencies, {first:.3}–{last:.1} Hz; accelerations in SI",
            a.frequencies.len()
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
        for o in &a.outputs {
            let peaks: Vec<String> = o
                .peaks
                .iter()
                .take(3)
                .map(|p| format!("{:.2} Hz ({:.3e})", p.frequency, p.value))
                .collect();
            writeln!(f, "  {:<22} {}", o.name, peaks.join(", "))?;
        }
        write_bands(f, &spectra(a))?;
        writeln!(
            f,
            "\nJudged uncomfortable (band rms above the ISO 2631 8-hour reduced comfort boundary):"
        )?;
        for o in &a.outputs {
            let ranges: Vec<String> = o
                .uncomfortable
                .iter()
                .map(|(lo, hi)| format!("{lo:.2}–{hi:.2} Hz"))
                .collect();
            let text = if ranges.is_empty() {
                "none".to_string()
            } else {
                ranges.join(", ")
            };
            writeln!(f, "  {:<22} {text}", o.name)?;
        }
        writeln!(f, "\nRide indices:")?;
        writeln!(
            f,
            "  {:<22} {:>9}  {:>6}  {:<24}  {:>12}  ISO 2631-1 (Annex C)",
            "output", "rms m/s²", "Wz", "Sperling", "a_w m/s²"
        )?;
        for o in &a.outputs {
            let grade = SperlingGrade::of(o.sperling_wz).map_or("—", |g| g.as_str());
            let feel = comfort::iso2631_comfort(o.weighted_rms)
                .map_or("—".to_string(), |c| c.to_string());
            writeln!(
                f,
                "  {:<22} {:>9.4}  {:>6.2}  {grade:<24}  {:>8.4} ({})  {feel}",
                o.name,
                o.rms,
                o.sperling_wz,
                o.weighted_rms,
                o.weighting.as_str()
            )?;
        }
        if !a.places.is_empty() {
            writeln!(
                f,
                "\nEN 12299 mean comfort, estimate from the stationary PSD (not the standard's method):"
            )?;
            for p in &a.places {
                writeln!(f, "  {:<22} N_MV ≈ {:.2}", p.place, p.n_mv_estimate)?;
            }
        }
        if a.track.is_assumed_default() {
            writeln!(
                f,
                "\nnote: the default track spectrum is an assumption (the paper prints no Csp or N)."
            )?;
        }
        if !self.no_response.is_empty() {
            writeln!(
                f,
                "\nnote: {} do not respond to the track components that enter ({}): their \
                 figures are 0, not a judgement of their ride.",
                self.no_response.join(", "),
                a.track.components().phrase()
            )?;
        }
        if !a.modal {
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

impl RideReport<'_> {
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

/// One output's acceleration PSD and its band values, as `ride` and `simulate` write them.
pub struct Spectrum<'a> {
    pub name: &'a str,
    pub direction: Direction,
    /// (m/s²)²/Hz at the frequencies written beside.
    pub psd: &'a [f64],
    pub bands: &'a [BandValue],
}

/// The spectra of a ride analysis.
fn spectra(a: &RideAnalysis) -> Vec<Spectrum<'_>> {
    a.outputs
        .iter()
        .map(|o| Spectrum {
            name: o.name,
            direction: o.direction,
            psd: &o.psd,
            bands: &o.bands,
        })
        .collect()
}

/// The band rms of every output next to the 8-hour boundary; `*` marks a band above it.
pub fn write_bands(f: &mut fmt::Formatter<'_>, outputs: &[Spectrum]) -> fmt::Result {
    writeln!(
        f,
        "\nOne-third-octave band rms acceleration, m/s², against the ISO 2631 8-hour reduced comfort boundary (* above it):"
    )?;
    write!(f, "  {:>6}", "fc Hz")?;
    for o in outputs {
        write!(f, "  {:>22}", o.name)?;
    }
    writeln!(f)?;
    write!(f, "  {:>6}", "")?;
    for _ in outputs {
        write!(f, "  {:>11} {:>10}", "rms", "limit")?;
    }
    writeln!(f)?;
    let Some(first) = outputs.first() else {
        return Ok(());
    };
    for (b, band) in first.bands.iter().enumerate() {
        write!(f, "  {:>6}", band.band.label)?;
        for o in outputs {
            let value = &o.bands[b];
            let rms = value.rms.map_or("—".to_string(), |r| format!("{r:.4}"));
            let mark = if value.exceeds { "*" } else { " " };
            write!(f, "  {rms:>10}{mark} {:>10.4}", value.limit_8h)?;
        }
        writeln!(f)?;
    }
    Ok(())
}

/// psd.csv, bands.csv and, per direction, the PSD and band charts.
fn write_files(dir: &Path, a: &RideAnalysis) -> Result<(), Failure> {
    let title = |t: String| titled(a, t);
    write_spectrum_files(
        dir,
        &a.frequencies,
        &spectra(a),
        a.stability == Stability::Stable,
        &title,
    )
}

/// psd.csv, bands.csv and, per direction, the PSD and band charts of `outputs` at
/// `frequencies` (Hz), whose titles `title` completes.
pub fn write_spectrum_files(
    dir: &Path,
    frequencies: &[f64],
    outputs: &[Spectrum],
    stable: bool,
    title: &dyn Fn(String) -> String,
) -> Result<(), Failure> {
    write_file(dir, "psd.csv", &psd_csv(frequencies, outputs, stable)?)?;
    write_file(dir, "bands.csv", &bands_csv(outputs, stable)?)?;
    for direction in Direction::ALL {
        let chosen: Vec<&Spectrum> = outputs
            .iter()
            .filter(|o| o.direction == direction)
            .collect();
        if chosen.is_empty() {
            continue;
        }
        let word = direction.word();
        let series: Vec<Series> = chosen
            .iter()
            .map(|o| Series {
                label: o.name.to_string(),
                points: frequencies
                    .iter()
                    .copied()
                    .zip(o.psd.iter().copied())
                    .collect(),
                style: Style::Line,
            })
            .collect();
        let chart = charts::log_log(
            &title(format!("{word} acceleration PSD")),
            "frequency (Hz)",
            "acceleration PSD ((m/s²)²/Hz)",
            &series,
        )?;
        write_file(dir, &format!("{word}_psd.svg"), chart.as_bytes())?;
        let mut series: Vec<Series> = chosen
            .iter()
            .map(|o| Series {
                label: o.name.to_string(),
                points: o
                    .bands
                    .iter()
                    .filter_map(|b| b.rms.map(|r| (b.band.centre, r)))
                    .collect(),
                style: Style::Markers,
            })
            .collect();
        series.push(Series {
            label: "ISO 2631 8-h boundary".into(),
            points: chosen[0]
                .bands
                .iter()
                .map(|b| (b.band.centre, b.limit_8h))
                .collect(),
            style: Style::Dashed,
        });
        let chart = charts::log_log(
            &title(format!(
                "{word} one-third-octave band rms against the ISO 2631 8-hour reduced comfort boundary"
            )),
            "band centre frequency (Hz)",
            "rms acceleration (m/s²)",
            &series,
        )?;
        write_file(dir, &format!("{word}_bands.svg"), chart.as_bytes())?;
    }
    Ok(())
}

/// A chart title, which says first when the vehicle is not stable (with --allow-unstable).
fn titled(a: &RideAnalysis, title: String) -> String {
    match a.stability {
        Stability::Stable => title,
        other => format!("{}, no steady state: {title}", other.word().to_uppercase()),
    }
}

/// A CSV writer into memory with `\n` line ends.
pub fn csv_writer() -> csv::Writer<Vec<u8>> {
    csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(Vec::new())
}

/// `frequency_hz,<output>_psd_m2s4_per_hz...,stable`: the acceleration PSD of every output.
fn psd_csv(frequencies: &[f64], outputs: &[Spectrum], stable: bool) -> Result<Vec<u8>, Failure> {
    let mut w = csv_writer();
    let header = std::iter::once("frequency_hz".to_string())
        .chain(
            outputs
                .iter()
                .map(|o| format!("{}_psd_m2s4_per_hz", o.name)),
        )
        .chain(["stable".to_string()]);
    w.write_record(header).context("psd.csv")?;
    let stable = stable.to_string();
    for (i, freq) in frequencies.iter().enumerate() {
        let row = std::iter::once(freq.to_string())
            .chain(outputs.iter().map(|o| format!("{:e}", o.psd[i])))
            .chain([stable.clone()]);
        w.write_record(row).context("psd.csv")?;
    }
    Ok(w.into_inner().context("psd.csv")?)
}

/// One row per output and band.
#[derive(Serialize)]
struct BandRow<'a> {
    output: &'a str,
    direction: &'a str,
    fc_hz: f64,
    nominal_hz: &'a str,
    /// Empty for a band outside the analysed range.
    rms_m_s2: Option<f64>,
    limit_8h_m_s2: f64,
    exceeds: bool,
    /// Whether the vehicle is stable (false only with --allow-unstable).
    stable: bool,
}

fn bands_csv(outputs: &[Spectrum], stable: bool) -> Result<Vec<u8>, Failure> {
    let mut w = csv_writer();
    for o in outputs {
        for b in o.bands {
            w.serialize(BandRow {
                output: o.name,
                direction: o.direction.word(),
                fc_hz: b.band.centre,
                nominal_hz: b.band.label,
                rms_m_s2: b.rms,
                limit_8h_m_s2: b.limit_8h,
                exceeds: b.exceeds,
                stable,
            })
            .context("bands.csv")?;
        }
    }
    Ok(w.into_inner().context("bands.csv")?)
}
