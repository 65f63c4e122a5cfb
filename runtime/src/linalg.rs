//! The decompositions every analysis uses, from faer and nalgebra: a complex LU with partial
//! pivoting that factors a new matrix in place without allocating (one per frequency), an
//! estimate of the 1-norm of its inverse, the eigen-decomposition of a real matrix checked by
//! its residual (its eigenvectors at repeated eigenvalues computed again), and the Hessenberg
//! form with the O(n²) LU of its shifts.

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::perm::PermRef;
use faer::{Conj, MatMut, MatRef, Par};
use nalgebra::DMatrix;
use num_complex::Complex64;

/// Why a decomposition failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DecompositionError {
    /// The eigenvalue iteration did not converge or returned non-finite values.
    #[error("the eigen-decomposition did not converge")]
    NoConvergence,
}

/// Clears the upper halves of the AVX registers, after every call into faer (and pulp's
/// dispatched kernels). Some of faer's kernels (its matrix products among them) return with
/// those halves in use; until they are cleared, every legacy-SSE instruction, which is what
/// all the scalar floating point of a default x86-64 build compiles to, pays a transition
/// penalty on Intel cores. Measured: one 74 × 74 product made a loop of sines, cosines and
/// square roots 6–7 times slower for the rest of the process.
pub(crate) fn clear_upper_vector_state() {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx") {
        // SAFETY: VZEROUPPER exists on this processor (checked above), touches no memory and
        // changes no register that compiled code expects to keep across the call: the upper
        // halves are not preserved across calls in any x86-64 calling convention.
        unsafe { std::arch::x86_64::_mm256_zeroupper() };
    }
}

/// LU factors P·A = L·U of a complex n × n matrix, refactored in place for each new matrix.
/// Work space is allocated once, so a frequency sweep allocates nothing per frequency.
pub(crate) struct ComplexLu {
    n: usize,
    /// The factors, column-major: L below the diagonal (unit diagonal implied), U on and above.
    factors: Vec<Complex64>,
    forward: Vec<usize>,
    inverse: Vec<usize>,
    memory: MemBuffer,
    /// Most right-hand-side columns the work space holds.
    columns: usize,
}

impl ComplexLu {
    /// Work space for n × n matrices and right-hand sides of up to `columns` columns.
    pub(crate) fn new(n: usize, columns: usize) -> ComplexLu {
        ComplexLu {
            n,
            factors: vec![Complex64::default(); n * n],
            forward: vec![0; n],
            inverse: vec![0; n],
            memory: MemBuffer::new(Self::scratch(n, columns)),
            columns,
        }
    }

    fn scratch(n: usize, columns: usize) -> StackReq {
        StackReq::any_of(&[
            factor::lu_in_place_scratch::<usize, Complex64>(n, n, Par::Seq, Default::default()),
            solve::solve_in_place_scratch::<usize, Complex64>(n, columns.max(1), Par::Seq),
            solve::solve_transpose_in_place_scratch::<usize, Complex64>(
                n,
                columns.max(1),
                Par::Seq,
            ),
        ])
    }

    /// Factors the matrix with entries `entry(i, j)`. Returns false when it is numerically
    /// singular: a pivot of modulus at most n·ε·max|a_ij|, so that a solution would be
    /// rounding noise.
    pub(crate) fn factor(&mut self, mut entry: impl FnMut(usize, usize) -> Complex64) -> bool {
        let n = self.n;
        let mut scale: f64 = 0.0;
        for j in 0..n {
            for i in 0..n {
                let a = entry(i, j);
                scale = scale.max(a.norm());
                self.factors[j * n + i] = a;
            }
        }
        let matrix = MatMut::from_column_major_slice_mut(&mut self.factors, n, n);
        factor::lu_in_place(
            matrix,
            &mut self.forward,
            &mut self.inverse,
            Par::Seq,
            MemStack::new(&mut self.memory),
            Default::default(),
        );
        clear_upper_vector_state();
        let threshold = n as f64 * f64::EPSILON * scale;
        // A NaN pivot fails the comparison too.
        (0..n).all(|i| self.factors[i * n + i].norm() > threshold)
    }

