//! The equations' contributions: energy blocks and generalised forces, resolved in the context
//! that says what may appear in them (no velocity in the spring energy, no input in the kinetic
//! energy, ...).

use std::sync::Arc;

use super::{Context, Global, Resolver, balanced_sum};
use crate::ast::{self, EnergyKind, ExprKind};
use crate::model::*;
use crate::span::Span;

impl Resolver {
    /// An energy block (`kinetic`, `gravity`, `spring` or `dissipation`), resolved term by term.
    pub(super) fn energy(&mut self, kind: EnergyKind, keyword: Span, value: &ast::Expr) {
        // Inputs drive the model through springs, dampers and forces; in T or V_g their
        // terms would not reach Ku or Cu, so they are rejected there.
        let ctx = Context {
            energy: Some(kind),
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
                kind,
                value: balanced_sum(terms.iter().map(|t| t.value.clone()).collect()),
                terms,
                span: keyword.to(value.span),
            });
        }
    }

    /// `force COORD = EXPR`: a generalised force on a coordinate declared above.
    pub(super) fn force(&mut self, coord: &ast::Name, value: &ast::Expr) {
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
