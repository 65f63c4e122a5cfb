//! The words that the model language, the generator and the runtime share: the direction of an
//! input or output, the track components and what an input is of them, the motion a coordinate
//! describes, the kinds of matrix that Lagrange's equation yields, and the admissible interval of
//! a parameter. They are defined here once; the
//! runtime re-exports them and generated code names them through the runtime.

use std::fmt;

/// Which way a track input acts or an output is judged: it chooses the track spectrum of an input
/// and the comfort curves and weightings of an output.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Direction {
    /// Along z, up.
    Vertical,
    /// Along y, to the left.
    Lateral,
}

impl Direction {
    /// Every direction, in the order analyses visit them.
    pub const ALL: [Direction; 2] = [Direction::Vertical, Direction::Lateral];

    /// The lower-case word used in model files, tables and JSON.
    pub fn word(self) -> &'static str {
        match self {
            Direction::Vertical => "vertical",
            Direction::Lateral => "lateral",
        }
    }

    /// The direction a model file's word names.
    pub fn from_word(word: &str) -> Option<Direction> {
        Direction::ALL.into_iter().find(|d| d.word() == word)
    }

    /// The position of this direction in [`Direction::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }
}

impl fmt::Display for Direction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.word())
    }
}

/// One of the four components of track geometry, defined from the two rails' displacements: the
/// vertical profile z_v = (z_L + z_R)/2, the cross-level z_c = z_L − z_R (a height difference),
/// the alignment y_a = (y_L + y_R)/2 and the gauge variation y_g = y_L − y_R (L the left rail, at
/// +y). Each has its own spectrum, and they are taken as uncorrelated with each other.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Component {
    Vertical,
    Alignment,
    CrossLevel,
    Gauge,
}

impl Component {
    /// Every component, in the order realisations draw their phases: the vertical profile and
    /// the alignment first, the two components of earlier releases, so that a seed keeps naming
    /// the same profiles.
    pub const ALL: [Component; 4] = [
        Component::Vertical,
        Component::Alignment,
        Component::CrossLevel,
        Component::Gauge,
    ];

    /// The word used on the command line, in tables and in JSON.
    pub fn word(self) -> &'static str {
        match self {
            Component::Vertical => "vertical",
            Component::Alignment => "alignment",
            Component::CrossLevel => "cross-level",
            Component::Gauge => "gauge",
        }
    }

    /// The component a command line's word names.
    pub fn from_word(word: &str) -> Option<Component> {
        Component::ALL.into_iter().find(|c| c.word() == word)
    }

    /// The direction in which the component displaces the rails.
    pub fn direction(self) -> Direction {
        match self {
            Component::Vertical | Component::CrossLevel => Direction::Vertical,
            Component::Alignment | Component::Gauge => Direction::Lateral,
        }
    }

    /// A phrase for printed lines: "vertical profile", "cross-level", ...
    pub fn phrase(self) -> &'static str {
        match self {
            Component::Vertical => "vertical profile",
            Component::Alignment => "alignment",
            Component::CrossLevel => "cross-level",
            Component::Gauge => "gauge",
        }
    }
}

impl fmt::Display for Component {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.word())
    }
}

/// What a prescribed track input of a model is: the displacement of one rail, or one track
/// component (the vertical profile and the alignment are what both rails share).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TrackInput {
    /// The vertical profile z_v, the same under both rails.
    Vertical,
    /// The height of the left rail, z_L = z_v + z_c/2.
    VerticalLeft,
    /// The height of the right rail, z_R = z_v − z_c/2.
    VerticalRight,
    /// The cross-level z_c = z_L − z_R, m.
    CrossLevel,
    /// The alignment y_a, the same under both rails.
    Lateral,
    /// The lateral position of the left rail, y_L = y_a + y_g/2.
    LateralLeft,
    /// The lateral position of the right rail, y_R = y_a − y_g/2.
    LateralRight,
    /// The gauge variation y_g = y_L − y_R, m.
    Gauge,
}

