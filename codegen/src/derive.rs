//! Lagrange's equation, linearised (ride-analysis §1): from the energies and forces of a model
//! to the symbolic entries of M, C, K, Ku, Cu, the static load, the output rows and the input
//! positions. Each energy is expanded to second order in the motion by two derivatives in the
//! bookkeeping symbol ε (see [`lower`](crate::lower)); its quadratic terms are the Hessian
//! entries that the formulas below combine:
//!
//! - M_ij = ∂²T/∂q̇_i∂q̇_j
//! - C_ij = ∂²T/∂q̇_i∂q_j − ∂²T/∂q_i∂q̇_j + ∂²E_D/∂q̇_i∂q̇_j − ∂Q_i/∂q̇_j
//! - K_ij = −∂²T/∂q_i∂q_j + ∂²V_g/∂q_i∂q_j + ∂²E_p/∂q_i∂q_j + ∂²E_D/∂q̇_i∂q_j − ∂Q_i/∂q_j
//! - Ku_ir = −∂²E_p/∂q_i∂u_r − ∂²E_D/∂q̇_i∂u_r + ∂Q_i/∂u_r
//! - Cu_ir = −∂²E_D/∂q̇_i∂u̇_r + ∂Q_i/∂u̇_r
//! - F0_i = −∂T/∂q_i + ∂V_g/∂q_i + ∂E_p/∂q_i + ∂E_D/∂q̇_i − Q_i, at rest.
//!
//! Only this module and [`lower`](crate::lower) call Symbolica, always on the Symbolica thread.

use std::collections::BTreeMap;

use model_abi::Target;
use model_dsl::{EnergyKind, MatrixKind, Model};
use symbolica::atom::{Atom, AtomCore, AtomView, Symbol};

use crate::lower::{Role, Symbols, lower};
use crate::term::{Func, Number, Term};
use symbolica::coefficient::Coefficient;

/// Sparse symbolic entries of one matrix, keyed by (row, column).
pub type Entries = BTreeMap<(usize, usize), Term>;

/// A placed body's centre and, where the file gives it, its size, as expressions of the
/// parameters, m.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyGeometry {
    pub centre: [Term; 3],
    pub size: Option<[Term; 3]>,
}

/// The linear model as symbolic expressions of the parameters.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Linear {
    /// The non-zero entries of each kind of matrix; the static load is keyed by (row, 0).
    pub matrices: BTreeMap<MatrixKind, Entries>,
    pub input_positions: Vec<Term>,
    /// The position along the vehicle of each output the file places (`None` for another).
    pub output_positions: Vec<Option<Term>>,
    /// Every body's geometry, in the model's order of bodies, where the file places any body
    /// (empty where it places none).
    pub bodies: Vec<BodyGeometry>,
    /// The derivatives of every matrix with respect to each parameter, in parameter order.
    pub derivatives: Vec<Derivatives>,
}

/// Whether a term is the number zero.
fn is_zero(t: &Term) -> bool {
    matches!(t, Term::Num(r) if r.value() == 0.0)
}

impl Linear {
    /// The non-zero entries of one kind of matrix.
    pub fn matrix(&self, kind: MatrixKind) -> &Entries {
        static EMPTY: Entries = Entries::new();
        self.matrices.get(&kind).unwrap_or(&EMPTY)
    }

