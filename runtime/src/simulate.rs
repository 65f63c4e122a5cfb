//! Simulation of a linear model M·q̈ + C·q̇ + K·q = Ku·u + Cu·u̇ in time, from rest, two ways.
//!
//! With the state x = [q; q̇] and the inputs w = [u; u̇] (both known at every sample, u̇ exactly
//! from the track realisation), ẋ = A·x + B·w with A = [[0, I], [−M⁻¹K, −M⁻¹C]] and
//! B = [[0, 0], [M⁻¹Ku, M⁻¹Cu]].
//!
//! - [`simulate_exact`], used by `railride simulate`: the exact solution. A realisation is a
//!   finite sum of harmonics that repeats over the record, so the response is its periodic
//!   steady state plus the free vibration that makes it start from rest. The steady state of
//!   output o is Σ_j 2·Re(D_oj·e^{iω_j·t}), D_oj = Σ_e y_oe(f_j)·Z_ej, from the frequency
//!   response y_oe (any method of [`crate::response`]) and the realisation's amplitudes Z_ej,
//!   by one inverse FFT per output and per derivative. The free vibration is found mode by
//!   mode in the modal basis x = Φ·η: each mode η' = λ·η + g(t) from rest is
//!   η(t) = η_p(t) − η_p(0)·e^{λt}, η_p its periodic solution, whose value at t = 0 is a sum over
//!   the harmonics. No step is taken, so nothing is approximated at any rate: the cost is
//!   O(outputs·N·log N) for N samples, plus O(harmonics·inputs) for each mode still alive after
//!   the warm-up. It needs the modal basis that the modal frequency response accepts.
//! - [`simulate`], the fallback and the reference: the exact discretisation of the
//!   first-order system with a first-order hold of w. Between samples w is taken as linear, so one
//!   step of Δt is exactly x_{n+1} = Φ·x_n + Γ₀·w_n + Γ₁·(w_{n+1} − w_n), with Φ = e^{AΔt},
//!   Γ₀ = ∫₀^Δt e^{Aσ} dσ·B and Γ₁ = (1/Δt)·∫₀^Δt (Δt − σ)·e^{Aσ} dσ·B, all three read off one
//!   matrix exponential of [[A, B, 0], [0, 0, I/Δt], [0, 0, 0]]·Δt (Van Loan). The scheme is
//!   unconditionally stable and exact for piecewise-linear inputs, whatever the stiffness of the
//!   model; its only error is the hold's between samples (a factor sinc²(f·Δt) on an input
//!   component of frequency f), so it steps [`STEPS_PER_SAMPLE`] times per recorded sample.

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use realfft::RealFftPlanner;

use crate::comfort::Weighting;
use crate::first_order::input_matrices;
use crate::geometry::InputGeometry;
use crate::modal_basis::ModalBasis;
use crate::model::{Direction, Matrices, MatrixError};
use crate::modes::{self, ModeError, Stability};
use crate::operating_point::OperatingPoint;
use crate::realisation::{Harmonics, TrackInputs};
use crate::response::{FrequencyResponse, IfUnstable, Method, Responses};
use crate::signal::{self, ChannelFigures, ComfortBlock};
use crate::spectra::ComponentSet;

/// Why a simulation could not be run.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SimulationError {
    #[error(transparent)]
    Matrix(#[from] MatrixError),
    #[error(transparent)]
    Modes(#[from] ModeError),
    /// The inputs do not match the model.
    #[error("the model has {model} inputs, the track record {given}")]
    InputCount { model: usize, given: usize },
    /// The rate is not a positive number.
    #[error("the sampling rate must be a positive number of hertz, not {rate}")]
    BadRate { rate: f64 },
    /// The realisation, the responses and the geometry do not have the same excitations.
    #[error(
        "the realisation's track components are not those of the responses and the input geometry"
    )]
    Excitations,
    /// The responses given are not those of the realisation's frequencies or of every output.
    #[error(
        "the responses are at {frequencies} frequencies, the realisation has {harmonics} harmonics"
    )]
    ResponseGrid {
        frequencies: usize,
        harmonics: usize,
    },
    /// A response grew beyond the range of f64.
    #[error("the response is not finite at sample {sample}: is the model stable?")]
    NotFinite { sample: usize },
}

/// The responses of every output of a model, sample by sample at `rate` Hz.
#[derive(Clone, Debug, PartialEq)]
pub struct TimeResponse {
    pub rate: f64,
    /// Co·q, m (or rad): `displacement[output][sample]`.
    pub displacement: Vec<Vec<f64>>,
    /// Co·q̇, m/s.
    pub velocity: Vec<Vec<f64>>,
    /// Co·q̈, m/s².
    pub acceleration: Vec<Vec<f64>>,
}

