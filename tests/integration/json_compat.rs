//! The JSON that scripts read is an interface: for rajdhani37, `ride --json`, `modes --json`,
//! `sensitivity --json` and `matrices --format json` must carry every key of the committed
//! samples in tests/samples/ with the same value (numbers to rounding). New keys may be added.
//! The samples were written by the release before the redesign of the model interface, with the
//! commands in [`CASES`]. modes.json was written again with the repaired eigenvectors (issue
//! 10): the old release counted the double real eigenvalue −14.79 1/s of the two bogie frames'
//! pitch as one complex mode with Im λ = 1.4e-12 rad/s where there are two, gave repeated modes
//! arbitrary shapes, and named symmetric pairs alike; every other eigenvalue of the new sample
//! agrees with the old one to 1e-8 of itself (the Im of the 0.9955-damped roll mode to 1.1e-8).
//! When rajdhani37 got a rail input under each wheel (issue 13), matrices.json's `inputs`,
//! `input_positions_m`, `Ku` and `Cu` were written again (12 inputs where there were 8; the
//! new columns are checked against hand-derived values in tests/rajdhani37.rs), and ride.json's
//! `track_description`, which now names the components and the axle coherence, and again when
//! its note on the default spectrum stopped naming "the paper" for every model (issue 20); every
//! number of ride.json and sensitivity.json is still the old release's.

use std::process::Command;

use serde_json::Value;

/// Each sample and the arguments that produced it.
const CASES: [(&str, &[&str]); 4] = [
    ("ride.json", &["ride", "--points", "100", "--json"]),
    ("modes.json", &["modes", "--json"]),
    (
        "sensitivity.json",
        &[
            "sensitivity",
            "--group",
            "secondary",
            "--points",
            "60",
            "--json",
        ],
    ),
    (
        "matrices.json",
        &["matrices", "--model", "rajdhani37", "--format", "json"],
    ),
];

/// Relative tolerance of a number, against the number itself or, inside an array of numbers,
/// against the largest of the array (a PSD's notches carry no relative accuracy). The samples'
/// spectra were computed from faer's eigenvectors, whose residual was 2.8e-9 for rajdhani37;
/// the repaired modal basis, the Hessenberg solve and the direct solve agree with each other to
/// 1.5e-9 and differ from the samples by up to 3e-9 of a spectrum's peak (1.2e-8 of a small
/// band's rms).
const TOLERANCE: f64 = 3e-8;

/// Collects every difference between the sample `expected` and `actual` at `path`.
fn compare(path: &str, expected: &Value, actual: &Value, scale: f64, problems: &mut Vec<String>) {
    match (expected, actual) {
        (Value::Object(e), Value::Object(a)) => {
            for (key, value) in e {
                match a.get(key) {
                    Some(found) => compare(&format!("{path}.{key}"), value, found, 0.0, problems),
                    None => problems.push(format!("{path}.{key}: missing")),
                }
            }
        }
        (Value::Array(e), Value::Array(a)) => {
            if e.len() != a.len() {
                problems.push(format!(
                    "{path}: {} elements, expected {}",
                    a.len(),
                    e.len()
                ));
                return;
            }
            let largest = e
                .iter()
                .filter_map(Value::as_f64)
                .fold(0.0_f64, |m, v| m.max(v.abs()));
            for (k, (x, y)) in e.iter().zip(a).enumerate() {
                compare(&format!("{path}[{k}]"), x, y, largest, problems);
            }
        }
        (Value::Number(e), Value::Number(a)) => {
            let (e, a) = (
                e.as_f64().unwrap_or(f64::NAN),
                a.as_f64().unwrap_or(f64::NAN),
            );
            let bound = TOLERANCE * e.abs().max(a.abs()).max(scale);
            if (e - a).abs() > bound || e.is_nan() || a.is_nan() {
                problems.push(format!("{path}: {a}, expected {e}"));
            }
        }
        (e, a) if e == a => {}
        (e, a) => problems.push(format!("{path}: {a}, expected {e}")),
    }
}

#[test]
fn json_outputs_keep_the_keys_and_values_of_the_samples() {
    let samples = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/samples");
    let mut problems = Vec::new();
    for (file, args) in CASES {
        let text = std::fs::read_to_string(format!("{samples}/{file}")).unwrap();
        let expected: Value = serde_json::from_str(&text).unwrap();
        let out = Command::new(env!("CARGO_BIN_EXE_railride"))
            .args(args)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let actual: Value = serde_json::from_slice(&out.stdout).unwrap();
        compare(file, &expected, &actual, 0.0, &mut problems);
    }
    let shown: Vec<&String> = problems.iter().take(20).collect();
    assert!(
        problems.is_empty(),
        "{} differences from the samples, the first:\n{shown:#?}",
        problems.len()
    );
}
