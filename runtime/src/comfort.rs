//! Ride-comfort criteria applied to acceleration PSDs: the ISO 2631 (1985) 8-hour reduced comfort
//! boundary band by band, the ISO 2631-1:1997 Wk and Wd frequency weightings and weighted rms with
//! the Annex C comfort words, the Sperling ride index Wz in its spectral form, and an estimate of
//! the EN 12299 mean comfort index N_MV.
//!
//! Accelerations are in m/s², acceleration PSDs one-sided in (m/s²)²/Hz and frequencies in Hz.
//! [`Direction::Vertical`] selects the vertical (z) curves and weightings, [`Direction::Lateral`]
//! the lateral (y) ones.

use std::f64::consts::PI;
use std::fmt;

use num_complex::Complex64;

use crate::Direction;
use crate::bands::{Band, SampledPsd, third_octave_bands};

/// The ISO 2631 (1985) fatigue-decreased-proficiency boundary for 8 hours, in m/s² rms per
/// one-third-octave band at `frequency` Hz; `None` outside the standard's 1–80 Hz.
///
/// Vertical: 0.63/√f for 1–4 Hz, 0.315 for 4–8 Hz, 0.315·f/8 above 8 Hz; lateral: 0.224 for
/// 1–2 Hz, 0.112·f above 2 Hz. **Unconfirmed**: taken from the curve definitions, not read from
/// the printed standard.
pub fn fatigue_boundary_8h(direction: Direction, frequency: f64) -> Option<f64> {
    if !(1.0..=80.0).contains(&frequency) {
        return None;
    }
    let f = frequency;
    Some(match direction {
        Direction::Vertical if f <= 4.0 => 0.63 / f.sqrt(),
        Direction::Vertical if f <= 8.0 => 0.315,
        Direction::Vertical => 0.315 * f / 8.0,
        Direction::Lateral if f <= 2.0 => 0.224,
        Direction::Lateral => 0.112 * f,
    })
}

/// The ISO 2631 (1985) 8-hour reduced comfort boundary RCB = FDP/3.15 in m/s² rms per band at
/// `frequency` Hz; `None` outside 1–80 Hz. **Unconfirmed**, as [`fatigue_boundary_8h`].
pub fn reduced_comfort_boundary_8h(direction: Direction, frequency: f64) -> Option<f64> {
    fatigue_boundary_8h(direction, frequency).map(|fdp| fdp / 3.15)
}

/// The 8-hour reduced comfort boundary of a one-third-octave band in m/s² rms, evaluated at the
/// band's nominal centre because the standard tabulates its curves there. **Unconfirmed**, as
/// [`fatigue_boundary_8h`].
pub fn band_reduced_comfort_boundary_8h(direction: Direction, band: &Band) -> f64 {
    // Every nominal centre from 1 to 80 Hz lies inside the curves' domain.
    reduced_comfort_boundary_8h(direction, band.nominal).unwrap_or(f64::NAN)
}

/// Whether a band rms (m/s²) exceeds the 8-hour reduced comfort boundary of that band.
pub fn exceeds_reduced_comfort_8h(direction: Direction, band: &Band, rms: f64) -> bool {
    rms > band_reduced_comfort_boundary_8h(direction, band)
}

/// One one-third-octave band of an acceleration PSD against the 8-hour boundary.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BandValue {
    pub band: Band,
    /// Band rms acceleration, m/s²; `None` when the band is not inside the sampled range.
    pub rms: Option<f64>,
    /// ISO 2631 (1985) 8-hour reduced comfort boundary at the band, m/s² (unconfirmed values).
    pub limit_8h: f64,
    pub exceeds: bool,
}

/// The rms of each of the 20 one-third-octave bands from 1 to 80 Hz of the acceleration PSD
/// `psd` in `direction`, each beside its 8-hour reduced comfort boundary.
pub fn band_values(direction: Direction, psd: &SampledPsd<'_>) -> Vec<BandValue> {
    third_octave_bands()
        .iter()
        .map(|band| {
            let rms = psd.band_rms(band);
            BandValue {
                band: *band,
                rms,
                limit_8h: band_reduced_comfort_boundary_8h(direction, band),
                exceeds: rms.is_some_and(|a| exceeds_reduced_comfort_8h(direction, band, a)),
            }
        })
        .collect()
}

