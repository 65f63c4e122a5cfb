//! Name resolution: expands `for` loops, `sum`, name templates, helper definitions and `let`s,
//! binds every name to its declaration, converts units, and checks the rules of the energy
//! method that can be seen without algebra (no velocity in the spring energy, no input in the
//! kinetic energy, names declared once and before use). Every problem is collected.

use std::collections::{HashMap, HashSet};
use std::sync::Arc;

use crate::ast::{self, EnergyKind, ExprKind, Item, Iter, Value};
use crate::diagnostic::Diagnostic;
use crate::integer::{IntError, IntExpr};
use crate::lexer::NamePart;
use crate::model::*;
use crate::span::Span;
use crate::units;
use crate::vocabulary::{Direction, Interval, Motion, TrackInput};
use model_abi::beam;

/// Most iterations one loop or sum may make; guards against `1..=1000000000` typos.
const MAX_ITERATIONS: i64 = 10_000;
/// Most iterations all loops and sums of a file may make together, so nested loops cannot
/// multiply past what a model needs (a 10 000-coordinate chain takes a few times 10 000).
const MAX_TOTAL_ITERATIONS: u64 = 100_000;
/// Most operations one expression may have once its `let`s and helpers are written out: far
/// above any vehicle model (the 37-coordinate coach's largest has 159), far below what would
/// exhaust the computer algebra.
pub const MAX_EXPRESSION_SIZE: u64 = 1_000_000;
/// Most operations all energies, forces and outputs of a model may have together.
pub const MAX_MODEL_SIZE: u64 = 5_000_000;
/// Deepest chain of helper calls; guards against a helper that calls itself.
const MAX_CALL_DEPTH: usize = 64;

/// The built-in function of the free–free beam's bending shapes.
const FREE_BEAM: &str = "free_beam";

/// What a declared name refers to.
#[derive(Clone, Debug)]
enum Global {
    Model,
    Param(usize),
    Let(Expr),
    /// A `const`: an integer.
    Const(i64),
    /// A `let` whose value was refused (already reported): uses of it report nothing more.
    Refused,
    Def(usize),
    Body(usize),
    Coord(usize),
    Input(usize),
    Output(usize),
}

impl Global {
    fn what(&self) -> &'static str {
        match self {
            Global::Model => "the model's name",
            Global::Param(_) => "a parameter",
            Global::Let(_) | Global::Refused => "a derived quantity",
            Global::Const(_) => "a constant",
            Global::Def(_) => "a helper definition",
            Global::Body(_) => "a body",
            Global::Coord(_) => "a coordinate",
            Global::Input(_) => "an input",
            Global::Output(_) => "an output",
        }
    }
}

/// A value bound to a loop variable or a helper's parameter.
#[derive(Clone, Debug)]
enum Local {
    Int(i64),
    Text(String),
    Expr(Expr),
}

type Scope = Vec<(String, Local)>;

struct DefInfo {
    params: Vec<String>,
    body: ast::Expr,
    /// The loop variables visible where the helper was defined.
    scope: Scope,
}

/// Rules that depend on where an expression stands.
#[derive(Clone, Copy)]
struct Context {
    /// The energy being resolved, for messages and rules.
    energy: Option<EnergyKind>,
    /// Inside `der(...)`: a second `der` would be an acceleration.
    in_der: bool,
    /// Coordinates and inputs are not allowed (input positions).
    params_only: bool,
    /// Inputs are not allowed (outputs, kinetic energy).
    no_inputs: bool,
    calls: usize,
}

struct Resolver {
    model: Model,
    has_model_line: bool,
    globals: HashMap<String, (Global, Span)>,
    defs: Vec<DefInfo>,
    scope: Scope,
    diagnostics: Vec<Diagnostic>,
    /// Iterations of every loop and sum so far, against [`MAX_TOTAL_ITERATIONS`].
    iterations: u64,
    /// Operations of every energy, force and output so far, against [`MAX_MODEL_SIZE`].
    size: u64,
    /// The values of the enclosing loops' variables ("c = 2"), innermost last.
    iteration: Vec<String>,
    /// For each name declared inside a loop, the iteration that declared it.
    declared_in: HashMap<String, String>,
    /// Parameters whose declaration was refused with an error: their uses are not reported
    /// again as unknown names.
    refused: HashSet<String>,
}

/// Resolves a parsed file into a model; `diagnostics` receives every problem found.
pub fn resolve(file: &ast::File, diagnostics: &mut Vec<Diagnostic>) -> Model {
    let mut r = Resolver {
        model: Model {
            name: String::new(),
            span: Span::default(),
            description: String::new(),
            params: Vec::new(),
            bodies: Vec::new(),
            coords: Vec::new(),
            inputs: Vec::new(),
            outputs: Vec::new(),
            energies: Vec::new(),
            forces: Vec::new(),
            running_speed: None,
            groups: Vec::new(),
            places: Vec::new(),
            reports: Vec::new(),
        },
        has_model_line: false,
        globals: HashMap::new(),
        defs: Vec::new(),
        scope: Vec::new(),
        diagnostics: Vec::new(),
        iterations: 0,
        size: 0,
        iteration: Vec::new(),
        declared_in: HashMap::new(),
        refused: HashSet::new(),
    };
    for item in &file.items {
        r.item(item);
    }
    r.check_placed_bodies();
    if !r.has_model_line && !file.has_model_keyword {
        r.diagnostics.push(
            Diagnostic::new(Span::new(0, 0), "the file has no `model` line")
                .with_label("expected `model NAME \"description\"`"),
        );
    }
    diagnostics.append(&mut r.diagnostics);
    r.model
}

