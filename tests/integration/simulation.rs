//! The time domain against the frequency domain: a model driven by seeded realisations of a
//! track spectrum (runtime::realisation) and simulated (runtime::simulate) must have, output by
//! output, the mean-square acceleration that the integral of its PSD (runtime::response)
//! predicts over the same band: over 20 seeds of 300 s within 3 %, and one seed within the
//! statistical bound of its record length. The quarter car by the first-order hold (steps in
//! time) and by the exact solution; rajdhani37's six outputs by `simulated_ride`, the path of
//! `railride simulate`.

use railride::models::quarter_car;
use railride::runtime::realisation::track_harmonics;
use railride::runtime::response::{IfUnstable, Method};
use railride::runtime::simulate::{simulate, simulate_exact, warm_up};
use railride::runtime::spectra::{AxleCoherence, Track, TrackSpectrum};
use railride::runtime::{Definition, Model, OperatingPoint};

#[test]
fn simulated_mean_squares_agree_with_the_psd() {
    let mut model = Model::new(&quarter_car::DEFINITION);
    model.set_speed(20.0).unwrap();
    let fra4: TrackSpectrum = "fra:4".parse().unwrap();
    let point = OperatingPoint::new(model, Track::from(fra4)).unwrap();
    let (info, matrices) = (point.info(), point.matrices());
    let (geometry, track) = (point.geometry(), point.spectrum());
    let (fmin, fmax, rate, record) = (0.5, 40.0, 400.0, 300.0);
    let warm = warm_up(matrices).unwrap().unwrap();
    let samples = ((warm + record) * rate).ceil() as usize;
    let skip = (warm * rate).ceil() as usize;
    // The prediction on the realisations' own frequency grid: Σ G(f_j)·Δf over the band.
    let step = rate / samples as f64;
    let grid: Vec<f64> = (1..=samples / 2)
        .map(|j| j as f64 * step)
        .filter(|f| (fmin..=fmax).contains(f))
        .collect();
    let response = point.response(Method::Auto, IfUnstable::Fail).unwrap();
    let sweep = response.sweep(&grid).unwrap();
    let psd = sweep.acceleration_psd(track).unwrap();
    let responses = sweep.responses();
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
    // Each seed by the first-order hold (time steps, independent of the frequency response)
    // and by the exact solution `railride simulate` uses.
    let mut mean = [vec![0.0; outputs], vec![0.0; outputs]];
    for seed in 0..seeds {
        let harmonics = track_harmonics(track, geometry, fmin, fmax, rate, samples, seed).unwrap();
        assert_eq!(harmonics.frequencies, grid, "the prediction's grid");
        let stepped = simulate(matrices, &harmonics.inputs(geometry, 1), skip, 1).unwrap();
        let exact = simulate_exact(&response, geometry, &harmonics, &responses, skip)
            .unwrap()
            .unwrap();
        for (method, response) in [stepped, exact].iter().enumerate() {
            for o in 0..outputs {
                let a = &response.acceleration[o];
                let ms = a.iter().map(|x| x * x).sum::<f64>() / a.len() as f64;
                let error = ms / predicted[o] - 1.0;
                assert!(
                    error.abs() <= 3.0 * scatter[o],
                    "seed {seed}, method {method}, {}: mean square {ms:e} against {:e} ({error:+.3}, bound ±{:.3})",
                    info.outputs[o].name,
                    predicted[o],
                    3.0 * scatter[o]
                );
                mean[method][o] += ms / seeds as f64;
            }
        }
    }
    for (method, mean) in ["first-order hold", "exact"].iter().zip(&mean) {
        for o in 0..outputs {
            let error = mean[o] / predicted[o] - 1.0;
            println!(
                "{method}, {}: mean square over {seeds} seeds {:e}, PSD integral {:e}, {error:+.4} (one seed: ±{:.3})",
                info.outputs[o].name,
                mean[o],
                predicted[o],
                3.0 * scatter[o]
            );
            assert!(
                error.abs() <= 0.03,
                "{method}, {}: {error:+.4}",
                info.outputs[o].name
            );
        }
    }
}

