//! Prediction bands: the standard errors of the ride figures at fitted parameter values,
//! propagated from the fit's covariance of the logarithms of its variables (parameters and the
//! track level) through the exact elasticities of the figures, √(eᵀ·C·e). A figure that
//! changes along a direction the fit left undetermined has no standard error from it: it is
//! undetermined, not given a small one.

use crate::operating_point::OperatingPoint;
use crate::response::IfUnstable;
use crate::sensitivity::{StudyError, StudySpec, one_at_a_time};

/// The elasticity of an rms acceleration to the track level, a factor on the PSD: the rms goes
/// as its square root.
pub const LEVEL_ELASTICITY_RMS: f64 = 0.5;

/// The elasticity of Sperling's Wz to the track level: Wz goes as the 0.3rd power of the
/// acceleration's mean square, so as the 0.15th of the level.
pub const LEVEL_ELASTICITY_WZ: f64 = 0.15;

/// A figure whose elasticity along an undetermined direction is above this fraction of the
/// elasticity's size is undetermined.
const ALONG_UNDETERMINED: f64 = 0.01;

/// One variable of a fit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variable {
    /// A parameter, by its index.
    Parameter(usize),
    /// The factor on the track spectrum's PSD.
    TrackLevel,
}

/// What a fit knows of its variables: the covariance of their natural logarithms over the
/// directions the record determines, and the directions it leaves undetermined (unit vectors
/// over the variables).
#[derive(Clone, Debug, PartialEq)]
pub struct Covariance {
    pub variables: Vec<Variable>,
    pub covariance: Vec<Vec<f64>>,
    pub undetermined: Vec<Vec<f64>>,
}

/// The relative standard errors of one output's rms acceleration and Sperling's Wz; `None`
/// where the figure changes along a direction the fit left undetermined.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spread {
    pub rms: Option<f64>,
    pub sperling_wz: Option<f64>,
}

/// The spread of every output's figures at `point` (the fitted values), from the exact
/// elasticities over `frequencies` (Hz).
pub fn propagate(
    point: &OperatingPoint,
    frequencies: &[f64],
    if_unstable: IfUnstable,
    fit: &Covariance,
) -> Result<Vec<Spread>, StudyError> {
    let parameters: Vec<usize> = fit
        .variables
        .iter()
        .filter_map(|v| match v {
            Variable::Parameter(i) => Some(*i),
            Variable::TrackLevel => None,
        })
        .collect();
    let outputs: Vec<usize> = (0..point.info().outputs.len()).collect();
    let study = one_at_a_time(
        point,
        &StudySpec {
            parameters: parameters.clone(),
            steps: Vec::new(),
            outputs: outputs.clone(),
            frequencies: frequencies.to_vec(),
            if_unstable,
        },
    )?;
    let elasticity = |variable: Variable, o: usize, wz: bool| -> f64 {
        match variable {
            Variable::TrackLevel if wz => LEVEL_ELASTICITY_WZ,
            Variable::TrackLevel => LEVEL_ELASTICITY_RMS,
            Variable::Parameter(i) => {
                let s = parameters
                    .iter()
                    .position(|&p| p == i)
                    .map(|k| &study.studies[k]);
                let e = s.and_then(|s| {
                    if wz {
                        s.elasticity_wz[o]
                    } else {
                        s.elasticity_rms[o]
                    }
                });
                e.unwrap_or(0.0)
            }
        }
    };
    let spread = |o: usize, wz: bool| {
        let e: Vec<f64> = fit
            .variables
            .iter()
            .map(|&v| elasticity(v, o, wz))
            .collect();
        let size = e.iter().map(|x| x * x).sum::<f64>().sqrt();
        let along = |u: &Vec<f64>| u.iter().zip(&e).map(|(u, e)| u * e).sum::<f64>().abs();
        if fit
            .undetermined
            .iter()
            .any(|u| along(u) > ALONG_UNDETERMINED * size)
        {
            return None;
        }
        let mut variance = 0.0;
        for (a, ea) in e.iter().enumerate() {
            for (b, eb) in e.iter().enumerate() {
                variance += ea * fit.covariance[a][b] * eb;
            }
        }
        Some(variance.max(0.0).sqrt())
    };
    Ok(outputs
        .iter()
        .map(|&o| Spread {
            rms: spread(o, false),
            sperling_wz: spread(o, true),
        })
        .collect())
}
