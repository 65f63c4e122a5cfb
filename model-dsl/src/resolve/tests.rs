//! The resolver's specification by example: for each item kind a small file and what it
//! resolves to (expressions printed in prefix form with the declared names, `(* k (^ z 2))`),
//! and the main mistakes as `LINE:COL: message`. The files are free of syntax errors, so every
//! error here is the resolver's.

use std::fmt::Write as _;

use crate::diagnostic::Diagnostic;
use crate::model::*;
use crate::span::line_col;
use crate::vocabulary::{Direction, Motion, TrackInput};
use crate::{eval, lexer, parser};

/// A model line, parameters and one body that the tests' files start with (lines 1 to 5).
const HEAD: &str = "model t \"test\"
param m = 2 kg \"mass\"
param k = 3 kN/m \"stiffness\"
param l = 1.5 m \"length\"
body b \"body\"
";

/// Resolves `HEAD` followed by `rest`, which must parse without errors.
fn resolve(rest: &str) -> (Model, Vec<String>) {
    resolve_file(&format!("{HEAD}{rest}"))
}

/// Resolves a whole file; its resolution errors as `LINE:COL: message`, in the order found.
fn resolve_file(source: &str) -> (Model, Vec<String>) {
    let (model, diagnostics) = resolve_diagnostics(source);
    let errors = diagnostics
        .iter()
        .map(|d| {
            let (line, col) = line_col(source, d.span.start);
            format!("{line}:{col}: {}", d.message)
        })
        .collect();
    (model, errors)
}

fn resolve_diagnostics(source: &str) -> (Model, Vec<Diagnostic>) {
    let mut diagnostics = Vec::new();
    let tokens = lexer::lex(source, &mut diagnostics);
    let file = parser::parse(&tokens, &mut diagnostics);
    assert_eq!(diagnostics, [], "syntax errors in\n{source}");
    let model = super::resolve(&file, &mut diagnostics);
    (model, diagnostics)
}

/// `rest` resolves without errors.
fn model(rest: &str) -> Model {
    let (model, errors) = resolve(rest);
    assert_eq!(errors, Vec::<String>::new(), "in\n{rest}");
    model
}

/// An expression in prefix form, with the names of parameters, coordinates and inputs.
fn show(model: &Model, e: &Expr) -> String {
    let mut out = String::new();
    write_expr(&mut out, model, e);
    out
}

fn write_expr(out: &mut String, model: &Model, e: &Expr) {
    let node = |out: &mut String, op: &str, args: &[&Expr]| {
        let _ = write!(out, "({op}");
        for a in args {
            out.push(' ');
            write_expr(out, model, a);
        }
        out.push(')');
    };
    match e {
        Expr::Number(n) => out.push_str(&n.text),
        Expr::Param(i) => out.push_str(&model.params[*i].name),
        Expr::Coord(i) => out.push_str(&model.coords[*i].name),
        Expr::Input(i) => out.push_str(&model.inputs[*i].name),
        Expr::Der(a) => node(out, "der", &[a]),
        Expr::Neg(a) => node(out, "-", &[a]),
        Expr::Add(a, b) => node(out, "+", &[a, b]),
        Expr::Sub(a, b) => node(out, "-", &[a, b]),
        Expr::Mul(a, b) => node(out, "*", &[a, b]),
        Expr::Div(a, b) => node(out, "/", &[a, b]),
        Expr::Pow(a, b) => node(out, "^", &[a, b]),
        Expr::Call(f, a) => node(out, f.name(), &[a]),
    }
}

fn names<T>(items: &[T], name: impl Fn(&T) -> &str) -> Vec<&str> {
    items.iter().map(name).collect()
}

#[test]
fn a_file_names_its_model_on_one_model_line() {
    let m = model("");
    assert_eq!((m.name.as_str(), m.description.as_str()), ("t", "test"));
    let (_, errors) = resolve("model u \"again\"\n");
    assert_eq!(errors, ["6:7: a second `model` line"]);
    let (_, errors) = resolve_file("param m = 2 kg \"mass\"\n");
    assert_eq!(errors, ["1:1: the file has no `model` line"]);
}

