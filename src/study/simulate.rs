//! The simulation study: a run of the vehicle over one seeded realisation of the track, in
//! time, as an accelerometer on the floor would record it; per output the rms of the record
//! beside the rms the PSD predicts, the ISO 2631-1 figures, Sperling's Wz, and per place the
//! EN 12299 mean comfort N_MV by the standard's method beside the ride's estimate.

use std::fmt;

use railride::runtime::comfort::Weighting;
use railride::runtime::signal::{SignalError, weighted};
use railride::runtime::simulate::{
    RunSettings, SimulatedRide, SimulatedRideError, TimeResponse, simulated_ride,
};
use railride::runtime::{Direction, ModelInfo, OperatingPoint, units};
use serde::Serialize;

use crate::along_car::{self, Station};
use crate::charts::{self, Series, Style};
use crate::deliver::{File, Report, csv_file, csv_writer};
use crate::failure::{Failure, analysis_failure, no_response};
use crate::parts::{
    ComfortJson, FiguresJson, Keyed, Spectrum, TrackJson, cc_chart, direction_word, do_not_respond,
    short, spectrum_files, write_bands, write_figures_heading,
};

/// The run of `point` that `settings` describe; `progress` hears the fraction done.
pub fn simulate(
    point: &OperatingPoint,
    settings: &RunSettings,
    progress: &mut dyn FnMut(f64),
) -> Result<SimulateReport, Failure> {
    let run = simulated_ride(point, settings, progress)
        // A vehicle that is not stable has no run to record: its response grows without
        // bound.
        .map_err(|e| match e {
            SimulatedRideError::NoResponse { .. } => no_response(e),
            // Too short a record is bad input.
            SimulatedRideError::Signal(
                SignalError::TooShort { .. } | SignalError::BadSegment { .. },
            ) => Failure::Usage(format!(
                "--duration {} s at --rate {} Hz: {e}; give a longer --duration",
                settings.duration, settings.rate
            )),
            e => analysis_failure(format!("simulation of {}", point.info().name), e, false),
        })?;
    Ok(SimulateReport::of(point, settings, run))
}

/// The report of `simulate`: its JSON (`--json`), its text and its files.
#[derive(Serialize)]
pub struct SimulateReport {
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
    /// The Hann segment of the record's Welch PSD, s: the one asked for, or the whole record
    /// where that is shorter.
    welch_segment_s: f64,
    /// The segment asked for, s, which the text names where the record was shorter.
    #[serde(skip)]
    segment_asked_s: f64,
    outputs: Keyed<OutputJson>,
    en12299: Keyed<ComfortJson>,
    /// The record's figures at each place along the car, front first (models whose outputs
    /// have positions); N_MV the standard method's mean over the blocks.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    along_car: Vec<Station>,
    /// The outputs that the track components that enter do not reach: exactly zero, so
    /// neither recorded nor judged.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    no_response: Vec<&'static str>,
    /// The record itself, which `--out` writes (acceleration.csv, charts).
    #[serde(skip)]
    record: TimeResponse,
    #[serde(skip)]
    info: &'static ModelInfo,
    /// The outputs recorded (all but `no_response`), in the model's order.
    #[serde(skip)]
    recorded: Vec<usize>,
}

#[derive(Serialize)]
struct OutputJson {
    #[serde(serialize_with = "direction_word")]
    direction: Direction,
    /// The rms the PSD predicts over the same band, m/s².
    rms_from_psd: f64,
    #[serde(flatten)]
    figures: FiguresJson,
}

impl SimulateReport {
    fn of(point: &OperatingPoint, settings: &RunSettings, run: SimulatedRide) -> SimulateReport {
        let info = point.info();
        let outputs: Vec<(String, OutputJson)> = info
            .outputs
            .iter()
            .zip(run.outputs)
            .filter_map(|(o, s)| {
                let s = s?;
                let value = OutputJson {
                    direction: o.direction,
                    rms_from_psd: s.rms_psd,
                    figures: FiguresJson::of(s.figures),
                };
                Some((o.name.to_string(), value))
            })
            .collect();
        let en12299: Vec<(String, ComfortJson)> = info
            .declarations
            .places
            .iter()
            .zip(&run.places)
            .filter_map(|(p, s)| {
                let s = s.as_ref()?;
                let mut comfort = ComfortJson::of(&s.blocks, "no longitudinal output: a_XP95 = 0");
                comfort.n_mv_estimate = Some(s.n_mv_estimate);
                Some((p.name.to_string(), comfort))
            })
            .collect();
        let silent = point.silent_outputs();
        let along_car = along_car::stations(
            info,
            &point.model().places(),
            |o| {
                let name = info.outputs[o].name;
                let (_, output) = outputs.iter().find(|(n, _)| n == name)?;
                Some((output.figures.sperling_wz, output.figures.a_w))
            },
            |place| {
                en12299
                    .iter()
                    .find(|(name, _)| name == place)
                    .map(|(_, c)| c.n_mv_mean)
            },
        );
        SimulateReport {
            model: info.name,
            speed_kmh: units::kmh_stated(point.speed()),
            track: TrackJson::of(point.track()),
            seed: run.seed,
            duration_s: settings.duration,
            rate_hz: run.rate,
            band_hz: [run.band.0, run.band.1],
            warm_up_s: run.warm_up,
            welch_segment_s: run.segment,
            segment_asked_s: settings.segment,
            outputs: Keyed(outputs),
            en12299: Keyed(en12299),
            along_car,
            no_response: point.output_names(silent),
            record: run.response,
            info,
            recorded: (0..info.outputs.len())
                .filter(|o| !silent.contains(o))
                .collect(),
        }
    }

