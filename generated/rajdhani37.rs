// @generated from models/rajdhani37.lag by railride's codegen — do not edit
use runtime::{
    CoordinateInfo, Definition, Derivatives, Direction, GroupInfo, InputInfo, Interval,
    Matrices, MatrixKind, ModelInfo, Motion, OutputInfo, ParameterInfo, PlaceInfo,
    ReportInfo, SymbolicEntry,
};
/// The model as the runtime's `Model` uses it: metadata, matrices and their derivatives.
pub static DEFINITION: Definition = Definition {
    info: ModelInfo {
        name: "rajdhani37",
        description: "Rajdhani coach, 37 degrees of freedom, on a flexible track with linear creep",
        coordinates: &[
            CoordinateInfo {
                name: "y1",
                description: "car body lateral displacement",
                body: "car body",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z1",
                description: "car body vertical displacement",
                body: "car body",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th1",
                description: "car body roll angle",
                body: "car body",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ph1",
                description: "car body pitch angle",
                body: "car body",
                motion: Motion::Pitch,
            },
            CoordinateInfo {
                name: "ps1",
                description: "car body yaw angle",
                body: "car body",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y2",
                description: "front bolster lateral displacement",
                body: "front bolster",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z2",
                description: "front bolster vertical displacement",
                body: "front bolster",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th2",
                description: "front bolster roll angle",
                body: "front bolster",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "y3",
                description: "rear bolster lateral displacement",
                body: "rear bolster",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z3",
                description: "rear bolster vertical displacement",
                body: "rear bolster",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th3",
                description: "rear bolster roll angle",
                body: "rear bolster",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "y4",
                description: "front bogie frame lateral displacement",
                body: "front bogie frame",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z4",
                description: "front bogie frame vertical displacement",
                body: "front bogie frame",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th4",
                description: "front bogie frame roll angle",
                body: "front bogie frame",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ph4",
                description: "front bogie frame pitch angle",
                body: "front bogie frame",
                motion: Motion::Pitch,
            },
            CoordinateInfo {
                name: "ps4",
                description: "front bogie frame yaw angle",
                body: "front bogie frame",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y5",
                description: "rear bogie frame lateral displacement",
                body: "rear bogie frame",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z5",
                description: "rear bogie frame vertical displacement",
                body: "rear bogie frame",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th5",
                description: "rear bogie frame roll angle",
                body: "rear bogie frame",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ph5",
                description: "rear bogie frame pitch angle",
                body: "rear bogie frame",
                motion: Motion::Pitch,
            },
            CoordinateInfo {
                name: "ps5",
                description: "rear bogie frame yaw angle",
                body: "rear bogie frame",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y6",
                description: "wheel axle 1 lateral displacement",
                body: "wheel axle 1",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z6",
                description: "wheel axle 1 vertical displacement",
                body: "wheel axle 1",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th6",
                description: "wheel axle 1 roll angle",
                body: "wheel axle 1",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ps6",
                description: "wheel axle 1 yaw angle",
                body: "wheel axle 1",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y7",
                description: "wheel axle 2 lateral displacement",
                body: "wheel axle 2",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z7",
                description: "wheel axle 2 vertical displacement",
                body: "wheel axle 2",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th7",
                description: "wheel axle 2 roll angle",
                body: "wheel axle 2",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ps7",
                description: "wheel axle 2 yaw angle",
                body: "wheel axle 2",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y8",
                description: "wheel axle 3 lateral displacement",
                body: "wheel axle 3",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z8",
                description: "wheel axle 3 vertical displacement",
                body: "wheel axle 3",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th8",
                description: "wheel axle 3 roll angle",
                body: "wheel axle 3",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ps8",
                description: "wheel axle 3 yaw angle",
                body: "wheel axle 3",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y9",
                description: "wheel axle 4 lateral displacement",
                body: "wheel axle 4",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z9",
                description: "wheel axle 4 vertical displacement",
                body: "wheel axle 4",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th9",
                description: "wheel axle 4 roll angle",
                body: "wheel axle 4",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ps9",
                description: "wheel axle 4 yaw angle",
                body: "wheel axle 4",
                motion: Motion::Yaw,
            },
        ],
        inputs: &[
            InputInfo {
                name: "zr1",
                description: "vertical track irregularity under axle 1",
                direction: Direction::Vertical,
            },
            InputInfo {
                name: "zr2",
                description: "vertical track irregularity under axle 2",
                direction: Direction::Vertical,
            },
            InputInfo {
                name: "zr3",
                description: "vertical track irregularity under axle 3",
                direction: Direction::Vertical,
            },
            InputInfo {
                name: "zr4",
                description: "vertical track irregularity under axle 4",
                direction: Direction::Vertical,
            },
            InputInfo {
                name: "yr1",
                description: "lateral track irregularity (alignment) under axle 1",
                direction: Direction::Lateral,
            },
            InputInfo {
                name: "yr2",
                description: "lateral track irregularity (alignment) under axle 2",
                direction: Direction::Lateral,
            },
            InputInfo {
                name: "yr3",
                description: "lateral track irregularity (alignment) under axle 3",
                direction: Direction::Lateral,
            },
            InputInfo {
                name: "yr4",
                description: "lateral track irregularity (alignment) under axle 4",
                direction: Direction::Lateral,
            },
        ],
        outputs: &[
            OutputInfo {
                name: "body_vertical",
                description: "car body vertical displacement at the c.g.",
                direction: Direction::Vertical,
            },
            OutputInfo {
                name: "body_lateral",
                description: "car body lateral displacement at the c.g.",
                direction: Direction::Lateral,
            },
            OutputInfo {
                name: "front_pivot_vertical",
                description: "car body vertical displacement above the front bogie pivot",
                direction: Direction::Vertical,
            },
            OutputInfo {
                name: "front_pivot_lateral",
                description: "car body lateral displacement above the front bogie pivot",
                direction: Direction::Lateral,
            },
            OutputInfo {
                name: "rear_pivot_vertical",
                description: "car body vertical displacement above the rear bogie pivot",
                direction: Direction::Vertical,
            },
            OutputInfo {
                name: "rear_pivot_lateral",
                description: "car body lateral displacement above the rear bogie pivot",
                direction: Direction::Lateral,
            },
        ],
        parameters: &[
            ParameterInfo {
                name: "m_c",
                default: 33740.0,
                unit: "kg",
                written: "33740 kg",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "car body mass",
                source: "Table 1",
            },
            ParameterInfo {
                name: "m_b",
                default: 400.0,
                unit: "kg",
                written: "400 kg",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "bolster mass",
                source: "Table 1",
            },
            ParameterInfo {
                name: "m_bf",
                default: 2600.0,
                unit: "kg",
                written: "2600 kg",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "bogie frame mass",
                source: "Table 1",
            },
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
                name: "i_cx",
                default: 56932.0,
                unit: "kg*m^2",
                written: "56932 kg*m^2",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "car body roll inertia",
                source: "Table 1",
            },
            ParameterInfo {
                name: "i_cy",
                default: 1307220.0,
                unit: "kg*m^2",
                written: "1307220 kg*m^2",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "car body pitch inertia",
                source: "Table 1",
            },
            ParameterInfo {
                name: "i_cz",
                default: 1309744.0,
                unit: "kg*m^2",
                written: "1309744 kg*m^2",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "car body yaw inertia",
                source: "Table 1",
            },
            ParameterInfo {
                name: "i_bx",
                default: 307.0,
                unit: "kg*m^2",
                written: "307 kg*m^2",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "bolster roll inertia",
                source: "Table 1",
            },
            ParameterInfo {
                name: "i_bfx",
                default: 1713.0,
                unit: "kg*m^2",
                written: "1713 kg*m^2",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "bogie frame roll inertia",
                source: "Table 1",
            },
            ParameterInfo {
                name: "i_bfy",
                default: 3206.0,
                unit: "kg*m^2",
                written: "3206 kg*m^2",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "bogie frame pitch inertia",
                source: "Table 1",
            },
            ParameterInfo {
                name: "i_bfz",
                default: 4763.0,
                unit: "kg*m^2",
                written: "4763 kg*m^2",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "bogie frame yaw inertia",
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
                name: "k_cb_z",
                default: 35000000.0,
                unit: "N/m",
                written: "35 MN/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "car body-bolster vertical stiffness, each of 2 side bearers per bolster",
                source: "Table 1",
            },
            ParameterInfo {
                name: "k_cb_y",
                default: 17500000.0,
                unit: "N/m",
                written: "17.5 MN/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "car body-bolster lateral stiffness, each of 2 per bolster",
                source: "Table 1",
            },
            ParameterInfo {
                name: "c_cb_z",
                default: 31100.0,
                unit: "N*s/m",
                written: "0.0311 MN*s/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "car body-bolster vertical damping, each of 2 side bearers per bolster",
                source: "Table 1",
            },
            ParameterInfo {
                name: "c_cb_y",
                default: 15600.0,
                unit: "N*s/m",
                written: "0.0156 MN*s/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "car body-bolster lateral damping, each of 2 per bolster",
                source: "Table 1",
            },
            ParameterInfo {
                name: "k_bbf_z",
                default: 457100.0,
                unit: "N/m",
                written: "0.4571 MN/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "secondary vertical stiffness, each of 4 springs per bogie",
                source: "Table 1",
            },
            ParameterInfo {
                name: "k_bbf_y",
                default: 206600.0,
                unit: "N/m",
                written: "0.2066 MN/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "secondary lateral stiffness, each of 2 per bogie (also longitudinal, per side)",
                source: "Table 1",
            },
            ParameterInfo {
                name: "c_bbf_z",
                default: 58900.0,
                unit: "N*s/m",
                written: "0.0589 MN*s/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "secondary vertical damping, each of 2 dampers per bogie",
                source: "Table 1",
            },
            ParameterInfo {
                name: "c_bbf_y",
                default: 1000000.0,
                unit: "N*s/m",
                written: "1 MN*s/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "secondary lateral damping, each of 2 per bogie",
                source: "Table 1",
            },
            ParameterInfo {
                name: "k_bfwa_z",
                default: 264540.0,
                unit: "N/m",
                written: "0.26454 MN/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "primary vertical stiffness, each of 4 springs per axle",
                source: "Table 1",
            },
            ParameterInfo {
                name: "k_bfwa_y",
                default: 11500000.0,
                unit: "N/m",
                written: "11.5 MN/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "primary lateral stiffness, each of 2 per axle (also longitudinal)",
                source: "Table 1",
            },
            ParameterInfo {
                name: "c_bfwa_z",
                default: 20600.0,
                unit: "N*s/m",
                written: "0.0206 MN*s/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "primary vertical damping, each of 4 per axle",
                source: "Table 1",
            },
            ParameterInfo {
                name: "c_bfwa_y",
                default: 500000.0,
                unit: "N*s/m",
                written: "0.5 MN*s/m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "primary lateral damping, each of 2 per axle",
                source: "Table 1",
            },
            ParameterInfo {
                name: "t_c",
                default: 0.8,
                unit: "m",
                written: "0.8 m",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "lateral arm of the side bearers",
                source: "Table 1",
            },
            ParameterInfo {
                name: "t_b",
                default: 1.127,
                unit: "m",
                written: "1.127 m",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "lateral arm of the secondary springs",
                source: "Table 1",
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
                name: "z12",
                default: 1.286,
                unit: "m",
                written: "1.286 m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "vertical distance car body c.g. to bolster c.g.",
                source: "Table 1",
            },
            ParameterInfo {
                name: "z24",
                default: 0.1435,
                unit: "m",
                written: "0.1435 m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "vertical distance bolster c.g. to bogie frame c.g.",
                source: "Table 1",
            },
            ParameterInfo {
                name: "z46",
                default: 0.209,
                unit: "m",
                written: "0.209 m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "vertical distance bogie frame c.g. to axle centre",
                source: "Table 1",
            },
            ParameterInfo {
                name: "x12",
                default: 7.3915,
                unit: "m",
                written: "7.3915 m",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "half distance between bogie centres",
                source: "Table 1",
            },
            ParameterInfo {
                name: "x46",
                default: 1.448,
                unit: "m",
                written: "1.448 m",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "half wheelbase of a bogie",
                source: "Table 1",
            },
            ParameterInfo {
                name: "l_a",
                default: 0.285,
                unit: "m",
                written: "0.285 m",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "longitudinal offset of the primary springs from the axle",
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
                name: "speed",
                default: 36.111111111111114,
                unit: "m/s",
                written: "130 km/h",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "running speed",
                source: "assumed: the paper's running speed",
            },
            ParameterInfo {
                name: "r0",
                default: 0.4575,
                unit: "m",
                written: "0.4575 m",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "wheel rolling radius",
                source: "assumed: new ICF wheel, 915 mm diameter",
            },
            ParameterInfo {
                name: "g",
                default: 9.81,
                unit: "m/s^2",
                written: "9.81 m/s^2",
                range: Interval::new(0.0, true, f64::INFINITY, false),
                description: "gravitational acceleration",
                source: "assumed: standard gravity",
            },
            ParameterInfo {
                name: "k_pad",
                default: 60000000.0,
                unit: "N/m",
                written: "60 MN/m",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "rail pad stiffness under one wheel",
                source: "assumed: standard ballasted-track values (Zhai)",
            },
            ParameterInfo {
                name: "k_ballast",
                default: 240000000.0,
                unit: "N/m",
                written: "240 MN/m",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "ballast stiffness under one wheel",
                source: "assumed: standard ballasted-track values (Zhai)",
            },
            ParameterInfo {
                name: "k_subgrade",
                default: 65000000.0,
                unit: "N/m",
                written: "65 MN/m",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "subgrade stiffness under one wheel",
                source: "assumed: standard ballasted-track values (Zhai)",
            },
            ParameterInfo {
                name: "c_pad",
                default: 50000.0,
                unit: "N*s/m",
                written: "50 kN*s/m",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "rail pad damping under one wheel",
                source: "assumed: standard ballasted-track values (Zhai)",
            },
            ParameterInfo {
                name: "c_ballast",
                default: 58800.0,
                unit: "N*s/m",
                written: "58.8 kN*s/m",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "ballast damping under one wheel",
                source: "assumed: standard ballasted-track values (Zhai)",
            },
            ParameterInfo {
                name: "c_subgrade",
                default: 31000.0,
                unit: "N*s/m",
                written: "31 kN*s/m",
                range: Interval::new(0.0, false, f64::INFINITY, false),
                description: "subgrade damping under one wheel",
                source: "assumed: standard ballasted-track values (Zhai)",
            },
        ],
        running_speed: Some(41),
        groups: &[
            GroupInfo {
                name: "car_body",
                description: "car body mass and inertias",
                parameters: &[0, 4, 5, 6],
            },
            GroupInfo {
                name: "secondary",
                description: "secondary suspension",
                parameters: &[18, 20, 19, 21],
            },
            GroupInfo {
                name: "primary",
                description: "primary suspension",
                parameters: &[22, 24, 23, 25],
            },
            GroupInfo {
                name: "wheelbase",
                description: "bogie wheelbase",
                parameters: &[33],
            },
        ],
        places: &[
            PlaceInfo {
                name: "body",
                description: "car body at the c.g.",
                outputs: &[1, 0],
            },
            PlaceInfo {
                name: "front_pivot",
                description: "car body above the front bogie pivot",
                outputs: &[3, 2],
            },
            PlaceInfo {
                name: "rear_pivot",
                description: "car body above the rear bogie pivot",
                outputs: &[5, 4],
            },
        ],
        reports: &[
            ReportInfo {
                output: 0,
                frequencies: &[1.1, 3.0, 5.0, 8.0, 10.0],
                description: "the paper's Table 2",
            },
            ReportInfo {
                output: 1,
                frequencies: &[2.5, 4.0, 7.0, 10.0, 15.0],
                description: "the paper's Table 2",
            },
        ],
        symbolic: &[
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 0,
                col: 0,
                expression: "m_c",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 1,
                col: 1,
                expression: "m_c",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 2,
                col: 2,
                expression: "i_cx",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 3,
                col: 3,
                expression: "i_cy",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 4,
                col: 4,
                expression: "i_cz",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 5,
                col: 5,
                expression: "m_b",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 6,
                col: 6,
                expression: "m_b",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 7,
                col: 7,
                expression: "i_bx",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 8,
                col: 8,
                expression: "m_b",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 9,
                col: 9,
                expression: "m_b",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 10,
                col: 10,
                expression: "i_bx",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 11,
                col: 11,
                expression: "m_bf",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 12,
                col: 12,
                expression: "m_bf",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 13,
                col: 13,
                expression: "i_bfx",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 14,
                col: 14,
                expression: "i_bfy",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 15,
                col: 15,
                expression: "i_bfz",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 16,
                col: 16,
                expression: "m_bf",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 17,
                col: 17,
                expression: "m_bf",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 18,
                col: 18,
                expression: "i_bfx",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 19,
                col: 19,
                expression: "i_bfy",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 20,
                col: 20,
                expression: "i_bfz",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 21,
                col: 21,
                expression: "m_w",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 22,
                col: 22,
                expression: "m_w",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 23,
                col: 23,
                expression: "i_wx",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 24,
                col: 24,
                expression: "i_wz",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 25,
                col: 25,
                expression: "m_w",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 26,
                col: 26,
                expression: "m_w",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 27,
                col: 27,
                expression: "i_wx",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 28,
                col: 28,
                expression: "i_wz",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 29,
                col: 29,
                expression: "m_w",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 30,
                col: 30,
                expression: "m_w",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 31,
                col: 31,
                expression: "i_wx",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 32,
                col: 32,
                expression: "i_wz",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 33,
                col: 33,
                expression: "m_w",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 34,
                col: 34,
                expression: "m_w",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 35,
                col: 35,
                expression: "i_wx",
            },
            SymbolicEntry {
                matrix: MatrixKind::M,
                row: 36,
                col: 36,
                expression: "i_wz",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 0,
                col: 0,
                expression: "4*c_cb_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 0,
                col: 2,
                expression: "4*c_cb_y*z12",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 0,
                col: 5,
                expression: "-2*c_cb_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 0,
                col: 8,
                expression: "-2*c_cb_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 1,
                col: 1,
                expression: "4*c_cb_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 1,
                col: 6,
                expression: "-2*c_cb_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 1,
                col: 9,
                expression: "-2*c_cb_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 2,
                col: 0,
                expression: "4*c_cb_y*z12",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 2,
                col: 2,
                expression: "4*c_cb_z*t_c^2 + 4*c_cb_y*z12^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 2,
                col: 5,
                expression: "-2*c_cb_y*z12",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 2,
                col: 7,
                expression: "-2*c_cb_z*t_c^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 2,
                col: 8,
                expression: "-2*c_cb_y*z12",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 2,
                col: 10,
                expression: "-2*c_cb_z*t_c^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 3,
                col: 3,
                expression: "4*c_cb_z*x12^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 3,
                col: 6,
                expression: "2*c_cb_z*x12",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 3,
                col: 9,
                expression: "-2*c_cb_z*x12",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 4,
                col: 4,
                expression: "4*c_cb_y*x12^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 4,
                col: 5,
                expression: "-2*c_cb_y*x12",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 4,
                col: 8,
                expression: "2*c_cb_y*x12",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 5,
                col: 0,
                expression: "-2*c_cb_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 5,
                col: 2,
                expression: "-2*c_cb_y*z12",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 5,
                col: 4,
                expression: "-2*c_cb_y*x12",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 5,
                col: 5,
                expression: "2*c_cb_y + 2*c_bbf_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 5,
                col: 11,
                expression: "-2*c_bbf_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 5,
                col: 13,
                expression: "2*c_bbf_y*z24",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 6,
                col: 1,
                expression: "-2*c_cb_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 6,
                col: 3,
                expression: "2*c_cb_z*x12",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 6,
                col: 6,
                expression: "2*c_cb_z + 2*c_bbf_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 6,
                col: 12,
                expression: "-2*c_bbf_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 7,
                col: 2,
                expression: "-2*c_cb_z*t_c^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 7,
                col: 7,
                expression: "2*c_cb_z*t_c^2 + 2*c_bbf_z*t_b^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 7,
                col: 13,
                expression: "-2*c_bbf_z*t_b^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 8,
                col: 0,
                expression: "-2*c_cb_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 8,
                col: 2,
                expression: "-2*c_cb_y*z12",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 8,
                col: 4,
                expression: "2*c_cb_y*x12",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 8,
                col: 8,
                expression: "2*c_cb_y + 2*c_bbf_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 8,
                col: 16,
                expression: "-2*c_bbf_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 8,
                col: 18,
                expression: "2*c_bbf_y*z24",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 9,
                col: 1,
                expression: "-2*c_cb_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 9,
                col: 3,
                expression: "-2*c_cb_z*x12",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 9,
                col: 9,
                expression: "2*c_cb_z + 2*c_bbf_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 9,
                col: 17,
                expression: "-2*c_bbf_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 10,
                col: 2,
                expression: "-2*c_cb_z*t_c^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 10,
                col: 10,
                expression: "2*c_cb_z*t_c^2 + 2*c_bbf_z*t_b^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 10,
                col: 18,
                expression: "-2*c_bbf_z*t_b^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 11,
                col: 5,
                expression: "-2*c_bbf_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 11,
                col: 11,
                expression: "2*c_bbf_y + 4*c_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 11,
                col: 13,
                expression: "-2*c_bbf_y*z24 + 4*c_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 11,
                col: 21,
                expression: "-2*c_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 11,
                col: 25,
                expression: "-2*c_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 12,
                col: 6,
                expression: "-2*c_bbf_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 12,
                col: 12,
                expression: "2*c_bbf_z + 8*c_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 12,
                col: 22,
                expression: "-4*c_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 12,
                col: 26,
                expression: "-4*c_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 13,
                col: 5,
                expression: "2*c_bbf_y*z24",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 13,
                col: 7,
                expression: "-2*c_bbf_z*t_b^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 13,
                col: 11,
                expression: "-2*c_bbf_y*z24 + 4*c_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 13,
                col: 13,
                expression: "2*c_bbf_z*t_b^2 + 2*c_bbf_y*z24^2 + 4*c_bfwa_y*z46^2 + 8*c_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 13,
                col: 21,
                expression: "-2*c_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 13,
                col: 23,
                expression: "-4*c_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 13,
                col: 25,
                expression: "-2*c_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 13,
                col: 27,
                expression: "-4*c_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 14,
                col: 14,
                expression: "8*c_bfwa_z*x46^2 + 8*c_bfwa_z*l_a^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 14,
                col: 22,
                expression: "4*c_bfwa_z*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 14,
                col: 26,
                expression: "-4*c_bfwa_z*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 15,
                col: 15,
                expression: "4*c_bfwa_y*x46^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 15,
                col: 21,
                expression: "-2*c_bfwa_y*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 15,
                col: 25,
                expression: "2*c_bfwa_y*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 16,
                col: 8,
                expression: "-2*c_bbf_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 16,
                col: 16,
                expression: "2*c_bbf_y + 4*c_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 16,
                col: 18,
                expression: "-2*c_bbf_y*z24 + 4*c_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 16,
                col: 29,
                expression: "-2*c_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 16,
                col: 33,
                expression: "-2*c_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 17,
                col: 9,
                expression: "-2*c_bbf_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 17,
                col: 17,
                expression: "2*c_bbf_z + 8*c_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 17,
                col: 30,
                expression: "-4*c_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 17,
                col: 34,
                expression: "-4*c_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 18,
                col: 8,
                expression: "2*c_bbf_y*z24",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 18,
                col: 10,
                expression: "-2*c_bbf_z*t_b^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 18,
                col: 16,
                expression: "-2*c_bbf_y*z24 + 4*c_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 18,
                col: 18,
                expression: "2*c_bbf_z*t_b^2 + 2*c_bbf_y*z24^2 + 4*c_bfwa_y*z46^2 + 8*c_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 18,
                col: 29,
                expression: "-2*c_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 18,
                col: 31,
                expression: "-4*c_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 18,
                col: 33,
                expression: "-2*c_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 18,
                col: 35,
                expression: "-4*c_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 19,
                col: 19,
                expression: "8*c_bfwa_z*x46^2 + 8*c_bfwa_z*l_a^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 19,
                col: 30,
                expression: "4*c_bfwa_z*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 19,
                col: 34,
                expression: "-4*c_bfwa_z*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 20,
                col: 20,
                expression: "4*c_bfwa_y*x46^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 20,
                col: 29,
                expression: "-2*c_bfwa_y*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 20,
                col: 33,
                expression: "2*c_bfwa_y*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 21,
                col: 11,
                expression: "-2*c_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 21,
                col: 13,
                expression: "-2*c_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 21,
                col: 15,
                expression: "-2*c_bfwa_y*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 21,
                col: 21,
                expression: "2*c_bfwa_y + 2*f11/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 21,
                col: 24,
                expression: "2*f12/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 22,
                col: 12,
                expression: "-4*c_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 22,
                col: 14,
                expression: "4*c_bfwa_z*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 22,
                col: 22,
                expression: "2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 23,
                col: 13,
                expression: "-4*c_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 23,
                col: 23,
                expression: "2*a^2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 23,
                col: 24,
                expression: "-i_wy*speed/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 24,
                col: 21,
                expression: "-2*f12/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 24,
                col: 23,
                expression: "i_wy*speed/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 24,
                col: 24,
                expression: "2*f22/speed + 2*f33*a^2/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 25,
                col: 11,
                expression: "-2*c_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 25,
                col: 13,
                expression: "-2*c_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 25,
                col: 15,
                expression: "2*c_bfwa_y*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 25,
                col: 25,
                expression: "2*c_bfwa_y + 2*f11/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 25,
                col: 28,
                expression: "2*f12/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 26,
                col: 12,
                expression: "-4*c_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 26,
                col: 14,
                expression: "-4*c_bfwa_z*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 26,
                col: 26,
                expression: "2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 27,
                col: 13,
                expression: "-4*c_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 27,
                col: 27,
                expression: "2*a^2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 27,
                col: 28,
                expression: "-i_wy*speed/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 28,
                col: 25,
                expression: "-2*f12/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 28,
                col: 27,
                expression: "i_wy*speed/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 28,
                col: 28,
                expression: "2*f22/speed + 2*f33*a^2/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 29,
                col: 16,
                expression: "-2*c_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 29,
                col: 18,
                expression: "-2*c_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 29,
                col: 20,
                expression: "-2*c_bfwa_y*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 29,
                col: 29,
                expression: "2*c_bfwa_y + 2*f11/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 29,
                col: 32,
                expression: "2*f12/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 30,
                col: 17,
                expression: "-4*c_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 30,
                col: 19,
                expression: "4*c_bfwa_z*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 30,
                col: 30,
                expression: "2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 31,
                col: 18,
                expression: "-4*c_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 31,
                col: 31,
                expression: "2*a^2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 31,
                col: 32,
                expression: "-i_wy*speed/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 32,
                col: 29,
                expression: "-2*f12/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 32,
                col: 31,
                expression: "i_wy*speed/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 32,
                col: 32,
                expression: "2*f22/speed + 2*f33*a^2/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 33,
                col: 16,
                expression: "-2*c_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 33,
                col: 18,
                expression: "-2*c_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 33,
                col: 20,
                expression: "2*c_bfwa_y*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 33,
                col: 33,
                expression: "2*c_bfwa_y + 2*f11/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 33,
                col: 36,
                expression: "2*f12/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 34,
                col: 17,
                expression: "-4*c_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 34,
                col: 19,
                expression: "-4*c_bfwa_z*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 34,
                col: 34,
                expression: "2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 35,
                col: 18,
                expression: "-4*c_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 35,
                col: 35,
                expression: "2*a^2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 35,
                col: 36,
                expression: "-i_wy*speed/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 36,
                col: 33,
                expression: "-2*f12/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 36,
                col: 35,
                expression: "i_wy*speed/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::C,
                row: 36,
                col: 36,
                expression: "2*f22/speed + 2*f33*a^2/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 0,
                col: 0,
                expression: "4*k_cb_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 0,
                col: 2,
                expression: "4*k_cb_y*z12",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 0,
                col: 5,
                expression: "-2*k_cb_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 0,
                col: 8,
                expression: "-2*k_cb_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 1,
                col: 1,
                expression: "4*k_cb_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 1,
                col: 6,
                expression: "-2*k_cb_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 1,
                col: 9,
                expression: "-2*k_cb_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 2,
                col: 0,
                expression: "4*k_cb_y*z12",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 2,
                col: 2,
                expression: "4*k_cb_z*t_c^2 + 4*k_cb_y*z12^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 2,
                col: 5,
                expression: "-2*k_cb_y*z12",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 2,
                col: 7,
                expression: "-2*k_cb_z*t_c^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 2,
                col: 8,
                expression: "-2*k_cb_y*z12",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 2,
                col: 10,
                expression: "-2*k_cb_z*t_c^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 3,
                col: 3,
                expression: "4*k_cb_z*x12^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 3,
                col: 6,
                expression: "2*k_cb_z*x12",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 3,
                col: 9,
                expression: "-2*k_cb_z*x12",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 4,
                col: 4,
                expression: "4*k_cb_y*x12^2 + 4*k_bbf_y*t_b^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 4,
                col: 5,
                expression: "-2*k_cb_y*x12",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 4,
                col: 8,
                expression: "2*k_cb_y*x12",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 4,
                col: 15,
                expression: "-2*k_bbf_y*t_b^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 4,
                col: 20,
                expression: "-2*k_bbf_y*t_b^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 5,
                col: 0,
                expression: "-2*k_cb_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 5,
                col: 2,
                expression: "-2*k_cb_y*z12",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 5,
                col: 4,
                expression: "-2*k_cb_y*x12",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 5,
                col: 5,
                expression: "2*k_cb_y + 2*k_bbf_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 5,
                col: 11,
                expression: "-2*k_bbf_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 5,
                col: 13,
                expression: "2*k_bbf_y*z24",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 6,
                col: 1,
                expression: "-2*k_cb_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 6,
                col: 3,
                expression: "2*k_cb_z*x12",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 6,
                col: 6,
                expression: "2*k_cb_z + 4*k_bbf_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 6,
                col: 12,
                expression: "-4*k_bbf_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 7,
                col: 2,
                expression: "-2*k_cb_z*t_c^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 7,
                col: 7,
                expression: "2*k_cb_z*t_c^2 + 4*k_bbf_z*t_b^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 7,
                col: 13,
                expression: "-4*k_bbf_z*t_b^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 8,
                col: 0,
                expression: "-2*k_cb_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 8,
                col: 2,
                expression: "-2*k_cb_y*z12",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 8,
                col: 4,
                expression: "2*k_cb_y*x12",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 8,
                col: 8,
                expression: "2*k_cb_y + 2*k_bbf_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 8,
                col: 16,
                expression: "-2*k_bbf_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 8,
                col: 18,
                expression: "2*k_bbf_y*z24",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 9,
                col: 1,
                expression: "-2*k_cb_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 9,
                col: 3,
                expression: "-2*k_cb_z*x12",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 9,
                col: 9,
                expression: "2*k_cb_z + 4*k_bbf_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 9,
                col: 17,
                expression: "-4*k_bbf_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 10,
                col: 2,
                expression: "-2*k_cb_z*t_c^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 10,
                col: 10,
                expression: "2*k_cb_z*t_c^2 + 4*k_bbf_z*t_b^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 10,
                col: 18,
                expression: "-4*k_bbf_z*t_b^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 11,
                col: 5,
                expression: "-2*k_bbf_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 11,
                col: 11,
                expression: "2*k_bbf_y + 4*k_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 11,
                col: 13,
                expression: "-2*k_bbf_y*z24 + 4*k_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 11,
                col: 21,
                expression: "-2*k_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 11,
                col: 25,
                expression: "-2*k_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 12,
                col: 6,
                expression: "-4*k_bbf_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 12,
                col: 12,
                expression: "4*k_bbf_z + 8*k_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 12,
                col: 22,
                expression: "-4*k_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 12,
                col: 26,
                expression: "-4*k_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 13,
                col: 5,
                expression: "2*k_bbf_y*z24",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 13,
                col: 7,
                expression: "-4*k_bbf_z*t_b^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 13,
                col: 11,
                expression: "-2*k_bbf_y*z24 + 4*k_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 13,
                col: 13,
                expression: "2*k_bbf_y*z24^2 + 4*k_bbf_z*t_b^2 + 4*k_bfwa_y*z46^2 + 8*k_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 13,
                col: 21,
                expression: "-2*k_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 13,
                col: 23,
                expression: "-4*k_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 13,
                col: 25,
                expression: "-2*k_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 13,
                col: 27,
                expression: "-4*k_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 14,
                col: 14,
                expression: "8*k_bfwa_z*x46^2 + 8*k_bfwa_z*l_a^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 14,
                col: 22,
                expression: "4*k_bfwa_z*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 14,
                col: 26,
                expression: "-4*k_bfwa_z*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 15,
                col: 4,
                expression: "-2*k_bbf_y*t_b^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 15,
                col: 15,
                expression: "2*k_bbf_y*t_b^2 + 4*k_bfwa_y*t_w^2 + 4*k_bfwa_y*x46^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 15,
                col: 21,
                expression: "-2*k_bfwa_y*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 15,
                col: 24,
                expression: "-2*k_bfwa_y*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 15,
                col: 25,
                expression: "2*k_bfwa_y*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 15,
                col: 28,
                expression: "-2*k_bfwa_y*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 16,
                col: 8,
                expression: "-2*k_bbf_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 16,
                col: 16,
                expression: "2*k_bbf_y + 4*k_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 16,
                col: 18,
                expression: "-2*k_bbf_y*z24 + 4*k_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 16,
                col: 29,
                expression: "-2*k_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 16,
                col: 33,
                expression: "-2*k_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 17,
                col: 9,
                expression: "-4*k_bbf_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 17,
                col: 17,
                expression: "4*k_bbf_z + 8*k_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 17,
                col: 30,
                expression: "-4*k_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 17,
                col: 34,
                expression: "-4*k_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 18,
                col: 8,
                expression: "2*k_bbf_y*z24",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 18,
                col: 10,
                expression: "-4*k_bbf_z*t_b^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 18,
                col: 16,
                expression: "-2*k_bbf_y*z24 + 4*k_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 18,
                col: 18,
                expression: "2*k_bbf_y*z24^2 + 4*k_bbf_z*t_b^2 + 4*k_bfwa_y*z46^2 + 8*k_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 18,
                col: 29,
                expression: "-2*k_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 18,
                col: 31,
                expression: "-4*k_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 18,
                col: 33,
                expression: "-2*k_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 18,
                col: 35,
                expression: "-4*k_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 19,
                col: 19,
                expression: "8*k_bfwa_z*x46^2 + 8*k_bfwa_z*l_a^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 19,
                col: 30,
                expression: "4*k_bfwa_z*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 19,
                col: 34,
                expression: "-4*k_bfwa_z*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 20,
                col: 4,
                expression: "-2*k_bbf_y*t_b^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 20,
                col: 20,
                expression: "2*k_bbf_y*t_b^2 + 4*k_bfwa_y*t_w^2 + 4*k_bfwa_y*x46^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 20,
                col: 29,
                expression: "-2*k_bfwa_y*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 20,
                col: 32,
                expression: "-2*k_bfwa_y*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 20,
                col: 33,
                expression: "2*k_bfwa_y*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 20,
                col: 36,
                expression: "-2*k_bfwa_y*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 21,
                col: 11,
                expression: "-2*k_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 21,
                col: 13,
                expression: "-2*k_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 21,
                col: 15,
                expression: "-2*k_bfwa_y*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 21,
                col: 21,
                expression: "m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + 2*k_bfwa_y + m_w*conicity*g/a",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 21,
                col: 24,
                expression: "-2*f11",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 22,
                col: 12,
                expression: "-4*k_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 22,
                col: 14,
                expression: "4*k_bfwa_z*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 22,
                col: 22,
                expression: "2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 23,
                col: 13,
                expression: "-4*k_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 23,
                col: 23,
                expression: "2*a^2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 24,
                col: 15,
                expression: "-2*k_bfwa_y*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 24,
                col: 21,
                expression: "2*a*conicity*f33/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 24,
                col: 24,
                expression: "-m_w*a*conicity*g - m_b*a*conicity*g/2 - m_bf*a*conicity*g/2 - m_c*a*conicity*g/4 + 2*k_bfwa_y*t_w^2 + 2*f12",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 25,
                col: 11,
                expression: "-2*k_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 25,
                col: 13,
                expression: "-2*k_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 25,
                col: 15,
                expression: "2*k_bfwa_y*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 25,
                col: 25,
                expression: "m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + 2*k_bfwa_y + m_w*conicity*g/a",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 25,
                col: 28,
                expression: "-2*f11",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 26,
                col: 12,
                expression: "-4*k_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 26,
                col: 14,
                expression: "-4*k_bfwa_z*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 26,
                col: 26,
                expression: "2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 27,
                col: 13,
                expression: "-4*k_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 27,
                col: 27,
                expression: "2*a^2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 28,
                col: 15,
                expression: "-2*k_bfwa_y*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 28,
                col: 25,
                expression: "2*a*conicity*f33/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 28,
                col: 28,
                expression: "-m_w*a*conicity*g - m_b*a*conicity*g/2 - m_bf*a*conicity*g/2 - m_c*a*conicity*g/4 + 2*k_bfwa_y*t_w^2 + 2*f12",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 29,
                col: 16,
                expression: "-2*k_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 29,
                col: 18,
                expression: "-2*k_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 29,
                col: 20,
                expression: "-2*k_bfwa_y*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 29,
                col: 29,
                expression: "m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + 2*k_bfwa_y + m_w*conicity*g/a",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 29,
                col: 32,
                expression: "-2*f11",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 30,
                col: 17,
                expression: "-4*k_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 30,
                col: 19,
                expression: "4*k_bfwa_z*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 30,
                col: 30,
                expression: "2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 31,
                col: 18,
                expression: "-4*k_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 31,
                col: 31,
                expression: "2*a^2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 32,
                col: 20,
                expression: "-2*k_bfwa_y*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 32,
                col: 29,
                expression: "2*a*conicity*f33/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 32,
                col: 32,
                expression: "-m_w*a*conicity*g - m_b*a*conicity*g/2 - m_bf*a*conicity*g/2 - m_c*a*conicity*g/4 + 2*k_bfwa_y*t_w^2 + 2*f12",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 33,
                col: 16,
                expression: "-2*k_bfwa_y",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 33,
                col: 18,
                expression: "-2*k_bfwa_y*z46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 33,
                col: 20,
                expression: "2*k_bfwa_y*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 33,
                col: 33,
                expression: "m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + 2*k_bfwa_y + m_w*conicity*g/a",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 33,
                col: 36,
                expression: "-2*f11",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 34,
                col: 17,
                expression: "-4*k_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 34,
                col: 19,
                expression: "-4*k_bfwa_z*x46",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 34,
                col: 34,
                expression: "2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 35,
                col: 18,
                expression: "-4*k_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 35,
                col: 35,
                expression: "2*a^2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 36,
                col: 20,
                expression: "-2*k_bfwa_y*t_w^2",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 36,
                col: 33,
                expression: "2*a*conicity*f33/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::K,
                row: 36,
                col: 36,
                expression: "-m_w*a*conicity*g - m_b*a*conicity*g/2 - m_bf*a*conicity*g/2 - m_c*a*conicity*g/4 + 2*k_bfwa_y*t_w^2 + 2*f12",
            },
            SymbolicEntry {
                matrix: MatrixKind::Ku,
                row: 21,
                col: 4,
                expression: "m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + m_w*conicity*g/a",
            },
            SymbolicEntry {
                matrix: MatrixKind::Ku,
                row: 22,
                col: 0,
                expression: "2/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            },
            SymbolicEntry {
                matrix: MatrixKind::Ku,
                row: 24,
                col: 4,
                expression: "2*a*conicity*f33/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::Ku,
                row: 25,
                col: 5,
                expression: "m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + m_w*conicity*g/a",
            },
            SymbolicEntry {
                matrix: MatrixKind::Ku,
                row: 26,
                col: 1,
                expression: "2/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            },
            SymbolicEntry {
                matrix: MatrixKind::Ku,
                row: 28,
                col: 5,
                expression: "2*a*conicity*f33/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::Ku,
                row: 29,
                col: 6,
                expression: "m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + m_w*conicity*g/a",
            },
            SymbolicEntry {
                matrix: MatrixKind::Ku,
                row: 30,
                col: 2,
                expression: "2/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            },
            SymbolicEntry {
                matrix: MatrixKind::Ku,
                row: 32,
                col: 6,
                expression: "2*a*conicity*f33/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::Ku,
                row: 33,
                col: 7,
                expression: "m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + m_w*conicity*g/a",
            },
            SymbolicEntry {
                matrix: MatrixKind::Ku,
                row: 34,
                col: 3,
                expression: "2/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            },
            SymbolicEntry {
                matrix: MatrixKind::Ku,
                row: 36,
                col: 7,
                expression: "2*a*conicity*f33/r0",
            },
            SymbolicEntry {
                matrix: MatrixKind::Cu,
                row: 21,
                col: 4,
                expression: "2*f11/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::Cu,
                row: 22,
                col: 0,
                expression: "2/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            },
            SymbolicEntry {
                matrix: MatrixKind::Cu,
                row: 24,
                col: 4,
                expression: "-2*f12/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::Cu,
                row: 25,
                col: 5,
                expression: "2*f11/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::Cu,
                row: 26,
                col: 1,
                expression: "2/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            },
            SymbolicEntry {
                matrix: MatrixKind::Cu,
                row: 28,
                col: 5,
                expression: "-2*f12/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::Cu,
                row: 29,
                col: 6,
                expression: "2*f11/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::Cu,
                row: 30,
                col: 2,
                expression: "2/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            },
            SymbolicEntry {
                matrix: MatrixKind::Cu,
                row: 32,
                col: 6,
                expression: "-2*f12/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::Cu,
                row: 33,
                col: 7,
                expression: "2*f11/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::Cu,
                row: 34,
                col: 3,
                expression: "2/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            },
            SymbolicEntry {
                matrix: MatrixKind::Cu,
                row: 36,
                col: 7,
                expression: "-2*f12/speed",
            },
            SymbolicEntry {
                matrix: MatrixKind::StaticLoad,
                row: 1,
                col: 0,
                expression: "m_c*g",
            },
            SymbolicEntry {
                matrix: MatrixKind::StaticLoad,
                row: 6,
                col: 0,
                expression: "m_b*g",
            },
            SymbolicEntry {
                matrix: MatrixKind::StaticLoad,
                row: 9,
                col: 0,
                expression: "m_b*g",
            },
            SymbolicEntry {
                matrix: MatrixKind::StaticLoad,
                row: 12,
                col: 0,
                expression: "m_bf*g",
            },
            SymbolicEntry {
                matrix: MatrixKind::StaticLoad,
                row: 17,
                col: 0,
                expression: "m_bf*g",
            },
            SymbolicEntry {
                matrix: MatrixKind::StaticLoad,
                row: 22,
                col: 0,
                expression: "m_w*g",
            },
            SymbolicEntry {
                matrix: MatrixKind::StaticLoad,
                row: 26,
                col: 0,
                expression: "m_w*g",
            },
            SymbolicEntry {
                matrix: MatrixKind::StaticLoad,
                row: 30,
                col: 0,
                expression: "m_w*g",
            },
            SymbolicEntry {
                matrix: MatrixKind::StaticLoad,
                row: 34,
                col: 0,
                expression: "m_w*g",
            },
            SymbolicEntry {
                matrix: MatrixKind::Co,
                row: 0,
                col: 1,
                expression: "1",
            },
            SymbolicEntry {
                matrix: MatrixKind::Co,
                row: 1,
                col: 0,
                expression: "1",
            },
            SymbolicEntry {
                matrix: MatrixKind::Co,
                row: 2,
                col: 1,
                expression: "1",
            },
            SymbolicEntry {
                matrix: MatrixKind::Co,
                row: 2,
                col: 3,
                expression: "-x12",
            },
            SymbolicEntry {
                matrix: MatrixKind::Co,
                row: 3,
                col: 0,
                expression: "1",
            },
            SymbolicEntry {
                matrix: MatrixKind::Co,
                row: 3,
                col: 4,
                expression: "x12",
            },
            SymbolicEntry {
                matrix: MatrixKind::Co,
                row: 4,
                col: 1,
                expression: "1",
            },
            SymbolicEntry {
                matrix: MatrixKind::Co,
                row: 4,
                col: 3,
                expression: "x12",
            },
            SymbolicEntry {
                matrix: MatrixKind::Co,
                row: 5,
                col: 0,
                expression: "1",
            },
            SymbolicEntry {
                matrix: MatrixKind::Co,
                row: 5,
                col: 4,
                expression: "-x12",
            },
        ],
    },
    matrices: |values| matrices(&Params::from_values(values)),
    derivatives: |values, index| derivatives(&Params::from_values(values), index),
};
/// Parameter values in SI units; `Default` holds the values of the model file.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    /// car body mass, kg (model file: 33740 kg; Table 1)
    pub m_c: f64,
    /// bolster mass, kg (model file: 400 kg; Table 1)
    pub m_b: f64,
    /// bogie frame mass, kg (model file: 2600 kg; Table 1)
    pub m_bf: f64,
    /// wheel axle mass, kg (model file: 1600 kg; Table 1)
    pub m_w: f64,
    /// car body roll inertia, kg*m^2 (model file: 56932 kg*m^2; Table 1)
    pub i_cx: f64,
    /// car body pitch inertia, kg*m^2 (model file: 1307220 kg*m^2; Table 1)
    pub i_cy: f64,
    /// car body yaw inertia, kg*m^2 (model file: 1309744 kg*m^2; Table 1)
    pub i_cz: f64,
    /// bolster roll inertia, kg*m^2 (model file: 307 kg*m^2; Table 1)
    pub i_bx: f64,
    /// bogie frame roll inertia, kg*m^2 (model file: 1713 kg*m^2; Table 1)
    pub i_bfx: f64,
    /// bogie frame pitch inertia, kg*m^2 (model file: 3206 kg*m^2; Table 1)
    pub i_bfy: f64,
    /// bogie frame yaw inertia, kg*m^2 (model file: 4763 kg*m^2; Table 1)
    pub i_bfz: f64,
    /// wheel axle roll inertia, kg*m^2 (model file: 1271 kg*m^2; Table 1)
    pub i_wx: f64,
    /// wheel axle spin inertia, kg*m^2 (model file: 117 kg*m^2; Table 1)
    pub i_wy: f64,
    /// wheel axle yaw inertia, kg*m^2 (model file: 1271 kg*m^2; Table 1)
    pub i_wz: f64,
    /// car body-bolster vertical stiffness, each of 2 side bearers per bolster, N/m (model file: 35 MN/m; Table 1)
    pub k_cb_z: f64,
    /// car body-bolster lateral stiffness, each of 2 per bolster, N/m (model file: 17.5 MN/m; Table 1)
    pub k_cb_y: f64,
    /// car body-bolster vertical damping, each of 2 side bearers per bolster, N*s/m (model file: 0.0311 MN*s/m; Table 1)
    pub c_cb_z: f64,
    /// car body-bolster lateral damping, each of 2 per bolster, N*s/m (model file: 0.0156 MN*s/m; Table 1)
    pub c_cb_y: f64,
    /// secondary vertical stiffness, each of 4 springs per bogie, N/m (model file: 0.4571 MN/m; Table 1)
    pub k_bbf_z: f64,
    /// secondary lateral stiffness, each of 2 per bogie (also longitudinal, per side), N/m (model file: 0.2066 MN/m; Table 1)
    pub k_bbf_y: f64,
    /// secondary vertical damping, each of 2 dampers per bogie, N*s/m (model file: 0.0589 MN*s/m; Table 1)
    pub c_bbf_z: f64,
    /// secondary lateral damping, each of 2 per bogie, N*s/m (model file: 1 MN*s/m; Table 1)
    pub c_bbf_y: f64,
    /// primary vertical stiffness, each of 4 springs per axle, N/m (model file: 0.26454 MN/m; Table 1)
    pub k_bfwa_z: f64,
    /// primary lateral stiffness, each of 2 per axle (also longitudinal), N/m (model file: 11.5 MN/m; Table 1)
    pub k_bfwa_y: f64,
    /// primary vertical damping, each of 4 per axle, N*s/m (model file: 0.0206 MN*s/m; Table 1)
    pub c_bfwa_z: f64,
    /// primary lateral damping, each of 2 per axle, N*s/m (model file: 0.5 MN*s/m; Table 1)
    pub c_bfwa_y: f64,
    /// lateral arm of the side bearers, m (model file: 0.8 m; Table 1)
    pub t_c: f64,
    /// lateral arm of the secondary springs, m (model file: 1.127 m; Table 1)
    pub t_b: f64,
    /// lateral arm of the primary springs, m (model file: 1.079 m; Table 1)
    pub t_w: f64,
    /// vertical distance car body c.g. to bolster c.g., m (model file: 1.286 m; Table 1)
    pub z12: f64,
    /// vertical distance bolster c.g. to bogie frame c.g., m (model file: 0.1435 m; Table 1)
    pub z24: f64,
    /// vertical distance bogie frame c.g. to axle centre, m (model file: 0.209 m; Table 1)
    pub z46: f64,
    /// half distance between bogie centres, m (model file: 7.3915 m; Table 1)
    pub x12: f64,
    /// half wheelbase of a bogie, m (model file: 1.448 m; Table 1)
    pub x46: f64,
    /// longitudinal offset of the primary springs from the axle, m (model file: 0.285 m; Table 1)
    pub l_a: f64,
    /// half contact-point spacing, m (model file: 0.871 m; Table 1)
    pub a: f64,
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
    /// running speed, m/s (model file: 130 km/h; assumed: the paper's running speed)
    pub speed: f64,
    /// wheel rolling radius, m (model file: 0.4575 m; assumed: new ICF wheel, 915 mm diameter)
    pub r0: f64,
    /// gravitational acceleration, m/s^2 (model file: 9.81 m/s^2; assumed: standard gravity)
    pub g: f64,
    /// rail pad stiffness under one wheel, N/m (model file: 60 MN/m; assumed: standard ballasted-track values (Zhai))
    pub k_pad: f64,
    /// ballast stiffness under one wheel, N/m (model file: 240 MN/m; assumed: standard ballasted-track values (Zhai))
    pub k_ballast: f64,
    /// subgrade stiffness under one wheel, N/m (model file: 65 MN/m; assumed: standard ballasted-track values (Zhai))
    pub k_subgrade: f64,
    /// rail pad damping under one wheel, N*s/m (model file: 50 kN*s/m; assumed: standard ballasted-track values (Zhai))
    pub c_pad: f64,
    /// ballast damping under one wheel, N*s/m (model file: 58.8 kN*s/m; assumed: standard ballasted-track values (Zhai))
    pub c_ballast: f64,
    /// subgrade damping under one wheel, N*s/m (model file: 31 kN*s/m; assumed: standard ballasted-track values (Zhai))
    pub c_subgrade: f64,
}
impl Default for Params {
    fn default() -> Params {
        Params {
            m_c: 33740.0,
            m_b: 400.0,
            m_bf: 2600.0,
            m_w: 1600.0,
            i_cx: 56932.0,
            i_cy: 1307220.0,
            i_cz: 1309744.0,
            i_bx: 307.0,
            i_bfx: 1713.0,
            i_bfy: 3206.0,
            i_bfz: 4763.0,
            i_wx: 1271.0,
            i_wy: 117.0,
            i_wz: 1271.0,
            k_cb_z: 35000000.0,
            k_cb_y: 17500000.0,
            c_cb_z: 31100.0,
            c_cb_y: 15600.0,
            k_bbf_z: 457100.0,
            k_bbf_y: 206600.0,
            c_bbf_z: 58900.0,
            c_bbf_y: 1000000.0,
            k_bfwa_z: 264540.0,
            k_bfwa_y: 11500000.0,
            c_bfwa_z: 20600.0,
            c_bfwa_y: 500000.0,
            t_c: 0.8,
            t_b: 1.127,
            t_w: 1.079,
            z12: 1.286,
            z24: 0.1435,
            z46: 0.209,
            x12: 7.3915,
            x46: 1.448,
            l_a: 0.285,
            a: 0.871,
            conicity: 0.15,
            f11: 7584800.0,
            f12: 15334.0,
            f22: 61.56,
            f33: 8660500.0,
            speed: 36.111111111111114,
            r0: 0.4575,
            g: 9.81,
            k_pad: 60000000.0,
            k_ballast: 240000000.0,
            k_subgrade: 65000000.0,
            c_pad: 50000.0,
            c_ballast: 58800.0,
            c_subgrade: 31000.0,
        }
    }
}
impl Params {
    /// The values in the order of the model's parameters, as `runtime::Model` takes them.
    pub fn values(&self) -> Vec<f64> {
        vec![
            self.m_c, self.m_b, self.m_bf, self.m_w, self.i_cx, self.i_cy, self.i_cz,
            self.i_bx, self.i_bfx, self.i_bfy, self.i_bfz, self.i_wx, self.i_wy, self
            .i_wz, self.k_cb_z, self.k_cb_y, self.c_cb_z, self.c_cb_y, self.k_bbf_z, self
            .k_bbf_y, self.c_bbf_z, self.c_bbf_y, self.k_bfwa_z, self.k_bfwa_y, self
            .c_bfwa_z, self.c_bfwa_y, self.t_c, self.t_b, self.t_w, self.z12, self.z24,
            self.z46, self.x12, self.x46, self.l_a, self.a, self.conicity, self.f11, self
            .f12, self.f22, self.f33, self.speed, self.r0, self.g, self.k_pad, self
            .k_ballast, self.k_subgrade, self.c_pad, self.c_ballast, self.c_subgrade
        ]
    }
    /// The parameters from one value per parameter, in the model's order.
    fn from_values(values: &[f64]) -> Params {
        Params {
            m_c: values[0],
            m_b: values[1],
            m_bf: values[2],
            m_w: values[3],
            i_cx: values[4],
            i_cy: values[5],
            i_cz: values[6],
            i_bx: values[7],
            i_bfx: values[8],
            i_bfy: values[9],
            i_bfz: values[10],
            i_wx: values[11],
            i_wy: values[12],
            i_wz: values[13],
            k_cb_z: values[14],
            k_cb_y: values[15],
            c_cb_z: values[16],
            c_cb_y: values[17],
            k_bbf_z: values[18],
            k_bbf_y: values[19],
            c_bbf_z: values[20],
            c_bbf_y: values[21],
            k_bfwa_z: values[22],
            k_bfwa_y: values[23],
            c_bfwa_z: values[24],
            c_bfwa_y: values[25],
            t_c: values[26],
            t_b: values[27],
            t_w: values[28],
            z12: values[29],
            z24: values[30],
            z46: values[31],
            x12: values[32],
            x46: values[33],
            l_a: values[34],
            a: values[35],
            conicity: values[36],
            f11: values[37],
            f12: values[38],
            f22: values[39],
            f33: values[40],
            speed: values[41],
            r0: values[42],
            g: values[43],
            k_pad: values[44],
            k_ballast: values[45],
            k_subgrade: values[46],
            c_pad: values[47],
            c_ballast: values[48],
            c_subgrade: values[49],
        }
    }
}
/// M, C, K, Ku, Cu, the static load, Co and the input positions at `p`.
pub fn matrices(p: &Params) -> Matrices {
    let t0 = 4.0 * p.c_cb_y * p.z12;
    let t1 = 2.0 * p.c_cb_y;
    let t2 = -t1;
    let t3 = 2.0 * p.c_cb_z;
    let t4 = -t3;
    let t5 = f64::powi(p.t_c, 2);
    let t6 = f64::powi(p.z12, 2);
    let t7 = -(2.0 * p.c_cb_y * p.z12);
    let t8 = 2.0 * p.c_cb_z * t5;
    let t9 = -t8;
    let t10 = f64::powi(p.x12, 2);
    let t11 = 2.0 * p.c_cb_z * p.x12;
    let t12 = -t11;
    let t13 = 2.0 * p.c_cb_y * p.x12;
    let t14 = -t13;
    let t15 = 2.0 * p.c_bbf_y;
    let t16 = t1 + t15;
    let t17 = -t15;
    let t18 = 2.0 * p.c_bbf_y * p.z24;
    let t19 = 2.0 * p.c_bbf_z;
    let t20 = t3 + t19;
    let t21 = -t19;
    let t22 = f64::powi(p.t_b, 2);
    let t23 = 2.0 * p.c_bbf_z * t22;
    let t24 = t8 + t23;
    let t25 = -t23;
    let t26 = 4.0 * p.c_bfwa_y;
    let t27 = t15 + t26;
    let t28 = 4.0 * p.c_bfwa_y * p.z46;
    let t29 = -t18 + t28;
    let t30 = 2.0 * p.c_bfwa_y;
    let t31 = -t30;
    let t32 = 8.0 * p.c_bfwa_z;
    let t33 = t19 + t32;
    let t34 = 4.0 * p.c_bfwa_z;
    let t35 = -t34;
    let t36 = f64::powi(p.z24, 2);
    let t37 = 2.0 * p.c_bbf_y * t36;
    let t38 = f64::powi(p.z46, 2);
    let t39 = 4.0 * p.c_bfwa_y * t38;
    let t40 = f64::powi(p.t_w, 2);
    let t41 = 8.0 * p.c_bfwa_z * t40;
    let t42 = t23 + t37 + t39 + t41;
    let t43 = -(2.0 * p.c_bfwa_y * p.z46);
    let t44 = 4.0 * p.c_bfwa_z * t40;
    let t45 = -t44;
    let t46 = f64::powi(p.x46, 2);
    let t47 = 8.0 * p.c_bfwa_z * t46;
    let t48 = f64::powi(p.l_a, 2);
    let t49 = 8.0 * p.c_bfwa_z * t48;
    let t50 = t47 + t49;
    let t51 = 4.0 * p.c_bfwa_z * p.x46;
    let t52 = -t51;
    let t53 = 4.0 * p.c_bfwa_y * t46;
    let t54 = 2.0 * p.c_bfwa_y * p.x46;
    let t55 = -t54;
    let t56 = 2.0 * p.f11 / p.speed;
    let t57 = t30 + t56;
    let t58 = 2.0 * p.f12 / p.speed;
    let t59 = 1.0 / f64::powi(p.c_pad, 1);
    let t60 = 1.0 / f64::powi(p.c_ballast, 1);
    let t61 = 1.0 / f64::powi(p.c_subgrade, 1);
    let t62 = t59 + t60 + t61;
    let t63 = 2.0 / t62;
    let t64 = t63 + t34;
    let t65 = f64::powi(p.a, 2);
    let t66 = 2.0 * t65 / t62;
    let t67 = t66 + t44;
    let t68 = p.i_wy * p.speed / p.r0;
    let t69 = -t68;
    let t70 = -t58;
    let t71 = 2.0 * p.f22 / p.speed;
    let t72 = 2.0 * p.f33 * t65 / p.speed;
    let t73 = t71 + t72;
    let t74 = 4.0 * p.k_cb_y * p.z12;
    let t75 = 2.0 * p.k_cb_y;
    let t76 = -t75;
    let t77 = 2.0 * p.k_cb_z;
    let t78 = -t77;
    let t79 = -(2.0 * p.k_cb_y * p.z12);
    let t80 = 2.0 * p.k_cb_z * t5;
    let t81 = -t80;
    let t82 = 2.0 * p.k_cb_z * p.x12;
    let t83 = -t82;
    let t84 = 2.0 * p.k_cb_y * p.x12;
    let t85 = -t84;
    let t86 = 2.0 * p.k_bbf_y * t22;
    let t87 = -t86;
    let t88 = 2.0 * p.k_bbf_y;
    let t89 = t75 + t88;
    let t90 = -t88;
    let t91 = 2.0 * p.k_bbf_y * p.z24;
    let t92 = 4.0 * p.k_bbf_z;
    let t93 = t77 + t92;
    let t94 = -t92;
    let t95 = 4.0 * p.k_bbf_z * t22;
    let t96 = t80 + t95;
    let t97 = -t95;
    let t98 = 4.0 * p.k_bfwa_y;
    let t99 = t88 + t98;
    let t100 = 4.0 * p.k_bfwa_y * p.z46;
    let t101 = -t91 + t100;
    let t102 = 2.0 * p.k_bfwa_y;
    let t103 = -t102;
    let t104 = 8.0 * p.k_bfwa_z;
    let t105 = t92 + t104;
    let t106 = 4.0 * p.k_bfwa_z;
    let t107 = -t106;
    let t108 = 2.0 * p.k_bbf_y * t36;
    let t109 = 4.0 * p.k_bfwa_y * t38;
    let t110 = 8.0 * p.k_bfwa_z * t40;
    let t111 = t108 + t95 + t109 + t110;
    let t112 = -(2.0 * p.k_bfwa_y * p.z46);
    let t113 = 4.0 * p.k_bfwa_z * t40;
    let t114 = -t113;
    let t115 = 8.0 * p.k_bfwa_z * t46;
    let t116 = 8.0 * p.k_bfwa_z * t48;
    let t117 = t115 + t116;
    let t118 = 4.0 * p.k_bfwa_z * p.x46;
    let t119 = -t118;
    let t120 = 4.0 * p.k_bfwa_y * t40;
    let t121 = 4.0 * p.k_bfwa_y * t46;
    let t122 = t86 + t120 + t121;
    let t123 = 2.0 * p.k_bfwa_y * p.x46;
    let t124 = -t123;
    let t125 = 2.0 * p.k_bfwa_y * t40;
    let t126 = -t125;
    let t127 = p.m_b * p.conicity * p.g / 2.0 / p.a;
    let t128 = p.m_bf * p.conicity * p.g / 2.0 / p.a;
    let t129 = p.m_c * p.conicity * p.g / 4.0 / p.a;
    let t130 = p.m_w * p.conicity * p.g / p.a;
    let t131 = t127 + t128 + t129 + t102 + t130;
    let t132 = -(2.0 * p.f11);
    let t133 = 1.0 / f64::powi(p.k_pad, 1);
    let t134 = 1.0 / f64::powi(p.k_ballast, 1);
    let t135 = 1.0 / f64::powi(p.k_subgrade, 1);
    let t136 = t133 + t134 + t135;
    let t137 = 2.0 / t136;
    let t138 = t137 + t106;
    let t139 = 2.0 * t65 / t136;
    let t140 = t139 + t113;
    let t141 = 2.0 * p.a * p.conicity * p.f33 / p.r0;
    let t142 = 2.0 * p.f12;
    let t143 = -p.m_w * p.a * p.conicity * p.g - p.m_b * p.a * p.conicity * p.g / 2.0
        - p.m_bf * p.a * p.conicity * p.g / 2.0 - p.m_c * p.a * p.conicity * p.g / 4.0
        + t125 + t142;
    let t144 = t127 + t128 + t129 + t130;
    let t145 = p.m_b * p.g;
    let t146 = p.m_bf * p.g;
    let t147 = p.m_w * p.g;
    let t148 = -p.x12;
    let t149 = p.x12 + p.x46;
    let t150 = p.x12 - p.x46;
    let t151 = p.x46 - p.x12;
    let t152 = -p.x12 - p.x46;
    let mut out = Matrices::zeros(37, 8, 6);
    out.m[(0, 0)] = p.m_c;
    out.m[(1, 1)] = p.m_c;
    out.m[(2, 2)] = p.i_cx;
    out.m[(3, 3)] = p.i_cy;
    out.m[(4, 4)] = p.i_cz;
    out.m[(5, 5)] = p.m_b;
    out.m[(6, 6)] = p.m_b;
    out.m[(7, 7)] = p.i_bx;
    out.m[(8, 8)] = p.m_b;
    out.m[(9, 9)] = p.m_b;
    out.m[(10, 10)] = p.i_bx;
    out.m[(11, 11)] = p.m_bf;
    out.m[(12, 12)] = p.m_bf;
    out.m[(13, 13)] = p.i_bfx;
    out.m[(14, 14)] = p.i_bfy;
    out.m[(15, 15)] = p.i_bfz;
    out.m[(16, 16)] = p.m_bf;
    out.m[(17, 17)] = p.m_bf;
    out.m[(18, 18)] = p.i_bfx;
    out.m[(19, 19)] = p.i_bfy;
    out.m[(20, 20)] = p.i_bfz;
    out.m[(21, 21)] = p.m_w;
    out.m[(22, 22)] = p.m_w;
    out.m[(23, 23)] = p.i_wx;
    out.m[(24, 24)] = p.i_wz;
    out.m[(25, 25)] = p.m_w;
    out.m[(26, 26)] = p.m_w;
    out.m[(27, 27)] = p.i_wx;
    out.m[(28, 28)] = p.i_wz;
    out.m[(29, 29)] = p.m_w;
    out.m[(30, 30)] = p.m_w;
    out.m[(31, 31)] = p.i_wx;
    out.m[(32, 32)] = p.i_wz;
    out.m[(33, 33)] = p.m_w;
    out.m[(34, 34)] = p.m_w;
    out.m[(35, 35)] = p.i_wx;
    out.m[(36, 36)] = p.i_wz;
    out.c[(0, 0)] = 4.0 * p.c_cb_y;
    out.c[(0, 2)] = t0;
    out.c[(0, 5)] = t2;
    out.c[(0, 8)] = t2;
    out.c[(1, 1)] = 4.0 * p.c_cb_z;
    out.c[(1, 6)] = t4;
    out.c[(1, 9)] = t4;
    out.c[(2, 0)] = t0;
    out.c[(2, 2)] = 4.0 * p.c_cb_z * t5 + 4.0 * p.c_cb_y * t6;
    out.c[(2, 5)] = t7;
    out.c[(2, 7)] = t9;
    out.c[(2, 8)] = t7;
    out.c[(2, 10)] = t9;
    out.c[(3, 3)] = 4.0 * p.c_cb_z * t10;
    out.c[(3, 6)] = t11;
    out.c[(3, 9)] = t12;
    out.c[(4, 4)] = 4.0 * p.c_cb_y * t10;
    out.c[(4, 5)] = t14;
    out.c[(4, 8)] = t13;
    out.c[(5, 0)] = t2;
    out.c[(5, 2)] = t7;
    out.c[(5, 4)] = t14;
    out.c[(5, 5)] = t16;
    out.c[(5, 11)] = t17;
    out.c[(5, 13)] = t18;
    out.c[(6, 1)] = t4;
    out.c[(6, 3)] = t11;
    out.c[(6, 6)] = t20;
    out.c[(6, 12)] = t21;
    out.c[(7, 2)] = t9;
    out.c[(7, 7)] = t24;
    out.c[(7, 13)] = t25;
    out.c[(8, 0)] = t2;
    out.c[(8, 2)] = t7;
    out.c[(8, 4)] = t13;
    out.c[(8, 8)] = t16;
    out.c[(8, 16)] = t17;
    out.c[(8, 18)] = t18;
    out.c[(9, 1)] = t4;
    out.c[(9, 3)] = t12;
    out.c[(9, 9)] = t20;
    out.c[(9, 17)] = t21;
    out.c[(10, 2)] = t9;
    out.c[(10, 10)] = t24;
    out.c[(10, 18)] = t25;
    out.c[(11, 5)] = t17;
    out.c[(11, 11)] = t27;
    out.c[(11, 13)] = t29;
    out.c[(11, 21)] = t31;
    out.c[(11, 25)] = t31;
    out.c[(12, 6)] = t21;
    out.c[(12, 12)] = t33;
    out.c[(12, 22)] = t35;
    out.c[(12, 26)] = t35;
    out.c[(13, 5)] = t18;
    out.c[(13, 7)] = t25;
    out.c[(13, 11)] = t29;
    out.c[(13, 13)] = t42;
    out.c[(13, 21)] = t43;
    out.c[(13, 23)] = t45;
    out.c[(13, 25)] = t43;
    out.c[(13, 27)] = t45;
    out.c[(14, 14)] = t50;
    out.c[(14, 22)] = t51;
    out.c[(14, 26)] = t52;
    out.c[(15, 15)] = t53;
    out.c[(15, 21)] = t55;
    out.c[(15, 25)] = t54;
    out.c[(16, 8)] = t17;
    out.c[(16, 16)] = t27;
    out.c[(16, 18)] = t29;
    out.c[(16, 29)] = t31;
    out.c[(16, 33)] = t31;
    out.c[(17, 9)] = t21;
    out.c[(17, 17)] = t33;
    out.c[(17, 30)] = t35;
    out.c[(17, 34)] = t35;
    out.c[(18, 8)] = t18;
    out.c[(18, 10)] = t25;
    out.c[(18, 16)] = t29;
    out.c[(18, 18)] = t42;
    out.c[(18, 29)] = t43;
    out.c[(18, 31)] = t45;
    out.c[(18, 33)] = t43;
    out.c[(18, 35)] = t45;
    out.c[(19, 19)] = t50;
    out.c[(19, 30)] = t51;
    out.c[(19, 34)] = t52;
    out.c[(20, 20)] = t53;
    out.c[(20, 29)] = t55;
    out.c[(20, 33)] = t54;
    out.c[(21, 11)] = t31;
    out.c[(21, 13)] = t43;
    out.c[(21, 15)] = t55;
    out.c[(21, 21)] = t57;
    out.c[(21, 24)] = t58;
    out.c[(22, 12)] = t35;
    out.c[(22, 14)] = t51;
    out.c[(22, 22)] = t64;
    out.c[(23, 13)] = t45;
    out.c[(23, 23)] = t67;
    out.c[(23, 24)] = t69;
    out.c[(24, 21)] = t70;
    out.c[(24, 23)] = t68;
    out.c[(24, 24)] = t73;
    out.c[(25, 11)] = t31;
    out.c[(25, 13)] = t43;
    out.c[(25, 15)] = t54;
    out.c[(25, 25)] = t57;
    out.c[(25, 28)] = t58;
    out.c[(26, 12)] = t35;
    out.c[(26, 14)] = t52;
    out.c[(26, 26)] = t64;
    out.c[(27, 13)] = t45;
    out.c[(27, 27)] = t67;
    out.c[(27, 28)] = t69;
    out.c[(28, 25)] = t70;
    out.c[(28, 27)] = t68;
    out.c[(28, 28)] = t73;
    out.c[(29, 16)] = t31;
    out.c[(29, 18)] = t43;
    out.c[(29, 20)] = t55;
    out.c[(29, 29)] = t57;
    out.c[(29, 32)] = t58;
    out.c[(30, 17)] = t35;
    out.c[(30, 19)] = t51;
    out.c[(30, 30)] = t64;
    out.c[(31, 18)] = t45;
    out.c[(31, 31)] = t67;
    out.c[(31, 32)] = t69;
    out.c[(32, 29)] = t70;
    out.c[(32, 31)] = t68;
    out.c[(32, 32)] = t73;
    out.c[(33, 16)] = t31;
    out.c[(33, 18)] = t43;
    out.c[(33, 20)] = t54;
    out.c[(33, 33)] = t57;
    out.c[(33, 36)] = t58;
    out.c[(34, 17)] = t35;
    out.c[(34, 19)] = t52;
    out.c[(34, 34)] = t64;
    out.c[(35, 18)] = t45;
    out.c[(35, 35)] = t67;
    out.c[(35, 36)] = t69;
    out.c[(36, 33)] = t70;
    out.c[(36, 35)] = t68;
    out.c[(36, 36)] = t73;
    out.k[(0, 0)] = 4.0 * p.k_cb_y;
    out.k[(0, 2)] = t74;
    out.k[(0, 5)] = t76;
    out.k[(0, 8)] = t76;
    out.k[(1, 1)] = 4.0 * p.k_cb_z;
    out.k[(1, 6)] = t78;
    out.k[(1, 9)] = t78;
    out.k[(2, 0)] = t74;
    out.k[(2, 2)] = 4.0 * p.k_cb_z * t5 + 4.0 * p.k_cb_y * t6;
    out.k[(2, 5)] = t79;
    out.k[(2, 7)] = t81;
    out.k[(2, 8)] = t79;
    out.k[(2, 10)] = t81;
    out.k[(3, 3)] = 4.0 * p.k_cb_z * t10;
    out.k[(3, 6)] = t82;
    out.k[(3, 9)] = t83;
    out.k[(4, 4)] = 4.0 * p.k_cb_y * t10 + 4.0 * p.k_bbf_y * t22;
    out.k[(4, 5)] = t85;
    out.k[(4, 8)] = t84;
    out.k[(4, 15)] = t87;
    out.k[(4, 20)] = t87;
    out.k[(5, 0)] = t76;
    out.k[(5, 2)] = t79;
    out.k[(5, 4)] = t85;
    out.k[(5, 5)] = t89;
    out.k[(5, 11)] = t90;
    out.k[(5, 13)] = t91;
    out.k[(6, 1)] = t78;
    out.k[(6, 3)] = t82;
    out.k[(6, 6)] = t93;
    out.k[(6, 12)] = t94;
    out.k[(7, 2)] = t81;
    out.k[(7, 7)] = t96;
    out.k[(7, 13)] = t97;
    out.k[(8, 0)] = t76;
    out.k[(8, 2)] = t79;
    out.k[(8, 4)] = t84;
    out.k[(8, 8)] = t89;
    out.k[(8, 16)] = t90;
    out.k[(8, 18)] = t91;
    out.k[(9, 1)] = t78;
    out.k[(9, 3)] = t83;
    out.k[(9, 9)] = t93;
    out.k[(9, 17)] = t94;
    out.k[(10, 2)] = t81;
    out.k[(10, 10)] = t96;
    out.k[(10, 18)] = t97;
    out.k[(11, 5)] = t90;
    out.k[(11, 11)] = t99;
    out.k[(11, 13)] = t101;
    out.k[(11, 21)] = t103;
    out.k[(11, 25)] = t103;
    out.k[(12, 6)] = t94;
    out.k[(12, 12)] = t105;
    out.k[(12, 22)] = t107;
    out.k[(12, 26)] = t107;
    out.k[(13, 5)] = t91;
    out.k[(13, 7)] = t97;
    out.k[(13, 11)] = t101;
    out.k[(13, 13)] = t111;
    out.k[(13, 21)] = t112;
    out.k[(13, 23)] = t114;
    out.k[(13, 25)] = t112;
    out.k[(13, 27)] = t114;
    out.k[(14, 14)] = t117;
    out.k[(14, 22)] = t118;
    out.k[(14, 26)] = t119;
    out.k[(15, 4)] = t87;
    out.k[(15, 15)] = t122;
    out.k[(15, 21)] = t124;
    out.k[(15, 24)] = t126;
    out.k[(15, 25)] = t123;
    out.k[(15, 28)] = t126;
    out.k[(16, 8)] = t90;
    out.k[(16, 16)] = t99;
    out.k[(16, 18)] = t101;
    out.k[(16, 29)] = t103;
    out.k[(16, 33)] = t103;
    out.k[(17, 9)] = t94;
    out.k[(17, 17)] = t105;
    out.k[(17, 30)] = t107;
    out.k[(17, 34)] = t107;
    out.k[(18, 8)] = t91;
    out.k[(18, 10)] = t97;
    out.k[(18, 16)] = t101;
    out.k[(18, 18)] = t111;
    out.k[(18, 29)] = t112;
    out.k[(18, 31)] = t114;
    out.k[(18, 33)] = t112;
    out.k[(18, 35)] = t114;
    out.k[(19, 19)] = t117;
    out.k[(19, 30)] = t118;
    out.k[(19, 34)] = t119;
    out.k[(20, 4)] = t87;
    out.k[(20, 20)] = t122;
    out.k[(20, 29)] = t124;
    out.k[(20, 32)] = t126;
    out.k[(20, 33)] = t123;
    out.k[(20, 36)] = t126;
    out.k[(21, 11)] = t103;
    out.k[(21, 13)] = t112;
    out.k[(21, 15)] = t124;
    out.k[(21, 21)] = t131;
    out.k[(21, 24)] = t132;
    out.k[(22, 12)] = t107;
    out.k[(22, 14)] = t118;
    out.k[(22, 22)] = t138;
    out.k[(23, 13)] = t114;
    out.k[(23, 23)] = t140;
    out.k[(24, 15)] = t126;
    out.k[(24, 21)] = t141;
    out.k[(24, 24)] = t143;
    out.k[(25, 11)] = t103;
    out.k[(25, 13)] = t112;
    out.k[(25, 15)] = t123;
    out.k[(25, 25)] = t131;
    out.k[(25, 28)] = t132;
    out.k[(26, 12)] = t107;
    out.k[(26, 14)] = t119;
    out.k[(26, 26)] = t138;
    out.k[(27, 13)] = t114;
    out.k[(27, 27)] = t140;
    out.k[(28, 15)] = t126;
    out.k[(28, 25)] = t141;
    out.k[(28, 28)] = t143;
    out.k[(29, 16)] = t103;
    out.k[(29, 18)] = t112;
    out.k[(29, 20)] = t124;
    out.k[(29, 29)] = t131;
    out.k[(29, 32)] = t132;
    out.k[(30, 17)] = t107;
    out.k[(30, 19)] = t118;
    out.k[(30, 30)] = t138;
    out.k[(31, 18)] = t114;
    out.k[(31, 31)] = t140;
    out.k[(32, 20)] = t126;
    out.k[(32, 29)] = t141;
    out.k[(32, 32)] = t143;
    out.k[(33, 16)] = t103;
    out.k[(33, 18)] = t112;
    out.k[(33, 20)] = t123;
    out.k[(33, 33)] = t131;
    out.k[(33, 36)] = t132;
    out.k[(34, 17)] = t107;
    out.k[(34, 19)] = t119;
    out.k[(34, 34)] = t138;
    out.k[(35, 18)] = t114;
    out.k[(35, 35)] = t140;
    out.k[(36, 20)] = t126;
    out.k[(36, 33)] = t141;
    out.k[(36, 36)] = t143;
    out.ku[(21, 4)] = t144;
    out.ku[(22, 0)] = t137;
    out.ku[(24, 4)] = t141;
    out.ku[(25, 5)] = t144;
    out.ku[(26, 1)] = t137;
    out.ku[(28, 5)] = t141;
    out.ku[(29, 6)] = t144;
    out.ku[(30, 2)] = t137;
    out.ku[(32, 6)] = t141;
    out.ku[(33, 7)] = t144;
    out.ku[(34, 3)] = t137;
    out.ku[(36, 7)] = t141;
    out.cu[(21, 4)] = t56;
    out.cu[(22, 0)] = t63;
    out.cu[(24, 4)] = t70;
    out.cu[(25, 5)] = t56;
    out.cu[(26, 1)] = t63;
    out.cu[(28, 5)] = t70;
    out.cu[(29, 6)] = t56;
    out.cu[(30, 2)] = t63;
    out.cu[(32, 6)] = t70;
    out.cu[(33, 7)] = t56;
    out.cu[(34, 3)] = t63;
    out.cu[(36, 7)] = t70;
    out.static_load[1] = p.m_c * p.g;
    out.static_load[6] = t145;
    out.static_load[9] = t145;
    out.static_load[12] = t146;
    out.static_load[17] = t146;
    out.static_load[22] = t147;
    out.static_load[26] = t147;
    out.static_load[30] = t147;
    out.static_load[34] = t147;
    out.co[(0, 1)] = 1.0;
    out.co[(1, 0)] = 1.0;
    out.co[(2, 1)] = 1.0;
    out.co[(2, 3)] = t148;
    out.co[(3, 0)] = 1.0;
    out.co[(3, 4)] = p.x12;
    out.co[(4, 1)] = 1.0;
    out.co[(4, 3)] = p.x12;
    out.co[(5, 0)] = 1.0;
    out.co[(5, 4)] = t148;
    out.input_positions[0] = t149;
    out.input_positions[1] = t150;
    out.input_positions[2] = t151;
    out.input_positions[3] = t152;
    out.input_positions[4] = t149;
    out.input_positions[5] = t150;
    out.input_positions[6] = t151;
    out.input_positions[7] = t152;
    out
}
/// ∂M/∂p, ∂C/∂p, ∂K/∂p, ∂Ku/∂p, ∂Cu/∂p, ∂Co/∂p and ∂(input positions)/∂p at `p` for
/// the parameter of the given index (the model's order), derived symbolically.
pub fn derivatives(p: &Params, index: usize) -> Derivatives {
    let mut d = Derivatives::zeros(37, 8, 6);
    match index {
        0 => {
            let t0 = p.conicity * p.g / 4.0 / p.a;
            let t1 = -(p.a * p.conicity * p.g / 4.0);
            d.m[(0, 0)] = 1.0;
            d.m[(1, 1)] = 1.0;
            d.k[(21, 21)] = t0;
            d.k[(24, 24)] = t1;
            d.k[(25, 25)] = t0;
            d.k[(28, 28)] = t1;
            d.k[(29, 29)] = t0;
            d.k[(32, 32)] = t1;
            d.k[(33, 33)] = t0;
            d.k[(36, 36)] = t1;
            d.ku[(21, 4)] = t0;
            d.ku[(25, 5)] = t0;
            d.ku[(29, 6)] = t0;
            d.ku[(33, 7)] = t0;
        }
        1 => {
            let t0 = p.conicity * p.g / 2.0 / p.a;
            let t1 = -(p.a * p.conicity * p.g / 2.0);
            d.m[(5, 5)] = 1.0;
            d.m[(6, 6)] = 1.0;
            d.m[(8, 8)] = 1.0;
            d.m[(9, 9)] = 1.0;
            d.k[(21, 21)] = t0;
            d.k[(24, 24)] = t1;
            d.k[(25, 25)] = t0;
            d.k[(28, 28)] = t1;
            d.k[(29, 29)] = t0;
            d.k[(32, 32)] = t1;
            d.k[(33, 33)] = t0;
            d.k[(36, 36)] = t1;
            d.ku[(21, 4)] = t0;
            d.ku[(25, 5)] = t0;
            d.ku[(29, 6)] = t0;
            d.ku[(33, 7)] = t0;
        }
        2 => {
            let t0 = p.conicity * p.g / 2.0 / p.a;
            let t1 = -(p.a * p.conicity * p.g / 2.0);
            d.m[(11, 11)] = 1.0;
            d.m[(12, 12)] = 1.0;
            d.m[(16, 16)] = 1.0;
            d.m[(17, 17)] = 1.0;
            d.k[(21, 21)] = t0;
            d.k[(24, 24)] = t1;
            d.k[(25, 25)] = t0;
            d.k[(28, 28)] = t1;
            d.k[(29, 29)] = t0;
            d.k[(32, 32)] = t1;
            d.k[(33, 33)] = t0;
            d.k[(36, 36)] = t1;
            d.ku[(21, 4)] = t0;
            d.ku[(25, 5)] = t0;
            d.ku[(29, 6)] = t0;
            d.ku[(33, 7)] = t0;
        }
        3 => {
            let t0 = p.conicity * p.g / p.a;
            let t1 = -(p.a * p.conicity * p.g);
            d.m[(21, 21)] = 1.0;
            d.m[(22, 22)] = 1.0;
            d.m[(25, 25)] = 1.0;
            d.m[(26, 26)] = 1.0;
            d.m[(29, 29)] = 1.0;
            d.m[(30, 30)] = 1.0;
            d.m[(33, 33)] = 1.0;
            d.m[(34, 34)] = 1.0;
            d.k[(21, 21)] = t0;
            d.k[(24, 24)] = t1;
            d.k[(25, 25)] = t0;
            d.k[(28, 28)] = t1;
            d.k[(29, 29)] = t0;
            d.k[(32, 32)] = t1;
            d.k[(33, 33)] = t0;
            d.k[(36, 36)] = t1;
            d.ku[(21, 4)] = t0;
            d.ku[(25, 5)] = t0;
            d.ku[(29, 6)] = t0;
            d.ku[(33, 7)] = t0;
        }
        4 => {
            d.m[(2, 2)] = 1.0;
        }
        5 => {
            d.m[(3, 3)] = 1.0;
        }
        6 => {
            d.m[(4, 4)] = 1.0;
        }
        7 => {
            d.m[(7, 7)] = 1.0;
            d.m[(10, 10)] = 1.0;
        }
        8 => {
            d.m[(13, 13)] = 1.0;
            d.m[(18, 18)] = 1.0;
        }
        9 => {
            d.m[(14, 14)] = 1.0;
            d.m[(19, 19)] = 1.0;
        }
        10 => {
            d.m[(15, 15)] = 1.0;
            d.m[(20, 20)] = 1.0;
        }
        11 => {
            d.m[(23, 23)] = 1.0;
            d.m[(27, 27)] = 1.0;
            d.m[(31, 31)] = 1.0;
            d.m[(35, 35)] = 1.0;
        }
        12 => {
            let t0 = p.speed / p.r0;
            let t1 = -t0;
            d.c[(23, 24)] = t1;
            d.c[(24, 23)] = t0;
            d.c[(27, 28)] = t1;
            d.c[(28, 27)] = t0;
            d.c[(31, 32)] = t1;
            d.c[(32, 31)] = t0;
            d.c[(35, 36)] = t1;
            d.c[(36, 35)] = t0;
        }
        13 => {
            d.m[(24, 24)] = 1.0;
            d.m[(28, 28)] = 1.0;
            d.m[(32, 32)] = 1.0;
            d.m[(36, 36)] = 1.0;
        }
        14 => {
            let t0 = f64::powi(p.t_c, 2);
            let t1 = 2.0 * t0;
            let t2 = -t1;
            let t3 = 2.0 * p.x12;
            let t4 = -t3;
            d.k[(1, 1)] = 4.0;
            d.k[(1, 6)] = -2.0;
            d.k[(1, 9)] = -2.0;
            d.k[(2, 2)] = 4.0 * t0;
            d.k[(2, 7)] = t2;
            d.k[(2, 10)] = t2;
            d.k[(3, 3)] = 4.0 * f64::powi(p.x12, 2);
            d.k[(3, 6)] = t3;
            d.k[(3, 9)] = t4;
            d.k[(6, 1)] = -2.0;
            d.k[(6, 3)] = t3;
            d.k[(6, 6)] = 2.0;
            d.k[(7, 2)] = t2;
            d.k[(7, 7)] = t1;
            d.k[(9, 1)] = -2.0;
            d.k[(9, 3)] = t4;
            d.k[(9, 9)] = 2.0;
            d.k[(10, 2)] = t2;
            d.k[(10, 10)] = t1;
        }
        15 => {
            let t0 = 4.0 * p.z12;
            let t1 = -(2.0 * p.z12);
            let t2 = 2.0 * p.x12;
            let t3 = -t2;
            d.k[(0, 0)] = 4.0;
            d.k[(0, 2)] = t0;
            d.k[(0, 5)] = -2.0;
            d.k[(0, 8)] = -2.0;
            d.k[(2, 0)] = t0;
            d.k[(2, 2)] = 4.0 * f64::powi(p.z12, 2);
            d.k[(2, 5)] = t1;
            d.k[(2, 8)] = t1;
            d.k[(4, 4)] = 4.0 * f64::powi(p.x12, 2);
            d.k[(4, 5)] = t3;
            d.k[(4, 8)] = t2;
            d.k[(5, 0)] = -2.0;
            d.k[(5, 2)] = t1;
            d.k[(5, 4)] = t3;
            d.k[(5, 5)] = 2.0;
            d.k[(8, 0)] = -2.0;
            d.k[(8, 2)] = t1;
            d.k[(8, 4)] = t2;
            d.k[(8, 8)] = 2.0;
        }
        16 => {
            let t0 = f64::powi(p.t_c, 2);
            let t1 = 2.0 * t0;
            let t2 = -t1;
            let t3 = 2.0 * p.x12;
            let t4 = -t3;
            d.c[(1, 1)] = 4.0;
            d.c[(1, 6)] = -2.0;
            d.c[(1, 9)] = -2.0;
            d.c[(2, 2)] = 4.0 * t0;
            d.c[(2, 7)] = t2;
            d.c[(2, 10)] = t2;
            d.c[(3, 3)] = 4.0 * f64::powi(p.x12, 2);
            d.c[(3, 6)] = t3;
            d.c[(3, 9)] = t4;
            d.c[(6, 1)] = -2.0;
            d.c[(6, 3)] = t3;
            d.c[(6, 6)] = 2.0;
            d.c[(7, 2)] = t2;
            d.c[(7, 7)] = t1;
            d.c[(9, 1)] = -2.0;
            d.c[(9, 3)] = t4;
            d.c[(9, 9)] = 2.0;
            d.c[(10, 2)] = t2;
            d.c[(10, 10)] = t1;
        }
        17 => {
            let t0 = 4.0 * p.z12;
            let t1 = -(2.0 * p.z12);
            let t2 = 2.0 * p.x12;
            let t3 = -t2;
            d.c[(0, 0)] = 4.0;
            d.c[(0, 2)] = t0;
            d.c[(0, 5)] = -2.0;
            d.c[(0, 8)] = -2.0;
            d.c[(2, 0)] = t0;
            d.c[(2, 2)] = 4.0 * f64::powi(p.z12, 2);
            d.c[(2, 5)] = t1;
            d.c[(2, 8)] = t1;
            d.c[(4, 4)] = 4.0 * f64::powi(p.x12, 2);
            d.c[(4, 5)] = t3;
            d.c[(4, 8)] = t2;
            d.c[(5, 0)] = -2.0;
            d.c[(5, 2)] = t1;
            d.c[(5, 4)] = t3;
            d.c[(5, 5)] = 2.0;
            d.c[(8, 0)] = -2.0;
            d.c[(8, 2)] = t1;
            d.c[(8, 4)] = t2;
            d.c[(8, 8)] = 2.0;
        }
        18 => {
            let t0 = f64::powi(p.t_b, 2);
            let t1 = 4.0 * t0;
            let t2 = -t1;
            d.k[(6, 6)] = 4.0;
            d.k[(6, 12)] = -4.0;
            d.k[(7, 7)] = t1;
            d.k[(7, 13)] = t2;
            d.k[(9, 9)] = 4.0;
            d.k[(9, 17)] = -4.0;
            d.k[(10, 10)] = t1;
            d.k[(10, 18)] = t2;
            d.k[(12, 6)] = -4.0;
            d.k[(12, 12)] = 4.0;
            d.k[(13, 7)] = t2;
            d.k[(13, 13)] = t1;
            d.k[(17, 9)] = -4.0;
            d.k[(17, 17)] = 4.0;
            d.k[(18, 10)] = t2;
            d.k[(18, 18)] = t1;
        }
        19 => {
            let t0 = f64::powi(p.t_b, 2);
            let t1 = 2.0 * t0;
            let t2 = -t1;
            let t3 = 2.0 * p.z24;
            let t4 = -t3;
            let t5 = f64::powi(p.z24, 2);
            let t6 = 2.0 * t5;
            d.k[(4, 4)] = 4.0 * t0;
            d.k[(4, 15)] = t2;
            d.k[(4, 20)] = t2;
            d.k[(5, 5)] = 2.0;
            d.k[(5, 11)] = -2.0;
            d.k[(5, 13)] = t3;
            d.k[(8, 8)] = 2.0;
            d.k[(8, 16)] = -2.0;
            d.k[(8, 18)] = t3;
            d.k[(11, 5)] = -2.0;
            d.k[(11, 11)] = 2.0;
            d.k[(11, 13)] = t4;
            d.k[(13, 5)] = t3;
            d.k[(13, 11)] = t4;
            d.k[(13, 13)] = t6;
            d.k[(15, 4)] = t2;
            d.k[(15, 15)] = t1;
            d.k[(16, 8)] = -2.0;
            d.k[(16, 16)] = 2.0;
            d.k[(16, 18)] = t4;
            d.k[(18, 8)] = t3;
            d.k[(18, 16)] = t4;
            d.k[(18, 18)] = t6;
            d.k[(20, 4)] = t2;
            d.k[(20, 20)] = t1;
        }
        20 => {
            let t0 = f64::powi(p.t_b, 2);
            let t1 = 2.0 * t0;
            let t2 = -t1;
            d.c[(6, 6)] = 2.0;
            d.c[(6, 12)] = -2.0;
            d.c[(7, 7)] = t1;
            d.c[(7, 13)] = t2;
            d.c[(9, 9)] = 2.0;
            d.c[(9, 17)] = -2.0;
            d.c[(10, 10)] = t1;
            d.c[(10, 18)] = t2;
            d.c[(12, 6)] = -2.0;
            d.c[(12, 12)] = 2.0;
            d.c[(13, 7)] = t2;
            d.c[(13, 13)] = t1;
            d.c[(17, 9)] = -2.0;
            d.c[(17, 17)] = 2.0;
            d.c[(18, 10)] = t2;
            d.c[(18, 18)] = t1;
        }
        21 => {
            let t0 = 2.0 * p.z24;
            let t1 = -t0;
            let t2 = f64::powi(p.z24, 2);
            let t3 = 2.0 * t2;
            d.c[(5, 5)] = 2.0;
            d.c[(5, 11)] = -2.0;
            d.c[(5, 13)] = t0;
            d.c[(8, 8)] = 2.0;
            d.c[(8, 16)] = -2.0;
            d.c[(8, 18)] = t0;
            d.c[(11, 5)] = -2.0;
            d.c[(11, 11)] = 2.0;
            d.c[(11, 13)] = t1;
            d.c[(13, 5)] = t0;
            d.c[(13, 11)] = t1;
            d.c[(13, 13)] = t3;
            d.c[(16, 8)] = -2.0;
            d.c[(16, 16)] = 2.0;
            d.c[(16, 18)] = t1;
            d.c[(18, 8)] = t0;
            d.c[(18, 16)] = t1;
            d.c[(18, 18)] = t3;
        }
        22 => {
            let t0 = f64::powi(p.t_w, 2);
            let t1 = 8.0 * t0;
            let t2 = 4.0 * t0;
            let t3 = -t2;
            let t4 = f64::powi(p.x46, 2);
            let t5 = 8.0 * t4;
            let t6 = f64::powi(p.l_a, 2);
            let t7 = 8.0 * t6;
            let t8 = t5 + t7;
            let t9 = 4.0 * p.x46;
            let t10 = -t9;
            d.k[(12, 12)] = 8.0;
            d.k[(12, 22)] = -4.0;
            d.k[(12, 26)] = -4.0;
            d.k[(13, 13)] = t1;
            d.k[(13, 23)] = t3;
            d.k[(13, 27)] = t3;
            d.k[(14, 14)] = t8;
            d.k[(14, 22)] = t9;
            d.k[(14, 26)] = t10;
            d.k[(17, 17)] = 8.0;
            d.k[(17, 30)] = -4.0;
            d.k[(17, 34)] = -4.0;
            d.k[(18, 18)] = t1;
            d.k[(18, 31)] = t3;
            d.k[(18, 35)] = t3;
            d.k[(19, 19)] = t8;
            d.k[(19, 30)] = t9;
            d.k[(19, 34)] = t10;
            d.k[(22, 12)] = -4.0;
            d.k[(22, 14)] = t9;
            d.k[(22, 22)] = 4.0;
            d.k[(23, 13)] = t3;
            d.k[(23, 23)] = t2;
            d.k[(26, 12)] = -4.0;
            d.k[(26, 14)] = t10;
            d.k[(26, 26)] = 4.0;
            d.k[(27, 13)] = t3;
            d.k[(27, 27)] = t2;
            d.k[(30, 17)] = -4.0;
            d.k[(30, 19)] = t9;
            d.k[(30, 30)] = 4.0;
            d.k[(31, 18)] = t3;
            d.k[(31, 31)] = t2;
            d.k[(34, 17)] = -4.0;
            d.k[(34, 19)] = t10;
            d.k[(34, 34)] = 4.0;
            d.k[(35, 18)] = t3;
            d.k[(35, 35)] = t2;
        }
        23 => {
            let t0 = 4.0 * p.z46;
            let t1 = f64::powi(p.z46, 2);
            let t2 = 4.0 * t1;
            let t3 = -(2.0 * p.z46);
            let t4 = f64::powi(p.t_w, 2);
            let t5 = 4.0 * t4;
            let t6 = f64::powi(p.x46, 2);
            let t7 = 4.0 * t6;
            let t8 = t5 + t7;
            let t9 = 2.0 * p.x46;
            let t10 = -t9;
            let t11 = 2.0 * t4;
            let t12 = -t11;
            d.k[(11, 11)] = 4.0;
            d.k[(11, 13)] = t0;
            d.k[(11, 21)] = -2.0;
            d.k[(11, 25)] = -2.0;
            d.k[(13, 11)] = t0;
            d.k[(13, 13)] = t2;
            d.k[(13, 21)] = t3;
            d.k[(13, 25)] = t3;
            d.k[(15, 15)] = t8;
            d.k[(15, 21)] = t10;
            d.k[(15, 24)] = t12;
            d.k[(15, 25)] = t9;
            d.k[(15, 28)] = t12;
            d.k[(16, 16)] = 4.0;
            d.k[(16, 18)] = t0;
            d.k[(16, 29)] = -2.0;
            d.k[(16, 33)] = -2.0;
            d.k[(18, 16)] = t0;
            d.k[(18, 18)] = t2;
            d.k[(18, 29)] = t3;
            d.k[(18, 33)] = t3;
            d.k[(20, 20)] = t8;
            d.k[(20, 29)] = t10;
            d.k[(20, 32)] = t12;
            d.k[(20, 33)] = t9;
            d.k[(20, 36)] = t12;
            d.k[(21, 11)] = -2.0;
            d.k[(21, 13)] = t3;
            d.k[(21, 15)] = t10;
            d.k[(21, 21)] = 2.0;
            d.k[(24, 15)] = t12;
            d.k[(24, 24)] = t11;
            d.k[(25, 11)] = -2.0;
            d.k[(25, 13)] = t3;
            d.k[(25, 15)] = t9;
            d.k[(25, 25)] = 2.0;
            d.k[(28, 15)] = t12;
            d.k[(28, 28)] = t11;
            d.k[(29, 16)] = -2.0;
            d.k[(29, 18)] = t3;
            d.k[(29, 20)] = t10;
            d.k[(29, 29)] = 2.0;
            d.k[(32, 20)] = t12;
            d.k[(32, 32)] = t11;
            d.k[(33, 16)] = -2.0;
            d.k[(33, 18)] = t3;
            d.k[(33, 20)] = t9;
            d.k[(33, 33)] = 2.0;
            d.k[(36, 20)] = t12;
            d.k[(36, 36)] = t11;
        }
        24 => {
            let t0 = f64::powi(p.t_w, 2);
            let t1 = 8.0 * t0;
            let t2 = 4.0 * t0;
            let t3 = -t2;
            let t4 = f64::powi(p.x46, 2);
            let t5 = 8.0 * t4;
            let t6 = f64::powi(p.l_a, 2);
            let t7 = 8.0 * t6;
            let t8 = t5 + t7;
            let t9 = 4.0 * p.x46;
            let t10 = -t9;
            d.c[(12, 12)] = 8.0;
            d.c[(12, 22)] = -4.0;
            d.c[(12, 26)] = -4.0;
            d.c[(13, 13)] = t1;
            d.c[(13, 23)] = t3;
            d.c[(13, 27)] = t3;
            d.c[(14, 14)] = t8;
            d.c[(14, 22)] = t9;
            d.c[(14, 26)] = t10;
            d.c[(17, 17)] = 8.0;
            d.c[(17, 30)] = -4.0;
            d.c[(17, 34)] = -4.0;
            d.c[(18, 18)] = t1;
            d.c[(18, 31)] = t3;
            d.c[(18, 35)] = t3;
            d.c[(19, 19)] = t8;
            d.c[(19, 30)] = t9;
            d.c[(19, 34)] = t10;
            d.c[(22, 12)] = -4.0;
            d.c[(22, 14)] = t9;
            d.c[(22, 22)] = 4.0;
            d.c[(23, 13)] = t3;
            d.c[(23, 23)] = t2;
            d.c[(26, 12)] = -4.0;
            d.c[(26, 14)] = t10;
            d.c[(26, 26)] = 4.0;
            d.c[(27, 13)] = t3;
            d.c[(27, 27)] = t2;
            d.c[(30, 17)] = -4.0;
            d.c[(30, 19)] = t9;
            d.c[(30, 30)] = 4.0;
            d.c[(31, 18)] = t3;
            d.c[(31, 31)] = t2;
            d.c[(34, 17)] = -4.0;
            d.c[(34, 19)] = t10;
            d.c[(34, 34)] = 4.0;
            d.c[(35, 18)] = t3;
            d.c[(35, 35)] = t2;
        }
        25 => {
            let t0 = 4.0 * p.z46;
            let t1 = f64::powi(p.z46, 2);
            let t2 = 4.0 * t1;
            let t3 = -(2.0 * p.z46);
            let t4 = f64::powi(p.x46, 2);
            let t5 = 4.0 * t4;
            let t6 = 2.0 * p.x46;
            let t7 = -t6;
            d.c[(11, 11)] = 4.0;
            d.c[(11, 13)] = t0;
            d.c[(11, 21)] = -2.0;
            d.c[(11, 25)] = -2.0;
            d.c[(13, 11)] = t0;
            d.c[(13, 13)] = t2;
            d.c[(13, 21)] = t3;
            d.c[(13, 25)] = t3;
            d.c[(15, 15)] = t5;
            d.c[(15, 21)] = t7;
            d.c[(15, 25)] = t6;
            d.c[(16, 16)] = 4.0;
            d.c[(16, 18)] = t0;
            d.c[(16, 29)] = -2.0;
            d.c[(16, 33)] = -2.0;
            d.c[(18, 16)] = t0;
            d.c[(18, 18)] = t2;
            d.c[(18, 29)] = t3;
            d.c[(18, 33)] = t3;
            d.c[(20, 20)] = t5;
            d.c[(20, 29)] = t7;
            d.c[(20, 33)] = t6;
            d.c[(21, 11)] = -2.0;
            d.c[(21, 13)] = t3;
            d.c[(21, 15)] = t7;
            d.c[(21, 21)] = 2.0;
            d.c[(25, 11)] = -2.0;
            d.c[(25, 13)] = t3;
            d.c[(25, 15)] = t6;
            d.c[(25, 25)] = 2.0;
            d.c[(29, 16)] = -2.0;
            d.c[(29, 18)] = t3;
            d.c[(29, 20)] = t7;
            d.c[(29, 29)] = 2.0;
            d.c[(33, 16)] = -2.0;
            d.c[(33, 18)] = t3;
            d.c[(33, 20)] = t6;
            d.c[(33, 33)] = 2.0;
        }
        26 => {
            let t0 = 4.0 * p.c_cb_z * p.t_c;
            let t1 = -t0;
            let t2 = 4.0 * p.k_cb_z * p.t_c;
            let t3 = -t2;
            d.c[(2, 2)] = 8.0 * p.c_cb_z * p.t_c;
            d.c[(2, 7)] = t1;
            d.c[(2, 10)] = t1;
            d.c[(7, 2)] = t1;
            d.c[(7, 7)] = t0;
            d.c[(10, 2)] = t1;
            d.c[(10, 10)] = t0;
            d.k[(2, 2)] = 8.0 * p.k_cb_z * p.t_c;
            d.k[(2, 7)] = t3;
            d.k[(2, 10)] = t3;
            d.k[(7, 2)] = t3;
            d.k[(7, 7)] = t2;
            d.k[(10, 2)] = t3;
            d.k[(10, 10)] = t2;
        }
        27 => {
            let t0 = 4.0 * p.c_bbf_z * p.t_b;
            let t1 = -t0;
            let t2 = 4.0 * p.k_bbf_y * p.t_b;
            let t3 = -t2;
            let t4 = 8.0 * p.k_bbf_z * p.t_b;
            let t5 = -t4;
            d.c[(7, 7)] = t0;
            d.c[(7, 13)] = t1;
            d.c[(10, 10)] = t0;
            d.c[(10, 18)] = t1;
            d.c[(13, 7)] = t1;
            d.c[(13, 13)] = t0;
            d.c[(18, 10)] = t1;
            d.c[(18, 18)] = t0;
            d.k[(4, 4)] = 8.0 * p.k_bbf_y * p.t_b;
            d.k[(4, 15)] = t3;
            d.k[(4, 20)] = t3;
            d.k[(7, 7)] = t4;
            d.k[(7, 13)] = t5;
            d.k[(10, 10)] = t4;
            d.k[(10, 18)] = t5;
            d.k[(13, 7)] = t5;
            d.k[(13, 13)] = t4;
            d.k[(15, 4)] = t3;
            d.k[(15, 15)] = t2;
            d.k[(18, 10)] = t5;
            d.k[(18, 18)] = t4;
            d.k[(20, 4)] = t3;
            d.k[(20, 20)] = t2;
        }
        28 => {
            let t0 = 16.0 * p.c_bfwa_z * p.t_w;
            let t1 = 8.0 * p.c_bfwa_z * p.t_w;
            let t2 = -t1;
            let t3 = 16.0 * p.k_bfwa_z * p.t_w;
            let t4 = 8.0 * p.k_bfwa_z * p.t_w;
            let t5 = -t4;
            let t6 = 8.0 * p.k_bfwa_y * p.t_w;
            let t7 = 4.0 * p.k_bfwa_y * p.t_w;
            let t8 = -t7;
            d.c[(13, 13)] = t0;
            d.c[(13, 23)] = t2;
            d.c[(13, 27)] = t2;
            d.c[(18, 18)] = t0;
            d.c[(18, 31)] = t2;
            d.c[(18, 35)] = t2;
            d.c[(23, 13)] = t2;
            d.c[(23, 23)] = t1;
            d.c[(27, 13)] = t2;
            d.c[(27, 27)] = t1;
            d.c[(31, 18)] = t2;
            d.c[(31, 31)] = t1;
            d.c[(35, 18)] = t2;
            d.c[(35, 35)] = t1;
            d.k[(13, 13)] = t3;
            d.k[(13, 23)] = t5;
            d.k[(13, 27)] = t5;
            d.k[(15, 15)] = t6;
            d.k[(15, 24)] = t8;
            d.k[(15, 28)] = t8;
            d.k[(18, 18)] = t3;
            d.k[(18, 31)] = t5;
            d.k[(18, 35)] = t5;
            d.k[(20, 20)] = t6;
            d.k[(20, 32)] = t8;
            d.k[(20, 36)] = t8;
            d.k[(23, 13)] = t5;
            d.k[(23, 23)] = t4;
            d.k[(24, 15)] = t8;
            d.k[(24, 24)] = t7;
            d.k[(27, 13)] = t5;
            d.k[(27, 27)] = t4;
            d.k[(28, 15)] = t8;
            d.k[(28, 28)] = t7;
            d.k[(31, 18)] = t5;
            d.k[(31, 31)] = t4;
            d.k[(32, 20)] = t8;
            d.k[(32, 32)] = t7;
            d.k[(35, 18)] = t5;
            d.k[(35, 35)] = t4;
            d.k[(36, 20)] = t8;
            d.k[(36, 36)] = t7;
        }
        29 => {
            let t0 = 4.0 * p.c_cb_y;
            let t1 = -(2.0 * p.c_cb_y);
            let t2 = 4.0 * p.k_cb_y;
            let t3 = -(2.0 * p.k_cb_y);
            d.c[(0, 2)] = t0;
            d.c[(2, 0)] = t0;
            d.c[(2, 2)] = 8.0 * p.c_cb_y * p.z12;
            d.c[(2, 5)] = t1;
            d.c[(2, 8)] = t1;
            d.c[(5, 2)] = t1;
            d.c[(8, 2)] = t1;
            d.k[(0, 2)] = t2;
            d.k[(2, 0)] = t2;
            d.k[(2, 2)] = 8.0 * p.k_cb_y * p.z12;
            d.k[(2, 5)] = t3;
            d.k[(2, 8)] = t3;
            d.k[(5, 2)] = t3;
            d.k[(8, 2)] = t3;
        }
        30 => {
            let t0 = 2.0 * p.c_bbf_y;
            let t1 = -t0;
            let t2 = 4.0 * p.c_bbf_y * p.z24;
            let t3 = 2.0 * p.k_bbf_y;
            let t4 = -t3;
            let t5 = 4.0 * p.k_bbf_y * p.z24;
            d.c[(5, 13)] = t0;
            d.c[(8, 18)] = t0;
            d.c[(11, 13)] = t1;
            d.c[(13, 5)] = t0;
            d.c[(13, 11)] = t1;
            d.c[(13, 13)] = t2;
            d.c[(16, 18)] = t1;
            d.c[(18, 8)] = t0;
            d.c[(18, 16)] = t1;
            d.c[(18, 18)] = t2;
            d.k[(5, 13)] = t3;
            d.k[(8, 18)] = t3;
            d.k[(11, 13)] = t4;
            d.k[(13, 5)] = t3;
            d.k[(13, 11)] = t4;
            d.k[(13, 13)] = t5;
            d.k[(16, 18)] = t4;
            d.k[(18, 8)] = t3;
            d.k[(18, 16)] = t4;
            d.k[(18, 18)] = t5;
        }
        31 => {
            let t0 = 4.0 * p.c_bfwa_y;
            let t1 = 8.0 * p.c_bfwa_y * p.z46;
            let t2 = -(2.0 * p.c_bfwa_y);
            let t3 = 4.0 * p.k_bfwa_y;
            let t4 = 8.0 * p.k_bfwa_y * p.z46;
            let t5 = -(2.0 * p.k_bfwa_y);
            d.c[(11, 13)] = t0;
            d.c[(13, 11)] = t0;
            d.c[(13, 13)] = t1;
            d.c[(13, 21)] = t2;
            d.c[(13, 25)] = t2;
            d.c[(16, 18)] = t0;
            d.c[(18, 16)] = t0;
            d.c[(18, 18)] = t1;
            d.c[(18, 29)] = t2;
            d.c[(18, 33)] = t2;
            d.c[(21, 13)] = t2;
            d.c[(25, 13)] = t2;
            d.c[(29, 18)] = t2;
            d.c[(33, 18)] = t2;
            d.k[(11, 13)] = t3;
            d.k[(13, 11)] = t3;
            d.k[(13, 13)] = t4;
            d.k[(13, 21)] = t5;
            d.k[(13, 25)] = t5;
            d.k[(16, 18)] = t3;
            d.k[(18, 16)] = t3;
            d.k[(18, 18)] = t4;
            d.k[(18, 29)] = t5;
            d.k[(18, 33)] = t5;
            d.k[(21, 13)] = t5;
            d.k[(25, 13)] = t5;
            d.k[(29, 18)] = t5;
            d.k[(33, 18)] = t5;
        }
        32 => {
            let t0 = 2.0 * p.c_cb_z;
            let t1 = -t0;
            let t2 = 2.0 * p.c_cb_y;
            let t3 = -t2;
            let t4 = 2.0 * p.k_cb_z;
            let t5 = -t4;
            let t6 = 2.0 * p.k_cb_y;
            let t7 = -t6;
            d.c[(3, 3)] = 8.0 * p.c_cb_z * p.x12;
            d.c[(3, 6)] = t0;
            d.c[(3, 9)] = t1;
            d.c[(4, 4)] = 8.0 * p.c_cb_y * p.x12;
            d.c[(4, 5)] = t3;
            d.c[(4, 8)] = t2;
            d.c[(5, 4)] = t3;
            d.c[(6, 3)] = t0;
            d.c[(8, 4)] = t2;
            d.c[(9, 3)] = t1;
            d.k[(3, 3)] = 8.0 * p.k_cb_z * p.x12;
            d.k[(3, 6)] = t4;
            d.k[(3, 9)] = t5;
            d.k[(4, 4)] = 8.0 * p.k_cb_y * p.x12;
            d.k[(4, 5)] = t7;
            d.k[(4, 8)] = t6;
            d.k[(5, 4)] = t7;
            d.k[(6, 3)] = t4;
            d.k[(8, 4)] = t6;
            d.k[(9, 3)] = t5;
            d.co[(2, 3)] = -1.0;
            d.co[(3, 4)] = 1.0;
            d.co[(4, 3)] = 1.0;
            d.co[(5, 4)] = -1.0;
            d.input_positions[0] = 1.0;
            d.input_positions[1] = 1.0;
            d.input_positions[2] = -1.0;
            d.input_positions[3] = -1.0;
            d.input_positions[4] = 1.0;
            d.input_positions[5] = 1.0;
            d.input_positions[6] = -1.0;
            d.input_positions[7] = -1.0;
        }
        33 => {
            let t0 = 16.0 * p.c_bfwa_z * p.x46;
            let t1 = 4.0 * p.c_bfwa_z;
            let t2 = -t1;
            let t3 = 8.0 * p.c_bfwa_y * p.x46;
            let t4 = 2.0 * p.c_bfwa_y;
            let t5 = -t4;
            let t6 = 16.0 * p.k_bfwa_z * p.x46;
            let t7 = 4.0 * p.k_bfwa_z;
            let t8 = -t7;
            let t9 = 8.0 * p.k_bfwa_y * p.x46;
            let t10 = 2.0 * p.k_bfwa_y;
            let t11 = -t10;
            d.c[(14, 14)] = t0;
            d.c[(14, 22)] = t1;
            d.c[(14, 26)] = t2;
            d.c[(15, 15)] = t3;
            d.c[(15, 21)] = t5;
            d.c[(15, 25)] = t4;
            d.c[(19, 19)] = t0;
            d.c[(19, 30)] = t1;
            d.c[(19, 34)] = t2;
            d.c[(20, 20)] = t3;
            d.c[(20, 29)] = t5;
            d.c[(20, 33)] = t4;
            d.c[(21, 15)] = t5;
            d.c[(22, 14)] = t1;
            d.c[(25, 15)] = t4;
            d.c[(26, 14)] = t2;
            d.c[(29, 20)] = t5;
            d.c[(30, 19)] = t1;
            d.c[(33, 20)] = t4;
            d.c[(34, 19)] = t2;
            d.k[(14, 14)] = t6;
            d.k[(14, 22)] = t7;
            d.k[(14, 26)] = t8;
            d.k[(15, 15)] = t9;
            d.k[(15, 21)] = t11;
            d.k[(15, 25)] = t10;
            d.k[(19, 19)] = t6;
            d.k[(19, 30)] = t7;
            d.k[(19, 34)] = t8;
            d.k[(20, 20)] = t9;
            d.k[(20, 29)] = t11;
            d.k[(20, 33)] = t10;
            d.k[(21, 15)] = t11;
            d.k[(22, 14)] = t7;
            d.k[(25, 15)] = t10;
            d.k[(26, 14)] = t8;
            d.k[(29, 20)] = t11;
            d.k[(30, 19)] = t7;
            d.k[(33, 20)] = t10;
            d.k[(34, 19)] = t8;
            d.input_positions[0] = 1.0;
            d.input_positions[1] = -1.0;
            d.input_positions[2] = 1.0;
            d.input_positions[3] = -1.0;
            d.input_positions[4] = 1.0;
            d.input_positions[5] = -1.0;
            d.input_positions[6] = 1.0;
            d.input_positions[7] = -1.0;
        }
        34 => {
            let t0 = 16.0 * p.c_bfwa_z * p.l_a;
            let t1 = 16.0 * p.k_bfwa_z * p.l_a;
            d.c[(14, 14)] = t0;
            d.c[(19, 19)] = t0;
            d.k[(14, 14)] = t1;
            d.k[(19, 19)] = t1;
        }
        35 => {
            let t0 = 1.0 / f64::powi(p.c_pad, 1);
            let t1 = 1.0 / f64::powi(p.c_ballast, 1);
            let t2 = 1.0 / f64::powi(p.c_subgrade, 1);
            let t3 = t0 + t1 + t2;
            let t4 = 4.0 * p.a / t3;
            let t5 = 4.0 * p.a * p.f33 / p.speed;
            let t6 = -p.m_w * p.conicity * p.g / f64::powi(p.a, 2)
                - p.m_b * p.conicity * p.g / 2.0 / f64::powi(p.a, 2)
                - p.m_bf * p.conicity * p.g / 2.0 / f64::powi(p.a, 2)
                - p.m_c * p.conicity * p.g / 4.0 / f64::powi(p.a, 2);
            let t7 = 1.0 / f64::powi(p.k_pad, 1);
            let t8 = 1.0 / f64::powi(p.k_ballast, 1);
            let t9 = 1.0 / f64::powi(p.k_subgrade, 1);
            let t10 = t7 + t8 + t9;
            let t11 = 4.0 * p.a / t10;
            let t12 = 2.0 * p.conicity * p.f33 / p.r0;
            let t13 = -p.m_w * p.conicity * p.g - p.m_b * p.conicity * p.g / 2.0
                - p.m_bf * p.conicity * p.g / 2.0 - p.m_c * p.conicity * p.g / 4.0;
            d.c[(23, 23)] = t4;
            d.c[(24, 24)] = t5;
            d.c[(27, 27)] = t4;
            d.c[(28, 28)] = t5;
            d.c[(31, 31)] = t4;
            d.c[(32, 32)] = t5;
            d.c[(35, 35)] = t4;
            d.c[(36, 36)] = t5;
            d.k[(21, 21)] = t6;
            d.k[(23, 23)] = t11;
            d.k[(24, 21)] = t12;
            d.k[(24, 24)] = t13;
            d.k[(25, 25)] = t6;
            d.k[(27, 27)] = t11;
            d.k[(28, 25)] = t12;
            d.k[(28, 28)] = t13;
            d.k[(29, 29)] = t6;
            d.k[(31, 31)] = t11;
            d.k[(32, 29)] = t12;
            d.k[(32, 32)] = t13;
            d.k[(33, 33)] = t6;
            d.k[(35, 35)] = t11;
            d.k[(36, 33)] = t12;
            d.k[(36, 36)] = t13;
            d.ku[(21, 4)] = t6;
            d.ku[(24, 4)] = t12;
            d.ku[(25, 5)] = t6;
            d.ku[(28, 5)] = t12;
            d.ku[(29, 6)] = t6;
            d.ku[(32, 6)] = t12;
            d.ku[(33, 7)] = t6;
            d.ku[(36, 7)] = t12;
        }
        36 => {
            let t0 = p.m_b * p.g / 2.0 / p.a;
            let t1 = p.m_bf * p.g / 2.0 / p.a;
            let t2 = p.m_c * p.g / 4.0 / p.a;
            let t3 = p.m_w * p.g / p.a;
            let t4 = t0 + t1 + t2 + t3;
            let t5 = 2.0 * p.a * p.f33 / p.r0;
            let t6 = -p.m_w * p.a * p.g - p.m_b * p.a * p.g / 2.0
                - p.m_bf * p.a * p.g / 2.0 - p.m_c * p.a * p.g / 4.0;
            d.k[(21, 21)] = t4;
            d.k[(24, 21)] = t5;
            d.k[(24, 24)] = t6;
            d.k[(25, 25)] = t4;
            d.k[(28, 25)] = t5;
            d.k[(28, 28)] = t6;
            d.k[(29, 29)] = t4;
            d.k[(32, 29)] = t5;
            d.k[(32, 32)] = t6;
            d.k[(33, 33)] = t4;
            d.k[(36, 33)] = t5;
            d.k[(36, 36)] = t6;
            d.ku[(21, 4)] = t4;
            d.ku[(24, 4)] = t5;
            d.ku[(25, 5)] = t4;
            d.ku[(28, 5)] = t5;
            d.ku[(29, 6)] = t4;
            d.ku[(32, 6)] = t5;
            d.ku[(33, 7)] = t4;
            d.ku[(36, 7)] = t5;
        }
        37 => {
            let t0 = 2.0 / p.speed;
            d.c[(21, 21)] = t0;
            d.c[(25, 25)] = t0;
            d.c[(29, 29)] = t0;
            d.c[(33, 33)] = t0;
            d.k[(21, 24)] = -2.0;
            d.k[(25, 28)] = -2.0;
            d.k[(29, 32)] = -2.0;
            d.k[(33, 36)] = -2.0;
            d.cu[(21, 4)] = t0;
            d.cu[(25, 5)] = t0;
            d.cu[(29, 6)] = t0;
            d.cu[(33, 7)] = t0;
        }
        38 => {
            let t0 = 2.0 / p.speed;
            let t1 = -t0;
            d.c[(21, 24)] = t0;
            d.c[(24, 21)] = t1;
            d.c[(25, 28)] = t0;
            d.c[(28, 25)] = t1;
            d.c[(29, 32)] = t0;
            d.c[(32, 29)] = t1;
            d.c[(33, 36)] = t0;
            d.c[(36, 33)] = t1;
            d.k[(24, 24)] = 2.0;
            d.k[(28, 28)] = 2.0;
            d.k[(32, 32)] = 2.0;
            d.k[(36, 36)] = 2.0;
            d.cu[(24, 4)] = t1;
            d.cu[(28, 5)] = t1;
            d.cu[(32, 6)] = t1;
            d.cu[(36, 7)] = t1;
        }
        39 => {
            let t0 = 2.0 / p.speed;
            d.c[(24, 24)] = t0;
            d.c[(28, 28)] = t0;
            d.c[(32, 32)] = t0;
            d.c[(36, 36)] = t0;
        }
        40 => {
            let t0 = f64::powi(p.a, 2);
            let t1 = 2.0 * t0 / p.speed;
            let t2 = 2.0 * p.a * p.conicity / p.r0;
            d.c[(24, 24)] = t1;
            d.c[(28, 28)] = t1;
            d.c[(32, 32)] = t1;
            d.c[(36, 36)] = t1;
            d.k[(24, 21)] = t2;
            d.k[(28, 25)] = t2;
            d.k[(32, 29)] = t2;
            d.k[(36, 33)] = t2;
            d.ku[(24, 4)] = t2;
            d.ku[(28, 5)] = t2;
            d.ku[(32, 6)] = t2;
            d.ku[(36, 7)] = t2;
        }
        41 => {
            let t0 = -(2.0 * p.f11 / f64::powi(p.speed, 2));
            let t1 = 2.0 * p.f12 / f64::powi(p.speed, 2);
            let t2 = -t1;
            let t3 = p.i_wy / p.r0;
            let t4 = -t3;
            let t5 = f64::powi(p.a, 2);
            let t6 = -2.0 * p.f22 / f64::powi(p.speed, 2)
                - 2.0 * p.f33 * t5 / f64::powi(p.speed, 2);
            d.c[(21, 21)] = t0;
            d.c[(21, 24)] = t2;
            d.c[(23, 24)] = t4;
            d.c[(24, 21)] = t1;
            d.c[(24, 23)] = t3;
            d.c[(24, 24)] = t6;
            d.c[(25, 25)] = t0;
            d.c[(25, 28)] = t2;
            d.c[(27, 28)] = t4;
            d.c[(28, 25)] = t1;
            d.c[(28, 27)] = t3;
            d.c[(28, 28)] = t6;
            d.c[(29, 29)] = t0;
            d.c[(29, 32)] = t2;
            d.c[(31, 32)] = t4;
            d.c[(32, 29)] = t1;
            d.c[(32, 31)] = t3;
            d.c[(32, 32)] = t6;
            d.c[(33, 33)] = t0;
            d.c[(33, 36)] = t2;
            d.c[(35, 36)] = t4;
            d.c[(36, 33)] = t1;
            d.c[(36, 35)] = t3;
            d.c[(36, 36)] = t6;
            d.cu[(21, 4)] = t0;
            d.cu[(24, 4)] = t1;
            d.cu[(25, 5)] = t0;
            d.cu[(28, 5)] = t1;
            d.cu[(29, 6)] = t0;
            d.cu[(32, 6)] = t1;
            d.cu[(33, 7)] = t0;
            d.cu[(36, 7)] = t1;
        }
        42 => {
            let t0 = p.i_wy * p.speed / f64::powi(p.r0, 2);
            let t1 = -t0;
            let t2 = -(2.0 * p.a * p.conicity * p.f33 / f64::powi(p.r0, 2));
            d.c[(23, 24)] = t0;
            d.c[(24, 23)] = t1;
            d.c[(27, 28)] = t0;
            d.c[(28, 27)] = t1;
            d.c[(31, 32)] = t0;
            d.c[(32, 31)] = t1;
            d.c[(35, 36)] = t0;
            d.c[(36, 35)] = t1;
            d.k[(24, 21)] = t2;
            d.k[(28, 25)] = t2;
            d.k[(32, 29)] = t2;
            d.k[(36, 33)] = t2;
            d.ku[(24, 4)] = t2;
            d.ku[(28, 5)] = t2;
            d.ku[(32, 6)] = t2;
            d.ku[(36, 7)] = t2;
        }
        43 => {
            let t0 = p.m_b * p.conicity / 2.0 / p.a;
            let t1 = p.m_bf * p.conicity / 2.0 / p.a;
            let t2 = p.m_c * p.conicity / 4.0 / p.a;
            let t3 = p.m_w * p.conicity / p.a;
            let t4 = t0 + t1 + t2 + t3;
            let t5 = -p.m_w * p.a * p.conicity - p.m_b * p.a * p.conicity / 2.0
                - p.m_bf * p.a * p.conicity / 2.0 - p.m_c * p.a * p.conicity / 4.0;
            d.k[(21, 21)] = t4;
            d.k[(24, 24)] = t5;
            d.k[(25, 25)] = t4;
            d.k[(28, 28)] = t5;
            d.k[(29, 29)] = t4;
            d.k[(32, 32)] = t5;
            d.k[(33, 33)] = t4;
            d.k[(36, 36)] = t5;
            d.ku[(21, 4)] = t4;
            d.ku[(25, 5)] = t4;
            d.ku[(29, 6)] = t4;
            d.ku[(33, 7)] = t4;
        }
        44 => {
            let t0 = 2.0 / p.k_pad / p.k_ballast;
            let t1 = 2.0 / p.k_pad / p.k_subgrade;
            let t2 = 2.0 / p.k_ballast / p.k_subgrade;
            let t3 = 1.0 / f64::powi(p.k_pad, 2);
            let t4 = 1.0 / f64::powi(p.k_ballast, 2);
            let t5 = 1.0 / f64::powi(p.k_subgrade, 2);
            let t6 = t0 + t1 + t2 + t3 + t4 + t5;
            let t7 = 2.0 / f64::powi(p.k_pad, 2) / t6;
            let t8 = f64::powi(p.a, 2);
            let t9 = 2.0 * t8 / f64::powi(p.k_pad, 2) / t6;
            d.k[(22, 22)] = t7;
            d.k[(23, 23)] = t9;
            d.k[(26, 26)] = t7;
            d.k[(27, 27)] = t9;
            d.k[(30, 30)] = t7;
            d.k[(31, 31)] = t9;
            d.k[(34, 34)] = t7;
            d.k[(35, 35)] = t9;
            d.ku[(22, 0)] = t7;
            d.ku[(26, 1)] = t7;
            d.ku[(30, 2)] = t7;
            d.ku[(34, 3)] = t7;
        }
        45 => {
            let t0 = 2.0 / p.k_pad / p.k_ballast;
            let t1 = 2.0 / p.k_pad / p.k_subgrade;
            let t2 = 2.0 / p.k_ballast / p.k_subgrade;
            let t3 = 1.0 / f64::powi(p.k_pad, 2);
            let t4 = 1.0 / f64::powi(p.k_ballast, 2);
            let t5 = 1.0 / f64::powi(p.k_subgrade, 2);
            let t6 = t0 + t1 + t2 + t3 + t4 + t5;
            let t7 = 2.0 / f64::powi(p.k_ballast, 2) / t6;
            let t8 = f64::powi(p.a, 2);
            let t9 = 2.0 * t8 / f64::powi(p.k_ballast, 2) / t6;
            d.k[(22, 22)] = t7;
            d.k[(23, 23)] = t9;
            d.k[(26, 26)] = t7;
            d.k[(27, 27)] = t9;
            d.k[(30, 30)] = t7;
            d.k[(31, 31)] = t9;
            d.k[(34, 34)] = t7;
            d.k[(35, 35)] = t9;
            d.ku[(22, 0)] = t7;
            d.ku[(26, 1)] = t7;
            d.ku[(30, 2)] = t7;
            d.ku[(34, 3)] = t7;
        }
        46 => {
            let t0 = 2.0 / p.k_pad / p.k_ballast;
            let t1 = 2.0 / p.k_pad / p.k_subgrade;
            let t2 = 2.0 / p.k_ballast / p.k_subgrade;
            let t3 = 1.0 / f64::powi(p.k_pad, 2);
            let t4 = 1.0 / f64::powi(p.k_ballast, 2);
            let t5 = 1.0 / f64::powi(p.k_subgrade, 2);
            let t6 = t0 + t1 + t2 + t3 + t4 + t5;
            let t7 = 2.0 / f64::powi(p.k_subgrade, 2) / t6;
            let t8 = f64::powi(p.a, 2);
            let t9 = 2.0 * t8 / f64::powi(p.k_subgrade, 2) / t6;
            d.k[(22, 22)] = t7;
            d.k[(23, 23)] = t9;
            d.k[(26, 26)] = t7;
            d.k[(27, 27)] = t9;
            d.k[(30, 30)] = t7;
            d.k[(31, 31)] = t9;
            d.k[(34, 34)] = t7;
            d.k[(35, 35)] = t9;
            d.ku[(22, 0)] = t7;
            d.ku[(26, 1)] = t7;
            d.ku[(30, 2)] = t7;
            d.ku[(34, 3)] = t7;
        }
        47 => {
            let t0 = 2.0 / p.c_pad / p.c_ballast;
            let t1 = 2.0 / p.c_pad / p.c_subgrade;
            let t2 = 2.0 / p.c_ballast / p.c_subgrade;
            let t3 = 1.0 / f64::powi(p.c_pad, 2);
            let t4 = 1.0 / f64::powi(p.c_ballast, 2);
            let t5 = 1.0 / f64::powi(p.c_subgrade, 2);
            let t6 = t0 + t1 + t2 + t3 + t4 + t5;
            let t7 = 2.0 / f64::powi(p.c_pad, 2) / t6;
            let t8 = f64::powi(p.a, 2);
            let t9 = 2.0 * t8 / f64::powi(p.c_pad, 2) / t6;
            d.c[(22, 22)] = t7;
            d.c[(23, 23)] = t9;
            d.c[(26, 26)] = t7;
            d.c[(27, 27)] = t9;
            d.c[(30, 30)] = t7;
            d.c[(31, 31)] = t9;
            d.c[(34, 34)] = t7;
            d.c[(35, 35)] = t9;
            d.cu[(22, 0)] = t7;
            d.cu[(26, 1)] = t7;
            d.cu[(30, 2)] = t7;
            d.cu[(34, 3)] = t7;
        }
        48 => {
            let t0 = 2.0 / p.c_pad / p.c_ballast;
            let t1 = 2.0 / p.c_pad / p.c_subgrade;
            let t2 = 2.0 / p.c_ballast / p.c_subgrade;
            let t3 = 1.0 / f64::powi(p.c_pad, 2);
            let t4 = 1.0 / f64::powi(p.c_ballast, 2);
            let t5 = 1.0 / f64::powi(p.c_subgrade, 2);
            let t6 = t0 + t1 + t2 + t3 + t4 + t5;
            let t7 = 2.0 / f64::powi(p.c_ballast, 2) / t6;
            let t8 = f64::powi(p.a, 2);
            let t9 = 2.0 * t8 / f64::powi(p.c_ballast, 2) / t6;
            d.c[(22, 22)] = t7;
            d.c[(23, 23)] = t9;
            d.c[(26, 26)] = t7;
            d.c[(27, 27)] = t9;
            d.c[(30, 30)] = t7;
            d.c[(31, 31)] = t9;
            d.c[(34, 34)] = t7;
            d.c[(35, 35)] = t9;
            d.cu[(22, 0)] = t7;
            d.cu[(26, 1)] = t7;
            d.cu[(30, 2)] = t7;
            d.cu[(34, 3)] = t7;
        }
        49 => {
            let t0 = 2.0 / p.c_pad / p.c_ballast;
            let t1 = 2.0 / p.c_pad / p.c_subgrade;
            let t2 = 2.0 / p.c_ballast / p.c_subgrade;
            let t3 = 1.0 / f64::powi(p.c_pad, 2);
            let t4 = 1.0 / f64::powi(p.c_ballast, 2);
            let t5 = 1.0 / f64::powi(p.c_subgrade, 2);
            let t6 = t0 + t1 + t2 + t3 + t4 + t5;
            let t7 = 2.0 / f64::powi(p.c_subgrade, 2) / t6;
            let t8 = f64::powi(p.a, 2);
            let t9 = 2.0 * t8 / f64::powi(p.c_subgrade, 2) / t6;
            d.c[(22, 22)] = t7;
            d.c[(23, 23)] = t9;
            d.c[(26, 26)] = t7;
            d.c[(27, 27)] = t9;
            d.c[(30, 30)] = t7;
            d.c[(31, 31)] = t9;
            d.c[(34, 34)] = t7;
            d.c[(35, 35)] = t9;
            d.cu[(22, 0)] = t7;
            d.cu[(26, 1)] = t7;
            d.cu[(30, 2)] = t7;
            d.cu[(34, 3)] = t7;
        }
        _ => {}
    }
    d
}
