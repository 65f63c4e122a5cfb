//! Expressions: names bound to locals and declarations, `der`, `sum`, calls of elementary
//! functions, helpers and `free_beam`, each checked against the rules of the place it stands in
//! ([`Context`]).

use std::sync::Arc;

use super::{Context, FREE_BEAM, Global, Local, MAX_CALL_DEPTH, Resolver, balanced_sum};
use crate::ast::{self, EnergyKind, ExprKind};
use crate::beam;
use crate::diagnostic::Diagnostic;
use crate::model::*;
use crate::span::Span;

impl Resolver {
    /// Resolves an expression; `None` after reporting an error.
    pub(super) fn expr(&mut self, e: &ast::Expr, ctx: Context) -> Option<Expr> {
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

    /// `free_beam(n, s)`: the free–free beam's mode `n` (an integer, 1 … 4) at `s`, the fraction
    /// of the length from the end where it is 2, written out as cosh, cos, sinh and sin of βₙs
    /// so that the generator differentiates it like any expression ([`crate::beam`]).
    fn free_beam(&mut self, span: Span, args: &[ast::Expr], ctx: Context) -> Option<Expr> {
        let [n, s] = args else {
            self.error(
                span,
                format!("`{FREE_BEAM}` takes two arguments, found {}", args.len()),
                "the mode number and the place along the beam: free_beam(1, 1/2 + x/l_c)",
            );
            return None;
        };
        let k = self.beam_mode(n)?;
        let (beta, sigma) = (beam::FREE_FREE_BETA[k - 1], beam::free_free_sigma(k)?);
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

    /// The mode number `n` of a free–free beam shape, in `free_beam(n, s)` and in a coordinate's
    /// `shape free_beam(n)`: an integer 1 … 4 (a literal, a `const` or an integer loop
    /// variable); `None` after an error at `n`.
    pub(super) fn beam_mode(&mut self, n: &ast::Expr) -> Option<usize> {
        let count = beam::FREE_FREE_BETA.len();
        match self.integer_argument(n) {
            Some(k) if (1..=count as i64).contains(&k) => Some(k as usize),
            Some(k) => {
                self.error(
                    n.span,
                    format!("a free–free beam has the modes 1 to {count} here, not {k}"),
                    "the mode number",
                );
                None
            }
            None => {
                self.error(
                    n.span,
                    "the mode number must be an integer",
                    "an integer, or a loop variable that holds one",
                );
                None
            }
        }
    }
}
