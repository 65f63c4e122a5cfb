//! The energy DSL of railride: a model written as kinetic, gravitational and spring energy,
//! Rayleigh dissipation and generalised forces. This crate lexes, parses and resolves a model
//! file into a [`Model`] (names bound, loops and helpers expanded, units in SI), checks that
//! every term is defined at rest ([`rest`]), and reports every problem of a file at once as
//! [`Diagnostics`] with file:line:col. It knows no computer
//! algebra; [`numeric`] linearises a model with dual numbers as an independent check, and
//! [`beam`] holds the free–free beam shapes that `free_beam` and `shape free_beam(n)` name.
//!
//! The language is described in `docs/dsl.md`.

pub mod ast;
pub mod beam;
pub mod diagnostic;
pub mod eval;
pub mod integer;
pub mod lexer;
pub mod model;
pub mod numeric;
pub mod parser;
pub mod resolve;
pub mod rest;
pub mod span;
pub mod units;

pub use ast::EnergyKind;
pub use diagnostic::{Diagnostic, Diagnostics};
pub use model::*;
pub use model_abi::vocabulary::{
    self, Axis, Component, Direction, Interval, MatrixKind, Motion, TrackInput,
};
pub use span::Span;

/// Parses and resolves one model file; `file` is the name used in diagnostics.
pub fn parse_model(file: &str, source: &str) -> Result<Model, Diagnostics> {
    let mut diagnostics = Vec::new();
    let tokens = lexer::lex(source, &mut diagnostics);
    let ast = parser::parse(&tokens, &mut diagnostics);
    // Resolution runs even after syntax errors, so unknown names etc. are reported together.
    let model = resolve::resolve(&ast, &mut diagnostics);
    if diagnostics.is_empty() {
        diagnostics = rest::check(&model);
    }
    if diagnostics.is_empty() {
        Ok(model)
    } else {
        diagnostics.sort_by_key(|d| (d.span.start, d.span.end));
        diagnostics.dedup();
        Err(Diagnostics {
            file: file.to_string(),
            source: source.to_string(),
            items: diagnostics,
        })
    }
}

/// A value in SI and the dimension of the unit it was written with; `None` for a bare number.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quantity {
    pub value: f64,
    pub dimension: Option<units::Dimension>,
}

/// Converts a value with an optional unit, such as `25 kN/m` or `160 km/h`, to SI.
pub fn parse_quantity(text: &str) -> Result<Quantity, String> {
    let mut diagnostics = Vec::new();
    let tokens = lexer::lex(text, &mut diagnostics);
    let parsed = parser::parse_quantity(&tokens, &mut diagnostics);
    let first_error = |d: &[Diagnostic]| d.first().map(|d| d.message.clone()).unwrap_or_default();
    if !diagnostics.is_empty() {
        return Err(first_error(&diagnostics));
    }
    let Some((value, unit)) = parsed else {
        return Err("expected a number with an optional unit".to_string());
    };
    match unit {
        None => Ok(Quantity {
            value,
            dimension: None,
        }),
        Some(u) => {
            let c = units::convert(&u).map_err(|d| first_error(&d))?;
            Ok(Quantity {
                value: value * c.scale,
                dimension: Some(c.dimension),
            })
        }
    }
}

/// The dimension of a unit written as in a model file (`N*s/m`, `kg*m^2`; empty for a pure
/// number).
pub fn unit_dimension(unit: &str) -> Result<units::Dimension, String> {
    if unit.trim().is_empty() {
        return Ok(units::Dimension::default());
    }
    let quantity = parse_quantity(&format!("1 {unit}"))?;
    Ok(quantity.dimension.unwrap_or_default())
}

#[cfg(test)]
mod tests {
    #[test]
    fn quantities_convert_to_si() {
        let value = |text: &str| super::parse_quantity(text).map(|q| q.value);
        assert_eq!(value("25 kN/m"), Ok(25e3));
        assert!((value("144km/h").unwrap() - 40.0).abs() < 1e-12);
        assert_eq!(super::parse_quantity("-0.5").unwrap().dimension, None);
        assert_eq!(
            super::parse_quantity("25 kN/m").unwrap().dimension,
            super::unit_dimension("kg/s^2").ok()
        );
        assert_eq!(
            super::parse_quantity("2 furlong"),
            Err("unknown unit `furlong`".to_string())
        );
        assert!(super::parse_quantity("abc").is_err());
        assert!(super::parse_quantity("1 m m").is_err());
    }
}
