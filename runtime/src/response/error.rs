//! Why a frequency response could not be computed: the system, a frequency, a singular dynamic
//! stiffness, a failed decomposition, a vehicle that is not stable, a track PSD out of range.

use crate::model::Component;
use crate::modes::{self, Mode, ModeError};
use crate::system::SystemError;

/// Why a response could not be computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ResponseError {
    /// The system could not be made (its matrices, mass matrix or input geometry).
    #[error(transparent)]
    System(#[from] SystemError),
    /// A frequency is NaN or infinite.
    #[error("frequency {frequency} Hz is not a finite number")]
    BadFrequency { frequency: f64 },
    /// The dynamic stiffness K − ω²M + iωC is singular: the frequency is an undamped resonance,
    /// or ω = 0 with a rigid-body mode.
    #[error(
        "the system is singular at {frequency} Hz (an undamped resonance or a rigid-body mode)"
    )]
    Singular { frequency: f64 },
    /// The first-order eigen-decomposition failed.
    #[error("eigen-decomposition of the first-order system: {0}")]
    Eigen(#[from] ModeError),
    /// The model has an unstable or a marginal mode, so no steady-state response exists.
    #[error("{}", modes::not_stable(*.speed, .mode, .name))]
    NotStable {
        /// m/s.
        speed: f64,
        /// The least-damped mode, in the model's coordinates.
        mode: Box<Mode>,
        /// Its name ("car body bounce").
        name: String,
    },
    /// A track PSD value is negative or not finite.
    #[error("the {component} track PSD at {frequency} Hz is {value}, not a non-negative number")]
    BadPsd {
        component: Component,
        frequency: f64,
        value: f64,
    },
}

impl ResponseError {
    /// Whether the model was refused for not being stable.
    pub fn is_not_stable(&self) -> bool {
        matches!(self, ResponseError::NotStable { .. })
    }
}
