//! `railride report`: one self-contained HTML page of a vehicle for the people who read a ride
//! study without running the tool — the summary and its verdicts, the assumptions and every
//! parameter, the modes with a drawing of each, stability against speed, the ride, the
//! sensitivity and, with records, the comparison and the fit.
//!
//! Every figure on the page is the one the matching command prints: the page runs those
//! commands themselves (`ride`, `modes`, `modes --speeds`, `sensitivity`, `compare`), their
//! arguments parsed from the report's own options by the same parsers, and reads their JSON
//! reports and their charts. The page is one file: CSS and SVG inline, no script, no font and no
//! address outside it, so that it opens anywhere and survives being mailed. Its markup comes
//! from maud, which escapes every text by construction.

use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};

use anyhow::Context;
use clap::FromArgMatches;
use maud::{DOCTYPE, Markup, PreEscaped, html};
use railride::runtime::comfort::{self, SperlingGrade};
use railride::runtime::modes::modes as eigenmodes;
use railride::runtime::{Definition, ModelInfo};
use serde::Serialize;
use serde::de::DeserializeOwned;

use super::{Command, Failure, Options, OutputArgs, definition};
use crate::charts::{self, Series, Style};
use crate::drawing;
use crate::report::{File, Report};

/// The folder the page goes to unless `--out` says otherwise.
const FOLDER: &str = "report";

/// How many of the least-damped modes the stability chart follows over speed.
const FOLLOWED_MODES: usize = 4;

#[derive(clap::Args)]
pub struct Args {
    /// The model (see `railride models`).
    #[arg(long, default_value = "rajdhani37")]
    model: String,
    /// Change a parameter, as for the other commands: NAME=VALUE in SI units or with a unit.
    /// Repeatable; the page highlights each change.
    #[arg(long = "set", value_name = "PARAM=VALUE")]
    set: Vec<String>,
    /// Running speed, as for `ride` [default: the model's].
    #[arg(long, value_name = "SPEED", allow_negative_numbers = true)]
    speed: Option<String>,
    /// Track irregularity spectrum, as for `ride` [default: default].
    #[arg(long, value_name = "SPEC")]
    track: Option<String>,
    /// Track components that enter, as for `ride` [default: all the spectrum defines].
    #[arg(long, value_name = "LIST")]
    components: Option<String>,
    /// How successive axles' inputs are related, as for `ride` [default: full].
    #[arg(long, value_name = "HOW")]
    axle_coherence: Option<String>,
    /// The speeds scanned for the critical speed and the stability chart, km/h, as for
    /// `modes --speeds`.
    #[arg(long, value_name = "FROM:TO:STEP", default_value = "10:400:10")]
    speeds: String,
    /// The parameter group of the sensitivity section [default: every group of the model, or
    /// every parameter of a model without groups].
    #[arg(long, value_name = "NAME")]
    group: Option<String>,
    /// A measured record to compare with the model, as for `compare --measured`. Repeatable.
    #[arg(long, value_name = "FILE")]
    measured: Vec<PathBuf>,
    /// A `fit --out` result (its fit.json), whose fitted parameters and their uncertainty the
    /// page shows.
    #[arg(long, value_name = "FIT.json")]
    fit: Option<PathBuf>,
    #[command(flatten)]
    output: OutputArgs,
}

/// `report`'s arguments with the output folder defaulted, as [`super::execute`] takes them.
pub struct ReportCommand<'a> {
    args: &'a Args,
    output: OutputArgs,
}

impl Args {
    /// The command as it runs: into `--out`, or `report/`.
    pub fn command(&self) -> ReportCommand<'_> {
        ReportCommand {
            args: self,
            output: OutputArgs {
                out: Some(
                    self.output
                        .out
                        .clone()
                        .unwrap_or_else(|| PathBuf::from(FOLDER)),
                ),
                json: self.output.json,
            },
        }
    }

    /// The model's options alone (`modes --speeds` takes no speed).
    fn model_options(&self) -> Vec<String> {
        let mut argv = vec!["--model".to_string(), self.model.clone()];
        for s in &self.set {
            argv.extend(["--set".to_string(), s.clone()]);
        }
        argv
    }

    /// The model's options and the speed (`modes` takes no track).
    fn at_speed(&self) -> Vec<String> {
        let mut argv = self.model_options();
        with_optional(&mut argv, &[("--speed", &self.speed)]);
        argv
    }

    /// The options every analysis of the track shares, as a command line.
    fn operating_point(&self) -> Vec<String> {
        let mut argv = self.at_speed();
        with_optional(
            &mut argv,
            &[
                ("--track", &self.track),
                ("--components", &self.components),
                ("--axle-coherence", &self.axle_coherence),
            ],
        );
        argv
    }
}

/// `argv` with each option that has a value.
fn with_optional(argv: &mut Vec<String>, options: &[(&str, &Option<String>)]) {
    for (flag, value) in options {
        if let Some(v) = value {
            argv.extend([flag.to_string(), v.clone()]);
        }
    }
}

impl Command for ReportCommand<'_> {
    type Report = Page;

    fn options(&self) -> Options<'_> {
        Options {
            output: &self.output,
            model: None,
        }
    }

    fn inputs(&self) -> Vec<&Path> {
        let mut inputs: Vec<&Path> = self.args.measured.iter().map(PathBuf::as_path).collect();
        inputs.extend(self.args.fit.as_deref());
        inputs
    }

    fn run(&self) -> Result<Page, Failure> {
        Page::make(self.args)
    }
}

