//! `railride modes`: the eigenvalues of a model's first-order system at one speed — natural
//! frequency, damping ratio and the coordinates that dominate each mode, named as a ride
//! engineer would ("car body bounce") — or, with `--speeds`, the critical speed at which a mode
//! first goes unstable.

use std::fmt;

use anyhow::{Context, anyhow};
use railride::runtime::modes::Mode;
use railride::runtime::modes::{
    MARGINAL_GROWTH_RATE, ZERO_EIGENVALUE_TOLERANCE, critical_speed, modes,
};
use railride::runtime::{Dimension, Model, ModelInfo};
use serde::Serialize;

use super::{Command, Failure, KMH, ModelArgs, Options, OutputArgs, SpeedArgs};
use crate::drawing;
use crate::report::{File, ModeJson, Report, csv_file, csv_writer};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    speed: SpeedArgs,
    /// Find the critical speed: scan FROM to TO km/h in steps of STEP, then bisect to 0.1 km/h.
    #[arg(long, value_name = "FROM:TO:STEP", value_parser = parse_range, conflicts_with = "speed")]
    speeds: Option<Speeds>,
    /// The undamped natural frequencies: every damper parameter (N·s/m or N·m·s) set to 0, the
    /// creep of the wheel–rail contact left as it is.
    #[arg(long, conflicts_with = "speeds")]
    undamped: bool,
    #[command(flatten)]
    output: OutputArgs,
}

impl Command for Args {
    type Report = ModesReport;

    fn options(&self) -> Options<'_> {
        Options::model(&self.output, &self.model)
    }

    fn run(&self) -> Result<ModesReport, Failure> {
        let mut model = self.model.load()?;
        if let Some(Speeds(speeds)) = &self.speeds {
            return critical(&mut model, speeds).map(ModesReport::Critical);
        }
        self.speed.apply(&mut model)?;
        let info = model.info();
        let mut dampers = Vec::new();
        if self.undamped {
            let damping = [Dimension::new(1, 0, -1), Dimension::new(1, 2, -1)];
            for (i, p) in info.parameters.iter().enumerate() {
                if damping.contains(&p.dimension) {
                    model.set_index(i, 0.0).map_err(|e| {
                        Failure::Usage(format!("--undamped: {} cannot be 0: {e}", p.name))
                    })?;
                    dampers.push(p.name);
                }
            }
        }
        let found = modes(&model.matrices())
            .map_err(|e| anyhow!("eigenmodes of {}: {}", info.name, e.named(info)))?;
        Ok(ModesReport::AtSpeed(AtSpeed {
            model: info.name,
            speed_kmh: info.running_speed().map(|_| model.speed() * KMH),
            modes: found
                .iter()
                .map(|m| ModeJson::of(info, m, model.speed()))
                .collect(),
            dampers_zeroed: dampers,
            undamped: self.undamped,
            shapes: found,
            info,
        }))
    }
}

/// The report of `modes`: the modes at one speed, or the critical speed of a range.
#[derive(Serialize)]
#[serde(untagged)]
pub enum ModesReport {
    AtSpeed(AtSpeed),
    Critical(CriticalReport),
}

impl fmt::Display for ModesReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModesReport::AtSpeed(r) => r.fmt(f),
            ModesReport::Critical(r) => r.fmt(f),
        }
    }
}

impl Report for ModesReport {
    /// modes.csv: one row per mode, and the drawings of the lowest modes and of the bending
    /// modes (mode_NN.svg, NN the mode's number); nothing for a critical-speed search.
    fn files(&self) -> Result<Vec<File>, Failure> {
        let ModesReport::AtSpeed(r) = self else {
            return Ok(Vec::new());
        };
        let mut w = csv_writer();
        w.write_record([
            "frequency_hz",
            "damping_ratio",
            "real_per_s",
            "imag_rad_per_s",
            "stability",
            "multiplicity",
            "name",
            "dominant",
        ])
        .context("modes.csv")?;
        for m in &r.modes {
            w.write_record([
                m.frequency_hz.to_string(),
                m.damping_ratio.to_string(),
                m.real.to_string(),
                m.imag.to_string(),
                m.stability.to_string(),
                m.multiplicity.to_string(),
                m.name.clone(),
                m.dominant.join(" "),
            ])
            .context("modes.csv")?;
        }
        let mut files = vec![csv_file("modes.csv", w)?];
        for i in drawing::drawn(r.info, &r.shapes) {
            let svg = drawing::mode(r.info, &r.shapes[i]).into_string();
            files.push(File::new(format!("mode_{:02}.svg", i + 1), svg));
        }
        Ok(files)
    }
}

