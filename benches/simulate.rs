//! Benchmark of the time domain: 300 s of running for rajdhani37 (74 states, 8 inputs and
//! their rates, 6 outputs, 60 000 recorded steps at 200 Hz after the warm-up) — the track
//! realisation, the exact simulation (the frequency response at the realisation's harmonics, the
//! periodic steady state and the start from rest), and the whole `simulate` analysis — beside the
//! baseline in the same run: the dense discretised recursion x ← Φ·x + Γ₀·w + Γ₁·Δw at the same
//! rate over the same realisation, with its inputs sampled. One thread. Run with
//! `cargo bench --bench simulate`.

use std::hint::black_box;

#[path = "support/timing.rs"]
mod timing;
use timing::{ms, time};

use railride::models::rajdhani37;
use railride::runtime::realisation::track_harmonics;
use railride::runtime::response::{IfUnstable, Method};
use railride::runtime::simulate::{RunSettings, simulate, simulate_exact, simulated_ride, warm_up};
use railride::runtime::spectra::Track;
use railride::runtime::{Model, OperatingPoint};

fn main() {
    let model = Model::new(&rajdhani37::DEFINITION);
    let point = OperatingPoint::new(model, Track::default()).unwrap();
    let (matrices, geometry, temporal) = (point.matrices(), point.geometry(), point.spectrum());
    let rate = 200.0;
    let warm = warm_up(matrices).unwrap().unwrap();
    // 2^4·3·5^4 = 75 000 samples: the warm-up (66.8 s) and 300 s, an FFT-friendly length.
    let samples = 75_000;
    let skip = samples - 60_000;
    assert!(skip as f64 / rate >= warm);
    let realise = || track_harmonics(temporal, geometry, 0.5, 100.0, rate, samples, 1).unwrap();
    let (realisation, _) = time(5, || {
        black_box(realise());
    });
    let harmonics = realise();
    let (exact, _) = time(5, || {
        let response = point.response(Method::Auto, IfUnstable::Fail).unwrap();
        let sweep = response.sweep(&harmonics.frequencies).unwrap();
        black_box(
            simulate_exact(&response, geometry, &harmonics, &sweep.responses(), skip)
                .unwrap()
                .unwrap(),
        );
    });
    let (dense, _) = time(3, || {
        let inputs = harmonics.inputs(geometry, 1);
        black_box(simulate(matrices, &inputs, skip, 1).unwrap());
    });
    let (whole, median) = time(5, || {
        let settings = RunSettings::default();
        black_box(simulated_ride(&point, &settings, &mut |_| {}).unwrap());
    });
    println!("rajdhani37, 300 s at 200 Hz (75 000 samples with the warm-up), one thread:");
    println!(
        "track realisation (harmonics):                            {:8.1} ms",
        ms(realisation)
    );
    println!(
        "exact simulation (decomposition, sweep, steady state, start from rest): {:8.1} ms",
        ms(exact)
    );
    println!(
        "baseline, inputs sampled and the dense discretised recursion: {:8.1} ms",
        ms(dense)
    );
    println!(
        "ratio baseline / exact:                                   {:8.2}",
        dense.as_secs_f64() / exact.as_secs_f64()
    );
    println!(
        "whole simulate analysis (realise, simulate, predict, weight, Welch, bands, N_MV): min {:.1} ms, median {:.1} ms",
        ms(whole),
        ms(median)
    );
}
