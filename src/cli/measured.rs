//! `railride measured FILE`: a measured acceleration record (a data logger's or a phone's text
//! export) read, made uniform, and analysed with the same code and figures as a simulated run:
//! per channel rms, ISO 2631-1 a_w, MTVV, VDV, crest factor, Sperling's Wz, the Welch PSD and
//! one-third-octave bands against the ISO 2631 8-hour boundary; EN 12299 cc(t) and N_MV from the
//! x, y and z channels.

use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};

use railride::runtime::comfort::Weighting;
use railride::runtime::measured::{self, Column, ReadSettings, Record, Units};
use railride::runtime::signal::{self, ChannelFigures, ComfortBlock, WELCH_SEGMENT};
use railride::runtime::{Direction, ModelInfo};
use serde::Serialize;

use super::ride::{Spectrum, write_bands, write_spectrum_files};
use super::simulate::{FiguresJson, cc_chart};
use super::{Failure, OutputArgs, definition, positive, write_file};

/// How to read a record: shared by `measured`, `compare` and `fit`.
#[derive(clap::Args)]
pub struct ReadArgs {
    /// The columns in order, comma-separated: time (s), dt_ms (ms since the previous sample),
    /// x (longitudinal), y (lateral), z (vertical), a model output's name, or - (ignored)
    /// [default: the names of the header line].
    #[arg(long, value_name = "SPEC")]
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
        let text = std::fs::read_to_string(file)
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
        measured::read(&text, &file.display().to_string(), &settings)
            .map_err(|e| Failure::Usage(e.to_string()))
    }
}

#[derive(clap::Args)]
pub struct Args {
    /// The record: a text file of accelerations (see --columns).
    #[arg(value_name = "FILE")]
    file: PathBuf,
    #[command(flatten)]
    read: ReadArgs,
    /// The model whose output names the columns may carry (see `railride models`).
    #[arg(long, default_value = "rajdhani37")]
    model: String,
    /// Length of the Welch PSD's Hann segments, s (50 % overlap; the resolution is 1/S Hz).
    #[arg(long, value_name = "S", default_value_t = WELCH_SEGMENT, value_parser = positive,
          allow_negative_numbers = true)]
    segment: f64,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: &Args) -> Result<(), Failure> {
    let info = &definition(&args.model)?.info;
    let dir = args.output.folder()?;
    let record = args.read.read(&args.file, info)?;
    let analysis = analyse(&record, info, args.segment)
        .map_err(|e| Failure::Run(anyhow::anyhow!("{}: {e}", args.file.display())))?;
    // The segment as used: no longer than the record.
    let samples = record.channels.first().map_or(0, |c| c.samples.len());
    let segment = ((args.segment * record.rate).round() as usize).min(samples) as f64 / record.rate;
    let report = MeasuredReport::of(&args.file, &record, &analysis, segment);
    if let Some(dir) = dir {
        write_files(dir, &record, &analysis)?;
    }
    args.output.print(&report)
}

/// The direction whose figures a channel takes: x and y horizontal (ISO 2631-1 Wd, Sperling's
/// and the 8-hour boundary's lateral curves), z vertical, an output its own.
pub fn direction(name: &str, info: &ModelInfo) -> Direction {
    match name {
        "z" => Direction::Vertical,
        "x" | "y" => Direction::Lateral,
        _ => info
            .outputs
            .iter()
            .find(|o| o.name == name)
            .map_or(Direction::Vertical, |o| o.direction),
    }
}