    /// Every entry the generated code sets, with its target: the non-zero entries of the
    /// matrices in the order of [`MatrixKind::ALL`], of the input positions, then every output
    /// position (a placed output at x = 0 included) and the bodies' non-zero centres and sizes.
    pub fn entries(&self) -> impl Iterator<Item = (Target, &Term)> {
        let matrices = MatrixKind::ALL.into_iter().flat_map(|kind| {
            self.matrix(kind)
                .iter()
                .map(move |(&(i, j), t)| (Target::Matrix(kind, i, j), t))
        });
        let inputs = self
            .input_positions
            .iter()
            .enumerate()
            .filter(|(_, t)| !is_zero(t))
            .map(|(k, t)| (Target::InputPosition(k), t));
        let outputs = self
            .output_positions
            .iter()
            .enumerate()
            .filter_map(|(k, t)| Some((Target::OutputPosition(k), t.as_ref()?)));
        let bodies = self.bodies.iter().enumerate().flat_map(|(b, g)| {
            let centre = g
                .centre
                .iter()
                .enumerate()
                .map(move |(axis, t)| (Target::BodyCentre(b, axis), t));
            let size = g
                .size
                .iter()
                .flatten()
                .enumerate()
                .map(move |(axis, t)| (Target::BodySize(b, axis), t));
            centre.chain(size).filter(|(_, t)| !is_zero(t))
        });
        matrices.chain(inputs).chain(outputs).chain(bodies)
    }

    /// Whether no entry is set.
    pub fn is_empty(&self) -> bool {
        self.entries().next().is_none()
    }
}

/// ∂/∂p of the matrices (all but the static load), the output rows and the input positions for
/// one parameter p; only non-zero entries are present. (No analysis differentiates the places
/// of outputs and bodies.)
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Derivatives {
    pub matrices: BTreeMap<MatrixKind, Entries>,
    /// Keyed by (input, 0).
    pub input_positions: Entries,
}

impl Derivatives {
    pub fn is_empty(&self) -> bool {
        self.matrices.values().all(BTreeMap::is_empty) && self.input_positions.is_empty()
    }

    /// Every non-zero entry with its target, as [`Linear::entries`] lists them.
    pub fn entries(&self) -> impl Iterator<Item = (Target, &Term)> {
        let matrices = self.matrices.iter().flat_map(|(&kind, e)| {
            e.iter()
                .map(move |(&(i, j), t)| (Target::Matrix(kind, i, j), t))
        });
        let positions = self
            .input_positions
            .iter()
            .map(|(&(k, _), t)| (Target::InputPosition(k), t));
        matrices.chain(positions)
    }
}

/// Contributions to each entry, summed and simplified at the end.
#[derive(Default)]
struct Accumulator(BTreeMap<(MatrixKind, usize, usize), Vec<Atom>>);

impl Accumulator {
    fn add(&mut self, matrix: MatrixKind, i: usize, j: usize, value: Atom) {
        self.0.entry((matrix, i, j)).or_default().push(value);
    }
}

