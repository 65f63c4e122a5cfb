//! `railride simulate`: a run in time over one seeded realisation of the track
//! ([`crate::study::simulate`]): its length, seed, rate and Welch segment, checked before
//! anything is allocated.

use railride::runtime::signal::WELCH_SEGMENT;
use railride::runtime::simulate::RunSettings;

use super::Command;
use super::args::{ModelArgs, OutputArgs, RunArgs, positive};
use crate::failure::Failure;
use crate::progress::Progress;
use crate::study::simulate::{self, SimulateReport};

/// The most samples of a simulated record: 4·10⁷, 55 hours at 200 Hz, about 10 GB for
/// rajdhani37's outputs and inputs.
const MAX_SAMPLES: f64 = 4e7;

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

impl Command for Args {
    type Report = SimulateReport;

    fn output(&self) -> &OutputArgs {
        &self.output
    }

    fn model(&self) -> Option<&ModelArgs> {
        Some(&self.model)
    }

    fn run(&self) -> Result<SimulateReport, Failure> {
        if self.rate < 2.0 {
            return Err(Failure::Usage(format!(
                "--rate {} Hz: the record must hold the 0.5 Hz start of the track's band, so at least 2 Hz",
                self.rate
            )));
        }
        // Checked before anything is allocated: the record holds displacement, velocity and
        // acceleration of every output, and the realisation every input.
        let samples = self.duration * self.rate;
        if samples > MAX_SAMPLES {
            return Err(Failure::Usage(format!(
                "--duration {} s at --rate {} Hz is {samples:.3e} samples: at most {MAX_SAMPLES:.0e} a record (for example {:.0} s at {} Hz)",
                self.duration,
                self.rate,
                MAX_SAMPLES / self.rate,
                self.rate
            )));
        }
        let point = self.run.point(&self.model)?;
        let settings = RunSettings {
            duration: self.duration,
            seed: self.seed,
            rate: self.rate,
            segment: self.segment,
        };
        let progress = Progress::new("simulating");
        let report = simulate::simulate(&point, &settings, &mut |done| progress.update(done));
        drop(progress);
        report
    }
}
