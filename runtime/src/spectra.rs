//! Track irregularity spectra: the power law of the paper, the US FRA classes 1–6 and the ERRI B176
//! low and high disturbance spectra, as spatial PSDs S(Ω) in m²/(rad/m) of the four track
//! components (vertical profile, alignment, cross-level and gauge, ride-analysis §2), and their
//! one-sided temporal PSDs S_t(f) in m²/Hz at a running speed. A spectrum is named by a short spec
//! string (`fra:6`, `erri:low`, `power:8.475e-7:2`, `default`) that [`TrackSpectrum`] parses and
//! prints; a [`Track`] adds which components enter and how the axles' inputs are related
//! ([`AxleCoherence`]).
//!
//! Ω is the spatial angular frequency in rad/m, V the speed in m/s and f the temporal frequency in
//! Hz; Ω = 2πf/V. The cross-level is a height difference z_L − z_R in m (an angle spectrum is
//! converted with the rail spacing it states), the gauge a difference y_L − y_R in m.

use std::f64::consts::PI;
use std::fmt;
use std::str::FromStr;

pub use crate::model::Component;

/// Roughness constant Csp of the default power law, in m²·rad/m.
///
/// **Assumed**: the paper does not print Csp. This is the low-frequency asymptote k·A_v of FRA class
/// 6 (0.25 × 0.0339 cm²·rad/m), used for both the vertical profile and the alignment.
pub const DEFAULT_POWER_CSP: f64 = 8.475e-7;

/// Exponent N of the default power law (dimensionless). **Assumed**, as [`DEFAULT_POWER_CSP`].
pub const DEFAULT_POWER_N: f64 = 2.0;

/// The FRA scale factor k (dimensionless).
pub const FRA_K: f64 = 0.25;

/// The FRA break frequency Ω_c in rad/m.
pub const FRA_OMEGA_C: f64 = 0.8245;

/// FRA vertical roughness A_v of classes 1–6, in m²·rad/m (the cm²·rad/m values × 1e-4).
pub const FRA_A_V: [f64; 6] = [
    1.2107e-4, 1.0181e-4, 0.6816e-4, 0.5376e-4, 0.2095e-4, 0.0339e-4,
];

/// FRA alignment roughness A_a of classes 1–6, in m²·rad/m.
///
/// The values of classes 1–5 are **unconfirmed** (not read from the printed source); class 6 is.
pub const FRA_A_A: [f64; 6] = [
    3.3634e-4, 1.2107e-4, 0.4128e-4, 0.3027e-4, 0.0762e-4, 0.0339e-4,
];

/// FRA cross-level break frequency Ω_s of classes 1–6, in rad/m.
///
/// The values of classes 1–5 are **unconfirmed** (not read from the printed source); class 6 is.
pub const FRA_OMEGA_S: [f64; 6] = [0.6046, 0.9308, 0.8520, 1.1312, 0.8209, 0.4380];

/// The ERRI B176 break frequency Ω_c in rad/m.
pub const ERRI_OMEGA_C: f64 = 0.8246;

/// The ERRI B176 low-frequency break Ω_r in rad/m.
pub const ERRI_OMEGA_R: f64 = 0.0206;

/// The ERRI B176 cross-level and gauge break Ω_s in rad/m.
pub const ERRI_OMEGA_S: f64 = 0.438;

/// Half the rail spacing b that the ERRI B176 cross-level spectrum (an angle) states, m: the
/// height difference is the angle × 2b.
pub const ERRI_HALF_SPACING: f64 = 0.75;

/// Why a track spectrum could not be parsed, built or evaluated.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SpectrumError {
    /// The spec string is empty or only whitespace.
    #[error(
        "empty track spectrum spec; expected fra:1…fra:6, erri:low, erri:high, power:CSP:N or default"
    )]
    Empty,
    /// The part before the first `:` names no known family.
    #[error(
        "unknown track spectrum `{0}`; expected fra:1…fra:6, erri:low, erri:high, power:CSP:N or default"
    )]
    UnknownKind(String),
    /// `fra:` followed by something other than 1…6.
    #[error("FRA track class `{0}` is not one of 1, 2, 3, 4, 5, 6")]
    BadFraClass(String),
    /// `erri:` followed by something other than `low` or `high`.
    #[error("ERRI B176 level `{0}` is not `low` or `high`")]
    BadErriLevel(String),
    /// `default` followed by more fields.
    #[error("the default track spectrum takes no fields, got `{0}`")]
    DefaultWithFields(String),
    /// `power` not followed by two or four fields.
    #[error(
        "power-law spec `{0}` must have the form power:CSP:N or power:CSP:N:CSP_C:N_C, \
         e.g. power:8.475e-7:2"
    )]
    BadPowerShape(String),
    /// A power-law field that is not a number.
    #[error("power-law {field} `{text}` is not a number")]
    NotANumber { field: &'static str, text: String },
    /// A power-law coefficient or exponent that is zero, negative, NaN or infinite.
    #[error("power-law {field} must be finite and positive, got {value}")]
    OutOfRange { field: &'static str, value: f64 },
    /// A running speed that is zero, negative, NaN or infinite.
    #[error("speed must be finite and positive (m/s), got {0}")]
    BadSpeed(f64),
    /// A track level (a factor on the PSD) that is zero, negative, NaN or infinite.
    #[error("a track level, a factor on the spectrum's PSD, must be finite and positive, got {0}")]
    BadLevel(f64),
    /// A component was asked for that the spectrum does not define.
    #[error("the track spectrum {spectrum} defines no {component} spectrum (it defines {defined})")]
    UndefinedComponent {
        component: Component,
        spectrum: String,
        defined: String,
    },
    /// A component word that is not one of the four.
    #[error("unknown track component `{0}`; expected vertical, cross-level, alignment or gauge")]
    UnknownComponent(String),
    /// An empty list of components.
    #[error(
        "no track component selected; name at least one of vertical, cross-level, alignment, gauge"
    )]
    NoComponents,
    /// An axle-coherence word that is not one of the three.
    #[error("unknown axle coherence `{0}`; expected full, in-phase or independent")]
    UnknownCoherence(String),
}

