//! The check that every term of a model is defined at rest. The generator linearises about
//! q = q̇ = u = u̇ = 0, so a term must have a finite value and finite first and second
//! derivatives there, at the model's default parameter values. A term that has not (`k/z`,
//! `sqrt(z)`, `ln(z)`, `sin(z)/z`, `k/(k-k)`, `0^0`) is a model error at the term, naming the
//! operation, instead of a matrix the computer algebra silently empties or fills with infinity.
//!
//! Each term is evaluated once as a truncated Taylor polynomial of degree two in the state
//! variables, sparse, so the check costs in proportion to the term's size and the number of
//! its monomials, whatever the number of coordinates.

use std::collections::BTreeMap;

use crate::diagnostic::Diagnostic;
use crate::model::{Expr, Function, Model};
use crate::span::Span;

/// A state variable: a displacement, a velocity, an input, an input rate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
enum Var {
    Q(usize),
    V(usize),
    U(usize),
    W(usize),
}

impl Var {
    /// The rate of a displacement (q → q̇, u → u̇).
    fn rate(self) -> Var {
        match self {
            Var::Q(i) => Var::V(i),
            Var::U(i) => Var::W(i),
            other => other,
        }
    }
}

/// c + Σ a_x·x + Σ b_xy·x·y (x ≤ y): a value to second order in the motion about rest.
#[derive(Clone, Debug, Default, PartialEq)]
struct Taylor {
    constant: f64,
    linear: BTreeMap<Var, f64>,
    quadratic: BTreeMap<(Var, Var), f64>,
}

/// Why a term is not defined at rest.
#[derive(Clone, Debug, PartialEq)]
enum Undefined {
    /// A divisor that is zero at rest; `zero_over_zero` when it varies with the motion and the
    /// dividend is zero at rest too (a limit may exist), `constant` when it never varies.
    DivisionByZero {
        zero_over_zero: bool,
        constant: bool,
        divisor: String,
    },
    ZeroToTheZero,
    ZeroToNegativePower(String),
    /// x^p with x = 0 at rest and 0 < p < 2 not an integer: an infinite slope or curvature.
    FractionalPowerOfZero(String),
    NegativeToFractionalPower(String),
    SqrtOfZero(String),
    SqrtOfNegative(String),
    LogOfZero(String),
    LogOfNegative(String),
    /// A result beyond double precision.
    Overflow(String),
}

impl Undefined {
    fn describe(&self) -> (String, String) {
        match self {
            Undefined::DivisionByZero {
                zero_over_zero: true,
                divisor,
                ..
            } => (
                "0/0 at rest".into(),
                format!(
                    "`{divisor}` is zero at rest, and so is what it divides; if the term has a finite limit there, write the limit"
                ),
            ),
            Undefined::DivisionByZero {
                constant: true,
                divisor,
                ..
            } => (
                "division by zero".into(),
                format!("`{divisor}` is zero at the default parameter values"),
            ),
            Undefined::DivisionByZero { divisor, .. } => (
                "division by zero at rest".into(),
                format!("`{divisor}` is zero at rest"),
            ),
            Undefined::ZeroToTheZero => (
                "0^0 is undefined".into(),
                "a base that is zero raised to the power zero".into(),
            ),
            Undefined::ZeroToNegativePower(e) => (
                "zero to a negative power at rest".into(),
                format!("`{e}` divides by zero"),
            ),
            Undefined::FractionalPowerOfZero(e) => (
                "a fractional power of zero at rest".into(),
                format!("`{e}` has an infinite slope or curvature at rest"),
            ),
            Undefined::NegativeToFractionalPower(e) => (
                "a negative number to a fractional power".into(),
                format!("`{e}` is not real at rest"),
            ),
            Undefined::SqrtOfZero(e) => (
                "the square root of zero at rest".into(),
                format!("`{e}` has an infinite slope at rest"),
            ),
            Undefined::SqrtOfNegative(e) => (
                "the square root of a negative number".into(),
                format!("`{e}` is not real at rest"),
            ),
            Undefined::LogOfZero(e) => (
                "the logarithm of zero at rest".into(),
                format!("`{e}` is infinite at rest"),
            ),
            Undefined::LogOfNegative(e) => (
                "the logarithm of a negative number".into(),
                format!("`{e}` is not real at rest"),
            ),
            Undefined::Overflow(e) => (
                "a value beyond double precision at rest".into(),
                format!("`{e}` is infinite at the default parameter values"),
            ),
        }
    }
}

