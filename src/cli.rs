//! What the subcommands share: the option groups several of them take (defined once and
//! flattened into each), the one skeleton every command runs through ([`Command`], [`execute`]:
//! check the output folder, run, deliver the report as text, JSON or files), loading a model
//! with `--set NAME=VALUE` and `--speed` checked against the parameters' units and ranges, and
//! the two kinds of failure (bad input, exit code 2; failed run, exit code 1).

pub mod compare;
pub mod fit;
pub mod matrices;
pub mod measured;
pub mod models;
pub mod modes;
pub mod optimise;
pub mod report;
pub mod ride;
pub mod sensitivity;
pub mod simulate;

use std::path::{Path, PathBuf};
use std::str::FromStr;

use anyhow::Context;
use model_dsl::Quantity;
use railride::models as compiled;
use railride::record::{self, Column, ReadSettings, Record, Units};
use railride::runtime::bands::{CoarseGrid, log_spaced};
use railride::runtime::calibrate::{WelchWindow, band_indices};
use railride::runtime::channels;
use railride::runtime::response::IfUnstable;
use railride::runtime::signal::{self, WELCH_SEGMENT};
use railride::runtime::spectra::{AxleCoherence, ComponentSet, Track, TrackSpectrum};
use railride::runtime::{Definition, Dimension, Model, ModelInfo, OperatingPoint};

use crate::report::Report;

/// km/h per m/s.
pub const KMH: f64 = 3.6;

/// Why a command failed.
pub enum Failure {
    /// The command line asks for something that does not exist or is out of range.
    Usage(String),
    /// The analysis itself failed.
    Run(anyhow::Error),
}

impl From<anyhow::Error> for Failure {
    fn from(e: anyhow::Error) -> Failure {
        Failure::Run(e)
    }
}

/// A subcommand: its options, what it runs and where its report goes.
pub trait Command {
    type Report: Report;

    /// Where the report goes and, for a command that reads a model, the model.
    fn options(&self) -> Options<'_>;

    /// Whether the report goes out as JSON.
    fn json(&self) -> bool {
        self.options().output.json
    }

    /// The analysis, from the options to the report.
    fn run(&self) -> Result<Self::Report, Failure>;

    /// The files the command reads, which its output must not overwrite.
    fn inputs(&self) -> Vec<&std::path::Path> {
        Vec::new()
    }

    /// A check of the delivered report that fails the command (exit 1) with its message, such
    /// as fit's `--strict`; none by default.
    fn check(&self, _report: &Self::Report) -> Option<String> {
        None
    }
}

/// The options that [`execute`] reads from every command.
pub struct Options<'a> {
    /// Where the report goes.
    pub output: &'a OutputArgs,
    /// The model and its `--set` changes, whose reading the text report notes.
    pub model: Option<&'a ModelArgs>,
}

impl<'a> Options<'a> {
    /// The options of a command that reads no model.
    pub fn output(output: &'a OutputArgs) -> Options<'a> {
        Options {
            output,
            model: None,
        }
    }

    /// The options of a command that analyses `model`.
    pub fn model(output: &'a OutputArgs, model: &'a ModelArgs) -> Options<'a> {
        Options {
            output,
            model: Some(model),
        }
    }
}

/// Runs `command`: checks that the output folder can be written before any work, runs it, and
/// delivers its report as JSON (`--json`) or text, and its files into the folder (`--out`).
pub fn execute(command: &impl Command) -> Result<(), Failure> {
    let options = command.options();
    let folder = options.output.folder()?;
    let notes = match options.model {
        Some(model) => model.notes()?,
        None => Vec::new(),
    };
    let report = command.run()?;
    // The text and the files hold what the JSON holds: a figure that does not exist stops them
    // all, before anything is written, as it stops the JSON.
    finite(&report)?;
    if let Some(dir) = folder {
        let files = report.files()?;
        let same = |a: &std::path::Path, b: &std::path::Path| matches!((a.canonicalize(), b.canonicalize()), (Ok(a), Ok(b)) if a == b);
        for file in &files {
            let target = dir.join(&file.name);
            if let Some(input) = command.inputs().into_iter().find(|i| same(i, &target)) {
                return Err(Failure::Usage(format!(
                    "--out {}: {} would overwrite the input {}; write elsewhere",
                    dir.display(),
                    file.name,
                    input.display()
                )));
            }
        }
        for file in files {
            write_file(dir, &file.name, &file.contents)?;
        }
    }
    if command.json() {
        print_json(&report)?;
    } else {
        emit(&report)?;
        for note in notes {
            emit(format!("note: {note}\n"))?;
        }
        if let Some(dir) = &options.output.out {
            emit(format!("\nwrote {}\n", dir.display()))?;
        }
    }
    match command.check(&report) {
        Some(message) => Err(Failure::Run(anyhow::anyhow!(message))),
        None => Ok(()),
    }
}

