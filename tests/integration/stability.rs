//! The exact derivatives of rajdhani37's stability against central differences of the whole
//! eigen-decomposition: of the least-damped mode's eigenvalue at 130 km/h with respect to the
//! secondary and primary lateral suspension, the wheelbase and the speed, and of the critical
//! speed with respect to the secondary and primary lateral suspension, each found again by
//! bisection at the parameter stepped up and down (five-point central differences).

use num_complex::Complex64;
use railride::models::rajdhani37;
use railride::runtime::Model;
use railride::runtime::modes::{Mode, critical_speed, modes};
use railride::runtime::optimise::{
    CriticalSpeed as OptimiserCritical, CriticalSpeedLimit,
    critical_speed as optimiser_critical_speed,
};
use railride::runtime::stability::{
    StabilityError, critical_speed_derivatives, damping_ratio_derivatives, eigenvalue_derivatives,
};

use crate::support::derivative::five_point;

/// The eigenvalue of `model` nearest `lambda`.
fn nearest(model: &Model, lambda: Complex64) -> Complex64 {
    modes(&model.matrices())
        .unwrap()
        .iter()
        .map(|m| m.eigenvalue)
        .min_by(|a, b| (a - lambda).norm().total_cmp(&(b - lambda).norm()))
        .unwrap()
}

fn least_damped(model: &Model) -> Mode {
    modes(&model.matrices())
        .unwrap()
        .into_iter()
        .filter(|m| m.damped_frequency > 0.0)
        .min_by(|a, b| a.damping_ratio.total_cmp(&b.damping_ratio))
        .unwrap()
}

#[test]
fn eigenvalue_derivatives_are_central_differences_of_the_eigenvalues() {
    let coach = Model::new(&rajdhani37::DEFINITION);
    let mode = least_damped(&coach);
    println!(
        "least-damped mode {:.4} Hz, ζ = {:.4}",
        mode.damped_frequency, mode.damping_ratio
    );
    let names = ["c_bbf_y", "k_bbf_y", "k_bfwa_y", "x46", "speed"];
    let info = coach.info();
    let indices: Vec<usize> = names
        .iter()
        .map(|n| info.parameter_index(n).unwrap())
        .collect();
    let exact = eigenvalue_derivatives(&coach, mode.eigenvalue, &indices).unwrap();
    for ((name, &index), exact) in names.iter().zip(&indices).zip(&exact) {
        let p = coach.values()[index];
        let at = |v: f64| {
            let mut m = coach.clone();
            m.set_index(index, v).unwrap();
            nearest(&m, mode.eigenvalue)
        };
        // Steps of 0.1 %: the eigenvalues' rounding (about 1e-12 of the largest, 6000 1/s)
        // then costs 1e-6 of the derivative, and the five-point stencil's error is of h⁴.
        let h = 1e-3 * p;
        let difference = five_point(at, p, h);
        let error = (exact - difference).norm() / exact.norm();
        println!(
            "∂λ/∂{name}: exact {exact:.6e}, central difference {difference:.6e}, relative {error:.1e}"
        );
        assert!(error <= 1e-5, "{name}: {exact} vs {difference}");
    }
}

#[test]
fn critical_speed_derivatives_are_central_differences_of_the_critical_speed() {
    let coach = Model::new(&rajdhani37::DEFINITION);
    // The critical speed by bisection to 1e-9 m/s over 150–200 km/h.
    let critical = |model: &Model| {
        let mut m = model.clone();
        let speeds: Vec<f64> = (150..=200).step_by(5).map(|v| v as f64 / 3.6).collect();
        critical_speed(
            |v| {
                m.set_speed(v)?;
                Ok::<_, railride::runtime::ParameterError>(m.matrices())
            },
            &speeds,
            1e-9,
        )
        .unwrap()
        .unwrap()
    };
    let found = critical(&coach);
    println!(
        "critical speed {:.4} km/h, mode at {:.4} Hz",
        found.speed * 3.6,
        found.mode.damped_frequency
    );
    let mut at_critical = coach.clone();
    at_critical.set_speed(found.speed).unwrap();
    let names = ["c_bbf_y", "k_bbf_y", "k_bfwa_y"];
    let info = coach.info();
    let indices: Vec<usize> = names
        .iter()
        .map(|n| info.parameter_index(n).unwrap())
        .collect();
    let exact = critical_speed_derivatives(&at_critical, found.mode.eigenvalue, &indices).unwrap();
    for ((name, &index), exact) in names.iter().zip(&indices).zip(&exact) {
        let p = coach.values()[index];
        let at = |v: f64| {
            let mut m = coach.clone();
            m.set_index(index, v).unwrap();
            critical(&m).speed
        };
        // Steps of 1 %: the bisection's 1e-9 m/s then costs 1e-6 of the change, and the
        // five-point stencil's error is of h⁴.
        let h = 1e-2 * p;
        let difference = five_point(at, p, h);
        let error = (exact - difference).abs() / exact.abs();
        println!(
            "dV*/d{name}: exact {:.6e}, central difference {:.6e} (km/h per unit), relative {error:.1e}",
            exact * 3.6,
            difference * 3.6
        );
        assert!(error <= 1e-5, "{name}: {exact} vs {difference}");
    }
}