impl Taylor {
    fn constant(c: f64) -> Taylor {
        Taylor {
            constant: c,
            ..Taylor::default()
        }
    }

    fn variable(x: Var) -> Taylor {
        Taylor {
            linear: BTreeMap::from([(x, 1.0)]),
            ..Taylor::default()
        }
    }

    /// Whether it depends on the motion at all.
    fn varies(&self) -> bool {
        !self.linear.is_empty() || !self.quadratic.is_empty()
    }

    fn is_finite(&self) -> bool {
        self.constant.is_finite()
            && self.linear.values().all(|v| v.is_finite())
            && self.quadratic.values().all(|v| v.is_finite())
    }

    /// Without the monomials whose coefficient is zero (as 0·z leaves), so that `varies` means
    /// what it says.
    fn pruned(mut self) -> Taylor {
        self.linear.retain(|_, v| *v != 0.0);
        self.quadratic.retain(|_, v| *v != 0.0);
        self
    }

    fn scaled(mut self, s: f64) -> Taylor {
        self.constant *= s;
        self.linear.values_mut().for_each(|v| *v *= s);
        self.quadratic.values_mut().for_each(|v| *v *= s);
        self
    }

    fn plus(mut self, other: &Taylor, sign: f64) -> Taylor {
        self.constant += sign * other.constant;
        for (&x, &a) in &other.linear {
            *self.linear.entry(x).or_default() += sign * a;
        }
        for (&xy, &b) in &other.quadratic {
            *self.quadratic.entry(xy).or_default() += sign * b;
        }
        self.pruned()
    }

    /// The quadratic part of (Σ a_x·x)(Σ b_y·y).
    fn outer(a: &BTreeMap<Var, f64>, b: &BTreeMap<Var, f64>, into: &mut BTreeMap<(Var, Var), f64>) {
        for (&x, &ax) in a {
            for (&y, &by) in b {
                *into.entry((x.min(y), x.max(y))).or_default() += ax * by;
            }
        }
    }

    fn times(&self, other: &Taylor) -> Taylor {
        let mut out = Taylor::constant(self.constant * other.constant);
        out = out.plus(&Taylor::linear_of(self).scaled(other.constant), 1.0);
        out = out.plus(&Taylor::linear_of(other).scaled(self.constant), 1.0);
        Taylor::outer(&self.linear, &other.linear, &mut out.quadratic);
        out.pruned()
    }

    /// The part of degree one and two.
    fn linear_of(t: &Taylor) -> Taylor {
        Taylor {
            constant: 0.0,
            ..t.clone()
        }
    }

    /// f(self) from f, f′ and f″ at the value at rest.
    fn compose(&self, f0: f64, f1: f64, f2: f64) -> Taylor {
        let mut out = Taylor::constant(f0).plus(&Taylor::linear_of(self).scaled(f1), 1.0);
        let mut square = BTreeMap::new();
        Taylor::outer(&self.linear, &self.linear, &mut square);
        for (xy, v) in square {
            *out.quadratic.entry(xy).or_default() += 0.5 * f2 * v;
        }
        out.pruned()
    }

    /// d/dt of a function of displacements: q → q̇ and u → u̇ along each monomial.
    fn rate(&self) -> Taylor {
        let mut out = Taylor::default();
        for (&x, &a) in &self.linear {
            *out.linear.entry(x.rate()).or_default() += a;
        }
        for (&(x, y), &b) in &self.quadratic {
            for (p, q) in [(x.rate(), y), (x, y.rate())] {
                *out.quadratic.entry((p.min(q), p.max(q))).or_default() += b;
            }
        }
        out
    }
}

