//! One-third-octave bands (IEC 61260, base 10) from 1 to 80 Hz and the integrals of a sampled
//! power spectral density over them: band rms, overall rms, weighted integrals, peaks,
//! log-spaced frequency grids to sample on, and the check that a grid resolves the resonances
//! and bands it is used for.
//!
//! A PSD here is one-sided, sampled at strictly increasing frequencies in Hz (any spacing), and
//! integrated by the trapezoid rule of its piecewise-linear interpolant. For an acceleration PSD
//! in (m/s²)²/Hz the rms values are in m/s².

use std::cmp::Ordering;

/// Number of bands from 1 Hz (n = 0) to 80 Hz (n = 19).
pub const BAND_COUNT: usize = 20;

/// Nominal band-centre labels of IEC 61260 for n = 0…19.
pub const NOMINAL_LABELS: [&str; BAND_COUNT] = [
    "1", "1.25", "1.6", "2", "2.5", "3.15", "4", "5", "6.3", "8", "10", "12.5", "16", "20", "25",
    "31.5", "40", "50", "63", "80",
];

/// Nominal band-centre frequencies in Hz for n = 0…19.
pub const NOMINAL_CENTRES: [f64; BAND_COUNT] = [
    1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0, 25.0, 31.5, 40.0,
    50.0, 63.0, 80.0,
];

/// A sampled range covers a band edge that lies within this relative distance outside it: the
/// missing sliver is then negligible and grids built from the edge formula are not lost to
/// round-off.
const EDGE_TOLERANCE: f64 = 1e-9;

/// Why a sampled PSD or a frequency grid was rejected.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum BandError {
    /// The frequency and PSD slices differ in length.
    #[error("{frequencies} frequencies but {values} PSD values")]
    LengthMismatch { frequencies: usize, values: usize },
    /// Fewer than two samples: nothing to integrate.
    #[error("a sampled PSD needs at least two points, got {0}")]
    TooFewPoints(usize),
    /// A frequency that is NaN or infinite.
    #[error("frequency {index} is not finite: {value}")]
    FrequencyNotFinite { index: usize, value: f64 },
    /// Frequencies must strictly increase.
    #[error(
        "frequencies must strictly increase, but f[{index}] = {value} Hz follows {previous} Hz"
    )]
    NotIncreasing {
        index: usize,
        previous: f64,
        value: f64,
    },
    /// A PSD value that is NaN, infinite or negative.
    #[error("PSD value {index} must be finite and non-negative, got {value}")]
    BadValue { index: usize, value: f64 },
    /// A log-spaced grid needs 0 < start < stop, both finite.
    #[error("a log-spaced grid needs finite 0 < start < stop, got {start} to {stop} Hz")]
    BadRange { start: f64, stop: f64 },
    /// A log-spaced grid needs at least two points.
    #[error("a log-spaced grid needs at least two points, got {0}")]
    BadCount(usize),
}

/// Frequencies a grid needs per half-power width 2ζ·f_n of a resonance: the trapezoid rule
/// then integrates the resonance to within 0.4 % in variance (0.2 % in rms) wherever the grid
/// falls on it; with one it errs by up to 8 %.
pub const POINTS_PER_HALF_POWER_WIDTH: f64 = 2.0;

/// Frequencies a grid needs inside each one-third-octave band whose rms is reported.
pub const POINTS_PER_BAND: usize = 3;

/// Largest relative change of an rms value that adding the midpoints to a grid may make: 1 %.
pub const RMS_TOLERANCE: f64 = 0.01;

/// The geometric midpoint √(f_i·f_{i+1}) of each pair of neighbours of a grid (Hz): the grid
/// [`check_refinement`] compares with.
pub fn midpoints(frequencies: &[f64]) -> Vec<f64> {
    frequencies
        .windows(2)
        .map(|w| (w[0] * w[1]).sqrt())
        .collect()
}

