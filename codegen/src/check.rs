//! Checks of a derived model that need its matrices, each failure a diagnostic that points at
//! the model item responsible: every coordinate has inertia, and the mass matrix is symmetric
//! and positive definite at the model's default parameter values.

use model_dsl::{Diagnostic, EnergyKind, MatrixKind, Model};

use crate::derive::Linear;

/// Returns one diagnostic per problem found.
pub fn check(model: &Model, linear: &Linear) -> Vec<Diagnostic> {
    let n = model.coords.len();
    let params: Vec<f64> = model.params.iter().map(|p| p.value).collect();
    let mut problems = Vec::new();
    let kinetic_note = |d: Diagnostic| match model
        .energies
        .iter()
        .find(|e| e.kind == EnergyKind::Kinetic)
    {
        Some(e) => d.with_note(Some(e.span), "the kinetic energy starts here"),
        None => d.with_note(None, "the model has no `kinetic` energy"),
    };
    let mass = linear.entries(MatrixKind::M);
    for (i, coord) in model.coords.iter().enumerate() {
        if !(0..n).any(|j| mass.contains_key(&(i, j))) {
            problems.push(kinetic_note(
                Diagnostic::new(
                    coord.span,
                    format!("coordinate `{}` has no inertia", coord.name),
                )
                .with_label("its velocity appears in no kinetic energy, so its row of M is zero"),
            ));
        }
    }
    if !problems.is_empty() {
        return problems;
    }
    let mut m = vec![vec![0.0; n]; n];
    for (&(i, j), t) in mass {
        m[i][j] = t.eval(&params);
    }
    for i in 0..n {
        for j in 0..i {
            let scale = m[i][i].abs().max(m[j][j].abs()).max(f64::MIN_POSITIVE);
            if (m[i][j] - m[j][i]).abs() > 1e-12 * scale {
                problems.push(Diagnostic::new(
                    model.coords[i].span,
                    format!(
                        "the mass matrix is not symmetric between `{}` and `{}`",
                        model.coords[i].name, model.coords[j].name
                    ),
                ));
            }
        }
    }
    if let Some(i) = failed_pivot(&m) {
        let coord = &model.coords[i];
        problems.push(kinetic_note(
            Diagnostic::new(
                coord.span,
                "the mass matrix is not positive definite at the default parameter values",
            )
            .with_label(format!(
                "the kinetic energy is not positive for motion of `{}` (M[{i}][{i}] = {})",
                coord.name, m[i][i]
            )),
        ));
    }
    problems
}

/// The first row where a Cholesky factorisation of `m` meets a non-positive pivot, if any.
fn failed_pivot(m: &[Vec<f64>]) -> Option<usize> {
    let n = m.len();
    let mut l = vec![vec![0.0; n]; n];
    for i in 0..n {
        for j in 0..=i {
            let s: f64 = (0..j).map(|k| l[i][k] * l[j][k]).sum();
            if i == j {
                let pivot = m[i][i] - s;
                if pivot.is_nan() || pivot <= 0.0 {
                    return Some(i);
                }
                l[i][i] = pivot.sqrt();
            } else {
                l[i][j] = (m[i][j] - s) / l[j][j];
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::failed_pivot;

    #[test]
    fn cholesky_finds_the_indefinite_row() {
        assert_eq!(failed_pivot(&[vec![2.0, 1.0], vec![1.0, 2.0]]), None);
        assert_eq!(failed_pivot(&[vec![1.0, 2.0], vec![2.0, 1.0]]), Some(1));
        assert_eq!(failed_pivot(&[vec![-1.0]]), Some(0));
    }
}
