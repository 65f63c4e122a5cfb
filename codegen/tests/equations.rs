//! The generator's matrices of small models against Lagrange's equation derived by hand: the
//! terms whose handling is easy to get wrong, each model small enough that the expected matrix
//! is written out in the test.

use codegen::derive::Linear;
use model_dsl::MatrixKind;

/// The derived matrices of a model file, evaluated at its default parameter values.
fn derived(source: &str) -> (Linear, Vec<f64>) {
    let g = codegen::generate("models/test.lag", source)
        .unwrap_or_else(|e| panic!("the model was refused: {e}\n{source}"));
    let params = g.model.params.iter().map(|p| p.value).collect();
    (g.linear, params)
}

/// Every non-zero entry of one matrix, as (row, column, value).
fn entries(linear: &Linear, params: &[f64], kind: MatrixKind) -> Vec<(usize, usize, f64)> {
    linear
        .matrix(kind)
        .iter()
        .map(|(&(i, j), t)| (i, j, t.eval(params)))
        .collect()
}

const TWO_MASSES: &str = "model test \"test\"
param m = 2 kg \"mass\"
param c = 300 N*s/m \"damping\"
param v = 7 \"rate\"
body b \"body\"
coord z vertical of b \"z\"
coord y lateral of b \"y\"
input u vertical at 0 \"track\"
kinetic 1/2*m*der(z)^2 + 1/2*m*der(y)^2
";

#[test]
fn a_damper_across_a_moving_point_gives_stiffness() {
    // E_D = ½c(ż − v·y)² = ½cż² − c·v·ż·y + ½c·v²·y², so ∂E_D/∂ż = c·ż − c·v·y and ∂E_D/∂ẏ = 0:
    // C[z][z] = c, K[z][y] = −c·v, and nothing else (the y² term has no velocity).
    let (linear, p) = derived(&format!("{TWO_MASSES}dissipation 1/2*c*(der(z) - v*y)^2\n"));
    let (c, v) = (300.0, 7.0);
    assert_eq!(entries(&linear, &p, MatrixKind::C), [(0, 0, c)]);
    assert_eq!(entries(&linear, &p, MatrixKind::K), [(0, 1, -c * v)]);
    assert!(entries(&linear, &p, MatrixKind::Ku).is_empty());
}

#[test]
fn a_damper_on_the_input_itself_gives_an_input_stiffness() {
    // A forgotten der() on the input: E_D = ½c(ż − u)², ∂E_D/∂ż = c·ż − c·u, so the equation
    // m·z̈ + c·ż = c·u: C[z][z] = c and Ku[z][u] = c. With der(u) it is Cu[z][u] = c instead.
    let (linear, p) = derived(&format!("{TWO_MASSES}dissipation 1/2*c*(der(z) - u)^2\n"));
    assert_eq!(entries(&linear, &p, MatrixKind::C), [(0, 0, 300.0)]);
    assert_eq!(entries(&linear, &p, MatrixKind::Ku), [(0, 0, 300.0)]);
    assert!(entries(&linear, &p, MatrixKind::Cu).is_empty());
    assert!(entries(&linear, &p, MatrixKind::K).is_empty());
    let (linear, p) = derived(&format!(
        "{TWO_MASSES}dissipation 1/2*c*(der(z) - der(u))^2\n"
    ));
    assert_eq!(entries(&linear, &p, MatrixKind::Cu), [(0, 0, 300.0)]);
    assert!(entries(&linear, &p, MatrixKind::Ku).is_empty());
}

#[test]
fn the_numeric_linearisation_agrees_on_mixed_dissipation() {
    // The dual-number linearisation of model-dsl implements the same rules independently.
    let source = format!("{TWO_MASSES}dissipation 1/2*c*(der(z) - v*y + 2*u)^2\n");
    let (linear, p) = derived(&source);
    let model = model_dsl::parse_model("models/test.lag", &source).unwrap();
    let numeric = model_dsl::numeric::linearise(&model, &p);
    let (c, v) = (300.0, 7.0);
    assert_eq!(entries(&linear, &p, MatrixKind::K), [(0, 1, -c * v)]);
    assert_eq!(entries(&linear, &p, MatrixKind::Ku), [(0, 0, -2.0 * c)]);
    assert_eq!(numeric.k[0][1], -c * v);
    assert_eq!(numeric.ku[0][0], -2.0 * c);
    assert_eq!(numeric.k[1][1], 0.0);
}

#[test]
fn literals_beyond_machine_integers_are_exact() {
    // 1e40, 1e-40 and 2^200 do not fit an i128 (nor, the last two, a u64 fraction); each entry
    // is exact: K[z][z] = k + 1e40, K[y][y] = 1e-40·k + 2^200.
    let (linear, p) = derived(&format!(
        "{TWO_MASSES}spring 1/2*(300 + 1e40)*z^2 + 1/2*(1e-40*300 + 2^200)*y^2\n"
    ));
    let k = entries(&linear, &p, MatrixKind::K);
    assert_eq!(
        k,
        [(0, 0, 300.0 + 1e40), (1, 1, 1e-40 * 300.0 + 2f64.powi(200))]
    );
}

#[test]
fn a_huge_power_of_a_parameter_is_not_cut_to_a_machine_integer() {
    // b^4294967298 with b = 1 is 1, but at b = 1/2 it is 0, not (1/2)^2 as a cast to i32 gave.
    let (linear, mut p) = derived(&format!(
        "{TWO_MASSES}param base = 1 \"base\"\nspring 1/2*c*base^4294967298*z^2\n"
    ));
    assert_eq!(entries(&linear, &p, MatrixKind::K), [(0, 0, 300.0)]);
    let b = p.len() - 1;
    p[b] = 0.5;
    assert_eq!(entries(&linear, &p, MatrixKind::K), [(0, 0, 0.0)]);
}