/// Evaluates `e` at rest with parameters `params` to second order in the motion.
struct Evaluator<'a> {
    model: &'a Model,
    params: &'a [f64],
}

impl Evaluator<'_> {
    fn eval(&self, e: &Expr) -> Result<Taylor, Undefined> {
        let result = match e {
            Expr::Number(n) => Taylor::constant(n.value),
            Expr::Param(i) => Taylor::constant(self.params[*i]),
            Expr::Coord(i) => Taylor::variable(Var::Q(*i)),
            Expr::Input(i) => Taylor::variable(Var::U(*i)),
            Expr::Der(a) => self.eval(a)?.rate(),
            Expr::Neg(a) => self.eval(a)?.scaled(-1.0),
            Expr::Add(a, b) => self.eval(a)?.plus(&self.eval(b)?, 1.0),
            Expr::Sub(a, b) => self.eval(a)?.plus(&self.eval(b)?, -1.0),
            Expr::Mul(a, b) => self.eval(a)?.times(&self.eval(b)?),
            Expr::Div(a, b) => {
                let (x, y) = (self.eval(a)?, self.eval(b)?);
                if y.constant == 0.0 {
                    return Err(Undefined::DivisionByZero {
                        zero_over_zero: x.constant == 0.0 && y.varies(),
                        constant: !y.varies(),
                        divisor: self.show(b),
                    });
                }
                let c = y.constant;
                x.times(&y.compose(1.0 / c, -1.0 / (c * c), 2.0 / (c * c * c)))
            }
            Expr::Pow(a, b) => self.power(e, a, b)?,
            Expr::Call(f, a) => self.call(e, *f, &self.eval(a)?)?,
        };
        if !result.is_finite() {
            return Err(Undefined::Overflow(self.show(e)));
        }
        Ok(result)
    }

    fn power(&self, e: &Expr, a: &Expr, b: &Expr) -> Result<Taylor, Undefined> {
        let (x, p) = (self.eval(a)?, self.eval(b)?);
        let x0 = x.constant;
        if p.varies() {
            // x^p = exp(p·ln x), defined at rest only for x > 0.
            if x0 <= 0.0 {
                return Err(if x0 == 0.0 {
                    Undefined::LogOfZero(self.show(e))
                } else {
                    Undefined::LogOfNegative(self.show(e))
                });
            }
            let log = x.compose(x0.ln(), 1.0 / x0, -1.0 / (x0 * x0));
            let exponent = p.times(&log);
            let v = exponent.constant.exp();
            return Ok(exponent.compose(v, v, v));
        }
        let n = p.constant;
        if x0 == 0.0 {
            if n == 0.0 {
                if x.varies() {
                    // z^0 = 1 for every z.
                    return Ok(Taylor::constant(1.0));
                }
                return Err(Undefined::ZeroToTheZero);
            }
            if n < 0.0 {
                return Err(Undefined::ZeroToNegativePower(self.show(e)));
            }
            if n.fract() != 0.0 && n < 2.0 && x.varies() {
                return Err(Undefined::FractionalPowerOfZero(self.show(e)));
            }
        }
        if x0 < 0.0 && n.fract() != 0.0 {
            return Err(Undefined::NegativeToFractionalPower(self.show(e)));
        }
        // f = x^n, f′ = n·x^(n−1), f″ = n(n−1)·x^(n−2), each zero where its factor is, so that
        // 0^(n−k) with n − k < 0 is never formed.
        let power = |k: f64| {
            if n == k {
                1.0
            } else if (k == 1.0 && n == 0.0) || (k == 2.0 && (n == 0.0 || n == 1.0)) {
                0.0
            } else {
                x0.powf(n - k)
            }
        };
        let f0 = if n == 0.0 { 1.0 } else { x0.powf(n) };
        Ok(x.compose(f0, n * power(1.0), n * (n - 1.0) * power(2.0)))
    }

    fn call(&self, e: &Expr, f: Function, x: &Taylor) -> Result<Taylor, Undefined> {
        let x0 = x.constant;
        Ok(match f {
            Function::Sin => x.compose(x0.sin(), x0.cos(), -x0.sin()),
            Function::Cos => x.compose(x0.cos(), -x0.sin(), -x0.cos()),
            Function::Tan => {
                let t = x0.tan();
                x.compose(t, 1.0 + t * t, 2.0 * t * (1.0 + t * t))
            }
            Function::Exp => x.compose(x0.exp(), x0.exp(), x0.exp()),
            Function::Sinh => x.compose(x0.sinh(), x0.cosh(), x0.sinh()),
            Function::Cosh => x.compose(x0.cosh(), x0.sinh(), x0.cosh()),
            Function::Sqrt if x0 < 0.0 => return Err(Undefined::SqrtOfNegative(self.show(e))),
            Function::Sqrt if x0 == 0.0 && x.varies() => {
                return Err(Undefined::SqrtOfZero(self.show(e)));
            }
            Function::Sqrt if x0 == 0.0 => Taylor::constant(0.0),
            Function::Sqrt => {
                let r = x0.sqrt();
                x.compose(r, 0.5 / r, -0.25 / (r * x0))
            }
            Function::Ln if x0 == 0.0 => return Err(Undefined::LogOfZero(self.show(e))),
            Function::Ln if x0 < 0.0 => return Err(Undefined::LogOfNegative(self.show(e))),
            Function::Ln => x.compose(x0.ln(), 1.0 / x0, -1.0 / (x0 * x0)),
        })
    }

    /// The expression as written with the model's names, shortened to about 60 characters.
    fn show(&self, e: &Expr) -> String {
        let mut out = String::new();
        write(e, self.model, &mut out, 0);
        if out.chars().count() > 60 {
            out = out.chars().take(57).collect::<String>() + "...";
        }
        out
    }
}

