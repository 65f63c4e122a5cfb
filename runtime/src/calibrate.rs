//! A model against a measured record, and the model calibrated on it: the acceleration PSDs the
//! model predicts at the record's Welch frequencies, the misfit between both (the rms of
//! log10 of their ratio over a band), and a fit of chosen parameters, and of the track
//! spectrum's level, by the Whittle likelihood of the Welch estimates (unbiased for any number
//! of averaged segments), from a scan along each parameter and a descent on one-third-octave
//! band powers, by Levenberg–Marquardt on the exact parameter derivatives of the generated code
//! ([`crate::sensitivity::psd_derivatives`]); with what the record identifies, and whether the
//! model explains it at all ([`statistics`]).

use std::f64::consts::PI;

use num_complex::Complex64;

pub mod statistics;

pub use statistics::{Identification, UNDETERMINED_LN, digamma, log10_welch_scatter, trigamma};

use crate::operating_point::OperatingPoint;
use crate::response::{IfUnstable, Method, ResponseError};
use crate::spectra::ComponentSet;
use crate::system::SystemError;

/// Why a comparison or a fit could not be made.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CalibrationError {
    #[error(transparent)]
    Response(#[from] ResponseError),
    #[error(transparent)]
    System(#[from] SystemError),
    #[error(transparent)]
    Study(#[from] crate::sensitivity::StudyError),
    /// A PSD that is not positive where its logarithm is taken.
    #[error(
        "the {which} PSD of {output} is {value} at {frequency} Hz: its logarithm does not exist"
    )]
    NotPositive {
        which: &'static str,
        output: String,
        frequency: f64,
        value: f64,
    },
    /// A compared output that the track components that enter do not reach.
    #[error(
        "{output} does not respond to the track components that enter ({}): there is no \
         prediction to compare with",
        components.phrase()
    )]
    NoResponse {
        output: &'static str,
        components: ComponentSet,
    },
    /// A band that starts too low for the Welch window around its first frequency.
    #[error(
        "the band starts at {fmin} Hz, where the Welch window reaches 0 Hz: start at {least} Hz or more, or take longer segments"
    )]
    LowBand { fmin: f64, least: f64 },
    /// No frequency of the record in the band.
    #[error("no frequency of the record lies in {fmin}–{fmax} Hz")]
    EmptyBand { fmin: f64, fmax: f64 },
    /// A parameter to fit starts at zero or below, where its logarithm, the fit's variable,
    /// does not exist.
    #[error("parameter {name} is {value}: a fit moves a positive value by factors")]
    NotPositiveParameter { name: String, value: f64 },
    /// The starting point itself cannot be analysed (unstable, singular).
    #[error("the starting point cannot be analysed: {0}")]
    Start(String),
}

/// The acceleration PSD of each of `outputs` at `point` at `frequencies` (Hz),
/// `[output][frequency]`, (m/s²)²/Hz; an error for a vehicle that is not stable, which has no
/// steady-state spectrum to compare, and for an output that the track does not reach.
pub fn predicted_psd(
    point: &OperatingPoint,
    outputs: &[usize],
    frequencies: &[f64],
) -> Result<Vec<Vec<f64>>, CalibrationError> {
    if let Some(&o) = outputs.iter().find(|o| point.silent_outputs().contains(o)) {
        return Err(CalibrationError::NoResponse {
            output: point.info().outputs[o].name,
            components: point.track().components(),
        });
    }
    let swept = point
        .response(Method::Auto, IfUnstable::Fail)?
        .sweep(frequencies)?;
    let psd = point.acceleration_psd(&swept)?;
    Ok(outputs.iter().map(|&o| psd.output(o).to_vec()).collect())
}

/// Fine samples per Welch bin, and the bins on each side, of [`WelchWindow`].
const SUBDIVISIONS: usize = 4;
const SPAN: usize = 4;

/// What a Welch estimate (Hann segments of L samples at `rate` Hz, see [`crate::signal::welch`])
/// of a process with the one-sided PSD G expects at its frequency f_k:
/// ∫ G(f)·|W(f − f_k)|² df / (rate·Σw²), W the Hann window's transform. A predicted PSD compared
/// with a measured Welch PSD must be seen through this window: a resonance narrower than
/// the resolution rate/L is spread over the window's main lobe, and a notch filled by its side
/// lobes, in the estimate. G is sampled every Δf/4 over ±4 bins around each f_k (the window's
/// main lobe is ±2 bins, its side lobes fall off as the sixth power), the weights normalised to
/// a sum of one.
#[derive(Clone, Debug, PartialEq)]
pub struct WelchWindow {
    /// The bin spacing rate/L, Hz.
    step: f64,
    /// The weight of G at f_k + (j − SPAN·SUBDIVISIONS)·step/SUBDIVISIONS.
    weights: Vec<f64>,
}

impl WelchWindow {
    /// The window of Hann segments of `segment` samples at `rate` Hz.
    pub fn new(segment: usize, rate: f64) -> WelchWindow {
        let step = rate / segment as f64;
        let l = segment as f64;
        // |W(ν)|² of w_n = 1/2 − 1/2·cos(2πn/L): three Dirichlet kernels
        // D(ν) = Σ e^{−2πiνn/rate} = e^{−iπν(L−1)/rate}·sin(πνL/rate)/sin(πν/rate).
        let dirichlet = |nu: f64| {
            let x = PI * nu / rate;
            let magnitude = if x.abs() < 1e-12 {
                l
            } else {
                (x * l).sin() / x.sin()
            };
            Complex64::from_polar(magnitude, -x * (l - 1.0))
        };
        let half = (SPAN * SUBDIVISIONS) as isize;
        let mut weights: Vec<f64> = (-half..=half)
            .map(|j| {
                let nu = j as f64 * step / SUBDIVISIONS as f64;
                (dirichlet(nu) * 0.5 - dirichlet(nu - step) * 0.25 - dirichlet(nu + step) * 0.25)
                    .norm_sqr()
            })
            .collect();
        let sum: f64 = weights.iter().sum();
        weights.iter_mut().for_each(|w| *w /= sum);
        WelchWindow { step, weights }
    }

    /// The fine frequencies at which G is needed for the Welch `frequencies` (consecutive bins
    /// of this window's spacing), Hz; an error where the lowest would not be positive.
    pub fn fine_frequencies(&self, frequencies: &[f64]) -> Result<Vec<f64>, CalibrationError> {
        let first = frequencies.first().copied().unwrap_or(0.0);
        let low = first - SPAN as f64 * self.step;
        if low <= 0.0 {
            return Err(CalibrationError::LowBand {
                fmin: first,
                least: (SPAN as f64 + 1.0) * self.step,
            });
        }
        let count = (frequencies.len().max(1) - 1 + 2 * SPAN) * SUBDIVISIONS + 1;
        let fine = self.step / SUBDIVISIONS as f64;
        Ok((0..count).map(|i| low + i as f64 * fine).collect())
    }

