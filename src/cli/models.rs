//! `railride models`: every compiled model with its coordinates, inputs, outputs, parameters
//! (value, unit, range, description and source), study groups, output places and report
//! frequencies.

use std::fmt;

use anyhow::Context;
use railride::models;
use railride::runtime::{Definition, Model};
use serde::Serialize;

use super::Command;
use super::args::{OutputArgs, definition};
use crate::deliver::{File, csv_file, csv_writer};
use crate::failure::Failure;

#[derive(clap::Args)]
pub struct Args {
    /// Only this model.
    #[arg(long)]
    model: Option<String>,
    #[command(flatten)]
    output: OutputArgs,
}

impl Command for Args {
    type Report = ModelsReport;

    fn output(&self) -> &OutputArgs {
        &self.output
    }

    fn run(&self) -> Result<ModelsReport, Failure> {
        let chosen: Vec<&'static Definition> = match &self.model {
            None => models::ALL.to_vec(),
            Some(name) => vec![definition(name)?],
        };
        Ok(ModelsReport(chosen.into_iter().map(Listing::of).collect()))
    }
}

/// The report of `models`: one listing per model (JSON: an array).
#[derive(Serialize)]
pub struct ModelsReport(Vec<Listing>);

impl fmt::Display for ModelsReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (k, listing) in self.0.iter().enumerate() {
            if k > 0 {
                writeln!(f)?;
            }
            listing.fmt(f)?;
        }
        Ok(())
    }
}

impl crate::deliver::Report for ModelsReport {
    /// parameters.csv: every parameter of every model listed.
    fn files(&self) -> Result<Vec<File>, Failure> {
        let mut w = csv_writer();
        w.write_record([
            "model",
            "name",
            "value",
            "unit",
            "written",
            "range",
            "description",
            "source",
        ])
        .context("parameters.csv")?;
        for listing in &self.0 {
            for p in &listing.parameters {
                w.write_record([
                    listing.model,
                    p.name,
                    &p.value.to_string(),
                    p.unit,
                    p.written,
                    &p.range,
                    p.description,
                    p.source,
                ])
                .context("parameters.csv")?;
            }
        }
        Ok(vec![csv_file("parameters.csv", w)?])
    }
}

/// One model as `models` shows it.
#[derive(Serialize)]
struct Listing {
    model: &'static str,
    description: &'static str,
    coordinates: Vec<Coordinate>,
    inputs: Vec<Signal>,
    outputs: Vec<Signal>,
    parameters: Vec<Parameter>,
    /// The name of the running-speed parameter, if any.
    /// Absent for a model without a running-speed parameter.
    #[serde(skip_serializing_if = "Option::is_none")]
    running_speed: Option<&'static str>,
    groups: Vec<Members>,
    places: Vec<Members>,
    reports: Vec<Report>,
}

#[derive(Serialize)]
struct Coordinate {
    name: &'static str,
    description: &'static str,
    body: &'static str,
    motion: &'static str,
}

#[derive(Serialize)]
struct Signal {
    name: &'static str,
    description: &'static str,
    direction: &'static str,
    /// An input's kind: `vertical left`, `cross_level`, ... (as the model file writes it).
    #[serde(skip_serializing_if = "Option::is_none")]
    kind: Option<&'static str>,
    /// An output's place along the vehicle, m forward (`output … at X`), at the model file's
    /// values, where it has one.
    #[serde(skip_serializing_if = "Option::is_none")]
    position_m: Option<f64>,
}

#[derive(Serialize)]
struct Parameter {
    name: &'static str,
    /// SI.
    value: f64,
    unit: &'static str,
    written: &'static str,
    /// The admissible values, e.g. `> 0 kg`.
    range: String,
    description: &'static str,
    source: &'static str,
}

#[derive(Serialize)]
struct Members {
    name: &'static str,
    description: &'static str,
    members: Vec<&'static str>,
}

#[derive(Serialize)]
struct Report {
    output: &'static str,
    frequencies_hz: &'static [f64],
    description: &'static str,
}