/// The modes at one speed.
#[derive(Serialize)]
pub struct AtSpeed {
    model: &'static str,
    /// Absent for a model without a running speed.
    #[serde(skip_serializing_if = "Option::is_none")]
    speed_kmh: Option<f64>,
    modes: Vec<ModeJson>,
    /// With --undamped: the damper parameters set to 0.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    undamped: bool,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    dampers_zeroed: Vec<&'static str>,
    /// The modes themselves, for the drawings of `--out`.
    #[serde(skip)]
    shapes: Vec<Mode>,
    #[serde(skip)]
    info: &'static ModelInfo,
}

impl fmt::Display for AtSpeed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.speed_kmh {
            Some(v) => writeln!(
                f,
                "{} at {v:.1} km/h: {} modes\n",
                self.model,
                self.modes.len()
            )?,
            None => writeln!(f, "{}: {} modes\n", self.model, self.modes.len())?,
        }
        writeln!(
            f,
            "  #  frequency  damping      Re λ        Im λ      mode (dominant coordinates)"
        )?;
        writeln!(f, "        Hz      ratio       1/s        rad/s")?;
        for (k, m) in self.modes.iter().enumerate() {
            let mut flag = if m.aperiodic { " [aperiodic]" } else { "" }.to_string();
            if m.multiplicity > 1 {
                flag.push_str(&format!(" [one of {} at this eigenvalue]", m.multiplicity));
            }
            match m.stability {
                "unstable" => flag.push_str("  UNSTABLE"),
                // Undamped modes are marginal by construction.
                "marginal" if !self.undamped => flag.push_str("  MARGINAL"),
                _ => {}
            }
            writeln!(
                f,
                "{:>3}  {:>9}  {:>7.4}  {:>10}  {:>10}  {} ({}){flag}",
                k + 1,
                fixed(m.frequency_hz, 3),
                m.damping_ratio,
                fixed(m.real, 3),
                fixed(m.imag, 3),
                m.name,
                m.dominant.join(", ")
            )?;
        }
        let count = |word: &str| self.modes.iter().filter(|m| m.stability == word).count();
        let plural = |n: usize| if n == 1 { "" } else { "s" };
        let radius = self
            .modes
            .iter()
            .map(|m| m.real.hypot(m.imag))
            .fold(0.0, f64::max);
        if self.undamped {
            let zeroed = if self.dampers_zeroed.is_empty() {
                "none: the model has no damper parameter".to_string()
            } else {
                self.dampers_zeroed.join(", ")
            };
            writeln!(
                f,
                "\nundamped: the dampers set to 0 ({zeroed}); the creep of the contact, where the model has one, left as it is"
            )?;
            if count("unstable") == 0 {
                return Ok(());
            }
        }
        match (count("unstable"), count("marginal")) {
            (0, 0) => writeln!(
                f,
                "\nstable: every mode decays (Re λ < −{MARGINAL_GROWTH_RATE:e} 1/s)"
            ),
            (0, n) => writeln!(
                f,
                "\nMARGINAL: {n} mode{} neither decay{} nor grow{} to the precision of the computation: |Re λ| ≤ {MARGINAL_GROWTH_RATE:e} 1/s, or |λ| ≤ {ZERO_EIGENVALUE_TOLERANCE:e}·{radius:.3e} 1/s (the largest |λ|), zero to rounding; no mode grows",
                plural(n),
                if n == 1 { "s" } else { "" },
                if n == 1 { "s" } else { "" },
            ),
            (n, _) => writeln!(
                f,
                "\nUNSTABLE: {n} mode{} grow{} (Re λ > {MARGINAL_GROWTH_RATE:e} 1/s)",
                plural(n),
                if n == 1 { "s" } else { "" },
            ),
        }
    }
}

