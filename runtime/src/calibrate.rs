//! A model against a measured record, and the model calibrated on it: the acceleration PSDs the
//! model predicts at the record's Welch frequencies, the misfit between both (the rms of
//! log10 of their ratio over a band), and a fit of chosen parameters, and of the track
//! spectrum's level, that minimises that misfit by Levenberg–Marquardt on the exact parameter
//! derivatives of the generated code ([`crate::sensitivity::psd_derivatives`]).

use std::f64::consts::PI;

use num_complex::Complex64;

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
}

/// One fitted parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct FittedParameter {
    pub index: usize,
    pub initial: f64,
    pub fitted: f64,
    /// The standard error from the Jacobian at the fit (see [`Fit`]).
    pub std_error: f64,
    pub lower: f64,
    pub upper: f64,
}

/// The result of a fit.
#[derive(Clone, Debug, PartialEq)]
pub struct Fit {
    pub parameters: Vec<FittedParameter>,
    /// The fitted factor on the track spectrum's PSD and its standard error, if fitted.
    pub track_level: Option<(f64, f64)>,
    /// The correlation of the fitted variables (the parameters, then the track level), from
    /// the same covariance as the standard errors.
    pub correlation: Vec<Vec<f64>>,
    /// The misfit (rms of log10 of the PSD ratio over every output and frequency) at the start
    /// and at the fit.
    pub misfit_before: f64,
    pub misfit_after: f64,
    /// Accepted Levenberg–Marquardt steps, and trial points refused because the vehicle was not
    /// stable there or its matrices singular.
    pub iterations: usize,
    pub refused: usize,
    /// Whether the descent ended because the misfit stopped falling (a step changed it by less
    /// than 1e-10 of itself, or moved no variable by 1e-9), not at its limit of trials or of
    /// damping.
    pub converged: bool,
}

/// Why a trial point of a descent has no residuals.
enum Trial {
    /// It cannot be analysed (the vehicle is not stable there, or not solvable): the step is
    /// refused and a shorter one tried.
    Refused,
    /// Anything else ends the fit.
    Failed(CalibrationError),
}

/// The residuals at θ, with their Jacobian when asked.
type Objective<'a> = dyn FnMut(&[f64], bool) -> Result<Evaluation, Trial> + 'a;

/// Where a descent ended.
struct Descent {
    theta: Vec<f64>,
    /// The residuals and the Jacobian there.
    at: Evaluation,
    /// The sum of squares at the start.
    start_cost: f64,
    iterations: usize,
    refused: usize,
    converged: bool,
}

fn cost(residuals: &[f64]) -> f64 {
    residuals.iter().map(|v| v * v).sum()
}

/// Levenberg–Marquardt from θ = 0 inside `bounds` (a step is clipped to them): the damped
/// normal equations (JᵀJ + μ·diag JᵀJ)·δ = −Jᵀr, μ divided by 3 after a step that lowers the
/// sum of squares and multiplied by 3 after one that does not or that is [`Trial::Refused`].
/// Ends when a step lowers the sum by less than 1e-10 of itself, moves no variable by 1e-9, μ
/// passes 1e12, or after [`MAX_TRIALS`] trials.
fn levenberg_marquardt(
    evaluate: &mut Objective<'_>,
    bounds: &[(f64, f64)],
) -> Result<Descent, CalibrationError> {
    use nalgebra::DVector;
    let k = bounds.len();
    let mut theta = vec![0.0; k];
    let mut current = evaluate(&theta, true).map_err(|e| match e {
        Trial::Refused => CalibrationError::Start("the vehicle is not stable there".into()),
        Trial::Failed(e) => CalibrationError::Start(e.to_string()),
    })?;
    let start_cost = cost(&current.residuals);
    let (mut mu, mut iterations, mut refused, mut converged) = (1e-3, 0, 0, false);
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
            converged = true;
            break;
        }
        match evaluate(&trial, false) {
            Ok(e) if cost(&e.residuals) < cost(&current.residuals) => {
                let (before, after) = (cost(&current.residuals), cost(&e.residuals));
                current = match evaluate(&trial, true) {
                    Ok(at) => at,
                    Err(Trial::Failed(e)) => return Err(e),
                    // Its residuals were found; only its Jacobian was not: refused all the same.
                    Err(Trial::Refused) => {
                        refused += 1;
                        mu *= 3.0;
                        continue;
                    }
                };
                theta = trial;
                iterations += 1;
                mu = (mu / 3.0).max(1e-12);
                if (before - after) <= 1e-10 * before {
                    converged = true;
                    break;
                }
            }
            Ok(_) => mu *= 3.0,
            Err(Trial::Refused) => {
                refused += 1;
                mu *= 3.0;
            }
            Err(Trial::Failed(e)) => return Err(e),
        }
        if mu > 1e12 {
            break;
        }
    }
    Ok(Descent {
        theta,
        at: current,
        start_cost,
        iterations,
        refused,
        converged,
    })
}

