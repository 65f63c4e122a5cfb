//! How a measured record is read and compared, the option groups `measured`, `compare`, `fit`
//! and `report` share: the columns, rate, units and window of the file (read by
//! [`railride::record`]), the place whose outputs its x/y/z columns are, and the band and Welch
//! segment of the comparison; and the file read into a study's [`Measured`] record.

use std::path::{Path, PathBuf};

use railride::record::{self, Column, ReadSettings, Record, Units};
use railride::runtime::ModelInfo;
use railride::runtime::calibrate::COMPARED_BAND;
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

/// The record `file` read as `read` says, its channels matched to the outputs of `info` and
/// their spectra taken ([`Measured::of`]).
pub fn measured(
    file: &Path,
    read: &ReadArgs,
    place: Option<&str>,
    band: (f64, Option<f64>),
    segment: f64,
    info: &ModelInfo,
) -> Result<Measured, Failure> {
    let record = read.read(file, info)?;
    Measured::of(
        &record,
        &file.display().to_string(),
        place,
        band,
        segment,
        info,
    )
}
