//! Time-signal analysis, one module for simulated and measured accelerations alike: frequency
//! weighting of a record (the analog ISO 2631-1 and EN 12299 weightings of [`Weighting`],
//! applied as a digital FIR filter), the EN 12299 continuous comfort cc(t) and mean comfort
//! N_MV, the ISO 2631-1 figures of a weighted record (a_w, running rms, MTVV, VDV, crest
//! factor), and Welch's power spectral density (ride-analysis §7).
//!
//! A record is a slice of accelerations in m/s², sampled uniformly at `rate` Hz; times are in s,
//! PSDs one-sided in (m/s²)²/Hz.

use std::f64::consts::PI;
use std::ops::Range;

use num_complex::Complex64;
use realfft::RealFftPlanner;

use crate::Direction;
use crate::bands::{BandError, SampledPsd};
use crate::comfort::{BandValue, Weighting, band_values, sperling_index};

/// Why a record could not be analysed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SignalError {
    /// The sampling rate is not a positive finite number.
    #[error("the sampling rate must be a positive number of hertz, not {rate}")]
    BadRate { rate: f64 },
    /// A sample is NaN or infinite.
    #[error("sample {index} is {value}, not a finite acceleration")]
    NotFinite { index: usize, value: f64 },
    /// The record is shorter than what the figure needs.
    #[error("the record has {samples} samples ({seconds:.3} s), too short for {what}")]
    TooShort {
        samples: usize,
        seconds: f64,
        what: &'static str,
    },
    /// A Welch segment of fewer than 8 samples, or longer than the record.
    #[error(
        "a Welch segment of {segment} samples does not fit a record of {samples} (at least 8, at most the record)"
    )]
    BadSegment { segment: usize, samples: usize },
    /// Every channel of a record is constant: none has figures.
    #[error("every channel is constant ({}): no sensor signal to analyse", channels.join(", "))]
    Dead { channels: Vec<String> },
    #[error(transparent)]
    Band(#[from] BandError),
}

/// The memory of the weighting filters, s: their impulse responses have decayed below 1e-15 of
/// their peak after it (the slowest pole, of the 0.4 Hz high-pass, decays as e^(−1.78·t)).
pub const WEIGHTING_MEMORY: f64 = 20.0;

/// The EN 12299 integration time of cc(t) and of the 5-s rms values of N_MV, s.
pub const COMFORT_WINDOW: f64 = 5.0;

/// The EN 12299 block of the mean comfort N_MV, s (five minutes: 60 values of 5 s).
pub const COMFORT_BLOCK: f64 = 300.0;

/// The ISO 2631-1 integration time of the running rms and so of the MTVV, s.
pub const RUNNING_RMS_WINDOW: f64 = 1.0;

fn check(samples: &[f64], rate: f64) -> Result<(), SignalError> {
    if !(rate.is_finite() && rate > 0.0) {
        return Err(SignalError::BadRate { rate });
    }
    match samples.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(SignalError::NotFinite {
            index,
            value: samples[index],
        }),
        None => Ok(()),
    }
}

/// [`weighted`] of each of the `pieces` of a record with gaps, filtered on its own (no filter
/// runs across a gap) and joined again.
pub fn weighted_pieces(
    samples: &[f64],
    pieces: &[Range<usize>],
    rate: f64,
    weighting: Weighting,
) -> Result<Vec<f64>, SignalError> {
    let mut out = Vec::with_capacity(samples.len());
    for piece in pieces {
        out.extend(weighted(&samples[piece.clone()], rate, weighting)?);
    }
    Ok(out)
}

