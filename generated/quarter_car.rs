// @generated from models/quarter_car.lag by railride's codegen — do not edit
use ::model_abi::BodyPlace;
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
        name: "quarter_car",
        description: "Quarter car on a road profile",
        declarations: Declarations {
            bodies: &[
                BodyPlace {
                    body: "car body",
                    sized: true,
                },
                BodyPlace {
                    body: "wheel",
                    sized: true,
                },
            ],
            ..Declarations::NONE
        },
        coordinates: &[
            CoordinateInfo {
                name: "z_s",
                description: "body vertical displacement",
                body: "car body",
                motion: Motion::Vertical,
                bending_shape: &[],
            },
            CoordinateInfo {
                name: "z_u",
                description: "wheel vertical displacement",
                body: "wheel",
                motion: Motion::Vertical,
                bending_shape: &[],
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
        ParameterDerivatives {
            entries: &DERIVATIVES_3,
            compute: None,
        },
        ParameterDerivatives {
            entries: &DERIVATIVES_4,
            compute: None,
        },
        ParameterDerivatives {
            entries: &DERIVATIVES_5,
            compute: None,
        },
        ParameterDerivatives::NONE,
    ],
    source_sha256: "b2c572039041380d20bd39f53a707e015b35653aa3e84b55acaec8d7ade5a308",
};
/// The parameters in the model's order (the order of `p` in every function), as the model
/// file declares them.
pub const PARAMETERS: [ParameterInfo; 7] = [
    ParameterInfo {
        name: "m_s",
        default: 400.0,
        unit: "kg",
        dimension: Dimension::new(1, 0, 0),
        written: "400 kg",
        written_unit: "kg",
        range: Interval::POSITIVE,
        description: "sprung (body) mass",
        source: "validation model",
    },
    ParameterInfo {
        name: "m_u",
        default: 40.0,
        unit: "kg",
        dimension: Dimension::new(1, 0, 0),
        written: "40 kg",
        written_unit: "kg",
        range: Interval::POSITIVE,
        description: "unsprung (wheel) mass",
        source: "validation model",
    },
    ParameterInfo {
        name: "k_s",
        default: 20000.0,
        unit: "N/m",
        dimension: Dimension::new(1, 0, -2),
        written: "20 kN/m",
        written_unit: "kN/m",
        range: Interval::NON_NEGATIVE,
        description: "suspension stiffness",
        source: "validation model",
    },
    ParameterInfo {
        name: "c_s",
        default: 1500.0,
        unit: "N*s/m",
        dimension: Dimension::new(1, 0, -1),
        written: "1.5 kN*s/m",
        written_unit: "kN*s/m",
        range: Interval::NON_NEGATIVE,
        description: "suspension damping",
        source: "validation model",
    },
    ParameterInfo {
        name: "k_t",
        default: 180000.0,
        unit: "N/m",
        dimension: Dimension::new(1, 0, -2),
        written: "180 kN/m",
        written_unit: "kN/m",
        range: Interval::NON_NEGATIVE,
        description: "tyre stiffness",
        source: "validation model",
    },
    ParameterInfo {
        name: "c_t",
        default: 50.0,
        unit: "N*s/m",
        dimension: Dimension::new(1, 0, -1),
        written: "50 N*s/m",
        written_unit: "N*s/m",
        range: Interval::NON_NEGATIVE,
        description: "tyre damping",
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
        m_s: PARAMETERS[0].default,
        m_u: PARAMETERS[1].default,
        k_s: PARAMETERS[2].default,
        c_s: PARAMETERS[3].default,
        k_t: PARAMETERS[4].default,
        c_t: PARAMETERS[5].default,
        g: PARAMETERS[6].default,
    };
    /// The values in the model's order, as `runtime::Model::with_values` takes them.
    pub fn values(&self) -> Vec<f64> {
        vec![self.m_s, self.m_u, self.k_s, self.c_s, self.k_t, self.c_t, self.g]
    }
}
mod part_assemble {
    /// Sets the values of the non-zero entries of M, C, K (2 × 2), Ku, Cu (2 × 1), the static load, Co (1 × 2) and the input positions, and the places of the outputs and bodies, in the order of `DEFINITION.entries`, at the parameter values `p` (SI, in the order of `PARAMETERS`).
    pub fn assemble(p: &[f64], values: &mut [f64]) {
        let values = &mut values[..23];
        let t0 = -p[3];
        let t1 = -p[2];
        values[0] = p[0];
        values[1] = p[1];
        values[2] = p[3];
        values[3] = t0;
        values[4] = t0;
        values[5] = p[3] + p[5];
        values[6] = p[2];
        values[7] = t1;
        values[8] = t1;
        values[9] = p[2] + p[4];
        values[10] = p[4];
        values[11] = p[5];
        values[12] = p[0] * p[6];
        values[13] = p[1] * p[6];
        values[14] = 1.0;
        values[15] = 0.9;
        values[16] = 1.2;
        values[17] = 1.0;
        values[18] = 0.4;
        values[19] = 0.3;
        values[20] = 0.6;
        values[21] = 0.25;
        values[22] = 0.6;
    }
}
pub use part_assemble::assemble;
/// Every non-zero entry of the matrices and the input positions, then the places of the outputs and bodies, with its expression.
static ENTRIES: [Entry; 23] = [
    Entry::new(Target::Matrix(MatrixKind::M, 0, 0), "m_s"),
    Entry::new(Target::Matrix(MatrixKind::M, 1, 1), "m_u"),
    Entry::new(Target::Matrix(MatrixKind::C, 0, 0), "c_s"),
    Entry::new(Target::Matrix(MatrixKind::C, 0, 1), "-c_s"),
    Entry::new(Target::Matrix(MatrixKind::C, 1, 0), "-c_s"),
    Entry::new(Target::Matrix(MatrixKind::C, 1, 1), "c_s + c_t"),
    Entry::new(Target::Matrix(MatrixKind::K, 0, 0), "k_s"),
    Entry::new(Target::Matrix(MatrixKind::K, 0, 1), "-k_s"),
    Entry::new(Target::Matrix(MatrixKind::K, 1, 0), "-k_s"),
    Entry::new(Target::Matrix(MatrixKind::K, 1, 1), "k_s + k_t"),
    Entry::new(Target::Matrix(MatrixKind::Ku, 1, 0), "k_t"),
    Entry::new(Target::Matrix(MatrixKind::Cu, 1, 0), "c_t"),
    Entry::new(Target::Matrix(MatrixKind::StaticLoad, 0, 0), "m_s*g"),
    Entry::new(Target::Matrix(MatrixKind::StaticLoad, 1, 0), "m_u*g"),
    Entry::new(Target::Matrix(MatrixKind::Co, 0, 0), "1"),
    Entry::new(Target::BodyCentre(0, 2), "9/10"),
    Entry::new(Target::BodySize(0, 0), "6/5"),
    Entry::new(Target::BodySize(0, 1), "1"),
    Entry::new(Target::BodySize(0, 2), "2/5"),
    Entry::new(Target::BodyCentre(1, 2), "3/10"),
    Entry::new(Target::BodySize(1, 0), "3/5"),
    Entry::new(Target::BodySize(1, 1), "1/4"),
    Entry::new(Target::BodySize(1, 2), "3/5"),
];
/// The non-zero entries of ∂/∂m_s, `DEFINITION.derivatives[0]`.
static DERIVATIVES_0: [DerivativeEntry; 1] = [
    DerivativeEntry::constant(Target::Matrix(MatrixKind::M, 0, 0), 1.0),
];
/// The non-zero entries of ∂/∂m_u, `DEFINITION.derivatives[1]`.
static DERIVATIVES_1: [DerivativeEntry; 1] = [
    DerivativeEntry::constant(Target::Matrix(MatrixKind::M, 1, 1), 1.0),
];
/// The non-zero entries of ∂/∂k_s, `DEFINITION.derivatives[2]`.
static DERIVATIVES_2: [DerivativeEntry; 4] = [
    DerivativeEntry::constant(Target::Matrix(MatrixKind::K, 0, 0), 1.0),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::K, 0, 1), -1.0),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::K, 1, 0), -1.0),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::K, 1, 1), 1.0),
];
/// The non-zero entries of ∂/∂c_s, `DEFINITION.derivatives[3]`.
static DERIVATIVES_3: [DerivativeEntry; 4] = [
    DerivativeEntry::constant(Target::Matrix(MatrixKind::C, 0, 0), 1.0),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::C, 0, 1), -1.0),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::C, 1, 0), -1.0),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::C, 1, 1), 1.0),
];
/// The non-zero entries of ∂/∂k_t, `DEFINITION.derivatives[4]`.
static DERIVATIVES_4: [DerivativeEntry; 2] = [
    DerivativeEntry::constant(Target::Matrix(MatrixKind::K, 1, 1), 1.0),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::Ku, 1, 0), 1.0),
];
/// The non-zero entries of ∂/∂c_t, `DEFINITION.derivatives[5]`.
static DERIVATIVES_5: [DerivativeEntry; 2] = [
    DerivativeEntry::constant(Target::Matrix(MatrixKind::C, 1, 1), 1.0),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::Cu, 1, 0), 1.0),
];
