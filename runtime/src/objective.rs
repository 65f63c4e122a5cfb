//! The ride figure an optimisation of the suspension lowers, with its exact gradient: Sperling's
//! Wz of an output (`wz:OUTPUT`), its ISO 2631-1 weighted rms (`aw:OUTPUT`), its rms
//! acceleration over the analysed range or a band (`rms:OUTPUT`, `rms:OUTPUT:1:20`), the
//! EN 12299 N_MV estimate of a place (`nmv:PLACE`), or a weighted sum of them
//! (`wz:body_vertical+0.5*wz:body_lateral`).
//!
//! The value is `ride`'s figure at the operating point (the same analysis); the gradient with
//! respect to the parameters follows from the exact derivatives of the PSDs
//! ([`crate::sensitivity::psd_derivatives`]), through each figure's integral, which is linear in
//! the PSD: rms = √∫G gives ∂rms = ∫∂G / (2·rms), a_w = √∫W²G likewise, Wz ∝ (∫B²G)^0.15 gives
//! ∂Wz = 0.15·Wz·∫B²∂G / ∫B²G, and N_MV = 6·√(a_wy² + a_wz²) gives
//! ∂N_MV = 36·(a_wy·∂a_wy + a_wz·∂a_wz) / N_MV.

use crate::bands::{BandError, SampledPsd};
use crate::comfort::{Weighting, sperling_weight};
use crate::model::{Direction, ModelInfo};
use crate::operating_point::OperatingPoint;
use crate::response::IfUnstable;
use crate::ride::{self, RideError};
use crate::sensitivity::{StudyError, StudySpec, psd_derivatives};

/// One ride figure.
#[derive(Clone, Debug, PartialEq)]
pub enum Figure {
    /// Sperling's Wz of an output (index into the model's outputs).
    Wz(usize),
    /// The ISO 2631-1 weighted rms of an output, m/s².
    Aw(usize),
    /// The rms acceleration of an output over the analysed range, or over a band (Hz), m/s².
    Rms {
        output: usize,
        band: Option<(f64, f64)>,
    },
    /// The N_MV estimate of a place (index into the model's places).
    Nmv(usize),
}

/// A weighted sum of figures, each weight positive.
#[derive(Clone, Debug, PartialEq)]
pub struct Objective {
    pub terms: Vec<(f64, Figure)>,
}