/// Derives the linear matrices of `model`. Must run on the Symbolica thread.
pub fn derive(model: &Model) -> Result<Linear, String> {
    let s = Symbols::new(model);
    let mut acc = Accumulator::default();
    for energy in &model.energies {
        let e = lower(&energy.value, &s);
        let d1 = e.derivative(s.eps);
        let d2 = d1.derivative(s.eps);
        let linear = at_rest(&d1, &s).expand();
        let quadratic = (at_rest(&d2, &s) / Atom::num(2)).expand();
        for (vars, coefficient) in monomials(&linear)? {
            let [a] = vars[..] else {
                return Err(format!("a linear term of degree {}", vars.len()));
            };
            match (energy.kind, a) {
                (EnergyKind::Kinetic, Role::Q(i)) => {
                    acc.add(MatrixKind::StaticLoad, i, 0, -coefficient)
                }
                (EnergyKind::Gravity | EnergyKind::Spring, Role::Q(i))
                | (EnergyKind::Dissipation, Role::V(i)) => {
                    acc.add(MatrixKind::StaticLoad, i, 0, coefficient)
                }
                _ => {}
            }
        }
        for (vars, coefficient) in monomials(&quadratic)? {
            let [a, b] = vars[..] else {
                return Err(format!("a quadratic term of degree {}", vars.len()));
            };
            // The Hessian of c·a·b is c off the diagonal (both ways) and 2c on it.
            let pairs = if a == b {
                vec![(a, a, coefficient * Atom::num(2))]
            } else {
                vec![(a, b, coefficient.clone()), (b, a, coefficient)]
            };
            for (x, y, h) in pairs {
                let (matrix, i, j, negate) = match (energy.kind, x, y) {
                    (EnergyKind::Kinetic, Role::V(i), Role::V(j)) => (MatrixKind::M, i, j, false),
                    (EnergyKind::Kinetic, Role::V(i), Role::Q(j)) => (MatrixKind::C, i, j, false),
                    (EnergyKind::Kinetic, Role::Q(i), Role::V(j)) => (MatrixKind::C, i, j, true),
                    (EnergyKind::Kinetic, Role::Q(i), Role::Q(j)) => (MatrixKind::K, i, j, true),
                    (EnergyKind::Gravity | EnergyKind::Spring, Role::Q(i), Role::Q(j)) => {
                        (MatrixKind::K, i, j, false)
                    }
                    (EnergyKind::Spring, Role::Q(i), Role::U(j)) => (MatrixKind::Ku, i, j, true),
                    (EnergyKind::Dissipation, Role::V(i), Role::V(j)) => {
                        (MatrixKind::C, i, j, false)
                    }
                    // ∂E_D/∂q̇_i of a velocity–displacement term is a force ∝ q_j (a damper
                    // across a moving point), of a velocity–input term one ∝ u_r.
                    (EnergyKind::Dissipation, Role::V(i), Role::Q(j)) => {
                        (MatrixKind::K, i, j, false)
                    }
                    (EnergyKind::Dissipation, Role::V(i), Role::U(j)) => {
                        (MatrixKind::Ku, i, j, true)
                    }
                    (EnergyKind::Dissipation, Role::V(i), Role::W(j)) => {
                        (MatrixKind::Cu, i, j, true)
                    }
                    _ => continue,
                };
                acc.add(matrix, i, j, if negate { -h } else { h });
            }
        }
    }
    for force in &model.forces {
        let i = force.coord;
        let e = lower(&force.value, &s);
        acc.add(MatrixKind::StaticLoad, i, 0, -at_rest(&e, &s));
        let linear = at_rest(&e.derivative(s.eps), &s).expand();
        for (vars, coefficient) in monomials(&linear)? {
            let [a] = vars[..] else {
                return Err(format!("a linear force term of degree {}", vars.len()));
            };
            match a {
                Role::Q(j) => acc.add(MatrixKind::K, i, j, -coefficient),
                Role::V(j) => acc.add(MatrixKind::C, i, j, -coefficient),
                Role::U(j) => acc.add(MatrixKind::Ku, i, j, coefficient),
                Role::W(j) => acc.add(MatrixKind::Cu, i, j, coefficient),
                Role::Eps | Role::Param(_) => {}
            }
        }
    }
    for (o, output) in model.outputs.iter().enumerate() {
        let e = lower(&output.value, &s);
        let linear = at_rest(&e.derivative(s.eps), &s).expand();
        for (vars, coefficient) in monomials(&linear)? {
            if let [Role::Q(j)] = vars[..] {
                acc.add(MatrixKind::Co, o, j, coefficient);
            }
        }
    }
    let mut derivatives = vec![Derivatives::default(); model.params.len()];
    let mut input_positions = Vec::new();
    for (r, input) in model.inputs.iter().enumerate() {
        let e = lower(&input.position, &s).expand();
        input_positions.push(to_term(e.as_view())?.canonical());
        for (index, d) in parameter_derivatives(&e, &s)? {
            derivatives[index].input_positions.insert((r, 0), d);
        }
    }
    // The places of outputs and bodies: expressions of the parameters alone (the language
    // refuses a coordinate in them), evaluated at the run's values.
    let place = |e: &model_dsl::Expr| -> Result<Term, String> {
        Ok(to_term(lower(e, &s).expand().as_view())?.canonical())
    };
    let output_positions = model
        .outputs
        .iter()
        .map(|o| o.position.as_ref().map(place).transpose())
        .collect::<Result<Vec<_>, _>>()?;
    let mut bodies = Vec::new();
    if model.bodies.iter().any(|b| b.at.is_some()) {
        for body in &model.bodies {
            let three = |e: &[model_dsl::Expr; 3]| -> Result<[Term; 3], String> {
                Ok([place(&e[0])?, place(&e[1])?, place(&e[2])?])
            };
            let zero = || Term::Num(Number::integer(0));
            bodies.push(BodyGeometry {
                centre: match &body.at {
                    Some(at) => three(at)?,
                    None => [zero(), zero(), zero()],
                },
                size: body.size.as_ref().map(three).transpose()?,
            });
        }
    }
    let mut linear = Linear {
        input_positions,
        output_positions,
        bodies,
        derivatives,
        ..Linear::default()
    };
    for ((matrix, i, j), parts) in acc.0 {
        let sum = Atom::add_many(parts.iter()).expand();
        if sum.is_zero() {
            continue;
        }
        let term = to_term(sum.as_view())?.canonical();
        if matrix != MatrixKind::StaticLoad {
            for (index, d) in parameter_derivatives(&sum, &s)? {
                let set = &mut linear.derivatives[index];
                set.matrices.entry(matrix).or_default().insert((i, j), d);
            }
        }
        linear
            .matrices
            .entry(matrix)
            .or_default()
            .insert((i, j), term);
    }
    Ok(linear)
}

