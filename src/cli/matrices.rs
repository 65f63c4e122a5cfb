//! `railride matrices`: the linear matrices of a model at given parameter values, as a readable
//! list of non-zero entries, JSON or CSV; with `--symbolic`, the entries as the generator
//! derived them, in the parameters' names.

use std::collections::BTreeMap;
use std::fmt;

use anyhow::Context;
use clap::ValueEnum;
use railride::runtime::{Axis, MatrixKind, Model, Target};
use serde::Serialize;

use super::Command;
use super::args::{ModelArgs, OutputArgs};
use crate::deliver::{File, Report};
use crate::failure::Failure;

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// The non-zero entries, one per line.
    Text,
    /// One JSON object with every matrix as an array of rows (as `--json`).
    Json,
    /// Each matrix as a CSV block with row and column names.
    Csv,
}

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// Show the symbolic expression of each entry instead of its value.
    #[arg(long)]
    symbolic: bool,
    #[command(flatten)]
    output: OutputArgs,
}

/// A matrix entry: its value, or its symbolic expression.
#[derive(Clone, Debug, Serialize)]
#[serde(untagged)]
enum Cell {
    Number(f64),
    Symbol(String),
}

impl Cell {
    fn is_zero(&self) -> bool {
        match self {
            Cell::Number(v) => *v == 0.0,
            Cell::Symbol(s) => s == "0",
        }
    }
}

impl fmt::Display for Cell {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Cell::Number(v) => f.write_str(&crate::parts::exact(*v)),
            Cell::Symbol(s) => f.write_str(s),
        }
    }
}

/// One matrix with the names of its rows and columns.
struct Table {
    kind: MatrixKind,
    rows: Vec<&'static str>,
    cols: Vec<&'static str>,
    cells: Vec<Vec<Cell>>,
}

impl Command for Args {
    type Report = MatricesReport;

    fn output(&self) -> &OutputArgs {
        &self.output
    }

    fn model(&self) -> Option<&ModelArgs> {
        Some(&self.model)
    }

    fn json(&self) -> bool {
        self.output.json || self.format == Format::Json
    }

    fn run(&self) -> Result<MatricesReport, Failure> {
        let model = self.model.load()?;
        if !self.symbolic
            && let Err(e) = model.matrices().check()
        {
            return Err(Failure::Run(anyhow::anyhow!(
                "the matrices of {} at these parameter values: {}",
                model.info().name,
                e.describe(model.info())
            )));
        }
        let tables = tables(&model, self.symbolic);
        Ok(MatricesReport {
            export: Export::of(&model, &tables),
            csv: self.format == Format::Csv,
            symbolic: self.symbolic,
            description: model.info().description,
            tables,
        })
    }
}

/// The report of `matrices`: the JSON object of every matrix, the text listing of their
/// non-zero entries (or CSV blocks with `--format csv`), and one CSV file per matrix.
#[derive(Serialize)]
pub struct MatricesReport {
    #[serde(flatten)]
    export: Export,
    #[serde(skip)]
    tables: Vec<Table>,
    #[serde(skip)]
    csv: bool,
    #[serde(skip)]
    symbolic: bool,
    #[serde(skip)]
    description: &'static str,
}

impl fmt::Display for MatricesReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.csv {
            let blocks: Result<Vec<String>, _> = self.tables.iter().map(csv_block).collect();
            return f.write_str(&blocks.map_err(|_| fmt::Error)?.join("\n"));
        }
        Listing {
            name: self.export.model,
            description: self.description,
            counts: (
                self.export.coordinates.len(),
                self.export.inputs.len(),
                self.export.outputs.len(),
            ),
            tables: &self.tables,
            symbolic: self.symbolic,
        }
        .fmt(f)
    }
}

impl Report for MatricesReport {
    /// One CSV file per matrix, `M.csv` … `Co.csv`.
    fn files(&self) -> Result<Vec<File>, Failure> {
        self.tables
            .iter()
            .map(|t| Ok(File::new(format!("{}.csv", t.kind.symbol()), csv_block(t)?)))
            .collect()
    }
}

fn tables(model: &Model, symbolic: bool) -> Vec<Table> {
    let info = model.info();
    let matrices = model.matrices();
    MatrixKind::ALL
        .into_iter()
        .map(|kind| {
            let (row_axis, col_axis) = kind.axes();
            let (rows, cols) = (info.axis_names(row_axis), info.axis_names(col_axis));
            let mut cells = vec![vec![Cell::Symbol("0".into()); cols.len()]; rows.len()];
            if symbolic {
                for e in model.definition().entries {
                    if let Target::Matrix(k, i, j) = e.target
                        && k == kind
                    {
                        cells[i][j] = Cell::Symbol(e.symbolic.to_string());
                    }
                }
            } else {
                for (i, row) in cells.iter_mut().enumerate() {
                    for (j, cell) in row.iter_mut().enumerate() {
                        *cell = Cell::Number(matrices.entry(kind, i, j));
                    }
                }
            }
            Table {
                kind,
                rows,
                cols,
                cells,
            }
        })
        .collect()
}

