//! No command writes a `null`, a NaN or an infinity where a number belongs: every command's
//! JSON for every compiled model is searched, and the cases that once wrote them (a parameter
//! without influence on an output without response, an infinite matrix entry, a track level
//! that overflows) now give a word instead: an undefined elasticity, or an error naming the
//! figure.

use crate::support::cli::{json, railride, run_error, stdout, usage_error};

use serde_json::Value;

/// The paths of every `null` and every non-finite number in `value`.
fn holes(value: &Value, path: &str, found: &mut Vec<String>) {
    match value {
        Value::Null => found.push(path.to_string()),
        Value::Number(n) if !n.as_f64().is_some_and(f64::is_finite) => found.push(path.to_string()),
        Value::Array(items) => {
            for (i, v) in items.iter().enumerate() {
                holes(v, &format!("{path}[{i}]"), found);
            }
        }
        Value::Object(map) => {
            for (k, v) in map {
                holes(v, &format!("{path}.{k}"), found);
            }
        }
        _ => {}
    }
}

fn assert_complete(args: &[&str]) {
    let text = stdout(args);
    assert!(!text.contains("null") && !text.contains("NaN"), "{args:?}");
    let value: Value = serde_json::from_str(&text).unwrap();
    let mut found = Vec::new();
    holes(&value, "", &mut found);
    assert!(found.is_empty(), "{args:?}: {found:?}");
}

#[test]
fn every_commands_json_for_every_model_is_complete() {
    assert_complete(&["models", "--json"]);
    let models = json(&["models", "--json"]);
    for model in models.as_array().unwrap() {
        let name = model["model"].as_str().unwrap();
        assert_complete(&["matrices", "--model", name, "--format", "json"]);
        assert_complete(&[
            "matrices",
            "--model",
            name,
            "--format",
            "json",
            "--symbolic",
        ]);
        assert_complete(&["modes", "--model", name, "--json"]);
        // A model without track inputs has no ride (refused, see below).
        if model["inputs"].as_array().is_some_and(|i| i.is_empty()) {
            continue;
        }
        // 300 points resolve the least-damped resonance of every model (train3's 1.79 Hz;
        // rajdhani37_flex's second bending at 27.5 Hz needs 246).
        assert_complete(&["ride", "--model", name, "--points", "300", "--json"]);
        // --allow-unstable: a −20 % wheelbase makes the coach hunt at 130 km/h.
        assert_complete(&[
            "sensitivity",
            "--model",
            name,
            "--points",
            "300",
            "--allow-unstable",
            "--json",
        ]);
    }
    assert_complete(&["modes", "--speeds", "100:200:25", "--json"]);
    assert_complete(&["modes", "--speeds", "10:50:20", "--json"]);
    assert_complete(&[
        "ride",
        "--speed",
        "200",
        "--allow-unstable",
        "--points",
        "300",
        "--json",
    ]);
    assert_complete(&["ride", "--track", "erri:high", "--points", "100", "--json"]);
    // A short, coarse run in time (the simulation's cost in the test build).
    assert_complete(&["simulate", "--duration", "10", "--rate", "20", "--json"]);
}

#[test]
fn an_output_without_response_has_undefined_elasticities_not_nan() {
    // Under the cross-level alone, the symmetric car body does not move vertically.
    let args = [
        "sensitivity",
        "--track",
        "fra:5",
        "--components",
        "cross-level",
        "--params",
        "c_bbf_z",
    ];
    let text = stdout(&args);
    assert!(!text.contains("NaN"), "{text}");
    assert!(text.contains("undefined (no response)"), "{text}");
    assert!(
        text.contains("none: body_vertical does not respond to the track"),
        "{text}"
    );
    let v = json(&[&args[..], &["--json"]].concat());
    assert_eq!(v["no_response"], serde_json::json!(["body_vertical"]));
    let elasticity = v["studies"][0]["elasticity"].as_object().unwrap();
    assert!(!elasticity.contains_key("body_vertical") && elasticity.contains_key("body_lateral"));
    // A model without track inputs has nothing to analyse the ride of: refused, naming what
    // it lacks.
    let e = usage_error(&["ride", "--model", "pendulum", "--allow-unstable"]);
    assert!(e.contains("declares no track inputs"), "{e}");
}

#[test]
fn figures_that_do_not_exist_are_errors_that_name_them() {
    // Creep damping ∝ 1/V overflows at a speed of 1e-320 m/s.
    let error = run_error(&[
        "matrices",
        "--model",
        "wheelset",
        "--set",
        "speed=1e-320m/s",
        "--format",
        "json",
    ]);
    assert!(error.contains("C[y][y] is inf"), "{error}");
    // A track level of 1e300 m²·rad/m overflows the spectra.
    let out = railride(&["ride", "--track", "power:1e300:2", "--json"]);
    let error = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{error}");
    assert!(out.stdout.is_empty());
    assert!(error.contains("is inf, not a finite number"), "{error}");
}
