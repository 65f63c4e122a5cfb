//! Trains and other exactly symmetric vehicles, whose eigenvalues repeat: the eigenvectors must
//! be right (‖AΦ − ΦΛ‖/‖A‖ ≤ 1e-10, and independent) and the modal sweep, and the Hessenberg
//! solve, must equal the direct one to 1e-8, for a square table on four identical legs, rajdhani37 (two identical bogies)
//! and a rake of four coaches; and models/train3.lag must be what it says: one coach of it
//! rajdhani37 exactly, and three coaches the coach's matrices coupled by the hand-derived
//! couplers of tests/support/train.rs.

use num_complex::Complex64;
use railride::models::{rajdhani37, rajdhani37_flex, train3};
use railride::runtime::modes::{modes, state_matrix};
use railride::runtime::nalgebra::DMatrix;
use railride::runtime::response::{FrequencyResponse, IfUnstable, Method};
use railride::runtime::spectra::Track;
use railride::runtime::subsystem::subsystems;
use railride::runtime::{
    Declarations, InputInfo, LinearSystem, Matrices, Model, ModelInfo, TrackInput, linalg,
};

use crate::support::train::{CarBody, Coupler, square_table, train};

/// ‖AΦ − ΦΛ‖_F/‖A‖_F of the unit-norm eigenvectors, and the 2-norm condition of Φ.
fn residual_and_condition(a: &DMatrix<f64>) -> (f64, f64) {
    let e = linalg::eigen(a).unwrap();
    let complex = a.map(|x| Complex64::new(x, 0.0));
    let lambda = DMatrix::from_diagonal(&e.values.clone().into());
    let residual = (&complex * &e.vectors - &e.vectors * lambda).norm() / a.norm();
    let sv = e.vectors.clone().singular_values();
    let condition = sv.max() / sv.min();
    (residual, condition)
}

/// Checks the eigen-decomposition of every subsystem, that some eigenvalue repeats, and that
/// the modal and direct sweeps agree to 1e-8 of each response's largest value.
fn check_symmetric(what: &str, info: &ModelInfo, matrices: &Matrices, speed: f64) {
    for s in subsystems(matrices) {
        let (residual, condition) = residual_and_condition(&state_matrix(&s.matrices).unwrap());
        println!(
            "{what}, subsystem of {} coordinates: residual {residual:.1e}, eigenvector condition {condition:.1e}",
            s.coordinates.len()
        );
        assert!(residual <= 1e-10, "{what}: residual {residual:e}");
        assert!(
            condition <= 1e6,
            "{what}: eigenvector condition {condition:e}"
        );
    }
    let found = modes(matrices).unwrap();
    assert!(
        found.iter().any(|m| m.multiplicity > 1),
        "{what}: no repeated eigenvalue, so the test shows nothing"
    );
    let frequencies: Vec<f64> = (1..=400).map(|i| 0.25 * i as f64).collect();
    let system = LinearSystem::new(info, matrices.clone(), speed, &Track::default()).unwrap();
    let solve = |method| {
        FrequencyResponse::new(&system, method, IfUnstable::Fail)
            .unwrap()
            .sweep(&frequencies)
            .unwrap()
    };
    let direct = solve(Method::Direct);
    let b = direct.responses();
    // The modal superposition, and the Hessenberg solve that replaces it where it is refused.
    for method in [Method::Auto, Method::Hessenberg] {
        let other = solve(method);
        assert_eq!(
            other.is_modal(),
            method == Method::Auto,
            "{what}: {method:?}"
        );
        let a = other.responses();
        let mut worst: f64 = 0.0;
        for d in 0..b.components().len() {
            for o in 0..matrices.co.nrows() {
                let scale = (0..frequencies.len())
                    .map(|i| b.value(d, o, i).norm())
                    .fold(0.0, f64::max);
                for (i, f) in frequencies.iter().enumerate() {
                    let (x, y) = (a.value(d, o, i), b.value(d, o, i));
                    worst = worst.max((x - y).norm() / scale.max(f64::MIN_POSITIVE));
                    assert!(
                        (x - y).norm() <= 1e-8 * scale,
                        "{what}, {d} output {o} at {f} Hz: {method:?} {x}, direct {y}"
                    );
                }
            }
        }
        println!(
            "{what}: {method:?} against the direct solve, largest difference {worst:.1e} of the peak"
        );
    }
}

