//! Model errors reach the user as build errors with file:line:col, the source line and a
//! marker: one test per kind of mistake, run through the generator exactly as build.rs runs it.

fn error_of(source: &str) -> String {
    match codegen::generate("models/bad.lag", source) {
        Ok(_) => panic!("the model was accepted:\n{source}"),
        Err(e) => e.to_string(),
    }
}

/// A valid one-coordinate model, to which each test adds a mistake.
const BASE: &str = "model bad \"test\"
param m = 2 kg \"mass\"
param k = 3 kN/m \"stiffness\"
body b \"body\"
coord z vertical of b \"z\"
kinetic 1/2*m*der(z)^2
";

fn assert_points_at(report: &str, line: usize, col: usize, text: &str, message: &str) {
    assert!(
        report.contains(&format!("models/bad.lag:{line}:{col}")),
        "no location {line}:{col} in\n{report}"
    );
    assert!(
        report.contains(&format!("{line} | {text}")),
        "no source line in\n{report}"
    );
    assert!(report.contains('^'), "no marker in\n{report}");
    assert!(report.contains(message), "no `{message}` in\n{report}");
}

#[test]
fn syntax_error() {
    let report = error_of(&format!("{BASE}spring 1/2*k*(z - )^2\n"));
    assert_points_at(
        &report,
        7,
        19,
        "spring 1/2*k*(z - )^2",
        "expected an expression, found `)`",
    );
}

#[test]
fn unknown_name() {
    let report = error_of(&format!("{BASE}spring 1/2*kk*z^2\n"));
    assert_points_at(&report, 7, 12, "spring 1/2*kk*z^2", "unknown name `kk`");
    assert!(report.contains("did you mean `k`?"), "{report}");
}

#[test]
fn duplicate_name() {
    let report = error_of(&format!("{BASE}param m = 3 kg \"again\"\n"));
    assert_points_at(
        &report,
        7,
        7,
        "param m = 3 kg \"again\"",
        "duplicate name `m`",
    );
    assert!(
        report.contains("first declared here as a parameter (models/bad.lag:2:7)"),
        "{report}"
    );
}

#[test]
fn velocity_inside_the_spring_energy() {
    let report = error_of(&format!("{BASE}spring 1/2*k*der(z)^2\n"));
    assert_points_at(
        &report,
        7,
        14,
        "spring 1/2*k*der(z)^2",
        "a velocity inside the spring energy",
    );
}

#[test]
fn unit_that_does_not_convert() {
    let report = error_of(&BASE.replace("3 kN/m", "3 kN/furlong"));
    assert_points_at(
        &report,
        3,
        16,
        "param k = 3 kN/furlong \"stiffness\"",
        "unknown unit `furlong`",
    );
}

#[test]
fn mass_matrix_not_positive_definite() {
    let report = error_of(&BASE.replace("param m = 2 kg", "param m = -2 kg"));
    assert_points_at(
        &report,
        5,
        7,
        "coord z vertical of b \"z\"",
        "the mass matrix is not positive definite at the default parameter values",
    );
}

#[test]
fn coordinate_without_inertia() {
    let report = error_of(&format!(
        "{BASE}coord y lateral of b \"y\"\nspring 1/2*k*y^2\n"
    ));
    assert_points_at(
        &report,
        7,
        7,
        "coord y lateral of b \"y\"",
        "coordinate `y` has no inertia",
    );
}

#[test]
fn all_errors_of_a_file_at_once() {
    let report = error_of(&format!(
        "{BASE}spring 1/2*kk*z^2\ndissipation 1/2*cc*der(z)^2\nparam m = 1 kg \"x\"\n"
    ));
    assert!(report.ends_with("3 errors in models/bad.lag\n"), "{report}");
}

#[test]
fn rendered_report_is_exact() {
    let report = error_of(&format!("{BASE}spring 1/2*k*der(z)^2\n"));
    let expected = "error: a velocity inside the spring energy
  --> models/bad.lag:7:14
  |
7 | spring 1/2*k*der(z)^2
  |              ^^^^^^ `spring` depends on displacements only; velocities belong in `kinetic` or `dissipation`

1 error in models/bad.lag
";
    assert_eq!(report, expected);
}

#[test]
fn model_name_must_match_the_file() {
    let report = error_of(&BASE.replace("model bad", "model other"));
    assert_points_at(
        &report,
        1,
        7,
        "model other \"test\"",
        "the model is named `other`",
    );
}