/// A command's report as the page reads it: its JSON, and its files (the charts).
struct Ran {
    json: serde_json::Value,
    files: Vec<File>,
}

impl Ran {
    /// The report as the view `T` of its JSON.
    fn view<T: DeserializeOwned>(&self, what: &str) -> Result<T, Failure> {
        serde_json::from_value(self.json.clone())
            .with_context(|| format!("the report of `{what}` has not the keys the page reads"))
            .map_err(Failure::Run)
    }

    /// The SVG file `name` of the command's files, if it wrote one.
    fn svg(&self, name: &str) -> Option<Markup> {
        self.files
            .iter()
            .find(|f| f.name == name)
            .map(|f| PreEscaped(String::from_utf8_lossy(&f.contents).into_owned()))
    }
}

/// The arguments `T` of command `name`, parsed from `argv` by their own parser.
fn parse<T: clap::Args + FromArgMatches>(
    name: &'static str,
    argv: &[String],
) -> Result<T, Failure> {
    let parser =
        T::augment_args(clap::Command::new(name).no_binary_name(true)).allow_negative_numbers(true);
    parser
        .try_get_matches_from(argv)
        .and_then(|matches| T::from_arg_matches(&matches))
        .map_err(|e| Failure::Usage(format!("{name}: {}", super::clap_message(&e))))
}

/// Whether the page shows a command's charts, which are then made; the sweep over speeds has
/// none to show.
#[derive(Clone, Copy, PartialEq)]
enum Charts {
    Shown,
    None,
}

/// Runs the command whose arguments are `T`, parsed from `argv`, and keeps its report.
fn run<T>(name: &'static str, argv: &[String], charts: Charts) -> Result<Ran, Failure>
where
    T: clap::Args + FromArgMatches + Command,
{
    let report = parse::<T>(name, argv)?.run()?;
    let json = serde_json::to_value(&report).context("the report's JSON")?;
    super::finite_tree(&json)?;
    let files = match charts {
        Charts::Shown => report.files()?,
        Charts::None => Vec::new(),
    };
    Ok(Ran { json, files })
}

/// The model and speed options of the report, as `ride` reads them: for the drawings, which
/// need the mode shapes that no report prints.
#[derive(clap::Args)]
struct Vehicle {
    #[command(flatten)]
    model: super::ModelArgs,
    #[command(flatten)]
    speed: super::SpeedArgs,
}

/// The page, and the summary that `--json` and the text give of it.
#[derive(Serialize)]
pub struct Page {
    model: &'static str,
    /// The page, inside the output folder.
    file: String,
    speed_kmh: f64,
    stability: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    critical_speed_kmh: Option<f64>,
    sections: Vec<&'static str>,
    /// The page's size, bytes.
    bytes: usize,
    #[serde(skip)]
    html: String,
}

impl fmt::Display for Page {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{} at {:.1} km/h: {} ({} kB), sections {}",
            self.model,
            self.speed_kmh,
            self.file,
            self.bytes.div_ceil(1000),
            self.sections.join(", ")
        )?;
        match self.critical_speed_kmh {
            Some(v) => writeln!(f, "{}; critical speed {v:.1} km/h", self.stability),
            None => writeln!(f, "{}", self.stability),
        }
    }
}

impl Report for Page {
    fn files(&self) -> Result<Vec<File>, Failure> {
        Ok(vec![File::new("index.html", self.html.clone())])
    }
}

// ---- The views of the commands' JSON that the page reads ----------------------------------

#[derive(serde::Deserialize)]
struct ModelView {
    model: String,
    description: String,
    parameters: Vec<ParameterView>,
}

#[derive(serde::Deserialize)]
struct ParameterView {
    name: String,
    value: f64,
    unit: String,
    written: String,
    #[serde(default)]
    range: Option<String>,
    description: String,
    #[serde(default)]
    source: Option<String>,
}

impl ParameterView {
    /// A value the model file states as assumed, or gives no source for.
    fn assumed(&self) -> bool {
        self.source
            .as_deref()
            .is_none_or(|s| s.trim_start().to_lowercase().starts_with("assumed"))
    }
}

#[derive(serde::Deserialize)]
struct ModeView {
    name: String,
    frequency_hz: f64,
    damping_ratio: f64,
    real: f64,
    imag: f64,
    stability: String,
    multiplicity: usize,
    dominant: Vec<String>,
}

#[derive(serde::Deserialize)]
struct ModesView {
    modes: Vec<ModeView>,
}

#[derive(serde::Deserialize)]
struct CriticalView {
    range_kmh: [f64; 2],
    found: bool,
    #[serde(default)]
    critical_speed_kmh: Option<f64>,
    #[serde(default)]
    stable_below_kmh: Option<f64>,
    #[serde(default)]
    mode: Option<ModeView>,
}

#[derive(serde::Deserialize)]
struct RideView {
    speed_kmh: f64,
    track: String,
    track_description: String,
    outputs: BTreeMap<String, RideOutput>,
    en12299_n_mv_estimate: BTreeMap<String, f64>,
    no_response: Vec<String>,
    stability: String,
    #[serde(default)]
    least_damped: Option<ModeView>,
    #[serde(default)]
    along_car: Vec<StationView>,
    #[serde(default)]
    along_car_moved_by: Vec<String>,
}

/// One station of `ride`'s `along_car`.
#[derive(serde::Deserialize)]
struct StationView {
    x_m: f64,
    place: Option<String>,
    vertical: Option<ReadingView>,
    lateral: Option<ReadingView>,
    n_mv: Option<f64>,
}

