//! Track realisations for the time domain: seeded random profiles of the track components
//! (vertical profile, alignment, cross-level, gauge) whose spectra are a [`TemporalSpectrum`],
//! as each input of a model sees them in time (ride-analysis §7).
//!
//! Harmonic superposition on the frequency grid of the record: over a record of N samples at
//! `rate` Hz (period P = N/rate), harmonic j at f_j = j/P with fmin ≤ f_j ≤ fmax has the
//! amplitude A_ej = √(2·S_c(e)(f_j)·Δf), Δf = 1/P, and a phase φ_ej uniform on [0, 2π) drawn
//! from the seed, one set of phases per excitation e of the model's [`InputGeometry`] (one per
//! component, or with independent axles per component and axle). Input k, the sum of its
//! components with weights w_ke and delayed by τ_k, sees
//!
//! ```text
//! u_k(t) = Σ_e w_ke·Σ_j A_ej·cos(2π·f_j·(t − τ_k) + φ_ej),  u̇_k(t) its exact derivative,
//! ```
//!
//! evaluated for all samples at once by one inverse real FFT per input ([`Harmonics::inputs`]),
//! so the delays between axles are exact (no interpolation of a sampled profile) and u̇ is the
//! exact derivative; the exact simulation takes the harmonics themselves. The
//! amplitudes are not random, so the mean square of every realisation is exactly
//! Σ A_j²/2 = Σ S_t(f_j)·Δf, the spectrum's integral over the band by the rectangle rule; the
//! profile repeats after P, the whole record.

use std::f64::consts::PI;

use num_complex::Complex64;
use realfft::RealFftPlanner;

use crate::geometry::InputGeometry;
use crate::model::Component;
use crate::spectra::TemporalSpectrum;

/// Why a realisation could not be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RealisationError {
    /// The band is not 0 < fmin < fmax ≤ rate/2.
    #[error(
        "the band {fmin}–{fmax} Hz must be positive, increasing and at most half the rate {rate} Hz"
    )]
    BadBand { fmin: f64, fmax: f64, rate: f64 },
    /// The record is too short to hold a component in the band.
    #[error(
        "a record of {seconds} s has no frequency of its grid (every {step} Hz) in {fmin}–{fmax} Hz"
    )]
    EmptyBand {
        seconds: f64,
        step: f64,
        fmin: f64,
        fmax: f64,
    },
    /// The spectrum is not finite somewhere in the band.
    #[error("the track spectrum is {value} at {frequency} Hz, inside the band")]
    NotFinite { frequency: f64, value: f64 },
}

/// The inputs of a model over one realisation of the track, sample by sample.
#[derive(Clone, Debug, PartialEq)]
pub struct TrackInputs {
    /// The sampling rate, Hz; sample n is at t = n/rate s.
    pub rate: f64,
    /// u_k(t_n), m: `displacement[k][n]`.
    pub displacement: Vec<Vec<f64>>,
    /// u̇_k(t_n), m/s.
    pub velocity: Vec<Vec<f64>>,
}

/// One realisation of a track as its harmonics: the profile of each excitation e is
/// z_e(t) = Σ_j 2·Re(Z_ej·e^{2πi·f_j·t}), f_j = bins(j)·rate/samples, so Z_ej = A_ej/2·e^{iφ_ej}.
#[derive(Clone, Debug, PartialEq)]
pub struct Harmonics {
    /// The record the realisation is made for: `samples` samples at `rate` Hz, one period.
    pub rate: f64,
    pub samples: usize,
    /// The grid index j of each component: f_j = j·rate/samples, below the Nyquist frequency.
    pub bins: Vec<usize>,
    pub frequencies: Vec<f64>,
    /// The component of each excitation of the geometry the realisation was made for, and its
    /// Z_ej in the order of `bins`.
    pub amplitudes: Vec<(Component, Vec<Complex64>)>,
}

impl Harmonics {
    /// The spectrum U_kj = Σ_e w_ke·Z_ej·e^{−iω_j·τ_k} of input k of `geometry` (the one the
    /// realisation was made for) at each harmonic.
    pub fn input_spectrum(&self, geometry: &InputGeometry, input: usize) -> Vec<Complex64> {
        let mut u = vec![Complex64::default(); self.frequencies.len()];
        for (excitation, (_, z)) in geometry.excitations().iter().zip(&self.amplitudes) {
            for &(k, w) in &excitation.inputs {
                if k == input {
                    for (u, z) in u.iter_mut().zip(z) {
                        *u += w * z;
                    }
                }
            }
        }
        for (u, &f) in u.iter_mut().zip(&self.frequencies) {
            *u *= geometry.phase(input, f);
        }
        u
    }

