//! A model against a measured record, and the model calibrated on it: the acceleration PSDs the
//! model predicts at the record's Welch frequencies, the misfit between both (the rms of
//! log10 of their ratio over a band), and a fit of chosen parameters, and of the track
//! spectrum's level, that minimises that misfit by Levenberg–Marquardt on the exact parameter
//! derivatives of the generated code ([`crate::sensitivity::psd_derivatives`]).

use std::f64::consts::PI;

use num_complex::Complex64;

use crate::Model;
use crate::response::{FrequencyResponse, IfUnstable, Method, ResponseError};
use crate::spectra::TrackSpectrum;

/// Why a comparison or a fit could not be made.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CalibrationError {
    #[error(transparent)]
    Response(#[from] ResponseError),
    #[error(transparent)]
    Spectrum(#[from] crate::spectra::SpectrumError),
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

/// The acceleration PSD of each of `outputs` of `model` at speed V (m/s) on `track` at
/// `frequencies` (Hz), `[output][frequency]`, (m/s²)²/Hz; an error for a vehicle that is not
/// stable, which has no steady-state spectrum to compare.
pub fn predicted_psd(
    model: &Model,
    speed: f64,
    track: &TrackSpectrum,
    outputs: &[usize],
    frequencies: &[f64],
) -> Result<Vec<Vec<f64>>, CalibrationError> {
    let info = model.info();
    let matrices = model.matrices();
    let temporal = track.at_speed(speed)?;
    let psd = FrequencyResponse::new(info, &matrices, speed, Method::Auto, IfUnstable::Fail)
        .map_err(|e| e.named(info))?
        .sweep(frequencies)
        .map_err(|e| e.named(info))?
        .acceleration_psd(&temporal)?;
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
    model: &Model,
    speed: f64,
    track: &TrackSpectrum,
    outputs: &[usize],
    frequencies: &[f64],
    window: &WelchWindow,
) -> Result<Vec<Vec<f64>>, CalibrationError> {
    let fine = window.fine_frequencies(frequencies)?;
    Ok(predicted_psd(model, speed, track, outputs, &fine)?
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
