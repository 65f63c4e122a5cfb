//! The declarations of names: the model line, parameters, `let`s, constants, helpers, bodies,
//! coordinates, inputs and outputs. Each resolves the parts of its item first and declares the
//! name only when they resolve, so a failed item leaves no half-made entry; a parameter or a
//! `let` that fails is remembered as refused instead, so that its uses add no second error.

use super::{Context, DefInfo, FREE_BEAM, Global, Resolver};
use crate::ast;
use crate::diagnostic::Diagnostic;
use crate::integer::IntExpr;
use crate::model::*;
use crate::span::Span;
use crate::units;
use crate::vocabulary::{Direction, Interval, Motion, TrackInput};

impl Resolver {
    /// `model NAME "description"`: the model's name, declared once per file.
    pub(super) fn model_line(&mut self, name: &ast::Name, description: &ast::Text) {
        if self.has_model_line {
            self.error(name.span, "a second `model` line", "a file holds one model");
            return;
        }
        self.has_model_line = true;
        if let Some(n) = self.name(name) {
            self.model.name = n.clone();
            self.model.span = name.span;
            self.model.description = self.text(description);
            self.declare(n, Global::Model, name.span);
        }
    }

    /// `param`: a parameter's value converted to SI and checked against its range.
    pub(super) fn param(&mut self, param: &ast::Param) {
        let ast::Param {
            name,
            value,
            written,
            written_unit,
            value_span,
            ..
        } = param;
        let Some(n) = self.name(name) else { return };
        if value.is_nan() {
            // The parser refused the value, with its error.
            self.refused.insert(n);
            return;
        }
        let conversion = match &param.unit {
            None => Ok(units::Conversion {
                scale: 1.0,
                si: String::new(),
                dimension: units::Dimension::default(),
            }),
            Some(u) => units::convert(u),
        };
        let conversion = match conversion {
            Ok(c) => c,
            Err(mut errors) => {
                self.diagnostics.append(&mut errors);
                self.refused.insert(n);
                return;
            }
        };
        let si = value * conversion.scale;
        if !si.is_finite() {
            self.error(
                *value_span,
                "the value is not a finite number in SI units",
                "",
            );
            self.refused.insert(n);
            return;
        }
        let interval = match &param.range {
            None => Interval::ANY,
            Some(r) => Interval::new(
                r.lower.value * conversion.scale,
                r.lower.closed,
                r.upper.value * conversion.scale,
                r.upper.closed,
            ),
        };
        let unit = if conversion.si == "1" {
            String::new()
        } else {
            conversion.si
        };
        if let Some(r) = &param.range
            && !interval.contains(si)
        {
            self.diagnostics.push(
                Diagnostic::new(
                    *value_span,
                    format!("the value of `{n}` is outside its range"),
                )
                .with_label(format!("`{n}` must be {}", interval.describe(&unit)))
                .with_note(Some(r.span), "the range is given here"),
            );
        }
        let index = self.model.params.len();
        if self.declare(n.clone(), Global::Param(index), name.span) {
            let description = self.text(&param.description);
            let source = param.source.as_ref().map(|s| self.text(s));
            self.model.params.push(Param {
                name: n,
                value: si,
                unit,
                dimension: conversion.dimension,
                written: written.clone(),
                written_unit: written_unit.clone(),
                range: interval,
                description,
                source,
                span: name.span,
            });
        }
    }

    /// `let NAME = EXPR`: a derived quantity, or a refused one when its expression has an error.
    pub(super) fn let_(&mut self, name: &ast::Name, value: &ast::Expr) {
        let Some(n) = self.name(name) else { return };
        let ctx = Context::plain();
        let e = self
            .expr(value, ctx)
            .and_then(|e| self.bounded(e, value.span, false));
        self.declare(n, e.map_or(Global::Refused, Global::Let), name.span);
    }

    /// `const NAME = INTEGER-EXPRESSION`.
    pub(super) fn const_(&mut self, name: &ast::Name, value: &IntExpr, span: Span) {
        let Some(n) = self.name(name) else { return };
        if let Some(i) = self.integer(value, span) {
            self.declare(n, Global::Const(i), name.span);
        }
    }

    /// `def NAME(a, b) = EXPR`: the body is kept unresolved with the loop variables visible here,
    /// since its names are looked up at each call.
    pub(super) fn def(&mut self, name: &ast::Name, params: &[ast::Word], body: &ast::Expr) {
        let Some(n) = self.name(name) else { return };
        let index = self.defs.len();
        if self.declare(n, Global::Def(index), name.span) {
            self.defs.push(DefInfo {
                params: params.iter().map(|p| p.text.clone()).collect(),
                body: body.clone(),
                scope: self.scope.clone(),
            });
        }
    }