#[test]
fn parameters_are_converted_to_si_within_their_range() {
    let m = model("param v = 72 km/h in (0, 500] \"speed\" source \"timetable\"\n");
    let k = &m.params[1];
    assert_eq!(
        (k.value, k.unit.as_str(), k.written.as_str()),
        (3000.0, "N/m", "3 kN/m")
    );
    let v = &m.params[3];
    assert_eq!((v.value, v.unit.as_str()), (20.0, "m/s"));
    // The bounds are written in the unit of the value.
    assert!((v.range.upper - 500.0 / 3.6).abs() < 1e-12 && v.range.upper_closed);
    assert!(v.range.lower == 0.0 && !v.range.lower_closed);
    assert_eq!(v.source.as_deref(), Some("timetable"));
    // A parameter with an unknown unit is refused once: its use adds no "unknown name".
    let (_, errors) = resolve(
        "param c = 2 furlong \"c\"\nparam f = 2 in [0, 1] \"f\"\noutput o vertical = c*f \"o\"\n",
    );
    assert_eq!(
        errors,
        [
            "6:13: unknown unit `furlong`",
            "7:11: the value of `f` is outside its range"
        ]
    );
}

#[test]
fn a_let_is_substituted_where_it_is_used() {
    let m = model(
        "coord z vertical of b \"z\"\ninput zr vertical at 0 \"zr\"\nlet d = z - zr\nspring 1/2*k*d^2\n",
    );
    assert_eq!(
        show(&m, &m.energies[0].value),
        "(* (* (/ 1 2) k) (^ (- z zr) 2))"
    );
    // A `let` whose expression fails is not declared, but its uses are not reported again.
    let (_, errors) = resolve("let a = kk\noutput o vertical = a \"o\"\n");
    assert_eq!(errors, ["6:9: unknown name `kk`"]);
}

#[test]
fn constants_and_loops_build_names_and_a_clash_names_its_iteration() {
    let m = model(
        "const n = 2\nfor c in 1..=n {\n  coord z{c} vertical of b \"mass {c}\"\n}\nfor (s, x) in [(\"f\", l), (\"r\", -l)] {\n  let h_{s} = x\n  output o_{s} vertical at h_{s} = z{n} \"{s}\"\n}\n",
    );
    assert_eq!(names(&m.coords, |c| &c.name), ["z1", "z2"]);
    assert_eq!(m.coords[1].description, "mass 2");
    assert_eq!(names(&m.outputs, |o| &o.name), ["o_f", "o_r"]);
    let position = m.outputs[1].position.as_ref().unwrap();
    assert_eq!(show(&m, position), "(- l)");
    let source = format!("{HEAD}for c in 1..=2 {{\n  coord z vertical of b \"z\"\n}}\n");
    let (_, diagnostics) = resolve_diagnostics(&source);
    let [d] = diagnostics.as_slice() else {
        panic!("{diagnostics:?}")
    };
    assert_eq!(line_col(&source, d.span.start), (7, 9));
    assert_eq!(d.message, "duplicate name `z`");
    assert_eq!(d.label, "declared again here, at c = 2");
    assert_eq!(
        d.notes[0].message,
        "first declared here as a coordinate, at c = 1"
    );
}

