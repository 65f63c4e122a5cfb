//! `railride ride`: how does this vehicle ride at this speed on this track? The options of the
//! ride study ([`crate::study::ride`]): the model, speed, track and frequencies, and a fit whose
//! values and uncertainty to ride at.

use std::path::{Path, PathBuf};

use super::Command;
use super::args::{AnalysisArgs, ModelArgs, OutputArgs};
use crate::failure::Failure;
use crate::study::{fit, ride};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    analysis: AnalysisArgs,
    /// A `fit --out` result (its fit.json): ride at the fitted values, each rms and Wz with its
    /// standard error propagated from the fit's covariance through the exact derivatives.
    #[arg(long, value_name = "FIT.json")]
    parameters: Option<PathBuf>,
    /// With --parameters: apply a fit made at another speed, on another track or with other
    /// components anyway; the report names each difference.
    #[arg(long, requires = "parameters")]
    force: bool,
}

impl Command for Args {
    type Report = ride::RideReport;

    fn output(&self) -> &OutputArgs {
        &self.analysis.output
    }

    fn model(&self) -> Option<&ModelArgs> {
        Some(&self.analysis.model)
    }

    fn inputs(&self) -> Vec<&Path> {
        self.parameters.iter().map(|p| p.as_path()).collect()
    }

    fn run(&self) -> Result<ride::RideReport, Failure> {
        let args = &self.analysis;
        let point = args.run.point(&args.model)?;
        let frequencies = args.grid.frequencies(ride::BAND)?;
        match &self.parameters {
            Some(path) => {
                let fitted = fit::read(path, "--parameters")?;
                let file = path.display().to_string();
                ride::ride_at_fit(
                    &point,
                    &frequencies,
                    args.if_unstable(),
                    &fitted,
                    &file,
                    self.force,
                )
            }
            None => ride::ride(&point, &frequencies, args.if_unstable()),
        }
    }
}