/// A record's figures: each channel's, and the EN 12299 mean comfort of its x, y, z channels.
pub struct Analysis {
    pub channels: Vec<(String, Direction, ChannelFigures)>,
    /// `None` without both a y and a z channel.
    pub comfort: Option<Vec<ComfortBlock>>,
    /// The mean comfort of each output place of the model whose lateral and vertical outputs
    /// are both channels of the record (a record of `simulate`'s, or named so).
    pub places: Vec<(&'static str, Vec<ComfortBlock>)>,
}

pub fn analyse(
    record: &Record,
    info: &ModelInfo,
    segment: f64,
) -> Result<Analysis, signal::SignalError> {
    let samples = record.channels.first().map_or(0, |c| c.samples.len());
    let segment = ((segment * record.rate).round() as usize).min(samples);
    let channels = record
        .channels
        .iter()
        .map(|c| {
            let d = direction(&c.name, info);
            signal::channel_figures(&c.samples, record.rate, d, segment)
                .map(|f| (c.name.clone(), d, f))
        })
        .collect::<Result<_, _>>()?;
    let weighted = |name: &str, weighting: Weighting| {
        record
            .channel(name)
            .map(|c| signal::weighted(&c.samples, record.rate, weighting))
            .transpose()
    };
    // A record shorter than one 5-s value has no mean comfort; the other figures stand.
    let short = |r: Result<Vec<ComfortBlock>, signal::SignalError>| match r {
        Err(signal::SignalError::TooShort { .. }) => Ok(None),
        r => r.map(Some),
    };
    let comfort = match (weighted("y", Weighting::Wd)?, weighted("z", Weighting::Wb)?) {
        (Some(y), Some(z)) => {
            let x = weighted("x", Weighting::Wd)?;
            short(signal::mean_comfort(x.as_deref(), &y, &z, record.rate))?
        }
        _ => None,
    };
    let mut places = Vec::new();
    for place in info.declarations.places {
        let of = |direction: Direction| {
            place
                .outputs
                .iter()
                .map(|&o| &info.outputs[o])
                .find(|o| o.direction == direction)
                .and_then(|o| record.channel(o.name))
        };
        if let (Some(y), Some(z)) = (of(Direction::Lateral), of(Direction::Vertical)) {
            let y = signal::weighted(&y.samples, record.rate, Weighting::Wd)?;
            let z = signal::weighted(&z.samples, record.rate, Weighting::Wb)?;
            if let Some(blocks) = short(signal::mean_comfort(None, &y, &z, record.rate))? {
                places.push((place.name, blocks));
            }
        }
    }
    Ok(Analysis {
        channels,
        comfort,
        places,
    })
}

/// The JSON of `measured --json`; its text form is the report `measured` prints.
#[derive(Serialize)]
struct MeasuredReport<'a> {
    file: String,
    rate_hz: f64,
    duration_s: f64,
    samples: usize,
    /// Whether the file's irregular steps were resampled to `rate_hz`.
    resampled: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    resampling: Option<ResamplingJson>,
    /// The rows that --skip-bad skipped, and the lines of the first ten.
    skipped_rows: usize,
    skipped_lines: Vec<usize>,
    /// The Hann segment of the Welch PSD, s.
    welch_segment_s: f64,
    channels: BTreeMap<String, ChannelJson<'a>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    en12299: Option<ComfortJson>,
    /// Per output place of the model whose lateral and vertical outputs are channels.
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    en12299_places: BTreeMap<&'static str, ComfortJson>,
    #[serde(skip)]
    spectra: Vec<Spectrum<'a>>,
}

#[derive(Serialize)]
struct ResamplingJson {
    /// The file's mean rate, Hz, and its largest step deviation as a fraction of the mean step.
    mean_rate_hz: f64,
    jitter: f64,
    /// The longest step of the file, s, bridged by the interpolation.
    longest_step_s: f64,
    anti_aliased: bool,
}

#[derive(Serialize)]
struct ChannelJson<'a> {
    direction: &'static str,
    /// The mean removed (gravity, sensor offset), m/s².
    offset: f64,
    #[serde(flatten)]
    figures: FiguresJson<'a>,
}

#[derive(Serialize)]
struct ComfortJson {
    n_mv: Vec<f64>,
    n_mv_mean: f64,
    /// False for a record shorter than 5 minutes, whose one value is not the standard's figure.
    complete: bool,
    /// The longitudinal term: the x channel's, or 0 without one.
    x: &'static str,
}

