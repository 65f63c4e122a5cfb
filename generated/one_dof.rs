// @generated from models/one_dof.lag by railride's codegen — do not edit
use ::model_abi::CoordinateInfo;
use ::model_abi::Declarations;
use ::model_abi::Definition;
use ::model_abi::DerivativeEntry;
use ::model_abi::Dimension;
use ::model_abi::Direction;
use ::model_abi::Entry;
use ::model_abi::InputInfo;
use ::model_abi::Interval;
use ::model_abi::MatrixKind;
use ::model_abi::ModelInfo;
use ::model_abi::Motion;
use ::model_abi::OutputInfo;
use ::model_abi::ParameterDerivatives;
use ::model_abi::ParameterInfo;
use ::model_abi::Target;
use ::model_abi::TrackInput;
/// The model as the runtime's `Model` uses it: metadata, entries and their derivatives.
pub static DEFINITION: Definition = Definition {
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
                bending_shape: &[],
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
            compute: None,
        },
        ParameterDerivatives {
            entries: &DERIVATIVES_1,
            compute: None,
        },
        ParameterDerivatives {
            entries: &DERIVATIVES_2,
            compute: None,
        },
        ParameterDerivatives::NONE,
    ],
    source_sha256: "bd77d294999b3be9051c43eca20c26301abb8271cfef9e24aaaf553e1de5a426",
};
/// The parameters in the model's order (the order of `p` in every function), as the model
/// file declares them.
pub const PARAMETERS: [ParameterInfo; 4] = [
    ParameterInfo {
        name: "m",
        default: 100.0,
        unit: "kg",
        dimension: Dimension::new(1, 0, 0),
        written: "100 kg",
        written_unit: "kg",
        range: Interval::POSITIVE,
        description: "mass",
        source: "validation model",
    },
    ParameterInfo {
        name: "k",
        default: 10000.0,
        unit: "N/m",
        dimension: Dimension::new(1, 0, -2),
        written: "10 kN/m",
        written_unit: "kN/m",
        range: Interval::NON_NEGATIVE,
        description: "spring stiffness",
        source: "validation model",
    },
    ParameterInfo {
        name: "c",
        default: 200.0,
        unit: "N*s/m",
        dimension: Dimension::new(1, 0, -1),
        written: "200 N*s/m",
        written_unit: "N*s/m",
        range: Interval::NON_NEGATIVE,
        description: "damping coefficient",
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
        m: PARAMETERS[0].default,
        k: PARAMETERS[1].default,
        c: PARAMETERS[2].default,
        g: PARAMETERS[3].default,
    };
    /// The values in the model's order, as `runtime::Model::with_values` takes them.
    pub fn values(&self) -> Vec<f64> {
        vec![self.m, self.k, self.c, self.g]
    }
}
mod part_assemble {
    /// Sets the values of the non-zero entries of M, C, K (1 × 1), Ku, Cu (1 × 1), the static load, Co (1 × 1) and the input positions, and the places of the outputs and bodies, in the order of `DEFINITION.entries`, at the parameter values `p` (SI, in the order of `PARAMETERS`).
    pub fn assemble(p: &[f64], values: &mut [f64]) {
        let values = &mut values[..7];
        values[0] = p[0];
        values[1] = p[2];
        values[2] = p[1];
        values[3] = p[1];
        values[4] = p[2];
        values[5] = p[0] * p[3];
        values[6] = 1.0;
    }
}
pub use part_assemble::assemble;
/// Every non-zero entry of the matrices and the input positions, then the places of the outputs and bodies, with its expression.
static ENTRIES: [Entry; 7] = [
    Entry::new(Target::Matrix(MatrixKind::M, 0, 0), "m"),
    Entry::new(Target::Matrix(MatrixKind::C, 0, 0), "c"),
    Entry::new(Target::Matrix(MatrixKind::K, 0, 0), "k"),
    Entry::new(Target::Matrix(MatrixKind::Ku, 0, 0), "k"),
    Entry::new(Target::Matrix(MatrixKind::Cu, 0, 0), "c"),
    Entry::new(Target::Matrix(MatrixKind::StaticLoad, 0, 0), "m*g"),
    Entry::new(Target::Matrix(MatrixKind::Co, 0, 0), "1"),
];
/// The non-zero entries of ∂/∂m, `DEFINITION.derivatives[0]`.
static DERIVATIVES_0: [DerivativeEntry; 1] = [
    DerivativeEntry::constant(Target::Matrix(MatrixKind::M, 0, 0), 1.0),
];
/// The non-zero entries of ∂/∂k, `DEFINITION.derivatives[1]`.
static DERIVATIVES_1: [DerivativeEntry; 2] = [
    DerivativeEntry::constant(Target::Matrix(MatrixKind::K, 0, 0), 1.0),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::Ku, 0, 0), 1.0),
];
/// The non-zero entries of ∂/∂c, `DEFINITION.derivatives[2]`.
static DERIVATIVES_2: [DerivativeEntry; 2] = [
    DerivativeEntry::constant(Target::Matrix(MatrixKind::C, 0, 0), 1.0),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::Cu, 0, 0), 1.0),
];
