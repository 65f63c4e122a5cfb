//! `railride sensitivity`: the paper's Section 4 study ([`crate::study::sensitivity`]): which
//! parameters (`--params`, a `--group` of the model file, or every group), by which steps.

use super::Command;
use super::args::{AnalysisArgs, ModelArgs, OutputArgs};
use crate::failure::Failure;
use crate::study::sensitivity::{self, Selection, SensitivityReport};

#[derive(clap::Args)]
pub struct Args {
    /// Parameters to vary, comma-separated (default: every group of the model file).
    #[arg(long, value_delimiter = ',', conflicts_with = "group")]
    params: Vec<String>,
    /// One parameter group of the model file (`railride models` lists them).
    #[arg(long)]
    group: Option<String>,
    /// Relative steps in percent, comma-separated, each above −100 and at most 1000.
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        default_value = "-20,-10,0,10,20",
        value_parser = step_percent
    )]
    steps: Vec<f64>,
    #[command(flatten)]
    analysis: AnalysisArgs,
}

fn step_percent(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v > -100.0 && v <= 1000.0 => Ok(v),
        Ok(v) => Err(format!(
            "a step must be above -100 % and at most 1000 %, not {v}"
        )),
        Err(_) => Err(format!("`{text}` is not a percentage")),
    }
}

impl Command for Args {
    type Report = SensitivityReport;

    fn output(&self) -> &OutputArgs {
        &self.analysis.output
    }

    fn model(&self) -> Option<&ModelArgs> {
        Some(&self.analysis.model)
    }

    fn run(&self) -> Result<SensitivityReport, Failure> {
        let a = &self.analysis;
        let point = a.run.point(&a.model)?;
        let frequencies = a.grid.frequencies(sensitivity::BAND)?;
        let selection = match (&self.group, self.params.is_empty()) {
            (Some(group), _) => Selection::Group(group.clone()),
            (None, false) => Selection::Parameters(self.params.clone()),
            (None, true) => Selection::Everything,
        };
        let parameters = sensitivity::parameters(point.info(), &selection)?;
        let steps: Vec<f64> = self.steps.iter().map(|s| s / 100.0).collect();
        sensitivity::sensitivity(&point, parameters, &steps, frequencies, a.if_unstable())
    }
}
