// @generated from models/one_dof.lag by railride's codegen — do not edit
use ::runtime::CoordinateInfo;
use ::runtime::Definition;
use ::runtime::Direction;
use ::runtime::InputInfo;
use ::runtime::Interval;
use ::runtime::Matrices;
use ::runtime::ModelInfo;
use ::runtime::Declarations;
use ::runtime::Motion;
use ::runtime::OutputInfo;
use ::runtime::TrackInput;
/// The model as the runtime's `Model` uses it: metadata, matrices and their derivatives.
pub static DEFINITION: Definition = Definition {
    matrices,
    derivative_functions: &[],
    info: ModelInfo {
        name: "one_dof",
        description: "Mass on a spring and damper over a moving base",
        declarations: Declarations::NONE,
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
                kind: TrackInput::Vertical,
            },
        ],
        outputs: &[
            OutputInfo {
                name: "mass_vertical",
                description: "vertical displacement of the mass",
                direction: Direction::Vertical,
            },
        ],
        symbolic_text: &[
            "M 0 0 m",
            "C 0 0 c",
            "K 0 0 k",
            "Ku 0 0 k",
            "Cu 0 0 c",
            "static_load 0 0 m*g",
            "Co 0 0 1",
        ],
        parameter_data: &[
            (
                "validation model",
                (0, "m"),
                (100.0, "kg"),
                Interval::POSITIVE,
                ("100 kg", "mass"),
            ),
            (
                "validation model",
                (1, "k"),
                (10000.0, "N/m"),
                Interval::NON_NEGATIVE,
                ("10 kN/m", "spring stiffness"),
            ),
            (
                "validation model",
                (2, "c"),
                (200.0, "N*s/m"),
                Interval::NON_NEGATIVE,
                ("200 N*s/m", "damping coefficient"),
            ),
            (
                "standard gravity",
                (3, "g"),
                (9.81, "m/s^2"),
                Interval::NON_NEGATIVE,
                ("9.81 m/s^2", "gravitational acceleration"),
            ),
        ],
    },
    derivative_constants: &["M 0 0 1", "K 0 0 1; Ku 0 0 1", "C 0 0 1; Cu 0 0 1", ""],
};
/// Parameter values in SI units, for tests and programs that set them by name.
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
impl Params {
    /// The values of the model file.
    pub const DEFAULTS: Params = Params {
        m: 100.0,
        k: 10000.0,
        c: 200.0,
        g: 9.81,
    };
    /// The values in the model's order, as `runtime::Model::with_values` takes them.
    pub fn values(&self) -> Vec<f64> {
        vec![self.m, self.k, self.c, self.g]
    }
}
mod part_matrices {
    use super::*;
    /// Sets the non-zero entries of M, C, K (1 × 1), Ku, Cu (1 × 1), the static load, Co (1 × 1) and the input positions in zeroed `out`, at the parameter values `p` (SI, in the order of `Params`).
    pub fn matrices(p: &[f64], out: &mut Matrices) {
        out.static_load[0] = p[0] * p[3];
        out.co[(0, 0)] = 1.0;
        out.m[(0, 0)] = p[0];
        out.c[(0, 0)] = p[2];
        out.k[(0, 0)] = p[1];
        out.ku[(0, 0)] = p[1];
        out.cu[(0, 0)] = p[2];
    }
}
pub use part_matrices::matrices;
