//! `railride compare --measured FILE`: a measured record against the model's prediction at the
//! same speed on a given track ([`crate::study::compare`]): the record, how its columns are
//! matched and the band compared.

use std::path::Path;

use super::Command;
use super::args::{ModelArgs, OutputArgs, RunArgs};
use super::records::MeasuredArgs;
use crate::failure::Failure;
use crate::study::compare::{self, CompareReport};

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

impl Command for Args {
    type Report = CompareReport;

    fn output(&self) -> &OutputArgs {
        &self.output
    }

    fn model(&self) -> Option<&ModelArgs> {
        Some(&self.model)
    }

    fn inputs(&self) -> Vec<&Path> {
        vec![&self.measured.measured]
    }

    fn run(&self) -> Result<CompareReport, Failure> {
        let point = self.run.point(&self.model)?;
        let measured = self.measured.measured(point.info())?;
        compare::compare(&point, &measured)
    }
}