static LEGS: [InputInfo; 4] = [
    InputInfo {
        name: "u1",
        description: "under leg 1",
        kind: TrackInput::Vertical,
    },
    InputInfo {
        name: "u2",
        description: "under leg 2",
        kind: TrackInput::Vertical,
    },
    InputInfo {
        name: "u3",
        description: "under leg 3",
        kind: TrackInput::Vertical,
    },
    InputInfo {
        name: "u4",
        description: "under leg 4",
        kind: TrackInput::Vertical,
    },
];

#[test]
fn a_square_table_on_four_identical_legs() {
    let info = ModelInfo {
        name: "square_table",
        description: "a body on four identical legs",
        declarations: Declarations::NONE,
        coordinates: &[],
        inputs: &LEGS,
        outputs: &[],
        parameters: &[],
    };
    let table = square_table();
    check_symmetric("square table", &info, &table, 10.0);
    // Roll and pitch share their eigenvalues exactly; their shapes come out as one each.
    let found = modes(&table).unwrap();
    let pair: Vec<_> = found.iter().filter(|m| m.multiplicity == 2).collect();
    assert!(!pair.is_empty());
    for m in pair {
        let (roll, pitch) = (m.shape[1].norm(), m.shape[2].norm());
        assert!(roll.min(pitch) <= 1e-9 * roll.max(pitch), "{m:?}");
    }
}

#[test]
fn rajdhani37_with_its_two_identical_bogies() {
    let coach = Model::new(&rajdhani37::DEFINITION);
    check_symmetric("rajdhani37", coach.info(), &coach.matrices(), coach.speed());
}

/// The car body's coordinates in rajdhani37.
fn car_body(info: &ModelInfo) -> CarBody {
    let index = |name: &str| {
        info.coordinates
            .iter()
            .position(|c| c.name == name)
            .unwrap()
    };
    CarBody {
        y: index("y1"),
        z: index("z1"),
        ph: index("ph1"),
        ps: index("ps1"),
    }
}

#[test]
fn a_rake_of_four_coaches() {
    let coach = Model::new(&rajdhani37::DEFINITION);
    let (info, matrices) = train(
        coach.info(),
        &coach.matrices(),
        car_body(coach.info()),
        4,
        crate::support::train::COUPLER,
    );
    check_symmetric("four coaches", &info, &matrices, coach.speed());
}

#[test]
fn a_rake_of_flexible_coaches() {
    // rajdhani37_flex coupled as the rigid coaches are (the couplers on the car bodies' rigid
    // motion): three identical coaches, their bending modes repeated, modal and direct sweeps
    // equal.
    let coach = Model::new(&rajdhani37_flex::DEFINITION);
    let (info, matrices) = train(
        coach.info(),
        &coach.matrices(),
        car_body(coach.info()),
        3,
        crate::support::train::COUPLER,
    );
    check_symmetric("three flexible coaches", &info, &matrices, coach.speed());
}

/// Compares two matrices entry by entry, to 1e-12 of the larger's largest entry.
fn same(what: &str, a: &DMatrix<f64>, b: &DMatrix<f64>) {
    assert_eq!(a.shape(), b.shape(), "{what}: shapes");
    let scale = a.amax().max(b.amax()).max(f64::MIN_POSITIVE);
    for i in 0..a.nrows() {
        for j in 0..a.ncols() {
            assert!(
                (a[(i, j)] - b[(i, j)]).abs() <= 1e-12 * scale,
                "{what}[{i}][{j}]: {} vs {}",
                a[(i, j)],
                b[(i, j)]
            );
        }
    }
}

fn rows(rows: &[Vec<f64>]) -> DMatrix<f64> {
    let columns = rows.first().map_or(0, Vec::len);
    DMatrix::from_fn(rows.len(), columns, |i, j| rows[i][j])
}

