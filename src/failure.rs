//! Why a command or a study failed, in the two kinds the program's exit code tells apart: bad
//! input (exit code 2), which the user changes, and a failed analysis (exit code 1), which the
//! vehicle or the numerics refuse. Studies, report parts and commands all fail with it; the
//! helpers below say the same failure the same way wherever it happens.

use railride::runtime::bands::CoarseGrid;

/// Why a command failed.
#[derive(Debug)]
pub enum Failure {
    /// The input asks for something that does not exist or is out of range.
    Usage(String),
    /// The analysis itself failed.
    Run(anyhow::Error),
}

impl From<anyhow::Error> for Failure {
    fn from(e: anyhow::Error) -> Failure {
        Failure::Run(e)
    }
}

/// A grid too coarse for the analysis (`place`: "" or "at step … of …: "): bad input, with the
/// `--points` that passes.
pub fn coarse_grid(place: &str, grid: &CoarseGrid) -> Failure {
    Failure::Usage(format!(
        "{place}the frequency grid is too coarse: {}; give --points {} or more (or a narrower --fmin/--fmax)",
        grid.reason, grid.needed
    ))
}

/// The failure of an analysis: `what` failed because of `error`; a vehicle refused for not being
/// stable is told how to analyse it anyway.
pub fn analysis_failure(what: String, error: impl std::fmt::Display, not_stable: bool) -> Failure {
    let hint = if not_stable {
        "; `--allow-unstable` analyses it anyway"
    } else {
        ""
    };
    Failure::Run(anyhow::anyhow!("{what}: {error}{hint}"))
}

/// The usage error of outputs that the track components that enter do not reach, with the
/// option that changes that.
pub fn no_response(error: impl std::fmt::Display) -> Failure {
    Failure::Usage(format!(
        "{error}; add components that reach them (--components)"
    ))
}

/// The places of `model` checked to lie on its flexible bodies: where `--set` moved one off
/// them, bad input that names it.
pub fn check_places(model: &railride::runtime::Model) -> Result<(), Failure> {
    model
        .check_places()
        .map_err(|e| Failure::Usage(format!("the model {}: {e}", model.info().name)))
}