    /// The expected Welch estimate at each of the `bins` frequencies from G at their
    /// [`WelchWindow::fine_frequencies`].
    pub fn smooth(&self, fine: &[f64], bins: usize) -> Vec<f64> {
        (0..bins)
            .map(|k| {
                let start = k * SUBDIVISIONS;
                fine[start..start + self.weights.len()]
                    .iter()
                    .zip(&self.weights)
                    .map(|(g, w)| g * w)
                    .sum()
            })
            .collect()
    }
}

/// The PSDs [`predicted_psd`] expects a Welch estimate of segments of `segment` samples at
/// `rate` Hz to show at its `frequencies` (see [`WelchWindow`]).
pub fn predicted_welch_psd(
    point: &OperatingPoint,
    outputs: &[usize],
    frequencies: &[f64],
    window: &WelchWindow,
) -> Result<Vec<Vec<f64>>, CalibrationError> {
    let fine = window.fine_frequencies(frequencies)?;
    Ok(predicted_psd(point, outputs, &fine)?
        .iter()
        .map(|g| window.smooth(g, frequencies.len()))
        .collect())
}

/// The rms of log10(measured/predicted) over paired PSD values at `frequencies`, of the output
/// `output` (named in errors).
pub fn log_misfit(
    output: &str,
    frequencies: &[f64],
    measured: &[f64],
    predicted: &[f64],
) -> Result<f64, CalibrationError> {
    let mut sum = 0.0;
    for ((&f, &m), &p) in frequencies.iter().zip(measured).zip(predicted) {
        for (which, value) in [("measured", m), ("predicted", p)] {
            if !(value > 0.0 && value.is_finite()) {
                return Err(CalibrationError::NotPositive {
                    which,
                    output: output.to_string(),
                    frequency: f,
                    value,
                });
            }
        }
        sum += (m / p).log10().powi(2);
    }
    Ok((sum / frequencies.len().max(1) as f64).sqrt())
}

/// The indices of `frequencies` inside [fmin, fmax]; an error where there is none.
pub fn band_indices(
    frequencies: &[f64],
    fmin: f64,
    fmax: f64,
) -> Result<Vec<usize>, CalibrationError> {
    let inside: Vec<usize> = (0..frequencies.len())
        .filter(|&i| (fmin..=fmax).contains(&frequencies[i]))
        .collect();
    if inside.is_empty() {
        return Err(CalibrationError::EmptyBand { fmin, fmax });
    }
    Ok(inside)
}

/// The band compared unless the caller says otherwise, Hz: the car body's band, below the
/// frequencies where sensors' noise and their mounting dominate a floor record.
pub const COMPARED_BAND: (f64, f64) = (0.5, 40.0);

/// The highest compared frequency as a fraction of the record's rate: near the Nyquist frequency
/// a Welch estimate is not the PSD (its last bin counts once, and a prediction seen through the
/// window reaches past rate/2).
pub const HIGHEST: f64 = 0.45;

/// The highest compared frequency of a resampled record as a fraction of the file's own mean
/// rate: the interpolation of jittered steps keeps 95 % of the PSD up to a fifth of that rate,
/// less above.
pub const RESAMPLED: f64 = 0.2;

/// Why a band cannot be compared.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum BandChoiceError {
    /// The top is too near the record's Nyquist frequency.
    #[error(
        "{fmax} Hz: at most {highest} Hz for a record at {rate} Hz (near the Nyquist frequency a Welch estimate is not the PSD)"
    )]
    AboveHighest { fmax: f64, highest: f64, rate: f64 },
    /// The bottom is not below the top.
    #[error("{fmin} Hz is not below {fmax} Hz")]
    Reversed { fmin: f64, fmax: f64 },
}

/// The band compared of a record at `rate` Hz (resampled from a file at `resampled_from` Hz,
/// if it was): from `fmin` to `fmax`, or by default to [`COMPARED_BAND`]'s top, 0.4 × the rate
/// (below 100 Hz) or [`RESAMPLED`] × the file's mean rate, whichever is least; `fmax` at most
/// [`HIGHEST`] × the rate.
pub fn compared_band(
    fmin: f64,
    fmax: Option<f64>,
    rate: f64,
    resampled_from: Option<f64>,
) -> Result<(f64, f64), BandChoiceError> {
    let fmax = match fmax {
        Some(f) if f > HIGHEST * rate => {
            return Err(BandChoiceError::AboveHighest {
                fmax: f,
                highest: HIGHEST * rate,
                rate,
            });
        }
        Some(f) => f,
        None => {
            let f = COMPARED_BAND.1.min(0.4 * rate);
            resampled_from.map_or(f, |mean| f.min(RESAMPLED * mean))
        }
    };
    if fmin >= fmax {
        return Err(BandChoiceError::Reversed { fmin, fmax });
    }
    Ok((fmin, fmax))
}

/// The measured PSDs of a record's channels matched to model outputs, at the record's Welch
/// frequencies inside the band compared: what [`fit`] and a comparison take.
#[derive(Clone, Debug, PartialEq)]
pub struct MeasuredSpectra {
    /// The record's length (of the samples that exist), s.
    pub duration: f64,
    /// The band compared, Hz.
    pub band: (f64, f64),
    /// The Welch segment as used (no longer than the record's longest piece), s.
    pub segment: f64,
    /// The output each channel is, in the channels' order.
    pub outputs: Vec<usize>,
    /// The Welch frequencies inside the band, Hz.
    pub frequencies: Vec<f64>,
    /// `[channel][frequency]`, (m/s²)²/Hz.
    pub psd: Vec<Vec<f64>>,
    /// The window of the Welch estimate, through which a prediction is seen.
    pub window: WelchWindow,
    /// The estimates' equivalent degrees of freedom.
    pub degrees_of_freedom: f64,
}

/// Why a record's spectra could not be taken.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SpectraError {
    #[error(transparent)]
    Signal(#[from] crate::signal::SignalError),
    /// No Welch frequency, or only one, in the band.
    #[error(
        "{fmin}–{fmax} Hz holds {count} Welch frequency ({spacing:.3} Hz apart with {segment:.3}-s segments): widen the band to hold at least two"
    )]
    Band {
        fmin: f64,
        fmax: f64,
        count: usize,
        spacing: f64,
        segment: f64,
    },
}

