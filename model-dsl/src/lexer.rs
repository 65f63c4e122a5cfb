//! The lexer: model text to tokens with byte spans. Names may carry `{…}` parts (`y{k}`,
//! `z1_{c+1}`, written without spaces): integer expressions of loop variables and constants
//! that loops fill in. Comments run from `//` to the end of the
//! line. Bad characters become diagnostics and are skipped, so lexing always finishes.

use crate::diagnostic::Diagnostic;
use crate::integer::IntExpr;
use crate::span::Span;

/// A piece of a name: literal text, or a template part to substitute (`{k}`, `{c+1}`): its text,
/// an [`IntExpr`](crate::integer::IntExpr), or the name of a string loop variable.
#[derive(Clone, Debug, PartialEq)]
pub enum NamePart {
    Text(String),
    Var(String, Span),
}

#[derive(Clone, Debug, PartialEq)]
pub enum TokenKind {
    /// An identifier or keyword, possibly templated.
    Name(Vec<NamePart>),
    /// A number literal with its text (kept for exact rational conversion).
    Number(f64, String),
    /// A string literal, escapes resolved.
    Str(String),
    LParen,
    RParen,
    LBracket,
    RBracket,
    LBrace,
    RBrace,
    Comma,
    Eq,
    Plus,
    Minus,
    Star,
    Slash,
    Caret,
    /// `..=`, an inclusive integer range.
    DotDotEq,
    Eof,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Token {
    pub kind: TokenKind,
    pub span: Span,
}

impl Token {
    /// The plain identifier text, if this is a name without template parts.
    pub fn plain_name(&self) -> Option<&str> {
        match &self.kind {
            TokenKind::Name(parts) => match parts.as_slice() {
                [NamePart::Text(t)] => Some(t),
                _ => None,
            },
            _ => None,
        }
    }
}

/// A readable description of a token for "expected X, found Y" messages.
pub fn describe(kind: &TokenKind) -> String {
    match kind {
        TokenKind::Name(parts) => {
            let text: String = parts
                .iter()
                .map(|p| match p {
                    NamePart::Text(t) => t.clone(),
                    NamePart::Var(v, _) => format!("{{{v}}}"),
                })
                .collect();
            format!("`{text}`")
        }
        TokenKind::Number(_, text) => format!("number `{text}`"),
        TokenKind::Str(_) => "a string".to_string(),
        TokenKind::LParen => "`(`".into(),
        TokenKind::RParen => "`)`".into(),
        TokenKind::LBracket => "`[`".into(),
        TokenKind::RBracket => "`]`".into(),
        TokenKind::LBrace => "`{`".into(),
        TokenKind::RBrace => "`}`".into(),
        TokenKind::Comma => "`,`".into(),
        TokenKind::Eq => "`=`".into(),
        TokenKind::Plus => "`+`".into(),
        TokenKind::Minus => "`-`".into(),
        TokenKind::Star => "`*`".into(),
        TokenKind::Slash => "`/`".into(),
        TokenKind::Caret => "`^`".into(),
        TokenKind::DotDotEq => "`..=`".into(),
        TokenKind::Eof => "the end of the file".into(),
    }
}

fn is_name_start(c: char) -> bool {
    c.is_ascii_alphabetic() || c == '_'
}

fn is_name_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// Splits `source` into tokens, ending with `Eof`; problems are pushed to `diagnostics`.
pub fn lex(source: &str, diagnostics: &mut Vec<Diagnostic>) -> Vec<Token> {
    let bytes = source.as_bytes();
    let mut tokens = Vec::new();
    // A UTF-8 byte-order mark, as some editors write, is not part of the model.
    let mut i = if source.starts_with('\u{feff}') { 3 } else { 0 };
    while i < source.len() {
        let c = source[i..].chars().next().unwrap_or('\0');
        let start = i;
        if c.is_whitespace() {
            i += c.len_utf8();
            continue;
        }
        if source[i..].starts_with("//") {
            i = source[i..].find('\n').map_or(source.len(), |n| i + n);
            continue;
        }
        // A power written as in Python or Fortran: one error that says how to write it, with
        // the tokens of `^` so that the rest of the file reads on.
        if source[i..].starts_with("**") {
            diagnostics.push(
                Diagnostic::new(Span::new(start, start + 2), "`**` is not an operator here")
                    .with_label("write a power with `^`: `x^2`"),
            );
            i += 2;
            tokens.push(Token {
                kind: TokenKind::Caret,
                span: Span::new(start, i),
            });
            continue;
        }
        let single = match c {
            '(' => Some(TokenKind::LParen),
            ')' => Some(TokenKind::RParen),
            '[' => Some(TokenKind::LBracket),
            ']' => Some(TokenKind::RBracket),
            '{' => Some(TokenKind::LBrace),
            '}' => Some(TokenKind::RBrace),
            ',' => Some(TokenKind::Comma),
            '=' => Some(TokenKind::Eq),
            '+' => Some(TokenKind::Plus),
            '-' => Some(TokenKind::Minus),
            '*' => Some(TokenKind::Star),
            '/' => Some(TokenKind::Slash),
            '^' => Some(TokenKind::Caret),
            _ => None,
        };
        if let Some(kind) = single {
            i += 1;
            tokens.push(Token {
                kind,
                span: Span::new(start, i),
            });
            continue;
        }
        if source[i..].starts_with("..=") {
            i += 3;
            tokens.push(Token {
                kind: TokenKind::DotDotEq,
                span: Span::new(start, i),
            });
            continue;
        }
        // Rust's half-open range: one error that says the ranges here include their end, with
        // the token of `..=` so that the loop and its body read on.
        if source[i..].starts_with("..") {
            diagnostics.push(
                Diagnostic::new(Span::new(start, start + 2), "`..` is not a range here")
                    .with_label("a range includes both its ends: write `1..=2` for 1 and 2"),
            );
            i += 2;
            tokens.push(Token {
                kind: TokenKind::DotDotEq,
                span: Span::new(start, i),
            });
            continue;
        }
        if c.is_ascii_digit() || (c == '.' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit)) {
            i = lex_number(source, i);
            let text = &source[start..i];
            let span = Span::new(start, i);
            let refused = match text.parse::<f64>() {
                _ if exact_digits(text) > MAX_LITERAL_DIGITS => Some(
                    Diagnostic::new(span, format!("number `{text}` is too long")).with_label(
                        format!(
                            "its exact value needs more than {MAX_LITERAL_DIGITS} digits; write at most about 1e300"
                        ),
                    ),
                ),
                Ok(v) if v.is_finite() => {
                    tokens.push(Token {
                        kind: TokenKind::Number(v, text.to_string()),
                        span,
                    });
                    None
                }
                _ => Some(
                    Diagnostic::new(span, format!("number `{text}` is too large"))
                        .with_label("beyond the range of double precision (about 1.8e308)"),
                ),
            };
            if let Some(d) = refused {
                diagnostics.push(d);
                // A stand-in, so that the parser goes on without errors of its own here.
                tokens.push(Token {
                    kind: TokenKind::Number(0.0, "0".into()),
                    span,
                });
            }
            continue;
        }
        if is_name_start(c) {
            let (parts, end) = lex_name(source, i, diagnostics);
            i = end;
            tokens.push(Token {
                kind: TokenKind::Name(parts),
                span: Span::new(start, i),
            });
            continue;
        }
        if c == '"' {
            let (text, end, closed) = lex_string(source, i);
            i = end;
            if !closed {
                diagnostics.push(
                    Diagnostic::new(Span::new(start, start + 1), "unterminated string")
                        .with_label("this string has no closing `\"` on its line"),
                );
            }
            tokens.push(Token {
                kind: TokenKind::Str(text),
                span: Span::new(start, i),
            });
            continue;
        }
        i += c.len_utf8();
        diagnostics.push(
            Diagnostic::new(Span::new(start, i), format!("unexpected character `{c}`"))
                .with_label("not part of the model language"),
        );
    }
    tokens.push(Token {
        kind: TokenKind::Eof,
        span: Span::new(source.len(), source.len()),
    });
    tokens
}

