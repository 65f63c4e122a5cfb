//! What the subcommands share: the command-line options several of them take (defined once and
//! flattened into each), loading a model with `--set NAME=VALUE` changes checked against the
//! parameters' ranges, the frequency grid, writing files, and the two kinds of failure (bad
//! input, exit code 2; failed run, exit code 1).

pub mod compare;
pub mod fit;
pub mod matrices;
pub mod measured;
pub mod models;
pub mod modes;
pub mod ride;
pub mod sensitivity;
pub mod simulate;

use std::path::{Path, PathBuf};
use std::str::FromStr;

use anyhow::Context;
use model_dsl::units::Dimension;
use railride::models as compiled;
use railride::runtime::bands::{CoarseGrid, log_spaced};
use railride::runtime::modes::{Mode, Stability, not_stable};
use railride::runtime::response::IfUnstable;
use railride::runtime::spectra::{AxleCoherence, ComponentSet, Track, TrackSpectrum};
use railride::runtime::{Definition, Model, ModelInfo};
use serde::Serialize;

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

/// `NAME=VALUE`, the value in SI or with a unit (`k_s=25kN/m`, `speed=160km/h`).
#[derive(Clone, Debug)]
pub struct Setting {
    pub name: String,
    /// SI.
    pub value: f64,
    /// The dimension of the unit written; `None` for a bare number (taken as SI).
    pub dimension: Option<Dimension>,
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
        let quantity =
            model_dsl::parse_quantity(value.trim()).map_err(|e| format!("`{s}`: {e}"))?;
        Ok(Setting {
            name: name.to_string(),
            value: quantity.value,
            dimension: quantity.dimension,
            written: value.trim().to_string(),
        })
    }
}

/// A positive, finite number (a speed or a frequency).
fn positive(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v > 0.0 && v.is_finite() => Ok(v),
        Ok(v) => Err(format!("must be a positive number, not {v}")),
        Err(_) => Err(format!("`{text}` is not a number")),
    }
}

/// The model and its parameter changes.
#[derive(clap::Args)]
pub struct ModelArgs {
    /// The model (see `railride models`).
    #[arg(long, default_value = "rajdhani37")]
    pub model: String,
    /// Change a parameter: NAME=VALUE in SI units or with a unit (`c_bbf_z=50kN*s/m`); each
    /// value is checked against the parameter's range. Repeatable.
    #[arg(long = "set", value_name = "PARAM=VALUE")]
    pub set: Vec<Setting>,
}

/// The running speed.
#[derive(clap::Args)]
pub struct SpeedArgs {
    /// Running speed in km/h; default: the model's running speed, else 130.
    #[arg(long, value_name = "KMH", value_parser = positive, allow_negative_numbers = true)]
    pub speed: Option<f64>,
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

/// The speed and the track of a ride analysis.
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
}

/// The track of a run as the JSON reports give it.
#[derive(Serialize)]
pub struct TrackJson {
    /// The spectrum's spec string.
    pub track: String,
    pub track_description: String,
    /// The track components that enter.
    pub components: Vec<&'static str>,
    pub axle_coherence: &'static str,
}

impl TrackJson {
    /// The spec with the components and the coherence:
    /// `fra:5 (vertical, alignment; full axle coherence)`.
    pub fn short(&self) -> String {
        format!(
            "{} ({}; {} axle coherence)",
            self.track,
            self.components.join(", "),
            self.axle_coherence
        )
    }

