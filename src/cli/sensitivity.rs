//! `railride sensitivity`: the paper's Section 4 study. Each parameter is moved one at a time by
//! relative steps (default −20 % … +20 %) and the first vertical and first lateral outputs'
//! acceleration spectra recomputed; exact elasticities from the symbolic derivatives rank the
//! parameters and tell which way to move each to improve the ride. The parameters come from
//! `--params`, a `--group` of the model file, or by default every group of the model (every
//! parameter when it declares none).

use std::collections::BTreeMap;
use std::fmt;
use std::path::Path;

use anyhow::Context;
use railride::runtime::modes::Stability;
use railride::runtime::sensitivity::{
    Figures, ParameterStudy, Step, Study, StudyError, StudySpec, one_at_a_time,
};
use railride::runtime::{Direction, ModelInfo};
use serde::Serialize;

use super::ride::csv_writer;
use super::{
    AnalysisArgs, Failure, KMH, ModeJson, TrackJson, analysis_failure, apply_speed, coarse_grid,
    instability_warning, load_model, write_file,
};
use crate::charts::{self, Bar, Series, Style};

/// The study band of the paper unless `--fmin`/`--fmax` say otherwise, Hz.
const BAND: (f64, f64) = (1.1, 15.0);

/// An elasticity below this is reported as negligible.
const NEGLIGIBLE: f64 = 0.005;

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

/// The indices of the parameters to study, from `--params`, `--group` or the model's groups.
fn chosen_parameters(info: &ModelInfo, args: &Args) -> Result<Vec<usize>, Failure> {
    let names: Vec<String> = match (&args.group, args.params.is_empty()) {
        (Some(group), _) => match info.group(group) {
            Some(g) => g
                .parameters
                .iter()
                .map(|&i| info.parameters[i].name.to_string())
                .collect(),
            None => {
                let known: Vec<&str> = info.declarations.groups.iter().map(|g| g.name).collect();
                return Err(Failure::Usage(if known.is_empty() {
                    format!("model {} declares no parameter groups", info.name)
                } else {
                    format!(
                        "unknown group `{group}` of model {}; its groups are {}",
                        info.name,
                        known.join(", ")
                    )
                }));
            }
        },
        (None, false) => args.params.iter().map(|p| p.trim().to_string()).collect(),
        (None, true) if info.declarations.groups.is_empty() => {
            info.parameters.iter().map(|p| p.name.to_string()).collect()
        }
        (None, true) => info
            .declarations
            .groups
            .iter()
            .flat_map(|g| {
                g.parameters
                    .iter()
                    .map(|&i| info.parameters[i].name.to_string())
            })
            .collect(),
    };
    let mut parameters = Vec::new();
    for name in &names {
        let Some(index) = info.parameter_index(name) else {
            return Err(Failure::Usage(format!(
                "unknown parameter `{name}` of model {}; `railride models` lists them",
                info.name
            )));
        };
        if !parameters.contains(&index) {
            parameters.push(index);
        }
    }
    if parameters.is_empty() {
        return Err(Failure::Usage("no parameters to study".into()));
    }
    Ok(parameters)
}

pub fn run(args: &Args) -> Result<(), Failure> {
    let a = &args.analysis;
    let mut model = load_model(&a.model)?;
    let speed = apply_speed(&mut model, &a.run.speed)?;
    let frequencies = a.grid.frequencies(BAND)?;
    let info = model.info();
    let parameters = chosen_parameters(info, args)?;
    let mut steps: Vec<f64> = args.steps.iter().map(|s| s / 100.0).collect();
    steps.sort_by(f64::total_cmp);
    steps.dedup();
    let outputs: Vec<usize> = Direction::ALL
        .iter()
        .filter_map(|d| info.outputs.iter().position(|o| o.direction == *d))
        .collect();
    if outputs.is_empty() {
        return Err(Failure::Usage(format!(
            "model {} has no outputs to judge",
            info.name
        )));
    }
    let dir = a.output.folder()?;
    let spec = StudySpec {
        parameters,
        steps,
        outputs,
        speed,
        track: a.run.track()?,
        frequencies,
        if_unstable: a.if_unstable(),
    };
    let study = one_at_a_time(&model, &spec).map_err(|e| match (&e, e.coarse_grid()) {
        (StudyError::Step { .. }, _) => Failure::Usage(e.to_string()),
        (_, Some((place, grid))) => coarse_grid(&place, grid),
        (other, None) => {
            let not_stable = other.is_not_stable();
            analysis_failure(
                format!("sensitivity study of {}", info.name),
                other,
                not_stable,
            )
        }
    })?;
    let report = Report {
        info,
        spec: &spec,
        study: &study,
    };
    if let Some(dir) = dir {
        report.write_files(dir)?;
    }
    a.output.print(&report)
}