    /// Solves A·X = B in place of B (n × `columns`, column-major).
    pub(crate) fn solve_in_place(&mut self, b: &mut [Complex64], columns: usize) {
        self.reserve(columns);
        let n = self.n;
        let factors = MatRef::from_column_major_slice(&self.factors, n, n);
        let perm = PermRef::new_checked(&self.forward, &self.inverse, n);
        let rhs = MatMut::from_column_major_slice_mut(b, n, columns);
        solve::solve_in_place(
            factors,
            factors,
            perm,
            rhs,
            Par::Seq,
            MemStack::new(&mut self.memory),
        );
        clear_upper_vector_state();
    }

    /// Solves Aᴴ·X = B in place of B (n × `columns`, column-major).
    pub(crate) fn solve_adjoint_in_place(&mut self, b: &mut [Complex64], columns: usize) {
        self.reserve(columns);
        let n = self.n;
        let factors = MatRef::from_column_major_slice(&self.factors, n, n);
        let perm = PermRef::new_checked(&self.forward, &self.inverse, n);
        let rhs = MatMut::from_column_major_slice_mut(b, n, columns);
        solve::solve_transpose_in_place_with_conj(
            factors,
            factors,
            perm,
            Conj::Yes,
            rhs,
            Par::Seq,
            MemStack::new(&mut self.memory),
        );
        clear_upper_vector_state();
    }

    /// Grows the work space for `columns` right-hand sides (only the first time they are more).
    fn reserve(&mut self, columns: usize) {
        if columns > self.columns {
            self.memory = MemBuffer::new(Self::scratch(self.n, columns));
            self.columns = columns;
        }
    }

    /// An estimate of ‖A⁻¹‖₁ from the factors, by Hager's method as refined by Higham
    /// (LAPACK's xLACON): a few solves with A and Aᴴ instead of forming A⁻¹. It is a lower bound,
    /// in practice within a small factor of the true norm. faer has no condition estimator.
    pub(crate) fn inverse_one_norm_estimate(&mut self) -> f64 {
        let n = self.n;
        if n == 0 {
            return 0.0;
        }
        let mut x = vec![Complex64::new(1.0 / n as f64, 0.0); n];
        let mut estimate = 0.0;
        for iteration in 0..5 {
            let mut y = x.clone();
            self.solve_in_place(&mut y, 1);
            let norm: f64 = y.iter().map(|v| v.norm()).sum();
            if iteration > 0 && norm <= estimate {
                break;
            }
            estimate = norm;
            let mut z: Vec<Complex64> = y
                .iter()
                .map(|v| {
                    if v.norm() > 0.0 {
                        v / v.norm()
                    } else {
                        Complex64::new(1.0, 0.0)
                    }
                })
                .collect();
            self.solve_adjoint_in_place(&mut z, 1);
            let (j, largest) = z
                .iter()
                .enumerate()
                .map(|(j, v)| (j, v.norm()))
                .fold((0, 0.0), |best, c| if c.1 > best.1 { c } else { best });
            let current: f64 = z.iter().zip(&x).map(|(z, x)| (z.conj() * x).re).sum();
            if iteration > 0 && largest <= current {
                break;
            }
            x.fill(Complex64::new(0.0, 0.0));
            x[j] = Complex64::new(1.0, 0.0);
        }
        estimate
    }
}

