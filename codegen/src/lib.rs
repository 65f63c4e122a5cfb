//! railride's generator: a model file of the energy DSL becomes Rust that assembles the linear
//! matrices of Lagrange's equation. It is the only crate that uses Symbolica, and every use goes
//! through [`lock::with_symbolica`].
//!
//! Stages: parse and resolve (model-dsl) → lower to Symbolica and derive (`derive`) → check the
//! mass matrix (`check`) → emit Rust (`emit`). [`generate`] runs them for one file and
//! [`generate_dir`] for a folder, as build.rs does.

pub mod check;
pub mod derive;
pub mod emit;
pub mod lock;
pub mod lower;
pub mod term;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use model_dsl::{Axis, Diagnostic, Diagnostics, MatrixKind, Model};

pub use derive::Linear;

/// Why a model could not be generated.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The model file has errors; the diagnostics render with file:line:col.
    #[error("{0}")]
    Model(Diagnostics),
    /// The generator failed on a valid model: a bug of railride, not of the model.
    #[error("internal error of the generator on {file}: {message}")]
    Internal { file: String, message: String },
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
}

/// How long each stage took.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Timings {
    pub parse: Duration,
    pub derive: Duration,
    pub check: Duration,
    pub emit: Duration,
}

impl Timings {
    pub fn total(&self) -> Duration {
        self.parse + self.derive + self.check + self.emit
    }
}

/// The generated module of one model.
#[derive(Clone, Debug)]
pub struct Generated {
    pub model: Model,
    pub linear: Linear,
    /// The Rust module text, starting with the `@generated` line.
    pub rust: String,
    pub timings: Timings,
}

/// Generates one model; `file` names the model file in diagnostics and in the header
/// (e.g. `models/quarter_car.lag`), and the model's name must be the file's stem.
pub fn generate(file: &str, source: &str) -> Result<Generated, Error> {
    let start = Instant::now();
    let model = read(file, source)?;
    generate_read(file, source, model, start.elapsed())
}

/// The model of `source` as the language reads it, its name checked against its file: every
/// error that needs no computer algebra.
fn read(file: &str, source: &str) -> Result<Model, Error> {
    let model = model_dsl::parse_model(file, source).map_err(Error::Model)?;
    let stem = Path::new(file)
        .file_stem()
        .map(|s| s.to_string_lossy().to_string());
    if stem.as_deref() != Some(model.name.as_str()) {
        return Err(Error::Model(Diagnostics {
            file: file.to_string(),
            source: source.to_string(),
            items: vec![
                Diagnostic::new(
                    model.span,
                    format!("the model is named `{}` but its file is {file}", model.name),
                )
                .with_label("a model's name must be its file name without `.lag`"),
            ],
        }));
    }
    Ok(model)
}

/// Derives, checks and emits a model that [`read`] took.
fn generate_read(
    file: &str,
    source: &str,
    model: Model,
    parse: Duration,
) -> Result<Generated, Error> {
    let diagnostics = |items: Vec<Diagnostic>| {
        Error::Model(Diagnostics {
            file: file.to_string(),
            source: source.to_string(),
            items,
        })
    };
    let start = Instant::now();
    let owned = model.clone();
    let linear = lock::with_symbolica(move || derive::derive(&owned)).map_err(|message| {
        Error::Internal {
            file: file.to_string(),
            message,
        }
    })?;
    let derive = start.elapsed();

    let start = Instant::now();
    let problems = check::check(&model, &linear);
    if !problems.is_empty() {
        return Err(diagnostics(problems));
    }
    let check = start.elapsed();

    let start = Instant::now();
    let rust =
        emit::model_module(&model, &linear, file, source).map_err(|message| Error::Internal {
            file: file.to_string(),
            message,
        })?;
    let emit = start.elapsed();

    Ok(Generated {
        model,
        linear,
        rust,
        timings: Timings {
            parse,
            derive,
            check,
            emit,
        },
    })
}

