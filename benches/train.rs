//! Benchmark of long trains: rides and modes of rakes of rajdhani37 coaches assembled from the
//! coach's matrices (tests/support/train.rs), up to 16 coaches (592 coordinates, 128 inputs),
//! with the coach itself as the baseline in the same run. Run with `cargo bench --bench train`.

use std::hint::black_box;

#[path = "support/timing.rs"]
mod timing;
#[path = "../tests/support/train.rs"]
mod train;
use timing::{ms, time};
use train::{COUPLER, CarBody, train};

use railride::models::rajdhani37;
use railride::runtime::Model;
use railride::runtime::bands::log_spaced;
use railride::runtime::modes::modes;
use railride::runtime::response::{FrequencyResponse, IfUnstable, Method, subsystems};

fn main() {
    let coach = Model::new(&rajdhani37::DEFINITION);
    let info = coach.info();
    let index = |name: &str| {
        info.coordinates
            .iter()
            .position(|c| c.name == name)
            .unwrap()
    };
    let body = CarBody {
        y: index("y1"),
        z: index("z1"),
        ph: index("ph1"),
        ps: index("ps1"),
    };
    let speed = coach.speed().unwrap();
    let frequencies = log_spaced(0.5, 100.0, 2000).unwrap();
    for coaches in [1, 2, 4, 8, 16] {
        let (info, matrices) = train(info, &coach.matrices(), body, coaches, COUPLER);
        let sizes: Vec<usize> = subsystems(&matrices)
            .iter()
            .map(|s| s.coordinates.len())
            .collect();
        let (min, _) = time(1, || {
            black_box(modes(&matrices).unwrap());
        });
        let response =
            FrequencyResponse::new(&info, &matrices, speed, Method::Auto, IfUnstable::Fail)
                .unwrap();
        let (sweep, _) = time(1, || {
            let r = FrequencyResponse::new(&info, &matrices, speed, Method::Auto, IfUnstable::Fail)
                .unwrap();
            black_box(r.sweep(black_box(&frequencies)).unwrap());
        });
        println!(
            "{coaches:>2} coaches ({} coordinates, subsystems {sizes:?}): modes {:8.1} ms, ride sweep {:8.1} ms, modal {}",
            matrices.m.nrows(),
            ms(min),
            ms(sweep),
            response.is_modal()
        );
    }
}
