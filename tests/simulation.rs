//! The time domain against the frequency domain: a model driven by seeded realisations of a
//! track spectrum (runtime::realisation) and simulated (runtime::simulate) must have, output by
//! output, the mean-square acceleration that the integral of its PSD (runtime::response)
//! predicts over the same band: over 20 seeds of 300 s within 3 %, and one seed within the
//! statistical bound of its record length.

use railride::models::quarter_car;
use railride::runtime::Model;
use railride::runtime::realisation::track_inputs;
use railride::runtime::response::{FrequencyResponse, IfUnstable, InputGeometry, Method};
use railride::runtime::simulate::{simulate, warm_up};
use railride::runtime::spectra::TrackSpectrum;

#[test]
fn simulated_mean_squares_agree_with_the_psd() {
    let model = Model::new(&quarter_car::DEFINITION);
    let (info, matrices) = (model.info(), model.matrices());
    let speed = 20.0;
    let track = "fra:4"
        .parse::<TrackSpectrum>()
        .unwrap()
        .at_speed(speed)
        .unwrap();
    let geometry = InputGeometry::of(info, &matrices, speed).unwrap();
    let (fmin, fmax, rate, record) = (0.5, 40.0, 400.0, 300.0);
    let warm = warm_up(&matrices).unwrap().unwrap();
    let samples = ((warm + record) * rate).ceil() as usize;
    let skip = (warm * rate).ceil() as usize;
    // The prediction on the realisations' own frequency grid: Σ G(f_j)·Δf over the band.
    let step = rate / samples as f64;
    let grid: Vec<f64> = (1..=samples / 2)
        .map(|j| j as f64 * step)
        .filter(|f| (fmin..=fmax).contains(f))
        .collect();
    let psd = FrequencyResponse::new(info, &matrices, speed, Method::Auto, IfUnstable::Fail)
        .unwrap()
        .sweep(&grid)
        .unwrap()
        .acceleration_psd(&track)
        .unwrap();
    let outputs = info.outputs.len();
    let predicted: Vec<f64> = (0..outputs)
        .map(|o| psd.output(o).iter().sum::<f64>() * step)
        .collect();
    // The statistical bandwidth B = (∫G)²/∫G² of each output (Bendat and Piersol): the mean
    // square of a record of T seconds scatters by about 1/√(B·T) of itself.
    let scatter: Vec<f64> = (0..outputs)
        .map(|o| {
            let g = psd.output(o);
            let bandwidth =
                g.iter().sum::<f64>().powi(2) * step / g.iter().map(|v| v * v).sum::<f64>();
            1.0 / (bandwidth * record).sqrt()
        })
        .collect();
    let seeds = 20;
    let mut mean = vec![0.0; outputs];
    for seed in 0..seeds {
        let inputs = track_inputs(&geometry, &track, fmin, fmax, rate, samples, seed).unwrap();
        let response = simulate(&matrices, &inputs, skip, 1).unwrap();
        for o in 0..outputs {
            let a = &response.acceleration[o];
            let ms = a.iter().map(|x| x * x).sum::<f64>() / a.len() as f64;
            let error = ms / predicted[o] - 1.0;
            assert!(
                error.abs() <= 3.0 * scatter[o],
                "seed {seed}, {}: mean square {ms:e} against {:e} ({error:+.3}, bound ±{:.3})",
                info.outputs[o].name,
                predicted[o],
                3.0 * scatter[o]
            );
            mean[o] += ms / seeds as f64;
        }
    }
    for o in 0..outputs {
        let error = mean[o] / predicted[o] - 1.0;
        println!(
            "{}: mean square over {seeds} seeds {:e}, PSD integral {:e}, {error:+.4} (one seed: ±{:.3})",
            info.outputs[o].name,
            mean[o],
            predicted[o],
            3.0 * scatter[o]
        );
        assert!(error.abs() <= 0.03, "{}: {error:+.4}", info.outputs[o].name);
    }
}
