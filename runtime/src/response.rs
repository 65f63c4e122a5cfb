//! The frequency-response engine: the complex responses of a model's outputs to the track, by
//! modal superposition or by a solve per frequency, sharing one input geometry. Every
//! analysis that needs a steady-state spectrum (ride, sensitivity) goes through [`sweep`].
//!
//! The track drives the inputs through independent random profiles, the excitations e: one per
//! track component c(e) (vertical profile, alignment, cross-level, gauge) that enters, or with
//! independent axles one per component and input position. Input k is the sum Σ_c w_kc·z_c of
//! the components (a rail's height is z_v ± z_c/2, see [`TrackInput`]) and, with full coherence,
//! sees at time t what the foremost input saw at t − τ_k, τ_k = (x_lead − x_k)/V (in phase and
//! independent: τ_k = 0). So the output displacement PSD is
//! S_o(f) = Σ_e S_c(e)(f)·|y_oe(f)|², with y_oe the output's complex response to a unit profile
//! of excitation e: y_e = Co·D⁻¹·F_e, D = K − ω²M + iωC,
//! F_e = Σ_{k∈e} w_kc·(Ku_k + iωCu_k)·e^{−iωτ_k}.
//!
//! Coordinates that no entry of M, C or K couples (a symmetric vehicle's vertical and lateral
//! motions) form separate subsystems, solved separately and added: exact, and cheaper. A
//! subsystem is solved by modal superposition of its first-order system, one eigen-decomposition
//! and then O(modes·(inputs + outputs)) per frequency, or, where its eigenvectors are
//! ill-conditioned or inexact, on the Hessenberg form of its state matrix, O(n²) per frequency.
//!
//! Frequencies are in Hz (ω = 2πf in rad/s), positions in m, speeds in m/s, delays in s, and
//! one-sided PSDs in m²/Hz (acceleration PSD in (m/s²)²/Hz).

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use crate::linalg::{self, ComplexLu};
use crate::model::{Component, Matrices, MatrixError, ModelInfo, TrackInput};
use crate::modes::{self, Mode, ModeError, Stability};
use crate::spectra::{AxleCoherence, ComponentSet, TemporalSpectrum, Track};

/// A modal basis is refused when the 1-norm condition number ‖Φ‖₁·‖Φ⁻¹‖₁ of its eigenvectors
/// exceeds this, because the modal result would lose about log₁₀ of it in significant digits (a
/// nearly defective state matrix, e.g. a critically damped mode); the solve on the Hessenberg
/// form is used then.
pub const MAX_EIGENVECTOR_CONDITION: f64 = 1e8;

/// A modal basis is refused when the relative residual of its eigen-decomposition exceeds this.
pub const MAX_EIGEN_RESIDUAL: f64 = 1e-8;

/// Why a response could not be computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ResponseError {
    /// A matrix has the wrong shape or an entry that is not finite.
    #[error(transparent)]
    Matrix(#[from] MatrixError),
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
    /// The model's inputs, their kinds and their positions do not have the same count.
    #[error("{kinds} input kinds, {positions} input positions and {inputs} inputs")]
    InputCount {
        kinds: usize,
        positions: usize,
        inputs: usize,
    },
    /// The input geometry was made for other input positions than the model's.
    #[error("the input geometry was made for other input positions than the model's")]
    OtherGeometry,
    /// An input position is NaN or infinite.
    #[error("position {position} m of input {input} is not a finite number")]
    BadPosition { input: usize, position: f64 },
    /// The speed is not a positive finite number.
    #[error("the speed must be positive and finite, not {speed} m/s")]
    BadSpeed { speed: f64 },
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

    /// This error with the coordinate of a singular mass matrix named from `info`.
    pub fn named(self, info: &ModelInfo) -> ResponseError {
        match self {
            ResponseError::Eigen(e) => ResponseError::Eigen(e.named(info)),
            other => other,
        }
    }
}

