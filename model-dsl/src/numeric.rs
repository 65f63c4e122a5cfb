//! The linear matrices of a model computed numerically, without computer algebra: every energy
//! and force is evaluated from the resolved expressions with hyper-dual numbers, which give
//! exact second derivatives at rest. It implements the same definitions as the generator
//! (ride-analysis §1) by an independent route, so the two can check each other.

use std::collections::BTreeSet;

use crate::ast::EnergyKind;
use crate::eval::{Dual, Scalar, State, eval};
use crate::model::{Expr, Model};

/// Which block of the state vector a variable belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Var {
    Q(usize),
    V(usize),
    U(usize),
    W(usize),
}

/// M, C, K, Ku, Cu, static load, output rows and input positions, as nested vectors.
#[derive(Clone, Debug, PartialEq)]
pub struct Linearised {
    pub m: Vec<Vec<f64>>,
    pub c: Vec<Vec<f64>>,
    pub k: Vec<Vec<f64>>,
    pub ku: Vec<Vec<f64>>,
    pub cu: Vec<Vec<f64>>,
    pub static_load: Vec<f64>,
    pub co: Vec<Vec<f64>>,
    pub input_positions: Vec<f64>,
}

/// Linearises `model` about rest at the parameter values `params` (SI, in model order):
/// M_ij = ∂²T/∂q̇_i∂q̇_j, C_ij = ∂²T/∂q̇_i∂q_j − ∂²T/∂q_i∂q̇_j + ∂²E_D/∂q̇_i∂q̇_j − ∂Q_i/∂q̇_j,
/// K_ij = −∂²T/∂q_i∂q_j + ∂²(V_g + E_p)/∂q_i∂q_j − ∂Q_i/∂q_j, Ku_ir = −∂²E_p/∂q_i∂u_r + ∂Q_i/∂u_r,
/// Cu_ir = −∂²E_D/∂q̇_i∂u̇_r + ∂Q_i/∂u̇_r, all at q = q̇ = u = u̇ = 0.
pub fn linearise(model: &Model, params: &[f64]) -> Linearised {
    let n = model.coords.len();
    let r = model.inputs.len();
    let zeros = |rows: usize, cols: usize| vec![vec![0.0; cols]; rows];
    let mut out = Linearised {
        m: zeros(n, n),
        c: zeros(n, n),
        k: zeros(n, n),
        ku: zeros(n, r),
        cu: zeros(n, r),
        static_load: vec![0.0; n],
        co: zeros(model.outputs.len(), n),
        input_positions: Vec::new(),
    };
    for energy in &model.energies {
        let vars = dependencies(&energy.value);
        let e = &energy.value;
        for &a in &vars {
            // Static load: first derivatives at rest.
            let g = gradient(e, params, n, r, a);
            match (energy.kind, a) {
                (EnergyKind::Kinetic, Var::Q(i)) => out.static_load[i] -= g,
                (EnergyKind::Gravity | EnergyKind::Spring, Var::Q(i)) => out.static_load[i] += g,
                (EnergyKind::Dissipation, Var::V(i)) => out.static_load[i] += g,
                _ => {}
            }
            for &b in &vars {
                let (target, i, j, sign) = match (energy.kind, a, b) {
                    (EnergyKind::Kinetic, Var::V(i), Var::V(j)) => (&mut out.m, i, j, 1.0),
                    (EnergyKind::Kinetic, Var::V(i), Var::Q(j)) => (&mut out.c, i, j, 1.0),
                    (EnergyKind::Kinetic, Var::Q(i), Var::V(j)) => (&mut out.c, i, j, -1.0),
                    (EnergyKind::Kinetic, Var::Q(i), Var::Q(j)) => (&mut out.k, i, j, -1.0),
                    (EnergyKind::Gravity | EnergyKind::Spring, Var::Q(i), Var::Q(j)) => {
                        (&mut out.k, i, j, 1.0)
                    }
                    (EnergyKind::Spring, Var::Q(i), Var::U(j)) => (&mut out.ku, i, j, -1.0),
                    (EnergyKind::Dissipation, Var::V(i), Var::V(j)) => (&mut out.c, i, j, 1.0),
                    (EnergyKind::Dissipation, Var::V(i), Var::Q(j)) => (&mut out.k, i, j, 1.0),
                    (EnergyKind::Dissipation, Var::V(i), Var::U(j)) => (&mut out.ku, i, j, -1.0),
                    (EnergyKind::Dissipation, Var::V(i), Var::W(j)) => (&mut out.cu, i, j, -1.0),
                    _ => continue,
                };
                target[i][j] += sign * hessian(e, params, n, r, a, b);
            }
        }
    }
    for force in &model.forces {
        let i = force.coord;
        out.static_load[i] -= eval_owned(&force.value, &at_rest(params, n, r));
        for a in dependencies(&force.value) {
            let g = gradient(&force.value, params, n, r, a);
            match a {
                Var::Q(j) => out.k[i][j] -= g,
                Var::V(j) => out.c[i][j] -= g,
                Var::U(j) => out.ku[i][j] += g,
                Var::W(j) => out.cu[i][j] += g,
            }
        }
    }
    for (o, output) in model.outputs.iter().enumerate() {
        for a in dependencies(&output.value) {
            if let Var::Q(j) = a {
                out.co[o][j] = gradient(&output.value, params, n, r, a);
            }
        }
    }
    out.input_positions = model
        .inputs
        .iter()
        .map(|input| eval_owned(&input.position, &at_rest(params, n, r)))
        .collect();
    out
}

