//! `railride simulate`: a run of the vehicle over one seeded realisation of the track, in time,
//! as an accelerometer on the floor would record it; per output the rms of the record beside
//! the rms the PSD predicts, the ISO 2631-1 figures, Sperling's Wz, and per place the EN 12299
//! mean comfort N_MV by the standard's method beside `ride`'s estimate.

use std::collections::BTreeMap;
use std::fmt;
use std::path::Path;

use railride::runtime::ModelInfo;
use railride::runtime::signal::{
    COMFORT_WINDOW, ChannelFigures, WELCH_SEGMENT, running_rms, weighted,
};
use railride::runtime::simulate::{RunSettings, SimulatedRide, SimulatedRideError, simulated_ride};
use railride::runtime::spectra::Track;
use serde::Serialize;

use super::ride::{BandJson, Spectrum, band_json, write_bands, write_spectrum_files};
use super::{
    Failure, KMH, ModelArgs, OutputArgs, RunArgs, TrackJson, analysis_failure, apply_speed,
    load_model, positive, write_file,
};
use crate::charts::{self, Series, Style};
use crate::progress::Progress;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    run: RunArgs,
    /// Length of the record, s, after a warm-up from rest that is discarded (its length is
    /// ln(10⁶) over the slowest mode's decay rate, printed).
    #[arg(long, value_name = "S", default_value_t = 300.0, value_parser = positive,
          allow_negative_numbers = true)]
    duration: f64,
    /// Seed of the track realisation: the same seed gives the same run.
    #[arg(long, value_name = "N", default_value_t = 1)]
    seed: u64,
    /// Rate of the recorded time histories, Hz; the track holds frequencies from 0.5 Hz to
    /// min(100 Hz, rate/2).
    #[arg(long, value_name = "HZ", default_value_t = 200.0, value_parser = positive,
          allow_negative_numbers = true)]
    rate: f64,
    /// Length of the Welch PSD's Hann segments, s (50 % overlap; the resolution is 1/S Hz), of
    /// the record's PSD, its one-third-octave bands and Sperling's Wz.
    #[arg(long, value_name = "S", default_value_t = WELCH_SEGMENT, value_parser = positive,
          allow_negative_numbers = true)]
    segment: f64,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: &Args) -> Result<(), Failure> {
    let mut model = load_model(&args.model)?;
    let speed = apply_speed(&mut model, &args.run.speed)?;
    if args.rate < 2.0 {
        return Err(Failure::Usage(format!(
            "--rate {} Hz: the record must hold the 0.5 Hz start of the track's band, so at least 2 Hz",
            args.rate
        )));
    }
    let dir = args.output.folder()?;
    let info = model.info();
    let settings = RunSettings {
        duration: args.duration,
        seed: args.seed,
        rate: args.rate,
        segment: args.segment,
    };
    let progress = Progress::new("simulating");
    let track = args.run.track()?;
    let run = simulated_ride(&model, speed, &track, &settings, &mut |done| {
        progress.update(done)
    })
    // A vehicle that is not stable has no run to record: its response grows without bound.
    .map_err(|e| match e {
        SimulatedRideError::NoResponse { .. } => Failure::Usage(e.to_string()),
        e => analysis_failure(format!("simulation of {}", info.name), e, false),
    })?;
    drop(progress);
    let report = SimulateReport::of(info, speed, &track, args, &run);
    if let Some(dir) = dir {
        write_files(dir, info, &run)?;
    }
    args.output.print(&report)
}

/// The JSON of `simulate --json`; its text form is the report `simulate` prints.
#[derive(Serialize)]
struct SimulateReport<'a> {
    model: &'static str,
    speed_kmh: f64,
    #[serde(flatten)]
    track: TrackJson,
    seed: u64,
    duration_s: f64,
    rate_hz: f64,
    /// The frequencies the track realisation holds, Hz.
    band_hz: [f64; 2],
    /// The discarded start from rest, s.
    warm_up_s: f64,
    /// The Hann segment of the record's Welch PSD, s.
    welch_segment_s: f64,
    outputs: BTreeMap<&'static str, OutputJson<'a>>,
    en12299: BTreeMap<&'static str, PlaceJson>,
    #[serde(skip)]
    spectra: Vec<Spectrum<'a>>,
}

#[derive(Serialize)]
struct OutputJson<'a> {
    direction: &'static str,
    /// The rms the PSD predicts over the same band, m/s².
    rms_from_psd: f64,
    #[serde(flatten)]
    figures: FiguresJson<'a>,
}

/// The figures of one record's channel, simulated or measured.
#[derive(Serialize)]
pub struct FiguresJson<'a> {
    /// The rms acceleration of the record, m/s².
    pub rms: f64,
    /// The ISO 2631-1 weighting of the following figures.
    pub weighting: &'static str,
    pub a_w: f64,
    pub mtvv: f64,
    /// m/s^1.75.
    pub vdv: f64,
    pub crest_factor: f64,
    pub sperling_wz: f64,
    /// The record's Welch PSD, (m/s²)²/Hz.
    pub psd: PsdJson<'a>,
    /// Its one-third-octave band rms against the ISO 2631 8-hour boundary.
    pub bands: Vec<BandJson>,
}

