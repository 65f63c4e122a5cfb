// @generated from models/roll_axle.lag by railride's codegen — do not edit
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
        name: "roll_axle",
        description: "Rigid axle on a spring and damper under each of two rails",
        declarations: Declarations::NONE,
        coordinates: &[
            CoordinateInfo {
                name: "z",
                description: "axle vertical displacement",
                body: "wheel axle",
                motion: Motion::Vertical,
                bending_shape: &[],
            },
            CoordinateInfo {
                name: "th",
                description: "axle roll angle (positive lifts the left wheel)",
                body: "wheel axle",
                motion: Motion::Roll,
                bending_shape: &[],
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
                placed: false,
            },
            OutputInfo {
                name: "wheel_roll",
                description: "vertical displacement of the left wheel by the roll alone",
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
            compute: Some(d_a),
        },
        ParameterDerivatives {
            entries: &DERIVATIVES_3,
            compute: Some(d_k),
        },
        ParameterDerivatives {
            entries: &DERIVATIVES_4,
            compute: Some(d_c),
        },
        ParameterDerivatives::NONE,
    ],
    source_sha256: "b5332a5e5830cefe87750cf64af3c0b5ff812c450d7a6203d370367fca585d82",
};
/// The parameters in the model's order (the order of `p` in every function), as the model
/// file declares them.
pub const PARAMETERS: [ParameterInfo; 6] = [
    ParameterInfo {
        name: "m",
        default: 1500.0,
        unit: "kg",
        dimension: Dimension::new(1, 0, 0),
        written: "1500 kg",
        written_unit: "kg",
        range: Interval::POSITIVE,
        description: "axle mass",
        source: "validation model",
    },
    ParameterInfo {
        name: "i_x",
        default: 800.0,
        unit: "kg*m^2",
        dimension: Dimension::new(1, 2, 0),
        written: "800 kg*m^2",
        written_unit: "kg*m^2",
        range: Interval::POSITIVE,
        description: "axle roll inertia",
        source: "validation model",
    },
    ParameterInfo {
        name: "a",
        default: 0.75,
        unit: "m",
        dimension: Dimension::new(0, 1, 0),
        written: "0.75 m",
        written_unit: "m",
        range: Interval::POSITIVE,
        description: "half the distance between the wheels' contact points",
        source: "validation model",
    },
    ParameterInfo {
        name: "k",
        default: 2000000.0,
        unit: "N/m",
        dimension: Dimension::new(1, 0, -2),
        written: "2 MN/m",
        written_unit: "MN/m",
        range: Interval::NON_NEGATIVE,
        description: "stiffness under one wheel",
        source: "validation model",
    },
    ParameterInfo {
        name: "c",
        default: 20000.0,
        unit: "N*s/m",
        dimension: Dimension::new(1, 0, -1),
        written: "20 kN*s/m",
        written_unit: "kN*s/m",
        range: Interval::NON_NEGATIVE,
        description: "damping under one wheel",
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
        m: PARAMETERS[0].default,
        i_x: PARAMETERS[1].default,
        a: PARAMETERS[2].default,
        k: PARAMETERS[3].default,
        c: PARAMETERS[4].default,
        g: PARAMETERS[5].default,
    };
    /// The values in the model's order, as `runtime::Model::with_values` takes them.
    pub fn values(&self) -> Vec<f64> {
        vec![self.m, self.i_x, self.a, self.k, self.c, self.g]
    }
}
#[allow(non_snake_case)]
mod part_d_a {
    /// The entries of ∂/∂a that depend on the parameters, at `p`, in the slots of their `DerivativeEntry::computed`.
    pub fn d_a(p: &[f64], values: &mut [f64]) {
        let values = &mut values[..6];
        values[0] = 4.0 * p[2] * p[4];
        values[1] = 4.0 * p[2] * p[3];
        values[2] = p[3];
        values[3] = -p[3];
        values[4] = p[4];
        values[5] = -p[4];
    }
}
pub use part_d_a::d_a;
#[allow(non_snake_case)]
mod part_d_k {
    /// The entries of ∂/∂k that depend on the parameters, at `p`, in the slots of their `DerivativeEntry::computed`.
    pub fn d_k(p: &[f64], values: &mut [f64]) {
        let values = &mut values[..3];
        values[0] = 2.0 * f64::powi(p[2], 2);
        values[1] = p[2];
        values[2] = -p[2];
    }
}
pub use part_d_k::d_k;
#[allow(non_snake_case)]
mod part_d_c {
    /// The entries of ∂/∂c that depend on the parameters, at `p`, in the slots of their `DerivativeEntry::computed`.
    pub fn d_c(p: &[f64], values: &mut [f64]) {
        let values = &mut values[..3];
        values[0] = 2.0 * f64::powi(p[2], 2);
        values[1] = p[2];
        values[2] = -p[2];
    }
}
pub use part_d_c::d_c;
mod part_assemble {
    /// Sets the values of the non-zero entries of M, C, K (2 × 2), Ku, Cu (2 × 2), the static load, Co (2 × 2) and the input positions, and the places of the outputs and bodies, in the order of `DEFINITION.entries`, at the parameter values `p` (SI, in the order of `PARAMETERS`).
    pub fn assemble(p: &[f64], values: &mut [f64]) {
        let values = &mut values[..17];
        let t0 = f64::powi(p[2], 2);
        values[0] = p[0];
        values[1] = p[1];
        values[2] = 2.0 * p[4];
        values[3] = 2.0 * p[4] * t0;
        values[4] = 2.0 * p[3];
        values[5] = 2.0 * p[3] * t0;
        values[6] = p[3];
        values[7] = p[3];
        values[8] = p[2] * p[3];
        values[9] = -(p[2] * p[3]);
        values[10] = p[4];
        values[11] = p[4];
        values[12] = p[2] * p[4];
        values[13] = -(p[2] * p[4]);
        values[14] = p[0] * p[5];
        values[15] = 1.0;
        values[16] = p[2];
    }
}
pub use part_assemble::assemble;
/// Every non-zero entry of the matrices and the input positions, then the places of the outputs and bodies, with its expression.
static ENTRIES: [Entry; 17] = [
    Entry::new(Target::Matrix(MatrixKind::M, 0, 0), "m"),
    Entry::new(Target::Matrix(MatrixKind::M, 1, 1), "i_x"),
    Entry::new(Target::Matrix(MatrixKind::C, 0, 0), "2*c"),
    Entry::new(Target::Matrix(MatrixKind::C, 1, 1), "2*c*a^2"),
    Entry::new(Target::Matrix(MatrixKind::K, 0, 0), "2*k"),
    Entry::new(Target::Matrix(MatrixKind::K, 1, 1), "2*k*a^2"),
    Entry::new(Target::Matrix(MatrixKind::Ku, 0, 0), "k"),
    Entry::new(Target::Matrix(MatrixKind::Ku, 0, 1), "k"),
    Entry::new(Target::Matrix(MatrixKind::Ku, 1, 0), "a*k"),
    Entry::new(Target::Matrix(MatrixKind::Ku, 1, 1), "-a*k"),
    Entry::new(Target::Matrix(MatrixKind::Cu, 0, 0), "c"),
    Entry::new(Target::Matrix(MatrixKind::Cu, 0, 1), "c"),
    Entry::new(Target::Matrix(MatrixKind::Cu, 1, 0), "a*c"),
    Entry::new(Target::Matrix(MatrixKind::Cu, 1, 1), "-a*c"),
    Entry::new(Target::Matrix(MatrixKind::StaticLoad, 0, 0), "m*g"),
    Entry::new(Target::Matrix(MatrixKind::Co, 0, 0), "1"),
    Entry::new(Target::Matrix(MatrixKind::Co, 1, 1), "a"),
];
/// The non-zero entries of ∂/∂m, `DEFINITION.derivatives[0]`.
static DERIVATIVES_0: [DerivativeEntry; 1] = [
    DerivativeEntry::constant(Target::Matrix(MatrixKind::M, 0, 0), 1.0),
];
/// The non-zero entries of ∂/∂i_x, `DEFINITION.derivatives[1]`.
static DERIVATIVES_1: [DerivativeEntry; 1] = [
    DerivativeEntry::constant(Target::Matrix(MatrixKind::M, 1, 1), 1.0),
];
/// The non-zero entries of ∂/∂a, `DEFINITION.derivatives[2]`.
static DERIVATIVES_2: [DerivativeEntry; 7] = [
    DerivativeEntry::computed(Target::Matrix(MatrixKind::C, 1, 1), 0),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 1, 1), 1),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::Ku, 1, 0), 2),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::Ku, 1, 1), 3),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::Cu, 1, 0), 4),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::Cu, 1, 1), 5),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::Co, 1, 1), 1.0),
];
/// The non-zero entries of ∂/∂k, `DEFINITION.derivatives[3]`.
static DERIVATIVES_3: [DerivativeEntry; 6] = [
    DerivativeEntry::constant(Target::Matrix(MatrixKind::K, 0, 0), 2.0),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 1, 1), 0),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::Ku, 0, 0), 1.0),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::Ku, 0, 1), 1.0),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::Ku, 1, 0), 1),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::Ku, 1, 1), 2),
];
/// The non-zero entries of ∂/∂c, `DEFINITION.derivatives[4]`.
static DERIVATIVES_4: [DerivativeEntry; 6] = [
    DerivativeEntry::constant(Target::Matrix(MatrixKind::C, 0, 0), 2.0),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::C, 1, 1), 0),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::Cu, 0, 0), 1.0),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::Cu, 0, 1), 1.0),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::Cu, 1, 0), 1),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::Cu, 1, 1), 2),
];