/// The Welch PSDs inside `band` (Hz) of `channels`, each (its samples, the output it is), of a
/// record at `rate` Hz made of `pieces` between gaps, in Hann segments of `segment` s (at most
/// the longest piece).
pub fn measured_spectra(
    channels: &[(&[f64], usize)],
    pieces: &[std::ops::Range<usize>],
    rate: f64,
    band: (f64, f64),
    segment: f64,
) -> Result<MeasuredSpectra, SpectraError> {
    let longest = pieces.iter().map(|p| p.len()).max().unwrap_or(0);
    let samples = ((segment * rate).round() as usize).min(longest);
    let (mut frequencies, mut psd) = (Vec::new(), Vec::new());
    for (channel, _) in channels {
        let (f, g) = crate::signal::welch_pieces(channel, pieces, rate, samples)?;
        let inside: Vec<usize> = (0..f.len())
            .filter(|&i| (band.0..=band.1).contains(&f[i]))
            .collect();
        if inside.len() < 2 {
            return Err(SpectraError::Band {
                fmin: band.0,
                fmax: band.1,
                count: inside.len(),
                spacing: f[1] - f[0],
                segment: samples as f64 / rate,
            });
        }
        frequencies = inside.iter().map(|&i| f[i]).collect();
        psd.push(inside.iter().map(|&i| g[i]).collect());
    }
    Ok(MeasuredSpectra {
        duration: pieces.iter().map(|p| p.len()).sum::<usize>() as f64 / rate,
        band,
        segment: samples as f64 / rate,
        outputs: channels.iter().map(|&(_, o)| o).collect(),
        frequencies,
        psd,
        window: WelchWindow::new(samples, rate),
        degrees_of_freedom: pieces
            .iter()
            .map(|p| crate::signal::welch_degrees_of_freedom(p.len(), samples))
            .sum(),
    })
}

/// What to fit.
#[derive(Clone, Debug, PartialEq)]
pub struct FitSpec {
    /// Indices of the parameters to fit (order of the model's parameters).
    pub parameters: Vec<usize>,
    /// Each parameter's bounds, SI.
    pub bounds: Vec<(f64, f64)>,
    /// Fit the level of the track spectrum too: a factor on its PSD.
    pub fit_track_level: bool,
    /// The model outputs measured, and their measured Welch PSDs `[output][frequency]` at
    /// `frequencies` (consecutive bins of `window`).
    pub outputs: Vec<usize>,
    pub measured: Vec<Vec<f64>>,
    pub frequencies: Vec<f64>,
    pub window: WelchWindow,
    /// The equivalent degrees of freedom of the measured estimates
    /// ([`crate::signal::welch_degrees_of_freedom`]): they set the bias that the residuals are
    /// corrected by and the scatter a model that explains the record leaves.
    pub degrees_of_freedom: f64,
}

/// One fitted parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct FittedParameter {
    pub index: usize,
    pub initial: f64,
    pub fitted: f64,
    /// The standard error from the Jacobian at the fit (see [`Fit`]); `None` where the record
    /// does not identify the parameter (see [`Fit::determined`]).
    pub std_error: Option<f64>,
    /// Whether the record determines the parameter too loosely for a standard error: the
    /// deviance two standard errors away is not the one the error's linearisation predicts
    /// ([`LINEARISATION`]), or that interval leaves the bounds.
    pub beyond_linearisation: bool,
    pub lower: f64,
    pub upper: f64,
}

/// The result of a fit.
#[derive(Clone, Debug, PartialEq)]
pub struct Fit {
    pub parameters: Vec<FittedParameter>,
    /// The fitted factor on the track spectrum's PSD and its standard error (`None` where not
    /// identified), if fitted.
    pub track_level: Option<(f64, Option<f64>)>,
    /// The correlation of the fitted variables (the parameters, then the track level), from
    /// the same covariance as the standard errors, in [−1, 1]; `None` for a variable that is
    /// not identified.
    pub correlation: Vec<Vec<Option<f64>>>,
    /// The covariance of the variables' logarithms (θ = ln(v/v₀)), on the directions the record
    /// determines: the prediction bands of a figure F are √(eᵀ·C·e)·F with e its elasticities.
    pub covariance: nalgebra::DMatrix<f64>,
    /// The directions of the variables' logarithms that the record leaves undetermined.
    pub undetermined: Vec<Vec<f64>>,
    /// The combinations of the variables that are not identified that the record determines:
    /// Π v^w (variables by index as in `correlation`), their fitted value, and the standard
    /// error of its logarithm.
    pub determined: Vec<Combination>,
    /// The misfit (rms of log10 of the PSD ratio over every output and frequency) at the start
    /// and at the fit, and the misfit that the record's own scatter leaves where the model
    /// explains it (from its degrees of freedom).
    pub misfit_before: f64,
    pub misfit_after: f64,
    pub expected_misfit: f64,
    /// The Whittle deviance Σ 2·(m/g − 1 − ln(m/g)) over every output and frequency, what the
    /// fit minimises, at the start and at the fit (NaN at a start that cannot be analysed).
    pub deviance_before: f64,
    pub deviance_after: f64,
    /// Accepted Levenberg–Marquardt steps (from the best start), trial points refused because
    /// the vehicle was not stable there or its matrices singular, and points of the scan for a
    /// start.
    pub iterations: usize,
    pub refused: usize,
    pub scanned: usize,
    /// Whether the fit ended at a minimum: the decrease of the sum of squares that a
    /// Gauss–Newton step from there predicts (the gradient pointing out of the bounds left
    /// out) is below a thousandth of one residual's variance.
    pub converged: bool,
}

impl Fit {
    /// Whether the misfit is more than [`ADEQUATE`] times what the record's scatter leaves:
    /// the model does not explain the record.
    pub fn inadequate(&self) -> bool {
        self.misfit_after > ADEQUATE * self.expected_misfit
    }
}

/// A fit whose misfit exceeds the record's own scatter by more than this factor has a model
/// that does not explain the record: an adequate model stays within a few per cent of it on
/// any record of some hundred bins.
pub const ADEQUATE: f64 = 1.5;

/// A product of powers of fitted variables, Π v_a^{w_a}.
#[derive(Clone, Debug, PartialEq)]
pub struct Combination {
    /// (variable index, exponent).
    pub exponents: Vec<(usize, f64)>,
    /// Its value at the fit, in the variables' SI units.
    pub value: f64,
    /// The standard error of its natural logarithm (its relative standard error).
    pub ln_std_error: f64,
}

/// Why a trial point of a descent has no residuals.
enum Trial {
    /// It cannot be analysed (the vehicle is not stable there, or not solvable): the step is
    /// refused and a shorter one tried.
    Refused(String),
    /// Anything else ends the fit.
    Failed(CalibrationError),
}

/// The residuals at θ, with their Jacobian when asked.
type Cost<'a> = dyn FnMut(&[f64], bool) -> Result<DescentPoint, Trial> + 'a;

/// Where a descent ended.
struct Descent {
    theta: Vec<f64>,
    /// The residuals and the Jacobian there.
    at: DescentPoint,
    iterations: usize,
    refused: usize,
    converged: bool,
}

fn cost(residuals: &[f64]) -> f64 {
    residuals.iter().map(|v| v * v).sum()
}

impl DescentPoint {
    /// A least-squares evaluation: the cost is the sum of squares of the residuals.
    #[cfg(test)]
    fn least_squares(
        residuals: Vec<f64>,
        jacobian: Option<nalgebra::DMatrix<f64>>,
    ) -> DescentPoint {
        DescentPoint {
            cost: cost(&residuals),
            misfit: 0.0,
            residuals,
            jacobian,
        }
    }
}

/// The points of the scan along each fitted parameter's bounds that looks for a start.
const SCAN_POINTS: usize = 17;

