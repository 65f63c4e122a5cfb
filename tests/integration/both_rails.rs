//! Both rails of the track (issue 13): a rigid axle on two rails against its closed-form bounce
//! and roll receptances under the vertical profile and the cross-level; rajdhani37 with a rail
//! input under every wheel against the same coach with one vertical input per axle (the
//! paper's configuration) where the track has no cross-level; what the cross-level adds; and
//! the axle-coherence options against their definitions (in phase: one profile without delays,
//! so the car body's bounce shows; independent: the sum of the single axles' responses).

use std::f64::consts::PI;

use railride::models::{rajdhani37, roll_axle};
use railride::runtime::bands::log_spaced;
use railride::runtime::modes::modes;
use railride::runtime::response::{IfUnstable, Method, Spectra, sweep};
use railride::runtime::ride;
use railride::runtime::spectra::{AxleCoherence, ComponentSet, Track, TrackSpectrum};
use railride::runtime::{
    Component, Declarations, InputInfo, LinearSystem, Matrices, Model, ModelInfo, OperatingPoint,
    TrackInput,
};

fn fra5() -> TrackSpectrum {
    "fra:5".parse().unwrap()
}

/// The track fra:5 with `components` (all four when `None`) and `coherence`.
fn track(components: Option<&[Component]>, coherence: AxleCoherence) -> Track {
    Track::new(
        fra5(),
        components.map(|c| ComponentSet::of(c.iter().copied())),
        coherence,
    )
    .unwrap()
}

/// The acceleration PSDs of `matrices` with inputs `info` on `track` at `speed`.
fn psd(info: &ModelInfo, matrices: &Matrices, speed: f64, track: &Track, f: &[f64]) -> Spectra {
    let system = LinearSystem::new(info, matrices.clone(), speed, track).unwrap();
    sweep(&system, f, Method::Auto, IfUnstable::Fail, None)
        .unwrap()
        .acceleration_psd(&track.at_speed(speed).unwrap())
        .unwrap()
}

/// `model` at `speed` on `track`.
fn at(model: &Model, speed: f64, track: &Track) -> OperatingPoint {
    let mut model = model.clone();
    model.set_speed(speed).unwrap();
    OperatingPoint::new(model, *track).unwrap()
}

/// The largest difference between two sets of spectra, relative to each output's peak.
fn largest_difference(a: &Spectra, b: &Spectra) -> f64 {
    let mut worst: f64 = 0.0;
    for o in 0..a.outputs() {
        let peak = b.output(o).iter().fold(0.0_f64, |m, v| m.max(*v));
        for (x, y) in a.output(o).iter().zip(b.output(o)) {
            worst = worst.max((x - y).abs() / peak);
        }
    }
    worst
}

fn rms(psd: &[f64], f: &[f64]) -> f64 {
    let area: f64 = (1..f.len())
        .map(|i| 0.5 * (psd[i] + psd[i - 1]) * (f[i] - f[i - 1]))
        .sum();
    area.sqrt()
}

#[test]
fn an_axle_on_two_rails_bounces_with_the_profile_and_rolls_with_the_cross_level() {
    let model = Model::new(&roll_axle::DEFINITION);
    let value = |name| model.value(name).unwrap();
    let (m, i_x, a, k, c) = (value("m"), value("i_x"), value("a"), value("k"), value("c"));
    let speed = 30.0;
    let frequencies = log_spaced(0.5, 60.0, 300).unwrap();
    let track = track(None, AxleCoherence::Full);
    let temporal = track.at_speed(speed).unwrap();
    let (spectra, _) = ride::acceleration_psd(&at(&model, speed, &track), &frequencies).unwrap();
    for (i, &f) in frequencies.iter().enumerate() {
        let w = 2.0 * PI * f;
        let stiffness = num_complex::Complex64::new(k, w * c);
        let bounce = stiffness / (stiffness - 0.5 * w * w * m);
        let roll = a * stiffness / (2.0 * a * a * stiffness - w * w * i_x);
        let expected = [
            w.powi(4) * bounce.norm_sqr() * temporal.psd(Component::Vertical, f),
            w.powi(4) * (a * roll).norm_sqr() * temporal.psd(Component::CrossLevel, f),
        ];
        for (o, expected) in expected.into_iter().enumerate() {
            let got = spectra.output(o)[i];
            assert!(
                (got - expected).abs() <= 1e-10 * expected,
                "output {o} at {f} Hz: {got} vs {expected}"
            );
        }
    }
    // Without cross-level the rails are one and nothing rolls the axle.
    let profile = self::track(Some(&[Component::Vertical]), AxleCoherence::Full);
    let (flat, _) = ride::acceleration_psd(&at(&model, speed, &profile), &frequencies).unwrap();
    assert!(flat.output(1).iter().all(|&v| v == 0.0));
    assert_eq!(flat.output(0), spectra.output(0));
}

