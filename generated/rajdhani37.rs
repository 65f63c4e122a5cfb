// @generated from models/rajdhani37.lag by railride's codegen — do not edit
use ::runtime::CoordinateInfo;
use ::runtime::Definition;
use ::runtime::Derivatives;
use ::runtime::Direction;
use ::runtime::GroupInfo;
use ::runtime::InputInfo;
use ::runtime::Interval;
use ::runtime::Matrices;
use ::runtime::MatrixKind;
use ::runtime::ModelInfo;
use ::runtime::Declarations;
use ::runtime::Motion;
use ::runtime::OutputInfo;
use ::runtime::PlaceInfo;
use ::runtime::ReportInfo;
use ::runtime::TrackInput;
/// The model as the runtime's `Model` uses it: metadata, matrices and their derivatives.
pub static DEFINITION: Definition = Definition {
    matrices,
    derivative_functions: &[
        Some(d_m_c),
        Some(d_m_b),
        Some(d_m_bf),
        Some(d_m_w),
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        Some(d_i_wy),
        None,
        Some(d_k_cb_z),
        Some(d_k_cb_y),
        Some(d_c_cb_z),
        Some(d_c_cb_y),
        Some(d_k_bbf_z),
        Some(d_k_bbf_y),
        Some(d_c_bbf_z),
        Some(d_c_bbf_y),
        Some(d_k_bfwa_z),
        Some(d_k_bfwa_y),
        Some(d_c_bfwa_z),
        Some(d_c_bfwa_y),
        Some(d_t_c),
        Some(d_t_b),
        Some(d_t_w),
        Some(d_z12),
        Some(d_z24),
        Some(d_z46),
        Some(d_x12),
        Some(d_x46),
        Some(d_l_a),
        Some(d_a),
        Some(d_conicity),
        Some(d_f11),
        Some(d_f12),
        Some(d_f22),
        Some(d_f33),
        Some(d_speed),
        Some(d_r0),
        Some(d_g),
        Some(d_k_pad),
        Some(d_k_ballast),
        Some(d_k_subgrade),
        Some(d_c_pad),
        Some(d_c_ballast),
        Some(d_c_subgrade),
    ],
    info: ModelInfo {
        name: "rajdhani37",
        description: "Rajdhani coach, 37 degrees of freedom, on a flexible track with linear creep",
        declarations: Declarations {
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
        },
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
                name: "zr1_left",
                description: "left rail vertical irregularity under axle 1",
                kind: TrackInput::VerticalLeft,
            },
            InputInfo {
                name: "zr1_right",
                description: "right rail vertical irregularity under axle 1",
                kind: TrackInput::VerticalRight,
            },
            InputInfo {
                name: "zr2_left",
                description: "left rail vertical irregularity under axle 2",
                kind: TrackInput::VerticalLeft,
            },
            InputInfo {
                name: "zr2_right",
                description: "right rail vertical irregularity under axle 2",
                kind: TrackInput::VerticalRight,
            },
            InputInfo {
                name: "zr3_left",
                description: "left rail vertical irregularity under axle 3",
                kind: TrackInput::VerticalLeft,
            },
            InputInfo {
                name: "zr3_right",
                description: "right rail vertical irregularity under axle 3",
                kind: TrackInput::VerticalRight,
            },
            InputInfo {
                name: "zr4_left",
                description: "left rail vertical irregularity under axle 4",
                kind: TrackInput::VerticalLeft,
            },
            InputInfo {
                name: "zr4_right",
                description: "right rail vertical irregularity under axle 4",
                kind: TrackInput::VerticalRight,
            },
            InputInfo {
                name: "yr1",
                description: "lateral track irregularity (alignment) under axle 1",
                kind: TrackInput::Lateral,
            },
            InputInfo {
                name: "yr2",
                description: "lateral track irregularity (alignment) under axle 2",
                kind: TrackInput::Lateral,
            },
            InputInfo {
                name: "yr3",
                description: "lateral track irregularity (alignment) under axle 3",
                kind: TrackInput::Lateral,
            },
            InputInfo {
                name: "yr4",
                description: "lateral track irregularity (alignment) under axle 4",
                kind: TrackInput::Lateral,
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
        symbolic_text: &[
            "M 0 0 m_c",
            "M 1 1 m_c",
            "M 2 2 i_cx",
            "M 3 3 i_cy",
            "M 4 4 i_cz",
            "M 5 5 m_b",
            "M 6 6 m_b",
            "M 7 7 i_bx",
            "M 8 8 m_b",
            "M 9 9 m_b",
            "M 10 10 i_bx",
            "M 11 11 m_bf",
            "M 12 12 m_bf",
            "M 13 13 i_bfx",
            "M 14 14 i_bfy",
            "M 15 15 i_bfz",
            "M 16 16 m_bf",
            "M 17 17 m_bf",
            "M 18 18 i_bfx",
            "M 19 19 i_bfy",
            "M 20 20 i_bfz",
            "M 21 21 m_w",
            "M 22 22 m_w",
            "M 23 23 i_wx",
            "M 24 24 i_wz",
            "M 25 25 m_w",
            "M 26 26 m_w",
            "M 27 27 i_wx",
            "M 28 28 i_wz",
            "M 29 29 m_w",
            "M 30 30 m_w",
            "M 31 31 i_wx",
            "M 32 32 i_wz",
            "M 33 33 m_w",
            "M 34 34 m_w",
            "M 35 35 i_wx",
            "M 36 36 i_wz",
            "C 0 0 4*c_cb_y",
            "C 0 2 4*c_cb_y*z12",
            "C 0 5 -2*c_cb_y",
            "C 0 8 -2*c_cb_y",
            "C 1 1 4*c_cb_z",
            "C 1 6 -2*c_cb_z",
            "C 1 9 -2*c_cb_z",
            "C 2 0 4*c_cb_y*z12",
            "C 2 2 4*c_cb_z*t_c^2 + 4*c_cb_y*z12^2",
            "C 2 5 -2*c_cb_y*z12",
            "C 2 7 -2*c_cb_z*t_c^2",
            "C 2 8 -2*c_cb_y*z12",
            "C 2 10 -2*c_cb_z*t_c^2",
            "C 3 3 4*c_cb_z*x12^2",
            "C 3 6 2*c_cb_z*x12",
            "C 3 9 -2*c_cb_z*x12",
            "C 4 4 4*c_cb_y*x12^2",
            "C 4 5 -2*c_cb_y*x12",
            "C 4 8 2*c_cb_y*x12",
            "C 5 0 -2*c_cb_y",
            "C 5 2 -2*c_cb_y*z12",
            "C 5 4 -2*c_cb_y*x12",
            "C 5 5 2*c_cb_y + 2*c_bbf_y",
            "C 5 11 -2*c_bbf_y",
            "C 5 13 2*c_bbf_y*z24",
            "C 6 1 -2*c_cb_z",
            "C 6 3 2*c_cb_z*x12",
            "C 6 6 2*c_cb_z + 2*c_bbf_z",
            "C 6 12 -2*c_bbf_z",
            "C 7 2 -2*c_cb_z*t_c^2",
            "C 7 7 2*c_cb_z*t_c^2 + 2*c_bbf_z*t_b^2",
            "C 7 13 -2*c_bbf_z*t_b^2",
            "C 8 0 -2*c_cb_y",
            "C 8 2 -2*c_cb_y*z12",
            "C 8 4 2*c_cb_y*x12",
            "C 8 8 2*c_cb_y + 2*c_bbf_y",
            "C 8 16 -2*c_bbf_y",
            "C 8 18 2*c_bbf_y*z24",
            "C 9 1 -2*c_cb_z",
            "C 9 3 -2*c_cb_z*x12",
            "C 9 9 2*c_cb_z + 2*c_bbf_z",
            "C 9 17 -2*c_bbf_z",
            "C 10 2 -2*c_cb_z*t_c^2",
            "C 10 10 2*c_cb_z*t_c^2 + 2*c_bbf_z*t_b^2",
            "C 10 18 -2*c_bbf_z*t_b^2",
            "C 11 5 -2*c_bbf_y",
            "C 11 11 2*c_bbf_y + 4*c_bfwa_y",
            "C 11 13 -2*c_bbf_y*z24 + 4*c_bfwa_y*z46",
            "C 11 21 -2*c_bfwa_y",
            "C 11 25 -2*c_bfwa_y",
            "C 12 6 -2*c_bbf_z",
            "C 12 12 2*c_bbf_z + 8*c_bfwa_z",
            "C 12 22 -4*c_bfwa_z",
            "C 12 26 -4*c_bfwa_z",
            "C 13 5 2*c_bbf_y*z24",
            "C 13 7 -2*c_bbf_z*t_b^2",
            "C 13 11 -2*c_bbf_y*z24 + 4*c_bfwa_y*z46",
            "C 13 13 2*c_bbf_z*t_b^2 + 2*c_bbf_y*z24^2 + 4*c_bfwa_y*z46^2 + 8*c_bfwa_z*t_w^2",
            "C 13 21 -2*c_bfwa_y*z46",
            "C 13 23 -4*c_bfwa_z*t_w^2",
            "C 13 25 -2*c_bfwa_y*z46",
            "C 13 27 -4*c_bfwa_z*t_w^2",
            "C 14 14 8*c_bfwa_z*x46^2 + 8*c_bfwa_z*l_a^2",
            "C 14 22 4*c_bfwa_z*x46",
            "C 14 26 -4*c_bfwa_z*x46",
            "C 15 15 4*c_bfwa_y*x46^2",
            "C 15 21 -2*c_bfwa_y*x46",
            "C 15 25 2*c_bfwa_y*x46",
            "C 16 8 -2*c_bbf_y",
            "C 16 16 2*c_bbf_y + 4*c_bfwa_y",
            "C 16 18 -2*c_bbf_y*z24 + 4*c_bfwa_y*z46",
            "C 16 29 -2*c_bfwa_y",
            "C 16 33 -2*c_bfwa_y",
            "C 17 9 -2*c_bbf_z",
            "C 17 17 2*c_bbf_z + 8*c_bfwa_z",
            "C 17 30 -4*c_bfwa_z",
            "C 17 34 -4*c_bfwa_z",
            "C 18 8 2*c_bbf_y*z24",
            "C 18 10 -2*c_bbf_z*t_b^2",
            "C 18 16 -2*c_bbf_y*z24 + 4*c_bfwa_y*z46",
            "C 18 18 2*c_bbf_z*t_b^2 + 2*c_bbf_y*z24^2 + 4*c_bfwa_y*z46^2 + 8*c_bfwa_z*t_w^2",
            "C 18 29 -2*c_bfwa_y*z46",
            "C 18 31 -4*c_bfwa_z*t_w^2",
            "C 18 33 -2*c_bfwa_y*z46",
            "C 18 35 -4*c_bfwa_z*t_w^2",
            "C 19 19 8*c_bfwa_z*x46^2 + 8*c_bfwa_z*l_a^2",
            "C 19 30 4*c_bfwa_z*x46",
            "C 19 34 -4*c_bfwa_z*x46",
            "C 20 20 4*c_bfwa_y*x46^2",
            "C 20 29 -2*c_bfwa_y*x46",
            "C 20 33 2*c_bfwa_y*x46",
            "C 21 11 -2*c_bfwa_y",
            "C 21 13 -2*c_bfwa_y*z46",
            "C 21 15 -2*c_bfwa_y*x46",
            "C 21 21 2*c_bfwa_y + 2*f11/speed",
            "C 21 24 2*f12/speed",
            "C 22 12 -4*c_bfwa_z",
            "C 22 14 4*c_bfwa_z*x46",
            "C 22 22 2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z",
            "C 23 13 -4*c_bfwa_z*t_w^2",
            "C 23 23 2*a^2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z*t_w^2",
            "C 23 24 -i_wy*speed/r0",
            "C 24 21 -2*f12/speed",
            "C 24 23 i_wy*speed/r0",
            "C 24 24 2*f22/speed + 2*f33*a^2/speed",
            "C 25 11 -2*c_bfwa_y",
            "C 25 13 -2*c_bfwa_y*z46",
            "C 25 15 2*c_bfwa_y*x46",
            "C 25 25 2*c_bfwa_y + 2*f11/speed",
            "C 25 28 2*f12/speed",
            "C 26 12 -4*c_bfwa_z",
            "C 26 14 -4*c_bfwa_z*x46",
            "C 26 26 2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z",
            "C 27 13 -4*c_bfwa_z*t_w^2",
            "C 27 27 2*a^2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z*t_w^2",
            "C 27 28 -i_wy*speed/r0",
            "C 28 25 -2*f12/speed",
            "C 28 27 i_wy*speed/r0",
            "C 28 28 2*f22/speed + 2*f33*a^2/speed",
            "C 29 16 -2*c_bfwa_y",
            "C 29 18 -2*c_bfwa_y*z46",
            "C 29 20 -2*c_bfwa_y*x46",
            "C 29 29 2*c_bfwa_y + 2*f11/speed",
            "C 29 32 2*f12/speed",
            "C 30 17 -4*c_bfwa_z",
            "C 30 19 4*c_bfwa_z*x46",
            "C 30 30 2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z",
            "C 31 18 -4*c_bfwa_z*t_w^2",
            "C 31 31 2*a^2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z*t_w^2",
            "C 31 32 -i_wy*speed/r0",
            "C 32 29 -2*f12/speed",
            "C 32 31 i_wy*speed/r0",
            "C 32 32 2*f22/speed + 2*f33*a^2/speed",
            "C 33 16 -2*c_bfwa_y",
            "C 33 18 -2*c_bfwa_y*z46",
            "C 33 20 2*c_bfwa_y*x46",
            "C 33 33 2*c_bfwa_y + 2*f11/speed",
            "C 33 36 2*f12/speed",
            "C 34 17 -4*c_bfwa_z",
            "C 34 19 -4*c_bfwa_z*x46",
            "C 34 34 2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z",
            "C 35 18 -4*c_bfwa_z*t_w^2",
            "C 35 35 2*a^2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z*t_w^2",
            "C 35 36 -i_wy*speed/r0",
            "C 36 33 -2*f12/speed",
            "C 36 35 i_wy*speed/r0",
            "C 36 36 2*f22/speed + 2*f33*a^2/speed",
            "K 0 0 4*k_cb_y",
            "K 0 2 4*k_cb_y*z12",
            "K 0 5 -2*k_cb_y",
            "K 0 8 -2*k_cb_y",
            "K 1 1 4*k_cb_z",
            "K 1 6 -2*k_cb_z",
            "K 1 9 -2*k_cb_z",
            "K 2 0 4*k_cb_y*z12",
            "K 2 2 4*k_cb_z*t_c^2 + 4*k_cb_y*z12^2",
            "K 2 5 -2*k_cb_y*z12",
            "K 2 7 -2*k_cb_z*t_c^2",
            "K 2 8 -2*k_cb_y*z12",
            "K 2 10 -2*k_cb_z*t_c^2",
            "K 3 3 4*k_cb_z*x12^2",
            "K 3 6 2*k_cb_z*x12",
            "K 3 9 -2*k_cb_z*x12",
            "K 4 4 4*k_cb_y*x12^2 + 4*k_bbf_y*t_b^2",
            "K 4 5 -2*k_cb_y*x12",
            "K 4 8 2*k_cb_y*x12",
            "K 4 15 -2*k_bbf_y*t_b^2",
            "K 4 20 -2*k_bbf_y*t_b^2",
            "K 5 0 -2*k_cb_y",
            "K 5 2 -2*k_cb_y*z12",
            "K 5 4 -2*k_cb_y*x12",
            "K 5 5 2*k_cb_y + 2*k_bbf_y",
            "K 5 11 -2*k_bbf_y",
            "K 5 13 2*k_bbf_y*z24",
            "K 6 1 -2*k_cb_z",
            "K 6 3 2*k_cb_z*x12",
            "K 6 6 2*k_cb_z + 4*k_bbf_z",
            "K 6 12 -4*k_bbf_z",
            "K 7 2 -2*k_cb_z*t_c^2",
            "K 7 7 2*k_cb_z*t_c^2 + 4*k_bbf_z*t_b^2",
            "K 7 13 -4*k_bbf_z*t_b^2",
            "K 8 0 -2*k_cb_y",
            "K 8 2 -2*k_cb_y*z12",
            "K 8 4 2*k_cb_y*x12",
            "K 8 8 2*k_cb_y + 2*k_bbf_y",
            "K 8 16 -2*k_bbf_y",
            "K 8 18 2*k_bbf_y*z24",
            "K 9 1 -2*k_cb_z",
            "K 9 3 -2*k_cb_z*x12",
            "K 9 9 2*k_cb_z + 4*k_bbf_z",
            "K 9 17 -4*k_bbf_z",
            "K 10 2 -2*k_cb_z*t_c^2",
            "K 10 10 2*k_cb_z*t_c^2 + 4*k_bbf_z*t_b^2",
            "K 10 18 -4*k_bbf_z*t_b^2",
            "K 11 5 -2*k_bbf_y",
            "K 11 11 2*k_bbf_y + 4*k_bfwa_y",
            "K 11 13 -2*k_bbf_y*z24 + 4*k_bfwa_y*z46",
            "K 11 21 -2*k_bfwa_y",
            "K 11 25 -2*k_bfwa_y",
            "K 12 6 -4*k_bbf_z",
            "K 12 12 4*k_bbf_z + 8*k_bfwa_z",
            "K 12 22 -4*k_bfwa_z",
            "K 12 26 -4*k_bfwa_z",
            "K 13 5 2*k_bbf_y*z24",
            "K 13 7 -4*k_bbf_z*t_b^2",
            "K 13 11 -2*k_bbf_y*z24 + 4*k_bfwa_y*z46",
            "K 13 13 2*k_bbf_y*z24^2 + 4*k_bbf_z*t_b^2 + 4*k_bfwa_y*z46^2 + 8*k_bfwa_z*t_w^2",
            "K 13 21 -2*k_bfwa_y*z46",
            "K 13 23 -4*k_bfwa_z*t_w^2",
            "K 13 25 -2*k_bfwa_y*z46",
            "K 13 27 -4*k_bfwa_z*t_w^2",
            "K 14 14 8*k_bfwa_z*x46^2 + 8*k_bfwa_z*l_a^2",
            "K 14 22 4*k_bfwa_z*x46",
            "K 14 26 -4*k_bfwa_z*x46",
            "K 15 4 -2*k_bbf_y*t_b^2",
            "K 15 15 2*k_bbf_y*t_b^2 + 4*k_bfwa_y*t_w^2 + 4*k_bfwa_y*x46^2",
            "K 15 21 -2*k_bfwa_y*x46",
            "K 15 24 -2*k_bfwa_y*t_w^2",
            "K 15 25 2*k_bfwa_y*x46",
            "K 15 28 -2*k_bfwa_y*t_w^2",
            "K 16 8 -2*k_bbf_y",
            "K 16 16 2*k_bbf_y + 4*k_bfwa_y",
            "K 16 18 -2*k_bbf_y*z24 + 4*k_bfwa_y*z46",
            "K 16 29 -2*k_bfwa_y",
            "K 16 33 -2*k_bfwa_y",
            "K 17 9 -4*k_bbf_z",
            "K 17 17 4*k_bbf_z + 8*k_bfwa_z",
            "K 17 30 -4*k_bfwa_z",
            "K 17 34 -4*k_bfwa_z",
            "K 18 8 2*k_bbf_y*z24",
            "K 18 10 -4*k_bbf_z*t_b^2",
            "K 18 16 -2*k_bbf_y*z24 + 4*k_bfwa_y*z46",
            "K 18 18 2*k_bbf_y*z24^2 + 4*k_bbf_z*t_b^2 + 4*k_bfwa_y*z46^2 + 8*k_bfwa_z*t_w^2",
            "K 18 29 -2*k_bfwa_y*z46",
            "K 18 31 -4*k_bfwa_z*t_w^2",
            "K 18 33 -2*k_bfwa_y*z46",
            "K 18 35 -4*k_bfwa_z*t_w^2",
            "K 19 19 8*k_bfwa_z*x46^2 + 8*k_bfwa_z*l_a^2",
            "K 19 30 4*k_bfwa_z*x46",
            "K 19 34 -4*k_bfwa_z*x46",
            "K 20 4 -2*k_bbf_y*t_b^2",
            "K 20 20 2*k_bbf_y*t_b^2 + 4*k_bfwa_y*t_w^2 + 4*k_bfwa_y*x46^2",
            "K 20 29 -2*k_bfwa_y*x46",
            "K 20 32 -2*k_bfwa_y*t_w^2",
            "K 20 33 2*k_bfwa_y*x46",
            "K 20 36 -2*k_bfwa_y*t_w^2",
            "K 21 11 -2*k_bfwa_y",
            "K 21 13 -2*k_bfwa_y*z46",
            "K 21 15 -2*k_bfwa_y*x46",
            "K 21 21 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + 2*k_bfwa_y + m_w*conicity*g/a",
            "K 21 24 -2*f11",
            "K 22 12 -4*k_bfwa_z",
            "K 22 14 4*k_bfwa_z*x46",
            "K 22 22 2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z",
            "K 23 13 -4*k_bfwa_z*t_w^2",
            "K 23 23 2*a^2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z*t_w^2",
            "K 24 15 -2*k_bfwa_y*t_w^2",
            "K 24 21 2*a*conicity*f33/r0",
            "K 24 24 -m_w*a*conicity*g - m_b*a*conicity*g/2 - m_bf*a*conicity*g/2 - m_c*a*conicity*g/4 + 2*k_bfwa_y*t_w^2 + 2*f12",
            "K 25 11 -2*k_bfwa_y",
            "K 25 13 -2*k_bfwa_y*z46",
            "K 25 15 2*k_bfwa_y*x46",
            "K 25 25 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + 2*k_bfwa_y + m_w*conicity*g/a",
            "K 25 28 -2*f11",
            "K 26 12 -4*k_bfwa_z",
            "K 26 14 -4*k_bfwa_z*x46",
            "K 26 26 2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z",
            "K 27 13 -4*k_bfwa_z*t_w^2",
            "K 27 27 2*a^2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z*t_w^2",
            "K 28 15 -2*k_bfwa_y*t_w^2",
            "K 28 25 2*a*conicity*f33/r0",
            "K 28 28 -m_w*a*conicity*g - m_b*a*conicity*g/2 - m_bf*a*conicity*g/2 - m_c*a*conicity*g/4 + 2*k_bfwa_y*t_w^2 + 2*f12",
            "K 29 16 -2*k_bfwa_y",
            "K 29 18 -2*k_bfwa_y*z46",
            "K 29 20 -2*k_bfwa_y*x46",
            "K 29 29 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + 2*k_bfwa_y + m_w*conicity*g/a",
            "K 29 32 -2*f11",
            "K 30 17 -4*k_bfwa_z",
            "K 30 19 4*k_bfwa_z*x46",
            "K 30 30 2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z",
            "K 31 18 -4*k_bfwa_z*t_w^2",
            "K 31 31 2*a^2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z*t_w^2",
            "K 32 20 -2*k_bfwa_y*t_w^2",
            "K 32 29 2*a*conicity*f33/r0",
            "K 32 32 -m_w*a*conicity*g - m_b*a*conicity*g/2 - m_bf*a*conicity*g/2 - m_c*a*conicity*g/4 + 2*k_bfwa_y*t_w^2 + 2*f12",
            "K 33 16 -2*k_bfwa_y",
            "K 33 18 -2*k_bfwa_y*z46",
            "K 33 20 2*k_bfwa_y*x46",
            "K 33 33 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + 2*k_bfwa_y + m_w*conicity*g/a",
            "K 33 36 -2*f11",
            "K 34 17 -4*k_bfwa_z",
            "K 34 19 -4*k_bfwa_z*x46",
            "K 34 34 2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z",
            "K 35 18 -4*k_bfwa_z*t_w^2",
            "K 35 35 2*a^2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z*t_w^2",
            "K 36 20 -2*k_bfwa_y*t_w^2",
            "K 36 33 2*a*conicity*f33/r0",
            "K 36 36 -m_w*a*conicity*g - m_b*a*conicity*g/2 - m_bf*a*conicity*g/2 - m_c*a*conicity*g/4 + 2*k_bfwa_y*t_w^2 + 2*f12",
            "Ku 21 8 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + m_w*conicity*g/a",
            "Ku 22 0 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 22 1 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 23 0 a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 23 1 -a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 24 8 2*a*conicity*f33/r0",
            "Ku 25 9 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + m_w*conicity*g/a",
            "Ku 26 2 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 26 3 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 27 2 a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 27 3 -a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 28 9 2*a*conicity*f33/r0",
            "Ku 29 10 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + m_w*conicity*g/a",
            "Ku 30 4 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 30 5 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 31 4 a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 31 5 -a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 32 10 2*a*conicity*f33/r0",
            "Ku 33 11 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + m_w*conicity*g/a",
            "Ku 34 6 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 34 7 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 35 6 a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 35 7 -a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 36 11 2*a*conicity*f33/r0",
            "Cu 21 8 2*f11/speed",
            "Cu 22 0 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 22 1 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 23 0 a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 23 1 -a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 24 8 -2*f12/speed",
            "Cu 25 9 2*f11/speed",
            "Cu 26 2 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 26 3 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 27 2 a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 27 3 -a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 28 9 -2*f12/speed",
            "Cu 29 10 2*f11/speed",
            "Cu 30 4 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 30 5 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 31 4 a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 31 5 -a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 32 10 -2*f12/speed",
            "Cu 33 11 2*f11/speed",
            "Cu 34 6 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 34 7 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 35 6 a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 35 7 -a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 36 11 -2*f12/speed",
            "static_load 1 0 m_c*g",
            "static_load 6 0 m_b*g",
            "static_load 9 0 m_b*g",
            "static_load 12 0 m_bf*g",
            "static_load 17 0 m_bf*g",
            "static_load 22 0 m_w*g",
            "static_load 26 0 m_w*g",
            "static_load 30 0 m_w*g",
            "static_load 34 0 m_w*g",
            "Co 0 1 1",
            "Co 1 0 1",
            "Co 2 1 1",
            "Co 2 3 -x12",
            "Co 3 0 1",
            "Co 3 4 x12",
            "Co 4 1 1",
            "Co 4 3 x12",
            "Co 5 0 1",
            "Co 5 4 -x12",
        ],
        parameter_data: &[
            (
                "Table 1",
                (0, "m_c"),
                (33740.0, "kg"),
                Interval::POSITIVE,
                ("33740 kg", "car body mass"),
            ),
            (
                "Table 1",
                (1, "m_b"),
                (400.0, "kg"),
                Interval::POSITIVE,
                ("400 kg", "bolster mass"),
            ),
            (
                "Table 1",
                (2, "m_bf"),
                (2600.0, "kg"),
                Interval::POSITIVE,
                ("2600 kg", "bogie frame mass"),
            ),
            (
                "Table 1",
                (3, "m_w"),
                (1600.0, "kg"),
                Interval::POSITIVE,
                ("1600 kg", "wheel axle mass"),
            ),
            (
                "Table 1",
                (4, "i_cx"),
                (56932.0, "kg*m^2"),
                Interval::POSITIVE,
                ("56932 kg*m^2", "car body roll inertia"),
            ),
            (
                "Table 1",
                (5, "i_cy"),
                (1307220.0, "kg*m^2"),
                Interval::POSITIVE,
                ("1307220 kg*m^2", "car body pitch inertia"),
            ),
            (
                "Table 1",
                (6, "i_cz"),
                (1309744.0, "kg*m^2"),
                Interval::POSITIVE,
                ("1309744 kg*m^2", "car body yaw inertia"),
            ),
            (
                "Table 1",
                (7, "i_bx"),
                (307.0, "kg*m^2"),
                Interval::POSITIVE,
                ("307 kg*m^2", "bolster roll inertia"),
            ),
            (
                "Table 1",
                (8, "i_bfx"),
                (1713.0, "kg*m^2"),
                Interval::POSITIVE,
                ("1713 kg*m^2", "bogie frame roll inertia"),
            ),
            (
                "Table 1",
                (9, "i_bfy"),
                (3206.0, "kg*m^2"),
                Interval::POSITIVE,
                ("3206 kg*m^2", "bogie frame pitch inertia"),
            ),
            (
                "Table 1",
                (10, "i_bfz"),
                (4763.0, "kg*m^2"),
                Interval::POSITIVE,
                ("4763 kg*m^2", "bogie frame yaw inertia"),
            ),
            (
                "Table 1",
                (11, "i_wx"),
                (1271.0, "kg*m^2"),
                Interval::POSITIVE,
                ("1271 kg*m^2", "wheel axle roll inertia"),
            ),
            (
                "Table 1",
                (12, "i_wy"),
                (117.0, "kg*m^2"),
                Interval::POSITIVE,
                ("117 kg*m^2", "wheel axle spin inertia"),
            ),
            (
                "Table 1",
                (13, "i_wz"),
                (1271.0, "kg*m^2"),
                Interval::POSITIVE,
                ("1271 kg*m^2", "wheel axle yaw inertia"),
            ),
            (
                "Table 1",
                (14, "k_cb_z"),
                (35000000.0, "N/m"),
                Interval::NON_NEGATIVE,
                (
                    "35 MN/m",
                    "car body-bolster vertical stiffness, each of 2 side bearers per bolster",
                ),
            ),
            (
                "Table 1",
                (15, "k_cb_y"),
                (17500000.0, "N/m"),
                Interval::NON_NEGATIVE,
                (
                    "17.5 MN/m",
                    "car body-bolster lateral stiffness, each of 2 per bolster",
                ),
            ),
            (
                "Table 1",
                (16, "c_cb_z"),
                (31100.0, "N*s/m"),
                Interval::NON_NEGATIVE,
                (
                    "0.0311 MN*s/m",
                    "car body-bolster vertical damping, each of 2 side bearers per bolster",
                ),
            ),
            (
                "Table 1",
                (17, "c_cb_y"),
                (15600.0, "N*s/m"),
                Interval::NON_NEGATIVE,
                (
                    "0.0156 MN*s/m",
                    "car body-bolster lateral damping, each of 2 per bolster",
                ),
            ),
            (
                "Table 1",
                (18, "k_bbf_z"),
                (457100.0, "N/m"),
                Interval::NON_NEGATIVE,
                (
                    "0.4571 MN/m",
                    "secondary vertical stiffness, each of 4 springs per bogie",
                ),
            ),
            (
                "Table 1",
                (19, "k_bbf_y"),
                (206600.0, "N/m"),
                Interval::NON_NEGATIVE,
                (
                    "0.2066 MN/m",
                    "secondary lateral stiffness, each of 2 per bogie (also longitudinal, per side)",
                ),
            ),
            (
                "Table 1",
                (20, "c_bbf_z"),
                (58900.0, "N*s/m"),
                Interval::NON_NEGATIVE,
                (
                    "0.0589 MN*s/m",
                    "secondary vertical damping, each of 2 dampers per bogie",
                ),
            ),
            (
                "Table 1",
                (21, "c_bbf_y"),
                (1000000.0, "N*s/m"),
                Interval::NON_NEGATIVE,
                ("1 MN*s/m", "secondary lateral damping, each of 2 per bogie"),
            ),
            (
                "Table 1",
                (22, "k_bfwa_z"),
                (264540.0, "N/m"),
                Interval::NON_NEGATIVE,
                (
                    "0.26454 MN/m",
                    "primary vertical stiffness, each of 4 springs per axle",
                ),
            ),
            (
                "Table 1",
                (23, "k_bfwa_y"),
                (11500000.0, "N/m"),
                Interval::NON_NEGATIVE,
                (
                    "11.5 MN/m",
                    "primary lateral stiffness, each of 2 per axle (also longitudinal)",
                ),
            ),
            (
                "Table 1",
                (24, "c_bfwa_z"),
                (20600.0, "N*s/m"),
                Interval::NON_NEGATIVE,
                ("0.0206 MN*s/m", "primary vertical damping, each of 4 per axle"),
            ),
            (
                "Table 1",
                (25, "c_bfwa_y"),
                (500000.0, "N*s/m"),
                Interval::NON_NEGATIVE,
                ("0.5 MN*s/m", "primary lateral damping, each of 2 per axle"),
            ),
            (
                "Table 1",
                (26, "t_c"),
                (0.8, "m"),
                Interval::POSITIVE,
                ("0.8 m", "lateral arm of the side bearers"),
            ),
            (
                "Table 1",
                (27, "t_b"),
                (1.127, "m"),
                Interval::POSITIVE,
                ("1.127 m", "lateral arm of the secondary springs"),
            ),
            (
                "Table 1",
                (28, "t_w"),
                (1.079, "m"),
                Interval::POSITIVE,
                ("1.079 m", "lateral arm of the primary springs"),
            ),
            (
                "Table 1",
                (29, "z12"),
                (1.286, "m"),
                Interval::NON_NEGATIVE,
                ("1.286 m", "vertical distance car body c.g. to bolster c.g."),
            ),
            (
                "Table 1",
                (30, "z24"),
                (0.1435, "m"),
                Interval::NON_NEGATIVE,
                ("0.1435 m", "vertical distance bolster c.g. to bogie frame c.g."),
            ),
            (
                "Table 1",
                (31, "z46"),
                (0.209, "m"),
                Interval::NON_NEGATIVE,
                ("0.209 m", "vertical distance bogie frame c.g. to axle centre"),
            ),
            (
                "Table 1",
                (32, "x12"),
                (7.3915, "m"),
                Interval::POSITIVE,
                ("7.3915 m", "half distance between bogie centres"),
            ),
            (
                "Table 1",
                (33, "x46"),
                (1.448, "m"),
                Interval::POSITIVE,
                ("1.448 m", "half wheelbase of a bogie"),
            ),
            (
                "Table 1",
                (34, "l_a"),
                (0.285, "m"),
                Interval::NON_NEGATIVE,
                ("0.285 m", "longitudinal offset of the primary springs from the axle"),
            ),
            (
                "Table 1",
                (35, "a"),
                (0.871, "m"),
                Interval::POSITIVE,
                ("0.871 m", "half contact-point spacing"),
            ),
            (
                "Table 1",
                (36, "conicity"),
                (0.15, ""),
                Interval::NON_NEGATIVE,
                ("0.15", "effective conicity"),
            ),
            (
                "Table 1",
                (37, "f11"),
                (7584800.0, "N"),
                Interval::NON_NEGATIVE,
                ("7.5848e6 N", "lateral creep coefficient"),
            ),
            (
                "Table 1",
                (38, "f12"),
                (15334.0, "N*m"),
                Interval::NON_NEGATIVE,
                ("1.5334e4 N*m", "lateral/spin creep coefficient"),
            ),
            (
                "Table 1",
                (39, "f22"),
                (61.56, "N*m^2"),
                Interval::NON_NEGATIVE,
                ("61.56 N*m^2", "spin creep coefficient"),
            ),
            (
                "Table 1",
                (40, "f33"),
                (8660500.0, "N"),
                Interval::NON_NEGATIVE,
                ("8.6605e6 N", "longitudinal creep coefficient"),
            ),
            (
                "assumed: the paper's running speed",
                (41, "speed"),
                (36.111111111111114, "m/s"),
                Interval::POSITIVE,
                ("130 km/h", "running speed"),
            ),
            (
                "assumed: new ICF wheel, 915 mm diameter",
                (42, "r0"),
                (0.4575, "m"),
                Interval::POSITIVE,
                ("0.4575 m", "wheel rolling radius"),
            ),
            (
                "assumed: standard gravity",
                (43, "g"),
                (9.81, "m/s^2"),
                Interval::NON_NEGATIVE,
                ("9.81 m/s^2", "gravitational acceleration"),
            ),
            (
                "assumed: standard ballasted-track values (Zhai)",
                (44, "k_pad"),
                (60000000.0, "N/m"),
                Interval::POSITIVE,
                ("60 MN/m", "rail pad stiffness under one wheel"),
            ),
            (
                "assumed: standard ballasted-track values (Zhai)",
                (45, "k_ballast"),
                (240000000.0, "N/m"),
                Interval::POSITIVE,
                ("240 MN/m", "ballast stiffness under one wheel"),
            ),
            (
                "assumed: standard ballasted-track values (Zhai)",
                (46, "k_subgrade"),
                (65000000.0, "N/m"),
                Interval::POSITIVE,
                ("65 MN/m", "subgrade stiffness under one wheel"),
            ),
            (
                "assumed: standard ballasted-track values (Zhai)",
                (47, "c_pad"),
                (50000.0, "N*s/m"),
                Interval::POSITIVE,
                ("50 kN*s/m", "rail pad damping under one wheel"),
            ),
            (
                "assumed: standard ballasted-track values (Zhai)",
                (48, "c_ballast"),
                (58800.0, "N*s/m"),
                Interval::POSITIVE,
                ("58.8 kN*s/m", "ballast damping under one wheel"),
            ),
            (
                "assumed: standard ballasted-track values (Zhai)",
                (49, "c_subgrade"),
                (31000.0, "N*s/m"),
                Interval::POSITIVE,
                ("31 kN*s/m", "subgrade damping under one wheel"),
            ),
        ],
    },
    derivative_constants: &[
        "M 0 0 1; M 1 1 1",
        "M 5 5 1; M 6 6 1; M 8 8 1; M 9 9 1",
        "M 11 11 1; M 12 12 1; M 16 16 1; M 17 17 1",
        "M 21 21 1; M 22 22 1; M 25 25 1; M 26 26 1; M 29 29 1; M 30 30 1; M 33 33 1; M 34 34 1",
        "M 2 2 1",
        "M 3 3 1",
        "M 4 4 1",
        "M 7 7 1; M 10 10 1",
        "M 13 13 1; M 18 18 1",
        "M 14 14 1; M 19 19 1",
        "M 15 15 1; M 20 20 1",
        "M 23 23 1; M 27 27 1; M 31 31 1; M 35 35 1",
        "",
        "M 24 24 1; M 28 28 1; M 32 32 1; M 36 36 1",
        "K 1 1 4; K 1 6 -2; K 1 9 -2; K 6 1 -2; K 6 6 2; K 9 1 -2; K 9 9 2",
        "K 0 0 4; K 0 5 -2; K 0 8 -2; K 5 0 -2; K 5 5 2; K 8 0 -2; K 8 8 2",
        "C 1 1 4; C 1 6 -2; C 1 9 -2; C 6 1 -2; C 6 6 2; C 9 1 -2; C 9 9 2",
        "C 0 0 4; C 0 5 -2; C 0 8 -2; C 5 0 -2; C 5 5 2; C 8 0 -2; C 8 8 2",
        "K 6 6 4; K 6 12 -4; K 9 9 4; K 9 17 -4; K 12 6 -4; K 12 12 4; K 17 9 -4; K 17 17 4",
        "K 5 5 2; K 5 11 -2; K 8 8 2; K 8 16 -2; K 11 5 -2; K 11 11 2; K 16 8 -2; K 16 16 2",
        "C 6 6 2; C 6 12 -2; C 9 9 2; C 9 17 -2; C 12 6 -2; C 12 12 2; C 17 9 -2; C 17 17 2",
        "C 5 5 2; C 5 11 -2; C 8 8 2; C 8 16 -2; C 11 5 -2; C 11 11 2; C 16 8 -2; C 16 16 2",
        "K 12 12 8; K 12 22 -4; K 12 26 -4; K 17 17 8; K 17 30 -4; K 17 34 -4; K 22 12 -4; K 22 22 4; K 26 12 -4; K 26 26 4; K 30 17 -4; K 30 30 4; K 34 17 -4; K 34 34 4",
        "K 11 11 4; K 11 21 -2; K 11 25 -2; K 16 16 4; K 16 29 -2; K 16 33 -2; K 21 11 -2; K 21 21 2; K 25 11 -2; K 25 25 2; K 29 16 -2; K 29 29 2; K 33 16 -2; K 33 33 2",
        "C 12 12 8; C 12 22 -4; C 12 26 -4; C 17 17 8; C 17 30 -4; C 17 34 -4; C 22 12 -4; C 22 22 4; C 26 12 -4; C 26 26 4; C 30 17 -4; C 30 30 4; C 34 17 -4; C 34 34 4",
        "C 11 11 4; C 11 21 -2; C 11 25 -2; C 16 16 4; C 16 29 -2; C 16 33 -2; C 21 11 -2; C 21 21 2; C 25 11 -2; C 25 25 2; C 29 16 -2; C 29 29 2; C 33 16 -2; C 33 33 2",
        "",
        "",
        "",
        "",
        "",
        "",
        "Co 2 3 -1; Co 3 4 1; Co 4 3 1; Co 5 4 -1; x 0 0 1; x 1 0 1; x 2 0 1; x 3 0 1; x 4 0 -1; x 5 0 -1; x 6 0 -1; x 7 0 -1; x 8 0 1; x 9 0 1; x 10 0 -1; x 11 0 -1",
        "x 0 0 1; x 1 0 1; x 2 0 -1; x 3 0 -1; x 4 0 1; x 5 0 1; x 6 0 -1; x 7 0 -1; x 8 0 1; x 9 0 -1; x 10 0 1; x 11 0 -1",
        "",
        "",
        "",
        "K 21 24 -2; K 25 28 -2; K 29 32 -2; K 33 36 -2",
        "K 24 24 2; K 28 28 2; K 32 32 2; K 36 36 2",
        "",
        "",
        "",
        "",
        "",
        "",
        "",
        "",
        "",
        "",
        "",
    ],
};
/// Parameter values in SI units, for tests and programs that set them by name.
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
impl Params {
    /// The values of the model file.
    pub const DEFAULTS: Params = Params {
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
    };
    /// The values in the model's order, as `runtime::Model::with_values` takes them.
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
}
#[allow(non_snake_case)]
mod part_d_m_c {
    use super::*;
    /// The entries of ∂/∂m_c that depend on the parameters, at `p`.
    pub fn d_m_c(p: &[f64], d: &mut Derivatives) {
        let t0 = p[36] * p[43] / 4.0 / p[35];
        let t1 = -(p[35] * p[36] * p[43] / 4.0);
        d.set(
            &[
                (MatrixKind::K, 21, 21, t0),
                (MatrixKind::K, 24, 24, t1),
                (MatrixKind::K, 25, 25, t0),
                (MatrixKind::K, 28, 28, t1),
                (MatrixKind::K, 29, 29, t0),
                (MatrixKind::K, 32, 32, t1),
                (MatrixKind::K, 33, 33, t0),
                (MatrixKind::K, 36, 36, t1),
                (MatrixKind::Ku, 21, 8, t0),
                (MatrixKind::Ku, 25, 9, t0),
                (MatrixKind::Ku, 29, 10, t0),
                (MatrixKind::Ku, 33, 11, t0),
            ],
        );
    }
}
pub use part_d_m_c::d_m_c;
#[allow(non_snake_case)]
mod part_d_m_b {
    use super::*;
    /// The entries of ∂/∂m_b that depend on the parameters, at `p`.
    pub fn d_m_b(p: &[f64], d: &mut Derivatives) {
        let t0 = p[36] * p[43] / 2.0 / p[35];
        let t1 = -(p[35] * p[36] * p[43] / 2.0);
        d.set(
            &[
                (MatrixKind::K, 21, 21, t0),
                (MatrixKind::K, 24, 24, t1),
                (MatrixKind::K, 25, 25, t0),
                (MatrixKind::K, 28, 28, t1),
                (MatrixKind::K, 29, 29, t0),
                (MatrixKind::K, 32, 32, t1),
                (MatrixKind::K, 33, 33, t0),
                (MatrixKind::K, 36, 36, t1),
                (MatrixKind::Ku, 21, 8, t0),
                (MatrixKind::Ku, 25, 9, t0),
                (MatrixKind::Ku, 29, 10, t0),
                (MatrixKind::Ku, 33, 11, t0),
            ],
        );
    }
}
pub use part_d_m_b::d_m_b;
#[allow(non_snake_case)]
mod part_d_m_bf {
    use super::*;
    /// The entries of ∂/∂m_bf that depend on the parameters, at `p`.
    pub fn d_m_bf(p: &[f64], d: &mut Derivatives) {
        let t0 = p[36] * p[43] / 2.0 / p[35];
        let t1 = -(p[35] * p[36] * p[43] / 2.0);
        d.set(
            &[
                (MatrixKind::K, 21, 21, t0),
                (MatrixKind::K, 24, 24, t1),
                (MatrixKind::K, 25, 25, t0),
                (MatrixKind::K, 28, 28, t1),
                (MatrixKind::K, 29, 29, t0),
                (MatrixKind::K, 32, 32, t1),
                (MatrixKind::K, 33, 33, t0),
                (MatrixKind::K, 36, 36, t1),
                (MatrixKind::Ku, 21, 8, t0),
                (MatrixKind::Ku, 25, 9, t0),
                (MatrixKind::Ku, 29, 10, t0),
                (MatrixKind::Ku, 33, 11, t0),
            ],
        );
    }
}
pub use part_d_m_bf::d_m_bf;
#[allow(non_snake_case)]
mod part_d_m_w {
    use super::*;
    /// The entries of ∂/∂m_w that depend on the parameters, at `p`.
    pub fn d_m_w(p: &[f64], d: &mut Derivatives) {
        let t0 = p[36] * p[43] / p[35];
        let t1 = -(p[35] * p[36] * p[43]);
        d.set(
            &[
                (MatrixKind::K, 21, 21, t0),
                (MatrixKind::K, 24, 24, t1),
                (MatrixKind::K, 25, 25, t0),
                (MatrixKind::K, 28, 28, t1),
                (MatrixKind::K, 29, 29, t0),
                (MatrixKind::K, 32, 32, t1),
                (MatrixKind::K, 33, 33, t0),
                (MatrixKind::K, 36, 36, t1),
                (MatrixKind::Ku, 21, 8, t0),
                (MatrixKind::Ku, 25, 9, t0),
                (MatrixKind::Ku, 29, 10, t0),
                (MatrixKind::Ku, 33, 11, t0),
            ],
        );
    }
}
pub use part_d_m_w::d_m_w;
#[allow(non_snake_case)]
mod part_d_i_wy {
    use super::*;
    /// The entries of ∂/∂i_wy that depend on the parameters, at `p`.
    pub fn d_i_wy(p: &[f64], d: &mut Derivatives) {
        let t0 = p[41] / p[42];
        let t1 = -t0;
        d.set(
            &[
                (MatrixKind::C, 23, 24, t1),
                (MatrixKind::C, 24, 23, t0),
                (MatrixKind::C, 27, 28, t1),
                (MatrixKind::C, 28, 27, t0),
                (MatrixKind::C, 31, 32, t1),
                (MatrixKind::C, 32, 31, t0),
                (MatrixKind::C, 35, 36, t1),
                (MatrixKind::C, 36, 35, t0),
            ],
        );
    }
}
pub use part_d_i_wy::d_i_wy;
#[allow(non_snake_case)]
mod part_d_k_cb_z {
    use super::*;
    /// The entries of ∂/∂k_cb_z that depend on the parameters, at `p`.
    pub fn d_k_cb_z(p: &[f64], d: &mut Derivatives) {
        let t0 = f64::powi(p[26], 2);
        let t1 = 2.0 * t0;
        let t2 = -t1;
        let t3 = 2.0 * p[32];
        let t4 = -t3;
        d.set(
            &[
                (MatrixKind::K, 2, 2, 4.0 * t0),
                (MatrixKind::K, 2, 7, t2),
                (MatrixKind::K, 2, 10, t2),
                (MatrixKind::K, 3, 3, 4.0 * f64::powi(p[32], 2)),
                (MatrixKind::K, 3, 6, t3),
                (MatrixKind::K, 3, 9, t4),
                (MatrixKind::K, 6, 3, t3),
                (MatrixKind::K, 7, 2, t2),
                (MatrixKind::K, 7, 7, t1),
                (MatrixKind::K, 9, 3, t4),
                (MatrixKind::K, 10, 2, t2),
                (MatrixKind::K, 10, 10, t1),
            ],
        );
    }
}
pub use part_d_k_cb_z::d_k_cb_z;
#[allow(non_snake_case)]
mod part_d_k_cb_y {
    use super::*;
    /// The entries of ∂/∂k_cb_y that depend on the parameters, at `p`.
    pub fn d_k_cb_y(p: &[f64], d: &mut Derivatives) {
        let t0 = 4.0 * p[29];
        let t1 = -(2.0 * p[29]);
        let t2 = 2.0 * p[32];
        let t3 = -t2;
        d.set(
            &[
                (MatrixKind::K, 0, 2, t0),
                (MatrixKind::K, 2, 0, t0),
                (MatrixKind::K, 2, 2, 4.0 * f64::powi(p[29], 2)),
                (MatrixKind::K, 2, 5, t1),
                (MatrixKind::K, 2, 8, t1),
                (MatrixKind::K, 4, 4, 4.0 * f64::powi(p[32], 2)),
                (MatrixKind::K, 4, 5, t3),
                (MatrixKind::K, 4, 8, t2),
                (MatrixKind::K, 5, 2, t1),
                (MatrixKind::K, 5, 4, t3),
                (MatrixKind::K, 8, 2, t1),
                (MatrixKind::K, 8, 4, t2),
            ],
        );
    }
}
pub use part_d_k_cb_y::d_k_cb_y;
#[allow(non_snake_case)]
mod part_d_c_cb_z {
    use super::*;
    /// The entries of ∂/∂c_cb_z that depend on the parameters, at `p`.
    pub fn d_c_cb_z(p: &[f64], d: &mut Derivatives) {
        let t0 = f64::powi(p[26], 2);
        let t1 = 2.0 * t0;
        let t2 = -t1;
        let t3 = 2.0 * p[32];
        let t4 = -t3;
        d.set(
            &[
                (MatrixKind::C, 2, 2, 4.0 * t0),
                (MatrixKind::C, 2, 7, t2),
                (MatrixKind::C, 2, 10, t2),
                (MatrixKind::C, 3, 3, 4.0 * f64::powi(p[32], 2)),
                (MatrixKind::C, 3, 6, t3),
                (MatrixKind::C, 3, 9, t4),
                (MatrixKind::C, 6, 3, t3),
                (MatrixKind::C, 7, 2, t2),
                (MatrixKind::C, 7, 7, t1),
                (MatrixKind::C, 9, 3, t4),
                (MatrixKind::C, 10, 2, t2),
                (MatrixKind::C, 10, 10, t1),
            ],
        );
    }
}
pub use part_d_c_cb_z::d_c_cb_z;
#[allow(non_snake_case)]
mod part_d_c_cb_y {
    use super::*;
    /// The entries of ∂/∂c_cb_y that depend on the parameters, at `p`.
    pub fn d_c_cb_y(p: &[f64], d: &mut Derivatives) {
        let t0 = 4.0 * p[29];
        let t1 = -(2.0 * p[29]);
        let t2 = 2.0 * p[32];
        let t3 = -t2;
        d.set(
            &[
                (MatrixKind::C, 0, 2, t0),
                (MatrixKind::C, 2, 0, t0),
                (MatrixKind::C, 2, 2, 4.0 * f64::powi(p[29], 2)),
                (MatrixKind::C, 2, 5, t1),
                (MatrixKind::C, 2, 8, t1),
                (MatrixKind::C, 4, 4, 4.0 * f64::powi(p[32], 2)),
                (MatrixKind::C, 4, 5, t3),
                (MatrixKind::C, 4, 8, t2),
                (MatrixKind::C, 5, 2, t1),
                (MatrixKind::C, 5, 4, t3),
                (MatrixKind::C, 8, 2, t1),
                (MatrixKind::C, 8, 4, t2),
            ],
        );
    }
}
pub use part_d_c_cb_y::d_c_cb_y;
#[allow(non_snake_case)]
mod part_d_k_bbf_z {
    use super::*;
    /// The entries of ∂/∂k_bbf_z that depend on the parameters, at `p`.
    pub fn d_k_bbf_z(p: &[f64], d: &mut Derivatives) {
        let t0 = f64::powi(p[27], 2);
        let t1 = 4.0 * t0;
        let t2 = -t1;
        d.set(
            &[
                (MatrixKind::K, 7, 7, t1),
                (MatrixKind::K, 7, 13, t2),
                (MatrixKind::K, 10, 10, t1),
                (MatrixKind::K, 10, 18, t2),
                (MatrixKind::K, 13, 7, t2),
                (MatrixKind::K, 13, 13, t1),
                (MatrixKind::K, 18, 10, t2),
                (MatrixKind::K, 18, 18, t1),
            ],
        );
    }
}
pub use part_d_k_bbf_z::d_k_bbf_z;
#[allow(non_snake_case)]
mod part_d_k_bbf_y {
    use super::*;
    /// The entries of ∂/∂k_bbf_y that depend on the parameters, at `p`.
    pub fn d_k_bbf_y(p: &[f64], d: &mut Derivatives) {
        let t0 = f64::powi(p[27], 2);
        let t1 = 2.0 * t0;
        let t2 = -t1;
        let t3 = 2.0 * p[30];
        let t4 = -t3;
        let t5 = f64::powi(p[30], 2);
        let t6 = 2.0 * t5;
        d.set(
            &[
                (MatrixKind::K, 4, 4, 4.0 * t0),
                (MatrixKind::K, 4, 15, t2),
                (MatrixKind::K, 4, 20, t2),
                (MatrixKind::K, 5, 13, t3),
                (MatrixKind::K, 8, 18, t3),
                (MatrixKind::K, 11, 13, t4),
                (MatrixKind::K, 13, 5, t3),
                (MatrixKind::K, 13, 11, t4),
                (MatrixKind::K, 13, 13, t6),
                (MatrixKind::K, 15, 4, t2),
                (MatrixKind::K, 15, 15, t1),
                (MatrixKind::K, 16, 18, t4),
                (MatrixKind::K, 18, 8, t3),
                (MatrixKind::K, 18, 16, t4),
                (MatrixKind::K, 18, 18, t6),
                (MatrixKind::K, 20, 4, t2),
                (MatrixKind::K, 20, 20, t1),
            ],
        );
    }
}
pub use part_d_k_bbf_y::d_k_bbf_y;
#[allow(non_snake_case)]
mod part_d_c_bbf_z {
    use super::*;
    /// The entries of ∂/∂c_bbf_z that depend on the parameters, at `p`.
    pub fn d_c_bbf_z(p: &[f64], d: &mut Derivatives) {
        let t0 = f64::powi(p[27], 2);
        let t1 = 2.0 * t0;
        let t2 = -t1;
        d.set(
            &[
                (MatrixKind::C, 7, 7, t1),
                (MatrixKind::C, 7, 13, t2),
                (MatrixKind::C, 10, 10, t1),
                (MatrixKind::C, 10, 18, t2),
                (MatrixKind::C, 13, 7, t2),
                (MatrixKind::C, 13, 13, t1),
                (MatrixKind::C, 18, 10, t2),
                (MatrixKind::C, 18, 18, t1),
            ],
        );
    }
}
pub use part_d_c_bbf_z::d_c_bbf_z;
#[allow(non_snake_case)]
mod part_d_c_bbf_y {
    use super::*;
    /// The entries of ∂/∂c_bbf_y that depend on the parameters, at `p`.
    pub fn d_c_bbf_y(p: &[f64], d: &mut Derivatives) {
        let t0 = 2.0 * p[30];
        let t1 = -t0;
        let t2 = f64::powi(p[30], 2);
        let t3 = 2.0 * t2;
        d.set(
            &[
                (MatrixKind::C, 5, 13, t0),
                (MatrixKind::C, 8, 18, t0),
                (MatrixKind::C, 11, 13, t1),
                (MatrixKind::C, 13, 5, t0),
                (MatrixKind::C, 13, 11, t1),
                (MatrixKind::C, 13, 13, t3),
                (MatrixKind::C, 16, 18, t1),
                (MatrixKind::C, 18, 8, t0),
                (MatrixKind::C, 18, 16, t1),
                (MatrixKind::C, 18, 18, t3),
            ],
        );
    }
}
pub use part_d_c_bbf_y::d_c_bbf_y;
#[allow(non_snake_case)]
mod part_d_k_bfwa_z {
    use super::*;
    /// The entries of ∂/∂k_bfwa_z that depend on the parameters, at `p`.
    pub fn d_k_bfwa_z(p: &[f64], d: &mut Derivatives) {
        let t0 = f64::powi(p[28], 2);
        let t1 = 8.0 * t0;
        let t2 = 4.0 * t0;
        let t3 = -t2;
        let t4 = f64::powi(p[33], 2);
        let t5 = 8.0 * t4;
        let t6 = f64::powi(p[34], 2);
        let t7 = 8.0 * t6;
        let t8 = t5 + t7;
        let t9 = 4.0 * p[33];
        let t10 = -t9;
        d.set(
            &[
                (MatrixKind::K, 13, 13, t1),
                (MatrixKind::K, 13, 23, t3),
                (MatrixKind::K, 13, 27, t3),
                (MatrixKind::K, 14, 14, t8),
                (MatrixKind::K, 14, 22, t9),
                (MatrixKind::K, 14, 26, t10),
                (MatrixKind::K, 18, 18, t1),
                (MatrixKind::K, 18, 31, t3),
                (MatrixKind::K, 18, 35, t3),
                (MatrixKind::K, 19, 19, t8),
                (MatrixKind::K, 19, 30, t9),
                (MatrixKind::K, 19, 34, t10),
                (MatrixKind::K, 22, 14, t9),
                (MatrixKind::K, 23, 13, t3),
                (MatrixKind::K, 23, 23, t2),
                (MatrixKind::K, 26, 14, t10),
                (MatrixKind::K, 27, 13, t3),
                (MatrixKind::K, 27, 27, t2),
                (MatrixKind::K, 30, 19, t9),
                (MatrixKind::K, 31, 18, t3),
                (MatrixKind::K, 31, 31, t2),
                (MatrixKind::K, 34, 19, t10),
                (MatrixKind::K, 35, 18, t3),
                (MatrixKind::K, 35, 35, t2),
            ],
        );
    }
}
pub use part_d_k_bfwa_z::d_k_bfwa_z;
#[allow(non_snake_case)]
mod part_d_k_bfwa_y {
    use super::*;
    /// The entries of ∂/∂k_bfwa_y that depend on the parameters, at `p`.
    pub fn d_k_bfwa_y(p: &[f64], d: &mut Derivatives) {
        let t0 = 4.0 * p[31];
        let t1 = f64::powi(p[31], 2);
        let t2 = 4.0 * t1;
        let t3 = -(2.0 * p[31]);
        let t4 = f64::powi(p[28], 2);
        let t5 = 4.0 * t4;
        let t6 = f64::powi(p[33], 2);
        let t7 = 4.0 * t6;
        let t8 = t5 + t7;
        let t9 = 2.0 * p[33];
        let t10 = -t9;
        let t11 = 2.0 * t4;
        let t12 = -t11;
        d.set(
            &[
                (MatrixKind::K, 11, 13, t0),
                (MatrixKind::K, 13, 11, t0),
                (MatrixKind::K, 13, 13, t2),
                (MatrixKind::K, 13, 21, t3),
                (MatrixKind::K, 13, 25, t3),
                (MatrixKind::K, 15, 15, t8),
                (MatrixKind::K, 15, 21, t10),
                (MatrixKind::K, 15, 24, t12),
                (MatrixKind::K, 15, 25, t9),
                (MatrixKind::K, 15, 28, t12),
                (MatrixKind::K, 16, 18, t0),
                (MatrixKind::K, 18, 16, t0),
                (MatrixKind::K, 18, 18, t2),
                (MatrixKind::K, 18, 29, t3),
                (MatrixKind::K, 18, 33, t3),
                (MatrixKind::K, 20, 20, t8),
                (MatrixKind::K, 20, 29, t10),
                (MatrixKind::K, 20, 32, t12),
                (MatrixKind::K, 20, 33, t9),
                (MatrixKind::K, 20, 36, t12),
                (MatrixKind::K, 21, 13, t3),
                (MatrixKind::K, 21, 15, t10),
                (MatrixKind::K, 24, 15, t12),
                (MatrixKind::K, 24, 24, t11),
                (MatrixKind::K, 25, 13, t3),
                (MatrixKind::K, 25, 15, t9),
                (MatrixKind::K, 28, 15, t12),
                (MatrixKind::K, 28, 28, t11),
                (MatrixKind::K, 29, 18, t3),
                (MatrixKind::K, 29, 20, t10),
                (MatrixKind::K, 32, 20, t12),
                (MatrixKind::K, 32, 32, t11),
                (MatrixKind::K, 33, 18, t3),
                (MatrixKind::K, 33, 20, t9),
                (MatrixKind::K, 36, 20, t12),
                (MatrixKind::K, 36, 36, t11),
            ],
        );
    }
}
pub use part_d_k_bfwa_y::d_k_bfwa_y;
#[allow(non_snake_case)]
mod part_d_c_bfwa_z {
    use super::*;
    /// The entries of ∂/∂c_bfwa_z that depend on the parameters, at `p`.
    pub fn d_c_bfwa_z(p: &[f64], d: &mut Derivatives) {
        let t0 = f64::powi(p[28], 2);
        let t1 = 8.0 * t0;
        let t2 = 4.0 * t0;
        let t3 = -t2;
        let t4 = f64::powi(p[33], 2);
        let t5 = 8.0 * t4;
        let t6 = f64::powi(p[34], 2);
        let t7 = 8.0 * t6;
        let t8 = t5 + t7;
        let t9 = 4.0 * p[33];
        let t10 = -t9;
        d.set(
            &[
                (MatrixKind::C, 13, 13, t1),
                (MatrixKind::C, 13, 23, t3),
                (MatrixKind::C, 13, 27, t3),
                (MatrixKind::C, 14, 14, t8),
                (MatrixKind::C, 14, 22, t9),
                (MatrixKind::C, 14, 26, t10),
                (MatrixKind::C, 18, 18, t1),
                (MatrixKind::C, 18, 31, t3),
                (MatrixKind::C, 18, 35, t3),
                (MatrixKind::C, 19, 19, t8),
                (MatrixKind::C, 19, 30, t9),
                (MatrixKind::C, 19, 34, t10),
                (MatrixKind::C, 22, 14, t9),
                (MatrixKind::C, 23, 13, t3),
                (MatrixKind::C, 23, 23, t2),
                (MatrixKind::C, 26, 14, t10),
                (MatrixKind::C, 27, 13, t3),
                (MatrixKind::C, 27, 27, t2),
                (MatrixKind::C, 30, 19, t9),
                (MatrixKind::C, 31, 18, t3),
                (MatrixKind::C, 31, 31, t2),
                (MatrixKind::C, 34, 19, t10),
                (MatrixKind::C, 35, 18, t3),
                (MatrixKind::C, 35, 35, t2),
            ],
        );
    }
}
pub use part_d_c_bfwa_z::d_c_bfwa_z;
#[allow(non_snake_case)]
mod part_d_c_bfwa_y {
    use super::*;
    /// The entries of ∂/∂c_bfwa_y that depend on the parameters, at `p`.
    pub fn d_c_bfwa_y(p: &[f64], d: &mut Derivatives) {
        let t0 = 4.0 * p[31];
        let t1 = f64::powi(p[31], 2);
        let t2 = 4.0 * t1;
        let t3 = -(2.0 * p[31]);
        let t4 = f64::powi(p[33], 2);
        let t5 = 4.0 * t4;
        let t6 = 2.0 * p[33];
        let t7 = -t6;
        d.set(
            &[
                (MatrixKind::C, 11, 13, t0),
                (MatrixKind::C, 13, 11, t0),
                (MatrixKind::C, 13, 13, t2),
                (MatrixKind::C, 13, 21, t3),
                (MatrixKind::C, 13, 25, t3),
                (MatrixKind::C, 15, 15, t5),
                (MatrixKind::C, 15, 21, t7),
                (MatrixKind::C, 15, 25, t6),
                (MatrixKind::C, 16, 18, t0),
                (MatrixKind::C, 18, 16, t0),
                (MatrixKind::C, 18, 18, t2),
                (MatrixKind::C, 18, 29, t3),
                (MatrixKind::C, 18, 33, t3),
                (MatrixKind::C, 20, 20, t5),
                (MatrixKind::C, 20, 29, t7),
                (MatrixKind::C, 20, 33, t6),
                (MatrixKind::C, 21, 13, t3),
                (MatrixKind::C, 21, 15, t7),
                (MatrixKind::C, 25, 13, t3),
                (MatrixKind::C, 25, 15, t6),
                (MatrixKind::C, 29, 18, t3),
                (MatrixKind::C, 29, 20, t7),
                (MatrixKind::C, 33, 18, t3),
                (MatrixKind::C, 33, 20, t6),
            ],
        );
    }
}
pub use part_d_c_bfwa_y::d_c_bfwa_y;
#[allow(non_snake_case)]
mod part_d_t_c {
    use super::*;
    /// The entries of ∂/∂t_c that depend on the parameters, at `p`.
    pub fn d_t_c(p: &[f64], d: &mut Derivatives) {
        let t0 = 4.0 * p[16] * p[26];
        let t1 = -t0;
        let t2 = 4.0 * p[14] * p[26];
        let t3 = -t2;
        d.set(
            &[
                (MatrixKind::C, 2, 2, 8.0 * p[16] * p[26]),
                (MatrixKind::C, 2, 7, t1),
                (MatrixKind::C, 2, 10, t1),
                (MatrixKind::C, 7, 2, t1),
                (MatrixKind::C, 7, 7, t0),
                (MatrixKind::C, 10, 2, t1),
                (MatrixKind::C, 10, 10, t0),
                (MatrixKind::K, 2, 2, 8.0 * p[14] * p[26]),
                (MatrixKind::K, 2, 7, t3),
                (MatrixKind::K, 2, 10, t3),
                (MatrixKind::K, 7, 2, t3),
                (MatrixKind::K, 7, 7, t2),
                (MatrixKind::K, 10, 2, t3),
                (MatrixKind::K, 10, 10, t2),
            ],
        );
    }
}
pub use part_d_t_c::d_t_c;
#[allow(non_snake_case)]
mod part_d_t_b {
    use super::*;
    /// The entries of ∂/∂t_b that depend on the parameters, at `p`.
    pub fn d_t_b(p: &[f64], d: &mut Derivatives) {
        let t0 = 4.0 * p[20] * p[27];
        let t1 = -t0;
        let t2 = 4.0 * p[19] * p[27];
        let t3 = -t2;
        let t4 = 8.0 * p[18] * p[27];
        let t5 = -t4;
        d.set(
            &[
                (MatrixKind::C, 7, 7, t0),
                (MatrixKind::C, 7, 13, t1),
                (MatrixKind::C, 10, 10, t0),
                (MatrixKind::C, 10, 18, t1),
                (MatrixKind::C, 13, 7, t1),
                (MatrixKind::C, 13, 13, t0),
                (MatrixKind::C, 18, 10, t1),
                (MatrixKind::C, 18, 18, t0),
                (MatrixKind::K, 4, 4, 8.0 * p[19] * p[27]),
                (MatrixKind::K, 4, 15, t3),
                (MatrixKind::K, 4, 20, t3),
                (MatrixKind::K, 7, 7, t4),
                (MatrixKind::K, 7, 13, t5),
                (MatrixKind::K, 10, 10, t4),
                (MatrixKind::K, 10, 18, t5),
                (MatrixKind::K, 13, 7, t5),
                (MatrixKind::K, 13, 13, t4),
                (MatrixKind::K, 15, 4, t3),
                (MatrixKind::K, 15, 15, t2),
                (MatrixKind::K, 18, 10, t5),
                (MatrixKind::K, 18, 18, t4),
                (MatrixKind::K, 20, 4, t3),
                (MatrixKind::K, 20, 20, t2),
            ],
        );
    }
}
pub use part_d_t_b::d_t_b;
#[allow(non_snake_case)]
mod part_d_t_w {
    use super::*;
    /// The entries of ∂/∂t_w that depend on the parameters, at `p`.
    pub fn d_t_w(p: &[f64], d: &mut Derivatives) {
        let t0 = 16.0 * p[24] * p[28];
        let t1 = 8.0 * p[24] * p[28];
        let t2 = -t1;
        let t3 = 16.0 * p[22] * p[28];
        let t4 = 8.0 * p[22] * p[28];
        let t5 = -t4;
        let t6 = 8.0 * p[23] * p[28];
        let t7 = 4.0 * p[23] * p[28];
        let t8 = -t7;
        d.set(
            &[
                (MatrixKind::C, 13, 13, t0),
                (MatrixKind::C, 13, 23, t2),
                (MatrixKind::C, 13, 27, t2),
                (MatrixKind::C, 18, 18, t0),
                (MatrixKind::C, 18, 31, t2),
                (MatrixKind::C, 18, 35, t2),
                (MatrixKind::C, 23, 13, t2),
                (MatrixKind::C, 23, 23, t1),
                (MatrixKind::C, 27, 13, t2),
                (MatrixKind::C, 27, 27, t1),
                (MatrixKind::C, 31, 18, t2),
                (MatrixKind::C, 31, 31, t1),
                (MatrixKind::C, 35, 18, t2),
                (MatrixKind::C, 35, 35, t1),
                (MatrixKind::K, 13, 13, t3),
                (MatrixKind::K, 13, 23, t5),
                (MatrixKind::K, 13, 27, t5),
                (MatrixKind::K, 15, 15, t6),
                (MatrixKind::K, 15, 24, t8),
                (MatrixKind::K, 15, 28, t8),
                (MatrixKind::K, 18, 18, t3),
                (MatrixKind::K, 18, 31, t5),
                (MatrixKind::K, 18, 35, t5),
                (MatrixKind::K, 20, 20, t6),
                (MatrixKind::K, 20, 32, t8),
                (MatrixKind::K, 20, 36, t8),
                (MatrixKind::K, 23, 13, t5),
                (MatrixKind::K, 23, 23, t4),
                (MatrixKind::K, 24, 15, t8),
                (MatrixKind::K, 24, 24, t7),
                (MatrixKind::K, 27, 13, t5),
                (MatrixKind::K, 27, 27, t4),
                (MatrixKind::K, 28, 15, t8),
                (MatrixKind::K, 28, 28, t7),
                (MatrixKind::K, 31, 18, t5),
                (MatrixKind::K, 31, 31, t4),
                (MatrixKind::K, 32, 20, t8),
                (MatrixKind::K, 32, 32, t7),
                (MatrixKind::K, 35, 18, t5),
                (MatrixKind::K, 35, 35, t4),
                (MatrixKind::K, 36, 20, t8),
                (MatrixKind::K, 36, 36, t7),
            ],
        );
    }
}
pub use part_d_t_w::d_t_w;
#[allow(non_snake_case)]
mod part_d_z12 {
    use super::*;
    /// The entries of ∂/∂z12 that depend on the parameters, at `p`.
    pub fn d_z12(p: &[f64], d: &mut Derivatives) {
        let t0 = 4.0 * p[17];
        let t1 = -(2.0 * p[17]);
        let t2 = 4.0 * p[15];
        let t3 = -(2.0 * p[15]);
        d.set(
            &[
                (MatrixKind::C, 0, 2, t0),
                (MatrixKind::C, 2, 0, t0),
                (MatrixKind::C, 2, 2, 8.0 * p[17] * p[29]),
                (MatrixKind::C, 2, 5, t1),
                (MatrixKind::C, 2, 8, t1),
                (MatrixKind::C, 5, 2, t1),
                (MatrixKind::C, 8, 2, t1),
                (MatrixKind::K, 0, 2, t2),
                (MatrixKind::K, 2, 0, t2),
                (MatrixKind::K, 2, 2, 8.0 * p[15] * p[29]),
                (MatrixKind::K, 2, 5, t3),
                (MatrixKind::K, 2, 8, t3),
                (MatrixKind::K, 5, 2, t3),
                (MatrixKind::K, 8, 2, t3),
            ],
        );
    }
}
pub use part_d_z12::d_z12;
#[allow(non_snake_case)]
mod part_d_z24 {
    use super::*;
    /// The entries of ∂/∂z24 that depend on the parameters, at `p`.
    pub fn d_z24(p: &[f64], d: &mut Derivatives) {
        let t0 = 2.0 * p[21];
        let t1 = -t0;
        let t2 = 4.0 * p[21] * p[30];
        let t3 = 2.0 * p[19];
        let t4 = -t3;
        let t5 = 4.0 * p[19] * p[30];
        d.set(
            &[
                (MatrixKind::C, 5, 13, t0),
                (MatrixKind::C, 8, 18, t0),
                (MatrixKind::C, 11, 13, t1),
                (MatrixKind::C, 13, 5, t0),
                (MatrixKind::C, 13, 11, t1),
                (MatrixKind::C, 13, 13, t2),
                (MatrixKind::C, 16, 18, t1),
                (MatrixKind::C, 18, 8, t0),
                (MatrixKind::C, 18, 16, t1),
                (MatrixKind::C, 18, 18, t2),
                (MatrixKind::K, 5, 13, t3),
                (MatrixKind::K, 8, 18, t3),
                (MatrixKind::K, 11, 13, t4),
                (MatrixKind::K, 13, 5, t3),
                (MatrixKind::K, 13, 11, t4),
                (MatrixKind::K, 13, 13, t5),
                (MatrixKind::K, 16, 18, t4),
                (MatrixKind::K, 18, 8, t3),
                (MatrixKind::K, 18, 16, t4),
                (MatrixKind::K, 18, 18, t5),
            ],
        );
    }
}
pub use part_d_z24::d_z24;
#[allow(non_snake_case)]
mod part_d_z46 {
    use super::*;
    /// The entries of ∂/∂z46 that depend on the parameters, at `p`.
    pub fn d_z46(p: &[f64], d: &mut Derivatives) {
        let t0 = 4.0 * p[25];
        let t1 = 8.0 * p[25] * p[31];
        let t2 = -(2.0 * p[25]);
        let t3 = 4.0 * p[23];
        let t4 = 8.0 * p[23] * p[31];
        let t5 = -(2.0 * p[23]);
        d.set(
            &[
                (MatrixKind::C, 11, 13, t0),
                (MatrixKind::C, 13, 11, t0),
                (MatrixKind::C, 13, 13, t1),
                (MatrixKind::C, 13, 21, t2),
                (MatrixKind::C, 13, 25, t2),
                (MatrixKind::C, 16, 18, t0),
                (MatrixKind::C, 18, 16, t0),
                (MatrixKind::C, 18, 18, t1),
                (MatrixKind::C, 18, 29, t2),
                (MatrixKind::C, 18, 33, t2),
                (MatrixKind::C, 21, 13, t2),
                (MatrixKind::C, 25, 13, t2),
                (MatrixKind::C, 29, 18, t2),
                (MatrixKind::C, 33, 18, t2),
                (MatrixKind::K, 11, 13, t3),
                (MatrixKind::K, 13, 11, t3),
                (MatrixKind::K, 13, 13, t4),
                (MatrixKind::K, 13, 21, t5),
                (MatrixKind::K, 13, 25, t5),
                (MatrixKind::K, 16, 18, t3),
                (MatrixKind::K, 18, 16, t3),
                (MatrixKind::K, 18, 18, t4),
                (MatrixKind::K, 18, 29, t5),
                (MatrixKind::K, 18, 33, t5),
                (MatrixKind::K, 21, 13, t5),
                (MatrixKind::K, 25, 13, t5),
                (MatrixKind::K, 29, 18, t5),
                (MatrixKind::K, 33, 18, t5),
            ],
        );
    }
}
pub use part_d_z46::d_z46;
#[allow(non_snake_case)]
mod part_d_x12 {
    use super::*;
    /// The entries of ∂/∂x12 that depend on the parameters, at `p`.
    pub fn d_x12(p: &[f64], d: &mut Derivatives) {
        let t0 = 2.0 * p[16];
        let t1 = -t0;
        let t2 = 2.0 * p[17];
        let t3 = -t2;
        let t4 = 2.0 * p[14];
        let t5 = -t4;
        let t6 = 2.0 * p[15];
        let t7 = -t6;
        d.set(
            &[
                (MatrixKind::C, 3, 3, 8.0 * p[16] * p[32]),
                (MatrixKind::C, 3, 6, t0),
                (MatrixKind::C, 3, 9, t1),
                (MatrixKind::C, 4, 4, 8.0 * p[17] * p[32]),
                (MatrixKind::C, 4, 5, t3),
                (MatrixKind::C, 4, 8, t2),
                (MatrixKind::C, 5, 4, t3),
                (MatrixKind::C, 6, 3, t0),
                (MatrixKind::C, 8, 4, t2),
                (MatrixKind::C, 9, 3, t1),
                (MatrixKind::K, 3, 3, 8.0 * p[14] * p[32]),
                (MatrixKind::K, 3, 6, t4),
                (MatrixKind::K, 3, 9, t5),
                (MatrixKind::K, 4, 4, 8.0 * p[15] * p[32]),
                (MatrixKind::K, 4, 5, t7),
                (MatrixKind::K, 4, 8, t6),
                (MatrixKind::K, 5, 4, t7),
                (MatrixKind::K, 6, 3, t4),
                (MatrixKind::K, 8, 4, t6),
                (MatrixKind::K, 9, 3, t5),
            ],
        );
    }
}
pub use part_d_x12::d_x12;
#[allow(non_snake_case)]
mod part_d_x46 {
    use super::*;
    /// The entries of ∂/∂x46 that depend on the parameters, at `p`.
    pub fn d_x46(p: &[f64], d: &mut Derivatives) {
        let t0 = 16.0 * p[24] * p[33];
        let t1 = 4.0 * p[24];
        let t2 = -t1;
        let t3 = 8.0 * p[25] * p[33];
        let t4 = 2.0 * p[25];
        let t5 = -t4;
        let t6 = 16.0 * p[22] * p[33];
        let t7 = 4.0 * p[22];
        let t8 = -t7;
        let t9 = 8.0 * p[23] * p[33];
        let t10 = 2.0 * p[23];
        let t11 = -t10;
        d.set(
            &[
                (MatrixKind::C, 14, 14, t0),
                (MatrixKind::C, 14, 22, t1),
                (MatrixKind::C, 14, 26, t2),
                (MatrixKind::C, 15, 15, t3),
                (MatrixKind::C, 15, 21, t5),
                (MatrixKind::C, 15, 25, t4),
                (MatrixKind::C, 19, 19, t0),
                (MatrixKind::C, 19, 30, t1),
                (MatrixKind::C, 19, 34, t2),
                (MatrixKind::C, 20, 20, t3),
                (MatrixKind::C, 20, 29, t5),
                (MatrixKind::C, 20, 33, t4),
                (MatrixKind::C, 21, 15, t5),
                (MatrixKind::C, 22, 14, t1),
                (MatrixKind::C, 25, 15, t4),
                (MatrixKind::C, 26, 14, t2),
                (MatrixKind::C, 29, 20, t5),
                (MatrixKind::C, 30, 19, t1),
                (MatrixKind::C, 33, 20, t4),
                (MatrixKind::C, 34, 19, t2),
                (MatrixKind::K, 14, 14, t6),
                (MatrixKind::K, 14, 22, t7),
                (MatrixKind::K, 14, 26, t8),
                (MatrixKind::K, 15, 15, t9),
                (MatrixKind::K, 15, 21, t11),
                (MatrixKind::K, 15, 25, t10),
                (MatrixKind::K, 19, 19, t6),
                (MatrixKind::K, 19, 30, t7),
                (MatrixKind::K, 19, 34, t8),
                (MatrixKind::K, 20, 20, t9),
                (MatrixKind::K, 20, 29, t11),
                (MatrixKind::K, 20, 33, t10),
                (MatrixKind::K, 21, 15, t11),
                (MatrixKind::K, 22, 14, t7),
                (MatrixKind::K, 25, 15, t10),
                (MatrixKind::K, 26, 14, t8),
                (MatrixKind::K, 29, 20, t11),
                (MatrixKind::K, 30, 19, t7),
                (MatrixKind::K, 33, 20, t10),
                (MatrixKind::K, 34, 19, t8),
            ],
        );
    }
}
pub use part_d_x46::d_x46;
#[allow(non_snake_case)]
mod part_d_l_a {
    use super::*;
    /// The entries of ∂/∂l_a that depend on the parameters, at `p`.
    pub fn d_l_a(p: &[f64], d: &mut Derivatives) {
        let t0 = 16.0 * p[24] * p[34];
        let t1 = 16.0 * p[22] * p[34];
        d.set(
            &[
                (MatrixKind::C, 14, 14, t0),
                (MatrixKind::C, 19, 19, t0),
                (MatrixKind::K, 14, 14, t1),
                (MatrixKind::K, 19, 19, t1),
            ],
        );
    }
}
pub use part_d_l_a::d_l_a;
#[allow(non_snake_case)]
mod part_d_a {
    use super::*;
    /// The entries of ∂/∂a that depend on the parameters, at `p`.
    pub fn d_a(p: &[f64], d: &mut Derivatives) {
        let t0 = 1.0 / f64::powi(p[47], 1);
        let t1 = 1.0 / f64::powi(p[48], 1);
        let t2 = 1.0 / f64::powi(p[49], 1);
        let t3 = t0 + t1 + t2;
        let t4 = 4.0 * p[35] / t3;
        let t5 = 4.0 * p[35] * p[40] / p[41];
        let t6 = -p[3] * p[36] * p[43] / f64::powi(p[35], 2)
            - p[1] * p[36] * p[43] / 2.0 / f64::powi(p[35], 2)
            - p[2] * p[36] * p[43] / 2.0 / f64::powi(p[35], 2)
            - p[0] * p[36] * p[43] / 4.0 / f64::powi(p[35], 2);
        let t7 = 1.0 / f64::powi(p[44], 1);
        let t8 = 1.0 / f64::powi(p[45], 1);
        let t9 = 1.0 / f64::powi(p[46], 1);
        let t10 = t7 + t8 + t9;
        let t11 = 4.0 * p[35] / t10;
        let t12 = 2.0 * p[36] * p[40] / p[42];
        let t13 = -p[3] * p[36] * p[43] - p[1] * p[36] * p[43] / 2.0
            - p[2] * p[36] * p[43] / 2.0 - p[0] * p[36] * p[43] / 4.0;
        let t14 = 1.0 / f64::powi(t10, 1);
        let t15 = -t14;
        let t16 = 1.0 / f64::powi(t3, 1);
        let t17 = -t16;
        d.set(
            &[
                (MatrixKind::C, 23, 23, t4),
                (MatrixKind::C, 24, 24, t5),
                (MatrixKind::C, 27, 27, t4),
                (MatrixKind::C, 28, 28, t5),
                (MatrixKind::C, 31, 31, t4),
                (MatrixKind::C, 32, 32, t5),
                (MatrixKind::C, 35, 35, t4),
                (MatrixKind::C, 36, 36, t5),
                (MatrixKind::K, 21, 21, t6),
                (MatrixKind::K, 23, 23, t11),
                (MatrixKind::K, 24, 21, t12),
                (MatrixKind::K, 24, 24, t13),
                (MatrixKind::K, 25, 25, t6),
                (MatrixKind::K, 27, 27, t11),
                (MatrixKind::K, 28, 25, t12),
                (MatrixKind::K, 28, 28, t13),
                (MatrixKind::K, 29, 29, t6),
                (MatrixKind::K, 31, 31, t11),
                (MatrixKind::K, 32, 29, t12),
                (MatrixKind::K, 32, 32, t13),
                (MatrixKind::K, 33, 33, t6),
                (MatrixKind::K, 35, 35, t11),
                (MatrixKind::K, 36, 33, t12),
                (MatrixKind::K, 36, 36, t13),
                (MatrixKind::Ku, 21, 8, t6),
                (MatrixKind::Ku, 23, 0, t14),
                (MatrixKind::Ku, 23, 1, t15),
                (MatrixKind::Ku, 24, 8, t12),
                (MatrixKind::Ku, 25, 9, t6),
                (MatrixKind::Ku, 27, 2, t14),
                (MatrixKind::Ku, 27, 3, t15),
                (MatrixKind::Ku, 28, 9, t12),
                (MatrixKind::Ku, 29, 10, t6),
                (MatrixKind::Ku, 31, 4, t14),
                (MatrixKind::Ku, 31, 5, t15),
                (MatrixKind::Ku, 32, 10, t12),
                (MatrixKind::Ku, 33, 11, t6),
                (MatrixKind::Ku, 35, 6, t14),
                (MatrixKind::Ku, 35, 7, t15),
                (MatrixKind::Ku, 36, 11, t12),
                (MatrixKind::Cu, 23, 0, t16),
                (MatrixKind::Cu, 23, 1, t17),
                (MatrixKind::Cu, 27, 2, t16),
                (MatrixKind::Cu, 27, 3, t17),
                (MatrixKind::Cu, 31, 4, t16),
                (MatrixKind::Cu, 31, 5, t17),
                (MatrixKind::Cu, 35, 6, t16),
                (MatrixKind::Cu, 35, 7, t17),
            ],
        );
    }
}
pub use part_d_a::d_a;
#[allow(non_snake_case)]
mod part_d_conicity {
    use super::*;
    /// The entries of ∂/∂conicity that depend on the parameters, at `p`.
    pub fn d_conicity(p: &[f64], d: &mut Derivatives) {
        let t0 = p[1] * p[43] / 2.0 / p[35];
        let t1 = p[2] * p[43] / 2.0 / p[35];
        let t2 = p[0] * p[43] / 4.0 / p[35];
        let t3 = p[3] * p[43] / p[35];
        let t4 = t0 + t1 + t2 + t3;
        let t5 = 2.0 * p[35] * p[40] / p[42];
        let t6 = -p[3] * p[35] * p[43] - p[1] * p[35] * p[43] / 2.0
            - p[2] * p[35] * p[43] / 2.0 - p[0] * p[35] * p[43] / 4.0;
        d.set(
            &[
                (MatrixKind::K, 21, 21, t4),
                (MatrixKind::K, 24, 21, t5),
                (MatrixKind::K, 24, 24, t6),
                (MatrixKind::K, 25, 25, t4),
                (MatrixKind::K, 28, 25, t5),
                (MatrixKind::K, 28, 28, t6),
                (MatrixKind::K, 29, 29, t4),
                (MatrixKind::K, 32, 29, t5),
                (MatrixKind::K, 32, 32, t6),
                (MatrixKind::K, 33, 33, t4),
                (MatrixKind::K, 36, 33, t5),
                (MatrixKind::K, 36, 36, t6),
                (MatrixKind::Ku, 21, 8, t4),
                (MatrixKind::Ku, 24, 8, t5),
                (MatrixKind::Ku, 25, 9, t4),
                (MatrixKind::Ku, 28, 9, t5),
                (MatrixKind::Ku, 29, 10, t4),
                (MatrixKind::Ku, 32, 10, t5),
                (MatrixKind::Ku, 33, 11, t4),
                (MatrixKind::Ku, 36, 11, t5),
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
        let t0 = 2.0 / p[41];
        d.set(
            &[
                (MatrixKind::C, 21, 21, t0),
                (MatrixKind::C, 25, 25, t0),
                (MatrixKind::C, 29, 29, t0),
                (MatrixKind::C, 33, 33, t0),
                (MatrixKind::Cu, 21, 8, t0),
                (MatrixKind::Cu, 25, 9, t0),
                (MatrixKind::Cu, 29, 10, t0),
                (MatrixKind::Cu, 33, 11, t0),
            ],
        );
    }
}
pub use part_d_f11::d_f11;
#[allow(non_snake_case)]
mod part_d_f12 {
    use super::*;
    /// The entries of ∂/∂f12 that depend on the parameters, at `p`.
    pub fn d_f12(p: &[f64], d: &mut Derivatives) {
        let t0 = 2.0 / p[41];
        let t1 = -t0;
        d.set(
            &[
                (MatrixKind::C, 21, 24, t0),
                (MatrixKind::C, 24, 21, t1),
                (MatrixKind::C, 25, 28, t0),
                (MatrixKind::C, 28, 25, t1),
                (MatrixKind::C, 29, 32, t0),
                (MatrixKind::C, 32, 29, t1),
                (MatrixKind::C, 33, 36, t0),
                (MatrixKind::C, 36, 33, t1),
                (MatrixKind::Cu, 24, 8, t1),
                (MatrixKind::Cu, 28, 9, t1),
                (MatrixKind::Cu, 32, 10, t1),
                (MatrixKind::Cu, 36, 11, t1),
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
        let t0 = 2.0 / p[41];
        d.set(
            &[
                (MatrixKind::C, 24, 24, t0),
                (MatrixKind::C, 28, 28, t0),
                (MatrixKind::C, 32, 32, t0),
                (MatrixKind::C, 36, 36, t0),
            ],
        );
    }
}
pub use part_d_f22::d_f22;
#[allow(non_snake_case)]
mod part_d_f33 {
    use super::*;
    /// The entries of ∂/∂f33 that depend on the parameters, at `p`.
    pub fn d_f33(p: &[f64], d: &mut Derivatives) {
        let t0 = f64::powi(p[35], 2);
        let t1 = 2.0 * t0 / p[41];
        let t2 = 2.0 * p[35] * p[36] / p[42];
        d.set(
            &[
                (MatrixKind::C, 24, 24, t1),
                (MatrixKind::C, 28, 28, t1),
                (MatrixKind::C, 32, 32, t1),
                (MatrixKind::C, 36, 36, t1),
                (MatrixKind::K, 24, 21, t2),
                (MatrixKind::K, 28, 25, t2),
                (MatrixKind::K, 32, 29, t2),
                (MatrixKind::K, 36, 33, t2),
                (MatrixKind::Ku, 24, 8, t2),
                (MatrixKind::Ku, 28, 9, t2),
                (MatrixKind::Ku, 32, 10, t2),
                (MatrixKind::Ku, 36, 11, t2),
            ],
        );
    }
}
pub use part_d_f33::d_f33;
#[allow(non_snake_case)]
mod part_d_speed {
    use super::*;
    /// The entries of ∂/∂speed that depend on the parameters, at `p`.
    pub fn d_speed(p: &[f64], d: &mut Derivatives) {
        let t0 = -(2.0 * p[37] / f64::powi(p[41], 2));
        let t1 = 2.0 * p[38] / f64::powi(p[41], 2);
        let t2 = -t1;
        let t3 = p[12] / p[42];
        let t4 = -t3;
        let t5 = f64::powi(p[35], 2);
        let t6 = -2.0 * p[39] / f64::powi(p[41], 2)
            - 2.0 * p[40] * t5 / f64::powi(p[41], 2);
        d.set(
            &[
                (MatrixKind::C, 21, 21, t0),
                (MatrixKind::C, 21, 24, t2),
                (MatrixKind::C, 23, 24, t4),
                (MatrixKind::C, 24, 21, t1),
                (MatrixKind::C, 24, 23, t3),
                (MatrixKind::C, 24, 24, t6),
                (MatrixKind::C, 25, 25, t0),
                (MatrixKind::C, 25, 28, t2),
                (MatrixKind::C, 27, 28, t4),
                (MatrixKind::C, 28, 25, t1),
                (MatrixKind::C, 28, 27, t3),
                (MatrixKind::C, 28, 28, t6),
                (MatrixKind::C, 29, 29, t0),
                (MatrixKind::C, 29, 32, t2),
                (MatrixKind::C, 31, 32, t4),
                (MatrixKind::C, 32, 29, t1),
                (MatrixKind::C, 32, 31, t3),
                (MatrixKind::C, 32, 32, t6),
                (MatrixKind::C, 33, 33, t0),
                (MatrixKind::C, 33, 36, t2),
                (MatrixKind::C, 35, 36, t4),
                (MatrixKind::C, 36, 33, t1),
                (MatrixKind::C, 36, 35, t3),
                (MatrixKind::C, 36, 36, t6),
                (MatrixKind::Cu, 21, 8, t0),
                (MatrixKind::Cu, 24, 8, t1),
                (MatrixKind::Cu, 25, 9, t0),
                (MatrixKind::Cu, 28, 9, t1),
                (MatrixKind::Cu, 29, 10, t0),
                (MatrixKind::Cu, 32, 10, t1),
                (MatrixKind::Cu, 33, 11, t0),
                (MatrixKind::Cu, 36, 11, t1),
            ],
        );
    }
}
pub use part_d_speed::d_speed;
#[allow(non_snake_case)]
mod part_d_r0 {
    use super::*;
    /// The entries of ∂/∂r0 that depend on the parameters, at `p`.
    pub fn d_r0(p: &[f64], d: &mut Derivatives) {
        let t0 = p[12] * p[41] / f64::powi(p[42], 2);
        let t1 = -t0;
        let t2 = -(2.0 * p[35] * p[36] * p[40] / f64::powi(p[42], 2));
        d.set(
            &[
                (MatrixKind::C, 23, 24, t0),
                (MatrixKind::C, 24, 23, t1),
                (MatrixKind::C, 27, 28, t0),
                (MatrixKind::C, 28, 27, t1),
                (MatrixKind::C, 31, 32, t0),
                (MatrixKind::C, 32, 31, t1),
                (MatrixKind::C, 35, 36, t0),
                (MatrixKind::C, 36, 35, t1),
                (MatrixKind::K, 24, 21, t2),
                (MatrixKind::K, 28, 25, t2),
                (MatrixKind::K, 32, 29, t2),
                (MatrixKind::K, 36, 33, t2),
                (MatrixKind::Ku, 24, 8, t2),
                (MatrixKind::Ku, 28, 9, t2),
                (MatrixKind::Ku, 32, 10, t2),
                (MatrixKind::Ku, 36, 11, t2),
            ],
        );
    }
}
pub use part_d_r0::d_r0;
#[allow(non_snake_case)]
mod part_d_g {
    use super::*;
    /// The entries of ∂/∂g that depend on the parameters, at `p`.
    pub fn d_g(p: &[f64], d: &mut Derivatives) {
        let t0 = p[1] * p[36] / 2.0 / p[35];
        let t1 = p[2] * p[36] / 2.0 / p[35];
        let t2 = p[0] * p[36] / 4.0 / p[35];
        let t3 = p[3] * p[36] / p[35];
        let t4 = t0 + t1 + t2 + t3;
        let t5 = -p[3] * p[35] * p[36] - p[1] * p[35] * p[36] / 2.0
            - p[2] * p[35] * p[36] / 2.0 - p[0] * p[35] * p[36] / 4.0;
        d.set(
            &[
                (MatrixKind::K, 21, 21, t4),
                (MatrixKind::K, 24, 24, t5),
                (MatrixKind::K, 25, 25, t4),
                (MatrixKind::K, 28, 28, t5),
                (MatrixKind::K, 29, 29, t4),
                (MatrixKind::K, 32, 32, t5),
                (MatrixKind::K, 33, 33, t4),
                (MatrixKind::K, 36, 36, t5),
                (MatrixKind::Ku, 21, 8, t4),
                (MatrixKind::Ku, 25, 9, t4),
                (MatrixKind::Ku, 29, 10, t4),
                (MatrixKind::Ku, 33, 11, t4),
            ],
        );
    }
}
pub use part_d_g::d_g;
#[allow(non_snake_case)]
mod part_d_k_pad {
    use super::*;
    /// The entries of ∂/∂k_pad that depend on the parameters, at `p`.
    pub fn d_k_pad(p: &[f64], d: &mut Derivatives) {
        let t0 = 2.0 / p[44] / p[45];
        let t1 = 2.0 / p[44] / p[46];
        let t2 = 2.0 / p[45] / p[46];
        let t3 = 1.0 / f64::powi(p[44], 2);
        let t4 = 1.0 / f64::powi(p[45], 2);
        let t5 = 1.0 / f64::powi(p[46], 2);
        let t6 = t0 + t1 + t2 + t3 + t4 + t5;
        let t7 = 2.0 / f64::powi(p[44], 2) / t6;
        let t8 = f64::powi(p[35], 2);
        let t9 = 2.0 * t8 / f64::powi(p[44], 2) / t6;
        let t10 = 1.0 / f64::powi(p[44], 2) / t6;
        let t11 = p[35] / f64::powi(p[44], 2) / t6;
        let t12 = -t11;
        d.set(
            &[
                (MatrixKind::K, 22, 22, t7),
                (MatrixKind::K, 23, 23, t9),
                (MatrixKind::K, 26, 26, t7),
                (MatrixKind::K, 27, 27, t9),
                (MatrixKind::K, 30, 30, t7),
                (MatrixKind::K, 31, 31, t9),
                (MatrixKind::K, 34, 34, t7),
                (MatrixKind::K, 35, 35, t9),
                (MatrixKind::Ku, 22, 0, t10),
                (MatrixKind::Ku, 22, 1, t10),
                (MatrixKind::Ku, 23, 0, t11),
                (MatrixKind::Ku, 23, 1, t12),
                (MatrixKind::Ku, 26, 2, t10),
                (MatrixKind::Ku, 26, 3, t10),
                (MatrixKind::Ku, 27, 2, t11),
                (MatrixKind::Ku, 27, 3, t12),
                (MatrixKind::Ku, 30, 4, t10),
                (MatrixKind::Ku, 30, 5, t10),
                (MatrixKind::Ku, 31, 4, t11),
                (MatrixKind::Ku, 31, 5, t12),
                (MatrixKind::Ku, 34, 6, t10),
                (MatrixKind::Ku, 34, 7, t10),
                (MatrixKind::Ku, 35, 6, t11),
                (MatrixKind::Ku, 35, 7, t12),
            ],
        );
    }
}
pub use part_d_k_pad::d_k_pad;
#[allow(non_snake_case)]
mod part_d_k_ballast {
    use super::*;
    /// The entries of ∂/∂k_ballast that depend on the parameters, at `p`.
    pub fn d_k_ballast(p: &[f64], d: &mut Derivatives) {
        let t0 = 2.0 / p[44] / p[45];
        let t1 = 2.0 / p[44] / p[46];
        let t2 = 2.0 / p[45] / p[46];
        let t3 = 1.0 / f64::powi(p[44], 2);
        let t4 = 1.0 / f64::powi(p[45], 2);
        let t5 = 1.0 / f64::powi(p[46], 2);
        let t6 = t0 + t1 + t2 + t3 + t4 + t5;
        let t7 = 2.0 / f64::powi(p[45], 2) / t6;
        let t8 = f64::powi(p[35], 2);
        let t9 = 2.0 * t8 / f64::powi(p[45], 2) / t6;
        let t10 = 1.0 / f64::powi(p[45], 2) / t6;
        let t11 = p[35] / f64::powi(p[45], 2) / t6;
        let t12 = -t11;
        d.set(
            &[
                (MatrixKind::K, 22, 22, t7),
                (MatrixKind::K, 23, 23, t9),
                (MatrixKind::K, 26, 26, t7),
                (MatrixKind::K, 27, 27, t9),
                (MatrixKind::K, 30, 30, t7),
                (MatrixKind::K, 31, 31, t9),
                (MatrixKind::K, 34, 34, t7),
                (MatrixKind::K, 35, 35, t9),
                (MatrixKind::Ku, 22, 0, t10),
                (MatrixKind::Ku, 22, 1, t10),
                (MatrixKind::Ku, 23, 0, t11),
                (MatrixKind::Ku, 23, 1, t12),
                (MatrixKind::Ku, 26, 2, t10),
                (MatrixKind::Ku, 26, 3, t10),
                (MatrixKind::Ku, 27, 2, t11),
                (MatrixKind::Ku, 27, 3, t12),
                (MatrixKind::Ku, 30, 4, t10),
                (MatrixKind::Ku, 30, 5, t10),
                (MatrixKind::Ku, 31, 4, t11),
                (MatrixKind::Ku, 31, 5, t12),
                (MatrixKind::Ku, 34, 6, t10),
                (MatrixKind::Ku, 34, 7, t10),
                (MatrixKind::Ku, 35, 6, t11),
                (MatrixKind::Ku, 35, 7, t12),
            ],
        );
    }
}
pub use part_d_k_ballast::d_k_ballast;
#[allow(non_snake_case)]
mod part_d_k_subgrade {
    use super::*;
    /// The entries of ∂/∂k_subgrade that depend on the parameters, at `p`.
    pub fn d_k_subgrade(p: &[f64], d: &mut Derivatives) {
        let t0 = 2.0 / p[44] / p[45];
        let t1 = 2.0 / p[44] / p[46];
        let t2 = 2.0 / p[45] / p[46];
        let t3 = 1.0 / f64::powi(p[44], 2);
        let t4 = 1.0 / f64::powi(p[45], 2);
        let t5 = 1.0 / f64::powi(p[46], 2);
        let t6 = t0 + t1 + t2 + t3 + t4 + t5;
        let t7 = 2.0 / f64::powi(p[46], 2) / t6;
        let t8 = f64::powi(p[35], 2);
        let t9 = 2.0 * t8 / f64::powi(p[46], 2) / t6;
        let t10 = 1.0 / f64::powi(p[46], 2) / t6;
        let t11 = p[35] / f64::powi(p[46], 2) / t6;
        let t12 = -t11;
        d.set(
            &[
                (MatrixKind::K, 22, 22, t7),
                (MatrixKind::K, 23, 23, t9),
                (MatrixKind::K, 26, 26, t7),
                (MatrixKind::K, 27, 27, t9),
                (MatrixKind::K, 30, 30, t7),
                (MatrixKind::K, 31, 31, t9),
                (MatrixKind::K, 34, 34, t7),
                (MatrixKind::K, 35, 35, t9),
                (MatrixKind::Ku, 22, 0, t10),
                (MatrixKind::Ku, 22, 1, t10),
                (MatrixKind::Ku, 23, 0, t11),
                (MatrixKind::Ku, 23, 1, t12),
                (MatrixKind::Ku, 26, 2, t10),
                (MatrixKind::Ku, 26, 3, t10),
                (MatrixKind::Ku, 27, 2, t11),
                (MatrixKind::Ku, 27, 3, t12),
                (MatrixKind::Ku, 30, 4, t10),
                (MatrixKind::Ku, 30, 5, t10),
                (MatrixKind::Ku, 31, 4, t11),
                (MatrixKind::Ku, 31, 5, t12),
                (MatrixKind::Ku, 34, 6, t10),
                (MatrixKind::Ku, 34, 7, t10),
                (MatrixKind::Ku, 35, 6, t11),
                (MatrixKind::Ku, 35, 7, t12),
            ],
        );
    }
}
pub use part_d_k_subgrade::d_k_subgrade;
#[allow(non_snake_case)]
mod part_d_c_pad {
    use super::*;
    /// The entries of ∂/∂c_pad that depend on the parameters, at `p`.
    pub fn d_c_pad(p: &[f64], d: &mut Derivatives) {
        let t0 = 2.0 / p[47] / p[48];
        let t1 = 2.0 / p[47] / p[49];
        let t2 = 2.0 / p[48] / p[49];
        let t3 = 1.0 / f64::powi(p[47], 2);
        let t4 = 1.0 / f64::powi(p[48], 2);
        let t5 = 1.0 / f64::powi(p[49], 2);
        let t6 = t0 + t1 + t2 + t3 + t4 + t5;
        let t7 = 2.0 / f64::powi(p[47], 2) / t6;
        let t8 = f64::powi(p[35], 2);
        let t9 = 2.0 * t8 / f64::powi(p[47], 2) / t6;
        let t10 = 1.0 / f64::powi(p[47], 2) / t6;
        let t11 = p[35] / f64::powi(p[47], 2) / t6;
        let t12 = -t11;
        d.set(
            &[
                (MatrixKind::C, 22, 22, t7),
                (MatrixKind::C, 23, 23, t9),
                (MatrixKind::C, 26, 26, t7),
                (MatrixKind::C, 27, 27, t9),
                (MatrixKind::C, 30, 30, t7),
                (MatrixKind::C, 31, 31, t9),
                (MatrixKind::C, 34, 34, t7),
                (MatrixKind::C, 35, 35, t9),
                (MatrixKind::Cu, 22, 0, t10),
                (MatrixKind::Cu, 22, 1, t10),
                (MatrixKind::Cu, 23, 0, t11),
                (MatrixKind::Cu, 23, 1, t12),
                (MatrixKind::Cu, 26, 2, t10),
                (MatrixKind::Cu, 26, 3, t10),
                (MatrixKind::Cu, 27, 2, t11),
                (MatrixKind::Cu, 27, 3, t12),
                (MatrixKind::Cu, 30, 4, t10),
                (MatrixKind::Cu, 30, 5, t10),
                (MatrixKind::Cu, 31, 4, t11),
                (MatrixKind::Cu, 31, 5, t12),
                (MatrixKind::Cu, 34, 6, t10),
                (MatrixKind::Cu, 34, 7, t10),
                (MatrixKind::Cu, 35, 6, t11),
                (MatrixKind::Cu, 35, 7, t12),
            ],
        );
    }
}
pub use part_d_c_pad::d_c_pad;
#[allow(non_snake_case)]
mod part_d_c_ballast {
    use super::*;
    /// The entries of ∂/∂c_ballast that depend on the parameters, at `p`.
    pub fn d_c_ballast(p: &[f64], d: &mut Derivatives) {
        let t0 = 2.0 / p[47] / p[48];
        let t1 = 2.0 / p[47] / p[49];
        let t2 = 2.0 / p[48] / p[49];
        let t3 = 1.0 / f64::powi(p[47], 2);
        let t4 = 1.0 / f64::powi(p[48], 2);
        let t5 = 1.0 / f64::powi(p[49], 2);
        let t6 = t0 + t1 + t2 + t3 + t4 + t5;
        let t7 = 2.0 / f64::powi(p[48], 2) / t6;
        let t8 = f64::powi(p[35], 2);
        let t9 = 2.0 * t8 / f64::powi(p[48], 2) / t6;
        let t10 = 1.0 / f64::powi(p[48], 2) / t6;
        let t11 = p[35] / f64::powi(p[48], 2) / t6;
        let t12 = -t11;
        d.set(
            &[
                (MatrixKind::C, 22, 22, t7),
                (MatrixKind::C, 23, 23, t9),
                (MatrixKind::C, 26, 26, t7),
                (MatrixKind::C, 27, 27, t9),
                (MatrixKind::C, 30, 30, t7),
                (MatrixKind::C, 31, 31, t9),
                (MatrixKind::C, 34, 34, t7),
                (MatrixKind::C, 35, 35, t9),
                (MatrixKind::Cu, 22, 0, t10),
                (MatrixKind::Cu, 22, 1, t10),
                (MatrixKind::Cu, 23, 0, t11),
                (MatrixKind::Cu, 23, 1, t12),
                (MatrixKind::Cu, 26, 2, t10),
                (MatrixKind::Cu, 26, 3, t10),
                (MatrixKind::Cu, 27, 2, t11),
                (MatrixKind::Cu, 27, 3, t12),
                (MatrixKind::Cu, 30, 4, t10),
                (MatrixKind::Cu, 30, 5, t10),
                (MatrixKind::Cu, 31, 4, t11),
                (MatrixKind::Cu, 31, 5, t12),
                (MatrixKind::Cu, 34, 6, t10),
                (MatrixKind::Cu, 34, 7, t10),
                (MatrixKind::Cu, 35, 6, t11),
                (MatrixKind::Cu, 35, 7, t12),
            ],
        );
    }
}
pub use part_d_c_ballast::d_c_ballast;
#[allow(non_snake_case)]
mod part_d_c_subgrade {
    use super::*;
    /// The entries of ∂/∂c_subgrade that depend on the parameters, at `p`.
    pub fn d_c_subgrade(p: &[f64], d: &mut Derivatives) {
        let t0 = 2.0 / p[47] / p[48];
        let t1 = 2.0 / p[47] / p[49];
        let t2 = 2.0 / p[48] / p[49];
        let t3 = 1.0 / f64::powi(p[47], 2);
        let t4 = 1.0 / f64::powi(p[48], 2);
        let t5 = 1.0 / f64::powi(p[49], 2);
        let t6 = t0 + t1 + t2 + t3 + t4 + t5;
        let t7 = 2.0 / f64::powi(p[49], 2) / t6;
        let t8 = f64::powi(p[35], 2);
        let t9 = 2.0 * t8 / f64::powi(p[49], 2) / t6;
        let t10 = 1.0 / f64::powi(p[49], 2) / t6;
        let t11 = p[35] / f64::powi(p[49], 2) / t6;
        let t12 = -t11;
        d.set(
            &[
                (MatrixKind::C, 22, 22, t7),
                (MatrixKind::C, 23, 23, t9),
                (MatrixKind::C, 26, 26, t7),
                (MatrixKind::C, 27, 27, t9),
                (MatrixKind::C, 30, 30, t7),
                (MatrixKind::C, 31, 31, t9),
                (MatrixKind::C, 34, 34, t7),
                (MatrixKind::C, 35, 35, t9),
                (MatrixKind::Cu, 22, 0, t10),
                (MatrixKind::Cu, 22, 1, t10),
                (MatrixKind::Cu, 23, 0, t11),
                (MatrixKind::Cu, 23, 1, t12),
                (MatrixKind::Cu, 26, 2, t10),
                (MatrixKind::Cu, 26, 3, t10),
                (MatrixKind::Cu, 27, 2, t11),
                (MatrixKind::Cu, 27, 3, t12),
                (MatrixKind::Cu, 30, 4, t10),
                (MatrixKind::Cu, 30, 5, t10),
                (MatrixKind::Cu, 31, 4, t11),
                (MatrixKind::Cu, 31, 5, t12),
                (MatrixKind::Cu, 34, 6, t10),
                (MatrixKind::Cu, 34, 7, t10),
                (MatrixKind::Cu, 35, 6, t11),
                (MatrixKind::Cu, 35, 7, t12),
            ],
        );
    }
}
pub use part_d_c_subgrade::d_c_subgrade;
mod part_matrices {
    use super::*;
    /// Sets the non-zero entries of M, C, K (37 × 37), Ku, Cu (37 × 12), the static load, Co (6 × 37) and the input positions in zeroed `out`, at the parameter values `p` (SI, in the order of `Params`).
    pub fn matrices(p: &[f64], out: &mut Matrices) {
        let t0 = p[1] * p[43];
        let t1 = p[2] * p[43];
        let t2 = p[3] * p[43];
        let t3 = -p[32];
        let t4 = 4.0 * p[17] * p[29];
        let t5 = 2.0 * p[17];
        let t6 = -t5;
        let t7 = 2.0 * p[16];
        let t8 = -t7;
        let t9 = f64::powi(p[26], 2);
        let t10 = f64::powi(p[29], 2);
        let t11 = -(2.0 * p[17] * p[29]);
        let t12 = 2.0 * p[16] * t9;
        let t13 = -t12;
        let t14 = f64::powi(p[32], 2);
        let t15 = 2.0 * p[16] * p[32];
        let t16 = -t15;
        let t17 = 2.0 * p[17] * p[32];
        let t18 = -t17;
        let t19 = 2.0 * p[21];
        let t20 = t5 + t19;
        let t21 = -t19;
        let t22 = 2.0 * p[21] * p[30];
        let t23 = 2.0 * p[20];
        let t24 = t7 + t23;
        let t25 = -t23;
        let t26 = f64::powi(p[27], 2);
        let t27 = 2.0 * p[20] * t26;
        let t28 = t12 + t27;
        let t29 = -t27;
        let t30 = 4.0 * p[25];
        let t31 = t19 + t30;
        let t32 = 4.0 * p[25] * p[31];
        let t33 = -t22 + t32;
        let t34 = 2.0 * p[25];
        let t35 = -t34;
        let t36 = 8.0 * p[24];
        let t37 = t23 + t36;
        let t38 = 4.0 * p[24];
        let t39 = -t38;
        let t40 = f64::powi(p[30], 2);
        let t41 = 2.0 * p[21] * t40;
        let t42 = f64::powi(p[31], 2);
        let t43 = 4.0 * p[25] * t42;
        let t44 = f64::powi(p[28], 2);
        let t45 = 8.0 * p[24] * t44;
        let t46 = t27 + t41 + t43 + t45;
        let t47 = -(2.0 * p[25] * p[31]);
        let t48 = 4.0 * p[24] * t44;
        let t49 = -t48;
        let t50 = f64::powi(p[33], 2);
        let t51 = 8.0 * p[24] * t50;
        let t52 = f64::powi(p[34], 2);
        let t53 = 8.0 * p[24] * t52;
        let t54 = t51 + t53;
        let t55 = 4.0 * p[24] * p[33];
        let t56 = -t55;
        let t57 = 4.0 * p[25] * t50;
        let t58 = 2.0 * p[25] * p[33];
        let t59 = -t58;
        let t60 = 2.0 * p[37] / p[41];
        let t61 = t34 + t60;
        let t62 = 2.0 * p[38] / p[41];
        let t63 = 1.0 / f64::powi(p[47], 1);
        let t64 = 1.0 / f64::powi(p[48], 1);
        let t65 = 1.0 / f64::powi(p[49], 1);
        let t66 = t63 + t64 + t65;
        let t67 = 2.0 / t66;
        let t68 = t67 + t38;
        let t69 = f64::powi(p[35], 2);
        let t70 = 2.0 * t69 / t66;
        let t71 = t70 + t48;
        let t72 = p[12] * p[41] / p[42];
        let t73 = -t72;
        let t74 = -t62;
        let t75 = 2.0 * p[39] / p[41];
        let t76 = 2.0 * p[40] * t69 / p[41];
        let t77 = t75 + t76;
        let t78 = 4.0 * p[15] * p[29];
        let t79 = 2.0 * p[15];
        let t80 = -t79;
        let t81 = 2.0 * p[14];
        let t82 = -t81;
        let t83 = -(2.0 * p[15] * p[29]);
        let t84 = 2.0 * p[14] * t9;
        let t85 = -t84;
        let t86 = 2.0 * p[14] * p[32];
        let t87 = -t86;
        let t88 = 2.0 * p[15] * p[32];
        let t89 = -t88;
        let t90 = 2.0 * p[19] * t26;
        let t91 = -t90;
        let t92 = 2.0 * p[19];
        let t93 = t79 + t92;
        let t94 = -t92;
        let t95 = 2.0 * p[19] * p[30];
        let t96 = 4.0 * p[18];
        let t97 = t81 + t96;
        let t98 = -t96;
        let t99 = 4.0 * p[18] * t26;
        let t100 = t84 + t99;
        let t101 = -t99;
        let t102 = 4.0 * p[23];
        let t103 = t92 + t102;
        let t104 = 4.0 * p[23] * p[31];
        let t105 = -t95 + t104;
        let t106 = 2.0 * p[23];
        let t107 = -t106;
        let t108 = 8.0 * p[22];
        let t109 = t96 + t108;
        let t110 = 4.0 * p[22];
        let t111 = -t110;
        let t112 = 2.0 * p[19] * t40;
        let t113 = 4.0 * p[23] * t42;
        let t114 = 8.0 * p[22] * t44;
        let t115 = t112 + t99 + t113 + t114;
        let t116 = -(2.0 * p[23] * p[31]);
        let t117 = 4.0 * p[22] * t44;
        let t118 = -t117;
        let t119 = 8.0 * p[22] * t50;
        let t120 = 8.0 * p[22] * t52;
        let t121 = t119 + t120;
        let t122 = 4.0 * p[22] * p[33];
        let t123 = -t122;
        let t124 = 4.0 * p[23] * t44;
        let t125 = 4.0 * p[23] * t50;
        let t126 = t90 + t124 + t125;
        let t127 = 2.0 * p[23] * p[33];
        let t128 = -t127;
        let t129 = 2.0 * p[23] * t44;
        let t130 = -t129;
        let t131 = p[1] * p[36] * p[43] / 2.0 / p[35];
        let t132 = p[2] * p[36] * p[43] / 2.0 / p[35];
        let t133 = p[0] * p[36] * p[43] / 4.0 / p[35];
        let t134 = p[3] * p[36] * p[43] / p[35];
        let t135 = t131 + t132 + t133 + t106 + t134;
        let t136 = -(2.0 * p[37]);
        let t137 = 1.0 / f64::powi(p[44], 1);
        let t138 = 1.0 / f64::powi(p[45], 1);
        let t139 = 1.0 / f64::powi(p[46], 1);
        let t140 = t137 + t138 + t139;
        let t141 = 2.0 / t140;
        let t142 = t141 + t110;
        let t143 = 2.0 * t69 / t140;
        let t144 = t143 + t117;
        let t145 = 2.0 * p[35] * p[36] * p[40] / p[42];
        let t146 = 2.0 * p[38];
        let t147 = -p[3] * p[35] * p[36] * p[43] - p[1] * p[35] * p[36] * p[43] / 2.0
            - p[2] * p[35] * p[36] * p[43] / 2.0 - p[0] * p[35] * p[36] * p[43] / 4.0
            + t129 + t146;
        let t148 = t131 + t132 + t133 + t134;
        let t149 = 1.0 / f64::powi(t140, 1);
        let t150 = p[35] / t140;
        let t151 = -t150;
        let t152 = 1.0 / f64::powi(t66, 1);
        let t153 = p[35] / t66;
        let t154 = -t153;
        let t155 = p[32] + p[33];
        let t156 = p[32] - p[33];
        let t157 = p[33] - p[32];
        let t158 = -p[32] - p[33];
        out.static_load[1] = p[0] * p[43];
        out.static_load[6] = t0;
        out.static_load[9] = t0;
        out.static_load[12] = t1;
        out.static_load[17] = t1;
        out.static_load[22] = t2;
        out.static_load[26] = t2;
        out.static_load[30] = t2;
        out.static_load[34] = t2;
        out.co[(0, 1)] = 1.0;
        out.co[(1, 0)] = 1.0;
        out.co[(2, 1)] = 1.0;
        out.co[(2, 3)] = t3;
        out.co[(3, 0)] = 1.0;
        out.co[(3, 4)] = p[32];
        out.co[(4, 1)] = 1.0;
        out.co[(4, 3)] = p[32];
        out.co[(5, 0)] = 1.0;
        out.co[(5, 4)] = t3;
        out.m[(0, 0)] = p[0];
        out.m[(1, 1)] = p[0];
        out.m[(2, 2)] = p[4];
        out.m[(3, 3)] = p[5];
        out.m[(4, 4)] = p[6];
        out.m[(5, 5)] = p[1];
        out.m[(6, 6)] = p[1];
        out.m[(7, 7)] = p[7];
        out.m[(8, 8)] = p[1];
        out.m[(9, 9)] = p[1];
        out.m[(10, 10)] = p[7];
        out.m[(11, 11)] = p[2];
        out.m[(12, 12)] = p[2];
        out.m[(13, 13)] = p[8];
        out.m[(14, 14)] = p[9];
        out.m[(15, 15)] = p[10];
        out.m[(16, 16)] = p[2];
        out.m[(17, 17)] = p[2];
        out.m[(18, 18)] = p[8];
        out.m[(19, 19)] = p[9];
        out.m[(20, 20)] = p[10];
        out.m[(21, 21)] = p[3];
        out.m[(22, 22)] = p[3];
        out.m[(23, 23)] = p[11];
        out.m[(24, 24)] = p[13];
        out.m[(25, 25)] = p[3];
        out.m[(26, 26)] = p[3];
        out.m[(27, 27)] = p[11];
        out.m[(28, 28)] = p[13];
        out.m[(29, 29)] = p[3];
        out.m[(30, 30)] = p[3];
        out.m[(31, 31)] = p[11];
        out.m[(32, 32)] = p[13];
        out.m[(33, 33)] = p[3];
        out.m[(34, 34)] = p[3];
        out.m[(35, 35)] = p[11];
        out.m[(36, 36)] = p[13];
        out.c[(0, 0)] = 4.0 * p[17];
        out.c[(0, 2)] = t4;
        out.c[(0, 5)] = t6;
        out.c[(0, 8)] = t6;
        out.c[(1, 1)] = 4.0 * p[16];
        out.c[(1, 6)] = t8;
        out.c[(1, 9)] = t8;
        out.c[(2, 0)] = t4;
        out.c[(2, 2)] = 4.0 * p[16] * t9 + 4.0 * p[17] * t10;
        out.c[(2, 5)] = t11;
        out.c[(2, 7)] = t13;
        out.c[(2, 8)] = t11;
        out.c[(2, 10)] = t13;
        out.c[(3, 3)] = 4.0 * p[16] * t14;
        out.c[(3, 6)] = t15;
        out.c[(3, 9)] = t16;
        out.c[(4, 4)] = 4.0 * p[17] * t14;
        out.c[(4, 5)] = t18;
        out.c[(4, 8)] = t17;
        out.c[(5, 0)] = t6;
        out.c[(5, 2)] = t11;
        out.c[(5, 4)] = t18;
        out.c[(5, 5)] = t20;
        out.c[(5, 11)] = t21;
        out.c[(5, 13)] = t22;
        out.c[(6, 1)] = t8;
        out.c[(6, 3)] = t15;
        out.c[(6, 6)] = t24;
        out.c[(6, 12)] = t25;
        out.c[(7, 2)] = t13;
        out.c[(7, 7)] = t28;
        out.c[(7, 13)] = t29;
        out.c[(8, 0)] = t6;
        out.c[(8, 2)] = t11;
        out.c[(8, 4)] = t17;
        out.c[(8, 8)] = t20;
        out.c[(8, 16)] = t21;
        out.c[(8, 18)] = t22;
        out.c[(9, 1)] = t8;
        out.c[(9, 3)] = t16;
        out.c[(9, 9)] = t24;
        out.c[(9, 17)] = t25;
        out.c[(10, 2)] = t13;
        out.c[(10, 10)] = t28;
        out.c[(10, 18)] = t29;
        out.c[(11, 5)] = t21;
        out.c[(11, 11)] = t31;
        out.c[(11, 13)] = t33;
        out.c[(11, 21)] = t35;
        out.c[(11, 25)] = t35;
        out.c[(12, 6)] = t25;
        out.c[(12, 12)] = t37;
        out.c[(12, 22)] = t39;
        out.c[(12, 26)] = t39;
        out.c[(13, 5)] = t22;
        out.c[(13, 7)] = t29;
        out.c[(13, 11)] = t33;
        out.c[(13, 13)] = t46;
        out.c[(13, 21)] = t47;
        out.c[(13, 23)] = t49;
        out.c[(13, 25)] = t47;
        out.c[(13, 27)] = t49;
        out.c[(14, 14)] = t54;
        out.c[(14, 22)] = t55;
        out.c[(14, 26)] = t56;
        out.c[(15, 15)] = t57;
        out.c[(15, 21)] = t59;
        out.c[(15, 25)] = t58;
        out.c[(16, 8)] = t21;
        out.c[(16, 16)] = t31;
        out.c[(16, 18)] = t33;
        out.c[(16, 29)] = t35;
        out.c[(16, 33)] = t35;
        out.c[(17, 9)] = t25;
        out.c[(17, 17)] = t37;
        out.c[(17, 30)] = t39;
        out.c[(17, 34)] = t39;
        out.c[(18, 8)] = t22;
        out.c[(18, 10)] = t29;
        out.c[(18, 16)] = t33;
        out.c[(18, 18)] = t46;
        out.c[(18, 29)] = t47;
        out.c[(18, 31)] = t49;
        out.c[(18, 33)] = t47;
        out.c[(18, 35)] = t49;
        out.c[(19, 19)] = t54;
        out.c[(19, 30)] = t55;
        out.c[(19, 34)] = t56;
        out.c[(20, 20)] = t57;
        out.c[(20, 29)] = t59;
        out.c[(20, 33)] = t58;
        out.c[(21, 11)] = t35;
        out.c[(21, 13)] = t47;
        out.c[(21, 15)] = t59;
        out.c[(21, 21)] = t61;
        out.c[(21, 24)] = t62;
        out.c[(22, 12)] = t39;
        out.c[(22, 14)] = t55;
        out.c[(22, 22)] = t68;
        out.c[(23, 13)] = t49;
        out.c[(23, 23)] = t71;
        out.c[(23, 24)] = t73;
        out.c[(24, 21)] = t74;
        out.c[(24, 23)] = t72;
        out.c[(24, 24)] = t77;
        out.c[(25, 11)] = t35;
        out.c[(25, 13)] = t47;
        out.c[(25, 15)] = t58;
        out.c[(25, 25)] = t61;
        out.c[(25, 28)] = t62;
        out.c[(26, 12)] = t39;
        out.c[(26, 14)] = t56;
        out.c[(26, 26)] = t68;
        out.c[(27, 13)] = t49;
        out.c[(27, 27)] = t71;
        out.c[(27, 28)] = t73;
        out.c[(28, 25)] = t74;
        out.c[(28, 27)] = t72;
        out.c[(28, 28)] = t77;
        out.c[(29, 16)] = t35;
        out.c[(29, 18)] = t47;
        out.c[(29, 20)] = t59;
        out.c[(29, 29)] = t61;
        out.c[(29, 32)] = t62;
        out.c[(30, 17)] = t39;
        out.c[(30, 19)] = t55;
        out.c[(30, 30)] = t68;
        out.c[(31, 18)] = t49;
        out.c[(31, 31)] = t71;
        out.c[(31, 32)] = t73;
        out.c[(32, 29)] = t74;
        out.c[(32, 31)] = t72;
        out.c[(32, 32)] = t77;
        out.c[(33, 16)] = t35;
        out.c[(33, 18)] = t47;
        out.c[(33, 20)] = t58;
        out.c[(33, 33)] = t61;
        out.c[(33, 36)] = t62;
        out.c[(34, 17)] = t39;
        out.c[(34, 19)] = t56;
        out.c[(34, 34)] = t68;
        out.c[(35, 18)] = t49;
        out.c[(35, 35)] = t71;
        out.c[(35, 36)] = t73;
        out.c[(36, 33)] = t74;
        out.c[(36, 35)] = t72;
        out.c[(36, 36)] = t77;
        out.k[(0, 0)] = 4.0 * p[15];
        out.k[(0, 2)] = t78;
        out.k[(0, 5)] = t80;
        out.k[(0, 8)] = t80;
        out.k[(1, 1)] = 4.0 * p[14];
        out.k[(1, 6)] = t82;
        out.k[(1, 9)] = t82;
        out.k[(2, 0)] = t78;
        out.k[(2, 2)] = 4.0 * p[14] * t9 + 4.0 * p[15] * t10;
        out.k[(2, 5)] = t83;
        out.k[(2, 7)] = t85;
        out.k[(2, 8)] = t83;
        out.k[(2, 10)] = t85;
        out.k[(3, 3)] = 4.0 * p[14] * t14;
        out.k[(3, 6)] = t86;
        out.k[(3, 9)] = t87;
        out.k[(4, 4)] = 4.0 * p[15] * t14 + 4.0 * p[19] * t26;
        out.k[(4, 5)] = t89;
        out.k[(4, 8)] = t88;
        out.k[(4, 15)] = t91;
        out.k[(4, 20)] = t91;
        out.k[(5, 0)] = t80;
        out.k[(5, 2)] = t83;
        out.k[(5, 4)] = t89;
        out.k[(5, 5)] = t93;
        out.k[(5, 11)] = t94;
        out.k[(5, 13)] = t95;
        out.k[(6, 1)] = t82;
        out.k[(6, 3)] = t86;
        out.k[(6, 6)] = t97;
        out.k[(6, 12)] = t98;
        out.k[(7, 2)] = t85;
        out.k[(7, 7)] = t100;
        out.k[(7, 13)] = t101;
        out.k[(8, 0)] = t80;
        out.k[(8, 2)] = t83;
        out.k[(8, 4)] = t88;
        out.k[(8, 8)] = t93;
        out.k[(8, 16)] = t94;
        out.k[(8, 18)] = t95;
        out.k[(9, 1)] = t82;
        out.k[(9, 3)] = t87;
        out.k[(9, 9)] = t97;
        out.k[(9, 17)] = t98;
        out.k[(10, 2)] = t85;
        out.k[(10, 10)] = t100;
        out.k[(10, 18)] = t101;
        out.k[(11, 5)] = t94;
        out.k[(11, 11)] = t103;
        out.k[(11, 13)] = t105;
        out.k[(11, 21)] = t107;
        out.k[(11, 25)] = t107;
        out.k[(12, 6)] = t98;
        out.k[(12, 12)] = t109;
        out.k[(12, 22)] = t111;
        out.k[(12, 26)] = t111;
        out.k[(13, 5)] = t95;
        out.k[(13, 7)] = t101;
        out.k[(13, 11)] = t105;
        out.k[(13, 13)] = t115;
        out.k[(13, 21)] = t116;
        out.k[(13, 23)] = t118;
        out.k[(13, 25)] = t116;
        out.k[(13, 27)] = t118;
        out.k[(14, 14)] = t121;
        out.k[(14, 22)] = t122;
        out.k[(14, 26)] = t123;
        out.k[(15, 4)] = t91;
        out.k[(15, 15)] = t126;
        out.k[(15, 21)] = t128;
        out.k[(15, 24)] = t130;
        out.k[(15, 25)] = t127;
        out.k[(15, 28)] = t130;
        out.k[(16, 8)] = t94;
        out.k[(16, 16)] = t103;
        out.k[(16, 18)] = t105;
        out.k[(16, 29)] = t107;
        out.k[(16, 33)] = t107;
        out.k[(17, 9)] = t98;
        out.k[(17, 17)] = t109;
        out.k[(17, 30)] = t111;
        out.k[(17, 34)] = t111;
        out.k[(18, 8)] = t95;
        out.k[(18, 10)] = t101;
        out.k[(18, 16)] = t105;
        out.k[(18, 18)] = t115;
        out.k[(18, 29)] = t116;
        out.k[(18, 31)] = t118;
        out.k[(18, 33)] = t116;
        out.k[(18, 35)] = t118;
        out.k[(19, 19)] = t121;
        out.k[(19, 30)] = t122;
        out.k[(19, 34)] = t123;
        out.k[(20, 4)] = t91;
        out.k[(20, 20)] = t126;
        out.k[(20, 29)] = t128;
        out.k[(20, 32)] = t130;
        out.k[(20, 33)] = t127;
        out.k[(20, 36)] = t130;
        out.k[(21, 11)] = t107;
        out.k[(21, 13)] = t116;
        out.k[(21, 15)] = t128;
        out.k[(21, 21)] = t135;
        out.k[(21, 24)] = t136;
        out.k[(22, 12)] = t111;
        out.k[(22, 14)] = t122;
        out.k[(22, 22)] = t142;
        out.k[(23, 13)] = t118;
        out.k[(23, 23)] = t144;
        out.k[(24, 15)] = t130;
        out.k[(24, 21)] = t145;
        out.k[(24, 24)] = t147;
        out.k[(25, 11)] = t107;
        out.k[(25, 13)] = t116;
        out.k[(25, 15)] = t127;
        out.k[(25, 25)] = t135;
        out.k[(25, 28)] = t136;
        out.k[(26, 12)] = t111;
        out.k[(26, 14)] = t123;
        out.k[(26, 26)] = t142;
        out.k[(27, 13)] = t118;
        out.k[(27, 27)] = t144;
        out.k[(28, 15)] = t130;
        out.k[(28, 25)] = t145;
        out.k[(28, 28)] = t147;
        out.k[(29, 16)] = t107;
        out.k[(29, 18)] = t116;
        out.k[(29, 20)] = t128;
        out.k[(29, 29)] = t135;
        out.k[(29, 32)] = t136;
        out.k[(30, 17)] = t111;
        out.k[(30, 19)] = t122;
        out.k[(30, 30)] = t142;
        out.k[(31, 18)] = t118;
        out.k[(31, 31)] = t144;
        out.k[(32, 20)] = t130;
        out.k[(32, 29)] = t145;
        out.k[(32, 32)] = t147;
        out.k[(33, 16)] = t107;
        out.k[(33, 18)] = t116;
        out.k[(33, 20)] = t127;
        out.k[(33, 33)] = t135;
        out.k[(33, 36)] = t136;
        out.k[(34, 17)] = t111;
        out.k[(34, 19)] = t123;
        out.k[(34, 34)] = t142;
        out.k[(35, 18)] = t118;
        out.k[(35, 35)] = t144;
        out.k[(36, 20)] = t130;
        out.k[(36, 33)] = t145;
        out.k[(36, 36)] = t147;
        out.ku[(21, 8)] = t148;
        out.ku[(22, 0)] = t149;
        out.ku[(22, 1)] = t149;
        out.ku[(23, 0)] = t150;
        out.ku[(23, 1)] = t151;
        out.ku[(24, 8)] = t145;
        out.ku[(25, 9)] = t148;
        out.ku[(26, 2)] = t149;
        out.ku[(26, 3)] = t149;
        out.ku[(27, 2)] = t150;
        out.ku[(27, 3)] = t151;
        out.ku[(28, 9)] = t145;
        out.ku[(29, 10)] = t148;
        out.ku[(30, 4)] = t149;
        out.ku[(30, 5)] = t149;
        out.ku[(31, 4)] = t150;
        out.ku[(31, 5)] = t151;
        out.ku[(32, 10)] = t145;
        out.ku[(33, 11)] = t148;
        out.ku[(34, 6)] = t149;
        out.ku[(34, 7)] = t149;
        out.ku[(35, 6)] = t150;
        out.ku[(35, 7)] = t151;
        out.ku[(36, 11)] = t145;
        out.cu[(21, 8)] = t60;
        out.cu[(22, 0)] = t152;
        out.cu[(22, 1)] = t152;
        out.cu[(23, 0)] = t153;
        out.cu[(23, 1)] = t154;
        out.cu[(24, 8)] = t74;
        out.cu[(25, 9)] = t60;
        out.cu[(26, 2)] = t152;
        out.cu[(26, 3)] = t152;
        out.cu[(27, 2)] = t153;
        out.cu[(27, 3)] = t154;
        out.cu[(28, 9)] = t74;
        out.cu[(29, 10)] = t60;
        out.cu[(30, 4)] = t152;
        out.cu[(30, 5)] = t152;
        out.cu[(31, 4)] = t153;
        out.cu[(31, 5)] = t154;
        out.cu[(32, 10)] = t74;
        out.cu[(33, 11)] = t60;
        out.cu[(34, 6)] = t152;
        out.cu[(34, 7)] = t152;
        out.cu[(35, 6)] = t153;
        out.cu[(35, 7)] = t154;
        out.cu[(36, 11)] = t74;
        out.input_positions[0] = t155;
        out.input_positions[1] = t155;
        out.input_positions[2] = t156;
        out.input_positions[3] = t156;
        out.input_positions[4] = t157;
        out.input_positions[5] = t157;
        out.input_positions[6] = t158;
        out.input_positions[7] = t158;
        out.input_positions[8] = t155;
        out.input_positions[9] = t156;
        out.input_positions[10] = t157;
        out.input_positions[11] = t158;
    }
}
pub use part_matrices::matrices;