#[test]
fn helpers_expand_at_the_call_and_integer_arguments_build_names() {
    let m = model(
        "coord z1 vertical of b \"z1\"\ncoord z2 vertical of b \"z2\"\ndef link(i) = k*(z{i+1} - z{i})^2\nspring link(1) + link(0 + 1)\n",
    );
    let terms: Vec<String> = m.energies[0]
        .terms
        .iter()
        .map(|t| show(&m, &t.value))
        .collect();
    assert_eq!(terms, ["(* k (^ (- z2 z1) 2))", "(* k (^ (- z2 z1) 2))"]);
    let (_, errors) =
        resolve("def f(x) = x\nlet a = f(1, 2)\nlet c = k(1)\nlet d = g(1)\nlet e = f\n");
    assert_eq!(
        errors,
        [
            "7:9: `f` takes 1 argument, found 2",
            "8:9: `k` is a parameter, not a helper",
            "9:9: unknown function `g`",
            "10:9: expected a scalar expression, found `f`, a helper definition",
        ]
    );
}

#[test]
fn bodies_are_placed_by_parameters_and_coordinates_belong_to_bodies() {
    let placed = HEAD.replace("body b \"body\"", "body b \"body\" at (0, 0, 0.5)");
    let (m, errors) = resolve_file(&format!(
        "{placed}body c \"car\" at (l/2, 0, 1) size (l, 3, 2)\ncoord th pitch of c \"pitch\"\n"
    ));
    assert_eq!(errors, Vec::<String>::new());
    let at = m.bodies[1].at.as_ref().unwrap();
    assert_eq!(show(&m, &at[0]), "(/ l 2)");
    assert!(m.bodies[0].size.is_none());
    assert_eq!((m.coords[0].motion, m.coords[0].body), (Motion::Pitch, 1));
    // The drawings place every body or none; the rule is checked once all are declared.
    let (_, errors) = resolve("body c \"car\" at (0, 0, 1)\n");
    assert_eq!(errors, ["5:6: body `b` has no position, while others have"]);
    let (_, errors) = resolve(
        "coord y sideways of b \"y\"\ncoord z vertical of k \"z\"\ncoord x vertical of car \"x\"\n",
    );
    assert_eq!(
        errors,
        [
            "6:9: unknown motion `sideways`",
            "7:21: `k` is a parameter, not a body",
            "8:21: unknown name `car`",
        ]
    );
}

#[test]
fn inputs_have_a_kind_a_rail_and_a_position_of_parameters() {
    let m = model("input zl vertical left at l \"left rail\"\ninput c cross_level at -l \"c\"\n");
    assert_eq!(m.inputs[0].kind, TrackInput::VerticalLeft);
    assert_eq!(show(&m, &m.inputs[0].position), "l");
    assert_eq!(m.inputs[1].kind, TrackInput::CrossLevel);
    let (_, errors) = resolve(
        "coord z vertical of b \"z\"\ninput u sideways at 0 \"u\"\ninput v gauge left at 0 \"v\"\ninput w vertical at z \"w\"\n",
    );
    assert_eq!(
        errors,
        [
            "7:9: unknown input kind `sideways`",
            "8:15: a gauge input has no rail",
            "9:21: `z` depends on the motion; a position (of an input or an output, or a body's place and size) is an expression of parameters",
        ]
    );
}

#[test]
fn outputs_are_displacements_of_coordinates() {
    let m = model("coord z vertical of b \"z\"\noutput nose vertical at l = z + l*z \"nose\"\n");
    let o = &m.outputs[0];
    assert_eq!(o.direction, Direction::Vertical);
    assert_eq!(show(&m, &o.value), "(+ z (* l z))");
    assert_eq!(o.position.as_ref().map(|p| show(&m, p)), Some("l".into()));
    let (_, errors) = resolve(
        "coord z vertical of b \"z\"\ninput zr vertical at 0 \"zr\"\noutput a up = z \"a\"\noutput c vertical = der(z) \"c\"\noutput d vertical = z - zr \"d\"\n",
    );
    assert_eq!(
        errors,
        [
            "8:10: unknown direction `up`",
            "9:21: a time derivative is not allowed here",
            "10:25: the track input `zr` inside an output",
        ]
    );
}

