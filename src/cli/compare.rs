//! `railride compare --measured FILE`: a measured record against the model's prediction at the
//! same speed on a given track. Each column is matched to a model output by its name, or, for
//! x/y/z columns, to the lateral and vertical outputs of one output place; per output the
//! measured Welch PSD and the predicted PSD at the same frequencies on one chart, their
//! one-third-octave band rms side by side with the ratio, and one misfit figure: the rms of
//! log10 of the PSD ratio over `--fmin`–`--fmax`.

use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};

use anyhow::Context;
use railride::runtime::bands::SampledPsd;
use railride::runtime::calibrate::{
    CalibrationError, WelchWindow, band_indices, log_misfit, predicted_welch_psd,
};
use railride::runtime::comfort::{BandValue, band_values};
use railride::runtime::measured::Record;
use railride::runtime::signal::{self, WELCH_SEGMENT};
use railride::runtime::spectra::Track;
use railride::runtime::{Direction, ModelInfo};
use serde::Serialize;

use super::measured::ReadArgs;
use super::{
    Failure, KMH, ModelArgs, OutputArgs, RunArgs, TrackJson, analysis_failure, apply_speed,
    load_model, positive, write_file,
};
use crate::charts::{self, Series, Style};

/// The band compared unless `--fmin`/`--fmax` say otherwise, Hz: the car body's band, below the
/// frequencies where sensors' noise and their mounting dominate a floor record.
pub const BAND: (f64, f64) = (0.5, 40.0);

/// The highest `--fmax` as a fraction of the record's rate: near the Nyquist frequency a Welch
/// estimate is not the PSD (its last bin counts once, and a prediction seen through the window
/// reaches past rate/2).
const HIGHEST: f64 = 0.45;

/// The default `--fmax` of a resampled record as a fraction of the file's own mean rate: the
/// interpolation of jittered steps keeps 95 % of the PSD up to a fifth of that rate, less
/// above.
const RESAMPLED: f64 = 0.2;

/// A measured record and the model it is compared with: shared by `compare` and `fit`.
#[derive(clap::Args)]
pub struct MeasuredArgs {
    /// The measured record: a text file of accelerations (see --columns).
    #[arg(long, value_name = "FILE")]
    pub measured: PathBuf,
    #[command(flatten)]
    pub read: ReadArgs,
    /// The output place whose lateral and vertical outputs x/y/z columns are (y lateral,
    /// z vertical; x has no output) [default: the model's first place].
    #[arg(long, value_name = "NAME")]
    pub place: Option<String>,
    /// Lowest frequency compared, Hz.
    #[arg(long, value_name = "HZ", default_value_t = BAND.0, value_parser = positive)]
    pub fmin: f64,
    /// Highest frequency compared, Hz, at most 0.45 × the record's rate [default: 40, or
    /// 0.4 × the rate below 100 Hz, or 0.2 × the file's mean rate for a resampled record,
    /// whichever is least].
    #[arg(long, value_name = "HZ", value_parser = positive)]
    pub fmax: Option<f64>,
    /// Length of the Welch PSD's Hann segments, s (the resolution is 1/S Hz).
    #[arg(long, value_name = "S", default_value_t = WELCH_SEGMENT, value_parser = positive,
          allow_negative_numbers = true)]
    pub segment: f64,
}

/// The measured PSDs of the record's channels matched to model outputs, at the record's Welch
/// frequencies inside the band.
pub struct MeasuredSpectra {
    /// The record's length, s, the band compared, Hz, and the Welch segment, s.
    pub duration: f64,
    pub band: (f64, f64),
    pub segment: f64,
    /// (channel name, output index) of each matched channel.
    pub matched: Vec<(String, usize)>,
    pub frequencies: Vec<f64>,
    /// `[matched][frequency]`, (m/s²)²/Hz.
    pub psd: Vec<Vec<f64>>,
    /// The window of the Welch estimate, through which a prediction is seen.
    pub window: WelchWindow,
}

