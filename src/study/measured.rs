//! The measured-record study: a record (a data logger's or a phone's, read and made uniform by
//! [`railride::record`]) analysed with the same code and figures as a simulated run: per
//! channel rms, ISO 2631-1 a_w, MTVV, VDV, crest factor, Sperling's Wz, the Welch PSD and
//! one-third-octave bands against the ISO 2631 8-hour boundary; EN 12299 cc(t) and N_MV from the
//! x, y and z channels.

use std::fmt;

use railride::record::Record;
use railride::runtime::Direction;
use railride::runtime::ModelInfo;
use railride::runtime::bands::SampledPsd;
use railride::runtime::calibrate::RESAMPLED;
use railride::runtime::channels::{self, Channel, RecordFigures};
use railride::runtime::comfort::{Weighting, sperling_weight};
use railride::runtime::signal::{self, ChannelFigures};
use serde::Serialize;

use crate::deliver::{File, Report};
use crate::failure::Failure;
use crate::parts::{
    ComfortJson, FiguresJson, Keyed, Spectrum, cc_chart, direction_word, short, spectrum_files,
    write_bands, write_figures_heading,
};

/// The figures of `record`, read from `file`, whose channels may be named after the outputs of
/// `info`, with Welch segments of `segment` s (at most the record's longest piece).
pub fn measured(
    record: Record,
    file: &str,
    info: &ModelInfo,
    segment: f64,
) -> Result<MeasuredReport, Failure> {
    // The segment as used: no longer than the record.
    let samples = ((segment * record.rate).round() as usize).min(record.longest_piece());
    let views: Vec<Channel> = record
        .channels
        .iter()
        .map(|c| Channel {
            name: &c.name,
            samples: &c.samples,
        })
        .collect();
    let figures = channels::analyse(&views, &record.pieces, record.rate, info, samples).map_err(
        |e| match e {
            // Too short a record is the input's, not a failed analysis.
            signal::SignalError::TooShort { .. } => Failure::Usage(format!(
                "{file}: {e}; give a longer record or a wider --start/--end"
            )),
            e => Failure::Run(anyhow::anyhow!("{file}: {e}")),
        },
    )?;
    let segment = samples as f64 / record.rate;
    Ok(MeasuredReport::of(file, record, figures, segment))
}

/// The report of `measured`: its JSON (`--json`), its text and its files.
#[derive(Serialize)]
pub struct MeasuredReport {
    file: String,
    rate_hz: f64,
    duration_s: f64,
    samples: usize,
    /// Whether the file's irregular steps were resampled to `rate_hz`.
    resampled: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    resampling: Option<ResamplingJson>,
    /// The gaps in the times (steps over 5 median steps), where the record is split: nothing
    /// is filled in, and `duration_s` is that of the samples that exist.
    gaps: Vec<GapJson>,
    /// The channels that do not move (every sample equal: a sensor not connected), left out.
    dead_channels: Vec<String>,
    /// The file's encoding where it is not UTF-8 (`UTF-16LE`, `UTF-16BE`, `Latin-1`).
    #[serde(skip_serializing_if = "Option::is_none")]
    encoding: Option<&'static str>,
    /// The rows that --skip-bad skipped, and the lines of the first ten.
    skipped_rows: usize,
    skipped_lines: Vec<usize>,
    /// The rows skipped because their time went back, where there are any.
    #[serde(skip_serializing_if = "Option::is_none")]
    time_went_back: Option<TimeWentBackJson>,
    /// The Hann segment of the Welch PSD, s.
    welch_segment_s: f64,
    channels: Keyed<ChannelJson>,
    #[serde(skip_serializing_if = "Option::is_none")]
    en12299: Option<ComfortJson>,
    /// Per output place of the model whose lateral and vertical outputs are channels.
    #[serde(skip_serializing_if = "Keyed::is_empty")]
    en12299_places: Keyed<ComfortJson>,
    /// The record itself, whose x, y, z channels `--out` charts (cc.svg).
    #[serde(skip)]
    record: Record,
}

#[derive(Serialize)]
struct ResamplingJson {
    /// The file's mean rate, Hz, and its largest step deviation as a fraction of the mean step.
    mean_rate_hz: f64,
    jitter: f64,
    /// The longest step inside a piece, s, bridged by the interpolation (a longer one is a gap).
    longest_step_s: f64,
    /// The highest frequency the resampling keeps, Hz (0.2 × the mean rate): the bands above
    /// it are left out.
    kept_up_to_hz: f64,
    anti_aliased: bool,
}

#[derive(Serialize)]
struct TimeWentBackJson {
    /// The first row whose time went back: its line, its time and the time before it, s.
    line: usize,
    time_s: f64,
    previous_s: f64,
    /// The rows skipped for it, of `of_rows` read (kept and skipped).
    rows: usize,
    of_rows: usize,
    /// Whether they are a tenth of the rows or more: records written one after the other.
    looks_concatenated: bool,
}