    /// What each input of a model (`geometry`, the one the realisation was made for) sees,
    /// sampled `steps` times per sample of the record (at least once): one inverse real FFT
    /// per input and per rate, so the delays between axles are exact and u̇ the exact
    /// derivative.
    pub fn inputs(&self, geometry: &InputGeometry, steps: usize) -> TrackInputs {
        let steps = steps.max(1);
        let length = self.samples * steps;
        let mut planner = RealFftPlanner::<f64>::new();
        let inverse = planner.plan_fft_inverse(length);
        let mut spectrum = inverse.make_input_vec();
        let mut output = inverse.make_output_vec();
        let mut transform = |coefficient: &dyn Fn(usize) -> Complex64| {
            spectrum.fill(Complex64::default());
            for (slot, &j) in self.bins.iter().enumerate() {
                spectrum[j] = coefficient(slot);
            }
            inverse
                .process(&mut spectrum, &mut output)
                .expect("buffer lengths of the planned transform");
            output.clone()
        };
        let mut displacement = Vec::new();
        let mut velocity = Vec::new();
        for k in 0..geometry.kinds().len() {
            // The inverse FFT sums X_j·e^{2πijn/N} over both halves of the spectrum, so
            // X_j = Z_j·e^{−2πi·f_j·τ} gives Σ A_j·cos(2π·f_j·(t − τ) + φ_j).
            let u = self.input_spectrum(geometry, k);
            let coefficient = |slot: usize| u[slot];
            displacement.push(transform(&coefficient));
            let derivative = |slot: usize| {
                coefficient(slot) * Complex64::new(0.0, 2.0 * PI * self.frequencies[slot])
            };
            velocity.push(transform(&derivative));
        }
        TrackInputs {
            rate: self.rate * steps as f64,
            displacement,
            velocity,
        }
    }
}

/// SplitMix64 (Steele, Lea and Flood 2014): a small generator whose sequence for a seed is
/// fixed here, so that a seed names the same realisation in every release.
pub(crate) struct SplitMix64(pub(crate) u64);

