//! The comparison study: a measured record against the model's prediction at the same speed on
//! a given track. Per matched output the measured Welch PSD and the predicted PSD seen through
//! the same Welch window at the same frequencies, their one-third-octave band rms side by side
//! with the ratio, and one misfit figure: the rms of log10 of the PSD ratio over the band.

use std::fmt;

use anyhow::Context;
use railride::runtime::bands::SampledPsd;
use railride::runtime::calibrate::{
    ADEQUATE, CalibrationError, log_misfit, log10_welch_scatter, predicted_welch_psd,
};
use railride::runtime::comfort::{BandValue, band_values};
use railride::runtime::{OperatingPoint, units};
use serde::Serialize;

use crate::charts::{self, Series, Style};
use crate::deliver::{File, Report, csv_file, csv_writer};
use crate::failure::{Failure, analysis_failure, no_response};
use crate::parts::{Keyed, TrackJson};
use crate::study::Measured;

/// `measured` against the prediction at `point`.
pub fn compare(point: &OperatingPoint, measured: &Measured) -> Result<CompareReport, Failure> {
    let info = point.info();
    let spectra = &measured.spectra;
    let predicted = predicted_welch_psd(
        point,
        &spectra.outputs,
        &spectra.frequencies,
        &spectra.window,
    )
    .map_err(|e| match e {
        CalibrationError::LowBand { .. } => Failure::Usage(format!("--fmin: {e}")),
        CalibrationError::NoResponse { .. } => no_response(e),
        e => analysis_failure(format!("prediction of {}", info.name), e, false),
    })?;
    CompareReport::of(point, measured, &predicted)
}

/// The report of `compare`: its JSON (`--json`), its text and its files.
#[derive(Serialize)]
pub struct CompareReport {
    pub model: &'static str,
    pub speed_kmh: f64,
    #[serde(flatten)]
    pub track: TrackJson,
    pub measured: String,
    pub fmin_hz: f64,
    pub fmax_hz: f64,
    /// The record's length, s, and the Welch segment of its PSD, s.
    pub duration_s: f64,
    pub welch_segment_s: f64,
    pub outputs: Keyed<OutputCompare>,
    /// The misfit that the record's own scatter leaves where the model explains it: the rms of
    /// log10 of a Welch estimate of `degrees_of_freedom` against the PSD it estimates.
    pub expected_misfit: f64,
    pub degrees_of_freedom: f64,
    /// Whether every output's misfit is within [`ADEQUATE`] times `expected_misfit`: the model
    /// explains the record (as `fit` judges its fit).
    pub adequate: bool,
    /// The record's channels that are outputs but do not move (every sample equal), left out.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub dead_channels: Vec<String>,
}

#[derive(Serialize)]
pub struct OutputCompare {
    /// The record's column.
    pub channel: String,
    pub direction: &'static str,
    /// rms of log10(measured/predicted PSD) over the band.
    pub misfit: f64,
    /// Whether `misfit` is within [`ADEQUATE`] times the record's `expected_misfit`.
    pub adequate: bool,
    /// rms over the band, m/s².
    pub rms_measured: f64,
    pub rms_predicted: f64,
    pub frequencies_hz: Vec<f64>,
    pub measured_psd: Vec<f64>,
    pub predicted_psd: Vec<f64>,
    pub bands: Vec<BandCompare>,
}

#[derive(Serialize)]
pub struct BandCompare {
    pub fc_hz: f64,
    pub nominal_hz: &'static str,
    /// m/s², over the part of the band inside --fmin–--fmax; absent outside.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub measured: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub predicted: Option<f64>,
    /// measured / predicted.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ratio: Option<f64>,
}

impl CompareReport {
    /// The outputs whose misfit the record's scatter does not explain.
    pub fn unexplained(&self) -> Vec<&str> {
        self.outputs
            .iter()
            .filter(|(_, o)| !o.adequate)
            .map(|(name, _)| name)
            .collect()
    }

    fn of(
        point: &OperatingPoint,
        record: &Measured,
        predicted: &[Vec<f64>],
    ) -> Result<CompareReport, Failure> {
        let info = point.info();
        let spectra = &record.spectra;
        let f = &spectra.frequencies;
        let (bias, scatter) = log10_welch_scatter(spectra.degrees_of_freedom.max(1.0));
        let expected_misfit = bias.hypot(scatter);
        let mut outputs = Vec::new();
        for (((channel, o), measured), predicted) in record
            .channels
            .iter()
            .zip(&spectra.outputs)
            .zip(&spectra.psd)
            .zip(predicted)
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
            outputs.push((
                output.name.to_string(),
                OutputCompare {
                    channel: channel.clone(),
                    direction: output.direction.word(),
                    misfit,
                    adequate: misfit <= ADEQUATE * expected_misfit,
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
            ));
        }
        Ok(CompareReport {
            model: info.name,
            speed_kmh: units::kmh_stated(point.speed()),
            track: TrackJson::of(point.track()),
            measured: record.file.clone(),
            fmin_hz: spectra.band.0,
            fmax_hz: spectra.band.1,
            duration_s: spectra.duration,
            welch_segment_s: spectra.segment,
            adequate: outputs.iter().all(|(_, o)| o.adequate),
            outputs: Keyed(outputs),
            expected_misfit,
            degrees_of_freedom: spectra.degrees_of_freedom,
            dead_channels: record.dead.clone(),
        })
    }
}

