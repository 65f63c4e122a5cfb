//! The ride analysis on the compiled models: the fast modal sweep against the direct solve on
//! the 37-DOF coach, the 1-DOF model against its closed form, and the `ride` command as a user
//! runs it, including its refusals of bad input.

use std::f64::consts::PI;

use crate::support::cli::{json, run_error, scratch_dir, stdout, usage_error};

use railride::models::{one_dof, rajdhani37};
use railride::runtime::bands::log_spaced;
use railride::runtime::response::{IfUnstable, Method, sweep};
use railride::runtime::ride;
use railride::runtime::spectra::{FraClass, Track, TrackSpectrum};
use railride::runtime::{Component, Model, OperatingPoint};

#[test]
fn modal_sweep_equals_the_direct_solve_on_the_coach() {
    let model = Model::new(&rajdhani37::DEFINITION);
    let info = model.info();
    let track = Track::from(TrackSpectrum::Fra(FraClass::new(4).unwrap()));
    let point = OperatingPoint::new(model, track).unwrap();
    let frequencies = log_spaced(0.3, 100.0, 400).unwrap();
    let psd = |method| {
        let swept = sweep(point.system(), &frequencies, method, IfUnstable::Fail, None).unwrap();
        assert_eq!(swept.is_modal(), method == Method::Auto);
        swept.displacement_psd(point.spectrum()).unwrap()
    };
    let (fast, direct) = (psd(Method::Auto), psd(Method::Direct));
    for k in 0..info.outputs.len() {
        let column = direct.output(k);
        let scale = column.iter().fold(0.0_f64, |m, v| m.max(*v));
        for (i, &d) in column.iter().enumerate() {
            let a = fast.output(k)[i];
            assert!(
                (a - d).abs() <= 1e-9 * scale + 1e-7 * d,
                "output {k} at {} Hz: modal {a}, direct {d}",
                frequencies[i]
            );
        }
    }
}

#[test]
fn one_dof_acceleration_psd_has_the_closed_form() {
    let p = one_dof::Params {
        m: 120.0,
        k: 9e3,
        c: 150.0,
        g: 9.81,
    };
    let mut model = Model::with_values(&one_dof::DEFINITION, &p.values()).unwrap();
    let track = Track::default();
    let speed = 30.0;
    model.set_speed(speed).unwrap();
    let frequencies = [0.3, 1.0, 1.59, 3.0, 10.0, 40.0];
    let point = OperatingPoint::new(model, track).unwrap();
    let (spectra, modal) = ride::acceleration_psd(&point, &frequencies).unwrap();
    assert!(modal);
    let values = spectra.output(0);
    let temporal = track.at_speed(speed).unwrap();
    for (i, &f) in frequencies.iter().enumerate() {
        let w = 2.0 * PI * f;
        let h2 =
            (p.k * p.k + (p.c * w).powi(2)) / ((p.k - p.m * w * w).powi(2) + (p.c * w).powi(2));
        let expected = w.powi(4) * h2 * temporal.psd(Component::Vertical, f);
        assert!(
            (values[i] - expected).abs() <= 1e-10 * expected,
            "{f} Hz: {} vs {expected}",
            values[i]
        );
    }
}

#[test]
fn ride_prints_the_table_bands_and_indices() {
    let text = stdout(&["ride"]);
    for needle in [
        "rajdhani37 at 130.0 km/h",
        "Table 2",
        "PSD peaks",
        "8-hour reduced comfort boundary",
        "Judged uncomfortable",
        "Wz",
        "a_w m/s²",
        "N_MV ≈",
        "assumption",
    ] {
        assert!(text.contains(needle), "no `{needle}` in\n{text}");
    }
}