/// A power-law spectrum S(Ω) = Csp·Ω^(−N): of the vertical profile and the alignment together,
/// or of the cross-level.
///
/// Csp is in m²·(rad/m)^(N−1) (m²·rad/m for N = 2) and N is dimensionless; both are finite and
/// positive by construction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PowerLaw {
    csp: f64,
    n: f64,
}

impl PowerLaw {
    /// The default power law Csp = 8.475e-7 m²·rad/m, N = 2 (an **assumption**, see
    /// [`DEFAULT_POWER_CSP`]).
    pub const DEFAULT: PowerLaw = PowerLaw {
        csp: DEFAULT_POWER_CSP,
        n: DEFAULT_POWER_N,
    };

    /// Builds S(Ω) = Csp·Ω^(−N); both numbers must be finite and positive.
    pub fn new(csp: f64, n: f64) -> Result<Self, SpectrumError> {
        Self::checked(csp, n, ["coefficient CSP", "exponent N"])
    }

    /// [`PowerLaw::new`], naming the two numbers `fields` in its error.
    fn checked(csp: f64, n: f64, fields: [&'static str; 2]) -> Result<Self, SpectrumError> {
        for (field, value) in fields.into_iter().zip([csp, n]) {
            if !(value.is_finite() && value > 0.0) {
                return Err(SpectrumError::OutOfRange { field, value });
            }
        }
        Ok(PowerLaw { csp, n })
    }

    /// The coefficient Csp in m²·(rad/m)^(N−1).
    pub fn csp(&self) -> f64 {
        self.csp
    }

    /// The exponent N (dimensionless).
    pub fn n(&self) -> f64 {
        self.n
    }

    /// Whether this is exactly the assumed default (Csp = 8.475e-7, N = 2).
    pub fn is_default(&self) -> bool {
        *self == Self::DEFAULT
    }
}

impl Default for PowerLaw {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// A US FRA track class, 1 (worst) to 6 (best).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FraClass(u8);

impl FraClass {
    /// The class with this number; only 1…6 exist.
    pub fn new(class: u8) -> Option<Self> {
        (1..=6).contains(&class).then_some(FraClass(class))
    }

    /// The class number, 1…6.
    pub fn number(self) -> u8 {
        self.0
    }

    /// Vertical roughness A_v in m²·rad/m.
    pub fn a_v(self) -> f64 {
        FRA_A_V[self.index()]
    }

    /// Alignment roughness A_a in m²·rad/m (**unconfirmed** for classes 1–5).
    pub fn a_a(self) -> f64 {
        FRA_A_A[self.index()]
    }

    /// Cross-level break frequency Ω_s in rad/m (**unconfirmed** for classes 1–5).
    pub fn omega_s(self) -> f64 {
        FRA_OMEGA_S[self.index()]
    }

    fn index(self) -> usize {
        usize::from(self.0 - 1)
    }
}

/// The two ERRI B176 disturbance levels.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ErriLevel {
    /// Low disturbance (good track).
    Low,
    /// High disturbance.
    High,
}

impl ErriLevel {
    /// Vertical roughness A_v in m·rad: 4.032e-7 (low) or 10.80e-7 (high).
    pub fn a_v(self) -> f64 {
        match self {
            ErriLevel::Low => 4.032e-7,
            ErriLevel::High => 10.80e-7,
        }
    }

    /// Alignment roughness A_a in m·rad: 2.119e-7 (low) or 6.125e-7 (high).
    pub fn a_a(self) -> f64 {
        match self {
            ErriLevel::Low => 2.119e-7,
            ErriLevel::High => 6.125e-7,
        }
    }

    /// Gauge roughness A_g in m·rad: 0.532e-7 (low) or 1.032e-7 (high).
    pub fn a_g(self) -> f64 {
        match self {
            ErriLevel::Low => 0.532e-7,
            ErriLevel::High => 1.032e-7,
        }
    }

    /// The word used in spec strings.
    pub fn as_str(self) -> &'static str {
        match self {
            ErriLevel::Low => "low",
            ErriLevel::High => "high",
        }
    }
}

/// A track irregularity spectrum: a spatial PSD for each track component it defines.
///
/// The spec string form is `fra:1`…`fra:6`, `erri:low`, `erri:high`, `power:CSP:N`,
/// `power:CSP:N:CSP_C:N_C` or `default` (the default power law); [`Display`](fmt::Display) prints
/// a spec that parses back to the same value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TrackSpectrum {
    /// S(Ω) = Csp·Ω^(−N) for the vertical profile and the alignment, and optionally a power law
    /// of its own for the cross-level; no gauge.
    PowerLaw {
        profile: PowerLaw,
        cross_level: Option<PowerLaw>,
    },
    /// S_v = k·A_v·Ω_c²/(Ω²·(Ω² + Ω_c²)), S_a likewise with A_a;
    /// S_c = 4k·A_v·Ω_c²/((Ω² + Ω_c²)(Ω² + Ω_s²)), S_g likewise with A_g = A_v.
    Fra(FraClass),
    /// S_v = A_v·Ω_c²/((Ω² + Ω_r²)·(Ω² + Ω_c²)), S_a likewise with A_a;
    /// S_c = (2b)²·(A_v/b²)·Ω_c²·Ω²/((Ω² + Ω_r²)(Ω² + Ω_c²)(Ω² + Ω_s²)), S_g likewise with A_g
    /// (without the (2b)²/b²).
    Erri(ErriLevel),
}

impl Default for TrackSpectrum {
    /// The default power law, Csp = 8.475e-7 m²·rad/m and N = 2 (an **assumption**), without
    /// cross-level.
    fn default() -> Self {
        TrackSpectrum::PowerLaw {
            profile: PowerLaw::DEFAULT,
            cross_level: None,
        }
    }
}

impl TrackSpectrum {
    /// Whether the spectrum defines a PSD for `component`.
    pub fn defines(&self, component: Component) -> bool {
        match *self {
            TrackSpectrum::PowerLaw { cross_level, .. } => match component {
                Component::Vertical | Component::Alignment => true,
                Component::CrossLevel => cross_level.is_some(),
                Component::Gauge => false,
            },
            TrackSpectrum::Fra(_) | TrackSpectrum::Erri(_) => true,
        }
    }