/// The corner frequencies (Hz), quality factors and gain of an ISO 2631-1 / ISO 8041 weighting
/// filter; `None` for f5 and f6 means the shelf stage is absent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WeightingFilter {
    pub f1: f64,
    pub f2: f64,
    pub f3: f64,
    pub f4: f64,
    pub q4: f64,
    pub f5: Option<f64>,
    pub q5: f64,
    pub f6: Option<f64>,
    pub q6: f64,
    pub k: f64,
}

impl WeightingFilter {
    /// W(s) = H_h·H_l·H_t·H_s at s = i·2πf, with the high-pass H_h = s²/(s² + ω1·s/Q1 + ω1²), the
    /// low-pass H_l = ω2²/(s² + ω2·s/Q2 + ω2²) (Q1 = Q2 = 1/√2), the transition
    /// H_t = K·(1 + s/ω3)/(1 + s/(Q4·ω4) + (s/ω4)²) and the shelf
    /// H_s = (1 + s/(Q5·ω5) + (s/ω5)²)/(1 + s/(Q6·ω6) + (s/ω6)²)·(ω5/ω6)².
    pub fn response(&self, frequency: f64) -> Complex64 {
        let w = |f: f64| 2.0 * PI * f;
        let s = Complex64::new(0.0, w(frequency));
        let q12 = std::f64::consts::FRAC_1_SQRT_2;
        let (w1, w2, w3, w4) = (w(self.f1), w(self.f2), w(self.f3), w(self.f4));
        // H_h is written over a common denominator so that f = 0 gives 0 instead of 0/0; f1 = 0
        // means no high-pass (Wp).
        let hh = if self.f1 == 0.0 {
            Complex64::new(1.0, 0.0)
        } else {
            s * s / (s * s + s * (w1 / q12) + w1 * w1)
        };
        let hl = w2 * w2 / (s * s + s * (w2 / q12) + w2 * w2);
        let ht = self.k * (1.0 + s / w3) / (1.0 + s / (self.q4 * w4) + (s / w4) * (s / w4));
        let hs = match (self.f5, self.f6) {
            (Some(f5), Some(f6)) => {
                let (w5, w6) = (w(f5), w(f6));
                (1.0 + s / (self.q5 * w5) + (s / w5) * (s / w5))
                    / (1.0 + s / (self.q6 * w6) + (s / w6) * (s / w6))
                    * (w5 / w6).powi(2)
            }
            // A stage with an infinite corner frequency is 1.
            _ => Complex64::new(1.0, 0.0),
        };
        hh * hl * ht * hs
    }
}

/// The frequency weightings of ISO 2631-1:1997 and EN 12299 used here.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Weighting {
    /// ISO 2631-1: vertical (z) acceleration, seated or standing.
    Wk,
    /// ISO 2631-1 and EN 12299 (the same curve): horizontal (x, y) acceleration.
    Wd,
    /// EN 12299: vertical acceleration, for cc(t) and N_MV.
    Wb,
    /// EN 12299: longitudinal acceleration at the seat back.
    Wc,
    /// EN 12299: lateral acceleration for P_CT and P_DE (no high-pass).
    Wp,
}

impl Weighting {
    /// Wk for [`Direction::Vertical`], Wd for [`Direction::Lateral`].
    pub fn for_direction(direction: Direction) -> Weighting {
        match direction {
            Direction::Vertical => Weighting::Wk,
            Direction::Lateral => Weighting::Wd,
        }
    }

