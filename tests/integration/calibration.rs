//! Calibration proven on data the test makes: `railride simulate` of rajdhani37 with
//! c_bbf_z −30 % and k_bfwa_y +25 % (600 s, seed 1) written to CSV, then `railride fit` from the
//! model's values on that CSV. The tolerance comes from the record: each parameter within four of
//! the standard errors that the fit derives from the record's own residual scatter (which falls
//! as 1/√T with the record's length T), and the misfit down to the record's own scatter, the
//! misfit of `compare` at the true values, which `compare` judges explained by the model where
//! at the model file's values it does not. k_bbf_y, next to the 1 MN·s/m lateral damper, is fitted
//! too: the record identifies it far less well, and the fit says so by its standard error.

use crate::support::cli::{json, scratch_dir, usage_error};

#[test]
fn fit_recovers_perturbed_dampers_and_stiffnesses_from_a_simulated_record() {
    let dir = scratch_dir("calibration");
    let out = dir.join("run");
    let (c_true, k_true) = (0.7 * 58_900.0, 1.25 * 11.5e6);
    let c_set = format!("c_bbf_z={c_true}");
    let k_set = format!("k_bfwa_y={k_true}");
    json(&[
        "simulate",
        "--duration",
        "600",
        "--set",
        &c_set,
        "--set",
        &k_set,
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    let csv = out.join("acceleration.csv");
    let csv = csv.to_str().unwrap();
    let v = json(&[
        "fit",
        "--measured",
        csv,
        "--params",
        "c_bbf_z,k_bfwa_y,k_bbf_y",
        "--json",
    ]);
    let parameter = |name: &str| {
        v["parameters"]
            .as_array()
            .unwrap()
            .iter()
            .find(|p| p["name"] == name)
            .unwrap()
            .clone()
    };
    for (name, truth) in [
        ("c_bbf_z", c_true),
        ("k_bfwa_y", k_true),
        ("k_bbf_y", 0.2066e6),
    ] {
        let p = parameter(name);
        let fitted = p["fitted"].as_f64().unwrap();
        let sd = p["std_error"].as_f64().unwrap();
        println!(
            "{name}: true {truth:.5e}, fitted {fitted:.5e} ± {sd:.2e} ({:+.2} standard errors)",
            (fitted - truth) / sd
        );
        assert!(
            (fitted - truth).abs() <= 4.0 * sd,
            "{name}: {fitted} ± {sd} vs {truth}"
        );
    }
    // The two perturbed parameters are found to a fraction of a per cent, k_bbf_y only to some
    // per cent: its relative standard error is more than ten times theirs.
    let relative = |name: &str| {
        let p = parameter(name);
        p["std_error"].as_f64().unwrap() / p["fitted"].as_f64().unwrap()
    };
    assert!(relative("c_bbf_z") < 0.01 && relative("k_bfwa_y") < 0.01);
    assert!(relative("k_bbf_y") > 10.0 * relative("c_bbf_z").max(relative("k_bfwa_y")));
    // The misfit falls from the default model's to the record's own scatter.
    let truth = json(&[
        "compare",
        "--measured",
        csv,
        "--set",
        &c_set,
        "--set",
        &k_set,
        "--json",
    ]);
    let outputs = truth["outputs"].as_object().unwrap();
    let scatter = (outputs
        .values()
        .map(|o| o["misfit"].as_f64().unwrap().powi(2))
        .sum::<f64>()
        / outputs.len() as f64)
        .sqrt();
    let (before, after) = (
        v["misfit_before"].as_f64().unwrap(),
        v["misfit_after"].as_f64().unwrap(),
    );
    println!("misfit {before:.4} -> {after:.4}; at the true values {scatter:.4}");
    // `compare` judges a record as the fit does: at the true values the model explains it, at
    // the model file's values (the misfit the fit starts from) it does not.
    assert_eq!(truth["adequate"], true, "{truth}");
    let expected = truth["expected_misfit"].as_f64().unwrap();
    assert!(scatter <= 1.5 * expected, "{scatter} vs {expected}");
    let default = json(&["compare", "--measured", csv, "--json"]);
    assert_eq!(default["adequate"], false);
    assert_eq!(default["outputs"]["body_vertical"]["adequate"], false);
    assert!(before > 5.0 * scatter);
    assert!(after <= scatter * 1.001, "{after} vs {scatter}");
    assert!(
        after >= 0.95 * scatter,
        "{after} vs {scatter}: fitted below the noise?"
    );
    // The deviance the fit minimises falls with the misfit.
    let deviance = |key: &str| v[key].as_f64().unwrap();
    assert!(
        deviance("deviance_before") > 5.0 * deviance("deviance_after")
            && deviance("deviance_after") > 0.0,
        "{v}"
    );
    for key in ["correlation", "iterations", "seconds", "refused"] {
        assert!(v.get(key).is_some(), "{key}");
    }
    // Bad requests are usage errors.
    for args in [
        &["fit", "--measured", csv, "--params", "nonsense"][..],
        &[
            "fit",
            "--measured",
            csv,
            "--params",
            "c_bbf_z",
            "--bounds",
            "c_bbf_z=1:2",
        ],
        &[
            "fit",
            "--measured",
            csv,
            "--params",
            "c_bbf_z",
            "--bounds",
            "k_s=1:2",
        ],
        &[
            "fit",
            "--measured",
            csv,
            "--params",
            "c_bbf_z",
            "--fmin",
            "0.1",
        ],
        &[
            "fit",
            "--measured",
            csv,
            "--params",
            "c_bbf_z",
            "--bounds",
            "c_bbf_z=1e4:1e5",
            "--bounds",
            "c_bbf_z=2e4:1e5",
        ],
    ] {
        usage_error(args);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
