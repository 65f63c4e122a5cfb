// @generated from models/quarter_car.lag by railride's codegen — do not edit
use runtime::{
    CoordinateInfo, Definition, Derivatives, Direction, InputInfo, Interval, Matrices,
    MatrixKind, ModelInfo, Motion, OutputInfo, ParameterInfo, SymbolicEntry,
};
/// The model as the runtime's `Model` uses it: metadata, matrices and their derivatives.
pub static DEFINITION: Definition = Definition {
    info: ModelInfo {
        name: "quarter_car",
        description: "Quarter car on a road profile",
        coordinates: &[
            CoordinateInfo {
                name: "z_s",
                description: "body vertical displacement",
                body: "car body",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "z_u",
                description: "wheel vertical displacement",
                body: "wheel",
                motion: Motion::Vertical,
            },
        ],
        inputs: &[
            InputInfo {
                name: "z_r",
                description: "road profile under the tyre",
                direction: Direction::Vertical,
            },
        ],
        outputs: &[
            OutputInfo {
                name: "body_vertical",
                description: "body vertical displacement",
                direction: Direction::Vertical,
            },
        ],
        parameters: &[
            ParameterInfo {
                name: "m_s",
                default: 400.0,
                unit: "kg",
                written: "400 kg",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "sprung (body) mass",
                source: "validation model",
            },
            ParameterInfo {
                name: "m_u",
                default: 40.0,
                unit: "kg",
                written: "40 kg",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "unsprung (wheel) mass",
                source: "validation model",
            },
            ParameterInfo {
                name: "k_s",
                default: 20000.0,
                unit: "N/m",
                written: "20 kN/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "suspension stiffness",
                source: "validation model",
            },
            ParameterInfo {
                name: "c_s",
                default: 1500.0,
                unit: "N*s/m",
                written: "1.5 kN*s/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "suspension damping",
                source: "validation model",
            },
            ParameterInfo {
                name: "k_t",
                default: 180000.0,
                unit: "N/m",
                written: "180 kN/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "tyre stiffness",
                source: "validation model",
            },
            ParameterInfo {
                name: "c_t",
                default: 50.0,
                unit: "N*s/m",
                written: "50 N*s/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "tyre damping",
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
                expression: "m_s",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 1,
                col: 1,
                expression: "m_u",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 0,
                col: 0,
                expression: "c_s",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 0,
                col: 1,
                expression: "-c_s",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 1,
                col: 0,
                expression: "-c_s",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 1,
                col: 1,
                expression: "c_s + c_t",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 0,
                col: 0,
                expression: "k_s",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 0,
                col: 1,
                expression: "-k_s",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 1,
                col: 0,
                expression: "-k_s",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 1,
                col: 1,
                expression: "k_s + k_t",
            },
            SymbolicEntry {
                matrix: MatrixKind::Ku,
                row: 1,
                col: 0,
                expression: "k_t",
            },
            SymbolicEntry {
                matrix: MatrixKind::Cu,
                row: 1,
                col: 0,
                expression: "c_t",
            },
            SymbolicEntry {
                matrix: MatrixKind::StaticLoad,
                row: 0,
                col: 0,
                expression: "m_s*g",
            },
            SymbolicEntry {
                matrix: MatrixKind::StaticLoad,
                row: 1,
                col: 0,
                expression: "m_u*g",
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
    /// sprung (body) mass, kg (model file: 400 kg; validation model)
    pub m_s: f64,
    /// unsprung (wheel) mass, kg (model file: 40 kg; validation model)
    pub m_u: f64,
    /// suspension stiffness, N/m (model file: 20 kN/m; validation model)
    pub k_s: f64,
    /// suspension damping, N*s/m (model file: 1.5 kN*s/m; validation model)
    pub c_s: f64,
    /// tyre stiffness, N/m (model file: 180 kN/m; validation model)
    pub k_t: f64,
    /// tyre damping, N*s/m (model file: 50 N*s/m; validation model)
    pub c_t: f64,
    /// gravitational acceleration, m/s^2 (model file: 9.81 m/s^2; standard gravity)
    pub g: f64,
}
impl Default for Params {
    fn default() -> Params {
        Params {
            m_s: 400.0,
            m_u: 40.0,
            k_s: 20000.0,
            c_s: 1500.0,
            k_t: 180000.0,
            c_t: 50.0,
            g: 9.81,
        }
    }
}
impl Params {
    /// The values in the order of the model's parameters, as `runtime::Model` takes them.
    pub fn values(&self) -> Vec<f64> {
        vec![self.m_s, self.m_u, self.k_s, self.c_s, self.k_t, self.c_t, self.g]
    }
    /// The parameters from one value per parameter, in the model's order.
    fn from_values(values: &[f64]) -> Params {
        Params {
            m_s: values[0],
            m_u: values[1],
            k_s: values[2],
            c_s: values[3],
            k_t: values[4],
            c_t: values[5],
            g: values[6],
        }
    }
}
/// M, C, K, Ku, Cu, the static load, Co and the input positions at `p`.
pub fn matrices(p: &Params) -> Matrices {
    let t0 = -p.c_s;
    let t1 = -p.k_s;
    let mut out = Matrices::zeros(2, 1, 1);
    out.m[(0, 0)] = p.m_s;
    out.m[(1, 1)] = p.m_u;
    out.c[(0, 0)] = p.c_s;
    out.c[(0, 1)] = t0;
    out.c[(1, 0)] = t0;
    out.c[(1, 1)] = p.c_s + p.c_t;
    out.k[(0, 0)] = p.k_s;
    out.k[(0, 1)] = t1;
    out.k[(1, 0)] = t1;
    out.k[(1, 1)] = p.k_s + p.k_t;
    out.ku[(1, 0)] = p.k_t;
    out.cu[(1, 0)] = p.c_t;
    out.static_load[0] = p.m_s * p.g;
    out.static_load[1] = p.m_u * p.g;
    out.co[(0, 0)] = 1.0;
    out
}
/// ∂M/∂p, ∂C/∂p, ∂K/∂p, ∂Ku/∂p, ∂Cu/∂p, ∂Co/∂p and ∂(input positions)/∂p at `p` for
/// the parameter of the given index (the model's order), derived symbolically.
pub fn derivatives(_p: &Params, index: usize) -> Derivatives {
    let mut d = Derivatives::zeros(2, 1, 1);
    match index {
        0 => {
            d.m[(0, 0)] = 1.0;
        }
        1 => {
            d.m[(1, 1)] = 1.0;
        }
        2 => {
            d.k[(0, 0)] = 1.0;
            d.k[(0, 1)] = -1.0;
            d.k[(1, 0)] = -1.0;
            d.k[(1, 1)] = 1.0;
        }
        3 => {
            d.c[(0, 0)] = 1.0;
            d.c[(0, 1)] = -1.0;
            d.c[(1, 0)] = -1.0;
            d.c[(1, 1)] = 1.0;
        }
        4 => {
            d.k[(1, 1)] = 1.0;
            d.ku[(1, 0)] = 1.0;
        }
        5 => {
            d.c[(1, 1)] = 1.0;
            d.cu[(1, 0)] = 1.0;
        }
        _ => {}
    }
    d
}