    /// The filter constants: Wk f1 0.4, f2 100, f3 = f4 12.5, Q4 0.63, f5 2.37, Q5 0.91, f6 3.35,
    /// Q6 0.91, K 1; Wd f1 0.4, f2 100, f3 = f4 2.0, Q4 0.63, no shelf, K 1 (frequencies in Hz).
    /// EN 12299 (ride-analysis §7; the Wb values are those of public EN 12299 implementations,
    /// not BS 6841's): Wb f1 0.4, f2 100, f3 = f4 16, Q4 0.63, f5 2.5, Q5 0.8, f6 4.0, Q6 0.8 and
    /// gain 0.4 on the shelf without its (ω5/ω6)² factor, i.e. K = 0.4·(4/2.5)² here; Wc f3 = f4
    /// 8; Wp as Wd without the high-pass.
    pub fn filter(self) -> WeightingFilter {
        let transition = |f1: f64, f34: f64| WeightingFilter {
            f1,
            f2: 100.0,
            f3: f34,
            f4: f34,
            q4: 0.63,
            f5: None,
            q5: 1.0,
            f6: None,
            q6: 1.0,
            k: 1.0,
        };
        match self {
            Weighting::Wb => WeightingFilter {
                f5: Some(2.5),
                q5: 0.8,
                f6: Some(4.0),
                q6: 0.8,
                k: 0.4 * (4.0_f64 / 2.5).powi(2),
                ..transition(0.4, 16.0)
            },
            Weighting::Wc => transition(0.4, 8.0),
            Weighting::Wp => transition(0.0, 2.0),
            Weighting::Wk => WeightingFilter {
                f1: 0.4,
                f2: 100.0,
                f3: 12.5,
                f4: 12.5,
                q4: 0.63,
                f5: Some(2.37),
                q5: 0.91,
                f6: Some(3.35),
                q6: 0.91,
                k: 1.0,
            },
            Weighting::Wd => transition(0.4, 2.0),
        }
    }

    /// The complex weighting W(i·2πf) at `frequency` Hz.
    pub fn response(self, frequency: f64) -> Complex64 {
        self.filter().response(frequency)
    }

    /// The weighting's magnitude |W(i·2πf)| at `frequency` Hz.
    pub fn magnitude(self, frequency: f64) -> f64 {
        self.response(frequency).norm()
    }

    /// The name as written in ISO 2631-1.
    pub fn as_str(self) -> &'static str {
        match self {
            Weighting::Wk => "Wk",
            Weighting::Wd => "Wd",
            Weighting::Wb => "Wb",
            Weighting::Wc => "Wc",
            Weighting::Wp => "Wp",
        }
    }
}

/// The frequency-weighted rms a_w = √(∫ |W(f)|²·G(f) df) in m/s² of an acceleration PSD G in
/// (m/s²)²/Hz, over its sampled range.
pub fn weighted_rms(psd: &SampledPsd<'_>, weighting: Weighting) -> f64 {
    let filter = weighting.filter();
    psd.weighted_integral(|f| filter.response(f).norm_sqr())
        .sqrt()
}

/// The squared gains of a direction's comfort weightings at a list of frequencies: |W(f)|² of
/// its ISO 2631-1 weighting and B²(f) of Sperling's, computed once for every output of that
/// direction on one grid ([`weighted_rms`] and [`sperling_index`] of each give the same).
#[derive(Clone, Debug, PartialEq)]
pub struct Gains {
    weighting: Vec<f64>,
    sperling: Vec<f64>,
}

impl Gains {
    /// The gains of `direction`'s weightings at `frequencies` (Hz).
    pub fn new(direction: Direction, frequencies: &[f64]) -> Gains {
        let filter = Weighting::for_direction(direction).filter();
        Gains {
            weighting: frequencies
                .iter()
                .map(|&f| filter.response(f).norm_sqr())
                .collect(),
            sperling: frequencies
                .iter()
                .map(|&f| sperling_weight(direction, f).powi(2))
                .collect(),
        }
    }

    /// The frequency-weighted rms a_w of `psd`, sampled at the gains' frequencies, m/s².
    pub fn weighted_rms(&self, psd: &SampledPsd<'_>) -> f64 {
        psd.gained_integral(&self.weighting).sqrt()
    }

    /// Sperling's Wz of `psd`, sampled at the gains' frequencies.
    pub fn sperling_index(&self, psd: &SampledPsd<'_>) -> f64 {
        sperling_of(psd.gained_integral(&self.sperling))
    }
}

/// The subjective reactions of ISO 2631-1:1997 Annex C, mildest first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum ComfortLevel {
    /// a_w < 0.315 m/s².
    NotUncomfortable,
    /// 0.315 to 0.63 m/s².
    ALittleUncomfortable,
    /// 0.5 to 1 m/s².
    FairlyUncomfortable,
    /// 0.8 to 1.6 m/s².
    Uncomfortable,
    /// 1.25 to 2.5 m/s².
    VeryUncomfortable,
    /// a_w > 2 m/s².
    ExtremelyUncomfortable,
}

