//! The decompositions every analysis uses, one per file, from faer and nalgebra: a complex LU
//! that factors a new matrix in place per frequency ([`lu`]), the eigen-decomposition of a real
//! matrix checked by its residual ([`eigen`]), and the Hessenberg form with the O(n²) LU of its
//! shifts ([`hessenberg`]). faer and pulp are reached only through [`kernels`], which restores
//! the processor's vector state after each of their calls.

pub(crate) mod eigen;
pub(crate) mod hessenberg;
pub(crate) mod kernels;
pub(crate) mod lu;

pub(crate) use eigen::clusters;
pub use eigen::{DecompositionError, Eigen, MAX_VECTOR_RESIDUAL, eigen, eigenvalues};
pub(crate) use hessenberg::{Hessenberg, HessenbergLu};
pub(crate) use lu::{ComplexLu, one_norm};