/// Checks a grid a posteriori: the rms of each spectrum on `frequencies` against its rms on
/// the grid with every midpoint added (`psd` on the grid, `at_midpoints` on [`midpoints`]),
/// which catches what no rule above foresees, such as the ripple that the delays between
/// inputs put into a spectrum. A change above [`RMS_TOLERANCE`] is too coarse a grid.
pub fn check_refinement<'a>(
    frequencies: &[f64],
    spectra: impl IntoIterator<Item = (&'a str, &'a [f64], &'a [f64])>,
) -> Result<(), CoarseGrid> {
    let n = frequencies.len();
    if n < 2 {
        return Ok(());
    }
    let mids = midpoints(frequencies);
    let mut worst: Option<(f64, &str)> = None;
    for (name, psd, at_midpoints) in spectra {
        let coarse = SampledPsd::new(frequencies, psd).map(|s| s.total());
        let mut f = Vec::with_capacity(2 * n - 1);
        let mut v = Vec::with_capacity(2 * n - 1);
        for i in 0..n {
            f.push(frequencies[i]);
            v.push(psd[i]);
            if i + 1 < n {
                f.push(mids[i]);
                v.push(at_midpoints[i]);
            }
        }
        let fine = SampledPsd::new(&f, &v).map(|s| s.total());
        let (Ok(coarse), Ok(fine)) = (coarse, fine) else {
            continue;
        };
        if fine.is_nan() || fine <= 0.0 {
            continue;
        }
        let change = ((coarse / fine).sqrt() - 1.0).abs();
        if change > RMS_TOLERANCE && worst.is_none_or(|(w, _)| change > w) {
            worst = Some((change, name));
        }
    }
    let Some((change, name)) = worst else {
        return Ok(());
    };
    // The trapezoid rule errs as the square of the spacing once the grid resolves the
    // spectrum; until then, twice the grid is the least that can be asked.
    let estimate = (n as f64 * (change / RMS_TOLERANCE).sqrt() * 1.25).ceil() as usize;
    Err(CoarseGrid {
        reason: format!(
            "the rms of {name} changes by {:.2} % when a frequency is added between each two (at most {:.0} %)",
            100.0 * change,
            100.0 * RMS_TOLERANCE
        ),
        start: frequencies[0],
        stop: frequencies[n - 1],
        needed: estimate.max(2 * n - 1),
    })
}

/// A frequency grid too coarse for what is computed on it.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error(
    "the frequency grid is too coarse: {reason}; a log-spaced grid over {start}–{stop} Hz needs at least {needed} frequencies"
)]
pub struct CoarseGrid {
    pub reason: String,
    /// Hz.
    pub start: f64,
    pub stop: f64,
    /// The least number of log-spaced frequencies over `start`–`stop` that pass.
    pub needed: usize,
}