/// `value` with `decimals` decimals, or in exponent form where that would print more than ten
/// digits before the point or nothing but zeros.
fn fixed(value: f64, decimals: usize) -> String {
    let magnitude = value.abs();
    if magnitude == 0.0 || (1e-3..1e10).contains(&magnitude) {
        format!("{value:.decimals$}")
    } else {
        format!("{value:.3e}")
    }
}

/// The speeds to scan, km/h.
#[derive(Clone, Debug)]
struct Speeds(Vec<f64>);

/// Parses `FROM:TO:STEP` in km/h into the speeds to scan.
fn parse_range(range: &str) -> Result<Speeds, String> {
    let bad =
        || format!("takes FROM:TO:STEP in km/h with 0 < FROM < TO and STEP > 0, not `{range}`");
    let parts: Vec<f64> = range
        .split(':')
        .map(|p| p.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| bad())?;
    let [from, to, step] = parts[..] else {
        return Err(bad());
    };
    if !(from > 0.0 && to > from && step > 0.0 && to.is_finite()) {
        return Err(bad());
    }
    let count = ((to - from) / step).floor() + 1.0;
    if count > 100_000.0 {
        return Err(format!(
            "`{range}` asks for {count} speeds; use a larger step"
        ));
    }
    let mut speeds: Vec<f64> = (0..count as usize)
        .map(|i| from + i as f64 * step)
        .collect();
    if speeds.last().is_some_and(|&v| v < to - 1e-9 * to) {
        speeds.push(to);
    }
    Ok(Speeds(speeds))
}

/// The result of a critical-speed search.
#[derive(Serialize)]
pub struct CriticalReport {
    model: &'static str,
    range_kmh: [f64; 2],
    /// Whether a speed of the range is unstable; the other keys are present only then.
    found: bool,
    /// The lowest speed found unstable.
    #[serde(skip_serializing_if = "Option::is_none")]
    critical_speed_kmh: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    stable_below_kmh: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    mode: Option<ModeJson>,
}

impl fmt::Display for CriticalReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [from, to] = self.range_kmh;
        let (Some(speed), Some(mode)) = (self.critical_speed_kmh, &self.mode) else {
            return writeln!(
                f,
                "{}: no mode goes unstable between {from:.1} and {to:.1} km/h",
                self.model
            );
        };
        let below = match self.stable_below_kmh {
            Some(v) => format!("stable at {v:.1} km/h, "),
            None => "already unstable at the first speed; ".to_string(),
        };
        writeln!(
            f,
            "{}: critical speed {speed:.1} km/h ({below}unstable from {speed:.1} km/h)",
            self.model
        )?;
        writeln!(
            f,
            "mode: {} at {:.3} Hz, Re λ = {:.4} 1/s",
            mode.name,
            mode.imag / (2.0 * std::f64::consts::PI),
            mode.real
        )
    }
}

/// The critical speed of `model` over the scan `speeds_kmh`, km/h.
fn critical(model: &mut Model, speeds_kmh: &[f64]) -> Result<CriticalReport, Failure> {
    if model.info().running_speed().is_none() {
        return Err(Failure::Usage(format!(
            "model {} has no running speed parameter",
            model.info().name
        )));
    }
    let speeds: Vec<f64> = speeds_kmh.iter().map(|v| v / KMH).collect();
    let info = model.info();
    let result = critical_speed(
        |v| {
            model.set_speed(v)?;
            Ok::<_, railride::runtime::ParameterError>(model.matrices())
        },
        &speeds,
        0.1 / KMH,
    )
    .map_err(|e| anyhow!("critical speed of {}: {e}", info.name))?;
    Ok(CriticalReport {
        model: info.name,
        range_kmh: [speeds_kmh[0], speeds_kmh[speeds_kmh.len() - 1]],
        found: result.is_some(),
        critical_speed_kmh: result.as_ref().map(|c| c.speed * KMH),
        stable_below_kmh: result
            .as_ref()
            .and_then(|c| c.stable_below.map(|v| v * KMH)),
        mode: result
            .as_ref()
            .map(|c| ModeJson::of(info, &c.mode, c.speed)),
    })
}
