//! Numeric evaluation of resolved expressions over any [`Scalar`]: `f64`, dual numbers, and
//! duals of duals (hyper-dual numbers), which give exact first and second derivatives without
//! computer algebra. `der(e)` is evaluated as the tangent of `e` along the velocities.

use std::ops::{Add, Div, Mul, Neg, Sub};

use crate::model::{Expr, Function};

/// Numbers the evaluator can compute with.
pub trait Scalar:
    Clone
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    fn constant(v: f64) -> Self;
    /// The real part (the value without any derivative parts).
    fn real(&self) -> f64;
    fn sin(&self) -> Self;
    fn cos(&self) -> Self;
    fn sqrt(&self) -> Self;
    fn exp(&self) -> Self;
    fn ln(&self) -> Self;

    fn tan(&self) -> Self {
        self.sin() / self.cos()
    }
    fn sinh(&self) -> Self;
    fn cosh(&self) -> Self;
}

impl Scalar for f64 {
    fn constant(v: f64) -> f64 {
        v
    }
    fn real(&self) -> f64 {
        *self
    }
    fn sin(&self) -> f64 {
        f64::sin(*self)
    }
    fn cos(&self) -> f64 {
        f64::cos(*self)
    }
    fn sqrt(&self) -> f64 {
        f64::sqrt(*self)
    }
    fn exp(&self) -> f64 {
        f64::exp(*self)
    }
    fn ln(&self) -> f64 {
        f64::ln(*self)
    }
    fn sinh(&self) -> f64 {
        f64::sinh(*self)
    }
    fn cosh(&self) -> f64 {
        f64::cosh(*self)
    }
}

/// A dual number `re + eps·ε` with `ε² = 0`: `f(x + ε) = f(x) + f'(x)·ε`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual<T> {
    pub re: T,
    pub eps: T,
}

impl<T: Scalar> Dual<T> {
    pub fn new(re: T, eps: T) -> Dual<T> {
        Dual { re, eps }
    }

    /// A value that does not vary.
    pub fn fixed(re: T) -> Dual<T> {
        Dual {
            re,
            eps: T::constant(0.0),
        }
    }
}

impl<T: Scalar> Add for Dual<T> {
    type Output = Dual<T>;
    fn add(self, o: Dual<T>) -> Dual<T> {
        Dual::new(self.re + o.re, self.eps + o.eps)
    }
}

impl<T: Scalar> Sub for Dual<T> {
    type Output = Dual<T>;
    fn sub(self, o: Dual<T>) -> Dual<T> {
        Dual::new(self.re - o.re, self.eps - o.eps)
    }
}

impl<T: Scalar> Mul for Dual<T> {
    type Output = Dual<T>;
    fn mul(self, o: Dual<T>) -> Dual<T> {
        Dual::new(
            self.re.clone() * o.re.clone(),
            self.re * o.eps + self.eps * o.re,
        )
    }
}

impl<T: Scalar> Div for Dual<T> {
    type Output = Dual<T>;
    fn div(self, o: Dual<T>) -> Dual<T> {
        let re = self.re.clone() / o.re.clone();
        let eps = (self.eps - re.clone() * o.eps) / o.re;
        Dual::new(re, eps)
    }
}

impl<T: Scalar> Neg for Dual<T> {
    type Output = Dual<T>;
    fn neg(self) -> Dual<T> {
        Dual::new(-self.re, -self.eps)
    }
}

impl<T: Scalar> Scalar for Dual<T> {
    fn constant(v: f64) -> Dual<T> {
        Dual::fixed(T::constant(v))
    }
    fn real(&self) -> f64 {
        self.re.real()
    }
    fn sin(&self) -> Dual<T> {
        Dual::new(self.re.sin(), self.eps.clone() * self.re.cos())
    }
    fn cos(&self) -> Dual<T> {
        Dual::new(self.re.cos(), -(self.eps.clone() * self.re.sin()))
    }
    fn sqrt(&self) -> Dual<T> {
        let s = self.re.sqrt();
        Dual::new(s.clone(), self.eps.clone() / (T::constant(2.0) * s))
    }
    fn exp(&self) -> Dual<T> {
        let e = self.re.exp();
        Dual::new(e.clone(), self.eps.clone() * e)
    }
    fn ln(&self) -> Dual<T> {
        Dual::new(self.re.ln(), self.eps.clone() / self.re.clone())
    }
    fn sinh(&self) -> Dual<T> {
        Dual::new(self.re.sinh(), self.eps.clone() * self.re.cosh())
    }
    fn cosh(&self) -> Dual<T> {
        Dual::new(self.re.cosh(), self.eps.clone() * self.re.sinh())
    }
}

/// Values of everything an expression may refer to.
pub struct State<'a, N> {
    pub params: &'a [N],
    /// Coordinate displacements q.
    pub q: &'a [N],
    /// Coordinate velocities q̇.
    pub v: &'a [N],
    /// Input displacements u.
    pub u: &'a [N],
    /// Input rates u̇.
    pub w: &'a [N],
}

/// The value at `params` (SI) of an expression of parameters alone, such as a position or a
/// body's place, which the resolver has checked to hold no coordinate, input or rate.
pub fn of_parameters(e: &Expr, params: &[f64]) -> f64 {
    let state = State {
        params,
        q: &[],
        v: &[],
        u: &[],
        w: &[],
    };
    eval::<f64>(e, &state)
}

