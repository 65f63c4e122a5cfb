//! Parameter sensitivity of the ride, as in the paper's Section 4: a one-at-a-time study that
//! moves each parameter by relative steps and repeats the ride analysis, and exact local
//! sensitivities from the symbolic derivatives of the matrices, reported as elasticities
//! (% change of a ride figure per % change of the parameter).
//!
//! The exact derivative of an output PSD S_o = Σ_e S_c(e)·|y_oe|² over the excitations e (see
//! [`crate::response`]) with y_e = Co·D⁻¹·F_e, D = K − ω²M + iωC,
//! F_e = Σ_{k∈e} w_kc·(Ku_k + iωCu_k)·e^{−iωτ_k}, is
//! ∂S_o = Σ_e ∂S_c(e)·|y_oe|² + 2·S_c(e)·Re(ȳ_oe·∂y_oe) with ∂y = ∂Co·q + Co·D⁻¹·(∂F − ∂D·q).

use std::f64::consts::PI;

use num_complex::Complex64;
use rayon::prelude::*;

use crate::bands::{SampledPsd, check_resolution, midpoints};
use crate::comfort::{sperling_index, sperling_weight};
use crate::model::{Model, ParameterError};
use crate::modes::{Mode, Stability};
use crate::response::{
    DirectSolve, FrequencyResponse, IfUnstable, InputGeometry, Method, ResponseError, Sweep,
    acceleration_factor, sweep,
};
use crate::ride::{RideError, acceleration, check_grid, with_reports};
use crate::spectra::Track;

/// Why a study could not be made.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum StudyError {
    #[error(transparent)]
    Ride(#[from] RideError),
    /// A step takes a parameter outside its range.
    #[error("step {step:+} % of {source}")]
    Step {
        step: f64,
        #[source]
        source: ParameterError,
    },
    /// The analysis at one step failed (e.g. the vehicle is unstable there).
    #[error("at step {step:+} % of {parameter}: {source}")]
    AtStep {
        parameter: &'static str,
        step: f64,
        #[source]
        source: Box<StudyError>,
    },
}

impl StudyError {
    /// The grid that was too coarse, with where ("" at the base, "at step +20 % of k: ").
    pub fn coarse_grid(&self) -> Option<(String, &crate::bands::CoarseGrid)> {
        match self {
            StudyError::Ride(RideError::Grid(grid)) => Some((String::new(), grid)),
            StudyError::AtStep {
                parameter,
                step,
                source,
            } => source
                .coarse_grid()
                .map(|(_, grid)| (format!("at step {step:+} % of {parameter}: "), grid)),
            _ => None,
        }
    }

    /// Whether the vehicle was refused for not being stable at the base or at a step.
    pub fn is_not_stable(&self) -> bool {
        match self {
            StudyError::Ride(e) => e.is_not_stable(),
            StudyError::AtStep { source, .. } => source.is_not_stable(),
            StudyError::Step { .. } => false,
        }
    }
}

impl From<ResponseError> for StudyError {
    fn from(e: ResponseError) -> StudyError {
        StudyError::Ride(RideError::Response(e))
    }
}

/// What to study.
#[derive(Clone, Debug, PartialEq)]
pub struct StudySpec {
    /// Indices of the parameters to vary (order of the model's parameters).
    pub parameters: Vec<usize>,
    /// Relative steps, e.g. −0.2 for −20 %.
    pub steps: Vec<f64>,
    /// Indices of the outputs to judge.
    pub outputs: Vec<usize>,
    /// Running speed, m/s, for a model without a running-speed parameter; a model with one runs
    /// at its parameter's value (which a step of that parameter changes).
    pub speed: f64,
    pub track: Track,
    /// Analysis frequencies, Hz, strictly increasing.
    pub frequencies: Vec<f64>,
    /// What a step (or the base) at which the vehicle is not stable does.
    pub if_unstable: IfUnstable,
}

impl StudySpec {
    fn speed_of(&self, model: &Model) -> f64 {
        let _ = self.speed;
        model.speed()
    }
}