impl Listing {
    fn of(definition: &'static Definition) -> Listing {
        let m = &definition.info;
        let places = Model::new(definition).places();
        Listing {
            model: m.name,
            description: m.description,
            coordinates: m
                .coordinates
                .iter()
                .map(|c| Coordinate {
                    name: c.name,
                    description: c.description,
                    body: c.body,
                    motion: c.motion.word(),
                })
                .collect(),
            inputs: m
                .inputs
                .iter()
                .map(|i| Signal {
                    name: i.name,
                    description: i.description,
                    direction: i.kind.direction().word(),
                    kind: Some(i.kind.word()),
                    position_m: None,
                })
                .collect(),
            outputs: m
                .outputs
                .iter()
                .zip(places.outputs)
                .map(|(o, position)| Signal {
                    name: o.name,
                    description: o.description,
                    direction: o.direction.word(),
                    kind: None,
                    position_m: position,
                })
                .collect(),
            parameters: m
                .parameters
                .iter()
                .map(|p| Parameter {
                    name: p.name,
                    value: p.default,
                    unit: p.unit,
                    written: p.written,
                    range: p.range.describe(p.unit),
                    description: p.description,
                    source: p.source,
                })
                .collect(),
            running_speed: m.running_speed().map(|i| m.parameters[i].name),
            groups: m
                .declarations
                .groups
                .iter()
                .map(|g| Members {
                    name: g.name,
                    description: g.description,
                    members: g.parameters.iter().map(|&i| m.parameters[i].name).collect(),
                })
                .collect(),
            places: m
                .declarations
                .places
                .iter()
                .map(|p| Members {
                    name: p.name,
                    description: p.description,
                    members: p.outputs.iter().map(|&i| m.outputs[i].name).collect(),
                })
                .collect(),
            reports: m
                .declarations
                .reports
                .iter()
                .map(|r| Report {
                    output: m.outputs[r.output].name,
                    frequencies_hz: r.frequencies,
                    description: r.description,
                })
                .collect(),
        }
    }
}

impl fmt::Display for Listing {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "{} — {}", self.model, self.description)?;
        writeln!(f, "  coordinates ({}):", self.coordinates.len())?;
        for c in &self.coordinates {
            writeln!(
                f,
                "    {:<8} {:<12} {} ({})",
                c.name, c.motion, c.description, c.body
            )?;
        }
        for (what, list) in [("inputs", &self.inputs), ("outputs", &self.outputs)] {
            writeln!(f, "  {what} ({}):", list.len())?;
            for s in list {
                let kind = s.kind.unwrap_or(s.direction);
                let at = s
                    .position_m
                    .map_or(String::new(), |x| format!(" (at x = {x} m)"));
                writeln!(f, "    {:<22} {:<14} {}{at}", s.name, kind, s.description)?;
            }
        }
        writeln!(
            f,
            "  parameters ({}), SI value and unit, range, as written:",
            self.parameters.len()
        )?;
        for p in &self.parameters {
            let si = format!("{} {}", p.value, p.unit);
            writeln!(
                f,
                "    {:<12} {:<22} {:<14} {:<18} {} [{}]",
                p.name,
                si.trim(),
                p.range,
                p.written,
                p.description,
                p.source
            )?;
        }
        if let Some(speed) = self.running_speed {
            writeln!(f, "  running speed: {speed}")?;
        }
        for (what, list) in [("groups", &self.groups), ("places", &self.places)] {
            if !list.is_empty() {
                writeln!(f, "  {what}:")?;
            }
            for g in list {
                let members = g.members.join(", ");
                writeln!(f, "    {:<12} {members} ({})", g.name, g.description)?;
            }
        }
        if !self.reports.is_empty() {
            writeln!(f, "  report frequencies, Hz:")?;
        }
        for r in &self.reports {
            let list: Vec<String> = r.frequencies_hz.iter().map(|v| v.to_string()).collect();
            writeln!(
                f,
                "    {:<22} {} ({})",
                r.output,
                list.join(", "),
                r.description
            )?;
        }
        Ok(())
    }
}