/// The lags, in Welch bins, over which the residuals of a fit are taken as correlated: the Hann
/// window's main lobe is ±2 bins.
const CORRELATED_BINS: usize = 4;

/// The covariance of the fitted variables, (JᵀJ)⁻¹·S·(JᵀJ)⁻¹ (a sandwich): S sums the products
/// of the residuals' scores g_f = Σ_o J_{o,f}ᵀ·r_{o,f}, one per frequency f, over lags up to
/// [`CORRELATED_BINS`] with Bartlett's weights (Newey and West 1987). The residuals of one
/// frequency are correlated across outputs (the same track drives them) and those of
/// neighbouring frequencies through the Welch window; S counts both, where s²·JᵀJ would take
/// every residual as independent and understate the errors. `None` where JᵀJ is singular: a
/// variable the record does not move at all.
fn robust_covariance(
    j: &nalgebra::DMatrix<f64>,
    residuals: &[f64],
    bins: usize,
) -> Option<nalgebra::DMatrix<f64>> {
    use nalgebra::{DMatrix, DVector};
    let k = j.ncols();
    let outputs = residuals.len() / bins.max(1);
    let scores: Vec<DVector<f64>> = (0..bins)
        .map(|f| {
            let mut g = DVector::zeros(k);
            for o in 0..outputs {
                let row = o * bins + f;
                g += j.row(row).transpose() * residuals[row];
            }
            g
        })
        .collect();
    let mut s = DMatrix::zeros(k, k);
    for (f, g) in scores.iter().enumerate() {
        s += g * g.transpose();
        for lag in 1..=CORRELATED_BINS.min(bins.saturating_sub(f + 1)) {
            let weight = 1.0 - lag as f64 / (CORRELATED_BINS + 1) as f64;
            let h = &scores[f + lag];
            s += (g * h.transpose() + h * g.transpose()) * weight;
        }
    }
    let inverse = (j.transpose() * j).try_inverse()?;
    Some(&inverse * s * &inverse)
}

/// The most Levenberg–Marquardt trials of a fit.
const MAX_TRIALS: usize = 200;

/// The residuals r = log10(measured) − log10(level·predicted) over every output and frequency,
/// and, with `jacobian`, ∂r/∂θ for θ = (ln p_j …, ln level).
struct Evaluation {
    residuals: Vec<f64>,
    jacobian: Option<nalgebra::DMatrix<f64>>,
}

