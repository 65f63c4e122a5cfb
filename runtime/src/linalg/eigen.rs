//! The eigen-decomposition A·Φ = Φ·diag(λ) of a real square matrix, by faer, checked by its
//! residual: the eigenvectors of every cluster of repeated eigenvalues, and any that fails its
//! residual, are computed again by inverse iteration on the Hessenberg form, since faer's are
//! wrong at the repeated eigenvalues that symmetric vehicles and trains have.

use nalgebra::DMatrix;
use num_complex::Complex64;

use super::hessenberg::Hessenberg;
use super::kernels;
use crate::partition::DisjointSets;

/// Why a decomposition failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DecompositionError {
    /// The eigenvalue iteration did not converge or returned non-finite values.
    #[error("the eigen-decomposition did not converge")]
    NoConvergence,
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

/// The eigenvalues of `a` alone, by faer, without the eigenvectors that [`eigen`] computes and
/// checks: for following one eigenvalue as a parameter moves.
pub fn eigenvalues(a: &DMatrix<f64>) -> Result<Vec<Complex64>, DecompositionError> {
    let values = kernels::eigenvalues_real(a).ok_or(DecompositionError::NoConvergence)?;
    if values.iter().any(|v| !v.is_finite()) {
        return Err(DecompositionError::NoConvergence);
    }
    Ok(values)
}

/// The eigenvalues and right eigenvectors of `a`, by faer, with their residual. Eigenvectors
/// that fail [`MAX_VECTOR_RESIDUAL`] are computed again by inverse iteration on the Hessenberg
/// form of `a`, one cluster of (nearly) equal eigenvalues at a time, its vectors orthonormal,
/// which is exact for the semi-simple repeated eigenvalues of symmetric systems.
pub fn eigen(a: &DMatrix<f64>) -> Result<Eigen, DecompositionError> {
    let size = a.nrows();
    let (mut values, mut vectors) =
        kernels::eigen_real(a).ok_or(DecompositionError::NoConvergence)?;
    let radius = values.iter().map(|v| v.norm()).fold(0.0, f64::max).max(1.0);
    // A conjugate pair that rounding split off a double real eigenvalue (two identical bogies
    // pitching, aperiodically) is that real eigenvalue twice: two modes, not one oscillation at
    // 1e-12 rad/s. Its vectors are repaired below, as a cluster.
    for value in &mut values {
        if value.im.abs() <= SPLIT * radius {
            value.im = 0.0;
        }
    }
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

/// The real matrix `a` times the complex matrix `x`, by two real products.
pub(crate) fn real_times_complex(a: &DMatrix<f64>, x: &DMatrix<Complex64>) -> DMatrix<Complex64> {
    let re = kernels::product(a, &x.map(|z| z.re));
    let im = kernels::product(a, &x.map(|z| z.im));
    re.zip_map(&im, Complex64::new)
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
    let mut sets = DisjointSets::new(indices.len());
    for a in 0..indices.len() {
        for b in a + 1..indices.len() {
            let (x, y) = (values[indices[a]], values[indices[b]]);
            if y.re - x.re > tolerance {
                break;
            }
            if (x - y).norm() <= tolerance {
                sets.join(a, b);
            }
        }
    }
    sets.sets()
        .into_iter()
        .map(|set| set.into_iter().map(|a| indices[a]).collect())
        .collect()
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
    let s = DMatrix::<Complex64>::from_fn(m, m, |r, c| {
        (0..n).map(|i| x[r * n + i].conj() * hx[c * n + i]).sum()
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
    let diagonal = || (0..m).map(|r| (s[(r, r)], unit(r))).collect();
    let candidates: Vec<(Complex64, Vec<Complex64>)> = if off_diagonal <= 1e-12 * scale {
        diagonal()
    } else {
        match kernels::eigen_complex(&s) {
            Some((theta, u)) => (0..m)
                .map(|r| (theta[r], u.column(r).iter().copied().collect()))
                .collect(),
            None => diagonal(),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eigen_decomposition_has_a_small_residual() {
        let a = DMatrix::from_row_slice(3, 3, &[0.0, 1.0, 0.0, -4.0, -0.4, 1.0, 0.5, 0.0, -2.0]);
        let e = eigen(&a).unwrap();
        assert!(e.residual < 1e-14, "residual {}", e.residual);
        let trace: Complex64 = e.values.iter().sum();
        assert!((trace.re + 2.4).abs() < 1e-12 && trace.im.abs() < 1e-12);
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
        let sv = e.vectors.clone().singular_values();
        assert!(sv[0] / sv[5] < 1e3, "condition {}", sv[0] / sv[5]);
    }
}