#[test]
fn one_coach_of_train3_is_rajdhani37() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/models/train3.lag");
    let source = std::fs::read_to_string(path).unwrap();
    assert!(source.contains("const coaches = 3\n"));
    let one = source.replace("const coaches = 3\n", "const coaches = 1\n");
    let parsed = model_dsl::parse_model(path, &one).unwrap();
    let coach = Model::new(&rajdhani37::DEFINITION);
    let info = coach.info();
    // The same coordinates, inputs and outputs, each named with the suffix `_1`.
    let names = |list: Vec<&str>| list.iter().map(|n| format!("{n}_1")).collect::<Vec<_>>();
    assert_eq!(
        parsed
            .coords
            .iter()
            .map(|c| c.name.clone())
            .collect::<Vec<_>>(),
        names(info.coordinates.iter().map(|c| c.name).collect())
    );
    assert_eq!(
        parsed
            .inputs
            .iter()
            .map(|c| c.name.clone())
            .collect::<Vec<_>>(),
        names(info.inputs.iter().map(|c| c.name).collect())
    );
    assert_eq!(
        parsed
            .outputs
            .iter()
            .map(|c| c.name.clone())
            .collect::<Vec<_>>(),
        names(info.outputs.iter().map(|c| c.name).collect())
    );
    // rajdhani37's parameters take train3's values, which must be its defaults.
    for p in info.parameters.iter() {
        let q = parsed.params.iter().find(|q| q.name == p.name).unwrap();
        assert_eq!(q.value, p.default, "{}", p.name);
    }
    let values: Vec<f64> = parsed.params.iter().map(|p| p.value).collect();
    let n = model_dsl::numeric::linearise(&parsed, &values);
    let g = coach.matrices();
    same("M", &rows(&n.m), &g.m);
    same("C", &rows(&n.c), &g.c);
    same("K", &rows(&n.k), &g.k);
    same("Ku", &rows(&n.ku), &g.ku);
    same("Cu", &rows(&n.cu), &g.cu);
    same("Co", &rows(&n.co), &g.co);
    assert_eq!(n.static_load, g.static_load.as_slice());
    assert_eq!(n.input_positions, g.input_positions);
}

#[test]
fn train3_is_three_coaches_and_the_hand_derived_couplers() {
    let rake = Model::new(&train3::DEFINITION);
    let coach = Model::new(&rajdhani37::DEFINITION);
    let (info, rake_info) = (coach.info(), rake.info());
    // Coach c's coordinates are the coach's, suffixed `_c`, in the coach's order.
    let n = info.coordinates.len();
    for (k, c) in rake_info.coordinates.iter().enumerate() {
        let expected = format!("{}_{}", info.coordinates[k % n].name, k / n + 1);
        assert_eq!(c.name, expected);
    }
    let value = |name: &str| {
        let k = rake_info
            .parameters
            .iter()
            .position(|p| p.name == name)
            .unwrap();
        rake.values()[k]
    };
    let coupler = Coupler {
        k_z: value("k_cpl_z"),
        k_y: value("k_cpl_y"),
        c_z: value("c_cpl_z"),
        c_y: value("c_cpl_y"),
        l_end: value("l_end"),
    };
    let (_, expected) = train(info, &coach.matrices(), car_body(info), 3, coupler);
    let actual = rake.matrices();
    same("M", &actual.m, &expected.m);
    same("C", &actual.c, &expected.c);
    same("K", &actual.k, &expected.k);
    same("Ku", &actual.ku, &expected.ku);
    same("Cu", &actual.cu, &expected.cu);
    same("Co", &actual.co, &expected.co);
    assert_eq!(actual.static_load, expected.static_load);
    for (a, e) in actual.input_positions.iter().zip(&expected.input_positions) {
        assert!((a - e).abs() <= 1e-12 * e.abs().max(1.0), "{a} vs {e}");
    }
}