/// Checks that `frequencies` (Hz, increasing, at least two) resolve every resonance
/// (natural frequency Hz, damping ratio ζ) inside their range with
/// [`POINTS_PER_HALF_POWER_WIDTH`] and, with `bands`, hold [`POINTS_PER_BAND`] inside every
/// one-third-octave band that lies within the range: the rules known before any spectrum is
/// computed.
pub fn check_resolution(
    frequencies: &[f64],
    resonances: impl IntoIterator<Item = (f64, f64)>,
    bands: bool,
) -> Result<(), CoarseGrid> {
    let (Some(&start), Some(&stop)) = (frequencies.first(), frequencies.last()) else {
        return Ok(());
    };
    // The most demanding failure: the largest ratio between neighbours that would pass, and why.
    let mut worst: Option<(f64, String)> = None;
    let mut demand = |ratio: f64, reason: String| {
        if worst.as_ref().is_none_or(|(r, _)| ratio < *r) {
            worst = Some((ratio, reason));
        }
    };
    for (f_n, zeta) in resonances {
        if !(start..=stop).contains(&f_n) || zeta <= 0.0 {
            continue;
        }
        let i = frequencies
            .partition_point(|&f| f <= f_n)
            .clamp(1, frequencies.len() - 1);
        let gap = frequencies[i] - frequencies[i - 1];
        let width = 2.0 * zeta * f_n;
        if gap > width / POINTS_PER_HALF_POWER_WIDTH {
            demand(
                1.0 + width / POINTS_PER_HALF_POWER_WIDTH / f_n,
                format!(
                    "the resonance at {f_n:.4} Hz (damping ratio {zeta:.4}, half-power width {width:.4} Hz) lies between frequencies {gap:.4} Hz apart, and needs {POINTS_PER_HALF_POWER_WIDTH} per half-power width"
                ),
            );
        }
    }
    if bands {
        for band in third_octave_bands() {
            if band.lower < start || band.upper > stop {
                continue;
            }
            let inside = frequencies
                .iter()
                .filter(|&&f| f >= band.lower && f <= band.upper)
                .count();
            if inside < POINTS_PER_BAND {
                demand(
                    (band.upper / band.lower).powf(1.0 / POINTS_PER_BAND as f64),
                    format!(
                        "the {} Hz one-third-octave band holds {inside} of the frequencies and needs {POINTS_PER_BAND}",
                        band.label
                    ),
                );
            }
        }
    }
    match worst {
        None => Ok(()),
        Some((ratio, reason)) => Err(CoarseGrid {
            reason,
            start,
            stop,
            needed: ((stop / start).ln() / ratio.ln()).ceil() as usize + 1,
        }),
    }
}

/// One IEC 61260 base-10 one-third-octave band: centre f_c = 10^(n/10) Hz, edges f_c·10^(±1/20) Hz.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Band {
    /// Band number n (0 for 1 Hz, 19 for 80 Hz).
    pub number: usize,
    /// Exact centre 10^(n/10) in Hz.
    pub centre: f64,
    /// Lower edge f_c·10^(−1/20) in Hz.
    pub lower: f64,
    /// Upper edge f_c·10^(1/20) in Hz.
    pub upper: f64,
    /// Nominal centre in Hz, as tabulated in standards (1, 1.25, 1.6, …).
    pub nominal: f64,
    /// The nominal centre as printed ("3.15", "31.5").
    pub label: &'static str,
}

impl Band {
    /// Band n of 0…19 (1–80 Hz); `None` beyond.
    pub fn new(number: usize) -> Option<Band> {
        (number < BAND_COUNT).then(|| Band::make(number))
    }

    /// Band n, for n already known to be below [`BAND_COUNT`].
    fn make(number: usize) -> Band {
        let centre = 10f64.powf(number as f64 / 10.0);
        let half = 10f64.powf(1.0 / 20.0);
        Band {
            number,
            centre,
            lower: centre / half,
            upper: centre * half,
            nominal: NOMINAL_CENTRES[number],
            label: NOMINAL_LABELS[number],
        }
    }

    /// The bandwidth upper − lower in Hz (about 0.2308·f_c).
    pub fn width(&self) -> f64 {
        self.upper - self.lower
    }
}

/// All 20 bands, 1 Hz to 80 Hz.
pub fn third_octave_bands() -> [Band; BAND_COUNT] {
    std::array::from_fn(Band::make)
}

/// `count` frequencies from `start` to `stop` Hz with a constant ratio between neighbours,
/// f_i = start·(stop/start)^(i/(count−1)); the end points are exact.
pub fn log_spaced(start: f64, stop: f64, count: usize) -> Result<Vec<f64>, BandError> {
    if !(start.is_finite() && stop.is_finite() && start > 0.0 && stop > start) {
        return Err(BandError::BadRange { start, stop });
    }
    if count < 2 {
        return Err(BandError::BadCount(count));
    }
    let last = count - 1;
    let log_ratio = (stop / start).ln();
    Ok((0..count)
        .map(|i| match i {
            0 => start,
            i if i == last => stop,
            i => start * (log_ratio * i as f64 / last as f64).exp(),
        })
        .collect())
}