impl TrackInput {
    /// Every kind of input.
    pub const ALL: [TrackInput; 8] = [
        TrackInput::Vertical,
        TrackInput::VerticalLeft,
        TrackInput::VerticalRight,
        TrackInput::CrossLevel,
        TrackInput::Lateral,
        TrackInput::LateralLeft,
        TrackInput::LateralRight,
        TrackInput::Gauge,
    ];

    /// The input as a sum of track components: u = Σ w_c·z_c, as (component, w_c).
    pub fn components(self) -> &'static [(Component, f64)] {
        use Component::{Alignment, CrossLevel, Gauge, Vertical};
        match self {
            TrackInput::Vertical => &[(Vertical, 1.0)],
            TrackInput::VerticalLeft => &[(Vertical, 1.0), (CrossLevel, 0.5)],
            TrackInput::VerticalRight => &[(Vertical, 1.0), (CrossLevel, -0.5)],
            TrackInput::CrossLevel => &[(CrossLevel, 1.0)],
            TrackInput::Lateral => &[(Alignment, 1.0)],
            TrackInput::LateralLeft => &[(Alignment, 1.0), (Gauge, 0.5)],
            TrackInput::LateralRight => &[(Alignment, 1.0), (Gauge, -0.5)],
            TrackInput::Gauge => &[(Gauge, 1.0)],
        }
    }

    /// The direction in which the input displaces the wheels.
    pub fn direction(self) -> Direction {
        self.components()[0].0.direction()
    }

    /// The words of a model file's `input` line: `vertical`, `vertical left`, `cross_level`, ...
    pub fn words(self) -> &'static str {
        match self {
            TrackInput::Vertical => "vertical",
            TrackInput::VerticalLeft => "vertical left",
            TrackInput::VerticalRight => "vertical right",
            TrackInput::CrossLevel => "cross_level",
            TrackInput::Lateral => "lateral",
            TrackInput::LateralLeft => "lateral left",
            TrackInput::LateralRight => "lateral right",
            TrackInput::Gauge => "gauge",
        }
    }

    /// The input a model file's kind word and optional rail word (`left`, `right`) name.
    pub fn from_words(kind: &str, rail: Option<&str>) -> Option<TrackInput> {
        let words = match rail {
            Some(rail) => format!("{kind} {rail}"),
            None => kind.to_string(),
        };
        TrackInput::ALL.into_iter().find(|t| t.words() == words)
    }
}

impl fmt::Display for TrackInput {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.words())
    }
}

/// The kind of motion a generalised coordinate describes, used to name modes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Motion {
    /// Translation along x.
    Longitudinal,
    /// Translation along y.
    Lateral,
    /// Translation along z ("bounce" in mode names).
    Vertical,
    /// Rotation about x.
    Roll,
    /// Rotation about y.
    Pitch,
    /// Rotation about z.
    Yaw,
    /// Anything else (a generic coordinate of a validation model).
    Other,
}

impl Motion {
    /// Every motion.
    pub const ALL: [Motion; 7] = [
        Motion::Longitudinal,
        Motion::Lateral,
        Motion::Vertical,
        Motion::Roll,
        Motion::Pitch,
        Motion::Yaw,
        Motion::Other,
    ];

    /// The word of a model file's `coord` line.
    pub fn word(self) -> &'static str {
        match self {
            Motion::Longitudinal => "longitudinal",
            Motion::Lateral => "lateral",
            Motion::Vertical => "vertical",
            Motion::Roll => "roll",
            Motion::Pitch => "pitch",
            Motion::Yaw => "yaw",
            Motion::Other => "other",
        }
    }

    /// The motion a model file's word names.
    pub fn from_word(word: &str) -> Option<Motion> {
        Motion::ALL.into_iter().find(|m| m.word() == word)
    }

    /// The word a ride engineer uses for this motion in a mode name ("bounce", "yaw", ...).
    pub fn mode_word(self) -> &'static str {
        match self {
            Motion::Vertical => "bounce",
            Motion::Other => "motion",
            other => other.word(),
        }
    }
}

