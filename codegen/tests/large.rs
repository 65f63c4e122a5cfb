//! A model of 10 000 coordinates goes through the whole generator: the checks after
//! derivation work block by block of the mass matrix, not on a dense 10 000 × 10 000 matrix
//! (which took more than two minutes); and the block-by-block check finds an indefinite block
//! (in a chain of 100, the same code at a size that costs nothing).

use model_dsl::MatrixKind;

#[test]
fn ten_thousand_coordinates_are_generated() {
    let source = "model chain \"10 000 masses on springs\"
param m = 1 kg \"mass\"
param k = 1 kN/m \"stiffness\"
param c = 10 N*s/m \"damping\"
body b \"b\"
input u vertical at 0 \"base\"
for i in 1..=10000 {
  coord z{i} vertical of b \"mass\"
  spring 1/2*k*(z{i} - u)^2
}
kinetic sum(i in 1..=10000, 1/2*m*der(z{i})^2)
dissipation sum(i in 1..=10000, 1/2*c*der(z{i})^2)
output o vertical = z10000 \"last mass\"
";
    let g = match codegen::generate("models/chain.lag", source) {
        Ok(g) => g,
        Err(e) => panic!("{e}"),
    };
    assert_eq!(g.model.coords.len(), 10_000);
    let params: Vec<f64> = g.model.params.iter().map(|p| p.value).collect();
    for kind in [MatrixKind::M, MatrixKind::C, MatrixKind::K, MatrixKind::Ku] {
        let entries = g.linear.matrix(kind);
        assert_eq!(entries.len(), 10_000, "{kind:?}");
        let expected = match kind {
            MatrixKind::M => 1.0,
            MatrixKind::C => 10.0,
            _ => 1000.0,
        };
        assert!(entries.values().all(|t| t.eval(&params) == expected));
    }
    // The mass check still finds a block that is not positive definite.
    // With M[z7][z7] = 2m, M[z8][z8] = m, M[z7][z8] = −2m the block of z7 and z8 is indefinite.
    let broken = source.replace("10000", "100").replace(
        "kinetic sum",
        "kinetic 1/2*m*der(z7)^2 - 2*m*der(z7)*der(z8) + sum",
    );
    let error = match codegen::generate("models/chain.lag", &broken) {
        Ok(_) => panic!("an indefinite mass matrix was accepted"),
        Err(e) => e.to_string(),
    };
    assert!(
        error.contains("the mass matrix is not positive definite"),
        "{error}"
    );
}
