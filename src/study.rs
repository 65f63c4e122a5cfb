//! The studies: one function per analysis, from typed inputs (a model, an operating point,
//! frequencies, a scan of speeds, a measured record, …) to its report, a struct that is its
//! JSON (`Serialize`), its text (`Display`) and its files ([`crate::deliver::Report`]). A
//! command parses its options into those inputs and calls one; the HTML report calls several
//! with the same typed values and reads their fields. A study calls another as a function
//! (the optimisation gives the ride at its optimum), never through a command line.

pub mod compare;
pub mod critical_speed;
pub mod fit;
pub mod measured;
pub mod modes;
pub mod optimise;
pub mod ride;
pub mod sensitivity;
pub mod simulate;

use railride::runtime::calibrate::MeasuredSpectra;

/// How many log-spaced frequencies an analysis takes unless it is told otherwise: enough to
/// resolve the car body's and the bogies' resonances over 0.5–100 Hz (the ride checks it).
pub const POINTS: usize = 2000;

/// A measured record as the comparison and the fit take it: the file it was read from, its
/// channels matched to outputs (in the order of the spectra's outputs) and their Welch spectra
/// in the band compared.
pub struct Measured {
    pub file: String,
    pub channels: Vec<String>,
    pub spectra: MeasuredSpectra,
}