struct Report<'a> {
    info: &'static ModelInfo,
    spec: &'a StudySpec,
    study: &'a Study,
}

/// The stability of the vehicle at one parameter set.
fn stability(figures: &Figures) -> Stability {
    figures
        .least_damped
        .as_ref()
        .map_or(Stability::Stable, |m| m.stability)
}

impl Report<'_> {
    fn output_name(&self, slot: usize) -> &'static str {
        self.info.outputs[self.spec.outputs[slot]].name
    }

    fn direction(&self, slot: usize) -> Direction {
        self.info.outputs[self.spec.outputs[slot]].direction
    }

    /// The studied outputs without response at the base values.
    fn no_response(&self) -> Vec<&'static str> {
        (0..self.spec.outputs.len())
            .filter(|&slot| self.study.base.rms[slot] == 0.0)
            .map(|slot| self.output_name(slot))
            .collect()
    }

    fn parameter_name(&self, s: &ParameterStudy) -> &'static str {
        self.info.parameters[s.parameter].name
    }

    /// The report frequencies of a studied output, Hz (none when the model reports none).
    fn report_frequencies(&self, slot: usize) -> &'static [f64] {
        let output = self.spec.outputs[slot];
        self.info
            .declarations
            .reports
            .iter()
            .find(|r| r.output == output)
            .map_or(&[], |r| r.frequencies)
    }

    /// The studies with a defined elasticity of the rms of output `slot`, by its modulus,
    /// largest first, with that elasticity.
    fn ranking(&self, slot: usize) -> Vec<(&ParameterStudy, f64)> {
        let mut ranked: Vec<(&ParameterStudy, f64)> = self
            .study
            .studies
            .iter()
            .filter_map(|p| p.elasticity_rms[slot].map(|e| (p, e)))
            .collect();
        ranked.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
        ranked
    }

    /// Every analysed parameter set that is not stable, worst first: its label ("base" or
    /// "k_s +20 %") and figures.
    fn not_stable(&self) -> Vec<(String, &Figures)> {
        let base = std::iter::once(("base".to_string(), &self.study.base));
        let steps = self.study.studies.iter().flat_map(|p| {
            p.steps.iter().filter(|s| s.relative != 0.0).map(move |s| {
                let label = format!("{} {:+.0} %", self.parameter_name(p), s.relative * 100.0);
                (label, &s.figures)
            })
        });
        let mut found: Vec<(String, &Figures)> = base
            .chain(steps)
            .filter(|(_, f)| stability(f) != Stability::Stable)
            .collect();
        found.sort_by_key(|(_, f)| std::cmp::Reverse(stability(f)));
        found
    }

    fn write_files(&self, dir: &Path) -> Result<(), Failure> {
        let outputs = self.spec.outputs.len();
        let mut summary = csv_writer();
        for p in &self.study.studies {
            let name = self.parameter_name(p);
            let mut csv = csv_writer();
            let mut header = vec!["frequency_hz".to_string()];
            for slot in 0..outputs {
                for step in &p.steps {
                    header.push(format!(
                        "{}_{:+.0}%",
                        self.output_name(slot),
                        step.relative * 100.0
                    ));
                }
            }
            csv.write_record(&header).context("CSV")?;
            for (i, f) in self.spec.frequencies.iter().enumerate() {
                let mut row = vec![f.to_string()];
                for slot in 0..outputs {
                    for step in &p.steps {
                        row.push(format!("{:e}", step.figures.psd[slot][i]));
                    }
                }
                csv.write_record(&row).context("CSV")?;
            }
            write_file(
                dir,
                &format!("{name}_psd.csv"),
                &csv.into_inner().context("CSV")?,
            )?;
            for slot in 0..outputs {
                for step in &p.steps {
                    summary
                        .serialize(SummaryRow {
                            parameter: name,
                            relative: step.relative,
                            output: self.output_name(slot),
                            rms_m_s2: step.figures.rms[slot],
                            sperling_wz: step.figures.sperling_wz[slot],
                            elasticity_rms: p.elasticity_rms[slot],
                            elasticity_wz: p.elasticity_wz[slot],
                            stable: stability(&step.figures) == Stability::Stable,
                        })
                        .context("summary.csv")?;
                }
                let series: Vec<Series> = p
                    .steps
                    .iter()
                    .map(|step| Series {
                        label: format!("{name} {:+.0} %", step.relative * 100.0),
                        points: self
                            .spec
                            .frequencies
                            .iter()
                            .copied()
                            .zip(step.figures.psd[slot].iter().copied())
                            .collect(),
                        style: if step.relative == 0.0 {
                            Style::Dashed
                        } else {
                            Style::Line
                        },
                    })
                    .collect();
                let direction = self.direction(slot).word();
                let unstable: Vec<String> = p
                    .steps
                    .iter()
                    .filter(|step| stability(&step.figures) != Stability::Stable)
                    .map(|step| format!("{:+.0} %", step.relative * 100.0))
                    .collect();
                let mut title =
                    format!("sensitivity of the {direction} acceleration PSD to {name}");
                if !unstable.is_empty() {
                    title.push_str(&format!(
                        " (NOT STABLE at {}: no steady state)",
                        unstable.join(", ")
                    ));
                }
                let chart = charts::log_log(
                    &title,
                    "frequency (Hz)",
                    &format!("{} PSD ((m/s²)²/Hz)", self.output_name(slot)),
                    &series,
                )?;
                write_file(dir, &format!("{name}_{direction}.svg"), chart.as_bytes())?;
            }
        }
        write_file(dir, "summary.csv", &summary.into_inner().context("CSV")?)?;
        let steps = &self.spec.steps;
        let (lo, hi) = (steps[0] * 100.0, steps[steps.len() - 1] * 100.0);
        for slot in 0..outputs {
            let base = self.study.base.rms[slot];
            let change = |step: Option<&Step>| {
                step.map_or(0.0, |s| 100.0 * (s.figures.rms[slot] / base - 1.0))
            };
            let bars: Vec<Bar> = self
                .ranking(slot)
                .iter()
                .map(|(p, _)| Bar {
                    label: self.parameter_name(p).to_string(),
                    low: change(p.steps.first()),
                    high: change(p.steps.last()),
                })
                .collect();
            let direction = self.direction(slot).word();
            let mut title = format!(
                "{direction} ride: change of {} rms, steps {lo:+.0} % (blue) and {hi:+.0} % (orange)",
                self.output_name(slot)
            );
            if !self.not_stable().is_empty() {
                title.push_str(" (some steps NOT STABLE, see summary.csv)");
            }
            let chart = charts::tornado(&title, "change of rms acceleration (%)", &bars)?;
            write_file(dir, &format!("tornado_{direction}.svg"), chart.as_bytes())?;
        }
        Ok(())
    }
}