/// The one-step matrices of the exact discretisation at step Δt = `step` s.
struct Discretisation {
    phi: DMatrix<f64>,
    gamma0: DMatrix<f64>,
    gamma1: DMatrix<f64>,
    /// ẋ = A·x + B·w, for the accelerations.
    a: DMatrix<f64>,
    b: DMatrix<f64>,
}

impl Discretisation {
    fn new(matrices: &Matrices, step: f64) -> Result<Discretisation, SimulationError> {
        let (n, r, _) = matrices.check()?;
        let a = modes::state_matrix(matrices)?;
        let (minv_ku, minv_cu) = input_matrices(matrices).map_err(ModeError::from)?;
        let mut b = DMatrix::zeros(2 * n, 2 * r);
        b.view_mut((n, 0), (n, r)).copy_from(&minv_ku);
        b.view_mut((n, r), (n, r)).copy_from(&minv_cu);
        let (s, w) = (2 * n, 2 * r);
        let mut augmented = DMatrix::zeros(s + 2 * w, s + 2 * w);
        augmented.view_mut((0, 0), (s, s)).copy_from(&(&a * step));
        augmented.view_mut((0, s), (s, w)).copy_from(&(&b * step));
        augmented.view_mut((s, s + w), (w, w)).fill_with_identity();
        let e = augmented.exp();
        Ok(Discretisation {
            phi: e.view((0, 0), (s, s)).into_owned(),
            gamma0: e.view((0, s), (s, w)).into_owned(),
            gamma1: e.view((0, s + w), (s, w)).into_owned(),
            a,
            b,
        })
    }
}

/// The time for the slowest decaying mode of a stable model to fall to 1e-6 of its start,
/// ln(10⁶)/min|Re λ| s: the warm-up a simulation from rest discards before its record. `None`
/// for a model that is not stable (no warm-up ends its start).
pub fn warm_up(matrices: &Matrices) -> Result<Option<f64>, SimulationError> {
    let found = modes::modes(matrices)?;
    if found.iter().any(|m| m.stability != Stability::Stable) {
        return Ok(None);
    }
    let slowest = found
        .iter()
        .map(|m| -m.eigenvalue.re)
        .fold(f64::INFINITY, f64::min);
    Ok(Some(if slowest.is_finite() {
        1e6_f64.ln() / slowest
    } else {
        0.0
    }))
}

/// Simulates the model from rest under the track `inputs` (one sample per step of 1/rate s),
/// keeping every `every`-th sample (at least 1) from sample `skip` on: the displacements,
/// velocities and accelerations of every output.
pub fn simulate(
    matrices: &Matrices,
    inputs: &TrackInputs,
    skip: usize,
    every: usize,
) -> Result<TimeResponse, SimulationError> {
    let (n, r, o) = matrices.check()?;
    if inputs.displacement.len() != r || inputs.velocity.len() != r {
        return Err(SimulationError::InputCount {
            model: r,
            given: inputs.displacement.len(),
        });
    }
    if !(inputs.rate.is_finite() && inputs.rate > 0.0) {
        return Err(SimulationError::BadRate { rate: inputs.rate });
    }
    let every = every.max(1);
    let samples = inputs.displacement.first().map_or(0, Vec::len);
    let d = Discretisation::new(matrices, 1.0 / inputs.rate)?;
    // The output rows: y = Co·q, Co·q̇, and Co·q̈ = Co·(A·x + B·w) over the velocity rows.
    let co = &matrices.co;
    // Every output row over the state: displacements, velocities and accelerations stacked.
    let mut rows = DMatrix::zeros(3 * o, 2 * n);
    rows.view_mut((0, 0), (o, n)).copy_from(co);
    rows.view_mut((o, n), (o, n)).copy_from(co);
    rows.view_mut((2 * o, 0), (o, 2 * n))
        .copy_from(&(co * d.a.rows(n, n)));
    let mut input_rows = DMatrix::zeros(3 * o, 2 * r);
    input_rows
        .view_mut((2 * o, 0), (o, 2 * r))
        .copy_from(&(co * d.b.rows(n, n)));
    let input_into = |k: usize, w: &mut DVector<f64>| {
        for i in 0..r {
            w[i] = inputs.displacement[i][k];
            w[r + i] = inputs.velocity[i][k];
        }
    };
    let kept = (skip..samples).step_by(every).count();
    let mut out = TimeResponse {
        rate: inputs.rate / every as f64,
        displacement: vec![Vec::with_capacity(kept); o],
        velocity: vec![Vec::with_capacity(kept); o],
        acceleration: vec![Vec::with_capacity(kept); o],
    };
    let mut x = DVector::<f64>::zeros(2 * n);
    let mut next = DVector::<f64>::zeros(2 * n);
    let (mut w, mut following) = (DVector::zeros(2 * r), DVector::zeros(2 * r));
    let mut y = DVector::<f64>::zeros(3 * o);
    if samples > 0 {
        input_into(0, &mut w);
    }
    // Γ₀ − Γ₁ multiplies w_n and Γ₁ multiplies w_{n+1}.
    let hold = &d.gamma0 - &d.gamma1;
    for k in 0..samples {
        if k >= skip && (k - skip).is_multiple_of(every) {
            if x.iter().any(|v| !v.is_finite()) {
                return Err(SimulationError::NotFinite { sample: k });
            }
            y.gemv(1.0, &rows, &x, 0.0);
            y.gemv(1.0, &input_rows, &w, 1.0);
            for j in 0..o {
                out.displacement[j].push(y[j]);
                out.velocity[j].push(y[o + j]);
                out.acceleration[j].push(y[2 * o + j]);
            }
        }
        if k + 1 < samples {
            input_into(k + 1, &mut following);
            next.gemv(1.0, &d.phi, &x, 0.0);
            next.gemv(1.0, &hold, &w, 1.0);
            next.gemv(1.0, &d.gamma1, &following, 1.0);
            std::mem::swap(&mut x, &mut next);
            std::mem::swap(&mut w, &mut following);
        }
    }
    Ok(out)
}