/// The matrices of the linear model `M q̈ + C q̇ + K q = Ku u + Cu u̇ − F0`, `y = Co q`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MatrixKind {
    /// Mass matrix M, coordinates × coordinates.
    M,
    /// Damping matrix C, coordinates × coordinates.
    C,
    /// Stiffness matrix K, coordinates × coordinates.
    K,
    /// Input stiffness matrix Ku, coordinates × inputs.
    Ku,
    /// Input damping matrix Cu, coordinates × inputs.
    Cu,
    /// Generalised forces at rest F0 (gravity), one column.
    StaticLoad,
    /// Output matrix Co, outputs × coordinates.
    Co,
}

impl MatrixKind {
    /// Every kind, in the order they are listed and exported.
    pub const ALL: [MatrixKind; 7] = [
        MatrixKind::M,
        MatrixKind::C,
        MatrixKind::K,
        MatrixKind::Ku,
        MatrixKind::Cu,
        MatrixKind::StaticLoad,
        MatrixKind::Co,
    ];

    /// The name used in listings, JSON keys and CSV headings: `M`, `C`, `K`, `Ku`, `Cu`,
    /// `static_load`, `Co`.
    pub fn symbol(self) -> &'static str {
        match self {
            MatrixKind::M => "M",
            MatrixKind::C => "C",
            MatrixKind::K => "K",
            MatrixKind::Ku => "Ku",
            MatrixKind::Cu => "Cu",
            MatrixKind::StaticLoad => "static_load",
            MatrixKind::Co => "Co",
        }
    }

    /// What the rows and the columns of this kind stand for.
    pub fn axes(self) -> (Axis, Axis) {
        match self {
            MatrixKind::M | MatrixKind::C | MatrixKind::K => (Axis::Coordinates, Axis::Coordinates),
            MatrixKind::Ku | MatrixKind::Cu => (Axis::Coordinates, Axis::Inputs),
            MatrixKind::StaticLoad => (Axis::Coordinates, Axis::One),
            MatrixKind::Co => (Axis::Outputs, Axis::Coordinates),
        }
    }
}

/// What the rows or the columns of a matrix are.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    Coordinates,
    Inputs,
    Outputs,
    /// A single column (a vector).
    One,
}

/// The values a parameter may take: an interval of the real line in SI units, each end open or
/// closed, either end possibly infinite (then open). A mass is `(0, ∞)`, a stiffness `[0, ∞)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    pub lower: f64,
    pub lower_closed: bool,
    pub upper: f64,
    pub upper_closed: bool,
}

impl Interval {
    /// Every finite number.
    pub const ANY: Interval = Interval::new(f64::NEG_INFINITY, false, f64::INFINITY, false);
    /// (0, ∞): a mass, an inertia, a length that must not vanish.
    pub const POSITIVE: Interval = Interval::new(0.0, false, f64::INFINITY, false);
    /// [0, ∞): a stiffness, a damping, a conicity.
    pub const NON_NEGATIVE: Interval = Interval::new(0.0, true, f64::INFINITY, false);

    pub const fn new(lower: f64, lower_closed: bool, upper: f64, upper_closed: bool) -> Interval {
        Interval {
            lower,
            lower_closed,
            upper,
            upper_closed,
        }
    }

    /// Whether `value` is a finite number inside the interval.
    pub fn contains(&self, value: f64) -> bool {
        let above = value > self.lower || (self.lower_closed && value == self.lower);
        let below = value < self.upper || (self.upper_closed && value == self.upper);
        value.is_finite() && above && below
    }