/// One row of summary.csv.
#[derive(Serialize)]
struct SummaryRow<'a> {
    parameter: &'a str,
    relative: f64,
    output: &'a str,
    rms_m_s2: f64,
    sperling_wz: f64,
    /// Empty where undefined (an output without response).
    elasticity_rms: Option<f64>,
    elasticity_wz: Option<f64>,
    stable: bool,
}

/// The JSON of `sensitivity --json`.
#[derive(Serialize)]
struct StudyJson<'a> {
    model: &'static str,
    speed_kmh: f64,
    #[serde(flatten)]
    track: TrackJson,
    outputs: Vec<&'static str>,
    frequencies_hz: &'a [f64],
    studies: Vec<ParameterJson<'a>>,
    /// Whether the vehicle is stable at the base and at every step.
    stable: bool,
    /// The worst of "stable", "marginal", "unstable" over the base and the steps.
    stability: &'static str,
    /// The base's least-damped mode.
    #[serde(skip_serializing_if = "Option::is_none")]
    least_damped: Option<ModeJson>,
    /// Outputs without response to the track, whose elasticities are undefined (and absent).
    no_response: Vec<&'static str>,
}

#[derive(Serialize)]
struct ParameterJson<'a> {
    parameter: &'static str,
    base_value: f64,
    steps: Vec<StepJson<'a>>,
    /// Output → exact elasticity of its rms acceleration (absent where undefined).
    elasticity: BTreeMap<&'static str, f64>,
    elasticity_wz: BTreeMap<&'static str, f64>,
}

