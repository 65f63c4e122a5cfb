// @generated from models/one_dof.lag by railride's codegen — do not edit
use runtime::{
    CoordinateInfo, Definition, Derivatives, Direction, InputInfo, Interval, Matrices,
    MatrixKind, ModelInfo, Motion, OutputInfo, ParameterInfo, SymbolicEntry,
};
/// The model as the runtime's `Model` uses it: metadata, matrices and their derivatives.
pub static DEFINITION: Definition = Definition {
    info: ModelInfo {
        name: "one_dof",
        description: "Mass on a spring and damper over a moving base",
        coordinates: &[
            CoordinateInfo {
                name: "z",
                description: "vertical displacement of the mass",
                body: "mass",
                motion: Motion::Vertical,
            },
        ],
        inputs: &[
            InputInfo {
                name: "z_b",
                description: "vertical displacement of the base",
                direction: Direction::Vertical,
            },
        ],
        outputs: &[
            OutputInfo {
                name: "mass_vertical",
                description: "vertical displacement of the mass",
                direction: Direction::Vertical,
            },
        ],
        parameters: &[
            ParameterInfo {
                name: "m",
                default: 100.0,
                unit: "kg",
                written: "100 kg",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "mass",
                source: "validation model",
            },
            ParameterInfo {
                name: "k",
                default: 10000.0,
                unit: "N/m",
                written: "10 kN/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "spring stiffness",
                source: "validation model",
            },
            ParameterInfo {
                name: "c",
                default: 200.0,
                unit: "N*s/m",
                written: "200 N*s/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "damping coefficient",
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
                expression: "m",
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
                expression: "k",
            },
            SymbolicEntry {
                matrix: MatrixKind::Ku,
                row: 0,
                col: 0,
                expression: "k",
            },
            SymbolicEntry {
                matrix: MatrixKind::Cu,
                row: 0,
                col: 0,
                expression: "c",
            },
            SymbolicEntry {
                matrix: MatrixKind::StaticLoad,
                row: 0,
                col: 0,
                expression: "m*g",
            },
            SymbolicEntry {
                matrix: MatrixKind::Co,
                row: 0,
                col: 0,
                expression: "1",
            },
        ],
    },
    matrices: |values| matrices(&Params::from_values(values)),
    derivatives: |values, index| derivatives(&Params::from_values(values), index),
};
/// Parameter values in SI units; `Default` holds the values of the model file.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    /// mass, kg (model file: 100 kg; validation model)
    pub m: f64,
    /// spring stiffness, N/m (model file: 10 kN/m; validation model)
    pub k: f64,
    /// damping coefficient, N*s/m (model file: 200 N*s/m; validation model)
    pub c: f64,
    /// gravitational acceleration, m/s^2 (model file: 9.81 m/s^2; standard gravity)
    pub g: f64,
}
impl Default for Params {
    fn default() -> Params {
        Params {
            m: 100.0,
            k: 10000.0,
            c: 200.0,
            g: 9.81,
        }
    }
}
impl Params {
    /// The values in the order of the model's parameters, as `runtime::Model` takes them.
    pub fn values(&self) -> Vec<f64> {
        vec![self.m, self.k, self.c, self.g]
    }
    /// The parameters from one value per parameter, in the model's order.
    fn from_values(values: &[f64]) -> Params {
        Params {
            m: values[0],
            k: values[1],
            c: values[2],
            g: values[3],
        }
    }
}
/// M, C, K, Ku, Cu, the static load, Co and the input positions at `p`.
pub fn matrices(p: &Params) -> Matrices {
    let mut out = Matrices::zeros(1, 1, 1);
    out.m[(0, 0)] = p.m;
    out.c[(0, 0)] = p.c;
    out.k[(0, 0)] = p.k;
    out.ku[(0, 0)] = p.k;
    out.cu[(0, 0)] = p.c;
    out.static_load[0] = p.m * p.g;
    out.co[(0, 0)] = 1.0;
    out
}
/// ∂M/∂p, ∂C/∂p, ∂K/∂p, ∂Ku/∂p, ∂Cu/∂p, ∂Co/∂p and ∂(input positions)/∂p at `p` for
/// the parameter of the given index (the model's order), derived symbolically.
pub fn derivatives(_p: &Params, index: usize) -> Derivatives {
    let mut d = Derivatives::zeros(1, 1, 1);
    match index {
        0 => {
            d.m[(0, 0)] = 1.0;
        }
        1 => {
            d.k[(0, 0)] = 1.0;
            d.ku[(0, 0)] = 1.0;
        }
        2 => {
            d.c[(0, 0)] = 1.0;
            d.cu[(0, 0)] = 1.0;
        }
        _ => {}
    }
    d
}
