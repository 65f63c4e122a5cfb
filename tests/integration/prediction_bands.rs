//! Prediction bands from a fit: `ride --parameters FIT.json` propagates the covariance of the
//! fitted parameters' logarithms through the exact elasticities. On the quarter car, with k_s
//! and c_s known to 3 % and 4 % (correlated 0.4), the propagated standard errors of the rms
//! acceleration and of Wz equal the scatter of those figures over 1000 parameter sets drawn from
//! that covariance, each analysed by the library, within 5 %. A fitted track level is the level
//! the ride runs at, and a fit made at another speed or on another track is refused or named.

use railride::models::quarter_car;
use railride::runtime::bands::log_spaced;
use railride::runtime::response::IfUnstable;
use railride::runtime::ride;
use railride::runtime::spectra::Track;
use railride::runtime::{Model, OperatingPoint};

use crate::support::cli::{json, scratch_dir, usage_error};

#[test]
fn propagated_standard_errors_are_the_scatter_over_draws_from_the_covariance() {
    let (sd_k, sd_c, rho): (f64, f64, f64) = (0.03, 0.04, 0.4);
    let (k_fit, c_fit) = (22_000.0, 1_400.0);
    let dir = scratch_dir("prediction_bands");
    std::fs::create_dir_all(&dir).unwrap();
    let fit = dir.join("fit.json");
    let text = quarter_car_fit(k_fit, c_fit, (sd_k, sd_c, rho));
    std::fs::write(&fit, text.to_string()).unwrap();
    let v = json(&[
        "ride",
        "--model",
        "quarter_car",
        "--parameters",
        fit.to_str().unwrap(),
        "--json",
    ]);
    let output = &v["outputs"]["body_vertical"];
    let (rms, rms_se) = (
        output["rms"].as_f64().unwrap(),
        output["rms_std_error"].as_f64().unwrap(),
    );
    let (wz, wz_se) = (
        output["sperling_wz"].as_f64().unwrap(),
        output["sperling_wz_std_error"].as_f64().unwrap(),
    );

    // 1000 draws of (ln k_s, ln c_s) by the Cholesky factor of the covariance.
    let l11 = sd_k;
    let l21 = rho * sd_c;
    let l22 = sd_c * (1.0 - rho * rho).sqrt();
    let mut random = crate::support::random::Random::new(0x9e37_79b9_7f4a_7c15);
    let frequencies = log_spaced(0.5, 100.0, 400).unwrap();
    let base = Model::new(&quarter_car::DEFINITION);
    let (mut rms_values, mut wz_values) = (Vec::new(), Vec::new());
    for _ in 0..1000 {
        let (a, b) = (random.normal(), random.normal());
        let mut model = base.clone();
        model.set("k_s", k_fit * (l11 * a).exp()).unwrap();
        model.set("c_s", c_fit * (l21 * a + l22 * b).exp()).unwrap();
        let point = OperatingPoint::new(model, Track::default()).unwrap();
        let analysis = ride::analyse(&point, &frequencies, IfUnstable::Fail).unwrap();
        rms_values.push(analysis.outputs[0].rms);
        wz_values.push(analysis.outputs[0].sperling_wz);
    }
    // Relative scatters: the library's grid here is not the command's, the relative errors are
    // the same on both.
    let relative_sd = |x: &[f64]| {
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt() / mean
    };
    let (rms_scatter, wz_scatter) = (relative_sd(&rms_values), relative_sd(&wz_values));
    let (rms_se, wz_se) = (rms_se / rms, wz_se / wz);
    println!(
        "rms ± {rms_se:.5} relative (draws {rms_scatter:.5}), Wz ± {wz_se:.5} (draws {wz_scatter:.5})"
    );
    assert!(
        (rms_se / rms_scatter - 1.0).abs() < 0.05,
        "{rms_se} vs {rms_scatter}"
    );
    assert!(
        (wz_se / wz_scatter - 1.0).abs() < 0.05,
        "{wz_se} vs {wz_scatter}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A whole fit.json of the quarter car, as `fit --out` writes it, at 130 km/h on the default
/// track, with k_s and c_s fitted to `k_fit` and `c_fit` and the covariance of their logarithms
/// given by their relative standard errors and correlation.
fn quarter_car_fit(
    k_fit: f64,
    c_fit: f64,
    (sd_k, sd_c, rho): (f64, f64, f64),
) -> serde_json::Value {
    let covariance = [
        [sd_k * sd_k, rho * sd_k * sd_c],
        [rho * sd_k * sd_c, sd_c * sd_c],
    ];
    let parameter = |name: &str, unit: &str, fitted: f64, sd: f64| {
        serde_json::json!({
            "name": name, "unit": unit, "initial": fitted, "fitted": fitted,
            "std_error": sd * fitted, "identified": true, "lower": fitted / 10.0,
            "upper": fitted * 10.0, "at_bound": false,
        })
    };
    serde_json::json!({
        "model": "quarter_car",
        "speed_kmh": 130.0,
        "track": "default",
        "track_description": "the default power law",
        "components": ["vertical", "alignment"],
        "axle_coherence": "full",
        "track_assumed": true,
        "measured": "by hand",
        "fmin_hz": 0.5,
        "fmax_hz": 40.0,
        "residuals": 1000,
        "parameters": [
            parameter("k_s", "N/m", k_fit, sd_k),
            parameter("c_s", "N*s/m", c_fit, sd_c),
        ],
        "correlated": ["k_s", "c_s"],
        "correlation": [[1.0, rho], [rho, 1.0]],
        "variables": ["k_s", "c_s"],
        "covariance": covariance,
        "undetermined": [],
        "determined": [],
        "misfit_before": 0.1,
        "misfit_after": 0.05,
        "adequacy": {"expected_misfit": 0.05, "degrees_of_freedom": 60.0, "ratio": 1.0, "adequate": true},
        "iterations": 5,
        "refused": 0,
        "scanned": 10,
        "converged": true,
        "seconds": 0.1,
    })
}

#[test]
fn a_fitted_track_level_is_the_level_the_ride_runs_at() {
    // The system is linear: a track level of 2 on the PSD makes every acceleration PSD twice
    // and every rms √2 times the rms at level 1 at the same parameters, Wz 2^0.15 times.
    let dir = scratch_dir("prediction_bands_level");
    std::fs::create_dir_all(&dir).unwrap();
    let (plain, levelled) = (dir.join("plain.json"), dir.join("levelled.json"));
    let mut text = quarter_car_fit(22_000.0, 1_400.0, (0.03, 0.04, 0.4));
    std::fs::write(&plain, text.to_string()).unwrap();
    text["track_level"] = serde_json::json!({"factor": 2.0, "std_error": 0.1, "identified": true});
    text["variables"] = serde_json::json!(["k_s", "c_s", "track_level"]);
    text["covariance"] = serde_json::json!([
        [9e-4, 4.8e-4, 0.0],
        [4.8e-4, 1.6e-3, 0.0],
        [0.0, 0.0, 2.5e-3]
    ]);
    std::fs::write(&levelled, text.to_string()).unwrap();
    let ride = |fit: &std::path::Path| {
        json(&[
            "ride",
            "--model",
            "quarter_car",
            "--parameters",
            fit.to_str().unwrap(),
            "--json",
        ])
    };
    let (a, b) = (ride(&plain), ride(&levelled));
    assert_eq!(b["track_psd_factor"], 2.0);
    assert!(a.get("track_psd_factor").is_none());
    assert!(
        b["track_description"]
            .as_str()
            .unwrap()
            .contains("at 2.000 times its PSD")
    );
    let figure =
        |v: &serde_json::Value, key: &str| v["outputs"]["body_vertical"][key].as_f64().unwrap();
    let rms_ratio = figure(&b, "rms") / figure(&a, "rms");
    let wz_ratio = figure(&b, "sperling_wz") / figure(&a, "sperling_wz");
    assert!((rms_ratio / 2f64.sqrt() - 1.0).abs() < 1e-9, "{rms_ratio}");
    assert!(
        (wz_ratio / 2f64.powf(0.15) - 1.0).abs() < 1e-9,
        "{wz_ratio}"
    );
    // The level's own error (5 % on the PSD) widens the rms band by its elasticity 0.5:
    // √(se_a² + (0.5·0.05)²) relative.
    let se = |v: &serde_json::Value| figure(v, "rms_std_error") / figure(v, "rms");
    let expected = (se(&a).powi(2) + 0.025f64.powi(2)).sqrt();
    assert!(
        (se(&b) / expected - 1.0).abs() < 1e-6,
        "{} vs {expected}",
        se(&b)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_fit_made_at_another_speed_or_track_is_refused_or_named() {
    let dir = scratch_dir("prediction_bands_elsewhere");
    std::fs::create_dir_all(&dir).unwrap();
    let fit = dir.join("fit.json");
    std::fs::write(
        &fit,
        quarter_car_fit(22_000.0, 1_400.0, (0.03, 0.04, 0.4)).to_string(),
    )
    .unwrap();
    let file = fit.to_str().unwrap();
    // `ride --model quarter_car --parameters FIT` and the options of the run.
    let ride = |extra: &[&'static str]| {
        let mut args = vec!["ride", "--model", "quarter_car", "--parameters", file];
        args.extend(extra);
        args
    };
    let e = usage_error(&ride(&["--speed", "160"]));
    assert!(
        e.contains("the fit was made at 130.0 km/h, this run is at 160.0 km/h")
            && e.contains("--force"),
        "{e}"
    );
    let e = usage_error(&ride(&["--track", "fra:4"]));
    assert!(
        e.contains("the fit was made on track default, this run is on fra:4"),
        "{e}"
    );
    let v = json(&ride(&["--speed", "160", "--force", "--json"]));
    assert_eq!(v["speed_kmh"], 160.0);
    let notes = v["fit_differences"].as_array().unwrap();
    assert_eq!(notes.len(), 1, "{notes:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}