impl MeasuredArgs {
    /// Reads the record, matches its channels to the outputs of `info`, and takes their Welch
    /// PSDs inside the band.
    pub fn spectra(&self, info: &ModelInfo) -> Result<MeasuredSpectra, Failure> {
        let record = self.read.read(&self.measured, info)?;
        let fmax = match self.fmax {
            Some(f) if f > HIGHEST * record.rate => {
                return Err(Failure::Usage(format!(
                    "--fmax {f} Hz: at most {} Hz for a record at {} Hz (near the Nyquist frequency a Welch estimate is not the PSD)",
                    HIGHEST * record.rate,
                    record.rate
                )));
            }
            Some(f) => f,
            None => {
                let mut f = BAND.1.min(0.4 * record.rate);
                if let Some(r) = record.resampled {
                    f = f.min(RESAMPLED * r.mean_rate);
                }
                f
            }
        };
        if self.fmin >= fmax {
            return Err(Failure::Usage(format!(
                "--fmin {} Hz is not below --fmax {fmax} Hz",
                self.fmin
            )));
        }
        let matched = self.matched(&record, info)?;
        let samples = record.channels[0].samples.len();
        let segment = ((self.segment * record.rate).round() as usize).min(samples);
        let mut frequencies = Vec::new();
        let mut psd = Vec::new();
        for (name, _) in &matched {
            let channel = record.channel(name).expect("matched channels exist");
            let (f, g) = signal::welch(&channel.samples, record.rate, segment)
                .map_err(|e| Failure::Usage(format!("{}: {e}", self.measured.display())))?;
            let inside = band_indices(&f, self.fmin, fmax)
                .map_err(|e| Failure::Usage(format!("{}: {e}", self.measured.display())))?;
            frequencies = inside.iter().map(|&i| f[i]).collect();
            psd.push(inside.iter().map(|&i| g[i]).collect());
        }
        Ok(MeasuredSpectra {
            duration: record.duration(),
            band: (self.fmin, fmax),
            segment: segment as f64 / record.rate,
            matched,
            frequencies,
            psd,
            window: WelchWindow::new(segment, record.rate),
        })
    }