    pub fn of(track: &Track) -> TrackJson {
        TrackJson {
            track: track.spectrum().to_string(),
            track_description: track.describe(),
            components: track.components().iter().map(|c| c.word()).collect(),
            axle_coherence: track.coherence().word(),
        }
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

/// One mode as the commands report it.
#[derive(Serialize)]
pub struct ModeJson {
    pub name: String,
    /// Undamped natural frequency |λ|/2π, Hz.
    pub frequency_hz: f64,
    pub damping_ratio: f64,
    /// Re λ, 1/s.
    pub real: f64,
    /// Im λ, rad/s.
    pub imag: f64,
    pub dominant: Vec<&'static str>,
    /// Whether the mode decays (`stability` is "stable").
    pub stable: bool,
    /// "stable", "marginal" or "unstable".
    pub stability: &'static str,
    pub aperiodic: bool,
    /// How many modes share this eigenvalue (1: a simple one).
    pub multiplicity: usize,
}

impl ModeJson {
    pub fn of(info: &ModelInfo, m: &Mode) -> ModeJson {
        ModeJson {
            name: m.name(info),
            frequency_hz: m.natural_frequency,
            damping_ratio: m.damping_ratio,
            real: m.eigenvalue.re,
            imag: m.eigenvalue.im,
            dominant: m
                .dominant
                .iter()
                .map(|p| info.coordinates[p.coordinate].name)
                .collect(),
            stable: m.stability == Stability::Stable,
            stability: m.stability.word(),
            aperiodic: m.is_aperiodic(),
            multiplicity: m.multiplicity,
        }
    }
}

/// The first line of the text of an analysis that was allowed to go on with a vehicle that is
/// not stable at speed V (m/s); `None` for a stable one.
pub fn instability_warning(info: &ModelInfo, speed: f64, mode: Option<&Mode>) -> Option<String> {
    let mode = mode.filter(|m| m.stability != Stability::Stable)?;
    Some(format!(
        "WARNING (--allow-unstable): {}. The figures below are those of a response that never settles; they describe no real ride.\n",
        not_stable(speed, mode, &mode.name(info))
    ))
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
    /// Creates the output folder, if any, and checks that a file can be written there, before
    /// any work.
    pub fn folder(&self) -> Result<Option<&Path>, Failure> {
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

    /// Prints `report` as JSON with `--json`, else as text, and names the folder written.
    pub fn print<R: Serialize + std::fmt::Display>(&self, report: &R) -> Result<(), Failure> {
        if self.json {
            print_json(report)
        } else {
            emit(report)?;
            match &self.out {
                Some(dir) => emit(format!("\nwrote {}\n", dir.display())),
                None => Ok(()),
            }
        }
    }
}

/// Prints one JSON object, refusing one that holds `null`: every key of railride's JSON holds a
/// value, and serde writes a NaN or an infinity as `null`, so a `null` is a figure that does not
/// exist and must not reach a script as if it did.
pub fn print_json(value: &impl Serialize) -> Result<(), Failure> {
    // Checked on a tree, printed from the value itself so the keys keep their order.
    let tree = serde_json::to_value(value).context("cannot write JSON")?;
    if let Some(path) = null_at(&tree, "") {
        return Err(Failure::Run(anyhow::anyhow!(
            "the result has no finite value at `{path}`; nothing was written"
        )));
    }
    let text = serde_json::to_string_pretty(value).context("cannot write JSON")?;
    emit(format!("{text}\n"))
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
pub fn write_file(dir: &Path, name: &str, contents: &[u8]) -> Result<(), Failure> {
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

/// The model of `args` with its settings applied, each checked against its parameter's unit and
/// range.
pub fn load_model(args: &ModelArgs) -> Result<Model, Failure> {
    let mut model = Model::new(definition(&args.model)?);
    for s in &args.set {
        let parameter = model
            .info()
            .parameter_index(&s.name)
            .map(|i| model.info().parameters[i]);
        if let (Some(p), Some(written)) = (parameter, s.dimension) {
            let expected = model_dsl::unit_dimension(p.unit).map_err(|e| {
                Failure::Run(anyhow::anyhow!(
                    "the unit `{}` of parameter {} is not understood: {e}",
                    p.unit,
                    p.name
                ))
            })?;
            if written != expected {
                let expected = match expected.name() {
                    Some(name) => format!("{name} ({})", p.unit),
                    None => expected.describe(),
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
        }
        model.set(&s.name, s.value).map_err(|e| {
            Failure::Usage(format!(
                "--set {}: {e}; `railride models` lists them",
                s.name
            ))
        })?;
    }
    Ok(model)
}

/// Sets the running speed from `--speed` (km/h) and returns the speed of the analysis, m/s: the
/// model's running speed, or 130 km/h for a model without one.
pub fn apply_speed(model: &mut Model, speed: &SpeedArgs) -> Result<f64, Failure> {
    if let Some(kmh) = speed.speed {
        model
            .set_speed(kmh / KMH)
            .map_err(|e| Failure::Usage(format!("--speed: {e}")))?;
    }
    Ok(model.speed())
}

#[cfg(test)]
mod tests {
    use super::{Setting, positive};

    #[test]
    fn settings_take_si_values_or_units() {
        let s: Setting = "k_s=25kN/m".parse().unwrap();
        assert_eq!((s.name.as_str(), s.value), ("k_s", 25e3));
        assert_eq!(s.dimension, model_dsl::unit_dimension("N/m").ok());
        assert_eq!("k_s=3".parse::<Setting>().unwrap().dimension, None);
        assert!("k_s".parse::<Setting>().is_err());
        assert!("=3".parse::<Setting>().is_err());
        assert!("k=3 parsecs".parse::<Setting>().is_err());
    }

    #[test]
    fn positive_numbers_only() {
        assert_eq!(positive("12.5"), Ok(12.5));
        assert!(positive("0").is_err() && positive("-3").is_err());
        assert!(positive("inf").is_err() && positive("fast").is_err());
    }
}
