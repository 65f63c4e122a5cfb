//! Where a model's inputs are and when they see the track: each input's kind and position, its
//! delay behind the foremost input, and the excitations — the independent random profiles that
//! drive the inputs: one per track component (vertical profile, alignment, cross-level, gauge)
//! that enters, or with independent axles one per component and input position. Input k is the
//! sum Σ_c w_kc·z_c of the components (a rail's height is z_v ± z_c/2, see [`TrackInput`]) and,
//! with full coherence, sees at time t what the foremost input saw at t − τ_k,
//! τ_k = (x_lead − x_k)/V (in phase and independent: τ_k = 0).

use std::f64::consts::PI;

use nalgebra::DMatrix;
use num_complex::Complex64;

use crate::model::{Component, Matrices, ModelInfo, TrackInput};
use crate::spectra::{AxleCoherence, ComponentSet, Track};
use crate::subsystem::Subsystem;

/// Why the inputs' geometry cannot be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GeometryError {
    /// The model's inputs, their kinds and their positions do not have the same count.
    #[error("{kinds} input kinds, {positions} input positions and {inputs} inputs")]
    InputCount {
        kinds: usize,
        positions: usize,
        inputs: usize,
    },
    /// An input position is NaN or infinite.
    #[error("position {position} m of input {input} is not a finite number")]
    BadPosition { input: usize, position: f64 },
    /// The speed is not a positive finite number.
    #[error("the speed must be positive and finite, not {speed} m/s")]
    BadSpeed { speed: f64 },
}

/// Input positions closer than this, m, are one place (one axle) for independent axles.
pub const SAME_PLACE: f64 = 1e-9;

/// One independent random profile that drives the model: a track component, and the inputs
/// it reaches with each one's weight w_kc (u_k = Σ_c w_kc·z_c).
#[derive(Clone, Debug, PartialEq)]
pub struct Excitation {
    pub component: Component,
    /// The set of inputs that share the profile: 0 for all of them, or with independent axles
    /// the rank of their position, foremost first.
    pub place: usize,
    /// (input k, w_kc), in input order.
    pub inputs: Vec<(usize, f64)>,
}

/// Where the inputs are and when they see the track: each input's kind and delay τ_k, and the
/// excitations that drive them. With full coherence τ_k = (x_lead − x_k)/V, x_lead the foremost
/// input position; in phase and with independent axles τ_k = 0.
#[derive(Clone, Debug, PartialEq)]
pub struct InputGeometry {
    kinds: Vec<TrackInput>,
    positions: Vec<f64>,
    speed: f64,
    delays: Vec<f64>,
    /// The foremost input, whose position the delays count from (full coherence only).
    lead: Option<usize>,
    excitations: Vec<Excitation>,
}

impl InputGeometry {
    /// The geometry of inputs of the given kinds and longitudinal positions x_k (m, positive
    /// forward) at speed V (m/s), driven by the track `components` related as `coherence` says.
    pub fn new(
        kinds: &[TrackInput],
        positions: &[f64],
        speed: f64,
        components: ComponentSet,
        coherence: AxleCoherence,
    ) -> Result<InputGeometry, GeometryError> {
        if kinds.len() != positions.len() {
            return Err(GeometryError::InputCount {
                kinds: kinds.len(),
                positions: positions.len(),
                inputs: kinds.len(),
            });
        }
        if !(speed > 0.0 && speed.is_finite()) {
            return Err(GeometryError::BadSpeed { speed });
        }
        if let Some((input, &position)) = positions.iter().enumerate().find(|(_, x)| !x.is_finite())
        {
            return Err(GeometryError::BadPosition { input, position });
        }
        let lead = (coherence == AxleCoherence::Full)
            .then(|| {
                (0..positions.len()).fold(None, |best: Option<usize>, k| match best {
                    Some(b) if positions[b] >= positions[k] => Some(b),
                    _ => Some(k),
                })
            })
            .flatten();
        let delays = (0..kinds.len())
            .map(|k| lead.map_or(0.0, |lead| (positions[lead] - positions[k]) / speed))
            .collect();
        // The sets of inputs that share one profile of a component: all of them, or with
        // independent axles those at one position (one axle's wheels), foremost first.
        let sets: Vec<Vec<usize>> = match coherence {
            AxleCoherence::Full | AxleCoherence::InPhase => vec![(0..kinds.len()).collect()],
            AxleCoherence::Independent => {
                // Positions within SAME_PLACE of each other are one place, so that two rails
                // written as different expressions of one axle's position stay one axle.
                let same = |a: f64, b: f64| (a - b).abs() <= SAME_PLACE;
                let mut places: Vec<f64> = Vec::new();
                for &x in positions {
                    if !places.iter().any(|&p| same(p, x)) {
                        places.push(x);
                    }
                }
                places.sort_by(|a, b| b.total_cmp(a));
                places
                    .iter()
                    .map(|&x| {
                        (0..kinds.len())
                            .filter(|&k| same(positions[k], x))
                            .collect()
                    })
                    .collect()
            }
        };
        let mut excitations = Vec::new();
        for (place, set) in sets.iter().enumerate() {
            for component in components.iter() {
                let inputs: Vec<(usize, f64)> = set
                    .iter()
                    .filter_map(|&k| kinds[k].weight(component).map(|w| (k, w)))
                    .collect();
                if !inputs.is_empty() {
                    excitations.push(Excitation {
                        component,
                        place,
                        inputs,
                    });
                }
            }
        }
        Ok(InputGeometry {
            kinds: kinds.to_vec(),
            positions: positions.to_vec(),
            speed,
            delays,
            lead,
            excitations,
        })
    }