    /// The components the spectrum defines.
    pub fn components(&self) -> ComponentSet {
        ComponentSet::of(Component::ALL.into_iter().filter(|&c| self.defines(c)))
    }

    /// The spatial PSD S(Ω) of `component` in m²/(rad/m) at Ω rad/m; 0 for a component the
    /// spectrum does not define (see [`TrackSpectrum::defines`]).
    ///
    /// Every form is even in Ω, so |Ω| is used; the power-law and FRA forms of the vertical
    /// profile and the alignment are infinite at Ω = 0.
    pub fn spatial_psd(&self, component: Component, omega: f64) -> f64 {
        self.shape(component).value(omega)
    }

    /// The logarithmic slope d ln S/d ln Ω of `component`'s spatial PSD at Ω rad/m, in closed
    /// form (−N for a power law); 0 for a component the spectrum does not define.
    pub fn log_slope(&self, component: Component, omega: f64) -> f64 {
        self.shape(component).log_slope(omega)
    }

    /// The closed form of one component's spatial PSD.
    fn shape(&self, component: Component) -> Shape {
        match *self {
            TrackSpectrum::PowerLaw {
                profile,
                cross_level,
            } => {
                let law = match component {
                    Component::Vertical | Component::Alignment => Some(profile),
                    Component::CrossLevel => cross_level,
                    Component::Gauge => None,
                };
                law.map_or(Shape::None, |p| Shape::Power { csp: p.csp, n: p.n })
            }
            TrackSpectrum::Fra(class) => {
                let wc2 = FRA_OMEGA_C * FRA_OMEGA_C;
                match component {
                    Component::Vertical => {
                        Shape::rational(FRA_K * class.a_v() * wc2, -2, &[FRA_OMEGA_C])
                    }
                    Component::Alignment => {
                        Shape::rational(FRA_K * class.a_a() * wc2, -2, &[FRA_OMEGA_C])
                    }
                    // The gauge takes A_g = A_v, a common choice (**unconfirmed**).
                    Component::CrossLevel | Component::Gauge => Shape::rational(
                        4.0 * FRA_K * class.a_v() * wc2,
                        0,
                        &[FRA_OMEGA_C, class.omega_s()],
                    ),
                }
            }
            TrackSpectrum::Erri(level) => {
                let wc2 = ERRI_OMEGA_C * ERRI_OMEGA_C;
                let profile = [ERRI_OMEGA_R, ERRI_OMEGA_C];
                let difference = [ERRI_OMEGA_R, ERRI_OMEGA_C, ERRI_OMEGA_S];
                let b = ERRI_HALF_SPACING;
                match component {
                    Component::Vertical => Shape::rational(level.a_v() * wc2, 0, &profile),
                    Component::Alignment => Shape::rational(level.a_a() * wc2, 0, &profile),
                    // An angle spectrum (A_v/b²·…, rad²/(rad/m)) times (2b)², a height
                    // difference.
                    Component::CrossLevel => Shape::rational(
                        (2.0 * b).powi(2) * level.a_v() / (b * b) * wc2,
                        2,
                        &difference,
                    ),
                    Component::Gauge => Shape::rational(level.a_g() * wc2, 2, &difference),
                }
            }
        }
    }

    /// This spectrum, with every component it defines and the axles fully coherent, as seen at
    /// speed V m/s; V must be finite and positive.
    pub fn at_speed(&self, speed: f64) -> Result<TemporalSpectrum, SpectrumError> {
        Track::from(*self).at_speed(speed)
    }

    /// Whether this is the default power law, whose constants are an assumption.
    pub fn is_assumed_default(&self) -> bool {
        *self == TrackSpectrum::default()
    }

    /// One human-readable phrase naming the spectrum and, for the default power law, saying that
    /// its constants are assumed; [`Track::describe`] adds the components and the coherence.
    pub fn describe(&self) -> String {
        match *self {
            TrackSpectrum::PowerLaw {
                profile,
                cross_level,
            } => {
                let mut text = format!(
                    "power law S(Ω) = {:e}·Ω^-{} m²/(rad/m)",
                    profile.csp, profile.n
                );
                if let Some(c) = cross_level {
                    text += &format!(", cross-level {:e}·Ω^-{} m²/(rad/m)", c.csp, c.n);
                }
                if profile.is_default() {
                    text += " (default, assumed: Csp is the FRA class 6 asymptote and N = 2; \
                             give --track for a measured or a standard spectrum)";
                }
                text
            }
            TrackSpectrum::Fra(class) if class.number() == 6 => {
                "US FRA class 6 track (gauge roughness A_g = A_v unconfirmed)".to_string()
            }
            TrackSpectrum::Fra(class) => format!(
                "US FRA class {} track (alignment roughness, Ω_s and gauge roughness unconfirmed)",
                class.number()
            ),
            TrackSpectrum::Erri(level) => {
                format!("ERRI B176 {} disturbance track", level.as_str())
            }
        }
    }
}

/// The closed form of a spatial PSD: Csp·|Ω|^−N, or scale·|Ω|^p/Π_k(Ω² + Ω_k²) with up to three
/// break frequencies Ω_k (rad/m), the form of every FRA and ERRI component.
#[derive(Clone, Copy, Debug)]
enum Shape {
    None,
    Power {
        csp: f64,
        n: f64,
    },
    Rational {
        scale: f64,
        power: i32,
        breaks: [f64; 3],
        count: usize,
    },
}

impl Shape {
    fn rational(scale: f64, power: i32, breaks: &[f64]) -> Shape {
        let mut all = [0.0; 3];
        all[..breaks.len()].copy_from_slice(breaks);
        Shape::Rational {
            scale,
            power,
            breaks: all,
            count: breaks.len(),
        }
    }

    fn value(self, omega: f64) -> f64 {
        let w2 = omega * omega;
        match self {
            Shape::None => 0.0,
            Shape::Power { csp, n } => csp * omega.abs().powf(-n),
            Shape::Rational {
                scale,
                power,
                breaks,
                count,
            } => {
                let denominator: f64 = breaks[..count].iter().map(|b| w2 + b * b).product();
                scale * omega.abs().powi(power) / denominator
            }
        }
    }