/// `NAME=VALUE`, the value in SI or with a unit (`k_s=25kN/m`, `speed=160km/h`).
#[derive(Clone, Debug)]
pub struct Setting {
    pub name: String,
    /// SI, and the dimension of the unit written (`None` for a bare number).
    pub value: Quantity,
    /// The value as written.
    pub written: String,
}

impl FromStr for Setting {
    type Err = String;

    fn from_str(s: &str) -> Result<Setting, String> {
        let (name, value) = s
            .split_once('=')
            .ok_or_else(|| format!("expected NAME=VALUE, found `{s}`"))?;
        let name = name.trim();
        if name.is_empty() {
            return Err(format!("no parameter name in `{s}`"));
        }
        Ok(Setting {
            name: name.to_string(),
            value: model_dsl::parse_quantity(value.trim()).map_err(|e| format!("`{s}`: {e}"))?,
            written: value.trim().to_string(),
        })
    }
}

/// A positive, finite number (a rate, a duration or a frequency).
fn positive(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v > 0.0 && v.is_finite() => Ok(v),
        Ok(v) => Err(format!("must be a positive number, not {v}")),
        Err(_) => Err(format!("`{text}` is not a number")),
    }
}

/// A running speed, m/s: a bare number in km/h (`160`), or a speed with its unit (`160km/h`,
/// `44.4m/s`).
pub fn speed(text: &str) -> Result<f64, String> {
    let q = model_dsl::parse_quantity(text.trim()).map_err(|e| format!("`{text}`: {e}"))?;
    let value = match q.dimension {
        None => q.value / KMH,
        Some(d) if d == Dimension::SPEED => q.value,
        Some(d) => return Err(format!("`{text}` is a {}, not a speed", d.describe())),
    };
    if value > 0.0 && value.is_finite() {
        Ok(value)
    } else {
        Err(format!("a speed must be positive, not `{text}`"))
    }
}

/// The model and its parameter changes.
#[derive(clap::Args)]
pub struct ModelArgs {
    /// The model (see `railride models`).
    #[arg(long, default_value = "rajdhani37")]
    pub model: String,
    /// Change a parameter: NAME=VALUE in SI units or with a unit (`c_bbf_z=50kN*s/m`); each
    /// value is checked against the parameter's unit and range. The running speed takes a unit
    /// (`speed=160km/h`) or `--speed`. Repeatable.
    #[arg(long = "set", value_name = "PARAM=VALUE")]
    pub set: Vec<Setting>,
}

impl ModelArgs {
    /// The model with its settings applied, each checked against its parameter's unit and
    /// range.
    pub fn load(&self) -> Result<Model, Failure> {
        let mut model = Model::new(definition(&self.model)?);
        let info = model.info();
        for (a, s) in self.set.iter().enumerate() {
            if self.set[..a].iter().any(|other| other.name == s.name) {
                return Err(Failure::Usage(format!(
                    "--set {}: given twice; give each parameter once",
                    s.name
                )));
            }
            let index = info.parameter_index(&s.name).ok_or_else(|| {
                Failure::Usage(format!(
                    "--set {}: unknown parameter `{}` of model {}; `railride models` lists them",
                    s.name, s.name, info.name
                ))
            })?;
            let p = &info.parameters[index];
            match s.value.dimension {
                // A bare running speed would be m/s here and km/h after --speed: refused.
                None if info.running_speed() == Some(index) => {
                    return Err(Failure::Usage(format!(
                        "--set {}={}: the running speed needs its unit; write `--speed {}` (km/h) or `--set {}={}km/h`",
                        s.name, s.written, s.written, s.name, s.written
                    )));
                }
                Some(written) if written != p.dimension => {
                    let expected = match p.dimension.name() {
                        Some(name) => format!("{name} ({})", p.unit),
                        None => p.dimension.describe(),
                    };
                    return Err(Failure::Usage(format!(
                        "--set {}={}: `{}` is a {}, but {} ({}) is a {expected}",
                        s.name,
                        s.written,
                        s.written,
                        written.describe(),
                        p.name,
                        p.description,
                    )));
                }
                _ => {}
            }
            model
                .set_index(index, s.value.value)
                .map_err(|e| Failure::Usage(format!("--set {}: {e}", s.name)))?;
        }
        Ok(model)
    }