/// Most decimal digits the exact fraction of a number literal may have (numerator or
/// denominator): enough for any value a double holds, and a guard against `0e999999999`.
pub const MAX_LITERAL_DIGITS: u64 = 700;

/// The digits of the larger of numerator and denominator of a literal's exact fraction
/// (`1.5e3` = 1500/1: 4; `2.5e-2` = 25/1000: 4), saturating.
fn exact_digits(text: &str) -> u64 {
    let text = text.to_ascii_lowercase();
    let (mantissa, exponent) = match text.split_once('e') {
        Some((m, e)) => {
            let (negative, digits) = match e.strip_prefix('-') {
                Some(d) => (true, d),
                None => (false, e.strip_prefix('+').unwrap_or(e)),
            };
            // Saturates: an exponent of more than 18 digits is too long either way.
            let magnitude = digits.parse::<i64>().unwrap_or(i64::MAX);
            (m, if negative { -magnitude } else { magnitude })
        }
        None => (text.as_str(), 0),
    };
    let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    if !int.chars().chain(frac.chars()).any(|c| c != '0') {
        return 1;
    }
    let digits = (int.len() + frac.len()) as i64;
    let scale = exponent.saturating_sub(frac.len() as i64);
    let numerator = digits.saturating_add(scale.max(0));
    let denominator = scale.min(0).saturating_neg().saturating_add(1);
    numerator.max(denominator) as u64
}

