// @generated from models/quarter_car.lag by railride's codegen — do not edit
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
        name: "quarter_car",
        description: "Quarter car on a road profile",
        declarations: Declarations::NONE,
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
                kind: TrackInput::Vertical,
            },
        ],
        outputs: &[
            OutputInfo {
                name: "body_vertical",
                description: "body vertical displacement",
                direction: Direction::Vertical,
            },
        ],
        symbolic_text: &[
            "M 0 0 m_s",
            "M 1 1 m_u",
            "C 0 0 c_s",
            "C 0 1 -c_s",
            "C 1 0 -c_s",
            "C 1 1 c_s + c_t",
            "K 0 0 k_s",
            "K 0 1 -k_s",
            "K 1 0 -k_s",
            "K 1 1 k_s + k_t",
            "Ku 1 0 k_t",
            "Cu 1 0 c_t",
            "static_load 0 0 m_s*g",
            "static_load 1 0 m_u*g",
            "Co 0 0 1",
        ],
        parameter_data: &[
            (
                "validation model",
                (0, "m_s"),
                (400.0, "kg"),
                Interval::POSITIVE,
                ("400 kg", "sprung (body) mass"),
            ),
            (
                "validation model",
                (1, "m_u"),
                (40.0, "kg"),
                Interval::POSITIVE,
                ("40 kg", "unsprung (wheel) mass"),
            ),
            (
                "validation model",
                (2, "k_s"),
                (20000.0, "N/m"),
                Interval::NON_NEGATIVE,
                ("20 kN/m", "suspension stiffness"),
            ),
            (
                "validation model",
                (3, "c_s"),
                (1500.0, "N*s/m"),
                Interval::NON_NEGATIVE,
                ("1.5 kN*s/m", "suspension damping"),
            ),
            (
                "validation model",
                (4, "k_t"),
                (180000.0, "N/m"),
                Interval::NON_NEGATIVE,
                ("180 kN/m", "tyre stiffness"),
            ),
            (
                "validation model",
                (5, "c_t"),
                (50.0, "N*s/m"),
                Interval::NON_NEGATIVE,
                ("50 N*s/m", "tyre damping"),
            ),
            (
                "standard gravity",
                (6, "g"),
                (9.81, "m/s^2"),
                Interval::NON_NEGATIVE,
                ("9.81 m/s^2", "gravitational acceleration"),
            ),
        ],
    },
    derivative_constants: &[
        "M 0 0 1",
        "M 1 1 1",
        "K 0 0 1; K 0 1 -1; K 1 0 -1; K 1 1 1",
        "C 0 0 1; C 0 1 -1; C 1 0 -1; C 1 1 1",
        "K 1 1 1; Ku 1 0 1",
        "C 1 1 1; Cu 1 0 1",
        "",
    ],
};
/// Parameter values in SI units, for tests and programs that set them by name.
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
impl Params {
    /// The values of the model file.
    pub const DEFAULTS: Params = Params {
        m_s: 400.0,
        m_u: 40.0,
        k_s: 20000.0,
        c_s: 1500.0,
        k_t: 180000.0,
        c_t: 50.0,
        g: 9.81,
    };
    /// The values in the model's order, as `runtime::Model::with_values` takes them.
    pub fn values(&self) -> Vec<f64> {
        vec![self.m_s, self.m_u, self.k_s, self.c_s, self.k_t, self.c_t, self.g]
    }
}
mod part_matrices {
    use super::*;
    /// Sets the non-zero entries of M, C, K (2 × 2), Ku, Cu (2 × 1), the static load, Co (1 × 2) and the input positions in zeroed `out`, at the parameter values `p` (SI, in the order of `Params`).
    pub fn matrices(p: &[f64], out: &mut Matrices) {
        let t0 = -p[3];
        let t1 = -p[2];
        out.static_load[0] = p[0] * p[6];
        out.static_load[1] = p[1] * p[6];
        out.co[(0, 0)] = 1.0;
        out.m[(0, 0)] = p[0];
        out.m[(1, 1)] = p[1];
        out.c[(0, 0)] = p[3];
        out.c[(0, 1)] = t0;
        out.c[(1, 0)] = t0;
        out.c[(1, 1)] = p[3] + p[5];
        out.k[(0, 0)] = p[2];
        out.k[(0, 1)] = t1;
        out.k[(1, 0)] = t1;
        out.k[(1, 1)] = p[2] + p[4];
        out.ku[(1, 0)] = p[4];
        out.cu[(1, 0)] = p[5];
    }
}
pub use part_matrices::matrices;
