//! railride's numeric runtime: everything after the generated matrices. It knows no particular
//! model; it works from the generic [`Model`] over each generated module's [`Definition`].

pub mod bands;
pub mod calibrate;
pub mod channels;
pub mod comfort;
pub mod contact;
pub mod critical_speed;
pub mod first_order;
pub mod geometry;
pub mod linalg;
pub mod modal_basis;
pub mod model;
pub mod modes;
pub mod objective;
pub mod operating_point;
pub mod optimise;
mod partition;
pub mod prediction;
pub mod realisation;
pub mod resample;
pub mod response;
pub mod ride;
pub mod sensitivity;
pub mod signal;
pub mod simulate;
pub mod spectra;
pub mod stability;
pub mod subsystem;
pub mod system;
#[cfg(test)]
mod testing;
pub mod units;

pub use model::{
    Axis, BodyGeometry, BodyPlace, Component, CoordinateInfo, DEFAULT_RUNNING_SPEED, Declarations,
    Definition, Derivatives, Dimension, Direction, Entry, GroupInfo, InputInfo, Interval, Matrices,
    MatrixError, MatrixKind, Model, ModelInfo, Motion, OutputInfo, ParameterError, ParameterInfo,
    PlaceInfo, Places, ReportInfo, Target, TrackInput,
};
/// Re-exported so that programs that assemble matrices need no dependency of their own.
pub use nalgebra;
pub use operating_point::OperatingPoint;
pub use system::LinearSystem;
