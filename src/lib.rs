//! railride: ride analysis of railway vehicles from Lagrangian energy models. The models of
//! models/ are compiled into [`models`]; the analyses live in the `runtime` crate, re-exported
//! here as [`runtime`].

pub mod models;

pub use runtime;