/// The checks before any subsystem is solved: shapes and finite entries, and a mass matrix
/// that can be inverted, so that a singular one is reported at the model's coordinate.
fn check_model(matrices: &Matrices) -> Result<usize, ResponseError> {
    let (_, _, outputs) = matrices.check()?;
    modes::mass_lu(&matrices.m)?;
    Ok(outputs)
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
    ) -> Result<InputGeometry, ResponseError> {
        if kinds.len() != positions.len() {
            return Err(ResponseError::InputCount {
                kinds: kinds.len(),
                positions: positions.len(),
                inputs: kinds.len(),
            });
        }
        if !(speed > 0.0 && speed.is_finite()) {
            return Err(ResponseError::BadSpeed { speed });
        }
        if let Some((input, &position)) = positions.iter().enumerate().find(|(_, x)| !x.is_finite())
        {
            return Err(ResponseError::BadPosition { input, position });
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
                    .filter_map(|&k| {
                        kinds[k]
                            .components()
                            .iter()
                            .find(|(c, _)| *c == component)
                            .map(|&(_, w)| (k, w))
                    })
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
    ) -> Result<InputGeometry, ResponseError> {
        let kinds: Vec<TrackInput> = info.inputs.iter().map(|i| i.kind).collect();
        let inputs = matrices.ku.ncols();
        if kinds.len() != inputs || matrices.input_positions.len() != inputs {
            return Err(ResponseError::InputCount {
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

/// The complex responses y_oe(f) of every output o to a unit-PSD profile of each excitation e
/// (see [`InputGeometry::excitations`]), at a list of frequencies, so that
/// S_o(f) = Σ_e S_c(e)(f)·|y_oe(f)|². The responses of decoupled subsystems add before the
/// magnitude is taken, since the same profiles drive them all.
#[derive(Clone, Debug, PartialEq)]
pub struct Responses {
    frequencies: usize,
    outputs: usize,
    /// The component of each excitation.
    components: Vec<Component>,
    /// Re and Im of y, indexed [(e·outputs + o)·frequencies + i].
    re: Vec<f64>,
    im: Vec<f64>,
}

impl Responses {
    fn zeros(components: Vec<Component>, frequencies: usize, outputs: usize) -> Responses {
        let len = components.len() * outputs * frequencies;
        Responses {
            frequencies,
            outputs,
            components,
            re: vec![0.0; len],
            im: vec![0.0; len],
        }
    }

    fn at(&self, excitation: usize, output: usize, frequency: usize) -> usize {
        (excitation * self.outputs + output) * self.frequencies + frequency
    }

    fn add(&mut self, other: &Responses) {
        for (a, b) in self.re.iter_mut().zip(&other.re) {
            *a += b;
        }
        for (a, b) in self.im.iter_mut().zip(&other.im) {
            *a += b;
        }
    }

    /// The number of frequencies.
    pub fn frequencies(&self) -> usize {
        self.frequencies
    }

    /// The number of outputs.
    pub fn outputs(&self) -> usize {
        self.outputs
    }

    /// The component of each excitation, in excitation order.
    pub fn components(&self) -> &[Component] {
        &self.components
    }

    /// y_oe of excitation e and output o at frequency index i.
    pub fn value(&self, excitation: usize, output: usize, frequency: usize) -> Complex64 {
        let at = self.at(excitation, output, frequency);
        Complex64::new(self.re[at], self.im[at])
    }
}

/// One-sided PSDs of the outputs at a list of frequencies, output by output.
#[derive(Clone, Debug, PartialEq)]
pub struct Spectra {
    /// The frequencies, Hz.
    pub frequencies: Vec<f64>,
    outputs: usize,
    /// values[o·frequencies + i]: output o at frequency i.
    values: Vec<f64>,
}

impl Spectra {
    /// The PSD of output `o` at every frequency (m²/Hz for displacement, (m/s²)²/Hz for
    /// acceleration).
    pub fn output(&self, o: usize) -> &[f64] {
        let nf = self.frequencies.len();
        &self.values[o * nf..(o + 1) * nf]
    }

    /// The number of outputs.
    pub fn outputs(&self) -> usize {
        self.outputs
    }

    /// The acceleration PSD (2πf)⁴·S of a displacement PSD S.
    pub fn acceleration(&self) -> Spectra {
        let nf = self.frequencies.len();
        let mut values = self.values.clone();
        for chunk in values.chunks_mut(nf.max(1)) {
            for (v, &f) in chunk.iter_mut().zip(&self.frequencies) {
                *v *= acceleration_factor(f);
            }
        }
        Spectra {
            frequencies: self.frequencies.clone(),
            outputs: self.outputs,
            values,
        }
    }

    /// The spectra at the frequencies of indices `range`.
    pub fn select(&self, range: std::ops::Range<usize>) -> Spectra {
        let nf = self.frequencies.len();
        let values = (0..self.outputs)
            .flat_map(|o| {
                self.values[o * nf + range.start..o * nf + range.end]
                    .iter()
                    .copied()
            })
            .collect();
        Spectra {
            frequencies: self.frequencies[range].to_vec(),
            outputs: self.outputs,
            values,
        }
    }
}

/// (2πf)⁴, the factor from a displacement PSD to an acceleration PSD.
pub fn acceleration_factor(frequency: f64) -> f64 {
    (2.0 * PI * frequency).powi(4)
}

/// A set of coordinates that M, C and K couple, with the inputs that drive it and the outputs
/// that see it: the model's matrices restricted to its rows and columns (all inputs and outputs
/// kept, so indices stay the model's).
#[derive(Clone, Debug, PartialEq)]
pub struct Subsystem {
    /// The model's coordinates in the subsystem, ascending.
    pub coordinates: Vec<usize>,
    pub inputs: Vec<usize>,
    pub outputs: Vec<usize>,
    pub matrices: Matrices,
}

impl Subsystem {
    /// Whether an input drives it and an output sees it, so that it adds to the responses.
    pub fn is_driven(&self) -> bool {
        !self.inputs.is_empty() && !self.outputs.is_empty()
    }
}

/// Every subsystem of a model, driven or not; the responses of the driven ones add up to the
/// model's, and the modes of all of them are the model's.
pub fn subsystems(matrices: &Matrices) -> Vec<Subsystem> {
    let (r, o) = (matrices.ku.ncols(), matrices.co.nrows());
    let all_inputs: Vec<usize> = (0..r).collect();
    let all_outputs: Vec<usize> = (0..o).collect();
    coupled_sets(matrices)
        .into_iter()
        .map(|coords| {
            let inputs: Vec<usize> = (0..r)
                .filter(|&k| {
                    coords
                        .iter()
                        .any(|&i| matrices.ku[(i, k)] != 0.0 || matrices.cu[(i, k)] != 0.0)
                })
                .collect();
            let outputs: Vec<usize> = (0..o)
                .filter(|&y| coords.iter().any(|&i| matrices.co[(y, i)] != 0.0))
                .collect();
            Subsystem {
                inputs,
                outputs,
                matrices: Matrices {
                    m: matrices.m.select_rows(&coords).select_columns(&coords),
                    c: matrices.c.select_rows(&coords).select_columns(&coords),
                    k: matrices.k.select_rows(&coords).select_columns(&coords),
                    ku: matrices.ku.select_rows(&coords).select_columns(&all_inputs),
                    cu: matrices.cu.select_rows(&coords).select_columns(&all_inputs),
                    static_load: DVector::zeros(coords.len()),
                    co: matrices
                        .co
                        .select_rows(&all_outputs)
                        .select_columns(&coords),
                    input_positions: matrices.input_positions.clone(),
                },
                coordinates: coords,
            }
        })
        .collect()
}

/// The sets of coordinates that M, C and K couple (connected components of their sparsity
/// pattern), each sorted, in order of their smallest coordinate.
fn coupled_sets(matrices: &Matrices) -> Vec<Vec<usize>> {
    let n = matrices.m.nrows();
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for i in 0..n {
        for j in 0..n {
            let coupled = [&matrices.m, &matrices.c, &matrices.k]
                .iter()
                .any(|a| a[(i, j)] != 0.0);
            if i != j && coupled {
                let (a, b) = (root(&mut parent, i), root(&mut parent, j));
                parent[a.max(b)] = a.min(b);
            }
        }
    }
    let mut sets: Vec<Vec<usize>> = Vec::new();
    let mut index_of_root = vec![usize::MAX; n];
    for i in 0..n {
        let r = root(&mut parent, i);
        if index_of_root[r] == usize::MAX {
            index_of_root[r] = sets.len();
            sets.push(Vec::new());
        }
        sets[index_of_root[r]].push(i);
    }
    sets
}

/// What a sweep does with a model that is not stable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IfUnstable {
    /// Fail with [`ResponseError::NotStable`] before computing any response: a model with an
    /// unstable or a marginal mode has no steady-state response to a random track.
    Fail,
    /// Compute the responses anyway (the frequency-response function still exists off the
    /// resonances); [`Sweep::stability`] tells what they are.
    Proceed,
}

/// A model's frequency response at one speed, ready to be evaluated at any frequencies: the
/// modes of every subsystem found and checked, and each driven one decomposed (into its modal
/// basis, or its Hessenberg form) once.
#[derive(Clone, Debug)]
pub struct FrequencyResponse {
    geometry: InputGeometry,
    outputs: usize,
    least_damped: Option<Mode>,
    solvers: Vec<Solver>,
}

/// One subsystem and how its responses are found.
#[derive(Clone, Debug)]
enum Solver {
    /// Swept before at the same frequencies and speed, with the same matrices.
    Known(Part),
    New {
        subsystem: Subsystem,
        /// In the model's coordinates.
        least_damped: Option<Mode>,
        resonances: Vec<(f64, f64)>,
        solve: Solve,
    },
}

/// How the responses of one new subsystem are computed.
#[derive(Clone, Debug)]
enum Solve {
    /// Not driven: no response.
    Nothing,
    Modal(ModalSweep),
    /// The modal basis was refused: the solve on the Hessenberg form.
    Hessenberg(HessenbergSweep),
    /// [`Method::Direct`]: a dense LU at every frequency.
    Direct,
}

impl Solver {
    /// Finds the subsystem's modes and prepares the solve of a driven one by `method`.
    fn new(
        subsystem: Subsystem,
        n: usize,
        geometry: &InputGeometry,
        method: Method,
    ) -> Result<Solver, ResponseError> {
        let eigen = modes::state_eigen(&subsystem.matrices)?;
        let all = modes::modes_of(&eigen, &subsystem.matrices.m);
        let least_damped =
            modes::least_damped(&all).map(|m| m.clone().embedded(&subsystem.coordinates, n));
        let resonances = if subsystem.is_driven() {
            all.iter()
                .filter(|m| m.damping_ratio < 1.0 && !m.is_aperiodic())
                .map(|m| (m.natural_frequency, m.damping_ratio))
                .collect()
        } else {
            Vec::new()
        };
        let solve = match method {
            _ if !subsystem.is_driven() => Solve::Nothing,
            Method::Direct => Solve::Direct,
            Method::Hessenberg => Solve::Hessenberg(HessenbergSweep::new(&subsystem, geometry)?),
            Method::Auto => match ModalSweep::new(&subsystem, geometry, &eigen)? {
                Some(modal) => Solve::Modal(modal),
                None => Solve::Hessenberg(HessenbergSweep::new(&subsystem, geometry)?),
            },
        };
        Ok(Solver::New {
            subsystem,
            least_damped,
            resonances,
            solve,
        })
    }

    fn least_damped(&self) -> Option<&Mode> {
        match self {
            Solver::Known(part) => part.least_damped.as_ref(),
            Solver::New { least_damped, .. } => least_damped.as_ref(),
        }
    }

    fn part(
        &self,
        geometry: &InputGeometry,
        frequencies: &[f64],
        outputs: usize,
    ) -> Result<Part, ResponseError> {
        let (subsystem, least_damped, resonances, solve) = match self {
            Solver::Known(part) => return Ok(part.clone()),
            Solver::New {
                subsystem,
                least_damped,
                resonances,
                solve,
            } => (subsystem, least_damped, resonances, solve),
        };
        let responses = match solve {
            Solve::Nothing => None,
            Solve::Modal(m) => Some(m.responses(geometry, frequencies, outputs)),
            Solve::Hessenberg(h) => Some(h.responses(geometry, frequencies, outputs)?),
            Solve::Direct => Some(direct_responses(
                &subsystem.matrices,
                geometry,
                frequencies,
                outputs,
            )?),
        };
        Ok(Part {
            geometry: geometry.clone(),
            modal: matches!(solve, Solve::Modal(_)),
            subsystem: subsystem.clone(),
            least_damped: least_damped.clone(),
            resonances: resonances.clone(),
            responses,
        })
    }
}

fn check_frequencies(frequencies: &[f64]) -> Result<(), ResponseError> {
    match frequencies.iter().find(|f| !f.is_finite()) {
        Some(&frequency) => Err(ResponseError::BadFrequency { frequency }),
        None => Ok(()),
    }
}

impl FrequencyResponse {
    /// Splits the model (`info`, `matrices`) with its inputs' `geometry` (speed, track
    /// components, coherence; see [`InputGeometry::of`]) into subsystems, finds the modes of
    /// each, checks the model's stability as `if_unstable` says, and prepares each driven
    /// subsystem by `method`.
    pub fn new(
        info: &ModelInfo,
        matrices: &Matrices,
        geometry: &InputGeometry,
        method: Method,
        if_unstable: IfUnstable,
    ) -> Result<FrequencyResponse, ResponseError> {
        Self::reusing(info, matrices, geometry, method, if_unstable, &[])
    }

    /// [`FrequencyResponse::new`], taking every subsystem equal (in matrices and geometry) to
    /// the one of a part of `known` from there.
    fn reusing(
        info: &ModelInfo,
        matrices: &Matrices,
        geometry: &InputGeometry,
        method: Method,
        if_unstable: IfUnstable,
        known: &[Part],
    ) -> Result<FrequencyResponse, ResponseError> {
        let outputs = check_model(matrices)?;
        if geometry.kinds().len() != matrices.ku.ncols() || info.inputs.len() != matrices.ku.ncols()
        {
            return Err(ResponseError::InputCount {
                kinds: info.inputs.len(),
                positions: geometry.positions.len(),
                inputs: matrices.ku.ncols(),
            });
        }
        if geometry.positions != matrices.input_positions {
            return Err(ResponseError::OtherGeometry);
        }
        let speed = geometry.speed();
        let n = matrices.m.nrows();
        let solvers: Vec<Solver> = subsystems(matrices)
            .into_iter()
            .map(|subsystem| {
                match known
                    .iter()
                    .find(|p| p.subsystem == subsystem && p.geometry == *geometry)
                {
                    Some(part) => Ok(Solver::Known(part.clone())),
                    None => Solver::new(subsystem, n, geometry, method),
                }
            })
            .collect::<Result<_, _>>()?;
        let least_damped = modes::least_damped(solvers.iter().filter_map(Solver::least_damped));
        if let Some(mode) = least_damped
            && if_unstable == IfUnstable::Fail
            && mode.stability != Stability::Stable
        {
            return Err(ResponseError::NotStable {
                speed,
                name: mode.name(info),
                mode: Box::new(mode.clone()),
            });
        }
        Ok(FrequencyResponse {
            least_damped: least_damped.cloned(),
            geometry: geometry.clone(),
            outputs,
            solvers,
        })
    }

    /// Whether every driven subsystem is solved by modal superposition.
    pub fn is_modal(&self) -> bool {
        self.solvers.iter().all(|s| match s {
            Solver::Known(part) => part.modal || part.responses.is_none(),
            Solver::New { solve, .. } => matches!(solve, Solve::Modal(_) | Solve::Nothing),
        })
    }

    /// The model's least-damped mode (see [`modes::least_damped`]).
    pub fn least_damped(&self) -> Option<&Mode> {
        self.least_damped.as_ref()
    }

    /// The responses at `frequencies` (Hz).
    pub fn sweep(&self, frequencies: &[f64]) -> Result<Sweep, ResponseError> {
        check_frequencies(frequencies)?;
        let parts = self
            .solvers
            .iter()
            .map(|s| s.part(&self.geometry, frequencies, self.outputs))
            .collect::<Result<_, _>>()?;
        Ok(Sweep {
            frequencies: frequencies.to_vec(),
            outputs: self.outputs,
            components: self.geometry.components(),
            least_damped: self.least_damped.clone(),
            parts,
        })
    }
}

/// How a subsystem is solved.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Modal superposition, or the solve on the Hessenberg form where the modal basis is
    /// refused (ill-conditioned or inexact).
    Auto,
    /// The solve on the Hessenberg form of the state matrix at every frequency, O(n²) each.
    Hessenberg,
    /// A dense complex LU of K − ω²M + iωC at every frequency, O(n³) each (the reference, and
    /// the benchmarks' baseline).
    Direct,
}

/// The responses of a model over a list of frequencies, subsystem by subsystem, and its
/// least-damped mode.
#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    frequencies: Vec<f64>,
    outputs: usize,
    /// The component of each excitation.
    components: Vec<Component>,
    least_damped: Option<Mode>,
    parts: Vec<Part>,
}

#[derive(Clone, Debug, PartialEq)]
struct Part {
    subsystem: Subsystem,
    geometry: InputGeometry,
    modal: bool,
    /// The subsystem's least-damped mode, in the model's coordinates.
    least_damped: Option<Mode>,
    /// (natural frequency Hz, damping ratio) of each oscillatory mode of a driven subsystem,
    /// whose resonance the responses show.
    resonances: Vec<(f64, f64)>,
    /// `None` for a subsystem that is not driven.
    responses: Option<Responses>,
}

/// The responses of a model (`info`, `matrices`) with its inputs' `geometry` at `frequencies`
/// (Hz), after its stability is checked as `if_unstable` says. Every subsystem equal, in
/// matrices and geometry, to one of `reuse` (swept at the same frequencies) is taken from there
/// instead of being solved again, for studies that change one parameter at a time.
pub fn sweep(
    info: &ModelInfo,
    matrices: &Matrices,
    geometry: &InputGeometry,
    frequencies: &[f64],
    method: Method,
    if_unstable: IfUnstable,
    reuse: Option<&Sweep>,
) -> Result<Sweep, ResponseError> {
    check_frequencies(frequencies)?;
    let known = reuse
        .filter(|r| r.frequencies == frequencies && r.outputs == matrices.co.nrows())
        .map_or(&[][..], |r| &r.parts);
    FrequencyResponse::reusing(info, matrices, geometry, method, if_unstable, known)?
        .sweep(frequencies)
}

impl Sweep {
    /// The frequencies swept, Hz.
    pub fn frequencies(&self) -> &[f64] {
        &self.frequencies
    }

    /// Whether every driven subsystem was solved by modal superposition.
    pub fn is_modal(&self) -> bool {
        self.parts.iter().all(|p| p.modal || p.responses.is_none())
    }

    /// The model's least-damped mode: the one that decides its stability (see
    /// [`modes::least_damped`]); `None` only for a model without coordinates.
    pub fn least_damped(&self) -> Option<&Mode> {
        self.least_damped.as_ref()
    }

    /// (natural frequency Hz, damping ratio) of every oscillatory mode that the inputs drive and
    /// the outputs see: the resonances the spectra show.
    pub fn resonances(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.parts.iter().flat_map(|p| p.resonances.iter().copied())
    }

    /// The stability of the model: that of its least-damped mode.
    pub fn stability(&self) -> Stability {
        self.least_damped
            .as_ref()
            .map_or(Stability::Stable, |m| m.stability)
    }

    /// The model's responses, all subsystems added.
    pub fn responses(&self) -> Responses {
        let mut total = Responses::zeros(
            self.components.clone(),
            self.frequencies.len(),
            self.outputs,
        );
        for responses in self.parts.iter().filter_map(|p| p.responses.as_ref()) {
            total.add(responses);
        }
        total
    }

    /// The output displacement PSDs for the temporal track spectrum `track`.
    pub fn displacement_psd(&self, track: &TemporalSpectrum) -> Result<Spectra, ResponseError> {
        let y = self.responses();
        let nf = self.frequencies.len();
        let mut values = vec![0.0; self.outputs * nf];
        for (e, &component) in self.components.iter().enumerate() {
            for (i, &f) in self.frequencies.iter().enumerate() {
                let level = track.psd(component, f);
                if !(level >= 0.0 && level.is_finite()) {
                    return Err(ResponseError::BadPsd {
                        component,
                        frequency: f,
                        value: level,
                    });
                }
                for o in 0..self.outputs {
                    values[o * nf + i] += level * y.value(e, o, i).norm_sqr();
                }
            }
        }
        Ok(Spectra {
            frequencies: self.frequencies.clone(),
            outputs: self.outputs,
            values,
        })
    }

    /// The output acceleration PSDs (2πf)⁴·S_o for the temporal track spectrum `track`.
    pub fn acceleration_psd(&self, track: &TemporalSpectrum) -> Result<Spectra, ResponseError> {
        Ok(self.displacement_psd(track)?.acceleration())
    }
}

/// One decoupled subsystem driven by one excitation: its modes, the projections of the
/// excitation's inputs (summed, with their weights, over inputs of one delay) and of the outputs
/// it reaches. Parts are stored as separate real and imaginary
/// `f64`s, input-major (`[k·size + j]`) and output-major (`[slot·size + j]`), so the inner loops
/// over the modes j run over contiguous memory and vectorise.
#[derive(Clone, Debug)]
struct Block {
    /// The index of the excitation.
    excitation: usize,
    /// Re and Im of the eigenvalues λ_j.
    lambda_re: Vec<f64>,
    lambda_im: Vec<f64>,
    /// For each column of the block, the index of its delay in [`ModalSweep::delays`].
    delays: Vec<usize>,
    /// Re and Im of Σ_k w_k·(Φ⁻¹B₀)_jk and Σ_k w_k·(Φ⁻¹B₁)_jk over the inputs k of each delay.
    b0_re: Vec<f64>,
    b0_im: Vec<f64>,
    b1_re: Vec<f64>,
    b1_im: Vec<f64>,
    /// The outputs the block reaches, and Re and Im of their rows of Co·Φ.
    outputs: Vec<usize>,
    co_phi_re: Vec<f64>,
    co_phi_im: Vec<f64>,
}

impl Block {
    fn size(&self) -> usize {
        self.lambda_re.len()
    }
}

/// Modal superposition of a subsystem's first-order system x = [q; q̇],
/// ẋ = A·x + B₀·u + B₁·u̇ with A = Φ·diag(λ)·Φ⁻¹, B₀ = [0; M⁻¹Ku], B₁ = [0; M⁻¹Cu]:
/// y_e(ω) = Σ_j (CoΦ)_j·g_ej(ω)/(iω − λ_j), g_ej = Σ_{k∈e} w_k·(Φ⁻¹(B₀ + iωB₁))_jk·e^{−iωτ_k}.
/// The Cu term enters exactly, as u̇ = iω·u. Accurate to about ε·cond(Φ) relative.
#[derive(Clone, Debug)]
struct ModalSweep {
    blocks: Vec<Block>,
    /// The distinct input delays τ, s: inputs at the same place share their phase factor.
    delays: Vec<f64>,
}

impl ModalSweep {
    /// Decomposes the subsystem and projects its inputs and outputs; `None` when its eigenvectors
    /// are too ill-conditioned (or the decomposition too inexact) for modal superposition.
    fn new(
        subsystem: &Subsystem,
        geometry: &InputGeometry,
        eigen: &linalg::Eigen,
    ) -> Result<Option<ModalSweep>, ResponseError> {
        let matrices = &subsystem.matrices;
        let n = matrices.m.nrows();
        let r = matrices.ku.ncols();
        if eigen.residual > MAX_EIGEN_RESIDUAL {
            return Ok(None);
        }
        let size = 2 * n;
        let phi = &eigen.vectors;
        let mut lu = ComplexLu::new(size, 2 * r);
        if !lu.factor(|i, j| phi[(i, j)]) {
            return Ok(None);
        }
        let condition = linalg::one_norm(phi) * lu.inverse_one_norm_estimate();
        if condition.is_nan() || condition > MAX_EIGENVECTOR_CONDITION {
            return Ok(None);
        }
        let mass = modes::mass_lu(&matrices.m)?;
        let singular = ModeError::SingularMass { coordinate: 0 };
        let minv_ku = mass.solve(&matrices.ku).ok_or(singular.clone())?;
        let minv_cu = mass.solve(&matrices.cu).ok_or(singular)?;
        // Φ⁻¹·B₀ and Φ⁻¹·B₁ by one solve with the factors of Φ; B is zero in the q rows.
        let mut psi = DMatrix::<Complex64>::zeros(size, 2 * r);
        for i in 0..n {
            for k in 0..r {
                psi[(n + i, k)] = Complex64::new(minv_ku[(i, k)], 0.0);
                psi[(n + i, r + k)] = Complex64::new(minv_cu[(i, k)], 0.0);
            }
        }
        lu.solve_in_place(psi.as_mut_slice(), 2 * r);
        let co_phi = matrices.co.map(|x| Complex64::new(x, 0.0)) * phi.rows(0, n);
        let (psi, co_phi) = (&psi, &co_phi);

        let mut delays: Vec<f64> = Vec::new();
        let mut delay_index = |tau: f64| match delays.iter().position(|&t| t == tau) {
            Some(i) => i,
            None => {
                delays.push(tau);
                delays.len() - 1
            }
        };
        let mut blocks = Vec::new();
        for (e, excitation) in geometry.excitations().iter().enumerate() {
            let columns: Vec<(usize, Vec<(usize, f64)>)> =
                columns_by_delay(subsystem, geometry, excitation)
                    .into_iter()
                    .map(|(tau, inputs)| (delay_index(tau), inputs))
                    .collect();
            if columns.is_empty() {
                continue;
            }
            let gather = |offset: usize, part: fn(&Complex64) -> f64| {
                columns
                    .iter()
                    .flat_map(|(_, inputs)| {
                        (0..size).map(move |j| {
                            let sum: Complex64 =
                                inputs.iter().map(|&(k, w)| psi[(j, offset + k)] * w).sum();
                            part(&sum)
                        })
                    })
                    .collect()
            };
            let rows = |part: fn(&Complex64) -> f64| {
                subsystem
                    .outputs
                    .iter()
                    .flat_map(|&y| (0..size).map(move |j| part(&co_phi[(y, j)])))
                    .collect()
            };
            blocks.push(Block {
                excitation: e,
                lambda_re: eigen.values.iter().map(|l| l.re).collect(),
                lambda_im: eigen.values.iter().map(|l| l.im).collect(),
                delays: columns.iter().map(|(d, _)| *d).collect(),
                b0_re: gather(0, |z| z.re),
                b0_im: gather(0, |z| z.im),
                b1_re: gather(r, |z| z.re),
                b1_im: gather(r, |z| z.im),
                outputs: subsystem.outputs.clone(),
                co_phi_re: rows(|z| z.re),
                co_phi_im: rows(|z| z.im),
            });
        }
        Ok(Some(ModalSweep { blocks, delays }))
    }

    /// The responses of the model's `outputs` outputs at `frequencies`.
    fn responses(
        &self,
        geometry: &InputGeometry,
        frequencies: &[f64],
        outputs: usize,
    ) -> Responses {
        // Compiled again for the SIMD features the processor has (AVX2 on current x86), chosen
        // at run time; the arithmetic and its order are the same on every path.
        let responses = pulp::Arch::new().dispatch(Kernel {
            sweep: self,
            components: geometry.components(),
            frequencies,
            outputs,
        });
        crate::linalg::clear_upper_vector_state();
        responses
    }

    #[inline(always)]
    fn responses_inline(
        &self,
        components: Vec<Component>,
        frequencies: &[f64],
        outputs: usize,
    ) -> Responses {
        let widest = self.blocks.iter().map(Block::size).max().unwrap_or(0);
        let mut out = Responses::zeros(components, frequencies.len(), outputs);
        // Scratch, allocated once per sweep: modal inputs g_j and modal responses η_j.
        let (mut g_re, mut g_im) = (vec![0.0; widest], vec![0.0; widest]);
        let (mut e_re, mut e_im) = (vec![0.0; widest], vec![0.0; widest]);
        let mut phases = vec![(0.0, 1.0); self.delays.len()];
        for (i, &f) in frequencies.iter().enumerate() {
            let omega = 2.0 * PI * f;
            for (p, &tau) in phases.iter_mut().zip(&self.delays) {
                *p = if tau == 0.0 {
                    (0.0, 1.0)
                } else {
                    (-omega * tau).sin_cos()
                };
            }
            for block in &self.blocks {
                let size = block.size();
                let (g_re, g_im) = (&mut g_re[..size], &mut g_im[..size]);
                let (e_re, e_im) = (&mut e_re[..size], &mut e_im[..size]);
                g_re.fill(0.0);
                g_im.fill(0.0);
                for (k, &delay) in block.delays.iter().enumerate() {
                    let (p_im, p_re) = phases[delay];
                    let columns = k * size..(k + 1) * size;
                    let b0_re = &block.b0_re[columns.clone()];
                    let b0_im = &block.b0_im[columns.clone()];
                    let b1_re = &block.b1_re[columns.clone()];
                    let b1_im = &block.b1_im[columns];
                    // Zipped iterators carry no bounds checks, so the loop vectorises.
                    let b0 = b0_re.iter().zip(b0_im);
                    let b1 = b1_re.iter().zip(b1_im);
                    let g = g_re.iter_mut().zip(g_im.iter_mut());
                    for ((g_re, g_im), ((b0_re, b0_im), (b1_re, b1_im))) in g.zip(b0.zip(b1)) {
                        // (b0 + iω·b1)·p
                        let a_re = b0_re - omega * b1_im;
                        let a_im = b0_im + omega * b1_re;
                        *g_re += a_re * p_re - a_im * p_im;
                        *g_im += a_re * p_im + a_im * p_re;
                    }
                }
                let lambda = block.lambda_re.iter().zip(&block.lambda_im);
                let g = g_re.iter().zip(g_im.iter());
                let e = e_re.iter_mut().zip(e_im.iter_mut());
                for ((e_re, e_im), ((g_re, g_im), (l_re, l_im))) in e.zip(g.zip(lambda)) {
                    // η = g/(iω − λ)
                    let d_re = -l_re;
                    let d_im = omega - l_im;
                    let inv = 1.0 / (d_re * d_re + d_im * d_im);
                    *e_re = (g_re * d_re + g_im * d_im) * inv;
                    *e_im = (g_im * d_re - g_re * d_im) * inv;
                }
                for (slot, &o) in block.outputs.iter().enumerate() {
                    let c_re = &block.co_phi_re[slot * size..(slot + 1) * size];
                    let c_im = &block.co_phi_im[slot * size..(slot + 1) * size];
                    let (re, im) = dot(c_re, c_im, e_re, e_im);
                    let at = out.at(block.excitation, o, i);
                    out.re[at] += re;
                    out.im[at] += im;
                }
            }
        }
        out
    }
}

/// [`ModalSweep::responses`] as a kernel for pulp's run-time SIMD dispatch.
struct Kernel<'a> {
    sweep: &'a ModalSweep,
    components: Vec<Component>,
    frequencies: &'a [f64],
    outputs: usize,
}

impl pulp::WithSimd for Kernel<'_> {
    type Output = Responses;

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) -> Responses {
        self.sweep
            .responses_inline(self.components, self.frequencies, self.outputs)
    }
}

