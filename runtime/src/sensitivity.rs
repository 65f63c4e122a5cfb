//! Parameter sensitivity of the ride, as in the paper's Section 4: a one-at-a-time study that
//! moves each parameter by relative steps and repeats the ride analysis, and exact local
//! sensitivities from the symbolic derivatives of the matrices, reported as elasticities
//! (% change of a ride figure per % change of the parameter).
//!
//! The exact derivative of an output PSD S_o = Σ_e S_c(e)·|y_oe|² over the excitations e (see
//! [`crate::response`]) with y_e = Co·D⁻¹·F_e, D = K − ω²M + iωC,
//! F_e = Σ_{k∈e} w_kc·(Ku_k + iωCu_k)·e^{−iωτ_k}, is
//! ∂S_o = Σ_e ∂S_c(e)·|y_oe|² + 2·S_c(e)·Re(ȳ_oe·∂y_oe) with ∂y = ∂Co·q + Co·D⁻¹·(∂F − ∂D·q),
//! D⁻¹ applied in the subsystems' modal bases where every one the derivatives reach has one
//! ([`modal`]), else by a direct LU of each diagonal block of D at every frequency.

use std::f64::consts::PI;

mod modal;

use num_complex::Complex64;
use rayon::prelude::*;

use crate::bands::{SampledPsd, check_resolution, midpoints};
use crate::comfort::{sperling_index, sperling_weight};
use crate::model::{MatrixKind, Model, ParameterError, Target};
use crate::modes::{Mode, ModeError, Stability};
use crate::operating_point::OperatingPoint;
use crate::response::{
    DirectSolve, IfUnstable, Method, ResponseError, Sweep, acceleration_factor, sweep,
};
use crate::ride::{RideError, check_grid, with_reports};
use crate::system::SystemError;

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