/// The ride figures of the studied outputs at one parameter set.
#[derive(Clone, Debug, PartialEq)]
pub struct Figures {
    /// Acceleration PSD of each studied output, (m/s²)²/Hz, at the study frequencies.
    pub psd: Vec<Vec<f64>>,
    /// Acceleration PSD of each studied output at its report frequencies (empty when the model
    /// reports none for it), computed exactly there.
    pub report_psd: Vec<Vec<f64>>,
    /// rms acceleration over the study range, m/s².
    pub rms: Vec<f64>,
    pub sperling_wz: Vec<f64>,
    /// The running speed, m/s (a step of the running-speed parameter changes it).
    pub speed: f64,
    /// The mode that decides the vehicle's stability at this parameter set.
    pub least_damped: Option<Mode>,
}

/// One step of one parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    pub relative: f64,
    pub figures: Figures,
}

/// The study of one parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterStudy {
    pub parameter: usize,
    pub base_value: f64,
    pub steps: Vec<Step>,
    /// Exact elasticity of the rms acceleration of each studied output: (p/rms)·∂rms/∂p;
    /// `None` (undefined) for an output without response, rms = 0.
    pub elasticity_rms: Vec<Option<f64>>,
    /// Exact elasticity of Sperling's Wz of each studied output; `None` (undefined) for an
    /// output without response.
    pub elasticity_wz: Vec<Option<f64>>,
}

/// A whole study.
#[derive(Clone, Debug, PartialEq)]
pub struct Study {
    pub base: Figures,
    pub studies: Vec<ParameterStudy>,
}

/// The ride figures of the studied outputs of `model`, taking the responses of every subsystem
/// it leaves unchanged from `reuse`; also returns its sweep, for reuse by later calls.
fn figures(
    model: &Model,
    spec: &StudySpec,
    reuse: Option<&Sweep>,
) -> Result<(Figures, Sweep), StudyError> {
    figures_checked(model, spec, reuse, false)
}

/// [`figures`], checking the grid against its midpoints too when `refine` (for the base: one
/// extra sweep of the midpoints; the steps check the resonances only).
fn figures_checked(
    model: &Model,
    spec: &StudySpec,
    reuse: Option<&Sweep>,
    refine: bool,
) -> Result<(Figures, Sweep), StudyError> {
    let info = model.info();
    let speed = spec.speed_of(model);
    // Only the studied outputs' rows of Co, so the sweep computes nothing else.
    let mut matrices = model.matrices();
    matrices.co = matrices.co.select_rows(&spec.outputs);
    let f = &spec.frequencies;
    let (all, reports) = with_reports(info, &spec.outputs, f);
    // The base is decomposed once for the grid and, when `refine`, for its midpoints too.
    let geometry = InputGeometry::of(info, &matrices, speed, &spec.track)?;
    let (swept, at_mids) = if refine {
        let response =
            FrequencyResponse::new(info, &matrices, &geometry, Method::Auto, spec.if_unstable)
                .map_err(|e| e.named(info))?;
        let swept = response.sweep(&all).map_err(|e| e.named(info))?;
        let at_mids = match swept.stability() {
            Stability::Stable => Some(response.sweep(&midpoints(f)).map_err(|e| e.named(info))?),
            _ => None,
        };
        (swept, at_mids)
    } else {
        let swept = sweep(
            info,
            &matrices,
            &geometry,
            &all,
            Method::Auto,
            spec.if_unstable,
            reuse,
        )
        .map_err(|e| e.named(info))?;
        (swept, None)
    };
    let spectra = acceleration(&swept, &spec.track, speed)?;
    let grid = spectra.select(0..f.len());
    if let Some(at_mids) = at_mids {
        let names: Vec<&str> = spec.outputs.iter().map(|&k| info.outputs[k].name).collect();
        check_grid(
            &swept,
            &grid,
            &acceleration(&at_mids, &spec.track, speed)?,
            &names,
            false,
        )?;
    } else if swept.stability() == Stability::Stable {
        check_resolution(f, swept.resonances(), false).map_err(RideError::from)?;
    }
    let mut out = Figures {
        psd: Vec::new(),
        report_psd: Vec::new(),
        rms: Vec::new(),
        sperling_wz: Vec::new(),
        speed,
        least_damped: swept.least_damped().cloned(),
    };
    for (slot, &k) in spec.outputs.iter().enumerate() {
        let column = spectra.output(slot)[..f.len()].to_vec();
        let sampled = SampledPsd::new(f, &column).map_err(RideError::from)?;
        let (rms, wz) = (
            sampled.overall_rms(),
            sperling_index(&sampled, info.outputs[k].direction),
        );
        for (quantity, value) in [("the rms acceleration", rms), ("Sperling's Wz", wz)] {
            if !value.is_finite() {
                return Err(StudyError::Ride(RideError::NotFinite {
                    quantity: quantity.to_string(),
                    output: info.outputs[k].name,
                    value,
                }));
            }
        }
        out.rms.push(rms);
        out.sperling_wz.push(wz);
        out.psd.push(column);
        let report = reports
            .iter()
            .find(|(index, _)| info.declarations.reports[*index].output == k)
            .map(|(_, range)| spectra.output(slot)[range.clone()].to_vec());
        out.report_psd.push(report.unwrap_or_default());
    }
    Ok((out, swept))
}

