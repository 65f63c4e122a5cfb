//! The public data of `../shared/data/` beside the checkout (its README): measured profiles,
//! EN 15302's Δr functions, Kalker's table, a tram record. Read from there, never copied into
//! the project; a test that needs a file fails naming it when it is absent.

use std::path::PathBuf;

/// The path of `name` under the shared data folder, which must exist.
pub fn shared(name: &str) -> PathBuf {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/data")
        .join(name);
    assert!(
        path.exists(),
        "{} is missing: the tests read the shared data from ../shared/data beside the checkout",
        path.display()
    );
    path
}
