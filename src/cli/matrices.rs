//! `railride matrices`: the linear matrices of a model at given parameter values, as a readable
//! list of non-zero entries, JSON or CSV; with `--symbolic`, the entries as the generator
//! derived them, in the parameters' names.

use std::collections::BTreeMap;
use std::fmt;

use anyhow::Context;
use clap::ValueEnum;
use railride::runtime::{Axis, MatrixKind, Model, ModelInfo, Target};
use serde::Serialize;

use super::{Failure, ModelArgs, emit, load_model, print_json};

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// The non-zero entries, one per line.
    Text,
    /// One JSON object with every matrix as an array of rows.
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
            Cell::Number(v) => write!(f, "{v}"),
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

pub fn run(args: &Args) -> Result<(), Failure> {
    let model = load_model(&args.model)?;
    if !args.symbolic
        && let Err(e) = model.matrices().check()
    {
        return Err(Failure::Run(anyhow::anyhow!(
            "the matrices of {} at these parameter values: {}",
            model.info().name,
            e.describe(model.info())
        )));
    }
    let tables = tables(&model, args.symbolic);
    match args.format {
        Format::Text => emit(Listing {
            info: model.info(),
            tables: &tables,
            symbolic: args.symbolic,
        }),
        Format::Json => print_json(&Export::of(&model, &tables)),
        Format::Csv => emit(csv(&tables)?),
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
    info: &'static ModelInfo,
    tables: &'a [Table],
    symbolic: bool,
}

impl fmt::Display for Listing<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let info = self.info;
        writeln!(f, "{} — {}", info.name, info.description)?;
        writeln!(
            f,
            "{} coordinates, {} inputs, {} outputs; {}",
            info.coordinates.len(),
            info.inputs.len(),
            info.outputs.len(),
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

/// Each matrix as a CSV block: a `# NAME` line, a header of column names, one row per row name;
/// blocks separated by a blank line.
fn csv(tables: &[Table]) -> Result<String, Failure> {
    let mut out = String::new();
    for (k, t) in tables.iter().enumerate() {
        if k > 0 {
            out.push('\n');
        }
        let name = t.kind.symbol();
        out.push_str(&format!("# {name}\n"));
        let mut writer = csv::Writer::from_writer(Vec::new());
        let header = std::iter::once(name).chain(t.cols.iter().copied());
        writer.write_record(header).context("CSV")?;
        for (row, cells) in t.rows.iter().zip(&t.cells) {
            let record =
                std::iter::once(row.to_string()).chain(cells.iter().map(|c| c.to_string()));
            writer.write_record(record).context("CSV")?;
        }
        let bytes = writer.into_inner().context("CSV")?;
        out.push_str(&String::from_utf8_lossy(&bytes));
    }
    Ok(out)
}