#[derive(Serialize)]
struct StepJson<'a> {
    relative: f64,
    psd: BTreeMap<&'static str, &'a [f64]>,
    /// Output → PSD at its report frequencies (absent for outputs without a report).
    report_psd: BTreeMap<&'static str, &'a [f64]>,
    rms: BTreeMap<&'static str, f64>,
    sperling_wz: BTreeMap<&'static str, f64>,
    stable: bool,
    stability: &'static str,
}

impl Serialize for Report<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let names: Vec<&'static str> = (0..self.spec.outputs.len())
            .map(|k| self.output_name(k))
            .collect();
        let per_output = |values: &[f64]| -> BTreeMap<&'static str, f64> {
            names.iter().copied().zip(values.iter().copied()).collect()
        };
        let defined = |values: &[Option<f64>]| -> BTreeMap<&'static str, f64> {
            names
                .iter()
                .copied()
                .zip(values.iter().copied())
                .filter_map(|(name, e)| Some((name, e?)))
                .collect()
        };
        let worst = self
            .not_stable()
            .first()
            .map_or(Stability::Stable, |(_, f)| stability(f));
        let studies = self
            .study
            .studies
            .iter()
            .map(|p| ParameterJson {
                parameter: self.parameter_name(p),
                base_value: p.base_value,
                steps: p
                    .steps
                    .iter()
                    .map(|step| StepJson {
                        relative: step.relative,
                        psd: names
                            .iter()
                            .copied()
                            .zip(step.figures.psd.iter().map(Vec::as_slice))
                            .collect(),
                        report_psd: names
                            .iter()
                            .copied()
                            .zip(step.figures.report_psd.iter().map(Vec::as_slice))
                            .filter(|(_, v)| !v.is_empty())
                            .collect(),
                        rms: per_output(&step.figures.rms),
                        sperling_wz: per_output(&step.figures.sperling_wz),
                        stable: stability(&step.figures) == Stability::Stable,
                        stability: stability(&step.figures).word(),
                    })
                    .collect(),
                elasticity: defined(&p.elasticity_rms),
                elasticity_wz: defined(&p.elasticity_wz),
            })
            .collect();
        StudyJson {
            model: self.info.name,
            speed_kmh: self.spec.speed * KMH,
            track: TrackJson::of(&self.spec.track),
            outputs: names.clone(),
            frequencies_hz: &self.spec.frequencies,
            studies,
            stable: worst == Stability::Stable,
            stability: worst.word(),
            least_damped: self
                .study
                .base
                .least_damped
                .as_ref()
                .map(|m| ModeJson::of(self.info, m)),
            no_response: self.no_response(),
        }
        .serialize(serializer)
    }
}

