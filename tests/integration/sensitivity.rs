//! The sensitivity study on the coach: exact elasticities from the symbolic derivatives agree
//! with central finite differences of the ride analysis, and the 0 % step is the ride analysis.

use railride::models::rajdhani37;
use railride::runtime::bands::log_spaced;
use railride::runtime::response::IfUnstable;
use railride::runtime::ride;
use railride::runtime::sensitivity::{StudySpec, one_at_a_time};
use railride::runtime::spectra::{AxleCoherence, Track, TrackSpectrum};
use railride::runtime::{Model, OperatingPoint};

use crate::support::cli::{json, scratch_dir, stdout, usage_error};

fn spec(model: &Model, parameters: &[&str], steps: Vec<f64>) -> StudySpec {
    let info = model.info();
    let index = |name: &str| info.parameter_index(name).unwrap();
    StudySpec {
        parameters: parameters.iter().map(|p| index(p)).collect(),
        steps,
        outputs: vec![0, 1],
        frequencies: log_spaced(1.1, 15.0, 600).unwrap(),
        if_unstable: IfUnstable::Fail,
    }
}

#[test]
fn exact_elasticities_agree_with_central_differences() {
    let model = Model::new(&rajdhani37::DEFINITION);
    let names = [
        "m_c", "k_bbf_z", "c_bbf_y", "k_bfwa_y", "x46", "i_cz", "speed",
    ];
    check_elasticities(&model, &names, Track::default());
    // Both rails (the cross-level weights ±½ on the rail inputs), with and without the delays
    // that the wheelbase and the speed move.
    let fra5: TrackSpectrum = "fra:5".parse().unwrap();
    for coherence in [AxleCoherence::Full, AxleCoherence::InPhase] {
        let names = ["k_bfwa_z", "c_bbf_y", "x46", "speed"];
        check_elasticities(&model, &names, Track::from(fra5).with_coherence(coherence));
    }
}

/// The exact elasticities of `names` on `track` against central differences of ±1e-4.
fn check_elasticities(model: &Model, names: &[&str], track: Track) {
    let h = 1e-4;
    let spec = spec(model, names, vec![-h, 0.0, h]);
    let point = OperatingPoint::new(model.clone(), track).unwrap();
    let study = one_at_a_time(&point, &spec).unwrap();
    for s in &study.studies {
        let name = model.info().parameters[s.parameter].name;
        for o in 0..2 {
            let (down, base, up) = (
                &s.steps[0].figures,
                &s.steps[1].figures,
                &s.steps[2].figures,
            );
            let fd_rms = (up.rms[o] - down.rms[o]) / (2.0 * h * base.rms[o]);
            let fd_wz = (up.sperling_wz[o] - down.sperling_wz[o]) / (2.0 * h * base.sperling_wz[o]);
            let (e_rms, e_wz) = (s.elasticity_rms[o].unwrap(), s.elasticity_wz[o].unwrap());
            assert!(
                (e_rms - fd_rms).abs() <= 1e-3 * fd_rms.abs().max(0.01),
                "{name}, output {o} ({}): rms elasticity exact {e_rms}, central difference {fd_rms}",
                track.coherence()
            );
            assert!(
                (e_wz - fd_wz).abs() <= 1e-3 * fd_wz.abs().max(0.01),
                "{name}, output {o} ({}): Wz elasticity exact {e_wz}, central difference {fd_wz}",
                track.coherence()
            );
        }
    }
}

