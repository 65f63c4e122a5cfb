// @generated from models/uniform_beam.lag by railride's codegen — do not edit
use ::model_abi::BodyPlace;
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
        name: "uniform_beam",
        description: "Free–free uniform beam on soft springs, its energies integrated along it (validation model)",
        declarations: Declarations {
            bodies: &[
                BodyPlace {
                    body: "beam",
                    sized: true,
                },
            ],
            ..Declarations::NONE
        },
        coordinates: &[
            CoordinateInfo {
                name: "z",
                description: "beam vertical displacement at its middle",
                body: "beam",
                motion: Motion::Vertical,
                bending_shape: &[],
            },
            CoordinateInfo {
                name: "ph",
                description: "beam pitch angle",
                body: "beam",
                motion: Motion::Pitch,
                bending_shape: &[],
            },
            CoordinateInfo {
                name: "q1",
                description: "beam first bending",
                body: "beam",
                motion: Motion::Bending,
                bending_shape: &[
                    2.0,
                    1.7095839066118632,
                    1.419690089477371,
                    1.1315774158599905,
                    0.8471826187528531,
                    0.5689829132919204,
                    0.29986043099116033,
                    0.0429696435734086,
                    -0.19839085829474,
                    -0.4209007357008736,
                    -0.6213328566901932,
                    -0.7966592600750286,
                    -0.9441465957302904,
                    -1.0614396034965163,
                    -1.1466313325003101,
                    -1.1983189821375886,
                    -1.215644458832525,
                    -1.1983189821375886,
                    -1.1466313325003101,
                    -1.061439603496515,
                    -0.9441465957302917,
                    -0.79665926007503,
                    -0.6213328566901932,
                    -0.4209007357008723,
                    -0.19839085829474,
                    0.04296964357341437,
                    0.29986043099116344,
                    0.5689829132919222,
                    0.847182618752857,
                    1.1315774158599865,
                    1.4196900894773776,
                    1.7095839066118685,
                    2.0,
                ],
            },
            CoordinateInfo {
                name: "q2",
                description: "beam second bending",
                body: "beam",
                motion: Motion::Bending,
                bending_shape: &[
                    2.0,
                    1.5090806171563094,
                    1.0219478395742474,
                    0.5472599187986051,
                    0.09738955913259573,
                    -0.3132904460853938,
                    -0.6700303478667142,
                    -0.9591841912134336,
                    -1.1694955741928554,
                    -1.2931396955512318,
                    -1.3264814903020339,
                    -1.2705219285878293,
                    -1.1310195620946217,
                    -0.9182910223368417,
                    -0.6467112382971916,
                    -0.33395049297078927,
                    0.000000000000003552713678800501,
                    0.3339504929708035,
                    0.6467112382971933,
                    0.9182910223368452,
                    1.131019562094636,
                    1.2705219285878258,
                    1.3264814903020437,
                    1.2931396955512469,
                    1.1694955741928368,
                    0.9591841912134669,
                    0.6700303478667706,
                    0.31329044608548884,
                    -0.09738955913252312,
                    -0.5472599187985452,
                    -1.0219478395741817,
                    -1.509080617156087,
                    -1.9999999999997726,
                ],
            },
        ],
        inputs: &[],
        outputs: &[
            OutputInfo {
                name: "middle_vertical",
                description: "beam vertical displacement at its middle",
                direction: Direction::Vertical,
                placed: true,
            },
        ],
        parameters: &PARAMETERS,
    },
    entries: &ENTRIES,
    assemble,
    derivatives: &[
        ParameterDerivatives {
            entries: &DERIVATIVES_0,
            compute: Some(d_l),
        },
        ParameterDerivatives {
            entries: &DERIVATIVES_1,
            compute: Some(d_mu),
        },
        ParameterDerivatives {
            entries: &DERIVATIVES_2,
            compute: Some(d_ei),
        },
        ParameterDerivatives {
            entries: &DERIVATIVES_3,
            compute: Some(d_k_s),
        },
    ],
    source_sha256: "a33ad0e3f5e04d8c993f0c48eb2a327c65436e4ccd0d0d13aeec3d138c527337",
};
/// The parameters in the model's order (the order of `p` in every function), as the model
/// file declares them.
pub const PARAMETERS: [ParameterInfo; 4] = [
    ParameterInfo {
        name: "l",
        default: 20.0,
        unit: "m",
        dimension: Dimension::new(0, 1, 0),
        written: "20 m",
        written_unit: "m",
        range: Interval::POSITIVE,
        description: "beam length",
        source: "validation model",
    },
    ParameterInfo {
        name: "mu",
        default: 1500.0,
        unit: "kg/m",
        dimension: Dimension::new(1, -1, 0),
        written: "1500 kg/m",
        written_unit: "kg/m",
        range: Interval::POSITIVE,
        description: "mass per length",
        source: "validation model",
    },
    ParameterInfo {
        name: "ei",
        default: 3000000000.0,
        unit: "N*m^2",
        dimension: Dimension::new(1, 3, -2),
        written: "3e9 N*m^2",
        written_unit: "N*m^2",
        range: Interval::POSITIVE,
        description: "bending stiffness",
        source: "validation model",
    },
    ParameterInfo {
        name: "k_s",
        default: 1.0,
        unit: "N/m",
        dimension: Dimension::new(1, 0, -2),
        written: "1 N/m",
        written_unit: "N/m",
        range: Interval::NON_NEGATIVE,
        description: "stiffness of each soft spring",
        source: "validation model",
    },
];
/// Parameter values in SI units, for tests and programs that set them by name.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    /// beam length, m (model file: 20 m; validation model)
    pub l: f64,
    /// mass per length, kg/m (model file: 1500 kg/m; validation model)
    pub mu: f64,
    /// bending stiffness, N*m^2 (model file: 3e9 N*m^2; validation model)
    pub ei: f64,
    /// stiffness of each soft spring, N/m (model file: 1 N/m; validation model)
    pub k_s: f64,
}
impl Params {
    /// The values of the model file.
    pub const DEFAULTS: Params = Params {
        l: PARAMETERS[0].default,
        mu: PARAMETERS[1].default,
        ei: PARAMETERS[2].default,
        k_s: PARAMETERS[3].default,
    };
    /// The values in the model's order, as `runtime::Model::with_values` takes them.
    pub fn values(&self) -> Vec<f64> {
        vec![self.l, self.mu, self.ei, self.k_s]
    }
}
#[allow(non_snake_case)]
mod part_d_l {
    /// The entries of ∂/∂l that depend on the parameters, at `p`, in the slots of their `DerivativeEntry::computed`.
    pub fn d_l(p: &[f64], values: &mut [f64]) {
        let values = &mut values[..15];
        values[0] = p[1];
        values[1] = -(0.00000000039386343882912594 * p[1]);
        values[2] = 0.000000000000015212245643748063 * p[1];
        values[3] = p[1] * f64::powi(p[0], 2) / 4.0;
        values[4] = -(0.00000000000000038026327670320423 * p[0] * p[1]);
        values[5] = -(0.000000011501251025978294 * p[0] * p[1]);
        values[6] = 0.999999990547084 * p[1];
        values[7] = 0.000000000000020860386213704747 * p[1];
        values[8] = 0.9999998785113106 * p[1];
        values[9] = p[0] * p[3] / 4.0;
        values[10] = -(0.00000000000000011396546676806856 * p[3]);
        values[11] = -(0.5847477870964243 * p[3]);
        values[12] = -(1501.6916815625723 * p[2] / f64::powi(p[0], 4));
        values[13] = -(0.00000000000639034256840203 * p[2] / f64::powi(p[0], 4));
        values[14] = -(11410.608931221404 * p[2] / f64::powi(p[0], 4));
    }
}
pub use part_d_l::d_l;
#[allow(non_snake_case)]
mod part_d_mu {
    /// The entries of ∂/∂mu that depend on the parameters, at `p`, in the slots of their `DerivativeEntry::computed`.
    pub fn d_mu(p: &[f64], values: &mut [f64]) {
        let values = &mut values[..9];
        let t0 = f64::powi(p[0], 2);
        values[0] = p[0];
        values[1] = -(0.00000000039386343882912594 * p[0]);
        values[2] = 0.000000000000015212245643748063 * p[0];
        values[3] = f64::powi(p[0], 3) / 12.0;
        values[4] = -(0.00000000000000019013163835160212 * t0);
        values[5] = -(0.000000005750625512989147 * t0);
        values[6] = 0.999999990547084 * p[0];
        values[7] = 0.000000000000020860386213704747 * p[0];
        values[8] = 0.9999998785113106 * p[0];
    }
}
pub use part_d_mu::d_mu;
#[allow(non_snake_case)]
mod part_d_ei {
    /// The entries of ∂/∂ei that depend on the parameters, at `p`, in the slots of their `DerivativeEntry::computed`.
    pub fn d_ei(p: &[f64], values: &mut [f64]) {
        let values = &mut values[..3];
        values[0] = 500.5638938541908 / f64::powi(p[0], 3);
        values[1] = 0.0000000000021301141894673434 / f64::powi(p[0], 3);
        values[2] = 3803.536310407135 / f64::powi(p[0], 3);
    }
}
pub use part_d_ei::d_ei;
#[allow(non_snake_case)]
mod part_d_k_s {
    /// The entries of ∂/∂k_s that depend on the parameters, at `p`, in the slots of their `DerivativeEntry::computed`.
    pub fn d_k_s(p: &[f64], values: &mut [f64]) {
        let values = &mut values[..3];
        values[0] = f64::powi(p[0], 2) / 8.0;
        values[1] = -(0.00000000000000011396546676806856 * p[0]);
        values[2] = -(0.5847477870964243 * p[0]);
    }
}
pub use part_d_k_s::d_k_s;
mod part_assemble {
    /// Sets the values of the non-zero entries of M, C, K (4 × 4), Ku, Cu (4 × 0), the static load, Co (1 × 4) and the input positions, and the places of the outputs and bodies, in the order of `DEFINITION.entries`, at the parameter values `p` (SI, in the order of `PARAMETERS`).
    pub fn assemble(p: &[f64], values: &mut [f64]) {
        let values = &mut values[..35];
        let t0 = -(0.00000000039386343882912594 * p[0] * p[1]);
        let t1 = 0.000000000000015212245643748063 * p[0] * p[1];
        let t2 = f64::powi(p[0], 2);
        let t3 = -(0.00000000000000019013163835160212 * p[1] * t2);
        let t4 = -(0.000000005750625512989147 * p[1] * t2);
        let t5 = 0.000000000000020860386213704747 * p[0] * p[1];
        let t6 = -(0.39678171658947897 * p[3]);
        let t7 = -(0.00000000000001405134753243352 * p[3]);
        let t8 = -(0.00000000000000011396546676806856 * p[0] * p[3]);
        let t9 = -(0.5847477870964243 * p[0] * p[3]);
        let t10 = 0.0000000000000033207873331414695 * p[3];
        let t11 = 0.0000000000021301141894673434 * p[2] / f64::powi(p[0], 3);
        let t12 = t10 + t11;
        values[0] = p[0] * p[1];
        values[1] = t0;
        values[2] = t1;
        values[3] = p[1] * f64::powi(p[0], 3) / 12.0;
        values[4] = t3;
        values[5] = t4;
        values[6] = t0;
        values[7] = t3;
        values[8] = 0.999999990547084 * p[0] * p[1];
        values[9] = t5;
        values[10] = t1;
        values[11] = t4;
        values[12] = t5;
        values[13] = 0.9999998785113106 * p[0] * p[1];
        values[14] = 2.0 * p[3];
        values[15] = t6;
        values[16] = t7;
        values[17] = p[3] * t2 / 8.0;
        values[18] = t8;
        values[19] = t9;
        values[20] = t6;
        values[21] = t8;
        values[22] = 0.07871786530984681 * p[3]
            + 500.5638938541908 * p[2] / f64::powi(p[0], 3);
        values[23] = t12;
        values[24] = t7;
        values[25] = t9;
        values[26] = t12;
        values[27] = 2.735439796113321 * p[3]
            + 3803.536310407135 * p[2] / f64::powi(p[0], 3);
        values[28] = 1.0;
        values[29] = -1.215644458832524;
        values[30] = 0.0000000000000023100717403087122;
        values[31] = 0.0;
        values[32] = p[0];
        values[33] = 0.3;
        values[34] = 0.5;
    }
}
pub use part_assemble::assemble;
/// Every non-zero entry of the matrices and the input positions, then the places of the outputs and bodies, with its expression.
static ENTRIES: [Entry; 35] = [
    Entry::new(Target::Matrix(MatrixKind::M, 0, 0), "l*mu"),
    Entry::new(
        Target::Matrix(MatrixKind::M, 0, 2),
        "-738493947804611184886763*l*mu/1875000000000000000000000000000000",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::M, 0, 3),
        "14261480291013808892683*l*mu/937500000000000000000000000000000000",
    ),
    Entry::new(Target::Matrix(MatrixKind::M, 1, 1), "mu*l^3/12"),
    Entry::new(
        Target::Matrix(MatrixKind::M, 1, 2),
        "-11883227396975132351*mu*l^2/62500000000000000000000000000000000",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::M, 1, 3),
        "-2246338091011385411125835973*mu*l^2/390625000000000000000000000000000000",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::M, 2, 0),
        "-738493947804611184886763*l*mu/1875000000000000000000000000000000",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::M, 2, 1),
        "-11883227396975132351*mu*l^2/62500000000000000000000000000000000",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::M, 2, 2),
        "374999996455156500515067122515598991583137657623484298757204089091*l*mu/375000000000000000000000000000000000000000000000000000000000000000",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::M, 2, 3),
        "130377413835654667628389520557106338162940267798718827*l*mu/6250000000000000000000000000000000000000000000000000000000000000000",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::M, 3, 0),
        "14261480291013808892683*l*mu/937500000000000000000000000000000000",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::M, 3, 1),
        "-2246338091011385411125835973*mu*l^2/390625000000000000000000000000000000",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::M, 3, 2),
        "130377413835654667628389520557106338162940267798718827*l*mu/6250000000000000000000000000000000000000000000000000000000000000000",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::M, 3, 3),
        "93749988610435367787228136674043170885089772695518994836159406467624817*l*mu/93750000000000000000000000000000000000000000000000000000000000000000000",
    ),
    Entry::new(Target::Matrix(MatrixKind::K, 0, 0), "2*k_s"),
    Entry::new(
        Target::Matrix(MatrixKind::K, 0, 2),
        "-19839085829473949680598609960667*k_s/50000000000000000000000000000000",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::K, 0, 3),
        "-140513475324335203*k_s/10000000000000000000000000000000",
    ),
    Entry::new(Target::Matrix(MatrixKind::K, 1, 1), "k_s*l^2/8"),
    Entry::new(
        Target::Matrix(MatrixKind::K, 1, 2),
        "-22793093353613713*l*k_s/200000000000000000000000000000000",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::K, 1, 3),
        "-23389911483856971404354799979813*l*k_s/40000000000000000000000000000000",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::K, 2, 0),
        "-19839085829473949680598609960667*k_s/50000000000000000000000000000000",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::K, 2, 1),
        "-22793093353613713*l*k_s/200000000000000000000000000000000",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::K, 2, 2),
        "196794663274617037012635273257896451839738378988070511654365629*k_s/2500000000000000000000000000000000000000000000000000000000000000 + 954749858578092148251647381547045690235367824693885938882427741156304592737701268654225716335646476484938501912752480381409*ei/(1907348632812500000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000*l^3)",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::K, 2, 3),
        "332078733314146941589871039877666983277875343607*k_s/100000000000000000000000000000000000000000000000000000000000000 + 13001185238448140582979438885825889872865135640845510178336741149299791914747366312925137929880922018514844865193*ei/(6103515625000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000*l^3)",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::K, 3, 0),
        "-140513475324335203*k_s/10000000000000000000000000000000",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::K, 3, 1),
        "-23389911483856971404354799979813*l*k_s/40000000000000000000000000000000",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::K, 3, 2),
        "332078733314146941589871039877666983277875343607*k_s/100000000000000000000000000000000000000000000000000000000000000 + 13001185238448140582979438885825889872865135640845510178336741149299791914747366312925137929880922018514844865193*ei/(6103515625000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000*l^3)",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::K, 3, 3),
        "273543979611332114936188172257809194311442738771246739556283089*k_s/100000000000000000000000000000000000000000000000000000000000000 + 7428781856263934757645588608018768020686131499251103736593024671159333926751341410753518692560867526164403942861426281093188890417019*ei/(1953125000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000*l^3)",
    ),
    Entry::new(Target::Matrix(MatrixKind::Co, 0, 0), "1"),
    Entry::new(
        Target::Matrix(MatrixKind::Co, 0, 2),
        "-6078222294162619563918193864271/5000000000000000000000000000000",
    ),
    Entry::new(
        Target::Matrix(MatrixKind::Co, 0, 3),
        "11550358701543561/5000000000000000000000000000000",
    ),
    Entry::new(Target::OutputPosition(0), "0"),
    Entry::new(Target::BodySize(0, 0), "l"),
    Entry::new(Target::BodySize(0, 1), "3/10"),
    Entry::new(Target::BodySize(0, 2), "1/2"),
];
/// The non-zero entries of ∂/∂l, `DEFINITION.derivatives[0]`.
static DERIVATIVES_0: [DerivativeEntry; 23] = [
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 0, 0), 0),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 0, 2), 1),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 0, 3), 2),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 1, 1), 3),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 1, 2), 4),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 1, 3), 5),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 2, 0), 1),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 2, 1), 4),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 2, 2), 6),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 2, 3), 7),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 3, 0), 2),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 3, 1), 5),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 3, 2), 7),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 3, 3), 8),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 1, 1), 9),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 1, 2), 10),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 1, 3), 11),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 2, 1), 10),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 2, 2), 12),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 2, 3), 13),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 3, 1), 11),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 3, 2), 13),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 3, 3), 14),
];
/// The non-zero entries of ∂/∂mu, `DEFINITION.derivatives[1]`.
static DERIVATIVES_1: [DerivativeEntry; 14] = [
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 0, 0), 0),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 0, 2), 1),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 0, 3), 2),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 1, 1), 3),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 1, 2), 4),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 1, 3), 5),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 2, 0), 1),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 2, 1), 4),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 2, 2), 6),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 2, 3), 7),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 3, 0), 2),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 3, 1), 5),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 3, 2), 7),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::M, 3, 3), 8),
];
/// The non-zero entries of ∂/∂ei, `DEFINITION.derivatives[2]`.
static DERIVATIVES_2: [DerivativeEntry; 4] = [
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 2, 2), 0),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 2, 3), 1),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 3, 2), 1),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 3, 3), 2),
];
/// The non-zero entries of ∂/∂k_s, `DEFINITION.derivatives[3]`.
static DERIVATIVES_3: [DerivativeEntry; 14] = [
    DerivativeEntry::constant(Target::Matrix(MatrixKind::K, 0, 0), 2.0),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::K, 0, 2), -0.39678171658947897),
    DerivativeEntry::constant(
        Target::Matrix(MatrixKind::K, 0, 3),
        -0.00000000000001405134753243352,
    ),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 1, 1), 0),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 1, 2), 1),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 1, 3), 2),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::K, 2, 0), -0.39678171658947897),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 2, 1), 1),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::K, 2, 2), 0.07871786530984681),
    DerivativeEntry::constant(
        Target::Matrix(MatrixKind::K, 2, 3),
        0.0000000000000033207873331414695,
    ),
    DerivativeEntry::constant(
        Target::Matrix(MatrixKind::K, 3, 0),
        -0.00000000000001405134753243352,
    ),
    DerivativeEntry::computed(Target::Matrix(MatrixKind::K, 3, 1), 2),
    DerivativeEntry::constant(
        Target::Matrix(MatrixKind::K, 3, 2),
        0.0000000000000033207873331414695,
    ),
    DerivativeEntry::constant(Target::Matrix(MatrixKind::K, 3, 3), 2.735439796113321),
];