    /// Each channel that is an output, by name, or x/y/z of the place; an error naming what
    /// the record and the model have where nothing matches.
    fn matched(&self, record: &Record, info: &ModelInfo) -> Result<Vec<(String, usize)>, Failure> {
        let place = match &self.place {
            Some(name) => Some(
                info.declarations
                    .places
                    .iter()
                    .find(|p| p.name == name)
                    .ok_or_else(|| {
                        let known: Vec<&str> =
                            info.declarations.places.iter().map(|p| p.name).collect();
                        Failure::Usage(format!(
                            "--place {name}: {} has the places {}",
                            info.name,
                            known.join(", ")
                        ))
                    })?,
            ),
            None => info.declarations.places.first(),
        };
        let mut matched = Vec::new();
        for channel in &record.channels {
            let output = match channel.name.as_str() {
                "y" | "z" => {
                    let direction = if channel.name == "y" {
                        Direction::Lateral
                    } else {
                        Direction::Vertical
                    };
                    place.and_then(|p| {
                        p.outputs
                            .iter()
                            .copied()
                            .find(|&o| info.outputs[o].direction == direction)
                    })
                }
                "x" => None,
                name => info.outputs.iter().position(|o| o.name == name),
            };
            if let Some(o) = output {
                if let Some((other, _)) = matched.iter().find(|(_, m)| *m == o) {
                    return Err(Failure::Usage(format!(
                        "{}: columns {other} and {} are both output {}: keep one (the other as -)",
                        self.measured.display(),
                        channel.name,
                        info.outputs[o].name
                    )));
                }
                matched.push((channel.name.clone(), o));
            }
        }
        if matched.is_empty() {
            let channels: Vec<&str> = record.channels.iter().map(|c| c.name.as_str()).collect();
            let outputs: Vec<&str> = info.outputs.iter().map(|o| o.name).collect();
            return Err(Failure::Usage(format!(
                "{}: no column ({}) is an output of {} ({}) or y/z of a place",
                self.measured.display(),
                channels.join(", "),
                info.name,
                outputs.join(", ")
            )));
        }
        Ok(matched)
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
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: &Args) -> Result<(), Failure> {
    let mut model = load_model(&args.model)?;
    let speed = apply_speed(&mut model, &args.run.speed)?;
    let dir = args.output.folder()?;
    let info = model.info();
    let spectra = args.measured.spectra(info)?;
    let outputs: Vec<usize> = spectra.matched.iter().map(|&(_, o)| o).collect();
    let track = args.run.track()?;
    let predicted = predicted_welch_psd(
        &model,
        speed,
        &track,
        &outputs,
        &spectra.frequencies,
        &spectra.window,
    )
    .map_err(|e| match e {
        CalibrationError::LowBand { .. } => Failure::Usage(format!("--fmin: {e}")),
        CalibrationError::NoResponse { .. } => Failure::Usage(e.to_string()),
        e => analysis_failure(format!("prediction of {}", info.name), e, false),
    })?;
    let report = CompareReport::of(info, speed, &track, args, &spectra, &predicted)?;
    if let Some(dir) = dir {
        write_files(dir, &report)?;
    }
    args.output.print(&report)
}

/// The JSON of `compare --json`; its text form is the report `compare` prints.
#[derive(Serialize)]
struct CompareReport {
    model: &'static str,
    speed_kmh: f64,
    #[serde(flatten)]
    track: TrackJson,
    measured: String,
    fmin_hz: f64,
    fmax_hz: f64,
    /// The record's length, s, and the Welch segment of its PSD, s.
    duration_s: f64,
    welch_segment_s: f64,
    outputs: BTreeMap<&'static str, OutputCompare>,
}

#[derive(Serialize)]
struct OutputCompare {
    /// The record's column.
    channel: String,
    direction: &'static str,
    /// rms of log10(measured/predicted PSD) over the band.
    misfit: f64,
    /// rms over the band, m/s².
    rms_measured: f64,
    rms_predicted: f64,
    frequencies_hz: Vec<f64>,
    measured_psd: Vec<f64>,
    predicted_psd: Vec<f64>,
    bands: Vec<BandCompare>,
}

#[derive(Serialize)]
struct BandCompare {
    fc_hz: f64,
    nominal_hz: &'static str,
    /// m/s², over the part of the band inside --fmin–--fmax; absent outside.
    #[serde(skip_serializing_if = "Option::is_none")]
    measured: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    predicted: Option<f64>,
    /// measured / predicted.
    #[serde(skip_serializing_if = "Option::is_none")]
    ratio: Option<f64>,
}

impl CompareReport {
    fn of(
        info: &ModelInfo,
        speed: f64,
        track: &Track,
        args: &Args,
        spectra: &MeasuredSpectra,
        predicted: &[Vec<f64>],
    ) -> Result<CompareReport, Failure> {
        let f = &spectra.frequencies;
        let mut outputs = BTreeMap::new();
        for (((channel, o), measured), predicted) in
            spectra.matched.iter().zip(&spectra.psd).zip(predicted)
        {
            let output = &info.outputs[*o];
            let misfit = log_misfit(output.name, f, measured, predicted)
                .map_err(|e| Failure::Run(anyhow::anyhow!("{e}")))?;
            let bands = |psd: &[f64]| -> Result<Vec<BandValue>, Failure> {
                let sampled = SampledPsd::new(f, psd).map_err(anyhow::Error::from)?;
                Ok(band_values(output.direction, &sampled))
            };
            let (m, p) = (bands(measured)?, bands(predicted)?);
            let rms = |psd: &[f64]| {
                SampledPsd::new(f, psd)
                    .map(|s| s.overall_rms())
                    .map_err(anyhow::Error::from)
            };
            outputs.insert(
                output.name,
                OutputCompare {
                    channel: channel.clone(),
                    direction: output.direction.word(),
                    misfit,
                    rms_measured: rms(measured)?,
                    rms_predicted: rms(predicted)?,
                    frequencies_hz: f.clone(),
                    measured_psd: measured.clone(),
                    predicted_psd: predicted.clone(),
                    bands: m
                        .iter()
                        .zip(&p)
                        .map(|(m, p)| BandCompare {
                            fc_hz: m.band.centre,
                            nominal_hz: m.band.label,
                            measured: m.rms,
                            predicted: p.rms,
                            ratio: m.rms.zip(p.rms).map(|(a, b)| a / b),
                        })
                        .collect(),
                },
            );
        }
        Ok(CompareReport {
            model: info.name,
            speed_kmh: speed * KMH,
            track: TrackJson::of(track),
            measured: args.measured.measured.display().to_string(),
            fmin_hz: spectra.band.0,
            fmax_hz: spectra.band.1,
            duration_s: spectra.duration,
            welch_segment_s: spectra.segment,
            outputs,
        })
    }
}

impl fmt::Display for CompareReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{} against {} at {:.1} km/h on {}, {}–{} Hz (Welch segments of {} s)\n",
            self.measured,
            self.model,
            self.speed_kmh,
            self.track.short(),
            self.fmin_hz,
            self.fmax_hz,
            self.welch_segment_s
        )?;
        writeln!(
            f,
            "{:<24} {:<24} {:>9} {:>12} {:>12}",
            "output", "column", "misfit", "rms meas.", "rms pred."
        )?;
        writeln!(
            f,
            "{:<24} {:<24} {:>9} {:>12} {:>12}",
            "", "", "log10", "m/s²", "m/s²"
        )?;
        for (name, o) in &self.outputs {
            writeln!(
                f,
                "{name:<24} {:<24} {:>9.3} {:>12.4} {:>12.4}",
                o.channel, o.misfit, o.rms_measured, o.rms_predicted
            )?;
        }
        writeln!(
            f,
            "\nOne-third-octave band rms, m/s², measured / predicted (ratio):"
        )?;
        write!(f, "  {:>6}", "fc Hz")?;
        for name in self.outputs.keys() {
            write!(f, "  {name:>30}")?;
        }
        writeln!(f)?;
        let Some(first) = self.outputs.values().next() else {
            return Ok(());
        };
        for (b, band) in first.bands.iter().enumerate() {
            if self.outputs.values().all(|o| o.bands[b].ratio.is_none()) {
                continue;
            }
            write!(f, "  {:>6}", band.nominal_hz)?;
            for o in self.outputs.values() {
                let cell = match (o.bands[b].measured, o.bands[b].predicted, o.bands[b].ratio) {
                    (Some(m), Some(p), Some(r)) => format!("{m:.4} / {p:.4} ({r:.2})"),
                    _ => "—".to_string(),
                };
                write!(f, "  {cell:>30}")?;
            }
            writeln!(f)?;
        }
        writeln!(
            f,
            "\nmisfit: the rms of log10(measured PSD / predicted PSD) over the band, the prediction seen through the Welch window; 0.1 is a factor 1.26."
        )
    }
}

