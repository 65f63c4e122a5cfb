//! The operating point is the one source of the running speed: at 160 km/h its matrices (the
//! creep damping ∝ 1/V), its input delays (x/V) and its track spectrum ((2π/V)·S(2πf/V)) all
//! use 160 km/h, checked against their definitions; ride, sensitivity and simulate give from it
//! the figures the commands print at `--speed 160`; and the exact derivative of the ride with
//! respect to the speed, through the matrices, the delays and the spectrum together, is a
//! central difference of the whole ride.

use std::f64::consts::PI;

use railride::models::rajdhani37;
use railride::runtime::bands::log_spaced;
use railride::runtime::nalgebra::DMatrix;
use railride::runtime::response::IfUnstable;
use railride::runtime::ride;
use railride::runtime::sensitivity::{StudySpec, one_at_a_time};
use railride::runtime::simulate::{RunSettings, simulated_ride};
use railride::runtime::spectra::{Track, TrackSpectrum};
use railride::runtime::{Component, Model, OperatingPoint};

use crate::support::cli::json;

/// rajdhani37 at `kmh` km/h on `track`.
fn coach_at(kmh: f64, track: Track) -> OperatingPoint {
    let mut model = Model::new(&rajdhani37::DEFINITION);
    model.set_speed(kmh / 3.6).unwrap();
    OperatingPoint::new(model, track).unwrap()
}

#[test]
fn an_operating_point_at_160_kmh_uses_160_kmh_everywhere() {
    let v = 160.0 / 3.6;
    let point = coach_at(160.0, Track::default());
    assert_eq!(point.speed(), v);
    // The damping is c0 + c1/V + c2·V entry by entry (the creep forces ∝ 1/V, the wheels'
    // gyroscopic coupling ∝ V): fitted through 100, 130 and 200 km/h, it gives C at 160 km/h.
    let c = |kmh: f64| coach_at(kmh, Track::default()).matrices().c.clone();
    let speeds = [100.0 / 3.6, 130.0 / 3.6, 200.0 / 3.6];
    let samples = speeds.map(|s| c(s * 3.6));
    let basis = DMatrix::from_fn(3, 3, |i, j| [1.0, 1.0 / speeds[i], speeds[i]][j]);
    let inverse = basis.try_inverse().unwrap();
    let at = DMatrix::from_row_slice(1, 3, &[1.0, 1.0 / v, v]) * inverse;
    let expected = &samples[0] * at[0] + &samples[1] * at[1] + &samples[2] * at[2];
    let scale = samples[1].amax();
    let c160 = point.matrices().c.clone();
    assert!((&c160 - &expected).amax() <= 1e-8 * scale);
    assert!(
        (&c160 - &samples[1]).amax() > 1e-3 * scale,
        "the damping depends on V"
    );
    // The delays: each input sees the foremost one's track (x_lead − x_k)/V later.
    let x = &point.matrices().input_positions;
    let lead = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    for (k, &tau) in point.geometry().delays().iter().enumerate() {
        assert!((tau - (lead - x[k]) / v).abs() <= 1e-15 * lead.abs() / v);
    }
    assert!(point.geometry().delays().iter().any(|&tau| tau > 0.1));
    // The spectrum: S_t(f) = (2π/V)·S(2πf/V).
    let spectrum = TrackSpectrum::default();
    for f in [0.5, 1.2, 7.0, 40.0] {
        let expected = 2.0 * PI / v * spectrum.spatial_psd(Component::Vertical, 2.0 * PI * f / v);
        let got = point.spectrum().psd(Component::Vertical, f);
        assert!((got - expected).abs() <= 1e-14 * expected, "{f} Hz");
    }
}