/// The non-zero derivatives of an entry with respect to the parameters it contains.
fn parameter_derivatives(a: &Atom, s: &Symbols) -> Result<Vec<(usize, Term)>, String> {
    let mut out = Vec::new();
    for (index, &p) in s.params.iter().enumerate() {
        if !a.contains_symbol(p) {
            continue;
        }
        let d = a.derivative(p).expand();
        if !d.is_zero() {
            out.push((index, to_term(d.as_view())?.canonical()));
        }
    }
    Ok(out)
}

/// The expression at rest: ε set to zero.
fn at_rest(a: &Atom, s: &Symbols) -> Atom {
    a.replace(Atom::var(s.eps)).with(Atom::num(0))
}

/// Splits an expanded polynomial in the state variables into (state factors, coefficient).
fn monomials(a: &Atom) -> Result<Vec<(Vec<Role>, Atom)>, String> {
    if a.is_zero() {
        return Ok(Vec::new());
    }
    let terms: Vec<AtomView<'_>> = match a.as_view() {
        AtomView::Add(add) => add.iter().collect(),
        other => vec![other],
    };
    let mut out = Vec::new();
    for t in terms {
        let factors: Vec<AtomView<'_>> = match t {
            AtomView::Mul(mul) => mul.iter().collect(),
            other => vec![other],
        };
        let mut vars = Vec::new();
        let mut coefficient = Vec::new();
        for f in factors {
            match state_power(f) {
                Some((role, power)) => vars.extend(std::iter::repeat_n(role, power)),
                None => coefficient.push(f.to_owned()),
            }
        }
        vars.sort();
        let coefficient = if coefficient.is_empty() {
            Atom::num(1)
        } else {
            Atom::mul_many(coefficient.iter())
        };
        if contains_state(coefficient.as_view()) {
            return Err(format!(
                "the motion remains inside a coefficient: {}",
                coefficient.to_plain_string()
            ));
        }
        out.push((vars, coefficient));
    }
    Ok(out)
}

