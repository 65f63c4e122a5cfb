//! The frequency-response engine: the complex responses of a vehicle's outputs to the track, the
//! one place steady-state spectra are computed. Every analysis that needs one (ride,
//! sensitivity, simulate, compare and fit) goes through [`FrequencyResponse`] on a
//! [`LinearSystem`].
//!
//! The track drives the inputs through independent random profiles, the excitations e of the
//! system's [`InputGeometry`], so the output displacement PSD is
//! S_o(f) = Σ_e S_c(e)(f)·|y_oe(f)|², with y_oe the output's complex response to a unit profile
//! of excitation e: y_e = Co·D⁻¹·F_e, D = K − ω²M + iωC,
//! F_e = Σ_{k∈e} w_kc·(Ku_k + iωCu_k)·e^{−iωτ_k}.
//!
//! Each subsystem (see [`crate::subsystem`]) is solved on its own and the responses added: by
//! modal superposition ([`modal`]), one eigen-decomposition and then O(modes·(inputs + outputs))
//! per frequency, or, where its modal basis is refused, on the Hessenberg form of its state
//! matrix ([`hessenberg`]), O(n²) per frequency; a dense LU per frequency ([`direct`]) is the
//! reference.
//!
//! Frequencies are in Hz (ω = 2πf in rad/s), positions in m, speeds in m/s, delays in s, and
//! one-sided PSDs in m²/Hz (acceleration PSD in (m/s²)²/Hz).

pub(crate) mod direct;
mod error;
mod hessenberg;
mod modal;
mod values;

pub(crate) use direct::DirectSolve;
pub use error::ResponseError;
pub use values::{Responses, Spectra, acceleration_factor};

use rayon::prelude::*;

use crate::geometry::InputGeometry;
use crate::modal_basis::ModalBasis;
use crate::model::Component;
use crate::modes::{self, Mode, ModeError, Stability};
use crate::spectra::TemporalSpectrum;
use crate::subsystem::Subsystem;
use crate::system::LinearSystem;

use direct::direct_responses;
use hessenberg::HessenbergSweep;
use modal::ModalSweep;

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

/// A vehicle's frequency response at one speed, ready to be evaluated at any frequencies: the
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
    Known(SweptSubsystem),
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
    Modal(Box<ModalSweep>),
    /// The modal basis was refused: the solve on the Hessenberg form.
    Hessenberg(HessenbergSweep),
    /// [`Method::Direct`]: a dense LU at every frequency.
    Direct,
}

/// Frequencies (Hz) at which the modal and the Hessenberg solves of a subsystem are checked
/// against the direct one before a sweep uses them: across the band of the ride analyses.
const CHECKED: [f64; 5] = [0.5, 2.0, 8.0, 32.0, 100.0];

/// The largest relative difference between a fast solve and the direct one at a check
/// frequency (over the outputs, per excitation, against the largest output there) at which the
/// fast one is still used: a hundredth of a percent, below the fourth digit that figures are
/// given to. The three solves agree to 1e-9–2e-6 on the compiled models; the modal solve loses
/// digits as a coordinate stiffens far above the band (the flexible coach's body: 1e-5 at a
/// bending frequency of 1 kHz, 1e-3 at 10 kHz, all of them at 1 MHz), the Hessenberg solve
/// later (2e-5 at 10 kHz), and the direct solve of the dynamic stiffness keeps them until the
/// stiffness is singular to rounding.
const AGREEMENT: f64 = 1e-4;

/// The direct solve of a subsystem at the check frequencies, where the dynamic stiffness is
/// not singular there (an undamped resonance that falls on one is left out).
struct Check {
    direct: Vec<(f64, Responses)>,
    excitations: usize,
    outputs: usize,
}

impl Check {
    fn new(subsystem: &Subsystem, geometry: &InputGeometry, outputs: usize) -> Check {
        let direct = CHECKED
            .iter()
            .filter_map(|&f| {
                direct_responses(&subsystem.matrices, geometry, &[f], outputs)
                    .ok()
                    .map(|r| (f, r))
            })
            .collect();
        Check {
            direct,
            excitations: geometry.excitations().len(),
            outputs,
        }
    }

    /// Whether the direct solve succeeded at every check frequency.
    fn complete(&self) -> bool {
        self.direct.len() == CHECKED.len()
    }

