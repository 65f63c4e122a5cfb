//! Keeps the committed snapshot in generated/ equal to what the generator produces now from
//! models/ (the build script's output in $OUT_DIR). A stale snapshot fails this test, which names
//! the command that refreshes it; the `--no-default-features` build compiles the snapshot.

use std::path::{Path, PathBuf};

const REFRESH: &str = "UPDATE_GENERATED=1 cargo test --test integration generated";

/// rust-analyzer's `ensure_file_contents`: fails unless `path` holds `expected`, or, when
/// UPDATE_GENERATED is set, writes it.
fn ensure_file_contents(path: &Path, expected: &str, stale: &mut Vec<String>) {
    let actual = std::fs::read_to_string(path).ok();
    if actual.as_deref() == Some(expected) {
        return;
    }
    if std::env::var_os("UPDATE_GENERATED").is_some() {
        std::fs::write(path, expected).unwrap();
        eprintln!("refreshed {}", path.display());
        return;
    }
    let Some(actual) = actual else {
        stale.push(format!(
            "{} does not exist: a new model, whose snapshot is to be written",
            path.display()
        ));
        return;
    };
    let line = actual
        .lines()
        .zip(expected.lines())
        .position(|(a, e)| a != e)
        .unwrap_or_else(|| actual.lines().count().min(expected.lines().count()))
        + 1;
    stale.push(format!(
        "{} differs from the generator's output from line {line}",
        path.display()
    ));
}

#[test]
fn generated_snapshot_matches_the_models() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let out = PathBuf::from(env!("OUT_DIR"));
    let snapshot = root.join("generated");
    std::fs::create_dir_all(&snapshot).unwrap();
    let mut expected_files = vec!["models.rs".to_string()];
    for entry in std::fs::read_dir(root.join("models")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "lag") {
            let stem = path.file_stem().unwrap().to_string_lossy();
            expected_files.push(format!("{stem}.rs"));
        }
    }
    let mut stale = Vec::new();
    for file in &expected_files {
        let fresh = std::fs::read_to_string(out.join(file)).unwrap();
        ensure_file_contents(&snapshot.join(file), &fresh, &mut stale);
    }
    for entry in std::fs::read_dir(&snapshot).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        if !expected_files.contains(&name) {
            if std::env::var_os("UPDATE_GENERATED").is_some() {
                std::fs::remove_file(&path).unwrap();
            } else {
                stale.push(format!("{} has no model in models/", path.display()));
            }
        }
    }
    assert!(
        stale.is_empty(),
        "generated/ is out of date with models/:\n  {}\nrefresh it with `{REFRESH}` and commit the result",
        stale.join("\n  ")
    );
}
