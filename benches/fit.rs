//! Benchmark of calibration: `fit` of four parameters of rajdhani37 (c_bbf_z, k_bfwa_y, k_bbf_y,
//! c_bbf_y) to the six outputs of a 1200-s simulated record at perturbed values, over 2000
//! Welch frequencies (50-s segments, 0.5–40.5 Hz), from the model's values; beside it in the
//! same run, one Jacobian by the exact derivatives against the baseline of central finite
//! differences (2·4 more predictions), both on the fit's fine grid. Run with
//! `cargo bench --bench fit`.

use std::hint::black_box;

#[path = "support/timing.rs"]
mod timing;
use timing::{ms, time};

use railride::models::rajdhani37;
use railride::runtime::calibrate::{FitSpec, WelchWindow, band_indices, fit, predicted_psd};
use railride::runtime::response::IfUnstable;
use railride::runtime::sensitivity::{StudySpec, psd_derivatives};
use railride::runtime::signal::{welch, welch_degrees_of_freedom};
use railride::runtime::simulate::{RunSettings, simulated_ride};
use railride::runtime::spectra::Track;
use railride::runtime::{Model, OperatingPoint};

fn main() {
    let model = Model::new(&rajdhani37::DEFINITION);
    let track = Track::default();
    let point = OperatingPoint::new(model.clone(), track).unwrap();
    let mut perturbed = model.clone();
    perturbed
        .set("c_bbf_z", 0.7 * model.value("c_bbf_z").unwrap())
        .unwrap();
    perturbed
        .set("k_bfwa_y", 1.25 * model.value("k_bfwa_y").unwrap())
        .unwrap();
    let settings = RunSettings {
        duration: 1200.0,
        ..RunSettings::default()
    };
    let perturbed = OperatingPoint::new(perturbed, track).unwrap();
    let run = simulated_ride(&perturbed, &settings, &mut |_| {}).unwrap();
    let segment = (50.0 * settings.rate) as usize;
    let outputs: Vec<usize> = (0..model.info().outputs.len()).collect();
    let mut frequencies = Vec::new();
    let measured: Vec<Vec<f64>> = outputs
        .iter()
        .map(|&o| {
            let (f, g) = welch(&run.response.acceleration[o], settings.rate, segment).unwrap();
            let inside = band_indices(&f, 0.5, 40.5).unwrap();
            frequencies = inside.iter().map(|&i| f[i]).collect();
            inside.iter().map(|&i| g[i]).collect()
        })
        .collect();
    assert_eq!(frequencies.len(), 2001);
    let names = ["c_bbf_z", "k_bfwa_y", "k_bbf_y", "c_bbf_y"];
    let parameters: Vec<usize> = names
        .iter()
        .map(|n| model.info().parameter_index(n).unwrap())
        .collect();
    let window = WelchWindow::new(segment, settings.rate);
    let spec = FitSpec {
        bounds: parameters
            .iter()
            .map(|&i| (model.values()[i] / 10.0, model.values()[i] * 10.0))
            .collect(),
        parameters: parameters.clone(),
        fit_track_level: false,
        outputs: outputs.clone(),
        measured,
        frequencies: frequencies.clone(),
        window: window.clone(),
        degrees_of_freedom: welch_degrees_of_freedom(run.response.acceleration[0].len(), segment),
    };
    let mut result = None;
    let (whole, median) = time(3, || {
        result = Some(black_box(fit(&point, &spec).unwrap()));
    });
    let result = result.unwrap();
    let fine = window.fine_frequencies(&frequencies).unwrap();
    let study = StudySpec {
        parameters: parameters.clone(),
        steps: Vec::new(),
        outputs: outputs.clone(),
        frequencies: fine.clone(),
        if_unstable: IfUnstable::Fail,
    };
    let (exact, _) = time(3, || {
        black_box(psd_derivatives(&point, &study).unwrap());
    });
    let (differences, _) = time(3, || {
        for &i in &parameters {
            for factor in [1.0 + 1e-6, 1.0 - 1e-6] {
                let mut stepped = model.clone();
                stepped.set_index(i, model.values()[i] * factor).unwrap();
                let stepped = point.with_model(stepped).unwrap();
                black_box(predicted_psd(&stepped, &outputs, &fine).unwrap());
            }
        }
    });
    println!(
        "rajdhani37, 4 parameters, 6 outputs × {} Welch frequencies ({} on the fine grid), 2 threads:",
        frequencies.len(),
        fine.len()
    );
    for p in &result.parameters {
        println!(
            "  {:<10} {:.4e} -> {:.4e} ± {:.2e}",
            model.info().parameters[p.index].name,
            p.initial,
            p.fitted,
            p.std_error.unwrap_or(f64::NAN)
        );
    }
    println!(
        "fit ({} iterations, misfit {:.4} -> {:.4}): min {:.1} ms, median {:.1} ms",
        result.iterations,
        result.misfit_before,
        result.misfit_after,
        ms(whole),
        ms(median)
    );
    println!(
        "one Jacobian, exact derivatives:            {:8.1} ms",
        ms(exact)
    );
    println!(
        "baseline, central finite differences:       {:8.1} ms",
        ms(differences)
    );
}
