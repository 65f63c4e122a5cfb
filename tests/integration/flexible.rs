//! The flexible car body against closed forms: the free–free beam's frequencies, the modal mass
//! and the forces of the side bearers on the bending coordinates as derived by hand, the
//! flexible coach with a stiff body against the rigid coach, and what `ride`, `modes`,
//! `sensitivity` and `simulate` show of rajdhani37_flex (its PSD peak at the bending frequency,
//! the figures along the car, the bending modes named as such).

use std::f64::consts::PI;

use railride::models::{rajdhani37, rajdhani37_flex, uniform_beam};
use railride::runtime::modes::modes;
use railride::runtime::{Matrices, Model};

use crate::support::cli::{json, run_error, scratch_dir, stdout, usage_error};

/// βₙL of the free–free beam, the n-th positive root of cos β · cosh β = 1, by Newton's method
/// from the textbook estimate (2n + 1)π/2 — found here, not taken from the program.
fn beta(n: usize) -> f64 {
    let mut b = (2 * n + 1) as f64 * PI / 2.0;
    for _ in 0..50 {
        let f = b.cos() * b.cosh() - 1.0;
        let df = b.cos() * b.sinh() - b.sin() * b.cosh();
        b -= f / df;
    }
    b
}

/// The free–free beam's mode n at s ∈ [0, 1] from one end, normalised to 2 there (ride-analysis
/// §10): cosh βs + cos βs − σ(sinh βs + sin βs), σ = (cosh β − cos β)/(sinh β − sin β).
fn phi(n: usize, s: f64) -> f64 {
    let b = beta(n);
    let sigma = (b.cosh() - b.cos()) / (b.sinh() - b.sin());
    let x = b * s;
    x.cosh() + x.cos() - sigma * (x.sinh() + x.sin())
}

fn coordinate(model: &Model, name: &str) -> usize {
    model
        .info()
        .coordinates
        .iter()
        .position(|c| c.name == name)
        .unwrap_or_else(|| panic!("no coordinate {name}"))
}

fn output(model: &Model, name: &str) -> usize {
    model
        .info()
        .outputs
        .iter()
        .position(|o| o.name == name)
        .unwrap_or_else(|| panic!("no output {name}"))
}

fn close(actual: f64, expected: f64, tolerance: f64, what: &str) {
    assert!(
        (actual - expected).abs() <= tolerance * expected.abs().max(1e-300),
        "{what}: {actual}, expected {expected} (relative {:.2e})",
        (actual - expected) / expected
    );
}

#[test]
fn a_free_free_beam_on_soft_springs_bends_at_the_beam_formula() {
    // models/uniform_beam.lag integrates its kinetic energy over the shapes of `free_beam` and
    // its strain energy over curvatures written out independently, by Simpson's rule; its two
    // bending frequencies must be (βₙL)²/(2πL²)·√(EI/μ). At the defaults and at other values.
    for (l, mu, ei) in [(20.0, 1500.0, 3e9), (26.0, 1200.0, 8e9)] {
        let params = uniform_beam::Params {
            l,
            mu,
            ei,
            ..uniform_beam::Params::DEFAULTS
        };
        let model = Model::with_values(&uniform_beam::DEFINITION, &params.values()).unwrap();
        let found = modes(&model.matrices()).unwrap();
        for (n, name) in [(1, "q1"), (2, "q2")] {
            let q = coordinate(&model, name);
            let mode = found
                .iter()
                .find(|m| m.dominant.first().is_some_and(|d| d.coordinate == q))
                .unwrap_or_else(|| panic!("no mode of {name}"));
            let expected = beta(n).powi(2) / (2.0 * PI * l * l) * (ei / mu).sqrt();
            println!(
                "L = {l} m, mode {n}: {:.9} Hz against {expected:.9} Hz",
                mode.natural_frequency
            );
            close(mode.natural_frequency, expected, 1e-6, name);
            assert_eq!(
                mode.name(model.info()),
                format!("beam {} bending", ["first", "second"][n - 1])
            );
        }
    }
}

/// rajdhani37_flex at parameters moved off its defaults, so no hand formula passes by chance.
fn flexible_params() -> rajdhani37_flex::Params {
    rajdhani37_flex::Params {
        m_c: 30000.0,
        k_cb_z: 30e6,
        c_cb_z: 40e3,
        x12: 7.0,
        l_c: 20.0,
        f_bend1: 9.0,
        zeta_bend: 0.03,
        ..rajdhani37_flex::Params::DEFAULTS
    }
}