/// Scans digits, an optional fraction and an optional exponent; returns the end offset.
fn lex_number(source: &str, mut i: usize) -> usize {
    let b = source.as_bytes();
    while i < b.len() && b[i].is_ascii_digit() {
        i += 1;
    }
    // A `.` followed by `.` starts a range, not a fraction.
    if i < b.len() && b[i] == b'.' && b.get(i + 1) != Some(&b'.') {
        i += 1;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            j += 1;
        }
        if j < b.len() && b[j].is_ascii_digit() {
            while j < b.len() && b[j].is_ascii_digit() {
                j += 1;
            }
            i = j;
        }
    }
    i
}

/// Scans a name with optional `{var}` parts directly attached; returns the parts and the end.
fn lex_name(
    source: &str,
    mut i: usize,
    diagnostics: &mut Vec<Diagnostic>,
) -> (Vec<NamePart>, usize) {
    let b = source.as_bytes();
    let mut parts = Vec::new();
    let mut text = String::new();
    loop {
        while i < b.len() && is_name_char(b[i] as char) {
            text.push(b[i] as char);
            i += 1;
        }
        // `{` glued to a name is a template part only if `{…}` follows without spaces; what is
        // inside must be an integer expression (letters, digits, `_`, `+`, `-`, `*`, brackets).
        if i < b.len() && b[i] == b'{' {
            let open = i;
            let template_char =
                |c: u8| !c.is_ascii_whitespace() && !matches!(c, b'{' | b'}' | b'"');
            let mut j = i + 1;
            while j < b.len() && template_char(b[j]) {
                j += 1;
            }
            if j == open + 1 || j >= b.len() || b[j] != b'}' {
                // A brace after a name, as in `for k in list{`, is left to the parser.
                break;
            }
            let inner = &source[open + 1..j];
            if !text.is_empty() {
                parts.push(NamePart::Text(std::mem::take(&mut text)));
            }
            if IntExpr::parse(inner).is_none() {
                diagnostics.push(
                    Diagnostic::new(
                        Span::new(open, j + 1),
                        format!("`{{{inner}}}` is not a name template part"),
                    )
                    .with_label(
                        "a template part is a loop variable or an integer expression, like `{k}` or `{c+1}`",
                    ),
                );
            }
            parts.push(NamePart::Var(inner.to_string(), Span::new(open, j + 1)));
            i = j + 1;
            continue;
        }
        break;
    }
    if !text.is_empty() {
        parts.push(NamePart::Text(text));
    }
    (parts, i)
}