/// Adds to `out`, which holds the periodic steady state from sample `skip` on, the free
/// vibration that starts one subsystem (its modal `basis` and its `outputs`) from rest: each mode
/// η' = λ·η + g(t) has the periodic solution
/// η_p(t) = Σ_j P_j·e^{iω_j·t}/(iω_j − λ) + Q_j·e^{−iω_j·t}/(−iω_j − λ), with P_j and Q_j its
/// forcing at ±ω_j, so from rest η(t) = η_p(t) − η_p(0)·e^{λt}. Modes with Im λ < 0 are the
/// conjugates of those with Im λ > 0 and are counted through them; a mode whose e^{Re λ·t} is
/// below [`NEGLIGIBLE`] at the first recorded sample is left out.
fn add_start_from_rest(
    basis: &ModalBasis,
    outputs: &[usize],
    geometry: &InputGeometry,
    harmonics: &Harmonics,
    skip: usize,
    out: &mut TimeResponse,
) {
    let step = 1.0 / harmonics.rate;
    let recorded = harmonics.samples.saturating_sub(skip);
    let r = geometry.kinds().len();
    // U_kj = Σ_e w_ke·Z_ej·e^{−iω_j·τ_k}, the spectrum of input k, made when a mode needs it.
    let mut spectra: Option<Vec<Vec<Complex64>>> = None;
    for (mode, &lambda) in basis.values.iter().enumerate() {
        let start = (lambda * (skip as f64 * step)).exp();
        if lambda.im < 0.0 || start.norm() < NEGLIGIBLE {
            continue;
        }
        let spectra = spectra.get_or_insert_with(|| {
            (0..r)
                .map(|k| harmonics.input_spectrum(geometry, k))
                .collect()
        });
        // η_p(0): the forcing P_j = Σ_k (β₀ + iω·β₁)·U_kj at +ω_j and
        // Q_j = Σ_k (β₀ − iω·β₁)·Ū_kj at −ω_j, over the harmonics.
        let mut periodic = Complex64::default();
        for (j, &f) in harmonics.frequencies.iter().enumerate() {
            let iw = Complex64::new(0.0, 2.0 * PI * f);
            let (mut p, mut q) = (Complex64::default(), Complex64::default());
            for (k, u) in spectra.iter().enumerate() {
                let (b0, b1) = (basis.b0[(mode, k)], basis.b1[(mode, k)]);
                p += (b0 + iw * b1) * u[j];
                q += (b0 - iw * b1) * u[j].conj();
            }
            periodic += p / (iw - lambda) + q / (-iw - lambda);
        }
        // The free vibration −η_p(0)·e^{λt} over the samples where it is not negligible.
        let weight = if lambda.im > 0.0 { 2.0 } else { 1.0 };
        let decay = (lambda * step).exp();
        let lasting = if lambda.re < 0.0 {
            let samples = (NEGLIGIBLE / start.norm()).ln() / (lambda.re * step);
            (samples.ceil() as usize).min(recorded)
        } else {
            recorded
        };
        for &o in outputs {
            let cq = basis.co_q[(o, mode)];
            let cv = cq * lambda;
            for (series, c) in [
                (&mut out.displacement[o], cq),
                (&mut out.velocity[o], cv),
                (&mut out.acceleration[o], cv * lambda),
            ] {
                let mut z = -weight * c * periodic * start;
                for y in series.iter_mut().take(lasting) {
                    *y += z.re;
                    z *= decay;
                }
            }
        }
    }
}

/// The factor e^{Re λ·t} below which a mode's free vibration is left out of a record: its share
/// is below rounding.
const NEGLIGIBLE: f64 = 1e-17;