impl<'a> FiguresJson<'a> {
    pub fn of(c: &'a ChannelFigures) -> FiguresJson<'a> {
        FiguresJson {
            rms: c.rms,
            weighting: c.weighting.as_str(),
            a_w: c.weighted.a_w,
            mtvv: c.weighted.mtvv,
            vdv: c.weighted.vdv,
            crest_factor: c.weighted.crest_factor,
            sperling_wz: c.sperling_wz,
            psd: PsdJson {
                frequencies_hz: &c.frequencies,
                psd: &c.psd,
            },
            bands: band_json(&c.bands),
        }
    }
}

#[derive(Serialize)]
pub struct PsdJson<'a> {
    frequencies_hz: &'a [f64],
    psd: &'a [f64],
}

#[derive(Serialize)]
struct PlaceJson {
    /// N_MV of each 5-minute block (the standard method).
    n_mv: Vec<f64>,
    n_mv_mean: f64,
    /// Whether the blocks are whole 5-minute blocks; a shorter record gives one value over all
    /// of it, which is not the standard's figure.
    complete: bool,
    /// What the x (longitudinal) term is: the models have no longitudinal output.
    x: &'static str,
    /// `ride`'s estimate from the PSD over the same band.
    n_mv_estimate: f64,
}

impl<'a> SimulateReport<'a> {
    fn of(
        info: &ModelInfo,
        speed: f64,
        track: &Track,
        args: &Args,
        run: &'a SimulatedRide,
    ) -> SimulateReport<'a> {
        let outputs = info
            .outputs
            .iter()
            .zip(&run.outputs)
            .map(|(o, s)| {
                (
                    o.name,
                    OutputJson {
                        direction: o.direction.word(),
                        rms_from_psd: s.rms_psd,
                        figures: FiguresJson::of(&s.figures),
                    },
                )
            })
            .collect();
        let en12299 = info
            .declarations
            .places
            .iter()
            .zip(&run.places)
            .map(|(p, s)| {
                (
                    p.name,
                    PlaceJson {
                        n_mv: s.blocks.iter().map(|b| b.n_mv).collect(),
                        n_mv_mean: s.n_mv_mean,
                        complete: s.blocks.iter().all(|b| b.complete),
                        x: "no longitudinal output: a_XP95 = 0",
                        n_mv_estimate: s.n_mv_estimate,
                    },
                )
            })
            .collect();
        SimulateReport {
            model: info.name,
            speed_kmh: speed * KMH,
            track: TrackJson::of(track),
            seed: run.seed,
            duration_s: args.duration,
            rate_hz: run.rate,
            band_hz: [run.band.0, run.band.1],
            warm_up_s: run.warm_up,
            welch_segment_s: args.segment,
            outputs,
            en12299,
            spectra: spectra(info, run),
        }
    }
}

/// The record's Welch PSD and bands of every output.
fn spectra<'a>(info: &ModelInfo, run: &'a SimulatedRide) -> Vec<Spectrum<'a>> {
    info.outputs
        .iter()
        .zip(&run.outputs)
        .map(|(o, s)| Spectrum {
            name: o.name,
            direction: o.direction,
            psd: &s.figures.psd,
            bands: &s.figures.bands,
        })
        .collect()
}

impl fmt::Display for SimulateReport<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{} at {:.1} km/h on {}: {:.0} s simulated at {} Hz, seed {}",
            self.model, self.speed_kmh, self.track.track, self.duration_s, self.rate_hz, self.seed
        )?;
        writeln!(f, "track: {}", self.track.track_description)?;
        writeln!(
            f,
            "realisation {:.1}–{:.1} Hz; warm-up from rest {:.1} s, discarded\n",
            self.band_hz[0], self.band_hz[1], self.warm_up_s
        )?;
        writeln!(
            f,
            "{:<24} {:>10} {:>10} {:>4} {:>9} {:>9} {:>10} {:>6} {:>6}",
            "output", "rms", "rms (PSD)", "W", "a_w", "MTVV", "VDV", "crest", "Wz"
        )?;
        writeln!(
            f,
            "{:<24} {:>10} {:>10} {:>4} {:>9} {:>9} {:>10} {:>6} {:>6}",
            "", "m/s²", "m/s²", "", "m/s²", "m/s²", "m/s^1.75", "", ""
        )?;
        for (name, o) in &self.outputs {
            let c = &o.figures;
            writeln!(
                f,
                "{name:<24} {:>10.4} {:>10.4} {:>4} {:>9.4} {:>9.4} {:>10.4} {:>6.2} {:>6.2}",
                c.rms,
                o.rms_from_psd,
                c.weighting,
                c.a_w,
                c.mtvv,
                c.vdv,
                c.crest_factor,
                c.sperling_wz
            )?;
        }
        write_bands(f, &self.spectra)?;
        if !self.en12299.is_empty() {
            writeln!(
                f,
                "\nEN 12299 mean comfort N_MV (standard method: 95th percentiles of 5-s rms, Wd lateral, Wb vertical, no longitudinal output so a_XP95 = 0)"
            )?;
            for (place, p) in &self.en12299 {
                let blocks: Vec<String> = p.n_mv.iter().map(|v| format!("{v:.3}")).collect();
                let whole = if p.complete {
                    ""
                } else {
                    " (record shorter than 5 minutes: one value over all of it, not the standard's figure)"
                };
                writeln!(
                    f,
                    "{place:<16} per block {}, mean {:.3}{whole}; ride's estimate from the PSD {:.3}",
                    blocks.join(", "),
                    p.n_mv_mean,
                    p.n_mv_estimate
                )?;
            }
        }
        Ok(())
    }
}

