//! `for` loops and the rows of values that loops and `sum`s run over, within the budgets of
//! iterations per loop and per file.

use super::{Context, Local, MAX_ITERATIONS, MAX_TOTAL_ITERATIONS, Resolver, integer_literal};
use crate::ast::{self, Item, Iter, Value};

impl Resolver {
    /// `for VARS in ITER { ITEMS }`: the items once per row of values, with the variables bound
    /// and the iteration recorded for messages about duplicate names.
    pub(super) fn for_loop(&mut self, vars: &[ast::Word], iter: &Iter, body: &[Item]) {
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

    /// The rows of values a loop or sum runs over.
    pub(super) fn iterate(&mut self, iter: &Iter, arity: usize) -> Option<Vec<Vec<Local>>> {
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
}