    /// How bare `--set` numbers were read where the model file writes that parameter in
    /// another unit: "c_bbf_z = 41230 read as N*s/m; the model writes MN*s/m".
    pub fn notes(&self) -> Result<Vec<String>, Failure> {
        let info = &definition(&self.model)?.info;
        Ok(self
            .set
            .iter()
            .filter(|s| s.value.dimension.is_none())
            .filter_map(|s| info.parameters.iter().find(|p| p.name == s.name))
            .filter(|p| !p.written_unit.is_empty() && p.written_unit != p.unit)
            .map(|p| {
                let unit = if p.unit.is_empty() {
                    "a pure number"
                } else {
                    p.unit
                };
                let written = self.set.iter().rev().find(|s| s.name == p.name);
                format!(
                    "{} = {} read as {unit}; the model writes {}",
                    p.name,
                    written.map_or("", |s| s.written.as_str()),
                    p.written_unit
                )
            })
            .collect())
    }
}

/// The running speed.
#[derive(clap::Args)]
pub struct SpeedArgs {
    /// Running speed: a number in km/h, or with its unit (`160km/h`, `44.4m/s`) [default: the
    /// model's running speed, or 130 km/h for a model that declares none].
    #[arg(long, value_name = "SPEED", value_parser = speed, allow_negative_numbers = true)]
    pub speed: Option<f64>,
}

impl SpeedArgs {
    /// Sets the model's running speed from `--speed`, if given.
    pub fn apply(&self, model: &mut Model) -> Result<(), Failure> {
        if let Some(v) = self.speed {
            model
                .set_speed(v)
                .map_err(|e| Failure::Usage(format!("--speed: {e}")))?;
        }
        Ok(())
    }
}

pub const TRACK_HELP: &str = "Track irregularity spectrum: `default` (power law S(Ω) = Csp·Ω^-N \
with Csp = 8.475e-7 m²·rad/m, N = 2, assumed; vertical profile and alignment), `power:CSP:N` \
(e.g. power:8.475e-7:2, Csp in m²·rad/m) or `power:CSP:N:CSP_C:N_C` (with a cross-level power \
law), `fra:1` … `fra:6` (US FRA classes: vertical profile, alignment, cross-level, gauge), \
`erri:low` or `erri:high` (ERRI B176: the same four; the cross-level angle converted with its \
1.5 m rail spacing)";

const COMPONENTS_HELP: &str = "Track components that enter, comma-separated: vertical \
(profile), cross-level, alignment, gauge [default: all that the spectrum defines]. A model's \
inputs take them by kind (docs/dsl.md §4.7): a left or right rail's height is vertical ± \
cross-level/2, its lateral position alignment ± gauge/2; an input under both rails takes the \
vertical profile or the alignment alone, a cross_level or gauge input that component";

const COHERENCE_HELP: &str = "How the inputs of successive axles are related: `full` (one track, \
each axle delayed by its position: the physics), `in-phase` (no delays: the bogies bounce \
together) or `independent` (each axle its own profile of the spectrum)";

/// The speed and the track of an analysis.
#[derive(clap::Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub speed: SpeedArgs,
    #[arg(long, value_name = "SPEC", default_value = "default", help = TRACK_HELP)]
    pub track: TrackSpectrum,
    #[arg(long, value_name = "LIST", help = COMPONENTS_HELP)]
    pub components: Option<ComponentSet>,
    #[arg(long, value_name = "HOW", default_value = "full", help = COHERENCE_HELP)]
    pub axle_coherence: AxleCoherence,
}

impl RunArgs {
    /// The track the options describe; a component the spectrum does not define is a usage
    /// error.
    pub fn track(&self) -> Result<Track, Failure> {
        Track::new(self.track, self.components, self.axle_coherence).map_err(|e| {
            Failure::Usage(format!(
                "--components: {e}; choose a --track that defines it: fra:1 … fra:6, erri:low, \
                 erri:high, or power:CSP:N:CSP_C:N_C for a cross-level"
            ))
        })
    }