#[test]
fn ride_sensitivity_and_simulate_from_the_point_are_the_commands_at_160_kmh() {
    let point = coach_at(160.0, Track::default());
    let info = point.info();
    // ride
    let frequencies = log_spaced(0.5, 100.0, 400).unwrap();
    let analysis = ride::analyse(&point, &frequencies, IfUnstable::Fail).unwrap();
    let ride = json(&["ride", "--speed", "160", "--points", "400", "--json"]);
    assert_eq!(ride["speed_kmh"].as_f64().unwrap(), 160.0);
    for o in &analysis.outputs {
        let printed = ride["outputs"][o.name]["rms"].as_f64().unwrap();
        assert!((printed - o.rms).abs() <= 1e-12 * o.rms, "{}", o.name);
    }
    // sensitivity: its base figures.
    let spec = StudySpec {
        parameters: vec![info.parameter_index("k_bbf_z").unwrap()],
        steps: vec![0.0],
        outputs: vec![0, 1],
        frequencies: log_spaced(1.1, 15.0, 200).unwrap(),
        if_unstable: IfUnstable::Fail,
    };
    let study = one_at_a_time(&point, &spec).unwrap();
    let sensitivity = json(&[
        "sensitivity",
        "--speed",
        "160",
        "--params",
        "k_bbf_z",
        "--steps",
        "0",
        "--points",
        "200",
        "--json",
    ]);
    let step = &sensitivity["studies"][0]["steps"][0];
    for (slot, &o) in spec.outputs.iter().enumerate() {
        let name = info.outputs[o].name;
        let printed = step["rms"][name].as_f64().unwrap();
        let rms = study.base.rms[slot];
        assert!((printed - rms).abs() <= 1e-12 * rms, "{name}");
    }
    // simulate: a short run, every output's record rms.
    let settings = RunSettings {
        duration: 20.0,
        rate: 100.0,
        ..RunSettings::default()
    };
    let run = simulated_ride(&point, &settings, &mut |_| {}).unwrap();
    let simulate = json(&[
        "simulate",
        "--speed",
        "160km/h",
        "--duration",
        "20",
        "--rate",
        "100",
        "--json",
    ]);
    for (o, output) in info.outputs.iter().zip(&run.outputs) {
        let output = output
            .as_ref()
            .expect("the default track reaches every output");
        let printed = simulate["outputs"][o.name]["rms"].as_f64().unwrap();
        let rms = output.figures.rms;
        assert!((printed - rms).abs() <= 1e-12 * rms, "{}", o.name);
    }
}

#[test]
fn the_exact_speed_elasticity_is_a_central_difference_of_the_whole_ride() {
    // The speed moves the creep terms of the matrices, the input delays and the track's
    // temporal spectrum: the exact elasticity takes all three, each in closed form, and equals
    // the central difference of rms and Wz over ±1e-4 of the speed, each step a whole new
    // operating point.
    let h = 1e-4;
    for track in ["default", "fra:5"] {
        let track = Track::from(track.parse::<TrackSpectrum>().unwrap());
        let point = coach_at(130.0, track);
        let speed = point.info().running_speed().unwrap();
        let spec = StudySpec {
            parameters: vec![speed],
            steps: vec![-h, 0.0, h],
            outputs: vec![0, 1],
            frequencies: log_spaced(1.1, 15.0, 600).unwrap(),
            if_unstable: IfUnstable::Fail,
        };
        let study = one_at_a_time(&point, &spec).unwrap();
        let s = &study.studies[0];
        for o in 0..2 {
            let (down, base, up) = (
                &s.steps[0].figures,
                &s.steps[1].figures,
                &s.steps[2].figures,
            );
            let rms = (up.rms[o] - down.rms[o]) / (2.0 * h * base.rms[o]);
            let wz = (up.sperling_wz[o] - down.sperling_wz[o]) / (2.0 * h * base.sperling_wz[o]);
            let (exact_rms, exact_wz) = (s.elasticity_rms[o].unwrap(), s.elasticity_wz[o].unwrap());
            println!(
                "{} output {o}: rms elasticity {exact_rms:+.6} (difference {rms:+.6}), Wz {exact_wz:+.6} ({wz:+.6})",
                track.spectrum()
            );
            assert!((exact_rms - rms).abs() <= 1e-4, "{exact_rms} vs {rms}");
            assert!((exact_wz - wz).abs() <= 1e-4, "{exact_wz} vs {wz}");
        }
    }
}