/// compare.csv (the two PSDs of every output), compare_bands.csv, compare_OUTPUT.svg.
fn write_files(dir: &Path, report: &CompareReport) -> Result<(), Failure> {
    let mut w = super::ride::csv_writer();
    let mut header = vec!["frequency_hz".to_string()];
    for name in report.outputs.keys() {
        header.push(format!("{name}_measured_psd_m2s4_per_hz"));
        header.push(format!("{name}_predicted_psd_m2s4_per_hz"));
    }
    w.write_record(&header).context("compare.csv")?;
    let f = report
        .outputs
        .values()
        .next()
        .map_or(&[][..], |o| &o.frequencies_hz);
    for (i, freq) in f.iter().enumerate() {
        let mut row = vec![freq.to_string()];
        for o in report.outputs.values() {
            row.push(format!("{:e}", o.measured_psd[i]));
            row.push(format!("{:e}", o.predicted_psd[i]));
        }
        w.write_record(&row).context("compare.csv")?;
    }
    write_file(dir, "compare.csv", &w.into_inner().context("compare.csv")?)?;
    let mut w = super::ride::csv_writer();
    w.write_record([
        "output",
        "fc_hz",
        "nominal_hz",
        "measured_m_s2",
        "predicted_m_s2",
        "ratio",
    ])
    .context("compare_bands.csv")?;
    for (name, o) in &report.outputs {
        for b in &o.bands {
            let cell = |v: Option<f64>| v.map_or(String::new(), |v| v.to_string());
            w.write_record([
                name.to_string(),
                b.fc_hz.to_string(),
                b.nominal_hz.to_string(),
                cell(b.measured),
                cell(b.predicted),
                cell(b.ratio),
            ])
            .context("compare_bands.csv")?;
        }
    }
    write_file(
        dir,
        "compare_bands.csv",
        &w.into_inner().context("compare_bands.csv")?,
    )?;
    for (name, o) in &report.outputs {
        let series = |label: String, psd: &[f64], style: Style| Series {
            label,
            points: o
                .frequencies_hz
                .iter()
                .copied()
                .zip(psd.iter().copied())
                .collect(),
            style,
        };
        let chart = charts::log_log(
            &format!(
                "{name}: measured ({}) against predicted, misfit {:.3}",
                o.channel, o.misfit
            ),
            "frequency (Hz)",
            "acceleration PSD ((m/s²)²/Hz)",
            &[
                series(
                    format!("measured, {}", o.channel),
                    &o.measured_psd,
                    Style::Line,
                ),
                series(
                    format!("predicted, {}", report.model),
                    &o.predicted_psd,
                    Style::Dashed,
                ),
            ],
        )?;
        write_file(dir, &format!("compare_{name}.svg"), chart.as_bytes())?;
    }
    Ok(())
}
