//! The generated matrices of the validation models compared entry by entry with matrices
//! derived by hand, at parameter values other than the defaults so that no coefficient can
//! hide behind a default value.

use railride::models::{one_dof, pendulum, quarter_car, wheelset};
use railride::runtime::modes::modes;
use railride::runtime::nalgebra::DMatrix;
use railride::runtime::{Definition, Matrices, Model};

/// The matrices of a model at the given values (SI, in the model's order).
fn at(definition: &'static Definition, values: Vec<f64>) -> Matrices {
    Model::with_values(definition, &values)
        .expect("test values inside the ranges")
        .matrices()
}

/// Asserts every entry of `actual` equals `expected` to a relative tolerance.
fn assert_matrix(name: &str, actual: &DMatrix<f64>, expected: &[&[f64]]) {
    assert_eq!(actual.nrows(), expected.len(), "{name}: rows");
    for (i, row) in expected.iter().enumerate() {
        assert_eq!(actual.ncols(), row.len(), "{name}: columns");
        for (j, &e) in row.iter().enumerate() {
            let a = actual[(i, j)];
            let tolerance = 1e-12 * e.abs().max(1.0);
            assert!(
                (a - e).abs() <= tolerance,
                "{name}[{i}][{j}] = {a}, expected {e}"
            );
        }
    }
}

#[test]
fn one_dof_on_a_moving_base() {
    let (m, k, c, g) = (3.0, 7.0, 0.4, 2.0);
    let p = one_dof::Params { m, k, c, g };
    let x = at(&one_dof::DEFINITION, p.values());
    assert_matrix("M", &x.m, &[&[m]]);
    assert_matrix("C", &x.c, &[&[c]]);
    assert_matrix("K", &x.k, &[&[k]]);
    assert_matrix("Ku", &x.ku, &[&[k]]);
    assert_matrix("Cu", &x.cu, &[&[c]]);
    assert_eq!(x.static_load.as_slice(), &[m * g]);
    assert_matrix("Co", &x.co, &[&[1.0]]);
    assert_eq!(x.input_positions, vec![0.0]);
}

#[test]
fn quarter_car_on_a_road() {
    let p = quarter_car::Params {
        m_s: 350.0,
        m_u: 45.0,
        k_s: 30e3,
        c_s: 1100.0,
        k_t: 150e3,
        c_t: 80.0,
        g: 9.7,
    };
    let x = at(&quarter_car::DEFINITION, p.values());
    assert_matrix("M", &x.m, &[&[p.m_s, 0.0], &[0.0, p.m_u]]);
    assert_matrix("C", &x.c, &[&[p.c_s, -p.c_s], &[-p.c_s, p.c_s + p.c_t]]);
    assert_matrix("K", &x.k, &[&[p.k_s, -p.k_s], &[-p.k_s, p.k_s + p.k_t]]);
    assert_matrix("Ku", &x.ku, &[&[0.0], &[p.k_t]]);
    assert_matrix("Cu", &x.cu, &[&[0.0], &[p.c_t]]);
    assert_eq!(x.static_load.as_slice(), &[p.m_s * p.g, p.m_u * p.g]);
    assert_matrix("Co", &x.co, &[&[1.0, 0.0]]);
}

#[test]
fn pendulum_stiffness_comes_from_linearising_the_cosine() {
    let p = pendulum::Params {
        m: 1.5,
        l: 0.8,
        c: 0.02,
        g: 9.7,
    };
    let x = at(&pendulum::DEFINITION, p.values());
    assert_matrix("M", &x.m, &[&[p.m * p.l * p.l]]);
    assert_matrix("C", &x.c, &[&[p.c]]);
    // V_g = −m·g·l·cos θ ≈ −m·g·l + m·g·l·θ²/2, so K = m·g·l and no static load.
    assert_matrix("K", &x.k, &[&[p.m * p.g * p.l]]);
    assert_eq!(x.static_load.as_slice(), &[0.0]);
    assert_matrix("Co", &x.co, &[&[p.l]]);
    assert_eq!((x.ku.ncols(), x.cu.ncols()), (0, 0));
}

fn wheelset_params() -> wheelset::Params {
    wheelset::Params {
        m_w: 1500.0,
        i_wx: 1200.0,
        i_wy: 110.0,
        i_wz: 1300.0,
        k_z: 0.3e6,
        c_z: 0.02e6,
        k_y: 10e6,
        c_y: 0.4e6,
        k_x: 9e6,
        t_w: 1.05,
        a: 0.75,
        r0: 0.46,
        conicity: 0.2,
        f11: 7e6,
        f12: 1.4e4,
        f22: 60.0,
        f33: 8e6,
        k_t: 30e6,
        c_t: 15e3,
        axle_load: 100e3,
        speed: 30.0,
        g: 9.8,
    }
}