impl fmt::Display for Report<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = self.spec;
        let names: Vec<&str> = (0..s.outputs.len()).map(|k| self.output_name(k)).collect();
        let steps: Vec<String> = s
            .steps
            .iter()
            .map(|v| format!("{:+.0} %", v * 100.0))
            .collect();
        if let Some((label, figures)) = self.not_stable().first() {
            let warning =
                instability_warning(self.info, figures.speed, figures.least_damped.as_ref())
                    .unwrap_or_default();
            writeln!(f, "{label}: {warning}")?;
        }
        writeln!(
            f,
            "{} at {:.1} km/h on {}",
            self.info.name,
            s.speed * KMH,
            s.track.describe()
        )?;
        writeln!(
            f,
            "study {:.2}–{:.1} Hz, {} frequencies; outputs {}; steps {}",
            s.frequencies[0],
            s.frequencies[s.frequencies.len() - 1],
            s.frequencies.len(),
            names.join(", "),
            steps.join(", ")
        )?;
        for p in &self.study.studies {
            let info = self.info.parameters[p.parameter];
            writeln!(
                f,
                "\n{} — {} (base {} {})",
                info.name, info.description, p.base_value, info.unit
            )?;
            for (slot, name) in names.iter().enumerate() {
                let table = self.report_frequencies(slot);
                if table.is_empty() {
                    writeln!(f, "  {name}:{:>52}    Δrms     ΔWz", "")?;
                } else {
                    write!(f, "  {name}: acceleration PSD, (m/s²)²/Hz, at")?;
                    for freq in table {
                        write!(f, " {freq:>9}")?;
                    }
                    writeln!(f, " Hz;    Δrms     ΔWz")?;
                }
                let base = &self.study.base;
                for step in &p.steps {
                    write!(f, "    {:>+6.0} %{:30}", step.relative * 100.0, "")?;
                    for v in &step.figures.report_psd[slot] {
                        write!(f, " {v:>9.3e}")?;
                    }
                    let d_wz = step.figures.sperling_wz[slot] - base.sperling_wz[slot];
                    if base.rms[slot] > 0.0 {
                        let d_rms = 100.0 * (step.figures.rms[slot] / base.rms[slot] - 1.0);
                        write!(f, "     {d_rms:>+6.2} %")?;
                    } else {
                        write!(f, "     {:>6}  ", "—")?;
                    }
                    let mark = match stability(&step.figures) {
                        Stability::Stable => "",
                        Stability::Marginal => "  MARGINAL",
                        Stability::Unstable => "  UNSTABLE",
                    };
                    writeln!(f, " {d_wz:>+7.3}{mark}")?;
                }
                let show = |e: Option<f64>| {
                    e.map_or("undefined (no response)".into(), |e| format!("{e:+.4}"))
                };
                writeln!(
                    f,
                    "    elasticity: rms {}, Wz {}",
                    show(p.elasticity_rms[slot]),
                    show(p.elasticity_wz[slot])
                )?;
            }
        }
        for (slot, name) in names.iter().enumerate() {
            writeln!(
                f,
                "\nRanking by influence on {} ride ({name}), by |elasticity of the rms acceleration|:",
                self.direction(slot)
            )?;
            let ranking = self.ranking(slot);
            if ranking.is_empty() {
                writeln!(
                    f,
                    "  none: {name} does not respond to the track, so no elasticity is defined"
                )?;
            }
            for (rank, (p, e)) in ranking.iter().enumerate() {
                let e = *e;
                let advice = if e.abs() < NEGLIGIBLE {
                    "negligible"
                } else if e > 0.0 {
                    "decrease it to improve"
                } else {
                    "increase it to improve"
                };
                let wz = p.elasticity_wz[slot].map_or("undefined".into(), |e| format!("{e:+8.4}"));
                writeln!(
                    f,
                    "  {:>2}. {:<10} {e:>+8.4}  (Wz {wz:>8})  {advice}",
                    rank + 1,
                    self.parameter_name(p),
                )?;
            }
        }
        writeln!(
            f,
            "\nelasticity: % change of the output's rms acceleration (or Wz) per % change of the parameter, exact at the base values"
        )
    }
}