/// The record `samples` (m/s², `rate` Hz) weighted by `weighting`: filtered by the FIR filter
/// whose frequency response is the analog weighting W(i·2πf) sampled every rate/L Hz, applied
/// by FFT over the record padded with [`WEIGHTING_MEMORY`] of zeros (L samples in all). The
/// padding holds the filter's whole impulse response, so nothing wraps around and the output is
/// the causal response of a filter at rest before the record. Its magnitude and phase equal the
/// analog weighting's at every frequency of that grid, and between them to the decay of the
/// analog impulse response: 1.5e-6 from 0.5 to 40 Hz at 200 Hz sampling, where 2 % is asked
/// (a bilinear transform prewarped at a stage's 16 Hz corner maps 40 Hz to 45 Hz there). The first
/// [`WEIGHTING_MEMORY`] seconds are the filter's start from rest.
pub fn weighted(samples: &[f64], rate: f64, weighting: Weighting) -> Result<Vec<f64>, SignalError> {
    check(samples, rate)?;
    if samples.is_empty() {
        return Ok(Vec::new());
    }
    let length = samples.len() + (WEIGHTING_MEMORY * rate).ceil() as usize;
    let mut planner = RealFftPlanner::<f64>::new();
    let forward = planner.plan_fft_forward(length);
    let inverse = planner.plan_fft_inverse(length);
    let mut buffer = vec![0.0; length];
    buffer[..samples.len()].copy_from_slice(samples);
    let mut spectrum = forward.make_output_vec();
    // The lengths match by construction, so the transforms cannot fail.
    forward
        .process(&mut buffer, &mut spectrum)
        .expect("buffer lengths of the planned transform");
    let bins = spectrum.len();
    for (k, value) in spectrum.iter_mut().enumerate() {
        let response = weighting.response(k as f64 * rate / length as f64);
        *value *= response / length as f64;
        // The zero and (for even L) the Nyquist bin of a real signal are real.
        if k == 0 || (length.is_multiple_of(2) && k == bins - 1) {
            *value = Complex64::new(value.re, 0.0);
        }
    }
    inverse
        .process(&mut spectrum, &mut buffer)
        .expect("buffer lengths of the planned transform");
    buffer.truncate(samples.len());
    Ok(buffer)
}

/// Prefix sums of x², for rms values over any window in O(1).
fn prefix_squares(samples: &[f64]) -> Vec<f64> {
    let mut sums = Vec::with_capacity(samples.len() + 1);
    let mut total = 0.0;
    sums.push(0.0);
    for v in samples {
        total += v * v;
        sums.push(total);
    }
    sums
}

/// The number of samples of a window of `seconds`, at least one.
fn window_samples(seconds: f64, rate: f64) -> usize {
    ((seconds * rate).round() as usize).max(1)
}

/// The running rms √((1/τ)·∫_{t−τ}^{t} x² dt) with linear integration over τ = `window` s, at
/// every sample from the first full window on (sample `w − 1`, w = τ·rate); empty when the
/// record is shorter than one window. cc(t) is this of a weighted record with τ = 5 s.
pub fn running_rms(samples: &[f64], rate: f64, window: f64) -> Result<Vec<f64>, SignalError> {
    check(samples, rate)?;
    let w = window_samples(window, rate);
    let sums = prefix_squares(samples);
    Ok((w..=samples.len())
        .map(|end| ((sums[end] - sums[end - w]).max(0.0) / w as f64).sqrt())
        .collect())
}

/// The rms of each consecutive, non-overlapping block of `block` s (a trailing partial block
/// left out).
pub fn block_rms(samples: &[f64], rate: f64, block: f64) -> Result<Vec<f64>, SignalError> {
    check(samples, rate)?;
    let w = window_samples(block, rate);
    Ok(samples
        .chunks_exact(w)
        .map(|c| (c.iter().map(|v| v * v).sum::<f64>() / w as f64).sqrt())
        .collect())
}

/// The p-th percentile (0 ≤ p ≤ 100) of `values` by linear interpolation between the order
/// statistics, at rank (n − 1)·p/100 (the "R-7" rule of spreadsheets' PERCENTILE); `None` for
/// no values.
pub fn percentile(values: &[f64], p: f64) -> Option<f64> {
    if values.is_empty() {
        return None;
    }
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let rank = (sorted.len() - 1) as f64 * p.clamp(0.0, 100.0) / 100.0;
    let (low, high) = (rank.floor() as usize, rank.ceil() as usize);
    Some(sorted[low] + (sorted[high] - sorted[low]) * (rank - low as f64))
}