#[test]
fn rajdhani37_simulated_mean_squares_agree_with_the_psd() {
    // Every output of the coach, by the path of `railride simulate` (300 s at 200 Hz), against
    // the integral of its PSD over the realisation's band and grid: on the default track over
    // 20 seeds, and on both rails (FRA class 5 with cross-level and gauge), with the axles'
    // profiles delayed or independent, over 3.
    use railride::models::rajdhani37::DEFINITION;
    check_coach(&DEFINITION, &Track::default(), 20, 0.03);
    let fra5: TrackSpectrum = "fra:5".parse().unwrap();
    for coherence in [AxleCoherence::Full, AxleCoherence::Independent] {
        check_coach(
            &DEFINITION,
            &Track::from(fra5).with_coherence(coherence),
            3,
            0.06,
        );
    }
}

#[test]
fn rajdhani37_flex_simulated_mean_squares_agree_with_the_psd() {
    // The flexible coach, whose bending at 10 and 27.5 Hz the 200-Hz record must resolve: every
    // output over 4 seeds on the default track.
    use railride::models::rajdhani37_flex::DEFINITION;
    check_coach(&DEFINITION, &Track::default(), 4, 0.05);
}

/// Simulates the coach of `definition` on `track` for `seeds` seeds: each seed's mean square
/// within three times its statistical scatter of the PSD's integral, their mean within
/// `tolerance`.
fn check_coach(definition: &'static Definition, track: &Track, seeds: u64, tolerance: f64) {
    use railride::runtime::simulate::{RunSettings, simulated_ride};
    let model = Model::new(definition);
    let point = OperatingPoint::new(model.clone(), *track).unwrap();
    let track = *track;
    let outputs = model.info().outputs.len();
    let mut mean = vec![0.0; outputs];
    let mut predicted = vec![0.0; outputs];
    let mut scatter = Vec::new();
    for seed in 0..seeds {
        let settings = RunSettings {
            seed,
            ..RunSettings::default()
        };
        let run = simulated_ride(&point, &settings, &mut |_| {}).unwrap();
        if scatter.is_empty() {
            // The statistical bandwidth of each output's PSD on the run's own grid (the record
            // and its warm-up are one period of the realisation), as for the quarter car.
            let period = ((run.warm_up + settings.duration) * settings.rate).round() as usize;
            let grid = track_harmonics(
                point.spectrum(),
                point.geometry(),
                run.band.0,
                run.band.1,
                settings.rate,
                period,
                seed,
            )
            .unwrap()
            .frequencies;
            let swept = point
                .response(Method::Auto, IfUnstable::Fail)
                .unwrap()
                .sweep(&grid)
                .unwrap();
            let psd = point.acceleration_psd(&swept).unwrap();
            let step = grid[1] - grid[0];
            scatter = (0..outputs)
                .map(|o| {
                    let g = psd.output(o);
                    let bandwidth =
                        g.iter().sum::<f64>().powi(2) * step / g.iter().map(|v| v * v).sum::<f64>();
                    1.0 / (bandwidth * settings.duration).sqrt()
                })
                .collect();
        }
        for (o, output) in run.outputs.iter().enumerate() {
            let output = output
                .as_ref()
                .expect("the default track reaches every output");
            let ms = output.figures.rms.powi(2);
            let expected = output.rms_psd.powi(2);
            let error = ms / expected - 1.0;
            assert!(
                error.abs() <= 3.0 * scatter[o],
                "seed {seed}, {}: {error:+.3}, bound ±{:.3}",
                model.info().outputs[o].name,
                3.0 * scatter[o]
            );
            mean[o] += ms / seeds as f64;
            predicted[o] = expected;
        }
    }
    for o in 0..outputs {
        let error = mean[o] / predicted[o] - 1.0;
        println!(
            "{} on {} ({}), {}: mean square over {seeds} seeds {:e}, PSD integral {:e}, \
             {error:+.4} (one seed: ±{:.3})",
            model.info().name,
            track.spectrum(),
            track.coherence(),
            model.info().outputs[o].name,
            mean[o],
            predicted[o],
            3.0 * scatter[o]
        );
        assert!(
            error.abs() <= tolerance,
            "{}: {error:+.4}",
            model.info().outputs[o].name
        );
    }
}
