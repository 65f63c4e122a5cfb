//! Prediction bands from a fit: `ride --parameters FIT.json` propagates the covariance of the
//! fitted parameters' logarithms through the exact elasticities. On the quarter car, with k_s
//! and c_s known to 3 % and 4 % (correlated 0.4), the propagated standard errors of the rms
//! acceleration and of Wz equal the scatter of those figures over 1000 parameter sets drawn from
//! that covariance, each analysed by the library, within 5 %.

use railride::models::quarter_car;
use railride::runtime::bands::log_spaced;
use railride::runtime::response::IfUnstable;
use railride::runtime::ride;
use railride::runtime::spectra::Track;
use railride::runtime::{Model, OperatingPoint};

use crate::support::cli::{json, scratch_dir};

#[test]
fn propagated_standard_errors_are_the_scatter_over_draws_from_the_covariance() {
    let (sd_k, sd_c, rho): (f64, f64, f64) = (0.03, 0.04, 0.4);
    let covariance = [
        [sd_k * sd_k, rho * sd_k * sd_c],
        [rho * sd_k * sd_c, sd_c * sd_c],
    ];
    let (k_fit, c_fit) = (22_000.0, 1_400.0);
    let dir = scratch_dir("prediction_bands");
    std::fs::create_dir_all(&dir).unwrap();
    let fit = dir.join("fit.json");
    // A whole fit.json, as `fit --out` writes it, with the values and covariance of the test.
    let parameter = |name: &str, unit: &str, fitted: f64, sd: f64| {
        serde_json::json!({
            "name": name, "unit": unit, "initial": fitted, "fitted": fitted,
            "std_error": sd * fitted, "identified": true, "lower": fitted / 10.0,
            "upper": fitted * 10.0, "at_bound": false,
        })
    };
    let text = serde_json::json!({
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
    });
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
