//! Checks of a derived model that need its matrices, each failure a diagnostic that points at
//! the model item responsible: every entry is finite at the model's default parameter values,
//! every coordinate has inertia, and the mass matrix is symmetric and positive definite there.
//! The mass matrix is checked block by block (the coordinates it couples), so a model with
//! thousands of coordinates is checked in the time of its largest block.

use std::collections::BTreeMap;

use model_dsl::{Axis, Diagnostic, EnergyKind, MatrixKind, Model};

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
    // A drawing's geometry: a finite centre and a positive size at the default values.
    let value = |e: &model_dsl::Expr| model_dsl::eval::of_parameters(e, &params);
    for body in &model.bodies {
        let centre = body.at.iter().flatten().all(|e| value(e).is_finite());
        let size = body
            .size
            .iter()
            .flatten()
            .all(|e| value(e).is_finite() && value(e) > 0.0);
        if !(centre && size) {
            problems.push(
                Diagnostic::new(
                    body.span,
                    format!("the place of body `{}` is not a drawing's", body.name),
                )
                .with_label(
                    "at the default values its centre must be finite and its size positive, m",
                ),
            );
        }
    }
    // An output's place along the vehicle: finite at the default values.
    for output in &model.outputs {
        if let Some(x) = &output.position
            && !value(x).is_finite()
        {
            problems.push(
                Diagnostic::new(
                    output.span,
                    format!("the position of output `{}` is not finite", output.name),
                )
                .with_label(format!(
                    "at the default values it is {} m; a place along the vehicle is a finite x",
                    value(x)
                )),
            );
        }
    }
    for kind in MatrixKind::ALL {
        for (&(i, j), t) in linear.matrix(kind) {
            let value = t.eval(&params);
            if !value.is_finite() {
                let (rows, cols) = kind.axes();
                let name = |axis: Axis, k: usize| match axis {
                    Axis::Coordinates => model.coords[k].name.clone(),
                    Axis::Inputs => model.inputs[k].name.clone(),
                    Axis::Outputs => model.outputs[k].name.clone(),
                    Axis::One => String::new(),
                };
                let at = match cols {
                    Axis::One => name(rows, i),
                    _ => format!("{}][{}", name(rows, i), name(cols, j)),
                };
                problems.push(
                    Diagnostic::new(
                        model.span,
                        format!(
                            "{}[{at}] is {value} at the default parameter values",
                            kind.symbol()
                        ),
                    )
                    .with_label("every matrix entry must be a finite number"),
                );
            }
        }
    }
    if !problems.is_empty() {
        return problems;
    }
    let mass = linear.matrix(MatrixKind::M);
    let mut has_inertia = vec![false; n];
    for &(i, _) in mass.keys() {
        has_inertia[i] = true;
    }
    for (i, coord) in model.coords.iter().enumerate() {
        if !has_inertia[i] {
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
    let mut values: BTreeMap<(usize, usize), f64> = BTreeMap::new();
    for (&(i, j), t) in mass {
        values.insert((i, j), t.eval(&params));
    }
    let scale = |i: usize| values.get(&(i, i)).map_or(0.0, |v| v.abs());
    for (&(i, j), &a) in &values {
        let b = values.get(&(j, i)).copied().unwrap_or(0.0);
        let tolerance = 1e-12 * scale(i).max(scale(j)).max(f64::MIN_POSITIVE);
        if i > j && (a - b).abs() > tolerance
            || i < j && !values.contains_key(&(j, i)) && a.abs() > tolerance
        {
            problems.push(Diagnostic::new(
                model.coords[i.max(j)].span,
                format!(
                    "the mass matrix is not symmetric between `{}` and `{}`",
                    model.coords[i.max(j)].name,
                    model.coords[i.min(j)].name
                ),
            ));
        }
    }
    for block in blocks(n, values.keys().copied()) {
        let m: Vec<Vec<f64>> = block
            .iter()
            .map(|&i| {
                block
                    .iter()
                    .map(|&j| values.get(&(i, j)).copied().unwrap_or(0.0))
                    .collect()
            })
            .collect();
        if let Some(local) = failed_pivot(&m) {
            let i = block[local];
            let coord = &model.coords[i];
            problems.push(kinetic_note(
                Diagnostic::new(
                    coord.span,
                    "the mass matrix is not positive definite at the default parameter values",
                )
                .with_label(format!(
                    "the kinetic energy is not positive for motion of `{}` (M[{i}][{i}] = {})",
                    coord.name,
                    values.get(&(i, i)).copied().unwrap_or(0.0)
                )),
            ));
        }
    }
    problems
}

/// The sets of coordinates that the non-zero entries `pattern` of an n × n matrix couple, each
/// ascending.
fn blocks(n: usize, pattern: impl Iterator<Item = (usize, usize)>) -> Vec<Vec<usize>> {
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for (i, j) in pattern {
        let (a, b) = (root(&mut parent, i), root(&mut parent, j));
        parent[a.max(b)] = a.min(b);
    }
    let mut by_root: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
    for i in 0..n {
        let r = root(&mut parent, i);
        by_root.entry(r).or_default().push(i);
    }
    by_root.into_values().collect()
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
    fn blocks_are_the_coupled_sets() {
        assert_eq!(
            super::blocks(5, [(0, 0), (1, 3), (3, 1), (2, 2), (4, 4)].into_iter()),
            vec![vec![0], vec![1, 3], vec![2], vec![4]]
        );
    }

    #[test]
    fn cholesky_finds_the_indefinite_row() {
        assert_eq!(failed_pivot(&[vec![2.0, 1.0], vec![1.0, 2.0]]), None);
        assert_eq!(failed_pivot(&[vec![1.0, 2.0], vec![2.0, 1.0]]), Some(1));
        assert_eq!(failed_pivot(&[vec![-1.0]]), Some(0));
    }
}