    /// d ln S/d ln Ω = p − Σ_k 2Ω²/(Ω² + Ω_k²), or −N.
    fn log_slope(self, omega: f64) -> f64 {
        let w2 = omega * omega;
        match self {
            Shape::None => 0.0,
            Shape::Power { n, .. } => -n,
            Shape::Rational {
                power,
                breaks,
                count,
                ..
            } => {
                let poles: f64 = breaks[..count]
                    .iter()
                    .map(|b| 2.0 * w2 / (w2 + b * b))
                    .sum();
                f64::from(power) - poles
            }
        }
    }
}

impl fmt::Display for TrackSpectrum {
    /// Prints the spec string; `{:e}` and `{}` of an `f64` are the shortest text that reads back
    /// to the same number, so the output parses to an equal value.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TrackSpectrum::PowerLaw {
                profile,
                cross_level,
            } => {
                write!(f, "power:{:e}:{}", profile.csp, profile.n)?;
                match cross_level {
                    Some(c) => write!(f, ":{:e}:{}", c.csp, c.n),
                    None => Ok(()),
                }
            }
            TrackSpectrum::Fra(class) => write!(f, "fra:{}", class.number()),
            TrackSpectrum::Erri(level) => write!(f, "erri:{}", level.as_str()),
        }
    }
}

impl FromStr for TrackSpectrum {
    type Err = SpectrumError;

    /// Parses `fra:1`…`fra:6`, `erri:low`, `erri:high`, `power:CSP:N` or `default`; surrounding
    /// whitespace is ignored and the words are case-insensitive.
    fn from_str(spec: &str) -> Result<Self, Self::Err> {
        let spec = spec.trim();
        if spec.is_empty() {
            return Err(SpectrumError::Empty);
        }
        let (kind, rest) = match spec.split_once(':') {
            Some((kind, rest)) => (kind.trim(), Some(rest)),
            None => (spec, None),
        };
        match (kind.to_ascii_lowercase().as_str(), rest) {
            ("default", None) => Ok(TrackSpectrum::default()),
            ("default", Some(_)) => Err(SpectrumError::DefaultWithFields(spec.to_string())),
            ("fra", rest) => {
                let text = rest.unwrap_or("").trim();
                text.parse::<u8>()
                    .ok()
                    .and_then(FraClass::new)
                    .map(TrackSpectrum::Fra)
                    .ok_or_else(|| SpectrumError::BadFraClass(text.to_string()))
            }
            ("erri", rest) => {
                let text = rest.unwrap_or("").trim();
                match text.to_ascii_lowercase().as_str() {
                    "low" => Ok(TrackSpectrum::Erri(ErriLevel::Low)),
                    "high" => Ok(TrackSpectrum::Erri(ErriLevel::High)),
                    _ => Err(SpectrumError::BadErriLevel(text.to_string())),
                }
            }
            ("power", rest) => {
                let fields: Vec<&str> = rest.map(|r| r.split(':').collect()).unwrap_or_default();
                let law = |csp: &str, n: &str, names: [&'static str; 2]| {
                    let (csp, n) = (parse_number(names[0], csp)?, parse_number(names[1], n)?);
                    PowerLaw::checked(csp, n, names)
                };
                let profile = ["coefficient CSP", "exponent N"];
                let cross = ["cross-level coefficient CSP_C", "cross-level exponent N_C"];
                let (profile, cross_level) = match fields.as_slice() {
                    [csp, n] => (law(csp, n, profile)?, None),
                    [csp, n, csp_c, n_c] => (law(csp, n, profile)?, Some(law(csp_c, n_c, cross)?)),
                    _ => return Err(SpectrumError::BadPowerShape(spec.to_string())),
                };
                Ok(TrackSpectrum::PowerLaw {
                    profile,
                    cross_level,
                })
            }
            _ => Err(SpectrumError::UnknownKind(kind.to_string())),
        }
    }
}

fn parse_number(field: &'static str, text: &str) -> Result<f64, SpectrumError> {
    let text = text.trim();
    text.parse::<f64>().map_err(|_| SpectrumError::NotANumber {
        field,
        text: text.to_string(),
    })
}

/// A set of track components.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct ComponentSet(u8);

impl ComponentSet {
    /// The set of these components.
    pub fn of(components: impl IntoIterator<Item = Component>) -> ComponentSet {
        ComponentSet(
            components
                .into_iter()
                .fold(0, |bits, c| bits | 1 << c as u8),
        )
    }

    /// Whether `component` is in the set.
    pub fn contains(self, component: Component) -> bool {
        self.0 & (1 << component as u8) != 0
    }

    /// The components of the set, in the order of [`Component::ALL`].
    pub fn iter(self) -> impl Iterator<Item = Component> {
        Component::ALL
            .into_iter()
            .filter(move |&c| self.contains(c))
    }

    /// Whether the set is empty.
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The words, comma-separated: `vertical,alignment,cross-level`.
    pub fn words(self) -> String {
        self.iter()
            .map(Component::word)
            .collect::<Vec<_>>()
            .join(",")
    }

    /// The phrases in a sentence: "vertical profile, alignment and cross-level".
    pub fn phrase(self) -> String {
        let phrases: Vec<&str> = self.iter().map(Component::phrase).collect();
        match phrases.split_last() {
            None => "no component".to_string(),
            Some((last, [])) => last.to_string(),
            Some((last, rest)) => format!("{} and {last}", rest.join(", ")),
        }
    }
}

impl FromStr for ComponentSet {
    type Err = SpectrumError;

    /// Parses a comma-separated list of `vertical`, `cross-level`, `alignment`, `gauge`.
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let mut components = Vec::new();
        for word in text.split(',').map(str::trim).filter(|w| !w.is_empty()) {
            let word = word.to_ascii_lowercase();
            let component = Component::from_word(&word.replace('_', "-"))
                .ok_or(SpectrumError::UnknownComponent(word))?;
            components.push(component);
        }
        let set = ComponentSet::of(components);
        if set.is_empty() {
            return Err(SpectrumError::NoComponents);
        }
        Ok(set)
    }
}

/// How the inputs of successive axles are related.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum AxleCoherence {
    /// Every axle runs over the same track: the leading axle's profile, delayed by the time the
    /// vehicle takes to cover the distance, τ_k = (x_lead − x_k)/V. The physics.
    #[default]
    Full,
    /// Every axle sees the same profile at the same time (no delays): the bogies bounce in phase.
    InPhase,
    /// The axles see independent profiles of the same spectrum (inputs at one position, one
    /// axle's wheels, still share theirs).
    Independent,
}

