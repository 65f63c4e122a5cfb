//! The ride analysis of the paper: a model running at speed V over a random track, its output
//! acceleration spectra, one-third-octave band rms against the ISO 2631 8-hour reduced comfort
//! boundary, ride indices (ISO 2631-1 weighted rms, Sperling's Wz), the spectra at the model's
//! report frequencies, and the EN 12299 estimate of each output place, at one
//! [`OperatingPoint`]. The spectra come from one sweep over the analysis and report frequencies
//! together.

use crate::bands::{
    BandError, CoarseGrid, Peak, SampledPsd, check_refinement, check_resolution, midpoints,
};
use crate::comfort::{self, BandValue, Weighting};
use crate::model::{Direction, ModelInfo};
use crate::modes::{Mode, Stability};
use crate::operating_point::OperatingPoint;
use crate::response::{IfUnstable, Method, ResponseError, Spectra, Sweep};

/// Why a ride analysis could not be made.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RideError {
    #[error(transparent)]
    Response(#[from] ResponseError),
    #[error(transparent)]
    Band(#[from] BandError),
    /// The frequencies do not resolve a resonance or a band of the analysis.
    #[error(transparent)]
    Grid(#[from] CoarseGrid),
    /// A figure came out infinite or NaN (a track level or a parameter beyond what double
    /// precision holds).
    #[error(
        "{quantity} of output `{output}` is {value}, not a finite number; is the track level or a parameter out of scale?"
    )]
    NotFinite {
        quantity: String,
        output: &'static str,
        value: f64,
    },
}

impl RideError {
    /// Whether the vehicle was refused for not being stable.
    pub fn is_not_stable(&self) -> bool {
        matches!(self, RideError::Response(e) if e.is_not_stable())
    }
}

/// The ride of one output.
#[derive(Clone, Debug, PartialEq)]
pub struct OutputRide {
    pub name: &'static str,
    pub direction: Direction,
    /// Acceleration PSD G_a(f) = (2πf)⁴·S_yy(f), (m/s²)²/Hz, at the analysis frequencies.
    pub psd: Vec<f64>,
    /// rms acceleration over the analysed range, m/s².
    pub rms: f64,
    pub bands: Vec<BandValue>,
    /// Frequency ranges (Hz, band edges) where consecutive bands exceed the 8-hour boundary.
    pub uncomfortable: Vec<(f64, f64)>,
    /// Local maxima of the PSD, highest first (at most five).
    pub peaks: Vec<Peak>,
    /// Sperling's ride index Wz (spectral form).
    pub sperling_wz: f64,
    /// ISO 2631-1 frequency-weighted rms, m/s² (Wk vertical, Wd lateral).
    pub weighted_rms: f64,
    pub weighting: Weighting,
}

/// The acceleration PSD of one output at the frequencies its model file reports.
#[derive(Clone, Debug, PartialEq)]
pub struct ReportValues {
    /// Index of the output.
    pub output: usize,
    /// Hz.
    pub frequencies: Vec<f64>,
    /// (m/s²)²/Hz, computed exactly at each frequency.
    pub psd: Vec<f64>,
    /// Why these frequencies (e.g. "the paper's Table 2").
    pub description: &'static str,
}

/// The EN 12299 mean comfort index of one output place, estimated from the stationary PSD.
#[derive(Clone, Debug, PartialEq)]
pub struct PlaceComfort {
    pub place: &'static str,
    /// N_MV ≈ 6·√(a_wx² + a_wy² + a_wz²), with a_wx = 0 when the place has no longitudinal output.
    pub n_mv_estimate: f64,
}

/// The whole analysis of one operating point.
#[derive(Clone, Debug, PartialEq)]
pub struct RideAnalysis {
    pub frequencies: Vec<f64>,
    pub outputs: Vec<OutputRide>,
    pub reports: Vec<ReportValues>,
    pub places: Vec<PlaceComfort>,
    /// Whether every subsystem was solved by modal superposition (false: the solve on the
    /// Hessenberg form, after an ill-conditioned or inexact basis).
    pub modal: bool,
    /// Whether the vehicle is stable at this speed; anything else only with
    /// [`IfUnstable::Proceed`], and then the figures are those of a response that never settles.
    pub stability: Stability,
    /// The mode that decides the stability (see [`crate::modes::least_damped`]).
    pub least_damped: Option<Mode>,
}

/// The acceleration PSDs of the outputs at `point`, at `frequencies`, and whether every
/// subsystem was solved modally; an error for a vehicle that is not stable.
pub fn acceleration_psd(
    point: &OperatingPoint,
    frequencies: &[f64],
) -> Result<(Spectra, bool), RideError> {
    let swept = point
        .response(Method::Auto, IfUnstable::Fail)?
        .sweep(frequencies)?;
    Ok((point.acceleration_psd(&swept)?, swept.is_modal()))
}