/// A local maximum of a sampled PSD.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Peak {
    /// Index of the sample (the first of a flat top).
    pub index: usize,
    /// Its frequency in Hz.
    pub frequency: f64,
    /// Its PSD value.
    pub value: f64,
}

/// The rms of one band, `None` when the band is not entirely inside the sampled range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BandRms {
    pub band: Band,
    /// √(∫ G df over the band), in the square root of the PSD's unit times Hz (m/s² for an
    /// acceleration PSD).
    pub rms: Option<f64>,
}

/// A validated, borrowed one-sided PSD G(f) sampled at strictly increasing frequencies in Hz.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampledPsd<'a> {
    frequencies: &'a [f64],
    values: &'a [f64],
}

impl<'a> SampledPsd<'a> {
    /// Checks that there are at least two samples, the frequencies are finite and strictly
    /// increasing, and the values finite and non-negative (a PSD cannot be negative).
    pub fn new(frequencies: &'a [f64], values: &'a [f64]) -> Result<Self, BandError> {
        let psd = SampledPsd::signed(frequencies, values)?;
        if let Some((index, &value)) = values.iter().enumerate().find(|&(_, v)| *v < 0.0) {
            return Err(BandError::BadValue { index, value });
        }
        Ok(psd)
    }

    /// As [`SampledPsd::new`], but the values may be negative: the derivative of a PSD with
    /// respect to a parameter, whose integrals (every one linear in the values) are the
    /// derivatives of the PSD's.
    pub fn signed(frequencies: &'a [f64], values: &'a [f64]) -> Result<Self, BandError> {
        if frequencies.len() != values.len() {
            return Err(BandError::LengthMismatch {
                frequencies: frequencies.len(),
                values: values.len(),
            });
        }
        if frequencies.len() < 2 {
            return Err(BandError::TooFewPoints(frequencies.len()));
        }
        for (index, &value) in frequencies.iter().enumerate() {
            if !value.is_finite() {
                return Err(BandError::FrequencyNotFinite { index, value });
            }
            if index > 0 && value <= frequencies[index - 1] {
                return Err(BandError::NotIncreasing {
                    index,
                    previous: frequencies[index - 1],
                    value,
                });
            }
        }
        if let Some((index, &value)) = values.iter().enumerate().find(|&(_, v)| !v.is_finite()) {
            return Err(BandError::BadValue { index, value });
        }
        Ok(SampledPsd {
            frequencies,
            values,
        })
    }

