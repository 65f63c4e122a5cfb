//! Benchmark of long trains: rides and modes of rakes of rajdhani37 coaches assembled from the
//! coach's matrices (tests/integration/support/train.rs), up to 16 coaches (592 coordinates, 128 inputs),
//! each beside its baselines in the same run: the modes beside faer's decomposition of the whole
//! state matrix (what `modes` did before), the ride sweep (modal, with its decompositions)
//! beside the Hessenberg solve (its fallback) and the dense LU per frequency. Run with
//! `cargo bench --bench train`.

use std::hint::black_box;

#[path = "support/timing.rs"]
mod timing;
#[path = "../tests/integration/support/train.rs"]
mod train;
use timing::{ms, time};
use train::{COUPLER, CarBody, train};

use railride::models::rajdhani37;
use railride::runtime::LinearSystem;
use railride::runtime::Model;
use railride::runtime::bands::log_spaced;
use railride::runtime::modes::{modes, state_matrix};
use railride::runtime::response::{FrequencyResponse, IfUnstable, Method};
use railride::runtime::spectra::Track;
use railride::runtime::subsystem::subsystems;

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
    let speed = coach.speed();
    let frequencies = log_spaced(0.5, 100.0, 2000).unwrap();
    println!("2000 frequencies; times in ms, the best of the runs after a warm-up; one thread\n");
    println!(
        "coaches  coordinates  subsystems   modes  faer eig (baseline)   ride sweep  Hessenberg sweep  direct LU (baseline)"
    );
    for coaches in [1, 2, 4, 8, 16] {
        let (info, matrices) = train(info, &coach.matrices(), body, coaches, COUPLER);
        let system = LinearSystem::new(&info, matrices.clone(), speed, &Track::default()).unwrap();
        let sizes: Vec<usize> = subsystems(&matrices)
            .iter()
            .map(|s| s.coordinates.len())
            .collect();
        let (modes_time, _) = time(1, || {
            black_box(modes(&matrices).unwrap());
        });
        // The baseline of `modes`: faer's eigen-decomposition of the whole state matrix, as
        // `modes` did before (with wrong vectors at repeated eigenvalues).
        let a = state_matrix(&matrices).unwrap();
        let n = a.nrows();
        let (faer_time, _) = time(1, || {
            let view = faer::MatRef::from_column_major_slice(a.as_slice(), n, n);
            black_box(faer::linalg::solvers::Eigen::new_from_real(view).unwrap());
        });
        let sweep = |method| {
            let (best, _) = time(1, || {
                let r = FrequencyResponse::new(&system, method, IfUnstable::Fail).unwrap();
                assert_eq!(r.is_modal(), method == Method::Auto);
                black_box(r.sweep(black_box(&frequencies)).unwrap());
            });
            best
        };
        let ride = sweep(Method::Auto);
        let hessenberg = sweep(Method::Hessenberg);
        // The dense LU grows as the cube of the size: 78 s at 16 coaches.
        let direct = if coaches <= 4 {
            format!("{:10.1}", ms(sweep(Method::Direct)))
        } else {
            "  (not run)".to_string()
        };
        println!(
            "{coaches:>7}  {:>11}  {:>10}  {:6.1}  {:19.1}  {:11.1}  {:16.1}  {direct:>20}",
            matrices.m.nrows(),
            format!("{sizes:?}"),
            ms(modes_time),
            ms(faer_time),
            ms(ride),
            ms(hessenberg),
        );
    }
}
