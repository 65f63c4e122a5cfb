//! Running the `railride` program as a user does, for the integration tests: its output, its
//! JSON, and the checks that bad input is a one-line error with exit code 2 and a failed
//! analysis one with exit code 1.

#![allow(dead_code)]

use std::path::PathBuf;
use std::process::{Command, Output};

pub fn railride(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_railride"))
        .args(args)
        .output()
        .unwrap()
}

/// Standard output of a run that must succeed.
pub fn stdout(args: &[&str]) -> String {
    let out = railride(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// The JSON object of a run that must succeed.
pub fn json(args: &[&str]) -> serde_json::Value {
    serde_json::from_str(&stdout(args)).unwrap()
}

/// Asserts that the run fails with exit code 2 (bad input) and a one-line message, and returns
/// the message.
pub fn usage_error(args: &[&str]) -> String {
    failure(args, 2)
}

/// Asserts that the run fails with exit code 1 (a failed analysis) and a one-line message, and
/// returns the message.
pub fn run_error(args: &[&str]) -> String {
    failure(args, 1)
}

fn failure(args: &[&str], code: i32) -> String {
    let out = railride(args);
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(code), "{args:?}: {err}");
    assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
    assert!(
        err.contains("error") && !err.contains("panicked"),
        "{args:?}: {err}"
    );
    err
}

/// A fresh folder for a test's files, named after the test and this process.
pub fn scratch_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("railride-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// The coach's own record: a minute of `simulate` at 100 Hz, written under `dir`/run; its
/// acceleration.csv.
pub fn simulated_record(dir: &std::path::Path) -> PathBuf {
    let run = dir.join("run");
    stdout(&[
        "simulate",
        "--duration",
        "60",
        "--rate",
        "100",
        "--out",
        run.to_str().unwrap(),
    ]);
    run.join("acceleration.csv")
}