/// The periodic steady state of every output under the realisation `harmonics`, from sample
/// `skip` on: output o's displacement is Σ_j 2·Re(D_oj·e^{iω_j·t}) with D_oj = Σ_e y_oe(f_j)·Z_ej
/// (`responses` at the harmonics' frequencies), its velocity and acceleration those of iω·D and
/// −ω²·D; one inverse real FFT of each.
fn periodic_response(harmonics: &Harmonics, responses: &Responses, skip: usize) -> TimeResponse {
    let outputs = responses.outputs();
    let samples = harmonics.samples;
    let mut planner = RealFftPlanner::<f64>::new();
    let inverse = planner.plan_fft_inverse(samples);
    let mut spectrum = inverse.make_input_vec();
    let mut series = inverse.make_output_vec();
    let mut out = TimeResponse {
        rate: harmonics.rate,
        displacement: Vec::with_capacity(outputs),
        velocity: Vec::with_capacity(outputs),
        acceleration: Vec::with_capacity(outputs),
    };
    let mut d = vec![Complex64::default(); harmonics.bins.len()];
    for o in 0..outputs {
        d.fill(Complex64::default());
        for (e, (_, z)) in harmonics.amplitudes.iter().enumerate() {
            for (j, (d, z)) in d.iter_mut().zip(z).enumerate() {
                *d += responses.value(e, o, j) * z;
            }
        }
        for (power, target) in [
            (0, &mut out.displacement),
            (1, &mut out.velocity),
            (2, &mut out.acceleration),
        ] {
            spectrum.fill(Complex64::default());
            for ((&bin, &f), d) in harmonics.bins.iter().zip(&harmonics.frequencies).zip(&d) {
                spectrum[bin] = d * Complex64::new(0.0, 2.0 * PI * f).powi(power);
            }
            inverse
                .process(&mut spectrum, &mut series)
                .expect("buffer lengths of the planned transform");
            target.push(series[skip.min(samples)..].to_vec());
        }
    }
    out
}

/// Simulates a model exactly from rest under the realisation `harmonics`, given its frequency
/// `response` (whose modal bases start it from rest) and its `responses` at the harmonics'
/// frequencies, recording every sample from `skip` on (see the module documentation); `None`
/// where a subsystem's modal basis was refused.
pub fn simulate_exact(
    response: &FrequencyResponse,
    geometry: &InputGeometry,
    harmonics: &Harmonics,
    responses: &Responses,
    skip: usize,
) -> Result<Option<TimeResponse>, SimulationError> {
    let components: Vec<_> = harmonics.amplitudes.iter().map(|(c, _)| *c).collect();
    if components != geometry.components() || responses.components() != components {
        return Err(SimulationError::Excitations);
    }
    if responses.frequencies() != harmonics.frequencies.len() {
        return Err(SimulationError::ResponseGrid {
            frequencies: responses.frequencies(),
            harmonics: harmonics.frequencies.len(),
        });
    }
    let Some(bases) = response.modal_bases() else {
        return Ok(None);
    };
    let mut out = periodic_response(harmonics, responses, skip);
    for (subsystem, basis) in bases {
        add_start_from_rest(
            basis,
            &subsystem.outputs,
            geometry,
            harmonics,
            skip,
            &mut out,
        );
    }
    if let Some(sample) = out
        .acceleration
        .iter()
        .chain(&out.displacement)
        .find_map(|a| a.iter().position(|v| !v.is_finite()))
    {
        return Err(SimulationError::NotFinite { sample });
    }
    Ok(Some(out))
}

/// The steps per recorded sample of the first-order-hold simulation, where the exact modal one
/// is refused: the hold then attenuates the highest frequency of a record (half its rate) by
/// sinc²(1/10), 3 %, and the car body's band (below 20 Hz at 200 Hz) by less than 0.2 %.
pub const STEPS_PER_SAMPLE: usize = 5;

/// The lowest frequency of the track realisations, Hz: that of the ride analysis.
pub const BAND_START: f64 = 0.5;

/// A simulated run of a model over one realisation of a track, with the time-domain figures of
/// every output and the EN 12299 mean comfort of every place.
#[derive(Clone, Debug, PartialEq)]
pub struct SimulatedRide {
    /// The record's rate, Hz, and the realisation's band (fmin, fmax), Hz.
    pub rate: f64,
    pub band: (f64, f64),
    /// The discarded start from rest, s (see [`warm_up`]).
    pub warm_up: f64,
    pub seed: u64,
    /// The Welch segment of the figures' PSDs, s: the one asked for, or the whole record where
    /// that is shorter.
    pub segment: f64,
    /// The accelerations of the outputs over the record, m/s².
    pub response: TimeResponse,
    /// Each output's figures, in the model's order; `None` for an output that the track
    /// components that enter do not reach (its record is exactly zero).
    pub outputs: Vec<Option<SimulatedOutput>>,
    /// Each place's comfort, in the model's order; `None` for a place none of whose outputs
    /// responds.
    pub places: Vec<Option<SimulatedPlace>>,
}

