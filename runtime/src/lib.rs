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
    Axis, Component, CoordinateInfo, DEFAULT_RUNNING_SPEED, Declarations, Definition, Derivatives,
    Dimension, Direction, Entry, GroupInfo, InputInfo, Interval, Matrices, MatrixError, MatrixKind,
    Model, ModelInfo, Motion, OutputInfo, ParameterError, ParameterInfo, PlaceInfo, ReportInfo,
    Target, TrackInput,
};
/// Re-exported so generated model code needs no dependency of its own.
pub use nalgebra;