#[test]
fn the_bending_coordinates_enter_as_derived_by_hand() {
    let p = flexible_params();
    let model = Model::with_values(&rajdhani37_flex::DEFINITION, &p.values()).unwrap();
    let m: Matrices = model.matrices();
    let (q1, q2) = (coordinate(&model, "q1"), coordinate(&model, "q2"));
    let (z1, ph1) = (coordinate(&model, "z1"), coordinate(&model, "ph1"));
    let (z2, z3, th2) = (
        coordinate(&model, "z2"),
        coordinate(&model, "z3"),
        coordinate(&model, "th2"),
    );
    // The pivots at s = 1/2 ± x12/l_c from the rear end; ω₂ of a uniform beam.
    let s_front = 0.5 + p.x12 / p.l_c;
    let s_rear = 0.5 - p.x12 / p.l_c;
    let w1 = 2.0 * PI * p.f_bend1;
    let w2 = w1 * (beta(2) / beta(1)).powi(2);
    let (k, c) = (p.k_cb_z, p.c_cb_z);
    // Modal masses m_c (∫φ² ds = 1 over a uniform body), no inertial coupling to the rigid body.
    close(m.m[(q1, q1)], p.m_c, 1e-12, "M[q1,q1]");
    close(m.m[(q2, q2)], p.m_c, 1e-12, "M[q2,q2]");
    for j in 0..m.m.ncols() {
        if j != q1 {
            assert_eq!(m.m[(q1, j)], 0.0, "M[q1,{j}]");
        }
    }
    // Two side bearers per bolster, each k_cb_z on z1 − x·ph1 + Σφₙqₙ − z_bolster (± t_c·θ).
    let f1 = [phi(1, s_front), phi(1, s_rear)];
    let f2 = [phi(2, s_front), phi(2, s_rear)];
    let square = |f: [f64; 2]| f[0] * f[0] + f[1] * f[1];
    close(
        m.k[(q1, q1)],
        p.m_c * w1 * w1 + 2.0 * k * square(f1),
        1e-9,
        "K[q1,q1]",
    );
    close(
        m.k[(q2, q2)],
        p.m_c * w2 * w2 + 2.0 * k * square(f2),
        1e-9,
        "K[q2,q2]",
    );
    // The symmetric and the antisymmetric shape meet at symmetric pivots only by rounding.
    let cross = 2.0 * k * (f1[0] * f2[0] + f1[1] * f2[1]);
    assert!(
        (m.k[(q1, q2)] - cross).abs() <= 1e-9 * k,
        "K[q1,q2]: {} against {cross}",
        m.k[(q1, q2)]
    );
    close(m.k[(q1, z1)], 2.0 * k * (f1[0] + f1[1]), 1e-9, "K[q1,z1]");
    close(
        m.k[(q2, ph1)],
        2.0 * k * p.x12 * (-f2[0] + f2[1]),
        1e-9,
        "K[q2,ph1]",
    );
    // The generalised forces on the bending of a unit rise of each bolster: 2·k_cb_z·φ there.
    close(-m.k[(q1, z2)], 2.0 * k * f1[0], 1e-9, "K[q1,z2]");
    close(-m.k[(q1, z3)], 2.0 * k * f1[1], 1e-9, "K[q1,z3]");
    close(-m.k[(q2, z3)], 2.0 * k * f2[1], 1e-9, "K[q2,z3]");
    assert!(
        m.k[(q1, th2)].abs() <= 1e-9 * k,
        "the bearers' roll moments cancel"
    );
    close(
        m.c[(q1, q1)],
        2.0 * p.zeta_bend * w1 * p.m_c + 2.0 * c * square(f1),
        1e-9,
        "C[q1,q1]",
    );
    close(-m.c[(q2, z2)], 2.0 * c * f2[0], 1e-9, "C[q2,z2]");
    // The floor points see the bending at their place.
    let x_end = p.l_c / 2.0 - 1.0;
    for (name, x) in [
        ("front_end_vertical", x_end),
        ("body_vertical", 0.0),
        ("rear_pivot_vertical", -p.x12),
    ] {
        let o = output(&model, name);
        let s = 0.5 + x / p.l_c;
        // The shapes are at most 2 in size; the second is 0 at the centre.
        for (q, n) in [(q1, 1), (q2, 2)] {
            assert!(
                (m.co[(o, q)] - phi(n, s)).abs() <= 1e-12,
                "{name}: φ{n} {} against {}",
                m.co[(o, q)],
                phi(n, s)
            );
        }
        assert!((m.co[(o, ph1)] + x).abs() <= 1e-12, "{name}: pitch arm");
    }
}