/// A start for the descent: from θ = 0, each of the first `scanned` variables in turn is set to
/// the best of [`SCAN_POINTS`] points spread evenly (in ln) over its bounds, the others held, so
/// that a misfit with several valleys along one parameter (the running speed moves the wheelbase
/// filter's notches) is entered in the deepest. Returns the start and the points evaluated.
fn scan_start(
    evaluate: &mut Cost<'_>,
    bounds: &[(f64, f64)],
    scanned: usize,
) -> Result<(Vec<f64>, usize), CalibrationError> {
    let mut theta = vec![0.0; bounds.len()];
    let mut best = match evaluate(&theta, false) {
        Ok(e) => e.cost,
        // The descent names why the start cannot be analysed.
        Err(_) => return Ok((theta, 1)),
    };
    let mut points = 1;
    for (a, &(lo, hi)) in bounds.iter().enumerate().take(scanned) {
        if !(lo.is_finite() && hi.is_finite() && hi > lo) {
            continue;
        }
        let mut trial = theta.clone();
        for i in 0..SCAN_POINTS {
            trial[a] = lo + (hi - lo) * i as f64 / (SCAN_POINTS - 1) as f64;
            points += 1;
            match evaluate(&trial, false) {
                Ok(e) if e.cost < best => {
                    best = e.cost;
                    theta[a] = trial[a];
                }
                Ok(_) | Err(Trial::Refused(_)) => {}
                Err(Trial::Failed(e)) => return Err(e),
            }
        }
    }
    Ok((theta, points))
}

/// The decrease of the sum of squares that a Gauss–Newton step from `at` (θ, inside `bounds`)
/// predicts, gᵀ·(J_FᵀJ_F)⁺·g_F with g = Jᵀr over the free variables F: those not on a bound that
/// the gradient pushes them through.
fn predicted_decrease(theta: &[f64], bounds: &[(f64, f64)], at: &DescentPoint) -> f64 {
    use nalgebra::DVector;
    let j = at
        .jacobian
        .as_ref()
        .expect("accepted points carry their Jacobian");
    let g = j.transpose() * DVector::from_column_slice(&at.residuals);
    let free: Vec<usize> = (0..theta.len())
        .filter(|&a| {
            let (lo, hi) = bounds[a];
            let tolerance = 1e-9 * (1.0 + theta[a].abs());
            // −g is the descent direction.
            !((theta[a] <= lo + tolerance && g[a] > 0.0)
                || (theta[a] >= hi - tolerance && g[a] < 0.0))
        })
        .collect();
    if free.is_empty() {
        return 0.0;
    }
    let jf = j.select_columns(&free);
    let gf = DVector::from_iterator(free.len(), free.iter().map(|&a| g[a]));
    let information = jf.transpose() * &jf;
    let largest = information.diagonal().max().max(f64::MIN_POSITIVE);
    match information.pseudo_inverse(1e-12 * largest) {
        Ok(inverse) => (gf.transpose() * inverse * &gf)[(0, 0)].max(0.0),
        Err(_) => f64::INFINITY,
    }
}

/// Levenberg–Marquardt from `start` inside `bounds` (a step is clipped to them): the damped
/// normal equations (JᵀJ + μ·diag JᵀJ)·δ = −Jᵀr, μ divided by 3 after a step that lowers the
/// sum of squares and multiplied by 3 after one that does not or that is [`Trial::Refused`].
/// Ends when a step lowers the cost by less than `tolerance` of itself, moves no variable by
/// 1e-9, μ passes 1e12, or after [`MAX_TRIALS`] trials; it has converged where the decrease a
/// Gauss–Newton step would still bring is below 1e-3 of `scale`, one residual's variance.
fn levenberg_marquardt(
    evaluate: &mut Cost<'_>,
    start: &[f64],
    bounds: &[(f64, f64)],
    (tolerance, scale): (f64, f64),
) -> Result<Descent, CalibrationError> {
    use nalgebra::DVector;
    let k = bounds.len();
    let mut theta = start.to_vec();
    let mut current = evaluate(&theta, true).map_err(|e| match e {
        Trial::Refused(why) => CalibrationError::Start(why),
        Trial::Failed(e) => CalibrationError::Start(e.to_string()),
    })?;
    let (mut mu, mut iterations, mut refused) = (1e-3, 0, 0);
    for _ in 0..MAX_TRIALS {
        let j = current
            .jacobian
            .as_ref()
            .expect("accepted points carry their Jacobian");
        let r = DVector::from_column_slice(&current.residuals);
        let jtj = j.transpose() * j;
        let gradient = j.transpose() * &r;
        let mut damped = jtj.clone();
        for d in 0..k {
            damped[(d, d)] += mu * jtj[(d, d)].max(1e-12);
        }
        let Some(step) = damped.lu().solve(&(-gradient)) else {
            mu *= 10.0;
            continue;
        };
        let trial: Vec<f64> = theta
            .iter()
            .zip(step.iter())
            .zip(bounds)
            .map(|((t, s), &(lo, hi))| (t + s).clamp(lo, hi))
            .collect();
        let moved = trial
            .iter()
            .zip(&theta)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        if moved < 1e-9 {
            break;
        }
        match evaluate(&trial, false) {
            Ok(e) if e.cost < current.cost => {
                let (before, after) = (current.cost, e.cost);
                current = match evaluate(&trial, true) {
                    Ok(at) => at,
                    Err(Trial::Failed(e)) => return Err(e),
                    // Its residuals were found; only its Jacobian was not: refused all the same.
                    Err(Trial::Refused(_)) => {
                        refused += 1;
                        mu *= 3.0;
                        continue;
                    }
                };
                theta = trial;
                iterations += 1;
                mu = (mu / 3.0).max(1e-12);
                if (before - after) <= tolerance * before {
                    break;
                }
            }
            Ok(_) => mu *= 3.0,
            Err(Trial::Refused(_)) => {
                refused += 1;
                mu *= 3.0;
            }
            Err(Trial::Failed(e)) => return Err(e),
        }
        if mu > 1e12 {
            break;
        }
    }
    let converged = predicted_decrease(&theta, bounds, &current) <= 1e-3 * scale;
    Ok(Descent {
        theta,
        at: current,
        iterations,
        refused,
        converged,
    })
}

/// The lags, in Welch bins, over which the residuals of a fit are taken as correlated: the Hann
/// window's main lobe is ±2 bins.
const CORRELATED_BINS: usize = 4;

/// The half-width, in Welch bins, of the neighbourhood of a frequency whose residuals estimate
/// the covariance of its own (see [`score_sum`]).
const POOLED_BINS: usize = 40;