/// Σ_j c_j·e_j for complex vectors given as real and imaginary parts, with four partial sums so
/// the loop vectorises.
#[inline(always)]
fn dot(c_re: &[f64], c_im: &[f64], e_re: &[f64], e_im: &[f64]) -> (f64, f64) {
    let mut re = [0.0; 4];
    let mut im = [0.0; 4];
    let chunks = c_re
        .chunks_exact(4)
        .zip(c_im.chunks_exact(4))
        .zip(e_re.chunks_exact(4).zip(e_im.chunks_exact(4)));
    for ((c_re, c_im), (e_re, e_im)) in chunks {
        for l in 0..4 {
            re[l] += c_re[l] * e_re[l] - c_im[l] * e_im[l];
            im[l] += c_re[l] * e_im[l] + c_im[l] * e_re[l];
        }
    }
    let whole = c_re.len() - c_re.len() % 4;
    let tail = c_re[whole..]
        .iter()
        .zip(&c_im[whole..])
        .zip(e_re[whole..].iter().zip(&e_im[whole..]));
    for ((c_re, c_im), (e_re, e_im)) in tail {
        re[0] += c_re * e_re - c_im * e_im;
        im[0] += c_re * e_im + c_im * e_re;
    }
    (re.iter().sum(), im.iter().sum())
}