impl<'a> MeasuredReport<'a> {
    fn of(
        file: &Path,
        record: &Record,
        analysis: &'a Analysis,
        segment: f64,
    ) -> MeasuredReport<'a> {
        let offsets: BTreeMap<&str, f64> = record
            .channels
            .iter()
            .map(|c| (c.name.as_str(), c.offset))
            .collect();
        let channels = analysis
            .channels
            .iter()
            .map(|(name, d, c)| {
                (
                    name.clone(),
                    ChannelJson {
                        direction: d.word(),
                        offset: offsets[name.as_str()],
                        figures: FiguresJson::of(c),
                    },
                )
            })
            .collect();
        let comfort = |blocks: &[ComfortBlock], x: &'static str| ComfortJson {
            n_mv: blocks.iter().map(|b| b.n_mv).collect(),
            n_mv_mean: blocks.iter().map(|b| b.n_mv).sum::<f64>() / blocks.len() as f64,
            complete: blocks.iter().all(|b| b.complete),
            x,
        };
        let en12299 = analysis.comfort.as_ref().map(|blocks| {
            comfort(
                blocks,
                if record.channel("x").is_some() {
                    "the x channel, Wd"
                } else {
                    "no x channel: a_XP95 = 0"
                },
            )
        });
        let en12299_places = analysis
            .places
            .iter()
            .map(|(name, blocks)| (*name, comfort(blocks, "no longitudinal output: a_XP95 = 0")))
            .collect();
        MeasuredReport {
            file: file.display().to_string(),
            rate_hz: record.rate,
            duration_s: record.duration(),
            samples: record.channels.first().map_or(0, |c| c.samples.len()),
            resampled: record.resampled.is_some(),
            resampling: record.resampled.map(|r| ResamplingJson {
                mean_rate_hz: r.mean_rate,
                jitter: r.jitter,
                longest_step_s: r.longest_step,
                anti_aliased: r.anti_aliased,
            }),
            skipped_rows: record.skipped.len(),
            skipped_lines: record.skipped.iter().take(10).copied().collect(),
            welch_segment_s: segment,
            channels,
            en12299,
            en12299_places,
            spectra: spectra(analysis),
        }
    }
}

fn spectra(analysis: &Analysis) -> Vec<Spectrum<'_>> {
    analysis
        .channels
        .iter()
        .map(|(name, d, c)| Spectrum {
            name,
            direction: *d,
            psd: &c.psd,
            bands: &c.bands,
        })
        .collect()
}