#[derive(serde::Deserialize)]
struct ReadingView {
    sperling_wz: f64,
    iso2631_weighted_rms: f64,
}

#[derive(serde::Deserialize)]
struct RideOutput {
    direction: String,
    rms: f64,
    sperling_wz: f64,
    iso2631_weighted_rms: f64,
    weighting: String,
    uncomfortable_hz: Vec<[f64; 2]>,
    bands: Vec<BandView>,
}

#[derive(serde::Deserialize)]
struct BandView {
    nominal_hz: f64,
    #[serde(default)]
    rms: f64,
    limit_8h: f64,
    exceeds: bool,
}

#[derive(serde::Deserialize)]
struct SensitivityView {
    outputs: Vec<String>,
    studies: Vec<StudyView>,
}

#[derive(serde::Deserialize)]
struct StudyView {
    parameter: String,
    description: String,
    elasticity: BTreeMap<String, f64>,
    elasticity_wz: BTreeMap<String, f64>,
}

#[derive(serde::Deserialize)]
struct CompareView {
    measured: String,
    fmin_hz: f64,
    fmax_hz: f64,
    duration_s: f64,
    outputs: BTreeMap<String, CompareOutput>,
}

#[derive(serde::Deserialize)]
struct CompareOutput {
    channel: String,
    misfit: f64,
    rms_measured: f64,
    rms_predicted: f64,
    bands: Vec<CompareBand>,
}

#[derive(serde::Deserialize)]
struct CompareBand {
    nominal_hz: String,
    #[serde(default)]
    ratio: Option<f64>,
}

#[derive(serde::Deserialize)]
struct FitView {
    measured: String,
    parameters: Vec<FittedView>,
    #[serde(default)]
    determined: Vec<DeterminedView>,
    misfit_before: f64,
    misfit_after: f64,
    adequacy: AdequacyView,
    converged: bool,
}

#[derive(serde::Deserialize)]
struct FittedView {
    name: String,
    unit: String,
    initial: f64,
    fitted: f64,
    #[serde(default)]
    std_error: Option<f64>,
    identified: bool,
    at_bound: bool,
}

#[derive(serde::Deserialize)]
struct DeterminedView {
    combination: String,
    #[serde(default)]
    relative_std_error: Option<f64>,
}

#[derive(serde::Deserialize)]
struct AdequacyView {
    expected_misfit: f64,
    ratio: f64,
    adequate: bool,
}

// ---- The page -------------------------------------------------------------------------------

/// The sections of the page, with their anchors.
const SECTIONS: [(&str, &str); 7] = [
    ("summary", "Summary"),
    ("parameters", "Assumptions and parameters"),
    ("modes", "Modes"),
    ("stability", "Stability"),
    ("ride", "Ride"),
    ("sensitivity", "Sensitivity"),
    ("measured", "Measured"),
];

impl Page {
    fn make(args: &Args) -> Result<Page, Failure> {
        let info = &definition(&args.model)?.info;
        let at = args.operating_point();
        let ride = run::<super::ride::Args>("ride", &at, Charts::Shown)?;
        let ride_view: RideView = ride.view("ride")?;
        let modes = run::<super::modes::Args>("modes", &args.at_speed(), Charts::None)?;
        let modes_view: ModesView = modes.view("modes")?;
        // A model without a running speed has matrices that no speed changes: nothing to scan.
        let critical_view: Option<CriticalView> = match info.running_speed() {
            Some(_) => Some(
                run::<super::modes::Args>(
                    "modes",
                    &with(&args.model_options(), &["--speeds", &args.speeds]),
                    Charts::None,
                )?
                .view("modes --speeds")?,
            ),
            None => None,
        };
        let sweep = match &critical_view {
            Some(critical) => stability_sweep(args, critical)?,
            None => Vec::new(),
        };
        // One study per group (the one asked, or each of the model's, or every parameter of a
        // model without groups). A study may fail where the others do not (a step of a
        // geometry parameter that makes the vehicle unstable): its part then says why.
        let groups: Vec<Option<&str>> = match &args.group {
            Some(g) => vec![Some(g.as_str())],
            None if info.declarations.groups.is_empty() => vec![None],
            None => info
                .declarations
                .groups
                .iter()
                .map(|g| Some(g.name))
                .collect(),
        };
        let mut studies = Vec::new();
        for group in groups {
            let argv = match group {
                Some(g) => with(&at, &["--group", g]),
                None => at.clone(),
            };
            let study = match run::<super::sensitivity::Args>("sensitivity", &argv, Charts::Shown) {
                Ok(ran) => ran.view("sensitivity").map(|view| Ok((ran, view)))?,
                Err(Failure::Run(e)) => Err(format!("{e:#}")),
                Err(Failure::Usage(e)) => return Err(Failure::Usage(e)),
            };
            studies.push((group, study));
        }
        let models = run::<super::models::Args>(
            "models",
            &with(&[], &["--model", &args.model]),
            Charts::None,
        )?;
        let model_view: Vec<ModelView> = models.view("models")?;
        let model_view = model_view
            .into_iter()
            .next()
            .context("`models` listed no model")?;
        let mut compared = Vec::new();
        for file in &args.measured {
            let argv = with(&at, &["--measured", &file.display().to_string()]);
            let ran = run::<super::compare::Args>("compare", &argv, Charts::Shown)?;
            let view: CompareView = ran.view("compare")?;
            compared.push((ran, view));
        }
        let fit = match &args.fit {
            Some(path) => Some(read_fit(path)?),
            None => None,
        };
        // The drawings need the shapes, which no report prints: they come from the modes of the
        // same model at the same speed, by the function `modes` runs.
        let vehicle = parse::<Vehicle>("report", &args.at_speed())?;
        let mut model = vehicle.model.load()?;
        vehicle.speed.apply(&mut model)?;
        let shapes = eigenmodes(&model.matrices())
            .map_err(|e| anyhow::anyhow!("eigenmodes of {}: {}", info.name, e.named(info)))?;

        let body = html! {
            (summary(args, definition(&args.model)?, &model_view, &ride_view, critical_view.as_ref()))
            (parameters(args, &model_view))
            (modes_section(info, &modes_view, &shapes, model.speed(), &changed_geometry(args, info)))
            (stability_section(critical_view.as_ref(), &sweep, ride_view.speed_kmh)?)
            (ride_section(info, &ride, &ride_view))
            (sensitivity_section(info, &studies))
            (measured_section(&compared, fit.as_ref()))
        };
        let html = document(info, body).into_string();
        let out = args
            .output
            .out
            .clone()
            .unwrap_or_else(|| PathBuf::from(FOLDER));
        Ok(Page {
            model: info.name,
            file: out.join("index.html").display().to_string(),
            speed_kmh: ride_view.speed_kmh,
            stability: ride_view.stability.clone(),
            critical_speed_kmh: critical_view.as_ref().and_then(|c| c.critical_speed_kmh),
            sections: SECTIONS.iter().map(|s| s.0).collect(),
            bytes: html.len(),
            html,
        })
    }
}