#[test]
fn wheelset_with_creep_and_spin() {
    let p = wheelset_params();
    let x = at(&wheelset::DEFINITION, p.values());
    let v = p.speed;
    let gyro = p.i_wy * v / p.r0;
    let lambda = p.conicity;
    // Coordinates y, z, th, ps; inputs zr, yr.
    assert_matrix(
        "M",
        &x.m,
        &[
            &[p.m_w, 0.0, 0.0, 0.0],
            &[0.0, p.m_w, 0.0, 0.0],
            &[0.0, 0.0, p.i_wx, 0.0],
            &[0.0, 0.0, 0.0, p.i_wz],
        ],
    );
    assert_matrix(
        "C",
        &x.c,
        &[
            &[2.0 * p.c_y + 2.0 * p.f11 / v, 0.0, 0.0, 2.0 * p.f12 / v],
            &[0.0, 4.0 * p.c_z + 2.0 * p.c_t, 0.0, 0.0],
            &[
                0.0,
                0.0,
                4.0 * p.c_z * p.t_w.powi(2) + 2.0 * p.c_t * p.a.powi(2),
                -gyro,
            ],
            &[
                -2.0 * p.f12 / v,
                0.0,
                gyro,
                2.0 * p.f33 * p.a.powi(2) / v + 2.0 * p.f22 / v,
            ],
        ],
    );
    assert_matrix(
        "K",
        &x.k,
        &[
            &[
                2.0 * p.k_y + p.axle_load * lambda / p.a,
                0.0,
                0.0,
                -2.0 * p.f11,
            ],
            &[0.0, 4.0 * p.k_z + 2.0 * p.k_t, 0.0, 0.0],
            &[
                0.0,
                0.0,
                4.0 * p.k_z * p.t_w.powi(2) + 2.0 * p.k_t * p.a.powi(2),
                0.0,
            ],
            &[
                2.0 * p.f33 * p.a * lambda / p.r0,
                0.0,
                0.0,
                2.0 * p.k_x * p.t_w.powi(2) + 2.0 * p.f12 - p.axle_load * p.a * lambda,
            ],
        ],
    );
    assert_matrix(
        "Ku",
        &x.ku,
        &[
            &[0.0, p.axle_load * lambda / p.a],
            &[2.0 * p.k_t, 0.0],
            &[0.0, 0.0],
            &[0.0, 2.0 * p.f33 * p.a * lambda / p.r0],
        ],
    );
    assert_matrix(
        "Cu",
        &x.cu,
        &[
            &[0.0, 2.0 * p.f11 / v],
            &[2.0 * p.c_t, 0.0],
            &[0.0, 0.0],
            &[0.0, -2.0 * p.f12 / v],
        ],
    );
    assert_eq!(x.static_load.as_slice(), &[0.0, p.m_w * p.g, 0.0, 0.0]);
    // Creep makes K non-symmetric and the spin makes C's roll–yaw block skew.
    assert!((x.k[(0, 3)] - x.k[(3, 0)]).abs() > 1.0);
    assert_eq!(x.c[(2, 3)], -x.c[(3, 2)]);
}

/// Klingel: a free conical wheelset rolls along a sinusoid of wavelength 2π·√(r0·a/λ).
#[test]
fn free_wheelset_hunts_at_the_kinematic_frequency() {
    // A free axle: no lateral or yaw restraint from the frame (springs and lateral dampers off).
    let p = wheelset::Params {
        k_y: 0.0,
        k_x: 0.0,
        c_y: 0.0,
        speed: 5.0,
        ..wheelset::Params::DEFAULTS
    };
    let x = at(&wheelset::DEFINITION, p.values());
    let wavelength = 2.0 * std::f64::consts::PI * (p.r0 * p.a / p.conicity).sqrt();
    let kinematic = p.speed / wavelength;
    assert!(
        (wavelength - 10.2).abs() < 0.05,
        "Klingel wavelength {wavelength} m"
    );
    let modes = modes(&x).unwrap();
    let hunting = modes
        .iter()
        .filter(|m| m.damped_frequency > 0.0)
        .min_by(|a, b| {
            let da = (a.damped_frequency - kinematic).abs();
            let db = (b.damped_frequency - kinematic).abs();
            da.total_cmp(&db)
        })
        .unwrap();
    let error = (hunting.damped_frequency - kinematic).abs() / kinematic;
    assert!(
        error < 1e-3,
        "oscillatory eigenvalue at {} Hz, kinematic frequency {kinematic} Hz ({:.3} %)",
        hunting.damped_frequency,
        100.0 * error
    );
}