    /// Whether `solve` (the responses at the given frequencies) agrees with the direct solve to
    /// [`AGREEMENT`] of each excitation's largest acceleration response over the outputs and
    /// the check frequencies (a response that the symmetry of a vehicle cancels is rounding in
    /// both, so it is judged against the others).
    fn agrees(&self, solve: impl Fn(&[f64]) -> Result<Responses, ResponseError>) -> bool {
        let frequencies: Vec<f64> = self.direct.iter().map(|(f, _)| *f).collect();
        let Ok(fast) = solve(&frequencies) else {
            return false;
        };
        (0..self.excitations).all(|e| {
            let (mut scale, mut difference) = (0.0f64, 0.0f64);
            for (i, (f, direct)) in self.direct.iter().enumerate() {
                // As accelerations, which the analyses judge: ω² times the displacements.
                let to_acceleration = acceleration_factor(*f).sqrt();
                for o in 0..self.outputs {
                    let exact = direct.value(e, o, 0);
                    scale = scale.max(to_acceleration * exact.norm());
                    let error = (fast.value(e, o, i) - exact).norm();
                    difference = difference.max(to_acceleration * error);
                }
            }
            difference <= AGREEMENT * scale
        })
    }
}

impl Solver {
    /// Finds the modes of subsystem `index` and prepares the solve of a driven one by `method`.
    fn new(index: usize, system: &LinearSystem, method: Method) -> Result<Solver, ResponseError> {
        let subsystem = &system.subsystems()[index];
        // A subsystem's singular mass is the model's, at the subsystem's coordinate.
        let info = system.info();
        let named = |e: ModeError| match e {
            ModeError::SingularMass { coordinate } => ModeError::SingularMass {
                coordinate: subsystem.coordinates[coordinate],
            }
            .named(info),
            other => other,
        };
        let eigen = system.decomposition(index).map_err(&named)?;
        let all = modes::modes_of(eigen, &subsystem.matrices).map_err(&named)?;
        let n = system.matrices().m.nrows();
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
        let geometry = system.geometry();
        let hessenberg =
            || HessenbergSweep::new(subsystem, geometry).map_err(|e| named(ModeError::from(e)));
        let solve = match method {
            _ if !subsystem.is_driven() => Solve::Nothing,
            Method::Direct => Solve::Direct,
            Method::Hessenberg => Solve::Hessenberg(hessenberg()?),
            Method::Auto => {
                let outputs = system.matrices().co.nrows();
                let check = Check::new(subsystem, geometry, outputs);
                let modal = ModalBasis::new(subsystem, eigen)
                    .map_err(|e| named(e.into()))?
                    .map(|basis| ModalSweep::new(subsystem, geometry, basis))
                    .filter(|m| check.agrees(|f| Ok(m.responses(geometry, f, outputs))));
                match modal {
                    Some(sweep) => Solve::Modal(Box::new(sweep)),
                    None => {
                        let h = hessenberg()?;
                        if check.agrees(|f| h.responses(geometry, f, outputs)) {
                            Solve::Hessenberg(h)
                        } else if check.complete() {
                            Solve::Direct
                        } else {
                            let top = all
                                .iter()
                                .max_by(|a, b| a.natural_frequency.total_cmp(&b.natural_frequency))
                                .expect("a driven subsystem has modes");
                            let coordinate = top.dominant.first().map_or("", |p| {
                                info.coordinates[subsystem.coordinates[p.coordinate]].name
                            });
                            return Err(ResponseError::OutOfPrecision {
                                top_hz: top.natural_frequency,
                                coordinate: coordinate.to_string(),
                            });
                        }
                    }
                }
            }
        };
        Ok(Solver::New {
            subsystem: subsystem.clone(),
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
    ) -> Result<SweptSubsystem, ResponseError> {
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
            Solve::Modal(m) => Some(in_parallel(frequencies, |chunk| {
                m.responses(geometry, chunk, outputs)
            })),
            Solve::Hessenberg(h) => Some(h.responses(geometry, frequencies, outputs)?),
            Solve::Direct => Some(direct_responses(
                &subsystem.matrices,
                geometry,
                frequencies,
                outputs,
            )?),
        };
        Ok(SweptSubsystem {
            geometry: geometry.clone(),
            modal: matches!(solve, Solve::Modal(_)),
            subsystem: subsystem.clone(),
            least_damped: least_damped.clone(),
            resonances: resonances.clone(),
            responses,
        })
    }
}

/// The fewest frequencies a sweep gives one core: below it the cores' start costs more than
/// they share.
const CHUNK: usize = 512;

/// `sweep(frequencies)` in chunks of at least [`CHUNK`] frequencies on every core, the chunks'
/// responses stitched in order: the same responses, each frequency computed alone.
fn in_parallel(frequencies: &[f64], sweep: impl Fn(&[f64]) -> Responses + Sync) -> Responses {
    let cores = rayon::current_num_threads().max(1);
    let size = frequencies.len().div_ceil(cores).max(CHUNK);
    if size >= frequencies.len() {
        return sweep(frequencies);
    }
    let chunks: Vec<Responses> = frequencies.par_chunks(size).map(&sweep).collect();
    Responses::stitched(&chunks)
}

fn check_frequencies(frequencies: &[f64]) -> Result<(), ResponseError> {
    match frequencies.iter().find(|f| !f.is_finite()) {
        Some(&frequency) => Err(ResponseError::BadFrequency { frequency }),
        None => Ok(()),
    }
}

impl FrequencyResponse {
    /// Finds the modes of each subsystem of `system`, checks its stability as `if_unstable`
    /// says, and prepares each driven subsystem by `method`.
    pub fn new(
        system: &LinearSystem,
        method: Method,
        if_unstable: IfUnstable,
    ) -> Result<FrequencyResponse, ResponseError> {
        Self::reusing(system, method, if_unstable, &[])
    }