#[test]
fn energies_are_resolved_term_by_term_under_the_rules_of_their_block() {
    let m = model("coord z vertical of b \"z\"\nspring k*z^2 - 1/2*k*z^2\n");
    let e = &m.energies[0];
    let terms: Vec<String> = e.terms.iter().map(|t| show(&m, &t.value)).collect();
    assert_eq!(terms, ["(* k (^ z 2))", "(- (* (* (/ 1 2) k) (^ z 2)))"]);
    assert_eq!(show(&m, &e.value), format!("(+ {} {})", terms[0], terms[1]));
    let (m, errors) = resolve(
        "coord z vertical of b \"z\"\ninput zr vertical at 0 \"zr\"\nspring k*der(z)^2\nkinetic m*der(z)*zr\ngravity \"z\"\ndissipation der(der(z))\nspring k*z^2\n",
    );
    assert_eq!(
        errors,
        [
            "8:10: a velocity inside the spring energy",
            "9:18: the track input `zr` inside the kinetic energy",
            "10:9: the gravitational energy must be a scalar expression, found a string",
            "11:17: a time derivative is not allowed here",
        ]
    );
    // Only the block without an error is kept.
    assert_eq!(m.energies.len(), 1);
}

#[test]
fn forces_act_on_coordinates_declared_above() {
    let m = model("coord z vertical of b \"z\"\ncoord y lateral of b \"y\"\nforce y = -k*der(z)\n");
    assert_eq!(m.forces[0].coord, 1);
    assert_eq!(show(&m, &m.forces[0].value), "(* (- k) (der z))");
    let (_, errors) = resolve("force b = k\nforce q = k\n");
    assert_eq!(
        errors,
        [
            "6:7: `b` is a body, not a coordinate",
            "7:7: unknown name `q`"
        ]
    );
}

#[test]
fn the_declarations_for_the_analyses_refer_to_parameters_and_outputs() {
    let m = model(
        "param v = 36 km/h \"speed\"\ncoord z vertical of b \"z\"\noutput o vertical = z \"o\"\nrunning_speed v\ngroup g = k, m \"g\"\nplace p = o \"p\"\nreport o at 60 1/min \"r\"\n",
    );
    assert_eq!(m.running_speed, Some(3));
    assert_eq!(m.groups[0].params, [1, 0]);
    assert_eq!(m.places[0].outputs, [0]);
    assert_eq!((m.reports[0].output, m.reports[0].frequencies[0]), (0, 1.0));
    let (_, errors) = resolve("running_speed k\ngroup g = l, l \"g\"\nplace p = b \"p\"\n");
    assert_eq!(
        errors,
        [
            "6:15: the running speed `k` must be a speed, but its unit is `N/m`",
            "7:14: listed twice",
            "8:11: `b` is a body, not an output",
        ]
    );
}

#[test]
fn free_beam_is_written_out_in_elementary_functions() {
    // φ₂ is 2 at s = 0 and −2 at s = 1; a position is evaluated at the default values.
    let m = model(
        "coord z vertical of b \"z\"\noutput a vertical at free_beam(2, 0) = z \"a\"\noutput c vertical at free_beam(2, 1) = z \"c\"\n",
    );
    let defaults: Vec<f64> = m.params.iter().map(|p| p.value).collect();
    let at = |o: &Output| eval::of_parameters(o.position.as_ref().unwrap(), &defaults);
    assert!((at(&m.outputs[0]) - 2.0).abs() < 1e-9);
    assert!((at(&m.outputs[1]) + 2.0).abs() < 1e-6);
    let uses = show(&m, m.outputs[0].position.as_ref().unwrap());
    assert!(uses.contains("(cosh ") && uses.contains("(sin "), "{uses}");
    let (_, errors) =
        resolve("let a = free_beam(5, 1/2)\nlet c = free_beam(l, 1/2)\nlet d = free_beam(1)\n");
    assert_eq!(
        errors,
        [
            "6:19: a free–free beam has the modes 1 to 4 here, not 5",
            "7:19: the mode number must be an integer",
            "8:9: `free_beam` takes two arguments, found 1",
        ]
    );
}
