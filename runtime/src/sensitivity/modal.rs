//! The exact derivative of the responses in the modal bases of the subsystems, which the
//! frequency response has already built: D(ω)⁻¹·r = Φ_q·(iω − Λ)⁻¹·Φ⁻¹·[0; M⁻¹·r] (the first-order
//! system (iω − A)·x = [0; M⁻¹·r] with x = [q; iω·q]), so a right-hand side r with a few
//! non-zero rows, as the derivative of a few matrix entries gives, costs O(modes · rows) per
//! frequency instead of a dense LU of D at each; and the coordinates q that the derivatives read
//! are formed at those coordinates alone. Used where every subsystem the derivatives reach has a
//! modal basis; elsewhere the direct solve of the parent module remains.

use nalgebra::DMatrix;
use num_complex::Complex64;

use crate::first_order::{SingularMass, mass_inverse};
use crate::linalg::ComplexLu;
use crate::modal_basis::ModalBasis;
use crate::subsystem::Subsystem;
use crate::system::LinearSystem;

/// One subsystem in its modal basis, as the derivatives use it.
pub(super) struct ModalPart {
    /// The model's coordinates in the subsystem.
    pub coordinates: Vec<usize>,
    /// Whether each of the model's inputs drives the subsystem.
    drives: Vec<bool>,
    /// The eigenvalues λ_j, 1/s.
    values: Vec<Complex64>,
    /// Φ⁻¹B₀ and Φ⁻¹B₁, modes × the model's inputs (column-major: an input's column is one
    /// run of memory).
    b0: DMatrix<Complex64>,
    b1: DMatrix<Complex64>,
    /// The rows of Co·Φ_q of the studied outputs, each over the modes.
    outputs: Vec<Vec<Complex64>>,
    /// The rows of Φ_q at the coordinates the derivatives read (model index, row over the
    /// modes).
    read: Vec<(usize, Vec<Complex64>)>,
    /// Φ⁻¹·[0; M⁻¹]: modes × the subsystem's coordinates, the modal input of a unit force on
    /// each.
    force: DMatrix<Complex64>,
}

impl ModalPart {
    /// The part of `subsystem` (subsystem `index` of `system`) in its modal `basis`, for the
    /// studied `outputs` and the model's coordinates `read` that the derivatives read; `None`
    /// where the factors of Φ are refused.
    pub(super) fn new(
        system: &LinearSystem,
        index: usize,
        subsystem: &Subsystem,
        basis: &ModalBasis,
        outputs: &[usize],
        read: &[usize],
    ) -> Result<Option<ModalPart>, SingularMass> {
        let Ok(eigen) = system.decomposition(index) else {
            return Ok(None);
        };
        let phi = &eigen.vectors;
        let n = subsystem.coordinates.len();
        let mut lu = ComplexLu::new(2 * n, n);
        if !lu.factor(|i, j| phi[(i, j)]) {
            return Ok(None);
        }
        let minv = mass_inverse(&subsystem.matrices)?;
        let mut force = DMatrix::<Complex64>::zeros(2 * n, n);
        for i in 0..n {
            for k in 0..n {
                force[(n + i, k)] = Complex64::new(minv[(i, k)], 0.0);
            }
        }
        lu.solve_in_place(force.as_mut_slice(), n);
        let modes = basis.values.len();
        let row = |m: &DMatrix<Complex64>, i: usize| (0..modes).map(|j| m[(i, j)]).collect();
        Ok(Some(ModalPart {
            values: basis.values.clone(),
            b0: basis.b0.clone(),
            b1: basis.b1.clone(),
            outputs: outputs.iter().map(|&o| row(&basis.co_q, o)).collect(),
            read: subsystem
                .coordinates
                .iter()
                .enumerate()
                .filter(|(_, i)| read.contains(i))
                .map(|(local, &i)| (i, row(phi, local)))
                .collect(),
            force,
            drives: (0..basis.b0.ncols())
                .map(|k| subsystem.inputs.contains(&k))
                .collect(),
            coordinates: subsystem.coordinates.clone(),
        }))
    }
}

