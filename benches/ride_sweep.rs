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
    let model = Model::new(&rajdhani37::DEFINITION);
    let point = OperatingPoint::new(model.clone(), Track::default()).unwrap();
    let (system, matrices, track) = (point.system(), point.matrices(), point.spectrum());
    let frequencies = log_spaced(0.5, 100.0, 2000).unwrap();
    println!(
        "rajdhani37: {} coordinates, {} inputs, {} outputs, {} frequencies",
        matrices.m.nrows(),
        matrices.ku.ncols(),
        matrices.co.nrows(),
        frequencies.len()
    );
    let run = |response: &FrequencyResponse| {
        let swept = response.sweep(black_box(&frequencies)).unwrap();
        black_box(swept.displacement_psd(track).unwrap());
    };

    let modal = FrequencyResponse::new(system, Method::Auto, IfUnstable::Fail).unwrap();
    assert!(modal.is_modal());
    let (min, median) = time(50, || run(&modal));
    println!(
        "modal sweep only:                  min {:7.3} ms, median {:7.3} ms",
        ms(min),
        ms(median)
    );
    // Both rails: FRA class 5 with its four components, the cross-level a third excitation.
    let both: Track = Track::from("fra:5".parse::<TrackSpectrum>().unwrap());
    let both = OperatingPoint::new(model, both).unwrap();
    let both_rails = both.response(Method::Auto, IfUnstable::Fail).unwrap();
    let (min, median) = time(50, || {
        let swept = both_rails.sweep(black_box(&frequencies)).unwrap();
        black_box(swept.displacement_psd(both.spectrum()).unwrap());
    });
    println!(
        "modal sweep, with cross-level:     min {:7.3} ms, median {:7.3} ms",
        ms(min),
        ms(median)
    );
    let (min, median) = time(20, || {
        run(&FrequencyResponse::new(system, Method::Auto, IfUnstable::Fail).unwrap())
    });
    println!(
        "eigen-decomposition + modal sweep: min {:7.3} ms, median {:7.3} ms",
        ms(min),
        ms(median)
    );
    let hessenberg = FrequencyResponse::new(system, Method::Hessenberg, IfUnstable::Fail).unwrap();
    let (min, median) = time(5, || run(&hessenberg));
    println!(
        "the fallback, Hessenberg solve:    min {:7.3} ms, median {:7.3} ms",
        ms(min),
        ms(median)
    );
    let direct = FrequencyResponse::new(system, Method::Direct, IfUnstable::Fail).unwrap();
    let (min, median) = time(5, || run(&direct));
    println!(
        "baseline, direct LU per frequency: min {:7.3} ms, median {:7.3} ms",
        ms(min),
        ms(median)
    );

    let flexible = Model::new(&rajdhani37_flex::DEFINITION);
    let point = OperatingPoint::new(flexible, Track::default()).unwrap();
    let (system, matrices, track) = (point.system(), point.matrices(), point.spectrum());
    println!(
        "\nrajdhani37_flex: {} coordinates, {} inputs, {} outputs, {} frequencies",
        matrices.m.nrows(),
        matrices.ku.ncols(),
        matrices.co.nrows(),
        frequencies.len()
    );
    let run = |response: &FrequencyResponse| {
        let swept = response.sweep(black_box(&frequencies)).unwrap();
        black_box(swept.displacement_psd(track).unwrap());
    };
    let modal = FrequencyResponse::new(system, Method::Auto, IfUnstable::Fail).unwrap();
    assert!(modal.is_modal());
    let (min, median) = time(50, || run(&modal));
    println!(
        "modal sweep only:                  min {:7.3} ms, median {:7.3} ms",
        ms(min),
        ms(median)
    );
    let (min, median) = time(20, || {
        run(&FrequencyResponse::new(system, Method::Auto, IfUnstable::Fail).unwrap())
    });
    println!(
        "eigen-decomposition + modal sweep: min {:7.3} ms, median {:7.3} ms",
        ms(min),
        ms(median)
    );
    let direct = FrequencyResponse::new(system, Method::Direct, IfUnstable::Fail).unwrap();
    let (min, median) = time(5, || run(&direct));
    println!(
        "baseline, direct LU per frequency: min {:7.3} ms, median {:7.3} ms",
        ms(min),
        ms(median)
    );
}
