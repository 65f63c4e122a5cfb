//! The modes study: the eigenvalues of a model's first-order system at one speed — natural
//! frequency, damping ratio and the coordinates that dominate each mode, named as a ride
//! engineer would ("car body bounce") — with the mode shapes, which the drawings show, and the
//! places of the bodies at the run's values, where the drawings put them.

use std::fmt;

use anyhow::{Context, anyhow};
use railride::runtime::modes::{MARGINAL_GROWTH_RATE, Mode, ZERO_EIGENVALUE_TOLERANCE};
use railride::runtime::{Model, ModelInfo, OperatingPoint, Places, modes, units};
use serde::Serialize;

use crate::deliver::{File, Report, csv_file, csv_writer};
use crate::drawing;
use crate::failure::Failure;
use crate::parts::ModeJson;

/// The modes of `model` at its speed; with `undamped`, of the model with every damper
/// parameter (N·s/m or N·m·s) at 0, the creep of the wheel–rail contact left as it is.
pub fn modes(model: &Model, undamped: bool) -> Result<ModesReport, Failure> {
    let (model, dampers) = if undamped {
        model.undamped()
    } else {
        (model.clone(), Vec::new())
    };
    let info = model.info();
    crate::failure::check_places(&model)?;
    let found = modes::modes(&model.matrices())
        .map_err(|e| anyhow!("eigenmodes of {}: {}", info.name, e.named(info)))?;
    Ok(ModesReport::of(&model, found, undamped, dampers))
}

/// The modes of the vehicle at `point`, from the eigen-decompositions its frequency response
/// uses (a report that shows both decomposes the vehicle once).
pub fn at_point(point: &OperatingPoint) -> Result<ModesReport, Failure> {
    let info = point.info();
    let found = point
        .system()
        .modes()
        .map_err(|e| anyhow!("eigenmodes of {}: {}", info.name, e.named(info)))?;
    Ok(ModesReport::of(point.model(), found, false, Vec::new()))
}

impl ModesReport {
    /// The report of the modes `found` of `model`, `undamped` with the `dampers` set to 0.
    fn of(
        model: &Model,
        found: Vec<Mode>,
        undamped: bool,
        dampers: Vec<&'static str>,
    ) -> ModesReport {
        let info = model.info();
        ModesReport {
            model: info.name,
            speed_kmh: info
                .running_speed()
                .map(|_| units::kmh_stated(model.speed())),
            modes: ModeJson::all(info, &found, model.speed()),
            undamped,
            dampers_zeroed: dampers,
            shapes: found,
            places: model.places(),
            info,
        }
    }
}

impl ModesReport {
    /// The name `mode` has in the table: that of the mode of `shapes` equal to it (the one
    /// computed there, of a name made distinct from its neighbours'), or its own where the
    /// table has no such mode.
    pub fn name_of(&self, mode: &Mode) -> String {
        self.shapes
            .iter()
            .position(|m| m == mode)
            .and_then(|i| self.modes.get(i))
            .map_or_else(|| mode.name(self.info), |m| m.name.clone())
    }
}

/// The modes at one speed.
#[derive(Serialize)]
pub struct ModesReport {
    pub model: &'static str,
    /// Absent for a model without a running speed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub speed_kmh: Option<f64>,
    pub modes: Vec<ModeJson>,
    /// With --undamped: the damper parameters set to 0.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub undamped: bool,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub dampers_zeroed: Vec<&'static str>,
    /// The modes themselves, for the drawings.
    #[serde(skip)]
    pub shapes: Vec<Mode>,
    /// Where the bodies are at the run's values, for the drawings.
    #[serde(skip)]
    pub places: Places,
    #[serde(skip)]
    pub info: &'static ModelInfo,
}

impl fmt::Display for ModesReport {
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
            // A real eigenvalue does not oscillate: its |λ|/2π is a rate of decay, not a
            // frequency, which Re λ gives.
            let frequency = if m.aperiodic {
                "—".to_string()
            } else {
                fixed(m.frequency_hz, 3)
            };
            writeln!(
                f,
                "{:>3}  {:>9}  {:>7.4}  {:>10}  {:>10}  {} ({}){flag}",
                k + 1,
                frequency,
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

impl Report for ModesReport {
    /// modes.csv: one row per mode, and the drawings of the lowest modes and of the bending
    /// modes (mode_NN.svg, NN the mode's number).
    fn files(&self) -> Result<Vec<File>, Failure> {
        let r = self;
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
            let svg = drawing::mode(r.info, &r.places, &r.shapes[i]).into_string();
            files.push(File::new(format!("mode_{:02}.svg", i + 1), svg));
        }
        Ok(files)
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