/// rajdhani37 as the paper has it, one vertical input per axle under both wheels: the rail
/// inputs of each axle merged (Ku and Cu columns added), the lateral inputs kept.
fn one_input_per_axle(coach: &Model) -> (ModelInfo, Matrices) {
    let info = coach.info();
    let x = coach.matrices();
    let column = |name: &str| info.inputs.iter().position(|i| i.name == name).unwrap();
    let mut merged = Vec::new();
    let mut kinds = Vec::new();
    for n in 1..=4 {
        merged.push(vec![
            column(&format!("zr{n}_left")),
            column(&format!("zr{n}_right")),
        ]);
        kinds.push(InputInfo {
            name: "zr",
            description: "",
            kind: TrackInput::Vertical,
        });
    }
    for n in 1..=4 {
        merged.push(vec![column(&format!("yr{n}"))]);
        kinds.push(info.inputs[column(&format!("yr{n}"))].clone());
    }
    let sum = |m: &railride::runtime::nalgebra::DMatrix<f64>| {
        railride::runtime::nalgebra::DMatrix::from_fn(m.nrows(), merged.len(), |i, j| {
            merged[j].iter().map(|&k| m[(i, k)]).sum()
        })
    };
    let matrices = Matrices {
        ku: sum(&x.ku),
        cu: sum(&x.cu),
        input_positions: merged.iter().map(|c| x.input_positions[c[0]]).collect(),
        ..x.clone()
    };
    let info = ModelInfo {
        inputs: Box::leak(kinds.into_boxed_slice()),
        declarations: Declarations::NONE,
        ..info.clone()
    };
    (info, matrices)
}

