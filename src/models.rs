//! The compiled models, one module per file in models/, generated from the energy DSL by
//! codegen at build time (or, without the `codegen` feature, taken from the committed snapshot
//! in generated/). Each module has its `PARAMETERS`, a typed `Params`, the function `assemble`
//! and one per parameter derivative, and the static `DEFINITION` that [`runtime::Model`] works
//! from.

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
pub fn by_name(name: &str) -> Option<&'static ::model_abi::Definition> {
    ALL.iter().copied().find(|d| d.info.name == name)
}

/// The generator's edge cases of tests/models/ (a model named `model_abi`, names that are Rust
/// keywords, a model without parameters), compiled into the unit tests so that the generated
/// code of each must compile.
#[cfg(all(test, feature = "codegen"))]
#[allow(dead_code)]
mod edge_cases {
    macro_rules! generated {
        ($file:literal) => {
            include!(concat!(env!("OUT_DIR"), "/edge/", $file));
        };
    }

    generated!("models.rs");

    #[test]
    fn every_edge_case_assembles_finite_matrices() {
        assert_eq!(ALL.len(), 3);
        for definition in ALL {
            let model = ::runtime::Model::new(definition);
            let matrices = model.matrices();
            assert!(matrices.check().is_ok(), "{}", definition.info.name);
            assert_eq!(matrices.m.nrows(), 1, "{}", definition.info.name);
        }
        let keywords = model_abi::Params::DEFAULTS;
        assert_eq!((keywords.r#gen, keywords.r#type), (2.0, 3000.0));
        assert!(no_parameters::Params::DEFAULTS.values().is_empty());
    }
}
