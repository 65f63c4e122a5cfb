//! The exact derivatives of rajdhani37's stability against central differences of the whole
//! eigen-decomposition: of the least-damped mode's eigenvalue at 130 km/h with respect to the
//! secondary and primary lateral suspension, the wheelbase and the speed, and of the critical
//! speed with respect to the secondary and primary lateral suspension, each found again by a
//! bisection of the test's own at the parameter stepped up and down (five-point central
//! differences); and the runtime's one critical-speed search (scan, bisection, Newton) against
//! that bisection and against central differences of itself.

use num_complex::Complex64;
use railride::models::{rajdhani37, wheelset};
use railride::runtime::Model;
use railride::runtime::critical_speed::{self, CriticalSpeed, SpeedScan};
use railride::runtime::modes::{MARGINAL_GROWTH_RATE, Mode, Stability, modes};
use railride::runtime::stability::{
    StabilityError, damping_ratio_derivatives, eigenvalue_derivatives,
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

/// m/s in one km/h: the test's own conversion, independent of the runtime's.
const KMH: f64 = 1000.0 / 3600.0;

/// The lowest speed of 150–200 km/h at which a mode of `model` grows, by a bisection of the
/// test's own on the stability of every mode, to 1e-9 m/s, and the growing mode there.
fn bisected(model: &Model) -> (f64, Mode) {
    let mut m = model.clone();
    let mut unstable = |v: f64| -> Option<Mode> {
        m.set_speed(v).unwrap();
        modes(&m.matrices())
            .unwrap()
            .into_iter()
            .filter(|mode| mode.stability == Stability::Unstable)
            .max_by(|a, b| a.eigenvalue.re.total_cmp(&b.eigenvalue.re))
    };
    let speeds: Vec<f64> = (150..=200).step_by(5).map(|v| v as f64 * KMH).collect();
    let first = speeds
        .iter()
        .position(|&v| unstable(v).is_some())
        .expect("rajdhani37 hunts below 200 km/h");
    let (mut low, mut high) = (speeds[first - 1], speeds[first]);
    let mut mode = unstable(high).unwrap();
    while high - low > 1e-9 {
        let middle = 0.5 * (low + high);
        match unstable(middle) {
            Some(m) => (high, mode) = (middle, m),
            None => low = middle,
        }
    }
    (high, mode)
}

#[test]
fn critical_speed_derivatives_are_central_differences_of_the_critical_speed() {
    let coach = Model::new(&rajdhani37::DEFINITION);
    let (speed, mode) = bisected(&coach);
    println!(
        "critical speed {:.4} km/h, mode at {:.4} Hz",
        speed / KMH,
        mode.damped_frequency
    );
    let mut at_critical = coach.clone();
    at_critical.set_speed(speed).unwrap();
    let names = ["c_bbf_y", "k_bbf_y", "k_bfwa_y"];
    let info = coach.info();
    let indices: Vec<usize> = names
        .iter()
        .map(|n| info.parameter_index(n).unwrap())
        .collect();
    let exact = critical_speed::derivatives(&at_critical, mode.eigenvalue, &indices).unwrap();
    for ((name, &index), exact) in names.iter().zip(&indices).zip(&exact) {
        let p = coach.values()[index];
        let at = |v: f64| {
            let mut m = coach.clone();
            m.set_index(index, v).unwrap();
            bisected(&m).0
        };
        // Steps of 1 %: the bisection's 1e-9 m/s then costs 1e-6 of the change, and the
        // five-point stencil's error is of h⁴.
        let h = 1e-2 * p;
        let difference = five_point(at, p, h);
        let error = (exact - difference).abs() / exact.abs();
        println!(
            "dV*/d{name}: exact {:.6e}, central difference {:.6e} (km/h per unit), relative {error:.1e}",
            exact / KMH,
            difference / KMH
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
fn the_refined_critical_speed_is_the_bisections_and_has_its_exact_derivative() {
    // The runtime's search (scan, bisection, then Newton on the crossing mode's growth rate)
    // is the value every caller sees; it is the test's bisection to rounding, and its exact
    // gradient is the derivative of that value.
    let coach = Model::new(&rajdhani37::DEFINITION);
    let scan = SpeedScan::new(10.0 * KMH, 270.0 * KMH, 10.0 * KMH).unwrap();
    let refined = |model: &Model| match critical_speed::search(model, &scan).unwrap().critical {
        CriticalSpeed::At(crossing) => crossing,
        CriticalSpeed::StableThrough { .. } => panic!("rajdhani37 hunts below 270 km/h"),
    };
    let info = coach.info();
    let crossing = refined(&coach);
    let (bisected, _) = bisected(&coach);
    println!(
        "refined critical speed {:.9} km/h, bisected {:.9} km/h",
        crossing.speed / KMH,
        bisected / KMH
    );
    // The bisection finds where a mode is unstable, Re λ > MARGINAL_GROWTH_RATE; Newton where
    // Re λ = 0: a growth rate's worth of speed apart.
    let mut at_critical = coach.clone();
    at_critical.set_speed(crossing.speed).unwrap();
    let speed_index = info.parameter_index("speed").unwrap();
    let rate =
        eigenvalue_derivatives(&at_critical, crossing.eigenvalue, &[speed_index]).unwrap()[0].re;
    let expected = crossing.speed + MARGINAL_GROWTH_RATE / rate;
    println!(
        "bisected − refined {:.3e} m/s, Δ of the marginal band {:.3e} m/s",
        bisected - crossing.speed,
        MARGINAL_GROWTH_RATE / rate
    );
    assert!(
        (bisected - expected).abs() <= 1e-9 * bisected,
        "{bisected} vs {expected}"
    );
    let names = ["c_bbf_y", "k_bbf_y", "k_bbf_z"];
    let indices: Vec<usize> = names
        .iter()
        .map(|n| info.parameter_index(n).unwrap())
        .collect();
    let gradient =
        critical_speed::derivatives(&at_critical, crossing.eigenvalue, &indices).unwrap();
    for ((name, &index), exact) in names.iter().zip(&indices).zip(&gradient) {
        let p = coach.values()[index];
        let at = |v: f64| {
            let mut m = coach.clone();
            m.set_index(index, v).unwrap();
            refined(&m).speed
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

/// The critical speed is one search for every caller: `modes --speeds`, the report and
/// `optimise` give the same refined value from their different scans. The optimisation moves
/// only the car body's pitch inertia, which the lateral hunting mode does not see (rajdhani37's
/// vertical and lateral motions are apart), so its optimum has the start's critical speed.
#[test]
fn modes_the_report_and_optimise_give_one_critical_speed() {
    use crate::support::cli::{json, scratch_dir};
    let modes = json(&["modes", "--speeds", "100:300:10", "--json"]);
    let from_modes = modes["critical_speed_kmh"].as_f64().unwrap();
    let dir = scratch_dir("one_critical_speed");
    let report = json(&[
        "report",
        "--group",
        "secondary",
        "--out",
        dir.to_str().unwrap(),
        "--json",
    ]);
    let from_report = report["critical_speed_kmh"].as_f64().unwrap();
    let optimised = json(&[
        "optimise",
        "--params",
        "i_cy",
        "--objective",
        "wz:body_vertical",
        "--min-critical-speed",
        "150",
        "--json",
    ]);
    let limit = optimised["constraints"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == "critical_speed")
        .unwrap();
    let from_optimise = limit["value"].as_f64().unwrap();
    println!("modes {from_modes:.9}, report {from_report:.9}, optimise {from_optimise:.9} km/h");
    for value in [from_report, from_optimise] {
        assert!(
            (value - from_modes).abs() <= 1e-6 * from_modes,
            "{value} vs {from_modes}"
        );
    }
    // The tolerances are printed with the value.
    assert!(modes["tolerances"]["newton_relative"].as_f64().unwrap() > 0.0);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A wheelset on soft lateral and longitudinal springs and no lateral damper hunts at 300 km/h
/// (it goes unstable near 102 km/h): its lateral displacement carries most of the mode's
/// energy, but the mode is named with its yaw, which is what makes it hunting.
#[test]
fn a_hunting_mode_is_named_with_its_yaw() {
    let mut axle = Model::new(&wheelset::DEFINITION);
    for (name, value) in [
        ("k_x", 0.2e6),
        ("k_y", 0.2e6),
        ("c_y", 0.0),
        ("speed", 300.0 / 3.6),
    ] {
        axle.set(name, value).unwrap();
    }
    let found = modes(&axle.matrices()).unwrap();
    let hunting = found
        .iter()
        .find(|m| m.stability == Stability::Unstable)
        .expect("the wheelset hunts");
    let info = axle.info();
    let yaw = info
        .coordinates
        .iter()
        .position(|c| c.name == "ps")
        .unwrap();
    let lateral = hunting.dominant[0].coordinate;
    assert_eq!(info.coordinates[lateral].name, "y");
    let yaw_share = hunting
        .dominant
        .iter()
        .find(|p| p.coordinate == yaw)
        .unwrap()
        .share;
    // Below half the lateral's share: the general rule would leave it out of the name.
    assert!(yaw_share < 0.5 * hunting.dominant[0].share, "{yaw_share}");
    assert_eq!(hunting.name(info), "wheel axle lateral and yaw");
}