/// The solve on the Hessenberg form of a subsystem's state matrix, where its modal basis is
/// refused: A = Q·H·Qᵀ once (Q orthogonal, so nothing is amplified), then at each frequency
/// (H − iωI)·z_e = −Qᵀ·b_e(ω) by elimination between neighbouring rows, and y_e = Co·Q_q·z_e
/// with Q_q the coordinate rows of Q (Laub's method). O(n²) per frequency and excitation, where
/// a dense LU is O(n³), and as backward stable.
#[derive(Clone, Debug)]
struct HessenbergSweep {
    h: DMatrix<f64>,
    /// Qᵀ·[0; M⁻¹·Ku] and Qᵀ·[0; M⁻¹·Cu], 2n × inputs: the state equation's inputs.
    qt_b0: DMatrix<f64>,
    qt_b1: DMatrix<f64>,
    /// (Co·Q_q)ᵀ, 2n × outputs: an output's row is one column, along memory.
    co_q: DMatrix<f64>,
    /// For each excitation, its inputs in the subsystem with their weights.
    groups: Vec<Vec<(usize, f64)>>,
    outputs: Vec<usize>,
}

impl HessenbergSweep {
    fn new(
        subsystem: &Subsystem,
        geometry: &InputGeometry,
    ) -> Result<HessenbergSweep, ResponseError> {
        let matrices = &subsystem.matrices;
        let n = matrices.m.nrows();
        let form = linalg::Hessenberg::of(&modes::state_matrix(matrices)?);
        let mass = modes::mass_lu(&matrices.m)?;
        let singular = ModeError::SingularMass { coordinate: 0 };
        let lower = |b: DMatrix<f64>| {
            let mut state = DMatrix::zeros(2 * n, b.ncols());
            state.rows_mut(n, n).copy_from(&b);
            form.q.tr_mul(&state)
        };
        let qt_b0 = lower(mass.solve(&matrices.ku).ok_or(singular.clone())?);
        let qt_b1 = lower(mass.solve(&matrices.cu).ok_or(singular)?);
        let groups = geometry
            .excitations()
            .iter()
            .map(|e| {
                columns_by_delay(subsystem, geometry, e)
                    .into_iter()
                    .flat_map(|(_, inputs)| inputs)
                    .collect()
            })
            .collect();
        Ok(HessenbergSweep {
            co_q: (&matrices.co * form.q.rows(0, n)).transpose(),
            h: form.h,
            qt_b0,
            qt_b1,
            groups,
            outputs: subsystem.outputs.clone(),
        })
    }