    /// [`FrequencyResponse::new`], taking every subsystem equal (in matrices and geometry) to
    /// the one of a part of `known` from there.
    fn reusing(
        system: &LinearSystem,
        method: Method,
        if_unstable: IfUnstable,
        known: &[SweptSubsystem],
    ) -> Result<FrequencyResponse, ResponseError> {
        let geometry = system.geometry();
        let solvers: Vec<Solver> = system
            .subsystems()
            .par_iter()
            .enumerate()
            .map(|(index, subsystem)| {
                match known
                    .iter()
                    .find(|p| p.subsystem == *subsystem && p.geometry == *geometry)
                {
                    Some(part) => Ok(Solver::Known(part.clone())),
                    None => Solver::new(index, system, method),
                }
            })
            .collect::<Result<_, _>>()?;
        let least_damped = modes::least_damped(solvers.iter().filter_map(Solver::least_damped));
        if let Some(mode) = least_damped
            && if_unstable == IfUnstable::Fail
            && mode.stability != Stability::Stable
        {
            return Err(ResponseError::NotStable {
                speed: system.speed(),
                name: mode.name(system.info()),
                mode: Box::new(mode.clone()),
            });
        }
        Ok(FrequencyResponse {
            least_damped: least_damped.cloned(),
            geometry: geometry.clone(),
            outputs: system.matrices().co.nrows(),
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

    /// The modal basis of every subsystem that an input drives and an output sees, with the
    /// subsystem; `None` when one of them is solved otherwise (its basis was refused).
    pub fn modal_bases(&self) -> Option<Vec<(&Subsystem, &ModalBasis)>> {
        let mut bases = Vec::new();
        for solver in &self.solvers {
            match solver {
                Solver::New {
                    subsystem,
                    solve: Solve::Modal(sweep),
                    ..
                } => bases.push((subsystem, sweep.basis())),
                Solver::New {
                    solve: Solve::Nothing,
                    ..
                } => {}
                _ => return None,
            }
        }
        Some(bases)
    }

    /// The responses at `frequencies` (Hz).
    pub fn sweep(&self, frequencies: &[f64]) -> Result<Sweep, ResponseError> {
        check_frequencies(frequencies)?;
        let parts = self
            .solvers
            .par_iter()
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

/// The responses of a model over a list of frequencies, subsystem by subsystem, and its
/// least-damped mode.
#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    frequencies: Vec<f64>,
    outputs: usize,
    /// The component of each excitation.
    components: Vec<Component>,
    least_damped: Option<Mode>,
    parts: Vec<SweptSubsystem>,
}

#[derive(Clone, Debug, PartialEq)]
struct SweptSubsystem {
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

/// The responses of `system` at `frequencies` (Hz), after its stability is checked as
/// `if_unstable` says. Every subsystem equal, in matrices and geometry, to one of `reuse`
/// (swept at the same frequencies) is taken from there instead of being solved again, for
/// studies that change one parameter at a time.
pub fn sweep(
    system: &LinearSystem,
    frequencies: &[f64],
    method: Method,
    if_unstable: IfUnstable,
    reuse: Option<&Sweep>,
) -> Result<Sweep, ResponseError> {
    check_frequencies(frequencies)?;
    let known = reuse
        .filter(|r| r.frequencies == frequencies && r.outputs == system.matrices().co.nrows())
        .map_or(&[][..], |r| &r.parts);
    FrequencyResponse::reusing(system, method, if_unstable, known)?.sweep(frequencies)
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
        let levels = self
            .components
            .iter()
            .map(|&component| {
                let levels = self.frequencies.iter().map(|&f| track.psd(component, f));
                levels
                    .zip(&self.frequencies)
                    .map(|(level, &frequency)| {
                        if level >= 0.0 && level.is_finite() {
                            Ok(level)
                        } else {
                            Err(ResponseError::BadPsd {
                                component,
                                frequency,
                                value: level,
                            })
                        }
                    })
                    .collect()
            })
            .collect::<Result<Vec<Vec<f64>>, _>>()?;
        let parts: Vec<&Responses> = self
            .parts
            .iter()
            .filter_map(|p| p.responses.as_ref())
            .collect();
        let nf = self.frequencies.len();
        let power = values::output_power(&parts, &levels, self.outputs, nf);
        Ok(Spectra::new(self.frequencies.clone(), self.outputs, power))
    }

    /// The output acceleration PSDs (2πf)⁴·S_o for the temporal track spectrum `track`.
    pub fn acceleration_psd(&self, track: &TemporalSpectrum) -> Result<Spectra, ResponseError> {
        Ok(self.displacement_psd(track)?.acceleration())
    }
}

#[cfg(test)]
mod tests {
    use std::f64::consts::PI;

    use nalgebra::{DMatrix, DVector};
    use num_complex::Complex64;

    use super::*;
    use crate::geometry::GeometryError;
    use crate::model::{Declarations, InputInfo, Matrices, MatrixError, ModelInfo, TrackInput};
    use crate::spectra::{AxleCoherence, Track, TrackSpectrum};
    use crate::system::SystemError;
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

    /// The linear system of `model` at `speed` on `track`.
    fn system(info: &ModelInfo, model: &Matrices, speed: f64, track: &Track) -> LinearSystem {
        LinearSystem::new(info, model.clone(), speed, track).unwrap()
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
        let system = system(info, model, speed, track);
        sweep(&system, frequencies, method, IfUnstable::Fail, None).unwrap()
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
        let system = system(&info, &model, 1.0, &Track::default());
        for method in [Method::Hessenberg, Method::Direct] {
            let direct = |frequencies: &[f64], if_unstable| {
                sweep(&system, frequencies, method, if_unstable, None)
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
        let made = |model: &Matrices, speed: f64| {
            LinearSystem::new(&info, model.clone(), speed, &Track::default())
        };
        let mut model = base_excited(1.0, 1.0, 1.0);
        model.cu = DMatrix::zeros(1, 2);
        assert!(matches!(
            made(&model, 1.0),
            Err(SystemError::Matrix(
                _,
                MatrixError::Shape { name: "Cu", .. }
            ))
        ));
        let mut model = base_excited(1.0, 1.0, 1.0);
        model.k[(0, 0)] = f64::INFINITY;
        assert!(matches!(
            made(&model, 1.0),
            Err(SystemError::Matrix(
                _,
                MatrixError::NotFinite { name: "K", .. }
            ))
        ));
        let model = base_excited(1.0, 1.0, 1.0);
        assert!(matches!(
            made(&model, 0.0),
            Err(SystemError::Geometry(GeometryError::BadSpeed { .. }))
        ));
        let system = made(&model, 1.0).unwrap();
        assert!(matches!(
            sweep(&system, &[f64::NAN], Method::Auto, IfUnstable::Fail, None),
            Err(ResponseError::BadFrequency { .. })
        ));
        assert!(matches!(
            made(&base_excited(0.0, 1.0, 1.0), 1.0),
            Err(SystemError::Mass(ModeError::SingularMass { .. }))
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
        let system = system(&info, &model, speed, &fra5());
        let geometry = system.geometry();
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
        let system = system(&info, &changed, 5.0, &Track::default());
        let step = sweep(
            &system,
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
