//! What fit claims, checked against what it cannot know: the scatter of its results over
//! records of different seeds (the mean within two standard errors of the truth, the reported
//! standard error that scatter), parameters that the record cannot separate (named as not
//! identified, with the combination it determines), a misfit with a narrow valley far from the
//! start (the running speed), and a record that the model does not explain at all.

use railride::models::rajdhani37;
use railride::runtime::calibrate::{Fit, FitSpec, WelchWindow, band_indices, fit};
use railride::runtime::signal::{welch, welch_degrees_of_freedom};
use railride::runtime::simulate::{RunSettings, simulated_ride};
use railride::runtime::spectra::Track;
use railride::runtime::{Model, OperatingPoint};

use crate::support::cli::{json, scratch_dir, stdout};

/// The fit of c_bbf_z and k_bfwa_y, from 0.8 and 1.2 times their values, to a record of the
/// default model of `duration` s at 100 Hz drawn from `seed`, over 0.5–40 Hz in 10-s segments.
fn fit_of_seed(duration: f64, seed: u64) -> Fit {
    fit_from(duration, seed, &[("c_bbf_z", 0.8), ("k_bfwa_y", 1.2)])
}

/// The fit of the parameters `started` (each from its factor times its value) to a record of the
/// default model of `duration` s at 100 Hz drawn from `seed`, over 0.5–40 Hz in 10-s segments.
fn fit_from(duration: f64, seed: u64, started: &[(&str, f64)]) -> Fit {
    let model = Model::new(&rajdhani37::DEFINITION);
    let truth = OperatingPoint::new(model.clone(), Track::default()).unwrap();
    // 100 Hz: the band fitted ends at 0.4 times the rate.
    let settings = RunSettings {
        duration,
        seed,
        rate: 100.0,
        ..RunSettings::default()
    };
    let run = simulated_ride(&truth, &settings, &mut |_| {}).unwrap();
    let segment = (settings.segment * settings.rate) as usize;
    let outputs: Vec<usize> = (0..model.info().outputs.len()).collect();
    let mut frequencies = Vec::new();
    let measured = outputs
        .iter()
        .map(|&o| {
            let (f, g) = welch(&run.response.acceleration[o], settings.rate, segment).unwrap();
            let inside = band_indices(&f, 0.5, 40.0).unwrap();
            frequencies = inside.iter().map(|&i| f[i]).collect();
            inside.iter().map(|&i| g[i]).collect()
        })
        .collect();
    let mut start = model.clone();
    let parameters: Vec<usize> = started
        .iter()
        .map(|&(name, factor)| {
            start
                .set(name, factor * model.value(name).unwrap())
                .unwrap();
            model.info().parameter_index(name).unwrap()
        })
        .collect();
    let spec = FitSpec {
        bounds: parameters
            .iter()
            .map(|&i| (model.values()[i] / 10.0, model.values()[i] * 10.0))
            .collect(),
        parameters,
        fit_track_level: false,
        outputs,
        measured,
        frequencies,
        window: WelchWindow::new(segment, settings.rate),
        degrees_of_freedom: welch_degrees_of_freedom(run.response.acceleration[0].len(), segment),
    };
    fit(
        &OperatingPoint::new(start, Track::default()).unwrap(),
        &spec,
    )
    .unwrap()
}

