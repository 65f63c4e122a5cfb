//! railride's numeric runtime: everything after the generated matrices. It knows no particular
//! model; it works from the generic [`Model`] over each generated module's [`Definition`].

pub mod bands;
pub mod calibrate;
pub mod comfort;
pub mod linalg;
pub mod measured;
pub mod model;
pub mod modes;
pub mod realisation;
pub mod response;
pub mod ride;
pub mod sensitivity;
pub mod signal;
pub mod simulate;
pub mod spectra;
#[cfg(test)]
mod testing;

pub use model::{
    Axis, Component, CoordinateInfo, Declarations, Definition, Derivatives, Direction, GroupInfo,
    InputInfo, Interval, Matrices, MatrixError, MatrixKind, Model, ModelInfo, Motion, OutputInfo,
    ParameterData, ParameterError, ParameterInfo, PlaceInfo, ReportInfo, SymbolicEntry, TrackInput,
};
/// Re-exported so generated model code needs no dependency of its own.
pub use nalgebra;
