//! The Rajdhani coach model against its specification (shared/reference/rajdhani37.md): the
//! matrix order, hand-derived entries at non-default parameter values, the checks the
//! specification lists, and the modes at the paper's running speed.

use railride::models::rajdhani37::{self, Params};
use railride::runtime::modes::{Stability, modes};
use railride::runtime::{Matrices, Model};

/// The coach's matrices at `p`.
fn matrices(p: &Params) -> Matrices {
    Model::with_values(&rajdhani37::DEFINITION, &p.values())
        .expect("test values inside the ranges")
        .matrices()
}

const COORDINATES: &str = "y1 z1 th1 ph1 ps1 y2 z2 th2 y3 z3 th3 y4 z4 th4 ph4 ps4 y5 z5 th5 ph5 ps5 \
     y6 z6 th6 ps6 y7 z7 th7 ps7 y8 z8 th8 ps8 y9 z9 th9 ps9";
const INPUTS: &str = "zr1_left zr1_right zr2_left zr2_right zr3_left zr3_right zr4_left zr4_right \
     yr1 yr2 yr3 yr4";
const OUTPUTS: &str = "body_vertical body_lateral front_pivot_vertical front_pivot_lateral \
     rear_pivot_vertical rear_pivot_lateral";

fn index(name: &str) -> usize {
    COORDINATES
        .split_whitespace()
        .position(|c| c == name)
        .unwrap()
}

fn input(name: &str) -> usize {
    INPUTS.split_whitespace().position(|c| c == name).unwrap()
}

/// Parameters moved away from Table 1, so no hand formula can pass by coincidence.
fn params() -> Params {
    Params {
        m_c: 30000.0,
        i_cx: 50000.0,
        k_cb_z: 30e6,
        k_cb_y: 15e6,
        k_bbf_z: 0.5e6,
        k_bfwa_z: 0.3e6,
        k_bfwa_y: 10e6,
        c_bfwa_y: 0.4e6,
        t_c: 0.9,
        t_w: 1.1,
        z12: 1.3,
        x12: 7.0,
        x46: 1.3,
        a: 0.75,
        conicity: 0.2,
        f11: 7e6,
        f12: 1.2e4,
        f33: 8e6,
        speed: 30.0,
        r0: 0.45,
        i_wy: 120.0,
        k_pad: 50e6,
        k_ballast: 200e6,
        k_subgrade: 70e6,
        c_pad: 40e3,
        c_ballast: 60e3,
        c_subgrade: 30e3,
        ..Params::DEFAULTS
    }
}

fn close(actual: f64, expected: f64, what: &str) {
    assert!(
        (actual - expected).abs() <= 1e-12 * expected.abs().max(1.0),
        "{what}: {actual}, expected {expected}"
    );
}

#[test]
fn names_and_order_are_the_interface() {
    let info = &rajdhani37::DEFINITION.info;
    let names: Vec<&str> = info.coordinates.iter().map(|c| c.name).collect();
    assert_eq!(names, COORDINATES.split_whitespace().collect::<Vec<_>>());
    let inputs: Vec<&str> = info.inputs.iter().map(|c| c.name).collect();
    assert_eq!(inputs, INPUTS.split_whitespace().collect::<Vec<_>>());
    let outputs: Vec<&str> = info.outputs.iter().map(|c| c.name).collect();
    assert_eq!(outputs, OUTPUTS.split_whitespace().collect::<Vec<_>>());
    let x = matrices(&Params::DEFAULTS);
    assert_eq!(
        (x.m.shape(), x.k.shape(), x.ku.shape(), x.co.shape()),
        ((37, 37), (37, 37), (37, 12), (6, 37))
    );
}

#[test]
fn mass_matrix_is_diagonal_with_the_body_inertias() {
    let p = params();
    let x = matrices(&p);
    let expected = |name: &str| match name {
        "y1" | "z1" => p.m_c,
        "th1" => p.i_cx,
        "ph1" => p.i_cy,
        "ps1" => p.i_cz,
        "y2" | "z2" | "y3" | "z3" => p.m_b,
        "th2" | "th3" => p.i_bx,
        "y4" | "z4" | "y5" | "z5" => p.m_bf,
        "th4" | "th5" => p.i_bfx,
        "ph4" | "ph5" => p.i_bfy,
        "ps4" | "ps5" => p.i_bfz,
        n if n.starts_with("th") => p.i_wx,
        n if n.starts_with("ps") => p.i_wz,
        _ => p.m_w,
    };
    for (i, name) in COORDINATES.split_whitespace().enumerate() {
        for j in 0..37 {
            let e = if i == j { expected(name) } else { 0.0 };
            close(x.m[(i, j)], e, &format!("M[{name}][{j}]"));
        }
    }
}

