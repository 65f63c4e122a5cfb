//! Benchmark of the ride analysis's frequency sweep: rajdhani37 (37 coordinates, 12 inputs,
//! 6 outputs) over 2000 frequencies, by modal superposition (the fast path, with and without
//! its one eigen-decomposition), by its fallback on the Hessenberg form and, in the same run, by
//! a direct complex LU solve at every frequency (the baseline); then the flexible coach,
//! rajdhani37_flex (39 coordinates, 10 outputs), by modal superposition against the same
//! baseline. One thread. Run with `cargo bench --bench ride_sweep`.

use std::hint::black_box;

#[path = "support/timing.rs"]
mod timing;
use timing::{ms, time};

use railride::models::{rajdhani37, rajdhani37_flex};
use railride::runtime::bands::log_spaced;
use railride::runtime::response::{FrequencyResponse, IfUnstable, Method};
use railride::runtime::spectra::{Track, TrackSpectrum};
use railride::runtime::{Model, OperatingPoint};

fn main() {
    let frequencies = log_spaced(0.5, 100.0, 2000).unwrap();
    let coach = Model::new(&rajdhani37::DEFINITION);
    let point = OperatingPoint::new(coach.clone(), Track::default()).unwrap();
    // Both rails: FRA class 5 with its four components, the cross-level a third excitation.
    let both: Track = Track::from("fra:5".parse::<TrackSpectrum>().unwrap());
    let both = OperatingPoint::new(coach, both).unwrap();
    sweeps("rajdhani37", &point, Some(&both), &frequencies);
    let flexible = Model::new(&rajdhani37_flex::DEFINITION);
    let point = OperatingPoint::new(flexible, Track::default()).unwrap();
    println!();
    sweeps("rajdhani37_flex", &point, None, &frequencies);
}

/// The sweeps of `point` over `frequencies`: modal (also at `both_rails`, and by the
/// Hessenberg fallback, where given), with its eigen-decomposition, and the direct baseline.
fn sweeps(
    name: &str,
    point: &OperatingPoint,
    both_rails: Option<&OperatingPoint>,
    frequencies: &[f64],
) {
    let (system, matrices, track) = (point.system(), point.matrices(), point.spectrum());
    println!(
        "{name}: {} coordinates, {} inputs, {} outputs, {} frequencies",
        matrices.m.nrows(),
        matrices.ku.ncols(),
        matrices.co.nrows(),
        frequencies.len()
    );
    let run = |response: &FrequencyResponse, track| {
        let swept = response.sweep(black_box(frequencies)).unwrap();
        black_box(swept.displacement_psd(track).unwrap());
    };
    let report = |what: &str, (min, median)| {
        println!(
            "{what:<35}min {:7.3} ms, median {:7.3} ms",
            ms(min),
            ms(median)
        );
    };
    let modal = FrequencyResponse::new(system, Method::Auto, IfUnstable::Fail).unwrap();
    assert!(modal.is_modal());
    report("modal sweep only:", time(50, || run(&modal, track)));
    if let Some(both) = both_rails {
        let response = both.response(Method::Auto, IfUnstable::Fail).unwrap();
        report(
            "modal sweep, with cross-level:",
            time(50, || run(&response, both.spectrum())),
        );
    }
    report(
        "eigen-decomposition + modal sweep:",
        time(20, || {
            run(
                &FrequencyResponse::new(system, Method::Auto, IfUnstable::Fail).unwrap(),
                track,
            )
        }),
    );
    if both_rails.is_some() {
        let hessenberg =
            FrequencyResponse::new(system, Method::Hessenberg, IfUnstable::Fail).unwrap();
        report(
            "the fallback, Hessenberg solve:",
            time(5, || run(&hessenberg, track)),
        );
    }
    let direct = FrequencyResponse::new(system, Method::Direct, IfUnstable::Fail).unwrap();
    report(
        "baseline, direct LU per frequency:",
        time(5, || run(&direct, track)),
    );
}
