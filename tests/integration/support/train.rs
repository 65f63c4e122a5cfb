//! A train of identical coaches assembled from one coach's matrices, for the tests and the
//! benchmarks of long trains (a 16-coach model file would slow every build): the coaches'
//! matrices on the block diagonal, each coach's inputs moved back by its place in the rake, and
//! couplers at car-body height between the rear end of one coach and the front end of the
//! next, as models/train3.lag writes them.

#![allow(dead_code)]

use railride::runtime::nalgebra::{DMatrix, DVector};
use railride::runtime::{Declarations, InputInfo, Matrices, ModelInfo, OutputInfo};

/// The coupler: vertical and lateral stiffness (N/m) and damping (N·s/m), and the half length
/// of a coach over its couplers (m), which is also half the distance between coach centres.
#[derive(Clone, Copy, Debug)]
pub struct Coupler {
    pub k_z: f64,
    pub k_y: f64,
    pub c_z: f64,
    pub c_y: f64,
    pub l_end: f64,
}

/// The values of models/train3.lag.
pub const COUPLER: Coupler = Coupler {
    k_z: 10e6,
    k_y: 10e6,
    c_z: 50e3,
    c_y: 50e3,
    l_end: 11.15,
};

/// The car body's coordinates in a coach: (lateral y, vertical z, pitch ph, yaw ps) indices.
#[derive(Clone, Copy, Debug)]
pub struct CarBody {
    pub y: usize,
    pub z: usize,
    pub ph: usize,
    pub ps: usize,
}

/// The matrices of `coaches` copies of `coach` coupled by `coupler`, and the model information
/// (inputs and outputs repeated per coach; coordinates left out).
pub fn train(
    info: &ModelInfo,
    coach: &Matrices,
    body: CarBody,
    coaches: usize,
    coupler: Coupler,
) -> (ModelInfo, Matrices) {
    let (n, r, o) = (coach.m.nrows(), coach.ku.ncols(), coach.co.nrows());
    let mut t = Matrices::zeros(n * coaches, r * coaches, o * coaches);
    for c in 0..coaches {
        let (q, u, y) = (c * n, c * r, c * o);
        t.m.view_mut((q, q), (n, n)).copy_from(&coach.m);
        t.c.view_mut((q, q), (n, n)).copy_from(&coach.c);
        t.k.view_mut((q, q), (n, n)).copy_from(&coach.k);
        t.ku.view_mut((q, u), (n, r)).copy_from(&coach.ku);
        t.cu.view_mut((q, u), (n, r)).copy_from(&coach.cu);
        t.co.view_mut((y, q), (o, n)).copy_from(&coach.co);
        t.static_load.rows_mut(q, n).copy_from(&coach.static_load);
        for k in 0..r {
            t.input_positions[u + k] = coach.input_positions[k] - c as f64 * 2.0 * coupler.l_end;
        }
    }
    let l = coupler.l_end;
    for c in 0..coaches.saturating_sub(1) {
        let (front, rear) = (c * n, (c + 1) * n);
        // Vertical: d = z + l·ph of this coach's rear end − (z − l·ph) of the next one's front.
        let vertical = [
            (front + body.z, 1.0),
            (front + body.ph, l),
            (rear + body.z, -1.0),
            (rear + body.ph, l),
        ];
        // Lateral: d = y − l·ps of the rear end − (y + l·ps) of the next front end.
        let lateral = [
            (front + body.y, 1.0),
            (front + body.ps, -l),
            (rear + body.y, -1.0),
            (rear + body.ps, -l),
        ];
        for (gradient, k, damping) in [
            (vertical, coupler.k_z, coupler.c_z),
            (lateral, coupler.k_y, coupler.c_y),
        ] {
            for &(i, gi) in &gradient {
                for &(j, gj) in &gradient {
                    t.k[(i, j)] += k * gi * gj;
                    t.c[(i, j)] += damping * gi * gj;
                }
            }
        }
    }
    let inputs: Vec<InputInfo> = (0..coaches)
        .flat_map(|_| info.inputs.iter().cloned())
        .collect();
    let outputs: Vec<OutputInfo> = (0..coaches)
        .flat_map(|_| info.outputs.iter().cloned())
        .collect();
    let train_info = ModelInfo {
        name: info.name,
        description: info.description,
        declarations: Declarations::NONE,
        coordinates: &[],
        inputs: Box::leak(inputs.into_boxed_slice()),
        outputs: Box::leak(outputs.into_boxed_slice()),
        parameters: &[],
    };
    (train_info, t)
}

/// A square table: a body (bounce z, roll θx, pitch θy, equal roll and pitch inertia) on four
/// identical legs, each a mass on a spring and damper to the track, at (±a, 0) and (0, ±a).
/// It is symmetric under quarter turns, so its roll and pitch modes, and two of its leg modes,
/// have exactly repeated eigenvalues in one coupled system.
pub fn square_table() -> Matrices {
    let (m_body, i_body, m_leg, k2, c2, k1, c1, a) =
        (2000.0, 3000.0, 300.0, 4e5, 4e3, 1e6, 2e3, 2.5);
    let mut t = Matrices::zeros(7, 4, 1);
    t.m = DMatrix::from_diagonal(&DVector::from_vec(vec![
        m_body, i_body, i_body, m_leg, m_leg, m_leg, m_leg,
    ]));
    // Leg l at (x, y) joins the body's point z + y·θx − x·θy.
    for (leg, (x, y)) in [(a, 0.0), (0.0, a), (-a, 0.0), (0.0, -a)]
        .into_iter()
        .enumerate()
    {
        let q = 3 + leg;
        let g = [(0, 1.0), (1, y), (2, -x), (q, -1.0)];
        for &(i, gi) in &g {
            for &(j, gj) in &g {
                t.k[(i, j)] += k2 * gi * gj;
                t.c[(i, j)] += c2 * gi * gj;
            }
        }
        t.k[(q, q)] += k1;
        t.c[(q, q)] += c1;
        t.ku[(q, leg)] = k1;
        t.cu[(q, leg)] = c1;
    }
    t.co[(0, 0)] = 1.0;
    t.input_positions = vec![a, 0.0, -a, 0.0];
    t
}