#[test]
fn hand_derived_stiffness_and_damping_entries() {
    let p = params();
    let x = matrices(&p);
    let (k, c) = (&x.k, &x.c);
    let at = |name: &str| index(name);
    // Two side bearers on each of two bolsters.
    close(k[(at("z1"), at("z1"))], 4.0 * p.k_cb_z, "K[z1][z1]");
    // Side bearers at ±t_c, and the lateral elements z12 below the car body c.g.
    close(
        k[(at("th1"), at("th1"))],
        4.0 * p.k_cb_z * p.t_c.powi(2) + 4.0 * p.k_cb_y * p.z12.powi(2),
        "K[th1][th1]",
    );
    // Bolster: two side bearers above, four secondary springs below.
    close(
        k[(at("z2"), at("z2"))],
        2.0 * p.k_cb_z + 4.0 * p.k_bbf_z,
        "K[z2][z2]",
    );
    // Bogie frame: four secondary springs above, eight primary springs below.
    close(
        k[(at("z4"), at("z4"))],
        4.0 * p.k_bbf_z + 8.0 * p.k_bfwa_z,
        "K[z4][z4]",
    );
    // Axle: four primary springs, two wheels on the track in series (pad, ballast, subgrade).
    let k_t = 1.0 / (1.0 / p.k_pad + 1.0 / p.k_ballast + 1.0 / p.k_subgrade);
    let c_t = 1.0 / (1.0 / p.c_pad + 1.0 / p.c_ballast + 1.0 / p.c_subgrade);
    for (n, (z, th)) in [("z6", "th6"), ("z7", "th7"), ("z8", "th8"), ("z9", "th9")]
        .into_iter()
        .enumerate()
    {
        close(
            k[(at(z), at(z))],
            4.0 * p.k_bfwa_z + 2.0 * k_t,
            &format!("K[{z}][{z}]"),
        );
        // Each wheel on its own rail: the left one (at +a) lifts and rolls the axle by +a, the
        // right one by −a.
        for (rail, sign) in [("left", 1.0), ("right", -1.0)] {
            let zr = format!("zr{}_{rail}", n + 1);
            let u = input(&zr);
            close(x.ku[(at(z), u)], k_t, &format!("Ku[{z}][{zr}]"));
            close(x.cu[(at(z), u)], c_t, &format!("Cu[{z}][{zr}]"));
            close(
                x.ku[(at(th), u)],
                sign * k_t * p.a,
                &format!("Ku[{th}][{zr}]"),
            );
            close(
                x.cu[(at(th), u)],
                sign * c_t * p.a,
                &format!("Cu[{th}][{zr}]"),
            );
        }
    }
    // Roll and bounce of an axle do not couple: the wheels and springs sit symmetrically.
    for (th, z) in [
        ("th6", "z6"),
        ("th7", "z7"),
        ("th8", "z8"),
        ("th9", "z9"),
        ("th1", "z1"),
    ] {
        assert_eq!(k[(at(th), at(z))], 0.0, "K[{th}][{z}]");
        assert_eq!(k[(at(z), at(th))], 0.0, "K[{z}][{th}]");
        assert_eq!(c[(at(th), at(z))], 0.0, "C[{th}][{z}]");
    }
    // Creep on each axle, with W = (m_c + 2 m_b + 2 m_bf + 4 m_w)·g/4.
    let w = (p.m_c + 2.0 * p.m_b + 2.0 * p.m_bf + 4.0 * p.m_w) * p.g / 4.0;
    let (v, lambda) = (p.speed, p.conicity);
    for (n, (y, ps, th)) in [
        ("y6", "ps6", "th6"),
        ("y7", "ps7", "th7"),
        ("y8", "ps8", "th8"),
        ("y9", "ps9", "th9"),
    ]
    .into_iter()
    .enumerate()
    {
        let yr = input(&format!("yr{}", n + 1));
        close(k[(at(y), at(ps))], -2.0 * p.f11, &format!("K[{y}][{ps}]"));
        close(
            k[(at(ps), at(y))],
            2.0 * p.f33 * p.a * lambda / p.r0,
            &format!("K[{ps}][{y}]"),
        );
        close(
            c[(at(y), at(y))],
            2.0 * p.c_bfwa_y + 2.0 * p.f11 / v,
            &format!("C[{y}][{y}]"),
        );
        close(x.ku[(at(y), yr)], w * lambda / p.a, "Ku[y][yr]");
        close(
            x.ku[(at(ps), yr)],
            2.0 * p.f33 * p.a * lambda / p.r0,
            "Ku[ps][yr]",
        );
        close(x.cu[(at(y), yr)], 2.0 * p.f11 / v, "Cu[y][yr]");
        close(x.cu[(at(ps), yr)], -2.0 * p.f12 / v, "Cu[ps][yr]");
        // The spin adds exactly ∓i_wy·V/r0 between roll and yaw, and nothing else does.
        close(
            c[(at(th), at(ps))],
            -p.i_wy * v / p.r0,
            &format!("C[{th}][{ps}]"),
        );
        close(
            c[(at(ps), at(th))],
            p.i_wy * v / p.r0,
            &format!("C[{ps}][{th}]"),
        );
    }
}