#[test]
fn the_coach_on_two_rails_is_the_papers_without_cross_level_and_rolls_with_it() {
    let coach = Model::new(&rajdhani37::DEFINITION);
    let (info, matrices) = (coach.info(), coach.matrices());
    // Each wheel on its own rail: the rail inputs of an axle are half of the old one each, and
    // roll the axle by ±a.
    let (paper_info, paper) = one_input_per_axle(&coach);
    let speed = coach.speed();
    let frequencies = log_spaced(0.5, 100.0, 1000).unwrap();
    let profile = [Component::Vertical, Component::Alignment];
    for coherence in AxleCoherence::ALL {
        let without = track(Some(&profile), coherence);
        let two_rails = psd(info, &matrices, speed, &without, &frequencies);
        let one_input = psd(&paper_info, &paper, speed, &without, &frequencies);
        let worst = largest_difference(&two_rails, &one_input);
        println!("{coherence}: rail inputs against one input per axle, {worst:.1e} of the peak");
        assert!(worst <= 1e-12, "{coherence}: {worst:e}");
    }
    // The cross-level adds roll of the axles, which reaches the car body's lateral motion above
    // the bogies through the suspension's roll–sway coupling, and nothing vertical.
    let full = psd(
        info,
        &matrices,
        speed,
        &track(None, AxleCoherence::Full),
        &frequencies,
    );
    let profile_only = psd(
        info,
        &matrices,
        speed,
        &track(Some(&profile), AxleCoherence::Full),
        &frequencies,
    );
    for (o, output) in info.outputs.iter().enumerate() {
        let (with, without) = (
            rms(full.output(o), &frequencies),
            rms(profile_only.output(o), &frequencies),
        );
        println!(
            "{:<22} rms {without:.5} → {with:.5} m/s² with cross-level ({:+.2} %)",
            output.name,
            100.0 * (with / without - 1.0)
        );
        if output.name.ends_with("lateral") {
            assert!(
                with > without * 1.001,
                "{}: {with} vs {without}",
                output.name
            );
        } else {
            assert!((with / without - 1.0).abs() < 1e-9, "{}", output.name);
        }
    }
    // The cross-level alone: nothing vertical (the rails' difference cancels in every bounce
    // and pitch), and the car body's roll, which no output shows, as an output of its own.
    let cross_level = track(Some(&[Component::CrossLevel]), AxleCoherence::Full);
    let alone = psd(info, &matrices, speed, &cross_level, &frequencies);
    for (o, output) in info.outputs.iter().enumerate() {
        let share = rms(alone.output(o), &frequencies);
        println!(
            "{:<22} rms {share:.5} m/s² from the cross-level alone",
            output.name
        );
        if output.name.ends_with("vertical") {
            assert_eq!(share, 0.0, "{}", output.name);
        } else {
            assert!(share > 0.0, "{}", output.name);
        }
    }
    let roll = info
        .coordinates
        .iter()
        .position(|c| c.name == "th1")
        .unwrap();
    let mut body_roll = matrices.clone();
    body_roll.co = railride::runtime::nalgebra::DMatrix::from_fn(1, matrices.m.nrows(), |_, j| {
        if j == roll { 1.0 } else { 0.0 }
    });
    // The roll angle's rms (the acceleration PSD over (2πf)⁴) from each component set.
    let angle = |track: &Track| {
        let g = psd(info, &body_roll, speed, track, &frequencies);
        let angle: Vec<f64> = g
            .output(0)
            .iter()
            .zip(&frequencies)
            .map(|(g, f)| g / (2.0 * PI * f).powi(4))
            .collect();
        rms(&angle, &frequencies)
    };
    let (from_profile, from_cross_level) = (
        angle(&track(Some(&profile), AxleCoherence::Full)),
        angle(&cross_level),
    );
    println!(
        "car body roll angle rms: {from_profile:.3e} rad from the vertical profile and alignment, \
         {from_cross_level:.3e} rad from the cross-level"
    );
    assert!(from_cross_level > 0.0);
}

#[test]
fn in_phase_bogies_show_the_car_body_bounce() {
    let coach = Model::new(&rajdhani37::DEFINITION);
    let (info, matrices) = (coach.info(), coach.matrices());
    let speed = coach.speed();
    let bounce = modes(&matrices)
        .unwrap()
        .into_iter()
        .find(|m| m.name(info) == "car body bounce")
        .expect("a car body bounce mode")
        .natural_frequency;
    let frequencies = log_spaced(0.5, 20.0, 4000).unwrap();
    let body = info
        .outputs
        .iter()
        .position(|o| o.name == "body_vertical")
        .unwrap();
    let peak = |coherence| {
        let spectra = psd(
            info,
            &matrices,
            speed,
            &Track::default().with_coherence(coherence),
            &frequencies,
        );
        let g = spectra.output(body);
        let at = (0..g.len()).max_by(|&a, &b| g[a].total_cmp(&g[b])).unwrap();
        frequencies[at]
    };
    let (in_phase, full) = (peak(AxleCoherence::InPhase), peak(AxleCoherence::Full));
    println!(
        "car body bounce {bounce:.3} Hz; body_vertical acceleration PSD peaks at {in_phase:.3} Hz \
         in phase, at {full:.3} Hz with the delays"
    );
    assert!((in_phase - bounce).abs() <= 0.1, "{in_phase} vs {bounce}");
}