    /// The sample frequencies in Hz.
    pub fn frequencies(&self) -> &'a [f64] {
        self.frequencies
    }

    /// The PSD values.
    pub fn values(&self) -> &'a [f64] {
        self.values
    }

    /// The sampled range (first, last) in Hz.
    pub fn range(&self) -> (f64, f64) {
        (
            self.frequencies[0],
            self.frequencies[self.frequencies.len() - 1],
        )
    }

    /// ∫ G df from `lower` to `upper` Hz by the trapezoid rule, interpolating G linearly at the
    /// limits; `None` unless lower ≤ upper and both lie in the sampled range.
    pub fn integral(&self, lower: f64, upper: f64) -> Option<f64> {
        let (first, last) = self.range();
        if lower.is_nan() || upper.is_nan() || lower > upper {
            return None;
        }
        // Limits a hair outside the range (round-off of the same edge formula) are pulled in.
        let lower = if lower < first && lower >= first * (1.0 - EDGE_TOLERANCE) {
            first
        } else {
            lower
        };
        let upper = if upper > last && upper <= last * (1.0 + EDGE_TOLERANCE) {
            last
        } else {
            upper
        };
        if lower < first || upper > last {
            return None;
        }
        let f = self.frequencies;
        let g = self.values;
        // Samples strictly inside (lower, upper) are i in [start, end).
        let start = f.partition_point(|&x| x <= lower);
        let end = f.partition_point(|&x| x < upper);
        let mut prev = (lower, self.interpolate(lower));
        let mut sum = 0.0;
        for i in start..end {
            sum += 0.5 * (prev.1 + g[i]) * (f[i] - prev.0);
            prev = (f[i], g[i]);
        }
        sum += 0.5 * (prev.1 + self.interpolate(upper)) * (upper - prev.0);
        Some(sum)
    }

    /// ∫ G df over the whole sampled range by the trapezoid rule.
    pub fn total(&self) -> f64 {
        self.weighted_integral(|_| 1.0)
    }

    /// ∫ w(f)·G(f) df over the whole sampled range, by the trapezoid rule on the products at the
    /// samples.
    pub fn weighted_integral(&self, weight: impl Fn(f64) -> f64) -> f64 {
        let mut sum = 0.0;
        let mut prev: Option<(f64, f64)> = None;
        for (&f, &g) in self.frequencies.iter().zip(self.values) {
            let y = weight(f) * g;
            if let Some((f0, y0)) = prev {
                sum += 0.5 * (y0 + y) * (f - f0);
            }
            prev = Some((f, y));
        }
        sum
    }

    /// ∫ w·G df over the whole sampled range with the weights `gains` at the samples, by the
    /// trapezoid rule on the products: [`SampledPsd::weighted_integral`] with the weights known.
    pub fn gained_integral(&self, gains: &[f64]) -> f64 {
        debug_assert_eq!(gains.len(), self.frequencies.len(), "one gain per sample");
        let mut sum = 0.0;
        let mut prev: Option<(f64, f64)> = None;
        for ((&f, &g), &w) in self.frequencies.iter().zip(self.values).zip(gains) {
            let y = w * g;
            if let Some((f0, y0)) = prev {
                sum += 0.5 * (y0 + y) * (f - f0);
            }
            prev = Some((f, y));
        }
        sum
    }

    /// The overall rms √(∫ G df) over the sampled range.
    pub fn overall_rms(&self) -> f64 {
        self.total().sqrt()
    }

    /// The rms √(∫ G df) over a band, `None` when the band is not covered by the sampled range.
    pub fn band_rms(&self, band: &Band) -> Option<f64> {
        self.integral(band.lower, band.upper).map(f64::sqrt)
    }

    /// The rms of each of the 20 one-third-octave bands from 1 to 80 Hz.
    pub fn third_octave_rms(&self) -> Vec<BandRms> {
        third_octave_bands()
            .into_iter()
            .map(|band| BandRms {
                band,
                rms: self.band_rms(&band),
            })
            .collect()
    }

    /// The local maxima (interior samples higher than both neighbours; a flat top counts once, at
    /// its first sample), highest first. The end samples are never peaks, since the PSD may still
    /// rise beyond the sampled range.
    pub fn peaks(&self) -> Vec<Peak> {
        let g = self.values;
        let mut peaks = Vec::new();
        let mut i = 1;
        while i + 1 < g.len() {
            if g[i] > g[i - 1] {
                let mut j = i;
                while j + 1 < g.len() && g[j + 1] == g[i] {
                    j += 1;
                }
                if j + 1 < g.len() && g[j + 1] < g[i] {
                    peaks.push(Peak {
                        index: i,
                        frequency: self.frequencies[i],
                        value: g[i],
                    });
                }
                i = j + 1;
            } else {
                i += 1;
            }
        }
        peaks.sort_by(|a, b| match b.value.total_cmp(&a.value) {
            Ordering::Equal => a.index.cmp(&b.index),
            other => other,
        });
        peaks
    }

    /// G at `x` Hz by linear interpolation; `x` must lie in the sampled range.
    fn interpolate(&self, x: f64) -> f64 {
        let f = self.frequencies;
        let g = self.values;
        let i = f.partition_point(|&v| v < x);
        if i == 0 {
            return g[0];
        }
        if i == f.len() {
            return g[f.len() - 1];
        }
        let t = (x - f[i - 1]) / (f[i] - f[i - 1]);
        g[i - 1] + t * (g[i] - g[i - 1])
    }
}