    fn responses(
        &self,
        geometry: &InputGeometry,
        frequencies: &[f64],
        outputs: usize,
    ) -> Result<Responses, ResponseError> {
        let size = self.h.nrows();
        let mut out = Responses::zeros(geometry.components(), frequencies.len(), outputs);
        let mut lu = linalg::HessenbergLu::new(&self.h);
        let mut z = vec![Complex64::default(); size];
        for (i, &frequency) in frequencies.iter().enumerate() {
            let iw = Complex64::new(0.0, 2.0 * PI * frequency);
            if !lu.factor(iw) {
                return Err(ResponseError::Singular { frequency });
            }
            for (e, members) in self.groups.iter().enumerate() {
                if members.is_empty() {
                    continue;
                }
                z.fill(Complex64::default());
                for &(k, w) in members {
                    let p = -geometry.phase(k, frequency) * w;
                    let (b0, b1) = (self.qt_b0.column(k), self.qt_b1.column(k));
                    for (j, v) in z.iter_mut().enumerate() {
                        *v += (b0[j] + iw * b1[j]) * p;
                    }
                }
                lu.solve(&mut z);
                for &o in &self.outputs {
                    let row = self.co_q.column(o);
                    let y: Complex64 = z.iter().zip(row.iter()).map(|(z, c)| z * c).sum();
                    let at = out.at(e, o, i);
                    out.re[at] += y.re;
                    out.im[at] += y.im;
                }
            }
        }
        Ok(out)
    }
}

