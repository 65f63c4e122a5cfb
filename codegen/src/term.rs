//! Matrix entries as plain expression trees of the model parameters, detached from Symbolica:
//! canonically ordered (so output is deterministic), evaluable, printable as readable maths and
//! as Rust.

use std::cmp::Ordering;
use std::fmt::{self, Write as _};

use symbolica::domains::InternalOrdering;
use symbolica::domains::rational::Rational;

/// Elementary functions that can remain in a linearised entry (of parameters only).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Func {
    Sin,
    Cos,
    Exp,
    Log,
}

impl Func {
    pub fn name(self) -> &'static str {
        match self {
            Func::Sin => "sin",
            Func::Cos => "cos",
            Func::Exp => "exp",
            Func::Log => "ln",
        }
    }
}

/// An exact rational number, as Symbolica holds it: numerator and denominator of any size.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Number(Rational);

impl Number {
    pub fn new(value: Rational) -> Number {
        Number(value)
    }

    pub fn integer(value: i64) -> Number {
        Number(Rational::new(value, 1))
    }

    /// The nearest `f64`; infinite when the number is beyond the range of `f64`.
    pub fn value(&self) -> f64 {
        self.0.to_f64()
    }

    pub fn is_negative(&self) -> bool {
        self.0.is_negative()
    }

    pub fn is_integer(&self) -> bool {
        self.0.is_integer()
    }

    pub fn is_one(&self) -> bool {
        self.0.is_one()
    }

    pub fn neg(&self) -> Number {
        Number(self.0.neg())
    }

    pub fn abs(&self) -> Number {
        Number(self.0.abs())
    }

    /// 1/x.
    pub fn inverse(&self) -> Number {
        Number(self.0.inv())
    }

    /// The number as an `i32`, when it is an integer in its range.
    pub fn as_i32(&self) -> Option<i32> {
        if !self.is_integer() {
            return None;
        }
        self.0
            .numerator()
            .to_i64()
            .and_then(|i| i32::try_from(i).ok())
    }

    /// Whether the number is p/q for the given small integers.
    pub fn equals(&self, p: i64, q: i64) -> bool {
        self.0 == Rational::new(p, q)
    }

    pub fn numerator(&self) -> Number {
        Number(self.0.numerator().to_rational())
    }

    pub fn denominator(&self) -> Number {
        Number(self.0.denominator().to_rational())
    }
}

impl PartialOrd for Number {
    fn partial_cmp(&self, other: &Number) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Number {
    /// Symbolica's own canonical order: any fixed total order makes the output deterministic.
    fn cmp(&self, other: &Number) -> Ordering {
        self.0.internal_cmp(&other.0)
    }
}

impl fmt::Display for Number {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.0)
    }
}

/// An entry of a generated matrix: an expression of the parameters.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Term {
    Num(Number),
    /// Index into the model's parameters.
    Param(usize),
    Add(Vec<Term>),
    Mul(Vec<Term>),
    Pow(Box<Term>, Box<Term>),
    Fun(Func, Box<Term>),
}

impl Term {
    /// Evaluates at the given parameter values.
    pub fn eval(&self, params: &[f64]) -> f64 {
        match self {
            Term::Num(r) => r.value(),
            Term::Param(i) => params[*i],
            Term::Add(ts) => ts.iter().map(|t| t.eval(params)).sum(),
            Term::Mul(ts) => ts.iter().map(|t| t.eval(params)).product(),
            Term::Pow(b, e) => {
                let b = b.eval(params);
                match &**e {
                    Term::Num(r) if r.as_i32().is_some() => b.powi(r.as_i32().unwrap_or(1)),
                    Term::Num(r) if r.equals(1, 2) => b.sqrt(),
                    e => b.powf(e.eval(params)),
                }
            }
            Term::Fun(f, a) => {
                let a = a.eval(params);
                match f {
                    Func::Sin => a.sin(),
                    Func::Cos => a.cos(),
                    Func::Exp => a.exp(),
                    Func::Log => a.ln(),
                }
            }
        }
    }

    /// Sorts the children of every sum and product so equal entries print alike.
    pub fn canonical(self) -> Term {
        match self {
            Term::Add(ts) => {
                let mut ts: Vec<Term> = ts.into_iter().map(Term::canonical).collect();
                ts.sort();
                Term::Add(ts)
            }
            Term::Mul(ts) => {
                let mut ts: Vec<Term> = ts.into_iter().map(Term::canonical).collect();
                ts.sort();
                Term::Mul(ts)
            }
            Term::Pow(b, e) => Term::Pow(Box::new(b.canonical()), Box::new(e.canonical())),
            Term::Fun(f, a) => Term::Fun(f, Box::new(a.canonical())),
            t => t,
        }
    }

