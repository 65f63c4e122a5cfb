//! `railride modes`: the eigenmodes of a model at one speed ([`crate::study::modes`]) or, with
//! `--speeds`, its critical speed over a scan ([`crate::study::critical_speed`]).

use std::fmt;

use serde::Serialize;

use super::Command;
use super::args::{ModelArgs, OutputArgs, SpeedArgs, Speeds};
use crate::deliver::{File, Report};
use crate::failure::Failure;
use crate::study::critical_speed::{self, CriticalReport};
use crate::study::modes::{self, ModesReport};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    speed: SpeedArgs,
    /// Find the critical speed: scan FROM to TO in steps of STEP (each in km/h, or with its unit:
    /// `10m/s:150m/s:0.5m/s`), bisect the first step into instability, then refine the crossing
    /// by Newton's method to rounding.
    #[arg(
        long,
        value_name = "FROM:TO:STEP",
        conflicts_with = "speed",
        allow_hyphen_values = true
    )]
    speeds: Option<Speeds>,
    /// The undamped natural frequencies: every damper parameter (N·s/m or N·m·s) set to 0, the
    /// creep of the wheel–rail contact left as it is.
    #[arg(long, conflicts_with = "speeds")]
    undamped: bool,
    #[command(flatten)]
    output: OutputArgs,
}

/// What `modes` reports: the modes at one speed, or the critical speed of a scan.
#[derive(Serialize)]
#[serde(untagged)]
pub enum Modes {
    AtSpeed(ModesReport),
    Critical(CriticalReport),
}

impl fmt::Display for Modes {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Modes::AtSpeed(r) => r.fmt(f),
            Modes::Critical(r) => r.fmt(f),
        }
    }
}

impl Report for Modes {
    fn files(&self) -> Result<Vec<File>, Failure> {
        match self {
            Modes::AtSpeed(r) => r.files(),
            Modes::Critical(r) => r.files(),
        }
    }
}

impl Command for Args {
    type Report = Modes;

    fn output(&self) -> &OutputArgs {
        &self.output
    }

    fn model(&self) -> Option<&ModelArgs> {
        Some(&self.model)
    }

    fn run(&self) -> Result<Modes, Failure> {
        let mut model = self.model.load()?;
        if let Some(Speeds(scan)) = &self.speeds {
            return critical_speed::critical_speed(&model, scan).map(Modes::Critical);
        }
        self.speed.apply(&mut model)?;
        modes::modes(&model, self.undamped).map(Modes::AtSpeed)
    }
}