impl AxleCoherence {
    /// Every option.
    pub const ALL: [AxleCoherence; 3] = [
        AxleCoherence::Full,
        AxleCoherence::InPhase,
        AxleCoherence::Independent,
    ];

    /// The word used on the command line and in JSON.
    pub fn word(self) -> &'static str {
        match self {
            AxleCoherence::Full => "full",
            AxleCoherence::InPhase => "in-phase",
            AxleCoherence::Independent => "independent",
        }
    }

    /// A phrase for the printed track line.
    pub fn phrase(self) -> &'static str {
        match self {
            AxleCoherence::Full => "each axle delayed by its position (full coherence)",
            AxleCoherence::InPhase => "all axles in phase, without delays (in-phase)",
            AxleCoherence::Independent => "the axles' profiles independent (independent)",
        }
    }
}

impl fmt::Display for AxleCoherence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.word())
    }
}

impl FromStr for AxleCoherence {
    type Err = SpectrumError;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let word = text.trim().to_ascii_lowercase();
        AxleCoherence::ALL
            .into_iter()
            .find(|c| c.word() == word.replace('_', "-"))
            .ok_or(SpectrumError::UnknownCoherence(word))
    }
}

/// The track a vehicle runs on, as its analyses see it: a spectrum, the components of it that
/// enter, how the axles' inputs are related, and a level: a factor on the spectrum's PSD (1 for
/// the spectrum as named, another where a fit to a record found the track rougher or smoother).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Track {
    spectrum: TrackSpectrum,
    components: ComponentSet,
    coherence: AxleCoherence,
    level: f64,
}

impl Default for Track {
    /// The default power law (vertical profile and alignment), full coherence: the paper's
    /// configuration.
    fn default() -> Self {
        Track::from(TrackSpectrum::default())
    }
}

impl From<TrackSpectrum> for Track {
    /// Every component the spectrum defines, full coherence.
    fn from(spectrum: TrackSpectrum) -> Self {
        Track {
            spectrum,
            components: spectrum.components(),
            coherence: AxleCoherence::Full,
            level: 1.0,
        }
    }
}

impl Track {
    /// The track of `spectrum` with the `components` that enter (`None`: every component the
    /// spectrum defines) and the axles' `coherence`; a component the spectrum does not define
    /// is an error.
    pub fn new(
        spectrum: TrackSpectrum,
        components: Option<ComponentSet>,
        coherence: AxleCoherence,
    ) -> Result<Track, SpectrumError> {
        let components = match components {
            None => spectrum.components(),
            Some(set) => {
                if set.is_empty() {
                    return Err(SpectrumError::NoComponents);
                }
                if let Some(component) = set.iter().find(|&c| !spectrum.defines(c)) {
                    return Err(SpectrumError::UndefinedComponent {
                        component,
                        spectrum: if spectrum.is_assumed_default() {
                            format!("{spectrum} (the default track)")
                        } else {
                            spectrum.to_string()
                        },
                        defined: spectrum.components().phrase(),
                    });
                }
                set
            }
        };
        Ok(Track {
            spectrum,
            components,
            coherence,
            level: 1.0,
        })
    }

    /// The spectrum.
    pub fn spectrum(&self) -> TrackSpectrum {
        self.spectrum
    }

    /// The components that enter.
    pub fn components(&self) -> ComponentSet {
        self.components
    }

    /// How the axles' inputs are related.
    pub fn coherence(&self) -> AxleCoherence {
        self.coherence
    }

    /// This track with another coherence.
    pub fn with_coherence(self, coherence: AxleCoherence) -> Track {
        Track { coherence, ..self }
    }

    /// The factor on the spectrum's PSD: 1 for the spectrum as named.
    pub fn level(&self) -> f64 {
        self.level
    }

    /// This track with its PSD `level` times the spectrum's (a fitted track level); the level
    /// must be finite and positive.
    pub fn with_level(self, level: f64) -> Result<Track, SpectrumError> {
        if level.is_finite() && level > 0.0 {
            Ok(Track { level, ..self })
        } else {
            Err(SpectrumError::BadLevel(level))
        }
    }

    /// Whether the spectrum is the default power law, whose constants are an assumption.
    pub fn is_assumed_default(&self) -> bool {
        self.spectrum.is_assumed_default()
    }

    /// This track as seen at speed V m/s; V must be finite and positive.
    pub fn at_speed(&self, speed: f64) -> Result<TemporalSpectrum, SpectrumError> {
        if speed.is_finite() && speed > 0.0 {
            Ok(TemporalSpectrum {
                track: *self,
                speed,
            })
        } else {
            Err(SpectrumError::BadSpeed(speed))
        }
    }

    /// One line for reports: the spectrum (and its level where it is not 1), the components
    /// that enter, and the coherence.
    pub fn describe(&self) -> String {
        let level = if self.level == 1.0 {
            String::new()
        } else {
            format!(" at {:.3} times its PSD", self.level)
        };
        format!(
            "{}{level}; {}; {}",
            self.spectrum.describe(),
            self.components.phrase(),
            self.coherence.phrase()
        )
    }
}

/// A track seen at a fixed, validated speed: temporal PSDs in m²/Hz.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TemporalSpectrum {
    track: Track,
    speed: f64,
}

impl TemporalSpectrum {
    /// The one-sided temporal PSD S_t(f) = (2π/V)·S(2πf/V) of `component` in m²/Hz at f Hz,
    /// which conserves the variance: ∫S_t df over [f1, f2] equals ∫S dΩ over
    /// [2πf1/V, 2πf2/V]. 0 for a component that does not enter.
    pub fn psd(&self, component: Component, frequency: f64) -> f64 {
        if !self.track.components.contains(component) {
            return 0.0;
        }
        let scale = 2.0 * PI / self.speed;
        self.track.level
            * scale
            * self
                .track
                .spectrum
                .spatial_psd(component, scale * frequency)
    }