#[test]
fn a_repeated_eigenvalue_has_no_derivative() {
    // The pitch of rajdhani37's two identical bogie frames: one eigenvalue, twice.
    let coach = Model::new(&rajdhani37::DEFINITION);
    let twin = modes(&coach.matrices())
        .unwrap()
        .into_iter()
        .find(|m| m.multiplicity == 2)
        .unwrap();
    let k = coach.info().parameter_index("k_bfwa_z").unwrap();
    assert!(matches!(
        eigenvalue_derivatives(&coach, twin.eigenvalue, &[k]),
        Err(StabilityError::Repeated { .. })
    ));
}

#[test]
fn damping_ratio_derivatives_are_central_differences_of_the_damping_ratio() {
    // The least-damped mode's ζ, the constraint a minimum damping puts on a suspension.
    let coach = Model::new(&rajdhani37::DEFINITION);
    let mode = least_damped(&coach);
    let names = ["c_bbf_y", "k_bbf_y", "c_bfwa_y"];
    let info = coach.info();
    let indices: Vec<usize> = names
        .iter()
        .map(|n| info.parameter_index(n).unwrap())
        .collect();
    let exact = damping_ratio_derivatives(&coach, mode.eigenvalue, &indices).unwrap();
    for ((name, &index), exact) in names.iter().zip(&indices).zip(&exact) {
        let p = coach.values()[index];
        let at = |v: f64| {
            let mut m = coach.clone();
            m.set_index(index, v).unwrap();
            let lambda = nearest(&m, mode.eigenvalue);
            -lambda.re / lambda.norm()
        };
        let h = 1e-3 * p;
        let difference = five_point(at, p, h);
        let error = (exact - difference).abs() / exact.abs();
        println!(
            "∂ζ/∂{name}: exact {exact:.6e}, central difference {difference:.6e}, relative {error:.1e}"
        );
        assert!(error <= 1e-5, "{name}: {exact} vs {difference}");
    }
}

#[test]
fn the_optimisers_refined_critical_speed_has_its_exact_derivative() {
    // optimise's critical speed (scan, bisection, then Newton on the crossing mode's growth
    // rate) is the value the optimiser sees; its exact gradient is the derivative of that value.
    let coach = Model::new(&rajdhani37::DEFINITION);
    let limit = CriticalSpeedLimit {
        minimum: 180.0 / 3.6,
        range: (10.0 / 3.6, 270.0 / 3.6),
        step: 10.0 / 3.6,
    };
    let names = ["c_bbf_y", "k_bbf_y", "k_bbf_z"];
    let info = coach.info();
    let indices: Vec<usize> = names
        .iter()
        .map(|n| info.parameter_index(n).unwrap())
        .collect();
    let OptimiserCritical::At {
        speed, gradient, ..
    } = optimiser_critical_speed(&coach, &limit, &indices, true).unwrap()
    else {
        panic!("rajdhani37 hunts below 270 km/h");
    };
    println!("refined critical speed {:.9} km/h", speed * 3.6);
    for ((name, &index), exact) in names.iter().zip(&indices).zip(&gradient) {
        let p = coach.values()[index];
        let at = |v: f64| {
            let mut m = coach.clone();
            m.set_index(index, v).unwrap();
            optimiser_critical_speed(&m, &limit, &[], false)
                .unwrap()
                .speed()
        };
        let difference = five_point(at, p, 1e-2 * p);
        // k_bbf_z, a vertical spring, does not reach the lateral hunting mode.
        let error = (exact - difference).abs() / exact.abs().max(1e-12);
        println!(
            "dV*/d{name}: exact {exact:.6e}, central difference {difference:.6e}, relative {error:.1e}"
        );
        assert!(
            error <= 1e-5 || (exact.abs() < 1e-12 && difference.abs() < 1e-12),
            "{name}: {exact} vs {difference}"
        );
    }
}