impl ComfortLevel {
    /// All levels, mildest first.
    pub const ALL: [ComfortLevel; 6] = [
        ComfortLevel::NotUncomfortable,
        ComfortLevel::ALittleUncomfortable,
        ComfortLevel::FairlyUncomfortable,
        ComfortLevel::Uncomfortable,
        ComfortLevel::VeryUncomfortable,
        ComfortLevel::ExtremelyUncomfortable,
    ];

    /// The words of Annex C.
    pub fn as_str(self) -> &'static str {
        match self {
            ComfortLevel::NotUncomfortable => "not uncomfortable",
            ComfortLevel::ALittleUncomfortable => "a little uncomfortable",
            ComfortLevel::FairlyUncomfortable => "fairly uncomfortable",
            ComfortLevel::Uncomfortable => "uncomfortable",
            ComfortLevel::VeryUncomfortable => "very uncomfortable",
            ComfortLevel::ExtremelyUncomfortable => "extremely uncomfortable",
        }
    }

    /// Whether a weighted rms in m/s² falls in this level's range (the ranges overlap).
    fn contains(self, a_w: f64) -> bool {
        match self {
            ComfortLevel::NotUncomfortable => a_w < 0.315,
            ComfortLevel::ALittleUncomfortable => (0.315..=0.63).contains(&a_w),
            ComfortLevel::FairlyUncomfortable => (0.5..=1.0).contains(&a_w),
            ComfortLevel::Uncomfortable => (0.8..=1.6).contains(&a_w),
            ComfortLevel::VeryUncomfortable => (1.25..=2.5).contains(&a_w),
            ComfortLevel::ExtremelyUncomfortable => a_w > 2.0,
        }
    }
}

impl fmt::Display for ComfortLevel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The Annex C reaction to a weighted rms: one level, or two neighbouring levels where the
/// standard's ranges overlap.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ComfortReaction {
    /// The mildest level whose range contains the value.
    pub least: ComfortLevel,
    /// The harshest level whose range contains the value (equal to `least` outside overlaps).
    pub most: ComfortLevel,
}

impl fmt::Display for ComfortReaction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.least == self.most {
            write!(f, "{}", self.least)
        } else {
            write!(f, "{} to {}", self.least, self.most)
        }
    }
}

/// The ISO 2631-1:1997 Annex C comfort words for a weighted rms `a_w` in m/s² (< 0.315 not
/// uncomfortable, 0.315–0.63 a little, 0.5–1 fairly, 0.8–1.6 uncomfortable, 1.25–2.5 very, > 2
/// extremely uncomfortable); `None` for a negative or NaN value. **Unconfirmed**: not read from the
/// printed standard.
pub fn iso2631_comfort(a_w: f64) -> Option<ComfortReaction> {
    if a_w.is_nan() || a_w < 0.0 {
        return None;
    }
    // The ranges cover [0, ∞) in order, so the matching levels are contiguous.
    let mut matching = ComfortLevel::ALL.into_iter().filter(|l| l.contains(a_w));
    let least = matching.next()?;
    let most = matching.next_back().unwrap_or(least);
    Some(ComfortReaction { least, most })
}

/// The Sperling frequency weighting B_z(f) = 0.588·√((1.911f² + (0.25f²)²)/((1 − 0.277f²)² +
/// (1.563f − 0.0368f³)²)) for vertical, and B_y = 1.25·B_z for lateral, at `frequency` Hz.
pub fn sperling_weight(direction: Direction, frequency: f64) -> f64 {
    let f = frequency;
    let f2 = f * f;
    let num = 1.911 * f2 + (0.25 * f2).powi(2);
    let den = (1.0 - 0.277 * f2).powi(2) + (1.563 * f - 0.0368 * f2 * f).powi(2);
    let bz = 0.588 * (num / den).sqrt();
    match direction {
        Direction::Vertical => bz,
        Direction::Lateral => 1.25 * bz,
    }
}

/// The Sperling ride index Wz = (2·∫ B²(f)·G(f) df)^0.15 with G in (cm/s²)²/Hz, of an acceleration
/// PSD given in SI, (m/s²)²/Hz, over its sampled range.
pub fn sperling_index(psd: &SampledPsd<'_>, direction: Direction) -> f64 {
    // The index is defined on accelerations in cm/s², so the PSD is scaled by 100².
    sperling_of(psd.weighted_integral(|f| sperling_weight(direction, f).powi(2)))
}

