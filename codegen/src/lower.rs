//! Lowering of a resolved model expression to a Symbolica expression. Every displacement
//! (coordinate or input) is multiplied by one bookkeeping symbol ε, so that the k-th derivative
//! in ε at ε = 0 picks out exactly the terms of order k in the motion: the linearisation about
//! rest. `der(e)` becomes the chain rule Σ ∂e/∂q_i·q̇_i + Σ ∂e/∂u_r·u̇_r.

use model_dsl::{Expr, Function, Model, Number};
use symbolica::atom::{Atom, AtomCore, Symbol};
use symbolica::{parse, symbol};

/// The Symbolica symbols of one model. Names are index-based (`p3`, `q0`, ...) so that no
/// model name can clash with Symbolica's built-in functions and constants.
pub struct Symbols {
    pub eps: Symbol,
    pub params: Vec<Symbol>,
    /// Displacements q.
    pub q: Vec<Symbol>,
    /// Velocities q̇.
    pub v: Vec<Symbol>,
    /// Input displacements u.
    pub u: Vec<Symbol>,
    /// Input rates u̇.
    pub w: Vec<Symbol>,
}

/// What a Symbolica symbol of [`Symbols`] stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Role {
    Eps,
    Param(usize),
    Q(usize),
    V(usize),
    U(usize),
    W(usize),
}

impl Symbols {
    pub fn new(model: &Model) -> Symbols {
        let make = |prefix: &str, n: usize| -> Vec<Symbol> {
            (0..n)
                .map(|i| symbol!(format!("railride::{prefix}{i}")))
                .collect()
        };
        Symbols {
            eps: symbol!("railride::eps"),
            params: make("p", model.params.len()),
            q: make("q", model.coords.len()),
            v: make("v", model.coords.len()),
            u: make("u", model.inputs.len()),
            w: make("w", model.inputs.len()),
        }
    }

    /// The role of a symbol, from its index-based name.
    pub fn role(symbol: Symbol) -> Option<Role> {
        let name = symbol.get_stripped_name();
        if name == "eps" {
            return Some(Role::Eps);
        }
        // Symbolica's own symbols (its constants among them) may start with a character of
        // more than one byte.
        let (prefix, index) = name.split_at_checked(1)?;
        let index: usize = index.parse().ok()?;
        Some(match prefix {
            "p" => Role::Param(index),
            "q" => Role::Q(index),
            "v" => Role::V(index),
            "u" => Role::U(index),
            "w" => Role::W(index),
            _ => return None,
        })
    }
}

/// Lowers `e` with every displacement scaled by ε.
pub fn lower(e: &Expr, s: &Symbols) -> Atom {
    match e {
        Expr::Number(n) => {
            let (num, den) = n.fraction();
            parse!(format!("{num}/{den}"))
        }
        Expr::Param(i) => Atom::var(s.params[*i]),
        Expr::Coord(i) => Atom::var(s.eps) * Atom::var(s.q[*i]),
        Expr::Input(i) => Atom::var(s.eps) * Atom::var(s.u[*i]),
        Expr::Der(inner) => {
            let l = lower(inner, s);
            let mut coords = Vec::new();
            let mut inputs = Vec::new();
            inner.visit(&mut |x| match x {
                Expr::Coord(i) if !coords.contains(i) => coords.push(*i),
                Expr::Input(i) if !inputs.contains(i) => inputs.push(*i),
                _ => {}
            });
            coords.sort_unstable();
            inputs.sort_unstable();
            let mut terms = Vec::new();
            for i in coords {
                terms.push(l.derivative(s.q[i]) * Atom::var(s.v[i]));
            }
            for r in inputs {
                terms.push(l.derivative(s.u[r]) * Atom::var(s.w[r]));
            }
            Atom::add_many(terms.iter())
        }
        Expr::Neg(a) => -lower(a, s),
        Expr::Add(a, b) => lower(a, s) + lower(b, s),
        Expr::Sub(a, b) => lower(a, s) - lower(b, s),
        Expr::Mul(a, b) => lower(a, s) * lower(b, s),
        Expr::Div(a, b) => lower(a, s) / lower(b, s),
        Expr::Pow(a, b) => lower(a, s).pow(lower(b, s)),
        Expr::Call(f, a) => {
            // An elementary function of a number is a number: folded here (to the f64 the
            // entries are evaluated in anyway), so that Symbolica adds like terms, a beam's
            // shape at fixed places, instead of carrying every sin(…) and exp(…) through.
            if let Some(value) = number_value(e) {
                let magnitude = lower(
                    &Expr::Number(Number {
                        value: value.abs(),
                        text: format!("{:e}", value.abs()),
                    }),
                    s,
                );
                return if value < 0.0 { -magnitude } else { magnitude };
            }
            let a = lower(a, s);
            match f {
                Function::Sin => a.sin(),
                Function::Cos => a.cos(),
                Function::Tan => a.sin() / a.cos(),
                Function::Sqrt => a.sqrt(),
                Function::Exp => a.exp(),
                Function::Ln => a.log(),
                // Through exp, which Symbolica differentiates and the entries print as it is.
                Function::Sinh => (a.exp() - (-&a).exp()) / 2,
                Function::Cosh => (a.exp() + (-&a).exp()) / 2,
            }
        }
    }
}

/// The value of `e` where it is a finite number, with no parameter, coordinate or input in it.
fn number_value(e: &Expr) -> Option<f64> {
    let mut number = true;
    e.visit(&mut |x| {
        if matches!(x, Expr::Param(_) | Expr::Coord(_) | Expr::Input(_)) {
            number = false;
        }
    });
    if !number {
        return None;
    }
    let value = model_dsl::eval::of_parameters(e, &[]);
    value.is_finite().then_some(value)
}