#[cfg(test)]
mod resolution_tests {
    use super::*;

    #[test]
    fn a_resonance_needs_two_frequencies_per_half_power_width() {
        // ζ = 0.01 at 1 Hz: width 0.02 Hz, so neighbours at most 1 % apart.
        let coarse = log_spaced(0.1, 10.0, 200).unwrap(); // ratio 1.0234
        let error = check_resolution(&coarse, [(1.0, 0.01)], false).unwrap_err();
        assert!(
            error.reason.contains("the resonance at 1.0000 Hz"),
            "{error}"
        );
        let needed = error.needed;
        // ln(100)/ln(1.01) = 462.8: 464 frequencies.
        assert_eq!(needed, 464);
        let fine = log_spaced(0.1, 10.0, needed).unwrap();
        assert_eq!(check_resolution(&fine, [(1.0, 0.01)], false), Ok(()));
        // Outside the range, or heavily damped, it asks for nothing.
        assert_eq!(
            check_resolution(&coarse, [(20.0, 0.01), (1.0, 0.5)], false),
            Ok(())
        );
    }

    #[test]
    fn a_spectrum_that_midpoints_change_is_too_coarse() {
        // A ripple of period 0.1 Hz sampled 0.1 Hz apart is seen as flat; the midpoints, at its
        // troughs, show it. Sampled 20 times finer, the midpoints change nothing.
        let ripple = |f: &[f64]| -> Vec<f64> {
            f.iter()
                .map(|&x| 1.0 + 0.9 * (2.0 * std::f64::consts::PI * x / 0.1).cos())
                .collect()
        };
        let coarse = log_spaced(1.0, 1.0 + 0.1 * 99.0, 100).unwrap();
        let mids = midpoints(&coarse);
        let (psd, at_mids) = (ripple(&coarse), ripple(&mids));
        let error = check_refinement(&coarse, [("the test", &psd[..], &at_mids[..])]).unwrap_err();
        assert!(
            error.reason.contains("the rms of the test changes"),
            "{error}"
        );
        assert!(error.needed >= 199, "{error}");
        let fine = log_spaced(1.0, 10.9, 4000).unwrap();
        let mids = midpoints(&fine);
        let (psd, at_mids) = (ripple(&fine), ripple(&mids));
        assert_eq!(
            check_refinement(&fine, [("the test", &psd[..], &at_mids[..])]),
            Ok(())
        );
    }