    /// The operating point of `model` (its `--set` changes applied) at `--speed` on the track.
    pub fn point(&self, model: &ModelArgs) -> Result<OperatingPoint, Failure> {
        let args = model;
        let mut model = args.load()?;
        let info = model.info();
        // An analysis of the ride needs a track to drive the model and something to judge.
        let missing: Vec<&str> = [
            (info.inputs.is_empty(), "track inputs (`input`)"),
            (info.outputs.is_empty(), "outputs (`output`)"),
        ]
        .iter()
        .filter(|(absent, _)| *absent)
        .map(|&(_, what)| what)
        .collect();
        if !missing.is_empty() {
            return Err(Failure::Usage(format!(
                "the model {} declares no {}: this command analyses the response to the track, so it needs both (docs/dsl.md; `matrices` and `modes` need neither)",
                info.name,
                missing.join(" and no ")
            )));
        }
        if let (Some(_), Some(i)) = (self.speed.speed, info.running_speed()) {
            let name = info.parameters[i].name;
            if args.set.iter().any(|s| s.name == name) {
                return Err(Failure::Usage(format!(
                    "--speed and --set {name}=… both give the running speed: give one"
                )));
            }
        }
        self.speed.apply(&mut model)?;
        let name = model.info().name;
        OperatingPoint::new(model, self.track()?)
            .map_err(|e| Failure::Run(anyhow::anyhow!("the model {name}: {e}")))
    }
}

/// The analysis frequencies; each command has its own default band.
#[derive(clap::Args)]
pub struct GridArgs {
    /// Lowest analysis frequency, Hz [default: ride 0.5, sensitivity 1.1 (the paper's)].
    #[arg(long, value_name = "HZ", value_parser = positive)]
    pub fmin: Option<f64>,
    /// Highest analysis frequency, Hz [default: ride 100 (the 80 Hz band ends at 89.1 Hz),
    /// sensitivity 15 (the paper's)].
    #[arg(long, value_name = "HZ", value_parser = positive)]
    pub fmax: Option<f64>,
    /// Number of log-spaced analysis frequencies.
    #[arg(long, value_name = "N", default_value_t = 2000,
          value_parser = clap::value_parser!(u32).range(16..=1_000_000))]
    pub points: u32,
}

impl GridArgs {
    /// The log-spaced frequencies, Hz, with `defaults` (fmin, fmax) for the bounds not given.
    pub fn frequencies(&self, defaults: (f64, f64)) -> Result<Vec<f64>, Failure> {
        let (fmin, fmax) = (
            self.fmin.unwrap_or(defaults.0),
            self.fmax.unwrap_or(defaults.1),
        );
        if fmin >= fmax {
            return Err(Failure::Usage(format!(
                "--fmin ({fmin} Hz) must be below --fmax ({fmax} Hz)"
            )));
        }
        log_spaced(fmin, fmax, self.points as usize).map_err(|e| Failure::Usage(e.to_string()))
    }
}

/// What every analysis of a ride takes: the model, speed and track, frequencies and outputs.
#[derive(clap::Args)]
pub struct AnalysisArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub run: RunArgs,
    #[command(flatten)]
    pub grid: GridArgs,
    #[command(flatten)]
    pub output: OutputArgs,
    /// Analyse a vehicle that is unstable or only marginally stable at this speed instead of
    /// failing; every result then says that it describes a response that never settles.
    #[arg(long)]
    pub allow_unstable: bool,
}

impl AnalysisArgs {
    /// What the analysis does with a vehicle that is not stable.
    pub fn if_unstable(&self) -> IfUnstable {
        if self.allow_unstable {
            IfUnstable::Proceed
        } else {
            IfUnstable::Fail
        }
    }
}

/// Where the results go besides the text report.
#[derive(clap::Args)]
pub struct OutputArgs {
    /// Also write CSV files and SVG plots into this folder.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// One JSON object on standard output instead of the text report.
    #[arg(long)]
    pub json: bool,
}

