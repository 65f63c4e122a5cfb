//! The language for repeated vehicles: integer constants as loop bounds, integer arithmetic in
//! name templates, helpers that build names from integer arguments, and duplicate names that
//! say which loop iteration clashed.

use model_dsl::{Expr, parse_model};

fn model(body: &str) -> model_dsl::Model {
    let source = format!("model t \"t\"\nparam k = 3 \"k\"\nparam m = 2 \"m\"\n{body}");
    match parse_model("t.lag", &source) {
        Ok(m) => m,
        Err(d) => panic!("{}", d.render()),
    }
}

fn errors(body: &str) -> Vec<String> {
    let source = format!("model t \"t\"\nparam k = 3 \"k\"\nparam m = 2 \"m\"\n{body}");
    match parse_model("t.lag", &source) {
        Ok(_) => panic!("accepted:\n{source}"),
        Err(d) => d.items.iter().map(|i| i.message.clone()).collect(),
    }
}

/// A chain of `n` masses, written with a constant, template arithmetic and a helper that builds
/// names from its integer argument.
const CHAIN: &str = "const n = 4
const last = n - 1
body b \"b\"
for c in 1..=n {
  coord z{c} vertical of b \"mass {c}\"
  kinetic 1/2*m*der(z{c})^2
}
def link(i) = 1/2*k*(z{i+1} - z{i})^2
for c in 1..=last {
  spring link(c)
}
spring 1/2*k*z1^2
output o vertical = z{2*n-n} \"last\"
";

#[test]
fn a_constant_bounds_loops_and_templates_compute() {
    let m = model(CHAIN);
    let names: Vec<&str> = m.coords.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["z1", "z2", "z3", "z4"]);
    // Three links and the spring to ground.
    assert_eq!(m.energies.len(), 4 + 3 + 1);
    assert_eq!(m.outputs[0].value, Expr::Coord(3));
    assert_eq!(m.coords[2].description, "mass 3");
    // A constant in an expression is its number.
    let m = model(
        "const two = 2\nbody b \"b\"\ncoord z vertical of b \"z\"\nkinetic 1/2*two*der(z)^2\n",
    );
    assert!(
        matches!(&m.energies[0].value, Expr::Mul(_, _)),
        "{:?}",
        m.energies[0].value
    );
}

#[test]
fn a_bad_template_is_one_error_not_many() {
    // `z1_{c/2}` is not an integer expression of the language: one error at the template.
    let found = errors(
        "body b \"b\"\nfor c in 1..=2 {\n  coord z1_{c/2} vertical of b \"z\"\n  kinetic 1/2*m*der(z1_{c/2})^2\n}\n",
    );
    assert!(
        found
            .iter()
            .all(|m| m.contains("is not a name template part")),
        "{found:?}"
    );
    // An unknown name in a template or a bound is named.
    let found =
        errors("body b \"b\"\nfor c in 1..=coaches {\n  coord z{c} vertical of b \"z\"\n}\n");
    assert_eq!(found, ["`coaches` is not an integer here"]);
    let found = errors("body b \"b\"\nfor c in 1..=2 {\n  coord z{c+j} vertical of b \"z\"\n}\n");
    assert!(
        found.iter().all(|m| m == "`j` is not an integer here"),
        "{found:?}"
    );
}

#[test]
fn a_duplicate_declared_in_a_loop_names_its_iteration() {
    // z{c*0+1} is z1 at every iteration: the second one clashes.
    let source = "model t \"t\"\nparam m = 2 \"m\"\nbody b \"b\"\nfor c in 1..=3 {\n  coord z{c*0+1} vertical of b \"z\"\n}\nkinetic 1/2*m*der(z1)^2\n";
    let d = parse_model("t.lag", source).unwrap_err();
    let report = d.render();
    assert!(report.contains("duplicate name `z1`"), "{report}");
    assert!(report.contains("declared again here, at c = 2"), "{report}");
    assert!(
        report.contains("first declared here as a coordinate, at c = 1"),
        "{report}"
    );
}