/// The middle of the sandwich covariance (JᵀJ)⁺·S·(JᵀJ)⁺ of the fitted variables, with
/// `inverse` the (JᵀJ)⁺ over the directions the record determines:
/// S = Σ_f Σ_l w_l·J_fᵀ·C_f(l)·J_{f+l} over lags |l| ≤ [`CORRELATED_BINS`] with Bartlett's weights
/// (Newey and West 1987), J_f the rows of frequency f's outputs and C_f(l) the covariance of
/// their residuals with those l bins on. The residuals of one frequency are correlated across
/// outputs (the same track drives them) and those of neighbouring frequencies through the Welch
/// window; S counts both, where s²·JᵀJ would take every residual as independent.
///
/// C_f(l) is the mean of r̃_{f'}·r̃_{f'+l}ᵀ over the f' within [`POOLED_BINS`] of f, not that of f
/// alone: a parameter that a few bins determine (a wheelset's spin inertia i_wy, about 6 of the
/// coach's 396 between 0.5 and 40 Hz; k_bfwa_y about 30) would otherwise have its S from a few
/// products, and an error as uncertain as they are (2-SE coverage 83–88 % over 100 seeds where
/// it should be 95 %). The relative scatter of a Welch estimate depends on its segments, not on
/// the spectrum's level, so the neighbours tell it. And r̃_f = (I − H_f)⁻¹·r_f with the
/// leverage H_f = J_f·(JᵀJ)⁺·J_fᵀ restores what the fit took out of a bin's residuals where the
/// bin carries much of a parameter's information (the jackknife's correction, MacKinnon and
/// White 1985, by frequency).
fn score_sum(
    j: &nalgebra::DMatrix<f64>,
    residuals: &[f64],
    bins: usize,
    inverse: &nalgebra::DMatrix<f64>,
) -> nalgebra::DMatrix<f64> {
    use nalgebra::{DMatrix, DVector, SymmetricEigen};
    let k = j.ncols();
    let outputs = residuals.len() / bins.max(1);
    let rows: Vec<DMatrix<f64>> = (0..bins)
        .map(|f| DMatrix::from_fn(outputs, k, |o, a| j[(o * bins + f, a)]))
        .collect();
    let restored: Vec<DVector<f64>> = rows
        .iter()
        .enumerate()
        .map(|(f, jf)| {
            let r = DVector::from_fn(outputs, |o, _| residuals[o * bins + f]);
            let leverage = SymmetricEigen::new(jf * inverse * jf.transpose());
            let mut undo = DMatrix::zeros(outputs, outputs);
            for (h, v) in leverage
                .eigenvalues
                .iter()
                .zip(leverage.eigenvectors.column_iter())
            {
                // A bin that alone determines a direction (H = 1) has no residual left to
                // restore; 0.99 bounds the factor.
                undo += v * v.transpose() / (1.0 - h.clamp(0.0, 0.99));
            }
            undo * r
        })
        .collect();
    let mut s = DMatrix::zeros(k, k);
    for lag in 0..=CORRELATED_BINS.min(bins.saturating_sub(1)) {
        let weight = 1.0 - lag as f64 / (CORRELATED_BINS + 1) as f64;
        let pairs = bins - lag;
        // Running sums of the products, so that each neighbourhood's mean costs two lookups.
        let mut sums = vec![DMatrix::zeros(outputs, outputs); pairs + 1];
        for f in 0..pairs {
            sums[f + 1] = &sums[f] + &restored[f] * restored[f + lag].transpose();
        }
        for f in 0..pairs {
            let (low, high) = (
                f.saturating_sub(POOLED_BINS),
                (f + POOLED_BINS + 1).min(pairs),
            );
            let covariance = (&sums[high] - &sums[low]) / (high - low) as f64;
            let term = rows[f].transpose() * covariance * &rows[f + lag];
            if lag == 0 {
                s += term;
            } else {
                s += (&term + term.transpose()) * weight;
            }
        }
    }
    s
}

/// How far the rise of the deviance two standard errors from a fit may differ from the one its
/// linearisation predicts, as a factor either way, for the standard error to stand.
pub const LINEARISATION: f64 = 3.0;

/// Whether the prediction is linear enough in variable `a` over its error: two standard errors
/// either side of the fit `at` (the others held), the deviance rises within [`LINEARISATION`] of
/// what the linearised prediction g·e^{−J·δ} gives, Σ 2·(x·(e^u − 1) − u) with x = m/g at the fit
/// and u = J·δ. A variable whose interval leaves its bounds, or where the vehicle cannot be
/// analysed, fails.
fn linear_over_interval(
    deviance_at: &mut impl FnMut(&[f64], bool) -> Result<DescentPoint, Trial>,
    theta: &[f64],
    at: &DescentPoint,
    identification: &Identification,
    a: usize,
    bounds: &[(f64, f64)],
) -> bool {
    let (Some(sd), Some(j)) = (identification.std_error(a), at.jacobian.as_ref()) else {
        return false;
    };
    [-2.0 * sd, 2.0 * sd].iter().all(|&step| {
        let mut moved = theta.to_vec();
        moved[a] += step;
        if moved[a] < bounds[a].0 || moved[a] > bounds[a].1 {
            return false;
        }
        let predicted: f64 = at
            .residuals
            .iter()
            .zip(j.column(a).iter())
            .map(|(r, d)| {
                let u = d * step;
                2.0 * ((1.0 + r) * u.exp_m1() - u)
            })
            .sum();
        deviance_at(&moved, false).is_ok_and(|p| {
            let rise = p.cost - at.cost;
            rise >= predicted / LINEARISATION && rise <= predicted * LINEARISATION
        })
    })
}

/// The groups of consecutive `frequencies` in one one-third-octave band (centres 10^(n/10) Hz):
/// the band of each frequency, numbered from 0.
fn third_octave_groups(frequencies: &[f64]) -> Vec<usize> {
    let index = |f: f64| (10.0 * f.log10()).round() as i64;
    let first = frequencies.first().map_or(0, |&f| index(f));
    frequencies
        .iter()
        .map(|&f| (index(f) - first).max(0) as usize)
        .collect()
}

/// The prediction at one point of a fit: level·g at every output and frequency
/// ([output·bins + f]) and, when asked, ∂ln(level·g)/∂θ.
struct Prediction {
    psd: Vec<f64>,
    log_jacobian: Option<nalgebra::DMatrix<f64>>,
}

impl Prediction {
    /// The rms of log10 of measured/predicted.
    fn misfit(&self, measured: &[f64]) -> f64 {
        let sum: f64 = measured
            .iter()
            .zip(&self.psd)
            .map(|(m, g)| (m / g).log10().powi(2))
            .sum();
        (sum / self.psd.len().max(1) as f64).sqrt()
    }

    /// The Whittle deviance Σ 2·(x − 1 − ln x) of x = m/g, whose gradient has mean zero at the
    /// truth for any number of averaged segments (E[m] = g there, where E[ln m] ≠ ln g), with
    /// working residuals x − 1 and their expected Jacobian −∂ln g/∂θ.
    fn whittle(&self, measured: &[f64]) -> DescentPoint {
        let x: Vec<f64> = measured.iter().zip(&self.psd).map(|(m, g)| m / g).collect();
        DescentPoint {
            cost: x.iter().map(|x| 2.0 * (x - 1.0 - x.ln())).sum(),
            misfit: self.misfit(measured),
            residuals: x.iter().map(|x| x - 1.0).collect(),
            jacobian: self.log_jacobian.as_ref().map(|j| -j),
        }
    }