/// Checks that a grid resolves what is computed on it (for a stable vehicle): the sweep's resonances and, with
/// `bands`, the one-third-octave bands (before any spectrum), then that adding the midpoints
/// changes no output's rms by more than [`crate::bands::RMS_TOLERANCE`]. `spectra` holds the
/// acceleration PSDs on the grid, `at_midpoints` on its [`midpoints`]; `names` the outputs'.
pub(crate) fn check_grid(
    swept: &Sweep,
    spectra: &Spectra,
    at_midpoints: &Spectra,
    names: &[&str],
    bands: bool,
) -> Result<(), RideError> {
    // The spectra of a vehicle that is not stable (analysed on request) converge to nothing.
    if swept.stability() != Stability::Stable {
        return Ok(());
    }
    let f = &spectra.frequencies;
    check_resolution(f, swept.resonances(), bands)?;
    let outputs: Vec<(&str, &[f64], &[f64])> = names
        .iter()
        .enumerate()
        .map(|(o, name)| (*name, spectra.output(o), at_midpoints.output(o)))
        .collect();
    Ok(check_refinement(f, outputs)?)
}

/// The frequencies of every report of the given outputs, appended to `frequencies`, with the
/// range of each report's frequencies in the combined list.
pub(crate) fn with_reports(
    info: &ModelInfo,
    outputs: &[usize],
    frequencies: &[f64],
) -> (Vec<f64>, Vec<(usize, std::ops::Range<usize>)>) {
    let mut all = frequencies.to_vec();
    let mut ranges = Vec::new();
    for (index, report) in info.declarations.reports.iter().enumerate() {
        if outputs.contains(&report.output) {
            let start = all.len();
            all.extend_from_slice(report.frequencies);
            ranges.push((index, start..all.len()));
        }
    }
    (all, ranges)
}

/// Runs the ride analysis of `point` at `frequencies` (Hz, strictly increasing), after checking
/// its stability as `if_unstable` says.
pub fn analyse(
    point: &OperatingPoint,
    frequencies: &[f64],
    if_unstable: IfUnstable,
) -> Result<RideAnalysis, RideError> {
    let info = point.info();
    let every_output: Vec<usize> = (0..info.outputs.len()).collect();
    let (mut all, report_ranges) = with_reports(info, &every_output, frequencies);
    // The midpoints of the grid too, for the check that the grid is fine enough.
    let mids = all.len()..all.len() + frequencies.len().saturating_sub(1);
    all.extend(midpoints(frequencies));
    let swept = point.response(Method::Auto, if_unstable)?.sweep(&all)?;
    let spectra = point.acceleration_psd(&swept)?;
    let grid = spectra.select(0..frequencies.len());
    let names: Vec<&str> = info.outputs.iter().map(|o| o.name).collect();
    check_grid(&swept, &grid, &spectra.select(mids), &names, true)?;
    // The weightings' gains on the grid, once per direction.
    let mut gains: Vec<(Direction, comfort::Gains)> = Vec::new();
    let mut outputs = Vec::new();
    for (k, output) in info.outputs.iter().enumerate() {
        let psd = grid.output(k).to_vec();
        let direction = output.direction;
        if !gains.iter().any(|(d, _)| *d == direction) {
            gains.push((direction, comfort::Gains::new(direction, frequencies)));
        }
        let (_, gains) = gains
            .iter()
            .find(|(d, _)| *d == direction)
            .expect("the gains of every direction");
        outputs.push(judge(output.name, direction, frequencies, psd, gains)?);
    }
    let reports = report_ranges
        .into_iter()
        .map(|(index, range)| {
            let report = &info.declarations.reports[index];
            ReportValues {
                output: report.output,
                frequencies: report.frequencies.to_vec(),
                psd: spectra.output(report.output)[range].to_vec(),
                description: report.description,
            }
        })
        .collect();
    let places = place_comfort(info, &outputs);
    Ok(RideAnalysis {
        frequencies: frequencies.to_vec(),
        outputs,
        reports,
        places,
        modal: swept.is_modal(),
        stability: swept.stability(),
        least_damped: swept.least_damped().cloned(),
    })
}

/// The N_MV estimate of every place of the model that has a lateral and a vertical output.
fn place_comfort(info: &ModelInfo, outputs: &[OutputRide]) -> Vec<PlaceComfort> {
    info.declarations
        .places
        .iter()
        .filter_map(|place| {
            let weighted = |direction| {
                info.place_output(place, direction)
                    .map(|o| outputs[o].weighted_rms)
            };
            let (a_wy, a_wz) = (
                weighted(Direction::Lateral)?,
                weighted(Direction::Vertical)?,
            );
            Some(PlaceComfort {
                place: place.name,
                n_mv_estimate: comfort::n_mv_estimate(0.0, a_wy, a_wz),
            })
        })
        .collect()
}