    #[test]
    fn a_reported_band_needs_three_frequencies() {
        let coarse = log_spaced(0.5, 100.0, 40).unwrap();
        let error = check_resolution(&coarse, [], true).unwrap_err();
        assert!(error.reason.contains("one-third-octave band"), "{error}");
        let fine = log_spaced(0.5, 100.0, error.needed).unwrap();
        assert_eq!(check_resolution(&fine, [], true), Ok(()));
        assert_eq!(check_resolution(&coarse, [], false), Ok(()));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::assert_rel;

    #[test]
    fn band_centres_edges_and_labels() {
        let bands = third_octave_bands();
        assert_eq!(bands.len(), 20);
        let expected_labels = [
            "1", "1.25", "1.6", "2", "2.5", "3.15", "4", "5", "6.3", "8", "10", "12.5", "16", "20",
            "25", "31.5", "40", "50", "63", "80",
        ];
        for (n, band) in bands.iter().enumerate() {
            assert_eq!(band.number, n);
            assert_eq!(band.label, expected_labels[n]);
            assert_rel(band.centre, 10f64.powf(n as f64 / 10.0), 1e-14);
            assert_rel(band.lower, band.centre * 10f64.powf(-0.05), 1e-14);
            assert_rel(band.upper, band.centre * 10f64.powf(0.05), 1e-14);
            // Nominal labels are within 2 % of the exact centres (IEC 61260 rounding).
            assert_rel(band.nominal, band.centre, 0.02);
            assert_eq!(band.label.parse::<f64>().unwrap(), band.nominal);
            // Neighbouring bands share an edge.
            if n > 0 {
                assert_rel(band.lower, bands[n - 1].upper, 1e-14);
            }
            // The paper's 0.89·f_c to 1.12·f_c agrees to 0.2 %.
            assert_rel(band.lower, 0.89 * band.centre, 2e-3);
            assert_rel(band.upper, 1.12 * band.centre, 2e-3);
        }
        assert_rel(bands[0].lower, 0.891251, 1e-6);
        assert_rel(bands[0].upper, 1.122018, 1e-6);
        assert_rel(bands[19].centre, 79.43282, 1e-6);
        assert_rel(bands[6].width(), 0.23077 * bands[6].centre, 1e-4);
        assert_eq!(Band::new(20), None);
    }

    #[test]
    fn constant_psd_band_rms_is_sqrt_of_g_times_bandwidth() {
        let f = log_spaced(0.5, 100.0, 237).unwrap();
        let g = vec![3.0e-4; f.len()];
        let psd = SampledPsd::new(&f, &g).unwrap();
        for row in psd.third_octave_rms() {
            let expected = (3.0e-4 * row.band.width()).sqrt();
            assert_rel(row.rms.unwrap(), expected, 1e-12);
        }
        assert_rel(psd.overall_rms(), (3.0e-4 * 99.5f64).sqrt(), 1e-12);
    }

    #[test]
    fn linear_psd_is_integrated_exactly_between_samples() {
        // The trapezoid rule with linear interpolation is exact for G = a + b·f, on any grid.
        let f = [0.7, 0.95, 1.3, 2.9, 3.0, 7.5, 12.0];
        let g: Vec<f64> = f.iter().map(|x| 2.0 + 0.5 * x).collect();
        let psd = SampledPsd::new(&f, &g).unwrap();
        let exact = |a: f64, b: f64| 2.0 * (b - a) + 0.25 * (b * b - a * a);
        for (a, b) in [
            (0.8, 1.0),
            (1.0, 1.2),
            (0.7, 12.0),
            (2.9, 3.0),
            (3.1, 3.1),
            (1.0, 11.0),
        ] {
            assert_rel(psd.integral(a, b).unwrap(), exact(a, b), 1e-13);
        }
        assert_eq!(psd.integral(3.1, 3.1), Some(0.0));
    }

    #[test]
    fn bands_outside_the_range_are_not_covered() {
        // 1 to 80 Hz misses the lower half of band 0 and the upper half of band 19.
        let f = log_spaced(1.0, 80.0, 200).unwrap();
        let g = vec![1.0; f.len()];
        let psd = SampledPsd::new(&f, &g).unwrap();
        let rows = psd.third_octave_rms();
        assert_eq!(rows[0].rms, None);
        assert_eq!(rows[19].rms, None);
        assert!(rows[1..19].iter().all(|r| r.rms.is_some()));
        assert_eq!(psd.integral(0.5, 2.0), None);
        assert_eq!(psd.integral(2.0, 1.5), None);
        assert_eq!(psd.integral(f64::NAN, 2.0), None);
    }

    #[test]
    fn grid_from_the_edge_formula_covers_the_end_bands() {
        let bands = third_octave_bands();
        let f = log_spaced(bands[0].lower, bands[19].upper, 400).unwrap();
        let g = vec![1.0; f.len()];
        let psd = SampledPsd::new(&f, &g).unwrap();
        assert!(psd.third_octave_rms().iter().all(|r| r.rms.is_some()));
        // The bands tile the range, so their mean squares add up to the total.
        let sum: f64 = psd
            .third_octave_rms()
            .iter()
            .map(|r| r.rms.unwrap().powi(2))
            .sum();
        assert_rel(sum, psd.total(), 1e-12);
    }

    #[test]
    fn log_spaced_grid() {
        let f = log_spaced(1.0, 100.0, 5).unwrap();
        assert_eq!(f.len(), 5);
        assert_eq!(f[0], 1.0);
        assert_eq!(f[4], 100.0);
        for (x, e) in f
            .iter()
            .zip([1.0, 10f64.sqrt(), 10.0, 1000f64.sqrt(), 100.0])
        {
            assert_rel(*x, e, 1e-14);
        }
        assert_eq!(
            log_spaced(0.0, 1.0, 5),
            Err(BandError::BadRange {
                start: 0.0,
                stop: 1.0
            })
        );
        assert!(matches!(
            log_spaced(2.0, 1.0, 5),
            Err(BandError::BadRange { .. })
        ));
        assert!(matches!(
            log_spaced(1.0, f64::INFINITY, 5),
            Err(BandError::BadRange { .. })
        ));
        assert_eq!(log_spaced(1.0, 2.0, 1), Err(BandError::BadCount(1)));
    }

    #[test]
    fn peaks_are_local_maxima_highest_first() {
        let f: Vec<f64> = (0..10).map(|i| 1.0 + i as f64).collect();
        let g = [5.0, 1.0, 3.0, 2.0, 4.0, 4.0, 1.0, 2.0, 2.0, 9.0];
        let psd = SampledPsd::new(&f, &g).unwrap();
        let peaks = psd.peaks();
        // The ends (5 and 9) are not peaks, nor is the shelf at 7–8 Hz that keeps rising.
        let found: Vec<(usize, f64)> = peaks.iter().map(|p| (p.index, p.value)).collect();
        assert_eq!(found, vec![(4, 4.0), (2, 3.0)]);
        assert_eq!(peaks[0].frequency, 5.0);
    }

    #[test]
    fn peak_of_a_resonance() {
        // |1/(1 − r² + 0.1i·r)|² peaks at r = √(1 − 2ζ²) with ζ = 0.05.
        let f = log_spaced(0.1, 10.0, 20_001).unwrap();
        let g: Vec<f64> = f
            .iter()
            .map(|&r| 1.0 / ((1.0 - r * r).powi(2) + (0.1 * r).powi(2)))
            .collect();
        let psd = SampledPsd::new(&f, &g).unwrap();
        let peaks = psd.peaks();
        assert_eq!(peaks.len(), 1);
        assert_rel(
            peaks[0].frequency,
            (1.0f64 - 2.0 * 0.05 * 0.05).sqrt(),
            1e-3,
        );
    }

    #[test]
    fn invalid_samples_are_errors() {
        assert_eq!(
            SampledPsd::new(&[1.0, 2.0], &[1.0]),
            Err(BandError::LengthMismatch {
                frequencies: 2,
                values: 1
            })
        );
        assert_eq!(
            SampledPsd::new(&[1.0], &[1.0]),
            Err(BandError::TooFewPoints(1))
        );
        assert_eq!(
            SampledPsd::new(&[1.0, 1.0], &[1.0, 1.0]),
            Err(BandError::NotIncreasing {
                index: 1,
                previous: 1.0,
                value: 1.0
            })
        );
        assert!(matches!(
            SampledPsd::new(&[1.0, f64::NAN], &[1.0, 1.0]),
            Err(BandError::FrequencyNotFinite { index: 1, .. })
        ));
        assert_eq!(
            SampledPsd::new(&[1.0, 2.0], &[1.0, -1e-9]),
            Err(BandError::BadValue {
                index: 1,
                value: -1e-9
            })
        );
        assert!(matches!(
            SampledPsd::new(&[1.0, 2.0], &[f64::INFINITY, 1.0]),
            Err(BandError::BadValue { index: 0, .. })
        ));
    }
}
