//! The sensitivity study, the paper's Section 4: each parameter moved one at a time by relative
//! steps (by default −20 % … +20 %) and the first vertical and first lateral outputs'
//! acceleration spectra recomputed; exact elasticities from the symbolic derivatives rank the
//! parameters and tell which way to move each to improve the ride. The parameters are a group
//! of the model file, a list, or every group (every parameter of a model without groups).

use std::collections::BTreeMap;
use std::fmt;

use anyhow::Context;
use railride::runtime::modes::Stability;
use railride::runtime::response::IfUnstable;
use railride::runtime::sensitivity::{Figures, Study, StudyError, StudySpec, one_at_a_time};
use railride::runtime::{Direction, ModelInfo, OperatingPoint, units};
use serde::Serialize;

use crate::charts::{self, Bar, Series, Style};
use crate::deliver::{File, Report, csv_file, csv_writer};
use crate::failure::{Failure, analysis_failure, coarse_grid};
use crate::parts::{ModeJson, TrackJson};

/// The study band of the paper unless the caller says otherwise, Hz.
pub const BAND: (f64, f64) = (1.1, 15.0);

/// The relative steps of the paper's study.
pub const STEPS: [f64; 5] = [-0.2, -0.1, 0.0, 0.1, 0.2];

/// An elasticity below this is reported as negligible.
const NEGLIGIBLE: f64 = 0.005;

/// Which way to move a parameter whose elasticity of an output's rms is `elasticity`, to lower
/// that rms.
pub fn advice(elasticity: f64) -> &'static str {
    if elasticity.abs() < NEGLIGIBLE {
        "negligible"
    } else if elasticity > 0.0 {
        "decrease it to improve"
    } else {
        "increase it to improve"
    }
}

/// Which parameters a study moves.
#[derive(Clone, Debug, PartialEq)]
pub enum Selection {
    /// One group of the model file.
    Group(String),
    /// Parameters by name.
    Parameters(Vec<String>),
    /// Every group of the model file, or every parameter of a model without groups.
    Everything,
}