/// `x` or `x^n` for a state variable x and a positive integer n.
fn state_power(f: AtomView<'_>) -> Option<(Role, usize)> {
    let state = |v: AtomView<'_>| match v {
        AtomView::Var(var) => match Symbols::role(var.get_symbol()) {
            Some(r @ (Role::Q(_) | Role::V(_) | Role::U(_) | Role::W(_))) => Some(r),
            _ => None,
        },
        _ => None,
    };
    match f {
        AtomView::Var(_) => state(f).map(|r| (r, 1)),
        AtomView::Pow(p) => {
            let (base, exp) = p.get_base_exp();
            let role = state(base)?;
            let n = usize::try_from(number(exp).ok()?.as_i32()?).ok()?;
            Some((role, n))
        }
        _ => None,
    }
}

fn contains_state(v: AtomView<'_>) -> bool {
    match v {
        AtomView::Num(_) => false,
        AtomView::Var(var) => {
            !is_euler(var.get_symbol())
                && !matches!(Symbols::role(var.get_symbol()), Some(Role::Param(_)))
        }
        AtomView::Fun(f) => f.iter().any(contains_state),
        AtomView::Pow(p) => {
            let (b, e) = p.get_base_exp();
            contains_state(b) || contains_state(e)
        }
        AtomView::Mul(m) => m.iter().any(contains_state),
        AtomView::Add(a) => a.iter().any(contains_state),
    }
}

/// Whether `symbol` is Euler's number, the base in which Symbolica writes `exp(x)` as `𝑒^x`.
fn is_euler(symbol: Symbol) -> bool {
    symbol.get_stripped_name() == "𝑒"
}

/// Converts a Symbolica expression of the parameters to a [`Term`].
fn to_term(v: AtomView<'_>) -> Result<Term, String> {
    Ok(match v {
        AtomView::Num(_) => Term::Num(number(v)?),
        AtomView::Var(var) if is_euler(var.get_symbol()) => {
            Term::Fun(Func::Exp, Box::new(Term::Num(Number::integer(1))))
        }
        AtomView::Pow(p) if matches!(p.get_base_exp().0, AtomView::Var(b) if is_euler(b.get_symbol())) => {
            Term::Fun(Func::Exp, Box::new(to_term(p.get_base_exp().1)?))
        }
        AtomView::Var(var) => match Symbols::role(var.get_symbol()) {
            Some(Role::Param(i)) => Term::Param(i),
            _ => {
                return Err(format!(
                    "unexpected symbol {} in an entry",
                    v.to_plain_string()
                ));
            }
        },
        AtomView::Fun(f) => {
            let func = match f.get_symbol().get_stripped_name() {
                "sin" => Func::Sin,
                "cos" => Func::Cos,
                "exp" => Func::Exp,
                "log" => Func::Log,
                other => return Err(format!("unexpected function {other} in an entry")),
            };
            if f.get_nargs() != 1 {
                return Err(format!("{} takes one argument", func.name()));
            }
            Term::Fun(func, Box::new(to_term(f.get(0))?))
        }
        AtomView::Pow(p) => {
            let (b, e) = p.get_base_exp();
            Term::Pow(Box::new(to_term(b)?), Box::new(to_term(e)?))
        }
        AtomView::Mul(m) => Term::Mul(m.iter().map(to_term).collect::<Result<_, _>>()?),
        AtomView::Add(a) => Term::Add(a.iter().map(to_term).collect::<Result<_, _>>()?),
    })
}

/// The exact real rational of a Symbolica number, read through its coefficient.
fn number(v: AtomView<'_>) -> Result<Number, String> {
    let AtomView::Num(n) = v else {
        return Err(format!("{} is not a number", v.to_plain_string()));
    };
    match n.get_coeff_view().normalize() {
        Coefficient::Complex(c) if c.im.is_zero() => Ok(Number::new(c.re)),
        Coefficient::Complex(_) => Err(format!("the complex number {}", v.to_plain_string())),
        Coefficient::Indeterminate => Err("an indeterminate number (such as 0/0)".to_string()),
        Coefficient::Infinity(_) => Err("an infinite number (such as 1/0)".to_string()),
        _ => Err(format!(
            "the number {}, which is not rational",
            v.to_plain_string()
        )),
    }
}