/// The EN 12299 mean comfort of one block of a record.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ComfortBlock {
    /// Start and length of the block, s.
    pub start: f64,
    pub duration: f64,
    /// 95th percentiles of the 5-s rms values of the weighted x (Wd), y (Wd) and z (Wb)
    /// accelerations, m/s²; x is 0 where there is no longitudinal record.
    pub x95: f64,
    pub y95: f64,
    pub z95: f64,
    /// N_MV = 6·√(x95² + y95² + z95²).
    pub n_mv: f64,
    /// Whether the block is a whole 5-minute block of the standard; a record shorter than
    /// 5 minutes gives one block of its whole length, not the standard's figure.
    pub complete: bool,
}

/// The EN 12299 mean comfort N_MV (standard method) of one place, block by block: the weighted
/// accelerations `x` (Wd, or `None` where the model or record has no longitudinal one, taken as
/// 0), `y` (Wd) and `z` (Wb), of equal length, sampled at `rate` Hz; their consecutive 5-s rms
/// values; over each whole 5-minute block the 95th percentiles (see [`percentile`]). A record
/// shorter than 5 minutes gives one block over all its whole 5-s values, marked incomplete.
pub fn mean_comfort(
    x: Option<&[f64]>,
    y: &[f64],
    z: &[f64],
    rate: f64,
) -> Result<Vec<ComfortBlock>, SignalError> {
    let five = |s: &[f64]| block_rms(s, rate, COMFORT_WINDOW);
    let (xs, ys, zs) = (x.map(five).transpose()?, five(y)?, five(z)?);
    let values = ys
        .len()
        .min(zs.len())
        .min(xs.as_ref().map_or(usize::MAX, Vec::len));
    if values == 0 {
        return Err(SignalError::TooShort {
            samples: y.len().min(z.len()),
            seconds: y.len().min(z.len()) as f64 / rate,
            what: "one 5-s rms value of N_MV",
        });
    }
    let per_block = (COMFORT_BLOCK / COMFORT_WINDOW).round() as usize;
    let (blocks, size, complete) = if values >= per_block {
        (values / per_block, per_block, true)
    } else {
        (1, values, false)
    };
    let step = window_samples(COMFORT_WINDOW, rate) as f64 / rate;
    Ok((0..blocks)
        .map(|b| {
            let range = b * size..(b + 1) * size;
            let p95 = |v: &[f64]| percentile(&v[range.clone()], 95.0).unwrap_or(0.0);
            let (x95, y95, z95) = (xs.as_deref().map_or(0.0, p95), p95(&ys), p95(&zs));
            ComfortBlock {
                start: (b * size) as f64 * step,
                duration: size as f64 * step,
                x95,
                y95,
                z95,
                n_mv: 6.0 * (x95 * x95 + y95 * y95 + z95 * z95).sqrt(),
                complete,
            }
        })
        .collect())
}

/// The ISO 2631-1 figures of a weighted acceleration record.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WeightedFigures {
    /// The rms over the record, m/s².
    pub a_w: f64,
    /// The maximum transient vibration value: the largest running rms over 1 s, m/s².
    pub mtvv: f64,
    /// The vibration dose value (∫ a_w⁴ dt)^(1/4), m/s^1.75.
    pub vdv: f64,
    /// max |a_w(t)| / a_w (the basic rms method is adequate up to 9).
    pub crest_factor: f64,
}

/// a_w, MTVV, VDV and crest factor of the weighted record `samples` at `rate` Hz; an error for
/// a record shorter than the 1-s running rms, or of zero rms (whose crest factor is undefined).
pub fn weighted_figures(samples: &[f64], rate: f64) -> Result<WeightedFigures, SignalError> {
    check(samples, rate)?;
    let running = running_rms(samples, rate, RUNNING_RMS_WINDOW)?;
    let too_short = |what| SignalError::TooShort {
        samples: samples.len(),
        seconds: samples.len() as f64 / rate,
        what,
    };
    let mtvv = running
        .iter()
        .copied()
        .reduce(f64::max)
        .ok_or(too_short("the 1-s running rms"))?;
    let n = samples.len() as f64;
    let a_w = (samples.iter().map(|v| v * v).sum::<f64>() / n).sqrt();
    if a_w == 0.0 {
        return Err(too_short("a crest factor: its rms is zero"));
    }
    let vdv = (samples.iter().map(|v| v.powi(4)).sum::<f64>() / rate).powf(0.25);
    let peak = samples.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    Ok(WeightedFigures {
        a_w,
        mtvv,
        vdv,
        crest_factor: peak / a_w,
    })
}