/// Wz from the integral ∫ B²(f)·G(f) df of a PSD in (m/s²)²/Hz.
fn sperling_of(integral: f64) -> f64 {
    const CM_PER_M_SQUARED: f64 = 1.0e4;
    (2.0 * CM_PER_M_SQUARED * integral).powf(0.15)
}

/// The grades of the Sperling ride-index scale (1 very good, 2 good, 3 satisfactory, 4 acceptable
/// for running, 4.5 not acceptable for running, 5 dangerous).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum SperlingGrade {
    /// Wz ≤ 1.
    VeryGood,
    /// 1 < Wz ≤ 2.
    Good,
    /// 2 < Wz ≤ 3.
    Satisfactory,
    /// 3 < Wz ≤ 4.
    AcceptableForRunning,
    /// 4 < Wz < 5 (4.5 on the scale).
    NotAcceptableForRunning,
    /// Wz ≥ 5.
    Dangerous,
}

impl SperlingGrade {
    /// The grade of an index: the best scale point that Wz does not exceed; `None` for NaN.
    pub fn of(wz: f64) -> Option<SperlingGrade> {
        Some(match wz {
            w if w.is_nan() => return None,
            w if w <= 1.0 => SperlingGrade::VeryGood,
            w if w <= 2.0 => SperlingGrade::Good,
            w if w <= 3.0 => SperlingGrade::Satisfactory,
            w if w <= 4.0 => SperlingGrade::AcceptableForRunning,
            w if w < 5.0 => SperlingGrade::NotAcceptableForRunning,
            _ => SperlingGrade::Dangerous,
        })
    }

    /// The scale's words.
    pub fn as_str(self) -> &'static str {
        match self {
            SperlingGrade::VeryGood => "very good",
            SperlingGrade::Good => "good",
            SperlingGrade::Satisfactory => "satisfactory",
            SperlingGrade::AcceptableForRunning => "acceptable for running",
            SperlingGrade::NotAcceptableForRunning => "not acceptable for running",
            SperlingGrade::Dangerous => "dangerous",
        }
    }
}