    /// `body NAME "description" [at (x, y, z)] [size (length, width, height)]`: the place and
    /// size are lengths of parameters, for the drawings.
    pub(super) fn body(
        &mut self,
        name: &ast::Name,
        description: &ast::Text,
        at: Option<&[ast::Expr; 3]>,
        size: Option<&[ast::Expr; 3]>,
    ) {
        let Some(n) = self.name(name) else { return };
        // Lengths of parameters only, as an input's position.
        let ctx = Context {
            params_only: true,
            ..Context::plain()
        };
        let mut three = |values: Option<&[ast::Expr; 3]>| -> Option<Option<[Expr; 3]>> {
            let Some(values) = values else {
                return Some(None);
            };
            let [a, b, c] = values.clone().map(|v| {
                self.expr(&v, ctx)
                    .and_then(|e| self.bounded(e, v.span, false))
            });
            Some(Some([a?, b?, c?]))
        };
        let (Some(at), Some(size)) = (three(at), three(size)) else {
            return;
        };
        let index = self.model.bodies.len();
        if self.declare(n.clone(), Global::Body(index), name.span) {
            let description = self.text(description);
            self.model.bodies.push(Body {
                name: n,
                description,
                at,
                size,
                span: name.span,
            });
        }
    }

    /// A drawing places every body or none: a position for some bodies only, or a size
    /// without a position, is an error at the first body that breaks the rule.
    pub(super) fn check_placed_bodies(&mut self) {
        let placed = self.model.bodies.iter().filter(|b| b.at.is_some()).count();
        if let Some(b) = self
            .model
            .bodies
            .iter()
            .find(|b| b.at.is_none() && b.size.is_some())
        {
            let span = b.span;
            self.error(
                span,
                "a body with a `size` needs its position",
                "write `at (x, y, z)` before `size (...)`",
            );
        } else if placed > 0 && placed < self.model.bodies.len() {
            let missing = self
                .model
                .bodies
                .iter()
                .find(|b| b.at.is_none())
                .map(|b| (b.span, b.name.clone()));
            if let Some((span, name)) = missing {
                self.error(
                    span,
                    format!("body `{name}` has no position, while others have"),
                    "give every body `at (x, y, z)`, or none (the drawings then lay them out side by side)",
                );
            }
        }
    }

    /// `coord NAME MOTION of BODY [shape free_beam(N)] "description"`.
    pub(super) fn coord(
        &mut self,
        name: &ast::Name,
        motion: &ast::Word,
        body: &ast::Name,
        shape: Option<&ast::Shape>,
        description: &ast::Text,
    ) {
        let Some(n) = self.name(name) else { return };
        let Some(m) = Motion::from_word(&motion.text) else {
            let words: Vec<&str> = Motion::ALL.iter().map(|m| m.word()).collect();
            self.error(
                motion.span,
                format!("unknown motion `{}`", motion.text),
                format!("expected one of {}", words.join(", ")),
            );
            return;
        };
        let Some(b) = self.name(body) else { return };
        let body_index = match self.globals.get(&b) {
            Some((Global::Body(i), _)) => *i,
            Some((other, _)) => {
                let what = other.what();
                self.error(
                    body.span,
                    format!("`{b}` is {what}, not a body"),
                    "declare it with `body`",
                );
                return;
            }
            None => {
                self.unknown(&b, body.span);
                return;
            }
        };
        // A shape that fails leaves the coordinate declared without one: the shape is for the
        // drawings only, and its uses in the equations would otherwise all be reported again.
        let shape = shape.and_then(|s| self.shape(s, &n, m));
        let index = self.model.coords.len();
        if self.declare(n.clone(), Global::Coord(index), name.span) {
            let description = self.text(description);
            self.model.coords.push(Coord {
                name: n,
                motion: m,
                body: body_index,
                shape,
                description,
                span: name.span,
            });
        }
    }