/// Welch's estimate of the one-sided PSD of `samples` at `rate` Hz: segments of `segment`
/// samples overlapping by half, each with its mean removed and a Hann window, the periodograms
/// averaged. Returns (frequencies 0, Δf, …, rate/2 Hz; PSD in (unit)²/Hz), scaled so that
/// Σ PSD·Δf is the mean of the windowed segments' power Σ(w·x)²/Σw², which estimates the
/// variance of the record.
pub fn welch(
    samples: &[f64],
    rate: f64,
    segment: usize,
) -> Result<(Vec<f64>, Vec<f64>), SignalError> {
    welch_pieces(
        samples,
        std::slice::from_ref(&(0..samples.len())),
        rate,
        segment,
    )
}

/// [`welch`] over the `pieces` of a record with gaps: the segments lie inside the pieces, none
/// across a gap, and their periodograms are averaged together; a piece shorter than a segment
/// adds none.
pub fn welch_pieces(
    samples: &[f64],
    pieces: &[Range<usize>],
    rate: f64,
    segment: usize,
) -> Result<(Vec<f64>, Vec<f64>), SignalError> {
    check(samples, rate)?;
    let longest = pieces.iter().map(|p| p.len()).max().unwrap_or(0);
    if segment < 8 || segment > longest {
        return Err(SignalError::BadSegment {
            segment,
            samples: longest,
        });
    }
    let window: Vec<f64> = (0..segment)
        .map(|n| 0.5 - 0.5 * (2.0 * PI * n as f64 / segment as f64).cos())
        .collect();
    let power: f64 = window.iter().map(|w| w * w).sum();
    let mut planner = RealFftPlanner::<f64>::new();
    let fft = planner.plan_fft_forward(segment);
    let mut buffer = fft.make_input_vec();
    let mut spectrum = fft.make_output_vec();
    let mut psd = vec![0.0; spectrum.len()];
    let hop = segment / 2;
    let mut count = 0;
    for piece in pieces {
        let piece = &samples[piece.clone()];
        let mut start = 0;
        while start + segment <= piece.len() {
            let part = &piece[start..start + segment];
            let mean = part.iter().sum::<f64>() / segment as f64;
            for ((b, x), w) in buffer.iter_mut().zip(part).zip(&window) {
                *b = (x - mean) * w;
            }
            fft.process(&mut buffer, &mut spectrum)
                .expect("buffer lengths of the planned transform");
            for (p, x) in psd.iter_mut().zip(&spectrum) {
                *p += x.norm_sqr();
            }
            count += 1;
            start += hop;
        }
    }
    let last = psd.len() - 1;
    for (k, p) in psd.iter_mut().enumerate() {
        // One-sided: every bin but zero and (for an even segment) Nyquist counts twice.
        let sides = if k == 0 || (segment.is_multiple_of(2) && k == last) {
            1.0
        } else {
            2.0
        };
        *p *= sides / (count as f64 * power * rate);
    }
    let frequencies = (0..psd.len())
        .map(|k| k as f64 * rate / segment as f64)
        .collect();
    Ok((frequencies, psd))
}