/// The model with parameter `p` moved by the relative `step`.
fn stepped(model: &Model, p: usize, step: f64) -> Result<Model, StudyError> {
    let mut moved = model.clone();
    moved
        .set_index(p, model.values()[p] * (1.0 + step))
        .map_err(|source| StudyError::Step {
            step: step * 100.0,
            source,
        })?;
    Ok(moved)
}

/// The figures of every parameter at every step, `[parameter][step]`: the base (every 0 %
/// step) once, then the other steps in parallel over all cores, each reusing the base's
/// responses of the subsystems its parameter does not touch.
pub fn step_figures(
    model: &Model,
    spec: &StudySpec,
) -> Result<(Figures, Vec<Vec<Figures>>), StudyError> {
    let (base, swept) = figures_checked(model, spec, None, true)?;
    let tasks: Vec<(usize, f64)> = spec
        .parameters
        .iter()
        .flat_map(|&p| {
            spec.steps
                .iter()
                .filter(|&&s| s != 0.0)
                .map(move |&s| (p, s))
        })
        .collect();
    let results: Vec<Figures> = tasks
        .par_iter()
        .map(|&(p, step)| {
            let moved = stepped(model, p, step)?;
            figures(&moved, spec, Some(&swept))
                .map(|(figures, _)| figures)
                .map_err(|e| StudyError::AtStep {
                    parameter: model.info().parameters[p].name,
                    step: step * 100.0,
                    source: Box::new(e),
                })
        })
        .collect::<Result<_, _>>()?;
    let mut next = results.into_iter();
    let per_parameter = spec
        .parameters
        .iter()
        .map(|_| {
            spec.steps
                .iter()
                .map(|&s| {
                    if s == 0.0 {
                        base.clone()
                    } else {
                        next.next().unwrap_or_else(|| base.clone())
                    }
                })
                .collect()
        })
        .collect();
    Ok((base, per_parameter))
}