#[test]
fn the_zero_step_is_the_ride_analysis() {
    let model = Model::new(&rajdhani37::DEFINITION);
    let spec = spec(&model, &["k_bbf_z"], vec![-0.2, 0.0, 0.2]);
    let point = OperatingPoint::new(model, Track::default()).unwrap();
    let study = one_at_a_time(&point, &spec).unwrap();
    let analysis = ride::analyse(&point, &spec.frequencies, IfUnstable::Fail).unwrap();
    let zero = &study.studies[0].steps[1];
    assert_eq!(zero.relative, 0.0);
    for o in 0..2 {
        let reference = &analysis.outputs[o];
        for (a, b) in zero.figures.psd[o].iter().zip(&reference.psd) {
            assert!((a - b).abs() <= 1e-12 * b.abs(), "{a} vs {b}");
        }
        assert!((zero.figures.rms[o] - reference.rms).abs() <= 1e-12 * reference.rms);
        assert!(
            (zero.figures.sperling_wz[o] - reference.sperling_wz).abs()
                <= 1e-12 * reference.sperling_wz
        );
    }
    // A stiffer secondary suspension changes the vertical ride.
    let up = &study.studies[0].steps[2].figures;
    assert!((up.rms[0] - zero.figures.rms[0]).abs() > 1e-6 * zero.figures.rms[0]);
}

#[test]
fn sensitivity_prints_the_ranking_and_writes_plots() {
    let dir = scratch_dir("sensitivity-files");
    let text = stdout(&[
        "sensitivity",
        "--group",
        "secondary",
        "--points",
        "300",
        "--out",
        dir.to_str().unwrap(),
    ]);
    for needle in [
        "Ranking by influence on vertical ride",
        "Ranking by influence on lateral ride",
        "to improve",
        "at       1.1         3         5         8        10 Hz",
    ] {
        assert!(text.contains(needle), "no `{needle}` in\n{text}");
    }
    for file in [
        "summary.csv",
        "k_bbf_z_psd.csv",
        "k_bbf_z_vertical.svg",
        "c_bbf_y_lateral.svg",
        "tornado_vertical.svg",
        "tornado_lateral.svg",
    ] {
        assert!(dir.join(file).exists(), "no {file}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn sensitivity_json_has_the_documented_shape() {
    let v = json(&[
        "sensitivity",
        "--params",
        "m_c,x46",
        "--steps",
        "-10,0,10",
        "--points",
        "100",
        "--json",
    ]);
    assert_eq!(
        v["outputs"],
        serde_json::json!(["body_vertical", "body_lateral"])
    );
    assert_eq!(v["frequencies_hz"].as_array().unwrap().len(), 100);
    let study = &v["studies"][1];
    assert_eq!(study["parameter"], "x46");
    assert_eq!(study["base_value"], 1.448);
    assert_eq!(study["steps"][0]["relative"], -0.1);
    let step = &study["steps"][0];
    assert_eq!(step["psd"]["body_lateral"].as_array().unwrap().len(), 100);
    assert_eq!(
        step["report_psd"]["body_lateral"].as_array().unwrap().len(),
        5
    );
    assert!(study["steps"][2]["rms"]["body_vertical"].as_f64().unwrap() > 0.0);
    assert!(
        study["steps"][2]["sperling_wz"]["body_lateral"]
            .as_f64()
            .unwrap()
            > 0.0
    );
    assert!(study["elasticity"]["body_vertical"].is_f64());
}

#[test]
fn a_model_without_groups_studies_every_parameter() {
    let v = json(&[
        "sensitivity",
        "--model",
        "quarter_car",
        "--points",
        "100",
        "--json",
    ]);
    let studied: Vec<&str> = v["studies"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["parameter"].as_str().unwrap())
        .collect();
    assert_eq!(studied, ["m_s", "m_u", "k_s", "c_s", "k_t", "c_t", "g"]);
    assert_eq!(v["outputs"], serde_json::json!(["body_vertical"]));
}

#[test]
fn bad_sensitivity_input_is_a_one_line_error_with_exit_code_2() {
    for args in [
        vec!["sensitivity", "--params", "m_c,nonesuch"],
        vec!["sensitivity", "--group", "wheels"],
        vec![
            "sensitivity",
            "--model",
            "quarter_car",
            "--group",
            "secondary",
        ],
        vec!["sensitivity", "--steps", "-20,abc"],
        vec!["sensitivity", "--steps", "-150,0"],
        vec!["sensitivity", "--params", "m_c", "--group", "primary"],
        vec!["sensitivity", "--fmin", "15", "--fmax", "1"],
    ] {
        usage_error(&args);
    }
}
