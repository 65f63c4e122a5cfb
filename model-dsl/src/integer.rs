//! Integer expressions of loop variables and constants, as name templates (`z1_{c+1}`) and
//! range bounds (`1..=coaches-1`) take them: integers, names, `+`, `-`, `*` and parentheses.
//! They are evaluated while a file is resolved, with the loop variables of the moment.

use std::fmt;

/// An integer expression.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum IntExpr {
    Literal(i64),
    /// A loop variable, a helper's integer argument or a `const`.
    Name(String),
    Neg(Box<IntExpr>),
    Add(Box<IntExpr>, Box<IntExpr>),
    Sub(Box<IntExpr>, Box<IntExpr>),
    Mul(Box<IntExpr>, Box<IntExpr>),
}

/// Why an integer expression has no value.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum IntError {
    /// A name that is no integer here.
    Unknown(String),
    /// A result beyond ±2⁶³.
    Overflow,
}

impl IntExpr {
    /// Parses the text of a template part, such as `c+1` or `2*(k-1)`; `None` if it is not one.
    pub fn parse(text: &str) -> Option<IntExpr> {
        let mut p = TextParser {
            chars: text.chars().collect(),
            at: 0,
        };
        let e = p.sum()?;
        (p.at == p.chars.len()).then_some(e)
    }

    /// The value, with `lookup` giving the integer value of each name.
    pub fn eval(&self, lookup: &impl Fn(&str) -> Option<i64>) -> Result<i64, IntError> {
        let two = |a: &IntExpr, b: &IntExpr| Ok::<_, IntError>((a.eval(lookup)?, b.eval(lookup)?));
        match self {
            IntExpr::Literal(i) => Ok(*i),
            IntExpr::Name(n) => lookup(n).ok_or_else(|| IntError::Unknown(n.clone())),
            IntExpr::Neg(a) => a.eval(lookup)?.checked_neg().ok_or(IntError::Overflow),
            IntExpr::Add(a, b) => {
                let (x, y) = two(a, b)?;
                x.checked_add(y).ok_or(IntError::Overflow)
            }
            IntExpr::Sub(a, b) => {
                let (x, y) = two(a, b)?;
                x.checked_sub(y).ok_or(IntError::Overflow)
            }
            IntExpr::Mul(a, b) => {
                let (x, y) = two(a, b)?;
                x.checked_mul(y).ok_or(IntError::Overflow)
            }
        }
    }

    /// The name, if the expression is a single name (which may then also stand for a string
    /// loop value in a template).
    pub fn as_name(&self) -> Option<&str> {
        match self {
            IntExpr::Name(n) => Some(n),
            _ => None,
        }
    }
}

impl fmt::Display for IntExpr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IntExpr::Literal(i) => write!(f, "{i}"),
            IntExpr::Name(n) => write!(f, "{n}"),
            IntExpr::Neg(a) => write!(f, "-({a})"),
            IntExpr::Add(a, b) => write!(f, "({a}+{b})"),
            IntExpr::Sub(a, b) => write!(f, "({a}-{b})"),
            IntExpr::Mul(a, b) => write!(f, "{a}*{b}"),
        }
    }
}

/// A recursive-descent parser over the characters of a template part.
struct TextParser {
    chars: Vec<char>,
    at: usize,
}

impl TextParser {
    fn peek(&self) -> Option<char> {
        self.chars.get(self.at).copied()
    }

    fn sum(&mut self) -> Option<IntExpr> {
        let mut e = self.product()?;
        while let Some(op @ ('+' | '-')) = self.peek() {
            self.at += 1;
            let rhs = Box::new(self.product()?);
            e = if op == '+' {
                IntExpr::Add(Box::new(e), rhs)
            } else {
                IntExpr::Sub(Box::new(e), rhs)
            };
        }
        Some(e)
    }

    fn product(&mut self) -> Option<IntExpr> {
        let mut e = self.factor()?;
        while self.peek() == Some('*') {
            self.at += 1;
            e = IntExpr::Mul(Box::new(e), Box::new(self.factor()?));
        }
        Some(e)
    }

    fn factor(&mut self) -> Option<IntExpr> {
        match self.peek()? {
            '-' => {
                self.at += 1;
                Some(IntExpr::Neg(Box::new(self.factor()?)))
            }
            '(' => {
                self.at += 1;
                let e = self.sum()?;
                (self.peek() == Some(')')).then(|| self.at += 1)?;
                Some(e)
            }
            c if c.is_ascii_digit() => {
                let start = self.at;
                while self.peek().is_some_and(|c| c.is_ascii_digit()) {
                    self.at += 1;
                }
                let text: String = self.chars[start..self.at].iter().collect();
                text.parse().ok().map(IntExpr::Literal)
            }
            c if c.is_ascii_alphabetic() || c == '_' => {
                let start = self.at;
                while self
                    .peek()
                    .is_some_and(|c| c.is_ascii_alphanumeric() || c == '_')
                {
                    self.at += 1;
                }
                Some(IntExpr::Name(self.chars[start..self.at].iter().collect()))
            }
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn value(text: &str) -> Result<i64, IntError> {
        let lookup = |n: &str| match n {
            "c" => Some(3),
            "coaches" => Some(16),
            _ => None,
        };
        IntExpr::parse(text).expect("parses").eval(&lookup)
    }

    #[test]
    fn template_parts_evaluate() {
        assert_eq!(value("c+1"), Ok(4));
        assert_eq!(value("2*(c-1)"), Ok(4));
        assert_eq!(value("coaches-c*2"), Ok(10));
        assert_eq!(value("-c+10"), Ok(7));
        assert_eq!(value("k"), Err(IntError::Unknown("k".into())));
        assert_eq!(value("9223372036854775807+1"), Err(IntError::Overflow));
        for bad in ["", "c+", "(c", "c c", "c/2", "1.5", "c)"] {
            assert_eq!(IntExpr::parse(bad), None, "{bad}");
        }
        assert_eq!(IntExpr::parse("k").unwrap().as_name(), Some("k"));
    }
}