impl fmt::Display for CompareReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{} against {} at {:.1} km/h on {}, {}–{} Hz (Welch segments of {:.3} s)\n",
            self.measured,
            self.model,
            self.speed_kmh,
            self.track.short(),
            self.fmin_hz,
            self.fmax_hz,
            self.welch_segment_s
        )?;
        if !self.dead_channels.is_empty() {
            writeln!(
                f,
                "warning: channel(s) {} do not move (every sample equal): left out, the others compared\n",
                self.dead_channels.join(", ")
            )?;
        }
        writeln!(
            f,
            "{:<24} {:<24} {:>9} {:>10} {:>12} {:>12}",
            "output", "column", "misfit", "explained", "rms meas.", "rms pred."
        )?;
        writeln!(
            f,
            "{:<24} {:<24} {:>9} {:>10} {:>12} {:>12}",
            "", "", "log10", "", "m/s²", "m/s²"
        )?;
        for (name, o) in self.outputs.iter() {
            writeln!(
                f,
                "{name:<24} {:<24} {:>9.3} {:>10} {:>12.4} {:>12.4}",
                o.channel,
                o.misfit,
                if o.adequate { "yes" } else { "no" },
                o.rms_measured,
                o.rms_predicted
            )?;
        }
        let verdict = if self.adequate {
            "the model explains the record".to_string()
        } else {
            format!(
                "the model does not explain the record at {} (misfit above {ADEQUATE} times that)",
                self.unexplained().join(", ")
            )
        };
        writeln!(
            f,
            "\nA model that explains the record leaves the misfit its scatter gives, {:.3} ({:.3} degrees of freedom per bin): {verdict}.",
            self.expected_misfit, self.degrees_of_freedom
        )?;
        writeln!(
            f,
            "\nOne-third-octave band rms, m/s², measured / predicted (ratio):"
        )?;
        write!(f, "  {:>6}", "fc Hz")?;
        for (name, _) in self.outputs.iter() {
            write!(f, "  {name:>30}")?;
        }
        writeln!(f)?;
        let Some((_, first)) = self.outputs.iter().next() else {
            return Ok(());
        };
        for (b, band) in first.bands.iter().enumerate() {
            if self.outputs.iter().all(|(_, o)| o.bands[b].ratio.is_none()) {
                continue;
            }
            write!(f, "  {:>6}", band.nominal_hz)?;
            for (_, o) in self.outputs.iter() {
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

impl Report for CompareReport {
    /// compare.csv (the two PSDs of every output), compare_bands.csv, compare_OUTPUT.svg.
    fn files(&self) -> Result<Vec<File>, Failure> {
        compare_files(self)
    }
}

fn compare_files(report: &CompareReport) -> Result<Vec<File>, Failure> {
    let mut w = csv_writer();
    let mut header = vec!["frequency_hz".to_string()];
    for (name, _) in report.outputs.iter() {
        header.push(format!("{name}_measured_psd_m2s4_per_hz"));
        header.push(format!("{name}_predicted_psd_m2s4_per_hz"));
    }
    w.write_record(&header).context("compare.csv")?;
    let f = report
        .outputs
        .iter()
        .next()
        .map_or(&[][..], |(_, o)| &o.frequencies_hz);
    for (i, freq) in f.iter().enumerate() {
        let mut row = vec![freq.to_string()];
        for (_, o) in report.outputs.iter() {
            row.push(format!("{:e}", o.measured_psd[i]));
            row.push(format!("{:e}", o.predicted_psd[i]));
        }
        w.write_record(&row).context("compare.csv")?;
    }
    let mut files = vec![csv_file("compare.csv", w)?];
    let mut w = csv_writer();
    w.write_record([
        "output",
        "fc_hz",
        "nominal_hz",
        "measured_m_s2",
        "predicted_m_s2",
        "ratio",
    ])
    .context("compare_bands.csv")?;
    for (name, o) in report.outputs.iter() {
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
    files.push(csv_file("compare_bands.csv", w)?);
    for (name, o) in report.outputs.iter() {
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
        files.push(File::new(format!("compare_{name}.svg"), chart));
    }
    Ok(files)
}
