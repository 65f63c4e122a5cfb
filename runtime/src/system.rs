//! A vehicle's linear system at one speed on one track: its checked matrices, its inputs'
//! geometry (kinds, delays, excitations) and its partition into the subsystems that M, C and K
//! couple — what the frequency-response engine solves. An [`crate::OperatingPoint`] builds one
//! from a model; a system assembled by hand (a train built from one coach's matrices) is made
//! with [`LinearSystem::new`].

use crate::first_order::check_mass;
use crate::geometry::{GeometryError, InputGeometry, columns_by_delay};
use crate::model::{Matrices, MatrixError, ModelInfo};
use std::sync::OnceLock;

use crate::linalg::Eigen;
use crate::modes::{Mode, ModeError, modes_of, sorted, state_eigen};
use crate::spectra::Track;
use crate::subsystem::{Subsystem, subsystems};

/// Why a linear system cannot be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SystemError {
    /// A matrix has the wrong shape or an entry that is not finite.
    #[error("{0}")]
    Matrix(String, #[source] MatrixError),
    /// The mass matrix is singular (the coordinate named).
    #[error(transparent)]
    Mass(#[from] ModeError),
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    /// A place beyond the ends of a flexible body.
    #[error(transparent)]
    Places(#[from] crate::model::OutsideBody),
}

/// The linear system M·q̈ + C·q̇ + K·q = Ku·u + Cu·u̇, y = Co·q of a vehicle at speed V on a
/// track: matrices, input geometry and subsystems, with the names of the model's coordinates,
/// inputs and outputs, and each subsystem's eigen-decomposition once it is asked for, so that
/// the modes of a report and its frequency response share one.
#[derive(Clone, Debug)]
pub struct LinearSystem {
    info: ModelInfo,
    matrices: Matrices,
    geometry: InputGeometry,
    subsystems: Vec<Subsystem>,
    /// The eigen-decomposition of each subsystem's state matrix, made on first use.
    decompositions: Vec<OnceLock<Result<Eigen, ModeError>>>,
}

/// Two systems are equal when their matrices, geometry and names are, decomposed yet or not.
impl PartialEq for LinearSystem {
    fn eq(&self, other: &LinearSystem) -> bool {
        self.info == other.info
            && self.matrices == other.matrices
            && self.geometry == other.geometry
            && self.subsystems == other.subsystems
    }
}

impl LinearSystem {
    /// The system of `matrices` (named by `info`) at speed V (m/s) on `track`: the matrices'
    /// shapes and entries checked, the mass matrix found invertible, the inputs' geometry made
    /// and the subsystems found.
    pub fn new(
        info: &ModelInfo,
        matrices: Matrices,
        speed: f64,
        track: &Track,
    ) -> Result<LinearSystem, SystemError> {
        matrices
            .check()
            .map_err(|e| SystemError::Matrix(e.describe(info), e))?;
        check_mass(&matrices).map_err(|e| ModeError::from(e).named(info))?;
        let geometry = InputGeometry::of(info, &matrices, speed, track)?;
        let subsystems = subsystems(&matrices);
        Ok(LinearSystem {
            info: info.clone(),
            decompositions: subsystems.iter().map(|_| OnceLock::new()).collect(),
            subsystems,
            matrices,
            geometry,
        })
    }

    /// The modes of the system, as [`crate::modes::modes`] finds them, from the decompositions it
    /// keeps: its frequency response shares them.
    pub fn modes(&self) -> Result<Vec<Mode>, ModeError> {
        let n = self.matrices.m.nrows();
        let mut modes = Vec::new();
        for (index, subsystem) in self.subsystems.iter().enumerate() {
            let eigen = self.decomposition(index)?;
            modes.extend(
                modes_of(eigen, &subsystem.matrices)?
                    .into_iter()
                    .map(|m| m.embedded(&subsystem.coordinates, n)),
            );
        }
        Ok(sorted(modes))
    }

    /// The eigen-decomposition of the state matrix of subsystem `index` (of
    /// [`LinearSystem::subsystems`]), made on first use and kept (the mass was found
    /// invertible when the system was made, so only a decomposition that does not converge
    /// fails).
    pub fn decomposition(&self, index: usize) -> Result<&Eigen, ModeError> {
        self.decompositions[index]
            .get_or_init(|| state_eigen(&self.subsystems[index].matrices))
            .as_ref()
            .map_err(Clone::clone)
    }

    /// The names of the model's coordinates, inputs and outputs.
    pub fn info(&self) -> &ModelInfo {
        &self.info
    }

    pub fn matrices(&self) -> &Matrices {
        &self.matrices
    }

    pub fn geometry(&self) -> &InputGeometry {
        &self.geometry
    }

    /// The subsystems, in the order of their smallest coordinate.
    pub fn subsystems(&self) -> &[Subsystem] {
        &self.subsystems
    }

    /// The speed V, m/s.
    pub fn speed(&self) -> f64 {
        self.geometry.speed()
    }

    /// The outputs that no excitation of the track reaches: every subsystem they see is driven
    /// by none of the components that enter (or by inputs that cancel in it, as the vertical
    /// profile under both rails cancels in the roll of an axle). Their response is exactly zero.
    pub fn silent_outputs(&self) -> Vec<usize> {
        let mut reached = vec![false; self.matrices.co.nrows()];
        for subsystem in &self.subsystems {
            let driven = self
                .geometry
                .excitations()
                .iter()
                .any(|e| !columns_by_delay(subsystem, &self.geometry, e).is_empty());
            if driven {
                subsystem.outputs.iter().for_each(|&o| reached[o] = true);
            }
        }
        (0..reached.len()).filter(|&o| !reached[o]).collect()
    }
}