/// The equivalent degrees of freedom ν of [`welch`]'s estimate at a bin inside (0, Nyquist) of
/// a record of `samples` samples in segments of `segment`: 2 per segment for K segments, less
/// for the overlap of neighbouring windows (Welch 1967; Percival and Walden 1993, eq. 292b),
/// ν = 2K/(1 + 2·Σ_{m=1}^{K−1} (1 − m/K)·ρ(m)²), where ρ(m) = Σ w_n·w_{n+m·hop}/Σ w_n² is the
/// correlation of two windows m hops apart (1/6 for Hann windows overlapping by half).
pub fn welch_degrees_of_freedom(samples: usize, segment: usize) -> f64 {
    if segment == 0 || segment > samples {
        return 0.0;
    }
    let hop = segment / 2;
    let count = (samples - segment) / hop.max(1) + 1;
    let window: Vec<f64> = (0..segment)
        .map(|n| 0.5 - 0.5 * (2.0 * PI * n as f64 / segment as f64).cos())
        .collect();
    let power: f64 = window.iter().map(|w| w * w).sum();
    let k = count as f64;
    let mut correlated = 0.0;
    for m in 1..count {
        let shift = m * hop;
        if shift >= segment {
            break;
        }
        let rho: f64 = (0..segment - shift)
            .map(|n| window[n] * window[n + shift])
            .sum::<f64>()
            / power;
        correlated += (1.0 - m as f64 / k) * rho * rho;
    }
    2.0 * k / (1.0 + 2.0 * correlated)
}

/// The default Welch segment, s: 0.1 Hz resolution, 60 segments (averaged as 119 with the
/// overlap) in a 5-minute record.
pub const WELCH_SEGMENT: f64 = 10.0;

/// The figures of one acceleration record in one direction, the same for a simulated and a
/// measured one.
#[derive(Clone, Debug, PartialEq)]
pub struct ChannelFigures {
    /// The rms of the record, m/s².
    pub rms: f64,
    /// The ISO 2631-1 weighting of the direction (Wk vertical, Wd lateral) and the figures of
    /// the weighted record.
    pub weighting: Weighting,
    pub weighted: WeightedFigures,
    /// Welch's PSD of the record (see [`welch`]) from its first non-zero frequency, Hz and
    /// (m/s²)²/Hz.
    pub frequencies: Vec<f64>,
    pub psd: Vec<f64>,
    /// The one-third-octave band rms from the Welch PSD, against the ISO 2631 8-hour boundary.
    pub bands: Vec<BandValue>,
    /// Sperling's Wz from the Welch PSD.
    pub sperling_wz: f64,
}

