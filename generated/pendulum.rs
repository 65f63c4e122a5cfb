// @generated from models/pendulum.lag by railride's codegen — do not edit
use ::runtime::CoordinateInfo;
use ::runtime::Definition;
use ::runtime::Derivatives;
use ::runtime::Direction;
use ::runtime::Interval;
use ::runtime::Matrices;
use ::runtime::MatrixKind;
use ::runtime::ModelInfo;
use ::runtime::Declarations;
use ::runtime::Motion;
use ::runtime::OutputInfo;
/// The model as the runtime's `Model` uses it: metadata, matrices and their derivatives.
pub static DEFINITION: Definition = Definition {
    matrices,
    derivative_functions: &[Some(d_m), Some(d_l), None, Some(d_g)],
    info: ModelInfo {
        name: "pendulum",
        description: "Pendulum under gravity",
        declarations: Declarations::NONE,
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
        symbolic_text: &["M 0 0 m*l^2", "C 0 0 c", "K 0 0 m*l*g", "Co 0 0 l"],
        parameter_data: &[
            (
                "validation model",
                (0, "m"),
                (2.0, "kg"),
                Interval::POSITIVE,
                ("2 kg", "bob mass"),
            ),
            (
                "validation model",
                (1, "l"),
                (0.5, "m"),
                Interval::POSITIVE,
                ("0.5 m", "pendulum length"),
            ),
            (
                "validation model",
                (2, "c"),
                (0.05, "N*m*s"),
                Interval::NON_NEGATIVE,
                ("0.05 N*m*s", "rotational damping at the pivot"),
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
    derivative_constants: &["", "Co 0 0 1", "C 0 0 1", ""],
};
/// Parameter values in SI units, for tests and programs that set them by name.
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
impl Params {
    /// The values of the model file.
    pub const DEFAULTS: Params = Params {
        m: 2.0,
        l: 0.5,
        c: 0.05,
        g: 9.81,
    };
    /// The values in the model's order, as `runtime::Model::with_values` takes them.
    pub fn values(&self) -> Vec<f64> {
        vec![self.m, self.l, self.c, self.g]
    }
}
#[allow(non_snake_case)]
mod part_d_m {
    use super::*;
    /// The entries of ∂/∂m that depend on the parameters, at `p`.
    pub fn d_m(p: &[f64], d: &mut Derivatives) {
        d.set(
            &[
                (MatrixKind::M, 0, 0, f64::powi(p[1], 2)),
                (MatrixKind::K, 0, 0, p[1] * p[3]),
            ],
        );
    }
}
pub use part_d_m::d_m;
#[allow(non_snake_case)]
mod part_d_l {
    use super::*;
    /// The entries of ∂/∂l that depend on the parameters, at `p`.
    pub fn d_l(p: &[f64], d: &mut Derivatives) {
        d.set(
            &[
                (MatrixKind::M, 0, 0, 2.0 * p[0] * p[1]),
                (MatrixKind::K, 0, 0, p[0] * p[3]),
            ],
        );
    }
}
pub use part_d_l::d_l;
#[allow(non_snake_case)]
mod part_d_g {
    use super::*;
    /// The entries of ∂/∂g that depend on the parameters, at `p`.
    pub fn d_g(p: &[f64], d: &mut Derivatives) {
        d.set(&[(MatrixKind::K, 0, 0, p[0] * p[1])]);
    }
}
pub use part_d_g::d_g;
mod part_matrices {
    use super::*;
    /// Sets the non-zero entries of M, C, K (1 × 1), Ku, Cu (1 × 0), the static load, Co (1 × 1) and the input positions in zeroed `out`, at the parameter values `p` (SI, in the order of `Params`).
    pub fn matrices(p: &[f64], out: &mut Matrices) {
        out.co[(0, 0)] = p[1];
        out.m[(0, 0)] = p[0] * f64::powi(p[1], 2);
        out.c[(0, 0)] = p[2];
        out.k[(0, 0)] = p[0] * p[1] * p[3];
    }
}
pub use part_matrices::matrices;