#[test]
fn the_fit_is_unbiased_and_its_errors_are_its_scatter_over_seeds() {
    let model = Model::new(&rajdhani37::DEFINITION);
    let truths = [
        model.value("c_bbf_z").unwrap(),
        model.value("k_bfwa_y").unwrap(),
    ];
    for duration in [30.0, 300.0] {
        let seeds: Vec<u64> = (1..=20).collect();
        let fits = fits_of_seeds(&seeds, |s| fit_of_seed(duration, s));
        for (a, truth) in truths.iter().enumerate() {
            let values: Vec<f64> = fits.iter().map(|f| f.parameters[a].fitted).collect();
            let errors: Vec<f64> = fits
                .iter()
                .map(|f| f.parameters[a].std_error.expect("identified"))
                .collect();
            let n = values.len() as f64;
            let mean = values.iter().sum::<f64>() / n;
            let scatter =
                (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
            let reported = (errors.iter().map(|e| e * e).sum::<f64>() / n).sqrt();
            println!(
                "{duration} s, {}: mean {:+.3} % of the truth ({:+.2} standard errors of the mean), scatter {:.3} %, reported {:.3} %",
                fits[0].parameters[a].index,
                100.0 * (mean / truth - 1.0),
                (mean - truth) / (scatter / n.sqrt()),
                100.0 * scatter / truth,
                100.0 * reported / truth
            );
            assert!(
                (mean - truth).abs() <= 2.0 * scatter / n.sqrt(),
                "{duration} s: mean {mean} vs truth {truth} (scatter {scatter})"
            );
            assert!(
                (reported / scatter - 1.0).abs() <= 0.3,
                "{duration} s: reported {reported} vs scatter {scatter}"
            );
            for f in &fits {
                assert!(f.converged && !f.inadequate(), "{f:?}");
            }
        }
    }
}

/// The fits of `seeds` shared out between two threads.
fn fits_of_seeds(seeds: &[u64], fit: impl Fn(u64) -> Fit + Sync) -> Vec<Fit> {
    let fit = &fit;
    std::thread::scope(|scope| {
        let halves: Vec<_> = seeds
            .chunks(seeds.len().div_ceil(2).max(1))
            .map(|chunk| scope.spawn(move || chunk.iter().map(|&s| fit(s)).collect::<Vec<_>>()))
            .collect();
        halves.into_iter().flat_map(|h| h.join().unwrap()).collect()
    })
}

/// The coverage study of issue 31: over 100 seeds at 30 s and 300 s, how often the truth lies
/// within two reported standard errors of the fitted c_bbf_z, k_bfwa_y and i_wy (of their
/// logarithms, which the fit estimates), and of the lateral outputs' rms predicted at the fit.
#[test]
#[ignore = "a study of 200 fits (1.5–7 minutes on two cores): cargo test --test integration coverage_study -- --ignored --nocapture"]
fn coverage_study() {
    use railride::runtime::bands::log_spaced;
    use railride::runtime::prediction::{Covariance, Variable, propagate};
    use railride::runtime::response::IfUnstable;
    let seeds: u64 = std::env::var("COVERAGE_SEEDS").map_or(100, |s| s.parse().unwrap());
    let started = [("c_bbf_z", 0.8), ("k_bfwa_y", 1.2), ("i_wy", 1.2)];
    let model = Model::new(&rajdhani37::DEFINITION);
    let frequencies = log_spaced(0.5, 100.0, 2000).unwrap();
    let true_rms: Vec<f64> = railride::runtime::ride::analyse(
        &OperatingPoint::new(model.clone(), Track::default()).unwrap(),
        &frequencies,
        IfUnstable::Fail,
    )
    .unwrap()
    .outputs
    .iter()
    .map(|o| o.rms)
    .collect();
    for duration in [30.0, 300.0] {
        let seeds: Vec<u64> = (1..=seeds).collect();
        let fits = fits_of_seeds(&seeds, |s| fit_from(duration, s, &started));
        for (a, (name, _)) in started.iter().enumerate() {
            let truth = model.value(name).unwrap().ln();
            // (ln of the fitted value, the standard error of it) of the fits that identify it.
            let identified: Vec<(f64, f64)> = fits
                .iter()
                .filter_map(|f| {
                    let p = &f.parameters[a];
                    p.std_error.map(|se| (p.fitted.ln(), se / p.fitted))
                })
                .collect();
            let loose = fits
                .iter()
                .filter(|f| f.parameters[a].beyond_linearisation)
                .count();
            let n = identified.len() as f64;
            let inside = identified
                .iter()
                .filter(|(v, se)| (v - truth).abs() <= 2.0 * se)
                .count();
            let squares: f64 = identified.iter().map(|(v, _)| (v - truth).powi(2)).sum();
            let errors: f64 = identified.iter().map(|(_, se)| se * se).sum();
            let mean = identified.iter().map(|(v, _)| v).sum::<f64>() / n;
            let mut ratios: Vec<f64> = identified
                .iter()
                .map(|(v, se)| (v - truth).abs() / se)
                .collect();
            ratios.sort_by(f64::total_cmp);
            let mut errors_of_ln: Vec<f64> = identified.iter().map(|(_, se)| *se).collect();
            errors_of_ln.sort_by(f64::total_cmp);
            if identified.is_empty() {
                println!(
                    "{duration} s, {name}: identified by none of {} fits ({loose} too loose)",
                    fits.len()
                );
                continue;
            }
            println!(
                "{duration} s, {name}: identified by {} of {} fits ({loose} too loose), median SE of its logarithm {:.3}; 2-SE coverage {:.0} %, rms error / rms reported SE {:.2}, bias {:+.2} reported SE, |error|/SE median {:.2} (0.67 for a normal), largest {:.1}",
                identified.len(),
                fits.len(),
                errors_of_ln[errors_of_ln.len() / 2],
                100.0 * inside as f64 / n,
                (squares / errors).sqrt(),
                (mean - truth) / (errors / n).sqrt(),
                ratios[ratios.len() / 2],
                ratios.last().unwrap(),
            );
        }
        let lateral: Vec<usize> = model
            .info()
            .outputs
            .iter()
            .enumerate()
            .filter(|(_, o)| o.name.ends_with("lateral"))
            .map(|(i, _)| i)
            .collect();
        let mut inside = vec![0; lateral.len()];
        let mut ratio = vec![(0.0, 0.0); lateral.len()];
        let mut determined = vec![0; lateral.len()];
        for f in &fits {
            let mut fitted = model.clone();
            for p in &f.parameters {
                fitted.set_index(p.index, p.fitted).unwrap();
            }
            let point = OperatingPoint::new(fitted, Track::default()).unwrap();
            let k = f.parameters.len();
            let covariance = Covariance {
                variables: f
                    .parameters
                    .iter()
                    .map(|p| Variable::Parameter(p.index))
                    .collect(),
                covariance: (0..k)
                    .map(|a| (0..k).map(|b| f.covariance[(a, b)]).collect())
                    .collect(),
                undetermined: f.undetermined.clone(),
            };
            let spread = propagate(&point, &frequencies, IfUnstable::Fail, &covariance).unwrap();
            let rms =
                railride::runtime::ride::analyse(&point, &frequencies, IfUnstable::Fail).unwrap();
            for (slot, &o) in lateral.iter().enumerate() {
                let Some(se) = spread[o].rms else {
                    continue;
                };
                let error = (rms.outputs[o].rms / true_rms[o]).ln();
                determined[slot] += 1;
                inside[slot] += usize::from(error.abs() <= 2.0 * se);
                ratio[slot].0 += error * error;
                ratio[slot].1 += se * se;
            }
        }
        for (slot, &o) in lateral.iter().enumerate() {
            println!(
                "{duration} s, rms of {}: determined by {} of {} fits; 2-SE coverage {:.0} %, rms error / rms reported SE {:.2}",
                model.info().outputs[o].name,
                determined[slot],
                fits.len(),
                100.0 * inside[slot] as f64 / determined[slot].max(1) as f64,
                (ratio[slot].0 / ratio[slot].1).sqrt()
            );
        }
    }
}

#[test]
fn what_the_record_cannot_tell_apart_is_named_and_a_far_speed_is_found() {
    let dir = scratch_dir("fit_statistics");
    let record = |speed: &str, name: &str| {
        let out = dir.join(name);
        json(&[
            "simulate",
            "--duration",
            "120",
            "--speed",
            speed,
            "--out",
            out.to_str().unwrap(),
            "--json",
        ]);
        out.join("acceleration.csv").to_str().unwrap().to_string()
    };
    let at_130 = record("130", "at_130");
    // rajdhani37 has only the series stiffness of k_pad and k_ballast.
    let fitted = dir.join("fitted");
    let v = json(&[
        "fit",
        "--measured",
        &at_130,
        "--params",
        "k_pad,k_ballast,c_bbf_z",
        "--out",
        fitted.to_str().unwrap(),
        "--json",
    ]);
    // Its fit.json carries the ride figures' errors: the figures depend on k_pad and
    // k_ballast through the series stiffness the record determines, so each has one.
    let ride = json(&[
        "ride",
        "--parameters",
        fitted.join("fit.json").to_str().unwrap(),
        "--json",
    ]);
    for (name, o) in ride["outputs"].as_object().unwrap() {
        let e = o["rms_std_error"].as_f64().unwrap_or(0.0);
        assert!(
            e > 0.0 && e < 0.05 * o["rms"].as_f64().unwrap(),
            "{name}: {o}"
        );
    }
    let parameters = v["parameters"].as_array().unwrap();
    for p in &parameters[..2] {
        assert_eq!(p["identified"], false, "{p}");
        assert!(p["std_error"].is_null(), "{p}");
    }
    assert_eq!(parameters[2]["identified"], true);
    let combination = &v["determined"][0];
    let exponents = combination["exponents"].as_array().unwrap();
    let names: Vec<&str> = exponents
        .iter()
        .map(|e| e["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["k_pad", "k_ballast"]);
    // The series stiffness k_pad·k_ballast/(k_pad + k_ballast) changes with ln k_pad and
    // ln k_ballast in the ratio k_ballast : k_pad = 4 : 1.
    let w: Vec<f64> = exponents
        .iter()
        .map(|e| e["exponent"].as_f64().unwrap())
        .collect();
    assert!(
        (w[0] - 0.8).abs() < 0.02 && (w[1] - 0.2).abs() < 0.02,
        "{w:?}"
    );
    // Correlations only of what is identified.
    assert_eq!(v["correlated"], serde_json::json!(["c_bbf_z"]));
    assert_eq!(v["correlation"], serde_json::json!([[1.0]]));
    let text = stdout(&["fit", "--measured", &at_130, "--params", "k_pad,k_ballast"]);
    assert!(text.contains("not identified"), "{text}");
    assert!(
        text.contains("determines only k_pad^0.") && text.contains("k_ballast^0.2"),
        "{text}"
    );

    // The misfit along the running speed has a valley ±1 % wide at the record's speed: from
    // 130 km/h the fit must find 165 km/h.
    let at_165 = record("165", "at_165");
    let v = json(&["fit", "--measured", &at_165, "--params", "speed", "--json"]);
    let speed = v["parameters"][0]["fitted"].as_f64().unwrap() * 3.6;
    assert!((speed - 165.0).abs() < 1.0, "{speed} km/h");
    assert_eq!(v["converged"], true);
    assert_eq!(v["adequacy"]["adequate"], true);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_record_the_model_does_not_explain_is_said_to_be_so() {
    // White noise of 0.1 m/s² in both directions: no vehicle's response.
    let dir = scratch_dir("fit_white_noise");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("noise.csv");
    let mut random = crate::support::random::Random::new(0x2545_f491_4f6c_dd1d);
    let mut text = String::from("time,body_vertical,body_lateral\n");
    for i in 0..(120 * 200) {
        text += &format!(
            "{},{},{}\n",
            i as f64 / 200.0,
            0.35 * random.centred(),
            0.35 * random.centred()
        );
    }
    std::fs::write(&path, text).unwrap();
    let path = path.to_str().unwrap();
    let args = ["fit", "--measured", path, "--params", "c_bbf_z,k_bfwa_y"];
    let v = json(&[&args[..], &["--json"]].concat());
    assert_eq!(v["adequacy"]["adequate"], false, "{v}");
    assert!(v["adequacy"]["ratio"].as_f64().unwrap() > 3.0);
    let out = stdout(&args);
    assert!(
        out.contains("warning: the model does not explain the record"),
        "{out}"
    );
    // --strict fails the command after the report.
    let strict = std::process::Command::new(env!("CARGO_BIN_EXE_railride"))
        .args([&args[..], &["--strict"]].concat())
        .output()
        .unwrap();
    assert_eq!(strict.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&strict.stdout).contains("misfit"));
    assert!(String::from_utf8_lossy(&strict.stderr).contains("--strict"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_fit_that_cannot_start_says_why() {
    use crate::support::cli::{run_error, usage_error};
    let dir = scratch_dir("fit_start");
    let out = dir.join("run");
    json(&[
        "simulate",
        "--duration",
        "30",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    let csv = out.join("acceleration.csv");
    let csv = csv.to_str().unwrap();
    // Without secondary lateral damping the car body yaws unstably at 130 km/h.
    let e = run_error(&[
        "fit",
        "--measured",
        csv,
        "--params",
        "c_bbf_z",
        "--set",
        "c_bbf_y=1",
    ]);
    assert!(
        e.contains("starting point") && e.contains("car body yaw"),
        "{e}"
    );
    // A band of one Welch frequency has nothing to fit.
    let e = usage_error(&[
        "compare",
        "--measured",
        csv,
        "--fmin",
        "10",
        "--fmax",
        "10.05",
    ]);
    assert!(e.contains("holds 1 Welch frequency"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}