    /// The geometry of a model's inputs on `track`: kinds from `info`, positions from
    /// `matrices`, components and coherence from `track`.
    pub fn of(
        info: &ModelInfo,
        matrices: &Matrices,
        speed: f64,
        track: &Track,
    ) -> Result<InputGeometry, GeometryError> {
        let kinds: Vec<TrackInput> = info.inputs.iter().map(|i| i.kind).collect();
        let inputs = matrices.ku.ncols();
        if kinds.len() != inputs || matrices.input_positions.len() != inputs {
            return Err(GeometryError::InputCount {
                kinds: kinds.len(),
                positions: matrices.input_positions.len(),
                inputs,
            });
        }
        InputGeometry::new(
            &kinds,
            &matrices.input_positions,
            speed,
            track.components(),
            track.coherence(),
        )
    }

    /// Each input's kind.
    pub fn kinds(&self) -> &[TrackInput] {
        &self.kinds
    }

    /// Each input's delay τ_k, s.
    pub fn delays(&self) -> &[f64] {
        &self.delays
    }

    /// The speed V, m/s.
    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// The independent profiles that drive the inputs.
    pub fn excitations(&self) -> &[Excitation] {
        &self.excitations
    }

    /// The component of each excitation.
    pub fn components(&self) -> Vec<Component> {
        self.excitations.iter().map(|e| e.component).collect()
    }

    /// The phase factor e^{−iωτ_k} of input k at frequency f (Hz).
    pub fn phase(&self, input: usize, frequency: f64) -> Complex64 {
        Complex64::from_polar(1.0, -2.0 * PI * frequency * self.delays[input])
    }

    /// ∂τ_k/∂p of every delay for a parameter that moves the inputs by ∂x/∂p (m per unit) and
    /// changes the speed by ∂V/∂p: ∂τ_k = (∂x_lead − ∂x_k)/V − τ_k·∂V/V (0 without delays).
    pub fn delay_derivatives(
        &self,
        position_derivatives: &[f64],
        speed_derivative: f64,
    ) -> Vec<f64> {
        (0..self.delays.len())
            .map(|k| match self.lead {
                Some(lead) => {
                    let dx = position_derivatives[lead] - position_derivatives[k];
                    dx / self.speed - self.delays[k] * speed_derivative / self.speed
                }
                None => 0.0,
            })
            .collect()
    }
}

