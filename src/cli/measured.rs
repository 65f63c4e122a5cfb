//! `railride measured FILE`: a measured acceleration record read from text (a data logger's or
//! a phone's export, by [`railride::record`]) and analysed like a simulated one
//! ([`crate::study::measured`]).

use std::path::{Path, PathBuf};

use railride::runtime::signal::WELCH_SEGMENT;

use super::Command;
use super::args::{OutputArgs, definition, positive};
use super::records::ReadArgs;
use crate::failure::Failure;
use crate::study::measured::{self, MeasuredReport};

#[derive(clap::Args)]
pub struct Args {
    /// The record: a text file of accelerations (see --columns), in UTF-8, UTF-16 or Latin-1.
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

impl Command for Args {
    type Report = MeasuredReport;

    fn output(&self) -> &OutputArgs {
        &self.output
    }

    fn inputs(&self) -> Vec<&Path> {
        vec![&self.file]
    }

    fn run(&self) -> Result<MeasuredReport, Failure> {
        let info = &definition(&self.model)?.info;
        let record = self.read.read(&self.file, info)?;
        let file = self.file.display().to_string();
        measured::measured(record, &file, info, self.segment)
    }
}