/// Band values, comfort judgement and indices of one acceleration PSD, with the `gains` of its
/// direction's weightings at `frequencies`.
fn judge(
    name: &'static str,
    direction: Direction,
    frequencies: &[f64],
    psd: Vec<f64>,
    gains: &comfort::Gains,
) -> Result<OutputRide, RideError> {
    let sampled = SampledPsd::new(frequencies, &psd)?;
    let bands = comfort::band_values(direction, &sampled);
    let mut uncomfortable: Vec<(f64, f64)> = Vec::new();
    for b in bands.iter().filter(|b| b.exceeds) {
        match uncomfortable.last_mut() {
            Some(last) if (last.1 - b.band.lower).abs() <= 1e-9 * last.1 => last.1 = b.band.upper,
            _ => uncomfortable.push((b.band.lower, b.band.upper)),
        }
    }
    let weighting = Weighting::for_direction(direction);
    let mut peaks = sampled.peaks();
    peaks.truncate(5);
    let finite = |quantity: &str, value: f64| {
        if value.is_finite() {
            Ok(())
        } else {
            Err(RideError::NotFinite {
                quantity: quantity.to_string(),
                output: name,
                value,
            })
        }
    };
    if let Some((i, &value)) = psd.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        finite(
            &format!("the acceleration PSD at {} Hz", frequencies[i]),
            value,
        )?;
    }
    let rms = sampled.overall_rms();
    let sperling_wz = gains.sperling_index(&sampled);
    let weighted_rms = gains.weighted_rms(&sampled);
    finite("the rms acceleration", rms)?;
    finite("Sperling's Wz", sperling_wz)?;
    finite("the ISO 2631-1 weighted rms", weighted_rms)?;
    for b in &bands {
        finite(
            &format!("the {} Hz band rms", b.band.label),
            b.rms.unwrap_or(0.0),
        )?;
    }
    Ok(OutputRide {
        name,
        direction,
        rms,
        sperling_wz,
        weighted_rms,
        weighting,
        peaks,
        bands,
        uncomfortable,
        psd,
    })
}

#[cfg(test)]
mod tests {
    use std::f64::consts::PI;

    use super::*;
    use crate::model::Model;
    use crate::model::tests::ONE_MASS;
    use crate::spectra::Track;

    #[test]
    fn one_mass_acceleration_psd_has_the_closed_form_and_reports_nothing_extra() {
        // M = m, K = k, Ku = k: |H|² = k²/(k − ω²m)². Undamped, so marginal: refused unless
        // asked for, and then said to be marginal.
        let point = OperatingPoint::new(Model::new(&ONE_MASS), Track::default()).unwrap();
        let (m, k) = (2.0, 8.0);
        let frequencies = [0.1, 0.2, 0.3, 0.5, 1.0];
        let refused = analyse(&point, &frequencies, IfUnstable::Fail).unwrap_err();
        assert!(
            refused.to_string().contains("only marginally stable")
                && refused
                    .to_string()
                    .contains("mode `mass bounce` (0.3183 Hz"),
            "{refused}"
        );
        let analysis = analyse(&point, &frequencies, IfUnstable::Proceed).unwrap();
        assert_eq!(analysis.stability, Stability::Marginal);
        let temporal = Track::default().at_speed(10.0).unwrap();
        for (i, &f) in frequencies.iter().enumerate() {
            let w = 2.0 * PI * f;
            let expected = w.powi(4) * k * k / (k - m * w * w).powi(2)
                * temporal.psd(crate::model::Component::Vertical, f);
            let actual = analysis.outputs[0].psd[i];
            assert!((actual - expected).abs() <= 1e-10 * expected, "{f} Hz");
        }
        assert!(analysis.reports.is_empty() && analysis.places.is_empty());
    }

    #[test]
    fn a_mass_set_to_zero_is_an_error_naming_its_coordinate() {
        use crate::model::{Declarations, Definition, Interval, ModelInfo, ParameterInfo};
        // A model that leaves its mass unbounded, so that 0 is accepted and M becomes singular;
        // its stiffness, input and output are ONE_MASS's with k = 1.
        static FREE: Definition = Definition {
            info: ModelInfo {
                parameters: &[ParameterInfo {
                    range: Interval::ANY,
                    default: 1.0,
                    ..ONE_MASS.info.parameters[0]
                }],
                declarations: Declarations::NONE,
                ..ONE_MASS.info
            },
            derivatives: &[],
            assemble: |p, values| {
                values[0] = p[0];
                values[1] = 1.0;
                values[2] = 1.0;
                values[3] = 1.0;
            },
            ..ONE_MASS
        };
        let model = Model::with_values(&FREE, &[0.0]).unwrap();
        let error = OperatingPoint::new(model, Track::default()).unwrap_err();
        let text = error.to_string();
        assert!(
            text.contains("coordinate `z` (mass displacement) has no independent inertia"),
            "{text}"
        );
    }
}