impl Resolver {
    /// A drawing places every body or none: a position for some bodies only, or a size
    /// without a position, is an error at the first body that breaks the rule.
    fn check_placed_bodies(&mut self) {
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

    fn error(&mut self, span: Span, message: impl Into<String>, label: impl Into<String>) {
        self.diagnostics
            .push(Diagnostic::new(span, message).with_label(label));
    }

    fn lookup_local(&self, name: &str) -> Option<&Local> {
        self.scope
            .iter()
            .rev()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v)
    }

    /// The integer value of a loop variable, an integer helper argument or a `const`.
    fn integer_of(&self, name: &str) -> Option<i64> {
        match self.lookup_local(name) {
            Some(Local::Int(i)) => Some(*i),
            Some(_) => None,
            None => match self.globals.get(name) {
                Some((Global::Const(i), _)) => Some(*i),
                _ => None,
            },
        }
    }

    /// The value of an integer expression here; `None` after an error at `span`.
    fn integer(&mut self, e: &IntExpr, span: Span) -> Option<i64> {
        match e.eval(&|n: &str| self.integer_of(n)) {
            Ok(i) => Some(i),
            Err(IntError::Unknown(n)) => {
                self.error(
                    span,
                    format!("`{n}` is not an integer here"),
                    "integer expressions take integers, `const`s and integer loop variables",
                );
                None
            }
            Err(IntError::Overflow) => {
                self.error(span, format!("`{e}` overflows"), "beyond ±9.2e18");
                None
            }
        }
    }

    /// The value of an expression of the file if it is an integer expression of integers,
    /// constants and integer loop variables, as a helper's argument that builds names.
    fn integer_argument(&self, e: &ast::Expr) -> Option<i64> {
        match &e.kind {
            ExprKind::Number(..) => integer_literal(e),
            ExprKind::Name(name) => match name.parts.as_slice() {
                [NamePart::Text(n)] => self.integer_of(n),
                _ => None,
            },
            ExprKind::Neg(a) => self.integer_argument(a)?.checked_neg(),
            ExprKind::Binary(op, a, b) => {
                let (x, y) = (self.integer_argument(a)?, self.integer_argument(b)?);
                match op {
                    ast::BinOp::Add => x.checked_add(y),
                    ast::BinOp::Sub => x.checked_sub(y),
                    ast::BinOp::Mul => x.checked_mul(y),
                    _ => None,
                }
            }
            _ => None,
        }
    }

    /// The concrete text of a possibly templated name.
    fn name(&mut self, name: &ast::Name) -> Option<String> {
        let mut out = String::new();
        for part in &name.parts {
            match part {
                NamePart::Text(t) => out.push_str(t),
                NamePart::Var(v, span) => {
                    if let Some(Local::Text(t)) = self.lookup_local(v) {
                        out.push_str(t);
                        continue;
                    }
                    if let Some(Local::Expr(_)) = self.lookup_local(v) {
                        self.error(
                            *span,
                            format!("`{v}` is an expression and cannot be part of a name"),
                            "name parts must be integers or strings",
                        );
                        return None;
                    }
                    // A part that does not parse was reported by the lexer.
                    let e = IntExpr::parse(v)?;
                    out.push_str(&self.integer(&e, *span)?.to_string());
                }
            }
        }
        Some(out)
    }

    /// A string with `{var}` filled in from loop variables.
    fn text(&mut self, text: &ast::Text) -> String {
        let mut out = String::new();
        let mut rest = text.text.as_str();
        while let Some(open) = rest.find('{') {
            out.push_str(&rest[..open]);
            let after = &rest[open + 1..];
            let Some(close) = after.find('}') else {
                out.push_str(&rest[open..]);
                return out;
            };
            let var = &after[..close];
            let value =
                IntExpr::parse(var).and_then(|e| e.eval(&|n: &str| self.integer_of(n)).ok());
            match (self.lookup_local(var).cloned(), value) {
                (Some(Local::Text(t)), _) => out.push_str(&t),
                (_, Some(i)) => out.push_str(&i.to_string()),
                _ => {
                    self.error(
                        text.span,
                        format!("`{{{var}}}` in a string is not a loop variable with an integer or string value"),
                        "cannot fill in this string",
                    );
                }
            }
            rest = &after[close + 1..];
        }
        out.push_str(rest);
        out
    }