/// The figures of one output's simulated acceleration.
#[derive(Clone, Debug, PartialEq)]
pub struct SimulatedOutput {
    /// The rms the PSD predicts over the band and frequency grid of the realisation, m/s².
    pub rms_psd: f64,
    /// The record's figures, as of a measured one.
    pub figures: ChannelFigures,
}

/// The EN 12299 mean comfort of one place (its vertical output weighted by Wb, its lateral one by
/// Wd, no longitudinal one: x = 0).
#[derive(Clone, Debug, PartialEq)]
pub struct SimulatedPlace {
    pub blocks: Vec<ComfortBlock>,
    /// The mean of the blocks' N_MV.
    pub n_mv_mean: f64,
    /// `ride`'s estimate 6·√(a_wy² + a_wz²) from the PSD's ISO 2631-1 weighted rms over the same
    /// band, to compare.
    pub n_mv_estimate: f64,
}

/// What a simulated run records and how its record is analysed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunSettings {
    /// The record after the warm-up, s.
    pub duration: f64,
    /// The seed of the track realisation.
    pub seed: u64,
    /// The record's rate, Hz.
    pub rate: f64,
    /// The Welch segment, s (shortened to the record where it is longer).
    pub segment: f64,
}

impl Default for RunSettings {
    /// 300 s (one EN 12299 block) at 200 Hz, seed 1, 10-s Welch segments.
    fn default() -> RunSettings {
        RunSettings {
            duration: 300.0,
            seed: 1,
            rate: 200.0,
            segment: signal::WELCH_SEGMENT,
        }
    }
}

/// Simulates `point` over one realisation of its track, as `settings` say, and analyses the
/// record; the realisation spans [`BAND_START`] to min(100 Hz, rate/2). `progress` is told the
/// fraction of the work done, between 0 and 1, after each stage.
pub fn simulated_ride(
    point: &OperatingPoint,
    settings: &RunSettings,
    progress: &mut dyn FnMut(f64),
) -> Result<SimulatedRide, SimulatedRideError> {
    let RunSettings {
        duration,
        seed,
        rate,
        segment,
    } = *settings;
    if !(rate.is_finite() && rate > 0.0) {
        return Err(SimulationError::BadRate { rate }.into());
    }
    let info = point.info();
    // An output that the track does not reach has a zero record: no crest factor, no share of
    // N_MV worth a word. It is left out, and a run that reaches no output is refused.
    let silent = point.silent_outputs();
    if silent.len() == info.outputs.len() {
        return Err(SimulatedRideError::NoResponse {
            outputs: point.output_names(silent),
            components: point.track().components(),
        });
    }
    let (matrices, geometry) = (point.matrices(), point.geometry());
    // Refuses a vehicle that is not stable before any work: its run never settles.
    let response = point.response(Method::Auto, IfUnstable::Fail)?;
    let warm = warm_up(matrices)?.unwrap_or(0.0);
    let band = (BAND_START, (rate / 2.0).min(100.0));
    // The record's samples, and before them at least the warm-up, in all a length whose
    // factors are 2, 3 and 5 only, for the FFTs.
    let recorded = (duration * rate).round().max(1.0) as usize;
    let samples = fft_friendly(recorded + (warm * rate).ceil() as usize);
    let skip = samples - recorded;
    let warm = skip as f64 / rate;
    let harmonics = crate::realisation::track_harmonics(
        point.spectrum(),
        geometry,
        band.0,
        band.1,
        rate,
        samples,
        seed,
    )?;
    // The responses at the realisation's own frequencies: the steady state of the run, and the
    // prediction, so that both sum the same components.
    let sweep = response.sweep(&harmonics.frequencies)?;
    // The stages' shares of the work, roughly as measured on rajdhani37: the sweep a quarter,
    // the record a quarter, the analysis of outputs and places the rest.
    progress(0.25);
    // Exact; where a modal basis is refused, the first-order hold at five steps per sample of
    // the same realisation (the same harmonics on a finer time grid).
    let exact = simulate_exact(&response, geometry, &harmonics, &sweep.responses(), skip)?;
    let record = match exact {
        Some(record) => record,
        None => simulate(
            matrices,
            &harmonics.inputs(geometry, STEPS_PER_SAMPLE),
            skip * STEPS_PER_SAMPLE,
            STEPS_PER_SAMPLE,
        )?,
    };
    progress(0.5);
    let spacing = rate / samples as f64;
    let grid = &harmonics.frequencies;
    let predicted = point.acceleration_psd(&sweep)?;
    let segment = ((segment * rate).round() as usize).min(recorded);
    // The ISO 2631-1 weighted rms each output's PSD predicts, for the N_MV estimate.
    let psd_weighted: Vec<f64> = info
        .outputs
        .iter()
        .enumerate()
        .map(|(o, output)| {
            let w = Weighting::for_direction(output.direction);
            let sum: f64 = grid
                .iter()
                .zip(predicted.output(o))
                .map(|(&f, g)| w.magnitude(f).powi(2) * g)
                .sum();
            (sum * spacing).sqrt()
        })
        .collect();
    let stages = (info.outputs.len() + info.declarations.places.len()).max(1) as f64;
    let mut done = 0.0;
    let mut outputs = Vec::new();
    for (o, output) in info.outputs.iter().enumerate() {
        if silent.contains(&o) {
            outputs.push(None);
            continue;
        }
        outputs.push(Some(SimulatedOutput {
            rms_psd: (predicted.output(o).iter().sum::<f64>() * spacing).sqrt(),
            figures: signal::channel_figures(
                &record.acceleration[o],
                std::slice::from_ref(&(0..record.acceleration[o].len())),
                record.rate,
                output.direction,
                segment,
            )?,
        }));
        done += 1.0;
        progress(0.5 + 0.5 * done / stages);
    }
    let mut places = Vec::new();
    for place in info.declarations.places {
        // A silent output is a direction without motion, as the missing longitudinal one is;
        // a place that the track does not reach at all has no comfort to judge.
        let responding = |direction| {
            info.place_output(place, direction)
                .filter(|o| !silent.contains(o))
        };
        if responding(Direction::Lateral).is_none() && responding(Direction::Vertical).is_none() {
            places.push(None);
            continue;
        }
        let of = |direction: Direction, weighting: Weighting| {
            responding(direction)
                .map(|o| signal::weighted(&record.acceleration[o], record.rate, weighting))
                .transpose()
        };
        let zero = vec![0.0; record.acceleration[0].len()];
        let y = of(Direction::Lateral, Weighting::Wd)?.unwrap_or_else(|| zero.clone());
        let z = of(Direction::Vertical, Weighting::Wb)?.unwrap_or(zero);
        let blocks = signal::mean_comfort(None, &y, &z, record.rate)?;
        let n_mv_mean = blocks.iter().map(|b| b.n_mv).sum::<f64>() / blocks.len() as f64;
        let estimated = |direction| {
            info.place_output(place, direction)
                .map_or(0.0, |o| psd_weighted[o])
        };
        let n_mv_estimate = crate::comfort::n_mv_estimate(
            0.0,
            estimated(Direction::Lateral),
            estimated(Direction::Vertical),
        );
        places.push(Some(SimulatedPlace {
            blocks,
            n_mv_mean,
            n_mv_estimate,
        }));
        done += 1.0;
        progress(0.5 + 0.5 * done / stages);
    }
    Ok(SimulatedRide {
        rate: record.rate,
        band,
        warm_up: warm,
        seed,
        segment: segment as f64 / record.rate,
        response: record,
        outputs,
        places,
    })
}