#[test]
fn a_term_undefined_at_rest_is_located_and_the_rest_of_its_line_kept_apart() {
    // The case: the tilt helper divides by its zero arm, which used to empty K silently.
    let report = error_of(&format!(
        "{BASE}coord ph pitch of b \"ph\"\nkinetic 1/2*m*der(ph)^2\ndef tilt(d, arm) = d/arm\nspring 1/2*k*z^2 + 1/2*k*(ph - tilt(z, 0))^2\n"
    ));
    assert_points_at(
        &report,
        10,
        20,
        "spring 1/2*k*z^2 + 1/2*k*(ph - tilt(z, 0))^2",
        "this term of the spring energy is not defined at rest: division by zero",
    );
    assert!(
        report.contains("`0` is zero at the default parameter values"),
        "{report}"
    );
    for (term, message) in [
        ("1/2*k/(k-k)*z^2", "division by zero"),
        ("1/2*k*0^0*z^2", "0^0 is undefined"),
        ("k*sqrt(z)", "the square root of zero at rest"),
        ("k*ln(z)", "the logarithm of zero at rest"),
        ("k/z", "division by zero at rest"),
        ("k*z^0.5", "a fractional power of zero at rest"),
        ("k*(1 - sin(z)/z)", "0/0 at rest"),
    ] {
        let report = error_of(&format!("{BASE}spring 1/2*k*z^2 + {term}\n"));
        assert_points_at(
            &report,
            7,
            20,
            &format!("spring 1/2*k*z^2 + {term}"),
            message,
        );
        assert!(!report.contains("internal error"), "{report}");
    }
}

#[test]
fn a_matrix_entry_that_is_not_finite_at_the_defaults_is_an_error() {
    // Each term is finite; their sum overflows.
    let report = error_of(&format!("{BASE}spring 1e308*z^2 + 1e308*z^2\n"));
    assert!(
        report.contains("K[z][z] is inf at the default parameter values"),
        "{report}"
    );
}

#[test]
fn a_hyphen_in_a_name_is_named() {
    let report = error_of(&BASE.replace("coord z ", "coord my-z "));
    assert_points_at(
        &report,
        5,
        7,
        "coord my-z vertical of b \"z\"",
        "`my-z` is not a name: `-` is not allowed in names",
    );
    assert!(report.contains("write `my_z` instead"), "{report}");
}

#[test]
fn a_byte_order_mark_is_not_an_error() {
    let with_bom = format!("\u{feff}{BASE}");
    assert!(codegen::generate("models/bad.lag", &with_bom).is_ok());
    let report = error_of(&format!("\u{feff}{BASE}spring 1/2*kk*z^2\n"));
    assert_points_at(&report, 7, 12, "spring 1/2*kk*z^2", "unknown name `kk`");
}

#[test]
fn input_kinds_and_rails() {
    let with = |line: &str| error_of(&format!("{BASE}{line}\nspring 1/2*k*(z - u)^2\n"));
    let report = with("input u sideways at 0 \"u\"");
    assert_points_at(
        &report,
        7,
        9,
        "input u sideways at 0 \"u\"",
        "unknown input kind `sideways`",
    );
    assert!(
        report.contains("vertical, lateral, cross_level, gauge"),
        "{report}"
    );
    let report = with("input u vertical middle at 0 \"u\"");
    assert_points_at(
        &report,
        7,
        18,
        "input u vertical middle at 0 \"u\"",
        "unknown rail `middle`",
    );
    let report = with("input u cross_level left at 0 \"u\"");
    assert_points_at(
        &report,
        7,
        21,
        "input u cross_level left at 0 \"u\"",
        "a cross_level input has no rail",
    );
}

/// A folder with a good model and a bad one: the bad one's errors come back and nothing is
/// written, because every file is read before any is derived (so a mistake fails the build
/// before Symbolica starts, and its licence notice is not mixed into the errors).
#[test]
fn a_bad_model_fails_the_folder_before_any_model_is_derived() {
    let dir = std::env::temp_dir().join(format!("railride-codegen-{}", std::process::id()));
    let (models, out) = (dir.join("models"), dir.join("out"));
    std::fs::create_dir_all(&models).unwrap();
    std::fs::create_dir_all(&out).unwrap();
    let good = format!("{BASE}spring 1/2*k*z^2\n").replace("model bad", "model good");
    std::fs::write(models.join("good.lag"), good).unwrap();
    std::fs::write(
        models.join("zz_bad.lag"),
        format!("{BASE}spring 1/2*k*z**2\n"),
    )
    .unwrap();
    let errors = codegen::generate_dir(&models, &out).unwrap_err();
    let text: Vec<String> = errors.iter().map(|e| e.to_string()).collect();
    assert!(
        text.iter()
            .any(|t| t.contains("models/zz_bad.lag:7:15") && t.contains("`**`")),
        "{text:?}"
    );
    let written: Vec<_> = std::fs::read_dir(&out).unwrap().collect();
    assert!(written.is_empty(), "{written:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_output_position_that_is_not_finite() {
    // sqrt(3000 − 4000 N/m) at the default: no place along the vehicle.
    let report = error_of(&format!(
        "{BASE}spring 1/2*k*z^2\noutput o vertical at sqrt(k - 4000) = z \"o\"\n"
    ));
    assert_points_at(
        &report,
        8,
        8,
        "output o vertical at sqrt(k - 4000) = z \"o\"",
        "the position of output `o` is not finite",
    );
}