#[test]
fn repeated_modes_of_train3_have_their_own_names() {
    let rake = Model::new(&train3::DEFINITION);
    let info = rake.info();
    let found = modes(&rake.matrices()).unwrap();
    let repeated: Vec<_> = found.iter().filter(|m| m.multiplicity > 1).collect();
    assert!(repeated.len() >= 6, "{} repeated modes", repeated.len());
    for m in &repeated {
        let twins: Vec<String> = found
            .iter()
            .filter(|o| (o.eigenvalue - m.eigenvalue).norm() <= 1e-8 * m.eigenvalue.norm())
            .map(|o| o.name(info))
            .collect();
        // The modes of one eigenvalue, and any nearly equal to it (the same motion of
        // another coach): each has a name of its own.
        assert!(twins.len() >= m.multiplicity, "{twins:?}");
        let mut distinct = twins.clone();
        distinct.sort();
        distinct.dedup();
        assert_eq!(distinct.len(), twins.len(), "names repeat: {twins:?}");
    }
    // Modes that the table's eigenvalues do not tell apart have names of their own: the wheel
    // axles' yaw, alike in every coach, among them (modes 109 and 110 read alike before).
    let names = railride::runtime::modes::names(&found, info);
    let mut alike = 0;
    for (i, a) in found.iter().enumerate() {
        for (j, b) in found.iter().enumerate().skip(i + 1) {
            if (a.eigenvalue - b.eigenvalue).norm() <= 1e-4 * a.eigenvalue.norm() {
                alike += 1;
                assert_ne!(
                    names[i],
                    names[j],
                    "modes {} and {} read alike",
                    i + 1,
                    j + 1
                );
            }
        }
    }
    assert!(alike >= 30, "{alike} pairs of modes at one eigenvalue");
    // The car bodies of coaches 1 and 3 bounce in phase and in anti-phase at two frequencies.
    for relation in ["in phase", "in anti-phase"] {
        let name =
            format!("car body of coach 1 bounce with car body of coach 3 bounce, {relation}");
        assert!(names.contains(&name), "no `{name}` among {names:#?}");
    }
}

/// The charts along train3 join the stations of each coach, with a marker at each, and leave
/// the gap between two coaches open: per direction one line for each of the three car bodies.
#[test]
fn the_charts_along_the_train_leave_the_gaps_between_coaches_open() {
    let dir = crate::support::cli::scratch_dir("train_along");
    crate::support::cli::stdout(&["ride", "--model", "train3", "--out", dir.to_str().unwrap()]);
    let svg = std::fs::read_to_string(dir.join("along_car_wz.svg")).unwrap();
    let document = roxmltree::Document::parse(&svg).unwrap();
    let lines: Vec<_> = document
        .descendants()
        .filter(|n| n.has_tag_name("polyline"))
        .filter_map(|n| n.attribute("points"))
        .map(|p| p.split_whitespace().count())
        .collect();
    // Three stations per coach and two directions: six lines of three points, none longer (the
    // grid's and the legend's lines have two).
    let data: Vec<usize> = lines.into_iter().filter(|&n| n > 2).collect();
    assert_eq!(data, [3; 6]);
    let markers = document
        .descendants()
        .filter(|n| n.has_tag_name("circle"))
        .count();
    assert_eq!(markers, 2 * 9 + 2);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// At one point of an optimisation of train3 (six suspension parameters, the critical speed a
/// limit) faer's blocked Schur iteration looped for ever in its aggressive early deflation at
/// 70 km/h; the decomposition now ends, in milliseconds. Run on a thread of its own, so that a
/// return of the loop fails this test instead of hanging the suite.
#[test]
fn the_eigen_decomposition_of_a_state_matrix_that_once_looped_ends() {
    let (done, wait) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let mut rake = Model::new(&train3::DEFINITION);
        for (name, value) in [
            ("k_bbf_y", 223537.32297813546),
            ("c_bbf_y", 800000.0000000001),
            ("k_bfwa_y", 9200000.0),
            ("c_bfwa_y", 507270.31500670395),
            ("k_bbf_z", 429766.31368202955),
            ("c_bbf_z", 58506.92484808243),
            ("speed", 70.0 / 3.6),
        ] {
            rake.set(name, value).unwrap();
        }
        done.send(modes(&rake.matrices()).map(|m| m.len())).ok();
    });
    let found = wait
        .recv_timeout(std::time::Duration::from_secs(60))
        .expect("the eigen-decomposition ends within a minute");
    // One mode per real eigenvalue and per conjugate pair of the 222: at least 111.
    let found = found.unwrap();
    assert!((111..=222).contains(&found), "{found} modes");
}