/// Indices of rajdhani37's coordinates, inputs and outputs in rajdhani37_flex.
fn rigid_in_flexible(rigid: &Model, flexible: &Model) -> Vec<usize> {
    rigid
        .info()
        .coordinates
        .iter()
        .map(|c| coordinate(flexible, c.name))
        .collect()
}

#[test]
fn a_stiff_body_has_the_rigid_coachs_matrices_and_ride() {
    let rigid = Model::new(&rajdhani37::DEFINITION);
    let flexible = Model::new(&rajdhani37_flex::DEFINITION);
    let (r, f) = (rigid.matrices(), flexible.matrices());
    let map = rigid_in_flexible(&rigid, &flexible);
    assert_eq!(f.m.nrows(), r.m.nrows() + 2);
    assert_eq!(flexible.info().inputs.len(), rigid.info().inputs.len());
    for (what, a, b) in [("M", &r.m, &f.m), ("C", &r.c, &f.c), ("K", &r.k, &f.k)] {
        let scale = a.amax();
        for (i, &fi) in map.iter().enumerate() {
            for (j, &fj) in map.iter().enumerate() {
                assert!(
                    (a[(i, j)] - b[(fi, fj)]).abs() <= 1e-12 * scale,
                    "{what}[{i}][{j}]: {} vs {}",
                    a[(i, j)],
                    b[(fi, fj)]
                );
            }
        }
    }
    for (i, &fi) in map.iter().enumerate() {
        for u in 0..r.ku.ncols() {
            assert_eq!(r.ku[(i, u)], f.ku[(fi, u)], "Ku[{i}][{u}]");
            assert_eq!(r.cu[(i, u)], f.cu[(fi, u)], "Cu[{i}][{u}]");
        }
    }
    // The ride of the coach whose body bends at 1 kHz is the rigid coach's, output by output.
    let stiff = json(&[
        "ride",
        "--model",
        "rajdhani37_flex",
        "--set",
        "f_bend1=1000Hz",
        "--json",
    ]);
    let reference = json(&["ride", "--model", "rajdhani37", "--json"]);
    let outputs = reference["outputs"].as_object().unwrap();
    assert_eq!(outputs.len(), 6);
    for (name, o) in outputs {
        for key in ["rms", "sperling_wz", "iso2631_weighted_rms"] {
            let (a, b) = (
                stiff["outputs"][name][key].as_f64().unwrap(),
                o[key].as_f64().unwrap(),
            );
            println!("{name} {key}: stiff flexible {a:.6}, rigid {b:.6}");
            close(a, b, 1e-3, &format!("{name} {key}"));
        }
    }
    // Stiffer still, the modal solve would lose its digits (at 1 MHz, a body rms of 90 m/s²):
    // the solve that keeps them is taken, and the ride is the rigid coach's to the bending's
    // own effect, (f_rigid/f_bend)²: 1e-6 at 10 kHz, rounding at 1 MHz.
    for (bend, tolerance) in [("f_bend1=10000Hz", 1e-5), ("f_bend1=1e6Hz", 1e-8)] {
        let stiff = json(&[
            "ride",
            "--model",
            "rajdhani37_flex",
            "--set",
            bend,
            "--json",
        ]);
        assert_eq!(stiff["modal"], false, "{bend}");
        for (name, o) in outputs {
            let (a, b) = (
                stiff["outputs"][name]["rms"].as_f64().unwrap(),
                o["rms"].as_f64().unwrap(),
            );
            close(a, b, tolerance, &format!("{bend}: {name} rms"));
        }
    }
    // Beyond what double precision resolves the figures do not exist, and the error says why,
    // with neither "marginal" nor a damping ratio that contradicts the growth rate.
    for bend in ["f_bend1=5e6Hz", "f_bend1=1e8Hz"] {
        let e = run_error(&["ride", "--model", "rajdhani37_flex", "--set", bend]);
        assert!(
            e.contains("cannot be resolved beside the stiffest mode") && !e.contains("marginal"),
            "{bend}: {e}"
        );
    }
    // A body shorter than its bogie spacing leaves the beam its shapes describe.
    let e = usage_error(&["ride", "--model", "rajdhani37_flex", "--set", "l_c=10m"]);
    assert!(e.contains("output `front_pivot_vertical` at x = 7.391 m lies beyond the ends of the car body, 5.000 m"), "{e}");
    let e = usage_error(&["modes", "--model", "rajdhani37_flex", "--set", "l_c=1m"]);
    assert!(e.contains("beyond the ends of the car body"), "{e}");
}

