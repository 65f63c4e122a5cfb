//! The generator checked without Symbolica: every model of models/ is linearised a second way,
//! by evaluating its energies and forces from the parsed file with hyper-dual numbers
//! (`model_dsl::numeric`), at the defaults and at two points scattered around them; the generated
//! matrices and their parameter derivatives must agree entry by entry.

use railride::models;
use railride::runtime::nalgebra::DMatrix;
use railride::runtime::{Matrices, Model};

/// A scale factor in [0.5, 1.5) for parameter `index` at test point `point`, from the fractional
/// parts of multiples of the golden ratio: spread out, and the same on every run.
fn factor(index: usize, point: usize) -> f64 {
    let golden = 0.618_033_988_749_894_9;
    0.5 + ((index * 7 + point * 13) as f64 * golden).fract()
}

fn compare(model: &str, name: &str, generated: &DMatrix<f64>, numeric: &[Vec<f64>]) {
    compare_within(model, name, generated, numeric, 1e-10, 0.0);
}

/// Compares entry by entry to `tolerance` relative to the largest entry, or `floor` absolute.
fn compare_within(
    model: &str,
    name: &str,
    generated: &DMatrix<f64>,
    numeric: &[Vec<f64>],
    tolerance: f64,
    floor: f64,
) {
    assert_eq!(generated.nrows(), numeric.len(), "{model} {name}: rows");
    let scale = numeric
        .iter()
        .flatten()
        .fold(0.0_f64, |m, v| m.max(v.abs()))
        .max(generated.amax())
        .max(1e-300);
    for (i, row) in numeric.iter().enumerate() {
        assert_eq!(generated.ncols(), row.len(), "{model} {name}: columns");
        for (j, &n) in row.iter().enumerate() {
            let g = generated[(i, j)];
            assert!(
                (g - n).abs() <= tolerance * scale + floor,
                "{model}: {name}[{i}][{j}] generated {g}, numeric {n}"
            );
        }
    }
}

#[test]
fn generated_matrices_equal_the_numeric_linearisation() {
    let root = env!("CARGO_MANIFEST_DIR");
    assert!(!models::ALL.is_empty());
    for definition in models::ALL {
        let info = &definition.info;
        let path = format!("{root}/models/{}.lag", info.name);
        let source = std::fs::read_to_string(&path).unwrap();
        let parsed = model_dsl::parse_model(&path, &source).unwrap();
        for point in 0..3 {
            // The defaults first, then each parameter scaled by a random factor in [0.5, 1.5].
            let values: Vec<f64> = info
                .parameters
                .iter()
                .enumerate()
                .map(|(i, p)| {
                    if point == 0 {
                        p.default
                    } else {
                        p.default * factor(i, point)
                    }
                })
                .collect();
            let g = Model::with_values(definition, &values).unwrap().matrices();
            let n = model_dsl::numeric::linearise(&parsed, &values);
            let m = info.name;
            compare(m, "M", &g.m, &n.m);
            compare(m, "C", &g.c, &n.c);
            compare(m, "K", &g.k, &n.k);
            compare(m, "Ku", &g.ku, &n.ku);
            compare(m, "Cu", &g.cu, &n.cu);
            compare(m, "Co", &g.co, &n.co);
            let load = DMatrix::from_column_slice(g.static_load.len(), 1, g.static_load.as_slice());
            let numeric_load: Vec<Vec<f64>> = n.static_load.iter().map(|&v| vec![v]).collect();
            compare(m, "static load", &load, &numeric_load);
            for (a, b) in g.input_positions.iter().zip(&n.input_positions) {
                assert!(
                    (a - b).abs() <= 1e-12 * a.abs().max(1.0),
                    "{m}: input position {a} vs {b}"
                );
            }
        }
    }
}

/// A matrix of nested rows as the numeric linearisation returns them, (a − b)/h entry by entry.
fn difference(a: &[Vec<f64>], b: &[Vec<f64>], h: f64) -> Vec<Vec<f64>> {
    a.iter()
        .zip(b)
        .map(|(ra, rb)| ra.iter().zip(rb).map(|(x, y)| (x - y) / h).collect())
        .collect()
}

#[test]
fn generated_derivatives_equal_central_differences_of_the_numeric_linearisation() {
    // ∂X/∂p by the generated functions and constants, against (X(p + h) − X(p − h))/2h of the
    // hyper-dual linearisation, which knows nothing of the generator; h = 1e-5·|p| leaves a
    // truncation error of order 1e-10 relative for the smooth entries of these models.
    let root = env!("CARGO_MANIFEST_DIR");
    for definition in models::ALL {
        let info = &definition.info;
        let path = format!("{root}/models/{}.lag", info.name);
        let source = std::fs::read_to_string(&path).unwrap();
        let parsed = model_dsl::parse_model(&path, &source).unwrap();
        let model = Model::new(definition);
        for (index, p) in info.parameters.iter().enumerate() {
            let h = 1e-5 * p.default.abs().max(1e-3);
            let mut up = model.values().to_vec();
            let mut down = up.clone();
            up[index] += h;
            down[index] -= h;
            let (a, b) = (
                model_dsl::numeric::linearise(&parsed, &up),
                model_dsl::numeric::linearise(&parsed, &down),
            );
            let zeros = Matrices::zeros(
                info.coordinates.len(),
                info.inputs.len(),
                info.outputs.len(),
            );
            let d = model.derivatives(index).dense(zeros);
            let what = format!("{} ∂/∂{}", info.name, p.name);
            // The difference loses about ε·|X|/h to rounding in X itself.
            let check =
                |name: &str, generated: &DMatrix<f64>, up: &[Vec<f64>], down: &[Vec<f64>]| {
                    let largest = up.iter().flatten().fold(0.0_f64, |m, v| m.max(v.abs()));
                    let floor = 1e3 * f64::EPSILON * largest / h;
                    let numeric = difference(up, down, 2.0 * h);
                    compare_within(&what, name, generated, &numeric, 1e-7, floor);
                };
            check("M", &d.m, &a.m, &b.m);
            check("C", &d.c, &a.c, &b.c);
            check("K", &d.k, &a.k, &b.k);
            check("Ku", &d.ku, &a.ku, &b.ku);
            check("Cu", &d.cu, &a.cu, &b.cu);
            check("Co", &d.co, &a.co, &b.co);
            for (k, (x, y)) in a.input_positions.iter().zip(&b.input_positions).enumerate() {
                let expected = (x - y) / (2.0 * h);
                assert!(
                    (d.input_positions[k] - expected).abs() <= 1e-7 * expected.abs().max(1.0),
                    "{what}: input position {k}: {} vs {expected}",
                    d.input_positions[k]
                );
            }
        }
    }
}