impl OutputArgs {
    /// Creates the output folder, if any, and checks that a file can be written there.
    fn folder(&self) -> Result<Option<&Path>, Failure> {
        let Some(dir) = self.out.as_deref() else {
            return Ok(None);
        };
        let unwritable =
            |e: std::io::Error| Failure::Usage(format!("--out {}: {e}", dir.display()));
        std::fs::create_dir_all(dir).map_err(unwritable)?;
        let probe = dir.join(".railride-write-test");
        std::fs::write(&probe, b"").map_err(unwritable)?;
        std::fs::remove_file(&probe).map_err(unwritable)?;
        Ok(Some(dir))
    }
}

/// How to read a record: shared by `measured`, `compare` and `fit`.
#[derive(clap::Args)]
pub struct ReadArgs {
    /// The columns in order, comma-separated: time (s), dt_ms (ms since the previous sample),
    /// x (longitudinal), y (lateral), z (vertical), a model output's name, or - (ignored)
    /// [default: the names of the header line].
    #[arg(long, value_name = "SPEC", allow_hyphen_values = true)]
    pub columns: Option<String>,
    /// The sampling rate, Hz: required without a time column; with one, the rate to resample
    /// to [default: the file's, 1/median step rounded to the hertz].
    #[arg(long, value_name = "HZ", value_parser = positive, allow_negative_numbers = true)]
    pub rate: Option<f64>,
    /// The unit of the accelerations: m/s2, g or mm/s2.
    #[arg(long, value_name = "UNIT", default_value = "m/s2")]
    pub units: Units,
    /// Keep the record from this time on, s (the file's times; from 0 without a time column).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub start: Option<f64>,
    /// Keep the record up to this time, s.
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub end: Option<f64>,
    /// Skip the rows that cannot be read (a bad number, a missing value, a NaN, a time that does
    /// not increase) and say how many, instead of stopping at the first.
    #[arg(long)]
    pub skip_bad: bool,
}

impl ReadArgs {
    /// Reads `file`, whose columns may name the outputs of `info`. A file that cannot be read
    /// or holds a bad row is bad input: a one-line error naming the file and line, exit code 2.
    pub fn read(&self, file: &Path, info: &ModelInfo) -> Result<Record, Failure> {
        let outputs: Vec<String> = info.outputs.iter().map(|o| o.name.to_string()).collect();
        let columns = match &self.columns {
            None => None,
            Some(spec) => Some(
                spec.split(',')
                    .map(|name| {
                        Column::named(name, &outputs).ok_or_else(|| {
                            Failure::Usage(format!(
                                "--columns: `{}` is not a column: time, dt_ms, x, y, z, an output of {} ({}), or -",
                                name.trim(),
                                info.name,
                                outputs.join(", ")
                            ))
                        })
                    })
                    .collect::<Result<Vec<_>, _>>()?,
            ),
        };
        if let (Some(start), Some(end)) = (self.start, self.end)
            && start >= end
        {
            return Err(Failure::Usage(format!(
                "--start {start} s is not before --end {end} s"
            )));
        }
        let bytes = std::fs::read(file)
            .map_err(|e| Failure::Usage(format!("cannot read {}: {e}", file.display())))?;
        let (text, encoding) = record::decode(bytes)
            .map_err(|e| Failure::Usage(format!("cannot read {}: {e}", file.display())))?;
        let settings = ReadSettings {
            columns,
            rate: self.rate,
            units: self.units,
            start: self.start,
            end: self.end,
            skip_bad: self.skip_bad,
            outputs,
        };
        let mut record = record::read(&text, &file.display().to_string(), &settings)
            .map_err(|e| Failure::Usage(e.to_string()))?;
        record.encoding = encoding;
        Ok(record)
    }
}

/// The band compared unless `--fmin`/`--fmax` say otherwise, Hz: the car body's band, below the
/// frequencies where sensors' noise and their mounting dominate a floor record.
pub const COMPARED_BAND: (f64, f64) = (0.5, 40.0);

/// The highest `--fmax` as a fraction of the record's rate: near the Nyquist frequency a Welch
/// estimate is not the PSD (its last bin counts once, and a prediction seen through the window
/// reaches past rate/2).
const HIGHEST: f64 = 0.45;

/// The default `--fmax` of a resampled record as a fraction of the file's own mean rate: the
/// interpolation of jittered steps keeps 95 % of the PSD up to a fifth of that rate, less
/// above.
pub const RESAMPLED: f64 = 0.2;