/// Scans a string literal starting at the opening quote; returns text, end and whether closed.
fn lex_string(source: &str, start: usize) -> (String, usize, bool) {
    let mut text = String::new();
    let mut chars = source[start + 1..].char_indices();
    while let Some((k, c)) = chars.next() {
        let at = start + 1 + k;
        match c {
            '"' => return (text, at + 1, true),
            '\n' => return (text, at, false),
            '\\' => match chars.next() {
                Some((_, 'n')) => text.push('\n'),
                Some((_, '"')) => text.push('"'),
                Some((_, '\\')) => text.push('\\'),
                Some((_, other)) => {
                    text.push('\\');
                    text.push(other);
                }
                None => return (text, source.len(), false),
            },
            c => text.push(c),
        }
    }
    (text, source.len(), false)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds(src: &str) -> Vec<TokenKind> {
        let mut d = Vec::new();
        let t = lex(src, &mut d);
        assert!(d.is_empty(), "{d:?}");
        t.into_iter().map(|t| t.kind).collect()
    }

    #[test]
    fn templated_names_and_blocks() {
        let k = kinds("y{k} for k in 1..=4 {");
        assert_eq!(
            k[0],
            TokenKind::Name(vec![
                NamePart::Text("y".into()),
                NamePart::Var("k".into(), Span::new(1, 4))
            ])
        );
        assert_eq!(k[5], TokenKind::DotDotEq);
        assert_eq!(k[7], TokenKind::LBrace);
    }

    #[test]
    fn a_python_power_is_one_error_with_the_remedy() {
        let mut d = Vec::new();
        let t = lex("x**2 + 1", &mut d);
        assert_eq!(d.len(), 1, "{d:?}");
        let text = format!("{:?}", d[0]);
        assert!(text.contains("`**`") && text.contains("`^`"), "{text}");
        assert_eq!(t[1].kind, TokenKind::Caret);
        assert_eq!(t.len(), kinds("x^2 + 1").len());
    }

    #[test]
    fn numbers_strings_comments() {
        let k = kinds("1.5e-3 // note\n\"a \\\"b\\\"\" 2");
        assert_eq!(k[0], TokenKind::Number(1.5e-3, "1.5e-3".into()));
        assert_eq!(k[1], TokenKind::Str("a \"b\"".into()));
        assert_eq!(k[2], TokenKind::Number(2.0, "2".into()));
    }

    #[test]
    fn literals_of_any_size_within_double_precision_are_taken() {
        assert_eq!(exact_digits("1.5e3"), 4);
        assert_eq!(exact_digits("2.5e-2"), 4);
        assert_eq!(exact_digits("0e999999999"), 1);
        assert_eq!(exact_digits("1e999999999999999999999"), i64::MAX as u64);
        assert_eq!(kinds("1e40")[0], TokenKind::Number(1e40, "1e40".into()));
        assert_eq!(
            kinds("1e-300")[0],
            TokenKind::Number(1e-300, "1e-300".into())
        );
        let mut d = Vec::new();
        lex("1e-999999999 1e400", &mut d);
        assert_eq!(d.len(), 2, "{d:?}");
        assert_eq!(d[0].message, "number `1e-999999999` is too long");
        assert_eq!(d[1].message, "number `1e400` is too large");
    }

    #[test]
    fn a_byte_order_mark_is_skipped() {
        assert_eq!(kinds("\u{feff}model"), kinds("model"));
    }

    #[test]
    fn bad_characters_are_reported_and_skipped() {
        let mut d = Vec::new();
        let t = lex("a $ b", &mut d);
        assert_eq!(d.len(), 1);
        assert_eq!(t.len(), 3);
    }
}