/// The indices of the parameters `selection` names in `info`, each once.
pub fn parameters(info: &ModelInfo, selection: &Selection) -> Result<Vec<usize>, Failure> {
    let names: Vec<String> = match selection {
        Selection::Group(group) => match info.group(group) {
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
        Selection::Parameters(names) => names.iter().map(|p| p.trim().to_string()).collect(),
        Selection::Everything if info.declarations.groups.is_empty() => {
            info.parameters.iter().map(|p| p.name.to_string()).collect()
        }
        Selection::Everything => info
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

/// The study of `parameters` at `point`, each moved by the relative `steps` (sorted, each once,
/// 0 the base), of the first vertical and the first lateral output over `frequencies` (Hz).
pub fn sensitivity(
    point: &OperatingPoint,
    parameters: Vec<usize>,
    steps: &[f64],
    frequencies: Vec<f64>,
    if_unstable: IfUnstable,
) -> Result<SensitivityReport, Failure> {
    let info = point.info();
    let mut steps = steps.to_vec();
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
    let spec = StudySpec {
        parameters,
        steps,
        outputs,
        frequencies,
        if_unstable,
    };
    let study = one_at_a_time(point, &spec).map_err(|e| match (&e, e.coarse_grid()) {
        (StudyError::Step { .. }, _) => Failure::Usage(e.to_string()),
        (_, Some((place, grid))) => coarse_grid(&place, grid),
        (other, None) => {
            let not_stable = other.is_not_stable();
            let what = format!("sensitivity study of {}", info.name);
            analysis_failure(what, other, not_stable)
        }
    })?;
    Ok(SensitivityReport::of(point, &spec, study))
}

/// The stability of the vehicle at one parameter set.
fn stability(figures: &Figures) -> Stability {
    figures
        .least_damped
        .as_ref()
        .map_or(Stability::Stable, |m| m.stability)
}

/// The report of `sensitivity`: its JSON (`--json`), its text and its files.
#[derive(Serialize)]
pub struct SensitivityReport {
    pub model: &'static str,
    pub speed_kmh: f64,
    #[serde(flatten)]
    pub track: TrackJson,
    pub outputs: Vec<OutputJson>,
    pub frequencies_hz: Vec<f64>,
    /// The relative steps, in the order of each parameter's steps.
    pub steps: Vec<f64>,
    pub studies: Vec<ParameterJson>,
    /// Whether the vehicle is stable at the base and at every step.
    pub stable: bool,
    /// The worst of "stable", "marginal", "unstable" over the base and the steps.
    pub stability: &'static str,
    /// The base's least-damped mode.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub least_damped: Option<ModeJson>,
    /// Outputs without response to the track, whose elasticities are undefined (and absent).
    pub no_response: Vec<&'static str>,
    /// The parameter sets that are not stable, worst first: ("base" or "k_s +20 %", why).
    pub not_stable: Vec<[String; 2]>,
}

/// A studied output, written as its name.
pub struct OutputJson {
    pub name: &'static str,
    pub direction: Direction,
    /// The base's rms acceleration, m/s², and Sperling's Wz.
    pub base_rms: f64,
    pub base_wz: f64,
    /// The frequencies at which the model reports its PSD, Hz (none when it reports none).
    pub report_frequencies: &'static [f64],
}

impl Serialize for OutputJson {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.name)
    }
}

#[derive(Serialize)]
pub struct ParameterJson {
    pub parameter: &'static str,
    pub description: &'static str,
    pub unit: &'static str,
    pub base_value: f64,
    pub steps: Vec<StepJson>,
    /// Output → exact elasticity of its rms acceleration (absent where undefined).
    pub elasticity: BTreeMap<&'static str, f64>,
    pub elasticity_wz: BTreeMap<&'static str, f64>,
}

#[derive(Serialize)]
pub struct StepJson {
    pub relative: f64,
    pub psd: BTreeMap<&'static str, Vec<f64>>,
    /// Output → PSD at its report frequencies (absent for outputs without a report).
    pub report_psd: BTreeMap<&'static str, Vec<f64>>,
    pub rms: BTreeMap<&'static str, f64>,
    pub sperling_wz: BTreeMap<&'static str, f64>,
    pub stable: bool,
    pub stability: &'static str,
}

impl SensitivityReport {
    fn of(point: &OperatingPoint, spec: &StudySpec, study: Study) -> SensitivityReport {
        let info: &ModelInfo = point.info();
        let names: Vec<&'static str> = spec.outputs.iter().map(|&o| info.outputs[o].name).collect();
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
        let outputs: Vec<OutputJson> = spec
            .outputs
            .iter()
            .zip(study.base.rms.iter().zip(&study.base.sperling_wz))
            .map(|(&o, (&base_rms, &base_wz))| OutputJson {
                name: info.outputs[o].name,
                direction: info.outputs[o].direction,
                base_rms,
                base_wz,
                report_frequencies: info
                    .declarations
                    .reports
                    .iter()
                    .find(|r| r.output == o)
                    .map_or(&[], |r| r.frequencies),
            })
            .collect();
        // Every parameter set that is not stable, worst first, with the sentence of its
        // least-damped mode at its speed.
        let mut not_stable: Vec<(Stability, String, String)> = Vec::new();
        let mut note = |label: String, figures: &Figures| {
            if let Some(m) = figures
                .least_damped
                .as_ref()
                .filter(|m| m.stability != Stability::Stable)
            {
                let warning = ModeJson::of(info, m, figures.speed).instability_warning();
                not_stable.push((m.stability, label, warning.unwrap_or_default()));
            }
        };
        note("base".to_string(), &study.base);
        for p in &study.studies {
            for s in p.steps.iter().filter(|s| s.relative != 0.0) {
                let name = info.parameters[p.parameter].name;
                note(format!("{name} {:+.0} %", s.relative * 100.0), &s.figures);
            }
        }
        not_stable.sort_by_key(|(stability, _, _)| std::cmp::Reverse(*stability));
        let worst = not_stable
            .first()
            .map_or(Stability::Stable, |(stability, _, _)| *stability);
        let studies = study
            .studies
            .iter()
            .map(|p| {
                let parameter = &info.parameters[p.parameter];
                ParameterJson {
                    parameter: parameter.name,
                    description: parameter.description,
                    unit: parameter.unit,
                    base_value: p.base_value,
                    steps: p
                        .steps
                        .iter()
                        .map(|step| StepJson {
                            relative: step.relative,
                            psd: names
                                .iter()
                                .copied()
                                .zip(step.figures.psd.iter().cloned())
                                .collect(),
                            report_psd: names
                                .iter()
                                .copied()
                                .zip(step.figures.report_psd.iter().cloned())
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
                }
            })
            .collect();
        SensitivityReport {
            model: info.name,
            speed_kmh: units::kmh_stated(point.speed()),
            track: TrackJson::of(point.track()),
            no_response: outputs
                .iter()
                .filter(|o| o.base_rms == 0.0)
                .map(|o| o.name)
                .collect(),
            outputs,
            frequencies_hz: spec.frequencies.clone(),
            steps: spec.steps.clone(),
            studies,
            stable: worst == Stability::Stable,
            stability: worst.word(),
            least_damped: study
                .base
                .least_damped
                .as_ref()
                .map(|m| ModeJson::of(info, m, study.base.speed)),
            not_stable: not_stable
                .into_iter()
                .map(|(_, label, warning)| [label, warning])
                .collect(),
        }
    }

    /// The studies with a defined elasticity of the rms of `output`, by its modulus, largest
    /// first, with that elasticity.
    pub fn ranking(&self, output: &str) -> Vec<(&ParameterJson, f64)> {
        let mut ranked: Vec<(&ParameterJson, f64)> = self
            .studies
            .iter()
            .filter_map(|p| p.elasticity.get(output).map(|&e| (p, e)))
            .collect();
        ranked.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
        ranked
    }
}

impl fmt::Display for SensitivityReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let steps: Vec<String> = self
            .steps
            .iter()
            .map(|v| format!("{:+.0} %", v * 100.0))
            .collect();
        if let Some([label, warning]) = self.not_stable.first() {
            writeln!(f, "{label}: {warning}")?;
        }
        writeln!(
            f,
            "{} at {:.1} km/h on {}",
            self.model, self.speed_kmh, self.track.track_description
        )?;
        let frequencies = &self.frequencies_hz;
        let names: Vec<&str> = self.outputs.iter().map(|o| o.name).collect();
        writeln!(
            f,
            "study {:.2}–{:.1} Hz, {} frequencies; outputs {}; steps {}",
            frequencies[0],
            frequencies[frequencies.len() - 1],
            frequencies.len(),
            names.join(", "),
            steps.join(", ")
        )?;
        for p in &self.studies {
            writeln!(
                f,
                "\n{} — {} (base {} {})",
                p.parameter, p.description, p.base_value, p.unit
            )?;
            for o in &self.outputs {
                let name = o.name;
                let table = o.report_frequencies;
                if table.is_empty() {
                    writeln!(f, "  {name}:{:>52}    Δrms     ΔWz", "")?;
                } else {
                    write!(f, "  {name}: acceleration PSD, (m/s²)²/Hz, at")?;
                    for freq in table {
                        write!(f, " {freq:>9}")?;
                    }
                    writeln!(f, " Hz;    Δrms     ΔWz")?;
                }
                for step in &p.steps {
                    write!(f, "    {:>+6.0} %{:30}", step.relative * 100.0, "")?;
                    for v in step.report_psd.get(name).into_iter().flatten() {
                        write!(f, " {v:>9.3e}")?;
                    }
                    let (rms, wz) = (step.rms[name], step.sperling_wz[name]);
                    if o.base_rms > 0.0 {
                        write!(f, "     {:>+6.2} %", 100.0 * (rms / o.base_rms - 1.0))?;
                    } else {
                        write!(f, "     {:>6}  ", "—")?;
                    }
                    let mark = match step.stability {
                        "marginal" => "  MARGINAL",
                        "unstable" => "  UNSTABLE",
                        _ => "",
                    };
                    writeln!(f, " {:>+7.3}{mark}", wz - o.base_wz)?;
                }
                let show = |e: Option<&f64>| {
                    e.map_or("undefined (no response)".into(), |e| format!("{e:+.4}"))
                };
                writeln!(
                    f,
                    "    elasticity: rms {}, Wz {}",
                    show(p.elasticity.get(name)),
                    show(p.elasticity_wz.get(name))
                )?;
            }
        }
        for o in &self.outputs {
            let name = o.name;
            writeln!(
                f,
                "\nRanking by influence on {} ride ({name}), by |elasticity of the rms acceleration|:",
                o.direction
            )?;
            let ranking = self.ranking(name);
            if ranking.is_empty() {
                writeln!(
                    f,
                    "  none: {name} does not respond to the track, so no elasticity is defined"
                )?;
            }
            for (rank, (p, e)) in ranking.iter().enumerate() {
                let e = *e;
                let advice = advice(e);
                let wz = p
                    .elasticity_wz
                    .get(name)
                    .map_or("undefined".into(), |e| format!("{e:+8.4}"));
                writeln!(
                    f,
                    "  {:>2}. {:<10} {e:>+8.4}  (Wz {wz:>8})  {advice}",
                    rank + 1,
                    p.parameter,
                )?;
            }
        }
        writeln!(
            f,
            "\nelasticity: % change of the output's rms acceleration (or Wz) per % change of the parameter, exact at the base values"
        )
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

impl Report for SensitivityReport {
    /// Per parameter its PSDs (CSV) and a chart per output, summary.csv, and a tornado chart per
    /// output.
    fn files(&self) -> Result<Vec<File>, Failure> {
        let mut files = Vec::new();
        let mut summary = csv_writer();
        for p in &self.studies {
            let name = p.parameter;
            let mut csv = csv_writer();
            let mut header = vec!["frequency_hz".to_string()];
            for o in &self.outputs {
                for step in &p.steps {
                    header.push(format!("{}_{:+.0}%", o.name, step.relative * 100.0));
                }
            }
            csv.write_record(&header).context("CSV")?;
            for (i, f) in self.frequencies_hz.iter().enumerate() {
                let mut row = vec![f.to_string()];
                for o in &self.outputs {
                    for step in &p.steps {
                        row.push(format!("{:e}", step.psd[o.name][i]));
                    }
                }
                csv.write_record(&row).context("CSV")?;
            }
            files.push(csv_file(&format!("{name}_psd.csv"), csv)?);
            for o in &self.outputs {
                for step in &p.steps {
                    summary
                        .serialize(SummaryRow {
                            parameter: name,
                            relative: step.relative,
                            output: o.name,
                            rms_m_s2: step.rms[o.name],
                            sperling_wz: step.sperling_wz[o.name],
                            elasticity_rms: p.elasticity.get(o.name).copied(),
                            elasticity_wz: p.elasticity_wz.get(o.name).copied(),
                            stable: step.stable,
                        })
                        .context("summary.csv")?;
                }
                let series: Vec<Series> = p
                    .steps
                    .iter()
                    .map(|step| Series {
                        label: format!("{name} {:+.0} %", step.relative * 100.0),
                        points: self
                            .frequencies_hz
                            .iter()
                            .copied()
                            .zip(step.psd[o.name].iter().copied())
                            .collect(),
                        style: if step.relative == 0.0 {
                            Style::Dashed
                        } else {
                            Style::Line
                        },
                    })
                    .collect();
                let direction = o.direction.word();
                let unstable: Vec<String> = p
                    .steps
                    .iter()
                    .filter(|step| !step.stable)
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
                    &format!("{} PSD ((m/s²)²/Hz)", o.name),
                    &series,
                )?;
                files.push(File::new(format!("{name}_{direction}.svg"), chart));
            }
        }
        files.push(csv_file("summary.csv", summary)?);
        for o in &self.outputs {
            let direction = o.direction.word();
            files.push(File::new(
                format!("tornado_{direction}.svg"),
                self.tornado(o)?,
            ));
        }
        Ok(files)
    }
}

impl SensitivityReport {
    /// The tornado chart of `output`: the change of its rms at the lowest and the highest step of
    /// each parameter, by influence.
    pub fn tornado(&self, o: &OutputJson) -> Result<String, Failure> {
        let (lo, hi) = (
            self.steps[0] * 100.0,
            self.steps[self.steps.len() - 1] * 100.0,
        );
        let change = |step: Option<&StepJson>| {
            step.map_or(0.0, |s| 100.0 * (s.rms[o.name] / o.base_rms - 1.0))
        };
        let bars: Vec<Bar> = self
            .ranking(o.name)
            .iter()
            .map(|(p, _)| Bar {
                label: p.parameter.to_string(),
                low: change(p.steps.first()),
                high: change(p.steps.last()),
            })
            .collect();
        let direction = o.direction.word();
        let mut title = format!(
            "{direction} ride: change of {} rms, steps {lo:+.0} % (blue) and {hi:+.0} % (orange)",
            o.name
        );
        if !self.not_stable.is_empty() {
            title.push_str(" (some steps NOT STABLE, see summary.csv)");
        }
        Ok(charts::tornado(
            &title,
            "change of rms acceleration (%)",
            &bars,
        )?)
    }
}
