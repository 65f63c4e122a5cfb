//! Benchmark of the default sensitivity study of rajdhani37: 13 parameters × 5 steps over 2000
//! frequencies (1.1–15 Hz), on all cores and, in the same run, on one thread (the baseline);
//! and the exact elasticities. Run with `cargo bench --bench sensitivity`.

use std::hint::black_box;

#[path = "support/timing.rs"]
mod timing;
use timing::{ms, time};

use railride::models::rajdhani37;
use railride::runtime::bands::log_spaced;
use railride::runtime::response::IfUnstable;
use railride::runtime::sensitivity::{StudySpec, psd_derivatives, step_figures};
use railride::runtime::spectra::Track;
use railride::runtime::{Model, OperatingPoint};

fn main() {
    let model = Model::new(&rajdhani37::DEFINITION);
    let info = model.info();
    // The default study: every parameter of the model's groups.
    let spec = StudySpec {
        parameters: info
            .declarations
            .groups
            .iter()
            .flat_map(|g| g.parameters.iter().copied())
            .collect(),
        steps: vec![-0.2, -0.1, 0.0, 0.1, 0.2],
        outputs: vec![0, 1],
        frequencies: log_spaced(1.1, 15.0, 2000).unwrap(),
        // The −20 % wheelbase step is unstable at 130 km/h; the benchmark times the whole
        // study as before, that step included.
        if_unstable: IfUnstable::Proceed,
    };
    let point = OperatingPoint::new(model.clone(), Track::default()).unwrap();
    let threads = rayon::current_num_threads();
    println!(
        "rajdhani37 default study: {} parameters × {} steps × {} frequencies, {threads} threads",
        spec.parameters.len(),
        spec.steps.len(),
        spec.frequencies.len()
    );
    let (min, median) = time(20, || {
        black_box(step_figures(&point, black_box(&spec)).unwrap());
    });
    println!(
        "step study, all cores:       min {:7.2} ms, median {:7.2} ms",
        ms(min),
        ms(median)
    );
    let single = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let (min, median) = single.install(|| {
        time(10, || {
            black_box(step_figures(&point, black_box(&spec)).unwrap());
        })
    });
    println!(
        "step study, one thread:      min {:7.2} ms, median {:7.2} ms (baseline)",
        ms(min),
        ms(median)
    );
    let (min, median) = time(5, || {
        black_box(psd_derivatives(&point, black_box(&spec)).unwrap());
    });
    println!(
        "exact elasticities, all cores: min {:7.2} ms, median {:7.2} ms",
        ms(min),
        ms(median)
    );
}