impl fmt::Display for MeasuredReport<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{}: {} samples at {} Hz, {:.1} s",
            self.file, self.samples, self.rate_hz, self.duration_s
        )?;
        if let Some(r) = &self.resampling {
            writeln!(
                f,
                "resampled from irregular steps (mean rate {:.3} Hz, steps within ±{:.1} % of their mean) by cubic interpolation{}",
                r.mean_rate_hz,
                100.0 * r.jitter,
                if r.anti_aliased {
                    ", low-passed first"
                } else {
                    ""
                }
            )?;
            // A pause of several steps is bridged by a smooth curve that was never measured.
            if r.longest_step_s > 5.0 / r.mean_rate_hz {
                writeln!(
                    f,
                    "warning: the longest step is {:.3} s ({:.0} mean steps): a pause in the record, bridged by interpolation; cut it out with --start/--end",
                    r.longest_step_s,
                    r.longest_step_s * r.mean_rate_hz
                )?;
            }
        }
        if self.skipped_rows > 0 {
            let lines: Vec<String> = self.skipped_lines.iter().map(|l| l.to_string()).collect();
            writeln!(
                f,
                "skipped {} bad rows (--skip-bad), at lines {}{}",
                self.skipped_rows,
                lines.join(", "),
                if self.skipped_rows > 10 { ", …" } else { "" }
            )?;
        }
        writeln!(
            f,
            "\n{:<24} {:>9} {:>10} {:>4} {:>9} {:>9} {:>10} {:>6} {:>6}",
            "channel", "offset", "rms", "W", "a_w", "MTVV", "VDV", "crest", "Wz"
        )?;
        writeln!(
            f,
            "{:<24} {:>9} {:>10} {:>4} {:>9} {:>9} {:>10} {:>6} {:>6}",
            "", "m/s²", "m/s²", "", "m/s²", "m/s²", "m/s^1.75", "", ""
        )?;
        for (name, c) in &self.channels {
            writeln!(
                f,
                "{name:<24} {:>9.4} {:>10.4} {:>4} {:>9.4} {:>9.4} {:>10.4} {:>6.2} {:>6.2}",
                c.offset,
                c.figures.rms,
                c.figures.weighting,
                c.figures.a_w,
                c.figures.mtvv,
                c.figures.vdv,
                c.figures.crest_factor,
                c.figures.sperling_wz
            )?;
        }
        write_bands(f, &self.spectra)?;
        match &self.en12299 {
            Some(c) => {
                let blocks: Vec<String> = c.n_mv.iter().map(|v| format!("{v:.3}")).collect();
                writeln!(
                    f,
                    "\nEN 12299 mean comfort N_MV (standard method: 95th percentiles of 5-s rms, Wd x and y, Wb z; {}): per block {}, mean {:.3}{}",
                    c.x,
                    blocks.join(", "),
                    c.n_mv_mean,
                    if c.complete {
                        ""
                    } else {
                        " (record shorter than 5 minutes: one value over all of it, not the standard's figure)"
                    }
                )
            }
            None if self.en12299_places.is_empty() => writeln!(
                f,
                "\nEN 12299 mean comfort: needs a y and a z channel (x optional), or a place's lateral and vertical outputs."
            ),
            None => Ok(()),
        }?;
        if !self.en12299_places.is_empty() {
            writeln!(
                f,
                "\nEN 12299 mean comfort N_MV per output place (standard method, Wd lateral, Wb vertical, no longitudinal output so a_XP95 = 0)"
            )?;
        }
        for (place, c) in &self.en12299_places {
            let blocks: Vec<String> = c.n_mv.iter().map(|v| format!("{v:.3}")).collect();
            writeln!(
                f,
                "{place:<16} per block {}, mean {:.3}{}",
                blocks.join(", "),
                c.n_mv_mean,
                if c.complete {
                    ""
                } else {
                    " (record shorter than 5 minutes: not the standard's figure)"
                }
            )?;
        }
        Ok(())
    }
}

/// psd.csv, bands.csv, the PSD and band charts, and cc.svg where there is a mean comfort.
fn write_files(dir: &Path, record: &Record, analysis: &Analysis) -> Result<(), Failure> {
    let frequencies = analysis
        .channels
        .first()
        .map_or(&[][..], |(_, _, c)| &c.frequencies);
    let title = |t: String| format!("{t} of the measured record");
    write_spectrum_files(dir, frequencies, &spectra(analysis), true, &title)?;
    if analysis.comfort.is_some() {
        let mut channels = Vec::new();
        for (name, weighting) in [
            ("x", Weighting::Wd),
            ("y", Weighting::Wd),
            ("z", Weighting::Wb),
        ] {
            if let Some(c) = record.channel(name) {
                let w = signal::weighted(&c.samples, record.rate, weighting)
                    .map_err(anyhow::Error::from)?;
                channels.push((format!("cc {name} ({})", weighting.as_str()), w));
            }
        }
        let chart = cc_chart(
            "EN 12299 continuous comfort cc(t) of the measured record",
            &channels,
            record.rate,
        )?;
        write_file(dir, "cc.svg", chart.as_bytes())?;
    }
    Ok(())
}
