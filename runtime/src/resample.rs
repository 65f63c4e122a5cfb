//! A signal sampled at irregular times (a phone's accelerometer, whose steps jitter) put on a
//! uniform grid: cubic Hermite interpolation with each sample's slope that of the parabola
//! through it and its neighbours (exact for parabolas on any spacing), and, where the new rate is
//! below the signal's own, a low-pass first, so that nothing above the new Nyquist frequency
//! folds back into the band. Reading the samples from a file is the caller's; this is the
//! numerics.

use std::f64::consts::PI;

/// A new rate below this fraction of the signal's mean rate is a downsampling, low-passed
/// first.
pub const DOWNSAMPLING: f64 = 0.99;

/// The cutoff of the low-pass before a downsampling, as a fraction of the new rate (below its
/// Nyquist frequency, 0.5).
pub const CUTOFF: f64 = 0.45;

/// `values` at `times` (increasing, at least two) resampled at `rate` Hz from the first time
/// to the last: interpolated directly, or, where `rate` is below [`DOWNSAMPLING`] × `mean_rate`
/// (the signal's own mean rate, Hz), first interpolated at `mean_rate`, low-passed there at
/// [`CUTOFF`] × `rate` and then interpolated at `rate`. Returns the samples and whether they
/// were low-passed.
pub fn resample(times: &[f64], values: &[f64], rate: f64, mean_rate: f64) -> (Vec<f64>, bool) {
    if rate < DOWNSAMPLING * mean_rate {
        // At the mean rate first, where the low-pass is a convolution.
        let (grid, on_grid) = interpolate(times, values, mean_rate);
        let smooth = low_pass(&on_grid, mean_rate, CUTOFF * rate);
        (interpolate(&grid, &smooth, rate).1, true)
    } else {
        (interpolate(times, values, rate).1, false)
    }
}

/// `values` at `times`, interpolated at t₀ + k/rate up to the last time, by cubic Hermite
/// interpolation with each sample's slope that of the parabola through it and its neighbours
/// (at the ends, through the first or last three; a straight line for two samples).
/// Returns (the new times, the new values).
pub fn interpolate(times: &[f64], values: &[f64], rate: f64) -> (Vec<f64>, Vec<f64>) {
    let n = times.len();
    // The slope at sample i of the parabola through samples j − 1, j, j + 1 (j = i inside,
    // the nearest inner sample at the ends).
    let slope = |i: usize| -> f64 {
        if n == 2 {
            return (values[1] - values[0]) / (times[1] - times[0]);
        }
        let j = i.clamp(1, n - 2);
        let (h0, h1) = (times[j] - times[j - 1], times[j + 1] - times[j]);
        let (d0, d1) = (
            (values[j] - values[j - 1]) / h0,
            (values[j + 1] - values[j]) / h1,
        );
        // The parabola's slope is linear in t: d0 at the middle of the first step, d1 at the
        // middle of the second.
        let (m0, m1) = (times[j] - h0 / 2.0, times[j] + h1 / 2.0);
        d0 + (d1 - d0) * (times[i] - m0) / (m1 - m0)
    };
    let count = ((times[n - 1] - times[0]) * rate).floor() as usize + 1;
    let mut grid = Vec::with_capacity(count);
    let mut out = Vec::with_capacity(count);
    let mut i = 0;
    for k in 0..count {
        let t = times[0] + k as f64 / rate;
        while i + 2 < n && times[i + 1] <= t {
            i += 1;
        }
        let h = times[i + 1] - times[i];
        let s = ((t - times[i]) / h).clamp(0.0, 1.0);
        let (s2, s3) = (s * s, s * s * s);
        let value = (2.0 * s3 - 3.0 * s2 + 1.0) * values[i]
            + (s3 - 2.0 * s2 + s) * h * slope(i)
            + (-2.0 * s3 + 3.0 * s2) * values[i + 1]
            + (s3 - s2) * h * slope(i + 1);
        grid.push(t);
        out.push(value);
    }
    (grid, out)
}

/// `samples` at `rate` Hz low-passed at `cutoff` Hz by a Hann-windowed sinc of ±4 periods of
/// the cutoff (unit gain at 0 Hz); the ends see the signal extended by its end values.
pub fn low_pass(samples: &[f64], rate: f64, cutoff: f64) -> Vec<f64> {
    let half = (4.0 * rate / cutoff).ceil() as usize;
    let fc = cutoff / rate;
    let mut kernel: Vec<f64> = (0..=2 * half)
        .map(|m| {
            let k = m as f64 - half as f64;
            let sinc = if k == 0.0 {
                2.0 * fc
            } else {
                (2.0 * PI * fc * k).sin() / (PI * k)
            };
            let window = 0.5 + 0.5 * (PI * k / (half as f64 + 1.0)).cos();
            sinc * window
        })
        .collect();
    let sum: f64 = kernel.iter().sum();
    kernel.iter_mut().for_each(|k| *k /= sum);
    let n = samples.len() as isize;
    (0..n)
        .map(|i| {
            kernel
                .iter()
                .enumerate()
                .map(|(m, k)| {
                    let j = (i + m as isize - half as isize).clamp(0, n - 1);
                    k * samples[j as usize]
                })
                .sum()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_parabola_at_irregular_times_is_interpolated_exactly() {
        let times = [0.0, 0.004, 0.011, 0.015, 0.019, 0.026, 0.03];
        let parabola = |t: f64| 3.0 + 2.0 * t - 50.0 * t * t;
        let values: Vec<f64> = times.iter().map(|&t| parabola(t)).collect();
        let (grid, out) = interpolate(&times, &values, 1000.0);
        assert_eq!(grid.len(), 31);
        for (t, v) in grid.iter().zip(&out) {
            assert!((v - parabola(*t)).abs() < 1e-12, "{t}: {v}");
        }
    }

    #[test]
    fn the_low_pass_keeps_the_band_and_removes_what_would_fold_back() {
        let rate = 1000.0;
        let sine = |f: f64| -> Vec<f64> {
            (0..4000)
                .map(|n| (2.0 * PI * f * n as f64 / rate).sin())
                .collect()
        };
        let mean_square = |x: &[f64]| {
            let inner = &x[500..x.len() - 500];
            inner.iter().map(|v| v * v).sum::<f64>() / inner.len() as f64
        };
        // Unit gain at 0 Hz, a 5 Hz sine kept, a 40 Hz one gone for a 22.5 Hz cutoff.
        assert!(
            low_pass(&[1.0; 100], rate, 22.5)
                .iter()
                .all(|v| (v - 1.0).abs() < 1e-12)
        );
        assert!((mean_square(&low_pass(&sine(5.0), rate, 22.5)) - 0.5).abs() < 1e-3);
        assert!(mean_square(&low_pass(&sine(40.0), rate, 22.5)) < 1e-4);
        // Down to 50 Hz: low-passed, and the 40 Hz part does not fold back to 10 Hz.
        let times: Vec<f64> = (0..4000).map(|n| n as f64 / rate).collect();
        let (down, filtered) = resample(&times, &sine(40.0), 50.0, rate);
        assert!(filtered && down.len() == 200);
        let inner = &down[20..180];
        let mean_square = inner.iter().map(|v| v * v).sum::<f64>() / inner.len() as f64;
        assert!(mean_square < 1e-2, "{mean_square}");
        let (same, filtered) = resample(&times, &sine(5.0), rate, rate);
        assert!(!filtered && same.len() == 4000);
    }
}