/// The inputs (with their weights) of `excitation` that drive `subsystem`, in groups of one
/// delay τ each: inputs at one place (one axle's two wheels) share a phase, so their weighted
/// columns of Ku and Cu add. A group whose columns add to exactly zero in the subsystem is left
/// out: the vertical profile under both rails of an axle lifts it but does not roll it, so it
/// does not drive the roll–sway subsystem, which the rail inputs reach.
fn columns_by_delay(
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

/// The direct solve, one frequency at a time: D(ω) = K − ω²M + iωC factored, and the coordinate
/// responses q_e = D⁻¹·F_e to a unit profile of each excitation.
pub(crate) struct DirectSolve<'a> {
    matrices: &'a Matrices,
    geometry: &'a InputGeometry,
    pub(crate) lu: ComplexLu,
    /// q_e for the excitations, n × excitations, column-major.
    pub(crate) q: Vec<Complex64>,
}

impl<'a> DirectSolve<'a> {
    pub(crate) fn new(matrices: &'a Matrices, geometry: &'a InputGeometry) -> DirectSolve<'a> {
        let (n, excitations) = (matrices.m.nrows(), geometry.excitations().len());
        DirectSolve {
            matrices,
            geometry,
            lu: ComplexLu::new(n, excitations),
            q: vec![Complex64::default(); n * excitations],
        }
    }

    /// Factors D(2πf) and solves for q_e.
    pub(crate) fn solve(&mut self, frequency: f64) -> Result<(), ResponseError> {
        let m = self.matrices;
        let n = m.m.nrows();
        let w = 2.0 * PI * frequency;
        let iw = Complex64::new(0.0, w);
        if !self
            .lu
            .factor(|i, j| Complex64::new(m.k[(i, j)] - w * w * m.m[(i, j)], w * m.c[(i, j)]))
        {
            return Err(ResponseError::Singular { frequency });
        }
        self.q.fill(Complex64::default());
        let excitations = self.geometry.excitations();
        for (g, excitation) in excitations.iter().enumerate() {
            for &(k, w) in &excitation.inputs {
                let p = self.geometry.phase(k, frequency) * w;
                for i in 0..n {
                    self.q[g * n + i] += (m.ku[(i, k)] + iw * m.cu[(i, k)]) * p;
                }
            }
        }
        self.lu.solve_in_place(&mut self.q, excitations.len());
        Ok(())
    }
}

