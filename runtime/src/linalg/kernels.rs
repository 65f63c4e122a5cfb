//! The one entry to faer's and pulp's kernels. Some of faer's kernels (its matrix products among
//! them) and pulp's run-time dispatched code return with the upper halves of the AVX registers
//! in use; until they are cleared, every legacy-SSE instruction, which is what all the scalar
//! floating point of a default x86-64 build compiles to, pays a transition penalty on Intel
//! cores (measured: one 74 × 74 product made a loop of sines, cosines and square roots 6–7 times
//! slower for the rest of the process). So every function here clears them before it returns
//! (VZEROUPPER), and the tidy test (tests/integration/tidy.rs) keeps this file the only one that
//! names faer or pulp.

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::perm::PermRef;
use faer::{Conj, MatMut, MatRef, Par};
use nalgebra::DMatrix;
use num_complex::Complex64;

/// Clears the upper halves of the AVX registers.
fn clear_upper_vector_state() {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx") {
        // SAFETY: VZEROUPPER only zeroes the upper halves of the vector registers, which no
        // live value of the compiled Rust code keeps between calls, and AVX was detected.
        unsafe { std::arch::x86_64::_mm256_zeroupper() };
    }
}

/// Runs `f`, which calls faer or pulp, and restores the vector state before returning.
fn guarded<T>(f: impl FnOnce() -> T) -> T {
    let out = f();
    clear_upper_vector_state();
    out
}

/// Work space of an LU factorisation of n × n complex matrices and its solves.
pub(crate) struct Workspace(MemBuffer);

impl Workspace {
    /// For n × n matrices and right-hand sides of up to `columns` columns.
    pub(crate) fn new(n: usize, columns: usize) -> Workspace {
        Workspace(MemBuffer::new(StackReq::any_of(&[
            factor::lu_in_place_scratch::<usize, Complex64>(n, n, Par::Seq, Default::default()),
            solve::solve_in_place_scratch::<usize, Complex64>(n, columns.max(1), Par::Seq),
            solve::solve_transpose_in_place_scratch::<usize, Complex64>(
                n,
                columns.max(1),
                Par::Seq,
            ),
        ])))
    }
}

/// P·A = L·U in place of A (n × n, column-major), partial pivoting; `forward` and `inverse`
/// receive the row permutation.
pub(crate) fn lu_factor(
    a: &mut [Complex64],
    n: usize,
    forward: &mut [usize],
    inverse: &mut [usize],
    workspace: &mut Workspace,
) {
    guarded(|| {
        factor::lu_in_place(
            MatMut::from_column_major_slice_mut(a, n, n),
            forward,
            inverse,
            Par::Seq,
            MemStack::new(&mut workspace.0),
            Default::default(),
        );
    })
}

/// Solves A·X = B (or Aᴴ·X = B with `adjoint`) in place of B (n × `columns`, column-major) from
/// the factors of [`lu_factor`].
pub(crate) fn lu_solve(
    factors: &[Complex64],
    n: usize,
    (forward, inverse): (&[usize], &[usize]),
    b: &mut [Complex64],
    columns: usize,
    adjoint: bool,
    workspace: &mut Workspace,
) {
    guarded(|| {
        let factors = MatRef::from_column_major_slice(factors, n, n);
        let perm = PermRef::new_checked(forward, inverse, n);
        let rhs = MatMut::from_column_major_slice_mut(b, n, columns);
        let stack = MemStack::new(&mut workspace.0);
        if adjoint {
            solve::solve_transpose_in_place_with_conj(
                factors,
                factors,
                perm,
                Conj::Yes,
                rhs,
                Par::Seq,
                stack,
            );
        } else {
            solve::solve_in_place(factors, factors, perm, rhs, Par::Seq, stack);
        }
    })
}

/// faer's eigen-decomposition settings: the Schur form by the unblocked double-shift QR
/// iteration (LAPACK's dlahqr, with its iteration limit) at every size. faer's blocked
/// multishift QR with aggressive early deflation, its default above 75 × 75, can loop for ever in
/// the deflation window's sort when a 2 × 2 block's swap is refused (found on train3's 222 × 222
/// state matrix at one point of an optimisation, which then ran for hours); at the sizes of a
/// vehicle's state matrices the unblocked iteration costs little more.
fn evd_params() -> faer::Spec<faer::linalg::evd::EvdParams, f64> {
    use faer::Auto;
    let mut params = <faer::linalg::evd::EvdParams as Auto<f64>>::auto();
    params.schur.blocking_threshold = usize::MAX;
    params.into()
}

/// The eigenvalues of a real square matrix as faer returns them, their real and imaginary parts,
/// and with `vectors` the right eigenvectors in LAPACK's real form (a complex pair's first
/// vector as its real and imaginary parts in two adjacent columns); `None` when the iteration
/// does not converge.
fn evd_real(a: &DMatrix<f64>, vectors: bool) -> Option<(Vec<f64>, Vec<f64>, faer::Mat<f64>)> {
    use faer::linalg::evd::{self, ComputeEigenvectors};
    guarded(|| {
        let n = a.nrows();
        let view = MatRef::from_column_major_slice(a.as_slice(), n, a.ncols());
        let (mut re, mut im) = (
            faer::diag::Diag::<f64>::zeros(n),
            faer::diag::Diag::<f64>::zeros(n),
        );
        let mut u = faer::Mat::<f64>::zeros(if vectors { n } else { 0 }, n);
        let right = if vectors {
            ComputeEigenvectors::Yes
        } else {
            ComputeEigenvectors::No
        };
        let mut memory = MemBuffer::new(evd::evd_scratch::<f64>(
            n,
            ComputeEigenvectors::No,
            right,
            Par::Seq,
            evd_params(),
        ));
        evd::evd_real(
            view,
            re.as_mut(),
            im.as_mut(),
            None,
            vectors.then(|| u.as_mut()),
            Par::Seq,
            MemStack::new(&mut memory),
            evd_params(),
        )
        .ok()?;
        let (re, im) = (re.column_vector(), im.column_vector());
        Some((
            (0..n).map(|j| re[j]).collect(),
            (0..n).map(|j| im[j]).collect(),
            u,
        ))
    })
}

