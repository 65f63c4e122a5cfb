// @generated from models/roll_axle.lag by railride's codegen — do not edit
use ::runtime::CoordinateInfo;
use ::runtime::Definition;
use ::runtime::Derivatives;
use ::runtime::Direction;
use ::runtime::InputInfo;
use ::runtime::Interval;
use ::runtime::Matrices;
use ::runtime::MatrixKind;
use ::runtime::ModelInfo;
use ::runtime::Declarations;
use ::runtime::Motion;
use ::runtime::OutputInfo;
use ::runtime::TrackInput;
/// The model as the runtime's `Model` uses it: metadata, matrices and their derivatives.
pub static DEFINITION: Definition = Definition {
    matrices,
    derivative_functions: &[None, None, Some(d_a), Some(d_k), Some(d_c), None],
    info: ModelInfo {
        name: "roll_axle",
        description: "Rigid axle on a spring and damper under each of two rails",
        declarations: Declarations::NONE,
        coordinates: &[
            CoordinateInfo {
                name: "z",
                description: "axle vertical displacement",
                body: "wheel axle",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th",
                description: "axle roll angle (positive lifts the left wheel)",
                body: "wheel axle",
                motion: Motion::Roll,
            },
        ],
        inputs: &[
            InputInfo {
                name: "z_left",
                description: "left rail vertical irregularity",
                kind: TrackInput::VerticalLeft,
            },
            InputInfo {
                name: "z_right",
                description: "right rail vertical irregularity",
                kind: TrackInput::VerticalRight,
            },
        ],
        outputs: &[
            OutputInfo {
                name: "axle_vertical",
                description: "axle vertical displacement at its centre",
                direction: Direction::Vertical,
            },
            OutputInfo {
                name: "wheel_roll",
                description: "vertical displacement of the left wheel by the roll alone",
                direction: Direction::Vertical,
            },
        ],
        symbolic_text: &[
            "M 0 0 m",
            "M 1 1 i_x",
            "C 0 0 2*c",
            "C 1 1 2*c*a^2",
            "K 0 0 2*k",
            "K 1 1 2*k*a^2",
            "Ku 0 0 k",
            "Ku 0 1 k",
            "Ku 1 0 a*k",
            "Ku 1 1 -a*k",
            "Cu 0 0 c",
            "Cu 0 1 c",
            "Cu 1 0 a*c",
            "Cu 1 1 -a*c",
            "static_load 0 0 m*g",
            "Co 0 0 1",
            "Co 1 1 a",
        ],
        parameter_data: &[
            (
                "validation model",
                (0, "m"),
                (1500.0, "kg"),
                Interval::POSITIVE,
                ("1500 kg", "axle mass"),
            ),
            (
                "validation model",
                (1, "i_x"),
                (800.0, "kg*m^2"),
                Interval::POSITIVE,
                ("800 kg*m^2", "axle roll inertia"),
            ),
            (
                "validation model",
                (2, "a"),
                (0.75, "m"),
                Interval::POSITIVE,
                ("0.75 m", "half the distance between the wheels' contact points"),
            ),
            (
                "validation model",
                (3, "k"),
                (2000000.0, "N/m"),
                Interval::NON_NEGATIVE,
                ("2 MN/m", "stiffness under one wheel"),
            ),
            (
                "validation model",
                (4, "c"),
                (20000.0, "N*s/m"),
                Interval::NON_NEGATIVE,
                ("20 kN*s/m", "damping under one wheel"),
            ),
            (
                "standard gravity",
                (5, "g"),
                (9.81, "m/s^2"),
                Interval::NON_NEGATIVE,
                ("9.81 m/s^2", "gravitational acceleration"),
            ),
        ],
    },
    derivative_constants: &[
        "M 0 0 1",
        "M 1 1 1",
        "Co 1 1 1",
        "K 0 0 2; Ku 0 0 1; Ku 0 1 1",
        "C 0 0 2; Cu 0 0 1; Cu 0 1 1",
        "",
    ],
};
/// Parameter values in SI units, for tests and programs that set them by name.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    /// axle mass, kg (model file: 1500 kg; validation model)
    pub m: f64,
    /// axle roll inertia, kg*m^2 (model file: 800 kg*m^2; validation model)
    pub i_x: f64,
    /// half the distance between the wheels' contact points, m (model file: 0.75 m; validation model)
    pub a: f64,
    /// stiffness under one wheel, N/m (model file: 2 MN/m; validation model)
    pub k: f64,
    /// damping under one wheel, N*s/m (model file: 20 kN*s/m; validation model)
    pub c: f64,
    /// gravitational acceleration, m/s^2 (model file: 9.81 m/s^2; standard gravity)
    pub g: f64,
}
impl Params {
    /// The values of the model file.
    pub const DEFAULTS: Params = Params {
        m: 1500.0,
        i_x: 800.0,
        a: 0.75,
        k: 2000000.0,
        c: 20000.0,
        g: 9.81,
    };
    /// The values in the model's order, as `runtime::Model::with_values` takes them.
    pub fn values(&self) -> Vec<f64> {
        vec![self.m, self.i_x, self.a, self.k, self.c, self.g]
    }
}
#[allow(non_snake_case)]
mod part_d_a {
    use super::*;
    /// The entries of ∂/∂a that depend on the parameters, at `p`.
    pub fn d_a(p: &[f64], d: &mut Derivatives) {
        d.set(
            &[
                (MatrixKind::C, 1, 1, 4.0 * p[2] * p[4]),
                (MatrixKind::K, 1, 1, 4.0 * p[2] * p[3]),
                (MatrixKind::Ku, 1, 0, p[3]),
                (MatrixKind::Ku, 1, 1, -p[3]),
                (MatrixKind::Cu, 1, 0, p[4]),
                (MatrixKind::Cu, 1, 1, -p[4]),
            ],
        );
    }
}
pub use part_d_a::d_a;
#[allow(non_snake_case)]
mod part_d_k {
    use super::*;
    /// The entries of ∂/∂k that depend on the parameters, at `p`.
    pub fn d_k(p: &[f64], d: &mut Derivatives) {
        d.set(
            &[
                (MatrixKind::K, 1, 1, 2.0 * f64::powi(p[2], 2)),
                (MatrixKind::Ku, 1, 0, p[2]),
                (MatrixKind::Ku, 1, 1, -p[2]),
            ],
        );
    }
}
pub use part_d_k::d_k;
#[allow(non_snake_case)]
mod part_d_c {
    use super::*;
    /// The entries of ∂/∂c that depend on the parameters, at `p`.
    pub fn d_c(p: &[f64], d: &mut Derivatives) {
        d.set(
            &[
                (MatrixKind::C, 1, 1, 2.0 * f64::powi(p[2], 2)),
                (MatrixKind::Cu, 1, 0, p[2]),
                (MatrixKind::Cu, 1, 1, -p[2]),
            ],
        );
    }
}
pub use part_d_c::d_c;
mod part_matrices {
    use super::*;
    /// Sets the non-zero entries of M, C, K (2 × 2), Ku, Cu (2 × 2), the static load, Co (2 × 2) and the input positions in zeroed `out`, at the parameter values `p` (SI, in the order of `Params`).
    pub fn matrices(p: &[f64], out: &mut Matrices) {
        let t0 = f64::powi(p[2], 2);
        out.static_load[0] = p[0] * p[5];
        out.co[(0, 0)] = 1.0;
        out.co[(1, 1)] = p[2];
        out.m[(0, 0)] = p[0];
        out.m[(1, 1)] = p[1];
        out.c[(0, 0)] = 2.0 * p[4];
        out.c[(1, 1)] = 2.0 * p[4] * t0;
        out.k[(0, 0)] = 2.0 * p[3];
        out.k[(1, 1)] = 2.0 * p[3] * t0;
        out.ku[(0, 0)] = p[3];
        out.ku[(0, 1)] = p[3];
        out.ku[(1, 0)] = p[2] * p[3];
        out.ku[(1, 1)] = -(p[2] * p[3]);
        out.cu[(0, 0)] = p[4];
        out.cu[(0, 1)] = p[4];
        out.cu[(1, 0)] = p[2] * p[4];
        out.cu[(1, 1)] = -(p[2] * p[4]);
    }
}
pub use part_matrices::matrices;