impl From<SystemError> for StudyError {
    fn from(e: SystemError) -> StudyError {
        ResponseError::System(e).into()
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
    /// Analysis frequencies, Hz, strictly increasing.
    pub frequencies: Vec<f64>,
    /// What a step (or the base) at which the vehicle is not stable does.
    pub if_unstable: IfUnstable,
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
    /// The running speed of this parameter set, m/s (a step of the running-speed parameter
    /// changes it).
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

/// The ride figures of the studied outputs at `point`, taking the responses of every subsystem
/// it leaves unchanged from `reuse`; also returns its sweep, for reuse by later calls.
fn figures(
    point: &OperatingPoint,
    spec: &StudySpec,
    reuse: Option<&Sweep>,
) -> Result<(Figures, Sweep), StudyError> {
    figures_checked(point, spec, reuse, false)
}

/// [`figures`], checking the grid against its midpoints too when `refine` (for the base: one
/// extra sweep of the midpoints; the steps check the resonances only).
fn figures_checked(
    point: &OperatingPoint,
    spec: &StudySpec,
    reuse: Option<&Sweep>,
    refine: bool,
) -> Result<(Figures, Sweep), StudyError> {
    let info = point.info();
    let f = &spec.frequencies;
    let (all, reports) = with_reports(info, &spec.outputs, f);
    // The base is decomposed once for the grid and, when `refine`, for its midpoints too.
    let (swept, at_mids) = if refine {
        let response = point.response(Method::Auto, spec.if_unstable)?;
        let swept = response.sweep(&all)?;
        let at_mids = match swept.stability() {
            Stability::Stable => Some(response.sweep(&midpoints(f))?),
            _ => None,
        };
        (swept, at_mids)
    } else {
        let swept = sweep(point.system(), &all, Method::Auto, spec.if_unstable, reuse)?;
        (swept, None)
    };
    let spectra = point.acceleration_psd(&swept)?;
    let grid = spectra.select(0..f.len());
    if let Some(at_mids) = at_mids {
        let names: Vec<&str> = info.outputs.iter().map(|o| o.name).collect();
        let at_mids = point.acceleration_psd(&at_mids)?;
        check_grid(&swept, &grid, &at_mids, &names, false)?;
    } else if swept.stability() == Stability::Stable {
        check_resolution(f, swept.resonances(), false).map_err(RideError::from)?;
    }
    let mut out = Figures {
        psd: Vec::new(),
        report_psd: Vec::new(),
        rms: Vec::new(),
        sperling_wz: Vec::new(),
        speed: point.speed(),
        least_damped: swept.least_damped().cloned(),
    };
    for &k in &spec.outputs {
        let column = grid.output(k).to_vec();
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
            .map(|(_, range)| spectra.output(k)[range.clone()].to_vec());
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
    point: &OperatingPoint,
    spec: &StudySpec,
) -> Result<(Figures, Vec<Vec<Figures>>), StudyError> {
    let (base, swept) = figures_checked(point, spec, None, true)?;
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
    let model = point.model();
    let results: Vec<Figures> = tasks
        .par_iter()
        .map(|&(p, step)| {
            let moved = stepped(model, p, step)?;
            let at_step = || -> Result<Figures, StudyError> {
                Ok(figures(&point.with_model(moved)?, spec, Some(&swept))?.0)
            };
            at_step().map_err(|e| StudyError::AtStep {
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
pub fn one_at_a_time(point: &OperatingPoint, spec: &StudySpec) -> Result<Study, StudyError> {
    let (base, per_parameter) = step_figures(point, spec)?;
    // step_figures checked the base's stability as the study asks.
    let derivatives = derivatives_at_checked_base(point, spec)?;
    let model = point.model();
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

/// The non-zero entries of the derivatives of the matrices with respect to one parameter, as
/// the exact derivative of a response uses them: ∂D = ∂K − ω²∂M + iω∂C by entry, ∂Ku and ∂Cu
/// by entry, ∂Co by entry, and ∂x_k of every input position.
struct Sparse {
    /// (i, j, ∂K, ∂M, ∂C).
    dynamic: Vec<(usize, usize, f64, f64, f64)>,
    /// (i, input k, ∂Ku, ∂Cu).
    inputs: Vec<(usize, usize, f64, f64)>,
    /// (output o, coordinate i, ∂Co).
    outputs: Vec<(usize, usize, f64)>,
    /// ∂x_k/∂p, m per unit of p.
    positions: Vec<f64>,
}

impl Sparse {
    fn of(model: &Model, parameter: usize) -> Sparse {
        use std::collections::BTreeMap;
        let d = model.derivatives(parameter);
        let mut dynamic: BTreeMap<(usize, usize), (f64, f64, f64)> = BTreeMap::new();
        let mut inputs: BTreeMap<(usize, usize), (f64, f64)> = BTreeMap::new();
        let mut outputs = Vec::new();
        for &(target, value) in d.entries() {
            let Target::Matrix(kind, i, j) = target else {
                continue;
            };
            match kind {
                MatrixKind::K => dynamic.entry((i, j)).or_default().0 = value,
                MatrixKind::M => dynamic.entry((i, j)).or_default().1 = value,
                MatrixKind::C => dynamic.entry((i, j)).or_default().2 = value,
                MatrixKind::Ku => inputs.entry((i, j)).or_default().0 = value,
                MatrixKind::Cu => inputs.entry((i, j)).or_default().1 = value,
                MatrixKind::Co => outputs.push((i, j, value)),
                MatrixKind::StaticLoad => {}
            }
        }
        Sparse {
            dynamic: dynamic
                .into_iter()
                .map(|((i, j), (k, m, c))| (i, j, k, m, c))
                .collect(),
            inputs: inputs
                .into_iter()
                .map(|((i, k), (ku, cu))| (i, k, ku, cu))
                .collect(),
            outputs,
            positions: d.input_position_vector(model.info().inputs.len()),
        }
    }
}

/// Exact ∂G_o/∂p of the acceleration PSD of each studied output for each studied parameter,
/// `[parameter][output][frequency]`, in (m/s²)²/Hz per unit of the parameter, at `point`.
pub fn psd_derivatives(
    point: &OperatingPoint,
    spec: &StudySpec,
) -> Result<Vec<Vec<Vec<f64>>>, StudyError> {
    // The derivatives of a response that never settles mean nothing either.
    point.response(Method::Direct, spec.if_unstable)?;
    derivatives_at_checked_base(point, spec)
}

/// [`psd_derivatives`] at a point whose stability is already checked (by the base figures of a
/// study), so that it is not decomposed again. Solved in the subsystems' modal bases where every
/// subsystem the derivatives reach has one ([`modal`]), else by the direct solve of D, block by
/// block.
fn derivatives_at_checked_base(
    point: &OperatingPoint,
    spec: &StudySpec,
) -> Result<Vec<Vec<Vec<f64>>>, StudyError> {
    derivatives_by(point, spec, |sparse, dtau| {
        modal_parts(point, spec, sparse, dtau)
    })
}

/// [`derivatives_at_checked_base`], in the modal parts that `parts` gives, or directly.
fn derivatives_by(
    point: &OperatingPoint,
    spec: &StudySpec,
    parts: impl FnOnce(&[Sparse], &[Vec<f64>]) -> Result<Option<Vec<modal::ModalPart>>, StudyError>,
) -> Result<Vec<Vec<Vec<f64>>>, StudyError> {
    let info = point.info();
    let (matrices, geometry, spectrum) = (point.matrices(), point.geometry(), point.spectrum());
    let excitations = geometry.excitations();
    let sparse: Vec<Sparse> = spec
        .parameters
        .iter()
        .map(|&p| Sparse::of(point.model(), p))
        .collect();
    // ∂V/∂p is one for the running speed itself: it moves the delays and the spectrum.
    let moves_speed: Vec<bool> = spec
        .parameters
        .iter()
        .map(|&p| info.running_speed() == Some(p))
        .collect();
    let dtau: Vec<Vec<f64>> = sparse
        .iter()
        .zip(&moves_speed)
        .map(|(d, &v)| geometry.delay_derivatives(&d.positions, if v { 1.0 } else { 0.0 }))
        .collect();
    // The weight of every input in every excitation (0 where it takes none).
    let r = matrices.ku.ncols();
    let weights: Vec<Vec<f64>> = excitations
        .iter()
        .map(|e| {
            let mut w = vec![0.0; r];
            e.inputs.iter().for_each(|&(k, weight)| w[k] = weight);
            w
        })
        .collect();
    let n = matrices.m.nrows();
    let o = spec.outputs.len();
    let zero = Complex64::new(0.0, 0.0);
    let columns = excitations.len() * sparse.len();
    // The right-hand side ∂F − ∂D·q of parameter `a` and excitation `g` at ω (2πf), q the
    // coordinates' response to g.
    let rhs_column = |a: usize, g: usize, f: f64, q: &[Complex64], column: &mut [Complex64]| {
        let w = 2.0 * PI * f;
        let iw = Complex64::new(0.0, w);
        let d = &sparse[a];
        column.fill(zero);
        // F_e moves with its delays: ∂e^{−iωτ} = −iω·∂τ·e^{−iωτ}.
        for &(k, weight) in &excitations[g].inputs {
            if dtau[a][k] == 0.0 {
                continue;
            }
            let dphase = -iw * dtau[a][k] * geometry.phase(k, f) * weight;
            for (i, value) in column.iter_mut().enumerate() {
                *value += (matrices.ku[(i, k)] + iw * matrices.cu[(i, k)]) * dphase;
            }
        }
        for &(i, k, dku, dcu) in &d.inputs {
            let weight = weights[g][k];
            if weight != 0.0 {
                column[i] += Complex64::new(dku, w * dcu) * geometry.phase(k, f) * weight;
            }
        }
        for &(i, j, dk, dm, dc) in &d.dynamic {
            column[i] -= Complex64::new(dk - w * w * dm, w * dc) * q[j];
        }
    };
    // ∂S_o at f from the responses y and their derivatives dy of every (parameter, excitation)
    // and studied output, `[(a·excitations + g)·o + slot]`, into `out` (`[a·o + slot]`).
    let accumulate = |f: f64, y: &[Complex64], dy: &[Complex64], out: &mut [f64]| {
        let factor = acceleration_factor(f);
        for a in 0..sparse.len() {
            for (g, excitation) in excitations.iter().enumerate() {
                let component = excitation.component;
                let level = spectrum.psd(component, f);
                let d_level = if moves_speed[a] {
                    spectrum.speed_derivative(component, f)
                } else {
                    0.0
                };
                for slot in 0..o {
                    let (y, dy) = (y[g * o + slot], dy[(a * excitations.len() + g) * o + slot]);
                    let ds = d_level * y.norm_sqr() + 2.0 * level * (y.conj() * dy).re;
                    out[a * o + slot] += factor * ds;
                }
            }
        }
    };
    // Co·q of the studied outputs, with ∂Co·q for the derivative of parameter `a`.
    let outputs_of = |q: &[Complex64], slot: usize| -> Complex64 {
        let output = spec.outputs[slot];
        (0..n).map(|i| matrices.co[(output, i)] * q[i]).sum()
    };
    let d_outputs_of = |a: usize, q: &[Complex64], slot: usize| -> Complex64 {
        let output = spec.outputs[slot];
        sparse[a]
            .outputs
            .iter()
            .filter(|&&(row, _, _)| row == output)
            .map(|&(_, i, dco)| dco * q[i])
            .sum()
    };
    let parts = parts(&sparse, &dtau)?;
    let per_frequency: Vec<Vec<f64>> = match &parts {
        Some(parts) => spec
            .frequencies
            .par_iter()
            .map_init(
                || {
                    // Scratch of one core, reused from frequency to frequency.
                    (
                        modal::Scratch::new(parts, excitations.len()),
                        vec![zero; n * excitations.len()],
                        vec![zero; n],
                        vec![Vec::new(); excitations.len()],
                        (vec![zero; excitations.len() * o], vec![zero; columns * o]),
                    )
                },
                |(scratch, q, column, inputs, (y, dy)), &f| {
                    let omega = 2.0 * PI * f;
                    for (phased, e) in inputs.iter_mut().zip(excitations) {
                        phased.clear();
                        phased.extend(e.inputs.iter().map(|&(k, w)| (k, geometry.phase(k, f) * w)));
                    }
                    y.fill(zero);
                    dy.fill(zero);
                    modal::responses(parts, scratch, omega, inputs, y, q);
                    for a in 0..sparse.len() {
                        for g in 0..excitations.len() {
                            let q = &q[g * n..(g + 1) * n];
                            rhs_column(a, g, f, q, column);
                            let at = (a * excitations.len() + g) * o;
                            let dy = &mut dy[at..at + o];
                            modal::output_solve(parts, scratch, column, dy);
                            for (slot, value) in dy.iter_mut().enumerate() {
                                *value += d_outputs_of(a, q, slot);
                            }
                        }
                    }
                    let mut out = vec![0.0; sparse.len() * o];
                    accumulate(f, y, dy, &mut out);
                    Ok(out)
                },
            )
            .collect::<Result<_, ResponseError>>()?,
        None => {
            // D is solved in its diagonal blocks, the subsystems, at the cost of the blocks.
            let blocks: Vec<Vec<usize>> = point
                .system()
                .subsystems()
                .iter()
                .map(|s| s.coordinates.clone())
                .collect();
            spec.frequencies
                .par_iter()
                .map_init(
                    || {
                        let solve =
                            DirectSolve::blocked(matrices, geometry, blocks.clone(), columns);
                        (solve, Vec::new())
                    },
                    |(solve, rhs), &f| {
                        solve.solve(f)?;
                        // The right-hand sides ∂F − ∂D·q for every (parameter, excitation).
                        rhs.clear();
                        rhs.resize(n * columns, zero);
                        for a in 0..sparse.len() {
                            for g in 0..excitations.len() {
                                let column = &mut rhs[(a * excitations.len() + g) * n..][..n];
                                rhs_column(a, g, f, solve.coordinates(g), column);
                            }
                        }
                        solve.solve_more(rhs, columns);
                        let y: Vec<Complex64> = (0..excitations.len())
                            .flat_map(|g| {
                                let q = solve.coordinates(g);
                                (0..o).map(move |slot| outputs_of(q, slot))
                            })
                            .collect();
                        let mut dy = vec![zero; columns * o];
                        for a in 0..sparse.len() {
                            for g in 0..excitations.len() {
                                let q = solve.coordinates(g);
                                let c = a * excitations.len() + g;
                                let dq = &rhs[c * n..][..n];
                                for slot in 0..o {
                                    dy[c * o + slot] =
                                        outputs_of(dq, slot) + d_outputs_of(a, q, slot);
                                }
                            }
                        }
                        let mut out = vec![0.0; sparse.len() * o];
                        accumulate(f, &y, &dy, &mut out);
                        Ok(out)
                    },
                )
                .collect::<Result<_, ResponseError>>()?
        }
    };
    Ok((0..sparse.len())
        .map(|a| {
            (0..o)
                .map(|slot| per_frequency.iter().map(|row| row[a * o + slot]).collect())
                .collect()
        })
        .collect())
}

/// The subsystems of `point` in their modal bases, as the derivatives of the parameters of
/// `spec` use them, when every right-hand side they make lies in subsystems that have one;
/// `None` where one does not (a basis refused as ill-conditioned, or a derivative that reaches a
/// subsystem that no input drives).
fn modal_parts(
    point: &OperatingPoint,
    spec: &StudySpec,
    sparse: &[Sparse],
    dtau: &[Vec<f64>],
) -> Result<Option<Vec<modal::ModalPart>>, StudyError> {
    let response = point.response(Method::Auto, spec.if_unstable)?;
    let Some(bases) = response.modal_bases() else {
        return Ok(None);
    };
    let system = point.system();
    // The coordinates whose response the right-hand sides and ∂Co read.
    let mut read: Vec<usize> = sparse
        .iter()
        .flat_map(|d| {
            d.dynamic
                .iter()
                .map(|&(_, j, ..)| j)
                .chain(d.outputs.iter().map(|&(_, i, _)| i))
        })
        .collect();
    read.sort_unstable();
    read.dedup();
    let mut parts = Vec::new();
    for (subsystem, basis) in bases {
        let Some(index) = system
            .subsystems()
            .iter()
            .position(|s| s.coordinates == subsystem.coordinates)
        else {
            return Ok(None);
        };
        let part = modal::ModalPart::new(system, index, subsystem, basis, &spec.outputs, &read)
            .map_err(|e| RideError::Response(ResponseError::from(ModeError::from(e))))?;
        match part {
            Some(part) => parts.push(part),
            None => return Ok(None),
        }
    }
    // Every row a right-hand side may fill: those of ∂K, ∂M, ∂C, of ∂Ku, ∂Cu, and of Ku, Cu
    // where a delay moves; and every coordinate the right-hand sides and ∂Co read, whose
    // response the parts give.
    let mut covered = vec![false; point.matrices().m.nrows()];
    for part in &parts {
        part.coordinates.iter().for_each(|&i| covered[i] = true);
    }
    if read.iter().any(|&i| !covered[i]) {
        return Ok(None);
    }
    let (ku, cu) = (&point.matrices().ku, &point.matrices().cu);
    for (d, dtau) in sparse.iter().zip(dtau) {
        let mut rows: Vec<usize> = d.dynamic.iter().map(|&(i, ..)| i).collect();
        rows.extend(d.inputs.iter().map(|&(i, ..)| i));
        for (k, _) in dtau.iter().enumerate().filter(|(_, t)| **t != 0.0) {
            rows.extend((0..ku.nrows()).filter(|&i| ku[(i, k)] != 0.0 || cu[(i, k)] != 0.0));
        }
        if rows.iter().any(|&i| !covered[i]) {
            return Ok(None);
        }
    }
    Ok(Some(parts))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::tests::ONE_MASS;
    use crate::spectra::Track;

    #[test]
    fn the_modal_and_the_direct_derivatives_agree() {
        // A mass on a spring over a base: ∂G/∂m and ∂G/∂k of its acceleration PSD, and of the
        // running speed, which moves the track's spectrum, by both solves.
        let point = OperatingPoint::new(Model::new(&ONE_MASS), Track::default()).unwrap();
        let spec = StudySpec {
            parameters: vec![0, 1, 2],
            steps: Vec::new(),
            outputs: vec![0],
            frequencies: crate::bands::log_spaced(0.1, 10.0, 200).unwrap(),
            if_unstable: IfUnstable::Proceed,
        };
        // The modal bases serve here, so the two solves are two computations.
        let sparse: Vec<Sparse> = (0..3).map(|p| Sparse::of(point.model(), p)).collect();
        let dtau = vec![vec![0.0]; 3];
        assert!(
            modal_parts(&point, &spec, &sparse, &dtau)
                .unwrap()
                .is_some()
        );
        let modal = derivatives_at_checked_base(&point, &spec).unwrap();
        let direct = derivatives_by(&point, &spec, |_, _| Ok(None)).unwrap();
        for (a, (m, d)) in modal.iter().zip(&direct).enumerate() {
            let largest = d[0].iter().fold(0.0_f64, |x, v| x.max(v.abs()));
            assert!(largest > 0.0, "parameter {a}");
            for (x, y) in m[0].iter().zip(&d[0]) {
                assert!(
                    (x - y).abs() <= 1e-10 * largest,
                    "parameter {a}: {x} vs {y}"
                );
            }
        }
    }
}