    /// The record's Welch PSD and bands of every output.
    fn spectra(&self) -> Vec<Spectrum<'_>> {
        self.outputs
            .iter()
            .map(|(name, o)| o.figures.spectrum(name, o.direction))
            .collect()
    }
}

impl fmt::Display for SimulateReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{} at {:.1} km/h on {}: {:.0} s simulated at {} Hz, seed {}",
            self.model, self.speed_kmh, self.track.track, self.duration_s, self.rate_hz, self.seed
        )?;
        writeln!(f, "track: {}", self.track.track_description)?;
        writeln!(
            f,
            "realisation {:.1}–{:.1} Hz; warm-up from rest {:.1} s, discarded",
            self.band_hz[0], self.band_hz[1], self.warm_up_s
        )?;
        if self.welch_segment_s < self.segment_asked_s {
            writeln!(
                f,
                "Welch segment {} s, the whole record (--segment {} s is longer than it)",
                short(self.welch_segment_s),
                short(self.segment_asked_s)
            )?;
        }
        writeln!(f)?;
        write_figures_heading(
            f,
            [
                &format!("{:<24} {:>10} {:>10}", "output", "rms", "rms (PSD)"),
                &format!("{:<24} {:>10} {:>10}", "", "m/s²", "m/s²"),
            ],
        )?;
        for (name, o) in self.outputs.iter() {
            let lead = format!(
                "{name:<24} {:>10.4} {:>10.4}",
                o.figures.rms, o.rms_from_psd
            );
            o.figures.write_row(f, &lead)?;
        }
        write_bands(f, &self.spectra())?;
        if !self.en12299.is_empty() {
            writeln!(
                f,
                "\nEN 12299 mean comfort N_MV (standard method: 95th percentiles of 5-s rms, Wd lateral, Wb vertical, no longitudinal output so a_XP95 = 0)"
            )?;
            for (place, p) in self.en12299.iter() {
                let whole = if p.complete {
                    ""
                } else {
                    " (record shorter than 5 minutes: one value over all of it, not the standard's figure)"
                };
                writeln!(
                    f,
                    "{place:<16} per block {}, mean {:.3}{whole}; ride's estimate from the PSD {:.3}",
                    p.blocks(),
                    p.n_mv_mean,
                    p.n_mv_estimate.unwrap_or_default()
                )?;
            }
        }
        along_car::write_table(
            f,
            "Comfort along the car, of the record",
            "N_MV",
            &self.along_car,
        )?;
        if !self.no_response.is_empty() {
            writeln!(
                f,
                "\nnote: {} to the track components that enter ({}): their records are exactly zero, neither written nor judged.",
                do_not_respond(&self.no_response),
                self.track.components.join(", ")
            )?;
        }
        Ok(())
    }
}

impl Report for SimulateReport {
    /// acceleration.csv (time_s, one column per output), the spectra's files, an acceleration
    /// chart per output and a cc(t) chart per place.
    fn files(&self) -> Result<Vec<File>, Failure> {
        let (info, r) = (self.info, &self.record);
        let samples = r.acceleration.first().map_or(0, Vec::len);
        let time = |n: usize| n as f64 / r.rate;
        let mut csv = csv_writer();
        let mut header = vec!["time_s".to_string()];
        header.extend(
            self.recorded
                .iter()
                .map(|&o| format!("{}_m_s2", info.outputs[o].name)),
        );
        csv.write_record(&header).map_err(anyhow::Error::from)?;
        for n in 0..samples {
            let mut row = vec![format!("{}", time(n))];
            row.extend(
                self.recorded
                    .iter()
                    .map(|&o| format!("{:e}", r.acceleration[o][n])),
            );
            csv.write_record(&row).map_err(anyhow::Error::from)?;
        }
        let mut files = vec![csv_file("acceleration.csv", csv)?];
        let frequencies = self
            .outputs
            .iter()
            .next()
            .map_or(&[][..], |(_, o)| &o.figures.psd.frequencies_hz);
        let title = |t: String| format!("{t} of the simulated record, seed {}", self.seed);
        files.extend(spectrum_files(frequencies, &self.spectra(), true, &title)?);
        files.extend(along_car::charts(&self.along_car, &title)?);
        for &o in &self.recorded {
            let output = &info.outputs[o];
            let series = [Series {
                label: output.name.to_string(),
                points: (0..samples)
                    .map(|n| (time(n), r.acceleration[o][n]))
                    .collect(),
                style: Style::Line,
            }];
            let chart = charts::linear(
                &format!("{} acceleration, seed {}", output.name, self.seed),
                "time (s)",
                "acceleration (m/s²)",
                &series,
            )?;
            files.push(File::new(
                format!("acceleration_{}.svg", output.name),
                chart,
            ));
        }
        for place in info.declarations.places {
            let mut channels = Vec::new();
            for &o in place.outputs.iter().filter(|o| self.recorded.contains(o)) {
                let output = &info.outputs[o];
                let weighting = match output.direction {
                    Direction::Vertical => Weighting::Wb,
                    Direction::Lateral => Weighting::Wd,
                };
                let w =
                    weighted(&r.acceleration[o], r.rate, weighting).map_err(anyhow::Error::from)?;
                channels.push((format!("cc {} ({})", output.name, weighting.as_str()), w));
            }
            if channels.is_empty() {
                continue;
            }
            let title = format!(
                "EN 12299 continuous comfort cc(t) at {}, seed {}",
                place.name, self.seed
            );
            let chart = cc_chart(&title, &channels, r.rate)?;
            files.push(File::new(format!("cc_{}.svg", place.name), chart));
        }
        Ok(files)
    }
}