/// The figures of the acceleration record `samples` (m/s², `rate` Hz) in `direction`, its
/// Welch PSD over segments of `segment` samples.
pub fn channel_figures(
    samples: &[f64],
    pieces: &[Range<usize>],
    rate: f64,
    direction: Direction,
    segment: usize,
) -> Result<ChannelFigures, SignalError> {
    check(samples, rate)?;
    let weighting = Weighting::for_direction(direction);
    let weighted = weighted_figures(&weighted_pieces(samples, pieces, rate, weighting)?, rate)?;
    let (mut frequencies, mut psd) = welch_pieces(samples, pieces, rate, segment)?;
    // The zero frequency, where the mean was removed, is not part of the spectrum.
    frequencies.remove(0);
    psd.remove(0);
    let sampled = SampledPsd::new(&frequencies, &psd)?;
    let bands = band_values(direction, &sampled);
    let sperling_wz = sperling_index(&sampled, direction);
    Ok(ChannelFigures {
        rms: (samples.iter().map(|v| v * v).sum::<f64>() / samples.len() as f64).sqrt(),
        weighting,
        weighted,
        bands,
        sperling_wz,
        frequencies,
        psd,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_degrees_of_freedom_give_the_scatter_of_a_welch_estimate() {
        // White noise in records of three half-overlapping segments: ln Ŝ over the interior
        // bins of 4000 records scatters as ψ′(ν/2) with the overlap's ν ≈ 5.79, not with 2K = 6
        // (3.7 % apart; the estimate's own error here is below 1 %).
        let (segment, samples, records) = (64, 128, 4000);
        let nu = welch_degrees_of_freedom(samples, segment);
        assert!(
            (nu - 6.0 / (1.0 + 2.0 * (2.0 / 3.0) / 36.0)).abs() < 1e-3,
            "{nu}"
        );
        let mut state = 0x853c_49e6_748f_ea9b_u64;
        let mut uniform = || {
            state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut logs = Vec::new();
        for _ in 0..records {
            let x: Vec<f64> = (0..samples)
                .map(|_| {
                    let (u, v) = (1.0 - uniform(), uniform());
                    (-2.0 * u.ln()).sqrt() * (2.0 * PI * v).cos()
                })
                .collect();
            let (_, psd) = welch(&x, 1.0, segment).unwrap();
            // Unit variance at rate 1 Hz: S = 2 on the one-sided bins.
            logs.extend(psd[2..segment / 2 - 1].iter().map(|g| (g / 2.0).ln()));
        }
        let n = logs.len() as f64;
        let mean = logs.iter().sum::<f64>() / n;
        let variance = logs.iter().map(|l| (l - mean).powi(2)).sum::<f64>() / (n - 1.0);
        let half = nu / 2.0;
        let expected = crate::calibrate::trigamma(half);
        assert!(
            (variance / expected - 1.0).abs() < 0.015,
            "{variance} vs ψ′(ν/2) = {expected}"
        );
        let bias = crate::calibrate::digamma(half) - half.ln();
        assert!((mean - bias).abs() < 0.01, "{mean} vs {bias}");
    }

    const RATE: f64 = 200.0;

    fn sine(amplitude: f64, frequency: f64, seconds: f64) -> Vec<f64> {
        (0..(seconds * RATE) as usize)
            .map(|n| amplitude * (2.0 * PI * frequency * n as f64 / RATE).sin())
            .collect()
    }

    /// The amplitude of the sinusoid of `frequency` in `samples[from..]`: the least-squares fit
    /// of a·sin + b·cos (the 2 × 2 normal equations, exact for a pure sinusoid over any span).
    fn amplitude(samples: &[f64], frequency: f64, from: usize) -> f64 {
        let (mut ss, mut sc, mut cc, mut ys, mut yc) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for (n, v) in samples.iter().enumerate().skip(from) {
            let (s, c) = (2.0 * PI * frequency * n as f64 / RATE).sin_cos();
            (ss, sc, cc) = (ss + s * s, sc + s * c, cc + c * c);
            (ys, yc) = (ys + v * s, yc + v * c);
        }
        let det = ss * cc - sc * sc;
        let (a, b) = ((ys * cc - yc * sc) / det, (yc * ss - ys * sc) / det);
        a.hypot(b)
    }

    #[test]
    fn digital_weightings_match_the_analog_ones_at_every_band_centre() {
        // The exact one-third-octave centres 10^(n/10) Hz from 0.5 to 40 Hz.
        let centres: Vec<f64> = (-3..=16).map(|n| 10f64.powf(f64::from(n) / 10.0)).collect();
        for w in [
            Weighting::Wk,
            Weighting::Wd,
            Weighting::Wb,
            Weighting::Wc,
            Weighting::Wp,
        ] {
            let mut worst: f64 = 0.0;
            for &centre in &centres {
                // 100 s after the filter's 20-s start; the least-squares fit over that many
                // periods errs by far less than the bound.
                let x = sine(1.0, centre, 120.0);
                let y = weighted(&x, RATE, w).unwrap();
                let digital = amplitude(&y, centre, (WEIGHTING_MEMORY * RATE) as usize);
                let analog = w.magnitude(centre);
                let error = (digital / analog - 1.0).abs();
                worst = worst.max(error);
                assert!(error <= 0.02, "{w:?} at {centre} Hz: {digital} vs {analog}");
            }
            println!("{w:?}: largest error {worst:.1e} from 0.5 to 40 Hz");
            assert!(worst < 1e-4, "{w:?}: {worst}");
        }
    }

    #[test]
    fn cc_of_a_sine_is_its_weighted_rms() {
        for w in [Weighting::Wb, Weighting::Wd] {
            let a = 0.7;
            let y = weighted(&sine(a, 1.0, 60.0), RATE, w).unwrap();
            let cc = running_rms(&y, RATE, COMFORT_WINDOW).unwrap();
            let expected = a * w.magnitude(1.0) / 2f64.sqrt();
            // After the filter's start (20 s) and one window.
            for v in &cc[(25.0 * RATE) as usize..] {
                assert!(
                    (v / expected - 1.0).abs() <= 0.005,
                    "{w:?}: {v} vs {expected}"
                );
            }
        }
    }

    #[test]
    fn weighting_an_empty_or_bad_record() {
        assert_eq!(weighted(&[], RATE, Weighting::Wb), Ok(Vec::new()));
        assert!(matches!(
            weighted(&[0.0, f64::NAN], RATE, Weighting::Wb),
            Err(SignalError::NotFinite { index: 1, .. })
        ));
        assert!(matches!(
            weighted(&[0.0], 0.0, Weighting::Wb),
            Err(SignalError::BadRate { .. })
        ));
    }

    #[test]
    fn iso_figures_of_a_sine() {
        // 50 s of a 2 Hz sine of amplitude A: a_w = A/√2, MTVV = A/√2 (a 1-s window holds two
        // periods), VDV = (3/8·A⁴·T)^(1/4), crest factor √2.
        let a = 1.3;
        let x = sine(a, 2.0, 50.0);
        let f = weighted_figures(&x, RATE).unwrap();
        let rel = |x: f64, y: f64| (x / y - 1.0).abs();
        assert!(rel(f.a_w, a / 2f64.sqrt()) < 1e-12, "{f:?}");
        assert!(rel(f.mtvv, a / 2f64.sqrt()) < 1e-12, "{f:?}");
        assert!(
            rel(f.vdv, (3.0 / 8.0 * a.powi(4) * 50.0).powf(0.25)) < 1e-12,
            "{f:?}"
        );
        assert!(rel(f.crest_factor, 2f64.sqrt()) < 1e-6, "{f:?}");
        assert!(matches!(
            weighted_figures(&x[..100], RATE),
            Err(SignalError::TooShort { .. })
        ));
        assert!(weighted_figures(&vec![0.0; 400], RATE).is_err());
    }

    #[test]
    fn running_rms_follows_a_step() {
        // 0 for 2 s, then 1: the 1-s running rms rises linearly in mean square.
        let x: Vec<f64> = (0..800).map(|n| if n < 400 { 0.0 } else { 1.0 }).collect();
        let r = running_rms(&x, RATE, 1.0).unwrap();
        assert_eq!(r.len(), 800 - 200 + 1);
        // The window ending at sample 499 holds 100 ones of 200.
        assert!((r[499 - 199] - 0.5f64.sqrt()).abs() < 1e-12);
        assert!((r[r.len() - 1] - 1.0).abs() < 1e-12);
        assert!(running_rms(&x[..10], RATE, 1.0).unwrap().is_empty());
    }

    #[test]
    fn percentiles_interpolate_between_order_statistics() {
        let v = [5.0, 1.0, 4.0, 2.0, 3.0];
        assert_eq!(percentile(&v, 0.0), Some(1.0));
        assert_eq!(percentile(&v, 100.0), Some(5.0));
        assert_eq!(percentile(&v, 50.0), Some(3.0));
        assert_eq!(percentile(&v, 95.0), Some(4.8));
        assert_eq!(percentile(&[], 95.0), None);
    }

    #[test]
    fn mean_comfort_of_steady_sines() {
        // Sines of constant amplitude: every 5-s rms is A/√2, so N_MV = 6·√(Σ A²/2).
        let (ay, az) = (0.2, 0.3);
        let seconds = 2.0 * COMFORT_BLOCK + 7.0;
        let (y, z) = (sine(ay, 2.0, seconds), sine(az, 1.0, seconds));
        let blocks = mean_comfort(None, &y, &z, RATE).unwrap();
        assert_eq!(blocks.len(), 2);
        let expected = 6.0 * ((ay * ay + az * az) / 2.0).sqrt();
        for (b, block) in blocks.iter().enumerate() {
            assert!(block.complete && block.x95 == 0.0);
            assert!((block.n_mv - expected).abs() < 1e-9 * expected, "{block:?}");
            assert_eq!(block.start, b as f64 * COMFORT_BLOCK);
            assert_eq!(block.duration, COMFORT_BLOCK);
        }
        // A minute of record: one block of its twelve 5-s values, not the standard's figure.
        let short = mean_comfort(Some(&y[..12_000]), &y[..12_000], &z[..12_000], RATE).unwrap();
        assert_eq!(short.len(), 1);
        assert!(!short[0].complete && short[0].duration == 60.0 && short[0].x95 > 0.0);
        assert!(matches!(
            mean_comfort(None, &y[..100], &z[..100], RATE),
            Err(SignalError::TooShort { .. })
        ));
    }

    #[test]
    fn welch_psd_integrates_to_the_power() {
        // A sine on a bin frequency: Σ PSD·Δf = A²/2 exactly (Parseval), the peak at its bin.
        let (a, segment) = (0.8, 1024);
        let frequency = 40.0 * RATE / segment as f64;
        let x = sine(a, frequency, 60.0);
        let (f, psd) = welch(&x, RATE, segment).unwrap();
        let df = f[1] - f[0];
        let total: f64 = psd.iter().sum::<f64>() * df;
        assert!((total / (a * a / 2.0) - 1.0).abs() < 1e-9, "{total}");
        let peak = (0..psd.len())
            .max_by(|&i, &j| psd[i].total_cmp(&psd[j]))
            .unwrap();
        assert_eq!(peak, 40);
        assert_eq!(*f.last().unwrap(), RATE / 2.0);
        // White noise of variance σ²: a flat PSD of 2σ²/rate, within the scatter of 100
        // averaged segments (a few per cent).
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        let noise: Vec<f64> = (0..(segment * 50))
            .map(|_| {
                seed ^= seed << 13;
                seed ^= seed >> 7;
                seed ^= seed << 17;
                (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            })
            .collect();
        let variance = 1.0 / 12.0;
        let (_, psd) = welch(&noise, RATE, segment).unwrap();
        let total: f64 = psd.iter().sum::<f64>() * df;
        assert!(
            (total / variance - 1.0).abs() < 0.02,
            "{total} vs {variance}"
        );
        assert!(matches!(
            welch(&noise, RATE, 4),
            Err(SignalError::BadSegment { .. })
        ));
    }

    #[test]
    fn channel_figures_of_a_sine_put_its_rms_in_its_band() {
        // 0.3 m/s² at 5.01 Hz (the centre of the 5 Hz band) for 60 s at 200 Hz: the record's
        // rms, the band's rms from the Welch PSD and the weighted rms are A/√2 and A·|W|/√2.
        let (amplitude, frequency) = (0.3, 10f64.powf(0.7));
        let record = sine(amplitude, frequency, 60.0);
        let figures = channel_figures(
            &record,
            std::slice::from_ref(&(0..record.len())),
            RATE,
            Direction::Vertical,
            (10.0 * RATE) as usize,
        )
        .unwrap();
        let rms = amplitude / 2f64.sqrt();
        assert!((figures.rms / rms - 1.0).abs() < 1e-3, "{}", figures.rms);
        assert_eq!(figures.weighting, Weighting::Wk);
        let weighted = rms * Weighting::Wk.magnitude(frequency);
        // The first 20 s are the filter's start from rest, whose transient is part of a_w.
        assert!((figures.weighted.a_w / weighted - 1.0).abs() < 0.02);
        assert!((figures.frequencies[0] - 0.1).abs() < 1e-12);
        for b in &figures.bands {
            let r = b.rms.unwrap_or(0.0);
            if b.band.nominal == 5.0 {
                assert!((r / rms - 1.0).abs() < 0.005, "{r} vs {rms}");
            } else {
                assert!(r < 1e-3 * rms, "{} Hz: {r}", b.band.nominal);
            }
        }
        // The 80 Hz band ends at 89.1 Hz, inside the 100 Hz of the record.
        assert!(figures.bands.iter().all(|b| b.rms.is_some()));
    }
}
