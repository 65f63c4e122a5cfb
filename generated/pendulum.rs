// @generated from models/pendulum.lag by railride's codegen — do not edit
use runtime::{
    CoordinateInfo, Definition, Derivatives, Direction, Interval, Matrices, MatrixKind,
    ModelInfo, Motion, OutputInfo, ParameterInfo, SymbolicEntry,
};
/// The model as the runtime's `Model` uses it: metadata, matrices and their derivatives.
pub static DEFINITION: Definition = Definition {
    info: ModelInfo {
        name: "pendulum",
        description: "Pendulum under gravity",
        coordinates: &[
            CoordinateInfo {
                name: "th",
                description: "angle from the vertical",
                body: "pendulum bob",
                motion: Motion::Roll,
            },
        ],
        inputs: &[],
        outputs: &[
            OutputInfo {
                name: "bob_lateral",
                description: "lateral displacement of the bob",
                direction: Direction::Lateral,
            },
        ],
        parameters: &[
            ParameterInfo {
                name: "m",
                default: 2.0,
                unit: "kg",
                written: "2 kg",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "bob mass",
                source: "validation model",
            },
            ParameterInfo {
                name: "l",
                default: 0.5,
                unit: "m",
                written: "0.5 m",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "pendulum length",
                source: "validation model",
            },
            ParameterInfo {
                name: "c",
                default: 0.05,
                unit: "N*m*s",
                written: "0.05 N*m*s",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "rotational damping at the pivot",
                source: "validation model",
            },
            ParameterInfo {
                name: "g",
                default: 9.81,
                unit: "m/s^2",
                written: "9.81 m/s^2",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "gravitational acceleration",
                source: "standard gravity",
            },
        ],
        running_speed: None,
        groups: &[],
        places: &[],
        reports: &[],
        symbolic: &[
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 0,
                col: 0,
                expression: "m*l^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 0,
                col: 0,
                expression: "c",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 0,
                col: 0,
                expression: "m*l*g",
            },
            SymbolicEntry {
                matrix: MatrixKind::Co,
                row: 0,
                col: 0,
                expression: "l",
            },
        ],
    },
    matrices: |values| matrices(&Params::from_values(values)),
    derivatives: |values, index| derivatives(&Params::from_values(values), index),
};
/// Parameter values in SI units; `Default` holds the values of the model file.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    /// bob mass, kg (model file: 2 kg; validation model)
    pub m: f64,
    /// pendulum length, m (model file: 0.5 m; validation model)
    pub l: f64,
    /// rotational damping at the pivot, N*m*s (model file: 0.05 N*m*s; validation model)
    pub c: f64,
    /// gravitational acceleration, m/s^2 (model file: 9.81 m/s^2; standard gravity)
    pub g: f64,
}
impl Default for Params {
    fn default() -> Params {
        Params {
            m: 2.0,
            l: 0.5,
            c: 0.05,
            g: 9.81,
        }
    }
}
impl Params {
    /// The values in the order of the model's parameters, as `runtime::Model` takes them.
    pub fn values(&self) -> Vec<f64> {
        vec![self.m, self.l, self.c, self.g]
    }
    /// The parameters from one value per parameter, in the model's order.
    fn from_values(values: &[f64]) -> Params {
        Params {
            m: values[0],
            l: values[1],
            c: values[2],
            g: values[3],
        }
    }
}
/// M, C, K, Ku, Cu, the static load, Co and the input positions at `p`.
pub fn matrices(p: &Params) -> Matrices {
    let mut out = Matrices::zeros(1, 0, 1);
    out.m[(0, 0)] = p.m * f64::powi(p.l, 2);
    out.c[(0, 0)] = p.c;
    out.k[(0, 0)] = p.m * p.l * p.g;
    out.co[(0, 0)] = p.l;
    out
}
/// ∂M/∂p, ∂C/∂p, ∂K/∂p, ∂Ku/∂p, ∂Cu/∂p, ∂Co/∂p and ∂(input positions)/∂p at `p` for
/// the parameter of the given index (the model's order), derived symbolically.
pub fn derivatives(p: &Params, index: usize) -> Derivatives {
    let mut d = Derivatives::zeros(1, 0, 1);
    match index {
        0 => {
            d.m[(0, 0)] = f64::powi(p.l, 2);
            d.k[(0, 0)] = p.l * p.g;
        }
        1 => {
            d.m[(0, 0)] = 2.0 * p.m * p.l;
            d.k[(0, 0)] = p.m * p.g;
            d.co[(0, 0)] = 1.0;
        }
        2 => {
            d.c[(0, 0)] = 1.0;
        }
        3 => {
            d.k[(0, 0)] = p.m * p.l;
        }
        _ => {}
    }
    d
}