    /// Least squares on ln of the band powers: for each output and band b (of `band_of`, over
    /// `bins` frequencies an output), r = ln(Σ_b m/Σ_b g), ∂r/∂θ = −Σ_b g·∂ln g/∂θ/Σ_b g.
    fn in_bands(&self, measured: &[f64], band_of: &[usize], bins: usize) -> DescentPoint {
        let bands = band_of.last().map_or(0, |b| b + 1);
        let outputs = self.psd.len() / bins.max(1);
        let k = self.log_jacobian.as_ref().map_or(0, |j| j.ncols());
        let (mut m, mut g) = (vec![0.0; outputs * bands], vec![0.0; outputs * bands]);
        let mut dg = nalgebra::DMatrix::<f64>::zeros(outputs * bands, k);
        for o in 0..outputs {
            for (f, &b) in band_of.iter().enumerate() {
                let (row, bin) = (o * bands + b, o * bins + f);
                m[row] += measured[bin];
                g[row] += self.psd[bin];
                if let Some(j) = &self.log_jacobian {
                    for a in 0..k {
                        dg[(row, a)] += self.psd[bin] * j[(bin, a)];
                    }
                }
            }
        }
        let residuals: Vec<f64> = m.iter().zip(&g).map(|(m, g)| (m / g).ln()).collect();
        let jacobian = self.log_jacobian.as_ref().map(|_| {
            nalgebra::DMatrix::from_fn(outputs * bands, k, |row, a| -dg[(row, a)] / g[row])
        });
        DescentPoint {
            cost: cost(&residuals),
            misfit: self.misfit(measured),
            residuals,
            jacobian,
        }
    }
}

/// The most Levenberg–Marquardt trials of a fit.
const MAX_TRIALS: usize = 200;

/// One point of a descent: for a fit, the Whittle deviance of the measured PSDs against
/// level·predicted over every output and frequency, the working residuals r = m/g − 1 and,
/// with `jacobian`, their expected ∂r/∂θ for θ = (ln p_j …, ln level).
struct DescentPoint {
    /// What the descent lowers.
    cost: f64,
    /// The working residuals and the (expected) Jacobian of the Gauss–Newton steps on `cost`:
    /// ∇cost = 2·Jᵀr and ∇²cost ≈ 2·JᵀJ.
    residuals: Vec<f64>,
    jacobian: Option<nalgebra::DMatrix<f64>>,
    /// The misfit as `compare` gives it (rms of log10 of the PSD ratio).
    misfit: f64,
}

