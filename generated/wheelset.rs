// @generated from models/wheelset.lag by railride's codegen — do not edit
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
    derivative_functions: &[
        None,
        None,
        Some(d_i_wy),
        None,
        Some(d_k_z),
        Some(d_c_z),
        None,
        None,
        Some(d_k_x),
        Some(d_t_w),
        Some(d_a),
        Some(d_r0),
        Some(d_conicity),
        Some(d_f11),
        Some(d_f12),
        Some(d_f22),
        Some(d_f33),
        Some(d_k_t),
        Some(d_c_t),
        Some(d_axle_load),
        Some(d_speed),
        None,
    ],
    info: ModelInfo {
        name: "wheelset",
        description: "One wheel axle on primary springs to a fixed frame, with linear creep",
        declarations: Declarations {
            running_speed: Some(20),
            ..Declarations::NONE
        },
        coordinates: &[
            CoordinateInfo {
                name: "y",
                description: "axle lateral displacement",
                body: "wheel axle",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z",
                description: "axle vertical displacement",
                body: "wheel axle",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th",
                description: "axle roll angle",
                body: "wheel axle",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ps",
                description: "axle yaw angle",
                body: "wheel axle",
                motion: Motion::Yaw,
            },
        ],
        inputs: &[
            InputInfo {
                name: "zr",
                description: "vertical track irregularity",
                kind: TrackInput::Vertical,
            },
            InputInfo {
                name: "yr",
                description: "lateral track irregularity (alignment)",
                kind: TrackInput::Lateral,
            },
        ],
        outputs: &[
            OutputInfo {
                name: "axle_lateral",
                description: "axle lateral displacement",
                direction: Direction::Lateral,
            },
            OutputInfo {
                name: "axle_vertical",
                description: "axle vertical displacement",
                direction: Direction::Vertical,
            },
        ],
        symbolic_text: &[
            "M 0 0 m_w",
            "M 1 1 m_w",
            "M 2 2 i_wx",
            "M 3 3 i_wz",
            "C 0 0 2*c_y + 2*f11/speed",
            "C 0 3 2*f12/speed",
            "C 1 1 2*c_t + 4*c_z",
            "C 2 2 2*c_t*a^2 + 4*c_z*t_w^2",
            "C 2 3 -i_wy*speed/r0",
            "C 3 0 -2*f12/speed",
            "C 3 2 i_wy*speed/r0",
            "C 3 3 2*f22/speed + 2*f33*a^2/speed",
            "K 0 0 2*k_y + conicity*axle_load/a",
            "K 0 3 -2*f11",
            "K 1 1 2*k_t + 4*k_z",
            "K 2 2 2*k_t*a^2 + 4*k_z*t_w^2",
            "K 3 0 2*a*conicity*f33/r0",
            "K 3 3 -a*conicity*axle_load + 2*k_x*t_w^2 + 2*f12",
            "Ku 0 1 conicity*axle_load/a",
            "Ku 1 0 2*k_t",
            "Ku 3 1 2*a*conicity*f33/r0",
            "Cu 0 1 2*f11/speed",
            "Cu 1 0 2*c_t",
            "Cu 3 1 -2*f12/speed",
            "static_load 1 0 m_w*g",
            "Co 0 0 1",
            "Co 1 1 1",
        ],
        parameter_data: &[
            (
                "Table 1",
                (0, "m_w"),
                (1600.0, "kg"),
                Interval::POSITIVE,
                ("1600 kg", "wheel axle mass"),
            ),
            (
                "Table 1",
                (1, "i_wx"),
                (1271.0, "kg*m^2"),
                Interval::POSITIVE,
                ("1271 kg*m^2", "wheel axle roll inertia"),
            ),
            (
                "Table 1",
                (2, "i_wy"),
                (117.0, "kg*m^2"),
                Interval::POSITIVE,
                ("117 kg*m^2", "wheel axle spin inertia"),
            ),
            (
                "Table 1",
                (3, "i_wz"),
                (1271.0, "kg*m^2"),
                Interval::POSITIVE,
                ("1271 kg*m^2", "wheel axle yaw inertia"),
            ),
            (
                "Table 1",
                (4, "k_z"),
                (264540.0, "N/m"),
                Interval::NON_NEGATIVE,
                ("0.26454 MN/m", "primary vertical stiffness, each of four"),
            ),
            (
                "Table 1",
                (5, "c_z"),
                (20600.0, "N*s/m"),
                Interval::NON_NEGATIVE,
                ("0.0206 MN*s/m", "primary vertical damping, each of four"),
            ),
            (
                "Table 1",
                (6, "k_y"),
                (11500000.0, "N/m"),
                Interval::NON_NEGATIVE,
                ("11.5 MN/m", "primary lateral stiffness, each of two"),
            ),
            (
                "Table 1",
                (7, "c_y"),
                (500000.0, "N*s/m"),
                Interval::NON_NEGATIVE,
                ("0.5 MN*s/m", "primary lateral damping, each of two"),
            ),
            (
                "assumed: coil springs shear alike in x and y",
                (8, "k_x"),
                (11500000.0, "N/m"),
                Interval::NON_NEGATIVE,
                ("11.5 MN/m", "primary longitudinal stiffness, each of two"),
            ),
            (
                "Table 1",
                (9, "t_w"),
                (1.079, "m"),
                Interval::POSITIVE,
                ("1.079 m", "lateral arm of the primary springs"),
            ),
            (
                "Table 1",
                (10, "a"),
                (0.871, "m"),
                Interval::POSITIVE,
                ("0.871 m", "half contact-point spacing"),
            ),
            (
                "assumed: new 915 mm wheel",
                (11, "r0"),
                (0.4575, "m"),
                Interval::POSITIVE,
                ("0.4575 m", "rolling radius"),
            ),
            (
                "Table 1",
                (12, "conicity"),
                (0.15, ""),
                Interval::NON_NEGATIVE,
                ("0.15", "effective conicity"),
            ),
            (
                "Table 1",
                (13, "f11"),
                (7584800.0, "N"),
                Interval::NON_NEGATIVE,
                ("7.5848e6 N", "lateral creep coefficient"),
            ),
            (
                "Table 1",
                (14, "f12"),
                (15334.0, "N*m"),
                Interval::NON_NEGATIVE,
                ("1.5334e4 N*m", "lateral/spin creep coefficient"),
            ),
            (
                "Table 1",
                (15, "f22"),
                (61.56, "N*m^2"),
                Interval::NON_NEGATIVE,
                ("61.56 N*m^2", "spin creep coefficient"),
            ),
            (
                "Table 1",
                (16, "f33"),
                (8660500.0, "N"),
                Interval::NON_NEGATIVE,
                ("8.6605e6 N", "longitudinal creep coefficient"),
            ),
            (
                "assumed: pad, ballast and subgrade in series",
                (17, "k_t"),
                (31200000.0, "N/m"),
                Interval::NON_NEGATIVE,
                ("31.2 MN/m", "track vertical stiffness under one wheel"),
            ),
            (
                "assumed: pad, ballast and subgrade in series",
                (18, "c_t"),
                (14100.0, "N*s/m"),
                Interval::NON_NEGATIVE,
                ("14.1 kN*s/m", "track vertical damping under one wheel"),
            ),
            (
                "assumed: a quarter of the Rajdhani coach",
                (19, "axle_load"),
                (113000.0, "N"),
                Interval::NON_NEGATIVE,
                ("113 kN", "vertical load on the axle"),
            ),
            (
                "the paper's running speed",
                (20, "speed"),
                (36.111111111111114, "m/s"),
                Interval::POSITIVE,
                ("130 km/h", "running speed"),
            ),
            (
                "standard gravity",
                (21, "g"),
                (9.81, "m/s^2"),
                Interval::NON_NEGATIVE,
                ("9.81 m/s^2", "gravitational acceleration"),
            ),
        ],
    },
    derivative_constants: &[
        "M 0 0 1; M 1 1 1",
        "M 2 2 1",
        "",
        "M 3 3 1",
        "K 1 1 4",
        "C 1 1 4",
        "K 0 0 2",
        "C 0 0 2",
        "",
        "",
        "",
        "",
        "",
        "K 0 3 -2",
        "K 3 3 2",
        "",
        "",
        "K 1 1 2; Ku 1 0 2",
        "C 1 1 2; Cu 1 0 2",
        "",
        "",
        "",
    ],
};
/// Parameter values in SI units, for tests and programs that set them by name.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    /// wheel axle mass, kg (model file: 1600 kg; Table 1)
    pub m_w: f64,
    /// wheel axle roll inertia, kg*m^2 (model file: 1271 kg*m^2; Table 1)
    pub i_wx: f64,
    /// wheel axle spin inertia, kg*m^2 (model file: 117 kg*m^2; Table 1)
    pub i_wy: f64,
    /// wheel axle yaw inertia, kg*m^2 (model file: 1271 kg*m^2; Table 1)
    pub i_wz: f64,
    /// primary vertical stiffness, each of four, N/m (model file: 0.26454 MN/m; Table 1)
    pub k_z: f64,
    /// primary vertical damping, each of four, N*s/m (model file: 0.0206 MN*s/m; Table 1)
    pub c_z: f64,
    /// primary lateral stiffness, each of two, N/m (model file: 11.5 MN/m; Table 1)
    pub k_y: f64,
    /// primary lateral damping, each of two, N*s/m (model file: 0.5 MN*s/m; Table 1)
    pub c_y: f64,
    /// primary longitudinal stiffness, each of two, N/m (model file: 11.5 MN/m; assumed: coil springs shear alike in x and y)
    pub k_x: f64,
    /// lateral arm of the primary springs, m (model file: 1.079 m; Table 1)
    pub t_w: f64,
    /// half contact-point spacing, m (model file: 0.871 m; Table 1)
    pub a: f64,
    /// rolling radius, m (model file: 0.4575 m; assumed: new 915 mm wheel)
    pub r0: f64,
    /// effective conicity, 1 (model file: 0.15; Table 1)
    pub conicity: f64,
    /// lateral creep coefficient, N (model file: 7.5848e6 N; Table 1)
    pub f11: f64,
    /// lateral/spin creep coefficient, N*m (model file: 1.5334e4 N*m; Table 1)
    pub f12: f64,
    /// spin creep coefficient, N*m^2 (model file: 61.56 N*m^2; Table 1)
    pub f22: f64,
    /// longitudinal creep coefficient, N (model file: 8.6605e6 N; Table 1)
    pub f33: f64,
    /// track vertical stiffness under one wheel, N/m (model file: 31.2 MN/m; assumed: pad, ballast and subgrade in series)
    pub k_t: f64,
    /// track vertical damping under one wheel, N*s/m (model file: 14.1 kN*s/m; assumed: pad, ballast and subgrade in series)
    pub c_t: f64,
    /// vertical load on the axle, N (model file: 113 kN; assumed: a quarter of the Rajdhani coach)
    pub axle_load: f64,
    /// running speed, m/s (model file: 130 km/h; the paper's running speed)
    pub speed: f64,
    /// gravitational acceleration, m/s^2 (model file: 9.81 m/s^2; standard gravity)
    pub g: f64,
}
impl Params {
    /// The values of the model file.
    pub const DEFAULTS: Params = Params {
        m_w: 1600.0,
        i_wx: 1271.0,
        i_wy: 117.0,
        i_wz: 1271.0,
        k_z: 264540.0,
        c_z: 20600.0,
        k_y: 11500000.0,
        c_y: 500000.0,
        k_x: 11500000.0,
        t_w: 1.079,
        a: 0.871,
        r0: 0.4575,
        conicity: 0.15,
        f11: 7584800.0,
        f12: 15334.0,
        f22: 61.56,
        f33: 8660500.0,
        k_t: 31200000.0,
        c_t: 14100.0,
        axle_load: 113000.0,
        speed: 36.111111111111114,
        g: 9.81,
    };
    /// The values in the model's order, as `runtime::Model::with_values` takes them.
    pub fn values(&self) -> Vec<f64> {
        vec![
            self.m_w, self.i_wx, self.i_wy, self.i_wz, self.k_z, self.c_z, self.k_y, self
            .c_y, self.k_x, self.t_w, self.a, self.r0, self.conicity, self.f11, self.f12,
            self.f22, self.f33, self.k_t, self.c_t, self.axle_load, self.speed, self.g
        ]
    }
}
#[allow(non_snake_case)]
mod part_d_i_wy {
    use super::*;
    /// The entries of ∂/∂i_wy that depend on the parameters, at `p`.
    pub fn d_i_wy(p: &[f64], d: &mut Derivatives) {
        d.set(
            &[
                (MatrixKind::C, 2, 3, -(p[20] / p[11])),
                (MatrixKind::C, 3, 2, p[20] / p[11]),
            ],
        );
    }
}
pub use part_d_i_wy::d_i_wy;
#[allow(non_snake_case)]
mod part_d_k_z {
    use super::*;
    /// The entries of ∂/∂k_z that depend on the parameters, at `p`.
    pub fn d_k_z(p: &[f64], d: &mut Derivatives) {
        d.set(&[(MatrixKind::K, 2, 2, 4.0 * f64::powi(p[9], 2))]);
    }
}
pub use part_d_k_z::d_k_z;
#[allow(non_snake_case)]
mod part_d_c_z {
    use super::*;
    /// The entries of ∂/∂c_z that depend on the parameters, at `p`.
    pub fn d_c_z(p: &[f64], d: &mut Derivatives) {
        d.set(&[(MatrixKind::C, 2, 2, 4.0 * f64::powi(p[9], 2))]);
    }
}
pub use part_d_c_z::d_c_z;
#[allow(non_snake_case)]
mod part_d_k_x {
    use super::*;
    /// The entries of ∂/∂k_x that depend on the parameters, at `p`.
    pub fn d_k_x(p: &[f64], d: &mut Derivatives) {
        d.set(&[(MatrixKind::K, 3, 3, 2.0 * f64::powi(p[9], 2))]);
    }
}
pub use part_d_k_x::d_k_x;
#[allow(non_snake_case)]
mod part_d_t_w {
    use super::*;
    /// The entries of ∂/∂t_w that depend on the parameters, at `p`.
    pub fn d_t_w(p: &[f64], d: &mut Derivatives) {
        d.set(
            &[
                (MatrixKind::C, 2, 2, 8.0 * p[5] * p[9]),
                (MatrixKind::K, 2, 2, 8.0 * p[4] * p[9]),
                (MatrixKind::K, 3, 3, 4.0 * p[8] * p[9]),
            ],
        );
    }
}
pub use part_d_t_w::d_t_w;
#[allow(non_snake_case)]
mod part_d_a {
    use super::*;
    /// The entries of ∂/∂a that depend on the parameters, at `p`.
    pub fn d_a(p: &[f64], d: &mut Derivatives) {
        let t0 = -(p[12] * p[19] / f64::powi(p[10], 2));
        let t1 = 2.0 * p[12] * p[16] / p[11];
        d.set(
            &[
                (MatrixKind::C, 2, 2, 4.0 * p[10] * p[18]),
                (MatrixKind::C, 3, 3, 4.0 * p[10] * p[16] / p[20]),
                (MatrixKind::K, 0, 0, t0),
                (MatrixKind::K, 2, 2, 4.0 * p[10] * p[17]),
                (MatrixKind::K, 3, 0, t1),
                (MatrixKind::K, 3, 3, -(p[12] * p[19])),
                (MatrixKind::Ku, 0, 1, t0),
                (MatrixKind::Ku, 3, 1, t1),
            ],
        );
    }
}
pub use part_d_a::d_a;
#[allow(non_snake_case)]
mod part_d_r0 {
    use super::*;
    /// The entries of ∂/∂r0 that depend on the parameters, at `p`.
    pub fn d_r0(p: &[f64], d: &mut Derivatives) {
        let t0 = -(2.0 * p[10] * p[12] * p[16] / f64::powi(p[11], 2));
        d.set(
            &[
                (MatrixKind::C, 2, 3, p[2] * p[20] / f64::powi(p[11], 2)),
                (MatrixKind::C, 3, 2, -(p[2] * p[20] / f64::powi(p[11], 2))),
                (MatrixKind::K, 3, 0, t0),
                (MatrixKind::Ku, 3, 1, t0),
            ],
        );
    }
}
pub use part_d_r0::d_r0;
#[allow(non_snake_case)]
mod part_d_conicity {
    use super::*;
    /// The entries of ∂/∂conicity that depend on the parameters, at `p`.
    pub fn d_conicity(p: &[f64], d: &mut Derivatives) {
        let t0 = p[19] / p[10];
        let t1 = 2.0 * p[10] * p[16] / p[11];
        d.set(
            &[
                (MatrixKind::K, 0, 0, t0),
                (MatrixKind::K, 3, 0, t1),
                (MatrixKind::K, 3, 3, -(p[10] * p[19])),
                (MatrixKind::Ku, 0, 1, t0),
                (MatrixKind::Ku, 3, 1, t1),
            ],
        );
    }
}
pub use part_d_conicity::d_conicity;
#[allow(non_snake_case)]
mod part_d_f11 {
    use super::*;
    /// The entries of ∂/∂f11 that depend on the parameters, at `p`.
    pub fn d_f11(p: &[f64], d: &mut Derivatives) {
        let t0 = 2.0 / p[20];
        d.set(&[(MatrixKind::C, 0, 0, t0), (MatrixKind::Cu, 0, 1, t0)]);
    }
}
pub use part_d_f11::d_f11;
#[allow(non_snake_case)]
mod part_d_f12 {
    use super::*;
    /// The entries of ∂/∂f12 that depend on the parameters, at `p`.
    pub fn d_f12(p: &[f64], d: &mut Derivatives) {
        let t0 = -(2.0 / p[20]);
        d.set(
            &[
                (MatrixKind::C, 0, 3, 2.0 / p[20]),
                (MatrixKind::C, 3, 0, t0),
                (MatrixKind::Cu, 3, 1, t0),
            ],
        );
    }
}
pub use part_d_f12::d_f12;
#[allow(non_snake_case)]
mod part_d_f22 {
    use super::*;
    /// The entries of ∂/∂f22 that depend on the parameters, at `p`.
    pub fn d_f22(p: &[f64], d: &mut Derivatives) {
        d.set(&[(MatrixKind::C, 3, 3, 2.0 / p[20])]);
    }
}
pub use part_d_f22::d_f22;
#[allow(non_snake_case)]
mod part_d_f33 {
    use super::*;
    /// The entries of ∂/∂f33 that depend on the parameters, at `p`.
    pub fn d_f33(p: &[f64], d: &mut Derivatives) {
        let t0 = 2.0 * p[10] * p[12] / p[11];
        d.set(
            &[
                (MatrixKind::C, 3, 3, 2.0 * f64::powi(p[10], 2) / p[20]),
                (MatrixKind::K, 3, 0, t0),
                (MatrixKind::Ku, 3, 1, t0),
            ],
        );
    }
}
pub use part_d_f33::d_f33;
#[allow(non_snake_case)]
mod part_d_k_t {
    use super::*;
    /// The entries of ∂/∂k_t that depend on the parameters, at `p`.
    pub fn d_k_t(p: &[f64], d: &mut Derivatives) {
        d.set(&[(MatrixKind::K, 2, 2, 2.0 * f64::powi(p[10], 2))]);
    }
}
pub use part_d_k_t::d_k_t;
#[allow(non_snake_case)]
mod part_d_c_t {
    use super::*;
    /// The entries of ∂/∂c_t that depend on the parameters, at `p`.
    pub fn d_c_t(p: &[f64], d: &mut Derivatives) {
        d.set(&[(MatrixKind::C, 2, 2, 2.0 * f64::powi(p[10], 2))]);
    }
}
pub use part_d_c_t::d_c_t;
#[allow(non_snake_case)]
mod part_d_axle_load {
    use super::*;
    /// The entries of ∂/∂axle_load that depend on the parameters, at `p`.
    pub fn d_axle_load(p: &[f64], d: &mut Derivatives) {
        let t0 = p[12] / p[10];
        d.set(
            &[
                (MatrixKind::K, 0, 0, t0),
                (MatrixKind::K, 3, 3, -(p[10] * p[12])),
                (MatrixKind::Ku, 0, 1, t0),
            ],
        );
    }
}
pub use part_d_axle_load::d_axle_load;
#[allow(non_snake_case)]
mod part_d_speed {
    use super::*;
    /// The entries of ∂/∂speed that depend on the parameters, at `p`.
    pub fn d_speed(p: &[f64], d: &mut Derivatives) {
        let t0 = -(2.0 * p[13] / f64::powi(p[20], 2));
        let t1 = 2.0 * p[14] / f64::powi(p[20], 2);
        d.set(
            &[
                (MatrixKind::C, 0, 0, t0),
                (MatrixKind::C, 0, 3, -t1),
                (MatrixKind::C, 2, 3, -(p[2] / p[11])),
                (MatrixKind::C, 3, 0, t1),
                (MatrixKind::C, 3, 2, p[2] / p[11]),
                (
                    MatrixKind::C,
                    3,
                    3,
                    -2.0 * p[15] / f64::powi(p[20], 2)
                        - 2.0 * p[16] * f64::powi(p[10], 2) / f64::powi(p[20], 2),
                ),
                (MatrixKind::Cu, 0, 1, t0),
                (MatrixKind::Cu, 3, 1, t1),
            ],
        );
    }
}
pub use part_d_speed::d_speed;
mod part_matrices {
    use super::*;
    /// Sets the non-zero entries of M, C, K (4 × 4), Ku, Cu (4 × 2), the static load, Co (2 × 4) and the input positions in zeroed `out`, at the parameter values `p` (SI, in the order of `Params`).
    pub fn matrices(p: &[f64], out: &mut Matrices) {
        let t0 = 2.0 * p[13] / p[20];
        let t1 = 2.0 * p[18];
        let t2 = f64::powi(p[10], 2);
        let t3 = f64::powi(p[9], 2);
        let t4 = -(2.0 * p[14] / p[20]);
        let t5 = p[12] * p[19] / p[10];
        let t6 = 2.0 * p[17];
        let t7 = 2.0 * p[10] * p[12] * p[16] / p[11];
        out.static_load[1] = p[0] * p[21];
        out.co[(0, 0)] = 1.0;
        out.co[(1, 1)] = 1.0;
        out.m[(0, 0)] = p[0];
        out.m[(1, 1)] = p[0];
        out.m[(2, 2)] = p[1];
        out.m[(3, 3)] = p[3];
        out.c[(0, 0)] = 2.0 * p[7] + t0;
        out.c[(0, 3)] = 2.0 * p[14] / p[20];
        out.c[(1, 1)] = t1 + 4.0 * p[5];
        out.c[(2, 2)] = 2.0 * p[18] * t2 + 4.0 * p[5] * t3;
        out.c[(2, 3)] = -(p[2] * p[20] / p[11]);
        out.c[(3, 0)] = t4;
        out.c[(3, 2)] = p[2] * p[20] / p[11];
        out.c[(3, 3)] = 2.0 * p[15] / p[20] + 2.0 * p[16] * t2 / p[20];
        out.k[(0, 0)] = 2.0 * p[6] + t5;
        out.k[(0, 3)] = -(2.0 * p[13]);
        out.k[(1, 1)] = t6 + 4.0 * p[4];
        out.k[(2, 2)] = 2.0 * p[17] * t2 + 4.0 * p[4] * t3;
        out.k[(3, 0)] = t7;
        out.k[(3, 3)] = -p[10] * p[12] * p[19] + 2.0 * p[8] * t3 + 2.0 * p[14];
        out.ku[(0, 1)] = t5;
        out.ku[(1, 0)] = t6;
        out.ku[(3, 1)] = t7;
        out.cu[(0, 1)] = t0;
        out.cu[(1, 0)] = t1;
        out.cu[(3, 1)] = t4;
    }
}
pub use part_matrices::matrices;
