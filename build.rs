//! Runs railride's generator on every model in models/ and writes the generated Rust to
//! $OUT_DIR, where src/models.rs includes it, and on the generator's edge cases in
//! tests/models/ (into $OUT_DIR/edge, compiled only into the unit tests, so that each must
//! type-check). Model errors fail the build with file:line:col and the source line. Without the `codegen` feature nothing runs: src/models.rs then
//! includes the committed snapshot in generated/ and Symbolica is not built at all.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    #[cfg(feature = "codegen")]
    generate();
}

#[cfg(feature = "codegen")]
fn generate() {
    use std::path::PathBuf;

    let manifest = PathBuf::from(
        std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"),
    );
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    for (models, out) in [
        (manifest.join("models"), out.clone()),
        (manifest.join("tests").join("models"), out.join("edge")),
    ] {
        if let Err(e) = std::fs::create_dir_all(&out) {
            eprintln!("cannot create {}: {e}", out.display());
            std::process::exit(1);
        }
        generate_into(&models, &out);
    }
}

#[cfg(feature = "codegen")]
fn generate_into(models: &std::path::Path, out: &std::path::Path) {
    println!("cargo:rerun-if-changed={}", models.display());
    match codegen::generate_dir(models, out) {
        Ok(files) => {
            for file in files {
                println!("cargo:rerun-if-changed={}", file.display());
            }
        }
        Err(errors) => {
            for e in &errors {
                if let codegen::Error::Model(d) = e {
                    for line in d.headlines() {
                        println!("cargo:warning={line}");
                    }
                }
                eprintln!("{e}");
            }
            std::process::exit(1);
        }
    }
}
