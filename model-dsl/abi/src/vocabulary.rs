//! The words that the model language, the generator, the runtime and the command line share:
//! the direction of an input or output, the track components and what an input is of them, the
//! motion a coordinate describes, the kinds of matrix that Lagrange's equation yields, and the
//! admissible interval of a parameter. Each enumeration is declared once with its words, so that
//! the word a model file or a command line writes, the list of all values and the name generated
//! code writes for a value cannot disagree.

use std::fmt;

/// Declares an enumeration of words: the enum, `ALL` (every value in declaration order),
/// `word` (the word files, tables and JSON use), `from_word`, `variant` (the variant's name, as
/// generated code writes it) and `Display` (the word).
macro_rules! words {
    (
        $(#[$meta:meta])*
        pub enum $name:ident {
            $($(#[$variant_meta:meta])* $variant:ident => $word:literal,)*
        }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum $name {
            $($(#[$variant_meta])* $variant,)*
        }

        impl $name {
            /// Every value, in the order of the declaration.
            pub const ALL: [$name; [$(stringify!($variant)),*].len()] = [$($name::$variant),*];

            /// The word used in model files, on the command line, in tables and in JSON.
            pub fn word(self) -> &'static str {
                match self {
                    $($name::$variant => $word,)*
                }
            }

            /// The value a word names.
            pub fn from_word(word: &str) -> Option<$name> {
                $name::ALL.into_iter().find(|v| v.word() == word)
            }

            /// The name of the variant in Rust (`Vertical`), as generated code writes it.
            pub fn variant(self) -> &'static str {
                match self {
                    $($name::$variant => stringify!($variant),)*
                }
            }

            /// The position of the value in [`Self::ALL`].
            pub fn index(self) -> usize {
                self as usize
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.word())
            }
        }
    };
}

words! {
    /// Which way a track input acts or an output is judged: it chooses the track spectrum of an
    /// input and the comfort curves and weightings of an output.
    pub enum Direction {
        /// Along z, up.
        Vertical => "vertical",
        /// Along y, to the left.
        Lateral => "lateral",
    }
}

words! {
    /// One of the four components of track geometry, defined from the two rails' displacements:
    /// the vertical profile z_v = (z_L + z_R)/2, the cross-level z_c = z_L − z_R (a height
    /// difference), the alignment y_a = (y_L + y_R)/2 and the gauge variation y_g = y_L − y_R (L
    /// the left rail, at +y). Each has its own spectrum, and they are taken as uncorrelated with
    /// each other. `ALL` is the order realisations draw their phases: the vertical profile and
    /// the alignment first, the two components of earlier releases, so that a seed keeps naming
    /// the same profiles.
    pub enum Component {
        Vertical => "vertical",
        Alignment => "alignment",
        CrossLevel => "cross-level",
        Gauge => "gauge",
    }
}

impl Component {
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
            other => other.word(),
        }
    }
}

words! {
    /// What a prescribed track input of a model is: the displacement of one rail, or one track
    /// component (the vertical profile and the alignment are what both rails share). The word
    /// is the kind and rail of a model file's `input` line.
    pub enum TrackInput {
        /// The vertical profile z_v, the same under both rails.
        Vertical => "vertical",
        /// The height of the left rail, z_L = z_v + z_c/2.
        VerticalLeft => "vertical left",
        /// The height of the right rail, z_R = z_v − z_c/2.
        VerticalRight => "vertical right",
        /// The cross-level z_c = z_L − z_R, m.
        CrossLevel => "cross_level",
        /// The alignment y_a, the same under both rails.
        Lateral => "lateral",
        /// The lateral position of the left rail, y_L = y_a + y_g/2.
        LateralLeft => "lateral left",
        /// The lateral position of the right rail, y_R = y_a − y_g/2.
        LateralRight => "lateral right",
        /// The gauge variation y_g = y_L − y_R, m.
        Gauge => "gauge",
    }
}

impl TrackInput {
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

    /// The weight w_c of `component` in this input; `None` when it takes none of it.
    pub fn weight(self, component: Component) -> Option<f64> {
        self.components()
            .iter()
            .find(|(c, _)| *c == component)
            .map(|&(_, w)| w)
    }

    /// The direction in which the input displaces the wheels.
    pub fn direction(self) -> Direction {
        self.components()[0].0.direction()
    }

    /// The input a model file's kind word and optional rail word (`left`, `right`) name.
    pub fn from_words(kind: &str, rail: Option<&str>) -> Option<TrackInput> {
        match rail {
            Some(rail) => TrackInput::from_word(&format!("{kind} {rail}")),
            None => TrackInput::from_word(kind),
        }
    }
}

words! {
    /// The kind of motion a generalised coordinate describes, used to name modes.
    pub enum Motion {
        /// Translation along x.
        Longitudinal => "longitudinal",
        /// Translation along y.
        Lateral => "lateral",
        /// Translation along z ("bounce" in mode names).
        Vertical => "vertical",
        /// Rotation about x.
        Roll => "roll",
        /// Rotation about y.
        Pitch => "pitch",
        /// Rotation about z.
        Yaw => "yaw",
        /// The amplitude of an elastic bending mode of a flexible body (its modal coordinate).
        Bending => "bending",
        /// Anything else (a generic coordinate of a validation model).
        Other => "other",
    }
}

impl Motion {
    /// The word a ride engineer uses for this motion in a mode name ("bounce", "yaw", ...).
    pub fn mode_word(self) -> &'static str {
        match self {
            Motion::Vertical => "bounce",
            Motion::Other => "motion",
            other => other.word(),
        }
    }
}

words! {
    /// The matrices of the linear model `M q̈ + C q̇ + K q = Ku u + Cu u̇ − F0`, `y = Co q`; the
    /// word is the name used in listings, JSON keys and CSV headings.
    pub enum MatrixKind {
        /// Mass matrix M, coordinates × coordinates.
        M => "M",
        /// Damping matrix C, coordinates × coordinates.
        C => "C",
        /// Stiffness matrix K, coordinates × coordinates.
        K => "K",
        /// Input stiffness matrix Ku, coordinates × inputs.
        Ku => "Ku",
        /// Input damping matrix Cu, coordinates × inputs.
        Cu => "Cu",
        /// Generalised forces at rest F0 (gravity), one column.
        StaticLoad => "static_load",
        /// Output matrix Co, outputs × coordinates.
        Co => "Co",
    }
}

impl MatrixKind {
    /// The name used in listings, JSON keys and CSV headings: `M`, `C`, `K`, `Ku`, `Cu`,
    /// `static_load`, `Co`.
    pub fn symbol(self) -> &'static str {
        self.word()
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
            let (kind, rail) = match t.word().split_once(' ') {
                Some((kind, rail)) => (kind, Some(rail)),
                None => (t.word(), None),
            };
            assert_eq!(TrackInput::from_words(kind, rail), Some(t));
        }
        assert_eq!(TrackInput::from_words("gauge", Some("left")), None);
        assert_eq!(MatrixKind::StaticLoad.variant(), "StaticLoad");
        assert_eq!(MatrixKind::StaticLoad.symbol(), "static_load");
        assert_eq!(TrackInput::VerticalLeft.variant(), "VerticalLeft");
        assert_eq!(Component::ALL.len(), 4);
    }

    #[test]
    fn a_rail_is_its_mean_and_half_its_difference() {
        // z_L + z_R = 2·z_v and z_L − z_R = z_c, from the weights.
        let weight = |t: TrackInput, c: Component| t.weight(c).unwrap_or(0.0);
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