/// Runs the one-at-a-time study: [`step_figures`] plus the exact elasticities at the base values.
pub fn one_at_a_time(model: &Model, spec: &StudySpec) -> Result<Study, StudyError> {
    let (base, per_parameter) = step_figures(model, spec)?;
    // step_figures checked the base's stability as the study asks.
    let derivatives = derivatives_at_checked_base(model, spec)?;
    let mut studies = Vec::new();
    for ((index, &p), figures) in spec.parameters.iter().enumerate().zip(per_parameter) {
        let steps = spec
            .steps
            .iter()
            .zip(figures)
            .map(|(&relative, figures)| Step { relative, figures })
            .collect();
        let value = model.values()[p];
        let mut elasticity_rms = Vec::new();
        let mut elasticity_wz = Vec::new();
        for (slot, &k) in spec.outputs.iter().enumerate() {
            let g = &base.psd[slot];
            let dg = &derivatives[index][slot];
            let direction = model.info().outputs[k].direction;
            let f = &spec.frequencies;
            let weight = |i: usize| sperling_weight(direction, f[i]).powi(2);
            let (total, d_total) = (trapezoid(f, |i| g[i]), trapezoid(f, |i| dg[i]));
            let (weighted, d_weighted) = (
                trapezoid(f, |i| weight(i) * g[i]),
                trapezoid(f, |i| weight(i) * dg[i]),
            );
            // rms = √∫G: e = p·∫∂G/(2∫G); Wz ∝ (∫B²G)^0.15: e = 0.15·p·∫B²∂G/∫B²G. Neither
            // exists for an output that does not respond.
            let defined =
                |e: f64, denominator: f64| (denominator > 0.0 && e.is_finite()).then_some(e);
            elasticity_rms.push(defined(value * d_total / (2.0 * total), total));
            elasticity_wz.push(defined(0.15 * value * d_weighted / weighted, weighted));
        }
        studies.push(ParameterStudy {
            parameter: p,
            base_value: value,
            steps,
            elasticity_rms,
            elasticity_wz,
        });
    }
    Ok(Study { base, studies })
}

/// ∫ y df by the trapezoid rule, y given by sample index; the rule of [`SampledPsd`].
fn trapezoid(f: &[f64], y: impl Fn(usize) -> f64) -> f64 {
    (1..f.len())
        .map(|i| 0.5 * (y(i - 1) + y(i)) * (f[i] - f[i - 1]))
        .sum()
}

/// A non-zero entry (i, j) of ∂K/∂p, ∂M/∂p and ∂C/∂p.
struct SparseEntry {
    i: usize,
    j: usize,
    k: f64,
    m: f64,
    c: f64,
}

/// Exact ∂G_o/∂p of the acceleration PSD of each studied output for each studied parameter,
/// `[parameter][output][frequency]`, in (m/s²)²/Hz per unit of the parameter, at the model's
/// values.
pub fn psd_derivatives(model: &Model, spec: &StudySpec) -> Result<Vec<Vec<Vec<f64>>>, StudyError> {
    let info = model.info();
    // The derivatives of a response that never settles mean nothing either.
    let matrices = model.matrices();
    let geometry = InputGeometry::of(info, &matrices, spec.speed_of(model), &spec.track)?;
    FrequencyResponse::new(info, &matrices, &geometry, Method::Direct, spec.if_unstable)
        .map_err(|e| e.named(info))?;
    derivatives_at_checked_base(model, spec)
}