#[test]
fn rajdhani37_flex_rides_with_its_bending_at_the_car_centre_and_along_the_car() {
    let modes = json(&["modes", "--model", "rajdhani37_flex", "--json"]);
    let bending = |name: &str| {
        modes["modes"]
            .as_array()
            .unwrap()
            .iter()
            .find(|m| m["name"] == name)
            .unwrap_or_else(|| panic!("no mode named {name}"))["frequency_hz"]
            .as_f64()
            .unwrap()
    };
    let first = bending("car body first vertical bending");
    let second = bending("car body second vertical bending");
    println!("bending modes: {first:.3} Hz, {second:.3} Hz");
    // The side bearers stiffen the free body's 10 Hz a little.
    assert!((9.0..11.0).contains(&first), "{first}");
    let dir = scratch_dir("flexible-ride");
    let out = dir.to_str().unwrap();
    let ride = json(&["ride", "--model", "rajdhani37_flex", "--out", out, "--json"]);
    // At the car centre the highest vertical PSD peak is the first bending.
    let peak = ride["outputs"]["body_vertical"]["peaks"][0]["frequency_hz"]
        .as_f64()
        .unwrap();
    println!("body_vertical's highest peak at {peak:.3} Hz");
    assert!((peak / first - 1.0).abs() <= 0.1, "{peak} against {first}");
    // A rigid body misses the mid-car vertical level that the bending adds.
    let rigid = json(&["ride", "--model", "rajdhani37", "--json"]);
    let aw = |r: &serde_json::Value| {
        r["outputs"]["body_vertical"]["iso2631_weighted_rms"]
            .as_f64()
            .unwrap()
    };
    println!(
        "car centre a_w: flexible {:.4}, rigid {:.4} m/s²",
        aw(&ride),
        aw(&rigid)
    );
    assert!(aw(&ride) > 2.5 * aw(&rigid));
    // Five stations, front first, at the places the model file gives them.
    let stations = ride["along_car"].as_array().unwrap();
    let places: Vec<&str> = stations
        .iter()
        .map(|s| s["place"].as_str().unwrap())
        .collect();
    assert_eq!(
        places,
        ["front_end", "front_pivot", "body", "rear_pivot", "rear_end"]
    );
    let x: Vec<f64> = stations
        .iter()
        .map(|s| s["x_m"].as_f64().unwrap())
        .collect();
    let (x12, x_end) = (7.3915, 21.3 / 2.0 - 1.0);
    for (a, b) in x.iter().zip([x_end, x12, 0.0, -x12, -x_end]) {
        assert!((a - b).abs() < 1e-12, "{a} against {b}");
    }
    // Each station's figures are its outputs' and its place's.
    for s in stations {
        let place = s["place"].as_str().unwrap();
        for direction in ["vertical", "lateral"] {
            let name = format!("{place}_{direction}");
            for key in ["sperling_wz", "iso2631_weighted_rms"] {
                let shown = s[direction][key].as_f64().unwrap();
                let figure = ride["outputs"][&name][key].as_f64().unwrap();
                assert_eq!(shown, figure, "{name} {key}");
            }
            assert_eq!(s[direction]["output"], name.as_str());
        }
        let n_mv = s["n_mv"].as_f64().unwrap();
        assert_eq!(n_mv, ride["en12299_n_mv_estimate"][place].as_f64().unwrap());
    }
    // The table and the charts.
    let text = stdout(&["ride", "--model", "rajdhani37_flex"]);
    assert!(text.contains("Comfort along the car"), "{text}");
    for chart in ["along_car_wz.svg", "along_car_aw.svg", "along_car_nmv.svg"] {
        let svg = std::fs::read_to_string(dir.join(chart)).unwrap();
        let document = roxmltree::Document::parse(&svg).unwrap();
        let texts: Vec<&str> = document.descendants().filter_map(|n| n.text()).collect();
        assert!(
            texts.iter().any(|t| t.contains("position along the car")),
            "{chart}: no x axis"
        );
    }
    // The positions follow the parameters: at l_c = 20 m the end stations are 1 m inside the
    // ends, ±(20/2 − 1) m, the pivots' stay at ±x12, the centre at 0 (rajdhani37_flex.lag's
    // `x_end = l_c/2 - 1`).
    let shorter = json(&[
        "ride",
        "--model",
        "rajdhani37_flex",
        "--set",
        "l_c=20m",
        "--json",
    ]);
    let x12 = rajdhani37_flex::Params::DEFAULTS.x12;
    let positions: Vec<f64> = shorter["along_car"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["x_m"].as_f64().unwrap())
        .collect();
    let expected = [9.0, x12, 0.0, -x12, -9.0];
    assert_eq!(positions.len(), expected.len());
    for (x, e) in positions.iter().zip(expected) {
        assert!((x - e).abs() < 1e-12, "{positions:?} vs {expected:?}");
    }
    assert!(shorter.get("along_car_moved_by").is_none());
    // The rigid coach's outputs have positions too: its three places. A model without
    // positions has no stations.
    assert_eq!(rigid["along_car"].as_array().unwrap().len(), 3);
    let quarter_car = json(&["ride", "--model", "quarter_car", "--json"]);
    assert!(quarter_car.get("along_car").is_none());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn modes_draws_the_bending_modes_bent() {
    let dir = scratch_dir("flexible-modes");
    let out = dir.to_str().unwrap();
    let modes = json(&[
        "modes",
        "--model",
        "rajdhani37_flex",
        "--out",
        out,
        "--json",
    ]);
    let list = modes["modes"].as_array().unwrap();
    let first = list
        .iter()
        .position(|m| m["name"] == "car body first vertical bending")
        .unwrap();
    assert!(first >= 12, "the bending is beyond the lowest twelve here");
    // Drawn besides the lowest twelve, its side view a bent outline whose ends rise above its
    // middle (the first shape is +2 at the ends, −1.2 at the centre).
    let svg = std::fs::read_to_string(dir.join(format!("mode_{:02}.svg", first + 1))).unwrap();
    let document = roxmltree::Document::parse(&svg).unwrap();
    let outline = document
        .descendants()
        .find(|n| n.has_tag_name("polygon"))
        .expect("a bent outline");
    let points: Vec<(f64, f64)> = outline
        .attribute("points")
        .unwrap()
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect();
    // The top edge, rear end to front end; page y runs down, so the raised ends have the
    // smaller y (the mode is drawn at the phase where its largest component, the bending, is
    // positive).
    let top = &points[..points.len() / 2];
    let (end, middle) = (top[0].1, top[top.len() / 2].1);
    assert!(
        end < middle - 1.0,
        "the outline is not bent with its ends up: {end} and {middle}"
    );
    assert!(
        std::fs::read_dir(&dir).unwrap().count() >= 14,
        "modes.csv, twelve drawings and the bending's"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn sensitivity_to_the_bending_frequency_matches_differences_of_ride() {
    let study = json(&[
        "sensitivity",
        "--model",
        "rajdhani37_flex",
        "--group",
        "flexible",
        "--json",
    ]);
    let f_bend1 = study["studies"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["parameter"] == "f_bend1")
        .unwrap();
    let output = study["outputs"][0].as_str().unwrap().to_string();
    let elasticity = f_bend1["elasticity_wz"][&output].as_f64().unwrap();
    // The exact elasticity of Wz against a central difference of two rides, ±0.1 %, over the
    // study's band (the paper's 1.1–15 Hz).
    let wz = |f: f64| {
        json(&[
            "ride",
            "--model",
            "rajdhani37_flex",
            "--set",
            &format!("f_bend1={f}Hz"),
            "--fmin",
            "1.1",
            "--fmax",
            "15",
            "--json",
        ])["outputs"][&output]["sperling_wz"]
            .as_f64()
            .unwrap()
    };
    let (up, down, base) = (wz(10.01), wz(9.99), wz(10.0));
    let difference = (up - down) / 0.02 * 10.0 / base;
    println!(
        "{output}: elasticity of Wz to f_bend1 {elasticity:.6}, central difference {difference:.6}"
    );
    assert!(elasticity < 0.0, "a stiffer body rides better at its end");
    close(elasticity, difference, 1e-3, "elasticity");
}

#[test]
fn simulate_judges_the_record_along_the_car() {
    let dir = scratch_dir("flexible-simulate");
    let out = dir.to_str().unwrap();
    let run = json(&[
        "simulate",
        "--model",
        "rajdhani37_flex",
        "--duration",
        "30",
        "--out",
        out,
        "--json",
    ]);
    let stations = run["along_car"].as_array().unwrap();
    assert_eq!(stations.len(), 5);
    for s in stations {
        let place = s["place"].as_str().unwrap();
        for direction in ["vertical", "lateral"] {
            let name = format!("{place}_{direction}");
            let (station, output) = (&s[direction], &run["outputs"][&name]);
            let aw = station["iso2631_weighted_rms"].as_f64().unwrap();
            assert_eq!(aw, output["a_w"].as_f64().unwrap());
            let wz = station["sperling_wz"].as_f64().unwrap();
            assert_eq!(wz, output["sperling_wz"].as_f64().unwrap());
        }
        let n_mv = s["n_mv"].as_f64().unwrap();
        assert_eq!(n_mv, run["en12299"][place]["n_mv_mean"].as_f64().unwrap());
    }
    assert!(dir.join("along_car_nmv.svg").exists());
    let text = stdout(&["simulate", "--model", "rajdhani37_flex", "--duration", "30"]);
    assert!(
        text.contains("Comfort along the car, of the record"),
        "{text}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_record_of_a_bending_body_is_explained_by_the_flexible_coach_and_fitted() {
    // A record of the coach whose body bends at 9 Hz: the rigid coach cannot explain its car
    // centre near the bending (the 8 and 10 Hz bands several times the prediction), the
    // flexible one can, and `fit` finds the bending frequency and damping it was made with.
    let dir = scratch_dir("flexible-record");
    let run = dir.join("run");
    stdout(&[
        "simulate",
        "--model",
        "rajdhani37_flex",
        "--set",
        "f_bend1=9Hz",
        "--out",
        run.to_str().unwrap(),
    ]);
    let record = run.join("acceleration.csv");
    let record = record.to_str().unwrap();
    // The rigid coach reads the outputs it has; the others are left out (`-`).
    let columns = "time_s,-,-,front_pivot_vertical,front_pivot_lateral,body_vertical,\
                   body_lateral,rear_pivot_vertical,rear_pivot_lateral,-,-";
    let rigid = json(&[
        "compare",
        "--model",
        "rajdhani37",
        "--measured",
        record,
        "--columns",
        columns,
        "--json",
    ]);
    let flexible = json(&[
        "compare",
        "--model",
        "rajdhani37_flex",
        "--set",
        "f_bend1=9Hz",
        "--measured",
        record,
        "--json",
    ]);
    let misfit = |c: &serde_json::Value| c["outputs"]["body_vertical"]["misfit"].as_f64().unwrap();
    println!(
        "body_vertical misfit: rigid {:.3}, flexible {:.3}",
        misfit(&rigid),
        misfit(&flexible)
    );
    assert!(misfit(&rigid) > 10.0 * misfit(&flexible));
    let ratio = |c: &serde_json::Value, band: &str| {
        c["outputs"]["body_vertical"]["bands"]
            .as_array()
            .unwrap()
            .iter()
            .find(|b| b["nominal_hz"] == band)
            .unwrap()["ratio"]
            .as_f64()
            .unwrap()
    };
    for band in ["8", "10"] {
        println!(
            "{band} Hz band, measured over predicted: rigid {:.2}, flexible {:.2}",
            ratio(&rigid, band),
            ratio(&flexible, band)
        );
        assert!(ratio(&rigid, band) > 2.0);
        assert!((ratio(&flexible, band) - 1.0).abs() < 0.3);
    }
    let fit = json(&[
        "fit",
        "--model",
        "rajdhani37_flex",
        "--measured",
        record,
        "--params",
        "f_bend1,zeta_bend",
        "--json",
    ]);
    for (p, truth) in fit["parameters"]
        .as_array()
        .unwrap()
        .iter()
        .zip([9.0, 0.02])
    {
        let (value, error) = (
            p["fitted"].as_f64().unwrap(),
            p["std_error"].as_f64().unwrap(),
        );
        println!("{}: {value:.5} ± {error:.1e}, made with {truth}", p["name"]);
        assert!(p["identified"].as_bool().unwrap());
        assert!((value - truth).abs() <= 4.0 * error, "{}", p["name"]);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