/// `argv` followed by `more`.
fn with(argv: &[String], more: &[&str]) -> Vec<String> {
    argv.iter()
        .cloned()
        .chain(more.iter().map(|s| s.to_string()))
        .collect()
}

/// The damping ratios of the least-damped modes at each speed of the scan, by `modes --speed`:
/// (speed km/h, the ratios, smallest first).
fn stability_sweep(args: &Args, critical: &CriticalView) -> Result<Vec<(f64, Vec<f64>)>, Failure> {
    let [from, to] = critical.range_kmh;
    let steps = 40;
    let mut sweep = Vec::with_capacity(steps + 1);
    for i in 0..=steps {
        let v = from + (to - from) * i as f64 / steps as f64;
        let argv = with(&args.model_options(), &["--speed", &format!("{v}km/h")]);
        let view: ModesView =
            run::<super::modes::Args>("modes", &argv, Charts::None)?.view("modes")?;
        let mut ratios: Vec<f64> = view
            .modes
            .iter()
            .filter(|m| m.frequency_hz > 0.0)
            .map(|m| m.damping_ratio)
            .collect();
        ratios.sort_by(f64::total_cmp);
        ratios.truncate(FOLLOWED_MODES);
        sweep.push((v, ratios));
    }
    Ok(sweep)
}

fn read_fit(path: &Path) -> Result<FitView, Failure> {
    let usage = |what: String| Failure::Usage(format!("--fit {}: {what}", path.display()));
    let text = std::fs::read_to_string(path).map_err(|e| usage(e.to_string()))?;
    serde_json::from_str(&text).map_err(|e| usage(format!("not a fit.json of `fit --out`: {e}")))
}

/// The page around `body`: head, style and the table of contents.
fn document(info: &ModelInfo, body: Markup) -> Markup {
    html! {
        (DOCTYPE)
        html lang="en" {
            head {
                meta charset="utf-8";
                meta name="viewport" content="width=device-width, initial-scale=1";
                title { "railride report: " (info.name) }
                style { (PreEscaped(STYLE)) }
            }
            body {
                header {
                    h1 { (info.name) }
                    p.description { (info.description) }
                    nav {
                        @for (anchor, title) in SECTIONS {
                            a href={ "#" (anchor) } { (title) }
                        }
                    }
                }
                main { (body) }
                footer {
                    "railride " (env!("CARGO_PKG_VERSION"))
                    " — every figure is the one the matching command prints (ride, modes, sensitivity, compare)."
                }
            }
        }
    }
}