impl fmt::Display for SperlingGrade {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// An **estimate** of the EN 12299 mean comfort index, N ≈ 6·√(a_wx² + a_wy² + a_wz²) from weighted
/// rms accelerations in m/s² of a stationary PSD.
///
/// This is not the standard method, which takes the 95th percentile of 5-second rms values of
/// time histories (`railride simulate`, [`crate::signal::mean_comfort`]); EN 12299 also weights z
/// with Wb, where the estimate takes ISO 2631-1's Wk-weighted a_wz. Report it as an estimate.
pub fn n_mv_estimate(a_wx: f64, a_wy: f64, a_wz: f64) -> f64 {
    6.0 * (a_wx * a_wx + a_wy * a_wy + a_wz * a_wz).sqrt()
}

/// The EN 12299 scale's word for a mean comfort index N_MV: below 1 very comfortable, 1–2
/// comfortable, 2–4 medium, 4–5 uncomfortable, from 5 very uncomfortable.
pub fn n_mv_comfort(n_mv: f64) -> &'static str {
    match n_mv {
        n if n.is_nan() => "—",
        n if n < 1.0 => "very comfortable",
        n if n < 2.0 => "comfortable",
        n if n < 4.0 => "medium",
        n if n < 5.0 => "uncomfortable",
        _ => "very uncomfortable",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bands::{log_spaced, third_octave_bands};
    use crate::testing::{assert_printed, assert_rel};

    /// The exact band centres 10^(n/10) Hz nearest 1, 2, 5, 8 and 16 Hz.
    fn centres() -> [f64; 5] {
        [0, 3, 7, 9, 12].map(|n| 10f64.powf(f64::from(n) / 10.0))
    }

    #[test]
    fn wk_magnitude_matches_reference() {
        let expected = ["0.4825", "0.5308", "1.039", "1.037", "0.7743"];
        for (f, e) in centres().into_iter().zip(expected) {
            assert_printed(Weighting::Wk.magnitude(f), e);
        }
    }

    #[test]
    fn wd_magnitude_matches_reference() {
        let expected = ["1.011", "0.8913", "0.4081", "0.2550", "0.1266"];
        for (f, e) in centres().into_iter().zip(expected) {
            assert_printed(Weighting::Wd.magnitude(f), e);
        }
    }

    /// EN 12299 check values of ride-analysis §7 at 1, 1.995, 5.012, 7.943 and 15.85 Hz.
    #[test]
    fn en12299_magnitudes_match_reference() {
        for (w, expected) in [
            (
                Weighting::Wb,
                ["0.3911", "0.4362", "0.9581", "1.0557", "0.9227"],
            ),
            (
                Weighting::Wd,
                ["1.011", "0.8913", "0.4081", "0.2550", "0.1266"],
            ),
            (
                Weighting::Wc,
                ["0.9910", "1.0117", "1.0126", "0.8941", "0.5166"],
            ),
        ] {
            for (f, e) in centres().into_iter().zip(expected) {
                assert_printed(w.magnitude(f), e);
            }
        }
        // Wp is Wd without its high-pass: equal above a few hertz, 1 at 0 Hz.
        assert!((Weighting::Wp.magnitude(0.0) - 1.0).abs() < 1e-12);
        let ratio = Weighting::Wp.magnitude(20.0) / Weighting::Wd.magnitude(20.0);
        assert!((ratio - 1.0).abs() < 1e-3, "{ratio}");
    }

    #[test]
    fn weightings_vanish_at_the_ends() {
        for w in [Weighting::Wk, Weighting::Wd] {
            assert_eq!(w.magnitude(0.0), 0.0);
            assert!(w.magnitude(0.01) < 1e-3);
            assert!(w.magnitude(2000.0) < 1e-3);
        }
        assert_eq!(Weighting::for_direction(Direction::Vertical), Weighting::Wk);
        assert_eq!(Weighting::for_direction(Direction::Lateral), Weighting::Wd);
    }

    #[test]
    fn weighted_rms_of_white_noise_in_a_narrow_band() {
        // Over a band narrow enough for |W| to be nearly constant, a_w ≈ |W(f_c)|·√(G·Δf).
        let f = log_spaced(4.95, 5.05, 201).unwrap();
        let g = vec![0.01; f.len()];
        let psd = SampledPsd::new(&f, &g).unwrap();
        let unweighted = (0.01f64 * 0.1).sqrt();
        assert_rel(
            weighted_rms(&psd, Weighting::Wk),
            Weighting::Wk.magnitude(5.0) * unweighted,
            1e-3,
        );
        assert_rel(
            weighted_rms(&psd, Weighting::Wd),
            Weighting::Wd.magnitude(5.0) * unweighted,
            2e-3,
        );
    }

    #[test]
    fn reduced_comfort_boundary_matches_reference() {
        let bands = third_octave_bands();
        // 4, 5, 6.3 and 8 Hz vertical: 0.100 m/s².
        for band in &bands[6..=9] {
            assert_printed(
                band_reduced_comfort_boundary_8h(Direction::Vertical, band),
                "0.100",
            );
        }
        // 1, 1.25, 1.6 and 2 Hz lateral: 0.0711 m/s².
        for band in &bands[0..=3] {
            assert_printed(
                band_reduced_comfort_boundary_8h(Direction::Lateral, band),
                "0.0711",
            );
        }
        // The curves are continuous at their corners.
        let rcb = |d, f| reduced_comfort_boundary_8h(d, f).unwrap();
        assert_rel(
            rcb(Direction::Vertical, 4.0 - 1e-9),
            rcb(Direction::Vertical, 4.0 + 1e-9),
            1e-8,
        );
        assert_rel(
            rcb(Direction::Vertical, 8.0 - 1e-9),
            rcb(Direction::Vertical, 8.0 + 1e-9),
            1e-8,
        );
        assert_rel(
            rcb(Direction::Lateral, 2.0 - 1e-9),
            rcb(Direction::Lateral, 2.0 + 1e-9),
            1e-8,
        );
        assert_eq!(reduced_comfort_boundary_8h(Direction::Vertical, 0.5), None);
        assert_eq!(reduced_comfort_boundary_8h(Direction::Lateral, 100.0), None);
        assert!(bands.iter().all(|b| {
            band_reduced_comfort_boundary_8h(Direction::Vertical, b).is_finite()
                && band_reduced_comfort_boundary_8h(Direction::Lateral, b).is_finite()
        }));
        assert!(exceeds_reduced_comfort_8h(
            Direction::Vertical,
            &bands[7],
            0.11
        ));
        assert!(!exceeds_reduced_comfort_8h(
            Direction::Vertical,
            &bands[7],
            0.09
        ));
    }

    #[test]
    fn annex_c_words() {
        let words = |a: f64| iso2631_comfort(a).unwrap().to_string();
        assert_eq!(words(0.0), "not uncomfortable");
        assert_eq!(words(0.2), "not uncomfortable");
        assert_eq!(words(0.315), "a little uncomfortable");
        assert_eq!(
            words(0.55),
            "a little uncomfortable to fairly uncomfortable"
        );
        assert_eq!(words(0.7), "fairly uncomfortable");
        assert_eq!(words(0.9), "fairly uncomfortable to uncomfortable");
        assert_eq!(words(1.1), "uncomfortable");
        assert_eq!(words(1.4), "uncomfortable to very uncomfortable");
        assert_eq!(words(2.0), "very uncomfortable");
        assert_eq!(words(2.2), "very uncomfortable to extremely uncomfortable");
        assert_eq!(words(3.0), "extremely uncomfortable");
        assert_eq!(iso2631_comfort(-0.1), None);
        assert_eq!(iso2631_comfort(f64::NAN), None);
        // Every non-negative value gets a reaction.
        assert!((0..400).all(|i| iso2631_comfort(f64::from(i) * 0.01).is_some()));
    }

    #[test]
    fn sperling_weight_values() {
        // Hand evaluation of the §5 formula at 1 Hz: 0.588·√(1.9735/2.8520) = 0.4891.
        assert_printed(sperling_weight(Direction::Vertical, 1.0), "0.4891");
        assert_printed(sperling_weight(Direction::Lateral, 1.0), "0.6114");
        assert_eq!(sperling_weight(Direction::Vertical, 0.0), 0.0);
    }

    #[test]
    fn sperling_index_converts_si_to_cm() {
        // A narrow band around 1 Hz: Wz ≈ (2·B²(1)·G·1e4·Δf)^0.15.
        let f = log_spaced(0.999, 1.001, 101).unwrap();
        let g = vec![1e-3; f.len()];
        let psd = SampledPsd::new(&f, &g).unwrap();
        let expected = (2.0 * 0.4891f64.powi(2) * 1e-3 * 1e4 * 0.002).powf(0.15);
        assert_rel(sperling_index(&psd, Direction::Vertical), expected, 1e-4);
        // B_y = 1.25·B_z, so the lateral index is 1.25^0.3 times the vertical one.
        assert_rel(
            sperling_index(&psd, Direction::Lateral),
            1.25f64.powf(0.3) * sperling_index(&psd, Direction::Vertical),
            1e-12,
        );
    }

    #[test]
    fn sperling_scale_words() {
        let word = |w: f64| SperlingGrade::of(w).unwrap().as_str();
        assert_eq!(word(0.8), "very good");
        assert_eq!(word(1.0), "very good");
        assert_eq!(word(1.5), "good");
        assert_eq!(word(2.5), "satisfactory");
        assert_eq!(word(3.25), "acceptable for running");
        assert_eq!(word(4.5), "not acceptable for running");
        assert_eq!(word(5.0), "dangerous");
        assert_eq!(SperlingGrade::of(f64::NAN), None);
    }

    #[test]
    fn the_n_mv_scale_has_its_five_words() {
        let words = [0.5, 1.0, 3.9, 4.0, 5.0].map(n_mv_comfort);
        assert_eq!(
            words,
            [
                "very comfortable",
                "comfortable",
                "medium",
                "uncomfortable",
                "very uncomfortable"
            ]
        );
    }

    #[test]
    fn n_mv_estimate_formula() {
        assert_rel(n_mv_estimate(0.1, 0.2, 0.2), 6.0 * 0.3, 1e-12);
        assert_eq!(n_mv_estimate(0.0, 0.0, 0.0), 0.0);
    }
}
