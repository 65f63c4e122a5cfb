//! The compiled models, one module per file in models/, generated from the energy DSL by
//! codegen at build time (or, without the `codegen` feature, taken from the committed snapshot
//! in generated/). Each module has a typed `Params`, the functions `matrices` and `derivatives`,
//! and the static `DEFINITION` that [`runtime::Model`] works from.

/// Includes a generated file from wherever this build takes generated code from.
#[cfg(feature = "codegen")]
macro_rules! generated {
    ($file:literal) => {
        include!(concat!(env!("OUT_DIR"), "/", $file));
    };
}

/// Includes a generated file from wherever this build takes generated code from.
#[cfg(not(feature = "codegen"))]
macro_rules! generated {
    ($file:literal) => {
        include!(concat!(env!("CARGO_MANIFEST_DIR"), "/generated/", $file));
    };
}

generated!("models.rs");

/// The definition of the compiled model called `name`.
pub fn by_name(name: &str) -> Option<&'static runtime::Definition> {
    ALL.iter().copied().find(|d| d.info.name == name)
}