/// [`psd_derivatives`] of a model whose stability at the study's speed is already checked (by
/// the base figures of a study), so that it is not decomposed again.
fn derivatives_at_checked_base(
    model: &Model,
    spec: &StudySpec,
) -> Result<Vec<Vec<Vec<f64>>>, StudyError> {
    let info = model.info();
    let matrices = model.matrices();
    let speed = spec.speed_of(model);
    let geometry = InputGeometry::of(info, &matrices, speed, &spec.track)?;
    let components = geometry.components();
    let derivatives: Vec<_> = spec
        .parameters
        .iter()
        .map(|&p| {
            let (n, r, o) = (matrices.m.nrows(), matrices.ku.ncols(), matrices.co.nrows());
            model
                .derivatives(p)
                .dense(crate::model::Matrices::zeros(n, r, o))
        })
        .collect();
    // ∂V/∂p is one for the running speed itself.
    let speed_derivative = |a: usize| {
        if info.running_speed() == Some(spec.parameters[a]) {
            1.0
        } else {
            0.0
        }
    };
    let dtau: Vec<Vec<f64>> = derivatives
        .iter()
        .enumerate()
        .map(|(a, d)| geometry.delay_derivatives(&d.input_positions, speed_derivative(a)))
        .collect();
    let n = matrices.m.nrows();
    // The derivatives are sparse: keep each parameter's non-zero entries of K, M and C.
    let sparse: Vec<Vec<SparseEntry>> = derivatives
        .iter()
        .map(|der| {
            let mut entries = Vec::new();
            for i in 0..n {
                for j in 0..n {
                    let (k, m, c) = (der.k[(i, j)], der.m[(i, j)], der.c[(i, j)]);
                    if k != 0.0 || m != 0.0 || c != 0.0 {
                        entries.push(SparseEntry { i, j, k, m, c });
                    }
                }
            }
            entries
        })
        .collect();
    let temporal = spec.track.at_speed(speed).map_err(RideError::from)?;
    let o = spec.outputs.len();
    let zero = Complex64::new(0.0, 0.0);
    let per_frequency: Vec<Vec<f64>> = spec
        .frequencies
        .par_iter()
        .map_init(
            || (DirectSolve::new(&matrices, &geometry), Vec::new()),
            |(solve, rhs), &f| {
                solve.solve(f)?;
                let w = 2.0 * PI * f;
                let iw = Complex64::new(0.0, w);
                let groups = geometry.excitations();
                let columns = groups.len() * derivatives.len();
                // The right-hand sides ∂F − ∂D·q for every (parameter, excitation).
                rhs.clear();
                rhs.resize(n * columns, zero);
                for (a, der) in derivatives.iter().enumerate() {
                    for (g, excitation) in groups.iter().enumerate() {
                        let column = &mut rhs[(a * groups.len() + g) * n..][..n];
                        for &(k, weight) in &excitation.inputs {
                            let p = geometry.phase(k, f) * weight;
                            let dphase = -iw * dtau[a][k] * p;
                            for (i, value) in column.iter_mut().enumerate() {
                                let b = matrices.ku[(i, k)] + iw * matrices.cu[(i, k)];
                                let db = der.ku[(i, k)] + iw * der.cu[(i, k)];
                                *value += db * p + b * dphase;
                            }
                        }
                        for e in &sparse[a] {
                            column[e.i] -=
                                Complex64::new(e.k - w * w * e.m, w * e.c) * solve.q[g * n + e.j];
                        }
                    }
                }
                solve.lu.solve_in_place(rhs, columns);
                let factor = acceleration_factor(f);
                let mut out = vec![0.0; derivatives.len() * o];
                for (a, der) in derivatives.iter().enumerate() {
                    for (g, &component) in components.iter().enumerate() {
                        let level = temporal.psd(component, f);
                        let d_level = if speed_derivative(a) != 0.0 {
                            // The track PSD depends on the speed too; central difference of its
                            // closed form.
                            let h = 1e-6 * speed;
                            let at = |v: f64| spec.track.at_speed(v).map(|t| t.psd(component, f));
                            match (at(speed + h), at(speed - h)) {
                                (Ok(up), Ok(down)) => (up - down) / (2.0 * h),
                                _ => 0.0,
                            }
                        } else {
                            0.0
                        };
                        let q = &solve.q[g * n..(g + 1) * n];
                        let dq = &rhs[(a * groups.len() + g) * n..][..n];
                        for (slot, &out_index) in spec.outputs.iter().enumerate() {
                            let mut y = zero;
                            let mut dy = zero;
                            for i in 0..n {
                                y += matrices.co[(out_index, i)] * q[i];
                                dy += der.co[(out_index, i)] * q[i]
                                    + matrices.co[(out_index, i)] * dq[i];
                            }
                            let ds = d_level * y.norm_sqr() + 2.0 * level * (y.conj() * dy).re;
                            out[a * o + slot] += factor * ds;
                        }
                    }
                }
                Ok(out)
            },
        )
        .collect::<Result<_, ResponseError>>()?;
    Ok((0..derivatives.len())
        .map(|a| {
            (0..o)
                .map(|slot| per_frequency.iter().map(|row| row[a * o + slot]).collect())
                .collect()
        })
        .collect())
}