/// The responses of a subsystem by the direct solve at every frequency.
fn direct_responses(
    matrices: &Matrices,
    geometry: &InputGeometry,
    frequencies: &[f64],
    outputs: usize,
) -> Result<Responses, ResponseError> {
    let n = matrices.m.nrows();
    let mut solve = DirectSolve::new(matrices, geometry);
    let mut out = Responses::zeros(geometry.components(), frequencies.len(), outputs);
    for (i, &f) in frequencies.iter().enumerate() {
        solve.solve(f)?;
        for g in 0..geometry.excitations().len() {
            let q = &solve.q[g * n..(g + 1) * n];
            for o in 0..outputs {
                let y: Complex64 = (0..n).map(|c| q[c] * matrices.co[(o, c)]).sum();
                let at = out.at(g, o, i);
                out.re[at] += y.re;
                out.im[at] += y.im;
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Declarations, InputInfo};
    use crate::spectra::TrackSpectrum;
    use TrackInput::{Lateral, Vertical, VerticalLeft, VerticalRight};

    fn scalar(x: f64) -> DMatrix<f64> {
        DMatrix::from_element(1, 1, x)
    }

    fn info(inputs: &'static [InputInfo]) -> ModelInfo {
        ModelInfo {
            name: "test",
            description: "test",
            declarations: Declarations::NONE,
            coordinates: &[],
            inputs,
            outputs: &[],
            parameters: &[],
        }
    }

    const fn input(name: &'static str, kind: TrackInput) -> InputInfo {
        InputInfo {
            name,
            description: "",
            kind,
        }
    }

    static ONE_VERTICAL: [InputInfo; 1] = [input("u", Vertical)];

    /// FRA class 5: all four components.
    fn fra5() -> Track {
        Track::from("fra:5".parse::<TrackSpectrum>().unwrap())
    }

    /// A mass m on a spring k and damper c whose other ends follow the one input.
    fn base_excited(m: f64, c: f64, k: f64) -> Matrices {
        Matrices {
            m: scalar(m),
            c: scalar(c),
            k: scalar(k),
            ku: scalar(k),
            cu: scalar(c),
            static_load: DVector::zeros(1),
            co: scalar(1.0),
            input_positions: vec![0.0],
        }
    }

    /// The sweep of a stable model (its stability checked) on the default track at
    /// `frequencies`.
    fn solved(
        info: &ModelInfo,
        model: &Matrices,
        speed: f64,
        frequencies: &[f64],
        method: Method,
    ) -> Sweep {
        solved_on(info, model, speed, &Track::default(), frequencies, method)
    }

    /// The sweep of a stable model on `track`.
    fn solved_on(
        info: &ModelInfo,
        model: &Matrices,
        speed: f64,
        track: &Track,
        frequencies: &[f64],
        method: Method,
    ) -> Sweep {
        let geometry = InputGeometry::of(info, model, speed, track).unwrap();
        sweep(
            info,
            model,
            &geometry,
            frequencies,
            method,
            IfUnstable::Fail,
            None,
        )
        .unwrap()
    }

    /// |y|² of the single output to the first excitation (a unit vertical profile).
    fn gain(sweep: &Sweep, i: usize) -> f64 {
        sweep.responses().value(0, 0, i).norm_sqr()
    }

    /// A deterministic generator of numbers in [−1, 1] (xorshift64), so the tests need no crate.
    struct Numbers(u64);

    impl Numbers {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        }

        fn matrix(&mut self, rows: usize, cols: usize) -> DMatrix<f64> {
            DMatrix::from_fn(rows, cols, |_, _| self.next())
        }
    }

    static THREE_INPUTS: [InputInfo; 3] = [
        input("v1", VerticalLeft),
        input("l1", Lateral),
        input("v2", VerticalRight),
    ];

    /// A 6-DOF model with full M, dissipative plus gyroscopic C, and symmetric plus circulatory
    /// (non-symmetric) K; 3 inputs (a left and a right rail 5 m apart, one lateral), 2 outputs.
    fn random_model() -> Matrices {
        let n = 6;
        let mut g = Numbers(0x9e37_79b9_7f4a_7c15);
        let a = g.matrix(n, n);
        let m = &a * a.transpose() * 0.2 + DMatrix::identity(n, n) * 2.0;
        let b = g.matrix(n, n);
        let k_sym = &b * b.transpose() * 20.0 + DMatrix::identity(n, n) * 30.0;
        let s = g.matrix(n, n);
        let k = k_sym + (&s - s.transpose()) * 1.0;
        let d = g.matrix(n, n);
        let damping = &d * d.transpose() * 0.3 + DMatrix::identity(n, n) * 0.2;
        let w = g.matrix(n, n);
        let c = damping + (&w - w.transpose()) * 2.0;
        Matrices {
            m,
            c,
            k,
            ku: g.matrix(n, 3) * 10.0,
            cu: g.matrix(n, 3),
            static_load: DVector::zeros(n),
            co: g.matrix(2, n),
            input_positions: vec![2.5, 0.0, -2.5],
        }
    }

    #[test]
    fn one_dof_base_excitation_matches_closed_form_on_both_paths() {
        let (m, c, k) = (400.0, 1500.0, 2.0e5);
        let model = base_excited(m, c, k);
        let info = info(&ONE_VERTICAL);
        let frequencies: Vec<f64> = (0..=400).map(|i| 0.05 * i as f64).collect();
        for method in [Method::Auto, Method::Hessenberg, Method::Direct] {
            let s = solved(&info, &model, 10.0, &frequencies, method);
            assert_eq!(s.is_modal(), method == Method::Auto);
            for (i, &f) in frequencies.iter().enumerate() {
                let w = 2.0 * PI * f;
                let exact = (k * k + (c * w).powi(2)) / ((k - m * w * w).powi(2) + (c * w).powi(2));
                let g = gain(&s, i);
                assert!(
                    (g - exact).abs() <= 1e-10 * exact,
                    "{method:?} at {f} Hz: {g} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn modal_equals_direct_on_a_non_symmetric_system() {
        let model = random_model();
        assert!(
            crate::modes::modes(&model)
                .unwrap()
                .iter()
                .all(|m| m.stability == Stability::Stable),
            "the test system must be stable"
        );
        let info = info(&THREE_INPUTS);
        let frequencies: Vec<f64> = (0..=600)
            .map(|i| 0.005 * i as f64)
            .chain([10.0, 100.0, 1e3])
            .collect();
        for coherence in AxleCoherence::ALL {
            let track = fra5().with_coherence(coherence);
            let direct = solved_on(&info, &model, 15.0, &track, &frequencies, Method::Direct);
            for method in [Method::Auto, Method::Hessenberg] {
                let other = solved_on(&info, &model, 15.0, &track, &frequencies, method);
                assert!(other.is_modal() == (method == Method::Auto) && !direct.is_modal());
                let (a, b) = (other.responses(), direct.responses());
                assert_eq!(a.components(), b.components());
                for e in 0..a.components().len() {
                    for o in 0..2 {
                        for (i, f) in frequencies.iter().enumerate() {
                            let (x, y) = (a.value(e, o, i), b.value(e, o, i));
                            assert!(
                                (x - y).norm() <= 1e-9 * y.norm().max(1e-12),
                                "{method:?} {coherence}: excitation {e} output {o} at {f} Hz: \
                                 {x} vs {y}"
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn undamped_resonance_is_a_singular_error() {
        let omega = 2.0 * PI * 1.5;
        let mut model = base_excited(1.0, 0.0, omega * omega);
        model.cu = scalar(0.0);
        let info = info(&ONE_VERTICAL);
        for method in [Method::Hessenberg, Method::Direct] {
            let geometry = InputGeometry::of(&info, &model, 1.0, &Track::default()).unwrap();
            let direct = |frequencies: &[f64], if_unstable| {
                sweep(
                    &info,
                    &model,
                    &geometry,
                    frequencies,
                    method,
                    if_unstable,
                    None,
                )
            };
            assert_eq!(
                direct(&[1.4, 1.5], IfUnstable::Proceed),
                Err(ResponseError::Singular { frequency: 1.5 }),
                "{method:?}"
            );
            assert!(direct(&[1.4], IfUnstable::Proceed).is_ok());
            // Without leave, the undamped mode is refused before any frequency is solved.
            assert!(matches!(
                direct(&[1.4], IfUnstable::Fail),
                Err(ResponseError::NotStable { .. })
            ));
        }
    }

    #[test]
    fn shapes_values_speeds_and_frequencies_are_checked() {
        let info = info(&ONE_VERTICAL);
        let attempt = |model: &Matrices, speed: f64, frequencies: &[f64]| {
            let geometry = InputGeometry::of(&info, model, speed, &Track::default())?;
            sweep(
                &info,
                model,
                &geometry,
                frequencies,
                Method::Auto,
                IfUnstable::Fail,
                None,
            )
        };
        let mut model = base_excited(1.0, 1.0, 1.0);
        model.cu = DMatrix::zeros(1, 2);
        assert!(matches!(
            attempt(&model, 1.0, &[1.0]),
            Err(ResponseError::Matrix(MatrixError::Shape { name: "Cu", .. }))
        ));
        let mut model = base_excited(1.0, 1.0, 1.0);
        model.k[(0, 0)] = f64::INFINITY;
        assert!(matches!(
            attempt(&model, 1.0, &[1.0]),
            Err(ResponseError::Matrix(MatrixError::NotFinite {
                name: "K",
                ..
            }))
        ));
        let model = base_excited(1.0, 1.0, 1.0);
        assert!(matches!(
            attempt(&model, 0.0, &[1.0]),
            Err(ResponseError::BadSpeed { .. })
        ));
        assert!(matches!(
            attempt(&model, 1.0, &[f64::NAN]),
            Err(ResponseError::BadFrequency { .. })
        ));
        assert!(matches!(
            attempt(&base_excited(0.0, 1.0, 1.0), 1.0, &[1.0]),
            Err(ResponseError::Eigen(ModeError::SingularMass { .. }))
        ));
    }

    #[test]
    fn critically_damped_mode_falls_back_or_stays_accurate() {
        // c = 2√(km) makes A defective; the sweep either takes the Hessenberg path or stays
        // close to the direct one.
        let model = base_excited(1.0, 4.0, 4.0);
        let info = info(&ONE_VERTICAL);
        let frequencies = [0.0, 0.1, 0.3, 1.0, 3.0];
        let auto = solved(&info, &model, 1.0, &frequencies, Method::Auto);
        let direct = solved(&info, &model, 1.0, &frequencies, Method::Direct);
        for (i, f) in frequencies.iter().enumerate() {
            let (a, d) = (gain(&auto, i), gain(&direct, i));
            assert!((a - d).abs() <= 1e-6 * d, "{f} Hz: {a} vs {d}");
        }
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
            Err(ResponseError::BadSpeed { .. })
        ));
        assert!(matches!(
            InputGeometry::new(&[Vertical], &[0.0, 1.0], 1.0, all, coherence),
            Err(ResponseError::InputCount { .. })
        ));
        assert!(matches!(
            InputGeometry::new(&[Vertical], &[f64::NAN], 1.0, all, coherence),
            Err(ResponseError::BadPosition { input: 0, .. })
        ));
    }

    #[test]
    fn psd_of_the_excitations_equals_the_rails_cross_spectral_product() {
        // S_yy = H·S_uu·Hᴴ with the inputs' cross-spectral matrix from the two rails' standard
        // relations, S_LL = S_RR = S_v + S_c/4 and S_LR = S_v − S_c/4, and S_a for the lateral
        // input (uncorrelated with the vertical ones), each pair delayed by p_j·p̄_k; formed in
        // full from the direct receptance H = Co·D⁻¹·(Ku + iωCu).
        let model = random_model();
        let info = info(&THREE_INPUTS);
        let speed = 15.0;
        let frequencies: Vec<f64> = (1..120).map(|i| 0.03 * i as f64).collect();
        let track = fra5().at_speed(speed).unwrap();
        let psd = solved_on(&info, &model, speed, &fra5(), &frequencies, Method::Auto)
            .displacement_psd(&track)
            .unwrap();
        let geometry = InputGeometry::of(&info, &model, speed, &fra5()).unwrap();
        for (i, &f) in frequencies.iter().enumerate() {
            let w = 2.0 * PI * f;
            let d = DMatrix::from_fn(6, 6, |a, b| {
                Complex64::new(
                    model.k[(a, b)] - w * w * model.m[(a, b)],
                    w * model.c[(a, b)],
                )
            });
            let b = DMatrix::from_fn(6, 3, |a, k| {
                Complex64::new(model.ku[(a, k)], w * model.cu[(a, k)])
            });
            let h = model.co.map(|x| Complex64::new(x, 0.0)) * d.lu().solve(&b).unwrap();
            let (s_v, s_c) = (
                track.psd(Component::Vertical, f),
                track.psd(Component::CrossLevel, f),
            );
            let s_a = track.psd(Component::Alignment, f);
            let level = |j: usize, k: usize| match (j, k) {
                (0, 0) | (2, 2) => s_v + s_c / 4.0,
                (0, 2) | (2, 0) => s_v - s_c / 4.0,
                (1, 1) => s_a,
                _ => 0.0,
            };
            let s_uu = DMatrix::from_fn(3, 3, |j, k| {
                geometry.phase(j, f) * geometry.phase(k, f).conj() * level(j, k)
            });
            let s_yy = &h * s_uu * h.adjoint();
            for o in 0..2 {
                let full = s_yy[(o, o)];
                assert!(full.im.abs() <= 1e-12 * full.re);
                let value = psd.output(o)[i];
                assert!(
                    (value - full.re).abs() <= 1e-9 * full.re,
                    "{f} Hz output {o}: {value} vs {}",
                    full.re
                );
            }
        }
    }

    static TWO_LEGS: [InputInfo; 2] = [input("front", Vertical), input("rear", Vertical)];

    /// A mass m on two legs L apart, each a spring k and a damper c on its own input.
    fn two_legs(m: f64, c: f64, k: f64, length: f64) -> Matrices {
        let mut model = base_excited(m, 2.0 * c, 2.0 * k);
        model.ku = DMatrix::from_row_slice(1, 2, &[k, k]);
        model.cu = DMatrix::from_row_slice(1, 2, &[c, c]);
        model.input_positions = vec![length / 2.0, -length / 2.0];
        model
    }

    #[test]
    fn independent_axles_add_their_powers_and_in_phase_ones_their_amplitudes() {
        // One mass on two legs L apart: with independent inputs the PSD is the sum of the two
        // single-leg PSDs, in phase it is |H₁ + H₂|²·S, at the frequency where the delayed
        // inputs cancel.
        let (m, c, k, length, speed) = (50.0, 100.0, 2e4, 2.0, 20.0);
        let model = two_legs(m, c, k, length);
        let info = info(&TWO_LEGS);
        let f = speed / (2.0 * length);
        let w = 2.0 * PI * f;
        let leg = Complex64::new(k, c * w) / Complex64::new(2.0 * k - m * w * w, 2.0 * c * w);
        let track = Track::default();
        let s = track.at_speed(speed).unwrap().psd(Component::Vertical, f);
        let psd = |coherence| {
            let track = track.with_coherence(coherence);
            solved_on(&info, &model, speed, &track, &[f], Method::Auto)
                .displacement_psd(&track.at_speed(speed).unwrap())
                .unwrap()
                .output(0)[0]
        };
        let independent = psd(AxleCoherence::Independent);
        assert!((independent - 2.0 * leg.norm_sqr() * s).abs() < 1e-12 * independent);
        let in_phase = psd(AxleCoherence::InPhase);
        assert!((in_phase - 4.0 * leg.norm_sqr() * s).abs() < 1e-12 * in_phase);
        assert!(psd(AxleCoherence::Full) < 1e-20 * in_phase);
    }

    #[test]
    fn inputs_half_a_wavelength_apart_cancel() {
        // One mass on two identical legs L apart: the response to u₁ and u₂ = u₁ delayed by L/V
        // cancels at f = V/(2L) and is the single-input response at f = V/L.
        let (m, c, k, length, speed) = (50.0, 100.0, 2e4, 2.0, 20.0);
        let model = two_legs(m, c, k, length);
        let info = info(&TWO_LEGS);
        let cancel = speed / (2.0 * length);
        let frequencies = [cancel, 2.0 * cancel];
        for method in [Method::Auto, Method::Direct] {
            let s = solved(&info, &model, speed, &frequencies, method);
            let w = 2.0 * PI * 2.0 * cancel;
            let single = (4.0 * k * k + (2.0 * c * w).powi(2))
                / ((2.0 * k - m * w * w).powi(2) + (2.0 * c * w).powi(2));
            assert!(gain(&s, 0) < 1e-24 * single, "{method:?}: {}", gain(&s, 0));
            assert!((gain(&s, 1) - single).abs() < 1e-12 * single);
        }
    }

    #[test]
    fn parseval_white_base_motion_through_one_dof() {
        // ∫₀^∞ |H|²·S0 df with H = (k + iωc)/(k − ω²m + iωc) equals S0·(c² + m·k)/(4·c·m).
        let (m, k, c, s0) = (10.0, 4000.0, 60.0, 1e-6);
        let model = base_excited(m, c, k);
        let info = info(&ONE_VERTICAL);
        let frequencies = crate::bands::log_spaced(1e-4, 1e6, 40_000).unwrap();
        let s = solved(&info, &model, 10.0, &frequencies, Method::Auto);
        let psd: Vec<f64> = (0..frequencies.len()).map(|i| s0 * gain(&s, i)).collect();
        let sampled = crate::bands::SampledPsd::new(&frequencies, &psd).unwrap();
        // The parts below 1e-4 Hz (|H| = 1) and above 1e6 Hz (|H|² ≈ c²/(m²ω²)) in closed form.
        let below = s0 * 1e-4;
        let above = s0 * c * c / (m * m * 4.0 * PI * PI * 1e6);
        let variance = sampled.total() + below + above;
        let exact = s0 * (c * c + m * k) / (4.0 * c * m);
        assert!(
            (variance - exact).abs() < 1e-4 * exact,
            "{variance} vs {exact}"
        );
    }

    #[test]
    fn reused_subsystems_are_taken_not_solved_again() {
        // Two uncoupled masses, each on its own input: changing the second leaves the first's
        // subsystem, and so its responses, untouched.
        static TWO: [InputInfo; 2] = [input("a", Vertical), input("b", Lateral)];
        let model = Matrices {
            m: DMatrix::from_diagonal(&DVector::from_vec(vec![1.0, 2.0])),
            c: DMatrix::from_diagonal(&DVector::from_vec(vec![0.3, 0.5])),
            k: DMatrix::from_diagonal(&DVector::from_vec(vec![40.0, 90.0])),
            ku: DMatrix::from_diagonal(&DVector::from_vec(vec![40.0, 90.0])),
            cu: DMatrix::zeros(2, 2),
            static_load: DVector::zeros(2),
            co: DMatrix::identity(2, 2),
            input_positions: vec![0.0, 0.0],
        };
        let info = info(&TWO);
        let frequencies = [0.5, 1.0, 2.0];
        let base = solved(&info, &model, 5.0, &frequencies, Method::Auto);
        assert_eq!(base.parts.len(), 2);
        let mut changed = model.clone();
        changed.k[(1, 1)] = 100.0;
        let geometry = InputGeometry::of(&info, &changed, 5.0, &Track::default()).unwrap();
        let step = sweep(
            &info,
            &changed,
            &geometry,
            &frequencies,
            Method::Auto,
            IfUnstable::Fail,
            Some(&base),
        )
        .unwrap();
        assert_eq!(step.parts[0], base.parts[0]);
        assert_ne!(step.parts[1], base.parts[1]);
        let fresh = solved(&info, &changed, 5.0, &frequencies, Method::Auto);
        assert_eq!(step.responses(), fresh.responses());
    }
}