/// Writes `e` in the model language with minimal parentheses; stops early once long enough.
fn write(e: &Expr, model: &Model, out: &mut String, parent: u8) {
    if out.len() > 80 {
        return;
    }
    let binary = |out: &mut String, a: &Expr, op: &str, b: &Expr, level: u8| {
        if level < parent {
            out.push('(');
        }
        write(a, model, out, level);
        out.push_str(op);
        // The right operand of a non-associative operator binds tighter.
        write(b, model, out, level + 1);
        if level < parent {
            out.push(')');
        }
    };
    match e {
        Expr::Number(n) => out.push_str(&n.text),
        Expr::Param(i) => out.push_str(&model.params[*i].name),
        Expr::Coord(i) => out.push_str(&model.coords[*i].name),
        Expr::Input(i) => out.push_str(&model.inputs[*i].name),
        Expr::Der(a) => {
            out.push_str("der(");
            write(a, model, out, 0);
            out.push(')');
        }
        Expr::Call(f, a) => {
            out.push_str(f.name());
            out.push('(');
            write(a, model, out, 0);
            out.push(')');
        }
        Expr::Neg(a) => {
            out.push('-');
            write(a, model, out, 3);
        }
        Expr::Add(a, b) => binary(out, a, " + ", b, 1),
        Expr::Sub(a, b) => binary(out, a, " - ", b, 1),
        Expr::Mul(a, b) => binary(out, a, "*", b, 2),
        Expr::Div(a, b) => binary(out, a, "/", b, 2),
        Expr::Pow(a, b) => binary(out, a, "^", b, 4),
    }
}

/// One diagnostic per term, force, output or input position of `model` that is not defined
/// at rest at the default parameter values.
pub fn check(model: &Model) -> Vec<Diagnostic> {
    let params: Vec<f64> = model.params.iter().map(|p| p.value).collect();
    let evaluator = Evaluator {
        model,
        params: &params,
    };
    let mut problems = Vec::new();
    let mut check = |what: String, e: &Expr, span: Span| {
        if let Err(undefined) = evaluator.eval(e) {
            let (message, label) = undefined.describe();
            problems.push(
                Diagnostic::new(span, format!("{what} is not defined at rest: {message}"))
                    .with_label(label)
                    .with_note(
                        None,
                        "the model is linearised about rest (every coordinate, input and velocity zero) at the default parameter values",
                    ),
            );
        }
    };
    for energy in &model.energies {
        for term in &energy.terms {
            check(
                format!("this term of the {}", energy.kind.description()),
                &term.value,
                term.span,
            );
        }
    }
    for force in &model.forces {
        check("this force".into(), &force.value, force.span);
    }
    for output in &model.outputs {
        check(
            format!("output `{}`", output.name),
            &output.value,
            output.span,
        );
    }
    for input in &model.inputs {
        check(
            format!("the position of input `{}`", input.name),
            &input.position,
            input.span,
        );
    }
    problems
}