/// The eigenvalues and right eigenvectors (columns) of a real square matrix, as faer computes
/// them; `None` when its iteration does not converge.
pub(crate) fn eigen_real(a: &DMatrix<f64>) -> Option<(Vec<Complex64>, DMatrix<Complex64>)> {
    let (re, im, u) = evd_real(a, true)?;
    let n = re.len();
    let mut values = Vec::with_capacity(n);
    let mut vectors = DMatrix::<Complex64>::zeros(n, n);
    let mut j = 0;
    while j < n {
        if im[j] == 0.0 || j + 1 == n {
            values.push(Complex64::new(re[j], 0.0));
            for i in 0..n {
                vectors[(i, j)] = Complex64::new(u[(i, j)], 0.0);
            }
            j += 1;
        } else {
            values.push(Complex64::new(re[j], im[j]));
            values.push(Complex64::new(re[j], -im[j]));
            for i in 0..n {
                vectors[(i, j)] = Complex64::new(u[(i, j)], u[(i, j + 1)]);
                vectors[(i, j + 1)] = Complex64::new(u[(i, j)], -u[(i, j + 1)]);
            }
            j += 2;
        }
    }
    Some((values, vectors))
}

/// The eigenvalues alone of a real square matrix, as faer computes them without eigenvectors
/// (a fraction of the decomposition's work); `None` when its iteration does not converge.
pub(crate) fn eigenvalues_real(a: &DMatrix<f64>) -> Option<Vec<Complex64>> {
    let (re, im, _) = evd_real(a, false)?;
    Some(
        re.into_iter()
            .zip(im)
            .map(|(r, i)| Complex64::new(r, i))
            .collect(),
    )
}

/// The eigenvalues and right eigenvectors (columns) of a complex square matrix.
pub(crate) fn eigen_complex(
    a: &DMatrix<Complex64>,
) -> Option<(Vec<Complex64>, DMatrix<Complex64>)> {
    guarded(|| {
        let n = a.nrows();
        let view = MatRef::from_column_major_slice(a.as_slice(), n, a.ncols());
        let e = faer::linalg::solvers::Eigen::new(view).ok()?;
        let (u, s) = (e.U(), e.S().column_vector());
        Some((
            (0..n).map(|j| s[j]).collect(),
            DMatrix::from_fn(n, n, |i, j| u[(i, j)]),
        ))
    })
}

/// The Hessenberg form A = Q·H·Qᵀ of a real square matrix of size n > 2: (H with its entries
/// below the subdiagonal zero, Q orthogonal).
pub(crate) fn hessenberg(a: &DMatrix<f64>) -> (DMatrix<f64>, DMatrix<f64>) {
    use faer::linalg::evd::hessenberg;
    use faer::linalg::householder;
    guarded(|| {
        let n = a.nrows();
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
        (
            DMatrix::from_fn(n, n, |i, j| if i > j + 1 { 0.0 } else { h[(i, j)] }),
            DMatrix::from_fn(n, n, |i, j| q[(i, j)]),
        )
    })
}

/// The product A·B of real matrices, by faer's kernels.
pub(crate) fn product(a: &DMatrix<f64>, b: &DMatrix<f64>) -> DMatrix<f64> {
    guarded(|| {
        let (n, k, m) = (a.nrows(), a.ncols(), b.ncols());
        let mut out = DMatrix::<f64>::zeros(n, m);
        faer::linalg::matmul::matmul(
            MatMut::from_column_major_slice_mut(out.as_mut_slice(), n, m),
            faer::Accum::Replace,
            MatRef::from_column_major_slice(a.as_slice(), n, k),
            MatRef::from_column_major_slice(b.as_slice(), k, m),
            1.0,
            Par::Seq,
        );
        out
    })
}

/// Code compiled again for the SIMD features the processor has (AVX2 on current x86), chosen
/// at run time by [`vectorised`]; its `run` must be `#[inline(always)]` so that it is compiled
/// inside the dispatched function.
pub(crate) trait Vectorised {
    type Output;
    fn run(self) -> Self::Output;
}

/// Runs `kernel` compiled for the widest SIMD features available.
pub(crate) fn vectorised<K: Vectorised>(kernel: K) -> K::Output {
    struct Dispatch<K>(K);
    impl<K: Vectorised> pulp::WithSimd for Dispatch<K> {
        type Output = K::Output;
        #[inline(always)]
        fn with_simd<S: pulp::Simd>(self, _simd: S) -> K::Output {
            self.0.run()
        }
    }
    guarded(|| pulp::Arch::new().dispatch(Dispatch(kernel)))
}