    /// The entry as readable maths with parameter names, e.g. `2*k_bbf_z*t_b^2 + k_cb_z`.
    pub fn display(&self, names: &[String]) -> String {
        let mut out = String::new();
        write_sum(self, names, &mut out);
        out
    }
}

fn write_sum(t: &Term, names: &[String], out: &mut String) {
    match t {
        Term::Add(ts) => {
            for (k, term) in ts.iter().enumerate() {
                let mut s = String::new();
                write_product(term, names, &mut s);
                match (k, s.strip_prefix('-')) {
                    (0, _) => out.push_str(&s),
                    (_, Some(rest)) => {
                        out.push_str(" - ");
                        out.push_str(rest);
                    }
                    (_, None) => {
                        out.push_str(" + ");
                        out.push_str(&s);
                    }
                }
            }
        }
        _ => write_product(t, names, out),
    }
}

/// Writes a product as `[-]a*b/(c*d)`: factors with negative integer powers go below the line.
fn write_product(t: &Term, names: &[String], out: &mut String) {
    let factors: Vec<&Term> = match t {
        Term::Mul(ts) => ts.iter().collect(),
        other => vec![other],
    };
    let mut negative = false;
    let mut numerator = Vec::new();
    let mut denominator = Vec::new();
    for f in factors {
        match f {
            Term::Num(r) => {
                if r.is_negative() {
                    negative = !negative;
                }
                let (num, den) = (r.numerator().abs(), r.denominator());
                if !num.is_one() {
                    numerator.push(num.to_string());
                }
                if !den.is_one() {
                    denominator.push(den.to_string());
                }
            }
            Term::Pow(b, e) if matches!(&**e, Term::Num(r) if r.is_negative()) => {
                let flipped = match &**e {
                    Term::Num(r) if r.equals(-1, 1) => (**b).clone(),
                    Term::Num(r) => Term::Pow(b.clone(), Box::new(Term::Num(r.neg()))),
                    _ => (**b).clone(),
                };
                denominator.push(atom_text(&flipped, names));
            }
            other => numerator.push(atom_text(other, names)),
        }
    }
    if negative {
        out.push('-');
    }
    if numerator.is_empty() {
        out.push('1');
    } else {
        out.push_str(&numerator.join("*"));
    }
    match denominator.len() {
        0 => {}
        1 => {
            let _ = write!(out, "/{}", denominator[0]);
        }
        _ => {
            let _ = write!(out, "/({})", denominator.join("*"));
        }
    }
}

/// A factor: parenthesised unless it is a name, a number, a function call or a power.
fn atom_text(t: &Term, names: &[String]) -> String {
    match t {
        Term::Param(i) => names[*i].clone(),
        Term::Num(r) if r.is_integer() && !r.is_negative() => r.to_string(),
        Term::Fun(f, a) => format!("{}({})", f.name(), a.display(names)),
        Term::Pow(b, e) => {
            if let Term::Num(r) = &**e
                && r.equals(1, 2)
            {
                return format!("sqrt({})", b.display(names));
            }
            let base = atom_text(b, names);
            let exp = match &**e {
                Term::Num(r) if r.is_integer() && !r.is_negative() => r.to_string(),
                other => format!("({})", other.display(names)),
            };
            format!("{base}^{exp}")
        }
        other => format!("({})", other.display(names)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn n(num: i64, den: i64) -> Term {
        Term::Num(Number::new(Rational::new(num, den)))
    }

    #[test]
    fn numbers_of_any_size_stay_exact() {
        let big = Number::new(Rational::new(
            symbolica::domains::integer::Integer::new(10).pow(40),
            1.into(),
        ));
        assert_eq!(big.to_string(), format!("1{}", "0".repeat(40)));
        assert_eq!(big.as_i32(), None);
        assert!((big.value() - 1e40).abs() <= 1e25);
        assert_eq!(Number::integer(-7).as_i32(), Some(-7));
        let half = Number::new(Rational::new(-1, 2));
        assert!(half.equals(-1, 2) && half.is_negative() && !half.is_integer());
        assert_eq!(half.denominator().to_string(), "2");
    }

    #[test]
    fn entries_print_as_readable_maths() {
        let names = vec!["k".to_string(), "t_b".to_string(), "m".to_string()];
        let t = Term::Add(vec![
            Term::Mul(vec![
                n(2, 1),
                Term::Param(0),
                Term::Pow(Box::new(Term::Param(1)), Box::new(n(2, 1))),
            ]),
            Term::Mul(vec![
                n(-1, 2),
                Term::Param(2),
                Term::Pow(Box::new(Term::Param(0)), Box::new(n(-1, 1))),
            ]),
        ]);
        assert_eq!(t.display(&names), "2*k*t_b^2 - m/(2*k)");
        let v = t.eval(&[3.0, 0.5, 4.0]);
        assert!((v - (2.0 * 3.0 * 0.25 - 4.0 / 6.0)).abs() < 1e-15);
    }
}