/// The text listing of the non-zero entries.
struct Listing<'a> {
    name: &'static str,
    description: &'static str,
    /// Coordinates, inputs and outputs.
    counts: (usize, usize, usize),
    tables: &'a [Table],
    symbolic: bool,
}

impl fmt::Display for Listing<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "{} — {}", self.name, self.description)?;
        let (coordinates, inputs, outputs) = self.counts;
        writeln!(
            f,
            "{coordinates} coordinates, {inputs} inputs, {outputs} outputs; {}",
            if self.symbolic {
                "symbolic entries in the parameters' names"
            } else {
                "SI units"
            }
        )?;
        for t in self.tables {
            let nonzero: Vec<(usize, usize)> = (0..t.rows.len())
                .flat_map(|i| (0..t.cols.len()).map(move |j| (i, j)))
                .filter(|&(i, j)| !t.cells[i][j].is_zero())
                .collect();
            let name = t.kind.symbol();
            writeln!(
                f,
                "\n{name} ({} × {}), {} non-zero:",
                t.rows.len(),
                t.cols.len(),
                nonzero.len()
            )?;
            for (i, j) in nonzero {
                let at = match t.kind.axes().1 {
                    Axis::One => t.rows[i].to_string(),
                    _ => format!("{}, {}", t.rows[i], t.cols[j]),
                };
                writeln!(f, "  {name}[{at}] = {}", t.cells[i][j])?;
            }
        }
        Ok(())
    }
}

/// The JSON object of `matrices --format json`.
#[derive(Serialize)]
struct Export {
    model: &'static str,
    coordinates: Vec<&'static str>,
    inputs: Vec<&'static str>,
    outputs: Vec<&'static str>,
    /// Name → SI value.
    parameters: BTreeMap<&'static str, f64>,
    #[serde(rename = "M")]
    m: Vec<Vec<Cell>>,
    #[serde(rename = "C")]
    c: Vec<Vec<Cell>>,
    #[serde(rename = "K")]
    k: Vec<Vec<Cell>>,
    #[serde(rename = "Ku")]
    ku: Vec<Vec<Cell>>,
    #[serde(rename = "Cu")]
    cu: Vec<Vec<Cell>>,
    static_load: Vec<Cell>,
    #[serde(rename = "Co")]
    co: Vec<Vec<Cell>>,
    input_positions_m: Vec<f64>,
}

impl Export {
    fn of(model: &Model, tables: &[Table]) -> Export {
        let info = model.info();
        let cells = |kind: MatrixKind| {
            tables
                .iter()
                .find(|t| t.kind == kind)
                .map(|t| t.cells.clone())
                .unwrap_or_default()
        };
        Export {
            model: info.name,
            coordinates: info.axis_names(Axis::Coordinates),
            inputs: info.axis_names(Axis::Inputs),
            outputs: info.axis_names(Axis::Outputs),
            parameters: info
                .parameters
                .iter()
                .zip(model.values())
                .map(|(p, &v)| (p.name, v))
                .collect(),
            m: cells(MatrixKind::M),
            c: cells(MatrixKind::C),
            k: cells(MatrixKind::K),
            ku: cells(MatrixKind::Ku),
            cu: cells(MatrixKind::Cu),
            static_load: cells(MatrixKind::StaticLoad)
                .into_iter()
                .flatten()
                .collect(),
            co: cells(MatrixKind::Co),
            input_positions_m: model.matrices().input_positions,
        }
    }
}

/// One matrix as a CSV block: a `# NAME` line, a header of column names, one row per row name.
fn csv_block(t: &Table) -> Result<String, Failure> {
    let name = t.kind.symbol();
    let mut writer = csv::Writer::from_writer(Vec::new());
    let header = std::iter::once(name).chain(t.cols.iter().copied());
    writer.write_record(header).context("CSV")?;
    for (row, cells) in t.rows.iter().zip(&t.cells) {
        let record = std::iter::once(row.to_string()).chain(cells.iter().map(|c| c.to_string()));
        writer.write_record(record).context("CSV")?;
    }
    let bytes = writer.into_inner().context("CSV")?;
    Ok(format!("# {name}\n{}", String::from_utf8_lossy(&bytes)))
}