#[test]
fn creep_makes_k_and_c_non_symmetric() {
    let x = matrices(&Params::DEFAULTS);
    assert!((&x.k - x.k.transpose()).amax() > 1e3);
    assert!((&x.c - x.c.transpose()).amax() > 1e2);
    assert_eq!(&x.m, &x.m.transpose());
}

#[test]
fn inputs_sit_at_the_axles() {
    let p = params();
    let x = matrices(&p);
    let axles = [p.x12 + p.x46, p.x12 - p.x46, -p.x12 + p.x46, -p.x12 - p.x46];
    // Two rail inputs per axle, then one alignment input per axle.
    for (k, position) in x.input_positions.iter().enumerate() {
        let axle = if k < 8 { k / 2 } else { k - 8 };
        close(*position, axles[axle], &format!("input {k} position"));
    }
}

#[test]
fn gravity_changes_no_matrix() {
    // Linearise the model file with and without its `gravity` blocks (numerically, without
    // computer algebra); only the static load may differ.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/models/rajdhani37.lag");
    let source = std::fs::read_to_string(path).unwrap();
    let model = model_dsl::parse_model(path, &source).unwrap();
    let mut weightless = model.clone();
    weightless
        .energies
        .retain(|e| e.kind != model_dsl::EnergyKind::Gravity);
    assert!(weightless.energies.len() < model.energies.len());
    let values: Vec<f64> = model.params.iter().map(|p| p.value).collect();
    let with = model_dsl::numeric::linearise(&model, &values);
    let without = model_dsl::numeric::linearise(&weightless, &values);
    assert_eq!(
        (&with.m, &with.c, &with.k, &with.ku, &with.cu),
        (&without.m, &without.c, &without.k, &without.ku, &without.cu)
    );
    assert!(with.static_load.iter().any(|&f| f > 0.0));
    assert!(without.static_load.iter().all(|&f| f == 0.0));
}

#[test]
fn klingel_wavelength_of_the_wheels() {
    let p = Params::DEFAULTS;
    let wavelength = 2.0 * std::f64::consts::PI * (p.r0 * p.a / p.conicity).sqrt();
    assert!((wavelength - 10.2).abs() < 0.05, "{wavelength} m");
}

#[test]
fn stable_at_130_kmh_with_body_bounce_near_the_rough_estimate() {
    let p = Params::DEFAULTS;
    assert!((p.speed * 3.6 - 130.0).abs() < 1e-9);
    let found = modes(&matrices(&p)).unwrap();
    assert!(
        found.iter().all(|m| m.stability == Stability::Stable),
        "a mode at 130 km/h is not stable"
    );
    // 8 secondary and 16 primary springs in series carry the sprung mass.
    let k_series = 1.0 / (1.0 / (8.0 * p.k_bbf_z) + 1.0 / (16.0 * p.k_bfwa_z));
    let sprung = p.m_c + 2.0 * p.m_b;
    let rough = (k_series / sprung).sqrt() / (2.0 * std::f64::consts::PI);
    assert!(
        (rough - 1.2).abs() < 0.05,
        "rough bounce estimate {rough} Hz"
    );
    let z1 = index("z1");
    let bounce = found
        .iter()
        .find(|m| m.dominant.first().is_some_and(|d| d.coordinate == z1))
        .expect("a mode dominated by car body bounce");
    assert!(
        (bounce.natural_frequency - rough).abs() < 0.1 * rough,
        "body bounce at {} Hz, rough estimate {rough} Hz",
        bounce.natural_frequency
    );
}