#[test]
fn independent_axles_are_the_sum_of_the_single_axles() {
    let coach = Model::new(&rajdhani37::DEFINITION);
    let (info, matrices) = (coach.info(), coach.matrices());
    let speed = coach.speed();
    let frequencies = log_spaced(0.5, 100.0, 600).unwrap();
    let track = track(None, AxleCoherence::Independent);
    let independent = psd(info, &matrices, speed, &track, &frequencies);
    // Each axle alone: the other axles' input columns zeroed, the same track (one position, so
    // the coherence does not matter).
    let mut sum: Option<Vec<Vec<f64>>> = None;
    for axle in 1..=4 {
        let mut alone = matrices.clone();
        for (k, input) in info.inputs.iter().enumerate() {
            if !input.name.contains(&axle.to_string()) {
                alone.ku.column_mut(k).fill(0.0);
                alone.cu.column_mut(k).fill(0.0);
            }
        }
        let single = psd(info, &alone, speed, &Track::from(fra5()), &frequencies);
        let total =
            sum.get_or_insert_with(|| vec![vec![0.0; frequencies.len()]; info.outputs.len()]);
        for (o, total) in total.iter_mut().enumerate() {
            for (t, v) in total.iter_mut().zip(single.output(o)) {
                *t += v;
            }
        }
    }
    let sum = sum.unwrap();
    for (o, total) in sum.iter().enumerate() {
        let peak = total.iter().fold(0.0_f64, |m, v| m.max(*v));
        for (i, (&x, &y)) in independent.output(o).iter().zip(total).enumerate() {
            assert!(
                (x - y).abs() <= 1e-10 * peak,
                "output {o} at {} Hz: {x} vs {y}",
                frequencies[i]
            );
        }
    }
}

/// The roll sign convention (docs/dsl.md §4.7): axes x forward, y left, z up, so a positive roll
/// lifts the left side, and a cross-level z_c = z_L − z_R > 0 (the left rail higher) rolls an
/// axle positive. Checked on rajdhani37's generated matrices by a hand solve of
/// (K − ω²M + iωC)·q = (Ku + iωCu)·u at 0.05 Hz, far below every mode of the axles on the track,
/// where an axle follows its rails: th ≈ z_c/(2a) and bounce ≈ 0 under the rails' difference.
#[test]
fn a_higher_left_rail_rolls_the_axle_positive() {
    use num_complex::Complex64;
    use railride::runtime::nalgebra::{DMatrix, DVector};
    let coach = Model::new(&rajdhani37::DEFINITION);
    let (info, x) = (coach.info(), coach.matrices());
    let w = 2.0 * PI * 0.05;
    let n = x.m.nrows();
    let dynamic = DMatrix::from_fn(n, n, |i, j| {
        Complex64::new(x.k[(i, j)] - w * w * x.m[(i, j)], w * x.c[(i, j)])
    });
    let column = |name: &str| info.inputs.iter().position(|i| i.name == name).unwrap();
    let coordinate = |name: &str| {
        info.coordinates
            .iter()
            .position(|c| c.name == name)
            .unwrap()
    };
    let a = coach.value("a").unwrap();
    // A cross-level of 1 mm under axle 1: the left rail 0.5 mm up, the right one 0.5 mm down.
    let z_c = 1e-3;
    let mut u = DVector::zeros(info.inputs.len());
    u[column("zr1_left")] = 0.5 * z_c;
    u[column("zr1_right")] = -0.5 * z_c;
    let force = DVector::from_fn(n, |i, _| {
        (0..u.len())
            .map(|k| Complex64::new(x.ku[(i, k)], w * x.cu[(i, k)]) * u[k])
            .sum::<Complex64>()
    });
    let q = dynamic.lu().solve(&force).unwrap();
    let roll = q[coordinate("th6")];
    let bounce = q[coordinate("z6")];
    println!("axle 1 under a 1 mm cross-level: roll {roll:.4e} rad, bounce {bounce:.2e} m");
    assert!(
        (roll.re / (z_c / (2.0 * a)) - 1.0).abs() < 0.05 && roll.im.abs() < 0.05 * roll.re,
        "roll {roll} rad, expected +{} rad",
        z_c / (2.0 * a)
    );
    assert!(bounce.norm() < 1e-3 * z_c, "bounce {bounce}");
}
