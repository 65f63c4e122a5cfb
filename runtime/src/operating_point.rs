//! The operating point that every analysis starts from: a model — its parameter values, the
//! running speed V among them — running on a track (its spectrum, the components that enter and
//! how the axles' inputs are related). It builds what depends on both once: the matrices at
//! the model's values, the inputs' delays at V, the subsystems, the track's temporal spectrum at
//! V, and which outputs the components that enter reach. The model is the only source of V, so
//! the creep terms of the matrices, the delays and the spectrum always agree. A model whose
//! places leave one of its flexible bodies is refused here.

use crate::geometry::{GeometryError, InputGeometry};
use crate::model::{Matrices, Model, ModelInfo};
use crate::response::{FrequencyResponse, IfUnstable, Method, ResponseError, Spectra, Sweep};
use crate::spectra::{TemporalSpectrum, Track};
use crate::system::{LinearSystem, SystemError};

/// A model at its running speed on a track, ready to be analysed.
#[derive(Clone, Debug)]
pub struct OperatingPoint {
    model: Model,
    track: Track,
    system: LinearSystem,
    spectrum: TemporalSpectrum,
    silent: Vec<usize>,
}

impl OperatingPoint {
    /// `model` at its running speed on `track`: its matrices assembled and checked, its inputs'
    /// geometry and subsystems found, the track seen at the speed.
    pub fn new(model: Model, track: Track) -> Result<OperatingPoint, SystemError> {
        model.check_places()?;
        let speed = model.speed();
        let system = LinearSystem::new(model.info(), model.matrices(), speed, &track)?;
        // The geometry accepted the speed, so the spectrum does too.
        let spectrum = track
            .at_speed(speed)
            .map_err(|_| GeometryError::BadSpeed { speed })?;
        let silent = system.silent_outputs();
        Ok(OperatingPoint {
            model,
            track,
            system,
            spectrum,
            silent,
        })
    }

    /// The same track with another model (another parameter set, or another speed).
    pub fn with_model(&self, model: Model) -> Result<OperatingPoint, SystemError> {
        OperatingPoint::new(model, self.track)
    }

    pub fn model(&self) -> &Model {
        &self.model
    }

    pub fn info(&self) -> &'static ModelInfo {
        self.model.info()
    }

    /// The running speed V, m/s: the model's.
    pub fn speed(&self) -> f64 {
        self.model.speed()
    }

    pub fn track(&self) -> &Track {
        &self.track
    }

    /// The linear system: matrices, input geometry and subsystems.
    pub fn system(&self) -> &LinearSystem {
        &self.system
    }

    pub fn matrices(&self) -> &Matrices {
        self.system.matrices()
    }

    pub fn geometry(&self) -> &InputGeometry {
        self.system.geometry()
    }

    /// The track's temporal spectrum at the speed.
    pub fn spectrum(&self) -> &TemporalSpectrum {
        &self.spectrum
    }

    /// The outputs that none of the track components that enter reaches (see
    /// [`LinearSystem::silent_outputs`]): their response is exactly zero.
    pub fn silent_outputs(&self) -> &[usize] {
        &self.silent
    }

    /// The names of `outputs`, comma-separated.
    pub fn output_names(&self, outputs: &[usize]) -> Vec<&'static str> {
        let info = self.info();
        outputs.iter().map(|&o| info.outputs[o].name).collect()
    }

    /// The frequency response, its modes found and its stability checked as `if_unstable` says.
    pub fn response(
        &self,
        method: Method,
        if_unstable: IfUnstable,
    ) -> Result<FrequencyResponse, ResponseError> {
        FrequencyResponse::new(&self.system, method, if_unstable)
    }

    /// The output acceleration PSDs of `sweep` on this point's track, (m/s²)²/Hz.
    pub fn acceleration_psd(&self, sweep: &Sweep) -> Result<Spectra, ResponseError> {
        sweep.acceleration_psd(&self.spectrum)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::tests::ONE_MASS;

    #[test]
    fn the_model_is_the_only_source_of_the_speed() {
        let mut model = Model::new(&ONE_MASS);
        model.set_speed(25.0).unwrap();
        let point = OperatingPoint::new(model, Track::default()).unwrap();
        assert_eq!(point.speed(), 25.0);
        assert_eq!(point.geometry().speed(), 25.0);
        assert_eq!(point.spectrum().speed(), 25.0);
        assert_eq!(point.system().speed(), 25.0);
        let mut faster = point.model().clone();
        faster.set_speed(50.0).unwrap();
        let other = point.with_model(faster).unwrap();
        assert_eq!(other.spectrum().speed(), 50.0);
        assert!(point.silent_outputs().is_empty());
    }
}