/// A measured record and how it is compared with the model: shared by `compare` and `fit`.
#[derive(clap::Args)]
pub struct MeasuredArgs {
    /// The measured record: a text file of accelerations (see --columns).
    #[arg(long, value_name = "FILE")]
    pub measured: PathBuf,
    #[command(flatten)]
    pub read: ReadArgs,
    /// The output place whose lateral and vertical outputs x/y/z columns are (y lateral,
    /// z vertical; x has no output) [default: the model's first place].
    #[arg(long, value_name = "NAME")]
    pub place: Option<String>,
    /// Lowest frequency compared, Hz.
    #[arg(long, value_name = "HZ", default_value_t = COMPARED_BAND.0, value_parser = positive)]
    pub fmin: f64,
    /// Highest frequency compared, Hz, at most 0.45 × the record's rate [default: 40, or
    /// 0.4 × the rate below 100 Hz, or 0.2 × the file's mean rate for a resampled record,
    /// whichever is least].
    #[arg(long, value_name = "HZ", value_parser = positive)]
    pub fmax: Option<f64>,
    /// Length of the Welch PSD's Hann segments, s (the resolution is 1/S Hz).
    #[arg(long, value_name = "S", default_value_t = WELCH_SEGMENT, value_parser = positive,
          allow_negative_numbers = true)]
    pub segment: f64,
}

/// The measured PSDs of the record's channels matched to model outputs, at the record's Welch
/// frequencies inside the band.
pub struct MeasuredSpectra {
    /// The record's length, s, the band compared, Hz, and the Welch segment, s.
    pub duration: f64,
    pub band: (f64, f64),
    pub segment: f64,
    /// (channel name, output index) of each matched channel.
    pub matched: Vec<(String, usize)>,
    pub frequencies: Vec<f64>,
    /// `[matched][frequency]`, (m/s²)²/Hz.
    pub psd: Vec<Vec<f64>>,
    /// The window of the Welch estimate, through which a prediction is seen.
    pub window: WelchWindow,
    /// The estimates' equivalent degrees of freedom.
    pub degrees_of_freedom: f64,
}

impl MeasuredArgs {
    /// Reads the record, matches its channels to the outputs of `info`, and takes their Welch
    /// PSDs inside the band.
    pub fn spectra(&self, info: &ModelInfo) -> Result<MeasuredSpectra, Failure> {
        let record = self.read.read(&self.measured, info)?;
        let fmax = match self.fmax {
            Some(f) if f > HIGHEST * record.rate => {
                return Err(Failure::Usage(format!(
                    "--fmax {f} Hz: at most {} Hz for a record at {} Hz (near the Nyquist frequency a Welch estimate is not the PSD)",
                    HIGHEST * record.rate,
                    record.rate
                )));
            }
            Some(f) => f,
            None => {
                let mut f = COMPARED_BAND.1.min(0.4 * record.rate);
                if let Some(r) = record.resampled {
                    f = f.min(RESAMPLED * r.mean_rate);
                }
                f
            }
        };
        if self.fmin >= fmax {
            return Err(Failure::Usage(format!(
                "--fmin {} Hz is not below --fmax {fmax} Hz",
                self.fmin
            )));
        }
        let matched = self.matched(&record, info)?;
        let segment = ((self.segment * record.rate).round() as usize).min(record.longest_piece());
        let file = self.measured.display();
        let mut frequencies = Vec::new();
        let mut psd = Vec::new();
        for (name, _) in &matched {
            let channel = record
                .channel(name)
                .ok_or_else(|| anyhow::anyhow!("{file}: no channel {name}"))?;
            let (f, g) =
                signal::welch_pieces(&channel.samples, &record.pieces, record.rate, segment)
                    .map_err(|e| Failure::Usage(format!("{file}: {e}")))?;
            let inside = band_indices(&f, self.fmin, fmax)
                .map_err(|e| Failure::Usage(format!("{file}: {e}")))?;
            if inside.len() < 2 {
                return Err(Failure::Usage(format!(
                    "--fmin/--fmax: {}–{fmax} Hz holds {} Welch frequency ({:.3} Hz apart with {:.3}-s segments): widen the band to hold at least two",
                    self.fmin,
                    inside.len(),
                    f[1] - f[0],
                    segment as f64 / record.rate
                )));
            }
            frequencies = inside.iter().map(|&i| f[i]).collect();
            psd.push(inside.iter().map(|&i| g[i]).collect());
        }
        Ok(MeasuredSpectra {
            duration: record.duration(),
            band: (self.fmin, fmax),
            segment: segment as f64 / record.rate,
            matched,
            frequencies,
            psd,
            window: WelchWindow::new(segment, record.rate),
            degrees_of_freedom: record
                .pieces
                .iter()
                .map(|p| signal::welch_degrees_of_freedom(p.len(), segment))
                .sum(),
        })
    }