#[derive(Serialize)]
struct GapJson {
    /// The time of the last sample before the gap, s, and the gap's length, s.
    after_s: f64,
    length_s: f64,
}

#[derive(Serialize)]
struct ChannelJson {
    #[serde(serialize_with = "direction_word")]
    direction: Direction,
    /// The mean removed (gravity, sensor offset), m/s².
    offset: f64,
    /// For a resampled record: how much of the figures comes from above the band the
    /// resampling keeps.
    #[serde(skip_serializing_if = "Option::is_none")]
    above_kept_band: Option<AboveKept>,
    #[serde(flatten)]
    figures: FiguresJson,
}

/// The shares of a resampled channel's figures that come from above the band the resampling
/// keeps (where the cubic interpolation of jittered steps keeps less than 95 % of the PSD), from
/// its Welch PSD: what the figures carry attenuated, not as measured.
#[derive(Serialize)]
struct AboveKept {
    /// Of the mean square (the rms).
    mean_square: f64,
    /// Of the ISO 2631-1 weighted mean square (a_w; MTVV, VDV and the crest factor are of the
    /// same weighted signal).
    weighted: f64,
    /// Of the Sperling-weighted mean square that Wz is the 0.15th power of.
    sperling: f64,
}

impl AboveKept {
    /// The shares of `c` (in `direction`) above `kept` Hz; `None` for a PSD that cannot be
    /// integrated or is zero.
    fn of(c: &ChannelFigures, direction: Direction, kept: f64) -> Option<AboveKept> {
        let psd = SampledPsd::new(&c.frequencies, &c.psd).ok()?;
        let filter = c.weighting.filter();
        let share = |weight: &dyn Fn(f64) -> f64| {
            let whole = psd.weighted_integral(weight);
            let above = psd.weighted_integral(|f| if f > kept { weight(f) } else { 0.0 });
            (whole > 0.0).then(|| above / whole)
        };
        Some(AboveKept {
            mean_square: share(&|_| 1.0)?,
            weighted: share(&|f| filter.response(f).norm_sqr())?,
            sperling: share(&|f| sperling_weight(direction, f).powi(2))?,
        })
    }
}

impl MeasuredReport {
    fn of(file: &str, record: Record, figures: RecordFigures, segment: f64) -> MeasuredReport {
        let offset = |name: &str| record.channel(name).map_or(0.0, |c| c.offset);
        let kept = record.resampled.map(|r| RESAMPLED * r.mean_rate);
        let channels = figures
            .channels
            .into_iter()
            .map(|(name, direction, c)| {
                let above_kept_band = kept.and_then(|fmax| AboveKept::of(&c, direction, fmax));
                let mut figures = FiguresJson::of(c);
                if let Some(fmax) = kept {
                    figures.limit_bands(fmax);
                }
                let json = ChannelJson {
                    direction,
                    offset: offset(&name),
                    above_kept_band,
                    figures,
                };
                (name, json)
            })
            .collect();
        let x = if record.channel("x").is_some() {
            "the x channel, Wd"
        } else {
            "no x channel: a_XP95 = 0"
        };
        MeasuredReport {
            file: file.to_string(),
            rate_hz: record.rate,
            duration_s: record.duration(),
            samples: record.channels.first().map_or(0, |c| c.samples.len()),
            resampled: record.resampled.is_some(),
            resampling: record.resampled.map(|r| ResamplingJson {
                mean_rate_hz: r.mean_rate,
                jitter: r.jitter,
                longest_step_s: r.longest_step,
                kept_up_to_hz: RESAMPLED * r.mean_rate,
                anti_aliased: r.anti_aliased,
            }),
            dead_channels: figures.dead.clone(),
            encoding: record.encoding,
            gaps: record
                .gaps
                .iter()
                .map(|g| GapJson {
                    after_s: g.after,
                    length_s: g.length,
                })
                .collect(),
            skipped_rows: record.skipped.len(),
            skipped_lines: record.skipped.iter().take(10).copied().collect(),
            time_went_back: record.time_went_back.map(|t| TimeWentBackJson {
                line: t.line,
                time_s: t.time,
                previous_s: t.previous,
                rows: t.rows,
                of_rows: t.of_rows,
                looks_concatenated: t.looks_concatenated(),
            }),
            welch_segment_s: segment,
            channels: Keyed(channels),
            en12299: figures.comfort.map(|blocks| ComfortJson::of(&blocks, x)),
            en12299_places: Keyed(
                figures
                    .places
                    .iter()
                    .map(|(name, blocks)| {
                        let comfort = ComfortJson::of(blocks, "no longitudinal output: a_XP95 = 0");
                        (name.to_string(), comfort)
                    })
                    .collect(),
            ),
            record,
        }
    }

    fn spectra(&self) -> Vec<Spectrum<'_>> {
        self.channels
            .iter()
            .map(|(name, c)| c.figures.spectrum(name, c.direction))
            .collect()
    }
}

