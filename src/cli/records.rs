//! How a measured record is read and compared, the option groups `measured`, `compare`, `fit`
//! and `report` share: the columns, rate, units and window of the file (read by
//! [`railride::record`]), the place whose outputs its x/y/z columns are, and the band and Welch
//! segment of the comparison; and how they become a study's [`Measured`] record.

use std::path::{Path, PathBuf};

use railride::record::{self, Column, ReadSettings, Record, Units};
use railride::runtime::ModelInfo;
use railride::runtime::calibrate::{self, BandChoiceError, COMPARED_BAND};
use railride::runtime::channels;
use railride::runtime::signal::WELCH_SEGMENT;

use crate::cli::args::positive;
use crate::failure::Failure;
use crate::study::Measured;

/// How to read a record: shared by `measured`, `compare` and `fit`.
#[derive(clap::Args, Default)]
pub struct ReadArgs {
    /// The columns in order, comma-separated: time (s), dt_ms (ms since the previous sample),
    /// x (longitudinal), y (lateral), z (vertical), a model output's name, or - (ignored)
    /// [default: the names of the header line].
    #[arg(long, value_name = "SPEC", allow_hyphen_values = true)]
    pub columns: Option<String>,
    /// The sampling rate, Hz: required without a time column; with one, the rate to resample
    /// to [default: the file's, 1/median step rounded to the hertz].
    #[arg(long, value_name = "HZ", value_parser = positive, allow_negative_numbers = true)]
    pub rate: Option<f64>,
    /// The unit of the accelerations: m/s2, g or mm/s2.
    #[arg(long, value_name = "UNIT", default_value = "m/s2")]
    pub units: Units,
    /// Keep the record from this time on, s (the file's times; from 0 without a time column).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub start: Option<f64>,
    /// Keep the record up to this time, s.
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub end: Option<f64>,
    /// Skip the rows that cannot be read (a bad number, a missing value, a NaN, a time that does
    /// not increase) and say how many, instead of stopping at the first.
    #[arg(long)]
    pub skip_bad: bool,
}

impl ReadArgs {
    /// Reads `file`, whose columns may name the outputs of `info`. A file that cannot be read
    /// or holds a bad row is bad input: a one-line error naming the file and line, exit code 2.
    pub fn read(&self, file: &Path, info: &ModelInfo) -> Result<Record, Failure> {
        let outputs: Vec<String> = info.outputs.iter().map(|o| o.name.to_string()).collect();
        let columns = match &self.columns {
            None => None,
            Some(spec) => Some(
                spec.split(',')
                    .map(|name| {
                        Column::named(name, &outputs).ok_or_else(|| {
                            Failure::Usage(format!(
                                "--columns: `{}` is not a column: time, dt_ms, x, y, z, an output of {} ({}), or -",
                                name.trim(),
                                info.name,
                                outputs.join(", ")
                            ))
                        })
                    })
                    .collect::<Result<Vec<_>, _>>()?,
            ),
        };
        if let (Some(start), Some(end)) = (self.start, self.end)
            && start >= end
        {
            return Err(Failure::Usage(format!(
                "--start {start} s is not before --end {end} s"
            )));
        }
        let bytes = std::fs::read(file)
            .map_err(|e| Failure::Usage(format!("cannot read {}: {e}", file.display())))?;
        let (text, encoding) = record::decode(bytes)
            .map_err(|e| Failure::Usage(format!("cannot read {}: {e}", file.display())))?;
        let settings = ReadSettings {
            columns,
            rate: self.rate,
            units: self.units,
            start: self.start,
            end: self.end,
            skip_bad: self.skip_bad,
            outputs,
        };
        let mut record = record::read(&text, &file.display().to_string(), &settings)
            .map_err(|e| Failure::Usage(e.to_string()))?;
        record.encoding = encoding;
        Ok(record)
    }
}