    /// Declares a global name, reporting a duplicate with a note at the first declaration.
    fn declare(&mut self, name: String, global: Global, span: Span) -> bool {
        if !is_identifier(&name) {
            self.error(
                span,
                format!("`{name}` is not a valid name"),
                "names are letters, digits and `_`, not starting with a digit, and not `_`, `self`, `Self`, `super` or `crate`",
            );
            return false;
        }
        if let Some((first, first_span)) = self.globals.get(&name) {
            let what = first.what();
            let first_span = *first_span;
            let label = match self.iteration.is_empty() {
                true => "declared again here".to_string(),
                false => format!("declared again here, at {}", self.iteration.join(", ")),
            };
            let first = match self.declared_in.get(&name) {
                Some(at) => format!("first declared here as {what}, at {at}"),
                None => format!("first declared here as {what}"),
            };
            self.diagnostics.push(
                Diagnostic::new(span, format!("duplicate name `{name}`"))
                    .with_label(label)
                    .with_note(Some(first_span), first),
            );
            return false;
        }
        if name == FREE_BEAM || Function::NAMES.iter().any(|(f, _)| *f == name) {
            self.error(
                span,
                format!("`{name}` is an elementary function and cannot be declared"),
                "choose another name",
            );
            return false;
        }
        if !self.iteration.is_empty() {
            self.declared_in
                .insert(name.clone(), self.iteration.join(", "));
        }
        self.globals.insert(name, (global, span));
        true
    }