/// The inputs (with their weights) of `excitation` that drive `subsystem`, in groups of one
/// delay τ each: inputs at one place (one axle's two wheels) share a phase, so their weighted
/// columns of Ku and Cu add. A group whose columns add to exactly zero in the subsystem is left
/// out: the vertical profile under both rails of an axle lifts it but does not roll it, so it
/// does not drive the roll–sway subsystem, which the rail inputs reach.
pub(crate) fn columns_by_delay(
    subsystem: &Subsystem,
    geometry: &InputGeometry,
    excitation: &Excitation,
) -> Vec<(f64, Vec<(usize, f64)>)> {
    let mut columns: Vec<(f64, Vec<(usize, f64)>)> = Vec::new();
    for &(k, w) in &excitation.inputs {
        if !subsystem.inputs.contains(&k) {
            continue;
        }
        let tau = geometry.delays()[k];
        match columns.iter_mut().find(|(d, _)| *d == tau) {
            Some((_, inputs)) => inputs.push((k, w)),
            None => columns.push((tau, vec![(k, w)])),
        }
    }
    let (ku, cu) = (&subsystem.matrices.ku, &subsystem.matrices.cu);
    columns.retain(|(_, inputs)| {
        (0..ku.nrows()).any(|i| {
            let sum = |m: &DMatrix<f64>| inputs.iter().map(|&(k, w)| w * m[(i, k)]).sum::<f64>();
            sum(ku) != 0.0 || sum(cu) != 0.0
        })
    });
    columns
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectra::TrackSpectrum;
    use TrackInput::{Lateral, Vertical, VerticalLeft, VerticalRight};

    /// FRA class 5: all four components.
    fn fra5() -> Track {
        Track::from("fra:5".parse::<TrackSpectrum>().unwrap())
    }

    #[test]
    fn delays_and_excitations_follow_the_coherence() {
        let speed = 36.0;
        let kinds = [
            VerticalLeft,
            VerticalRight,
            VerticalLeft,
            VerticalRight,
            Lateral,
            Lateral,
        ];
        let positions = [9.0, 9.0, -9.0, -9.0, 9.0, -9.0];
        let all = fra5().components();
        let geometry =
            |coherence| InputGeometry::new(&kinds, &positions, speed, all, coherence).unwrap();
        let full = geometry(AxleCoherence::Full);
        assert_eq!(full.delays(), &[0.0, 0.0, 0.5, 0.5, 0.0, 0.5]);
        let expected = Complex64::from_polar(1.0, -2.0 * PI * 0.4 * 0.5);
        assert!((full.phase(3, 0.4) - expected).norm() < 1e-15);
        let excitation = |component, place, inputs: &[(usize, f64)]| Excitation {
            component,
            place,
            inputs: inputs.to_vec(),
        };
        use Component::{Alignment, CrossLevel};
        // z_L = z_v + z_c/2, z_R = z_v − z_c/2; the alignment under both rails; no gauge input.
        assert_eq!(
            full.excitations(),
            &[
                excitation(
                    Component::Vertical,
                    0,
                    &[(0, 1.0), (1, 1.0), (2, 1.0), (3, 1.0)]
                ),
                excitation(Alignment, 0, &[(4, 1.0), (5, 1.0)]),
                excitation(CrossLevel, 0, &[(0, 0.5), (1, -0.5), (2, 0.5), (3, -0.5)]),
            ]
        );
        let in_phase = geometry(AxleCoherence::InPhase);
        assert_eq!(in_phase.delays(), &[0.0; 6]);
        assert_eq!(in_phase.excitations(), full.excitations());
        // Independent axles: one profile per component and position, the foremost first.
        let independent = geometry(AxleCoherence::Independent);
        assert_eq!(independent.delays(), &[0.0; 6]);
        assert_eq!(
            independent.excitations(),
            &[
                excitation(Component::Vertical, 0, &[(0, 1.0), (1, 1.0)]),
                excitation(Alignment, 0, &[(4, 1.0)]),
                excitation(CrossLevel, 0, &[(0, 0.5), (1, -0.5)]),
                excitation(Component::Vertical, 1, &[(2, 1.0), (3, 1.0)]),
                excitation(Alignment, 1, &[(5, 1.0)]),
                excitation(CrossLevel, 1, &[(2, 0.5), (3, -0.5)]),
            ]
        );
        // Without cross-level in the track, no cross-level excitation.
        let profile = ComponentSet::of([Component::Vertical, Component::Alignment]);
        let without =
            InputGeometry::new(&kinds, &positions, speed, profile, AxleCoherence::Full).unwrap();
        assert_eq!(without.excitations(), &full.excitations()[..2]);
        // Moving the rear inputs back by 1 m per unit delays them by 1/V more; a faster run
        // shortens every delay in proportion; without delays nothing moves.
        let back = [0.0, 0.0, -1.0, -1.0, 0.0, -1.0];
        let d = full.delay_derivatives(&back, 0.0);
        let late = 1.0 / speed;
        assert_eq!(d, vec![0.0, 0.0, late, late, 0.0, late]);
        let d = full.delay_derivatives(&[0.0; 6], 1.0);
        assert!((d[2] + 0.5 / speed).abs() < 1e-15);
        assert_eq!(in_phase.delay_derivatives(&back, 1.0), vec![0.0; 6]);
        let coherence = AxleCoherence::Full;
        assert!(matches!(
            InputGeometry::new(&[Vertical], &[0.0], 0.0, all, coherence),
            Err(GeometryError::BadSpeed { .. })
        ));
        assert!(matches!(
            InputGeometry::new(&[Vertical], &[0.0, 1.0], 1.0, all, coherence),
            Err(GeometryError::InputCount { .. })
        ));
        assert!(matches!(
            InputGeometry::new(&[Vertical], &[f64::NAN], 1.0, all, coherence),
            Err(GeometryError::BadPosition { input: 0, .. })
        ));
    }
}