#[test]
fn ride_writes_csv_and_svg_files() {
    let dir = scratch_dir("ride-files");
    let path = dir.to_str().unwrap();
    stdout(&["ride", "--track", "fra:5", "--points", "300", "--out", path]);
    for file in [
        "psd.csv",
        "bands.csv",
        "vertical_psd.svg",
        "lateral_psd.svg",
        "vertical_bands.svg",
        "lateral_bands.svg",
    ] {
        let text = std::fs::read_to_string(dir.join(file)).unwrap();
        assert!(text.len() > 200, "{file} is almost empty");
        if file.ends_with(".svg") {
            assert!(text.contains("<svg") && text.contains("Hz"), "{file}");
        }
    }
    let psd = std::fs::read_to_string(dir.join("psd.csv")).unwrap();
    assert_eq!(psd.lines().count(), 301);
    assert!(psd.lines().next().unwrap().ends_with(",stable"), "{psd}");
    assert!(psd.lines().nth(1).unwrap().ends_with(",true"), "{psd}");
    assert!(
        psd.starts_with("frequency_hz,body_vertical_psd_m2s4_per_hz,"),
        "{psd}"
    );
    let bands = std::fs::read_to_string(dir.join("bands.csv")).unwrap();
    assert!(
        bands.starts_with(
            "output,direction,fc_hz,nominal_hz,rms_m_s2,limit_8h_m_s2,exceeds,stable\n"
        ),
        "{bands}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn ride_json_has_the_documented_shape() {
    let v = json(&[
        "ride", "--json", "--points", "200", "--track", "erri:low", "--speed", "110",
    ]);
    assert_eq!(v["model"], "rajdhani37");
    assert!((v["speed_kmh"].as_f64().unwrap() - 110.0).abs() < 1e-9);
    assert_eq!(v["track"], "erri:low");
    assert_eq!(v["frequencies_hz"].as_array().unwrap().len(), 200);
    let body = &v["outputs"]["body_vertical"];
    assert_eq!(body["psd"].as_array().unwrap().len(), 200);
    assert!(body["rms"].as_f64().unwrap() > 0.0);
    assert!(body["sperling_wz"].as_f64().unwrap() > 0.0);
    assert!(body["iso2631_weighted_rms"].as_f64().unwrap() > 0.0);
    let band = &body["bands"][5];
    for key in ["fc_hz", "rms", "limit_8h", "exceeds"] {
        assert!(!band[key].is_null(), "band without {key}");
    }
    // The report frequencies come from the model file, evaluated exactly there.
    let report = &v["reports"][0];
    assert_eq!(report["output"], "body_vertical");
    assert_eq!(report["description"], "the paper's Table 2");
    assert_eq!(
        report["frequencies_hz"],
        serde_json::json!([1.1, 3.0, 5.0, 8.0, 10.0])
    );
    assert!(v["en12299_n_mv_estimate"]["front_pivot"].as_f64().unwrap() > 0.0);
    assert_eq!(v["modal"], true);
}

#[test]
fn a_softer_damper_changes_the_lateral_ride_and_a_removed_one_is_refused() {
    let base = json(&["ride", "--json", "--points", "200"]);
    let softer = json(&["ride", "--json", "--points", "200", "--set", "c_bbf_y=5e3"]);
    let rms = |v: &serde_json::Value| v["outputs"]["body_lateral"]["rms"].as_f64().unwrap();
    assert!(rms(&softer).is_finite() && rms(&softer) != rms(&base));
    assert_eq!(softer["stable"], true);
    // Without its secondary lateral dampers the car body yaws unstably at 130 km/h.
    let error = run_error(&["ride", "--points", "200", "--set", "c_bbf_y=0"]);
    assert!(
        error.contains("unstable") && error.contains("car body yaw"),
        "{error}"
    );
}

#[test]
fn above_the_critical_speed_the_ride_is_refused_unless_allowed() {
    // The coach's critical speed is 169.8 km/h; at 200 km/h the car body yaw mode grows.
    for command in ["ride", "sensitivity"] {
        let error = run_error(&[command, "--speed", "200", "--points", "300"]);
        assert!(
            error.contains("the vehicle is unstable")
                && error.contains("200.0 km/h")
                && error.contains("mode `car body yaw`")
                && error.contains("Hz")
                && error.contains("--allow-unstable"),
            "{command}: {error}"
        );
        let args = [
            command,
            "--speed",
            "200",
            "--points",
            "300",
            "--allow-unstable",
        ];
        let allowed = json(&[&args[..], &["--json"]].concat());
        assert_eq!(allowed["stable"], false, "{command}");
        assert_eq!(allowed["stability"], "unstable", "{command}");
        assert_eq!(allowed["least_damped"]["name"], "car body yaw", "{command}");
        assert!(allowed["least_damped"]["real"].as_f64().unwrap() > 0.0);
        let text = stdout(&args);
        let first = text.lines().next().unwrap_or_default();
        assert!(
            first.contains("WARNING") && first.contains("unstable"),
            "{command}: {text}"
        );
    }
    // The files say so too.
    let dir = scratch_dir("unstable-files");
    let path = dir.to_str().unwrap();
    stdout(&[
        "ride",
        "--speed",
        "200",
        "--points",
        "300",
        "--allow-unstable",
        "--out",
        path,
    ]);
    let bands = std::fs::read_to_string(dir.join("bands.csv")).unwrap();
    assert!(
        bands.lines().skip(1).all(|l| l.ends_with(",false")),
        "{bands}"
    );
    let chart = std::fs::read_to_string(dir.join("vertical_psd.svg")).unwrap();
    assert!(chart.contains("UNSTABLE, no steady state"));
    std::fs::remove_dir_all(&dir).unwrap();
    let stable = json(&["ride", "--points", "300", "--json"]);
    assert_eq!(stable["stable"], true);
    assert_eq!(stable["stability"], "stable");
    assert!(stable["least_damped"]["damping_ratio"].as_f64().unwrap() > 0.0);
}

#[test]
fn a_model_without_report_frequencies_or_places_rides() {
    let v = json(&[
        "ride",
        "--model",
        "quarter_car",
        "--json",
        "--points",
        "200",
    ]);
    assert_eq!(v["reports"], serde_json::json!([]));
    assert!(v["table2"]["vertical"].is_null());
    assert!(v["outputs"]["body_vertical"]["rms"].as_f64().unwrap() > 0.0);
}

#[test]
fn bad_ride_input_is_a_one_line_error_with_exit_code_2() {
    let file = scratch_dir("not-a-dir");
    std::fs::write(&file, "x").unwrap();
    let unwritable = file.join("sub");
    for args in [
        vec!["ride", "--model", "nonesuch"],
        vec!["ride", "--set", "nonesuch=3"],
        vec!["ride", "--set", "m_c=0"],
        vec!["ride", "--set", "m_c=-5"],
        vec!["ride", "--set", "k_bbf_z=-1"],
        vec!["ride", "--speed", "0"],
        vec!["ride", "--speed", "-100"],
        vec!["ride", "--fmin", "20", "--fmax", "10"],
        vec!["ride", "--fmin", "0"],
        vec!["ride", "--points", "3"],
        vec!["ride", "--track", "fra:9"],
        vec!["ride", "--track", "power:abc:2"],
        vec!["ride", "--track", "bumpy"],
        vec!["ride", "--out", unwritable.to_str().unwrap()],
    ] {
        usage_error(&args);
    }
    std::fs::remove_file(&file).unwrap();
}

#[test]
fn a_grid_too_coarse_for_the_resonances_or_bands_is_refused_with_the_points_needed() {
    // 16 points from 0.5 Hz to 1 GHz gave an rms 19 % (quarter car) and 37 % (coach) off and
    // another comfort verdict. Now it is refused with the points needed; following the advice
    // (at most three times) gives an rms within 1 % of a grid of 20 000.
    let needed_in = |error: &str| {
        error
            .split("--points ")
            .nth(1)
            .and_then(|rest| rest.split_whitespace().next())
            .and_then(|n| n.parse::<u32>().ok())
            .unwrap_or_else(|| panic!("no --points in {error}"))
    };
    for model in ["quarter_car", "rajdhani37"] {
        let run = |points: u32| {
            let points = points.to_string();
            let args = [
                "ride", "--model", model, "--fmax", "1e9", "--points", &points, "--json",
            ];
            let out = crate::support::cli::railride(&args);
            match out.status.code() {
                Some(0) => Ok(serde_json::from_slice::<serde_json::Value>(&out.stdout).unwrap()),
                _ => Err(usage_error(&args)),
            }
        };
        let mut points = 16;
        let mut result = run(points);
        for _ in 0..3 {
            let Err(error) = &result else { break };
            assert!(error.contains("too coarse"), "{error}");
            points = needed_in(error);
            result = run(points);
        }
        let coarse = result.unwrap_or_else(|e| panic!("{model} at {points} points: {e}"));
        let fine = run(20_000).unwrap();
        for (name, output) in fine["outputs"].as_object().unwrap() {
            let (a, b) = (
                coarse["outputs"][name]["rms"].as_f64().unwrap(),
                output["rms"].as_f64().unwrap(),
            );
            assert!(
                (a / b - 1.0).abs() < 0.01,
                "{model} {name}: {a} vs {b} at {points} points"
            );
        }
    }
    // A lightly damped resonance needs two frequencies per half-power width 2ζ·f_n: the
    // quarter car's body mode (1.08 Hz, ζ = 0.228) over 0.5–100 Hz needs 24 (ratio 1.228).
    let error = usage_error(&[
        "sensitivity",
        "--model",
        "quarter_car",
        "--fmin",
        "0.5",
        "--fmax",
        "100",
        "--points",
        "20",
    ]);
    assert!(error.contains("the resonance at 1.0"), "{error}");
}