/// The page's style: readable on a phone and on a desk, tables that scroll rather than
/// overflow, charts that scale to the column.
const STYLE: &str = "
body { font-family: system-ui, sans-serif; margin: 0 auto; max-width: 70rem; padding: 0 1rem 2rem; color: #222; line-height: 1.4; }
header { border-bottom: 2px solid #345; margin-bottom: 1rem; }
h1 { margin-bottom: 0; }
h2 { border-bottom: 1px solid #bbb; margin-top: 2.5rem; }
nav { display: flex; flex-wrap: wrap; gap: 0.4rem 1rem; padding: 0.5rem 0; }
nav a { color: #246; }
.description { margin-top: 0.2rem; color: #555; }
.scroll { overflow-x: auto; max-width: 100%; }
table { border-collapse: collapse; margin: 0.5rem 0 1rem; font-size: 0.9rem; }
th, td { border-bottom: 1px solid #ddd; padding: 0.2rem 0.6rem; text-align: left; vertical-align: top; }
td.n { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr.set td { background: #fff3c4; }
tr.assumed td:first-child::after { content: ' (assumed)'; color: #a60; font-size: 0.8rem; }
.bad { color: #b00; font-weight: bold; }
.good { color: #070; }
.note { color: #555; font-size: 0.9rem; }
figure { margin: 0.5rem 0 1rem; }
figure svg { max-width: 100%; height: auto; display: block; }
figcaption { font-size: 0.85rem; color: #444; }
.modes { display: grid; grid-template-columns: repeat(auto-fill, minmax(18rem, 1fr)); gap: 0.8rem; }
.modes figure { border: 1px solid #ddd; padding: 0.4rem; margin: 0; }
dl { display: grid; grid-template-columns: max-content 1fr; gap: 0.2rem 1rem; }
dt { font-weight: bold; }
dd { margin: 0; overflow-wrap: anywhere; }
code { word-break: break-all; }
@media (max-width: 40rem) { dl { grid-template-columns: 1fr; } dd { margin-left: 1rem; } }
";

/// A number cell: its value shown to `digits` significant digits, the exact value kept in
/// `data-value` for whoever checks it against the command's JSON.
fn number(value: f64, digits: usize) -> Markup {
    html! { td.n data-value=(value) { (significant(value, digits)) } }
}

/// `value` to `digits` significant digits, in plain decimals where they read well.
fn significant(value: f64, digits: usize) -> String {
    if value == 0.0 {
        return "0".to_string();
    }
    let magnitude = value.abs().log10().floor() as i32;
    if !(-3..6).contains(&magnitude) {
        return format!("{value:.prec$e}", prec = digits.saturating_sub(1));
    }
    let decimals = (digits as i32 - 1 - magnitude).max(0) as usize;
    format!("{value:.decimals$}")
}

fn summary(
    args: &Args,
    definition: &Definition,
    model: &ModelView,
    ride: &RideView,
    critical: Option<&CriticalView>,
) -> Markup {
    let info = &definition.info;
    let places: Vec<(&str, f64)> = ride
        .en12299_n_mv_estimate
        .iter()
        .map(|(p, v)| (p.as_str(), *v))
        .collect();
    html! {
        section id="summary" {
            h2 { "Summary" }
            dl {
                dt { "Model" } dd { (model.model) " — " (model.description) }
                dt { "Speed" } dd { (significant(ride.speed_kmh, 4)) " km/h" }
                dt { "Track" } dd { (ride.track) ": " (ride.track_description) }
                dt { "Stability at this speed" } dd {
                    span class=(if ride.stability == "stable" { "good" } else { "bad" }) { (ride.stability) }
                    @if let Some(m) = &ride.least_damped {
                        "; least-damped mode " (m.name) " at " (significant(m.frequency_hz, 4))
                        " Hz, damping ratio " (significant(m.damping_ratio, 3))
                    }
                }
                dt { "Critical speed" } dd {
                    @match critical {
                        None => { "none: the model declares no running speed, so no matrix depends on it" }
                        Some(c) => {
                            @match c.critical_speed_kmh {
                                Some(v) => { (significant(v, 4)) " km/h"
                                    @if let Some(m) = &c.mode { " (" (m.name) ")" } }
                                None => { "none between " (c.range_kmh[0]) " and " (c.range_kmh[1]) " km/h" }
                            }
                        }
                    }
                }
                dt { "Model file" } dd { "models/" (info.name) ".lag, SHA-256 " code id="model-sha256" { (definition.source_sha256) } }
                dt { "railride" } dd { (env!("CARGO_PKG_VERSION")) }
                dt { "Date" } dd { (today()) }
                @if !args.set.is_empty() {
                    dt { "Changed" } dd { (args.set.join(", ")) }
                }
            }
            h3 { "Verdict per output" }
            div.scroll { table {
                thead { tr {
                    th { "output" } th { "rms m/s²" } th { "Wz" } th { "Sperling" }
                    th { "ISO 2631 8-h reduced comfort boundary" }
                } }
                tbody {
                    @for output in info.outputs {
                        @if let Some(o) = ride.outputs.get(output.name) {
                            tr {
                                td { (output.name) }
                                (number(o.rms, 4))
                                (number(o.sperling_wz, 3))
                                td { (SperlingGrade::of(o.sperling_wz).map_or("—", |g| g.as_str())) }
                                td {
                                    @if o.uncomfortable_hz.is_empty() {
                                        span.good { "within" }
                                    } @else {
                                        span.bad { "exceeded" } " in " (ranges(&o.uncomfortable_hz))
                                    }
                                }
                            }
                        }
                    }
                }
            } }
            @if !places.is_empty() {
                p { "EN 12299 mean comfort, estimated from the PSD: "
                    @for (i, (place, n_mv)) in places.iter().enumerate() {
                        @if i > 0 { ", " }
                        (place) " N_MV ≈ " span data-value=(n_mv) { (significant(*n_mv, 3)) }
                        " (" (comfort::n_mv_comfort(*n_mv)) ")"
                    }
                }
            }
            @if !ride.no_response.is_empty() {
                p.note { (ride.no_response.join(", ")) " do not respond to the track components that enter: their figures are 0, not a judgement of their ride." }
            }
        }
    }
}

/// "1.6–2.5 Hz, 10–16 Hz".
fn ranges(ranges: &[[f64; 2]]) -> String {
    let parts: Vec<String> = ranges
        .iter()
        .map(|[lo, hi]| format!("{}–{} Hz", significant(*lo, 3), significant(*hi, 3)))
        .collect();
    parts.join(", ")
}

/// Today's date (UTC), YYYY-MM-DD.
fn today() -> String {
    let days = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs() / 86_400) as i64;
    // Howard Hinnant's civil-from-days.
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!("{year:04}-{month:02}-{day:02}")
}

fn parameters(args: &Args, model: &ModelView) -> Markup {
    let set: BTreeMap<&str, &str> = args
        .set
        .iter()
        .filter_map(|s| s.split_once('='))
        .map(|(n, v)| (n.trim(), v.trim()))
        .collect();
    // The assumed values first: they are what a reviewer questions.
    let mut ordered: Vec<&ParameterView> =
        model.parameters.iter().filter(|p| p.assumed()).collect();
    ordered.extend(model.parameters.iter().filter(|p| !p.assumed()));
    let assumed = model.parameters.iter().filter(|p| p.assumed()).count();
    html! {
        section id="parameters" {
            h2 { "Assumptions and parameters" }
            p { (model.parameters.len()) " parameters, " (assumed)
                " of them assumed (the model file says so, or gives no source): those come first. "
                @if !set.is_empty() { "Values changed on the command line are highlighted." } }
            div.scroll { table {
                thead { tr { th { "name" } th { "value as written" } th { "SI" } th { "unit" }
                    th { "range" } th { "description" } th { "source" } } }
                tbody {
                    @for p in ordered {
                        @let changed = set.get(p.name.as_str());
                        tr class={ @if changed.is_some() { "set " } @if p.assumed() { "assumed" } } {
                            td { (p.name) }
                            td { @match changed { Some(v) => { (v) " (file: " (p.written) ")" }, None => { (p.written) } } }
                            (number(p.value, 6))
                            td { (p.unit) }
                            td { (p.range.as_deref().unwrap_or("any")) }
                            td { (p.description) }
                            td { (p.source.as_deref().unwrap_or("—")) }
                        }
                    }
                }
            } }
        }
    }
}

/// The parameters changed by `--set` that the bodies' places are written in: the drawings,
/// made at the file's values, do not show those changes.
fn changed_geometry(args: &Args, info: &ModelInfo) -> Vec<&'static str> {
    let mut changed: Vec<&'static str> = info
        .declarations
        .bodies
        .iter()
        .flat_map(|b| b.parameters.iter().map(|&i| info.parameters[i].name))
        .filter(|name| {
            args.set
                .iter()
                .any(|s| s.split_once('=').is_some_and(|(n, _)| n.trim() == *name))
        })
        .collect();
    changed.sort_unstable();
    changed.dedup();
    changed
}

fn modes_section(
    info: &ModelInfo,
    view: &ModesView,
    shapes: &[railride::runtime::modes::Mode],
    speed: f64,
    changed_geometry: &[&str],
) -> Markup {
    let drawn: Vec<_> = drawing::drawn(info, shapes)
        .into_iter()
        .filter_map(|i| Some((i, view.modes.get(i)?, &shapes[i])))
        .collect();
    html! {
        section id="modes" {
            h2 { "Modes" }
            p { (view.modes.len()) " modes at " (significant(speed * super::KMH, 4)) " km/h, by natural frequency." }
            div.scroll { table id="modes-table" {
                thead { tr { th { "#" } th { "mode" } th { "frequency Hz" } th { "damping ratio" }
                    th { "Re λ 1/s" } th { "Im λ rad/s" } th { "stability" } th { "dominant coordinates" } } }
                tbody {
                    @for (i, m) in view.modes.iter().enumerate() {
                        tr {
                            td.n { (i + 1) }
                            td { (m.name) @if m.multiplicity > 1 { " [one of " (m.multiplicity) "]" } }
                            (number(m.frequency_hz, 4))
                            (number(m.damping_ratio, 3))
                            (number(m.real, 4))
                            (number(m.imag, 4))
                            td class=(if m.stability == "stable" { "good" } else { "bad" }) { (m.stability) }
                            td { (m.dominant.join(", ")) }
                        }
                    }
                }
            } }
            h3 { "The lowest " (drawing::LOWEST.min(shapes.len())) " modes"
                @if drawn.len() > drawing::LOWEST.min(shapes.len()) { ", and the bending modes" } }
            p.note {
                "Each body drawn in side view (bounce, pitch, bending), plan view (lateral, yaw) and end view (roll), displaced by the mode shape at the instant of its largest motion, which is drawn as 6 % of the vehicle's largest extent; dashed: at rest. "
                @if info.declarations.bodies.is_empty() { "The model file places no body: a plain diagram, its bodies side by side in the file's order. " }
                @else { "Bodies where the model file places them, at its default values. " }
                @if !changed_geometry.is_empty() { span.bad { "Not to scale: " (changed_geometry.join(", ")) ", changed here, keep the file's values in the drawings." } }
            }
            div.modes {
                @for &(i, m, shape) in &drawn {
                    figure {
                        (drawing::mode(info, shape))
                        figcaption { (i + 1) ". " (m.name) ": " (significant(m.frequency_hz, 4)) " Hz, damping ratio " (significant(m.damping_ratio, 3)) }
                    }
                }
            }
        }
    }
}

fn stability_section(
    critical: Option<&CriticalView>,
    sweep: &[(f64, Vec<f64>)],
    service_kmh: f64,
) -> Result<Markup, Failure> {
    let Some(critical) = critical else {
        return Ok(html! {
            section id="stability" {
                h2 { "Stability" }
                p { "The model declares no running speed (`running_speed` in its file): no matrix of it depends on the speed, and its stability, that of the modes above, is the same at every speed." }
            }
        });
    };
    let ordinals = ["least-damped mode", "second", "third", "fourth"];
    let mut series: Vec<Series> = (0..FOLLOWED_MODES)
        .map(|k| Series {
            label: ordinals[k].to_string(),
            points: sweep
                .iter()
                .filter_map(|(v, ratios)| ratios.get(k).map(|&r| (*v, r)))
                .collect(),
            style: Style::Line,
        })
        .collect();
    let lowest = sweep
        .iter()
        .flat_map(|(_, r)| r.first().copied())
        .fold(0.0_f64, f64::min);
    let highest = sweep
        .iter()
        .flat_map(|(_, r)| r.last().copied())
        .fold(0.0_f64, f64::max);
    let mark = |label: String, v: f64| Series {
        label,
        points: vec![(v, lowest), (v, highest)],
        style: Style::Dashed,
    };
    series.push(mark(
        format!("service speed {} km/h", significant(service_kmh, 4)),
        service_kmh,
    ));
    if let Some(v) = critical.critical_speed_kmh {
        series.push(mark(
            format!("critical speed {} km/h", significant(v, 4)),
            v,
        ));
    }
    let chart = charts::linear(
        "Damping ratio of the least-damped modes against speed",
        "speed (km/h)",
        "damping ratio (1)",
        &series,
    )?;
    Ok(html! {
        section id="stability" {
            h2 { "Stability" }
            p {
                @match (critical.critical_speed_kmh, &critical.mode) {
                    (Some(v), Some(m)) => {
                        "Critical speed " span id="critical-speed" data-value=(v) { (significant(v, 4)) } " km/h"
                        @if let Some(below) = critical.stable_below_kmh { " (stable at " (significant(below, 4)) " km/h)" }
                        ": " (m.name) " at " (significant(m.imag / (2.0 * std::f64::consts::PI), 4)) " Hz goes unstable."
                    }
                    _ => { "No mode goes unstable between " (critical.range_kmh[0]) " and " (critical.range_kmh[1]) " km/h." }
                }
                @if !critical.found { " The scan found no critical speed." }
            }
            figure { (PreEscaped(chart)) figcaption { "The smallest damping ratios over the modes at each of 41 speeds (modes --speed); a ratio below 0 is an unstable mode. Dashed: the service and the critical speed." } }
        }
    })
}

fn ride_section(info: &ModelInfo, ride: &Ran, view: &RideView) -> Markup {
    let charts = [
        "vertical_psd.svg",
        "lateral_psd.svg",
        "vertical_bands.svg",
        "lateral_bands.svg",
    ];
    html! {
        section id="ride" {
            h2 { "Ride" }
            @for name in charts {
                @if let Some(svg) = ride.svg(name) { figure { (svg) } }
            }
            h3 { "Ride indices" }
            div.scroll { table id="indices" {
                thead { tr { th { "output" } th { "direction" } th { "rms m/s²" } th { "Wz" } th { "Sperling" }
                    th { "a_w m/s²" } th { "weighting" } th { "ISO 2631-1 (Annex C)" } } }
                tbody {
                    @for output in info.outputs {
                        @if let Some(o) = view.outputs.get(output.name) {
                            tr data-output=(output.name) {
                                td { (output.name) }
                                td { (o.direction) }
                                (number(o.rms, 4))
                                (number(o.sperling_wz, 3))
                                td { (SperlingGrade::of(o.sperling_wz).map_or("—", |g| g.as_str())) }
                                (number(o.iso2631_weighted_rms, 4))
                                td { (o.weighting) }
                                td { (comfort::iso2631_comfort(o.iso2631_weighted_rms).map_or("—".to_string(), |c| c.to_string())) }
                            }
                        }
                    }
                }
            } }
            h3 { "Uncomfortable ranges" }
            ul {
                @for output in info.outputs {
                    @if let Some(o) = view.outputs.get(output.name) {
                        @let exceeded: Vec<&BandView> = o.bands.iter().filter(|b| b.exceeds).collect();
                        li { (output.name) ": "
                            @if exceeded.is_empty() { "no band above the ISO 2631 8-hour reduced comfort boundary" }
                            @else { (ranges(&o.uncomfortable_hz)) " (bands "
                                @for (i, b) in exceeded.iter().enumerate() { @if i > 0 { ", " } (b.nominal_hz) " Hz: " (significant(b.rms, 3)) " > " (significant(b.limit_8h, 3)) " m/s²" }
                                ")" }
                        }
                    }
                }
            }
            @if !view.along_car.is_empty() {
                h3 { "Comfort along the car" }
                p { "Each place along the car body, front first; x forward, m, at the model file's values."
                    @if !view.along_car_moved_by.is_empty() { " " span.bad { (view.along_car_moved_by.join(", ")) ", changed here, would move some of the places." } } }
                div.scroll { table id="along-car" {
                    thead { tr { th { "x m" } th { "place" } th { "vertical Wz" } th { "vertical a_w m/s²" }
                        th { "lateral Wz" } th { "lateral a_w m/s²" } th { "N_MV (estimate)" } } }
                    tbody {
                        @for station in &view.along_car {
                            tr {
                                (number(station.x_m, 4))
                                td { (station.place.as_deref().unwrap_or("—")) }
                                @for reading in [&station.vertical, &station.lateral] {
                                    @if let Some(r) = reading {
                                        (number(r.sperling_wz, 3)) (number(r.iso2631_weighted_rms, 4))
                                    } @else { td { "—" } td { "—" } }
                                }
                                @if let Some(n) = station.n_mv { (number(n, 3)) } @else { td { "—" } }
                            }
                        }
                    }
                } }
                @for name in ["along_car_wz.svg", "along_car_aw.svg", "along_car_nmv.svg"] {
                    @if let Some(svg) = ride.svg(name) { figure { (svg) } }
                }
            }
            h3 { "EN 12299 mean comfort at each place" }
            @if view.en12299_n_mv_estimate.is_empty() { p { "The model declares no place." } }
            @else {
                table { thead { tr { th { "place" } th { "N_MV (estimate from the PSD)" } th { "comfort" } } }
                    tbody { @for (place, n) in &view.en12299_n_mv_estimate {
                        tr { td { (place) } (number(*n, 3)) td { (comfort::n_mv_comfort(*n)) } }
                    } } }
            }
        }
    }
}

/// One study of the sensitivity section: its group (`None`: every parameter) and the study, or
/// why it could not be made.
type Study<'a> = (Option<&'a str>, Result<(Ran, SensitivityView), String>);

/// The studies with a defined elasticity of the rms of `output`, by its modulus, largest
/// first, with that elasticity: the ranking `sensitivity` prints.
fn ranked<'a>(view: &'a SensitivityView, output: &str) -> Vec<(&'a StudyView, f64)> {
    let mut ranked: Vec<(&StudyView, f64)> = view
        .studies
        .iter()
        .filter_map(|s| s.elasticity.get(output).map(|&e| (s, e)))
        .collect();
    ranked.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
    ranked
}

fn sensitivity_section(info: &ModelInfo, studies: &[Study<'_>]) -> Markup {
    html! {
        section id="sensitivity" {
            h2 { "Sensitivity" }
            p.note { "Elasticity: % change of the output's rms acceleration (or Wz) per % change of the parameter, exact at the base values; the tornado charts show the change at the study's lowest and highest step." }
            @for (group, study) in studies {
                @let description = group.and_then(|g| info.group(g)).map(|g| g.description);
                h3 { @match group { Some(g) => { "Group " (g) @if let Some(d) = description { ": " (d) } }, None => { "Every parameter" } } }
                @match study {
                    Err(why) => { p.bad { "Not computed: " (why) } }
                    Ok((ran, view)) => {
                        @for direction in ["vertical", "lateral"] {
                            @if let Some(svg) = ran.svg(&format!("tornado_{direction}.svg")) { figure { (svg) } }
                        }
                        @for output in &view.outputs {
                            @let ranked = ranked(view, output);
                            h4 { "Ranking by influence on " (output) }
                            div.scroll { table {
                                thead { tr { th { "#" } th { "parameter" } th { "elasticity of rms" } th { "of Wz" } th { "to improve the ride" } th { "description" } } }
                                tbody { @for (rank, (s, e)) in ranked.iter().enumerate() {
                                    tr { td.n { (rank + 1) } td { (s.parameter) } (number(*e, 3))
                                        @match s.elasticity_wz.get(output) { Some(w) => { (number(*w, 3)) }, None => { td { "undefined" } } }
                                        td { (super::sensitivity::advice(*e)) } td { (s.description) } }
                                } }
                            } }
                        }
                    }
                }
            }
        }
    }
}

fn measured_section(compared: &[(Ran, CompareView)], fit: Option<&FitView>) -> Markup {
    html! {
        section id="measured" {
            h2 { "Measured" }
            @if compared.is_empty() && fit.is_none() {
                p.note { "No record was given (--measured FILE, --fit FIT.json)." }
            }
            @for (k, (ran, view)) in compared.iter().enumerate() {
                h3 { (view.measured) }
                p { (significant(view.duration_s, 4)) " s compared over " (view.fmin_hz) "–" (view.fmax_hz) " Hz." }
                div.scroll { table id={ "compared-" (k + 1) } {
                    thead { tr { th { "output" } th { "column" } th { "misfit (rms of log10 measured/predicted)" } th { "rms measured m/s²" } th { "rms predicted m/s²" } th { "band ratios measured/predicted (band Hz: ratio)" } } }
                    tbody { @for (name, o) in &view.outputs {
                        tr data-output=(name) { td { (name) } td { (o.channel) } (number(o.misfit, 3)) (number(o.rms_measured, 4)) (number(o.rms_predicted, 4))
                            td { @for (i, b) in o.bands.iter().filter(|b| b.ratio.is_some()).enumerate() {
                                @if i > 0 { ", " } (b.nominal_hz) ": " (significant(b.ratio.unwrap_or_default(), 3)) } } }
                    } }
                } }
                @for (name, _) in &view.outputs {
                    @if let Some(svg) = ran.svg(&format!("compare_{name}.svg")) { figure { (svg) } }
                }
            }
            @if let Some(fit) = fit {
                h3 { "Fitted to " (fit.measured) }
                p {
                    "Misfit " (significant(fit.misfit_before, 3)) " before, " (significant(fit.misfit_after, 3)) " after; the record's own scatter predicts " (significant(fit.adequacy.expected_misfit, 3)) " (ratio " (significant(fit.adequacy.ratio, 3)) "): "
                    @if fit.adequacy.adequate { span.good { "the model explains the record" } } @else { span.bad { "the model does not explain the record" } }
                    @if !fit.converged { "; " span.bad { "the fit did not converge" } }
                    "."
                }
                div.scroll { table id="fitted" {
                    thead { tr { th { "parameter" } th { "initial" } th { "fitted" } th { "std error" } th { "unit" } } }
                    tbody { @for p in &fit.parameters {
                        tr { td { (p.name) } (number(p.initial, 4)) (number(p.fitted, 4))
                            @match (p.identified, p.std_error) {
                                (true, Some(e)) => { (number(e, 2)) }
                                _ => { td.bad { "not identified" } }
                            }
                            td { (p.unit) @if p.at_bound { " (at its bound)" } } }
                    } }
                } }
                @for d in &fit.determined {
                    p { "Only " (d.combination) " is determined"
                        @if let Some(e) = d.relative_std_error { ", to ± " (significant(100.0 * e, 2)) " %" } "." }
                }
            }
        }
    }
}