    /// The interval as a condition on a value with `unit` (SI, possibly empty): `> 0 kg`,
    /// `≥ 0 N/m`, `in [0, 1]`, or `finite`.
    pub fn describe(&self, unit: &str) -> String {
        let unit = if unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        let low = if self.lower_closed { "≥" } else { ">" };
        let high = if self.upper_closed { "≤" } else { "<" };
        match (self.lower.is_finite(), self.upper.is_finite()) {
            (false, false) => "finite".to_string(),
            (true, false) => format!("{low} {}{unit}", self.lower),
            (false, true) => format!("{high} {}{unit}", self.upper),
            (true, true) => format!("in {self}{unit}"),
        }
    }
}

impl fmt::Display for Interval {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let bound = |v: f64| {
            if v == f64::INFINITY {
                "∞".to_string()
            } else if v == f64::NEG_INFINITY {
                "−∞".to_string()
            } else {
                v.to_string()
            }
        };
        write!(
            f,
            "{}{}, {}{}",
            if self.lower_closed { '[' } else { '(' },
            bound(self.lower),
            bound(self.upper),
            if self.upper_closed { ']' } else { ')' }
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_round_trip() {
        for d in Direction::ALL {
            assert_eq!(Direction::from_word(d.word()), Some(d));
            assert_eq!(Direction::ALL[d.index()], d);
        }
        for m in Motion::ALL {
            assert_eq!(Motion::from_word(m.word()), Some(m));
        }
        assert_eq!(Motion::Vertical.mode_word(), "bounce");
        assert_eq!(Motion::Yaw.mode_word(), "yaw");
        assert_eq!(Direction::from_word("sideways"), None);
        for c in Component::ALL {
            assert_eq!(Component::from_word(c.word()), Some(c));
        }
        for t in TrackInput::ALL {
            let (kind, rail) = match t.words().split_once(' ') {
                Some((kind, rail)) => (kind, Some(rail)),
                None => (t.words(), None),
            };
            assert_eq!(TrackInput::from_words(kind, rail), Some(t));
        }
        assert_eq!(TrackInput::from_words("gauge", Some("left")), None);
    }

    #[test]
    fn a_rail_is_its_mean_and_half_its_difference() {
        // z_L + z_R = 2·z_v and z_L − z_R = z_c, from the weights.
        let weight = |t: TrackInput, c: Component| {
            t.components()
                .iter()
                .find(|(k, _)| *k == c)
                .map_or(0.0, |(_, w)| *w)
        };
        for (left, right, mean, difference) in [
            (
                TrackInput::VerticalLeft,
                TrackInput::VerticalRight,
                Component::Vertical,
                Component::CrossLevel,
            ),
            (
                TrackInput::LateralLeft,
                TrackInput::LateralRight,
                Component::Alignment,
                Component::Gauge,
            ),
        ] {
            assert_eq!(weight(left, mean) + weight(right, mean), 2.0);
            assert_eq!(weight(left, difference) - weight(right, difference), 1.0);
            assert_eq!(left.direction(), mean.direction());
        }
    }

    #[test]
    fn intervals_check_and_describe_their_ends() {
        let positive = Interval::new(0.0, false, f64::INFINITY, false);
        assert!(!positive.contains(0.0) && positive.contains(1e-300) && !positive.contains(-1.0));
        assert!(!positive.contains(f64::INFINITY) && !positive.contains(f64::NAN));
        assert_eq!(positive.describe("kg"), "> 0 kg");
        let unit = Interval::new(0.0, true, 1.0, true);
        assert!(unit.contains(0.0) && unit.contains(1.0) && !unit.contains(1.5));
        assert_eq!(unit.describe(""), "in [0, 1]");
        assert_eq!(
            Interval::new(0.0, true, f64::INFINITY, false).describe("N/m"),
            "≥ 0 N/m"
        );
        assert_eq!(Interval::ANY.describe("m"), "finite");
        assert!(Interval::ANY.contains(-1e300) && !Interval::ANY.contains(f64::NAN));
        assert_eq!(positive.to_string(), "(0, ∞)");
    }
}
