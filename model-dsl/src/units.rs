//! Units of parameter values and their conversion to SI. A unit is a product of known unit
//! symbols with integer powers (`kg*m^2`, `MN/m`, `kN*s/m`, `km/h`, `N*m^2`); its value is the
//! product of the symbols' SI scales, and its SI spelling keeps the written shape with every
//! symbol replaced by its SI base (`MN/m` → `N/m`, `km/h` → `m/s`). Its [`Dimension`], the
//! powers of mass, length and time (radians count as a pure number), tells a stiffness from a
//! mass.

use crate::ast::Unit;
use crate::diagnostic::Diagnostic;

pub use model_abi::Dimension;

const fn dim(mass: i32, length: i32, time: i32) -> Dimension {
    Dimension::new(mass, length, time)
}

/// Known unit symbols: (symbol, SI scale, SI symbol, dimension).
const UNITS: &[(&str, f64, &str, Dimension)] = &[
    ("kg", 1.0, "kg", dim(1, 0, 0)),
    ("g", 1e-3, "kg", dim(1, 0, 0)),
    ("t", 1e3, "kg", dim(1, 0, 0)),
    ("m", 1.0, "m", dim(0, 1, 0)),
    ("mm", 1e-3, "m", dim(0, 1, 0)),
    ("cm", 1e-2, "m", dim(0, 1, 0)),
    ("km", 1e3, "m", dim(0, 1, 0)),
    ("s", 1.0, "s", dim(0, 0, 1)),
    ("ms", 1e-3, "s", dim(0, 0, 1)),
    ("min", 60.0, "s", dim(0, 0, 1)),
    ("h", 3600.0, "s", dim(0, 0, 1)),
    ("N", 1.0, "N", dim(1, 1, -2)),
    ("kN", 1e3, "N", dim(1, 1, -2)),
    ("MN", 1e6, "N", dim(1, 1, -2)),
    ("Pa", 1.0, "Pa", dim(1, -1, -2)),
    ("kPa", 1e3, "Pa", dim(1, -1, -2)),
    ("MPa", 1e6, "Pa", dim(1, -1, -2)),
    ("rad", 1.0, "rad", dim(0, 0, 0)),
    ("deg", std::f64::consts::PI / 180.0, "rad", dim(0, 0, 0)),
    ("Hz", 1.0, "Hz", dim(0, 0, -1)),
    ("1", 1.0, "1", dim(0, 0, 0)),
];

/// A unit converted: multiply a written value by `scale` to get SI; `si` is how SI is spelled.
#[derive(Clone, Debug, PartialEq)]
pub struct Conversion {
    pub scale: f64,
    pub si: String,
    pub dimension: Dimension,
}

/// Converts a written unit; unknown symbols are diagnostics, one per symbol.
pub fn convert(unit: &Unit) -> Result<Conversion, Vec<Diagnostic>> {
    let mut scale = 1.0;
    let mut dimension = Dimension::default();
    let mut numerator = Vec::new();
    let mut denominator = Vec::new();
    let mut errors = Vec::new();
    for f in &unit.factors {
        let Some(&(_, s, si, d)) = UNITS.iter().find(|u| u.0 == f.symbol) else {
            let known: Vec<&str> = UNITS.iter().map(|u| u.0).filter(|u| *u != "1").collect();
            errors.push(
                Diagnostic::new(f.span, format!("unknown unit `{}`", f.symbol))
                    .with_label("cannot be converted to SI")
                    .with_note(None, format!("known units: {}", known.join(", "))),
            );
            continue;
        };
        scale *= s.powi(f.power);
        dimension = dimension.times(d, f.power);
        let spelled = match f.power.abs() {
            1 => si.to_string(),
            p => format!("{si}^{p}"),
        };
        if si != "1" {
            if f.power > 0 {
                numerator.push(spelled);
            } else {
                denominator.push(spelled);
            }
        }
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    let mut si = if numerator.is_empty() && !denominator.is_empty() {
        "1".to_string()
    } else {
        numerator.join("*")
    };
    for d in denominator {
        si.push('/');
        si.push_str(&d);
    }
    Ok(Conversion {
        scale,
        si,
        dimension,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ast::UnitFactor;
    use crate::span::Span;

    fn unit(factors: &[(&str, i32)]) -> Unit {
        Unit {
            factors: factors
                .iter()
                .map(|(s, p)| UnitFactor {
                    symbol: s.to_string(),
                    power: *p,
                    span: Span::default(),
                })
                .collect(),
            span: Span::default(),
        }
    }

    fn check(factors: &[(&str, i32)], scale: f64, si: &str) {
        let c = convert(&unit(factors)).unwrap();
        assert!(
            (c.scale - scale).abs() <= 1e-12 * scale.abs(),
            "{factors:?}: {}",
            c.scale
        );
        assert_eq!(c.si, si);
    }

    #[test]
    fn the_units_of_the_coach_model_convert() {
        check(&[("kg", 1), ("m", 2)], 1.0, "kg*m^2");
        check(&[("MN", 1), ("m", -1)], 1e6, "N/m");
        check(&[("MN", 1), ("s", 1), ("m", -1)], 1e6, "N*s/m");
        check(&[("kN", 1), ("s", 1), ("m", -1)], 1e3, "N*s/m");
        check(&[("km", 1), ("h", -1)], 1.0 / 3.6, "m/s");
        check(&[("N", 1), ("m", 2)], 1.0, "N*m^2");
        check(&[("t", 1)], 1000.0, "kg");
        check(&[("mm", 1)], 1e-3, "m");
        check(&[("deg", 1)], std::f64::consts::PI / 180.0, "rad");
        check(&[("Hz", 1)], 1.0, "Hz");
        check(&[("m", 1), ("s", -2)], 1.0, "m/s^2");
        check(&[("1", 1), ("s", -1)], 1.0, "1/s");
    }

    #[test]
    fn dimensions_tell_a_stiffness_from_a_mass() {
        let of = |factors: &[(&str, i32)]| convert(&unit(factors)).unwrap().dimension;
        assert_eq!(of(&[("MN", 1), ("m", -1)]), of(&[("kg", 1), ("s", -2)]));
        assert_eq!(
            of(&[("kN", 1), ("s", 1), ("m", -1)]).describe(),
            "damping coefficient (kg·s^-1)"
        );
        assert_eq!(of(&[("km", 1), ("h", -1)]).describe(), "speed (m·s^-1)");
        assert_eq!(of(&[("m", 1)]).describe(), "length (m)");
        assert_eq!(of(&[("deg", 1)]).describe(), "pure number (1)");
        assert_eq!(of(&[("kg", 2)]).describe(), "quantity in kg^2");
    }

    #[test]
    fn unknown_units_are_errors() {
        let e = convert(&unit(&[("furlong", 1), ("s", -1)])).unwrap_err();
        assert_eq!(e.len(), 1);
        assert_eq!(e[0].message, "unknown unit `furlong`");
    }
}