/// The readable list of the non-zero symbolic entries of a generated model.
pub fn report(g: &Generated) -> String {
    let names: Vec<String> = g.model.params.iter().map(|p| p.name.clone()).collect();
    let label = |axis: Axis, i: usize| match axis {
        Axis::Coordinates => g.model.coords[i].name.clone(),
        Axis::Inputs => g.model.inputs[i].name.clone(),
        Axis::Outputs => g.model.outputs[i].name.clone(),
        Axis::One => String::new(),
    };
    let mut out = format!(
        "model {}: {} coordinates, {} inputs, {} outputs, {} parameters\n",
        g.model.name,
        g.model.coords.len(),
        g.model.inputs.len(),
        g.model.outputs.len(),
        g.model.params.len()
    );
    for kind in MatrixKind::ALL {
        let (rows, cols) = kind.axes();
        let entries = g.linear.matrix(kind);
        let name = kind.symbol();
        out.push_str(&format!("\n{name}: {} non-zero\n", entries.len()));
        for (&(i, j), t) in entries {
            let at = match cols {
                Axis::One => label(rows, i),
                _ => format!("{}, {}", label(rows, i), label(cols, j)),
            };
            out.push_str(&format!("  {name}[{at}] = {}\n", t.display(&names)));
        }
    }
    out.push_str("\ninput positions:\n");
    for (i, t) in g.linear.input_positions.iter().enumerate() {
        out.push_str(&format!(
            "  {} at {} m\n",
            label(Axis::Inputs, i),
            t.display(&names)
        ));
    }
    out
}

/// Writes `contents` to `path` unless it already holds exactly that; returns whether it wrote.
pub fn write_if_changed(path: &Path, contents: &str) -> Result<bool, Error> {
    if std::fs::read_to_string(path).is_ok_and(|old| old == contents) {
        return Ok(false);
    }
    std::fs::write(path, contents).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })?;
    Ok(true)
}

/// The `.lag` files of a folder, sorted by name.
pub fn model_files(dir: &Path) -> Result<Vec<PathBuf>, Error> {
    let io = |source| Error::Io {
        path: dir.to_path_buf(),
        source,
    };
    let mut files = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(io)? {
        let path = entry.map_err(io)?.path();
        if path.extension().is_some_and(|e| e == "lag") {
            files.push(path);
        }
    }
    files.sort();
    Ok(files)
}

/// Generates every model of `models_dir` into `out_dir` (`<name>.rs` and the index
/// `models.rs`), writing only files whose contents changed. Returns the files read, for
/// `rerun-if-changed`, or every error of every model.
pub fn generate_dir(models_dir: &Path, out_dir: &Path) -> Result<Vec<PathBuf>, Vec<Error>> {
    let files = model_files(models_dir).map_err(|e| vec![e])?;
    // Every file is read before any is derived: a mistake in one model fails the build before
    // Symbolica starts, so its errors are not mixed with Symbolica's licence notice, and every
    // model's mistakes are reported at once.
    let mut errors = Vec::new();
    let mut read_models = Vec::new();
    for path in &files {
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().to_string())
            .unwrap_or_default();
        let label = format!("models/{name}");
        let start = Instant::now();
        let source = match std::fs::read_to_string(path) {
            Ok(s) => s,
            Err(source) => {
                errors.push(Error::Io {
                    path: path.clone(),
                    source,
                });
                continue;
            }
        };
        match read(&label, &source) {
            Ok(model) => read_models.push((label, source, model, start.elapsed())),
            Err(e) => errors.push(e),
        }
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    let mut index = Vec::new();
    for (label, source, model, parse) in read_models {
        match generate_read(&label, &source, model, parse) {
            Ok(g) => {
                let target = out_dir.join(format!("{}.rs", g.model.name));
                if let Err(e) = write_if_changed(&target, &g.rust) {
                    errors.push(e);
                }
                index.push((g.model.name, g.model.description));
            }
            Err(e) => errors.push(e),
        }
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    let index = emit::index(&index).map_err(|message| {
        vec![Error::Internal {
            file: "models/".into(),
            message,
        }]
    })?;
    write_if_changed(&out_dir.join("models.rs"), &index).map_err(|e| vec![e])?;
    Ok(files)
}