/// Scratch of one frequency: the poles 1/(iω − λ) and the modal responses of each part.
pub(super) struct Scratch {
    poles: Vec<Vec<Complex64>>,
    /// η of each part and excitation, `[part][excitation·modes + j]`.
    eta: Vec<Vec<Complex64>>,
    /// The modal input of one right-hand side, per part.
    input: Vec<Vec<Complex64>>,
}

impl Scratch {
    pub(super) fn new(parts: &[ModalPart], excitations: usize) -> Scratch {
        let zeros = |k: usize| -> Vec<Vec<Complex64>> {
            parts
                .iter()
                .map(|p| vec![Complex64::default(); p.values.len() * k])
                .collect()
        };
        Scratch {
            poles: zeros(1),
            eta: zeros(excitations),
            input: zeros(1),
        }
    }
}

/// At ω: the modal responses η of every part to every excitation (each a list of (input,
/// weight·e^{−iωτ})), the studied outputs' responses y (`[excitation·outputs + slot]`, added
/// into), and the coordinates q the derivatives read, n × excitations column-major (zero
/// elsewhere).
pub(super) fn responses(
    parts: &[ModalPart],
    scratch: &mut Scratch,
    omega: f64,
    excitations: &[Vec<(usize, Complex64)>],
    y: &mut [Complex64],
    q: &mut [Complex64],
) {
    let iw = Complex64::new(0.0, omega);
    let n = q.len() / excitations.len().max(1);
    let slots = y.len() / excitations.len().max(1);
    for ((part, poles), eta) in parts.iter().zip(&mut scratch.poles).zip(&mut scratch.eta) {
        let modes = part.values.len();
        for (pole, lambda) in poles.iter_mut().zip(&part.values) {
            *pole = (iw - lambda).inv();
        }
        for (e, inputs) in excitations.iter().enumerate() {
            let eta = &mut eta[e * modes..(e + 1) * modes];
            eta.fill(Complex64::default());
            for &(k, p) in inputs.iter().filter(|(k, _)| part.drives[*k]) {
                let (b0, b1) = (part.b0.column(k), part.b1.column(k));
                for ((value, b0), b1) in eta.iter_mut().zip(b0.iter()).zip(b1.iter()) {
                    *value += (b0 + iw * b1) * p;
                }
            }
            for (value, pole) in eta.iter_mut().zip(poles.iter()) {
                *value *= pole;
            }
            for (slot, row) in part.outputs.iter().enumerate() {
                y[e * slots + slot] += dot(row, eta);
            }
            for (i, row) in &part.read {
                q[e * n + i] = dot(row, eta);
            }
        }
    }
}

/// Co_o·D⁻¹·r of each studied output, added into `dy`, for the right-hand side `r` (over the
/// model's coordinates), whose non-zero rows all lie in the parts.
pub(super) fn output_solve(
    parts: &[ModalPart],
    scratch: &mut Scratch,
    r: &[Complex64],
    dy: &mut [Complex64],
) {
    for ((part, poles), input) in parts.iter().zip(&scratch.poles).zip(&mut scratch.input) {
        let mut any = false;
        input.fill(Complex64::default());
        for (local, &i) in part.coordinates.iter().enumerate() {
            let value = r[i];
            if value == Complex64::default() {
                continue;
            }
            any = true;
            for (g, force) in input.iter_mut().zip(part.force.column(local).iter()) {
                *g += force * value;
            }
        }
        if !any {
            continue;
        }
        for (g, pole) in input.iter_mut().zip(poles.iter()) {
            *g *= pole;
        }
        for (slot, row) in part.outputs.iter().enumerate() {
            dy[slot] += dot(row, input);
        }
    }
}

/// Σ_j a_j·b_j.
fn dot(a: &[Complex64], b: &[Complex64]) -> Complex64 {
    a.iter().zip(b).map(|(a, b)| a * b).sum()
}