    /// Each channel that is an output, by name, or y/z of the place; an error naming what the
    /// record and the model have where nothing matches.
    fn matched(&self, record: &Record, info: &ModelInfo) -> Result<Vec<(String, usize)>, Failure> {
        let place = match &self.place {
            Some(name) => Some(info.place(name).ok_or_else(|| {
                let known: Vec<&str> = info.declarations.places.iter().map(|p| p.name).collect();
                Failure::Usage(format!(
                    "--place {name}: {} has the places {}",
                    info.name,
                    known.join(", ")
                ))
            })?),
            None => info.declarations.places.first(),
        };
        let mut matched: Vec<(String, usize)> = Vec::new();
        for channel in &record.channels {
            let Some(o) = channels::output_of(&channel.name, info, place) else {
                continue;
            };
            if let Some((other, _)) = matched.iter().find(|(_, m)| *m == o) {
                return Err(Failure::Usage(format!(
                    "{}: columns {other} and {} are both output {}: keep one (the other as -)",
                    self.measured.display(),
                    channel.name,
                    info.outputs[o].name
                )));
            }
            matched.push((channel.name.clone(), o));
        }
        if matched.is_empty() {
            let names: Vec<&str> = record.channels.iter().map(|c| c.name.as_str()).collect();
            let outputs: Vec<&str> = info.outputs.iter().map(|o| o.name).collect();
            return Err(Failure::Usage(format!(
                "{}: no column ({}) is an output of {} ({}) or y/z of a place",
                self.measured.display(),
                names.join(", "),
                info.name,
                outputs.join(", ")
            )));
        }
        Ok(matched)
    }
}

/// A grid too coarse for the analysis (`place`: "" or "at step … of …: "): bad command-line
/// input, with the `--points` that passes.
pub fn coarse_grid(place: &str, grid: &CoarseGrid) -> Failure {
    Failure::Usage(format!(
        "{place}the frequency grid is too coarse: {}; give --points {} or more (or a narrower --fmin/--fmax)",
        grid.reason, grid.needed
    ))
}

/// The failure of an analysis: `what` failed because of `error`; a vehicle refused for not being
/// stable is told how to analyse it anyway.
pub fn analysis_failure(what: String, error: impl std::fmt::Display, not_stable: bool) -> Failure {
    let hint = if not_stable {
        "; `--allow-unstable` analyses it anyway"
    } else {
        ""
    };
    Failure::Run(anyhow::anyhow!("{what}: {error}{hint}"))
}

/// The usage error of outputs that the track components that enter do not reach, with the
/// option that changes that.
pub fn no_response(error: impl std::fmt::Display) -> Failure {
    Failure::Usage(format!(
        "{error}; add components that reach them (--components)"
    ))
}

/// clap's message and tips up to its usage, on one line, so bad input is a one-line error that
/// still lists what is missing ("… not provided: --measured <FILE>").
pub fn clap_message(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let lines: Vec<&str> = text
        .lines()
        .map(str::trim)
        .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more information"))
        .filter(|l| !l.is_empty())
        .collect();
    let message = lines.join(" ").replace(" tip: ", "; tip: ");
    message
        .strip_prefix("error: ")
        .unwrap_or(&message)
        .to_string()
}

/// Prints one JSON object, which [`execute`] has checked with [`finite`] first.
fn print_json(value: &impl serde::Serialize) -> Result<(), Failure> {
    let text = serde_json::to_string_pretty(value).context("cannot write JSON")?;
    emit(format!("{text}\n"))
}