/// Why an objective could not be read or evaluated.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ObjectiveError {
    /// The text is not an objective.
    #[error("objective `{text}`: {why}")]
    Syntax { text: String, why: String },
    #[error(transparent)]
    Ride(#[from] RideError),
    #[error(transparent)]
    Study(#[from] StudyError),
    #[error(transparent)]
    Band(#[from] BandError),
    /// The band of an `rms` term is not inside the analysed frequencies.
    #[error("the band {lower}–{upper} Hz is not inside the analysed {first}–{last} Hz")]
    OutsideBand {
        lower: f64,
        upper: f64,
        first: f64,
        last: f64,
    },
    /// A figure that is zero (an output the track does not reach) has no gradient.
    #[error("{figure} is 0 (its output does not respond to the track): it cannot be lowered")]
    Zero { figure: String },
}

impl Objective {
    /// Checks, before any analysis, that every term can be evaluated at `point` over
    /// `frequencies` (Hz): its output reached by the track components that enter (a figure of 0
    /// cannot be lowered, and has no gradient), and an `rms` band inside the frequencies.
    pub fn check(&self, point: &OperatingPoint, frequencies: &[f64]) -> Result<(), ObjectiveError> {
        let info = point.info();
        let silent = point.silent_outputs();
        let (first, last) = match (frequencies.first(), frequencies.last()) {
            (Some(&first), Some(&last)) => (first, last),
            _ => return Ok(()),
        };
        for (_, figure) in &self.terms {
            let (what, outputs): (&str, Vec<usize>) = match *figure {
                Figure::Wz(o) => ("Wz", vec![o]),
                Figure::Aw(o) => ("a_w", vec![o]),
                Figure::Rms { output, band } => {
                    if let Some((lower, upper)) = band
                        && (lower < first || upper > last)
                    {
                        return Err(ObjectiveError::OutsideBand {
                            lower,
                            upper,
                            first,
                            last,
                        });
                    }
                    ("rms", vec![output])
                }
                Figure::Nmv(place) => {
                    let place = &info.declarations.places[place];
                    let outputs = [Direction::Lateral, Direction::Vertical]
                        .into_iter()
                        .filter_map(|d| info.place_output(place, d))
                        .collect();
                    ("N_MV", outputs)
                }
            };
            if outputs.iter().all(|o| silent.contains(o)) {
                let names: Vec<&str> = outputs.iter().map(|&o| info.outputs[o].name).collect();
                return Err(ObjectiveError::Zero {
                    figure: format!("{what} of {}", names.join(" and ")),
                });
            }
        }
        Ok(())
    }

    /// Reads `text` for the model `info`: terms `[WEIGHT*]KIND:NAME[:LO:HI]` joined by `+`.
    pub fn parse(text: &str, info: &ModelInfo) -> Result<Objective, ObjectiveError> {
        let fail = |why: String| ObjectiveError::Syntax {
            text: text.to_string(),
            why,
        };
        let output = |name: &str| {
            info.outputs
                .iter()
                .position(|o| o.name == name)
                .ok_or_else(|| {
                    let known: Vec<&str> = info.outputs.iter().map(|o| o.name).collect();
                    fail(format!(
                        "`{name}` is not an output of {} ({})",
                        info.name,
                        known.join(", ")
                    ))
                })
        };
        let mut terms = Vec::new();
        for term in text.split('+').map(str::trim) {
            let (weight, figure) = match term.split_once('*') {
                Some((w, f)) => {
                    let w: f64 = w
                        .trim()
                        .parse()
                        .map_err(|_| fail(format!("`{w}` is not a weight")))?;
                    (w, f.trim())
                }
                None => (1.0, term),
            };
            if !(weight > 0.0 && weight.is_finite()) {
                return Err(fail(format!("a weight must be positive, not {weight}")));
            }
            let parts: Vec<&str> = figure.split(':').map(str::trim).collect();
            let figure = match parts[..] {
                ["wz", name] => Figure::Wz(output(name)?),
                ["aw", name] => Figure::Aw(output(name)?),
                ["rms", name] => Figure::Rms {
                    output: output(name)?,
                    band: None,
                },
                ["rms", name, lo, hi] => {
                    let (lo, hi): (f64, f64) = match (lo.parse::<f64>(), hi.parse::<f64>()) {
                        (Ok(lo), Ok(hi)) if lo > 0.0 && hi > lo && hi.is_finite() => (lo, hi),
                        _ => {
                            return Err(fail(format!(
                                "`{lo}:{hi}` is not a band in Hz with 0 < LO < HI"
                            )));
                        }
                    };
                    Figure::Rms {
                        output: output(name)?,
                        band: Some((lo, hi)),
                    }
                }
                ["nmv", name] => Figure::Nmv(
                    info.declarations
                        .places
                        .iter()
                        .position(|p| p.name == name)
                        .ok_or_else(|| fail(format!("`{name}` is not a place of {}", info.name)))?,
                ),
                _ => {
                    return Err(fail(format!(
                        "`{figure}` is none of wz:OUTPUT, aw:OUTPUT, rms:OUTPUT[:LO:HI], nmv:PLACE"
                    )));
                }
            };
            terms.push((weight, figure));
        }
        Ok(Objective { terms })
    }

    /// The outputs the objective reads, in the model's order.
    pub fn outputs(&self, info: &ModelInfo) -> Vec<usize> {
        let mut outputs: Vec<usize> = Vec::new();
        for (_, figure) in &self.terms {
            match *figure {
                Figure::Wz(o) | Figure::Aw(o) | Figure::Rms { output: o, .. } => outputs.push(o),
                Figure::Nmv(p) => {
                    let place = &info.declarations.places[p];
                    for direction in [Direction::Lateral, Direction::Vertical] {
                        outputs.extend(info.place_output(place, direction));
                    }
                }
            }
        }
        outputs.sort_unstable();
        outputs.dedup();
        outputs
    }
}

/// The objective's value at an operating point and its gradient over some parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    pub value: f64,
    /// ∂value/∂p for each parameter asked, per unit of the parameter (SI).
    pub gradient: Vec<f64>,
}

/// The figures of one output, as [`evaluate`] computes them.
#[derive(Clone, Copy)]
enum Of {
    Wz,
    Aw,
    Rms(Option<(f64, f64)>),
}

/// ∫ w(f)·y(f) df over `band` (or the whole range) by the trapezoid rule of `ride`'s figures, y
/// a PSD or its derivative with respect to a parameter (the integral is linear in y).
fn integral(
    frequencies: &[f64],
    y: &[f64],
    weight: impl Fn(f64) -> f64,
    band: Option<(f64, f64)>,
) -> Result<f64, ObjectiveError> {
    let weighted: Vec<f64> = frequencies
        .iter()
        .zip(y)
        .map(|(&f, &v)| weight(f) * v)
        .collect();
    let psd = SampledPsd::signed(frequencies, &weighted)?;
    match band {
        None => Ok(psd.total()),
        Some((lower, upper)) => psd.integral(lower, upper).ok_or_else(|| {
            let (first, last) = psd.range();
            ObjectiveError::OutsideBand {
                lower,
                upper,
                first,
                last,
            }
        }),
    }
}

/// The value of `objective` at `point` (`ride`'s figures over `frequencies`) and its exact
/// gradient with respect to the parameters `parameters` (indices into the model's).
pub fn evaluate(
    point: &OperatingPoint,
    objective: &Objective,
    frequencies: &[f64],
    parameters: &[usize],
) -> Result<Evaluation, ObjectiveError> {
    let info = point.info();
    let analysis = ride::analyse(point, frequencies, IfUnstable::Fail)?;
    let outputs = objective.outputs(info);
    let spec = StudySpec {
        parameters: parameters.to_vec(),
        steps: Vec::new(),
        outputs: outputs.clone(),
        frequencies: frequencies.to_vec(),
        if_unstable: IfUnstable::Fail,
    };
    // [parameter][slot of `outputs`][frequency]; a value alone needs none.
    let derivatives = if parameters.is_empty() {
        Vec::new()
    } else {
        psd_derivatives(point, &spec)?
    };
    let slot = |o: usize| {
        outputs
            .iter()
            .position(|&x| x == o)
            .expect("the objective's output")
    };
    // A figure of one output: its value and its derivative for each parameter.
    let figure = |o: usize, kind: Of| -> Result<(f64, Vec<f64>), ObjectiveError> {
        let g = &analysis.outputs[o].psd;
        let direction = info.outputs[o].direction;
        let name = info.outputs[o].name;
        let zero = |what: &str| ObjectiveError::Zero {
            figure: format!("{what} of {name}"),
        };
        let derivative = |weight: &dyn Fn(f64) -> f64, band| {
            derivatives
                .iter()
                .map(|d| integral(frequencies, &d[slot(o)], weight, band))
                .collect::<Result<Vec<f64>, ObjectiveError>>()
        };
        match kind {
            Of::Wz => {
                let weight = |f: f64| sperling_weight(direction, f).powi(2);
                let integral = integral(frequencies, g, weight, None)?;
                let wz = analysis.outputs[o].sperling_wz;
                if integral <= 0.0 {
                    return Err(zero("Wz"));
                }
                let d = derivative(&weight, None)?;
                Ok((wz, d.iter().map(|d| 0.15 * wz * d / integral).collect()))
            }
            Of::Aw => {
                let filter = Weighting::for_direction(direction).filter();
                let weight = |f: f64| filter.response(f).norm_sqr();
                let a_w = analysis.outputs[o].weighted_rms;
                if a_w <= 0.0 {
                    return Err(zero("a_w"));
                }
                let d = derivative(&weight, None)?;
                Ok((a_w, d.iter().map(|d| d / (2.0 * a_w)).collect()))
            }
            Of::Rms(band) => {
                let rms = match band {
                    None => analysis.outputs[o].rms,
                    Some(_) => integral(frequencies, g, |_| 1.0, band)?.sqrt(),
                };
                if rms <= 0.0 {
                    return Err(zero("the rms"));
                }
                let d = derivative(&|_| 1.0, band)?;
                Ok((rms, d.iter().map(|d| d / (2.0 * rms)).collect()))
            }
        }
    };
    let mut value = 0.0;
    let mut gradient = vec![0.0; parameters.len()];
    for (weight, kind) in &objective.terms {
        let (v, d) = match *kind {
            Figure::Nmv(p) => {
                let place = &info.declarations.places[p];
                // A direction without an output, or whose output the track does not reach, is
                // no motion, as the longitudinal one is.
                let a_w = |direction| -> Result<(f64, Vec<f64>), ObjectiveError> {
                    match info.place_output(place, direction) {
                        Some(o) if analysis.outputs[o].weighted_rms > 0.0 => figure(o, Of::Aw),
                        _ => Ok((0.0, vec![0.0; parameters.len()])),
                    }
                };
                let ((ay, day), (az, daz)) = (a_w(Direction::Lateral)?, a_w(Direction::Vertical)?);
                let n = crate::comfort::n_mv_estimate(0.0, ay, az);
                if n <= 0.0 {
                    return Err(ObjectiveError::Zero {
                        figure: format!("N_MV of {}", place.name),
                    });
                }
                let d = day
                    .iter()
                    .zip(&daz)
                    .map(|(dy, dz)| 36.0 * (ay * dy + az * dz) / n)
                    .collect();
                (n, d)
            }
            Figure::Wz(o) => figure(o, Of::Wz)?,
            Figure::Aw(o) => figure(o, Of::Aw)?,
            Figure::Rms { output, band } => figure(output, Of::Rms(band))?,
        };
        value += weight * v;
        for (g, d) in gradient.iter_mut().zip(d) {
            *g += weight * d;
        }
    }
    Ok(Evaluation { value, gradient })
}