impl SplitMix64 {
    pub(crate) fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform on [0, 1), from the 53 high bits.
    pub(crate) fn uniform(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// One realisation of `track` for the excitations of `geometry`, between `fmin` and `fmax` Hz
/// for a record of `samples` samples at `rate` Hz, drawn from `seed`.
///
/// The phases are drawn place by place (see [`crate::response::Excitation::place`]) and, at
/// each, for every component in the order of [`Component::ALL`] whether it enters or not, so
/// that the vertical profile and the alignment of a seed stay those of earlier releases (for
/// models whose foremost vertical and lateral inputs share a position, as every shipped one: the
/// delays now count from the foremost input of all).
pub fn track_harmonics(
    track: &TemporalSpectrum,
    geometry: &InputGeometry,
    fmin: f64,
    fmax: f64,
    rate: f64,
    samples: usize,
    seed: u64,
) -> Result<Harmonics, RealisationError> {
    if !(fmin > 0.0 && fmin < fmax && fmax <= rate / 2.0 && rate.is_finite()) {
        return Err(RealisationError::BadBand { fmin, fmax, rate });
    }
    let step = rate / samples.max(1) as f64;
    // Below the Nyquist frequency: a component there would have no phase of its own.
    let bins: Vec<usize> = (1..samples.div_ceil(2))
        .filter(|&j| (fmin..=fmax).contains(&(j as f64 * step)))
        .collect();
    if bins.is_empty() {
        return Err(RealisationError::EmptyBand {
            seconds: samples as f64 / rate,
            step,
            fmin,
            fmax,
        });
    }
    let frequencies: Vec<f64> = bins.iter().map(|&j| j as f64 * step).collect();
    let mut random = SplitMix64(seed);
    let excitations = geometry.excitations();
    let mut amplitudes = vec![(Component::Vertical, Vec::new()); excitations.len()];
    let places = excitations.iter().map(|e| e.place + 1).max().unwrap_or(0);
    for place in 0..places {
        for component in Component::ALL {
            let phases: Vec<f64> = frequencies
                .iter()
                .map(|_| 2.0 * PI * random.uniform())
                .collect();
            let Some(e) = excitations
                .iter()
                .position(|e| e.place == place && e.component == component)
            else {
                continue;
            };
            let mut z = Vec::with_capacity(bins.len());
            for (&frequency, &phase) in frequencies.iter().zip(&phases) {
                let value = track.psd(component, frequency);
                if !value.is_finite() || value < 0.0 {
                    return Err(RealisationError::NotFinite { frequency, value });
                }
                let amplitude = (2.0 * value * step).sqrt();
                z.push(Complex64::from_polar(0.5 * amplitude, phase));
            }
            amplitudes[e] = (component, z);
        }
    }
    Ok(Harmonics {
        rate,
        samples,
        bins,
        frequencies,
        amplitudes,
    })
}

/// The inputs of a model (`geometry`) over `samples` samples at `rate` Hz of one realisation
/// of `track` between `fmin` and `fmax` Hz, drawn from `seed`: [`track_harmonics`] sampled by
/// [`Harmonics::inputs`].
pub fn track_inputs(
    geometry: &InputGeometry,
    track: &TemporalSpectrum,
    fmin: f64,
    fmax: f64,
    rate: f64,
    samples: usize,
    seed: u64,
) -> Result<TrackInputs, RealisationError> {
    Ok(track_harmonics(track, geometry, fmin, fmax, rate, samples, seed)?.inputs(geometry, 1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::TrackInput;
    use crate::signal::welch;
    use crate::spectra::{AxleCoherence, ComponentSet, Track, TrackSpectrum};

    const RATE: f64 = 200.0;

    fn fra4() -> Track {
        Track::from("fra:4".parse::<TrackSpectrum>().unwrap())
    }

    fn setup() -> (InputGeometry, TemporalSpectrum) {
        // Two vertical inputs 2.5 m apart and one lateral, at 20 m/s.
        let track = fra4();
        let geometry = InputGeometry::new(
            &[
                TrackInput::Vertical,
                TrackInput::Vertical,
                TrackInput::Lateral,
            ],
            &[1.25, -1.25, 0.0],
            20.0,
            track.components(),
            track.coherence(),
        )
        .unwrap();
        (geometry, track.at_speed(20.0).unwrap())
    }

    #[test]
    fn the_mean_square_is_the_spectrum_integral_and_the_delays_exact() {
        let (geometry, track) = setup();
        let samples = 40_000;
        let inputs = track_inputs(&geometry, &track, 0.5, 40.0, RATE, samples, 7).unwrap();
        let step = RATE / samples as f64;
        let integral: f64 = (1..=samples / 2)
            .map(|j| j as f64 * step)
            .filter(|f| (0.5..=40.0).contains(f))
            .map(|f| track.psd(Component::Vertical, f) * step)
            .sum();
        let mean_square =
            inputs.displacement[0].iter().map(|u| u * u).sum::<f64>() / samples as f64;
        assert!(
            (mean_square / integral - 1.0).abs() < 1e-10,
            "{mean_square} vs {integral}"
        );
        // The rear input sees the front one's profile 2.5 m / 20 m/s later; compare with the
        // harmonic sum evaluated directly at a few samples.
        let delay = geometry.delays()[1];
        assert!((delay - 0.125).abs() < 1e-15);
        let lag = (delay * RATE).round() as usize;
        for n in [lag, 1000, 12_345, samples - 1] {
            let (front, rear) = (inputs.displacement[0][n - lag], inputs.displacement[1][n]);
            assert!(
                (front - rear).abs() < 1e-9 * mean_square.sqrt(),
                "{n}: {front} vs {rear}"
            );
        }
        // The velocity is the derivative: central differences of a densely sampled record.
        let u = &inputs.displacement[2];
        let v = &inputs.velocity[2];
        let scale = v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let mut worst: f64 = 0.0;
        for n in 1..samples - 1 {
            let difference = (u[n + 1] - u[n - 1]) * RATE / 2.0;
            worst = worst.max((difference - v[n]).abs());
        }
        // The central difference errs by (ω·Δt)²/6 at 40 Hz: 10 %.
        assert!(worst < 0.2 * scale, "{worst} of {scale}");
        // The same seed gives the same record; another seed another one.
        let again = track_inputs(&geometry, &track, 0.5, 40.0, RATE, samples, 7).unwrap();
        assert_eq!(again, inputs);
        let other = track_inputs(&geometry, &track, 0.5, 40.0, RATE, samples, 8).unwrap();
        assert_ne!(other.displacement[0], inputs.displacement[0]);
    }

    #[test]
    fn the_welch_psd_of_a_realisation_reproduces_the_spectrum() {
        let (geometry, track) = setup();
        let samples = 120_000;
        let inputs = track_inputs(&geometry, &track, 0.5, 40.0, RATE, samples, 11).unwrap();
        for (k, component) in [(0, Component::Vertical), (2, Component::Alignment)] {
            // Segments of 40 s, so that the Hann window's leakage from the steeper spectrum
            // below an octave stays small (3 % in 1–2 Hz; 10 % with 10-s segments).
            let (f, psd) = welch(&inputs.displacement[k], RATE, 8000).unwrap();
            // Over octaves inside the band, the estimate's integral against the spectrum's.
            for (low, high) in [
                (1.0, 2.0),
                (2.0, 4.0),
                (4.0, 8.0),
                (8.0, 16.0),
                (16.0, 32.0),
            ] {
                let estimate: f64 = (0..f.len())
                    .filter(|&i| f[i] >= low && f[i] < high)
                    .map(|i| psd[i] * (f[1] - f[0]))
                    .sum();
                let exact: f64 = (0..1000)
                    .map(|i| {
                        let x = low + (high - low) * (i as f64 + 0.5) / 1000.0;
                        track.psd(component, x) * (high - low) / 1000.0
                    })
                    .sum();
                assert!(
                    (estimate / exact - 1.0).abs() < 0.05,
                    "{component} {low}–{high} Hz: {estimate} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn two_rails_are_their_mean_and_their_difference() {
        // The rails of one axle: their mean is the vertical profile that a `vertical` input of
        // the same seed sees (so adding the cross-level keeps a seed's profile), and their
        // difference has the cross-level's mean square.
        let track = fra4();
        let rails = [TrackInput::VerticalLeft, TrackInput::VerticalRight];
        let geometry = |kinds: &[TrackInput], components| {
            InputGeometry::new(
                kinds,
                &[0.0; 2][..kinds.len()],
                20.0,
                components,
                track.coherence(),
            )
            .unwrap()
        };
        let temporal = track.at_speed(20.0).unwrap();
        let samples = 40_000;
        let two = geometry(&rails, track.components());
        let u = track_inputs(&two, &temporal, 0.5, 40.0, RATE, samples, 3).unwrap();
        let profile = ComponentSet::of([Component::Vertical, Component::Alignment]);
        let one = geometry(&[TrackInput::Vertical], profile);
        let only_profile = Track::new(track.spectrum(), Some(profile), AxleCoherence::Full)
            .unwrap()
            .at_speed(20.0)
            .unwrap();
        let v = track_inputs(&one, &only_profile, 0.5, 40.0, RATE, samples, 3).unwrap();
        let step = RATE / samples as f64;
        let integral = |component| -> f64 {
            (1..samples / 2)
                .map(|j| j as f64 * step)
                .filter(|f| (0.5..=40.0).contains(f))
                .map(|f| temporal.psd(component, f) * step)
                .sum()
        };
        let (left, right) = (&u.displacement[0], &u.displacement[1]);
        let scale = integral(Component::Vertical).sqrt();
        for n in 0..samples {
            let mean = 0.5 * (left[n] + right[n]);
            assert!((mean - v.displacement[0][n]).abs() < 1e-12 * scale, "{n}");
        }
        let difference: f64 = left
            .iter()
            .zip(right)
            .map(|(l, r)| (l - r).powi(2))
            .sum::<f64>()
            / samples as f64;
        let cross_level = integral(Component::CrossLevel);
        assert!(
            (difference / cross_level - 1.0).abs() < 1e-10,
            "{difference} vs {cross_level}"
        );
    }

    #[test]
    fn bad_bands_are_errors() {
        let (geometry, track) = setup();
        let make =
            |fmin, fmax, samples| track_inputs(&geometry, &track, fmin, fmax, RATE, samples, 1);
        assert!(matches!(
            make(0.0, 40.0, 1000),
            Err(RealisationError::BadBand { .. })
        ));
        assert!(matches!(
            make(5.0, 4.0, 1000),
            Err(RealisationError::BadBand { .. })
        ));
        assert!(matches!(
            make(1.0, 150.0, 1000),
            Err(RealisationError::BadBand { .. })
        ));
        // 1 s of record: its grid (1 Hz) has nothing between 0.2 and 0.8 Hz.
        assert!(matches!(
            make(0.2, 0.8, 200),
            Err(RealisationError::EmptyBand { .. })
        ));
    }
}