/// acceleration.csv (time_s, one column per output), an acceleration chart per output and a
/// cc(t) chart per place.
fn write_files(dir: &Path, info: &ModelInfo, run: &SimulatedRide) -> Result<(), Failure> {
    let r = &run.response;
    let samples = r.acceleration.first().map_or(0, Vec::len);
    let time = |n: usize| n as f64 / r.rate;
    let mut csv = super::ride::csv_writer();
    let mut header = vec!["time_s".to_string()];
    header.extend(info.outputs.iter().map(|o| format!("{}_m_s2", o.name)));
    csv.write_record(&header).map_err(anyhow::Error::from)?;
    for n in 0..samples {
        let mut row = vec![format!("{}", time(n))];
        row.extend(r.acceleration.iter().map(|a| format!("{:e}", a[n])));
        csv.write_record(&row).map_err(anyhow::Error::from)?;
    }
    let bytes = csv.into_inner().map_err(|e| anyhow::anyhow!("{e}"))?;
    write_file(dir, "acceleration.csv", &bytes)?;
    let frequencies = run
        .outputs
        .first()
        .map_or(&[][..], |o| &o.figures.frequencies);
    let title = |t: String| format!("{t} of the simulated record, seed {}", run.seed);
    write_spectrum_files(dir, frequencies, &spectra(info, run), true, &title)?;
    for (o, output) in info.outputs.iter().enumerate() {
        let series = [Series {
            label: output.name.to_string(),
            points: (0..samples)
                .map(|n| (time(n), r.acceleration[o][n]))
                .collect(),
            style: Style::Line,
        }];
        let chart = charts::linear(
            &format!("{} acceleration, seed {}", output.name, run.seed),
            "time (s)",
            "acceleration (m/s²)",
            &series,
        )?;
        write_file(
            dir,
            &format!("acceleration_{}.svg", output.name),
            chart.as_bytes(),
        )?;
    }
    for place in info.declarations.places {
        let mut channels = Vec::new();
        for &o in place.outputs {
            let output = &info.outputs[o];
            let weighting = match output.direction {
                railride::runtime::Direction::Vertical => railride::runtime::comfort::Weighting::Wb,
                railride::runtime::Direction::Lateral => railride::runtime::comfort::Weighting::Wd,
            };
            let w = weighted(&r.acceleration[o], r.rate, weighting).map_err(anyhow::Error::from)?;
            channels.push((format!("cc {} ({})", output.name, weighting.as_str()), w));
        }
        let chart = cc_chart(
            &format!(
                "EN 12299 continuous comfort cc(t) at {}, seed {}",
                place.name, run.seed
            ),
            &channels,
            r.rate,
        )?;
        write_file(dir, &format!("cc_{}.svg", place.name), chart.as_bytes())?;
    }
    Ok(())
}

/// The chart of cc(t), the 5-s running rms of each weighted record of `channels` (label,
/// samples at `rate` Hz), with the N_MV scale's limits where one direction alone reaches them.
pub fn cc_chart(
    title: &str,
    channels: &[(String, Vec<f64>)],
    rate: f64,
) -> Result<String, Failure> {
    let mut series = Vec::new();
    let mut end: f64 = 0.0;
    for (label, weighted) in channels {
        let cc = running_rms(weighted, rate, COMFORT_WINDOW).map_err(anyhow::Error::from)?;
        let start = COMFORT_WINDOW - 1.0 / rate;
        end = end.max(weighted.len() as f64 / rate);
        series.push(Series {
            label: label.clone(),
            points: cc
                .iter()
                .enumerate()
                .map(|(n, &v)| (start + n as f64 / rate, v))
                .collect(),
            style: Style::Line,
        });
    }
    // The N_MV scale, where one direction alone would reach it: N = 6·cc.
    for (n, below) in [
        (1.0, "very comfortable"),
        (2.0, "comfortable"),
        (4.0, "medium"),
        (5.0, "uncomfortable"),
    ] {
        series.push(Series {
            label: format!("6·cc = {n}: N_MV scale, {below} below"),
            points: vec![(0.0, n / 6.0), (end, n / 6.0)],
            style: Style::Dashed,
        });
    }
    Ok(charts::linear(
        title,
        "time (s)",
        "5-s rms of the weighted acceleration (m/s²)",
        &series,
    )?)
}