    /// ∂S_t/∂V of `component` at f Hz, (m²/Hz)/(m/s), in closed form: with Ω = 2πf/V,
    /// ∂S_t/∂V = −(S_t/V)·(1 + d ln S/d ln Ω). 0 for a component that does not enter.
    pub fn speed_derivative(&self, component: Component, frequency: f64) -> f64 {
        let level = self.psd(component, frequency);
        if level == 0.0 {
            return 0.0;
        }
        let omega = 2.0 * PI * frequency / self.speed;
        -level / self.speed * (1.0 + self.track.spectrum.log_slope(component, omega))
    }

    /// The speed V in m/s.
    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// The underlying spatial spectrum.
    pub fn spectrum(&self) -> TrackSpectrum {
        self.track.spectrum
    }

    /// The track: spectrum, components and coherence.
    pub fn track(&self) -> Track {
        self.track
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::{assert_printed, assert_rel};

    fn spec(s: &str) -> TrackSpectrum {
        s.parse()
            .unwrap_or_else(|e| panic!("`{s}` should parse: {e}"))
    }

    /// Trapezoid integral of `f` over [a, b] on a geometric grid of `n` intervals.
    fn integrate_log(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
        let ratio = (b / a).powf(1.0 / n as f64);
        let mut sum = 0.0;
        let mut x0 = a;
        for i in 1..=n {
            let x1 = if i == n { b } else { x0 * ratio };
            sum += 0.5 * (f(x0) + f(x1)) * (x1 - x0);
            x0 = x1;
        }
        sum
    }

    #[test]
    fn fra_class_6_vertical_matches_reference() {
        let s = spec("fra:6");
        assert_printed(s.spatial_psd(Component::Vertical, 0.1), "8.352e-5");
        assert_printed(s.spatial_psd(Component::Vertical, 1.0), "3.430e-7");
        assert_printed(s.spatial_psd(Component::Vertical, 10.0), "5.722e-11");
    }

    #[test]
    fn erri_low_vertical_matches_reference() {
        let s = spec("erri:low");
        assert_printed(s.spatial_psd(Component::Vertical, 0.1), "3.812e-5");
        assert_printed(s.spatial_psd(Component::Vertical, 1.0), "1.631e-7");
        assert_printed(s.spatial_psd(Component::Vertical, 10.0), "2.723e-11");
    }

    #[test]
    fn temporal_psd_at_130_kmh_matches_reference() {
        let s = spec("fra:6");
        let v = 130.0 / 3.6;
        let t = s.at_speed(v).unwrap();
        let at = |f| t.psd(Component::Vertical, f);
        assert_printed(at(1.0), "4.66e-6");
        assert_printed(at(5.0), "9.22e-8");
        assert_printed(at(10.0), "8.93e-9");
    }

    #[test]
    fn default_is_fra_class_6_asymptote() {
        // k·A_v of class 6 is the default Csp, and the FRA form tends to k·A_v·Ω^-2 for Ω ≪ Ω_c.
        assert_rel(FRA_K * FRA_A_V[5], DEFAULT_POWER_CSP, 1e-12);
        let fra = spec("fra:6");
        let power = spec("default");
        let omega = 1e-3;
        assert_rel(
            fra.spatial_psd(Component::Vertical, omega),
            power.spatial_psd(Component::Vertical, omega),
            1e-5,
        );
        assert_eq!(
            power.spatial_psd(Component::Vertical, 0.3),
            power.spatial_psd(Component::Alignment, 0.3)
        );
        assert_rel(
            power.spatial_psd(Component::Alignment, 2.0),
            8.475e-7 / 4.0,
            1e-12,
        );
    }

    #[test]
    fn lateral_uses_alignment() {
        let fra1 = spec("fra:1");
        let wc2 = 0.8245f64 * 0.8245;
        let expected = 0.25 * 3.3634e-4 * wc2 / (1.0 * (1.0 + wc2));
        assert_rel(fra1.spatial_psd(Component::Alignment, 1.0), expected, 1e-12);
        let erri = spec("erri:high");
        let wc2 = 0.8246f64 * 0.8246;
        let expected = 6.125e-7 * wc2 / ((1.0 + 0.0206 * 0.0206) * (1.0 + wc2));
        assert_rel(erri.spatial_psd(Component::Alignment, 1.0), expected, 1e-12);
    }

    #[test]
    fn fra_cross_level_and_gauge() {
        let c = spec("fra:6").spatial_psd(Component::CrossLevel, 1.0);
        let wc2 = 0.8245f64 * 0.8245;
        let expected = 4.0 * 0.25 * 0.0339e-4 * wc2 / ((1.0 + wc2) * (1.0 + 0.438 * 0.438));
        assert_rel(c, expected, 1e-12);
        assert!(!spec("default").defines(Component::CrossLevel));
        // The printed check value, and the gauge with A_g = A_v the same curve.
        assert_printed(c, "1.151e-6");
        let fra6 = spec("fra:6");
        assert_eq!(
            fra6.spatial_psd(Component::Gauge, 0.7),
            fra6.spatial_psd(Component::CrossLevel, 0.7)
        );
    }

    #[test]
    fn erri_cross_level_is_the_angle_spectrum_times_the_spacing_squared() {
        let low = spec("erri:low");
        assert_printed(low.spatial_psd(Component::Alignment, 1.0), "8.573e-8");
        let (wc2, wr2, ws2) = (0.8246f64.powi(2), 0.0206f64.powi(2), 0.438f64.powi(2));
        let omega: f64 = 0.3;
        let w2 = omega * omega;
        let shape = wc2 * w2 / ((w2 + wr2) * (w2 + wc2) * (w2 + ws2));
        // The angle spectrum (A_v/b²)·shape in rad²/(rad/m), × (2b)² = 2.25 m² for metres.
        let angle = 4.032e-7 / (0.75 * 0.75) * shape;
        assert_rel(
            low.spatial_psd(Component::CrossLevel, omega),
            angle * 1.5 * 1.5,
            1e-12,
        );
        assert_rel(
            low.spatial_psd(Component::Gauge, omega),
            0.532e-7 * shape,
            1e-12,
        );
        let high = spec("erri:high");
        assert_rel(
            high.spatial_psd(Component::Gauge, omega),
            1.032e-7 * shape,
            1e-12,
        );
        // Both vanish at Ω = 0 (a difference of the rails has no mean slope).
        assert_eq!(low.spatial_psd(Component::CrossLevel, 0.0), 0.0);
    }

    #[test]
    fn components_defined_and_selected() {
        let all = ComponentSet::of(Component::ALL);
        assert_eq!(spec("fra:3").components(), all);
        assert_eq!(spec("erri:high").components(), all);
        let profile = ComponentSet::of([Component::Vertical, Component::Alignment]);
        assert_eq!(spec("default").components(), profile);
        let power = spec("power:1e-6:2:4e-7:2.5");
        assert!(power.defines(Component::CrossLevel) && !power.defines(Component::Gauge));
        assert_rel(
            power.spatial_psd(Component::CrossLevel, 2.0),
            4e-7 * 2f64.powf(-2.5),
            1e-12,
        );
        assert_rel(
            power.spatial_psd(Component::Alignment, 2.0),
            1e-6 / 4.0,
            1e-12,
        );
        assert_eq!(spec("default").spatial_psd(Component::Gauge, 1.0), 0.0);
        // Parsing a list, in any order and case, with `_` for `-`.
        let set: ComponentSet = "Cross_Level, vertical".parse().unwrap();
        assert_eq!(
            set,
            ComponentSet::of([Component::CrossLevel, Component::Vertical])
        );
        assert_eq!(set.words(), "vertical,cross-level");
        assert_eq!(
            all.phrase(),
            "vertical profile, alignment, cross-level and gauge"
        );
        assert_eq!(
            "vertical,roll".parse::<ComponentSet>(),
            Err(SpectrumError::UnknownComponent("roll".into()))
        );
        assert_eq!(
            " , ".parse::<ComponentSet>(),
            Err(SpectrumError::NoComponents)
        );
        // A track selects among what its spectrum defines.
        let coherence = AxleCoherence::Full;
        let track = Track::new(spec("fra:5"), Some(profile), coherence).unwrap();
        assert_eq!(track.components(), profile);
        let temporal = track.at_speed(30.0).unwrap();
        assert_eq!(temporal.psd(Component::CrossLevel, 2.0), 0.0);
        assert!(temporal.psd(Component::Vertical, 2.0) > 0.0);
        let err = Track::new(spec("default"), Some(all), coherence).unwrap_err();
        assert!(err.to_string().contains("defines no cross-level"), "{err}");
        assert_eq!(
            Track::new(spec("fra:5"), None, coherence)
                .unwrap()
                .components(),
            all
        );
        assert_eq!(Track::default().components(), profile);
        let line = Track::from(spec("fra:5")).describe();
        assert!(
            line.contains("cross-level and gauge") && line.contains("full coherence"),
            "{line}"
        );
    }

    #[test]
    fn coherence_words() {
        for c in AxleCoherence::ALL {
            assert_eq!(c.word().parse::<AxleCoherence>(), Ok(c));
        }
        assert_eq!(
            "In_Phase".parse::<AxleCoherence>(),
            Ok(AxleCoherence::InPhase)
        );
        assert!(matches!(
            "partial".parse::<AxleCoherence>(),
            Err(SpectrumError::UnknownCoherence(_))
        ));
        assert_eq!(AxleCoherence::default(), AxleCoherence::Full);
    }

    #[test]
    fn variance_is_conserved_by_the_temporal_conversion() {
        let v = 130.0 / 3.6;
        let (f1, f2) = (0.5, 20.0);
        let (w1, w2) = (2.0 * PI * f1 / v, 2.0 * PI * f2 / v);
        for s in ["fra:6", "fra:2", "erri:low", "erri:high", "power:3e-7:2.5"] {
            let s = spec(s);
            let t = s.at_speed(v).unwrap();
            for dir in s.components().iter() {
                let temporal = integrate_log(|f| t.psd(dir, f), f1, f2, 20_000);
                let spatial = integrate_log(|w| s.spatial_psd(dir, w), w1, w2, 20_000);
                assert_rel(temporal, spatial, 1e-6);
            }
        }
        // The power law with N = 2 also has a closed form: Csp·(1/Ω1 − 1/Ω2).
        let t = spec("default").at_speed(v).unwrap();
        let temporal = integrate_log(|f| t.psd(Component::Vertical, f), f1, f2, 20_000);
        assert_rel(temporal, 8.475e-7 * (1.0 / w1 - 1.0 / w2), 1e-6);
    }

    #[test]
    fn parses_every_documented_spec() {
        for class in 1..=6u8 {
            assert_eq!(
                spec(&format!("fra:{class}")),
                TrackSpectrum::Fra(FraClass::new(class).unwrap())
            );
        }
        assert_eq!(spec("erri:low"), TrackSpectrum::Erri(ErriLevel::Low));
        assert_eq!(spec("erri:high"), TrackSpectrum::Erri(ErriLevel::High));
        assert_eq!(spec("default"), TrackSpectrum::default());
        assert_eq!(spec("power:8.475e-7:2"), TrackSpectrum::default());
        assert_eq!(spec("  FRA:3 "), spec("fra:3"));
        let p = spec("power:1.5e-6:2.5");
        assert_eq!(
            p,
            TrackSpectrum::PowerLaw {
                profile: PowerLaw::new(1.5e-6, 2.5).unwrap(),
                cross_level: None
            }
        );
    }

    #[test]
    fn display_round_trips() {
        let cases = [
            "fra:1",
            "fra:6",
            "erri:low",
            "erri:high",
            "default",
            "power:8.475e-7:2",
            "power:1.234567890123e-6:1.75",
            "power:0.1:3",
            "power:8.475e-7:2:1e-7:2.5",
        ];
        for text in cases {
            let s = spec(text);
            assert_eq!(spec(&s.to_string()), s, "{text} → {s}");
        }
        assert_eq!(spec("default").to_string(), "power:8.475e-7:2");
        assert_eq!(spec("fra:4").to_string(), "fra:4");
    }

    #[test]
    fn describe_flags_the_assumed_default() {
        let d = spec("default").describe();
        assert!(d.contains("assumed"), "{d}");
        assert!(spec("default").is_assumed_default());
        let explicit = spec("power:1e-6:2").describe();
        assert!(!explicit.contains("assumed"), "{explicit}");
        assert!(spec("fra:3").describe().contains("unconfirmed"));
        assert!(!spec("fra:6").describe().contains("alignment roughness"));
        assert!(spec("erri:low").describe().contains("ERRI"));
    }

    #[test]
    fn malformed_specs_are_errors() {
        let err = |s: &str| s.parse::<TrackSpectrum>().unwrap_err();
        assert_eq!(err(""), SpectrumError::Empty);
        assert_eq!(err("   "), SpectrumError::Empty);
        assert_eq!(err("fra:0"), SpectrumError::BadFraClass("0".into()));
        assert_eq!(err("fra:7"), SpectrumError::BadFraClass("7".into()));
        assert_eq!(err("fra:x"), SpectrumError::BadFraClass("x".into()));
        assert_eq!(err("fra"), SpectrumError::BadFraClass("".into()));
        assert_eq!(err("fra:1:2"), SpectrumError::BadFraClass("1:2".into()));
        assert_eq!(
            err("erri:medium"),
            SpectrumError::BadErriLevel("medium".into())
        );
        assert_eq!(err("erri"), SpectrumError::BadErriLevel("".into()));
        assert_eq!(
            err("chinese:1"),
            SpectrumError::UnknownKind("chinese".into())
        );
        assert_eq!(
            err("default:1"),
            SpectrumError::DefaultWithFields("default:1".into())
        );
        assert_eq!(err("power"), SpectrumError::BadPowerShape("power".into()));
        assert_eq!(
            err("power:1e-7"),
            SpectrumError::BadPowerShape("power:1e-7".into())
        );
        assert_eq!(
            err("power:1e-7:2:3"),
            SpectrumError::BadPowerShape("power:1e-7:2:3".into())
        );
        assert!(matches!(
            err("power:1e-7:2:-1:2"),
            SpectrumError::OutOfRange {
                field: "cross-level coefficient CSP_C",
                ..
            }
        ));
        assert_eq!(
            err("power:abc:2"),
            SpectrumError::NotANumber {
                field: "coefficient CSP",
                text: "abc".into()
            }
        );
        assert_eq!(
            err("power:1e-7:"),
            SpectrumError::NotANumber {
                field: "exponent N",
                text: "".into()
            }
        );
        assert!(matches!(
            err("power:-1e-7:2"),
            SpectrumError::OutOfRange {
                field: "coefficient CSP",
                ..
            }
        ));
        assert!(matches!(
            err("power:1e-7:0"),
            SpectrumError::OutOfRange {
                field: "exponent N",
                ..
            }
        ));
        assert!(matches!(
            err("power:NaN:2"),
            SpectrumError::OutOfRange {
                field: "coefficient CSP",
                ..
            }
        ));
        assert!(matches!(
            err("power:1e-7:inf"),
            SpectrumError::OutOfRange {
                field: "exponent N",
                ..
            }
        ));
        // Every error explains itself in words.
        assert!(err("fra:9").to_string().contains("1, 2, 3, 4, 5, 6"));
    }

    #[test]
    fn a_track_level_scales_every_psd_and_is_named() {
        let track = Track::new(spec("fra:4"), None, AxleCoherence::Full).unwrap();
        let rougher = track.with_level(2.5).unwrap();
        let (plain, scaled) = (
            track.at_speed(40.0).unwrap(),
            rougher.at_speed(40.0).unwrap(),
        );
        for component in track.components().iter() {
            let (a, b) = (plain.psd(component, 3.0), scaled.psd(component, 3.0));
            assert!(
                a > 0.0 && (b / a - 2.5).abs() < 1e-14,
                "{component:?}: {a} → {b}"
            );
        }
        assert!(rougher.describe().contains("at 2.500 times its PSD"));
        assert!(!track.describe().contains("times its PSD"));
        for level in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                track.with_level(level),
                Err(SpectrumError::BadLevel(_))
            ));
        }
    }

    #[test]
    fn bad_speed_is_an_error() {
        let s = TrackSpectrum::default();
        for v in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(s.at_speed(v), Err(SpectrumError::BadSpeed(_))));
        }
        assert_eq!(s.at_speed(30.0).unwrap().speed(), 30.0);
        assert_eq!(s.at_speed(30.0).unwrap().spectrum(), s);
    }

    #[test]
    fn speed_derivatives_equal_central_differences() {
        // ∂S_t/∂V in closed form against (S_t(V + h) − S_t(V − h))/2h of every component of
        // every kind of spectrum, h = 1e-5·V: a truncation error of order 1e-10 relative.
        let v = 36.0;
        let h = 1e-5 * v;
        for text in [
            "default",
            "power:2e-7:2.5:1e-7:3",
            "fra:2",
            "fra:6",
            "erri:low",
            "erri:high",
        ] {
            let spectrum = spec(text);
            let (at, up, down) = (
                spectrum.at_speed(v).unwrap(),
                spectrum.at_speed(v + h).unwrap(),
                spectrum.at_speed(v - h).unwrap(),
            );
            for c in Component::ALL {
                for f in [0.05, 0.5, 1.1, 4.0, 20.0, 90.0] {
                    let exact = at.speed_derivative(c, f);
                    let difference = (up.psd(c, f) - down.psd(c, f)) / (2.0 * h);
                    let scale = at.psd(c, f) / v;
                    assert!(
                        (exact - difference).abs() <= 1e-8 * scale.max(f64::MIN_POSITIVE),
                        "{text} {c} at {f} Hz: {exact} vs {difference}"
                    );
                    if !spectrum.defines(c) {
                        assert_eq!(exact, 0.0);
                    }
                }
            }
        }
        // A power law S ∝ Ω^−N gives S_t ∝ V^(N−1).
        let law = spec("power:1e-6:3").at_speed(v).unwrap();
        let f = 2.0;
        let elasticity =
            law.speed_derivative(Component::Vertical, f) * v / law.psd(Component::Vertical, f);
        assert_rel(elasticity, 2.0, 1e-14);
    }

    #[test]
    fn fra_class_numbers() {
        assert_eq!(FraClass::new(0), None);
        assert_eq!(FraClass::new(7), None);
        assert_eq!(FraClass::new(3).unwrap().number(), 3);
        assert_eq!(FraClass::new(6).unwrap().a_a(), 0.0339e-4);
    }
}