/// The smallest n' ≥ n whose prime factors are 2, 3 and 5 (an FFT of that length is fast).
fn fft_friendly(n: usize) -> usize {
    (n.max(1)..)
        .find(|&m| {
            let mut m = m;
            for p in [2, 3, 5] {
                while m % p == 0 {
                    m /= p;
                }
            }
            m == 1
        })
        .unwrap_or(n)
}

/// Why a simulated ride could not be run.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SimulatedRideError {
    #[error(transparent)]
    Simulation(#[from] SimulationError),
    #[error(transparent)]
    Response(#[from] crate::response::ResponseError),
    #[error(transparent)]
    Realisation(#[from] crate::realisation::RealisationError),
    #[error(transparent)]
    Signal(#[from] signal::SignalError),
    #[error(transparent)]
    Band(#[from] crate::bands::BandError),
    /// No output responds to the track components that enter: every record would be zero, and
    /// a zero record has no crest factor, no N_MV worth a word.
    #[error(
        "the track components that enter ({}) reach none of the outputs ({}): a run has \
         nothing to record",
        components.phrase(),
        outputs.join(", ")
    )]
    NoResponse {
        outputs: Vec<&'static str>,
        components: ComponentSet,
    },
}

impl SimulatedRideError {
    /// Whether the run was refused because the vehicle is not stable.
    pub fn is_not_stable(&self) -> bool {
        matches!(self, SimulatedRideError::Response(e) if e.is_not_stable())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// A mass m on a spring k and damper c to a base that moves as u, one output q.
    fn one_dof(m: f64, c: f64, k: f64, cu: f64) -> Matrices {
        let one = |x: f64| DMatrix::from_element(1, 1, x);
        Matrices {
            m: one(m),
            c: one(c),
            k: one(k),
            ku: one(k),
            cu: one(cu),
            static_load: DVector::zeros(1),
            co: one(1.0),
            input_positions: vec![0.0],
        }
    }

    fn record(rate: f64, samples: usize, u: impl Fn(f64) -> (f64, f64)) -> TrackInputs {
        let (displacement, velocity): (Vec<f64>, Vec<f64>) =
            (0..samples).map(|n| u(n as f64 / rate)).unzip();
        TrackInputs {
            rate,
            displacement: vec![displacement],
            velocity: vec![velocity],
        }
    }

    static VERTICAL: [crate::model::InputInfo; 1] = [crate::model::InputInfo {
        name: "u",
        description: "",
        kind: crate::TrackInput::Vertical,
    }];

    /// [`simulate_exact`] of a model with one vertical input at 10 m/s, its responses swept at
    /// the harmonics' frequencies.
    fn exact(model: &Matrices, harmonics: &Harmonics, skip: usize) -> TimeResponse {
        let info = crate::model::ModelInfo {
            name: "test",
            description: "test",
            declarations: crate::model::Declarations::NONE,
            coordinates: &[],
            inputs: &VERTICAL,
            outputs: &[],
            parameters: &[],
        };
        let track = crate::spectra::Track::default();
        let system = crate::system::LinearSystem::new(&info, model.clone(), 10.0, &track).unwrap();
        let response = FrequencyResponse::new(&system, Method::Auto, IfUnstable::Fail).unwrap();
        let sweep = response.sweep(&harmonics.frequencies).unwrap();
        simulate_exact(
            &response,
            system.geometry(),
            harmonics,
            &sweep.responses(),
            skip,
        )
        .unwrap()
        .unwrap()
    }

    #[test]
    fn harmonic_steady_state_equals_the_frequency_response() {
        let (m, c, k) = (400.0, 1500.0, 2.0e5);
        let model = one_dof(m, c, k, c);
        let (f, rate) = (1.5, 10_000.0);
        let w = 2.0 * PI * f;
        let warm = warm_up(&model).unwrap().unwrap();
        assert!((warm - 1e6_f64.ln() / (c / (2.0 * m))).abs() < 1e-9 * warm);
        let samples = ((warm + 4.0) * rate) as usize;
        let inputs = record(rate, samples, |t| ((w * t).sin(), w * (w * t).cos()));
        let skip = (warm * rate).ceil() as usize;
        let response = simulate(&model, &inputs, skip, 1).unwrap();
        // q = Re(H·e^{iωt})/i with H = (k + icω)/(k − mω² + icω): fit a·sin + b·cos.
        let h = num_complex::Complex64::new(k, c * w)
            / num_complex::Complex64::new(k - m * w * w, c * w);
        let y = &response.displacement[0];
        let mut worst: f64 = 0.0;
        for (i, value) in y.iter().enumerate() {
            let t = (skip + i) as f64 / rate;
            let exact = (h * num_complex::Complex64::from_polar(1.0, w * t)).im;
            worst = worst.max((value - exact).abs());
        }
        assert!(worst <= 1e-6 * h.norm(), "{worst:e} of {}", h.norm());
        // The acceleration is −ω² times the displacement in the steady state. It is computed
        // from the equation of motion, where q's error enters times k/m, 5.6·ω² here.
        let a = &response.acceleration[0];
        for (i, value) in a.iter().enumerate().step_by(997) {
            let t = (skip + i) as f64 / rate;
            let exact = -w * w * (h * num_complex::Complex64::from_polar(1.0, w * t)).im;
            assert!(
                (value - exact).abs() <= 1e-5 * w * w * h.norm(),
                "{value} vs {exact}"
            );
        }
    }

    #[test]
    fn impulse_response_is_the_velocity_of_the_step_response() {
        // A unit base step through the spring alone (Cu = 0) is a step force k: held exactly by
        // the first-order hold. Its velocity is k·h(t), h the impulse response
        // e^{−ζω_n·t}·sin(ω_d·t)/(m·ω_d), and its displacement 1 − e^{−ζω_n·t}·(cos ω_d·t +
        // ζ/√(1 − ζ²)·sin ω_d·t).
        let (m, c, k) = (2.0, 1.2, 800.0);
        let model = one_dof(m, c, k, 0.0);
        let rate = 1000.0;
        let inputs = record(rate, 3000, |_| (1.0, 0.0));
        let response = simulate(&model, &inputs, 0, 1).unwrap();
        let wn = (k / m).sqrt();
        let zeta = c / (2.0 * (k * m).sqrt());
        let wd = wn * (1.0 - zeta * zeta).sqrt();
        let mut worst: f64 = 0.0;
        for n in 0..3000 {
            let t = n as f64 / rate;
            let decay = (-zeta * wn * t).exp();
            let impulse = k * decay * (wd * t).sin() / (m * wd);
            let step =
                1.0 - decay * ((wd * t).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * t).sin());
            let peak = k / (m * wd);
            worst = worst.max((response.velocity[0][n] - impulse).abs() / peak);
            worst = worst.max((response.displacement[0][n] - step).abs());
        }
        assert!(worst <= 1e-6, "{worst:e}");
    }

    #[test]
    fn decimation_skip_and_errors() {
        let model = one_dof(1.0, 1.0, 100.0, 0.0);
        let inputs = record(100.0, 1000, |_| (1.0, 0.0));
        let all = simulate(&model, &inputs, 0, 1).unwrap();
        let some = simulate(&model, &inputs, 10, 3).unwrap();
        assert_eq!(some.rate, 100.0 / 3.0);
        assert_eq!(some.displacement[0].len(), (10..1000).step_by(3).count());
        assert_eq!(some.displacement[0][1], all.displacement[0][13]);
        let mut wrong = inputs.clone();
        wrong.displacement.push(vec![0.0; 1000]);
        wrong.velocity.push(vec![0.0; 1000]);
        assert!(matches!(
            simulate(&model, &wrong, 0, 1),
            Err(SimulationError::InputCount { .. })
        ));
        // Negative damping: no warm-up ends.
        assert_eq!(warm_up(&one_dof(1.0, -1.0, 100.0, 0.0)).unwrap(), None);
    }

    #[test]
    fn the_exact_simulation_has_the_harmonic_steady_state() {
        // One harmonic of a 1-DOF base excitation at only 20 samples per period: the record
        // after the warm-up is the frequency response's steady state to rounding.
        let (m, c, k) = (400.0, 1500.0, 2.0e5);
        let model = one_dof(m, c, k, c);
        let (rate, samples, bin) = (100.0, 4000, 200);
        let f = bin as f64 * rate / samples as f64;
        let w = 2.0 * PI * f;
        let z = Complex64::from_polar(0.5, 0.3);
        let harmonics = Harmonics {
            rate,
            samples,
            bins: vec![bin],
            frequencies: vec![f],
            amplitudes: vec![(crate::Component::Vertical, vec![z])],
        };
        let skip = 3000;
        let response = exact(&model, &harmonics, skip);
        let h = Complex64::new(k, c * w) / Complex64::new(k - m * w * w, c * w);
        for (i, q) in response.displacement[0].iter().enumerate() {
            let t = (skip + i) as f64 / rate;
            let exact = (h * z * Complex64::from_polar(2.0, w * t)).re;
            assert!((q - exact).abs() <= 1e-9 * h.norm(), "{q} vs {exact}");
            let a = response.acceleration[0][i];
            assert!((a + w * w * exact).abs() <= 1e-8 * w * w * h.norm(), "{a}");
        }
    }

    #[test]
    fn the_exact_simulation_starts_from_rest_as_the_dense_one() {
        // A two-mass model under a realisation, from the first sample on (no warm-up, so the
        // free vibration of the start from rest is all in the record): the exact solution at
        // 200 Hz against the first-order hold at 4 kHz, whose error is (ω·Δt)²/12 at most.
        let model = Matrices {
            m: DMatrix::from_diagonal(&DVector::from_vec(vec![400.0, 40.0])),
            c: DMatrix::from_row_slice(2, 2, &[1500.0, -1500.0, -1500.0, 1550.0]),
            k: DMatrix::from_row_slice(2, 2, &[2e4, -2e4, -2e4, 2e5]),
            ku: DMatrix::from_row_slice(2, 1, &[0.0, 1.8e5]),
            cu: DMatrix::from_row_slice(2, 1, &[0.0, 50.0]),
            static_load: DVector::zeros(2),
            co: DMatrix::from_row_slice(1, 2, &[1.0, 0.0]),
            input_positions: vec![0.0],
        };
        let track = "fra:4"
            .parse::<crate::spectra::TrackSpectrum>()
            .unwrap()
            .at_speed(10.0)
            .unwrap();
        let profile = crate::spectra::Track::default();
        let geometry = InputGeometry::new(
            &[crate::TrackInput::Vertical],
            &[0.0],
            10.0,
            profile.components(),
            profile.coherence(),
        )
        .unwrap();
        let (seconds, coarse, fine) = (40.0, 200.0, 4000.0);
        let harmonics = crate::realisation::track_harmonics(
            &track,
            &geometry,
            0.5,
            10.0,
            coarse,
            (seconds * coarse) as usize,
            3,
        )
        .unwrap();
        let every = (fine / coarse) as usize;
        let dense = simulate(&model, &harmonics.inputs(&geometry, every), 0, every).unwrap();
        let modal = exact(&model, &harmonics, 0);
        for (a, b) in [
            (&modal.displacement[0], &dense.displacement[0]),
            (&modal.velocity[0], &dense.velocity[0]),
            (&modal.acceleration[0], &dense.acceleration[0]),
        ] {
            assert_eq!(a.len(), b.len());
            let rms = (b.iter().map(|v| v * v).sum::<f64>() / b.len() as f64).sqrt();
            let worst = a
                .iter()
                .zip(b)
                .map(|(x, y)| (x - y).abs())
                .fold(0.0, f64::max);
            assert!(worst <= 1e-3 * rms, "{worst:e} of rms {rms:e}");
            // From rest: nothing at t = 0, although the steady state is not zero there.
            assert!(a[0].abs() <= 1e-12 * rms, "{:e}", a[0]);
        }
    }
}