#[cfg(test)]
mod tests {
    use super::*;

    fn undefined(source: &str) -> Vec<String> {
        let file = format!(
            "model t \"t\"
param k = 3 \"k\"
param a = 2 \"a\"
body b \"b\"
coord z vertical of b \"z\"
coord y lateral of b \"y\"
kinetic 1/2*der(z)^2 + 1/2*der(y)^2
{source}
"
        );
        match crate::parse_model("t.lag", &file) {
            Ok(_) => Vec::new(),
            Err(d) => d.items.iter().map(|d| d.message.clone()).collect(),
        }
    }

    #[test]
    fn undefined_terms_are_named() {
        let cases = [
            ("spring k/z", "division by zero at rest"),
            ("spring k*sin(z)/z*y^2", "0/0 at rest"),
            ("spring k/(k-k)*y^2", "division by zero"),
            ("spring k*0^0*y^2", "0^0 is undefined"),
            ("spring sqrt(z)", "the square root of zero at rest"),
            ("spring ln(z)", "the logarithm of zero at rest"),
            ("spring k*z^0.5", "a fractional power of zero at rest"),
            ("spring z^-1", "zero to a negative power at rest"),
            (
                "spring (z - a)^0.5",
                "a negative number to a fractional power",
            ),
            ("spring sqrt(z - a)", "the square root of a negative number"),
            (
                "spring 1e300*1e300*y^2",
                "a value beyond double precision at rest",
            ),
            (
                "spring a^4294967298*y^2",
                "a value beyond double precision at rest",
            ),
        ];
        for (line, expected) in cases {
            let messages = undefined(line);
            assert!(
                messages.len() == 1 && messages[0].contains(expected),
                "{line}: {messages:?}"
            );
        }
    }

    #[test]
    fn smooth_terms_pass() {
        for line in [
            "spring 1/2*k*(z - y)^2 + k*cos(z)*y^2 + k*sqrt(a + z)*y^2 + k*ln(a + z)*y^2",
            "spring k*z^3 + k*z^2 + k*z^1 + k*z^0 + a^0.5*z^2 + 0^2*y^2 + k*sqrt(0)*z^2",
            "spring 1/2*k*(z - 0.5*sin(y))^2 + k*exp(y)*z^2 + k*tan(y)^2 + k*(a + z)^y",
        ] {
            assert_eq!(undefined(line), Vec::<String>::new(), "{line}");
        }
    }

    #[test]
    fn the_expansion_is_exact_to_second_order() {
        // sqrt(a + z) = √a + z/(2√a) − z²/(8a^{3/2}); der(z·y) = ż·y + z·ẏ.
        let file = "model t \"t\"
param a = 4 \"a\"
body b \"b\"
coord z vertical of b \"z\"
coord y lateral of b \"y\"
kinetic sqrt(a + z) + der(z*y)
";
        let model = crate::parse_model("t.lag", file).unwrap();
        let params = [4.0];
        let e = Evaluator {
            model: &model,
            params: &params,
        };
        let t = e.eval(&model.energies[0].value).unwrap();
        assert_eq!(t.constant, 2.0);
        assert_eq!(t.linear, BTreeMap::from([(Var::Q(0), 0.25)]));
        assert_eq!(
            t.quadratic,
            BTreeMap::from([
                ((Var::Q(0), Var::Q(0)), -1.0 / 64.0),
                ((Var::Q(0), Var::V(1)), 1.0),
                ((Var::Q(1), Var::V(0)), 1.0),
            ])
        );
    }
}