/// Refuses a report whose JSON would hold a `null`, a NaN or an infinity, naming where: every
/// key of railride's JSON holds a value, and serde writes a NaN or an infinity as `null`, so a
/// `null` is a figure that does not exist and must not reach a script, a text or a file as if
/// it did.
fn finite(value: &impl serde::Serialize) -> Result<(), Failure> {
    // Checked on a tree; the JSON is printed from the value itself so the keys keep their order.
    finite_tree(&serde_json::to_value(value).context("cannot write JSON")?)
}

/// [`finite`] of a report already written as a JSON tree.
fn finite_tree(tree: &serde_json::Value) -> Result<(), Failure> {
    match null_at(tree, "") {
        Some(path) => Err(Failure::Run(anyhow::anyhow!(
            "the result has no finite value at `{path}`; nothing was written"
        ))),
        None => Ok(()),
    }
}

/// The path of the first `null` in a JSON value, if any.
fn null_at(value: &serde_json::Value, path: &str) -> Option<String> {
    use serde_json::Value;
    match value {
        Value::Null => Some(if path.is_empty() { "." } else { path }.to_string()),
        Value::Array(items) => items
            .iter()
            .enumerate()
            .find_map(|(i, v)| null_at(v, &format!("{path}[{i}]"))),
        Value::Object(map) => map
            .iter()
            .find_map(|(k, v)| null_at(v, &format!("{path}.{k}"))),
        _ => None,
    }
}

/// Writes `text` to standard output; a closed pipe (`railride ride | head`) ends the output
/// quietly instead of failing.
pub fn emit(text: impl std::fmt::Display) -> Result<(), Failure> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match write!(out, "{text}").and_then(|()| out.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(Failure::Run(anyhow::anyhow!(
            "cannot write the output: {e}"
        ))),
        _ => Ok(()),
    }
}

/// Writes one file of `dir`.
fn write_file(dir: &Path, name: &str, contents: &[u8]) -> Result<(), Failure> {
    let path = dir.join(name);
    std::fs::write(&path, contents).with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

/// The compiled model called `name`.
pub fn definition(name: &str) -> Result<&'static Definition, Failure> {
    compiled::by_name(name).ok_or_else(|| {
        let known: Vec<&str> = compiled::ALL.iter().map(|d| d.info.name).collect();
        Failure::Usage(format!(
            "unknown model `{name}`; the compiled models are {}",
            known.join(", ")
        ))
    })
}

#[cfg(test)]
mod tests {
    use super::{Setting, positive, speed};

    #[test]
    fn settings_take_si_values_or_units() {
        let s: Setting = "k_s=25kN/m".parse().unwrap();
        assert_eq!((s.name.as_str(), s.value.value), ("k_s", 25e3));
        assert_eq!(s.value.dimension, model_dsl::unit_dimension("N/m").ok());
        assert_eq!("k_s=3".parse::<Setting>().unwrap().value.dimension, None);
        assert!("k_s".parse::<Setting>().is_err());
        assert!("=3".parse::<Setting>().is_err());
        assert!("k=3 parsecs".parse::<Setting>().is_err());
    }

    #[test]
    fn a_report_with_a_figure_that_does_not_exist_is_refused_naming_it() {
        #[derive(serde::Serialize)]
        struct Figures {
            rms: f64,
            bands: Vec<f64>,
        }
        let fine = Figures {
            rms: 0.25,
            bands: vec![0.1, 0.2],
        };
        assert!(super::finite(&fine).is_ok());
        let inf = Figures {
            rms: 0.25,
            bands: vec![0.1, f64::INFINITY],
        };
        let Err(super::Failure::Run(e)) = super::finite(&inf) else {
            panic!("an infinite band passed");
        };
        assert!(e.to_string().contains("`.bands[1]`"), "{e}");
    }

    #[test]
    fn positive_numbers_only() {
        assert_eq!(positive("12.5"), Ok(12.5));
        assert!(positive("0").is_err() && positive("-3").is_err());
        assert!(positive("inf").is_err() && positive("fast").is_err());
    }

    #[test]
    fn speeds_are_km_per_hour_or_carry_their_unit() {
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b;
        assert!(close(speed("160").unwrap(), 160.0 / 3.6));
        assert!(close(speed("160km/h").unwrap(), 160.0 / 3.6));
        assert!(close(speed("44.4 m/s").unwrap(), 44.4));
        assert!(speed("160 kg").unwrap_err().contains("not a speed"));
        assert!(speed("0").is_err() && speed("-5").is_err() && speed("fast").is_err());
    }
}
