//! The Hessenberg form A = Q·H·Qᵀ of a real square matrix (H zero below its first subdiagonal,
//! Q orthogonal) and the O(n²) LU factors of its shifts H − σI: the solve of a sweep where a
//! modal basis is refused, and the inverse iteration that repairs eigenvectors.

use nalgebra::DMatrix;
use num_complex::Complex64;

use super::kernels;

/// The Hessenberg form A = Q·H·Qᵀ of a real square matrix (H zero below its first
/// subdiagonal, Q orthogonal), by faer.
pub(crate) struct Hessenberg {
    pub(crate) h: DMatrix<f64>,
    pub(crate) q: DMatrix<f64>,
}

impl Hessenberg {
    pub(crate) fn of(a: &DMatrix<f64>) -> Hessenberg {
        let n = a.nrows();
        if n <= 2 {
            return Hessenberg {
                h: a.clone(),
                q: DMatrix::identity(n, n),
            };
        }
        let (h, q) = kernels::hessenberg(a);
        Hessenberg { h, q }
    }

    /// The LU factors of H − σI (see [`HessenbergLu::factor`]), tiny pivots replaced as inverse
    /// iteration wants.
    pub(crate) fn shifted_lu(&self, sigma: Complex64) -> HessenbergLu {
        let mut lu = HessenbergLu::new(&self.h);
        lu.factor(sigma);
        lu
    }
}

/// LU factors of a shifted Hessenberg matrix H − σI, for O(n²) factorisations and solves:
/// Gaussian elimination with row interchanges between neighbours, since H has one subdiagonal.
/// H and the factors are stored by rows, so that the elimination and the back substitution run
/// along memory, and H is kept, so that a sweep factors H − iωI at every frequency without
/// allocating.
pub(crate) struct HessenbergLu {
    n: usize,
    /// H by rows (entry (i, j) at i·n + j).
    h: Vec<f64>,
    /// ε·‖H‖_F: a smaller pivot is replaced by this.
    tiny: f64,
    /// n·ε·‖H‖_F: a pivot at most this makes H − σI singular to rounding.
    singular: f64,
    /// U by rows (zero below the diagonal).
    u: Vec<Complex64>,
    swaps: Vec<bool>,
    multipliers: Vec<Complex64>,
}

impl HessenbergLu {
    /// Work space for the shifts of the upper Hessenberg matrix `h` (its entries below the
    /// subdiagonal are taken as zero).
    pub(crate) fn new(h: &DMatrix<f64>) -> HessenbergLu {
        let n = h.nrows();
        let norm = h.norm().max(f64::MIN_POSITIVE);
        HessenbergLu {
            n,
            h: (0..n * n)
                .map(|k| {
                    let (i, j) = (k / n, k % n);
                    if j + 1 < i { 0.0 } else { h[(i, j)] }
                })
                .collect(),
            tiny: f64::EPSILON * norm,
            singular: n as f64 * f64::EPSILON * norm,
            u: vec![Complex64::default(); n * n],
            swaps: vec![false; n],
            multipliers: vec![Complex64::default(); n],
        }
    }

    /// Factors H − σI. Returns false when a pivot is at most n·ε·‖H‖_F (or not a number): σ is
    /// an eigenvalue of H to rounding, and a solve would be noise. A pivot below ε·‖H‖_F is
    /// replaced by that value, since inverse iteration needs a solve however singular.
    pub(crate) fn factor(&mut self, sigma: Complex64) -> bool {
        let n = self.n;
        let u = &mut self.u;
        for (v, &h) in u.iter_mut().zip(&self.h) {
            *v = Complex64::new(h, 0.0);
        }
        for i in 0..n {
            u[i * n + i] -= sigma;
        }
        let mut regular = true;
        for k in 0..n {
            if k + 1 < n {
                let (above, below) = u[k * n..(k + 2) * n].split_at_mut(n);
                self.swaps[k] = below[k].norm() > above[k].norm();
                if self.swaps[k] {
                    above[k..].swap_with_slice(&mut below[k..]);
                }
            }
            let pivot = u[k * n + k].norm();
            // A NaN pivot counts as singular and is replaced too.
            if pivot.is_nan() || pivot <= self.singular {
                regular = false;
            }
            if pivot.is_nan() || pivot < self.tiny {
                u[k * n + k] = Complex64::new(self.tiny, 0.0);
            }
            if k + 1 < n {
                let (above, below) = u[k * n..(k + 2) * n].split_at_mut(n);
                let l = below[k] / above[k];
                self.multipliers[k] = l;
                below[k] = Complex64::default();
                for (b, a) in below[k + 1..].iter_mut().zip(&above[k + 1..]) {
                    *b -= l * a;
                }
            }
        }
        regular
    }

    /// Solves (H − σI)·x = b in place.
    pub(crate) fn solve(&self, b: &mut [Complex64]) {
        let n = self.n;
        for k in 0..n.saturating_sub(1) {
            if self.swaps[k] {
                b.swap(k, k + 1);
            }
            let v = b[k];
            b[k + 1] -= self.multipliers[k] * v;
        }
        for k in (0..n).rev() {
            let row = &self.u[k * n..(k + 1) * n];
            let known: Complex64 = row[k + 1..]
                .iter()
                .zip(&b[k + 1..])
                .map(|(u, x)| u * x)
                .sum();
            b[k] = (b[k] - known) / row[k];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An n × n non-symmetric matrix with entries spread in [−1, 1].
    fn scattered(n: usize) -> DMatrix<f64> {
        DMatrix::from_fn(n, n, |i, j| {
            ((i * 7 + j * 3) as f64 * 0.618_033_988_749_895).fract() * 2.0 - 1.0
        })
    }

    #[test]
    fn hessenberg_form_is_similar_and_its_shifted_lu_solves() {
        let a = scattered(6);
        let form = Hessenberg::of(&a);
        let back = &form.q * &form.h * form.q.transpose();
        assert!((back - &a).norm() < 1e-13 * a.norm());
        assert!((form.q.transpose() * &form.q - DMatrix::identity(6, 6)).norm() < 1e-14);
        assert!((0..6).all(|j| (j + 2..6).all(|i| form.h[(i, j)] == 0.0)));
        // (H − σI)·x = b against the product, for a complex shift.
        let sigma = Complex64::new(0.3, 2.0);
        let x: Vec<Complex64> = (0..6)
            .map(|i| Complex64::new(i as f64 - 2.0, 1.0 / (i as f64 + 1.0)))
            .collect();
        let mut b: Vec<Complex64> = (0..6)
            .map(|i| (0..6).map(|j| x[j] * form.h[(i, j)]).sum::<Complex64>() - sigma * x[i])
            .collect();
        let mut lu = HessenbergLu::new(&form.h);
        assert!(lu.factor(sigma));
        lu.solve(&mut b);
        for i in 0..6 {
            assert!((b[i] - x[i]).norm() < 1e-13, "{i}: {} vs {}", b[i], x[i]);
        }
        // An exactly singular shift is reported (and its pivot replaced).
        let singular = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 4.0]);
        let mut lu = HessenbergLu::new(&singular);
        assert!(!lu.factor(Complex64::default()));
    }
}