/// Evaluates `e`; `der(x)` is the rate of `x` along (q̇, u̇).
pub fn eval<N: Scalar>(e: &Expr, s: &State<'_, N>) -> N {
    match e {
        Expr::Der(inner) => {
            let lift = |xs: &[N], rates: &[N]| -> Vec<Dual<N>> {
                xs.iter()
                    .zip(rates)
                    .map(|(x, r)| Dual::new(x.clone(), r.clone()))
                    .collect()
            };
            let params: Vec<Dual<N>> = s.params.iter().cloned().map(Dual::fixed).collect();
            let q = lift(s.q, s.v);
            let u = lift(s.u, s.w);
            let zeros: Vec<Dual<N>> = Vec::new();
            let lifted = State {
                params: &params,
                q: &q,
                v: &zeros,
                u: &u,
                w: &zeros,
            };
            plain(inner, &lifted).eps
        }
        _ => walk(e, s, eval),
    }
}

/// Evaluates an expression that holds no `der` (the body of a `der`).
fn plain<N: Scalar>(e: &Expr, s: &State<'_, N>) -> N {
    match e {
        // Resolution rejects nested `der`, so this is never reached for a resolved model.
        Expr::Der(_) => N::constant(f64::NAN),
        _ => walk(e, s, plain),
    }
}

/// One step of evaluation; `rec` evaluates children.
fn walk<N: Scalar>(e: &Expr, s: &State<'_, N>, rec: fn(&Expr, &State<'_, N>) -> N) -> N {
    match e {
        Expr::Number(n) => N::constant(n.value),
        Expr::Param(i) => s.params[*i].clone(),
        Expr::Coord(i) => s.q[*i].clone(),
        Expr::Input(i) => s.u[*i].clone(),
        Expr::Der(_) => rec(e, s),
        Expr::Neg(a) => -rec(a, s),
        Expr::Add(a, b) => rec(a, s) + rec(b, s),
        Expr::Sub(a, b) => rec(a, s) - rec(b, s),
        Expr::Mul(a, b) => rec(a, s) * rec(b, s),
        Expr::Div(a, b) => rec(a, s) / rec(b, s),
        Expr::Pow(a, b) => {
            let base = rec(a, s);
            match integer_exponent(b) {
                Some(n) => powi(base, n),
                None => (rec(b, s) * base.ln()).exp(),
            }
        }
        Expr::Call(f, a) => {
            let x = rec(a, s);
            match f {
                Function::Sin => x.sin(),
                Function::Cos => x.cos(),
                Function::Tan => x.tan(),
                Function::Sqrt => x.sqrt(),
                Function::Exp => x.exp(),
                Function::Ln => x.ln(),
                Function::Sinh => x.sinh(),
                Function::Cosh => x.cosh(),
            }
        }
    }
}

/// A literal integer exponent (possibly negated), evaluated by repeated products so it is
/// exact and defined at zero.
fn integer_exponent(e: &Expr) -> Option<i32> {
    match e {
        Expr::Number(n) if n.value.fract() == 0.0 && n.value.abs() <= 64.0 => Some(n.value as i32),
        Expr::Neg(inner) => integer_exponent(inner).map(|n| -n),
        _ => None,
    }
}

fn powi<N: Scalar>(x: N, n: i32) -> N {
    let mut result = N::constant(1.0);
    for _ in 0..n.unsigned_abs() {
        result = result * x.clone();
    }
    if n < 0 {
        N::constant(1.0) / result
    } else {
        result
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Number;
    use std::sync::Arc;

    fn num(v: f64) -> Arc<Expr> {
        Arc::new(Expr::Number(Number {
            value: v,
            text: v.to_string(),
        }))
    }

    #[test]
    fn der_is_the_chain_rule_along_the_velocities() {
        // der(q0^2 * cos(q1)) = 2 q0 v0 cos(q1) - q0^2 sin(q1) v1
        let e = Expr::Der(Arc::new(Expr::Mul(
            Arc::new(Expr::Pow(Arc::new(Expr::Coord(0)), num(2.0))),
            Arc::new(Expr::Call(Function::Cos, Arc::new(Expr::Coord(1)))),
        )));
        let (q0, q1, v0, v1) = (0.3, 0.7, 1.1, -0.4);
        let s = State {
            params: &[],
            q: &[q0, q1],
            v: &[v0, v1],
            u: &[],
            w: &[],
        };
        let expected = 2.0 * q0 * v0 * q1.cos() - q0 * q0 * q1.sin() * v1;
        assert!((eval(&e, &s) - expected).abs() < 1e-14);
    }

    #[test]
    fn hyper_duals_give_exact_second_derivatives() {
        // d²/dx² of sin(x)·x³ at x = 0.5
        let x = 0.5_f64;
        let hx = Dual::new(Dual::new(x, 1.0), Dual::new(1.0, 0.0));
        let f = |x: Dual<Dual<f64>>| x.sin() * x * x * x;
        let d2 = f(hx).eps.eps;
        let expected = -x.sin() * x.powi(3) + 6.0 * x.cos() * x * x + 6.0 * x * x.sin();
        assert!((d2 - expected).abs() < 1e-13, "{d2} vs {expected}");
    }
}