    fn item(&mut self, item: &Item) {
        match item {
            Item::Model { name, description } => {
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
            Item::Param(param) => {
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
            Item::RunningSpeed { keyword, name } => self.running_speed(*keyword, name),
            Item::Group {
                name,
                members,
                description,
            } => self.group(name, members, description),
            Item::Place {
                name,
                members,
                description,
            } => self.place(name, members, description),
            Item::Report {
                output,
                frequencies,
                unit,
                description,
            } => self.report(output, frequencies, unit.as_ref(), description),
            Item::Let { name, value } => {
                let Some(n) = self.name(name) else { return };
                let ctx = Context::plain();
                let e = self
                    .expr(value, ctx)
                    .and_then(|e| self.bounded(e, value.span, false));
                self.declare(n, e.map_or(Global::Refused, Global::Let), name.span);
            }
            Item::Const { name, value, span } => {
                let Some(n) = self.name(name) else { return };
                if let Some(i) = self.integer(value, *span) {
                    self.declare(n, Global::Const(i), name.span);
                }
            }
            Item::Def { name, params, body } => {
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
            Item::Body {
                name,
                description,
                at,
                size,
            } => {
                let Some(n) = self.name(name) else { return };
                // Lengths of parameters only, as an input's position.
                let ctx = Context {
                    params_only: true,
                    ..Context::plain()
                };
                let mut three =
                    |values: &Option<Box<[ast::Expr; 3]>>| -> Option<Option<[Expr; 3]>> {
                        let Some(values) = values else {
                            return Some(None);
                        };
                        let [a, b, c] = (**values).clone().map(|v| {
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
            Item::Coord {
                name,
                motion,
                body,
                description,
            } => self.coord(name, motion, body, description),
            Item::Input {
                name,
                kind,
                rail,
                position,
                description,
            } => {
                let Some(n) = self.name(name) else { return };
                let kind = self.track_input(kind, rail.as_ref());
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
            Item::Output {
                name,
                direction,
                position,
                value,
                description,
            } => {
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
                let (Some(direction), Some(position), Some(value)) = (direction, position, value)
                else {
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
            Item::Energy {
                kind,
                keyword,
                value,
            } => {
                // Inputs drive the model through springs, dampers and forces; in T or V_g their
                // terms would not reach Ku or Cu, so they are rejected there.
                let ctx = Context {
                    energy: Some(*kind),
                    no_inputs: matches!(kind, EnergyKind::Kinetic | EnergyKind::Gravity),
                    ..Context::plain()
                };
                // Resolved term by term, so a term that fails later (undefined at rest, too
                // large) is reported where it is written.
                let mut terms = Vec::new();
                let mut ok = true;
                for (negated, term) in top_level_terms(value) {
                    let resolved = self
                        .expr(term, ctx)
                        .and_then(|e| self.bounded(e, term.span, true));
                    match resolved {
                        Some(e) if negated => terms.push(EnergyTerm {
                            value: Expr::Neg(Arc::new(e)),
                            span: term.span,
                        }),
                        Some(e) => terms.push(EnergyTerm {
                            value: e,
                            span: term.span,
                        }),
                        None => ok = false,
                    }
                }
                if ok {
                    self.model.energies.push(Energy {
                        kind: *kind,
                        value: balanced_sum(terms.iter().map(|t| t.value.clone()).collect()),
                        terms,
                        span: keyword.to(value.span),
                    });
                }
            }
            Item::Force { coord, value } => {
                let Some(n) = self.name(coord) else { return };
                let target = match self.globals.get(&n) {
                    Some((Global::Coord(i), _)) => Some(*i),
                    Some((other, _)) => {
                        let what = other.what();
                        self.error(
                            coord.span,
                            format!("`{n}` is {what}, not a coordinate"),
                            "a generalised force acts on a coordinate",
                        );
                        None
                    }
                    None => {
                        self.unknown(&n, coord.span);
                        None
                    }
                };
                let value_expr = self
                    .expr(value, Context::plain())
                    .and_then(|e| self.bounded(e, value.span, true));
                if let (Some(coord_index), Some(e)) = (target, value_expr) {
                    self.model.forces.push(Force {
                        coord: coord_index,
                        value: e,
                        span: coord.span.to(value.span),
                    });
                }
            }
            Item::For {
                vars, iter, body, ..
            } => {
                let Some(rows) = self.iterate(iter, vars.len()) else {
                    return;
                };
                for row in rows {
                    let depth = self.scope.len();
                    let label: Vec<String> = vars
                        .iter()
                        .zip(&row)
                        .map(|(var, value)| match value {
                            Local::Int(i) => format!("{} = {i}", var.text),
                            Local::Text(t) => format!("{} = \"{t}\"", var.text),
                            Local::Expr(_) => format!("{} = …", var.text),
                        })
                        .collect();
                    self.iteration.push(label.join(", "));
                    for (var, value) in vars.iter().zip(row) {
                        self.scope.push((var.text.clone(), value));
                    }
                    for item in body {
                        self.item(item);
                    }
                    self.scope.truncate(depth);
                    self.iteration.pop();
                }
            }
        }
    }

    fn coord(
        &mut self,
        name: &ast::Name,
        motion: &ast::Word,
        body: &ast::Name,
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
        let index = self.model.coords.len();
        if self.declare(n.clone(), Global::Coord(index), name.span) {
            let description = self.text(description);
            self.model.coords.push(Coord {
                name: n,
                motion: m,
                body: body_index,
                description,
                span: name.span,
            });
        }
    }

    /// The kind of an input from its kind word and optional rail word; only `vertical` and
    /// `lateral` sit under one rail, since the cross-level and the gauge are differences of both.
    fn track_input(&mut self, kind: &ast::Word, rail: Option<&ast::Word>) -> Option<TrackInput> {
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

    fn direction(&mut self, word: &ast::Word) -> Option<Direction> {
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

    /// The index of the declared item `name` if it is of the kind `pick` accepts; otherwise
    /// an error saying what it is instead, or that it is unknown.
    fn lookup(
        &mut self,
        name: &ast::Name,
        wanted: &str,
        pick: fn(&Global) -> Option<usize>,
    ) -> Option<usize> {
        let n = self.name(name)?;
        match self.globals.get(&n) {
            Some((global, _)) => match pick(global) {
                Some(index) => Some(index),
                None => {
                    let what = global.what();
                    self.error(name.span, format!("`{n}` is {what}, not {wanted}"), "");
                    None
                }
            },
            None => {
                self.unknown(&n, name.span);
                None
            }
        }
    }

    fn running_speed(&mut self, keyword: Span, name: &ast::Name) {
        let Some(index) = self.lookup(name, "a parameter", |g| match g {
            Global::Param(i) => Some(*i),
            _ => None,
        }) else {
            return;
        };
        let param = &self.model.params[index];
        if param.unit != "m/s" {
            let message = format!(
                "the running speed `{}` must be a speed, but its unit is `{}`",
                param.name,
                if param.unit.is_empty() {
                    "1"
                } else {
                    &param.unit
                }
            );
            self.error(name.span, message, "give its value in km/h or m/s");
            return;
        }
        if self.model.running_speed.is_some() {
            self.error(
                keyword.to(name.span),
                "a second `running_speed`",
                "a model has one running speed",
            );
            return;
        }
        self.model.running_speed = Some(index);
    }

    /// The indices of a `group`'s or `place`'s members, each declared once in it.
    fn members(
        &mut self,
        members: &[ast::Name],
        wanted: &str,
        pick: fn(&Global) -> Option<usize>,
    ) -> Option<Vec<usize>> {
        let mut indices = Vec::new();
        let mut ok = true;
        for member in members {
            match self.lookup(member, wanted, pick) {
                Some(i) if indices.contains(&i) => {
                    self.error(member.span, "listed twice", "each member once");
                    ok = false;
                }
                Some(i) => indices.push(i),
                None => ok = false,
            }
        }
        ok.then_some(indices)
    }

    /// Whether the group or place name `name` is a valid identifier not declared before (at
    /// `first`); groups and places each have a namespace of their own.
    fn label_is_new(&mut self, name: &str, span: Span, first: Option<Span>) -> bool {
        if let Some(first) = first {
            self.diagnostics.push(
                Diagnostic::new(span, format!("duplicate name `{name}`"))
                    .with_label("declared again here")
                    .with_note(Some(first), "first declared here"),
            );
            return false;
        }
        if !is_identifier(name) {
            self.error(
                span,
                format!("`{name}` is not a valid name"),
                "names are letters, digits and `_`, not starting with a digit",
            );
            return false;
        }
        true
    }

    fn group(&mut self, name: &ast::Name, members: &[ast::Name], description: &ast::Text) {
        let Some(n) = self.name(name) else { return };
        let pick = |g: &Global| match g {
            Global::Param(i) => Some(*i),
            _ => None,
        };
        let Some(params) = self.members(members, "a parameter", pick) else {
            return;
        };
        let first = self
            .model
            .groups
            .iter()
            .find(|g| g.name == n)
            .map(|g| g.span);
        if self.label_is_new(&n, name.span, first) {
            let description = self.text(description);
            self.model.groups.push(Group {
                name: n,
                description,
                params,
                span: name.span,
            });
        }
    }

    fn place(&mut self, name: &ast::Name, members: &[ast::Name], description: &ast::Text) {
        let Some(n) = self.name(name) else { return };
        let pick = |g: &Global| match g {
            Global::Output(i) => Some(*i),
            _ => None,
        };
        let Some(outputs) = self.members(members, "an output", pick) else {
            return;
        };
        for (k, &o) in outputs.iter().enumerate() {
            let direction = self.model.outputs[o].direction;
            if outputs[..k]
                .iter()
                .any(|&p| self.model.outputs[p].direction == direction)
            {
                self.error(
                    members[k].span,
                    format!("a second {direction} output in place `{n}`"),
                    "a place has at most one output per direction",
                );
                return;
            }
        }
        // A place is one point: its outputs that have a position share it.
        let defaults: Vec<f64> = self.model.params.iter().map(|p| p.value).collect();
        let positions: Vec<(usize, f64)> = (0..outputs.len())
            .filter_map(|k| {
                let p = self.model.outputs[outputs[k]].position.as_ref()?;
                Some((k, crate::eval::of_parameters(p, &defaults)))
            })
            .collect();
        if let Some(&(first, x0)) = positions.first()
            && let Some(&(k, x)) = positions.iter().find(|(_, x)| (x - x0).abs() > 1e-9)
        {
            let (a, b) = (
                &self.model.outputs[outputs[first]].name,
                &self.model.outputs[outputs[k]].name,
            );
            self.error(
                members[k].span,
                format!("`{b}` is at x = {x} m and `{a}` at x = {x0} m, but a place is one point"),
                "give the outputs of a place one position",
            );
            return;
        }
        let first = self
            .model
            .places
            .iter()
            .find(|p| p.name == n)
            .map(|p| p.span);
        if self.label_is_new(&n, name.span, first) {
            let description = self.text(description);
            self.model.places.push(Place {
                name: n,
                description,
                outputs,
                span: name.span,
            });
        }
    }

    fn report(
        &mut self,
        output: &ast::Name,
        frequencies: &[(f64, Span)],
        unit: Option<&ast::Unit>,
        description: &ast::Text,
    ) {
        let pick = |g: &Global| match g {
            Global::Output(i) => Some(*i),
            _ => None,
        };
        let Some(index) = self.lookup(output, "an output", pick) else {
            return;
        };
        let scale = match unit.map(units::convert) {
            None => 1.0,
            Some(Ok(c)) if c.si == "Hz" || c.si == "1/s" => c.scale,
            Some(Ok(c)) => {
                let span = unit.map_or(output.span, |u| u.span);
                self.error(
                    span,
                    format!("report frequencies are in Hz, not `{}`", c.si),
                    "",
                );
                return;
            }
            Some(Err(mut errors)) => {
                self.diagnostics.append(&mut errors);
                return;
            }
        };
        let mut values = Vec::new();
        for &(f, span) in frequencies {
            let hz = f * scale;
            if !(hz > 0.0 && hz.is_finite()) {
                self.error(span, "a report frequency must be positive", "");
                return;
            }
            values.push(hz);
        }
        if self.model.reports.iter().any(|r| r.output == index) {
            self.error(
                output.span,
                "a second `report` of this output",
                "one list per output",
            );
            return;
        }
        let description = self.text(description);
        self.model.reports.push(Report {
            output: index,
            frequencies: values,
            description,
            span: output.span,
        });
    }

    fn unknown(&mut self, name: &str, span: Span) {
        if self.refused.contains(name) {
            return;
        }
        let mut d = Diagnostic::new(span, format!("unknown name `{name}`"))
            .with_label("not declared above this line");
        // Names that other tools know and this language does not.
        let habit = match name {
            "pi" | "PI" | "Pi" => Some(
                "the language has no built-in constants: declare `const pi = 3.141592653589793`",
            ),
            "e" | "E" => Some("for Euler's number write `exp(1)`, or declare a `const`"),
            "g" => Some("declare gravity as a parameter: `param g = 9.81 m/s^2 \"gravity\"`"),
            _ => None,
        };
        if let Some(hint) = habit {
            d = d.with_note(None, hint.to_string());
        } else if let Some(close) = self.closest(name) {
            d = d.with_note(None, format!("did you mean `{close}`?"));
        }
        self.diagnostics.push(d);
    }

    /// The declared name nearest to `name` by edit distance, if it is close.
    fn closest(&self, name: &str) -> Option<String> {
        let mut best: Option<(usize, &String)> = None;
        for candidate in self.globals.keys() {
            let d = edit_distance(name, candidate);
            if d <= 2 && best.is_none_or(|(bd, bn)| d < bd || (d == bd && candidate < bn)) {
                best = Some((d, candidate));
            }
        }
        best.map(|(_, n)| n.clone())
    }

    /// `e` if it is within [`MAX_EXPRESSION_SIZE`] (and, for a part of the equations of motion,
    /// within what is left of [`MAX_MODEL_SIZE`]); else `None` after an error at `span`.
    fn bounded(&mut self, e: Expr, span: Span, counts: bool) -> Option<Expr> {
        let size = e.size();
        if size > MAX_EXPRESSION_SIZE {
            self.error(
                span,
                "expression too large",
                format!(
                    "{} operations once its `let`s and helpers are written out; at most {MAX_EXPRESSION_SIZE}",
                    if size == u64::MAX {
                        "more than 10^19".to_string()
                    } else {
                        size.to_string()
                    }
                ),
            );
            return None;
        }
        if counts {
            self.size += size;
            if self.size > MAX_MODEL_SIZE {
                if self.size - size <= MAX_MODEL_SIZE {
                    self.error(
                        span,
                        "the model is too large",
                        format!(
                            "its energies, forces and outputs pass {MAX_MODEL_SIZE} operations here"
                        ),
                    );
                }
                return None;
            }
        }
        Some(e)
    }

    /// The rows of values a loop or sum runs over.
    fn iterate(&mut self, iter: &Iter, arity: usize) -> Option<Vec<Vec<Local>>> {
        let (count, span) = match iter {
            Iter::Range { from, to, span } => {
                let (from, to) = (self.integer(from, *span)?, self.integer(to, *span)?);
                (to.saturating_sub(from).saturating_add(1), *span)
            }
            Iter::List { elements, span } => (elements.len() as i64, *span),
        };
        let before = self.iterations;
        self.iterations = self.iterations.saturating_add(count.max(0) as u64);
        if self.iterations > MAX_TOTAL_ITERATIONS {
            // Reported once, at the loop that passes the budget; later loops just stop.
            if before <= MAX_TOTAL_ITERATIONS {
                self.error(
                    span,
                    "too many loop iterations",
                    format!(
                        "the loops and sums of this file would run more than {MAX_TOTAL_ITERATIONS} times in all"
                    ),
                );
            }
            return None;
        }
        match iter {
            Iter::Range { from, span, .. } => {
                if count > MAX_ITERATIONS {
                    self.error(
                        *span,
                        "range too long",
                        format!("at most {MAX_ITERATIONS} steps"),
                    );
                    return None;
                }
                let from = self.integer(from, *span)?;
                Some(
                    (0..count.max(0))
                        .map(|i| vec![Local::Int(from + i)])
                        .collect(),
                )
            }
            Iter::List { elements, span } => {
                if elements.len() as i64 > MAX_ITERATIONS {
                    self.error(
                        *span,
                        "list too long",
                        format!("at most {MAX_ITERATIONS} elements"),
                    );
                    return None;
                }
                let mut rows = Vec::new();
                let mut ok = true;
                for element in elements {
                    debug_assert_eq!(element.len(), arity);
                    let mut row = Vec::new();
                    for value in element {
                        match self.loop_value(value) {
                            Some(v) => row.push(v),
                            None => ok = false,
                        }
                    }
                    rows.push(row);
                }
                ok.then_some(rows)
            }
        }
    }

    fn loop_value(&mut self, value: &Value) -> Option<Local> {
        match value {
            Value::Text(t) => Some(Local::Text(self.text(t))),
            Value::Expr(e) => {
                if let Some(i) = integer_literal(e) {
                    return Some(Local::Int(i));
                }
                self.expr(e, Context::plain()).map(Local::Expr)
            }
        }
    }

    /// Resolves an expression; `None` after reporting an error.
    fn expr(&mut self, e: &ast::Expr, ctx: Context) -> Option<Expr> {
        let bin = |r: &mut Self, a: &ast::Expr, b: &ast::Expr| {
            let a = r.expr(a, ctx);
            let b = r.expr(b, ctx);
            Some((Arc::new(a?), Arc::new(b?)))
        };
        Some(match &e.kind {
            ExprKind::Number(v, text) => Expr::Number(Number {
                value: *v,
                text: text.clone(),
            }),
            ExprKind::Name(name) => return self.name_expr(name, ctx),
            ExprKind::Neg(inner) => Expr::Neg(Arc::new(self.expr(inner, ctx)?)),
            ExprKind::Binary(op, a, b) => {
                let (a, b) = bin(self, a, b)?;
                match op {
                    ast::BinOp::Add => Expr::Add(a, b),
                    ast::BinOp::Sub => Expr::Sub(a, b),
                    ast::BinOp::Mul => Expr::Mul(a, b),
                    ast::BinOp::Div => Expr::Div(a, b),
                    ast::BinOp::Pow => Expr::Pow(a, b),
                }
            }
            ExprKind::Der(inner) => {
                if let Some(kind @ (EnergyKind::Spring | EnergyKind::Gravity)) = ctx.energy {
                    self.error(
                        e.span,
                        format!("a velocity inside the {}", kind.description()),
                        format!(
                            "`{}` depends on displacements only; velocities belong in `kinetic` or `dissipation`",
                            kind.keyword()
                        ),
                    );
                    return None;
                }
                if ctx.params_only {
                    self.error(
                        e.span,
                        "a time derivative in a parameter expression",
                        "not allowed here",
                    );
                    return None;
                }
                if ctx.in_der {
                    let label = if ctx.no_inputs && ctx.energy.is_none() {
                        "outputs are displacements; the program forms accelerations itself"
                    } else {
                        "accelerations are not allowed: energies hold positions and velocities"
                    };
                    self.error(e.span, "a time derivative is not allowed here", label);
                    return None;
                }
                let inner_ctx = Context {
                    in_der: true,
                    ..ctx
                };
                Expr::Der(Arc::new(self.expr(inner, inner_ctx)?))
            }
            ExprKind::Call(name, args) => return self.call(e.span, name, args, ctx),
            ExprKind::Sum { var, iter, body } => {
                let rows = self.iterate(iter, 1)?;
                let mut terms = Vec::new();
                for row in rows {
                    let depth = self.scope.len();
                    self.scope.push((var.text.clone(), row.into_iter().next()?));
                    let term = self.expr(body, ctx);
                    self.scope.truncate(depth);
                    terms.push(term?);
                }
                balanced_sum(terms)
            }
            ExprKind::Text(_) => {
                self.not_scalar(e.span, "a string", ctx);
                return None;
            }
            ExprKind::List(_) => {
                self.not_scalar(e.span, "a list", ctx);
                return None;
            }
        })
    }

    fn not_scalar(&mut self, span: Span, what: &str, ctx: Context) {
        let place = match ctx.energy {
            Some(kind) => format!("the {} must be a scalar expression", kind.description()),
            None => "expected a scalar expression".to_string(),
        };
        self.error(span, format!("{place}, found {what}"), "not a scalar");
    }

    fn name_expr(&mut self, name: &ast::Name, ctx: Context) -> Option<Expr> {
        let n = self.name(name)?;
        if let Some(local) = self.lookup_local(&n).cloned() {
            return match local {
                Local::Int(i) => Some(Expr::Number(Number::integer(i))),
                Local::Expr(e) => {
                    self.check_place(&e, name.span, &n, ctx)?;
                    Some(e)
                }
                Local::Text(_) => {
                    self.not_scalar(name.span, &format!("`{n}`, a string"), ctx);
                    None
                }
            };
        }
        let Some((global, _)) = self.globals.get(&n).cloned() else {
            self.unknown(&n, name.span);
            return None;
        };
        let e = match global {
            Global::Param(i) => Expr::Param(i),
            Global::Let(e) => e,
            Global::Refused => return None,
            Global::Const(i) => Expr::Number(Number::integer(i)),
            Global::Coord(i) => Expr::Coord(i),
            Global::Input(i) => Expr::Input(i),
            other => {
                let what = other.what();
                self.not_scalar(name.span, &format!("`{n}`, {what}"), ctx);
                return None;
            }
        };
        self.check_place(&e, name.span, &n, ctx)?;
        Some(e)
    }

    /// Checks that a referenced quantity may stand where it is used.
    fn check_place(&mut self, e: &Expr, span: Span, name: &str, ctx: Context) -> Option<()> {
        let has_state = e.any(|x| matches!(x, Expr::Coord(_) | Expr::Input(_) | Expr::Der(_)));
        if ctx.params_only && has_state {
            self.error(
                span,
                format!("`{name}` depends on the motion; a position (of an input or an output, or a body's place and size) is an expression of parameters"),
                "not a parameter expression",
            );
            return None;
        }
        let has_input = e.any(|x| matches!(x, Expr::Input(_)));
        if ctx.no_inputs && has_input {
            let message = match ctx.energy {
                Some(kind) => format!("the track input `{name}` inside the {}", kind.description()),
                None => format!("the track input `{name}` inside an output"),
            };
            self.error(span, message, "only coordinates may appear here");
            return None;
        }
        let has_der = e.any(|x| matches!(x, Expr::Der(_)));
        if has_der {
            if let Some(kind @ (EnergyKind::Spring | EnergyKind::Gravity)) = ctx.energy {
                self.error(
                    span,
                    format!("a velocity inside the {}", kind.description()),
                    format!("`{name}` holds a `der(...)`"),
                );
                return None;
            }
            if ctx.in_der {
                self.error(
                    span,
                    "a time derivative is not allowed here",
                    format!("`{name}` holds a `der(...)`"),
                );
                return None;
            }
        }
        Some(())
    }

    fn call(
        &mut self,
        span: Span,
        name: &ast::Name,
        args: &[ast::Expr],
        ctx: Context,
    ) -> Option<Expr> {
        let n = self.name(name)?;
        if n == FREE_BEAM {
            return self.free_beam(span, args, ctx);
        }
        if let Some((_, f)) = Function::NAMES.iter().find(|(f, _)| *f == n) {
            if args.len() != 1 {
                self.error(
                    span,
                    format!("`{n}` takes one argument, found {}", args.len()),
                    "",
                );
                return None;
            }
            return Some(Expr::Call(*f, Arc::new(self.expr(&args[0], ctx)?)));
        }
        let index = match self.globals.get(&n) {
            Some((Global::Def(i), _)) => *i,
            Some((other, _)) => {
                let what = other.what();
                self.error(
                    name.span,
                    format!("`{n}` is {what}, not a helper"),
                    "cannot be called",
                );
                return None;
            }
            None => {
                let mut d = Diagnostic::new(name.span, format!("unknown function `{n}`"))
                    .with_label("not an elementary function or a `def` above this line");
                let known: Vec<&str> = Function::NAMES.iter().map(|(f, _)| *f).collect();
                d = d.with_note(
                    None,
                    format!(
                        "elementary functions: {}; the beam shapes: {FREE_BEAM}(n, s)",
                        known.join(", ")
                    ),
                );
                self.diagnostics.push(d);
                return None;
            }
        };
        if ctx.calls >= MAX_CALL_DEPTH {
            self.error(
                span,
                "helpers call each other too deeply",
                "is a helper calling itself?",
            );
            return None;
        }
        let arity = self.defs[index].params.len();
        if args.len() != arity {
            self.error(
                span,
                format!(
                    "`{n}` takes {arity} argument{}, found {}",
                    if arity == 1 { "" } else { "s" },
                    args.len()
                ),
                "",
            );
            return None;
        }
        let mut bound = Vec::new();
        for (param, arg) in self.defs[index].params.clone().into_iter().zip(args) {
            // An integer argument stays an integer, so that the body can build names from it.
            let value = match self.integer_argument(arg) {
                Some(i) => Local::Int(i),
                None => Local::Expr(self.expr(arg, ctx)?),
            };
            bound.push((param, value));
        }
        // The body sees the loop variables of its definition plus its arguments, not the caller's.
        let mut scope = self.defs[index].scope.clone();
        scope.extend(bound);
        let saved = std::mem::replace(&mut self.scope, scope);
        let body = self.defs[index].body.clone();
        let inner = Context {
            calls: ctx.calls + 1,
            ..ctx
        };
        let result = self.expr(&body, inner);
        self.scope = saved;
        result
    }
}

impl Resolver {
    /// `free_beam(n, s)`: the free–free beam's mode `n` (an integer, 1 … 4) at `s`, the fraction
    /// of the length from the end where it is 2, written out as cosh, cos, sinh and sin of βₙs
    /// so that the generator differentiates it like any expression (abi's `beam` module).
    fn free_beam(&mut self, span: Span, args: &[ast::Expr], ctx: Context) -> Option<Expr> {
        let [n, s] = args else {
            self.error(
                span,
                format!("`{FREE_BEAM}` takes two arguments, found {}", args.len()),
                "the mode number and the place along the beam: free_beam(1, 1/2 + x/l_c)",
            );
            return None;
        };
        let count = beam::FREE_FREE_BETA.len();
        let (beta, sigma) = match self.integer_argument(n) {
            Some(k) if (1..=count as i64).contains(&k) => (
                beam::FREE_FREE_BETA[k as usize - 1],
                beam::free_free_sigma(k as usize)?,
            ),
            Some(k) => {
                self.error(
                    n.span,
                    format!("a free–free beam has the modes 1 to {count} here, not {k}"),
                    "the mode number",
                );
                return None;
            }
            None => {
                self.error(
                    n.span,
                    "the mode number must be an integer",
                    "an integer, or a loop variable that holds one",
                );
                return None;
            }
        };
        let s = Arc::new(self.expr(s, ctx)?);
        let number = |v: f64| {
            Arc::new(Expr::Number(Number {
                value: v,
                text: format!("{v}"),
            }))
        };
        let bs = Arc::new(Expr::Mul(number(beta), s));
        let call = |f: Function| Arc::new(Expr::Call(f, bs.clone()));
        let even = Expr::Add(call(Function::Cosh), call(Function::Cos));
        let odd = Expr::Add(call(Function::Sinh), call(Function::Sin));
        Some(Expr::Sub(
            Arc::new(even),
            Arc::new(Expr::Mul(number(sigma), Arc::new(odd))),
        ))
    }
}

impl Context {
    fn plain() -> Context {
        Context {
            energy: None,
            in_der: false,
            params_only: false,
            no_inputs: false,
            calls: 0,
        }
    }
}

/// Whether `name` can name a model item: an ASCII identifier that the generated Rust can use as
/// a field or module name (templates may produce names that are not, such as `y-1`).
fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    let starts_well = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_');
    starts_well
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !matches!(name, "_" | "self" | "Self" | "super" | "crate")
}

/// The terms of a sum as written, `a + b - c` → `a`, `b`, `-c` (with whether each is negated).
fn top_level_terms(e: &ast::Expr) -> Vec<(bool, &ast::Expr)> {
    match &e.kind {
        ExprKind::Binary(ast::BinOp::Add, a, b) => {
            let mut terms = top_level_terms(a);
            terms.extend(top_level_terms(b));
            terms
        }
        ExprKind::Binary(ast::BinOp::Sub, a, b) => {
            let mut terms = top_level_terms(a);
            terms.extend(top_level_terms(b).into_iter().map(|(n, t)| (!n, t)));
            terms
        }
        _ => vec![(false, e)],
    }
}

/// The sum of `terms` as a balanced tree, so a long `sum` does not make a deep expression.
fn balanced_sum(mut terms: Vec<Expr>) -> Expr {
    match terms.len() {
        0 => Expr::Number(Number::integer(0)),
        1 => terms.pop().unwrap_or(Expr::Number(Number::integer(0))),
        n => {
            let right = terms.split_off(n / 2);
            Expr::Add(Arc::new(balanced_sum(terms)), Arc::new(balanced_sum(right)))
        }
    }
}

/// An integer literal, possibly negated, as loops use for name templates.
fn integer_literal(e: &ast::Expr) -> Option<i64> {
    match &e.kind {
        ExprKind::Number(v, text)
            if v.fract() == 0.0 && v.abs() < 1e15 && !text.contains(['.', 'e', 'E']) =>
        {
            Some(*v as i64)
        }
        ExprKind::Neg(inner) => integer_literal(inner).map(|i| -i),
        _ => None,
    }
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != *cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}