    /// The mode number of `shape free_beam(n)` on the coordinate `coord` of `motion`; `None`
    /// after an error: a shape on a coordinate that does not bend, an unknown shape function, or
    /// a mode number that is not an integer 1 … 4.
    fn shape(&mut self, shape: &ast::Shape, coord: &str, motion: Motion) -> Option<usize> {
        if motion != Motion::Bending {
            self.error(
                shape.span,
                format!("a shape on the {motion} coordinate `{coord}`"),
                "only a `bending` coordinate carries a beam shape",
            );
            return None;
        }
        if shape.function.text != FREE_BEAM {
            self.error(
                shape.function.span,
                format!("unknown beam shape `{}`", shape.function.text),
                format!("the known shape is `{FREE_BEAM}(n)`, n the free–free mode 1 to 4"),
            );
            return None;
        }
        let [n] = shape.args.as_slice() else {
            self.error(
                shape.span,
                format!(
                    "a `{FREE_BEAM}` shape takes one argument, the mode number, found {}",
                    shape.args.len()
                ),
                format!("write `shape {FREE_BEAM}(1)`"),
            );
            return None;
        };
        self.beam_mode(n)
    }

    /// `input NAME KIND [RAIL] at EXPR "description"`.
    pub(super) fn input(
        &mut self,
        name: &ast::Name,
        kind: &ast::Word,
        rail: Option<&ast::Word>,
        position: &ast::Expr,
        description: &ast::Text,
    ) {
        let Some(n) = self.name(name) else { return };
        let kind = self.track_input(kind, rail);
        let ctx = Context {
            params_only: true,
            ..Context::plain()
        };
        let position = self
            .expr(position, ctx)
            .and_then(|e| self.bounded(e, position.span, false));
        let (Some(kind), Some(position)) = (kind, position) else {
            return;
        };
        let index = self.model.inputs.len();
        if self.declare(n.clone(), Global::Input(index), name.span) {
            let description = self.text(description);
            self.model.inputs.push(Input {
                name: n,
                kind,
                position,
                description,
                span: name.span,
            });
        }
    }

    /// The kind of an input from its kind word and optional rail word; only `vertical` and
    /// `lateral` sit under one rail, since the cross-level and the gauge are differences of both.
    pub(super) fn track_input(
        &mut self,
        kind: &ast::Word,
        rail: Option<&ast::Word>,
    ) -> Option<TrackInput> {
        let kinds = ["vertical", "lateral", "cross_level", "gauge"];
        if !kinds.contains(&kind.text.as_str()) {
            self.error(
                kind.span,
                format!("unknown input kind `{}`", kind.text),
                format!("expected one of {}", kinds.join(", ")),
            );
            return None;
        }
        if let Some(rail) = rail
            && !["left", "right"].contains(&rail.text.as_str())
        {
            self.error(
                rail.span,
                format!("unknown rail `{}`", rail.text),
                "expected `left`, `right` or `at`".to_string(),
            );
            return None;
        }
        let found = TrackInput::from_words(&kind.text, rail.map(|r| r.text.as_str()));
        if found.is_none()
            && let Some(rail) = rail
        {
            self.error(
                rail.span,
                format!("a {} input has no rail", kind.text),
                format!(
                    "the {} is a difference between the rails; write `{} at ...`",
                    kind.text.replace('_', "-"),
                    kind.text
                ),
            );
        }
        found
    }

    /// `output NAME DIRECTION [at EXPR] = EXPR "description"`.
    pub(super) fn output(
        &mut self,
        name: &ast::Name,
        direction: &ast::Word,
        position: Option<&ast::Expr>,
        value: &ast::Expr,
        description: &ast::Text,
    ) {
        let Some(n) = self.name(name) else { return };
        let direction = self.direction(direction);
        // Where along the vehicle: as an input's position, parameters only.
        let position = match position {
            Some(p) => {
                let ctx = Context {
                    params_only: true,
                    ..Context::plain()
                };
                self.expr(p, ctx)
                    .and_then(|e| self.bounded(e, p.span, false))
                    .map(Some)
            }
            None => Some(None),
        };
        let ctx = Context {
            no_inputs: true,
            in_der: true,
            ..Context::plain()
        };
        let value = self
            .expr(value, ctx)
            .and_then(|e| self.bounded(e, value.span, true));
        let (Some(direction), Some(position), Some(value)) = (direction, position, value) else {
            return;
        };
        let index = self.model.outputs.len();
        if self.declare(n.clone(), Global::Output(index), name.span) {
            let description = self.text(description);
            self.model.outputs.push(Output {
                name: n,
                direction,
                value,
                position,
                description,
                span: name.span,
            });
        }
    }

    pub(super) fn direction(&mut self, word: &ast::Word) -> Option<Direction> {
        let direction = Direction::from_word(&word.text);
        if direction.is_none() {
            let words: Vec<&str> = Direction::ALL.iter().map(|d| d.word()).collect();
            self.error(
                word.span,
                format!("unknown direction `{}`", word.text),
                format!("expected one of {}", words.join(", ")),
            );
        }
        direction
    }
}