/// The state variables an expression depends on; `der(e)` depends on e's displacements and rates.
fn dependencies(e: &Expr) -> BTreeSet<Var> {
    let mut vars = BTreeSet::new();
    collect(e, false, &mut vars);
    vars
}

fn collect(e: &Expr, in_der: bool, vars: &mut BTreeSet<Var>) {
    match e {
        Expr::Coord(i) => {
            vars.insert(Var::Q(*i));
            if in_der {
                vars.insert(Var::V(*i));
            }
        }
        Expr::Input(i) => {
            vars.insert(Var::U(*i));
            if in_der {
                vars.insert(Var::W(*i));
            }
        }
        Expr::Number(_) | Expr::Param(_) => {}
        Expr::Der(a) => collect(a, true, vars),
        Expr::Neg(a) | Expr::Call(_, a) => collect(a, in_der, vars),
        Expr::Add(a, b) | Expr::Sub(a, b) | Expr::Mul(a, b) | Expr::Div(a, b) | Expr::Pow(a, b) => {
            collect(a, in_der, vars);
            collect(b, in_der, vars);
        }
    }
}

fn at_rest(params: &[f64], n: usize, r: usize) -> OwnedState<f64> {
    OwnedState::new(params.to_vec(), n, r, 0.0)
}

/// Owned storage for a [`State`].
struct OwnedState<N> {
    params: Vec<N>,
    q: Vec<N>,
    v: Vec<N>,
    u: Vec<N>,
    w: Vec<N>,
}

impl<N: Scalar> OwnedState<N> {
    fn new(params: Vec<N>, n: usize, r: usize, zero: N) -> OwnedState<N> {
        OwnedState {
            params,
            q: vec![zero.clone(); n],
            v: vec![zero.clone(); n],
            u: vec![zero.clone(); r],
            w: vec![zero; r],
        }
    }

    fn slot(&mut self, var: Var) -> &mut N {
        match var {
            Var::Q(i) => &mut self.q[i],
            Var::V(i) => &mut self.v[i],
            Var::U(i) => &mut self.u[i],
            Var::W(i) => &mut self.w[i],
        }
    }
}

fn view<N>(s: &OwnedState<N>) -> State<'_, N> {
    State {
        params: &s.params,
        q: &s.q,
        v: &s.v,
        u: &s.u,
        w: &s.w,
    }
}

fn eval_owned<N: Scalar>(e: &Expr, s: &OwnedState<N>) -> N {
    eval(e, &view(s))
}

/// ∂e/∂a at rest, by one dual-number evaluation.
fn gradient(e: &Expr, params: &[f64], n: usize, r: usize, a: Var) -> f64 {
    let p = params.iter().map(|&x| Dual::fixed(x)).collect();
    let mut s = OwnedState::new(p, n, r, Dual::fixed(0.0));
    *s.slot(a) = Dual::new(0.0, 1.0);
    eval_owned(e, &s).eps
}

/// ∂²e/∂a∂b at rest, by one hyper-dual evaluation.
fn hessian(e: &Expr, params: &[f64], n: usize, r: usize, a: Var, b: Var) -> f64 {
    type H = Dual<Dual<f64>>;
    let p = params.iter().map(|&x| H::fixed(Dual::fixed(x))).collect();
    let mut s = OwnedState::new(p, n, r, H::fixed(Dual::fixed(0.0)));
    let ea = Dual::new(Dual::new(0.0, 1.0), Dual::fixed(0.0));
    let eb = Dual::new(Dual::fixed(0.0), Dual::new(1.0, 0.0));
    if a == b {
        *s.slot(a) = ea + eb;
    } else {
        *s.slot(a) = ea;
        *s.slot(b) = eb;
    }
    eval_owned(e, &s).eps.eps
}