/// Fits the parameters of `spec` (and the track level) of `model` to the measured PSDs by
/// Levenberg–Marquardt on the misfit's residuals, each parameter moved by factors
/// (θ = ln(p/p₀)) inside its bounds, on the exact derivatives of the generated code seen
/// through the Welch window. A trial point where the vehicle is not stable, or that cannot be
/// solved, is stepped back from like one that raises the misfit. The standard errors and the
/// correlation come from the Jacobian at the fit and the residuals there, counting their
/// correlation across outputs and neighbouring frequencies (see [`robust_covariance`]).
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
    let evaluate = |theta: &[f64], jacobian: bool| -> Result<Evaluation, CalibrationError> {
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
        let g: Vec<Vec<f64>> = g
            .iter()
            .map(|g| spec.window.smooth(g, spec.frequencies.len()))
            .collect();
        let mut residuals = Vec::with_capacity(spec.outputs.len() * spec.frequencies.len());
        for (o, (m, g)) in spec.outputs.iter().zip(spec.measured.iter().zip(&g)) {
            for (i, (&m, &g)) in m.iter().zip(g).enumerate() {
                if !(g > 0.0 && g.is_finite()) {
                    return Err(CalibrationError::NotPositive {
                        which: "predicted",
                        output: info.outputs[*o].name.to_string(),
                        frequency: spec.frequencies[i],
                        value: g,
                    });
                }
                residuals.push((m / (level * g)).log10());
            }
        }
        let jacobian = if jacobian {
            let study = crate::sensitivity::StudySpec {
                parameters: spec.parameters.clone(),
                steps: Vec::new(),
                outputs: spec.outputs.clone(),
                frequencies: fine.clone(),
                if_unstable: IfUnstable::Fail,
            };
            let dg = crate::sensitivity::psd_derivatives(&trial, &study)?;
            let bins = spec.frequencies.len();
            let mut j = DMatrix::zeros(residuals.len(), k);
            for (a, (&i, &p0)) in spec.parameters.iter().zip(&initial).enumerate() {
                let p = trial.model().values()[i];
                debug_assert!((p / p0 - theta[a].exp()).abs() < 1e-9);
                for (slot, (dg, g)) in dg[a].iter().zip(&g).enumerate() {
                    let smooth = spec.window.smooth(dg, bins);
                    for (f, (d, g)) in smooth.iter().zip(g).enumerate() {
                        // r = log10 m − log10 g: ∂r/∂ln p = −p·∂g/∂p/(g·ln 10).
                        j[(slot * bins + f, a)] = -p * d / (g * std::f64::consts::LN_10);
                    }
                }
            }
            if spec.fit_track_level {
                j.column_mut(k - 1).fill(-1.0 / std::f64::consts::LN_10);
            }
            Some(j)
        } else {
            None
        };
        Ok(Evaluation {
            residuals,
            jacobian,
        })
    };
    let mut trial_point = |theta: &[f64], jacobian: bool| {
        evaluate(theta, jacobian).map_err(|e| match e {
            CalibrationError::Response(_)
            | CalibrationError::Study(_)
            | CalibrationError::System(_) => Trial::Refused,
            e => Trial::Failed(e),
        })
    };
    let Descent {
        theta,
        at: current,
        start_cost,
        iterations,
        refused,
        converged,
    } = levenberg_marquardt(&mut trial_point, &bounds)?;
    let n = current.residuals.len();
    let misfit_before = (start_cost / n as f64).sqrt();
    let j = current
        .jacobian
        .as_ref()
        .expect("accepted points carry their Jacobian");
    let residual_cost = cost(&current.residuals);
    let covariance = robust_covariance(j, &current.residuals, spec.frequencies.len())
        .unwrap_or_else(|| DMatrix::from_element(k, k, f64::INFINITY));
    let sd = |d: usize| covariance[(d, d)].max(0.0).sqrt();
    let correlation = (0..k)
        .map(|a| {
            (0..k)
                .map(|b| {
                    let c = covariance[(a, b)] / (sd(a) * sd(b));
                    if c.is_finite() { c } else { f64::NAN }
                })
                .collect()
        })
        .collect();
    let parameters = spec
        .parameters
        .iter()
        .enumerate()
        .map(|(a, &index)| {
            let fitted = initial[a] * theta[a].exp();
            FittedParameter {
                index,
                initial: initial[a],
                fitted,
                // The delta method: p = p₀·e^θ, so σ_p = p·σ_θ.
                std_error: fitted * sd(a),
                lower: spec.bounds[a].0,
                upper: spec.bounds[a].1,
            }
        })
        .collect();
    Ok(Fit {
        parameters,
        track_level: spec
            .fit_track_level
            .then(|| (theta[k - 1].exp(), theta[k - 1].exp() * sd(k - 1))),
        correlation,
        misfit_before,
        misfit_after: (residual_cost / n as f64).sqrt(),
        iterations,
        refused,
        converged,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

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
                return Err(Trial::Refused);
            }
            let x = theta[0] - 5.0;
            Ok(Evaluation {
                residuals: vec![x.atan()],
                jacobian: jacobian
                    .then(|| nalgebra::DMatrix::from_element(1, 1, 1.0 / (1.0 + x * x))),
            })
        };
        let descent =
            levenberg_marquardt(&mut evaluate, &[(-f64::INFINITY, f64::INFINITY)]).unwrap();
        assert!(descent.refused >= 1, "{} refused", descent.refused);
        assert!(descent.converged);
        assert!(
            (descent.theta[0] - 5.0).abs() < 1e-6,
            "{}",
            descent.theta[0]
        );
        assert!(cost(&descent.at.residuals) < 1e-12 * descent.start_cost);
        // Bounds clip the steps: the best inside [0, 3] is its end.
        let descent = levenberg_marquardt(&mut evaluate, &[(0.0, 3.0)]).unwrap();
        assert!((descent.theta[0] - 3.0).abs() < 1e-9);
        // A start that cannot be analysed is an error, not a fit.
        let mut never = |_: &[f64], _: bool| -> Result<Evaluation, Trial> { Err(Trial::Refused) };
        assert!(matches!(
            levenberg_marquardt(&mut never, &[(-1.0, 1.0)]),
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