/// The largest column sum of moduli, ‖X‖₁.
pub(crate) fn one_norm(x: &DMatrix<Complex64>) -> f64 {
    x.column_iter()
        .map(|col| col.iter().map(|v| v.norm()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// The eigen-decomposition A·Φ = Φ·diag(λ) of a real square matrix.
#[derive(Clone, Debug, PartialEq)]
pub struct Eigen {
    /// The eigenvalues; complex ones come in adjacent, exactly conjugate pairs.
    pub values: Vec<Complex64>,
    /// The right eigenvectors as columns, each of unit Euclidean norm.
    pub vectors: DMatrix<Complex64>,
    /// The relative residual ‖A·Φ − Φ·Λ‖_F / (‖A‖_F·√m) of the m unit-norm eigenvectors: how
    /// far the decomposition is from exact, to compare with ε.
    pub residual: f64,
}

/// An eigenvector whose relative residual ‖Aφ − λφ‖/(‖A‖_F·‖φ‖) exceeds this is computed again
/// (faer's are wrong at repeated eigenvalues, as symmetric vehicles and trains have).
pub const MAX_VECTOR_RESIDUAL: f64 = 1e-11;

/// Eigenvalues closer than this, relative to the largest |λ|, are computed again together, as
/// one cluster, so that their eigenvectors come out independent; they are one repeated
/// eigenvalue to the precision of the decomposition.
pub(crate) const CLUSTER: f64 = 1e-8;

/// A conjugate pair whose imaginary parts are within this of zero, relative to the largest |λ|,
/// is a double real eigenvalue that rounding split: it splits an exactly repeated one by some
/// ε·‖A‖ (2.3e-16·ρ for the two bogie frames' pitch of rajdhani37, 8e-15·ρ in a train), while a
/// real oscillation this slow would not show in any ride.
const SPLIT: f64 = 1e-10;

/// The column of the complex conjugate of eigenvalue `j`: its neighbour, where faer puts it, or
/// else the first column with that value.
fn partner(values: &[Complex64], j: usize) -> Option<usize> {
    let conjugate = values[j].conj();
    [j.wrapping_sub(1), j + 1]
        .into_iter()
        .find(|&k| values.get(k) == Some(&conjugate))
        .or_else(|| (0..values.len()).find(|&k| k != j && values[k] == conjugate))
}

/// The eigenvalues and right eigenvectors of `a`, by faer, with their residual. Eigenvectors
/// that fail [`MAX_VECTOR_RESIDUAL`] are computed again by inverse iteration on the Hessenberg
/// form of `a`, one cluster of (nearly) equal eigenvalues at a time, its vectors orthonormal,
/// which is exact for the semi-simple repeated eigenvalues of symmetric systems.
pub fn eigen(a: &DMatrix<f64>) -> Result<Eigen, DecompositionError> {
    let size = a.nrows();
    let a_faer = MatRef::from_column_major_slice(a.as_slice(), size, a.ncols());
    let eigen = faer::linalg::solvers::Eigen::new_from_real(a_faer);
    clear_upper_vector_state();
    let eigen = eigen.map_err(|_| DecompositionError::NoConvergence)?;
    let u = eigen.U();
    let s = eigen.S().column_vector();
    let mut values: Vec<Complex64> = (0..size).map(|j| s[j]).collect();
    let radius = values.iter().map(|v| v.norm()).fold(0.0, f64::max).max(1.0);
    // A conjugate pair that rounding split off a double real eigenvalue (two identical bogies
    // pitching, aperiodically) is that real eigenvalue twice: two modes, not one oscillation at
    // 1e-12 rad/s. Its vectors are repaired below, as a cluster.
    for value in &mut values {
        if value.im.abs() <= SPLIT * radius {
            value.im = 0.0;
        }
    }
    let mut vectors = DMatrix::from_fn(size, size, |i, j| u[(i, j)]);
    if values.iter().any(|v| !v.is_finite()) || vectors.iter().any(|v| !v.is_finite()) {
        return Err(DecompositionError::NoConvergence);
    }
    // Unit columns, so that the residual and the condition of Φ measure directions only.
    for mut column in vectors.column_iter_mut() {
        let length = column.norm();
        if length > 0.0 {
            column /= Complex64::new(length, 0.0);
        }
    }
    let norm = a.norm();
    // Repaired: the vectors that fail their residual, and every vector of a cluster of close
    // eigenvalues, whose vectors faer returns nearly parallel even where each passes.
    let mut clustered = vec![false; size];
    for cluster in clusters(&values, (0..size).collect(), CLUSTER * radius) {
        if cluster.len() > 1 {
            cluster.iter().for_each(|&j| clustered[j] = true);
        }
    }
    let defects = column_defects(a, &values, &vectors);
    let bad: Vec<usize> = (0..size)
        .filter(|&j| clustered[j] || defects[j] > MAX_VECTOR_RESIDUAL * norm)
        .collect();
    let defects = if bad.is_empty() {
        defects
    } else {
        let computed = vectors.clone();
        repair(a, &values, &mut vectors, &bad);
        // The repair is a refinement: where it overflows (|λ| near the range of f64, as at a
        // speed of 1e-300 km/h), faer's vector stays, and the residual says what it is worth.
        for j in 0..size {
            if vectors.column(j).iter().any(|v| !v.is_finite()) {
                vectors.set_column(j, &computed.column(j));
            }
        }
        column_defects(a, &values, &vectors)
    };
    let scale = norm * (size.max(1) as f64).sqrt();
    let residual = if scale > 0.0 {
        defects.iter().map(|d| d * d).sum::<f64>().sqrt() / scale
    } else {
        0.0
    };
    Ok(Eigen {
        values,
        vectors,
        residual,
    })
}

/// The real matrix `a` times the complex matrix `x`, by two real products (faer's kernels).
pub(crate) fn real_times_complex(a: &DMatrix<f64>, x: &DMatrix<Complex64>) -> DMatrix<Complex64> {
    let (n, k, m) = (a.nrows(), a.ncols(), x.ncols());
    let a = MatRef::from_column_major_slice(a.as_slice(), n, k);
    let part = |f: fn(&Complex64) -> f64| {
        let source = faer::Mat::<f64>::from_fn(k, m, |i, j| f(&x[(i, j)]));
        let mut product = faer::Mat::<f64>::zeros(n, m);
        faer::linalg::matmul::matmul(
            product.as_mut(),
            faer::Accum::Replace,
            a,
            source.as_ref(),
            1.0,
            Par::Seq,
        );
        clear_upper_vector_state();
        product
    };
    let (re, im) = (part(|z| z.re), part(|z| z.im));
    DMatrix::from_fn(n, m, |i, j| Complex64::new(re[(i, j)], im[(i, j)]))
}

/// ‖A·φ_j − λ_j·φ_j‖ of every column.
fn column_defects(
    a: &DMatrix<f64>,
    values: &[Complex64],
    vectors: &DMatrix<Complex64>,
) -> Vec<f64> {
    let product = real_times_complex(a, vectors);
    (0..vectors.ncols())
        .map(|j| {
            product
                .column(j)
                .iter()
                .zip(vectors.column(j).iter())
                .map(|(p, v)| (p - v * values[j]).norm_sqr())
                .sum::<f64>()
                .sqrt()
        })
        .collect()
}

/// Computes the eigenvectors `bad` again: the clusters of their eigenvalues (with Im λ ≥ 0; the
/// conjugate columns follow), each by inverse iteration on the Hessenberg form with one vector
/// per eigenvalue, orthonormalised, and a Rayleigh–Ritz step inside the cluster.
fn repair(a: &DMatrix<f64>, values: &[Complex64], vectors: &mut DMatrix<Complex64>, bad: &[usize]) {
    let n = a.nrows();
    let radius = values.iter().map(|v| v.norm()).fold(0.0, f64::max).max(1.0);
    let form = Hessenberg::of(a);
    // The eigenvalues to repair with Im λ ≥ 0, grouped into clusters.
    let mut upper: Vec<usize> = bad
        .iter()
        .copied()
        .filter(|&j| values[j].im >= 0.0)
        .collect();
    // A conjugate column whose partner is fine is repaired through the partner too.
    for &j in bad.iter().filter(|&&j| values[j].im < 0.0) {
        if let Some(k) = partner(values, j)
            && !upper.contains(&k)
        {
            upper.push(k);
        }
    }
    let clusters = clusters(values, upper, CLUSTER * radius);
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    // The repaired vectors in the Hessenberg basis, one column each, and where they go.
    let mut reduced = DMatrix::<Complex64>::zeros(n, clusters.iter().map(Vec::len).sum());
    let mut targets: Vec<usize> = Vec::new();
    for cluster in clusters {
        let m = cluster.len();
        let centre = cluster.iter().map(|&j| values[j]).sum::<Complex64>() / m as f64;
        // A shift just off the cluster, so that the shifted matrix is not exactly singular.
        let sigma = centre + Complex64::new(1.0, 1.0) * (1e-13 * radius);
        let mut x: Vec<Complex64> = (0..n * m)
            .map(|_| {
                seed ^= seed << 13;
                seed ^= seed >> 7;
                seed ^= seed << 17;
                Complex64::new(
                    (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5,
                    (seed & 0xffff) as f64 / 65536.0 - 0.5,
                )
            })
            .collect();
        let lu = form.shifted_lu(sigma);
        for _ in 0..3 {
            for col in x.chunks_mut(n) {
                lu.solve(col);
            }
            orthonormalise(&mut x, n, m);
        }
        // Rayleigh–Ritz: S = Xᴴ·H·X, diagonalised when the cluster's eigenvalues differ.
        let coefficients = ritz(&form.h, &x, n, m, &cluster, values);
        for (slot, &j) in cluster.iter().enumerate() {
            let mut y = vec![Complex64::default(); n];
            for (c, coefficient) in coefficients[slot].iter().enumerate() {
                for i in 0..n {
                    y[i] += x[c * n + i] * coefficient;
                }
            }
            for i in 0..n {
                reduced[(i, targets.len())] = y[i];
            }
            targets.push(j);
        }
    }
    // φ = Q·y for every repaired vector at once, unit length; conjugates follow.
    let reduced = reduced.columns(0, targets.len()).into_owned();
    let full = real_times_complex(&form.q, &reduced);
    for (c, &j) in targets.iter().enumerate() {
        // A zero vector (nothing survived the iteration) is left for the residual to judge.
        let length = full.column(c).norm().max(f64::MIN_POSITIVE);
        for i in 0..n {
            vectors[(i, j)] = full[(i, c)] / length;
        }
        if values[j].im > 0.0
            && let Some(k) = partner(values, j)
        {
            for i in 0..n {
                vectors[(i, k)] = vectors[(i, j)].conj();
            }
        }
    }
}

/// The eigenvalues `indices` grouped into clusters: chains of eigenvalues less than `tolerance`
/// apart, found among neighbours in the order of Re λ.
pub(crate) fn clusters(
    values: &[Complex64],
    mut indices: Vec<usize>,
    tolerance: f64,
) -> Vec<Vec<usize>> {
    indices.sort_by(|&x, &y| values[x].re.total_cmp(&values[y].re));
    let mut parent: Vec<usize> = (0..indices.len()).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for a in 0..indices.len() {
        for b in a + 1..indices.len() {
            let (x, y) = (values[indices[a]], values[indices[b]]);
            if y.re - x.re > tolerance {
                break;
            }
            if (x - y).norm() <= tolerance {
                let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
                parent[ra.max(rb)] = ra.min(rb);
            }
        }
    }
    let mut groups: std::collections::BTreeMap<usize, Vec<usize>> = Default::default();
    for (a, &index) in indices.iter().enumerate() {
        let r = root(&mut parent, a);
        groups.entry(r).or_default().push(index);
    }
    groups.into_values().collect()
}

/// Modified Gram–Schmidt, twice, on the m columns of length n of `x`.
fn orthonormalise(x: &mut [Complex64], n: usize, m: usize) {
    for _ in 0..2 {
        for c in 0..m {
            for p in 0..c {
                let (before, after) = x.split_at_mut(c * n);
                let (prev, col) = (&before[p * n..(p + 1) * n], &mut after[..n]);
                let dot: Complex64 = prev.iter().zip(col.iter()).map(|(u, v)| u.conj() * v).sum();
                for (v, u) in col.iter_mut().zip(prev) {
                    *v -= dot * u;
                }
            }
            let col = &mut x[c * n..(c + 1) * n];
            let length = col.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
            if length > 0.0 {
                col.iter_mut().for_each(|v| *v /= length);
            }
        }
    }
}

/// For each eigenvalue of the cluster, the coefficients over the orthonormal basis `x` (m
/// columns) of its eigenvector, from S = Xᴴ·H·X: the basis vectors themselves when S is diagonal
/// to rounding (a semi-simple repeated eigenvalue, or values the iteration already separated),
/// else the eigenvectors of S by faer. Each eigenvalue takes the vector of the nearest Ritz
/// value (a diagonal entry of S, or an eigenvalue of S), so twins are never swapped.
fn ritz(
    h: &DMatrix<f64>,
    x: &[Complex64],
    n: usize,
    m: usize,
    cluster: &[usize],
    values: &[Complex64],
) -> Vec<Vec<Complex64>> {
    let unit = |slot: usize| -> Vec<Complex64> {
        (0..m)
            .map(|c| Complex64::new(if c == slot { 1.0 } else { 0.0 }, 0.0))
            .collect()
    };
    if m == 1 {
        return vec![unit(0)];
    }
    let mut hx = vec![Complex64::default(); n * m];
    for c in 0..m {
        for k in 0..n {
            let v = x[c * n + k];
            if v == Complex64::default() {
                continue;
            }
            for i in 0..(k + 2).min(n) {
                hx[c * n + i] += v * h[(i, k)];
            }
        }
    }
    let s = faer::Mat::<faer::c64>::from_fn(m, m, |r, c| {
        let value: Complex64 = (0..n).map(|i| x[r * n + i].conj() * hx[c * n + i]).sum();
        faer::c64::new(value.re, value.im)
    });
    let scale = cluster
        .iter()
        .map(|&j| values[j].norm())
        .fold(0.0, f64::max)
        .max(1.0);
    let off_diagonal = (0..m)
        .flat_map(|r| (0..m).map(move |c| (r, c)))
        .filter(|&(r, c)| r != c)
        .map(|(r, c)| s[(r, c)].norm())
        .fold(0.0, f64::max);
    // (Ritz value, its coefficient vector) pairs.
    let candidates: Vec<(Complex64, Vec<Complex64>)> = if off_diagonal <= 1e-12 * scale {
        (0..m)
            .map(|r| (Complex64::new(s[(r, r)].re, s[(r, r)].im), unit(r)))
            .collect()
    } else {
        let eigen = faer::linalg::solvers::Eigen::new(s.as_ref());
        clear_upper_vector_state();
        match eigen {
            Ok(e) => {
                let (u, theta) = (e.U(), e.S().column_vector());
                (0..m)
                    .map(|r| {
                        let vector = (0..m)
                            .map(|c| Complex64::new(u[(c, r)].re, u[(c, r)].im))
                            .collect();
                        (Complex64::new(theta[r].re, theta[r].im), vector)
                    })
                    .collect()
            }
            Err(_) => (0..m)
                .map(|r| (Complex64::new(s[(r, r)].re, s[(r, r)].im), unit(r)))
                .collect(),
        }
    };
    let mut free: Vec<Option<(Complex64, Vec<Complex64>)>> =
        candidates.into_iter().map(Some).collect();
    cluster
        .iter()
        .map(|&j| {
            let nearest = (0..m)
                .filter(|&r| free[r].is_some())
                .min_by(|&a, &b| {
                    let distance = |r: usize| {
                        free[r]
                            .as_ref()
                            .map_or(f64::INFINITY, |(t, _)| (t - values[j]).norm())
                    };
                    distance(a).total_cmp(&distance(b))
                })
                .unwrap_or(0);
            free[nearest]
                .take()
                .map_or_else(|| unit(0), |(_, vector)| vector)
        })
        .collect()
}

/// The Hessenberg form A = Q·H·Qᵀ of a real square matrix (H zero below its first
/// subdiagonal, Q orthogonal), by faer.
pub(crate) struct Hessenberg {
    pub(crate) h: DMatrix<f64>,
    pub(crate) q: DMatrix<f64>,
}

impl Hessenberg {
    pub(crate) fn of(a: &DMatrix<f64>) -> Hessenberg {
        use faer::linalg::evd::hessenberg;
        use faer::linalg::householder;
        let n = a.nrows();
        if n <= 2 {
            return Hessenberg {
                h: a.clone(),
                q: DMatrix::identity(n, n),
            };
        }
        let block =
            faer::linalg::qr::no_pivoting::factor::recommended_block_size::<f64>(n - 1, n - 1);
        let mut h = faer::Mat::<f64>::from_fn(n, n, |i, j| a[(i, j)]);
        let mut reflectors = faer::Mat::<f64>::zeros(block, n - 1);
        let mut memory = MemBuffer::new(StackReq::any_of(&[
            hessenberg::hessenberg_in_place_scratch::<f64>(n, block, Par::Seq, Default::default()),
            householder::apply_block_householder_sequence_on_the_right_in_place_scratch::<f64>(
                n - 1,
                block,
                n - 1,
            ),
        ]));
        hessenberg::hessenberg_in_place(
            h.as_mut(),
            reflectors.as_mut(),
            Par::Seq,
            MemStack::new(&mut memory),
            Default::default(),
        );
        let mut q = faer::Mat::<f64>::identity(n, n);
        householder::apply_block_householder_sequence_on_the_right_in_place_with_conj(
            h.as_ref().submatrix(1, 0, n - 1, n - 1),
            reflectors.as_ref(),
            Conj::No,
            q.as_mut().submatrix_mut(1, 1, n - 1, n - 1),
            Par::Seq,
            MemStack::new(&mut memory),
        );
        clear_upper_vector_state();
        Hessenberg {
            h: DMatrix::from_fn(n, n, |i, j| if i > j + 1 { 0.0 } else { h[(i, j)] }),
            q: DMatrix::from_fn(n, n, |i, j| q[(i, j)]),
        }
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

    #[test]
    fn lu_solves_and_adjoint_solves_and_refuses_singular_matrices() {
        let a = [
            [Complex64::new(2.0, 1.0), Complex64::new(0.5, 0.0)],
            [Complex64::new(-1.0, 0.0), Complex64::new(3.0, -2.0)],
        ];
        let mut lu = ComplexLu::new(2, 1);
        assert!(lu.factor(|i, j| a[i][j]));
        let x = [Complex64::new(1.0, -1.0), Complex64::new(0.25, 2.0)];
        let mut b: Vec<Complex64> = (0..2).map(|i| a[i][0] * x[0] + a[i][1] * x[1]).collect();
        lu.solve_in_place(&mut b, 1);
        for i in 0..2 {
            assert!((b[i] - x[i]).norm() < 1e-14, "{b:?}");
        }
        let mut c: Vec<Complex64> = (0..2)
            .map(|j| a[0][j].conj() * x[0] + a[1][j].conj() * x[1])
            .collect();
        lu.solve_adjoint_in_place(&mut c, 1);
        for i in 0..2 {
            assert!((c[i] - x[i]).norm() < 1e-14, "{c:?}");
        }
        // ‖A⁻¹‖₁ of a diagonal matrix is its largest 1/|a_ii|.
        assert!(lu.factor(|i, j| if i == j {
            Complex64::new([4.0, 0.5][i], 0.0)
        } else {
            Complex64::default()
        }));
        assert!((lu.inverse_one_norm_estimate() - 2.0).abs() < 1e-14);
        assert!(!lu.factor(|i, _| Complex64::new(i as f64 + 1.0, 0.0)));
        assert!(!lu.factor(|_, _| Complex64::new(f64::NAN, 0.0)));
        // More right-hand sides than reserved grow the work space.
        assert!(lu.factor(|i, j| a[i][j]));
        let mut many = vec![Complex64::new(1.0, 0.0); 2 * 7];
        lu.solve_in_place(&mut many, 7);
        assert!(many.iter().all(|v| v.is_finite()));
    }

    #[test]
    fn eigen_decomposition_has_a_small_residual() {
        let a = DMatrix::from_row_slice(3, 3, &[0.0, 1.0, 0.0, -4.0, -0.4, 1.0, 0.5, 0.0, -2.0]);
        let e = eigen(&a).unwrap();
        assert!(e.residual < 1e-14, "residual {}", e.residual);
        let trace: Complex64 = e.values.iter().sum();
        assert!((trace.re + 2.4).abs() < 1e-12 && trace.im.abs() < 1e-12);
    }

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

    #[test]
    fn eigenvectors_of_an_exactly_repeated_eigenvalue_are_independent() {
        // Three identical masses, each coupled to the other two alike: x'' = −K·x − C·x' with
        // K = 4I − J (J all ones, eigenvalues 1, 4, 4) and C ∝ K, so a complex pair repeats.
        let k = DMatrix::from_row_slice(3, 3, &[3.0, -1.0, -1.0, -1.0, 3.0, -1.0, -1.0, -1.0, 3.0]);
        let c = &k * 0.01;
        let mut a = DMatrix::zeros(6, 6);
        a.view_mut((0, 3), (3, 3)).fill_with_identity();
        a.view_mut((3, 0), (3, 3)).copy_from(&(-&k));
        a.view_mut((3, 3), (3, 3)).copy_from(&(-&c));
        let e = eigen(&a).unwrap();
        let repeated = (0..6)
            .filter(|&i| (0..6).any(|j| j != i && (e.values[i] - e.values[j]).norm() < 1e-12))
            .count();
        assert_eq!(repeated, 4, "{:?}", e.values);
        assert!(e.residual < 1e-14, "residual {}", e.residual);
        let phi = faer::Mat::<faer::c64>::from_fn(6, 6, |i, j| {
            faer::c64::new(e.vectors[(i, j)].re, e.vectors[(i, j)].im)
        });
        let sv = phi.singular_values().unwrap();
        assert!(sv[0] / sv[5] < 1e3, "condition {}", sv[0] / sv[5]);
    }
}