impl fmt::Display for MeasuredReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{}: {} samples at {} Hz, {:.1} s",
            self.file,
            self.samples,
            short(self.rate_hz),
            self.duration_s
        )?;
        if let Some(r) = &self.resampling {
            // Steps as even as a uniform record's: the rate was asked for, not found.
            let from = if r.jitter <= railride::record::UNIFORM {
                format!("from its uniform {} Hz", short(r.mean_rate_hz))
            } else {
                format!(
                    "from irregular steps (mean rate {:.3} Hz, steps within ±{:.1} % of their mean)",
                    r.mean_rate_hz,
                    100.0 * r.jitter
                )
            };
            writeln!(
                f,
                "resampled to {} Hz {from} by cubic interpolation{}; it keeps the PSD up to {:.1} Hz, so the bands above are left out",
                short(self.rate_hz),
                if r.anti_aliased {
                    ", low-passed first"
                } else {
                    ""
                },
                r.kept_up_to_hz
            )?;
            let shares: Vec<String> = self
                .channels
                .iter()
                .filter_map(|(name, c)| {
                    let a = c.above_kept_band.as_ref()?;
                    Some(format!(
                        "{name} {} of its mean square ({} weighted, {} Sperling-weighted)",
                        percent(a.mean_square),
                        percent(a.weighted),
                        percent(a.sperling)
                    ))
                })
                .collect();
            if !shares.is_empty() {
                writeln!(
                    f,
                    "above {:.1} Hz lie {}: the rms, a_w, MTVV, VDV, crest factor and Wz carry that part as the interpolation left it (attenuated), not as measured",
                    r.kept_up_to_hz,
                    shares.join("; ")
                )?;
            }
        }
        if let Some(encoding) = self.encoding {
            writeln!(f, "note: the file is not UTF-8: read as {encoding}")?;
        }
        if !self.dead_channels.is_empty() {
            writeln!(
                f,
                "warning: channel(s) {} do not move (every sample equal): left out, the others analysed",
                self.dead_channels.join(", ")
            )?;
        }
        if !self.gaps.is_empty() {
            let longest = self.gaps.iter().map(|g| g.length_s).fold(0.0, f64::max);
            writeln!(
                f,
                "the record has {} gap(s) (the longest {:.3} s): nothing is filled in; the figures are of the {:.1} s of samples that exist, each piece filtered on its own and the Welch segments inside the pieces",
                self.gaps.len(),
                longest,
                self.duration_s
            )?;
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
        if let Some(t) = &self.time_went_back
            && t.looks_concatenated
        {
            writeln!(
                f,
                "warning: {} of the {} rows read were skipped because their time goes back, from line {} on ({} s after {} s): the file looks like records written one after the other, and the figures are of the rows before line {} only; split the file, or choose a part with --start and --end",
                t.rows, t.of_rows, t.line, t.time_s, t.previous_s, t.line
            )?;
        }
        writeln!(f)?;
        write_figures_heading(
            f,
            [
                &format!("{:<24} {:>9} {:>10}", "channel", "offset", "rms"),
                &format!("{:<24} {:>9} {:>10}", "", "m/s²", "m/s²"),
            ],
        )?;
        for (name, c) in self.channels.iter() {
            let lead = format!("{name:<24} {:>9.4} {:>10.4}", c.offset, c.figures.rms);
            c.figures.write_row(f, &lead)?;
        }
        write_bands(f, &self.spectra())?;
        match &self.en12299 {
            Some(c) => writeln!(
                f,
                "\nEN 12299 mean comfort N_MV (standard method: 95th percentiles of 5-s rms, Wd x and y, Wb z; {}): per block {}, mean {:.3}{}",
                c.x,
                c.blocks(),
                c.n_mv_mean,
                if c.complete {
                    ""
                } else {
                    " (record shorter than 5 minutes: one value over all of it, not the standard's figure)"
                }
            ),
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
        for (place, c) in self.en12299_places.iter() {
            writeln!(
                f,
                "{place:<16} per block {}, mean {:.3}{}",
                c.blocks(),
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

impl Report for MeasuredReport {
    /// psd.csv, bands.csv, the PSD and band charts, and cc.svg where there is a mean comfort.
    fn files(&self) -> Result<Vec<File>, Failure> {
        let frequencies = self
            .channels
            .iter()
            .next()
            .map_or(&[][..], |(_, c)| &c.figures.psd.frequencies_hz);
        let title = |t: String| format!("{t} of the measured record");
        let mut files = spectrum_files(frequencies, &self.spectra(), true, &title)?;
        if self.en12299.is_some() {
            let record = &self.record;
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
            files.push(File::new("cc.svg", chart));
        }
        Ok(files)
    }
}

/// A share as the text gives it: `3.2 %`, `0.04 %`, `< 0.01 %`.
fn percent(share: f64) -> String {
    let p = 100.0 * share;
    if p >= 1.0 {
        format!("{p:.1} %")
    } else if p >= 0.01 {
        format!("{p:.2} %")
    } else {
        "< 0.01 %".to_string()
    }
}