/// A measured record and how it is compared with the model: shared by `compare` and `fit`.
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
    #[arg(long, value_name = "HZ", default_value_t = COMPARED_BAND.0, value_parser = positive)]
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

impl MeasuredArgs {
    /// Reads the record, matches its channels to the outputs of `info`, and takes their Welch
    /// PSDs inside the band.
    pub fn measured(&self, info: &ModelInfo) -> Result<Measured, Failure> {
        measured(
            &self.measured,
            &self.read,
            self.place.as_deref(),
            (self.fmin, self.fmax),
            self.segment,
            info,
        )
    }
}

/// The record `file` read as `read` says, its channels matched to the outputs of `info` (x/y/z
/// to `place`'s, by default the model's first place) and their Welch PSDs in segments of
/// `segment` s inside the band from `band.0` to `band.1` (by default [`calibrate::compared_band`]'s).
pub fn measured(
    file: &Path,
    read: &ReadArgs,
    place: Option<&str>,
    band: (f64, Option<f64>),
    segment: f64,
    info: &ModelInfo,
) -> Result<Measured, Failure> {
    let record = read.read(file, info)?;
    let band = calibrate::compared_band(
        band.0,
        band.1,
        record.rate,
        record.resampled.map(|r| r.mean_rate),
    )
    .map_err(|e| match e {
        BandChoiceError::Reversed { fmin, fmax } => {
            Failure::Usage(format!("--fmin {fmin} Hz is not below --fmax {fmax} Hz"))
        }
        e => Failure::Usage(format!("--fmax {e}")),
    })?;
    let matched = matched(file, &record, place, info)?;
    let name = file.display();
    let mut channels = Vec::new();
    for (channel, o) in &matched {
        let samples = record
            .channel(channel)
            .ok_or_else(|| anyhow::anyhow!("{name}: no channel {channel}"))?;
        channels.push((samples.samples.as_slice(), *o));
    }
    let spectra =
        calibrate::measured_spectra(&channels, &record.pieces, record.rate, band, segment)
            .map_err(|e| match e {
                calibrate::SpectraError::Band { .. } => {
                    Failure::Usage(format!("--fmin/--fmax: {e}"))
                }
                e => Failure::Usage(format!("{name}: {e}")),
            })?;
    Ok(Measured {
        file: name.to_string(),
        channels: matched.into_iter().map(|(c, _)| c).collect(),
        spectra,
    })
}

/// Each channel that is an output, by name, or y/z of the place; an error naming what the
/// record and the model have where nothing matches.
fn matched(
    file: &Path,
    record: &Record,
    place: Option<&str>,
    info: &ModelInfo,
) -> Result<Vec<(String, usize)>, Failure> {
    let place = match place {
        Some(name) => Some(info.place(name).ok_or_else(|| {
            let known: Vec<&str> = info.declarations.places.iter().map(|p| p.name).collect();
            Failure::Usage(format!(
                "--place {name}: {} has the places {}",
                info.name,
                known.join(", ")
            ))
        })?),
        None => info.declarations.places.first(),
    };
    let mut matched: Vec<(String, usize)> = Vec::new();
    for channel in &record.channels {
        let Some(o) = channels::output_of(&channel.name, info, place) else {
            continue;
        };
        if let Some((other, _)) = matched.iter().find(|(_, m)| *m == o) {
            return Err(Failure::Usage(format!(
                "{}: columns {other} and {} are both output {}: keep one (the other as -)",
                file.display(),
                channel.name,
                info.outputs[o].name
            )));
        }
        matched.push((channel.name.clone(), o));
    }
    if matched.is_empty() {
        let names: Vec<&str> = record.channels.iter().map(|c| c.name.as_str()).collect();
        let outputs: Vec<&str> = info.outputs.iter().map(|o| o.name).collect();
        return Err(Failure::Usage(format!(
            "{}: no column ({}) is an output of {} ({}) or y/z of a place",
            file.display(),
            names.join(", "),
            info.name,
            outputs.join(", ")
        )));
    }
    Ok(matched)
}
