// @generated from models/wheelset.lag by railride's codegen — do not edit
use runtime::{
    CoordinateInfo, Definition, Derivatives, Direction, InputInfo, Interval, Matrices,
    MatrixKind, ModelInfo, Motion, OutputInfo, ParameterInfo, SymbolicEntry,
};
/// The model as the runtime's `Model` uses it: metadata, matrices and their derivatives.
pub static DEFINITION: Definition = Definition {
    info: ModelInfo {
        name: "wheelset",
        description: "One wheel axle on primary springs to a fixed frame, with linear creep",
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
                direction: Direction::Vertical,
            },
            InputInfo {
                name: "yr",
                description: "lateral track irregularity (alignment)",
                direction: Direction::Lateral,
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
        parameters: &[
            ParameterInfo {
                name: "m_w",
                default: 1600.0,
                unit: "kg",
                written: "1600 kg",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "wheel axle mass",
                source: "Table 1",
            },
            ParameterInfo {
                name: "i_wx",
                default: 1271.0,
                unit: "kg*m^2",
                written: "1271 kg*m^2",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "wheel axle roll inertia",
                source: "Table 1",
            },
            ParameterInfo {
                name: "i_wy",
                default: 117.0,
                unit: "kg*m^2",
                written: "117 kg*m^2",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "wheel axle spin inertia",
                source: "Table 1",
            },
            ParameterInfo {
                name: "i_wz",
                default: 1271.0,
                unit: "kg*m^2",
                written: "1271 kg*m^2",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "wheel axle yaw inertia",
                source: "Table 1",
            },
            ParameterInfo {
                name: "k_z",
                default: 264540.0,
                unit: "N/m",
                written: "0.26454 MN/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "primary vertical stiffness, each of four",
                source: "Table 1",
            },
            ParameterInfo {
                name: "c_z",
                default: 20600.0,
                unit: "N*s/m",
                written: "0.0206 MN*s/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "primary vertical damping, each of four",
                source: "Table 1",
            },
            ParameterInfo {
                name: "k_y",
                default: 11500000.0,
                unit: "N/m",
                written: "11.5 MN/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "primary lateral stiffness, each of two",
                source: "Table 1",
            },
            ParameterInfo {
                name: "c_y",
                default: 500000.0,
                unit: "N*s/m",
                written: "0.5 MN*s/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "primary lateral damping, each of two",
                source: "Table 1",
            },
            ParameterInfo {
                name: "k_x",
                default: 11500000.0,
                unit: "N/m",
                written: "11.5 MN/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "primary longitudinal stiffness, each of two",
                source: "assumed: coil springs shear alike in x and y",
            },
            ParameterInfo {
                name: "t_w",
                default: 1.079,
                unit: "m",
                written: "1.079 m",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "lateral arm of the primary springs",
                source: "Table 1",
            },
            ParameterInfo {
                name: "a",
                default: 0.871,
                unit: "m",
                written: "0.871 m",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "half contact-point spacing",
                source: "Table 1",
            },
            ParameterInfo {
                name: "r0",
                default: 0.4575,
                unit: "m",
                written: "0.4575 m",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "rolling radius",
                source: "assumed: new 915 mm wheel",
            },
            ParameterInfo {
                name: "conicity",
                default: 0.15,
                unit: "",
                written: "0.15",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "effective conicity",
                source: "Table 1",
            },
            ParameterInfo {
                name: "f11",
                default: 7584800.0,
                unit: "N",
                written: "7.5848e6 N",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "lateral creep coefficient",
                source: "Table 1",
            },
            ParameterInfo {
                name: "f12",
                default: 15334.0,
                unit: "N*m",
                written: "1.5334e4 N*m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "lateral/spin creep coefficient",
                source: "Table 1",
            },
            ParameterInfo {
                name: "f22",
                default: 61.56,
                unit: "N*m^2",
                written: "61.56 N*m^2",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "spin creep coefficient",
                source: "Table 1",
            },
            ParameterInfo {
                name: "f33",
                default: 8660500.0,
                unit: "N",
                written: "8.6605e6 N",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "longitudinal creep coefficient",
                source: "Table 1",
            },
            ParameterInfo {
                name: "k_t",
                default: 31200000.0,
                unit: "N/m",
                written: "31.2 MN/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "track vertical stiffness under one wheel",
                source: "assumed: pad, ballast and subgrade in series",
            },
            ParameterInfo {
                name: "c_t",
                default: 14100.0,
                unit: "N*s/m",
                written: "14.1 kN*s/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "track vertical damping under one wheel",
                source: "assumed: pad, ballast and subgrade in series",
            },
            ParameterInfo {
                name: "axle_load",
                default: 113000.0,
                unit: "N",
                written: "113 kN",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "vertical load on the axle",
                source: "assumed: a quarter of the Rajdhani coach",
            },
            ParameterInfo {
                name: "speed",
                default: 36.111111111111114,
                unit: "m/s",
                written: "130 km/h",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "running speed",
                source: "the paper's running speed",
            },
            ParameterInfo {
                name: "g",
                default: 9.81,
                unit: "m/s^2",
                written: "9.81 m/s^2",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "gravitational acceleration",
                source: "standard gravity",
            },
        ],
        running_speed: Some(20),
        groups: &[],
        places: &[],
        reports: &[],
        symbolic: &[
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 0,
                col: 0,
                expression: "m_w",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 1,
                col: 1,
                expression: "m_w",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 2,
                col: 2,
                expression: "i_wx",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 3,
                col: 3,
                expression: "i_wz",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 0,
                col: 0,
                expression: "2*c_y + 2*f11/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 0,
                col: 3,
                expression: "2*f12/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 1,
                col: 1,
                expression: "2*c_t + 4*c_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 2,
                col: 2,
                expression: "2*c_t*a^2 + 4*c_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 2,
                col: 3,
                expression: "-i_wy*speed/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 3,
                col: 0,
                expression: "-2*f12/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 3,
                col: 2,
                expression: "i_wy*speed/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 3,
                col: 3,
                expression: "2*f22/speed + 2*f33*a^2/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 0,
                col: 0,
                expression: "2*k_y + conicity*axle_load/a",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 0,
                col: 3,
                expression: "-2*f11",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 1,
                col: 1,
                expression: "2*k_t + 4*k_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 2,
                col: 2,
                expression: "2*k_t*a^2 + 4*k_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 3,
                col: 0,
                expression: "2*a*conicity*f33/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 3,
                col: 3,
                expression: "-a*conicity*axle_load + 2*k_x*t_w^2 + 2*f12",
            },
            SymbolicEntry {
                matrix: MatrixKind::Ku,
                row: 0,
                col: 1,
                expression: "conicity*axle_load/a",
            },
            SymbolicEntry {
                matrix: MatrixKind::Ku,
                row: 1,
                col: 0,
                expression: "2*k_t",
            },
            SymbolicEntry {
                matrix: MatrixKind::Ku,
                row: 3,
                col: 1,
                expression: "2*a*conicity*f33/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::Cu,
                row: 0,
                col: 1,
                expression: "2*f11/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::Cu,
                row: 1,
                col: 0,
                expression: "2*c_t",
            },
            SymbolicEntry {
                matrix: MatrixKind::Cu,
                row: 3,
                col: 1,
                expression: "-2*f12/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::StaticLoad,
                row: 1,
                col: 0,
                expression: "m_w*g",
            },
            SymbolicEntry {
                matrix: MatrixKind::Co,
                row: 0,
                col: 0,
                expression: "1",
            },
            SymbolicEntry {
                matrix: MatrixKind::Co,
                row: 1,
                col: 1,
                expression: "1",
            },
        ],
    },
    matrices: |values| matrices(&Params::from_values(values)),
    derivatives: |values, index| derivatives(&Params::from_values(values), index),
};
/// Parameter values in SI units; `Default` holds the values of the model file.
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
impl Default for Params {
    fn default() -> Params {
        Params {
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
        }
    }
}
impl Params {
    /// The values in the order of the model's parameters, as `runtime::Model` takes them.
    pub fn values(&self) -> Vec<f64> {
        vec![
            self.m_w, self.i_wx, self.i_wy, self.i_wz, self.k_z, self.c_z, self.k_y, self
            .c_y, self.k_x, self.t_w, self.a, self.r0, self.conicity, self.f11, self.f12,
            self.f22, self.f33, self.k_t, self.c_t, self.axle_load, self.speed, self.g
        ]
    }
    /// The parameters from one value per parameter, in the model's order.
    fn from_values(values: &[f64]) -> Params {
        Params {
            m_w: values[0],
            i_wx: values[1],
            i_wy: values[2],
            i_wz: values[3],
            k_z: values[4],
            c_z: values[5],
            k_y: values[6],
            c_y: values[7],
            k_x: values[8],
            t_w: values[9],
            a: values[10],
            r0: values[11],
            conicity: values[12],
            f11: values[13],
            f12: values[14],
            f22: values[15],
            f33: values[16],
            k_t: values[17],
            c_t: values[18],
            axle_load: values[19],
            speed: values[20],
            g: values[21],
        }
    }
}
/// M, C, K, Ku, Cu, the static load, Co and the input positions at `p`.
pub fn matrices(p: &Params) -> Matrices {
    let t0 = 2.0 * p.f11 / p.speed;
    let t1 = 2.0 * p.c_t;
    let t2 = f64::powi(p.a, 2);
    let t3 = f64::powi(p.t_w, 2);
    let t4 = -(2.0 * p.f12 / p.speed);
    let t5 = p.conicity * p.axle_load / p.a;
    let t6 = 2.0 * p.k_t;
    let t7 = 2.0 * p.a * p.conicity * p.f33 / p.r0;
    let mut out = Matrices::zeros(4, 2, 2);
    out.m[(0, 0)] = p.m_w;
    out.m[(1, 1)] = p.m_w;
    out.m[(2, 2)] = p.i_wx;
    out.m[(3, 3)] = p.i_wz;
    out.c[(0, 0)] = 2.0 * p.c_y + t0;
    out.c[(0, 3)] = 2.0 * p.f12 / p.speed;
    out.c[(1, 1)] = t1 + 4.0 * p.c_z;
    out.c[(2, 2)] = 2.0 * p.c_t * t2 + 4.0 * p.c_z * t3;
    out.c[(2, 3)] = -(p.i_wy * p.speed / p.r0);
    out.c[(3, 0)] = t4;
    out.c[(3, 2)] = p.i_wy * p.speed / p.r0;
    out.c[(3, 3)] = 2.0 * p.f22 / p.speed + 2.0 * p.f33 * t2 / p.speed;
    out.k[(0, 0)] = 2.0 * p.k_y + t5;
    out.k[(0, 3)] = -(2.0 * p.f11);
    out.k[(1, 1)] = t6 + 4.0 * p.k_z;
    out.k[(2, 2)] = 2.0 * p.k_t * t2 + 4.0 * p.k_z * t3;
    out.k[(3, 0)] = t7;
    out.k[(3, 3)] = -p.a * p.conicity * p.axle_load + 2.0 * p.k_x * t3 + 2.0 * p.f12;
    out.ku[(0, 1)] = t5;
    out.ku[(1, 0)] = t6;
    out.ku[(3, 1)] = t7;
    out.cu[(0, 1)] = t0;
    out.cu[(1, 0)] = t1;
    out.cu[(3, 1)] = t4;
    out.static_load[1] = p.m_w * p.g;
    out.co[(0, 0)] = 1.0;
    out.co[(1, 1)] = 1.0;
    out
}
/// ∂M/∂p, ∂C/∂p, ∂K/∂p, ∂Ku/∂p, ∂Cu/∂p, ∂Co/∂p and ∂(input positions)/∂p at `p` for
/// the parameter of the given index (the model's order), derived symbolically.
pub fn derivatives(p: &Params, index: usize) -> Derivatives {
    let mut d = Derivatives::zeros(4, 2, 2);
    match index {
        0 => {
            d.m[(0, 0)] = 1.0;
            d.m[(1, 1)] = 1.0;
        }
        1 => {
            d.m[(2, 2)] = 1.0;
        }
        2 => {
            d.c[(2, 3)] = -(p.speed / p.r0);
            d.c[(3, 2)] = p.speed / p.r0;
        }
        3 => {
            d.m[(3, 3)] = 1.0;
        }
        4 => {
            d.k[(1, 1)] = 4.0;
            d.k[(2, 2)] = 4.0 * f64::powi(p.t_w, 2);
        }
        5 => {
            d.c[(1, 1)] = 4.0;
            d.c[(2, 2)] = 4.0 * f64::powi(p.t_w, 2);
        }
        6 => {
            d.k[(0, 0)] = 2.0;
        }
        7 => {
            d.c[(0, 0)] = 2.0;
        }
        8 => {
            d.k[(3, 3)] = 2.0 * f64::powi(p.t_w, 2);
        }
        9 => {
            d.c[(2, 2)] = 8.0 * p.c_z * p.t_w;
            d.k[(2, 2)] = 8.0 * p.k_z * p.t_w;
            d.k[(3, 3)] = 4.0 * p.k_x * p.t_w;
        }
        10 => {
            let t0 = -(p.conicity * p.axle_load / f64::powi(p.a, 2));
            let t1 = 2.0 * p.conicity * p.f33 / p.r0;
            d.c[(2, 2)] = 4.0 * p.a * p.c_t;
            d.c[(3, 3)] = 4.0 * p.a * p.f33 / p.speed;
            d.k[(0, 0)] = t0;
            d.k[(2, 2)] = 4.0 * p.a * p.k_t;
            d.k[(3, 0)] = t1;
            d.k[(3, 3)] = -(p.conicity * p.axle_load);
            d.ku[(0, 1)] = t0;
            d.ku[(3, 1)] = t1;
        }
        11 => {
            let t0 = -(2.0 * p.a * p.conicity * p.f33 / f64::powi(p.r0, 2));
            d.c[(2, 3)] = p.i_wy * p.speed / f64::powi(p.r0, 2);
            d.c[(3, 2)] = -(p.i_wy * p.speed / f64::powi(p.r0, 2));
            d.k[(3, 0)] = t0;
            d.ku[(3, 1)] = t0;
        }
        12 => {
            let t0 = p.axle_load / p.a;
            let t1 = 2.0 * p.a * p.f33 / p.r0;
            d.k[(0, 0)] = t0;
            d.k[(3, 0)] = t1;
            d.k[(3, 3)] = -(p.a * p.axle_load);
            d.ku[(0, 1)] = t0;
            d.ku[(3, 1)] = t1;
        }
        13 => {
            let t0 = 2.0 / p.speed;
            d.c[(0, 0)] = t0;
            d.k[(0, 3)] = -2.0;
            d.cu[(0, 1)] = t0;
        }
        14 => {
            let t0 = -(2.0 / p.speed);
            d.c[(0, 3)] = 2.0 / p.speed;
            d.c[(3, 0)] = t0;
            d.k[(3, 3)] = 2.0;
            d.cu[(3, 1)] = t0;
        }
        15 => {
            d.c[(3, 3)] = 2.0 / p.speed;
        }
        16 => {
            let t0 = 2.0 * p.a * p.conicity / p.r0;
            d.c[(3, 3)] = 2.0 * f64::powi(p.a, 2) / p.speed;
            d.k[(3, 0)] = t0;
            d.ku[(3, 1)] = t0;
        }
        17 => {
            d.k[(1, 1)] = 2.0;
            d.k[(2, 2)] = 2.0 * f64::powi(p.a, 2);
            d.ku[(1, 0)] = 2.0;
        }
        18 => {
            d.c[(1, 1)] = 2.0;
            d.c[(2, 2)] = 2.0 * f64::powi(p.a, 2);
            d.cu[(1, 0)] = 2.0;
        }
        19 => {
            let t0 = p.conicity / p.a;
            d.k[(0, 0)] = t0;
            d.k[(3, 3)] = -(p.a * p.conicity);
            d.ku[(0, 1)] = t0;
        }
        20 => {
            let t0 = -(2.0 * p.f11 / f64::powi(p.speed, 2));
            let t1 = 2.0 * p.f12 / f64::powi(p.speed, 2);
            d.c[(0, 0)] = t0;
            d.c[(0, 3)] = -t1;
            d.c[(2, 3)] = -(p.i_wy / p.r0);
            d.c[(3, 0)] = t1;
            d.c[(3, 2)] = p.i_wy / p.r0;
            d.c[(3, 3)] = -2.0 * p.f22 / f64::powi(p.speed, 2)
                - 2.0 * p.f33 * f64::powi(p.a, 2) / f64::powi(p.speed, 2);
            d.cu[(0, 1)] = t0;
            d.cu[(3, 1)] = t1;
        }
        _ => {}
    }
    d
}
