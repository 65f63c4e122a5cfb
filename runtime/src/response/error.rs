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
    /// No solve keeps the response's digits: the modal and the Hessenberg solves disagree with
    /// the direct one, and the dynamic stiffness is singular to rounding at a frequency of the
    /// band, since a mode lies so far above the analysed band that the system spans more
    /// decades than double precision holds.
    #[error(
        "the frequency response cannot be computed to working precision: the stiffest mode, at {top_hz:.4e} Hz (mostly `{coordinate}`), lies so far above the analysed band that the dynamic stiffness is singular to rounding there and the modal solve loses its digits; lower that stiffness, or leave the coordinate out of the model"
    )]
    OutOfPrecision { top_hz: f64, coordinate: String },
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
