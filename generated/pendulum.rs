// @generated from models/pendulum.lag by railride's codegen — do not edit
use ::model_abi::CoordinateInfo;
use ::model_abi::Declarations;
use ::model_abi::Definition;
use ::model_abi::DerivativeEntry;
use ::model_abi::Dimension;
use ::model_abi::Direction;
use ::model_abi::Entry;
use ::model_abi::Interval;
use ::model_abi::MatrixKind;
use ::model_abi::ModelInfo;
use ::model_abi::Motion;
use ::model_abi::OutputInfo;
use ::model_abi::ParameterDerivatives;
use ::model_abi::ParameterInfo;
use ::model_abi::Target;
/// The model as the runtime's `Model` uses it: metadata, entries and their derivatives.
pub static DEFINITION: Definition = Definition {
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
                bending_shape: &[],
            },
        ],
        inputs: &[],
        outputs: &[
            OutputInfo {
                name: "bob_lateral",
                description: "lateral displacement of the bob",
                direction: Direction::Lateral,
                placed: false,
            },
        ],
        parameters: &PARAMETERS,
    },
    entries: &ENTRIES,
    assemble,
    derivatives: &[
        ParameterDerivatives {
            entries: &DERIVATIVES_0,
            compute: Some(d_m),
        },
        ParameterDerivatives {
            entries: &DERIVATIVES_1,
            compute: Some(d_l),
        },
        ParameterDerivatives {
            entries: &DERIVATIVES_2,
            compute: None,
        },
        ParameterDerivatives {
            entries: &DERIVATIVES_3,
            compute: Some(d_g),
        },
    ],
    source_sha256: "11faa37df991048823039d7c32100558f86f0aa279588589654b02c04f9ae62a",
};
/// The parameters in the model's order (the order of `p` in every function), as the model
/// file declares them.
pub const PARAMETERS: [ParameterInfo; 4] = [
    ParameterInfo {
        name: "m",
        default: 2.0,
        unit: "kg",
        dimension: Dimension::new(1, 0, 0),
        written: "2 kg",
        written_unit: "kg",
        range: Interval::POSITIVE,
        description: "bob mass",
        source: "validation model",
    },
    ParameterInfo {
        name: "l",
        default: 0.5,
        unit: "m",
        dimension: Dimension::new(0, 1, 0),
        written: "0.5 m",
        written_unit: "m",
        range: Interval::POSITIVE,
        description: "pendulum length",
        source: "validation model",
    },
    ParameterInfo {
        name: "c",
        default: 0.05,
        unit: "N*m*s",
        dimension: Dimension::new(1, 2, -1),
        written: "0.05 N*m*s",
        written_unit: "N*m*s",
        range: Interval::NON_NEGATIVE,
        description: "rotational damping at the pivot",
        source: "validation model",
    },
    ParameterInfo {
        name: "g",
        default: 9.81,
        unit: "m/s^2",
        dimension: Dimension::new(0, 1, -2),
        written: "9.81 m/s^2",
        written_unit: "m/s^2",
        range: Interval::NON_NEGATIVE,
        description: "gravitational acceleration",
        source: "standard gravity",
    },
];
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
        m: PARAMETERS[0].default,
        l: PARAMETERS[1].default,
        c: PARAMETERS[2].default,
        g: PARAMETERS[3].default,
    };
    /// The values in the model's order, as `runtime::Model::with_values` takes them.
    pub fn values(&self) -> Vec<f64> {
        vec![self.m, self.l, self.c, self.g]
    }
}
#[allow(non_snake_case)]
mod part_d_m {
    /// The entries of ∂/∂m that depend on the parameters, at `p`, in the slots of their `DerivativeEntry::computed`.
    pub fn d_m(p: &[f64], values: &mut [f64]) {
        let values = &mut values[..2];
        values[0] = f64::powi(p[1], 2);
        values[1] = p[1] * p[3];
    }
}
pub use part_d_m::d_m;
#[allow(non_snake_case)]
mod part_d_l {
    /// The entries of ∂/∂l that depend on the parameters, at `p`, in the slots of their `DerivativeEntry::computed`.
    pub fn d_l(p: &[f64], values: &mut [f64]) {
        let values = &mut values[..2];
        values[0] = 2.0 * p[0] * p[1];
        values[1] = p[0] * p[3];
    }
}
pub use part_d_l::d_l;
#[allow(non_snake_case)]
mod part_d_g {
    /// The entries of ∂/∂g that depend on the parameters, at `p`, in the slots of their `DerivativeEntry::computed`.
    pub fn d_g(p: &[f64], values: &mut [f64]) {
        let values = &mut values[..1];
        values[0] = p[0] * p[1];
    }
}
pub use part_d_g::d_g;
mod part_assemble {
    /// Sets the values of the non-zero entries of M, C, K (1 × 1), Ku, Cu (1 × 0), the static load, Co (1 × 1) and the input positions, and the places of the outputs and bodies, in the order of `DEFINITION.entries`, at the parameter values `p` (SI, in the order of `PARAMETERS`).
    pub fn assemble(p: &[f64], values: &mut [f64]) {
        let values = &mut values[..4];
        values[0] = p[0] * f64::powi(p[1], 2);
        values[1] = p[2];
        values[2] = p[0] * p[1] * p[3];
        values[3] = p[1];
    }
}
pub use part_assemble::assemble;
/// Every non-zero entry of the matrices and the input positions, then the places of the outputs and bodies, with its expression.
static ENTRIES: [Entry; 4] = [
    Entry::new(Target::Matrix(MatrixKind::M, 0, 0), "m*l^2"),
    Entry::new(Target::Matrix(MatrixKind::C, 0, 0), "c"),
    Entry::new(Target::Matrix(MatrixKind::K, 0, 0), "m*l*g"),
    Entry::new(Target::Matrix(MatrixKind::Co, 0, 0), "l"),
];
/// The non-zero entries of ∂/∂m, `DEFINITION.derivatives[0]`.
static DERIVATIVES_0: [DerivativeEntry; 2] = [
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 0, 0), 0),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 0, 0), 1),
];
/// The non-zero entries of ∂/∂l, `DEFINITION.derivatives[1]`.
static DERIVATIVES_1: [DerivativeEntry; 3] = [
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 0, 0), 0),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 0, 0), 1),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::Co, 0, 0), 1.0),
];
/// The non-zero entries of ∂/∂c, `DEFINITION.derivatives[2]`.
static DERIVATIVES_2: [DerivativeEntry; 1] = [
    DerivativeEntry::constant(Target::Matrix(MatrixKind::C, 0, 0), 1.0),
];
/// The non-zero entries of ∂/∂g, `DEFINITION.derivatives[3]`.
static DERIVATIVES_3: [DerivativeEntry; 1] = [
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 0, 0), 0),
];