/// Fits the parameters of `spec` (and the track level) of `model` to the measured PSDs by
/// Levenberg–Marquardt on the Whittle deviance of the Welch estimates from the start that a scan
/// along each parameter and a descent on band powers find, each parameter moved by factors
/// (θ = ln(p/p₀)) inside its bounds, on the exact derivatives of the generated code seen
/// through the Welch window. A trial point where the vehicle is not stable, or that cannot be
/// solved, is stepped back from like one that raises the misfit. The standard errors and the
/// correlation come from the Jacobian at the fit and the residuals there, counting their
/// correlation across outputs and neighbouring frequencies (Newey–West, [`score_sum`]), on the
/// directions the record determines ([`Identification`]).
///
/// Hand-written rather than argmin's: argmin offers Gauss–Newton and unconstrained trust-region
/// methods, but no Levenberg–Marquardt and no bounds, and here a trial point that cannot be
/// analysed (an unstable vehicle) must be a refused step, not an error that ends the run. The
/// damped normal equations are a few lines on nalgebra.
pub fn fit(point: &OperatingPoint, spec: &FitSpec) -> Result<Fit, CalibrationError> {
    use nalgebra::DMatrix;
    let model = point.model();
    let info = model.info();
    let initial: Vec<f64> = spec.parameters.iter().map(|&i| model.values()[i]).collect();
    for (&i, &value) in spec.parameters.iter().zip(&initial) {
        if !(value > 0.0 && value.is_finite()) {
            return Err(CalibrationError::NotPositiveParameter {
                name: info.parameters[i].name.to_string(),
                value,
            });
        }
    }
    for (o, m) in spec.outputs.iter().zip(&spec.measured) {
        log_misfit(info.outputs[*o].name, &spec.frequencies, m, m)?;
    }
    assert_eq!(
        spec.bounds.len(),
        spec.parameters.len(),
        "one pair of bounds per fitted parameter"
    );
    let k = spec.parameters.len() + usize::from(spec.fit_track_level);
    let bounds: Vec<(f64, f64)> = spec
        .bounds
        .iter()
        .zip(&initial)
        .map(|(&(lo, hi), &p0)| ((lo / p0).ln(), (hi / p0).ln()))
        .chain(
            spec.fit_track_level
                .then_some((-f64::INFINITY, f64::INFINITY)),
        )
        .collect();
    let fine = spec.window.fine_frequencies(&spec.frequencies)?;
    // What the record's length lets a model that explains it leave: the bias and the scatter
    // of a log Welch estimate, and the variance 2/ν of m/g.
    let (bias, scatter) = log10_welch_scatter(spec.degrees_of_freedom.max(1.0));
    let variance = 2.0 / spec.degrees_of_freedom.max(1.0);
    let bins = spec.frequencies.len();
    // level·g at every output and frequency ([output·bins + f]) and, with `jacobian`, ∂ln/∂θ of it.
    let predict = |theta: &[f64], jacobian: bool| -> Result<Prediction, CalibrationError> {
        let mut trial = model.clone();
        for (((&i, &p0), &t), &(lo, hi)) in spec
            .parameters
            .iter()
            .zip(&initial)
            .zip(theta)
            .zip(&spec.bounds)
        {
            // Clamped: p₀·e^{ln(hi/p₀)} may round a few ulps past hi.
            trial
                .set_index(i, (p0 * t.exp()).clamp(lo, hi))
                .map_err(|e| CalibrationError::Start(e.to_string()))?;
        }
        let level = if spec.fit_track_level {
            theta[k - 1].exp()
        } else {
            1.0
        };
        let trial = point.with_model(trial)?;
        let g = predicted_psd(&trial, &spec.outputs, &fine)?;
        let g: Vec<Vec<f64>> = g.iter().map(|g| spec.window.smooth(g, bins)).collect();
        for (o, g) in spec.outputs.iter().zip(&g) {
            if let Some(i) = g.iter().position(|&g| !(g > 0.0 && g.is_finite())) {
                return Err(CalibrationError::NotPositive {
                    which: "predicted",
                    output: info.outputs[*o].name.to_string(),
                    frequency: spec.frequencies[i],
                    value: g[i],
                });
            }
        }
        let log_jacobian = if jacobian {
            let study = crate::sensitivity::StudySpec {
                parameters: spec.parameters.clone(),
                steps: Vec::new(),
                outputs: spec.outputs.clone(),
                frequencies: fine.clone(),
                if_unstable: IfUnstable::Fail,
            };
            let dg = crate::sensitivity::psd_derivatives(&trial, &study)?;
            let mut j = DMatrix::zeros(spec.outputs.len() * bins, k);
            for (a, &i) in spec.parameters.iter().enumerate() {
                let p = trial.model().values()[i];
                for (slot, (dg, g)) in dg[a].iter().zip(&g).enumerate() {
                    let smooth = spec.window.smooth(dg, bins);
                    for (f, (d, g)) in smooth.iter().zip(g).enumerate() {
                        // ∂ln g/∂ln p = p·∂g/∂p/g.
                        j[(slot * bins + f, a)] = p * d / g;
                    }
                }
            }
            if spec.fit_track_level {
                j.column_mut(k - 1).fill(1.0);
            }
            Some(j)
        } else {
            None
        };
        Ok(Prediction {
            psd: g.iter().flatten().map(|g| level * g).collect(),
            log_jacobian,
        })
    };
    let measured: Vec<f64> = spec.measured.iter().flatten().copied().collect();
    let band_of = third_octave_groups(&spec.frequencies);
    let objective = |theta: &[f64], jacobian: bool, bands: bool| {
        let prediction = predict(theta, jacobian).map_err(|e| match e {
            CalibrationError::Response(_)
            | CalibrationError::Study(_)
            | CalibrationError::System(_) => Trial::Refused(e.to_string()),
            e => Trial::Failed(e),
        })?;
        Ok(if bands {
            prediction.in_bands(&measured, &band_of, bins)
        } else {
            prediction.whittle(&measured)
        })
    };
    // The start: a scan along each parameter and a descent on the misfit of one-third-octave
    // band powers, which the notches of the wheelbase filters do not make rough, then the
    // descent on every Welch bin.
    let (start, scanned) = scan_start(
        &mut |theta: &[f64], jacobian: bool| objective(theta, jacobian, true),
        &bounds,
        spec.parameters.len(),
    )?;
    let start = levenberg_marquardt(
        &mut |theta: &[f64], jacobian: bool| objective(theta, jacobian, true),
        &start,
        &bounds,
        // Only the valley is sought here; the bins place the minimum in it.
        (1e-3, 0.0),
    )
    .map_or(start, |d| d.theta);
    let mut trial_point = |theta: &[f64], jacobian: bool| objective(theta, jacobian, false);
    let Descent {
        theta,
        at: current,
        iterations,
        refused,
        converged,
    } = levenberg_marquardt(&mut trial_point, &start, &bounds, (1e-10, variance))?;
    let n = current.residuals.len();
    let (misfit_before, deviance_before) = match trial_point(&vec![0.0; k], false) {
        Ok(e) => (e.misfit, e.cost),
        Err(_) => (f64::NAN, f64::NAN),
    };
    let j = current
        .jacobian
        .as_ref()
        .expect("accepted points carry their Jacobian");
    let residual_variance = cost(&current.residuals) / n.saturating_sub(k).max(1) as f64;
    let mut identification = Identification::new(
        j,
        |inverse| score_sum(j, &current.residuals, spec.frequencies.len(), inverse),
        residual_variance,
    );
    // The errors rest on the linearisation of the prediction over their own interval; where the
    // record determines a variable so loosely that it fails there, it has none.
    let loose: Vec<bool> = (0..k)
        .map(|a| {
            identification.std_error(a).is_some()
                && !linear_over_interval(
                    &mut trial_point,
                    &theta,
                    &current,
                    &identification,
                    a,
                    &bounds,
                )
        })
        .collect();
    for (a, &loose) in loose.iter().enumerate() {
        if loose {
            identification.leave_out(a);
        }
    }
    let correlation = (0..k)
        .map(|a| (0..k).map(|b| identification.correlation(a, b)).collect())
        .collect();
    let value = |a: usize| {
        if a < spec.parameters.len() {
            initial[a] * theta[a].exp()
        } else {
            theta[a].exp()
        }
    };
    let determined = identification
        .determined
        .iter()
        .map(|w| Combination {
            value: w.iter().map(|&(a, x)| value(a).powf(x)).product(),
            ln_std_error: identification.combination_std_error(w),
            exponents: w.clone(),
        })
        .collect();
    let parameters = spec
        .parameters
        .iter()
        .enumerate()
        .map(|(a, &index)| {
            let fitted = value(a);
            FittedParameter {
                index,
                initial: initial[a],
                fitted,
                // The delta method: p = p₀·e^θ, so σ_p = p·σ_θ.
                std_error: identification.std_error(a).map(|sd| fitted * sd),
                beyond_linearisation: loose[a],
                lower: spec.bounds[a].0,
                upper: spec.bounds[a].1,
            }
        })
        .collect();
    Ok(Fit {
        parameters,
        track_level: spec.fit_track_level.then(|| {
            let level = value(k - 1);
            (level, identification.std_error(k - 1).map(|sd| level * sd))
        }),
        correlation,
        covariance: identification.covariance.clone(),
        undetermined: identification.undetermined.clone(),
        determined,
        misfit_before,
        misfit_after: current.misfit,
        deviance_before,
        deviance_after: current.cost,
        expected_misfit: (bias * bias + scatter * scatter).sqrt(),
        iterations,
        refused,
        scanned,
        converged,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_standard_error_stands_only_where_the_deviance_is_its_quadratic() {
        // One variable over 100 residuals of variance 0.01 at θ̂ = 0 (every x = m/g at 1):
        // σ = 0.01, and the linearised prediction raises the deviance by
        // 100·2·(e^0.02 − 1 − 0.02) = 0.0403 two standard errors either side.
        let j = nalgebra::DMatrix::from_element(100, 1, 1.0);
        let id = Identification::new(&j, |_| j.transpose() * &j * 0.01, 0.01);
        let point = |cost: f64| DescentPoint {
            cost,
            residuals: vec![0.0; 100],
            jacobian: Some(j.clone()),
            misfit: 0.0,
        };
        let fit = point(0.0);
        let linear = |deviance: &mut dyn FnMut(f64) -> Result<f64, Trial>, bounds: (f64, f64)| {
            let mut at = |t: &[f64], _: bool| deviance(t[0]).map(point);
            linear_over_interval(&mut at, &[0.0], &fit, &id, 0, &[bounds])
        };
        let wide = (-1.0, 1.0);
        assert!(linear(&mut |t| Ok(100.0 * t * t), wide));
        // A valley ten times flatter on one side, or a bound inside the interval: no error.
        assert!(!linear(
            &mut |t| Ok(if t < 0.0 { 100.0 } else { 10.0 } * t * t),
            wide
        ));
        assert!(!linear(&mut |t| Ok(100.0 * t * t), (-0.01, 1.0)));
        // Nor where the deviance cannot be had there.
        assert!(!linear(
            &mut |_| Err(Trial::Refused("not stable".into())),
            wide
        ));
    }

    #[test]
    fn the_errors_of_a_parameter_that_few_bins_determine_are_its_scatter() {
        use crate::realisation::SplitMix64;
        use nalgebra::{DMatrix, DVector};
        // Two outputs that one input moves together (their errors equal at each bin), 400 bins,
        // errors independent from bin to bin with variance 0.1: one parameter moves every bin,
        // the other a resonance about six bins wide. θ̂ = (JᵀJ)⁻¹Jᵀe, and the residuals r = e − Jθ̂
        // are what the fit leaves.
        let (bins, outputs) = (400, 2);
        let resonance = |f: usize| 1.0 / (1.0 + ((f as f64 - 200.0) / 3.0).powi(2));
        let j = DMatrix::from_fn(outputs * bins, 2, |row, a| {
            let f = row % bins;
            if a == 0 {
                1.0 + 0.3 * (row / bins) as f64
            } else {
                resonance(f)
            }
        });
        let inverse = (j.transpose() * &j).try_inverse().unwrap();
        // The true covariance A·Jᵀ·Ω·J·A, Ω = 0.1 between the outputs of one bin.
        let mut middle = DMatrix::<f64>::zeros(2, 2);
        for f in 0..bins {
            let g: DVector<f64> =
                DVector::from_fn(2, |a, _| (0..outputs).map(|o| j[(o * bins + f, a)]).sum());
            middle += &g * g.transpose() * 0.1;
        }
        let truth = &inverse * middle * &inverse;
        let mut random = SplitMix64(7);
        let mut normal = || {
            let (u, v) = (random.uniform().max(1e-300), random.uniform());
            (-2.0 * u.ln()).sqrt() * (2.0 * PI * v).cos()
        };
        let draws = 400;
        let mut reported = [0.0; 2];
        for _ in 0..draws {
            let per_bin: Vec<f64> = (0..bins).map(|_| 0.1f64.sqrt() * normal()).collect();
            let e = DVector::from_fn(outputs * bins, |row, _| per_bin[row % bins]);
            let r = &e - &j * (&inverse * j.transpose() * &e);
            let s = score_sum(&j, r.as_slice(), bins, &inverse);
            let c = &inverse * s * &inverse;
            for a in 0..2 {
                reported[a] += c[(a, a)] / draws as f64;
            }
        }
        for a in 0..2 {
            // The Monte Carlo mean of 400 variances is good to a few per cent.
            crate::testing::assert_rel(reported[a], truth[(a, a)], 0.1);
        }
    }

    #[test]
    fn the_misfit_is_the_rms_of_the_log_ratio() {
        let f = [1.0, 2.0, 3.0, 4.0];
        let predicted = [1.0, 1.0, 1.0, 1.0];
        // A factor 10 above at two frequencies, 10 below at one, equal at one: √(3/4).
        let measured = [10.0, 0.1, 10.0, 1.0];
        let misfit = log_misfit("o", &f, &measured, &predicted).unwrap();
        assert!((misfit - 0.75f64.sqrt()).abs() < 1e-15);
        let zero = [1.0, 0.0, 1.0, 1.0];
        let e = log_misfit("o", &f, &zero, &predicted).unwrap_err();
        assert!(
            e.to_string().contains("measured PSD of o is 0 at 2 Hz"),
            "{e}"
        );
        assert_eq!(band_indices(&f, 1.5, 3.5).unwrap(), vec![1, 2]);
        assert!(band_indices(&f, 5.0, 6.0).is_err());
    }

    #[test]
    fn the_descent_steps_back_from_points_it_cannot_analyse() {
        // r(θ) = atan(θ − 5): Gauss–Newton from 0 overshoots to θ ≈ 36, inside a region
        // (θ > 10) taken as unanalysable, like an unstable vehicle; the descent must refuse
        // those trials, shorten its steps, and still end at θ = 5.
        let mut evaluate = |theta: &[f64], jacobian: bool| {
            if theta[0] > 10.0 {
                return Err(Trial::Refused("unanalysable".into()));
            }
            let x = theta[0] - 5.0;
            Ok(DescentPoint::least_squares(
                vec![x.atan()],
                jacobian.then(|| nalgebra::DMatrix::from_element(1, 1, 1.0 / (1.0 + x * x))),
            ))
        };
        let descent = levenberg_marquardt(
            &mut evaluate,
            &[0.0],
            &[(-f64::INFINITY, f64::INFINITY)],
            (1e-10, 1e-6),
        )
        .unwrap();
        assert!(descent.refused >= 1, "{} refused", descent.refused);
        assert!(descent.converged);
        assert!(
            (descent.theta[0] - 5.0).abs() < 1e-6,
            "{}",
            descent.theta[0]
        );
        assert!(cost(&descent.at.residuals) < 1e-12 * 5f64.atan().powi(2));
        // Bounds clip the steps: the best inside [0, 3] is its end.
        let descent =
            levenberg_marquardt(&mut evaluate, &[0.0], &[(0.0, 3.0)], (1e-10, 1e-6)).unwrap();
        assert!((descent.theta[0] - 3.0).abs() < 1e-9);
        // There the gradient pushes through the bound: a minimum within the bounds.
        assert!(descent.converged);
        // A start that cannot be analysed is an error, not a fit.
        let mut never = |_: &[f64], _: bool| -> Result<DescentPoint, Trial> {
            Err(Trial::Refused("never".into()))
        };
        assert!(matches!(
            levenberg_marquardt(&mut never, &[0.0], &[(-1.0, 1.0)], (1e-10, 1e-6)),
            Err(CalibrationError::Start(_))
        ));
    }

    #[test]
    fn the_welch_window_is_what_welch_estimates() {
        // White noise is flat through the window; a sine between two bins shows in its
        // estimate with the window's own shape: the Welch PSD of a long record of one against
        // the window applied to a line of the same power, at the bins around it.
        use crate::signal::welch;
        let (rate, segment) = (100.0, 400);
        let window = WelchWindow::new(segment, rate);
        let bins: Vec<f64> = (20..40).map(|k| k as f64 * 0.25).collect();
        let fine = window.fine_frequencies(&bins).unwrap();
        let flat = window.smooth(&vec![2.0; fine.len()], bins.len());
        assert!(flat.iter().all(|g| (g - 2.0).abs() < 1e-12));
        let f0 = 7.125; // halfway between the bins at 7.0 and 7.25 Hz
        let n = 400 * 200;
        let x: Vec<f64> = (0..n)
            .map(|i| (2.0 * PI * f0 * i as f64 / rate).sin())
            .collect();
        let (f, g) = welch(&x, rate, segment).unwrap();
        // The line's PSD on the fine grid: power 1/2 in one fine cell.
        let cell = fine[1] - fine[0];
        let line: Vec<f64> = fine
            .iter()
            .map(|&v| {
                if (v - f0).abs() < cell / 2.0 {
                    0.5 / cell
                } else {
                    0.0
                }
            })
            .collect();
        let expected = window.smooth(&line, bins.len());
        for (k, &b) in bins.iter().enumerate() {
            let i = (b / 0.25).round() as usize;
            assert!((f[i] - b).abs() < 1e-12);
            if expected[k] > 1e-3 * expected.iter().cloned().fold(0.0, f64::max) {
                assert!(
                    (g[i] / expected[k] - 1.0).abs() < 0.02,
                    "{b} Hz: {} vs {}",
                    g[i],
                    expected[k]
                );
            }
        }
        assert!(window.fine_frequencies(&[0.5]).is_err());
    }
}
